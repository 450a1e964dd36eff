//! The exported FMI 3.0 get and set functions, one call each of the shared
//! families in [`crate::fmi::export::values`]: Float64 with `time` and the
//! arrays of a model with structural parameters, Boolean, String, UInt64
//! (the structural parameters), and the types this FMU has no variables of.

use super::state_table::Call;
use super::types::*;
use super::version::{Fmi3, Fmi3Instance, check_array_counts};
use crate::fmi::core::Status;
use crate::fmi::export::Version;
use crate::fmi::export::c_abi::slice;
use crate::fmi::export::serve::serve;
use crate::fmi::export::values::{
    Arrays, get, get_none, get_strings, no_variables_of, read_converted, set, set_none, set_strings,
};

/// The arrays of a call.
fn arrays<P>(vrs: *const Fmi3ValueReference, nvr: usize, values: P, n_values: usize) -> Arrays<P> {
    Arrays {
        vrs,
        nvr,
        values,
        n_values,
    }
}

/// `fmi3GetFloat64`, `time` included.
///
/// # Safety
/// See [`super::entry`]: `value_references` holds `nvr`, `values` `n_values` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut f64,
    n_values: usize,
) -> Fmi3Status {
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe { get::<Fmi3, f64>(instance, Call::GetFloat64, a, true, get_float64) }
}

/// The values of `fmi3GetFloat64`: each value reference fills as many
/// values as it stands for (`time` one).
fn get_float64(inst: &mut Fmi3Instance, vrs: &[u32], out: &mut [f64]) -> Status {
    let call = Call::GetFloat64;
    let arrays = inst.inner.has_sized_arrays();
    if arrays && let Err(status) = check_array_counts(inst, call, vrs, out.len()) {
        return status;
    }
    let time = inst.facts;
    let read = |inst: &mut Fmi3Instance, vrs: &[u32], out: &mut [f64]| {
        if arrays {
            inst.inner.get_real_values(call.name(), vrs, out)
        } else {
            inst.inner.get_real(call.name(), vrs, out)
        }
    };
    if !vrs.contains(&time) {
        return read(inst, vrs, out);
    }
    let mut status = Status::Ok;
    let mut at = 0;
    for &vr in vrs {
        if vr == time {
            out[at] = inst.inner.last_successful_time_s();
            at += 1;
            continue;
        }
        let n = if arrays {
            inst.inner.values_named(&[vr]).unwrap_or(0)
        } else {
            1
        };
        status = status.worst(read(inst, &[vr], &mut out[at..at + n]));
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
/// See [`super::entry`]: `value_references` holds `nvr`, `values` `n_values` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const f64,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::SetFloat64;
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe {
        set::<Fmi3, f64>(instance, call, a, true, true, |inst, vrs, values| {
            if vrs.contains(&inst.facts) {
                return inst.fail(
                    call,
                    "time is the independent variable: fmi3EnterInitializationMode, fmi3DoStep and fmi3SetTime set it",
                );
            }
            if inst.inner.has_sized_arrays() {
                if let Err(status) = check_array_counts(inst, call, vrs, values.len()) {
                    return status;
                }
                return inst.inner.set_real_values(call.name(), vrs, values);
            }
            inst.inner.set_real(call.name(), vrs, values)
        })
    }
}

/// `fmi3GetBoolean`: nothing is written unless every value reference is good.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::GetBoolean;
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe {
        get::<Fmi3, Fmi3Boolean>(instance, call, a, true, |inst, vrs, out| {
            if inst.inner.has_sized_arrays() {
                if let Err(status) = check_array_counts(inst, call, vrs, out.len()) {
                    return status;
                }
                // An fmi3Boolean is a bool: read in place, every value
                // reference checked before any value is written.
                return inst.inner.get_boolean_values(call.name(), vrs, out);
            }
            read_converted(out, |read| inst.inner.get_boolean(call.name(), vrs, read))
        })
    }
}

/// `fmi3SetBoolean`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::SetBoolean;
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe {
        set::<Fmi3, Fmi3Boolean>(instance, call, a, false, false, |inst, vrs, values| {
            inst.inner.set_boolean(call.name(), vrs, values)
        })
    }
}

/// `fmi3GetString`: the strings stay valid until the next call on the instance.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe { get_strings::<Fmi3>(instance, Call::GetString, a) }
}

/// `fmi3SetString`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe { set_strings::<Fmi3>(instance, Call::SetString, a) }
}

/// Get and set functions of types this FMU has no variables of: a value
/// reference is refused by name (its actual type), `nvr = 0` is fine.
macro_rules! no_such_type {
    ($get:ident, $set:ident, $get_call:ident, $set_call:ident, $ty:ty, $article:literal, $type_name:literal) => {
        #[doc = concat!("`", stringify!($get), "`: this FMU has no ", $type_name, " variables.")]
        ///
        /// # Safety
        /// See [`super::entry`] (`values` is not written).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: Fmi3InstanceHandle,
            value_references: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut $ty,
            n_values: usize,
        ) -> Fmi3Status {
            let a = arrays(value_references, nvr, values, n_values);
            // SAFETY: forwarded contract.
            unsafe {
                get_none::<Fmi3, $ty>(
                    instance,
                    Call::$get_call,
                    a,
                    concat!($article, " ", $type_name),
                    $type_name,
                )
            }
        }

        #[doc = concat!("`", stringify!($set), "`: this FMU has no ", $type_name, " variables.")]
        ///
        /// # Safety
        /// See [`super::entry`] (`values` is not read).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: Fmi3InstanceHandle,
            value_references: *const Fmi3ValueReference,
            nvr: usize,
            values: *const $ty,
            n_values: usize,
        ) -> Fmi3Status {
            let a = arrays(value_references, nvr, values, n_values);
            // SAFETY: forwarded contract.
            unsafe {
                set_none::<Fmi3, $ty>(
                    instance,
                    Call::$set_call,
                    a,
                    concat!($article, " ", $type_name),
                    $type_name,
                )
            }
        }
    };
}

no_such_type!(
    fmi3GetFloat32,
    fmi3SetFloat32,
    GetFloat32,
    SetFloat32,
    f32,
    "a",
    "Float32"
);
no_such_type!(fmi3GetInt8, fmi3SetInt8, GetInt8, SetInt8, i8, "an", "Int8");
no_such_type!(fmi3GetUInt8, fmi3SetUInt8, GetUInt8, SetUInt8, u8, "a", "UInt8");
no_such_type!(fmi3GetInt16, fmi3SetInt16, GetInt16, SetInt16, i16, "an", "Int16");
no_such_type!(fmi3GetUInt16, fmi3SetUInt16, GetUInt16, SetUInt16, u16, "a", "UInt16");
no_such_type!(fmi3GetInt32, fmi3SetInt32, GetInt32, SetInt32, i32, "an", "Int32");
no_such_type!(fmi3GetUInt32, fmi3SetUInt32, GetUInt32, SetUInt32, u32, "a", "UInt32");
no_such_type!(fmi3GetInt64, fmi3SetInt64, GetInt64, SetInt64, i64, "an", "Int64");

/// `fmi3GetUInt64`: the structural parameters (a model without any has no
/// UInt64 variables).
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut u64,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::GetUInt64;
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe {
        get::<Fmi3, u64>(instance, call, a, false, |inst, vrs, out| {
            if !inst.inner.has_sized_arrays() {
                return no_variables_of(inst, call, "a UInt64", "UInt64", vrs);
            }
            read_converted(out, |read| inst.inner.get_uint64(call.name(), vrs, read))
        })
    }
}

/// `fmi3SetUInt64`: the structural parameters, in Configuration Mode.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    values: *const u64,
    n_values: usize,
) -> Fmi3Status {
    let call = Call::SetUInt64;
    let a = arrays(value_references, nvr, values, n_values);
    // SAFETY: forwarded contract.
    unsafe {
        set::<Fmi3, u64>(instance, call, a, false, false, |inst, vrs, values| {
            if !inst.inner.has_sized_arrays() {
                return no_variables_of(inst, call, "a UInt64", "UInt64", vrs);
            }
            inst.inner.set_uint64(call.name(), vrs, values)
        })
    }
}

/// The Binary functions: this FMU has no Binary variables (the sizes and
/// values are neither read nor written); the counts are checked as for
/// every other type.
///
/// # Safety
/// See [`super::entry`]: `value_references` holds `nvr` elements.
unsafe fn no_binaries(
    instance: Fmi3InstanceHandle,
    call: Call,
    value_references: *const u32,
    nvr: usize,
    n_values: usize,
) -> Fmi3Status {
    let trace = || format!("{}(nValueReferences={nvr})", call.name());
    let body = |inst: &mut Fmi3Instance| {
        if let Err(status) = Fmi3::check_counts(inst.inner.as_mut(), &inst.facts, call, nvr, n_values, false) {
            return status;
        }
        // SAFETY: `nvr` elements by the contract.
        let Some(vrs) = (unsafe { slice(value_references, nvr) }) else {
            return inst.null(call, "valueReferences");
        };
        no_variables_of(inst, call, "a Binary", "Binary", vrs)
    };
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi3>(instance, call, trace, body) }
}

/// `fmi3GetBinary`: this FMU has no Binary variables.
///
/// # Safety
/// See [`super::entry`] (`value_sizes` and `values` are not written).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    _value_sizes: *mut usize,
    _values: *mut Fmi3Binary,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { no_binaries(instance, Call::GetBinary, value_references, nvr, n_values) }
}

/// `fmi3SetBinary`: this FMU has no Binary variables.
///
/// # Safety
/// See [`super::entry`] (`value_sizes` and `values` are not read).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: Fmi3InstanceHandle,
    value_references: *const Fmi3ValueReference,
    nvr: usize,
    _value_sizes: *const usize,
    _values: *const Fmi3Binary,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { no_binaries(instance, Call::SetBinary, value_references, nvr, n_values) }
}
