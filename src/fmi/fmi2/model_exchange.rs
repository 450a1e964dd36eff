//! The exported FMI 2.0 model-exchange functions (FMI 2.0.4 section 3.2):
//! time and continuous states in, derivatives out, and the event functions
//! of a model without events. Each is served like the common functions of
//! [`super::entry`]: pointers checked, the state table asked (which also
//! refuses them for a co-simulation instance), panics caught, then handed
//! to the instance's [`crate::fmi::core::ExchangeInstance`].
//!
//! The safety contract of every function is that of [`super::entry`]: `c` is
//! null (refused) or a live instance from `fmi2Instantiate`, used by one
//! thread at a time; arrays are null (refused when their length is not 0)
//! or hold the given number of elements; output pointers are null (refused)
//! or writable.

use super::entry::{Fmi2Instance, null, serve};
use super::state_table::Call;
use super::types::{Fmi2Boolean, Fmi2Component, Fmi2EventInfo, Fmi2Status};
use crate::fmi::c_abi::{slice, slice_mut};
use crate::fmi::core::{ExchangeInstance, Status};

/// Runs `body` on the model-exchange side of the instance; `Error` if its
/// model has none (never for an instance created for model exchange).
fn exchange(inst: &mut Fmi2Instance, call: Call, body: impl FnOnce(&mut dyn ExchangeInstance) -> Status) -> Status {
    match inst.inner.model_exchange() {
        Some(me) => body(me),
        None => {
            let id = inst.inner.identifier();
            inst.inner.fail(&format!("{}: {id} has no model exchange", call.name()))
        }
    }
}

/// `fmi2SetTime`: a finite time not before the start time; Continuous-Time
/// Mode only (the table allows Event Mode for purely discrete-time FMUs).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
    let call = Call::SetTime;
    serve(
        c,
        call,
        || format!("{}(time={time})", call.name()),
        |inst| exchange(inst, call, |me| me.set_time(call.name(), time)),
    )
}

/// `fmi2SetContinuousStates`: `fmi2Discard` (logged), the states unchanged,
/// for a vector outside the model's domain, e.g. a quaternion whose norm is
/// not within 1 +- 0.1 (zero, tiny, drifted) or a speed beyond the plant's
/// bounds; `fmi2Error` for a NaN or an infinity.
///
/// # Safety
/// See the module documentation; `x` holds `nx` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: Fmi2Component, x: *const f64, nx: usize) -> Fmi2Status {
    let call = Call::SetContinuousStates;
    serve(
        c,
        call,
        || format!("{}(nx={nx})", call.name()),
        |inst| {
            // SAFETY: `nx` elements by the contract.
            let Some(x) = (unsafe { slice(x, nx) }) else {
                return null(inst, call, "x");
            };
            exchange(inst, call, |me| me.set_continuous_states(call.name(), x))
        },
    )
}

/// The shape of the four functions that fill a vector of `n` values.
///
/// # Safety
/// `out` holds `n` writable elements or is null.
unsafe fn fill(
    c: Fmi2Component,
    call: Call,
    out: *mut f64,
    n: usize,
    argument: &'static str,
    get: fn(&mut dyn ExchangeInstance, &str, &mut [f64]) -> Status,
) -> Fmi2Status {
    serve(
        c,
        call,
        || format!("{}(n={n})", call.name()),
        |inst| {
            // SAFETY: `n` writable elements by the contract.
            let Some(out) = (unsafe { slice_mut(out, n) }) else {
                return null(inst, call, argument);
            };
            exchange(inst, call, |me| get(me, call.name(), out))
        },
    )
}

/// `fmi2GetDerivatives`: `fmi2Discard` (logged) if a derivative is not
/// finite (the states are in the model's domain: `fmi2SetContinuousStates`
/// refuses the others).
///
/// # Safety
/// See the module documentation; `derivatives` holds `nx` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: Fmi2Component, derivatives: *mut f64, nx: usize) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        fill(c, Call::GetDerivatives, derivatives, nx, "derivatives", |me, f, out| {
            me.get_derivatives(f, out)
        })
    }
}

/// `fmi2GetContinuousStates`.
///
/// # Safety
/// See the module documentation; `x` holds `nx` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: Fmi2Component, x: *mut f64, nx: usize) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        fill(c, Call::GetContinuousStates, x, nx, "x", |me, f, out| {
            me.get_continuous_states(f, out)
        })
    }
}

/// `fmi2GetNominalsOfContinuousStates`.
///
/// # Safety
/// See the module documentation; `x_nominal` holds `nx` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        fill(
            c,
            Call::GetNominalsOfContinuousStates,
            x_nominal,
            nx,
            "x_nominal",
            |me, f, out| me.get_nominals(f, out),
        )
    }
}

/// `fmi2GetEventIndicators`: the plant has none (`ni` must be 0).
///
/// # Safety
/// See the module documentation; `indicators` holds `ni` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: Fmi2Component, indicators: *mut f64, ni: usize) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        fill(
            c,
            Call::GetEventIndicators,
            indicators,
            ni,
            "eventIndicators",
            |me, f, out| me.get_event_indicators(f, out),
        )
    }
}

/// `fmi2EnterEventMode`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    let call = Call::EnterEventMode;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| exchange(inst, call, |me| me.enter_event_mode(call.name())),
    )
}

/// `fmi2NewDiscreteStates`: no events, so nothing changes and no event
/// time is scheduled.
///
/// # Safety
/// See the module documentation; `event_info` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Fmi2Component, event_info: *mut Fmi2EventInfo) -> Fmi2Status {
    let call = Call::NewDiscreteStates;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| {
            if event_info.is_null() {
                return null(inst, call, "fmi2eventInfo");
            }
            exchange(inst, call, |me| {
                let (status, update) = me.update_discrete_states(call.name());
                let info = Fmi2EventInfo {
                    new_discrete_states_needed: Fmi2Boolean::from(update.discrete_states_need_update),
                    terminate_simulation: Fmi2Boolean::from(update.terminate_simulation),
                    nominals_of_continuous_states_changed: Fmi2Boolean::from(update.nominals_changed),
                    values_of_continuous_states_changed: Fmi2Boolean::from(update.values_changed),
                    next_event_time_defined: Fmi2Boolean::from(update.next_event_time_s.is_some()),
                    next_event_time: update.next_event_time_s.unwrap_or(0.0),
                };
                // SAFETY: checked non-null; writable by the contract.
                unsafe { event_info.write(info) };
                status
            })
        },
    )
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    let call = Call::EnterContinuousTimeMode;
    serve(
        c,
        call,
        || call.name().to_owned(),
        |inst| exchange(inst, call, |me| me.enter_continuous_time_mode(call.name())),
    )
}

/// `fmi2CompletedIntegratorStep`: never asks for event mode or termination
/// (and the model description says the call is not needed).
///
/// # Safety
/// See the module documentation; the two output pointers are null (refused)
/// or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    let call = Call::CompletedIntegratorStep;
    serve(
        c,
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
                    enter_event_mode.write(Fmi2Boolean::from(events.enter_event_mode));
                    terminate_simulation.write(Fmi2Boolean::from(events.terminate_simulation));
                }
                status
            })
        },
    )
}
