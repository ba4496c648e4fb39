//! The Campbell diagram of a model with a motor: the coupled modes at the synchronous steady
//! state of each supply frequency (the linear analysis of `fmu-build modes`), the ripple's
//! order lines k f_e (and n_cog f_e / p, cogging's), and where they cross.
//!
//! A ripple at k f_e resonates where its line meets a mode. Each crossing is found between two
//! sweep values where f_mode - k f_e changes sign and refined by the secant rule on fresh
//! linearizations. How hard the tip rings there: the mode's tip participation (its share of
//! the resonant peaks of the transfer function motor torque -> tip deflection, sum over
//! modes of |r_m| / |Re lambda_m|, r_m the residue) and the tip gain |G(j 2 pi f)| of that
//! transfer function at the crossing [m / (N m)], what multiplies the order's torque amplitude.
//! The torque input is the load torque `motor.T_load` with its sign turned (a motor torque).

use super::modes::{self, where_it_lives, Named};
use crate::plot::{Figure, Panel, Series};
use anyhow::{bail, Context, Result};
use fmu_host::importer::number;
use nalgebra::DVector;
use rp_fmu::model::linear::{self, Mode};
use rp_fmu::variables::ModelKind;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The orders drawn when none are given: the sensors' 1 and 2, the flux harmonics' and the
/// dead time's 6, 12, 18 and 24.
pub const DEFAULT_ORDERS: [f64; 6] = [1.0, 2.0, 6.0, 12.0, 18.0, 24.0];

/// A Campbell diagram to compute.
pub struct Campbell {
    /// The model (one with a motor).
    pub kind: ModelKind,
    /// Other parameter values, by public name.
    pub set: Vec<(String, f64)>,
    /// Lowest supply frequency [Hz].
    pub from: f64,
    /// Highest supply frequency [Hz].
    pub to: f64,
    /// Number of values, evenly spaced.
    pub count: usize,
    /// Orders k of the lines k f_e [-].
    pub orders: Vec<f64>,
}

/// One mode at one speed, with its tip numbers.
#[derive(Clone, Debug)]
pub struct ModePoint {
    /// The mode.
    pub mode: Mode,
    /// Share of the mode in the tip's resonant response to motor torque [-] (0 without an arm).
    pub tip: f64,
    /// |G(j 2 pi f)| of motor torque -> tip deflection at the mode's damped frequency
    /// [m/(N m)] (0 without an arm).
    pub tip_gain: f64,
}

/// An order line: f = k f_e.
#[derive(Clone, Debug, PartialEq)]
pub struct Order {
    /// k [-].
    pub k: f64,
    /// What makes it, e.g. "6" or "6 (cogging)".
    pub label: String,
}

/// A predicted crossing of an order line with a mode.
#[derive(Clone, Debug)]
pub struct Crossing {
    /// Supply (electrical) frequency f_e [Hz].
    pub f_e: f64,
    /// Steady speed 60 f_e / p [r/min].
    pub speed: f64,
    /// The order.
    pub order: Order,
    /// Where the mode lives, e.g. "arm".
    pub mode: String,
    /// The mode's damped frequency there [Hz] (= k f_e).
    pub frequency: f64,
    /// Its damping ratio [-].
    pub damping: f64,
    /// Its tip participation [-].
    pub tip: f64,
    /// The tip gain at the crossing [m/(N m)].
    pub tip_gain: f64,
}

/// The whole diagram.
pub struct Diagram {
    /// The model.
    pub kind: ModelKind,
    /// Pole pairs [-].
    pub pole_pairs: f64,
    /// (f_e, modes) at each sweep value.
    pub points: Vec<(f64, Vec<ModePoint>)>,
    /// The order lines.
    pub orders: Vec<Order>,
    /// The crossings, by speed.
    pub crossings: Vec<Crossing>,
}

/// The order lines of `orders` and, where the motor cogs, n_cog / p (merged into an equal
/// order's label).
fn order_lines(orders: &[f64], n_cog: u32, pole_pairs: f64, cogging: bool) -> Vec<Order> {
    let mut lines: Vec<Order> = orders
        .iter()
        .map(|k| Order {
            k: *k,
            label: number(*k),
        })
        .collect();
    if cogging {
        let k = f64::from(n_cog) / pole_pairs;
        match lines.iter_mut().find(|o| (o.k - k).abs() < 1e-12) {
            Some(o) => o.label = format!("{} (and cogging)", o.label),
            None => lines.push(Order {
                k,
                label: format!("{} (cogging)", number(k)),
            }),
        }
    }
    lines.sort_by(|a, b| a.k.total_cmp(&b.k));
    lines
}

/// The transfer function motor torque -> tip deflection of `n`: b, c, d of the motor torque
/// (the load torque's column with its sign turned) and of arm.w_tip (None without an arm).
fn tip_channel(n: &Named) -> Option<(DVector<f64>, DVector<f64>, f64)> {
    let lin = &n.linear;
    let tip = n.outputs.iter().position(|(name, _)| name == "arm.w_tip")?;
    let torque = n
        .inputs
        .iter()
        .position(|(name, _)| name == "motor.T_load")?;
    let b: DVector<f64> = -lin.b.column(torque).into_owned();
    let c: DVector<f64> = lin.c.row(tip).transpose();
    Some((b, c, -lin.d[(tip, torque)]))
}

/// |G(j 2 pi f)| of motor torque -> tip deflection [m/(N m)] of `kind` with `set` at its
/// synchronous steady state, at the frequency `f` [Hz].
pub fn tip_gain(kind: ModelKind, set: &[(String, f64)], f: f64) -> Result<f64> {
    let n = modes::linearize(kind, &modes::params_with(kind, set)?)?;
    let (b, c, d) = tip_channel(&n).context("the model has no arm tip")?;
    Ok(linear::frequency_response(&n.linear.a, &b, &c, d, 2.0 * PI * f).norm())
}

/// The modes of `n` with their tip numbers.
fn mode_points(n: &Named) -> Vec<ModePoint> {
    let lin = &n.linear;
    let modes = linear::modes(&lin.a, &lin.coords);
    let Some((b, c, d)) = tip_channel(n) else {
        return modes
            .into_iter()
            .map(|mode| ModePoint {
                mode,
                tip: 0.0,
                tip_gain: 0.0,
            })
            .collect();
    };
    let peaks: Vec<f64> = linear::residues(&lin.a, &b, &c, &modes)
        .iter()
        .zip(&modes)
        .map(|(r, m)| {
            if m.frequency > 0.0 && m.eigenvalue.re < 0.0 {
                r.norm() / -m.eigenvalue.re
            } else {
                0.0
            }
        })
        .collect();
    let total: f64 = peaks.iter().sum();
    modes
        .into_iter()
        .zip(peaks)
        .map(|(mode, peak)| {
            let w = 2.0 * PI * mode.frequency;
            ModePoint {
                tip: if total > 0.0 { peak / total } else { 0.0 },
                tip_gain: linear::frequency_response(&lin.a, &b, &c, d, w).norm(),
                mode,
            }
        })
        .collect()
}

/// The linearization of `c.kind` at supply frequency `f` [Hz].
fn at(c: &Campbell, f: f64) -> Result<Named> {
    let mut set = c.set.clone();
    set.retain(|(n, _)| n != "supply.f");
    set.push(("supply.f".into(), f));
    let p = modes::params_with(c.kind, &set)?;
    modes::linearize(c.kind, &p).with_context(|| format!("supply.f = {f}"))
}

/// Oscillatory modes followed from sweep value to value (the nearest eigenvalue within half
/// its size): each track is (index of the sweep value, index of the mode there).
fn tracks(points: &[(f64, Vec<ModePoint>)]) -> Vec<Vec<(usize, usize)>> {
    let mut done: Vec<Vec<(usize, usize)>> = Vec::new();
    let mut open: Vec<Vec<(usize, usize)>> = Vec::new();
    for (k, (_, modes)) in points.iter().enumerate() {
        let mut free: Vec<bool> = modes.iter().map(|m| m.mode.frequency > 0.0).collect();
        let mut still = Vec::new();
        for mut track in open.drain(..) {
            let (pk, pm) = *track.last().unwrap_or(&(0, 0));
            let last = points[pk].1[pm].mode.eigenvalue;
            let best = modes
                .iter()
                .enumerate()
                .filter(|(j, _)| free[*j])
                .map(|(j, m)| {
                    let e = m.mode.eigenvalue;
                    (j, (e - last).norm() / e.norm().max(last.norm()))
                })
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match best {
                Some((j, d)) if d < 0.5 => {
                    free[j] = false;
                    track.push((k, j));
                    still.push(track);
                }
                _ => done.push(track),
            }
        }
        for (j, f) in free.iter().enumerate() {
            if *f {
                still.push(vec![(k, j)]);
            }
        }
        open = still;
    }
    done.extend(open);
    done
}

/// The mode of `n` nearest to the eigenvalue `near`.
fn nearest(points: &[ModePoint], near: nalgebra::Complex<f64>) -> Option<&ModePoint> {
    points
        .iter()
        .filter(|m| m.mode.frequency > 0.0)
        .min_by(|a, b| {
            (a.mode.eigenvalue - near)
                .norm()
                .total_cmp(&(b.mode.eigenvalue - near).norm())
        })
}

/// Computes the diagram: modes at every sweep value, order lines, crossings refined.
pub fn compute(c: &Campbell) -> Result<Diagram> {
    if c.count < 2 {
        bail!("a sweep needs at least 2 values, got {}", c.count);
    }
    if !(c.from > 0.0 && c.to > c.from) {
        bail!(
            "the sweep needs 0 < LO < HI, got {} to {}",
            number(c.from),
            number(c.to)
        );
    }
    if c.kind == ModelKind::FlexibleArm {
        bail!("FlexibleArm has no motor: the Campbell diagram needs RPDrive or RPSystem");
    }
    let p = modes::params_with(c.kind, &c.set)?;
    use rp_fmu::model::SupplyMode;
    if !matches!(p.supply.mode, SupplyMode::Direct | SupplyMode::Ramp) {
        bail!(
            "the Campbell diagram needs the synchronous steady state of a direct or ramp supply (supply.mode = 1 or 2), got supply.mode = {}",
            p.supply.mode as i32
        );
    }
    let pole_pairs = f64::from(p.motor.p);
    let orders = order_lines(&c.orders, p.motor.n_cog, pole_pairs, p.motor.t_cog > 0.0);
    let points = (0..c.count)
        .map(|k| {
            let f = c.from + (c.to - c.from) * k as f64 / (c.count - 1) as f64;
            Ok((f, mode_points(&at(c, f)?)))
        })
        .collect::<Result<Vec<_>>>()?;
    let mut crossings = Vec::new();
    for track in tracks(&points) {
        for pair in track.windows(2) {
            let [(k0, j0), (k1, j1)] = [pair[0], pair[1]];
            let (f0, m0) = (points[k0].0, &points[k0].1[j0]);
            let (f1, m1) = (points[k1].0, &points[k1].1[j1]);
            for order in &orders {
                let g0 = m0.mode.frequency - order.k * f0;
                let g1 = m1.mode.frequency - order.k * f1;
                if g0 == 0.0 || g0.signum() == g1.signum() {
                    continue;
                }
                crossings.push(refine(c, order, pole_pairs, (f0, m0), (f1, m1))?);
            }
        }
    }
    crossings.sort_by(|a, b| a.f_e.total_cmp(&b.f_e));
    Ok(Diagram {
        kind: c.kind,
        pole_pairs,
        points,
        orders,
        crossings,
    })
}

/// The crossing of `order` with the mode tracked from `a` to `b` (sweep values and modes on
/// either side of it), by the secant rule (regula falsi) on fresh linearizations.
fn refine(
    c: &Campbell,
    order: &Order,
    pole_pairs: f64,
    a: (f64, &ModePoint),
    b: (f64, &ModePoint),
) -> Result<Crossing> {
    let g = |f: f64, m: &ModePoint| m.mode.frequency - order.k * f;
    let (mut fa, mut ma) = (a.0, a.1.clone());
    let (mut fb, mut mb) = (b.0, b.1.clone());
    let mut best = if g(fa, &ma).abs() < g(fb, &mb).abs() {
        (fa, ma.clone())
    } else {
        (fb, mb.clone())
    };
    for _ in 0..30 {
        let (ga, gb) = (g(fa, &ma), g(fb, &mb));
        let f = fa - ga * (fb - fa) / (gb - ga);
        // Where the mode is between the two, interpolated, so the nearest is the same mode.
        let s = (f - fa) / (fb - fa);
        let near = ma.mode.eigenvalue * (1.0 - s) + mb.mode.eigenvalue * s;
        let points = mode_points(&at(c, f)?);
        let Some(m) = nearest(&points, near).cloned() else {
            break;
        };
        let gm = g(f, &m);
        best = (f, m.clone());
        if gm.abs() < 1e-9 * m.mode.frequency.max(1.0) {
            break;
        }
        if gm.signum() == ga.signum() {
            (fa, ma) = (f, m);
        } else {
            (fb, mb) = (f, m);
        }
    }
    let (f, m) = best;
    Ok(Crossing {
        f_e: f,
        speed: 60.0 * f / pole_pairs,
        order: order.clone(),
        mode: where_it_lives(&m.mode),
        frequency: m.mode.frequency,
        damping: m.mode.damping,
        tip: m.tip,
        tip_gain: m.tip_gain,
    })
}

/// The crossings as a Markdown table.
pub fn table(d: &Diagram) -> String {
    let mut s = String::from(
        "| supply f_e [Hz] | speed [r/min] | order | mode | mode frequency [Hz] | damping [-] | tip participation | tip gain [mm/(N m)] |\n|---|---|---|---|---|---|---|---|\n",
    );
    for x in &d.crossings {
        let _ = writeln!(
            s,
            "| {:.3} | {:.1} | {} | {} | {:.2} | {:.4} | {:.3} | {:.4} |",
            x.f_e,
            x.speed,
            x.order.label,
            x.mode,
            x.frequency,
            x.damping,
            x.tip,
            x.tip_gain * 1e3
        );
    }
    s
}

/// The crossings as CSV.
pub fn crossings_csv(d: &Diagram) -> String {
    let mut s = String::from(
        "\"supply.f [Hz]\",\"speed [r/min]\",\"order\",\"order label\",\"mode\",\"frequency [Hz]\",\"damping [-]\",\"tip participation [-]\",\"tip gain [m/(N m)]\"\n",
    );
    for x in &d.crossings {
        let _ = writeln!(
            s,
            "{},{},{},\"{}\",\"{}\",{},{},{},{}",
            number(x.f_e),
            number(x.speed),
            number(x.order.k),
            x.order.label,
            x.mode,
            number(x.frequency),
            number(x.damping),
            number(x.tip),
            number(x.tip_gain)
        );
    }
    s
}

/// The modes at every sweep value as CSV.
pub fn modes_csv(d: &Diagram) -> String {
    let mut s = String::from(
        "\"supply.f [Hz]\",\"speed [r/min]\",\"mode\",\"frequency [Hz]\",\"damping [-]\",\"natural [Hz]\",\"tip participation [-]\",\"tip gain [m/(N m)]\",\"mostly\"\n",
    );
    for (f, modes) in &d.points {
        for (k, m) in modes.iter().enumerate() {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},\"{}\"",
                number(*f),
                number(60.0 * f / d.pole_pairs),
                k + 1,
                number(m.mode.frequency),
                number(m.mode.damping),
                number(m.mode.natural),
                number(m.tip),
                number(m.tip_gain),
                where_it_lives(&m.mode)
            );
        }
    }
    s
}

/// The diagram: mode frequencies and order lines against the supply frequency, the
/// crossings marked; the order lines stop a little above the highest mode.
pub fn figure(d: &Diagram) -> Figure {
    let mut series = Vec::new();
    let top = d
        .points
        .iter()
        .flat_map(|(_, m)| m.iter().map(|p| p.mode.frequency))
        .fold(0.0, f64::max)
        * 1.1;
    for (k, track) in tracks(&d.points).into_iter().enumerate() {
        if track.len() < 2 {
            continue;
        }
        let mid = &d.points[track[track.len() / 2].0].1[track[track.len() / 2].1];
        let name = format!(
            "{} ({:.0} Hz)",
            where_it_lives(&mid.mode),
            mid.mode.frequency
        );
        let x = track.iter().map(|(i, _)| d.points[*i].0).collect();
        let y = track
            .iter()
            .map(|(i, j)| d.points[*i].1[*j].mode.frequency)
            .collect();
        let line = Series::new(name, x, y);
        series.push(if k < 6 { line } else { line.dashed() });
    }
    let (lo, hi) = (d.points[0].0, d.points[d.points.len() - 1].0);
    for o in &d.orders {
        let end = hi.min(top / o.k);
        if end > lo {
            series.push(
                Series::new(
                    format!("order {}: {} f_e", o.label, number(o.k)),
                    vec![lo, end],
                    vec![o.k * lo, o.k * end],
                )
                .dashed(),
            );
        }
    }
    if !d.crossings.is_empty() {
        series.push(
            Series::new(
                "predicted crossings",
                d.crossings.iter().map(|x| x.f_e).collect(),
                d.crossings.iter().map(|x| x.frequency).collect(),
            )
            .markers(),
        );
    }
    Figure {
        title: format!(
            "Campbell diagram of {}: coupled modes and ripple orders",
            d.kind.identifier()
        ),
        x_label: format!(
            "supply frequency f_e [Hz] (speed 60 f_e / {} r/min)",
            number(d.pole_pairs)
        ),
        panels: vec![Panel {
            y_label: "frequency [Hz]".into(),
            series,
        }],
    }
}

/// Computes the diagram and writes `campbell_modes.csv`, `campbell_crossings.csv` and
/// `campbell.svg` into `out`.
pub fn write(c: &Campbell, out: &Path) -> Result<(Diagram, Vec<PathBuf>)> {
    let d = compute(c)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut files = Vec::new();
    for (name, text) in [
        ("campbell_modes.csv", modes_csv(&d)),
        ("campbell_crossings.csv", crossings_csv(&d)),
        ("campbell.svg", figure(&d).to_svg()),
    ] {
        let p = out.join(name);
        std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))?;
        files.push(p);
    }
    Ok((d, files))
}
