//! Time integration and the closed loop (plant + controller + mission).

pub mod closed_loop;
pub mod ensemble;
pub mod history;

pub use closed_loop::{Checkpoint, ClosedLoop, ClosedLoopConfig, SimError};
pub use ensemble::{Ensemble, InstructionSet, LANES, VehicleStatus};
pub use history::{History, Sample};
