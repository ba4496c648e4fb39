//! What the reliability tests share: the FMI functions as data, the state tables of the
//! implementation's rules (the oracle), instances driven into every reachable state, and the
//! checks made after every call.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

pub use crate::common::{deserialize, free_state, get_state, serialize};
use crate::common::{Fmu, Message};
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::description as fmi2;
use rp_fmu::fmi2::exports::*;
use rp_fmu::fmi2::instance::{Instance, State};
use rp_fmu::variables::{self, Causality, ModelKind, Type, Variability, Variable};

/// The exported functions that take an instance (fmi2Instantiate, fmi2FreeInstance,
/// fmi2GetTypesPlatform and fmi2GetVersion are the other four of the 44).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Api {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

impl Api {
    pub const ALL: [Api; 40] = [
        Api::SetDebugLogging,
        Api::SetupExperiment,
        Api::EnterInitializationMode,
        Api::ExitInitializationMode,
        Api::Terminate,
        Api::Reset,
        Api::GetReal,
        Api::GetInteger,
        Api::GetBoolean,
        Api::GetString,
        Api::SetReal,
        Api::SetInteger,
        Api::SetBoolean,
        Api::SetString,
        Api::GetFMUstate,
        Api::SetFMUstate,
        Api::FreeFMUstate,
        Api::SerializedFMUstateSize,
        Api::SerializeFMUstate,
        Api::DeSerializeFMUstate,
        Api::GetDirectionalDerivative,
        Api::SetRealInputDerivatives,
        Api::GetRealOutputDerivatives,
        Api::DoStep,
        Api::CancelStep,
        Api::GetStatus,
        Api::GetRealStatus,
        Api::GetIntegerStatus,
        Api::GetBooleanStatus,
        Api::GetStringStatus,
        Api::EnterEventMode,
        Api::NewDiscreteStates,
        Api::EnterContinuousTimeMode,
        Api::CompletedIntegratorStep,
        Api::SetTime,
        Api::SetContinuousStates,
        Api::GetDerivatives,
        Api::GetEventIndicators,
        Api::GetContinuousStates,
        Api::GetNominalsOfContinuousStates,
    ];

    /// The C name, e.g. "fmi2GetReal": the prefix of every message the call logs.
    pub fn name(self) -> String {
        format!("fmi2{self:?}")
    }

    /// Co-simulation only.
    pub fn cs_only(self) -> bool {
        use Api::*;
        matches!(
            self,
            SetRealInputDerivatives
                | GetRealOutputDerivatives
                | DoStep
                | CancelStep
                | GetStatus
                | GetRealStatus
                | GetIntegerStatus
                | GetBooleanStatus
                | GetStringStatus
        )
    }

    /// Model exchange only.
    pub fn me_only(self) -> bool {
        use Api::*;
        matches!(
            self,
            EnterEventMode
                | NewDiscreteStates
                | EnterContinuousTimeMode
                | CompletedIntegratorStep
                | SetTime
                | SetContinuousStates
                | GetDerivatives
                | GetEventIndicators
                | GetContinuousStates
                | GetNominalsOfContinuousStates
        )
    }
}

/// Every state an instance can be brought into, per interface.
pub const CS_STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
];
pub const ME_STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::EventMode,
    State::ContinuousTimeMode,
    State::Terminated,
    State::Error,
];

/// Whether `api` may be called in `s`: the FMI 2.0 state tables (§4.2.4 co-simulation, §3.2.3
/// model exchange) as this FMU implements them (findings F2 to F4 of the first run are fixed).
pub fn allowed(api: Api, me: bool, s: State) -> bool {
    use Api::*;
    use State::*;
    if (me && api.cs_only()) || (!me && api.me_only()) {
        return false;
    }
    match api {
        SetDebugLogging
        | Reset
        | GetFMUstate
        | SetFMUstate
        | FreeFMUstate
        | SerializedFMUstateSize
        | SerializeFMUstate
        | DeSerializeFMUstate => true,
        SetupExperiment | EnterInitializationMode => s == Instantiated,
        ExitInitializationMode => s == InitializationMode,
        Terminate if me => matches!(s, EventMode | ContinuousTimeMode),
        Terminate => matches!(s, StepComplete | StepFailed),
        GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative if me => {
            matches!(
                s,
                InitializationMode | EventMode | ContinuousTimeMode | Terminated | Error
            )
        }
        GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => matches!(
            s,
            InitializationMode | StepComplete | StepFailed | Terminated | Error
        ),
        SetReal if me => matches!(
            s,
            Instantiated | InitializationMode | EventMode | ContinuousTimeMode
        ),
        // No discrete change in continuous-time mode (§3.2.3).
        SetInteger | SetBoolean | SetString if me => {
            matches!(s, Instantiated | InitializationMode | EventMode)
        }
        SetReal | SetInteger | SetBoolean | SetString => {
            matches!(s, Instantiated | InitializationMode | StepComplete)
        }
        SetRealInputDerivatives => matches!(s, Instantiated | InitializationMode | StepComplete),
        GetRealOutputDerivatives => matches!(s, StepComplete | StepFailed | Terminated | Error),
        DoStep => s == StepComplete,
        // Only in stepInProgress, which DoStep never leaves the instance in.
        CancelStep => false,
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            matches!(s, StepComplete | StepFailed | Terminated)
        }
        EnterEventMode | SetTime => matches!(s, EventMode | ContinuousTimeMode),
        NewDiscreteStates | EnterContinuousTimeMode => s == EventMode,
        CompletedIntegratorStep | SetContinuousStates => s == ContinuousTimeMode,
        GetDerivatives | GetEventIndicators | GetContinuousStates => matches!(
            s,
            InitializationMode | EventMode | ContinuousTimeMode | Terminated | Error
        ),
        GetNominalsOfContinuousStates => matches!(
            s,
            Instantiated | InitializationMode | EventMode | ContinuousTimeMode | Terminated | Error
        ),
    }
}

/// The state after `api` returned `status` in state `s` (fmi2SetFMUstate: the saved state,
/// which the caller knows).
pub fn next_state(api: Api, me: bool, s: State, status: fmi2Status) -> State {
    use Api::*;
    match status {
        // Every fmi2Error moves the instance to the error state.
        fmi2Error | fmi2Fatal => State::Error,
        // A Discard from DoStep leaves the step failed; any other Discard changes nothing.
        fmi2Discard if api == DoStep => State::StepFailed,
        fmi2Discard => s,
        _ => match api {
            EnterInitializationMode => State::InitializationMode,
            ExitInitializationMode if me => State::EventMode,
            ExitInitializationMode => State::StepComplete,
            Terminate => State::Terminated,
            Reset => State::Instantiated,
            EnterEventMode => State::EventMode,
            EnterContinuousTimeMode => State::ContinuousTimeMode,
            DoStep => State::StepComplete,
            _ => s,
        },
    }
}

/// Whether a variable may be set in state `s` by the implementation's rules: inputs always
/// (where setting is allowed at all), tunable parameters except in continuous-time mode, fixed
/// parameters only before fmi2ExitInitializationMode; nothing else ever.
pub fn settable(v: &Variable, s: State) -> bool {
    let running = matches!(
        s,
        State::StepComplete | State::EventMode | State::ContinuousTimeMode
    );
    match (v.causality, v.variability) {
        (Causality::Input, _) => true,
        (Causality::Parameter, Variability::Tunable) => s != State::ContinuousTimeMode,
        (Causality::Parameter, _) => !running,
        _ => false,
    }
}

pub fn is_int(v: &Variable) -> bool {
    matches!(v.ty, Type::Integer | Type::Enumeration(_))
}

/// A status as its C name, for messages.
pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2OK => "fmi2OK",
        fmi2Warning => "fmi2Warning",
        fmi2Discard => "fmi2Discard",
        fmi2Error => "fmi2Error",
        fmi2Fatal => "fmi2Fatal",
        fmi2Pending => "fmi2Pending",
        _ => "(not a status)",
    }
}

// -- Peeking at the instance ---------------------------------------------------------------------

/// The instance behind the component pointer (white-box: the state the test models is checked
/// against the one the instance is really in).
pub fn instance(fmu: &Fmu) -> &Instance {
    // SAFETY: `fmu.c` came from fmi2Instantiate, is not freed while `fmu` lives, and no FMI call
    // runs while this reference is used.
    unsafe { &*(fmu.c as *const Instance) }
}

pub fn state_of(fmu: &Fmu) -> State {
    instance(fmu).state()
}

pub fn sim_time(fmu: &Fmu) -> f64 {
    instance(fmu).simulation().expect("a plant model").t()
}

/// The whole state vector of the simulation.
pub fn sim_state(fmu: &Fmu) -> rp_fmu::model::State {
    *instance(fmu).simulation().expect("a plant model").x()
}

// -- Variables of a model ---------------------------------------------------------------------

pub fn find(kind: ModelKind, pred: impl Fn(&Variable) -> bool) -> Option<&'static Variable> {
    fmi2::variables(kind).find(|v| pred(v))
}

pub fn named(kind: ModelKind, name: &str) -> Option<&'static Variable> {
    find(kind, |v| v.name == name)
}

pub fn has_motor(kind: ModelKind) -> bool {
    kind != ModelKind::FlexibleArm
}

pub fn outputs(kind: ModelKind) -> Vec<u32> {
    fmi2::variables(kind)
        .filter(|v| v.causality == Causality::Output && v.ty == Type::Real)
        .map(|v| v.vr)
        .collect()
}

pub fn reals(kind: ModelKind) -> Vec<u32> {
    fmi2::variables(kind)
        .filter(|v| v.ty == Type::Real)
        .map(|v| v.vr)
        .collect()
}

pub fn ints(kind: ModelKind) -> Vec<u32> {
    fmi2::variables(kind)
        .filter(|v| is_int(v))
        .map(|v| v.vr)
        .collect()
}

pub fn nx(kind: ModelKind) -> usize {
    variables::state_indices(kind).len()
}

/// The number of event indicators.
pub fn nz(kind: ModelKind) -> usize {
    variables::event_indicator_count(kind)
}

/// A value reference that another model has but `kind` does not.
pub fn foreign_vr(kind: ModelKind) -> u32 {
    variables::table()
        .iter()
        .find(|v| !v.in_model(kind))
        .map(|v| v.vr)
        .expect("every model lacks some variable of another")
}

/// Value references no model has, plus one of another model and the independent variable's
/// (which FMI 2.0 does not declare).
pub fn garbage_vrs(kind: ModelKind) -> Vec<u32> {
    vec![99_999, u32::MAX, 1_000_000, 299, foreign_vr(kind), 0]
}

/// Whether the message list holds one with `status` that names `function`.
pub fn logged(msgs: &[Message], status: fmi2Status, function: &str) -> bool {
    msgs.iter()
        .any(|m| m.status == status && m.text.starts_with(function))
}

/// Panics if a panic was caught inside the library: that message must never appear.
pub fn assert_no_internal_error(msgs: &[Message], context: &dyn Fn() -> String) {
    if let Some(m) = msgs.iter().find(|m| m.text.contains("internal error")) {
        panic!(
            "a panic was caught at the FFI boundary ({}): {m:?}",
            context()
        );
    }
}

// -- Driving an instance into a state ---------------------------------------------------------

/// Setup (tolerance 1e-6, start 0, no stop time) and enter initialization.
pub fn enter_init(fmu: &Fmu) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 1, 1e-6, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
    }
}

/// A new instance of `kind` (model exchange if `me`) brought into state `s`, its log emptied.
pub fn reach(kind: ModelKind, me: bool, s: State) -> Fmu {
    let fmu = if me {
        Fmu::new_me(kind)
    } else {
        Fmu::new(kind)
    };
    bring(&fmu, me, s);
    assert_eq!(state_of(&fmu), s, "{kind:?} could not be brought to {s}");
    fmu.log.take();
    fmu
}

/// Brings a just-instantiated or reset instance into state `s`.
pub fn bring(fmu: &Fmu, me: bool, s: State) {
    let c = fmu.c;
    let running = if me {
        State::EventMode
    } else {
        State::StepComplete
    };
    let exit = || unsafe {
        assert_eq!(
            fmi2ExitInitializationMode(c),
            fmi2OK,
            "{:?}",
            fmu.log.take()
        )
    };
    unsafe {
        match s {
            State::Instantiated => {}
            State::InitializationMode => enter_init(fmu),
            State::StepComplete => {
                enter_init(fmu);
                exit();
                assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2OK);
            }
            State::StepFailed => {
                // A finite but absurd input: the integration cannot go on and says so.
                let name = if has_motor(fmu.kind) {
                    assert_eq!(fmu.set_int("supply.mode", 4), fmi2OK);
                    "supply.u_a"
                } else {
                    "base.a"
                };
                enter_init(fmu);
                exit();
                assert_eq!(fmu.set(name, 1e308), fmi2OK);
                assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Discard);
            }
            State::Terminated => {
                bring(fmu, me, running);
                assert_eq!(fmi2Terminate(c), fmi2OK);
            }
            State::Error => {
                bring(fmu, me, running);
                assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
            }
            State::EventMode => {
                enter_init(fmu);
                exit();
            }
            State::ContinuousTimeMode => {
                enter_init(fmu);
                exit();
                assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
            }
        }
    }
}

/// After any call: fmi2Reset gives fmi2OK and a fresh start runs (a step in co-simulation,
/// the derivatives in model exchange).
pub fn assert_usable(fmu: &Fmu, me: bool, context: &dyn Fn() -> String) {
    unsafe {
        assert_eq!(fmi2Reset(fmu.c), fmi2OK, "reset after {}", context());
        assert_eq!(state_of(fmu), State::Instantiated);
        enter_init(fmu);
        assert_eq!(
            fmi2ExitInitializationMode(fmu.c),
            fmi2OK,
            "after {}",
            context()
        );
        if me {
            assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2OK);
            let n = nx(fmu.kind);
            let mut dx = vec![f64::NAN; n];
            assert_eq!(
                fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), n),
                fmi2OK,
                "after {}",
                context()
            );
            assert!(dx.iter().all(|v| v.is_finite()));
        } else {
            assert_eq!(
                fmi2DoStep(fmu.c, 0.0, 1e-3, 1),
                fmi2OK,
                "step after {}: {:?}",
                context(),
                fmu.log.take()
            );
        }
    }
    let msgs = fmu.log.take();
    assert!(
        msgs.iter().all(|m| m.status == fmi2OK),
        "recovery after {} logged {msgs:?}",
        context()
    );
}

// -- FMU states ---------------------------------------------------------------------------------

/// FNV-1a 64, the serialized state's checksum: lets a test forge a frame that passes it.
pub fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// `bytes` with the trailing checksum recomputed.
pub fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 8;
    let sum = fnv1a_64(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
    bytes
}

/// Offset of the payload in a serialized state: magic 8, version 4, interface 1, GUID length
/// 1, GUID, payload length 8.
pub fn payload_offset(bytes: &[u8]) -> usize {
    14 + usize::from(bytes[13]) + 8
}

/// A small deterministic generator (xorshift64*) for the workloads that are not proptest's.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
}
