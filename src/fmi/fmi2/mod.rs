//! The FMI 2.0 binding, co-simulation and model exchange, over the shared
//! export layer ([`crate::fmi::export`]) and the version-neutral
//! [`crate::fmi::core`]: the C types, the allowed-call table of the state
//! machines, [`Fmi2`] (how the export layer serves FMI 2.0), the exported
//! `fmi2*` functions (one call each into the export layer, gathered in
//! [`entry`]) and the `modelDescription.xml` writer.

#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod co_simulation;
pub mod entry;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod fmu_state;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod lifecycle;
#[allow(unsafe_code)] // calls the host's logger callback
mod logger;
pub mod model_description;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
pub mod model_exchange;
pub mod state_table;
pub mod types;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod values;
mod version;

pub use model_description::Fmi2Description;
pub use state_table::Call;
pub use types::Fmi2Status;
pub use version::{Fmi2, Fmi2Instance};
