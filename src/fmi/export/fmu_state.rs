//! The six FMU-state functions (get, set, free, serialized size, serialize,
//! deserialize), served once for both versions: each version's exported
//! function is one call of these.

use super::handle::Handle;
use super::serve::{named, serve};
use super::version::Version;
use std::ffi::c_void;

/// `GetFMUState`: the instance's state, stored behind `*out`.
///
/// # Safety
/// `c` as for [`serve`]; `out` is null (refused), or writable and holds null
/// or a state this instance handed out (anything else is refused).
pub(crate) unsafe fn get<V: Version>(c: *mut c_void, call: V::Call, out: *mut *mut c_void) -> V::CStatus {
    // SAFETY: `c` and `out` by the caller's contract.
    unsafe { serve::<V>(c, call, named(call), |h: &mut Handle<V>| h.state_calls(call).get(out)) }
}

/// `SetFMUState`: the instance takes the state behind `state`, if it is ours.
///
/// # Safety
/// `c` as for [`serve`]; `state` is any pointer (only a live state of this
/// instance is used).
pub(crate) unsafe fn set<V: Version>(c: *mut c_void, call: V::Call, state: *mut c_void) -> V::CStatus {
    // SAFETY: `c` by the caller's contract.
    unsafe { serve::<V>(c, call, named(call), |h: &mut Handle<V>| h.state_calls(call).set(state)) }
}

/// `FreeFMUState`: frees the state behind `*state` and nulls it.
///
/// # Safety
/// `c` as for [`serve`]; `state` is null or writable, `*state` null or any
/// pointer (only a live state of this instance is freed).
pub(crate) unsafe fn free<V: Version>(c: *mut c_void, call: V::Call, state: *mut *mut c_void) -> V::CStatus {
    // SAFETY: `c` and `state` by the caller's contract.
    unsafe {
        serve::<V>(c, call, named(call), |h: &mut Handle<V>| {
            h.state_calls(call).free(state)
        })
    }
}

/// `SerializedFMUStateSize`.
///
/// # Safety
/// `c` as for [`serve`]; `state` is any pointer (only a live state of this
/// instance is used); `size` is null (refused) or writable.
pub(crate) unsafe fn serialized_size<V: Version>(
    c: *mut c_void,
    call: V::Call,
    state: *mut c_void,
    size: *mut usize,
) -> V::CStatus {
    // SAFETY: `c` and `size` by the caller's contract.
    unsafe {
        serve::<V>(c, call, named(call), |h: &mut Handle<V>| {
            h.state_calls(call).serialized_size(state, size)
        })
    }
}

/// `SerializeFMUState`: into the `size` bytes at `bytes`.
///
/// # Safety
/// `c` and `state` as for [`serialized_size`]; `bytes` is null (refused) or
/// points to `size` writable bytes.
pub(crate) unsafe fn serialize<V: Version>(
    c: *mut c_void,
    call: V::Call,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> V::CStatus {
    // SAFETY: `c` and `bytes` by the caller's contract.
    unsafe {
        serve::<V>(c, call, named(call), |h: &mut Handle<V>| {
            h.state_calls(call).serialize(state, bytes, size)
        })
    }
}

/// `DeserializeFMUState`: a state from `size` bytes, checked as fresh values
/// are, stored behind `*state`.
///
/// # Safety
/// `c` as for [`serve`]; `bytes` is null (refused if `size > 0`) or points
/// to `size` readable bytes; `state` as for [`get`].
pub(crate) unsafe fn deserialize<V: Version>(
    c: *mut c_void,
    call: V::Call,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> V::CStatus {
    // SAFETY: `c`, `bytes` and `state` by the caller's contract.
    unsafe {
        serve::<V>(c, call, named(call), |h: &mut Handle<V>| {
            h.state_calls(call).deserialize(bytes, size, state)
        })
    }
}
