//! The FMI 2.0 C ABI, hand-written (no bindgen): types, and the exported
//! `fmi2*` functions. Each function checks its pointers, dispatches to the
//! instance's [`Component`] and catches any panic so that none unwinds into
//! the host. One binary serves the three models; `fmi2Instantiate` picks the
//! model by the GUID the master passes.

use super::instance::{Component, Instance};
use super::logging::Logger;
use super::model::FmuModel;
use super::model_description::ModelMeta;
use super::models::{ClosedLoopFmu, ControllerFmu, PlantFmu};
use std::any::Any;
use std::ffi::{CStr, c_char, c_int, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// `fmi2Component`.
pub type Fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`.
pub type Fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = c_uint;
/// `fmi2Boolean`.
pub type Fmi2Boolean = c_int;
/// `fmi2String`.
pub type Fmi2String = *const c_char;

/// `fmi2Status`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi2Status {
    /// fmi2OK
    Ok = 0,
    /// fmi2Warning
    Warning = 1,
    /// fmi2Discard
    Discard = 2,
    /// fmi2Error
    Error = 3,
    /// fmi2Fatal
    Fatal = 4,
    /// fmi2Pending
    Pending = 5,
}

/// `fmi2CallbackLogger` (variadic: the message is a printf format).
pub type Fmi2CallbackLogger =
    unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, Fmi2Status, Fmi2String, Fmi2String, ...);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct Fmi2CallbackFunctions {
    /// Logger.
    pub logger: Option<Fmi2CallbackLogger>,
    /// Memory allocation (not used: `canNotUseMemoryManagementFunctions`).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// Memory release (not used).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// Asynchronous step callback (not used).
    pub step_finished: Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status)>,
    /// Handed back to the logger.
    pub component_environment: Fmi2ComponentEnvironment,
}

const FMI2_CO_SIMULATION: c_int = 1;
const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
const FMI2_TERMINATED: c_int = 3;

type Boxed = Box<dyn Component>;

/// Runs `f` on the instance behind `c`, catching panics.
fn with_instance(c: Fmi2Component, f: impl FnOnce(&mut dyn Component) -> Fmi2Status) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    // SAFETY: a non-null component is a pointer returned by fmi2Instantiate and
    // not yet freed (the FMI contract); it points to a `Box<dyn Component>`.
    let instance: &mut Boxed = unsafe { &mut *(c as *mut Boxed) };
    let component: &mut dyn Component = instance.as_mut();
    let component_ptr: *mut dyn Component = component;
    match catch_unwind(AssertUnwindSafe(|| f(component))) {
        Ok(status) => status,
        // SAFETY: the borrow given to `f` ended with the unwinding.
        Err(_) => unsafe { (*component_ptr).fail("internal error (panic caught at the FMI boundary)") },
    }
}

/// A slice from a C array, or an error if the pointer is null while `n > 0`.
///
/// # Safety
/// `ptr` must point to `n` valid elements when non-null.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A mutable slice from a C array, or `None` if null while `n > 0`.
///
/// # Safety
/// `ptr` must point to `n` valid, writable elements when non-null.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

fn null_argument(c: &mut dyn Component, function: &str, argument: &str) -> Fmi2Status {
    c.fail(&format!("{function}: {argument} is a null pointer"))
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// An instance of `M` if `guid` is its GUID (`None` if it could not be built,
/// with the reason logged); gives the logger back if the GUID is another's.
fn instance_if<M: FmuModel>(guid: &str, logger: Logger) -> Result<Option<Boxed>, Logger> {
    let meta = ModelMeta::<M>::new();
    if meta.guid != guid {
        return Err(logger);
    }
    match Instance::<M>::new(logger, meta) {
        Ok(instance) => Ok(Some(Box::new(instance))),
        Err((logger, message)) => {
            logger.log(
                Fmi2Status::Error,
                super::logging::Category::Error,
                &format!("fmi2Instantiate: {message}"),
            );
            Ok(None)
        }
    }
}

/// # Safety
/// FMI 2.0 contract: strings NUL-terminated or null, `functions` valid or null.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    _fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, provided by the host for the instance's lifetime.
        let functions = unsafe { &*functions };
        let name = if instance_name.is_null() {
            None
        } else {
            // SAFETY: NUL-terminated by the FMI contract.
            Some(unsafe { CStr::from_ptr(instance_name) }.to_string_lossy().into_owned())
        };
        let logger = Logger::new(
            functions.logger,
            functions.component_environment,
            name.as_deref().unwrap_or("?"),
            logging_on != 0,
        );
        let Some(_) = name else {
            logger.log(
                Fmi2Status::Error,
                super::logging::Category::Error,
                "fmi2Instantiate: instanceName is a null pointer",
            );
            return std::ptr::null_mut();
        };
        if fmu_type != FMI2_CO_SIMULATION {
            logger.log(
                Fmi2Status::Error,
                super::logging::Category::Error,
                "fmi2Instantiate: this FMU supports co-simulation only (fmuType must be fmi2CoSimulation)",
            );
            return std::ptr::null_mut();
        }
        let guid = if fmu_guid.is_null() {
            String::new()
        } else {
            // SAFETY: NUL-terminated by the FMI contract.
            unsafe { CStr::from_ptr(fmu_guid) }.to_string_lossy().into_owned()
        };
        let found = instance_if::<PlantFmu>(&guid, logger)
            .or_else(|logger| instance_if::<ControllerFmu>(&guid, logger))
            .or_else(|logger| instance_if::<ClosedLoopFmu>(&guid, logger));
        let instance = match found {
            Ok(Some(instance)) => instance,
            Ok(None) => return std::ptr::null_mut(),
            Err(logger) => {
                logger.log(
                Fmi2Status::Error,
                super::logging::Category::Error,
                &format!(
                    "fmi2Instantiate: GUID {guid} matches none of this binary's models (wrong modelDescription.xml?)"
                ),
            );
                return std::ptr::null_mut();
            }
        };
        Box::into_raw(Box::new(instance)) as Fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or from `fmi2Instantiate`, not freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: created by Box::into_raw in fmi2Instantiate.
        drop(unsafe { Box::from_raw(c as *mut Boxed) });
    });
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: `categories` holds `n` strings.
        let Some(list) = (unsafe { slice(categories, n) }) else {
            return null_argument(inst, "fmi2SetDebugLogging", "categories");
        };
        let mut names = Vec::with_capacity(n);
        for &p in list {
            if p.is_null() {
                return null_argument(inst, "fmi2SetDebugLogging", "a category");
            }
            // SAFETY: NUL-terminated by the FMI contract.
            names.push(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        }
        inst.set_debug_logging(logging_on != 0, &names)
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.log_call(&|| format!("fmi2SetupExperiment(startTime={start_time}, stopTime={stop_time})"));
        inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

macro_rules! simple_call {
    ($name:ident, $method:ident) => {
        /// # Safety
        /// FMI 2.0 contract.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: Fmi2Component) -> Fmi2Status {
            with_instance(c, |inst| {
                inst.log_call(&|| stringify!($name).to_owned());
                inst.$method()
            })
        }
    };
}

simple_call!(fmi2EnterInitializationMode, enter_initialization_mode);
simple_call!(fmi2ExitInitializationMode, exit_initialization_mode);
simple_call!(fmi2Terminate, terminate);
simple_call!(fmi2Reset, reset);

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
            return null_argument(inst, "fmi2GetReal", "vr or value");
        };
        inst.get_real(vrs, out)
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(values)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_argument(inst, "fmi2SetReal", "vr or value");
        };
        inst.log_call(&|| format!("fmi2SetReal(vr={vrs:?}, value={values:?})"));
        inst.set_real(vrs, values)
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut c_int,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(_)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
            return null_argument(inst, "fmi2GetInteger", "vr or value");
        };
        inst.no_integer(vrs, "fmi2GetInteger")
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const c_int,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(_)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_argument(inst, "fmi2SetInteger", "vr or value");
        };
        inst.no_integer(vrs, "fmi2SetInteger")
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
            return null_argument(inst, "fmi2GetBoolean", "vr or value");
        };
        let mut values = vec![false; n];
        let status = inst.get_boolean(vrs, &mut values);
        for (o, v) in out.iter_mut().zip(values) {
            *o = v as Fmi2Boolean;
        }
        status
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(values)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_argument(inst, "fmi2SetBoolean", "vr or value");
        };
        let values: Vec<bool> = values.iter().map(|&b| b != 0).collect();
        inst.set_boolean(vrs, &values)
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) }) else {
            return null_argument(inst, "fmi2GetString", "vr or value");
        };
        match inst.get_string(vrs) {
            Ok(pointers) => {
                out.copy_from_slice(&pointers);
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: FMI contract: arrays of length n.
        let (Some(vrs), Some(values)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return null_argument(inst, "fmi2SetString", "vr or value");
        };
        let mut strings = Vec::with_capacity(n);
        for &p in values {
            if p.is_null() {
                return null_argument(inst, "fmi2SetString", "a string value");
            }
            // SAFETY: NUL-terminated by the FMI contract.
            strings.push(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        }
        inst.set_string(vrs, &strings)
    })
}

type BoxedState = Box<dyn Any + Send>;

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() {
            return null_argument(inst, "fmi2GetFMUstate", "FMUstate");
        }
        match inst.get_state() {
            Ok(snapshot) => {
                // SAFETY: `state` is valid; a non-null previous value came from us.
                unsafe {
                    if !(*state).is_null() {
                        drop(Box::from_raw(*state as *mut BoxedState));
                    }
                    *state = Box::into_raw(Box::new(snapshot)) as Fmi2FmuState;
                }
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() {
            return null_argument(inst, "fmi2SetFMUstate", "FMUstate");
        }
        // SAFETY: a state pointer handed out by fmi2GetFMUstate/fmi2DeSerializeFMUstate.
        let snapshot: &BoxedState = unsafe { &*(state as *const BoxedState) };
        inst.set_state(snapshot.as_ref())
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |_| {
        if !state.is_null() {
            // SAFETY: `*state` is null or a state handed out by this library.
            unsafe {
                if !(*state).is_null() {
                    drop(Box::from_raw(*state as *mut BoxedState));
                }
                *state = std::ptr::null_mut();
            }
        }
        Fmi2Status::Ok
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() || size.is_null() {
            return null_argument(inst, "fmi2SerializedFMUstateSize", "FMUstate or size");
        }
        // SAFETY: a state handed out by this library.
        let snapshot: &BoxedState = unsafe { &*(state as *const BoxedState) };
        match inst.serialize_state(snapshot.as_ref()) {
            Ok(bytes) => {
                // SAFETY: checked non-null.
                unsafe { *size = bytes.len() };
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut c_char,
    size: usize,
) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() || bytes.is_null() {
            return null_argument(inst, "fmi2SerializeFMUstate", "FMUstate or serializedState");
        }
        // SAFETY: a state handed out by this library.
        let snapshot: &BoxedState = unsafe { &*(state as *const BoxedState) };
        match inst.serialize_state(snapshot.as_ref()) {
            Ok(data) if data.len() == size => {
                // SAFETY: the host provides `size` writable bytes.
                unsafe { std::ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, size) };
                Fmi2Status::Ok
            }
            Ok(data) => inst.fail(&format!(
                "fmi2SerializeFMUstate: size {size} does not match fmi2SerializedFMUstateSize ({})",
                data.len()
            )),
            Err(status) => status,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const c_char,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(c, |inst| {
        // SAFETY: the host provides `size` readable bytes.
        let (Some(data), false) = (unsafe { slice(bytes as *const u8, size) }, state.is_null()) else {
            return null_argument(inst, "fmi2DeSerializeFMUstate", "serializedState or FMUstate");
        };
        match inst.deserialize_state(data) {
            Ok(snapshot) => {
                // SAFETY: `state` is valid; a non-null previous value came from us.
                unsafe {
                    if !(*state).is_null() {
                        drop(Box::from_raw(*state as *mut BoxedState));
                    }
                    *state = Box::into_raw(Box::new(snapshot)) as Fmi2FmuState;
                }
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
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
    with_instance(c, |inst| {
        inst.fail("fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)")
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.fail("fmi2SetRealInputDerivatives: inputs are not interpolated (canInterpolateInputs = false)")
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.fail("fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder = 0)")
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current: f64,
    step: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.log_call(&|| format!("fmi2DoStep(currentCommunicationPoint={current}, communicationStepSize={step})"));
        inst.do_step(current, step)
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.fail("fmi2CancelStep: steps are never pending (canRunAsynchronuously = false)")
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, _kind: c_int, value: *mut Fmi2Status) -> Fmi2Status {
    with_instance(c, |inst| {
        if value.is_null() {
            return null_argument(inst, "fmi2GetStatus", "value");
        }
        Fmi2Status::Discard
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, kind: c_int, value: *mut f64) -> Fmi2Status {
    with_instance(c, |inst| {
        if value.is_null() {
            return null_argument(inst, "fmi2GetRealStatus", "value");
        }
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return Fmi2Status::Discard;
        }
        match inst.last_successful_time() {
            Ok(t) => {
                // SAFETY: checked non-null.
                unsafe { *value = t };
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Fmi2Component, _kind: c_int, value: *mut c_int) -> Fmi2Status {
    with_instance(c, |inst| {
        if value.is_null() {
            null_argument(inst, "fmi2GetIntegerStatus", "value")
        } else {
            Fmi2Status::Discard
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Boolean) -> Fmi2Status {
    with_instance(c, |inst| {
        if value.is_null() {
            return null_argument(inst, "fmi2GetBooleanStatus", "value");
        }
        if kind != FMI2_TERMINATED {
            return Fmi2Status::Discard;
        }
        match inst.terminated_status() {
            Ok(t) => {
                // SAFETY: checked non-null.
                unsafe { *value = t as Fmi2Boolean };
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: Fmi2Component, _kind: c_int, value: *mut Fmi2String) -> Fmi2Status {
    with_instance(c, |inst| {
        if value.is_null() {
            null_argument(inst, "fmi2GetStringStatus", "value")
        } else {
            Fmi2Status::Discard
        }
    })
}

#[cfg(test)]
#[allow(clippy::panic, clippy::unwrap_used)] // the point of the test is a panic
mod tests {
    use super::*;

    fn instantiate(guid: &str) -> Fmi2Component {
        let functions = Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let name = std::ffi::CString::new("test").unwrap();
        let guid = std::ffi::CString::new(guid).unwrap();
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
        let c = instantiate(&ModelMeta::<PlantFmu>::new().guid);
        assert!(!c.is_null());
        let status = with_instance(c, |_| panic!("provoked"));
        assert_eq!(status, Fmi2Status::Error);
        // The instance is in the error state: a step is refused, reset recovers.
        // SAFETY: `c` is a live instance.
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error);
            assert_eq!(fmi2Reset(c), Fmi2Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn null_component_and_unknown_guid_are_refused() {
        assert!(instantiate("{not-a-guid}").is_null());
        // SAFETY: null is explicitly allowed and must be refused.
        unsafe {
            assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 0.01, 0), Fmi2Status::Error);
            fmi2FreeInstance(std::ptr::null_mut());
        }
    }
}
