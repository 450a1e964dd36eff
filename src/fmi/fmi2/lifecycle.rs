//! The exported FMI 2.0 life-cycle functions: the platform and version,
//! instantiation and freeing, debug logging, the experiment, initialization,
//! termination and reset.

use super::logger;
use super::state_table::Call;
use super::types::*;
use super::version::{Fmi2, Fmi2Instance};
use crate::fmi::core::Logger;
use crate::fmi::core::logging::CATEGORIES;
use crate::fmi::export::c_abi::text;
use crate::fmi::export::instantiate::{Request, free, instantiate};
use crate::fmi::export::lifecycle::{categories as category_names, exit_initialization_mode, reset, terminate};
use crate::fmi::export::serve::{named, serve};
use std::ffi::c_char;
use std::panic::catch_unwind;

/// `fmi2GetTypesPlatform`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: picks the model by the GUID of its model description.
///
/// # Safety
/// `instance_name`, `fmu_guid` and `fmu_resource_location` are null (the first
/// two are refused) or NUL-terminated strings; `functions` is null (refused)
/// or valid, with its logger and environment, for the life of the instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    _fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    _logging_on: Fmi2Boolean,
) -> Fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // Not `guarded`: a panic before the logger exists has only stderr to tell.
    let Ok(request) = catch_unwind(|| {
        // SAFETY: non-null, valid for the instance's life by the contract.
        let functions = unsafe { &*functions };
        // SAFETY: null or NUL-terminated by the contract.
        let name = unsafe { text(instance_name) };
        let sink = functions.logger.map(|callback| {
            logger::sink(
                callback,
                functions.component_environment,
                name.as_deref().unwrap_or("?"),
            )
        });
        let refusal = (fmu_type != FMI2_CO_SIMULATION && fmu_type != FMI2_MODEL_EXCHANGE)
            .then(|| format!("fmuType {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"));
        Request {
            function: "fmi2Instantiate",
            name,
            identity: fmu_guid,
            model_exchange: fmu_type == FMI2_MODEL_EXCHANGE,
            refusal,
            // Statuses are reported whatever loggingOn says; the call trace
            // waits for fmi2SetDebugLogging (see core::logging).
            logger: Logger::new(sink),
        }
    }) else {
        return std::ptr::null_mut();
    };
    // SAFETY: `fmu_guid` is null or NUL-terminated by the contract.
    unsafe { instantiate::<Fmi2>(request, ()) }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is null or a live instance not used by another thread; it is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    // SAFETY: forwarded contract.
    unsafe { free::<Fmi2>(c) }
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `categories` is null (refused if `n > 0`) or points to `n` pointers,
/// each null (refused) or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    let call = Call::SetDebugLogging;
    let trace = || format!("{}(loggingOn={logging_on}, nCategories={n})", call.name());
    let body = |inst: &mut Fmi2Instance| {
        if n > CATEGORIES.len() {
            return inst.fail(
                call,
                &format!(
                    "nCategories = {n} is more than the {} categories this FMU declares",
                    CATEGORIES.len()
                ),
            );
        }
        // SAFETY: `categories` holds `n` strings by the contract.
        match unsafe { category_names(inst, call, categories, n) } {
            Ok(names) => inst.inner.set_debug_logging(call.name(), logging_on != 0, &names),
            Err(status) => status,
        }
    };
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi2>(c, call, trace, body) }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    let call = Call::SetupExperiment;
    let trace = || {
        format!(
            "{}(startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})",
            call.name()
        )
    };
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, trace, |inst| {
            inst.inner
                .setup_experiment(call.name(), start_time, (stop_time_defined != 0).then_some(stop_time))
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    let call = Call::EnterInitializationMode;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, named(call), |inst| {
            inst.inner.enter_initialization_mode(call.name())
        })
    }
}

/// `fmi2ExitInitializationMode`: the instance enters `stepComplete`
/// (co-simulation) or event mode (model exchange).
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { exit_initialization_mode::<Fmi2>(c, Call::ExitInitializationMode) }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { terminate::<Fmi2>(c, Call::Terminate) }
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { reset::<Fmi2>(c, Call::Reset) }
}

#[cfg(test)]
#[allow(clippy::panic, clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::fmi::core::Model;
    use crate::fmi::fmi2::Fmi2Description;
    use crate::fmi::fmi2::entry::fmi2DoStep;
    use crate::fmi::models::PlantFmu;
    use std::ffi::{CStr, CString};
    use std::sync::Mutex;

    type Seen = Mutex<Vec<String>>;

    /// The logger, without the variadic tail: the fixed arguments are
    /// passed alike on the supported targets (test code only).
    extern "C" fn record(
        env: Fmi2ComponentEnvironment,
        _: Fmi2String,
        _: Fmi2Status,
        _: Fmi2String,
        message: Fmi2String,
    ) {
        // SAFETY: the tests pass a live `Seen` as the environment and a C string.
        let (seen, text) = unsafe { (&*(env as *const Seen), CStr::from_ptr(message)) };
        seen.lock().unwrap().push(text.to_string_lossy().into_owned());
    }

    fn plant_guid() -> String {
        let table = PlantFmu::build_table().unwrap();
        Fmi2Description::of::<PlantFmu>(&table).unwrap().guid
    }

    /// Instantiates the plant, its messages recorded in `seen` (if given),
    /// which must outlive the instance.
    fn instantiate_logged(name: &str, guid: &str, seen: Option<&Seen>) -> Fmi2Component {
        type Fixed = extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, Fmi2Status, Fmi2String, Fmi2String);
        // SAFETY: see `record`.
        let logger = unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(record) };
        let functions = Fmi2CallbackFunctions {
            logger: seen.map(|_| logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: seen.map_or(std::ptr::null_mut(), |seen| {
                seen as *const Seen as Fmi2ComponentEnvironment
            }),
        };
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        // SAFETY: valid strings and callbacks for the duration of the call.
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &functions,
                0,
                0,
            )
        }
    }

    fn instantiate(name: &str, guid: &str) -> Fmi2Component {
        instantiate_logged(name, guid, None)
    }

    #[test]
    fn a_panic_inside_a_call_is_caught_and_leaves_the_instance_in_error() {
        let c = instantiate("test", &plant_guid());
        assert!(!c.is_null());
        // SAFETY: `c` is a live instance.
        let status = unsafe { serve::<Fmi2>(c, Call::DoStep, String::new, |_| panic!("provoked")) };
        assert_eq!(status, Fmi2Status::Error);
        // SAFETY: `c` is a live instance.
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error, "in the error state");
            assert_eq!(fmi2Reset(c), Fmi2Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn null_component_unknown_guid_and_empty_name_are_refused() {
        assert!(instantiate("test", "{not-a-guid}").is_null());
        assert!(instantiate("", &plant_guid()).is_null());
        // SAFETY: null is allowed and must be refused.
        unsafe {
            assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 0.01, 0), Fmi2Status::Error);
            fmi2FreeInstance(std::ptr::null_mut());
        }
    }

    /// FMI asks for a non-empty instance name; a blank one names nothing in
    /// a log: both versions refuse it, with a message.
    #[test]
    fn a_name_of_spaces_is_refused_with_a_message() {
        let seen = Seen::default();
        assert!(instantiate_logged("   ", &plant_guid(), Some(&seen)).is_null());
        assert!(
            seen.lock()
                .unwrap()
                .iter()
                .any(|m| m.contains("fmi2Instantiate: instanceName is blank")),
            "{seen:?}"
        );
    }
}
