//! The exported FMI 2.0 model-exchange functions (FMI 2.0.4 section 3.2):
//! time and continuous states in, derivatives out, and the event functions
//! of a model without events. Each is one call of
//! `crate::fmi::export::exchange` (the state table also refuses them for
//! a co-simulation instance).
//!
//! The safety contract of every function: `c` is null (refused) or a live
//! instance from `fmi2Instantiate`, used by one thread at a time; arrays are
//! null (refused when their length is not 0) or hold the given number of
//! elements; output pointers are null (refused) or writable.

use super::state_table::Call;
use super::types::{Fmi2Boolean, Fmi2Component, Fmi2EventInfo, Fmi2Status};
use super::version::Fmi2;
use crate::fmi::core::EventUpdate;
use crate::fmi::export::exchange;

/// `fmi2SetTime`: a finite time not before the start time; Continuous-Time
/// Mode only (the table allows Event Mode for purely discrete-time FMUs).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { exchange::set_time::<Fmi2>(c, Call::SetTime, time) }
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
    // SAFETY: forwarded contract.
    unsafe { exchange::set_continuous_states::<Fmi2>(c, Call::SetContinuousStates, x, nx, ("nx", "x")) }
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
        exchange::fill::<Fmi2>(c, Call::GetDerivatives, derivatives, nx, "derivatives", |me, f, out| {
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
        exchange::fill::<Fmi2>(c, Call::GetContinuousStates, x, nx, "x", |me, f, out| {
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
        exchange::fill::<Fmi2>(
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
        exchange::fill::<Fmi2>(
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
    // SAFETY: forwarded contract.
    unsafe { exchange::enter::<Fmi2>(c, Call::EnterEventMode, |me, f| me.enter_event_mode(f)) }
}

/// `fmi2NewDiscreteStates`: no events, so nothing changes and no event
/// time is scheduled.
///
/// # Safety
/// See the module documentation; `event_info` is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Fmi2Component, event_info: *mut Fmi2EventInfo) -> Fmi2Status {
    let null = event_info.is_null().then_some("fmi2eventInfo");
    let write = |update: &EventUpdate| {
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
    };
    // SAFETY: forwarded contract.
    unsafe { exchange::update_discrete_states::<Fmi2>(c, Call::NewDiscreteStates, null, write) }
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        exchange::enter::<Fmi2>(c, Call::EnterContinuousTimeMode, |me, f| {
            me.enter_continuous_time_mode(f)
        })
    }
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
    // SAFETY: forwarded contract.
    unsafe {
        exchange::completed_integrator_step::<Fmi2, Fmi2Boolean>(
            c,
            Call::CompletedIntegratorStep,
            enter_event_mode,
            terminate_simulation,
        )
    }
}
