//! The whole build: compile the cdylib, check its exports, write the model descriptions into
//! the workspace and pack the three FMUs.

use crate::{package, symbols, xml};
use anyhow::{bail, ensure, Context, Result};
use rp_fmu::variables::ModelKind;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// What [`build_with`] produced.
#[derive(Clone, Debug)]
pub struct BuildOutput {
    /// The compiled shared object.
    pub so: PathBuf,
    /// Its export check (also when the check was not enforced).
    pub symbols: Result<symbols::Report, String>,
    /// `<workspace>/modelDescription/<Identifier>.xml`.
    pub descriptions: Vec<PathBuf>,
    /// `<out_dir>/<Identifier>.fmu`.
    pub fmus: Vec<PathBuf>,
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
    let root = meta["workspace_root"]
        .as_str()
        .context("cargo metadata gave no workspace_root")?;
    Ok(PathBuf::from(root))
}

/// Runs `cargo build --release -p rp-fmu --lib` and returns the cdylib it produced, read from
/// Cargo's JSON messages so that a custom target directory is honoured.
pub fn compile() -> Result<PathBuf> {
    let mut child = cargo()
        .args([
            "build",
            "--release",
            "-p",
            "rp-fmu",
            "--lib",
            "--message-format=json-render-diagnostics",
            "--manifest-path",
        ])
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

/// Writes `<workspace>/modelDescription/<Identifier>.xml` for every model with `date`.
pub fn write_descriptions(workspace: &Path, date: &str) -> Result<Vec<PathBuf>> {
    let dir = workspace.join("modelDescription");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    ModelKind::ALL
        .into_iter()
        .map(|kind| {
            let path = dir.join(format!("{}.xml", kind.identifier()));
            std::fs::write(&path, xml::model_description(kind, date))
                .with_context(|| format!("writing {}", path.display()))?;
            Ok(path)
        })
        .collect()
}

/// Compiles the library, checks its exports, writes the model descriptions into the workspace
/// and packs `<out_dir>/<Identifier>.fmu` for every model.
pub fn build(out_dir: &Path) -> Result<BuildOutput> {
    build_with(out_dir, &BuildOptions::default())
}

/// [`build`] with options.
pub fn build_with(out_dir: &Path, opts: &BuildOptions) -> Result<BuildOutput> {
    let so = compile()?;
    let workspace = workspace_root()?;
    let date = xml::generation_date();
    let descriptions = write_descriptions(&workspace, &date)?;
    let symbols = symbols::check(&so).map_err(|e| format!("{e:#}"));
    if let Err(e) = &symbols {
        if opts.check_symbols {
            bail!("{e}");
        }
        eprintln!("warning: {e}");
    }
    let fmus = ModelKind::ALL
        .into_iter()
        .map(|kind| package::package_with_date(kind, &so, out_dir, &date))
        .collect::<Result<Vec<_>>>()?;
    Ok(BuildOutput {
        so,
        symbols,
        descriptions,
        fmus,
    })
}
