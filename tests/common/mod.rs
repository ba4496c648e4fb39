//! Calls the library's exported FMI functions through their C ABI, with a logger that records
//! every message.
#![allow(dead_code)]

use fmi_sys::fmi2::*;
use rp_fmu::fmi2::description::guid;
use rp_fmu::fmi2::exports::*;
use rp_fmu::variables::ModelKind;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

/// One logged message.
#[derive(Clone, Debug)]
pub struct Message {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

/// Where the logger writes: the component environment points at one of these.
#[derive(Default)]
pub struct Log(pub Mutex<Vec<Message>>);

impl Log {
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut self.0.lock().unwrap())
    }
    pub fn any(&self, needle: &str) -> bool {
        self.0
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.text.contains(needle))
    }
}

// The FMU calls the logger as logger(env, name, status, category, "%s", text). On x86_64 System V
// (the linux64 platform of these FMUs) the first six integer arguments travel in registers
// whether or not the call is variadic, so this fixed-arity function reads them correctly.
unsafe extern "C" fn record(
    env: *mut c_void,
    name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    fmt: *const c_char,
    arg: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    assert_eq!(
        s(fmt),
        "%s",
        "the FMU must pass its message through a %s format"
    );
    let log = unsafe { &*(env as *const Log) };
    log.0.lock().unwrap().push(Message {
        instance: s(name),
        status,
        category: s(category),
        text: s(arg),
    });
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        fmi2Status,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see `record`: identical register use for the calls the FMU makes.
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
        >(record as Fixed)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

/// An instance with its log; freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub kind: ModelKind,
}

impl Fmu {
    pub fn new(kind: ModelKind) -> Fmu {
        Self::with_type(kind, fmi2CoSimulation)
    }

    pub fn new_me(kind: ModelKind) -> Fmu {
        Self::with_type(kind, fmi2ModelExchange)
    }

    pub fn with_type(kind: ModelKind, fmu_type: fmi2Type) -> Fmu {
        let log = Box::<Log>::default();
        let cb = callbacks(&log);
        let name = CString::new("test").unwrap();
        let g = CString::new(guid(kind)).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                g.as_ptr(),
                c"file:///tmp/x".as_ptr(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", log.take());
        Fmu { c, log, kind }
    }

    /// The value reference of `name` among the variables FMI 2.0 declares.
    pub fn vr(&self, name: &str) -> u32 {
        rp_fmu::fmi2::description::variables(self.kind)
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    pub fn set(&self, name: &str, v: f64) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }

    pub fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }

    /// The instance's time: fmi2GetRealStatus(fmi2LastSuccessfulTime) (co-simulation; FMI
    /// 2.0 declares no variable `time`).
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        let s = unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) };
        assert_eq!(s, fmi2OK, "time: {:?}", self.log.take());
        t
    }

    pub fn get(&self, name: &str) -> f64 {
        let vr = self.vr(name);
        let mut v = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) };
        assert_eq!(s, fmi2OK, "get {name}: {:?}", self.log.take());
        v
    }

    /// Setup (tolerance 1e-6, start 0, no stop time), enter and exit initialization.
    pub fn init(&self) {
        self.init_tol(1e-6)
    }

    /// Setup with tolerance `tol`, enter and exit initialization.
    pub fn init_tol(&self, tol: f64) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 1, tol, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
            assert_eq!(
                fmi2ExitInitializationMode(self.c),
                fmi2OK,
                "{:?}",
                self.log.take()
            );
        }
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    /// Status of the last message, asserting that there was one containing `needle`.
    pub fn expect_log(&self, needle: &str) {
        let msgs = self.log.take();
        assert!(
            msgs.iter().any(|m| m.text.contains(needle)),
            "no log message containing {needle:?}: {msgs:?}"
        );
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

// -- FMU states, through the C ABI ---------------------------------------------------------------

/// fmi2GetFMUstate into a new state, asserting fmi2OK.
pub fn get_state(fmu: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2GetFMUstate(fmu.c, &mut s) },
        fmi2OK,
        "{:?}",
        fmu.log.take()
    );
    assert!(!s.is_null());
    s
}

/// fmi2FreeFMUstate, asserting fmi2OK.
pub fn free_state(fmu: &Fmu, mut s: fmi2FMUstate) {
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, fmi2OK);
}

/// The serialized bytes of state `s`.
pub fn serialize(fmu: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, s, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) },
        fmi2OK
    );
    bytes
}

/// fmi2DeSerializeFMUstate into a new state: its status and the state (NULL if refused).
pub fn deserialize(fmu: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = unsafe {
        fmi2DeSerializeFMUstate(
            fmu.c,
            bytes.as_ptr() as *const fmi2Byte,
            bytes.len(),
            &mut s,
        )
    };
    (st, s)
}
