//! `fmu-build crosscheck`: the FMI cross-check tree of the three models, from the built FMUs in
//! `RP_FMU_DIR` (default `<workspace>/target/fmus`). A missing FMU fails these tests.

mod common;

use fmu_build::analysis::crosscheck::{self, CrossCheckOptions, MAX_CSV_BYTES, TOOL, VERSION};
use fmu_host::importer::{simulate, SimOptions};
use rp_fmu::variables::ModelKind;
use std::process::Command;

fn fmus() -> std::path::PathBuf {
    for kind in ModelKind::ALL {
        common::fmu(kind.identifier());
    }
    common::fmu_dir()
}

#[test]
fn tree_follows_the_cross_check_layout() {
    let dir = tempfile::tempdir().unwrap();
    let entries =
        crosscheck::write_tree(&fmus(), dir.path(), &CrossCheckOptions::default()).unwrap();
    assert_eq!(entries.len(), ModelKind::ALL.len());
    for e in &entries {
        let id = e.kind.identifier();
        let expected = dir
            .path()
            .join(format!("fmus/2.0/cs/linux64/{TOOL}/{VERSION}/{id}"));
        assert_eq!(e.dir, expected);
        let mut names: Vec<String> = std::fs::read_dir(&e.dir)
            .unwrap()
            .map(|f| f.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        let mut want = vec![
            format!("{id}.fmu"),
            format!("{id}_in.csv"),
            format!("{id}_ref.csv"),
            format!("{id}_ref.opt"),
            "README.md".to_string(),
        ];
        want.sort();
        assert_eq!(names, want, "{id}");
        assert_eq!(
            std::fs::read(e.dir.join(format!("{id}.fmu"))).unwrap(),
            std::fs::read(common::fmu(id)).unwrap()
        );
        let csv = std::fs::read_to_string(e.dir.join(format!("{id}_ref.csv"))).unwrap();
        assert!(csv.len() < MAX_CSV_BYTES, "{id}: {} bytes", csv.len());
        let mut lines = csv.lines();
        let header = lines.next().unwrap();
        let wanted: Vec<String> = std::iter::once("time")
            .chain(crosscheck::reference_variables(e.kind).iter().copied())
            .map(|n| format!("\"{n}\""))
            .collect();
        assert_eq!(header, wanted.join(","));
        assert!(crosscheck::reference_variables(e.kind).len() <= 10);
        let rows: Vec<&str> = lines.collect();
        assert_eq!(rows.len(), e.rows);
        assert!(rows[0].starts_with("0,"));
        assert!(rows[rows.len() - 1].starts_with("1,"));
        let opt = std::fs::read_to_string(e.dir.join(format!("{id}_ref.opt"))).unwrap();
        for key in [
            "StartTime, 0\n",
            "StopTime, 1\n",
            "StepSize, 0.0001\n",
            "RelTol, 1e-6\n",
        ] {
            assert!(opt.contains(key), "{id}: {opt}");
        }
        assert!(opt.contains(&format!("OutputIntervalLength, {}", e.output_interval)));
        let input = std::fs::read_to_string(e.dir.join(format!("{id}_in.csv"))).unwrap();
        let first = input.lines().next().unwrap();
        let inputs: Vec<String> = rp_fmu::variables::variables(e.kind)
            .filter(|v| v.causality == rp_fmu::variables::Causality::Input)
            .map(|v| format!("\"{}\"", v.name))
            .collect();
        assert_eq!(first, format!("\"time\",{}", inputs.join(",")), "{id}");
    }
}

#[test]
fn with_zero_inputs_the_reference_is_the_plain_run_to_the_integration_accuracy() {
    // RPSystem's inputs are all zero: feeding them changes no value, but every set restarts
    // the integrator at the communication point (the README's DoStep paragraph), so the fed
    // run lands on every point where the plain run's steps span them: the same trajectory to
    // the tolerance, not to the bit.
    let path = common::fmu("RPSystem");
    let opts = CrossCheckOptions {
        stop: 0.2,
        ..CrossCheckOptions::default()
    };
    let outputs: Vec<String> = crosscheck::reference_variables(ModelKind::RpSystem)
        .iter()
        .map(|s| s.to_string())
        .collect();
    let inputs: Vec<(String, crosscheck::Signal)> = ["supply.u_a", "slider.F_ext"]
        .iter()
        .map(|n| (n.to_string(), vec![(0.0, 0.0), (0.2, 0.0)]))
        .collect();
    let fed = crosscheck::simulate_with_inputs(&path, &opts, &inputs, &outputs).unwrap();
    let plain = simulate(
        &path,
        &SimOptions {
            start: Some(0.0),
            stop: Some(0.2),
            step: Some(1e-4),
            tolerance: Some(1e-6),
            outputs: outputs.clone(),
            ..SimOptions::default()
        },
    )
    .unwrap();
    assert_eq!((&fed.names, &fed.time), (&plain.names, &plain.time));
    assert_ne!(fed.columns, plain.columns, "the sets restarted nothing");
    for ((name, a), b) in fed.names.iter().zip(&fed.columns).zip(&plain.columns) {
        let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let err = a
            .iter()
            .zip(b)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
            / peak;
        println!("{name}: {err:.2e} of its peak");
        // Measured: 3e-8 (slider.x) to 2.6e-5 (slider.v) of the peaks; slider.a 7.7e-4, as it
        // carries the stiffness force of the 326 Hz mode, whose amplitude is near the absolute
        // tolerance (nominal x RelTol), where two step sequences differ most.
        let bound = if name == "slider.a" { 2e-3 } else { 1e-4 };
        assert!(err < bound, "{name} differs by {err:e} of its peak");
    }
}

#[test]
fn the_drive_feels_the_input_force() {
    // slider.F_arm ramps to -1 N between 0.5 s and 0.501 s: nothing changes before, the
    // slider's acceleration (a direct feedthrough of the force) drops as soon as the force is
    // there, and the slider ends up lagging a little.
    let path = common::fmu("RPDrive");
    let opts = CrossCheckOptions::default();
    let signal = crosscheck::input_signal(ModelKind::RpDrive, "slider.F_arm", 0.0, 1.0);
    assert_eq!(crosscheck::interpolate(&signal, 0.4), 0.0);
    assert_eq!(crosscheck::interpolate(&signal, 0.6), -1.0);
    let outputs = vec!["slider.a".to_string(), "slider.x".to_string()];
    let run = |s: crosscheck::Signal| {
        crosscheck::simulate_with_inputs(&path, &opts, &[("slider.F_arm".into(), s)], &outputs)
            .unwrap()
    };
    let with = run(signal);
    let without = run(vec![(0.0, 0.0)]);
    let (a, b) = (
        with.column("slider.a").unwrap(),
        without.column("slider.a").unwrap(),
    );
    assert_eq!(a[..=5001], b[..=5001]);
    // Row 5002 comes from the step at t = 0.5001 s, taken with F = -0.1 N: the feedthrough
    // alone, -0.1 N over the slider's 1.5 kg.
    let jump = a[5002] - b[5002];
    assert!(
        (-0.1..-0.03).contains(&jump),
        "slider.a changed by {jump} m/s2"
    );
    let lag = with.last("slider.x").unwrap() - without.last("slider.x").unwrap();
    assert!(lag < 0.0, "the slider does not lag behind: {lag} m");
}

#[test]
fn the_command_writes_the_tree() {
    let dir = tempfile::tempdir().unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(["crosscheck", "--fmus"])
        .arg(fmus())
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("RPSystem: "), "{stdout}");
    assert!(dir
        .path()
        .join(format!(
            "fmus/2.0/cs/linux64/{TOOL}/{VERSION}/RPSystem/RPSystem_ref.csv"
        ))
        .is_file());
    let help = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(["crosscheck", "--help"])
        .output()
        .unwrap();
    assert!(help.status.success() && String::from_utf8_lossy(&help.stdout).contains("--fmus"));
}
