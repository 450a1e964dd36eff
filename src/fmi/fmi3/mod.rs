//! The FMI 3.0 binding, co-simulation and model exchange, over the same
//! version-neutral core and the same variable tables as FMI 2.0: the C
//! types, the state table, the exported `fmi3*` entry points, the logger
//! and the `modelDescription.xml` writer.

#[allow(unsafe_code)] // the C entry points: the master's pointers
pub mod entry;
#[allow(unsafe_code)] // calls the host's logger callback
mod logger;
pub mod model_description;
#[allow(unsafe_code)] // the C entry points of model exchange
pub mod model_exchange;
pub mod state_table;
pub mod types;

pub use model_description::{Fmi3Description, time_value_reference};
pub use types::Fmi3Status;
