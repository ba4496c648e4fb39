//! Target `calls_fmi2`: structure-aware sequences of FMI 2.0 calls (co-simulation and model
//! exchange) with their arguments, through the exports as an importer calls them. Whatever the
//! order and the arguments: every status is one the standard has and every non-OK one comes
//! with a message, no panic reaches the boundary, a read that says fmi2OK gives finite
//! numbers, a serialized state reads back, and at the end fmi2Reset works and the instance
//! initializes again.

use crate::abi::{callbacks2, check, Log};
use crate::args::*;
use arbitrary::Arbitrary;
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::description::{guid, LOG_CATEGORIES};
use rp_fmu::fmi2::exports::*;
use rp_fmu::fmi2::instance::Instance;
use rp_fmu::variables::{self, ModelKind};
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// One input: the instance to start with, then the calls.
#[derive(Arbitrary, Debug)]
pub struct Session {
    pub model: u8,
    pub model_exchange: bool,
    pub logging_on: bool,
    pub calls: Vec<Call>,
}

/// One FMI 2.0 call with its arguments.
#[derive(Arbitrary, Debug)]
pub enum Call {
    SetDebugLogging {
        on: bool,
        categories: Vec<Text>,
        pass: Pass,
    },
    SetupExperiment {
        tolerance: Option<Real>,
        start: Time,
        stop: Option<Real>,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal {
        vrs: Vec<Vr>,
        pass: Pass,
    },
    GetInteger {
        vrs: Vec<Vr>,
        pass: Pass,
    },
    GetBoolean {
        vrs: Vec<Vr>,
        pass: Pass,
    },
    GetString {
        vrs: Vec<Vr>,
        pass: Pass,
    },
    SetReal {
        values: Vec<(Vr, Real)>,
        pass: Pass,
    },
    SetInteger {
        values: Vec<(Vr, Int)>,
        pass: Pass,
    },
    SetBoolean {
        values: Vec<(Vr, i32)>,
        pass: Pass,
    },
    SetString {
        values: Vec<(Vr, Text)>,
        pass: Pass,
    },
    GetFmuState {
        into: StatePick,
    },
    SetFmuState {
        state: StatePick,
    },
    FreeFmuState {
        state: StatePick,
    },
    SerializedSize {
        state: StatePick,
        null_size: bool,
    },
    Serialize {
        state: StatePick,
        size: Size,
    },
    Deserialize {
        blob: Blob,
        into: StatePick,
    },
    DirectionalDerivative {
        unknowns: Vec<Vr>,
        knowns: Vec<(Vr, Real)>,
        pass: Pass,
    },
    SetRealInputDerivatives {
        values: Vec<(Vr, Int, Real)>,
        pass: Pass,
    },
    GetRealOutputDerivatives {
        values: Vec<(Vr, Int)>,
        pass: Pass,
    },
    DoStep {
        t: Time,
        h: Step,
        no_set_prior: bool,
    },
    CancelStep,
    GetStatus {
        kind: Int,
        null: bool,
    },
    GetRealStatus {
        kind: Int,
        null: bool,
    },
    GetIntegerStatus {
        kind: Int,
        null: bool,
    },
    GetBooleanStatus {
        kind: Int,
        null: bool,
    },
    GetStringStatus {
        kind: Int,
        null: bool,
    },
    EnterEventMode,
    NewDiscreteStates {
        null: bool,
    },
    EnterContinuousTimeMode,
    CompletedIntegratorStep {
        null_event: bool,
        null_terminate: bool,
    },
    SetTime {
        t: Time,
    },
    SetContinuousStates {
        x: Vec<Real>,
        nx_exact: bool,
        pass: Pass,
    },
    GetDerivatives {
        n: Count,
        pass: Pass,
    },
    GetEventIndicators {
        n: Count,
        pass: Pass,
    },
    GetContinuousStates {
        n: Count,
        pass: Pass,
    },
    GetNominals {
        n: Count,
        pass: Pass,
    },
    /// Frees the instance and makes a new one with these arguments (if it is refused, the
    /// session goes on with a fresh default instance).
    Instantiate(Instantiation),
}

/// An array length for the model-exchange calls: the number of states, or another.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum Count {
    States,
    Other(u8),
}

/// The arguments of fmi2Instantiate.
#[derive(Arbitrary, Debug)]
pub struct Instantiation {
    pub name: Text,
    pub fmu_type: Int,
    pub guid: Text,
    pub resources: Text,
    pub no_callbacks: bool,
    pub no_logger: bool,
    pub logging_on: bool,
}

fn model(k: u8) -> ModelKind {
    ModelKind::ALL[usize::from(k) % ModelKind::ALL.len()]
}

/// The instance under test and everything the session holds on it.
struct Run {
    kind: ModelKind,
    me: bool,
    c: fmi2Component,
    log: Box<Log>,
    vrs: Vec<u32>,
    names: Vec<String>,
    /// Every FMU state handed out (some freed since).
    held: Vec<usize>,
    /// Every state serialized.
    pool: Vec<Vec<u8>>,
    long_steps: usize,
}

fn instantiate(kind: ModelKind, me: bool, log: &Log, logging_on: bool) -> fmi2Component {
    let g = CString::new(guid(kind)).unwrap();
    let cb = callbacks2(log);
    // SAFETY: valid strings and callbacks; the log outlives the instance.
    let c = unsafe {
        fmi2Instantiate(
            c"fuzz".as_ptr(),
            if me {
                fmi2ModelExchange
            } else {
                fmi2CoSimulation
            },
            g.as_ptr(),
            c"file:///tmp/resources".as_ptr(),
            &cb,
            0,
            logging_on as fmi2Boolean,
        )
    };
    assert!(!c.is_null(), "fmi2Instantiate failed: {:?}", log.take());
    check(log, "fmi2Instantiate", 0, true, false);
    c
}

impl Run {
    fn check(&self, function: &str, status: fmi2Status) -> fmi2Status {
        check(&self.log, function, status, true, false);
        status
    }

    /// The FMU's time, read white-box: only to draw communication points near it.
    fn now(&self) -> f64 {
        // SAFETY: `c` is a live instance made by fmi2Instantiate.
        unsafe { &*(self.c as *const Instance) }
            .simulation()
            .map_or(f64::NAN, |s| s.t())
    }

    fn nx(&self) -> usize {
        variables::state_indices(self.kind).len()
    }

    fn count(&self, n: Count) -> usize {
        match n {
            Count::States => self.nx(),
            Count::Other(k) => usize::from(k),
        }
    }

    fn finite(&self, function: &str, status: fmi2Status, v: &[f64]) {
        if status == fmi2OK {
            assert!(
                v.iter().all(|x| x.is_finite()),
                "{function} returned fmi2OK with {v:?}"
            );
        }
    }

    fn vr_list(&self, vrs: &[Vr]) -> Vec<u32> {
        vrs.iter()
            .take(MAX_ARRAY)
            .map(|v| v.value(&self.vrs))
            .collect()
    }

    #[allow(clippy::too_many_lines)]
    fn call(&mut self, call: &Call) {
        let c = self.c;
        // SAFETY (the whole match): every array passed holds the length passed with it, or is
        // NULL, or comes with a length no memory holds (Pass); out-pointers are live locals.
        unsafe {
            match call {
                Call::SetDebugLogging {
                    on,
                    categories,
                    pass,
                } => {
                    let known: Vec<String> =
                        LOG_CATEGORIES.iter().map(|(n, _)| n.to_string()).collect();
                    let cats: Vec<Option<CString>> = categories
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|t| t.value(&known))
                        .collect();
                    let ptrs: Vec<*const i8> = cats.iter().map(ptr_of).collect();
                    let (p, n) = pass.of(&ptrs);
                    self.check(
                        "fmi2SetDebugLogging",
                        fmi2SetDebugLogging(c, *on as i32, n, p),
                    );
                }
                Call::SetupExperiment {
                    tolerance,
                    start,
                    stop,
                } => {
                    let st = fmi2SetupExperiment(
                        c,
                        tolerance.is_some() as i32,
                        tolerance.map_or(0.0, Real::value),
                        start.value(0.0),
                        stop.is_some() as i32,
                        stop.map_or(0.0, Real::value),
                    );
                    self.check("fmi2SetupExperiment", st);
                }
                Call::EnterInitializationMode => {
                    self.check(
                        "fmi2EnterInitializationMode",
                        fmi2EnterInitializationMode(c),
                    );
                }
                Call::ExitInitializationMode => {
                    self.check("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c));
                }
                Call::Terminate => {
                    self.check("fmi2Terminate", fmi2Terminate(c));
                }
                Call::Reset => {
                    let st = self.check("fmi2Reset", fmi2Reset(c));
                    assert_eq!(st, fmi2OK, "fmi2Reset is allowed in every state here");
                }
                Call::GetReal { vrs, pass } => {
                    let vrs = self.vr_list(vrs);
                    let mut v = vec![0.0; vrs.len()];
                    let (p, n) = pass.of(&vrs);
                    let st = self.check("fmi2GetReal", fmi2GetReal(c, p, n, v.as_mut_ptr()));
                    self.finite("fmi2GetReal", st, &v);
                }
                Call::GetInteger { vrs, pass } => {
                    let vrs = self.vr_list(vrs);
                    let mut v = vec![0; vrs.len()];
                    let (p, n) = pass.of_mut(&mut v);
                    self.check("fmi2GetInteger", fmi2GetInteger(c, vrs.as_ptr(), n, p));
                }
                Call::GetBoolean { vrs, pass } => {
                    let vrs = self.vr_list(vrs);
                    let mut v = vec![0; vrs.len()];
                    let (p, n) = pass.of(&vrs);
                    self.check("fmi2GetBoolean", fmi2GetBoolean(c, p, n, v.as_mut_ptr()));
                }
                Call::GetString { vrs, pass } => {
                    let vrs = self.vr_list(vrs);
                    let mut v = vec![null(); vrs.len()];
                    let (p, n) = pass.of_mut(&mut v);
                    self.check("fmi2GetString", fmi2GetString(c, vrs.as_ptr(), n, p));
                }
                Call::SetReal { values, pass } => {
                    let vrs: Vec<u32> = values
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(v, _)| v.value(&self.vrs))
                        .collect();
                    let x: Vec<f64> = values
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(_, r)| r.value())
                        .collect();
                    let (p, n) = pass.of(&x);
                    self.check("fmi2SetReal", fmi2SetReal(c, vrs.as_ptr(), n, p));
                }
                Call::SetInteger { values, pass } => {
                    let vrs: Vec<u32> = values
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(v, _)| v.value(&self.vrs))
                        .collect();
                    let x: Vec<i32> = values
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(_, r)| r.value())
                        .collect();
                    let (p, n) = pass.of(&vrs);
                    self.check("fmi2SetInteger", fmi2SetInteger(c, p, n, x.as_ptr()));
                }
                Call::SetBoolean { values, pass } => {
                    let vrs: Vec<u32> = values
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(v, _)| v.value(&self.vrs))
                        .collect();
                    let x: Vec<i32> = values.iter().take(MAX_ARRAY).map(|(_, b)| *b).collect();
                    let (p, n) = pass.of(&x);
                    self.check("fmi2SetBoolean", fmi2SetBoolean(c, vrs.as_ptr(), n, p));
                }
                Call::SetString { values, pass } => {
                    let vrs: Vec<u32> = values
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(v, _)| v.value(&self.vrs))
                        .collect();
                    let texts: Vec<Option<CString>> = values
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(_, t)| t.value(&self.names))
                        .collect();
                    let ptrs: Vec<*const i8> = texts.iter().map(ptr_of).collect();
                    let (p, n) = pass.of(&vrs);
                    self.check("fmi2SetString", fmi2SetString(c, p, n, ptrs.as_ptr()));
                }
                Call::GetFmuState { into } => {
                    let mut s = into.value(&self.held);
                    let st = self.check("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut s));
                    if st == fmi2OK {
                        assert!(!s.is_null());
                        self.held.push(s as usize);
                    }
                }
                Call::SetFmuState { state } => {
                    self.check(
                        "fmi2SetFMUstate",
                        fmi2SetFMUstate(c, state.value(&self.held)),
                    );
                }
                Call::FreeFmuState { state } => {
                    let mut s = state.value(&self.held);
                    let st = self.check("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut s));
                    if st == fmi2OK {
                        assert!(s.is_null(), "fmi2FreeFMUstate left the pointer set");
                    }
                }
                Call::SerializedSize { state, null_size } => {
                    let mut n = 0usize;
                    let p = if *null_size {
                        null_mut()
                    } else {
                        &mut n as *mut usize
                    };
                    let st = fmi2SerializedFMUstateSize(c, state.value(&self.held), p);
                    self.check("fmi2SerializedFMUstateSize", st);
                }
                Call::Serialize { state, size } => {
                    let s = state.value(&self.held);
                    let mut n = 0usize;
                    if fmi2SerializedFMUstateSize(c, s, &mut n) != fmi2OK {
                        self.log.take();
                    }
                    let len = match size {
                        Size::Asked => n,
                        Size::Less => n.saturating_sub(1),
                        Size::More => n + 1,
                        Size::Zero => 0,
                    };
                    let mut b = vec![0u8; len];
                    let st = fmi2SerializeFMUstate(c, s, b.as_mut_ptr().cast(), len);
                    if self.check("fmi2SerializeFMUstate", st) == fmi2OK {
                        self.pool.push(b);
                    }
                }
                Call::Deserialize { blob, into } => {
                    let b = blob.bytes(&self.pool);
                    let mut s = into.value(&self.held);
                    let st = fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), &mut s);
                    if self.check("fmi2DeSerializeFMUstate", st) == fmi2OK {
                        self.held.push(s as usize);
                    }
                }
                Call::DirectionalDerivative {
                    unknowns,
                    knowns,
                    pass,
                } => {
                    let u = self.vr_list(unknowns);
                    let k: Vec<u32> = knowns
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(v, _)| v.value(&self.vrs))
                        .collect();
                    let seed: Vec<f64> = knowns
                        .iter()
                        .take(MAX_ARRAY)
                        .map(|(_, r)| r.value())
                        .collect();
                    let mut out = vec![0.0; u.len()];
                    let (kp, kn) = pass.of(&k);
                    let st = fmi2GetDirectionalDerivative(
                        c,
                        u.as_ptr(),
                        u.len(),
                        kp,
                        kn,
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    self.check("fmi2GetDirectionalDerivative", st);
                    self.finite("fmi2GetDirectionalDerivative", st, &out);
                }
                Call::SetRealInputDerivatives { values, pass } => {
                    let v: Vec<_> = values.iter().take(MAX_ARRAY).collect();
                    let vrs: Vec<u32> = v.iter().map(|(r, _, _)| r.value(&self.vrs)).collect();
                    let orders: Vec<i32> = v.iter().map(|(_, o, _)| o.value()).collect();
                    let x: Vec<f64> = v.iter().map(|(_, _, x)| x.value()).collect();
                    let (p, n) = pass.of(&orders);
                    let st = fmi2SetRealInputDerivatives(c, vrs.as_ptr(), n, p, x.as_ptr());
                    self.check("fmi2SetRealInputDerivatives", st);
                }
                Call::GetRealOutputDerivatives { values, pass } => {
                    let v: Vec<_> = values.iter().take(MAX_ARRAY).collect();
                    let vrs: Vec<u32> = v.iter().map(|(r, _)| r.value(&self.vrs)).collect();
                    let orders: Vec<i32> = v.iter().map(|(_, o)| o.value()).collect();
                    let mut out = vec![0.0; vrs.len()];
                    let (p, n) = pass.of_mut(&mut out);
                    let st = fmi2GetRealOutputDerivatives(c, vrs.as_ptr(), n, orders.as_ptr(), p);
                    self.check("fmi2GetRealOutputDerivatives", st);
                    if st == fmi2OK {
                        self.finite("fmi2GetRealOutputDerivatives", st, &out);
                    }
                }
                Call::DoStep { t, h, no_set_prior } => {
                    let h = h.value();
                    if h.abs() > LONG_STEP || h.is_nan() {
                        if self.long_steps > 0 {
                            return;
                        }
                        self.long_steps += 1;
                    }
                    let t = t.value(self.now());
                    self.check("fmi2DoStep", fmi2DoStep(c, t, h, *no_set_prior as i32));
                }
                Call::CancelStep => {
                    self.check("fmi2CancelStep", fmi2CancelStep(c));
                }
                Call::GetStatus { kind, null } => {
                    let mut v = 0;
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut v as *mut i32
                    };
                    self.check("fmi2GetStatus", fmi2GetStatus(c, kind.value(), p));
                }
                Call::GetRealStatus { kind, null } => {
                    let mut v = 0.0;
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut v as *mut f64
                    };
                    let st = self.check("fmi2GetRealStatus", fmi2GetRealStatus(c, kind.value(), p));
                    self.finite("fmi2GetRealStatus", st, &[v]);
                }
                Call::GetIntegerStatus { kind, null } => {
                    let mut v = 0;
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut v as *mut i32
                    };
                    self.check(
                        "fmi2GetIntegerStatus",
                        fmi2GetIntegerStatus(c, kind.value(), p),
                    );
                }
                Call::GetBooleanStatus { kind, null } => {
                    let mut v = 0;
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut v as *mut i32
                    };
                    self.check(
                        "fmi2GetBooleanStatus",
                        fmi2GetBooleanStatus(c, kind.value(), p),
                    );
                }
                Call::GetStringStatus { kind, null: no } => {
                    let mut v = null();
                    let p = if *no { null_mut() } else { &mut v as *mut _ };
                    self.check(
                        "fmi2GetStringStatus",
                        fmi2GetStringStatus(c, kind.value(), p),
                    );
                }
                Call::EnterEventMode => {
                    self.check("fmi2EnterEventMode", fmi2EnterEventMode(c));
                }
                Call::NewDiscreteStates { null } => {
                    let mut info = fmi2EventInfo::default();
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut info as *mut _
                    };
                    let st = self.check("fmi2NewDiscreteStates", fmi2NewDiscreteStates(c, p));
                    if st == fmi2OK && info.nextEventTimeDefined != 0 {
                        assert!(info.nextEventTime.is_finite());
                    }
                }
                Call::EnterContinuousTimeMode => {
                    self.check(
                        "fmi2EnterContinuousTimeMode",
                        fmi2EnterContinuousTimeMode(c),
                    );
                }
                Call::CompletedIntegratorStep {
                    null_event,
                    null_terminate,
                } => {
                    let (mut e, mut t) = (0, 0);
                    let pe = if *null_event {
                        null_mut()
                    } else {
                        &mut e as *mut i32
                    };
                    let pt = if *null_terminate {
                        null_mut()
                    } else {
                        &mut t as *mut i32
                    };
                    let st = fmi2CompletedIntegratorStep(c, 1, pe, pt);
                    self.check("fmi2CompletedIntegratorStep", st);
                }
                Call::SetTime { t } => {
                    self.check("fmi2SetTime", fmi2SetTime(c, t.value(self.now())));
                }
                Call::SetContinuousStates { x, nx_exact, pass } => {
                    let mut x: Vec<f64> = x.iter().take(MAX_ARRAY).map(|r| r.value()).collect();
                    if *nx_exact {
                        x.resize(self.nx(), 0.0);
                    }
                    let (p, n) = pass.of(&x);
                    self.check("fmi2SetContinuousStates", fmi2SetContinuousStates(c, p, n));
                }
                Call::GetDerivatives { n, pass } => {
                    let mut v = vec![0.0; self.count(*n)];
                    let (p, n) = pass.of_mut(&mut v);
                    let st = self.check("fmi2GetDerivatives", fmi2GetDerivatives(c, p, n));
                    self.finite("fmi2GetDerivatives", st, &v);
                }
                Call::GetEventIndicators { n, pass } => {
                    // Count::States stands for the model's own number of indicators here.
                    let m = match n {
                        Count::States => variables::event_indicator_count(self.kind),
                        Count::Other(k) => usize::from(*k),
                    };
                    let mut v = vec![0.0; m];
                    let (p, n) = pass.of_mut(&mut v);
                    let st = self.check("fmi2GetEventIndicators", fmi2GetEventIndicators(c, p, n));
                    self.finite("fmi2GetEventIndicators", st, &v);
                }
                Call::GetContinuousStates { n, pass } => {
                    let mut v = vec![0.0; self.count(*n)];
                    let (p, n) = pass.of_mut(&mut v);
                    let st =
                        self.check("fmi2GetContinuousStates", fmi2GetContinuousStates(c, p, n));
                    self.finite("fmi2GetContinuousStates", st, &v);
                }
                Call::GetNominals { n, pass } => {
                    let mut v = vec![0.0; self.count(*n)];
                    let (p, n) = pass.of_mut(&mut v);
                    let st = fmi2GetNominalsOfContinuousStates(c, p, n);
                    if self.check("fmi2GetNominalsOfContinuousStates", st) == fmi2OK {
                        assert!(
                            v.iter().all(|x| x.is_finite() && *x > 0.0),
                            "nominals {v:?}"
                        );
                    }
                }
                Call::Instantiate(i) => self.reinstantiate(i),
            }
        }
    }

    /// fmi2Instantiate with the drawn arguments, in place of the current instance.
    fn reinstantiate(&mut self, i: &Instantiation) {
        // SAFETY: the current instance is live and freed once.
        unsafe { fmi2FreeInstance(self.c) };
        // Its debug message (logCalls), if logging was on.
        self.log.take();
        self.held.clear();
        let guids: Vec<String> = ModelKind::ALL.iter().map(|k| guid(*k)).collect();
        let (name, g, res) = (
            i.name.value(&["fuzz".to_string()]),
            i.guid.value(&guids),
            i.resources
                .value(&["file:///tmp/r".to_string(), "file:/tmp/%20r".to_string()]),
        );
        let mut cb = callbacks2(&self.log);
        if i.no_logger {
            cb.logger = None;
        }
        let fmu_type = i.fmu_type.value();
        // SAFETY: NULL or valid strings; NULL or a valid callback struct.
        let c = unsafe {
            fmi2Instantiate(
                ptr_of(&name),
                fmu_type,
                ptr_of(&g),
                ptr_of(&res),
                if i.no_callbacks { null() } else { &cb },
                0,
                i.logging_on as i32,
            )
        };
        let msgs = self.log.take();
        assert!(!msgs.iter().any(|m| crate::abi::caught_panic(&m.text)));
        if c.is_null() {
            // Refused: with a message whenever there was a logger to tell.
            assert!(
                i.no_callbacks || i.no_logger || !msgs.is_empty(),
                "fmi2Instantiate refused without a message"
            );
            self.c = instantiate(self.kind, self.me, &self.log, true);
        } else {
            let kind = guids
                .iter()
                .position(|x| Some(x.as_str()) == g.as_ref().and_then(|c| c.to_str().ok()));
            self.kind = ModelKind::ALL[kind.expect("accepted with a GUID of ours")];
            self.me = fmu_type == fmi2ModelExchange;
            self.c = c;
            self.vrs = vrs_of(self.kind);
        }
    }
}

/// Runs one session (see the module's documentation).
pub fn run(s: &Session) {
    let kind = model(s.model);
    let log = Box::<Log>::default();
    let c = instantiate(kind, s.model_exchange, &log, s.logging_on);
    let mut run = Run {
        kind,
        me: s.model_exchange,
        c,
        log,
        vrs: vrs_of(kind),
        names: variables::variables(kind).map(|v| v.name.clone()).collect(),
        held: Vec::new(),
        pool: Vec::new(),
        long_steps: 0,
    };
    for call in s.calls.iter().take(MAX_CALLS) {
        run.call(call);
    }
    // Whatever happened: reset works and the instance starts over.
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(run.check("fmi2Reset", fmi2Reset(run.c)), fmi2OK);
        assert_eq!(
            run.check(
                "fmi2SetupExperiment",
                fmi2SetupExperiment(run.c, 0, 0.0, 0.0, 0, 0.0)
            ),
            fmi2OK
        );
        assert_eq!(
            run.check(
                "fmi2EnterInitializationMode",
                fmi2EnterInitializationMode(run.c)
            ),
            fmi2OK
        );
        assert_eq!(
            run.check(
                "fmi2ExitInitializationMode",
                fmi2ExitInitializationMode(run.c)
            ),
            fmi2OK
        );
        fmi2FreeInstance(run.c);
    }
}

/// Runs the session that `data` encodes.
pub fn run_bytes(data: &[u8]) {
    let u = arbitrary::Unstructured::new(data);
    if let Ok(s) = Session::arbitrary_take_rest(u) {
        run(&s);
    }
}
