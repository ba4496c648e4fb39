//! The optional FMI 2.0 capabilities, through the C ABI: FMU state, serialization, directional
//! derivatives, input and output derivatives, model exchange.

mod common;

use common::{deserialize, get_state, serialize, Fmu};
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::exports::*;
use rp_fmu::variables::{self, Causality, ModelKind};
use std::ptr;

const H: f64 = 1e-3;

fn outputs(fmu: &Fmu) -> Vec<f64> {
    let vrs: Vec<u32> = variables::variables(fmu.kind)
        .filter(|v| v.causality == Causality::Output && v.ty == variables::Type::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
        fmi2OK
    );
    out
}

fn steps(fmu: &Fmu, from: usize, to: usize) -> Vec<Vec<f64>> {
    (from..to)
        .map(|k| {
            assert_eq!(fmu.step(k as f64 * H, H), fmi2OK, "{:?}", fmu.log.take());
            outputs(fmu)
        })
        .collect()
}

#[test]
fn restored_state_continues_bit_identically() {
    restored_state_continues_bit_identically_with(&[]);
}

#[test]
fn restored_state_continues_bit_identically_with_the_ripple_sources() {
    // The ripple's parameters travel in the state (format 6): the servo with every source, so
    // that the dead time and the sensors act too.
    restored_state_continues_bit_identically_with(&[
        ("motor.psi_5", 0.03),
        ("motor.psi_7", 0.01),
        ("motor.T_cog", 0.013),
        ("inverter.t_dead", 2e-6),
        ("inverter.f_sw", 8e3),
        ("inverter.i_band", 0.1),
        ("servo.i_offset_a", 0.02),
        ("servo.i_offset_b", -0.01),
        ("servo.i_gain_b", 0.01),
    ]);
}

fn restored_state_continues_bit_identically_with(set: &[(&str, f64)]) {
    for kind in ModelKind::ALL {
        let fmu = Fmu::new(kind);
        if kind != ModelKind::FlexibleArm && !set.is_empty() {
            assert_eq!(fmu.set_int("supply.mode", 5), fmi2OK);
            assert_eq!(fmu.set_int("motor.n_cog", 36), fmi2OK);
            for (name, v) in set {
                assert_eq!(fmu.set(name, *v), fmi2OK, "{name}");
            }
        }
        fmu.init();
        steps(&fmu, 0, 400);
        let saved = get_state(&fmu);
        let first = steps(&fmu, 400, 1000);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, fmi2OK);
        assert!((fmu.time() - 0.4).abs() < 1e-12);
        let again = steps(&fmu, 400, 1000);
        assert_eq!(first, again, "{kind:?}: outputs after restore differ");
        let mut s = saved;
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, fmi2OK);
        assert!(s.is_null());
    }
}

#[test]
fn a_state_saved_inside_a_spanning_step_continues_bit_identically() {
    // At a 1e-4 s communication step the integrator's natural steps span several
    // communication points (tests/integrator.rs shows it ahead of t at most of them), so the
    // state is saved with the integrator part-way through a step: its own time, state, first
    // stage and dense output must travel with it, through fmi2SetFMUstate and serialization.
    let h = 1e-4;
    let run = |fmu: &Fmu, from: usize, to: usize| -> Vec<Vec<f64>> {
        (from..to)
            .map(|k| {
                assert_eq!(fmu.step(k as f64 * h, h), fmi2OK, "{:?}", fmu.log.take());
                outputs(fmu)
            })
            .collect()
    };
    for kind in [ModelKind::RpSystem, ModelKind::RpDrive] {
        for method in [1, 2] {
            let straight = Fmu::new(kind);
            assert_eq!(straight.set_int("solver.method", method), fmi2OK);
            straight.init();
            let reference = run(&straight, 0, 600);
            let fmu = Fmu::new(kind);
            assert_eq!(fmu.set_int("solver.method", method), fmi2OK);
            fmu.init();
            run(&fmu, 0, 123);
            let saved = get_state(&fmu);
            let bytes = serialize(&fmu, saved);
            let first = run(&fmu, 123, 600);
            assert_eq!(
                first,
                reference[123..],
                "{kind:?}/{method}: saving changed the run"
            );
            assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, fmi2OK);
            let again = run(&fmu, 123, 600);
            assert_eq!(
                first, again,
                "{kind:?}/{method}: outputs after restore differ"
            );
            let fresh = Fmu::new(kind);
            assert_eq!(fresh.set_int("solver.method", method), fmi2OK);
            fresh.init();
            let (status, state) = deserialize(&fresh, &bytes);
            assert_eq!(status, fmi2OK);
            assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, state) }, fmi2OK);
            let resumed = run(&fresh, 123, 600);
            assert_eq!(
                first, resumed,
                "{kind:?}/{method}: deserialized run differs"
            );
        }
    }
}

#[test]
fn a_master_rolls_back_a_step_and_redoes_it_smaller() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    fmu.init();
    steps(&fmu, 0, 10);
    let mut saved = get_state(&fmu);
    assert_eq!(fmu.step(0.01, 0.02), fmi2OK);
    let big = fmu.get("motor.speed");
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, fmi2OK);
    for k in 0..4 {
        assert_eq!(fmu.step(0.01 + k as f64 * 5e-3, 5e-3), fmi2OK);
    }
    assert!((fmu.time() - 0.03).abs() < 1e-12);
    assert!((fmu.get("motor.speed") - big).abs() < 1e-4 * big.abs().max(1.0));
    // Get into an existing state object overwrites it in place.
    let before = saved;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut saved) }, fmi2OK);
    assert_eq!(saved, before);
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut saved) }, fmi2OK);
}

#[test]
fn state_functions_work_in_every_state_and_restore_the_state_machine() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    let mut at_instantiated = get_state(&fmu);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    let mut at_init = get_state(&fmu);
    unsafe { fmi2ExitInitializationMode(fmu.c) };
    steps(&fmu, 0, 5);
    unsafe { fmi2Terminate(fmu.c) };
    let mut at_terminated = get_state(&fmu);
    // From the error state, a saved state is the way back.
    assert_eq!(fmu.step(0.0, H), fmi2Error);
    fmu.log.take();
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, at_init) }, fmi2OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2OK);
    steps(&fmu, 0, 5);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, at_instantiated) }, fmi2OK);
    assert_eq!(
        unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) },
        fmi2OK
    );
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, at_terminated) }, fmi2OK);
    assert_eq!(fmu.step(5.0 * H, H), fmi2Error);
    fmu.expect_log("illegal call sequence");
    for s in [&mut at_instantiated, &mut at_init, &mut at_terminated] {
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, s) }, fmi2OK);
    }
    // A state of another instance, a freed one, or any other pointer is refused, not followed.
    let other = Fmu::new(ModelKind::RpSystem);
    let mut foreign = get_state(&other);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, foreign) }, fmi2Error);
    fmu.expect_log("is not an FMU state of this instance");
    unsafe { fmi2Reset(fmu.c) };
    let mut freed = get_state(&fmu);
    let stale = freed;
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut freed) }, fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, stale) }, fmi2Error);
    fmu.expect_log("or was freed");
    unsafe { fmi2Reset(fmu.c) };
    assert_eq!(
        unsafe { fmi2SetFMUstate(fmu.c, 0x1234 as fmi2FMUstate) },
        fmi2Error
    );
    // States the importer never freed go with the instance (valgrind: tests/valgrind.sh).
    let _leaked = get_state(&fmu);
    assert_eq!(unsafe { fmi2FreeFMUstate(other.c, &mut foreign) }, fmi2OK);
    assert_eq!(
        unsafe { fmi2SetFMUstate(fmu.c, ptr::null_mut()) },
        fmi2Error
    );
}

#[test]
fn serialized_state_resumes_in_a_fresh_process() {
    // The same test binary plays both parts: the parent serializes at 0.4 s, a child process
    // deserializes into a fresh instance and continues; both write the outputs they see.
    if let Ok(path) = std::env::var("RP_FMU_CHILD_STATE") {
        let bytes = std::fs::read(&path).unwrap();
        let fmu = Fmu::new(ModelKind::RpSystem);
        let (st, mut s) = deserialize(&fmu, &bytes);
        assert_eq!(st, fmi2OK, "{:?}", fmu.log.take());
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, fmi2OK);
        unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
        let rows = steps(&fmu, 400, 1000);
        let text: Vec<String> = rows
            .iter()
            .flatten()
            .map(|v| v.to_bits().to_string())
            .collect();
        std::fs::write(format!("{path}.out"), text.join("\n")).unwrap();
        return;
    }
    let fmu = Fmu::new(ModelKind::RpSystem);
    assert_eq!(fmu.set("supply.f", 50.0), fmi2OK);
    fmu.init();
    steps(&fmu, 0, 400);
    let mut s = get_state(&fmu);
    let bytes = serialize(&fmu, s);
    unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
    let mine: Vec<String> = steps(&fmu, 400, 1000)
        .iter()
        .flatten()
        .map(|v| v.to_bits().to_string())
        .collect();
    let dir = std::env::temp_dir().join(format!("rp-fmu-state-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("state.bin");
    std::fs::write(&path, &bytes).unwrap();
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "serialized_state_resumes_in_a_fresh_process",
            "--test-threads",
            "1",
        ])
        .env("RP_FMU_CHILD_STATE", &path)
        .status()
        .unwrap();
    assert!(status.success());
    let theirs = std::fs::read_to_string(format!("{}.out", path.display())).unwrap();
    assert_eq!(
        theirs.lines().collect::<Vec<_>>(),
        mine,
        "the resumed run differs"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_serialized_states_are_refused_and_nothing_is_half_restored() {
    let fmu = Fmu::new(ModelKind::FlexibleArm);
    fmu.init();
    steps(&fmu, 0, 50);
    let mut s = get_state(&fmu);
    let bytes = serialize(&fmu, s);
    let good = outputs(&fmu);
    let mut cases: Vec<(String, Vec<u8>)> = vec![];
    for n in [0, 1, 8, 13, 40, bytes.len() / 2, bytes.len() - 1] {
        cases.push((format!("truncated to {n}"), bytes[..n].to_vec()));
    }
    for i in (0..bytes.len()).step_by(7) {
        let mut b = bytes.clone();
        b[i] ^= 0x10;
        cases.push((format!("bit flipped at {i}"), b));
    }
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let garbage: Vec<u8> = (0..bytes.len())
        .map(|_| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed as u8
        })
        .collect();
    cases.push(("random bytes".into(), garbage));
    let other = Fmu::new(ModelKind::RpDrive);
    let mut os = get_state(&other);
    cases.push(("a state of RPDrive".into(), serialize(&other, os)));
    unsafe { fmi2FreeFMUstate(other.c, &mut os) };
    for (what, b) in &cases {
        let (st, out) = deserialize(&fmu, b);
        assert_eq!(st, fmi2Error, "{what}");
        assert!(out.is_null(), "{what}");
        let msgs = fmu.log.take();
        assert!(
            msgs.iter()
                .any(|m| m.text.contains("fmi2DeSerializeFMUstate")),
            "{what}: {msgs:?}"
        );
        // The instance itself was not touched: restore the good state and carry on.
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, fmi2OK);
        assert_eq!(outputs(&fmu), good, "{what}");
    }
    unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
}

/// Central-difference check of one Jacobian column.
fn check_column(label: &str, exact: &[f64], plus: &[f64], minus: &[f64], eps: f64) {
    for (k, e) in exact.iter().enumerate() {
        let fd = (plus[k] - minus[k]) / (2.0 * eps);
        let scale = e.abs().max(fd.abs()).max(1e-9);
        // The central difference's own rounding error: some ulps of the function over 2 eps
        // (arm.a_tip adds modal accelerations of 3e7 m/s^2 into 5e6 at this generic point,
        // whose modal coordinates are absurd for the arm: 64 ulps, not 8).
        let rounding = 64.0 * f64::EPSILON * plus[k].abs().max(minus[k].abs()) / (2.0 * eps);
        assert!(
            (e - fd).abs() <= 1e-6 * scale + rounding + 1e-12,
            "{label}, row {k}: exact {e}, central difference {fd}"
        );
    }
}

#[test]
fn directional_derivatives_match_central_differences_model_exchange() {
    directional_derivatives_match_central_differences(&[], 1e-6);
}

#[test]
fn directional_derivatives_match_central_differences_with_the_ripple_sources() {
    // The flux harmonics and the cogging on the external supply (the dead time and the
    // sensors act in the servo: tests/servo.rs checks its derivatives with them too).
    // The 7th harmonic and the 24 cogging periods turn 7 p and 24 times faster with the rotor
    // angle than the fundamental: a finer difference keeps its truncation error below 1e-6,
    // and the slider stands near 0 so that the rotor angle (twist + 2 pi x / lead) keeps the
    // small steps in its rounding.
    directional_derivatives_match_central_differences(
        &[
            ("motor.psi_5", 0.04),
            ("motor.psi_7", -0.02),
            ("motor.T_cog", 0.05),
        ],
        1e-7,
    );
}

/// Every column of the exact Jacobian (fmi2GetDirectionalDerivative) against central
/// differences at a generic point (steps `rel` times each value), with the parameters `set` on
/// the models with a motor.
fn directional_derivatives_match_central_differences(set: &[(&str, f64)], rel: f64) {
    for kind in ModelKind::ALL {
        let fmu = Fmu::new_me(kind);
        if kind != ModelKind::FlexibleArm {
            assert_eq!(fmu.set_int("supply.mode", 4), fmi2OK);
            for (name, v) in set {
                assert_eq!(fmu.set(name, *v), fmi2OK, "{name}");
            }
        }
        fmu.init();
        unsafe { fmi2EnterContinuousTimeMode(fmu.c) };
        let states: Vec<u32> = variables::variables(kind)
            .filter(|v| matches!(v.slot, variables::Slot::Derivative(_)))
            .map(|v| v.vr)
            .collect();
        let nx = states.len();
        // A generic point: every state and input non-zero.
        let mut x0: Vec<f64> = (0..nx).map(|i| 0.3 + 0.1 * i as f64).collect();
        if !set.is_empty() && kind != ModelKind::FlexibleArm {
            x0[rp_fmu::model::system::ix::X] = 0.01;
        }
        assert_eq!(
            unsafe { fmi2SetContinuousStates(fmu.c, x0.as_ptr(), nx) },
            fmi2OK,
            "{:?}",
            fmu.log.take()
        );
        assert_eq!(unsafe { fmi2SetTime(fmu.c, 0.0123) }, fmi2OK);
        let inputs: Vec<u32> = variables::variables(kind)
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.vr)
            .collect();
        for (k, vr) in inputs.iter().enumerate() {
            let v = 1.5 + k as f64;
            assert_eq!(unsafe { fmi2SetReal(fmu.c, vr, 1, &v) }, fmi2OK);
        }
        let unknowns: Vec<u32> = states
            .iter()
            .copied()
            .chain(
                variables::variables(kind)
                    .filter(|v| v.causality == Causality::Output && v.ty == variables::Type::Real)
                    .map(|v| v.vr),
            )
            .collect();
        let eval = |x: &[f64]| -> Vec<f64> {
            unsafe { fmi2SetContinuousStates(fmu.c, x.as_ptr(), nx) };
            let mut dx = vec![0.0; nx];
            assert_eq!(
                unsafe { fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), nx) },
                fmi2OK
            );
            dx.extend(outputs(&fmu));
            dx
        };
        // Columns for the states.
        let mut state_vars: Vec<&variables::Variable> = variables::variables(kind)
            .filter(|v| variables::state_index(v.slot).is_some())
            .collect();
        state_vars.sort_by_key(|v| variables::state_index(v.slot));
        let state_vars: Vec<u32> = state_vars.iter().map(|v| v.vr).collect();
        assert_eq!(state_vars.len(), nx);
        for j in 0..nx {
            let eps = rel * x0[j].abs().max(1e-3);
            let mut xp = x0.clone();
            xp[j] += eps;
            let mut xm = x0.clone();
            xm[j] -= eps;
            let (plus, minus) = (eval(&xp), eval(&xm));
            unsafe { fmi2SetContinuousStates(fmu.c, x0.as_ptr(), nx) };
            let mut exact = vec![0.0; unknowns.len()];
            let st = unsafe {
                fmi2GetDirectionalDerivative(
                    fmu.c,
                    unknowns.as_ptr(),
                    unknowns.len(),
                    &state_vars[j],
                    1,
                    &1.0,
                    exact.as_mut_ptr(),
                )
            };
            assert_eq!(st, fmi2OK, "{:?}", fmu.log.take());
            check_column(&format!("{kind:?} d/dx{j}"), &exact, &plus, &minus, eps);
        }
        // Columns for the inputs.
        for (k, vr) in inputs.iter().enumerate() {
            let u0 = 1.5 + k as f64;
            let eps = rel * u0;
            let at = |u: f64| {
                unsafe { fmi2SetReal(fmu.c, vr, 1, &u) };
                eval(&x0)
            };
            let (plus, minus) = (at(u0 + eps), at(u0 - eps));
            at(u0);
            let mut exact = vec![0.0; unknowns.len()];
            let st = unsafe {
                fmi2GetDirectionalDerivative(
                    fmu.c,
                    unknowns.as_ptr(),
                    unknowns.len(),
                    vr,
                    1,
                    &1.0,
                    exact.as_mut_ptr(),
                )
            };
            assert_eq!(st, fmi2OK);
            check_column(&format!("{kind:?} d/du{k}"), &exact, &plus, &minus, eps);
        }
        // A parameter is not a known.
        let p = fmu.vr(if kind == ModelKind::FlexibleArm {
            "arm.E"
        } else {
            "motor.R"
        });
        let mut out = 0.0;
        assert_eq!(
            unsafe { fmi2GetDirectionalDerivative(fmu.c, &unknowns[0], 1, &p, 1, &1.0, &mut out) },
            fmi2Error
        );
        fmu.expect_log("neither an input nor a continuous state");
    }
}

#[test]
fn cs_directional_derivative_of_the_feedthrough() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    fmu.init();
    steps(&fmu, 0, 20);
    let (a, f) = (fmu.vr("slider.a"), fmu.vr("slider.F_arm"));
    let mut d = 0.0;
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &a, 1, &f, 1, &1.0, &mut d) },
        fmi2OK
    );
    // d a / d F = 1 / (m_s + m_payload).
    assert!((d - 1.0 / 1.5).abs() < 1e-15, "{d}");
}

#[test]
fn output_derivatives_predict_the_next_steps() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    fmu.init_tol(1e-11);
    steps(&fmu, 0, 30);
    let names = [
        "motor.speed",
        "slider.v",
        "arm.w_tip",
        "motor.i_a",
        "motor.torque",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| fmu.vr(n)).collect();
    let orders = vec![1; vrs.len()];
    let mut d = vec![0.0; vrs.len()];
    assert_eq!(
        unsafe {
            fmi2GetRealOutputDerivatives(
                fmu.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                d.as_mut_ptr(),
            )
        },
        fmi2OK
    );
    let get = |f: &Fmu| names.iter().map(|n| f.get(n)).collect::<Vec<f64>>();
    let y0 = get(&fmu);
    // Second-order one-sided difference from the next two steps: error O(h^2).
    let h = 1e-6;
    assert_eq!(fmu.step(0.03, h), fmi2OK);
    let y1 = get(&fmu);
    assert_eq!(fmu.step(0.03 + h, h), fmi2OK);
    let y2 = get(&fmu);
    for k in 0..vrs.len() {
        let fd = (-3.0 * y0[k] + 4.0 * y1[k] - y2[k]) / (2.0 * h);
        assert!(
            (fd - d[k]).abs() < 1e-4 * d[k].abs().max(1e-9),
            "{}: derivative {}, from the next steps {fd}",
            names[k],
            d[k]
        );
    }
    let two = [2];
    assert_eq!(
        unsafe {
            fmi2GetRealOutputDerivatives(fmu.c, vrs.as_ptr(), 1, two.as_ptr(), d.as_mut_ptr())
        },
        fmi2Error
    );
    fmu.expect_log("maxOutputDerivativeOrder is 1");
}

/// RPDrive + FlexibleArm at a coarse step, with or without input derivatives taken from the
/// other FMU's output derivatives; returns the error of the peak tip deflection against RPSystem.
fn coupled_error(h: f64, interpolate: bool) -> f64 {
    let drive = Fmu::new(ModelKind::RpDrive);
    let arm = Fmu::new(ModelKind::FlexibleArm);
    let sys = Fmu::new(ModelKind::RpSystem);
    arm.init();
    assert_eq!(
        drive.set("slider.m_payload", arm.get("arm.m_residual")),
        fmi2OK
    );
    drive.init();
    sys.init();
    let (f_base, f_arm, a_out, a_in) = (
        arm.vr("arm.F_base"),
        drive.vr("slider.F_arm"),
        drive.vr("slider.a"),
        arm.vr("base.a"),
    );
    let (mut p_co, mut p_sys): (f64, f64) = (0.0, 0.0);
    let n = (0.3 / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        let f = arm.get("arm.F_base");
        assert_eq!(drive.set("slider.F_arm", f), fmi2OK);
        assert_eq!(arm.set("base.a", drive.get("slider.a")), fmi2OK);
        if interpolate {
            let one = 1;
            let mut df = 0.0;
            let mut da = 0.0;
            unsafe {
                assert_eq!(
                    fmi2GetRealOutputDerivatives(arm.c, &f_base, 1, &one, &mut df),
                    fmi2OK
                );
                assert_eq!(
                    fmi2GetRealOutputDerivatives(drive.c, &a_out, 1, &one, &mut da),
                    fmi2OK
                );
                assert_eq!(
                    fmi2SetRealInputDerivatives(drive.c, &f_arm, 1, &one, &df),
                    fmi2OK
                );
                assert_eq!(
                    fmi2SetRealInputDerivatives(arm.c, &a_in, 1, &one, &da),
                    fmi2OK
                );
            }
        }
        for fmu in [&drive, &arm, &sys] {
            assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.take());
        }
        p_co = p_co.max(arm.get("arm.w_tip").abs());
        p_sys = p_sys.max(sys.get("arm.w_tip").abs());
    }
    (p_co - p_sys).abs() / p_sys
}

#[test]
fn input_derivatives_reduce_the_coupling_error() {
    let h = 2e-3;
    let plain = coupled_error(h, false);
    let interp = coupled_error(h, true);
    println!("coupling error of the peak tip at h = {h}: {plain:.3e} without, {interp:.3e} with input derivatives");
    assert!(
        interp < 0.5 * plain,
        "with input derivatives {interp:e}, without {plain:e}"
    );
}

#[test]
fn input_derivative_arguments_are_checked() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    fmu.init();
    let vr = fmu.vr("slider.F_arm");
    let (o4, v) = (4, 1.0);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &o4, &v) },
        fmi2Error
    );
    fmu.expect_log("is not in 1..=3");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    let out = fmu.vr("motor.speed");
    let o1 = 1;
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &out, 1, &o1, &v) },
        fmi2Error
    );
    fmu.expect_log("is not an input");
    // A ramp in the input over one step: the force grows linearly inside the step.
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    let slope = 100.0;
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &o1, &slope) },
        fmi2OK
    );
    assert_eq!(fmu.step(0.0, 0.01), fmi2OK);
    assert!(
        (fmu.get("slider.F_arm") - 1.0).abs() < 1e-12,
        "the input is re-based at the new point"
    );
}

#[test]
fn model_exchange_by_explicit_integration_matches_co_simulation() {
    // RK4 over the ME interface at a fine fixed step against the CS FMU's error-controlled run.
    let me = Fmu::new_me(ModelKind::RpSystem);
    me.init();
    let mut info = fmi2EventInfo::default();
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, fmi2OK);
    assert_eq!(info.nextEventTimeDefined, fmi2False);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, fmi2OK);
    let nx = 21;
    let mut x = vec![0.0; nx];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(me.c, x.as_mut_ptr(), nx) },
        fmi2OK
    );
    let mut nominal = vec![0.0; nx];
    assert_eq!(
        unsafe { fmi2GetNominalsOfContinuousStates(me.c, nominal.as_mut_ptr(), nx) },
        fmi2OK
    );
    assert!(nominal.iter().all(|n| *n > 0.0));
    let f = |t: f64, x: &[f64]| -> Vec<f64> {
        unsafe {
            fmi2SetTime(me.c, t);
            fmi2SetContinuousStates(me.c, x.as_ptr(), nx);
        }
        let mut dx = vec![0.0; nx];
        assert_eq!(
            unsafe { fmi2GetDerivatives(me.c, dx.as_mut_ptr(), nx) },
            fmi2OK
        );
        dx
    };
    let h = 1e-5;
    let mut t = 0.0;
    for _ in 0..20000 {
        let k1 = f(t, &x);
        let x2: Vec<f64> = x.iter().zip(&k1).map(|(a, b)| a + 0.5 * h * b).collect();
        let k2 = f(t + 0.5 * h, &x2);
        let x3: Vec<f64> = x.iter().zip(&k2).map(|(a, b)| a + 0.5 * h * b).collect();
        let k3 = f(t + 0.5 * h, &x3);
        let x4: Vec<f64> = x.iter().zip(&k3).map(|(a, b)| a + h * b).collect();
        let k4 = f(t + h, &x4);
        for i in 0..nx {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        t += h;
        let (mut enter, mut term) = (1, 1);
        assert_eq!(
            unsafe { fmi2CompletedIntegratorStep(me.c, 1, &mut enter, &mut term) },
            fmi2OK
        );
        assert_eq!((enter, term), (0, 0));
    }
    unsafe { fmi2SetContinuousStates(me.c, x.as_ptr(), nx) };
    let cs = Fmu::new(ModelKind::RpSystem);
    cs.init_tol(1e-10);
    steps(&cs, 0, 200);
    for name in ["motor.speed", "slider.v", "arm.w_tip"] {
        let (a, b) = (me.get(name), cs.get(name));
        assert!(
            (a - b).abs() < 1e-5 * b.abs().max(1e-3),
            "{name}: ME {a}, CS {b}"
        );
    }
    // The friction's and stops' indicators, off: 1 each.
    let mut z = [0.0; 3];
    assert_eq!(
        unsafe { fmi2GetEventIndicators(me.c, z.as_mut_ptr(), 3) },
        fmi2OK
    );
    assert_eq!(z, [1.0; 3]);
    assert_eq!(
        unsafe { fmi2GetEventIndicators(me.c, ptr::null_mut(), 0) },
        fmi2Error
    );
    me.expect_log("has 3 event indicators, not 0");
    assert_eq!(
        unsafe { fmi2GetContinuousStates(me.c, x.as_mut_ptr(), 3) },
        fmi2Error
    );
    me.expect_log("has 21 continuous states, not 3");
}

#[test]
fn model_exchange_ramp_end_is_a_time_event() {
    let me = Fmu::new_me(ModelKind::RpDrive);
    assert_eq!(me.set_int("supply.mode", 2), fmi2OK);
    me.init();
    let mut info = fmi2EventInfo::default();
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, fmi2OK);
    assert_eq!(
        (info.nextEventTimeDefined, info.nextEventTime),
        (fmi2True, 0.05)
    );
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2SetTime(me.c, 0.05) }, fmi2OK);
    assert_eq!(unsafe { fmi2EnterEventMode(me.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, fmi2OK);
    assert_eq!(info.nextEventTimeDefined, fmi2False);
    // Tunable parameters change in event mode, not in continuous-time mode.
    assert_eq!(me.set("supply.f", 35.0), fmi2OK);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, fmi2OK);
    assert_eq!(me.set("supply.f", 40.0), fmi2Error);
    me.expect_log("continuous-time mode");
}
