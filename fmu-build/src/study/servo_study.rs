//! The servo drive's point-to-point move (issue 15), through the RPSystem FMU: 100 mm at
//! 0.2 m/s and 2 m/s^2 with the trapezoid, the S-curve, and the trapezoid shaped by ZV and
//! ZVD; the residual tip vibration after the move, and how ZV and ZVD hold up when the arm's
//! stiffness differs from the one the shaper was tuned to; and the two tunings of the shapers
//! (`servo.shaper_tuning`: the clamped arm's first mode or the closed loop's arm-dominated
//! mode) compared at the defaults and over a heavier arm on a coarser screw, where the drive
//! couples strongly.

use super::output::{col, peak};
use crate::plot::{Figure, Panel, Series};
use anyhow::{Context, Result};
use fmu_host::importer::{self, SimOptions, Table};
use rp_fmu::model::arm::Modal;
use rp_fmu::model::motion::ShaperMode;
use rp_fmu::model::{tuning, Params, SupplyMode, Variant};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const DISTANCE: f64 = 0.1;
const V_MAX: f64 = 0.2;
const A_MAX: f64 = 2.0;
/// The S-curve's jerk limit [m/s^3]: 50 ms to reach a_max.
const J_MAX: f64 = 40.0;
/// Residual vibration is measured over this window after the command ends [s].
pub const WINDOW: f64 = 0.5;
const STOP: f64 = 1.2;
const STEP: f64 = 1e-4;
const TOL: f64 = 1e-6;
/// arm.E over its nominal value in the robustness sweep.
pub const E_RATIOS: [f64; 13] = [
    0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00, 1.05, 1.10, 1.15, 1.20, 1.25, 1.30,
];

/// Screw lead of the strongly coupled regime [m]: four times the nominal 10 mm, so the rotor's
/// inertia seen at the slider, J (2 pi / lead)^2, drops from 32 kg to 2 kg and the arm's base
/// is no longer held by it.
pub const COUPLED_LEAD: f64 = 0.04;
/// arm.width over the tuning sweep [m]: a heavier arm (mass in proportion, 0.14 to 2.3 kg) of
/// the same clamped frequency (EI and rho A grow together), so the clamped tuning stays put.
pub const WIDTHS: [f64; 5] = [0.05, 0.1, 0.2, 0.4, 0.8];

/// The shapers of one case with both tunings.
#[derive(Clone, Debug)]
pub struct TuningRow {
    /// Screw lead of the case [m].
    pub lead: f64,
    /// Arm width of the case [m].
    pub width: f64,
    /// The clamped tuning (natural frequency [Hz], damping [-]).
    pub clamped: ShaperMode,
    /// The closed-loop tuning.
    pub closed_loop: ShaperMode,
    /// The tip's ringing frequency after the unshaped trapezoid, measured [Hz].
    pub ringing: f64,
    /// Residual tip (peak, RMS, arm-mode amplitude, see [`mode_amplitude`]) after the unshaped
    /// trapezoid [m].
    pub unshaped: [f64; 3],
    /// The same after the shaped ones, in the order of `TUNED` (ZV clamped, ZV closed loop,
    /// ZVD clamped, ZVD closed loop) [m].
    pub shaped: [[f64; 3]; 4],
}

/// The shaped cases of a [`TuningRow`]: label, servo.shaper, servo.shaper_tuning.
const TUNED: [(&str, f64, f64); 4] = [
    ("ZV, clamped", 2.0, 1.0),
    ("ZV, closed loop", 2.0, 2.0),
    ("ZVD, clamped", 3.0, 1.0),
    ("ZVD, closed loop", 3.0, 2.0),
];

/// One move's metrics.
#[derive(Clone, Debug)]
pub struct MoveRow {
    /// Name of the command.
    pub name: &'static str,
    /// When the (shaped) command reaches the target [s].
    pub move_time: f64,
    /// When the slider is within 10 um of the target for good [s].
    pub in_position: f64,
    /// Peak |tip deflection| over [move_time, move_time + WINDOW] [m].
    pub residual_peak: f64,
    /// RMS tip deflection over the same window [m].
    pub residual_rms: f64,
    /// Peak |following error| [m].
    pub error_peak: f64,
    /// Peak |i_q| [A].
    pub i_q_peak: f64,
}

/// What the servo study produced.
pub struct ServoReport {
    /// Trapezoid, S-curve, ZV, ZVD.
    pub moves: Vec<MoveRow>,
    /// The arm's first clamped-free frequency, what the shapers are tuned to [Hz].
    pub f_clamped: f64,
    /// The tip's ringing frequency after the unshaped trapezoid, the closed-loop mode [Hz].
    pub f_closed_loop: f64,
    /// (E ratio, residual peak unshaped, ZV, ZVD) [m].
    pub robustness: Vec<(f64, f64, f64, f64)>,
    /// The two tunings at the defaults.
    pub tuning_default: TuningRow,
    /// The two tunings over [`WIDTHS`] at [`COUPLED_LEAD`].
    pub tuning_sweep: Vec<TuningRow>,
    /// Files written.
    pub files: Vec<PathBuf>,
}

/// The commands compared: name, servo.profile, servo.shaper.
const MOVES: [(&str, f64, f64); 4] = [
    ("trapezoid", 2.0, 1.0),
    ("S-curve", 3.0, 1.0),
    ("trapezoid + ZV", 2.0, 2.0),
    ("trapezoid + ZVD", 2.0, 3.0),
];

fn simulate(fmu: &Path, extra: &[(&str, f64)]) -> Result<Table> {
    let mut values = vec![
        ("supply.mode", 5.0),
        ("servo.distance", DISTANCE),
        ("servo.v_max", V_MAX),
        ("servo.a_max", A_MAX),
        ("servo.j_max", J_MAX),
    ];
    values.extend_from_slice(extra);
    let opts = SimOptions {
        start: Some(0.0),
        stop: Some(STOP),
        step: Some(STEP),
        tolerance: Some(TOL),
        start_values: values.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        outputs: [
            "arm.w_tip",
            "slider.x",
            "slider.v",
            "servo.x_cmd",
            "servo.error",
            "motor.i_q",
        ]
        .map(String::from)
        .to_vec(),
        ..SimOptions::default()
    };
    importer::simulate(fmu, &opts).with_context(|| format!("simulating the servo with {values:?}"))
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

/// Residual peak after the move of a run.
fn residual(t: &Table) -> Result<(f64, f64, f64)> {
    let end = command_end(&t.time, col(t, "servo.x_cmd")?);
    let (p, r) = window(&t.time, col(t, "arm.w_tip")?, end);
    Ok((end, p, r))
}

/// When the fit of [`mode_amplitude`] starts, after the command's end [s]: the servo's real
/// poles (8 and 16 Hz at standstill) and the arm's second mode have decayed by then.
const FIT_FROM: f64 = 0.1;

/// The amplitude [m], at the command's end `t0`, of the closed-loop arm mode `mode` in the tip
/// deflection `y`: the least-squares fit of e^(-sigma tau) (a cos w_d tau + b sin w_d tau),
/// tau = t - t0, with the mode's own sigma and w_d, over [t0 + FIT_FROM, t0 + WINDOW]. What
/// the shaper is meant to cancel, without the servo's transient and the higher modes that the
/// peak and RMS also hold.
fn mode_amplitude(t: &[f64], y: &[f64], t0: f64, mode: ShaperMode) -> f64 {
    let w_n = 2.0 * std::f64::consts::PI * mode.f_n;
    let (sigma, w_d) = (mode.zeta * w_n, w_n * (1.0 - mode.zeta * mode.zeta).sqrt());
    let (mut cc, mut cs, mut ss, mut cy, mut sy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (t, y) in t.iter().zip(y) {
        let tau = t - t0;
        if !(FIT_FROM..=WINDOW).contains(&tau) {
            continue;
        }
        let e = (-sigma * tau).exp();
        let (c, s) = (e * (w_d * tau).cos(), e * (w_d * tau).sin());
        (cc, cs, ss, cy, sy) = (cc + c * c, cs + c * s, ss + s * s, cy + c * y, sy + s * y);
    }
    let det = cc * ss - cs * cs;
    let a = (cy * ss - sy * cs) / det;
    let b = (sy * cc - cy * cs) / det;
    a.hypot(b)
}

/// Both tunings of a case (screw lead, arm width) through the FMU: the unshaped trapezoid
/// and ZV and ZVD with each tuning; the tunings themselves from the crate (what the FMU's
/// servo.f_shaper and servo.zeta_shaper report).
fn compare_tunings(system: &Path, lead: f64, width: f64) -> Result<TuningRow> {
    let mut p = Params::default();
    p.supply.mode = SupplyMode::Servo;
    p.screw.lead = lead;
    p.arm.width = width;
    let closed_loop = tuning::closed_loop(Variant::System, &p)
        .map_err(|e| anyhow::anyhow!("lead {lead} m, width {width} m: {e}"))?;
    let case = [
        ("screw.lead", lead),
        ("arm.width", width),
        ("servo.profile", 2.0),
    ];
    let run = |extra: &[(&str, f64)]| -> Result<Table> {
        let mut values = case.to_vec();
        values.extend_from_slice(extra);
        simulate(system, &values)
    };
    let metrics = |t: &Table| -> Result<(f64, [f64; 3])> {
        let (end, peak, rms) = residual(t)?;
        let amplitude = mode_amplitude(&t.time, col(t, "arm.w_tip")?, end, closed_loop);
        Ok((end, [peak, rms, amplitude]))
    };
    let t = run(&[("servo.shaper", 1.0)])?;
    let (end, unshaped) = metrics(&t)?;
    let ringing = super::signal::frequency_after(&t.time, col(&t, "arm.w_tip")?, end);
    let mut shaped = [[0.0; 3]; 4];
    for (k, (_, shaper, tuning)) in TUNED.iter().enumerate() {
        let t = run(&[("servo.shaper", *shaper), ("servo.shaper_tuning", *tuning)])?;
        shaped[k] = metrics(&t)?.1;
    }
    Ok(TuningRow {
        lead,
        width,
        clamped: tuning::clamped(&p),
        closed_loop,
        ringing,
        unshaped,
        shaped,
    })
}

/// The tuning sweep's CSV and figure: the closed-loop mode's shift and each shaped residual
/// as a share of the unshaped one, against the arm's width.
fn tuning_files(out: &Path, rows: &[TuningRow], files: &mut Vec<PathBuf>) -> Result<()> {
    let mut names: Vec<String> = vec![
        "f_clamped_Hz".into(),
        "f_closed_loop_Hz".into(),
        "zeta_closed_loop".into(),
        "ringing_Hz".into(),
    ];
    for label in std::iter::once("unshaped").chain(TUNED.iter().map(|(l, ..)| *l)) {
        let tag = label.replace(", ", "_").replace(' ', "_");
        for what in ["peak", "rms", "mode_amplitude"] {
            names.push(format!("residual_{what}_{tag}_um"));
        }
    }
    let mut table = Table::new(names);
    for r in rows {
        let mut v = vec![
            r.clamped.f_n,
            r.closed_loop.f_n,
            r.closed_loop.zeta,
            r.ringing,
        ];
        for m in std::iter::once(&r.unshaped).chain(&r.shaped) {
            v.extend(m.iter().map(|x| x * 1e6));
        }
        table.push(r.width, &v);
    }
    let p = out.join("servo_shaper_tuning.csv");
    table.write_csv(&p)?;
    files.push(p);
    let x: Vec<f64> = rows.iter().map(|r| r.width).collect();
    let shift = rows
        .iter()
        .map(|r| 100.0 * (r.closed_loop.f_n / r.clamped.f_n - 1.0))
        .collect();
    let zeta = rows.iter().map(|r| r.closed_loop.zeta).collect();
    let zeta_clamped = rows.iter().map(|r| r.clamped.zeta).collect();
    // Residual arm-mode amplitude of shaped case k, % of the unshaped one.
    let residual = |k: usize| -> Vec<f64> {
        rows.iter()
            .map(|r| 100.0 * r.shaped[k][2] / r.unshaped[2])
            .collect()
    };
    let shaper_panel = |name: &str, k: usize| Panel {
        y_label: format!("{name}: residual arm mode [% of unshaped]"),
        series: vec![
            Series::new(TUNED[k].0, x.clone(), residual(k)).dashed(),
            Series::new(TUNED[k + 1].0, x.clone(), residual(k + 1)),
        ],
    };
    let fig = Figure {
        title: format!(
            "Shaper tunings, screw lead {:.0} mm: a heavier arm of the same clamped frequency",
            COUPLED_LEAD * 1e3
        ),
        x_label: format!("arm.width [m] (arm mass {:.2} kg per m of width)", {
            let a = Params::default().arm;
            a.rho * a.thickness * a.length
        }),
        panels: vec![
            Panel {
                y_label: "closed-loop arm mode against clamped [%]".into(),
                series: vec![Series::new("natural frequency", x.clone(), shift)],
            },
            Panel {
                y_label: "damping ratio [-]".into(),
                series: vec![
                    Series::new("closed-loop arm mode", x.clone(), zeta),
                    Series::new("clamped (arm.zeta)", x.clone(), zeta_clamped).dashed(),
                ],
            },
            shaper_panel("ZV", 0),
            shaper_panel("ZVD", 2),
        ],
    };
    let p = out.join("servo_shaper_tuning.svg");
    std::fs::write(&p, fig.to_svg()).with_context(|| format!("writing {}", p.display()))?;
    files.push(p);
    Ok(())
}

/// Runs the study with the FMUs in `fmus`, writing CSV and SVG files into `out`.
pub fn run(fmus: &Path, out: &Path, tick: &mut dyn FnMut(&str)) -> Result<ServoReport> {
    let system = fmus.join("RPSystem.fmu");
    let mut files = Vec::new();
    let mut runs = Vec::new();
    let mut moves = Vec::new();
    for (name, profile, shaper) in MOVES {
        let t = simulate(
            &system,
            &[("servo.profile", profile), ("servo.shaper", shaper)],
        )?;
        let file = format!("RPSystem_servo_{}.csv", name.replace([' ', '+'], ""));
        let p = out.join(file);
        t.write_csv(&p)?;
        files.push(p);
        let (end, residual_peak, residual_rms) = residual(&t)?;
        let x = col(&t, "slider.x")?;
        let in_position = t
            .time
            .iter()
            .zip(x)
            .filter(|(_, x)| (*x - DISTANCE).abs() > 10e-6)
            .map(|(t, _)| *t)
            .fold(0.0, f64::max);
        moves.push(MoveRow {
            name,
            move_time: end,
            in_position,
            residual_peak,
            residual_rms,
            error_peak: peak(col(&t, "servo.error")?),
            i_q_peak: peak(col(&t, "motor.i_q")?),
        });
        runs.push(t);
        tick(&format!("servo move, {name}"));
    }
    let nominal = Params::default();
    let f_clamped = Modal::new(&nominal.arm).frequency_hz(0);
    let f_closed_loop = {
        let t = &runs[0];
        super::signal::frequency_after(&t.time, col(t, "arm.w_tip")?, moves[0].move_time)
    };

    let mut robustness = Vec::new();
    for ratio in E_RATIOS {
        let e = nominal.arm.e * ratio;
        let mut r = [0.0; 3];
        for (k, shaper) in [1.0, 2.0, 3.0].into_iter().enumerate() {
            // Tuned to the nominal arm whatever the actual one is.
            let t = simulate(
                &system,
                &[
                    ("servo.profile", 2.0),
                    ("servo.shaper", shaper),
                    ("servo.shaper_f", f_clamped),
                    ("arm.E", e),
                ],
            )?;
            r[k] = residual(&t)?.1;
        }
        robustness.push((ratio, r[0], r[1], r[2]));
        tick(&format!("shaper robustness, arm.E x {ratio}"));
    }
    let mut table = Table::new(vec![
        "residual_peak_none_mm".into(),
        "residual_peak_ZV_mm".into(),
        "residual_peak_ZVD_mm".into(),
    ]);
    for (ratio, a, b, c) in &robustness {
        table.push(*ratio, &[a * 1e3, b * 1e3, c * 1e3]);
    }
    let p = out.join("servo_shaper_robustness.csv");
    table.write_csv(&p)?;
    files.push(p);

    let series = |name: &str, k: f64| -> Result<Vec<Series>> {
        runs.iter()
            .zip(MOVES)
            .map(|(t, (label, _, _))| {
                Ok(Series::new(
                    label,
                    t.time.clone(),
                    col(t, name)?.iter().map(|v| v * k).collect(),
                ))
            })
            .collect()
    };
    let fig = Figure {
        title: "Servo move, 100 mm at 0.2 m/s and 2 m/s² — tip deflection and slider speed".into(),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "tip deflection [mm]".into(),
                series: series("arm.w_tip", 1e3)?,
            },
            Panel {
                y_label: "slider speed [mm/s]".into(),
                series: series("slider.v", 1e3)?,
            },
        ],
    };
    let p = out.join("servo_moves_tip.svg");
    std::fs::write(&p, fig.to_svg()).with_context(|| format!("writing {}", p.display()))?;
    files.push(p);
    let fig = Figure {
        title: format!(
            "Shaper robustness — residual tip peak, shapers tuned to {f_clamped:.2} Hz (nominal arm.E)"
        ),
        x_label: "arm.E / nominal".into(),
        panels: vec![Panel {
            y_label: "residual tip peak [mm]".into(),
            series: vec![
                Series::new(
                    "trapezoid, unshaped",
                    table.time.clone(),
                    table.columns[0].clone(),
                ),
                Series::new("ZV", table.time.clone(), table.columns[1].clone()),
                Series::new("ZVD", table.time.clone(), table.columns[2].clone()),
            ],
        }],
    };
    let p = out.join("servo_shaper_robustness.svg");
    std::fs::write(&p, fig.to_svg()).with_context(|| format!("writing {}", p.display()))?;
    files.push(p);

    let tuning_default = compare_tunings(&system, nominal.screw.lead, nominal.arm.width)?;
    tick("shaper tunings, defaults");
    let mut tuning_sweep = Vec::new();
    for width in WIDTHS {
        tuning_sweep.push(compare_tunings(&system, COUPLED_LEAD, width)?);
        tick(&format!("shaper tunings, arm.width {width} m"));
    }
    tuning_files(out, &tuning_sweep, &mut files)?;
    Ok(ServoReport {
        tuning_default,
        tuning_sweep,
        moves,
        f_clamped,
        f_closed_loop,
        robustness,
        files,
    })
}

/// The servo tables as Markdown.
pub fn markdown(r: &ServoReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Servo move (RPSystem, supply.mode = servo): 100 mm at 0.2 m/s, 2 m/s² (S-curve: \
         {J_MAX} m/s³); residual tip vibration over the {:.0} ms after the command ends.\n",
        WINDOW * 1e3
    );
    let _ = writeln!(s, "| command | move time | in position (±10 µm) after | residual tip peak | residual tip RMS | peak following error | peak i_q |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    let base = r.moves[0].residual_peak;
    for m in &r.moves {
        let _ = writeln!(
            s,
            "| {} | {:.3} s | {:.3} s | {:.4} mm ({:.0} %) | {:.4} mm | {:.1} µm | {:.3} A |",
            m.name,
            m.move_time,
            m.in_position,
            m.residual_peak * 1e3,
            100.0 * m.residual_peak / base,
            m.residual_rms * 1e3,
            m.error_peak * 1e6,
            m.i_q_peak
        );
    }
    let _ = writeln!(
        s,
        "\nThe tip rings at {:.2} Hz after the move; the clamped-free first mode the shapers are \
         tuned to is {:.2} Hz ({:+.2} %).\n",
        r.f_closed_loop,
        r.f_clamped,
        100.0 * (r.f_closed_loop / r.f_clamped - 1.0)
    );
    let _ = write!(s, "| arm.E / nominal |");
    for (ratio, ..) in &r.robustness {
        let _ = write!(s, " {ratio:.2} |");
    }
    let _ = write!(s, "\n|---|");
    for _ in &r.robustness {
        let _ = write!(s, "---|");
    }
    for (k, name) in ["unshaped", "ZV", "ZVD"].iter().enumerate() {
        let _ = write!(s, "\n| residual peak, {name} [mm] |");
        for row in &r.robustness {
            let v = [row.1, row.2, row.3][k];
            let _ = write!(s, " {:.4} |", v * 1e3);
        }
    }
    s.push('\n');
    s.push_str(&tuning_markdown(r));
    s
}

/// The tuning comparison as Markdown: one row per case.
fn tuning_markdown(r: &ServoReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\nShaper tunings (servo.shaper_tuning), the trapezoid of the table above: clamped \
         (arm.f[1], arm.zeta) against closed loop (the arm-dominated mode at standstill); \
         residual tip peak / RMS over {:.0} ms / amplitude of the closed-loop arm mode \
         (fitted over {:.0} to {:.0} ms, at the command's end), in µm.\n",
        WINDOW * 1e3,
        FIT_FROM * 1e3,
        WINDOW * 1e3
    );
    let _ = writeln!(s, "| screw.lead | arm.width | clamped | closed loop | tip rings at | unshaped | ZV clamped | ZV closed loop | ZVD clamped | ZVD closed loop |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    let um = |m: [f64; 3]| format!("{:.2} / {:.2} / {:.3}", m[0] * 1e6, m[1] * 1e6, m[2] * 1e6);
    for row in std::iter::once(&r.tuning_default).chain(&r.tuning_sweep) {
        let _ = writeln!(
            s,
            "| {:.0} mm | {:.2} m | {:.4} Hz, ζ {:.4} | {:.4} Hz ({:+.2} %), ζ {:.4} | {:.3} Hz | {} | {} | {} | {} | {} |",
            row.lead * 1e3,
            row.width,
            row.clamped.f_n,
            row.clamped.zeta,
            row.closed_loop.f_n,
            100.0 * (row.closed_loop.f_n / row.clamped.f_n - 1.0),
            row.closed_loop.zeta,
            row.ringing,
            um(row.unshaped),
            um(row.shaped[0]),
            um(row.shaped[1]),
            um(row.shaped[2]),
            um(row.shaped[3]),
        );
    }
    s
}
