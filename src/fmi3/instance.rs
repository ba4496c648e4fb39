//! One FMI 3.0 instance: the FMI 3.0 state machine (one table) over the shared [`Core`], the
//! co-simulation step with its time event and early return, and the array view of the
//! variables. Every method returns `Result<_, Fail>`; the exports turn that into an
//! `fmi3Status` once.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

use super::arrays::{by_vr3, of_row, Variable3};
use super::description::token;
use super::logger::{Category, Logger};
use crate::fmu::core::{wrong_type, Discrete};
use crate::fmu::serial::Interface;
use crate::fmu::store::{Framing, Snapshot, Store};
use crate::fmu::{check_call, CallSite, Engine, Phase, Severity};
use crate::model::Simulation;
use crate::variables::{self, Causality, ModelKind, Type, Variable};
use fmi_sys::fmi3::*;
use std::fmt;

pub use crate::fmu::{CallResult, Fail};

/// Instance states (FMI 3.0 §2.3, §3.2, §4.2). Configuration and Reconfiguration Mode are
/// never entered: the models have no structural parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    EventMode = 1 << 2,
    StepMode = 1 << 3,
    ContinuousTimeMode = 1 << 4,
    /// Co-simulation, inside the importer's intermediate-update callback.
    IntermediateUpdateMode = 1 << 5,
    Terminated = 1 << 6,
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "Initialization Mode",
            State::EventMode => "Event Mode",
            State::StepMode => "Step Mode",
            State::ContinuousTimeMode => "Continuous-Time Mode",
            State::IntermediateUpdateMode => "Intermediate Update Mode",
            State::Terminated => "Terminated",
        })
    }
}

/// The exported functions that take an instance, grouped by their rows of the state table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    /// SetDebugLogging, Reset, the FMU-state functions.
    Settable,
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    GetValues,
    SetValues,
    Dependencies,
    Derivatives,
    UpdateDiscreteStates,
    /// fmi3SetClock and fmi3GetClock (RPController's sampling clock).
    Clocks,
    /// fmi3GetIntervalDecimal, fmi3GetShiftDecimal and the other interval functions.
    Intervals,
    /// EvaluateDiscreteStates, ActivateModelPartition, and clock functions on the plant
    /// models: not declared.
    Undeclared,
    /// The DoStep loop, back from the importer's intermediate-update callback.
    IntermediateReturn,
    // Co-simulation only.
    EnterStepMode,
    DoStep,
    OutputDerivatives,
    // Model exchange only.
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetStateValues,
    GetNumbers,
}

const I: u32 = State::Instantiated as u32;
const IM: u32 = State::InitializationMode as u32;
const EM: u32 = State::EventMode as u32;
const SM: u32 = State::StepMode as u32;
const CT: u32 = State::ContinuousTimeMode as u32;
const T: u32 = State::Terminated as u32;
const ANY: u32 = u32::MAX;

/// The FMI 3.0 state machine in one table: the states each function may be called in
/// (§2.3's table; interface-specific functions are refused before, with a message).
fn allowed(f: Function) -> u32 {
    use Function::*;
    match f {
        Settable => I | IM | EM | SM | CT | T,
        // Refused in the call with the reason: no structural parameters.
        EnterConfigurationMode | Undeclared => ANY,
        // Configuration and Reconfiguration Mode are never entered.
        ExitConfigurationMode => 0,
        IntermediateReturn => State::IntermediateUpdateMode as u32,
        EnterInitializationMode => I,
        ExitInitializationMode => IM,
        EnterEventMode => SM | CT,
        Terminate => EM | SM | CT,
        GetValues => I | IM | EM | SM | CT | T,
        SetValues => I | IM | EM | SM | CT,
        Dependencies => I | IM | EM | SM | CT | T,
        Derivatives => IM | EM | SM | CT | T,
        UpdateDiscreteStates => EM,
        Clocks => EM,
        Intervals => IM | EM,
        EnterStepMode => EM,
        DoStep => SM,
        OutputDerivatives => SM | T,
        EnterContinuousTimeMode => EM,
        CompletedIntegratorStep | SetTime | SetContinuousStates => CT,
        GetStateValues => IM | EM | CT | T,
        GetNumbers => I | IM | EM | CT | T,
    }
}

fn is_cs_only(f: Function) -> bool {
    matches!(
        f,
        Function::EnterStepMode
            | Function::DoStep
            | Function::OutputDerivatives
            | Function::IntermediateReturn
    )
}

fn is_me_only(f: Function) -> bool {
    use Function::*;
    matches!(
        f,
        EnterContinuousTimeMode
            | CompletedIntegratorStep
            | SetTime
            | SetContinuousStates
            | GetStateValues
            | GetNumbers
    )
}

/// The value types of FMI 3.0 that the models use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    /// Enumerations, through fmi3Get/SetInt64.
    Int64,
    Boolean,
}

/// How a co-simulation step ended (fmi3DoStep's out-arguments).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepEnd {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// The importer's intermediate-update callback and environment.
#[derive(Clone, Copy, Debug)]
pub struct IntermediateUpdate {
    pub callback: fmi3IntermediateUpdateCallback,
    pub env: fmi3InstanceEnvironment,
}

/// An instance of one of the models.
#[derive(Debug)]
pub struct Instance {
    model_exchange: bool,
    /// Co-simulation: the importer drives Event Mode.
    event_mode_used: bool,
    /// Co-simulation: DoStep may return before t + h.
    early_return_allowed: bool,
    pub(crate) intermediate: IntermediateUpdate,
    pub(crate) logger: Logger,
    state: State,
    core: Engine,
    saved: Store<Snapshot<State>>,
    /// The friction's and stops' mode changes when the current DoStep began.
    step_events: u64,
}

impl Instance {
    /// A new instance of `kind` in Instantiated, with default parameters.
    pub fn new(
        kind: ModelKind,
        model_exchange: bool,
        event_mode_used: bool,
        early_return_allowed: bool,
        intermediate: IntermediateUpdate,
        logger: Logger,
    ) -> Result<Instance, String> {
        Ok(Instance {
            model_exchange,
            event_mode_used,
            early_return_allowed,
            intermediate,
            logger,
            state: State::Instantiated,
            core: Self::engine(kind, event_mode_used)?,
            saved: Store::default(),
            step_events: 0,
        })
    }

    /// A new engine of `kind`: RPController is sampled by the importer's clock when the
    /// importer drives Event Mode, else on its own grid inside the steps.
    fn engine(kind: ModelKind, event_mode_used: bool) -> Result<Engine, String> {
        let mut e = Engine::new(kind)?;
        if let Some(c) = e.controller() {
            c.set_clocked(event_mode_used);
        }
        Ok(e)
    }

    /// The model this instance runs.
    pub fn kind(&self) -> ModelKind {
        self.core.kind()
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// Moves to `state` (the exports' DoStep loop enters and leaves Intermediate Update Mode).
    #[cfg(feature = "fmi3")]
    pub(crate) fn set_state(&mut self, state: State) {
        self.state = state;
    }

    /// The plant's simulation (for tests and debugging; None for the controller).
    pub fn simulation(&self) -> Option<&Simulation> {
        self.core.simulation()
    }

    /// The shared core, for the calls that need nothing of FMI 3.0.
    pub fn core(&mut self) -> &mut Engine {
        &mut self.core
    }

    /// Checks that `f` may be called now, for this kind of instance.
    pub fn check_state(&self, f: Function) -> CallResult {
        let site = CallSite {
            model_exchange: self.model_exchange,
            cs_only: is_cs_only(f),
            me_only: is_me_only(f),
            allowed: allowed(f),
            state: self.state as u32,
        };
        check_call(site, &self.state)
    }

    /// Logs a failed call of `function` (if logging is on) and moves to Terminated on
    /// fmi3Error (§2.3.1); a discard leaves the state as it was.
    pub fn fail(&mut self, function: &str, fail: &Fail) -> fmi3Status {
        let (status, cat) = match fail.severity {
            Severity::Discard => (fmi3Discard, Category::Discard),
            Severity::Error => (fmi3Error, Category::Error),
        };
        if self.logger.wants(cat) {
            self.logger
                .log(status, cat, &format!("{function}: {}", fail.message));
        }
        if status == fmi3Error {
            self.state = State::Terminated;
        }
        status
    }

    /// Logs a debug message in `cat`, formatting it only if it is sent.
    pub fn debug(&self, cat: Category, message: impl FnOnce() -> String) {
        if self.logger.wants(cat) {
            self.logger.log(fmi3OK, cat, &message());
        }
    }

    /// fmi3SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.logger
            .set_debug_logging(on, categories)
            .map_err(Fail::error)
    }

    /// fmi3EnterInitializationMode.
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        self.core.setup_experiment(tolerance, start, stop)?;
        self.core.rebuild_if_stale()?;
        self.state = State::InitializationMode;
        Ok(())
    }

    /// fmi3ExitInitializationMode: to Event Mode (model exchange; co-simulation with
    /// eventModeUsed) or Step Mode.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.core.finish_initialization()?;
        self.state = if self.model_exchange || self.event_mode_used {
            State::EventMode
        } else {
            State::StepMode
        };
        Ok(())
    }

    /// fmi3EnterEventMode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        if !self.model_exchange && !self.event_mode_used {
            return Err(Fail::error(
                "Event Mode was not requested: the instance was created with eventModeUsed = false",
            ));
        }
        self.state = State::EventMode;
        Ok(())
    }

    /// fmi3EnterStepMode or fmi3EnterContinuousTimeMode.
    pub fn leave_event_mode(&mut self) -> CallResult {
        self.state = if self.model_exchange {
            State::ContinuousTimeMode
        } else {
            State::StepMode
        };
        Ok(())
    }

    /// fmi3Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.state = State::Terminated;
        Ok(())
    }

    /// fmi3Reset: back to Instantiated (logging settings and callbacks kept).
    pub fn reset(&mut self) -> CallResult {
        self.core = Self::engine(self.kind(), self.event_mode_used).map_err(Fail::error)?;
        self.state = State::Instantiated;
        Ok(())
    }

    /// fmi3UpdateDiscreteStates: RPController takes its sample; a plant runs its sampled
    /// drives' samples due now (the sampling the model's own: no clock), then one round of the
    /// event iteration of the friction and stops (discreteStatesNeedUpdate while a round
    /// changes a mode) and names the next time event (the end of the V/f ramp, the servo
    /// move's phase boundaries, the next sample). A Zeno sequence asks the importer to
    /// terminate, with the reason logged as a warning.
    pub fn update_discrete_states(&mut self) -> CallResult<Discrete> {
        if let Some(c) = self.core.controller() {
            c.update_discrete_states();
            let t = c.time();
            self.debug(Category::Events, || {
                format!("fmi3UpdateDiscreteStates at t = {t}: the controller's sample")
            });
            return Ok(Discrete::default());
        }
        let d = self.core.update_discrete_states()?;
        if let Some(why) = &d.terminate {
            if self.logger.wants(Category::Warning) {
                self.logger.log(
                    fmi3Warning,
                    Category::Warning,
                    &format!("fmi3UpdateDiscreteStates: {why}"),
                );
            }
        }
        self.debug(Category::Events, || {
            format!(
                "fmi3UpdateDiscreteStates at t = {}: mode {:?}, again {}, next time event {:?}",
                self.core.time(),
                self.core.simulation().map(|s| *s.mode()),
                d.needs_update,
                d.next_time_event
            )
        });
        Ok(d)
    }

    // -- Clocks -----------------------------------------------------------------------------

    /// The controller's clock references `vrs`, each RPController's sampling clock.
    fn clock_refs(&mut self, vrs: &[u32], function: &str) -> CallResult {
        use crate::variables::controller::{CLOCK_NAME, CLOCK_VR};
        if !self.kind().is_controller() {
            return Err(Fail::error(format!(
                "{function}: {} declares no clocks",
                self.kind().identifier()
            )));
        }
        match vrs.iter().find(|vr| **vr != CLOCK_VR) {
            Some(vr) => Err(Fail::error(format!(
                "{function}: value reference {vr} is no clock (RPController's clock {CLOCK_NAME} is {CLOCK_VR})"
            ))),
            None => Ok(()),
        }
    }

    /// fmi3SetClock: the sampling clock active (a sample at the next UpdateDiscreteStates)
    /// or not. Only with eventModeUsed: without it the controller samples on its own grid.
    pub fn set_clock(&mut self, vrs: &[u32], values: &[bool]) -> CallResult {
        self.clock_refs(vrs, "fmi3SetClock")?;
        if !self.event_mode_used {
            return Err(Fail::error(
                "fmi3SetClock: the instance was created with eventModeUsed = false, so it samples                  on its own grid every controller.T_s",
            ));
        }
        if let Some(c) = self.core.controller() {
            c.set_clock(values.iter().any(|v| *v));
        }
        Ok(())
    }

    /// fmi3GetClock: refused, the sampling clock is an input.
    pub fn get_clock(&mut self, vrs: &[u32]) -> CallResult {
        self.clock_refs(vrs, "fmi3GetClock")?;
        Err(Fail::error(
            "fmi3GetClock: controller.sample is an input clock (the importer sets it with fmi3SetClock)",
        ))
    }

    /// fmi3GetIntervalDecimal: the sample time, constant.
    pub fn interval_decimal(&mut self, vrs: &[u32]) -> CallResult<f64> {
        self.clock_refs(vrs, "fmi3GetIntervalDecimal")?;
        Ok(crate::variables::controller::design().t_s)
    }

    /// fmi3GetShiftDecimal: no shift.
    pub fn shift_decimal(&mut self, vrs: &[u32]) -> CallResult {
        self.clock_refs(vrs, "fmi3GetShiftDecimal")
    }

    /// The interval functions the clock does not serve (fractions, and every setter: its
    /// interval is constant).
    pub fn interval_refused(&mut self, vrs: &[u32], function: &str) -> CallResult {
        self.clock_refs(vrs, function)?;
        Err(Fail::error(format!(
            "{function}: controller.sample has the constant intervalDecimal controller.T_s              (fmi3GetIntervalDecimal and fmi3GetShiftDecimal serve it)"
        )))
    }

    // -- Values -----------------------------------------------------------------------------

    /// The core's phase for a set in the current state.
    fn phase(&self) -> Phase {
        match self.state {
            State::EventMode | State::StepMode => Phase::Running,
            State::ContinuousTimeMode => Phase::ContinuousTime,
            _ => Phase::Configuring,
        }
    }

    /// The FMI 3.0 variable `vr` of type `want`.
    fn typed(&self, vr: u32, want: Type3, function: &str) -> CallResult<&'static Variable3> {
        typed(self.kind(), vr, want, function)
    }

    /// The number of values `vrs` serialize to, checked against `n_values`.
    fn check_n_values(&self, vrs: &[u32], want: Type3, function: &str, n: usize) -> CallResult {
        let mut total = 0;
        for &vr in vrs {
            total += self.typed(vr, want, function)?.elements.len();
        }
        if total == n {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "nValues is {n}; the value references given serialize to {total} values"
            )))
        }
    }

    /// Reads `vrs` (arrays element by element) into `write`, after checking `n_values`.
    pub fn get(
        &mut self,
        vrs: &[u32],
        want: Type3,
        function: &str,
        n_values: usize,
        write: impl FnMut(usize, f64),
    ) -> CallResult {
        // One pass, each reference looked up once (this is every co-simulation step's read):
        // the count is checked against nValues as the values are served, and no value goes
        // past nValues.
        let kind = self.kind();
        let mut total = 0;
        let rows = elements(kind, vrs, want, function).inspect(|_| total += 1);
        let mut write = write;
        self.core.get(rows, |k, v| {
            if k < n_values {
                write(k, v)
            }
        })?;
        if total == n_values {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "nValues is {n_values}; the value references given serialize to {total} values"
            )))
        }
    }

    /// Writes `value(k)` into the `k`-th serialized element of `vrs`: all or none.
    pub fn set(
        &mut self,
        vrs: &[u32],
        want: Type3,
        function: &str,
        n_values: usize,
        value: impl Fn(usize) -> f64,
    ) -> CallResult {
        self.check_n_values(vrs, want, function, n_values)?;
        let (kind, phase) = (self.kind(), self.phase());
        let items = elements(kind, vrs, want, function)
            .enumerate()
            .map(|(k, e)| Ok((e?, value(k))));
        self.core.set(items, phase)
    }

    // -- Co-simulation ----------------------------------------------------------------------

    /// Whether an intermediate-update callback was given.
    pub fn has_intermediate_update(&self) -> bool {
        self.intermediate.callback.is_some()
    }

    /// The start of fmi3DoStep: checks the step and returns where it must stop for now (the
    /// ramp end, when the importer drives Event Mode and it lies inside the step) and its
    /// end t + h.
    pub fn begin_step(&mut self, t: f64, h: f64) -> CallResult<(Option<f64>, f64)> {
        let t_end = self.core.check_step(t, h)?;
        self.step_events = self.core.state_events();
        // Only an importer that uses event mode hears of time events (and pays for asking).
        let event = if self.event_mode_used {
            self.core.next_time_event().filter(|&te| te <= t_end)
        } else {
            None
        };
        Ok((event, t_end))
    }

    /// Whether DoStep stops at a state event and leaves its switch to Event Mode: the importer
    /// drives Event Mode and allows early return (else the step handles the event itself and
    /// goes on).
    fn stops_at_events(&self) -> bool {
        self.event_mode_used && self.early_return_allowed
    }

    /// Integrates to `t_end`, one internal step only if `one_step`; returns the time of the
    /// state event it stopped at ([`Instance::stops_at_events`]).
    pub fn advance(&mut self, t_end: f64, one_step: bool) -> CallResult<Option<f64>> {
        let r = self.core.advance(t_end, one_step, self.stops_at_events());
        self.debug(Category::Solver, || {
            format!("t = {}: {}", self.core.time(), self.core.stats())
        });
        r
    }

    /// fmi3DoStep without intermediate update: to a time event and on (the importer learns of
    /// the event through eventHandlingNeeded), or only to the time event if early return is
    /// allowed; a state event of the friction or the stops ends the step there, unswitched,
    /// when the importer drives Event Mode and allows early return, else the step switches
    /// and goes on (and, with Event Mode, tells the importer at its end).
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult<StepEnd> {
        let (event, t_end) = self.begin_step(t, h)?;
        if let Some(te) = event {
            if let Some(ts) = self.advance(te, false)? {
                return Ok(self.step_end(true, ts < t_end));
            }
            if self.early_return_allowed && te < t_end * (1.0 - 1e-15) {
                return Ok(self.step_end(true, true));
            }
        }
        if let Some(ts) = self.advance(t_end, false)? {
            return Ok(self.step_end(true, ts < t_end));
        }
        Ok(self.step_end(event.is_some() || self.switched_in_step(), false))
    }

    /// With Event Mode, whether the friction or the stops switched inside the current step
    /// (their discrete outputs changed there): the importer is told at the step's end.
    pub fn switched_in_step(&self) -> bool {
        self.event_mode_used && self.core.state_events() != self.step_events
    }

    /// The out-arguments of a step that reached the current time.
    pub fn step_end(&self, event: bool, early: bool) -> StepEnd {
        StepEnd {
            event_handling_needed: event,
            terminate_simulation: self.core.terminate_requested(),
            early_return: early,
            last_successful_time: self.core.time(),
        }
    }

    /// Whether DoStep may return early.
    pub fn early_return_allowed(&self) -> bool {
        self.early_return_allowed
    }

    /// fmi3GetOutputDerivatives (order 1), scalars and arrays element by element.
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        n_values: usize,
        out: &mut [f64],
    ) -> CallResult {
        self.check_n_values(vrs, Type3::Float64, "fmi3GetOutputDerivatives", n_values)?;
        let mut rows = Vec::with_capacity(n_values);
        let mut row_orders = Vec::with_capacity(n_values);
        for (&vr, &order) in vrs.iter().zip(orders) {
            for e in &self
                .typed(vr, Type3::Float64, "fmi3GetOutputDerivatives")?
                .elements
            {
                rows.push(*e);
                row_orders.push(i64::from(order));
            }
        }
        self.core.output_derivatives(&rows, |k| row_orders[k], out)
    }

    // -- Partial derivatives and dependencies ----------------------------------------------

    /// The rows of `vrs`, each a Float64 variable.
    fn rows(&self, vrs: &[u32], what: &str) -> CallResult<Vec<&'static Variable>> {
        let mut rows = Vec::new();
        for &vr in vrs {
            rows.extend(
                self.typed(vr, Type3::Float64, what)?
                    .elements
                    .iter()
                    .copied(),
            );
        }
        Ok(rows)
    }

    fn check_len(what: &str, n: usize, want: usize) -> CallResult {
        if n == want {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "{what} is {n}; the value references given serialize to {want} values"
            )))
        }
    }

    /// fmi3GetDirectionalDerivative: sensitivity = J·seed, exactly.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let u = self.rows(unknowns, "unknowns")?;
        let k = self.rows(knowns, "knowns")?;
        Self::check_len("nSeed", seed.len(), k.len())?;
        Self::check_len("nSensitivity", sensitivity.len(), u.len())?;
        self.core.directional_derivative(&u, &k, seed, sensitivity)
    }

    /// fmi3GetAdjointDerivative: sensitivityᵀ = seedᵀ·J, exactly.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let u = self.rows(unknowns, "unknowns")?;
        let k = self.rows(knowns, "knowns")?;
        Self::check_len("nSeed", seed.len(), u.len())?;
        Self::check_len("nSensitivity", sensitivity.len(), k.len())?;
        self.core.adjoint_derivative(&u, &k, seed, sensitivity)
    }

    /// The per-element dependencies of `vr` (fmi3GetVariableDependencies): (element of the
    /// dependent, independent, its element, kind), elements 1-based, 0 for a scalar.
    pub fn dependencies(
        &self,
        vr: u32,
    ) -> CallResult<Vec<(usize, u32, usize, fmi3DependencyKind)>> {
        let kind = self.kind();
        let var = by_vr3(kind, vr).ok_or_else(|| unknown_vr(kind, vr))?;
        let mut out = Vec::new();
        for (k, row) in var.elements.iter().enumerate() {
            let element = if var.array { k + 1 } else { 0 };
            for &dep in variables::dependencies(kind, row.vr) {
                let Some((indep, ie)) = of_row(kind, dep) else {
                    continue;
                };
                let dk = if indep.first().causality == Causality::Input {
                    fmi3Fixed
                } else {
                    fmi3Dependent
                };
                out.push((element, indep.vr, ie, dk));
            }
        }
        Ok(out)
    }

    // -- FMU state --------------------------------------------------------------------------

    /// fmi3GetFMUState into the existing state `id` or a new one; returns its address.
    pub fn get_fmu_state(&mut self, id: Option<usize>) -> CallResult<usize> {
        self.saved.save(self.state, &self.core, id)
    }

    /// fmi3SetFMUState.
    pub fn set_fmu_state(&mut self, id: usize) -> CallResult {
        (self.state, self.core) = self.saved.restore(id)?;
        Ok(())
    }

    /// fmi3FreeFMUState.
    pub fn free_fmu_state(&mut self, id: usize) -> CallResult {
        self.saved.free(id)
    }

    /// The serialized bytes of state `id`.
    pub fn serialize_fmu_state(&self, id: usize) -> CallResult<Vec<u8>> {
        self.saved.serialize(id, &self.framing(&token(self.kind())))
    }

    /// fmi3DeserializeFMUState into the existing state `id` or a new one.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], id: Option<usize>) -> CallResult<usize> {
        let (kind, tok) = (self.kind(), token(self.kind()));
        let framing = self.framing(&tok);
        self.saved.deserialize(kind, bytes, &framing, id)
    }

    fn framing<'a>(&self, token: &'a str) -> Framing<'a, State> {
        Framing {
            interface: if self.model_exchange {
                Interface::Fmi3ModelExchange
            } else {
                Interface::Fmi3CoSimulation
            },
            token,
            to_byte: |s| s as u8,
            // Intermediate Update Mode is never saved: FMU-state calls are refused in it.
            from_byte: |b| {
                [
                    State::Instantiated,
                    State::InitializationMode,
                    State::EventMode,
                    State::StepMode,
                    State::ContinuousTimeMode,
                    State::Terminated,
                ]
                .into_iter()
                .find(|s| *s as u8 == b)
            },
        }
    }
}

fn unknown_vr(kind: ModelKind, vr: u32) -> Fail {
    Fail::error(format!(
        "unknown value reference {vr} (no variable of {} has it; an array has the value \
         reference of its first element)",
        kind.identifier()
    ))
}

/// The FMI 3.0 variable `vr` of `kind`, of type `want`.
fn typed(kind: ModelKind, vr: u32, want: Type3, function: &str) -> CallResult<&'static Variable3> {
    let var = by_vr3(kind, vr).ok_or_else(|| unknown_vr(kind, vr))?;
    let ok = matches!(
        (want, var.first().ty),
        (Type3::Float64, Type::Real)
            | (Type3::Int32, Type::Integer)
            | (Type3::Int64, Type::Enumeration(_))
            | (Type3::Boolean, Type::Boolean)
    );
    if !ok {
        return Err(wrong_type(var.first(), function));
    }
    Ok(var)
}

/// The rows of `vrs`, arrays element by element, without allocating.
fn elements<'a>(kind: ModelKind, vrs: &'a [u32], want: Type3, function: &'a str) -> Elements<'a> {
    Elements {
        kind,
        vrs: vrs.iter(),
        want,
        function,
        rows: [].iter(),
    }
}

/// The table rows of FMI 3.0 value references in serialization order, an error in place of
/// the first reference that is unknown or of another type (after which it ends). Written out
/// rather than as a `flat_map` with a `chain`: it serves every fmi3GetFloat64, and the adapters
/// cost a quarter of a step's read.
struct Elements<'a> {
    kind: ModelKind,
    vrs: std::slice::Iter<'a, u32>,
    want: Type3,
    function: &'a str,
    /// What is left of the current reference's rows.
    rows: std::slice::Iter<'static, &'static Variable>,
}

impl Iterator for Elements<'_> {
    type Item = CallResult<&'static Variable>;

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            if let Some(r) = self.rows.next() {
                return Some(Ok(*r));
            }
            let &vr = self.vrs.next()?;
            match typed(self.kind, vr, self.want, self.function) {
                Ok(v) => self.rows = v.elements.iter(),
                Err(e) => {
                    self.vrs = [].iter();
                    return Some(Err(e));
                }
            }
        }
    }
}
