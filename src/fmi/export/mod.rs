//! The export layer, version-neutral: what FMI 2.0 and FMI 3.0 do alike at
//! the C boundary, implemented once over a [`Version`] (its C status, its
//! state table, the spelling of its arguments). A version's exported
//! `extern "C"` functions (in [`super::fmi2`], [`super::fmi3`]) are one call
//! of these each.
//!
//! - [`handle`]: [`Handle`], what the master's instance pointer points to;
//! - `serve`: one call served (trace, state table, interface, panic guard);
//! - `instantiate`: instance-name and identity checks, the model found by
//!   its identity, freeing;
//! - `lifecycle`, `values`, `fmu_state`, `exchange`: the function
//!   families both versions have;
//! - `c_abi`, `panic_guard`, `owned_states`, `state_calls`, `state_bits`,
//!   `log_text`: the pieces under them.
//!
//! Safety: every function that takes the master's pointers is an `unsafe
//! fn` whose `# Safety` section says what its caller (an exported function,
//! passing on its own contract) guarantees.

pub(crate) mod c_abi;
pub(crate) mod c_status;
pub(crate) mod exchange;
pub(crate) mod fmu_state;
pub mod handle;
pub(crate) mod instantiate;
pub(crate) mod lifecycle;
pub(crate) mod log_text;
pub(crate) mod owned_states;
pub(crate) mod panic_guard;
pub(crate) mod serve;
pub(crate) mod state_bits;
pub(crate) mod state_calls;
pub(crate) mod values;
pub mod version;

pub use handle::Handle;
pub use version::{Interface, TableCall, Version};
