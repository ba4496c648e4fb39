//! Reliability and security of the C ABI under bad calls, bad values, faults and threads
//! (issue 7). Every call goes through the exported `extern "C"` functions of
//! `rp_fmu::fmi2::exports`, as an importer makes them; after each call the instance's state is
//! also read white-box and compared with the state the rules give. Run with `--nocapture` to
//! see the counts.
//!
//! | # | test | what it shows | count (when written) |
//! |---|---|---|---|
//! | 1 | `bad_call_matrix` | 40 functions x every reachable state (co-simulation: instantiated, initializationMode, stepComplete, stepFailed, terminated, error; model exchange: instantiated, initializationMode, eventMode, continuousTimeMode, terminated, error) x 292 argument cases (NULL arrays with n > 0, unknown, out-of-range and foreign value references, wrong types, NaN, infinite and huge values, absurd parameters, bad steps and communication points, truncated, flipped, random and resealed serialized states, foreign FMU states, bad status kinds), 3 models: the exact status, the state afterwards, a message for every non-OK status, then fmi2Reset and a fresh start work. Plus every function with a NULL instance, fmi2GetTypesPlatform and fmi2GetVersion, and fmi2Instantiate with bad GUIDs, fmuTypes, names, callbacks and malformed resource URIs | 10 447 cases (10 236 + 43 + 168) in 0.2 s |
//! | 2 | `random_call_sequences` | proptest, random calls with random arguments (garbage value references, NaN, inf, huge values, bad steps and points, FMU states, re-instantiation) against a model of the state machine: a status the rules allow, the predicted state (no illegal call accepted), a message for non-OK, no panic caught at the boundary, fmi2OK GetReal values finite | 2 000 sequences, ~400 000 calls, 3 s (`RP_FMU_SEQUENCES`, `PROPTEST_RNG_SEED` change them; 20 000 sequences / 4 million calls were run once) |
//! | 3 | `memory_workload`; `valgrind_workload` and F5's test via `tests/valgrind.sh` | instantiate/free cycles with steps, FMU state get/set/free, serialize/deserialize, refused and warned instantiation, error paths: 0 memcheck errors, 0 bytes definitely lost | 300 cycles always; 10 000 under valgrind (~40 s) |
//! | 4 | `eight_instances_on_two_threads_are_bit_identical_to_a_sequential_run` | 8 instances made on one thread, stepped on 2 others in lock step, give every Real variable bit-identical to a run one after another | 8 x 300 steps |
//! | 5 | `blow_ups_are_discards_...`, `a_step_beyond_the_step_budget_...`, `huge_steps_end_in_bounded_time` | parameter sets that blow the model up give fmi2Discard with fmi2LastSuccessfulTime and fmi2Terminated, never NaN with fmi2OK (also in model exchange); screw.K = 1e12 gives a Discard naming the step budget in bounded time, and a rollback recovers | 11 parameter sets; 2 models; 6 huge steps |
//! | 6 | `serialized_states_resume_bit_for_bit_in_a_fresh_process` | a state serialized mid-run (inputs, input derivatives, a retuned frequency in it) and resumed by a child process reproduces the uninterrupted run bit for bit | 3 models x CS and ME |
//! | 7 | `forged_serialized_states_are_refused_or_harmless` | every payload byte offset overwritten with NaN, inf or 0xff bytes and the checksum recomputed: refused with fmi2Error, or a state the FMU lives with | 14 640 forged states |
//! | F | `finding_*` (ignored) | the right behaviour where the FMU departs from the standard or from "never non-finite with fmi2OK"; they fail today | 7 |
//!
//! Findings (the tests above assert the present behaviour exactly and count F1 where it occurs):
//! - F1a: fmi2GetReal of der(motor.i_a), der(motor.i_b) is +-inf with fmi2OK when a voltage
//!   input is huge (1e308); fmi2GetDerivatives refuses the same values with fmi2Discard.
//! - F1b: positive parameters are only checked for finite > 0: screw.lead, arm.length or
//!   arm.thickness = 5e-324 is accepted, then fmi2GetReal gives NaN outputs (and inf/NaN
//!   arm.f[i]) with fmi2OK in initializationMode (fmi2ExitInitializationMode then Discards).
//! - F1c: fmi2DeSerializeFMUstate checks the frame and that every number is finite, not that
//!   the state's outputs are: a resealed state (e.g. initializationMode with a denormal
//!   screw.lead relabelled stepComplete, or a state component of -1e308) is accepted and
//!   fmi2GetReal then gives NaN/inf with fmi2OK.
//! - F2: fmi2SetRealInputDerivatives is refused in instantiated; FMI 2.0 §4.2.4 allows it.
//! - F3: fmi2GetRealOutputDerivatives is refused in terminated and error; §4.2.4 allows them.
//! - F4: in continuousTimeMode fmi2SetInteger/Boolean/String with nvr = 0 return fmi2OK;
//!   §3.2.3 does not allow these calls there (minor).
//! - F5: an FMU state the importer did not free outlives fmi2FreeInstance (valgrind: 2 672
//!   bytes definitely lost per state); §2.1.5 says fmi2FreeInstance frees all memory the
//!   FMU's functions allocated (minor; importers are told to free states).

mod common;
#[path = "reliability/harness.rs"]
mod harness;
#[path = "reliability/matrix.rs"]
mod matrix;
#[path = "reliability/sequences.rs"]
mod sequences;

use common::{callbacks, Fmu, Log};
use fmi_sys::fmi2::*;
use harness::*;
use rp_fmu::fmi2::description::guid;
use rp_fmu::fmi2::exports::*;
use rp_fmu::fmi2::instance::State;
use rp_fmu::variables::{self, ModelKind};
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
    // NUL-terminated, borrowed by the cases (not leaked: the asan stage's LeakSanitizer would
    // report them).
    let long_uri_c = format!("{long_uri}\0").into_bytes();
    let long_name_c = format!("{long_name}\0").into_bytes();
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
                ("URI not UTF-8 (warned)", not_utf8, Made::Warned),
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
            a.resources = Some(&long_uri_c);
            cases.push(a);
            let mut a = base("instance name of 100 000 characters", Made::Instance);
            a.name = Some(&long_name_c);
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
        "random sequences: {} sequences, {} calls ({} fmi2OK, {} not; {} successful steps, \
         {} state events); calls per state {:?}; {:.2} s",
        counts.sequences,
        counts.calls,
        counts.ok,
        counts.not_ok,
        counts.steps,
        counts.state_events,
        counts.by_state,
        start.elapsed().as_secs_f64()
    );
    assert!(counts.calls >= 100_000, "only {} calls", counts.calls);
    // The friction and stops switch on the way (their mode is saved, restored, serialized).
    assert!(
        counts.state_events > 100,
        "{} state events",
        counts.state_events
    );
}

// -- 3. Memory: the workload that tests/valgrind.sh runs under memcheck -------------------------

/// One cycle: instantiate, run, save and restore states, serialize, take the error paths, free.
fn workload_cycle(i: usize) {
    let kind = ModelKind::ALL[i % ModelKind::ALL.len()];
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
        // Friction and stops on: the steps cross a breakaway and a contact (the mode, the
        // located crossings and the event iteration under memcheck too). The stop is 1 um
        // ahead: the 30 Hz start moves the slider 2.4 um in the 2.2 ms the steps cover.
        let switched = i % 5 == 3 && has_motor(kind) && !poison;
        if switched {
            for (name, v) in [
                ("slider.F_s", 0.5),
                ("slider.F_c", 0.3),
                ("slider.x_max", 1e-6),
            ] {
                assert_eq!(fmu.set(name, v), fmi2OK);
            }
            let stops = fmu.vr("slider.stops");
            assert_eq!(fmi2SetBoolean(c, &stops, 1, &fmi2True), fmi2OK);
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
            if switched {
                let nz = variables::event_indicator_count(kind);
                let mut z = vec![0.0; nz];
                assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), nz), fmi2OK);
                assert_eq!(fmi2EnterEventMode(c), fmi2OK);
                let mut info = fmi2EventInfo::default();
                assert_eq!(fmi2NewDiscreteStates(c, &mut info), fmi2OK);
                assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
            }
        } else {
            assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 1), fmi2OK);
            assert_eq!(fmi2DoStep(c, 1e-4, 1e-4, 1), fmi2OK);
            if switched {
                assert_eq!(fmi2DoStep(c, 2e-4, 2e-3, 1), fmi2OK);
                assert!(fmu.get("slider.F_stop") < 0.0, "pressed into the stop");
            }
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

// -- 4. Threads -------------------------------------------------------------------------------

/// An instance that moves between threads (used by one thread at a time, as FMI allows).
struct Owned(Fmu);
// SAFETY: the instance has no thread affinity and no shared mutable state; each `Owned` is used
// by one thread at a time.
unsafe impl Send for Owned {}

const THREAD_STEPS: usize = 300;

/// Instance number `i` of the thread test: a model and a parameter set of its own.
fn thread_instance(i: usize) -> Fmu {
    let kind = ModelKind::ALL[i % ModelKind::ALL.len()];
    let fmu = Fmu::new(kind);
    if has_motor(kind) {
        assert_eq!(fmu.set("supply.f", 30.0 + 2.0 * i as f64), fmi2OK);
    } else {
        assert_eq!(fmu.set("base.v0", 0.05 * (i + 1) as f64), fmi2OK);
    }
    fmu.init();
    fmu
}

/// Step `k` of instance `fmu`; the bits of every Real variable afterwards.
fn thread_step(fmu: &Fmu, k: usize) -> Vec<u64> {
    if fmu.kind == ModelKind::FlexibleArm {
        let a = (k as f64 * 0.1).sin();
        assert_eq!(fmu.set("base.a", a), fmi2OK);
    }
    assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), fmi2OK);
    let vrs = reals(fmu.kind);
    let mut v = vec![0.0; vrs.len()];
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
        fmi2OK
    );
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn eight_instances_on_two_threads_are_bit_identical_to_a_sequential_run() {
    let sequential: Vec<Vec<Vec<u64>>> = (0..8)
        .map(|i| {
            let fmu = thread_instance(i);
            (0..THREAD_STEPS).map(|k| thread_step(&fmu, k)).collect()
        })
        .collect();
    // Made on this thread, stepped on two others, interleaved step by step.
    let mut all: Vec<Option<Owned>> = (0..8).map(|i| Some(Owned(thread_instance(i)))).collect();
    let barrier = std::sync::Barrier::new(2);
    let mut concurrent: Vec<Vec<Vec<u64>>> = vec![Vec::new(); 8];
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..2)
            .map(|t| {
                let mine: Vec<(usize, Owned)> = (0..8)
                    .filter(|i| i % 2 == t)
                    .map(|i| (i, all[i].take().unwrap()))
                    .collect();
                let barrier = &barrier;
                scope.spawn(move || {
                    let mut rows: Vec<(usize, Vec<Vec<u64>>)> =
                        mine.iter().map(|(i, _)| (*i, Vec::new())).collect();
                    for k in 0..THREAD_STEPS {
                        barrier.wait();
                        for ((_, fmu), (_, r)) in mine.iter().zip(rows.iter_mut()) {
                            r.push(thread_step(&fmu.0, k));
                        }
                    }
                    rows
                })
            })
            .collect();
        for h in handles {
            for (i, rows) in h.join().unwrap() {
                concurrent[i] = rows;
            }
        }
    });
    for i in 0..8 {
        assert_eq!(
            sequential[i], concurrent[i],
            "instance {i} differs between the sequential and the concurrent run"
        );
    }
}

// -- 5. Numerical faults ----------------------------------------------------------------------

/// Reads every output; each must be OK and finite.
fn assert_outputs_finite(fmu: &Fmu, what: &str) {
    assert_outputs_finite_but(fmu, what, &[]);
}

/// The arm's outputs that are second order in its state (arm.F_axial = q'.H q' + ...,
/// arm.I_yy = -|H q|^2, arm.I_xa = q.H q / 2, arm.I_aa = q.(I - G) q): a state near 1e300
/// squares past the largest double.
const SECOND_ORDER: [&str; 4] = ["arm.F_axial", "arm.I_yy", "arm.I_xa", "arm.I_aa"];

/// Reads every output but `overflow` at once (each must be OK and finite), and each of
/// `overflow` alone: finite, or refused with a discard (never served non-finite).
fn assert_outputs_finite_but(fmu: &Fmu, what: &str, overflow: &[&str]) {
    let skip: Vec<u32> = overflow
        .iter()
        .filter_map(|n| variables::variables(fmu.kind).find(|v| v.name == *n))
        .map(|v| v.vr)
        .collect();
    let vrs: Vec<u32> = outputs(fmu.kind)
        .into_iter()
        .filter(|vr| !skip.contains(vr))
        .collect();
    let mut v = vec![f64::NAN; vrs.len()];
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
        fmi2OK,
        "{what}"
    );
    assert!(v.iter().all(|x| x.is_finite()), "{what}: {v:?}");
    for vr in skip {
        let mut x = f64::NAN;
        let st = unsafe { fmi2GetReal(fmu.c, &vr, 1, &mut x) };
        assert!(
            (st == fmi2OK && x.is_finite()) || st == fmi2Discard,
            "{what}: vr {vr} gave {st}, {x}"
        );
    }
}

#[test]
fn blow_ups_are_discards_with_the_last_successful_time_never_nan() {
    // Parameter sets that make the model blow up; `true` where the state itself becomes
    // non-finite (then the FMU asks to terminate).
    let sets: [(ModelKind, &str, f64, bool); 11] = [
        (ModelKind::RpDrive, "supply.k_U", 1e300, false),
        (ModelKind::RpDrive, "supply.f", 1e300, false),
        (ModelKind::RpDrive, "motor.psi_f", 1e300, false),
        (ModelKind::RpDrive, "motor.R", 1e300, false),
        (ModelKind::RpDrive, "slider.m", 1e-300, false),
        (ModelKind::FlexibleArm, "arm.rho", 1e-300, true),
        (ModelKind::FlexibleArm, "base.v0", 1e300, false),
        (ModelKind::RpSystem, "supply.k_U", 1e300, false),
        (ModelKind::RpSystem, "arm.rho", 1e-300, true),
        (ModelKind::RpSystem, "arm.E", 1e300, false),
        (ModelKind::RpSystem, "motor.psi_f", 1e300, false),
    ];
    let h = 1e-3;
    for (kind, name, value, non_finite) in sets {
        let what = format!("{kind:?} {name} = {value:e}");
        // A base velocity of 1e300 gives modal velocities near 1e300. A density of 1e-300
        // makes w_3^2 overflow in the modal equation itself (that is the blow-up), and the
        // tip's acceleration is phi(L).q'' of it.
        let overflow: &[&str] = if name == "base.v0" {
            &SECOND_ORDER
        } else if name == "arm.rho" {
            &["arm.a_tip"]
        } else {
            &[]
        };
        let fmu = Fmu::new(kind);
        assert_eq!(fmu.set(name, value), fmi2OK, "{what}");
        fmu.init();
        let mut k = 0;
        let status = loop {
            let s = fmu.step(k as f64 * h, h);
            if s != fmi2OK || k == 100 {
                break s;
            }
            assert_outputs_finite_but(&fmu, &what, overflow);
            k += 1;
        };
        assert_eq!(status, fmi2Discard, "{what}: no discard in 100 steps");
        let msgs = fmu.log.take();
        assert!(
            msgs.iter()
                .any(|m| m.status == fmi2Discard && m.text.contains("the last successful time is")),
            "{what}: {msgs:?}"
        );
        let (mut t, mut term) = (f64::NAN, -1);
        unsafe {
            assert_eq!(
                fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut t),
                fmi2OK
            );
            assert_eq!(
                fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut term),
                fmi2OK
            );
        }
        let t0 = k as f64 * h;
        assert!(
            (t0..t0 + h).contains(&t),
            "{what}: last successful time {t}"
        );
        assert_eq!(sim_time(&fmu), t, "{what}");
        assert_eq!(
            term == fmi2True,
            non_finite,
            "{what}: terminate flag {term}"
        );
        // The outputs are those of the last good point, never NaN.
        assert_outputs_finite_but(&fmu, &what, overflow);
        assert_eq!(
            fmu.step(t, h),
            fmi2Error,
            "{what}: no step after a failed one"
        );
        fmu.log.take();
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
        // Model exchange with the same parameters: derivatives are finite or refused.
        let me = Fmu::new_me(kind);
        assert_eq!(me.set(name, value), fmi2OK);
        me.init();
        unsafe { fmi2EnterContinuousTimeMode(me.c) };
        let n = nx(kind);
        let mut dx = vec![0.0; n];
        let st = unsafe { fmi2GetDerivatives(me.c, dx.as_mut_ptr(), n) };
        assert!(
            st == fmi2Discard || (st == fmi2OK && dx.iter().all(|v| v.is_finite())),
            "{what}: ME derivatives {} {dx:?}",
            status_name(st)
        );
    }
}

#[test]
fn a_step_beyond_the_step_budget_is_a_discard_that_says_so() {
    for kind in [ModelKind::RpDrive, ModelKind::RpSystem] {
        let fmu = Fmu::new(kind);
        // An absurdly stiff screw: the drive-train mode is ~1e8 rad/s, far beyond what the
        // explicit integrator's step budget covers in 10 ms.
        assert_eq!(fmu.set("screw.K", 1e12), fmi2OK);
        fmu.init();
        let saved = get_state(&fmu);
        let start = Instant::now();
        assert_eq!(fmu.step(0.0, 0.01), fmi2Discard);
        let took = start.elapsed();
        assert!(took.as_secs_f64() < 10.0, "{kind:?}: {took:?}");
        let msgs = fmu.log.take();
        assert!(
            msgs.iter()
                .any(|m| m.status == fmi2Discard && m.text.contains("step budget")),
            "{kind:?}: {msgs:?}"
        );
        let (mut t, mut term) = (f64::NAN, -1);
        unsafe {
            assert_eq!(
                fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut t),
                fmi2OK
            );
            assert_eq!(
                fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut term),
                fmi2OK
            );
        }
        assert!(t > 0.0 && t < 0.01, "{kind:?}: {t}");
        assert_eq!(term, fmi2False, "a budget is no reason to terminate");
        assert_outputs_finite(&fmu, "after the budget");
        // The master rolls back and takes a step the budget covers.
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, fmi2OK);
        assert_eq!(state_of(&fmu), State::StepComplete);
        assert_eq!(fmu.step(0.0, 1e-4), fmi2OK);
        assert_outputs_finite(&fmu, "after the rollback");
        free_state(&fmu, saved);
    }
}

#[test]
fn huge_steps_end_in_bounded_time() {
    for kind in ModelKind::ALL {
        for h in [1e3, 1e300] {
            let fmu = Fmu::new(kind);
            fmu.init();
            let start = Instant::now();
            let s = fmu.step(0.0, h);
            assert!(start.elapsed().as_secs_f64() < 10.0);
            assert!(s == fmi2OK || s == fmi2Discard, "{kind:?} h = {h}: {s}");
            if s == fmi2Discard {
                fmu.expect_log("step budget");
            }
            assert_outputs_finite(&fmu, "after a huge step");
        }
    }
}

// -- 6. Loss of nothing: a serialized state resumes bit for bit in a fresh process -------------

const RESUME_ENV: &str = "RP_FMU_RELIABILITY_RESUME_DIR";
const RESUME_TOTAL: usize = 300;
const RESUME_AT: usize = 140;

/// Configuration `kind`/`me` of the resume test: a fresh instance at step 0.
fn resume_instance(kind: ModelKind, me: bool) -> Fmu {
    let fmu = if me {
        Fmu::new_me(kind)
    } else {
        Fmu::new(kind)
    };
    if has_motor(kind) {
        assert_eq!(fmu.set("supply.f", 45.0), fmi2OK);
    }
    fmu.init();
    if me {
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, fmi2OK);
    }
    fmu
}

/// Step `k` of the configuration, from whatever state the instance holds; the bits of the
/// outputs (and, in model exchange, the states) afterwards. Everything the step needs is read
/// from the instance, so a resumed instance computes what the uninterrupted one does.
fn resume_step(fmu: &Fmu, me: bool, k: usize) -> Vec<u64> {
    let kind = fmu.kind;
    // Inputs and, in co-simulation, input derivatives and a tunable change: all must survive.
    let input = input_vr(kind);
    if k.is_multiple_of(50) {
        let u = 0.3 * (k as f64 / 50.0);
        assert_eq!(unsafe { fmi2SetReal(fmu.c, &input, 1, &u) }, fmi2OK);
        if !me {
            let d = -0.1 * k as f64;
            assert_eq!(
                unsafe { fmi2SetRealInputDerivatives(fmu.c, &input, 1, &1, &d) },
                fmi2OK
            );
        }
    }
    let mut row: Vec<u64> = Vec::new();
    if me {
        // One explicit RK4 step of 1e-5 s through the model-exchange interface.
        let n = nx(kind);
        let h = 1e-5;
        // FMI 2.0 model exchange has no call that reads the time (the importer owns it, and
        // the description declares no `time`): the restored instance's own.
        let t = sim_time(fmu);
        let mut x = vec![0.0; n];
        unsafe { assert_eq!(fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), n), fmi2OK) };
        let f = |t: f64, x: &[f64]| -> Vec<f64> {
            let mut dx = vec![0.0; n];
            unsafe {
                assert_eq!(fmi2SetTime(fmu.c, t), fmi2OK);
                assert_eq!(fmi2SetContinuousStates(fmu.c, x.as_ptr(), n), fmi2OK);
                assert_eq!(fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), n), fmi2OK);
            }
            dx
        };
        let k1 = f(t, &x);
        let x2: Vec<f64> = x.iter().zip(&k1).map(|(a, b)| a + 0.5 * h * b).collect();
        let k2 = f(t + 0.5 * h, &x2);
        let x3: Vec<f64> = x.iter().zip(&k2).map(|(a, b)| a + 0.5 * h * b).collect();
        let k3 = f(t + 0.5 * h, &x3);
        let x4: Vec<f64> = x.iter().zip(&k3).map(|(a, b)| a + h * b).collect();
        let k4 = f(t + h, &x4);
        let xn: Vec<f64> = (0..n)
            .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect();
        unsafe {
            assert_eq!(fmi2SetTime(fmu.c, t + h), fmi2OK);
            assert_eq!(fmi2SetContinuousStates(fmu.c, xn.as_ptr(), n), fmi2OK);
            let (mut e, mut term) = (0, 0);
            assert_eq!(
                fmi2CompletedIntegratorStep(fmu.c, 1, &mut e, &mut term),
                fmi2OK
            );
        }
        row.extend(xn.iter().map(|v| v.to_bits()));
    } else {
        if k == 200 && has_motor(kind) {
            assert_eq!(fmu.set("supply.f", 50.0), fmi2OK);
        }
        let t = fmu.time();
        assert_eq!(fmu.step(t, 1e-3), fmi2OK, "{:?}", fmu.log.take());
    }
    let vrs = outputs(kind);
    let mut v = vec![0.0; vrs.len()];
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
        fmi2OK
    );
    row.extend(v.iter().map(|x| x.to_bits()));
    row
}

fn resume_name(kind: ModelKind, me: bool) -> String {
    format!("{}-{}", kind.identifier(), if me { "me" } else { "cs" })
}

fn rows_text(rows: &[Vec<u64>]) -> String {
    rows.iter()
        .map(|r| {
            r.iter()
                .map(|b| b.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn serialized_states_resume_bit_for_bit_in_a_fresh_process() {
    let configs: Vec<(ModelKind, bool)> = ModelKind::ALL
        .into_iter()
        .flat_map(|k| [(k, false), (k, true)])
        .collect();
    if let Ok(dir) = std::env::var(RESUME_ENV) {
        // The child: a fresh process, fresh instances, only the bytes on disk.
        for (kind, me) in configs {
            let path = std::path::Path::new(&dir).join(resume_name(kind, me));
            let bytes = std::fs::read(path.with_extension("state")).unwrap();
            let fmu = if me {
                Fmu::new_me(kind)
            } else {
                Fmu::new(kind)
            };
            let (st, s) = deserialize(&fmu, &bytes);
            assert_eq!(st, fmi2OK, "{:?}", fmu.log.take());
            assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, fmi2OK);
            free_state(&fmu, s);
            let rows: Vec<Vec<u64>> = (RESUME_AT..RESUME_TOTAL)
                .map(|k| resume_step(&fmu, me, k))
                .collect();
            std::fs::write(path.with_extension("out"), rows_text(&rows)).unwrap();
        }
        return;
    }
    let dir = std::env::temp_dir().join(format!("rp-fmu-reliability-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut expected = Vec::new();
    for &(kind, me) in &configs {
        // The uninterrupted run, on an instance whose state is never taken.
        let plain = resume_instance(kind, me);
        let rows: Vec<Vec<u64>> = (0..RESUME_TOTAL)
            .map(|k| resume_step(&plain, me, k))
            .collect();
        expected.push(rows_text(&rows[RESUME_AT..]));
        // The interrupted one: run to the save point, serialize, write.
        let fmu = resume_instance(kind, me);
        for k in 0..RESUME_AT {
            resume_step(&fmu, me, k);
        }
        let s = get_state(&fmu);
        let bytes = serialize(&fmu, s);
        free_state(&fmu, s);
        let path = dir.join(resume_name(kind, me));
        std::fs::write(path.with_extension("state"), &bytes).unwrap();
    }
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "serialized_states_resume_bit_for_bit_in_a_fresh_process",
            "--test-threads",
            "1",
        ])
        .env(RESUME_ENV, &dir)
        .status()
        .unwrap();
    assert!(status.success(), "the child process failed");
    for (&(kind, me), want) in configs.iter().zip(&expected) {
        let path = dir.join(resume_name(kind, me)).with_extension("out");
        let got = std::fs::read_to_string(path).unwrap();
        assert!(
            got == *want,
            "{kind:?} {}: the resumed run differs from the uninterrupted one",
            if me { "ME" } else { "CS" }
        );
    }
    let _ = std::fs::remove_dir_all(dir);
}

// -- Forged serialized states ------------------------------------------------------------------

#[test]
fn forged_serialized_states_are_refused_or_harmless() {
    // Every byte offset of the payload overwritten with a NaN, an infinity or all-ones bytes,
    // the checksum recomputed so the frame is valid: the decoder is the last line of defence.
    let start = Instant::now();
    let (mut tried, mut accepted, mut f1c) = (0, 0, 0);
    for kind in ModelKind::ALL {
        for me in [false, true] {
            let src = reach(
                kind,
                me,
                if me {
                    State::EventMode
                } else {
                    State::StepComplete
                },
            );
            let s = get_state(&src);
            let bytes = serialize(&src, s);
            free_state(&src, s);
            let target = reach(kind, me, State::Instantiated);
            let p = payload_offset(&bytes);
            let end = bytes.len() - 8;
            for off in p..end {
                for pattern in [
                    f64::NAN.to_le_bytes(),
                    f64::INFINITY.to_le_bytes(),
                    [0xff; 8],
                ] {
                    let mut b = bytes.clone();
                    let n = 8.min(end - off);
                    b[off..off + n].copy_from_slice(&pattern[..n]);
                    if b == bytes {
                        continue;
                    }
                    tried += 1;
                    let (st, fs) = deserialize(&target, &reseal(b));
                    let msgs = target.log.take();
                    assert_no_internal_error(&msgs, &|| format!("forged at {off}"));
                    if st != fmi2OK {
                        assert_eq!(st, fmi2Error);
                        assert!(fs.is_null());
                        assert!(logged(&msgs, fmi2Error, "fmi2DeSerializeFMUstate"));
                        assert_eq!(unsafe { fmi2Reset(target.c) }, fmi2OK);
                        continue;
                    }
                    // Accepted: a state the FMU must live with; its outputs are finite (the
                    // decoder refuses any other, finding F1c of the first run).
                    accepted += 1;
                    assert_eq!(unsafe { fmi2SetFMUstate(target.c, fs) }, fmi2OK);
                    free_state(&target, fs);
                    let vrs = outputs(kind);
                    let mut v = vec![0.0; vrs.len()];
                    let g =
                        unsafe { fmi2GetReal(target.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
                    // Outputs that overflow are refused with fmi2Discard, never given with fmi2OK.
                    assert!(g == fmi2OK || g == fmi2Discard, "{}", status_name(g));
                    if g == fmi2OK {
                        assert!(v.iter().all(|x| x.is_finite()), "fmi2OK with {v:?}");
                    } else {
                        f1c += 1;
                        assert_eq!(unsafe { fmi2Reset(target.c) }, fmi2OK);
                        continue;
                    }
                    if !me {
                        let t = sim_time(&target);
                        let s = unsafe { fmi2DoStep(target.c, t, 1e-3, 1) };
                        assert!(
                            [fmi2OK, fmi2Discard, fmi2Error].contains(&s),
                            "{kind:?} forged at {off}: DoStep {s}"
                        );
                    }
                    let msgs = target.log.take();
                    assert_no_internal_error(&msgs, &|| format!("forged at {off}"));
                    assert_eq!(unsafe { fmi2Reset(target.c) }, fmi2OK);
                }
            }
        }
    }
    println!(
        "forged states: {tried} tried, {accepted} accepted, {f1c} of them with outputs that \
         overflow (refused with fmi2Discard when read); {:.2} s",
        start.elapsed().as_secs_f64()
    );
}

// -- Findings ---------------------------------------------------------------------------------
// Where the first run of this suite found the FMU departing from the standard (or from the
// suite's finiteness rule); each is fixed and its test now runs with the rest (F5, a leak, only
// shows under valgrind: tests/valgrind.sh runs it). The suite above asserts the implementation's
// behaviour exactly and counts
// these cases where they occur.

#[test]
fn finding_f1a_get_real_of_a_derivative_is_never_non_finite_with_ok() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.set_int("supply.mode", 4), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set("supply.u_a", 1e308), fmi2OK);
    let vr = fmu.vr("der(motor.i_a)");
    let mut v = 0.0;
    let s = unsafe { fmi2GetReal(fmu.c, &vr, 1, &mut v) };
    // fmi2GetDerivatives refuses the same value with fmi2Discard.
    assert!(
        s != fmi2OK || v.is_finite(),
        "fmi2GetReal(der(motor.i_a)) = {v} with fmi2OK"
    );
}

#[test]
fn finding_f1b_extreme_parameters_never_give_non_finite_values_with_ok() {
    for (kind, name, probe) in [
        (ModelKind::RpDrive, "screw.lead", "motor.theta"),
        (ModelKind::FlexibleArm, "arm.length", "arm.w_tip"),
        (ModelKind::FlexibleArm, "arm.thickness", "arm.f[2]"),
    ] {
        let fmu = Fmu::new(kind);
        if fmu.set(name, 5e-324) != fmi2OK {
            // Refused at the set, with the reason: the fix.
            fmu.expect_log(name);
            continue;
        }
        enter_init(&fmu);
        let vr = fmu.vr(probe);
        let mut v = 0.0;
        let s = unsafe { fmi2GetReal(fmu.c, &vr, 1, &mut v) };
        assert!(
            s != fmi2OK || v.is_finite(),
            "{kind:?}: {name} = 5e-324 accepted, then {probe} = {v} with fmi2OK"
        );
    }
}

#[test]
fn finding_f1c_a_serialized_state_with_non_finite_outputs_is_refused() {
    // A state saved with a finite but absurd input (u_a = 1e308, external supply) whose state
    // derivatives overflow round-trips like any other (it is what the instance had), and what
    // overflows is refused when read: fmi2Discard, never a non-finite value with fmi2OK.
    let fmu = Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.set_int("supply.mode", 4), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set("supply.u_a", 1e308), fmi2OK);
    let s = get_state(&fmu);
    let bytes = serialize(&fmu, s);
    free_state(&fmu, s);
    let other = Fmu::new(ModelKind::RpDrive);
    let (st, restored) = deserialize(&other, &bytes);
    assert_eq!(st, fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, fmi2OK);
    free_state(&other, restored);
    let vr = other.vr("der(motor.i_a)");
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(other.c, &vr, 1, &mut v) }, fmi2Discard);
    other.expect_log("is not finite");
    assert_eq!(other.step(0.0, 1e-3), fmi2Discard);
}

#[test]
fn finding_f2_set_real_input_derivatives_is_allowed_in_instantiated() {
    let fmu = Fmu::new(ModelKind::RpDrive);
    let vr = fmu.vr("slider.F_arm");
    let s = unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &1, &1.0) };
    assert_eq!(s, fmi2OK, "{:?}", fmu.log.take());
}

#[test]
fn finding_f3_get_real_output_derivatives_is_allowed_in_terminated_and_error() {
    for state in [State::Terminated, State::Error] {
        let fmu = reach(ModelKind::RpDrive, false, state);
        let vr = fmu.vr("motor.speed");
        let mut d = 0.0;
        let s = unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr, 1, &1, &mut d) };
        assert_eq!(s, fmi2OK, "in {state}: {:?}", fmu.log.take());
    }
}

#[test]
fn finding_f4_set_integer_is_refused_in_continuous_time_mode() {
    let fmu = reach(ModelKind::RpDrive, true, State::ContinuousTimeMode);
    let s = unsafe { fmi2SetInteger(fmu.c, null(), 0, null()) };
    assert_eq!(
        s, fmi2Error,
        "fmi2SetInteger with nvr = 0 in continuousTimeMode"
    );
}

/// FMI 2.0 §2.1.5: fmi2FreeInstance "frees all the allocated memory ... allocated by the
/// functions of the FMU interface", so FMU states the importer never freed go with their
/// instance. Only memcheck sees a leak: tests/valgrind.sh runs this under valgrind (part of
/// `bash tests/run_all.sh`) and fails on any byte definitely lost.
#[test]
#[ignore = "finding F5: run under valgrind by tests/valgrind.sh"]
fn finding_f5_free_instance_leaves_no_fmu_state_behind() {
    for kind in ModelKind::ALL {
        let fmu = Fmu::new(kind);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, fmi2OK);
        let mut t: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut t) }, fmi2OK);
        assert!(!s.is_null() && !t.is_null() && s != t);
        drop(fmu);
    }
    println!("F5: instance freed with a state held");
}
