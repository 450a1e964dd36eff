//! The FMI 2.0 co-simulation layer: the only place with `unsafe` code and C
//! types. A master's call flows: [`abi`] (pointers, panics) -> [`instance`]
//! (state machine, checks) -> [`table`] (value reference -> field) -> the
//! models in [`models`] -> the FMI-free physics and control.
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::todo,
    clippy::unimplemented
)]

pub mod abi;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model;
pub mod model_description;
pub mod models;
pub mod table;
pub mod units;

pub use model::FmuModel;
pub use models::{ClosedLoopFmu, ControllerFmu, PlantFmu};

/// The `modelDescription.xml` of every model, keyed by model identifier.
pub fn model_descriptions() -> Vec<(&'static str, String)> {
    use model_description::ModelMeta;
    vec![
        (PlantFmu::MODEL_IDENTIFIER, ModelMeta::<PlantFmu>::new().xml()),
        (ControllerFmu::MODEL_IDENTIFIER, ModelMeta::<ControllerFmu>::new().xml()),
        (ClosedLoopFmu::MODEL_IDENTIFIER, ModelMeta::<ClosedLoopFmu>::new().xml()),
    ]
}

/// The documentation fragment of every model, keyed by model identifier.
pub fn documentation_fragments() -> Vec<(&'static str, &'static str)> {
    vec![
        (PlantFmu::MODEL_IDENTIFIER, PlantFmu::documentation_html()),
        (ControllerFmu::MODEL_IDENTIFIER, ControllerFmu::documentation_html()),
        (ClosedLoopFmu::MODEL_IDENTIFIER, ClosedLoopFmu::documentation_html()),
    ]
}
