//! The digital drive (issue 29): the servo sampled at 16, 8 and 4 kHz against the continuous
//! one, through the RPSystem FMU. The current loop's step response (the computation delay
//! and the zero-order hold visible), the 100 mm servo move with the continuous tuning mapped
//! and with the current loop retuned to the sampling rate, and the closed-loop shaper, whose
//! linearization knows the continuous servo only.

use super::output::{col, peak, save_csv, save_svg, scaled};
use crate::plot::{Figure, Panel, Series};
use anyhow::{Context, Result};
use fmu_host::importer::{self, SimOptions, Table};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Progress ticks of [`run`]: the four step responses and the eleven moves.
pub const TICKS: usize = 4 + 11;
/// The sample rates compared [Hz]; 0 is the continuous servo.
pub const RATES: [f64; 4] = [0.0, 16e3, 8e3, 4e3];
/// The q-current step of the step response [A].
const I_STEP: f64 = 2.0;
/// The current loop's bandwidth when retuned to the sampling rate: f_sample / 12, a phase
/// margin of about 45 degrees with the 1.5 periods of delay (one of computation, half of the
/// hold) at the crossover of a pole-zero-cancelling PI.
pub const RETUNE: f64 = 12.0;
/// The default current-loop bandwidth [Hz] (servo.f_current).
const F_CURRENT: f64 = 1000.0;
/// The move's residual vibration window after the command ends [s].
const WINDOW: f64 = 0.5;

/// The current step response at one rate.
#[derive(Clone, Debug)]
pub struct StepRow {
    /// Sample rate [Hz] (0: continuous).
    pub f_sample: f64,
    /// When i_q first leaves 0 (passes 1 % of the step) [s].
    pub dead: f64,
    /// When i_q reaches 63 % of the step [s].
    pub t63: f64,
    /// Overshoot over the step [-].
    pub overshoot: f64,
}

/// One servo move.
#[derive(Clone, Debug)]
pub struct MoveRow {
    /// Sample rate [Hz] (0: continuous).
    pub f_sample: f64,
    /// Current-loop bandwidth [Hz].
    pub f_current: f64,
    /// Shaper: 1 none, 2 ZV (closed-loop tuning).
    pub shaper: f64,
    /// Peak following error over the move [m].
    pub error_peak: f64,
    /// RMS following error over the move [m].
    pub error_rms: f64,
    /// Peak tip deflection over the window after the command ends [m].
    pub residual: f64,
    /// Peak |i_q| [A].
    pub i_q_peak: f64,
    /// The tip's ringing frequency after the move [Hz].
    pub ringing: f64,
}

/// What the study produced.
pub struct DriveReport {
    /// The current step at each rate of [`RATES`].
    pub steps: Vec<StepRow>,
    /// The moves: each rate mapped and retuned, then ZV with the closed-loop tuning.
    pub moves: Vec<MoveRow>,
    /// The closed-loop shaper's frequency (servo.f_shaper, from the continuous linearization)
    /// [Hz].
    pub f_shaper: f64,
    /// Files written.
    pub files: Vec<PathBuf>,
}

fn simulate(
    fmu: &Path,
    stop: f64,
    step: f64,
    values: &[(&str, f64)],
    outputs: &[&str],
) -> Result<Table> {
    let opts = SimOptions {
        start: Some(0.0),
        stop: Some(stop),
        step: Some(step),
        tolerance: Some(1e-6),
        start_values: values.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        outputs: outputs.iter().map(|s| s.to_string()).collect(),
        ..SimOptions::default()
    };
    importer::simulate(fmu, &opts).with_context(|| format!("simulating the drive with {values:?}"))
}

fn label(f: f64) -> String {
    if f == 0.0 {
        "continuous".into()
    } else {
        format!("{:.0} kHz", f / 1e3)
    }
}

/// The first time `y` passes `level` (in the step's direction) [s].
fn first_above(t: &[f64], y: &[f64], level: f64) -> f64 {
    t.iter()
        .zip(y)
        .find(|(_, y)| **y >= level)
        .map_or(f64::NAN, |(t, _)| *t)
}

/// Runs the study with the FMUs in `fmus`, writing CSV and SVG files into `out`.
pub fn run(fmus: &Path, out: &Path, tick: &mut dyn FnMut(&str)) -> Result<DriveReport> {
    let system = fmus.join("RPSystem.fmu");
    let mut files = Vec::new();

    // The current loop: servo.control = current, servo.i_q_ref stepping to I_STEP at t = 0
    // (its start value), the rotor free; 3 ms every 2 us.
    let mut steps = Vec::new();
    let mut step_series = Vec::new();
    let mut volt_series = Vec::new();
    let mut table: Option<Table> = None;
    let mut names = Vec::new();
    let mut columns = Vec::new();
    for f in RATES {
        let t = simulate(
            &system,
            3e-3,
            2e-6,
            &[
                ("supply.mode", 5.0),
                ("servo.control", 3.0),
                ("servo.i_q_ref", I_STEP),
                ("servo.f_sample", f),
            ],
            &["motor.i_q", "motor.u_q"],
        )?;
        let i_q = col(&t, "motor.i_q")?;
        steps.push(StepRow {
            f_sample: f,
            dead: first_above(&t.time, i_q, 0.01 * I_STEP),
            t63: first_above(&t.time, i_q, 0.632 * I_STEP),
            overshoot: (peak(i_q) / I_STEP - 1.0).max(0.0),
        });
        let ms = scaled(&t.time, 1e3);
        step_series.push(Series::new(label(f), ms.clone(), i_q.to_vec()));
        volt_series.push(Series::new(label(f), ms, col(&t, "motor.u_q")?.to_vec()));
        names.push(format!("i_q_{}_A", label(f).replace(' ', "")));
        columns.push(i_q.to_vec());
        table.get_or_insert_with(|| t.clone());
        tick(&format!("drive: current step, {}", label(f)));
    }
    let time = table.map(|t| t.time).unwrap_or_default();
    let mut csv = Table::new(names);
    for (k, t) in time.iter().enumerate() {
        let row: Vec<f64> = columns.iter().map(|c| c[k]).collect();
        csv.push(*t, &row);
    }
    save_csv(out, "drive_current_step.csv", &csv, &mut files)?;
    let fig = Figure {
        title: format!(
            "Current loop, servo.i_q_ref step to {I_STEP} A — continuous and sampled (servo.delay = 1)"
        ),
        x_label: "time [ms]".into(),
        panels: vec![
            Panel {
                y_label: "q current [A]".into(),
                series: step_series,
            },
            Panel {
                y_label: "q voltage [V]".into(),
                series: volt_series,
            },
        ],
    };
    save_svg(out, "drive_current_step.svg", &fig, &mut files)?;

    // The move: the default 100 mm trapezoid; at each rate the continuous tuning mapped and
    // the current loop retuned to f_sample / RETUNE; then ZV with the closed-loop tuning.
    let outputs = [
        "arm.w_tip",
        "servo.x_cmd",
        "servo.error",
        "motor.i_q",
        "servo.f_shaper",
    ];
    let mut moves = Vec::new();
    let mut move_series = Vec::new();
    let mut f_shaper = f64::NAN;
    let mut cases = Vec::new();
    for f in RATES {
        cases.push((f, F_CURRENT, 1.0));
        if f > 0.0 {
            cases.push((f, f / RETUNE, 1.0));
        }
    }
    for f in RATES {
        let f_c = if f > 0.0 { f / RETUNE } else { F_CURRENT };
        cases.push((f, f_c, 2.0));
    }
    for (f, f_c, shaper) in cases {
        let values = [
            ("supply.mode", 5.0),
            ("servo.f_sample", f),
            ("servo.f_current", f_c),
            ("servo.shaper", shaper),
            ("servo.shaper_tuning", 2.0),
        ];
        let t = simulate(&system, 1.2, 1e-4, &values, &outputs)?;
        let x_cmd = col(&t, "servo.x_cmd")?;
        let last = x_cmd[x_cmd.len() - 1];
        let end = t
            .time
            .iter()
            .zip(x_cmd)
            .filter(|(_, x)| (*x - last).abs() > 1e-12)
            .map(|(t, _)| *t)
            .fold(0.0, f64::max);
        let err = col(&t, "servo.error")?;
        let during: Vec<f64> = t
            .time
            .iter()
            .zip(err)
            .filter(|(t, _)| **t <= end)
            .map(|(_, e)| *e)
            .collect();
        let rms = (during.iter().map(|e| e * e).sum::<f64>() / during.len().max(1) as f64).sqrt();
        let tip = col(&t, "arm.w_tip")?;
        let after: Vec<f64> = t
            .time
            .iter()
            .zip(tip)
            .filter(|(t, _)| **t >= end && **t <= end + WINDOW)
            .map(|(_, y)| *y)
            .collect();
        if shaper == 2.0 {
            f_shaper = col(&t, "servo.f_shaper")?[0];
        }
        moves.push(MoveRow {
            f_sample: f,
            f_current: f_c,
            shaper,
            error_peak: peak(&during),
            error_rms: rms,
            residual: peak(&after),
            i_q_peak: peak(col(&t, "motor.i_q")?),
            ringing: super::signal::frequency_after(&t.time, tip, end),
        });
        if shaper == 1.0 && (f == 0.0 || f_c != F_CURRENT) {
            move_series.push(Series::new(
                format!("{}, f_current {:.0} Hz", label(f), f_c),
                t.time.clone(),
                scaled(err, 1e6),
            ));
        }
        tick(&format!(
            "drive: move, {}, f_current {f_c:.0} Hz, shaper {shaper}",
            label(f)
        ));
    }
    let mut csv = Table::new(
        [
            "f_current_Hz",
            "shaper",
            "error_peak_um",
            "error_rms_um",
            "residual_tip_mm",
            "i_q_peak_A",
            "ringing_Hz",
        ]
        .map(String::from)
        .to_vec(),
    );
    for m in &moves {
        csv.push(
            m.f_sample,
            &[
                m.f_current,
                m.shaper,
                m.error_peak * 1e6,
                m.error_rms * 1e6,
                m.residual * 1e3,
                m.i_q_peak,
                m.ringing,
            ],
        );
    }
    save_csv(out, "drive_moves.csv", &csv, &mut files)?;
    let fig = Figure {
        title: "Servo move, 100 mm — following error, continuous and sampled (current loop at f_sample / 12)".into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "following error [µm]".into(),
            series: move_series,
        }],
    };
    save_svg(out, "drive_moves.svg", &fig, &mut files)?;
    Ok(DriveReport {
        steps,
        moves,
        f_shaper,
        files,
    })
}

/// The study's rows for summary.md.
pub fn markdown(r: &DriveReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "The digital drive (RPSystem, supply.mode = servo, servo.delay = 1): the current loop's \
         step to {I_STEP} A (servo.control = current) and the 100 mm move.\n"
    );
    let _ = writeln!(
        s,
        "| current step | i_q leaves 0 after | 63 % after | overshoot |"
    );
    let _ = writeln!(s, "|---|---|---|---|");
    for row in &r.steps {
        let _ = writeln!(
            s,
            "| {} | {:.0} µs | {:.0} µs | {:.1} % |",
            label(row.f_sample),
            row.dead * 1e6,
            row.t63 * 1e6,
            row.overshoot * 100.0
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "| move | f_current | shaper | peak following error | RMS following error | residual tip peak | peak i_q | tip ringing |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for m in &r.moves {
        let _ = writeln!(
            s,
            "| {} | {:.0} Hz | {} | {:.1} µm | {:.1} µm | {:.4} mm | {:.3} A | {:.2} Hz |",
            label(m.f_sample),
            m.f_current,
            if m.shaper == 2.0 {
                "ZV, closed loop"
            } else {
                "none"
            },
            m.error_peak * 1e6,
            m.error_rms * 1e6,
            m.residual * 1e3,
            m.i_q_peak,
            m.ringing
        );
    }
    let _ = writeln!(
        s,
        "\nThe closed-loop ZV shaper is tuned to {:.2} Hz, the arm-dominated mode of the continuous \
         servo linearized at standstill, at every rate.",
        r.f_shaper
    );
    s
}
