//! The generic FMI 2.0 co-simulation instance: state machine, argument and
//! state checks, get/set through the variable table, FMU state. Shared by
//! every model; the C entry points in [`super::abi`] only convert pointers.

use super::abi::Fmi2Status;
use super::fmu_state;
use super::logging::{Category, Logger};
use super::model::{FmuModel, StepError};
use super::model_description::ModelMeta;
use super::table::Kind;
use std::any::Any;
use std::ffi::CString;
use std::sync::Arc;

/// States of the FMI 2.0 co-simulation state machine (section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Phase {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// `stepComplete`: ready for `fmi2DoStep`.
    StepComplete,
    /// `stepFailed`: the last step was discarded; only get, terminate, reset.
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// After an `fmi2Error`: only get, FMU state, reset and free.
    Error,
}

impl Phase {
    fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::Initialization => "initialization mode",
            Phase::StepComplete => "step mode",
            Phase::StepFailed => "step failed",
            Phase::Terminated => "terminated",
            Phase::Error => "error",
        }
    }
}

use Phase::*;

/// Phases in which values may be read.
const CAN_GET: &[Phase] = &[Initialization, StepComplete, StepFailed, Terminated, Error];
/// Phases in which the FMU state may be read, restored and serialized.
const CAN_USE_STATE: &[Phase] = &[
    Instantiated,
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];

/// The saved FMU state of one model type.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct Snapshot<M> {
    model: M,
    phase: Phase,
    time_s: f64,
    start_time_s: f64,
    stop_time_s: Option<f64>,
}

/// A running instance of model `M`.
pub struct Instance<M: FmuModel> {
    meta: Arc<ModelMeta<M>>,
    logger: Logger,
    phase: Phase,
    model: M,
    time_s: f64,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    strings: Vec<CString>,
}

/// What the C layer needs of an instance, whatever its model.
pub trait Component: Send {
    /// The model's GUID.
    fn guid(&self) -> &str;
    /// Logs an error in the error category and enters the error phase.
    fn fail(&mut self, message: &str) -> Fmi2Status;
    /// `fmi2SetDebugLogging`.
    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Fmi2Status;
    /// `fmi2SetupExperiment`.
    fn setup_experiment(&mut self, start_time_s: f64, stop_time_s: Option<f64>) -> Fmi2Status;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Fmi2Status;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> Fmi2Status;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Fmi2Status;
    /// `fmi2Reset`.
    fn reset(&mut self) -> Fmi2Status;
    /// `fmi2GetReal`.
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Fmi2Status;
    /// `fmi2SetReal`.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Fmi2Status;
    /// `fmi2GetBoolean`.
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Fmi2Status;
    /// `fmi2SetBoolean`.
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Fmi2Status;
    /// `fmi2GetString`: the pointers stay valid until the next call.
    fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const std::ffi::c_char>, Fmi2Status>;
    /// `fmi2SetString`.
    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Fmi2Status;
    /// `fmi2GetInteger` / `fmi2SetInteger`: this project has no Integer variables.
    fn no_integer(&mut self, vrs: &[u32], function: &str) -> Fmi2Status;
    /// `fmi2DoStep`.
    fn do_step(&mut self, current_time_s: f64, step_s: f64) -> Fmi2Status;
    /// Time of the last completed step (`fmi2LastSuccessfulTime`), s.
    fn last_successful_time(&mut self) -> Result<f64, Fmi2Status>;
    /// `fmi2Terminated` status: true once a step was discarded.
    fn terminated_status(&mut self) -> Result<bool, Fmi2Status>;
    /// `fmi2GetFMUstate`.
    fn get_state(&mut self) -> Result<Box<dyn Any + Send>, Fmi2Status>;
    /// `fmi2SetFMUstate`.
    fn set_state(&mut self, state: &(dyn Any + Send)) -> Fmi2Status;
    /// `fmi2SerializeFMUstate`.
    fn serialize_state(&mut self, state: &(dyn Any + Send)) -> Result<Vec<u8>, Fmi2Status>;
    /// `fmi2DeSerializeFMUstate`.
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Fmi2Status>;
    /// Logs a call in the `logCalls` category.
    fn log_call(&self, message: &dyn Fn() -> String);
}

impl<M: FmuModel> Instance<M> {
    /// A new instance at the model's start values.
    pub fn new(logger: Logger, meta: ModelMeta<M>) -> Result<Self, (Logger, String)> {
        let model = match M::new() {
            Ok(m) => m,
            Err(message) => return Err((logger, message)),
        };
        Ok(Self {
            meta: Arc::new(meta),
            logger,
            phase: Instantiated,
            model,
            time_s: 0.0,
            start_time_s: 0.0,
            stop_time_s: None,
            strings: Vec::new(),
        })
    }

    fn require(&mut self, allowed: &[Phase], function: &str) -> Result<(), Fmi2Status> {
        if allowed.contains(&self.phase) {
            Ok(())
        } else {
            let phase = self.phase;
            Err(self.fail(&format!(
                "{function}: illegal call sequence: not allowed in {}",
                phase.name()
            )))
        }
    }

    fn lookup<'a>(
        &mut self,
        meta: &'a ModelMeta<M>,
        vr: u32,
        function: &str,
    ) -> Result<&'a super::table::Variable<M>, Fmi2Status> {
        match meta.table.get(vr) {
            Some(v) => Ok(v),
            None => Err(self.fail(&format!("{function}: unknown value reference {vr}"))),
        }
    }

    /// Checks that `variable` may be set now (FMI 2.0 section 2.2.7, `initial`
    /// and `variability` rules) and returns whether it is a parameter.
    fn check_settable(&mut self, variable: &super::table::Variable<M>, function: &str) -> Result<bool, Fmi2Status> {
        let ok = match self.phase {
            Instantiated | Initialization => variable.settable_before_step_mode(),
            StepComplete => variable.settable_in_step_mode(),
            _ => false,
        };
        if ok {
            Ok(variable.causality == super::table::Causality::Parameter)
        } else {
            let phase = self.phase;
            Err(self.fail(&format!(
                "{function}: variable {} ({} {}) cannot be set in {}",
                variable.name,
                variable.variability.as_str(),
                variable.causality.as_str(),
                phase.name()
            )))
        }
    }

    /// Runs `apply` (a batch of writes, which returns whether it touched a
    /// parameter and what it assigned) so that a rejected value leaves the
    /// instance as it was, then re-validates the parameters.
    ///
    /// With `snapshot = false` (a batch already checked to hold inputs only,
    /// whose setters cannot fail) the model is not copied: that is the
    /// per-step path of a co-simulation master.
    fn set_batch(
        &mut self,
        function: &str,
        snapshot: bool,
        apply: impl FnOnce(&mut Self) -> Result<(bool, Vec<String>), Fmi2Status>,
    ) -> Fmi2Status {
        let before = snapshot.then(|| self.model.clone());
        let restore = |inst: &mut Self, before: Option<M>| {
            if let Some(model) = before {
                inst.model = model;
            }
        };
        let (touched_parameter, assigned) = match apply(self) {
            Ok(p) => p,
            Err(status) => {
                restore(self, before);
                return status;
            }
        };
        if touched_parameter {
            let result = match self.phase {
                StepComplete => self.model.apply_tunables(),
                _ => self.model.initialize(self.start_time_s),
            };
            if let Err(message) = result {
                restore(self, before);
                return self.fail(&format!("{function}: {} rejected: {message}", assigned.join(", ")));
            }
        }
        Fmi2Status::Ok
    }

    fn refresh(&mut self, function: &str) -> Result<(), Fmi2Status> {
        if matches!(self.phase, Initialization | StepComplete)
            && let Err(message) = self.model.refresh_outputs()
        {
            return Err(self.fail(&format!("{function}: {message}")));
        }
        Ok(())
    }

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            phase: self.phase,
            time_s: self.time_s,
            start_time_s: self.start_time_s,
            stop_time_s: self.stop_time_s,
        }
    }
}

fn check_len(vrs: &[u32], n: usize) -> bool {
    vrs.len() == n
}

impl<M: FmuModel> Component for Instance<M> {
    fn guid(&self) -> &str {
        &self.meta.guid
    }

    fn fail(&mut self, message: &str) -> Fmi2Status {
        self.logger.log(Fmi2Status::Error, Category::Error, message);
        self.phase = Error;
        Fmi2Status::Error
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Fmi2Status {
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Fmi2Status::Ok,
            Err(message) => self.fail(&format!("fmi2SetDebugLogging: {message}")),
        }
    }

    fn setup_experiment(&mut self, start_time_s: f64, stop_time_s: Option<f64>) -> Fmi2Status {
        if let Err(s) = self.require(&[Instantiated], "fmi2SetupExperiment") {
            return s;
        }
        if !start_time_s.is_finite() || stop_time_s.is_some_and(|t| !t.is_finite() || t < start_time_s) {
            return self.fail(&format!(
                "fmi2SetupExperiment: bad times: start {start_time_s}, stop {stop_time_s:?}"
            ));
        }
        self.start_time_s = start_time_s;
        self.stop_time_s = stop_time_s;
        self.time_s = start_time_s;
        Fmi2Status::Ok
    }

    fn enter_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.require(&[Instantiated], "fmi2EnterInitializationMode") {
            return s;
        }
        if let Err(message) = self.model.initialize(self.start_time_s) {
            return self.fail(&format!("fmi2EnterInitializationMode: {message}"));
        }
        self.time_s = self.start_time_s;
        self.phase = Initialization;
        Fmi2Status::Ok
    }

    fn exit_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.require(&[Initialization], "fmi2ExitInitializationMode") {
            return s;
        }
        if let Err(message) = self.model.initialize(self.start_time_s) {
            return self.fail(&format!("fmi2ExitInitializationMode: {message}"));
        }
        self.phase = StepComplete;
        Fmi2Status::Ok
    }

    fn terminate(&mut self) -> Fmi2Status {
        if let Err(s) = self.require(&[StepComplete, StepFailed], "fmi2Terminate") {
            return s;
        }
        self.phase = Terminated;
        Fmi2Status::Ok
    }

    fn reset(&mut self) -> Fmi2Status {
        self.model = match M::new() {
            Ok(m) => m,
            Err(message) => return self.fail(&format!("fmi2Reset: {message}")),
        };
        self.phase = Instantiated;
        self.time_s = 0.0;
        self.start_time_s = 0.0;
        self.stop_time_s = None;
        Fmi2Status::Ok
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Fmi2Status {
        let meta = Arc::clone(&self.meta);
        if let Err(s) = self
            .require(CAN_GET, "fmi2GetReal")
            .and_then(|_| self.refresh("fmi2GetReal"))
        {
            return s;
        }
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match self.lookup(&meta, *vr, "fmi2GetReal") {
                Ok(v) => match &v.kind {
                    Kind::Real { get, .. } => *out = get(&self.model),
                    _ => return self.fail(&format!("fmi2GetReal: {} (value reference {vr}) is not a Real", v.name)),
                },
                Err(s) => return s,
            }
        }
        Fmi2Status::Ok
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Fmi2Status {
        let meta = Arc::clone(&self.meta);
        if !check_len(vrs, values.len()) {
            return self.fail("fmi2SetReal: length mismatch");
        }
        // First check every element, so that a rejected one leaves nothing
        // written; then write.
        let mut checked = Vec::with_capacity(vrs.len());
        let mut parameter = false;
        for (vr, &x) in vrs.iter().zip(values) {
            let v = match self.lookup(&meta, *vr, "fmi2SetReal") {
                Ok(v) => v,
                Err(status) => return status,
            };
            match self.check_settable(v, "fmi2SetReal") {
                Ok(p) => parameter |= p,
                Err(status) => return status,
            }
            let Kind::Real {
                set: Some(set),
                min,
                max,
                ..
            } = &v.kind
            else {
                return self.fail(&format!(
                    "fmi2SetReal: {} (value reference {vr}) is not a settable Real",
                    v.name
                ));
            };
            if !x.is_finite() {
                return self.fail(&format!("fmi2SetReal: {} = {x} rejected: must be finite", v.name));
            }
            if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
                return self.fail(&format!(
                    "fmi2SetReal: {} = {x} rejected: outside [{}, {}]",
                    v.name,
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY)
                ));
            }
            checked.push((v, set, x));
        }
        self.set_batch("fmi2SetReal", parameter, |inst| {
            let mut assigned = Vec::with_capacity(checked.len());
            for (v, set, x) in checked {
                if let Err(message) = set(&mut inst.model, x) {
                    return Err(inst.fail(&format!("fmi2SetReal: {} = {x} rejected: {message}", v.name)));
                }
                if parameter {
                    assigned.push(format!("{} = {x}", v.name));
                }
            }
            Ok((parameter, assigned))
        })
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Fmi2Status {
        let meta = Arc::clone(&self.meta);
        if let Err(s) = self.require(CAN_GET, "fmi2GetBoolean") {
            return s;
        }
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match self.lookup(&meta, *vr, "fmi2GetBoolean") {
                Ok(v) => match &v.kind {
                    Kind::Boolean { get, .. } => *out = get(&self.model),
                    _ => {
                        return self.fail(&format!(
                            "fmi2GetBoolean: {} (value reference {vr}) is not a Boolean",
                            v.name
                        ));
                    }
                },
                Err(s) => return s,
            }
        }
        Fmi2Status::Ok
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Fmi2Status {
        let meta = Arc::clone(&self.meta);
        self.set_batch("fmi2SetBoolean", true, |inst| {
            let mut parameter = false;
            let mut assigned = Vec::new();
            for (vr, &x) in vrs.iter().zip(values) {
                let v = inst.lookup(&meta, *vr, "fmi2SetBoolean")?;
                parameter |= inst.check_settable(v, "fmi2SetBoolean")?;
                let Kind::Boolean { set: Some(set), .. } = &v.kind else {
                    return Err(inst.fail(&format!(
                        "fmi2SetBoolean: {} (value reference {vr}) is not a settable Boolean",
                        v.name
                    )));
                };
                set(&mut inst.model, x);
                assigned.push(format!("{} = {x}", v.name));
            }
            Ok((parameter, assigned))
        })
    }

    fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const std::ffi::c_char>, Fmi2Status> {
        let meta = Arc::clone(&self.meta);
        self.require(CAN_GET, "fmi2GetString")?;
        let mut strings = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let v = self.lookup(&meta, *vr, "fmi2GetString")?;
            match &v.kind {
                Kind::String { get, .. } => {
                    strings.push(CString::new(get(&self.model).replace('\0', "")).unwrap_or_default())
                }
                _ => {
                    return Err(self.fail(&format!(
                        "fmi2GetString: {} (value reference {vr}) is not a String",
                        v.name
                    )));
                }
            }
        }
        self.strings = strings;
        Ok(self.strings.iter().map(|s| s.as_ptr()).collect())
    }

    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Fmi2Status {
        let meta = Arc::clone(&self.meta);
        self.set_batch("fmi2SetString", true, |inst| {
            let mut parameter = false;
            let mut assigned = Vec::new();
            for (vr, x) in vrs.iter().zip(values) {
                let v = inst.lookup(&meta, *vr, "fmi2SetString")?;
                parameter |= inst.check_settable(v, "fmi2SetString")?;
                let Kind::String { set: Some(set), .. } = &v.kind else {
                    return Err(inst.fail(&format!(
                        "fmi2SetString: {} (value reference {vr}) is not a settable String",
                        v.name
                    )));
                };
                if let Err(message) = set(&mut inst.model, x) {
                    return Err(inst.fail(&format!("fmi2SetString: {} rejected: {message}", v.name)));
                }
                assigned.push(format!("{} = {x:?}", v.name));
            }
            Ok((parameter, assigned))
        })
    }

    fn no_integer(&mut self, vrs: &[u32], function: &str) -> Fmi2Status {
        match vrs.first() {
            None => Fmi2Status::Ok,
            Some(vr) => match self.meta.table.get(*vr) {
                Some(v) => self.fail(&format!(
                    "{function}: {} (value reference {vr}) is not an Integer",
                    v.name
                )),
                None => self.fail(&format!("{function}: unknown value reference {vr}")),
            },
        }
    }

    fn do_step(&mut self, current_time_s: f64, step_s: f64) -> Fmi2Status {
        if let Err(s) = self.require(&[StepComplete], "fmi2DoStep") {
            return s;
        }
        if !step_s.is_finite() || step_s <= 0.0 {
            return self.fail(&format!(
                "fmi2DoStep: communication step {step_s} s must be positive and finite"
            ));
        }
        let tolerance = 1e-9 * self.time_s.abs().max(1.0);
        if !current_time_s.is_finite() || (current_time_s - self.time_s).abs() > tolerance {
            return self.fail(&format!(
                "fmi2DoStep: currentCommunicationPoint {current_time_s} s does not match the FMU time {} s",
                self.time_s
            ));
        }
        if let Err(s) = self.refresh("fmi2DoStep") {
            return s;
        }
        let before = self.model.clone();
        match self.model.do_step(self.time_s, step_s) {
            Ok(()) => {
                self.time_s = current_time_s + step_s;
                Fmi2Status::Ok
            }
            Err(StepError::Diverged(message)) => {
                self.model = before;
                self.phase = StepFailed;
                self.logger.log(
                    Fmi2Status::Discard,
                    Category::Discard,
                    &format!("fmi2DoStep: step from t = {current_time_s} s discarded: {message}"),
                );
                Fmi2Status::Discard
            }
            Err(StepError::Failed(message)) => self.fail(&format!("fmi2DoStep: {message}")),
        }
    }

    fn last_successful_time(&mut self) -> Result<f64, Fmi2Status> {
        self.require(&[StepComplete, StepFailed, Terminated], "fmi2GetRealStatus")?;
        Ok(self.time_s)
    }

    fn terminated_status(&mut self) -> Result<bool, Fmi2Status> {
        self.require(&[StepComplete, StepFailed, Terminated], "fmi2GetBooleanStatus")?;
        Ok(self.phase == StepFailed)
    }

    fn get_state(&mut self) -> Result<Box<dyn Any + Send>, Fmi2Status> {
        self.require(CAN_USE_STATE, "fmi2GetFMUstate")?;
        Ok(Box::new(self.snapshot()))
    }

    fn set_state(&mut self, state: &(dyn Any + Send)) -> Fmi2Status {
        if let Err(s) = self.require(CAN_USE_STATE, "fmi2SetFMUstate") {
            return s;
        }
        match state.downcast_ref::<Snapshot<M>>() {
            Some(s) => {
                self.model = s.model.clone();
                self.phase = s.phase;
                self.time_s = s.time_s;
                self.start_time_s = s.start_time_s;
                self.stop_time_s = s.stop_time_s;
                Fmi2Status::Ok
            }
            None => self.fail(&format!(
                "fmi2SetFMUstate: the state is not one of {}",
                M::MODEL_IDENTIFIER
            )),
        }
    }

    fn serialize_state(&mut self, state: &(dyn Any + Send)) -> Result<Vec<u8>, Fmi2Status> {
        self.require(CAN_USE_STATE, "fmi2SerializeFMUstate")?;
        let Some(s) = state.downcast_ref::<Snapshot<M>>() else {
            return Err(self.fail(&format!(
                "fmi2SerializeFMUstate: the state is not one of {}",
                M::MODEL_IDENTIFIER
            )));
        };
        fmu_state::encode(self.guid(), s).map_err(|e| self.fail(&format!("fmi2SerializeFMUstate: {e}")))
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Fmi2Status> {
        self.require(CAN_USE_STATE, "fmi2DeSerializeFMUstate")?;
        match fmu_state::decode::<Snapshot<M>>(self.guid(), bytes) {
            Ok(s) => Ok(Box::new(s)),
            Err(e) => Err(self.fail(&format!("fmi2DeSerializeFMUstate: {e}"))),
        }
    }

    fn log_call(&self, message: &dyn Fn() -> String) {
        if self.logger.is_on(Category::Calls) {
            self.logger.log(Fmi2Status::Ok, Category::Calls, &message());
        }
    }
}
