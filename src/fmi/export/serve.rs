//! Serving one FMI call on an instance, whatever the version: the call
//! trace, the state table, the interface, the panic guard.

use super::handle::Handle;
use super::panic_guard::{guarded, panic_message};
use super::version::{Interface, TableCall, Version};
use crate::fmi::core::{Category, Status};
use std::ffi::c_void;

/// The instance behind the master's pointer `c`, `None` if it is null.
///
/// # Safety
/// `c` is null or a live pointer from version `V`'s instantiation, not yet
/// freed and used by one thread at a time.
unsafe fn handle<'a, V: Version>(c: *mut c_void) -> Option<&'a mut Handle<V>> {
    // SAFETY: non-null, so a live `Handle<V>` of this thread's by the contract.
    (!c.is_null()).then(|| unsafe { &mut *(c as *mut Handle<V>) })
}

/// The call trace of a function without arguments worth showing: its name.
pub(crate) fn named<C: TableCall>(call: C) -> impl FnOnce() -> String {
    move || call.name().to_owned()
}

/// Serves `call` on the instance behind `c`: logs the call trace (if on),
/// checks the state table and the interface, runs `body`, and turns a panic
/// into an error. A null `c` is an error.
///
/// # Safety
/// `c` is null or a live pointer from version `V`'s instantiation, not yet
/// freed and used by one thread at a time.
pub(crate) unsafe fn serve<V: Version>(
    c: *mut c_void,
    call: V::Call,
    trace: impl FnOnce() -> String,
    body: impl FnOnce(&mut Handle<V>) -> Status,
) -> V::CStatus {
    // SAFETY: by the caller's contract.
    let Some(instance) = (unsafe { handle::<V>(c) }) else {
        return Status::Error.into();
    };
    let outcome = guarded(|| {
        let logger = instance.inner.logger();
        if logger.is_on(Category::Calls) {
            logger.log(Status::Ok, Category::Calls, &trace());
        }
        let state = instance.inner.state();
        if !call.allowed_in(state) {
            return instance.fail(
                call,
                &format!("illegal call sequence: not allowed in state {}", state.name()),
            );
        }
        let interface = if instance.model_exchange {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        };
        if ![Interface::Both, interface].contains(&call.interface()) {
            let kind = if instance.model_exchange {
                "model-exchange"
            } else {
                "co-simulation"
            };
            return instance.fail(call, &format!("not available to a {kind} instance"));
        }
        body(&mut *instance)
    });
    // The closure's borrow of the instance ended when `guarded` returned,
    // unwound or not: the instance is ours again.
    let status = match outcome {
        Ok(status) => status,
        Err(payload) => instance.fail(
            call,
            &format!(
                "internal error (a panic was caught at the FMI boundary: {})",
                panic_message(payload.as_ref())
            ),
        ),
    };
    status.into()
}

/// Refuses `call`, a function this FMU declares it does not provide, with
/// the reason (`why`), once the state table allows it like any call.
///
/// # Safety
/// As for [`serve`].
pub(crate) unsafe fn not_provided<V: Version>(c: *mut c_void, call: V::Call, why: &str) -> V::CStatus {
    // SAFETY: by the caller's contract.
    unsafe { serve::<V>(c, call, named(call), |h: &mut Handle<V>| h.not_provided(call, why)) }
}

/// Refuses `function`, which this FMU does not provide and whose state
/// table row does not exist, in any state, with the reason.
///
/// # Safety
/// As for [`serve`].
pub(crate) unsafe fn refuse<V: Version>(c: *mut c_void, function: &str, why: &str) -> V::CStatus {
    // SAFETY: by the caller's contract.
    let Some(instance) = (unsafe { handle::<V>(c) }) else {
        return Status::Error.into();
    };
    let message = format!("{function}: not provided by this FMU ({why})");
    guarded(|| instance.inner.fail(&message))
        .unwrap_or(Status::Error)
        .into()
}
