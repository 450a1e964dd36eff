//! What the FMI 2.0 and 3.0 entry points share at the C boundary, whatever
//! the version: C arrays and strings turned into slices (null refused),
//! panics caught and kept off the host's stderr, and the registry of the FMU
//! states an instance handed out (a handle is used only if it is one of them).

use crate::fmi::core::StateHandle;
use std::any::Any;
use std::cell::Cell;
use std::collections::HashSet;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;

/// The text of a caught panic.
pub(crate) fn panic_message(payload: &(dyn Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("no message")
}

thread_local! {
    /// True while this thread serves an FMI call: a panic's message then goes
    /// to the FMI logger (through the error the call returns), not to the
    /// host's stderr. A `Cell<bool>` has no destructor, so no thread-exit
    /// hook keeps the library loaded.
    static IN_CALL: Cell<bool> = const { Cell::new(false) };
}

static PANIC_HOOK: Once = Once::new();

/// The panic hook of this library's copy of std (a cdylib has its own): quiet
/// inside FMI calls, whose panics are caught and logged; the usual message
/// otherwise.
fn quiet_inside_calls(info: &std::panic::PanicHookInfo<'_>) {
    if !IN_CALL.with(Cell::get) {
        eprintln!("{info}");
    }
}

/// Installs [`quiet_inside_calls`] once per process (a function item: the
/// hook's box holds nothing, so nothing leaks when the library is unloaded).
pub(crate) fn install_panic_hook() {
    PANIC_HOOK.call_once(|| std::panic::set_hook(Box::new(quiet_inside_calls)));
}

/// Runs `body` as one FMI call: a panic is caught (and its message kept off
/// stderr) and returned as `Err` with its payload.
pub(crate) fn guarded<R>(body: impl FnOnce() -> R) -> std::thread::Result<R> {
    IN_CALL.with(|c| c.set(true));
    let outcome = catch_unwind(AssertUnwindSafe(body));
    IN_CALL.with(|c| c.set(false));
    outcome
}

/// A slice from a C array; `None` if the pointer is null while `n > 0`.
///
/// # Safety
/// `ptr` must point to `n` valid elements when non-null.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A mutable slice from a C array; `None` if the pointer is null while `n > 0`.
///
/// # Safety
/// `ptr` must point to `n` valid, writable elements when non-null.
pub(crate) unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// The strings of a C array of C strings; `Err` names the first null one.
///
/// # Safety
/// Every non-null pointer must be a NUL-terminated string.
pub(crate) unsafe fn strings(pointers: &[*const c_char]) -> Result<Vec<String>, usize> {
    pointers
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            if p.is_null() {
                Err(i)
            } else {
                // SAFETY: NUL-terminated by the caller's contract.
                Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
            }
        })
        .collect()
}

/// Why an FMU-state handle was refused.
pub(crate) const NOT_OURS: &str = "is not a live state of this instance (freed already, or another's)";

/// The FMU states one instance handed out and the master has not freed
/// (`fmi2FMUstate`, `fmi3FMUState`: `void*` to a boxed [`StateHandle`]). A
/// handle is dereferenced only if it is one of these; those left when the
/// instance is freed are freed with it.
#[derive(Default)]
pub(crate) struct OwnedStates {
    live: HashSet<usize>,
}

impl Drop for OwnedStates {
    fn drop(&mut self) {
        for address in self.live.drain() {
            // SAFETY: every address in `live` is a Box<StateHandle> made by
            // `store` and not yet freed.
            drop(unsafe { Box::from_raw(address as *mut StateHandle) });
        }
    }
}

impl OwnedStates {
    /// The saved state behind `handle`, if it is one of ours; it stays valid
    /// until it is freed or replaced.
    pub(crate) fn get(&self, handle: *mut c_void) -> Result<*const (dyn Any + Send), &'static str> {
        if handle.is_null() || !self.live.contains(&(handle as usize)) {
            return Err(NOT_OURS);
        }
        // SAFETY: the address is in `live`: a Box<StateHandle> of ours.
        let snapshot: &(dyn Any + Send) = unsafe { &*(handle as *const StateHandle) }.as_ref();
        Ok(snapshot)
    }

    /// Stores `state` behind `*out`: in place of the state there if it is
    /// one of ours, as a new one if `*out` is null; anything else is refused
    /// and nothing is written.
    ///
    /// # Safety
    /// `out` is non-null, readable and writable.
    pub(crate) unsafe fn store(&mut self, out: *mut *mut c_void, state: StateHandle) -> Result<(), &'static str> {
        // SAFETY: readable by the caller's contract.
        let previous = unsafe { *out };
        if !previous.is_null() {
            if !self.live.remove(&(previous as usize)) {
                return Err("*FMUstate is neither null nor a live state of this instance");
            }
            // SAFETY: it was in `live`: a Box<StateHandle> of ours.
            drop(unsafe { Box::from_raw(previous as *mut StateHandle) });
        }
        let address = Box::into_raw(Box::new(state));
        self.live.insert(address as usize);
        // SAFETY: writable by the caller's contract.
        unsafe { *out = address as *mut c_void };
        Ok(())
    }

    /// Frees the state behind `*handle` (null: nothing to free) and sets
    /// `*handle` to null; a handle that is not ours is refused.
    ///
    /// # Safety
    /// `handle` is null, or readable and writable.
    pub(crate) unsafe fn free(&mut self, handle: *mut *mut c_void) -> Result<(), &'static str> {
        if handle.is_null() {
            return Ok(());
        }
        // SAFETY: readable by the caller's contract.
        let address = unsafe { *handle };
        if address.is_null() {
            return Ok(());
        }
        if !self.live.remove(&(address as usize)) {
            return Err(NOT_OURS);
        }
        // SAFETY: it was in `live`: a Box<StateHandle> of ours; `handle` is writable.
        unsafe {
            drop(Box::from_raw(address as *mut StateHandle));
            *handle = std::ptr::null_mut();
        }
        Ok(())
    }
}
