//! An FMI 2.0 and FMI 3.0 importer: it reads `.fmu` archives from strangers with limits, reads
//! their model descriptions, loads their binaries and drives their instances through the C ABI,
//! as any importer would. It knows the standards ([`fmi_sys`]), not the models: nothing here
//! depends on `rp-fmu`, so a model's FMU is tested here exactly as a foreign one.
//!
//! The modules, from the bottom up (each uses only those before it):
//! - [`standard`]: FMI 2.0 or 3.0, their functions and platform folders;
//! - [`archive`]: unpacking an archive with limits, before anything of it is trusted;
//! - [`description`]: the model description of either standard, read into one form;
//! - [`log`]: what an FMU says back (statuses, the logger callbacks);
//! - [`library`]: the binary's functions, resolved by their C names;
//! - [`instance`]: one instance of either standard, its calls checked and logged;
//! - [`run`]: the standard run (start values, a grid, a recorded table);
//! - [`importer`]: loading an FMU (archive, description, binary) and the one path to all of it;
//! - [`cosim`]: two FMUs co-simulated by a fixed-step master.

#![warn(missing_docs)]

pub mod archive;
pub mod cosim;
pub mod description;
pub mod importer;
pub mod instance;
pub mod library;
pub mod log;
pub mod run;
pub mod standard;

pub use standard::Standard;
