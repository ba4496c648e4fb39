//! Reliability and security of the C ABI under bad calls, bad values, faults and threads
//! (issue 7). Every call goes through the exported `extern "C"` functions of
//! `rp_fmu::fmi2::exports`, as an importer makes them; after each call the instance's state is
//! also read white-box and compared with the state the rules give. Run with `--nocapture` to
//! see the counts.

mod common;
#[path = "reliability/harness.rs"]
mod harness;
#[path = "reliability/matrix.rs"]
mod matrix;
#[path = "reliability/sequences.rs"]
mod sequences;

use common::{callbacks, Fmu, Log};
use harness::*;
use rp_fmu::fmi2::description::guid;
use rp_fmu::fmi2::exports::*;
use rp_fmu::fmi2::instance::State;
use rp_fmu::fmi2::types::*;
use rp_fmu::variables::ModelKind;
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};
use std::time::Instant;

// -- 1. The bad-call matrix ---------------------------------------------------------------------

/// Every function with a NULL instance: fmi2Error, no crash, nothing to log to. Returns the count.
fn null_instance_cases() -> usize {
    let c: fmi2Component = null_mut();
    let (mut r, mut i, mut b, mut s) = (0.0, 0, 0, null());
    let mut st: fmi2Status = 0;
    let mut state: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut info = fmi2EventInfo::default();
    let vr = 0u32;
    let results: Vec<(&str, fmi2Status)> = unsafe {
        vec![
            ("fmi2SetDebugLogging", fmi2SetDebugLogging(c, 1, 0, null())),
            (
                "fmi2SetupExperiment",
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            ),
            (
                "fmi2EnterInitializationMode",
                fmi2EnterInitializationMode(c),
            ),
            ("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c)),
            ("fmi2Terminate", fmi2Terminate(c)),
            ("fmi2Reset", fmi2Reset(c)),
            ("fmi2GetReal", fmi2GetReal(c, &vr, 1, &mut r)),
            ("fmi2GetInteger", fmi2GetInteger(c, &vr, 1, &mut i)),
            ("fmi2GetBoolean", fmi2GetBoolean(c, &vr, 1, &mut b)),
            ("fmi2GetString", fmi2GetString(c, &vr, 1, &mut s)),
            ("fmi2SetReal", fmi2SetReal(c, &vr, 1, &r)),
            ("fmi2SetInteger", fmi2SetInteger(c, &vr, 1, &i)),
            ("fmi2SetBoolean", fmi2SetBoolean(c, &vr, 1, &b)),
            ("fmi2SetString", fmi2SetString(c, &vr, 1, &s)),
            ("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut state)),
            ("fmi2SetFMUstate", fmi2SetFMUstate(c, state)),
            ("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut state)),
            (
                "fmi2SerializedFMUstateSize",
                fmi2SerializedFMUstateSize(c, state, &mut size),
            ),
            (
                "fmi2SerializeFMUstate",
                fmi2SerializeFMUstate(c, state, null_mut(), 0),
            ),
            (
                "fmi2DeSerializeFMUstate",
                fmi2DeSerializeFMUstate(c, null(), 0, &mut state),
            ),
            (
                "fmi2GetDirectionalDerivative",
                fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &r, &mut r),
            ),
            (
                "fmi2SetRealInputDerivatives",
                fmi2SetRealInputDerivatives(c, &vr, 1, &1, &r),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                fmi2GetRealOutputDerivatives(c, &vr, 1, &1, &mut r),
            ),
            ("fmi2DoStep", fmi2DoStep(c, 0.0, 1e-3, 1)),
            ("fmi2CancelStep", fmi2CancelStep(c)),
            ("fmi2GetStatus", fmi2GetStatus(c, fmi2DoStepStatus, &mut st)),
            (
                "fmi2GetRealStatus",
                fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r),
            ),
            (
                "fmi2GetIntegerStatus",
                fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i),
            ),
            (
                "fmi2GetBooleanStatus",
                fmi2GetBooleanStatus(c, fmi2Terminated, &mut b),
            ),
            (
                "fmi2GetStringStatus",
                fmi2GetStringStatus(c, fmi2PendingStatus, &mut s),
            ),
            ("fmi2EnterEventMode", fmi2EnterEventMode(c)),
            ("fmi2NewDiscreteStates", fmi2NewDiscreteStates(c, &mut info)),
            (
                "fmi2EnterContinuousTimeMode",
                fmi2EnterContinuousTimeMode(c),
            ),
            (
                "fmi2CompletedIntegratorStep",
                fmi2CompletedIntegratorStep(c, 1, &mut b, &mut i),
            ),
            ("fmi2SetTime", fmi2SetTime(c, 0.0)),
            ("fmi2SetContinuousStates", fmi2SetContinuousStates(c, &r, 1)),
            ("fmi2GetDerivatives", fmi2GetDerivatives(c, &mut r, 1)),
            (
                "fmi2GetEventIndicators",
                fmi2GetEventIndicators(c, &mut r, 1),
            ),
            (
                "fmi2GetContinuousStates",
                fmi2GetContinuousStates(c, &mut r, 1),
            ),
            (
                "fmi2GetNominalsOfContinuousStates",
                fmi2GetNominalsOfContinuousStates(c, &mut r, 1),
            ),
        ]
    };
    assert_eq!(results.len(), Api::ALL.len());
    for (name, status) in &results {
        assert_eq!(*status, fmi2Error, "{name} with a NULL instance");
    }
    // fmi2FreeInstance(NULL) is a no-op; the two functions without an instance answer.
    unsafe { fmi2FreeInstance(null_mut()) };
    let text = |p: *const c_char| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(text(fmi2GetTypesPlatform()), "default");
    assert_eq!(text(fmi2GetVersion()), "2.0");
    results.len() + 3
}

/// How an fmi2Instantiate case should end.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Made {
    /// NULL, with an error logged (if there is a logger).
    Refused,
    /// NULL, and nothing to log to.
    RefusedSilently,
    /// An instance, nothing logged.
    Instance,
    /// An instance, with a warning about the resource location.
    Warned,
}

/// fmi2Instantiate with bad and odd arguments. Returns the count.
fn instantiate_cases() -> usize {
    let log = Log::default();
    let cb = callbacks(&log);
    let mut no_logger = cb;
    no_logger.logger = None;
    let long_uri = format!("file:///{}", "a/".repeat(50_000));
    let long_name = "n".repeat(100_000);
    let not_utf8: &[u8] = b"file:///tmp/\xff\xfe\0";
    struct Args<'a> {
        what: &'a str,
        name: Option<&'a [u8]>,
        ty: fmi2Type,
        guid: Option<String>,
        resources: Option<&'a [u8]>,
        cb: Option<&'a fmi2CallbackFunctions>,
        made: Made,
    }
    let g = |k: ModelKind| Some(guid(k));
    let mut cases: Vec<Args> = Vec::new();
    for kind in ModelKind::ALL {
        for ty in [fmi2ModelExchange, fmi2CoSimulation] {
            let base = |what, made| Args {
                what,
                name: Some(b"inst\0"),
                ty,
                guid: g(kind),
                resources: None,
                cb: Some(&cb),
                made,
            };
            cases.push(base("valid, no resources", Made::Instance));
            for (what, uri, made) in [
                ("file:///abs", &b"file:///tmp/res\0"[..], Made::Instance),
                ("file:/abs", b"file:/tmp/res\0", Made::Instance),
                (
                    "file://localhost/abs",
                    b"file://localhost/tmp/r\0",
                    Made::Instance,
                ),
                (
                    "percent-escapes",
                    b"file:///tmp/a%20b%2Fc\0",
                    Made::Instance,
                ),
                ("empty resource URI", b"\0", Made::Instance),
                ("URI not UTF-8 (ignored)", not_utf8, Made::Instance),
                ("http URI", b"http://example.org/res\0", Made::Warned),
                ("file://host/", b"file://host/tmp\0", Made::Warned),
                ("bad percent-escape", b"file:///tmp/%zz\0", Made::Warned),
                (
                    "truncated percent-escape",
                    b"file:///tmp/%4\0",
                    Made::Warned,
                ),
                (
                    "escape decoding to invalid UTF-8",
                    b"file:///tmp/%ff\0",
                    Made::Warned,
                ),
                ("relative path", b"resources/x\0", Made::Warned),
                ("bare file:", b"file:\0", Made::Warned),
                ("printf directives", b"%s%n%s%n\0", Made::Warned),
            ] {
                let mut a = base(what, made);
                a.resources = Some(uri);
                cases.push(a);
            }
            let mut a = base("very long resource URI", Made::Instance);
            let long = format!("{long_uri}\0");
            a.resources = Some(Box::leak(long.into_bytes().into_boxed_slice()));
            cases.push(a);
            let mut a = base("instance name of 100 000 characters", Made::Instance);
            let long = format!("{long_name}\0");
            a.name = Some(Box::leak(long.into_bytes().into_boxed_slice()));
            cases.push(a);
            let mut a = base("wrong GUID", Made::Refused);
            a.guid = Some("{00000000-0000-0000-0000-000000000000}".into());
            cases.push(a);
            let mut a = base("GUID with a trailing space", Made::Refused);
            a.guid = Some(format!("{} ", guid(kind)));
            cases.push(a);
            let mut a = base("empty GUID", Made::Refused);
            a.guid = Some(String::new());
            cases.push(a);
            let mut a = base("NULL GUID", Made::Refused);
            a.guid = None;
            cases.push(a);
            let mut a = base("NULL instance name", Made::Refused);
            a.name = None;
            cases.push(a);
            let mut a = base("empty instance name", Made::Refused);
            a.name = Some(b"\0");
            cases.push(a);
            let mut a = base("instance name not UTF-8", Made::Refused);
            a.name = Some(b"\xc3\x28\0");
            cases.push(a);
            let mut a = base("NULL callbacks", Made::RefusedSilently);
            a.cb = None;
            cases.push(a);
            let mut a = base("no logger", Made::RefusedSilently);
            a.cb = Some(&no_logger);
            cases.push(a);
        }
        for ty in [2, -1, 7, i32::MAX] {
            cases.push(Args {
                what: "fmuType out of range",
                name: Some(b"inst\0"),
                ty,
                guid: g(kind),
                resources: None,
                cb: Some(&cb),
                made: Made::Refused,
            });
        }
    }
    for a in &cases {
        log.take();
        let guid_c = a.guid.as_ref().map(|s| CString::new(s.as_str()).unwrap());
        let p = |b: Option<&[u8]>| b.map_or(null(), |b| b.as_ptr() as *const c_char);
        let c = unsafe {
            fmi2Instantiate(
                p(a.name),
                a.ty,
                guid_c.as_ref().map_or(null(), |g| g.as_ptr()),
                p(a.resources),
                a.cb.map_or(null(), |cb| cb as *const _),
                0,
                0,
            )
        };
        let msgs = log.take();
        let what = || format!("fmi2Instantiate: {} (type {})", a.what, a.ty);
        assert_no_internal_error(&msgs, &what);
        match a.made {
            Made::Refused => {
                assert!(c.is_null(), "{}", what());
                assert!(
                    logged(&msgs, fmi2Error, "fmi2Instantiate"),
                    "{}: {msgs:?}",
                    what()
                );
            }
            Made::RefusedSilently => {
                assert!(c.is_null(), "{}", what());
                assert!(msgs.is_empty(), "{}", what());
            }
            Made::Instance | Made::Warned => {
                assert!(!c.is_null(), "{}: {msgs:?}", what());
                if a.made == Made::Warned {
                    assert!(
                        msgs.iter().any(|m| m.status == fmi2Warning
                            && m.text.starts_with("fmi2Instantiate: resource location")),
                        "{}: {msgs:?}",
                        what()
                    );
                } else {
                    assert!(msgs.is_empty(), "{}: {msgs:?}", what());
                }
                // The instance works, then is freed.
                let kind = ModelKind::ALL
                    .into_iter()
                    .find(|k| Some(guid(*k)) == a.guid)
                    .unwrap();
                let fmu = Fmu {
                    c,
                    log: Box::default(),
                    kind,
                };
                // The instance logs to `log`, not to fmu.log: check the state directly.
                assert_eq!(state_of(&fmu), State::Instantiated);
                unsafe {
                    assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), fmi2OK);
                    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
                    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
                    if a.ty == fmi2CoSimulation {
                        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2OK, "{}", what());
                    }
                }
                drop(fmu);
            }
        }
    }
    cases.len()
}

#[test]
fn bad_call_matrix() {
    let start = Instant::now();
    let table = matrix::cases();
    let mut tally = matrix::Tally::default();
    for kind in ModelKind::ALL {
        matrix::run(kind, &table, &mut tally);
    }
    let nulls = null_instance_cases();
    let inst = instantiate_cases();
    let total = tally.cases + nulls + inst;
    println!(
        "bad-call matrix: {total} cases = {} (function x state x argument, from {} argument \
         cases of {} functions, 3 models x 2 interfaces x 6 states) + {nulls} NULL-instance \
         + {inst} fmi2Instantiate; statuses {:?}; {:.2} s",
        tally.cases,
        tally.arg_cases,
        Api::ALL.len(),
        tally.by_status,
        start.elapsed().as_secs_f64()
    );
    assert!(
        tally.failures.is_empty(),
        "{} of {} cases broke the rules:\n{}",
        tally.failures.len(),
        tally.cases,
        tally.failures.join("\n")
    );
    assert!(total >= 300, "only {total} cases");
}

// -- 2. Random call sequences -------------------------------------------------------------------

#[test]
fn random_call_sequences() {
    let start = Instant::now();
    let counts = sequences::run(
        std::env::var("RP_FMU_SEQUENCES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(2000),
        100..300,
    );
    println!(
        "random sequences: {} sequences, {} calls ({} fmi2OK, {} not; {} successful steps), \
         non-finite values under fmi2OK: {} derivatives (F1a), {} after extreme parameters \
         (F1b); calls per state {:?}; {:.2} s",
        counts.sequences,
        counts.calls,
        counts.ok,
        counts.not_ok,
        counts.steps,
        counts.f1a,
        counts.f1b,
        counts.by_state,
        start.elapsed().as_secs_f64()
    );
    assert!(counts.calls >= 100_000, "only {} calls", counts.calls);
}

// -- 3. Memory: the workload that tests/valgrind.sh runs under memcheck -------------------------

/// One cycle: instantiate, run, save and restore states, serialize, take the error paths, free.
fn workload_cycle(i: usize) {
    let kind = ModelKind::ALL[i % 3];
    let me = i % 4 == 3;
    let fmu = if me {
        Fmu::new_me(kind)
    } else {
        Fmu::new(kind)
    };
    let c = fmu.c;
    unsafe {
        if i.is_multiple_of(5) {
            let cats = [c"logAll".as_ptr()];
            assert_eq!(fmi2SetDebugLogging(c, 1, 1, cats.as_ptr()), fmi2OK);
        }
        let poison = i % 7 == 6 && has_motor(kind) && !me;
        if poison {
            assert_eq!(fmu.set_int("supply.mode", 4), fmi2OK);
        }
        enter_init(&fmu);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        if me {
            let n = nx(kind);
            let mut x = vec![0.0; n];
            assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
            assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), n), fmi2OK);
            assert_eq!(fmi2SetTime(c, 1e-4), fmi2OK);
            assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), n), fmi2OK);
            assert_eq!(fmi2GetDerivatives(c, x.as_mut_ptr(), n), fmi2OK);
            let (mut e, mut t) = (0, 0);
            assert_eq!(fmi2CompletedIntegratorStep(c, 1, &mut e, &mut t), fmi2OK);
        } else {
            assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 1), fmi2OK);
            assert_eq!(fmi2DoStep(c, 1e-4, 1e-4, 1), fmi2OK);
        }
        // FMU states: get, overwrite in place, serialize, deserialize (new and in place), set.
        let mut s = get_state(&fmu);
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
        let bytes = serialize(&fmu, s);
        let (st, mut s2) = deserialize(&fmu, &bytes);
        assert_eq!(st, fmi2OK);
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(c, s2), fmi2OK);
        let (st, none) = deserialize(&fmu, &bytes[..bytes.len() / 2]);
        assert_eq!((st, none), (fmi2Error, null_mut()));
        free_state(&fmu, s);
        free_state(&fmu, s2);
        // Error paths, each followed by a reset.
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(c, &99_999, 1, &mut v), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2OK);
        assert_eq!(fmi2SetReal(c, &input_vr(kind), 1, &f64::NAN), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2OK);
        if poison {
            assert_eq!(fmu.set_int("supply.mode", 4), fmi2OK);
            enter_init(&fmu);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
            assert_eq!(fmu.set("supply.u_a", 1e308), fmi2OK);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 1), fmi2Discard);
            assert_eq!(fmi2Terminate(c), fmi2OK);
        }
    }
    // Refused and warned instantiations.
    let log = Log::default();
    let cb = callbacks(&log);
    let g = CString::new(guid(kind)).unwrap();
    unsafe {
        let bad = fmi2Instantiate(
            c"x".as_ptr(),
            fmi2CoSimulation,
            c"{bad}".as_ptr(),
            null(),
            &cb,
            0,
            0,
        );
        assert!(bad.is_null());
        if i.is_multiple_of(10) {
            let w = fmi2Instantiate(
                c"w".as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                c"http://%zz".as_ptr(),
                &cb,
                0,
                1,
            );
            assert!(!w.is_null());
            fmi2FreeInstance(w);
        }
    }
    drop(fmu);
}

fn input_vr(kind: ModelKind) -> u32 {
    find(kind, |v| v.causality == rp_fmu::variables::Causality::Input)
        .unwrap()
        .vr
}

/// Run by tests/valgrind.sh under memcheck; RP_FMU_VALGRIND_CYCLES sets the count (10 000).
#[test]
#[ignore = "run under valgrind by tests/valgrind.sh"]
fn valgrind_workload() {
    let n: usize = std::env::var("RP_FMU_VALGRIND_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000);
    for i in 0..n {
        workload_cycle(i);
    }
    println!("valgrind workload: {n} cycles done");
}

/// The same workload without valgrind, fewer cycles, so that it always runs.
#[test]
fn memory_workload() {
    for i in 0..300 {
        workload_cycle(i);
    }
}
