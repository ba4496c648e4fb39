//! Opening an FMU from a stranger: the archive is unpacked into a fresh temporary folder with
//! every entry checked first, and the result checked to be an FMU this host can load, before
//! any of it is parsed further or a binary is opened.
//!
//! Refused, each with a message that names the entry and the problem:
//! - entry names that are absolute (`/x`, `C:x`), leave the folder (`..`), use a backslash or
//!   hold a NUL, and names that occur twice;
//! - symbolic links and other special files (the Unix mode in the external attributes), and
//!   encrypted entries or compression other than stored and deflate (FMI 2.0 §2.3);
//! - more than [`Limits::entries`] entries, an entry larger than [`Limits::entry_bytes`] or a
//!   total larger than [`Limits::total_bytes`] uncompressed, and an entry that inflates more
//!   than [`Limits::ratio`] to 1 once past [`Limits::ratio_grace`] bytes (a compression bomb).
//!   The sizes are counted as the bytes come out, not taken from the headers, which can lie;
//! - a `modelDescription.xml` that is missing, larger than [`Limits::description_bytes`], not
//!   UTF-8, not well-formed, nested deeper than [`Limits::depth`] elements, or with a
//!   DOCTYPE (FMI descriptions have none; an entity declaration is the way to an expansion
//!   bomb, and quick-xml expands no entity the document declares, so nothing is lost);
//! - a `modelIdentifier` that is not a C identifier (it is the binary's file name: `../x`
//!   would name another file), or whose `binaries/<platform>/<modelIdentifier>.so` is missing
//!   (the description lies about the binary) or is not an x86-64 ELF shared library.
//!
//! Nothing is written outside the temporary folder: names are checked before any file is
//! created, files are created new (never through an existing path), no link is ever made, and
//! modes from the archive are not applied (no executable or set-user-ID bits). Memory is
//! bounded by a fixed copy buffer and the description limit, time by the size limits.

use anyhow::{anyhow, bail, ensure, Context, Result};
use quick_xml::events::Event;
use quick_xml::Reader;
use quick_xml::XmlVersion;
use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, Write};
use std::path::{Component, Path, PathBuf};
use zip::CompressionMethod;

/// The reading limits. The defaults are far above any FMU this project or the usual tools
/// write (ours hold 5 entries and 3 MB; big FMUs of other tools hold a few hundred entries,
/// descriptions of some MB and binaries of some hundred MB) and far below what would hurt a
/// build machine.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Most entries: an FMU has binaries, a description, documentation, sources and resources.
    pub entries: usize,
    /// Largest entry, uncompressed [bytes]: a large binary or resource file.
    pub entry_bytes: u64,
    /// Largest total, uncompressed [bytes]: what the temporary folder may take.
    pub total_bytes: u64,
    /// Highest compression ratio of an entry past [`Limits::ratio_grace`] bytes. Deflate
    /// cannot exceed 1032:1; text and binaries compress 2–20:1, so 100:1 (the default of
    /// Apache POI's ZipSecureFile) stops a bomb after its first MiB while leaving real files
    /// alone.
    pub ratio: u64,
    /// Bytes an entry may inflate to before its ratio is checked: small, highly repetitive
    /// files (an empty table, a page of zeros) are harmless.
    pub ratio_grace: u64,
    /// Largest `modelDescription.xml` [bytes]: ours are under 50 kB; 64 MiB holds a
    /// description of some hundred thousand variables.
    pub description_bytes: u64,
    /// Deepest element nesting of the description: FMI's schema needs 5 levels, vendor
    /// annotations some more.
    pub depth: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            entries: 10_000,
            entry_bytes: 1 << 30,
            total_bytes: 2 << 30,
            ratio: 100,
            ratio_grace: 1 << 20,
            description_bytes: 64 << 20,
            depth: 256,
        }
    }
}

/// Unpacks the FMU at `fmu` into a new temporary folder with the default [`Limits`] and checks
/// that it is an FMU this host can load (see the module documentation): the folder, deleted
/// when dropped.
pub fn unpack(fmu: &Path) -> Result<tempfile::TempDir> {
    let refuse = |e: anyhow::Error| anyhow!("refusing {}: {e:#}", fmu.display());
    let file = File::open(fmu).with_context(|| format!("opening {}", fmu.display()))?;
    let dir = tempfile::Builder::new()
        .prefix("fmu-host-")
        .tempdir()
        .context("creating a temporary folder")?;
    let limits = Limits::default();
    extract(file, dir.path(), &limits).map_err(refuse)?;
    check_fmu(dir.path(), &limits).map_err(refuse)?;
    Ok(dir)
}

/// Why an entry name is refused, if it is.
fn bad_name(name: &str) -> Option<&'static str> {
    if name.is_empty() {
        return Some("has an empty name");
    }
    if name.contains('\0') {
        return Some("holds a NUL character");
    }
    if name.contains('\\') {
        return Some("uses a backslash (FMU archives separate folders with /)");
    }
    if name.starts_with('/') {
        return Some("is an absolute path");
    }
    let b = name.as_bytes();
    if b.len() >= 2 && b[1] == b':' && b[0].is_ascii_alphabetic() {
        return Some("is an absolute path (a drive letter)");
    }
    if name.split('/').any(|c| c == "..") {
        return Some("leaves the archive's folder (a .. component)");
    }
    None
}

/// The entry's path below the folder, from a name [`bad_name`] accepted.
fn relative(name: &str) -> PathBuf {
    Path::new(name)
        .components()
        .filter(|c| matches!(c, Component::Normal(_)))
        .collect()
}

const S_IFMT: u32 = 0o170_000;
const S_IFREG: u32 = 0o100_000;
const S_IFDIR: u32 = 0o040_000;
const S_IFLNK: u32 = 0o120_000;

/// Extracts the zip archive `reader` into the existing folder `into`, checking every entry
/// against `limits` (see the module documentation) before and while it is written.
pub fn extract<R: Read + Seek>(reader: R, into: &Path, limits: &Limits) -> Result<()> {
    let mut zip = zip::ZipArchive::new(reader).context("not a zip archive")?;
    // The zip reader keeps one entry per name: another reader may see the other one.
    ensure!(
        !zip.has_duplicate_names(),
        "two entries have the same name (readers differ in which one they take)"
    );
    ensure!(
        !zip.has_overlapping_entries()
            .context("the entries' extents are unreadable")?,
        "entries share their bytes (overlapping entries: the way to a compression bomb that \
         no single entry shows)"
    );
    zip.validate_header_consistency()
        .map_err(|e| anyhow!("the local headers do not match the central directory: {e}"))?;
    ensure!(
        zip.len() <= limits.entries,
        "{} entries, more than the {} an FMU may have",
        zip.len(),
        limits.entries
    );
    // Every header first: nothing is written from an archive that is refused for its names,
    // kinds or declared sizes.
    let mut names = HashSet::new();
    let mut declared = 0u64;
    for i in 0..zip.len() {
        let e = zip
            .by_index_raw(i)
            .with_context(|| format!("entry {i} is unreadable"))?;
        let name = e
            .name()
            .map_err(|err| anyhow!("entry {i} has a name that does not decode: {err}"))?
            .into_owned();
        if let Some(why) = bad_name(&name) {
            bail!("entry \"{}\" {why}", name.escape_debug());
        }
        let kind = e.unix_mode().map_or(0, |m| m & S_IFMT);
        if e.is_symlink() || kind == S_IFLNK {
            bail!("entry \"{name}\" is a symbolic link");
        }
        ensure!(
            kind == 0 || kind == S_IFREG || kind == S_IFDIR,
            "entry \"{name}\" is a special file (Unix mode {:o}), not a file or folder",
            kind
        );
        ensure!(!e.encrypted(), "entry \"{name}\" is encrypted");
        let method = e.compression();
        ensure!(
            matches!(
                method,
                CompressionMethod::Stored | CompressionMethod::Deflated
            ),
            "entry \"{name}\" is compressed with {method:?}; FMU archives use stored or deflate"
        );
        let key = relative(&name);
        ensure!(names.insert(key), "entry \"{name}\" occurs twice");
        ensure!(
            e.size() <= limits.entry_bytes,
            "entry \"{name}\" declares {} bytes uncompressed, more than the limit of {}",
            e.size(),
            limits.entry_bytes
        );
        if e.size() > limits.ratio_grace {
            ensure!(
                e.size() / e.compressed_size().max(1) <= limits.ratio,
                "entry \"{name}\" declares a compression ratio of {}:1 ({} bytes from {}): a \
                 compression bomb",
                e.size() / e.compressed_size().max(1),
                e.size(),
                e.compressed_size()
            );
        }
        declared = declared.saturating_add(e.size());
    }
    ensure!(
        declared <= limits.total_bytes,
        "the entries declare {declared} bytes uncompressed, more than the limit of {}",
        limits.total_bytes
    );
    let mut total = 0u64;
    let mut buf = vec![0u8; 64 * 1024];
    for i in 0..zip.len() {
        let mut e = zip
            .by_index(i)
            .with_context(|| format!("entry {i} is unreadable"))?;
        let name = e.name().map(|n| n.into_owned()).unwrap_or_default();
        let path = into.join(relative(&name));
        if e.is_dir() {
            std::fs::create_dir_all(&path)
                .with_context(|| format!("creating folder \"{name}\""))?;
            continue;
        }
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("creating the folder of \"{name}\""))?;
        }
        let mut out = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&path)
            .with_context(|| format!("creating \"{name}\""))?;
        let compressed = e.compressed_size().max(1);
        let mut written = 0u64;
        loop {
            let n = e
                .read(&mut buf)
                .with_context(|| format!("entry \"{name}\" is corrupt"))?;
            if n == 0 {
                break;
            }
            written += n as u64;
            total += n as u64;
            ensure!(
                written <= limits.entry_bytes,
                "entry \"{name}\" inflates to more than {} bytes",
                limits.entry_bytes
            );
            ensure!(
                total <= limits.total_bytes,
                "the archive inflates to more than {} bytes",
                limits.total_bytes
            );
            ensure!(
                written <= limits.ratio_grace || written / compressed <= limits.ratio,
                "entry \"{name}\" inflates more than {}:1 ({written} bytes from {compressed} \
                 so far): a compression bomb",
                limits.ratio
            );
            out.write_all(&buf[..n])
                .with_context(|| format!("writing \"{name}\""))?;
        }
    }
    Ok(())
}

/// The platform folder of a standard: `binaries/<platform>/<modelIdentifier>.so`.
fn platform(fmi_version: &str) -> &'static str {
    if fmi_version.starts_with('3') {
        "x86_64-linux"
    } else {
        "linux64"
    }
}

/// What [`scan_description`] reads: the standard and the model identifiers declared.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Declared {
    /// `fmiVersion` of the root element.
    pub fmi_version: String,
    /// `modelIdentifier` of each `<ModelExchange>`, `<CoSimulation>` and
    /// `<ScheduledExecution>`, in order.
    pub model_identifiers: Vec<String>,
}

/// Reads the version and model identifiers of the description `xml`, refusing a DOCTYPE,
/// nesting deeper than `limits.depth` and anything not well-formed.
pub fn scan_description(xml: &str, limits: &Limits) -> Result<Declared> {
    let mut reader = Reader::from_str(xml);
    let mut declared = Declared::default();
    let mut depth = 0usize;
    let mut root = false;
    loop {
        let at = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| anyhow!("modelDescription.xml is not well-formed at byte {at}: {e}"))?;
        let (e, empty) = match &event {
            Event::DocType(_) => bail!(
                "modelDescription.xml declares a DOCTYPE (byte {at}); FMI descriptions have none"
            ),
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                depth = depth.saturating_sub(1);
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        if !empty {
            depth += 1;
            ensure!(
                depth <= limits.depth,
                "modelDescription.xml nests elements deeper than {} (byte {at})",
                limits.depth
            );
        }
        let name = e.name();
        let wanted = match name.as_ref() {
            "fmiModelDescription" => "fmiVersion",
            "ModelExchange" | "CoSimulation" | "ScheduledExecution" => "modelIdentifier",
            _ => continue,
        };
        if wanted == "fmiVersion" {
            root = true;
        }
        for a in e.attributes() {
            let a = a.map_err(|err| {
                anyhow!("modelDescription.xml: a malformed attribute at byte {at}: {err}")
            })?;
            if a.key.as_ref() == wanted {
                let v = a
                    .normalized_value(XmlVersion::Implicit1_0)
                    .map_err(|err| anyhow!("modelDescription.xml: {wanted} at byte {at}: {err}"))?
                    .into_owned();
                if wanted == "fmiVersion" {
                    declared.fmi_version = v;
                } else {
                    declared.model_identifiers.push(v);
                }
            }
        }
    }
    ensure!(
        root,
        "modelDescription.xml has no fmiModelDescription element"
    );
    ensure!(
        !declared.model_identifiers.is_empty(),
        "modelDescription.xml declares no interface (no ModelExchange or CoSimulation element \
         with a modelIdentifier)"
    );
    Ok(declared)
}

/// Whether `id` is a C identifier: FMI's rule for `modelIdentifier`, and what makes it a plain
/// file name.
fn is_c_identifier(id: &str) -> bool {
    let mut chars = id.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && id.len() <= 200
}

/// Checks that `bytes` (the start of a file) are those of an x86-64 ELF shared library.
pub fn check_shared_library(bytes: &[u8]) -> std::result::Result<(), String> {
    if bytes.len() < 64 || &bytes[..4] != b"\x7fELF" {
        return Err("is not a shared library (no ELF header)".into());
    }
    if bytes[4] != 2 {
        return Err("is a 32-bit ELF file, not a 64-bit shared library".into());
    }
    if bytes[5] != 1 {
        return Err("is a big-endian ELF file, not an x86-64 shared library".into());
    }
    let e_type = u16::from_le_bytes([bytes[16], bytes[17]]);
    if e_type != 3 {
        let what = match e_type {
            1 => "a relocatable object",
            2 => "an executable",
            4 => "a core dump",
            _ => "an ELF file of unknown type",
        };
        return Err(format!("is {what} (e_type {e_type}), not a shared library"));
    }
    let machine = u16::from_le_bytes([bytes[18], bytes[19]]);
    if machine != 62 {
        return Err(format!(
            "is built for ELF machine {machine}, not x86-64 (62)"
        ));
    }
    Ok(())
}

/// Checks the unpacked FMU in `dir`: its description (see [`scan_description`]), then each
/// model identifier's binary for this platform.
pub fn check_fmu(dir: &Path, limits: &Limits) -> Result<Declared> {
    let md = dir.join("modelDescription.xml");
    let meta = std::fs::symlink_metadata(&md).map_err(|_| anyhow!("no modelDescription.xml"))?;
    ensure!(meta.is_file(), "modelDescription.xml is not a file");
    ensure!(
        meta.len() <= limits.description_bytes,
        "modelDescription.xml is {} bytes, more than the limit of {}",
        meta.len(),
        limits.description_bytes
    );
    let bytes = std::fs::read(&md).context("reading modelDescription.xml")?;
    let xml = std::str::from_utf8(&bytes)
        .map_err(|e| anyhow!("modelDescription.xml is not UTF-8: {e}"))?;
    let declared = scan_description(xml, limits)?;
    let platform = platform(&declared.fmi_version);
    for id in &declared.model_identifiers {
        ensure!(
            is_c_identifier(id),
            "modelIdentifier \"{}\" is not a C identifier (FMI: it is the binary's file name)",
            id.escape_debug()
        );
        let rel = format!("binaries/{platform}/{id}.so");
        let so = dir.join(&rel);
        let Ok(meta) = std::fs::symlink_metadata(&so) else {
            let present: Vec<String> = std::fs::read_dir(dir.join("binaries").join(platform))
                .map(|d| {
                    d.filter_map(|e| e.ok())
                        .map(|e| e.file_name().to_string_lossy().into_owned())
                        .collect()
                })
                .unwrap_or_default();
            bail!(
                "modelIdentifier \"{id}\" names {rel}, which the archive does not have (it has \
                 {}): the description does not match the binary",
                if present.is_empty() {
                    format!("no binaries/{platform}/ folder")
                } else {
                    format!("binaries/{platform}/ {}", present.join(", "))
                }
            );
        };
        ensure!(meta.is_file(), "{rel} is not a file");
        let mut head = Vec::with_capacity(64);
        File::open(&so)
            .with_context(|| format!("opening {rel}"))?
            .take(64)
            .read_to_end(&mut head)
            .with_context(|| format!("reading {rel}"))?;
        check_shared_library(&head).map_err(|why| anyhow!("{rel} {why}"))?;
    }
    Ok(declared)
}
