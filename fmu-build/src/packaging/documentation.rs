//! `documentation/index.html` of each FMU (both standards): what the model is, its schematic
//! (inline SVG), its equations (MathML), its parameters with defaults, units and sources, its
//! variables, the shipped experiments with the plot of their results (inline SVG) and links
//! to the reference files in the archive. Self-contained: no script, no network, no font
//! beyond the reader's own.

use super::content::{self, Entry};
pub use super::markup::escape_html;
use super::related::{self, Run};
use super::{schematic, terminals, xml};
use crate::plot::{Figure, Panel, Series};
use fmu_host::Standard;
use rp_fmu::fmi2::description as fmi2;
use rp_fmu::fmu::{Engine, DEFAULT_START, DEFAULT_STOP, DEFAULT_TOLERANCE};
use rp_fmu::variables::{self, Causality, ModelKind, Type, Variable};

/// The type column.
pub fn type_name(ty: Type) -> String {
    match ty {
        Type::Real => "Real".into(),
        Type::Integer => "Integer".into(),
        Type::Boolean => "Boolean".into(),
        Type::Enumeration(name) => format!("Enumeration ({name})"),
    }
}

/// A variable's unit as the tables show it: the unit, the display unit in brackets, or
/// "–" for a variable without one (Integer and Enumeration).
pub fn unit_text(v: &Variable) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(du)) => format!("{u} (shown in {du})"),
        (Some(u), None) => u.to_string(),
        (None, _) => "–".to_string(),
    }
}

/// A number as the tables show it: the shortest text that reads back to `x`, in scientific
/// notation below 1e-3 and from 1e5 on.
pub fn number(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// `x` rounded to `digits` significant digits, as [`number`] shows it.
pub fn rounded(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return number(x);
    }
    let text = format!("{:.*e}", (digits - 1).max(0) as usize, x);
    number(text.parse().unwrap_or(x))
}

/// A start or default value as the tables show it (an enumeration by item name too).
pub fn value_text(v: &Variable, x: f64) -> String {
    match v.ty {
        Type::Real => number(x),
        Type::Integer => format!("{}", x as i64),
        Type::Boolean => (x != 0.0).to_string(),
        Type::Enumeration(name) => {
            let item = variables::ENUMERATIONS
                .iter()
                .find(|e| e.name == name)
                .and_then(|e| e.items.iter().find(|(_, value, _)| f64::from(*value) == x));
            match item {
                Some((item, value, _)) => format!("{item} ({value})"),
                None => format!("{}", x as i64),
            }
        }
    }
}

/// The values of `kind`'s calculated parameters at the default parameters, as the FMU serves
/// them after initialization.
pub fn calculated_values(kind: ModelKind) -> Vec<(&'static Variable, f64)> {
    let vars: Vec<&'static Variable> = variables::variables(kind)
        .filter(|v| v.causality == Causality::CalculatedParameter)
        .collect();
    let mut values = vec![f64::NAN; vars.len()];
    if let Ok(mut core) = Engine::new(kind) {
        // A default model always builds; if it did not, the table shows NaN.
        let _ = core.get(vars.iter().map(|v| Ok(*v)), |k, x| values[k] = x);
    }
    vars.into_iter().zip(values).collect()
}

const STYLE: &str = "body { font-family: sans-serif; margin: 2em auto; max-width: 72em; padding: 0 1em; \
  line-height: 1.45; color: #222; }\n\
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }\n\
nav a { margin-right: 0.8em; }\n\
table { border-collapse: collapse; margin: 0.5em 0; }\n\
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }\n\
th { background: #eee; }\n\
td.num { text-align: right; font-family: monospace; white-space: nowrap; }\n\
figure { margin: 1em 0; }\n\
figure.eq { border-left: 3px solid #9cf; padding-left: 1em; }\n\
figure.eq figcaption { color: #555; font-size: 0.95em; }\n\
math { font-size: 1.2em; }\n\
img.icon { width: 128px; height: 128px; border: 1px solid #ddd; }\n\
svg { max-width: 100%; height: auto; }\n";

fn table_head(h: &mut String, columns: &[&str]) {
    *h += "<table>\n<thead><tr>";
    for c in columns {
        *h += &format!("<th>{}</th>", escape_html(c));
    }
    *h += "</tr></thead>\n<tbody>\n";
}

fn row(h: &mut String, cells: &[(String, bool)]) {
    *h += "<tr>";
    for (text, num) in cells {
        if *num {
            *h += &format!("<td class=\"num\">{text}</td>");
        } else {
            *h += &format!("<td>{text}</td>");
        }
    }
    *h += "</tr>\n";
}

fn code(s: &str) -> String {
    format!("<code>{}</code>", escape_html(s))
}

fn range_text(v: &Variable) -> String {
    let bound = |b: Option<f64>| b.map(|x| value_text(v, x));
    match (bound(v.min), bound(v.max)) {
        (Some(lo), Some(hi)) => format!("{lo} … {hi}"),
        (Some(lo), None) => format!("≥ {lo}"),
        (None, Some(hi)) => format!("≤ {hi}"),
        (None, None) => String::new(),
    }
}

/// The figure of the shipped experiments' plotted outputs, one panel per output and one line
/// per experiment.
pub fn figure(kind: ModelKind, runs: &[Run]) -> Figure {
    let entry = content::entry(kind);
    let panels = entry
        .plotted
        .iter()
        .filter_map(|name| {
            let (_, label, factor) = entry.outputs.iter().find(|(n, _, _)| n == name)?;
            let series = entry
                .experiments
                .iter()
                .zip(runs)
                .filter_map(|(exp, run)| {
                    let (_, col) = run.columns.iter().find(|(n, _)| n == name)?;
                    Some(Series::new(
                        exp.name,
                        run.time.clone(),
                        col.iter().map(|x| x * factor).collect(),
                    ))
                })
                .collect();
            Some(Panel {
                y_label: format!("{name}: {label}"),
                series,
            })
        })
        .collect();
    Figure {
        title: format!(
            "{}: the shipped experiments (the first is the default experiment)",
            kind.identifier()
        ),
        x_label: "time [s]".to_string(),
        panels,
    }
}

fn purpose(h: &mut String, entry: &Entry) {
    *h += "<h2 id=\"purpose\">What it is</h2>\n";
    for p in entry.purpose {
        *h += &format!("<p>{}</p>\n", escape_html(p));
    }
}

fn equations(h: &mut String, entry: &Entry) {
    *h += "<h2 id=\"equations\">Equations</h2>\n";
    for eq in entry.equations {
        *h += &format!(
            "<figure class=\"eq\"><figcaption>{}</figcaption>\n{}\n</figure>\n",
            escape_html(eq.caption),
            eq.mathml
        );
    }
}

/// One row of a variables table: the variable, or for RPController's matrices and state one
/// row for the whole matrix.
pub struct Listed {
    /// The name shown: the variable's, or `controller.A[1..n,1..n]`.
    pub name: String,
    /// The description shown.
    pub description: String,
    /// The variable (a matrix's first element).
    pub var: &'static Variable,
    /// The default shown (parameters): the start value, or the matrix's size.
    pub default: String,
}

/// The rows of `kind`'s variables tables, in value-reference order: every variable, but
/// RPController's matrix and state elements as one row each matrix (their values are the
/// design's, listed in its file and the model description).
pub fn listed(kind: ModelKind) -> Vec<Listed> {
    use rp_fmu::variables::Slot;
    let mut out: Vec<Listed> = Vec::new();
    for v in variables::variables(kind) {
        let matrix = match v.slot {
            Slot::ControllerA(k) => Some(("controller.A", "state matrix A", k)),
            Slot::ControllerB(k) => Some(("controller.B", "input matrix B", k)),
            Slot::ControllerC(k) => Some(("controller.C", "output matrix C", k)),
            Slot::ControllerState(k) => Some(("controller.x", "state x", k)),
            _ => None,
        };
        match matrix {
            Some((_, _, k)) if k > 0 => {}
            Some((name, what, _)) => {
                let d = rp_fmu::variables::controller::design();
                let (n, ny, nu) = (d.n(), d.inputs.len(), d.outputs.len());
                let (rows, cols) = match name {
                    "controller.A" => (n, n),
                    "controller.B" => (n, ny),
                    "controller.C" => (nu, n),
                    _ => (n, 1),
                };
                let shown = if cols == 1 && name == "controller.x" {
                    format!("{name}[1..{rows}]")
                } else {
                    format!("{name}[1..{rows},1..{cols}]")
                };
                out.push(Listed {
                    name: shown,
                    description: format!(
                        "The controller's {what} ({rows} x {cols}{}): x[k+1] = A x[k] + B y[k], u[k] = C x[k]",
                        if name == "controller.x" { ", discrete" } else { ", from the design" }
                    ),
                    var: v,
                    default: format!("{rows} x {cols} from the design"),
                });
            }
            None => out.push(Listed {
                name: v.name.clone(),
                description: v.description.clone(),
                var: v,
                default: v.start().map(|x| value_text(v, x)).unwrap_or_default(),
            }),
        }
    }
    out
}

fn parameters(h: &mut String, kind: ModelKind) {
    *h += "<h2 id=\"parameters\">Parameters</h2>\n";
    table_head(
        h,
        &[
            "name",
            "description",
            "default",
            "unit",
            "range",
            "variability",
            "source",
        ],
    );
    for l in listed(kind)
        .into_iter()
        .filter(|l| l.var.causality == Causality::Parameter)
    {
        let v = l.var;
        row(
            h,
            &[
                (code(&l.name), false),
                (escape_html(&l.description), false),
                (escape_html(&l.default), true),
                (escape_html(&unit_text(v)), false),
                (escape_html(&range_text(v)), false),
                (xml::variability_name(v.variability).into(), false),
                (
                    escape_html(variables::parameter_source(v.slot).unwrap_or("")),
                    false,
                ),
            ],
        );
    }
    *h += "</tbody>\n</table>\n";
    let calculated = calculated_values(kind);
    if !calculated.is_empty() {
        *h += "<h3 id=\"calculated\">Calculated parameters (values at the defaults)</h3>\n";
        table_head(h, &["name", "description", "value", "unit"]);
        for (v, x) in calculated {
            let value = if x.is_finite() {
                rounded(x, 6)
            } else {
                "–".into()
            };
            row(
                h,
                &[
                    (code(&v.name), false),
                    (escape_html(&v.description), false),
                    (value, true),
                    (escape_html(&unit_text(v)), false),
                ],
            );
        }
        *h += "</tbody>\n</table>\n";
    }
}

fn interface(h: &mut String, kind: ModelKind, standard: Standard) {
    *h += "<h2 id=\"variables\">Inputs and outputs</h2>\n";
    table_head(h, &["name", "causality", "unit", "description"]);
    for v in variables::variables(kind)
        .filter(|v| matches!(v.causality, Causality::Input | Causality::Output))
    {
        row(
            h,
            &[
                (code(&v.name), false),
                (xml::causality_name(v.causality).into(), false),
                (escape_html(&unit_text(v)), false),
                (escape_html(&v.description), false),
            ],
        );
    }
    *h += "</tbody>\n</table>\n";
    *h += "<p>Inputs start at 0 and hold over a communication step. ";
    let declared = |v: &Variable| standard == Standard::Fmi3 || fmi2::declares(v);
    if kind.is_controller() {
        *h += "The outputs change at the samples only (variability discrete).</p>\n";
        *h += &format!(
            "<h3 id=\"states\">{}</h3>\n",
            if standard == Standard::Fmi3 {
                "Time, sample time and state"
            } else {
                "Sample time and state"
            }
        );
    } else if standard == Standard::Fmi3 {
        *h += "The time and the model-exchange states and derivatives are listed below.</p>\n";
        *h += "<h3 id=\"states\">Time, states and derivatives</h3>\n";
    } else {
        *h += "The model-exchange states and derivatives are listed below; FMI 2.0 declares \
               no independent variable (the time is implicit).</p>\n";
        *h += "<h3 id=\"states\">States and derivatives</h3>\n";
    }
    table_head(h, &["name", "causality", "unit", "description"]);
    for l in listed(kind).into_iter().filter(|l| {
        matches!(l.var.causality, Causality::Local | Causality::Independent) && declared(l.var)
    }) {
        row(
            h,
            &[
                (code(&l.name), false),
                (xml::causality_name(l.var.causality).into(), false),
                (escape_html(&unit_text(l.var)), false),
                (escape_html(&l.description), false),
            ],
        );
    }
    *h += "</tbody>\n</table>\n";
    for en in xml::enumerations_used(kind) {
        *h += &format!(
            "<h3 id=\"enum-{0}\">Enumeration {0}</h3>\n",
            escape_html(en.name)
        );
        if standard == Standard::Fmi2 {
            *h += "<p>Declared Integer in FMI 2.0 (with this range), so that masters that drop \
                   FMI 2.0 Enumeration variables set it too; set it by value.</p>\n";
        }
        table_head(h, &["value", "name", "description"]);
        for (name, value, text) in en.items {
            row(
                h,
                &[
                    (value.to_string(), true),
                    (escape_html(name), false),
                    (escape_html(text), false),
                ],
            );
        }
        *h += "</tbody>\n</table>\n";
    }
}

fn experiments(h: &mut String, kind: ModelKind, runs: &[Run]) {
    let entry = content::entry(kind);
    *h += "<h2 id=\"experiments\">Default experiment and reference results</h2>\n";
    *h += &format!(
        "<p>The default experiment runs from {} s to {} s with a communication step of {} s \
         {}, every parameter at its default. The experiments below are shipped \
         in this FMU under the layered standard FMI-LS-REF (<a href=\"../{}/{}\">manifest</a>): \
         a parameter set (SSP <code>.ssv</code>), the settings (<code>.opt</code>, the FMI \
         cross-check's form: {} s to {} s, step {} s) and the result (<code>_ref.csv</code>) \
         each. The figure plots those results.</p>\n",
        number(DEFAULT_START),
        number(DEFAULT_STOP),
        number(rp_fmu::fmu::default_step(kind)),
        rp_fmu::fmu::default_tolerance(kind).map_or(
            "(no tolerance: the controller is exact arithmetic)".into(),
            |t| { format!("and tolerance {}", number(t)) }
        ),
        related::DIR,
        related::MANIFEST,
        number(content::EXPERIMENT_START),
        number(content::EXPERIMENT_STOP),
        number(content::EXPERIMENT_STEP),
    );
    *h += "<figure id=\"plot\">\n";
    *h += &figure(kind, runs).to_svg();
    *h += "\n</figure>\n";
    let mut columns = vec!["experiment".to_string(), "files".to_string()];
    for name in entry.plotted {
        columns.push(format!("{name}: final / peak |x|"));
    }
    let columns: Vec<&str> = columns.iter().map(String::as_str).collect();
    table_head(h, &columns);
    for (exp, run) in entry.experiments.iter().zip(runs) {
        let link = |file: String| {
            format!(
                "<a href=\"../{}/{file}\">{}</a>",
                related::DIR,
                escape_html(&file)
            )
        };
        let mut cells = vec![
            (
                format!("{}: {}", code(exp.name), escape_html(exp.description)),
                false,
            ),
            (
                format!(
                    "{} {} {}",
                    link(format!("{}.ssv", exp.name)),
                    link(format!("{}.opt", exp.name)),
                    link(format!("{}_ref.csv", exp.name))
                ),
                false,
            ),
        ];
        for name in entry.plotted {
            let Some((_, label, factor)) = entry.outputs.iter().find(|(n, _, _)| n == name) else {
                continue;
            };
            let Some((_, col)) = run.columns.iter().find(|(n, _)| n == name) else {
                continue;
            };
            let unit = label
                .rsplit_once('[')
                .map(|(_, u)| u.trim_end_matches(']'))
                .unwrap_or("");
            let last = col.last().copied().unwrap_or(0.0) * factor;
            let peak = col.iter().fold(0.0f64, |m, x| m.max(x.abs())) * factor;
            cells.push((format!("{last:.4} / {peak:.4} {}", escape_html(unit)), true));
        }
        row(h, &cells);
    }
    *h += "</tbody>\n</table>\n";
}

fn terminals_section(h: &mut String, kind: ModelKind) {
    let entry = content::entry(kind);
    *h += "<h2 id=\"terminals\">Terminals and icon</h2>\n";
    *h += &format!(
        "<p><img class=\"icon\" src=\"../{0}/icon.svg\" alt=\"icon of {1}\"> \
         The FMI 3.0 terminals (<a href=\"../{0}/terminalsAndIcons.xml\">terminalsAndIcons.xml</a>) \
         group the variables a tool connects as one port; the icon is \
         <a href=\"../{0}/icon.svg\">icon.svg</a> and <a href=\"../{0}/icon.png\">icon.png</a>.</p>\n",
        terminals::DIR,
        escape_html(kind.identifier())
    );
    table_head(
        h,
        &[
            "terminal",
            "kind",
            "matching",
            "members (member = variable, kind)",
            "description",
        ],
    );
    for t in entry.terminals {
        let members: Vec<String> = t
            .members
            .iter()
            .map(|(m, v, k)| format!("{} = {}, {}", escape_html(m), code(v), escape_html(k)))
            .collect();
        row(
            h,
            &[
                (code(t.name), false),
                (code(t.kind), false),
                (escape_html(t.matching), false),
                (members.join("<br>"), false),
                (escape_html(t.description), false),
            ],
        );
    }
    *h += "</tbody>\n</table>\n";
}

/// `documentation/index.html` of `kind` for `standard`, whose GUID or instantiation token is
/// `token`, with the shipped experiments' `runs` (from [`related::runs`]).
pub fn page(kind: ModelKind, standard: Standard, token: &str, runs: &[Run]) -> String {
    let entry = content::entry(kind);
    let e = escape_html;
    let id = kind.identifier();
    let (standard_name, identity) = match standard {
        Standard::Fmi2 => ("FMI 2.0", "GUID"),
        Standard::Fmi3 => ("FMI 3.0", "instantiation token"),
    };
    let mut h = String::new();
    h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += &format!("<title>{} — FMU documentation</title>\n", e(id));
    h += &format!("<style>\n{STYLE}</style>\n</head>\n<body>\n");
    h += &format!(
        "<h1>{}</h1>\n<p><strong>{}</strong></p>\n",
        e(id),
        e(kind.description())
    );
    h += &format!(
        "<p>{standard_name} co-simulation and model exchange, version {}, {identity} \
         <code>{}</code>.</p>\n",
        e(rp_fmu::fmi2::description::VERSION),
        e(token)
    );
    h += "<nav><a href=\"#purpose\">What it is</a><a href=\"#schematic\">Schematic</a>\
          <a href=\"#equations\">Equations</a><a href=\"#parameters\">Parameters</a>\
          <a href=\"#variables\">Inputs and outputs</a><a href=\"#experiments\">Experiments</a>";
    if standard == Standard::Fmi3 {
        h += "<a href=\"#terminals\">Terminals</a>";
    }
    h += "<a href=\"#files\">Files</a></nav>\n";
    purpose(&mut h, entry);
    h += "<h2 id=\"schematic\">Schematic</h2>\n<figure>\n";
    h += &schematic::svg(entry.parts, &format!("schematic of {id}"));
    h += "\n<figcaption>The parts of the model and the variables at its ports.</figcaption>\n</figure>\n";
    equations(&mut h, entry);
    parameters(&mut h, kind);
    interface(&mut h, kind, standard);
    experiments(&mut h, kind, runs);
    if standard == Standard::Fmi3 {
        terminals_section(&mut h, kind);
    }
    h += "<h2 id=\"files\">Files in this FMU</h2>\n<ul>\n";
    h += "<li><a href=\"../modelDescription.xml\">modelDescription.xml</a>: the interface</li>\n";
    h += &format!(
        "<li><a href=\"../{}/{}\">{}/{}</a>: the related files (FMI-LS-REF), described in \
         <a href=\"fmi-ls-ref.txt\">fmi-ls-ref.txt</a></li>\n",
        related::DIR,
        related::MANIFEST,
        related::DIR,
        related::MANIFEST
    );
    if standard == Standard::Fmi3 {
        h += &format!(
            "<li><a href=\"../{0}/terminalsAndIcons.xml\">{0}/terminalsAndIcons.xml</a>: terminals and icon</li>\n",
            terminals::DIR
        );
    }
    h += "</ul>\n</body>\n</html>\n";
    h
}

/// `documentation/fmi-ls-ref.txt`: what the related files are, as FMI-LS-REF recommends.
pub fn ls_ref_text(kind: ModelKind) -> String {
    let entry = content::entry(kind);
    let mut s = format!(
        "{} ships its experiments under extra/{}/ (manifest: {}).\n\n\
         Each experiment is a parameter set (<name>.ssv, SSP 1.0), its settings (<name>.opt, the\n\
         FMI cross-check's form: start {} s, stop {} s, communication step {} s, tolerance {})\n\
         and its reference result (<name>_ref.csv: time and the outputs {}).\n\
         Nothing is set between steps. A replay agrees with the result to the FMU's tolerance.\n\n",
        kind.identifier(),
        related::DIR.trim_start_matches("extra/"),
        related::MANIFEST,
        number(content::EXPERIMENT_START),
        number(content::EXPERIMENT_STOP),
        number(content::EXPERIMENT_STEP),
        number(DEFAULT_TOLERANCE),
        entry
            .outputs
            .iter()
            .map(|(n, _, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    );
    for (i, exp) in entry.experiments.iter().enumerate() {
        let default = if i == 0 {
            " (the default experiment)"
        } else {
            ""
        };
        s += &format!("- {}{default}: {}\n", exp.name, exp.description);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_a_user_writes_them() {
        assert_eq!(number(1e-6), "1e-6");
        assert_eq!(number(0.67e-4), "6.7e-5");
        assert_eq!(number(25.24e9), "2.524e10");
        assert_eq!(number(0.0035), "0.0035");
        assert_eq!(number(30.0), "30");
        assert_eq!(number(0.0), "0");
        assert_eq!(rounded(18.599_543_2, 6), "18.5995");
        assert_eq!(rounded(0.019_025_956, 3), "0.019");
        assert_eq!(rounded(-0.0015, 6), "-0.0015");
    }
}
