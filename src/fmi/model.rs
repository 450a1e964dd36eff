//! What a model provides to the generic FMI instance.

use super::table::VariableTable;
use serde::{Serialize, de::DeserializeOwned};

/// Why a step could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The state left the physical range or stopped being finite: the step is
    /// discarded and the state is that of the last successful time.
    Diverged(String),
    /// An error that makes the instance unusable until reset.
    Failed(String),
}

/// `DefaultExperiment` of the model description.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    /// Start time, s.
    pub start_time_s: f64,
    /// Stop time, s.
    pub stop_time_s: f64,
    /// Communication step, s.
    pub step_size_s: f64,
}

/// One FMU model: its identity, its variable table and its behaviour. Knows
/// nothing of C: [`super::instance::Instance`] does the FMI bookkeeping.
pub trait FmuModel: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// `modelIdentifier`: the name of the binary and of the `.fmu`.
    const MODEL_IDENTIFIER: &'static str;
    /// One-line description.
    const DESCRIPTION: &'static str;
    /// Builds the variable table (once per instance, see [`super::model_description::ModelMeta`]).
    fn build_table() -> VariableTable<Self>;
    /// The default experiment.
    fn default_experiment() -> DefaultExperiment;
    /// The model at its start values.
    fn new() -> Result<Self, String>;
    /// Validates the parameters and rebuilds the runtime and the initial state
    /// for a run starting at `start_time_s` (instantiated and initialization mode).
    fn initialize(&mut self, start_time_s: f64) -> Result<(), String>;
    /// Applies changed tunable parameters between steps.
    fn apply_tunables(&mut self) -> Result<(), String>;
    /// Brings outputs up to date with the inputs set since the last call.
    fn refresh_outputs(&mut self) -> Result<(), String> {
        Ok(())
    }
    /// Advances from `t_s` by `dt_s > 0`.
    fn do_step(&mut self, t_s: f64, dt_s: f64) -> Result<(), StepError>;
    /// Equations and notes for `documentation/index.html` (HTML fragment).
    fn documentation_html() -> &'static str;
}
