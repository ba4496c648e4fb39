//! The FMI cross-check submission of the three models: the tree
//! `fmus/<FMI version>/cs/linux64/<Tool>/<version>/<Model>/` of the FMI Cross-Check rules
//! (version 4.1, section 9.1.4), with per model
//!
//! - `<Model>.fmu`, a copy of the built FMU;
//! - `<Model>_in.csv`, a signal for every input of the model (piecewise linear, so that any
//!   importer that interpolates linearly, as the rules ask, sees the same values);
//! - `<Model>_ref.csv`, the reference result: a quoted header with `time` first and names as
//!   in the model description, at most ten variables, and an output interval chosen so that the
//!   file stays under 1 MB;
//! - `<Model>_ref.opt`: `StartTime`, `StopTime`, `StepSize` (the communication step),
//!   `RelTol` and the optional `OutputIntervalLength`;
//! - `README.md`.
//!
//! The FMI version folder is the FMU's own: `2.0`, or `3.0` for an FMI 3.0 FMU, which the rules
//! (written for 1.0 and 2.0) do not name yet and the cross-check repository fills the way the
//! Reference FMUs' test script does: `fmus/3.0/cs/linux64/...`, the platform folder the rules'
//! `linux64` (FMPy's `platform`), not FMI 3.0's `x86_64-linux`. The rules want names "exactly
//! as defined in the modelDescription.xml" and one number per cell, so an FMI 3.0 reference
//! leaves out the elements of arrays (`arm.w_mode[1]` is a variable of the FMI 2.0 FlexibleArm
//! only; in FMI 3.0 it is an element of the array `arm.w_mode`).
//!
//! The reference comes from fmu-build's own importer through the C ABI, with the calls FMPy
//! 0.3.32's `simulate_fmu` makes (fmpy/simulation.py, `simulateCS` and `Input.apply`): inputs
//! set from the `_in.csv` signals in initialization mode and at every communication point
//! before the step (so an output with direct feedthrough is recorded with the input of the
//! step that led to it), communication points `start + k * step` and each step size their
//! difference. Every set restarts the FMU's integrator (see the README's DoStep paragraph), so
//! the two importers integrate the same steps and FMPy reproduces `_ref.csv` to the rounding
//! of its interpolated inputs.

use anyhow::{ensure, Context, Result};
use fmu_host::importer::{self, grid, number, Fmu, ModelDescription, Recorder, Table};
use fmu_host::Standard;
use rp_fmu::variables::ModelKind;
use std::path::{Path, PathBuf};

/// The tool name in the tree.
pub const TOOL: &str = "rp-fmu";
/// The tool version in the tree: the version of the rp-fmu crate.
pub const VERSION: &str = rp_fmu::fmi2::description::VERSION;
/// The largest CSV file the rules allow [bytes] (FMPy's checker refuses anything larger).
pub const MAX_CSV_BYTES: usize = 1_000_000;

/// Options of [`write_tree`].
#[derive(Clone, Debug)]
pub struct CrossCheckOptions {
    /// Start time [s].
    pub start: f64,
    /// Stop time [s].
    pub stop: f64,
    /// Communication step [s].
    pub step: f64,
    /// Relative tolerance of the FMUs' integrator.
    pub tolerance: f64,
}

impl Default for CrossCheckOptions {
    fn default() -> Self {
        CrossCheckOptions {
            start: 0.0,
            stop: 1.0,
            step: 1e-4,
            tolerance: 1e-6,
        }
    }
}

/// A piecewise linear signal: breakpoints (time, value), times non-decreasing.
pub type Signal = Vec<(f64, f64)>;

/// The input signal of `input` of `kind` over [`start`, `stop`]: the drives' arm force steps
/// to -1 N at mid-run (over 1 ms), the lone arm's base accelerates and brakes, everything else
/// (the phase voltages, which the default direct supply ignores, and the system's external
/// force) is zero.
pub fn input_signal(kind: ModelKind, input: &str, start: f64, stop: f64) -> Signal {
    let span = stop - start;
    let at = |frac: f64| start + frac * span;
    match (kind, input) {
        (ModelKind::RpDrive | ModelKind::RpAxes, "slider.F_arm") => vec![
            (start, 0.0),
            (at(0.5), 0.0),
            (at(0.5) + 1e-3 * span, -1.0),
            (stop, -1.0),
        ],
        (ModelKind::FlexibleArm, "base.a") => vec![
            (start, 0.0),
            (at(0.02), 1.0),
            (at(0.10), 1.0),
            (at(0.12), 0.0),
            (at(0.30), 0.0),
            (at(0.32), -1.0),
            (at(0.40), -1.0),
            (at(0.42), 0.0),
            (stop, 0.0),
        ],
        _ => vec![(start, 0.0), (stop, 0.0)],
    }
}

/// The value of `s` at `t` by linear interpolation, held constant outside its span.
pub fn interpolate(s: &[(f64, f64)], t: f64) -> f64 {
    match s {
        [] => 0.0,
        [(_, v)] => *v,
        _ => {
            if t <= s[0].0 {
                return s[0].1;
            }
            for w in s.windows(2) {
                let ((t0, v0), (t1, v1)) = (w[0], w[1]);
                if t <= t1 {
                    return if t1 > t0 {
                        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
                    } else {
                        v1
                    };
                }
            }
            s[s.len() - 1].1
        }
    }
}

/// The variables of `kind` in `_ref.csv` (at most ten, the rules recommend).
pub fn reference_variables(kind: ModelKind) -> &'static [&'static str] {
    match kind {
        // The outputs of the design the process runs.
        ModelKind::RpController => {
            static OUTPUTS: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
            OUTPUTS.get_or_init(|| {
                rp_fmu::variables::controller::design()
                    .outputs
                    .iter()
                    .map(|o| &*Box::leak(o.name.clone().into_boxed_str()))
                    .collect()
            })
        }
        ModelKind::RpDrive => &[
            "motor.speed",
            "motor.theta",
            "motor.i_a",
            "motor.torque",
            "slider.x",
            "slider.v",
            "slider.a",
        ],
        ModelKind::FlexibleArm => &[
            "arm.w_tip",
            "arm.w_mode[1]",
            "arm.w_mode[2]",
            "arm.w_mode[3]",
            "arm.F_base",
        ],
        ModelKind::RpSystem => &[
            "motor.speed",
            "motor.i_a",
            "motor.torque",
            "slider.x",
            "slider.v",
            "slider.a",
            "arm.w_tip",
            "arm.F_base",
        ],
        ModelKind::RpRobot => &[
            "motor.speed",
            "slider.x",
            "slider.v",
            "rot.phi",
            "rot.omega",
            "rot.motor.i_a",
            "arm.w_tip",
            "arm.M_base",
            "tip.x",
            "tip.y",
        ],
        ModelKind::RpAxes => &[
            "motor.speed",
            "slider.x",
            "slider.a",
            "rot.phi",
            "rot.omega",
            "rot.alpha",
            "slider.a_x",
            "slider.a_y",
        ],
    }
}

/// The variables of `kind` in the `_ref.csv` of the FMU described by `md`: those of
/// [`reference_variables`] that it declares as they are named (not array elements).
pub fn reference_outputs(md: &ModelDescription, kind: ModelKind) -> Vec<String> {
    reference_variables(kind)
        .iter()
        .filter(|n| md.variable(n).is_some_and(|v| v.element.is_none()))
        .map(|s| s.to_string())
        .collect()
}

/// The input table of a model: the union of the breakpoints of its signals, each column
/// evaluated there (exact for piecewise linear signals).
pub fn input_table(names: &[String], signals: &[Signal]) -> Table {
    let mut times: Vec<f64> = signals.iter().flatten().map(|(t, _)| *t).collect();
    times.sort_by(f64::total_cmp);
    times.dedup();
    let mut table = Table::new(names.to_vec());
    for t in times {
        let row: Vec<f64> = signals.iter().map(|s| interpolate(s, t)).collect();
        table.push(t, &row);
    }
    table
}

/// Simulates the FMU at `path` from `opts.start` to `opts.stop` with communication step
/// `opts.step`, setting `inputs` (name, signal) before every step, and records `outputs` at
/// the start and after every step.
pub fn simulate_with_inputs(
    path: &Path,
    opts: &CrossCheckOptions,
    inputs: &[(String, Signal)],
    outputs: &[String],
) -> Result<Table> {
    let fmu = Fmu::load(path)?;
    let md = fmu.model();
    let steps = grid(opts.start, opts.stop, opts.step)?;
    let recorder = Recorder::new(md, outputs)?;
    let mut vrs = Vec::new();
    for (name, _) in inputs {
        let v = md.require(name)?;
        ensure!(
            v.causality == "input" && v.ty == importer::VarType::Real && v.element.is_none(),
            "{name} is not a scalar Real input"
        );
        vrs.push(v.vr);
    }
    let values = |t: f64| -> Vec<f64> { inputs.iter().map(|(_, s)| interpolate(s, t)).collect() };
    let mut inst = fmu.instantiate(&md.model_identifier, false)?;
    inst.setup_experiment(Some(opts.tolerance), opts.start, Some(opts.stop))?;
    inst.enter_initialization_mode()?;
    inst.set_reals(&vrs, &values(opts.start))?;
    inst.exit_initialization_mode()?;
    let mut table = Table::new(outputs.to_vec());
    table.push(opts.start, &recorder.read(&mut inst)?);
    // FMPy's communication points: start + k * step, the last one the stop time; each step
    // the difference of two points, not `step` itself (they differ in the last bits).
    let point = |k: usize| {
        if k < steps.len() {
            opts.start + k as f64 * opts.step
        } else {
            opts.stop
        }
    };
    for k in 0..steps.len() {
        let (t, next) = (point(k), point(k + 1));
        inst.set_reals(&vrs, &values(t))
            .with_context(|| format!("inputs at t = {t}"))?;
        inst.do_step(t, next - t)
            .with_context(|| format!("communication step {k} at t = {t}"))?;
        table.push(next, &recorder.read(&mut inst)?);
    }
    inst.terminate()?;
    Ok(table)
}

/// Every `every`-th row of `table`, and its last row.
pub fn decimate(table: &Table, every: usize) -> Table {
    let every = every.max(1);
    let n = table.len();
    let mut out = Table::new(table.names.clone());
    for r in (0..n).filter(|r| r.is_multiple_of(every) || *r + 1 == n) {
        let row: Vec<f64> = table.columns.iter().map(|c| c[r]).collect();
        out.push(table.time[r], &row);
    }
    out
}

/// The smallest decimation (from 1, 2, 5, 10, 20, 50, ...) that divides the number of steps
/// and keeps the CSV of `table` under [`MAX_CSV_BYTES`], with that CSV.
pub fn fit_csv(table: &Table) -> Result<(usize, String)> {
    let steps = table.len().saturating_sub(1).max(1);
    let mut candidates = Vec::new();
    let mut decade = 1usize;
    while decade <= steps {
        for m in [1, 2, 5] {
            if decade * m <= steps {
                candidates.push(decade * m);
            }
        }
        decade *= 10;
    }
    for every in candidates {
        if !steps.is_multiple_of(every) {
            continue;
        }
        let csv = decimate(table, every).to_csv();
        if csv.len() < MAX_CSV_BYTES {
            return Ok((every, csv));
        }
    }
    anyhow::bail!("no output interval keeps the reference CSV under {MAX_CSV_BYTES} bytes")
}

/// The `_ref.opt` text.
pub fn ref_opt(opts: &CrossCheckOptions, output_interval: f64) -> String {
    format!(
        "StartTime, {}\nStopTime, {}\nStepSize, {}\nRelTol, {}\nOutputIntervalLength, {}\n",
        number(opts.start),
        number(opts.stop),
        number(opts.step),
        number(opts.tolerance),
        number(output_interval)
    )
}

/// What [`write_tree`] wrote for one model.
#[derive(Clone, Debug)]
pub struct ModelEntry {
    /// The model.
    pub kind: ModelKind,
    /// The standard of its FMU.
    pub standard: Standard,
    /// Its folder in the tree.
    pub dir: PathBuf,
    /// The files written, in the folder.
    pub files: Vec<PathBuf>,
    /// Rows of `_ref.csv`.
    pub rows: usize,
    /// Output interval of `_ref.csv` [s].
    pub output_interval: f64,
}

/// The folder of `kind` under `out` for an FMU of `standard`.
pub fn model_dir(out: &Path, kind: ModelKind, standard: Standard) -> PathBuf {
    let version = match standard {
        Standard::Fmi2 => "2.0",
        Standard::Fmi3 => "3.0",
    };
    out.join("fmus")
        .join(version)
        .join("cs")
        .join(fmu_host::standard::PLATFORM2)
        .join(TOOL)
        .join(VERSION)
        .join(kind.identifier())
}

fn readme(
    kind: ModelKind,
    standard: Standard,
    opts: &CrossCheckOptions,
    inputs: &[(String, Signal)],
    outputs: &[String],
    output_interval: f64,
) -> String {
    let id = kind.identifier();
    let mut s = format!("# {id}\n\n{}.\n\n", kind.description());
    let (name, platform, setup) = match standard {
        Standard::Fmi2 => ("FMI 2.0", "Platform linux64", "fmi2SetupExperiment"),
        Standard::Fmi3 => (
            "FMI 3.0",
            "Platform x86_64-linux (the tree's linux64)",
            "fmi3EnterInitializationMode",
        ),
    };
    let p = standard.prefix();
    s += &format!(
        "{name} co-simulation FMU exported by {TOOL} {VERSION} (`fmu-build crosscheck`); the \
         archive also holds the model-exchange interface. {platform}; the FMU needs no \
         resources and no licence.\n\n"
    );
    s += "## Reference result\n\n";
    s += &format!(
        "`{id}_ref.csv` was computed by fmu-build's own FMI importer through the C ABI: \
         {setup} with tolerance {}, start {} s and stop {} s, default parameters, \
         fixed communication steps of {} s, the inputs of `{id}_in.csv` (interpolated \
         linearly) set before every {p}DoStep. It lists {} at every {} s.\n\n",
        number(opts.tolerance),
        number(opts.start),
        number(opts.stop),
        number(opts.step),
        outputs
            .iter()
            .map(|o| format!("`{o}`"))
            .collect::<Vec<_>>()
            .join(", "),
        number(output_interval)
    );
    let left_out: Vec<String> = reference_variables(kind)
        .iter()
        .filter(|n| !outputs.iter().any(|o| o == *n))
        .map(|n| format!("`{n}`"))
        .collect();
    if !left_out.is_empty() {
        s += &format!(
            "The FMI 2.0 reference also lists {}: here they are elements of an array, and a \
             cross-check CSV names declared variables, one number per cell.\n\n",
            left_out.join(", ")
        );
    }
    s += "## Inputs\n\n";
    for (name, signal) in inputs {
        let nonzero = signal.iter().any(|(_, v)| *v != 0.0);
        let points: Vec<String> = signal
            .iter()
            .map(|(t, v)| format!("({}, {})", number(*t), number(*v)))
            .collect();
        s += &format!(
            "- `{name}`: {}\n",
            if nonzero {
                format!(
                    "piecewise linear through (time, value) {}",
                    points.join(", ")
                )
            } else {
                "zero".to_string()
            }
        );
    }
    if kind != ModelKind::FlexibleArm {
        s += "\nThe supply is the default direct start at `supply.f` = 30 Hz; the phase voltage \
              inputs act only in `supply.mode` = external.\n";
    }
    s
}

/// Writes the cross-check tree for every model into `out` from `<Identifier>.fmu` in `fmu_dir`,
/// each under the FMI version of its FMU.
pub fn write_tree(fmu_dir: &Path, out: &Path, opts: &CrossCheckOptions) -> Result<Vec<ModelEntry>> {
    let mut entries = Vec::new();
    for kind in ModelKind::ALL {
        let id = kind.identifier();
        let src = fmu_dir.join(format!("{id}.fmu"));
        ensure!(src.is_file(), "{} is missing", src.display());
        let fmu = Fmu::load(&src)?;
        let standard = fmu.model().standard;
        let dir = model_dir(out, kind, standard);
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let input_names: Vec<String> = fmu
            .model()
            .variables
            .iter()
            .filter(|v| v.causality == "input")
            .map(|v| v.name.clone())
            .collect();
        let outputs = reference_outputs(fmu.model(), kind);
        drop(fmu);
        let inputs: Vec<(String, Signal)> = input_names
            .iter()
            .map(|n| (n.clone(), input_signal(kind, n, opts.start, opts.stop)))
            .collect();
        let table = simulate_with_inputs(&src, opts, &inputs, &outputs)
            .with_context(|| format!("simulating {id}"))?;
        let (every, csv) = fit_csv(&table)?;
        let output_interval = every as f64 * opts.step;

        let mut files = Vec::new();
        let mut write = |name: String, bytes: &[u8]| -> Result<()> {
            let p = dir.join(name);
            std::fs::write(&p, bytes).with_context(|| format!("writing {}", p.display()))?;
            files.push(p);
            Ok(())
        };
        write(
            format!("{id}.fmu"),
            &std::fs::read(&src).with_context(|| format!("reading {}", src.display()))?,
        )?;
        if !inputs.is_empty() {
            let signals: Vec<Signal> = inputs.iter().map(|(_, s)| s.clone()).collect();
            write(
                format!("{id}_in.csv"),
                input_table(&input_names, &signals).to_csv().as_bytes(),
            )?;
        }
        write(format!("{id}_ref.csv"), csv.as_bytes())?;
        write(
            format!("{id}_ref.opt"),
            ref_opt(opts, output_interval).as_bytes(),
        )?;
        write(
            "README.md".to_string(),
            readme(kind, standard, opts, &inputs, &outputs, output_interval).as_bytes(),
        )?;
        entries.push(ModelEntry {
            kind,
            standard,
            dir,
            files,
            rows: decimate(&table, every).len(),
            output_interval,
        });
    }
    Ok(entries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_is_linear_and_held() {
        let s = vec![(0.0, 0.0), (1.0, 2.0), (1.0, 5.0), (2.0, 5.0)];
        assert_eq!(interpolate(&s, -1.0), 0.0);
        assert_eq!(interpolate(&s, 0.5), 1.0);
        assert_eq!(interpolate(&s, 1.5), 5.0);
        assert_eq!(interpolate(&s, 3.0), 5.0);
    }

    #[test]
    fn decimation_keeps_the_last_row() {
        let mut t = Table::new(vec!["x".into()]);
        for k in 0..=10 {
            t.push(k as f64, &[k as f64]);
        }
        let d = decimate(&t, 4);
        assert_eq!(d.time, vec![0.0, 4.0, 8.0, 10.0]);
        assert_eq!(decimate(&t, 5).time, vec![0.0, 5.0, 10.0]);
    }

    #[test]
    fn the_opt_file_has_the_required_lines() {
        let o = ref_opt(&CrossCheckOptions::default(), 1e-3);
        assert_eq!(
            o,
            "StartTime, 0\nStopTime, 1\nStepSize, 0.0001\nRelTol, 1e-6\nOutputIntervalLength, 0.001\n"
        );
    }
}
