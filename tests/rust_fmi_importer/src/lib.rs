//! The FMUs of hexa_airship flown by an independent importer, the Rust `fmi`
//! crate (rust-fmi): the closed-loop FMU alone and the plant + controller pair,
//! compared with the core library's run of the nominal mission.
//!
//! [`unit::CoSimUnit`] is the one thing the masters need from an FMU; [`fmi2`]
//! and [`fmi3`] implement it with the crate's FMI 2.0 and FMI 3.0 imports
//! (the FMI 3.0 FMUs name their vectors as FMI 2.0 does, so one master
//! serves both). The pair's connections come from
//! `modelDescription/connections.json`, the list the Python importer tests use.

pub mod coupling;
pub mod flights;
pub mod fmi2;
pub mod fmi3;
pub mod master;
pub mod nominal;
pub mod unit;
