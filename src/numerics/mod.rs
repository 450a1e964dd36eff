//! Numerical building blocks shared by the physics, the simulator and the FMI
//! layer: the fixed-step integrator, the one rule for comparing instants and
//! the controller's `atan2`, and the number type of the
//! kernels written once for one vehicle and for lanes of vehicles.

pub mod angles;
pub mod lanes;
pub mod rk4;
pub mod time;

pub use time::is_close;
