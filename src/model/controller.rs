//! The vibration controller (RPController): a discrete state-space system that samples the
//! plant's signals every T_s and drives the servo's added q current,
//!
//! ```text
//! x[k+1] = A x[k] + B y[k],   u[k] = sat(C x[k]),
//! ```
//!
//! strictly proper: the drive's one-sample delay is part of its realization (rpstudy control
//! design puts it there), so its output depends on its state only and no master can close an
//! algebraic loop through it. `sat` holds each output within +-u_max (the drive's current
//! limit); the state is not touched by the limit.
//!
//! Time: the samples are taken at t_k = t_0 + k T_s. Between t_k and t_{k+1} the output is
//! C x[k], where x[k] has taken the samples y[0] .. y[k-1]. A co-simulation step over
//! [t, t + h] takes the sample of every t_k in [t, t + h) (the input as set at t, held) and
//! updates the output at every t_k in (t, t + h]: with h = T_s the plant's step from t_k runs
//! on u[k], and the controller's step from t_k takes y[k] and ends with u[k+1]. An importer that
//! drives the sampling as an FMI 3.0 clock ([`Sampler::tick`]) gets the same sequence: at each
//! tick the output becomes C x, then the state takes the sample.
//!
//! The design file is the JSON that rpstudy writes (`designs/lqg.json` is the default, built
//! into the library): `T_s`, `inputs` and `outputs` (each a name and a unit), `u_max`, and the
//! matrices `A` (n x n), `B` (n x inputs), `C` (outputs x n) as lists of rows.

use super::codec::{Dec, Enc};
use std::sync::OnceLock;

/// The most states, inputs and outputs a design may have (a bound for the parser and for the
/// value-reference ranges of the FMU: A's n^2 elements fit below 1000).
pub const MAX_STATES: usize = 31;
/// The most signals the controller reads or drives.
pub const MAX_SIGNALS: usize = 8;

/// The default design (`designs/lqg.json`).
pub const DEFAULT_DESIGN: &str = include_str!("../../designs/lqg.json");

/// A signal the controller reads or drives: the plant variable's name and unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Signal {
    pub name: String,
    pub unit: String,
}

/// A controller design: what the FMU is built from.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    /// Short name ("lqg", "ppf").
    pub name: String,
    /// One line on what it is.
    pub description: String,
    /// Sample time [s].
    pub t_s: f64,
    /// The signals it reads (the plant's outputs), in B's column order.
    pub inputs: Vec<Signal>,
    /// The signals it drives (the plant's inputs), in C's row order.
    pub outputs: Vec<Signal>,
    /// Output limit [the outputs' unit].
    pub u_max: f64,
    /// The matrices, row-major: A n x n, B n x inputs, C outputs x n.
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    pub c: Vec<f64>,
}

fn number(v: &serde_json::Value, what: &str) -> Result<f64, String> {
    v.as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| format!("{what} must be a finite number"))
}

fn text(v: &serde_json::Value, what: &str) -> Result<String, String> {
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| format!("{what} must be a string"))
}

/// A plant variable's name as the FMU's input or output: structured-name characters only.
fn valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= 64
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '[' | ']'))
}

fn signals(v: &serde_json::Value, what: &str) -> Result<Vec<Signal>, String> {
    let list = v
        .as_array()
        .ok_or_else(|| format!("{what} must be a list"))?;
    if list.is_empty() || list.len() > MAX_SIGNALS {
        return Err(format!("{what} must hold 1 to {MAX_SIGNALS} signals"));
    }
    list.iter()
        .enumerate()
        .map(|(k, s)| {
            let name = text(&s["name"], &format!("{what}[{k}].name"))?;
            if !valid_name(&name) || name.starts_with("controller.") {
                return Err(format!(
                    "{what}[{k}].name {name:?} is not a plant variable's name"
                ));
            }
            let unit = text(&s["unit"], &format!("{what}[{k}].unit"))?;
            Ok(Signal { name, unit })
        })
        .collect()
}

fn matrix(v: &serde_json::Value, rows: usize, cols: usize, what: &str) -> Result<Vec<f64>, String> {
    let list = v
        .as_array()
        .filter(|l| l.len() == rows)
        .ok_or_else(|| format!("{what} must be a list of {rows} rows"))?;
    let mut out = Vec::with_capacity(rows * cols);
    for (i, row) in list.iter().enumerate() {
        let row = row
            .as_array()
            .filter(|r| r.len() == cols)
            .ok_or_else(|| format!("{what} row {} must hold {cols} numbers", i + 1))?;
        for (j, x) in row.iter().enumerate() {
            out.push(number(x, &format!("{what}[{},{}]", i + 1, j + 1))?);
        }
    }
    Ok(out)
}

impl Design {
    /// Reads a design file's JSON, checking every field.
    pub fn parse(json: &str) -> Result<Design, String> {
        let v: serde_json::Value =
            serde_json::from_str(json).map_err(|e| format!("not a JSON design file: {e}"))?;
        if v["format"].as_str() != Some("rp-fmu controller design 1") {
            return Err("not a controller design (format \"rp-fmu controller design 1\")".into());
        }
        let t_s = number(&v["T_s"], "T_s")?;
        if !(t_s > 0.0 && t_s <= 1.0) {
            return Err(format!("T_s must be in (0, 1] s, got {t_s}"));
        }
        let u_max = number(&v["u_max"], "u_max")?;
        if u_max <= 0.0 {
            return Err(format!("u_max must be > 0, got {u_max}"));
        }
        let inputs = signals(&v["inputs"], "inputs")?;
        let outputs = signals(&v["outputs"], "outputs")?;
        let n = v["A"].as_array().map_or(0, Vec::len);
        if !(1..=MAX_STATES).contains(&n) {
            return Err(format!(
                "A must be square with 1 to {MAX_STATES} rows, got {n}"
            ));
        }
        let mut names: Vec<&str> = inputs
            .iter()
            .chain(&outputs)
            .map(|s| s.name.as_str())
            .collect();
        names.sort_unstable();
        if names.windows(2).any(|w| w[0] == w[1]) {
            return Err("a signal is named twice".into());
        }
        Ok(Design {
            name: text(&v["name"], "name")?,
            description: text(&v["description"], "description")?,
            a: matrix(&v["A"], n, n, "A")?,
            b: matrix(&v["B"], n, inputs.len(), "B")?,
            c: matrix(&v["C"], outputs.len(), n, "C")?,
            t_s,
            u_max,
            inputs,
            outputs,
        })
    }

    /// The default design (designs/lqg.json, built in).
    pub fn default_design() -> &'static Design {
        static D: OnceLock<Design> = OnceLock::new();
        D.get_or_init(|| {
            Design::parse(DEFAULT_DESIGN).unwrap_or_else(|e| panic!("designs/lqg.json: {e}"))
        })
    }

    /// The number of states.
    pub fn n(&self) -> usize {
        self.a.len().isqrt()
    }
}

/// The controller's settable parameters (start values from the design).
#[derive(Clone, Debug, PartialEq)]
pub struct Gains {
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    pub c: Vec<f64>,
    pub u_max: f64,
}

impl Gains {
    /// The design's.
    pub fn of(d: &Design) -> Gains {
        Gains {
            a: d.a.clone(),
            b: d.b.clone(),
            c: d.c.clone(),
            u_max: d.u_max,
        }
    }
}

/// The controller in time: its parameters, state, held input and output, and the sampling
/// grid. Plain data: a clone continues bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub struct Sampler {
    /// States, inputs and outputs.
    n: usize,
    ny: usize,
    nu: usize,
    /// Sample time [s] and the grid's origin t_0 [s].
    t_s: f64,
    t0: f64,
    pub gains: Gains,
    /// The state x [n], the input as last set [ny], the output held [nu].
    x: Vec<f64>,
    y: Vec<f64>,
    u: Vec<f64>,
    /// Time [s].
    t: f64,
    /// Samples taken so far: the next sample is at t_0 + taken T_s.
    taken: u64,
}

impl Sampler {
    /// A controller of `design`'s shape with `gains`, at rest at `t0` [s].
    pub fn new(design: &Design, gains: Gains, t0: f64) -> Sampler {
        let (n, ny, nu) = (design.n(), design.inputs.len(), design.outputs.len());
        let mut s = Sampler {
            n,
            ny,
            nu,
            t_s: design.t_s,
            t0,
            gains,
            x: vec![0.0; n],
            y: vec![0.0; ny],
            u: vec![0.0; nu],
            t: t0,
            taken: 0,
        };
        s.output();
        s
    }

    /// Time [s].
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The state.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// The input as set [the inputs' units].
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// The input, to write.
    pub fn y_mut(&mut self) -> &mut [f64] {
        &mut self.y
    }

    /// The output held [the outputs' units].
    pub fn u(&self) -> &[f64] {
        &self.u
    }

    /// The samples taken so far.
    pub fn samples(&self) -> u64 {
        self.taken
    }

    /// Time of sample `k` [s].
    fn sample_time(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.t_s
    }

    /// u = sat(C x).
    fn output(&mut self) {
        let (n, lim) = (self.n, self.gains.u_max);
        for (i, u) in self.u.iter_mut().enumerate() {
            let row = &self.gains.c[i * n..(i + 1) * n];
            let v: f64 = row.iter().zip(&self.x).map(|(c, x)| c * x).sum();
            *u = v.clamp(-lim, lim);
        }
    }

    /// x = A x + B y.
    fn sample(&mut self) {
        let (n, ny) = (self.n, self.ny);
        let mut next = vec![0.0; n];
        for (i, v) in next.iter_mut().enumerate() {
            let a = &self.gains.a[i * n..(i + 1) * n];
            let b = &self.gains.b[i * ny..(i + 1) * ny];
            *v = a.iter().zip(&self.x).map(|(a, x)| a * x).sum::<f64>()
                + b.iter().zip(&self.y).map(|(b, y)| b * y).sum::<f64>();
        }
        self.x = next;
        self.taken += 1;
    }

    /// One tick of the sampling clock, driven by the importer (FMI 3.0 Event Mode): the output
    /// becomes C x, then the state takes the sample of the input as set. The time does not
    /// move.
    pub fn tick(&mut self) {
        self.output();
        self.sample();
    }

    /// Advances to `t_end` [s] on the internal grid: a sample at every t_k in [t, t_end), an
    /// output update at every t_k in (t, t_end], in time order; grid points within 1e-9 T_s of
    /// `t_end` count as reached (communication points are sums of steps).
    pub fn advance_to(&mut self, t_end: f64) {
        let eps = 1e-9 * self.t_s;
        while self.sample_time(self.taken) < t_end - eps {
            let tk = self.sample_time(self.taken);
            if tk > self.t + eps {
                self.output();
            }
            self.sample();
        }
        if self.taken > 0 && (self.sample_time(self.taken) - t_end).abs() <= eps {
            self.output();
        }
        self.t = t_end;
    }

    /// Advances to `t_end` [s] without sampling (the importer drives the clock).
    pub fn hold_to(&mut self, t_end: f64) {
        self.t = t_end;
    }

    /// Appends everything that evolves (the shape comes from the design).
    pub fn encode(&self, e: &mut Enc) {
        e.f64s(&[self.t_s, self.t0, self.t, self.gains.u_max]);
        e.u64(self.taken);
        for v in [
            &self.gains.a,
            &self.gains.b,
            &self.gains.c,
            &self.x,
            &self.y,
            &self.u,
        ] {
            for x in v {
                e.f64(*x);
            }
        }
    }

    /// Reads what [`Sampler::encode`] wrote for a controller of `design`'s shape.
    pub fn decode(design: &Design, d: &mut Dec) -> Result<Sampler, String> {
        let [t_s, t0, t, u_max] = d.f64s()?;
        let taken = d.u64()?;
        let mut s = Sampler::new(design, Gains::of(design), t0);
        s.t_s = t_s;
        s.t = t;
        s.taken = taken;
        s.gains.u_max = u_max;
        for v in [
            &mut s.gains.a,
            &mut s.gains.b,
            &mut s.gains.c,
            &mut s.x,
            &mut s.y,
            &mut s.u,
        ] {
            for x in v.iter_mut() {
                *x = d.f64()?;
            }
        }
        let finite = [t_s, t0, t, u_max]
            .iter()
            .chain(&s.gains.a)
            .chain(&s.gains.b)
            .chain(&s.gains.c)
            .chain(&s.x)
            .chain(&s.y)
            .chain(&s.u)
            .all(|v| v.is_finite());
        if !finite || t_s != design.t_s || u_max <= 0.0 {
            return Err("controller values out of range in the saved state".into());
        }
        if t < t0 || taken as f64 > (t - t0) / t_s + 2.0 {
            return Err("the saved controller's samples do not fit its time".into());
        }
        Ok(s)
    }
}
