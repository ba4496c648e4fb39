//! The command line: help, exit codes and error messages, and short runs of the built FMUs.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn fmu_build(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(args)
        .output()
        .expect("running fmu-build")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn every_subcommand_has_help() {
    for (cmd, option) in [
        ("build", "--out"),
        ("run", "--set"),
        ("cosim", "--set-drive"),
        ("check", "<SO>"),
        ("experiments", "--fmus"),
        ("sweep", "--param"),
        ("modes", "--sweep"),
        ("linearize", "--out"),
        ("docs", "--guide"),
    ] {
        let o = fmu_build(&[cmd, "--help"]);
        assert!(o.status.success(), "{cmd} --help: {}", stderr(&o));
        assert!(stdout(&o).contains(option), "{cmd} --help lacks {option}");
    }
}

#[test]
fn usage_errors_exit_1_with_a_message() {
    for args in [
        vec!["frobnicate"],
        vec!["build"],
        vec!["run", "x.fmu", "--set", "supply.f"],
        vec!["run", "x.fmu", "--set", "supply.f=fast"],
        vec!["run", "x.fmu", "--stop", "soon"],
    ] {
        let o = fmu_build(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains("error"), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn a_missing_fmu_is_named() {
    let o = fmu_build(&["run", "/nonexistent/RPSystem.fmu"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.starts_with("error: "), "{e}");
    assert!(e.contains("/nonexistent/RPSystem.fmu"), "{e}");
}

#[test]
fn the_analyses_open_fmus_through_the_hardened_reader() {
    // fmu-host's archive reader refuses what is not an FMU before anything of it is read;
    // `modes` and `linearize` open their FMU through it (fmu-host/tests/hostile_archives.rs has
    // the whole set of hostile archives).
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("script.fmu");
    std::fs::write(&path, b"#!/bin/sh\necho not a zip\n").unwrap();
    let err = format!(
        "{:#}",
        fmu_build::analysis::modes::model_of(&path).expect_err("refused")
    );
    assert!(
        err.contains("refusing") && err.contains("not a zip archive"),
        "{err}"
    );
    let o = fmu_build(&["modes", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not a zip archive"), "{}", stderr(&o));
}

#[test]
fn check_names_the_missing_functions() {
    // The CLI binary itself exports no FMI function.
    let o = fmu_build(&["check", env!("CARGO_BIN_EXE_fmu-build")]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("missing (44)") && e.contains("fmi2DoStep"),
        "{e}"
    );

    let o = fmu_build(&["check", concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not an object file"), "{}", stderr(&o));
}

fn extract_binary(fmu: &Path, id: &str, dir: &Path) -> std::path::PathBuf {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut entry = zip.by_name(&format!("binaries/linux64/{id}.so")).unwrap();
    let out = dir.join(format!("{id}.so"));
    std::io::copy(&mut entry, &mut std::fs::File::create(&out).unwrap()).unwrap();
    out
}

#[test]
fn check_accepts_the_packaged_binary() {
    let dir = tempfile::tempdir().unwrap();
    let so = extract_binary(&common::fmu("RPSystem"), "RPSystem", dir.path());
    let o = fmu_build(&["check", so.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("exactly the 44"), "{}", stdout(&o));
    let glibc = stdout(&o)
        .split("needs GLIBC_2.")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|m| m.parse::<u32>().ok())
        .unwrap_or_else(|| panic!("no glibc version in {}", stdout(&o)));
    assert!(glibc <= 17, "{}", stdout(&o));
}

/// The opt-out: `build --native-link` links with the system toolchain, warns that the binary
/// exceeds the floor (on a build machine with a newer glibc) and `check` then fails naming it.
#[test]
fn a_native_link_is_reported_and_check_names_the_versions_above_the_floor() {
    let out = tempfile::tempdir().unwrap();
    let o = fmu_build(&[
        "build",
        "--native-link",
        "--out",
        out.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("(Native link)"), "{}", stdout(&o));
    let so = extract_binary(&out.path().join("RPSystem.fmu"), "RPSystem", out.path());
    let deps = fmu_build::packaging::dependencies::read(&std::fs::read(&so).unwrap()).unwrap();
    let c = fmu_build(&["check", so.to_str().unwrap()]);
    assert!(stdout(&c).contains("exactly the 44"), "{}", stdout(&c));
    match deps.max_glibc() {
        Some(max) if max > fmu_build::packaging::dependencies::GLIBC_FLOOR => {
            assert!(
                stderr(&o).contains("warning (native link)"),
                "{}",
                stderr(&o)
            );
            assert_eq!(c.status.code(), Some(1), "{}", stdout(&c));
            let e = stderr(&c);
            assert!(e.contains(&format!("needs {max} at most")), "{e}");
            assert!(
                e.contains("versions above GLIBC_2.17") && e.contains(&max.to_string()),
                "{e}"
            );
        }
        // A build machine with an old glibc links within the floor natively too.
        _ => assert!(c.status.success(), "{}", stderr(&c)),
    }
}

#[test]
fn run_writes_a_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out.csv");
    let fmu = common::fmu("RPSystem");
    let o = fmu_build(&[
        "run",
        fmu.to_str().unwrap(),
        "--stop",
        "0.01",
        "--set",
        "supply.f=40",
        "--output",
        "motor.speed",
        "--output",
        "supply.mode",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("motor.speed"), "{}", stdout(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "\"time\",\"motor.speed\",\"supply.mode\"");
    assert_eq!(lines.len(), 1 + 101, "header, the start and 100 steps");
    assert!(lines[101].starts_with("0.01,"), "{}", lines[101]);
    assert!(lines[101].ends_with(",1"), "direct mode: {}", lines[101]);
}

#[test]
fn run_times_every_dostep_and_the_fixed_step_runs_in_both_standards() {
    // The timing report of the fixed method, FMI 2.0 and FMI 3.0 alike, each DoStep's fastest
    // of two runs; and the two standards' results of the fixed method equal.
    let dir = tempfile::tempdir().unwrap();
    let mut csvs = Vec::new();
    for (k, fmu) in [
        common::fmu("RPSystem"),
        common::fmu_dir().join("fmi3/RPSystem.fmu"),
    ]
    .iter()
    .enumerate()
    {
        let csv = dir.path().join(format!("fixed{k}.csv"));
        let o = fmu_build(&[
            "run",
            fmu.to_str().unwrap(),
            "--stop",
            "0.02",
            "--step",
            "1e-4",
            "--set",
            "solver.method=3",
            "--output",
            "arm.w_tip",
            "--output",
            "inverter.u_a",
            "--csv",
            csv.to_str().unwrap(),
            "--timing",
            "--warmup",
            "5",
            "--repeat",
            "2",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let out = stdout(&o);
        assert!(
            out.contains(
                "DoStep latency over 195 DoSteps of 0.0001 s (the first 5 excluded as warm-up"
            ),
            "{out}"
        );
        for part in [
            "mean ",
            "median ",
            "99 % ",
            "99.9 % ",
            "max ",
            "max / median ",
            "of the real-time budget",
            "fastest of 2 runs",
        ] {
            assert!(out.contains(part), "{part:?} in {out}");
        }
        csvs.push(std::fs::read_to_string(&csv).unwrap());
    }
    assert_eq!(
        csvs[0], csvs[1],
        "FMI 2.0 and FMI 3.0 give the fixed step's results alike"
    );
    // --warmup and --repeat belong to --timing.
    let fmu = common::fmu("RPSystem");
    let o = fmu_build(&["run", fmu.to_str().unwrap(), "--repeat", "3"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("--timing"), "{}", stderr(&o));
}

#[test]
fn run_refuses_an_unknown_output() {
    let fmu = common::fmu("RPSystem");
    let o = fmu_build(&["run", fmu.to_str().unwrap(), "--output", "motor.sped"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.contains("motor.sped") && e.contains("motor.speed"), "{e}");
}

#[test]
fn cosim_runs_from_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("co.csv");
    let (drive, arm) = (common::fmu("RPDrive"), common::fmu("FlexibleArm"));
    let o = fmu_build(&[
        "cosim",
        "--drive",
        drive.to_str().unwrap(),
        "--arm",
        arm.to_str().unwrap(),
        "--stop",
        "0.01",
        "--set-drive",
        "supply.f=50",
        "--set-arm",
        "arm.n_modes=2",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("\"time\",\"motor.speed\""), "{header}");
    assert!(header.contains("\"arm.w_tip\""), "{header}");
    // Swapped FMUs cannot be coupled, and the error says why.
    let o = fmu_build(&[
        "cosim",
        "--drive",
        arm.to_str().unwrap(),
        "--arm",
        drive.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot be coupled"), "{}", stderr(&o));
}

#[test]
fn docs_writes_the_reference_tables_and_the_chapters_sections() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("reference");
    let guide = dir.path().join("guide");
    std::fs::create_dir_all(&guide).unwrap();
    let marked = format!(
        "# A chapter\n\n{}arm. -->\n{}\n",
        fmu_build::packaging::reference::BEGIN,
        fmu_build::packaging::reference::END
    );
    std::fs::write(guide.join("chapter.md"), &marked).unwrap();
    std::fs::write(guide.join("plain.md"), "# No table\n").unwrap();
    let o = fmu_build(&[
        "docs",
        "--out",
        out.to_str().unwrap(),
        "--guide",
        guide.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for name in ["README.md", "RPDrive.md", "FlexibleArm.md", "RPSystem.md"] {
        let text = std::fs::read_to_string(out.join(name)).unwrap();
        assert!(text.starts_with("# "), "{name}");
    }
    let chapter = std::fs::read_to_string(guide.join("chapter.md")).unwrap();
    assert!(chapter.contains("| `arm.E` |") && !chapter.contains("`motor.R`"));
    assert_eq!(
        std::fs::read_to_string(guide.join("plain.md")).unwrap(),
        "# No table\n"
    );
}
