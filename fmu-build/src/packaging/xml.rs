//! The `modelDescription.xml` writer.
//!
//! The file is a rendering of [`rp_fmu::variables`] and [`rp_fmu::fmi2::description`]: no name,
//! unit or flag is stated here, so the declaration cannot drift from the code that serves it.
//! FMI 2.0 declares the variables of [`description::variables`] (no independent variable) and
//! each enumeration as the type element [`description::element`] gives (Integer), so that
//! libcosim and ecos see every parameter and input and log no error.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use rp_fmu::fmi2::description::{self, Capabilities, ModelExchangeCapabilities};
use rp_fmu::variables::{self, Causality, ModelKind, Slot, Type, Variability, Variable};
use std::io;

/// The generation date written when `SOURCE_DATE_EPOCH` is not set; a constant rather than the
/// clock so that the committed files are reproducible.
pub const FIXED_DATE: &str = "2026-12-12T00:00:00Z";

/// The author attribute of every model.
pub const AUTHOR: &str = "rp-fmu developers";

/// The `generationDateAndTime` to write: `SOURCE_DATE_EPOCH` (seconds since 1970, UTC) if it
/// is set and valid, else [`FIXED_DATE`].
pub fn generation_date() -> String {
    std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .and_then(format_epoch)
        .unwrap_or_else(|| FIXED_DATE.to_string())
}

/// `secs` since the Unix epoch as an `xs:dateTime` in UTC; None before year 0 or after 9999.
pub fn format_epoch(secs: i64) -> Option<String> {
    let days = secs.div_euclid(86_400);
    let rem = secs.rem_euclid(86_400);
    let (y, m, d) = civil_from_days(days);
    if !(0..=9999).contains(&y) {
        return None;
    }
    Some(format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    ))
}

/// Howard Hinnant's days-to-civil conversion (proleptic Gregorian calendar).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

/// A double as the shortest text that reads back to the same value (Rust's `{}`), so the file
/// states the table's numbers losslessly.
///
/// # Panics
/// On NaN or infinity, which the schema's `xs:double` allows but no importer expects: such a
/// value in the variable table is a bug to fix there.
pub fn real(x: f64) -> String {
    assert!(x.is_finite(), "non-finite value {x} in the variable table");
    format!("{x}")
}

/// A whole number stored as f64 in the table (Integer and Enumeration bounds and starts).
pub(crate) fn integer(x: f64) -> String {
    assert!(
        x.is_finite() && x.fract() == 0.0,
        "integer attribute {x} is not a whole number"
    );
    format!("{}", x as i64)
}

pub(crate) fn flag(b: bool) -> String {
    b.to_string()
}

/// The FMI spelling of a causality.
pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Independent => "independent",
        Causality::Local => "local",
    }
}

/// The FMI spelling of a variability.
pub fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The units the variables `vars` use (a variable's unit, or the unit of its display unit), in
/// [`variables::UNITS`] order.
pub fn units_used<'a>(vars: impl Iterator<Item = &'a Variable>) -> Vec<&'static variables::Unit> {
    let used: Vec<&str> = vars.filter_map(|v| v.unit).collect();
    variables::UNITS
        .iter()
        .filter(|u| used.contains(&u.name))
        .collect()
}

/// The enumeration types `kind` uses, in [`variables::ENUMERATIONS`] order.
pub fn enumerations_used(kind: ModelKind) -> Vec<&'static variables::Enumeration> {
    let used: Vec<&str> = variables::variables(kind)
        .filter_map(|v| match v.ty {
            Type::Enumeration(name) => Some(name),
            _ => None,
        })
        .collect();
    variables::ENUMERATIONS
        .iter()
        .filter(|e| used.contains(&e.name))
        .collect()
}

/// The knowns an output or derivative of `kind` depends on directly, as ascending 1-based
/// indices with their `dependenciesKind`, from [`variables::dependencies`] (the pattern of the
/// exact Jacobian). Most inputs enter the equations linearly with coefficients fixed at
/// initialization (inductances, masses, modal participation), so their kind is `fixed`; the
/// servo's commands and the states enter non-linearly and are `dependent`
/// ([`Variable::fixed_dependency`]).
///
/// # Panics
/// If a dependency is not a variable of `kind`: a bug of the variable table.
fn dependencies(
    kind: ModelKind,
    vars: &[&Variable],
    unknown: &Variable,
) -> Vec<(usize, &'static str)> {
    let mut deps: Vec<(usize, &'static str)> = variables::dependencies(kind, unknown.vr)
        .iter()
        .map(|vr| {
            let j = vars.iter().position(|v| v.vr == *vr).unwrap_or_else(|| {
                panic!(
                    "{kind:?}: {} depends on vr {vr}, no variable of the model",
                    unknown.name
                )
            });
            let dep_kind = if vars[j].causality == Causality::Input
                && unknown.fixed_dependency(kind, vars[j].slot)
            {
                "fixed"
            } else {
                "dependent"
            };
            (j + 1, dep_kind)
        })
        .collect();
    deps.sort_unstable();
    deps.dedup();
    deps
}

/// One `<Unknown>` of `<Outputs>`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputUnknown {
    /// 1-based index in ModelVariables.
    pub index: usize,
    /// The knowns (inputs, and continuous states for model exchange) it depends on directly:
    /// ascending 1-based indices with their `dependenciesKind`.
    pub dependencies: Vec<(usize, &'static str)>,
}

/// The `<Outputs>` list of `kind`, in ModelVariables order.
pub fn output_unknowns(kind: ModelKind) -> Vec<OutputUnknown> {
    let vars: Vec<&Variable> = description::variables(kind).collect();
    vars.iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| OutputUnknown {
            index: i + 1,
            dependencies: dependencies(kind, &vars, v),
        })
        .collect()
}

/// The state vector component whose time derivative `v` is, if it is a derivative.
fn derivative_of(v: &Variable) -> Option<usize> {
    match v.slot {
        Slot::Derivative(i) => Some(i),
        _ => None,
    }
}

/// One `<Unknown>` of `<Derivatives>`: the derivative's and its state's 1-based indices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DerivativeUnknown {
    /// 1-based index of the `der(...)` variable.
    pub index: usize,
    /// 1-based index of the state variable (its `derivative` attribute).
    pub state: usize,
    /// The component of the model's state vector.
    pub state_index: usize,
    /// As [`OutputUnknown::dependencies`].
    pub dependencies: Vec<(usize, &'static str)>,
}

/// The `<Derivatives>` of `kind`, in the order of the model-exchange state vector
/// ([`variables::state_indices`]): FMI 2.0 takes the order of this list as the order of
/// fmi2GetContinuousStates.
///
/// # Panics
/// If a state of the model has no derivative variable or no state variable, or has several:
/// a bug of the variable table.
pub fn derivative_unknowns(kind: ModelKind) -> Vec<DerivativeUnknown> {
    let vars: Vec<&Variable> = description::variables(kind).collect();
    let one = |what: &str, i: usize, pred: &dyn Fn(&Variable) -> bool| -> usize {
        let found: Vec<usize> = (0..vars.len()).filter(|&j| pred(vars[j])).collect();
        assert!(
            found.len() == 1,
            "{kind:?}: state {i} has {} {what} variables",
            found.len()
        );
        found[0] + 1
    };
    variables::state_indices(kind)
        .iter()
        .map(|&i| {
            let index = one("derivative", i, &|v| derivative_of(v) == Some(i));
            DerivativeUnknown {
                index,
                state: one("state", i, &|v| variables::state_index(v.slot) == Some(i)),
                state_index: i,
                dependencies: dependencies(kind, &vars, vars[index - 1]),
            }
        })
        .collect()
}

/// The `<InitialUnknowns>` of `kind`, ascending 1-based indices: every output and calculated
/// parameter, and the continuous states and derivatives that are not outputs (locals whose
/// `initial` defaults to calculated).
pub fn initial_unknowns(kind: ModelKind) -> Vec<usize> {
    let mut set: Vec<usize> = description::variables(kind)
        .enumerate()
        .filter(|(_, v)| {
            matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            )
        })
        .map(|(i, _)| i + 1)
        .collect();
    for d in derivative_unknowns(kind) {
        set.extend([d.index, d.state]);
    }
    set.sort_unstable();
    set.dedup();
    set
}

pub(crate) type Attrs = Vec<(&'static str, String)>;

/// A thin layer over quick-xml's writer that takes owned attribute values.
pub(crate) struct Doc {
    pub(crate) w: Writer<Vec<u8>>,
}

impl Doc {
    fn start_tag<'a>(name: &'a str, attrs: &'a Attrs) -> BytesStart<'a> {
        BytesStart::new(name).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
    }

    pub(crate) fn start(&mut self, name: &str, attrs: &Attrs) -> io::Result<()> {
        self.w
            .write_event(Event::Start(Self::start_tag(name, attrs)))
    }

    pub(crate) fn empty(&mut self, name: &str, attrs: &Attrs) -> io::Result<()> {
        self.w
            .write_event(Event::Empty(Self::start_tag(name, attrs)))
    }

    pub(crate) fn end(&mut self, name: &str) -> io::Result<()> {
        self.w.write_event(Event::End(BytesEnd::new(name)))
    }
}

/// The `modelDescription.xml` of `kind`, with `date` as `generationDateAndTime`.
pub fn model_description(kind: ModelKind, date: &str) -> String {
    render(|doc| write_description(doc, kind, date))
}

/// The text that `write` puts into a fresh document, with the XML declaration before it and
/// a final newline: the frame of both standards' descriptions.
pub(crate) fn render(write: impl FnOnce(&mut Doc) -> io::Result<()>) -> String {
    let mut doc = Doc {
        w: Writer::new_with_indent(Vec::new(), b' ', 2),
    };
    doc.w
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .and_then(|()| write(&mut doc))
        .expect("writing XML into memory cannot fail");
    let mut text = String::from_utf8(doc.w.into_inner()).expect("the writer writes UTF-8");
    text.push('\n');
    text
}

/// The attributes of `<fmiModelDescription>` that both standards write alike, after
/// `fmiVersion`, `modelName` and the model's identity (`guid` / `instantiationToken`).
pub(crate) fn header_attrs(
    kind: ModelKind,
    fmi_version: &str,
    identity: (&'static str, String),
    date: &str,
) -> Attrs {
    vec![
        ("fmiVersion", fmi_version.into()),
        ("modelName", kind.identifier().into()),
        identity,
        ("description", kind.description().into()),
        ("author", AUTHOR.into()),
        ("version", description::VERSION.into()),
        ("generationTool", description::GENERATION_TOOL.into()),
        ("generationDateAndTime", date.into()),
        ("variableNamingConvention", "structured".into()),
    ]
}

fn write_description(doc: &mut Doc, kind: ModelKind, date: &str) -> io::Result<()> {
    let mut attrs = header_attrs(kind, "2.0", ("guid", description::guid(kind)), date);
    attrs.push((
        "numberOfEventIndicators",
        variables::event_indicator_count(kind).to_string(),
    ));
    doc.start("fmiModelDescription", &attrs)?;
    if let Some(me) = description::model_exchange(kind) {
        write_model_exchange(doc, kind, me)?;
    }
    write_co_simulation(doc, kind)?;
    write_units(doc, &units_used(description::variables(kind)))?;
    // No TypeDefinitions: the enumerations are declared Integer (description::element).
    write_log_categories(doc, description::LOG_CATEGORIES)?;
    write_default_experiment(doc, kind)?;
    write_variables(doc, kind)?;
    write_structure(doc, kind)?;
    doc.end("fmiModelDescription")
}

/// `<DefaultExperiment>`, the same in both standards (the shared core's defaults; RPController
/// steps at its sample time and has no tolerance).
pub(crate) fn write_default_experiment(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    let mut attrs = vec![
        ("startTime", real(description::DEFAULT_START)),
        ("stopTime", real(description::DEFAULT_STOP)),
    ];
    attrs.extend(rp_fmu::fmu::default_tolerance(kind).map(|t| ("tolerance", real(t))));
    attrs.push(("stepSize", real(rp_fmu::fmu::default_step(kind))));
    doc.empty("DefaultExperiment", &attrs)
}

fn write_model_exchange(
    doc: &mut Doc,
    kind: ModelKind,
    capabilities: ModelExchangeCapabilities,
) -> io::Result<()> {
    // Destructured without `..`, as in write_co_simulation.
    let ModelExchangeCapabilities {
        completed_integrator_step_not_needed,
        can_be_instantiated_only_once_per_process,
        can_not_use_memory_management_functions,
        can_get_and_set_fmu_state,
        can_serialize_fmu_state,
        provides_directional_derivative,
    } = capabilities;
    doc.empty(
        "ModelExchange",
        &vec![
            ("modelIdentifier", kind.identifier().into()),
            (
                "completedIntegratorStepNotNeeded",
                flag(completed_integrator_step_not_needed),
            ),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(can_be_instantiated_only_once_per_process),
            ),
            (
                "canNotUseMemoryManagementFunctions",
                flag(can_not_use_memory_management_functions),
            ),
            ("canGetAndSetFMUstate", flag(can_get_and_set_fmu_state)),
            ("canSerializeFMUstate", flag(can_serialize_fmu_state)),
            (
                "providesDirectionalDerivative",
                flag(provides_directional_derivative),
            ),
        ],
    )
}

fn write_co_simulation(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    // Destructured without `..` so that a new capability cannot be added to the declarations
    // without being written here.
    let Capabilities {
        can_handle_variable_communication_step_size,
        can_interpolate_inputs,
        max_output_derivative_order,
        can_run_asynchronuously,
        can_be_instantiated_only_once_per_process,
        can_not_use_memory_management_functions,
        can_get_and_set_fmu_state,
        can_serialize_fmu_state,
        provides_directional_derivative,
    } = description::co_simulation(kind);
    doc.empty(
        "CoSimulation",
        &vec![
            ("modelIdentifier", kind.identifier().into()),
            (
                "canHandleVariableCommunicationStepSize",
                flag(can_handle_variable_communication_step_size),
            ),
            ("canInterpolateInputs", flag(can_interpolate_inputs)),
            (
                "maxOutputDerivativeOrder",
                max_output_derivative_order.to_string(),
            ),
            ("canRunAsynchronuously", flag(can_run_asynchronuously)),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(can_be_instantiated_only_once_per_process),
            ),
            (
                "canNotUseMemoryManagementFunctions",
                flag(can_not_use_memory_management_functions),
            ),
            ("canGetAndSetFMUstate", flag(can_get_and_set_fmu_state)),
            ("canSerializeFMUstate", flag(can_serialize_fmu_state)),
            (
                "providesDirectionalDerivative",
                flag(provides_directional_derivative),
            ),
        ],
    )
}

/// The attribute names of [`variables::Unit::exponents`], in order.
pub const BASE_UNITS: [&str; 5] = ["kg", "m", "s", "A", "rad"];

/// `<UnitDefinitions>` of `units`; nothing when there are none.
pub(crate) fn write_units(doc: &mut Doc, units: &[&variables::Unit]) -> io::Result<()> {
    if units.is_empty() {
        return Ok(());
    }
    doc.start("UnitDefinitions", &vec![])?;
    for u in units {
        doc.start("Unit", &vec![("name", u.name.into())])?;
        // A unit without integer SI exponents has no BaseUnit (both standards allow it).
        if let Some(exponents) = u.exponents {
            let exponents: Attrs = BASE_UNITS
                .iter()
                .zip(exponents)
                .filter(|(_, e)| *e != 0)
                .map(|(name, e)| (*name, e.to_string()))
                .collect();
            doc.empty("BaseUnit", &exponents)?;
        }
        for (name, factor, offset) in u.display {
            doc.empty(
                "DisplayUnit",
                &vec![
                    ("name", (*name).into()),
                    ("factor", real(*factor)),
                    ("offset", real(*offset)),
                ],
            )?;
        }
        doc.end("Unit")?;
    }
    doc.end("UnitDefinitions")
}

/// The `<Item>`s of an enumeration type, alike in both standards (only their parents differ).
pub(crate) fn write_items(doc: &mut Doc, e: &variables::Enumeration) -> io::Result<()> {
    for (name, value, text) in e.items {
        doc.empty(
            "Item",
            &vec![
                ("name", (*name).into()),
                ("value", value.to_string()),
                ("description", (*text).into()),
            ],
        )?;
    }
    Ok(())
}

/// `<LogCategories>` of `categories` (name, description); nothing when there are none.
pub(crate) fn write_log_categories(doc: &mut Doc, categories: &[(&str, &str)]) -> io::Result<()> {
    if categories.is_empty() {
        return Ok(());
    }
    doc.start("LogCategories", &vec![])?;
    for (name, text) in categories {
        doc.empty(
            "Category",
            &vec![("name", (*name).into()), ("description", (*text).into())],
        )?;
    }
    doc.end("LogCategories")
}

fn write_variables(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    let states: Vec<(usize, usize)> = derivative_unknowns(kind)
        .iter()
        .map(|d| (d.index, d.state))
        .collect();
    doc.start("ModelVariables", &vec![])?;
    for (i, v) in description::variables(kind).enumerate() {
        doc.w
            .write_event(Event::Comment(quick_xml::events::BytesText::from_escaped(
                format!(" index {} ", i + 1),
            )))?;
        doc.start(
            "ScalarVariable",
            &vec![
                ("name", v.name.clone()),
                ("valueReference", v.vr.to_string()),
                ("description", v.description.clone()),
                ("causality", causality_name(v.causality).into()),
                ("variability", variability_name(v.variability).into()),
            ],
        )?;
        let mut attrs: Attrs = Vec::new();
        match v.ty {
            Type::Real => {
                if let Some(u) = v.unit {
                    attrs.push(("unit", u.into()));
                }
                if let Some(d) = v.display_unit {
                    attrs.push(("displayUnit", d.into()));
                }
                attrs.extend(v.min.map(|x| ("min", real(x))));
                attrs.extend(v.max.map(|x| ("max", real(x))));
                attrs.extend(v.start().map(|x| ("start", real(x))));
                if let Some((_, state)) = states.iter().find(|(d, _)| *d == i + 1) {
                    attrs.push(("derivative", state.to_string()));
                }
            }
            Type::Boolean => {
                attrs.extend(v.start().map(|x| ("start", flag(x != 0.0))));
            }
            Type::Integer | Type::Enumeration(_) => {
                attrs.extend(v.min.map(|x| ("min", integer(x))));
                attrs.extend(v.max.map(|x| ("max", integer(x))));
                attrs.extend(v.start().map(|x| ("start", integer(x))));
            }
        }
        doc.empty(description::element(v.ty), &attrs)?;
        doc.end("ScalarVariable")?;
    }
    doc.end("ModelVariables")
}

pub(crate) fn join(items: impl IntoIterator<Item = String>) -> String {
    items.into_iter().collect::<Vec<_>>().join(" ")
}

/// The attributes of an Outputs or Derivatives `<Unknown>`. The dependencies are always
/// written, empty too: absent would mean "depends on every known", which makes a master see
/// algebraic loops that are not there.
fn unknown_attrs(index: usize, deps: &[(usize, &'static str)]) -> Attrs {
    vec![
        ("index", index.to_string()),
        (
            "dependencies",
            join(deps.iter().map(|(j, _)| j.to_string())),
        ),
        (
            "dependenciesKind",
            join(deps.iter().map(|(_, k)| k.to_string())),
        ),
    ]
}

fn write_structure(doc: &mut Doc, kind: ModelKind) -> io::Result<()> {
    doc.start("ModelStructure", &vec![])?;
    let outputs = output_unknowns(kind);
    if !outputs.is_empty() {
        doc.start("Outputs", &vec![])?;
        for o in &outputs {
            doc.empty("Unknown", &unknown_attrs(o.index, &o.dependencies))?;
        }
        doc.end("Outputs")?;
    }
    let derivatives = derivative_unknowns(kind);
    if !derivatives.is_empty() {
        doc.start("Derivatives", &vec![])?;
        for d in &derivatives {
            doc.empty("Unknown", &unknown_attrs(d.index, &d.dependencies))?;
        }
        doc.end("Derivatives")?;
    }
    let initial = initial_unknowns(kind);
    if !initial.is_empty() {
        doc.start("InitialUnknowns", &vec![])?;
        for i in initial {
            doc.empty("Unknown", &vec![("index", i.to_string())])?;
        }
        doc.end("InitialUnknowns")?;
    }
    doc.end("ModelStructure")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn epoch_formatting() {
        assert_eq!(format_epoch(0).as_deref(), Some("1970-01-01T00:00:00Z"));
        assert_eq!(
            format_epoch(1_798_934_400).as_deref(),
            Some("2027-01-03T00:00:00Z")
        );
        assert_eq!(
            format_epoch(951_827_696).as_deref(),
            Some("2000-02-29T12:34:56Z")
        );
    }

    #[test]
    fn reals_round_trip() {
        for x in [
            1e-4,
            9.549_296_585_513_72,
            57.295_779_513_082_32,
            2.1e11,
            -0.05,
        ] {
            assert_eq!(real(x).parse::<f64>().ok(), Some(x));
        }
    }
}
