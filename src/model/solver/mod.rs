//! Explicit Runge–Kutta pairs with step-size control and dense output (Hairer, Nørsett &
//! Wanner, "Solving ODEs I", the DOPRI5 and DOP853 codes), on fixed-size arrays: no heap
//! allocation, and their whole memory is plain data that can be copied or encoded for
//! save/restore.
//!
//! Both integrators keep their own time and state ([`Dopri5::time`], [`Dopri5::state`]) and
//! move it one accepted step at a time ([`Dopri5::step`]): a step takes its natural size
//! unless that would pass a limit the caller names (a communication point it must land on, a
//! discontinuity of the right-hand side), and values inside the last step come from its
//! continuous extension ([`Dopri5::interpolate`]). [`Dopri5::advance`] lands exactly on an
//! end time, for callers that want nothing more.
//!
//! Why not a crate: the stepping API an FMU needs — natural steps with dense output, landing
//! exactly on a requested time, stopping with a reason on non-finite values or an exhausted
//! step budget, saving and restoring bit-exactly — is not offered allocation-free by the Rust
//! ODE crates seen (`ode_solvers` stores every step in a `Vec`; `diffsol` is built around its
//! own matrix and problem types). The methods fit in [`dopri5`] and [`dop853`], over the step control and
//! bookkeeping they share here.
//!
//! [`rk4`] is the third integrator, for real time: the classical Runge–Kutta method with a
//! fixed substep, whose cost per communication step is known before the step starts.

// Index loops over several arrays at once read like the method's formulas.
#![allow(clippy::needless_range_loop)]

pub mod dop853;
pub mod dopri5;
pub mod rk4;

use super::codec::{Dec, Enc};
use std::fmt;

/// Which integrator a simulation uses (the FMUs' `solver.method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Dormand–Prince 5(4), 4th-order dense output: 6 right-hand sides a step.
    Dopri5 = 1,
    /// Dormand–Prince 8(5,3), 7th-order dense output: 12 right-hand sides a step, 3 more
    /// when the step's interior is asked for.
    Dop853 = 2,
    /// The classical Runge–Kutta method of order 4 with the fixed substep `solver.h_fixed`
    /// ([`rk4`]): 4 right-hand sides a substep, no step-size control (real time).
    Fixed = 3,
}

impl Method {
    /// The method with FMI enumeration value `v`, if any.
    pub fn from_i32(v: i32) -> Option<Self> {
        match v {
            1 => Some(Self::Dopri5),
            2 => Some(Self::Dop853),
            3 => Some(Self::Fixed),
            _ => None,
        }
    }
}

/// Why the integrator stopped before the requested end time.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    /// A state or derivative became NaN or infinite.
    NonFinite {
        /// Time of the last accepted step [s].
        t: f64,
        /// Index of the first non-finite component.
        index: usize,
    },
    /// The step size fell below the resolution of the time axis.
    StepTooSmall { t: f64, h: f64 },
    /// More internal steps were needed than one call may take.
    StepBudget { t: f64, steps: u64 },
    /// State events accumulated (a Zeno sequence): `events` mode changes within the bound's
    /// window up to `t` [s].
    Zeno { t: f64, events: u64 },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::NonFinite { t, index } => {
                write!(f, "state {index} became non-finite after t = {t} s")
            }
            SolverError::StepTooSmall { t, h } => {
                write!(f, "step size {h:e} s too small at t = {t} s")
            }
            SolverError::StepBudget { t, steps } => write!(
                f,
                "step budget of {steps} internal steps exhausted at t = {t} s"
            ),
            SolverError::Zeno { t, events } => write!(
                f,
                "{events} friction or stop switches within 1 us up to t = {t} s: the events \
                 accumulate (a Zeno sequence), the run ends here"
            ),
        }
    }
}

impl std::error::Error for SolverError {}

/// Counters since the integrator was created.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evals: u64,
}

/// Error tolerance: a component's error is weighed by atol_i + rtol max(|x_i|, |x_new_i|).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance<const N: usize> {
    /// Relative tolerance [-].
    pub rtol: f64,
    /// Absolute tolerance per component, in the component's unit.
    pub atol: [f64; N],
}

impl<const N: usize> Tolerance<N> {
    /// Relative tolerance `rtol` and absolute tolerance rtol * nominal_i.
    pub fn from_nominals(rtol: f64, nominal: &[f64; N]) -> Self {
        let mut atol = [0.0; N];
        for (a, n) in atol.iter_mut().zip(nominal) {
            *a = rtol * n;
        }
        Tolerance { rtol, atol }
    }
}

/// A step-size controller's constants (Hairer's SAFE, BETA, FAC1, FAC2 and the error
/// exponent of the method's embedded order).
pub(crate) struct Control {
    pub safety: f64,
    pub beta: f64,
    /// 1/q - 0.75 beta (DOPRI5) or 1/q - 0.2 beta (DOP853), q the order of the estimate + 1.
    pub expo1: f64,
    /// The step shrinks at most by 1 / fac_min.
    pub fac_min: f64,
    /// And grows at most by fac_max.
    pub fac_max: f64,
    /// Order used by the starting-step heuristic.
    pub order: f64,
    /// A step that would pass the point the caller reads by less than this fraction of
    /// itself lands on it instead: the extra stages of the dense output cost that much of a
    /// step, more than the shortened step loses (see [`Track::plan`]).
    pub land_within: f64,
}

impl Control {
    /// The step-size divisor after an accepted step with error norm `err`, the previous
    /// accepted one having had `err_old` (Gustafsson's PI control: err^expo1 / err_old^beta).
    fn accepted(&self, err: f64, err_old: f64) -> f64 {
        let pi = if self.beta == 0.0 {
            self.power(err)
        } else {
            self.power(err) / err_old.powf(self.beta)
        };
        (pi / self.safety).clamp(1.0 / self.fac_max, 1.0 / self.fac_min)
    }

    /// The next step size after a rejected step of size `h` with error norm `err`.
    fn rejected(&self, err: f64, h: f64) -> f64 {
        if err.is_finite() {
            h / (self.power(err) / self.safety).min(1.0 / self.fac_min)
        } else {
            h * 0.1
        }
    }

    /// err^expo1; DOP853's 1/8 as three square roots, a fraction of the cost of powf.
    fn power(&self, err: f64) -> f64 {
        if self.expo1 == 0.125 {
            err.sqrt().sqrt().sqrt()
        } else {
            err.powf(self.expo1)
        }
    }
}

/// Where an integrator stands and what its controller remembers: everything but the stage
/// and dense-output vectors, shared by both methods.
#[derive(Clone, Debug)]
pub(crate) struct Track<const N: usize> {
    /// Time reached [s].
    pub t: f64,
    /// State at `t`.
    pub x: [f64; N],
    /// Start of the last accepted step [s] and its size (0 before the first step).
    pub t_old: f64,
    pub h_old: f64,
    /// Next step size to try [s]; 0 means choose one.
    pub h: f64,
    pub fac_old: f64,
    /// Largest internal step [s].
    pub h_max: f64,
    /// Most internal steps (accepted or rejected) one `advance` call may take.
    pub max_steps: u64,
    pub stats: Stats,
    /// The active components are `lo..hi`.
    pub lo: usize,
    pub hi: usize,
    /// The integrator's last stage slot holds f(t, x).
    pub first_stage: bool,
    /// The continuous extension of the last step is computed.
    pub dense_ready: bool,
}

/// One planned step: its size, its end time and whether it lands on the limit.
pub(crate) struct Plan {
    pub h: f64,
    pub t_new: f64,
    pub landing: bool,
    pub h_natural: f64,
}

impl<const N: usize> Track<N> {
    pub fn new() -> Self {
        Track {
            t: 0.0,
            x: [0.0; N],
            t_old: 0.0,
            h_old: 0.0,
            h: 0.0,
            fac_old: 1e-4,
            h_max: f64::INFINITY,
            max_steps: 1_000_000,
            stats: Stats::default(),
            lo: 0,
            hi: N,
            first_stage: false,
            dense_ready: false,
        }
    }

    pub fn set_active(&mut self, active: std::ops::Range<usize>) {
        assert!(
            active.start < active.end && active.end <= N,
            "active range {active:?} not within 0..{N}"
        );
        self.lo = active.start;
        self.hi = active.end;
    }

    pub fn restart(&mut self, t: f64, x: &[f64; N]) {
        self.t = t;
        self.x = *x;
        self.first_stage = false;
        self.dense_ready = false;
    }

    /// Counts one try against `steps` and plans a step toward `limit`: the natural size, or
    /// the rest up to the limit when that is at most 1 % longer (rather than leave a sliver).
    /// `point` is a time the caller will read the state at (a communication point; infinite
    /// for none): a step that would pass it by less than `land_within` of its size lands on
    /// it, so that the state there is the step's own, not its dense output's. With the limit
    /// at infinity and `land_within` 0 the steps are the controller's alone.
    pub fn plan(
        &self,
        limit: f64,
        point: f64,
        land_within: f64,
        steps: &mut u64,
    ) -> Result<Plan, SolverError> {
        if *steps >= self.max_steps {
            return Err(SolverError::StepBudget {
                t: self.t,
                steps: *steps,
            });
        }
        *steps += 1;
        let h_natural = self.h.min(self.h_max);
        let to_point = point - self.t;
        let limit = if point < limit
            && to_point <= h_natural * 1.01
            && to_point >= h_natural * (1.0 - land_within)
        {
            point
        } else {
            limit
        };
        let remaining = limit - self.t;
        let landing = h_natural * 1.01 >= remaining;
        let h = if landing { remaining } else { h_natural };
        if h <= f64::EPSILON * self.t.abs().max(1e-3) {
            return Err(SolverError::StepTooSmall { t: self.t, h });
        }
        // A landing step ends on the limit itself, not on t + (limit - t) rounded.
        let t_new = if landing { limit } else { self.t + h };
        Ok(Plan {
            h,
            t_new,
            landing,
            h_natural,
        })
    }

    /// Takes over an accepted step: `x_new` at `p.t_new`, error norm `err`; `rejected` says
    /// whether a try of this step was rejected (then the step may not grow).
    pub fn accept(&mut self, ctrl: &Control, p: &Plan, x_new: &[f64; N], err: f64, rejected: bool) {
        let err_old = self.fac_old;
        self.fac_old = err.max(1e-4);
        self.stats.accepted += 1;
        self.t_old = self.t;
        self.h_old = p.h;
        self.t = p.t_new;
        // A whole-array copy (the inactive components of x_new are x's): a fixed-size move,
        // cheaper than copying a range of run-time length.
        self.x = *x_new;
        self.first_stage = true;
        self.dense_ready = false;
        // A step cut short to land on the limit says little about the natural step size (and
        // then the controller's powers need not be computed at all).
        if !p.landing || p.h >= p.h_natural {
            self.h = p.h / ctrl.accepted(err, err_old);
        }
        if rejected {
            self.h = self.h.min(p.h);
        }
    }

    pub fn reject(&mut self, ctrl: &Control, p: &Plan, err: f64) {
        self.stats.rejected += 1;
        self.h = ctrl.rejected(err, p.h);
    }

    /// Checks the first stage `k0` = f(t, x) and x itself.
    pub fn check_start(&self, k0: &[f64; N]) -> Result<(), SolverError> {
        if let Some(index) = first_non_finite(&self.x) {
            return Err(SolverError::NonFinite { t: self.t, index });
        }
        self.check_active(k0)
    }

    /// Fails if an active component of `v` is not finite.
    pub fn check_active(&self, v: &[f64; N]) -> Result<(), SolverError> {
        match first_non_finite(&v[self.lo..self.hi]) {
            None => Ok(()),
            Some(index) => Err(SolverError::NonFinite {
                t: self.t,
                index: self.lo + index,
            }),
        }
    }

    /// The fraction of the last step at which time `t` lies.
    pub fn theta(&self, t: f64) -> f64 {
        (t - self.t_old) / self.h_old
    }

    pub fn save(&self, e: &mut Enc) {
        e.f64(self.t);
        e.f64s(&self.x);
        e.f64s(&[self.t_old, self.h_old, self.h, self.fac_old, self.h_max]);
        e.u64(self.max_steps);
        e.u64(self.stats.accepted);
        e.u64(self.stats.rejected);
        e.u64(self.stats.rhs_evals);
        e.u8(u8::from(self.first_stage));
        e.u8(u8::from(self.dense_ready));
    }

    pub fn load(&mut self, d: &mut Dec) -> Result<(), String> {
        let t = d.f64()?;
        let x: [f64; N] = d.f64s()?;
        let [t_old, h_old, h, fac_old, h_max] = d.f64s()?;
        let max_steps = d.u64()?;
        let stats = Stats {
            accepted: d.u64()?,
            rejected: d.u64()?,
            rhs_evals: d.u64()?,
        };
        let flag = |v: u8| match v {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(format!("bad integrator flag {v}")),
        };
        let first_stage = flag(d.u8()?)?;
        let dense_ready = flag(d.u8()?)?;
        let finite = x
            .iter()
            .chain(&[t, t_old, h_old, h, fac_old])
            .all(|v| v.is_finite());
        if !finite {
            return Err("non-finite value in the saved integrator".to_string());
        }
        if h < 0.0 || h_old < 0.0 || h_max.is_nan() || h_max <= 0.0 || fac_old <= 0.0 {
            return Err("integrator settings out of range in the saved state".to_string());
        }
        if dense_ready && !(h_old > 0.0 && t_old < t) {
            return Err("dense output without a step in the saved state".to_string());
        }
        *self = Track {
            t,
            x,
            t_old,
            h_old,
            h,
            fac_old,
            h_max,
            max_steps,
            stats,
            lo: self.lo,
            hi: self.hi,
            first_stage,
            dense_ready,
        };
        Ok(())
    }
}

/// Writes `v` to `e` ([`load_vectors`] reads it back).
pub(crate) fn save_vectors<const N: usize>(e: &mut Enc, v: &[[f64; N]]) {
    for row in v {
        e.f64s(row);
    }
}

/// `valid`: the vectors are in use (a first stage or a dense output marked ready), so they must
/// be finite; unused ones may hold what a failed step left and are read back as they were.
pub(crate) fn load_vectors<const N: usize>(
    d: &mut Dec,
    v: &mut [[f64; N]],
    valid: bool,
) -> Result<(), String> {
    for row in v.iter_mut() {
        *row = d.f64s()?;
        if valid && row.iter().any(|x| !x.is_finite()) {
            return Err("non-finite stage in the saved integrator".to_string());
        }
    }
    Ok(())
}

/// Starting step from the size of x, x' and x'' (Hairer's HINIT) for a method of order
/// `order`; `k0` = f(t, x); `scratch` and `k1` are work space. Returns h and counts one rhs.
#[allow(clippy::too_many_arguments)]
pub(crate) fn initial_step<const N: usize, F>(
    f: &mut F,
    track: &mut Track<N>,
    k0: &[f64; N],
    k1: &mut [f64; N],
    scratch: &mut [f64; N],
    tol: &Tolerance<N>,
    order: f64,
) -> f64
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]),
{
    let (lo, hi, t) = (track.lo, track.hi, track.t);
    let x = &track.x;
    let scaled_norm = |v: &[f64; N]| {
        let mut s = 0.0;
        for i in lo..hi {
            let r = v[i] / (tol.atol[i] + tol.rtol * x[i].abs());
            s += r * r;
        }
        (s / (hi - lo) as f64).sqrt()
    };
    let d0 = scaled_norm(x);
    let d1 = scaled_norm(k0);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    *scratch = *x;
    for i in lo..hi {
        scratch[i] = x[i] + h0 * k0[i];
    }
    f(t + h0, scratch, k1);
    let mut diff = [0.0; N];
    for i in lo..hi {
        diff[i] = (k1[i] - k0[i]) / h0;
    }
    let d2 = scaled_norm(&diff);
    track.stats.rhs_evals += 1;
    let d = d1.max(d2);
    let h1 = if d <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d).powf(1.0 / order)
    };
    (100.0 * h0).min(h1).min(track.h_max)
}

/// Index of the first NaN or infinity in `v`. The common case, none, is decided without a
/// branch per component.
pub(crate) fn first_non_finite(v: &[f64]) -> Option<usize> {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    let any = v.iter().fold(0u64, |acc, x| {
        acc | u64::from(x.to_bits() & EXPONENT == EXPONENT)
    });
    if any == 0 {
        None
    } else {
        v.iter().position(|x| !x.is_finite())
    }
}

/// `first + h * sum_j a_j k[j]` over the active components, written into `out`; `k` holds
/// the stage vectors cut to the active range. The terms are listed (no zero coefficient is
/// multiplied), so each stage costs what the method's table says.
macro_rules! combine {
    ($out:expr, $x:expr, $h:expr, $k:expr, $n:expr;
     $j0:literal * $a0:expr $(, $j:literal * $a:expr)* $(,)?) => {{
        let k = $k;
        let x = $x;
        let out = $out;
        for i in 0..$n {
            out[i] = x[i] + $h * ($a0 * k[$j0][i] $(+ $a * k[$j][i])*);
        }
    }};
}
pub(crate) use combine;

/// The methods both Runge–Kutta pairs share, written once: everything but the stages, the
/// error norm and the continuous extension. `$ty` is the integrator's type (with fields
/// `track`, `k` (`$stages` stage vectors, slot `$last` holding f at the end of an accepted
/// step), `x_stage`, `x_new` and `dense` (`$dense` vectors)), `$control` its step-size
/// controller; it implements `stages(f, h, t_new)` (the stages from `k[0]`, the solution in
/// `x_new`, f there in `k[$last]`) and `error_norm(h, tol)`.
macro_rules! shared_methods {
    ($ty:ident, stages: $stages:literal, dense: $dense:literal, last: $last:expr, control: $control:expr) => {
        impl<const N: usize> Default for $ty<N> {
            fn default() -> Self {
                Self::new()
            }
        }

        impl<const N: usize> $ty<N> {
            /// An integrator with no step history, at t = 0, x = 0.
            pub fn new() -> Self {
                $ty {
                    track: Track::new(),
                    k: [[0.0; N]; $stages],
                    x_stage: [0.0; N],
                    x_new: [0.0; N],
                    dense: [[0.0; N]; $dense],
                }
            }

            /// Integrates only the components in `active` (a range within 0..N) from now on; the others
            /// keep their values and their derivatives are not looked at.
            ///
            /// # Panics
            /// If the range is empty or reaches past N.
            pub fn set_active(&mut self, active: std::ops::Range<usize>) {
                self.track.set_active(active);
            }

            /// The components being integrated.
            pub fn active(&self) -> std::ops::Range<usize> {
                self.track.lo..self.track.hi
            }

            /// Forgets the step-size history (after a discontinuity of the state).
            pub fn reset_step_size(&mut self) {
                self.track.h = 0.0;
                self.track.fac_old = 1e-4;
            }

            /// The step size the next step will try [s] (0 before the first step).
            pub fn next_step_size(&self) -> f64 {
                self.track.h
            }

            /// Largest internal step [s].
            pub fn set_max_step(&mut self, h_max: f64) {
                self.track.h_max = h_max;
            }

            /// Most internal steps (accepted or rejected) one [`Self::advance`] may take.
            pub fn set_step_budget(&mut self, steps: u64) {
                self.track.max_steps = steps;
            }

            /// Most internal steps one call may take.
            pub fn step_budget(&self) -> u64 {
                self.track.max_steps
            }

            /// Counters.
            pub fn stats(&self) -> Stats {
                self.track.stats
            }

            /// Time reached [s].
            pub fn time(&self) -> f64 {
                self.track.t
            }

            /// State at [`Self::time`].
            pub fn state(&self) -> &[f64; N] {
                &self.track.x
            }

            /// Moves to (`t` [s], `x`), keeping the step-size memory: the next step evaluates f there
            /// afresh (the inputs or the state may have changed).
            pub fn restart(&mut self, t: f64, x: &[f64; N]) {
                self.track.restart(t, x);
                self.hold_inactive();
            }

            /// Components outside the active range keep their values in every stage: set once here,
            /// since the steps write only the active ones.
            fn hold_inactive(&mut self) {
                self.x_stage = self.track.x;
                self.x_new = self.track.x;
            }

            /// Makes the next step evaluate f(t, x) afresh (the right-hand side may jump at t).
            pub fn forget_first_stage(&mut self) {
                self.track.first_stage = false;
            }

            /// Takes one accepted step from [`Self::time`] of the controller's size, or shorter to
            /// land exactly on `limit` [s] (which must lie ahead) or, when that is cheaper than
            /// its dense output, on `point` [s], where the caller will read the state
            /// (infinite: none; see `Track::plan`); rejected tries are repeated. Every try
            /// counts against `steps`, which may not pass the step budget. On error the
            /// integrator stays where it was.
            pub fn step<F>(
                &mut self,
                f: &mut F,
                limit: f64,
                point: f64,
                tol: &Tolerance<N>,
                steps: &mut u64,
            ) -> Result<(), SolverError>
            where
                F: FnMut(f64, &[f64; N], &mut [f64; N]),
            {
                if !self.track.first_stage {
                    f(self.track.t, &self.track.x, &mut self.k[$last]);
                    self.track.stats.rhs_evals += 1;
                    self.track.check_start(&self.k[$last])?;
                    self.track.first_stage = true;
                }
                self.k[0] = self.k[$last];
                // Every try overwrites the slot; an accepted step refills it.
                self.track.first_stage = false;
                if self.track.h <= 0.0 {
                    let (k0, rest) = self.k.split_first_mut().expect("the first stage and more");
                    self.track.h = initial_step(
                        f,
                        &mut self.track,
                        k0,
                        &mut rest[0],
                        &mut self.x_stage,
                        tol,
                        $control.order,
                    );
                }
                let mut rejected = false;
                loop {
                    let p = self.track.plan(limit, point, $control.land_within, steps)?;
                    self.stages(f, p.h, p.t_new);
                    let err = self.error_norm(p.h, tol);
                    if err <= 1.0 {
                        self.track.check_active(&self.x_new)?;
                        self.dense[0] = self.track.x;
                        self.track.accept(&$control, &p, &self.x_new, err, rejected);
                        return Ok(());
                    }
                    self.track.reject(&$control, &p, err);
                    rejected = true;
                }
            }

            /// Moves the integrator back to `t` [s] inside its last step, whose dense output
            /// must be prepared: the state there is the step's continuous extension (its own
            /// state if `t` is the step's end). Where a crossing was located, so that the next
            /// step starts there; the step-size memory stays, the next step evaluates f afresh
            /// (the right-hand side changes there).
            pub fn truncate(&mut self, t: f64) {
                if t != self.track.t {
                    let mut x = self.track.x;
                    self.interpolate(t, &mut x);
                    self.track.t = t;
                    self.track.x = x;
                }
                self.track.first_stage = false;
                self.track.dense_ready = false;
                self.hold_inactive();
            }

            /// The start of the last accepted step [s].
            pub fn step_start(&self) -> f64 {
                self.track.t_old
            }

            /// Whether [`Self::interpolate`] can give the state at `t` [s]: inside the last step,
            /// with its dense output prepared.
            pub fn covers(&self, t: f64) -> bool {
                self.track.dense_ready && self.track.t_old <= t && t <= self.track.t
            }

            /// Integrates `x' = f(t, x)` from `*t` to exactly `t_end`, updating `t` and `x` step by step.
            /// On error, `t` and `x` hold the last accepted step.
            pub fn advance<F>(
                &mut self,
                mut f: F,
                t: &mut f64,
                x: &mut [f64; N],
                t_end: f64,
                tol: &Tolerance<N>,
            ) -> Result<(), SolverError>
            where
                F: FnMut(f64, &[f64; N], &mut [f64; N]),
            {
                self.restart(*t, x);
                let mut steps = 0;
                let mut result = first_non_finite(x)
                    .map_or(Ok(()), |index| Err(SolverError::NonFinite { t: *t, index }));
                while result.is_ok() && self.track.t < t_end {
                    result = self.step(&mut f, t_end, f64::INFINITY, tol, &mut steps);
                }
                *t = self.track.t;
                *x = self.track.x;
                result
            }

            /// One step of size `h` from (`t`, `x`) without error control (for convergence tests); its
            /// dense output can be asked for afterwards.
            pub fn fixed_step<F>(&mut self, mut f: F, t: f64, x: &mut [f64; N], h: f64)
            where
                F: FnMut(f64, &[f64; N], &mut [f64; N]),
            {
                self.track.restart(t, x);
                self.x_stage = *x;
                self.x_new = *x;
                f(t, x, &mut self.k[0]);
                self.stages(&mut f, h, t + h);
                // Taken over like an accepted step, so that its dense output can be asked for.
                self.dense[0] = *x;
                self.track.t_old = t;
                self.track.h_old = h;
                self.track.t = t + h;
                self.track.x = self.x_new;
                *x = self.x_new;
            }

            /// Appends everything that carries over from one step to the next (see
            /// [`Self::load`]): position, controller, counters, the first stage and the last step's
            /// continuous extension.
            pub fn save(&self, e: &mut Enc) {
                self.track.save(e);
                e.f64s(&self.k[$last]);
                save_vectors(e, &self.dense);
            }

            /// Reads what [`Self::save`] wrote, checking every value (the active range stays).
            pub fn load(&mut self, d: &mut Dec) -> Result<(), String> {
                self.track.load(d)?;
                self.hold_inactive();
                let (first, dense) = (self.track.first_stage, self.track.dense_ready);
                load_vectors(d, std::slice::from_mut(&mut self.k[$last]), first)?;
                load_vectors(d, &mut self.dense, dense)
            }
        }
    };
}
pub(crate) use shared_methods;

/// The time in [`a`, `b`] where `g` crosses from positive to zero or below, to within `tol`
/// [s], by the Illinois variant of regula falsi (a bracketing method: superlinear, and never
/// leaves the bracket); `ga` = g(a) > 0 and `gb` = g(b) <= 0. Returns the right end of the
/// final bracket, where g <= 0: the crossing has happened there.
pub fn locate_crossing(
    mut g: impl FnMut(f64) -> f64,
    mut a: f64,
    mut ga: f64,
    mut b: f64,
    mut gb: f64,
    tol: f64,
) -> f64 {
    debug_assert!(ga > 0.0 && gb <= 0.0 && a < b);
    // Which end was kept last: the Illinois method halves the kept end's value when the same
    // end is kept twice, which stops regula falsi from creeping on one side.
    let mut side = 0i8;
    for _ in 0..200 {
        if b - a <= tol {
            break;
        }
        let mut t = b - gb * (b - a) / (gb - ga);
        // Never at an end (rounding), and bisection if the secant leaves the bracket.
        if !(t > a && t < b) {
            t = 0.5 * (a + b);
        }
        if t <= a || t >= b {
            break;
        }
        let gt = g(t);
        if gt > 0.0 {
            (a, ga) = (t, gt);
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            (b, gb) = (t, gt);
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
    }
    b
}

#[cfg(test)]
mod crossing_tests {
    use super::locate_crossing;

    #[test]
    fn finds_the_crossing_to_the_tolerance() {
        let root = 0.3_f64.sqrt();
        let mut evals = 0;
        let t = locate_crossing(
            |t| {
                evals += 1;
                0.3 - t * t
            },
            0.0,
            0.3,
            1.0,
            -0.7,
            1e-12,
        );
        assert!(t >= root && t - root < 1e-12, "{t} vs {root}");
        assert!(evals < 20, "{evals} evaluations");
        // A kink (the stop's contact function is continuous, not smooth).
        let t = locate_crossing(
            |t| {
                if t < 0.7 {
                    1.0 - t / 0.7
                } else {
                    -(t - 0.7) * 50.0
                }
            },
            0.0,
            1.0,
            1.0,
            -15.0,
            1e-12,
        );
        assert!((t - 0.7).abs() < 1e-12, "{t}");
    }
}
