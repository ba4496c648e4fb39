//! Random FMI 3.0 call sequences (proptest, fixed seed): random calls with random arguments
//! (value references from the model plus garbage, values including NaN and huge numbers, good
//! and bad steps, FMU-state slots) against a model of the FMI 3.0 state machine written out
//! here. After every call: the status is one the rules allow, the instance is in the state
//! the model predicts (an illegal call is never accepted), every non-OK status was logged, no
//! panic was caught at the boundary, and every value an fmi3OK fmi3GetFloat64 returned is
//! finite.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

#[path = "fmi3/harness.rs"]
mod harness;

use fmi_sys::fmi3::*;
use harness::{CsOptions, Fmu3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use rp_fmu::fmi3::arrays::{by_vr3, variables3};
use rp_fmu::fmi3::exports::*;
use rp_fmu::fmi3::instance::{Instance, State};
use rp_fmu::variables::{ModelKind, Type};
use std::ptr;

#[derive(Clone, Debug)]
enum Op {
    EnterInit,
    ExitInit,
    EnterEventMode,
    EnterStepMode,
    EnterContinuousTimeMode,
    UpdateDiscreteStates,
    Terminate,
    Reset,
    Get(Vec<u16>),
    Set(Vec<(u16, f64)>),
    DoStep(u8),
    SetTime(f64),
    GetDerivatives,
    GetState(u8),
    SetState(u8),
    FreeState(u8),
    Roundtrip(u8, u8),
    Undeclared,
    /// nz = the model's number plus this.
    GetEventIndicators(i8),
    /// slider.stuck (and slider.stops) where the model has them.
    GetBoolean,
    /// Friction and end stops on (a light friction that breaks away at once in a direct
    /// start, the upper stop 20 um ahead: a step or two crosses both).
    Switches,
    /// The legal call that moves the instance on along the usual path (initialize, leave event
    /// mode, step, reset), so that sequences get deep.
    Advance,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -2.0..2.0f64,
        1 => Just(f64::NAN),
        1 => Just(1e300),
        1 => Just(-1.0),
        1 => 1.0..60.0f64,
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        3 => Just(Op::EnterInit),
        3 => Just(Op::ExitInit),
        1 => Just(Op::EnterEventMode),
        2 => Just(Op::EnterStepMode),
        2 => Just(Op::EnterContinuousTimeMode),
        1 => Just(Op::UpdateDiscreteStates),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        4 => prop::collection::vec(any::<u16>(), 0..4).prop_map(Op::Get),
        4 => prop::collection::vec((any::<u16>(), value()), 0..3).prop_map(Op::Set),
        6 => (0u8..6).prop_map(Op::DoStep),
        1 => (-0.1..0.2f64).prop_map(Op::SetTime),
        1 => Just(Op::GetDerivatives),
        1 => (0u8..4).prop_map(Op::GetState),
        1 => (0u8..4).prop_map(Op::SetState),
        1 => (0u8..4).prop_map(Op::FreeState),
        1 => (0u8..3, 0u8..3).prop_map(|(a, b)| Op::Roundtrip(a, b)),
        1 => Just(Op::Undeclared),
        1 => (-1i8..2).prop_map(Op::GetEventIndicators),
        1 => Just(Op::GetBoolean),
        2 => Just(Op::Switches),
        24 => Just(Op::Advance),
    ]
}

/// One sequence's instance and the model of its state machine.
struct Run {
    fmu: Fmu3,
    me: bool,
    events: bool,
    /// Co-simulation with early return allowed.
    early: bool,
    state: State,
    /// Time of the next communication point (co-simulation).
    t: f64,
    /// State events (mode changes of friction and stops) in the successful steps.
    switched: u64,
    /// FMU states and the machine state each holds.
    slots: [Option<(fmi3FMUState, State, f64)>; 3],
    pool: Vec<u32>,
    calls: u64,
}

fn pick(pool: &[u32], i: u16) -> u32 {
    pool[i as usize % pool.len()]
}

impl Run {
    fn actual(&self) -> State {
        // SAFETY: a live instance created by the harness; read between calls only.
        unsafe { &*(self.fmu.c as *const Instance) }.state()
    }

    /// Checks `st` against the allowed statuses and the state machine; moves the model.
    fn after(
        &mut self,
        what: &str,
        st: fmi3Status,
        allowed_here: bool,
        next: State,
    ) -> Result<(), TestCaseError> {
        self.calls += 1;
        let log = self.fmu.log.take();
        prop_assert!(
            !log.iter().any(|m| m.text.contains("panic")),
            "{what}: a panic was caught"
        );
        if st != fmi3OK {
            prop_assert!(
                log.iter().any(|m| m.status == st),
                "{what}: status {st} without a message"
            );
        }
        if !allowed_here {
            prop_assert_eq!(st, fmi3Error, "{}: accepted in {:?}", what, self.state);
        }
        match st {
            fmi3OK => self.state = next,
            fmi3Error => self.state = State::Terminated,
            fmi3Discard => {}
            s => prop_assert!(false, "{what}: status {s}"),
        }
        prop_assert_eq!(self.actual(), self.state, "{}: state", what);
        Ok(())
    }

    fn apply(&mut self, op: &Op) -> Result<(), TestCaseError> {
        use State::*;
        let c = self.fmu.c;
        let s = self.state;
        let running = !matches!(s, Instantiated | InitializationMode | Terminated);
        let settable = s != Terminated;
        // FMU-state functions are allowed in every state these sequences reach (§2.3).
        let fmu_state = true;
        unsafe {
            match op {
                Op::EnterInit => {
                    let st = fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1.0);
                    self.t = 0.0;
                    self.after("EnterInit", st, s == Instantiated, InitializationMode)
                }
                Op::ExitInit => {
                    let next = if self.me || self.events {
                        EventMode
                    } else {
                        StepMode
                    };
                    self.after(
                        "ExitInit",
                        fmi3ExitInitializationMode(c),
                        s == InitializationMode,
                        next,
                    )
                }
                Op::EnterEventMode => {
                    let ok = (self.me && s == ContinuousTimeMode)
                        || (!self.me && self.events && s == StepMode);
                    self.after("EnterEventMode", fmi3EnterEventMode(c), ok, EventMode)
                }
                Op::EnterStepMode => self.after(
                    "EnterStepMode",
                    fmi3EnterStepMode(c),
                    !self.me && s == EventMode,
                    StepMode,
                ),
                Op::EnterContinuousTimeMode => self.after(
                    "EnterContinuousTimeMode",
                    fmi3EnterContinuousTimeMode(c),
                    self.me && s == EventMode,
                    ContinuousTimeMode,
                ),
                Op::UpdateDiscreteStates => {
                    let (mut a, mut b, mut d, mut e, mut f, mut t) = (0u8, 0u8, 0u8, 0u8, 0u8, 0.0);
                    let st =
                        fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t);
                    self.after("UpdateDiscreteStates", st, s == EventMode, s)
                }
                Op::Terminate => self.after("Terminate", fmi3Terminate(c), running, Terminated),
                Op::Reset => {
                    let st = fmi3Reset(c);
                    prop_assert_eq!(st, fmi3OK);
                    self.after("Reset", st, true, Instantiated)
                }
                Op::Get(idx) => {
                    let vrs: Vec<u32> = idx.iter().map(|&i| pick(&self.pool, i)).collect();
                    let n: usize = vrs
                        .iter()
                        .map(|&vr| by_vr3(self.fmu.kind, vr).map_or(1, |v| v.elements.len()))
                        .sum();
                    let mut v = vec![0.0; n];
                    let st = fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n);
                    let all_float = vrs.iter().all(|&vr| {
                        by_vr3(self.fmu.kind, vr).is_some_and(|v| v.first().ty == Type::Real)
                    });
                    if !all_float {
                        prop_assert!(st != fmi3OK, "GetFloat64 {vrs:?} accepted a non-Float64");
                    }
                    if st == fmi3OK {
                        prop_assert!(
                            v.iter().all(|x| x.is_finite()),
                            "GetFloat64 {vrs:?} OK with {v:?}"
                        );
                    }
                    self.after("GetFloat64", st, true, s)
                }
                Op::Set(items) => {
                    let vrs: Vec<u32> = items.iter().map(|&(i, _)| pick(&self.pool, i)).collect();
                    let mut vals = Vec::new();
                    for (&vr, &(_, x)) in vrs.iter().zip(items) {
                        let n = by_vr3(self.fmu.kind, vr).map_or(1, |v| v.elements.len());
                        vals.extend(std::iter::repeat_n(x, n));
                    }
                    let st = fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len());
                    if vals.iter().any(|x| x.is_nan()) {
                        prop_assert_eq!(st, fmi3Error, "SetFloat64 accepted NaN");
                    }
                    self.after("SetFloat64", st, settable, s)
                }
                Op::DoStep(kind) => {
                    let h = [1e-3, 1e-3, 5e-4, 0.0, -1e-3, 10.0][*kind as usize];
                    let events = || {
                        // SAFETY: a live instance created by the harness; read between calls.
                        (&*(self.fmu.c as *const Instance))
                            .simulation()
                            .map_or(0, |s| s.state_events())
                    };
                    let before = events();
                    let (st, [handling, _, early], last) = self.fmu.step(self.t, h);
                    let ok_here = !self.me && s == StepMode && h > 0.0 && self.t + h <= 1.0 + 1e-9;
                    if st == fmi3OK {
                        prop_assert!(early || (last - (self.t + h)).abs() < 1e-12);
                        // Early only when allowed, and then at an event to handle.
                        prop_assert!(!early || (self.early && handling));
                        prop_assert!(!handling || self.events);
                        self.t = last;
                        self.switched += events() - before;
                    }
                    self.after("DoStep", st, ok_here, s)
                }
                Op::SetTime(t) => self.after(
                    "SetTime",
                    fmi3SetTime(c, *t),
                    self.me && s == ContinuousTimeMode,
                    s,
                ),
                Op::GetDerivatives => {
                    let n = rp_fmu::variables::state_indices(self.fmu.kind).len();
                    let mut dx = vec![0.0; n];
                    let st = fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), n);
                    let ok = self.me
                        && matches!(
                            s,
                            InitializationMode | EventMode | ContinuousTimeMode | Terminated
                        );
                    self.after("GetContinuousStateDerivatives", st, ok, s)
                }
                Op::GetState(k) => {
                    let k = *k as usize;
                    if k == 3 {
                        return self.after(
                            "GetFMUState NULL",
                            fmi3GetFMUState(c, ptr::null_mut()),
                            false,
                            s,
                        );
                    }
                    let mut p = self.slots[k].map_or(ptr::null_mut(), |x| x.0);
                    let st = fmi3GetFMUState(c, &mut p);
                    if st == fmi3OK {
                        self.slots[k] = Some((p, s, self.t));
                    }
                    self.after("GetFMUState", st, fmu_state, s)
                }
                Op::SetState(k) => {
                    let slot = self.slots.get(*k as usize).copied().flatten();
                    let p = slot.map_or(ptr::null_mut(), |x| x.0);
                    let st = fmi3SetFMUState(c, p);
                    let next = slot.map_or(s, |x| x.1);
                    if st == fmi3OK {
                        self.t = slot.map_or(self.t, |x| x.2);
                    }
                    self.after("SetFMUState", st, slot.is_some() && fmu_state, next)
                }
                Op::FreeState(k) => {
                    let k = *k as usize;
                    let mut p = self
                        .slots
                        .get(k)
                        .copied()
                        .flatten()
                        .map_or(ptr::null_mut(), |x| x.0);
                    let st = fmi3FreeFMUState(c, &mut p);
                    if st == fmi3OK && k < 3 {
                        self.slots[k] = None;
                    }
                    self.after("FreeFMUState", st, fmu_state, s)
                }
                Op::Roundtrip(a, b) => {
                    let Some((p, saved, t)) = self.slots[*a as usize] else {
                        return Ok(());
                    };
                    let mut n = 0;
                    let st = fmi3SerializedFMUStateSize(c, p, &mut n);
                    self.after("SerializedFMUStateSize", st, fmu_state, s)?;
                    if st != fmi3OK {
                        return Ok(());
                    }
                    let mut bytes = vec![0u8; n];
                    let st = fmi3SerializeFMUState(c, p, bytes.as_mut_ptr(), n);
                    self.after("SerializeFMUState", st, true, s)?;
                    let mut q = self.slots[*b as usize].map_or(ptr::null_mut(), |x| x.0);
                    let st = fmi3DeserializeFMUState(c, bytes.as_ptr(), n, &mut q);
                    prop_assert_eq!(st, fmi3OK);
                    self.slots[*b as usize] = Some((q, saved, t));
                    self.after("DeserializeFMUState", st, true, s)
                }
                Op::Undeclared => self.after(
                    "EvaluateDiscreteStates",
                    fmi3EvaluateDiscreteStates(c),
                    false,
                    s,
                ),
                Op::GetEventIndicators(dn) => {
                    let nz = rp_fmu::variables::event_indicator_count(self.fmu.kind);
                    let m = (nz as isize + isize::from(*dn)).max(0) as usize;
                    let mut z = vec![f64::NAN; nz + 1];
                    let st = fmi3GetEventIndicators(c, z.as_mut_ptr(), m);
                    let ok = self.me
                        && matches!(
                            s,
                            InitializationMode | EventMode | ContinuousTimeMode | Terminated
                        );
                    if st == fmi3OK {
                        prop_assert_eq!(m, nz);
                        prop_assert!(z[..nz].iter().all(|v| v.is_finite()), "{z:?}");
                    }
                    self.after("GetEventIndicators", st, ok, s)
                }
                Op::Advance => {
                    let next = match s {
                        Instantiated => Op::EnterInit,
                        InitializationMode => Op::ExitInit,
                        EventMode if self.me => Op::EnterContinuousTimeMode,
                        EventMode => Op::EnterStepMode,
                        StepMode => Op::DoStep(0),
                        ContinuousTimeMode => Op::EnterEventMode,
                        _ => Op::Reset,
                    };
                    self.apply(&next)
                }
                Op::GetBoolean => {
                    let vrs: Vec<u32> = ["slider.stuck", "slider.stops"]
                        .iter()
                        .filter_map(|n| variables3(self.fmu.kind).iter().find(|v| v.name == *n))
                        .map(|v| v.vr)
                        .collect();
                    let mut b = vec![2u8; vrs.len()];
                    let st = fmi3GetBoolean(c, vrs.as_ptr(), vrs.len(), b.as_mut_ptr(), b.len());
                    prop_assert_eq!(st, fmi3OK);
                    prop_assert!(b.iter().all(|x| *x <= 1), "{b:?}");
                    self.after("GetBoolean", st, true, s)
                }
                Op::Switches => {
                    let kind = self.fmu.kind;
                    let find = |n: &str| variables3(kind).iter().find(|v| v.name == n);
                    let Some(f_s) = find("slider.F_s") else {
                        return Ok(());
                    };
                    let vrs = [
                        f_s.vr,
                        find("slider.F_c").unwrap().vr,
                        find("slider.x_max").unwrap().vr,
                    ];
                    let vals = [0.5, 0.3, 2e-5];
                    let st = fmi3SetFloat64(c, vrs.as_ptr(), 3, vals.as_ptr(), 3);
                    let fixed = matches!(s, Instantiated | InitializationMode);
                    // A random slider.x_min above the new x_max with the stops on is refused.
                    self.after("SetFloat64 (friction)", st, fixed, s)?;
                    if st != fmi3OK {
                        return Ok(());
                    }
                    let stops = find("slider.stops").unwrap().vr;
                    let st = fmi3SetBoolean(c, &stops, 1, &fmi3True, 1);
                    // Refused only for a random slider.x_min at or above slider.x_max.
                    if st != fmi3OK {
                        let log = self.fmu.log.take();
                        prop_assert!(
                            log.iter().any(|m| m.text.contains("slider.x_min")),
                            "{log:?}"
                        );
                        self.calls += 1;
                        self.state = Terminated;
                        return Ok(());
                    }
                    self.after("SetBoolean (stops)", st, true, s)
                }
            }
        }
    }
}

#[test]
fn random_fmi3_call_sequences_keep_the_state_machine() {
    let mut config = Config {
        cases: 2000,
        failure_persistence: None,
        ..Config::default()
    };
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(0x000f_35e9_2026);
    }
    let mut runner = TestRunner::new(config);
    let calls = std::cell::Cell::new(0u64);
    let strategy = (
        0usize..ModelKind::ALL.len(),
        0u8..4,
        prop::collection::vec(op(), 1..120),
    );
    let switched = std::cell::Cell::new(0u64);
    let result = runner.run(&strategy, |(k, iface, ops)| {
        let kind = ModelKind::ALL[k];
        // 0 co-simulation, 1 with Event Mode, 2 model exchange, 3 with Event Mode and early
        // return (a step stops at a state event).
        let (me, events, early) = (iface == 2, iface == 1 || iface == 3, iface == 3);
        let fmu = if me {
            Fmu3::me(kind, true)
        } else {
            Fmu3::cs_with(
                kind,
                CsOptions {
                    logging_on: true,
                    event_mode_used: events,
                    early_return_allowed: early,
                    ..CsOptions::default()
                },
            )
        };
        let mut pool: Vec<u32> = variables3(kind).iter().map(|v| v.vr).collect();
        pool.extend([9999, 222, 301, u32::MAX]);
        let mut run = Run {
            fmu,
            me,
            events,
            early,
            state: State::Instantiated,
            t: 0.0,
            switched: 0,
            slots: [None; 3],
            pool,
            calls: 0,
        };
        let mut outcome = Ok(());
        for op in &ops {
            outcome = run.apply(op);
            if outcome.is_err() {
                break;
            }
        }
        calls.set(calls.get() + run.calls);
        switched.set(switched.get() + run.switched);
        outcome
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    println!(
        "2000 sequences, {} calls, {} state events in the steps",
        calls.get(),
        switched.get()
    );
    assert!(calls.get() > 60_000);
    assert!(switched.get() > 20, "{} state events", switched.get());
}
