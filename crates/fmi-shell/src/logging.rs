//! Log messages through the master's logger callback: `"%s"` as the format (so a message containing
//! `%` is shown as text), the master's componentEnvironment, and the instance name.

use crate::fmi2::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use crate::fmi3::types::{fmi3LogMessageCallback, fmi3Status};
use std::ffi::CString;

/// The log categories of every FMU built on this shell, with their descriptions; `{fmi}` stands for
/// the prefix of the standard whose model description declares them (`fmi2`, `fmi3`: each names
/// its own status values and functions, [`crate::model_description::log_categories`]).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls that return {fmi}Error or {fmi}Fatal",
    ),
    (
        "logStatusWarning",
        "Calls that return {fmi}Warning or {fmi}Discard",
    ),
    (
        "logEvents",
        "Initialization, steps, resets and FMU-state operations",
    ),
    ("logFmiCalls", "Every {fmi} function call, by name"),
    ("logAll", "All of the above"),
];

/// A category of [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Errors (always reported, whatever `loggingOn` says).
    StatusError,
    /// Warnings and discarded steps (always reported).
    StatusWarning,
    /// Lifecycle events (only with debug logging on).
    Events,
    /// Function calls (only with debug logging on).
    FmiCalls,
}

impl Category {
    fn index(self) -> usize {
        self as usize
    }
    fn name(self) -> &'static str {
        LOG_CATEGORIES[self.index()].0
    }
}

/// The master's logger callback, in the form of the standard the instance was created through.
#[derive(Debug, Clone, Copy)]
enum Callback {
    /// FMI 2.0: `logger(env, instanceName, status, category, format, ...)`.
    Fmi2(fmi2CallbackLogger),
    /// FMI 3.0: `logMessage(instanceEnvironment, status, category, message)`.
    Fmi3(fmi3LogMessageCallback),
}

/// The master's logger with the instance's debug-logging settings.
#[derive(Debug)]
pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    debug_categories: [bool; 4],
}

// SAFETY: the environment pointer is only handed back to the master's own callback; the FMI
// standard lets an instance be used from any one thread at a time, so moving it is sound.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for `instance_name`; `logging_on` enables every debug category.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name: to_c_string(instance_name),
            debug_categories: [logging_on; 4],
        }
    }

    /// A logger for an instance created with `fmi3Instantiate*`: FMI 3.0's callback has no
    /// instance-name argument, so the name only appears where the shell writes it into a message.
    pub fn new_fmi3(
        callback: fmi3LogMessageCallback,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            environment,
            instance_name: to_c_string(instance_name),
            debug_categories: [logging_on; 4],
        }
    }

    /// The instance name.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// `fmi2SetDebugLogging`: with no categories, `on` applies to all of them. Returns the unknown
    /// category names, which are refused.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.debug_categories = [on; 4];
            return Ok(());
        }
        let mut wanted = self.debug_categories;
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == name) {
                Some(4) => wanted = [on; 4],
                Some(i) => wanted[i] = on,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(format!(
                        "unknown log category '{name}'; known: {}",
                        known.join(", ")
                    ));
                }
            }
        }
        self.debug_categories = wanted;
        Ok(())
    }

    /// Whether a message of `category` would reach the master.
    pub fn enabled(&self, category: Category) -> bool {
        match category {
            Category::StatusError | Category::StatusWarning => true,
            _ => self.debug_categories[category.index()],
        }
    }

    /// Sends `message` to the master if its category is enabled.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let message = to_c_string(message);
        let category = to_c_string(category.name());
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                // SAFETY: the master gave us this callback for this purpose; every pointer passed is
                // a NUL-terminated string alive for the call, and the format "%s" consumes exactly
                // the one variadic argument passed, so no message text is ever read as a format.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status,
                        category.as_ptr(),
                        c"%s".as_ptr(),
                        message.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(callback)) => {
                // SAFETY: the master's callback of fmi3Instantiate*, called with its own environment
                // and two NUL-terminated strings alive for the call (FMI 3.0 has no format string).
                unsafe {
                    callback(
                        self.environment,
                        fmi3Status::from(status),
                        category.as_ptr(),
                        message.as_ptr(),
                    );
                }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }
}

/// A C string of `s` with interior NULs replaced, so no message is ever lost.
pub fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}
