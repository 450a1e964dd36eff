//! # hexa_airship
//!
//! The FMUs of the hexa-rotor airship of dos Santos & Cunha Jr. (ISA
//! Transactions, 2019): the plant, the flight controller, the closed loop and
//! the ensemble, in FMI 2.0 and FMI 3.0, over the model crate
//! [`hexa_airship_model`] (`docs/model.md`), which knows no FMI.
//!
//! - [`fmi`]: the export layer: a version-neutral core, the shared C
//!   boundary both versions are served through, the FMI 2.0 and 3.0
//!   bindings, the models and the documents they are described by.
#![warn(missing_docs)]
// Unsafe code is allowed only where the master's pointers arrive: the shared
// C boundary (`fmi::export`) and the exported functions and logger callbacks
// of `fmi::fmi2` and `fmi::fmi3`. Every unsafe function says what its caller
// guarantees, every unsafe block why it holds.
#![deny(unsafe_code)]
#![deny(clippy::undocumented_unsafe_blocks, clippy::missing_safety_doc)]

pub mod fmi;
