//! The three FMU models and the parameter/output blocks they share.

mod closed_loop;
mod common;
mod controller;
mod plant;

pub use closed_loop::ClosedLoopFmu;
pub use controller::ControllerFmu;
pub use plant::PlantFmu;
