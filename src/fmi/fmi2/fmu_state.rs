//! The exported FMI 2.0 FMU-state functions: one call each of
//! [`crate::fmi::export::fmu_state`].

use super::state_table::Call;
use super::types::*;
use super::version::Fmi2;
use crate::fmi::export::fmu_state;
use std::ffi::c_char;

/// `fmi2GetFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `state` is null (refused) or writable and holds null or a state this
/// instance handed out (anything else is refused).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::get::<Fmi2>(c, Call::GetFmuState, state) }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `state` is null (refused) or any pointer: only a live state this
/// instance handed out is used, anything else is refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::set::<Fmi2>(c, Call::SetFmuState, state) }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `state` is null or writable; `*state` is null, or a live state this
/// instance handed out (freed, and `*state` set to null), anything else is refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::free::<Fmi2>(c, Call::FreeFmuState, state) }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `state` is null (refused) or any pointer (only a live state of this
/// instance is used); `size` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::serialized_size::<Fmi2>(c, Call::SerializedFmuStateSize, state, size) }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `state` is null (refused) or any pointer (only a live state of this
/// instance is used); `bytes` is null (refused) or points to `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut c_char,
    size: usize,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::serialize::<Fmi2>(c, Call::SerializeFmuState, state, bytes as *mut u8, size) }
}

/// `fmi2DeSerializeFMUstate`: the state is checked as fresh values are
/// before it is accepted (a valid checksum is not enough).
///
/// # Safety
/// `c` is null or a live instance (one from `fmi2Instantiate`, not yet freed, used by one
/// thread at a time); `bytes` is null (refused if `size > 0`) or points to `size` readable
/// bytes; `state` is null (refused) or writable and holds null or a state this instance
/// handed out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const c_char,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::deserialize::<Fmi2>(c, Call::DeSerializeFmuState, bytes as *const u8, size, state) }
}
