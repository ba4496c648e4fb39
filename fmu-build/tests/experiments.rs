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
    // The shaper tunings: where the drive couples strongly (lead 40 mm, arm 0.8 m wide), ZV
    // tuned to the closed loop leaves a fraction of the arm-mode amplitude the clamped tuning
    // leaves (third number of a cell: peak / RMS / arm-mode amplitude, in um).
    let line = summary
        .lines()
        .find(|l| l.starts_with("| 40 mm | 0.80 m |"))
        .unwrap_or_else(|| panic!("no tuning row in\n{summary}"));
    let cells: Vec<&str> = line.split('|').map(str::trim).collect();
    let amplitude = |cell: &str| cell.split(" / ").nth(2).unwrap().parse::<f64>().unwrap();
    let (zv_clamped, zv_closed) = (amplitude(cells[7]), amplitude(cells[8]));
    let unshaped = amplitude(cells[6]);
    assert!(
        zv_clamped > 0.01 * unshaped && zv_closed < 0.1 * zv_clamped,
        "{line}"
    );
    for fig in [
        "servo_moves_tip",
        "servo_shaper_robustness",
        "servo_shaper_tuning",
    ] {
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

/// The columns of a CSV written by fmu-build: (header names, rows of numbers).
fn read_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.trim_matches('"').to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn a_grid_with_monte_carlo_draws_gives_the_same_bits_on_one_or_two_threads() {
    let fmu = common::fmu("RPSystem");
    let dirs = [tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap()];
    let mut texts = Vec::new();
    for (jobs, dir) in ["1", "2"].iter().zip(&dirs) {
        let o = fmu_build(&[
            "sweep",
            fmu.to_str().unwrap(),
            "--param",
            "supply.f=30,50",
            "--vary",
            "motor.theta0=uniform:0:1.5707963",
            "--vary",
            "screw.K=normal:80:5",
            "--samples",
            "3",
            "--seed",
            "11",
            "--stop",
            "0.2",
            "--step",
            "1e-3",
            "--plot",
            "arm.w_tip",
            "--jobs",
            jobs,
            "--out",
            dir.path().to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let stem = "sweep_supply_f__motor_theta0__screw_K";
        assert!(
            std::fs::read_to_string(dir.path().join(format!("{stem}.svg")))
                .unwrap()
                .contains("<circle")
        );
        texts.push(std::fs::read_to_string(dir.path().join(format!("{stem}.csv"))).unwrap());
    }
    assert_eq!(texts[0], texts[1], "--jobs 1 and --jobs 2 differ");
    let (header, rows) = read_csv(&texts[0]);
    assert_eq!(header[..3], ["supply.f", "motor.theta0", "screw.K"]);
    assert_eq!(rows.len(), 6);
    // Grid-major, the same three draws at both frequencies, each a different angle.
    assert!(rows[..3].iter().all(|r| r[0] == 30.0) && rows[3..].iter().all(|r| r[0] == 50.0));
    for k in 0..3 {
        assert_eq!(rows[k][1..3], rows[k + 3][1..3]);
    }
    assert!(rows[0][1] != rows[1][1] && rows[1][1] != rows[2][1]);
    // The last run of a reused, reset instance equals a run of its own on a fresh one.
    let last = &rows[5];
    let one = tempfile::tempdir().unwrap();
    let csv = one.path().join("one.csv");
    let o = fmu_build(&[
        "run",
        fmu.to_str().unwrap(),
        "--stop",
        "0.2",
        "--step",
        "1e-3",
        "--tolerance",
        "1e-6",
        "--set",
        "supply.f=50",
        "--set",
        &format!("motor.theta0={}", last[1]),
        "--set",
        &format!("screw.K={}", last[2]),
        "--output",
        "arm.w_tip",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, run) = read_csv(&std::fs::read_to_string(&csv).unwrap());
    let peak = run.iter().fold(0.0f64, |m, r| m.max(r[1].abs()));
    let col = header.iter().position(|h| h == "arm.w_tip.peak").unwrap();
    assert_eq!(last[col], peak);
    assert_eq!(last[col - 1], run.last().unwrap()[1]);
}

#[test]
fn sweep_refuses_bad_specs_before_running() {
    let fmu = common::fmu("RPDrive");
    let out = tempfile::tempdir().unwrap();
    for (args, says) in [
        (vec!["--vary", "screw.K=gauss:1:2"], "unknown distribution"),
        (vec!["--vary", "screw.K=uniform:2:1"], "LO < HI"),
        (
            vec!["--vary", "nope=uniform:0:1", "--samples", "2"],
            "no variable \"nope\"",
        ),
        (
            vec!["--param", "motor.speed=1,2"],
            "cannot sweep motor.speed",
        ),
        (vec![], "nothing to sweep"),
    ] {
        let mut all = vec![
            "sweep",
            fmu.to_str().unwrap(),
            "--out",
            out.path().to_str().unwrap(),
        ];
        all.extend(args.iter());
        let o = fmu_build(&all);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(says), "{args:?}: {e}");
    }
    assert_eq!(std::fs::read_dir(out.path()).unwrap().count(), 0);
}
