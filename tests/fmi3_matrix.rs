//! The FMI 3.0 bad-call matrix through the C ABI: every export group × every reachable state
//! (co-simulation, co-simulation with Event Mode, model exchange) × argument kind, for the
//! three models. Each case asserts the exact status, a log message for every non-OK one when
//! logging is on, silence when it is off, and recovery by fmi3Reset. The expectations come
//! from the state table of FMI 3.0 §2.3 written out here, not from the FMU's own table.

#[path = "fmi3/harness.rs"]
mod harness;

use fmi_sys::fmi3::*;
use harness::{CsOptions, Fmu3};
use rp_fmu::fmi3::exports::*;
use rp_fmu::variables::ModelKind;
use std::ptr;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Iface {
    Cs,
    CsEvents,
    Me,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    I,
    Im,
    Em,
    Sm,
    Ct,
    T,
}

fn states(iface: Iface) -> &'static [St] {
    match iface {
        Iface::Cs => &[St::I, St::Im, St::Sm, St::T],
        Iface::CsEvents => &[St::I, St::Im, St::Em, St::Sm, St::T],
        Iface::Me => &[St::I, St::Im, St::Em, St::Ct, St::T],
    }
}

fn new(kind: ModelKind, iface: Iface, logging_on: bool) -> Fmu3 {
    match iface {
        Iface::Me => Fmu3::me(kind, logging_on),
        _ => Fmu3::cs_with(
            kind,
            CsOptions {
                logging_on,
                event_mode_used: iface == Iface::CsEvents,
                ..CsOptions::default()
            },
        ),
    }
}

fn reach(fmu: &Fmu3, iface: Iface, s: St) {
    if s == St::I {
        return;
    }
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(fmu.c, 0, 0.0, 0.0, 1, 1.0),
            fmi3OK
        );
        if s == St::Im {
            return;
        }
        assert_eq!(fmi3ExitInitializationMode(fmu.c), fmi3OK);
        match (iface, s) {
            (Iface::CsEvents, St::Sm) => assert_eq!(fmi3EnterStepMode(fmu.c), fmi3OK),
            (Iface::Me, St::Ct) => assert_eq!(fmi3EnterContinuousTimeMode(fmu.c), fmi3OK),
            (_, St::T) => assert_eq!(fmi3Terminate(fmu.c), fmi3OK),
            _ => {}
        }
    }
}

/// One call: its name, the states it is allowed in, and what it returns there.
struct Case {
    name: &'static str,
    allowed: fn(Iface, St) -> bool,
    expect: fn(ModelKind, Iface, St) -> fmi3Status,
    call: fn(&Fmu3) -> fmi3Status,
}

const ANY_INSTANCE: fn(Iface, St) -> bool = |_, _| true;
const GETTABLE: fn(Iface, St) -> bool = |_, _| true;
const SETTABLE: fn(Iface, St) -> bool = |_, s| s != St::T;
const DERIVATIVES: fn(Iface, St) -> bool = |_, s| s != St::I;
const OK: fn(ModelKind, Iface, St) -> fmi3Status = |_, _, _| fmi3OK;
const ERR: fn(ModelKind, Iface, St) -> fmi3Status = |_, _, _| fmi3Error;

/// An output every model has (arm.w_tip for the arm, motor.speed otherwise).
fn output(f: &Fmu3) -> u32 {
    if f.kind == ModelKind::FlexibleArm {
        f.vr("arm.w_tip")
    } else {
        f.vr("motor.speed")
    }
}

fn input(f: &Fmu3) -> u32 {
    match f.kind {
        ModelKind::RpDrive | ModelKind::RpAxes => f.vr("slider.F_arm"),
        ModelKind::FlexibleArm => f.vr("base.a"),
        ModelKind::RpSystem | ModelKind::RpRobot => f.vr("slider.F_ext"),
        // The matrix runs over the plant models (ModelKind::ALL); the controller's calls are
        // tests/controller.rs's.
        ModelKind::RpController => f.vr("arm.strain_root"),
    }
}

fn fixed_param(f: &Fmu3) -> u32 {
    if f.kind == ModelKind::FlexibleArm {
        f.vr("arm.zeta")
    } else {
        f.vr("motor.R")
    }
}

fn int32(f: &Fmu3) -> u32 {
    if f.kind == ModelKind::FlexibleArm {
        f.vr("arm.n_modes")
    } else {
        f.vr("motor.p")
    }
}

fn set1(f: &Fmu3, vr: u32, v: f64) -> fmi3Status {
    unsafe { fmi3SetFloat64(f.c, &vr, 1, &v, 1) }
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "GetFloat64 output",
            allowed: GETTABLE,
            expect: OK,
            call: |f| {
                let (vr, mut v) = (output(f), 0.0);
                unsafe { fmi3GetFloat64(f.c, &vr, 1, &mut v, 1) }
            },
        },
        Case {
            name: "GetFloat64 NULL valueReferences",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| {
                let mut v = 0.0;
                unsafe { fmi3GetFloat64(f.c, ptr::null(), 1, &mut v, 1) }
            },
        },
        Case {
            name: "GetFloat64 NULL values",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| {
                let vr = output(f);
                unsafe { fmi3GetFloat64(f.c, &vr, 1, ptr::null_mut(), 1) }
            },
        },
        Case {
            name: "GetFloat64 nvr = 0, NULL arrays",
            allowed: GETTABLE,
            expect: OK,
            call: |f| unsafe { fmi3GetFloat64(f.c, ptr::null(), 0, ptr::null_mut(), 0) },
        },
        Case {
            name: "GetFloat64 wrong nValues",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| {
                let (vr, mut v) = (output(f), [0.0; 2]);
                unsafe { fmi3GetFloat64(f.c, &vr, 1, v.as_mut_ptr(), 2) }
            },
        },
        Case {
            name: "GetFloat64 array with nValues = 1",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| {
                // arm.w_mode (vr 221) needs 6 values; RPDrive has no arrays, so 221 is unknown.
                let (vr, mut v) = (221u32, 0.0);
                unsafe { fmi3GetFloat64(f.c, &vr, 1, &mut v, 1) }
            },
        },
        Case {
            name: "GetFloat64 unknown vr",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| {
                let (vr, mut v) = (4242u32, 0.0);
                unsafe { fmi3GetFloat64(f.c, &vr, 1, &mut v, 1) }
            },
        },
        Case {
            name: "GetFloat64 of an Int32",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| {
                let (vr, mut v) = (int32(f), 0.0);
                unsafe { fmi3GetFloat64(f.c, &vr, 1, &mut v, 1) }
            },
        },
        Case {
            name: "GetInt32",
            allowed: GETTABLE,
            expect: OK,
            call: |f| {
                let (vr, mut v) = (int32(f), 0);
                unsafe { fmi3GetInt32(f.c, &vr, 1, &mut v, 1) }
            },
        },
        Case {
            name: "GetFloat32 of a Float64",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| {
                let (vr, mut v) = (output(f), 0.0f32);
                unsafe { fmi3GetFloat32(f.c, &vr, 1, &mut v, 1) }
            },
        },
        Case {
            name: "GetBoolean nvr = 0",
            allowed: GETTABLE,
            expect: OK,
            call: |f| unsafe { fmi3GetBoolean(f.c, ptr::null(), 0, ptr::null_mut(), 0) },
        },
        Case {
            name: "SetFloat64 input",
            allowed: SETTABLE,
            expect: OK,
            call: |f| set1(f, input(f), 0.5),
        },
        Case {
            name: "SetFloat64 input NaN",
            allowed: SETTABLE,
            expect: ERR,
            call: |f| set1(f, input(f), f64::NAN),
        },
        Case {
            name: "SetFloat64 output",
            allowed: SETTABLE,
            expect: ERR,
            call: |f| set1(f, output(f), 1.0),
        },
        Case {
            name: "SetFloat64 time",
            allowed: SETTABLE,
            expect: ERR,
            call: |f| set1(f, 0, 1.0),
        },
        Case {
            name: "SetFloat64 fixed parameter",
            allowed: SETTABLE,
            expect: |_, _, s| {
                if matches!(s, St::I | St::Im) {
                    fmi3OK
                } else {
                    fmi3Error
                }
            },
            call: |f| set1(f, fixed_param(f), 0.02),
        },
        Case {
            name: "SetFloat64 fixed parameter out of range",
            allowed: SETTABLE,
            expect: ERR,
            call: |f| set1(f, fixed_param(f), -1.0),
        },
        Case {
            name: "SetInt32 Int32 parameter",
            allowed: SETTABLE,
            expect: |_, _, s| {
                if matches!(s, St::I | St::Im) {
                    fmi3OK
                } else {
                    fmi3Error
                }
            },
            call: |f| {
                let (vr, v) = (int32(f), 3);
                unsafe { fmi3SetInt32(f.c, &vr, 1, &v, 1) }
            },
        },
        Case {
            name: "SetUInt64 any vr",
            allowed: SETTABLE,
            expect: ERR,
            call: |f| {
                let (vr, v) = (int32(f), 3u64);
                unsafe { fmi3SetUInt64(f.c, &vr, 1, &v, 1) }
            },
        },
        Case {
            name: "DoStep",
            allowed: |i, s| i != Iface::Me && s == St::Sm,
            expect: OK,
            call: |f| f.step(0.0, 1e-3).0,
        },
        Case {
            name: "DoStep h = 0",
            allowed: |i, s| i != Iface::Me && s == St::Sm,
            expect: ERR,
            call: |f| f.step(0.0, 0.0).0,
        },
        Case {
            name: "DoStep wrong communication point",
            allowed: |i, s| i != Iface::Me && s == St::Sm,
            expect: ERR,
            call: |f| f.step(0.5, 1e-3).0,
        },
        Case {
            name: "DoStep past the stop time",
            allowed: |i, s| i != Iface::Me && s == St::Sm,
            expect: ERR,
            call: |f| f.step(0.0, 2.0).0,
        },
        Case {
            name: "DoStep NULL out-argument",
            allowed: |i, s| i != Iface::Me && s == St::Sm,
            expect: ERR,
            call: |f| unsafe {
                let (mut a, mut b, mut t) = (0u8, 0u8, 0.0);
                fmi3DoStep(f.c, 0.0, 1e-3, 1, ptr::null_mut(), &mut a, &mut b, &mut t)
            },
        },
        Case {
            name: "EnterEventMode",
            allowed: |i, s| match i {
                Iface::Me => s == St::Ct,
                Iface::CsEvents => s == St::Sm,
                // Allowed in Step Mode by the table, refused for eventModeUsed = false.
                Iface::Cs => s == St::Sm,
            },
            expect: |_, i, _| if i == Iface::Cs { fmi3Error } else { fmi3OK },
            call: |f| unsafe { fmi3EnterEventMode(f.c) },
        },
        Case {
            name: "UpdateDiscreteStates",
            allowed: |_, s| s == St::Em,
            expect: OK,
            call: |f| unsafe {
                let (mut a, mut b, mut c, mut d, mut e, mut t) = (0u8, 0u8, 0u8, 0u8, 0u8, 0.0);
                fmi3UpdateDiscreteStates(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
            },
        },
        Case {
            name: "EnterStepMode",
            allowed: |i, s| i != Iface::Me && s == St::Em,
            expect: OK,
            call: |f| unsafe { fmi3EnterStepMode(f.c) },
        },
        Case {
            name: "EnterContinuousTimeMode",
            allowed: |i, s| i == Iface::Me && s == St::Em,
            expect: OK,
            call: |f| unsafe { fmi3EnterContinuousTimeMode(f.c) },
        },
        Case {
            name: "EnterInitializationMode",
            allowed: |_, s| s == St::I,
            expect: OK,
            call: |f| unsafe { fmi3EnterInitializationMode(f.c, 0, 0.0, 0.0, 1, 1.0) },
        },
        Case {
            name: "EnterInitializationMode stop before start",
            allowed: |_, s| s == St::I,
            expect: ERR,
            call: |f| unsafe { fmi3EnterInitializationMode(f.c, 0, 0.0, 1.0, 1, 0.5) },
        },
        Case {
            name: "ExitInitializationMode",
            allowed: |_, s| s == St::Im,
            expect: OK,
            call: |f| unsafe { fmi3ExitInitializationMode(f.c) },
        },
        Case {
            name: "Terminate",
            allowed: |_, s| matches!(s, St::Em | St::Sm | St::Ct),
            expect: OK,
            call: |f| unsafe { fmi3Terminate(f.c) },
        },
        Case {
            name: "GetFMUState and FreeFMUState",
            allowed: ANY_INSTANCE,
            expect: OK,
            call: |f| unsafe {
                let mut s: fmi3FMUState = ptr::null_mut();
                let st = fmi3GetFMUState(f.c, &mut s);
                if st != fmi3OK {
                    return st;
                }
                fmi3FreeFMUState(f.c, &mut s)
            },
        },
        Case {
            name: "SetFMUState foreign pointer",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe {
                let mut x = 0u64;
                fmi3SetFMUState(f.c, &mut x as *mut u64 as fmi3FMUState)
            },
        },
        Case {
            name: "SerializeFMUState too-small buffer",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe {
                let mut s: fmi3FMUState = ptr::null_mut();
                fmi3GetFMUState(f.c, &mut s);
                let mut buf = [0u8; 16];
                fmi3SerializeFMUState(f.c, s, buf.as_mut_ptr(), buf.len())
            },
        },
        Case {
            name: "DeserializeFMUState garbage",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe {
                let buf = [7u8; 64];
                let mut s: fmi3FMUState = ptr::null_mut();
                fmi3DeserializeFMUState(f.c, buf.as_ptr(), buf.len(), &mut s)
            },
        },
        Case {
            name: "GetDirectionalDerivative",
            allowed: DERIVATIVES,
            expect: OK,
            call: |f| unsafe {
                let (u, k, seed, mut out) = (output(f), input(f), 1.0, 0.0);
                fmi3GetDirectionalDerivative(f.c, &u, 1, &k, 1, &seed, 1, &mut out, 1)
            },
        },
        Case {
            name: "GetDirectionalDerivative NaN seed",
            allowed: DERIVATIVES,
            expect: ERR,
            call: |f| unsafe {
                let (u, k, seed, mut out) = (output(f), input(f), f64::NAN, 0.0);
                fmi3GetDirectionalDerivative(f.c, &u, 1, &k, 1, &seed, 1, &mut out, 1)
            },
        },
        Case {
            name: "GetAdjointDerivative wrong nSensitivity",
            allowed: DERIVATIVES,
            expect: ERR,
            call: |f| unsafe {
                let (u, k, seed, mut out) = (output(f), input(f), 1.0, [0.0; 2]);
                fmi3GetAdjointDerivative(f.c, &u, 1, &k, 1, &seed, 1, out.as_mut_ptr(), 2)
            },
        },
        Case {
            name: "GetNumberOfVariableDependencies",
            allowed: GETTABLE,
            expect: OK,
            call: |f| unsafe {
                let mut n = 0;
                fmi3GetNumberOfVariableDependencies(f.c, output(f), &mut n)
            },
        },
        Case {
            name: "GetNumberOfVariableDependencies unknown vr",
            allowed: GETTABLE,
            expect: ERR,
            call: |f| unsafe {
                let mut n = 0;
                fmi3GetNumberOfVariableDependencies(f.c, 4242, &mut n)
            },
        },
        Case {
            name: "GetOutputDerivatives order 1",
            allowed: |i, s| i != Iface::Me && matches!(s, St::Sm | St::T),
            expect: OK,
            call: |f| unsafe {
                let (vr, order, mut v) = (output(f), 1, 0.0);
                fmi3GetOutputDerivatives(f.c, &vr, 1, &order, &mut v, 1)
            },
        },
        Case {
            name: "GetOutputDerivatives order 2",
            allowed: |i, s| i != Iface::Me && matches!(s, St::Sm | St::T),
            expect: ERR,
            call: |f| unsafe {
                let (vr, order, mut v) = (output(f), 2, 0.0);
                fmi3GetOutputDerivatives(f.c, &vr, 1, &order, &mut v, 1)
            },
        },
        Case {
            name: "GetContinuousStates",
            allowed: |i, s| i == Iface::Me && matches!(s, St::Im | St::Em | St::Ct | St::T),
            expect: OK,
            call: |f| unsafe {
                let mut x = [0.0; rp_fmu::model::NX];
                let n = rp_fmu::variables::state_indices(f.kind).len();
                fmi3GetContinuousStates(f.c, x.as_mut_ptr(), n)
            },
        },
        Case {
            name: "GetContinuousStates wrong n",
            allowed: |i, s| i == Iface::Me && matches!(s, St::Im | St::Em | St::Ct | St::T),
            expect: ERR,
            call: |f| unsafe {
                let mut x = [0.0; rp_fmu::model::NX];
                fmi3GetContinuousStates(f.c, x.as_mut_ptr(), 5)
            },
        },
        Case {
            name: "SetContinuousStates NaN",
            allowed: |i, s| i == Iface::Me && s == St::Ct,
            expect: ERR,
            call: |f| unsafe {
                let x = [f64::NAN; rp_fmu::model::NX];
                let n = rp_fmu::variables::state_indices(f.kind).len();
                fmi3SetContinuousStates(f.c, x.as_ptr(), n)
            },
        },
        Case {
            name: "SetTime",
            allowed: |i, s| i == Iface::Me && s == St::Ct,
            expect: OK,
            call: |f| unsafe { fmi3SetTime(f.c, 0.1) },
        },
        Case {
            name: "SetTime NaN",
            allowed: |i, s| i == Iface::Me && s == St::Ct,
            expect: ERR,
            call: |f| unsafe { fmi3SetTime(f.c, f64::NAN) },
        },
        Case {
            name: "GetEventIndicators (the model's number)",
            allowed: |i, s| i == Iface::Me && matches!(s, St::Im | St::Em | St::Ct | St::T),
            expect: OK,
            call: |f| unsafe {
                let n = rp_fmu::variables::event_indicator_count(f.kind);
                let mut z = [f64::NAN; 8];
                let st = fmi3GetEventIndicators(f.c, z.as_mut_ptr(), n);
                if st == fmi3OK {
                    // Friction and stops off: every indicator stays at 1.
                    assert!(z[..n].iter().all(|v| *v == 1.0), "{z:?}");
                }
                st
            },
        },
        Case {
            name: "GetEventIndicators one too many",
            allowed: |i, s| i == Iface::Me && matches!(s, St::Im | St::Em | St::Ct | St::T),
            expect: ERR,
            call: |f| unsafe {
                let n = rp_fmu::variables::event_indicator_count(f.kind) + 1;
                let mut z = [0.0; 8];
                fmi3GetEventIndicators(f.c, z.as_mut_ptr(), n)
            },
        },
        Case {
            name: "GetNumberOfEventIndicators",
            allowed: |i, s| i == Iface::Me && s != St::Sm,
            expect: OK,
            call: |f| unsafe {
                let mut n = usize::MAX;
                let st = fmi3GetNumberOfEventIndicators(f.c, &mut n);
                if st == fmi3OK {
                    assert_eq!(n, rp_fmu::variables::event_indicator_count(f.kind));
                }
                st
            },
        },
        Case {
            name: "GetBoolean slider.stuck, slider.stops",
            allowed: GETTABLE,
            expect: OK,
            call: |f| unsafe {
                if f.kind == ModelKind::FlexibleArm {
                    return fmi3GetBoolean(f.c, ptr::null(), 0, ptr::null_mut(), 0);
                }
                let vrs = [f.vr("slider.stuck"), f.vr("slider.stops")];
                let mut b = [7u8; 2];
                let st = fmi3GetBoolean(f.c, vrs.as_ptr(), 2, b.as_mut_ptr(), 2);
                if st == fmi3OK {
                    assert_eq!(b, [fmi3False; 2]);
                }
                st
            },
        },
        Case {
            name: "SetBoolean slider.stops",
            allowed: SETTABLE,
            expect: |k, _, s| {
                if k == ModelKind::FlexibleArm || matches!(s, St::I | St::Im) {
                    fmi3OK
                } else {
                    fmi3Error
                }
            },
            call: |f| unsafe {
                if f.kind == ModelKind::FlexibleArm {
                    return fmi3SetBoolean(f.c, ptr::null(), 0, ptr::null(), 0);
                }
                let vr = f.vr("slider.stops");
                fmi3SetBoolean(f.c, &vr, 1, &fmi3True, 1)
            },
        },
        Case {
            name: "SetFloat64 slider.F_c above slider.F_s",
            allowed: SETTABLE,
            expect: ERR,
            call: |f| {
                if f.kind == ModelKind::FlexibleArm {
                    return set1(f, fixed_param(f), -1.0);
                }
                set1(f, f.vr("slider.F_c"), 30.0)
            },
        },
        Case {
            name: "GetNumberOfContinuousStates",
            allowed: |i, s| i == Iface::Me && s != St::Sm,
            expect: OK,
            call: |f| unsafe {
                let mut n = 0;
                fmi3GetNumberOfContinuousStates(f.c, &mut n)
            },
        },
        Case {
            name: "CompletedIntegratorStep",
            allowed: |i, s| i == Iface::Me && s == St::Ct,
            expect: OK,
            call: |f| unsafe {
                let (mut a, mut b) = (0u8, 0u8);
                fmi3CompletedIntegratorStep(f.c, 1, &mut a, &mut b)
            },
        },
        Case {
            name: "EnterConfigurationMode",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe { fmi3EnterConfigurationMode(f.c) },
        },
        Case {
            name: "ExitConfigurationMode",
            allowed: |_, _| false,
            expect: ERR,
            call: |f| unsafe { fmi3ExitConfigurationMode(f.c) },
        },
        Case {
            name: "GetClock",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe {
                let (vr, mut v) = (0u32, 0u8);
                fmi3GetClock(f.c, &vr, 1, &mut v)
            },
        },
        Case {
            name: "SetIntervalDecimal",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe {
                let (vr, v) = (0u32, 1.0);
                fmi3SetIntervalDecimal(f.c, &vr, 1, &v)
            },
        },
        Case {
            name: "EvaluateDiscreteStates",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe { fmi3EvaluateDiscreteStates(f.c) },
        },
        Case {
            name: "ActivateModelPartition",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe { fmi3ActivateModelPartition(f.c, 0, 0.0) },
        },
        Case {
            name: "SetDebugLogging unknown category",
            allowed: ANY_INSTANCE,
            expect: ERR,
            call: |f| unsafe {
                let cat = c"logNothing".as_ptr();
                fmi3SetDebugLogging(f.c, 1, 1, &cat)
            },
        },
    ]
}

#[test]
fn every_call_in_every_state_returns_the_prescribed_status_and_reset_recovers() {
    let mut counts = (0usize, 0usize);
    for kind in ModelKind::ALL {
        for iface in [Iface::Cs, Iface::CsEvents, Iface::Me] {
            for &s in states(iface) {
                for case in cases() {
                    let fmu = new(kind, iface, true);
                    reach(&fmu, iface, s);
                    fmu.log.take();
                    let got = (case.call)(&fmu);
                    let want = if (case.allowed)(iface, s) {
                        (case.expect)(kind, iface, s)
                    } else {
                        fmi3Error
                    };
                    let what = format!("{kind:?} {iface:?} {s:?}: {}", case.name);
                    assert_eq!(got, want, "{what}: {:?}", fmu.log.take());
                    let log = fmu.log.take();
                    if got != fmi3OK {
                        assert!(
                            log.iter().any(|m| m.status == got && !m.text.is_empty()),
                            "{what}: no message for status {got}: {log:?}"
                        );
                        counts.1 += 1;
                    }
                    // Recovery: fmi3Reset and a fresh start work whatever happened.
                    assert_eq!(unsafe { fmi3Reset(fmu.c) }, fmi3OK, "{what}: reset");
                    reach(&fmu, iface, St::Im);
                    assert_eq!(
                        unsafe { fmi3ExitInitializationMode(fmu.c) },
                        fmi3OK,
                        "{what}"
                    );
                    counts.0 += 1;
                }
            }
        }
    }
    println!("{} cases, {} of them non-OK", counts.0, counts.1);
    assert!(counts.0 > 2000);
}

#[test]
fn with_logging_off_no_case_calls_the_logger() {
    for iface in [Iface::Cs, Iface::CsEvents, Iface::Me] {
        for &s in states(iface) {
            for case in cases() {
                let fmu = new(ModelKind::RpSystem, iface, false);
                reach(&fmu, iface, s);
                (case.call)(&fmu);
                unsafe { fmi3Reset(fmu.c) };
                assert!(fmu.log.take().is_empty(), "{iface:?} {s:?}: {}", case.name);
            }
        }
    }
}

#[test]
fn null_instance_and_bad_instantiation() {
    unsafe {
        assert_eq!(fmi3Reset(ptr::null_mut()), fmi3Error);
        assert_eq!(fmi3Terminate(ptr::null_mut()), fmi3Error);
        let mut v = 0.0;
        assert_eq!(fmi3GetFloat64(ptr::null_mut(), &0, 1, &mut v, 1), fmi3Error);
        fmi3FreeInstance(ptr::null_mut());
        let log = harness::Log::default();
        let env = &log as *const harness::Log as *mut std::ffi::c_void;
        let tok =
            std::ffi::CString::new(rp_fmu::fmi3::description::token(ModelKind::RpSystem)).unwrap();
        // Wrong token, empty name, required intermediate variables: NULL with a message.
        for (name, token, n_required) in [
            (c"x".as_ptr(), c"{not-a-token}".as_ptr(), 0),
            (c"  ".as_ptr(), tok.as_ptr(), 0),
            (c"x".as_ptr(), tok.as_ptr(), 1),
        ] {
            let c = fmi3InstantiateCoSimulation(
                name,
                token,
                ptr::null(),
                0,
                1,
                0,
                0,
                [1u32].as_ptr(),
                n_required,
                env,
                Some(harness::record),
                None,
            );
            assert!(c.is_null());
            assert_eq!(log.take().len(), 1);
        }
        let c = fmi3InstantiateScheduledExecution(
            c"x".as_ptr(),
            tok.as_ptr(),
            ptr::null(),
            0,
            1,
            env,
            Some(harness::record),
            None,
            None,
            None,
        );
        assert!(c.is_null());
        assert!(log.take()[0].text.contains("Scheduled Execution"));
        // Logging off: NULL and silence.
        let c = fmi3InstantiateModelExchange(
            c"x".as_ptr(),
            c"{bad}".as_ptr(),
            ptr::null(),
            0,
            0,
            env,
            Some(harness::record),
        );
        assert!(c.is_null());
        assert!(log.take().is_empty());
    }
    assert_eq!(
        unsafe { std::ffi::CStr::from_ptr(fmi3GetVersion()) }
            .to_str()
            .unwrap(),
        "3.0"
    );
}
