//! Builds, packages, checks and runs the RP manipulator FMUs.
//!
//! Everything a `modelDescription.xml` states comes from [`rp_fmu::variables`] and
//! [`rp_fmu::fmi2::description`]; this crate only writes it down ([`xml`]), packs it with the
//! binary ([`package`]), links it portably ([`portable`]), checks the binary's exports
//! ([`symbols`]) and what it needs of the system ([`dependencies`]) and runs the result through
//! the C ABI like any other importer would ([`importer`], [`cosim`]).

#![warn(missing_docs)]

pub mod cosim;
pub mod crosscheck;
pub mod dependencies;
pub mod experiments;
pub mod importer;
pub mod modes;
pub mod package;
pub mod pipeline;
pub mod plot;
pub mod portable;
pub mod servo_study;
pub mod ssp;
pub mod sweep;
pub mod symbols;
pub mod xml;
pub mod xml3;

pub use pipeline::build;
