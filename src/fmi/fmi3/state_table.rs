//! The FMI 3.0 state machine (FMI 3.0 sections 2.3, 3.2 and 4.2: the
//! "Allowed Function Calls" of each state), as one mask per function. Every
//! entry point asks [`Call::allowed_in`] before doing anything; a call
//! outside its states is answered with a logged "illegal call sequence" and
//! `fmi3Error`.
//!
//! The states of the standard this FMU enters are Instantiated,
//! Initialization Mode, Event Mode (model exchange), Step Mode
//! (co-simulation), Continuous-Time Mode (model exchange) and Terminated.
//! Configuration Mode is entered (from Instantiated) by a model with
//! structural parameters (`HexaAirshipEnsemble`'s `N`); Reconfiguration,
//! Intermediate Update and Clock Activation Mode are never entered (no
//! tunable structural parameters, no intermediate update, no clocks, no
//! scheduled execution). Two states of the core are
//! finer than the standard's:
//! - [`ModelState::StepFailed`] is Step Mode after a discarded step that
//!   asked to terminate: everything of Step Mode but stepping on
//!   (`fmi3DoStep`, `fmi3EnterEventMode`, `fmi3EnterConfigurationMode`);
//! - [`ModelState::Error`] is where an `fmi3Error` leads, which FMI 3.0
//!   makes the Terminated state: the same calls as Terminated.
//!
//! Functions that need a clock, scheduled execution or
//! `providesEvaluateDiscreteStates` are refused in every state by their
//! entry points and have no mask here.

use crate::fmi::core::ModelState;
pub use crate::fmi::export::Interface;
use crate::fmi::export::state_bits::{
    CONFIGURATION, CONTINUOUS_TIME, ERROR, EVALUATIONS, EVENT, INITIALIZATION, INSTANTIATED, STEP, STEP_FAILED,
    TERMINATED, bit,
};
use crate::fmi::export::version::table_call;

/// Super state "FMU State Setable": everything after instantiation.
const ANY: u16 =
    INSTANTIATED | CONFIGURATION | INITIALIZATION | EVENT | STEP | STEP_FAILED | CONTINUOUS_TIME | TERMINATED | ERROR;
/// Where values may be read.
const READABLE: u16 = ANY;
/// Where floats may be written (in Continuous-Time Mode continuous inputs only,
/// see [`crate::fmi::core::Session::settable`]).
const WRITABLE_FLOAT: u16 =
    INSTANTIATED | CONFIGURATION | INITIALIZATION | EVENT | STEP | STEP_FAILED | CONTINUOUS_TIME;
/// Where the other types may be written (none can be continuous).
const WRITABLE: u16 = INSTANTIATED | CONFIGURATION | INITIALIZATION | EVENT | STEP | STEP_FAILED;
/// Where partial derivatives may be asked for.
const DERIVATIVES: u16 = INITIALIZATION | EVENT | STEP | STEP_FAILED | CONTINUOUS_TIME | TERMINATED | ERROR;

/// The FMI 3.0 functions that take an instance and have a state mask.
#[allow(missing_docs)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    GetFloat32,
    GetFloat64,
    GetInt8,
    GetUInt8,
    GetInt16,
    GetUInt16,
    GetInt32,
    GetUInt32,
    GetInt64,
    GetUInt64,
    GetBoolean,
    GetString,
    GetBinary,
    SetFloat32,
    SetFloat64,
    SetInt8,
    SetUInt8,
    SetInt16,
    SetUInt16,
    SetInt32,
    SetUInt32,
    SetInt64,
    SetUInt64,
    SetBoolean,
    SetString,
    SetBinary,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    EnterConfigurationMode,
    ExitConfigurationMode,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    EnterStepMode,
    GetOutputDerivatives,
    DoStep,
}

impl Call {
    /// Every function with a mask, for tests that go through the whole table.
    pub const ALL: [Call; 59] = [
        Call::SetDebugLogging,
        Call::FreeInstance,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::EnterEventMode,
        Call::Terminate,
        Call::Reset,
        Call::GetFloat32,
        Call::GetFloat64,
        Call::GetInt8,
        Call::GetUInt8,
        Call::GetInt16,
        Call::GetUInt16,
        Call::GetInt32,
        Call::GetUInt32,
        Call::GetInt64,
        Call::GetUInt64,
        Call::GetBoolean,
        Call::GetString,
        Call::GetBinary,
        Call::SetFloat32,
        Call::SetFloat64,
        Call::SetInt8,
        Call::SetUInt8,
        Call::SetInt16,
        Call::SetUInt16,
        Call::SetInt32,
        Call::SetUInt32,
        Call::SetInt64,
        Call::SetUInt64,
        Call::SetBoolean,
        Call::SetString,
        Call::SetBinary,
        Call::GetNumberOfVariableDependencies,
        Call::GetVariableDependencies,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::FreeFmuState,
        Call::SerializedFmuStateSize,
        Call::SerializeFmuState,
        Call::DeserializeFmuState,
        Call::GetDirectionalDerivative,
        Call::GetAdjointDerivative,
        Call::EnterConfigurationMode,
        Call::ExitConfigurationMode,
        Call::UpdateDiscreteStates,
        Call::EnterContinuousTimeMode,
        Call::CompletedIntegratorStep,
        Call::SetTime,
        Call::SetContinuousStates,
        Call::GetContinuousStateDerivatives,
        Call::GetEventIndicators,
        Call::GetContinuousStates,
        Call::GetNominalsOfContinuousStates,
        Call::GetNumberOfEventIndicators,
        Call::GetNumberOfContinuousStates,
        Call::EnterStepMode,
        Call::GetOutputDerivatives,
        Call::DoStep,
    ];

    /// The C name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi3SetDebugLogging",
            Call::FreeInstance => "fmi3FreeInstance",
            Call::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call::EnterEventMode => "fmi3EnterEventMode",
            Call::Terminate => "fmi3Terminate",
            Call::Reset => "fmi3Reset",
            Call::GetFloat32 => "fmi3GetFloat32",
            Call::GetFloat64 => "fmi3GetFloat64",
            Call::GetInt8 => "fmi3GetInt8",
            Call::GetUInt8 => "fmi3GetUInt8",
            Call::GetInt16 => "fmi3GetInt16",
            Call::GetUInt16 => "fmi3GetUInt16",
            Call::GetInt32 => "fmi3GetInt32",
            Call::GetUInt32 => "fmi3GetUInt32",
            Call::GetInt64 => "fmi3GetInt64",
            Call::GetUInt64 => "fmi3GetUInt64",
            Call::GetBoolean => "fmi3GetBoolean",
            Call::GetString => "fmi3GetString",
            Call::GetBinary => "fmi3GetBinary",
            Call::SetFloat32 => "fmi3SetFloat32",
            Call::SetFloat64 => "fmi3SetFloat64",
            Call::SetInt8 => "fmi3SetInt8",
            Call::SetUInt8 => "fmi3SetUInt8",
            Call::SetInt16 => "fmi3SetInt16",
            Call::SetUInt16 => "fmi3SetUInt16",
            Call::SetInt32 => "fmi3SetInt32",
            Call::SetUInt32 => "fmi3SetUInt32",
            Call::SetInt64 => "fmi3SetInt64",
            Call::SetUInt64 => "fmi3SetUInt64",
            Call::SetBoolean => "fmi3SetBoolean",
            Call::SetString => "fmi3SetString",
            Call::SetBinary => "fmi3SetBinary",
            Call::GetNumberOfVariableDependencies => "fmi3GetNumberOfVariableDependencies",
            Call::GetVariableDependencies => "fmi3GetVariableDependencies",
            Call::GetFmuState => "fmi3GetFMUState",
            Call::SetFmuState => "fmi3SetFMUState",
            Call::FreeFmuState => "fmi3FreeFMUState",
            Call::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
            Call::SerializeFmuState => "fmi3SerializeFMUState",
            Call::DeserializeFmuState => "fmi3DeserializeFMUState",
            Call::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            Call::GetAdjointDerivative => "fmi3GetAdjointDerivative",
            Call::EnterConfigurationMode => "fmi3EnterConfigurationMode",
            Call::ExitConfigurationMode => "fmi3ExitConfigurationMode",
            Call::UpdateDiscreteStates => "fmi3UpdateDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
            Call::SetTime => "fmi3SetTime",
            Call::SetContinuousStates => "fmi3SetContinuousStates",
            Call::GetContinuousStateDerivatives => "fmi3GetContinuousStateDerivatives",
            Call::GetEventIndicators => "fmi3GetEventIndicators",
            Call::GetContinuousStates => "fmi3GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
            Call::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
            Call::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
            Call::EnterStepMode => "fmi3EnterStepMode",
            Call::GetOutputDerivatives => "fmi3GetOutputDerivatives",
            Call::DoStep => "fmi3DoStep",
        }
    }

    /// The interface the function belongs to.
    pub fn interface(self) -> Interface {
        match self {
            Call::EnterStepMode | Call::GetOutputDerivatives | Call::DoStep => Interface::CoSimulation,
            Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::SetTime
            | Call::SetContinuousStates
            | Call::GetContinuousStateDerivatives
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetNominalsOfContinuousStates
            | Call::GetNumberOfEventIndicators
            | Call::GetNumberOfContinuousStates => Interface::ModelExchange,
            _ => Interface::Both,
        }
    }

    fn mask(self) -> u16 {
        match self {
            Call::SetDebugLogging
            | Call::FreeInstance
            | Call::Reset
            | Call::GetFmuState
            | Call::SetFmuState
            | Call::FreeFmuState
            | Call::SerializedFmuStateSize
            | Call::SerializeFmuState
            | Call::DeserializeFmuState
            | Call::GetNumberOfVariableDependencies
            | Call::GetVariableDependencies => ANY,
            Call::GetNumberOfEventIndicators | Call::GetNumberOfContinuousStates => {
                INSTANTIATED | INITIALIZATION | EVENT | CONTINUOUS_TIME | TERMINATED | ERROR
            }
            Call::EnterInitializationMode => INSTANTIATED,
            Call::ExitInitializationMode => INITIALIZATION,
            Call::EnterEventMode => STEP | CONTINUOUS_TIME,
            Call::Terminate => EVENT | STEP | STEP_FAILED | CONTINUOUS_TIME,
            Call::GetFloat32
            | Call::GetFloat64
            | Call::GetInt8
            | Call::GetUInt8
            | Call::GetInt16
            | Call::GetUInt16
            | Call::GetInt32
            | Call::GetUInt32
            | Call::GetInt64
            | Call::GetUInt64
            | Call::GetBoolean
            | Call::GetString
            | Call::GetBinary => READABLE,
            Call::SetFloat32 | Call::SetFloat64 => WRITABLE_FLOAT,
            Call::SetInt8
            | Call::SetUInt8
            | Call::SetInt16
            | Call::SetUInt16
            | Call::SetInt32
            | Call::SetUInt32
            | Call::SetInt64
            | Call::SetUInt64
            | Call::SetBoolean
            | Call::SetString
            | Call::SetBinary => WRITABLE,
            Call::GetDirectionalDerivative | Call::GetAdjointDerivative => DERIVATIVES,
            Call::EnterConfigurationMode => INSTANTIATED | EVENT | STEP,
            Call::ExitConfigurationMode => CONFIGURATION,
            Call::UpdateDiscreteStates | Call::EnterContinuousTimeMode | Call::EnterStepMode => EVENT,
            Call::CompletedIntegratorStep | Call::SetTime | Call::SetContinuousStates => CONTINUOUS_TIME,
            Call::GetContinuousStateDerivatives
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetNominalsOfContinuousStates => EVALUATIONS,
            Call::GetOutputDerivatives => STEP | STEP_FAILED | TERMINATED | ERROR,
            Call::DoStep => STEP,
        }
    }

    /// True if the FMI 3.0 state machine allows the call in `state`.
    pub fn allowed_in(self, state: ModelState) -> bool {
        self.mask() & bit(state) != 0
    }
}

table_call!(Call);

#[cfg(test)]
mod tests {
    use super::*;
    use ModelState::*;

    /// The standard's "Allowed Function Calls" of each state, transcribed as
    /// one row per function (x = allowed), independently of the masks above.
    /// Columns: Instantiated (2.3.2), Initialization Mode (2.3.3), Event
    /// Mode (2.3.5 and 3.2.2), Step Mode (4.2.1), Continuous-Time Mode
    /// (3.2.1), Terminated (2.3.6); functions of the super state FMU State
    /// Setable (2.3.1) are allowed in all of them.
    const STANDARD: [(&str, &str); 59] = [
        ("fmi3SetDebugLogging", "xxxxxx"),
        ("fmi3FreeInstance", "xxxxxx"),
        ("fmi3EnterInitializationMode", "x....."),
        ("fmi3ExitInitializationMode", ".x...."),
        ("fmi3EnterEventMode", "...xx."),
        ("fmi3Terminate", "..xxx."),
        ("fmi3Reset", "xxxxxx"),
        ("fmi3GetFloat32", "xxxxxx"),
        ("fmi3GetFloat64", "xxxxxx"),
        ("fmi3GetInt8", "xxxxxx"),
        ("fmi3GetUInt8", "xxxxxx"),
        ("fmi3GetInt16", "xxxxxx"),
        ("fmi3GetUInt16", "xxxxxx"),
        ("fmi3GetInt32", "xxxxxx"),
        ("fmi3GetUInt32", "xxxxxx"),
        ("fmi3GetInt64", "xxxxxx"),
        ("fmi3GetUInt64", "xxxxxx"),
        ("fmi3GetBoolean", "xxxxxx"),
        ("fmi3GetString", "xxxxxx"),
        ("fmi3GetBinary", "xxxxxx"),
        ("fmi3SetFloat32", "xxxxx."),
        ("fmi3SetFloat64", "xxxxx."),
        ("fmi3SetInt8", "xxxx.."),
        ("fmi3SetUInt8", "xxxx.."),
        ("fmi3SetInt16", "xxxx.."),
        ("fmi3SetUInt16", "xxxx.."),
        ("fmi3SetInt32", "xxxx.."),
        ("fmi3SetUInt32", "xxxx.."),
        ("fmi3SetInt64", "xxxx.."),
        ("fmi3SetUInt64", "xxxx.."),
        ("fmi3SetBoolean", "xxxx.."),
        ("fmi3SetString", "xxxx.."),
        ("fmi3SetBinary", "xxxx.."),
        ("fmi3GetNumberOfVariableDependencies", "xxxxxx"),
        ("fmi3GetVariableDependencies", "xxxxxx"),
        ("fmi3GetFMUState", "xxxxxx"),
        ("fmi3SetFMUState", "xxxxxx"),
        ("fmi3FreeFMUState", "xxxxxx"),
        ("fmi3SerializedFMUStateSize", "xxxxxx"),
        ("fmi3SerializeFMUState", "xxxxxx"),
        ("fmi3DeserializeFMUState", "xxxxxx"),
        ("fmi3GetDirectionalDerivative", ".xxxxx"),
        ("fmi3GetAdjointDerivative", ".xxxxx"),
        ("fmi3EnterConfigurationMode", "x.xx.."),
        ("fmi3ExitConfigurationMode", "......"),
        ("fmi3UpdateDiscreteStates", "..x..."),
        ("fmi3EnterContinuousTimeMode", "..x..."),
        ("fmi3CompletedIntegratorStep", "....x."),
        ("fmi3SetTime", "....x."),
        ("fmi3SetContinuousStates", "....x."),
        ("fmi3GetContinuousStateDerivatives", ".xx.xx"),
        ("fmi3GetEventIndicators", ".xx.xx"),
        ("fmi3GetContinuousStates", ".xx.xx"),
        ("fmi3GetNominalsOfContinuousStates", ".xx.xx"),
        ("fmi3GetNumberOfEventIndicators", "xxx.xx"),
        ("fmi3GetNumberOfContinuousStates", "xxx.xx"),
        ("fmi3EnterStepMode", "..x..."),
        ("fmi3GetOutputDerivatives", "...x.x"),
        ("fmi3DoStep", "...x.."),
    ];

    /// What a discarded step (Step Mode, the FMU asking to terminate) no longer allows.
    const NOT_AFTER_A_DISCARDED_STEP: [&str; 3] = ["fmi3DoStep", "fmi3EnterEventMode", "fmi3EnterConfigurationMode"];

    #[test]
    fn every_pair_matches_the_standards_allowed_calls() {
        let states = [
            Instantiated,
            InitializationMode,
            EventMode,
            StepMode,
            ContinuousTimeMode,
            Terminated,
        ];
        let mut pairs = 0;
        for (call, (name, row)) in Call::ALL.iter().zip(STANDARD) {
            assert_eq!(call.name(), name);
            let marks: Vec<bool> = row.chars().map(|c| c == 'x').collect();
            for (state, &allowed) in states.iter().zip(&marks) {
                assert_eq!(call.allowed_in(*state), allowed, "{name} in {state:?}");
                pairs += 1;
            }
            // The core's finer states follow the standard's.
            let in_step_mode = marks[3] && !NOT_AFTER_A_DISCARDED_STEP.contains(&name);
            assert_eq!(
                call.allowed_in(StepFailed),
                in_step_mode,
                "{name} after a discarded step"
            );
            assert_eq!(call.allowed_in(Error), marks[5], "{name} after an error (Terminated)");
            // A function of one interface is allowed only in states its instances enter.
            match call.interface() {
                Interface::CoSimulation => assert!(!call.allowed_in(ContinuousTimeMode), "{name}"),
                Interface::ModelExchange => assert!(!call.allowed_in(StepMode), "{name}"),
                Interface::Both => {}
            }
        }
        assert_eq!(pairs, 59 * 6);
    }

    /// FMI 3.0 section 2.3.4, Configuration Mode: leave it, get and set
    /// (the core lets only structural parameters be set), and the calls of
    /// the super state FMU State Setable; nothing that initializes, steps or
    /// terminates.
    #[test]
    fn configuration_mode_allows_its_calls_only() {
        let allowed: Vec<&str> = Call::ALL
            .iter()
            .filter(|c| c.allowed_in(ConfigurationMode))
            .map(|c| c.name())
            .collect();
        for name in [
            "fmi3ExitConfigurationMode",
            "fmi3SetUInt64",
            "fmi3GetFloat64",
            "fmi3FreeInstance",
            "fmi3Reset",
        ] {
            assert!(allowed.contains(&name), "{name}");
        }
        for name in [
            "fmi3EnterConfigurationMode",
            "fmi3EnterInitializationMode",
            "fmi3ExitInitializationMode",
            "fmi3DoStep",
            "fmi3Terminate",
            "fmi3EnterEventMode",
            "fmi3GetDirectionalDerivative",
        ] {
            assert!(!allowed.contains(&name), "{name}");
        }
        assert!(Call::ExitConfigurationMode.allowed_in(ConfigurationMode));
        for state in [Instantiated, InitializationMode, StepMode, Terminated] {
            assert!(!Call::ExitConfigurationMode.allowed_in(state), "{state:?}");
        }
    }
}
