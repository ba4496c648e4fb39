//! `cargo bench --bench native [-- --json PATH]`: the native side of the side-by-side benchmark
//! (`bash benches/run.sh` runs it, then `benches/compare.py`, which prints the table).
//!
//! Workload: RPSystem, direct start at 50 Hz, 1 s, tolerance 1e-6, communication steps 1e-3,
//! 1e-4 and 1e-5 s. Everything here goes through the packaged FMU's binary: `target/fmus/RPSystem.fmu`
//! (or `$RP_FMU_DIR/RPSystem.fmu`) is unzipped and `binaries/linux64/RPSystem.so` opened with
//! libloading, and a lean loop calls the C ABI: instantiate, setup, `supply.f` = 50, init, then
//! per communication step one fmi2DoStep and one fmi2GetReal of motor.speed and arm.w_tip into a
//! preallocated buffer, terminate, free. That is row 1; the time is all of it, instantiate to
//! free. Row 1's loop lives in `benches/common`, which the peers' bench (`benches/peers`) shares.
//!
//! Besides row 1 it measures
//! - the reference run (same loop, tolerance 1e-12, step 1e-5) that every row is compared with;
//! - row 1 at tighter tolerances and with the other integrator (`solver.method` = dopri5);
//! - the same workload on `rp_fmu::model::Simulation` in this process (no C ABI): the integrator's
//!   counters (the FMU computes the same numbers — checked bit for bit) and the bare solver time;
//! - one right-hand-side evaluation, timed over states taken along the run;
//! - `Simulation::outputs` (what DoStep's finiteness check and each GetReal batch compute);
//! - a loop of fmi2DoStep alone, and two threads running independent instances at once.
//!
//! The results go to stdout and, with `--json PATH`, to a file that compare.py reads (series
//! included, for the accuracy columns).

use fmi_sys::fmi2::*;
use libloading::Library;
use rp_fmu::model::{Inputs, State, Variant};
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Barrier};
use std::time::{Duration, Instant};

/// Counts heap allocations of this process (the in-process FMU below runs on it; the loaded
/// RPSystem.so has its own allocator and is not counted).
struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

// SAFETY: forwards to the system allocator unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract, passed on.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

mod common;
use common::*;

const REF_TOL: f64 = 1e-12;
const STEPS: [f64; 3] = [1e-3, 1e-4, 1e-5];
/// The reference's communication step: the finest of STEPS, so that every row's grid is a
/// subset of it.
const REF_STEP: f64 = 1e-5;
/// `solver.method` of the rows that run the other integrator (DOPRI5; the default is DOP853).
const DOPRI5: i32 = 1;
/// Row 1 is also run at these tolerances, for comparisons at equal accuracy (steps finer than
/// a decade near 1e-6: at 1e-6 the FMU and SciPy run the same method to within rounding).
const TIGHTER: [f64; 4] = [7e-7, 5e-7, 1e-7, 1e-8];

// ---------------------------------------------------------------------------------------------
// The FMU's FMI 3.0 binary (row 1's FMI 2.0 loop is in common/)

/// The FMI 3.0 exports row 1" calls, from the packaged binary ([`load3`]) or from this
/// process ([`Exports3::in_process`], for a profiler): one loop, [`run_fmu3`], drives both.
#[derive(Clone, Copy)]
struct Exports3 {
    instantiate: fmi_sys::fmi3::fmi3InstantiateCoSimulationTYPE,
    enter: fmi_sys::fmi3::fmi3EnterInitializationModeTYPE,
    exit: fmi_sys::fmi3::fmi3InstanceTYPE,
    set: SetFloat64,
    get: fmi_sys::fmi3::fmi3GetFloat64TYPE,
    do_step: fmi_sys::fmi3::fmi3DoStepTYPE,
    free: fmi_sys::fmi3::fmi3FreeInstanceTYPE,
}

impl Exports3 {
    /// The FMI 3.0 exports compiled into this process (symbols a profiler can name).
    fn in_process() -> Exports3 {
        use rp_fmu::fmi3::exports::*;
        Exports3 {
            instantiate: fmi3InstantiateCoSimulation,
            enter: fmi3EnterInitializationMode,
            exit: fmi3ExitInitializationMode,
            set: fmi3SetFloat64,
            get: fmi3GetFloat64,
            do_step: fmi3DoStep,
            free: fmi3FreeInstance,
        }
    }
}

/// The FMI 3.0 binary of RPSystem, unzipped and opened once (as row 1's [`Loaded`] is).
struct Loaded3 {
    api: Exports3,
    token: CString,
    vr_f: u32,
    _lib: Library,
    _dir: tempfile::TempDir,
}

type SetFloat64 = unsafe extern "C" fn(
    fmi_sys::fmi3::fmi3Instance,
    *const u32,
    usize,
    *const f64,
    usize,
) -> fmi_sys::fmi3::fmi3Status;

/// Unzips the FMI 3.0 FMU `fmu` and opens its binary; `vr_f` is supply.f's value reference.
fn load3(fmu: &Path, vr_f: u32) -> Loaded3 {
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    let dir = tempfile::Builder::new()
        .prefix("rp-bench3-")
        .tempdir()
        .expect("a temporary folder");
    zip::ZipArchive::new(file)
        .expect("a zip archive")
        .extract(dir.path())
        .expect("unzipping the FMU");
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).expect("XML");
    let head = &xml[xml.find("<fmiModelDescription").expect("a description")..];
    let token = CString::new(attribute(head, "instantiationToken").expect("a token")).unwrap();
    // SAFETY: an FMU binary; loading runs its initialisers, which an importer trusts.
    let lib = unsafe { Library::new(dir.path().join("binaries/x86_64-linux/RPSystem.so")) }
        .expect("opening the FMI 3.0 RPSystem.so");
    macro_rules! sym {
        ($name:literal) => {
            // SAFETY: fmi3Functions.h gives the symbol this type; `lib` lives in the result,
            // as long as every copy of the pointer.
            *unsafe { lib.get($name) }.expect(concat!("the binary exports ", $name))
        };
    }
    let api = Exports3 {
        instantiate: sym!("fmi3InstantiateCoSimulation"),
        enter: sym!("fmi3EnterInitializationMode"),
        exit: sym!("fmi3ExitInitializationMode"),
        set: sym!("fmi3SetFloat64"),
        get: sym!("fmi3GetFloat64"),
        do_step: sym!("fmi3DoStep"),
        free: sym!("fmi3FreeInstance"),
    };
    Loaded3 {
        api,
        token,
        vr_f,
        _lib: lib,
        _dir: dir,
    }
}

/// Row 1 through the FMI 3.0 exports `api`: the same loop with fmi3DoStep and fmi3GetFloat64
/// (instantiate with `token`, supply.f (value reference `vr_f`), initialization and free
/// included, as in row 1); the whole run is recorded into `rec`. Returns the time of the
/// whole run and of the DoStep + GetFloat64 loop alone.
fn run_fmu3(
    api: &Exports3,
    token: &CString,
    vr_f: u32,
    h: f64,
    rec: &mut Vec<[f64; 2]>,
) -> (Duration, Duration) {
    use fmi_sys::fmi3::*;
    rec.clear();
    let vrs = [200u32, 220u32];
    let t0 = Instant::now();
    // SAFETY: the FMI 3.0 calling sequence on one live instance; every array holds what its
    // length says.
    unsafe {
        let c = (api.instantiate)(
            c"bench".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null(), "fmi3InstantiateCoSimulation");
        let f = F_SUPPLY;
        assert_eq!((api.set)(c, &vr_f, 1, &f, 1), fmi3OK);
        assert_eq!((api.enter)(c, 1, TOL, 0.0, 1, STOP), fmi3OK);
        assert_eq!((api.exit)(c), fmi3OK);
        let mut v = [0.0; 2];
        let (mut e, mut t, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        assert_eq!((api.get)(c, vrs.as_ptr(), 2, v.as_mut_ptr(), 2), fmi3OK);
        rec.push(v);
        let t_loop = Instant::now();
        for k in 0..n_steps(h) {
            let st = (api.do_step)(c, k as f64 * h, h, 1, &mut e, &mut t, &mut early, &mut last);
            assert_eq!(st, fmi3OK, "fmi3DoStep");
            assert_eq!((api.get)(c, vrs.as_ptr(), 2, v.as_mut_ptr(), 2), fmi3OK);
            rec.push(v);
        }
        let loop_time = t_loop.elapsed();
        (api.free)(c);
        (t0.elapsed(), loop_time)
    }
}

/// [`run_fmu3`] on the packaged binary `l`: the whole run's time.
fn run_loaded3(l: &Loaded3, h: f64, rec: &mut Vec<[f64; 2]>) -> Duration {
    run_fmu3(&l.api, &l.token, l.vr_f, h, rec).0
}

/// fmi2DoStep alone (after instantiate and init, which are not timed), h = `h`.
fn run_do_steps(l: &Loaded, h: f64) -> Duration {
    let inst = Instance::new(l, TOL, None);
    let t0 = Instant::now();
    for k in 0..n_steps(h) {
        // SAFETY: c is live.
        ok(
            unsafe { (inst.api.do_step)(inst.c, k as f64 * h, h, fmi2True) },
            "fmi2DoStep",
        );
    }
    t0.elapsed()
}

// ---------------------------------------------------------------------------------------------
// The same workload in this process

/// What one more right-hand-side evaluation costs inside the integrator, where each stage
/// waits for the one before: the 1e-4 workload on a `Dopri5` with the model's right-hand side
/// (a) as it is and (b) evaluated twice per stage, the second time at x + 0 * dx (the same
/// point, but it must wait for the first result). The integrator takes the same steps in
/// both; the difference per evaluation is the marginal cost.
fn marginal_rhs_cost() -> f64 {
    use rp_fmu::model::solver::{dopri5::Dopri5, Tolerance};
    use rp_fmu::model::system::NOMINALS;
    let model = rp_fmu::model::build::model(Variant::System, params()).expect("defaults");
    let inputs = Inputs::default();
    let tol = Tolerance::from_nominals(TOL, &NOMINALS);
    let h = 1e-4;
    let run = |twice: bool| {
        let mut solver = Dopri5::new();
        let mut x = model.initial_state();
        let mut t = 0.0;
        let t0 = Instant::now();
        for k in 0..n_steps(h) {
            t = k as f64 * h;
            let f = |t: f64, x: &State, dx: &mut State| {
                model.rhs(t, x, &inputs, dx);
                if twice {
                    let mut y = *x;
                    for (y, d) in y.iter_mut().zip(dx.iter()) {
                        *y += 0.0 * d;
                    }
                    model.rhs(t, &y, &inputs, dx);
                }
            };
            solver
                .advance(f, &mut t, &mut x, k as f64 * h + h, &tol)
                .expect("the run succeeds");
        }
        black_box((t, x));
        (t0.elapsed(), solver.stats().rhs_evals)
    };
    let once = repeat(21, || run(false).0);
    let twice = repeat(21, || run(true).0);
    let evals = run(false).1;
    (secs(twice) - secs(once)) / evals as f64
}

/// Throughput of two threads of plain floating-point work against one: what this machine
/// gives at best (a loaded or SMT-shared machine gives less than 2).
fn machine_scaling(repeats: usize) -> f64 {
    fn work() -> f64 {
        let mut x = 0.1f64;
        let mut s = 0.0;
        for i in 0..3_000_000u32 {
            x = (x * 1.000_000_1 + 1e-9).sin();
            s += x * f64::from(i);
        }
        s
    }
    let (mut one, mut two) = (Duration::MAX, Duration::MAX);
    for _ in 0..repeats {
        let t0 = Instant::now();
        black_box(work());
        one = one.min(t0.elapsed());
        let t0 = Instant::now();
        let h: Vec<_> = (0..2)
            .map(|_| std::thread::spawn(|| black_box(work())))
            .collect();
        for w in h {
            w.join().expect("worker");
        }
        two = two.min(t0.elapsed());
    }
    2.0 * secs(one) / secs(two)
}

/// The FMU's exported functions called in this process (not through RPSystem.so, whose
/// allocator is its own), so that the counting allocator sees the FMU's allocations: after
/// instantiate and init, 10 000 fmi2DoStep + fmi2GetReal calls at step 1e-4.
fn count_allocations() -> (u64, u64) {
    let (_, calls, allocations) = in_process_calls(1e-4);
    (calls, allocations)
}

/// After instantiate and init, fmi2DoStep + fmi2GetReal(speed, tip) at step `h` over the run,
/// calling the exported functions in this process (symbols a profiler can name): the time of
/// the loop, the number of calls and the heap allocations during the loop.
fn in_process_calls(h: f64) -> (Duration, u64, u64) {
    use rp_fmu::fmi2::exports::*;
    use rp_fmu::variables::{variables, ModelKind};
    let kind = ModelKind::RpSystem;
    let vr = |name: &str| {
        variables(kind)
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no {name}"))
            .vr
    };
    let vrs = [vr("motor.speed"), vr("arm.w_tip")];
    let vr_f = vr("supply.f");
    let guid = CString::new(rp_fmu::fmi2::description::guid(kind)).expect("no NUL");
    let cb = callbacks();
    // SAFETY: the FMI calling sequence with valid arguments; the instance is freed at the end.
    unsafe {
        let c = fmi2Instantiate(
            c"alloc".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            c"file:///tmp".as_ptr(),
            &cb,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null(), "fmi2Instantiate in process");
        ok(
            fmi2SetupExperiment(c, fmi2True, TOL, 0.0, fmi2True, STOP),
            "setup",
        );
        ok(fmi2SetReal(c, &vr_f, 1, &F_SUPPLY), "fmi2SetReal");
        ok(fmi2EnterInitializationMode(c), "enter");
        ok(fmi2ExitInitializationMode(c), "exit");
        let mut v = [0.0; 2];
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        let t0 = Instant::now();
        for k in 0..n_steps(h) {
            ok(fmi2DoStep(c, k as f64 * h, h, fmi2True), "fmi2DoStep");
            ok(
                fmi2GetReal(c, vrs.as_ptr(), 2, v.as_mut_ptr()),
                "fmi2GetReal",
            );
        }
        let elapsed = t0.elapsed();
        let allocations = ALLOCATIONS.load(Ordering::Relaxed) - before;
        ok(fmi2Terminate(c), "terminate");
        fmi2FreeInstance(c);
        (elapsed, 2 * n_steps(h) as u64, allocations)
    }
}

/// [`in_process_calls`] through the FMI 3.0 exports: fmi3DoStep + fmi3GetFloat64(speed, tip)
/// at step `h`, the loop's time (for `perf record` of the FMI 3.0 per-call path): [`run_fmu3`]
/// on the exports compiled into this process.
fn in_process_calls3(h: f64) -> Duration {
    let kind = rp_fmu::variables::ModelKind::RpSystem;
    let token = CString::new(rp_fmu::fmi3::description::token(kind)).expect("no NUL");
    let vr_f = rp_fmu::variables::variables(kind)
        .find(|v| v.name == "supply.f")
        .expect("supply.f")
        .vr;
    let mut rec = Vec::with_capacity(n_steps(h) + 1);
    run_fmu3(&Exports3::in_process(), &token, vr_f, h, &mut rec).1
}

/// Row 1 at step 1e-4 alone and two of it at once on two threads (each with its own
/// instance), alternately `rounds` times, so that both see the same machine: the fastest of
/// each. Each worker notes when it started and ended (the spawning thread may not get a core
/// while both work): the pair's time runs from the first start to the last end.
fn two_threads(l: &Arc<Loaded>, rounds: usize) -> (Duration, Duration) {
    let mut rec = Vec::with_capacity(n_steps(1e-4) + 1);
    let (mut alone, mut pair) = (Duration::MAX, Duration::MAX);
    for _ in 0..rounds {
        alone = alone.min(run_fmu(l, TOL, 1e-4, &mut rec));
        let barrier = Arc::new(Barrier::new(2));
        let workers: Vec<_> = (0..2)
            .map(|_| {
                let (l, barrier) = (Arc::clone(l), Arc::clone(&barrier));
                std::thread::spawn(move || {
                    let mut rec = Vec::with_capacity(n_steps(1e-4) + 1);
                    barrier.wait();
                    let start = Instant::now();
                    run_fmu(&l, TOL, 1e-4, &mut rec);
                    (start, Instant::now())
                })
            })
            .collect();
        let spans: Vec<(Instant, Instant)> = workers
            .into_iter()
            .map(|w| w.join().expect("worker"))
            .collect();
        let first = spans.iter().map(|s| s.0).min().expect("two");
        let last = spans.iter().map(|s| s.1).max().expect("two");
        pair = pair.min(last - first);
    }
    (alone, pair)
}

/// What the ripple sources cost per simulated second (issue 22): the 1e-4 workload in process,
/// (a) the direct start as row 1 runs it, against the same with the flux harmonics and cogging
/// of the main job's run-up (5 % and 1 % of 5th and 7th, 0.013 N m at 24 per turn); (b) the
/// servo's default move, ideal, against the same with the 2 us dead time at 10 kHz (band-limited
/// sign, no events) and sensor errors of 0.05 A and 1 %; (c) the same move with the servo
/// sampled at 8 kHz (`servo.f_sample`, issue 29: every sample a stop and restart of the
/// integrator). Returns the five times [s], each the best of `n`.
fn ripple_cost(n: usize) -> [Duration; 5] {
    use rp_fmu::model::SupplyMode;
    let mut harmonics = params();
    harmonics.motor.psi_5 = 0.03;
    harmonics.motor.psi_7 = 0.01;
    harmonics.motor.t_cog = 0.013;
    let mut servo = params();
    servo.supply.mode = SupplyMode::Servo;
    let mut inverter = servo.clone();
    inverter.servo.t_dead = 2e-6;
    inverter.servo.f_sw = 10e3;
    inverter.servo.i_offset_a = 0.05;
    inverter.servo.i_gain_b = 0.01;
    let mut sampled = servo.clone();
    sampled.servo.f_sample = 8e3;
    [params(), harmonics, servo, inverter, sampled]
        .map(|p| repeat(n, || run_sim_with(p.clone(), TOL, 1e-4, None).0))
}

/// What the whole robot costs per simulated second beside RPSystem (issue 21): the 1e-4
/// workload in process on RPSystem, on RPRobot with the same translational start (the frame
/// free, motor 1's winding shorted: the defaults), and on RPRobot with both axes started
/// direct-on-line at the same supply frequency. Returns the three times [s], each the best of
/// `n`.
fn robot_cost(n: usize) -> [Duration; 3] {
    use rp_fmu::model::SupplyMode;
    let mut both = params();
    both.rot.supply.mode = SupplyMode::Direct;
    both.rot.supply.f = F_SUPPLY;
    [
        (Variant::System, params()),
        (Variant::Robot, params()),
        (Variant::Robot, both),
    ]
    .map(|(variant, p)| {
        repeat(n, || {
            let mut sim =
                rp_fmu::model::build::simulation(variant, p.clone(), 0.0, TOL).expect("defaults");
            let h = 1e-4;
            let t0 = Instant::now();
            for k in 0..n_steps(h) {
                sim.advance_to(k as f64 * h + h).expect("the run succeeds");
            }
            t0.elapsed()
        })
    })
}

/// What friction and end stops cost per simulated second (issue 28): the 1e-4 workload in
/// process on RPSystem, (a) the smooth direct start as row 1 runs it, (b) with physics.md's
/// friction of the guide and nut (F_c 15 N, F_s 25 N, v_s 5 mm/s: it breaks away, then slides),
/// (c) with the friction and an end stop at 20 mm that the slider runs into and stays pressed
/// against. Returns the three times [s] (each the best of `n`) and the state events of each.
fn switch_cost(n: usize) -> ([Duration; 3], [u64; 3]) {
    let mut friction = params();
    friction.slider.friction.coulomb = 15.0;
    friction.slider.friction.stiction = 25.0;
    let mut stop = friction.clone();
    stop.slider.stops.on = true;
    stop.slider.stops.x_max = 0.02;
    let (mut times, mut events) = ([Duration::ZERO; 3], [0; 3]);
    for (k, p) in [params(), friction, stop].iter().enumerate() {
        times[k] = repeat(n, || {
            let (t, sim) = run_sim_with(p.clone(), TOL, 1e-4, None);
            events[k] = sim.state_events();
            t
        });
    }
    (times, events)
}

/// `--round PATH`: one quick pass of the timings behind the table's ratios, written to PATH as
/// JSON: row 1 and row 1" at each step, one chained right-hand-side evaluation, row 1 alone
/// against two at once, the machine's own two-thread control, the ripple sources' cost
/// ([`ripple_cost`]), the whole robot's ([`robot_cost`]) and friction's and stops'
/// ([`switch_cost`]). compare.py runs it next to
/// each of its own passes, so that every ratio it reports pairs measurements made at the same
/// time, and reports the median and spread over the passes.
fn quick_round(fmu_dir: &Path, path: &Path) {
    let l = Arc::new(load(&fmu_dir.join("RPSystem.fmu")));
    let l3 = load3(&fmu_dir.join("fmi3/RPSystem.fmu"), l.vr_f);
    let mut states = Vec::new();
    run_sim(1e-4, Some(&mut states));
    let model = rp_fmu::model::build::model(Variant::System, params()).expect("defaults");
    let mut json = String::from("{\"row1\": [");
    let mut rows3 = Vec::new();
    for (i, &h) in STEPS.iter().enumerate() {
        let mut rec = Vec::with_capacity(n_steps(h) + 1);
        let t = repeat(3, || run_fmu(&l, TOL, h, &mut rec));
        rows3.push(repeat(3, || run_loaded3(&l3, h, &mut rec)));
        let _ = write!(
            json,
            "{}[{h:?}, {:?}]",
            if i > 0 { ", " } else { "" },
            secs(t)
        );
    }
    json.push_str("], \"fmi3\": [");
    for (i, (&h, t)) in STEPS.iter().zip(&rows3).enumerate() {
        let _ = write!(
            json,
            "{}[{h:?}, {:?}]",
            if i > 0 { ", " } else { "" },
            secs(*t)
        );
    }
    let rhs = repeat(3, || chained_rhs(&model, &states, 10));
    let (alone, pair) = two_threads(&l, 3);
    let machine = machine_scaling(1);
    let ripple = ripple_cost(1).map(secs);
    let robot = robot_cost(1).map(secs);
    let (switches, switch_events) = switch_cost(1);
    let switches = switches.map(secs);
    let _ = write!(
        json,
        "], \"rhs_time\": {:?}, \"alone\": {:?}, \"pair\": {:?}, \"machine_scaling\": {machine:?}, \"ripple\": {ripple:?}, \"robot\": {robot:?}, \"switches\": {switches:?}, \"switch_events\": {switch_events:?}}}",
        secs(rhs),
        secs(alone),
        secs(pair)
    );
    std::fs::write(path, json).expect("writing the round's JSON");
}

fn series_json(s: &str, rec: &[[f64; 2]], h: f64, out: &mut String) {
    let col = |i: usize| {
        rec.iter()
            .map(|r| format!("{:?}", r[i]))
            .collect::<Vec<_>>()
            .join(",")
    };
    let _ = write!(
        out,
        "\"{s}\": {{\"h\": {h:?}, \"speed\": [{}], \"w_tip\": [{}]}}",
        col(0),
        col(1)
    );
}

/// `RP_BENCH_PROFILE=1`: only the in-process workload at step 1e-4, 200 times, for a profiler
/// (`perf record target/release/deps/native-*`).
fn profile() {
    let mut acc = 0.0;
    for _ in 0..200 {
        let (_, sim) = run_sim(1e-4, None);
        acc += sim.outputs().w_tip;
    }
    println!("{acc}");
}

/// `RP_BENCH_CALLS=STEP`: the in-process loop of the exported functions (see
/// [`in_process_calls`]) at communication step STEP, the best of 51 runs, for `perf record`.
///
/// `RP_BENCH_ABI=STEP` (with `RP_FMU_DIR`): only row 1 and row 1" at communication step STEP,
/// the best of 21 runs of each printed, for a profiler or a quick before/after of the per-call
/// path.
fn profile_abi(h: f64, fmu_dir: &Path) {
    let l = load(&fmu_dir.join("RPSystem.fmu"));
    let mut rec = Vec::with_capacity(n_steps(h) + 1);
    let t2 = repeat(21, || run_fmu(&l, TOL, h, &mut rec));
    let l3 = load3(&fmu_dir.join("fmi3/RPSystem.fmu"), l.vr_f);
    let t3 = repeat(21, || run_loaded3(&l3, h, &mut rec));
    let n = n_steps(h) as f64;
    println!(
        "step {h:e}: row 1 {:.3} ms ({:.1} ns per DoStep + GetReal), row 1\" {:.3} ms ({:.1} ns)",
        secs(t2) * 1e3,
        secs(t2) * 1e9 / n,
        secs(t3) * 1e3,
        secs(t3) * 1e9 / n
    );
}

/// An in-process DoStep + get loop at a communication step: its time.
type CallsLoop = fn(f64) -> Duration;

fn main() {
    if std::env::var_os("RP_BENCH_PROFILE").is_some() {
        return profile();
    }
    let step_of = |name: &str| std::env::var(name).ok().and_then(|h| h.parse::<f64>().ok());
    // The in-process loops of either standard, the best of 51 runs.
    let calls: [(&str, &str, CallsLoop); 2] = [
        ("RP_BENCH_CALLS", "fmi2DoStep + fmi2GetReal", |h| {
            in_process_calls(h).0
        }),
        (
            "RP_BENCH_CALLS3",
            "fmi3DoStep + fmi3GetFloat64",
            in_process_calls3,
        ),
    ];
    for (var, what, run) in calls {
        if let Some(h) = step_of(var) {
            let t = repeat(51, || run(h));
            let n = n_steps(h) as f64;
            println!(
                "step {h:e}: {:.3} ms for {n} {what} in process, {:.1} ns a pair",
                secs(t) * 1e3,
                secs(t) * 1e9 / n
            );
            return;
        }
    }
    if let Some(h) = step_of("RP_BENCH_ABI") {
        let dir = std::env::var_os("RP_FMU_DIR").map_or_else(
            || Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmus"),
            PathBuf::from,
        );
        return profile_abi(h, &dir);
    }
    let mut json_path = None;
    let mut round_path = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--json" {
            json_path = Some(PathBuf::from(args.next().expect("--json PATH")));
        } else if a == "--round" {
            round_path = Some(PathBuf::from(args.next().expect("--round PATH")));
        }
        // `cargo bench` passes --bench; anything else is ignored too.
    }
    let fmu_dir = std::env::var_os("RP_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmus"));
    if let Some(p) = round_path {
        return quick_round(&fmu_dir, &p);
    }
    let fmu = fmu_dir.join("RPSystem.fmu");
    let l = load(&fmu);
    println!("row 1 drives {} (from {})", l.so.display(), fmu.display());

    // Reference run.
    let mut reference = Vec::with_capacity(n_steps(REF_STEP) + 1);
    let t_ref = run_fmu(&l, REF_TOL, REF_STEP, &mut reference);
    println!(
        "reference: tolerance {REF_TOL:e}, step {REF_STEP:e}: {:.1} ms",
        secs(t_ref) * 1e3
    );
    // How good the reference is: the same at a 10 x looser tolerance.
    let mut looser = Vec::with_capacity(n_steps(REF_STEP) + 1);
    run_fmu(&l, 10.0 * REF_TOL, REF_STEP, &mut looser);

    // Row 1 and the in-process counterpart, per communication step.
    let mut json = String::from("{");
    let _ = write!(
        json,
        "\"fmu\": {:?}, \"so\": {:?}, \"stop\": {STOP:?}, \"tol\": {TOL:?}, \"f\": {F_SUPPLY:?}, \"cores\": {}, ",
        fmu.display().to_string(),
        l.so.display().to_string(),
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
    series_json("reference", &reference, REF_STEP, &mut json);
    json.push_str(", ");
    series_json("reference_looser", &looser, REF_STEP, &mut json);
    let _ = write!(json, ", \"reference_time\": {:?}, \"rows\": [", secs(t_ref));

    // One rhs evaluation, over states along the 1e-4 run.
    let mut states = Vec::new();
    let (_, _) = run_sim(1e-4, Some(&mut states));
    let model = rp_fmu::model::build::model(Variant::System, params()).expect("defaults");
    let inputs = Inputs::default();
    let mut dx = [0.0; rp_fmu::model::NX];
    let rhs = repeat(31, || chained_rhs(&model, &states, 100));
    let rhs_independent = repeat(31, || {
        let t0 = Instant::now();
        for _ in 0..100 {
            for (t, x) in &states {
                model.rhs(black_box(*t), black_box(x), &inputs, &mut dx);
                black_box(&dx);
            }
        }
        t0.elapsed() / (100 * states.len() as u32)
    });
    let marginal = marginal_rhs_cost();
    let mut probe =
        rp_fmu::model::build::simulation(Variant::System, params(), 0.0, TOL).expect("defaults");
    let outputs = repeat(31, || {
        let t0 = Instant::now();
        for _ in 0..100 {
            for (t, x) in &states {
                probe.set_t(*t);
                *probe.x_mut() = *x;
                black_box(black_box(&probe).outputs());
            }
        }
        t0.elapsed() / (100 * states.len() as u32)
    });
    println!(
        "rhs evaluation: {:.1} ns marginal in the integrator, {:.1} ns one after another, \
         {:.1} ns independent ones; Simulation::outputs: {:.1} ns ({} states along the run)",
        marginal * 1e9,
        secs(rhs) * 1e9,
        secs(rhs_independent) * 1e9,
        secs(outputs) * 1e9,
        states.len()
    );

    let (mut bare_1e4, mut do_step_1e4) = (Duration::ZERO, Duration::ZERO);
    for (i, &h) in STEPS.iter().enumerate() {
        let n = n_steps(h);
        let mut rec = Vec::with_capacity(n + 1);
        let t_row = repeat(21, || run_fmu(&l, TOL, h, &mut rec));
        let t_sim = repeat(21, || run_sim(h, None).0);
        let t_do = repeat(21, || run_do_steps(&l, h));
        let (_, sim) = run_sim(h, None);
        let s = sim.stats();
        let o = sim.outputs();
        let last = rec[rec.len() - 1];
        assert!(
            last[0] == o.speed && last[1] == o.w_tip,
            "the FMU and the in-process simulation differ: {last:?} vs {} {}",
            o.speed,
            o.w_tip
        );
        if h == 1e-4 {
            bare_1e4 = t_sim;
            do_step_1e4 = t_do;
        }
        let rhs_time = s.rhs_evals as f64 * secs(rhs);
        println!(
            "step {h:e}: row 1 {:.3} ms ({n} DoStep + GetReal); DoStep alone {:.3} ms; in-process advance {:.3} ms; \
             {} accepted, {} rejected, {} rhs evaluations = {:.3} ms, {:.1} % of row 1 outside the rhs",
            secs(t_row) * 1e3,
            secs(t_do) * 1e3,
            secs(t_sim) * 1e3,
            s.accepted,
            s.rejected,
            s.rhs_evals,
            rhs_time * 1e3,
            100.0 * (1.0 - rhs_time / secs(t_row))
        );
        if i > 0 {
            json.push_str(", ");
        }
        let _ = write!(
            json,
            "{{\"h\": {h:?}, \"time\": {:?}, \"do_step_only\": {:?}, \"in_process\": {:?}, \
             \"accepted\": {}, \"rejected\": {}, \"rhs_evals\": {}, ",
            secs(t_row),
            secs(t_do),
            secs(t_sim),
            s.accepted,
            s.rejected,
            s.rhs_evals
        );
        series_json("series", &rec, h, &mut json);
        json.push('}');
    }
    json.push(']');

    // Row 1 through the FMI 3.0 FMU: the same results, bit for bit, and the time.
    json.push_str(", \"fmi3\": [");
    let l3 = load3(&fmu_dir.join("fmi3/RPSystem.fmu"), l.vr_f);
    for (i, &h) in STEPS.iter().enumerate() {
        let (mut rec2, mut rec3) = (Vec::new(), Vec::with_capacity(n_steps(h) + 1));
        run_fmu(&l, TOL, h, &mut rec2);
        let t3 = repeat(21, || run_loaded3(&l3, h, &mut rec3));
        assert!(rec2 == rec3, "FMI 3.0 and FMI 2.0 runs differ at step {h}");
        println!(
            "FMI 3.0, step {h:e}: {:.3} ms (same results as row 1)",
            secs(t3) * 1e3
        );
        if i > 0 {
            json.push_str(", ");
        }
        let _ = write!(json, "{{\"h\": {h:?}, \"time\": {:?}, ", secs(t3));
        series_json("series", &rec3, h, &mut json);
        json.push('}');
    }
    json.push(']');

    // Row 1 at tighter tolerances: the same loop, for comparisons at equal accuracy.
    json.push_str(", \"tighter\": [");
    let mut first = true;
    for &tol in &TIGHTER {
        for &h in &STEPS {
            let mut rec = Vec::with_capacity(n_steps(h) + 1);
            let t_row = repeat(11, || run_fmu(&l, tol, h, &mut rec));
            let s = run_sim_with(params(), tol, h, None).1.stats();
            println!(
                "row 1 at tolerance {tol:e}, step {h:e}: {:.3} ms, {} rhs",
                secs(t_row) * 1e3,
                s.rhs_evals
            );
            if !first {
                json.push_str(", ");
            }
            first = false;
            let _ = write!(
                json,
                "{{\"h\": {h:?}, \"tol\": {tol:?}, \"time\": {:?}, \"rhs_evals\": {}, ",
                secs(t_row),
                s.rhs_evals
            );
            series_json("series", &rec, h, &mut json);
            json.push('}');
        }
    }
    json.push(']');

    // Row 1 with the other integrator (solver.method = dopri5), at the same tolerance.
    json.push_str(", \"dopri5\": [");
    for (i, &h) in STEPS.iter().enumerate() {
        let mut rec = Vec::with_capacity(n_steps(h) + 1);
        let t_row = repeat(11, || run_fmu_with(&l, Some(DOPRI5), TOL, h, &mut rec));
        let mut p = params();
        p.method = rp_fmu::model::solver::Method::Dopri5;
        let s = run_sim_with(p, TOL, h, None).1.stats();
        println!(
            "row 1 with DOPRI5, step {h:e}: {:.3} ms, {} rhs, {}+{} steps",
            secs(t_row) * 1e3,
            s.rhs_evals,
            s.accepted,
            s.rejected
        );
        if i > 0 {
            json.push_str(", ");
        }
        let _ = write!(
            json,
            "{{\"h\": {h:?}, \"time\": {:?}, \"accepted\": {}, \"rejected\": {}, \"rhs_evals\": {}, ",
            secs(t_row),
            s.accepted,
            s.rejected,
            s.rhs_evals
        );
        series_json("series", &rec, h, &mut json);
        json.push('}');
    }
    json.push(']');

    // Two threads, each with its own instance, against one.
    let l = Arc::new(l);
    let (alone, pair) = two_threads(&l, 9);
    let scaling = 2.0 * secs(alone) / secs(pair);
    println!(
        "two threads, two instances, step 1e-4: {:.3} ms for both runs: throughput {scaling:.2} x one thread",
        secs(pair) * 1e3
    );
    let machine = machine_scaling(5);
    println!("this machine, two threads of plain arithmetic: {machine:.2} x one");
    let (calls, allocations) = count_allocations();
    println!(
        "heap allocations in {calls} fmi2DoStep + fmi2GetReal calls after init: {allocations}"
    );
    let bare = secs(bare_1e4) / n_steps(1e-4) as f64;
    let do_step = secs(do_step_1e4) / n_steps(1e-4) as f64;
    let _ = write!(
        json,
        ", \"rhs_time\": {:?}, \"rhs_time_marginal\": {marginal:?}, \"rhs_time_independent\": {:?}, \"outputs_time\": {:?}, \"two_threads_time\": {:?}, \"thread_scaling\": {scaling:?}, \
         \"machine_scaling\": {machine:?}, \"alloc_calls\": {calls}, \"allocations\": {allocations}, \
         \"do_step_overhead\": {{\"do_step\": {do_step:?}, \"bare_step\": {bare:?}, \"over_bare_step\": {:?}, \"over_7_rhs\": {:?}}}}}",
        secs(rhs),
        secs(rhs_independent),
        secs(outputs),
        secs(pair),
        do_step - bare,
        do_step - 7.0 * secs(rhs),
    );
    if let Some(p) = json_path {
        if let Some(d) = p.parent() {
            std::fs::create_dir_all(d).expect("creating the JSON folder");
        }
        std::fs::write(&p, json).expect("writing the JSON");
        println!("wrote {}", p.display());
    }
}
