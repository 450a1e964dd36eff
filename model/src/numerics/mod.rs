//! Numerical building blocks shared by the physics, the controller and the
//! simulator: the fixed-step integrator, the one rule for comparing instants,
//! the branch-free `atan2` and `asin` of the controller, the number type of the kernels written once for
//! one vehicle and for lanes of vehicles, and the instruction-set dispatch
//! of those kernels.

pub mod format;
pub mod isa;
pub mod lanes;
pub mod rk4;
pub mod time;
pub mod trig;

pub use format::short;
pub use time::is_close;
