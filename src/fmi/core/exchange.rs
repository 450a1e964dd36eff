//! Model exchange over a [`Session`]: the master's integrator sets time and
//! continuous states and reads their derivatives; the session checks the
//! arguments, refuses a state vector outside the model's domain as a
//! discarded set call (the states stay as they were; the integrator retries
//! with a smaller step) and brings the model up to date before it is read. [`ExchangeInstance`] is the object-safe face a binding
//! reaches through [`super::Instance::model_exchange`].
//!
//! The plant has no events: no event indicators, no time events, no
//! discrete states, so event mode only passes the master through.

use super::logging::Category;
use super::model::ModelExchange;
use super::session::{ModelState, Session};
use super::status::Status;
use hexa_airship_model::numerics::{is_close, short};

/// What an event-mode update reports (the same five answers in FMI 2.0
/// `fmi2EventInfo` and FMI 3.0 `fmi3UpdateDiscreteStates`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventUpdate {
    /// Another event iteration is needed.
    pub discrete_states_need_update: bool,
    /// The model asks to end the run.
    pub terminate_simulation: bool,
    /// The nominals of the continuous states changed.
    pub nominals_changed: bool,
    /// The values of the continuous states changed.
    pub values_changed: bool,
    /// The time of the next time event, s, if there is one.
    pub next_event_time_s: Option<f64>,
}

/// What a completed integrator step reports.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepEvents {
    /// The master must enter event mode.
    pub enter_event_mode: bool,
    /// The model asks to end the run.
    pub terminate_simulation: bool,
}

/// The model-exchange calls of an instance, whatever its model. Every method
/// takes the name of the FMI function being served, for its messages.
#[allow(missing_docs)] // each method is the FMI function of the same name
pub trait ExchangeInstance {
    /// Number of continuous states.
    fn state_count(&self) -> usize;
    /// Number of event indicators (none).
    fn event_indicator_count(&self) -> usize {
        0
    }
    fn set_time(&mut self, function: &str, time_s: f64) -> Status;
    fn set_continuous_states(&mut self, function: &str, x: &[f64]) -> Status;
    fn get_continuous_states(&mut self, function: &str, x: &mut [f64]) -> Status;
    fn get_derivatives(&mut self, function: &str, dx: &mut [f64]) -> Status;
    fn get_nominals(&mut self, function: &str, nominal: &mut [f64]) -> Status;
    fn get_event_indicators(&mut self, function: &str, z: &mut [f64]) -> Status;
    fn enter_event_mode(&mut self, function: &str) -> Status;
    fn update_discrete_states(&mut self, function: &str) -> (Status, EventUpdate);
    fn enter_continuous_time_mode(&mut self, function: &str) -> Status;
    fn completed_integrator_step(&mut self, function: &str) -> (Status, StepEvents);
}

impl<M: ModelExchange> Session<M> {
    /// Refuses a vector whose length is not the number of states.
    fn check_length(&mut self, function: &str, what: &str, n: usize) -> Result<(), Status> {
        if n == M::STATE_COUNT {
            Ok(())
        } else {
            Err(self.fail(&format!(
                "{function}: {what} has {n} elements, but {} has {} continuous states",
                M::IDENTIFIER,
                M::STATE_COUNT
            )))
        }
    }

    /// The name of continuous state `i`, for messages.
    fn state_name(&self, i: usize) -> String {
        self.table()
            .continuous_states()
            .get(i)
            .and_then(|p| self.table().scalar_name(p.state))
            .unwrap_or_else(|| format!("#{i}"))
    }
}

impl<M: ModelExchange> ExchangeInstance for Session<M> {
    fn state_count(&self) -> usize {
        M::STATE_COUNT
    }

    fn set_time(&mut self, function: &str, time_s: f64) -> Status {
        if !time_s.is_finite() {
            return self.fail(&format!("{function}: time {} s must be finite", short(time_s)));
        }
        // The independent variable lives on [tStart, tStop] (FMI 2.0.4
        // section 3.1, FMI 3.0 section 3.1): no time before the start.
        let start_s = self.start_time_s();
        // An instant the clock rule calls the start (an integrator's rounding) is the start.
        if time_s < start_s && !is_close(time_s, start_s) {
            return self.fail(&format!(
                "{function}: time {} s is before the start time {} s of the run",
                short(time_s),
                short(start_s)
            ));
        }
        self.set_time_s(time_s);
        self.model_mut().set_time(time_s);
        Status::Ok
    }

    fn set_continuous_states(&mut self, function: &str, x: &[f64]) -> Status {
        if let Err(status) = self.check_length(function, "the state vector", x.len()) {
            return status;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = self.state_name(i);
            return self.fail(&format!(
                "{function}: state {name} = {} rejected: must be finite",
                short(x[i])
            ));
        }
        // A vector outside the model's domain is refused here, before it is
        // taken: every output and derivative then stays computable from the
        // states the instance holds (no NaN read back, no error state), and
        // the integrator that offered it retries with a smaller step (FMI
        // 2.0.4 section 2.1.3 and FMI 3.0 section 2.2.3, fmiDiscard).
        if let Err(message) = self.model().check_continuous_states(x) {
            self.logger().log(
                Status::Discard,
                Category::Discard,
                &format!("{function}: state vector refused, the states are unchanged: {message}"),
            );
            return Status::Discard;
        }
        self.model_mut().set_continuous_states(x);
        Status::Ok
    }

    fn get_continuous_states(&mut self, function: &str, x: &mut [f64]) -> Status {
        if let Err(status) = self.check_length(function, "the state vector", x.len()) {
            return status;
        }
        match self.bring_up_to_date(function) {
            Ok(status) => {
                self.model().continuous_states(x);
                status
            }
            Err(status) => status,
        }
    }

    fn get_derivatives(&mut self, function: &str, dx: &mut [f64]) -> Status {
        if let Err(status) = self.check_length(function, "the derivative vector", dx.len()) {
            return status;
        }
        let status = match self.bring_up_to_date(function) {
            Ok(status) => status,
            Err(status) => return status,
        };
        // The states were checked when they were set (or restored).
        self.model().derivatives(dx);
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            let name = self.state_name(i);
            self.logger().log(
                Status::Discard,
                Category::Discard,
                &format!("{function}: the derivative of {name} is not finite at these states"),
            );
            return Status::Discard;
        }
        status
    }

    fn get_nominals(&mut self, function: &str, nominal: &mut [f64]) -> Status {
        if let Err(status) = self.check_length(function, "the nominal vector", nominal.len()) {
            return status;
        }
        // In initialization mode the nominals follow the parameters set so far.
        match self.bring_up_to_date(function) {
            Ok(status) => {
                self.model().nominals(nominal);
                status
            }
            Err(status) => status,
        }
    }

    fn get_event_indicators(&mut self, function: &str, z: &mut [f64]) -> Status {
        if z.is_empty() {
            Status::Ok
        } else {
            self.fail(&format!(
                "{function}: {} event indicators asked for, but {} has none",
                z.len(),
                M::IDENTIFIER
            ))
        }
    }

    fn enter_event_mode(&mut self, _function: &str) -> Status {
        self.enter_state(ModelState::EventMode);
        Status::Ok
    }

    fn update_discrete_states(&mut self, _function: &str) -> (Status, EventUpdate) {
        (Status::Ok, EventUpdate::default())
    }

    fn enter_continuous_time_mode(&mut self, _function: &str) -> Status {
        self.enter_state(ModelState::ContinuousTimeMode);
        Status::Ok
    }

    fn completed_integrator_step(&mut self, _function: &str) -> (Status, StepEvents) {
        (Status::Ok, StepEvents::default())
    }
}
