//! A model in time: state, time, inputs and the integrator that advances them.

use super::params::{ParamError, Params};
use super::solver::{Dopri5, SolverError, Stats, Tolerance};
use super::system::{Inputs, Model, Outputs, State, Variant, NOMINALS, NX};

/// A running model. Plain data: cloning it saves everything needed to continue bit-identically.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The model with its parameters.
    pub model: Model,
    /// The state at `t`.
    pub x: State,
    /// Time [s].
    pub t: f64,
    /// Inputs, held over each `advance_to`.
    pub inputs: Inputs,
    tol: Tolerance<NX>,
    solver: Dopri5<NX>,
}

impl Simulation {
    /// A simulation of `variant` starting at `t0` [s] from the model's initial state, with
    /// relative tolerance `rtol` (absolute tolerances rtol times the states' nominals).
    pub fn new(variant: Variant, params: Params, t0: f64, rtol: f64) -> Result<Self, ParamError> {
        let model = Model::new(variant, params)?;
        let x = model.initial_state();
        Ok(Simulation {
            model,
            x,
            t: t0,
            inputs: Inputs::default(),
            tol: Tolerance::from_nominals(rtol, &NOMINALS),
            solver: Dopri5::new(),
        })
    }

    /// Integrates to exactly `t_end` [s]. On error the simulation holds the last accepted step.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SolverError> {
        let model = &self.model;
        let inputs = &self.inputs;
        self.solver.advance(
            |t, x, dx| model.rhs(t, x, inputs, dx),
            &mut self.t,
            &mut self.x,
            t_end,
            &self.tol,
        )
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        self.model.outputs(self.t, &self.x, &self.inputs)
    }

    /// Retunes the supply frequency [Hz] at the current time (see [`Model::set_supply_frequency`]).
    pub fn set_supply_frequency(&mut self, f: f64) {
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
}
