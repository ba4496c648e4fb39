//! The classical Runge–Kutta method of order 4 with a fixed step (Kutta 1901; Hairer, Nørsett
//! & Wanner, "Solving ODEs I", section II.1): the real-time integrator of `solver.method =
//! fixed`. It has no error estimate, no step-size control and no rejected steps, so what a
//! communication step costs is known before it starts: four right-hand sides per substep, the
//! same number of substeps for every communication step of the same size.
//!
//! The substep rule ([`Rk4::substeps`]): a span H is cut into n = ceil(H / h) equal substeps
//! of H / n, never longer than the substep h (which bounds the stability), the last one ending
//! exactly on the span's end; a span that is a whole number of substeps (up to a relative 1e-9,
//! the rounding of communication points) takes exactly that many. A substep that contains one
//! of the model's time events is split there, so the event is landed on, never stepped across
//! (one more substep in that communication step). A state event inside a substep is located
//! on the substep's cubic Hermite interpolant and the integrator stops there
//! ([`Rk4::advance_watching`]).

// Index loops over several arrays at once read like the method's formulas.
#![allow(clippy::needless_range_loop)]

use super::{first_non_finite, locate_crossing, SolverError, Stats};
use crate::model::codec::{Dec, Enc};

/// Spans longer than a whole number of substeps by less than this fraction of a substep take
/// that number (communication points are sums of steps, rounded).
const WHOLE: f64 = 1e-9;

/// The classical Runge–Kutta method with the fixed substep `h`. Plain data: copying it copies
/// everything needed to continue bit-identically. Like the adaptive integrators it integrates
/// the components in its active range and holds the others.
#[derive(Clone, Debug)]
pub struct Rk4<const N: usize> {
    /// Time reached [s] and the state there.
    t: f64,
    x: [f64; N],
    /// The substep [s].
    h: f64,
    /// Most substeps one [`Rk4::advance`] may take.
    max_steps: u64,
    stats: Stats,
    lo: usize,
    hi: usize,
    /// Work space: the current stage's derivative, the weighted sum of the stages, the stage's
    /// state (whose inactive components hold x).
    k: [f64; N],
    sum: [f64; N],
    x_stage: [f64; N],
}

impl<const N: usize> Rk4<N> {
    /// An integrator with substep `h` [s] (finite and > 0) at t = 0, x = 0.
    pub fn new(h: f64) -> Self {
        Rk4 {
            t: 0.0,
            x: [0.0; N],
            h,
            max_steps: 1_000_000,
            stats: Stats::default(),
            lo: 0,
            hi: N,
            k: [0.0; N],
            sum: [0.0; N],
            x_stage: [0.0; N],
        }
    }

    /// Integrates only the components in `active` (a range within 0..N).
    ///
    /// # Panics
    /// If the range is empty or reaches past N.
    pub fn set_active(&mut self, active: std::ops::Range<usize>) {
        assert!(
            active.start < active.end && active.end <= N,
            "active range {active:?} not within 0..{N}"
        );
        self.lo = active.start;
        self.hi = active.end;
    }

    /// The components being integrated.
    pub fn active(&self) -> std::ops::Range<usize> {
        self.lo..self.hi
    }

    /// The substep [s].
    pub fn substep(&self) -> f64 {
        self.h
    }

    /// The substep [s] (the adaptive integrators' next step size, for the same callers).
    pub fn next_step_size(&self) -> f64 {
        self.h
    }

    /// Nothing to forget: the method keeps no step-size history.
    pub fn reset_step_size(&mut self) {}

    /// Most substeps one [`Rk4::advance`] may take.
    pub fn set_step_budget(&mut self, steps: u64) {
        self.max_steps = steps;
    }

    /// Counters: substeps (as accepted steps) and right-hand sides.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Time reached [s].
    pub fn time(&self) -> f64 {
        self.t
    }

    /// State at [`Rk4::time`].
    pub fn state(&self) -> &[f64; N] {
        &self.x
    }

    /// Moves to (`t` [s], `x`).
    pub fn restart(&mut self, t: f64, x: &[f64; N]) {
        self.t = t;
        self.x = *x;
        self.x_stage = *x;
    }

    /// The number of equal substeps a span of `span` [s] takes (time events aside): ceil(span
    /// / h), at least 1; a span within a relative 1e-9 of a whole number of substeps takes
    /// that number.
    pub fn substeps(&self, span: f64) -> u64 {
        let n = span / self.h;
        let whole = n.round();
        if (n - whole).abs() <= WHOLE * whole.max(1.0) {
            (whole as u64).max(1)
        } else {
            (n.ceil() as u64).max(1)
        }
    }

    /// Integrates `x' = f(t, x)` from [`Rk4::time`] to exactly `t_end` (ahead of it) in
    /// [`Rk4::substeps`] equal substeps, splitting a substep where `next_event(t)` (the first
    /// time event after t, if any) falls inside it. On error the integrator holds the last
    /// substep whose state was finite; a span that would take more substeps than the budget
    /// is refused before any is taken.
    pub fn advance<F, E>(&mut self, f: &mut F, t_end: f64, next_event: E) -> Result<(), SolverError>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
        E: Fn(f64) -> Option<f64>,
    {
        let none: Option<&mut fn(f64, &[f64; N]) -> f64> = None;
        self.advance_watching(f, t_end, next_event, none, 0.0)
            .map(|_| ())
    }

    /// [`Rk4::advance`], watching `crossing` (the least event indicator of the mode, positive
    /// while it holds): a substep that ends with it at or below zero, having started above,
    /// has the crossing located on its cubic Hermite interpolant (from the states and
    /// derivatives at both ends: two right-hand sides more, an error of the method's own
    /// order) to `rtol` of the substep, and the integrator stands there. Returns the time of
    /// that state event, or `None` when it reached `t_end`. So the fixed method steps over no
    /// switch either, and a communication step with a state event costs what its length
    /// costs, plus two right-hand sides and the substeps from the event on.
    pub fn advance_watching<F, E, Z>(
        &mut self,
        f: &mut F,
        t_end: f64,
        next_event: E,
        mut crossing: Option<&mut Z>,
        rtol: f64,
    ) -> Result<Option<f64>, SolverError>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
        E: Fn(f64) -> Option<f64>,
        Z: FnMut(f64, &[f64; N]) -> f64,
    {
        if let Some(index) = first_non_finite(&self.x) {
            return Err(SolverError::NonFinite { t: self.t, index });
        }
        let t0 = self.t;
        let span = t_end - t0;
        let n = self.substeps(span);
        if n > self.max_steps {
            return Err(SolverError::StepBudget {
                t: t0,
                steps: self.max_steps,
            });
        }
        let mut z_prev = crossing.as_mut().map(|z| z(self.t, &self.x));
        // Events closer than this to a substep's end are taken as on it.
        let near = WHOLE * span / n as f64;
        for j in 1..=n {
            let end = if j == n {
                t_end
            } else {
                t0 + span * (j as f64 / n as f64)
            };
            let mut after = self.t;
            while let Some(e) = next_event(after).filter(|e| *e < end - near) {
                if e > self.t + near {
                    if let Some(te) = self.watched_step(f, e, &mut crossing, &mut z_prev, rtol)? {
                        return Ok(Some(te));
                    }
                }
                after = e;
            }
            if let Some(te) = self.watched_step(f, end, &mut crossing, &mut z_prev, rtol)? {
                return Ok(Some(te));
            }
        }
        Ok(None)
    }

    /// One substep to `t_new`; with `crossing`, the state event inside it, located (see
    /// [`Rk4::advance_watching`]). `z_prev` is the indicator where the substep starts.
    fn watched_step<F, Z>(
        &mut self,
        f: &mut F,
        t_new: f64,
        crossing: &mut Option<&mut Z>,
        z_prev: &mut Option<f64>,
        rtol: f64,
    ) -> Result<Option<f64>, SolverError>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
        Z: FnMut(f64, &[f64; N]) -> f64,
    {
        let (Some(z), Some(z0)) = (crossing.as_mut(), *z_prev) else {
            self.step(f, t_new)?;
            return Ok(None);
        };
        let (t0, x0) = (self.t, self.x);
        self.step(f, t_new)?;
        let (t1, x1) = (self.t, self.x);
        let z1 = z(t1, &x1);
        *z_prev = Some(z1);
        if !(z0 > 0.0 && z1 <= 0.0) {
            return Ok(None);
        }
        let (mut f0, mut f1) = ([0.0; N], [0.0; N]);
        f(t0, &x0, &mut f0);
        f(t1, &x1, &mut f1);
        self.stats.rhs_evals += 2;
        let (lo, hi, h) = (self.lo, self.hi, t1 - t0);
        // The cubic through both ends with both slopes; the held components stay as they are.
        let hermite = |t: f64, x: &mut [f64; N]| {
            let s = (t - t0) / h;
            let (s2, s3) = (s * s, s * s * s);
            let (a0, b0) = (2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s);
            let (a1, b1) = (3.0 * s2 - 2.0 * s3, s3 - s2);
            for i in lo..hi {
                x[i] = a0 * x0[i] + a1 * x1[i] + h * (b0 * f0[i] + b1 * f1[i]);
            }
        };
        let mut x = x0;
        let tol_t = (rtol * h).max(4.0 * f64::EPSILON * t1.abs());
        let te = locate_crossing(
            |t| {
                hermite(t, &mut x);
                z(t, &x)
            },
            t0,
            z0,
            t1,
            z1,
            tol_t,
        );
        if te < t1 {
            hermite(te, &mut x);
            self.x = x;
            self.t = te;
        }
        Ok(Some(te))
    }

    /// One step from [`Rk4::time`] to `t_new`: k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1),
    /// k3 = f(t + h/2, x + h/2 k2), k4 = f(t + h, x + h k3), x + h/6 (k1 + 2 k2 + 2 k3 + k4).
    fn step<F>(&mut self, f: &mut F, t_new: f64) -> Result<(), SolverError>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
    {
        let (lo, hi, t) = (self.lo, self.hi, self.t);
        let h = t_new - t;
        let half = 0.5 * h;
        f(t, &self.x, &mut self.k);
        for i in lo..hi {
            self.sum[i] = self.k[i];
            self.x_stage[i] = self.x[i] + half * self.k[i];
        }
        f(t + half, &self.x_stage, &mut self.k);
        for i in lo..hi {
            self.sum[i] += 2.0 * self.k[i];
            self.x_stage[i] = self.x[i] + half * self.k[i];
        }
        f(t + half, &self.x_stage, &mut self.k);
        for i in lo..hi {
            self.sum[i] += 2.0 * self.k[i];
            self.x_stage[i] = self.x[i] + h * self.k[i];
        }
        f(t_new, &self.x_stage, &mut self.k);
        let sixth = h / 6.0;
        for i in lo..hi {
            self.x_stage[i] = self.x[i] + sixth * (self.sum[i] + self.k[i]);
        }
        self.stats.rhs_evals += 4;
        if let Some(index) = first_non_finite(&self.x_stage[lo..hi]) {
            self.x_stage = self.x;
            return Err(SolverError::NonFinite {
                t: self.t,
                index: lo + index,
            });
        }
        self.x = self.x_stage;
        self.t = t_new;
        self.stats.accepted += 1;
        Ok(())
    }

    /// Appends what carries over from one call to the next: time, state, counters, budget.
    pub fn save(&self, e: &mut Enc) {
        e.f64(self.t);
        e.f64s(&self.x);
        e.u64(self.max_steps);
        e.u64(self.stats.accepted);
        e.u64(self.stats.rhs_evals);
    }

    /// Reads what [`Rk4::save`] wrote, checking every value (substep and active range stay).
    pub fn load(&mut self, d: &mut Dec) -> Result<(), String> {
        let t = d.f64()?;
        let x: [f64; N] = d.f64s()?;
        let max_steps = d.u64()?;
        let accepted = d.u64()?;
        let rhs_evals = d.u64()?;
        if !t.is_finite() || first_non_finite(&x).is_some() {
            return Err("non-finite value in the saved integrator".to_string());
        }
        self.restart(t, &x);
        self.max_steps = max_steps;
        self.stats = Stats {
            accepted,
            rejected: 0,
            rhs_evals,
        };
        Ok(())
    }
}
