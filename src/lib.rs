//! # hexa_airship
//!
//! The FMUs of the hexa-rotor airship of dos Santos & Cunha Jr. (ISA
//! Transactions, 2019): the plant, the flight controller, the closed loop and
//! the ensemble, in FMI 2.0 and FMI 3.0, over the model crate
//! [`hexa_airship_model`] (`docs/model.md`), which knows no FMI.
//!
//! - [`fmi`]: the export layer: a version-neutral core, the FMI 2.0 and 3.0
//!   bindings, the models and the documents they are described by.
#![warn(missing_docs)]
// Unsafe code is allowed only in the C entry points, where the master's
// pointers arrive.
#![deny(unsafe_code)]

pub mod fmi;
