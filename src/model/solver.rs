//! Dormand–Prince 5(4) with PI step-size control (Hairer, Nørsett & Wanner, "Solving ODEs I",
//! the DOPRI5 code), on fixed-size arrays: no heap allocation, and its whole state is plain data
//! that can be copied for save/restore.
//!
//! Why not a crate: the stepping API an FMU needs — advance to exactly t_end, keep the step-size
//! controller between calls, stop with a reason on non-finite values or an exhausted step budget,
//! save and restore bit-exactly — is not offered allocation-free by the Rust ODE crates seen
//! (`ode_solvers` stores every step in a `Vec`; `diffsol` is built around its own matrix and
//! problem types). The method fits in this file.

// Index loops over several arrays at once read like the method's formulas.
#![allow(clippy::needless_range_loop)]

use std::fmt;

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
        }
    }
}

impl std::error::Error for SolverError {}

/// Counters since the integrator was created or reset.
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

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

// Step-size controller constants of DOPRI5 (PI control with beta = 0.04).
const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const EXPO1: f64 = 0.2 - BETA * 0.75;
const FAC_MIN: f64 = 0.2; // the step shrinks at most 5 x
const FAC_MAX: f64 = 10.0; // and grows at most 10 x

/// The integrator's memory between calls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Memory {
    /// Next step size to try [s].
    pub h: f64,
    /// Previous error norm of the PI controller.
    pub fac_old: f64,
    /// Largest internal step [s].
    pub h_max: f64,
    /// Step budget per call.
    pub max_steps: u64,
    /// Counters.
    pub stats: Stats,
}

/// The integrator: step-size memory, stage storage and counters. Copying it copies everything
/// needed to continue bit-identically.
///
/// It integrates the components in its active range (all `N` unless [`Dopri5::set_active`]
/// narrowed it) and holds the others constant: a model whose state array has room for more
/// states than it uses pays only for those it uses, in the stage arithmetic and in the error
/// norm (an RMS over the active components).
#[derive(Clone, Debug)]
pub struct Dopri5<const N: usize> {
    /// Next step size to try [s]; 0 means choose one.
    h: f64,
    fac_old: f64,
    /// Largest internal step [s].
    pub h_max: f64,
    /// Most internal steps (accepted or rejected) one `advance` call may take.
    pub max_steps: u64,
    /// Counters.
    pub stats: Stats,
    /// The active components are `lo..hi`.
    lo: usize,
    hi: usize,
    k: [[f64; N]; 7],
    x_stage: [f64; N],
    x_new: [f64; N],
}

impl<const N: usize> Default for Dopri5<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Dopri5<N> {
    /// An integrator with no step history.
    pub fn new() -> Self {
        Dopri5 {
            h: 0.0,
            fac_old: 1e-4,
            h_max: f64::INFINITY,
            max_steps: 1_000_000,
            stats: Stats::default(),
            lo: 0,
            hi: N,
            k: [[0.0; N]; 7],
            x_stage: [0.0; N],
            x_new: [0.0; N],
        }
    }

    /// Integrates only the components in `active` (a range within 0..N) from now on; the others
    /// keep their values and their derivatives are not looked at.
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

    /// Forgets the step-size history (after a discontinuity of the state).
    pub fn reset_step_size(&mut self) {
        self.h = 0.0;
        self.fac_old = 1e-4;
    }

    /// The step size the next step will try [s] (0 before the first step).
    pub fn next_step_size(&self) -> f64 {
        self.h
    }

    /// What carries over from one `advance` call to the next (the stage storage does not):
    /// saving and restoring this continues bit-identically.
    pub fn memory(&self) -> Memory {
        Memory {
            h: self.h,
            fac_old: self.fac_old,
            h_max: self.h_max,
            max_steps: self.max_steps,
            stats: self.stats,
        }
    }

    /// Restores what [`Dopri5::memory`] saved.
    pub fn set_memory(&mut self, m: &Memory) {
        self.h = m.h;
        self.fac_old = m.fac_old;
        self.h_max = m.h_max;
        self.max_steps = m.max_steps;
        self.stats = m.stats;
    }

    /// Integrates `x' = f(t, x)` from `*t` to exactly `t_end`, updating `t` and `x` step by step.
    /// On error, `t` and `x` hold the last accepted step.
    pub fn advance<F>(
        &mut self,
        f: F,
        t: &mut f64,
        x: &mut [f64; N],
        t_end: f64,
        tol: &Tolerance<N>,
    ) -> Result<(), SolverError>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
    {
        self.advance_with(f, t, x, t_end, tol, false)
    }

    /// [`Dopri5::advance`], taking the first stage over from the previous call when
    /// `reuse_first_stage` is set (first same as last, across calls). The caller promises that
    /// the previous call returned `Ok` after integrating to the `t` and `x` passed now, and that
    /// `f` is the same function as then (same inputs, same parameters): the last stage of that
    /// call, f(t, x), is then exactly the first stage of this one.
    pub fn advance_with<F>(
        &mut self,
        mut f: F,
        t: &mut f64,
        x: &mut [f64; N],
        t_end: f64,
        tol: &Tolerance<N>,
        reuse_first_stage: bool,
    ) -> Result<(), SolverError>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
    {
        let (lo, hi) = (self.lo, self.hi);
        if let Some(index) = first_non_finite(x) {
            return Err(SolverError::NonFinite { t: *t, index });
        }
        if t_end <= *t {
            return Ok(());
        }
        // Components outside the active range keep their values in every stage.
        self.x_stage = *x;
        self.x_new = *x;
        if !reuse_first_stage {
            // The inputs or parameters may have changed since the last call, so the first
            // stage cannot be taken over from the previous step.
            f(*t, x, &mut self.k[0]);
            self.stats.rhs_evals += 1;
        }
        if let Some(index) = first_non_finite(&self.k[0][lo..hi]) {
            return Err(SolverError::NonFinite {
                t: *t,
                index: lo + index,
            });
        }
        if self.h <= 0.0 {
            self.h = self.initial_step(&mut f, *t, x, tol).min(self.h_max);
        }
        let mut steps = 0u64;
        loop {
            if steps >= self.max_steps {
                return Err(SolverError::StepBudget { t: *t, steps });
            }
            steps += 1;
            let remaining = t_end - *t;
            let h_natural = self.h.min(self.h_max);
            // Stretch a step by up to 1 % rather than leave a sliver for the next one.
            let last = h_natural * 1.01 >= remaining;
            let h = if last { remaining } else { h_natural };
            if h <= f64::EPSILON * t.abs().max(1e-3) {
                return Err(SolverError::StepTooSmall { t: *t, h });
            }
            // The last step's end is t_end itself, not t + (t_end - t) rounded.
            let t_new = if last { t_end } else { *t + h };
            self.stage_step(&mut f, *t, x, h, t_new);
            let err = self.error_norm(x, h, tol);
            if err <= 1.0 {
                if let Some(index) = first_non_finite(&self.x_new[lo..hi]) {
                    return Err(SolverError::NonFinite {
                        t: *t,
                        index: lo + index,
                    });
                }
                let err_old = self.fac_old;
                self.fac_old = err.max(1e-4);
                self.stats.accepted += 1;
                // Whole-array copies (the inactive components of x_new are x's): fixed-size
                // moves, cheaper than copying a range of run-time length.
                *x = self.x_new;
                self.k[0] = self.k[6];
                *t = t_new;
                if last {
                    // A step cut short to land on t_end says little about the natural step
                    // size (and then the controller's powers need not be computed at all).
                    if h >= h_natural {
                        self.h = h / accepted_factor(err, err_old);
                    }
                    return Ok(());
                }
                self.h = h / accepted_factor(err, err_old);
            } else {
                self.stats.rejected += 1;
                self.h = if err.is_finite() {
                    h / (err.powf(EXPO1) / SAFETY).min(1.0 / FAC_MIN)
                } else {
                    h * 0.1
                };
            }
        }
    }

    /// One Dormand–Prince step of size `h` without error control (for convergence tests).
    pub fn fixed_step<F>(&mut self, mut f: F, t: f64, x: &mut [f64; N], h: f64)
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
    {
        self.x_stage = *x;
        self.x_new = *x;
        f(t, x, &mut self.k[0]);
        self.stage_step(&mut f, t, x, h, t + h);
        *x = self.x_new;
    }

    /// Stages 2..7 from `self.k[0]` = f(t, x); leaves the 5th-order solution in `x_new`. The
    /// last two stages are evaluated at `t_end` (t + h, or the requested end time itself).
    /// Only the active components of the stage vector are written (the others hold x).
    fn stage_step<F>(&mut self, f: &mut F, t: f64, x: &[f64; N], h: f64, t_end: f64)
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
    {
        let (lo, hi) = (self.lo, self.hi);
        let x = &x[lo..hi];
        let n = x.len();
        macro_rules! stage {
            ($out:expr, |$i:ident, $k:ident| $combo:expr) => {{
                let $k = &self.k;
                let out = &mut $out[lo..hi][..n];
                for $i in 0..n {
                    out[$i] = x[$i] + h * $combo;
                }
            }};
        }
        // k[j][lo + i] through a sub-slice per stage keeps the loops free of bounds checks.
        macro_rules! k {
            ($k:ident, $j:literal, $i:ident) => {
                $k[$j][lo..hi][..n][$i]
            };
        }
        stage!(self.x_stage, |i, k| A21 * k!(k, 0, i));
        f(t + C2 * h, &self.x_stage, &mut self.k[1]);
        stage!(self.x_stage, |i, k| A31 * k!(k, 0, i) + A32 * k!(k, 1, i));
        f(t + C3 * h, &self.x_stage, &mut self.k[2]);
        stage!(self.x_stage, |i, k| A41 * k!(k, 0, i)
            + A42 * k!(k, 1, i)
            + A43 * k!(k, 2, i));
        f(t + C4 * h, &self.x_stage, &mut self.k[3]);
        stage!(self.x_stage, |i, k| A51 * k!(k, 0, i)
            + A52 * k!(k, 1, i)
            + A53 * k!(k, 2, i)
            + A54 * k!(k, 3, i));
        f(t + C5 * h, &self.x_stage, &mut self.k[4]);
        stage!(self.x_stage, |i, k| A61 * k!(k, 0, i)
            + A62 * k!(k, 1, i)
            + A63 * k!(k, 2, i)
            + A64 * k!(k, 3, i)
            + A65 * k!(k, 4, i));
        f(t_end, &self.x_stage, &mut self.k[5]);
        stage!(self.x_new, |i, k| A71 * k!(k, 0, i)
            + A73 * k!(k, 2, i)
            + A74 * k!(k, 3, i)
            + A75 * k!(k, 4, i)
            + A76 * k!(k, 5, i));
        f(t_end, &self.x_new, &mut self.k[6]);
        self.stats.rhs_evals += 6;
    }

    /// RMS over the active components of the embedded error estimate, each component weighed
    /// by its tolerance.
    fn error_norm(&self, x: &[f64; N], h: f64, tol: &Tolerance<N>) -> f64 {
        let (lo, hi) = (self.lo, self.hi);
        let x = &x[lo..hi];
        let n = x.len();
        let xn = &self.x_new[lo..hi][..n];
        let atol = &tol.atol[lo..hi][..n];
        let k = |j: usize| &self.k[j][lo..hi][..n];
        let (k0, k2, k3, k4, k5, k6) = (k(0), k(2), k(3), k(4), k(5), k(6));
        let mut sum = 0.0;
        for i in 0..n {
            let e =
                h * (E1 * k0[i] + E3 * k2[i] + E4 * k3[i] + E5 * k4[i] + E6 * k5[i] + E7 * k6[i]);
            let sc = atol[i] + tol.rtol * x[i].abs().max(xn[i].abs());
            let r = e / sc;
            sum += r * r;
        }
        (sum / n as f64).sqrt()
    }

    /// Starting step from the size of x, x' and x'' (Hairer's HINIT).
    fn initial_step<F>(&mut self, f: &mut F, t: f64, x: &[f64; N], tol: &Tolerance<N>) -> f64
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]),
    {
        let (lo, hi) = (self.lo, self.hi);
        let scaled_norm = |v: &[f64; N]| {
            let mut s = 0.0;
            for i in lo..hi {
                let r = v[i] / (tol.atol[i] + tol.rtol * x[i].abs());
                s += r * r;
            }
            (s / (hi - lo) as f64).sqrt()
        };
        let d0 = scaled_norm(x);
        let d1 = scaled_norm(&self.k[0]);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        for i in lo..hi {
            self.x_stage[i] = x[i] + h0 * self.k[0][i];
        }
        f(t + h0, &self.x_stage, &mut self.k[1]);
        self.stats.rhs_evals += 1;
        let mut diff = [0.0; N];
        for i in lo..hi {
            diff[i] = (self.k[1][i] - self.k[0][i]) / h0;
        }
        let d2 = scaled_norm(&diff);
        let d = d1.max(d2);
        let h1 = if d <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d).powf(0.2)
        };
        (100.0 * h0).min(h1)
    }
}

/// Index of the first NaN or infinity in `v`. The common case, none, is decided without a
/// branch per component.
fn first_non_finite(v: &[f64]) -> Option<usize> {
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

/// The PI controller's step-size divisor after an accepted step with error norm `err`, the
/// previous accepted one having had `err_old` (Gustafsson: err^expo1 / err_old^beta).
fn accepted_factor(err: f64, err_old: f64) -> f64 {
    (err.powf(EXPO1) / err_old.powf(BETA) / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN)
}
