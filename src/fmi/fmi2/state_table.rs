//! The FMI 2.0 state tables, co-simulation (FMI 2.0.4 section 4.2.4) and
//! model exchange (section 3.2.3): which function may be called in which
//! state, in one place. Every entry point asks [`Call::allowed_in`] before
//! doing anything; a call outside its states is answered with a logged
//! "illegal call sequence" and `fmi2Error`.
//!
//! One mask per function serves both interfaces: the states of the two
//! machines are disjoint except `instantiated`, initialization mode,
//! `terminated` and `error`, and in those the two tables agree for every
//! function they share (the tests check this against both transcriptions).
//! A function of one interface only is refused by its entry point when the
//! instance is of the other.
//!
//! The states `stepInProgress` and `stepCanceled` are never entered (steps
//! are synchronous), so functions allowed only there (`fmi2CancelStep`) are
//! never allowed.

use crate::fmi::core::ModelState;

/// A state mask: one bit per [`ModelState`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Mask(u16);

const fn bit(state: ModelState) -> u16 {
    1 << state as u16
}

const INSTANTIATED: u16 = bit(ModelState::Instantiated);
const INITIALIZATION: u16 = bit(ModelState::InitializationMode);
const STEP_COMPLETE: u16 = bit(ModelState::StepMode);
const STEP_FAILED: u16 = bit(ModelState::StepFailed);
const EVENT: u16 = bit(ModelState::EventMode);
const CONTINUOUS_TIME: u16 = bit(ModelState::ContinuousTimeMode);
const TERMINATED: u16 = bit(ModelState::Terminated);
const ERROR: u16 = bit(ModelState::Error);

/// Every state an instance can be in (freeing, resetting, FMU states).
const ANY: u16 =
    INSTANTIATED | INITIALIZATION | STEP_COMPLETE | STEP_FAILED | EVENT | CONTINUOUS_TIME | TERMINATED | ERROR;
/// Where values may be read (in `stepFailed` and `error` for inspection).
const READABLE: u16 = INITIALIZATION | STEP_COMPLETE | STEP_FAILED | EVENT | CONTINUOUS_TIME | TERMINATED | ERROR;
/// Where Reals may be written (which ones: [`crate::fmi::core::Session::settable`]).
const WRITABLE: u16 = INSTANTIATED | INITIALIZATION | STEP_COMPLETE | EVENT | CONTINUOUS_TIME;
/// Where Integers, Booleans and Strings may be written (none is continuous).
const WRITABLE_DISCRETE: u16 = INSTANTIATED | INITIALIZATION | STEP_COMPLETE | EVENT;
/// Where the co-simulation status functions answer.
const STATUS: u16 = STEP_COMPLETE | STEP_FAILED | TERMINATED;
/// Where model-exchange evaluations may be read.
const EVALUATIONS: u16 = INITIALIZATION | EVENT | CONTINUOUS_TIME | TERMINATED | ERROR;

/// The FMI 2.0 functions that take an instance.
#[allow(missing_docs)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
}

/// The interface a function belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// Common to co-simulation and model exchange.
    Both,
    /// Co-simulation only.
    CoSimulation,
    /// Model exchange only.
    ModelExchange,
}

impl Call {
    /// The functions of the co-simulation table, in the standard's order.
    pub const CO_SIMULATION: [Call; 31] = [
        Call::SetDebugLogging,
        Call::FreeInstance,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::FreeFmuState,
        Call::SerializedFmuStateSize,
        Call::SerializeFmuState,
        Call::DeSerializeFmuState,
        Call::GetDirectionalDerivative,
        Call::SetRealInputDerivatives,
        Call::GetRealOutputDerivatives,
        Call::DoStep,
        Call::CancelStep,
        Call::GetStatus,
        Call::GetRealStatus,
        Call::GetIntegerStatus,
        Call::GetBooleanStatus,
        Call::GetStringStatus,
    ];

    /// The functions of the model-exchange table, in the standard's order.
    pub const MODEL_EXCHANGE: [Call; 32] = [
        Call::SetDebugLogging,
        Call::FreeInstance,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::FreeFmuState,
        Call::SerializedFmuStateSize,
        Call::SerializeFmuState,
        Call::DeSerializeFmuState,
        Call::GetDirectionalDerivative,
        Call::EnterEventMode,
        Call::NewDiscreteStates,
        Call::EnterContinuousTimeMode,
        Call::CompletedIntegratorStep,
        Call::SetTime,
        Call::SetContinuousStates,
        Call::GetEventIndicators,
        Call::GetContinuousStates,
        Call::GetDerivatives,
        Call::GetNominalsOfContinuousStates,
    ];

    /// The interface the function belongs to.
    pub fn interface(self) -> Interface {
        match self {
            Call::SetRealInputDerivatives
            | Call::GetRealOutputDerivatives
            | Call::DoStep
            | Call::CancelStep
            | Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => Interface::CoSimulation,
            Call::EnterEventMode
            | Call::NewDiscreteStates
            | Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::SetTime
            | Call::SetContinuousStates
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetDerivatives
            | Call::GetNominalsOfContinuousStates => Interface::ModelExchange,
            _ => Interface::Both,
        }
    }

    /// The C name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFmuState => "fmi2GetFMUstate",
            Call::SetFmuState => "fmi2SetFMUstate",
            Call::FreeFmuState => "fmi2FreeFMUstate",
            Call::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFmuState => "fmi2SerializeFMUstate",
            Call::DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::GetEventIndicators => "fmi2GetEventIndicators",
            Call::GetContinuousStates => "fmi2GetContinuousStates",
            Call::GetDerivatives => "fmi2GetDerivatives",
            Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        }
    }

    fn mask(self) -> Mask {
        Mask(match self {
            Call::SetDebugLogging | Call::FreeInstance | Call::Reset => ANY,
            Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
            Call::ExitInitializationMode => INITIALIZATION,
            Call::Terminate => STEP_COMPLETE | STEP_FAILED | EVENT | CONTINUOUS_TIME,
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => READABLE,
            Call::SetReal => WRITABLE,
            Call::SetInteger | Call::SetBoolean | Call::SetString => WRITABLE_DISCRETE,
            Call::GetFmuState
            | Call::SetFmuState
            | Call::FreeFmuState
            | Call::SerializedFmuStateSize
            | Call::SerializeFmuState
            | Call::DeSerializeFmuState => ANY,
            Call::GetDirectionalDerivative => READABLE,
            Call::SetRealInputDerivatives => INSTANTIATED | INITIALIZATION | STEP_COMPLETE,
            Call::GetRealOutputDerivatives => STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR,
            Call::DoStep => STEP_COMPLETE,
            Call::CancelStep => 0,
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => STATUS,
            Call::EnterEventMode | Call::CompletedIntegratorStep | Call::SetContinuousStates => CONTINUOUS_TIME,
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => EVENT,
            Call::SetTime => EVENT | CONTINUOUS_TIME,
            Call::GetEventIndicators | Call::GetContinuousStates | Call::GetDerivatives => EVALUATIONS,
            Call::GetNominalsOfContinuousStates => INSTANTIATED | EVENT | CONTINUOUS_TIME | TERMINATED | ERROR,
        })
    }

    /// True if the FMI 2.0 state table of the call's interface allows it in `state`.
    pub fn allowed_in(self, state: ModelState) -> bool {
        self.mask().0 & bit(state) != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ModelState::*;

    /// The co-simulation table as the standard prints it (section 4.2.4),
    /// transcribed row by row (x = allowed), independently of the masks
    /// above: columns instantiated, initialization mode, stepComplete,
    /// stepFailed, terminated, error.
    const STANDARD: [(&str, &str); 31] = [
        ("fmi2SetDebugLogging", "xxxxxx"),
        ("fmi2FreeInstance", "xxxxxx"),
        ("fmi2SetupExperiment", "x....."),
        ("fmi2EnterInitializationMode", "x....."),
        ("fmi2ExitInitializationMode", ".x...."),
        ("fmi2Terminate", "..xx.."),
        ("fmi2Reset", "xxxxxx"),
        ("fmi2GetReal", ".xxxxx"),
        ("fmi2GetInteger", ".xxxxx"),
        ("fmi2GetBoolean", ".xxxxx"),
        ("fmi2GetString", ".xxxxx"),
        ("fmi2SetReal", "xxx..."),
        ("fmi2SetInteger", "xxx..."),
        ("fmi2SetBoolean", "xxx..."),
        ("fmi2SetString", "xxx..."),
        ("fmi2GetFMUstate", "xxxxxx"),
        ("fmi2SetFMUstate", "xxxxxx"),
        ("fmi2FreeFMUstate", "xxxxxx"),
        ("fmi2SerializedFMUstateSize", "xxxxxx"),
        ("fmi2SerializeFMUstate", "xxxxxx"),
        ("fmi2DeSerializeFMUstate", "xxxxxx"),
        ("fmi2GetDirectionalDerivative", ".xxxxx"),
        ("fmi2SetRealInputDerivatives", "xxx..."),
        ("fmi2GetRealOutputDerivatives", "..xxxx"),
        ("fmi2DoStep", "..x..."),
        ("fmi2CancelStep", "......"),
        ("fmi2GetStatus", "..xxx."),
        ("fmi2GetRealStatus", "..xxx."),
        ("fmi2GetIntegerStatus", "..xxx."),
        ("fmi2GetBooleanStatus", "..xxx."),
        ("fmi2GetStringStatus", "..xxx."),
    ];

    /// The model-exchange table as the standard prints it (section 3.2.3),
    /// transcribed the same way: columns instantiated, initialization mode,
    /// event mode, continuous-time mode, terminated, error.
    const STANDARD_ME: [(&str, &str); 32] = [
        ("fmi2SetDebugLogging", "xxxxxx"),
        ("fmi2FreeInstance", "xxxxxx"),
        ("fmi2SetupExperiment", "x....."),
        ("fmi2EnterInitializationMode", "x....."),
        ("fmi2ExitInitializationMode", ".x...."),
        ("fmi2Terminate", "..xx.."),
        ("fmi2Reset", "xxxxxx"),
        ("fmi2GetReal", ".xxxxx"),
        ("fmi2GetInteger", ".xxxxx"),
        ("fmi2GetBoolean", ".xxxxx"),
        ("fmi2GetString", ".xxxxx"),
        ("fmi2SetReal", "xxxx.."),
        ("fmi2SetInteger", "xxx..."),
        ("fmi2SetBoolean", "xxx..."),
        ("fmi2SetString", "xxx..."),
        ("fmi2GetFMUstate", "xxxxxx"),
        ("fmi2SetFMUstate", "xxxxxx"),
        ("fmi2FreeFMUstate", "xxxxxx"),
        ("fmi2SerializedFMUstateSize", "xxxxxx"),
        ("fmi2SerializeFMUstate", "xxxxxx"),
        ("fmi2DeSerializeFMUstate", "xxxxxx"),
        ("fmi2GetDirectionalDerivative", ".xxxxx"),
        ("fmi2EnterEventMode", "...x.."),
        ("fmi2NewDiscreteStates", "..x..."),
        ("fmi2EnterContinuousTimeMode", "..x..."),
        ("fmi2CompletedIntegratorStep", "...x.."),
        ("fmi2SetTime", "..xx.."),
        ("fmi2SetContinuousStates", "...x.."),
        ("fmi2GetEventIndicators", ".xxxxx"),
        ("fmi2GetContinuousStates", ".xxxxx"),
        ("fmi2GetDerivatives", ".xxxxx"),
        ("fmi2GetNominalsOfContinuousStates", "x.xxxx"),
    ];

    fn check(calls: &[Call], standard: &[(&str, &str)], states: [ModelState; 6], other: [ModelState; 2]) -> usize {
        let mut pairs = 0;
        for (call, (name, row)) in calls.iter().zip(standard) {
            assert_eq!(call.name(), *name);
            for (state, mark) in states.iter().zip(row.chars()) {
                assert_eq!(call.allowed_in(*state), mark == 'x', "{name} in {state:?}");
                pairs += 1;
            }
            // A function of this interface only is never allowed in the
            // states of the other (which its instances never enter).
            if call.interface() != Interface::Both {
                assert!(!other.iter().any(|s| call.allowed_in(*s)), "{name} in {other:?}");
            }
        }
        pairs
    }

    #[test]
    fn every_pair_matches_the_standards_co_simulation_table() {
        let states = [
            Instantiated,
            InitializationMode,
            StepMode,
            StepFailed,
            Terminated,
            Error,
        ];
        assert_eq!(
            check(&Call::CO_SIMULATION, &STANDARD, states, [EventMode, ContinuousTimeMode]),
            186
        );
        assert!(
            Call::CO_SIMULATION
                .iter()
                .all(|c| c.interface() != Interface::ModelExchange)
        );
    }

    #[test]
    fn every_pair_matches_the_standards_model_exchange_table() {
        let states = [
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ];
        assert_eq!(
            check(&Call::MODEL_EXCHANGE, &STANDARD_ME, states, [StepMode, StepFailed]),
            192
        );
        assert!(
            Call::MODEL_EXCHANGE
                .iter()
                .all(|c| c.interface() != Interface::CoSimulation)
        );
    }
}
