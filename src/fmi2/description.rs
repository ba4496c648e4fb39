//! What each FMU declares about itself beyond its variables: capabilities, log categories,
//! default experiment, version and GUID. `fmu-build` writes `modelDescription.xml` from this
//! module and [`crate::variables`], so the declaration and the code cannot drift apart.

use crate::variables::{self, Causality, ModelKind, Type, Variable};
use std::fmt::Write;

/// Whether FMI 2.0 declares `v`: every variable but the independent variable `time`.
///
/// FMI 2.0 makes the independent variable optional (without one it is time, in seconds), and
/// FMI Library, which libcosim reads model descriptions with, logs "Start attribute is required
/// for this causality, variability and initial combination" as an error for a correct one
/// (which must have no start). Nothing reads it through fmi2GetReal: importers
/// know the time they set; an instance's own is fmi2GetRealStatus(fmi2LastSuccessfulTime).
/// FMI 3.0 requires it and keeps it.
pub fn declares(v: &Variable) -> bool {
    v.causality != Causality::Independent
}

/// The variables FMI 2.0 declares for `kind`, in the table's order: their positions are the
/// model description's 1-based indices. Value references are the table's.
pub fn variables(kind: ModelKind) -> impl Iterator<Item = &'static Variable> {
    variables::variables(kind).filter(|v| declares(v))
}

/// The FMI 2.0 type element of a variable of type `ty`. An enumeration is declared `Integer`:
/// libcosim and ecos drop FMI 2.0 Enumeration variables ("Enumeration variable type not
/// supported"), so they would not see the modes. The C side is the same
/// fmi2Get/SetInteger either way; the range is the enumeration's, and the variable's
/// description names every item with its value.
pub fn element(ty: Type) -> &'static str {
    match ty {
        Type::Real => "Real",
        Type::Integer | Type::Enumeration(_) => "Integer",
        Type::Boolean => "Boolean",
    }
}

/// Co-simulation capability flags (`<CoSimulation>` attributes). Each `true` here is a
/// capability the exports implement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// The co-simulation capabilities of the plant models ([`co_simulation`] gives each model's).
pub const CO_SIMULATION: Capabilities = Capabilities {
    can_handle_variable_communication_step_size: true,
    // fmi2SetRealInputDerivatives: inputs follow their Taylor polynomial inside DoStep.
    can_interpolate_inputs: true,
    // fmi2GetRealOutputDerivatives, exact by forward-mode differentiation.
    max_output_derivative_order: 1,
    can_run_asynchronuously: false,
    can_be_instantiated_only_once_per_process: false,
    // The instance lives on the Rust heap; the importer's allocator is never called.
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: true,
};

/// The co-simulation capabilities of `kind`: the plant models' [`CO_SIMULATION`]; RPController
/// samples its inputs as they are set and its outputs are piecewise constant, so it neither
/// interpolates inputs nor serves output derivatives.
pub fn co_simulation(kind: ModelKind) -> Capabilities {
    if kind.is_controller() {
        Capabilities {
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            ..CO_SIMULATION
        }
    } else {
        CO_SIMULATION
    }
}

/// The model-exchange capabilities of `kind` (None: RPController is co-simulation only).
pub fn model_exchange(kind: ModelKind) -> Option<ModelExchangeCapabilities> {
    (!kind.is_controller()).then_some(MODEL_EXCHANGE)
}

/// Model-exchange capability flags (`<ModelExchange>` attributes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelExchangeCapabilities {
    pub completed_integrator_step_not_needed: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// The model-exchange capabilities of the plant models.
pub const MODEL_EXCHANGE: ModelExchangeCapabilities = ModelExchangeCapabilities {
    // There are no step events.
    completed_integrator_step_not_needed: true,
    can_be_instantiated_only_once_per_process: false,
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: true,
};

/// Log categories (name, description). Messages of the status categories are always sent;
/// the others only when debug logging enables them.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logCalls", "Every FMI call, with its arguments"),
    ("logSolver", "Integrator statistics after each step"),
    ("logAll", "Everything"),
];

/// Default experiment: start, stop, step size [s] and relative tolerance.
pub use crate::fmu::{DEFAULT_START, DEFAULT_STEP, DEFAULT_STOP, DEFAULT_TOLERANCE};

/// Model version, from the crate.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Name of the generating tool.
pub const GENERATION_TOOL: &str = concat!("rp-fmu ", env!("CARGO_PKG_VERSION"), " (fmu-build)");

/// The GUID of `kind`: a 128-bit FNV-1a hash of everything the model description states
/// (identifier, version, capabilities, units, types, every variable), so that any change of
/// the interface changes the GUID.
///
/// RPController's states its design (its variables' start values are the matrices), so it is
/// computed apart, on first use, from the design the process runs.
pub fn guid(kind: ModelKind) -> String {
    static GUIDS: std::sync::OnceLock<[String; 5]> = std::sync::OnceLock::new();
    static CONTROLLER: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    if kind.is_controller() {
        return CONTROLLER.get_or_init(|| compute_guid(kind)).clone();
    }
    let i = ModelKind::ALL.iter().position(|k| *k == kind).unwrap_or(0);
    GUIDS.get_or_init(|| ModelKind::ALL.map(compute_guid))[i].clone()
}

fn compute_guid(kind: ModelKind) -> String {
    let mut text = String::new();
    let _ = write!(
        text,
        "{}|{}|{:?}|{:?}|{:?}|",
        kind.identifier(),
        VERSION,
        co_simulation(kind),
        model_exchange(kind).unwrap_or(MODEL_EXCHANGE),
        LOG_CATEGORIES
    );
    if kind.is_controller() {
        text.push_str("no model exchange|");
    }
    crate::fmu::describe_shared(&mut text, kind);
    for v in variables(kind) {
        let _ = write!(text, "{v:?}{:?}{}|", v.start(), element(v.ty));
    }
    crate::fmu::uuid_of(&text)
}
