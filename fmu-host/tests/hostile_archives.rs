//! FMUs from strangers (issue 25): a set of hostile archives, each made here, each refused by
//! `fmu_host::archive::unpack` (which `Fmu::load` and fmu-build's `modes::model_of` go through)
//! with a message naming the problem, nothing left in or written outside the temporary
//! folder, in bounded time. Run with `--nocapture` for the table docs/hardening.md shows.
//! Also replays the committed fuzz corpora of the `model_description` and `fmu_archive`
//! targets (fuzz/corpus/) through the fuzz harness, without libFuzzer.

#[path = "../../fuzz/src/foreign.rs"]
mod foreign;

use fmu_host::archive::{check_fmu, extract, unpack, Limits};
use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// One entry of an archive to build.
struct Entry {
    name: String,
    data: Vec<u8>,
    deflate: bool,
    /// A Unix mode for the external attributes (type bits included), or none.
    mode: Option<u32>,
    dir: bool,
}

fn file(name: &str, data: impl Into<Vec<u8>>) -> Entry {
    Entry {
        name: name.into(),
        data: data.into(),
        deflate: true,
        mode: None,
        dir: false,
    }
}

/// A zip of `entries`. Names are written as same-length placeholders and patched in
/// afterwards, so that the writer's own name checks cannot change them; modes are patched
/// into the central directory (made by Unix).
fn zip(entries: &[Entry]) -> Vec<u8> {
    let placeholder = |i: usize, n: usize| {
        let mut p = format!("Q{i:03}");
        while p.len() < n {
            p.push('x');
        }
        p
    };
    // Only the names the writer might refuse or change are patched (the scan is slow).
    let patched: Vec<bool> = entries
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let n = &e.name;
            n.contains("..")
                || n.contains('\\')
                || n.contains(':')
                || n.starts_with('/')
                || entries[..i].iter().any(|o| o.name == *n)
        })
        .collect();
    let mut w = ZipWriter::new(Cursor::new(Vec::new()));
    for (i, e) in entries.iter().enumerate() {
        assert!(e.name.len() >= 4, "name {} too short to patch", e.name);
        let method = if e.deflate {
            CompressionMethod::Deflated
        } else {
            CompressionMethod::Stored
        };
        let o = SimpleFileOptions::default().compression_method(method);
        let p = if patched[i] {
            placeholder(i, e.name.len())
        } else {
            e.name.clone()
        };
        if e.dir {
            w.add_directory(p, o).unwrap();
        } else {
            w.start_file(p, o).unwrap();
            w.write_all(&e.data).unwrap();
        }
    }
    let mut bytes = w.finish().unwrap().into_inner();
    for (i, e) in entries.iter().enumerate() {
        let p = placeholder(i, e.name.len());
        let mut at = 0;
        while let Some(k) = patched[i]
            .then(|| find(&bytes[at..], p.as_bytes()))
            .flatten()
        {
            bytes[at + k..at + k + p.len()].copy_from_slice(e.name.as_bytes());
            at += k + p.len();
        }
        if let Some(mode) = e.mode {
            // Central directory header: signature, version made by (high byte: 3 = Unix) at
            // 4, name length at 28, external attributes at 38, name at 46.
            let mut at = 0;
            while let Some(k) = find(&bytes[at..], b"PK\x01\x02") {
                let h = at + k;
                let n = u16::from_le_bytes([bytes[h + 28], bytes[h + 29]]) as usize;
                if &bytes[h + 46..h + 46 + n] == e.name.as_bytes() {
                    bytes[h + 5] = 3;
                    bytes[h + 38..h + 42].copy_from_slice(&(mode << 16).to_le_bytes());
                }
                at = h + 4;
            }
        }
    }
    bytes
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

/// A minimal FMI 2.0 description declaring `id` for co-simulation.
fn description(id: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{{0}}">
  <CoSimulation modelIdentifier="{id}"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#
    )
}

/// The first 64 bytes of an ELF file: class (2 = 64-bit), data (1 = little endian), type
/// (3 = shared object) and machine (62 = x86-64).
fn elf(class: u8, data: u8, e_type: u16, machine: u16) -> Vec<u8> {
    let mut h = vec![0u8; 64];
    h[..4].copy_from_slice(b"\x7fELF");
    (h[4], h[5], h[6]) = (class, data, 1);
    h[16..18].copy_from_slice(&e_type.to_le_bytes());
    h[18..20].copy_from_slice(&machine.to_le_bytes());
    h[20] = 1;
    h
}

fn shared_library() -> Vec<u8> {
    elf(2, 1, 3, 62)
}

/// An FMU named `id` with `binary` as its library, plus `extra` entries.
fn fmu_with(id: &str, binary: Vec<u8>, extra: Vec<Entry>) -> Vec<u8> {
    let mut e = vec![
        file("modelDescription.xml", description(id)),
        file(&format!("binaries/linux64/{id}.so"), binary),
    ];
    e.extend(extra);
    zip(&e)
}

/// Pseudo-random letters: text that does not compress much.
fn letters(n: usize) -> String {
    let mut x = 0x9e37_79b9_7f4a_7c15u64;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (b'a' + (x % 26) as u8) as char
        })
        .collect()
}

/// The hostile archives: a name, the bytes, and a fragment the refusal must contain.
fn hostile() -> Vec<(&'static str, Vec<u8>, &'static str)> {
    let ok = || shared_library();
    let unique = std::process::id();
    let abs = format!("/tmp/rp-fmu-evil-{unique}.txt");
    let mut set = vec![
        (
            "entry ../evil.txt",
            fmu_with("M", ok(), vec![file("../rp-fmu-evil.txt", "x")]),
            "leaves the archive's folder",
        ),
        (
            "entry resources/../../evil.txt",
            fmu_with("M", ok(), vec![file("resources/../../rp-fmu-evil.txt", "x")]),
            "leaves the archive's folder",
        ),
        (
            "absolute entry /tmp/evil.txt",
            fmu_with("M", ok(), vec![file(&abs, "x")]),
            "is an absolute path",
        ),
        (
            "entry C:/evil.txt",
            fmu_with("M", ok(), vec![file("C:/rp-fmu-evil.txt", "x")]),
            "drive letter",
        ),
        (
            "entry ..\\evil.txt",
            fmu_with("M", ok(), vec![file("..\\rp-fmu-evil.txt", "x")]),
            "backslash",
        ),
        (
            "symbolic link resources/passwd -> /etc/passwd",
            fmu_with(
                "M",
                ok(),
                vec![Entry {
                    mode: Some(0o120_777),
                    ..file("resources/passwd", "/etc/passwd")
                }],
            ),
            "is a symbolic link",
        ),
        (
            "symbolic link as the binary",
            zip(&[
                file("modelDescription.xml", description("M")),
                Entry {
                    mode: Some(0o120_777),
                    ..file("binaries/linux64/M.so", "/usr/lib/x86_64-linux-gnu/libc.so.6")
                },
            ]),
            "is a symbolic link",
        ),
        (
            "FIFO entry",
            fmu_with(
                "M",
                ok(),
                vec![Entry {
                    mode: Some(0o010_644),
                    ..file("resources/fifo", "")
                }],
            ),
            "is a special file",
        ),
        (
            "the same name twice",
            fmu_with("M", ok(), vec![file("modelDescription.xml", description("M"))]),
            "two entries have the same name",
        ),
        (
            "compression bomb: 256 MiB of zeros in 250 kB",
            fmu_with("M", ok(), vec![file("resources/zeros.bin", vec![0u8; 256 << 20])]),
            "a compression bomb",
        ),
        (
            "overlapping entries: 64 names for one deflated MiB",
            {
                let mut w = ZipWriter::new(Cursor::new(Vec::new()));
                let o = SimpleFileOptions::default();
                w.start_file("modelDescription.xml", o).unwrap();
                w.write_all(description("M").as_bytes()).unwrap();
                w.start_file("binaries/linux64/M.so", o).unwrap();
                w.write_all(&ok()).unwrap();
                w.start_file("resources/r00", o).unwrap();
                w.write_all(&[0u8; 1 << 20]).unwrap();
                for i in 1..64 {
                    w.shallow_copy_file("resources/r00", &format!("resources/r{i:02}")).unwrap();
                }
                w.finish().unwrap().into_inner()
            },
            "entries share their bytes",
        ),
        (
            "10 001 entries",
            {
                let mut e = vec![file("modelDescription.xml", description("M")), file("binaries/linux64/M.so", ok())];
                e.extend((0..9_999).map(|i| Entry { deflate: false, ..file(&format!("resources/{i:05}"), "") }));
                zip(&e)
            },
            "more than the 10000 an FMU may have",
        ),
        (
            "binary that is a shell script",
            fmu_with("M", b"#!/bin/sh\necho owned\n".repeat(4), vec![]),
            "is not a shared library (no ELF header)",
        ),
        (
            "binary that is an ELF executable",
            fmu_with("M", elf(2, 1, 2, 62), vec![]),
            "is an executable (e_type 2), not a shared library",
        ),
        (
            "binary for aarch64",
            fmu_with("M", elf(2, 1, 3, 183), vec![]),
            "built for ELF machine 183, not x86-64",
        ),
        (
            "32-bit binary",
            fmu_with("M", elf(1, 1, 3, 3), vec![]),
            "is a 32-bit ELF file",
        ),
        (
            "modelIdentifier Other, binary RPDrive.so",
            zip(&[
                file("modelDescription.xml", description("Other")),
                file("binaries/linux64/RPDrive.so", ok()),
            ]),
            "names binaries/linux64/Other.so, which the archive does not have (it has binaries/linux64/ RPDrive.so)",
        ),
        (
            "modelIdentifier ../../../tmp/evil",
            zip(&[
                file("modelDescription.xml", description("../../../tmp/evil")),
                file("binaries/linux64/M.so", ok()),
            ]),
            "is not a C identifier",
        ),
        (
            "modelIdentifier with a NUL (&#0;)",
            zip(&[
                file("modelDescription.xml", description("M&#0;x")),
                file("binaries/linux64/M.so", ok()),
            ]),
            "modelIdentifier",
        ),
        (
            "billion laughs (DOCTYPE with nested entities)",
            zip(&[
                file(
                    "modelDescription.xml",
                    r#"<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;"><!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">]>
<fmiModelDescription fmiVersion="2.0" modelName="&lol3;" guid="x"><CoSimulation modelIdentifier="M"/></fmiModelDescription>"#,
                ),
                file("binaries/linux64/M.so", ok()),
            ]),
            "declares a DOCTYPE",
        ),
        (
            "elements nested 100 000 deep",
            zip(&[
                file(
                    "modelDescription.xml",
                    format!(
                        "<fmiModelDescription fmiVersion=\"2.0\"><CoSimulation modelIdentifier=\"M\"/>{}{}</fmiModelDescription>",
                        "<a>".repeat(100_000),
                        "</a>".repeat(100_000)
                    ),
                ),
                file("binaries/linux64/M.so", ok()),
            ]),
            "nests elements deeper than 256",
        ),
        (
            "not a zip file",
            b"MZ\x90\x00 this is no archive".to_vec(),
            "not a zip archive",
        ),
        (
            "no modelDescription.xml",
            zip(&[file("binaries/linux64/M.so", ok())]),
            "no modelDescription.xml",
        ),
        (
            "description not well-formed",
            zip(&[
                file("modelDescription.xml", "<fmiModelDescription fmiVersion=\"2.0\"><CoSimulation modelIdentifier=\"M\"></fmiModelDescription>"),
                file("binaries/linux64/M.so", ok()),
            ]),
            "not well-formed",
        ),
        (
            "entry compressed with bzip2",
            {
                let mut b = fmu_with("M", ok(), vec![Entry { deflate: false, ..file("resources/data", "abc") }]);
                // The method field (offset 8 of a local header, 10 of a central one) of the
                // stored entry: 0 -> 12 (bzip2).
                let name = b"resources/data";
                let mut at = 0;
                while let Some(k) = find(&b[at..], name) {
                    let h = at + k;
                    if b[h - 30..h - 26] == *b"PK\x03\x04" {
                        b[h - 30 + 8] = 12;
                    } else if b[h - 46..h - 42] == *b"PK\x01\x02" {
                        b[h - 46 + 10] = 12;
                    }
                    at = h + 1;
                }
                b
            },
            "compressed with",
        ),
    ];
    // The declared sizes lie: a stored entry of 8 MiB whose headers say 1 000 bytes.
    let mut lying = fmu_with(
        "M",
        ok(),
        vec![Entry {
            deflate: false,
            ..file("resources/lies.bin", vec![7u8; 8 << 20])
        }],
    );
    let name = b"resources/lies.bin";
    let mut at = 0;
    while let Some(k) = find(&lying[at..], name) {
        let h = at + k;
        // Uncompressed size: offset 22 of a local header, 24 of a central one.
        if lying[h - 30..h - 26] == *b"PK\x03\x04" {
            lying[h - 30 + 22..h - 30 + 26].copy_from_slice(&1000u32.to_le_bytes());
        } else if lying[h - 46..h - 42] == *b"PK\x01\x02" {
            lying[h - 46 + 24..h - 46 + 28].copy_from_slice(&1000u32.to_le_bytes());
        }
        at = h + 1;
    }
    set.push((
        "headers declare 1 000 bytes for an 8 MiB entry",
        lying,
        "resources/lies.bin",
    ));
    set
}

/// Files and folders below `dir`.
fn listing(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            out.push(e.path());
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                out.extend(listing(&e.path()));
            }
        }
    }
    out
}

#[test]
fn hostile_archives_are_refused_with_their_reason() {
    // Every unpack of this binary happens in this test, with the temporary folders in a
    // sandbox, so that what is left behind can be seen: nothing.
    let sandbox = tempfile::tempdir().unwrap();
    let tmp = sandbox.path().join("tmp");
    let inbox = sandbox.path().join("in");
    std::fs::create_dir_all(&tmp).unwrap();
    std::fs::create_dir_all(&inbox).unwrap();
    std::env::set_var("TMPDIR", &tmp);
    let abs = PathBuf::from(format!("/tmp/rp-fmu-evil-{}.txt", std::process::id()));
    println!("| archive | refused with | time |");
    println!("|---|---|---|");
    for (i, (what, bytes, expect)) in hostile().into_iter().enumerate() {
        let path = inbox.join(format!("case{i:02}.fmu"));
        std::fs::write(&path, &bytes).unwrap();
        let start = Instant::now();
        let err = match unpack(&path) {
            Ok(_) => panic!("{what}: accepted"),
            Err(e) => format!("{e:#}"),
        };
        let took = start.elapsed().as_secs_f64();
        assert!(err.contains(expect), "{what}: {err}");
        assert!(took < 10.0, "{what}: {took} s");
        let left = listing(&tmp);
        assert!(left.is_empty(), "{what}: left behind {left:?}");
        for outside in [sandbox.path().join("rp-fmu-evil.txt"), abs.clone()] {
            assert!(!outside.exists(), "{what}: wrote {}", outside.display());
        }
        let shown = err
            .replace(&path.display().to_string(), "X.fmu")
            .replace('|', "\\|");
        println!("| {what} | {shown} | {:.0} ms |", took * 1e3);
    }
    // The importer refuses through the same checks, before any dlopen.
    let path = inbox.join("script.fmu");
    std::fs::write(&path, fmu_with("M", b"#!/bin/sh\n".repeat(8), vec![])).unwrap();
    let Err(err) = fmu_host::importer::Fmu::load(&path) else {
        panic!("Fmu::load accepted a shell script as the binary");
    };
    let err = format!("{err:#}");
    assert!(err.contains("is not a shared library"), "{err}");
    // A well-formed FMU with a huge (4 MiB) attribute, subfolders and empty folders unpacks.
    let big = description("M").replace(
        "modelName=\"M\"",
        &format!("modelName=\"{}\"", letters(4 << 20)),
    );
    let good = zip(&[
        file("modelDescription.xml", big),
        file("binaries/linux64/M.so", shared_library()),
        Entry {
            dir: true,
            ..file("resources/", "")
        },
        Entry {
            deflate: false,
            ..file("documentation/index.html", "<html></html>")
        },
    ]);
    std::fs::write(&path, good).unwrap();
    let dir = unpack(&path).expect("a good FMU unpacks");
    assert!(dir.path().join("binaries/linux64/M.so").is_file());
    assert!(dir.path().join("resources").is_dir());
    assert!(dir.path().join("documentation/index.html").is_file());
    drop(dir);
    assert!(listing(&tmp).is_empty());
}

#[test]
fn limits_are_counted_on_the_bytes_that_come_out() {
    let limits = Limits {
        entries: 3,
        entry_bytes: 1000,
        total_bytes: 1500,
        ..Limits::default()
    };
    let cases = [
        (
            zip(&[
                file("aaaa", "1"),
                file("bbbb", "2"),
                file("cccc", "3"),
                file("dddd", "4"),
            ]),
            "4 entries, more than the 3",
        ),
        (
            zip(&[file("aaaa", letters(1001))]),
            "declares 1001 bytes uncompressed, more than the limit of 1000",
        ),
        (
            zip(&[file("aaaa", letters(800)), file("bbbb", letters(800))]),
            "the entries declare 1600 bytes",
        ),
    ];
    for (bytes, expect) in cases {
        let dir = tempfile::tempdir().unwrap();
        let err = format!(
            "{:#}",
            extract(Cursor::new(bytes), dir.path(), &limits).unwrap_err()
        );
        assert!(err.contains(expect), "{err}");
        // Refused on the headers: nothing written.
        assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
    }
    // A description over the limit, and one within it.
    let dir = tempfile::tempdir().unwrap();
    let bytes = fmu_with("M", shared_library(), vec![]);
    extract(Cursor::new(bytes), dir.path(), &Limits::default()).unwrap();
    let small = Limits {
        description_bytes: 100,
        ..Limits::default()
    };
    let err = format!("{:#}", check_fmu(dir.path(), &small).unwrap_err());
    assert!(err.contains("more than the limit of 100"), "{err}");
    let declared = check_fmu(dir.path(), &Limits::default()).unwrap();
    assert_eq!(declared.model_identifiers, ["M"]);
    assert_eq!(declared.fmi_version, "2.0");
}

/// The files of a committed fuzz corpus.
fn corpus(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fuzz/corpus")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
}

#[test]
fn fuzz_corpora_of_the_readers_replay_cleanly() {
    let (d, a) = (corpus("model_description"), corpus("fmu_archive"));
    assert!(
        !d.is_empty() && !a.is_empty(),
        "the seed corpora are committed"
    );
    for f in &d {
        foreign::description(&std::fs::read(f).unwrap());
    }
    for f in &a {
        foreign::archive(&std::fs::read(f).unwrap());
    }
    println!("replayed {} descriptions and {} archives", d.len(), a.len());
}

/// Writes the seed corpora of the two reader targets (RP_FUZZ_WRITE_SEEDS=1): small valid
/// FMUs of both standards and some of the hostile archives above, and small descriptions.
#[test]
#[ignore = "writes fuzz/corpus/{model_description,fmu_archive}: run with RP_FUZZ_WRITE_SEEDS=1"]
fn write_reader_seeds() {
    if std::env::var("RP_FUZZ_WRITE_SEEDS").as_deref() != Ok("1") {
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz");
    let fmi3 = std::fs::read_to_string(root.join("seeds/fmi3.xml")).unwrap();
    let fmi2 = std::fs::read_to_string(root.join("seeds/fmi2.xml")).unwrap();
    let so = shared_library();
    let archives: Vec<(&str, Vec<u8>)> = vec![
        ("fmi2-minimal", fmu_with("M", so.clone(), vec![])),
        (
            "fmi2-stored",
            zip(&[
                Entry {
                    deflate: false,
                    ..file("modelDescription.xml", fmi2.clone())
                },
                Entry {
                    deflate: false,
                    ..file("binaries/linux64/RPDrive.so", so.clone())
                },
                Entry {
                    dir: true,
                    ..file("resources/", "")
                },
            ]),
        ),
        (
            "fmi3-minimal",
            zip(&[
                file("modelDescription.xml", fmi3.clone()),
                file("binaries/x86_64-linux/RPDrive.so", so.clone()),
            ]),
        ),
        (
            "symlink",
            fmu_with(
                "M",
                so.clone(),
                vec![Entry {
                    mode: Some(0o120_777),
                    ..file("resources/link", "/etc")
                }],
            ),
        ),
        (
            "dotdot",
            fmu_with("M", so.clone(), vec![file("../evil", "x")]),
        ),
    ];
    for (name, bytes) in archives {
        std::fs::write(root.join("corpus/fmu_archive").join(name), bytes).unwrap();
    }
    let descriptions = [
        ("fmi2", fmi2),
        ("fmi3", fmi3),
        ("minimal", description("M")),
    ];
    for (name, text) in descriptions {
        std::fs::write(root.join("corpus/model_description").join(name), text).unwrap();
    }
}
