//! diffsol's methods on nalgebra matrices: its explicit Runge-Kutta (Tsitouras 5(4), the one
//! explicit tableau it ships) and its implicit ones (BDF, ESDIRK34, TR-BDF2) with a dense LU.
//! The problem comes from `OdeBuilder` with the model's rhs and, for the implicit methods, the
//! Jacobian-vector product of the model's rhs in dual numbers; diffsol assembles the dense
//! Jacobian from NA products. Output: the solver steps on (`step`) and every communication
//! point the step passed is interpolated (`interpolate_inplace`), the way its `solve_dense`
//! does, up to a stop time at the run's end.

use crate::problem::{Problem, NA};
use crate::{Counts, STOP};
use diffsol::{
    NalgebraLU, NalgebraMat, NalgebraVec, OdeBuilder, OdeEquations, OdeSolverMethod,
    OdeSolverStopReason, Vector, VectorCommon,
};

type M = NalgebraMat<f64>;
type LS = NalgebraLU<f64>;

/// Which of diffsol's methods.
#[derive(Clone, Copy, Debug)]
pub enum Method {
    Tsit45,
    Bdf,
    Esdirk34,
    TrBdf2,
}

/// The run at relative tolerance `tol` (absolute tolerance `tol` times each state's nominal,
/// as the FMU's) with output every `h`, (speed, tip) into `out`.
pub fn run(p: &Problem, method: Method, tol: f64, h: f64, out: &mut Vec<[f64; 2]>) -> Counts {
    let y0 = p.y0();
    let mut problem = OdeBuilder::<M>::new()
        .rtol(tol)
        .atol(p.nominals().map(|n| tol * n))
        .rhs_implicit(
            |y, _, t, dy| p.rhs(t, y, dy),
            |y, _, t, v, jv| p.jvp(t, y, v, jv),
        )
        .init(move |_, _, y| y.copy_from_slice(&y0), NA)
        .build()
        .expect("the diffsol problem");
    // The default limit, 5000 steps, stops BDF at t = 0.41 s.
    problem.ode_options.max_number_timesteps = 1_000_000;
    match method {
        Method::Tsit45 => drive(problem.tsit45().expect("tsit45"), p, h, out),
        Method::Bdf => drive(problem.bdf::<LS>().expect("bdf"), p, h, out),
        Method::Esdirk34 => drive(problem.esdirk34::<LS>().expect("esdirk34"), p, h, out),
        Method::TrBdf2 => drive(problem.tr_bdf2::<LS>().expect("tr_bdf2"), p, h, out),
    }
}

/// Steps `s` to the end, interpolating at every communication point on the way.
fn drive<'a, Eqn, S>(mut s: S, p: &Problem, h: f64, out: &mut Vec<[f64; 2]>) -> Counts
where
    Eqn: OdeEquations<T = f64, V = NalgebraVec<f64>> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    out.clear();
    let n = crate::n_steps(h);
    let time = |k: usize| (k as f64 * h).min(STOP);
    let mut y = NalgebraVec::zeros(NA, Default::default());
    out.push(p.outputs(0.0, s.state().y.inner().as_slice()));
    let mut k = 1;
    s.set_stop_time(STOP).expect("a stop time ahead");
    loop {
        let reason = s.step().expect("a diffsol step");
        let t = s.state().t;
        while k <= n && time(k) <= t {
            s.interpolate_inplace(time(k), &mut y)
                .expect("interpolation inside the step");
            out.push(p.outputs(time(k), y.inner().as_slice()));
            k += 1;
        }
        if reason == OdeSolverStopReason::TstopReached {
            break;
        }
    }
    let st = s.get_statistics();
    Counts {
        steps: st.number_of_steps as u64,
        rejected: st.number_of_error_test_failures as u64,
        ..Counts::default()
    }
}
