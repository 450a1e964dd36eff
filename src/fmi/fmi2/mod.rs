//! The FMI 2.0 binding, co-simulation and model exchange: the C types, the
//! one allowed-call table of the state machines, the exported `fmi2*` entry
//! points and the `modelDescription.xml` writer. Everything else is the version-neutral
//! [`crate::fmi::core`].

#[allow(unsafe_code)] // the C entry points: the master's pointers
pub mod entry;
#[allow(unsafe_code)] // calls the host's logger callback
mod logger;
pub mod model_description;
#[allow(unsafe_code)] // the C entry points of model exchange: the master's pointers
pub mod model_exchange;
pub mod state_table;
pub mod types;

pub use model_description::Fmi2Description;
pub use state_table::Call;
pub use types::Fmi2Status;
