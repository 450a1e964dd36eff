//! The FMI layer, FMI 2.0 and FMI 3.0 over one core. A master's call flows
//! one way:
//!
//! ```text
//! fmi2::* / fmi3::*   the exported C functions: one call each into the export layer
//!   -> export         pointers checked, panics caught, the state table asked, once for both versions
//!     -> core::Instance / core::Session   the instance: clock, checks, get/set through the table, FMU state
//!       -> core::VariableTable   value reference -> accessor into the model struct
//!         -> models::*   PlantFmu / ControllerFmu / ClosedLoopFmu / EnsembleFmu / PassThroughFmu
//!           -> the FMI-free model crate (physics, control, simulation)
//! ```
//!
//! [`core`] knows no C type and no FMI version; [`export`] knows C but no
//! particular version (a version is a [`export::Version`]); [`fmi2`] and
//! [`fmi3`] hold their C types, state tables, model-description writers and
//! the thin exported functions; [`models`] holds the models, each one table,
//! and never sees the FMI version.
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::todo,
    clippy::unimplemented
)]

pub mod core;
pub mod documents;
#[allow(unsafe_code)] // C arrays, strings, instance and FMU-state handles
pub mod export;
pub mod fmi2;
pub mod fmi3;
pub mod models;
pub mod ssp;

pub use documents::{ModelDocument, bench_model_documents, fmi3_only_model_documents, model_documents};
pub use models::{ClosedLoopFmu, ControllerFmu, EnsembleFmu, PASS_THROUGH_WIDTH, PassThroughFmu, PlantFmu};
