//! The FMU models (three in FMI 2.0 and 3.0, the ensemble in FMI 3.0 only), one variable table each, the variable blocks they
//! share, the plant-controller connections, the registry that lists them,
//! and the pass-through baseline the benchmarks fly beside them.

mod attitude_outputs;
mod blocks;
mod closed_loop;
pub mod connections;
mod controller;
mod ensemble;
mod ensemble_state;
mod ensemble_step_start;
mod pass_through;
mod plant;
pub mod registry;

pub use blocks::MissionLegs;
pub use closed_loop::ClosedLoopFmu;
pub use controller::ControllerFmu;
pub use ensemble::{EnsembleFmu, VEHICLE_COUNT_RANGE, VEHICLE_COUNT_START};
pub use pass_through::{PASS_THROUGH_WIDTH, PassThroughFmu};
pub use plant::PlantFmu;
