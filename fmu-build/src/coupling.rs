//! How the RP FMUs connect in a master: the contract between a drive (RPDrive or RPAxes) and
//! FlexibleArm, as pairs of variable names. The one place where variable names are stated
//! outside the variable table; fmu-host's master ([`fmu_host::cosim`]) and the SSP packages
//! ([`crate::ssp`]) connect by it.

use anyhow::{Context, Result};
use fmu_host::cosim::{self, CosimOptions, Coupling};
use fmu_host::importer::{Fmu, Table};
use std::path::Path;

/// Arm output: the force of the arm on its base.
pub const ARM_FORCE: &str = "arm.F_base";
/// Drive input that takes [`ARM_FORCE`].
pub const DRIVE_FORCE: &str = "slider.F_arm";
/// Drive output: the slider acceleration (direct feedthrough of [`DRIVE_FORCE`]).
pub const DRIVE_ACCEL: &str = "slider.a";
/// Arm input that takes [`DRIVE_ACCEL`].
pub const ARM_ACCEL: &str = "base.a";
/// Arm calculated parameter: the mass that moves rigidly with the base.
pub const ARM_RESIDUAL_MASS: &str = "arm.m_residual";
/// Drive parameter that takes [`ARM_RESIDUAL_MASS`].
pub const DRIVE_PAYLOAD: &str = "slider.m_payload";

/// RPDrive and FlexibleArm: the arm's base force to the slider, the slider's acceleration
/// to the arm's base, the arm's residual mass as the payload.
pub fn translational() -> Coupling {
    Coupling {
        to_arm_first: &[],
        to_drive: &[(ARM_FORCE, DRIVE_FORCE)],
        to_arm: &[(DRIVE_ACCEL, ARM_ACCEL)],
        parameters: &[(ARM_RESIDUAL_MASS, DRIVE_PAYLOAD)],
    }
}

/// RPAxes and FlexibleArm (docs/robot.md): the frame's rate to the arm; the arm's
/// reaction on its root (force along and across the arm, moment, the state-dependent
/// inertia) to the drive; the base's accelerations in the turning frame to the arm; the
/// arm's rigid share as the payload.
pub fn robot() -> Coupling {
    Coupling {
        to_arm_first: &[("rot.omega", "base.omega")],
        to_drive: &[
            (ARM_FORCE, DRIVE_FORCE),
            ("arm.F_axial", "slider.F_arm_y"),
            ("arm.M_base", "rot.M_arm"),
            ("arm.I_xy", "payload.I_xy"),
            ("arm.I_yy", "payload.I_yy"),
            ("arm.I_xa", "payload.I_xa"),
            ("arm.I_ya", "payload.I_ya"),
            ("arm.I_aa", "payload.I_aa"),
        ],
        to_arm: &[
            ("slider.a_x", ARM_ACCEL),
            ("slider.a_y", "base.a_y"),
            ("rot.alpha", "base.alpha"),
        ],
        parameters: &[
            (ARM_RESIDUAL_MASS, DRIVE_PAYLOAD),
            ("arm.m", "payload.m"),
            ("arm.s_residual", "payload.s"),
            ("arm.J_residual", "payload.J"),
        ],
    }
}

/// The coupling of the drive model `identifier` with the arm.
pub fn for_drive(identifier: &str) -> Result<Coupling> {
    match identifier {
        "RPDrive" => Ok(translational()),
        "RPAxes" => Ok(robot()),
        other => anyhow::bail!(
            "{other} cannot be coupled as the drive of FlexibleArm: the drive is RPDrive or RPAxes"
        ),
    }
}

/// Co-simulates the drive FMU at `drive_path` (RPDrive or RPAxes) with the arm FMU at
/// `arm_path` as [`for_drive`] connects them: the drive's payload is the arm's rigid share,
/// the arm's reaction drives the slider (and the frame) and the base's accelerations drive the
/// arm.
pub fn cosimulate(drive_path: &Path, arm_path: &Path, opts: &CosimOptions) -> Result<Table> {
    let drive = Fmu::load(drive_path).context("loading the drive FMU")?;
    let arm = Fmu::load(arm_path).context("loading the arm FMU")?;
    let coupling = for_drive(&drive.model().model_identifier)?;
    cosim::cosimulate(&drive, &arm, &coupling, opts)
}
