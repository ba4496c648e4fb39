//! The pieces of a run, whatever the standard: the experiment and its communication grid,
//! start values, the recorder that reads the chosen variables after each step, the table it
//! fills, and the DoSteps' latencies.

use super::description::{Layout, ModelDescription, ScalarVariable, VarType};
use super::instance::Instance;
use crate::standard::Standard;
use anyhow::{bail, ensure, Context, Result};
use std::path::Path;

/// Time series: a time column and named value columns.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Column names, time excluded.
    pub names: Vec<String>,
    /// The time column [s].
    pub time: Vec<f64>,
    /// One Vec per name, as long as `time`.
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new(names: Vec<String>) -> Table {
        let columns = vec![Vec::new(); names.len()];
        Table {
            names,
            time: Vec::new(),
            columns,
        }
    }

    /// Makes room for `rows` more rows, so that appending them moves no memory (a run that
    /// times its steps keeps the host's reallocations out of the FMU's caches).
    pub fn reserve(&mut self, rows: usize) {
        self.time.reserve(rows);
        for c in &mut self.columns {
            c.reserve(rows);
        }
    }

    /// Appends a row.
    ///
    /// # Panics
    /// If `values` does not have one value per column.
    pub fn push(&mut self, t: f64, values: &[f64]) {
        assert_eq!(values.len(), self.names.len(), "row length");
        self.time.push(t);
        for (c, v) in self.columns.iter_mut().zip(values) {
            c.push(*v);
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether there is no row.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.columns[i])
    }

    /// The last value of column `name`.
    pub fn last(&self, name: &str) -> Option<f64> {
        self.column(name)?.last().copied()
    }

    /// The largest absolute value in column `name`.
    pub fn peak_abs(&self, name: &str) -> Option<f64> {
        Some(
            self.column(name)?
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs())),
        )
    }

    /// The table as CSV: a quoted header `"time","name",...`, then numbers that read back to
    /// the same doubles.
    pub fn to_csv(&self) -> String {
        let mut s = String::new();
        let quote = |n: &str| format!("\"{}\"", n.replace('"', "\"\""));
        let header: Vec<String> = std::iter::once("time")
            .chain(self.names.iter().map(String::as_str))
            .map(quote)
            .collect();
        s += &header.join(",");
        s.push('\n');
        for (r, t) in self.time.iter().enumerate() {
            s += &number(*t);
            for c in &self.columns {
                s.push(',');
                s += &number(c[r]);
            }
            s.push('\n');
        }
        s
    }

    /// Writes [`Table::to_csv`] to `path`.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        std::fs::write(path, self.to_csv()).with_context(|| format!("writing {}", path.display()))
    }
}

/// Shortest round-trip text of a double, in exponent form where the plain one is long.
pub fn number(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The communication grid: points `start + k h` (by multiplication, so that rounding does not
/// accumulate) up to `stop`, with a shorter last step if the span is not a whole number of
/// steps. Each item is (t, step from t).
pub fn grid(start: f64, stop: f64, h: f64) -> Result<Vec<(f64, f64)>> {
    ensure!(
        start.is_finite() && stop.is_finite() && h.is_finite(),
        "start, stop and step must be finite"
    );
    ensure!(h > 0.0, "the step must be positive, got {h}");
    ensure!(stop > start, "stop ({stop}) must be after start ({start})");
    let span = stop - start;
    let exact = span / h;
    ensure!(exact <= 1e8, "{exact:.0} steps are too many");
    let rounded = exact.round();
    // A span that is a whole number of steps up to rounding gets no sliver step at the end.
    let n = if (exact - rounded).abs() <= 1e-9 * rounded.max(1.0) {
        rounded as u64
    } else {
        exact.floor() as u64
    };
    let mut steps: Vec<(f64, f64)> = (0..n).map(|k| (start + k as f64 * h, h)).collect();
    let end = start + n as f64 * h;
    if stop - end > 1e-9 * h {
        steps.push((end, stop - end));
    }
    Ok(steps)
}

/// Start values by variable name.
pub type StartValues = Vec<(String, f64)>;

/// Options of [`super::importer::simulate`]; None takes the FMU's DefaultExperiment (or 0, 1, 1e-3, none).
#[derive(Clone, Debug, Default)]
pub struct SimOptions {
    /// Start time [s].
    pub start: Option<f64>,
    /// Stop time [s].
    pub stop: Option<f64>,
    /// Communication step [s].
    pub step: Option<f64>,
    /// Relative tolerance passed to the FMU (fmi2SetupExperiment, fmi3EnterInitializationMode).
    pub tolerance: Option<f64>,
    /// Start values by name, set before initialization.
    pub start_values: StartValues,
    /// Variables to record; empty: every output.
    pub outputs: Vec<String>,
    /// Turn the FMU's debug logging on and print every message.
    pub logging: bool,
}

/// Start, stop, step and tolerance from explicit values and the default experiment.
pub fn experiment(
    md: &ModelDescription,
    start: Option<f64>,
    stop: Option<f64>,
    step: Option<f64>,
    tolerance: Option<f64>,
) -> (f64, f64, f64, Option<f64>) {
    let d = md.default_experiment;
    (
        start.or(d.start).unwrap_or(0.0),
        stop.or(d.stop).unwrap_or(1.0),
        step.or(d.step).unwrap_or(1e-3),
        tolerance.or(d.tolerance),
    )
}

/// How to read a set of variables in one call per type: GetReal (GetFloat64), GetInteger
/// (GetInt32, and FMI 2.0's enumerations), FMI 3.0's GetInt64 (its enumerations) and
/// GetBoolean (recorded as 0 and 1), an FMI 3.0 array once however many of its elements are
/// asked for.
pub struct Recorder {
    /// Column names.
    pub names: Vec<String>,
    groups: Vec<Group>,
}

/// The variables read by one getter.
struct Group {
    /// The type that chooses the getter.
    ty: VarType,
    layout: Layout,
    /// The column of each variable, in the layout's order.
    columns: Vec<usize>,
}

impl Recorder {
    /// Reads `names` of `md`; each must be a Real, Integer, Enumeration or Boolean variable.
    pub fn new(md: &ModelDescription, names: &[String]) -> Result<Recorder> {
        // FMI 2.0 reads enumerations with fmi2GetInteger, FMI 3.0 with fmi3GetInt64.
        let enumeration = match md.standard {
            Standard::Fmi2 => VarType::Integer,
            Standard::Fmi3 => VarType::Enumeration,
        };
        let mut members: Vec<(VarType, Vec<(usize, &ScalarVariable)>)> = vec![
            (VarType::Real, Vec::new()),
            (VarType::Integer, Vec::new()),
            (VarType::Enumeration, Vec::new()),
            (VarType::Boolean, Vec::new()),
        ];
        for (i, n) in names.iter().enumerate() {
            let v = md.require(n)?;
            let ty = match v.ty {
                VarType::Real => VarType::Real,
                VarType::Integer => VarType::Integer,
                VarType::Enumeration => enumeration,
                VarType::Boolean => VarType::Boolean,
                other => bail!("cannot record {n}: a {other:?} variable"),
            };
            if let Some((_, m)) = members.iter_mut().find(|(t, _)| *t == ty) {
                m.push((i, v));
            }
        }
        let groups = members
            .into_iter()
            .filter(|(_, m)| !m.is_empty())
            .map(|(ty, m)| {
                let vars: Vec<&ScalarVariable> = m.iter().map(|(_, v)| *v).collect();
                Group {
                    ty,
                    layout: md.layout(&vars),
                    columns: m.iter().map(|(i, _)| *i).collect(),
                }
            })
            .collect();
        Ok(Recorder {
            names: names.to_vec(),
            groups,
        })
    }

    /// The current values, in `names` order.
    pub fn read(&self, inst: &mut Instance) -> Result<Vec<f64>> {
        let mut row = vec![0.0; self.names.len()];
        for g in &self.groups {
            let values = inst.read_as_f64(g.ty, &g.layout.vrs, g.layout.values)?;
            for (column, position) in g.columns.iter().zip(&g.layout.positions) {
                row[*column] = values[*position];
            }
        }
        Ok(row)
    }
}

/// Sets start values before initialization, refusing variables an importer may not set.
pub fn set_start_values(inst: &mut Instance, values: &[(String, f64)]) -> Result<()> {
    for (name, value) in values {
        let v = inst.model().require(name)?;
        ensure!(
            v.causality == "parameter" || v.causality == "input",
            "cannot set {name}: it is a {} variable (only parameters and inputs take a start \
             value)",
            v.causality
        );
        inst.set_value(name, *value)
            .with_context(|| format!("setting {name} = {value}"))?;
    }
    Ok(())
}

/// How long each DoStep of a run took, in call order [s] (the C call alone, see
/// [`Instance::do_step_timed`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Latencies {
    /// One latency per DoStep [s].
    pub samples: Vec<f64>,
}

/// The distribution of a run's DoStep latencies after its warm-up [s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatencyDistribution {
    /// DoSteps in the distribution (the warm-up excluded).
    pub count: usize,
    /// The mean latency [s]: the run's cost per DoStep.
    pub mean: f64,
    /// The median latency [s].
    pub median: f64,
    /// The 99th and 99.9th percentiles (nearest rank: the smallest latency that at least that
    /// share of the DoSteps does not exceed).
    pub p99: f64,
    /// The 99.9th percentile [s].
    pub p999: f64,
    /// The longest DoStep [s].
    pub max: f64,
    /// The first DoSteps left out as warm-up, and the longest of them (0 if none).
    pub warmup: usize,
    /// The longest warm-up DoStep [s].
    pub warmup_max: f64,
}

impl Latencies {
    /// Keeps each DoStep's shorter latency of this run and `other`, a run of the same
    /// experiment: over repeated runs of a deterministic experiment, what is left of a DoStep
    /// is its own work, without the interruptions the machine dealt it in some runs.
    pub fn keep_fastest(&mut self, other: &Latencies) {
        for (a, b) in self.samples.iter_mut().zip(&other.samples) {
            *a = a.min(*b);
        }
    }

    /// The distribution without the first `warmup` DoSteps; None if no DoStep is left.
    pub fn distribution(&self, warmup: usize) -> Option<LatencyDistribution> {
        let warmup = warmup.min(self.samples.len());
        let (head, rest) = self.samples.split_at(warmup);
        if rest.is_empty() {
            return None;
        }
        let mut sorted = rest.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len();
        let rank = |p: f64| sorted[((p * n as f64).ceil() as usize).clamp(1, n) - 1];
        Some(LatencyDistribution {
            count: n,
            mean: rest.iter().sum::<f64>() / n as f64,
            median: rank(0.5),
            p99: rank(0.99),
            p999: rank(0.999),
            max: sorted[n - 1],
            warmup,
            warmup_max: head.iter().copied().fold(0.0, f64::max),
        })
    }
}

impl LatencyDistribution {
    /// The summary `fmu-build run --timing` prints for DoSteps of `step` [s]: the sample
    /// count and warm-up, then mean, median, 99 %, 99.9 %, maximum in microseconds, the
    /// maximum over the median and the worst step's share of the real-time budget (max /
    /// step).
    pub fn report(&self, step: f64) -> String {
        let us = |s: f64| format!("{:.2} us", s * 1e6);
        let warmup = if self.warmup == 0 {
            "no warm-up excluded".to_string()
        } else {
            format!(
                "the first {} excluded as warm-up (their max {})",
                self.warmup,
                us(self.warmup_max)
            )
        };
        format!(
            concat!(
                "DoStep latency over {} DoSteps of {} s ({}):\n",
                "  mean {}, median {}, 99 % {}, 99.9 % {}, max {}; max / median {:.1}; ",
                "the worst DoStep takes {:.2} % of the real-time budget (max / step)"
            ),
            self.count,
            number(step),
            warmup,
            us(self.mean),
            us(self.median),
            us(self.p99),
            us(self.p999),
            us(self.max),
            self.max / self.median,
            100.0 * self.max / step
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_multiplies() {
        let g = grid(0.0, 1.0, 1e-4).unwrap();
        assert_eq!(g.len(), 10_000);
        assert_eq!(g[9999].0, 9999.0 * 1e-4);
        let g = grid(0.0, 0.25, 0.1).unwrap();
        assert_eq!(g.len(), 3);
        assert!((g[2].1 - 0.05).abs() < 1e-15);
        assert!(grid(0.0, 1.0, 0.0).is_err());
        assert!(grid(1.0, 0.0, 0.1).is_err());
    }

    #[test]
    fn numbers_round_trip() {
        for x in [0.0, 1e-4, 0.1 + 0.2, 47.12388980384689, 1.5e-12, -3e20] {
            assert_eq!(number(x).parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn csv_header_is_quoted() {
        let mut t = Table::new(vec!["a.b".into()]);
        t.push(0.0, &[1.5]);
        assert_eq!(t.to_csv(), "\"time\",\"a.b\"\n0,1.5\n");
    }

    #[test]
    fn percentiles_are_nearest_ranks_after_the_warm_up() {
        // 1..=1000 after two warm-up samples: the median is the 500th value, the 99th
        // percentile the 990th, the 99.9th the 999th.
        let mut samples = vec![50.0, 70.0];
        samples.extend((1..=1000).rev().map(f64::from));
        let d = Latencies { samples }.distribution(2).unwrap();
        assert_eq!((d.count, d.mean), (1000, 500.5));
        assert_eq!(
            (d.median, d.p99, d.p999, d.max),
            (500.0, 990.0, 999.0, 1000.0)
        );
        assert_eq!((d.warmup, d.warmup_max), (2, 70.0));
        assert!(Latencies::default().distribution(0).is_none());
        let one = Latencies { samples: vec![3.0] }.distribution(5);
        assert!(one.is_none(), "every sample is warm-up");
        let mut a = Latencies {
            samples: vec![1.0, 5.0, 3.0],
        };
        a.keep_fastest(&Latencies {
            samples: vec![2.0, 4.0, 3.0],
        });
        assert_eq!(a.samples, [1.0, 4.0, 3.0]);
    }
}
