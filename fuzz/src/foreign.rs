//! Targets `model_description` and `fmu_archive`: fmu-build's reading of an FMU it did not
//! build. The description parser ([`ModelDescription::parse`]) and the archive's own scan of
//! the description take any text; the archive reader takes any bytes as a zip file and
//! unpacks them into a sandbox folder. Neither may panic, run unbounded or grow memory without
//! bound (libFuzzer's timeout and RSS limit watch those); the unpacked tree holds only plain
//! files and folders, inside the folder it was given, within the size limits.

use fmu_host::archive::{check_fmu, extract, scan_description, Limits};
use fmu_host::importer::ModelDescription;
use std::io::Cursor;
use std::path::Path;

/// The limits the archive target unpacks with: the defaults scaled down so that one input
/// stays fast (the checks are the same code).
pub fn fuzz_limits() -> Limits {
    Limits {
        entries: 1000,
        entry_bytes: 4 << 20,
        total_bytes: 8 << 20,
        ratio_grace: 64 << 10,
        description_bytes: 1 << 20,
        ..Limits::default()
    }
}

/// Parses `data` as a model description both ways.
pub fn description(data: &[u8]) {
    let Ok(xml) = std::str::from_utf8(data) else {
        return;
    };
    let parsed = ModelDescription::parse(xml);
    let scanned = scan_description(xml, &Limits::default());
    if let (Ok(p), Ok(s)) = (&parsed, &scanned) {
        // Both read the same attribute of the same element.
        if !p.model_identifier.is_empty() {
            assert!(
                s.model_identifiers.contains(&p.model_identifier),
                "the parser read modelIdentifier {:?}, the scan {:?}",
                p.model_identifier,
                s.model_identifiers
            );
        }
    }
}

/// Walks `dir`: every entry a plain file or folder (no link); returns the bytes in files.
fn tree_bytes(dir: &Path) -> u64 {
    let mut total = 0;
    for e in std::fs::read_dir(dir).expect("readable") {
        let e = e.expect("readable entry");
        let t = e.file_type().expect("a type");
        assert!(!t.is_symlink(), "{} is a link", e.path().display());
        if t.is_dir() {
            total += tree_bytes(&e.path());
        } else {
            assert!(t.is_file(), "{} is a special file", e.path().display());
            total += e.metadata().expect("metadata").len();
        }
    }
    total
}

/// Unpacks `data` as an FMU archive into a fresh sandbox and checks what it left.
pub fn archive(data: &[u8]) {
    let sandbox = tempfile::Builder::new()
        .prefix("fuzz-archive-")
        .tempdir()
        .expect("a temporary folder");
    let out = sandbox.path().join("out");
    std::fs::create_dir(&out).expect("the output folder");
    let limits = fuzz_limits();
    if extract(Cursor::new(data), &out, &limits).is_ok() {
        let _ = check_fmu(&out, &limits);
    }
    // Nothing beside the output folder, nothing in it but files and folders within the limit.
    let names: Vec<_> = std::fs::read_dir(sandbox.path())
        .expect("readable")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(
        names,
        vec![std::ffi::OsString::from("out")],
        "written beside the folder"
    );
    let total = tree_bytes(&out);
    assert!(total <= limits.total_bytes, "{total} bytes unpacked");
}
