//! One FMU instance: the co-simulation state machine and the safe Rust behind every export.
//! Every method returns `Result<_, Fail>`; the exports turn that into an `fmi2Status` once.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

use super::description;
use super::logger::{Category, Logger};
use super::types::*;
use crate::model::{Outputs, Params, Simulation};
use crate::variables::{self, Causality, ModelKind, Type, Variability, Variable};
use std::fmt;

/// Co-simulation states (FMI 2.0 §4.2.4). `stepInProgress` and `stepCanceled` are never
/// entered: DoStep runs to completion before it returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    Terminated = 1 << 4,
    Error = 1 << 5,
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
        };
        f.write_str(s)
    }
}

/// The exported functions that take an instance, for the state table.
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
    FmuState,
    DirectionalDerivative,
    DoStep,
    CancelStep,
    GetStatus,
    InputDerivatives,
    OutputDerivatives,
    ModelExchange,
}

const INSTANTIATED: u32 = State::Instantiated as u32;
const INIT: u32 = State::InitializationMode as u32;
const COMPLETE: u32 = State::StepComplete as u32;
const FAILED: u32 = State::StepFailed as u32;
const TERMINATED: u32 = State::Terminated as u32;
const ERROR: u32 = State::Error as u32;
const ANY: u32 = INSTANTIATED | INIT | COMPLETE | FAILED | TERMINATED | ERROR;

/// The state machine in one table: the states each function may be called in.
fn allowed_states(f: Function) -> u32 {
    match f {
        Function::SetDebugLogging => ANY,
        Function::SetupExperiment => INSTANTIATED,
        Function::EnterInitializationMode => INSTANTIATED,
        Function::ExitInitializationMode => INIT,
        Function::Terminate => COMPLETE | FAILED,
        Function::Reset => ANY,
        Function::GetValues => INIT | COMPLETE | FAILED | TERMINATED | ERROR,
        Function::SetValues => INSTANTIATED | INIT | COMPLETE,
        Function::FmuState => INSTANTIATED | INIT | COMPLETE | FAILED | TERMINATED | ERROR,
        Function::DirectionalDerivative => INIT | COMPLETE | FAILED | TERMINATED | ERROR,
        Function::DoStep => COMPLETE,
        // Only while a step is in progress, which never happens here.
        Function::CancelStep => 0,
        Function::GetStatus => COMPLETE | FAILED | TERMINATED,
        Function::InputDerivatives => INIT | COMPLETE,
        Function::OutputDerivatives => COMPLETE | FAILED,
        // Refused in the call itself, with a message that says why.
        Function::ModelExchange => ANY,
    }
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

/// A co-simulation instance of one of the models.
#[derive(Debug)]
pub struct Instance {
    kind: ModelKind,
    pub(crate) logger: Logger,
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
    /// A warning was logged during the current call.
    warned: bool,
}

impl Instance {
    /// A new instance of `kind` in state instantiated, with default parameters.
    pub fn new(kind: ModelKind, logger: Logger) -> Result<Instance, String> {
        let params = Params::default();
        let sim = Simulation::new(
            kind.variant(),
            params.clone(),
            description::DEFAULT_START,
            description::DEFAULT_TOLERANCE,
        )
        .map_err(|e| format!("default parameters rejected: {e}"))?;
        Ok(Instance {
            kind,
            logger,
            state: State::Instantiated,
            params,
            sim,
            stale: false,
            start_time: description::DEFAULT_START,
            stop_time: None,
            tolerance: description::DEFAULT_TOLERANCE,
            terminate_requested: false,
            warned: false,
        })
    }

    /// The model this instance runs.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The simulation (for tests and debugging).
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// Checks that `f` may be called now.
    pub fn check_state(&self, f: Function) -> CallResult {
        if allowed_states(f) & self.state as u32 != 0 {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "illegal call sequence: not allowed in state {}",
                self.state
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
            self.state = State::Error;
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
        if self.stale {
            let inputs = self.sim.inputs;
            self.sim = Simulation::new(
                self.kind.variant(),
                self.params.clone(),
                self.start_time,
                self.tolerance,
            )
            .map_err(|e| Fail::error(e.to_string()))?;
            self.sim.inputs = inputs;
            self.stale = false;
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
        self.tolerance = tolerance.unwrap_or(description::DEFAULT_TOLERANCE);
        self.start_time = start;
        self.stop_time = stop;
        self.stale = true;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.rebuild_if_stale()?;
        self.state = State::InitializationMode;
        Ok(())
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.rebuild_if_stale()?;
        self.check_outputs_finite()?;
        self.state = State::StepComplete;
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.state = State::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the state after fmi2Instantiate (debug-logging settings kept).
    pub fn reset(&mut self) -> CallResult {
        let params = Params::default();
        self.sim = Simulation::new(
            self.kind.variant(),
            params.clone(),
            description::DEFAULT_START,
            description::DEFAULT_TOLERANCE,
        )
        .map_err(|e| Fail::error(format!("default parameters rejected: {e}")))?;
        self.params = params;
        self.state = State::Instantiated;
        self.stale = false;
        self.start_time = description::DEFAULT_START;
        self.stop_time = None;
        self.tolerance = description::DEFAULT_TOLERANCE;
        self.terminate_requested = false;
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

    /// Reads the variables `vrs` of type `want` into `values`.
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
        let mut out: Option<Outputs> = None;
        for (k, &vr) in vrs.iter().enumerate() {
            let var = self.lookup(vr)?;
            Self::check_type(var, want, function)?;
            let outputs = match var.causality {
                Causality::Output => *out.get_or_insert_with(|| self.sim.outputs()),
                _ => Outputs::default(),
            };
            write(k, variables::get(&self.sim, &outputs, var.slot));
        }
        Ok(())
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
        let mut params = self.params.clone();
        let mut inputs = self.sim.inputs;
        for (k, &vr) in vrs.iter().enumerate() {
            let var = self.lookup(vr)?;
            Self::check_type(var, want, function)?;
            let v = value(k);
            let settable = match (var.causality, var.variability) {
                (Causality::Parameter, Variability::Tunable) | (Causality::Input, _) => true,
                (Causality::Parameter, _) => self.state != State::StepComplete,
                _ => false,
            };
            if !settable {
                let why = match var.causality {
                    Causality::Parameter => {
                        "a fixed parameter, settable only before fmi2ExitInitializationMode"
                    }
                    Causality::CalculatedParameter => "a calculated parameter and cannot be set",
                    Causality::Output => "an output and cannot be set",
                    _ => "the independent variable and cannot be set",
                };
                return Err(Fail::error(format!("{} (vr {vr}) is {why}", var.name)));
            }
            let r = match var.causality {
                Causality::Parameter => variables::set_parameter(&mut params, var.slot, v),
                _ => variables::set_input(&mut inputs, var.slot, v),
            };
            r.map_err(|e| Fail::error(format!("{} (vr {vr}) = {v} rejected: {e}", var.name)))?;
        }
        if params != self.params {
            if self.state == State::StepComplete {
                variables::retune(&mut self.sim, &params);
            } else {
                self.stale = true;
            }
            self.params = params;
        }
        self.sim.inputs = inputs;
        Ok(())
    }

    /// fmi2DoStep from `t` over `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        if !(h.is_finite() && h > 0.0) {
            return Err(Fail::error(format!(
                "communication step size must be finite and > 0, got {h}"
            )));
        }
        let now = self.sim.t;
        // Communication points are sums of steps: compare them with a tolerance, not ==.
        let eps = 1e-9 * now.abs().max(1.0);
        if !t.is_finite() || (t - now).abs() > eps {
            return Err(Fail::error(format!(
                "communication point {t} does not follow on the last one: the FMU is at t = {now}"
            )));
        }
        let t_end = t + h;
        if let Some(stop) = self.stop_time {
            if t_end > stop + eps {
                return Err(Fail::error(format!(
                    "step to {t_end} goes past the stop time {stop}"
                )));
            }
        }
        self.sim.t = t;
        let result = self.sim.advance_to(t_end);
        self.debug(Category::Solver, || {
            format!("t = {}: {:?}", self.sim.t, self.sim.stats())
        });
        match result {
            Ok(()) => self.check_outputs_finite().inspect_err(|_| {
                self.state = State::StepFailed;
                self.terminate_requested = true;
            }),
            Err(e) => {
                self.state = State::StepFailed;
                self.terminate_requested =
                    matches!(e, crate::model::solver::SolverError::NonFinite { .. });
                Err(Fail::discard(format!(
                    "integration from {t} to {t_end} stopped: {e}; the last successful time is {}",
                    self.sim.t
                )))
            }
        }
    }

    fn check_outputs_finite(&self) -> CallResult {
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
                self.sim.t
            )))
        }
    }

    /// fmi2GetRealStatus.
    pub fn real_status(&self, kind: fmi2StatusKind) -> CallResult<f64> {
        match kind {
            fmi2LastSuccessfulTime => Ok(self.sim.t),
            _ => Err(status_not_available(kind, "fmi2GetRealStatus")),
        }
    }

    /// fmi2GetBooleanStatus.
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> CallResult<bool> {
        match kind {
            fmi2Terminated => Ok(self.terminate_requested),
            _ => Err(status_not_available(kind, "fmi2GetBooleanStatus")),
        }
    }

    /// A capability this FMU does not declare.
    pub fn unsupported(&self, what: &str) -> Fail {
        Fail::error(format!(
            "not supported: {what} (see the <CoSimulation> flags of the model description)"
        ))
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
