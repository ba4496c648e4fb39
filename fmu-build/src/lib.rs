//! Builds, packages, checks and runs the RP manipulator FMUs.
//!
//! Everything a `modelDescription.xml` states comes from [`rp_fmu::variables`] and
//! [`rp_fmu::fmi2::description`]; this crate only writes it down ([`xml`]), packs it with the
//! binary ([`package`]), checks the binary's exports ([`symbols`]) and runs the result through
//! the C ABI like any other importer would ([`importer`], [`cosim`]).

#![warn(missing_docs)]

pub mod cosim;
pub mod crosscheck;
pub mod experiments;
pub mod importer;
pub mod package;
pub mod pipeline;
pub mod plot;
pub mod ssp;
pub mod symbols;
pub mod xml;
pub mod xml3;

pub use pipeline::build;
