//! The exported FMI 3.0 model-exchange functions (FMI 3.0 section 3.2), one
//! call each of `crate::fmi::export::exchange` (the safety contract: see
//! [`super::entry`]).

use super::state_table::Call;
use super::types::{Fmi3Boolean, Fmi3InstanceHandle, Fmi3Status};
use super::version::{Fmi3, Fmi3Instance};
use crate::fmi::core::{ExchangeInstance, Status};
use crate::fmi::export::exchange;
use crate::fmi::export::serve::{named, serve};

/// `fmi3EnterContinuousTimeMode`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        exchange::enter::<Fmi3>(instance, Call::EnterContinuousTimeMode, |me, f| {
            me.enter_continuous_time_mode(f)
        })
    }
}

/// `fmi3CompletedIntegratorStep`: never asks for event mode or termination
/// (`needsCompletedIntegratorStep = false`).
///
/// # Safety
/// See [`super::entry`]; the two output pointers are null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: Fmi3InstanceHandle,
    _no_set_fmu_state_prior: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        exchange::completed_integrator_step::<Fmi3, Fmi3Boolean>(
            instance,
            Call::CompletedIntegratorStep,
            enter_event_mode,
            terminate_simulation,
        )
    }
}

/// `fmi3SetTime`: a finite time not before the start time.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: Fmi3InstanceHandle, time: f64) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { exchange::set_time::<Fmi3>(instance, Call::SetTime, time) }
}

/// `fmi3SetContinuousStates`: `fmi3Discard` (logged), the states unchanged,
/// for a vector outside the model's domain (see `fmi2SetContinuousStates`).
///
/// # Safety
/// See [`super::entry`]; `continuous_states` holds `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: Fmi3InstanceHandle,
    continuous_states: *const f64,
    n: usize,
) -> Fmi3Status {
    let names = ("nContinuousStates", "continuousStates");
    // SAFETY: forwarded contract.
    unsafe { exchange::set_continuous_states::<Fmi3>(instance, Call::SetContinuousStates, continuous_states, n, names) }
}

/// `fmi3GetContinuousStateDerivatives`: `fmi3Discard` (logged) if a
/// derivative is not finite (the states are in the model's domain:
/// `fmi3SetContinuousStates` refuses the others).
///
/// # Safety
/// See [`super::entry`]; `derivatives` holds `n` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: Fmi3InstanceHandle,
    derivatives: *mut f64,
    n: usize,
) -> Fmi3Status {
    let call = Call::GetContinuousStateDerivatives;
    // SAFETY: forwarded contract.
    unsafe {
        exchange::fill::<Fmi3>(instance, call, derivatives, n, "derivatives", |me, f, out| {
            me.get_derivatives(f, out)
        })
    }
}

/// `fmi3GetEventIndicators`: the plant has none (`n` must be 0).
///
/// # Safety
/// See [`super::entry`]; `event_indicators` holds `n` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: Fmi3InstanceHandle,
    event_indicators: *mut f64,
    n: usize,
) -> Fmi3Status {
    let call = Call::GetEventIndicators;
    // SAFETY: forwarded contract.
    unsafe {
        exchange::fill::<Fmi3>(instance, call, event_indicators, n, "eventIndicators", |me, f, out| {
            me.get_event_indicators(f, out)
        })
    }
}

/// `fmi3GetContinuousStates`.
///
/// # Safety
/// See [`super::entry`]; `continuous_states` holds `n` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: Fmi3InstanceHandle,
    continuous_states: *mut f64,
    n: usize,
) -> Fmi3Status {
    let call = Call::GetContinuousStates;
    // SAFETY: forwarded contract.
    unsafe {
        exchange::fill::<Fmi3>(
            instance,
            call,
            continuous_states,
            n,
            "continuousStates",
            |me, f, out| me.get_continuous_states(f, out),
        )
    }
}

/// `fmi3GetNominalsOfContinuousStates`.
///
/// # Safety
/// See [`super::entry`]; `nominals` holds `n` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: Fmi3InstanceHandle,
    nominals: *mut f64,
    n: usize,
) -> Fmi3Status {
    let call = Call::GetNominalsOfContinuousStates;
    // SAFETY: forwarded contract.
    unsafe {
        exchange::fill::<Fmi3>(instance, call, nominals, n, "nominals", |me, f, out| {
            me.get_nominals(f, out)
        })
    }
}

/// The shape of the two counting functions.
///
/// # Safety
/// See [`super::entry`]; `out` is null (refused) or writable.
unsafe fn count(
    instance: Fmi3InstanceHandle,
    call: Call,
    out: *mut usize,
    get: fn(&dyn ExchangeInstance) -> usize,
) -> Fmi3Status {
    let body = |inst: &mut Fmi3Instance| {
        if out.is_null() {
            return inst.null(call, "the count");
        }
        inst.exchange(call, |me| {
            // SAFETY: checked non-null; writable by the contract.
            unsafe { out.write(get(me)) };
            Status::Ok
        })
    };
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi3>(instance, call, named(call), body) }
}

/// `fmi3GetNumberOfEventIndicators`: 0.
///
/// # Safety
/// See [`super::entry`]; `n` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(instance: Fmi3InstanceHandle, n: *mut usize) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        count(instance, Call::GetNumberOfEventIndicators, n, |me| {
            me.event_indicator_count()
        })
    }
}

/// `fmi3GetNumberOfContinuousStates`.
///
/// # Safety
/// See [`super::entry`]; `n` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(instance: Fmi3InstanceHandle, n: *mut usize) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { count(instance, Call::GetNumberOfContinuousStates, n, |me| me.state_count()) }
}
