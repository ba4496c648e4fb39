//! The servo's shaper tuned to the closed loop (`servo.shaper_tuning` = closed_loop): its
//! frequency and damping are the arm-dominated mode of the linear analysis at standstill, they
//! differ from the clamped arm's where the drive couples strongly, the command uses them, the
//! C ABI of both standards serves them, and bad values are refused with a message.

mod common;
#[path = "fmi3/harness.rs"]
mod harness;

use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;
use rp_fmu::model::build;
use rp_fmu::model::linear::{self, Mode, Part};
use rp_fmu::model::{Params, ShaperKind, ShaperTuning, SupplyMode, Variant};
use rp_fmu::variables::{self, ModelKind, Slot};

fn closed_loop() -> Params {
    let mut p = Params::default();
    p.supply.mode = SupplyMode::Servo;
    p.servo.shaper = ShaperKind::Zv;
    p.servo.shaper_tuning = ShaperTuning::ClosedLoop;
    p
}

/// The strongly coupled case of the README's study: a coarse lead (the rotor's inertia seen at
/// the slider drops with the lead squared) and a heavy arm of the same frequency (width x 16).
fn coupled() -> Params {
    let mut p = closed_loop();
    p.screw.lead = 0.04;
    p.arm.width = 0.8;
    p
}

/// The first arm-dominated oscillatory mode of the servo at standstill, as `fmu-build modes`
/// lists it.
fn arm_mode(p: &Params) -> Mode {
    let model = build::model(Variant::System, p.clone()).unwrap();
    let lin = linear::linearize(&model, &[], &|_| Vec::new()).unwrap();
    linear::modes(&lin.a, &lin.coords)
        .into_iter()
        .find(|m| m.frequency > 0.0 && m.dominant() == Part::Arm)
        .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn closed_loop_tuning_is_the_arm_mode_of_the_linear_analysis() {
    for p in [closed_loop(), coupled()] {
        let m = arm_mode(&p);
        let c = build::model(Variant::System, p.clone())
            .unwrap()
            .command()
            .clone();
        assert!(
            rel(c.shaper_frequency, m.natural) < 1e-9 && rel(c.shaper_zeta, m.damping) < 1e-9,
            "shaper {} Hz, {} against the mode {} Hz, {}",
            c.shaper_frequency,
            c.shaper_zeta,
            m.natural,
            m.damping
        );
        // The command is built with it: ZV's second impulse half a damped period later.
        let t2 = 0.5 / (m.natural * (1.0 - m.damping * m.damping).sqrt());
        assert!(rel(c.shaper.delay[1], t2) < 1e-9, "{:?}", c.shaper);
    }
    // Clamped: arm.f[1] and arm.zeta, as before.
    let mut p = coupled();
    p.servo.shaper_tuning = ShaperTuning::Clamped;
    let model = build::model(Variant::System, p.clone()).unwrap();
    let f_1 = model.modal().frequency_hz(0);
    assert_eq!(model.command().shaper_frequency, f_1);
    assert_eq!(model.command().shaper_zeta, p.arm.zeta);
    // Coupled strongly, the closed-loop mode is 2 % lower and twice as damped; at the
    // defaults the two tunings differ by 0.02 % only.
    let m = arm_mode(&coupled());
    assert!(m.natural < 0.985 * f_1, "{} against {f_1} Hz", m.natural);
    assert!(m.damping > 1.5 * p.arm.zeta, "{}", m.damping);
    let m = arm_mode(&closed_loop());
    assert!(rel(m.natural, f_1) < 5e-4, "{} against {f_1} Hz", m.natural);
}

#[test]
fn shaper_f_overrides_the_tuning_and_other_supply_modes_read_the_servos_mode() {
    let mut p = coupled();
    p.servo.shaper_f = 17.0;
    let c = build::model(Variant::System, p.clone())
        .unwrap()
        .command()
        .clone();
    assert_eq!((c.shaper_frequency, c.shaper_zeta), (17.0, p.arm.zeta));
    // The direct supply does not use the shaper; its tuning still reads the servo's mode.
    let mut p = coupled();
    p.supply.mode = SupplyMode::Direct;
    let c = build::model(Variant::System, p).unwrap().command().clone();
    assert!(rel(c.shaper_frequency, arm_mode(&coupled()).natural) < 1e-12);
}

#[test]
fn closed_loop_is_refused_for_the_drive_and_bad_values_are_refused() {
    let e = build::model(Variant::Drive, closed_loop()).unwrap_err();
    assert_eq!(e.name, "servo.shaper_tuning");
    assert!(e.why.contains("arm's states"), "{e}");
    // A closed loop that is unstable at standstill (the position loop far above the speed
    // loop it commands) has no mode to tune to; the clamped tuning still builds.
    let mut p = closed_loop();
    p.servo.f_position = 1000.0;
    p.servo.f_speed = 10.0;
    let e = build::model(Variant::System, p.clone()).unwrap_err();
    assert_eq!(e.name, "servo.shaper_tuning", "{e}");
    assert!(e.why.contains("not stable"), "{e}");
    p.servo.shaper_tuning = ShaperTuning::Clamped;
    assert!(build::model(Variant::System, p).is_ok());
    for v in [0.0, 3.0, 1.5] {
        let mut p = Params::default();
        let err = variables::set_parameter(ModelKind::RpSystem, &mut p, Slot::ServoShaperTuning, v)
            .unwrap_err();
        assert!(err.contains("servo.shaper_tuning"), "{v}: {err}");
        assert_eq!(p, Params::default());
    }
    // RPDrive does not have the variable; RPSystem refuses a bad value with a message.
    assert!(variables::variables(ModelKind::RpDrive).all(|v| v.name != "servo.shaper_tuning"));
    let fmu = common::Fmu::new(ModelKind::RpSystem);
    assert_eq!(fmu.set_int("servo.shaper_tuning", 3), fmi2Error);
    fmu.expect_log("servo.shaper_tuning");
    // The unstable standstill: refused at the set that makes it, the parameters unchanged.
    let fmu = common::Fmu::new(ModelKind::RpSystem);
    assert_eq!(fmu.set_int("servo.shaper_tuning", 2), fmi2OK);
    assert_eq!(fmu.set("servo.f_speed", 10.0), fmi2OK);
    assert_eq!(fmu.set("servo.f_position", 1000.0), fmi2Error);
    fmu.expect_log("not stable at standstill");
    let mut p = closed_loop();
    p.servo.f_speed = 10.0;
    let before = p.clone();
    let err = variables::set_parameter(ModelKind::RpSystem, &mut p, Slot::ServoFPosition, 1000.0)
        .unwrap_err();
    assert!(err.contains("servo.shaper_tuning"), "{err}");
    assert_eq!(p, before, "a refused value changes nothing");
}

#[test]
fn both_standards_serve_the_tuning_they_are_given() {
    let want = build::model(Variant::System, coupled())
        .unwrap()
        .command()
        .clone();
    let clamped = build::model(Variant::System, Params::default())
        .unwrap()
        .command()
        .clone();
    for tuning in [1, 2] {
        let expect = if tuning == 2 { &want } else { &clamped };
        let fmu = common::Fmu::new(ModelKind::RpSystem);
        assert_eq!(fmu.set_int("supply.mode", 5), fmi2OK);
        assert_eq!(fmu.set("screw.lead", 0.04), fmi2OK);
        assert_eq!(fmu.set("arm.width", 0.8), fmi2OK);
        assert_eq!(fmu.set_int("servo.shaper_tuning", tuning), fmi2OK);
        fmu.init();
        assert_eq!(fmu.get("servo.f_shaper"), expect.shaper_frequency);
        assert_eq!(fmu.get("servo.zeta_shaper"), expect.shaper_zeta);

        let f3 = harness::Fmu3::cs(ModelKind::RpSystem);
        let vr = |n: &str| f3.vr(n);
        // SAFETY: a live FMI 3.0 instance in Instantiated state; one value per reference.
        unsafe {
            use rp_fmu::fmi3::exports::fmi3SetInt64;
            assert_eq!(fmi3SetInt64(f3.c, &vr("supply.mode"), 1, &5, 1), fmi3OK);
            assert_eq!(
                fmi3SetInt64(f3.c, &vr("servo.shaper_tuning"), 1, &i64::from(tuning), 1),
                fmi3OK
            );
        }
        assert_eq!(f3.set("screw.lead", 0.04), fmi3OK);
        assert_eq!(f3.set("arm.width", 0.8), fmi3OK);
        f3.init();
        assert_eq!(f3.get("servo.f_shaper"), expect.shaper_frequency);
        assert_eq!(f3.get("servo.zeta_shaper"), expect.shaper_zeta);
    }
}
