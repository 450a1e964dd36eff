//! The exported FMI 3.0 life-cycle functions: the version, the three
//! instantiations and freeing, debug logging, initialization, Configuration
//! Mode (structural parameters, the ensemble's `N`), termination and reset.

use super::logger;
use super::state_table::Call;
use super::types::*;
use super::version::{Fmi3, Fmi3Instance};
use crate::fmi::core::{Logger, Status};
use crate::fmi::export::c_abi::text;
use crate::fmi::export::instantiate::{Request, free, instantiate};
use crate::fmi::export::lifecycle::{categories as category_names, exit_initialization_mode, reset, terminate};
use crate::fmi::export::serve::{named, serve};
use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// `fmi3GetVersion`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// The arguments the instantiation functions share.
struct Arguments {
    function: &'static str,
    model_exchange: bool,
    instance_name: Fmi3String,
    token: Fmi3String,
    logging_on: bool,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
}

/// Instantiates the model the token names, or returns null with a logged
/// reason (`refusal`: why this function refuses its other arguments).
///
/// # Safety
/// The strings are null or NUL-terminated; `log_message` is valid with
/// `environment` for the life of the instance.
unsafe fn instantiate3(arguments: Arguments, refusal: Option<String>) -> Fmi3InstanceHandle {
    let enabled = Arc::new(AtomicBool::new(arguments.logging_on));
    // Not `guarded`: a panic before the logger exists has only stderr to tell.
    let Ok(request) = catch_unwind(AssertUnwindSafe(|| {
        let sink = arguments
            .log_message
            .map(|callback| logger::sink(callback, arguments.environment, Arc::clone(&enabled)));
        Request {
            function: arguments.function,
            // SAFETY: null or NUL-terminated by the contract.
            name: unsafe { text(arguments.instance_name) },
            identity: arguments.token,
            model_exchange: arguments.model_exchange,
            refusal,
            logger: Logger::new(sink),
        }
    })) else {
        return std::ptr::null_mut();
    };
    // SAFETY: the token is null or NUL-terminated by the contract.
    unsafe { instantiate::<Fmi3>(request, enabled) }
}

/// `fmi3InstantiateModelExchange`: the models with continuous states (the plant).
///
/// # Safety
/// `instance_name`, `instantiation_token` and `resource_path` are null (the
/// first two are refused) or NUL-terminated; `log_message` is null or valid
/// with `environment` for the life of the instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
) -> Fmi3InstanceHandle {
    let arguments = Arguments {
        function: "fmi3InstantiateModelExchange",
        model_exchange: true,
        instance_name,
        token: instantiation_token,
        logging_on,
        environment,
        log_message,
    };
    // SAFETY: forwarded contract.
    unsafe { instantiate3(arguments, None) }
}

/// `fmi3InstantiateCoSimulation`: event mode, early return and intermediate
/// variables are refused (`hasEventMode`, `mightReturnEarlyFromDoStep` and
/// `providesIntermediateUpdate` are false); `earlyReturnAllowed` is harmless.
///
/// # Safety
/// As for [`fmi3InstantiateModelExchange`]; the intermediate variables are not read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    _required_intermediate_variables: *const Fmi3ValueReference,
    n_required_intermediate_variables: usize,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
    _intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
) -> Fmi3InstanceHandle {
    let refusal = if event_mode_used {
        Some("eventModeUsed = true, but this FMU has no event mode (hasEventMode = false)".to_owned())
    } else if n_required_intermediate_variables > 0 {
        Some(format!(
            "{n_required_intermediate_variables} intermediate variables required, but this FMU has none (providesIntermediateUpdate = false)"
        ))
    } else {
        None
    };
    let arguments = Arguments {
        function: "fmi3InstantiateCoSimulation",
        model_exchange: false,
        instance_name,
        token: instantiation_token,
        logging_on,
        environment,
        log_message,
    };
    // SAFETY: forwarded contract.
    unsafe { instantiate3(arguments, refusal) }
}

/// `fmi3InstantiateScheduledExecution`: not provided (no `<ScheduledExecution>`).
///
/// # Safety
/// As for [`fmi3InstantiateModelExchange`]; the other callbacks are not called.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
    _clock_update: Option<Fmi3ClockUpdateCallback>,
    _lock_preemption: Option<Fmi3PreemptionCallback>,
    _unlock_preemption: Option<Fmi3PreemptionCallback>,
) -> Fmi3InstanceHandle {
    let arguments = Arguments {
        function: "fmi3InstantiateScheduledExecution",
        model_exchange: false,
        instance_name,
        token: instantiation_token,
        logging_on,
        environment,
        log_message,
    };
    let why = "this FMU has no <ScheduledExecution> interface".to_owned();
    // SAFETY: forwarded contract.
    unsafe { instantiate3(arguments, Some(why)) }
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `instance` is null or a live instance; it is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: Fmi3InstanceHandle) {
    // SAFETY: forwarded contract.
    unsafe { free::<Fmi3>(instance) }
}

/// `fmi3SetDebugLogging`: `loggingOn` switches all logging on (with the
/// status categories, or the named ones); off with no category switches
/// all logging off, off with categories switches those off.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: Fmi3InstanceHandle,
    logging_on: Fmi3Boolean,
    n_categories: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    let call = Call::SetDebugLogging;
    let trace = || format!("{}(loggingOn={logging_on}, nCategories={n_categories})", call.name());
    let body = |inst: &mut Fmi3Instance| {
        // SAFETY: `n_categories` strings, each null or NUL-terminated, by the contract.
        let names = match unsafe { category_names(inst, call, categories, n_categories) } {
            Ok(names) => names,
            Err(status) => return status,
        };
        if logging_on {
            inst.extension.store(true, Ordering::Relaxed);
        }
        let status = inst.inner.set_debug_logging(call.name(), logging_on, &names);
        if !logging_on && names.is_empty() && status == Status::Ok {
            inst.extension.store(false, Ordering::Relaxed);
        }
        status
    };
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi3>(instance, call, trace, body) }
}

/// `fmi3EnterInitializationMode`: start (and stop) time, then initialization.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: Fmi3InstanceHandle,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi3Boolean,
    stop_time: f64,
) -> Fmi3Status {
    let call = Call::EnterInitializationMode;
    let trace = || {
        format!(
            "{}(startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})",
            call.name()
        )
    };
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi3>(instance, call, trace, |inst| {
            let status = inst
                .inner
                .setup_experiment(call.name(), start_time, stop_time_defined.then_some(stop_time));
            if status != Status::Ok {
                return status;
            }
            inst.inner.enter_initialization_mode(call.name())
        })
    }
}

/// `fmi3ExitInitializationMode`: Step Mode (co-simulation) or Event Mode (model exchange).
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { exit_initialization_mode::<Fmi3>(instance, Call::ExitInitializationMode) }
}

/// `fmi3Terminate`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: Fmi3InstanceHandle) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { terminate::<Fmi3>(instance, Call::Terminate) }
}

/// `fmi3Reset`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: Fmi3InstanceHandle) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { reset::<Fmi3>(instance, Call::Reset) }
}

/// `fmi3EnterConfigurationMode`: from Instantiated, for a model with
/// structural parameters (the ensemble's `N`); refused otherwise with the reason.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::EnterConfigurationMode;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi3>(instance, call, named(call), |inst| {
            inst.inner.enter_configuration_mode(call.name())
        })
    }
}

/// `fmi3ExitConfigurationMode`: back to Instantiated.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::ExitConfigurationMode;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi3>(instance, call, named(call), |inst| {
            inst.inner.exit_configuration_mode(call.name())
        })
    }
}
