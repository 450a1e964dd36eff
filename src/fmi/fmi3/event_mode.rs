//! The exported FMI 3.0 Event Mode functions, which FMI 3.0 shares between
//! model exchange and co-simulation with event mode (which this FMU does
//! not have): entering Event Mode and updating the discrete states.

use super::state_table::Call;
use super::types::*;
use super::version::Fmi3;
use crate::fmi::core::EventUpdate;
use crate::fmi::export::exchange::update_discrete_states;
use crate::fmi::export::serve::{named, serve};

/// `fmi3EnterEventMode`: model exchange only (co-simulation instances have
/// no event mode).
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::EnterEventMode;
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi3>(instance, call, named(call), |inst| {
            if !inst.model_exchange {
                return inst.fail(
                    call,
                    "a co-simulation instance of this FMU has no event mode (hasEventMode = false)",
                );
            }
            inst.exchange(call, |me| me.enter_event_mode(call.name()))
        })
    }
}

/// `fmi3UpdateDiscreteStates`: no events, so nothing changes and no event
/// time is scheduled.
///
/// # Safety
/// See [`super::entry`]; every output pointer is null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: Fmi3InstanceHandle,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_of_continuous_states_changed: *mut Fmi3Boolean,
    values_of_continuous_states_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut f64,
) -> Fmi3Status {
    let flags = [
        discrete_states_need_update,
        terminate_simulation,
        nominals_of_continuous_states_changed,
        values_of_continuous_states_changed,
        next_event_time_defined,
    ];
    let null = (flags.iter().any(|p| p.is_null()) || next_event_time.is_null()).then_some("an output argument");
    let write = |update: &EventUpdate| {
        let values = [
            update.discrete_states_need_update,
            update.terminate_simulation,
            update.nominals_changed,
            update.values_changed,
            update.next_event_time_s.is_some(),
        ];
        // SAFETY: checked non-null; writable by the contract.
        unsafe {
            for (p, v) in flags.iter().zip(values) {
                p.write(v);
            }
            next_event_time.write(update.next_event_time_s.unwrap_or(0.0));
        }
    };
    // SAFETY: forwarded contract.
    unsafe { update_discrete_states::<Fmi3>(instance, Call::UpdateDiscreteStates, null, write) }
}
