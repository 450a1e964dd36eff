//! One bit per machine state, for the versions' state tables: a function's
//! row is the set of the states it is allowed in, a `u16` of these bits.

use crate::fmi::core::ModelState;

/// The bit of `state`.
pub const fn bit(state: ModelState) -> u16 {
    1 << state as u16
}

/// Instantiated.
pub const INSTANTIATED: u16 = bit(ModelState::Instantiated);
/// Configuration Mode (FMI 3.0).
pub const CONFIGURATION: u16 = bit(ModelState::ConfigurationMode);
/// Initialization Mode.
pub const INITIALIZATION: u16 = bit(ModelState::InitializationMode);
/// Step Mode (FMI 2.0: `stepComplete`).
pub const STEP: u16 = bit(ModelState::StepMode);
/// A step was discarded (FMI 2.0 `stepFailed`).
pub const STEP_FAILED: u16 = bit(ModelState::StepFailed);
/// Event Mode.
pub const EVENT: u16 = bit(ModelState::EventMode);
/// Continuous-Time Mode.
pub const CONTINUOUS_TIME: u16 = bit(ModelState::ContinuousTimeMode);
/// Terminated.
pub const TERMINATED: u16 = bit(ModelState::Terminated);
/// Error.
pub const ERROR: u16 = bit(ModelState::Error);
/// Where model-exchange evaluations may be read (both versions).
pub const EVALUATIONS: u16 = INITIALIZATION | EVENT | CONTINUOUS_TIME | TERMINATED | ERROR;
