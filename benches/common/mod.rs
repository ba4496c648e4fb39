//! What the benches share (`benches/native.rs` and the peers' bench, `benches/peers`, include
//! this file): the workload's constants, row 1's importer — the packaged FMU unzipped, its
//! `RPSystem.so` opened with libloading and driven by a lean loop through the FMI 2.0 C ABI —
//! the same workload on [`Simulation`] in process, and the latency of one right-hand side.

use fmi_sys::fmi2::*;
use libloading::Library;
use rp_fmu::model::{Inputs, Model, Params, Simulation, State, Variant};
use std::ffi::{c_char, c_void, CStr, CString};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Simulated time of every run [s].
pub(crate) const STOP: f64 = 1.0;
/// The FMU's default relative tolerance, row 1's.
pub(crate) const TOL: f64 = 1e-6;
/// Supply frequency of the direct start [Hz].
pub(crate) const F_SUPPLY: f64 = 50.0;

/// The FMI functions the loop calls (plain function pointers: Copy and Send).
#[derive(Clone, Copy)]
pub(crate) struct Api {
    pub(crate) instantiate: fmi2InstantiateTYPE,
    pub(crate) free_instance: fmi2FreeInstanceTYPE,
    pub(crate) setup_experiment: fmi2SetupExperimentTYPE,
    pub(crate) enter_initialization_mode: fmi2ComponentTYPE,
    pub(crate) exit_initialization_mode: fmi2ComponentTYPE,
    pub(crate) terminate: fmi2ComponentTYPE,
    pub(crate) get_real: fmi2GetRealTYPE,
    pub(crate) set_real: fmi2SetRealTYPE,
    pub(crate) set_integer: fmi2SetIntegerTYPE,
    pub(crate) do_step: fmi2DoStepTYPE,
}

/// The unzipped FMU and its opened binary. Field order is drop order.
pub(crate) struct Loaded {
    pub(crate) api: Api,
    _lib: Library,
    pub(crate) guid: CString,
    pub(crate) resources: CString,
    pub(crate) vr_speed: u32,
    pub(crate) vr_tip: u32,
    pub(crate) vr_f: u32,
    pub(crate) vr_method: u32,
    pub(crate) so: PathBuf,
    _dir: tempfile::TempDir,
}

/// The value of attribute `name` in the XML element text `element`.
pub(crate) fn attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

/// Value reference of the ScalarVariable called `name` in `xml`.
pub(crate) fn value_reference(xml: &str, name: &str) -> u32 {
    let key = format!("<ScalarVariable name=\"{name}\"");
    let at = xml
        .find(&key)
        .unwrap_or_else(|| panic!("modelDescription.xml has no variable {name}"));
    let end = at + xml[at..].find('>').expect("a closed element");
    attribute(&xml[at..end], "valueReference")
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("{name} has no valueReference"))
}

pub(crate) fn load(fmu: &Path) -> Loaded {
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (build the FMUs first: cargo run --release -p fmu-build -- build --out target/fmus)",
            fmu.display()
        )
    });
    let mut zip = zip::ZipArchive::new(file).expect("the FMU is a zip archive");
    let dir = tempfile::Builder::new()
        .prefix("rp-bench-")
        .tempdir()
        .expect("a temporary folder");
    zip.extract(dir.path()).expect("unzipping the FMU");
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .expect("modelDescription.xml");
    let head_end = xml
        .find("<fmiModelDescription")
        .expect("an FMI model description");
    let head = &xml[head_end..head_end + xml[head_end..].find('>').expect("closed")];
    let guid = attribute(head, "guid").expect("a GUID").to_string();
    let so = dir.path().join("binaries/linux64/RPSystem.so");
    // SAFETY: an FMU binary; loading runs its initialisers, which an importer trusts.
    let lib = unsafe { Library::new(&so) }.expect("opening RPSystem.so");
    macro_rules! sym {
        ($name:literal) => {
            // SAFETY: the FMI 2.0 headers give the symbol this type; `lib` outlives every use.
            *unsafe { lib.get($name) }.expect(concat!("the binary exports ", $name))
        };
    }
    let api = Api {
        instantiate: sym!("fmi2Instantiate"),
        free_instance: sym!("fmi2FreeInstance"),
        setup_experiment: sym!("fmi2SetupExperiment"),
        enter_initialization_mode: sym!("fmi2EnterInitializationMode"),
        exit_initialization_mode: sym!("fmi2ExitInitializationMode"),
        terminate: sym!("fmi2Terminate"),
        get_real: sym!("fmi2GetReal"),
        set_real: sym!("fmi2SetReal"),
        set_integer: sym!("fmi2SetInteger"),
        do_step: sym!("fmi2DoStep"),
    };
    let resources = format!("file://{}/resources", dir.path().display());
    Loaded {
        api,
        _lib: lib,
        guid: CString::new(guid).expect("no NUL"),
        resources: CString::new(resources).expect("no NUL"),
        vr_speed: value_reference(&xml, "motor.speed"),
        vr_tip: value_reference(&xml, "arm.w_tip"),
        vr_f: value_reference(&xml, "supply.f"),
        vr_method: value_reference(&xml, "solver.method"),
        so,
        _dir: dir,
    }
}

// The FMU calls logger(env, name, status, category, "%s", text). On x86_64 System V (the linux64
// platform of these FMUs) the first six integer arguments travel in the same registers whether
// the call is variadic or not, so this fixed-arity function reads them correctly.
pub(crate) unsafe extern "C" fn print_log(
    _env: *mut c_void,
    _name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    _fmt: *const c_char,
    text: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: NUL-terminated strings valid during the call (FMI 2.0 §2.1.5).
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    eprintln!("FMU [{status}] {}: {}", s(category), s(text));
}

pub(crate) fn callbacks() -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        fmi2Status,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see `print_log`: identical register use for the calls the FMU makes.
    let logger = unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(print_log as Fixed)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// An initialized co-simulation instance.
pub(crate) struct Instance {
    pub(crate) api: Api,
    pub(crate) c: fmi2Component,
    _cb: Box<fmi2CallbackFunctions>,
}

pub(crate) fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2OK, "{what} returned {status}");
}

impl Instance {
    /// `method`: the `solver.method` to set, if not the FMU's default.
    pub(crate) fn new(l: &Loaded, tol: f64, method: Option<i32>) -> Instance {
        let api = l.api;
        let cb = Box::new(callbacks());
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (api.instantiate)(
                c"bench".as_ptr(),
                fmi2CoSimulation,
                l.guid.as_ptr(),
                l.resources.as_ptr(),
                &*cb,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        // SAFETY: c is a live instance; the pointers are valid for the calls.
        unsafe {
            ok(
                (api.setup_experiment)(c, fmi2True, tol, 0.0, fmi2True, STOP),
                "fmi2SetupExperiment",
            );
            ok((api.set_real)(c, &l.vr_f, 1, &F_SUPPLY), "fmi2SetReal");
            if let Some(m) = method {
                ok((api.set_integer)(c, &l.vr_method, 1, &m), "fmi2SetInteger");
            }
            ok(
                (api.enter_initialization_mode)(c),
                "fmi2EnterInitializationMode",
            );
            ok(
                (api.exit_initialization_mode)(c),
                "fmi2ExitInitializationMode",
            );
        }
        Instance { api, c, _cb: cb }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: c is live and freed once.
        unsafe {
            (self.api.terminate)(self.c);
            (self.api.free_instance)(self.c);
        }
    }
}

/// Communication steps of size `h` in the run.
pub(crate) fn n_steps(h: f64) -> usize {
    (STOP / h).round() as usize
}

/// The whole user loop: instantiate, initialize, then DoStep + GetReal(speed, tip) per step
/// into `rec` (cleared first; it should have its capacity already), free. Returns the time.
pub(crate) fn run_fmu(l: &Loaded, tol: f64, h: f64, rec: &mut Vec<[f64; 2]>) -> Duration {
    run_fmu_with(l, None, tol, h, rec)
}

/// [`run_fmu`] with `solver.method` = `method` where given.
pub(crate) fn run_fmu_with(
    l: &Loaded,
    method: Option<i32>,
    tol: f64,
    h: f64,
    rec: &mut Vec<[f64; 2]>,
) -> Duration {
    rec.clear();
    let vrs = [l.vr_speed, l.vr_tip];
    let t0 = Instant::now();
    {
        let inst = Instance::new(l, tol, method);
        let (api, c) = (inst.api, inst.c);
        let mut v = [0.0; 2];
        // SAFETY: c is live; vrs and v hold two elements.
        unsafe {
            ok(
                (api.get_real)(c, vrs.as_ptr(), 2, v.as_mut_ptr()),
                "fmi2GetReal",
            );
            rec.push(v);
            for k in 0..n_steps(h) {
                ok((api.do_step)(c, k as f64 * h, h, fmi2True), "fmi2DoStep");
                ok(
                    (api.get_real)(c, vrs.as_ptr(), 2, v.as_mut_ptr()),
                    "fmi2GetReal",
                );
                rec.push(v);
            }
        }
    }
    t0.elapsed()
}

/// The workload's parameters: the defaults with the 50 Hz supply.
pub(crate) fn params() -> Params {
    let mut p = Params::default();
    p.supply.f = F_SUPPLY;
    p
}

/// One right-hand-side evaluation of `model` at the `states` (with their times), each on the
/// previous result (x + 0 * dx, which the compiler may not fold), as stage after stage in the
/// integrator: this times the latency of one evaluation, not the throughput of independent ones
/// overlapping in the processor. `passes` times over the states; the time per evaluation.
pub(crate) fn chained_rhs(model: &Model, states: &[(f64, State)], passes: u32) -> Duration {
    let inputs = Inputs::default();
    let mut dx = [0.0; rp_fmu::model::NX];
    let t0 = Instant::now();
    for _ in 0..passes {
        for (t, x) in states {
            let mut y = *x;
            for (y, d) in y.iter_mut().zip(&dx) {
                *y += 0.0 * d;
            }
            model.rhs(*t, &y, &inputs, &mut dx);
        }
    }
    black_box(&dx);
    t0.elapsed() / (passes * states.len() as u32)
}

/// The fastest of `n` runs: on a machine shared with other work, the run least disturbed.
pub(crate) fn repeat(n: usize, mut f: impl FnMut() -> Duration) -> Duration {
    (0..n).map(|_| f()).min().expect("n > 0")
}

/// `d` in seconds.
pub(crate) fn secs(d: Duration) -> f64 {
    d.as_secs_f64()
}

/// What fmi2DoStep does, without the C ABI: advance to the next communication point.
/// Returns the time, the final simulation and (if `states`) every 10th state with its time.
pub(crate) fn run_sim(h: f64, states: Option<&mut Vec<(f64, State)>>) -> (Duration, Simulation) {
    run_sim_with(params(), TOL, h, states)
}

/// [`run_sim`] with parameters `p` and tolerance `tol`.
pub(crate) fn run_sim_with(
    p: Params,
    tol: f64,
    h: f64,
    states: Option<&mut Vec<(f64, State)>>,
) -> (Duration, Simulation) {
    let mut sim = rp_fmu::model::build::simulation(Variant::System, p, 0.0, tol).expect("defaults");
    let n = n_steps(h);
    match states {
        None => {
            let t0 = Instant::now();
            for k in 0..n {
                sim.advance_to(k as f64 * h + h).expect("the run succeeds");
            }
            (t0.elapsed(), sim)
        }
        Some(states) => {
            for k in 0..n {
                sim.advance_to(k as f64 * h + h).expect("the run succeeds");
                if k % 10 == 0 {
                    states.push((sim.t(), *sim.x()));
                }
            }
            (Duration::ZERO, sim)
        }
    }
}
