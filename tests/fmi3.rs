//! The FMI 3.0 interface through its C ABI: the same run as FMI 2.0, logging, the state
//! machine, FMU state and serialization, partial derivatives, dependencies, events,
//! intermediate update and early return.

mod common;
#[path = "fmi3/harness.rs"]
mod harness;

use fmi_sys::fmi3::*;
use harness::{get_state, serialize, CsOptions, Fmu3};
use rp_fmu::fmi3::exports::*;
use rp_fmu::variables::ModelKind;
use std::ffi::c_void;
use std::ptr;

const H: f64 = 1e-3;

const OUTPUTS: [&str; 7] = [
    "motor.speed",
    "slider.x",
    "arm.w_tip",
    "arm.F_base",
    "rot.omega",
    "rot.alpha",
    "tip.x",
];

fn outputs(fmu: &Fmu3) -> Vec<f64> {
    OUTPUTS
        .iter()
        .filter(|n| {
            rp_fmu::fmi3::arrays::variables3(fmu.kind)
                .iter()
                .any(|v| v.name == **n)
        })
        .map(|n| fmu.get(n))
        .collect()
}

fn steps(fmu: &Fmu3, from: usize, to: usize) -> Vec<Vec<f64>> {
    (from..to)
        .map(|k| {
            let (st, _, _) = fmu.step(k as f64 * H, H);
            assert_eq!(st, fmi3OK, "{:?}", fmu.log.take());
            outputs(fmu)
        })
        .collect()
}

#[test]
fn co_simulation_gives_the_fmi2_results_bit_for_bit() {
    for kind in ModelKind::ALL {
        let f2 = common::Fmu::new(kind);
        f2.init();
        let f3 = Fmu3::cs(kind);
        f3.init();
        for k in 0..200 {
            assert_eq!(f2.step(k as f64 * H, H), 0);
            assert_eq!(f3.step(k as f64 * H, H).0, fmi3OK);
            for n in OUTPUTS {
                if !rp_fmu::variables::variables(kind).any(|v| v.name == n) {
                    continue;
                }
                assert_eq!(
                    f2.get(n).to_bits(),
                    f3.get(n).to_bits(),
                    "{kind:?} {n} step {k}"
                );
            }
        }
        // The modes as one array equal the FMI 2.0 scalars.
        if rp_fmu::variables::variables(kind).any(|v| v.name == "arm.w_mode[1]") {
            let w = f3.get_array("arm.w_mode", 6);
            for (i, wi) in w.iter().enumerate() {
                assert_eq!(
                    wi.to_bits(),
                    f2.get(&format!("arm.w_mode[{}]", i + 1)).to_bits()
                );
            }
        }
    }
}

#[test]
fn logging_off_calls_nothing_and_logging_on_names_the_problem() {
    let quiet = Fmu3::cs_with(ModelKind::RpSystem, CsOptions::default());
    let loud = Fmu3::cs(ModelKind::RpSystem);
    for fmu in [&quiet, &loud] {
        let vr = 9999u32;
        let mut v = 0.0;
        assert_eq!(
            unsafe { fmi3GetFloat64(fmu.c, &vr, 1, &mut v, 1) },
            fmi3Error
        );
    }
    assert!(
        quiet.log.take().is_empty(),
        "loggingOn = false must not call the logger"
    );
    let msgs = loud.log.take();
    assert!(
        msgs.iter()
            .any(|m| m.status == fmi3Error && m.text.contains("unknown value reference 9999")),
        "{msgs:?}"
    );
    // fmi3SetDebugLogging(on, 0 categories) turns it on.
    assert_eq!(
        unsafe { fmi3SetDebugLogging(quiet.c, fmi3True, 0, ptr::null()) },
        fmi3OK
    );
    assert_eq!(unsafe { fmi3Reset(quiet.c) }, fmi3OK);
    quiet.log.take();
    assert_eq!(quiet.set("motor.speed", 1.0), fmi3Error);
    assert!(quiet.logged("an output and cannot be set"));
}

#[test]
fn an_error_terminates_and_reset_recovers() {
    let fmu = Fmu3::cs(ModelKind::RpDrive);
    fmu.init();
    assert_eq!(fmu.step(0.0, -1.0).0, fmi3Error);
    assert!(fmu.logged("communication step size must be finite and > 0"));
    // Terminated: no step, but values can be read, and fmi3Reset goes back to Instantiated.
    assert_eq!(fmu.step(0.0, H).0, fmi3Error);
    assert!(fmu.logged("illegal call sequence: not allowed in Terminated"));
    assert!(fmu.get("motor.speed").is_finite());
    assert_eq!(unsafe { fmi3Reset(fmu.c) }, fmi3OK);
    fmu.init();
    assert_eq!(fmu.step(0.0, H).0, fmi3OK);
}

#[test]
fn fmu_state_restores_bit_for_bit() {
    for kind in ModelKind::ALL {
        let fmu = Fmu3::cs(kind);
        fmu.init();
        steps(&fmu, 0, 100);
        let mut s = get_state(&fmu);
        let first = steps(&fmu, 100, 300);
        assert_eq!(unsafe { fmi3SetFMUState(fmu.c, s) }, fmi3OK);
        assert_eq!(steps(&fmu, 100, 300), first, "{kind:?}");
        // Serialized and deserialized into the same instance: the same again.
        let bytes = serialize(&fmu, s);
        let mut s2: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            unsafe { fmi3DeserializeFMUState(fmu.c, bytes.as_ptr(), bytes.len(), &mut s2) },
            fmi3OK
        );
        assert_eq!(unsafe { fmi3SetFMUState(fmu.c, s2) }, fmi3OK);
        assert_eq!(
            steps(&fmu, 100, 300),
            first,
            "{kind:?} after deserialization"
        );
        // A too-small buffer is refused; a corrupted state too; an FMI 2.0 state too.
        assert_eq!(
            unsafe { fmi3SerializeFMUState(fmu.c, s, [0u8; 8].as_mut_ptr(), 8) },
            fmi3Error
        );
        assert!(fmu.logged("ask fmi3SerializedFMUStateSize"));
        unsafe { fmi3Reset(fmu.c) };
        let mut bad = bytes.clone();
        bad[bytes.len() / 2] ^= 1;
        let mut s3: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            unsafe { fmi3DeserializeFMUState(fmu.c, bad.as_ptr(), bad.len(), &mut s3) },
            fmi3Error
        );
        assert!(fmu.logged("checksum mismatch"));
        unsafe { fmi3Reset(fmu.c) };
        let f2 = common::Fmu::new(kind);
        let st2 = common::get_state(&f2);
        let bytes2 = common::serialize(&f2, st2);
        assert_eq!(
            unsafe { fmi3DeserializeFMUState(fmu.c, bytes2.as_ptr(), bytes2.len(), &mut s3) },
            fmi3Error
        );
        assert!(fmu.logged("FMI 2.0"));
        unsafe {
            fmi3Reset(fmu.c);
            assert_eq!(fmi3FreeFMUState(fmu.c, &mut s), fmi3OK);
            assert_eq!(fmi3FreeFMUState(fmu.c, &mut s2), fmi3OK);
        }
        assert!(s.is_null());
    }
}

#[test]
fn fmi3_serialized_state_resumes_in_a_fresh_process() {
    if let Ok(path) = std::env::var("RP_FMU3_CHILD_STATE") {
        let bytes = std::fs::read(&path).unwrap();
        let fmu = Fmu3::cs(ModelKind::RpSystem);
        let mut s: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            unsafe { fmi3DeserializeFMUState(fmu.c, bytes.as_ptr(), bytes.len(), &mut s) },
            fmi3OK
        );
        assert_eq!(unsafe { fmi3SetFMUState(fmu.c, s) }, fmi3OK);
        let text: Vec<String> = steps(&fmu, 300, 600)
            .iter()
            .flatten()
            .map(|v| v.to_bits().to_string())
            .collect();
        std::fs::write(format!("{path}.out"), text.join("\n")).unwrap();
        return;
    }
    let fmu = Fmu3::cs(ModelKind::RpSystem);
    fmu.init();
    steps(&fmu, 0, 300);
    let s = get_state(&fmu);
    let bytes = serialize(&fmu, s);
    let mine: Vec<String> = steps(&fmu, 300, 600)
        .iter()
        .flatten()
        .map(|v| v.to_bits().to_string())
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("state.bin");
    std::fs::write(&path, &bytes).unwrap();
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "fmi3_serialized_state_resumes_in_a_fresh_process",
            "--test-threads",
            "1",
        ])
        .env("RP_FMU3_CHILD_STATE", &path)
        .status()
        .unwrap();
    assert!(status.success());
    let theirs = std::fs::read_to_string(format!("{}.out", path.display())).unwrap();
    assert_eq!(theirs.lines().collect::<Vec<_>>(), mine);
}

/// RPSystem's continuous states: the drive's six, the servo's three integral terms, the arm's
/// 2 x 6 (arrays of the maximum size).
const NX_SYSTEM: usize = 21;

/// ME RPSystem in Continuous-Time Mode at a generic state, supply external.
fn me_at_generic_point() -> (Fmu3, Vec<f64>) {
    let fmu = Fmu3::me(ModelKind::RpSystem, true);
    let mode = fmu.vr("supply.mode");
    unsafe {
        assert_eq!(fmi3SetInt64(fmu.c, &mode, 1, &4, 1), fmi3OK);
    }
    fmu.init();
    unsafe { assert_eq!(fmi3EnterContinuousTimeMode(fmu.c), fmi3OK) };
    let x: Vec<f64> = (0..NX_SYSTEM)
        .map(|i| 0.01 * (1.0 + i as f64) * if i % 2 == 0 { 1.0 } else { -0.7 })
        .collect();
    unsafe {
        assert_eq!(
            fmi3SetContinuousStates(fmu.c, x.as_ptr(), NX_SYSTEM),
            fmi3OK
        )
    };
    for (n, v) in [
        ("supply.u_a", 3.0),
        ("supply.u_b", -1.0),
        ("supply.u_c", -2.0),
        ("slider.F_ext", 0.7),
    ] {
        assert_eq!(fmu.set(n, v), fmi3OK);
    }
    (fmu, x)
}

fn derivatives(fmu: &Fmu3) -> Vec<f64> {
    let mut dx = vec![0.0; NX_SYSTEM];
    unsafe {
        assert_eq!(
            fmi3GetContinuousStateDerivatives(fmu.c, dx.as_mut_ptr(), NX_SYSTEM),
            fmi3OK
        )
    };
    dx
}

#[test]
fn directional_and_adjoint_derivatives_agree_with_central_differences() {
    let (fmu, x) = me_at_generic_point();
    // Knowns: every state variable (arrays whole); unknowns: every derivative.
    let knowns: Vec<u32> = [
        "motor.i_a",
        "motor.i_b",
        "screw.twist",
        "motor.speed",
        "slider.x",
        "slider.v",
        "servo.z_d",
        "servo.z_q",
        "servo.z_w",
        "arm.q",
        "arm.qd",
    ]
    .iter()
    .map(|n| fmu.vr(n))
    .collect();
    let unknowns: Vec<u32> = [
        "der(motor.i_a)",
        "der(motor.i_b)",
        "der(screw.twist)",
        "der(motor.speed)",
        "der(slider.x)",
        "der(slider.v)",
        "der(servo.z_d)",
        "der(servo.z_q)",
        "der(servo.z_w)",
        "der(arm.q)",
        "der(arm.qd)",
    ]
    .iter()
    .map(|n| fmu.vr(n))
    .collect();
    // Column j of the Jacobian, three ways.
    let mut jac = vec![vec![0.0; NX_SYSTEM]; NX_SYSTEM];
    for j in 0..NX_SYSTEM {
        let mut seed = [0.0; NX_SYSTEM];
        seed[j] = 1.0;
        let mut col = vec![0.0; NX_SYSTEM];
        let st = unsafe {
            fmi3GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                NX_SYSTEM,
                col.as_mut_ptr(),
                NX_SYSTEM,
            )
        };
        assert_eq!(st, fmi3OK, "{:?}", fmu.log.take());
        let h = 1e-5 * x[j].abs().max(1e-2);
        let mut xp = x.clone();
        xp[j] += h;
        unsafe { fmi3SetContinuousStates(fmu.c, xp.as_ptr(), NX_SYSTEM) };
        let dp = derivatives(&fmu);
        xp[j] -= 2.0 * h;
        unsafe { fmi3SetContinuousStates(fmu.c, xp.as_ptr(), NX_SYSTEM) };
        let dm = derivatives(&fmu);
        unsafe { fmi3SetContinuousStates(fmu.c, x.as_ptr(), NX_SYSTEM) };
        for i in 0..NX_SYSTEM {
            let fd = (dp[i] - dm[i]) / (2.0 * h);
            // Truncation (h²) and rounding (eps |f| / h) errors of the central difference.
            let rounding = 1e3 * f64::EPSILON * (dp[i].abs() + dm[i].abs()) / h;
            let scale = col[i].abs().max(fd.abs());
            assert!(
                (col[i] - fd).abs() <= 1e-6 * scale + rounding,
                "d{i}/dx{j}: exact {} fd {fd}",
                col[i]
            );
            jac[i][j] = col[i];
        }
    }
    // Adjoint: row combination seedᵀ J equals the transposed product of the exact Jacobian.
    let w: Vec<f64> = (0..NX_SYSTEM).map(|i| 0.3 + 0.1 * i as f64).collect();
    let mut sens = vec![0.0; NX_SYSTEM];
    let st = unsafe {
        fmi3GetAdjointDerivative(
            fmu.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            w.as_ptr(),
            NX_SYSTEM,
            sens.as_mut_ptr(),
            NX_SYSTEM,
        )
    };
    assert_eq!(st, fmi3OK);
    for j in 0..NX_SYSTEM {
        let want: f64 = (0..NX_SYSTEM).map(|i| w[i] * jac[i][j]).sum();
        assert!(
            (sens[j] - want).abs() <= 1e-12 * want.abs().max(1.0),
            "adjoint {j}: {} vs {want}",
            sens[j]
        );
    }
    // Wrong lengths are refused with the expected count.
    let st = unsafe {
        fmi3GetAdjointDerivative(
            fmu.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            w.as_ptr(),
            8,
            sens.as_mut_ptr(),
            18,
        )
    };
    assert_eq!(st, fmi3Error);
    assert!(fmu.logged("nSeed is 8"));
}

#[test]
fn variable_dependencies_follow_the_probed_pattern() {
    let fmu = Fmu3::cs(ModelKind::RpSystem);
    let a = fmu.vr("slider.a");
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies(fmu.c, a, &mut n) },
        fmi3OK
    );
    assert!(n > 0);
    let mut ed = vec![9usize; n];
    let mut ind = vec![0u32; n];
    let mut ei = vec![9usize; n];
    let mut kinds = vec![0; n];
    let st = unsafe {
        fmi3GetVariableDependencies(
            fmu.c,
            a,
            ed.as_mut_ptr(),
            ind.as_mut_ptr(),
            ei.as_mut_ptr(),
            kinds.as_mut_ptr(),
            n,
        )
    };
    assert_eq!(st, fmi3OK);
    // The one direct feedthrough: slider.a on slider.F_ext, fixed.
    let f = fmu.vr("slider.F_ext");
    let k = ind
        .iter()
        .position(|v| *v == f)
        .expect("slider.a depends on slider.F_ext");
    assert_eq!((ed[k], ei[k], kinds[k]), (0, 0, fmi3Fixed));
    // Element indices of an array: der(arm.qd) element i depends on arm.q element i.
    let dqd = fmu.vr("der(arm.qd)");
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies(fmu.c, dqd, &mut n) },
        fmi3OK
    );
    let (mut ed, mut ind, mut ei, mut kinds) =
        (vec![0usize; n], vec![0u32; n], vec![0usize; n], vec![0; n]);
    unsafe {
        fmi3GetVariableDependencies(
            fmu.c,
            dqd,
            ed.as_mut_ptr(),
            ind.as_mut_ptr(),
            ei.as_mut_ptr(),
            kinds.as_mut_ptr(),
            n,
        )
    };
    let q = fmu.vr("arm.q");
    for e in 1..=6 {
        assert!(
            (0..n).any(|k| ed[k] == e && ind[k] == q && ei[k] == e),
            "der(arm.qd)[{e}] on arm.q[{e}]"
        );
    }
    // A wrong count is refused.
    let st = unsafe {
        fmi3GetVariableDependencies(
            fmu.c,
            dqd,
            ed.as_mut_ptr(),
            ind.as_mut_ptr(),
            ei.as_mut_ptr(),
            kinds.as_mut_ptr(),
            n - 1,
        )
    };
    assert_eq!(st, fmi3Error);
}

fn ramp(fmu: &Fmu3) {
    let mode = fmu.vr("supply.mode");
    assert_eq!(unsafe { fmi3SetInt64(fmu.c, &mode, 1, &2, 1) }, fmi3OK);
    assert_eq!(fmu.set("supply.t_ramp", 0.0105), fmi3OK);
}

fn update_discrete_states(fmu: &Fmu3) -> Option<f64> {
    let (mut a, mut b, mut c, mut d, mut e, mut t) = (9u8, 9u8, 9u8, 9u8, 9u8, 0.0);
    let st =
        unsafe { fmi3UpdateDiscreteStates(fmu.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t) };
    assert_eq!(st, fmi3OK, "{:?}", fmu.log.take());
    assert_eq!((a, b, c), (0, 0, 0));
    (e != 0).then_some(t)
}

#[test]
fn event_mode_reports_the_ramp_end_with_and_without_early_return() {
    for early in [false, true] {
        let fmu = Fmu3::cs_with(
            ModelKind::RpDrive,
            CsOptions {
                logging_on: true,
                event_mode_used: true,
                early_return_allowed: early,
                intermediate: None,
            },
        );
        ramp(&fmu);
        fmu.init();
        assert_eq!(update_discrete_states(&fmu), Some(0.0105));
        unsafe { assert_eq!(fmi3EnterStepMode(fmu.c), fmi3OK) };
        let mut t = 0.0;
        let mut events = vec![];
        while t < 0.03 - 1e-12 {
            let (st, [event, term, was_early], last) = fmu.step(t, (0.03f64 - t).min(H));
            assert_eq!(st, fmi3OK);
            assert!(!term);
            assert_eq!(was_early, early && event);
            if event {
                events.push(last);
                unsafe { assert_eq!(fmi3EnterEventMode(fmu.c), fmi3OK) };
                assert_eq!(update_discrete_states(&fmu), None);
                unsafe { assert_eq!(fmi3EnterStepMode(fmu.c), fmi3OK) };
            }
            t = last;
        }
        let want = if early { 0.0105 } else { 0.011 };
        assert_eq!(events.len(), 1, "{events:?}");
        assert!(
            (events[0] - want).abs() < 1e-12,
            "event reported at {}",
            events[0]
        );
    }
    // Without eventModeUsed, EnterEventMode is an error.
    let fmu = Fmu3::cs(ModelKind::RpDrive);
    fmu.init();
    assert_eq!(unsafe { fmi3EnterEventMode(fmu.c) }, fmi3Error);
    assert!(fmu.logged("eventModeUsed = false"));
}

#[test]
fn model_exchange_has_the_ramp_end_as_time_event() {
    let fmu = Fmu3::me(ModelKind::RpSystem, true);
    ramp(&fmu);
    fmu.init();
    assert_eq!(update_discrete_states(&fmu), Some(0.0105));
    let mut n = 0;
    unsafe {
        assert_eq!(fmi3GetNumberOfContinuousStates(fmu.c, &mut n), fmi3OK);
        assert_eq!(n, NX_SYSTEM);
        assert_eq!(fmi3EnterContinuousTimeMode(fmu.c), fmi3OK);
        assert_eq!(fmi3SetTime(fmu.c, 0.0105), fmi3OK);
        assert_eq!(fmi3EnterEventMode(fmu.c), fmi3OK);
    }
    assert_eq!(update_discrete_states(&fmu), None);
    // A co-simulation function on a model-exchange instance is refused.
    assert_eq!(fmu.step(0.0, H).0, fmi3Error);
    assert!(fmu.logged("a co-simulation function"));
}

/// What the intermediate-update callback saw, and what it asks for.
#[derive(Default)]
struct Seen {
    times: Vec<f64>,
    request_at: Option<f64>,
}

unsafe extern "C" fn on_update(
    env: *mut c_void,
    t: f64,
    _set: u8,
    _get: u8,
    finished: u8,
    can_return_early: u8,
    requested: *mut u8,
    requested_time: *mut f64,
) {
    // The environment is the harness's log; what the callback saw travels in SEEN.
    let _ = env;
    // SAFETY: set by the one test that installs this callback, before it steps.
    let seen = unsafe { &mut *SEEN };
    assert_eq!(finished, 1);
    seen.times.push(t);
    if let Some(at) = seen.request_at {
        if can_return_early != 0 && t >= at {
            unsafe {
                *requested = 1;
                *requested_time = t;
            }
        }
    }
}

static mut SEEN: *mut Seen = ptr::null_mut();

#[test]
fn intermediate_update_sees_every_internal_step_and_early_return_is_honoured() {
    let mut seen = Box::new(Seen::default());
    unsafe { SEEN = &mut *seen };
    let fmu = Fmu3::cs_with(
        ModelKind::RpSystem,
        CsOptions {
            logging_on: true,
            event_mode_used: false,
            early_return_allowed: true,
            intermediate: Some(on_update),
        },
    );
    fmu.init();
    let (st, [event, _, early], last) = fmu.step(0.0, 0.01);
    assert_eq!(st, fmi3OK, "{:?}", fmu.log.take());
    assert!(!event && !early);
    assert_eq!(last, 0.01);
    assert!(seen.times.len() > 3, "{:?}", seen.times);
    assert!(seen.times.windows(2).all(|w| w[0] < w[1]));
    assert_eq!(*seen.times.last().unwrap(), 0.01);
    // The importer asks to stop at the first internal step after 0.012.
    seen.times.clear();
    seen.request_at = Some(0.012);
    let (st, [_, _, early], last) = fmu.step(0.01, 0.01);
    assert_eq!(st, fmi3OK);
    assert!(early);
    assert!((0.012..0.02).contains(&last), "{last}");
    // The next step starts at lastSuccessfulTime.
    seen.request_at = None;
    assert_eq!(fmu.step(last, 0.02 - last).0, fmi3OK);
    unsafe { SEEN = ptr::null_mut() };
}

/// One cycle of the memory workload: instantiate (CS, CS with Event Mode and intermediate
/// update, or ME), run, save, overwrite, serialize, deserialize and restore states, take the
/// error paths, refused instantiations, free.
fn workload_cycle(i: usize) {
    // Every model with every interface over 15 cycles.
    let kind = ModelKind::ALL[i % ModelKind::ALL.len()];
    let fmu = match i % 3 {
        0 => Fmu3::cs(kind),
        1 => Fmu3::cs_with(
            kind,
            CsOptions {
                logging_on: i.is_multiple_of(2),
                event_mode_used: true,
                early_return_allowed: true,
                intermediate: Some(count_updates),
            },
        ),
        _ => Fmu3::me(kind, i.is_multiple_of(2)),
    };
    let c = fmu.c;
    // Friction and stops on in some cycles of Event Mode with early return: the steps stop at
    // a breakaway and a contact and go through Event Mode (the mode and the located crossings
    // under memcheck too). The stop is 1 um ahead: the 30 Hz start moves the slider 2.4 um in
    // the 2.2 ms the steps cover.
    let switched = i % 3 == 1 && i % 4 == 1 && kind != ModelKind::FlexibleArm;
    if switched {
        for (name, v) in [
            ("slider.F_s", 0.5),
            ("slider.F_c", 0.3),
            ("slider.x_max", 1e-6),
        ] {
            assert_eq!(fmu.set(name, v), fmi3OK);
        }
        let stops = fmu.vr("slider.stops");
        assert_eq!(
            unsafe { fmi3SetBoolean(c, &stops, 1, &fmi3True, 1) },
            fmi3OK
        );
    }
    fmu.init();
    unsafe {
        if i % 3 == 2 {
            let n = rp_fmu::variables::state_indices(kind).len();
            let mut x = vec![0.0; n];
            assert_eq!(fmi3EnterContinuousTimeMode(c), fmi3OK);
            assert_eq!(fmi3GetContinuousStates(c, x.as_mut_ptr(), n), fmi3OK);
            assert_eq!(fmi3SetTime(c, 1e-4), fmi3OK);
            assert_eq!(fmi3SetContinuousStates(c, x.as_ptr(), n), fmi3OK);
            assert_eq!(
                fmi3GetContinuousStateDerivatives(c, x.as_mut_ptr(), n),
                fmi3OK
            );
        } else {
            if i % 3 == 1 {
                assert_eq!(fmi3EnterStepMode(c), fmi3OK);
            }
            assert_eq!(fmu.step(0.0, 1e-4).0, fmi3OK);
            assert_eq!(fmu.step(1e-4, 1e-4).0, fmi3OK);
            let mut t = 2e-4;
            let mut events = 0;
            while switched && t < 2.2e-3 - 1e-12 {
                let (st, [handling, _, early], last) = fmu.step(t, 2.2e-3 - t);
                assert_eq!(st, fmi3OK);
                if handling {
                    assert!(early || last >= 2.2e-3 - 1e-12);
                    events += 1;
                    assert_eq!(fmi3EnterEventMode(c), fmi3OK);
                    let (mut again, mut b, mut d, mut e, mut f, mut te) =
                        (fmi3True, 0u8, 0u8, 0u8, 0u8, 0.0);
                    while again == fmi3True {
                        let st = fmi3UpdateDiscreteStates(
                            c, &mut again, &mut b, &mut d, &mut e, &mut f, &mut te,
                        );
                        assert_eq!(st, fmi3OK);
                    }
                    assert_eq!(fmi3EnterStepMode(c), fmi3OK);
                }
                t = last;
            }
            assert!(!switched || events >= 2, "{kind:?}: {events} events");
        }
        let mut s = get_state(&fmu);
        assert_eq!(fmi3GetFMUState(c, &mut s), fmi3OK);
        let bytes = serialize(&fmu, s);
        let mut s2: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut s2),
            fmi3OK
        );
        assert_eq!(
            fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut s2),
            fmi3OK
        );
        assert_eq!(fmi3SetFMUState(c, s2), fmi3OK);
        let mut none: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len() / 2, &mut none),
            fmi3Error
        );
        assert!(none.is_null());
        assert_eq!(fmi3Reset(c), fmi3OK);
        assert_eq!(fmi3FreeFMUState(c, &mut s), fmi3OK);
        let mut v = 0.0;
        assert_eq!(fmi3GetFloat64(c, &99_999, 1, &mut v, 1), fmi3Error);
        assert_eq!(fmi3Reset(c), fmi3OK);
        assert_eq!(fmi3ActivateModelPartition(c, 0, 0.0), fmi3Error);
        assert_eq!(fmi3Reset(c), fmi3OK);
        // s2 is left to fmi3FreeInstance.
        let bad = fmi3InstantiateCoSimulation(
            c"x".as_ptr(),
            c"{bad}".as_ptr(),
            ptr::null(),
            0,
            1,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        );
        assert!(bad.is_null());
    }
    drop(fmu);
}

unsafe extern "C" fn count_updates(
    _env: *mut c_void,
    _t: f64,
    _set: u8,
    _get: u8,
    _finished: u8,
    _can_return_early: u8,
    _requested: *mut u8,
    _requested_time: *mut f64,
) {
}

/// Run by tests/valgrind.sh under memcheck; RP_FMU_VALGRIND_CYCLES sets the count.
#[test]
#[ignore = "run under valgrind by tests/valgrind.sh"]
fn valgrind_workload_fmi3() {
    let n: usize = std::env::var("RP_FMU_VALGRIND_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000);
    for i in 0..n {
        workload_cycle(i);
    }
    println!("valgrind workload (FMI 3.0): {n} cycles done");
}

/// The same workload without valgrind, fewer cycles, so that it always runs.
#[test]
fn memory_workload_fmi3() {
    for i in 0..300 {
        workload_cycle(i);
    }
}
