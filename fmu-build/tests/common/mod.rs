//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test binary uses a different subset

use fmu_build::packaging::pipeline;
use fmu_host::importer::FmiError;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// What rebuilds the FMUs by hand.
pub const BUILD_HINT: &str =
    "rebuild them: cargo run --release -p fmu-build -- build --out target/fmus";

/// The workspace root (the parent of this crate).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives inside the workspace")
        .to_path_buf()
}

/// Where the built FMUs are: `RP_FMU_DIR` (a prebuilt set, used as it is), else
/// `<target>/fmus`, built by `fmu-build build` once per test binary (see [`build_once`]).
pub fn fmu_dir() -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| match std::env::var_os("RP_FMU_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                workspace().join(d)
            }
        }
        _ => build_once(),
    })
    .clone()
}

/// Builds the FMUs into `<target>/fmus` with the same pipeline as `fmu-build build` (so a
/// fresh clone's `cargo test` needs no step before it). Test binaries run in parallel: a lock
/// file in the target directory lets one build while the others wait, and each then rebuilds
/// (a no-op for Cargo, the archives renamed into place) so that none tests stale FMUs.
pub fn build_once() -> PathBuf {
    let target = pipeline::target_dir().unwrap_or_else(|e| panic!("{e:#}"));
    let dir = target.join("fmus");
    std::fs::create_dir_all(&target).unwrap();
    let lock = File::create(target.join("fmus.lock")).unwrap();
    lock.lock().unwrap();
    if let Err(e) = pipeline::build(&dir) {
        panic!("building the FMUs into {} failed: {e:#}", dir.display());
    }
    dir
}

/// The built `<id>.fmu`; panics (fails the test, never skips it) when it is missing.
pub fn fmu(id: &str) -> PathBuf {
    let p = fmu_dir().join(format!("{id}.fmu"));
    assert!(p.is_file(), "{} is missing: {BUILD_HINT}", p.display());
    p
}

/// The [`FmiError`] in `e`'s chain; panics (fails the test) if there is none.
pub fn fmi_error(e: &anyhow::Error) -> &FmiError {
    e.chain()
        .find_map(|c| c.downcast_ref::<FmiError>())
        .unwrap_or_else(|| panic!("not an FMI error: {e:#}"))
}
