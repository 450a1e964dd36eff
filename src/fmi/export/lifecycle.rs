//! The life-cycle functions both versions have with the same arguments:
//! `ExitInitializationMode`, `Terminate`, `Reset`, and the debug-logging
//! categories read from C.

use super::c_abi::{slice, strings};
use super::handle::Handle;
use super::serve::{named, serve};
use super::version::{TableCall, Version};
use crate::fmi::core::Status;
use std::ffi::{c_char, c_void};

/// `ExitInitializationMode`: Step Mode (co-simulation) or Event Mode (model exchange).
///
/// # Safety
/// `c` as for [`serve`].
pub(crate) unsafe fn exit_initialization_mode<V: Version>(c: *mut c_void, call: V::Call) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe {
        serve::<V>(c, call, named(call), |h: &mut Handle<V>| {
            let next = h.after_initialization();
            h.inner.exit_initialization_mode(call.name(), next)
        })
    }
}

/// `Terminate`.
///
/// # Safety
/// `c` as for [`serve`].
pub(crate) unsafe fn terminate<V: Version>(c: *mut c_void, call: V::Call) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe { serve::<V>(c, call, named(call), |h: &mut Handle<V>| h.inner.terminate()) }
}

/// `Reset`.
///
/// # Safety
/// `c` as for [`serve`].
pub(crate) unsafe fn reset<V: Version>(c: *mut c_void, call: V::Call) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe { serve::<V>(c, call, named(call), |h: &mut Handle<V>| h.inner.reset(call.name())) }
}

/// The `n` category names at `categories`; `Err` is the status of the
/// refusal of a null array or a null name.
///
/// # Safety
/// `categories` is null (refused if `n > 0`) or points to `n` pointers, each
/// null (refused) or a NUL-terminated string.
pub(crate) unsafe fn categories<V: Version>(
    h: &mut Handle<V>,
    call: V::Call,
    categories: *const *const c_char,
    n: usize,
) -> Result<Vec<String>, Status> {
    // SAFETY: `n` pointers by the caller's contract.
    let Some(list) = (unsafe { slice(categories, n) }) else {
        return Err(h.null(call, "categories"));
    };
    // SAFETY: each is NUL-terminated or null by the caller's contract.
    unsafe { strings(list) }.map_err(|i| h.null(call, &format!("categories[{i}]")))
}
