//! The version-neutral FMI core: statuses, the model traits, the variable
//! table, the instance session with its checks, logging, portable FMU states
//! and content hashes. No C types and no FMI version live here; the FMI 2.0
//! and FMI 3.0 bindings ([`super::fmi2`], [`super::fmi3`]), through the
//! shared C boundary ([`super::export`]), map their entry points onto it.

mod arrays;
pub mod description_xml;
mod exchange;
mod fmu_state;
pub mod hash;
pub mod identity_cache;
mod instance;
pub mod logging;
mod model;
mod session;
mod status;
mod table;
pub mod unit_xml;
pub mod units;

/// Date stamped into `generationDateAndTime` by every FMI version's writer:
/// the date of this version of the model descriptions (a constant, so that
/// the generated files are reproducible and the committed copies can be
/// compared byte for byte).
pub const GENERATION_DATE: &str = "2026-12-12T00:00:00Z";

pub use exchange::{EventUpdate, ExchangeInstance, StepEvents};
pub use instance::{ExportedModel, Instance, StateHandle};
pub use logging::{Category, LogSink, Logger};
pub use model::{CoSimulation, DefaultExperiment, Model, ModelExchange, StepError};
pub use session::{ModelState, Session, Snapshot};
pub use status::{Outcome, Status};
pub use table::{
    Causality, Dimension, GetBool, GetReal, GetString, GetU64, Initial, Kind, RealAttrs, Refs, Rows, Scalar, SetBool,
    SetReal, SetString, SetU64, StatePair, TableBuilder, Variability, Variable, VariableTable,
};
