//! The exported FMI 2.0 co-simulation functions: the step, the status
//! queries, and the derivative functions this FMU declares it does not
//! provide.

use super::state_table::Call;
use super::types::*;
use super::version::{Fmi2, Fmi2Instance};
use crate::fmi::core::{Instance, Status};
use crate::fmi::export::serve::{named, not_provided, serve};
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
    // SAFETY: forwarded contract.
    unsafe {
        not_provided::<Fmi2>(
            c,
            Call::GetDirectionalDerivative,
            "providesDirectionalDerivative = false",
        )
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
    // SAFETY: forwarded contract.
    unsafe { not_provided::<Fmi2>(c, Call::SetRealInputDerivatives, "canInterpolateInputs = false") }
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
    // SAFETY: forwarded contract.
    unsafe { not_provided::<Fmi2>(c, Call::GetRealOutputDerivatives, "maxOutputDerivativeOrder = 0") }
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

/// The status kind a query answers, and how it reads the answer.
type Answer<T> = Option<(Fmi2StatusKind, fn(&dyn Instance) -> T)>;

/// The shape of the five status queries: `value` is checked, then written
/// with the status of `kind` if it is the one this query answers
/// (`answered`); any other is `fmi2Discard`, as the standard asks for
/// unavailable information.
///
/// # Safety
/// `c` as for [`serve`]; `value` is null (refused) or writable.
unsafe fn status_query<T>(
    c: Fmi2Component,
    call: Call,
    kind: Fmi2StatusKind,
    value: *mut T,
    answered: Answer<T>,
) -> Fmi2Status {
    let trace = || match answered {
        Some(_) => format!("{}(kind={kind})", call.name()),
        None => call.name().to_owned(),
    };
    let body = |inst: &mut Fmi2Instance| {
        if value.is_null() {
            return inst.null(call, "value");
        }
        match answered {
            Some((answers, read)) if kind == answers => {
                // SAFETY: checked non-null; writable by the contract.
                unsafe { value.write(read(inst.inner.as_ref())) };
                Status::Ok
            }
            _ => Status::Discard,
        }
    };
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi2>(c, call, trace, body) }
}

/// `fmi2GetStatus`: no step is ever pending, so there is no status to give
/// (`fmi2Discard`, as the standard asks for unavailable information).
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut Fmi2Status) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_query(c, Call::GetStatus, kind, value, None) }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut f64) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query(
            c,
            Call::GetRealStatus,
            kind,
            value,
            Some((FMI2_LAST_SUCCESSFUL_TIME, |i| i.last_successful_time_s())),
        )
    }
}

/// `fmi2GetIntegerStatus`: no Integer status exists.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_query(c, Call::GetIntegerStatus, kind, value, None) }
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
    // SAFETY: forwarded contract.
    unsafe {
        status_query(
            c,
            Call::GetBooleanStatus,
            kind,
            value,
            Some((FMI2_TERMINATED, |i| Fmi2Boolean::from(i.wants_to_terminate()))),
        )
    }
}

/// `fmi2GetStringStatus`: no step is ever pending, so there is no status text.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `value` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status_query(c, Call::GetStringStatus, kind, value, None) }
}
