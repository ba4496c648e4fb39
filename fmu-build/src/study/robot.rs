//! The whole robot (issue 21) through the RPRobot, RPAxes and FlexibleArm FMUs: the
//! direct-on-line start of the rotation axis alone at 30, 40 and 50 Hz beside the
//! translational start, both axes started together, RPAxes + FlexibleArm co-simulated
//! against RPRobot, a point-to-point move in polar coordinates with both servos (90 degrees
//! and 100 mm) without and with input shaping, the end effector's path, the coupled modes
//! against the slider's radius and the frame's speed, and the lone arm spinning against the
//! published frequencies of a spinning cantilever.
//!
//! Every number is measured from the FMUs' outputs (the linear analysis from the crate's
//! linearization, which is the FMUs' directional derivative).

use super::output::{col, peak, save_csv, save_svg, scaled};
use super::signal::{frequency_after, mean_after, settling_time};
use crate::analysis::modes;
use crate::coupling;
use crate::plot::{Figure, Panel, Series};
use anyhow::{Context, Result};
use fmu_host::cosim::CosimOptions;
use fmu_host::importer::{self, SimOptions, Table};
use rp_fmu::model::linear;
use rp_fmu::variables::ModelKind;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Supply frequencies of the starts [Hz].
pub const FREQUENCIES: [f64; 3] = [30.0, 40.0, 50.0];
const POLE_PAIRS: f64 = 4.0;
const STOP: f64 = 1.0;
const STEP: f64 = 1e-4;
const TOL: f64 = 1e-6;
const RPM: f64 = 60.0 / (2.0 * PI);
/// The polar move: a quarter turn of the frame and 100 mm of the slider, both servos.
const MOVE_STOP: f64 = 1.5;
/// Residual vibration is measured over this window after both commands end [s].
const WINDOW: f64 = 0.5;
/// The shapers of the polar move: name, servo.shaper (both axes).
const SHAPERS: [(&str, f64); 3] = [("unshaped", 1.0), ("ZV", 2.0), ("ZVD", 3.0)];

/// Which axis a start drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Motor 1 alone: the frame turns.
    Rotation,
    /// Motor 2 alone: the slider moves along the screw.
    Translation,
    /// Both motors started together.
    Both,
}

impl Axis {
    fn name(self) -> &'static str {
        match self {
            Axis::Rotation => "rotation",
            Axis::Translation => "translation",
            Axis::Both => "both axes",
        }
    }

    /// RPRobot's start values: the supplies that start, the other shorted (external, 0 V).
    fn values(self, f: f64) -> Vec<(String, f64)> {
        let (trans, rot) = match self {
            Axis::Rotation => (4.0, 1.0),
            Axis::Translation => (1.0, 4.0),
            Axis::Both => (1.0, 1.0),
        };
        vec![
            ("supply.mode".into(), trans),
            ("supply.f".into(), f),
            ("rot.supply.mode".into(), rot),
            ("rot.supply.f".into(), f),
        ]
    }
}

/// One start's metrics.
#[derive(Clone, Debug)]
pub struct StartRow {
    /// The axis started.
    pub axis: Axis,
    /// Supply frequency [Hz].
    pub f: f64,
    /// Mean speed of the started motor over 0.3..1 s [r/min] (motor 2's when both start).
    pub n_mean: f64,
    /// Its synchronous speed 60 f / p [r/min].
    pub n_sync: f64,
    /// Mean frame speed over 0.3..1 s [r/min].
    pub frame_rpm: f64,
    /// Mean slider speed over 0.3..1 s [m/s].
    pub slider_v: f64,
    /// Peak speed of the started motor over synchronous, minus 1 [-].
    pub overshoot: f64,
    /// When it stays within 2 % of synchronous speed [s].
    pub settling: f64,
    /// Peak phase current of the started motor [A].
    pub i_peak: f64,
    /// Peak |tip deflection| [m].
    pub tip_peak: f64,
    /// The tip's ringing frequency after 0.3 s [Hz].
    pub tip_freq: f64,
}

/// RPAxes + FlexibleArm against RPRobot: peak tip of each [m].
#[derive(Clone, Debug)]
pub struct SplitRow {
    /// The axis started.
    pub axis: Axis,
    /// RPRobot's peak tip [m].
    pub robot: f64,
    /// RPAxes + FlexibleArm's peak tip [m].
    pub split: f64,
}

/// One polar move's metrics.
#[derive(Clone, Debug)]
pub struct MoveRow {
    /// The shaper.
    pub name: &'static str,
    /// When the later of the two shaped commands ends [s].
    pub end: f64,
    /// Peak |tip deflection| over [end, end + WINDOW] [m].
    pub residual_peak: f64,
    /// RMS tip deflection over the same window [m].
    pub residual_rms: f64,
    /// Peak |tip deflection| during the move [m].
    pub peak: f64,
    /// The end effector's distance from its final position when both commands end [m].
    pub path_error: f64,
    /// The shaper's tuning, both axes (closed loop) [Hz].
    pub f_shaper: f64,
}

/// One row of the spinning-cantilever comparison.
#[derive(Clone, Debug)]
pub struct SpinRow {
    /// Nondimensional speed gamma = Omega sqrt(rho A L^4 / EI).
    pub gamma: f64,
    /// In-plane lambda_1 and lambda_2 from the linearization.
    pub ours: [f64; 2],
    /// The same from the published out-of-plane values, sqrt(lambda^2 - gamma^2).
    pub published: [f64; 2],
}

/// What the robot study produced.
pub struct RobotReport {
    /// The direct starts.
    pub starts: Vec<StartRow>,
    /// The split against the whole.
    pub split: Vec<SplitRow>,
    /// The polar moves.
    pub moves: Vec<MoveRow>,
    /// The spinning cantilever.
    pub spinning: Vec<SpinRow>,
    /// Modes used for the spinning table.
    pub spinning_modes: usize,
    /// Files written.
    pub files: Vec<PathBuf>,
}

/// Out-of-plane lambda_1, lambda_2 of a spinning cantilever for gamma = 0..5 (physics.md).
pub const PUBLISHED: [(f64, f64, f64); 6] = [
    (0.0, 3.5160, 22.0345),
    (1.0, 3.6816, 22.1810),
    (2.0, 4.1373, 22.6149),
    (3.0, 4.7973, 23.3203),
    (4.0, 5.5850, 24.2734),
    (5.0, 6.4495, 25.4461),
];

fn sim(fmu: &Path, values: &[(String, f64)], stop: f64, outputs: &[&str]) -> Result<Table> {
    let opts = SimOptions {
        start: Some(0.0),
        stop: Some(stop),
        step: Some(STEP),
        tolerance: Some(TOL),
        start_values: values.to_vec(),
        outputs: outputs.iter().map(|s| s.to_string()).collect(),
        ..SimOptions::default()
    };
    importer::simulate(fmu, &opts)
        .with_context(|| format!("simulating {} with {values:?}", fmu.display()))
}

const START_OUTPUTS: [&str; 12] = [
    "motor.speed",
    "motor.i_a",
    "motor.i_b",
    "motor.i_c",
    "slider.v",
    "rot.omega",
    "rot.motor.speed",
    "rot.motor.i_a",
    "rot.motor.i_b",
    "rot.motor.i_c",
    "arm.w_tip",
    "tip.y",
];

fn start_row(axis: Axis, f: f64, t: &Table) -> Result<StartRow> {
    let (speed, currents) = match axis {
        Axis::Rotation => (
            "rot.motor.speed",
            ["rot.motor.i_a", "rot.motor.i_b", "rot.motor.i_c"],
        ),
        _ => ("motor.speed", ["motor.i_a", "motor.i_b", "motor.i_c"]),
    };
    let n_sync = 60.0 * f / POLE_PAIRS;
    let n = scaled(col(t, speed)?, RPM);
    let i_peak = currents
        .iter()
        .map(|c| col(t, c).map(peak))
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .fold(0.0, f64::max);
    Ok(StartRow {
        axis,
        f,
        n_mean: mean_after(&t.time, &n, 0.3),
        n_sync,
        frame_rpm: mean_after(&t.time, col(t, "rot.omega")?, 0.3) * RPM,
        slider_v: mean_after(&t.time, col(t, "slider.v")?, 0.3),
        overshoot: n.iter().cloned().fold(0.0, f64::max) / n_sync - 1.0,
        settling: settling_time(&t.time, &n, n_sync, 0.02),
        i_peak,
        tip_peak: peak(col(t, "arm.w_tip")?),
        tip_freq: frequency_after(&t.time, col(t, "arm.w_tip")?, 0.3),
    })
}

/// Progress callback of the caller, one tick per run.
pub type Tick<'a> = &'a mut dyn FnMut(&str);

/// Number of ticks [`run`] gives.
pub const TICKS: usize = 9 + 3 + SHAPERS.len() + 3;

/// Runs the robot study with the FMUs in `fmus`, writing CSV files and figures into `out`.
pub fn run(fmus: &Path, out: &Path, tick: Tick) -> Result<RobotReport> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let robot = fmus.join("RPRobot.fmu");
    let axes = fmus.join("RPAxes.fmu");
    let arm = fmus.join("FlexibleArm.fmu");
    let mut files = Vec::new();

    // The starts: each axis alone, both together, at the three supply frequencies.
    let mut starts = Vec::new();
    let mut runs: Vec<(Axis, f64, Table)> = Vec::new();
    for axis in [Axis::Rotation, Axis::Translation, Axis::Both] {
        for f in FREQUENCIES {
            let t = sim(&robot, &axis.values(f), STOP, &START_OUTPUTS)?;
            save_csv(
                out,
                &format!("RPRobot_{}_{f:.0}Hz.csv", axis.name().replace(' ', "_")),
                &t,
                &mut files,
            )?;
            starts.push(start_row(axis, f, &t)?);
            runs.push((axis, f, t));
            tick(&format!("RPRobot {} start at {f} Hz", axis.name()));
        }
    }
    let find = |axis: Axis, f: f64| {
        runs.iter()
            .find(|(a, g, _)| *a == axis && *g == f)
            .map(|(_, _, t)| t)
            .context("a start that was run")
    };
    let by_f = |axis: Axis, name: &str, k: f64| -> Result<Vec<Series>> {
        FREQUENCIES
            .iter()
            .map(|f| {
                let t = find(axis, *f)?;
                Ok(Series::new(
                    format!("{f:.0} Hz"),
                    t.time.clone(),
                    scaled(col(t, name)?, k),
                ))
            })
            .collect()
    };
    let fig = Figure {
        title: "RPRobot — direct-on-line start of motor 1 alone (the frame settles to 9 / 12 / 15 r/min)"
            .into(),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "frame speed [r/min]".into(),
                series: by_f(Axis::Rotation, "rot.omega", RPM)?,
            },
            Panel {
                y_label: "motor 1 current i_a [A]".into(),
                series: by_f(Axis::Rotation, "rot.motor.i_a", 1.0)?,
            },
            Panel {
                y_label: "tip deflection [mm]".into(),
                series: by_f(Axis::Rotation, "arm.w_tip", 1e3)?,
            },
        ],
    };
    save_svg(out, "robot_rotation_start.svg", &fig, &mut files)?;
    let mut panels = Vec::new();
    for f in FREQUENCIES {
        let series = [Axis::Rotation, Axis::Translation, Axis::Both]
            .iter()
            .map(|a| {
                let t = find(*a, f)?;
                let s = Series::new(a.name(), t.time.clone(), scaled(col(t, "arm.w_tip")?, 1e3));
                Ok(if *a == Axis::Both { s.dashed() } else { s })
            })
            .collect::<Result<Vec<_>>>()?;
        panels.push(Panel {
            y_label: format!("tip at {f:.0} Hz [mm]"),
            series,
        });
    }
    let fig = Figure {
        title: "RPRobot — tip deflection after a direct start of one axis or both".into(),
        x_label: "time [s]".into(),
        panels,
    };
    save_svg(out, "robot_starts_tip.svg", &fig, &mut files)?;

    // The split: RPAxes + FlexibleArm in fmu-build's master against RPRobot, 30 Hz.
    let mut split = Vec::new();
    let mut split_series = Vec::new();
    for axis in [Axis::Rotation, Axis::Translation, Axis::Both] {
        let opts = CosimOptions {
            start: Some(0.0),
            stop: Some(STOP),
            step: Some(STEP),
            tolerance: Some(TOL),
            drive_start_values: axis.values(30.0),
            ..CosimOptions::default()
        };
        let co = coupling::cosimulate(&axes, &arm, &opts).with_context(|| {
            format!("co-simulating RPAxes + FlexibleArm, {} start", axis.name())
        })?;
        save_csv(
            out,
            &format!(
                "cosim_RPAxes_FlexibleArm_{}_30Hz.csv",
                axis.name().replace(' ', "_")
            ),
            &co,
            &mut files,
        )?;
        let whole = find(axis, 30.0)?;
        split.push(SplitRow {
            axis,
            robot: peak(col(whole, "arm.w_tip")?),
            split: peak(col(&co, "arm.w_tip")?),
        });
        split_series.push(Panel {
            y_label: format!("{} start: tip [mm]", axis.name()),
            series: vec![
                Series::new(
                    "RPAxes + FlexibleArm",
                    co.time.clone(),
                    scaled(col(&co, "arm.w_tip")?, 1e3),
                ),
                Series::new(
                    "RPRobot (one FMU)",
                    whole.time.clone(),
                    scaled(col(whole, "arm.w_tip")?, 1e3),
                )
                .dashed(),
            ],
        });
        tick(&format!("RPAxes + FlexibleArm, {} start", axis.name()));
    }
    let fig = Figure {
        title: "RPAxes + FlexibleArm co-simulated at 1e-4 s against RPRobot (direct starts, 30 Hz)"
            .into(),
        x_label: "time [s]".into(),
        panels: split_series,
    };
    save_svg(out, "robot_split.svg", &fig, &mut files)?;

    // The polar move: both servos, 90 degrees and 100 mm, unshaped and shaped.
    let mut moves = Vec::new();
    let mut paths = Vec::new();
    let mut tips = Vec::new();
    let mut settling = Vec::new();
    for (name, shaper) in SHAPERS {
        let values: Vec<(String, f64)> = [
            ("supply.mode", 5.0),
            ("rot.supply.mode", 5.0),
            ("servo.distance", 0.1),
            ("rot.servo.distance", PI / 2.0),
            ("servo.shaper", shaper),
            ("rot.servo.shaper", shaper),
            ("servo.shaper_tuning", 2.0),
            ("rot.servo.shaper_tuning", 2.0),
        ]
        .iter()
        .map(|(n, v)| (n.to_string(), *v))
        .collect();
        let t = sim(
            &robot,
            &values,
            MOVE_STOP,
            &[
                "arm.w_tip",
                "tip.x",
                "tip.y",
                "servo.x_cmd",
                "rot.servo.x_cmd",
                "rot.phi",
                "slider.x",
            ],
        )?;
        save_csv(
            out,
            &format!("RPRobot_polar_move_{name}.csv"),
            &t,
            &mut files,
        )?;
        let end = command_end(&t.time, col(&t, "servo.x_cmd")?)
            .max(command_end(&t.time, col(&t, "rot.servo.x_cmd")?));
        let (rp, rr) = window(&t.time, col(&t, "arm.w_tip")?, end);
        let (tx, ty) = (col(&t, "tip.x")?, col(&t, "tip.y")?);
        let (fx, fy) = (tx[tx.len() - 1], ty[ty.len() - 1]);
        let k_end = t
            .time
            .iter()
            .position(|x| *x >= end)
            .unwrap_or(t.time.len() - 1);
        let f_shaper = shaper_frequency(&values)?;
        moves.push(MoveRow {
            name,
            end,
            residual_peak: rp,
            residual_rms: rr,
            peak: peak(col(&t, "arm.w_tip")?),
            path_error: (tx[k_end] - fx).hypot(ty[k_end] - fy),
            f_shaper,
        });
        paths.push(Series::new(name, scaled(tx, 1e3), scaled(ty, 1e3)));
        // The end effector's distance from its final point, from 0.5 s on [mm].
        let (ts, ds): (Vec<f64>, Vec<f64>) = t
            .time
            .iter()
            .zip(tx.iter().zip(ty))
            .filter(|(t, _)| **t >= 0.5)
            .map(|(t, (x, y))| (*t, 1e3 * (x - fx).hypot(y - fy)))
            .unzip();
        settling.push(Series::new(name, ts, ds));
        let s = Series::new(name, t.time.clone(), scaled(col(&t, "arm.w_tip")?, 1e3));
        tips.push(if name == "unshaped" { s } else { s.dashed() });
        tick(&format!("RPRobot polar move, {name}"));
    }
    let fig = Figure {
        title: "RPRobot — polar move with both servos: 90 degrees of the frame and 100 mm of the slider"
            .into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "tip deflection [mm]".into(),
            series: tips,
        }],
    };
    save_svg(out, "robot_polar_move_tip.svg", &fig, &mut files)?;
    let fig = Figure {
        title: "RPRobot — the end effector's path in the ground frame (tip.x, tip.y)".into(),
        x_label: "tip x [mm]".into(),
        panels: vec![Panel {
            y_label: "tip y [mm]".into(),
            series: paths,
        }],
    };
    save_svg(out, "robot_tip_path.svg", &fig, &mut files)?;
    let fig = Figure {
        title: "RPRobot — the end effector arriving: its distance from the final point".into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "distance from the final point [mm]".into(),
            series: settling,
        }],
    };
    save_svg(out, "robot_tip_settling.svg", &fig, &mut files)?;

    // The coupled modes: at rest with both servos holding, against the slider's radius; with
    // the frame turning at a constant speed (rot.supply.mode ideal) and the slider held by its
    // servo, against the speed.
    let servos = vec![
        ("supply.mode".to_string(), 5.0),
        ("rot.supply.mode".to_string(), 5.0),
    ];
    let s = modes::ModeSweep {
        kind: ModelKind::RpRobot,
        set: servos,
        name: "slider.r0".into(),
        from: 0.05,
        to: 0.5,
        count: 19,
        oscillatory_only: true,
    };
    let (csv, svg) = modes::sweep(&s, out)?;
    files.extend([csv, svg]);
    tick("RPRobot modes against the slider radius");
    let s = modes::ModeSweep {
        kind: ModelKind::RpRobot,
        set: vec![
            ("supply.mode".to_string(), 5.0),
            ("rot.supply.mode".to_string(), 3.0),
        ],
        name: "rot.supply.f".into(),
        from: 0.0,
        to: 300.0,
        count: 31,
        oscillatory_only: true,
    };
    let (csv, svg) = modes::sweep(&s, out)?;
    files.extend([csv, svg]);
    tick("RPRobot modes against the frame speed");

    // The lone arm spinning: Kane, Ryan and Banerjee's 10 m beam at gamma = 0..5.
    let spinning_modes = 6;
    let spinning = spinning_table(spinning_modes)?;
    tick("FlexibleArm spinning");
    Ok(RobotReport {
        starts,
        split,
        moves,
        spinning,
        spinning_modes,
        files,
    })
}

/// The in-plane frequencies of the spinning cantilever through the FlexibleArm's
/// linearization with base.omega at the operating point, as `fmu-build modes` gives them.
pub fn spinning_table(n_modes: usize) -> Result<Vec<SpinRow>> {
    let kind = ModelKind::FlexibleArm;
    let h = (12.0 * 2e-7 / 4e-4f64).sqrt();
    let beam = [
        ("arm.length", 10.0),
        ("arm.thickness", h),
        ("arm.width", 4e-4 / h),
        ("arm.E", 7e10),
        ("arm.rho", 3000.0),
        ("arm.zeta", 0.0),
        ("arm.n_modes", n_modes as f64),
    ];
    // sqrt(rho A L^4 / E I) [s].
    let scale = (3000.0 * 4e-4 * 1e4 / (7e10 * 2e-7f64)).sqrt();
    PUBLISHED
        .iter()
        .map(|&(gamma, l1, l2)| {
            let mut set: Vec<(String, f64)> =
                beam.iter().map(|(n, v)| (n.to_string(), *v)).collect();
            set.push(("base.omega".into(), gamma / scale));
            let (params, inputs) = modes::operating_point(kind, &set)?;
            let n = modes::linearize_at(kind, &params, &inputs)?;
            let m = linear::modes(&n.linear.a, &n.linear.coords);
            let mut f: Vec<f64> = m
                .iter()
                .filter(|m| m.frequency > 0.0)
                .map(|m| m.natural)
                .collect();
            f.sort_by(f64::total_cmp);
            let lam = |k: usize| f.get(k).map_or(f64::NAN, |f| 2.0 * PI * f * scale);
            let inplane = |l: f64| (l * l - gamma * gamma).sqrt();
            Ok(SpinRow {
                gamma,
                ours: [lam(0), lam(1)],
                published: [inplane(l1), inplane(l2)],
            })
        })
        .collect()
}

/// The closed-loop shaper tuning both servos of the move use [Hz] (RPRobot's
/// servo.f_shaper).
fn shaper_frequency(values: &[(String, f64)]) -> Result<f64> {
    let (params, _) = modes::operating_point(ModelKind::RpRobot, values)?;
    let modes = rp_fmu::model::tuning::shaper_modes(rp_fmu::model::Variant::Robot, &params)
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    Ok(modes[0].f_n)
}

/// Peak and RMS of y over [t0, t0 + WINDOW].
fn window(t: &[f64], y: &[f64], t0: f64) -> (f64, f64) {
    let w: Vec<f64> = t
        .iter()
        .zip(y)
        .filter(|(t, _)| **t >= t0 && **t <= t0 + WINDOW)
        .map(|(_, y)| *y)
        .collect();
    let rms = (w.iter().map(|v| v * v).sum::<f64>() / w.len().max(1) as f64).sqrt();
    (peak(&w), rms)
}

/// When the command reaches its final value for good [s].
fn command_end(t: &[f64], x_cmd: &[f64]) -> f64 {
    let last = x_cmd[x_cmd.len() - 1];
    t.iter()
        .zip(x_cmd)
        .filter(|(_, x)| (*x - last).abs() > 1e-12)
        .map(|(t, _)| *t)
        .fold(0.0, f64::max)
}

/// The robot's tables as Markdown.
pub fn markdown(r: &RobotReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "RPRobot, direct-on-line starts (the other axis on a shorted winding): motor 1 turns the frame through the 50:1 reducer, motor 2 the screw; speeds are the started motor's."
    );
    let _ = writeln!(s);
    let _ = writeln!(s, "| axis | supply | motor speed [r/min] (error) | frame [r/min] | slider [mm/s] | overshoot | within 2 % after | peak current | peak tip | tip frequency |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    for row in &r.starts {
        let _ = writeln!(
            s,
            "| {} | {:.0} Hz | {:.2} ({:+.3} %) | {:.3} | {:.2} | {:.1} % | {:.1} ms | {:.2} A | {:.3} mm | {:.2} Hz |",
            row.axis.name(),
            row.f,
            row.n_mean,
            (row.n_mean / row.n_sync - 1.0) * 100.0,
            row.frame_rpm,
            row.slider_v * 1e3,
            row.overshoot * 100.0,
            row.settling * 1e3,
            row.i_peak,
            row.tip_peak * 1e3,
            row.tip_freq
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "RPAxes + FlexibleArm co-simulated (fmu-build's master, 1e-4 s) against RPRobot, direct starts at 30 Hz: peak tip deflection."
    );
    let _ = writeln!(s);
    let _ = writeln!(s, "| start | RPRobot | RPAxes + FlexibleArm | difference |");
    let _ = writeln!(s, "|---|---|---|---|");
    for row in &r.split {
        let _ = writeln!(
            s,
            "| {} | {:.4} mm | {:.4} mm | {:+.2} % |",
            row.axis.name(),
            row.robot * 1e3,
            row.split * 1e3,
            (row.split / row.robot - 1.0) * 100.0
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "RPRobot polar move with both servos (supply.mode = rot.supply.mode = servo): the frame turns 90 degrees at 3 rad/s, 15 rad/s^2, the slider moves 100 mm at 0.2 m/s, 2 m/s^2 (trapezoids); shapers on both axes tuned to the closed-loop arm mode; residual tip vibration over the 500 ms after the later command ends."
    );
    let _ = writeln!(s);
    let _ = writeln!(s, "| command | shaper tuned to | both commands end | peak tip in the move | residual tip peak | residual tip RMS | end effector off its final point at the end |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    let base = r.moves.first().map(|m| m.residual_peak).unwrap_or(f64::NAN);
    for m in &r.moves {
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} s | {:.3} mm | {:.4} mm ({:.0} %) | {:.4} mm | {:.3} mm |",
            m.name,
            if m.name == "unshaped" {
                "-".to_string()
            } else {
                format!("{:.2} Hz", m.f_shaper)
            },
            m.end,
            m.peak * 1e3,
            m.residual_peak * 1e3,
            100.0 * m.residual_peak / base,
            m.residual_rms * 1e3,
            m.path_error * 1e3
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "The lone arm spinning (FlexibleArm linearized with base.omega at the operating point, {} modes, the 10 m beam of Kane, Ryan and Banerjee): in-plane lambda = w sqrt(rho A L^4 / EI) against the published out-of-plane values as sqrt(lambda^2 - gamma^2).",
        r.spinning_modes
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "| gamma | lambda_1 in plane | published | error | lambda_2 in plane | published | error |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for row in &r.spinning {
        let e = |k: usize| (row.ours[k] / row.published[k] - 1.0) * 100.0;
        let _ = writeln!(
            s,
            "| {:.0} | {:.4} | {:.4} | {:+.3} % | {:.4} | {:.4} | {:+.3} % |",
            row.gamma,
            row.ours[0],
            row.published[0],
            e(0),
            row.ours[1],
            row.published[1],
            e(1)
        );
    }
    s
}
