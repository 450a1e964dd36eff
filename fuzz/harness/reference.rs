//! The reference model of the FMI 2.0 co-simulation state machine, written
//! from the standard (FMI 2.0.4, section 4.2.4, "State Machine of Calling
//! Sequence from Master to Slave"), independently of the library's
//! `state_table.rs`: the states, which function may be called in which state,
//! and what a call does to the state.
//!
//! The states `stepInProgress` and `stepCanceled` exist only for an FMU that
//! runs steps asynchronously (`canRunAsynchronuously = true`); these FMUs
//! declare `false`, so `fmi2DoStep` never returns `fmi2Pending` and the two
//! states are never entered: functions allowed only there (`fmi2CancelStep`)
//! are never allowed.

use super::models::{ModelInfo, VarInfo, VarType};
use hexa_airship::fmi::core::{Causality, Variability};

/// A state of the FMI 2.0 co-simulation state machine (between
/// `fmi2Instantiate` and `fmi2FreeInstance`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// `instantiated`.
    Instantiated,
    /// `initializationMode`.
    InitializationMode,
    /// `stepComplete`.
    StepComplete,
    /// `stepFailed` (the last `fmi2DoStep` returned `fmi2Discard`).
    StepFailed,
    /// `terminated`.
    Terminated,
    /// `error` (a call returned `fmi2Error`).
    Error,
}

impl State {
    /// Every state, in the column order of [`TABLE`].
    pub const ALL: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];
}

/// The FMI 2.0 functions that take an instance.
#[allow(missing_docs)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Function {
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
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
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
}

/// The table of the standard, row by row: a function, then one mark per state
/// in [`State::ALL`] order (instantiated, initializationMode, stepComplete,
/// stepFailed, terminated, error), `x` where the function may be called.
/// Footnotes of the standard that restrict *which variables* may be set are
/// in [`settable`]; footnotes (7)/(8) (values read in error/stepFailed are for
/// debugging only) do not restrict the call.
pub const TABLE: [(Function, &str); 31] = [
    (Function::SetDebugLogging, "xxxxxx"),
    (Function::FreeInstance, "xxxxxx"),
    (Function::SetupExperiment, "x....."),
    (Function::EnterInitializationMode, "x....."),
    (Function::ExitInitializationMode, ".x...."),
    (Function::Terminate, "..xx.."),
    (Function::Reset, "xxxxxx"),
    (Function::GetReal, ".xxxxx"),
    (Function::GetInteger, ".xxxxx"),
    (Function::GetBoolean, ".xxxxx"),
    (Function::GetString, ".xxxxx"),
    (Function::SetReal, "xxx..."),
    (Function::SetInteger, "xxx..."),
    (Function::SetBoolean, "xxx..."),
    (Function::SetString, "xxx..."),
    (Function::GetFMUstate, "xxxxxx"),
    (Function::SetFMUstate, "xxxxxx"),
    (Function::FreeFMUstate, "xxxxxx"),
    (Function::SerializedFMUstateSize, "xxxxxx"),
    (Function::SerializeFMUstate, "xxxxxx"),
    (Function::DeSerializeFMUstate, "xxxxxx"),
    (Function::GetDirectionalDerivative, ".xxxxx"),
    (Function::SetRealInputDerivatives, "xxx..."),
    (Function::GetRealOutputDerivatives, "..xxxx"),
    (Function::DoStep, "..x..."),
    // Allowed only in stepInProgress, which is never entered.
    (Function::CancelStep, "......"),
    // stepInProgress too, never entered.
    (Function::GetStatus, "..xxx."),
    (Function::GetRealStatus, "..xxx."),
    (Function::GetIntegerStatus, "..xxx."),
    (Function::GetBooleanStatus, "..xxx."),
    (Function::GetStringStatus, "..xxx."),
];

impl Function {
    /// Every function, in [`TABLE`] order.
    pub fn all() -> impl Iterator<Item = Function> {
        TABLE.iter().map(|(f, _)| *f)
    }

    /// The C name.
    pub fn name(self) -> String {
        format!("fmi2{self:?}")
    }
}

/// True if the standard's table allows `function` in `state`.
pub fn allowed(function: Function, state: State) -> bool {
    let row = TABLE
        .iter()
        .find(|(f, _)| *f == function)
        .map(|(_, marks)| marks.as_bytes())
        .unwrap_or(b"......");
    let column = State::ALL.iter().position(|s| *s == state).unwrap_or(0);
    row[column] == b'x'
}

/// False for the optional functions these FMUs declare they do not provide
/// (modelDescription: `providesDirectionalDerivative="false"`,
/// `canInterpolateInputs="false"`, `maxOutputDerivativeOrder="0"`): an allowed
/// call to them is refused with a message saying so.
pub fn provided(function: Function) -> bool {
    !matches!(
        function,
        Function::GetDirectionalDerivative | Function::SetRealInputDerivatives | Function::GetRealOutputDerivatives
    )
}

/// The state after an allowed call of `function` that returned `status`
/// (0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal), from `state`; `restored`
/// is the state an `fmi2SetFMUstate` brings back.
pub fn next_state(function: Function, state: State, status: i32, restored: Option<State>) -> State {
    if status >= 3 {
        return State::Error;
    }
    match function {
        Function::EnterInitializationMode => State::InitializationMode,
        Function::ExitInitializationMode => State::StepComplete,
        Function::Terminate => State::Terminated,
        Function::Reset => State::Instantiated,
        Function::DoStep if status == 2 => State::StepFailed,
        Function::DoStep => State::StepComplete,
        Function::SetFMUstate => restored.unwrap_or(state),
        _ => state,
    }
}

/// Whether a master may set `var` in `state` (FMI 2.0.4 section 4.2.4,
/// footnotes of the `fmi2SetXXX` row): `Some(true)` yes, `Some(false)` no,
/// `None` where the standard does not forbid it but does not ask for it
/// either (an input in `instantiated`: footnote 1 names variables with
/// `initial = exact` or `approx`, which an input has not; this FMU accepts the
/// value as the input's start).
pub fn settable(var: &VarInfo, state: State) -> Option<bool> {
    let input = var.causality == Causality::Input;
    let parameter = var.causality == Causality::Parameter;
    match state {
        State::Instantiated if input => None,
        // Parameters have initial = exact (no variable here is a constant).
        State::Instantiated | State::InitializationMode => Some(parameter || input),
        State::StepComplete => Some(input || (parameter && var.variability == Variability::Tunable)),
        _ => Some(false),
    }
}

/// True if `x` is a value inside `var`'s declared range.
pub fn in_range(var: &VarInfo, x: f64) -> bool {
    x.is_finite() && var.min.is_none_or(|m| x >= m) && var.max.is_none_or(|m| x <= m)
}

/// True if setting `var` to `x` keeps an instance on ground where every
/// later call with valid arguments must succeed: its start value, or a value
/// in a band around it that any vehicle of this class flies with (the
/// ambient of the paper's study, moderate disturbances, rotor commands below
/// `omega_max`, controller inputs of a vehicle near its mission).
pub fn benign_real(var: &VarInfo, x: f64) -> bool {
    if var.start.is_some_and(|s| s.to_bits() == x.to_bits()) {
        return true;
    }
    let band = |lo: f64, hi: f64| (lo..=hi).contains(&x);
    let base = var.name.split('[').next().unwrap_or("");
    match base {
        "T_amb" => band(273.15, 313.15),
        "p_amb" => band(80_000.0, 105_000.0),
        "F_dist" | "T_dist" => band(-20.0, 20.0),
        "omega_cmd" if var.causality == Causality::Input => band(0.0, 900.0),
        "r" | "r_ext" if var.causality == Causality::Input => band(-50.0, 50.0),
        "v" | "Omega" if var.causality == Causality::Input => band(-2.0, 2.0),
        "psi_ext" => band(-3.0, 3.0),
        _ => false,
    }
}

/// What the reference expects of a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expect {
    /// Not allowed in the current state: `fmi2Error`, "illegal call sequence".
    NotAllowed,
    /// Allowed but not provided by these FMUs: `fmi2Error`, "not provided".
    NotProvided,
    /// Allowed with bad arguments: `fmi2Error` with a message.
    Invalid,
    /// Allowed with valid arguments on an instance whose values keep it
    /// flyable: anything but `fmi2Error` (and `fmi2Discard` only where the
    /// standard lets the function return it).
    Valid,
    /// Allowed with arguments whose outcome depends on the model (extreme but
    /// declared values, rounding of times): any status, with the usual
    /// invariants (an error is logged, outputs after OK are finite).
    Unknown,
}

impl Expect {
    /// The worse of two expectations for a call with several arguments: one
    /// bad argument makes the call bad, one of unknown outcome makes it unknown.
    pub fn and(self, other: Expect) -> Expect {
        use Expect::*;
        match (self, other) {
            (Invalid, _) | (_, Invalid) => Invalid,
            (Unknown, _) | (_, Unknown) => Unknown,
            _ => Valid,
        }
    }
}

/// True if the standard lets `function` return `fmi2Discard` (FMI 2.0.4
/// section 2.1.3: the setters, `fmi2DoStep` and the status functions).
pub fn may_discard(function: Function) -> bool {
    matches!(
        function,
        Function::SetReal
            | Function::SetInteger
            | Function::SetBoolean
            | Function::SetString
            | Function::DoStep
            | Function::GetStatus
            | Function::GetRealStatus
            | Function::GetIntegerStatus
            | Function::GetBooleanStatus
            | Function::GetStringStatus
    )
}

/// The expectation for setting the values `xs` (Reals) of `vrs` in `state`;
/// `tainting` is set if a successful call leaves values outside the benign set.
pub fn expect_set_real(model: &ModelInfo, state: State, vrs: &[u32], xs: &[f64], tainting: &mut bool) -> Expect {
    let mut expect = Expect::Valid;
    for (&vr, &x) in vrs.iter().zip(xs) {
        let Some(var) = model.var(vr).filter(|v| v.kind == VarType::Real) else {
            return Expect::Invalid;
        };
        match settable(var, state) {
            Some(false) => return Expect::Invalid,
            None => expect = expect.and(Expect::Unknown),
            Some(true) => {}
        }
        if !in_range(var, x) {
            return Expect::Invalid;
        }
        if !benign_real(var, x) {
            *tainting = true;
            // A tunable parameter between steps is applied at once, and the
            // model may refuse the batch (e.g. a vehicle that cannot hover).
            if state == State::StepComplete && var.causality == Causality::Parameter {
                expect = expect.and(Expect::Unknown);
            }
        }
    }
    expect
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_has_one_row_per_function_and_six_columns() {
        assert_eq!(TABLE.len(), 31);
        assert!(TABLE.iter().all(|(_, marks)| marks.len() == 6));
        assert!(allowed(Function::DoStep, State::StepComplete));
        assert!(!allowed(Function::DoStep, State::StepFailed));
        assert!(!allowed(Function::CancelStep, State::StepComplete));
    }
}
