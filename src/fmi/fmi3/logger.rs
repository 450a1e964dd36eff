//! The host's FMI 3.0 `logMessage` callback as a [`LogSink`], behind the
//! switch FMI 3.0 puts on all logging: with `loggingOn == fmi3False` the
//! callback is never called (FMI 3.0 section 2.3.1) until
//! `fmi3SetDebugLogging` turns logging on.

use super::types::{Fmi3InstanceEnvironment, Fmi3LogMessageCallback, Fmi3Status};
use crate::fmi::core::{Category, LogSink, Status};
use crate::fmi::export::c_abi::c_text;
use crate::fmi::export::log_text::{Environment, category_names};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// A sink that calls `callback(environment, status, category, message)`
/// while `enabled` is set. `#` is doubled: FMI 3.0 reads `#<vr>#` in a
/// message as a reference to a variable.
pub fn sink(
    callback: Fmi3LogMessageCallback,
    environment: Fmi3InstanceEnvironment,
    enabled: Arc<AtomicBool>,
) -> LogSink {
    let environment = Environment(environment);
    let categories = category_names();
    Box::new(move |status: Status, category: Category, message: &str| {
        if !enabled.load(Ordering::Relaxed) {
            return;
        }
        let text = c_text(&message.replace('#', "##"));
        let environment = &environment;
        // SAFETY: the host gave this callback at instantiation for the life of
        // the instance; both strings are NUL-terminated and outlive the call.
        unsafe {
            callback(
                environment.0,
                Fmi3Status::from(status),
                categories[category as usize].as_ptr(),
                text.as_ptr(),
            )
        };
    })
}
