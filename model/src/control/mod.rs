//! The flight control system (docs/model.md section 7) and the mission reference
//! (section 8). The controller computes with its own design model (nominal
//! densities), never with the plant's.

pub mod allocation;
pub mod attitude;
pub mod controller;
pub mod mission;
pub mod position;
pub mod sampled;

pub use attitude::HeadingCmd;
pub use controller::{Controller, ControllerOutput, ControllerOutputOf, Measurement, MeasurementOf};
pub use mission::{Leg, Mission, Reference, Timeline};
pub use sampled::{SampleGrid, SampledController};
