//! No panic unwinds into the host: every FMI call runs inside [`guarded`],
//! and a panic's message goes to the FMI logger (through the error the call
//! returns), not to the host's stderr.

use std::any::Any;
use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;

/// The text of a caught panic.
pub(crate) fn panic_message(payload: &(dyn Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("no message")
}

thread_local! {
    /// True while this thread serves an FMI call: a panic's message then goes
    /// to the FMI logger (through the error the call returns), not to the
    /// host's stderr. A `Cell<bool>` has no destructor, so no thread-exit
    /// hook keeps the library loaded.
    static IN_CALL: Cell<bool> = const { Cell::new(false) };
}

static PANIC_HOOK: Once = Once::new();

/// The panic hook of this library's copy of std (a cdylib has its own): quiet
/// inside FMI calls, whose panics are caught and logged; the usual message
/// otherwise.
fn quiet_inside_calls(info: &std::panic::PanicHookInfo<'_>) {
    if !IN_CALL.with(Cell::get) {
        eprintln!("{info}");
    }
}

/// Installs [`quiet_inside_calls`] once per process (a function item: the
/// hook's box holds nothing, so nothing leaks when the library is unloaded).
pub(crate) fn install_panic_hook() {
    PANIC_HOOK.call_once(|| std::panic::set_hook(Box::new(quiet_inside_calls)));
}

/// Runs `body` as one FMI call: a panic is caught (and its message kept off
/// stderr) and returned as `Err` with its payload.
pub(crate) fn guarded<R>(body: impl FnOnce() -> R) -> std::thread::Result<R> {
    IN_CALL.with(|c| c.set(true));
    let outcome = catch_unwind(AssertUnwindSafe(body));
    IN_CALL.with(|c| c.set(false));
    outcome
}
