//! Builds, packages, checks and runs the RP manipulator FMUs.
//!
//! It stands on two crates: `rp-fmu` (the model and its variable table, which the packaging
//! writes into the model descriptions) and `fmu-host` (the importer, which loads and runs
//! every FMU this tool touches through the C ABI, as any other importer would).
//!
//! The parts, from the bottom up (a part uses only those below it):
//! - [`plot`]: SVG figures; [`coupling`]: how the RP FMUs connect in a master;
//! - [`packaging`]: compiling, linking, checking and packaging the FMUs; everything a model
//!   description states comes from [`rp_fmu::variables`] and is only written down here;
//! - [`analysis`] and [`ssp`]: linear analysis, the cross-check tree, SSP packages;
//! - [`study`]: parameter sweeps, the study's experiments and figures;
//! - `main.rs`: the command line, which only parses arguments and calls into the parts.

#![warn(missing_docs)]

pub mod analysis;
pub mod coupling;
pub mod packaging;
pub mod plot;
pub mod ssp;
pub mod study;
