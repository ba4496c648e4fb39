//! The FMI 3.0 `modelDescription.xml` writer: a rendering of [`rp_fmu::fmi3::arrays`] (the
//! variable table with its mode rows as arrays) and [`rp_fmu::fmi3::description`], like
//! [`crate::packaging::xml`] for FMI 2.0. Structure references are value references.

use crate::packaging::xml::{
    causality_name, enumerations_used, flag, header_attrs, integer, join, real, render, units_used,
    variability_name, write_default_experiment, write_items, write_log_categories, write_units,
    Attrs, Doc,
};
use rp_fmu::fmi3::arrays::{of_row, variables3, Variable3};
use rp_fmu::fmi3::description::{self as d3, Capabilities};
use rp_fmu::variables::{self, Causality, ModelKind, Slot, Type};
use std::io;

/// The FMI 3.0 `modelDescription.xml` of `kind`, with `date` as `generationDateAndTime`.
pub fn model_description(kind: ModelKind, date: &str) -> String {
    render(|doc| write_description(doc, kind, date))
}

/// The known (input or state) variables an unknown of `kind` depends on, as FMI 3.0 value
/// references with their kind: the union over its elements of the probed pattern
/// ([`variables::dependencies`]). Inputs enter linearly with fixed coefficients (`fixed`),
/// states non-linearly (`dependent`), as in the FMI 2.0 description.
pub fn dependencies(kind: ModelKind, unknown: &Variable3) -> Vec<(u32, &'static str)> {
    let mut deps: Vec<(u32, &'static str)> = unknown
        .elements
        .iter()
        .flat_map(|e| variables::dependencies(kind, e.vr))
        .filter_map(|&row| of_row(kind, row))
        .map(|(v, _)| {
            let k = if v.first().causality == Causality::Input {
                "fixed"
            } else {
                "dependent"
            };
            (v.vr, k)
        })
        .collect();
    deps.sort_unstable();
    deps.dedup();
    deps
}

/// The state-derivative variables of `kind` in the order of the model-exchange state vector
/// ([`variables::state_indices`]), each with the value reference of its state.
///
/// # Panics
/// If a state has no derivative or state variable: a bug of the variable table.
pub fn state_derivatives(kind: ModelKind) -> Vec<(&'static Variable3, u32)> {
    let vars = variables3(kind);
    let mut out: Vec<(&'static Variable3, u32)> = Vec::new();
    for &i in variables::state_indices(kind) {
        let der = vars
            .iter()
            .find(|v| v.elements.iter().any(|e| e.slot == Slot::Derivative(i)))
            .unwrap_or_else(|| panic!("{kind:?}: state {i} has no derivative variable"));
        let state = vars
            .iter()
            .find(|v| {
                v.elements
                    .iter()
                    .any(|e| variables::state_index(e.slot) == Some(i))
            })
            .unwrap_or_else(|| panic!("{kind:?}: state {i} has no state variable"));
        if out.last().is_none_or(|(d, _)| d.vr != der.vr) {
            out.push((der, state.vr));
        }
    }
    out
}

/// The `<InitialUnknown>` value references of `kind`, ascending: every output and calculated
/// parameter, the continuous states and their derivatives (all `initial="calculated"`).
pub fn initial_unknowns(kind: ModelKind) -> Vec<u32> {
    let mut set: Vec<u32> = variables3(kind)
        .iter()
        .filter(|v| {
            matches!(
                v.first().causality,
                Causality::Output | Causality::CalculatedParameter
            )
        })
        .map(|v| v.vr)
        .collect();
    for (d, s) in state_derivatives(kind) {
        set.extend([d.vr, s]);
    }
    set.sort_unstable();
    set.dedup();
    set
}

/// The value references of the event indicators of `kind`, in the order of
/// fmi3GetEventIndicators.
pub fn event_indicators(kind: ModelKind) -> Vec<u32> {
    variables3(kind)
        .iter()
        .filter(|v| matches!(v.first().slot, Slot::EventIndicator(_)))
        .map(|v| v.vr)
        .collect()
}

/// The continuous states of `kind` that the event iteration may re-initialize: the speeds of
/// the axes with friction (an axis coming to rest is set to speed 0).
pub fn reinit_states(kind: ModelKind) -> Vec<u32> {
    variables3(kind)
        .iter()
        .filter(|v| matches!(v.first().slot, Slot::SliderV | Slot::FrameOmega))
        .map(|v| v.vr)
        .collect()
}

fn write_description(doc: &mut Doc, kind: ModelKind, date: &str) -> io::Result<()> {
    let identity = ("instantiationToken", d3::token(kind));
    doc.start(
        "fmiModelDescription",
        &header_attrs(kind, "3.0", identity, date),
    )?;
    write_interfaces(doc, kind)?;
    write_units(doc, &units_used(variables::variables(kind)))?;
    write_types(doc, kind)?;
    write_log_categories(doc, d3::LOG_CATEGORIES)?;
    write_default_experiment(doc, kind)?;
    write_variables(doc, kind)?;
    write_structure(doc, kind)?;
    doc.end("fmiModelDescription")
}

fn write_interfaces(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    // Destructured without `..` so that a new capability cannot be declared without being
    // written here.
    let Capabilities {
        can_get_and_set_fmu_state,
        can_serialize_fmu_state,
        provides_directional_derivatives,
        provides_adjoint_derivatives,
        provides_per_element_dependencies,
        can_handle_variable_communication_step_size,
        max_output_derivative_order,
        has_event_mode,
        provides_intermediate_update,
        might_return_early_from_do_step,
        can_return_early_after_intermediate_update,
        needs_completed_integrator_step,
    } = d3::capabilities(kind);
    let common: Attrs = vec![
        ("modelIdentifier", kind.identifier().into()),
        ("canGetAndSetFMUState", flag(can_get_and_set_fmu_state)),
        ("canSerializeFMUState", flag(can_serialize_fmu_state)),
        (
            "providesDirectionalDerivatives",
            flag(provides_directional_derivatives),
        ),
        (
            "providesAdjointDerivatives",
            flag(provides_adjoint_derivatives),
        ),
        (
            "providesPerElementDependencies",
            flag(provides_per_element_dependencies),
        ),
    ];
    if d3::has_model_exchange(kind) {
        let mut me = common.clone();
        me.push((
            "needsCompletedIntegratorStep",
            flag(needs_completed_integrator_step),
        ));
        doc.empty("ModelExchange", &me)?;
    }
    let mut cs = common;
    cs.extend([
        (
            "canHandleVariableCommunicationStepSize",
            flag(can_handle_variable_communication_step_size),
        ),
        (
            "maxOutputDerivativeOrder",
            max_output_derivative_order.to_string(),
        ),
        ("hasEventMode", flag(has_event_mode)),
        (
            "providesIntermediateUpdate",
            flag(provides_intermediate_update),
        ),
        (
            "mightReturnEarlyFromDoStep",
            flag(might_return_early_from_do_step),
        ),
        (
            "canReturnEarlyAfterIntermediateUpdate",
            flag(can_return_early_after_intermediate_update),
        ),
    ]);
    doc.empty("CoSimulation", &cs)
}

fn write_types(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    let types = enumerations_used(kind);
    if types.is_empty() {
        return Ok(());
    }
    doc.start("TypeDefinitions", &vec![])?;
    for e in types {
        doc.start("EnumerationType", &vec![("name", e.name.into())])?;
        write_items(doc, e)?;
        doc.end("EnumerationType")?;
    }
    doc.end("TypeDefinitions")
}

fn write_variables(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    let derivatives = state_derivatives(kind);
    doc.start("ModelVariables", &vec![])?;
    for v in variables3(kind) {
        let f = v.first();
        let mut attrs: Attrs = vec![
            ("name", v.name.clone()),
            ("valueReference", v.vr.to_string()),
            ("description", v.description.clone()),
            ("causality", causality_name(f.causality).into()),
            ("variability", variability_name(f.variability).into()),
        ];
        let number = |x: f64| match f.ty {
            Type::Real => real(x),
            Type::Boolean => flag(x != 0.0),
            _ => integer(x),
        };
        if let Type::Enumeration(name) = f.ty {
            attrs.push(("declaredType", name.into()));
        }
        if f.ty == Type::Real {
            attrs.extend(f.unit.map(|u| ("unit", u.to_string())));
            attrs.extend(f.display_unit.map(|u| ("displayUnit", u.to_string())));
        }
        attrs.extend(f.min.map(|x| ("min", number(x))));
        attrs.extend(f.max.map(|x| ("max", number(x))));
        // The modes' arrays hold outputs, states and calculated parameters only: no start
        // values; RPController's matrices are parameters, whose start lists every element in
        // serialization order.
        let starts: Option<Vec<String>> =
            v.elements.iter().map(|e| e.start().map(&number)).collect();
        attrs.extend(starts.map(|s| ("start", s.join(" "))));
        if let Some((_, state)) = derivatives.iter().find(|(d, _)| d.vr == v.vr) {
            attrs.push(("derivative", state.to_string()));
        }
        // The speeds an axis coming to rest is set to 0 at (by the event iteration).
        if reinit_states(kind).contains(&v.vr) {
            attrs.push(("reinit", flag(true)));
        }
        let element = match f.ty {
            Type::Real => "Float64",
            Type::Integer => "Int32",
            Type::Boolean => "Boolean",
            Type::Enumeration(_) => "Enumeration",
        };
        if v.array {
            doc.start(element, &attrs)?;
            for d in &v.dims {
                doc.empty("Dimension", &vec![("start", d.to_string())])?;
            }
            doc.end(element)?;
        } else {
            doc.empty(element, &attrs)?;
        }
    }
    if kind.is_controller() {
        write_clock(doc)?;
    }
    doc.end("ModelVariables")
}

/// RPController's sampling clock: an input clock of constant interval controller.T_s, after
/// the other variables (its value reference is the highest).
fn write_clock(doc: &mut Doc) -> io::Result<()> {
    use rp_fmu::variables::controller::{design, CLOCK_NAME, CLOCK_VR};
    doc.empty(
        "Clock",
        &vec![
            ("name", CLOCK_NAME.into()),
            ("valueReference", CLOCK_VR.to_string()),
            (
                "description",
                "Sampling clock: an importer in Event Mode sets it at every sample \
                 (fmi3SetClock, then fmi3UpdateDiscreteStates); without Event Mode the \
                 controller samples every controller.T_s inside its steps"
                    .into(),
            ),
            ("causality", "input".into()),
            ("intervalVariability", "constant".into()),
            ("intervalDecimal", real(design().t_s)),
        ],
    )
}

/// The attributes of an `<Output>` or `<ContinuousStateDerivative>`; the dependencies are
/// always written, empty too (absent would mean "depends on every known").
fn unknown_attrs(kind: ModelKind, v: &Variable3) -> Attrs {
    let deps = dependencies(kind, v);
    vec![
        ("valueReference", v.vr.to_string()),
        (
            "dependencies",
            join(deps.iter().map(|(vr, _)| vr.to_string())),
        ),
        (
            "dependenciesKind",
            join(deps.iter().map(|(_, k)| k.to_string())),
        ),
    ]
}

fn write_structure(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    doc.start("ModelStructure", &vec![])?;
    for v in variables3(kind)
        .iter()
        .filter(|v| v.first().causality == Causality::Output)
    {
        doc.empty("Output", &unknown_attrs(kind, v))?;
    }
    for (d, _) in state_derivatives(kind) {
        doc.empty("ContinuousStateDerivative", &unknown_attrs(kind, d))?;
    }
    for vr in initial_unknowns(kind) {
        doc.empty("InitialUnknown", &vec![("valueReference", vr.to_string())])?;
    }
    for vr in event_indicators(kind) {
        doc.empty("EventIndicator", &vec![("valueReference", vr.to_string())])?;
    }
    doc.end("ModelStructure")
}
