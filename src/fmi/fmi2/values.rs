//! The exported FMI 2.0 get and set functions: one call each of the shared
//! families in [`crate::fmi::export::values`].

use super::state_table::Call;
use super::types::*;
use super::version::Fmi2;
use crate::fmi::export::values::{Arrays, get, get_none, get_strings, read_converted, set, set_none, set_strings};
use std::ffi::c_int;

/// The arrays of a call: FMI 2.0 has one value per value reference.
fn arrays<P>(vrs: *const Fmi2ValueReference, n: usize, values: P) -> Arrays<P> {
    Arrays {
        vrs,
        nvr: n,
        values,
        n_values: n,
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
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
    // SAFETY: forwarded contract.
    unsafe {
        get::<Fmi2, f64>(c, call, arrays(vr, n, value), false, |h, vrs, out| {
            h.inner.get_real(call.name(), vrs, out)
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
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
    // SAFETY: forwarded contract.
    unsafe {
        set::<Fmi2, f64>(c, call, arrays(vr, n, value), false, true, |h, vrs, values| {
            h.inner.set_real(call.name(), vrs, values)
        })
    }
}

/// `fmi2GetInteger`: this project has no Integer variables, so any value
/// reference is refused by name (`nvr = 0` is a valid empty call).
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements (`value` is not written).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut c_int,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_none::<Fmi2, c_int>(c, Call::GetInteger, arrays(vr, n, value), "an Integer", "Integer") }
}

/// `fmi2SetInteger`: refused as [`fmi2GetInteger`] is.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// readable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const c_int,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_none::<Fmi2, c_int>(c, Call::SetInteger, arrays(vr, n, value), "an Integer", "Integer") }
}

/// `fmi2GetBoolean`: nothing is written unless every value reference is good.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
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
    // SAFETY: forwarded contract.
    unsafe {
        get::<Fmi2, Fmi2Boolean>(c, call, arrays(vr, n, value), false, |h, vrs, out| {
            read_converted(out, |read| h.inner.get_boolean(call.name(), vrs, read))
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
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
    // SAFETY: forwarded contract.
    unsafe {
        set::<Fmi2, Fmi2Boolean>(c, call, arrays(vr, n, value), false, false, |h, vrs, values| {
            let values: Vec<bool> = values.iter().map(|&b| b != 0).collect();
            h.inner.set_boolean(call.name(), vrs, &values)
        })
    }
}

/// `fmi2GetString`: the strings stay valid until the next call on the instance.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements, `value`'s writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_strings::<Fmi2>(c, Call::GetString, arrays(vr, n, value)) }
}

/// `fmi2SetString`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `vr` and `value` are null (refused if `n > 0`) or point to `n`
/// elements, each `value[i]` null (refused) or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_strings::<Fmi2>(c, Call::SetString, arrays(vr, n, value)) }
}
