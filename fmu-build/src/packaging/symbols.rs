//! The export check: the binary's dynamic symbol table must hold exactly the API of its
//! standard, the 44 functions of FMI 2.0 or the 75 of FMI 3.0's `fmi3Functions.h`.
//!
//! FMI 2.0 §2.3 and FMI 3.0.1 §2.5 require every function to be exported, even for
//! capabilities the FMU does not declare, so an importer's `dlsym` of any of them succeeds
//! (FMPy resolves all 75 fmi3 symbols whatever the interface).

use anyhow::{bail, Context, Result};
use fmu_host::Standard;
use object::{Object, ObjectSymbol, SymbolKind};
use std::path::Path;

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
    /// Defined functions whose name starts with the standard's prefix (`fmi2`, `fmi3`).
    pub functions: Vec<String>,
    /// Defined symbols with the prefix that are not functions (data, say).
    pub other: Vec<String>,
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
    /// Exported symbols with the prefix that are not the standard's functions (or not
    /// functions at all).
    pub extra: Vec<String>,
}

impl Report {
    /// Whether the exports are exactly the standard's API (toolchain symbols aside).
    pub fn is_ok(&self) -> bool {
        self.missing.is_empty() && self.extra.is_empty() && self.exports.foreign.is_empty()
    }
}

/// Reads the defined, globally visible symbols of the ELF shared object's dynamic table,
/// sorting out those of `standard` (another standard's are foreign).
pub fn exports(data: &[u8], standard: Standard) -> Result<Exports> {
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
        if name.starts_with(standard.prefix()) {
            if sym.kind() == SymbolKind::Text {
                out.functions.push(name);
            } else {
                out.other.push(name);
            }
        } else if TOOLCHAIN_SYMBOLS.contains(&name.as_str()) {
            out.toolchain.push(name);
        } else {
            out.foreign.push(name);
        }
    }
    for list in [
        &mut out.functions,
        &mut out.other,
        &mut out.toolchain,
        &mut out.foreign,
    ] {
        list.sort();
        list.dedup();
    }
    Ok(out)
}

/// Compares a binary's exports with the API of `standard`.
pub fn report(data: &[u8], standard: Standard) -> Result<Report> {
    let exports = exports(data, standard)?;
    let api = standard.functions();
    let missing = api
        .iter()
        .filter(|f| !exports.functions.iter().any(|e| e == *f))
        .map(|f| f.to_string())
        .collect();
    let mut extra: Vec<String> = exports
        .functions
        .iter()
        .filter(|e| !api.contains(&e.as_str()))
        .chain(&exports.other)
        .cloned()
        .collect();
    extra.sort();
    Ok(Report {
        exports,
        missing,
        extra,
    })
}

/// Checks the shared object at `path`: Ok with the report when the exports are exactly the
/// functions of `standard` (plus [`TOOLCHAIN_SYMBOLS`]), else an error naming every missing
/// and extra symbol.
pub fn check(path: &Path, standard: Standard) -> Result<Report> {
    let data = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let report = report(&data, standard)
        .with_context(|| format!("reading symbols of {}", path.display()))?;
    if !report.is_ok() {
        let mut msg = format!(
            "{} does not export exactly the {} API:",
            path.display(),
            standard.name()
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
                "\n  extra {} symbols ({}): {}",
                standard.prefix(),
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
