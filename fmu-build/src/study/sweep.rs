//! Parameter sweeps: a Cartesian grid of parameter values, optionally crossed with Monte Carlo
//! draws, run on worker threads (one FMU instance each, reset between runs) through the C-ABI
//! importer, written as one CSV row per point plus a figure.
//!
//! Every point of the study is fixed before the first simulation (the draws come from one
//! seeded generator, in sample order), and the rows are written in point order, so the output
//! does not depend on the number of threads or on which thread ran which point.
//!
//! A run that fails (the FMU returns Discard, Error or Fatal, or the importer refuses a value)
//! is a row with its status and message and empty outputs, and the sweep goes on; only bad
//! input (an unknown variable, a bad spec) stops it, before the first run.

use crate::plot::{Figure, Panel, Series};
use anyhow::{bail, ensure, Context, Result};
use fmu_host::importer::{self, number, FmiError, Fmu, Instance, Recorder, Status};
use rand::{RngExt as _, SeedableRng};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

/// Relative tolerance of every run (the experiments' value).
const TOL: f64 = 1e-6;

/// The generator of the draws: ChaCha8 is specified bit for bit by its algorithm, so a seed
/// names the same samples on every platform (with rand and rand_distr pinned in Cargo.lock).
type StudyRng = rand::rngs::ChaCha8Rng;

/// One grid axis: a parameter and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Variable name.
    pub name: String,
    /// Values, in the order they are run.
    pub values: Vec<f64>,
}

/// A distribution of a Monte Carlo parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dist {
    /// Uniform on [lo, hi).
    Uniform {
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
    },
    /// Normal with mean and standard deviation.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (> 0).
        sd: f64,
    },
}

/// A Monte Carlo parameter: `NAME=uniform:LO:HI` or `NAME=normal:MEAN:SD`.
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    /// Variable name.
    pub name: String,
    /// Its distribution.
    pub dist: Dist,
}

fn finite(s: &str, what: &str, spec: &str) -> Result<f64> {
    let x: f64 = s
        .trim()
        .parse()
        .with_context(|| format!("{what} \"{s}\" in \"{spec}\" is not a number"))?;
    ensure!(x.is_finite(), "{what} in \"{spec}\" must be finite");
    Ok(x)
}

/// Parses `NAME=uniform:LO:HI` (LO < HI) or `NAME=normal:MEAN:SD` (SD > 0).
pub fn parse_vary(spec: &str) -> Result<Vary> {
    let (name, dist) = spec.split_once('=').with_context(|| {
        format!("expected NAME=uniform:LO:HI or NAME=normal:MEAN:SD, got \"{spec}\"")
    })?;
    let name = name.trim();
    ensure!(!name.is_empty(), "no variable name in \"{spec}\"");
    let parts: Vec<&str> = dist.trim().split(':').collect();
    let dist = match parts.as_slice() {
        ["uniform", lo, hi] => {
            let (lo, hi) = (finite(lo, "LO", spec)?, finite(hi, "HI", spec)?);
            ensure!(lo < hi, "uniform:LO:HI needs LO < HI, got \"{spec}\"");
            Dist::Uniform { lo, hi }
        }
        ["normal", mean, sd] => {
            let (mean, sd) = (finite(mean, "MEAN", spec)?, finite(sd, "SD", spec)?);
            ensure!(sd > 0.0, "normal:MEAN:SD needs SD > 0, got \"{spec}\"");
            Dist::Normal { mean, sd }
        }
        _ => bail!("unknown distribution in \"{spec}\": expected uniform:LO:HI or normal:MEAN:SD"),
    };
    Ok(Vary {
        name: name.to_string(),
        dist,
    })
}

/// Parses a grid axis: `NAME=FROM:TO:COUNT` (evenly spaced, COUNT >= 2) or `NAME=V1,V2,...`;
/// a bare `NAME` takes `range` (from, to, count: the `--from/--to/--count` options).
pub fn parse_axis(spec: &str, range: Option<(f64, f64, usize)>) -> Result<Axis> {
    let Some((name, values)) = spec.split_once('=') else {
        let (from, to, count) = range.with_context(|| {
            format!("\"{spec}\" needs --from and --to, or NAME=FROM:TO:COUNT or NAME=V1,V2,...")
        })?;
        return Ok(Axis {
            name: spec.trim().to_string(),
            values: linspace(from, to, count, spec)?,
        });
    };
    let name = name.trim();
    ensure!(!name.is_empty(), "no variable name in \"{spec}\"");
    let values = if values.contains(':') {
        let parts: Vec<&str> = values.split(':').collect();
        let [from, to, count] = parts.as_slice() else {
            bail!("expected NAME=FROM:TO:COUNT, got \"{spec}\"");
        };
        let count: usize = count
            .trim()
            .parse()
            .with_context(|| format!("COUNT \"{count}\" in \"{spec}\" is not a whole number"))?;
        linspace(
            finite(from, "FROM", spec)?,
            finite(to, "TO", spec)?,
            count,
            spec,
        )?
    } else {
        values
            .split(',')
            .map(|v| finite(v, "value", spec))
            .collect::<Result<Vec<f64>>>()?
    };
    Ok(Axis {
        name: name.to_string(),
        values,
    })
}

fn linspace(from: f64, to: f64, count: usize, spec: &str) -> Result<Vec<f64>> {
    ensure!(
        count >= 2,
        "a sweep needs at least 2 values, got {count} (\"{spec}\")"
    );
    ensure!(
        from.is_finite() && to.is_finite(),
        "sweep bounds must be finite"
    );
    Ok((0..count)
        .map(|k| from + (to - from) * k as f64 / (count - 1) as f64)
        .collect())
}

/// A sweep: every point of `grid` crossed with `samples` draws of `vary`.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// The FMU to run.
    pub fmu: PathBuf,
    /// Grid axes (Cartesian product, the last axis varying fastest).
    pub grid: Vec<Axis>,
    /// Monte Carlo parameters.
    pub vary: Vec<Vary>,
    /// Number of Monte Carlo draws (ignored without `vary`; 0 means 1 with no `vary`).
    pub samples: usize,
    /// Seed of the draws.
    pub seed: u64,
    /// Start values common to every run.
    pub start_values: Vec<(String, f64)>,
    /// Stop time [s].
    pub stop: f64,
    /// Communication step [s].
    pub step: f64,
    /// Outputs to plot (empty: the first output).
    pub plot: Vec<String>,
    /// Worker threads (each with its own instance).
    pub jobs: usize,
    /// A table of the points instead of `grid` and `vary` (see [`read_design`]).
    pub design: Option<PathBuf>,
}

/// Whether a column of a result table holds results rather than a parameter: this tool's
/// (`.final`, `.peak`, `status`, `message`) and rpstudy's (`sample`, `peak:`, `final:`).
fn is_result_column(name: &str) -> bool {
    ["sample", "status", "message"].contains(&name)
        || name.starts_with("peak:")
        || name.starts_with("final:")
        || name.ends_with(".final")
        || name.ends_with(".peak")
}

/// The points of a parameter table: one per row, a column per parameter (by variable name),
/// in the file's order; the result columns of a sweep's or rpstudy's table are left out, so a
/// design drawn by rpstudy (numpy's PCG64) runs here as it is.
pub fn read_design(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>)> {
    let mut reader = csv::Reader::from_path(path)
        .with_context(|| format!("reading the design {}", path.display()))?;
    let header = reader
        .headers()
        .with_context(|| format!("reading the header of {}", path.display()))?
        .clone();
    let cols: Vec<usize> = (0..header.len())
        .filter(|&i| !is_result_column(&header[i]))
        .collect();
    ensure!(
        !cols.is_empty(),
        "the design {} has no parameter column",
        path.display()
    );
    let names = cols.iter().map(|&i| header[i].to_string()).collect();
    let mut rows = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let record = record.with_context(|| format!("row {} of {}", k + 1, path.display()))?;
        let row = cols
            .iter()
            .map(|&i| {
                let spec = format!("row {} of {}", k + 1, path.display());
                finite(record.get(i).unwrap_or(""), &header[i], &spec)
            })
            .collect::<Result<Vec<f64>>>()?;
        rows.push(row);
    }
    ensure!(
        !rows.is_empty(),
        "the design {} has no rows",
        path.display()
    );
    Ok((names, rows))
}

/// The study's points: the column names (grid axes, then varied parameters) and one row of
/// values per point, grid-major (the draws of sample k are the same at every grid point).
pub fn design(s: &Sweep) -> Result<(Vec<String>, Vec<Vec<f64>>)> {
    if let Some(path) = &s.design {
        ensure!(
            s.grid.is_empty() && s.vary.is_empty(),
            "--design gives the points: no --param or --vary with it"
        );
        return read_design(path);
    }
    ensure!(
        !s.grid.is_empty() || !s.vary.is_empty(),
        "nothing to sweep: give --param or --vary"
    );
    let mut names: Vec<String> = s.grid.iter().map(|a| a.name.clone()).collect();
    names.extend(s.vary.iter().map(|v| v.name.clone()));
    for (i, n) in names.iter().enumerate() {
        ensure!(
            !names[..i].contains(n),
            "{n} is swept twice: give each parameter once"
        );
    }
    let draws = if s.vary.is_empty() {
        vec![Vec::new()]
    } else {
        ensure!(s.samples >= 1, "--vary needs --samples N with N >= 1");
        draw(&s.vary, s.samples, s.seed)?
    };
    let mut points: Vec<Vec<f64>> = vec![Vec::new()];
    for axis in &s.grid {
        ensure!(!axis.values.is_empty(), "{} has no values", axis.name);
        points = points
            .iter()
            .flat_map(|p| {
                axis.values.iter().map(move |v| {
                    let mut q = p.clone();
                    q.push(*v);
                    q
                })
            })
            .collect();
    }
    let rows = points
        .iter()
        .flat_map(|p| {
            draws.iter().map(move |d| {
                let mut q = p.clone();
                q.extend_from_slice(d);
                q
            })
        })
        .collect();
    Ok((names, rows))
}

/// `samples` draws of `vary` from `seed`: sample by sample, parameter by parameter.
pub fn draw(vary: &[Vary], samples: usize, seed: u64) -> Result<Vec<Vec<f64>>> {
    let mut rng = StudyRng::seed_from_u64(seed);
    let mut dists = Vec::new();
    for v in vary {
        dists.push(match v.dist {
            Dist::Uniform { lo, hi } => Sampler::Uniform(
                rand::distr::Uniform::new(lo, hi)
                    .with_context(|| format!("{}: uniform:{lo}:{hi}", v.name))?,
            ),
            Dist::Normal { mean, sd } => Sampler::Normal(
                rand_distr::Normal::new(mean, sd)
                    .with_context(|| format!("{}: normal:{mean}:{sd}", v.name))?,
            ),
        });
    }
    Ok((0..samples)
        .map(|_| {
            dists
                .iter()
                .map(|d| match d {
                    Sampler::Uniform(u) => rng.sample(u),
                    Sampler::Normal(n) => rng.sample(n),
                })
                .collect()
        })
        .collect())
}

enum Sampler {
    Uniform(rand::distr::Uniform<f64>),
    Normal(rand_distr::Normal<f64>),
}

/// Progress callback: (done, total, what).
pub type Progress<'a> = &'a dyn Fn(usize, usize, &str);

/// The output names of `fmu`'s model as the sweep records them.
fn outputs(fmu: &Fmu) -> Vec<String> {
    fmu.model().outputs().map(|v| v.name.clone()).collect()
}

/// Checks that every swept or set name is a parameter or input of the model, before any run.
fn check_names(fmu: &Fmu, names: &[String], start_values: &[(String, f64)]) -> Result<()> {
    for n in names.iter().chain(start_values.iter().map(|(n, _)| n)) {
        let v = fmu.model().require(n)?;
        ensure!(
            v.causality == "parameter" || v.causality == "input",
            "cannot sweep {n}: it is a {} variable (only parameters and inputs take a start value)",
            v.causality
        );
    }
    Ok(())
}

/// One run on an instance that is fresh or was reset: (final, peak |value|) of every output.
fn run_point(
    inst: &mut Instance,
    recorder: &Recorder,
    values: &[(String, f64)],
    steps: &[(f64, f64)],
    stop: f64,
) -> Result<Vec<f64>> {
    inst.setup_experiment(Some(TOL), 0.0, Some(stop))?;
    importer::set_start_values(inst, values)?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let mut last = recorder.read(inst)?;
    let mut peak: Vec<f64> = last.iter().map(|x| x.abs()).collect();
    for (k, (t, h)) in steps.iter().enumerate() {
        inst.do_step(*t, *h)
            .with_context(|| format!("communication step {k} at t = {t}"))?;
        last = recorder.read(inst)?;
        for (p, x) in peak.iter_mut().zip(&last) {
            *p = p.max(x.abs());
        }
    }
    inst.terminate()?;
    ensure!(
        last.iter().all(|x| x.is_finite()),
        "a non-finite output at the stop time"
    );
    Ok(last
        .into_iter()
        .zip(peak)
        .flat_map(|(f, p)| [f, p])
        .collect())
}

/// The status of a failed run: the FMI status of the call that failed, without its `fmi2`
/// prefix ("Discard", "Error", "Fatal", ...), or "Exception" for a failure outside an FMI call
/// (a value the importer refuses, a non-finite output): the words of rpstudy's table, so the
/// two tools' tables read alike.
fn failure_status(e: &anyhow::Error) -> &'static str {
    match e
        .chain()
        .find_map(|c| c.downcast_ref::<FmiError>())
        .and_then(|f| f.status)
    {
        Some(Status::Ok) => "OK",
        Some(Status::Warning) => "Warning",
        Some(Status::Discard) => "Discard",
        Some(Status::Error) => "Error",
        Some(Status::Fatal) => "Fatal",
        Some(Status::Pending) => "Pending",
        Some(Status::Invalid(_)) | None => "Exception",
    }
}

/// The outcome of a failed run on the instance `name`: its status, and the error on one line
/// without the instance's name (so that the table does not depend on which thread ran it).
fn outcome_of(e: &anyhow::Error, name: &str) -> Outcome {
    let text = format!("{e:#}").replace(&format!("[{name}] "), "");
    Outcome {
        status: failure_status(e),
        message: text.split_whitespace().collect::<Vec<_>>().join(" "),
    }
}

/// One run's outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// "OK", or the failure's status (see [`failure_status`]).
    pub status: &'static str,
    /// Empty for "OK"; else the error with the FMU's log messages, on one line.
    pub message: String,
}

/// The results: the design's columns, then `<output>.final` and `<output>.peak` per output,
/// then each run's status and message.
pub struct Results {
    /// Parameter column names.
    pub params: Vec<String>,
    /// Output names.
    pub outputs: Vec<String>,
    /// One row per point: parameter values, then (final, peak) per output (NaN where the run
    /// failed).
    pub rows: Vec<Vec<f64>>,
    /// One outcome per row.
    pub outcomes: Vec<Outcome>,
}

/// A CSV field: quoted when it holds a comma or a quote (quotes doubled, RFC 4180).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl Results {
    /// CSV with a quoted header; numbers in shortest round-trip form, empty where a run failed.
    pub fn to_csv(&self) -> String {
        let mut s = String::new();
        let header: Vec<String> = self
            .params
            .iter()
            .cloned()
            .chain(
                self.outputs
                    .iter()
                    .flat_map(|n| [format!("{n}.final"), format!("{n}.peak")]),
            )
            .chain(["status".to_string(), "message".to_string()])
            .map(|n| format!("\"{n}\""))
            .collect();
        let _ = writeln!(s, "{}", header.join(","));
        for (row, outcome) in self.rows.iter().zip(&self.outcomes) {
            let fields: Vec<String> = row
                .iter()
                .map(|x| {
                    if x.is_nan() {
                        String::new()
                    } else {
                        number(*x)
                    }
                })
                .chain([outcome.status.to_string(), csv_field(&outcome.message)])
                .collect();
            let _ = writeln!(s, "{}", fields.join(","));
        }
        s
    }

    /// How many runs failed.
    pub fn failed(&self) -> usize {
        self.outcomes.iter().filter(|o| o.status != "OK").count()
    }

    fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.params.iter().position(|n| n == name).or_else(|| {
            let (out, kind) = name.rsplit_once('.')?;
            let k = self.outputs.iter().position(|n| n == out)?;
            let off = match kind {
                "final" => 0,
                "peak" => 1,
                _ => return None,
            };
            Some(self.params.len() + 2 * k + off)
        })?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// Runs every point of `s` on `s.jobs` threads and returns the rows in point order. A failing
/// run is a row with its status; a worker whose instance failed makes a new one for its next
/// point (an instance after fmi2Error or fmi2Fatal may refuse fmi2Reset). Only bad input and
/// an FMU that cannot be instantiated stop the sweep with an error.
pub fn run(s: &Sweep, progress: Progress) -> Result<Results> {
    ensure!(s.jobs >= 1, "--jobs must be at least 1");
    let (params, points) = design(s)?;
    let fmu = Fmu::load(&s.fmu)?;
    check_names(&fmu, &params, &s.start_values)?;
    let outputs = outputs(&fmu);
    ensure!(!outputs.is_empty(), "{} has no outputs", s.fmu.display());
    for name in &s.plot {
        ensure!(
            outputs.contains(name),
            "{name} is not an output of {}",
            s.fmu.display()
        );
    }
    let recorder = Recorder::new(fmu.model(), &outputs)?;
    let steps = importer::grid(0.0, s.stop, s.step)?;
    let total = points.len();
    let next = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<(usize, Result<Vec<f64>, Outcome>)>();
    let mut rows: Vec<Option<(Vec<f64>, Outcome)>> = vec![None; total];
    let jobs = s.jobs.min(total);
    std::thread::scope(|scope| -> Result<()> {
        for w in 0..jobs {
            let tx = tx.clone();
            let (fmu, recorder, steps, points, params) =
                (&fmu, &recorder, &steps, &points, &params);
            let (next, failed) = (&next, &failed);
            scope.spawn(move || {
                let name = format!("{}-{w}", fmu.model().model_identifier);
                let mut inst: Option<Instance> = None;
                let mut used = false;
                while !failed.load(Ordering::Relaxed) {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= points.len() {
                        break;
                    }
                    let current = match inst.take() {
                        Some(i) => i,
                        None => match fmu.instantiate(&name, false) {
                            Ok(i) => {
                                used = false;
                                i
                            }
                            Err(e) => {
                                failed.store(true, Ordering::Relaxed);
                                let _ = tx.send((usize::MAX, Err(outcome_of(&e, &name))));
                                return;
                            }
                        },
                    };
                    let current = inst.insert(current);
                    let values: Vec<(String, f64)> = s
                        .start_values
                        .iter()
                        .filter(|(n, _)| !params.contains(n))
                        .cloned()
                        .chain(params.iter().cloned().zip(points[k].iter().copied()))
                        .collect();
                    let result = if used { current.reset() } else { Ok(()) }
                        .and_then(|()| run_point(current, recorder, &values, steps, s.stop));
                    used = true;
                    let result = result.map_err(|e| {
                        // The next point gets a fresh instance: as good as a reset one (the
                        // sweep test compares the two) and sure to be usable.
                        inst = None;
                        outcome_of(&e, &name)
                    });
                    if tx.send((k, result)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        let mut done = 0;
        for (k, result) in rx {
            if k == usize::MAX {
                let why = result.err().map(|o| o.message).unwrap_or_default();
                bail!("instantiating a worker's instance: {why}");
            }
            let values = points[k].clone();
            let point = describe(&params, &values);
            let (outs, outcome) = match result {
                Ok(outs) => (
                    outs,
                    Outcome {
                        status: "OK",
                        message: String::new(),
                    },
                ),
                Err(outcome) => (vec![f64::NAN; 2 * outputs.len()], outcome),
            };
            rows[k] = Some((values.into_iter().chain(outs).collect(), outcome));
            done += 1;
            progress(done, total, &point);
        }
        Ok(())
    })?;
    let (rows, outcomes) = rows
        .into_iter()
        .collect::<Option<Vec<_>>>()
        .context("a worker stopped before its runs were done")?
        .into_iter()
        .unzip();
    Ok(Results {
        params,
        outputs,
        rows,
        outcomes,
    })
}

fn describe(names: &[String], values: &[f64]) -> String {
    names
        .iter()
        .zip(values)
        .map(|(n, v)| format!("{n} = {}", number(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What [`sweep`] wrote: the CSV and the figure, and how many of how many runs failed.
pub struct Written {
    /// The table.
    pub csv: PathBuf,
    /// The figure.
    pub svg: PathBuf,
    /// Runs whose status is not "OK".
    pub failed: usize,
    /// All runs.
    pub runs: usize,
}

/// Runs `s` and writes `sweep_<params>.csv` and `sweep_<params>.svg` into `out`. The figure plots each chosen output's final and peak value against the first
/// parameter: lines for a one-axis grid, dots otherwise.
pub fn sweep(s: &Sweep, out: &Path, progress: Progress) -> Result<Written> {
    let results = run(s, progress)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let stem = results
        .params
        .iter()
        .map(|p| p.replace(['[', ']', '.'], "_"))
        .collect::<Vec<_>>()
        .join("__");
    let csv = out.join(format!("sweep_{stem}.csv"));
    std::fs::write(&csv, results.to_csv()).with_context(|| format!("writing {}", csv.display()))?;
    let plot = if s.plot.is_empty() {
        results.outputs[..1].to_vec()
    } else {
        s.plot.clone()
    };
    let x_name = &results.params[0];
    let x = results.column(x_name).context("first parameter column")?;
    let lines = results.params.len() == 1;
    let mut panels = Vec::new();
    for name in &plot {
        let fin = results
            .column(&format!("{name}.final"))
            .context("final column")?;
        let pk = results
            .column(&format!("{name}.peak"))
            .context("peak column")?;
        let (a, b) = (
            Series::new("final value", x.clone(), fin),
            Series::new("peak |value|", x.clone(), pk),
        );
        panels.push(Panel {
            y_label: name.clone(),
            series: if lines {
                vec![a, b.dashed()]
            } else {
                vec![a.markers(), b.markers()]
            },
        });
    }
    let fig = Figure {
        title: format!(
            "Sweep of {} ({} runs of {} s)",
            results.params.join(", "),
            results.rows.len(),
            s.stop
        ),
        x_label: x_name.clone(),
        panels,
    };
    let svg = out.join(format!("sweep_{stem}.svg"));
    std::fs::write(&svg, fig.to_svg()).with_context(|| format!("writing {}", svg.display()))?;
    Ok(Written {
        csv,
        svg,
        failed: results.failed(),
        runs: results.rows.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> Sweep {
        Sweep {
            fmu: PathBuf::new(),
            grid: Vec::new(),
            vary: Vec::new(),
            samples: 0,
            seed: 7,
            start_values: Vec::new(),
            stop: 1.0,
            step: 1e-3,
            plot: Vec::new(),
            jobs: 1,
            design: None,
        }
    }

    #[test]
    fn specs_parse_and_bad_ones_are_named() {
        assert_eq!(
            parse_vary("screw.K=uniform:60:95").unwrap(),
            Vary {
                name: "screw.K".into(),
                dist: Dist::Uniform { lo: 60.0, hi: 95.0 }
            }
        );
        assert_eq!(
            parse_vary("arm.zeta = normal:0.01:0.002").unwrap().dist,
            Dist::Normal {
                mean: 0.01,
                sd: 0.002
            }
        );
        for (bad, says) in [
            ("screw.K", "expected NAME=uniform"),
            ("screw.K=gauss:1:2", "unknown distribution"),
            ("screw.K=uniform:9:1", "LO < HI"),
            ("screw.K=normal:1:0", "SD > 0"),
            ("screw.K=uniform:a:1", "not a number"),
            ("=uniform:0:1", "no variable name"),
        ] {
            let e = format!("{:#}", parse_vary(bad).unwrap_err());
            assert!(e.contains(says), "{bad}: {e}");
        }
        assert_eq!(
            parse_axis("supply.f=30,40,50", None).unwrap().values,
            [30.0, 40.0, 50.0]
        );
        assert_eq!(
            parse_axis("supply.f=20:40:3", None).unwrap().values,
            [20.0, 30.0, 40.0]
        );
        assert_eq!(
            parse_axis("supply.f", Some((1.0, 2.0, 2))).unwrap().values,
            [1.0, 2.0]
        );
        assert!(parse_axis("supply.f", None).is_err());
        assert!(parse_axis("supply.f=1:2:1", None).is_err());
    }

    #[test]
    fn the_design_is_a_grid_crossed_with_draws_fixed_by_the_seed() {
        let mut s = base();
        s.grid = vec![
            parse_axis("a=1,2", None).unwrap(),
            parse_axis("b=10,20,30", None).unwrap(),
        ];
        s.vary = vec![parse_vary("c=uniform:0:1").unwrap()];
        s.samples = 4;
        let (names, rows) = design(&s).unwrap();
        assert_eq!(names, ["a", "b", "c"]);
        assert_eq!(rows.len(), 2 * 3 * 4);
        assert_eq!(&rows[0][..2], [1.0, 10.0]);
        assert_eq!(&rows[4][..2], [1.0, 20.0]);
        assert_eq!(&rows[12][..2], [2.0, 10.0]);
        // The same four draws at every grid point, inside their range, all different.
        let c: Vec<f64> = rows[..4].iter().map(|r| r[2]).collect();
        assert!(rows
            .chunks(4)
            .all(|g| g.iter().map(|r| r[2]).eq(c.iter().copied())));
        assert!(c.iter().all(|x| (0.0..1.0).contains(x)));
        assert!(c.windows(2).all(|w| w[0] != w[1]));
        // A seed names its samples; another seed draws others; more samples extend the list.
        assert_eq!(design(&s).unwrap().1, rows);
        s.samples = 6;
        assert_eq!(design(&s).unwrap().1[..4], rows[..4]);
        s.seed = 8;
        assert_ne!(design(&s).unwrap().1[0][2], rows[0][2]);
        s.grid[0].name = "c".into();
        assert!(design(&s).is_err());
    }

    #[test]
    fn normal_draws_have_their_mean_and_spread() {
        let d = draw(&[parse_vary("x=normal:5:2").unwrap()], 20_000, 1).unwrap();
        let n = d.len() as f64;
        let mean = d.iter().map(|r| r[0]).sum::<f64>() / n;
        let var = d.iter().map(|r| (r[0] - mean).powi(2)).sum::<f64>() / (n - 1.0);
        // 4 standard errors: 2 / sqrt(20000) = 0.014 for the mean, about 0.02 for sd.
        assert!((mean - 5.0).abs() < 0.06, "{mean}");
        assert!((var.sqrt() - 2.0).abs() < 0.08, "{}", var.sqrt());
    }
}
