//! Logging through the importer's variadic `fmi2CallbackLogger`, with log categories.

use super::description::LOG_CATEGORIES;
use fmi_sys::fmi2::*;
use std::ffi::{c_char, CStr, CString};

/// A log category: an index into [`LOG_CATEGORIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Warning = 0,
    Discard = 1,
    Error = 2,
    Fatal = 3,
    Calls = 4,
    Solver = 5,
}

const ALL_INDEX: usize = 6;

impl Category {
    fn c_name(self) -> &'static CStr {
        match self {
            Category::Warning => c"logStatusWarning",
            Category::Discard => c"logStatusDiscard",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
            Category::Calls => c"logCalls",
            Category::Solver => c"logSolver",
        }
    }

    /// Status categories are always reported: an importer must learn why a call failed even
    /// when it did not ask for debug logging.
    fn is_status(self) -> bool {
        matches!(
            self,
            Category::Warning | Category::Discard | Category::Error | Category::Fatal
        )
    }
}

/// The importer's logger and the categories it asked for.
#[derive(Debug)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// A logger calling `callback` with `env` and `instance_name`.
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: CString,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            env,
            instance_name,
            logging_on,
            enabled: [true; LOG_CATEGORIES.len()],
        }
    }

    /// The instance name, as given to fmi2Instantiate.
    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    /// Whether debug messages of `cat` would be sent (to skip formatting them).
    pub fn wants(&self, cat: Category) -> bool {
        cat.is_status()
            || (self.logging_on && (self.enabled[cat as usize] || self.enabled[ALL_INDEX]))
    }

    /// fmi2SetDebugLogging. No names: every category on or off. Names with `on`: exactly those
    /// categories; names with `!on`: those off, the others as they were. An unknown name
    /// changes nothing.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> Result<(), String> {
        let mut enabled = if names.is_empty() || on {
            [names.is_empty() && on; LOG_CATEGORIES.len()]
        } else {
            self.enabled
        };
        for name in names {
            let i = LOG_CATEGORIES
                .iter()
                .position(|(n, _)| n == name)
                .ok_or_else(|| format!("unknown log category \"{name}\""))?;
            enabled[i] = on;
        }
        self.enabled = enabled;
        self.logging_on = enabled.iter().any(|e| *e);
        Ok(())
    }

    /// Sends `message` in `cat` with `status`, if the category is enabled.
    pub fn log(&self, status: fmi2Status, cat: Category, message: &str) {
        if self.wants(cat) {
            log_raw(
                self.callback,
                self.env,
                &self.instance_name,
                status,
                cat.c_name(),
                message,
            );
        }
    }
}

/// Calls `callback` with the message passed as the argument of a "%s" format, so that a `%`
/// in the text is printed, not interpreted; interior NULs are dropped.
pub(super) fn log_raw(
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: &CStr,
    status: fmi2Status,
    category: &CStr,
    message: &str,
) {
    let Some(cb) = callback else { return };
    let text = CString::new(message.replace('\0', "")).unwrap_or_default();
    let format: *const c_char = c"%s".as_ptr();
    // SAFETY: the importer gave us this logger for exactly this use; every pointer passed is a
    // NUL-terminated string that lives until the call returns, and the format consumes one
    // string argument.
    unsafe {
        cb(
            env,
            name.as_ptr(),
            status,
            category.as_ptr(),
            format,
            text.as_ptr(),
        )
    };
}
