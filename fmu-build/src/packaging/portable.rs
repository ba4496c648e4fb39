//! The portable link: `cargo zigbuild` with zig from PyPI links the library against glibc 2.17
//! stubs, so the FMUs load on every Linux from manylinux2014 (CentOS 7) on, whatever glibc the
//! build machine has.
//!
//! Both tools are pinned and installed on first use into `<target>/tools` (a Python virtual
//! environment holding the `ziglang` wheel, and `cargo install --root`), then reused: a fresh
//! machine needs only Rust and Python 3 with pip, and nothing lands outside the project.

use anyhow::{ensure, Context, Result};
use std::ffi::OsString;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The PyPI `ziglang` version (zig 0.17.1).
pub const ZIGLANG_VERSION: &str = "0.17.1";
/// The crates.io `cargo-zigbuild` version.
pub const CARGO_ZIGBUILD_VERSION: &str = "0.25.0";
/// The target given to `cargo zigbuild`: the host triple with the glibc version to link against.
pub const TARGET: &str = "x86_64-unknown-linux-gnu.2.17";
/// The folder under the target directory that Cargo writes that target to.
pub const TARGET_TRIPLE: &str = "x86_64-unknown-linux-gnu";
/// Set to `1` to link natively with the system's toolchain instead (the binaries then need the
/// build machine's glibc, and the build's dependency check fails unless it is old enough).
pub const NATIVE_LINK_ENV: &str = "RP_FMU_NATIVE_LINK";

/// How the library is linked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Linking {
    /// `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17` (the default).
    Portable,
    /// Plain `cargo build` with the system linker.
    Native,
}

impl Linking {
    /// [`Linking::Native`] when `RP_FMU_NATIVE_LINK` is `1`, else [`Linking::Portable`].
    pub fn from_env() -> Linking {
        match std::env::var(NATIVE_LINK_ENV) {
            Ok(v) if v == "1" => Linking::Native,
            _ => Linking::Portable,
        }
    }
}

/// The installed tools.
#[derive(Clone, Debug)]
pub struct Tools {
    /// `<tools>/bin/cargo-zigbuild`.
    pub cargo_zigbuild: PathBuf,
    /// The virtual environment's Python, which runs zig as `python -m ziglang`.
    pub python: PathBuf,
    /// `<tools>`: zig's and cargo-zigbuild's caches live below it.
    pub dir: PathBuf,
}

impl Tools {
    /// `cargo zigbuild` with its environment: zig from the virtual environment, caches inside
    /// the tools folder.
    pub fn command(&self) -> Command {
        let mut cmd = Command::new(&self.cargo_zigbuild);
        cmd.arg("zigbuild")
            .env("CARGO_ZIGBUILD_PYTHON_PATH", &self.python)
            .env(
                "CARGO_ZIGBUILD_CACHE_DIR",
                self.dir.join("cache/cargo-zigbuild"),
            )
            .env("ZIG_GLOBAL_CACHE_DIR", self.dir.join("cache/zig"))
            .env("ZIG_LOCAL_CACHE_DIR", self.dir.join("cache/zig"));
        cmd
    }
}

/// What the stamp file holds once both tools are installed.
fn stamp_text() -> String {
    format!("ziglang {ZIGLANG_VERSION}\ncargo-zigbuild {CARGO_ZIGBUILD_VERSION}\n")
}

fn run(cmd: &mut Command, what: &str) -> Result<()> {
    let status = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::inherit())
        .stderr(Stdio::inherit())
        .status()
        .with_context(|| format!("starting {what}"))?;
    ensure!(status.success(), "{what} failed ({status})");
    Ok(())
}

/// Makes the virtual environment and installs the pinned `ziglang` into it. Debian's python3
/// without python3-venv has no ensurepip: then the environment is made without pip and the
/// interpreter's own pip installs into it (as tests/run_all.sh does).
fn install_ziglang(venv: &Path) -> Result<()> {
    let python: OsString = std::env::var_os("PYTHON").unwrap_or_else(|| "python3".into());
    let _ = std::fs::remove_dir_all(venv);
    let spec = format!("ziglang=={ZIGLANG_VERSION}");
    let pip = ["install", "--no-input", "--disable-pip-version-check", "-q"];
    let with_pip = Command::new(&python)
        .args(["-m", "venv"])
        .arg(venv)
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if with_pip {
        run(
            Command::new(venv.join("bin/python"))
                .args(["-m", "pip"])
                .args(pip)
                .arg(&spec),
            "pip install ziglang",
        )
    } else {
        let _ = std::fs::remove_dir_all(venv);
        run(
            Command::new(&python)
                .args(["-m", "venv", "--without-pip"])
                .arg(venv),
            "python3 -m venv",
        )?;
        run(
            Command::new(&python)
                .args(["-m", "pip", "--python"])
                .arg(venv.join("bin/python"))
                .args(pip)
                .arg(&spec),
            "pip install ziglang",
        )
    }
}

/// Returns the tools in `dir`, installing them first when they are missing or of another
/// version. Several processes may call this at once (test binaries do): a lock file in `dir`
/// lets one install while the others wait.
pub fn ensure_tools(dir: &Path, cargo: &Path) -> Result<Tools> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let lock_path = dir.join("install.lock");
    let lock =
        File::create(&lock_path).with_context(|| format!("creating {}", lock_path.display()))?;
    lock.lock()
        .with_context(|| format!("locking {}", lock_path.display()))?;
    let tools = Tools {
        cargo_zigbuild: dir.join("bin/cargo-zigbuild"),
        python: dir.join("zig-venv/bin/python"),
        dir: dir.to_path_buf(),
    };
    let stamp = dir.join("installed");
    let installed = std::fs::read_to_string(&stamp).is_ok_and(|s| s == stamp_text())
        && tools.cargo_zigbuild.is_file()
        && tools.python.is_file();
    if installed {
        return Ok(tools);
    }
    eprintln!(
        "fmu-build: installing the portable linker into {} (ziglang {ZIGLANG_VERSION} from PyPI, \
         cargo-zigbuild {CARGO_ZIGBUILD_VERSION} from crates.io; once)",
        dir.display()
    );
    let _ = std::fs::remove_file(&stamp);
    let install = || -> Result<()> {
        install_ziglang(&dir.join("zig-venv"))?;
        run(
            Command::new(cargo)
                .args(["install", "--locked", "--quiet", "--root"])
                .arg(dir)
                .arg(format!("cargo-zigbuild@{CARGO_ZIGBUILD_VERSION}")),
            "cargo install cargo-zigbuild",
        )?;
        run(
            Command::new(&tools.python).args(["-m", "ziglang", "version"]),
            "zig (python -m ziglang version)",
        )
    };
    install().with_context(|| {
        format!(
            "could not install the portable linker into {} (needs Python 3 with pip and access \
             to PyPI and crates.io); set {NATIVE_LINK_ENV}=1 to link with the system's \
             toolchain instead",
            dir.display()
        )
    })?;
    std::fs::write(&stamp, stamp_text()).with_context(|| format!("writing {}", stamp.display()))?;
    Ok(tools)
}
