//! The exported FMI 2.0 co-simulation functions: the step, the status
//! queries, and the derivative functions this FMU declares it does not
//! provide.

use super::state_table::Call;
use super::types::*;
use super::version::{Fmi2, Fmi2Instance};
use crate::fmi::core::Status;
use crate::fmi::export::serve::{named, serve};
use std::ffi::c_int;

/// `fmi2GetDirectionalDerivative`: not provided.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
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
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, named(call), |inst| {
            inst.not_provided(call, "providesDirectionalDerivative = false")
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not provided.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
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
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, named(call), |inst| {
            inst.not_provided(call, "canInterpolateInputs = false")
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not provided.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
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
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, named(call), |inst| {
            inst.not_provided(call, "maxOutputDerivativeOrder = 0")
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current: f64,
    step: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    let call = Call::DoStep;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(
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
}

/// `fmi2CancelStep`: steps are never pending, so the state table never allows it.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    let call = Call::CancelStep;
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi2>(c, call, named(call), |_| Status::Error) }
}

/// `fmi2GetStatus`: no step is ever pending, so there is no status to give
/// (`fmi2Discard`, as the standard asks for unavailable information).
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, _kind: Fmi2StatusKind, value: *mut Fmi2Status) -> Fmi2Status {
    let call = Call::GetStatus;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, named(call), |inst| {
            if value.is_null() {
                inst.null(call, "value")
            } else {
                Status::Discard
            }
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut f64) -> Fmi2Status {
    let call = Call::GetRealStatus;
    let body = |inst: &mut Fmi2Instance| {
        if value.is_null() {
            return inst.null(call, "value");
        }
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return Status::Discard;
        }
        // SAFETY: checked non-null; writable by the contract.
        unsafe { *value = inst.inner.last_successful_time_s() };
        Status::Ok
    };
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi2>(c, call, || format!("{}(kind={kind})", call.name()), body) }
}

/// `fmi2GetIntegerStatus`: no Integer status exists.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    _kind: Fmi2StatusKind,
    value: *mut c_int,
) -> Fmi2Status {
    let call = Call::GetIntegerStatus;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, named(call), |inst| {
            if value.is_null() {
                inst.null(call, "value")
            } else {
                Status::Discard
            }
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` (true once a step was discarded).
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let call = Call::GetBooleanStatus;
    let body = |inst: &mut Fmi2Instance| {
        if value.is_null() {
            return inst.null(call, "value");
        }
        if kind != FMI2_TERMINATED {
            return Status::Discard;
        }
        // SAFETY: checked non-null; writable by the contract.
        unsafe { *value = Fmi2Boolean::from(inst.inner.wants_to_terminate()) };
        Status::Ok
    };
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi2>(c, call, || format!("{}(kind={kind})", call.name()), body) }
}

/// `fmi2GetStringStatus`: no step is ever pending, so there is no status text.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    _kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    let call = Call::GetStringStatus;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi2>(c, call, named(call), |inst| {
            if value.is_null() {
                inst.null(call, "value")
            } else {
                Status::Discard
            }
        })
    }
}
