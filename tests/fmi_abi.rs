//! The exported FMI 2.0 functions, called through the C ABI: the standard call sequence, and
//! every bad call returning the prescribed status with a log message, without a crash.

mod common;

use common::{callbacks, Fmu, Log};
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::description::guid;
use rp_fmu::fmi2::exports::*;
use rp_fmu::variables::ModelKind;
use std::ffi::CString;
use std::ptr;

const RPM: f64 = 60.0 / (2.0 * std::f64::consts::PI);

fn run(fmu: &Fmu, t0: f64, t1: f64, h: f64, mut each: impl FnMut(f64)) {
    let n = ((t1 - t0) / h).round() as usize;
    for k in 0..n {
        let t = t0 + k as f64 * h;
        assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.take());
        each(t + h);
    }
}

#[test]
fn rpsystem_reaches_synchronous_speed_through_the_abi() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    assert_eq!(fmu.set("supply.f", 40.0), fmi2OK);
    fmu.init();
    let mut peak: f64 = 0.0;
    run(&fmu, 0.0, 1.0, 1e-3, |_| {
        peak = peak.max(fmu.get("arm.w_tip").abs())
    });
    let rpm = fmu.get("motor.speed") * RPM;
    assert!((rpm - 600.0).abs() < 0.5 * 6.0, "speed {rpm} r/min");
    assert!((fmu.get("slider.v") - 0.1).abs() < 1e-3);
    assert!((peak - 1.22e-3).abs() < 0.05e-3, "peak tip {peak}");
    assert!((fmu.time() - 1.0).abs() < 1e-12);
}

#[test]
fn versions_and_platform() {
    let v = unsafe { std::ffi::CStr::from_ptr(fmi2GetVersion()) };
    assert_eq!(v.to_str().unwrap(), "2.0");
    let p = unsafe { std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()) };
    assert_eq!(p.to_str().unwrap(), "default");
}

#[test]
fn null_instance_is_an_error_everywhere() {
    let c = ptr::null_mut();
    let mut v = 0.0;
    let mut i = 0;
    let mut b = 0;
    let vr = 0u32;
    unsafe {
        assert_eq!(fmi2SetDebugLogging(c, 1, 0, ptr::null()), fmi2Error);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
        assert_eq!(fmi2Terminate(c), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2Error);
        assert_eq!(fmi2GetReal(c, &vr, 1, &mut v), fmi2Error);
        assert_eq!(fmi2GetInteger(c, &vr, 1, &mut i), fmi2Error);
        assert_eq!(fmi2GetBoolean(c, &vr, 1, &mut b), fmi2Error);
        assert_eq!(fmi2SetReal(c, &vr, 1, &v), fmi2Error);
        assert_eq!(fmi2SetInteger(c, &vr, 1, &i), fmi2Error);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Error);
        assert_eq!(fmi2CancelStep(c), fmi2Error);
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut v),
            fmi2Error
        );
        assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut b), fmi2Error);
        assert_eq!(fmi2GetFMUstate(c, ptr::null_mut()), fmi2Error);
        assert_eq!(fmi2SetTime(c, 0.0), fmi2Error);
        fmi2FreeInstance(c);
    }
}

#[test]
fn instantiate_rejects_bad_arguments_with_a_message() {
    let log = Log::default();
    let cb = callbacks(&log);
    let name = CString::new("x").unwrap();
    let g = CString::new(guid(ModelKind::RpSystem)).unwrap();
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.any("is not one of this library's models"));
        let c = fmi2Instantiate(name.as_ptr(), 7, g.as_ptr(), ptr::null(), &cb, 0, 0);
        assert!(c.is_null());
        assert!(log.any("fmuType 7"));
        let c = fmi2Instantiate(
            c"".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.any("instance name"));
        let c = fmi2Instantiate(
            ptr::null(),
            fmi2CoSimulation,
            g.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            ptr::null(),
            ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(log.any("GUID is NULL"));
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            0,
        );
        assert!(c.is_null());
        let mut no_logger = cb;
        no_logger.logger = None;
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            ptr::null(),
            &no_logger,
            0,
            0,
        );
        assert!(c.is_null());
        // A malformed resource location is only warned about: the models need no resources.
        log.take();
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            c"http://x/%zz".as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert!(log
            .take()
            .iter()
            .any(|m| m.status == fmi2Warning && m.text.contains("resource location")));
        fmi2FreeInstance(c);
    }
}

#[test]
fn resource_uris_decode() {
    assert_eq!(
        resource_path("file:///tmp/a%20b/res").unwrap(),
        "/tmp/a b/res"
    );
    assert_eq!(resource_path("file:/tmp/r").unwrap(), "/tmp/r");
    assert_eq!(resource_path("file://localhost/tmp/r").unwrap(), "/tmp/r");
    assert!(resource_path("/tmp/r").is_err());
    assert!(resource_path("file:///tmp/%G1").is_err());
    assert!(resource_path("file://host/tmp").is_err());
}

#[test]
fn illegal_call_sequence_is_an_error_and_reset_recovers() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2Error);
    fmu.expect_log("illegal call sequence");
    // In the error state only Reset, FreeInstance and the getters remain.
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, fmi2Error);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    fmu.init();
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2Error);
    fmu.expect_log("illegal call sequence");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    fmu.init();
    run(&fmu, 0.0, 0.01, 1e-3, |_| {});
    assert!(fmu.get("motor.speed") > 0.0);
}

#[test]
fn unknown_value_reference_and_wrong_type() {
    let fmu = Fmu::new(ModelKind::FlexibleArm);
    fmu.init();
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &99999, 1, &mut v) }, fmi2Error);
    fmu.expect_log("unknown value reference 99999");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    // motor.speed exists in RPSystem and RPDrive but not in FlexibleArm.
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &200, 1, &mut v) }, fmi2Error);
    fmu.expect_log("unknown value reference 200");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    let n_modes = fmu.vr("arm.n_modes");
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, &n_modes, 1, &mut v) },
        fmi2Error
    );
    fmu.expect_log("not reachable with fmi2GetReal");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    let mut n = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(fmu.c, &n_modes, 1, &mut n) },
        fmi2OK
    );
    assert_eq!(n, 3);
    let mut b = 0;
    assert_eq!(
        unsafe { fmi2GetBoolean(fmu.c, &n_modes, 1, &mut b) },
        fmi2Error
    );
    fmu.expect_log("not reachable with fmi2GetBoolean");
}

#[test]
fn null_arrays_with_nvr_and_empty_calls() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    fmu.init();
    // nvr = 0 touches no pointer.
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, ptr::null(), 0, ptr::null_mut()) },
        fmi2OK
    );
    assert_eq!(
        unsafe { fmi2SetReal(fmu.c, ptr::null(), 0, ptr::null()) },
        fmi2OK
    );
    assert_eq!(
        unsafe { fmi2GetString(fmu.c, ptr::null(), 0, ptr::null_mut()) },
        fmi2OK
    );
    let mut v = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, ptr::null(), 2, &mut v) },
        fmi2Error
    );
    fmu.expect_log("vr is NULL");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    assert_eq!(
        unsafe { fmi2SetReal(fmu.c, &100, 1, ptr::null()) },
        fmi2Error
    );
    fmu.expect_log("value is NULL");
}

#[test]
fn non_finite_and_invalid_values_are_rejected_and_change_nothing() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.set("slider.m", -1.0), fmi2Error);
    fmu.expect_log("slider.m");
    unsafe { fmi2Reset(fmu.c) };
    assert_eq!(fmu.set("motor.M", 1.0), fmi2Error);
    fmu.expect_log("L - M must be > 0");
    unsafe { fmi2Reset(fmu.c) };
    // All or nothing: the valid first value is not applied when the second is rejected.
    let vrs = [fmu.vr("supply.f"), fmu.vr("supply.u_a")];
    let vals = [45.0, f64::NAN];
    assert_eq!(
        unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2Error
    );
    fmu.expect_log("not finite");
    unsafe { fmi2Reset(fmu.c) };
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(fmu.get("supply.f"), 30.0);
    assert_eq!(fmu.set_int("supply.mode", 9), fmi2Error);
    fmu.expect_log("supply.mode must be");
}

#[test]
fn step_arguments_are_checked() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    unsafe {
        fmi2SetupExperiment(fmu.c, 1, 1e-6, 0.0, 1, 0.01);
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
    }
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(fmu.step(0.0, h), fmi2Error);
        fmu.expect_log("step size must be finite and > 0");
        unsafe { fmi2Reset(fmu.c) };
        unsafe {
            fmi2SetupExperiment(fmu.c, 1, 1e-6, 0.0, 1, 0.01);
            fmi2EnterInitializationMode(fmu.c);
            fmi2ExitInitializationMode(fmu.c);
        }
    }
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    assert_eq!(fmu.step(0.5e-3, 1e-3), fmi2Error);
    fmu.expect_log("does not follow on");
    unsafe { fmi2Reset(fmu.c) };
    unsafe {
        fmi2SetupExperiment(fmu.c, 1, 1e-6, 0.0, 1, 0.01);
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
    }
    assert_eq!(fmu.step(0.0, 0.02), fmi2Error);
    fmu.expect_log("past the stop time");
    // Variable steps that land exactly on the stop time are fine.
    unsafe { fmi2Reset(fmu.c) };
    unsafe {
        fmi2SetupExperiment(fmu.c, 1, 1e-6, 0.0, 1, 0.01);
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
    }
    let mut t = 0.0;
    for h in [1e-3, 3e-3, 0.5e-3, 5.5e-3] {
        assert_eq!(fmu.step(t, h), fmi2OK);
        t += h;
    }
    assert!((fmu.time() - 0.01).abs() < 1e-15);
}

#[test]
fn setup_experiment_arguments_are_checked() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    assert_eq!(
        unsafe { fmi2SetupExperiment(fmu.c, 1, -1.0, 0.0, 0, 0.0) },
        fmi2Error
    );
    fmu.expect_log("tolerance");
    unsafe { fmi2Reset(fmu.c) };
    assert_eq!(
        unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 1.0, 1, 0.5) },
        fmi2Error
    );
    fmu.expect_log("stop time");
}

#[test]
fn fixed_calculated_and_output_variables_cannot_be_set_after_init() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    fmu.init();
    assert_eq!(fmu.set("motor.R", 1.0), fmi2Error);
    fmu.expect_log("fixed parameter");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    assert_eq!(fmu.set("arm.m_residual", 1.0), fmi2Error);
    fmu.expect_log("calculated parameter");
    unsafe { fmi2Reset(fmu.c) };
    assert_eq!(fmu.set("motor.speed", 1.0), fmi2Error);
    fmu.expect_log("an output");
    unsafe { fmi2Reset(fmu.c) };
    // FMI 2.0 declares no independent variable: its value reference is unknown.
    let (vr, mut v) = (0u32, 1.0);
    assert_eq!(unsafe { fmi2SetReal(fmu.c, &vr, 1, &v) }, fmi2Error);
    fmu.expect_log("unknown value reference 0");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &vr, 1, &mut v) }, fmi2Error);
    fmu.expect_log("declares no independent variable");
}

#[test]
fn tunable_frequency_takes_effect_at_the_next_step() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    fmu.init();
    run(&fmu, 0.0, 0.5, 1e-3, |_| {});
    assert!((fmu.get("motor.speed") * RPM - 450.0).abs() < 2.0);
    assert_eq!(fmu.set("supply.f", 35.0), fmi2OK);
    run(&fmu, 0.5, 1.5, 1e-3, |_| {});
    assert!(
        (fmu.get("motor.speed") * RPM - 525.0).abs() < 2.0,
        "{}",
        fmu.get("motor.speed") * RPM
    );
}

#[test]
fn blow_up_gives_discard_with_last_successful_time() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.set_int("supply.mode", 4), fmi2OK);
    fmu.init();
    run(&fmu, 0.0, 0.01, 1e-3, |_| {});
    assert_eq!(fmu.set("supply.u_a", 1e308), fmi2OK);
    assert_eq!(fmu.step(0.01, 1e-3), fmi2Discard);
    fmu.expect_log("last successful time");
    let mut t = f64::NAN;
    let mut term = 0;
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert_eq!(
            fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut term),
            fmi2OK
        );
    }
    assert!((0.01..0.011).contains(&t), "{t}");
    assert_eq!(term, fmi2True);
    assert!(fmu.get("motor.speed").is_finite());
    // stepFailed: no more steps; Terminate and Reset work.
    assert_eq!(fmu.step(t, 1e-3), fmi2Error);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    fmu.init();
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
}

#[test]
fn status_queries() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    let mut v = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut v) },
        fmi2Error
    );
    fmu.expect_log("illegal call sequence");
    unsafe { fmi2Reset(fmu.c) };
    fmu.init();
    let mut s = 0;
    assert_eq!(
        unsafe { fmi2GetStatus(fmu.c, fmi2DoStepStatus, &mut s) },
        fmi2Discard
    );
    fmu.expect_log("never returns fmi2Pending");
    // Discard from a status query does not fail the instance.
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, 42, &mut v) }, fmi2Error);
    fmu.expect_log("unknown fmi2StatusKind 42");
}

#[test]
fn functions_of_the_other_interface_are_refused() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    fmu.init();
    assert_eq!(
        unsafe { fmi2GetDerivatives(fmu.c, ptr::null_mut(), 0) },
        fmi2Error
    );
    fmu.expect_log("model-exchange function");
    unsafe { fmi2Reset(fmu.c) };
    assert_eq!(unsafe { fmi2CancelStep(fmu.c) }, fmi2Error);
    fmu.expect_log("illegal call sequence");
    let me = Fmu::new_me(ModelKind::RpSystem);
    assert_eq!(me.step(0.0, 1e-3), fmi2Error);
    me.expect_log("co-simulation function");
}

#[test]
fn debug_logging_categories_and_percent_signs() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, cats.as_ptr()) },
        fmi2OK
    );
    fmu.init();
    let msgs = fmu.log.take();
    assert!(
        msgs.iter()
            .any(|m| m.category == "logCalls" && m.text == "fmi2ExitInitializationMode"),
        "{msgs:?}"
    );
    assert!(msgs.iter().all(|m| m.instance == "test"));
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 0, 0, ptr::null()) },
        fmi2OK
    );
    fmu.log.take();
    fmu.step(0.0, 1e-3);
    assert!(fmu.log.take().is_empty());
    // A % in a message reaches the logger as text, not as a format directive.
    let bad = [c"100%s%n".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, bad.as_ptr()) },
        fmi2Error
    );
    fmu.expect_log("unknown log category \"100%s%n\"");
}
