//! The export check: the binary's dynamic symbol table must hold exactly the FMI 2.0 API.
//!
//! FMI 2.0 §2.3 requires every function to be exported, even for capabilities the FMU does
//! not declare (model exchange here), so an importer's `dlsym` of any of them succeeds.

use anyhow::{bail, Context, Result};
use object::{Object, ObjectSymbol, SymbolKind};
use std::path::Path;

/// The 25 functions common to both interface types (FMI 2.0 §2.1).
pub const COMMON: [&str; 25] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
];

/// The 9 co-simulation functions (FMI 2.0 §4.2).
pub const CO_SIMULATION: [&str; 9] = [
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The 10 model-exchange functions (FMI 2.0 §3.2).
pub const MODEL_EXCHANGE: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// All 44 functions an FMI 2.0 binary exports.
pub fn required() -> impl Iterator<Item = &'static str> {
    COMMON
        .into_iter()
        .chain(CO_SIMULATION)
        .chain(MODEL_EXCHANGE)
}

/// Defined dynamic symbols that a linker, not the project's code, puts into a shared object.
///
/// A Rust cdylib is linked with a version script that exports only `#[no_mangle]` items, so
/// rustc itself adds nothing (checked on this toolchain: `rust_eh_personality`, the allocator
/// shims and std's symbols are all local). GNU ld defines these few in some configurations;
/// they name section bounds, are not code anyone calls, and are accepted (and reported).
pub const TOOLCHAIN_SYMBOLS: &[&str] = &["_init", "_fini", "_edata", "_end", "__bss_start"];

/// The exported dynamic symbols of a binary, sorted.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Exports {
    /// Defined functions whose name starts with `fmi2`.
    pub fmi2_functions: Vec<String>,
    /// Defined symbols starting with `fmi2` that are not functions (data, say).
    pub fmi2_other: Vec<String>,
    /// Other defined symbols from [`TOOLCHAIN_SYMBOLS`].
    pub toolchain: Vec<String>,
    /// Every other defined symbol.
    pub foreign: Vec<String>,
}

/// What [`check`] found wrong or notable, sorted.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Report {
    /// The exported symbols.
    pub exports: Exports,
    /// FMI functions that are not exported.
    pub missing: Vec<String>,
    /// Exported `fmi2*` symbols that are not FMI 2.0 functions (or not functions at all).
    pub extra: Vec<String>,
}

impl Report {
    /// Whether the exports are exactly the FMI 2.0 API (toolchain symbols aside).
    pub fn is_ok(&self) -> bool {
        self.missing.is_empty() && self.extra.is_empty() && self.exports.foreign.is_empty()
    }
}

/// Reads the defined, globally visible symbols of the ELF shared object's dynamic table.
pub fn exports(data: &[u8]) -> Result<Exports> {
    let file = object::File::parse(data).context("not an object file")?;
    if file.format() != object::BinaryFormat::Elf {
        bail!("not an ELF file but {:?}", file.format());
    }
    let mut out = Exports::default();
    for sym in file.dynamic_symbols() {
        // Undefined entries are imports (libc and the like), local ones are invisible to dlsym.
        if sym.is_undefined() || !sym.is_global() {
            continue;
        }
        let name = sym
            .name()
            .context("a dynamic symbol name is not UTF-8")?
            .to_string();
        if name.is_empty() {
            continue;
        }
        if name.starts_with("fmi2") {
            if sym.kind() == SymbolKind::Text {
                out.fmi2_functions.push(name);
            } else {
                out.fmi2_other.push(name);
            }
        } else if TOOLCHAIN_SYMBOLS.contains(&name.as_str()) {
            out.toolchain.push(name);
        } else {
            out.foreign.push(name);
        }
    }
    for list in [
        &mut out.fmi2_functions,
        &mut out.fmi2_other,
        &mut out.toolchain,
        &mut out.foreign,
    ] {
        list.sort();
        list.dedup();
    }
    Ok(out)
}

/// Compares a binary's exports with the FMI 2.0 API.
pub fn report(data: &[u8]) -> Result<Report> {
    let exports = exports(data)?;
    let missing = required()
        .filter(|f| !exports.fmi2_functions.iter().any(|e| e == f))
        .map(String::from)
        .collect();
    let mut extra: Vec<String> = exports
        .fmi2_functions
        .iter()
        .filter(|e| !required().any(|f| f == e.as_str()))
        .chain(&exports.fmi2_other)
        .cloned()
        .collect();
    extra.sort();
    Ok(Report {
        exports,
        missing,
        extra,
    })
}

/// Checks the shared object at `path`: Ok with the report when the exports are exactly the 44
/// FMI 2.0 functions (plus [`TOOLCHAIN_SYMBOLS`]), else an error naming every missing and
/// extra symbol.
pub fn check(path: &Path) -> Result<Report> {
    let data = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let report = report(&data).with_context(|| format!("reading symbols of {}", path.display()))?;
    if !report.is_ok() {
        let mut msg = format!(
            "{} does not export exactly the FMI 2.0 API:",
            path.display()
        );
        if !report.missing.is_empty() {
            msg += &format!(
                "\n  missing ({}): {}",
                report.missing.len(),
                report.missing.join(", ")
            );
        }
        if !report.extra.is_empty() {
            msg += &format!(
                "\n  extra fmi2 symbols ({}): {}",
                report.extra.len(),
                report.extra.join(", ")
            );
        }
        if !report.exports.foreign.is_empty() {
            msg += &format!(
                "\n  other exported symbols ({}): {}",
                report.exports.foreign.len(),
                report.exports.foreign.join(", ")
            );
        }
        bail!(msg);
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_api_has_44_distinct_functions() {
        let mut all: Vec<&str> = required().collect();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), 44);
    }
}
