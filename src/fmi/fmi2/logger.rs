//! The host's FMI 2.0 logger callback as a [`LogSink`].

use super::types::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use crate::fmi::core::{Category, LogSink, Status};
use crate::fmi::export::c_abi::c_text;
use crate::fmi::export::log_text::{Environment, category_names};

/// A sink that calls `callback(environment, instance_name, status, category,
/// message)`. The message is passed as the printf format with its `%`
/// escaped, and no arguments.
pub fn sink(callback: Fmi2CallbackLogger, environment: Fmi2ComponentEnvironment, instance_name: &str) -> LogSink {
    let environment = Environment(environment);
    let name = c_text(instance_name);
    let categories = category_names();
    Box::new(move |status: Status, category: Category, message: &str| {
        let text = c_text(&message.replace('%', "%%"));
        let environment = &environment;
        // SAFETY: the host gave this callback at instantiation for the life of
        // the instance; every string passed is NUL-terminated and outlives the call.
        unsafe {
            callback(
                environment.0,
                name.as_ptr(),
                Fmi2Status::from(status),
                categories[category as usize].as_ptr(),
                text.as_ptr(),
            )
        };
    })
}
