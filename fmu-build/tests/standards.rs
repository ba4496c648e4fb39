//! One host for both standards: every subcommand of fmu-build run on the FMI 2.0 FMUs and on
//! the FMI 3.0 FMUs of the same models (`RP_FMU_DIR` and `RP_FMU_DIR/fmi3`, default
//! `<workspace>/target/fmus`) gives the same results, and `cosim` couples FMUs of mixed
//! standards; the two FMU sets are equal by design (tests/fmi3.rs shows FMI 3.0 equal to FMI
//! 2.0 bit for bit), so results are compared to 1e-12 of each column's peak and the largest
//! difference is printed (measured: 0, every file byte-identical; `modes`, `linearize` and
//! `campbell` must agree byte for byte). The host's FMI 3.0 calls
//! are checked here too: the wrong token, calls out of sequence, logging, arrays.

mod common;

use fmu_host::importer::{Fmu, Status};
use fmu_host::Standard;
use rp_fmu::variables::ModelKind;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Both standards, with the folder of their FMUs under `RP_FMU_DIR`.
const STANDARDS: [(Standard, &str); 2] = [(Standard::Fmi2, ""), (Standard::Fmi3, "fmi3/")];

fn fmu(prefix: &str, id: &str) -> PathBuf {
    common::fmu(&format!("{prefix}{id}"))
}

/// Runs fmu-build with `args`; panics with its stderr unless it succeeds.
fn fmu_build(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(args)
        .output()
        .expect("running fmu-build");
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 path")
}

/// A CSV as (header, rows of fields).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| rec.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// Asserts that the CSVs `a` and `b` have the same header and rows, numbers equal to 1e-12 of
/// their column's peak (fields that are not numbers equal); returns the largest difference
/// relative to the peak.
fn same_csv(a: &Path, b: &Path) -> f64 {
    let (ha, ra) = read_csv(a);
    let (hb, rb) = read_csv(b);
    assert_eq!(ha, hb, "{} against {}", a.display(), b.display());
    assert_eq!(
        ra.len(),
        rb.len(),
        "{} against {}",
        a.display(),
        b.display()
    );
    let mut worst = 0.0f64;
    for c in 0..ha.len() {
        let peak = ra
            .iter()
            .filter_map(|r| r[c].parse::<f64>().ok())
            .fold(0.0f64, |m, x| m.max(x.abs()));
        for (x, y) in ra.iter().zip(&rb) {
            match (x[c].parse::<f64>(), y[c].parse::<f64>()) {
                (Ok(p), Ok(q)) => {
                    let d = (p - q).abs() / peak.max(f64::MIN_POSITIVE);
                    worst = worst.max(if p == q { 0.0 } else { d });
                    assert!(
                        p == q || d <= 1e-12,
                        "{}: {} differs: {p} against {q} ({d:e} of its peak)",
                        a.display(),
                        ha[c]
                    );
                }
                _ => assert_eq!(x[c], y[c], "{}: column {}", a.display(), ha[c]),
            }
        }
    }
    worst
}

#[test]
fn run_gives_the_same_results_on_both_standards() {
    let dir = tempfile::tempdir().unwrap();
    let mut worst = 0.0f64;
    let cases: [(&str, &[&str]); 5] = [
        ("RPDrive", &[]),
        ("FlexibleArm", &[]),
        ("RPSystem", &[]),
        // The servo, and Integer (Int32) and Enumeration (Int64 in FMI 3.0) start values.
        (
            "RPSystem",
            &[
                "--stop",
                "0.5",
                "--set",
                "supply.mode=5",
                "--set",
                "arm.n_modes=4",
                "--set",
                "solver.method=1",
            ],
        ),
        // Integer, Enumeration and array elements recorded (arm.f[2] a calculated parameter).
        (
            "FlexibleArm",
            &[
                "--stop",
                "0.1",
                "--output",
                "arm.n_modes",
                "--output",
                "solver.method",
                "--output",
                "arm.f[2]",
                "--output",
                "arm.w_mode[3]",
                "--output",
                "arm.w_tip",
            ],
        ),
    ];
    for (k, (id, extra)) in cases.iter().enumerate() {
        let csv = |prefix: &str| dir.path().join(format!("run{k}_{}.csv", prefix.len()));
        for (_, prefix) in STANDARDS {
            let path = fmu(prefix, id);
            let out = csv(prefix);
            let mut args = vec!["run", s(&path), "--csv", s(&out)];
            args.extend_from_slice(extra);
            fmu_build(&args);
        }
        worst = worst.max(same_csv(&csv(""), &csv("fmi3/")));
    }
    let (header, rows) = read_csv(&dir.path().join("run4_0.csv"));
    assert_eq!(
        header,
        [
            "time",
            "arm.n_modes",
            "solver.method",
            "arm.f[2]",
            "arm.w_mode[3]",
            "arm.w_tip"
        ]
    );
    assert_eq!(&rows[0][1..3], ["3", "2"]);
    assert!(rows[0][3].parse::<f64>().unwrap() > 0.0, "{:?}", rows[0]);
    println!("run: largest difference FMI 3.0 - FMI 2.0: {worst:e} of a column's peak");
}

#[test]
fn cosim_couples_mixed_standards_alike() {
    let dir = tempfile::tempdir().unwrap();
    let mut csvs = Vec::new();
    for (drive_std, drive) in STANDARDS {
        for (arm_std, arm) in STANDARDS {
            let out = dir
                .path()
                .join(format!("cosim_{drive_std:?}_{arm_std:?}.csv"));
            let (d, a) = (fmu(drive, "RPDrive"), fmu(arm, "FlexibleArm"));
            let text = fmu_build(&[
                "cosim",
                "--drive",
                s(&d),
                "--arm",
                s(&a),
                "--stop",
                "0.5",
                "--set-arm",
                "arm.n_modes=2",
                "--csv",
                s(&out),
            ]);
            assert!(text.contains("5001 rows"), "{text}");
            csvs.push(out);
        }
    }
    let worst = csvs[1..]
        .iter()
        .map(|c| same_csv(&csvs[0], c))
        .fold(0.0f64, f64::max);
    println!("cosim: 4 pairings, largest difference {worst:e} of a column's peak");
}

#[test]
fn sweep_gives_the_same_table_on_both_standards() {
    let dir = tempfile::tempdir().unwrap();
    let mut tables = Vec::new();
    for (standard, prefix) in STANDARDS {
        let out = dir.path().join(format!("{standard:?}"));
        let path = fmu(prefix, "RPDrive");
        fmu_build(&[
            "sweep",
            s(&path),
            "--param",
            "supply.f=30,40",
            "--vary",
            "screw.K=uniform:60:95",
            "--samples",
            "2",
            "--stop",
            "0.1",
            "--jobs",
            "2",
            "--out",
            s(&out),
        ]);
        tables.push(out.join("sweep_supply_f__screw_K.csv"));
    }
    let worst = same_csv(&tables[0], &tables[1]);
    println!("sweep: largest difference {worst:e} of a column's peak");
}

#[test]
fn modes_and_linearize_read_the_same_model_from_both_standards() {
    let dir = tempfile::tempdir().unwrap();
    for kind in ModelKind::ALL {
        let id = kind.identifier();
        let mut outputs = Vec::new();
        for (standard, prefix) in STANDARDS {
            let path = fmu(prefix, id);
            // The robot's models linearize at rest (supply.mode external), not on a start.
            let set: &[&str] = match kind {
                ModelKind::RpRobot | ModelKind::RpAxes => &["--set", "supply.mode=4"],
                _ => &[],
            };
            let table = fmu_build(&[&["modes", s(&path)], set].concat());
            let json = dir.path().join(format!("{id}_{standard:?}.json"));
            let said = fmu_build(&[&["linearize", s(&path), "--out", s(&json)], set].concat());
            // What it says, but the file it wrote.
            let said: Vec<String> = said
                .lines()
                .filter(|l| !l.starts_with("wrote "))
                .map(String::from)
                .collect();
            outputs.push((table, said, std::fs::read(&json).unwrap()));
        }
        assert_eq!(outputs[0], outputs[1], "{id}");
        assert!(outputs[0].0.contains(id), "{}", outputs[0].0);
    }
    let mut sweeps = Vec::new();
    for (standard, prefix) in STANDARDS {
        let out = dir.path().join(format!("sweep_{standard:?}"));
        let path = fmu(prefix, "RPSystem");
        fmu_build(&[
            "modes",
            s(&path),
            "--sweep",
            "supply.f",
            "--from",
            "20",
            "--to",
            "50",
            "--count",
            "3",
            "--out",
            s(&out),
        ]);
        sweeps.push(std::fs::read(out.join("modes_supply_f.csv")).unwrap());
    }
    assert_eq!(sweeps[0], sweeps[1]);
}

#[test]
fn campbell_gives_the_same_map_on_both_standards() {
    let dir = tempfile::tempdir().unwrap();
    let mut maps = Vec::new();
    for (standard, prefix) in STANDARDS {
        let out = dir.path().join(format!("campbell_{standard:?}"));
        let path = fmu(prefix, "RPSystem");
        let table = fmu_build(&[
            "campbell",
            s(&path),
            "--sweep",
            "supply.f=10:40:8",
            "--orders",
            "6,12",
            "--out",
            s(&out),
        ]);
        let table: Vec<String> = table
            .lines()
            .filter(|l| !l.starts_with("wrote "))
            .map(String::from)
            .collect();
        let files: Vec<Vec<u8>> = ["campbell_crossings.csv", "campbell.svg"]
            .iter()
            .map(|f| std::fs::read(out.join(f)).unwrap())
            .collect();
        maps.push((table, files));
    }
    assert!(
        maps[0].0.iter().any(|l| l.contains("arm")),
        "{:?}",
        maps[0].0
    );
    assert_eq!(maps[0], maps[1]);
}

#[test]
fn crosscheck_writes_both_trees_with_the_same_references() {
    let dir = tempfile::tempdir().unwrap();
    for (_, prefix) in STANDARDS {
        let fmus = common::fmu_dir().join(prefix);
        fmu_build(&["crosscheck", "--fmus", s(&fmus), "--out", s(dir.path())]);
    }
    let tree = |version: &str, id: &str| {
        dir.path()
            .join("fmus")
            .join(version)
            .join("cs/linux64/rp-fmu")
            .join(rp_fmu::fmi2::description::VERSION)
            .join(id)
    };
    for kind in ModelKind::ALL {
        let id = kind.identifier();
        let (two, three) = (tree("2.0", id), tree("3.0", id));
        assert_eq!(
            std::fs::read(three.join(format!("{id}.fmu"))).unwrap(),
            std::fs::read(fmu("fmi3/", id)).unwrap()
        );
        let readme = std::fs::read_to_string(three.join("README.md")).unwrap();
        assert!(readme.contains("FMI 3.0 co-simulation FMU"), "{readme}");
        assert!(readme.contains("fmi3DoStep"), "{readme}");
        let same = |file: String| {
            assert_eq!(
                std::fs::read(two.join(&file)).unwrap(),
                std::fs::read(three.join(&file)).unwrap(),
                "{id}: {file}"
            );
        };
        same(format!("{id}_in.csv"));
        if kind != ModelKind::FlexibleArm {
            // FlexibleArm's FMI 3.0 reference, two columns, fits 1 MB at every step.
            same(format!("{id}_ref.opt"));
        }
        let (h2, r2) = read_csv(&two.join(format!("{id}_ref.csv")));
        let (h3, r3) = read_csv(&three.join(format!("{id}_ref.csv")));
        if kind == ModelKind::FlexibleArm {
            // In FMI 3.0 arm.w_mode is one array, which a cross-check CSV cannot hold: its
            // elements are left out, the rest is the FMI 2.0 reference at its rows.
            assert_eq!(h3, ["time", "arm.w_tip", "arm.F_base"]);
            assert!(readme.contains("`arm.w_mode[1]`"), "{readme}");
            let cols: Vec<usize> = h3
                .iter()
                .map(|n| h2.iter().position(|m| m == n).unwrap())
                .collect();
            let mut matched = 0;
            for row in &r3 {
                if let Some(other) = r2.iter().find(|r| r[0] == row[0]) {
                    let picked: Vec<&String> = cols.iter().map(|c| &other[*c]).collect();
                    assert_eq!(row.iter().collect::<Vec<_>>(), picked, "t = {}", row[0]);
                    matched += 1;
                }
            }
            assert_eq!(matched, r2.len(), "every FMI 2.0 row is an FMI 3.0 row");
        } else {
            assert_eq!((h2, r2), (h3, r3), "{id}");
        }
    }
}

#[test]
fn the_host_makes_each_standards_calls_and_names_them() {
    for (standard, prefix) in STANDARDS {
        let p = standard.prefix();
        let fmu = Fmu::load(&fmu(prefix, "RPSystem")).unwrap();
        assert_eq!(fmu.model().standard, standard);
        // A wrong token is refused, and the refusal says why even with logging off.
        let err = fmu
            .instantiate_with("x", "{00000000-0000-0000-0000-000000000000}", false)
            .err()
            .expect("refused");
        let e = common::fmi_error(&err);
        assert_eq!(e.status, None);
        assert!(
            !e.messages.is_empty() && format!("{err:#}").contains(&format!("{p}Instantiate")),
            "{err:#}"
        );
        // Out of sequence: an error of this standard's call, with the FMU's message.
        let mut inst = fmu.instantiate("seq", false).unwrap();
        let err = inst.do_step(0.0, 1e-4).unwrap_err();
        let e = common::fmi_error(&err);
        assert_eq!(e.status, Some(Status::Error), "{err:#}");
        assert!(e.call.starts_with(&format!("{p}DoStep")), "{}", e.call);
        assert!(
            format!("{err:#}").contains(&format!("returned {p}Error")),
            "{err:#}"
        );
        assert!(
            e.messages
                .iter()
                .any(|m| m.text.contains("illegal call sequence") && m.instance == "seq"),
            "{err:#}"
        );
        inst.reset().unwrap();
        // A run: the experiment, an enumeration set and read, array elements by name.
        inst.setup_experiment(Some(1e-6), 0.0, Some(0.01)).unwrap();
        inst.set_integer("solver.method", 1).unwrap();
        inst.set_value("arm.n_modes", 4.0).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        for k in 0..100 {
            inst.do_step(k as f64 * 1e-4, 1e-4).unwrap();
        }
        assert_eq!(inst.get_integer("solver.method").unwrap(), 1);
        assert_eq!(inst.get_integer("arm.n_modes").unwrap(), 4);
        assert!(!inst.terminated().unwrap());
        assert!((inst.last_successful_time().unwrap() - 0.01).abs() < 1e-12);
        let w: Vec<f64> = (1..=6)
            .map(|i| inst.get_real(format!("arm.w_mode[{i}]").as_str()).unwrap())
            .collect();
        assert!(
            w[..4].iter().all(|x| *x != 0.0) && w[4..] == [0.0, 0.0],
            "{w:?}"
        );
        let vr = fmu.model().require("arm.w_mode[1]").unwrap().vr;
        let all = inst.get_reals(&[vr]).unwrap();
        match standard {
            // FMI 2.0: one value reference per element.
            Standard::Fmi2 => assert_eq!(all, w[..1]),
            // FMI 3.0: the array's value reference reads all six, and a bare one is refused
            // where one value is asked for.
            Standard::Fmi3 => {
                assert_eq!(all, w);
                let e = inst.get_real(vr).unwrap_err();
                assert!(format!("{e:#}").contains("array of 6 values"), "{e:#}");
                let e = inst.set_real("arm.w_mode[2]", 1.0).unwrap_err();
                assert!(
                    format!("{e:#}").contains("element of an FMI 3.0 array"),
                    "{e:#}"
                );
            }
        }
        inst.terminate().unwrap();
        // With logging on every message arrives, filed under the instance's name.
        let mut loud = fmu.instantiate("loud", true).unwrap();
        loud.set_debug_logging(true, &[]).unwrap();
        loud.setup_experiment(None, 0.0, Some(0.001)).unwrap();
        loud.set_real("supply.f", 42.5).unwrap();
        let msgs = loud.messages();
        assert!(!msgs.is_empty(), "{standard:?}: logging on, nothing logged");
        assert!(msgs
            .iter()
            .all(|m| m.instance == "loud" && m.standard == standard));
        assert!(
            msgs.iter().all(|m| !m.text.contains("%s")),
            "unformatted: {msgs:?}"
        );
    }
}

#[test]
fn ssp_packages_fmi2_fmus_only() {
    // SSP 1.0 names FMI 1.0 and 2.0 components: the FMI 3.0 FMUs are refused, by name.
    let dir = tempfile::tempdir().unwrap();
    let fmus = common::fmu_dir().join("fmi3");
    let out = dir.path().join("rp.ssp");
    let o = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(["ssp", "--fmus", s(&fmus), "--out", s(&out)])
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("RPDrive is an FMI 3.0 FMU: an SSP 1.0 package holds FMI 2.0 FMUs"),
        "{e}"
    );
    assert!(!out.exists());
}
