//! The whole build: compile the cdylib once per standard, check its exports and dependencies,
//! write the model descriptions into the workspace and pack the three FMUs of each standard.

use super::{dependencies, package, symbols, xml, xml3};
use crate::packaging::portable::{self, Linking};
use anyhow::{bail, ensure, Context, Result};
use fmu_host::Standard;
use rp_fmu::variables::ModelKind;
use std::fs::File;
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
    /// Its glibc versions and libraries, or why they exceed the floor (an error only reported
    /// for a native link).
    pub dependencies: Result<dependencies::Dependencies, String>,
    /// How it was linked.
    pub linking: Linking,
    /// The compiled FMI 3.0 shared object.
    pub so3: PathBuf,
    /// Its export check.
    pub symbols3: Result<symbols::Report, String>,
    /// Its glibc versions and libraries (checked like the FMI 2.0 one's).
    pub dependencies3: Result<dependencies::Dependencies, String>,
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
    /// Portable (default; `RP_FMU_NATIVE_LINK=1` makes it native) or native link. A portable
    /// binary that needs more than glibc 2.17 or a library outside
    /// [`dependencies::ALLOWED_LIBRARIES`] fails the build; a native one is only reported,
    /// since it needs the build machine's glibc by choice.
    pub linking: Linking,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            check_symbols: true,
            linking: Linking::from_env(),
        }
    }
}

/// The manifest of the workspace this crate belongs to.
fn workspace_manifest() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../Cargo.toml")
}

fn cargo_path() -> PathBuf {
    std::env::var_os("CARGO").map_or_else(|| "cargo".into(), PathBuf::from)
}

fn cargo() -> Command {
    Command::new(cargo_path())
}

/// One field of `cargo metadata` for this workspace.
fn metadata(field: &str) -> Result<PathBuf> {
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
    Ok(PathBuf::from(value))
}

/// The workspace root, as Cargo reports it.
pub fn workspace_root() -> Result<PathBuf> {
    metadata("workspace_root")
}

/// The target directory, as Cargo reports it (`CARGO_TARGET_DIR` and config honoured).
pub fn target_dir() -> Result<PathBuf> {
    metadata("target_directory")
}

/// What [`compile`] builds.
#[derive(Clone, Debug)]
pub struct CompileOptions {
    /// Portable (the default, see [`portable`]) or native link.
    pub linking: Linking,
    /// The standard whose exports the library has (its cargo feature, alone: the default
    /// features, both standards, are off), so that each binary exports exactly its API.
    pub standard: Standard,
    /// Further cargo features of rp-fmu to turn on (tests only).
    pub features: Vec<String>,
}

impl Default for CompileOptions {
    fn default() -> Self {
        CompileOptions {
            linking: Linking::from_env(),
            standard: Standard::Fmi2,
            features: Vec::new(),
        }
    }
}

/// The one place the library is built: `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`
/// (installing the tools on first use) or `cargo build` for a native link, in release mode with
/// the standard's feature and `opts.features`. Returns a private copy of the cdylib, found from
/// Cargo's JSON messages and copied to
/// `<target>/fmu-build/<linking>-<standard>[-<features>]/librp_fmu.so` while a lock is held,
/// since another build may start right after this one. Each feature set has its own Cargo
/// target directory below that folder.
pub fn compile(opts: &CompileOptions) -> Result<PathBuf> {
    let target = target_dir()?;
    let mut name = match opts.linking {
        Linking::Portable => "portable".to_string(),
        Linking::Native => "native".to_string(),
    };
    let features: Vec<&str> = std::iter::once(opts.standard.prefix())
        .chain(opts.features.iter().map(String::as_str))
        .collect();
    for f in &features {
        name += "-";
        name += f;
    }
    let dir = target.join("fmu-build").join(&name);
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let lock_path = target.join("fmu-build").join("compile.lock");
    let lock =
        File::create(&lock_path).with_context(|| format!("creating {}", lock_path.display()))?;
    lock.lock()
        .with_context(|| format!("locking {}", lock_path.display()))?;

    let mut cmd = match opts.linking {
        Linking::Portable => {
            let tools = portable::ensure_tools(&target.join("tools"), &cargo_path())?;
            let mut cmd = tools.command();
            cmd.args(["--target", portable::TARGET]);
            cmd
        }
        Linking::Native => {
            let mut cmd = cargo();
            cmd.arg("build");
            cmd
        }
    };
    cmd.args([
        "--release",
        "-p",
        "rp-fmu",
        "--lib",
        "--message-format=json-render-diagnostics",
        "--no-default-features",
    ]);
    // A target directory of its own: Cargo writes every feature set of a cdylib to the same
    // file, so sharing one would relink at every switch between feature sets.
    cmd.arg("--features")
        .arg(features.join(","))
        .arg("--target-dir")
        .arg(dir.join("cargo-target"));
    let what = format!("{cmd:?}");
    let built = run_cargo(cmd.arg("--manifest-path").arg(workspace_manifest()), &what)?;
    let copy = dir.join("librp_fmu.so");
    let partial = dir.join("librp_fmu.so.partial");
    std::fs::copy(&built, &partial)
        .with_context(|| format!("copying {} to {}", built.display(), partial.display()))?;
    // The rename is atomic: a reader of the previous copy keeps reading the previous file.
    std::fs::rename(&partial, &copy)
        .with_context(|| format!("renaming {} to {}", partial.display(), copy.display()))?;
    Ok(copy)
}

/// Runs a `cargo build`-like command with JSON messages and returns the cdylib of rp-fmu.
fn run_cargo(cmd: &mut Command, what: &str) -> Result<PathBuf> {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .stdin(Stdio::null())
        .spawn()
        .with_context(|| format!("starting {what}"))?;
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
    ensure!(status.success(), "{what} failed ({status})");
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
        for kind in ModelKind::PACKAGED {
            let path = dir.join(format!("{}.xml", kind.identifier()));
            // Renamed into place: the drift test may read the file while a build rewrites it.
            let partial = dir.join(format!(
                ".{}.xml.{}.partial",
                kind.identifier(),
                std::process::id()
            ));
            std::fs::write(&partial, write(kind, date))
                .and_then(|()| std::fs::rename(&partial, &path))
                .with_context(|| format!("writing {}", path.display()))?;
            written.push(path);
        }
    }
    Ok(written)
}

/// Compiles the library for each standard, checks its exports and dependencies, writes the
/// model descriptions into the workspace and packs `<out_dir>/<Identifier>.fmu` (FMI 2.0) and
/// `<out_dir>/fmi3/<Identifier>.fmu` (FMI 3.0) for every model and the controller (its
/// default design, designs/lqg.json).
pub fn build(out_dir: &Path) -> Result<BuildOutput> {
    build_with(out_dir, &BuildOptions::default())
}

/// Packs RPController of the design file `design` as `<out_dir>/RPController.fmu` (FMI 2.0)
/// and `<out_dir>/fmi3/RPController.fmu` (FMI 3.0), compiling the library for each standard
/// (a no-op when it is current). The design becomes this process's controller design: call
/// it before anything else reads RPController's variables. Returns the two archives.
pub fn controller(design: &Path, out_dir: &Path, opts: &BuildOptions) -> Result<[PathBuf; 2]> {
    let text =
        std::fs::read_to_string(design).with_context(|| format!("reading {}", design.display()))?;
    rp_fmu::variables::controller::install_text(&text)
        .map_err(|e| anyhow::anyhow!("{}: {e}", design.display()))?;
    let compile_for = |standard| {
        compile(&CompileOptions {
            linking: opts.linking,
            standard,
            features: Vec::new(),
        })
    };
    let so = compile_for(Standard::Fmi2)?;
    let so3 = compile_for(Standard::Fmi3)?;
    let date = xml::generation_date();
    let kind = ModelKind::RpController;
    Ok([
        package::package_with_date(kind, &so, out_dir, &date)?,
        package::package3(kind, &so3, &out_dir.join("fmi3"), &date)?,
    ])
}

/// [`build`] with options.
pub fn build_with(out_dir: &Path, opts: &BuildOptions) -> Result<BuildOutput> {
    let compile_for = |standard| {
        compile(&CompileOptions {
            linking: opts.linking,
            standard,
            features: Vec::new(),
        })
    };
    let so = compile_for(Standard::Fmi2)?;
    let so3 = compile_for(Standard::Fmi3)?;
    let workspace = workspace_root()?;
    let date = xml::generation_date();
    let descriptions = write_descriptions(&workspace, &date)?;
    let check = |so: &Path, standard| -> Result<_> {
        let symbols = symbols::check(so, standard).map_err(|e| format!("{e:#}"));
        if let Err(e) = &symbols {
            if opts.check_symbols {
                bail!("{e}");
            }
            eprintln!("warning: {e}");
        }
        let dependencies = dependencies::check(so).map_err(|e| format!("{e:#}"));
        if let Err(e) = &dependencies {
            if opts.linking == Linking::Portable {
                bail!("{e}");
            }
            eprintln!("warning (native link): {e}");
        }
        Ok((symbols, dependencies))
    };
    let (symbols, dependencies) = check(&so, Standard::Fmi2)?;
    let (symbols3, dependencies3) = check(&so3, Standard::Fmi3)?;
    let fmus = ModelKind::PACKAGED
        .into_iter()
        .map(|kind| package::package_with_date(kind, &so, out_dir, &date))
        .collect::<Result<Vec<_>>>()?;
    let fmus3 = ModelKind::PACKAGED
        .into_iter()
        .map(|kind| package::package3(kind, &so3, &out_dir.join("fmi3"), &date))
        .collect::<Result<Vec<_>>>()?;
    Ok(BuildOutput {
        so,
        symbols,
        dependencies,
        linking: opts.linking,
        so3,
        symbols3,
        dependencies3,
        descriptions,
        fmus,
        fmus3,
    })
}
