//! What a model gives the FMI layer, whatever the FMI version and interface:
//! [`Model`] (identity, variables, start values, initialization), plus
//! [`CoSimulation`] (a step of given length) and, for a model with continuous
//! states, [`ModelExchange`] (states and their derivatives for the master's
//! own integrator). A model never sees the FMI version.

use super::status::Outcome;
use super::table::VariableTable;
use serde::{Serialize, de::DeserializeOwned};

/// The `DefaultExperiment` of the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// Start time, s.
    pub start_time_s: f64,
    /// Stop time, s.
    pub stop_time_s: f64,
    /// Communication step, s.
    pub step_size_s: f64,
}

/// Why a step could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The state left the physical range or stopped being finite. The model
    /// is left exactly as it was before the step (the step is discarded).
    Diverged(String),
    /// An error that makes the instance unusable until reset.
    Failed(String),
}

/// The common part of every model.
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// `modelIdentifier`: the name of the binary and of the `.fmu`.
    const IDENTIFIER: &'static str;
    /// One-line description.
    const DESCRIPTION: &'static str;
    /// Builds the variable table (once per instance).
    fn build_table() -> Result<VariableTable<Self>, String>;
    /// The default experiment.
    fn default_experiment() -> DefaultExperiment;
    /// The model at its start values.
    fn new() -> Result<Self, String>;
    /// Checks the rules between the parameters that each value alone cannot
    /// show (e.g. `b < a`), computes what depends on them, and sets the
    /// initial state for a run from `start_time_s`. Called when
    /// initialization mode is entered and again when it is left, if
    /// parameters changed in between. A model's own clock counts from 0 at
    /// `start_time_s` (see [`CoSimulation::do_step`]), so that a run does not
    /// depend on its start time.
    fn initialize(&mut self, start_time_s: f64) -> Result<(), String>;
    /// The model's own clock, s since the start of the run, if it keeps one
    /// (a restored state's clock must agree with the session's).
    fn elapsed_s(&self) -> Option<f64> {
        None
    }
    /// Applies a batch of changed tunable parameters between steps; on error
    /// the caller restores the model as it was before the batch.
    fn apply_tunables(&mut self) -> Result<(), String>;
    /// After a saved state was restored from bytes: rebuilds everything that
    /// derives from the parameters (never trusting the saved copy) and checks
    /// the dynamic state (finite, physical) with the same rules as a fresh
    /// initialization. The caller has checked every parameter and input value
    /// alone against its declared range.
    fn revalidate(&mut self) -> Result<(), String>;
    /// A warning about the initialized model that does not stop it from
    /// being simulated (e.g. an ambient at which it cannot hover), logged and
    /// returned as a Warning by `ExitInitializationMode`.
    fn initialization_warning(&self) -> Option<String> {
        None
    }
    /// Brings the outputs up to date with the inputs set since the last call.
    fn refresh_outputs(&mut self) -> Result<Outcome, String> {
        Ok(Outcome::Ok)
    }
    /// Equations and notes for `documentation/index.html` (HTML fragment).
    fn documentation_html() -> &'static str;
}

/// A model that a master steps (co-simulation).
pub trait CoSimulation: Model {
    /// How many integration substeps a step of `dt_s` takes (an upper bound),
    /// so that the caller can refuse a step whose work would not end in
    /// reasonable time.
    fn substeps_for(&self, dt_s: f64) -> f64;
    /// Advances from `t_s` by `dt_s > 0`, `t_s` counted from the start of the
    /// run (the session's clock of elapsed time, summed from the steps: the
    /// same numbers whatever the absolute start time). On
    /// [`StepError::Diverged`] the model must be left as it was before the call.
    fn do_step(&mut self, t_s: f64, dt_s: f64) -> Result<Outcome, StepError>;
}

/// A model whose continuous states a master integrates (model exchange).
pub trait ModelExchange: Model {
    /// Number of continuous states.
    const STATE_COUNT: usize;
    /// Copies the continuous states into `x` (`STATE_COUNT` long).
    fn continuous_states(&self, x: &mut [f64]);
    /// Sets the continuous states from `x` (finite values, checked by the caller).
    fn set_continuous_states(&mut self, x: &[f64]);
    /// The state derivatives at the current states and inputs.
    fn derivatives(&self, dx: &mut [f64]);
    /// A typical magnitude of each state, for the master's error control.
    fn nominals(&self, nominal: &mut [f64]);
    /// Sets the model's time, s.
    fn set_time(&mut self, t_s: f64);
    /// `Err` says why the state vector `x` (`STATE_COUNT` finite values)
    /// lies outside the domain in which the model holds and every output and
    /// derivative can be evaluated (e.g. a quaternion whose norm drifted or
    /// is zero): the set call that offers it is discarded, the states stay
    /// as they were, and the master's integrator retries with a smaller step.
    fn check_continuous_states(&self, _x: &[f64]) -> Result<(), String> {
        Ok(())
    }
}
