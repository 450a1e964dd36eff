//! The exported FMI 3.0 FMU-state functions: one call each of
//! [`crate::fmi::export::fmu_state`].

use super::state_table::Call;
use super::types::*;
use super::version::Fmi3;
use crate::fmi::export::fmu_state;

/// `fmi3GetFMUState`.
///
/// # Safety
/// See [`super::entry`]; `fmu_state` holds null or a live state of this library.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(instance: Fmi3InstanceHandle, fmu_state: *mut Fmi3FmuState) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::get::<Fmi3>(instance, Call::GetFmuState, fmu_state) }
}

/// `fmi3SetFMUState`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: Fmi3InstanceHandle, fmu_state: Fmi3FmuState) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::set::<Fmi3>(instance, Call::SetFmuState, fmu_state) }
}

/// `fmi3FreeFMUState`.
///
/// # Safety
/// See [`super::entry`]; `fmu_state` is null or holds null or a live state, which is freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: Fmi3InstanceHandle, fmu_state: *mut Fmi3FmuState) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::free::<Fmi3>(instance, Call::FreeFmuState, fmu_state) }
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: Fmi3InstanceHandle,
    fmu_state: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::serialized_size::<Fmi3>(instance, Call::SerializedFmuStateSize, fmu_state, size) }
}

/// `fmi3SerializeFMUState`.
///
/// # Safety
/// See [`super::entry`]; `serialized_state` holds `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: Fmi3InstanceHandle,
    fmu_state: Fmi3FmuState,
    serialized_state: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::serialize::<Fmi3>(instance, Call::SerializeFmuState, fmu_state, serialized_state, size) }
}

/// `fmi3DeserializeFMUState`.
///
/// # Safety
/// See [`super::entry`]; `serialized_state` holds `size` bytes; `fmu_state`
/// holds null or a live state of this library.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: Fmi3InstanceHandle,
    serialized_state: *const Fmi3Byte,
    size: usize,
    fmu_state: *mut Fmi3FmuState,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { fmu_state::deserialize::<Fmi3>(instance, Call::DeserializeFmuState, serialized_state, size, fmu_state) }
}
