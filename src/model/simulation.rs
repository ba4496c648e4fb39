//! A model in time: state, time, inputs (with optional time derivatives) and the integrator
//! that advances them.

use super::codec::{get_params, put_params, Dec, Enc};
use super::params::{ParamError, Params};
use super::scalar::Dual;
use super::solver::{Dopri5, Memory, SolverError, Stats, Tolerance};
use super::system::{pack, unpack, Inputs, Model, Outputs, State, Variant, NOMINALS, NX};

/// Number of scalar inputs: u_a, u_b, u_c, force, base acceleration, servo position, speed
/// and q-current commands.
pub const N_INPUTS: usize = 8;

/// Highest input derivative order used to extrapolate inputs over a step.
pub const MAX_INPUT_ORDER: usize = 3;

/// Input `i` (in the order of [`N_INPUTS`]) of `inputs`.
fn input_mut<T>(inputs: &mut Inputs<T>, i: usize) -> &mut T {
    match i {
        0..=2 => &mut inputs.u[i],
        3 => &mut inputs.force,
        4 => &mut inputs.base_a,
        5 => &mut inputs.x_ref,
        6 => &mut inputs.speed_ref,
        _ => &mut inputs.i_q_ref,
    }
}

fn input<T: Copy>(inputs: &Inputs<T>, i: usize) -> T {
    match i {
        0..=2 => inputs.u[i],
        3 => inputs.force,
        4 => inputs.base_a,
        5 => inputs.x_ref,
        6 => inputs.speed_ref,
        _ => inputs.i_q_ref,
    }
}

/// A running model. Plain data: cloning it saves everything needed to continue bit-identically.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The model with its parameters.
    pub model: Model,
    /// The state at `t`.
    pub x: State,
    /// Time [s].
    pub t: f64,
    /// Inputs at `t`.
    pub inputs: Inputs,
    /// Time derivatives of the inputs at `t`, orders 1..=MAX_INPUT_ORDER: over a step the
    /// inputs follow their Taylor polynomial.
    input_derivatives: [[f64; MAX_INPUT_ORDER]; N_INPUTS],
    /// Tolerances in the packed state order the integrator works in.
    tol: Tolerance<NX>,
    solver: Dopri5<NX>,
    /// Where the last `advance_to` ended, if the integrator's first stage for the next call,
    /// f(t, x), is still valid: it is when nothing below has changed since.
    fsal: Option<FsalKey>,
}

/// Everything the right-hand side depends on: time, state, inputs and the parameters that can
/// change on a running model (the others are fixed once the [`Model`] is made, and replacing
/// the model goes through [`Simulation::new`]).
#[derive(Clone, Debug)]
struct FsalKey {
    t: f64,
    x: State,
    inputs: Inputs,
    f: f64,
    k_u: f64,
    phase_offset: f64,
}

impl FsalKey {
    fn of(sim: &Simulation) -> FsalKey {
        let s = &sim.model.params().supply;
        FsalKey {
            t: sim.t,
            x: sim.x,
            inputs: sim.inputs,
            f: s.f,
            k_u: s.k_u,
            phase_offset: sim.model.phase_offset(),
        }
    }

    /// Bit for bit (so -0.0 differs from 0.0: the right-hand side could tell them apart).
    fn matches(&self, sim: &Simulation) -> bool {
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        let s = &sim.model.params().supply;
        same(self.t, sim.t)
            && self.x.iter().zip(&sim.x).all(|(a, b)| same(*a, *b))
            && (0..N_INPUTS).all(|i| same(input(&self.inputs, i), input(&sim.inputs, i)))
            && same(self.f, s.f)
            && same(self.k_u, s.k_u)
            && same(self.phase_offset, sim.model.phase_offset())
    }
}

impl Simulation {
    /// A simulation of `variant` starting at `t0` [s] from the model's initial state, with
    /// relative tolerance `rtol` (absolute tolerances rtol times the states' nominals).
    pub fn new(variant: Variant, params: Params, t0: f64, rtol: f64) -> Result<Self, ParamError> {
        let model = Model::new(variant, params)?;
        let x = model.initial_state();
        let mut solver = Dopri5::new();
        solver.set_active(model.packed_active());
        Ok(Simulation {
            model,
            x,
            t: t0,
            inputs: Inputs::default(),
            input_derivatives: [[0.0; MAX_INPUT_ORDER]; N_INPUTS],
            tol: Tolerance::from_nominals(rtol, &pack(&NOMINALS)),
            solver,
            fsal: None,
        })
    }

    /// Relative tolerance.
    pub fn rtol(&self) -> f64 {
        self.tol.rtol
    }

    /// Sets the `order`-th time derivative (1..=MAX_INPUT_ORDER) of input `i` at the current time.
    pub fn set_input_derivative(&mut self, i: usize, order: usize, value: f64) {
        self.input_derivatives[i][order - 1] = value;
    }

    /// The `order`-th time derivative of input `i`.
    pub fn input_derivative(&self, i: usize, order: usize) -> f64 {
        self.input_derivatives[i][order - 1]
    }

    fn has_input_derivatives(&self) -> bool {
        self.input_derivatives.iter().flatten().any(|d| *d != 0.0)
    }

    /// Integrates to exactly `t_end` [s]. On error the simulation holds the last accepted step.
    ///
    /// The integrator works on the states in use only, in the packed order (see
    /// [`super::system`]); `x` keeps the public order. When time, state, inputs and tunable
    /// parameters are exactly where the previous call left them, its last stage is this call's
    /// first (one right-hand side evaluation fewer per call).
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SolverError> {
        let t0 = self.t;
        let derivatives = self.has_input_derivatives();
        let reuse = !derivatives && self.fsal.as_ref().is_some_and(|k| k.matches(self));
        let kept = self.fsal.take().filter(|_| reuse);
        let model = &self.model;
        let mut x = pack(&self.x);
        let result = if derivatives {
            let (base, d) = (self.inputs, self.input_derivatives);
            self.solver.advance(
                |t, x, dx| model.rhs_packed(t, x, &extrapolate(&base, &d, t - t0).0, dx),
                &mut self.t,
                &mut x,
                t_end,
                &self.tol,
            )
        } else {
            let inputs = &self.inputs;
            self.solver.advance_with(
                |t, x, dx| model.rhs_packed(t, x, inputs, dx),
                &mut self.t,
                &mut x,
                t_end,
                &self.tol,
                reuse,
            )
        };
        self.x = unpack(&x);
        if derivatives {
            // Re-base the input polynomials at the time reached.
            (self.inputs, self.input_derivatives) =
                extrapolate(&self.inputs, &self.input_derivatives, self.t - t0);
        } else if result.is_ok() {
            // An advance over nothing (t_end <= t) computed no stage: the first stage is valid
            // only if it was before.
            self.fsal = if t_end > t0 {
                Some(FsalKey::of(self))
            } else {
                kept
            };
        }
        result
    }

    /// Advances by one internal step of the integrator's own size, or to `t_end` if that is
    /// nearer; returns the time reached [s]. Before the first step, when no step size is known
    /// yet, it advances by a sixteenth of the way (the integrator may take a few steps there).
    /// For importers that watch every internal step (FMI 3.0 intermediate update).
    pub fn advance_one_step(&mut self, t_end: f64) -> Result<f64, SolverError> {
        let h = self.solver.next_step_size();
        let h = if h > 0.0 { h } else { (t_end - self.t) / 16.0 };
        // The same 1 % stretch as the integrator's, so no sliver is left before t_end.
        let target = if self.t + 1.01 * h < t_end {
            self.t + h
        } else {
            t_end
        };
        self.advance_to(target)?;
        Ok(self.t)
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        self.model.outputs(self.t, &self.x, &self.inputs)
    }

    /// State derivatives at the current time.
    pub fn derivatives(&self) -> State {
        let mut dx = [0.0; NX];
        self.model.rhs(self.t, &self.x, &self.inputs, &mut dx);
        dx
    }

    /// Directional derivative at the current point: outputs and state derivatives with their
    /// derivative along the state direction `seed_x` and input direction `seed_u`
    /// (forward-mode differentiation: exact, one evaluation).
    pub fn directional(
        &self,
        seed_x: &State,
        seed_u: &[f64; N_INPUTS],
    ) -> (Outputs<Dual>, [Dual; NX]) {
        let mut x = [Dual::default(); NX];
        for i in 0..NX {
            x[i] = Dual::new(self.x[i], seed_x[i]);
        }
        let mut u = Inputs::<Dual>::default();
        for (i, s) in seed_u.iter().enumerate() {
            *input_mut(&mut u, i) = Dual::new(input(&self.inputs, i), *s);
        }
        let mut dx = [Dual::default(); NX];
        self.model.rhs_t(self.t, &x, &u, &mut dx);
        (self.model.outputs_t(self.t, &x, &u), dx)
    }

    /// First time derivatives of the outputs at the current time: dy/dt = dy/dx f + dy/du du/dt.
    pub fn output_derivatives(&self) -> Outputs<Dual> {
        let du: [f64; N_INPUTS] = std::array::from_fn(|i| self.input_derivatives[i][0]);
        self.directional(&self.derivatives(), &du).0
    }

    /// Retunes the supply frequency [Hz] at the current time (see [`Model::set_supply_frequency`]).
    pub fn set_supply_frequency(&mut self, f: f64) {
        self.fsal = None;
        self.model.set_supply_frequency(self.t, &mut self.x, f);
        // A speed step in the ideal mode is a discontinuity: start the step size afresh.
        self.solver.reset_step_size();
    }

    /// Integrator counters.
    pub fn stats(&self) -> Stats {
        self.solver.stats
    }

    /// Sets the most internal steps one `advance_to` may take.
    pub fn set_step_budget(&mut self, steps: u64) {
        self.solver.max_steps = steps;
    }

    /// Appends the whole simulation to `e` (see [`Simulation::decode`]).
    pub fn encode(&self, e: &mut Enc) {
        put_params(e, self.model.params());
        e.f64(self.model.phase_offset());
        e.f64s(&self.x);
        e.f64(self.t);
        for i in 0..N_INPUTS {
            e.f64(input(&self.inputs, i));
            e.f64s(&self.input_derivatives[i]);
        }
        e.f64(self.tol.rtol);
        let m = self.solver.memory();
        e.f64s(&[m.h, m.fac_old, m.h_max]);
        e.u64(m.max_steps);
        e.u64(m.stats.accepted);
        e.u64(m.stats.rejected);
        e.u64(m.stats.rhs_evals);
    }

    /// Reads a simulation of `variant` that [`Simulation::encode`] wrote, checking every value.
    pub fn decode(variant: Variant, d: &mut Dec) -> Result<Simulation, String> {
        let params = get_params(d)?;
        let phase_offset = d.f64()?;
        let x: State = d.f64s()?;
        let t = d.f64()?;
        let mut inputs = Inputs::default();
        let mut input_derivatives = [[0.0; MAX_INPUT_ORDER]; N_INPUTS];
        for (i, deriv) in input_derivatives.iter_mut().enumerate() {
            *input_mut(&mut inputs, i) = d.f64()?;
            *deriv = d.f64s()?;
        }
        let rtol = d.f64()?;
        let [h, fac_old, h_max] = d.f64s()?;
        let max_steps = d.u64()?;
        let stats = Stats {
            accepted: d.u64()?,
            rejected: d.u64()?,
            rhs_evals: d.u64()?,
        };
        let finite = x
            .iter()
            .chain(input_derivatives.iter().flatten())
            .chain(&[t, phase_offset, h, fac_old])
            .all(|v| v.is_finite())
            && (0..N_INPUTS).all(|i| input(&inputs, i).is_finite());
        if !finite {
            return Err("non-finite value in the saved state".to_string());
        }
        if !(rtol.is_finite() && rtol > 0.0 && rtol < 1.0)
            || h < 0.0
            || h_max.is_nan()
            || h_max <= 0.0
        {
            return Err("integrator settings out of range in the saved state".to_string());
        }
        let mut sim = Simulation::new(variant, params, t, rtol).map_err(|e| e.to_string())?;
        sim.model.set_phase_offset(phase_offset);
        sim.x = x;
        sim.inputs = inputs;
        sim.input_derivatives = input_derivatives;
        sim.solver.set_memory(&Memory {
            h,
            fac_old,
            h_max,
            max_steps,
            stats,
        });
        Ok(sim)
    }
}

/// Inputs and their derivatives `dt` later, by the Taylor polynomial of each input.
fn extrapolate(
    base: &Inputs,
    d: &[[f64; MAX_INPUT_ORDER]; N_INPUTS],
    dt: f64,
) -> (Inputs, [[f64; MAX_INPUT_ORDER]; N_INPUTS]) {
    let mut out = *base;
    let mut nd = [[0.0; MAX_INPUT_ORDER]; N_INPUTS];
    for i in 0..N_INPUTS {
        // c[0] = value, c[k] = k-th derivative; the k-th derivative of the polynomial at dt is
        // sum_{j >= k} c[j] dt^(j-k) / (j-k)!.
        let mut c = [0.0; MAX_INPUT_ORDER + 1];
        c[0] = input(base, i);
        c[1..].copy_from_slice(&d[i]);
        let mut shifted = [0.0; MAX_INPUT_ORDER + 1];
        for (k, s) in shifted.iter_mut().enumerate() {
            let mut term = 1.0;
            for (n, cj) in c[k..].iter().enumerate() {
                if n > 0 {
                    term *= dt / n as f64;
                }
                *s += cj * term;
            }
        }
        *input_mut(&mut out, i) = shifted[0];
        nd[i].copy_from_slice(&shifted[1..]);
    }
    (out, nd)
}
