//! The torque ripple's resonances, measured through the packaged FMUs and set beside the
//! Campbell diagram's prediction ([`crate::analysis::campbell`]):
//!
//! - the run-up: a long V/f ramp (supply.mode = ramp; the Campbell diagram's modes are those
//!   of this open-loop machine at each synchronous speed, so the run-up passes through the
//!   same steady states slowly) with ripple sources on; the tip deflection's spectrogram and
//!   its order tracking: the signal resampled uniformly in the rotor's electrical angle p
//!   theta and transformed over windows of a few revolutions, so that each order k is one bin
//!   whatever the speed (computed order tracking), its amplitude read against the speed;
//! - the forced response: at a steady speed with cogging alone on, the tip's amplitude at the
//!   cogging order against the linear model's transfer function motor torque -> tip;
//! - how much the ripple adds to the direct start's peak tip deflection.
//!
//! The transforms are rustfft's.

use super::output::{col, peak};
use crate::analysis::campbell::{self, Campbell, Crossing, Diagram};
use crate::analysis::modes;
use crate::plot::{Figure, HeatMap, Panel, Series};
use anyhow::{Context, Result};
use fmu_host::importer::{self, SimOptions, Table};
use rp_fmu::variables::ModelKind;
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The ripple sources of the study, estimates: a few percent of 5th and 7th flux harmonic,
/// cogging of 1 % of the rated 1.3 N m, a 2 us dead time at 10 kHz (the dead time acts in
/// supply mode servo only: the V/f supply of the run-up and the direct start is not made by
/// the model's inverter).
pub const REALISTIC: [(&str, f64); 5] = [
    ("motor.psi_5", 0.03),
    ("motor.psi_7", 0.01),
    ("motor.T_cog", 0.013),
    ("inverter.t_dead", 2e-6),
    ("inverter.f_sw", 10e3),
];

/// The orders the run-up tracks: those its sources excite on the V/f supply, 6 (flux
/// harmonics and cogging) and 12 (the 5th and 7th harmonic currents against the harmonic flux).
pub const TRACKED: [f64; 2] = [6.0, 12.0];

/// A run-up: the V/f ramp from 0 to `f_max` over `t_ramp`, analysed from `f_min` on.
#[derive(Clone, Debug)]
pub struct RunUp {
    /// Final supply frequency [Hz].
    pub f_max: f64,
    /// Ramp time [s].
    pub t_ramp: f64,
    /// The analysis starts at this supply frequency [Hz] (the V/f start at the lowest speeds
    /// is not a steady state).
    pub f_min: f64,
    /// Communication step [s] (the tip is sampled at it).
    pub step: f64,
    /// Revolutions (electrical) per order-tracking window.
    pub revs: usize,
    /// Other start values.
    pub set: Vec<(String, f64)>,
}

impl RunUp {
    /// The study's run-up: 0 to 60 Hz in 120 s (0.5 Hz/s: order 12 sweeps arm 2, 116.6 Hz
    /// with damping 0.01, at 6 Hz/s, below (zeta w)^2 / 2 pi = 8.7 Hz/s, so the peaks stand
    /// near their steady-state speeds), 1e-4 s step, windows of 4 electrical revolutions, the
    /// realistic sources on.
    pub fn study() -> RunUp {
        RunUp {
            f_max: 60.0,
            t_ramp: 120.0,
            f_min: 5.0,
            step: 1e-4,
            revs: 4,
            set: REALISTIC.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        }
    }
}

/// The order tracking: amplitude of each order against the speed.
#[derive(Clone, Debug)]
pub struct OrderTrack {
    /// The orders k [-].
    pub orders: Vec<f64>,
    /// Electrical frequency at each window's centre [Hz].
    pub f_e: Vec<f64>,
    /// Amplitude of the tip deflection at k f_e, `amplitude[order][window]` [m].
    pub amplitude: Vec<Vec<f64>>,
}

/// A resonance measured in the run-up: a peak of an order's amplitude against the speed.
#[derive(Clone, Debug)]
pub struct Resonance {
    /// The order [-].
    pub order: f64,
    /// Supply frequency at the peak [Hz].
    pub f_e: f64,
    /// Peak amplitude [m].
    pub amplitude: f64,
    /// The peak over the lowest amplitude within the span on its higher side [-].
    pub prominence: f64,
}

/// What the run-up measured.
pub struct RunUpResult {
    /// The order tracking.
    pub track: OrderTrack,
    /// Peaks found.
    pub resonances: Vec<Resonance>,
    /// The spectrogram: window centres' supply frequency [Hz], frequencies [Hz],
    /// amplitude [m] per window and frequency.
    pub spectrogram: (Vec<f64>, Vec<f64>, Vec<Vec<f64>>),
}

/// `y` sampled at times `t`, read at `tq` by linear interpolation (`t` increasing).
fn interpolate(t: &[f64], y: &[f64], tq: &[f64]) -> Vec<f64> {
    let mut k = 0;
    tq.iter()
        .map(|&q| {
            while k + 2 < t.len() && t[k + 1] < q {
                k += 1;
            }
            let s = ((q - t[k]) / (t[k + 1] - t[k])).clamp(0.0, 1.0);
            y[k] + s * (y[k + 1] - y[k])
        })
        .collect()
}

/// The Hann window of `n` points and its sum.
fn hann(n: usize) -> (Vec<f64>, f64) {
    let w: Vec<f64> = (0..n)
        .map(|j| 0.5 - 0.5 * (2.0 * PI * j as f64 / n as f64).cos())
        .collect();
    let sum = w.iter().sum();
    (w, sum)
}

/// The single-sided amplitude spectrum of `y` under a Hann window: amplitude of a sinusoid at
/// each bin (exact for one on a bin).
pub fn amplitude_spectrum(planner: &mut FftPlanner<f64>, y: &[f64]) -> Vec<f64> {
    let n = y.len();
    let (w, sum) = hann(n);
    let mean = y.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = y
        .iter()
        .zip(&w)
        .map(|(v, w)| Complex::new((v - mean) * w, 0.0))
        .collect();
    planner.plan_fft_forward(n).process(&mut buf);
    buf[..n / 2].iter().map(|c| 2.0 * c.norm() / sum).collect()
}

/// The amplitude of `y` (sampled every `dt`) at `f` [Hz], from the rectangular-window FFT
/// of the whole record: exact when the record holds a whole number of periods of `f`.
pub fn amplitude_at(y: &[f64], dt: f64, f: f64) -> f64 {
    let n = y.len();
    let mut planner = FftPlanner::new();
    let mean = y.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = y.iter().map(|v| Complex::new(v - mean, 0.0)).collect();
    planner.plan_fft_forward(n).process(&mut buf);
    let bin = (f * n as f64 * dt).round() as usize;
    2.0 * buf[bin].norm() / n as f64
}

/// Computed order tracking of `y` against the electrical angle `theta_e` [rad] (both sampled
/// at times `t`): resampled at `per_rev` points per electrical revolution, windows of `revs`
/// revolutions moved by one revolution, Hann-windowed FFT, order k read at bin k revs.
pub fn order_track(
    t: &[f64],
    theta_e: &[f64],
    y: &[f64],
    orders: &[f64],
    revs: usize,
    per_rev: usize,
) -> OrderTrack {
    let first = theta_e[0];
    let last = theta_e[theta_e.len() - 1];
    let total = ((last - first) / (2.0 * PI)).floor() as usize * per_rev;
    let grid: Vec<f64> = (0..total)
        .map(|k| first + 2.0 * PI * k as f64 / per_rev as f64)
        .collect();
    // The angle grows (the rotor turns forward): time at each angle, then the tip there.
    let times = interpolate(theta_e, t, &grid);
    let ys = interpolate(t, y, &times);
    let n = revs * per_rev;
    let mut planner = FftPlanner::new();
    let mut f_e = Vec::new();
    let mut amplitude = vec![Vec::new(); orders.len()];
    let mut start = 0;
    while start + n <= ys.len() {
        let spectrum = amplitude_spectrum(&mut planner, &ys[start..start + n]);
        let span = times[start + n - 1] - times[start];
        f_e.push((n - 1) as f64 / per_rev as f64 / span);
        for (o, a) in orders.iter().zip(amplitude.iter_mut()) {
            let bin = (o * revs as f64).round() as usize;
            a.push(spectrum.get(bin).copied().unwrap_or(0.0));
        }
        start += per_rev;
    }
    OrderTrack {
        orders: orders.to_vec(),
        f_e,
        amplitude,
    }
}

/// Peaks of each order's amplitude against the speed that a lightly damped mode makes: local
/// maxima at least `prominence` times the lowest amplitude on each side within `width` (a
/// relative speed span, e.g. 0.05 for +-5 %). A heavily damped mode's broad hump does not
/// rise so within a few percent of speed and is not counted.
pub fn resonances(track: &OrderTrack, width: f64, prominence: f64) -> Vec<Resonance> {
    let mut out = Vec::new();
    let f = &track.f_e;
    for (o, a) in track.orders.iter().zip(&track.amplitude) {
        for k in 1..a.len().saturating_sub(1) {
            if !(a[k] > a[k - 1] && a[k] >= a[k + 1]) {
                continue;
            }
            let side = |range: &mut dyn Iterator<Item = usize>| {
                range
                    .take_while(|j| (f[*j] / f[k] - 1.0).abs() <= width)
                    .map(|j| a[j])
                    .fold(f64::INFINITY, f64::min)
            };
            let left = side(&mut (0..k).rev());
            let right = side(&mut (k + 1..a.len()));
            // Both sides must reach the span's end inside the record.
            let inside = f[0] < f[k] * (1.0 - width) && f[a.len() - 1] > f[k] * (1.0 + width);
            let floor = left.max(right);
            if !inside || a[k] < prominence * floor {
                continue;
            }
            // The peak's speed from a parabola through it and its neighbours.
            let (y0, y1, y2) = (a[k - 1], a[k], a[k + 1]);
            let den = y0 - 2.0 * y1 + y2;
            let s = if den != 0.0 {
                0.5 * (y0 - y2) / den
            } else {
                0.0
            };
            out.push(Resonance {
                order: *o,
                f_e: f[k] + s * 0.5 * (f[k + 1] - f[k - 1]),
                amplitude: a[k],
                prominence: a[k] / floor,
            });
        }
    }
    out.sort_by(|x, y| x.f_e.total_cmp(&y.f_e));
    out
}

/// The spectrogram of `y` sampled every `dt`: Hann windows of `n` samples moved by `n / 2`,
/// up to `f_top` [Hz]; the window centres as supply frequencies `f_of_t(t)`.
fn spectrogram(
    y: &[f64],
    dt: f64,
    n: usize,
    f_top: f64,
    f_of_t: impl Fn(f64) -> f64,
) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let mut planner = FftPlanner::new();
    let bins = ((f_top * n as f64 * dt) as usize).min(n / 2);
    let freqs = (0..bins).map(|k| k as f64 / (n as f64 * dt)).collect();
    let mut centres = Vec::new();
    let mut columns = Vec::new();
    let mut start = 0;
    while start + n <= y.len() {
        let s = amplitude_spectrum(&mut planner, &y[start..start + n]);
        centres.push(f_of_t((start as f64 + n as f64 / 2.0) * dt));
        columns.push(s[..bins].to_vec());
        start += n / 2;
    }
    (centres, freqs, columns)
}

fn simulate(
    fmu: &Path,
    stop: f64,
    step: f64,
    tol: f64,
    set: &[(String, f64)],
    outputs: &[&str],
) -> Result<Table> {
    let opts = SimOptions {
        start: Some(0.0),
        stop: Some(stop),
        step: Some(step),
        tolerance: Some(tol),
        start_values: set.to_vec(),
        outputs: outputs.iter().map(|s| s.to_string()).collect(),
        ..SimOptions::default()
    };
    importer::simulate(fmu, &opts)
        .with_context(|| format!("simulating {} with {set:?}", fmu.display()))
}

/// Runs the run-up through `fmu` (RPSystem) and analyses it.
pub fn run_up(fmu: &Path, r: &RunUp) -> Result<RunUpResult> {
    let mut set = r.set.clone();
    set.extend([
        ("supply.mode".to_string(), 2.0),
        ("supply.f".to_string(), r.f_max),
        ("supply.t_ramp".to_string(), r.t_ramp),
    ]);
    let table = simulate(
        fmu,
        r.t_ramp,
        r.step,
        1e-7,
        &set,
        &["arm.w_tip", "motor.theta"],
    )?;
    let t0 = r.f_min / r.f_max * r.t_ramp;
    let from = table.time.iter().position(|t| *t >= t0).unwrap_or(0);
    let t = &table.time[from..];
    let y = &col(&table, "arm.w_tip")?[from..];
    let p = modes::params_with(ModelKind::RpSystem, &r.set)?;
    let pole_pairs = f64::from(p.motor.p);
    let theta_e: Vec<f64> = col(&table, "motor.theta")?[from..]
        .iter()
        .map(|th| th * pole_pairs)
        .collect();
    let track = order_track(t, &theta_e, y, &TRACKED, r.revs, 64);
    let found = resonances(&track, RESONANCE_SPAN, RESONANCE_RISE);
    let f_of_t = |time: f64| r.f_max * (t[0] + time) / r.t_ramp;
    let spectrogram = spectrogram(y, r.step, 4096, 1000.0, f_of_t);
    Ok(RunUpResult {
        track,
        resonances: found,
        spectrogram,
    })
}

/// The forced response at one speed.
#[derive(Clone, Debug)]
pub struct Forced {
    /// Supply frequency [Hz].
    pub f_e: f64,
    /// The cogging order n_cog / p [-].
    pub order: f64,
    /// Its frequency n_cog f_e / p [Hz].
    pub frequency: f64,
    /// The cogging torque's amplitude [N m].
    pub t_cog: f64,
    /// Tip amplitude at that frequency, measured [m].
    pub measured: f64,
    /// |G(j w)| T_cog from the linear model [m].
    pub predicted: f64,
}

/// The forced response of RPSystem (`fmu`) to cogging alone (`t_cog` [N m], the default 24
/// periods per revolution) at the direct supply's steady state of `f_e` [Hz]: the last 2 s of
/// a 12 s run (the start's ringing gone) against the transfer function at the same point.
pub fn forced(fmu: &Path, f_e: f64, t_cog: f64) -> Result<Forced> {
    let set = vec![
        ("supply.f".to_string(), f_e),
        ("motor.T_cog".to_string(), t_cog),
    ];
    let step = 1e-4;
    let (stop, tail) = (12.0, 2.0);
    let table = simulate(fmu, stop, step, 1e-9, &set, &["arm.w_tip"])?;
    let y = col(&table, "arm.w_tip")?;
    let n = (tail / step).round() as usize;
    let y = &y[y.len() - n..];
    let p = modes::params_with(ModelKind::RpSystem, &set)?;
    let order = f64::from(p.motor.n_cog) / f64::from(p.motor.p);
    let frequency = order * f_e;
    let measured = amplitude_at(y, step, frequency);
    let gain = campbell::tip_gain(ModelKind::RpSystem, &set, frequency)?;
    Ok(Forced {
        f_e,
        order,
        frequency,
        t_cog,
        measured,
        predicted: gain * t_cog,
    })
}

/// The predicted crossing nearest in speed to a measured resonance, with the relative
/// distance: of the resonance's own order if one is within `tolerance`, else of any order.
/// A peak of order k at another order's crossing is an inter-order product: the mode the
/// other order drives swings the rotor and the arm enough for the ripple's nonlinear terms
/// (cogging at n_cog theta, the flux harmonics' multiple angles) to make order k from it.
pub fn nearest_crossing<'a>(
    d: &'a Diagram,
    r: &Resonance,
    tolerance: f64,
) -> Option<(&'a Crossing, f64)> {
    let nearest = |same: bool| {
        d.crossings
            .iter()
            .filter(|c| !same || (c.order.k - r.order).abs() < 1e-9)
            .map(|c| (c, (r.f_e / c.f_e - 1.0).abs()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    match nearest(true) {
        Some(hit) if hit.1 <= tolerance => Some(hit),
        _ => nearest(false),
    }
}

/// The crossings the run-up must find: of a tracked order, inside the analysed range, with a
/// mode whose tip participation is at least `threshold`.
pub fn expected<'a>(d: &'a Diagram, r: &RunUp, threshold: f64) -> Vec<&'a Crossing> {
    d.crossings
        .iter()
        .filter(|c| TRACKED.contains(&c.order.k))
        .filter(|c| c.f_e > r.f_min * 1.1 && c.f_e < r.f_max * 0.97)
        .filter(|c| c.tip >= threshold)
        .collect()
}

/// The relative speed span [-] over which a peak of an order's amplitude must rise to be a
/// resonance ([`resonances`]).
pub const RESONANCE_SPAN: f64 = 0.05;
/// The rise [-] it must make over that span on both sides.
pub const RESONANCE_RISE: f64 = 2.0;

/// The tip participation a predicted crossing needs for the run-up to have to find it [-].
pub const TIP_THRESHOLD: f64 = 0.05;

/// Everything the ripple study measured.
pub struct RippleReport {
    /// The Campbell diagram with the realistic sources (5 to 65 Hz).
    pub diagram: Diagram,
    /// The run-up.
    pub run_up: RunUp,
    /// Its results.
    pub measured: RunUpResult,
    /// Forced responses at 30, 40 and 50 Hz.
    pub forced: Vec<Forced>,
    /// (supply frequency [Hz], peak tip of the direct start without, with the ripple [m]).
    pub start_peaks: Vec<(f64, f64, f64)>,
    /// Files written.
    pub files: Vec<PathBuf>,
}

fn save(out: &Path, name: &str, text: String, files: &mut Vec<PathBuf>) -> Result<()> {
    let p = out.join(name);
    std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))?;
    files.push(p);
    Ok(())
}

/// The ripple study with the FMUs in `fmus`: the Campbell diagram, the run-up, the forced
/// responses and the start-up peaks with the ripple; `ideal_peaks` are the direct start's peak
/// tip deflections without ripple at the supply frequencies [(Hz, m)]. Writes its CSV files
/// and figures into `out`.
pub fn run(fmus: &Path, out: &Path, ideal_peaks: &[(f64, f64)]) -> Result<RippleReport> {
    let system = fmus.join("RPSystem.fmu");
    let mut files = Vec::new();
    let c = Campbell {
        kind: ModelKind::RpSystem,
        set: REALISTIC.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        from: 5.0,
        to: 65.0,
        count: 61,
        orders: campbell::DEFAULT_ORDERS.to_vec(),
    };
    let (diagram, written) = campbell::write(&c, out)?;
    files.extend(written);
    let plan = RunUp::study();
    let measured = run_up(&system, &plan)?;
    let mut csv = String::from("\"supply.f [Hz]\"");
    for o in &measured.track.orders {
        let _ = write!(csv, ",\"order {o} [m]\"");
    }
    csv.push('\n');
    for (k, f) in measured.track.f_e.iter().enumerate() {
        let _ = write!(csv, "{f}");
        for a in &measured.track.amplitude {
            let _ = write!(csv, ",{}", a[k]);
        }
        csv.push('\n');
    }
    save(out, "runup_orders.csv", csv, &mut files)?;
    save(
        out,
        "runup_orders.svg",
        order_figure(&diagram, &measured).to_svg(),
        &mut files,
    )?;
    save(
        out,
        "runup_spectrogram.svg",
        spectrogram_figure(&measured).to_svg(),
        &mut files,
    )?;
    let forced = [30.0, 40.0, 50.0]
        .iter()
        .map(|f| forced(&system, *f, 0.013))
        .collect::<Result<Vec<_>>>()?;
    let mut start_peaks = Vec::new();
    for (f, ideal) in ideal_peaks {
        let mut set: Vec<(String, f64)> =
            REALISTIC.iter().map(|(n, v)| (n.to_string(), *v)).collect();
        set.push(("supply.f".into(), *f));
        let t = simulate(&system, 1.0, 1e-4, 1e-6, &set, &["arm.w_tip"])?;
        start_peaks.push((*f, *ideal, peak(col(&t, "arm.w_tip")?)));
    }
    Ok(RippleReport {
        diagram,
        run_up: plan,
        measured,
        forced,
        start_peaks,
        files,
    })
}

/// Amplitude of each tracked order against the speed, in dB re 1 um, the predicted crossings
/// marked on their order's line.
fn order_figure(d: &Diagram, m: &RunUpResult) -> Figure {
    let db = |a: f64| 20.0 * (a.max(1e-12) / 1e-6).log10();
    let mut series: Vec<Series> = m
        .track
        .orders
        .iter()
        .zip(&m.track.amplitude)
        .map(|(o, a)| {
            Series::new(
                format!("order {o}"),
                m.track.f_e.clone(),
                a.iter().map(|v| db(*v)).collect(),
            )
        })
        .collect();
    let at = |order: f64, f: f64| {
        let k = m.track.orders.iter().position(|o| *o == order)?;
        let j = m
            .track
            .f_e
            .iter()
            .position(|x| *x >= f)
            .filter(|j| *j > 0)?;
        Some(db(m.track.amplitude[k][j]))
    };
    let marks: Vec<(f64, f64)> = d
        .crossings
        .iter()
        .filter_map(|c| Some((c.f_e, at(c.order.k, c.f_e)?)))
        .collect();
    series.push(
        Series::new(
            "Campbell: predicted crossings",
            marks.iter().map(|p| p.0).collect(),
            marks.iter().map(|p| p.1).collect(),
        )
        .markers(),
    );
    Figure {
        title: "Run-up (V/f ramp 0-60 Hz in 120 s): tip deflection by order against the speed"
            .into(),
        x_label: "supply frequency f_e [Hz]".into(),
        panels: vec![Panel {
            y_label: "tip amplitude [dB re 1 um]".into(),
            series,
        }],
    }
}

fn spectrogram_figure(m: &RunUpResult) -> HeatMap {
    let (x, y, z) = &m.spectrogram;
    let db: Vec<Vec<f64>> = z
        .iter()
        .map(|c| {
            c.iter()
                .map(|a| 20.0 * (a.max(1e-15) / 1e-6).log10())
                .collect()
        })
        .collect();
    let top = db
        .iter()
        .flatten()
        .fold(f64::NEG_INFINITY, |a, b| a.max(*b));
    HeatMap {
        title: "Run-up (V/f ramp 0-60 Hz in 120 s): spectrogram of the tip deflection".into(),
        x_label: "supply frequency f_e at the window's centre [Hz]".into(),
        y_label: "frequency [Hz]".into(),
        z_label: "tip amplitude [dB re 1 um]".into(),
        x: x.clone(),
        y: y.clone(),
        z: db,
        z_range: (top.ceil() - 60.0, top.ceil()),
    }
}

/// The study's section of summary.md.
pub fn markdown(r: &RippleReport) -> String {
    let mut s = String::new();
    let est = REALISTIC
        .iter()
        .map(|(n, v)| format!("{n} = {}", importer::number(*v)))
        .collect::<Vec<_>>()
        .join(", ");
    let _ = writeln!(
        s,
        "Torque ripple (estimates: {est}; the dead time acts in supply mode servo only, not on the V/f supplies below). Campbell diagram of RPSystem, 5 to 65 Hz: the crossings of the order lines with the coupled modes.\n"
    );
    s.push_str(&campbell::table(&r.diagram));
    let _ = writeln!(s);
    let study: Vec<&Crossing> = r
        .diagram
        .crossings
        .iter()
        .filter(|c| (30.0..=50.0).contains(&c.f_e))
        .collect();
    let _ = writeln!(
        s,
        "In the study's range (30 to 50 Hz): {}.\n",
        if study.is_empty() {
            "no crossing".to_string()
        } else {
            study
                .iter()
                .map(|c| {
                    format!(
                        "order {} meets the {} mode ({:.1} Hz) at {:.2} Hz (tip participation {:.3}, tip gain {:.4} mm/(N m))",
                        c.order.label,
                        c.mode,
                        c.frequency,
                        c.f_e,
                        c.tip,
                        c.tip_gain * 1e3
                    )
                })
                .collect::<Vec<_>>()
                .join("; ")
        }
    );
    let excited: Vec<&&Crossing> = study
        .iter()
        .filter(|c| TRACKED.contains(&c.order.k))
        .collect();
    let _ = writeln!(
        s,
        "Of these, {} of an order the V/f supply's ripple excites (6 and 12: the flux harmonics and the cogging); the others need the servo's sources (orders 1 and 2: the current sensors; 18 and 24: the dead time's 17th to 25th voltage harmonics). The largest tip participation among the study-range crossings is {:.3}: the arm's modes, which carry the tip, are crossed by order 6 and 12 below 30 Hz (arm 2, 116.6 Hz) and above 50 Hz (arm 3, 326 Hz, order 6 at {:.1} Hz).\n",
        match excited.len() {
            0 => "none is".to_string(),
            n => format!("{n} are"),
        },
        study.iter().map(|c| c.tip).fold(0.0, f64::max),
        r.diagram
            .crossings
            .iter()
            .find(|c| c.order.k == 6.0 && c.mode == "arm" && c.frequency > 200.0)
            .map(|c| c.f_e)
            .unwrap_or(f64::NAN)
    );
    let ru = &r.run_up;
    let _ = writeln!(
        s,
        "Run-up: V/f ramp 0 to {} Hz in {} s, tip sampled every {} s, order tracking over {} electrical revolutions; resonances are the peaks of an order's amplitude that rise at least {}-fold within +-{} % of speed on both sides. Measured beside the nearest predicted crossing of the same order (or, marked, of another order: an inter-order product of the nonlinear ripple terms where that order drives its mode); crossings whose tip participation is below {} need not show:\n",
        ru.f_max,
        ru.t_ramp,
        ru.step,
        ru.revs,
        RESONANCE_RISE,
        RESONANCE_SPAN * 100.0,
        TIP_THRESHOLD
    );
    let _ = writeln!(
        s,
        "| order | measured at [Hz] | amplitude [um] | predicted at [Hz] | mode | difference |\n|---|---|---|---|---|---|"
    );
    for res in &r.measured.resonances {
        match nearest_crossing(&r.diagram, res, 0.03) {
            Some((c, _)) => {
                let _ = writeln!(
                    s,
                    "| {} | {:.3} | {:.3} | {:.3}{} | {} ({:.1} Hz) | {:+.2} % |",
                    res.order,
                    res.f_e,
                    res.amplitude * 1e6,
                    c.f_e,
                    if c.order.k == res.order {
                        String::new()
                    } else {
                        format!(" (order {}: a product)", c.order.label)
                    },
                    c.mode,
                    c.frequency,
                    (res.f_e / c.f_e - 1.0) * 100.0
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "| {} | {:.3} | {:.3} | - | - | - |",
                    res.order,
                    res.f_e,
                    res.amplitude * 1e6
                );
            }
        }
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "Forced response to cogging alone (motor.T_cog = 0.013 N m, 24 per revolution) at the direct supply's steady state, last 2 s of 12 s, against |G(j w)| T_cog of the linear model (motor torque -> arm.w_tip):\n"
    );
    let _ = writeln!(
        s,
        "| supply | order frequency | measured tip amplitude | transfer function | difference |\n|---|---|---|---|---|"
    );
    for f in &r.forced {
        let _ = writeln!(
            s,
            "| {:.0} Hz | {:.0} Hz | {:.5} um | {:.5} um | {:+.2} % |",
            f.f_e,
            f.frequency,
            f.measured * 1e6,
            f.predicted * 1e6,
            (f.measured / f.predicted - 1.0) * 100.0
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "Direct start with the ripple sources above against the ideal machine:\n\n| supply | peak tip, ideal | peak tip, with ripple | change |\n|---|---|---|---|"
    );
    for (f, a, b) in &r.start_peaks {
        let _ = writeln!(
            s,
            "| {f:.0} Hz | {:.4} mm | {:.4} mm | {:+.3} % |",
            a * 1e3,
            b * 1e3,
            (b / a - 1.0) * 100.0
        );
    }
    s
}
