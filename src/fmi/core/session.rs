//! One running instance of a model, whatever the FMI version: its state in
//! the FMI state machine, its clock, the values a master gets and sets
//! through the variable table, the checks on them, and its FMU state.
//!
//! Which *calls* are allowed in which state is the FMI binding's table (each
//! version has its own); which *variables* may be set in which state is the
//! same rule in FMI 2.0 and 3.0 and lives here ([`Session::settable`]).
//!
//! Validation is split so that the order of a master's set calls never
//! matters: a value is checked alone when it is set (type, finite, declared
//! range); the rules between values (`b < a`, `F_min < F_max`, ...) are
//! checked when initialization mode is entered or left, and per batch for
//! tunable parameters set between steps.

use super::fmu_state;
use super::logging::{Category, Logger};
use super::model::{CoSimulation, Model, StepError};
use super::status::{Outcome, Status};
use super::table::{Causality, Kind, Variability, Variable, VariableTable};
use hexa_airship_model::numerics::{is_close, short};
use std::sync::Arc;

/// The states of the FMI state machines (the union of FMI 2.0's and 3.0's;
/// each binding maps its own names onto these).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ModelState {
    /// After instantiation or reset.
    Instantiated,
    /// FMI 3.0 Configuration Mode: structural parameters may be set.
    ConfigurationMode,
    /// Between entering and leaving initialization mode.
    InitializationMode,
    /// Model exchange: event mode.
    EventMode,
    /// Model exchange: continuous-time mode.
    ContinuousTimeMode,
    /// Co-simulation: ready for a step (FMI 2.0 `stepComplete`, 3.0 Step Mode).
    StepMode,
    /// Co-simulation: the last step was discarded (FMI 2.0 `stepFailed`).
    StepFailed,
    /// After terminate.
    Terminated,
    /// After an error: values may be read, the FMU state restored, or the
    /// instance reset or freed.
    Error,
}

impl ModelState {
    /// How the state reads in a message.
    pub fn name(self) -> &'static str {
        match self {
            ModelState::Instantiated => "instantiated",
            ModelState::ConfigurationMode => "configuration mode",
            ModelState::InitializationMode => "initialization mode",
            ModelState::EventMode => "event mode",
            ModelState::ContinuousTimeMode => "continuous-time mode",
            ModelState::StepMode => "step mode",
            ModelState::StepFailed => "step failed",
            ModelState::Terminated => "terminated",
            ModelState::Error => "error",
        }
    }
}

/// The saved FMU state of a model.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct Snapshot<M> {
    model: M,
    state: ModelState,
    time_s: f64,
    elapsed_s: f64,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    parameters_changed: bool,
    stepped: bool,
}

/// Why a Real value given to `set_real` is refused, in the order checked.
#[derive(Debug, Clone, Copy)]
enum RealRefusal {
    /// Unknown value reference, or not a Real (told apart by the message).
    NotReal,
    /// Not settable in the current state.
    NotSettable,
    /// NaN or infinite.
    NotFinite,
    /// Outside the declared range.
    OutOfRange,
}

impl<M> Snapshot<M> {
    /// The machine state the saved state restores.
    pub fn state(&self) -> ModelState {
        self.state
    }
}

/// A running instance of model `M`.
pub struct Session<M: Model> {
    table: Arc<VariableTable<M>>,
    logger: Logger,
    state: ModelState,
    model: M,
    time_s: f64,
    /// The model's clock: the time since `start_time_s`, s, summed from the
    /// communication steps, so that a run is the same whatever its start
    /// time (`start_time_s + elapsed_s` rounds to `time_s`; at 1e9 s one
    /// ulp of the absolute time is 1.2e-7 s, a tenth of a per mille of a
    /// 1 ms controller sample).
    elapsed_s: f64,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    /// A parameter was set since the model was last initialized.
    parameters_changed: bool,
    /// A step was taken since initialization.
    stepped: bool,
}

/// The format name of a model's serialized FMU states: a state of another
/// model or another version of this one is refused.
fn state_format<M: Model>() -> String {
    format!("{} {}", M::IDENTIFIER, env!("CARGO_PKG_VERSION"))
}

impl<M: Model> Session<M> {
    /// A new instance at the model's start values.
    pub fn new(table: Arc<VariableTable<M>>, logger: Logger) -> Result<Self, (Logger, String)> {
        let model = match M::new() {
            Ok(m) => m,
            Err(message) => return Err((logger, message)),
        };
        Ok(Self {
            table,
            logger,
            state: ModelState::Instantiated,
            model,
            time_s: 0.0,
            elapsed_s: 0.0,
            start_time_s: 0.0,
            stop_time_s: None,
            parameters_changed: false,
            stepped: false,
        })
    }

    /// The state in the FMI state machine.
    pub fn state(&self) -> ModelState {
        self.state
    }
    /// The variable table.
    pub fn table(&self) -> &VariableTable<M> {
        &self.table
    }
    /// The model (for tests and tools).
    pub fn model(&self) -> &M {
        &self.model
    }
    /// The logger.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }
    /// The current time, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    // Model exchange (core::exchange) drives the session through these.

    /// The table, shared (to read it while the model is written).
    pub(super) fn shared_table(&self) -> Arc<VariableTable<M>> {
        Arc::clone(&self.table)
    }
    /// The model, to set its continuous states or time.
    pub(super) fn model_mut(&mut self) -> &mut M {
        &mut self.model
    }
    /// Moves to `state` (the model-exchange modes).
    pub(super) fn enter_state(&mut self, state: ModelState) {
        self.state = state;
    }
    /// The start time of the run, s (`SetupExperiment` / `EnterInitializationMode`).
    pub(super) fn start_time_s(&self) -> f64 {
        self.start_time_s
    }
    /// Sets the clock, s.
    pub(super) fn set_time_s(&mut self, time_s: f64) {
        self.time_s = time_s;
        self.elapsed_s = time_s - self.start_time_s;
    }
    /// Brings the model up to date before it is evaluated (re-initializes
    /// after parameter changes in initialization mode); see `refresh`.
    pub(super) fn bring_up_to_date(&mut self, function: &str) -> Result<Status, Status> {
        self.refresh(function)
    }

    /// Logs `message` as an error and enters the error state.
    pub fn fail(&mut self, message: &str) -> Status {
        self.logger.log(Status::Error, Category::Error, message);
        self.state = ModelState::Error;
        Status::Error
    }

    fn warn(&self, message: &str) -> Status {
        self.logger.log(Status::Warning, Category::Warning, message);
        Status::Warning
    }

    /// `SetDebugLogging`.
    pub fn set_debug_logging(&mut self, function: &str, on: bool, categories: &[String]) -> Status {
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(message) => self.fail(&format!("{function}: {message}")),
        }
    }

    /// Start and (optional) stop time of the run, s.
    pub fn setup_experiment(&mut self, function: &str, start_time_s: f64, stop_time_s: Option<f64>) -> Status {
        if !start_time_s.is_finite() || stop_time_s.is_some_and(|t| !t.is_finite() || t < start_time_s) {
            return self.fail(&format!(
                "{function}: bad times: start {} s, stop {} s (finite, stop >= start)",
                short(start_time_s),
                stop_time_s.map_or_else(|| "none".to_owned(), short)
            ));
        }
        self.start_time_s = start_time_s;
        self.stop_time_s = stop_time_s;
        self.time_s = start_time_s;
        self.elapsed_s = 0.0;
        Status::Ok
    }

    fn initialize(&mut self, function: &str) -> Result<(), Status> {
        match self.model.initialize(self.start_time_s) {
            Ok(()) => {
                self.parameters_changed = false;
                Ok(())
            }
            Err(message) => Err(self.fail(&format!("{function}: {message}"))),
        }
    }

    /// Enters initialization mode: the parameters set so far are checked
    /// together and the initial state is computed.
    pub fn enter_initialization_mode(&mut self, function: &str) -> Status {
        if let Err(status) = self.initialize(function) {
            return status;
        }
        self.time_s = self.start_time_s;
        self.elapsed_s = 0.0;
        self.stepped = false;
        self.state = ModelState::InitializationMode;
        Status::Ok
    }

    /// Leaves initialization mode for `next` (step mode for co-simulation,
    /// event mode for model exchange), re-initializing if parameters changed.
    /// Outputs are brought up to date when they are read, not here: the
    /// inputs of a coupled FMU are often not connected yet at this point.
    pub fn exit_initialization_mode(&mut self, function: &str, next: ModelState) -> Status {
        if self.parameters_changed
            && let Err(status) = self.initialize(function)
        {
            return status;
        }
        self.state = next;
        match self.model.initialization_warning() {
            Some(message) => self.warn(&format!("{function}: {message}")),
            None => Status::Ok,
        }
    }

    /// Terminate.
    pub fn terminate(&mut self) -> Status {
        self.state = ModelState::Terminated;
        Status::Ok
    }

    /// Reset: the instance as freshly instantiated.
    pub fn reset(&mut self, function: &str) -> Status {
        match M::new() {
            Ok(model) => {
                self.model = model;
                self.state = ModelState::Instantiated;
                self.time_s = 0.0;
                self.elapsed_s = 0.0;
                self.start_time_s = 0.0;
                self.stop_time_s = None;
                self.parameters_changed = false;
                self.stepped = false;
                Status::Ok
            }
            Err(message) => self.fail(&format!("{function}: {message}")),
        }
    }

    /// Brings outputs up to date: re-initializes after parameter changes in
    /// initialization mode, then lets the model refresh what depends on inputs.
    fn refresh(&mut self, function: &str) -> Result<Status, Status> {
        match self.state {
            ModelState::InitializationMode => {
                if self.parameters_changed {
                    self.initialize(function)?;
                }
            }
            ModelState::StepMode | ModelState::EventMode | ModelState::ContinuousTimeMode => {}
            _ => return Ok(Status::Ok),
        }
        match self.model.refresh_outputs() {
            Ok(Outcome::Ok) => Ok(Status::Ok),
            // Before the first step the inputs of a coupled FMU are often not
            // connected yet (a container reads the outputs before it has set
            // them, some masters start every connection at 0): a warning about
            // the inputs waits until the model has been stepped.
            Ok(Outcome::Warning(_)) if !self.stepped => Ok(Status::Ok),
            Ok(Outcome::Warning(message)) => Ok(self.warn(&format!("{function}: {message}"))),
            Err(message) => Err(self.fail(&format!("{function}: {message}"))),
        }
    }

    /// True if the FMI rules let a master set `variable` in the current state
    /// (FMI 2.0 section 4.2.4 and FMI 3.0 section 4.2.5, the same rule): parameters
    /// (`initial = exact`) and inputs before step mode; inputs and tunable
    /// parameters in step or event mode; continuous inputs in continuous-time mode.
    pub fn settable(&self, variable: &Variable<M>) -> bool {
        let input = variable.causality == Causality::Input;
        let parameter = variable.causality == Causality::Parameter;
        if variable.causality == Causality::StructuralParameter {
            // FMI 3.0 section 2.3.4: fixed structural parameters in Configuration Mode only.
            return self.state == ModelState::ConfigurationMode;
        }
        match self.state {
            ModelState::Instantiated | ModelState::InitializationMode => input || parameter,
            ModelState::StepMode | ModelState::EventMode => {
                input || (parameter && variable.variability == Variability::Tunable)
            }
            ModelState::ContinuousTimeMode => input && variable.variability == Variability::Continuous,
            _ => false,
        }
    }

    fn unknown(&mut self, function: &str, vr: u32) -> Status {
        self.fail(&format!("{function}: unknown value reference {vr}"))
    }

    fn wrong_type(&mut self, function: &str, vr: u32, expected: &str) -> Status {
        let (name, actual) = match self.table.scalar(vr) {
            Some((s, v)) => (v.element_name(s.element), v.kind.type_name()),
            None => (String::new(), "?"),
        };
        self.fail(&format!(
            "{function}: {name} (value reference {vr}) is a {actual}, not a {expected}"
        ))
    }

    /// Reads Reals. Values of an instance in the error state are for
    /// inspection only. Per value: one table lookup and the accessor's copy
    /// (the table and the model are borrowed apart, so no reference count is
    /// touched and nothing is formatted unless a value is refused).
    pub fn get_real(&mut self, function: &str, vrs: &[u32], values: &mut [f64]) -> Status {
        let status = match self.refresh(function) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let (table, model) = (&*self.table, &self.model);
        let mut refused = None;
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            match table.scalar(vr) {
                Some((
                    scalar,
                    Variable {
                        kind: Kind::Real { get, .. },
                        ..
                    },
                )) => *out = get(model, scalar.element),
                found => {
                    refused = Some((vr, found.is_some()));
                    break;
                }
            }
        }
        match refused {
            Some((vr, true)) => return self.wrong_type(function, vr, "Real"),
            Some((vr, false)) => return self.unknown(function, vr),
            None => {}
        }
        // The last line of defence: never a NaN or an infinity behind a
        // success (the models keep their state finite; this would be a bug).
        if let Some(i) = values.iter().position(|x| !x.is_finite()) {
            let name = self.table.scalar_name(vrs[i]).unwrap_or_default();
            return self.fail(&format!(
                "{function}: {name} = {} is not finite (please report this as a bug)",
                values[i]
            ));
        }
        status
    }

    /// Fails with why `variable` cannot be set in the current state.
    fn not_settable(&mut self, function: &str, vr: u32) -> Status {
        let table = Arc::clone(&self.table);
        let Some((scalar, variable)) = table.scalar(vr) else {
            return self.unknown(function, vr);
        };
        let state = self.state;
        self.fail(&format!(
            "{function}: {} is a {} {} and cannot be set in {}",
            variable.element_name(scalar.element),
            variable.variability.as_str(),
            variable.causality.as_str(),
            state.name()
        ))
    }

    /// Checks that `vr` exists, is of the expected kind and may be set now.
    fn check_settable(&mut self, function: &str, vr: u32, expected: &str) -> Result<bool, Status> {
        let table = Arc::clone(&self.table);
        let Some((_, variable)) = table.scalar(vr) else {
            return Err(self.unknown(function, vr));
        };
        if variable.kind.type_name() != expected {
            return Err(self.wrong_type(function, vr, expected));
        }
        if !self.settable(variable) {
            return Err(self.not_settable(function, vr));
        }
        Ok(variable.causality == Causality::Parameter)
    }

    /// Why a Real value is refused (the message is formatted only then).
    fn refuse_real(&mut self, function: &str, vr: u32, x: f64, why: RealRefusal) -> Status {
        let table = Arc::clone(&self.table);
        let Some((scalar, variable)) = table.scalar(vr) else {
            return self.unknown(function, vr);
        };
        let name = variable.element_name(scalar.element);
        match (why, &variable.kind) {
            (RealRefusal::NotReal, _) => self.wrong_type(function, vr, "Real"),
            (RealRefusal::NotSettable, _) => self.not_settable(function, vr),
            (RealRefusal::NotFinite, _) => self.fail(&format!("{function}: {name} = {x} rejected: must be finite")),
            (RealRefusal::OutOfRange, Kind::Real { attrs, .. }) => self.fail(&format!(
                "{function}: {name} = {} rejected: outside its declared range [{}, {}] {}",
                short(x),
                short(attrs.min.unwrap_or(f64::NEG_INFINITY)),
                short(attrs.max.unwrap_or(f64::INFINITY)),
                attrs.unit
            )),
            (RealRefusal::OutOfRange, _) => self.wrong_type(function, vr, "Real"),
        }
    }

    /// Writes Reals: every value is checked first (so that a rejected one
    /// leaves nothing written), then all are written. A batch with tunable
    /// parameters set between steps is applied and checked as a whole.
    /// Per value on the OK path: one table lookup for the checks and one for
    /// the accessor's copy; no allocation, no formatting.
    pub fn set_real(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> Status {
        let mut parameters = false;
        let mut refused = None;
        let table = &*self.table;
        for (&vr, &x) in vrs.iter().zip(values) {
            let why = match table.scalar(vr) {
                None => RealRefusal::NotReal,
                Some((_, variable)) => match &variable.kind {
                    Kind::Real { .. } if !self.settable(variable) => RealRefusal::NotSettable,
                    Kind::Real { .. } if !x.is_finite() => RealRefusal::NotFinite,
                    Kind::Real { attrs, .. } if !attrs.contains(x) => RealRefusal::OutOfRange,
                    Kind::Real { .. } => {
                        parameters |= variable.causality == Causality::Parameter;
                        continue;
                    }
                    _ => RealRefusal::NotReal,
                },
            };
            refused = Some((vr, x, why));
            break;
        }
        if let Some((vr, x, why)) = refused {
            return self.refuse_real(function, vr, x, why);
        }
        let write = |table: &VariableTable<M>, model: &mut M| {
            for (&vr, &x) in vrs.iter().zip(values) {
                if let Some((
                    scalar,
                    Variable {
                        kind: Kind::Real { set: Some(set), .. },
                        ..
                    },
                )) = table.scalar(vr)
                {
                    set(model, scalar.element, x);
                }
            }
        };
        if !parameters {
            // Inputs only: nothing to mark or to undo.
            write(&self.table, &mut self.model);
            return Status::Ok;
        }
        let table = Arc::clone(&self.table);
        self.write_batch(function, parameters, |model| {
            write(&table, model);
            Ok(())
        })
    }

    /// Runs `write` (which cannot fail for Reals and Booleans, and may for
    /// Strings). Parameters set before step mode are only marked for the next
    /// initialization; tunable ones set between steps are applied at once,
    /// and the whole batch is undone if the model rejects them.
    pub(super) fn write_batch(
        &mut self,
        function: &str,
        parameters: bool,
        write: impl FnOnce(&mut M) -> Result<(), String>,
    ) -> Status {
        let stepping = matches!(self.state, ModelState::StepMode | ModelState::EventMode);
        let before = (parameters && stepping).then(|| self.model.clone());
        if let Err(message) = write(&mut self.model) {
            if let Some(model) = before {
                self.model = model;
            }
            return self.fail(&format!("{function}: {message}"));
        }
        if parameters {
            if let Some(model) = before {
                if let Err(message) = self.model.apply_tunables() {
                    self.model = model;
                    return self.fail(&format!("{function}: rejected: {message}"));
                }
            } else {
                self.parameters_changed = true;
            }
        }
        Status::Ok
    }

    /// Reads Booleans.
    pub fn get_boolean(&mut self, function: &str, vrs: &[u32], values: &mut [bool]) -> Status {
        let table = Arc::clone(&self.table);
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            match table.scalar(vr) {
                Some((
                    scalar,
                    Variable {
                        kind: Kind::Boolean { get, .. },
                        ..
                    },
                )) => *out = get(&self.model, scalar.element),
                Some(_) => return self.wrong_type(function, vr, "Boolean"),
                None => return self.unknown(function, vr),
            }
        }
        Status::Ok
    }

    /// Writes Booleans (checked first, then written).
    pub fn set_boolean(&mut self, function: &str, vrs: &[u32], values: &[bool]) -> Status {
        let mut parameters = false;
        for &vr in vrs {
            match self.check_settable(function, vr, "Boolean") {
                Ok(p) => parameters |= p,
                Err(status) => return status,
            }
        }
        let table = Arc::clone(&self.table);
        self.write_batch(function, parameters, |model| {
            for (&vr, &x) in vrs.iter().zip(values) {
                if let Some((
                    scalar,
                    Variable {
                        kind: Kind::Boolean { set: Some(set), .. },
                        ..
                    },
                )) = table.scalar(vr)
                {
                    set(model, scalar.element, x);
                }
            }
            Ok(())
        })
    }

    /// Reads Strings into `out` (one per value reference).
    pub fn get_string(&mut self, function: &str, vrs: &[u32], out: &mut Vec<String>) -> Status {
        let table = Arc::clone(&self.table);
        out.clear();
        for &vr in vrs {
            match table.scalar(vr) {
                Some((
                    _,
                    Variable {
                        kind: Kind::String { get, .. },
                        ..
                    },
                )) => out.push(get(&self.model).to_owned()),
                Some(_) => return self.wrong_type(function, vr, "String"),
                None => return self.unknown(function, vr),
            }
        }
        Status::Ok
    }

    /// Writes Strings; a text the model cannot read is rejected by name and
    /// the batch is undone.
    pub fn set_string(&mut self, function: &str, vrs: &[u32], values: &[String]) -> Status {
        let mut parameters = false;
        for &vr in vrs {
            match self.check_settable(function, vr, "String") {
                Ok(p) => parameters |= p,
                Err(status) => return status,
            }
        }
        let table = Arc::clone(&self.table);
        let before = self.model.clone();
        let status = self.write_batch(function, parameters, |model| {
            for (&vr, x) in vrs.iter().zip(values) {
                if let Some((scalar, variable)) = table.scalar(vr)
                    && let Kind::String { set: Some(set), .. } = &variable.kind
                {
                    set(model, x).map_err(|e| format!("{} rejected: {e}", variable.element_name(scalar.element)))?;
                }
            }
            Ok(())
        });
        if status == Status::Error {
            self.model = before;
        }
        status
    }

    /// Time of the last completed step, s.
    pub fn last_successful_time_s(&self) -> f64 {
        self.time_s
    }

    /// True once a step was discarded: the model wants the run to end.
    pub fn wants_to_terminate(&self) -> bool {
        self.state == ModelState::StepFailed
    }

    /// The FMU state now.
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            state: self.state,
            time_s: self.time_s,
            elapsed_s: self.elapsed_s,
            start_time_s: self.start_time_s,
            stop_time_s: self.stop_time_s,
            parameters_changed: self.parameters_changed,
            stepped: self.stepped,
        }
    }

    /// Restores a saved FMU state.
    pub fn restore(&mut self, snapshot: &Snapshot<M>) {
        self.model = snapshot.model.clone();
        self.state = snapshot.state;
        self.time_s = snapshot.time_s;
        self.elapsed_s = snapshot.elapsed_s;
        self.start_time_s = snapshot.start_time_s;
        self.stop_time_s = snapshot.stop_time_s;
        self.parameters_changed = snapshot.parameters_changed;
        self.stepped = snapshot.stepped;
    }

    /// The portable byte form of a saved state.
    pub fn serialize(&self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
        fmu_state::encode(&state_format::<M>(), snapshot)
    }

    /// A saved state from its byte form; a state of another model, of another
    /// version, or a corrupted one is refused with the reason. A state that
    /// passes the checksum is still checked as fresh values are: every
    /// parameter and input alone against its declared range, then the model's
    /// rules, with everything derived from the parameters rebuilt.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let mut snapshot: Snapshot<M> = fmu_state::decode(&state_format::<M>(), bytes)?;
        check_saved_times(&snapshot)?;
        self.check_saved_values(&snapshot.model, |c| {
            matches!(
                c,
                Causality::Parameter | Causality::Input | Causality::StructuralParameter
            )
        })?;
        // Parameters set before the first initialization (or since the last)
        // need not obey the rules between values yet: those are checked when
        // initialization mode is entered or left. Such a state keeps only
        // what a master set (each value checked alone above), on a fresh
        // model: nothing derived is taken from the bytes, and it is
        // initialized before a step. Parameters are only ever pending in
        // these states (set between steps they are applied at once).
        let pending =
            matches!(snapshot.state, ModelState::InitializationMode | ModelState::Error) && snapshot.parameters_changed;
        // Before initialization (instantiated, or configuring the structural
        // parameters) a state is only the values a master set.
        let before_initialization = matches!(snapshot.state, ModelState::Instantiated | ModelState::ConfigurationMode);
        if snapshot.parameters_changed && !pending && !before_initialization {
            return Err(format!(
                "the saved state has parameters pending initialization in state {:?}, where no instance has them",
                snapshot.state
            ));
        }
        if pending || before_initialization {
            snapshot.model = self.settable_values_on_fresh_model(&snapshot.model)?;
            return Ok(snapshot);
        }
        snapshot
            .model
            .revalidate()
            .map_err(|e| format!("the saved state is not a valid state of {}: {e}", M::IDENTIFIER))?;
        // What a running instance holds (the commands of the last sample, the
        // outputs) obeys the declared ranges as every value read from it does.
        self.check_saved_values(&snapshot.model, |c| c != Causality::Independent)?;
        if let Some(model_clock_s) = snapshot.model.elapsed_s()
            && !(model_clock_s == snapshot.elapsed_s || is_close(model_clock_s, snapshot.elapsed_s))
        {
            return Err(format!(
                "the saved model clock {} s since the start is not the saved time {} s since the start",
                short(model_clock_s),
                short(snapshot.elapsed_s)
            ));
        }
        Ok(snapshot)
    }

    /// Checks every value of `model` whose causality `selected` picks (all
    /// its elements) against its declared range, as a master's set call and
    /// a read are checked.
    fn check_saved_values(&self, model: &M, selected: impl Fn(Causality) -> bool) -> Result<(), String> {
        for (vr, scalar) in self.table.scalars().iter().enumerate() {
            let variable = &self.table.variables()[scalar.variable];
            if !selected(variable.causality) {
                continue;
            }
            if let Kind::UInt64 { range, get, .. } = &variable.kind {
                let n = get(model);
                if !(range.0..=range.1).contains(&n) {
                    return Err(format!(
                        "the saved {} = {n} is outside [{}, {}]",
                        variable.name, range.0, range.1
                    ));
                }
            }
            let Kind::Real { attrs, get, .. } = &variable.kind else {
                continue;
            };
            for element in scalar.element..scalar.element + variable.values_per_reference(model) {
                let x = get(model, element);
                if !(x.is_finite() && attrs.contains(x)) {
                    return Err(format!(
                        "the saved {} = {} (value reference {vr}) is outside its declared range [{}, {}]",
                        variable.element_name(element),
                        short(x),
                        short(attrs.min.unwrap_or(f64::NEG_INFINITY)),
                        short(attrs.max.unwrap_or(f64::INFINITY))
                    ));
                }
            }
        }
        Ok(())
    }

    /// A model at its start values with every parameter and input of `saved`.
    fn settable_values_on_fresh_model(&self, saved: &M) -> Result<M, String> {
        let mut model = M::new()?;
        // Structural parameters first: they size the arrays copied after them.
        for variable in self.table.variables() {
            if let Kind::UInt64 { get, set, .. } = &variable.kind {
                set(&mut model, get(saved));
            }
        }
        for scalar in self.table.scalars() {
            let variable = &self.table.variables()[scalar.variable];
            if !matches!(variable.causality, Causality::Parameter | Causality::Input) {
                continue;
            }
            match &variable.kind {
                Kind::Real {
                    get, set: Some(set), ..
                } => {
                    for element in scalar.element..scalar.element + variable.values_per_reference(saved) {
                        set(&mut model, element, get(saved, element));
                    }
                }
                Kind::Boolean {
                    get, set: Some(set), ..
                } => set(&mut model, scalar.element, get(saved, scalar.element)),
                Kind::String {
                    get, set: Some(set), ..
                } => {
                    let text = get(saved).to_owned();
                    set(&mut model, &text)
                        .map_err(|e| format!("the saved {} is not acceptable: {e}", variable.name))?;
                }
                _ => {}
            }
        }
        Ok(model)
    }
}

/// The longest run a saved state may hold, s: 2^52 ms (about 143 000
/// years), where one ulp of the clock of time since the start reaches 1 ms,
/// the controller's sample period and the integration step.
pub const MAX_RUN_S: f64 = 4.503_599_627_370_496e12;

/// Checks a saved state's clock as a running instance keeps it: finite
/// times, the start not after now, now not past the stop time, and the time
/// since the start (the model's clock) at least 0 and adding up to now.
fn check_saved_times<M>(snapshot: &Snapshot<M>) -> Result<(), String> {
    let (time, start, elapsed) = (snapshot.time_s, snapshot.start_time_s, snapshot.elapsed_s);
    let times = [Some(time), Some(start), Some(elapsed), snapshot.stop_time_s];
    if times.iter().flatten().any(|t| !t.is_finite()) || time < start || elapsed < 0.0 {
        return Err("the saved state's times are not finite or not in order".into());
    }
    if elapsed > MAX_RUN_S {
        return Err(format!(
            "the saved time since the start {} s is longer than any run ({} s)",
            short(elapsed),
            short(MAX_RUN_S)
        ));
    }
    if let Some(stop) = snapshot.stop_time_s
        && time > stop
        && !is_close(time, stop)
    {
        return Err(format!(
            "the saved time {} s is past the saved stop time {} s",
            short(time),
            short(stop)
        ));
    }
    let now = start + elapsed;
    if !(now == time || is_close(now, time)) {
        return Err(format!(
            "the saved time {} s is not the saved start {} s plus the saved time since the start {} s",
            short(time),
            short(start),
            short(elapsed)
        ));
    }
    Ok(())
}

/// The most integration substeps one `DoStep` may take (about a second of
/// work): a longer step is refused, not attempted, so that no call hangs.
pub const MAX_SUBSTEPS_PER_STEP: f64 = 1e6;

impl<M: CoSimulation> Session<M> {
    /// The model's clock at the communication point `current_s` (accepted as
    /// the FMU's time): the clock kept since the start when the master
    /// passes the FMU's time back, else `current_s` less the start time
    /// (exact at start 0, so that a run from 0 is as it always was).
    fn elapsed_at(&self, current_s: f64) -> f64 {
        if current_s == self.time_s {
            self.elapsed_s
        } else {
            current_s - self.start_time_s
        }
    }

    /// One co-simulation step from `current_s` of `step_s`. The clock is
    /// resynchronised to `current_s` when it differs only by rounding, and
    /// ends at exactly `current_s + step_s`.
    pub fn do_step(&mut self, function: &str, current_s: f64, step_s: f64) -> Status {
        if !step_s.is_finite() || step_s <= 0.0 {
            return self.fail(&format!(
                "{function}: communication step {} s must be positive and finite",
                short(step_s)
            ));
        }
        if !current_s.is_finite() {
            return self.fail(&format!(
                "{function}: currentCommunicationPoint {current_s} s must be finite"
            ));
        }
        if !(current_s == self.time_s || is_close(current_s, self.time_s)) {
            return self.fail(&format!(
                "{function}: currentCommunicationPoint {} s does not match the FMU's time {} s",
                short(current_s),
                short(self.time_s)
            ));
        }
        let work = self.model.substeps_for(step_s);
        if work.is_nan() || work > MAX_SUBSTEPS_PER_STEP {
            return self.fail(&format!(
                "{function}: a step of {step_s} s needs {work:.3e} integration substeps, more than the {MAX_SUBSTEPS_PER_STEP:.0e} one call may take: use shorter communication steps"
            ));
        }
        let end_s = current_s + step_s;
        if let Some(stop) = self.stop_time_s
            && end_s > stop
            && !is_close(end_s, stop)
        {
            return self.fail(&format!(
                "{function}: the step to t = {} s goes past the stop time {} s set in the experiment",
                short(end_s),
                short(stop)
            ));
        }
        // A step must move both clocks: at |t| near 1e300 (or 1e16 for a
        // 1 ms step) `t + dt` rounds back to `t`, and a run cannot be kept.
        if end_s <= current_s || self.elapsed_at(current_s) + step_s <= self.elapsed_at(current_s) {
            return self.fail(&format!(
                "{function}: a step of {} s from t = {} s is below the resolution of the clock there: start the experiment nearer 0",
                short(step_s),
                short(current_s)
            ));
        }
        // The sample the step commits; a warning about its inputs is logged
        // (and was returned to the master that read the outputs), the step itself is fine.
        if let Err(status) = self.refresh(function) {
            return status;
        }
        let elapsed_s = self.elapsed_at(current_s);
        match self.model.do_step(elapsed_s, step_s) {
            Ok(outcome) => {
                self.time_s = end_s;
                self.elapsed_s = elapsed_s + step_s;
                self.stepped = true;
                match outcome {
                    Outcome::Ok => Status::Ok,
                    Outcome::Warning(message) => self.warn(&format!("{function}: {message}")),
                }
            }
            Err(StepError::Diverged(message)) => {
                self.time_s = current_s;
                self.elapsed_s = elapsed_s;
                self.state = ModelState::StepFailed;
                self.logger.log(
                    Status::Discard,
                    Category::Discard,
                    &format!("{function}: step from t = {} s discarded: {message}", short(current_s)),
                );
                Status::Discard
            }
            Err(StepError::Failed(message)) => self.fail(&format!("{function}: {message}")),
        }
    }
}
