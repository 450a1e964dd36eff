//! Log categories and the logger callback (FMI 2.0 section 2.1.5).

use super::abi::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use std::ffi::CString;

/// Declared log categories: (name, description).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Steps that were discarded (divergence)"),
    (
        "logStatusError",
        "Calls that return fmi2Error: bad arguments, wrong state, rejected values",
    ),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logCalls", "Every FMI function call with its arguments"),
    ("logAll", "All of the above"),
];

/// Index of a category in [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// `logStatusWarning`.
    Warning = 0,
    /// `logStatusDiscard`.
    Discard = 1,
    /// `logStatusError`.
    Error = 2,
    /// `logStatusFatal`.
    Fatal = 3,
    /// `logCalls`.
    Calls = 4,
}

/// The host's logger and which categories are on.
pub struct Logger {
    callback: Option<Fmi2CallbackLogger>,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; 5],
}

// SAFETY: the environment pointer is only handed back to the host's callback,
// which FMI requires to accept calls from the thread that calls the FMU.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for `instance_name`; with `debug_on`, every category is on,
    /// otherwise the status categories only (errors are always reported).
    pub fn new(
        callback: Option<Fmi2CallbackLogger>,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        debug_on: bool,
    ) -> Self {
        let name = CString::new(instance_name.replace('\0', "")).unwrap_or_default();
        Self {
            callback,
            environment,
            instance_name: name,
            enabled: [true, true, true, true, debug_on],
        }
    }

    /// `fmi2SetDebugLogging`: switches the named categories (all if empty).
    /// The status categories Error and Fatal stay on: errors are always reported.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [true, true, true, true, on];
            if !on {
                self.enabled[Category::Warning as usize] = false;
                self.enabled[Category::Discard as usize] = false;
            }
            return Ok(());
        }
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == name) {
                Some(5) => self.enabled = [on, on, true, true, on],
                Some(i) if i == Category::Error as usize || i == Category::Fatal as usize => {}
                Some(i) => self.enabled[i] = on,
                None => return Err(format!("unknown log category '{name}'")),
            }
        }
        Ok(())
    }

    /// True if the category is on (for callers that build costly messages).
    pub fn is_on(&self, category: Category) -> bool {
        self.callback.is_some() && self.enabled[category as usize]
    }

    /// Sends `message` to the host if `category` is on.
    pub fn log(&self, status: Fmi2Status, category: Category, message: &str) {
        let Some(callback) = self.callback else { return };
        if !self.enabled[category as usize] {
            return;
        }
        // The message is a printf format for the host: escape '%'.
        let text = CString::new(message.replace('\0', "").replace('%', "%%")).unwrap_or_default();
        let cat = CString::new(LOG_CATEGORIES[category as usize].0).unwrap_or_default();
        // SAFETY: the callback was given by the host at instantiation; every
        // string passed is NUL-terminated and lives across the call.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                cat.as_ptr(),
                text.as_ptr(),
            )
        };
    }
}
