//! The generated model descriptions: committed files up to date, well-formed, structured as
//! FMI 2.0 §2.2 requires, and consistent with the variable table.

mod common;

use fmu_build::packaging::xml::{model_description, FIXED_DATE};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use rp_fmu::fmi2::description;
use rp_fmu::variables::{self, ModelKind};
use std::collections::{BTreeMap, HashSet};

/// A parsed element.
#[derive(Debug)]
struct Node {
    name: String,
    attrs: BTreeMap<String, String>,
    children: Vec<Node>,
}

impl Node {
    fn attr(&self, k: &str) -> Option<&str> {
        self.attrs.get(k).map(String::as_str)
    }

    fn child(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }

    fn all(&self, name: &str) -> impl Iterator<Item = &Node> {
        let name = name.to_string();
        self.children.iter().filter(move |c| c.name == name)
    }
}

fn node(e: &BytesStart) -> Node {
    let mut attrs = BTreeMap::new();
    for a in e.attributes() {
        let a = a.expect("well-formed attribute");
        let v = a
            .normalized_value(XmlVersion::Implicit1_0)
            .expect("well-formed attribute value");
        let old = attrs.insert(a.key.as_ref().to_string(), v.into_owned());
        assert!(old.is_none(), "duplicate attribute {:?}", a.key);
    }
    Node {
        name: e.name().as_ref().to_string(),
        attrs,
        children: Vec::new(),
    }
}

/// Parses a whole document strictly; returns the declaration's content and the root.
fn parse(xml: &str) -> (String, Node) {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Node> = Vec::new();
    let mut root = None;
    let mut decl = None;
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Decl(d) => decl = Some(d.to_string()),
            Event::Start(e) => stack.push(node(&e)),
            Event::Empty(e) => {
                let n = node(&e);
                match stack.last_mut() {
                    Some(p) => p.children.push(n),
                    None => root = Some(n),
                }
            }
            Event::End(_) => {
                let n = stack.pop().expect("balanced");
                match stack.last_mut() {
                    Some(p) => p.children.push(n),
                    None => root = Some(n),
                }
            }
            Event::Text(t) => assert!(
                t.chars().all(|c| c.is_ascii_whitespace()),
                "unexpected text {t:?}"
            ),
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(stack.is_empty(), "unclosed elements");
    (
        decl.expect("an XML declaration"),
        root.expect("a root element"),
    )
}

fn number(n: &Node, k: &str) -> Option<f64> {
    n.attr(k).map(|s| {
        // A Boolean's start: false and true, read as 0 and 1 (the table's values).
        let x: f64 = match (n.name.as_str(), s) {
            ("Boolean", "false") => 0.0,
            ("Boolean", "true") => 1.0,
            _ => s
                .parse()
                .unwrap_or_else(|_| panic!("{}.{k}=\"{s}\" is not a number", n.name)),
        };
        assert!(x.is_finite(), "{}.{k} is not finite", n.name);
        x
    })
}

fn indices(s: &str) -> Vec<usize> {
    s.split_whitespace()
        .map(|t| t.parse().expect("an index"))
        .collect()
}

#[test]
fn committed_descriptions_are_current() {
    for kind in ModelKind::ALL {
        let path = common::workspace()
            .join("modelDescription")
            .join(format!("{}.xml", kind.identifier()));
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; run `cargo run --release -p fmu-build -- build --out target/fmus` \
                 and commit modelDescription/",
                path.display()
            )
        });
        assert!(
            committed == model_description(kind, FIXED_DATE),
            "{} is out of date with the variable table: run `cargo run --release -p fmu-build \
             -- build --out target/fmus` (without SOURCE_DATE_EPOCH) and commit \
             modelDescription/",
            path.display()
        );
    }
}

const ORDER: [&str; 9] = [
    "ModelExchange",
    "CoSimulation",
    "UnitDefinitions",
    "TypeDefinitions",
    "LogCategories",
    "DefaultExperiment",
    "VendorAnnotations",
    "ModelVariables",
    "ModelStructure",
];

#[test]
fn descriptions_are_well_formed_fmi2() {
    for kind in ModelKind::ALL {
        let id = kind.identifier();
        let xml = model_description(kind, FIXED_DATE);
        let (decl, root) = parse(&xml);
        assert!(
            decl.contains("version=\"1.0\"") && decl.contains("encoding=\"UTF-8\""),
            "{id}: declaration {decl}"
        );
        assert_eq!(root.name, "fmiModelDescription");
        assert_eq!(root.attr("fmiVersion"), Some("2.0"));
        assert_eq!(root.attr("modelName"), Some(id));
        assert_eq!(root.attr("guid"), Some(description::guid(kind).as_str()));
        assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
        // The friction's and stops' indicators (3 on the slider, 1 more on the frame).
        let nz = rp_fmu::variables::event_indicator_count(kind).to_string();
        assert_eq!(root.attr("numberOfEventIndicators"), Some(nz.as_str()));
        assert_eq!(root.attr("generationDateAndTime"), Some(FIXED_DATE));
        for k in ["description", "author", "version", "generationTool"] {
            assert!(root.attr(k).is_some_and(|v| !v.is_empty()), "{id}: no {k}");
        }

        // Element order, each at most once, and no empty lists.
        let names: Vec<&str> = root.children.iter().map(|c| c.name.as_str()).collect();
        let positions: Vec<usize> = names
            .iter()
            .map(|n| {
                ORDER
                    .iter()
                    .position(|o| o == n)
                    .unwrap_or_else(|| panic!("{id}: unexpected element {n}"))
            })
            .collect();
        assert!(
            positions.windows(2).all(|w| w[0] < w[1]),
            "{id}: element order {names:?}"
        );
        for required in ["CoSimulation", "ModelVariables", "ModelStructure"] {
            assert!(names.contains(&required), "{id}: no {required}");
        }
        let me = root
            .child("ModelExchange")
            .unwrap_or_else(|| panic!("{id}: no ModelExchange"));
        assert_eq!(me.attr("modelIdentifier"), Some(id));
        for flag in [
            "completedIntegratorStepNotNeeded",
            "canBeInstantiatedOnlyOncePerProcess",
            "canNotUseMemoryManagementFunctions",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ] {
            assert!(
                matches!(me.attr(flag), Some("true" | "false")),
                "{id}: ModelExchange {flag}"
            );
        }
        for list in [
            "UnitDefinitions",
            "TypeDefinitions",
            "LogCategories",
            "ModelVariables",
        ] {
            if let Some(n) = root.child(list) {
                assert!(!n.children.is_empty(), "{id}: empty {list}");
            }
        }
        let cs = root.child("CoSimulation").unwrap();
        assert_eq!(cs.attr("modelIdentifier"), Some(id));
        assert_eq!(cs.attr("canNotUseMemoryManagementFunctions"), Some("true"));
        for flag in [
            "canHandleVariableCommunicationStepSize",
            "canInterpolateInputs",
            "canRunAsynchronuously",
            "canBeInstantiatedOnlyOncePerProcess",
            "canGetAndSetFMUstate",
            "canSerializeFMUstate",
            "providesDirectionalDerivative",
        ] {
            assert!(
                matches!(cs.attr(flag), Some("true" | "false")),
                "{id}: {flag}"
            );
        }
        let de = root.child("DefaultExperiment").unwrap();
        assert_eq!(number(de, "startTime"), Some(description::DEFAULT_START));
        assert_eq!(number(de, "stopTime"), Some(description::DEFAULT_STOP));
        assert_eq!(number(de, "stepSize"), Some(description::DEFAULT_STEP));
        assert_eq!(
            number(de, "tolerance"),
            Some(description::DEFAULT_TOLERANCE)
        );
        let categories: Vec<&str> = root
            .child("LogCategories")
            .unwrap()
            .all("Category")
            .filter_map(|c| c.attr("name"))
            .collect();
        for c in ["logStatusWarning", "logStatusError", "logAll"] {
            assert!(categories.contains(&c), "{id}: no log category {c}");
        }

        // Units.
        let mut units: BTreeMap<String, HashSet<String>> = BTreeMap::new();
        if let Some(ud) = root.child("UnitDefinitions") {
            for u in ud.all("Unit") {
                let name = u.attr("name").expect("unit name").to_string();
                // A BaseUnit exactly when the table states the unit's SI exponents.
                let declared = variables::UNITS
                    .iter()
                    .find(|x| x.name == name)
                    .unwrap_or_else(|| panic!("{id}: unit {name} not in the table"));
                assert_eq!(
                    u.all("BaseUnit").count(),
                    usize::from(declared.exponents.is_some()),
                    "{id}: unit {name} BaseUnit"
                );
                let display: HashSet<String> = u
                    .all("DisplayUnit")
                    .map(|d| {
                        number(d, "factor").expect("factor");
                        number(d, "offset").expect("offset");
                        d.attr("name").expect("display unit name").to_string()
                    })
                    .collect();
                assert!(
                    units.insert(name.clone(), display).is_none(),
                    "{id}: unit {name} twice"
                );
            }
        }
        // Variables.
        let vars: Vec<&Node> = root
            .child("ModelVariables")
            .unwrap()
            .all("ScalarVariable")
            .collect();
        // FMI 2.0 declares every variable of the table but the independent one.
        let table: Vec<&variables::Variable> = description::variables(kind).collect();
        assert_eq!(vars.len(), table.len(), "{id}: variable count");
        assert_eq!(
            table.len() + 1,
            variables::variables(kind).count(),
            "{id}: all but time"
        );
        assert!(root.child("TypeDefinitions").is_none(), "{id}: no types");
        let mut vrs = HashSet::new();
        let mut used_units = HashSet::new();
        for (sv, tv) in vars.iter().zip(&table) {
            let name = sv.attr("name").expect("name");
            assert_eq!(name, tv.name, "{id}: variable order");
            let vr: u32 = sv.attr("valueReference").unwrap().parse().unwrap();
            assert_eq!(vr, tv.vr);
            assert!(vrs.insert(vr), "{id}: value reference {vr} twice");
            assert!(sv.attr("initial").is_none(), "{id}: {name} has initial");
            let causality = sv.attr("causality").expect("causality");
            let variability = sv.attr("variability").expect("variability");
            let legal = match causality {
                "parameter" | "calculatedParameter" => ["fixed", "tunable"].as_slice(),
                "input" => &["discrete", "continuous"],
                "output" => &["constant", "discrete", "continuous"],
                "local" => &["constant", "fixed", "tunable", "discrete", "continuous"],
                other => panic!("{id}: {name} causality {other}"),
            };
            assert!(
                legal.contains(&variability),
                "{id}: {name} is {causality} and {variability}"
            );
            assert_eq!(sv.children.len(), 1, "{id}: {name} type elements");
            let ty = &sv.children[0];
            let start = number(ty, "start");
            assert_eq!(
                start.is_some(),
                matches!(causality, "parameter" | "input"),
                "{id}: {name} start"
            );
            assert_eq!(start, tv.start(), "{id}: {name} start value");
            let (min, max) = (number(ty, "min"), number(ty, "max"));
            if let (Some(lo), Some(hi)) = (min, max) {
                assert!(lo <= hi, "{id}: {name} min > max");
            }
            if let (Some(s), Some(lo)) = (start, min) {
                assert!(s >= lo, "{id}: {name} start below min");
            }
            if let (Some(s), Some(hi)) = (start, max) {
                assert!(s <= hi, "{id}: {name} start above max");
            }
            match ty.name.as_str() {
                "Real" => {
                    if let Some(u) = ty.attr("unit") {
                        used_units.insert(u.to_string());
                        let display = units
                            .get(u)
                            .unwrap_or_else(|| panic!("{id}: {name} uses undefined unit {u}"));
                        if let Some(d) = ty.attr("displayUnit") {
                            assert!(
                                display.contains(d),
                                "{id}: {name}: {d} is no display unit of {u}"
                            );
                        }
                    } else {
                        assert!(ty.attr("displayUnit").is_none(), "{id}: {name}");
                    }
                }
                "Boolean" => {}
                "Integer" => {
                    assert!(ty.attr("declaredType").is_none(), "{id}: {name}");
                    // A mode: the enumeration's range, and each item named in the description.
                    if let variables::Type::Enumeration(t) = tv.ty {
                        let e = variables::ENUMERATIONS
                            .iter()
                            .find(|e| e.name == t)
                            .unwrap();
                        let values = e.items.iter().map(|(_, v, _)| f64::from(*v));
                        assert_eq!(min, values.clone().reduce(f64::min), "{id}: {name} min");
                        assert_eq!(max, values.reduce(f64::max), "{id}: {name} max");
                        let text = sv.attr("description").unwrap();
                        for (item, value, _) in e.items {
                            assert!(
                                text.contains(&format!("{item} = {value}")),
                                "{id}: {name}'s description does not name {item} = {value}"
                            );
                        }
                    }
                }
                other => panic!("{id}: {name} has type element {other}"),
            }
        }
        let defined: HashSet<String> = units.keys().cloned().collect();
        assert_eq!(
            defined, used_units,
            "{id}: defined units are exactly the used ones"
        );

        // Model structure.
        let causality = |i: usize| vars[i - 1].attr("causality").unwrap();
        let ms = root.child("ModelStructure").unwrap();
        for list in ["Outputs", "InitialUnknowns", "Derivatives"] {
            if let Some(n) = ms.child(list) {
                assert!(!n.children.is_empty(), "{id}: empty {list}");
            }
        }
        let list = |name: &str| -> Vec<&Node> {
            ms.child(name)
                .map(|o| o.all("Unknown").collect())
                .unwrap_or_default()
        };
        let index = |u: &Node| -> usize { u.attr("index").unwrap().parse().unwrap() };

        // Model exchange: a variable with a derivative attribute is the derivative of the
        // state it points at.
        let derivative = |i: usize| {
            vars[i - 1].children[0]
                .attr("derivative")
                .map(|s| s.parse::<usize>().expect("a derivative index"))
        };
        let with_derivative: Vec<usize> = (1..=vars.len())
            .filter(|&i| derivative(i).is_some())
            .collect();
        let state_vars: Vec<usize> = with_derivative
            .iter()
            .map(|&i| derivative(i).unwrap())
            .collect();
        let derivatives: Vec<usize> = list("Derivatives").into_iter().map(index).collect();
        assert_eq!(
            derivatives, with_derivative,
            "{id}: Derivatives are exactly the variables with a derivative attribute"
        );
        assert_eq!(
            derivatives.len(),
            variables::state_indices(kind).len(),
            "{id}: one derivative per continuous state"
        );
        let distinct: HashSet<usize> = state_vars.iter().copied().collect();
        assert_eq!(
            distinct.len(),
            state_vars.len(),
            "{id}: a state has two derivatives"
        );
        for (&d, &x) in with_derivative.iter().zip(&state_vars) {
            let (dv, xv) = (vars[d - 1], vars[x - 1]);
            assert_eq!(xv.children[0].name, "Real", "{id}: state {x} is not Real");
            assert_eq!(
                xv.attr("variability"),
                Some("continuous"),
                "{id}: state {x}"
            );
            assert_eq!(
                dv.attr("name").unwrap(),
                format!("der({})", xv.attr("name").unwrap()),
                "{id}: derivative {d} names its state"
            );
        }

        // Outputs: exactly the outputs; dependencies on inputs (fixed) and states (dependent).
        let expected_outputs: Vec<usize> = (1..=vars.len())
            .filter(|&i| causality(i) == "output")
            .collect();
        let outputs = list("Outputs");
        assert_eq!(
            outputs.iter().map(|u| index(u)).collect::<Vec<_>>(),
            expected_outputs,
            "{id}: Outputs"
        );
        for u in outputs.iter().chain(&list("Derivatives")) {
            let me = index(u);
            let deps = indices(u.attr("dependencies").expect("dependencies"));
            let kinds: Vec<&str> = u
                .attr("dependenciesKind")
                .expect("dependenciesKind")
                .split_whitespace()
                .collect();
            assert_eq!(deps.len(), kinds.len(), "{id}: dependenciesKind length");
            assert!(
                deps.windows(2).all(|w| w[0] < w[1]),
                "{id}: dependencies ascending"
            );
            for (d, k) in deps.iter().zip(&kinds) {
                match causality(*d) {
                    "input" => {
                        let fixed = table[me - 1].fixed_dependency(kind, table[*d - 1].slot);
                        let want = if fixed { "fixed" } else { "dependent" };
                        assert_eq!(*k, want, "{id}: {me} on input {d}")
                    }
                    _ if state_vars.contains(d) => {
                        assert_eq!(*k, "dependent", "{id}: {me} on state {d}")
                    }
                    other => panic!("{id}: {me} depends on {d}, a {other} that is no known"),
                }
            }
            if state_vars.contains(&me) {
                assert!(
                    deps.contains(&me),
                    "{id}: output {me} is a state, not its own dependency"
                );
            }
        }

        // InitialUnknowns: outputs, calculated parameters, and the states and derivatives
        // (none of them has initial exact: no initial is written).
        let initial: Vec<usize> = list("InitialUnknowns")
            .into_iter()
            .map(|u| {
                assert!(u.attr("dependencies").is_none());
                index(u)
            })
            .collect();
        assert!(
            initial.windows(2).all(|w| w[0] < w[1]),
            "{id}: InitialUnknowns ascending"
        );
        let expected_initial: Vec<usize> = (1..=vars.len())
            .filter(|&i| {
                matches!(causality(i), "output" | "calculatedParameter")
                    || with_derivative.contains(&i)
                    || state_vars.contains(&i)
            })
            .collect();
        assert_eq!(initial, expected_initial, "{id}: InitialUnknowns");
    }
}

#[test]
fn input_dependencies_agree_with_the_stated_feedthrough() {
    // Two statements of the same fact: the dependency pattern probed from the Jacobian and
    // the table's output_dependencies (slider.a = F / m_eff, the one direct feedthrough). A
    // master orders the coupling by it, so they must agree.
    for kind in ModelKind::ALL {
        let vars: Vec<&variables::Variable> = description::variables(kind).collect();
        for u in fmu_build::packaging::xml::output_unknowns(kind) {
            let out = vars[u.index - 1];
            let inputs: Vec<&str> = u
                .dependencies
                .iter()
                .map(|(j, _)| vars[j - 1])
                .filter(|v| v.causality == variables::Causality::Input)
                .map(|v| v.name.as_str())
                .collect();
            let stated: Vec<&str> = vars
                .iter()
                .filter(|v| {
                    v.causality == variables::Causality::Input
                        && out.output_dependencies().contains(&v.slot)
                })
                .map(|v| v.name.as_str())
                .collect();
            assert_eq!(inputs, stated, "{kind:?} {}", out.name);
        }
    }
    let drive: Vec<String> = description::variables(ModelKind::RpDrive)
        .map(|v| v.name.clone())
        .collect();
    let idx = |n: &str| drive.iter().position(|x| x == n).unwrap() + 1;
    let a = fmu_build::packaging::xml::output_unknowns(ModelKind::RpDrive)
        .into_iter()
        .find(|u| u.index == idx("slider.a"))
        .unwrap();
    assert!(a.dependencies.contains(&(idx("slider.F_arm"), "fixed")));
}

#[test]
fn every_derivative_depends_on_something() {
    for kind in ModelKind::ALL {
        for d in fmu_build::packaging::xml::derivative_unknowns(kind) {
            assert!(
                !d.dependencies.is_empty(),
                "{kind:?}: derivative {} depends on nothing (the probe failed?)",
                d.index
            );
        }
    }
}

#[test]
fn guid_is_content_derived_and_stable() {
    let guids: Vec<String> = ModelKind::ALL
        .iter()
        .map(|k| description::guid(*k))
        .collect();
    for (kind, g) in ModelKind::ALL.iter().zip(&guids) {
        assert_eq!(&description::guid(*kind), g, "stable across calls");
        let b = g.as_bytes();
        assert!(
            b.len() == 38
                && b[0] == b'{'
                && b[37] == b'}'
                && [9, 14, 19, 24].iter().all(|&i| b[i] == b'-')
                && g[1..37].chars().all(|c| c == '-' || c.is_ascii_hexdigit()),
            "{g} is not a braced GUID"
        );
        assert!(
            model_description(*kind, FIXED_DATE).contains(&format!("guid=\"{g}\"")),
            "the description carries the GUID"
        );
    }
    let distinct: HashSet<&String> = guids.iter().collect();
    assert_eq!(
        distinct.len(),
        guids.len(),
        "models of different content share a GUID"
    );
}

#[test]
fn the_date_changes_the_file_but_not_the_guid() {
    let kind = ModelKind::RpSystem;
    let a = model_description(kind, FIXED_DATE);
    let b = model_description(kind, "2030-01-01T00:00:00Z");
    assert_ne!(a, b);
    assert_eq!(a.replace(FIXED_DATE, "2030-01-01T00:00:00Z"), b);
}

#[test]
fn documentation_lists_every_variable() {
    use fmu_build::packaging::documentation::page;
    use fmu_build::packaging::related;
    use fmu_host::Standard;
    for kind in ModelKind::ALL {
        let runs = related::runs(kind).unwrap();
        let html = page(kind, Standard::Fmi2, &description::guid(kind), &runs);
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(
            html.contains("<math display=\"block\">"),
            "{kind:?}: no equation"
        );
        assert!(html.contains("<svg"), "{kind:?}: no figure");
        assert!(
            !html.contains("<script"),
            "{kind:?}: the page needs no script"
        );
        assert!(
            !html.contains("src=\"http") && !html.contains("href=\"http"),
            "{kind:?}: no remote resource"
        );
        for v in description::variables(kind) {
            let cell = format!(
                "<code>{}</code>",
                fmu_build::packaging::package::escape_html(&v.name)
            );
            assert!(html.contains(&cell), "{kind:?}: {} missing", v.name);
        }
        assert!(!html.contains("Young's"), "unescaped apostrophe");
    }
}
