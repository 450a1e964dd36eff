//! [`Handle`]: what the master's instance pointer (`fmi2Component`,
//! `fmi3Instance`) points to, in either version: the version-neutral
//! instance and what the C side keeps for it between calls.

use super::owned_states::OwnedStates;
use super::state_calls::StateCalls;
use super::version::{TableCall, Version};
use crate::fmi::core::{ExchangeInstance, Instance, ModelState, Status};
use std::ffi::CString;

/// One instance of a model, as version `V` hands it to the master.
pub struct Handle<V: Version> {
    /// The session of the model, behind the version-neutral interface.
    pub(crate) inner: Box<dyn Instance>,
    /// The strings of the last `GetString`, valid until the next call.
    pub(crate) strings: Vec<CString>,
    /// The FMU states this instance handed out and the master has not freed.
    pub(crate) states: OwnedStates,
    /// Instantiated for model exchange (else co-simulation).
    pub(crate) model_exchange: bool,
    /// What the version read off the model's table at instantiation.
    pub(crate) facts: V::TableFacts,
    /// What else the version keeps for the instance.
    pub(crate) extension: V::Extension,
}

impl<V: Version> Handle<V> {
    /// Logs `call`'s error `why` and puts the instance in the error state.
    pub(crate) fn fail(&mut self, call: V::Call, why: &str) -> Status {
        self.inner.fail(&format!("{}: {why}", call.name()))
    }

    /// Refuses a null `argument`.
    pub(crate) fn null(&mut self, call: V::Call, argument: &str) -> Status {
        self.fail(call, &format!("{argument} is a null pointer"))
    }

    /// Refuses a function this FMU declares it does not provide, with the reason.
    pub(crate) fn not_provided(&mut self, call: V::Call, why: &str) -> Status {
        self.fail(call, &format!("not provided by this FMU ({why})"))
    }

    /// The machine state `ExitInitializationMode` enters: Step Mode
    /// (co-simulation) or Event Mode (model exchange).
    pub(crate) fn after_initialization(&self) -> ModelState {
        if self.model_exchange {
            ModelState::EventMode
        } else {
            ModelState::StepMode
        }
    }

    /// Runs `body` on the model-exchange side of the instance; `Error` if its
    /// model has none (never for an instance created for model exchange).
    pub(crate) fn exchange(&mut self, call: V::Call, body: impl FnOnce(&mut dyn ExchangeInstance) -> Status) -> Status {
        match self.inner.model_exchange() {
            Some(me) => body(me),
            None => {
                let id = self.inner.identifier();
                self.fail(call, &format!("{id} has no model exchange"))
            }
        }
    }

    /// The FMU-state functions over this instance's states.
    pub(crate) fn state_calls(&mut self, call: V::Call) -> StateCalls<'_> {
        StateCalls {
            states: &mut self.states,
            inner: self.inner.as_mut(),
            call: call.name(),
            argument: V::FMU_STATE,
            model_exchange: self.model_exchange,
        }
    }
}
