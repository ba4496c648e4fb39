//! What each FMI 3.0 FMU declares about itself beyond its variables: capabilities, log
//! categories and instantiation token. `fmu-build` writes `modelDescription/fmi3/*.xml` from
//! this module and [`super::arrays`], so the declaration and the code cannot drift apart. The
//! default experiment and version are the FMI 2.0 FMUs' ([`crate::fmu`]).

use super::arrays::variables3;
use crate::variables::ModelKind;
use std::fmt::Write;

/// Capability flags of `<CoSimulation>` and `<ModelExchange>`. Each `true` is implemented.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivatives: bool,
    pub provides_adjoint_derivatives: bool,
    pub provides_per_element_dependencies: bool,
    // Co-simulation only.
    pub can_handle_variable_communication_step_size: bool,
    pub max_output_derivative_order: u32,
    pub has_event_mode: bool,
    pub provides_intermediate_update: bool,
    pub might_return_early_from_do_step: bool,
    pub can_return_early_after_intermediate_update: bool,
    // Model exchange only: no step events.
    pub needs_completed_integrator_step: bool,
}

/// The capabilities of the plant models, both interfaces ([`capabilities`] gives each
/// model's).
pub const CAPABILITIES: Capabilities = Capabilities {
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivatives: true,
    provides_adjoint_derivatives: true,
    provides_per_element_dependencies: true,
    can_handle_variable_communication_step_size: true,
    // Exact first derivatives by forward-mode differentiation.
    max_output_derivative_order: 1,
    // The end of the V/f ramp is a time event.
    has_event_mode: true,
    provides_intermediate_update: true,
    // At the ramp end (when early return is allowed) and when the importer asks.
    might_return_early_from_do_step: true,
    can_return_early_after_intermediate_update: true,
    needs_completed_integrator_step: false,
};

/// The capabilities of `kind`: the plant models' [`CAPABILITIES`]; RPController serves no
/// output derivatives (its outputs are piecewise constant) and has no model exchange
/// ([`has_model_exchange`]).
pub fn capabilities(kind: ModelKind) -> Capabilities {
    if kind.is_controller() {
        Capabilities {
            max_output_derivative_order: 0,
            ..CAPABILITIES
        }
    } else {
        CAPABILITIES
    }
}

/// Whether `kind` has the model-exchange interface (RPController is co-simulation only).
pub fn has_model_exchange(kind: ModelKind) -> bool {
    !kind.is_controller()
}

/// Log categories (name, description). Nothing is sent while logging is off (FMI 3.0
/// §2.3.1); with logging on, the status categories always, the others when enabled.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Calls that return fmi3Warning"),
    ("logStatusDiscard", "Calls that return fmi3Discard"),
    ("logStatusError", "Calls that return fmi3Error"),
    ("logStatusFatal", "Calls that return fmi3Fatal"),
    (
        "logEvents",
        "Events: time events, and the switches of friction and end stops",
    ),
    ("logCalls", "Every FMI call"),
    ("logSolver", "Integrator statistics after each step"),
];

/// The instantiation token of `kind`: a hash of everything its FMI 3.0 model description
/// states, so that any change of the interface changes it (and differs from the FMI 2.0 GUID).
pub fn token(kind: ModelKind) -> String {
    static TOKENS: std::sync::OnceLock<[String; 5]> = std::sync::OnceLock::new();
    static CONTROLLER: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    if kind.is_controller() {
        return CONTROLLER.get_or_init(|| compute_token(kind)).clone();
    }
    let i = ModelKind::ALL.iter().position(|k| *k == kind).unwrap_or(0);
    TOKENS.get_or_init(|| ModelKind::ALL.map(compute_token))[i].clone()
}

fn compute_token(kind: ModelKind) -> String {
    use crate::fmu::*;
    let mut text = String::new();
    let _ = write!(
        text,
        "FMI 3.0|{}|{}|{:?}|{LOG_CATEGORIES:?}|",
        kind.identifier(),
        env!("CARGO_PKG_VERSION"),
        capabilities(kind),
    );
    if kind.is_controller() {
        use crate::variables::controller::{CLOCK_NAME, CLOCK_VR};
        let _ = write!(text, "no model exchange|clock {CLOCK_VR} {CLOCK_NAME}|");
    }
    crate::fmu::describe_shared(&mut text, kind);
    for v in variables3(kind) {
        let _ = write!(text, "{}|{}|{}|", v.vr, v.name, v.array);
        if kind.is_controller() {
            let _ = write!(text, "{:?}|", v.dims);
        }
        for e in &v.elements {
            let _ = write!(text, "{e:?}{:?}|", e.start());
        }
    }
    uuid_of(&text)
}
