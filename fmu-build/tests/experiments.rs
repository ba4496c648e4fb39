//! The main job (`experiments`) and `sweep` through the command line, on the built FMUs.

mod common;

use std::path::Path;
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
        "friction_start",
        "friction_reversal",
        "friction_slow_move",
        "stop_start",
        "drive_current_step",
        "drive_moves",
    ] {
        let svg = std::fs::read_to_string(out.path().join(format!("{fig}.svg"))).unwrap();
        assert!(svg.contains("<polyline"), "{fig}");
    }
    // Active vibration control: the hammer's first mode, passive about 0.01 at 18.6 Hz, with
    // the feedback the design's pole (the row's pole cells against the text's prediction)
    // within 10 % and damping >= 0.3, the controller within the drive's 10 A; the feedback
    // settles the tip to 10 um at every payload, the unshaped move not within the run.
    let cells = |prefix: &str| -> Vec<String> {
        summary
            .lines()
            .find(|l| l.starts_with(prefix))
            .unwrap_or_else(|| panic!("no row {prefix:?} in\n{summary}"))
            .split('|')
            .map(|c| c.trim().to_string())
            .collect()
    };
    let num = |c: &str| c.parse::<f64>().unwrap();
    let passive = cells("| passive |");
    assert!((num(&passive[2]) - 0.01).abs() < 1e-3 && (num(&passive[4]) - 18.6).abs() < 0.1);
    let active = cells("| feedback |");
    let (f, zeta) = (num(&active[4]), num(&active[5]));
    assert!(
        (f - 29.24).abs() < 2.9 && (zeta - 0.325).abs() < 0.0325 && zeta >= 0.3,
        "{active:?}"
    );
    assert!(
        num(&active[7]) <= 10.0 && num(&active[8]) <= 10.0,
        "{active:?}"
    );
    for g in ["0 g", "50 g", "100 g"] {
        let fb = cells(&format!("| feedback (LQG) | {g} |"));
        assert!(num(&fb[4]) < 1.0 && num(&fb[6]) <= 10.0, "{fb:?}");
        assert_eq!(cells(&format!("| unshaped | {g} |"))[4], "> run");
    }
    for fig in ["control_move_50g", "control_hammer"] {
        let svg = std::fs::read_to_string(out.path().join(format!("{fig}.svg"))).unwrap();
        assert!(svg.contains("<polyline"), "{fig}");
    }
    // Friction and stops: physics.md's two numbers through the FMU (breakaway in the 30 Hz
    // start; the first contact with a 20 mm stop and the arm's peak).
    let cell = |case: &str| {
        let line = summary
            .lines()
            .find(|l| l.contains(case))
            .unwrap_or_else(|| panic!("no row {case} in\n{summary}"));
        line.split('|').map(str::trim).nth(4).unwrap().to_string()
    };
    assert_eq!(
        cell("| 30 Hz direct start, friction | breakaway |"),
        "1.608 ms"
    );
    assert_eq!(
        cell("| 30 Hz direct start into a stop at 20 mm | first contact |"),
        "0.27401 s"
    );
    assert!(
        summary.contains("| | peak tip | 0.801 mm | 2.611 mm |"),
        "{summary}"
    );
    // The digital drive: the current step's response starts one sample period after the step
    // (servo.delay = 1; the 2 us grid's next point), the continuous loop's at once.
    let dead = |rate: &str| {
        let line = summary
            .lines()
            .find(|l| l.starts_with(&format!("| {rate} | ")) && l.ends_with(" % |"))
            .unwrap_or_else(|| panic!("no current-step row {rate} in\n{summary}"));
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        cells[2].split(' ').next().unwrap().parse::<f64>().unwrap()
    };
    assert!(dead("continuous") <= 2.0);
    for (rate, period) in [("16 kHz", 62.5), ("8 kHz", 125.0), ("4 kHz", 250.0)] {
        let d = dead(rate);
        assert!(d > period && d <= period + 4.0, "{rate}: {d} us");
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
    assert!(csv.starts_with("\"supply.f\",\"motor.speed.final\""));
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .ends_with(",\"status\",\"message\""));
    let (_, rows) = read_csv(&csv);
    assert_eq!(rows.len(), 3);
    assert!(outcomes(&csv)
        .iter()
        .all(|(s, m)| s == "OK" && m.is_empty()));
    // Final speed 2 pi f / p at each frequency.
    for (fields, f) in rows.iter().zip([20.0, 30.0, 40.0]) {
        assert_eq!(fields[0], f);
        assert!(
            (fields[1] - 2.0 * std::f64::consts::PI * f / 4.0).abs() < 0.01 * fields[1],
            "{fields:?}"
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

/// The columns of a CSV written by fmu-build: (header names, rows of numbers). A sweep's
/// `status` and `message` columns are left out (see [`outcomes`]); an empty field is NaN.
fn read_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let mut header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.trim_matches('"').to_string())
        .collect();
    let numbers = header
        .iter()
        .position(|h| h == "status")
        .unwrap_or(header.len());
    header.truncate(numbers);
    let rows = lines
        .map(|l| {
            l.split(',')
                .take(numbers)
                .map(|x| {
                    if x.is_empty() {
                        f64::NAN
                    } else {
                        x.parse().unwrap()
                    }
                })
                .collect()
        })
        .collect();
    (header, rows)
}

/// The (status, message) of each row of a sweep's CSV (the last two columns; the message is
/// the rest of the line, quoted when it holds a comma).
fn outcomes(text: &str) -> Vec<(String, String)> {
    let mut lines = text.lines();
    let numbers = lines.next().unwrap().split(',').count() - 2;
    lines
        .map(|l| {
            let mut f = l.splitn(numbers + 2, ',').skip(numbers);
            let status = f.next().unwrap().to_string();
            let message = f.next().unwrap().trim_matches('"').replace("\"\"", "\"");
            (status, message)
        })
        .collect()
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
        (
            vec!["--param", "supply.f=30", "--plot", "nope"],
            "nope is not an output",
        ),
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

/// The sweep of the fault test: 0.2 s runs on RPSystem over a grid where k_U = 1e200 makes the
/// integrator fail at the first step (fmi2Discard) and screw.K = -5 is refused (fmi2Error).
fn faulty_sweep(jobs: &str, grid: [&str; 2], out: &Path) -> std::process::Output {
    let fmu = common::fmu("RPSystem");
    fmu_build(&[
        "sweep",
        fmu.to_str().unwrap(),
        "--param",
        grid[0],
        "--param",
        grid[1],
        "--stop",
        "0.2",
        "--step",
        "1e-3",
        "--jobs",
        jobs,
        "--out",
        out.to_str().unwrap(),
    ])
}

#[test]
fn failing_runs_are_rows_with_their_status_and_the_sweep_goes_on() {
    let grid = ["supply.k_U=1.2,1e200", "screw.K=80,-5,70"];
    let dirs = [tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap()];
    let mut texts = Vec::new();
    for (jobs, dir) in ["1", "2"].iter().zip(&dirs) {
        let o = faulty_sweep(jobs, grid, dir.path());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--jobs {jobs}: {err}");
        assert!(err.contains("4 of 6 runs failed"), "{err}");
        texts.push(
            std::fs::read_to_string(dir.path().join("sweep_supply_k_U__screw_K.csv")).unwrap(),
        );
        assert!(dir.path().join("sweep_supply_k_U__screw_K.svg").exists());
    }
    assert_eq!(texts[0], texts[1], "--jobs 1 and --jobs 2 differ");
    let (header, rows) = read_csv(&texts[0]);
    let out = outcomes(&texts[0]);
    let status: Vec<&str> = out.iter().map(|(s, _)| s.as_str()).collect();
    assert_eq!(status, ["OK", "Error", "OK", "Discard", "Error", "Discard"]);
    for ((s, m), row) in out.iter().zip(&rows) {
        match s.as_str() {
            "OK" => assert!(m.is_empty() && row.iter().all(|x| x.is_finite()), "{m}"),
            "Error" => {
                assert!(
                    m.contains("fmi2SetReal") && m.contains("screw.K") && m.contains("> 0"),
                    "{m}"
                );
            }
            _ => assert!(
                m.contains("fmi2DoStep") && m.contains("last successful time"),
                "{m}"
            ),
        }
        if s != "OK" {
            assert!(row[2..].iter().all(|x| x.is_nan()), "{row:?}");
            assert!(
                !m.contains("RPSystem-"),
                "the instance name leaks into the table: {m}"
            );
        }
    }
    // The run after a refused one (a new instance on that thread) equals a sweep of its own.
    let alone = tempfile::tempdir().unwrap();
    let o = faulty_sweep("1", ["supply.k_U=1.2", "screw.K=70"], alone.path());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(alone.path().join("sweep_supply_k_U__screw_K.csv")).unwrap();
    let (h, one) = read_csv(&text);
    assert_eq!(h, header);
    assert_eq!(
        one[0], rows[2],
        "the run after a failed one differs from a run of its own"
    );
}

#[test]
fn a_design_table_from_rpstudy_runs_its_points_in_order() {
    let fmu = common::fmu("RPSystem");
    let dir = tempfile::tempdir().unwrap();
    // rpstudy's columns: its result columns (and a message holding a comma and quotes) are
    // left out; the parameters are run as they are, row by row.
    let design = dir.path().join("design.csv");
    std::fs::write(
        &design,
        "sample,supply.f,motor.theta0,peak:arm.w_tip,final:arm.w_tip,status,message\n\
         0,50.0,1.1,,,Discard,\"fmi2DoStep failed, \"\"discard\"\"\"\n\
         1,30.0,0.3,0.001,0.0,OK,\n",
    )
    .unwrap();
    let run = |args: &[&str], out: &Path| {
        let mut all = vec![
            "sweep",
            fmu.to_str().unwrap(),
            "--stop",
            "0.2",
            "--step",
            "1e-3",
        ];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", out.to_str().unwrap()]);
        fmu_build(&all)
    };
    let out = dir.path().join("out");
    let o = run(&["--design", design.to_str().unwrap(), "--jobs", "2"], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(out.join("sweep_supply_f__motor_theta0.csv")).unwrap();
    let (header, rows) = read_csv(&text);
    assert_eq!(header[..2], ["supply.f", "motor.theta0"]);
    assert_eq!(rows.len(), 2);
    assert_eq!((rows[0][0], rows[0][1]), (50.0, 1.1));
    // Each row equals the same point run as a grid of its own.
    for row in &rows {
        let one = dir.path().join(format!("one_{}", row[0]));
        let (f, theta) = (
            format!("supply.f={}", row[0]),
            format!("motor.theta0={}", row[1]),
        );
        let o = run(&["--param", &f, "--param", &theta], &one);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let alone = std::fs::read_to_string(one.join("sweep_supply_f__motor_theta0.csv")).unwrap();
        assert_eq!(&read_csv(&alone).1[0], row);
    }
    // Bad designs and --design with --param are refused before any run, writing nothing.
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "supply.f,screw.K\n30,x\n").unwrap();
    let nothing = dir.path().join("nothing");
    for (args, says) in [
        (vec!["--design", bad.to_str().unwrap()], "not a number"),
        (
            vec![
                "--design",
                design.to_str().unwrap(),
                "--param",
                "screw.K=70",
            ],
            "no --param or --vary",
        ),
    ] {
        let o = run(&args, &nothing);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(says), "{args:?}: {e}");
        assert!(!nothing.exists());
    }
}
