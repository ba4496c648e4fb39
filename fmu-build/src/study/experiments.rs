//! The source study's experiments, rerun through the packaged FMUs with this crate's importer:
//! figures 6–10, the soft-start comparison and the summary table.
//!
//! Every number here is measured from the FMUs' outputs; nothing is tuned to the study's claims.

use super::output::{col, peak, save_csv, save_svg, scaled};
use super::signal::{frequency_after, mean_after, settling_time};
use crate::coupling;
use crate::plot::{Figure, Panel, Series};
use anyhow::{Context, Result};
use fmu_host::cosim::CosimOptions;
use fmu_host::importer::{self, SimOptions, Table};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Supply frequencies of the study [Hz].
pub const FREQUENCIES: [f64; 3] = [30.0, 40.0, 50.0];
const POLE_PAIRS: f64 = 4.0;
const LEAD: f64 = 0.010;
const STOP: f64 = 1.0;
const STEP: f64 = 1e-4;
const TOL: f64 = 1e-6;
/// Ramp times of the soft-start comparison [s].
pub const RAMP_TIMES: [f64; 6] = [0.01, 0.02, 0.05, 0.1, 0.2, 0.4];
const RPM: f64 = 60.0 / (2.0 * std::f64::consts::PI);

/// The metrics of one speed, for the summary table.
#[derive(Clone, Debug, Default)]
pub struct Row {
    /// Supply frequency [Hz].
    pub f: f64,
    /// Synchronous speed 60 f / p [r/min].
    pub n_sync: f64,
    /// Mean speed over 0.3-1 s [r/min].
    pub n_mean: f64,
    /// Mean slider speed over 0.3-1 s [m/s].
    pub v_mean: f64,
    /// Peak speed over synchronous speed, minus 1 [-].
    pub overshoot: f64,
    /// Time after which the speed stays within 2 % [s].
    pub settling: f64,
    /// Peak phase current [A].
    pub i_peak: f64,
    /// Peak |tip deflection|, direct start [m].
    pub tip_direct: f64,
    /// Peak |tip deflection|, ideal start [m].
    pub tip_ideal: f64,
    /// Peak |tip deflection|, V/f soft start of 50 ms [m].
    pub tip_ramp: f64,
    /// Tip vibration frequency after 0.3 s [Hz].
    pub tip_freq: f64,
}

/// What the experiments produced.
pub struct Report {
    /// One row per supply frequency.
    pub rows: Vec<Row>,
    /// (ramp time [s], peak tip deflection [m]) at 50 Hz.
    pub ramp: Vec<(f64, f64)>,
    /// Peak tip deflection of RPDrive + FlexibleArm and of RPSystem at 30 Hz [m].
    pub cosim_peak: (f64, f64),
    /// The servo's point-to-point moves and input shaping.
    pub servo: crate::study::servo_study::ServoReport,
    /// The torque ripple: Campbell diagram, run-up, forced response, start-up peaks.
    pub ripple: crate::study::ripple::RippleReport,
    /// The whole robot: both axes' starts, the split, the polar move, the modes.
    pub robot: crate::study::robot::RobotReport,
    /// Friction and end stops: the start with friction, a reversal, a slow move, the start
    /// into a stop.
    pub friction: crate::study::friction_study::FrictionReport,
    /// Active vibration control: the move table, the hammer.
    pub control: crate::study::control::ControlReport,
    /// The digital drive: the sampled servo against the continuous one.
    pub drive: crate::study::drive::DriveReport,
    /// Every file written.
    pub files: Vec<PathBuf>,
}

/// Progress callback: (done, total, what).
pub type Progress<'a> = &'a dyn Fn(usize, usize, &str);

fn sim(fmu: &Path, values: &[(&str, f64)]) -> Result<Table> {
    let opts = SimOptions {
        start: Some(0.0),
        stop: Some(STOP),
        step: Some(STEP),
        tolerance: Some(TOL),
        start_values: values.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        ..SimOptions::default()
    };
    importer::simulate(fmu, &opts)
        .with_context(|| format!("simulating {} with {values:?}", fmu.display()))
}

/// Runs every experiment with the FMUs in `fmus` and writes CSV files, SVG figures and
/// `summary.md` into `out`.
pub fn run(fmus: &Path, out: &Path, progress: Progress) -> Result<Report> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let system = fmus.join("RPSystem.fmu");
    let drive = fmus.join("RPDrive.fmu");
    let arm = fmus.join("FlexibleArm.fmu");
    let total = 3 * 3
        + RAMP_TIMES.len()
        + 2
        + 4
        + crate::study::servo_study::E_RATIOS.len()
        + 1
        + crate::study::servo_study::WIDTHS.len()
        + 1
        + crate::study::robot::TICKS
        + 4
        + crate::study::control::TICKS
        + crate::study::drive::TICKS;
    let mut done = 0;
    let mut tick = |what: &str| {
        done += 1;
        progress(done, total, what);
    };
    let mut files = Vec::new();
    let mut direct = Vec::new();
    let mut ideal = Vec::new();
    let mut ramp = Vec::new();
    for f in FREQUENCIES {
        for (mode, name, runs) in [
            (1.0, "direct", &mut direct),
            (3.0, "ideal", &mut ideal),
            (2.0, "ramp", &mut ramp),
        ] {
            let t = sim(&system, &[("supply.f", f), ("supply.mode", mode)])?;
            save_csv(
                out,
                &format!("RPSystem_{name}_{f:.0}Hz.csv"),
                &t,
                &mut files,
            )?;
            runs.push(t);
            tick(&format!("RPSystem {name} start at {f} Hz"));
        }
    }

    let mut rows = Vec::new();
    for (k, f) in FREQUENCIES.iter().enumerate() {
        let d = &direct[k];
        let n_sync = 60.0 * f / POLE_PAIRS;
        let speed = scaled(col(d, "motor.speed")?, RPM);
        let i_peak = ["motor.i_a", "motor.i_b", "motor.i_c"]
            .iter()
            .map(|n| col(d, n).map(peak))
            .collect::<Result<Vec<_>>>()?;
        rows.push(Row {
            f: *f,
            n_sync,
            n_mean: mean_after(&d.time, &speed, 0.3),
            v_mean: mean_after(&d.time, col(d, "slider.v")?, 0.3),
            overshoot: speed.iter().cloned().fold(0.0, f64::max) / n_sync - 1.0,
            settling: settling_time(&d.time, &speed, n_sync, 0.02),
            i_peak: i_peak.into_iter().fold(0.0, f64::max),
            tip_direct: peak(col(d, "arm.w_tip")?),
            tip_ideal: peak(col(&ideal[k], "arm.w_tip")?),
            tip_ramp: peak(col(&ramp[k], "arm.w_tip")?),
            tip_freq: frequency_after(&d.time, col(d, "arm.w_tip")?, 0.3),
        });
    }

    // Figures 6 and 7: motor and slider speed.
    let by_speed = |name: &str, k: f64| -> Result<Vec<Series>> {
        direct
            .iter()
            .zip(FREQUENCIES)
            .map(|(t, f)| {
                Ok(Series::new(
                    format!("{f:.0} Hz"),
                    t.time.clone(),
                    scaled(col(t, name)?, k),
                ))
            })
            .collect()
    };
    let fig6 = Figure {
        title: "Fig. 6 — motor speed, direct start (settles to 450 / 600 / 750 r/min)".into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "motor speed [r/min]".into(),
            series: by_speed("motor.speed", RPM)?,
        }],
    };
    save_svg(out, "fig6_motor_speed.svg", &fig6, &mut files)?;
    let fig7 = Figure {
        title: "Fig. 7 — slider speed, direct start (settles to 75 / 100 / 125 mm/s)".into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "slider speed [mm/s]".into(),
            series: by_speed("slider.v", 1e3)?,
        }],
    };
    save_svg(out, "fig7_slider_speed.svg", &fig7, &mut files)?;

    // Figure 8: the first three modal tip displacements at 30 Hz, three starts.
    let mut panels = Vec::new();
    for m in 1..=3 {
        let name = format!("arm.w_mode[{m}]");
        let series = vec![
            Series::new(
                "direct start",
                direct[0].time.clone(),
                scaled(col(&direct[0], &name)?, 1e3),
            ),
            Series::new(
                "ideal start (velocity step)",
                ideal[0].time.clone(),
                scaled(col(&ideal[0], &name)?, 1e3),
            )
            .dashed(),
            Series::new(
                "V/f soft start, 50 ms",
                ramp[0].time.clone(),
                scaled(col(&ramp[0], &name)?, 1e3),
            ),
        ];
        panels.push(Panel {
            y_label: format!("mode {m} tip [mm]"),
            series,
        });
    }
    let fig8 = Figure {
        title: "Fig. 8 — modal tip displacements at 30 Hz: direct, ideal and soft start".into(),
        x_label: "time [s]".into(),
        panels,
    };
    save_svg(out, "fig8_modal_tip_30Hz.svg", &fig8, &mut files)?;

    // Figure 9: tip vibration at the three speeds.
    let fig9 = Figure {
        title: "Fig. 9 — tip deflection, direct start at 30 / 40 / 50 Hz".into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "tip deflection [mm]".into(),
            series: by_speed("arm.w_tip", 1e3)?,
        }],
    };
    save_svg(out, "fig9_tip_by_speed.svg", &fig9, &mut files)?;

    // Figure 10: RPDrive + FlexibleArm co-simulated against the arm on an ideal base.
    let f = FREQUENCIES[0];
    let v = f / POLE_PAIRS * LEAD;
    let opts = CosimOptions {
        start: Some(0.0),
        stop: Some(STOP),
        step: Some(STEP),
        tolerance: Some(TOL),
        drive_start_values: vec![("supply.f".into(), f)],
        ..CosimOptions::default()
    };
    let co =
        coupling::cosimulate(&drive, &arm, &opts).context("co-simulating RPDrive + FlexibleArm")?;
    save_csv(out, "cosim_RPDrive_FlexibleArm_30Hz.csv", &co, &mut files)?;
    tick("RPDrive + FlexibleArm co-simulation");
    let ideal_arm = {
        let opts = SimOptions {
            start: Some(0.0),
            stop: Some(STOP),
            step: Some(STEP),
            tolerance: Some(TOL),
            start_values: vec![("base.v0".into(), v)],
            ..SimOptions::default()
        };
        importer::simulate(&arm, &opts).context("FlexibleArm on an ideal base")?
    };
    save_csv(
        out,
        "FlexibleArm_ideal_base_30Hz.csv",
        &ideal_arm,
        &mut files,
    )?;
    tick("FlexibleArm on an ideal constant-speed base");
    let fig10 = Figure {
        title:
            "Fig. 10 — RPDrive + FlexibleArm co-simulated (direct start, 30 Hz) vs. an ideal base"
                .into(),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "tip deflection [mm]".into(),
                series: vec![
                    Series::new(
                        "RPDrive + FlexibleArm",
                        co.time.clone(),
                        scaled(col(&co, "arm.w_tip")?, 1e3),
                    ),
                    Series::new(
                        "RPSystem (one FMU)",
                        direct[0].time.clone(),
                        scaled(col(&direct[0], "arm.w_tip")?, 1e3),
                    )
                    .dashed(),
                    Series::new(
                        "arm on an ideal base (base.v0)",
                        ideal_arm.time.clone(),
                        scaled(col(&ideal_arm, "arm.w_tip")?, 1e3),
                    ),
                ],
            },
            Panel {
                y_label: "slider speed [mm/s]".into(),
                series: vec![Series::new(
                    "RPDrive slider.v",
                    co.time.clone(),
                    scaled(col(&co, "slider.v")?, 1e3),
                )],
            },
        ],
    };
    save_svg(out, "fig10_cosimulation.svg", &fig10, &mut files)?;
    let cosim_peak = (peak(col(&co, "arm.w_tip")?), rows[0].tip_direct);

    // Soft start: how much the V/f ramp time cuts the tip vibration at 50 Hz.
    let mut ramp_peaks = Vec::new();
    let mut ramp_series = vec![Series::new(
        "direct start",
        direct[2].time.clone(),
        scaled(col(&direct[2], "arm.w_tip")?, 1e3),
    )];
    for tr in RAMP_TIMES {
        let t = sim(
            &system,
            &[
                ("supply.f", 50.0),
                ("supply.mode", 2.0),
                ("supply.t_ramp", tr),
            ],
        )?;
        ramp_peaks.push((tr, peak(col(&t, "arm.w_tip")?)));
        if [0.05, 0.2].contains(&tr) {
            ramp_series.push(Series::new(
                format!("V/f ramp {:.0} ms", tr * 1e3),
                t.time.clone(),
                scaled(col(&t, "arm.w_tip")?, 1e3),
            ));
        }
        tick(&format!("soft start, ramp {tr} s"));
    }
    let mut ramp_table = Table::new(vec!["peak_tip_mm".into()]);
    ramp_table.push(0.0, &[rows[2].tip_direct * 1e3]);
    for (tr, p) in &ramp_peaks {
        ramp_table.push(*tr, &[p * 1e3]);
    }
    save_csv(out, "soft_start_50Hz.csv", &ramp_table, &mut files)?;
    let fig_ramp = Figure {
        title: "Soft start at 50 Hz — tip deflection, direct start against V/f ramps".into(),
        x_label: "time [s]".into(),
        panels: vec![Panel {
            y_label: "tip deflection [mm]".into(),
            series: ramp_series,
        }],
    };
    save_svg(out, "soft_start_50Hz.svg", &fig_ramp, &mut files)?;
    let fig_peaks = Figure {
        title: "Soft start at 50 Hz — peak tip deflection against the V/f ramp time".into(),
        x_label: "ramp time [s] (0: direct start)".into(),
        panels: vec![Panel {
            y_label: "peak tip deflection [mm]".into(),
            series: vec![Series::new(
                "peak |arm.w_tip|",
                ramp_table.time.clone(),
                ramp_table.columns[0].clone(),
            )],
        }],
    };
    save_svg(out, "soft_start_peaks_50Hz.svg", &fig_peaks, &mut files)?;
    // The coupled modes (linear analysis: milliseconds, no simulation).
    files.extend(crate::analysis::modes::study(out)?);

    let servo = crate::study::servo_study::run(fmus, out, &mut tick)?;
    files.extend(servo.files.iter().cloned());
    let ideal_peaks: Vec<(f64, f64)> = rows.iter().map(|r| (r.f, r.tip_direct)).collect();
    let ripple = crate::study::ripple::run(fmus, out, &ideal_peaks)?;
    files.extend(ripple.files.iter().cloned());
    tick("torque ripple: Campbell diagram, run-up, forced response");
    let robot = crate::study::robot::run(fmus, out, &mut tick)?;
    files.extend(robot.files.iter().cloned());
    let friction = crate::study::friction_study::run_study(fmus, out, &mut tick)?;
    files.extend(friction.files.iter().cloned());
    let control = crate::study::control::run(fmus, out, &mut tick)?;
    files.extend(control.files.iter().cloned());
    let drive_study = crate::study::drive::run(fmus, out, &mut tick)?;
    files.extend(drive_study.files.iter().cloned());
    let report = Report {
        drive: drive_study,
        rows,
        ramp: ramp_peaks,
        cosim_peak,
        servo,
        ripple,
        robot,
        friction,
        control,
        files,
    };
    let md = summary_markdown(&report);
    let p = out.join("summary.md");
    std::fs::write(&p, &md).with_context(|| format!("writing {}", p.display()))?;
    let mut report = report;
    report.files.push(p);
    Ok(report)
}

/// The summary table and the ramp comparison as Markdown.
pub fn summary_markdown(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "| supply | steady speed [r/min] (error) | slider speed [mm/s] | overshoot | within 2 % after | peak current | peak tip direct | peak tip ideal | direct / ideal | peak tip V/f 50 ms | tip frequency |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|");
    for row in &r.rows {
        let _ = writeln!(
            s,
            "| {:.0} Hz | {:.2} ({:+.3} %) | {:.2} | {:.1} % | {:.1} ms | {:.2} A | {:.3} mm | {:.3} mm | {:.2} | {:.3} mm | {:.2} Hz |",
            row.f,
            row.n_mean,
            (row.n_mean / row.n_sync - 1.0) * 100.0,
            row.v_mean * 1e3,
            row.overshoot * 100.0,
            row.settling * 1e3,
            row.i_peak,
            row.tip_direct * 1e3,
            row.tip_ideal * 1e3,
            row.tip_direct / row.tip_ideal,
            row.tip_ramp * 1e3,
            row.tip_freq
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "| V/f ramp time at 50 Hz | 0 (direct) | {} |",
        RAMP_TIMES
            .iter()
            .map(|t| format!("{:.0} ms", t * 1e3))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(s, "|---|---|{}", "---|".repeat(RAMP_TIMES.len()));
    let direct50 = r.rows.get(2).map(|x| x.tip_direct).unwrap_or(f64::NAN);
    let _ = writeln!(
        s,
        "| peak tip deflection | {:.3} mm | {} |",
        direct50 * 1e3,
        r.ramp
            .iter()
            .map(|(_, p)| format!("{:.3} mm", p * 1e3))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(s);
    let (co, sys) = r.cosim_peak;
    let _ = writeln!(
        s,
        "Co-simulation RPDrive + FlexibleArm at 30 Hz, 1e-4 s step: peak tip {:.4} mm against {:.4} mm for RPSystem ({:+.2} %).",
        co * 1e3,
        sys * 1e3,
        (co / sys - 1.0) * 100.0
    );
    let _ = writeln!(s);
    s.push_str(&crate::study::servo_study::markdown(&r.servo));
    let _ = writeln!(s);
    s.push_str(&crate::study::ripple::markdown(&r.ripple));
    let _ = writeln!(s);
    s.push_str(&crate::study::robot::markdown(&r.robot));
    let _ = writeln!(s);
    s.push_str(&crate::study::friction_study::markdown(&r.friction));
    s.push_str(&crate::study::control::summary(&r.control));
    let _ = writeln!(s);
    s.push_str(&crate::study::drive::markdown(&r.drive));
    s
}
