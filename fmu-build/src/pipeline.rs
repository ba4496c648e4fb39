//! The whole build: compile the cdylib once per standard, check its exports, write the model
//! descriptions into the workspace and pack the three FMUs of each standard.

use crate::symbols::Standard;
use crate::{package, symbols, xml, xml3};
use anyhow::{bail, ensure, Context, Result};
use rp_fmu::variables::ModelKind;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// What [`build_with`] produced.
#[derive(Clone, Debug)]
pub struct BuildOutput {
    /// The compiled FMI 2.0 shared object.
    pub so: PathBuf,
    /// Its export check (also when the check was not enforced).
    pub symbols: Result<symbols::Report, String>,
    /// The compiled FMI 3.0 shared object.
    pub so3: PathBuf,
    /// Its export check.
    pub symbols3: Result<symbols::Report, String>,
    /// `<workspace>/modelDescription/<Identifier>.xml` and `.../fmi3/<Identifier>.xml`.
    pub descriptions: Vec<PathBuf>,
    /// `<out_dir>/<Identifier>.fmu` (FMI 2.0).
    pub fmus: Vec<PathBuf>,
    /// `<out_dir>/fmi3/<Identifier>.fmu` (FMI 3.0).
    pub fmus3: Vec<PathBuf>,
}

/// Options of [`build_with`].
#[derive(Clone, Debug)]
pub struct BuildOptions {
    /// Fail when the exports are not exactly the FMI 2.0 API (default true). Off, the
    /// problems are only reported: useful while the exports are being written.
    pub check_symbols: bool,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            check_symbols: true,
        }
    }
}

/// The manifest of the workspace this crate belongs to.
fn workspace_manifest() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../Cargo.toml")
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// The workspace root, as Cargo reports it.
pub fn workspace_root() -> Result<PathBuf> {
    Ok(PathBuf::from(metadata("workspace_root")?))
}

/// The target directory, as Cargo reports it (honours CARGO_TARGET_DIR).
pub fn target_directory() -> Result<PathBuf> {
    Ok(PathBuf::from(metadata("target_directory")?))
}

/// One string field of `cargo metadata`.
fn metadata(field: &str) -> Result<String> {
    let out = cargo()
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--manifest-path",
        ])
        .arg(workspace_manifest())
        .stderr(Stdio::inherit())
        .output()
        .context("running cargo metadata")?;
    ensure!(
        out.status.success(),
        "cargo metadata failed ({})",
        out.status
    );
    let meta: serde_json::Value =
        serde_json::from_slice(&out.stdout).context("parsing cargo metadata's output")?;
    let value = meta[field]
        .as_str()
        .with_context(|| format!("cargo metadata gave no {field}"))?;
    Ok(value.to_string())
}

/// Runs `cargo build --release -p rp-fmu --lib` with the exports of `standard` alone and
/// returns the cdylib it produced, read from Cargo's JSON messages. Each standard builds in a
/// target directory of its own (`<target>/fmu-<prefix>`), so that the two feature sets do not
/// overwrite each other's library and each stays cached.
pub fn compile(standard: Standard) -> Result<PathBuf> {
    let target = target_directory()?.join(format!("fmu-{}", standard.prefix()));
    let mut child = cargo()
        .args([
            "build",
            "--release",
            "-p",
            "rp-fmu",
            "--lib",
            "--no-default-features",
            "--features",
            standard.prefix(),
            "--message-format=json-render-diagnostics",
            "--target-dir",
        ])
        .arg(&target)
        .arg("--manifest-path")
        .arg(workspace_manifest())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .stdin(Stdio::null())
        .spawn()
        .context("starting cargo build")?;
    let stdout = child.stdout.take().context("cargo build has no stdout")?;
    let mut so = None;
    for line in std::io::BufReader::new(stdout).lines() {
        let line = line.context("reading cargo build's output")?;
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(&line) else {
            // Not a JSON message (a build script's output, say): show it.
            println!("{line}");
            continue;
        };
        if msg["reason"] == "compiler-artifact"
            && msg["target"]["name"] == "rp_fmu"
            && msg["target"]["kind"]
                .as_array()
                .is_some_and(|k| k.iter().any(|k| k == "cdylib"))
        {
            so = msg["filenames"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|f| f.as_str())
                .find(|f| f.ends_with(".so"))
                .map(PathBuf::from);
        }
    }
    let status = child.wait().context("waiting for cargo build")?;
    ensure!(
        status.success(),
        "cargo build --release -p rp-fmu --lib failed ({status})"
    );
    match so {
        Some(p) if p.is_file() => Ok(p),
        Some(p) => bail!("cargo reported {} but it does not exist", p.display()),
        None => bail!("cargo build reported no cdylib of rp-fmu (is crate-type cdylib set?)"),
    }
}

/// Writes `<workspace>/modelDescription/<Identifier>.xml` (FMI 2.0) and
/// `<workspace>/modelDescription/fmi3/<Identifier>.xml` (FMI 3.0) for every model with `date`.
pub fn write_descriptions(workspace: &Path, date: &str) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    type Writer = fn(ModelKind, &str) -> String;
    let writers: [(&str, Writer); 2] = [
        ("", xml::model_description),
        ("fmi3", xml3::model_description),
    ];
    for (sub, write) in writers {
        let dir = workspace.join("modelDescription").join(sub);
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        for kind in ModelKind::ALL {
            let path = dir.join(format!("{}.xml", kind.identifier()));
            std::fs::write(&path, write(kind, date))
                .with_context(|| format!("writing {}", path.display()))?;
            written.push(path);
        }
    }
    Ok(written)
}

/// Compiles the library for each standard, checks its exports, writes the model descriptions
/// into the workspace and packs `<out_dir>/<Identifier>.fmu` (FMI 2.0) and
/// `<out_dir>/fmi3/<Identifier>.fmu` (FMI 3.0) for every model.
pub fn build(out_dir: &Path) -> Result<BuildOutput> {
    build_with(out_dir, &BuildOptions::default())
}

/// [`build`] with options.
pub fn build_with(out_dir: &Path, opts: &BuildOptions) -> Result<BuildOutput> {
    let so = compile(Standard::Fmi2)?;
    let so3 = compile(Standard::Fmi3)?;
    let workspace = workspace_root()?;
    let date = xml::generation_date();
    let descriptions = write_descriptions(&workspace, &date)?;
    let check = |so: &Path, standard| {
        let r = symbols::check(so, standard).map_err(|e| format!("{e:#}"));
        match &r {
            Err(e) if opts.check_symbols => bail!("{e}"),
            Err(e) => eprintln!("warning: {e}"),
            Ok(_) => {}
        }
        Ok(r)
    };
    let symbols = check(&so, Standard::Fmi2)?;
    let symbols3 = check(&so3, Standard::Fmi3)?;
    let fmus = ModelKind::ALL
        .into_iter()
        .map(|kind| package::package_with_date(kind, &so, out_dir, &date))
        .collect::<Result<Vec<_>>>()?;
    let fmus3 = ModelKind::ALL
        .into_iter()
        .map(|kind| package::package3(kind, &so3, &out_dir.join("fmi3"), &date))
        .collect::<Result<Vec<_>>>()?;
    Ok(BuildOutput {
        so,
        symbols,
        so3,
        symbols3,
        descriptions,
        fmus,
        fmus3,
    })
}
