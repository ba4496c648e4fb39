//! The servo's position command: point-to-point moves in closed form (trapezoidal and
//! jerk-limited S-curve speed profiles) and input shapers (ZV, ZVD) as sums of delayed,
//! weighted copies of the move.
//!
//! A move is a list of segments of constant jerk (the trapezoid's have zero jerk and a set
//! acceleration), each with its position, speed and acceleration at its start, so evaluating
//! it is one cubic. Its boundaries, shifted by each shaper impulse, are the model's time events.

use super::params::{MoveProfile, Servo, ShaperKind};
use std::f64::consts::PI;

/// Most segments of a move: seven of the S-curve plus the hold at the end.
const MAX_SEGMENTS: usize = 8;

/// Most impulses of a shaper (ZVD).
pub const MAX_IMPULSES: usize = 3;

/// A piece of constant jerk.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Segment {
    /// Start, from the move's start [s].
    t0: f64,
    /// Position [m], speed [m/s] and acceleration [m/s^2] at `t0`.
    p0: f64,
    v0: f64,
    a0: f64,
    /// Jerk [m/s^3].
    j: f64,
}

/// A point-to-point move from 0 to `distance`: its segments in time order, the last one the
/// hold at the target.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Move {
    n: usize,
    seg: [Segment; MAX_SEGMENTS],
}

impl Move {
    /// Builds a move from (duration [s], acceleration set at its start or None to keep it,
    /// jerk [m/s^3]) pieces, integrating the state across them; ends holding `distance`.
    fn from_pieces(pieces: &[(f64, Option<f64>, f64)], distance: f64) -> Move {
        let mut m = Move::default();
        let (mut t, mut p, mut v, mut a) = (0.0, 0.0, 0.0, 0.0);
        for &(dt, a_set, j) in pieces {
            if dt <= 0.0 {
                continue;
            }
            if let Some(a_new) = a_set {
                a = a_new;
            }
            m.seg[m.n] = Segment {
                t0: t,
                p0: p,
                v0: v,
                a0: a,
                j,
            };
            m.n += 1;
            p += v * dt + a * dt * dt / 2.0 + j * dt * dt * dt / 6.0;
            v += a * dt + j * dt * dt / 2.0;
            a += j * dt;
            t += dt;
        }
        // The hold: exactly at the target, at rest (the sums above carry rounding).
        m.seg[m.n] = Segment {
            t0: t,
            p0: distance,
            ..Segment::default()
        };
        m.n += 1;
        m
    }

    /// Trapezoidal speed profile over `distance` [m] with speed `v` [m/s] and acceleration
    /// `a` [m/s^2]; a triangle when the distance is too short to reach `v`.
    pub fn trapezoid(distance: f64, v: f64, a: f64) -> Move {
        let (d, s) = (distance.abs(), distance.signum());
        let v = v.min((d * a).sqrt());
        let t_a = v / a;
        let t_v = if v > 0.0 { (d - v * t_a) / v } else { 0.0 };
        Move::from_pieces(
            &[
                (t_a, Some(s * a), 0.0),
                (t_v, Some(0.0), 0.0),
                (t_a, Some(-s * a), 0.0),
            ],
            distance,
        )
    }

    /// Jerk-limited (S-curve) profile over `distance` [m] with speed `v` [m/s], acceleration
    /// `a` [m/s^2] and jerk `j` [m/s^3], limits lowered where the distance is too short
    /// (seven segments: jerk +j, 0, -j, cruise, -j, 0, +j).
    pub fn s_curve(distance: f64, v: f64, a: f64, j: f64) -> Move {
        let (d, s) = (distance.abs(), distance.signum());
        // Accelerating from rest to v takes t_acc and covers v t_acc / 2 (symmetric).
        let t_acc = |v: f64| {
            if v * j >= a * a {
                v / a + a / j
            } else {
                2.0 * (v / j).sqrt()
            }
        };
        let v = if v * t_acc(v) <= d {
            v
        } else {
            // The largest speed whose acceleration and deceleration cover d: with a phase of
            // constant acceleration v^2 / a + v a / j = d, else 2 v sqrt(v / j) = d.
            let with_const = (-a * a / j + (a.powi(4) / (j * j) + 4.0 * a * d).sqrt()) / 2.0;
            if with_const * j >= a * a {
                with_const
            } else {
                (d * j.sqrt() / 2.0).powf(2.0 / 3.0)
            }
        };
        // Jerk phase, then constant acceleration (none when a is not reached).
        let (t_j, t_a) = if v * j >= a * a {
            (a / j, v / a - a / j)
        } else {
            ((v / j).sqrt(), 0.0)
        };
        let t_v = if v > 0.0 { (d - v * t_acc(v)) / v } else { 0.0 };
        let sj = s * j;
        Move::from_pieces(
            &[
                (t_j, Some(0.0), sj),
                (t_a, None, 0.0),
                (t_j, None, -sj),
                (t_v, Some(0.0), 0.0),
                (t_j, None, -sj),
                (t_a, None, 0.0),
                (t_j, None, sj),
            ],
            distance,
        )
    }

    /// Duration [s] (the start of the hold).
    pub fn duration(&self) -> f64 {
        self.seg[self.n - 1].t0
    }

    /// Position [m] and speed [m/s] at `tau` [s] after the start (0 before it).
    pub fn at(&self, tau: f64) -> (f64, f64) {
        if tau <= 0.0 {
            return (0.0, 0.0);
        }
        let mut s = &self.seg[0];
        for seg in &self.seg[1..self.n] {
            if seg.t0 <= tau {
                s = seg;
            } else {
                break;
            }
        }
        let dt = tau - s.t0;
        (
            s.p0 + dt * (s.v0 + dt * (s.a0 / 2.0 + dt * s.j / 6.0)),
            s.v0 + dt * (s.a0 + dt * s.j / 2.0),
        )
    }

    /// Segment boundaries from the start [s], the start and the end included.
    fn boundaries(&self) -> impl Iterator<Item = f64> + '_ {
        self.seg[..self.n].iter().map(|s| s.t0)
    }
}

/// Impulses of an input shaper: delays [s] and weights [-] (summing to 1).
#[derive(Clone, Debug, PartialEq)]
pub struct Shaper {
    /// Number of impulses.
    pub n: usize,
    /// Delays [s].
    pub delay: [f64; MAX_IMPULSES],
    /// Weights [-].
    pub weight: [f64; MAX_IMPULSES],
}

impl Shaper {
    /// The shaper of `kind` for a mode of natural frequency `f_n` [Hz] and damping `zeta` [-]:
    /// with K = exp(-zeta pi / sqrt(1 - zeta^2)) and the damped half period
    /// t_2 = pi / (w_n sqrt(1 - zeta^2)), ZV puts 1 / (1 + K) at 0 and K / (1 + K) at t_2;
    /// ZVD puts 1, 2K, K^2 over (1 + K)^2 at 0, t_2, 2 t_2 (physics.md).
    pub fn new(kind: ShaperKind, f_n: f64, zeta: f64) -> Shaper {
        let root = (1.0 - zeta * zeta).sqrt();
        let k = (-zeta * PI / root).exp();
        let t2 = PI / (2.0 * PI * f_n * root);
        match kind {
            ShaperKind::None => Shaper {
                n: 1,
                delay: [0.0; MAX_IMPULSES],
                weight: [1.0, 0.0, 0.0],
            },
            ShaperKind::Zv => Shaper {
                n: 2,
                delay: [0.0, t2, 0.0],
                weight: [1.0 / (1.0 + k), k / (1.0 + k), 0.0],
            },
            ShaperKind::Zvd => {
                let s = (1.0 + k) * (1.0 + k);
                Shaper {
                    n: 3,
                    delay: [0.0, t2, 2.0 * t2],
                    weight: [1.0 / s, 2.0 * k / s, k * k / s],
                }
            }
        }
    }
}

/// The mode a shaper is tuned to: natural frequency [Hz] and damping ratio [-].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShaperMode {
    /// Undamped natural frequency [Hz].
    pub f_n: f64,
    /// Damping ratio [-].
    pub zeta: f64,
}

/// The whole built-in command: the move, its shaper, where and when it starts.
#[derive(Clone, Debug, PartialEq)]
pub struct Command {
    /// Position the move starts from [m].
    pub x0: f64,
    /// Start time [s].
    pub t_start: f64,
    /// The unshaped move (None: the command is the input `servo.x_ref`).
    pub motion: Option<Move>,
    /// The shaper.
    pub shaper: Shaper,
    /// Natural frequency the shaper is tuned to [Hz].
    pub shaper_frequency: f64,
    /// Damping ratio the shaper is tuned to [-].
    pub shaper_zeta: f64,
}

impl Command {
    /// The command of the servo parameters `s`, starting at `x0` [m], its shaper tuned to
    /// `mode` (the caller decides which mode that is, see [`super::tuning`]).
    pub fn new(s: &Servo, mode: ShaperMode, x0: f64) -> Command {
        let motion = match s.profile {
            MoveProfile::External => None,
            MoveProfile::Trapezoid => Some(Move::trapezoid(s.distance, s.v_max, s.a_max)),
            MoveProfile::SCurve => Some(Move::s_curve(s.distance, s.v_max, s.a_max, s.j_max)),
        };
        Command {
            x0,
            t_start: s.t_start,
            motion,
            shaper: Shaper::new(s.shaper, mode.f_n, mode.zeta),
            shaper_frequency: mode.f_n,
            shaper_zeta: mode.zeta,
        }
    }

    /// Shaped position [m] and speed [m/s] command at `t` [s] (None for the external command).
    pub fn at(&self, t: f64) -> Option<(f64, f64)> {
        let m = self.motion.as_ref()?;
        let (mut x, mut v) = (self.x0, 0.0);
        let sh = &self.shaper;
        for k in 0..sh.n {
            let (xk, vk) = m.at(t - self.t_start - sh.delay[k]);
            x += sh.weight[k] * xk;
            v += sh.weight[k] * vk;
        }
        Some((x, v))
    }

    /// Time the shaped move ends [s] (the last impulse's copy reaches the target).
    pub fn end(&self) -> Option<f64> {
        let m = self.motion.as_ref()?;
        Some(self.t_start + self.shaper.delay[self.shaper.n - 1] + m.duration())
    }

    /// The first time after `t` [s] where the command's acceleration or jerk jumps: a segment
    /// boundary of one of the shaped copies (a time event in model exchange).
    pub fn next_event_after(&self, t: f64) -> Option<f64> {
        let m = self.motion.as_ref()?;
        let sh = &self.shaper;
        // Events closer than this to t count as reached (the importer lands on them up to
        // rounding).
        let after = t + 1e-12 * t.abs().max(1.0);
        (0..sh.n)
            .flat_map(|k| m.boundaries().map(move |b| self.t_start + sh.delay[k] + b))
            .filter(|e| *e > after)
            .min_by(f64::total_cmp)
    }
}
