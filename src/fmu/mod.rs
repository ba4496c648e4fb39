//! The standard-neutral FMU runtime that the FMI 2.0 and FMI 3.0 layers share: the instance's
//! parameters, inputs and simulation ([`core::Core`]), the FMU states it hands out
//! ([`store::Store`]), their serialized form ([`serial`]), failed calls ([`Fail`]) and the
//! pointer and slice checks of the C boundary ([`ffi`]). Knows nothing of either standard's C
//! types or state machine, and nothing of motors: it reaches the model through
//! [`crate::variables`] and [`crate::model::Simulation`].

pub mod controller;
pub mod core;
pub mod engine;
pub mod ffi;
pub mod library;
pub mod serial;
pub mod store;

pub use self::core::{Core, Phase};
pub use self::engine::Engine;

/// Default experiment: start, stop, step size [s] and relative tolerance.
pub const DEFAULT_START: f64 = 0.0;
/// Default stop time [s].
pub const DEFAULT_STOP: f64 = 1.0;
/// Default communication step size [s].
pub const DEFAULT_STEP: f64 = 1e-4;
/// Default relative tolerance of the integrator.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// How bad a failed call is; each standard maps it to its own status code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The call did nothing that cannot be repeated (a non-finite value, a failed step).
    Discard,
    /// An illegal call or argument: the instance moves to its error state.
    Error,
}

/// A failed call: how bad, and the message to log.
#[derive(Clone, Debug, PartialEq)]
pub struct Fail {
    pub severity: Severity,
    pub message: String,
}

impl Fail {
    /// An error with `message`.
    pub fn error(message: impl Into<String>) -> Fail {
        Fail {
            severity: Severity::Error,
            message: message.into(),
        }
    }

    /// A discard with `message`.
    pub fn discard(message: impl Into<String>) -> Fail {
        Fail {
            severity: Severity::Discard,
            message: message.into(),
        }
    }
}

/// Result of the safe instance methods.
pub type CallResult<T = ()> = Result<T, Fail>;

/// Checks a communication step from `t` over `h` [s] for an instance at `now` with
/// `stop_time`, and returns its end. Communication points are sums of steps: they are compared
/// with a tolerance of 1e-9 (relative, at least 1e-9 s), not ==.
pub fn check_step(t: f64, h: f64, now: f64, stop_time: Option<f64>) -> CallResult<f64> {
    if !(h.is_finite() && h > 0.0) {
        return Err(Fail::error(format!(
            "communication step size must be finite and > 0, got {h}"
        )));
    }
    let eps = 1e-9 * now.abs().max(1.0);
    if !t.is_finite() || (t - now).abs() > eps {
        return Err(Fail::error(format!(
            "communication point {t} does not follow on the last one: the FMU is at t = {now}"
        )));
    }
    let t_end = t + h;
    if let Some(stop) = stop_time {
        if t_end > stop + eps {
            return Err(Fail::error(format!(
                "step to {t_end} goes past the stop time {stop}"
            )));
        }
    }
    Ok(t_end)
}

/// Checks an experiment's settings (fmi2SetupExperiment, fmi3EnterInitializationMode): a
/// relative tolerance in (0, 1), a finite start time [s], a stop time [s] not before it.
pub fn check_experiment(tolerance: Option<f64>, start: f64, stop: Option<f64>) -> CallResult {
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
    Ok(())
}

/// The default communication step of `kind` [s]: RPController's sample time, else
/// [`DEFAULT_STEP`].
pub fn default_step(kind: crate::variables::ModelKind) -> f64 {
    if kind.is_controller() {
        crate::variables::controller::design().t_s
    } else {
        DEFAULT_STEP
    }
}

/// The default tolerance of `kind`: none for RPController (exact arithmetic, no integrator).
pub fn default_tolerance(kind: crate::variables::ModelKind) -> Option<f64> {
    (!kind.is_controller()).then_some(DEFAULT_TOLERANCE)
}

/// Appends to an identity text what both standards' descriptions state alike: the default
/// experiment, the units and the enumeration types.
pub fn describe_shared(text: &mut String, kind: crate::variables::ModelKind) {
    use std::fmt::Write;
    let tolerance = default_tolerance(kind).map_or("none".into(), |t| t.to_string());
    let _ = write!(
        text,
        "{DEFAULT_START}|{DEFAULT_STOP}|{}|{tolerance}|",
        default_step(kind),
    );
    for u in crate::variables::UNITS {
        let _ = write!(text, "{}{:?}{:?}|", u.name, u.exponents, u.display);
    }
    for e in crate::variables::ENUMERATIONS {
        let _ = write!(text, "{}{:?}|", e.name, e.items);
    }
}

/// A GUID-formatted 128-bit FNV-1a hash of `text`: the identity of a model description, which
/// changes whenever anything it declares changes.
pub fn uuid_of(text: &str) -> String {
    const OFFSET: u128 = 0x6c62272e_07bb0142_62b82175_6295c58d;
    const PRIME: u128 = 0x00000000_01000000_00000000_0000013b;
    let h = text
        .bytes()
        .fold(OFFSET, |h, b| (h ^ u128::from(b)).wrapping_mul(PRIME));
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// Where a call of either standard may be made, as its layer's state table says.
#[derive(Clone, Copy, Debug)]
pub struct CallSite {
    /// The instance was instantiated for model exchange.
    pub model_exchange: bool,
    /// The function belongs to co-simulation only, or to model exchange only.
    pub cs_only: bool,
    pub me_only: bool,
    /// The states (bits) the function is allowed in, and the current state's bit.
    pub allowed: u32,
    pub state: u32,
}

/// Refuses a call of the other interface type, or one the state table does not allow now
/// (`state` names the current state in the message).
pub fn check_call(site: CallSite, state: &dyn std::fmt::Display) -> CallResult {
    if site.model_exchange && site.cs_only {
        return Err(Fail::error(
            "a co-simulation function; this instance was instantiated for model exchange",
        ));
    }
    if !site.model_exchange && site.me_only {
        return Err(Fail::error(
            "a model-exchange function; this instance was instantiated for co-simulation",
        ));
    }
    if site.allowed & site.state != 0 {
        Ok(())
    } else {
        Err(Fail::error(format!(
            "illegal call sequence: not allowed in {state}"
        )))
    }
}
