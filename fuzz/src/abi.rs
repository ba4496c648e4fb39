//! The importer's side of the C ABI for the fuzz harness: loggers for both standards that
//! record every message, and the checks every call's outcome must pass whatever the input.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

/// One logged message: its status and text.
#[derive(Clone, Debug)]
pub struct Message {
    pub status: c_int,
    pub text: String,
}

/// Where a logger writes: the environment pointer of an instance points at one of these.
#[derive(Default)]
pub struct Log(Mutex<Vec<Message>>);

impl Log {
    /// The messages since the last call.
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut self.0.lock().unwrap_or_else(|e| e.into_inner()))
    }

    fn push(&self, status: c_int, text: String) {
        self.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(Message { status, text });
    }

    /// The environment pointer to hand to the FMU.
    pub fn env(&self) -> *mut c_void {
        self as *const Log as *mut c_void
    }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The FMI 2.0 logger, called as `logger(env, name, status, category, "%s", text)`. Declared
/// with fixed arity: on x86_64 System V the first six integer arguments travel in registers
/// whether or not the call is variadic, so this reads the FMU's calls correctly (the tests'
/// logger does the same).
unsafe extern "C" fn record2(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    _category: *const c_char,
    fmt: *const c_char,
    arg: *const c_char,
) {
    // SAFETY: env is the Log the harness handed to fmi2Instantiate.
    let log = unsafe { &*(env as *const Log) };
    let fmt = text(fmt);
    // Anything but "%s" would make a C logger read varargs that are not there.
    assert_eq!(
        fmt, "%s",
        "the FMU must pass its message through a %s format"
    );
    log.push(status, text(arg));
}

/// The FMI 2.0 callback functions logging into `log`.
pub fn callbacks2(log: &Log) -> fmi_sys::fmi2::fmi2CallbackFunctions {
    use fmi_sys::fmi2::*;
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see record2: identical register use for the calls the FMU makes.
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
        >(record2 as Fixed)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log.env(),
    }
}

/// The FMI 3.0 log-message callback.
pub unsafe extern "C" fn record3(
    env: *mut c_void,
    status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Log the harness handed to fmi3Instantiate*.
    let log = unsafe { &*(env as *const Log) };
    log.push(status, text(message));
}

/// What every call must give: a status the standard has (OK, Warning, Discard or Error: these
/// FMUs never return Fatal or Pending), no panic caught at the boundary, and a message for
/// every status but OK when the logger may be called (`must_log`); with logging off in FMI 3.0
/// (`silent`), no message at all. Returns the messages.
pub fn check(
    log: &Log,
    function: &str,
    status: c_int,
    must_log: bool,
    silent: bool,
) -> Vec<Message> {
    let msgs = log.take();
    for m in &msgs {
        assert!(
            !caught_panic(&m.text),
            "{function}: a panic reached the FFI boundary: {}",
            m.text
        );
    }
    assert!(
        (0..=3).contains(&status),
        "{function} returned status {status} (only OK, Warning, Discard, Error are possible)"
    );
    if silent {
        assert!(
            msgs.is_empty(),
            "{function}: loggingOn = false, but the FMU logged {msgs:?}"
        );
    } else if must_log && status != 0 {
        assert!(
            msgs.iter()
                .any(|m| m.status == status && !m.text.is_empty()),
            "{function} returned {status} without a message: {msgs:?}"
        );
    }
    msgs
}

/// Whether `text` is the message of a panic the FMU caught at its boundary: "<function>:
/// internal error (a panic was caught); ...", exactly (a fuzzed category name may quote the
/// words inside another message).
pub fn caught_panic(text: &str) -> bool {
    text.split_once(": ")
        .is_some_and(|(_, rest)| rest.starts_with("internal error (a panic was caught)"))
}
