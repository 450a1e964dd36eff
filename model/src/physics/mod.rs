//! The airship plant (docs/model.md sections 2-6): pure physics, no FMI.
//!
//! Each module holds one physical effect; [`plant`] assembles them into the
//! state derivative, a pure function of (parameters, ambient, state, inputs).

pub mod added_mass;
pub mod aerostatics;
pub mod atmosphere;
pub mod balance;
pub mod coefficients;
pub mod generalized_mass;
pub mod plant;
pub mod rotors;

pub use balance::StaticBalance;
pub use plant::{HeldInput, Plant, PlantInput, PlantState, STATE_DIM};
