//! One FMU instance: the co-simulation and model-exchange state machines and the safe Rust
//! behind every export. Every method returns `Result<_, Fail>`; the exports turn that into an
//! `fmi2Status` once.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

use super::description;
use super::logger::{Category, Logger};
use super::types::*;
use crate::model::simulation::{MAX_INPUT_ORDER, N_INPUTS};
use crate::model::{Params, Simulation, SupplyMode, NX};
use crate::variables::{self, Causality, Evaluated, ModelKind, Slot, Type, Variability, Variable};
use std::fmt;

/// Instance states (FMI 2.0 §4.2.4 for co-simulation, §3.2.3 for model exchange).
/// `stepInProgress` and `stepCanceled` are never entered: DoStep runs to completion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    Terminated = 1 << 4,
    Error = 1 << 5,
    EventMode = 1 << 6,
    ContinuousTimeMode = 1 << 7,
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::Terminated => "terminated",
            State::Error => "error",
            State::EventMode => "eventMode",
            State::ContinuousTimeMode => "continuousTimeMode",
        };
        f.write_str(s)
    }
}

/// The exported functions that take an instance, for the state tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    /// fmi2SetInteger, fmi2SetBoolean, fmi2SetString: model exchange allows no discrete
    /// change in continuous-time mode.
    SetDiscreteValues,
    FmuState,
    DirectionalDerivative,
    // Co-simulation only.
    DoStep,
    CancelStep,
    GetStatus,
    InputDerivatives,
    OutputDerivatives,
    // Model exchange only.
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetStateValues,
    GetNominals,
}

const INSTANTIATED: u32 = State::Instantiated as u32;
const INIT: u32 = State::InitializationMode as u32;
const COMPLETE: u32 = State::StepComplete as u32;
const FAILED: u32 = State::StepFailed as u32;
const TERMINATED: u32 = State::Terminated as u32;
const ERROR: u32 = State::Error as u32;
const EVENT: u32 = State::EventMode as u32;
const CONTINUOUS: u32 = State::ContinuousTimeMode as u32;
const ANY: u32 = u32::MAX;

/// The co-simulation state machine in one table: the states each function may be called in.
fn cs_allowed(f: Function) -> u32 {
    use Function::*;
    match f {
        SetDebugLogging | Reset | FmuState => ANY,
        SetupExperiment | EnterInitializationMode => INSTANTIATED,
        ExitInitializationMode => INIT,
        Terminate => COMPLETE | FAILED,
        GetValues | DirectionalDerivative => INIT | COMPLETE | FAILED | TERMINATED | ERROR,
        SetValues | SetDiscreteValues => INSTANTIATED | INIT | COMPLETE,
        DoStep => COMPLETE,
        // Only while a step is in progress, which never happens here.
        CancelStep => 0,
        GetStatus => COMPLETE | FAILED | TERMINATED,
        InputDerivatives => INSTANTIATED | INIT | COMPLETE,
        OutputDerivatives => COMPLETE | FAILED | TERMINATED | ERROR,
        // Model-exchange functions are refused in the call, with a message that says why.
        _ => ANY,
    }
}

/// The model-exchange state machine in one table.
fn me_allowed(f: Function) -> u32 {
    use Function::*;
    match f {
        SetDebugLogging | Reset | FmuState => ANY,
        SetupExperiment | EnterInitializationMode => INSTANTIATED,
        ExitInitializationMode => INIT,
        Terminate => EVENT | CONTINUOUS,
        GetValues | DirectionalDerivative | GetStateValues => {
            INIT | EVENT | CONTINUOUS | TERMINATED | ERROR
        }
        GetNominals => INSTANTIATED | INIT | EVENT | CONTINUOUS | TERMINATED | ERROR,
        SetValues => INSTANTIATED | INIT | EVENT | CONTINUOUS,
        SetDiscreteValues => INSTANTIATED | INIT | EVENT,
        EnterEventMode => EVENT | CONTINUOUS,
        NewDiscreteStates | EnterContinuousTimeMode => EVENT,
        CompletedIntegratorStep | SetContinuousStates => CONTINUOUS,
        SetTime => EVENT | CONTINUOUS,
        // Co-simulation functions are refused in the call.
        _ => ANY,
    }
}

fn is_cs_only(f: Function) -> bool {
    use Function::*;
    matches!(
        f,
        DoStep | CancelStep | GetStatus | InputDerivatives | OutputDerivatives
    )
}

fn is_me_only(f: Function) -> bool {
    use Function::*;
    matches!(
        f,
        EnterEventMode
            | NewDiscreteStates
            | EnterContinuousTimeMode
            | CompletedIntegratorStep
            | SetTime
            | SetContinuousStates
            | GetStateValues
            | GetNominals
    )
}

/// A failed call: the status to return and the message to log.
#[derive(Clone, Debug, PartialEq)]
pub struct Fail {
    pub status: fmi2Status,
    pub message: String,
}

impl Fail {
    /// An fmi2Error with `message`.
    pub fn error(message: impl Into<String>) -> Fail {
        Fail {
            status: fmi2Error,
            message: message.into(),
        }
    }

    /// An fmi2Discard with `message`.
    pub fn discard(message: impl Into<String>) -> Fail {
        Fail {
            status: fmi2Discard,
            message: message.into(),
        }
    }
}

/// Result of the safe instance methods.
pub type CallResult<T = ()> = Result<T, Fail>;

/// Everything an FMU state saves: the instance less its identity and logger.
#[derive(Clone, Debug)]
struct Core {
    state: State,
    /// Parameter values as set; always a valid set.
    params: Params,
    sim: Simulation,
    /// Parameters or the experiment changed since `sim` was built.
    stale: bool,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: f64,
    /// Set by a Discard that the simulation cannot recover from.
    terminate_requested: bool,
    /// Model exchange: a retune moved the continuous states since the last event iteration.
    states_changed: bool,
}

impl Core {
    fn new(kind: ModelKind) -> Result<Core, String> {
        let params = Params::default();
        let sim = Simulation::new(
            kind.variant(),
            params.clone(),
            description::DEFAULT_START,
            description::DEFAULT_TOLERANCE,
        )
        .map_err(|e| format!("default parameters rejected: {e}"))?;
        Ok(Core {
            state: State::Instantiated,
            params,
            sim,
            stale: false,
            start_time: description::DEFAULT_START,
            stop_time: None,
            tolerance: description::DEFAULT_TOLERANCE,
            terminate_requested: false,
            states_changed: false,
        })
    }
}

/// A saved FMU state (fmi2GetFMUstate), tagged with the model it belongs to.
#[derive(Clone, Debug)]
pub struct Snapshot {
    kind: ModelKind,
    model_exchange: bool,
    core: Core,
}

/// An instance of one of the models.
#[derive(Debug)]
pub struct Instance {
    kind: ModelKind,
    model_exchange: bool,
    pub(crate) logger: Logger,
    core: Core,
    /// The FMU states this instance handed out; fmi2FreeInstance frees what the importer did
    /// not, and a pointer not found here is refused instead of dereferenced.
    // Boxed so that a state keeps its address (its identity) when the Vec grows.
    #[allow(clippy::vec_box)]
    saved: Vec<Box<Snapshot>>,
    /// A warning was logged during the current call.
    warned: bool,
}

impl Instance {
    /// A new instance of `kind` in state instantiated, with default parameters.
    pub fn new(kind: ModelKind, model_exchange: bool, logger: Logger) -> Result<Instance, String> {
        Ok(Instance {
            kind,
            model_exchange,
            logger,
            core: Core::new(kind)?,
            saved: Vec::new(),
            warned: false,
        })
    }

    /// The model this instance runs.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.core.state
    }

    /// The simulation (for tests and debugging).
    pub fn simulation(&self) -> &Simulation {
        &self.core.sim
    }

    /// Checks that `f` may be called now, for this kind of instance.
    pub fn check_state(&self, f: Function) -> CallResult {
        if self.model_exchange && is_cs_only(f) {
            return Err(Fail::error(
                "a co-simulation function; this instance was instantiated for model exchange",
            ));
        }
        if !self.model_exchange && is_me_only(f) {
            return Err(Fail::error(
                "a model-exchange function; this instance was instantiated for co-simulation",
            ));
        }
        let allowed = if self.model_exchange {
            me_allowed(f)
        } else {
            cs_allowed(f)
        };
        if allowed & self.core.state as u32 != 0 {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "illegal call sequence: not allowed in state {}",
                self.core.state
            )))
        }
    }

    /// Logs a failed call of `function` and moves to the error state on fmi2Error (a Discard
    /// leaves the state to the call that discarded).
    pub fn fail(&mut self, function: &str, fail: &Fail) -> fmi2Status {
        let cat = match fail.status {
            fmi2Discard => Category::Discard,
            fmi2Warning => Category::Warning,
            fmi2Fatal => Category::Fatal,
            _ => Category::Error,
        };
        self.logger
            .log(fail.status, cat, &format!("{function}: {}", fail.message));
        if fail.status == fmi2Error || fail.status == fmi2Fatal {
            self.core.state = State::Error;
        }
        fail.status
    }

    /// Logs a warning; the call then returns fmi2Warning.
    pub fn warn(&mut self, function: &str, message: &str) {
        self.warned = true;
        self.logger.log(
            fmi2Warning,
            Category::Warning,
            &format!("{function}: {message}"),
        );
    }

    /// Whether a warning was logged since the last call; clears the flag.
    pub fn take_warning(&mut self) -> bool {
        std::mem::take(&mut self.warned)
    }

    /// Logs a debug message in `cat`, formatting it only if that category is enabled.
    pub fn debug(&self, cat: Category, message: impl FnOnce() -> String) {
        if self.logger.wants(cat) {
            self.logger.log(fmi2OK, cat, &message());
        }
    }

    fn rebuild_if_stale(&mut self) -> CallResult {
        let c = &mut self.core;
        if c.stale {
            let inputs = c.sim.inputs;
            c.sim = Simulation::new(
                self.kind.variant(),
                c.params.clone(),
                c.start_time,
                c.tolerance,
            )
            .map_err(|e| Fail::error(e.to_string()))?;
            c.sim.inputs = inputs;
            c.stale = false;
        }
        Ok(())
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.logger
            .set_debug_logging(on, categories)
            .map_err(Fail::error)
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0 && tol < 1.0) {
                return Err(Fail::error(format!(
                    "tolerance must be in (0, 1), got {tol}"
                )));
            }
        }
        if !start.is_finite() {
            return Err(Fail::error(format!(
                "start time must be finite, got {start}"
            )));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(Fail::error(format!(
                    "stop time must be finite and not before the start time {start}, got {stop}"
                )));
            }
        }
        let c = &mut self.core;
        c.tolerance = tolerance.unwrap_or(description::DEFAULT_TOLERANCE);
        c.start_time = start;
        c.stop_time = stop;
        c.stale = true;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.rebuild_if_stale()?;
        self.core.state = State::InitializationMode;
        Ok(())
    }

    /// fmi2ExitInitializationMode: to stepComplete (co-simulation) or eventMode (model exchange).
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.rebuild_if_stale()?;
        self.check_outputs_finite()?;
        self.core.state = if self.model_exchange {
            State::EventMode
        } else {
            State::StepComplete
        };
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.core.state = State::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the state after fmi2Instantiate (debug-logging settings kept).
    pub fn reset(&mut self) -> CallResult {
        self.core = Core::new(self.kind).map_err(Fail::error)?;
        Ok(())
    }

    fn lookup(&self, vr: fmi2ValueReference) -> CallResult<&'static Variable> {
        variables::by_vr(self.kind, vr).ok_or_else(|| {
            Fail::error(format!(
                "unknown value reference {vr} (no variable of {} has it)",
                self.kind.identifier()
            ))
        })
    }

    fn check_type(var: &Variable, want: Type, function: &str) -> CallResult {
        let ok = match want {
            Type::Real => var.ty == Type::Real,
            _ => matches!(var.ty, Type::Integer | Type::Enumeration(_)),
        };
        if ok {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "{} (vr {}) is of type {:?}, not reachable with {function}",
                var.name, var.vr, var.ty
            )))
        }
    }

    /// Reads the variables `vrs` of type `want`, handing each value to `write`.
    pub fn get(
        &mut self,
        vrs: &[fmi2ValueReference],
        want: Type,
        mut write: impl FnMut(usize, f64),
    ) -> CallResult {
        self.rebuild_if_stale()?;
        let function = if want == Type::Real {
            "fmi2GetReal"
        } else {
            "fmi2GetInteger"
        };
        let mut ev = Evaluated::default();
        for (k, &vr) in vrs.iter().enumerate() {
            let var = self.lookup(vr)?;
            Self::check_type(var, want, function)?;
            let v = variables::get(&self.core.sim, &mut ev, var.slot);
            if !v.is_finite() {
                return Err(Fail::discard(format!(
                    "{} (vr {vr}) is not finite ({v}) at t = {}",
                    var.name, self.core.sim.t
                )));
            }
            write(k, v);
        }
        Ok(())
    }

    fn settable(&self, var: &Variable) -> CallResult {
        let state = self.core.state;
        let running = matches!(
            state,
            State::StepComplete | State::EventMode | State::ContinuousTimeMode
        );
        let ok = match (var.causality, var.variability) {
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => state != State::ContinuousTimeMode,
            (Causality::Parameter, _) => !running,
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match var.causality {
            Causality::Parameter if var.variability == Variability::Tunable => {
                "a tunable parameter: in model exchange settable in event mode, not in continuous-time mode"
            }
            Causality::Parameter => "a fixed parameter, settable only before fmi2ExitInitializationMode",
            Causality::CalculatedParameter => "a calculated parameter and cannot be set",
            Causality::Output => "an output and cannot be set",
            Causality::Local => "a state or derivative: set states with fmi2SetContinuousStates",
            Causality::Independent => "the independent variable and cannot be set",
            Causality::Input => "an input",
        };
        Err(Fail::error(format!(
            "{} (vr {}) is {why}",
            var.name, var.vr
        )))
    }

    /// Writes `values` to the variables `vrs` of type `want`: all of them or, on any error,
    /// none.
    pub fn set(
        &mut self,
        vrs: &[fmi2ValueReference],
        want: Type,
        value: impl Fn(usize) -> f64,
    ) -> CallResult {
        let function = if want == Type::Real {
            "fmi2SetReal"
        } else {
            "fmi2SetInteger"
        };
        let mut params = self.core.params.clone();
        let mut inputs = self.core.sim.inputs;
        for (k, &vr) in vrs.iter().enumerate() {
            let var = self.lookup(vr)?;
            Self::check_type(var, want, function)?;
            self.settable(var)?;
            let v = value(k);
            let r = match var.causality {
                Causality::Parameter => variables::set_parameter(&mut params, var.slot, v),
                _ => variables::set_input(&mut inputs, var.slot, v),
            };
            r.map_err(|e| Fail::error(format!("{} (vr {vr}) = {v} rejected: {e}", var.name)))?;
        }
        let c = &mut self.core;
        if params != c.params {
            if matches!(c.state, State::StepComplete | State::EventMode) {
                let before = c.sim.x;
                variables::retune(&mut c.sim, &params);
                c.states_changed |= before != c.sim.x;
            } else {
                c.stale = true;
            }
            c.params = params;
        }
        c.sim.inputs = inputs;
        Ok(())
    }

    /// fmi2DoStep from `t` over `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        if !(h.is_finite() && h > 0.0) {
            return Err(Fail::error(format!(
                "communication step size must be finite and > 0, got {h}"
            )));
        }
        let now = self.core.sim.t;
        // Communication points are sums of steps: compare them with a tolerance, not ==.
        let eps = 1e-9 * now.abs().max(1.0);
        if !t.is_finite() || (t - now).abs() > eps {
            return Err(Fail::error(format!(
                "communication point {t} does not follow on the last one: the FMU is at t = {now}"
            )));
        }
        let t_end = t + h;
        if let Some(stop) = self.core.stop_time {
            if t_end > stop + eps {
                return Err(Fail::error(format!(
                    "step to {t_end} goes past the stop time {stop}"
                )));
            }
        }
        // t is sim.t up to rounding; keeping sim.t lets an unchanged importer continue the integrator.
        let result = self.core.sim.advance_to(t_end);
        self.debug(Category::Solver, || {
            format!("t = {}: {:?}", self.core.sim.t, self.core.sim.stats())
        });
        let c = &mut self.core;
        match result {
            // The integrator accepted only finite states; an output that still overflows (from
            // an absurd input) is refused where it is read, by fmi2GetReal with fmi2Discard, so
            // the step does not pay for evaluating every output.
            Ok(()) => Ok(()),
            Err(e) => {
                c.state = State::StepFailed;
                c.terminate_requested =
                    matches!(e, crate::model::solver::SolverError::NonFinite { .. });
                Err(Fail::discard(format!(
                    "integration from {t} to {t_end} stopped: {e}; the last successful time is {}",
                    c.sim.t
                )))
            }
        }
    }

    fn check_outputs_finite(&self) -> CallResult {
        if outputs_finite(&self.core.sim.outputs()) {
            Ok(())
        } else {
            Err(Fail::discard(format!(
                "outputs became non-finite at t = {}",
                self.core.sim.t
            )))
        }
    }

    /// fmi2GetRealStatus.
    pub fn real_status(&self, kind: fmi2StatusKind) -> CallResult<f64> {
        match kind {
            fmi2LastSuccessfulTime => Ok(self.core.sim.t),
            _ => Err(status_not_available(kind, "fmi2GetRealStatus")),
        }
    }

    /// fmi2GetBooleanStatus.
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> CallResult<bool> {
        match kind {
            fmi2Terminated => Ok(self.core.terminate_requested),
            _ => Err(status_not_available(kind, "fmi2GetBooleanStatus")),
        }
    }

    // -- FMU state -------------------------------------------------------------------------

    /// The saved state at address `id`, if this instance handed it out and it is not freed.
    fn saved_state(&self, id: usize) -> CallResult<&Snapshot> {
        self.saved
            .iter()
            .find(|b| address(b) == id)
            .map(|b| &**b)
            .ok_or_else(|| not_ours(id))
    }

    /// fmi2GetFMUstate: a copy of everything that evolves, into the existing state `id` or a new
    /// one; returns its address.
    pub fn get_fmu_state(&mut self, id: Option<usize>) -> CallResult<usize> {
        let snapshot = Snapshot {
            kind: self.kind,
            model_exchange: self.model_exchange,
            core: self.core.clone(),
        };
        self.store(snapshot, id)
    }

    /// Keeps `s` in the existing state `id` (which must be this instance's) or as a new state;
    /// returns its address.
    fn store(&mut self, s: Snapshot, id: Option<usize>) -> CallResult<usize> {
        let Some(id) = id else {
            let b = Box::new(s);
            let id = address(&b);
            self.saved.push(b);
            return Ok(id);
        };
        let slot = self
            .saved
            .iter_mut()
            .find(|b| address(b) == id)
            .ok_or_else(|| not_ours(id))?;
        **slot = s;
        Ok(id)
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&mut self, id: usize) -> CallResult {
        let s = self.saved_state(id)?;
        self.core = s.core.clone();
        Ok(())
    }

    /// fmi2FreeFMUstate.
    pub fn free_fmu_state(&mut self, id: usize) -> CallResult {
        let before = self.saved.len();
        self.saved.retain(|b| address(b) != id);
        if self.saved.len() == before {
            return Err(not_ours(id));
        }
        Ok(())
    }

    /// fmi2SerializedFMUstateSize and fmi2SerializeFMUstate: the bytes of state `id`.
    pub fn serialize_fmu_state(&self, id: usize) -> CallResult<Vec<u8>> {
        Ok(self.serialize(self.saved_state(id)?))
    }

    /// fmi2DeSerializeFMUstate into the existing state `id` or a new one; returns its address.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], id: Option<usize>) -> CallResult<usize> {
        let s = self.deserialize(bytes)?;
        self.store(s, id)
    }

    /// fmi2SerializeFMUstate's bytes for `s`.
    pub fn serialize(&self, s: &Snapshot) -> Vec<u8> {
        super::serial::serialize(s.kind, s.model_exchange, &|e| {
            let c = &s.core;
            e.u8(c.state as u8);
            crate::model::codec::put_params(e, &c.params);
            c.sim.encode(e);
            e.u8(u8::from(c.stale));
            e.f64(c.start_time);
            e.u8(u8::from(c.stop_time.is_some()));
            e.f64(c.stop_time.unwrap_or(0.0));
            e.f64(c.tolerance);
            e.u8(u8::from(c.terminate_requested));
            e.u8(u8::from(c.states_changed));
        })
    }

    /// fmi2DeSerializeFMUstate: checks identity, length and checksum, then every value.
    pub fn deserialize(&self, bytes: &[u8]) -> CallResult<Snapshot> {
        let core = super::serial::deserialize(self.kind, self.model_exchange, bytes, &|d| {
            let state = match d.u8()? {
                s if s == State::Instantiated as u8 => State::Instantiated,
                s if s == State::InitializationMode as u8 => State::InitializationMode,
                s if s == State::StepComplete as u8 => State::StepComplete,
                s if s == State::StepFailed as u8 => State::StepFailed,
                s if s == State::Terminated as u8 => State::Terminated,
                s if s == State::Error as u8 => State::Error,
                s if s == State::EventMode as u8 => State::EventMode,
                s if s == State::ContinuousTimeMode as u8 => State::ContinuousTimeMode,
                s => return Err(format!("bad instance state {s}")),
            };
            let params = crate::model::codec::get_params(d)?;
            let sim = Simulation::decode(self.kind.variant(), d)?;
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
            Ok(Core {
                state,
                params,
                sim,
                stale,
                start_time,
                stop_time: has_stop.then_some(stop),
                tolerance,
                terminate_requested,
                states_changed,
            })
        })
        .map_err(|e| Fail::error(format!("the serialized FMU state is not usable: {e}")))?;
        Ok(Snapshot {
            kind: self.kind,
            model_exchange: self.model_exchange,
            core,
        })
    }

    // -- Derivatives ------------------------------------------------------------------------

    /// fmi2GetDirectionalDerivative: sum_j d unknown_i / d known_j * seed_j, exactly.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        self.rebuild_if_stale()?;
        let mut seed_x = [0.0; NX];
        let mut seed_u = [0.0; N_INPUTS];
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let var = self.lookup(vr)?;
            if var.causality == Causality::Input {
                seed_u[variables::input_index(var.slot).unwrap_or(0)] += dv;
            } else if let Some(i) = variables::state_index(var.slot) {
                seed_x[i] += dv;
            } else {
                return Err(Fail::error(format!(
                    "known {} (vr {vr}) is neither an input nor a continuous state",
                    var.name
                )));
            }
        }
        let (outputs, dx) = self.core.sim.directional(&seed_x, &seed_u);
        for (k, &vr) in unknowns.iter().enumerate() {
            let var = self.lookup(vr)?;
            out[k] = match var.slot {
                Slot::Derivative(i) => dx[i].d,
                Slot::State(i) => seed_x[i],
                s => match variables::output_value(&outputs, s) {
                    Some(v) if var.causality == Causality::Output => v.d,
                    _ => {
                        return Err(Fail::error(format!(
                            "unknown {} (vr {vr}) is neither an output nor a state derivative",
                            var.name
                        )))
                    }
                },
            };
        }
        Ok(())
    }

    /// fmi2GetRealOutputDerivatives (orders up to 1).
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        let mut derivs = None;
        for (k, (&vr, &order)) in vrs.iter().zip(orders).enumerate() {
            let var = self.lookup(vr)?;
            if var.causality != Causality::Output || var.ty != Type::Real {
                return Err(Fail::error(format!(
                    "{} (vr {vr}) is not a Real output",
                    var.name
                )));
            }
            if order != 1 {
                return Err(Fail::error(format!(
                    "derivative order {order} of {} requested; maxOutputDerivativeOrder is 1",
                    var.name
                )));
            }
            let d = derivs.get_or_insert_with(|| self.core.sim.output_derivatives());
            out[k] = variables::output_value(d, var.slot)
                .map(|v| v.d)
                .unwrap_or(0.0);
        }
        Ok(())
    }

    /// fmi2SetRealInputDerivatives: the inputs follow their Taylor polynomial over the next
    /// steps (re-based at every communication point) until set again.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let mut sets = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &v) in vrs.iter().zip(orders).zip(values) {
            let var = self.lookup(vr)?;
            let i = variables::input_index(var.slot)
                .filter(|_| var.causality == Causality::Input)
                .ok_or_else(|| Fail::error(format!("{} (vr {vr}) is not an input", var.name)))?;
            if !(1..=MAX_INPUT_ORDER as i32).contains(&order) {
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
            self.core.sim.set_input_derivative(i, order, v);
        }
        Ok(())
    }

    // -- Model exchange ---------------------------------------------------------------------

    fn states(&self) -> std::ops::Range<usize> {
        variables::state_indices(self.kind)
    }

    fn check_nx(&self, nx: usize) -> CallResult {
        let n = self.states().len();
        if nx == n {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "{} has {n} continuous states, not {nx}",
                self.kind.identifier()
            )))
        }
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return Err(Fail::error(format!("time must be finite, got {t}")));
        }
        self.core.sim.t = t;
        Ok(())
    }

    /// fmi2SetContinuousStates.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.check_nx(x.len())?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(Fail::error(format!("state {k} is not finite: {}", x[k])));
        }
        let r = self.states();
        self.core.sim.x[r].copy_from_slice(x);
        Ok(())
    }

    /// fmi2GetContinuousStates.
    pub fn continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        self.check_nx(x.len())?;
        self.rebuild_if_stale()?;
        x.copy_from_slice(&self.core.sim.x[self.states()]);
        Ok(())
    }

    /// fmi2GetDerivatives.
    pub fn derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        self.check_nx(dx.len())?;
        self.rebuild_if_stale()?;
        let d = self.core.sim.derivatives();
        dx.copy_from_slice(&d[self.states()]);
        if let Some(k) = dx.iter().position(|v| !v.is_finite()) {
            return Err(Fail::discard(format!(
                "derivative {k} is not finite at t = {}",
                self.core.sim.t
            )));
        }
        Ok(())
    }

    /// fmi2GetNominalsOfContinuousStates.
    pub fn nominals(&self, out: &mut [f64]) -> CallResult {
        self.check_nx(out.len())?;
        out.copy_from_slice(&crate::model::system::NOMINALS[self.states()]);
        Ok(())
    }

    /// fmi2GetEventIndicators: the models have none.
    pub fn event_indicators(&self, n: usize) -> CallResult {
        if n == 0 {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "{} has no event indicators, not {n}",
                self.kind.identifier()
            )))
        }
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.core.state = State::EventMode;
        Ok(())
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.core.state = State::ContinuousTimeMode;
        Ok(())
    }

    /// fmi2NewDiscreteStates: nothing discrete; the end of the V/f ramp is a time event (the
    /// supply's frequency has a kink there).
    pub fn new_discrete_states(&mut self) -> CallResult<fmi2EventInfo> {
        let c = &mut self.core;
        let p = c.sim.model.params();
        let ramp_end = (self.kind != ModelKind::FlexibleArm
            && p.supply.mode == SupplyMode::Ramp
            && c.sim.t < p.supply.t_ramp * (1.0 - 1e-12))
            .then_some(p.supply.t_ramp);
        let info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2False,
            terminateSimulation: fmi2False,
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: if c.states_changed {
                fmi2True
            } else {
                fmi2False
            },
            nextEventTimeDefined: if ramp_end.is_some() {
                fmi2True
            } else {
                fmi2False
            },
            nextEventTime: ramp_end.unwrap_or(0.0),
        };
        c.states_changed = false;
        Ok(info)
    }
}

fn outputs_finite(o: &crate::model::Outputs) -> bool {
    [o.speed, o.theta, o.torque, o.x, o.v, o.a, o.w_tip, o.f_base]
        .iter()
        .chain(o.i.iter())
        .chain(o.w_mode.iter())
        .all(|v| v.is_finite())
}

fn not_ours(id: usize) -> Fail {
    Fail::error(format!(
        "FMUstate {id:#x} is not an FMU state of this instance (or was freed)"
    ))
}

/// The address of a saved state: its identity as an fmi2FMUstate.
fn address(b: &Snapshot) -> usize {
    b as *const Snapshot as usize
}

/// Status kinds the FMU cannot answer return fmi2Discard (FMI 2.0 §4.2.3); values outside the
/// enumeration are an error.
pub fn status_not_available(kind: fmi2StatusKind, function: &str) -> Fail {
    match kind {
        fmi2DoStepStatus | fmi2PendingStatus | fmi2LastSuccessfulTime | fmi2Terminated => {
            Fail::discard(format!(
            "status kind {kind} is not available from {function}: DoStep never returns fmi2Pending"
        ))
        }
        _ => Fail::error(format!("unknown fmi2StatusKind {kind}")),
    }
}
