//! The exported FMI 3.0 model-exchange functions (FMI 3.0 section 3.2),
//! served like the common ones of [`super::entry`] (whose module
//! documentation states the safety contract) and handed to the instance's
//! [`ExchangeInstance`].

use super::entry::{Fmi3Instance, null, serve};
use super::state_table::Call;
use super::types::{Fmi3Boolean, Fmi3InstanceHandle, Fmi3Status};
use crate::fmi::c_abi::{slice, slice_mut};
use crate::fmi::core::{ExchangeInstance, Status};

/// Runs `body` on the model-exchange side of the instance; `Error` if its
/// model has none.
pub(super) fn exchange(
    inst: &mut Fmi3Instance,
    call: Call,
    body: impl FnOnce(&mut dyn ExchangeInstance) -> Status,
) -> Status {
    match inst.inner.model_exchange() {
        Some(me) => body(me),
        None => {
            let id = inst.inner.identifier();
            inst.inner.fail(&format!("{}: {id} has no model exchange", call.name()))
        }
    }
}

/// `fmi3EnterContinuousTimeMode`.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::EnterContinuousTimeMode;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| exchange(inst, call, |me| me.enter_continuous_time_mode(call.name())),
    )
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
    let call = Call::CompletedIntegratorStep;
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return null(inst, call, "enterEventMode or terminateSimulation");
            }
            exchange(inst, call, |me| {
                let (status, events) = me.completed_integrator_step(call.name());
                // SAFETY: checked non-null; writable by the contract.
                unsafe {
                    enter_event_mode.write(events.enter_event_mode);
                    terminate_simulation.write(events.terminate_simulation);
                }
                status
            })
        },
    )
}

/// `fmi3SetTime`: a finite time not before the start time.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: Fmi3InstanceHandle, time: f64) -> Fmi3Status {
    let call = Call::SetTime;
    serve(
        instance,
        call,
        || format!("{}(time={time})", call.name()),
        |inst| exchange(inst, call, |me| me.set_time(call.name(), time)),
    )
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
    let call = Call::SetContinuousStates;
    serve(
        instance,
        call,
        || format!("{}(nContinuousStates={n})", call.name()),
        |inst| {
            // SAFETY: `n` elements by the contract.
            let Some(x) = (unsafe { slice(continuous_states, n) }) else {
                return null(inst, call, "continuousStates");
            };
            exchange(inst, call, |me| me.set_continuous_states(call.name(), x))
        },
    )
}

/// The shape of the four functions that fill a vector of `n` values.
fn fill(
    instance: Fmi3InstanceHandle,
    call: Call,
    out: *mut f64,
    n: usize,
    argument: &'static str,
    get: fn(&mut dyn ExchangeInstance, &str, &mut [f64]) -> Status,
) -> Fmi3Status {
    serve(
        instance,
        call,
        || format!("{}(n={n})", call.name()),
        |inst| {
            // SAFETY: `n` writable elements by the contract of the exported caller.
            let Some(out) = (unsafe { slice_mut(out, n) }) else {
                return null(inst, call, argument);
            };
            exchange(inst, call, |me| get(me, call.name(), out))
        },
    )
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
    fill(
        instance,
        Call::GetContinuousStateDerivatives,
        derivatives,
        n,
        "derivatives",
        |me, f, out| me.get_derivatives(f, out),
    )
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
    fill(
        instance,
        Call::GetEventIndicators,
        event_indicators,
        n,
        "eventIndicators",
        |me, f, out| me.get_event_indicators(f, out),
    )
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
    fill(
        instance,
        Call::GetContinuousStates,
        continuous_states,
        n,
        "continuousStates",
        |me, f, out| me.get_continuous_states(f, out),
    )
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
    fill(
        instance,
        Call::GetNominalsOfContinuousStates,
        nominals,
        n,
        "nominals",
        |me, f, out| me.get_nominals(f, out),
    )
}

/// The shape of the two counting functions.
fn count(
    instance: Fmi3InstanceHandle,
    call: Call,
    out: *mut usize,
    get: fn(&dyn ExchangeInstance) -> usize,
) -> Fmi3Status {
    serve(
        instance,
        call,
        || call.name().to_owned(),
        |inst| {
            if out.is_null() {
                return null(inst, call, "the count");
            }
            exchange(inst, call, |me| {
                // SAFETY: checked non-null; writable by the contract of the exported caller.
                unsafe { out.write(get(me)) };
                Status::Ok
            })
        },
    )
}

/// `fmi3GetNumberOfEventIndicators`: 0.
///
/// # Safety
/// See [`super::entry`]; `n` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(instance: Fmi3InstanceHandle, n: *mut usize) -> Fmi3Status {
    count(instance, Call::GetNumberOfEventIndicators, n, |me| {
        me.event_indicator_count()
    })
}

/// `fmi3GetNumberOfContinuousStates`.
///
/// # Safety
/// See [`super::entry`]; `n` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(instance: Fmi3InstanceHandle, n: *mut usize) -> Fmi3Status {
    count(instance, Call::GetNumberOfContinuousStates, n, |me| me.state_count())
}
