//! The model-exchange functions both versions have (FMI 2.0 and 3.0 section
//! 3.2): time and continuous states in, derivatives, states, nominals and
//! event indicators out, the mode changes and the integrator-step and
//! discrete-state updates, served once and handed to the instance's
//! [`ExchangeInstance`].

use super::c_abi::{slice, slice_mut};
use super::handle::Handle;
use super::serve::{named, serve};
use super::version::{TableCall, Version};
use crate::fmi::core::{EventUpdate, ExchangeInstance, Status};
use std::ffi::c_void;

/// `SetTime`: a finite time not before the start time.
///
/// # Safety
/// `c` as for [`serve`].
pub(crate) unsafe fn set_time<V: Version>(c: *mut c_void, call: V::Call, time_s: f64) -> V::CStatus {
    let trace = || format!("{}(time={time_s})", call.name());
    // SAFETY: by the caller's contract.
    unsafe {
        serve::<V>(c, call, trace, |h: &mut Handle<V>| {
            h.exchange(call, |me| me.set_time(call.name(), time_s))
        })
    }
}

/// `SetContinuousStates` from the `n` values at `x`; `count` and `argument`
/// are the version's names of `n` and `x`.
///
/// # Safety
/// `c` as for [`serve`]; `x` is null (refused if `n > 0`) or holds `n` elements.
pub(crate) unsafe fn set_continuous_states<V: Version>(
    c: *mut c_void,
    call: V::Call,
    x: *const f64,
    n: usize,
    (count, argument): (&'static str, &'static str),
) -> V::CStatus {
    let trace = || format!("{}({count}={n})", call.name());
    let body = |h: &mut Handle<V>| {
        // SAFETY: `n` elements by the caller's contract.
        let Some(x) = (unsafe { slice(x, n) }) else {
            return h.null(call, argument);
        };
        h.exchange(call, |me| me.set_continuous_states(call.name(), x))
    };
    // SAFETY: by the caller's contract.
    unsafe { serve::<V>(c, call, trace, body) }
}

/// The shape of the four functions that fill a vector of `n` values
/// (derivatives, states, nominals, event indicators).
///
/// # Safety
/// `c` as for [`serve`]; `out` is null (refused if `n > 0`) or holds `n`
/// writable elements.
pub(crate) unsafe fn fill<V: Version>(
    c: *mut c_void,
    call: V::Call,
    out: *mut f64,
    n: usize,
    argument: &'static str,
    get: fn(&mut dyn ExchangeInstance, &str, &mut [f64]) -> Status,
) -> V::CStatus {
    let trace = || format!("{}(n={n})", call.name());
    let body = |h: &mut Handle<V>| {
        // SAFETY: `n` writable elements by the caller's contract.
        let Some(out) = (unsafe { slice_mut(out, n) }) else {
            return h.null(call, argument);
        };
        h.exchange(call, |me| get(me, call.name(), out))
    };
    // SAFETY: by the caller's contract.
    unsafe { serve::<V>(c, call, trace, body) }
}

/// A mode change without arguments (`EnterEventMode`, `EnterContinuousTimeMode`).
///
/// # Safety
/// `c` as for [`serve`].
pub(crate) unsafe fn enter<V: Version>(
    c: *mut c_void,
    call: V::Call,
    enter: fn(&mut dyn ExchangeInstance, &str) -> Status,
) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe {
        serve::<V>(c, call, named(call), |h: &mut Handle<V>| {
            h.exchange(call, |me| enter(me, call.name()))
        })
    }
}

/// `CompletedIntegratorStep`: never asks for event mode or termination.
///
/// # Safety
/// `c` as for [`serve`]; the two output pointers are null (refused) or writable.
pub(crate) unsafe fn completed_integrator_step<V: Version, B: From<bool>>(
    c: *mut c_void,
    call: V::Call,
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
) -> V::CStatus {
    let body = |h: &mut Handle<V>| {
        if enter_event_mode.is_null() || terminate_simulation.is_null() {
            return h.null(call, "enterEventMode or terminateSimulation");
        }
        h.exchange(call, |me| {
            let (status, events) = me.completed_integrator_step(call.name());
            // SAFETY: checked non-null; writable by the caller's contract.
            unsafe {
                enter_event_mode.write(B::from(events.enter_event_mode));
                terminate_simulation.write(B::from(events.terminate_simulation));
            }
            status
        })
    };
    // SAFETY: by the caller's contract.
    unsafe { serve::<V>(c, call, named(call), body) }
}

/// `NewDiscreteStates` (FMI 2.0), `UpdateDiscreteStates` (FMI 3.0): no
/// events, so nothing changes and no event time is scheduled. `null` names
/// the output argument that is a null pointer, if one is; `write` stores the
/// update in the version's output arguments.
///
/// # Safety
/// `c` as for [`serve`].
pub(crate) unsafe fn update_discrete_states<V: Version>(
    c: *mut c_void,
    call: V::Call,
    null: Option<&'static str>,
    write: impl FnOnce(&EventUpdate),
) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe {
        serve::<V>(c, call, named(call), |h: &mut Handle<V>| {
            if let Some(argument) = null {
                return h.null(call, argument);
            }
            h.exchange(call, |me| {
                let (status, update) = me.update_discrete_states(call.name());
                write(&update);
                status
            })
        })
    }
}
