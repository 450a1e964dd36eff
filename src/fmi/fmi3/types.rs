//! The C types of the FMI 3.0 API, written by hand from
//! `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h` (so that building needs
//! no bindgen).

use crate::fmi::export::c_status::c_status;
use std::ffi::{c_char, c_void};

/// `fmi3Instance`: the opaque instance pointer.
pub type Fmi3InstanceHandle = *mut c_void;
/// `fmi3InstanceEnvironment`: the host's pointer handed back to its callbacks.
pub type Fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: the opaque saved-state pointer.
pub type Fmi3FmuState = *mut c_void;
/// `fmi3ValueReference`.
pub type Fmi3ValueReference = u32;
/// `fmi3Boolean` (C99 `bool`).
pub type Fmi3Boolean = bool;
/// `fmi3String`.
pub type Fmi3String = *const c_char;
/// `fmi3Byte`.
pub type Fmi3Byte = u8;
/// `fmi3Binary`.
pub type Fmi3Binary = *const Fmi3Byte;
/// `fmi3Clock` (C99 `bool`).
pub type Fmi3Clock = bool;

c_status!(
    /// `fmi3Status`.
    Fmi3Status,
    "fmi3"
);

/// `fmi3DependencyKind` (a C enum).
pub type Fmi3DependencyKind = std::ffi::c_int;
/// `fmi3IntervalQualifier` (a C enum).
pub type Fmi3IntervalQualifier = std::ffi::c_int;

/// `fmi3LogMessageCallback`.
pub type Fmi3LogMessageCallback = unsafe extern "C" fn(Fmi3InstanceEnvironment, Fmi3Status, Fmi3String, Fmi3String);

/// `fmi3IntermediateUpdateCallback` (never called: no intermediate update).
pub type Fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    Fmi3InstanceEnvironment,
    f64,
    Fmi3Boolean,
    Fmi3Boolean,
    Fmi3Boolean,
    Fmi3Boolean,
    *mut Fmi3Boolean,
    *mut f64,
);

/// `fmi3ClockUpdateCallback` (scheduled execution, not supported).
pub type Fmi3ClockUpdateCallback = unsafe extern "C" fn(Fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback`.
pub type Fmi3PreemptionCallback = unsafe extern "C" fn();
