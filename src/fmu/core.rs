//! What every FMU instance holds whatever the standard: the parameter set, the inputs, the
//! simulation and the experiment, with the safe Rust behind the value, step, derivative and
//! model-exchange calls. The standard's layer keeps its state machine apart and tells the core
//! only the [`Phase`] it is in.

use super::{CallResult, Fail, DEFAULT_START, DEFAULT_TOLERANCE};
use crate::model::build;
use crate::model::codec::{Dec, Enc};
use crate::model::simulation::{MAX_INPUT_ORDER, N_INPUTS};
use crate::model::solver::SolverError;
use crate::model::{Params, Simulation, NX};
use crate::variables::{self, Causality, Evaluated, ModelKind, Slot, Type, Variability, Variable};

/// What may be set now, as far as the model is concerned (the layer's state machine decides
/// whether a set is allowed at all).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Before the end of initialization: every parameter and input; the simulation is
    /// rebuilt from the parameters when next needed.
    Configuring,
    /// Between steps or in event mode: inputs and tunable parameters, applied to the running
    /// simulation.
    Running,
    /// Model exchange between events: inputs only.
    ContinuousTime,
}

/// Everything that evolves in an instance, less the standard's state machine: an FMU state
/// saves exactly this (with the layer's state).
#[derive(Clone, Debug)]
pub struct Core {
    kind: ModelKind,
    /// Parameter values as set; always a valid set.
    params: Params,
    sim: Simulation,
    /// Parameters or the experiment changed since `sim` was built.
    stale: bool,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: f64,
    /// Set by a failed step that the simulation cannot recover from.
    terminate_requested: bool,
    /// Model exchange: a retune moved the continuous states since the last event iteration.
    states_changed: bool,
}

impl Core {
    /// A new core of `kind` with default parameters and experiment.
    pub fn new(kind: ModelKind) -> Result<Core, String> {
        let variant = kind
            .plant()
            .ok_or_else(|| format!("{} is no plant model", kind.identifier()))?;
        let params = Params::default();
        let sim = build::simulation(variant, params.clone(), DEFAULT_START, DEFAULT_TOLERANCE)
            .map_err(|e| format!("default parameters rejected: {e}"))?;
        Ok(Core {
            kind,
            params,
            sim,
            stale: false,
            start_time: DEFAULT_START,
            stop_time: None,
            tolerance: DEFAULT_TOLERANCE,
            terminate_requested: false,
            states_changed: false,
        })
    }

    /// The model.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// The simulation (for tests and debugging).
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.sim.t()
    }

    /// Whether a failed step asked the importer to stop.
    pub fn terminate_requested(&self) -> bool {
        self.terminate_requested
    }

    /// The experiment's start time [s].
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// Rebuilds the simulation from the parameters if they or the experiment changed.
    pub fn rebuild_if_stale(&mut self) -> CallResult {
        if self.stale {
            let inputs = *self.sim.inputs();
            self.sim = build::simulation(
                self.kind.variant(),
                self.params.clone(),
                self.start_time,
                self.tolerance,
            )
            .map_err(|e| Fail::error(e.to_string()))?;
            *self.sim.inputs_mut() = inputs;
            self.stale = false;
        }
        Ok(())
    }

    /// The experiment: relative tolerance, start and stop time [s], each checked.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        super::check_experiment(tolerance, start, stop)?;
        self.tolerance = tolerance.unwrap_or(DEFAULT_TOLERANCE);
        self.start_time = start;
        self.stop_time = stop;
        self.stale = true;
        Ok(())
    }

    /// The end of initialization: the simulation built, its friction and stops in the mode the
    /// initial state and inputs imply, and its outputs finite.
    pub fn finish_initialization(&mut self) -> CallResult {
        self.rebuild_if_stale()?;
        self.sim.reset_mode();
        let o = self.sim.outputs();
        let finite = [o.speed, o.theta, o.torque, o.x, o.v, o.a, o.w_tip, o.f_base]
            .iter()
            .chain(o.i.iter())
            .chain(o.w_mode.iter())
            .all(|v| v.is_finite());
        if finite {
            Ok(())
        } else {
            Err(Fail::discard(format!(
                "outputs became non-finite at t = {}",
                self.sim.t()
            )))
        }
    }

    /// The variable with value reference `vr` (in the table's numbering).
    pub fn lookup(&self, vr: u32) -> CallResult<&'static Variable> {
        lookup(self.kind, vr)
    }

    /// Reads the variables `vars` yields, handing the `k`-th value to `write`; a value that is
    /// not finite is refused with a discard, unless a later value reference is bad, which is
    /// the error it is (an unknown reference is an error whatever the values before it).
    pub fn get(
        &mut self,
        vars: impl Iterator<Item = CallResult<&'static Variable>>,
        mut write: impl FnMut(usize, f64),
    ) -> CallResult {
        self.rebuild_if_stale()?;
        let mut ev = Evaluated::default();
        let mut vars = vars.enumerate();
        while let Some((k, var)) = vars.next() {
            let var = var?;
            let v = variables::get(&self.sim, &mut ev, var.slot);
            if !v.is_finite() {
                for (_, rest) in vars {
                    rest?;
                }
                return Err(Fail::discard(format!(
                    "{} (vr {}) is not finite ({v}) at t = {}",
                    var.name,
                    var.vr,
                    self.sim.t()
                )));
            }
            write(k, v);
        }
        Ok(())
    }

    fn settable(var: &Variable, phase: Phase) -> CallResult {
        let ok = match (var.causality, var.variability) {
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => phase != Phase::ContinuousTime,
            (Causality::Parameter, _) => phase == Phase::Configuring,
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match var.causality {
            Causality::Parameter if var.variability == Variability::Tunable => {
                "a tunable parameter: in model exchange settable in event mode, not in continuous-time mode"
            }
            Causality::Parameter => {
                "a fixed parameter, settable only before the end of initialization"
            }
            Causality::CalculatedParameter => "a calculated parameter and cannot be set",
            Causality::Output => "an output and cannot be set",
            Causality::Local => "a state or derivative: set states with SetContinuousStates",
            Causality::Independent => "the independent variable and cannot be set",
            Causality::Input => "an input",
        };
        Err(Fail::error(format!(
            "{} (vr {}) is {why}",
            var.name, var.vr
        )))
    }

    /// Writes the values `items` yields: all of them or, on any error, none.
    pub fn set(
        &mut self,
        items: impl Iterator<Item = CallResult<(&'static Variable, f64)>>,
        phase: Phase,
    ) -> CallResult {
        let mut params = self.params.clone();
        let mut inputs = *self.sim.inputs();
        for item in items {
            let (var, v) = item?;
            Self::settable(var, phase)?;
            let r = match var.causality {
                Causality::Parameter => {
                    variables::set_parameter(self.kind, &mut params, var.slot, v)
                }
                _ => variables::set_input(&mut inputs, var.slot, v),
            };
            r.map_err(|e| {
                Fail::error(format!("{} (vr {}) = {v} rejected: {e}", var.name, var.vr))
            })?;
        }
        if params != self.params {
            if phase == Phase::Running {
                let before = *self.sim.x();
                variables::retune(&mut self.sim, &params);
                self.states_changed |= before != *self.sim.x();
            } else {
                self.stale = true;
            }
            self.params = params;
        }
        // Any set restarts the integrator at t, whatever the value (see Simulation).
        *self.sim.inputs_mut() = inputs;
        Ok(())
    }

    /// Checks a communication step from `t` over `h` and returns its end.
    pub fn check_step(&mut self, t: f64, h: f64) -> CallResult<f64> {
        let t_end = super::check_step(t, h, self.sim.t(), self.stop_time)?;
        // t is sim.t up to rounding: keeping sim.t lets the integrator of an importer that
        // changed nothing go on across the communication point (see Simulation::advance_to).
        Ok(t_end)
    }

    /// Integrates to `t_end` (one internal step only, if `one_step`), or, if `stop_at_event`,
    /// to the first state event before it, whose time it returns with the switch left to event
    /// mode: a failure is a discard that names the last successful time (a Zeno sequence asks
    /// the importer to terminate).
    pub fn advance(
        &mut self,
        t_end: f64,
        one_step: bool,
        stop_at_event: bool,
    ) -> CallResult<Option<f64>> {
        let t = self.sim.t();
        let result = if one_step {
            self.sim.advance_one_step(t_end, stop_at_event)
        } else {
            self.sim.advance(t_end, stop_at_event)
        };
        // The integrator accepted only finite states; an output that still overflows (from an
        // absurd input) is refused where it is read, with a discard, so the step does not pay
        // for evaluating every output.
        result.map_err(|e| {
            self.terminate_requested =
                matches!(e, SolverError::NonFinite { .. } | SolverError::Zeno { .. });
            Fail::discard(format!(
                "integration from {t} to {t_end} stopped: {e}; the last successful time is {}",
                self.sim.t()
            ))
        })
    }

    /// The knowns and unknowns of a partial derivative: inputs and states as seeds.
    fn seeds(
        knowns: &[&'static Variable],
        seed: &[f64],
    ) -> CallResult<([f64; NX], [f64; N_INPUTS])> {
        let mut seed_x = [0.0; NX];
        let mut seed_u = [0.0; N_INPUTS];
        for (var, &dv) in knowns.iter().zip(seed) {
            if !dv.is_finite() {
                return Err(Fail::error(format!(
                    "the seed holds a non-finite value {dv}"
                )));
            }
            if var.causality == Causality::Input {
                seed_u[variables::input_index(var.slot).unwrap_or(0)] += dv;
            } else if let Some(i) = variables::state_index(var.slot) {
                seed_x[i] += dv;
            } else {
                return Err(Fail::error(format!(
                    "known {} (vr {}) is neither an input nor a continuous state",
                    var.name, var.vr
                )));
            }
        }
        Ok((seed_x, seed_u))
    }

    /// J·seed: the derivatives of `unknowns` along `seed` over `knowns`, exactly (dual
    /// numbers).
    pub fn directional_derivative(
        &mut self,
        unknowns: &[&'static Variable],
        knowns: &[&'static Variable],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        self.rebuild_if_stale()?;
        let (seed_x, seed_u) = Self::seeds(knowns, seed)?;
        let (outputs, dx) = self.sim.directional(&seed_x, &seed_u);
        for (k, var) in unknowns.iter().enumerate() {
            out[k] = match var.slot {
                Slot::Derivative(i) => dx[i].d,
                Slot::State(i) => seed_x[i],
                s => match variables::output_value(&outputs, s) {
                    Some(v) if var.causality == Causality::Output && var.ty == Type::Real => v.d,
                    _ => {
                        return Err(Fail::error(format!(
                            "unknown {} (vr {}) is neither a real output nor a state derivative",
                            var.name, var.vr
                        )))
                    }
                },
            };
        }
        Ok(())
    }

    /// seedᵀ·J: one sensitivity per known, each an exact directional derivative along that
    /// known, weighted by `seed` over the unknowns.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[&'static Variable],
        knowns: &[&'static Variable],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        if let Some(v) = seed.iter().find(|v| !v.is_finite()) {
            return Err(Fail::error(format!(
                "the seed holds a non-finite value {v}"
            )));
        }
        let mut column = vec![0.0; unknowns.len()];
        for (j, known) in knowns.iter().enumerate() {
            self.directional_derivative(unknowns, &[known], &[1.0], &mut column)?;
            out[j] = column.iter().zip(seed).map(|(c, s)| c * s).sum();
        }
        Ok(())
    }

    /// Output derivatives of first order, exactly; `order(k)` of the `k`-th of `vars`.
    pub fn output_derivatives(
        &mut self,
        vars: &[&'static Variable],
        order: impl Fn(usize) -> i64,
        out: &mut [f64],
    ) -> CallResult {
        let mut derivs = None;
        for (k, var) in vars.iter().enumerate() {
            if var.causality != Causality::Output || var.ty != Type::Real {
                return Err(Fail::error(format!(
                    "{} (vr {}) is not a real output",
                    var.name, var.vr
                )));
            }
            let order = order(k);
            if order != 1 {
                return Err(Fail::error(format!(
                    "derivative order {order} of {} requested; maxOutputDerivativeOrder is 1",
                    var.name
                )));
            }
            let d = derivs.get_or_insert_with(|| self.sim.output_derivatives());
            out[k] = variables::output_value(d, var.slot)
                .map(|v| v.d)
                .unwrap_or(0.0);
        }
        Ok(())
    }

    /// Input derivatives: the inputs follow their Taylor polynomial over the next steps
    /// (re-based at every communication point) until set again. All or none.
    pub fn set_input_derivatives(
        &mut self,
        n: usize,
        item: impl Fn(usize) -> CallResult<(&'static Variable, i64, f64)>,
    ) -> CallResult {
        let mut sets = Vec::with_capacity(n);
        for k in 0..n {
            let (var, order, v) = item(k)?;
            let i = variables::input_index(var.slot)
                .filter(|_| var.causality == Causality::Input)
                .ok_or_else(|| {
                    Fail::error(format!("{} (vr {}) is not an input", var.name, var.vr))
                })?;
            if !(1..=MAX_INPUT_ORDER as i64).contains(&order) {
                return Err(Fail::error(format!(
                    "derivative order {order} of {} is not in 1..={MAX_INPUT_ORDER}",
                    var.name
                )));
            }
            if !v.is_finite() {
                return Err(Fail::error(format!(
                    "derivative of {} is not finite: {v}",
                    var.name
                )));
            }
            sets.push((i, order as usize, v));
        }
        for (i, order, v) in sets {
            self.sim.set_input_derivative(i, order, v);
        }
        Ok(())
    }

    // -- Model exchange ---------------------------------------------------------------------

    fn states(&self) -> &'static [usize] {
        variables::state_indices(self.kind)
    }

    /// The number of continuous states.
    pub fn nx(&self) -> usize {
        self.states().len()
    }

    fn check_nx(&self, nx: usize) -> CallResult {
        let n = self.nx();
        if nx == n {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "{} has {n} continuous states, not {nx}",
                self.kind.identifier()
            )))
        }
    }

    /// Sets the time [s].
    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return Err(Fail::error(format!("time must be finite, got {t}")));
        }
        self.sim.set_t(t);
        Ok(())
    }

    /// Sets the continuous states (model-exchange order).
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.check_nx(x.len())?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(Fail::error(format!("state {k} is not finite: {}", x[k])));
        }
        let states = self.states();
        let target = self.sim.x_mut();
        for (i, v) in states.iter().zip(x) {
            target[*i] = *v;
        }
        Ok(())
    }

    /// The continuous states.
    pub fn continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        self.check_nx(x.len())?;
        self.rebuild_if_stale()?;
        let state = self.sim.x();
        for (v, i) in x.iter_mut().zip(self.states()) {
            *v = state[*i];
        }
        Ok(())
    }

    /// The state derivatives; not finite is a discard.
    pub fn derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        self.check_nx(dx.len())?;
        self.rebuild_if_stale()?;
        let d = self.sim.derivatives();
        for (v, i) in dx.iter_mut().zip(self.states()) {
            *v = d[*i];
        }
        if let Some(k) = dx.iter().position(|v| !v.is_finite()) {
            return Err(Fail::discard(format!(
                "derivative {k} is not finite at t = {}",
                self.sim.t()
            )));
        }
        Ok(())
    }

    /// The nominal values of the continuous states.
    pub fn nominals(&self, out: &mut [f64]) -> CallResult {
        self.check_nx(out.len())?;
        for (v, i) in out.iter_mut().zip(self.states()) {
            *v = crate::model::system::NOMINALS[*i];
        }
        Ok(())
    }

    /// The number of event indicators ([`variables::event_indicator_count`]).
    pub fn event_indicator_count(&self) -> usize {
        variables::event_indicator_count(self.kind)
    }

    /// The event indicators into `z`, which must hold all of them: the friction's and the
    /// stops', each positive while its mode holds (a switch that is off reads 1).
    pub fn event_indicators(&mut self, z: &mut [f64]) -> CallResult {
        let n = self.event_indicator_count();
        if z.len() != n {
            return Err(Fail::error(format!(
                "{} has {n} event indicators, not {}",
                self.kind.identifier(),
                z.len()
            )));
        }
        self.rebuild_if_stale()?;
        z.copy_from_slice(&self.sim.event_indicators()[..n]);
        if let Some(k) = z.iter().position(|v| !v.is_finite()) {
            return Err(Fail::discard(format!(
                "event indicator {k} is not finite at t = {}",
                self.sim.t()
            )));
        }
        Ok(())
    }

    /// Event mode's discrete-state update (fmi2NewDiscreteStates, fmi3UpdateDiscreteStates):
    /// the samples of the sampled drives due now (their discrete states), then one round of
    /// the event iteration. Each axis whose indicator has crossed takes its next mode; while a
    /// round changes something the importer must call again. A Zeno sequence
    /// (more than [`crate::model::simulation::ZENO_EVENTS`] switches within a microsecond)
    /// asks the importer to terminate, with the reason.
    pub fn update_discrete_states(&mut self) -> CallResult<Discrete> {
        self.rebuild_if_stale()?;
        // The sampled drives' samples due now run first (once: nothing is due on the next
        // round); a sample makes the right-hand side jump, so it reports the continuous states
        // changed although their values are the same: an importer that restarts its
        // integrator only when told so (the C fmusim's CVODE) would integrate across the jump
        // on its history.
        let sampled = self.sim.run_samples();
        let (round, terminate) = match self.sim.update_mode() {
            Ok(round) => (round, None),
            Err(e) => {
                self.terminate_requested = true;
                (
                    crate::model::events::Round::default(),
                    Some(format!("at t = {}: {e}", self.sim.t())),
                )
            }
        };
        let states_changed = round.reinit | self.take_states_changed() | sampled;
        Ok(Discrete {
            needs_update: round.changed,
            states_changed,
            terminate,
            next_time_event: self.next_time_event(),
        })
    }

    /// The number of mode changes of the friction and stops so far.
    pub fn state_events(&self) -> u64 {
        self.sim.state_events()
    }

    /// The next time event [s] still ahead: the end of the V/f ramp, the servo move's phase
    /// boundaries, the sampled drives' next sample (see
    /// [`crate::model::Model::next_time_event`]).
    pub fn next_time_event(&self) -> Option<f64> {
        self.sim.model.next_time_event(self.sim.t())
    }

    /// Whether a retune moved the continuous states since the last call; clears the flag.
    pub fn take_states_changed(&mut self) -> bool {
        std::mem::take(&mut self.states_changed)
    }

    // -- Serialization ----------------------------------------------------------------------

    /// Writes everything into the FMU-state payload.
    pub fn encode(&self, e: &mut Enc) {
        self.params.encode(e);
        self.sim.encode(e);
        e.u8(u8::from(self.stale));
        e.f64(self.start_time);
        e.u8(u8::from(self.stop_time.is_some()));
        e.f64(self.stop_time.unwrap_or(0.0));
        e.f64(self.tolerance);
        e.u8(u8::from(self.terminate_requested));
        e.u8(u8::from(self.states_changed));
    }

    /// Reads what [`Core::encode`] wrote, checking every value.
    pub fn decode(kind: ModelKind, d: &mut Dec) -> Result<Core, String> {
        let params = Params::decode(d)?;
        let variant = kind
            .plant()
            .ok_or_else(|| format!("{} is no plant model", kind.identifier()))?;
        let sim = Simulation::decode(variant, d)?;
        let flag = |v: u8| match v {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(format!("bad flag {v}")),
        };
        let stale = flag(d.u8()?)?;
        let start_time = d.f64()?;
        let has_stop = flag(d.u8()?)?;
        let stop = d.f64()?;
        let tolerance = d.f64()?;
        let terminate_requested = flag(d.u8()?)?;
        let states_changed = flag(d.u8()?)?;
        if !(start_time.is_finite() && stop.is_finite() && tolerance > 0.0 && tolerance < 1.0) {
            return Err("experiment settings out of range".to_string());
        }
        // encode writes 0 when no stop time is defined: anything else is not a saved state.
        if !has_stop && stop.to_bits() != 0 {
            return Err(format!("a stop time {stop} without the stop-time flag"));
        }
        Ok(Core {
            kind,
            params,
            sim,
            stale,
            start_time,
            stop_time: has_stop.then_some(stop),
            tolerance,
            terminate_requested,
            states_changed,
        })
    }
}

/// What an event-mode update found ([`Core::update_discrete_states`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Discrete {
    /// A mode changed: update again (newDiscreteStatesNeeded, discreteStatesNeedUpdate).
    pub needs_update: bool,
    /// The continuous states changed (an axis set to rest, a retune).
    pub states_changed: bool,
    /// Why the importer should stop (a Zeno sequence), if it should.
    pub terminate: Option<String>,
    /// The next time event [s].
    pub next_time_event: Option<f64>,
}

/// The variable of `kind` with value reference `vr` (in the table's numbering).
pub fn lookup(kind: ModelKind, vr: u32) -> CallResult<&'static Variable> {
    variables::by_vr(kind, vr).ok_or_else(|| {
        Fail::error(format!(
            "unknown value reference {vr} (no variable of {} has it)",
            kind.identifier()
        ))
    })
}

/// The error for a variable reached through a function of another type.
pub fn wrong_type(var: &Variable, function: &str) -> Fail {
    Fail::error(format!(
        "{} (vr {}) is of type {:?}, not reachable with {function}",
        var.name, var.vr, var.ty
    ))
}
