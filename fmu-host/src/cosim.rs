//! Two FMUs, a drive and the arm it carries, co-simulated through the C ABI by a fixed-step
//! master, the way any master would couple them: the connections are data ([`Coupling`]),
//! named by the caller; this module knows no model.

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
