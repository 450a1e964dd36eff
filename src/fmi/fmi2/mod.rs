//! The FMI 2.0 binding, co-simulation and model exchange, over the shared
//! export layer ([`crate::fmi::export`]) and the version-neutral
//! [`crate::fmi::core`]: the C types, the allowed-call table of the state
//! machines, [`Fmi2`] (how the export layer serves FMI 2.0), the exported
//! `fmi2*` functions (one call each into the export layer, gathered in
//! [`entry`]) and the `modelDescription.xml` writer.

// The exported functions, by concern (each module holds `extern "C"`
// functions that take the master's pointers, hence `unsafe_code`):
#[allow(unsafe_code)] // `fmi2DoStep`, `fmi2CancelStep`, the `fmi2Get*Status` family
mod co_simulation;
#[allow(unsafe_code)] // the six `fmi2*FMUstate` functions
mod fmu_state;
#[allow(unsafe_code)] // platform, version, instantiation, logging, experiment, init, reset
mod lifecycle;
#[allow(unsafe_code)] // `fmi2SetTime`, the continuous states and the event functions
pub mod model_exchange;
#[allow(unsafe_code)] // `fmi2Get/Set{Real,Integer,Boolean,String}`
mod values;

// Every exported function but model exchange's, at the path the tests use.
pub mod entry;
#[allow(unsafe_code)] // calls the host's variadic logger callback
mod logger;
pub mod model_description;
pub mod state_table;
pub mod types;
// How the export layer serves FMI 2.0.
mod version;

pub use model_description::Fmi2Description;
pub use state_table::Call;
pub use types::Fmi2Status;
pub use version::{Fmi2, Fmi2Instance};
