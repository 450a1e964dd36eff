//! # hexa_airship
//!
//! Plant, flight controller and mission of the hexa-rotor airship of
//! dos Santos & Cunha Jr. (ISA Transactions, 2019), as specified in
//! `docs/model.md`. Equation numbers `(n)` in the documentation are the paper's.
//!
//! - [`physics`]: the plant, a pure state-derivative function (no FMI).
//! - [`control`]: position and attitude laws, allocation, mission reference,
//!   the sampled controller.
//! - [`sim`]: the closed-loop simulation, and the ensemble of N vehicles in SIMD lanes.
//! - [`numerics`]: RK4 and the one rule for comparing instants.
//! - [`params`]: Table 1 and Table 2 parameter sets, validated.
//! - [`frames`]: attitude conventions (1-2-3 Euler angles, quaternion).
//! - [`fmi`]: the FMUs: a version-neutral core, the FMI 2.0 binding, the models.
#![warn(missing_docs)]
// The C entry points in `fmi` and the instruction-set dispatch of
// `sim::ensemble` are the only unsafe code; they allow it where they need it.
#![deny(unsafe_code)]

pub mod control;
pub mod fmi;
pub mod frames;
pub mod numerics;
pub mod params;
pub mod physics;
pub mod sim;
