//! The get and set families, served once for both versions: counts checked
//! (by the version's rule) before any memory is touched, C arrays turned into
//! slices (null refused), then the typed read or write. A version's
//! exported `Get*`/`Set*` function is one call of these.

use super::c_abi::{slice, slice_mut, strings};
use super::handle::Handle;
use super::serve::serve;
use super::version::{TableCall, Version};
use crate::fmi::core::Status;
use std::ffi::{c_char, c_void};
use std::fmt::Debug;

/// The most values a set call shows in its call trace (a longer call shows
/// only its counts, so that tracing costs no more than the call).
pub(crate) const TRACED_VALUES: usize = 16;

/// The C arrays of a get or set call.
pub(crate) struct Arrays<P> {
    /// `valueReferences`.
    pub(crate) vrs: *const u32,
    /// `nValueReferences`.
    pub(crate) nvr: usize,
    /// `values`.
    pub(crate) values: P,
    /// `nValues` (FMI 2.0: `nvr`).
    pub(crate) n_values: usize,
}

/// What a get and a set call share: the counts checked by the version's
/// rule, then the value-reference array and the value array (`to_values`)
/// turned into slices (null refused), then `run`.
///
/// # Safety
/// `c` as for [`serve`]; `a.vrs` holds `a.nvr` elements or is null (refused
/// when `a.nvr` is not 0); `to_values` is sound for `a.values` and `a.n_values`.
unsafe fn counted<V: Version, P, S>(
    c: *mut c_void,
    call: V::Call,
    a: Arrays<P>,
    arrays: bool,
    trace: impl FnOnce() -> String,
    to_values: impl FnOnce(P, usize) -> Option<S>,
    run: impl FnOnce(&mut Handle<V>, &[u32], S) -> Status,
) -> V::CStatus {
    let Arrays {
        vrs,
        nvr,
        values,
        n_values,
    } = a;
    let body = |h: &mut Handle<V>| {
        if let Err(status) = V::check_counts(h.inner.as_mut(), &h.facts, call, nvr, n_values, arrays) {
            return status;
        }
        // SAFETY: `nvr` elements by the caller's contract.
        let (Some(vrs), Some(values)) = (unsafe { slice(vrs, nvr) }, to_values(values, n_values)) else {
            return h.null(call, &format!("{} or {}", V::VRS, V::VALUES));
        };
        run(h, vrs, values)
    };
    // SAFETY: `c` by the caller's contract.
    unsafe { serve::<V>(c, call, trace, body) }
}

/// A get call: counts, slices, then `read` (which writes nothing unless it
/// succeeds). `arrays`: the type's variables may be arrays sized by a
/// structural parameter.
///
/// # Safety
/// `c` as for [`serve`]; `a.vrs` holds `a.nvr` and `a.values` `a.n_values`
/// writable elements, or is null (refused when its count is not 0).
pub(crate) unsafe fn get<V: Version, T>(
    c: *mut c_void,
    call: V::Call,
    a: Arrays<*mut T>,
    arrays: bool,
    read: impl FnOnce(&mut Handle<V>, &[u32], &mut [T]) -> Status,
) -> V::CStatus {
    let nvr = a.nvr;
    let trace = || format!("{}({}={nvr})", call.name(), V::NVR);
    // SAFETY: `values` holds `n_values` writable elements by the caller's contract.
    let to_values = |values, n_values| unsafe { slice_mut(values, n_values) };
    // SAFETY: by the caller's contract.
    unsafe { counted::<V, _, _>(c, call, a, arrays, trace, to_values, read) }
}

/// A set call: counts, slices, then `write`. With `traced`, the call trace
/// shows the values of a call of at most [`TRACED_VALUES`] values.
///
/// # Safety
/// `c` as for [`serve`]; `a.vrs` holds `a.nvr` and `a.values` `a.n_values`
/// readable elements, or is null (refused when its count is not 0).
pub(crate) unsafe fn set<V: Version, T: Debug>(
    c: *mut c_void,
    call: V::Call,
    a: Arrays<*const T>,
    arrays: bool,
    traced: bool,
    write: impl FnOnce(&mut Handle<V>, &[u32], &[T]) -> Status,
) -> V::CStatus {
    let (vrs, nvr, values, n_values) = (a.vrs, a.nvr, a.values, a.n_values);
    let trace = || {
        if !traced {
            return format!("{}({}={nvr})", call.name(), V::NVR);
        }
        // SAFETY: arrays of the given lengths by the caller's contract
        // (read only when the trace is on, and only for short calls).
        let shown = (nvr <= TRACED_VALUES && n_values <= TRACED_VALUES)
            .then(|| unsafe { slice(vrs, nvr).zip(slice(values, n_values)) })
            .flatten();
        let (name, n, vrs_name, values_name) = (call.name(), V::NVR, V::VRS, V::VALUES);
        match shown {
            Some((vrs, values)) => format!("{name}({n}={nvr}, {vrs_name} = {vrs:?}, {values_name} = {values:?})"),
            None => format!("{name}({n}={nvr}, {vrs_name}, {values_name}: not shown)"),
        }
    };
    // SAFETY: `values` holds `n_values` readable elements by the caller's contract.
    let to_values = |values, n_values| unsafe { slice(values, n_values) };
    // SAFETY: by the caller's contract.
    unsafe { counted::<V, _, _>(c, call, a, arrays, trace, to_values, write) }
}

/// Reads into a buffer of Rust values and writes them to `out` as C values
/// only if the read succeeded (nothing is written on an error).
pub(crate) fn read_converted<R: Copy + Default, C: From<R>>(
    out: &mut [C],
    read: impl FnOnce(&mut [R]) -> Status,
) -> Status {
    let mut buffer = vec![R::default(); out.len()];
    let status = read(&mut buffer);
    if status < Status::Error {
        for (o, v) in out.iter_mut().zip(buffer) {
            *o = C::from(v);
        }
    }
    status
}

/// `GetString`: the strings stay valid until the next call on the instance.
///
/// # Safety
/// As for [`get`].
pub(crate) unsafe fn get_strings<V: Version>(
    c: *mut c_void,
    call: V::Call,
    a: Arrays<*mut *const c_char>,
) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe {
        get::<V, *const c_char>(c, call, a, false, |h, vrs, out| {
            let mut texts = Vec::with_capacity(vrs.len());
            let status = h.inner.get_string(call.name(), vrs, &mut texts);
            if status < Status::Error {
                h.strings = texts.iter().map(|t| super::c_abi::c_text(t)).collect();
                for (o, s) in out.iter_mut().zip(&h.strings) {
                    *o = s.as_ptr();
                }
            }
            status
        })
    }
}

/// `SetString`.
///
/// # Safety
/// As for [`set`]; each string is null (refused) or NUL-terminated.
pub(crate) unsafe fn set_strings<V: Version>(
    c: *mut c_void,
    call: V::Call,
    a: Arrays<*const *const c_char>,
) -> V::CStatus {
    let body = |h: &mut Handle<V>, vrs: &[u32], values: &[*const c_char]| {
        // SAFETY: each is NUL-terminated or null by the caller's contract.
        match unsafe { strings(values) } {
            Ok(texts) => h.inner.set_string(call.name(), vrs, &texts),
            Err(i) => h.null(call, &format!("{}[{i}]", V::VALUES)),
        }
    };
    // SAFETY: by the caller's contract.
    unsafe { set::<V, *const c_char>(c, call, a, false, false, body) }
}

/// Refuses value references of a type this FMU has no variables of, by the
/// name and actual type of the first (`nvr = 0` is a valid empty call).
/// `a_type` is the type with its article (`an Integer`).
pub(crate) fn no_variables_of<V: Version>(
    h: &mut Handle<V>,
    call: V::Call,
    a_type: &str,
    type_name: &str,
    vrs: &[u32],
) -> Status {
    let Some(&vr) = vrs.first() else {
        return Status::Ok;
    };
    match V::describe(h.inner.as_ref(), &h.facts, vr) {
        Some((name, kind)) => h.fail(
            call,
            &format!("{name} (value reference {vr}) is a {kind}, not {a_type} (this FMU has no {type_name} variables)"),
        ),
        None => h.fail(call, &format!("unknown value reference {vr}")),
    }
}

/// A get call of a type this FMU has no variables of (`values` is not written).
///
/// # Safety
/// As for [`get`].
pub(crate) unsafe fn get_none<V: Version, T>(
    c: *mut c_void,
    call: V::Call,
    a: Arrays<*mut T>,
    a_type: &str,
    type_name: &str,
) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe {
        get::<V, T>(c, call, a, false, |h, vrs, _| {
            no_variables_of(h, call, a_type, type_name, vrs)
        })
    }
}

/// A set call of a type this FMU has no variables of (`values` is not read).
///
/// # Safety
/// As for [`set`].
pub(crate) unsafe fn set_none<V: Version, T: Debug>(
    c: *mut c_void,
    call: V::Call,
    a: Arrays<*const T>,
    a_type: &str,
    type_name: &str,
) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe {
        set::<V, T>(c, call, a, false, false, |h, vrs, _| {
            no_variables_of(h, call, a_type, type_name, vrs)
        })
    }
}
