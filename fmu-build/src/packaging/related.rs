//! The related files an FMU ships under the layered standard FMI-LS-REF
//! (`extra/org.fmi-standard.fmi-ls-ref/`): each experiment of [`content::Entry::experiments`]
//! as a parameter set (SSP's `.ssv`), its settings (the FMI cross-check's `.opt`) and its
//! reference result (`_ref.csv`), listed with their roles in `fmi-ls-manifest.xml`.
//!
//! The results are simulated here, in process, through the same [`Engine`] every FMU instance
//! runs (parameters set before initialization, communication points `start + k step`, nothing
//! set between steps, as FMPy's `simulate_fmu` does), so a replay through the packaged FMU
//! reproduces them to its tolerance.

use super::content::{self, Experiment, EXPERIMENT_START, EXPERIMENT_STEP, EXPERIMENT_STOP};
use super::xml::real;
use anyhow::{anyhow, Result};
use rp_fmu::fmu::{Engine, Phase, DEFAULT_TOLERANCE};
use rp_fmu::variables::{self, ModelKind, Variable};

/// The folder of the layered standard in the archive.
pub const DIR: &str = "extra/org.fmi-standard.fmi-ls-ref";

/// The manifest's name in [`DIR`].
pub const MANIFEST: &str = "fmi-ls-manifest.xml";

/// The version of FMI-LS-REF the manifest follows.
pub const LS_VERSION: &str = "1.0.0-alpha.1";

/// The description the standard fixes for its manifest.
pub const LS_DESCRIPTION: &str =
    "Layered Standard providing information on related files included in an FMU.";

/// One simulated experiment: the time grid and a column per output of the entry.
#[derive(Clone, Debug)]
pub struct Run {
    /// Communication points [s].
    pub time: Vec<f64>,
    /// Output name and its values at [`Run::time`], in the entry's order.
    pub columns: Vec<(&'static str, Vec<f64>)>,
}

fn variable(kind: ModelKind, name: &str) -> Result<&'static Variable> {
    variables::variables(kind)
        .find(|v| v.name == name)
        .ok_or_else(|| anyhow!("{}: no variable {name}", kind.identifier()))
}

/// Simulates `exp` on `kind` from [`EXPERIMENT_START`] to [`EXPERIMENT_STOP`] with
/// communication step [`EXPERIMENT_STEP`] and the default tolerance.
pub fn simulate(kind: ModelKind, exp: &Experiment) -> Result<Run> {
    let fail = |e: rp_fmu::fmu::Fail| anyhow!("{} {}: {}", kind.identifier(), exp.name, e.message);
    let entry = content::entry(kind);
    let outputs: Vec<&'static Variable> = entry
        .outputs
        .iter()
        .map(|(name, _, _)| variable(kind, name))
        .collect::<Result<_>>()?;
    let mut core = Engine::new(kind).map_err(|e| anyhow!(e))?;
    let set: Vec<(&'static Variable, f64)> = exp
        .set
        .iter()
        .map(|(name, value)| Ok((variable(kind, name)?, *value)))
        .collect::<Result<_>>()?;
    core.set(set.into_iter().map(Ok), Phase::Configuring)
        .map_err(fail)?;
    core.setup_experiment(
        Some(DEFAULT_TOLERANCE),
        EXPERIMENT_START,
        Some(EXPERIMENT_STOP),
    )
    .map_err(fail)?;
    core.finish_initialization().map_err(fail)?;
    let n = ((EXPERIMENT_STOP - EXPERIMENT_START) / EXPERIMENT_STEP).round() as usize;
    let mut run = Run {
        time: Vec::with_capacity(n + 1),
        columns: outputs
            .iter()
            .map(|v| (v.name.as_str(), Vec::with_capacity(n + 1)))
            .collect(),
    };
    let record = |core: &mut Engine, t: f64, run: &mut Run| -> Result<()> {
        run.time.push(t);
        let mut values = vec![0.0; outputs.len()];
        core.get(outputs.iter().map(|v| Ok(*v)), |k, x| values[k] = x)
            .map_err(fail)?;
        for ((_, col), x) in run.columns.iter_mut().zip(values) {
            col.push(x);
        }
        Ok(())
    };
    record(&mut core, EXPERIMENT_START, &mut run)?;
    for k in 0..n {
        let t = EXPERIMENT_START + k as f64 * EXPERIMENT_STEP;
        let next = EXPERIMENT_START + (k + 1) as f64 * EXPERIMENT_STEP;
        let t_end = core.check_step(t, next - t).map_err(fail)?;
        core.advance(t_end, false, false).map_err(fail)?;
        record(&mut core, next, &mut run)?;
    }
    Ok(run)
}

/// Every experiment of `kind`, simulated, in the entry's order.
pub fn runs(kind: ModelKind) -> Result<Vec<Run>> {
    content::entry(kind)
        .experiments
        .iter()
        .map(|e| simulate(kind, e))
        .collect()
}

/// The result as CSV: a header `time,<output>,...` and a row per communication point, each
/// number the shortest text that reads back to the same double.
pub fn csv(run: &Run) -> String {
    let mut s = String::from("time");
    for (name, _) in &run.columns {
        s.push(',');
        s.push_str(name);
    }
    s.push('\n');
    for (i, t) in run.time.iter().enumerate() {
        s.push_str(&real(*t));
        for (_, col) in &run.columns {
            s.push(',');
            s.push_str(&real(col[i]));
        }
        s.push('\n');
    }
    s
}

fn escape(s: &str) -> String {
    super::markup::escape_html(s)
}

/// The parameter set of `exp` as an SSP 1.0 parameter set (`.ssv`).
pub fn ssv(exp: &Experiment) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s += &format!(
        "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         version=\"1.0\" name=\"{}\" description=\"{}\">\n  <ssv:Parameters>\n",
        escape(exp.name),
        escape(exp.description)
    );
    for (name, value) in exp.set {
        s += &format!(
            "    <ssv:Parameter name=\"{}\">\n      <ssv:Real value=\"{}\"/>\n    </ssv:Parameter>\n",
            escape(name),
            real(*value)
        );
    }
    s += "  </ssv:Parameters>\n</ssv:ParameterSet>\n";
    s
}

/// The settings of every experiment, in the FMI cross-check's `.opt` form.
pub fn opt() -> String {
    format!(
        "StartTime, {}\nStopTime, {}\nStepSize, {}\nRelTol, {}\nOutputIntervalLength, {}\n",
        real(EXPERIMENT_START),
        real(EXPERIMENT_STOP),
        real(EXPERIMENT_STEP),
        real(DEFAULT_TOLERANCE),
        real(EXPERIMENT_STEP)
    )
}

/// One related file: its path in the archive, MIME type, role, description and labels.
pub struct Related {
    /// Path relative to [`DIR`].
    pub source: String,
    /// MIME type.
    pub mime: &'static str,
    /// FMI-LS-REF role.
    pub role: &'static str,
    /// What it is.
    pub description: String,
    /// Label names (the experiment it belongs to).
    pub labels: Vec<String>,
}

/// The related files of `kind`, as the manifest lists them.
pub fn related(kind: ModelKind) -> Vec<Related> {
    let mut out = Vec::new();
    for (i, exp) in content::entry(kind).experiments.iter().enumerate() {
        let mut labels = vec![format!("experiment:{}", exp.name)];
        if i == 0 {
            labels.push("default-experiment".to_string());
        }
        out.push(Related {
            source: format!("{}.ssv", exp.name),
            mime: "application/x-ssp-parameter-set",
            role: "parameter",
            description: format!("Parameter set: {}", exp.description),
            labels: labels.clone(),
        });
        out.push(Related {
            source: format!("{}.opt", exp.name),
            mime: "text/plain",
            role: "experiment/validation",
            description: format!(
                "Experiment settings (FMI cross-check .opt): {}",
                exp.description
            ),
            labels: labels.clone(),
        });
        out.push(Related {
            source: format!("{}_ref.csv", exp.name),
            mime: "text/csv",
            role: "result",
            description: format!("Reference result: {}", exp.description),
            labels,
        });
    }
    out.push(Related {
        source: "../../documentation/index.html".to_string(),
        mime: "text/html",
        role: "document",
        description: "The model, its equations, parameters and shipped experiments".to_string(),
        labels: Vec::new(),
    });
    out
}

/// `fmi-ls-manifest.xml` of `kind`.
pub fn manifest(kind: ModelKind) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s += &format!(
        "<fmiReferences xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\" \
         fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\" fmi-ls:fmi-ls-version=\"{LS_VERSION}\" \
         fmi-ls:fmi-ls-description=\"{LS_DESCRIPTION}\">\n"
    );
    for r in related(kind) {
        let attrs = format!(
            "type=\"{}\" source=\"{}\" role=\"{}\" description=\"{}\"",
            r.mime,
            escape(&r.source),
            r.role,
            escape(&r.description)
        );
        if r.labels.is_empty() {
            s += &format!("  <Related {attrs}/>\n");
        } else {
            s += &format!("  <Related {attrs}>\n");
            for l in &r.labels {
                s += &format!("    <Label name=\"{}\"/>\n", escape(l));
            }
            s += "  </Related>\n";
        }
    }
    s += "</fmiReferences>\n";
    s
}

/// Every file under [`DIR`] for `kind` (the manifest first), from its simulated `runs`: path
/// in the archive and text.
pub fn files(kind: ModelKind, runs: &[Run]) -> Vec<(String, String)> {
    let mut out = vec![(format!("{DIR}/{MANIFEST}"), manifest(kind))];
    for (exp, run) in content::entry(kind).experiments.iter().zip(runs) {
        out.push((format!("{DIR}/{}.ssv", exp.name), ssv(exp)));
        out.push((format!("{DIR}/{}.opt", exp.name), opt()));
        out.push((format!("{DIR}/{}_ref.csv", exp.name), csv(run)));
    }
    out
}
