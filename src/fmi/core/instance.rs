//! [`Instance`]: a [`Session`] of any co-simulation model behind one
//! object-safe interface, which is what an FMI binding holds behind the
//! opaque pointer it gives the master. Every method takes the name of the FMI
//! function being served, so that messages name it in the master's terms.

use super::exchange::ExchangeInstance;
use super::logging::Logger;
use super::model::CoSimulation;
use super::session::{ModelState, Session, Snapshot};
use super::status::Status;
use std::any::Any;

/// A saved FMU state of some model, as handed to a master.
pub type StateHandle = Box<dyn Any + Send>;

/// A model an FMI binding instantiates: co-simulation always, model
/// exchange where the model has continuous states. (The model traits of
/// [`super::Model`] know no session; this is where a model's session meets
/// its interfaces.)
pub trait ExportedModel: CoSimulation {
    /// The model-exchange face of a session of this model: `None` for a
    /// co-simulation-only model; a model that implements
    /// [`super::ModelExchange`] returns `Some(session)`.
    fn exchange_view(session: &mut Session<Self>) -> Option<&mut dyn ExchangeInstance> {
        let _ = session;
        None
    }
}

/// What a binding needs of an instance, whatever its model.
#[allow(missing_docs)] // each method is the Session method of the same name
pub trait Instance: Send {
    fn identifier(&self) -> &'static str;
    fn state(&self) -> ModelState;
    fn logger(&self) -> &Logger;
    fn fail(&mut self, message: &str) -> Status;
    fn set_debug_logging(&mut self, function: &str, on: bool, categories: &[String]) -> Status;
    fn setup_experiment(&mut self, function: &str, start_time_s: f64, stop_time_s: Option<f64>) -> Status;
    fn enter_initialization_mode(&mut self, function: &str) -> Status;
    fn exit_initialization_mode(&mut self, function: &str, next: ModelState) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self, function: &str) -> Status;
    fn get_real(&mut self, function: &str, vrs: &[u32], values: &mut [f64]) -> Status;
    fn set_real(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> Status;
    fn get_boolean(&mut self, function: &str, vrs: &[u32], values: &mut [bool]) -> Status;
    fn set_boolean(&mut self, function: &str, vrs: &[u32], values: &[bool]) -> Status;
    fn get_string(&mut self, function: &str, vrs: &[u32], out: &mut Vec<String>) -> Status;
    fn set_string(&mut self, function: &str, vrs: &[u32], values: &[String]) -> Status;
    /// The name and type of a value reference, for messages (`None` if unknown).
    fn describe(&self, vr: u32) -> Option<(String, &'static str)>;
    /// The number of value references (scalar variables) of the model.
    fn value_count(&self) -> usize;
    /// True if a variable's size is a structural parameter (FMI 3.0 arrays):
    /// then a value reference may stand for many values.
    fn has_sized_arrays(&self) -> bool;
    /// How many values `vrs` stand for now; `Err` names an unknown one.
    fn values_named(&self, vrs: &[u32]) -> Result<usize, u32>;
    fn get_real_values(&mut self, function: &str, vrs: &[u32], values: &mut [f64]) -> Status;
    fn set_real_values(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> Status;
    fn get_boolean_values(&mut self, function: &str, vrs: &[u32], values: &mut [bool]) -> Status;
    fn get_uint64(&mut self, function: &str, vrs: &[u32], values: &mut [u64]) -> Status;
    fn set_uint64(&mut self, function: &str, vrs: &[u32], values: &[u64]) -> Status;
    fn enter_configuration_mode(&mut self, function: &str) -> Status;
    fn exit_configuration_mode(&mut self, function: &str) -> Status;
    fn do_step(&mut self, function: &str, current_s: f64, step_s: f64) -> Status;
    fn last_successful_time_s(&self) -> f64;
    fn wants_to_terminate(&self) -> bool;
    fn get_state(&self) -> StateHandle;
    /// Restores a state; `false` if it is not one of this model.
    fn set_state(&mut self, state: &(dyn Any + Send)) -> bool;
    fn serialize_state(&self, state: &(dyn Any + Send)) -> Result<Vec<u8>, String>;
    fn deserialize_state(&self, bytes: &[u8]) -> Result<StateHandle, String>;
    /// The machine state a saved state restores (`None` if it is not one of this model).
    fn saved_machine_state(&self, state: &(dyn Any + Send)) -> Option<ModelState>;
    /// The model-exchange calls, if the model has continuous states.
    fn model_exchange(&mut self) -> Option<&mut dyn ExchangeInstance> {
        None
    }
}

impl<M: ExportedModel> Instance for Session<M> {
    fn identifier(&self) -> &'static str {
        M::IDENTIFIER
    }
    fn state(&self) -> ModelState {
        Session::state(self)
    }
    fn logger(&self) -> &Logger {
        Session::logger(self)
    }
    fn fail(&mut self, message: &str) -> Status {
        Session::fail(self, message)
    }
    fn set_debug_logging(&mut self, function: &str, on: bool, categories: &[String]) -> Status {
        Session::set_debug_logging(self, function, on, categories)
    }
    fn setup_experiment(&mut self, function: &str, start_time_s: f64, stop_time_s: Option<f64>) -> Status {
        Session::setup_experiment(self, function, start_time_s, stop_time_s)
    }
    fn enter_initialization_mode(&mut self, function: &str) -> Status {
        Session::enter_initialization_mode(self, function)
    }
    fn exit_initialization_mode(&mut self, function: &str, next: ModelState) -> Status {
        Session::exit_initialization_mode(self, function, next)
    }
    fn terminate(&mut self) -> Status {
        Session::terminate(self)
    }
    fn reset(&mut self, function: &str) -> Status {
        Session::reset(self, function)
    }
    fn get_real(&mut self, function: &str, vrs: &[u32], values: &mut [f64]) -> Status {
        Session::get_real(self, function, vrs, values)
    }
    fn set_real(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> Status {
        Session::set_real(self, function, vrs, values)
    }
    fn get_boolean(&mut self, function: &str, vrs: &[u32], values: &mut [bool]) -> Status {
        Session::get_boolean(self, function, vrs, values)
    }
    fn set_boolean(&mut self, function: &str, vrs: &[u32], values: &[bool]) -> Status {
        Session::set_boolean(self, function, vrs, values)
    }
    fn get_string(&mut self, function: &str, vrs: &[u32], out: &mut Vec<String>) -> Status {
        Session::get_string(self, function, vrs, out)
    }
    fn set_string(&mut self, function: &str, vrs: &[u32], values: &[String]) -> Status {
        Session::set_string(self, function, vrs, values)
    }
    fn describe(&self, vr: u32) -> Option<(String, &'static str)> {
        self.table()
            .scalar(vr)
            .map(|(s, v)| (v.element_name(s.element), v.kind.type_name()))
    }
    fn value_count(&self) -> usize {
        self.table().scalars().len()
    }
    fn has_sized_arrays(&self) -> bool {
        self.table().has_sized_arrays()
    }
    fn values_named(&self, vrs: &[u32]) -> Result<usize, u32> {
        Session::values_named(self, vrs)
    }
    fn get_real_values(&mut self, function: &str, vrs: &[u32], values: &mut [f64]) -> Status {
        Session::get_real_values(self, function, vrs, values)
    }
    fn set_real_values(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> Status {
        Session::set_real_values(self, function, vrs, values)
    }
    fn get_boolean_values(&mut self, function: &str, vrs: &[u32], values: &mut [bool]) -> Status {
        Session::get_boolean_values(self, function, vrs, values)
    }
    fn get_uint64(&mut self, function: &str, vrs: &[u32], values: &mut [u64]) -> Status {
        Session::get_uint64(self, function, vrs, values)
    }
    fn set_uint64(&mut self, function: &str, vrs: &[u32], values: &[u64]) -> Status {
        Session::set_uint64(self, function, vrs, values)
    }
    fn enter_configuration_mode(&mut self, function: &str) -> Status {
        Session::enter_configuration_mode(self, function)
    }
    fn exit_configuration_mode(&mut self, function: &str) -> Status {
        Session::exit_configuration_mode(self, function)
    }
    fn do_step(&mut self, function: &str, current_s: f64, step_s: f64) -> Status {
        Session::do_step(self, function, current_s, step_s)
    }
    fn last_successful_time_s(&self) -> f64 {
        Session::last_successful_time_s(self)
    }
    fn wants_to_terminate(&self) -> bool {
        Session::wants_to_terminate(self)
    }
    fn get_state(&self) -> StateHandle {
        Box::new(self.snapshot())
    }
    fn set_state(&mut self, state: &(dyn Any + Send)) -> bool {
        match state.downcast_ref::<Snapshot<M>>() {
            Some(snapshot) => {
                self.restore(snapshot);
                true
            }
            None => false,
        }
    }
    fn serialize_state(&self, state: &(dyn Any + Send)) -> Result<Vec<u8>, String> {
        match state.downcast_ref::<Snapshot<M>>() {
            Some(snapshot) => self.serialize(snapshot),
            None => Err(format!("the state is not one of {}", M::IDENTIFIER)),
        }
    }
    fn deserialize_state(&self, bytes: &[u8]) -> Result<StateHandle, String> {
        self.deserialize(bytes).map(|s| Box::new(s) as StateHandle)
    }
    fn saved_machine_state(&self, state: &(dyn Any + Send)) -> Option<ModelState> {
        state.downcast_ref::<Snapshot<M>>().map(Snapshot::state)
    }
    fn model_exchange(&mut self) -> Option<&mut dyn ExchangeInstance> {
        M::exchange_view(self)
    }
}
