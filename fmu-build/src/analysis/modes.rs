//! Linear analysis of an FMU's model: the modes at its operating point, their sweep over a
//! parameter (CSV and figure), and the state-space model A, B, C, D with the names of states,
//! inputs and outputs (JSON, and `.npz` for numpy and python-control).
//!
//! The FMU names the model (its modelDescription's modelIdentifier); parameters are set by
//! their public names through the variable table, and the linearization is the crate's own
//! ([`rp_fmu::model::linear`]), whose Jacobian is the one fmi2GetDirectionalDerivative serves
//! (fmu-build/tests/linearize.rs compares them through the C ABI).

use crate::plot::{Figure, Panel, Series};
use anyhow::{bail, Context, Result};
use fmu_host::importer::{number, ModelDescription};
use rp_fmu::model::build;
use rp_fmu::model::linear::{self, Coord, Frame, Linear, Mode, Part, PARTS};
use rp_fmu::model::{Inputs, Params};
use rp_fmu::variables::{self, input_index, output_value, state_index, Causality, ModelKind, Slot};
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// The model an FMU holds, from the modelIdentifier of its modelDescription.xml (FMI 2.0 or
/// FMI 3.0: both standards' FMUs of a model name the same model).
pub fn model_of(fmu: &Path) -> Result<ModelKind> {
    let dir = fmu_host::archive::unpack(fmu)?;
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .context("reading modelDescription.xml")?;
    let md = ModelDescription::parse(&xml)?;
    let kind = ModelKind::from_identifier(&md.model_identifier).with_context(|| {
        format!(
            "{}: model {} is not one of this project's",
            fmu.display(),
            md.model_identifier
        )
    })?;
    if kind.is_controller() {
        bail!(
            "{}: RPController is a discrete controller, not a plant model: its matrices are its \
             linear model (controller.A, B, C)",
            fmu.display()
        );
    }
    Ok(kind)
}

/// The default parameters of `kind` with `set` applied, by public variable name.
pub fn params_with(kind: ModelKind, set: &[(String, f64)]) -> Result<Params> {
    let (p, inputs) = operating_point(kind, set)?;
    if inputs != Inputs::default() {
        bail!(
            "{}: the values set name inputs; a parameter set has none",
            kind.identifier()
        );
    }
    Ok(p)
}

/// The default parameters and zero inputs of `kind` with `set` applied, by public variable
/// name: parameters, and inputs held at the operating point (FlexibleArm's base.omega spins
/// the lone arm at a constant rate).
pub fn operating_point(kind: ModelKind, set: &[(String, f64)]) -> Result<(Params, Inputs)> {
    let mut p = Params::default();
    let mut inputs = Inputs::default();
    for (name, value) in set {
        let v = variables::variables(kind)
            .find(|v| &v.name == name)
            .with_context(|| format!("{} has no variable {name}", kind.identifier()))?;
        match v.causality {
            Causality::Parameter => variables::set_parameter(kind, &mut p, v.slot, *value),
            Causality::Input => variables::set_input(&mut inputs, v.slot, *value),
            _ => bail!(
                "{name} is not a parameter (nor an input held at the operating point) of {}",
                kind.identifier()
            ),
        }
        .map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    }
    Ok((p, inputs))
}

/// A linear model with the public names (and units) of its states, inputs and outputs.
pub struct Named {
    /// The model.
    pub kind: ModelKind,
    /// Its parameters.
    pub params: Params,
    /// The inputs at the operating point.
    pub inputs_at: Inputs,
    /// The linearization (only the outputs named in `outputs` are in C and D).
    pub linear: Linear,
    /// State names and units, in the order of A's rows.
    pub states: Vec<(String, String)>,
    /// Input names and units.
    pub inputs: Vec<(String, String)>,
    /// Output names and units.
    pub outputs: Vec<(String, String)>,
    /// Outputs left out: periodic in the synchronous frame (the phase currents).
    pub omitted: Vec<String>,
}

fn unit(u: Option<&str>) -> String {
    u.unwrap_or("1").to_string()
}

fn state_name(kind: ModelKind, c: Coord) -> (String, String) {
    let fixed = |n: &str, u: &str| (n.to_string(), u.to_string());
    match c {
        Coord::CurrentD => fixed("motor.i_d", "A"),
        Coord::CurrentQ => fixed("motor.i_q", "A"),
        Coord::LoadAngle => fixed("motor.delta", "rad"),
        Coord::State(i) => variables::variables(kind)
            .find(|v| state_index(v.slot) == Some(i))
            .map(|v| (v.name.clone(), unit(v.unit)))
            .unwrap_or_else(|| (format!("x[{i}]"), "1".into())),
    }
}

/// Linearizes `kind` with `params` at its operating point (see [`linear::linearize`]), for
/// every input and every output that is time-invariant in the linearization's frame.
pub fn linearize(kind: ModelKind, params: &Params) -> Result<Named> {
    linearize_at(kind, params, &Inputs::default())
}

/// [`linearize`] with the inputs held at `inputs` (see [`linear::linearize_at`]).
pub fn linearize_at(kind: ModelKind, params: &Params, inputs_at: &Inputs) -> Result<Named> {
    let model = build::model(kind.variant(), params.clone()).map_err(|e| anyhow::anyhow!("{e}"))?;
    let inputs: Vec<_> = variables::variables(kind)
        .filter(|v| v.causality == Causality::Input)
        .filter_map(|v| input_index(v.slot).map(|i| (v, i)))
        .collect();
    // The Real outputs: a Boolean (a friction's stuck flag) changes at events only.
    let outputs: Vec<_> = variables::variables(kind)
        .filter(|v| v.causality == Causality::Output && v.ty == variables::Type::Real)
        .collect();
    let slots: Vec<Slot> = outputs.iter().map(|v| v.slot).collect();
    let select = |o: &rp_fmu::model::Outputs<rp_fmu::model::scalar::Dual>| {
        slots
            .iter()
            .map(|s| output_value(o, *s).map(|v| v.d).unwrap_or(0.0))
            .collect()
    };
    let input_ix: Vec<usize> = inputs.iter().map(|(_, i)| *i).collect();
    let mut lin = linear::linearize_at(&model, inputs_at, &input_ix, &select)
        .map_err(|e| anyhow::anyhow!("{}: {e}", kind.identifier()))?;
    let keep: Vec<usize> = (0..outputs.len()).filter(|k| !lin.periodic[*k]).collect();
    let omitted = (0..outputs.len())
        .filter(|k| lin.periodic[*k])
        .map(|k| outputs[k].name.clone())
        .collect();
    lin.c = lin.c.select_rows(&keep);
    lin.d = lin.d.select_rows(&keep);
    lin.periodic = vec![false; keep.len()];
    Ok(Named {
        kind,
        params: params.clone(),
        inputs_at: *inputs_at,
        states: lin.coords.iter().map(|c| state_name(kind, *c)).collect(),
        inputs: inputs
            .iter()
            .map(|(v, _)| (v.name.clone(), unit(v.unit)))
            .collect(),
        outputs: keep
            .iter()
            .map(|k| (outputs[*k].name.clone(), unit(outputs[*k].unit)))
            .collect(),
        omitted,
        linear: lin,
    })
}

/// Where the linearization stands, in words.
pub fn describe(n: &Named) -> String {
    let lin = &n.linear;
    match (lin.frame, lin.load_angle) {
        (Frame::Synchronous, Some(delta)) => format!(
            "{} at the synchronous steady state, supply.f = {} Hz, load angle p theta - 2 pi f t = {:.2} deg (supply-synchronous frame)",
            n.kind.identifier(),
            number(n.params.supply.f),
            delta.to_degrees()
        ),
        _ if n.kind == ModelKind::RpRobot || n.kind == ModelKind::RpAxes => {
            let p = &n.params;
            if p.rot.supply.mode == rp_fmu::model::SupplyMode::Ideal {
                format!(
                    "{} at its equilibrium with the frame turning at {:.4} rad/s (rot.supply.mode ideal, rot.supply.f = {} Hz), slider.r0 = {} m",
                    n.kind.identifier(),
                    p.synchronous_frame_speed(),
                    number(p.rot.supply.f),
                    number(p.slider.r0)
                )
            } else {
                format!(
                    "{} at its equilibrium at rest (inputs zero), slider.r0 = {} m",
                    n.kind.identifier(),
                    number(p.slider.r0)
                )
            }
        }
        _ if n.inputs_at != Inputs::default() => format!(
            "{} at its equilibrium with base.omega = {} rad/s, base.a = {} m/s2",
            n.kind.identifier(),
            number(n.inputs_at.base_omega),
            number(n.inputs_at.base_a)
        ),
        _ => format!("{} at its equilibrium (inputs zero)", n.kind.identifier()),
    }
}

/// The table of modes as text.
pub fn table(n: &Named) -> String {
    let modes = linear::modes(&n.linear.a, &n.linear.coords);
    let mut s = format!("{}\n", describe(n));
    let _ = write!(
        s,
        "{:>4}  {:>14}  {:>11}  {:>12}",
        "mode", "frequency [Hz]", "damping [-]", "natural [Hz]"
    );
    let shown = linear::parts_shown(&n.linear.coords);
    for p in &shown {
        let _ = write!(s, "  {:>8}", p.name());
    }
    s.push_str("  mostly\n");
    for (k, m) in modes.iter().enumerate() {
        let _ = write!(
            s,
            "{:>4}  {:>14.3}  {:>11.4}  {:>12.3}",
            k + 1,
            m.frequency,
            m.damping,
            m.natural
        );
        for p in &shown {
            let _ = write!(s, "  {:>7.1}%", 100.0 * m.share(*p));
        }
        let _ = writeln!(s, "  {}", where_it_lives(m));
    }
    s.push_str(
        "frequency: damped, Im(lambda) / 2 pi; participation: participation factors |v_k w_k| summed per part\n",
    );
    s
}

/// A sweep of the modes over parameter `name`.
pub struct ModeSweep {
    /// The model.
    pub kind: ModelKind,
    /// Other parameter values.
    pub set: Vec<(String, f64)>,
    /// The parameter to vary.
    pub name: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values, evenly spaced.
    pub count: usize,
    /// Draw only the oscillatory modes in the figure (the CSV has every mode): a model with many
    /// real controller poles (RPRobot's two servos) would fill the figure with them.
    pub oscillatory_only: bool,
}

/// The modes at each value of the sweep: (value, modes), and the parts the models have.
pub fn sweep_modes(s: &ModeSweep) -> Result<Vec<(f64, Vec<Mode>)>> {
    Ok(sweep_linear(s)?
        .into_iter()
        .map(|(v, m, _)| (v, m))
        .collect())
}

/// One value of a sweep: the value, the modes, the linearization's state coordinates.
type SweepPoint = (f64, Vec<Mode>, Vec<Coord>);

/// [`sweep_modes`] with each linearization's state coordinates.
fn sweep_linear(s: &ModeSweep) -> Result<Vec<SweepPoint>> {
    anyhow::ensure!(
        s.count >= 2,
        "a sweep needs at least 2 values, got {}",
        s.count
    );
    (0..s.count)
        .map(|k| {
            let value = s.from + (s.to - s.from) * k as f64 / (s.count - 1) as f64;
            let mut set = s.set.clone();
            set.retain(|(n, _)| n != &s.name);
            set.push((s.name.clone(), value));
            let (params, inputs) = operating_point(s.kind, &set)?;
            let n = linearize_at(s.kind, &params, &inputs)
                .with_context(|| format!("{} = {value}", s.name))?;
            let m = linear::modes(&n.linear.a, &n.linear.coords);
            Ok((value, m, n.linear.coords))
        })
        .collect()
}

/// Runs the sweep and writes `modes_<name>.csv` and `modes_<name>.svg` into `out`.
pub fn sweep(s: &ModeSweep, out: &Path) -> Result<(PathBuf, PathBuf)> {
    let rows = sweep_linear(s)?;
    let shown = rows
        .first()
        .map(|(_, _, c)| linear::parts_shown(c))
        .unwrap_or_else(|| PARTS.to_vec());
    let rows: Vec<(f64, Vec<Mode>)> = rows.into_iter().map(|(v, m, _)| (v, m)).collect();
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let stem = s.name.replace(['[', ']', '.'], "_");
    let mut csv = format!(
        "\"{}\",\"mode\",\"frequency [Hz]\",\"damping [-]\",\"natural [Hz]\"",
        s.name
    );
    for p in &shown {
        let _ = write!(csv, ",\"{}\"", p.name());
    }
    csv.push_str(",\"mostly\"\n");
    for (value, modes) in &rows {
        for (k, m) in modes.iter().enumerate() {
            let _ = write!(
                csv,
                "{},{},{},{},{}",
                number(*value),
                k + 1,
                number(m.frequency),
                number(m.damping),
                number(m.natural)
            );
            for p in &shown {
                let _ = write!(csv, ",{}", number(m.share(*p)));
            }
            let _ = writeln!(csv, ",\"{}\"", m.dominant().name());
        }
    }
    let csv_path = out.join(format!("modes_{stem}.csv"));
    std::fs::write(&csv_path, csv).with_context(|| format!("writing {}", csv_path.display()))?;
    let svg_path = out.join(format!("modes_{stem}.svg"));
    let drawn: Vec<(f64, Vec<Mode>)> = rows
        .iter()
        .map(|(v, m)| {
            let keep = m
                .iter()
                .filter(|m| !s.oscillatory_only || m.frequency > 0.0)
                .cloned()
                .collect();
            (*v, keep)
        })
        .collect();
    let fig = figure(s, &drawn);
    std::fs::write(&svg_path, fig.to_svg())
        .with_context(|| format!("writing {}", svg_path.display()))?;
    Ok((csv_path, svg_path))
}

/// The modes of a sweep followed from value to value: each track takes, at the next value,
/// the nearest free eigenvalue (relative distance below 0.5), so a mode keeps its line when the
/// ranking by frequency changes; a track ends when its mode disappears (two real eigenvalues
/// of an overdamped mode merging into a complex pair) and a new one starts for a mode that
/// appears.
fn tracks(rows: &[(f64, Vec<Mode>)]) -> Vec<Vec<(f64, Mode)>> {
    let mut done: Vec<Vec<(f64, Mode)>> = Vec::new();
    let mut open: Vec<Vec<(f64, Mode)>> = Vec::new();
    for (value, modes) in rows {
        let mut free: Vec<Option<&Mode>> = modes.iter().map(Some).collect();
        let mut still = Vec::new();
        for mut track in open.drain(..) {
            let last = track.last().map(|(_, m)| m.eigenvalue).unwrap_or_default();
            let best = free
                .iter()
                .enumerate()
                .filter_map(|(k, m)| m.map(|m| (k, m)))
                .map(|(k, m)| {
                    let d = (m.eigenvalue - last).norm() / m.eigenvalue.norm().max(last.norm());
                    (k, d)
                })
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match best {
                Some((k, d)) if d < 0.5 => {
                    if let Some(m) = free[k].take() {
                        track.push((*value, m.clone()));
                    }
                    still.push(track);
                }
                _ => done.push(track),
            }
        }
        still.extend(
            free.into_iter()
                .flatten()
                .map(|m| vec![(*value, m.clone())]),
        );
        open = still;
    }
    done.extend(open);
    done.sort_by(|a, b| a[0].1.natural.total_cmp(&b[0].1.natural));
    done
}

/// The part a mode lives in, or the two largest when neither holds 70 % ("currents+rotor").
pub fn where_it_lives(m: &Mode) -> String {
    let mut parts: Vec<(f64, Part)> = PARTS.iter().map(|p| (m.share(*p), *p)).collect();
    parts.sort_by(|a, b| b.0.total_cmp(&a.0));
    if parts[0].0 >= 0.7 {
        parts[0].1.name().to_string()
    } else {
        format!("{}+{}", parts[0].1.name(), parts[1].1.name())
    }
}

/// Frequency and damping of each mode against the parameter, and the frequency change of the
/// modes that live mostly in the arm (too small to see on the first panel).
fn figure(s: &ModeSweep, rows: &[(f64, Vec<Mode>)]) -> Figure {
    let mut freq = Vec::new();
    let mut damp = Vec::new();
    let mut shift = Vec::new();
    for (k, track) in tracks(rows).into_iter().enumerate() {
        // The figure has six colours: the lines after them are dashed.
        let style = |line: Series| if k < 6 { line } else { line.dashed() };
        // Named after where the mode lives at the middle of its track.
        let mid = &track[track.len() / 2].1;
        let name = format!("{} ({:.0} Hz)", where_it_lives(mid), mid.frequency);
        let x: Vec<f64> = track.iter().map(|(v, _)| *v).collect();
        freq.push(style(Series::new(
            name.clone(),
            x.clone(),
            track.iter().map(|(_, m)| m.frequency).collect(),
        )));
        damp.push(style(Series::new(
            name.clone(),
            x.clone(),
            track.iter().map(|(_, m)| m.damping).collect(),
        )));
        let f0 = track[0].1.frequency;
        if mid.dominant() == Part::Arm && f0 > 0.0 {
            shift.push(Series::new(
                name,
                x,
                track
                    .iter()
                    .map(|(_, m)| 100.0 * (m.frequency / f0 - 1.0))
                    .collect(),
            ));
        }
    }
    let mut panels = vec![
        Panel {
            y_label: "damped frequency [Hz]".into(),
            series: freq,
        },
        Panel {
            y_label: "damping ratio [-]".into(),
            series: damp,
        },
    ];
    if !shift.is_empty() {
        panels.push(Panel {
            y_label: format!("arm modes: change from {} = {} [%]", s.name, number(s.from)),
            series: shift,
        });
    }
    Figure {
        title: format!("Modes of {} against {}", s.kind.identifier(), s.name),
        x_label: match variables::variables(s.kind)
            .find(|v| v.name == s.name)
            .and_then(|v| v.unit)
        {
            Some(u) => format!("{} [{u}]", s.name),
            None => s.name.clone(),
        },
        panels,
    }
}

/// The linear analysis of the study: the RPSystem's mode tables at 30, 40 and 50 Hz
/// (`modes.md`) and its modes against the supply frequency from 10 to 60 Hz
/// (`modes_supply_f.csv`, `.svg`), into `out`; returns the files written.
pub fn study(out: &Path) -> Result<Vec<PathBuf>> {
    let kind = ModelKind::RpSystem;
    let mut md = String::from("# Coupled modes of RPSystem at the synchronous steady state\n\n");
    for f in [30.0, 40.0, 50.0] {
        let n = linearize(kind, &params_with(kind, &[("supply.f".into(), f)])?)?;
        let _ = writeln!(md, "```\n{}```\n", table(&n));
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let p = out.join("modes.md");
    std::fs::write(&p, md).with_context(|| format!("writing {}", p.display()))?;
    let s = ModeSweep {
        kind,
        set: Vec::new(),
        name: "supply.f".into(),
        from: 10.0,
        to: 60.0,
        count: 51,
        oscillatory_only: false,
    };
    let (csv, svg) = sweep(&s, out)?;
    Ok(vec![p, csv, svg])
}

fn json_matrix(m: &nalgebra::DMatrix<f64>) -> serde_json::Value {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<f64>>())
        .collect()
}

fn names(v: &[(String, String)]) -> Vec<&str> {
    v.iter().map(|(n, _)| n.as_str()).collect()
}

fn units(v: &[(String, String)]) -> Vec<&str> {
    v.iter().map(|(_, u)| u.as_str()).collect()
}

/// The JSON document of `n`: matrices as row lists, names, units and the operating point.
pub fn to_json(n: &Named) -> serde_json::Value {
    let lin = &n.linear;
    let x0: Vec<f64> = lin.operating.iter().copied().collect();
    serde_json::json!({
        "model": n.kind.identifier(),
        "description": describe(n),
        "frame": match lin.frame { Frame::Synchronous => "synchronous", Frame::Equilibrium => "equilibrium" },
        "time": lin.t,
        "load_angle": lin.load_angle,
        "states": names(&n.states),
        "state_units": units(&n.states),
        "state_operating_point": x0,
        "inputs": names(&n.inputs),
        "input_units": units(&n.inputs),
        "outputs": names(&n.outputs),
        "output_units": units(&n.outputs),
        "omitted_outputs": n.omitted,
        "A": json_matrix(&lin.a),
        "B": json_matrix(&lin.b),
        "C": json_matrix(&lin.c),
        "D": json_matrix(&lin.d),
    })
}

/// The `.npy` (format 1.0) bytes of an array with numpy type `descr`, `shape` and raw
/// little-endian `data` in C order.
fn npy(descr: &str, shape: &[usize], data: &[u8]) -> Vec<u8> {
    let dims: Vec<String> = shape.iter().map(usize::to_string).collect();
    let shape = match dims.len() {
        1 => format!("({},)", dims[0]),
        _ => format!("({})", dims.join(", ")),
    };
    let mut header = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape}, }}");
    // Magic (6) + version (2) + length (2) + header + '\n' is padded to a multiple of 64.
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(data);
    out
}

fn npy_matrix(m: &nalgebra::DMatrix<f64>) -> Vec<u8> {
    let mut data = Vec::with_capacity(8 * m.len());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            data.extend_from_slice(&m[(i, j)].to_le_bytes());
        }
    }
    npy("<f8", &[m.nrows(), m.ncols()], &data)
}

/// Strings as a numpy unicode array ('<U n', UTF-32 little-endian): np.load reads it
/// without allow_pickle.
fn npy_strings(v: &[&str]) -> Vec<u8> {
    let width = v
        .iter()
        .map(|s| s.chars().count())
        .max()
        .unwrap_or(0)
        .max(1);
    let mut data = Vec::new();
    for s in v {
        let mut k = 0;
        for c in s.chars() {
            data.extend_from_slice(&(c as u32).to_le_bytes());
            k += 1;
        }
        data.extend(std::iter::repeat_n(0u8, 4 * (width - k)));
    }
    npy(&format!("<U{width}"), &[v.len()], &data)
}

/// Writes `n` as an `.npz` (a zip of `.npy` arrays): A, B, C, D, states, inputs, outputs and
/// x0, the operating point in the states' coordinates.
pub fn write_npz(n: &Named, path: &Path) -> Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    let lin = &n.linear;
    let x0: Vec<u8> = lin.operating.iter().flat_map(|v| v.to_le_bytes()).collect();
    let arrays: [(&str, Vec<u8>); 8] = [
        ("A", npy_matrix(&lin.a)),
        ("B", npy_matrix(&lin.b)),
        ("C", npy_matrix(&lin.c)),
        ("D", npy_matrix(&lin.d)),
        ("states", npy_strings(&names(&n.states))),
        ("inputs", npy_strings(&names(&n.inputs))),
        ("outputs", npy_strings(&names(&n.outputs))),
        ("x0", npy("<f8", &[lin.operating.len()], &x0)),
    ];
    for (name, bytes) in arrays {
        zip.start_file(format!("{name}.npy"), options)?;
        zip.write_all(&bytes)?;
    }
    zip.finish()?;
    Ok(())
}

/// Writes `n` to `path`: `.npz` by that extension, else JSON.
pub fn write(n: &Named, path: &Path) -> Result<()> {
    if path.extension().is_some_and(|e| e == "npz") {
        write_npz(n, path)
    } else {
        let text = serde_json::to_string_pretty(&to_json(n))?;
        std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
    }
}
