//! The FMU states one instance handed out: a master's FMU-state pointer is
//! used only if it is one of them.

use crate::fmi::core::StateHandle;
use std::any::Any;
use std::collections::HashSet;
use std::ffi::c_void;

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
                return Err("is neither null nor a live state of this instance");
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
