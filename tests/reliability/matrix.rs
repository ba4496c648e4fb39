//! The bad-call matrix: every function that takes an instance, in every reachable state of both
//! interfaces of the three models, with good and bad arguments, generated from one table of
//! argument cases. Each case states the status its arguments deserve when the call is allowed at
//! all; the state table of [`crate::harness::allowed`] decides whether it is.

use crate::common::Fmu;
use crate::harness::*;
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::exports::*;
use rp_fmu::fmi2::instance::State;
use rp_fmu::variables::{Causality, ModelKind, Slot, Type, Variability, Variable};
use std::collections::BTreeMap;
use std::ptr::{null, null_mut};

/// Where a case runs.
pub struct Env {
    pub kind: ModelKind,
    pub state: State,
}

/// What a call gets to work with.
pub struct Ctx<'a> {
    pub fmu: &'a Fmu,
    pub kind: ModelKind,
    /// The simulation time when the call is made.
    pub t: f64,
    pub aux: &'a Aux,
}

type Verdict = Box<dyn Fn(&Env) -> Option<fmi2Status>>;
type Call = Box<dyn Fn(&Ctx) -> fmi2Status>;

/// One argument case of one function.
pub struct Case {
    pub api: Api,
    pub arg: String,
    /// The status if the call is allowed in the state; None: the case does not apply to the model.
    verdict: Verdict,
    /// The state after fmi2OK when it is not the state table's (fmi2SetFMUstate: the saved one).
    next_on_ok: Option<fn(bool) -> State>,
    call: Call,
}

impl Case {
    fn new(
        api: Api,
        arg: &str,
        verdict: impl Fn(&Env) -> Option<fmi2Status> + 'static,
        call: impl Fn(&Ctx) -> fmi2Status + 'static,
    ) -> Case {
        Case {
            api,
            arg: arg.to_string(),
            verdict: Box::new(verdict),
            next_on_ok: None,
            call: Box::new(call),
        }
    }
}

fn ok(_: &Env) -> Option<fmi2Status> {
    Some(fmi2OK)
}
fn err(_: &Env) -> Option<fmi2Status> {
    Some(fmi2Error)
}
/// Error, for models with a drive only.
fn motor_err(e: &Env) -> Option<fmi2Status> {
    has_motor(e.kind).then_some(fmi2Error)
}
/// Error, for models with an arm only.
fn beam_err(e: &Env) -> Option<fmi2Status> {
    has_arm(e.kind).then_some(fmi2Error)
}

/// Whether the model has the flexible arm (RPDrive and RPAxes carry its share as payload).
fn has_arm(kind: ModelKind) -> bool {
    !matches!(kind, ModelKind::RpDrive | ModelKind::RpAxes)
}
/// OK where the variable may be set in the state, else Error.
fn settable_verdict(
    pick: fn(ModelKind) -> Option<&'static Variable>,
) -> impl Fn(&Env) -> Option<fmi2Status> {
    move |e| {
        pick(e.kind).map(|v| {
            if settable(v, e.state) {
                fmi2OK
            } else {
                fmi2Error
            }
        })
    }
}

// -- The variables the cases use, per model ------------------------------------------------------

fn input(k: ModelKind) -> &'static Variable {
    find(k, |v| v.causality == Causality::Input).unwrap()
}
fn output(k: ModelKind) -> &'static Variable {
    find(k, |v| v.causality == Causality::Output).unwrap()
}
fn fixed_real(k: ModelKind) -> Option<&'static Variable> {
    named(k, if has_motor(k) { "motor.R" } else { "arm.zeta" })
}
fn fixed_real_value(k: ModelKind) -> f64 {
    if has_motor(k) {
        0.9
    } else {
        0.03
    }
}
fn tunable(k: ModelKind) -> Option<&'static Variable> {
    find(k, |v| {
        v.causality == Causality::Parameter && v.variability == Variability::Tunable
    })
}
fn int_param(k: ModelKind) -> Option<&'static Variable> {
    named(
        k,
        if has_motor(k) {
            "motor.p"
        } else {
            "arm.n_modes"
        },
    )
}
fn supply_mode(k: ModelKind) -> Option<&'static Variable> {
    named(k, "supply.mode")
}
fn screw_k(k: ModelKind) -> Option<&'static Variable> {
    named(k, "screw.K")
}
fn local_state(k: ModelKind) -> &'static Variable {
    find(k, |v| matches!(v.slot, Slot::State(_))).unwrap()
}
fn derivative(k: ModelKind) -> &'static Variable {
    find(k, |v| matches!(v.slot, Slot::Derivative(_))).unwrap()
}
/// A continuous state and its derivative (known and unknown of a Jacobian entry).
fn state_and_derivative(k: ModelKind) -> (u32, u32) {
    let d = derivative(k);
    let Slot::Derivative(i) = d.slot else {
        unreachable!()
    };
    let x = find(k, |v| rp_fmu::variables::state_index(v.slot) == Some(i)).unwrap();
    (x.vr, d.vr)
}
fn real_param(k: ModelKind) -> &'static Variable {
    find(k, |v| {
        v.causality == Causality::Parameter && v.ty == Type::Real
    })
    .unwrap()
}
fn vr_of(k: ModelKind, name: &str) -> u32 {
    named(k, name)
        .unwrap_or_else(|| panic!("{k:?} has no {name}"))
        .vr
}

// -- Shared objects: saved states of the same and of other instances ---------------------------

/// FMU states and serialized bytes for the FMU-state cases of one model and interface.
pub struct Aux {
    /// An instance of the same model and interface, whose states are not the case instance's.
    pub janitor: Fmu,
    /// A state of `janitor`: foreign to every case instance.
    pub snap_foreign: fmi2FMUstate,
    /// Serialized states saved in instantiated, initializationMode and while running; a case
    /// that needs one of its own deserializes them into the instance under test, because an
    /// instance accepts only the FMU states it handed out.
    pub bytes_instantiated: Vec<u8>,
    pub bytes_init: Vec<u8>,
    pub bytes: Vec<u8>,
    other_kind: Fmu,
    pub snap_other_kind: fmi2FMUstate,
    pub bytes_other_kind: Vec<u8>,
    other_iface: Fmu,
    pub snap_other_iface: fmi2FMUstate,
    pub bytes_other_iface: Vec<u8>,
}

impl Aux {
    pub fn new(kind: ModelKind, me: bool) -> Aux {
        let running = if me {
            State::EventMode
        } else {
            State::StepComplete
        };
        let janitor = reach(kind, me, State::Instantiated);
        let snap_foreign = get_state(&janitor);
        let bytes_instantiated = serialize(&janitor, snap_foreign);
        let a = reach(kind, me, State::InitializationMode);
        let s = get_state(&a);
        let bytes_init = serialize(&a, s);
        free_state(&a, s);
        let b = reach(kind, me, running);
        let s = get_state(&b);
        let bytes = serialize(&b, s);
        free_state(&b, s);
        let other = ModelKind::ALL
            [(ModelKind::ALL.iter().position(|k| *k == kind).unwrap() + 1) % ModelKind::ALL.len()];
        let other_kind = reach(other, me, State::Instantiated);
        let snap_other_kind = get_state(&other_kind);
        let bytes_other_kind = serialize(&other_kind, snap_other_kind);
        let other_iface = reach(kind, !me, State::Instantiated);
        let snap_other_iface = get_state(&other_iface);
        let bytes_other_iface = serialize(&other_iface, snap_other_iface);
        Aux {
            janitor,
            snap_foreign,
            bytes_instantiated,
            bytes_init,
            bytes,
            other_kind,
            snap_other_kind,
            bytes_other_kind,
            other_iface,
            snap_other_iface,
            bytes_other_iface,
        }
    }
}

/// A state of the case instance itself, from serialized bytes.
fn own(c: &Ctx, bytes: &[u8]) -> fmi2FMUstate {
    let (st, s) = deserialize(c.fmu, bytes);
    assert_eq!(st, fmi2OK, "deserializing a saved state");
    s
}

/// Frees a state of the case instance (a NULL one is no state).
fn free_own(c: &Ctx, s: fmi2FMUstate) {
    if !s.is_null() {
        free_state(c.fmu, s);
    }
}

impl Drop for Aux {
    fn drop(&mut self) {
        free_state(&self.janitor, self.snap_foreign);
        free_state(&self.other_kind, self.snap_other_kind);
        free_state(&self.other_iface, self.snap_other_iface);
    }
}

// -- The table -------------------------------------------------------------------------------------

/// GetReal of `vrs` that, when it succeeds, also checks every value is finite.
unsafe fn get_reals_finite(c: &Ctx, vrs: &[u32]) -> fmi2Status {
    let mut v = vec![f64::NAN; vrs.len()];
    let s = unsafe { fmi2GetReal(c.fmu.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
    if s == fmi2OK {
        assert!(
            v.iter().all(|x| x.is_finite()),
            "fmi2GetReal gave fmi2OK with {v:?}"
        );
    }
    s
}

fn set_real(c: &Ctx, vr: u32, v: f64) -> fmi2Status {
    unsafe { fmi2SetReal(c.fmu.c, &vr, 1, &v) }
}

fn set_int(c: &Ctx, vr: u32, v: i32) -> fmi2Status {
    unsafe { fmi2SetInteger(c.fmu.c, &vr, 1, &v) }
}

/// A byte buffer `bytes` handed to fmi2DeSerializeFMUstate; a state it creates is freed.
fn deser(c: &Ctx, bytes: &[u8]) -> fmi2Status {
    let (s, state) = deserialize(c.fmu, bytes);
    if s != fmi2OK {
        assert!(state.is_null(), "a refused state was still handed out");
    }
    free_own(c, state);
    s
}

/// The argument cases of every function.
pub fn cases() -> Vec<Case> {
    let mut v: Vec<Case> = Vec::new();
    macro_rules! case {
        ($api:ident, $arg:expr, $verdict:expr, |$c:ident| $body:block) => {
            #[allow(unused_unsafe)]
            v.push(Case::new(
                Api::$api,
                $arg,
                $verdict,
                move |$c: &Ctx| unsafe { $body },
            ))
        };
    }

    // fmi2SetDebugLogging
    case!(SetDebugLogging, "on, every category", ok, |c| {
        fmi2SetDebugLogging(c.fmu.c, 1, 0, null())
    });
    case!(SetDebugLogging, "off, every category", ok, |c| {
        fmi2SetDebugLogging(c.fmu.c, 0, 0, null())
    });
    case!(SetDebugLogging, "on, logCalls and logSolver", ok, |c| {
        let cats = [c"logCalls".as_ptr(), c"logSolver".as_ptr()];
        fmi2SetDebugLogging(c.fmu.c, 1, 2, cats.as_ptr())
    });
    case!(SetDebugLogging, "off, logStatusError", ok, |c| {
        let cats = [c"logStatusError".as_ptr()];
        fmi2SetDebugLogging(c.fmu.c, 0, 1, cats.as_ptr())
    });
    case!(SetDebugLogging, "on, logAll", ok, |c| {
        let cats = [c"logAll".as_ptr()];
        fmi2SetDebugLogging(c.fmu.c, 1, 1, cats.as_ptr())
    });
    case!(SetDebugLogging, "unknown category", err, |c| {
        let cats = [c"logCalls".as_ptr(), c"noSuchCategory".as_ptr()];
        fmi2SetDebugLogging(c.fmu.c, 1, 2, cats.as_ptr())
    });
    case!(
        SetDebugLogging,
        "printf directives as a category",
        err,
        |c| {
            let cats = [c"%s%n%x%%".as_ptr()];
            fmi2SetDebugLogging(c.fmu.c, 1, 1, cats.as_ptr())
        }
    );
    case!(SetDebugLogging, "categories NULL, n = 2", err, |c| {
        fmi2SetDebugLogging(c.fmu.c, 1, 2, null())
    });
    case!(SetDebugLogging, "a NULL category", err, |c| {
        let cats = [c"logCalls".as_ptr(), null()];
        fmi2SetDebugLogging(c.fmu.c, 1, 2, cats.as_ptr())
    });
    case!(SetDebugLogging, "a category that is not UTF-8", err, |c| {
        let cats = [c"log\xff\xfe".as_ptr()];
        fmi2SetDebugLogging(c.fmu.c, 1, 1, cats.as_ptr())
    });

    // fmi2SetupExperiment (toleranceDefined, tolerance, start, stopDefined, stop)
    let setups: [(&str, i32, f64, f64, i32, f64, fmi2Status); 16] = [
        (
            "tolerance 1e-6, start 0, no stop",
            1,
            1e-6,
            0.0,
            0,
            0.0,
            fmi2OK,
        ),
        (
            "no tolerance (NaN ignored), stop 1",
            0,
            f64::NAN,
            0.0,
            1,
            1.0,
            fmi2OK,
        ),
        (
            "no stop time (NaN ignored)",
            1,
            1e-4,
            0.0,
            0,
            f64::NAN,
            fmi2OK,
        ),
        ("start 1e300", 1, 1e-6, 1e300, 0, 0.0, fmi2OK),
        ("negative start", 1, 1e-6, -5.0, 1, -1.0, fmi2OK),
        ("stop = start", 1, 1e-6, 2.0, 1, 2.0, fmi2OK),
        ("tolerance NaN", 1, f64::NAN, 0.0, 0, 0.0, fmi2Error),
        ("tolerance 0", 1, 0.0, 0.0, 0, 0.0, fmi2Error),
        ("tolerance -1", 1, -1.0, 0.0, 0, 0.0, fmi2Error),
        ("tolerance 1", 1, 1.0, 0.0, 0, 0.0, fmi2Error),
        ("tolerance inf", 1, f64::INFINITY, 0.0, 0, 0.0, fmi2Error),
        ("start NaN", 1, 1e-6, f64::NAN, 0, 0.0, fmi2Error),
        ("start -inf", 1, 1e-6, f64::NEG_INFINITY, 0, 0.0, fmi2Error),
        ("stop before start", 1, 1e-6, 1.0, 1, 0.5, fmi2Error),
        ("stop NaN", 1, 1e-6, 0.0, 1, f64::NAN, fmi2Error),
        ("stop inf", 1, 1e-6, 0.0, 1, f64::INFINITY, fmi2Error),
    ];
    for (arg, td, tol, start, sd, stop, status) in setups {
        case!(SetupExperiment, arg, move |_| Some(status), |c| {
            fmi2SetupExperiment(c.fmu.c, td, tol, start, sd, stop)
        });
    }

    case!(EnterInitializationMode, "", ok, |c| {
        fmi2EnterInitializationMode(c.fmu.c)
    });
    case!(ExitInitializationMode, "", ok, |c| {
        fmi2ExitInitializationMode(c.fmu.c)
    });
    case!(Terminate, "", ok, |c| { fmi2Terminate(c.fmu.c) });
    case!(Reset, "", ok, |c| { fmi2Reset(c.fmu.c) });

    // fmi2GetReal
    case!(GetReal, "every output (all finite)", ok, |c| {
        get_reals_finite(c, &outputs(c.kind))
    });
    // stepFailed is reached with supply.u_a = 1e308, which makes der(motor.i_a) infinite: a
    // value that is not finite is refused with fmi2Discard, never handed out with fmi2OK.
    let finite_or_discard = |e: &Env| {
        Some(
            if e.state == State::StepFailed && e.kind != ModelKind::FlexibleArm {
                fmi2Discard
            } else {
                fmi2OK
            },
        )
    };
    case!(GetReal, "every Real variable", finite_or_discard, |c| {
        let vrs = reals(c.kind);
        let mut out = vec![0.0; vrs.len()];
        fmi2GetReal(c.fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
    });
    case!(GetReal, "nvr = 0, NULL arrays", ok, |c| {
        fmi2GetReal(c.fmu.c, null(), 0, null_mut())
    });
    case!(GetReal, "vr NULL, nvr = 2", err, |c| {
        let mut out = [0.0; 2];
        fmi2GetReal(c.fmu.c, null(), 2, out.as_mut_ptr())
    });
    case!(GetReal, "value NULL, nvr = 1", err, |c| {
        fmi2GetReal(c.fmu.c, &output(c.kind).vr, 1, null_mut())
    });
    for (i, arg) in [
        "unknown vr 99999",
        "vr u32::MAX",
        "vr 1000000",
        "vr 299",
        "vr of another model",
    ]
    .into_iter()
    .enumerate()
    {
        case!(GetReal, arg, err, |c| {
            get_reals_finite(c, &[garbage_vrs(c.kind)[i]])
        });
    }
    case!(GetReal, "Integer vr (wrong type)", err, |c| {
        get_reals_finite(c, &[int_param(c.kind).unwrap().vr])
    });
    v.push(Case::new(
        Api::GetReal,
        "Enumeration vr supply.mode (wrong type)",
        motor_err,
        |c| unsafe { get_reals_finite(c, &[vr_of(c.kind, "supply.mode")]) },
    ));
    case!(GetReal, "a good vr, then an unknown one", err, |c| {
        get_reals_finite(c, &[output(c.kind).vr, 99_999])
    });
    case!(GetReal, "nvr impossible (usize::MAX / 4)", err, |c| {
        let vr = [output(c.kind).vr];
        let mut out = [0.0];
        fmi2GetReal(c.fmu.c, vr.as_ptr(), usize::MAX / 4, out.as_mut_ptr())
    });

    // fmi2GetInteger
    case!(
        GetInteger,
        "every Integer and Enumeration variable",
        ok,
        |c| {
            let vrs = ints(c.kind);
            let mut out = vec![-1; vrs.len()];
            let s = fmi2GetInteger(c.fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
            if s == fmi2OK {
                // Enumerations start at 1; the Integers at 0 (servo.delay, encoder.bits).
                assert!(out.iter().all(|v| *v >= 0), "{out:?}");
            }
            s
        }
    );
    case!(GetInteger, "nvr = 0, NULL arrays", ok, |c| {
        fmi2GetInteger(c.fmu.c, null(), 0, null_mut())
    });
    case!(GetInteger, "Real vr (wrong type)", err, |c| {
        let mut out = 0;
        fmi2GetInteger(c.fmu.c, &output(c.kind).vr, 1, &mut out)
    });
    case!(GetInteger, "unknown vr", err, |c| {
        let mut out = 0;
        fmi2GetInteger(c.fmu.c, &99_999, 1, &mut out)
    });
    case!(GetInteger, "vr NULL, nvr = 1", err, |c| {
        let mut out = 0;
        fmi2GetInteger(c.fmu.c, null(), 1, &mut out)
    });
    case!(GetInteger, "value NULL, nvr = 1", err, |c| {
        fmi2GetInteger(c.fmu.c, &int_param(c.kind).unwrap().vr, 1, null_mut())
    });
    case!(GetInteger, "nvr impossible (usize::MAX / 2)", err, |c| {
        let mut out = [0];
        fmi2GetInteger(
            c.fmu.c,
            &int_param(c.kind).unwrap().vr,
            usize::MAX / 2,
            out.as_mut_ptr(),
        )
    });

    // fmi2GetBoolean (slider.stuck, rot.frame.stuck, slider.stops), fmi2GetString (none).
    v.push(Case::new(
        Api::GetBoolean,
        "slider.stuck and slider.stops (false: no friction, no stops)",
        |e| has_motor(e.kind).then_some(fmi2OK),
        |c| {
            let vrs = [vr_of(c.kind, "slider.stuck"), vr_of(c.kind, "slider.stops")];
            let mut b = [-1; 2];
            let s = unsafe { fmi2GetBoolean(c.fmu.c, vrs.as_ptr(), 2, b.as_mut_ptr()) };
            if s == fmi2OK {
                assert_eq!(b, [fmi2False; 2]);
            }
            s
        },
    ));
    case!(GetBoolean, "nvr = 0, NULL arrays", ok, |c| {
        fmi2GetBoolean(c.fmu.c, null(), 0, null_mut())
    });
    case!(GetBoolean, "a Real vr", err, |c| {
        let mut b = 0;
        fmi2GetBoolean(c.fmu.c, &output(c.kind).vr, 1, &mut b)
    });
    case!(GetBoolean, "an Integer vr", err, |c| {
        let mut b = 0;
        fmi2GetBoolean(c.fmu.c, &int_param(c.kind).unwrap().vr, 1, &mut b)
    });
    case!(GetBoolean, "vr NULL, nvr = 1", err, |c| {
        let mut b = 0;
        fmi2GetBoolean(c.fmu.c, null(), 1, &mut b)
    });
    case!(GetBoolean, "value NULL, nvr = 1", err, |c| {
        fmi2GetBoolean(c.fmu.c, &0, 1, null_mut())
    });
    case!(GetString, "nvr = 0, NULL arrays", ok, |c| {
        fmi2GetString(c.fmu.c, null(), 0, null_mut())
    });
    case!(GetString, "a Real vr", err, |c| {
        let mut s: fmi2String = null();
        fmi2GetString(c.fmu.c, &output(c.kind).vr, 1, &mut s)
    });
    case!(GetString, "vr 0 (time)", err, |c| {
        let mut s: fmi2String = null();
        fmi2GetString(c.fmu.c, &0, 1, &mut s)
    });
    case!(GetString, "vr NULL, nvr = 1", err, |c| {
        let mut s: fmi2String = null();
        fmi2GetString(c.fmu.c, null(), 1, &mut s)
    });
    case!(GetString, "value NULL, nvr = 1", err, |c| {
        fmi2GetString(c.fmu.c, &0, 1, null_mut())
    });

    // fmi2SetReal
    for (arg, value, status) in [
        ("input = 1", 1.0, fmi2OK),
        ("input = 1e308", 1e308, fmi2OK),
        ("input = -0", -0.0, fmi2OK),
        ("input NaN", f64::NAN, fmi2Error),
        ("input +inf", f64::INFINITY, fmi2Error),
        ("input -inf", f64::NEG_INFINITY, fmi2Error),
    ] {
        case!(SetReal, arg, move |_| Some(status), |c| {
            set_real(c, input(c.kind).vr, value)
        });
    }
    v.push(Case::new(
        Api::SetReal,
        "fixed parameter, valid value",
        settable_verdict(fixed_real),
        |c| set_real(c, fixed_real(c.kind).unwrap().vr, fixed_real_value(c.kind)),
    ));
    v.push(Case::new(
        Api::SetReal,
        "fixed parameter NaN",
        |e| fixed_real(e.kind).map(|_| fmi2Error),
        |c| set_real(c, fixed_real(c.kind).unwrap().vr, f64::NAN),
    ));
    v.push(Case::new(
        Api::SetReal,
        "tunable supply.f = 35",
        settable_verdict(tunable),
        |c| set_real(c, tunable(c.kind).unwrap().vr, 35.0),
    ));
    v.push(Case::new(
        Api::SetReal,
        "tunable supply.f = 1e300",
        settable_verdict(tunable),
        |c| set_real(c, tunable(c.kind).unwrap().vr, 1e300),
    ));
    v.push(Case::new(
        Api::SetReal,
        "absurd: screw.K = 1e12",
        settable_verdict(screw_k),
        |c| set_real(c, vr_of(c.kind, "screw.K"), 1e12),
    ));
    for (arg, name, value) in [
        ("negative mass slider.m = -1", "slider.m", -1.0),
        ("zero inductance motor.L = 0", "motor.L", 0.0),
        ("L - M = 0 (motor.M = motor.L)", "motor.M", 0.0),
        ("negative supply.k_U (tunable)", "supply.k_U", -1.0),
        ("zero screw.K", "screw.K", 0.0),
        ("negative supply.t_ramp", "supply.t_ramp", -0.1),
        ("negative servo.f_speed", "servo.f_speed", -10.0),
        ("zero servo.f_current", "servo.f_current", 0.0),
        ("a move with servo.v_max = 0", "servo.v_max", 0.0),
        ("zero servo.j_max", "servo.j_max", 0.0),
        ("servo.k_ff = 2 (above 1)", "servo.k_ff", 2.0),
        ("zero inverter.U_dc", "inverter.U_dc", 0.0),
        ("negative servo.shaper_f", "servo.shaper_f", -1.0),
        ("negative inverter.t_dead", "inverter.t_dead", -2e-6),
        (
            "inverter.t_dead over a tenth of the PWM period",
            "inverter.t_dead",
            1e-4,
        ),
        (
            "flux harmonic motor.psi_5 = 0.31 (above 0.3)",
            "motor.psi_5",
            0.31,
        ),
        ("flux harmonic motor.psi_7 = -0.5", "motor.psi_7", -0.5),
        ("negative cogging motor.T_cog", "motor.T_cog", -0.01),
        ("zero inverter.f_sw", "inverter.f_sw", 0.0),
        ("zero inverter.i_band", "inverter.i_band", 0.0),
        (
            "sensor offset servo.i_offset_a above servo.i_max",
            "servo.i_offset_a",
            20.0,
        ),
        (
            "sensor gain error servo.i_gain_b = 0.6",
            "servo.i_gain_b",
            0.6,
        ),
    ] {
        v.push(Case::new(Api::SetReal, arg, motor_err, move |c| {
            // L - M = 0 exactly, whatever the default L is.
            let value = if name == "motor.M" {
                named(c.kind, "motor.L").and_then(|l| l.start()).unwrap()
            } else {
                value
            };
            set_real(c, vr_of(c.kind, name), value)
        }));
    }
    for (arg, name, value) in [
        ("negative density arm.rho = -1", "arm.rho", -1.0),
        ("zero arm.E", "arm.E", 0.0),
        ("damping arm.zeta = 1", "arm.zeta", 1.0),
        ("negative arm.length", "arm.length", -0.5),
    ] {
        v.push(Case::new(Api::SetReal, arg, beam_err, move |c| {
            set_real(c, vr_of(c.kind, name), value)
        }));
    }
    // Friction and stops: each limit refused at the set, naming it.
    for (arg, name, value) in [
        ("slider.F_c above slider.F_s", "slider.F_c", 30.0),
        ("negative slider.F_s", "slider.F_s", -1.0),
        ("zero slider.v_s", "slider.v_s", 0.0),
        ("negative slider.k_stop", "slider.k_stop", -1e6),
        ("negative slider.d_stop", "slider.d_stop", -1.0),
    ] {
        v.push(Case::new(Api::SetReal, arg, motor_err, move |c| {
            set_real(c, vr_of(c.kind, name), value)
        }));
    }
    for (arg, name, value) in [
        ("rot.frame.T_c above rot.frame.T_s", "rot.frame.T_c", 1.0),
        ("zero rot.frame.omega_s", "rot.frame.omega_s", 0.0),
    ] {
        v.push(Case::new(
            Api::SetReal,
            arg,
            |e| named(e.kind, "rot.frame.T_c").map(|_| fmi2Error),
            move |c| set_real(c, vr_of(c.kind, name), value),
        ));
    }
    v.push(Case::new(
        Api::SetReal,
        "friction slider.F_s = 25 (the static friction of physics.md)",
        settable_verdict(|k| named(k, "slider.F_s")),
        |c| set_real(c, vr_of(c.kind, "slider.F_s"), 25.0),
    ));
    case!(SetReal, "an output", err, |c| {
        set_real(c, output(c.kind).vr, 1.0)
    });
    v.push(Case::new(
        Api::SetReal,
        "a calculated parameter",
        |e| has_arm(e.kind).then_some(fmi2Error),
        |c| set_real(c, vr_of(c.kind, "arm.m"), 1.0),
    ));
    case!(SetReal, "the independent variable time", err, |c| {
        set_real(c, 0, 1.0)
    });
    case!(SetReal, "a local continuous state", err, |c| {
        set_real(c, local_state(c.kind).vr, 0.0)
    });
    case!(SetReal, "a state derivative", err, |c| {
        set_real(c, derivative(c.kind).vr, 0.0)
    });
    case!(SetReal, "unknown vr", err, |c| { set_real(c, 99_999, 1.0) });
    case!(SetReal, "vr of another model", err, |c| {
        set_real(c, foreign_vr(c.kind), 1.0)
    });
    case!(SetReal, "Integer vr (wrong type)", err, |c| {
        set_real(c, int_param(c.kind).unwrap().vr, 2.0)
    });
    case!(SetReal, "nvr = 0, NULL arrays", ok, |c| {
        fmi2SetReal(c.fmu.c, null(), 0, null())
    });
    case!(SetReal, "value NULL, nvr = 1", err, |c| {
        fmi2SetReal(c.fmu.c, &input(c.kind).vr, 1, null())
    });
    case!(SetReal, "vr NULL, nvr = 1", err, |c| {
        fmi2SetReal(c.fmu.c, null(), 1, &1.0)
    });
    case!(
        SetReal,
        "valid input, then NaN (all or nothing)",
        err,
        |c| {
            let vrs = [input(c.kind).vr, input(c.kind).vr];
            let vals = [2.0, f64::NAN];
            fmi2SetReal(c.fmu.c, vrs.as_ptr(), 2, vals.as_ptr())
        }
    );

    // fmi2SetInteger
    v.push(Case::new(
        Api::SetInteger,
        "pole pairs / mode count = 2",
        settable_verdict(int_param),
        |c| set_int(c, int_param(c.kind).unwrap().vr, 2),
    ));
    v.push(Case::new(
        Api::SetInteger,
        "supply.mode = 4 (external)",
        settable_verdict(supply_mode),
        |c| set_int(c, vr_of(c.kind, "supply.mode"), 4),
    ));
    v.push(Case::new(
        Api::SetInteger,
        "supply.mode = 5 (servo)",
        settable_verdict(supply_mode),
        |c| set_int(c, vr_of(c.kind, "supply.mode"), 5),
    ));
    for (arg, name, value) in [
        ("servo.shaper = 4", "servo.shaper", 4),
        ("servo.profile = 0", "servo.profile", 0),
        ("servo.control = 9", "servo.control", 9),
        ("motor.p = 0", "motor.p", 0),
        ("motor.p = 65", "motor.p", 65),
        ("motor.p = i32::MIN", "motor.p", i32::MIN),
        ("motor.n_cog = 0", "motor.n_cog", 0),
        ("motor.n_cog = 1001", "motor.n_cog", 1001),
        ("supply.mode = 0", "supply.mode", 0),
        ("supply.mode = 9", "supply.mode", 9),
    ] {
        v.push(Case::new(Api::SetInteger, arg, motor_err, move |c| {
            set_int(c, vr_of(c.kind, name), value)
        }));
    }
    for (arg, value) in [("arm.n_modes = 0", 0), ("arm.n_modes = 99", 99)] {
        v.push(Case::new(Api::SetInteger, arg, beam_err, move |c| {
            set_int(c, vr_of(c.kind, "arm.n_modes"), value)
        }));
    }
    case!(SetInteger, "Real vr (wrong type)", err, |c| {
        set_int(c, input(c.kind).vr, 1)
    });
    case!(SetInteger, "unknown vr", err, |c| {
        set_int(c, u32::MAX, 1)
    });
    case!(SetInteger, "nvr = 0, NULL arrays", ok, |c| {
        fmi2SetInteger(c.fmu.c, null(), 0, null())
    });
    case!(SetInteger, "value NULL, nvr = 1", err, |c| {
        fmi2SetInteger(c.fmu.c, &int_param(c.kind).unwrap().vr, 1, null())
    });

    // fmi2SetBoolean, fmi2SetString
    v.push(Case::new(
        Api::SetBoolean,
        "slider.stops = true",
        settable_verdict(|k| named(k, "slider.stops")),
        |c| unsafe { fmi2SetBoolean(c.fmu.c, &vr_of(c.kind, "slider.stops"), 1, &fmi2True) },
    ));
    v.push(Case::new(
        Api::SetBoolean,
        "slider.stops = true with slider.x_min above slider.x_max",
        motor_err,
        |c| {
            // Accepted while the stops are off (where fixed parameters may be set at all).
            set_real(c, vr_of(c.kind, "slider.x_min"), 0.2);
            unsafe { fmi2SetBoolean(c.fmu.c, &vr_of(c.kind, "slider.stops"), 1, &fmi2True) }
        },
    ));
    case!(SetBoolean, "an output (slider.stuck)", motor_err, |c| {
        fmi2SetBoolean(c.fmu.c, &vr_of(c.kind, "slider.stuck"), 1, &fmi2True)
    });
    case!(SetBoolean, "nvr = 0, NULL arrays", ok, |c| {
        fmi2SetBoolean(c.fmu.c, null(), 0, null())
    });
    case!(SetBoolean, "a Real input", err, |c| {
        fmi2SetBoolean(c.fmu.c, &input(c.kind).vr, 1, &fmi2True)
    });
    case!(SetBoolean, "vr NULL, nvr = 1", err, |c| {
        fmi2SetBoolean(c.fmu.c, null(), 1, &fmi2True)
    });
    case!(SetBoolean, "value NULL, nvr = 1", err, |c| {
        fmi2SetBoolean(c.fmu.c, &input(c.kind).vr, 1, null())
    });
    case!(SetString, "nvr = 0, NULL arrays", ok, |c| {
        fmi2SetString(c.fmu.c, null(), 0, null())
    });
    case!(SetString, "a Real input", err, |c| {
        let s = [c"1.0".as_ptr()];
        fmi2SetString(c.fmu.c, &input(c.kind).vr, 1, s.as_ptr())
    });
    case!(SetString, "vr NULL, nvr = 1", err, |c| {
        let s = [c"x".as_ptr()];
        fmi2SetString(c.fmu.c, null(), 1, s.as_ptr())
    });
    case!(SetString, "value NULL, nvr = 1", err, |c| {
        fmi2SetString(c.fmu.c, &0, 1, null())
    });

    // fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate
    case!(GetFMUstate, "a new state", ok, |c| {
        let mut s: fmi2FMUstate = null_mut();
        let st = fmi2GetFMUstate(c.fmu.c, &mut s);
        assert_eq!(st == fmi2OK, !s.is_null());
        free_own(c, s);
        st
    });
    case!(GetFMUstate, "into an existing state", ok, |c| {
        let mut s = own(c, &c.aux.bytes);
        let before = s;
        let st = fmi2GetFMUstate(c.fmu.c, &mut s);
        assert_eq!(s, before, "an existing state is overwritten in place");
        free_own(c, s);
        st
    });
    case!(
        GetFMUstate,
        "into an existing state of another instance",
        err,
        |c| {
            let mut s = c.aux.snap_foreign;
            let st = fmi2GetFMUstate(c.fmu.c, &mut s);
            assert_eq!(s, c.aux.snap_foreign, "a foreign state is left alone");
            st
        }
    );
    case!(
        GetFMUstate,
        "into an existing state of another model",
        err,
        |c| {
            let mut s = c.aux.snap_other_kind;
            fmi2GetFMUstate(c.fmu.c, &mut s)
        }
    );
    case!(GetFMUstate, "out-pointer NULL", err, |c| {
        fmi2GetFMUstate(c.fmu.c, null_mut())
    });
    type Restore = (&'static str, fn(&Aux) -> &[u8], fn(bool) -> State);
    let restores: [Restore; 3] = [
        (
            "saved in instantiated",
            |a| &a.bytes_instantiated,
            |_| State::Instantiated,
        ),
        (
            "saved in initializationMode",
            |a| &a.bytes_init,
            |_| State::InitializationMode,
        ),
        (
            "saved while running",
            |a| &a.bytes,
            |me| {
                if me {
                    State::EventMode
                } else {
                    State::StepComplete
                }
            },
        ),
    ];
    for (arg, pick, next) in restores {
        let mut case = Case::new(Api::SetFMUstate, arg, ok, move |c| unsafe {
            let s = own(c, pick(c.aux));
            let st = fmi2SetFMUstate(c.fmu.c, s);
            free_own(c, s);
            st
        });
        case.next_on_ok = Some(next);
        v.push(case);
    }
    case!(SetFMUstate, "NULL", err, |c| {
        fmi2SetFMUstate(c.fmu.c, null_mut())
    });
    case!(SetFMUstate, "a state of another instance", err, |c| {
        fmi2SetFMUstate(c.fmu.c, c.aux.snap_foreign)
    });
    case!(SetFMUstate, "a state of another model", err, |c| {
        fmi2SetFMUstate(c.fmu.c, c.aux.snap_other_kind)
    });
    case!(SetFMUstate, "a state of the other interface", err, |c| {
        fmi2SetFMUstate(c.fmu.c, c.aux.snap_other_iface)
    });
    case!(FreeFMUstate, "a state", ok, |c| {
        let mut s = own(c, &c.aux.bytes);
        let st = fmi2FreeFMUstate(c.fmu.c, &mut s);
        if st == fmi2OK {
            assert!(s.is_null(), "a freed state's pointer is cleared");
        }
        free_own(c, s);
        st
    });
    case!(FreeFMUstate, "a state of another instance", err, |c| {
        let mut s = c.aux.snap_foreign;
        fmi2FreeFMUstate(c.fmu.c, &mut s)
    });
    case!(FreeFMUstate, "pointer to NULL", ok, |c| {
        let mut s: fmi2FMUstate = null_mut();
        fmi2FreeFMUstate(c.fmu.c, &mut s)
    });
    case!(FreeFMUstate, "NULL pointer", err, |c| {
        fmi2FreeFMUstate(c.fmu.c, null_mut())
    });

    // Serialization
    case!(SerializedFMUstateSize, "a state", ok, |c| {
        let mut n = 0;
        let s = own(c, &c.aux.bytes);
        let st = fmi2SerializedFMUstateSize(c.fmu.c, s, &mut n);
        free_own(c, s);
        if st == fmi2OK {
            assert_eq!(n, c.aux.bytes.len());
        }
        st
    });
    case!(
        SerializedFMUstateSize,
        "a state of another model",
        err,
        |c| {
            let mut n = 0;
            fmi2SerializedFMUstateSize(c.fmu.c, c.aux.snap_other_kind, &mut n)
        }
    );
    case!(SerializedFMUstateSize, "NULL state", err, |c| {
        let mut n = 0;
        fmi2SerializedFMUstateSize(c.fmu.c, null_mut(), &mut n)
    });
    case!(SerializedFMUstateSize, "NULL size", err, |c| {
        let s = own(c, &c.aux.bytes);
        let st = fmi2SerializedFMUstateSize(c.fmu.c, s, null_mut());
        free_own(c, s);
        st
    });
    for (arg, delta, status) in [
        ("exact size", 0isize, fmi2OK),
        ("buffer one byte short", -1, fmi2Error),
        ("buffer one byte long", 1, fmi2Error),
    ] {
        case!(SerializeFMUstate, arg, move |_| Some(status), |c| {
            let n = (c.aux.bytes.len() as isize + delta) as usize;
            let mut buf = vec![0u8; n];
            let s = own(c, &c.aux.bytes);
            let st = fmi2SerializeFMUstate(c.fmu.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n);
            free_own(c, s);
            if st == fmi2OK {
                assert_eq!(buf, c.aux.bytes, "serialization is deterministic");
            }
            st
        });
    }
    case!(SerializeFMUstate, "size 0, NULL buffer", err, |c| {
        let s = own(c, &c.aux.bytes);
        let st = fmi2SerializeFMUstate(c.fmu.c, s, null_mut(), 0);
        free_own(c, s);
        st
    });
    case!(SerializeFMUstate, "NULL buffer, right size", err, |c| {
        let s = own(c, &c.aux.bytes);
        let st = fmi2SerializeFMUstate(c.fmu.c, s, null_mut(), c.aux.bytes.len());
        free_own(c, s);
        st
    });
    case!(SerializeFMUstate, "NULL state", err, |c| {
        let mut buf = vec![0u8; 16];
        fmi2SerializeFMUstate(c.fmu.c, null_mut(), buf.as_mut_ptr() as *mut fmi2Byte, 16)
    });
    case!(DeSerializeFMUstate, "a state of this model", ok, |c| {
        deser(c, &c.aux.bytes)
    });
    case!(DeSerializeFMUstate, "into an existing state", ok, |c| {
        let mut s = own(c, &c.aux.bytes_init);
        let b = &c.aux.bytes;
        let st = fmi2DeSerializeFMUstate(c.fmu.c, b.as_ptr() as *const fmi2Byte, b.len(), &mut s);
        free_own(c, s);
        st
    });
    for (arg, cut) in [
        ("truncated to 0 bytes", 0usize),
        ("truncated to 1 byte", 1),
        ("truncated to 8 bytes", 8),
        ("truncated to 22 bytes", 22),
        ("truncated to the header", 1000),
        ("truncated to half", 2000),
        ("truncated by 1 byte", 3000),
        ("truncated by 8 bytes (no checksum)", 4000),
    ] {
        case!(DeSerializeFMUstate, arg, err, |c| {
            let b = &c.aux.bytes;
            let n = match cut {
                1000 => payload_offset(b),
                2000 => b.len() / 2,
                3000 => b.len() - 1,
                4000 => b.len() - 8,
                n => n,
            };
            deser(c, &b[..n])
        });
    }
    case!(DeSerializeFMUstate, "one byte appended", err, |c| {
        let mut b = c.aux.bytes.clone();
        b.push(0);
        deser(c, &b)
    });
    for k in 0..8usize {
        case!(
            DeSerializeFMUstate,
            &format!("a bit flipped at {k}/8 of the length"),
            err,
            |c| {
                let mut b = c.aux.bytes.clone();
                let i = k * b.len() / 8 + 3;
                b[i] ^= 0x04;
                deser(c, &b)
            }
        );
    }
    case!(DeSerializeFMUstate, "random bytes", err, |c| {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        let b: Vec<u8> = (0..c.aux.bytes.len()).map(|_| r.next() as u8).collect();
        deser(c, &b)
    });
    case!(
        DeSerializeFMUstate,
        "random payload in a valid frame",
        err,
        |c| {
            let mut r = Rng(0x1234_5678_9abc_def1);
            let mut b = c.aux.bytes.clone();
            let p = payload_offset(&b);
            let n = b.len() - 8;
            for x in &mut b[p..n] {
                *x = r.next() as u8;
            }
            deser(c, &reseal(b))
        }
    );
    case!(
        DeSerializeFMUstate,
        "instance state byte 99, resealed",
        err,
        |c| {
            let mut b = c.aux.bytes.clone();
            let p = payload_offset(&b);
            b[p] = 99;
            deser(c, &reseal(b))
        }
    );
    case!(
        DeSerializeFMUstate,
        "payload length off by one, resealed",
        err,
        |c| {
            let mut b = c.aux.bytes.clone();
            let p = payload_offset(&b) - 8;
            b[p] = b[p].wrapping_add(1);
            deser(c, &reseal(b))
        }
    );
    case!(
        DeSerializeFMUstate,
        "the next format version, resealed",
        err,
        |c| {
            let mut b = c.aux.bytes.clone();
            b[8] = b[8].wrapping_add(1);
            deser(c, &reseal(b))
        }
    );
    case!(DeSerializeFMUstate, "bad magic, resealed", err, |c| {
        let mut b = c.aux.bytes.clone();
        b[0] = b'X';
        deser(c, &reseal(b))
    });
    case!(DeSerializeFMUstate, "a state of another model", err, |c| {
        deser(c, &c.aux.bytes_other_kind)
    });
    case!(
        DeSerializeFMUstate,
        "a state of the other interface",
        err,
        |c| { deser(c, &c.aux.bytes_other_iface) }
    );
    case!(DeSerializeFMUstate, "NULL bytes, size > 0", err, |c| {
        let mut s: fmi2FMUstate = null_mut();
        fmi2DeSerializeFMUstate(c.fmu.c, null(), 100, &mut s)
    });
    case!(DeSerializeFMUstate, "NULL out-pointer", err, |c| {
        let b = &c.aux.bytes;
        fmi2DeSerializeFMUstate(c.fmu.c, b.as_ptr() as *const fmi2Byte, b.len(), null_mut())
    });

    // fmi2GetDirectionalDerivative
    case!(GetDirectionalDerivative, "d output / d input", ok, |c| {
        let (u, k) = (output(c.kind).vr, input(c.kind).vr);
        let mut d = f64::NAN;
        fmi2GetDirectionalDerivative(c.fmu.c, &u, 1, &k, 1, &1.0, &mut d)
    });
    case!(GetDirectionalDerivative, "d der(x) / d x", ok, |c| {
        let (x, dx) = state_and_derivative(c.kind);
        let mut d = f64::NAN;
        let st = fmi2GetDirectionalDerivative(c.fmu.c, &dx, 1, &x, 1, &1.0, &mut d);
        if st == fmi2OK {
            assert!(d.is_finite());
        }
        st
    });
    case!(GetDirectionalDerivative, "n = 0, NULL arrays", ok, |c| {
        fmi2GetDirectionalDerivative(c.fmu.c, null(), 0, null(), 0, null(), null_mut())
    });
    for (arg, seed) in [
        ("seed NaN", f64::NAN),
        ("seed inf", f64::INFINITY),
        ("seed -inf", f64::NEG_INFINITY),
    ] {
        case!(GetDirectionalDerivative, arg, err, |c| {
            let (u, k) = (output(c.kind).vr, input(c.kind).vr);
            let mut d = 0.0;
            fmi2GetDirectionalDerivative(c.fmu.c, &u, 1, &k, 1, &seed, &mut d)
        });
    }
    for (arg, which) in [
        ("unknown is an unknown vr", 0),
        ("unknown is a parameter", 1),
        ("unknown is an input", 2),
        ("known is an unknown vr", 3),
        ("known is a parameter", 4),
        ("known is an output that is no state", 5),
    ] {
        case!(GetDirectionalDerivative, arg, err, |c| {
            let (mut u, mut k) = (output(c.kind).vr, input(c.kind).vr);
            match which {
                0 => u = 99_999,
                1 => u = real_param(c.kind).vr,
                2 => u = input(c.kind).vr,
                3 => k = u32::MAX,
                4 => k = real_param(c.kind).vr,
                _ => {
                    k = find(c.kind, |v| {
                        v.causality == Causality::Output
                            && v.ty == Type::Real
                            && rp_fmu::variables::state_index(v.slot).is_none()
                    })
                    .unwrap()
                    .vr
                }
            }
            let mut d = 0.0;
            fmi2GetDirectionalDerivative(c.fmu.c, &u, 1, &k, 1, &1.0, &mut d)
        });
    }
    for (arg, which) in [
        ("unknowns NULL, n = 1", 0),
        ("knowns NULL, n = 1", 1),
        ("seed NULL, n = 1", 2),
        ("result NULL, n = 1", 3),
    ] {
        case!(GetDirectionalDerivative, arg, err, |c| {
            let (u, k) = (output(c.kind).vr, input(c.kind).vr);
            let (seed, mut d) = (1.0, 0.0);
            let pu: *const u32 = if which == 0 { null() } else { &u };
            let pk: *const u32 = if which == 1 { null() } else { &k };
            let ps: *const f64 = if which == 2 { null() } else { &seed };
            let pd: *mut f64 = if which == 3 { null_mut() } else { &mut d };
            fmi2GetDirectionalDerivative(c.fmu.c, pu, 1, pk, 1, ps, pd)
        });
    }

    // fmi2SetRealInputDerivatives (co-simulation)
    for (arg, order, value, status) in [
        ("input, order 1", 1, 10.0, fmi2OK),
        ("input, order 3", 3, -1.0, fmi2OK),
        ("order 0", 0, 1.0, fmi2Error),
        ("order 4", 4, 1.0, fmi2Error),
        ("order -1", -1, 1.0, fmi2Error),
        ("value NaN", 1, f64::NAN, fmi2Error),
        ("value inf", 2, f64::INFINITY, fmi2Error),
    ] {
        case!(SetRealInputDerivatives, arg, move |_| Some(status), |c| {
            fmi2SetRealInputDerivatives(c.fmu.c, &input(c.kind).vr, 1, &order, &value)
        });
    }
    case!(SetRealInputDerivatives, "an output", err, |c| {
        fmi2SetRealInputDerivatives(c.fmu.c, &output(c.kind).vr, 1, &1, &1.0)
    });
    case!(SetRealInputDerivatives, "unknown vr", err, |c| {
        fmi2SetRealInputDerivatives(c.fmu.c, &99_999, 1, &1, &1.0)
    });
    case!(SetRealInputDerivatives, "order NULL, n = 1", err, |c| {
        fmi2SetRealInputDerivatives(c.fmu.c, &input(c.kind).vr, 1, null(), &1.0)
    });
    case!(SetRealInputDerivatives, "n = 0, NULL arrays", ok, |c| {
        fmi2SetRealInputDerivatives(c.fmu.c, null(), 0, null(), null())
    });

    // fmi2GetRealOutputDerivatives (co-simulation)
    case!(GetRealOutputDerivatives, "every output, order 1", ok, |c| {
        let vrs = outputs(c.kind);
        let orders = vec![1; vrs.len()];
        let mut d = vec![0.0; vrs.len()];
        fmi2GetRealOutputDerivatives(
            c.fmu.c,
            vrs.as_ptr(),
            vrs.len(),
            orders.as_ptr(),
            d.as_mut_ptr(),
        )
    });
    for (arg, order) in [("order 2", 2), ("order 0", 0)] {
        case!(GetRealOutputDerivatives, arg, err, |c| {
            let mut d = 0.0;
            fmi2GetRealOutputDerivatives(c.fmu.c, &output(c.kind).vr, 1, &order, &mut d)
        });
    }
    case!(GetRealOutputDerivatives, "an input", err, |c| {
        let mut d = 0.0;
        fmi2GetRealOutputDerivatives(c.fmu.c, &input(c.kind).vr, 1, &1, &mut d)
    });
    case!(GetRealOutputDerivatives, "unknown vr", err, |c| {
        let mut d = 0.0;
        fmi2GetRealOutputDerivatives(c.fmu.c, &u32::MAX, 1, &1, &mut d)
    });
    case!(GetRealOutputDerivatives, "value NULL, n = 1", err, |c| {
        fmi2GetRealOutputDerivatives(c.fmu.c, &output(c.kind).vr, 1, &1, null_mut())
    });
    case!(GetRealOutputDerivatives, "n = 0, NULL arrays", ok, |c| {
        fmi2GetRealOutputDerivatives(c.fmu.c, null(), 0, null(), null_mut())
    });

    // fmi2DoStep (the current communication point is c.t)
    for (arg, dt, h, status) in [
        ("at the current point, h = 1e-3", 0.0, 1e-3, fmi2OK),
        ("point off by 1e-12 (rounding)", 1e-12, 1e-3, fmi2OK),
        // t + 5e-324 rounds to t: an empty step.
        ("h = 5e-324 (denormal)", 0.0, 5e-324, fmi2OK),
        ("h = 0", 0.0, 0.0, fmi2Error),
        ("h = -1e-3", 0.0, -1e-3, fmi2Error),
        ("h NaN", 0.0, f64::NAN, fmi2Error),
        ("h inf", 0.0, f64::INFINITY, fmi2Error),
        ("h -inf", 0.0, f64::NEG_INFINITY, fmi2Error),
        ("point 1 s ahead (out of order)", 1.0, 1e-3, fmi2Error),
        ("point 5e-4 behind (out of order)", -5e-4, 1e-3, fmi2Error),
        ("point NaN", f64::NAN, 1e-3, fmi2Error),
        ("point -inf", f64::NEG_INFINITY, 1e-3, fmi2Error),
    ] {
        case!(DoStep, arg, move |_| Some(status), |c| {
            fmi2DoStep(c.fmu.c, c.t + dt, h, 1)
        });
    }
    case!(DoStep, "noSetFMUStatePriorToCurrentPoint = 42", ok, |c| {
        fmi2DoStep(c.fmu.c, c.t, 1e-3, 42)
    });
    case!(CancelStep, "", err, |c| { fmi2CancelStep(c.fmu.c) });

    // The status queries (co-simulation). Kinds 0..=3 are fmi2DoStepStatus, fmi2PendingStatus,
    // fmi2LastSuccessfulTime, fmi2Terminated.
    for kind in [0, 1, 2, 3, 4, 42, -1] {
        let known = (0..=3).contains(&kind);
        let unavailable = move |_: &Env| Some(if known { fmi2Discard } else { fmi2Error });
        let arg = format!("status kind {kind}");
        case!(GetStatus, &arg, unavailable, |c| {
            let mut s = -1;
            fmi2GetStatus(c.fmu.c, kind, &mut s)
        });
        let real = move |_: &Env| {
            Some(match kind {
                2 => fmi2OK,
                0..=3 => fmi2Discard,
                _ => fmi2Error,
            })
        };
        case!(GetRealStatus, &arg, real, |c| {
            let mut t = f64::NAN;
            let s = fmi2GetRealStatus(c.fmu.c, kind, &mut t);
            if s == fmi2OK {
                assert_eq!(t, sim_time(c.fmu), "the last successful time");
            }
            s
        });
        case!(GetIntegerStatus, &arg, unavailable, |c| {
            let mut i = 0;
            fmi2GetIntegerStatus(c.fmu.c, kind, &mut i)
        });
        let boolean = move |_: &Env| {
            Some(match kind {
                3 => fmi2OK,
                0..=2 => fmi2Discard,
                _ => fmi2Error,
            })
        };
        case!(GetBooleanStatus, &arg, boolean, |c| {
            let mut b = -1;
            let s = fmi2GetBooleanStatus(c.fmu.c, kind, &mut b);
            if s == fmi2OK {
                assert!(b == fmi2True || b == fmi2False);
            }
            s
        });
        case!(GetStringStatus, &arg, unavailable, |c| {
            let mut s: fmi2String = null();
            fmi2GetStringStatus(c.fmu.c, kind, &mut s)
        });
    }
    case!(GetStatus, "value NULL", err, |c| {
        fmi2GetStatus(c.fmu.c, fmi2DoStepStatus, null_mut())
    });
    case!(GetRealStatus, "value NULL", err, |c| {
        fmi2GetRealStatus(c.fmu.c, fmi2LastSuccessfulTime, null_mut())
    });
    case!(GetIntegerStatus, "value NULL", err, |c| {
        fmi2GetIntegerStatus(c.fmu.c, fmi2DoStepStatus, null_mut())
    });
    case!(GetBooleanStatus, "value NULL", err, |c| {
        fmi2GetBooleanStatus(c.fmu.c, fmi2Terminated, null_mut())
    });
    case!(GetStringStatus, "value NULL", err, |c| {
        fmi2GetStringStatus(c.fmu.c, fmi2PendingStatus, null_mut())
    });

    // Model exchange
    case!(EnterEventMode, "", ok, |c| { fmi2EnterEventMode(c.fmu.c) });
    case!(NewDiscreteStates, "", ok, |c| {
        let mut info = fmi2EventInfo::default();
        let s = fmi2NewDiscreteStates(c.fmu.c, &mut info);
        if s == fmi2OK {
            assert_eq!(info.terminateSimulation, fmi2False);
        }
        s
    });
    case!(NewDiscreteStates, "eventInfo NULL", err, |c| {
        fmi2NewDiscreteStates(c.fmu.c, null_mut())
    });
    case!(EnterContinuousTimeMode, "", ok, |c| {
        fmi2EnterContinuousTimeMode(c.fmu.c)
    });
    case!(CompletedIntegratorStep, "", ok, |c| {
        let (mut e, mut t) = (-1, -1);
        let s = fmi2CompletedIntegratorStep(c.fmu.c, 1, &mut e, &mut t);
        if s == fmi2OK {
            assert_eq!((e, t), (fmi2False, fmi2False));
        }
        s
    });
    case!(CompletedIntegratorStep, "enterEventMode NULL", err, |c| {
        let mut t = 0;
        fmi2CompletedIntegratorStep(c.fmu.c, 1, null_mut(), &mut t)
    });
    case!(
        CompletedIntegratorStep,
        "terminateSimulation NULL",
        err,
        |c| {
            let mut e = 0;
            fmi2CompletedIntegratorStep(c.fmu.c, 1, &mut e, null_mut())
        }
    );
    for (arg, t, status) in [
        ("t = 0.5", 0.5, fmi2OK),
        ("t = -1", -1.0, fmi2OK),
        ("t = 1e300", 1e300, fmi2OK),
        ("t NaN", f64::NAN, fmi2Error),
        ("t inf", f64::INFINITY, fmi2Error),
    ] {
        case!(SetTime, arg, move |_| Some(status), |c| {
            fmi2SetTime(c.fmu.c, t)
        });
    }
    for (arg, dn, poison, status) in [
        ("all states zero", 0isize, 0.0, fmi2OK),
        ("nx - 1 states", -1, 0.0, fmi2Error),
        ("nx + 1 states", 1, 0.0, fmi2Error),
        ("a NaN state", 0, f64::NAN, fmi2Error),
        ("an inf state", 0, f64::INFINITY, fmi2Error),
    ] {
        case!(SetContinuousStates, arg, move |_| Some(status), |c| {
            let n = nx(c.kind);
            let mut x = vec![0.0; n + 1];
            if poison != 0.0 {
                x[n / 2] = poison;
            }
            let m = (n as isize + dn) as usize;
            fmi2SetContinuousStates(c.fmu.c, x.as_ptr(), m)
        });
    }
    case!(SetContinuousStates, "nx = 0", err, |c| {
        fmi2SetContinuousStates(c.fmu.c, null(), 0)
    });
    case!(SetContinuousStates, "x NULL", err, |c| {
        fmi2SetContinuousStates(c.fmu.c, null(), nx(c.kind))
    });
    type Getter = unsafe extern "C" fn(fmi2Component, *mut f64, usize) -> fmi2Status;
    let getters: [(Api, Getter); 3] = [
        (Api::GetDerivatives, fmi2GetDerivatives),
        (Api::GetContinuousStates, fmi2GetContinuousStates),
        (
            Api::GetNominalsOfContinuousStates,
            fmi2GetNominalsOfContinuousStates,
        ),
    ];
    for (api, f) in getters {
        for (arg, dn, status) in [
            ("nx", 0isize, fmi2OK),
            ("nx - 1", -1, fmi2Error),
            ("nx + 1", 1, fmi2Error),
        ] {
            v.push(Case::new(
                api,
                arg,
                move |_| Some(status),
                move |c| {
                    let n = nx(c.kind);
                    let mut x = vec![f64::NAN; n + 1];
                    let s = unsafe { f(c.fmu.c, x.as_mut_ptr(), (n as isize + dn) as usize) };
                    if s == fmi2OK {
                        assert!(x[..n].iter().all(|v| v.is_finite()), "{x:?}");
                    }
                    s
                },
            ));
        }
        v.push(Case::new(api, "n = 0", err, move |c| unsafe {
            f(c.fmu.c, null_mut(), 0)
        }));
        v.push(Case::new(api, "NULL array", err, move |c| unsafe {
            f(c.fmu.c, null_mut(), nx(c.kind))
        }));
    }
    // Event indicators: exactly the model's number (the friction's and stops'; 1 while off).
    case!(GetEventIndicators, "nz = the model's number", ok, |c| {
        let n = nz(c.kind);
        let mut z = vec![f64::NAN; n + 1];
        let s = fmi2GetEventIndicators(c.fmu.c, z.as_mut_ptr(), n);
        if s == fmi2OK {
            assert!(z[..n].iter().all(|v| *v == 1.0), "{z:?}");
        }
        s
    });
    v.push(Case::new(
        Api::GetEventIndicators,
        "nz = 0",
        |e| Some(if nz(e.kind) == 0 { fmi2OK } else { fmi2Error }),
        |c| unsafe { fmi2GetEventIndicators(c.fmu.c, null_mut(), 0) },
    ));
    case!(
        GetEventIndicators,
        "nz one more than the model's",
        err,
        |c| {
            let mut z = vec![0.0; nz(c.kind) + 1];
            fmi2GetEventIndicators(c.fmu.c, z.as_mut_ptr(), z.len())
        }
    );
    v.push(Case::new(
        Api::GetEventIndicators,
        "NULL, nz = the model's number",
        |e| (nz(e.kind) > 0).then_some(fmi2Error),
        |c| unsafe { fmi2GetEventIndicators(c.fmu.c, null_mut(), nz(c.kind)) },
    ));
    v
}

/// Counts of one run of the matrix.
#[derive(Default, Debug)]
pub struct Tally {
    pub cases: usize,
    pub by_status: BTreeMap<&'static str, usize>,
    pub arg_cases: usize,
    pub failures: Vec<String>,
}

/// Runs every case in every state of both interfaces of `kind`.
pub fn run(kind: ModelKind, table: &[Case], tally: &mut Tally) {
    for me in [false, true] {
        let aux = Aux::new(kind, me);
        let states = if me { ME_STATES } else { CS_STATES };
        for &state in &states {
            for case in table {
                let env = Env { kind, state };
                let Some(arg_status) = (case.verdict)(&env) else {
                    continue;
                };
                let expected = if allowed(case.api, me, state) {
                    arg_status
                } else {
                    fmi2Error
                };
                let fmu = reach(kind, me, state);
                let ctx = Ctx {
                    fmu: &fmu,
                    kind,
                    t: sim_time(&fmu),
                    aux: &aux,
                };
                let what = || {
                    format!(
                        "{kind:?} {} in {state}: {} ({})",
                        if me { "ME" } else { "CS" },
                        case.api.name(),
                        case.arg
                    )
                };
                let got = (case.call)(&ctx);
                let msgs = fmu.log.take();
                assert_no_internal_error(&msgs, &what);
                tally.cases += 1;
                *tally.by_status.entry(status_name(got)).or_default() += 1;
                if got != expected {
                    tally.failures.push(format!(
                        "{}: expected {}, got {}; log {:?}",
                        what(),
                        status_name(expected),
                        status_name(got),
                        msgs.iter().map(|m| &m.text).collect::<Vec<_>>()
                    ));
                }
                if got != fmi2OK && !logged(&msgs, got, &case.api.name()) {
                    tally.failures.push(format!(
                        "{}: {} without a message naming the function: {msgs:?}",
                        what(),
                        status_name(got)
                    ));
                }
                if got == fmi2OK {
                    if let Some(m) = msgs.iter().find(|m| m.status != fmi2OK) {
                        tally
                            .failures
                            .push(format!("{}: fmi2OK, but logged {m:?}", what()));
                    }
                }
                let next = match case.next_on_ok {
                    Some(f) if got == fmi2OK => f(me),
                    _ => next_state(case.api, me, state, got),
                };
                let actual = state_of(&fmu);
                if actual != next {
                    tally.failures.push(format!(
                        "{}: returned {}, state {actual}, the rules say {next}",
                        what(),
                        status_name(got)
                    ));
                }
                assert_usable(&fmu, me, &what);
            }
        }
    }
    tally.arg_cases = table.len();
}
