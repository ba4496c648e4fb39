//! Two FMUs co-simulated through the C ABI by a fixed-step master, the way any master would
//! couple them: a drive and the arm it carries, the connections data ([`Coupling`]) named by
//! the caller; and a plant with a controller connected by their variables' names
//! ([`closed_loop`]). This module knows no model.

use crate::importer::{self, Fmu, Instance, Recorder, StartValues, Table};
use anyhow::{Context, Result};

/// How a drive and the arm are connected: (from, to) pairs of variable names.
#[derive(Clone, Debug)]
pub struct Coupling {
    /// Drive outputs that depend on its state only, to the arm's inputs the arm's outputs
    /// depend on (the frame's rate): sent first.
    pub to_arm_first: &'static [(&'static str, &'static str)],
    /// Arm outputs (functions of its state and of the inputs above) to drive inputs.
    pub to_drive: &'static [(&'static str, &'static str)],
    /// Drive outputs that depend directly on those inputs (the accelerations) to the arm:
    /// sent last.
    pub to_arm: &'static [(&'static str, &'static str)],
    /// The arm's calculated parameters to the drive's payload parameters (in initialization
    /// mode).
    pub parameters: &'static [(&'static str, &'static str)],
}

/// Options of [`cosimulate`]; None takes the drive's DefaultExperiment.
#[derive(Clone, Debug, Default)]
pub struct CosimOptions {
    /// Start time [s].
    pub start: Option<f64>,
    /// Stop time [s].
    pub stop: Option<f64>,
    /// Communication step [s].
    pub step: Option<f64>,
    /// Relative tolerance passed to both FMUs.
    pub tolerance: Option<f64>,
    /// Start values of the drive.
    pub drive_start_values: StartValues,
    /// Start values of the arm.
    pub arm_start_values: StartValues,
    /// Turn the FMUs' debug logging on and print every message.
    pub logging: bool,
}

/// Adds to each list the other's values for parameters that both FMUs have and that the list
/// does not set itself, so a shared physical parameter cannot differ between the two.
fn share_parameters(drive: &Fmu, arm: &Fmu, opts: &CosimOptions) -> (StartValues, StartValues) {
    let shared = |own: &[(String, f64)], other: &[(String, f64)], fmu: &Fmu| {
        let mut out = own.to_vec();
        for (name, value) in other {
            let is_param = fmu
                .model()
                .variable(name)
                .is_some_and(|v| v.causality == "parameter");
            if is_param && !own.iter().any(|(n, _)| n == name) {
                out.push((name.clone(), *value));
            }
        }
        out
    };
    (
        shared(&opts.drive_start_values, &opts.arm_start_values, drive),
        shared(&opts.arm_start_values, &opts.drive_start_values, arm),
    )
}

/// Sends the drive's state outputs the arm's outputs depend on, then the arm's reaction to
/// the drive, then the drive's accelerations (which depend on that reaction directly, so they
/// are read after setting it) to the arm.
fn exchange(c: &Coupling, drive: &mut Instance, arm: &mut Instance) -> Result<()> {
    for (from, to) in c.to_arm_first {
        let v = drive.get_real(*from)?;
        arm.set_real(*to, v)?;
    }
    for (from, to) in c.to_drive {
        let v = arm.get_real(*from)?;
        drive.set_real(*to, v)?;
    }
    for (from, to) in c.to_arm {
        let v = drive.get_real(*from)?;
        arm.set_real(*to, v)?;
    }
    Ok(())
}

/// Co-simulates the `drive` FMU with the `arm` FMU as `coupling` connects them: the arm's
/// calculated parameters go to the drive in initialization mode, then at every communication
/// point the three groups of connections in their order. Records every output of both at the
/// start and after each communication step (columns prefixed `drive.`/`arm.` only if their
/// names clash).
pub fn cosimulate(
    drive_fmu: &Fmu,
    arm_fmu: &Fmu,
    coupling: &Coupling,
    opts: &CosimOptions,
) -> Result<Table> {
    let pairs = coupling
        .to_arm_first
        .iter()
        .chain(coupling.to_arm)
        .map(|(d, a)| (*d, *a))
        .chain(
            coupling
                .to_drive
                .iter()
                .chain(coupling.parameters)
                .map(|(a, d)| (*d, *a)),
        );
    for (d, a) in pairs {
        for (fmu, n) in [(&drive_fmu, d), (&arm_fmu, a)] {
            fmu.model()
                .require(n)
                .context("these FMUs cannot be coupled as drive and arm")?;
        }
    }
    let (start, stop, h, tol) = importer::experiment(
        drive_fmu.model(),
        opts.start,
        opts.stop,
        opts.step,
        opts.tolerance,
    );
    let steps = importer::grid(start, stop, h)?;
    let (drive_values, arm_values) = share_parameters(drive_fmu, arm_fmu, opts);

    let drive_out: Vec<String> = drive_fmu
        .model()
        .outputs()
        .map(|v| v.name.clone())
        .collect();
    let arm_out: Vec<String> = arm_fmu.model().outputs().map(|v| v.name.clone()).collect();
    let drive_rec = Recorder::new(drive_fmu.model(), &drive_out)?;
    let arm_rec = Recorder::new(arm_fmu.model(), &arm_out)?;
    let clash = drive_out.iter().any(|n| arm_out.contains(n));
    let names: Vec<String> = if clash {
        drive_out
            .iter()
            .map(|n| format!("drive.{n}"))
            .chain(arm_out.iter().map(|n| format!("arm.{n}")))
            .collect()
    } else {
        drive_out.iter().chain(&arm_out).cloned().collect()
    };

    let mut drive = drive_fmu.instantiate("drive", opts.logging)?;
    let mut arm = arm_fmu.instantiate("arm", opts.logging)?;
    for (inst, values) in [(&mut drive, &drive_values), (&mut arm, &arm_values)] {
        if opts.logging {
            inst.set_debug_logging(true, &[])?;
        }
        inst.setup_experiment(tol, start, Some(stop))?;
        importer::set_start_values(inst, values)
            .with_context(|| format!("start values of {}", inst.name()))?;
    }
    drive.enter_initialization_mode()?;
    arm.enter_initialization_mode()?;
    // The residual mass (and moments) are known once the arm's parameters are fixed, i.e. in
    // initialization mode; the payload is a fixed parameter, still settable until the drive
    // exits it.
    for (from, to) in coupling.parameters {
        let v = arm.get_real(*from)?;
        drive
            .set_real(*to, v)
            .with_context(|| format!("passing the arm's {from} to the drive's {to}"))?;
    }
    exchange(coupling, &mut drive, &mut arm).context("coupling at initialization")?;
    drive.exit_initialization_mode()?;
    arm.exit_initialization_mode()?;

    let mut table = Table::new(names);
    let mut record = |t: f64, drive: &mut Instance, arm: &mut Instance| -> Result<()> {
        let mut row = drive_rec.read(drive)?;
        row.extend(arm_rec.read(arm)?);
        table.push(t, &row);
        Ok(())
    };
    for (k, (t, step)) in steps.iter().enumerate() {
        exchange(coupling, &mut drive, &mut arm).with_context(|| format!("coupling at t = {t}"))?;
        record(*t, &mut drive, &mut arm)?;
        drive
            .do_step(*t, *step)
            .with_context(|| format!("drive, communication step {k}"))?;
        arm.do_step(*t, *step)
            .with_context(|| format!("arm, communication step {k}"))?;
    }
    exchange(coupling, &mut drive, &mut arm).with_context(|| format!("coupling at t = {stop}"))?;
    record(stop, &mut drive, &mut arm)?;
    drive.terminate()?;
    arm.terminate()?;
    Ok(table)
}

/// Options of [`closed_loop`]; None takes the controller's DefaultExperiment (its stepSize is
/// its sample time).
#[derive(Clone, Debug, Default)]
pub struct LoopOptions {
    /// Start time [s].
    pub start: Option<f64>,
    /// Stop time [s].
    pub stop: Option<f64>,
    /// Communication step [s].
    pub step: Option<f64>,
    /// Relative tolerance passed to the plant.
    pub tolerance: Option<f64>,
    /// Start values of the plant.
    pub plant_start_values: StartValues,
    /// Start values of the controller.
    pub controller_start_values: StartValues,
    /// Rectangular pulses on inputs of the plant (a hammer's tip force), set at every
    /// communication point before the step.
    pub pulses: Vec<Pulse>,
    /// FMI 3.0: drive the controller's input clock in Event Mode (instead of letting it sample
    /// on its own grid inside its steps); the communication step must be its sample time.
    pub clocked: bool,
    /// Turn the FMUs' debug logging on and print every message.
    pub logging: bool,
}

/// A rectangular pulse on a plant input: `value` from `t0` for `duration` [s], else 0; a
/// communication point t within [t0, t0 + duration) (to 1e-9 s) holds the value over its step.
#[derive(Clone, Debug, PartialEq)]
pub struct Pulse {
    /// The plant input.
    pub input: String,
    /// Its value during the pulse.
    pub value: f64,
    /// Start [s].
    pub t0: f64,
    /// Length [s].
    pub duration: f64,
}

impl Pulse {
    /// The input's value at the communication point `t`.
    pub fn at(&self, t: f64) -> f64 {
        if t >= self.t0 - 1e-9 && t < self.t0 + self.duration - 1e-9 {
            self.value
        } else {
            0.0
        }
    }
}

/// Co-simulates a plant FMU with a controller FMU whose inputs and outputs carry the names
/// of the plant's variables they connect to: every controller input takes the plant output
/// of its name, every controller output drives the plant input of its name. A fixed-step
/// Jacobi master: at each communication point the controller's inputs are set from the
/// plant's outputs, (clocked) the controller's clock ticks, the plant's inputs are set from
/// the controller's outputs, then both step. The controller's outputs depend on its state
/// only (strictly proper), so the order cannot matter. Records every output of both at the
/// start and after each step.
pub fn closed_loop(plant_fmu: &Fmu, ctrl_fmu: &Fmu, opts: &LoopOptions) -> Result<Table> {
    run_loop(plant_fmu, Some(ctrl_fmu), opts)
}

/// The plant of [`closed_loop`] alone, through the same master (its start values, pulses and
/// communication points; the step defaults to the plant's DefaultExperiment): the open loop
/// to compare the closed one with.
pub fn plant_only(plant_fmu: &Fmu, opts: &LoopOptions) -> Result<Table> {
    run_loop(plant_fmu, None, opts)
}

fn run_loop(plant_fmu: &Fmu, ctrl_fmu: Option<&Fmu>, opts: &LoopOptions) -> Result<Table> {
    use crate::importer::VarType;
    let cmd = ctrl_fmu.map(|c| c.model());
    let (reads, drives): (Vec<String>, Vec<String>) = match cmd {
        Some(cmd) => (
            cmd.variables
                .iter()
                .filter(|v| v.causality == "input" && v.ty == VarType::Real)
                .map(|v| v.name.clone())
                .collect(),
            cmd.outputs().map(|v| v.name.clone()).collect(),
        ),
        None => (Vec::new(), Vec::new()),
    };
    for name in &reads {
        let v = plant_fmu
            .model()
            .require(name)
            .context("the controller reads a signal the plant does not have")?;
        anyhow::ensure!(
            v.causality == "output",
            "the controller reads {name}, which is no output of the plant"
        );
    }
    for name in &drives {
        let v = plant_fmu
            .model()
            .require(name)
            .context("the controller drives a signal the plant does not have")?;
        anyhow::ensure!(
            v.causality == "input",
            "the controller drives {name}, which is no input of the plant"
        );
    }
    let clock = cmd.and_then(|cmd| {
        cmd.variables
            .iter()
            .find(|v| v.causality == "input" && v.ty == VarType::Other("Clock"))
            .map(|v| v.vr)
    });
    let clocked = opts.clocked && clock.is_some();
    anyhow::ensure!(
        !opts.clocked || clocked,
        "the controller declares no input clock to drive"
    );
    let (start, stop, h, tol) = importer::experiment(
        cmd.unwrap_or(plant_fmu.model()),
        opts.start,
        opts.stop,
        opts.step,
        opts.tolerance,
    );
    let steps = importer::grid(start, stop, h)?;

    let plant_out: Vec<String> = plant_fmu
        .model()
        .outputs()
        .map(|v| v.name.clone())
        .collect();
    let plant_rec = Recorder::new(plant_fmu.model(), &plant_out)?;
    let ctrl_rec = match cmd {
        Some(cmd) => Some(Recorder::new(cmd, &drives)?),
        None => None,
    };
    let names: Vec<String> = plant_out.iter().chain(&drives).cloned().collect();

    let mut plant = plant_fmu.instantiate("plant", opts.logging)?;
    let mut ctrl = match ctrl_fmu {
        Some(c) => Some(c.instantiate_with_events("controller", opts.logging, clocked)?),
        None => None,
    };
    {
        let mut all: Vec<(&mut Instance, &StartValues)> =
            vec![(&mut plant, &opts.plant_start_values)];
        if let Some(c) = ctrl.as_mut() {
            all.push((c, &opts.controller_start_values));
        }
        for (inst, values) in all {
            if opts.logging {
                inst.set_debug_logging(true, &[])?;
            }
            inst.setup_experiment(tol, start, Some(stop))?;
            importer::set_start_values(inst, values)
                .with_context(|| format!("start values of {}", inst.name()))?;
        }
    }
    plant.enter_initialization_mode()?;
    if let Some(c) = ctrl.as_mut() {
        c.enter_initialization_mode()?;
    }
    plant.exit_initialization_mode()?;
    if let Some(c) = ctrl.as_mut() {
        c.exit_initialization_mode()?;
    }

    let mut table = Table::new(names);
    let exchange = |t: f64, plant: &mut Instance, ctrl: Option<&mut Instance>| -> Result<()> {
        if let Some(ctrl) = ctrl {
            for name in &reads {
                let v = plant.get_real(name.as_str())?;
                ctrl.set_real(name.as_str(), v)?;
            }
            if let (true, Some(c)) = (clocked, clock) {
                ctrl.clock_tick(c)?;
            }
            for name in &drives {
                let v = ctrl.get_real(name.as_str())?;
                plant.set_real(name.as_str(), v)?;
            }
        }
        for p in &opts.pulses {
            plant.set_real(p.input.as_str(), p.at(t))?;
        }
        Ok(())
    };
    let mut record = |t: f64, plant: &mut Instance, ctrl: Option<&mut Instance>| -> Result<()> {
        let mut row = plant_rec.read(plant)?;
        if let (Some(rec), Some(ctrl)) = (&ctrl_rec, ctrl) {
            row.extend(rec.read(ctrl)?);
        }
        table.push(t, &row);
        Ok(())
    };
    for (k, (t, step)) in steps.iter().enumerate() {
        exchange(*t, &mut plant, ctrl.as_mut()).with_context(|| format!("coupling at t = {t}"))?;
        record(*t, &mut plant, ctrl.as_mut())?;
        plant
            .do_step(*t, *step)
            .with_context(|| format!("plant, communication step {k}"))?;
        if let Some(c) = ctrl.as_mut() {
            c.do_step(*t, *step)
                .with_context(|| format!("controller, communication step {k}"))?;
        }
    }
    // The last point as every other: a clocked controller's output changes at its tick.
    exchange(stop, &mut plant, ctrl.as_mut()).with_context(|| format!("coupling at t = {stop}"))?;
    record(stop, &mut plant, ctrl.as_mut())?;
    plant.terminate()?;
    if let Some(c) = ctrl.as_mut() {
        c.terminate()?;
    }
    Ok(table)
}
