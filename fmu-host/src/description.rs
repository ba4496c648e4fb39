//! The model description as the host reads it, from either standard's `modelDescription.xml`:
//! one [`ModelDescription`] whatever the `fmiVersion`. FMI 3.0 arrays are spelled out element
//! by element under the FMI 2.0 names (`arm.w_mode[1]`, ..., `der(arm.q[1])`), so a user names
//! a variable the same way in both standards; each element keeps its array's value reference
//! and its place in the array's serialized values.

use crate::standard::Standard;
use anyhow::{anyhow, bail, ensure, Context, Result};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::HashMap;
use std::fmt;

/// The value type of a scalar variable.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// `<Real>` (FMI 2.0) or `<Float64>` (FMI 3.0): fmi2GetReal, fmi3GetFloat64.
    Real,
    /// `<Integer>` or `<Int32>`: fmi2GetInteger, fmi3GetInt32.
    Integer,
    /// `<Boolean>`: fmi2GetBoolean, fmi3GetBoolean.
    Boolean,
    /// `<String>`: not read or written by this host.
    String,
    /// `<Enumeration>`: fmi2GetInteger, fmi3GetInt64.
    Enumeration,
    /// Another FMI 3.0 type (`Float32`, `Int8` ... `UInt64` but `Int32`, `Binary`, `Clock`),
    /// by its element name: described, not read or written by this host.
    Other(&'static str),
}

impl fmt::Debug for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
            VarType::Other(name) => name,
        })
    }
}

/// The FMI 3.0 variable elements other than the five types of FMI 2.0.
const OTHER_TYPES3: [&str; 10] = [
    "Float32", "Int8", "UInt8", "Int16", "UInt16", "UInt32", "Int64", "UInt64", "Binary", "Clock",
];

/// The type of an FMI 3.0 variable element, or None if `element` names no variable type.
fn type3(element: &str) -> Option<VarType> {
    Some(match element {
        "Float64" => VarType::Real,
        "Int32" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        "Enumeration" => VarType::Enumeration,
        other => VarType::Other(OTHER_TYPES3.into_iter().find(|t| *t == other)?),
    })
}

/// Where an element of an FMI 3.0 array sits among the array's values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Element {
    /// 0-based position in the serialized (row-major) values.
    pub index: usize,
    /// Number of values of the whole array.
    pub len: usize,
}

/// One scalar as an importer sees it: an FMI 2.0 `<ScalarVariable>`, an FMI 3.0 scalar
/// variable, or one element of an FMI 3.0 array.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    /// `name`; an array element's is the FMI 2.0 spelling, `name[i]` (`name[i,j]` for more
    /// dimensions, `der(name[i])` for a derivative).
    pub name: String,
    /// `valueReference` (an array element's is its array's).
    pub vr: u32,
    /// The type element.
    pub ty: VarType,
    /// The FMI spelling (`parameter`, `output`, ...); `local` when absent.
    pub causality: String,
    /// The FMI spelling; when absent, the standard's default (`continuous` in FMI 2.0; in
    /// FMI 3.0 `fixed` for parameters, `continuous` for floats, else `discrete`).
    pub variability: String,
    /// The `start` value as written (an array element's own entry of the array's list).
    pub start: Option<String>,
    /// `declaredType`.
    pub declared_type: Option<String>,
    /// Its place in an FMI 3.0 array; None for a scalar.
    pub element: Option<Element>,
}

/// `<DefaultExperiment>`; every attribute is optional.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    /// `startTime` [s].
    pub start: Option<f64>,
    /// `stopTime` [s].
    pub stop: Option<f64>,
    /// `stepSize` [s].
    pub step: Option<f64>,
    /// `tolerance` (relative).
    pub tolerance: Option<f64>,
}

/// The parts of `modelDescription.xml` the host uses.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    /// The standard, from `fmiVersion`: it chooses the binary's API.
    pub standard: Standard,
    /// `fmiVersion` as written (`2.0`, `3.0`).
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid` (FMI 2.0) or `instantiationToken` (FMI 3.0), passed to the instantiation.
    pub token: String,
    /// `modelIdentifier` of `<CoSimulation>`.
    pub model_identifier: String,
    /// The names of `<LogCategories>`, in order.
    pub log_categories: Vec<String>,
    /// `<ModelVariables>`, in order, arrays spelled out and FMI 3.0 aliases after their
    /// variable.
    pub variables: Vec<ScalarVariable>,
    /// `<DefaultExperiment>` (all None if absent).
    pub default_experiment: DefaultExperiment,
}

/// The most scalars a description may spell out (arrays expanded): far beyond any real model,
/// and a bound on what a hostile `<Dimension start="...">` can make the host allocate.
pub const MAX_SCALARS: usize = 1 << 20;

type Attributes = HashMap<String, String>;

fn attributes(e: &BytesStart) -> Result<Attributes> {
    let mut map = HashMap::new();
    for a in e.attributes() {
        let a = a.context("malformed attribute")?;
        let value = a
            .normalized_value(XmlVersion::Implicit1_0)
            .context("malformed attribute value")?;
        map.insert(a.key.as_ref().to_string(), value.into_owned());
    }
    Ok(map)
}

fn parse_f64(map: &Attributes, key: &str) -> Result<Option<f64>> {
    map.get(key)
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .with_context(|| format!("{key}=\"{s}\" is not a number"))
        })
        .transpose()
}

fn value_reference(attrs: &Attributes, name: &str) -> Result<u32> {
    let vr = attrs
        .get("valueReference")
        .ok_or_else(|| anyhow!("{name}: no valueReference"))?;
    vr.trim()
        .parse()
        .with_context(|| format!("{name}: valueReference=\"{vr}\" is not a u32"))
}

/// A `<Dimension>` of an FMI 3.0 array: a fixed size, or the value reference of the
/// structural parameter or constant that holds it.
#[derive(Clone, Copy, Debug)]
enum Dimension {
    Fixed(u64),
    Vr(u32),
}

/// An FMI 3.0 variable as written, spelled out once every variable is read (a dimension may
/// refer to a variable further down).
struct Variable3 {
    ty: VarType,
    attrs: Attributes,
    dimensions: Vec<Dimension>,
    aliases: Vec<String>,
}

/// What is being read.
enum Open {
    /// An FMI 2.0 `<ScalarVariable>` and its type element once seen.
    Scalar2(Attributes, Option<ScalarVariable>),
    /// An FMI 3.0 variable element.
    Variable3(Variable3),
}

impl ModelDescription {
    /// Parses the text of a `modelDescription.xml` of FMI 2.0 or FMI 3.0 (chosen by the
    /// root's `fmiVersion`).
    pub fn parse(xml: &str) -> Result<ModelDescription> {
        let mut md = ModelDescription {
            standard: Standard::Fmi2,
            fmi_version: String::new(),
            model_name: String::new(),
            token: String::new(),
            model_identifier: String::new(),
            log_categories: Vec::new(),
            variables: Vec::new(),
            default_experiment: DefaultExperiment::default(),
        };
        let mut reader = Reader::from_str(xml);
        // The open elements, root first: an element's meaning depends on where it stands
        // (`<Real>` in a ScalarVariable is a type, in a SimpleType a declaration).
        let mut stack: Vec<String> = Vec::new();
        let mut open: Option<Open> = None;
        let mut raw3: Vec<Variable3> = Vec::new();
        let mut seen_root = false;
        loop {
            let event = reader
                .read_event()
                .with_context(|| format!("malformed XML at byte {}", reader.buffer_position()))?;
            let (e, is_start) = match &event {
                Event::Start(e) => (e, true),
                Event::Empty(e) => (e, false),
                Event::End(_) => {
                    let closed = stack.pop().unwrap_or_default();
                    if stack.len() == 2 && stack[1] == "ModelVariables" {
                        finish(open.take(), &closed, &mut md.variables, &mut raw3)?;
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = e.name().as_ref().to_string();
            let attrs = attributes(e)?;
            let parent: Vec<&str> = stack.iter().map(String::as_str).collect();
            match (parent.as_slice(), name.as_str()) {
                ([], "fmiModelDescription") => {
                    seen_root = true;
                    md.fmi_version = attrs.get("fmiVersion").cloned().unwrap_or_default();
                    md.standard = match md.fmi_version.as_str() {
                        "2.0" => Standard::Fmi2,
                        v if v.starts_with("3.") => Standard::Fmi3,
                        v => bail!("fmiVersion is \"{v}\": this host reads 2.0 and 3.0"),
                    };
                    md.model_name = attrs.get("modelName").cloned().unwrap_or_default();
                    let token = match md.standard {
                        Standard::Fmi2 => "guid",
                        Standard::Fmi3 => "instantiationToken",
                    };
                    md.token = attrs.get(token).cloned().unwrap_or_default();
                }
                ([], other) => bail!("the root element is <{other}>, not <fmiModelDescription>"),
                ([_], "CoSimulation") => {
                    md.model_identifier = attrs
                        .get("modelIdentifier")
                        .cloned()
                        .ok_or_else(|| anyhow!("<CoSimulation> has no modelIdentifier"))?;
                }
                ([_], "DefaultExperiment") => {
                    md.default_experiment = DefaultExperiment {
                        start: parse_f64(&attrs, "startTime")?,
                        stop: parse_f64(&attrs, "stopTime")?,
                        step: parse_f64(&attrs, "stepSize")?,
                        tolerance: parse_f64(&attrs, "tolerance")?,
                    };
                }
                ([_, "LogCategories"], "Category") => {
                    if let Some(c) = attrs.get("name") {
                        md.log_categories.push(c.clone());
                    }
                }
                ([_, "ModelVariables"], element) => {
                    let var = match md.standard {
                        Standard::Fmi2 if element == "ScalarVariable" => {
                            ensure!(is_start, "a ScalarVariable without a type element");
                            Some(Open::Scalar2(attrs, None))
                        }
                        Standard::Fmi3 => type3(element).map(|ty| {
                            Open::Variable3(Variable3 {
                                ty,
                                attrs,
                                dimensions: Vec::new(),
                                aliases: Vec::new(),
                            })
                        }),
                        Standard::Fmi2 => None,
                    };
                    if let Some(var) = var {
                        open = Some(var);
                        if !is_start {
                            finish(open.take(), element, &mut md.variables, &mut raw3)?;
                        }
                    }
                }
                ([_, "ModelVariables", _], child) => match open.as_mut() {
                    Some(Open::Scalar2(sv, slot @ None)) => {
                        *slot = Some(scalar2(sv, child, &attrs)?);
                    }
                    Some(Open::Variable3(v)) if child == "Dimension" => {
                        v.dimensions.push(dimension(&v.attrs, &attrs)?);
                    }
                    Some(Open::Variable3(v)) if child == "Alias" => {
                        v.aliases.push(
                            attrs
                                .get("name")
                                .cloned()
                                .ok_or_else(|| anyhow!("an <Alias> without a name"))?,
                        );
                    }
                    _ => {}
                },
                _ => {}
            }
            if is_start {
                stack.push(name);
            }
        }
        ensure!(seen_root, "no <fmiModelDescription> element");
        if md.standard == Standard::Fmi3 {
            md.variables = expand3(&raw3)?;
        }
        ensure!(
            !md.model_identifier.is_empty(),
            "no <CoSimulation> element: not a co-simulation FMU"
        );
        Ok(md)
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The variable called `name`, or an error that lists near matches.
    pub fn require(&self, name: &str) -> Result<&ScalarVariable> {
        self.variable(name).ok_or_else(|| {
            let prefix = name.split('.').next().unwrap_or(name);
            let near: Vec<&str> = self
                .variables
                .iter()
                .map(|v| v.name.as_str())
                .filter(|n| n.starts_with(prefix))
                .collect();
            if near.is_empty() {
                anyhow!("{} has no variable \"{name}\"", self.model_identifier)
            } else {
                anyhow!(
                    "{} has no variable \"{name}\" (similar: {})",
                    self.model_identifier,
                    near.join(", ")
                )
            }
        })
    }

    /// The variables with causality output, in model order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.variables.iter().filter(|v| v.causality == "output")
    }

    /// How many values a get or set of value reference `vr` serializes: its array's length,
    /// else 1 (also for a value reference the description does not know: the FMU judges it).
    pub fn values_of(&self, vr: u32) -> usize {
        self.variables
            .iter()
            .find(|v| v.vr == vr)
            .and_then(|v| v.element)
            .map_or(1, |e| e.len)
    }

    /// Where the scalars `vars` sit in one get or set call of their type: the value
    /// references to pass (an array once, however many of its elements are asked for), the
    /// number of values they serialize, and each scalar's position among those values.
    pub fn layout(&self, vars: &[&ScalarVariable]) -> Layout {
        let mut l = Layout::default();
        let mut arrays: Vec<(u32, usize)> = Vec::new();
        for v in vars {
            match v.element {
                None => {
                    l.vrs.push(v.vr);
                    l.positions.push(l.values);
                    l.values += 1;
                }
                Some(e) => {
                    let base = match arrays.iter().find(|(vr, _)| *vr == v.vr) {
                        Some((_, base)) => *base,
                        None => {
                            arrays.push((v.vr, l.values));
                            l.vrs.push(v.vr);
                            l.values += e.len;
                            l.values - e.len
                        }
                    };
                    l.positions.push(base + e.index);
                }
            }
        }
        l
    }
}

/// See [`ModelDescription::layout`].
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Layout {
    /// The value references of the call, each array once.
    pub vrs: Vec<u32>,
    /// The number of values the call serializes.
    pub values: usize,
    /// Each scalar's position among them.
    pub positions: Vec<usize>,
}

/// The type element `element` (with its attributes `attrs`) of the FMI 2.0 ScalarVariable
/// whose attributes are `sv`.
fn scalar2(sv: &Attributes, element: &str, attrs: &Attributes) -> Result<ScalarVariable> {
    let ty = match element {
        "Real" => VarType::Real,
        "Integer" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        "Enumeration" => VarType::Enumeration,
        other => bail!(
            "ScalarVariable \"{}\": <{other}> is not a type element",
            sv.get("name").map_or("", String::as_str)
        ),
    };
    let name = sv
        .get("name")
        .cloned()
        .ok_or_else(|| anyhow!("ScalarVariable without name"))?;
    Ok(ScalarVariable {
        vr: value_reference(sv, &name)?,
        ty,
        causality: sv
            .get("causality")
            .cloned()
            .unwrap_or_else(|| "local".into()),
        variability: sv
            .get("variability")
            .cloned()
            .unwrap_or_else(|| "continuous".into()),
        start: attrs.get("start").cloned(),
        declared_type: attrs.get("declaredType").cloned(),
        element: None,
        name,
    })
}

/// A `<Dimension>` of the FMI 3.0 variable whose attributes are `var`.
fn dimension(var: &Attributes, attrs: &Attributes) -> Result<Dimension> {
    let name = var.get("name").map_or("", String::as_str);
    match (attrs.get("start"), attrs.get("valueReference")) {
        (Some(n), None) => Ok(Dimension::Fixed(n.trim().parse().with_context(|| {
            format!("{name}: <Dimension start=\"{n}\"> is not a size")
        })?)),
        (None, Some(vr)) => Ok(Dimension::Vr(vr.trim().parse().with_context(|| {
            format!("{name}: <Dimension valueReference=\"{vr}\"> is not a u32")
        })?)),
        _ => bail!("{name}: a <Dimension> needs exactly one of start and valueReference"),
    }
}

/// Ends the variable `open` at the end tag of `element`: an FMI 2.0 one is complete, an FMI
/// 3.0 one waits in `raw3` to be spelled out.
fn finish(
    open: Option<Open>,
    element: &str,
    out: &mut Vec<ScalarVariable>,
    raw3: &mut Vec<Variable3>,
) -> Result<()> {
    match open {
        Some(Open::Scalar2(attrs, var)) => {
            let name = attrs.get("name").cloned().unwrap_or_default();
            out.push(var.ok_or_else(|| anyhow!("ScalarVariable \"{name}\" has no type element"))?);
        }
        Some(Open::Variable3(v)) => raw3.push(v),
        None => ensure!(element != "ScalarVariable", "unbalanced </ScalarVariable>"),
    }
    Ok(())
}

/// The name of element `index` (1-based, one per dimension) of the array `name`, as FMI 2.0
/// spells it: `a[1]`, `a[1,2]`, and the index inside a derivative, `der(a[1])`, `der(a[1], 2)`.
fn element_name(name: &str, index: &[usize]) -> String {
    let subscript = index
        .iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(",");
    if let Some(inner) = name.strip_prefix("der(").and_then(|s| s.strip_suffix(')')) {
        let (base, order) = inner.split_once(',').unwrap_or((inner, ""));
        let order = if order.is_empty() {
            String::new()
        } else {
            format!(",{order}")
        };
        format!("der({}[{subscript}]{order})", base.trim_end())
    } else {
        format!("{name}[{subscript}]")
    }
}

/// The scalars of the FMI 3.0 variables `raw`: arrays element by element, then each alias
/// the same way.
fn expand3(raw: &[Variable3]) -> Result<Vec<ScalarVariable>> {
    let mut out = Vec::new();
    for v in raw {
        let name = v
            .attrs
            .get("name")
            .cloned()
            .ok_or_else(|| anyhow!("a <{:?}> variable without name", v.ty))?;
        let vr = value_reference(&v.attrs, &name)?;
        let mut sizes = Vec::new();
        for d in &v.dimensions {
            sizes.push(match *d {
                Dimension::Fixed(n) => n,
                Dimension::Vr(target) => {
                    let size = raw
                        .iter()
                        .find(|r| {
                            r.attrs
                                .get("valueReference")
                                .is_some_and(|s| s.trim().parse() == Ok(target))
                        })
                        .and_then(|r| r.attrs.get("start"))
                        .ok_or_else(|| {
                            anyhow!(
                                "{name}: its <Dimension> refers to valueReference {target}, \
                                 which has no start value"
                            )
                        })?;
                    size.trim().parse().with_context(|| {
                        format!("{name}: the dimension's start \"{size}\" is not a size")
                    })?
                }
            });
        }
        let len = sizes.iter().try_fold(1u64, |n, s| n.checked_mul(*s));
        let len = match len {
            Some(n) if n as u128 + out.len() as u128 <= MAX_SCALARS as u128 => n as usize,
            _ => bail!(
                "{name}: an array of {} elements makes the description longer than the {MAX_SCALARS} \
                 scalars this host spells out",
                sizes
                    .iter()
                    .map(u64::to_string)
                    .collect::<Vec<_>>()
                    .join(" x ")
            ),
        };
        let causality = v
            .attrs
            .get("causality")
            .cloned()
            .unwrap_or_else(|| "local".into());
        let variability = v.attrs.get("variability").cloned().unwrap_or_else(|| {
            match (causality.as_str(), v.ty) {
                ("parameter" | "calculatedParameter" | "structuralParameter", _) => "fixed",
                (_, VarType::Real | VarType::Other("Float32")) => "continuous",
                _ => "discrete",
            }
            .into()
        });
        let starts: Option<Vec<&str>> =
            v.attrs.get("start").map(|s| s.split_whitespace().collect());
        let template = ScalarVariable {
            name: String::new(),
            vr,
            ty: v.ty,
            causality,
            variability,
            start: None,
            declared_type: v.attrs.get("declaredType").cloned(),
            element: None,
        };
        for alias in std::iter::once(&name).chain(&v.aliases) {
            if v.dimensions.is_empty() {
                out.push(ScalarVariable {
                    name: alias.clone(),
                    start: v.attrs.get("start").cloned(),
                    ..template.clone()
                });
                continue;
            }
            for k in 0..len {
                // Row-major: the last dimension varies fastest.
                let mut index = vec![0; sizes.len()];
                let mut rest = k;
                for (i, s) in sizes.iter().enumerate().rev() {
                    index[i] = rest % *s as usize + 1;
                    rest /= *s as usize;
                }
                let start = starts.as_ref().and_then(|s| match s.as_slice() {
                    [one] => Some(one.to_string()),
                    list => list.get(k).map(|x| x.to_string()),
                });
                out.push(ScalarVariable {
                    name: element_name(alias, &index),
                    start,
                    element: Some(Element { index: k, len }),
                    ..template.clone()
                });
            }
            ensure!(
                out.len() <= MAX_SCALARS,
                "the description spells out more than {MAX_SCALARS} scalars"
            );
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FMI2: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M"/>
  <LogCategories><Category name="logStatusError"/></LogCategories>
  <TypeDefinitions><SimpleType name="T"><Real unit="m"/></SimpleType>
    <SimpleType name="E"><Enumeration><Item name="a" value="1"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="x[1]" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="4" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="5" causality="parameter" variability="fixed">
      <Enumeration declaredType="E" start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    const FMI3: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M"/>
  <TypeDefinitions><Float64Type name="T" unit="m"/>
    <EnumerationType name="E"><Item name="a" value="1"/></EnumerationType></TypeDefinitions>
  <LogCategories><Category name="logStatusError"/><Category name="logEvents"/></LogCategories>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="x" valueReference="3" causality="output"><Dimension start="2"/></Float64>
    <Float64 name="k" valueReference="6" causality="parameter" variability="tunable" start="1 2 3">
      <Dimension valueReference="1"/><Alias name="gain"/></Float64>
    <Float64 name="m" valueReference="7" causality="local" start="7">
      <Dimension start="2"/><Dimension start="3"/></Float64>
    <Float64 name="der(x)" valueReference="8"><Dimension start="2"/></Float64>
    <Enumeration name="mode" valueReference="9" declaredType="E" causality="parameter" start="1"/>
    <Int32 name="count" valueReference="10" causality="parameter" start="4"/>
    <Binary name="blob" valueReference="11"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="3"/></ModelStructure>
</fmiModelDescription>"#;

    fn names(md: &ModelDescription) -> Vec<&str> {
        md.variables.iter().map(|v| v.name.as_str()).collect()
    }

    #[test]
    fn fmi2_descriptions_read_as_before() {
        let md = ModelDescription::parse(FMI2).unwrap();
        assert_eq!(md.standard, Standard::Fmi2);
        assert_eq!(
            (md.token.as_str(), md.model_identifier.as_str()),
            ("{g}", "M")
        );
        assert_eq!(md.log_categories, ["logStatusError"]);
        assert_eq!(names(&md), ["x[1]", "x[2]", "mode"]);
        let mode = md.require("mode").unwrap();
        assert_eq!(mode.ty, VarType::Enumeration);
        assert_eq!(mode.start.as_deref(), Some("1"));
        assert_eq!(mode.declared_type.as_deref(), Some("E"));
        assert_eq!(md.variable("x[1]").unwrap().variability, "continuous");
        assert!(md.variables.iter().all(|v| v.element.is_none()));
        assert_eq!(md.default_experiment.stop, Some(2.0));
    }

    #[test]
    fn fmi3_arrays_are_spelled_out_under_the_fmi2_names() {
        let md = ModelDescription::parse(FMI3).unwrap();
        assert_eq!(md.standard, Standard::Fmi3);
        assert_eq!(md.token, "{t}");
        assert_eq!(md.log_categories, ["logStatusError", "logEvents"]);
        assert_eq!(
            names(&md),
            [
                "time",
                "n",
                "x[1]",
                "x[2]",
                "k[1]",
                "k[2]",
                "k[3]",
                "gain[1]",
                "gain[2]",
                "gain[3]",
                "m[1,1]",
                "m[1,2]",
                "m[1,3]",
                "m[2,1]",
                "m[2,2]",
                "m[2,3]",
                "der(x[1])",
                "der(x[2])",
                "mode",
                "count",
                "blob"
            ]
        );
        let x2 = md.require("x[2]").unwrap();
        assert_eq!((x2.vr, x2.element), (3, Some(Element { index: 1, len: 2 })));
        assert_eq!(md.require("k[3]").unwrap().start.as_deref(), Some("3"));
        assert_eq!(md.require("gain[2]").unwrap().vr, 6);
        assert_eq!(md.require("m[2,1]").unwrap().element.unwrap().index, 3);
        assert_eq!(md.require("m[1,1]").unwrap().start.as_deref(), Some("7"));
        assert_eq!(md.require("der(x[2])").unwrap().variability, "continuous");
        assert_eq!(md.require("mode").unwrap().ty, VarType::Enumeration);
        assert_eq!(md.require("mode").unwrap().variability, "fixed");
        assert_eq!(md.require("count").unwrap().ty, VarType::Integer);
        assert_eq!(md.require("blob").unwrap().ty, VarType::Other("Binary"));
        assert_eq!(md.require("blob").unwrap().variability, "discrete");
        assert_eq!(md.values_of(3), 2);
        assert_eq!(md.values_of(7), 6);
        assert_eq!(md.values_of(9), 1);
        assert_eq!(md.outputs().count(), 2);
    }

    #[test]
    fn a_layout_passes_each_array_once() {
        let md = ModelDescription::parse(FMI3).unwrap();
        let vars: Vec<&ScalarVariable> = ["x[2]", "count", "x[1]", "m[2,3]"]
            .iter()
            .map(|n| md.require(n).unwrap())
            .collect();
        let l = md.layout(&vars);
        assert_eq!(l.vrs, [3, 10, 7]);
        assert_eq!(l.values, 2 + 1 + 6);
        assert_eq!(l.positions, [1, 2, 0, 8]);
        // FMI 2.0: one value reference per scalar, as asked.
        let md = ModelDescription::parse(FMI2).unwrap();
        let vars: Vec<&ScalarVariable> = ["x[2]", "x[2]"]
            .iter()
            .map(|n| md.require(n).unwrap())
            .collect();
        let l = md.layout(&vars);
        assert_eq!((l.vrs, l.values, l.positions), (vec![4, 4], 2, vec![0, 1]));
    }

    #[test]
    fn bad_descriptions_are_named() {
        for (xml, says) in [
            ("<a/>", "not <fmiModelDescription>"),
            ("", "no <fmiModelDescription>"),
            (
                r#"<fmiModelDescription fmiVersion="1.0"/>"#,
                "this host reads 2.0 and 3.0",
            ),
            (
                r#"<fmiModelDescription fmiVersion="3.0"><ModelExchange modelIdentifier="M"/></fmiModelDescription>"#,
                "not a co-simulation FMU",
            ),
            (
                r#"<fmiModelDescription fmiVersion="2.0"><CoSimulation modelIdentifier="M"/><ModelVariables><ScalarVariable name="a" valueReference="1"></ScalarVariable></ModelVariables></fmiModelDescription>"#,
                "has no type element",
            ),
            (
                r#"<fmiModelDescription fmiVersion="3.0"><CoSimulation modelIdentifier="M"/><ModelVariables><Float64 name="a" valueReference="x"/></ModelVariables></fmiModelDescription>"#,
                "is not a u32",
            ),
            (
                r#"<fmiModelDescription fmiVersion="3.0"><CoSimulation modelIdentifier="M"/><ModelVariables><Float64 name="a" valueReference="1"><Dimension start="99999999999"/><Dimension start="99999999999"/></Float64></ModelVariables></fmiModelDescription>"#,
                "scalars this host spells out",
            ),
            (
                r#"<fmiModelDescription fmiVersion="3.0"><CoSimulation modelIdentifier="M"/><ModelVariables><Float64 name="a" valueReference="1"><Dimension valueReference="5"/></Float64></ModelVariables></fmiModelDescription>"#,
                "refers to valueReference 5",
            ),
            (
                r#"<fmiModelDescription fmiVersion="3.0"><CoSimulation modelIdentifier="M"/><ModelVariables><Float64 name="a" valueReference="1"></Int32></ModelVariables></fmiModelDescription>"#,
                "malformed XML",
            ),
        ] {
            let e = format!("{:#}", ModelDescription::parse(xml).unwrap_err());
            assert!(e.contains(says), "{xml}: {e}");
        }
    }
}
