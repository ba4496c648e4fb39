//! Calls the FMI 3.0 exports through their C ABI, with a logger that records every message.
#![allow(dead_code)]

use fmi_sys::fmi3::*;
use rp_fmu::fmi3::description::token;
use rp_fmu::fmi3::exports::*;
use rp_fmu::variables::ModelKind;
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

/// One logged message.
#[derive(Clone, Debug)]
pub struct Message {
    pub status: fmi3Status,
    pub category: String,
    pub text: String,
}

/// Where the logger writes: the instance environment points at one of these.
#[derive(Default)]
pub struct Log(pub Mutex<Vec<Message>>);

impl Log {
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut self.0.lock().unwrap())
    }
}

pub unsafe extern "C" fn record(
    env: *mut c_void,
    status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let log = unsafe { &*(env as *const Log) };
    log.0.lock().unwrap().push(Message {
        status,
        category: s(category),
        text: s(message),
    });
}

/// An instance with its log.
pub struct Fmu3 {
    pub c: fmi3Instance,
    pub kind: ModelKind,
    pub log: Box<Log>,
}

/// Options of [`Fmu3::cs_with`].
#[derive(Clone, Copy, Default)]
pub struct CsOptions {
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub intermediate: fmi3IntermediateUpdateCallback,
}

impl Fmu3 {
    /// A co-simulation instance with logging on.
    pub fn cs(kind: ModelKind) -> Fmu3 {
        Self::cs_with(
            kind,
            CsOptions {
                logging_on: true,
                ..CsOptions::default()
            },
        )
    }

    pub fn cs_with(kind: ModelKind, o: CsOptions) -> Fmu3 {
        let log = Box::<Log>::default();
        let tok = CString::new(token(kind)).unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"inst".as_ptr(),
                tok.as_ptr(),
                ptr::null(),
                fmi3False,
                o.logging_on as u8,
                o.event_mode_used as u8,
                o.early_return_allowed as u8,
                ptr::null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(record),
                o.intermediate,
            )
        };
        assert!(!c.is_null(), "{:?}", log.take());
        Fmu3 { c, kind, log }
    }

    /// A model-exchange instance.
    pub fn me(kind: ModelKind, logging_on: bool) -> Fmu3 {
        let log = Box::<Log>::default();
        let tok = CString::new(token(kind)).unwrap();
        let c = unsafe {
            fmi3InstantiateModelExchange(
                c"inst".as_ptr(),
                tok.as_ptr(),
                ptr::null(),
                fmi3False,
                logging_on as u8,
                &*log as *const Log as *mut c_void,
                Some(record),
            )
        };
        assert!(!c.is_null(), "{:?}", log.take());
        Fmu3 { c, kind, log }
    }

    /// The FMI 3.0 value reference of `name`.
    pub fn vr(&self, name: &str) -> u32 {
        rp_fmu::fmi3::arrays::variables3(self.kind)
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut v = 0.0;
        let vr = self.vr(name);
        assert_eq!(
            unsafe { fmi3GetFloat64(self.c, &vr, 1, &mut v, 1) },
            fmi3OK,
            "{name}: {:?}",
            self.log.take()
        );
        v
    }

    pub fn get_array(&self, name: &str, n: usize) -> Vec<f64> {
        let mut v = vec![0.0; n];
        let vr = self.vr(name);
        assert_eq!(
            unsafe { fmi3GetFloat64(self.c, &vr, 1, v.as_mut_ptr(), n) },
            fmi3OK
        );
        v
    }

    pub fn set(&self, name: &str, v: f64) -> fmi3Status {
        let vr = self.vr(name);
        unsafe { fmi3SetFloat64(self.c, &vr, 1, &v, 1) }
    }

    /// Initialization from 0 with stop time 1 s (Step Mode, or Event Mode with event mode).
    pub fn init(&self) {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(self.c, fmi3False, 0.0, 0.0, fmi3True, 1.0),
                fmi3OK
            );
            assert_eq!(fmi3ExitInitializationMode(self.c), fmi3OK);
        }
    }

    /// DoStep from `t` over `h`; returns the status and the out-arguments.
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, [bool; 3], f64) {
        let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        let st = unsafe {
            fmi3DoStep(
                self.c, t, h, fmi3True, &mut e, &mut term, &mut early, &mut last,
            )
        };
        (st, [e != 0, term != 0, early != 0], last)
    }

    /// Whether a message containing `needle` was logged (the log is emptied).
    pub fn logged(&self, needle: &str) -> bool {
        self.log.take().iter().any(|m| m.text.contains(needle))
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// An FMU state of `fmu`.
pub fn get_state(fmu: &Fmu3) -> fmi3FMUState {
    let mut s: fmi3FMUState = ptr::null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(fmu.c, &mut s) }, fmi3OK);
    s
}

/// The serialized bytes of `s`.
pub fn serialize(fmu: &Fmu3, s: fmi3FMUState) -> Vec<u8> {
    let mut n = 0;
    assert_eq!(
        unsafe { fmi3SerializedFMUStateSize(fmu.c, s, &mut n) },
        fmi3OK
    );
    let mut bytes = vec![0u8; n];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(fmu.c, s, bytes.as_mut_ptr(), n) },
        fmi3OK
    );
    bytes
}
