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
pub use crate::fmi::export::Interface;
use crate::fmi::export::state_bits::{
    CONTINUOUS_TIME, ERROR, EVALUATIONS, EVENT, INITIALIZATION, INSTANTIATED, STEP as STEP_COMPLETE, STEP_FAILED,
    TERMINATED, bit,
};
use crate::fmi::export::version::table_call;

/// A state mask: one bit per [`ModelState`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Mask(u16);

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
            // Again in event mode too: a master that set a new time in event
            // mode (or handles an event of another FMU) enters it anew.
            Call::EnterEventMode => EVENT | CONTINUOUS_TIME,
            Call::CompletedIntegratorStep | Call::SetContinuousStates => CONTINUOUS_TIME,
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => EVENT,
            // The table allows it in event mode only for a purely
            // discrete-time FMU (no continuous states); every model-exchange
            // model of this library has continuous states.
            Call::SetTime => CONTINUOUS_TIME,
            Call::GetEventIndicators | Call::GetContinuousStates | Call::GetDerivatives => EVALUATIONS,
            // Since FMI 2.0.3 also in initialization mode (the nominals of the
            // states an integrator will start from).
            Call::GetNominalsOfContinuousStates => INSTANTIATED | EVALUATIONS,
        })
    }

    /// True if the FMI 2.0 state table of the call's interface allows it in `state`.
    pub fn allowed_in(self, state: ModelState) -> bool {
        self.mask().0 & bit(state) != 0
    }
}

table_call!(Call);

#[cfg(test)]
#[allow(clippy::expect_used)]
mod tests {
    use super::*;
    use ModelState::*;

    /// The columns of the standard's co-simulation table (section 4.2.4), in
    /// its order, and the state of this library's machine each stands for.
    /// Four have none: `start, end` (no instance exists yet or any more),
    /// `stepInProgress` (entered only when `fmi2DoStep` returns `fmi2Pending`;
    /// this FMU's steps are synchronous, `canRunAsynchronuously="false"`,
    /// and `fmi2DoStep` returns before the step is over), `stepCanceled`
    /// (entered only by `fmi2CancelStep` from `stepInProgress`) and `fatal`
    /// (entered only after `fmi2Fatal`, which no function of this library
    /// returns: a failure leaves the instance in `error`, from which an FMU
    /// state or a reset recovers it).
    const COLUMNS: [(&str, Option<ModelState>); 10] = [
        ("start, end", None),
        ("instantiated", Some(Instantiated)),
        ("initialization mode", Some(InitializationMode)),
        ("stepComplete", Some(StepMode)),
        ("stepInProgress", None),
        ("stepFailed", Some(StepFailed)),
        ("stepCanceled", None),
        ("terminated", Some(Terminated)),
        ("error", Some(Error)),
        ("fatal", None),
    ];

    /// The co-simulation table in full as the standard prints it (FMI 2.0.4
    /// section 4.2.4), transcribed row by row (x = allowed) in the columns of
    /// [`COLUMNS`], independently of the masks above: all 34 functions,
    /// including the three that take no instance.
    const STANDARD: [(&str, &str); 34] = [
        ("fmi2GetTypesPlatform", "xxxxxxxxx."),
        ("fmi2GetVersion", "xxxxxxxxx."),
        ("fmi2SetDebugLogging", ".xxxxxxxx."),
        ("fmi2Instantiate", "x........."),
        ("fmi2FreeInstance", ".xxx.xxxx."),
        ("fmi2SetupExperiment", ".x........"),
        ("fmi2EnterInitializationMode", ".x........"),
        ("fmi2ExitInitializationMode", "..x......."),
        ("fmi2Terminate", "...x.x...."),
        ("fmi2Reset", ".xxx.xxxx."),
        ("fmi2GetReal", "..xx.xxxx."),
        ("fmi2GetInteger", "..xx.xxxx."),
        ("fmi2GetBoolean", "..xx.xxxx."),
        ("fmi2GetString", "..xx.xxxx."),
        ("fmi2SetReal", ".xxx......"),
        ("fmi2SetInteger", ".xxx......"),
        ("fmi2SetBoolean", ".xxx......"),
        ("fmi2SetString", ".xxx......"),
        ("fmi2GetFMUstate", ".xxx.xxxx."),
        ("fmi2SetFMUstate", ".xxx.xxxx."),
        ("fmi2FreeFMUstate", ".xxx.xxxx."),
        ("fmi2SerializedFMUstateSize", ".xxx.xxxx."),
        ("fmi2SerializeFMUstate", ".xxx.xxxx."),
        ("fmi2DeSerializeFMUstate", ".xxx.xxxx."),
        ("fmi2GetDirectionalDerivative", "..xx.xxxx."),
        ("fmi2SetRealInputDerivatives", ".xxx......"),
        ("fmi2GetRealOutputDerivatives", "...x.xxxx."),
        ("fmi2DoStep", "...x......"),
        ("fmi2CancelStep", "....x....."),
        ("fmi2GetStatus", "...xxx.x.."),
        ("fmi2GetRealStatus", "...xxx.x.."),
        ("fmi2GetIntegerStatus", "...xxx.x.."),
        ("fmi2GetBooleanStatus", "...xxx.x.."),
        ("fmi2GetStringStatus", "...xxx.x.."),
    ];

    /// Every state of this library's machine.
    const EVERY_STATE: [ModelState; 8] = [
        Instantiated,
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        StepMode,
        StepFailed,
        Terminated,
        Error,
    ];

    /// The functions that take no instance: callable whatever state any
    /// instance is in (`fmi2GetTypesPlatform`, `fmi2GetVersion`), or only
    /// where no instance exists yet, because they create one
    /// (`fmi2Instantiate`, whose new instance starts in `instantiated`).
    const WITHOUT_INSTANCE: [&str; 3] = ["fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2Instantiate"];

    /// The model-exchange table as the standard prints it (FMI 2.0.4
    /// section 3.2.3), transcribed the same way: columns instantiated,
    /// initialization mode, event mode, continuous-time mode, terminated,
    /// error (`start, end` and `fatal` as for co-simulation). A cell with a
    /// footnote is `x` when the footnote's condition can hold for this
    /// library's FMUs (which variables may be set is
    /// [`crate::fmi::core::Session::settable`]'s; `fmi2SetTime` in event
    /// mode is for purely discrete-time FMUs only, see the row).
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
        ("fmi2EnterEventMode", "..xx.."),
        ("fmi2NewDiscreteStates", "..x..."),
        ("fmi2EnterContinuousTimeMode", "..x..."),
        ("fmi2CompletedIntegratorStep", "...x.."),
        // Event mode: "only for a purely discrete-time FMU" (footnote), which
        // no model-exchange model of this library is.
        ("fmi2SetTime", "...x.."),
        ("fmi2SetContinuousStates", "...x.."),
        ("fmi2GetEventIndicators", ".xxxxx"),
        ("fmi2GetContinuousStates", ".xxxxx"),
        ("fmi2GetDerivatives", ".xxxxx"),
        // Initialization Mode since FMI 2.0.3.
        ("fmi2GetNominalsOfContinuousStates", "xxxxxx"),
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

    /// Every one of the 340 (function, state) pairs of the standard's
    /// co-simulation table: the 186 of the 31 instance functions in the six
    /// states the machine has are its masks' answers; the 31 in `start, end`
    /// are refusals (no instance); the 30 of the functions without an
    /// instance follow from what they are; the 93 of the instance functions
    /// and the 9 of the others in `stepInProgress`, `stepCanceled` and `fatal`
    /// are states an instance of this library never enters (see
    /// [`COLUMNS`]), and a function the standard allows only there has no
    /// state at all here.
    #[test]
    fn every_pair_matches_the_standards_co_simulation_table() {
        let (mut masked, mut no_instance, mut without_instance, mut never_entered) = (0, 0, 0, 0);
        let mut instance_functions = Call::CO_SIMULATION.iter();
        for (name, row) in STANDARD {
            assert_eq!(row.len(), COLUMNS.len(), "{name}");
            let marks: Vec<bool> = row.chars().map(|c| c == 'x').collect();
            if WITHOUT_INSTANCE.contains(&name) {
                // Neither needs nor finds an instance: fmi2GetTypesPlatform and
                // fmi2GetVersion answer in every state an instance can be in
                // and with none; fmi2Instantiate only starts a new one.
                let answers_everywhere = name != "fmi2Instantiate";
                for ((column, state), allowed) in COLUMNS.iter().zip(&marks) {
                    if column == &"start, end" || state.is_some() {
                        let expected = answers_everywhere || column == &"start, end";
                        assert_eq!(*allowed, expected, "{name} in {column}");
                        without_instance += 1;
                    } else {
                        never_entered += 1;
                    }
                }
                continue;
            }
            let call = instance_functions.next().expect("31 instance functions");
            assert_eq!(call.name(), name, "the standard's order");
            for ((column, state), allowed) in COLUMNS.iter().zip(&marks) {
                match state {
                    Some(state) => {
                        assert_eq!(call.allowed_in(*state), *allowed, "{name} in {column}");
                        masked += 1;
                    }
                    None if *column == "start, end" => {
                        assert!(!allowed, "{name} needs an instance");
                        no_instance += 1;
                    }
                    None => never_entered += 1,
                }
            }
            // Allowed only in states never entered (fmi2CancelStep): allowed nowhere.
            let in_entered_states = COLUMNS.iter().zip(&marks).any(|((_, s), x)| *x && s.is_some());
            if !in_entered_states {
                assert!(
                    EVERY_STATE.iter().all(|s| !call.allowed_in(*s)),
                    "{name} is allowed only in states this FMU never enters"
                );
            }
            // A co-simulation function is never allowed in the model-exchange states.
            if call.interface() != Interface::Both {
                assert!(
                    !call.allowed_in(EventMode) && !call.allowed_in(ContinuousTimeMode),
                    "{name}"
                );
            }
        }
        assert!(
            instance_functions.next().is_none(),
            "every instance function has its row"
        );
        assert_eq!(
            (masked, no_instance, without_instance, never_entered),
            (31 * 6, 31, 3 * 7, 34 * 3)
        );
        assert_eq!(masked + no_instance + without_instance + never_entered, 340);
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
