//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test binary uses a different subset

use std::path::{Path, PathBuf};

/// What to run when the FMUs a test needs are missing.
pub const BUILD_HINT: &str =
    "build the FMUs first: cargo run --release -p fmu-build -- build --out target/fmus";

/// The workspace root (the parent of this crate).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives inside the workspace")
        .to_path_buf()
}

/// Where the built FMUs are: `RP_FMU_DIR`, else `<workspace>/target/fmus`.
pub fn fmu_dir() -> PathBuf {
    match std::env::var_os("RP_FMU_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                workspace().join(d)
            }
        }
        _ => workspace().join("target").join("fmus"),
    }
}

/// The built `<id>.fmu`; panics (fails the test, never skips it) when it is missing.
pub fn fmu(id: &str) -> PathBuf {
    let p = fmu_dir().join(format!("{id}.fmu"));
    assert!(p.is_file(), "{} is missing: {BUILD_HINT}", p.display());
    p
}
