//! Logging through the master's `fmi2CallbackLogger` or `fmi3LogMessageCallback`, filtered by
//! `fmi2SetDebugLogging` / `fmi3SetDebugLogging`.
//!
//! FMI 2.0's message is always passed as the argument of the format `"%s"`, never as the format
//! itself (FMI 3.0's callback takes the message, not a format). Errors and fatal errors are
//! always reported; discards whenever logging is on; the other categories only when logging is
//! on and the category is enabled.

use core::ffi::{c_void, CStr};
use core::fmt;
use std::ffi::CString;
use std::io::Write as _;

use super::state::Status;
use super::types::{fmi2CallbackFunctions, fmi2ComponentEnvironment, fmi2Status};
use super::types3::{fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status};

/// A log category declared in `modelDescription.xml`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Informational messages (instantiation, state restored, ...).
    Events,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Category {
    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The category a message of this status is logged under.
    pub const fn of(status: Status) -> Category {
        match status {
            Status::Ok => Category::Events,
            Status::Warning => Category::Warning,
            Status::Discard => Category::Discard,
            Status::Refused | Status::Error => Category::Error,
            Status::Fatal => Category::Fatal,
        }
    }

    const fn c_name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::Warning => c"logStatusWarning",
            Category::Discard => c"logStatusDiscard",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
        }
    }
}

/// The categories of `LogCategories`, in XML order: (name, description, enabled set).
pub const LOG_CATEGORIES: &[(&str, &str, u8)] = &[
    (
        "logEvents",
        "Informational messages",
        Category::Events.bit(),
    ),
    (
        "logStatusWarning",
        "Function calls returning fmi2Warning",
        Category::Warning.bit(),
    ),
    (
        "logStatusDiscard",
        "Function calls returning fmi2Discard",
        Category::Discard.bit(),
    ),
    (
        "logStatusError",
        "Function calls returning fmi2Error",
        Category::Error.bit(),
    ),
    (
        "logStatusFatal",
        "Function calls returning fmi2Fatal",
        Category::Fatal.bit(),
    ),
    ("logAll", "All of the above", ALL),
];

const ALL: u8 = 0x1f;

/// FMI 2.0's `fmi2CallbackLogger` (variadic: called with the format `"%s"`).
type Fmi2Callback = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    *const core::ffi::c_char,
    fmi2Status,
    *const core::ffi::c_char,
    *const core::ffi::c_char,
    ...
);

/// FMI 3.0's `fmi3LogMessageCallback` (the finished message; no instance name).
type Fmi3Callback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Status,
    *const core::ffi::c_char,
    *const core::ffi::c_char,
);

/// Where the messages go: the master's callback of one FMI version, or nowhere (FMI 3.0 allows
/// a NULL `logMessage`).
enum Sink {
    Fmi2(Fmi2Callback, CString),
    Fmi3(Fmi3Callback),
    None,
}

/// The instance's logger: callback, environment, instance name and filter.
pub(crate) struct Logger {
    sink: Sink,
    env: *mut c_void,
    logging_on: bool,
    enabled: u8,
}

impl Logger {
    /// A logger from the master's FMI 2.0 callbacks; `None` if there is no logger callback.
    pub(crate) fn new(
        callbacks: &fmi2CallbackFunctions,
        instance_name: &CStr,
        logging_on: bool,
    ) -> Option<Self> {
        Some(Logger {
            sink: Sink::Fmi2(callbacks.logger?, instance_name.to_owned()),
            env: callbacks.componentEnvironment,
            logging_on,
            enabled: ALL,
        })
    }

    /// A logger from FMI 3.0's `logMessage` and `instanceEnvironment`; a NULL `logMessage`
    /// logs nothing.
    pub(crate) fn new3(
        log_message: fmi3LogMessageCallback,
        env: fmi3InstanceEnvironment,
        logging_on: bool,
    ) -> Self {
        Logger {
            sink: log_message.map_or(Sink::None, Sink::Fmi3),
            env,
            logging_on,
            enabled: ALL,
        }
    }

    /// `fmi2SetDebugLogging`: `categories` empty means all; unknown names are returned as `Err`.
    pub(crate) fn set_debug_logging<'a>(
        &mut self,
        on: bool,
        categories: impl Iterator<Item = &'a CStr>,
    ) -> Result<(), String> {
        let mut enabled = 0u8;
        let mut any = false;
        for c in categories {
            any = true;
            let name = c.to_bytes();
            match LOG_CATEGORIES.iter().find(|(n, _, _)| n.as_bytes() == name) {
                Some((_, _, bits)) => enabled |= bits,
                None => return Err(format!("unknown log category {:?}", c.to_string_lossy())),
            }
        }
        self.logging_on = on;
        self.enabled = if any { enabled } else { ALL };
        Ok(())
    }

    fn is_enabled(&self, category: Category) -> bool {
        match category {
            Category::Error | Category::Fatal => true,
            Category::Discard => self.logging_on,
            _ => self.logging_on && self.enabled & category.bit() != 0,
        }
    }

    /// Log `func: message` with `status`, if the filter lets it through.
    pub(crate) fn log(&self, status: Status, func: &str, message: fmt::Arguments<'_>) {
        let category = Category::of(status);
        if matches!(self.sink, Sink::None) || !self.is_enabled(category) {
            return;
        }
        let mut buf = Vec::with_capacity(128);
        // Writing into a Vec cannot fail.
        let _ = write!(buf, "{func}: {message}");
        for b in &mut buf {
            if *b == 0 {
                *b = b'?';
            }
        }
        buf.push(0);
        let text = buf.as_ptr().cast::<core::ffi::c_char>();
        match &self.sink {
            // SAFETY: the callback comes from the master's fmi2CallbackFunctions and is called
            // with the C signature of fmi2CallbackLogger; every string is NUL-terminated and
            // outlives the call; the format "%s" consumes exactly the one `char*` passed.
            Sink::Fmi2(callback, name) => unsafe {
                callback(
                    self.env,
                    name.as_ptr(),
                    status.into(),
                    category.c_name().as_ptr(),
                    c"%s".as_ptr(),
                    text,
                );
            },
            // SAFETY: the callback is the master's fmi3LogMessageCallback, called with its C
            // signature; both strings are NUL-terminated and outlive the call. FMI 3.0 passes the
            // message itself, never a format.
            Sink::Fmi3(callback) => unsafe {
                callback(self.env, status.into(), category.c_name().as_ptr(), text);
            },
            Sink::None => {}
        }
    }
}
