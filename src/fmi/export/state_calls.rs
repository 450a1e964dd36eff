//! The six FMU-state functions of FMI 2.0 and 3.0 over one instance (get,
//! set, free, serialized size, serialize, deserialize), whatever the version.

use super::c_abi::slice;
use super::owned_states::OwnedStates;
use crate::fmi::core::{Instance, ModelState, Status};
use std::ffi::c_void;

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
            Err(why) => {
                let message = format!("*{} {why}", self.argument);
                self.fail(&message)
            }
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
            Err(why) => {
                let message = format!("*{} {why}", self.argument);
                self.fail(&message)
            }
        }
    }
}
