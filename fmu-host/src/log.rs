//! What an FMU says back: the status of a call, the messages of its logger callback (FMI 2.0's
//! variadic one through the C shim `logger.c`, FMI 3.0's plain one directly), and the error a
//! failed call becomes, with the messages logged during it.

use crate::standard::Standard;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::fmt;
use std::io::Write;
use std::sync::Mutex;

/// The status of an FMI call: `fmi2Status` or `fmi3Status` (the same values; FMI 3.0 has no
/// Pending).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// OK.
    Ok,
    /// Warning.
    Warning,
    /// Discard.
    Discard,
    /// Error.
    Error,
    /// Fatal.
    Fatal,
    /// Pending (FMI 2.0's asynchronous DoStep only).
    Pending,
    /// A value outside the enumeration (a broken FMU).
    Invalid(i32),
}

impl Status {
    /// The status from its C value in `standard`.
    pub fn from_c(s: c_int, standard: Standard) -> Status {
        match (s, standard) {
            (0, _) => Status::Ok,
            (1, _) => Status::Warning,
            (2, _) => Status::Discard,
            (3, _) => Status::Error,
            (4, _) => Status::Fatal,
            (5, Standard::Fmi2) => Status::Pending,
            (other, _) => Status::Invalid(other),
        }
    }

    /// The C name in `standard`: `fmi2Discard`, `fmi3Error`, ...
    pub fn name(self, standard: Standard) -> String {
        let name = match self {
            Status::Ok => "OK",
            Status::Warning => "Warning",
            Status::Discard => "Discard",
            Status::Error => "Error",
            Status::Fatal => "Fatal",
            Status::Pending => "Pending",
            Status::Invalid(n) => return format!("invalid status {n}"),
        };
        format!("{}{name}", standard.prefix())
    }
}

/// One message the FMU sent to the logger callback.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogMessage {
    /// The standard of the FMU that sent it.
    pub standard: Standard,
    /// The instance name: the one the FMU passed (FMI 2.0), or the host's name of the
    /// instance (FMI 3.0 passes none).
    pub instance: String,
    /// The status the message is about.
    pub status: Status,
    /// The log category (empty if the FMU passed none).
    pub category: String,
    /// The message, formatted.
    pub text: String,
}

impl fmt::Display for LogMessage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "[{}] {} {}: {}",
            self.instance,
            self.status.name(self.standard),
            self.category,
            self.text
        )
    }
}

/// A call that returned something else than OK (or a NULL instance).
#[derive(Clone, Debug)]
pub struct FmiError {
    /// The standard of the call.
    pub standard: Standard,
    /// The FMI function, e.g. `fmi2DoStep`, with its main arguments.
    pub call: String,
    /// What it returned; None for an instantiation that returned NULL.
    pub status: Option<Status>,
    /// The messages logged during the call.
    pub messages: Vec<LogMessage>,
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.status {
            Some(s) => write!(f, "{} returned {}", self.call, s.name(self.standard))?,
            None => write!(f, "{} returned NULL", self.call)?,
        }
        if self.messages.is_empty() {
            write!(f, " (nothing logged)")?;
        }
        for m in &self.messages {
            write!(f, "\n  {m}")?;
        }
        Ok(())
    }
}

impl std::error::Error for FmiError {}

/// Where the logger callbacks put messages; its address is the componentEnvironment (FMI 2.0)
/// or instanceEnvironment (FMI 3.0) of one instance.
pub struct LogSink {
    messages: Mutex<Vec<LogMessage>>,
    /// Print every message, not only warnings and errors.
    echo_all: bool,
    /// The name FMI 3.0 messages are filed under.
    instance: String,
}

impl LogSink {
    /// An empty sink for the instance `instance`.
    pub fn new(instance: &str, echo_all: bool) -> LogSink {
        LogSink {
            messages: Mutex::new(Vec::new()),
            echo_all,
            instance: instance.to_string(),
        }
    }

    /// The number of messages so far.
    pub fn len(&self) -> usize {
        self.lock().len()
    }

    /// Whether nothing was logged.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The messages from number `mark` on.
    pub fn since(&self, mark: usize) -> Vec<LogMessage> {
        self.lock()
            .get(mark..)
            .map(<[_]>::to_vec)
            .unwrap_or_default()
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<LogMessage>> {
        // A panic while the lock was held cannot leave the Vec inconsistent.
        self.messages.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Files `msg`, printing it to stderr if it is a warning or worse or the sink echoes all.
    fn receive(sink: Option<&LogSink>, msg: LogMessage) {
        let loud = !matches!(msg.status, Status::Ok | Status::Pending);
        if loud || sink.is_none_or(|s| s.echo_all) {
            let _ = writeln!(std::io::stderr(), "{msg}");
        }
        if let Some(sink) = sink {
            sink.lock().push(msg);
        }
    }
}

/// The text of a C string the FMU passed, lossily decoded; empty for NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid during the call.
pub unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the caller passes NULL or a NUL-terminated string valid during the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Receives the formatted message from the C logger shim (`src/logger.c`).
///
/// # Safety
/// `env` is NULL or the `LogSink` of a live FMI 2.0 instance; the strings are NULL or
/// NUL-terminated and valid during the call.
#[no_mangle]
pub unsafe extern "C" fn fmu_host_log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the strings come from the FMU, valid during the call (FMI 2.0 §2.1.5).
    let msg = unsafe {
        LogMessage {
            standard: Standard::Fmi2,
            instance: text(instance),
            status: Status::from_c(status, Standard::Fmi2),
            category: text(category),
            text: text(message),
        }
    };
    // SAFETY: env is the Box<LogSink> address an instance passes as componentEnvironment and
    // keeps alive until after fmi2FreeInstance.
    LogSink::receive(unsafe { (env as *const LogSink).as_ref() }, msg);
}

extern "C" {
    /// The variadic FMI 2.0 logger in `src/logger.c`.
    pub fn fmu_host_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// The FMI 3.0 `fmi3LogMessageCallback`: the message is final text, so no shim is needed.
///
/// # Safety
/// `env` is NULL or the `LogSink` of a live FMI 3.0 instance; the strings are NULL or
/// NUL-terminated and valid during the call.
pub unsafe extern "C" fn log_message3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Box<LogSink> address an instance passes as instanceEnvironment and
    // keeps alive until after fmi3FreeInstance.
    let sink = unsafe { (env as *const LogSink).as_ref() };
    // SAFETY: the strings come from the FMU, valid during the call (FMI 3.0 §2.3.1).
    let msg = unsafe {
        LogMessage {
            standard: Standard::Fmi3,
            instance: sink.map(|s| s.instance.clone()).unwrap_or_default(),
            status: Status::from_c(status, Standard::Fmi3),
            category: text(category),
            text: text(message),
        }
    };
    LogSink::receive(sink, msg);
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CString;

    #[test]
    fn the_c_logger_formats_and_delivers() {
        let sink = LogSink::new("unused", false);
        let env = &sink as *const LogSink as *mut c_void;
        let long = "y".repeat(5000);
        let long_c = CString::new(long.clone()).unwrap();
        // SAFETY: the format matches the arguments; env is a live LogSink.
        unsafe {
            fmu_host_logger(
                env,
                c"inst".as_ptr(),
                0,
                c"logAll".as_ptr(),
                c"%s = %d%%".as_ptr(),
                c"x".as_ptr(),
                42 as c_int,
            );
            fmu_host_logger(
                env,
                c"inst".as_ptr(),
                0,
                c"logAll".as_ptr(),
                c"<%s>".as_ptr(),
                long_c.as_ptr(),
            );
        }
        let m = sink.since(0);
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].text, "x = 42%");
        assert_eq!(m[0].instance, "inst");
        assert_eq!(m[0].category, "logAll");
        assert_eq!(m[0].status, Status::Ok);
        assert_eq!(m[1].text, format!("<{long}>"));
        assert_eq!(m[0].to_string(), "[inst] fmi2OK logAll: x = 42%");
    }

    #[test]
    fn the_fmi3_callback_files_under_the_hosts_name() {
        let sink = LogSink::new("arm", false);
        let env = &sink as *const LogSink as *mut c_void;
        // SAFETY: env is a live LogSink; the strings are NUL-terminated or NULL.
        unsafe {
            log_message3(env, 3, c"logStatusError".as_ptr(), c"bad #".as_ptr());
            log_message3(env, 0, std::ptr::null(), c"quiet".as_ptr());
        }
        let m = sink.since(0);
        assert_eq!(m[0].to_string(), "[arm] fmi3Error logStatusError: bad #");
        assert_eq!((m[1].category.as_str(), m[1].status), ("", Status::Ok));
        assert_eq!(Status::from_c(5, Standard::Fmi3), Status::Invalid(5));
        assert_eq!(Status::Pending.name(Standard::Fmi2), "fmi2Pending");
    }
}
