//! C fmusim (the Reference FMUs' importer) on the FMU's model exchange interface with its
//! CVODE (BDF, dense Newton, atol_i = rtol nominal_i): the compiled counterpart of FMPy +
//! CVODE. A process per run, as a user runs it: it unzips the FMU, checks modelDescription.xml
//! against the schema, simulates and writes its CSV; the same command with stop time 0 gives
//! that fixed share. Its time is the CPU time of the process (the peers' is their thread's). Found through `FMUSIM` (a path); without it its rows are skipped, and the
//! JSON says why.

use crate::{n_steps, STOP, TOL};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// fmusim's absolute tolerance on times [s].
const CLOSE: f64 = 1e-5;

/// The fmusim binary and the FMU, or why there is none.
pub struct Fmusim {
    bin: Result<PathBuf, String>,
    fmu: PathBuf,
    dir: tempfile::TempDir,
}

impl Fmusim {
    /// fmusim from `FMUSIM`, if that names an executable file.
    pub fn find(fmu: &Path) -> Fmusim {
        let bin = match std::env::var_os("FMUSIM") {
            None => Err("FMUSIM is not set (the path of C fmusim)".to_string()),
            Some(p) => {
                let p = PathBuf::from(p);
                if p.is_file() {
                    Ok(p)
                } else {
                    Err(format!("FMUSIM={} is not a file", p.display()))
                }
            }
        };
        Fmusim {
            bin,
            fmu: fmu.to_path_buf(),
            dir: tempfile::Builder::new()
                .prefix("rp-fmusim-")
                .tempdir()
                .expect("a temporary folder"),
        }
    }

    fn csv(&self) -> PathBuf {
        self.dir.path().join("out.csv")
    }

    /// Runs fmusim to `stop` with output every `h`; the CPU time of its process (user and
    /// system, [`children_cpu`]).
    fn run(&self, bin: &Path, h: f64, stop: f64) -> Duration {
        // fmusim takes times within 1e-5 s as equal (FMIIsClose's absolute EPSILON): at a step
        // of 1e-5 s it ends the run at 1 - 1e-5, one point short; two steps further it runs
        // through 1 s and the rows past it are dropped.
        let stop = if stop > 0.0 && h <= CLOSE {
            stop + 2.0 * h
        } else {
            stop
        };
        let t0 = children_cpu();
        let out = Command::new(bin)
            .env("TMPDIR", self.dir.path())
            .args(["--interface-type", "me", "--solver", "cvode"])
            .args(["--tolerance", &format!("{TOL:e}")])
            .args(["--stop-time", &format!("{stop:?}")])
            .args(["--output-interval", &format!("{h:e}")])
            .args([
                "--start-value",
                "supply.f",
                &format!("{:?}", crate::common::F_SUPPLY),
            ])
            .args(["--output-variable", "motor.speed"])
            .args(["--output-variable", "arm.w_tip"])
            .arg("--output-file")
            .arg(self.csv())
            .arg(&self.fmu)
            .output()
            .expect("starting fmusim");
        let elapsed = children_cpu() - t0;
        assert!(
            out.status.success(),
            "fmusim failed: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        elapsed
    }

    /// The run at step `h`, timed, if fmusim is there.
    pub fn time(&self, h: f64) -> Option<Duration> {
        let bin = self.bin.as_ref().ok()?;
        Some(self.run(bin, h, STOP))
    }

    /// `"fmusim": {...}` of the full JSON: per step the series (written to `series`), its
    /// time and the fixed share's; or why it is skipped.
    pub fn full_json(&self, series: &Path, json: &mut String) {
        let bin = match &self.bin {
            Ok(b) => b,
            Err(why) => {
                let _ = write!(json, "{{\"skipped\": {why:?}}}");
                println!("fmusim: skipped: {why}");
                return;
            }
        };
        let version = Command::new(bin)
            .arg("--version")
            .output()
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
            .unwrap_or_default();
        let fixed = crate::repeat(3, || self.run(bin, 1e-3, 0.0));
        let _ = write!(
            json,
            "{{\"bin\": {:?}, \"version\": {version:?}, \"fixed\": {:?}, \"runs\": [",
            bin.display().to_string(),
            fixed.as_secs_f64()
        );
        for (i, &h) in crate::STEPS.iter().enumerate() {
            let t = crate::repeat(3, || self.run(bin, h, STOP));
            let mut rec = read_csv(&self.csv());
            let n = n_steps(h);
            assert!(rec.len() > n, "fmusim: one row per point");
            assert!(
                (rec[n].0 - STOP).abs() < 1e-9,
                "fmusim's row {n} is at {} s",
                rec[n].0
            );
            rec.truncate(n + 1);
            let rec: Vec<[f64; 2]> = rec.iter().map(|r| r.1).collect();
            let file = series.join(format!("fmusim_{h:e}_{TOL:e}.f64"));
            crate::write_series(&file, &rec);
            println!(
                "fmusim ME + CVODE step {h:e}: {:.3} ms (of which {:.3} ms at stop time 0)",
                t.as_secs_f64() * 1e3,
                fixed.as_secs_f64() * 1e3
            );
            let _ = write!(
                json,
                "{}{{\"h\": {h:?}, \"tol\": {TOL:?}, \"time\": {:?}, \"series\": {:?}}}",
                if i > 0 { ", " } else { "" },
                t.as_secs_f64(),
                file.display().to_string()
            );
        }
        json.push_str("]}");
    }
}

/// (time, (motor.speed, arm.w_tip)) of each row of fmusim's CSV.
fn read_csv(path: &Path) -> Vec<(f64, [f64; 2])> {
    let text = std::fs::read_to_string(path).expect("fmusim's CSV");
    let mut lines = text.lines();
    let head = lines.next().expect("a header");
    assert_eq!(
        head, "\"time\",\"motor.speed\",\"arm.w_tip\"",
        "fmusim's columns"
    );
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().expect("a number")).collect();
            (v[0], [v[1], v[2]])
        })
        .collect()
}

/// The CPU time (user + system) of this process's children that have ended and been waited
/// for, as getrusage(RUSAGE_CHILDREN) counts it.
fn children_cpu() -> Duration {
    /// struct rusage on Linux x86_64: two timevals (seconds, microseconds), then 14 longs.
    #[repr(C)]
    struct Rusage {
        utime: [i64; 2],
        stime: [i64; 2],
        _rest: [i64; 14],
    }
    extern "C" {
        fn getrusage(who: i32, usage: *mut Rusage) -> i32;
    }
    const RUSAGE_CHILDREN: i32 = -1;
    let mut r = Rusage {
        utime: [0; 2],
        stime: [0; 2],
        _rest: [0; 14],
    };
    // SAFETY: `r` has struct rusage's layout and size for the call to write.
    let status = unsafe { getrusage(RUSAGE_CHILDREN, &mut r) };
    assert_eq!(status, 0, "getrusage(RUSAGE_CHILDREN)");
    let us = (r.utime[0] + r.stime[0]) * 1_000_000 + r.utime[1] + r.stime[1];
    Duration::from_micros(us as u64)
}
