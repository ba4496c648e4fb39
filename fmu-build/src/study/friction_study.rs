//! Friction and end stops (issue 28) through the RPSystem FMU: the 30 Hz direct start with the
//! guide's and nut's friction (breakaway, and what friction changes in the speed and the tip),
//! a servo move with a reversal (the quadrant glitch), a slow servo move at 1 mm/s (stick-slip
//! or not, and why) and a direct start into an end stop (contact, bounce, the arm's ringing).
//! Every number is measured from the FMU's outputs; the friction and stop parameters are
//! physics.md's estimates.

use super::output::{col, peak, save_csv, save_svg, scaled};
use super::signal::{frequency_after, mean_after};
use crate::plot::{Figure, Panel, Series};
use anyhow::{Context, Result};
use fmu_host::importer::{self, Fmu, Recorder, Table};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// physics.md's friction of a preloaded guide and ball nut: F_c, F_s [N], v_s [m/s].
pub const FRICTION: [(&str, f64); 3] = [
    ("slider.F_s", 25.0),
    ("slider.F_c", 15.0),
    ("slider.v_s", 0.005),
];
/// The end stop of the start into it [m] (physics.md's example).
pub const X_MAX: f64 = 0.02;
const STEP: f64 = 1e-4;
const TOL: f64 = 1e-6;
/// The reversal: x_ref = A (1 - cos 2 pi f t), out 2 A and back, reversing at 0.5 and 1 s.
pub const REVERSAL_A: f64 = 0.01;
const REVERSAL_F: f64 = 1.0;
const REVERSAL_STOP: f64 = 1.2;
/// The slow move: x_ref = v t [m/s] for [`SLOW_STOP`] s.
pub const SLOW_V: f64 = 0.001;
const SLOW_STOP: f64 = 2.0;

const OUTPUTS: [&str; 9] = [
    "motor.speed",
    "slider.x",
    "slider.v",
    "arm.w_tip",
    "slider.F_fr",
    "slider.F_stop",
    "slider.stuck",
    "servo.error",
    "motor.i_q",
];

/// The start with and without friction.
#[derive(Clone, Debug, Default)]
pub struct StartRow {
    /// Breakaway time [s] (from a run at 2 us).
    pub breakaway: f64,
    /// Mean slider speed over 0.3-1 s, without and with friction [m/s].
    pub v_mean: (f64, f64),
    /// Mean motor speed over 0.3-1 s [r/min].
    pub n_mean: (f64, f64),
    /// Peak |tip| [m].
    pub tip_peak: (f64, f64),
    /// Tip ringing frequency after 0.3 s [Hz].
    pub tip_freq: (f64, f64),
    /// Peak |i_q| (direct start: the current amplitude) [A].
    pub i_peak: (f64, f64),
    /// Mean power friction takes out over 0.3-1 s [W].
    pub friction_power: f64,
    /// Mode changes of the friction seen at the communication points (stuck to sliding and
    /// back).
    pub switches: usize,
}

/// A servo run with and without friction.
#[derive(Clone, Debug, Default)]
pub struct ServoRow {
    /// Peak |following error| [m].
    pub error_peak: (f64, f64),
    /// The glitch: peak |error| change within 0.1 s after each reversal, friction minus none [m].
    pub glitch: f64,
    /// Time the slider stays held at the reversals (all of them) [s].
    pub stuck_time: f64,
    /// Number of times the slider sticks (after the start).
    pub sticks: usize,
    /// Peak |tip| [m].
    pub tip_peak: (f64, f64),
    /// Peak |friction force| [N].
    pub friction_peak: f64,
    /// Sticks per second while the slider moves (after the start's breakaway): the
    /// stick-slip cycle's frequency when it sticks on every cycle [1/s].
    pub stick_rate: f64,
}

/// The start into the stop.
#[derive(Clone, Debug, Default)]
pub struct StopRow {
    /// First contact [s] (slider.x crossing x_max, interpolated).
    pub contact: f64,
    /// Peak stop force [N].
    pub force_peak: f64,
    /// Deepest penetration past x_max [m].
    pub penetration: f64,
    /// Releases of the stop within the run (the slider leaving it).
    pub releases: usize,
    /// Rebound: the most negative slider speed after the first contact [m/s].
    pub rebound: f64,
    /// The least penetration after the first contact [m]: what is left of the contact at the
    /// top of a bounce.
    pub penetration_min: f64,
    /// The least stop force after the first contact [N].
    pub force_min: f64,
    /// Peak |tip| with the stop and without [m].
    pub tip_peak: (f64, f64),
    /// The tip's amplitude after the impact at the arm's first mode [m].
    pub tip_at_mode: f64,
    /// The tip's amplitude after the impact at the supply frequency (the stalled motor's
    /// pulsating force) [m].
    pub tip_at_supply: f64,
}

/// What the friction study produced.
pub struct FrictionReport {
    /// The 30 Hz direct start with and without friction.
    pub start: StartRow,
    /// The servo's reversal with and without friction.
    pub reversal: ServoRow,
    /// The slow servo move with and without friction.
    pub slow: ServoRow,
    /// The direct start into the stop.
    pub stop: StopRow,
    /// The servo's damping at the slider (speed loop, K_p,w K_t (2 pi / l)^2) [N s/m].
    pub servo_damping: f64,
    /// The Stribeck curve's steepest negative slope 2 (F_s - F_c) / (v_s sqrt(2 e)) [N s/m].
    pub stribeck_slope: f64,
    /// The slider's own damping, slider.R_f [N s/m].
    pub slider_damping: f64,
    /// The natural frequency of the slider on the screw's stiffness,
    /// sqrt(K_b (2 pi / l)^2 / m) / 2 pi [Hz].
    pub screw_mode: f64,
    /// Every file written.
    pub files: Vec<PathBuf>,
}

/// Runs `fmu` from 0 to `stop` in steps of `step` with `values` set before initialization,
/// the input `input` (if any) set to its function of time before each step, recording
/// [`OUTPUTS`] (those the model has).
fn run(
    fmu: &Fmu,
    values: &[(&str, f64)],
    stop: f64,
    step: f64,
    input: Option<(&str, &dyn Fn(f64) -> f64)>,
) -> Result<Table> {
    let md = fmu.model();
    let names: Vec<String> = OUTPUTS
        .iter()
        .filter(|n| md.require(n).is_ok())
        .map(|n| n.to_string())
        .collect();
    let recorder = Recorder::new(md, &names)?;
    let mut inst = fmu.instantiate("friction", false)?;
    inst.setup_experiment(Some(TOL), 0.0, Some(stop))?;
    let start: Vec<(String, f64)> = values.iter().map(|(n, v)| (n.to_string(), *v)).collect();
    importer::set_start_values(&mut inst, &start)?;
    if let Some((name, f)) = input {
        inst.set_value(name, f(0.0))?;
    }
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let mut table = Table::new(names);
    table.push(0.0, &recorder.read(&mut inst)?);
    let steps = importer::grid(0.0, stop, step)?;
    for (k, (t, h)) in steps.iter().enumerate() {
        if let Some((name, f)) = input {
            inst.set_value(name, f(*t))?;
        }
        inst.do_step(*t, *h)
            .with_context(|| format!("communication step {k} at t = {t}"))?;
        table.push(t + h, &recorder.read(&mut inst)?);
    }
    inst.terminate()?;
    Ok(table)
}

/// The changes of `flag` (0 or 1): the time of each and the value it changes to.
fn transitions(t: &[f64], flag: &[f64]) -> Vec<(f64, f64)> {
    (1..t.len())
        .filter(|&k| flag[k] != flag[k - 1])
        .map(|k| (t[k], flag[k]))
        .collect()
}

/// How long `flag` is 1 after `t0` [s].
fn time_on(t: &[f64], flag: &[f64], t0: f64) -> f64 {
    (1..t.len())
        .filter(|&k| t[k] > t0 && flag[k] != 0.0)
        .map(|k| t[k] - t[k - 1])
        .sum()
}

/// The first time `y` reaches `level` from below, linearly interpolated [s].
fn first_crossing(t: &[f64], y: &[f64], level: f64) -> f64 {
    (1..t.len())
        .find(|&k| y[k - 1] < level && y[k] >= level)
        .map_or(f64::NAN, |k| {
            t[k - 1] + (t[k] - t[k - 1]) * (level - y[k - 1]) / (y[k] - y[k - 1])
        })
}

fn servo_values(profile_external: bool) -> Vec<(&'static str, f64)> {
    let mut v = vec![("supply.mode", 5.0)];
    if profile_external {
        v.push(("servo.profile", 1.0));
    }
    v
}

/// Runs the four cases with the RPSystem FMU in `fmus`; figures and tables into `out`.
pub fn run_study(fmus: &Path, out: &Path, tick: &mut dyn FnMut(&str)) -> Result<FrictionReport> {
    let fmu = Fmu::load(&fmus.join("RPSystem.fmu"))?;
    let mut files = Vec::new();

    // 1. The 30 Hz direct start, without and with friction.
    let smooth = run(&fmu, &[], 1.0, STEP, None)?;
    let rough = run(&fmu, &FRICTION, 1.0, STEP, None)?;
    save_csv(out, "friction_start_30Hz.csv", &rough, &mut files)?;
    let fine = run(&fmu, &FRICTION, 4e-3, 2e-6, None)?;
    let changes = transitions(&fine.time, col(&fine, "slider.stuck")?);
    tick("friction: the 30 Hz start");
    let rpm = 60.0 / (2.0 * std::f64::consts::PI);
    let both =
        |f: &dyn Fn(&Table) -> Result<f64>| -> Result<(f64, f64)> { Ok((f(&smooth)?, f(&rough)?)) };
    let v_rough = col(&rough, "slider.v")?;
    let power: Vec<f64> = col(&rough, "slider.F_fr")?
        .iter()
        .zip(v_rough)
        .map(|(f, v)| -f * v)
        .collect();
    let start = StartRow {
        breakaway: changes.first().map_or(f64::NAN, |c| c.0),
        v_mean: both(&|t| Ok(mean_after(&t.time, col(t, "slider.v")?, 0.3)))?,
        n_mean: both(&|t| Ok(mean_after(&t.time, col(t, "motor.speed")?, 0.3) * rpm))?,
        tip_peak: both(&|t| Ok(peak(col(t, "arm.w_tip")?)))?,
        tip_freq: both(&|t| Ok(frequency_after(&t.time, col(t, "arm.w_tip")?, 0.3)))?,
        i_peak: both(&|t| Ok(peak(col(t, "motor.i_q")?)))?,
        friction_power: mean_after(&rough.time, &power, 0.3),
        switches: transitions(&rough.time, col(&rough, "slider.stuck")?).len(),
    };
    let fig = Figure {
        title: "The 30 Hz direct start with the guide's and nut's friction (F_c 15 N, F_s 25 N, v_s 5 mm/s)".into(),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "slider speed [mm/s]".into(),
                series: vec![
                    Series::new("without friction", smooth.time.clone(), scaled(col(&smooth, "slider.v")?, 1e3)).dashed(),
                    Series::new("with friction", rough.time.clone(), scaled(v_rough, 1e3)),
                ],
            },
            Panel {
                y_label: "friction force [N]".into(),
                series: vec![Series::new("slider.F_fr", rough.time.clone(), col(&rough, "slider.F_fr")?.to_vec())],
            },
            Panel {
                y_label: "tip deflection [mm]".into(),
                series: vec![
                    Series::new("without friction", smooth.time.clone(), scaled(col(&smooth, "arm.w_tip")?, 1e3)).dashed(),
                    Series::new("with friction", rough.time.clone(), scaled(col(&rough, "arm.w_tip")?, 1e3)),
                ],
            },
        ],
    };
    save_svg(out, "friction_start.svg", &fig, &mut files)?;

    // 2. The servo's reversal: out 20 mm and back with x_ref = A (1 - cos 2 pi f t).
    let w = 2.0 * std::f64::consts::PI * REVERSAL_F;
    let reversal_ref = move |t: f64| REVERSAL_A * (1.0 - (w * t).cos());
    let input = Some(("servo.x_ref", &reversal_ref as &dyn Fn(f64) -> f64));
    let plain = run(&fmu, &servo_values(true), REVERSAL_STOP, STEP, input)?;
    let mut values = servo_values(true);
    values.extend(FRICTION);
    let glitchy = run(&fmu, &values, REVERSAL_STOP, STEP, input)?;
    save_csv(out, "friction_reversal.csv", &glitchy, &mut files)?;
    tick("friction: the servo's reversal");
    let reversal = servo_row(&plain, &glitchy, &[0.5, 1.0])?;
    let x_ref: Vec<f64> = glitchy
        .time
        .iter()
        .map(|t| reversal_ref(*t) * 1e3)
        .collect();
    let fig = Figure {
        title:
            "A servo reversal with friction: the slider sticks at each turn (the quadrant glitch)"
                .into(),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "position [mm]".into(),
                series: vec![
                    Series::new("command servo.x_ref", glitchy.time.clone(), x_ref).dashed(),
                    Series::new(
                        "slider.x with friction",
                        glitchy.time.clone(),
                        scaled(col(&glitchy, "slider.x")?, 1e3),
                    ),
                ],
            },
            Panel {
                y_label: "following error [mm]".into(),
                series: vec![
                    Series::new(
                        "without friction",
                        plain.time.clone(),
                        scaled(col(&plain, "servo.error")?, 1e3),
                    )
                    .dashed(),
                    Series::new(
                        "with friction",
                        glitchy.time.clone(),
                        scaled(col(&glitchy, "servo.error")?, 1e3),
                    ),
                ],
            },
            Panel {
                y_label: "friction force [N]".into(),
                series: vec![Series::new(
                    "slider.F_fr",
                    glitchy.time.clone(),
                    col(&glitchy, "slider.F_fr")?.to_vec(),
                )],
            },
            Panel {
                y_label: "tip deflection [mm]".into(),
                series: vec![
                    Series::new(
                        "without friction",
                        plain.time.clone(),
                        scaled(col(&plain, "arm.w_tip")?, 1e3),
                    )
                    .dashed(),
                    Series::new(
                        "with friction",
                        glitchy.time.clone(),
                        scaled(col(&glitchy, "arm.w_tip")?, 1e3),
                    ),
                ],
            },
        ],
    };
    save_svg(out, "friction_reversal.svg", &fig, &mut files)?;

    // 3. The slow move: x_ref = 1 mm/s t.
    let slow_ref = |t: f64| SLOW_V * t;
    let input = Some(("servo.x_ref", &slow_ref as &dyn Fn(f64) -> f64));
    let plain_slow = run(&fmu, &servo_values(true), SLOW_STOP, STEP, input)?;
    let slow_run = run(&fmu, &values, SLOW_STOP, STEP, input)?;
    save_csv(out, "friction_slow_move.csv", &slow_run, &mut files)?;
    tick("friction: the slow move");
    let slow = servo_row(&plain_slow, &slow_run, &[])?;
    let fig = Figure {
        title: "A slow servo move at 1 mm/s with friction: the servo's integral action and the Stribeck curve".into(),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "slider speed [mm/s]".into(),
                series: vec![
                    Series::new("without friction", plain_slow.time.clone(), scaled(col(&plain_slow, "slider.v")?, 1e3)).dashed(),
                    Series::new("with friction", slow_run.time.clone(), scaled(col(&slow_run, "slider.v")?, 1e3)),
                ],
            },
            Panel {
                y_label: "following error [um]".into(),
                series: vec![
                    Series::new("without friction", plain_slow.time.clone(), scaled(col(&plain_slow, "servo.error")?, 1e6)).dashed(),
                    Series::new("with friction", slow_run.time.clone(), scaled(col(&slow_run, "servo.error")?, 1e6)),
                ],
            },
            Panel {
                y_label: "friction force [N]".into(),
                series: vec![Series::new("slider.F_fr", slow_run.time.clone(), col(&slow_run, "slider.F_fr")?.to_vec())],
            },
        ],
    };
    save_svg(out, "friction_slow_move.svg", &fig, &mut files)?;

    // 4. The direct start into the stop at 20 mm.
    let stop_values = [("slider.stops", 1.0), ("slider.x_max", X_MAX)];
    let hit = run(&fmu, &stop_values, 1.0, STEP, None)?;
    save_csv(out, "stop_start_30Hz.csv", &hit, &mut files)?;
    tick("end stop: the direct start into it");
    let x = col(&hit, "slider.x")?;
    let f_stop = col(&hit, "slider.F_stop")?;
    let contact = first_crossing(&hit.time, x, X_MAX);
    let touching: Vec<f64> = f_stop
        .iter()
        .map(|f| f64::from(u8::from(*f != 0.0)))
        .collect();
    let changes = transitions(&hit.time, &touching);
    let after: Vec<usize> = (0..hit.time.len())
        .filter(|&k| hit.time[k] > contact + 2e-3)
        .collect();
    let v_hit = col(&hit, "slider.v")?;
    let tip_hit = col(&hit, "arm.w_tip")?;
    let settled = contact + 0.05;
    let stop = StopRow {
        contact,
        force_peak: peak(f_stop),
        penetration: x.iter().fold(0.0f64, |m, x| m.max(x - X_MAX)),
        releases: changes.iter().filter(|c| c.1 == 0.0).count(),
        rebound: after.iter().map(|&k| v_hit[k]).fold(0.0, f64::min),
        penetration_min: after
            .iter()
            .map(|&k| x[k] - X_MAX)
            .fold(f64::INFINITY, f64::min),
        force_min: after
            .iter()
            .map(|&k| f_stop[k].abs())
            .fold(f64::INFINITY, f64::min),
        tip_peak: (peak(tip_hit), peak(col(&smooth, "arm.w_tip")?)),
        tip_at_mode: amplitude_at(&hit.time, tip_hit, settled, ARM_MODE),
        tip_at_supply: amplitude_at(&hit.time, tip_hit, settled, SUPPLY_F),
    };
    let fig = Figure {
        title: "The 30 Hz direct start into an end stop at 20 mm (1e6 N/m, 200 N s/m)".into(),
        x_label: "time [s]".into(),
        panels: vec![
            Panel {
                y_label: "slider position [mm]".into(),
                series: vec![
                    Series::new(
                        "without the stop",
                        smooth.time.clone(),
                        scaled(col(&smooth, "slider.x")?, 1e3),
                    )
                    .dashed(),
                    Series::new("with the stop", hit.time.clone(), scaled(x, 1e3)),
                ],
            },
            Panel {
                y_label: "stop force [N]".into(),
                series: vec![Series::new(
                    "slider.F_stop",
                    hit.time.clone(),
                    f_stop.to_vec(),
                )],
            },
            Panel {
                y_label: "tip deflection [mm]".into(),
                series: vec![
                    Series::new(
                        "without the stop",
                        smooth.time.clone(),
                        scaled(col(&smooth, "arm.w_tip")?, 1e3),
                    )
                    .dashed(),
                    Series::new(
                        "with the stop",
                        hit.time.clone(),
                        scaled(col(&hit, "arm.w_tip")?, 1e3),
                    ),
                ],
            },
        ],
    };
    save_svg(out, "stop_start.svg", &fig, &mut files)?;

    let (servo_damping, stribeck_slope, slider_damping, screw_mode) = damping_and_slope();
    Ok(FrictionReport {
        start,
        reversal,
        slow,
        stop,
        servo_damping,
        stribeck_slope,
        slider_damping,
        screw_mode,
        files,
    })
}

/// The arm's first clamped-free mode and the supply frequency of the starts [Hz].
const ARM_MODE: f64 = 18.6;
const SUPPLY_F: f64 = 30.0;

/// The amplitude of `y`'s component at `f` [Hz] over t >= `t0`: 2 / N |sum (y - mean)
/// e^(-i 2 pi f t)|, in `y`'s unit.
fn amplitude_at(t: &[f64], y: &[f64], t0: f64, f: f64) -> f64 {
    let k0 = t.iter().position(|x| *x >= t0).unwrap_or(t.len());
    let (t, y) = (&t[k0..], &y[k0..]);
    let n = y.len().max(1) as f64;
    let mean = y.iter().sum::<f64>() / n;
    let w = 2.0 * std::f64::consts::PI * f;
    let (re, im) = t.iter().zip(y).fold((0.0, 0.0), |(re, im), (t, y)| {
        (
            re + (y - mean) * (w * t).cos(),
            im - (y - mean) * (w * t).sin(),
        )
    });
    2.0 / n * (re * re + im * im).sqrt()
}

/// What decides stick-slip: the servo's damping referred to the slider, K_p,w K_t (2 pi / l)^2
/// (it acts on the rotor), the Stribeck curve's steepest negative slope
/// 2 (F_s - F_c) / (v_s sqrt(2 e)) at v = v_s / sqrt 2, the slider's own damping R_f [N s/m],
/// and the natural frequency of the slider on the screw's stiffness [Hz]: the nut is joined to
/// the rotor through that spring, so above the speed loop's bandwidth only R_f damps it.
fn damping_and_slope() -> (f64, f64, f64, f64) {
    use rp_fmu::model::arm::Modal;
    use rp_fmu::model::{build, Params, SupplyMode, Variant};
    let mut p = Params::default();
    p.supply.mode = SupplyMode::Servo;
    let ratio = p.screw_ratio();
    let damping = build::model(Variant::System, p.clone())
        .map(|m| m.servo_gains().kp_w * p.torque_constant() * ratio * ratio)
        .unwrap_or(f64::NAN);
    let (f_s, f_c, v_s) = (FRICTION[0].1, FRICTION[1].1, FRICTION[2].1);
    let slope = 2.0 * (f_s - f_c) / (v_s * (2.0 * std::f64::consts::E).sqrt());
    let m = p.slider.m + Modal::new(&p.arm).residual_mass();
    let mode = (p.screw.k * ratio * ratio / m).sqrt() / (2.0 * std::f64::consts::PI);
    (damping, slope, p.slider.r_f, mode)
}

/// The metrics of a servo run with friction (`rough`) against the same without (`smooth`);
/// `reversals` are the times the command turns [s].
fn servo_row(smooth: &Table, rough: &Table, reversals: &[f64]) -> Result<ServoRow> {
    let stuck = col(rough, "slider.stuck")?;
    let changes = transitions(&rough.time, stuck);
    // The start is held until the servo breaks the slider away: count from there.
    let away = changes
        .iter()
        .find(|c| c.1 == 0.0)
        .map_or(f64::INFINITY, |c| c.0);
    let err_s = col(smooth, "servo.error")?;
    let err_r = col(rough, "servo.error")?;
    let mut glitch: f64 = 0.0;
    for &tr in reversals {
        let window = |t: &f64| *t >= tr && *t <= tr + 0.1;
        let in_window = |e: &[f64]| {
            rough
                .time
                .iter()
                .zip(e)
                .filter(|(t, _)| window(t))
                .fold(0.0f64, |m, (_, e)| m.max(e.abs()))
        };
        glitch = glitch.max(in_window(err_r) - in_window(err_s));
    }
    let sticks = changes.iter().filter(|c| c.0 > away && c.1 != 0.0).count();
    let end = rough.time.last().copied().unwrap_or(0.0);
    Ok(ServoRow {
        stick_rate: sticks as f64 / (end - away).max(f64::MIN_POSITIVE),
        error_peak: (peak(err_s), peak(err_r)),
        glitch,
        stuck_time: time_on(&rough.time, stuck, away),
        sticks,
        tip_peak: (
            peak(col(smooth, "arm.w_tip")?),
            peak(col(rough, "arm.w_tip")?),
        ),
        friction_peak: peak(col(rough, "slider.F_fr")?),
    })
}

/// The study's section of `summary.md`.
pub fn markdown(r: &FrictionReport) -> String {
    let mut s = String::new();
    let st = &r.start;
    let _ = writeln!(s, "Friction and end stops (RPSystem; friction F_c 15 N, F_s 25 N, v_s 5 mm/s; stop 1e6 N/m, 200 N s/m):");
    let _ = writeln!(s);
    let _ = writeln!(s, "| case | quantity | without | with |");
    let _ = writeln!(s, "|---|---|---|---|");
    let _ = writeln!(
        s,
        "| 30 Hz direct start, friction | breakaway | – | {:.3} ms |",
        st.breakaway * 1e3
    );
    let _ = writeln!(
        s,
        "| | mean slider speed 0.3-1 s | {:.2} mm/s | {:.2} mm/s |",
        st.v_mean.0 * 1e3,
        st.v_mean.1 * 1e3
    );
    let _ = writeln!(
        s,
        "| | mean motor speed 0.3-1 s | {:.2} r/min | {:.2} r/min |",
        st.n_mean.0, st.n_mean.1
    );
    let _ = writeln!(
        s,
        "| | peak tip | {:.3} mm | {:.3} mm |",
        st.tip_peak.0 * 1e3,
        st.tip_peak.1 * 1e3
    );
    let _ = writeln!(
        s,
        "| | tip frequency after 0.3 s | {:.2} Hz | {:.2} Hz |",
        st.tip_freq.0, st.tip_freq.1
    );
    let _ = writeln!(
        s,
        "| | peak current i_q | {:.2} A | {:.2} A |",
        st.i_peak.0, st.i_peak.1
    );
    let _ = writeln!(
        s,
        "| | friction's mean power 0.3-1 s | – | {:.3} W |",
        st.friction_power
    );
    let rv = &r.reversal;
    let _ = writeln!(
        s,
        "| servo reversal, 2 x 10 mm at 1 Hz | peak following error | {:.3} mm | {:.3} mm |",
        rv.error_peak.0 * 1e3,
        rv.error_peak.1 * 1e3
    );
    let _ = writeln!(
        s,
        "| | glitch after the turns (added error) | – | {:.4} mm |",
        rv.glitch * 1e3
    );
    let _ = writeln!(
        s,
        "| | sticks after the start, time held | – | {}, {:.1} ms |",
        rv.sticks,
        rv.stuck_time * 1e3
    );
    let _ = writeln!(
        s,
        "| | peak tip | {:.4} mm | {:.4} mm |",
        rv.tip_peak.0 * 1e3,
        rv.tip_peak.1 * 1e3
    );
    let sl = &r.slow;
    let _ = writeln!(
        s,
        "| slow move at 1 mm/s | peak following error | {:.2} um | {:.2} um |",
        sl.error_peak.0 * 1e6,
        sl.error_peak.1 * 1e6
    );
    let _ = writeln!(
        s,
        "| | sticks after the start, per second, time held | – | {}, {:.0} /s, {:.0} ms |",
        sl.sticks,
        sl.stick_rate,
        sl.stuck_time * 1e3
    );
    let _ = writeln!(
        s,
        "| | peak tip | {:.4} mm | {:.4} mm |",
        sl.tip_peak.0 * 1e3,
        sl.tip_peak.1 * 1e3
    );
    let sp = &r.stop;
    let _ = writeln!(
        s,
        "| 30 Hz direct start into a stop at 20 mm | first contact | – | {:.5} s |",
        sp.contact
    );
    let _ = writeln!(
        s,
        "| | stop force after contact (min to peak) | – | {:.0} to {:.0} N |",
        sp.force_min, sp.force_peak
    );
    let _ = writeln!(
        s,
        "| | penetration (min to peak), releases | – | {:.3} to {:.3} mm, {} |",
        sp.penetration_min * 1e3,
        sp.penetration * 1e3,
        sp.releases
    );
    let _ = writeln!(
        s,
        "| | rebound speed inside the contact | – | {:.1} mm/s |",
        sp.rebound * 1e3
    );
    let _ = writeln!(
        s,
        "| | peak tip | {:.3} mm | {:.3} mm |",
        sp.tip_peak.1 * 1e3,
        sp.tip_peak.0 * 1e3
    );
    let _ = writeln!(
        s,
        "| | tip after the impact, at 18.6 Hz / at 30 Hz | – | {:.3} / {:.3} mm |",
        sp.tip_at_mode * 1e3,
        sp.tip_at_supply * 1e3
    );
    let _ = writeln!(s);
    let verdict = if sl.sticks > 0 {
        "stick-slip"
    } else {
        "no stick-slip"
    };
    let _ = writeln!(
        s,
        "Slow move: {verdict}, {} sticks in {:.1} s ({:.0} a second; the slider on the screw's stiffness rings at {:.0} Hz). The speed loop damps the rotor with K_p,w K_t (2 pi / l)^2 = {:.0} N s/m referred to the slider, far more than the Stribeck curve's steepest negative slope 2 (F_s - F_c) / (v_s sqrt(2 e)) = {:.0} N s/m; but the nut is joined to the rotor through the screw's spring, and above the speed loop's bandwidth only the slider's own R_f = {:.0} N s/m damps it. Sliding below v_s, the slider on that spring is negatively damped and sticks on each cycle; the speed loop's integral action keeps the rotor on the command, so the mean speed is the commanded 1 mm/s.",
        sl.sticks,
        SLOW_STOP,
        sl.stick_rate,
        r.screw_mode,
        r.servo_damping,
        r.stribeck_slope,
        r.slider_damping
    );
    s
}
