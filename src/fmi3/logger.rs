//! Logging through the importer's `fmi3LogMessageCallback`: plain text, no format, and no call
//! at all while logging is off (FMI 3.0 §2.3.1: `loggingOn = false` forbids every call).

use super::description::LOG_CATEGORIES;
use fmi_sys::fmi3::*;
use std::ffi::{CStr, CString};

/// A log category: an index into [`LOG_CATEGORIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Warning = 0,
    Discard = 1,
    Error = 2,
    Fatal = 3,
    Events = 4,
    Calls = 5,
    Solver = 6,
}

impl Category {
    fn c_name(self) -> &'static CStr {
        match self {
            Category::Warning => c"logStatusWarning",
            Category::Discard => c"logStatusDiscard",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
            Category::Events => c"logEvents",
            Category::Calls => c"logCalls",
            Category::Solver => c"logSolver",
        }
    }
}

/// The importer's callback and what it asked for.
#[derive(Debug)]
pub struct Logger {
    callback: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    logging_on: bool,
    /// Enabled categories, bit i for `LOG_CATEGORIES[i]`. With logging on, the status
    /// categories (bits 0–3) start enabled and the debug ones off.
    enabled: u32,
}

const STATUS: u32 = 0b1111;
const ALL: u32 = (1 << LOG_CATEGORIES.len()) - 1;

impl Logger {
    /// A logger calling `callback` with `env`; silent unless `logging_on`.
    pub fn new(
        callback: fmi3LogMessageCallback,
        env: fmi3InstanceEnvironment,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            env,
            logging_on,
            enabled: if logging_on { ALL } else { STATUS },
        }
    }

    /// Whether a message of `cat` would be sent (to skip formatting it).
    pub fn wants(&self, cat: Category) -> bool {
        self.logging_on && self.callback.is_some() && self.enabled & (1 << cat as u32) != 0
    }

    /// fmi3SetDebugLogging. No names: logging on or off, every category. Names with `on`:
    /// logging on, exactly those categories; names with `!on`: those off. An unknown name
    /// changes nothing.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> Result<(), String> {
        let mut mask = 0;
        for name in names {
            let i = LOG_CATEGORIES
                .iter()
                .position(|(n, _)| n == name)
                .ok_or_else(|| format!("unknown log category \"{name}\""))?;
            mask |= 1 << i;
        }
        match (names.is_empty(), on) {
            (true, _) => (self.logging_on, self.enabled) = (on, ALL),
            (false, true) => (self.logging_on, self.enabled) = (true, mask),
            (false, false) => self.enabled &= !mask,
        }
        Ok(())
    }

    /// Sends `message` in `cat` with `status`, if logging is on and `cat` enabled. A `#` is
    /// doubled: FMI 3.0 reads `#vr#` as a variable reference.
    pub fn log(&self, status: fmi3Status, cat: Category, message: &str) {
        if !self.wants(cat) {
            return;
        }
        let Some(cb) = self.callback else { return };
        let text = CString::new(message.replace('\0', "").replace('#', "##")).unwrap_or_default();
        // SAFETY: the importer gave us this callback for exactly this use; both strings are
        // NUL-terminated and live until the call returns.
        unsafe { cb(self.env, status, cat.c_name().as_ptr(), text.as_ptr()) };
    }
}
