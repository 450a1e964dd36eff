//! Time integration and the closed loop (plant + controller + mission).

pub mod closed_loop;
pub mod ensemble;
pub mod history;
pub mod thrust_watch;

pub use crate::numerics::isa::InstructionSet;
pub use closed_loop::{Checkpoint, ClosedLoop, ClosedLoopConfig, SimError};
pub use ensemble::{BASELINE_LANES, Ensemble, VehicleStatus};
pub use history::{History, Sample};
pub use thrust_watch::{SUSTAINED_SATURATION_S, ThrustVerdict, ThrustWatch};
