//! Active vibration control in the main job (issue 30): RPSystem with the servo and RPController
//! (the default design, designs/lqg.json) in the loop of fmu-host's master.
//!
//! - The 100 mm move (trapezoid, 0.2 m/s, 2 m/s^2) unshaped, with ZV and ZVD and with the
//!   feedback, at payloads 0, 50 and 100 g, the shapers tuned to the empty arm's first mode and
//!   the controller designed without knowing the payload: residual vibration, settling of the
//!   tip to 10 um, peak current.
//! - A tip hammer (a 2 N, 2 ms pulse of arm.F_tip) with the servo holding, without and with the
//!   feedback: the first mode's damping from the decay (physics.md's formula over its peaks),
//!   and the closed loop's first-mode pole identified by the matrix-pencil method against the
//!   design's prediction.
//!
//! The Monte Carlo over payload and stiffness runs on Dask (`python -m rpstudy control
//! montecarlo`); its committed result is in docs/figures/control_montecarlo.json, which the
//! summary quotes.

use super::output::{col, peak, save_csv, save_svg, scaled};
use crate::plot::{Figure, Panel, Series};
use anyhow::{Context, Result};
use fmu_host::cosim::{closed_loop, LoopOptions, Pulse};
use fmu_host::importer::{self, Fmu, SimOptions, Table};
use nalgebra::{Complex, DMatrix};
use rp_fmu::model::arm::Modal;
use rp_fmu::model::Params;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The controller's sample time and the communication step of every run here [s].
const STEP: f64 = 1e-3;
const TOL: f64 = 1e-6;
/// The payloads of the move table [kg].
pub const PAYLOADS: [f64; 3] = [0.0, 0.05, 0.1];
/// The move: distance [m], speed limit [m/s], acceleration limit [m/s^2].
const MOVE: [(&str, f64); 4] = [
    ("supply.mode", 5.0),
    ("servo.distance", 0.1),
    ("servo.v_max", 0.2),
    ("servo.a_max", 2.0),
];
const MOVE_STOP: f64 = 1.3;
/// Residual vibration window after the command ends [s].
pub const WINDOW: f64 = 0.5;
/// The tip's settling band [m].
pub const BAND: f64 = 10e-6;
/// The hammer: force [N], start [s], length [s]; the run's length [s].
pub const HAMMER: (f64, f64, f64) = (2.0, 0.05, 0.002);
const HAMMER_STOP: f64 = 1.0;
/// The progress ticks [`run`] gives: the move table's runs and the two hammers.
pub const TICKS: usize = PAYLOADS.len() * COMMANDS.len() + 2;

/// The Monte Carlo's committed summary, in the workspace.
pub const MONTECARLO: &str = "docs/figures/control_montecarlo.json";

/// The commands of the move table: label, servo.shaper, feedback.
const COMMANDS: [(&str, f64, bool); 4] = [
    ("unshaped", 1.0, false),
    ("ZV", 2.0, false),
    ("ZVD", 3.0, false),
    ("feedback (LQG)", 1.0, true),
];

/// One move: the command at a payload.
#[derive(Clone, Debug)]
pub struct MoveRow {
    /// The command's label.
    pub command: &'static str,
    /// arm.m_tip [kg].
    pub payload: f64,
    /// Peak |tip deflection| over [end, end + WINDOW] after the command's end [m].
    pub residual: f64,
    /// From the command's end until the tip stays within +-BAND [s] (NaN: never in the run).
    pub settling: f64,
    /// Peak |motor.i_q| over the run [A].
    pub i_peak: f64,
    /// Peak |servo.i_q_ff| (the controller's share) [A].
    pub i_ff_peak: f64,
}

/// The hammer's decay, with and without the feedback.
#[derive(Clone, Debug)]
pub struct HammerRow {
    /// With RPController in the loop.
    pub feedback: bool,
    /// The first mode's damping ratio from the decay of the tip's peaks [-].
    pub zeta_decay: f64,
    /// Its damped frequency from the peaks' spacing [Hz].
    pub f_decay: f64,
    /// The first-mode pole identified by the matrix pencil: natural frequency [Hz].
    pub f_pencil: f64,
    /// Its damping ratio [-].
    pub zeta_pencil: f64,
    /// Peak |tip deflection| [m].
    pub tip_peak: f64,
    /// Peak |servo.i_q_ff| [A].
    pub i_ff_peak: f64,
    /// Peak |motor.i_q| [A].
    pub i_peak: f64,
}

/// What the control study produced.
pub struct ControlReport {
    /// The move table.
    pub moves: Vec<MoveRow>,
    /// Passive, then with the feedback.
    pub hammer: Vec<HammerRow>,
    /// The design's predicted first-mode pole of the empty arm: natural frequency [Hz],
    /// damping ratio (designs/lqg.json).
    pub design_pole: (f64, f64),
    /// The Monte Carlo's committed summary, if the file is there.
    pub montecarlo: Option<serde_json::Value>,
    /// Files written.
    pub files: Vec<PathBuf>,
}

/// The closed loop of `plant` and `ctrl` with the plant's `values` and a hammer if given.
fn loop_run(
    plant: &Fmu,
    ctrl: &Fmu,
    values: &[(&str, f64)],
    stop: f64,
    hammer: bool,
) -> Result<Table> {
    let opts = LoopOptions {
        start: Some(0.0),
        stop: Some(stop),
        step: Some(STEP),
        tolerance: Some(TOL),
        plant_start_values: values.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        pulses: if hammer {
            vec![Pulse {
                input: "arm.F_tip".into(),
                value: HAMMER.0,
                t0: HAMMER.1,
                duration: HAMMER.2,
            }]
        } else {
            Vec::new()
        },
        ..LoopOptions::default()
    };
    closed_loop(plant, ctrl, &opts).with_context(|| format!("the closed loop with {values:?}"))
}

/// The plant alone with `values` (no controller: its added current stays 0), and a hammer if
/// given (one step for each pulse's start and end, the rest at STEP).
fn open_run(plant: &Path, values: &[(&str, f64)], stop: f64, hammer: bool) -> Result<Table> {
    let mut start_values: Vec<(String, f64)> =
        values.iter().map(|(n, v)| (n.to_string(), *v)).collect();
    if !hammer {
        let opts = SimOptions {
            start: Some(0.0),
            stop: Some(stop),
            step: Some(STEP),
            tolerance: Some(TOL),
            start_values,
            ..SimOptions::default()
        };
        return importer::simulate(plant, &opts)
            .with_context(|| format!("simulating the plant with {values:?}"));
    }
    // The hammer through the same master as the feedback run, with a controller that drives
    // nothing: the plant's added current at 0.
    start_values.push(("servo.i_q_ff".into(), 0.0));
    let fmu = Fmu::load(plant)?;
    let opts = LoopOptions {
        start: Some(0.0),
        stop: Some(stop),
        step: Some(STEP),
        tolerance: Some(TOL),
        plant_start_values: start_values,
        pulses: vec![Pulse {
            input: "arm.F_tip".into(),
            value: HAMMER.0,
            t0: HAMMER.1,
            duration: HAMMER.2,
        }],
        ..LoopOptions::default()
    };
    fmu_host::cosim::plant_only(&fmu, &opts).context("the passive hammer")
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

/// The move's metrics of a run.
fn move_metrics(command: &'static str, payload: f64, t: &Table) -> Result<MoveRow> {
    let end = command_end(&t.time, col(t, "servo.x_cmd")?);
    let w = col(t, "arm.w_tip")?;
    let residual = t
        .time
        .iter()
        .zip(w)
        .filter(|(t, _)| **t >= end && **t <= end + WINDOW)
        .fold(0.0f64, |m, (_, y)| m.max(y.abs()));
    let last_out = t
        .time
        .iter()
        .zip(w)
        .filter(|(_, y)| y.abs() > BAND)
        .map(|(t, _)| *t)
        .fold(f64::NEG_INFINITY, f64::max);
    let settling = if last_out >= t.time[t.time.len() - 1] - STEP {
        f64::NAN
    } else {
        (last_out - end).max(0.0)
    };
    Ok(MoveRow {
        command,
        payload,
        residual,
        settling,
        i_peak: peak(col(t, "motor.i_q")?),
        i_ff_peak: t.column("servo.i_q_ff").map_or(0.0, peak),
    })
}

/// The damping ratio [-] and damped frequency [Hz] of the decay of `y` after `t0`, from its
/// positive peaks: physics.md's zeta = ln(a_k / a_{k+m}) / sqrt(4 pi^2 m^2 + ln(...)^2) from
/// the first peak to the last one above `floor` times the first (at most `m_max` periods on).
pub fn decay_damping(t: &[f64], y: &[f64], t0: f64, floor: f64, m_max: usize) -> (f64, f64) {
    let mut peaks: Vec<(f64, f64)> = Vec::new();
    for k in 1..y.len() - 1 {
        if t[k] > t0 && y[k] > 0.0 && y[k] >= y[k - 1] && y[k] > y[k + 1] {
            // The parabola through the three samples: the peak between them.
            let (a, b, c) = (y[k - 1], y[k], y[k + 1]);
            let d = 0.5 * (a - c) / (a - 2.0 * b + c);
            let h = t[k + 1] - t[k];
            peaks.push((t[k] + d * h, b - 0.25 * (a - c) * d));
        }
    }
    if peaks.len() < 2 {
        return (f64::NAN, f64::NAN);
    }
    let first = peaks[0];
    let m = peaks
        .iter()
        .take(m_max + 1)
        .enumerate()
        .skip(1)
        .filter(|(_, p)| p.1 > floor * first.1)
        .map(|(k, _)| k)
        .next_back()
        .unwrap_or(1);
    let l = (first.1 / peaks[m].1).ln();
    let zeta = l / (4.0 * PI * PI * (m * m) as f64 + l * l).sqrt();
    let f_d = m as f64 / (peaks[m].0 - first.0);
    (zeta, f_d)
}

/// The poles (continuous, s = ln(z) / dt) of `y` sampled every `dt`, by the matrix-pencil
/// method of order `m` (Hua and Sarkar 1990).
pub fn matrix_pencil(y: &[f64], dt: f64, m: usize) -> Vec<Complex<f64>> {
    let n = y.len();
    let l = n / 2;
    let rows = n - l;
    let y1 = DMatrix::from_fn(rows, l, |i, j| y[i + j]);
    let y2 = DMatrix::from_fn(rows, l, |i, j| y[i + j + 1]);
    let svd = y1.clone().svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Vec::new();
    };
    let m = m.min(l);
    let u_m = u.columns(0, m).into_owned();
    let v_m = v_t.rows(0, m).transpose();
    let s_inv = DMatrix::from_diagonal(&svd.singular_values.rows(0, m).map(|s| 1.0 / s));
    let a = &s_inv * u_m.transpose() * &y2 * v_m;
    a.complex_eigenvalues()
        .iter()
        .map(|z| {
            let ln = Complex::new(z.norm().ln(), z.arg());
            ln / dt
        })
        .collect()
}

/// The pole of `poles` nearest (natural frequency, damping) `(f, zeta)`: its natural frequency
/// [Hz] and damping ratio.
fn nearest(poles: &[Complex<f64>], f: f64, zeta: f64) -> (f64, f64) {
    poles
        .iter()
        .filter(|p| p.im > 0.0)
        .map(|p| (p.norm() / (2.0 * PI), -p.re / p.norm()))
        .min_by(|a, b| {
            let d = |x: &(f64, f64)| ((x.0 - f) / f).powi(2) + (x.1 - zeta).powi(2);
            d(a).total_cmp(&d(b))
        })
        .unwrap_or((f64::NAN, f64::NAN))
}

/// The design's predicted first-mode pole of the empty arm (designs/lqg.json as the FMU
/// carries it): natural frequency [Hz] and damping.
pub fn design_pole(ctrl: &Fmu) -> Result<(f64, f64)> {
    let text = std::fs::read_to_string(ctrl.dir().join("resources/controller.json"))
        .context("reading the controller's design from its resources")?;
    let d: serde_json::Value = serde_json::from_str(&text)?;
    let arm = &d["closed_loop"]["empty_arm"]["arm"];
    match (arm["f_n"].as_f64(), arm["zeta"].as_f64()) {
        (Some(f), Some(z)) => Ok((f, z)),
        _ => anyhow::bail!("the design states no closed-loop arm pole"),
    }
}

/// The hammer's metrics of a run.
fn hammer_metrics(feedback: bool, t: &Table, pole: (f64, f64)) -> Result<HammerRow> {
    let w = col(t, "arm.w_tip")?;
    let after = HAMMER.1 + HAMMER.2 + 0.01;
    // The decay of the first mode's share of the tip (the tip itself also carries the second
    // mode, 117 Hz, whose peaks would be counted): the passive arm keeps ringing, 10 periods of
    // its own decay; the damped one its first periods, down to a tenth.
    let w1 = col(t, "arm.w_mode[1]")?;
    let (zeta_decay, f_decay) = if feedback {
        decay_damping(&t.time, w1, after, 0.1, 3)
    } else {
        decay_damping(&t.time, w1, after, 0.1, 10)
    };
    let from = t.time.iter().position(|&x| x >= after).unwrap_or(0);
    let len = if feedback { 200 } else { 400 }.min(w.len() - from);
    let scale = peak(&w[from..from + len]).max(1e-30);
    let y: Vec<f64> = w[from..from + len].iter().map(|v| v / scale).collect();
    let poles = matrix_pencil(&y, STEP, 12);
    let target = if feedback { pole } else { (18.6, 0.01) };
    let (f_pencil, zeta_pencil) = nearest(&poles, target.0, target.1);
    Ok(HammerRow {
        feedback,
        zeta_decay,
        f_decay,
        f_pencil,
        zeta_pencil,
        tip_peak: peak(w),
        i_ff_peak: t.column("servo.i_q_ff").map_or(0.0, peak),
        i_peak: peak(col(t, "motor.i_q")?),
    })
}

/// Runs the move table and the hammer with the FMUs in `fmus` and writes their CSV files,
/// figures and the JSON summary into `out`.
pub fn run(fmus: &Path, out: &Path, tick: &mut dyn FnMut(&str)) -> Result<ControlReport> {
    let plant_path = fmus.join("RPSystem.fmu");
    let plant = Fmu::load(&plant_path)?;
    let ctrl = Fmu::load(&fmus.join("RPController.fmu"))?;
    let mut files = Vec::new();
    let f_empty = Modal::new(&Params::default().arm).frequency_hz(0);
    let mut moves = Vec::new();
    let mut traces: Vec<(String, Table)> = Vec::new();
    for m in PAYLOADS {
        for (label, shaper, feedback) in COMMANDS {
            let mut values: Vec<(&str, f64)> = MOVE.to_vec();
            values.push(("arm.m_tip", m));
            values.push(("servo.shaper", shaper));
            // The shapers are tuned to the empty arm's mode whatever the payload.
            values.push(("servo.shaper_f", f_empty));
            let t = if feedback {
                loop_run(&plant, &ctrl, &values, MOVE_STOP, false)?
            } else {
                open_run(&plant_path, &values, MOVE_STOP, false)?
            };
            moves.push(move_metrics(label, m, &t)?);
            traces.push((format!("{label}, {:.0} g", m * 1e3), t));
            tick(&format!("move, {label}, {:.0} g", m * 1e3));
        }
    }
    let pole = design_pole(&ctrl)?;
    let hold = [("supply.mode", 5.0), ("servo.distance", 0.0)];
    let passive = open_run(&plant_path, &hold, HAMMER_STOP, true)?;
    tick("hammer, passive");
    let active = loop_run(&plant, &ctrl, &hold, HAMMER_STOP, true)?;
    tick("hammer, feedback");
    let hammer = vec![
        hammer_metrics(false, &passive, pole)?,
        hammer_metrics(true, &active, pole)?,
    ];
    save_csv(out, "control_hammer_passive.csv", &passive, &mut files)?;
    save_csv(out, "control_hammer_feedback.csv", &active, &mut files)?;
    for (name, t) in traces.iter().filter(|(n, _)| n.ends_with(", 50 g")) {
        let tag = name
            .split(',')
            .next()
            .unwrap_or("")
            .replace(' ', "_")
            .replace(['(', ')'], "");
        save_csv(out, &format!("control_move_{tag}_50g.csv"), t, &mut files)?;
    }
    // Figures: the tip after the move at 50 g; the hammer's decay.
    let mut series = Vec::new();
    for (name, t) in traces.iter().filter(|(n, _)| n.ends_with(", 50 g")) {
        series.push(Series::new(
            name.clone(),
            t.time.clone(),
            scaled(col(t, "arm.w_tip")?, 1e3),
        ));
    }
    let fig = Figure {
        title: "100 mm move with a 50 g payload: the shapers tuned to the empty arm, the LQG designed without the payload".into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "tip deflection [mm]".into(),
            series,
        }],
    };
    save_svg(out, "control_move_50g.svg", &fig, &mut files)?;
    let fig = Figure {
        title: format!(
            "Tip hammer ({} N for {} ms) with the servo holding: the passive arm and the feedback",
            HAMMER.0,
            HAMMER.2 * 1e3
        ),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "tip deflection [mm]".into(),
                series: vec![
                    Series::new(
                        "passive",
                        passive.time.clone(),
                        scaled(col(&passive, "arm.w_tip")?, 1e3),
                    ),
                    Series::new(
                        "feedback",
                        active.time.clone(),
                        scaled(col(&active, "arm.w_tip")?, 1e3),
                    ),
                ],
            },
            Panel {
                y_label: "servo.i_q_ff [A]".into(),
                series: vec![Series::new(
                    "feedback",
                    active.time.clone(),
                    col(&active, "servo.i_q_ff")?.to_vec(),
                )],
            },
        ],
    };
    save_svg(out, "control_hammer.svg", &fig, &mut files)?;
    let montecarlo = crate::packaging::pipeline::workspace_root()
        .ok()
        .and_then(|r| std::fs::read_to_string(r.join(MONTECARLO)).ok())
        .and_then(|s| serde_json::from_str(&s).ok());
    Ok(ControlReport {
        moves,
        hammer,
        design_pole: pole,
        montecarlo,
        files,
    })
}

fn um(x: f64) -> String {
    format!("{:.1}", x * 1e6)
}

/// The summary's section.
pub fn summary(r: &ControlReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "## Active vibration control (RPController in the loop)\n\n\
         RPSystem with the servo and RPController (designs/lqg.json: LQG on the root strain, \
         the drive's one-sample delay, T_s = 1 ms) in fmu-host's master at 1 ms.\n\n\
         The 100 mm move (trapezoid, 0.2 m/s, 2 m/s^2), the shapers tuned to the empty arm's \
         {:.2} Hz and the controller designed without knowing the payload. Residual: peak tip \
         over {WINDOW} s after the command ends; settling: from the command's end until the tip \
         stays within {} um.\n",
        Modal::new(&Params::default().arm).frequency_hz(0),
        BAND * 1e6
    );
    let _ = writeln!(
        s,
        "| command | payload | residual peak [um] | settling [s] | peak i_q [A] | peak i_q_ff [A] |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for m in &r.moves {
        let settle = if m.settling.is_nan() {
            "> run".into()
        } else {
            format!("{:.3}", m.settling)
        };
        let _ = writeln!(
            s,
            "| {} | {:.0} g | {} | {settle} | {:.2} | {:.2} |",
            m.command,
            m.payload * 1e3,
            um(m.residual),
            m.i_peak,
            m.i_ff_peak
        );
    }
    let _ = writeln!(
        s,
        "\nThe tip hammer ({} N for {} ms at t = {} s) with the servo holding; the first mode's \
         damping from the decay of its share of the tip's peaks (arm.w_mode[1]), and its pole by the matrix pencil against \
         the design's prediction ({:.2} Hz, damping {:.3}):\n",
        HAMMER.0,
        HAMMER.2 * 1e3,
        HAMMER.1,
        r.design_pole.0,
        r.design_pole.1
    );
    let _ = writeln!(
        s,
        "| | damping (decay) | f_d (decay) [Hz] | pole: f_n [Hz] | pole: damping | peak tip [um] | peak i_q_ff [A] | peak i_q [A] |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for h in &r.hammer {
        let _ = writeln!(
            s,
            "| {} | {:.4} | {:.2} | {:.2} | {:.4} | {} | {:.2} | {:.2} |",
            if h.feedback { "feedback" } else { "passive" },
            h.zeta_decay,
            h.f_decay,
            h.f_pencil,
            h.zeta_pencil,
            um(h.tip_peak),
            h.i_ff_peak,
            h.i_peak
        );
    }
    if let Some(mc) = &r.montecarlo {
        let _ = writeln!(
            s,
            "\nMonte Carlo on Dask (`python -m rpstudy control montecarlo`, committed in \
             docs/figures/control_montecarlo.json): {} samples over payload 0-100 g, arm E \
             +-15 %, screw stiffness +-20 %: {} stable ({:.1} %), hammer damping min {:.3} / \
             median {:.3}, residual after the 100 mm move max {} um.\n",
            mc["samples"].as_u64().unwrap_or(0),
            mc["stable"].as_u64().unwrap_or(0),
            100.0 * mc["stable_fraction"].as_f64().unwrap_or(f64::NAN),
            mc["zeta_min"].as_f64().unwrap_or(f64::NAN),
            mc["zeta_median"].as_f64().unwrap_or(f64::NAN),
            um(mc["residual_max"].as_f64().unwrap_or(f64::NAN))
        );
    }
    s
}
