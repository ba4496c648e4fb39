//! The `.fmu` archive (FMI 2.0 §2.3, FMI 3.0 §2.5): model description, binary,
//! documentation, the FMI-LS-REF related files and (FMI 3.0) the terminals and icons.

pub use super::markup::escape_html;
use super::{documentation, related, terminals, xml, xml3};
use anyhow::{Context, Result};
use fmu_host::standard::{PLATFORM2, PLATFORM3};
use fmu_host::Standard;
use rp_fmu::variables::ModelKind;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Path of the binary inside the archive of `kind`: named after the modelIdentifier, without
/// a `lib` prefix, as the standard requires.
pub fn binary_entry(kind: ModelKind) -> String {
    format!("binaries/{PLATFORM2}/{}.so", kind.identifier())
}

/// Every file of the archive of `kind` for `standard` but the binary, in the order they are
/// written (the binary goes second, after the model description): the documentation, the
/// FMI-LS-REF related files and, for FMI 3.0, the terminals and icons. `date` is the
/// description's `generationDateAndTime`.
pub fn files(kind: ModelKind, standard: Standard, date: &str) -> Result<Vec<(String, Vec<u8>)>> {
    let runs = related::runs(kind)?;
    let (description, token) = match standard {
        Standard::Fmi2 => (
            xml::model_description(kind, date),
            rp_fmu::fmi2::description::guid(kind),
        ),
        Standard::Fmi3 => (
            xml3::model_description(kind, date),
            rp_fmu::fmi3::description::token(kind),
        ),
    };
    let mut out = vec![
        ("modelDescription.xml".to_string(), description.into_bytes()),
        (
            "documentation/index.html".to_string(),
            documentation::page(kind, standard, &token, &runs).into_bytes(),
        ),
        (
            "documentation/fmi-ls-ref.txt".to_string(),
            documentation::ls_ref_text(kind).into_bytes(),
        ),
    ];
    out.extend(
        related::files(kind, &runs)
            .into_iter()
            .map(|(path, text)| (path, text.into_bytes())),
    );
    if standard == Standard::Fmi3 {
        out.extend(terminals::files(kind)?);
    }
    if kind.is_controller() {
        // The design the binary reads at instantiation (its GUID states it).
        out.push((
            format!("resources/{}", rp_fmu::fmu::controller::DESIGN_RESOURCE),
            rp_fmu::variables::controller::source().as_bytes().to_vec(),
        ));
    }
    Ok(out)
}

/// Packs `<out_dir>/<Identifier>.fmu` from the shared object at `so_path` (the one cdylib
/// serves all three models; it learns which from the GUID at instantiation). The generation
/// date is [`xml::generation_date`]. Returns the archive's path.
pub fn package(kind: ModelKind, so_path: &Path, out_dir: &Path) -> Result<PathBuf> {
    package_with_date(kind, so_path, out_dir, &xml::generation_date())
}

/// [`package`] with an explicit generation date.
pub fn package_with_date(
    kind: ModelKind,
    so_path: &Path,
    out_dir: &Path,
    date: &str,
) -> Result<PathBuf> {
    let path = out_dir.join(format!("{}.fmu", kind.identifier()));
    write_archive(
        &path,
        so_path,
        &binary_entry(kind),
        files(kind, Standard::Fmi2, date)?,
    )?;
    Ok(path)
}

/// Packs the FMI 3.0 FMU `<out_dir>/<Identifier>.fmu` of `kind` from the FMI 3.0 shared object
/// at `so_path`, with its binary at `binaries/x86_64-linux/<Identifier>.so`.
pub fn package3(kind: ModelKind, so_path: &Path, out_dir: &Path, date: &str) -> Result<PathBuf> {
    let path = out_dir.join(format!("{}.fmu", kind.identifier()));
    write_archive(
        &path,
        so_path,
        &format!("binaries/{PLATFORM3}/{}.so", kind.identifier()),
        files(kind, Standard::Fmi3, date)?,
    )?;
    Ok(path)
}

/// Writes the archive at `path`: the first of `files` (the description), the binary read
/// from `so_path` as `binary`, then the rest of `files`.
fn write_archive(
    path: &Path,
    so_path: &Path,
    binary: &str,
    files: Vec<(String, Vec<u8>)>,
) -> Result<()> {
    let data = std::fs::read(so_path).with_context(|| format!("reading {}", so_path.display()))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("fmu");
    // Written next to its place and renamed into it: a test or importer reading the previous
    // archive meanwhile keeps reading a whole file.
    let partial = dir.join(format!(".{name}.{}.partial", std::process::id()));
    let write = || -> Result<()> {
        let file = File::create(&partial)?;
        let mut zip = ZipWriter::new(BufWriter::new(file));
        // A fixed timestamp keeps the archive byte-for-byte reproducible.
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default());
        let mut files = files.into_iter();
        if let Some((md, text)) = files.next() {
            zip.start_file(md, options.unix_permissions(0o644))?;
            zip.write_all(&text)?;
        }
        zip.start_file(binary, options.unix_permissions(0o755))?;
        zip.write_all(&data)?;
        for (name, bytes) in files {
            zip.start_file(name, options.unix_permissions(0o644))?;
            zip.write_all(&bytes)?;
        }
        zip.finish()?.flush()?;
        std::fs::rename(&partial, path)?;
        Ok(())
    };
    write().with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn html_is_escaped() {
        assert_eq!(
            escape_html("a<b & \"c\" 'd'"),
            "a&lt;b &amp; &quot;c&quot; &#39;d&#39;"
        );
    }
}
