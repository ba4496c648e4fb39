//! What an instance runs: a plant model's [`Core`] or the controller's [`ControllerCore`]. The
//! FMI layers call the same methods on either; the controller answers the model-exchange and
//! derivative calls it does not declare with an error that says so.

use super::controller::{self, ControllerCore};
use super::core::{self, Core};
use super::{CallResult, Fail, Phase};
use crate::model::codec::{Dec, Enc};
use crate::model::Simulation;
use crate::variables::{ModelKind, Variable};

/// A plant model's core or the controller's.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)]
pub enum Engine {
    Plant(Core),
    Controller(ControllerCore),
}

/// The refusal of a call the controller does not declare.
fn not_declared(what: &str) -> Fail {
    Fail::error(format!(
        "RPController {what} (it is a co-simulation FMU of discrete samples)"
    ))
}

impl Engine {
    /// A new instance's engine for `kind`, with default parameters.
    pub fn new(kind: ModelKind) -> Result<Engine, String> {
        Ok(if kind.is_controller() {
            Engine::Controller(ControllerCore::new())
        } else {
            Engine::Plant(Core::new(kind)?)
        })
    }

    /// The model.
    pub fn kind(&self) -> ModelKind {
        match self {
            Engine::Plant(c) => c.kind(),
            Engine::Controller(c) => c.kind(),
        }
    }

    /// The plant's simulation (None for the controller).
    pub fn simulation(&self) -> Option<&Simulation> {
        match self {
            Engine::Plant(c) => Some(c.simulation()),
            Engine::Controller(_) => None,
        }
    }

    /// The controller's core (None for a plant).
    pub fn controller(&mut self) -> Option<&mut ControllerCore> {
        match self {
            Engine::Plant(_) => None,
            Engine::Controller(c) => Some(c),
        }
    }

    /// What a debug log of a step says: the integrator's counters or the samples taken.
    pub fn stats(&self) -> String {
        match self {
            Engine::Plant(c) => format!("{:?}", c.simulation().stats()),
            Engine::Controller(c) => format!("{} samples", c.sampler().samples()),
        }
    }

    pub fn time(&self) -> f64 {
        match self {
            Engine::Plant(c) => c.time(),
            Engine::Controller(c) => c.time(),
        }
    }

    pub fn terminate_requested(&self) -> bool {
        match self {
            Engine::Plant(c) => c.terminate_requested(),
            Engine::Controller(_) => false,
        }
    }

    pub fn start_time(&self) -> f64 {
        match self {
            Engine::Plant(c) => c.start_time(),
            Engine::Controller(c) => c.start_time(),
        }
    }

    pub fn rebuild_if_stale(&mut self) -> CallResult {
        match self {
            Engine::Plant(c) => c.rebuild_if_stale(),
            Engine::Controller(c) => c.rebuild_if_stale(),
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        match self {
            Engine::Plant(c) => c.setup_experiment(tolerance, start, stop),
            Engine::Controller(c) => c.setup_experiment(tolerance, start, stop),
        }
    }

    pub fn finish_initialization(&mut self) -> CallResult {
        match self {
            Engine::Plant(c) => c.finish_initialization(),
            Engine::Controller(c) => c.finish_initialization(),
        }
    }

    pub fn lookup(&self, vr: u32) -> CallResult<&'static Variable> {
        match self {
            Engine::Plant(c) => c.lookup(vr),
            Engine::Controller(_) => controller::lookup(vr),
        }
    }

    pub fn get(
        &mut self,
        vars: impl Iterator<Item = CallResult<&'static Variable>>,
        write: impl FnMut(usize, f64),
    ) -> CallResult {
        match self {
            Engine::Plant(c) => c.get(vars, write),
            Engine::Controller(c) => c.get(vars, write),
        }
    }

    pub fn set(
        &mut self,
        items: impl Iterator<Item = CallResult<(&'static Variable, f64)>>,
        phase: Phase,
    ) -> CallResult {
        match self {
            Engine::Plant(c) => c.set(items, phase),
            Engine::Controller(c) => c.set(items, phase),
        }
    }

    pub fn check_step(&mut self, t: f64, h: f64) -> CallResult<f64> {
        match self {
            Engine::Plant(c) => c.check_step(t, h),
            Engine::Controller(c) => c.check_step(t, h),
        }
    }

    /// To `t_end` (a plant's integrator one internal step only if `one_step`, and to its first
    /// state event if `stop_at_event`, whose time it returns; the controller has no internal
    /// steps and no state events but its samples, and goes to `t_end`).
    pub fn advance(
        &mut self,
        t_end: f64,
        one_step: bool,
        stop_at_event: bool,
    ) -> CallResult<Option<f64>> {
        match self {
            Engine::Plant(c) => c.advance(t_end, one_step, stop_at_event),
            Engine::Controller(c) => c.advance(t_end).map(|()| None),
        }
    }

    pub fn directional_derivative(
        &mut self,
        unknowns: &[&'static Variable],
        knowns: &[&'static Variable],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        match self {
            Engine::Plant(c) => c.directional_derivative(unknowns, knowns, seed, out),
            Engine::Controller(c) => c.directional_derivative(unknowns, knowns, seed, out),
        }
    }

    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[&'static Variable],
        knowns: &[&'static Variable],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        match self {
            Engine::Plant(c) => c.adjoint_derivative(unknowns, knowns, seed, out),
            // All zero too: the transpose of a zero Jacobian.
            Engine::Controller(c) => {
                let mut column = vec![0.0; unknowns.len()];
                for (j, known) in knowns.iter().enumerate() {
                    c.directional_derivative(unknowns, &[known], &[1.0], &mut column)?;
                    out[j] = column.iter().zip(seed).map(|(c, s)| c * s).sum();
                }
                Ok(())
            }
        }
    }

    pub fn output_derivatives(
        &mut self,
        vars: &[&'static Variable],
        order: impl Fn(usize) -> i64,
        out: &mut [f64],
    ) -> CallResult {
        match self {
            Engine::Plant(c) => c.output_derivatives(vars, order, out),
            Engine::Controller(_) => Err(not_declared(
                "declares no output derivatives (maxOutputDerivativeOrder = 0)",
            )),
        }
    }

    pub fn set_input_derivatives(
        &mut self,
        n: usize,
        item: impl Fn(usize) -> CallResult<(&'static Variable, i64, f64)>,
    ) -> CallResult {
        match self {
            Engine::Plant(c) => c.set_input_derivatives(n, item),
            Engine::Controller(_) => Err(not_declared(
                "does not interpolate inputs (canInterpolateInputs = false)",
            )),
        }
    }

    fn plant(&mut self) -> CallResult<&mut Core> {
        match self {
            Engine::Plant(c) => Ok(c),
            Engine::Controller(_) => Err(not_declared("has no model exchange")),
        }
    }

    pub fn nx(&self) -> usize {
        match self {
            Engine::Plant(c) => c.nx(),
            Engine::Controller(_) => 0,
        }
    }

    pub fn set_time(&mut self, t: f64) -> CallResult {
        self.plant()?.set_time(t)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.plant()?.set_continuous_states(x)
    }

    pub fn continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        self.plant()?.continuous_states(x)
    }

    pub fn derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        self.plant()?.derivatives(dx)
    }

    pub fn nominals(&mut self, out: &mut [f64]) -> CallResult {
        self.plant()?.nominals(out)
    }

    pub fn event_indicators(&mut self, z: &mut [f64]) -> CallResult {
        self.plant()?.event_indicators(z)
    }

    /// The number of event indicators (none for the controller).
    pub fn event_indicator_count(&self) -> usize {
        match self {
            Engine::Plant(c) => c.event_indicator_count(),
            Engine::Controller(_) => 0,
        }
    }

    /// Event mode's discrete-state update of a plant (the controller's samples are its own,
    /// [`ControllerCore::update_discrete_states`]).
    pub fn update_discrete_states(&mut self) -> CallResult<core::Discrete> {
        self.plant()?.update_discrete_states()
    }

    /// The number of mode changes of the friction and stops so far (none for the controller).
    pub fn state_events(&self) -> u64 {
        match self {
            Engine::Plant(c) => c.state_events(),
            Engine::Controller(_) => 0,
        }
    }

    /// The next time event still ahead (none for the controller: its clock is the importer's,
    /// or internal to the steps).
    pub fn next_time_event(&self) -> Option<f64> {
        match self {
            Engine::Plant(c) => c.next_time_event(),
            Engine::Controller(_) => None,
        }
    }

    pub fn take_states_changed(&mut self) -> bool {
        match self {
            Engine::Plant(c) => c.take_states_changed(),
            Engine::Controller(_) => false,
        }
    }

    /// Writes everything into the FMU-state payload.
    pub fn encode(&self, e: &mut Enc) {
        match self {
            Engine::Plant(c) => c.encode(e),
            Engine::Controller(c) => c.encode(e),
        }
    }

    /// Reads what [`Engine::encode`] wrote for `kind`.
    pub fn decode(kind: ModelKind, d: &mut Dec) -> Result<Engine, String> {
        Ok(if kind.is_controller() {
            Engine::Controller(ControllerCore::decode(d)?)
        } else {
            Engine::Plant(Core::decode(kind, d)?)
        })
    }
}

/// The variable of `kind` with value reference `vr`.
pub fn lookup(kind: ModelKind, vr: u32) -> CallResult<&'static Variable> {
    if kind.is_controller() {
        controller::lookup(vr)
    } else {
        core::lookup(kind, vr)
    }
}
