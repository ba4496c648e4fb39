//! ode_solvers' Dop853 and Dopri5 (Hairer's codes in Rust, on nalgebra's fixed-size vectors):
//! the whole run in one `integrate`, the output at every communication point from the
//! method's dense output (`dx` = the communication step), stored by the solver.
//!
//! ode_solvers takes one absolute tolerance for all states; the peer integrates the states
//! divided by their nominals, with atol = rtol, which weighs each state's error exactly as the
//! FMU's atol_i = rtol nominal_i does (sc_i = rtol (1 + |x_i| / nominal_i) in both).
//! Otherwise the solvers run with their default parameters, with two exceptions:
//!
//! - the stiffness test is off ([`NO_STIFFNESS_TEST`]);
//! - Dop853 integrates time as a 13th state (t' = 1, nominal 1 s): its tableau in 0.6.2 has the
//!   nodes c_12 = c_13 = 0 instead of 1 (srenevey/ode-solvers PR #42), so a right-hand side
//!   that depends on t — this one does, through the supply's voltages — is evaluated at the
//!   wrong time in stage 12: the run then takes some 86 000 steps instead of 1 500 and stops
//!   with `StiffnessDetected`. In autonomous form the nodes are not used.

use crate::problem::{Problem, NA};
use crate::{Counts, STOP};
use ode_solvers::{Dop853, Dopri5, OutputType, SVector, System};

/// `n_stiff`, the accepted steps between stiffness tests: never. With the default (every 1000
/// steps) Dopri5 is fine here but Hairer's test would stop a run whose step size sits at the
/// stability boundary of the currents' fast decay; the FMU's integrators have no such test
/// (as Hairer's codes with NSTIFF < 0).
const NO_STIFFNESS_TEST: u32 = u32::MAX;

/// The model's rhs in the scaled states y = x / nominal; with N = NA + 1 the last state is
/// the time.
struct Scaled<'a, const N: usize> {
    p: &'a Problem,
    nominal: SVector<f64, N>,
}

impl<const N: usize> System<f64, SVector<f64, N>> for Scaled<'_, N> {
    fn system(&self, t: f64, y: &SVector<f64, N>, dy: &mut SVector<f64, N>) {
        let x = y.component_mul(&self.nominal);
        let t = if N > NA { x[NA] } else { t };
        self.p
            .rhs(t, &x.as_slice()[..NA], &mut dy.as_mut_slice()[..NA]);
        if N > NA {
            dy[NA] = 1.0;
        }
        dy.component_div_assign(&self.nominal);
    }
}

impl<const N: usize> Scaled<'_, N> {
    /// The scaled initial state.
    fn y0(&self) -> SVector<f64, N> {
        let mut y = SVector::<f64, N>::zeros();
        y.as_mut_slice()[..NA].copy_from_slice(&self.p.y0());
        y.component_div(&self.nominal)
    }

    /// (speed, tip) at the solver's stored output times `ts`, states `ys`.
    fn outputs(&self, ts: &[f64], ys: &[SVector<f64, N>], out: &mut Vec<[f64; 2]>) {
        for (t, y) in ts.iter().zip(ys) {
            let x = y.component_mul(&self.nominal);
            out.push(self.p.outputs(*t, &x.as_slice()[..NA]));
        }
    }
}

fn scaled<const N: usize>(p: &Problem) -> Scaled<'_, N> {
    let mut nominal = SVector::<f64, N>::repeat(1.0);
    nominal.as_mut_slice()[..NA].copy_from_slice(&p.nominals());
    Scaled { p, nominal }
}

/// Which of the two methods.
#[derive(Clone, Copy, Debug)]
pub enum Method {
    Dop853,
    Dopri5,
}

/// The run at relative tolerance `tol` with output every `h`, (speed, tip) into `out`.
pub fn run(p: &Problem, method: Method, tol: f64, h: f64, out: &mut Vec<[f64; 2]>) -> Counts {
    out.clear();
    // Each as ::new sets it up but for the stiffness test: safety factor, beta, the step ratio's
    // bounds, the largest step (the whole run), the first step (0: estimated), the step limit.
    let stats = match method {
        Method::Dop853 => {
            let f = scaled::<{ NA + 1 }>(p);
            let y0 = f.y0();
            let mut s = Dop853::from_param(
                f,
                0.0,
                STOP,
                h,
                y0,
                tol,
                tol,
                0.9,
                0.0,
                0.333,
                6.0,
                STOP,
                0.0,
                100_000,
                NO_STIFFNESS_TEST,
                OutputType::Dense,
            );
            let stats = s.integrate().expect("ode_solvers Dop853");
            scaled::<{ NA + 1 }>(p).outputs(s.x_out(), s.y_out(), out);
            stats
        }
        Method::Dopri5 => {
            let f = scaled::<NA>(p);
            let y0 = f.y0();
            let mut s = Dopri5::from_param(
                f,
                0.0,
                STOP,
                h,
                y0,
                tol,
                tol,
                0.9,
                0.04,
                0.2,
                10.0,
                STOP,
                0.0,
                100_000,
                NO_STIFFNESS_TEST,
                OutputType::Dense,
            );
            let stats = s.integrate().expect("ode_solvers Dopri5");
            scaled::<NA>(p).outputs(s.x_out(), s.y_out(), out);
            stats
        }
    };
    Counts {
        steps: u64::from(stats.accepted_steps),
        rejected: u64::from(stats.rejected_steps),
        ..Counts::default()
    }
}
