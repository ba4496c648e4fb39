//! The peers' bench (issue 33): RPSystem's own right-hand side ([`rp_fmu::model::Model::rhs`])
//! integrated over the 50 Hz direct start by compiled peers — ode_solvers' Dop853 and Dopri5,
//! diffsol's explicit and implicit methods, CVODE's Adams and BDF — and C fmusim on the FMU's
//! model exchange interface with CVODE, each next to row 1 (the packaged FMU's CS binary
//! through its C ABI, `benches/common`) in this one process. `bash benches/run.sh` builds and
//! runs it; `benches/compare.py` prints its rows in the table.
//!
//!     rp-peers --json PATH --series DIR   every run once: counters, series, rhs latency
//!     rp-peers --round PATH               one timing pass (interleaved with row 1)
//!     rp-peers --profile NAME STEP        that peer at tolerance 1e-6, 200 runs (for perf)
//!
//! `RP_FMU_DIR` names the folder with RPSystem.fmu (default: target/bench/fmus of the checkout);
//! `FMUSIM` the C fmusim binary (without it, or if it is not there, its rows are skipped and the
//! JSON says why).

mod cvode;
mod diffsol_runs;
mod fmusim;
mod odesolvers;
mod problem;

// Row 1's loop and the workload's constants, shared with benches/native.rs (some of it is
// native.rs's alone).
#[allow(dead_code)]
#[path = "../../common/mod.rs"]
mod common;

use common::{chained_rhs, load, n_steps, params, repeat, run_fmu, run_sim, secs, Loaded};
use common::{STOP, TOL};
use problem::{Problem, NA};
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The communication steps of the table [s].
const STEPS: [f64; 3] = [1e-3, 1e-4, 1e-5];
/// The tolerance ladder of the table: the default and row 1's tighter rungs.
const LADDER: [f64; 5] = [TOL, 7e-7, 5e-7, 1e-7, 1e-8];
/// Timed runs per figure and pass (the fastest counts): at least this many ...
const REPEATS: usize = 3;
/// ... and as many more as fit in this time (the first run's time each) ...
const BUDGET: Duration = Duration::from_millis(60);
/// ... up to this many.
const MAX_REPEATS: usize = 25;

/// What a run asked of the model and how its integrator went.
#[derive(Clone, Copy, Debug, Default)]
pub struct Counts {
    /// Right-hand-side evaluations (all, including those for difference-quotient Jacobians).
    pub rhs: u64,
    /// Of them, for difference-quotient Jacobians (CVODE BDF).
    pub rhs_for_jacobian: u64,
    /// Jacobian-vector products in dual numbers (diffsol's implicit methods).
    pub jvp: u64,
    /// Jacobian evaluations, where the peer reports them.
    pub jacobians: u64,
    /// Steps taken (accepted, for the methods that report them apart).
    pub steps: u64,
    /// Steps rejected by the error test.
    pub rejected: u64,
}

/// One peer: a library's method.
#[derive(Clone, Copy, Debug)]
enum Peer {
    Ode(odesolvers::Method),
    Diffsol(diffsol_runs::Method),
    Cvode(cvode::Method),
}

const PEERS: [Peer; 8] = [
    Peer::Ode(odesolvers::Method::Dop853),
    Peer::Ode(odesolvers::Method::Dopri5),
    Peer::Diffsol(diffsol_runs::Method::Tsit45),
    Peer::Diffsol(diffsol_runs::Method::Bdf),
    Peer::Diffsol(diffsol_runs::Method::Esdirk34),
    Peer::Diffsol(diffsol_runs::Method::TrBdf2),
    Peer::Cvode(cvode::Method::Adams),
    Peer::Cvode(cvode::Method::Bdf),
];

impl Peer {
    /// Whether the timing passes run it: diffsol's ESDIRK34 and TR-BDF2 take 3 to 8 times
    /// BDF's rhs evaluations and 2 to 5 times its time at every step and tolerance here; the
    /// full run ([`full`]) times them once, for the table's note.
    fn in_rounds(self) -> bool {
        !matches!(
            self,
            Peer::Diffsol(diffsol_runs::Method::Esdirk34 | diffsol_runs::Method::TrBdf2)
        )
    }

    fn name(self) -> &'static str {
        use {cvode::Method as C, diffsol_runs::Method as D, odesolvers::Method as O};
        match self {
            Peer::Ode(O::Dop853) => "ode_solvers Dop853",
            Peer::Ode(O::Dopri5) => "ode_solvers Dopri5",
            Peer::Diffsol(D::Tsit45) => "diffsol Tsit45",
            Peer::Diffsol(D::Bdf) => "diffsol BDF",
            Peer::Diffsol(D::Esdirk34) => "diffsol ESDIRK34",
            Peer::Diffsol(D::TrBdf2) => "diffsol TR-BDF2",
            Peer::Cvode(C::Adams) => "CVODE Adams",
            Peer::Cvode(C::Bdf) => "CVODE BDF",
        }
    }

    /// The whole run as a user would write it: the model built from its parameters, the
    /// integration, the two outputs at every communication point into `out`. Its CPU time
    /// ([`thread_cpu`]) and counters.
    fn run(self, tol: f64, h: f64, out: &mut Vec<[f64; 2]>) -> (Duration, Counts) {
        let t0 = thread_cpu();
        let p = Problem::new(params());
        let mut c = match self {
            Peer::Ode(m) => odesolvers::run(&p, m, tol, h, out),
            Peer::Diffsol(m) => diffsol_runs::run(&p, m, tol, h, out),
            Peer::Cvode(m) => cvode::run(&p, m, tol, h, out),
        };
        let elapsed = thread_cpu() - t0;
        c.rhs = p.rhs.get();
        c.jvp = p.jvp.get();
        assert_eq!(
            out.len(),
            n_steps(h) + 1,
            "{}: one output per point",
            self.name()
        );
        (elapsed, c)
    }
}

/// The CPU time this thread has used. A run's cost measured by it leaves out the time the
/// machine gave to other processes, which wall time includes: on the shared 2-core machine the
/// ratios of wall times moved by 2 x between runs at load 10, those of CPU times far less.
fn thread_cpu() -> Duration {
    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut ts = Timespec { sec: 0, nsec: 0 };
    // SAFETY: `ts` is a timespec the call may write (Linux x86_64: two 64-bit fields).
    let r = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(r, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID)");
    Duration::new(ts.sec as u64, ts.nsec as u32)
}

/// Row 1's run ([`run_fmu`]) in CPU time.
fn row1(l: &Loaded, tol: f64, h: f64, rec: &mut Vec<[f64; 2]>) -> Duration {
    let t0 = thread_cpu();
    run_fmu(l, tol, h, rec);
    thread_cpu() - t0
}

/// The latency of one Jacobian-vector product ([`Problem::jvp`], the rhs in dual numbers) at
/// `states`, each on the previous result as the solver's products are.
fn chained_jvp(p: &Problem, states: &[(f64, rp_fmu::model::State)], passes: u32) -> Duration {
    let ys: Vec<(f64, [f64; NA])> = states
        .iter()
        .map(|(t, x)| (*t, p.active.map(|i| x[i])))
        .collect();
    let mut jv = [0.0; NA];
    let v = [1.0; NA];
    let t0 = Instant::now();
    for _ in 0..passes {
        for (t, y) in &ys {
            let mut y = *y;
            for (y, d) in y.iter_mut().zip(&jv) {
                *y += 0.0 * d;
            }
            p.jvp(*t, &y, &v, &mut jv);
        }
    }
    black_box(&jv);
    t0.elapsed() / (passes * ys.len() as u32)
}

/// The rhs's and the Jacobian-vector product's latencies [s], in this thread's CPU time.
fn latencies(repeats: usize) -> (f64, f64) {
    let mut states = Vec::new();
    run_sim(1e-4, Some(&mut states));
    let p = Problem::new(params());
    // In CPU time, as the runs whose share they give.
    let evals = 10 * states.len() as u32;
    let cpu = |f: &dyn Fn()| {
        let t0 = thread_cpu();
        f();
        (thread_cpu() - t0) / evals
    };
    let rhs = repeat(repeats, || {
        cpu(&|| {
            chained_rhs(&p.model, &states, 10);
        })
    });
    let jvp = repeat(repeats, || {
        cpu(&|| {
            chained_jvp(&p, &states, 10);
        })
    });
    (secs(rhs), secs(jvp))
}

fn push_sep(json: &mut String, first: &mut bool) {
    if !*first {
        json.push_str(", ");
    }
    *first = false;
}

/// Writes `rec` as little-endian f64 pairs (speed, tip) to `path`.
fn write_series(path: &Path, rec: &[[f64; 2]]) {
    let mut bytes = Vec::with_capacity(16 * rec.len());
    for r in rec {
        bytes.extend_from_slice(&r[0].to_le_bytes());
        bytes.extend_from_slice(&r[1].to_le_bytes());
    }
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

/// Every peer at every step and tolerance once (and fmusim where found): counters and
/// series, for the accuracy columns.
fn full(l: &Loaded, path: &Path, series: &Path, fmusim: &fmusim::Fmusim) {
    std::fs::create_dir_all(series).expect("the series folder");
    Problem::new(params()).check();
    let (rhs, jvp) = latencies(11);
    let mut json = format!(
        "{{\"rhs_time\": {rhs:?}, \"jvp_time\": {jvp:?}, \"active_states\": {NA}, \"runs\": ["
    );
    let mut first = true;
    for &h in &STEPS {
        let mut rec = Vec::with_capacity(n_steps(h) + 1);
        for &tol in &LADDER {
            let t_fmu = repeat(REPEATS, || row1(l, tol, h, &mut rec));
            for peer in PEERS {
                let (t, c) = peer.run(tol, h, &mut rec);
                let file = series.join(format!(
                    "{}_{h:e}_{tol:e}.f64",
                    peer.name().replace(' ', "_")
                ));
                write_series(&file, &rec);
                println!(
                    "{:<20} step {h:e} tol {tol:e}: {:8.3} ms (row 1 {:.3} ms), {} rhs + {} jvp, {}+{} steps",
                    peer.name(),
                    secs(t) * 1e3,
                    secs(t_fmu) * 1e3,
                    c.rhs,
                    c.jvp,
                    c.steps,
                    c.rejected
                );
                push_sep(&mut json, &mut first);
                let _ = write!(
                    json,
                    "{{\"peer\": {:?}, \"h\": {h:?}, \"tol\": {tol:?}, \"time\": {:?}, \"row1\": {:?}, \
                     \"rhs\": {}, \"rhs_for_jacobian\": {}, \"jvp\": {}, \"jacobians\": {}, \"steps\": {}, \"rejected\": {}, \"series\": {:?}}}",
                    peer.name(),
                    secs(t),
                    secs(t_fmu),
                    c.rhs,
                    c.rhs_for_jacobian,
                    c.jvp,
                    c.jacobians,
                    c.steps,
                    c.rejected,
                    file.display().to_string()
                );
            }
        }
    }
    json.push_str("], \"fmusim\": ");
    fmusim.full_json(series, &mut json);
    json.push('}');
    std::fs::write(path, json).expect("writing the peers' JSON");
}

/// One timing pass: at every step and tolerance, row 1 and each peer ([`Peer::in_rounds`];
/// fmusim at the default tolerance) in turn, each as often as fits in [`BUDGET`] (at least
/// [`REPEATS`], at most [`MAX_REPEATS`] times), the least CPU time of each ([`thread_cpu`];
/// fmusim's process's): even CPU time moves with what else runs (caches), and the least of many
/// runs is the one least disturbed.
fn round(l: &Loaded, path: &Path, fmusim: &fmusim::Fmusim) {
    let (rhs, jvp) = latencies(11);
    let mut json = format!("{{\"rhs_time\": {rhs:?}, \"jvp_time\": {jvp:?}, \"times\": [");
    let mut first = true;
    for &h in &STEPS {
        let mut rec = Vec::with_capacity(n_steps(h) + 1);
        for &tol in &LADDER {
            // Slot 0 row 1, then the peers, then fmusim.
            let run = |i: usize, rec: &mut Vec<[f64; 2]>| -> Option<Duration> {
                match i {
                    0 => Some(row1(l, tol, h, rec)),
                    _ if i <= PEERS.len() => {
                        let peer = PEERS[i - 1];
                        peer.in_rounds().then(|| peer.run(tol, h, rec).0)
                    }
                    _ if tol == TOL => fmusim.time(h),
                    _ => None,
                }
            };
            let slots = PEERS.len() + 2;
            let mut best = vec![Duration::MAX; slots];
            let mut tries = vec![0; slots];
            for (i, b) in best.iter_mut().enumerate() {
                if let Some(t) = run(i, &mut rec) {
                    *b = t;
                    tries[i] = (BUDGET.as_secs_f64() / t.as_secs_f64()) as usize;
                    tries[i] = tries[i].clamp(REPEATS, MAX_REPEATS) - 1;
                }
            }
            while tries.iter().any(|&n| n > 0) {
                for i in 0..slots {
                    if tries[i] > 0 {
                        tries[i] -= 1;
                        if let Some(t) = run(i, &mut rec) {
                            best[i] = best[i].min(t);
                        }
                    }
                }
            }
            let names = std::iter::once("row 1")
                .chain(PEERS.iter().map(|p| p.name()))
                .chain(std::iter::once("fmusim"));
            for (name, t) in names.zip(best) {
                if t != Duration::MAX {
                    push_sep(&mut json, &mut first);
                    let _ = write!(json, "[{name:?}, {h:?}, {tol:?}, {:?}]", secs(t));
                }
            }
        }
    }
    json.push_str("]}");
    std::fs::write(path, json).expect("writing the round's JSON");
}

fn main() {
    let mut json = None;
    let mut series = None;
    let mut round_path = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--json" => json = Some(PathBuf::from(args.next().expect("--json PATH"))),
            "--series" => series = Some(PathBuf::from(args.next().expect("--series DIR"))),
            "--round" => round_path = Some(PathBuf::from(args.next().expect("--round PATH"))),
            "--profile" => {
                let name = args.next().expect("--profile NAME STEP");
                let h: f64 = args.next().and_then(|h| h.parse().ok()).expect("a step");
                let peer = PEERS
                    .into_iter()
                    .find(|p| p.name() == name)
                    .expect("a peer's name");
                let mut rec = Vec::with_capacity(n_steps(h) + 1);
                let t = repeat(200, || peer.run(TOL, h, &mut rec).0);
                println!("{name} at step {h:e}: {:.3} ms at best", secs(t) * 1e3);
                return;
            }
            _ => panic!("unknown argument {a} (--json PATH --series DIR | --round PATH)"),
        }
    }
    let fmu_dir = std::env::var_os("RP_FMU_DIR").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/bench/fmus"),
        PathBuf::from,
    );
    let l = load(&fmu_dir.join("RPSystem.fmu"));
    let fmusim = fmusim::Fmusim::find(&fmu_dir.join("RPSystem.fmu"));
    if let Some(p) = round_path {
        return round(&l, &p, &fmusim);
    }
    let (Some(json), Some(series)) = (json, series) else {
        panic!("usage: rp-peers --json PATH --series DIR | --round PATH");
    };
    full(&l, &json, &series, &fmusim);
}
