//! RPSystem with RPController in the loop of fmu-host's master (the packaged FMUs of
//! RP_FMU_DIR): a tip hammer with the servo holding, passive and with the feedback, the first
//! mode's damping from the decay and its pole against the design's prediction; the current
//! within the drive's limit; the FMI 3.0 pair with the controller's clock driven by the host in
//! Event Mode against the FMI 2.0 pair sampling on its own grid.

mod common;

use fmu_build::study::control::{decay_damping, design_pole, matrix_pencil, HAMMER};
use fmu_host::cosim::{closed_loop, plant_only, LoopOptions, Pulse};
use fmu_host::importer::{Fmu, Table};

const STEP: f64 = 1e-3;

fn opts(clocked: bool, stop: f64) -> LoopOptions {
    LoopOptions {
        start: Some(0.0),
        stop: Some(stop),
        step: Some(STEP),
        tolerance: Some(1e-6),
        plant_start_values: vec![("supply.mode".into(), 5.0), ("servo.distance".into(), 0.0)],
        pulses: vec![Pulse {
            input: "arm.F_tip".into(),
            value: HAMMER.0,
            t0: HAMMER.1,
            duration: HAMMER.2,
        }],
        clocked,
        ..LoopOptions::default()
    }
}

/// The identified pole nearest (f, zeta): natural frequency [Hz] and damping.
fn pole_near(t: &Table, f: f64, zeta: f64) -> (f64, f64) {
    let w = t.column("arm.w_tip").unwrap();
    let from = t
        .time
        .iter()
        .position(|&x| x >= HAMMER.1 + HAMMER.2 + 0.01)
        .unwrap();
    let y = &w[from..from + 300];
    let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let y: Vec<f64> = y.iter().map(|v| v / scale).collect();
    matrix_pencil(&y, STEP, 12)
        .into_iter()
        .filter(|p| p.im > 0.0)
        .map(|p| (p.norm() / (2.0 * std::f64::consts::PI), -p.re / p.norm()))
        .min_by(|a, b| {
            let d = |x: &(f64, f64)| ((x.0 - f) / f).powi(2) + (x.1 - zeta).powi(2);
            d(a).total_cmp(&d(b))
        })
        .unwrap()
}

#[test]
fn a_tip_hammer_decays_as_the_design_predicts() {
    let dir = common::fmu_dir();
    let plant = Fmu::load(&dir.join("RPSystem.fmu")).unwrap();
    let ctrl = Fmu::load(&dir.join("RPController.fmu")).unwrap();
    let (f_design, zeta_design) = design_pole(&ctrl).unwrap();
    // Passive: the clamped arm's 18.6 Hz, damping 0.01, from ten periods of the first mode's
    // share of the tip and from the identified pole.
    let passive = plant_only(&plant, &opts(false, 1.0)).unwrap();
    let (zeta, f_d) = decay_damping(
        &passive.time,
        passive.column("arm.w_mode[1]").unwrap(),
        HAMMER.1 + HAMMER.2,
        0.1,
        10,
    );
    assert!(
        (zeta - 0.01).abs() < 5e-4 && (f_d - 18.6).abs() < 0.05,
        "{zeta} {f_d}"
    );
    let (f, z) = pole_near(&passive, 18.6, 0.01);
    assert!(
        (f - 18.6).abs() < 0.05 && (z - 0.01).abs() < 5e-4,
        "{f} {z}"
    );
    // The feedback: the design's first-mode pole within 10 % in frequency and damping, damping
    // at least 0.3, the controller's current within the drive's limit (10 A) and unsaturated.
    let active = closed_loop(&plant, &ctrl, &opts(false, 1.0)).unwrap();
    let (f, z) = pole_near(&active, f_design, zeta_design);
    assert!(
        (f - f_design).abs() < 0.1 * f_design && (z - zeta_design).abs() < 0.1 * zeta_design,
        "identified {f} Hz, damping {z}; the design's {f_design} Hz, {zeta_design}"
    );
    assert!(z >= 0.3, "damping {z}");
    let i_ff = active.peak_abs("servo.i_q_ff").unwrap();
    assert!(i_ff > 0.5 && i_ff < 0.99 * 10.0, "peak i_q_ff {i_ff} A");
    assert!(active.peak_abs("motor.i_q").unwrap() < 10.0);
    // The first mode rings down: after 0.3 s its share of the tip is below 1 % of the passive
    // arm's. (The tip as a whole keeps the second mode, 117 Hz, which the design leaves at its
    // passive damping of 0.01 and which the controller's current excites a little.)
    let late = |t: &Table| {
        t.time
            .iter()
            .zip(t.column("arm.w_mode[1]").unwrap())
            .filter(|(t, _)| **t > 0.35)
            .fold(0.0f64, |m, (_, w)| m.max(w.abs()))
    };
    assert!(
        late(&active) < 0.01 * late(&passive),
        "{} vs {}",
        late(&active),
        late(&passive)
    );
}

#[test]
fn the_host_drives_the_fmi3_controllers_clock_to_the_same_loop() {
    let dir = common::fmu_dir();
    let run = |sub: &str, clocked: bool| {
        let plant = Fmu::load(&dir.join(sub).join("RPSystem.fmu")).unwrap();
        let ctrl = Fmu::load(&dir.join(sub).join("RPController.fmu")).unwrap();
        closed_loop(&plant, &ctrl, &opts(clocked, 0.3)).unwrap()
    };
    let fmi2 = run("", false);
    let fmi3 = run("fmi3", true);
    let fmi3_grid = run("fmi3", false);
    for name in ["arm.w_tip", "servo.i_q_ff", "slider.x"] {
        let a = fmi2.column(name).unwrap();
        let scale = fmi2.peak_abs(name).unwrap();
        for other in [&fmi3, &fmi3_grid] {
            let b = other.column(name).unwrap();
            let worst = a
                .iter()
                .zip(b)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(worst <= 1e-9 * scale, "{name}: {worst} of {scale}");
        }
    }
}
