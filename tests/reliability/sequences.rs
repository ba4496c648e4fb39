//! Random call sequences (proptest): random functions with random arguments — value references
//! from the model's table plus garbage, values including NaN, infinities and huge numbers, step
//! sizes and communication points good and bad — against a model of the state machine. After
//! every call: the status is one the rules allow, the instance is in the state the model
//! predicts (so an illegal call was never accepted), every non-OK status was logged, no panic
//! was caught at the boundary, and every value an fmi2OK fmi2GetReal returned is finite.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

use crate::common::{callbacks, Fmu, Log};
use crate::harness::*;
use fmi_sys::fmi2::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use rp_fmu::fmi2::description::guid;
use rp_fmu::fmi2::exports::*;
use rp_fmu::fmi2::instance::State;
use rp_fmu::model::params::MAX_MODES;
use rp_fmu::variables::{self, Causality, ModelKind, Slot, Type, Variable};
use std::cell::Cell;
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// One FMI call with abstract arguments, resolved against the instance when it runs.
#[derive(Clone, Debug)]
pub enum Op {
    SetDebugLogging(u8),
    SetupExperiment {
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    GetReal(Vec<u16>),
    GetInteger(Vec<u16>),
    GetBoolean(u8),
    GetString(u8),
    SetReal(Vec<(u16, f64)>),
    SetInteger(Vec<(u16, i32)>),
    SetBoolean(u8),
    SetString(u8),
    /// Slots 0..=2 hold FMU states; 3 stands for a NULL pointer.
    GetState(u8),
    SetState(u8),
    FreeState(u8),
    /// Serialize slot a, deserialize into slot b.
    Roundtrip(u8, u8),
    /// A serialization of the current state, corrupted (how, where).
    BadBytes(u8, u16),
    DirDeriv {
        unknown: u16,
        known: u16,
        seed: f64,
    },
    InputDer {
        vr: u16,
        order: i32,
        value: f64,
    },
    OutputDer {
        vr: u16,
        order: i32,
    },
    DoStep {
        t: u8,
        h: u8,
    },
    CancelStep,
    Status {
        which: u8,
        kind: i32,
    },
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime(f64),
    SetStates {
        dn: i8,
        r: f64,
    },
    /// 0 derivatives, 1 continuous states, 2 nominals.
    GetVector {
        which: u8,
        dn: i8,
    },
    /// nz = the model's number plus this.
    GetEventIndicators(i8),
    /// Friction and end stops on (a light friction that breaks away within a millisecond of a
    /// direct start, the upper stop 0.2 mm ahead).
    Switches,
    /// Free the instance and instantiate again (GUID 0 same, 1 another model, 2 garbage).
    Reinstantiate {
        guid: u8,
        ty: i32,
    },
    /// The legal call that moves the instance on along the usual path (so that sequences get
    /// deep instead of sitting in the error state): initialize, step, integrate, reset.
    Advance(u8),
}

fn special() -> impl Strategy<Value = f64> {
    prop::sample::select(vec![
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        1e308,
        -1e308,
        f64::MAX,
        1e-300,
        -1e-300,
        5e-324,
        1e6,
        -1e6,
    ])
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![4 => -10.0..10.0f64, 1 => special()]
}

fn int_value() -> impl Strategy<Value = i32> {
    prop_oneof![
        4 => 0..8i32,
        1 => prop::sample::select(vec![-1, 64, 65, 99, i32::MIN, i32::MAX]),
    ]
}

fn small_delta() -> impl Strategy<Value = i8> {
    prop_oneof![6 => Just(0i8), 1 => Just(-1i8), 1 => Just(1i8)]
}

fn op() -> impl Strategy<Value = Op> {
    let vrs = prop::collection::vec(any::<u16>(), 0..4);
    prop_oneof![
        1 => (0u8..6).prop_map(Op::SetDebugLogging),
        3 => (
            prop::option::weighted(0.8, prop_oneof![4 => 1e-9..1e-3f64, 1 => special()]),
            prop_oneof![8 => Just(0.0f64), 1 => -1.0..1.0f64, 1 => special()],
            prop::option::weighted(0.3, prop_oneof![4 => 0.005..0.2f64, 1 => special()]),
        )
            .prop_map(|(tol, start, stop)| Op::SetupExperiment { tol, start, stop }),
        6 => Just(Op::EnterInit),
        6 => Just(Op::ExitInit),
        1 => Just(Op::Terminate),
        4 => Just(Op::Reset),
        8 => vrs.clone().prop_map(Op::GetReal),
        2 => vrs.clone().prop_map(Op::GetInteger),
        1 => (0u8..3).prop_map(Op::GetBoolean),
        1 => (0u8..2).prop_map(Op::GetString),
        8 => prop::collection::vec((any::<u16>(), value()), 0..3).prop_map(Op::SetReal),
        2 => prop::collection::vec((any::<u16>(), int_value()), 0..3).prop_map(Op::SetInteger),
        1 => (0u8..3).prop_map(Op::SetBoolean),
        1 => (0u8..2).prop_map(Op::SetString),
        2 => (0u8..4).prop_map(Op::GetState),
        2 => (0u8..4).prop_map(Op::SetState),
        1 => (0u8..4).prop_map(Op::FreeState),
        1 => (0u8..3, 0u8..3).prop_map(|(a, b)| Op::Roundtrip(a, b)),
        1 => (0u8..4, any::<u16>()).prop_map(|(a, b)| Op::BadBytes(a, b)),
        2 => (any::<u16>(), any::<u16>(), value())
            .prop_map(|(unknown, known, seed)| Op::DirDeriv { unknown, known, seed }),
        1 => (any::<u16>(), -1..5i32, value())
            .prop_map(|(vr, order, value)| Op::InputDer { vr, order, value }),
        1 => (any::<u16>(), -1..3i32).prop_map(|(vr, order)| Op::OutputDer { vr, order }),
        14 => (0u8..16, 0u8..13).prop_map(|(t, h)| Op::DoStep { t, h }),
        1 => Just(Op::CancelStep),
        3 => (0u8..5, prop_oneof![4 => 0..4i32, 1 => prop::sample::select(vec![-1, 4, 42])])
            .prop_map(|(which, kind)| Op::Status { which, kind }),
        2 => Just(Op::EnterEventMode),
        2 => Just(Op::NewDiscreteStates),
        3 => Just(Op::EnterContinuousTimeMode),
        2 => Just(Op::CompletedIntegratorStep),
        3 => prop_oneof![4 => 0.0..1.0f64, 1 => special()].prop_map(Op::SetTime),
        3 => (small_delta(), prop_oneof![6 => -10.0..10.0f64, 1 => prop::sample::select(vec![f64::NAN, f64::INFINITY])])
            .prop_map(|(dn, r)| Op::SetStates { dn, r }),
        4 => (0u8..3, small_delta()).prop_map(|(which, dn)| Op::GetVector { which, dn }),
        2 => small_delta().prop_map(Op::GetEventIndicators),
        1 => Just(Op::Switches),
        120 => any::<u8>().prop_map(Op::Advance),
        1 => (prop_oneof![6 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8)],
              prop_oneof![6 => 0..2i32, 1 => Just(5i32)])
            .prop_map(|(guid, ty)| Op::Reinstantiate { guid, ty }),
    ]
}

/// A random sequence: model, interface, calls.
pub fn sequence(len: std::ops::Range<usize>) -> impl Strategy<Value = (usize, bool, Vec<Op>)> {
    (
        0..ModelKind::ALL.len(),
        any::<bool>(),
        prop::collection::vec(op(), len),
    )
}

/// What the test knows about a saved FMU state.
#[derive(Clone, Copy, Debug)]
struct Snap {
    kind: ModelKind,
    me: bool,
    state: State,
    t: f64,
    start: f64,
    stop: Option<f64>,
    extreme: bool,
}

/// Counts of one run.
#[derive(Default, Debug)]
pub struct Counts {
    pub sequences: u64,
    pub calls: u64,
    pub ok: u64,
    pub not_ok: u64,
    /// Successful steps.
    pub steps: u64,
    /// Mode changes of friction and stops (state events) in the successful steps.
    pub state_events: u64,
    /// Calls made in each state (instantiated, initializationMode, stepComplete, stepFailed,
    /// terminated, error, eventMode, continuousTimeMode).
    pub by_state: [u64; 8],
}

/// The instance under test and the model of it.
struct Run<'a> {
    fmu: Fmu,
    me: bool,
    state: State,
    t: f64,
    start: f64,
    stop: Option<f64>,
    /// A parameter holds an extreme value (below 1e-200 or above 1e200 in magnitude), which the
    /// FMU accepts and which can make values non-finite (finding F1b).
    extreme: bool,
    /// slider.x_min or x_max was set to a random value at some time: switching the stops on
    /// may then be refused (x_min >= x_max).
    ends_moved: bool,
    slots: [Option<(fmi2FMUstate, Snap)>; 3],
    pool: Vec<u32>,
    counts: &'a Cell<Counts>,
}

fn bump(c: &Cell<Counts>, f: impl FnOnce(&mut Counts)) {
    let mut v = c.take();
    f(&mut v);
    c.set(v);
}

type R = Result<(), TestCaseError>;

impl Run<'_> {
    fn kind(&self) -> ModelKind {
        self.fmu.kind
    }

    fn vr(&self, i: u16) -> u32 {
        self.pool[usize::from(i) % self.pool.len()]
    }

    fn var(&self, vr: u32) -> Option<&'static Variable> {
        variables::by_vr(self.kind(), vr).filter(|v| rp_fmu::fmi2::description::declares(v))
    }

    fn allowed(&self, api: Api) -> bool {
        allowed(api, self.me, self.state)
    }

    /// `Some(statuses)` if the call is allowed, else only fmi2Error.
    fn expect(&self, api: Api, if_allowed: &[fmi2Status]) -> Vec<fmi2Status> {
        if self.allowed(api) {
            if_allowed.to_vec()
        } else {
            vec![fmi2Error]
        }
    }

    /// The checks made after every call; moves the model to the state the rules give.
    fn check(
        &mut self,
        api: Api,
        expect: &[fmi2Status],
        got: fmi2Status,
        next_ok: Option<State>,
    ) -> R {
        let msgs = self.fmu.log.take();
        let (me, state) = (self.me, self.state);
        let ctx = || {
            format!(
                "{:?} {} in {state}: {}",
                self.fmu.kind,
                if me { "ME" } else { "CS" },
                api.name()
            )
        };
        prop_assert!(
            !msgs.iter().any(|m| m.text.contains("internal error")),
            "{}: a panic was caught at the boundary: {msgs:?}",
            ctx()
        );
        prop_assert!(
            expect.contains(&got),
            "{}: got {}, the rules allow {:?}; log {msgs:?}",
            ctx(),
            status_name(got),
            expect.iter().map(|s| status_name(*s)).collect::<Vec<_>>()
        );
        if got == fmi2OK {
            prop_assert!(
                allowed(api, me, state),
                "{}: an illegal call was accepted",
                ctx()
            );
        } else {
            prop_assert!(
                logged(&msgs, got, &api.name()),
                "{}: {} without a message: {msgs:?}",
                ctx(),
                status_name(got)
            );
        }
        self.state = match next_ok {
            Some(s) if got == fmi2OK => s,
            _ => next_state(api, me, state, got),
        };
        let actual = state_of(&self.fmu);
        prop_assert_eq!(
            actual,
            self.state,
            "{}: returned {}, the instance is in {}, the rules say {}",
            ctx(),
            status_name(got),
            actual,
            self.state
        );
        bump(self.counts, |c| {
            c.calls += 1;
            c.by_state[(state as u32).trailing_zeros() as usize] += 1;
            if got == fmi2OK {
                c.ok += 1;
            } else {
                c.not_ok += 1;
            }
        });
        Ok(())
    }

    fn snap(&self) -> Snap {
        Snap {
            kind: self.kind(),
            me: self.me,
            state: self.state,
            t: self.t,
            start: self.start,
            stop: self.stop,
            extreme: self.extreme,
        }
    }

    fn reset_model(&mut self) {
        self.state = State::Instantiated;
        self.t = 0.0;
        self.start = 0.0;
        self.stop = None;
        self.extreme = false;
    }

    fn apply(&mut self, op: &Op) -> R {
        let c = self.fmu.c;
        let kind = self.kind();
        let me = self.me;
        match op {
            Op::SetDebugLogging(k) => {
                let (on, cats): (i32, Vec<*const std::ffi::c_char>) = match k {
                    0 => (1, vec![]),
                    1 => (0, vec![]),
                    2 => (1, vec![c"logCalls".as_ptr()]),
                    3 => (0, vec![c"logSolver".as_ptr()]),
                    _ => (1, vec![c"logNothingSuch".as_ptr()]),
                };
                let (got, e) = if *k == 5 {
                    (unsafe { fmi2SetDebugLogging(c, 1, 1, null()) }, fmi2Error)
                } else {
                    let e = if *k == 4 { fmi2Error } else { fmi2OK };
                    (
                        unsafe { fmi2SetDebugLogging(c, on, cats.len(), cats.as_ptr()) },
                        e,
                    )
                };
                let exp = self.expect(Api::SetDebugLogging, &[e]);
                self.check(Api::SetDebugLogging, &exp, got, None)
            }
            Op::SetupExperiment { tol, start, stop } => {
                let valid = tol.is_none_or(|t| t.is_finite() && t > 0.0 && t < 1.0)
                    && start.is_finite()
                    && stop.is_none_or(|s| s.is_finite() && s >= *start);
                let got = unsafe {
                    fmi2SetupExperiment(
                        c,
                        i32::from(tol.is_some()),
                        tol.unwrap_or(f64::NAN),
                        *start,
                        i32::from(stop.is_some()),
                        stop.unwrap_or(f64::NAN),
                    )
                };
                let exp = self.expect(
                    Api::SetupExperiment,
                    &[if valid { fmi2OK } else { fmi2Error }],
                );
                self.check(Api::SetupExperiment, &exp, got, None)?;
                if got == fmi2OK {
                    self.start = *start;
                    self.stop = *stop;
                }
                Ok(())
            }
            Op::EnterInit => {
                let got = unsafe { fmi2EnterInitializationMode(c) };
                let exp = self.expect(Api::EnterInitializationMode, &[fmi2OK]);
                self.check(Api::EnterInitializationMode, &exp, got, None)
            }
            Op::ExitInit => {
                let got = unsafe { fmi2ExitInitializationMode(c) };
                // Outputs that are not finite at the start are refused with a Discard.
                let exp = self.expect(Api::ExitInitializationMode, &[fmi2OK, fmi2Discard]);
                self.check(Api::ExitInitializationMode, &exp, got, None)?;
                if got == fmi2OK {
                    prop_assert_eq!(sim_time(&self.fmu), self.start, "time after initialization");
                    self.t = self.start;
                }
                Ok(())
            }
            Op::Terminate => {
                let got = unsafe { fmi2Terminate(c) };
                let exp = self.expect(Api::Terminate, &[fmi2OK]);
                self.check(Api::Terminate, &exp, got, None)
            }
            Op::Reset => {
                let got = unsafe { fmi2Reset(c) };
                self.check(Api::Reset, &[fmi2OK], got, None)?;
                self.reset_model();
                Ok(())
            }
            Op::GetReal(is) => {
                let vrs: Vec<u32> = is.iter().map(|i| self.vr(*i)).collect();
                let good = vrs
                    .iter()
                    .all(|vr| self.var(*vr).is_some_and(|v| v.ty == Type::Real));
                let mut out = vec![f64::NAN; vrs.len()];
                let got = unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
                // A value that is not finite (after extreme inputs) is refused with fmi2Discard.
                let allowed: &[fmi2Status] = if good {
                    &[fmi2OK, fmi2Discard]
                } else {
                    &[fmi2Error]
                };
                let exp = self.expect(Api::GetReal, allowed);
                self.check(Api::GetReal, &exp, got, None)?;
                if got == fmi2OK {
                    for (vr, v) in vrs.iter().zip(&out) {
                        prop_assert!(
                            v.is_finite(),
                            "fmi2GetReal gave fmi2OK with {} = {v} in {}",
                            self.var(*vr).unwrap().name,
                            self.state
                        );
                    }
                }
                Ok(())
            }
            Op::GetInteger(is) => {
                let vrs: Vec<u32> = is.iter().map(|i| self.vr(*i)).collect();
                let good = vrs.iter().all(|vr| self.var(*vr).is_some_and(is_int));
                let mut out = vec![0; vrs.len()];
                let got = unsafe { fmi2GetInteger(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
                let exp = self.expect(Api::GetInteger, &[if good { fmi2OK } else { fmi2Error }]);
                self.check(Api::GetInteger, &exp, got, None)
            }
            Op::GetBoolean(n) | Op::GetString(n) => {
                let api = if matches!(op, Op::GetBoolean(_)) {
                    Api::GetBoolean
                } else {
                    Api::GetString
                };
                // 0: none; 1: time (not Boolean); 2: slider.stuck where the model has it.
                let stuck = named(kind, "slider.stuck").filter(|_| api == Api::GetBoolean);
                let (n, vrs) = match (*n, stuck) {
                    (2, Some(v)) => (1, [v.vr]),
                    (n, _) => (usize::from(n.min(1)), [self.pool[0]]),
                };
                let good = n == 0 || stuck.is_some_and(|v| v.vr == vrs[0]);
                let got = unsafe {
                    if api == Api::GetBoolean {
                        let mut b = [0];
                        fmi2GetBoolean(c, vrs.as_ptr(), n, b.as_mut_ptr())
                    } else {
                        let mut s = [null()];
                        fmi2GetString(c, vrs.as_ptr(), n, s.as_mut_ptr())
                    }
                };
                let exp = self.expect(api, &[if good { fmi2OK } else { fmi2Error }]);
                self.check(api, &exp, got, None)
            }
            Op::SetReal(items) => {
                let (mut bad, mut unsure) = (false, false);
                let mut vrs = Vec::new();
                let mut vals = Vec::new();
                let mut extreme = false;
                let mut ends = false;
                for (i, v) in items {
                    let vr = self.vr(*i);
                    let mut v = *v;
                    ends |= self
                        .var(vr)
                        .is_some_and(|var| matches!(var.slot, Slot::SliderXMin | Slot::SliderXMax));
                    match self.var(vr) {
                        Some(var) if var.ty == Type::Real && settable(var, self.state) => {
                            if var.causality == Causality::Parameter {
                                // Around the default: far from it the model may need many more
                                // steps (the matrix and the fault tests cover absurd values).
                                if v.is_finite() && v.abs() <= 10.0 {
                                    v = var.start().unwrap_or(1.0) * (1.0 + v / 10.0);
                                }
                                if v.is_finite() {
                                    unsure = true;
                                    extreme |= v != 0.0 && !(1e-200..=1e200).contains(&v.abs());
                                }
                            }
                            bad |= !v.is_finite();
                        }
                        _ => bad = true,
                    }
                    vrs.push(vr);
                    vals.push(v);
                }
                let got = unsafe { fmi2SetReal(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) };
                let ok: &[fmi2Status] = if bad {
                    &[fmi2Error]
                } else if unsure {
                    &[fmi2OK, fmi2Error]
                } else {
                    &[fmi2OK]
                };
                let exp = self.expect(Api::SetReal, ok);
                self.check(Api::SetReal, &exp, got, None)?;
                self.extreme |= got == fmi2OK && extreme;
                self.ends_moved |= got == fmi2OK && ends;
                Ok(())
            }
            Op::SetInteger(items) => {
                let (mut bad, mut unsure) = (false, false);
                let mut vrs = Vec::new();
                let mut vals = Vec::new();
                for (i, v) in items {
                    let vr = self.vr(*i);
                    // The rotation axis's supply, motor and servo have the translation's ranges.
                    let slot = |var: &Variable| match var.slot {
                        Slot::Rot(s) => *s,
                        s => s,
                    };
                    let good = self.var(vr).is_some_and(|var| {
                        is_int(var)
                            && settable(var, self.state)
                            && match slot(var) {
                                Slot::MotorP => (1..=64).contains(v),
                                Slot::MotorNCog => (1..=1000).contains(v),
                                Slot::ArmNModes => (1..=MAX_MODES as i32).contains(v),
                                Slot::SupplyMode => (1..=5).contains(v),
                                Slot::ServoControl | Slot::ServoProfile | Slot::ServoShaper => {
                                    (1..=3).contains(v)
                                }
                                Slot::SolverMethod => (1..=3).contains(v),
                                Slot::ServoDelay => (0..=4).contains(v),
                                Slot::EncoderBits => (0..=32).contains(v),
                                Slot::ServoSpeedDivider | Slot::ServoPositionDivider => {
                                    (1..=1000).contains(v)
                                }
                                Slot::ServoShaperTuning => (1..=2).contains(v),
                                _ => false,
                            }
                    });
                    // The servo needs a torque constant: a random motor.psi_f of 0 refuses it.
                    unsure |= good
                        && *v == 5
                        && self
                            .var(vr)
                            .is_some_and(|var| slot(var) == Slot::SupplyMode);
                    // The closed-loop tuning needs a stable standstill of the parameters as
                    // they are: refused when random ones do not hold it.
                    unsure |= good
                        && *v == 2
                        && self
                            .var(vr)
                            .is_some_and(|var| slot(var) == Slot::ServoShaperTuning);
                    bad |= !good;
                    vrs.push(vr);
                    vals.push(*v);
                }
                let got = unsafe { fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) };
                let ok: &[fmi2Status] = if bad {
                    &[fmi2Error]
                } else if unsure {
                    &[fmi2OK, fmi2Error]
                } else {
                    &[fmi2OK]
                };
                let exp = self.expect(Api::SetInteger, ok);
                self.check(Api::SetInteger, &exp, got, None)
            }
            Op::SetBoolean(n) | Op::SetString(n) => {
                let api = if matches!(op, Op::SetBoolean(_)) {
                    Api::SetBoolean
                } else {
                    Api::SetString
                };
                // 0: none; 1: time (not Boolean); 2: slider.stops where the model has it
                // (its ends at their defaults: switching the stops on is accepted).
                let stops = named(kind, "slider.stops").filter(|_| api == Api::SetBoolean);
                let (n, vrs) = match (*n, stops) {
                    (2, Some(v)) => (1, [v.vr]),
                    (n, _) => (usize::from(n.min(1)), [self.pool[0]]),
                };
                let good = n == 0
                    || stops.is_some_and(|v| {
                        v.vr == vrs[0] && settable(v, self.state) && !self.ends_moved
                    });
                let unsure = stops.is_some_and(|v| v.vr == vrs[0] && self.ends_moved);
                let got = unsafe {
                    if api == Api::SetBoolean {
                        fmi2SetBoolean(c, vrs.as_ptr(), n, [fmi2True].as_ptr())
                    } else {
                        fmi2SetString(c, vrs.as_ptr(), n, [c"x".as_ptr()].as_ptr())
                    }
                };
                let ok: &[fmi2Status] = if good {
                    &[fmi2OK]
                } else if unsure && settable(stops.unwrap(), self.state) {
                    &[fmi2OK, fmi2Error]
                } else {
                    &[fmi2Error]
                };
                let exp = self.expect(api, ok);
                self.check(api, &exp, got, None)
            }
            Op::GetState(k) => {
                let k = usize::from(*k);
                if k == 3 {
                    let got = unsafe { fmi2GetFMUstate(c, null_mut()) };
                    return self.check(Api::GetFMUstate, &[fmi2Error], got, None);
                }
                let snap = self.snap();
                let mut p = self.slots[k].map_or(null_mut(), |(p, _)| p);
                let before = p;
                let got = unsafe { fmi2GetFMUstate(c, &mut p) };
                self.check(Api::GetFMUstate, &[fmi2OK], got, None)?;
                prop_assert!(!p.is_null() && (before.is_null() || p == before));
                self.slots[k] = Some((p, snap));
                Ok(())
            }
            Op::SetState(k) => {
                let slot = self.slots.get(usize::from(*k)).copied().flatten();
                let Some((p, snap)) = slot else {
                    let got = unsafe { fmi2SetFMUstate(c, null_mut()) };
                    return self.check(Api::SetFMUstate, &[fmi2Error], got, None);
                };
                let fits = snap.kind == kind && snap.me == me;
                let got = unsafe { fmi2SetFMUstate(c, p) };
                let exp = [if fits { fmi2OK } else { fmi2Error }];
                self.check(Api::SetFMUstate, &exp, got, Some(snap.state))?;
                if got == fmi2OK {
                    (self.t, self.start, self.stop) = (snap.t, snap.start, snap.stop);
                    self.extreme = snap.extreme;
                }
                Ok(())
            }
            Op::FreeState(k) => {
                let k = usize::from(*k);
                if k == 3 {
                    let got = unsafe { fmi2FreeFMUstate(c, null_mut()) };
                    return self.check(Api::FreeFMUstate, &[fmi2Error], got, None);
                }
                let mut p = self.slots[k].map_or(null_mut(), |(p, _)| p);
                let got = unsafe { fmi2FreeFMUstate(c, &mut p) };
                self.check(Api::FreeFMUstate, &[fmi2OK], got, None)?;
                prop_assert!(p.is_null());
                self.slots[k] = None;
                Ok(())
            }
            Op::Roundtrip(a, b) => {
                let Some((p, snap)) = self.slots[usize::from(*a)] else {
                    let mut n = 0;
                    let got = unsafe { fmi2SerializedFMUstateSize(c, null_mut(), &mut n) };
                    return self.check(Api::SerializedFMUstateSize, &[fmi2Error], got, None);
                };
                let mut n = 0usize;
                let got = unsafe { fmi2SerializedFMUstateSize(c, p, &mut n) };
                self.check(Api::SerializedFMUstateSize, &[fmi2OK], got, None)?;
                let mut bytes = vec![0u8; n];
                let got =
                    unsafe { fmi2SerializeFMUstate(c, p, bytes.as_mut_ptr() as *mut fmi2Byte, n) };
                self.check(Api::SerializeFMUstate, &[fmi2OK], got, None)?;
                let fits = snap.kind == kind && snap.me == me;
                let b = usize::from(*b);
                let mut q = self.slots[b].map_or(null_mut(), |(q, _)| q);
                let before = q;
                let got = unsafe {
                    fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, n, &mut q)
                };
                let exp = [if fits { fmi2OK } else { fmi2Error }];
                self.check(Api::DeSerializeFMUstate, &exp, got, None)?;
                prop_assert!(q == before || before.is_null());
                if got == fmi2OK {
                    self.slots[b] = Some((q, snap));
                }
                Ok(())
            }
            Op::BadBytes(how, at) => {
                let mut p = null_mut();
                let got = unsafe { fmi2GetFMUstate(c, &mut p) };
                self.check(Api::GetFMUstate, &[fmi2OK], got, None)?;
                let mut bytes = serialize(&self.fmu, p);
                bump(self.counts, |c| c.calls += 2);
                let got = unsafe { fmi2FreeFMUstate(c, &mut p) };
                self.check(Api::FreeFMUstate, &[fmi2OK], got, None)?;
                let n = bytes.len();
                let i = usize::from(*at) % n;
                match how {
                    0 => bytes.truncate(i),
                    1 => bytes[i] ^= 1 << (at % 8),
                    2 => {
                        let mut r = Rng(u64::from(*at) + 1);
                        bytes.iter_mut().for_each(|b| *b = r.next() as u8);
                    }
                    _ => bytes.push(*at as u8),
                }
                let mut q = null_mut();
                let got = unsafe {
                    fmi2DeSerializeFMUstate(
                        c,
                        bytes.as_ptr() as *const fmi2Byte,
                        bytes.len(),
                        &mut q,
                    )
                };
                self.check(Api::DeSerializeFMUstate, &[fmi2Error], got, None)?;
                prop_assert!(q.is_null());
                Ok(())
            }
            Op::DirDeriv {
                unknown,
                known,
                seed,
            } => {
                let (u, k) = (self.vr(*unknown), self.vr(*known));
                let known_ok = self.var(k).is_some_and(|v| {
                    v.causality == Causality::Input || variables::state_index(v.slot).is_some()
                });
                let unknown_ok = self.var(u).is_some_and(|v| {
                    matches!(v.slot, Slot::Derivative(_) | Slot::State(_))
                        || (v.causality == Causality::Output && v.ty == Type::Real)
                });
                let good = seed.is_finite() && known_ok && unknown_ok;
                let mut d = f64::NAN;
                let got = unsafe { fmi2GetDirectionalDerivative(c, &u, 1, &k, 1, seed, &mut d) };
                let exp = self.expect(
                    Api::GetDirectionalDerivative,
                    &[if good { fmi2OK } else { fmi2Error }],
                );
                self.check(Api::GetDirectionalDerivative, &exp, got, None)
            }
            Op::InputDer { vr, order, value } => {
                let vr = self.vr(*vr);
                let good = self
                    .var(vr)
                    .is_some_and(|v| v.causality == Causality::Input)
                    && (1..=3).contains(order)
                    && value.is_finite();
                let got = unsafe { fmi2SetRealInputDerivatives(c, &vr, 1, order, value) };
                let exp = self.expect(
                    Api::SetRealInputDerivatives,
                    &[if good { fmi2OK } else { fmi2Error }],
                );
                self.check(Api::SetRealInputDerivatives, &exp, got, None)
            }
            Op::OutputDer { vr, order } => {
                let vr = self.vr(*vr);
                let good = self
                    .var(vr)
                    .is_some_and(|v| v.causality == Causality::Output && v.ty == Type::Real)
                    && *order == 1;
                let mut d = f64::NAN;
                let got = unsafe { fmi2GetRealOutputDerivatives(c, &vr, 1, order, &mut d) };
                let exp = self.expect(
                    Api::GetRealOutputDerivatives,
                    &[if good { fmi2OK } else { fmi2Error }],
                );
                self.check(Api::GetRealOutputDerivatives, &exp, got, None)
            }
            Op::DoStep { t, h } => {
                let now = self.t;
                if self.state == State::StepComplete {
                    prop_assert_eq!(sim_time(&self.fmu), now, "the model lost track of time");
                }
                let t = match t {
                    0..=10 => now,
                    11 => now + 1e-3,
                    12 => now - 1e-3,
                    13 => f64::NAN,
                    14 => 0.0,
                    _ => now + 1e-13,
                };
                let h = match h {
                    0..=2 => 1e-4,
                    3..=5 => 1e-3,
                    6 => 3e-3,
                    7 => 1e-2,
                    8 => 0.0,
                    9 => -1e-3,
                    10 => f64::NAN,
                    11 => f64::INFINITY,
                    _ if self.stop.is_some() => 1e300,
                    _ => 2e-3,
                };
                let eps = 1e-9 * now.abs().max(1.0);
                let valid = h.is_finite()
                    && h > 0.0
                    && t.is_finite()
                    && (t - now).abs() <= eps
                    && self.stop.is_none_or(|s| t + h <= s + eps);
                let events = || {
                    crate::harness::instance(&self.fmu)
                        .simulation()
                        .map_or(0, |s| s.state_events())
                };
                let before = events();
                let got = unsafe { fmi2DoStep(c, t, h, 1) };
                let switched = events() - before;
                let ok: &[fmi2Status] = if valid {
                    &[fmi2OK, fmi2Discard]
                } else {
                    &[fmi2Error]
                };
                let exp = self.expect(Api::DoStep, ok);
                self.check(Api::DoStep, &exp, got, None)?;
                match got {
                    fmi2OK => {
                        self.t = t + h;
                        prop_assert_eq!(
                            sim_time(&self.fmu),
                            self.t,
                            "a step ends at t + h exactly"
                        );
                        bump(self.counts, |c| {
                            c.steps += 1;
                            c.state_events += switched;
                        });
                    }
                    fmi2Discard => self.t = sim_time(&self.fmu),
                    _ => {}
                }
                Ok(())
            }
            Op::CancelStep => {
                let got = unsafe { fmi2CancelStep(c) };
                self.check(Api::CancelStep, &[fmi2Error], got, None)
            }
            Op::Status { which, kind: k } => {
                let known = (0..=3).contains(k);
                let (api, answerable) = match which {
                    0 => (Api::GetStatus, None),
                    1 => (Api::GetRealStatus, Some(fmi2LastSuccessfulTime)),
                    2 => (Api::GetIntegerStatus, None),
                    3 => (Api::GetBooleanStatus, Some(fmi2Terminated)),
                    _ => (Api::GetStringStatus, None),
                };
                let e = if !known {
                    fmi2Error
                } else if answerable == Some(*k) {
                    fmi2OK
                } else {
                    fmi2Discard
                };
                let mut r = f64::NAN;
                let (mut i, mut s) = (0, null());
                let got = unsafe {
                    match which {
                        0 => fmi2GetStatus(c, *k, &mut i),
                        1 => fmi2GetRealStatus(c, *k, &mut r),
                        2 => fmi2GetIntegerStatus(c, *k, &mut i),
                        3 => fmi2GetBooleanStatus(c, *k, &mut i),
                        _ => fmi2GetStringStatus(c, *k, &mut s),
                    }
                };
                let exp = self.expect(api, &[e]);
                self.check(api, &exp, got, None)?;
                if got == fmi2OK && *which == 1 {
                    prop_assert!(r.is_finite() && r == sim_time(&self.fmu));
                }
                Ok(())
            }
            Op::EnterEventMode => {
                let got = unsafe { fmi2EnterEventMode(c) };
                let exp = self.expect(Api::EnterEventMode, &[fmi2OK]);
                self.check(Api::EnterEventMode, &exp, got, None)
            }
            Op::NewDiscreteStates => {
                let mut info = fmi2EventInfo::default();
                let got = unsafe { fmi2NewDiscreteStates(c, &mut info) };
                // A Zeno sequence asks to terminate, with a warning.
                let exp = self.expect(Api::NewDiscreteStates, &[fmi2OK, fmi2Warning]);
                self.check(Api::NewDiscreteStates, &exp, got, None)
            }
            Op::EnterContinuousTimeMode => {
                let got = unsafe { fmi2EnterContinuousTimeMode(c) };
                let exp = self.expect(Api::EnterContinuousTimeMode, &[fmi2OK]);
                self.check(Api::EnterContinuousTimeMode, &exp, got, None)
            }
            Op::CompletedIntegratorStep => {
                let (mut e, mut t) = (0, 0);
                let got = unsafe { fmi2CompletedIntegratorStep(c, 1, &mut e, &mut t) };
                let exp = self.expect(Api::CompletedIntegratorStep, &[fmi2OK]);
                self.check(Api::CompletedIntegratorStep, &exp, got, None)
            }
            Op::SetTime(t) => {
                let got = unsafe { fmi2SetTime(c, *t) };
                let exp = self.expect(
                    Api::SetTime,
                    &[if t.is_finite() { fmi2OK } else { fmi2Error }],
                );
                self.check(Api::SetTime, &exp, got, None)
            }
            Op::SetStates { dn, r } => {
                let n = nx(kind);
                let m = (n as isize + isize::from(*dn)) as usize;
                let range = variables::state_indices(kind);
                let x0 = crate::harness::sim_state(&self.fmu);
                let mut x: Vec<f64> = range
                    .iter()
                    .map(|&i| x0[i])
                    .map(|v| {
                        if r.is_finite() {
                            v * (1.0 + 0.01 * r)
                        } else {
                            *r
                        }
                    })
                    .collect();
                x.push(0.0);
                let good = m == n && r.is_finite();
                let got = unsafe { fmi2SetContinuousStates(c, x.as_ptr(), m) };
                let exp = self.expect(
                    Api::SetContinuousStates,
                    &[if good { fmi2OK } else { fmi2Error }],
                );
                self.check(Api::SetContinuousStates, &exp, got, None)
            }
            Op::GetVector { which, dn } => {
                let n = nx(kind);
                let m = (n as isize + isize::from(*dn)) as usize;
                let mut x = vec![f64::NAN; n + 1];
                let (api, ok): (Api, &[fmi2Status]) = match which {
                    // Derivatives that are not finite are refused with a Discard.
                    0 => (Api::GetDerivatives, &[fmi2OK, fmi2Discard]),
                    1 => (Api::GetContinuousStates, &[fmi2OK]),
                    _ => (Api::GetNominalsOfContinuousStates, &[fmi2OK]),
                };
                let got = unsafe {
                    match which {
                        0 => fmi2GetDerivatives(c, x.as_mut_ptr(), m),
                        1 => fmi2GetContinuousStates(c, x.as_mut_ptr(), m),
                        _ => fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), m),
                    }
                };
                let exp = self.expect(api, if m == n { ok } else { &[fmi2Error] });
                self.check(api, &exp, got, None)?;
                if got == fmi2OK {
                    prop_assert!(
                        x[..n].iter().all(|v| v.is_finite()),
                        "{} gave fmi2OK with {x:?}",
                        api.name()
                    );
                }
                Ok(())
            }
            Op::GetEventIndicators(dn) => {
                let nz = variables::event_indicator_count(kind);
                let m = (nz as isize + isize::from(*dn)).max(0) as usize;
                let mut z = vec![f64::NAN; nz + 1];
                let got = unsafe { fmi2GetEventIndicators(c, z.as_mut_ptr(), m) };
                // Indicators of states blown up by extreme values are refused with a Discard.
                let exp = self.expect(
                    Api::GetEventIndicators,
                    if m == nz {
                        &[fmi2OK, fmi2Discard]
                    } else {
                        &[fmi2Error]
                    },
                );
                self.check(Api::GetEventIndicators, &exp, got, None)?;
                if got == fmi2OK {
                    prop_assert!(z[..nz].iter().all(|v| v.is_finite()), "{z:?}");
                }
                Ok(())
            }
            Op::Switches => {
                // Friction and stops on where they are settable; a model without them refuses
                // the names (the calls go through the usual Set ops' checks).
                let Some(f_s) = named(kind, "slider.F_s") else {
                    return Ok(());
                };
                let index_of = |vr: u32| self.pool.iter().position(|p| *p == vr).unwrap() as u16;
                let reals = vec![
                    (index_of(f_s.vr), 5.0),
                    (index_of(named(kind, "slider.F_c").unwrap().vr), 3.0),
                    (index_of(named(kind, "slider.x_max").unwrap().vr), 2e-4),
                ];
                if !settable(f_s, self.state) {
                    return self.apply(&Op::SetReal(reals));
                }
                // Set exactly (not around the default, as SetReal's random values are).
                let vrs: Vec<u32> = reals.iter().map(|(i, _)| self.vr(*i)).collect();
                let vals: Vec<f64> = reals.iter().map(|(_, v)| *v).collect();
                let got = unsafe { fmi2SetReal(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) };
                // Refused when a random slider.F_s or F_c left them out of order.
                self.check(Api::SetReal, &[fmi2OK, fmi2Error], got, None)?;
                if got == fmi2OK {
                    self.apply(&Op::SetBoolean(2))?;
                }
                Ok(())
            }
            Op::Advance(v) => self.advance(*v),
            Op::Reinstantiate { guid: g, ty } => {
                let ki = ModelKind::ALL.iter().position(|k| *k == kind).unwrap();
                let new_kind = ModelKind::ALL[(ki + usize::from(*g == 1)) % ModelKind::ALL.len()];
                let guid_s = if *g == 2 {
                    "{not-a-guid}".to_string()
                } else {
                    guid(new_kind)
                };
                let valid = *g != 2 && (0..=1).contains(ty);
                // The new instance replaces the old one, which is freed first.
                let log = Box::<Log>::default();
                let cb = callbacks(&log);
                let gs = CString::new(guid_s).unwrap();
                let new = unsafe {
                    fmi2Instantiate(c"seq".as_ptr(), *ty, gs.as_ptr(), null(), &cb, 0, 0)
                };
                bump(self.counts, |c| c.calls += 1);
                let msgs = log.take();
                prop_assert_eq!(!new.is_null(), valid, "fmi2Instantiate: {:?}", msgs);
                if new.is_null() {
                    prop_assert!(logged(&msgs, fmi2Error, "fmi2Instantiate"));
                    return Ok(());
                }
                let fmu = Fmu {
                    c: new,
                    log,
                    kind: new_kind,
                };
                // Dropping the old Fmu frees its instance, and with it the FMU states it
                // handed out (an instance accepts only its own states).
                self.fmu = fmu;
                self.slots = [None; 3];
                self.me = *ty == fmi2ModelExchange;
                self.pool = pool(new_kind);
                self.reset_model();
                prop_assert_eq!(state_of(&self.fmu), State::Instantiated);
                Ok(())
            }
        }
    }

    /// The next call of the usual path for the state (`v` varies it).
    fn advance(&mut self, v: u8) -> R {
        use State::*;
        let index_of = |vr: u32| self.pool.iter().position(|p| *p == vr).unwrap() as u16;
        let inputs: Vec<u16> = rp_fmu::fmi2::description::variables(self.kind())
            .filter(|v| v.causality == Causality::Input)
            .map(|v| index_of(v.vr))
            .collect();
        let next = match self.state {
            // The external supply makes the voltage inputs count.
            // Friction and stops on: the run crosses their events.
            Instantiated | InitializationMode if v % 8 == 6 => Op::Switches,
            Instantiated | InitializationMode if v % 8 == 5 => {
                match named(self.kind(), "supply.mode") {
                    Some(m) => Op::SetInteger(vec![(index_of(m.vr), 4)]),
                    None => Op::EnterInit,
                }
            }
            // Absurd inputs: the next step fails.
            StepComplete | EventMode if v % 16 == 1 => {
                Op::SetReal(inputs.iter().map(|i| (*i, 1e308)).collect())
            }
            Instantiated if v.is_multiple_of(4) => Op::SetupExperiment {
                tol: Some(1e-6),
                start: 0.0,
                stop: (v.is_multiple_of(8)).then_some(0.05),
            },
            Instantiated => Op::EnterInit,
            InitializationMode => Op::ExitInit,
            StepComplete if v.is_multiple_of(16) => Op::Terminate,
            StepComplete => Op::DoStep { t: 0, h: v % 8 },
            EventMode if v.is_multiple_of(3) => Op::NewDiscreteStates,
            EventMode => Op::EnterContinuousTimeMode,
            ContinuousTimeMode => match v % 8 {
                0 => Op::EnterEventMode,
                1 => Op::CompletedIntegratorStep,
                2 | 3 => Op::GetVector { which: 0, dn: 0 },
                4 | 5 => Op::SetStates {
                    dn: 0,
                    r: f64::from(v % 7) - 3.0,
                },
                _ => Op::SetTime(sim_time(&self.fmu) + 1e-4),
            },
            StepFailed if v.is_multiple_of(2) => Op::Terminate,
            StepFailed | Terminated | Error => Op::Reset,
        };
        self.apply(&next)
    }

    /// Frees the saved states.
    fn finish(&mut self) -> R {
        for k in 0..3 {
            if let Some((mut p, _)) = self.slots[k].take() {
                let got = unsafe { fmi2FreeFMUstate(self.fmu.c, &mut p) };
                prop_assert_eq!(got, fmi2OK);
            }
        }
        Ok(())
    }
}

/// The model's value references, then garbage.
fn pool(kind: ModelKind) -> Vec<u32> {
    let mut v: Vec<u32> = rp_fmu::fmi2::description::variables(kind)
        .map(|v| v.vr)
        .collect();
    v.extend(garbage_vrs(kind));
    v
}

/// Runs `cases` random sequences of `len` calls; returns the counts.
pub fn run(cases: u32, len: std::ops::Range<usize>) -> Counts {
    let mut config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    // Reproducible by default; PROPTEST_RNG_SEED picks another seed.
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(0x00f3_1200_7e57);
    }
    let mut runner = TestRunner::new(config);
    let counts = Cell::new(Counts::default());
    let result = runner.run(&sequence(len), |(k, me, ops)| {
        let kind = ModelKind::ALL[k];
        let fmu = if me {
            Fmu::new_me(kind)
        } else {
            Fmu::new(kind)
        };
        let mut run = Run {
            fmu,
            me,
            state: State::Instantiated,
            t: 0.0,
            start: 0.0,
            stop: None,
            extreme: false,
            ends_moved: false,
            slots: [None; 3],
            pool: pool(kind),
            counts: &counts,
        };
        let mut outcome = Ok(());
        for op in &ops {
            outcome = run.apply(op);
            if outcome.is_err() {
                break;
            }
        }
        let freed = run.finish();
        bump(&counts, |c| c.sequences += 1);
        outcome.and(freed)
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    counts.take()
}
