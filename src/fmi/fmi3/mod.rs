//! The FMI 3.0 binding, co-simulation and model exchange, over the shared
//! export layer ([`crate::fmi::export`]) and the same version-neutral core
//! and variable tables as FMI 2.0: the C types, the state table, [`Fmi3`]
//! (how the export layer serves FMI 3.0: `nValues`, `time`, arrays), the
//! exported `fmi3*` functions (gathered in [`entry`]), the logger and the
//! `modelDescription.xml` writer.

#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod co_simulation;
pub mod entry;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod event_mode;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod fmu_state;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod lifecycle;
#[allow(unsafe_code)] // calls the host's logger callback
mod logger;
pub mod model_description;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
pub mod model_exchange;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod not_provided;
pub mod state_table;
pub mod types;
#[allow(unsafe_code)] // the exported C functions: the master's pointers
mod values;
mod version;

pub use model_description::{Fmi3Description, time_value_reference};
pub use types::Fmi3Status;
pub use version::{Fmi3, Fmi3Instance};
