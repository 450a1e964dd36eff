//! # hexa_airship_model
//!
//! Plant, flight controller and mission of the hexa-rotor airship of
//! dos Santos & Cunha Jr. (ISA Transactions, 2019), as specified in
//! `docs/model.md`. Equation numbers `(n)` in the documentation are the paper's.
//!
//! This crate knows nothing of FMI: the FMUs (crate `hexa_airship`) depend on
//! it, never the reverse, so the boundary is the compiler's.
//!
//! - [`physics`]: the plant, a pure state-derivative function.
//! - [`control`]: position and attitude laws, allocation, mission reference,
//!   the sampled controller.
//! - [`sim`]: the closed-loop simulation, and the ensemble of N vehicles in SIMD lanes.
//! - [`numerics`]: RK4, SIMD lanes, the one rule for comparing instants, and
//!   the instruction-set dispatch of the hot paths ([`numerics::isa`]).
//! - [`params`]: Table 1 and Table 2 parameter sets, validated.
//! - [`frames`]: attitude conventions (1-2-3 Euler angles, quaternion).
#![warn(missing_docs)]
// Unsafe code is allowed only where an item says why, in three places: the
// instruction-set dispatch (`numerics::isa`: calling its `target_feature`
// copies), the AVX lane type (`numerics::lanes::avx`: the intrinsics and the
// conversion from and to `Lanes`) and the ensemble's threads
// (`sim::ensemble::threads`: threads that borrow, joined before the borrows end).
// Every unsafe block says why it is sound (`// SAFETY:`), every unsafe
// function what its caller must ensure (`# Safety`).
#![deny(unsafe_code)]
#![deny(clippy::undocumented_unsafe_blocks, clippy::missing_safety_doc)]

pub mod control;
pub mod frames;
pub mod numerics;
pub mod params;
pub mod physics;
pub mod sim;
