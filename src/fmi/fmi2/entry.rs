//! The exported `fmi2*` functions: the only code that touches the master's
//! pointers. Each function turns its C arguments into slices and strings
//! (refusing null pointers), asks the state table whether the call is allowed
//! now, and hands the call to the version-neutral instance, catching any
//! panic so that none unwinds into the host.
//!
//! Each function's `# Safety` section says what the caller must guarantee:
//! pointers that are null (refused with an error and a message) or valid for
//! the counts given, NUL-terminated strings, and instances and FMU states
//! that this library handed out and that are not yet freed. Within that
//! contract no argument makes a function crash, hang or write out of bounds.

use super::logger;
use super::model_description::Fmi2Description;
use super::state_table::{Call, Interface};
use super::types::*;
use crate::fmi::c_abi::{
    OwnedStates, StateCalls, guarded, install_panic_hook, panic_message, slice, slice_mut, strings,
};
use crate::fmi::core::identity_cache::IdentityCells;
use crate::fmi::core::logging::CATEGORIES;
use crate::fmi::core::{Category, CoSimulation, Instance, Logger, ModelState, Session, Status};
use crate::fmi::models::registry::{INSTANTIABLE_MODELS, Visitor, for_each_instantiable_model};
use std::ffi::{CStr, CString, c_char, c_int};
use std::panic::catch_unwind;
use std::sync::Arc;

/// What the master's `fmi2Component` points to.
pub struct Fmi2Instance {
    pub(super) inner: Box<dyn Instance>,
    /// The strings of the last `fmi2GetString`, valid until the next call.
    strings: Vec<CString>,
    /// The FMU states this instance handed out and the master has not freed.
    states: OwnedStates,
    /// Instantiated as `fmi2ModelExchange` (else co-simulation).
    pub(super) model_exchange: bool,
}

impl Fmi2Instance {
    /// Refuses a count of values larger than the model has variables, before
    /// any memory is touched or allocated for it.
    pub(super) fn check_count(&mut self, call: Call, n: usize) -> Result<(), Status> {
        let count = self.inner.value_count();
        if n > count {
            return Err(self.inner.fail(&format!(
                "{}: nvr = {n} is more than the {count} variables of {}",
                call.name(),
                self.inner.identifier()
            )));
        }
        Ok(())
    }

    /// The FMU-state functions over this instance's states.
    fn state_calls(&mut self, call: Call) -> StateCalls<'_> {
        StateCalls {
            states: &mut self.states,
            inner: self.inner.as_mut(),
            call: call.name(),
            argument: "FMUstate",
            model_exchange: self.model_exchange,
        }
    }
}

/// Serves `call` on the instance behind `c`: logs the call trace (if on),
/// checks the state table, runs `body`, and turns a panic into an error.
pub(super) fn serve(
    c: Fmi2Component,
    call: Call,
    trace: impl FnOnce() -> String,
    body: impl FnOnce(&mut Fmi2Instance) -> Status,
) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    // SAFETY: a non-null component is a live pointer from fmi2Instantiate,
    // used by one thread at a time (the calling contract above).
    let instance: &mut Fmi2Instance = unsafe { &mut *(c as *mut Fmi2Instance) };
    let raw: *mut Fmi2Instance = instance;
    let outcome = guarded(|| {
        let logger = instance.inner.logger();
        if logger.is_on(Category::Calls) {
            logger.log(Status::Ok, Category::Calls, &trace());
        }
        let state = instance.inner.state();
        if !call.allowed_in(state) {
            return instance.inner.fail(&format!(
                "{}: illegal call sequence: not allowed in state {}",
                call.name(),
                state.name()
            ));
        }
        let interface = if instance.model_exchange {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        };
        if ![Interface::Both, interface].contains(&call.interface()) {
            let kind = if instance.model_exchange {
                "model-exchange"
            } else {
                "co-simulation"
            };
            return instance
                .inner
                .fail(&format!("{}: not available to a {kind} instance", call.name()));
        }
        body(instance)
    });
    let status = match outcome {
        Ok(status) => status,
        // SAFETY: the closure's borrow of the instance ended with the unwinding.
        Err(payload) => unsafe { &mut *raw }.inner.fail(&format!(
            "{}: internal error (a panic was caught at the FMI boundary: {})",
            call.name(),
            panic_message(payload.as_ref())
        )),
    };
    status.into()
}

pub(super) fn null(instance: &mut Fmi2Instance, call: Call, argument: &str) -> Status {
    instance
        .inner
        .fail(&format!("{}: {argument} is a null pointer", call.name()))
}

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

/// The FMI 2.0 GUID of each instantiable model, filled on first use (why
/// this is not mutable state: see [`crate::fmi::core::identity_cache`]).
static FMI2_GUIDS: IdentityCells<INSTANTIABLE_MODELS> = IdentityCells::new();

/// Finds the model whose FMI 2.0 GUID is `guid` and instantiates it.
struct Instantiate {
    guid: String,
    /// Models visited so far: the next one's index in [`FMI2_GUIDS`].
    visited: usize,
    model_exchange: bool,
    logger: Option<Logger>,
    instance: Option<Box<dyn Instance>>,
    problems: Vec<String>,
}

impl Visitor for Instantiate {
    fn visit<M: CoSimulation>(&mut self) {
        let index = self.visited;
        self.visited += 1;
        if self.logger.is_none() {
            return;
        }
        let guid_of_m = || Ok(Fmi2Description::of::<M>(&M::build_table()?)?.guid);
        match FMI2_GUIDS.matches(index, &self.guid, guid_of_m) {
            Ok(true) => {}
            Ok(false) => return,
            Err(message) => return self.problems.push(format!("{}: {message}", M::IDENTIFIER)),
        }
        let table = match M::build_table() {
            Ok(table) => table,
            Err(message) => return self.problems.push(format!("{}: {message}", M::IDENTIFIER)),
        };
        let Some(logger) = self.logger.take() else { return };
        match Session::<M>::new(Arc::new(table), logger) {
            Ok(mut session) => {
                if self.model_exchange && session.model_exchange().is_none() {
                    session.logger().log(
                        Status::Error,
                        Category::Error,
                        &format!(
                            "fmi2Instantiate: {} supports co-simulation only (fmuType must be fmi2CoSimulation)",
                            M::IDENTIFIER
                        ),
                    );
                } else {
                    self.instance = Some(Box::new(session));
                }
            }
            Err((logger, message)) => {
                logger.log(
                    Status::Error,
                    Category::Error,
                    &format!("fmi2Instantiate: {}: {message}", M::IDENTIFIER),
                );
            }
        }
    }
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
    install_panic_hook();
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, valid for the instance's life by the contract.
        let functions = unsafe { &*functions };
        let name = (!instance_name.is_null())
            // SAFETY: NUL-terminated by the contract.
            .then(|| unsafe { CStr::from_ptr(instance_name) }.to_string_lossy().into_owned());
        let sink = functions.logger.map(|callback| {
            logger::sink(
                callback,
                functions.component_environment,
                name.as_deref().unwrap_or("?"),
            )
        });
        // Statuses are reported whatever loggingOn says; the call trace waits
        // for fmi2SetDebugLogging (see core::logging).
        let logger = Logger::new(sink);
        let refuse = |logger: &Logger, message: &str| {
            logger.log(Status::Error, Category::Error, &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        match &name {
            None => return refuse(&logger, "instanceName is a null pointer"),
            Some(n) if n.is_empty() => return refuse(&logger, "instanceName is empty"),
            Some(_) => {}
        }
        if fmu_type != FMI2_CO_SIMULATION && fmu_type != FMI2_MODEL_EXCHANGE {
            return refuse(
                &logger,
                &format!("fmuType {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"),
            );
        }
        if fmu_guid.is_null() {
            return refuse(&logger, "fmuGUID is a null pointer");
        }
        // SAFETY: NUL-terminated by the contract.
        let guid = unsafe { CStr::from_ptr(fmu_guid) }.to_string_lossy().into_owned();
        let mut finder = Instantiate {
            guid,
            visited: 0,
            model_exchange: fmu_type == FMI2_MODEL_EXCHANGE,
            logger: Some(logger),
            instance: None,
            problems: Vec::new(),
        };
        for_each_instantiable_model(&mut finder);
        match (finder.instance, finder.logger) {
            (Some(inner), _) => Box::into_raw(Box::new(Fmi2Instance {
                inner,
                strings: Vec::new(),
                states: OwnedStates::default(),
                model_exchange: finder.model_exchange,
            })) as Fmi2Component,
            (None, Some(logger)) => {
                let mut message = format!(
                    "GUID {} matches none of this binary's models (is the modelDescription.xml from another build?)",
                    finder.guid
                );
                if !finder.problems.is_empty() {
                    message.push_str(&format!("; {}", finder.problems.join("; ")));
                }
                refuse(&logger, &message)
            }
            // The model was found but could not be built (logged).
            (None, None) => std::ptr::null_mut(),
        }
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is null or a live instance not used by another thread; it is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: created by Box::into_raw in fmi2Instantiate, freed once.
        drop(unsafe { Box::from_raw(c as *mut Fmi2Instance) });
    });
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
    serve(
        c,
        call,
        || format!("{}(loggingOn={logging_on}, nCategories={n})", call.name()),
        |inst| {
            if n > CATEGORIES.len() {
                return inst.inner.fail(&format!(
                    "{}: nCategories = {n} is more than the {} categories this FMU declares",
                    call.name(),
                    CATEGORIES.len()
                ));
            }
            // SAFETY: `categories` holds `n` strings by the contract.
            let Some(list) = (unsafe { slice(categories, n) }) else {
                return null(inst, call, "categories");
            };
            // SAFETY: each is NUL-terminated or null by the contract.
            match unsafe { strings(list) } {
                Ok(names) => inst.inner.set_debug_logging(call.name(), logging_on != 0, &names),
                Err(i) => null(inst, call, &format!("categories[{i}]")),
            }
        },
    )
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
    serve(
        c,
        call,
        || {
            format!(
                "{}(startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})",
                call.name()
            )
        },
        |inst| {
            inst.inner
                .setup_experiment(call.name(), start_time, (stop_time_defined != 0).then_some(stop_time))
        },
    )
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    let call = Call::EnterInitializationMode;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| inst.inner.enter_initialization_mode(call.name()),
    )
}

/// `fmi2ExitInitializationMode`: the instance enters `stepComplete`
/// (co-simulation) or event mode (model exchange).
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    let call = Call::ExitInitializationMode;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            let next = if inst.model_exchange {
                ModelState::EventMode
            } else {
                ModelState::StepMode
            };
            inst.inner.exit_initialization_mode(call.name(), next)
        },
    )
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    let call = Call::Terminate;
    serve(c, call, || call.name().to_owned(), |inst| inst.inner.terminate())
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    let call = Call::Reset;
    serve(c, call, || call.name().to_owned(), |inst| inst.inner.reset(call.name()))
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements, `value`'s writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    let call = Call::GetReal;
    serve(
        c,
        call,
        || format!("{}(nvr={n})", call.name()),
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            inst.inner.get_real(call.name(), vrs, out)
        },
    )
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// readable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    let call = Call::SetReal;
    serve(
        c,
        call,
        || {
            // SAFETY: arrays of `n` elements by the contract (read only when
            // the trace is on, and only for short calls).
            let shown = (n <= 16).then(|| unsafe { slice(vr, n).zip(slice(value, n)) });
            format!("{}(nvr={n}, vr, value = {shown:?})", call.name())
        },
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(values)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            inst.inner.set_real(call.name(), vrs, values)
        },
    )
}

/// This project has no Integer variables: any value reference is refused by
/// name (`nvr = 0` is a valid empty call).
fn no_integers(inst: &mut Fmi2Instance, call: Call, vrs: &[u32]) -> Status {
    match vrs.first() {
        None => Status::Ok,
        Some(&vr) => match inst.inner.describe(vr) {
            Some((name, kind)) => inst.inner.fail(&format!(
                "{}: {name} (value reference {vr}) is a {kind}, not an Integer (this FMU has no Integer variables)",
                call.name()
            )),
            None => inst
                .inner
                .fail(&format!("{}: unknown value reference {vr}", call.name())),
        },
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements (`value` is not written).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut c_int,
) -> Fmi2Status {
    let call = Call::GetInteger;
    serve(
        c,
        call,
        || format!("{}(nvr={n})", call.name()),
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(_)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            no_integers(inst, call, vrs)
        },
    )
}

/// `fmi2SetInteger`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// readable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const c_int,
) -> Fmi2Status {
    let call = Call::SetInteger;
    serve(
        c,
        call,
        || format!("{}(nvr={n})", call.name()),
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(_)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            no_integers(inst, call, vrs)
        },
    )
}

/// `fmi2GetBoolean`: nothing is written unless every value reference is good.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements, `value`'s writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let call = Call::GetBoolean;
    serve(
        c,
        call,
        || format!("{}(nvr={n})", call.name()),
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            let mut values = vec![false; vrs.len()];
            let status = inst.inner.get_boolean(call.name(), vrs, &mut values);
            if status < Status::Error {
                for (o, v) in out.iter_mut().zip(values) {
                    *o = Fmi2Boolean::from(v);
                }
            }
            status
        },
    )
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// readable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    let call = Call::SetBoolean;
    serve(
        c,
        call,
        || format!("{}(nvr={n})", call.name()),
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(values)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            let values: Vec<bool> = values.iter().map(|&b| b != 0).collect();
            inst.inner.set_boolean(call.name(), vrs, &values)
        },
    )
}

/// `fmi2GetString`: the strings stay valid until the next call on the instance.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements, `value`'s writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    let call = Call::GetString;
    serve(
        c,
        call,
        || format!("{}(nvr={n})", call.name()),
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            let mut texts = Vec::with_capacity(vrs.len());
            let status = inst.inner.get_string(call.name(), vrs, &mut texts);
            if status < Status::Error {
                inst.strings = texts
                    .iter()
                    .map(|t| CString::new(t.replace('\0', "")).unwrap_or_default())
                    .collect();
                for (o, s) in out.iter_mut().zip(&inst.strings) {
                    *o = s.as_ptr();
                }
            }
            status
        },
    )
}

/// `fmi2SetString`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements, each `value[i]` null (refused) or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    let call = Call::SetString;
    serve(
        c,
        call,
        || format!("{}(nvr={n})", call.name()),
        |inst| {
            if let Err(status) = inst.check_count(call, n) {
                return status;
            }
            // SAFETY: arrays of `n` elements by the contract.
            let (Some(vrs), Some(values)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
                return null(inst, call, "vr or value");
            };
            // SAFETY: each is NUL-terminated or null by the contract.
            match unsafe { strings(values) } {
                Ok(texts) => inst.inner.set_string(call.name(), vrs, &texts),
                Err(i) => null(inst, call, &format!("value[{i}]")),
            }
        },
    )
}

/// `fmi2GetFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `state` is null (refused) or writable and holds null or a state this
/// instance handed out (anything else is refused).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    let call = Call::GetFmuState;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `state` is null or writable by the contract.
            unsafe { inst.state_calls(call).get(state) }
        },
    )
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `state` is null (refused) or any pointer: only a live state this
/// instance handed out is used, anything else is refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    let call = Call::SetFmuState;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| inst.state_calls(call).set(state),
    )
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `state` is null or writable; `*state` is null, or a live state this
/// instance handed out (freed, and `*state` set to null), anything else is refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    let call = Call::FreeFmuState;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `state` is null or writable by the contract.
            unsafe { inst.state_calls(call).free(state) }
        },
    )
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `state` is null (refused) or any pointer (only a live state of this
/// instance is used); `size` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    let call = Call::SerializedFmuStateSize;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `size` is null or writable by the contract.
            unsafe { inst.state_calls(call).serialized_size(state, size) }
        },
    )
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `state` is null (refused) or any pointer (only a live state of this
/// instance is used); `bytes` is null (refused) or points to `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut c_char,
    size: usize,
) -> Fmi2Status {
    let call = Call::SerializeFmuState;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `bytes` is null or holds `size` writable bytes by the contract.
            unsafe { inst.state_calls(call).serialize(state, bytes as *mut u8, size) }
        },
    )
}

/// `fmi2DeSerializeFMUstate`: the state is checked as fresh values are
/// before it is accepted (a valid checksum is not enough).
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `bytes` is null (refused if `size > 0`) or points to `size` readable
/// bytes; `state` is null (refused) or writable and holds null or a state this instance
/// handed out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const c_char,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    let call = Call::DeSerializeFmuState;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: the arrays and `state` as the contract says.
            unsafe { inst.state_calls(call).deserialize(bytes as *const u8, size, state) }
        },
    )
}

/// A function this FMU declares it does not provide: refused with the reason.
fn not_provided(inst: &mut Fmi2Instance, call: Call, why: &str) -> Status {
    inst.inner
        .fail(&format!("{}: not provided by this FMU ({why})", call.name()))
}

/// `fmi2GetDirectionalDerivative`: not provided.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); the arrays are not read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: usize,
    _known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Fmi2Status {
    let call = Call::GetDirectionalDerivative;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| not_provided(inst, call, "providesDirectionalDerivative = false"),
    )
}

/// `fmi2SetRealInputDerivatives`: not provided.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); the arrays are not read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Fmi2Status {
    let call = Call::SetRealInputDerivatives;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| not_provided(inst, call, "canInterpolateInputs = false"),
    )
}

/// `fmi2GetRealOutputDerivatives`: not provided.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); the arrays are not read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Fmi2Status {
    let call = Call::GetRealOutputDerivatives;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| not_provided(inst, call, "maxOutputDerivativeOrder = 0"),
    )
}

/// `fmi2DoStep`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current: f64,
    step: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    let call = Call::DoStep;
    serve(
        c,
        call,
        || {
            format!(
                "{}(currentCommunicationPoint={current}, communicationStepSize={step})",
                call.name()
            )
        },
        |inst| inst.inner.do_step(call.name(), current, step),
    )
}

/// `fmi2CancelStep`: steps are never pending, so the state table never allows it.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    let call = Call::CancelStep;
    serve(c, call, || call.name().to_owned(), |_| Status::Error)
}

/// `fmi2GetStatus`: no step is ever pending, so there is no status to give
/// (`fmi2Discard`, as the standard asks for unavailable information).
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, _kind: Fmi2StatusKind, value: *mut Fmi2Status) -> Fmi2Status {
    let call = Call::GetStatus;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            if value.is_null() {
                null(inst, call, "value")
            } else {
                Status::Discard
            }
        },
    )
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut f64) -> Fmi2Status {
    let call = Call::GetRealStatus;
    serve(
        c,
        call,
        || format!("{}(kind={kind})", call.name()),
        |inst| {
            if value.is_null() {
                return null(inst, call, "value");
            }
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return Status::Discard;
            }
            // SAFETY: checked non-null; writable by the contract.
            unsafe { *value = inst.inner.last_successful_time_s() };
            Status::Ok
        },
    )
}

/// `fmi2GetIntegerStatus`: no Integer status exists.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    _kind: Fmi2StatusKind,
    value: *mut c_int,
) -> Fmi2Status {
    let call = Call::GetIntegerStatus;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            if value.is_null() {
                null(inst, call, "value")
            } else {
                Status::Discard
            }
        },
    )
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` (true once a step was discarded).
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let call = Call::GetBooleanStatus;
    serve(
        c,
        call,
        || format!("{}(kind={kind})", call.name()),
        |inst| {
            if value.is_null() {
                return null(inst, call, "value");
            }
            if kind != FMI2_TERMINATED {
                return Status::Discard;
            }
            // SAFETY: checked non-null; writable by the contract.
            unsafe { *value = Fmi2Boolean::from(inst.inner.wants_to_terminate()) };
            Status::Ok
        },
    )
}

/// `fmi2GetStringStatus`: no step is ever pending, so there is no status text.
///
/// # Safety
/// `c` is null or a live instance (one from [`fmi2Instantiate`], not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    _kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    let call = Call::GetStringStatus;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            if value.is_null() {
                null(inst, call, "value")
            } else {
                Status::Discard
            }
        },
    )
}

#[cfg(test)]
#[allow(clippy::panic, clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::fmi::core::Model;
    use crate::fmi::models::PlantFmu;

    fn plant_guid() -> String {
        let table = PlantFmu::build_table().unwrap();
        Fmi2Description::of::<PlantFmu>(&table).unwrap().guid
    }

    fn instantiate(name: &str, guid: &str) -> Fmi2Component {
        let functions = Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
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

    #[test]
    fn a_panic_inside_a_call_is_caught_and_leaves_the_instance_in_error() {
        let c = instantiate("test", &plant_guid());
        assert!(!c.is_null());
        let status = serve(c, Call::DoStep, String::new, |_| panic!("provoked"));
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
}
