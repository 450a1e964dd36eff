//! The exported FMI 3.0 co-simulation functions: the step, and Step Mode
//! (never entered: co-simulation instances of this FMU have no event mode).

use super::state_table::Call;
use super::types::*;
use super::version::{Fmi3, Fmi3Instance};
use crate::fmi::core::Status;
use crate::fmi::export::serve::{named, serve};

/// `fmi3EnterStepMode`: co-simulation instances have no event mode, so the
/// state table never allows it for them.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: Fmi3InstanceHandle) -> Fmi3Status {
    let call = Call::EnterStepMode;
    // SAFETY: forwarded contract.
    unsafe { serve::<Fmi3>(instance, call, named(call), |_| Status::Error) }
}

/// `fmi3DoStep`: a discarded step asks to terminate and reports the time it
/// kept (the start of the step); no events, no early return.
///
/// # Safety
/// See [`super::entry`]; the four output pointers are null (refused) or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: Fmi3InstanceHandle,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    let call = Call::DoStep;
    let body = |inst: &mut Fmi3Instance| {
        if event_handling_needed.is_null()
            || terminate_simulation.is_null()
            || early_return.is_null()
            || last_successful_time.is_null()
        {
            return inst.null(call, "an output argument");
        }
        let status = inst
            .inner
            .do_step(call.name(), current_communication_point, communication_step_size);
        // SAFETY: checked non-null; writable by the contract.
        unsafe {
            event_handling_needed.write(false);
            early_return.write(false);
            terminate_simulation.write(inst.inner.wants_to_terminate());
            last_successful_time.write(inst.inner.last_successful_time_s());
        }
        status
    };
    // SAFETY: forwarded contract.
    unsafe {
        serve::<Fmi3>(
            instance,
            call,
            || {
                format!(
                    "{}(currentCommunicationPoint={current_communication_point}, communicationStepSize={communication_step_size})",
                    call.name()
                )
            },
            body,
        )
    }
}
