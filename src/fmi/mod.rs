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

/// What packaging needs of one model: its identifier, `modelDescription.xml`,
/// the equations fragment and one row per variable for `documentation/index.html`.
pub struct ModelDocument {
    /// `modelIdentifier`.
    pub identifier: &'static str,
    /// The complete `modelDescription.xml`.
    pub xml: String,
    /// Equations and notes (HTML fragment).
    pub equations_html: &'static str,
    /// Per variable: name, causality, variability, unit, start, description.
    pub variables: Vec<[String; 6]>,
}

fn document<M: FmuModel>() -> ModelDocument {
    use table::Kind;
    let meta = model_description::ModelMeta::<M>::new();
    let variables = meta
        .table
        .variables()
        .iter()
        .map(|v| {
            let (unit, start) = match &v.kind {
                Kind::Real { unit, start, .. } => (unit.to_string(), start.map(|s| s.to_string()).unwrap_or_default()),
                Kind::Boolean { start, .. } => (String::new(), start.map(|s| s.to_string()).unwrap_or_default()),
                Kind::String { start, .. } => (String::new(), start.map(|s| format!("{s:?}")).unwrap_or_default()),
            };
            [
                v.name.clone(),
                v.causality.as_str().into(),
                v.variability.as_str().into(),
                unit,
                start,
                v.description.clone(),
            ]
        })
        .collect();
    ModelDocument {
        identifier: M::MODEL_IDENTIFIER,
        xml: meta.xml(),
        equations_html: M::documentation_html(),
        variables,
    }
}

/// Every model's [`ModelDocument`].
pub fn model_documents() -> Vec<ModelDocument> {
    vec![
        document::<PlantFmu>(),
        document::<ControllerFmu>(),
        document::<ClosedLoopFmu>(),
    ]
}

/// The `modelDescription.xml` of every model, keyed by model identifier.
pub fn model_descriptions() -> Vec<(&'static str, String)> {
    model_documents().into_iter().map(|d| (d.identifier, d.xml)).collect()
}
