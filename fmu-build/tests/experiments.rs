//! The main job (`experiments`) and `sweep` through the command line, on the built FMUs.

mod common;

use std::process::Command;

fn fmu_build(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(args)
        .output()
        .expect("running fmu-build")
}

/// The numbers of a summary-table row: (steady speed, error %, slider speed, ..).
fn row_numbers(summary: &str, f: &str) -> Vec<f64> {
    let line = summary
        .lines()
        .find(|l| l.starts_with(&format!("| {f} Hz")))
        .unwrap_or_else(|| panic!("no row for {f} Hz in\n{summary}"));
    line.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+'))
        .filter(|s| !s.is_empty() && s.parse::<f64>().is_ok())
        .map(|s| s.parse().unwrap())
        .collect()
}

#[test]
fn experiments_reproduce_the_study_numbers_and_write_every_figure() {
    let dir = common::fmu("RPSystem").parent().unwrap().to_path_buf();
    let out = tempfile::tempdir().unwrap();
    let o = fmu_build(&[
        "experiments",
        "--fmus",
        dir.to_str().unwrap(),
        "--out",
        out.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = std::fs::read_to_string(out.path().join("summary.md")).unwrap();
    for (f, n, v, tip) in [
        ("30", 450.0, 75.0, 0.80),
        ("40", 600.0, 100.0, 1.22),
        ("50", 750.0, 125.0, 1.66),
    ] {
        let r = row_numbers(&summary, f);
        // r = [f, n, err, v, overshoot, settling, current, tip direct, tip ideal, ratio, tip ramp, freq]
        assert!((r[1] - n).abs() < 0.005 * n, "{f} Hz speed {}", r[1]);
        assert!((r[3] - v).abs() < 0.01 * v, "{f} Hz slider {}", r[3]);
        assert!((r[7] - tip).abs() < 0.03 * tip, "{f} Hz tip {}", r[7]);
        assert!(
            r[9] < 1.0,
            "{f} Hz: the direct start rings less than the velocity step with theta0 = 0"
        );
        assert!(
            r[10] < r[7],
            "{f} Hz: the soft start rings less than the direct start"
        );
        assert!((r[11] - 18.6).abs() < 0.3, "{f} Hz tip frequency {}", r[11]);
    }
    for fig in [
        "fig6_motor_speed",
        "fig7_slider_speed",
        "fig8_modal_tip_30Hz",
        "fig9_tip_by_speed",
        "fig10_cosimulation",
        "soft_start_50Hz",
        "soft_start_peaks_50Hz",
    ] {
        let svg = std::fs::read_to_string(out.path().join(format!("{fig}.svg"))).unwrap();
        assert!(
            svg.contains("<polyline") && svg.contains("time [s]") || fig.contains("peaks"),
            "{fig}"
        );
    }
    assert!(summary.contains("Co-simulation RPDrive + FlexibleArm"));
    // The servo moves: the shaped and jerk-limited commands leave far less ringing than the
    // trapezoid (residual peak, fourth number of the row: [time, in position, peak, %, ...]).
    let residual = |name: &str| {
        let line = summary
            .lines()
            .find(|l| l.starts_with(&format!("| {name} |")))
            .unwrap_or_else(|| panic!("no servo row {name} in\n{summary}"));
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        cells[4].split(' ').next().unwrap().parse::<f64>().unwrap()
    };
    let trapezoid = residual("trapezoid");
    assert!(trapezoid > 0.1, "trapezoid residual {trapezoid} mm");
    for name in ["S-curve", "trapezoid + ZV", "trapezoid + ZVD"] {
        assert!(residual(name) < 0.2 * trapezoid, "{name}");
    }
    for fig in ["servo_moves_tip", "servo_shaper_robustness"] {
        let svg = std::fs::read_to_string(out.path().join(format!("{fig}.svg"))).unwrap();
        assert!(svg.contains("<polyline"), "{fig}");
    }
}

#[test]
fn sweep_writes_a_csv_and_a_figure() {
    let fmu = common::fmu("RPDrive");
    let out = tempfile::tempdir().unwrap();
    let o = fmu_build(&[
        "sweep",
        fmu.to_str().unwrap(),
        "--param",
        "supply.f",
        "--from",
        "20",
        "--to",
        "40",
        "--count",
        "3",
        "--stop",
        "0.5",
        "--plot",
        "motor.speed",
        "--out",
        out.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.path().join("sweep_supply_f.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 4);
    assert!(lines[0].starts_with("\"supply.f\",\"motor.speed.final\""));
    // Final speed 2 pi f / p at each frequency.
    for (line, f) in lines[1..].iter().zip([20.0, 30.0, 40.0]) {
        let fields: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(fields[0], f);
        assert!(
            (fields[1] - 2.0 * std::f64::consts::PI * f / 4.0).abs() < 0.01 * fields[1],
            "{line}"
        );
    }
    assert!(
        std::fs::read_to_string(out.path().join("sweep_supply_f.svg"))
            .unwrap()
            .contains("Sweep of supply.f")
    );
    let bad = fmu_build(&[
        "sweep",
        fmu.to_str().unwrap(),
        "--param",
        "nope",
        "--from",
        "1",
        "--to",
        "2",
        "--out",
        out.path().to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("no variable \"nope\""));
}
