//! RPController's variables: a table made from the controller design the process runs, in the
//! same [`Variable`] rows as the plant models' (so the FMI layers serve it and fmu-build writes
//! its descriptions and documentation alike), numbered on its own:
//!
//! | vr | variable |
//! |---|---|
//! | 0 | time |
//! | 1 | `controller.T_s`, the sample time (a constant: the matrices are designed for it) |
//! | 2 | `controller.u_max`, the output limit (parameter) |
//! | 100 + i | input i, named as the plant output it reads (`arm.strain_root`) |
//! | 200 + j | output j, named as the plant input it drives (`servo.i_q_ff`) |
//! | 1000 + k | `controller.A[i,j]`, k = (i - 1) n + j - 1 (parameters; FMI 3.0: one n x n array) |
//! | 2000 + k | `controller.B[i,j]` (n x inputs) |
//! | 3000 + k | `controller.C[i,j]` (outputs x n) |
//! | 4000 + i | `controller.x[i]`, the discrete state (local) |
//!
//! FMI 3.0 adds the input clock `controller.sample` ([`CLOCK_VR`]) of constant interval T_s.
//!
//! The design is the one [`install`] put in place before the first use (the FMU installs the
//! design in its resources at instantiation; `fmu-build controller` the file it packs), else
//! the built-in default ([`Design::default_design`]). One process runs one design: a second,
//! different one is refused.

use super::{Causality, Slot, Type, Variability, Variable, CONTROLLER, UNITS};
use crate::model::controller::Design;
use std::sync::OnceLock;

/// Value reference of the FMI 3.0 input clock that triggers the samples.
pub const CLOCK_VR: u32 = 5000;
/// Name of the FMI 3.0 input clock.
pub const CLOCK_NAME: &str = "controller.sample";

static DESIGN: OnceLock<(Design, String)> = OnceLock::new();

/// The design this process runs (the default unless [`install`] came first).
pub fn design() -> &'static Design {
    &installed().0
}

/// The design file's text of the design this process runs (what an FMU packs as its
/// resources' `controller.json`).
pub fn source() -> &'static str {
    &installed().1
}

fn installed() -> &'static (Design, String) {
    DESIGN.get_or_init(|| {
        (
            Design::default_design().clone(),
            crate::model::controller::DEFAULT_DESIGN.to_string(),
        )
    })
}

/// Reads the design file text `text` and makes it the process's design ([`install`]).
pub fn install_text(text: &str) -> Result<(), String> {
    install(Design::parse(text)?, text)
}

/// Makes `d` (read from `text`) the process's design. Refused if another design is in place
/// already (a first [`design`] call installs the default) or if a signal's unit is not one of
/// [`UNITS`].
pub fn install(d: Design, text: &str) -> Result<(), String> {
    for s in d.inputs.iter().chain(&d.outputs) {
        if unit(&s.unit).is_none() {
            return Err(format!(
                "signal {}: unit {:?} is not one of the project's units",
                s.name, s.unit
            ));
        }
    }
    let (current, _) = DESIGN.get_or_init(|| (d.clone(), text.to_string()));
    if *current == d {
        Ok(())
    } else {
        Err(format!(
            "this process runs controller design {:?} ({}) already: one design per process",
            current.name, current.description
        ))
    }
}

/// The unit named `name` in the table's units (None: not one of them; "" is no unit).
fn unit(name: &str) -> Option<Option<&'static str>> {
    if name.is_empty() {
        return Some(None);
    }
    UNITS.iter().find(|u| u.name == name).map(|u| Some(u.name))
}

fn row(
    vr: u32,
    name: String,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    slot: Slot,
    description: String,
) -> Variable {
    Variable {
        vr,
        name,
        ty: Type::Real,
        causality,
        variability,
        unit,
        display_unit: None,
        description,
        min: None,
        max: None,
        slot,
        models: CONTROLLER,
    }
}

/// The unit of the outputs when they share one (the limit's unit), else none.
fn output_unit(d: &Design) -> Option<&'static str> {
    let first = &d.outputs[0].unit;
    if d.outputs.iter().all(|s| &s.unit == first) {
        unit(first).flatten()
    } else {
        None
    }
}

fn build(d: &Design) -> Vec<Variable> {
    let (n, ny, nu) = (d.n(), d.inputs.len(), d.outputs.len());
    let mut v = vec![
        row(
            0,
            "time".into(),
            Causality::Independent,
            Variability::Continuous,
            Some("s"),
            Slot::Time,
            "Simulation time".into(),
        ),
        row(
            1,
            "controller.T_s".into(),
            Causality::Local,
            Variability::Constant,
            Some("s"),
            Slot::ControllerTs,
            "Sample time: the inputs are sampled and the outputs change every T_s (the matrices are designed for it)".into(),
        ),
        row(
            2,
            "controller.u_max".into(),
            Causality::Parameter,
            Variability::Fixed,
            output_unit(d),
            Slot::ControllerUMax,
            "Output limit: each output is held within +-u_max (the drive's current limit)".into(),
        ),
    ];
    for (i, s) in d.inputs.iter().enumerate() {
        v.push(row(
            100 + i as u32,
            s.name.clone(),
            Causality::Input,
            Variability::Continuous,
            unit(&s.unit).flatten(),
            Slot::ControllerInput(i),
            format!(
                "Measured signal {}: connect the plant's output {}",
                i + 1,
                s.name
            ),
        ));
    }
    for (j, s) in d.outputs.iter().enumerate() {
        v.push(row(
            200 + j as u32,
            s.name.clone(),
            Causality::Output,
            Variability::Discrete,
            unit(&s.unit).flatten(),
            Slot::ControllerOutput(j),
            format!(
                "Controller output {} (u = C x, within +-u_max): connect to the plant's input {}",
                j + 1,
                s.name
            ),
        ));
    }
    let matrix = |v: &mut Vec<Variable>, base: u32, m: char, rows: usize, cols: usize| {
        for i in 0..rows {
            for j in 0..cols {
                let k = i * cols + j;
                let slot = match m {
                    'A' => Slot::ControllerA(k),
                    'B' => Slot::ControllerB(k),
                    _ => Slot::ControllerC(k),
                };
                v.push(row(
                    base + k as u32,
                    format!("controller.{m}[{},{}]", i + 1, j + 1),
                    Causality::Parameter,
                    Variability::Fixed,
                    None,
                    slot,
                    format!(
                        "{m}[{},{}] of x[k+1] = A x[k] + B y[k], u[k] = C x[k]",
                        i + 1,
                        j + 1
                    ),
                ));
            }
        }
    };
    matrix(&mut v, 1000, 'A', n, n);
    matrix(&mut v, 2000, 'B', n, ny);
    matrix(&mut v, 3000, 'C', nu, n);
    for i in 0..n {
        v.push(row(
            4000 + i as u32,
            format!("controller.x[{}]", i + 1),
            Causality::Local,
            Variability::Discrete,
            None,
            Slot::ControllerState(i),
            format!(
                "Controller state {} (discrete; changes at the samples)",
                i + 1
            ),
        ));
    }
    v
}

/// RPController's variables, ordered by value reference.
pub fn table() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(|| build(design()))
}

/// RPController's variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    static INDEX: OnceLock<Vec<Option<usize>>> = OnceLock::new();
    let index = INDEX.get_or_init(|| {
        let t = table();
        let max = t.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
        let mut index = vec![None; max + 1];
        for (k, v) in t.iter().enumerate() {
            index[v.vr as usize] = Some(k);
        }
        index
    });
    index
        .get(vr as usize)
        .copied()
        .flatten()
        .map(|k| &table()[k])
}

/// The start value of a controller parameter or constant slot, from the design.
pub fn start(slot: Slot) -> Option<f64> {
    let d = design();
    Some(match slot {
        Slot::ControllerTs => d.t_s,
        Slot::ControllerUMax => d.u_max,
        Slot::ControllerA(k) => *d.a.get(k)?,
        Slot::ControllerB(k) => *d.b.get(k)?,
        Slot::ControllerC(k) => *d.c.get(k)?,
        _ => return None,
    })
}
