//! What the FMI 2.0 and 3.0 entry points share at the C boundary, whatever
//! the version: C arrays and strings turned into slices (null refused),
//! panics caught and kept off the host's stderr, and the registry of the FMU
//! states an instance handed out (a handle is used only if it is one of them).

use crate::fmi::core::{Instance, ModelState, StateHandle, Status};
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

/// The six FMU-state functions of FMI 2.0 and 3.0 over one instance: the
/// bindings check the state table and pass their arguments on. `call` is
/// the function's name, `argument` the spelling of its FMU-state argument
/// (`FMUstate`, `FMUState`) for the messages.
pub(crate) struct StateCalls<'a> {
    pub(crate) states: &'a mut OwnedStates,
    pub(crate) inner: &'a mut dyn Instance,
    pub(crate) call: &'static str,
    pub(crate) argument: &'static str,
    /// The instance was instantiated for model exchange (else co-simulation).
    pub(crate) model_exchange: bool,
}

impl StateCalls<'_> {
    fn fail(&mut self, why: &str) -> Status {
        self.inner.fail(&format!("{}: {why}", self.call))
    }

    /// True if an instance of this interface can be in `state`: a saved
    /// state in one of the other interface's states is refused.
    fn enters(&self, state: ModelState) -> bool {
        match state {
            ModelState::StepMode | ModelState::StepFailed => !self.model_exchange,
            ModelState::EventMode | ModelState::ContinuousTimeMode => self.model_exchange,
            ModelState::Instantiated
            | ModelState::ConfigurationMode
            | ModelState::InitializationMode
            | ModelState::Terminated
            | ModelState::Error => true,
        }
    }

    fn null(&mut self, what: &str) -> Status {
        self.fail(&format!("{what} is a null pointer"))
    }

    /// The serialized form of the state behind `handle`, if it is ours.
    fn serialized(&mut self, handle: *mut c_void) -> Result<Vec<u8>, Status> {
        if handle.is_null() {
            return Err(self.null(self.argument));
        }
        let snapshot = match self.states.get(handle) {
            Ok(snapshot) => snapshot,
            Err(why) => return Err(self.fail(&format!("{} {why}", self.argument))),
        };
        // SAFETY: owned by `states`, alive across the call.
        match self.inner.serialize_state(unsafe { &*snapshot }) {
            Ok(bytes) => Ok(bytes),
            Err(message) => Err(self.fail(&message)),
        }
    }

    /// `Get`: the instance's state, stored behind `*out`.
    ///
    /// # Safety
    /// `out` is null (refused), or readable and writable.
    pub(crate) unsafe fn get(mut self, out: *mut *mut c_void) -> Status {
        if out.is_null() {
            return self.null(self.argument);
        }
        let snapshot = self.inner.get_state();
        // SAFETY: non-null, readable and writable by the caller's contract.
        match unsafe { self.states.store(out, snapshot) } {
            Ok(()) => Status::Ok,
            Err(why) => self.fail(why),
        }
    }

    /// `Set`: the instance takes the state behind `handle`, if it is ours.
    pub(crate) fn set(mut self, handle: *mut c_void) -> Status {
        if handle.is_null() {
            return self.null(self.argument);
        }
        let snapshot = match self.states.get(handle) {
            Ok(snapshot) => snapshot,
            Err(why) => return self.fail(&format!("{} {why}", self.argument)),
        };
        // SAFETY: owned by `states` (apart from the session it is copied
        // into) and alive across the call.
        if self.inner.set_state(unsafe { &*snapshot }) {
            Status::Ok
        } else {
            let id = self.inner.identifier().to_owned();
            self.fail(&format!("the state is not one of {id}"))
        }
    }

    /// `Free`: frees the state behind `*handle` and nulls it.
    ///
    /// # Safety
    /// `handle` is null, or readable and writable.
    pub(crate) unsafe fn free(mut self, handle: *mut *mut c_void) -> Status {
        // SAFETY: by the caller's contract.
        match unsafe { self.states.free(handle) } {
            Ok(()) => Status::Ok,
            Err(why) => self.fail(&format!("*{} {why}", self.argument)),
        }
    }

    /// `SerializedSize`: the size of the serialized state behind `handle`.
    ///
    /// # Safety
    /// `size` is null (refused) or writable.
    pub(crate) unsafe fn serialized_size(mut self, handle: *mut c_void, size: *mut usize) -> Status {
        if size.is_null() {
            return self.null("size");
        }
        match self.serialized(handle) {
            Ok(bytes) => {
                // SAFETY: checked non-null; writable by the caller's contract.
                unsafe { *size = bytes.len() };
                Status::Ok
            }
            Err(status) => status,
        }
    }

    /// `Serialize`: the state behind `handle` into the `size` bytes at `bytes`.
    ///
    /// # Safety
    /// `bytes` is null (refused) or points to `size` writable bytes.
    pub(crate) unsafe fn serialize(mut self, handle: *mut c_void, bytes: *mut u8, size: usize) -> Status {
        if bytes.is_null() {
            return self.null("serializedState");
        }
        match self.serialized(handle) {
            Ok(data) if data.len() == size => {
                // SAFETY: the caller provides `size` writable bytes.
                unsafe { std::ptr::copy_nonoverlapping(data.as_ptr(), bytes, size) };
                Status::Ok
            }
            Ok(data) => self.fail(&format!(
                "size {size} does not match the serialized state's size ({})",
                data.len()
            )),
            Err(status) => status,
        }
    }

    /// `Deserialize`: a state from `size` bytes, checked as fresh values are
    /// (a valid checksum is not enough) and refused in a machine state of the
    /// other interface, stored behind `*out`.
    ///
    /// # Safety
    /// `bytes` is null (refused if `size > 0`) or points to `size` readable
    /// bytes; `out` is null (refused), or readable and writable.
    pub(crate) unsafe fn deserialize(mut self, bytes: *const u8, size: usize, out: *mut *mut c_void) -> Status {
        // SAFETY: `size` readable bytes by the caller's contract.
        let (Some(data), false) = (unsafe { slice(bytes, size) }, out.is_null()) else {
            return self.null(&format!("serializedState or {}", self.argument));
        };
        let snapshot = match self.inner.deserialize_state(data) {
            Ok(snapshot) => snapshot,
            Err(message) => return self.fail(&message),
        };
        match self.inner.saved_machine_state(&*snapshot) {
            Some(saved) if self.enters(saved) => {}
            saved => {
                return self.fail(&format!(
                    "the saved state is in machine state {}, which an instance of this interface never enters",
                    saved.map_or("(unknown)", ModelState::name)
                ));
            }
        }
        // SAFETY: non-null, readable and writable by the caller's contract.
        match unsafe { self.states.store(out, snapshot) } {
            Ok(()) => Status::Ok,
            Err(why) => self.fail(why),
        }
    }
}
