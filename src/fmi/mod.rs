//! The FMI layer. A master's call flows one way:
//!
//! ```text
//! fmi2::entry   C entry points: pointers checked, panics caught, the state table asked
//!   -> core::Session   the instance: clock, checks, get/set through the table, FMU state
//!     -> core::VariableTable   value reference -> accessor into the model struct
//!       -> models::*   PlantFmu / ControllerFmu / ClosedLoopFmu
//!         -> the FMI-free physics, control and simulation
//! ```
//!
//! [`core`] knows no C type and no FMI version; [`fmi2`] is the FMI 2.0
//! binding over it; [`models`] holds the three models, each one table, and
//! never sees the FMI version.
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::todo,
    clippy::unimplemented
)]

#[allow(unsafe_code)] // C arrays, strings and FMU-state handles
mod c_abi;
pub mod core;
pub mod documents;
pub mod fmi2;
pub mod fmi3;
pub mod models;
pub mod ssp;

pub use documents::{ModelDocument, bench_model_documents, fmi3_only_model_documents, model_documents};
pub use models::{ClosedLoopFmu, ControllerFmu, EnsembleFmu, PASS_THROUGH_WIDTH, PassThroughFmu, PlantFmu};
