//! RPController through the C ABI of both standards: the discrete system against its own
//! recursion x[k+1] = A x[k] + B y[k], u[k] = sat(C x[k]) on the design's matrices, the sampling
//! grid whatever the communication step, the FMI 3.0 input clock driven in Event Mode giving
//! the same sequence, its parameters, limits and refusals, and its FMU state.

mod common;

use common::{deserialize, free_state, get_state, serialize, Fmu};
use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;
use rp_fmu::fmi2::exports::*;
use rp_fmu::fmi3::exports::*;
use rp_fmu::model::controller::{Design, DEFAULT_DESIGN};
use rp_fmu::variables::controller::{design, CLOCK_VR};
use rp_fmu::variables::ModelKind;
use std::ffi::CString;
use std::ptr::null;

const KIND: ModelKind = ModelKind::RpController;

/// The input sequence of the tests: a lightly damped 20 Hz oscillation of the strain.
fn strain(t: f64) -> f64 {
    2e-5 * (-3.0 * t).exp() * (2.0 * std::f64::consts::PI * 20.0 * t).sin()
}

/// The controller's recursion on `d` for inputs sampled at k T_s: its output during each
/// sample interval.
fn reference(d: &Design, n_samples: usize) -> Vec<f64> {
    let n = d.n();
    let mut x = vec![0.0; n];
    let mut out = Vec::with_capacity(n_samples + 1);
    for k in 0..=n_samples {
        let u: f64 = (0..n).map(|j| d.c[j] * x[j]).sum();
        out.push(u.clamp(-d.u_max, d.u_max));
        let y = strain(k as f64 * d.t_s);
        x = (0..n)
            .map(|i| (0..n).map(|j| d.a[i * n + j] * x[j]).sum::<f64>() + d.b[i] * y)
            .collect();
    }
    out
}

#[test]
fn the_default_design_is_the_committed_file_and_strictly_proper() {
    let d = design();
    assert_eq!(*d, Design::parse(DEFAULT_DESIGN).unwrap());
    assert_eq!(d.inputs[0].name, "arm.strain_root");
    assert_eq!(d.outputs[0].name, "servo.i_q_ff");
    assert!(d.t_s > 0.0 && d.n() >= 4);
    // Malformed designs are refused with what is wrong.
    for (bad, why) in [
        (
            DEFAULT_DESIGN.replace("\"T_s\": 0.001", "\"T_s\": -1"),
            "T_s",
        ),
        (
            DEFAULT_DESIGN.replace("\"arm.strain_root\"", "\"controller.x\""),
            "plant variable",
        ),
        ("{}".to_string(), "format"),
        ("not json".to_string(), "JSON"),
    ] {
        let e = Design::parse(&bad).unwrap_err();
        assert!(e.contains(why), "{e}");
    }
}

#[test]
fn fmi2_steps_follow_the_recursion_on_any_communication_grid() {
    let d = design().clone();
    let n = 200;
    let want = reference(&d, n);
    // A step of T_s, of T_s / 4 and of 2.5 T_s: the output at every communication point is
    // the recursion's for the sample interval it lies in (inputs held from the point they are
    // set at, so the substeps see the same sample at each k T_s).
    for sub in [1.0, 0.25] {
        let fmu = Fmu::new(KIND);
        fmu.init();
        assert_eq!(fmu.get("controller.T_s"), d.t_s);
        let h = d.t_s * sub;
        let steps = (n as f64 / sub).round() as usize;
        let mut worst: f64 = 0.0;
        for s in 0..steps {
            let t = s as f64 * h;
            let k = (t / d.t_s + 1e-9).floor() as usize;
            // The input a sampled-data system sees: held at its value at the sample.
            assert_eq!(fmu.set("arm.strain_root", strain(k as f64 * d.t_s)), fmi2OK);
            let u = fmu.get("servo.i_q_ff");
            worst = worst.max((u - want[k]).abs());
            assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.take());
        }
        let scale = want.iter().fold(0.0f64, |m, u| m.max(u.abs()));
        assert!(scale > 1e-3, "a test that moves: peak {scale} A");
        assert!(worst <= 1e-12 * scale, "step {h}: off by {worst}");
    }
    // Steps of 2 T_s hold the input set at their start over both of their samples: the
    // recursion with y(2 j T_s) for samples 2 j and 2 j + 1; the output at each step's end is
    // the state's after both.
    let fmu = Fmu::new(KIND);
    fmu.init();
    let nx = d.n();
    let mut x = vec![0.0; nx];
    for j in 0..40 {
        let t = 2.0 * j as f64 * d.t_s;
        let y = strain(t);
        assert_eq!(fmu.set("arm.strain_root", y), fmi2OK);
        assert_eq!(fmu.step(t, 2.0 * d.t_s), fmi2OK);
        for _ in 0..2 {
            x = (0..nx)
                .map(|i| (0..nx).map(|k| d.a[i * nx + k] * x[k]).sum::<f64>() + d.b[i] * y)
                .collect();
        }
        let u: f64 = (0..nx).map(|k| d.c[k] * x[k]).sum();
        let got = fmu.get("servo.i_q_ff");
        let want = u.clamp(-d.u_max, d.u_max);
        assert!(
            (got - want).abs() <= 1e-12 * (1e-3 + want.abs()),
            "{got} vs {want}"
        );
    }
}

#[test]
fn fmi2_parameters_limits_and_refusals() {
    let d = design().clone();
    // Model exchange is refused; the co-simulation instance takes its parameters before
    // initialization only.
    let log = Box::<common::Log>::default();
    let cb = common::callbacks(&log);
    let g = CString::new(rp_fmu::fmi2::description::guid(KIND)).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            c"me".as_ptr(),
            fmi2ModelExchange,
            g.as_ptr(),
            null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(log.any("co-simulation only"), "{:?}", log.take());
    let fmu = Fmu::new(KIND);
    assert_eq!(fmu.set("controller.u_max", 0.5), fmi2OK);
    assert_eq!(fmu.set("controller.T_s", 0.01), fmi2Error);
    fmu.expect_log("constant");
    let fmu = Fmu::new(KIND);
    assert_eq!(fmu.set("controller.u_max", 1e-3), fmi2OK);
    assert_eq!(fmu.set("controller.u_max", -1.0), fmi2Error);
    let fmu = Fmu::new(KIND);
    assert_eq!(fmu.set("controller.u_max", 1e-3), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set("controller.u_max", 2.0), fmi2Error);
    fmu.expect_log("before the end of initialization");
    // The output stays within the limit for a large input.
    let fmu = Fmu::new(KIND);
    assert_eq!(fmu.set("controller.u_max", 1e-3), fmi2OK);
    fmu.init();
    let mut peak: f64 = 0.0;
    for k in 0..100 {
        let t = k as f64 * d.t_s;
        assert_eq!(fmu.set("arm.strain_root", 1e-2 * strain(t) / 2e-5), fmi2OK);
        assert_eq!(fmu.step(t, d.t_s), fmi2OK);
        peak = peak.max(fmu.get("servo.i_q_ff").abs());
    }
    assert!(peak > 0.0 && peak <= 1e-3, "peak {peak}");
    // Input derivatives and output derivatives are not declared.
    let vr = fmu.vr("arm.strain_root");
    let (order, value) = (1, 1.0);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &order, &value) },
        fmi2Error
    );
}

#[test]
fn fmi2_state_round_trips_bit_for_bit() {
    let d = design().clone();
    let fmu = Fmu::new(KIND);
    fmu.init();
    for k in 0..37 {
        let t = k as f64 * d.t_s;
        fmu.set("arm.strain_root", strain(t));
        assert_eq!(fmu.step(t, d.t_s), fmi2OK);
    }
    let s = get_state(&fmu);
    let bytes = serialize(&fmu, s);
    let run = |fmu: &Fmu| -> Vec<f64> {
        (37..80)
            .map(|k| {
                let t = k as f64 * d.t_s;
                fmu.set("arm.strain_root", strain(t));
                assert_eq!(fmu.step(t, d.t_s), fmi2OK);
                fmu.get("servo.i_q_ff")
            })
            .collect()
    };
    let first = run(&fmu);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, fmi2OK);
    assert_eq!(run(&fmu), first);
    let other = Fmu::new(KIND);
    let (st, s2) = deserialize(&other, &bytes);
    assert_eq!(st, fmi2OK, "{:?}", other.log.take());
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, s2) }, fmi2OK);
    assert_eq!(run(&other), first);
    free_state(&fmu, s);
    free_state(&other, s2);
}

/// An FMI 3.0 co-simulation instance of RPController.
struct Fmu3 {
    c: fmi3Instance,
}

impl Fmu3 {
    fn new(event_mode: bool) -> Fmu3 {
        let tok = CString::new(rp_fmu::fmi3::description::token(KIND)).unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"c".as_ptr(),
                tok.as_ptr(),
                null(),
                0,
                0,
                u8::from(event_mode),
                0,
                null(),
                0,
                std::ptr::null_mut(),
                None,
                None,
            )
        };
        assert!(!c.is_null());
        let f = Fmu3 { c };
        assert_eq!(
            unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) },
            fmi3OK
        );
        assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, fmi3OK);
        f
    }
    fn set(&self, vr: u32, v: f64) -> fmi3Status {
        unsafe { fmi3SetFloat64(self.c, &vr, 1, &v, 1) }
    }
    fn get(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi3GetFloat64(self.c, &vr, 1, &mut v, 1) }, fmi3OK);
        v
    }
    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
        unsafe { fmi3DoStep(self.c, t, h, 1, &mut e, &mut term, &mut early, &mut last) }
    }
    fn update(&self) -> fmi3Status {
        let (mut a, mut b, mut c, mut d, mut e, mut f) = (0, 0, 0, 0, 0, 0.0);
        unsafe { fmi3UpdateDiscreteStates(self.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut f) }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

#[test]
fn fmi3_clock_in_event_mode_gives_the_same_sequence_as_the_internal_grid() {
    let d = design().clone();
    let n = 150;
    let want = reference(&d, n);
    let (y, u) = (100, 200);
    // Without Event Mode: the internal grid, as FMI 2.0.
    let free = Fmu3::new(false);
    // With Event Mode: the importer ticks the clock at each sample.
    let clocked = Fmu3::new(true);
    let mut interval = [0.0];
    let mut q = [0];
    assert_eq!(
        unsafe {
            fmi3GetIntervalDecimal(
                clocked.c,
                &CLOCK_VR,
                1,
                interval.as_mut_ptr(),
                q.as_mut_ptr(),
            )
        },
        fmi3OK
    );
    assert_eq!(interval[0], d.t_s);
    assert_eq!(q[0], fmi3IntervalUnchanged);
    assert_eq!(clocked.update(), fmi3OK);
    assert_eq!(unsafe { fmi3EnterStepMode(clocked.c) }, fmi3OK);
    for (k, &want) in want.iter().enumerate().take(n) {
        let t = k as f64 * d.t_s;
        assert_eq!(free.set(y, strain(t)), fmi3OK);
        assert_eq!(free.get(u), want, "free, sample {k}");
        assert_eq!(free.step(t, d.t_s), fmi3OK);
        assert_eq!(unsafe { fmi3EnterEventMode(clocked.c) }, fmi3OK);
        assert_eq!(clocked.set(y, strain(t)), fmi3OK);
        let active = [1u8];
        assert_eq!(
            unsafe { fmi3SetClock(clocked.c, &CLOCK_VR, 1, active.as_ptr()) },
            fmi3OK
        );
        assert_eq!(clocked.update(), fmi3OK);
        assert_eq!(clocked.get(u), want, "clocked, sample {k}");
        assert_eq!(unsafe { fmi3EnterStepMode(clocked.c) }, fmi3OK);
        // Between ticks the clocked instance only moves in time.
        assert_eq!(clocked.step(t, d.t_s), fmi3OK);
        assert_eq!(clocked.get(u), want);
    }
    // The clock is refused without Event Mode and its interval cannot be set.
    let active = [1u8];
    assert_eq!(
        unsafe { fmi3SetClock(free.c, &CLOCK_VR, 1, active.as_ptr()) },
        fmi3Error
    );
    let again = Fmu3::new(true);
    let t_s = 0.5;
    assert_eq!(
        unsafe { fmi3SetIntervalDecimal(again.c, &CLOCK_VR, 1, &t_s) },
        fmi3Error
    );
    // The matrix A is one n x n array: nValues n^2.
    let fresh = {
        let tok = CString::new(rp_fmu::fmi3::description::token(KIND)).unwrap();
        unsafe {
            fmi3InstantiateCoSimulation(
                c"a".as_ptr(),
                tok.as_ptr(),
                null(),
                0,
                0,
                0,
                0,
                null(),
                0,
                std::ptr::null_mut(),
                None,
                None,
            )
        }
    };
    let nn = d.n() * d.n();
    let mut a = vec![0.0; nn];
    assert_eq!(
        unsafe { fmi3GetFloat64(fresh, &1000, 1, a.as_mut_ptr(), nn) },
        fmi3OK
    );
    assert_eq!(a, d.a);
    unsafe { fmi3FreeInstance(fresh) };
}
