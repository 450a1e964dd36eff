//! The FMI 3.0 binding, co-simulation and model exchange, over the shared
//! export layer ([`crate::fmi::export`]) and the same version-neutral core
//! and variable tables as FMI 2.0: the C types, the state table, [`Fmi3`]
//! (how the export layer serves FMI 3.0: `nValues`, `time`, arrays), the
//! exported `fmi3*` functions (gathered in [`entry`]), the logger and the
//! `modelDescription.xml` writer.

// The exported functions, by concern (each module holds `extern "C"`
// functions that take the master's pointers, hence `unsafe_code`):
#[allow(unsafe_code)] // `fmi3DoStep`, `fmi3EnterStepMode`
mod co_simulation;
#[allow(unsafe_code)] // `fmi3EnterEventMode`, `fmi3UpdateDiscreteStates`
mod event_mode;
#[allow(unsafe_code)] // the six `fmi3*FMUState` functions
mod fmu_state;
#[allow(unsafe_code)] // version, three instantiations, logging, init, Configuration Mode, reset
mod lifecycle;
#[allow(unsafe_code)] // `fmi3SetTime`, the continuous states, the counts
pub mod model_exchange;
#[allow(unsafe_code)] // clocks, dependencies, derivatives, scheduled execution: refused
mod not_provided;
#[allow(unsafe_code)] // `fmi3Get/Set*` of the thirteen types (`time` and arrays included)
mod values;

// Every exported function but model exchange's, at the path the tests use.
pub mod entry;
#[allow(unsafe_code)] // calls the host's `logMessage` callback
mod logger;
pub mod model_description;
pub mod state_table;
pub mod types;
// How the export layer serves FMI 3.0 (`nValues`, `time`, arrays).
mod version;

pub use model_description::{Fmi3Description, time_value_reference};
pub use types::Fmi3Status;
pub use version::{Fmi3, Fmi3Instance};
