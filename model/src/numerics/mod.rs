//! Numerical building blocks shared by the physics, the simulator and the FMI
//! layer: the fixed-step integrator, the one rule for comparing instants and
//! the controller's `atan2`, and the number type of the
//! kernels written once for one vehicle and for lanes of vehicles.

pub mod angles;
pub mod format;
pub mod lanes;
pub mod rk4;
pub mod time;

pub use format::short;
pub use time::is_close;

/// True if the processor has AVX2 and FMA: the scalar hot paths
/// ([`crate::physics::Plant::advance`], [`crate::control::Controller::evaluate`])
/// then run a copy of their code compiled for that instruction set. It gives
/// the same bits, since Rust never fuses a multiply and an add on its own, in
/// fewer instructions (three-operand forms instead of register copies).
#[inline]
pub fn has_avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
