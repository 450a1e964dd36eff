//! The exported `fmi3*` functions common to the interface types and those of
//! co-simulation (model exchange: the sibling module `model_exchange`). Each function
//! turns its C arguments into slices and strings (refusing null pointers),
//! asks the state table whether the call is allowed now, and hands the call
//! to the version-neutral instance, catching any panic so that none unwinds
//! into the host. Functions for features this FMU does not have (clocks,
//! scheduled execution, partial derivatives) are refused with the reason;
//! structural parameters and Configuration Mode serve the models that have
//! them (the ensemble), arrays sized by them included (`nValues` counted
//! per value reference).
//!
//! Safety contract of every function (the `# Safety` sections): the
//! instance is null (refused) or a live one from an `fmi3Instantiate*`
//! function, not yet freed and used by one thread at a time; arrays are null
//! (refused when their length is not 0) or hold the given number of
//! elements; strings are null (refused) or NUL-terminated; output pointers
//! are null (refused) or writable; FMU-state arguments are null (refused)
//! or any pointer: only a live state this instance handed out is used,
//! anything else is refused. Within that contract no argument makes a
//! function crash, hang or write out of bounds.

use super::logger;
use super::model_description::{Fmi3Description, time_value_reference};
use super::state_table::{Call, Interface};
use super::types::*;
use crate::fmi::c_abi::{
    OwnedStates, StateCalls, guarded, install_panic_hook, panic_message, slice, slice_mut, strings,
};
use crate::fmi::core::identity_cache::IdentityCells;
use crate::fmi::core::{Category, CoSimulation, Instance, Logger, ModelState, Session, Status};
use crate::fmi::models::registry::{FMI3_INSTANTIABLE_MODELS, Visitor, for_each_fmi3_instantiable_model};
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// What the master's `fmi3Instance` points to.
pub struct Fmi3Instance {
    pub(super) inner: Box<dyn Instance>,
    /// The strings of the last `fmi3GetString`, valid until the next call.
    strings: Vec<CString>,
    /// The FMU states this instance handed out and the master has not freed.
    states: OwnedStates,
    /// Instantiated by `fmi3InstantiateModelExchange` (else co-simulation).
    pub(super) model_exchange: bool,
    /// The value reference of `time`, the independent variable.
    time_value_reference: u32,
    /// FMI 3.0's switch of all logging (`loggingOn`, `fmi3SetDebugLogging`).
    logging: Arc<AtomicBool>,
}

/// Serves `call` on the instance behind `c`: logs the call trace (if on),
/// checks the state table and the interface, runs `body`, and turns a panic
/// into an error.
pub(super) fn serve(
    c: Fmi3InstanceHandle,
    call: Call,
    trace: impl FnOnce() -> String,
    body: impl FnOnce(&mut Fmi3Instance) -> Status,
) -> Fmi3Status {
    if c.is_null() {
        return Fmi3Status::Error;
    }
    // SAFETY: a non-null instance is a live pointer from an fmi3Instantiate
    // function, used by one thread at a time (the calling contract above).
    let instance: &mut Fmi3Instance = unsafe { &mut *(c as *mut Fmi3Instance) };
    let raw: *mut Fmi3Instance = instance;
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

impl Fmi3Instance {
    /// The FMU-state functions over this instance's states.
    fn state_calls(&mut self, call: Call) -> StateCalls<'_> {
        StateCalls {
            states: &mut self.states,
            inner: self.inner.as_mut(),
            call: call.name(),
            argument: "FMUState",
            model_exchange: self.model_exchange,
        }
    }
}

/// Refuses a function this FMU does not provide, in any state.
fn refuse(c: Fmi3InstanceHandle, function: &str, why: &str) -> Fmi3Status {
    if c.is_null() {
        return Fmi3Status::Error;
    }
    // SAFETY: as in `serve`.
    let instance: &mut Fmi3Instance = unsafe { &mut *(c as *mut Fmi3Instance) };
    let message = format!("{function}: not provided by this FMU ({why})");
    catch_unwind(AssertUnwindSafe(|| instance.inner.fail(&message)))
        .unwrap_or(Status::Error)
        .into()
}

pub(super) fn null(instance: &mut Fmi3Instance, call: Call, argument: &str) -> Status {
    instance
        .inner
        .fail(&format!("{}: {argument} is a null pointer", call.name()))
}

/// `fmi3GetVersion`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// The FMI 3.0 instantiation token of each instantiable model, filled on
/// first use (why this is not mutable state: see
/// [`crate::fmi::core::identity_cache`]).
static FMI3_TOKENS: IdentityCells<FMI3_INSTANTIABLE_MODELS> = IdentityCells::new();

/// Finds the model whose FMI 3.0 instantiation token is `token` and instantiates it.
struct Instantiate {
    token: String,
    /// Models visited so far: the next one's index in [`FMI3_TOKENS`].
    visited: usize,
    model_exchange: bool,
    logger: Option<Logger>,
    found: Option<(Box<dyn Instance>, u32)>,
    problems: Vec<String>,
}

impl Visitor for Instantiate {
    fn visit<M: CoSimulation>(&mut self) {
        let index = self.visited;
        self.visited += 1;
        if self.logger.is_none() {
            return;
        }
        let token_of_m = || Ok(Fmi3Description::of::<M>(&M::build_table()?)?.token);
        match FMI3_TOKENS.matches(index, &self.token, token_of_m) {
            Ok(true) => {}
            Ok(false) => return,
            Err(message) => return self.problems.push(format!("{}: {message}", M::IDENTIFIER)),
        }
        let table = match M::build_table() {
            Ok(table) => table,
            Err(message) => return self.problems.push(format!("{}: {message}", M::IDENTIFIER)),
        };
        let time = time_value_reference(&table);
        let Some(logger) = self.logger.take() else { return };
        match Session::<M>::new(Arc::new(table), logger) {
            Ok(mut session) => {
                if self.model_exchange && session.model_exchange().is_none() {
                    session.logger().log(
                        Status::Error,
                        Category::Error,
                        &format!(
                            "fmi3InstantiateModelExchange: {} supports co-simulation only",
                            M::IDENTIFIER
                        ),
                    );
                } else {
                    self.found = Some((Box::new(session), time));
                }
            }
            Err((logger, message)) => logger.log(
                Status::Error,
                Category::Error,
                &format!("fmi3Instantiate: {}: {message}", M::IDENTIFIER),
            ),
        }
    }
}

/// The arguments the instantiation functions share.
struct InstanceRequest {
    function: &'static str,
    model_exchange: bool,
    instance_name: Fmi3String,
    token: Fmi3String,
    logging_on: bool,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
}

/// Instantiates the model the token names, or returns null with a logged reason.
///
/// # Safety
/// The strings are null or NUL-terminated; `log_message` is valid with
/// `environment` for the life of the instance.
unsafe fn instantiate(request: InstanceRequest, refusal: Option<String>) -> Fmi3InstanceHandle {
    install_panic_hook();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let enabled = Arc::new(AtomicBool::new(request.logging_on));
        let sink = request
            .log_message
            .map(|callback| logger::sink(callback, request.environment, Arc::clone(&enabled)));
        let logger = Logger::new(sink);
        let refuse = |logger: &Logger, message: &str| {
            logger.log(
                Status::Error,
                Category::Error,
                &format!("{}: {message}", request.function),
            );
            std::ptr::null_mut()
        };
        if let Some(message) = refusal {
            return refuse(&logger, &message);
        }
        let name = (!request.instance_name.is_null())
            // SAFETY: NUL-terminated by the contract.
            .then(|| {
                unsafe { CStr::from_ptr(request.instance_name) }
                    .to_string_lossy()
                    .into_owned()
            });
        match &name {
            None => return refuse(&logger, "instanceName is a null pointer"),
            Some(n) if n.trim().is_empty() => return refuse(&logger, "instanceName is empty"),
            Some(_) => {}
        }
        if request.token.is_null() {
            return refuse(&logger, "instantiationToken is a null pointer");
        }
        // SAFETY: NUL-terminated by the contract.
        let token = unsafe { CStr::from_ptr(request.token) }.to_string_lossy().into_owned();
        let mut finder = Instantiate {
            token,
            visited: 0,
            model_exchange: request.model_exchange,
            logger: Some(logger),
            found: None,
            problems: Vec::new(),
        };
        for_each_fmi3_instantiable_model(&mut finder);
        match (finder.found, finder.logger) {
            (Some((inner, time_value_reference)), _) => Box::into_raw(Box::new(Fmi3Instance {
                inner,
                strings: Vec::new(),
                states: OwnedStates::default(),
                model_exchange: request.model_exchange,
                time_value_reference,
                logging: enabled,
            })) as Fmi3InstanceHandle,
            (None, Some(logger)) => {
                let mut message = format!(
                    "instantiationToken {} matches none of this binary's models (is the modelDescription.xml from another build?)",
                    finder.token
                );
                if !finder.problems.is_empty() {
                    message.push_str(&format!("; {}", finder.problems.join("; ")));
                }
                refuse(&logger, &message)
            }
            (None, None) => std::ptr::null_mut(),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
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
    let request = InstanceRequest {
        function: "fmi3InstantiateModelExchange",
        model_exchange: true,
        instance_name,
        token: instantiation_token,
        logging_on,
        environment,
        log_message,
    };
    // SAFETY: forwarded contract.
    unsafe { instantiate(request, None) }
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
    let request = InstanceRequest {
        function: "fmi3InstantiateCoSimulation",
        model_exchange: false,
        instance_name,
        token: instantiation_token,
        logging_on,
        environment,
        log_message,
    };
    // SAFETY: forwarded contract.
    unsafe { instantiate(request, refusal) }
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
    let request = InstanceRequest {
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
    unsafe { instantiate(request, Some(why)) }
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `instance` is null or a live instance; it is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: Fmi3InstanceHandle) {
    if instance.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: created by Box::into_raw in `instantiate`, freed once.
        drop(unsafe { Box::from_raw(instance as *mut Fmi3Instance) });
    });
}

/// `fmi3SetDebugLogging`: `loggingOn` switches all logging on (with the
/// status categories, or the named ones); off with no category switches
/// all logging off, off with categories switches those off.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: Fmi3InstanceHandle,
    logging_on: Fmi3Boolean,
    n_categories: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    let call = Call::SetDebugLogging;
    serve(
        instance,
        call,
        || format!("{}(loggingOn={logging_on}, nCategories={n_categories})", call.name()),
        |inst| {
            // SAFETY: `n_categories` strings by the contract.
            let Some(list) = (unsafe { slice(categories, n_categories) }) else {
                return null(inst, call, "categories");
            };
            // SAFETY: each is NUL-terminated or null by the contract.
            let names = match unsafe { strings(list) } {
                Ok(names) => names,
                Err(i) => return null(inst, call, &format!("categories[{i}]")),
            };
            if logging_on {
                inst.logging.store(true, Ordering::Relaxed);
            }
            let status = inst.inner.set_debug_logging(call.name(), logging_on, &names);
            if !logging_on && names.is_empty() && status == Status::Ok {
                inst.logging.store(false, Ordering::Relaxed);
            }
            status
        },
    )
}

/// `fmi3EnterInitializationMode`: start (and stop) time, then initialization.
///
/// # Safety
/// See the module documentation.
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
    serve(
        instance,
        call,
        || {
            format!(
                "{}(startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})",
                call.name()
            )
        },
        |inst| {
            let status = inst
                .inner
                .setup_experiment(call.name(), start_time, stop_time_defined.then_some(stop_time));
            if status != Status::Ok {
                return status;
            }
            inst.inner.enter_initialization_mode(call.name())
        },
    )
}

/// `fmi3ExitInitializationMode`: Step Mode (co-simulation) or Event Mode (model exchange).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::ExitInitializationMode;
    serve(
        instance,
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

/// `fmi3EnterEventMode`: model exchange only (co-simulation instances have
/// no event mode).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::EnterEventMode;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            if !inst.model_exchange {
                return inst.inner.fail(&format!(
                    "{}: a co-simulation instance of this FMU has no event mode (hasEventMode = false)",
                    call.name()
                ));
            }
            super::model_exchange::exchange(inst, call, |me| me.enter_event_mode(call.name()))
        },
    )
}

/// `fmi3Terminate`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::Terminate;
    serve(instance, call, || call.name().to_owned(), |inst| inst.inner.terminate())
}

/// `fmi3Reset`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::Reset;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| inst.inner.reset(call.name()),
    )
}

/// The FMI 3.0 type name of the scalar `vr`, with its name, for messages.
fn describe(inst: &Fmi3Instance, vr: u32) -> Option<(String, &'static str)> {
    if vr == inst.time_value_reference {
        return Some(("time".to_owned(), "Float64"));
    }
    inst.inner.describe(vr).map(|(name, kind)| {
        let kind = match kind {
            "Real" => "Float64",
            other => other,
        };
        (name, kind)
    })
}

/// Refuses value references of a type this FMU has no variables of
/// (`nvr = 0` is a valid empty call).
fn no_variables_of(inst: &mut Fmi3Instance, call: Call, type_name: &str, vrs: &[u32]) -> Status {
    match vrs.first() {
        None => Status::Ok,
        Some(&vr) => match describe(inst, vr) {
            Some((name, kind)) => inst.inner.fail(&format!(
                "{}: {name} (value reference {vr}) is a {kind}, not a {type_name} (this FMU has no {type_name} variables)",
                call.name()
            )),
            None => inst
                .inner
                .fail(&format!("{}: unknown value reference {vr}", call.name())),
        },
    }
}

/// Checks the counts before any memory is touched or allocated for them:
/// `nvr` may not be more than the model has variables; for a model whose
/// value references each name one value (every model but the ensemble, and
/// every type but Float64 and Boolean), `nValues` must equal `nvr`. The
/// values of a model with sized arrays are counted by [`check_array_counts`].
fn check_counts(inst: &mut Fmi3Instance, call: Call, nvr: usize, n_values: usize, arrays: bool) -> Result<(), Status> {
    let count = inst.inner.value_count() + 1; // and `time`
    if nvr > count {
        Err(inst.inner.fail(&format!(
            "{}: nValueReferences = {nvr} is more than the {count} variables of {}",
            call.name(),
            inst.inner.identifier()
        )))
    } else if nvr == n_values || (arrays && inst.inner.has_sized_arrays()) {
        Ok(())
    } else {
        Err(inst.inner.fail(&format!(
            "{}: nValues = {n_values}, but the {nvr} value references name {nvr} values (each of them one value)",
            call.name()
        )))
    }
}

/// For a model with sized arrays: `nValues` must be the number of values
/// the value references stand for now (an array's rows times columns,
/// FMI 3.0 section 2.2.6.4), checked before `values` is read or written.
fn check_array_counts(inst: &mut Fmi3Instance, call: Call, vrs: &[u32], n_values: usize) -> Result<(), Status> {
    let time = inst.time_value_reference;
    let mut named = 0usize;
    for &vr in vrs {
        named = named.saturating_add(if vr == time {
            1
        } else {
            match inst.inner.values_named(&[vr]) {
                Ok(n) => n,
                Err(vr) => {
                    return Err(inst
                        .inner
                        .fail(&format!("{}: unknown value reference {vr}", call.name())));
                }
            }
        });
    }
    if named == n_values {
        Ok(())
    } else {
        Err(inst.inner.fail(&format!(
            "{}: nValues = {n_values}, but the {} value references stand for {named} values now (an array counts rows x columns; N is set in Configuration Mode)",
            call.name(),
            vrs.len()
        )))
    }
}

/// `fmi3GetFloat64`, `time` included.
///
/// # Safety
/// See the module documentation: `value_references` holds `nvr`, `values` `n_values` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut f64,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::GetFloat64;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, true) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(out)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice_mut(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
            };
            if inst.inner.has_sized_arrays() {
                return get_float64_arrays(inst, call, vrs, out);
            }
            let time = inst.time_value_reference;
            if !vrs.contains(&time) {
                return inst.inner.get_real(call.name(), vrs, out);
            }
            let mut status = Status::Ok;
            for (&vr, value) in vrs.iter().zip(out.iter_mut()) {
                if vr == time {
                    *value = inst.inner.last_successful_time_s();
                } else {
                    status = status.worst(inst.inner.get_real(call.name(), &[vr], std::slice::from_mut(value)));
                    if status >= Status::Error {
                        return status;
                    }
                }
            }
            status
        },
    )
}

/// `fmi3GetFloat64` of a model with sized arrays: each value reference
/// fills as many values as it stands for (`time` one).
fn get_float64_arrays(inst: &mut Fmi3Instance, call: Call, vrs: &[u32], out: &mut [f64]) -> Status {
    if let Err(status) = check_array_counts(inst, call, vrs, out.len()) {
        return status;
    }
    let time = inst.time_value_reference;
    if !vrs.contains(&time) {
        return inst.inner.get_real_values(call.name(), vrs, out);
    }
    let mut status = Status::Ok;
    let mut at = 0;
    for &vr in vrs {
        if vr == time {
            out[at] = inst.inner.last_successful_time_s();
            at += 1;
            continue;
        }
        let n = inst.inner.values_named(&[vr]).unwrap_or(0);
        status = status.worst(inst.inner.get_real_values(call.name(), &[vr], &mut out[at..at + n]));
        if status >= Status::Error {
            return status;
        }
        at += n;
    }
    status
}

/// `fmi3SetFloat64`: `time` is never set this way.
///
/// # Safety
/// See the module documentation: `value_references` holds `nvr`, `values` `n_values` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const f64,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::SetFloat64;
    serve(
        instance,
        call,
        || {
            // SAFETY: arrays of the given lengths by the contract (only read when logging).
            let shown = unsafe { slice(value_references, nvr).zip(slice(values, n_values)) };
            format!("{}(valueReferences, values = {shown:?})", call.name())
        },
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, true) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(values)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
            };
            if vrs.contains(&inst.time_value_reference) {
                return inst.inner.fail(&format!(
                    "{}: time is the independent variable: fmi3EnterInitializationMode, fmi3DoStep and fmi3SetTime set it",
                    call.name()
                ));
            }
            if inst.inner.has_sized_arrays() {
                if let Err(status) = check_array_counts(inst, call, vrs, values.len()) {
                    return status;
                }
                return inst.inner.set_real_values(call.name(), vrs, values);
            }
            inst.inner.set_real(call.name(), vrs, values)
        },
    )
}

/// `fmi3GetBoolean`: nothing is written unless every value reference is good.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::GetBoolean;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, true) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(out)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice_mut(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
            };
            let arrays = inst.inner.has_sized_arrays();
            if arrays && let Err(status) = check_array_counts(inst, call, vrs, out.len()) {
                return status;
            }
            let mut read = vec![false; out.len()];
            let status = if arrays {
                inst.inner.get_boolean_values(call.name(), vrs, &mut read)
            } else {
                inst.inner.get_boolean(call.name(), vrs, &mut read)
            };
            if status < Status::Error {
                out.copy_from_slice(&read);
            }
            status
        },
    )
}

/// `fmi3SetBoolean`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::SetBoolean;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, false) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(values)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
            };
            inst.inner.set_boolean(call.name(), vrs, values)
        },
    )
}

/// `fmi3GetString`: the strings stay valid until the next call on the instance.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::GetString;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, false) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(out)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice_mut(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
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

/// `fmi3SetString`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::SetString;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, false) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(values)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
            };
            // SAFETY: each is NUL-terminated or null by the contract.
            match unsafe { strings(values) } {
                Ok(texts) => inst.inner.set_string(call.name(), vrs, &texts),
                Err(i) => null(inst, call, &format!("values[{i}]")),
            }
        },
    )
}

/// Get and set functions of types this FMU has no variables of: a value
/// reference is refused by name (its actual type), `nvr = 0` is fine.
macro_rules! no_such_type {
    ($get:ident, $set:ident, $get_call:ident, $set_call:ident, $ty:ty, $type_name:literal) => {
        #[doc = concat!("`", stringify!($get), "`: this FMU has no ", $type_name, " variables.")]
        ///
        /// # Safety
        /// See the module documentation.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: Fmi3InstanceHandle,
            value_references: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut $ty,
            n_values: usize,
        ) -> Fmi3Status {
            let call = Call::$get_call;
            serve(
                instance,
                call,
                || format!("{}(nValueReferences={nvr})", call.name()),
                |inst| {
                    // SAFETY: arrays of the given lengths by the contract (`values` is not written).
                    let (Some(vrs), Some(_)) = (unsafe { slice(value_references, nvr) }, unsafe {
                        slice_mut(values, n_values)
                    }) else {
                        return null(inst, call, "valueReferences or values");
                    };
                    no_variables_of(inst, call, $type_name, vrs)
                },
            )
        }

        #[doc = concat!("`", stringify!($set), "`: this FMU has no ", $type_name, " variables.")]
        ///
        /// # Safety
        /// See the module documentation.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: Fmi3InstanceHandle,
            value_references: *const Fmi3ValueReference,
            nvr: usize,
            values: *const $ty,
            n_values: usize,
        ) -> Fmi3Status {
            let call = Call::$set_call;
            serve(
                instance,
                call,
                || format!("{}(nValueReferences={nvr})", call.name()),
                |inst| {
                    // SAFETY: arrays of the given lengths by the contract.
                    let (Some(vrs), Some(_)) = (unsafe { slice(value_references, nvr) }, unsafe {
                        slice(values, n_values)
                    }) else {
                        return null(inst, call, "valueReferences or values");
                    };
                    no_variables_of(inst, call, $type_name, vrs)
                },
            )
        }
    };
}

no_such_type!(fmi3GetFloat32, fmi3SetFloat32, GetFloat32, SetFloat32, f32, "Float32");
no_such_type!(fmi3GetInt8, fmi3SetInt8, GetInt8, SetInt8, i8, "Int8");
no_such_type!(fmi3GetUInt8, fmi3SetUInt8, GetUInt8, SetUInt8, u8, "UInt8");
no_such_type!(fmi3GetInt16, fmi3SetInt16, GetInt16, SetInt16, i16, "Int16");
no_such_type!(fmi3GetUInt16, fmi3SetUInt16, GetUInt16, SetUInt16, u16, "UInt16");
no_such_type!(fmi3GetInt32, fmi3SetInt32, GetInt32, SetInt32, i32, "Int32");
no_such_type!(fmi3GetUInt32, fmi3SetUInt32, GetUInt32, SetUInt32, u32, "UInt32");
no_such_type!(fmi3GetInt64, fmi3SetInt64, GetInt64, SetInt64, i64, "Int64");

/// `fmi3GetUInt64`: the structural parameters (a model without any has no
/// UInt64 variables).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut u64,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::GetUInt64;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, false) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(out)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice_mut(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
            };
            if !inst.inner.has_sized_arrays() {
                return no_variables_of(inst, call, "UInt64", vrs);
            }
            let mut read = vec![0; out.len()];
            let status = inst.inner.get_uint64(call.name(), vrs, &mut read);
            if status < Status::Error {
                out.copy_from_slice(&read);
            }
            status
        },
    )
}

/// `fmi3SetUInt64`: the structural parameters, in Configuration Mode.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const u64,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::SetUInt64;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            if let Err(status) = check_counts(inst, call, nvr, n_values, false) {
                return status;
            }
            // SAFETY: arrays of the given lengths by the contract.
            let (Some(vrs), Some(values)) = (unsafe { slice(value_references, nvr) }, unsafe {
                slice(values, n_values)
            }) else {
                return null(inst, call, "valueReferences or values");
            };
            if !inst.inner.has_sized_arrays() {
                return no_variables_of(inst, call, "UInt64", vrs);
            }
            inst.inner.set_uint64(call.name(), vrs, values)
        },
    )
}

/// `fmi3GetBinary`: this FMU has no Binary variables.
///
/// # Safety
/// See the module documentation (`value_sizes` and `values` are not written).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    _value_sizes: *mut usize,
    _values: *mut Fmi3Binary,
    _n_values: usize,
) -> Fmi3Status {
    let call = Call::GetBinary;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            // SAFETY: `nvr` elements by the contract.
            let Some(vrs) = (unsafe { slice(value_references, nvr) }) else {
                return null(inst, call, "valueReferences");
            };
            no_variables_of(inst, call, "Binary", vrs)
        },
    )
}

/// `fmi3SetBinary`: this FMU has no Binary variables.
///
/// # Safety
/// See the module documentation (`value_sizes` and `values` are not read).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    _value_sizes: *const usize,
    _values: *const Fmi3Binary,
    _n_values: usize,
) -> Fmi3Status {
    let call = Call::SetBinary;
    serve(
        instance,
        call,
        || format!("{}(nValueReferences={nvr})", call.name()),
        |inst| {
            // SAFETY: `nvr` elements by the contract.
            let Some(vrs) = (unsafe { slice(value_references, nvr) }) else {
                return null(inst, call, "valueReferences");
            };
            no_variables_of(inst, call, "Binary", vrs)
        },
    )
}

/// A function with a state mask that this FMU declares it does not provide.
fn not_provided(instance: Fmi3InstanceHandle, call: Call, why: &'static str) -> Fmi3Status {
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            inst.inner
                .fail(&format!("{}: not provided by this FMU ({why})", call.name()))
        },
    )
}

/// `fmi3GetNumberOfVariableDependencies`: not provided (the dependencies
/// are in the model description; `providesPerElementDependencies = false`).
///
/// # Safety
/// See the module documentation; `n_dependencies` is not written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: Fmi3InstanceHandle,
    _value_reference: Fmi3ValueReference,
    _n_dependencies: *mut usize,
) -> Fmi3Status {
    not_provided(
        instance,
        Call::GetNumberOfVariableDependencies,
        "providesPerElementDependencies = false",
    )
}

/// `fmi3GetVariableDependencies`: not provided.
///
/// # Safety
/// See the module documentation; the arrays are not written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: Fmi3InstanceHandle,
    _dependent: Fmi3ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut Fmi3ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut Fmi3DependencyKind,
    _n_dependencies: usize,
) -> Fmi3Status {
    not_provided(
        instance,
        Call::GetVariableDependencies,
        "providesPerElementDependencies = false",
    )
}

/// `fmi3GetFMUState`.
///
/// # Safety
/// See the module documentation; `fmu_state` holds null or a live state of this library.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(instance: Fmi3InstanceHandle, fmu_state: *mut Fmi3FmuState) -> Fmi3Status {
    let call = Call::GetFmuState;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `fmu_state` is null or writable by the contract.
            unsafe { inst.state_calls(call).get(fmu_state) }
        },
    )
}

/// `fmi3SetFMUState`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: Fmi3InstanceHandle, fmu_state: Fmi3FmuState) -> Fmi3Status {
    let call = Call::SetFmuState;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| inst.state_calls(call).set(fmu_state),
    )
}

/// `fmi3FreeFMUState`.
///
/// # Safety
/// See the module documentation; `fmu_state` is null or holds null or a live state, which is freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: Fmi3InstanceHandle, fmu_state: *mut Fmi3FmuState) -> Fmi3Status {
    let call = Call::FreeFmuState;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `fmu_state` is null or writable by the contract.
            unsafe { inst.state_calls(call).free(fmu_state) }
        },
    )
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: Fmi3InstanceHandle,
    fmu_state: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    let call = Call::SerializedFmuStateSize;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `size` is null or writable by the contract.
            unsafe { inst.state_calls(call).serialized_size(fmu_state, size) }
        },
    )
}

/// `fmi3SerializeFMUState`.
///
/// # Safety
/// See the module documentation; `serialized_state` holds `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: Fmi3InstanceHandle,
    fmu_state: Fmi3FmuState,
    serialized_state: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    let call = Call::SerializeFmuState;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: `serialized_state` is null or holds `size` writable bytes by the contract.
            unsafe { inst.state_calls(call).serialize(fmu_state, serialized_state, size) }
        },
    )
}

/// `fmi3DeserializeFMUState`.
///
/// # Safety
/// See the module documentation; `serialized_state` holds `size` bytes;
/// `fmu_state` holds null or a live state of this library.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: Fmi3InstanceHandle,
    serialized_state: *const Fmi3Byte,
    size: usize,
    fmu_state: *mut Fmi3FmuState,
) -> Fmi3Status {
    let call = Call::DeserializeFmuState;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            // SAFETY: the arrays and `fmu_state` as the contract says.
            unsafe { inst.state_calls(call).deserialize(serialized_state, size, fmu_state) }
        },
    )
}

/// `fmi3GetDirectionalDerivative`: not provided.
///
/// # Safety
/// See the module documentation; the arrays are not read or written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: Fmi3InstanceHandle,
    _unknowns: *const Fmi3ValueReference,
    _n_unknowns: usize,
    _knowns: *const Fmi3ValueReference,
    _n_knowns: usize,
    _seed: *const f64,
    _n_seed: usize,
    _sensitivity: *mut f64,
    _n_sensitivity: usize,
) -> Fmi3Status {
    not_provided(
        instance,
        Call::GetDirectionalDerivative,
        "providesDirectionalDerivatives = false",
    )
}

/// `fmi3GetAdjointDerivative`: not provided.
///
/// # Safety
/// See the module documentation; the arrays are not read or written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: Fmi3InstanceHandle,
    _unknowns: *const Fmi3ValueReference,
    _n_unknowns: usize,
    _knowns: *const Fmi3ValueReference,
    _n_knowns: usize,
    _seed: *const f64,
    _n_seed: usize,
    _sensitivity: *mut f64,
    _n_sensitivity: usize,
) -> Fmi3Status {
    not_provided(
        instance,
        Call::GetAdjointDerivative,
        "providesAdjointDerivatives = false",
    )
}

/// `fmi3EnterConfigurationMode`: from Instantiated, for a model with
/// structural parameters (the ensemble's `N`); refused otherwise with the reason.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::EnterConfigurationMode;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| inst.inner.enter_configuration_mode(call.name()),
    )
}

/// `fmi3ExitConfigurationMode`: back to Instantiated.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::ExitConfigurationMode;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| inst.inner.exit_configuration_mode(call.name()),
    )
}

/// `fmi3UpdateDiscreteStates`: no events, so nothing changes and no event
/// time is scheduled.
///
/// # Safety
/// See the module documentation; every output pointer is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: Fmi3InstanceHandle,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_of_continuous_states_changed: *mut Fmi3Boolean,
    values_of_continuous_states_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut f64,
) -> Fmi3Status {
    let call = Call::UpdateDiscreteStates;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            let flags = [
                discrete_states_need_update,
                terminate_simulation,
                nominals_of_continuous_states_changed,
                values_of_continuous_states_changed,
                next_event_time_defined,
            ];
            if flags.iter().any(|p| p.is_null()) || next_event_time.is_null() {
                return null(inst, call, "an output argument");
            }
            super::model_exchange::exchange(inst, call, |me| {
                let (status, update) = me.update_discrete_states(call.name());
                let values = [
                    update.discrete_states_need_update,
                    update.terminate_simulation,
                    update.nominals_changed,
                    update.values_changed,
                    update.next_event_time_s.is_some(),
                ];
                // SAFETY: checked non-null; writable by the contract.
                unsafe {
                    for (p, v) in flags.iter().zip(values) {
                        p.write(v);
                    }
                    next_event_time.write(update.next_event_time_s.unwrap_or(0.0));
                }
                status
            })
        },
    )
}

/// `fmi3EnterStepMode`: co-simulation instances have no event mode, so the
/// state table never allows it for them.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::EnterStepMode;
    serve(instance, call, || call.name().to_owned(), |_| Status::Error)
}

/// `fmi3GetOutputDerivatives`: not provided.
///
/// # Safety
/// See the module documentation; the arrays are not read or written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: Fmi3InstanceHandle,
    _value_references: *const Fmi3ValueReference,
    _nvr: usize,
    _orders: *const i32,
    _values: *mut f64,
    _n_values: usize,
) -> Fmi3Status {
    not_provided(instance, Call::GetOutputDerivatives, "maxOutputDerivativeOrder = 0")
}

/// `fmi3DoStep`: a discarded step asks to terminate and reports the time it
/// kept (the start of the step); no events, no early return.
///
/// # Safety
/// See the module documentation; the four output pointers are null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: Fmi3InstanceHandle,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    let call = Call::DoStep;
    serve(
        instance,
        call,
        || {
            format!(
                "{}(currentCommunicationPoint={current_communication_point}, communicationStepSize={communication_step_size})",
                call.name()
            )
        },
        |inst| {
            if event_handling_needed.is_null()
                || terminate_simulation.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return null(inst, call, "an output argument");
            }
            let status = inst
                .inner
                .do_step(call.name(), current_communication_point, communication_step_size);
            // SAFETY: checked non-null; writable by the contract.
            unsafe {
                event_handling_needed.write(false);
                early_return.write(false);
                terminate_simulation.write(inst.inner.wants_to_terminate());
                last_successful_time.write(inst.inner.last_successful_time_s());
            }
            status
        },
    )
}

/// `fmi3EvaluateDiscreteStates`: not provided (`providesEvaluateDiscreteStates = false`).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: Fmi3InstanceHandle) -> Fmi3Status {
    refuse(
        instance,
        "fmi3EvaluateDiscreteStates",
        "providesEvaluateDiscreteStates = false",
    )
}

/// `fmi3ActivateModelPartition`: scheduled execution is not provided.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: Fmi3InstanceHandle,
    _clock_reference: Fmi3ValueReference,
    _activation_time: f64,
) -> Fmi3Status {
    refuse(
        instance,
        "fmi3ActivateModelPartition",
        "no <ScheduledExecution> interface",
    )
}

/// Clock functions: this FMU declares no Clock variable, so every call is refused.
macro_rules! no_clocks {
    ($name:ident ( $($arg:ident : $ty:ty),* )) => {
        #[doc = concat!("`", stringify!($name), "`: this FMU has no clocks.")]
        ///
        /// # Safety
        /// See the module documentation; the arrays are not read or written.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: Fmi3InstanceHandle, $($arg: $ty),*) -> Fmi3Status {
            $(let _ = $arg;)*
            refuse(instance, stringify!($name), "this FMU declares no Clock variables")
        }
    };
}

no_clocks!(fmi3GetClock(_vrs: *const Fmi3ValueReference, _nvr: usize, _values: *mut Fmi3Clock));
no_clocks!(fmi3SetClock(_vrs: *const Fmi3ValueReference, _nvr: usize, _values: *const Fmi3Clock));
no_clocks!(fmi3GetIntervalDecimal(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _intervals: *mut f64,
    _qualifiers: *mut Fmi3IntervalQualifier
));
no_clocks!(fmi3GetIntervalFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *mut u64,
    _resolutions: *mut u64,
    _qualifiers: *mut Fmi3IntervalQualifier
));
no_clocks!(fmi3GetShiftDecimal(_vrs: *const Fmi3ValueReference, _nvr: usize, _shifts: *mut f64));
no_clocks!(fmi3GetShiftFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *mut u64,
    _resolutions: *mut u64
));
no_clocks!(fmi3SetIntervalDecimal(_vrs: *const Fmi3ValueReference, _nvr: usize, _intervals: *const f64));
no_clocks!(fmi3SetIntervalFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *const u64,
    _resolutions: *const u64
));
no_clocks!(fmi3SetShiftDecimal(_vrs: *const Fmi3ValueReference, _nvr: usize, _shifts: *const f64));
no_clocks!(fmi3SetShiftFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *const u64,
    _resolutions: *const u64
));

#[cfg(test)]
#[allow(clippy::panic, clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::fmi::PlantFmu;
    use crate::fmi::core::Model;
    use std::sync::Mutex;

    type Seen = Mutex<Vec<String>>;

    unsafe extern "C" fn record(env: Fmi3InstanceEnvironment, _: Fmi3Status, _: Fmi3String, message: Fmi3String) {
        // SAFETY: the tests pass a live `Seen` as the environment and a C string.
        let (seen, text) = unsafe { (&*(env as *const Seen), CStr::from_ptr(message)) };
        seen.lock().unwrap().push(text.to_string_lossy().into_owned());
    }

    fn plant_token() -> String {
        Fmi3Description::of::<PlantFmu>(&PlantFmu::build_table().unwrap())
            .unwrap()
            .token
    }

    fn instantiate(name: &str, token: &str, logging_on: bool, event_mode: bool, seen: &Seen) -> Fmi3InstanceHandle {
        let (name, token) = (CString::new(name).unwrap(), CString::new(token).unwrap());
        // SAFETY: valid strings; the callback and its environment outlive the instance.
        unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                logging_on,
                event_mode,
                false,
                std::ptr::null(),
                0,
                seen as *const Seen as Fmi3InstanceEnvironment,
                Some(record),
                None,
            )
        }
    }

    #[test]
    fn a_panic_inside_a_call_is_caught_and_leaves_the_instance_in_error() {
        let seen = Seen::default();
        let c = instantiate("test", &plant_token(), true, false, &seen);
        assert!(!c.is_null());
        // A call the state table allows now, so that its body runs.
        let status = serve(c, Call::SetDebugLogging, String::new, |_| panic!("provoked"));
        assert_eq!(status, Fmi3Status::Error);
        assert!(seen.lock().unwrap().iter().any(|m| m.contains("provoked")));
        // SAFETY: `c` is a live instance.
        unsafe {
            assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Error, "in the error state");
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                Fmi3Status::Ok
            );
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn bad_instantiations_are_refused_and_logging_off_means_silent() {
        let seen = Seen::default();
        assert!(instantiate("test", "{not-a-token}", true, false, &seen).is_null());
        assert!(seen.lock().unwrap().iter().any(|m| m.contains("matches none")));
        assert!(instantiate(" ", &plant_token(), true, false, &seen).is_null());
        assert!(instantiate("test", &plant_token(), true, true, &seen).is_null());
        assert!(seen.lock().unwrap().iter().any(|m| m.contains("hasEventMode")));
        let quiet = Seen::default();
        assert!(instantiate("test", "{not-a-token}", false, false, &quiet).is_null());
        assert!(quiet.lock().unwrap().is_empty(), "loggingOn = false: no callback");
        // SAFETY: null is allowed and must be refused.
        unsafe {
            let mut flags = [false; 3];
            let mut t = 0.0;
            let [a, b, c] = &mut flags;
            assert_eq!(
                fmi3DoStep(std::ptr::null_mut(), 0.0, 0.01, false, a, b, c, &mut t),
                Fmi3Status::Error
            );
            fmi3FreeInstance(std::ptr::null_mut());
        }
    }

    #[test]
    fn time_is_read_but_never_set_and_counts_must_match() {
        let seen = Seen::default();
        let c = instantiate("test", &plant_token(), true, false, &seen);
        let table = PlantFmu::build_table().unwrap();
        let time = time_value_reference(&table);
        let r3 = table.value_reference("r[3]").unwrap();
        // SAFETY: `c` is live; arrays hold the counts given.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 2.0, false, 0.0),
                Fmi3Status::Ok
            );
            assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Ok);
            let (mut event, mut terminate, mut early, mut last) = (true, true, true, 0.0);
            let status = fmi3DoStep(c, 2.0, 0.25, true, &mut event, &mut terminate, &mut early, &mut last);
            assert_eq!(status, Fmi3Status::Ok);
            assert_eq!((event, terminate, early, last), (false, false, false, 2.25));
            let mut values = [0.0; 2];
            assert_eq!(
                fmi3GetFloat64(c, [time, r3].as_ptr(), 2, values.as_mut_ptr(), 2),
                Fmi3Status::Ok
            );
            assert_eq!(values[0], 2.25);
            assert_eq!(
                fmi3GetFloat64(c, [r3].as_ptr(), 1, values.as_mut_ptr(), 2),
                Fmi3Status::Error
            );
            assert!(seen.lock().unwrap().iter().any(|m| m.contains("nValues = 2")));
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(
                fmi3SetFloat64(c, [time].as_ptr(), 1, [1.0].as_ptr(), 1),
                Fmi3Status::Error
            );
            assert!(seen.lock().unwrap().iter().any(|m| m.contains("independent variable")));
            fmi3FreeInstance(c);
        }
    }

    /// The ensemble through its C entry points: Configuration Mode sets `N`,
    /// then `nValues` must count every array element (rows x columns) and
    /// `time` once; a wrong count is an error before any value is touched.
    #[test]
    fn the_ensemble_counts_array_values_and_sets_n_in_configuration_mode() {
        use crate::fmi::EnsembleFmu;
        let table = EnsembleFmu::build_table().unwrap();
        let token = Fmi3Description::of::<EnsembleFmu>(&table).unwrap().token;
        let vr = |name| table.value_reference(name).unwrap();
        let (n, r, phi, t_amb, diverged) = (vr("N"), vr("r"), vr("phi"), vr("T_amb"), vr("diverged"));
        let time = time_value_reference(&table);
        let seen = Seen::default();
        let c = instantiate("test", &token, true, false, &seen);
        assert!(!c.is_null());
        // SAFETY: `c` is live; every array holds the count given.
        unsafe {
            assert_eq!(
                fmi3SetUInt64(c, &n, 1, &2, 1),
                Fmi3Status::Error,
                "not in configuration mode"
            );
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(fmi3ExitConfigurationMode(c), Fmi3Status::Error, "not entered");
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(fmi3EnterConfigurationMode(c), Fmi3Status::Ok);
            assert_eq!(fmi3SetUInt64(c, &n, 1, &2, 1), Fmi3Status::Ok);
            assert_eq!(fmi3ExitConfigurationMode(c), Fmi3Status::Ok);
            let mut count = 0u64;
            assert_eq!(fmi3GetUInt64(c, &n, 1, &mut count, 1), Fmi3Status::Ok);
            assert_eq!(count, 2);
            assert_eq!(fmi3SetFloat64(c, &t_amb, 1, [270.0, 310.0].as_ptr(), 2), Fmi3Status::Ok);
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                Fmi3Status::Ok
            );
            assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Ok);
            let mut values = [f64::NAN; 10];
            // r[2,3], phi[2], time: 6 + 2 + 1 values.
            let vrs = [r, phi, time];
            assert_eq!(
                fmi3GetFloat64(c, vrs.as_ptr(), 3, values.as_mut_ptr(), 9),
                Fmi3Status::Ok
            );
            assert_eq!(values[..9].iter().filter(|x| x.is_finite()).count(), 9);
            assert!(values[9].is_nan(), "nothing written past nValues");
            let mut flags = [true; 2];
            assert_eq!(fmi3GetBoolean(c, &diverged, 1, flags.as_mut_ptr(), 2), Fmi3Status::Ok);
            assert_eq!(flags, [false; 2]);
            for wrong in [8, 10] {
                let mut values = [f64::NAN; 10];
                assert_eq!(
                    fmi3GetFloat64(c, vrs.as_ptr(), 3, values.as_mut_ptr(), wrong),
                    Fmi3Status::Error
                );
                assert!(values.iter().all(|x| x.is_nan()), "nothing written");
                assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
                assert_eq!(fmi3EnterConfigurationMode(c), Fmi3Status::Ok);
                assert_eq!(fmi3SetUInt64(c, &n, 1, &2, 1), Fmi3Status::Ok);
                assert_eq!(fmi3ExitConfigurationMode(c), Fmi3Status::Ok);
                assert_eq!(
                    fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                    Fmi3Status::Ok
                );
            }
            assert!(
                seen.lock()
                    .unwrap()
                    .iter()
                    .any(|m| m.contains("nValues = 8, but the 3 value references stand for 9 values"))
            );
            assert_eq!(
                fmi3SetFloat64(c, &t_amb, 1, [270.0, 310.0, 300.0].as_ptr(), 3),
                Fmi3Status::Error,
                "3 values for T_amb[2]"
            );
            fmi3FreeInstance(c);
        }
    }
}
