//! Target `calls_fmi3`: structure-aware sequences of FMI 3.0 calls (co-simulation with or
//! without Event Mode, early return and the intermediate-update callback, and model exchange)
//! with their arguments, through the exports as an importer calls them. The callback itself
//! calls back into the instance as the fuzzer says (FMI 3.0 allows re-entry there). Whatever
//! the order and the arguments: every status is one the standard has, every non-OK one is
//! logged when logging is on and nothing is logged when it is off, no panic reaches the
//! boundary, nothing is written past nValues, a read that says fmi3OK gives finite numbers,
//! fmi3DoStep's out-arguments keep the rules (no early return unless allowed, no event unless
//! Event Mode is used), and at the end fmi3Reset works and the instance initializes again.

use crate::abi::{check, record3, Log};
use crate::args::*;
use arbitrary::Arbitrary;
use fmi_sys::fmi3::*;
use rp_fmu::fmi3::arrays::by_vr3;
use rp_fmu::fmi3::description::{token, LOG_CATEGORIES};
use rp_fmu::fmi3::exports::*;
use rp_fmu::fmi3::instance::Instance;
use rp_fmu::variables::{self, ModelKind};
use std::cell::{Cell, RefCell};
use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};

/// One input: the instance to start with, then the calls.
#[derive(Arbitrary, Debug)]
pub struct Session {
    pub model: u8,
    pub instance: Kind,
    pub logging_on: bool,
    /// What the intermediate-update callback does, call by call (then nothing).
    pub inside: Vec<Inside>,
    pub calls: Vec<Call>,
}

/// The interface type and its options.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum Kind {
    ModelExchange,
    CoSimulation {
        event_mode_used: bool,
        early_return_allowed: bool,
        intermediate: bool,
    },
}

/// What the intermediate-update callback does on one call.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum Inside {
    Nothing,
    /// Asks for an early return at this time.
    ReturnEarly(Time),
    /// Calls back into the instance.
    Get(Vr),
    Set(Vr, Real),
    DoStep(Step),
    GetFmuState,
    Terminate,
}

/// The value types the models do not use (each answers an error for any reference).
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum Other {
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    UInt32,
    UInt64,
    Boolean,
    String,
    Binary,
    Clock,
}

/// The number of values passed with value references: what they serialize to, or off by k.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum NValues {
    Exact,
    Off(i8),
}

/// One FMI 3.0 call with its arguments.
#[derive(Arbitrary, Debug)]
pub enum Call {
    SetDebugLogging {
        on: bool,
        categories: Vec<Text>,
        pass: Pass,
    },
    EnterInitializationMode {
        tolerance: Option<Real>,
        start: Time,
        stop: Option<Real>,
    },
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    GetFloat64 {
        vrs: Vec<Vr>,
        n: NValues,
        pass: Pass,
    },
    SetFloat64 {
        vrs: Vec<Vr>,
        values: Vec<Real>,
        n: NValues,
        pass: Pass,
    },
    GetInt32 {
        vrs: Vec<Vr>,
        n: NValues,
    },
    SetInt32 {
        vrs: Vec<Vr>,
        values: Vec<Int>,
        n: NValues,
    },
    GetInt64 {
        vrs: Vec<Vr>,
        n: NValues,
    },
    SetInt64 {
        vrs: Vec<Vr>,
        values: Vec<i64>,
        n: NValues,
    },
    GetOther {
        ty: Other,
        vrs: Vec<Vr>,
        n: u8,
    },
    SetOther {
        ty: Other,
        vrs: Vec<Vr>,
        n: u8,
    },
    Undeclared(u8),
    UpdateDiscreteStates {
        nulls: u8,
    },
    NumberOfDependencies {
        vr: Vr,
        null: bool,
    },
    Dependencies {
        vr: Vr,
        n: NValues,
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
    Directional {
        unknowns: Vec<Vr>,
        knowns: Vec<Vr>,
        seed: Vec<Real>,
        n_seed: NValues,
        n_sensitivity: NValues,
    },
    Adjoint {
        unknowns: Vec<Vr>,
        knowns: Vec<Vr>,
        seed: Vec<Real>,
        n_seed: NValues,
        n_sensitivity: NValues,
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
        exact: bool,
        pass: Pass,
    },
    GetDerivatives {
        n: NValues,
        pass: Pass,
    },
    GetEventIndicators {
        n: u8,
        pass: Pass,
    },
    GetContinuousStates {
        n: NValues,
        pass: Pass,
    },
    GetNominals {
        n: NValues,
        pass: Pass,
    },
    NumberOfEventIndicators {
        null: bool,
    },
    NumberOfContinuousStates {
        null: bool,
    },
    EnterStepMode,
    OutputDerivatives {
        vrs: Vec<(Vr, Int)>,
        n: NValues,
    },
    DoStep {
        t: Time,
        h: Step,
        no_set_prior: bool,
        nulls: u8,
    },
    /// Frees the instance and makes a new one with these arguments.
    Instantiate(Instantiation),
}

/// The arguments of the instantiation functions.
#[derive(Arbitrary, Debug)]
pub struct Instantiation {
    pub name: Text,
    pub token: Text,
    pub kind: Kind,
    pub scheduled: bool,
    pub logging_on: bool,
    pub required: Vec<Vr>,
    pub no_logger: bool,
}

fn model(k: u8) -> ModelKind {
    ModelKind::ALL[usize::from(k) % ModelKind::ALL.len()]
}

/// The instance environment: the log first (the log callback reads it as a [`Log`]), then
/// what the intermediate-update callback needs.
#[repr(C)]
#[derive(Default)]
pub struct Env {
    pub log: Log,
    inst: Cell<fmi3Instance>,
    kind: Cell<Option<ModelKind>>,
    inside: RefCell<Vec<Inside>>,
    now: Cell<f64>,
    calls: Cell<usize>,
}

/// The most intermediate updates one session answers with an action (the rest do nothing).
const MAX_INSIDE: usize = 64;

unsafe extern "C" fn intermediate_update(
    env: *mut c_void,
    time: fmi3Float64,
    _set_requested: fmi3Boolean,
    _get_allowed: fmi3Boolean,
    _finished: fmi3Boolean,
    can_return_early: fmi3Boolean,
    early_requested: *mut fmi3Boolean,
    early_time: *mut fmi3Float64,
) {
    // SAFETY: env is the session's Env, which outlives the instance.
    let env = unsafe { &*(env as *const Env) };
    assert!(time.is_finite(), "intermediate update at t = {time}");
    let n = env.calls.get();
    env.calls.set(n + 1);
    let action = {
        let mut inside = env.inside.borrow_mut();
        if n < MAX_INSIDE && !inside.is_empty() {
            inside.remove(0)
        } else {
            Inside::Nothing
        }
    };
    let c = env.inst.get();
    let vrs = env.kind.get().map(vrs_of).unwrap_or_default();
    // SAFETY: the instance is live (it is calling us); out-pointers are locals or the FMU's.
    unsafe {
        match action {
            Inside::Nothing => {}
            Inside::ReturnEarly(t) => {
                if can_return_early != 0 {
                    *early_requested = fmi3True;
                    *early_time = t.value(time);
                }
            }
            Inside::Get(vr) if !vrs.is_empty() => {
                let (vr, mut v) = (vr.value(&vrs), [0.0; 8]);
                let st = fmi3GetFloat64(c, &vr, 1, v.as_mut_ptr(), 1);
                assert!((0..=3).contains(&st));
            }
            Inside::Set(vr, x) if !vrs.is_empty() => {
                let vr = vr.value(&vrs);
                let st = fmi3SetFloat64(c, &vr, 1, &x.value(), 1);
                assert!((0..=3).contains(&st));
            }
            Inside::DoStep(h) => {
                let (mut a, mut b, mut e, mut l) = (0, 0, 0, 0.0);
                let st = fmi3DoStep(c, time, h.value(), 1, &mut a, &mut b, &mut e, &mut l);
                assert_eq!(
                    st, fmi3Error,
                    "fmi3DoStep from inside fmi3DoStep must be refused"
                );
            }
            Inside::GetFmuState => {
                let mut s = null_mut();
                let st = fmi3GetFMUState(c, &mut s);
                assert_eq!(st, fmi3Error, "no FMU state in Intermediate Update Mode");
            }
            Inside::Terminate => {
                let st = fmi3Terminate(c);
                assert_eq!(
                    st, fmi3Error,
                    "no fmi3Terminate in Intermediate Update Mode"
                );
            }
            Inside::Get(_) | Inside::Set(..) => {}
        }
    }
}

/// The instance under test and everything the session holds on it.
struct Run {
    kind: ModelKind,
    inst_kind: Kind,
    logging_on: bool,
    /// No fmi3SetDebugLogging has changed what is logged since the instantiation.
    log_known: bool,
    c: fmi3Instance,
    env: Box<Env>,
    vrs: Vec<u32>,
    held: Vec<usize>,
    pool: Vec<Vec<u8>>,
    long_steps: usize,
}

/// Creates an instance; NULL if refused.
///
/// # Safety
/// `env` outlives the instance.
// The instantiation functions' own arguments, drawn one by one.
#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    kind: ModelKind,
    k: Kind,
    env: &Env,
    logging_on: bool,
    name: *const i8,
    tok: *const i8,
    required: &[u32],
    logger: bool,
) -> fmi3Instance {
    let e = env as *const Env as *mut c_void;
    let log: fmi3LogMessageCallback = if logger { Some(record3) } else { None };
    env.kind.set(Some(kind));
    // SAFETY: the caller's contract; NULL or valid strings.
    unsafe {
        match k {
            Kind::ModelExchange => {
                fmi3InstantiateModelExchange(name, tok, null(), 0, logging_on as u8, e, log)
            }
            Kind::CoSimulation {
                event_mode_used,
                early_return_allowed,
                intermediate,
            } => fmi3InstantiateCoSimulation(
                name,
                tok,
                c"/tmp/resources/".as_ptr(),
                0,
                logging_on as u8,
                event_mode_used as u8,
                early_return_allowed as u8,
                if required.is_empty() {
                    null()
                } else {
                    required.as_ptr()
                },
                required.len(),
                e,
                log,
                if intermediate {
                    Some(intermediate_update)
                } else {
                    None
                },
            ),
        }
    }
}

fn fresh(kind: ModelKind, k: Kind, env: &Env, logging_on: bool) -> fmi3Instance {
    let tok = CString::new(token(kind)).unwrap();
    // SAFETY: the env is boxed by the caller and outlives the instance.
    let c = unsafe {
        instantiate(
            kind,
            k,
            env,
            logging_on,
            c"fuzz".as_ptr(),
            tok.as_ptr(),
            &[],
            true,
        )
    };
    assert!(!c.is_null(), "instantiation failed: {:?}", env.log.take());
    env.inst.set(c);
    check(&env.log, "fmi3Instantiate", 0, logging_on, !logging_on);
    c
}

impl Run {
    fn check(&self, function: &str, status: fmi3Status) -> fmi3Status {
        let (on, known) = (self.logging_on, self.log_known);
        check(&self.env.log, function, status, on && known, !on && known);
        status
    }

    fn now(&self) -> f64 {
        // SAFETY: `c` is a live instance made by fmi3Instantiate*.
        unsafe { &*(self.c as *const Instance) }
            .simulation()
            .map_or(f64::NAN, |s| s.t())
    }

    fn nx(&self) -> usize {
        variables::state_indices(self.kind).len()
    }

    fn vr_list(&self, vrs: &[Vr]) -> Vec<u32> {
        vrs.iter()
            .take(MAX_ARRAY)
            .map(|v| v.value(&self.vrs))
            .collect()
    }

    /// The number of values `vrs` serialize to (unknown references count one).
    fn serialized(&self, vrs: &[u32]) -> usize {
        vrs.iter()
            .map(|vr| by_vr3(self.kind, *vr).map_or(1, |v| v.elements.len()))
            .sum()
    }

    fn n_values(&self, vrs: &[u32], n: NValues) -> usize {
        let exact = self.serialized(vrs);
        match n {
            NValues::Exact => exact,
            NValues::Off(k) => exact
                .saturating_add_signed(isize::from(k))
                .min(4 * MAX_ARRAY * 8),
        }
    }

    fn states(&self, n: NValues) -> usize {
        match n {
            NValues::Exact => self.nx(),
            NValues::Off(k) => self.nx().saturating_add_signed(isize::from(k)),
        }
    }

    fn finite(&self, function: &str, status: fmi3Status, v: &[f64]) {
        if status == fmi3OK {
            assert!(
                v.iter().all(|x| x.is_finite()),
                "{function} returned fmi3OK with {v:?}"
            );
        }
    }

    #[allow(clippy::too_many_lines)]
    fn call(&mut self, call: &Call) {
        let c = self.c;
        // SAFETY (the whole match): every array passed holds the length passed with it, or is
        // NULL, or comes with a length no memory holds (Pass); value buffers hold nValues
        // elements; out-pointers are live locals.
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
                    if self.check(
                        "fmi3SetDebugLogging",
                        fmi3SetDebugLogging(c, *on as u8, n, p),
                    ) == fmi3OK
                    {
                        self.log_known = false;
                    }
                }
                Call::EnterInitializationMode {
                    tolerance,
                    start,
                    stop,
                } => {
                    let st = fmi3EnterInitializationMode(
                        c,
                        tolerance.is_some() as u8,
                        tolerance.map_or(0.0, Real::value),
                        start.value(0.0),
                        stop.is_some() as u8,
                        stop.map_or(0.0, Real::value),
                    );
                    self.check("fmi3EnterInitializationMode", st);
                }
                Call::ExitInitializationMode => {
                    self.check("fmi3ExitInitializationMode", fmi3ExitInitializationMode(c));
                }
                Call::EnterEventMode => {
                    self.check("fmi3EnterEventMode", fmi3EnterEventMode(c));
                }
                Call::Terminate => {
                    self.check("fmi3Terminate", fmi3Terminate(c));
                }
                Call::Reset => {
                    self.check("fmi3Reset", fmi3Reset(c));
                }
                Call::GetFloat64 { vrs, n, pass } => {
                    let vrs = self.vr_list(vrs);
                    let mut v = vec![0.0; self.n_values(&vrs, *n)];
                    let (p, nv) = pass.of_mut(&mut v);
                    let st = self.check(
                        "fmi3GetFloat64",
                        fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), p, nv),
                    );
                    self.finite("fmi3GetFloat64", st, &v);
                }
                Call::SetFloat64 {
                    vrs,
                    values,
                    n,
                    pass,
                } => {
                    let vrs = self.vr_list(vrs);
                    let mut x: Vec<f64> = values
                        .iter()
                        .take(4 * MAX_ARRAY)
                        .map(|r| r.value())
                        .collect();
                    x.resize(self.n_values(&vrs, *n), 0.5);
                    let (p, nv) = pass.of(&x);
                    self.check(
                        "fmi3SetFloat64",
                        fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), p, nv),
                    );
                }
                Call::GetInt32 { vrs, n } => {
                    let vrs = self.vr_list(vrs);
                    let mut v = vec![0; self.n_values(&vrs, *n)];
                    self.check(
                        "fmi3GetInt32",
                        fmi3GetInt32(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()),
                    );
                }
                Call::SetInt32 { vrs, values, n } => {
                    let vrs = self.vr_list(vrs);
                    let mut x: Vec<i32> = values
                        .iter()
                        .take(4 * MAX_ARRAY)
                        .map(|v| v.value())
                        .collect();
                    x.resize(self.n_values(&vrs, *n), 1);
                    self.check(
                        "fmi3SetInt32",
                        fmi3SetInt32(c, vrs.as_ptr(), vrs.len(), x.as_ptr(), x.len()),
                    );
                }
                Call::GetInt64 { vrs, n } => {
                    let vrs = self.vr_list(vrs);
                    let mut v = vec![0; self.n_values(&vrs, *n)];
                    self.check(
                        "fmi3GetInt64",
                        fmi3GetInt64(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()),
                    );
                }
                Call::SetInt64 { vrs, values, n } => {
                    let vrs = self.vr_list(vrs);
                    let mut x: Vec<i64> = values.iter().take(4 * MAX_ARRAY).copied().collect();
                    x.resize(self.n_values(&vrs, *n), 1);
                    self.check(
                        "fmi3SetInt64",
                        fmi3SetInt64(c, vrs.as_ptr(), vrs.len(), x.as_ptr(), x.len()),
                    );
                }
                Call::GetOther { ty, vrs, n } => {
                    self.other(*ty, &self.vr_list(vrs), usize::from(*n), true)
                }
                Call::SetOther { ty, vrs, n } => {
                    self.other(*ty, &self.vr_list(vrs), usize::from(*n), false)
                }
                Call::Undeclared(k) => {
                    let st = match k % 5 {
                        0 => fmi3EvaluateDiscreteStates(c),
                        1 => fmi3EnterConfigurationMode(c),
                        2 => fmi3ExitConfigurationMode(c),
                        3 => fmi3ActivateModelPartition(c, 0, 0.0),
                        _ => {
                            let mut v = 0.0;
                            fmi3GetShiftDecimal(c, null(), 0, &mut v)
                        }
                    };
                    assert_eq!(self.check("undeclared", st), fmi3Error);
                }
                Call::UpdateDiscreteStates { nulls } => {
                    let mut f = [0u8; 5];
                    let mut t = 0.0;
                    let p = |i: usize, f: &mut [u8; 5]| -> *mut u8 {
                        if nulls & (1 << i) != 0 {
                            null_mut()
                        } else {
                            &mut f[i]
                        }
                    };
                    let st = fmi3UpdateDiscreteStates(
                        c,
                        p(0, &mut f),
                        p(1, &mut f),
                        p(2, &mut f),
                        p(3, &mut f),
                        p(4, &mut f),
                        if nulls & 32 != 0 { null_mut() } else { &mut t },
                    );
                    if self.check("fmi3UpdateDiscreteStates", st) == fmi3OK && f[4] != 0 {
                        assert!(t.is_finite());
                    }
                }
                Call::NumberOfDependencies { vr, null } => {
                    let mut n = 0usize;
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut n as *mut usize
                    };
                    let st = fmi3GetNumberOfVariableDependencies(c, vr.value(&self.vrs), p);
                    self.check("fmi3GetNumberOfVariableDependencies", st);
                }
                Call::Dependencies { vr, n } => {
                    let vr = vr.value(&self.vrs);
                    let mut exact = 0usize;
                    if fmi3GetNumberOfVariableDependencies(c, vr, &mut exact) != fmi3OK {
                        exact = 0;
                        self.env.log.take();
                    }
                    let n = match n {
                        NValues::Exact => exact,
                        NValues::Off(k) => exact.saturating_add_signed(isize::from(*k)),
                    };
                    let (mut a, mut b, mut d, mut k) =
                        (vec![0usize; n], vec![0u32; n], vec![0usize; n], vec![0; n]);
                    let st = fmi3GetVariableDependencies(
                        c,
                        vr,
                        a.as_mut_ptr(),
                        b.as_mut_ptr(),
                        d.as_mut_ptr(),
                        k.as_mut_ptr(),
                        n,
                    );
                    self.check("fmi3GetVariableDependencies", st);
                }
                Call::GetFmuState { into } => {
                    let mut s = into.value(&self.held);
                    if self.check("fmi3GetFMUState", fmi3GetFMUState(c, &mut s)) == fmi3OK {
                        assert!(!s.is_null());
                        self.held.push(s as usize);
                    }
                }
                Call::SetFmuState { state } => {
                    self.check(
                        "fmi3SetFMUState",
                        fmi3SetFMUState(c, state.value(&self.held)),
                    );
                }
                Call::FreeFmuState { state } => {
                    let mut s = state.value(&self.held);
                    if self.check("fmi3FreeFMUState", fmi3FreeFMUState(c, &mut s)) == fmi3OK {
                        assert!(s.is_null(), "fmi3FreeFMUState left the pointer set");
                    }
                }
                Call::SerializedSize { state, null_size } => {
                    let mut n = 0usize;
                    let p = if *null_size {
                        null_mut()
                    } else {
                        &mut n as *mut usize
                    };
                    self.check(
                        "fmi3SerializedFMUStateSize",
                        fmi3SerializedFMUStateSize(c, state.value(&self.held), p),
                    );
                }
                Call::Serialize { state, size } => {
                    let s = state.value(&self.held);
                    let mut n = 0usize;
                    if fmi3SerializedFMUStateSize(c, s, &mut n) != fmi3OK {
                        self.env.log.take();
                    }
                    let len = match size {
                        Size::Asked => n,
                        Size::Less => n.saturating_sub(1),
                        Size::More => n + 1,
                        Size::Zero => 0,
                    };
                    let mut b = vec![0u8; len];
                    if self.check(
                        "fmi3SerializeFMUState",
                        fmi3SerializeFMUState(c, s, b.as_mut_ptr(), len),
                    ) == fmi3OK
                    {
                        self.pool.push(b);
                    }
                }
                Call::Deserialize { blob, into } => {
                    let b = blob.bytes(&self.pool);
                    let mut s = into.value(&self.held);
                    if self.check(
                        "fmi3DeserializeFMUState",
                        fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut s),
                    ) == fmi3OK
                    {
                        self.held.push(s as usize);
                    }
                }
                Call::Directional {
                    unknowns,
                    knowns,
                    seed,
                    n_seed,
                    n_sensitivity,
                }
                | Call::Adjoint {
                    unknowns,
                    knowns,
                    seed,
                    n_seed,
                    n_sensitivity,
                } => {
                    let adjoint = matches!(call, Call::Adjoint { .. });
                    let (u, k) = (self.vr_list(unknowns), self.vr_list(knowns));
                    let (seed_of, sens_of) = if adjoint { (&u, &k) } else { (&k, &u) };
                    let mut s: Vec<f64> =
                        seed.iter().take(4 * MAX_ARRAY).map(|r| r.value()).collect();
                    s.resize(self.n_values(seed_of, *n_seed), 1.0);
                    let mut out = vec![0.0; self.n_values(sens_of, *n_sensitivity)];
                    let f = if adjoint {
                        fmi3GetAdjointDerivative
                    } else {
                        fmi3GetDirectionalDerivative
                    };
                    let st = f(
                        c,
                        u.as_ptr(),
                        u.len(),
                        k.as_ptr(),
                        k.len(),
                        s.as_ptr(),
                        s.len(),
                        out.as_mut_ptr(),
                        out.len(),
                    );
                    self.check(
                        if adjoint {
                            "fmi3GetAdjointDerivative"
                        } else {
                            "fmi3GetDirectionalDerivative"
                        },
                        st,
                    );
                    self.finite("fmi3Get*Derivative", st, &out);
                }
                Call::EnterContinuousTimeMode => {
                    self.check(
                        "fmi3EnterContinuousTimeMode",
                        fmi3EnterContinuousTimeMode(c),
                    );
                }
                Call::CompletedIntegratorStep {
                    null_event,
                    null_terminate,
                } => {
                    let (mut e, mut t) = (0u8, 0u8);
                    let pe = if *null_event {
                        null_mut()
                    } else {
                        &mut e as *mut u8
                    };
                    let pt = if *null_terminate {
                        null_mut()
                    } else {
                        &mut t as *mut u8
                    };
                    self.check(
                        "fmi3CompletedIntegratorStep",
                        fmi3CompletedIntegratorStep(c, 1, pe, pt),
                    );
                }
                Call::SetTime { t } => {
                    self.check("fmi3SetTime", fmi3SetTime(c, t.value(self.now())));
                }
                Call::SetContinuousStates { x, exact, pass } => {
                    let mut x: Vec<f64> = x.iter().take(MAX_ARRAY).map(|r| r.value()).collect();
                    if *exact {
                        x.resize(self.nx(), 0.0);
                    }
                    let (p, n) = pass.of(&x);
                    self.check("fmi3SetContinuousStates", fmi3SetContinuousStates(c, p, n));
                }
                Call::GetDerivatives { n, pass } => {
                    let mut v = vec![0.0; self.states(*n)];
                    let (p, n) = pass.of_mut(&mut v);
                    let st = self.check(
                        "fmi3GetContinuousStateDerivatives",
                        fmi3GetContinuousStateDerivatives(c, p, n),
                    );
                    self.finite("fmi3GetContinuousStateDerivatives", st, &v);
                }
                Call::GetEventIndicators { n, pass } => {
                    // The high bit asks for the model's own number of indicators.
                    let nz = variables::event_indicator_count(self.kind);
                    let m = if *n & 0x80 != 0 { nz } else { usize::from(*n) };
                    let mut v = vec![0.0; m];
                    let (p, n) = pass.of_mut(&mut v);
                    let st = self.check("fmi3GetEventIndicators", fmi3GetEventIndicators(c, p, n));
                    self.finite("fmi3GetEventIndicators", st, &v);
                }
                Call::GetContinuousStates { n, pass } => {
                    let mut v = vec![0.0; self.states(*n)];
                    let (p, n) = pass.of_mut(&mut v);
                    let st =
                        self.check("fmi3GetContinuousStates", fmi3GetContinuousStates(c, p, n));
                    self.finite("fmi3GetContinuousStates", st, &v);
                }
                Call::GetNominals { n, pass } => {
                    let mut v = vec![0.0; self.states(*n)];
                    let (p, n) = pass.of_mut(&mut v);
                    if self.check(
                        "fmi3GetNominalsOfContinuousStates",
                        fmi3GetNominalsOfContinuousStates(c, p, n),
                    ) == fmi3OK
                    {
                        assert!(
                            v.iter().all(|x| x.is_finite() && *x > 0.0),
                            "nominals {v:?}"
                        );
                    }
                }
                Call::NumberOfEventIndicators { null } => {
                    let mut n = 7usize;
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut n as *mut usize
                    };
                    if self.check(
                        "fmi3GetNumberOfEventIndicators",
                        fmi3GetNumberOfEventIndicators(c, p),
                    ) == fmi3OK
                    {
                        assert_eq!(n, variables::event_indicator_count(self.kind));
                    }
                }
                Call::NumberOfContinuousStates { null } => {
                    let mut n = 0usize;
                    let p = if *null {
                        null_mut()
                    } else {
                        &mut n as *mut usize
                    };
                    if self.check(
                        "fmi3GetNumberOfContinuousStates",
                        fmi3GetNumberOfContinuousStates(c, p),
                    ) == fmi3OK
                    {
                        assert_eq!(n, self.nx());
                    }
                }
                Call::EnterStepMode => {
                    self.check("fmi3EnterStepMode", fmi3EnterStepMode(c));
                }
                Call::OutputDerivatives { vrs, n } => {
                    let v: Vec<_> = vrs.iter().take(MAX_ARRAY).collect();
                    let refs: Vec<u32> = v.iter().map(|(r, _)| r.value(&self.vrs)).collect();
                    let orders: Vec<i32> = v.iter().map(|(_, o)| o.value()).collect();
                    let mut out = vec![0.0; self.n_values(&refs, *n)];
                    let st = fmi3GetOutputDerivatives(
                        c,
                        refs.as_ptr(),
                        refs.len(),
                        orders.as_ptr(),
                        out.as_mut_ptr(),
                        out.len(),
                    );
                    self.check("fmi3GetOutputDerivatives", st);
                    self.finite("fmi3GetOutputDerivatives", st, &out);
                }
                Call::DoStep {
                    t,
                    h,
                    no_set_prior,
                    nulls,
                } => {
                    let h = h.value();
                    if h.abs() > LONG_STEP || h.is_nan() {
                        if self.long_steps > 0 {
                            return;
                        }
                        self.long_steps += 1;
                    }
                    let t = t.value(self.now());
                    let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, f64::NAN);
                    let p = |i: u8, v: &mut u8| -> *mut u8 {
                        if nulls & (1 << i) != 0 {
                            null_mut()
                        } else {
                            v
                        }
                    };
                    let pl = if nulls & 8 != 0 {
                        null_mut()
                    } else {
                        &mut last as *mut f64
                    };
                    let st = fmi3DoStep(
                        c,
                        t,
                        h,
                        *no_set_prior as u8,
                        p(0, &mut e),
                        p(1, &mut term),
                        p(2, &mut early),
                        pl,
                    );
                    if self.check("fmi3DoStep", st) == fmi3OK {
                        self.step_rules(e, early, last);
                    }
                }
                Call::Instantiate(i) => self.reinstantiate(i),
            }
        }
    }

    /// fmi3DoStep's out-arguments after fmi3OK.
    fn step_rules(&self, event: u8, early: u8, last: f64) {
        let Kind::CoSimulation {
            event_mode_used,
            early_return_allowed,
            ..
        } = self.inst_kind
        else {
            return;
        };
        assert!(last.is_finite(), "lastSuccessfulTime {last}");
        assert!(
            early == 0 || early_return_allowed,
            "earlyReturn without earlyReturnAllowed"
        );
        assert!(
            event == 0 || event_mode_used,
            "eventHandlingNeeded without eventModeUsed"
        );
    }

    /// A get or set of a type the models do not use: an error for any reference, never a
    /// write, whatever nValues says.
    fn other(&self, ty: Other, vrs: &[u32], n: usize, get: bool) {
        let c = self.c;
        let (p, nv) = (vrs.as_ptr(), vrs.len());
        let mut buf = vec![0u64; n.max(1)];
        let mut sizes = vec![0usize; n.max(1)];
        let b = buf.as_mut_ptr();
        // SAFETY: the buffers hold n elements of at most 8 bytes.
        let st = unsafe {
            match (ty, get) {
                (Other::Float32, true) => fmi3GetFloat32(c, p, nv, b.cast(), n),
                (Other::Float32, false) => fmi3SetFloat32(c, p, nv, b.cast(), n),
                (Other::Int8, true) => fmi3GetInt8(c, p, nv, b.cast(), n),
                (Other::Int8, false) => fmi3SetInt8(c, p, nv, b.cast(), n),
                (Other::UInt8, true) => fmi3GetUInt8(c, p, nv, b.cast(), n),
                (Other::UInt8, false) => fmi3SetUInt8(c, p, nv, b.cast(), n),
                (Other::Int16, true) => fmi3GetInt16(c, p, nv, b.cast(), n),
                (Other::Int16, false) => fmi3SetInt16(c, p, nv, b.cast(), n),
                (Other::UInt16, true) => fmi3GetUInt16(c, p, nv, b.cast(), n),
                (Other::UInt16, false) => fmi3SetUInt16(c, p, nv, b.cast(), n),
                (Other::UInt32, true) => fmi3GetUInt32(c, p, nv, b.cast(), n),
                (Other::UInt32, false) => fmi3SetUInt32(c, p, nv, b.cast(), n),
                (Other::UInt64, true) => fmi3GetUInt64(c, p, nv, b.cast(), n),
                (Other::UInt64, false) => fmi3SetUInt64(c, p, nv, b.cast(), n),
                (Other::Boolean, true) => fmi3GetBoolean(c, p, nv, b.cast(), n),
                (Other::Boolean, false) => fmi3SetBoolean(c, p, nv, b.cast(), n),
                // String and Binary values are pointers: NULL ones (never read: no variable).
                (Other::String, true) => fmi3GetString(c, p, nv, vec![null(); n].as_mut_ptr(), n),
                (Other::String, false) => fmi3SetString(c, p, nv, vec![null(); n].as_ptr(), n),
                (Other::Binary, true) => fmi3GetBinary(
                    c,
                    p,
                    nv,
                    sizes.as_mut_ptr(),
                    vec![null(); n].as_mut_ptr(),
                    n,
                ),
                (Other::Binary, false) => {
                    fmi3SetBinary(c, p, nv, sizes.as_ptr(), vec![null(); n].as_ptr(), n)
                }
                (Other::Clock, true) => fmi3GetClock(c, p, nv, b.cast()),
                (Other::Clock, false) => fmi3SetClock(c, p, nv, b.cast()),
            }
        };
        self.check("fmi3Get/Set<other type>", st);
        if !vrs.is_empty() || matches!(ty, Other::Clock) {
            assert_eq!(st, fmi3Error, "{ty:?} has no variables");
        }
        assert!(buf.iter().all(|v| *v == 0), "a refused get wrote values");
    }

    /// An instantiation with the drawn arguments, in place of the current instance.
    fn reinstantiate(&mut self, i: &Instantiation) {
        // SAFETY: the current instance is live and freed once.
        unsafe { fmi3FreeInstance(self.c) };
        // Its debug message (logCalls), if logging was on.
        self.env.log.take();
        self.held.clear();
        let tokens: Vec<String> = ModelKind::ALL.iter().map(|k| token(*k)).collect();
        let (name, tok) = (i.name.value(&["fuzz".to_string()]), i.token.value(&tokens));
        let required = self.vr_list(&i.required);
        let kind = tok
            .as_ref()
            .and_then(|t| tokens.iter().position(|x| x.as_bytes() == t.as_bytes()))
            .map(|k| ModelKind::ALL[k]);
        let c = if i.scheduled {
            // SAFETY: NULL or valid strings.
            let c = unsafe {
                fmi3InstantiateScheduledExecution(
                    ptr_of(&name),
                    ptr_of(&tok),
                    null(),
                    0,
                    i.logging_on as u8,
                    &*self.env as *const Env as *mut c_void,
                    if i.no_logger { None } else { Some(record3) },
                    None,
                    None,
                    None,
                )
            };
            assert!(c.is_null(), "no Scheduled Execution");
            c
        } else {
            // SAFETY: the env is boxed and outlives the instance.
            unsafe {
                instantiate(
                    kind.unwrap_or(self.kind),
                    i.kind,
                    &self.env,
                    i.logging_on,
                    ptr_of(&name),
                    ptr_of(&tok),
                    &required,
                    !i.no_logger,
                )
            }
        };
        let msgs = self.env.log.take();
        assert!(!msgs.iter().any(|m| crate::abi::caught_panic(&m.text)));
        if !i.logging_on || i.no_logger {
            assert!(msgs.is_empty(), "logged with logging off: {msgs:?}");
        }
        if c.is_null() {
            assert!(
                !i.logging_on || i.no_logger || !msgs.is_empty(),
                "refused without a message"
            );
            self.c = fresh(self.kind, self.inst_kind, &self.env, self.logging_on);
            self.log_known = true;
        } else {
            self.kind = kind.expect("accepted with a token of ours");
            self.inst_kind = i.kind;
            self.logging_on = i.logging_on && !i.no_logger;
            self.log_known = true;
            self.c = c;
            self.env.inst.set(c);
            self.vrs = vrs_of(self.kind);
        }
    }
}

/// Runs one session (see the module's documentation).
pub fn run(s: &Session) {
    let kind = model(s.model);
    let env = Box::<Env>::default();
    *env.inside.borrow_mut() = s.inside.iter().take(MAX_INSIDE).copied().collect();
    let c = fresh(kind, s.instance, &env, s.logging_on);
    let mut run = Run {
        kind,
        inst_kind: s.instance,
        logging_on: s.logging_on,
        log_known: true,
        c,
        env,
        vrs: vrs_of(kind),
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
        assert_eq!(
            run.check("fmi3Reset", fmi3Reset(run.c)),
            fmi3OK,
            "fmi3Reset failed"
        );
        let st = fmi3EnterInitializationMode(run.c, 0, 0.0, 0.0, 0, 0.0);
        assert_eq!(run.check("fmi3EnterInitializationMode", st), fmi3OK);
        assert_eq!(
            run.check(
                "fmi3ExitInitializationMode",
                fmi3ExitInitializationMode(run.c)
            ),
            fmi3OK
        );
        fmi3FreeInstance(run.c);
    }
}

/// Runs the session that `data` encodes.
pub fn run_bytes(data: &[u8]) {
    let u = arbitrary::Unstructured::new(data);
    if let Ok(s) = Session::arbitrary_take_rest(u) {
        run(&s);
    }
}
