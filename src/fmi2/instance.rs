//! One FMI 2.0 instance: the co-simulation and model-exchange state machines over the shared
//! [`Core`]. Every method returns `Result<_, Fail>`; the exports turn that into an
//! `fmi2Status` once.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

use super::description;
use super::logger::{Category, Logger};
use crate::fmu::core::wrong_type;
use crate::fmu::serial::Interface;
use crate::fmu::store::{Framing, Snapshot, Store};
use crate::fmu::{check_call, CallSite, Engine, Phase, Severity};
use crate::model::Simulation;
use crate::variables::{ModelKind, Type, Variable};
use fmi_sys::fmi2::*;
use std::fmt;

pub use crate::fmu::{CallResult, Fail};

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

/// An instance of one of the models.
#[derive(Debug)]
pub struct Instance {
    model_exchange: bool,
    pub(crate) logger: Logger,
    state: State,
    core: Engine,
    /// The FMU states this instance handed out.
    saved: Store<Snapshot<State>>,
    /// A warning was logged during the current call.
    warned: bool,
}

impl Instance {
    /// A new instance of `kind` in state instantiated, with default parameters.
    pub fn new(kind: ModelKind, model_exchange: bool, logger: Logger) -> Result<Instance, String> {
        Ok(Instance {
            model_exchange,
            logger,
            state: State::Instantiated,
            core: Engine::new(kind)?,
            saved: Store::default(),
            warned: false,
        })
    }

    /// The model this instance runs.
    pub fn kind(&self) -> ModelKind {
        self.core.kind()
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The plant's simulation (for tests and debugging; None for the controller).
    pub fn simulation(&self) -> Option<&Simulation> {
        self.core.simulation()
    }

    /// Checks that `f` may be called now, for this kind of instance.
    pub fn check_state(&self, f: Function) -> CallResult {
        let site = CallSite {
            model_exchange: self.model_exchange,
            cs_only: is_cs_only(f),
            me_only: is_me_only(f),
            allowed: if self.model_exchange {
                me_allowed(f)
            } else {
                cs_allowed(f)
            },
            state: self.state as u32,
        };
        check_call(site, &self.state)
    }

    /// Logs a failed call of `function` and moves to the error state on fmi2Error (a Discard
    /// leaves the state to the call that discarded).
    pub fn fail(&mut self, function: &str, fail: &Fail) -> fmi2Status {
        let (status, cat) = match fail.severity {
            Severity::Discard => (fmi2Discard, Category::Discard),
            Severity::Error => (fmi2Error, Category::Error),
        };
        self.logger
            .log(status, cat, &format!("{function}: {}", fail.message));
        if status == fmi2Error {
            self.state = State::Error;
        }
        status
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
        self.core.setup_experiment(tolerance, start, stop)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.core.rebuild_if_stale()?;
        self.state = State::InitializationMode;
        Ok(())
    }

    /// fmi2ExitInitializationMode: to stepComplete (co-simulation) or eventMode (model exchange).
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.core.finish_initialization()?;
        self.state = if self.model_exchange {
            State::EventMode
        } else {
            State::StepComplete
        };
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.state = State::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the state after fmi2Instantiate (debug-logging settings kept).
    pub fn reset(&mut self) -> CallResult {
        self.core = Engine::new(self.kind()).map_err(Fail::error)?;
        self.state = State::Instantiated;
        Ok(())
    }

    /// Reads the variables `vrs` of type `want`, handing each value to `write`.
    pub fn get(
        &mut self,
        vrs: &[fmi2ValueReference],
        want: Type,
        write: impl FnMut(usize, f64),
    ) -> CallResult {
        let (kind, function) = (self.kind(), function_name(want, "Get"));
        let vars = vrs.iter().map(|&vr| typed(kind, vr, want, function));
        self.core.get(vars, write)
    }

    /// The core's phase for a set in the current state.
    fn phase(&self) -> Phase {
        match self.state {
            State::StepComplete | State::EventMode => Phase::Running,
            State::ContinuousTimeMode => Phase::ContinuousTime,
            // Instantiated, initialization mode; the state table refuses the others.
            _ => Phase::Configuring,
        }
    }

    /// Writes `values` to the variables `vrs` of type `want`: all of them or, on any error,
    /// none.
    pub fn set(
        &mut self,
        vrs: &[fmi2ValueReference],
        want: Type,
        value: impl Fn(usize) -> f64,
    ) -> CallResult {
        let (kind, function, phase) = (self.kind(), function_name(want, "Set"), self.phase());
        let items = vrs
            .iter()
            .enumerate()
            .map(|(k, &vr)| Ok((typed(kind, vr, want, function)?, value(k))));
        self.core.set(items, phase)
    }

    /// fmi2DoStep from `t` over `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let t_end = self.core.check_step(t, h)?;
        let result = self.core.advance(t_end, false, false).map(|_| ());
        self.debug(Category::Solver, || {
            format!("t = {}: {}", self.core.time(), self.core.stats())
        });
        if result.is_err() {
            self.state = State::StepFailed;
        }
        result
    }

    /// fmi2GetRealStatus.
    pub fn real_status(&self, kind: fmi2StatusKind) -> CallResult<f64> {
        match kind {
            fmi2LastSuccessfulTime => Ok(self.core.time()),
            _ => Err(status_not_available(kind, "fmi2GetRealStatus")),
        }
    }

    /// fmi2GetBooleanStatus.
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> CallResult<bool> {
        match kind {
            fmi2Terminated => Ok(self.core.terminate_requested()),
            _ => Err(status_not_available(kind, "fmi2GetBooleanStatus")),
        }
    }

    // -- FMU state -------------------------------------------------------------------------

    /// fmi2GetFMUstate: a copy of everything that evolves, into the existing state `id` or a new
    /// one; returns its address.
    pub fn get_fmu_state(&mut self, id: Option<usize>) -> CallResult<usize> {
        self.saved.save(self.state, &self.core, id)
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&mut self, id: usize) -> CallResult {
        (self.state, self.core) = self.saved.restore(id)?;
        Ok(())
    }

    /// fmi2FreeFMUstate.
    pub fn free_fmu_state(&mut self, id: usize) -> CallResult {
        self.saved.free(id)
    }

    /// fmi2SerializedFMUstateSize and fmi2SerializeFMUstate: the bytes of state `id`.
    pub fn serialize_fmu_state(&self, id: usize) -> CallResult<Vec<u8>> {
        self.saved
            .serialize(id, &self.framing(&description::guid(self.kind())))
    }

    /// fmi2DeSerializeFMUstate into the existing state `id` or a new one; returns its address.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], id: Option<usize>) -> CallResult<usize> {
        let (kind, guid) = (self.kind(), description::guid(self.kind()));
        let framing = self.framing(&guid);
        self.saved.deserialize(kind, bytes, &framing, id)
    }

    fn framing<'a>(&self, guid: &'a str) -> Framing<'a, State> {
        Framing {
            interface: if self.model_exchange {
                Interface::Fmi2ModelExchange
            } else {
                Interface::Fmi2CoSimulation
            },
            token: guid,
            to_byte: |s| s as u8,
            from_byte: |b| {
                [
                    State::Instantiated,
                    State::InitializationMode,
                    State::StepComplete,
                    State::StepFailed,
                    State::Terminated,
                    State::Error,
                    State::EventMode,
                    State::ContinuousTimeMode,
                ]
                .into_iter()
                .find(|s| *s as u8 == b)
            },
        }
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
        let u = self.lookup_all(unknowns)?;
        let k = self.lookup_all(knowns)?;
        self.core.directional_derivative(&u, &k, seed, out)
    }

    fn lookup_all(&self, vrs: &[u32]) -> CallResult<Vec<&'static Variable>> {
        let kind = self.kind();
        vrs.iter().map(|&vr| lookup(kind, vr)).collect()
    }

    /// fmi2GetRealOutputDerivatives (orders up to 1).
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        let vars = self.lookup_all(vrs)?;
        self.core
            .output_derivatives(&vars, |k| i64::from(orders[k]), out)
    }

    /// fmi2SetRealInputDerivatives: the inputs follow their Taylor polynomial over the next
    /// steps (re-based at every communication point) until set again.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let kind = self.kind();
        self.core.set_input_derivatives(vrs.len(), |k| {
            Ok((lookup(kind, vrs[k])?, i64::from(orders[k]), values[k]))
        })
    }

    // -- Model exchange ---------------------------------------------------------------------

    /// The shared core, for the model-exchange calls that need nothing of FMI 2.0.
    pub fn core(&mut self) -> &mut Engine {
        &mut self.core
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.state = State::EventMode;
        Ok(())
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.state = State::ContinuousTimeMode;
        Ok(())
    }

    /// fmi2NewDiscreteStates: the sampled drives' samples due now, then one round of the event
    /// iteration of the friction and stops (newDiscreteStatesNeeded while a round changes a
    /// mode; an axis set to rest, or a sample, changes the continuous states); the model's time
    /// events (the end of the V/f ramp, the servo move's phase boundaries, the next sample) are
    /// announced one at a time. A Zeno sequence asks the importer to
    /// terminate, with a warning.
    pub fn new_discrete_states(&mut self) -> CallResult<fmi2EventInfo> {
        let d = self.core.update_discrete_states()?;
        if let Some(why) = &d.terminate {
            self.warn("fmi2NewDiscreteStates", why);
        }
        self.debug(Category::Solver, || {
            format!(
                "fmi2NewDiscreteStates at t = {}: mode {:?}, again {}, next time event {:?}",
                self.core.time(),
                self.core.simulation().map(|s| *s.mode()),
                d.needs_update,
                d.next_time_event
            )
        });
        let flag = |b: bool| if b { fmi2True } else { fmi2False };
        Ok(fmi2EventInfo {
            newDiscreteStatesNeeded: flag(d.needs_update && d.terminate.is_none()),
            terminateSimulation: flag(d.terminate.is_some()),
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: flag(d.states_changed),
            nextEventTimeDefined: flag(d.next_time_event.is_some()),
            nextEventTime: d.next_time_event.unwrap_or(0.0),
        })
    }
}

/// "fmi2GetReal" and the like.
fn function_name(want: Type, verb: &str) -> &'static str {
    match (want, verb) {
        (Type::Real, "Get") => "fmi2GetReal",
        (Type::Real, _) => "fmi2SetReal",
        (Type::Boolean, "Get") => "fmi2GetBoolean",
        (Type::Boolean, _) => "fmi2SetBoolean",
        (_, "Get") => "fmi2GetInteger",
        _ => "fmi2SetInteger",
    }
}

/// The variable of `kind` with value reference `vr` among those the FMI 2.0 model description
/// declares ([`description::declares`]): the independent variable's value reference is
/// unknown here, as to every importer that reads the description.
fn lookup(kind: ModelKind, vr: fmi2ValueReference) -> CallResult<&'static Variable> {
    let var = crate::fmu::core::lookup(kind, vr)?;
    if description::declares(var) {
        Ok(var)
    } else {
        Err(Fail::error(format!(
            "unknown value reference {vr} (no variable of {} has it in FMI 2.0, which declares \
             no independent variable; in co-simulation fmi2GetRealStatus(fmi2LastSuccessfulTime) \
             gives the time)",
            kind.identifier()
        )))
    }
}

/// The variable `vr` of `kind`, of type `want` (Integer also reaches enumerations, which FMI
/// 2.0 declares Integer).
fn typed(
    kind: ModelKind,
    vr: fmi2ValueReference,
    want: Type,
    function: &str,
) -> CallResult<&'static Variable> {
    let var = lookup(kind, vr)?;
    let ok = match want {
        Type::Real => var.ty == Type::Real,
        Type::Boolean => var.ty == Type::Boolean,
        _ => matches!(var.ty, Type::Integer | Type::Enumeration(_)),
    };
    if ok {
        Ok(var)
    } else {
        Err(wrong_type(var, function))
    }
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
