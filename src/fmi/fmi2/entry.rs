//! The exported `fmi2*` functions common to the interface types and those
//! of co-simulation, by concern: `super::lifecycle`, `super::values`,
//! `super::fmu_state` and `super::co_simulation` (model exchange: the
//! sibling module [`super::model_exchange`]). Each turns its C arguments over to the shared
//! export layer ([`crate::fmi::export`]), which refuses null pointers, asks
//! the state table whether the call is allowed now, and catches any panic so
//! that none unwinds into the host.
//!
//! Each function's `# Safety` section says what the caller must guarantee:
//! pointers that are null (refused with an error and a message) or valid for
//! the counts given, NUL-terminated strings, and instances and FMU states
//! that this library handed out and that are not yet freed. Within that
//! contract no argument makes a function crash, hang or write out of bounds.

pub use super::co_simulation::*;
pub use super::fmu_state::*;
pub use super::lifecycle::*;
pub use super::values::*;
pub use super::version::Fmi2Instance;
