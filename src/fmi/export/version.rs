//! What the export layer needs to know of an FMI version: its C status, its
//! state table, the spelling of its arguments in messages, how it counts
//! values and how it finds a model by the identity in its model
//! description. `fmi2::Fmi2` and `fmi3::Fmi3` are the two implementations;
//! another version is a third.

use crate::fmi::core::{ExportedModel, Instance, ModelState, Status, VariableTable};
use crate::fmi::models::registry::Visitor;

/// The interface a function belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// Common to the interface types.
    Both,
    /// Co-simulation only.
    CoSimulation,
    /// Model exchange only.
    ModelExchange,
}

/// A function of a version's state table (an instance's function, with the
/// machine states it is allowed in).
pub trait TableCall: Copy {
    /// The C name of the function.
    fn name(self) -> &'static str;
    /// True if the function may be called in `state`.
    fn allowed_in(self, state: ModelState) -> bool;
    /// The interface the function belongs to.
    fn interface(self) -> Interface;
}

/// Implements [`TableCall`] for a state table's `Call` by its own `name`,
/// `allowed_in` and `interface`.
macro_rules! table_call {
    ($call:ty) => {
        impl $crate::fmi::export::TableCall for $call {
            fn name(self) -> &'static str {
                <$call>::name(self)
            }
            fn allowed_in(self, state: $crate::fmi::core::ModelState) -> bool {
                <$call>::allowed_in(self, state)
            }
            fn interface(self) -> $crate::fmi::export::Interface {
                <$call>::interface(self)
            }
        }
    };
}
pub(crate) use table_call;

/// One FMI version, as the export layer serves it.
pub trait Version: Sized + 'static {
    /// The state table's functions.
    type Call: TableCall;
    /// The C `fmiXStatus`.
    type CStatus: From<Status> + Copy;
    /// What a version reads off a model's table at instantiation, for its
    /// own functions (FMI 3.0: the value reference of `time`).
    type TableFacts: Send;
    /// What else a version's instance holds (FMI 3.0: the switch of all
    /// logging).
    type Extension: Send;
    /// The FMU-state argument's name in messages (`FMUstate`, `FMUState`).
    const FMU_STATE: &'static str;
    /// The name of the value-reference count in call traces (`nvr`, `nValueReferences`).
    const NVR: &'static str;
    /// The name of the value-reference array (`vr`, `valueReferences`).
    const VRS: &'static str;
    /// The name of the value array (`value`, `values`).
    const VALUES: &'static str;
    /// The instantiation function's name for a model's identity argument (`fmuGUID`, `instantiationToken`).
    const IDENTITY_ARGUMENT: &'static str;
    /// The identity's name in the message that no model has it (`GUID`, `instantiationToken`).
    const IDENTITY: &'static str;
    /// Appended to the refusal of model exchange for a co-simulation-only model.
    const CO_SIMULATION_ONLY_HINT: &'static str;

    /// Visits every model this version's instantiation finds by identity, in
    /// the order of [`Version::identifies`]' index.
    fn for_each_model(visitor: &mut impl Visitor);
    /// True if `wanted` is the identity of `M`, the `index`-th model visited.
    fn identifies<M: ExportedModel>(index: usize, wanted: &str) -> Result<bool, String>;
    /// What this version reads off `M`'s table before the session takes it.
    fn table_facts<M: ExportedModel>(table: &VariableTable<M>) -> Self::TableFacts;
    /// Checks the counts of a get or set call before any memory is touched
    /// or allocated for them; `arrays` is true for the types whose variables
    /// may be arrays sized by a structural parameter.
    fn check_counts(
        inner: &mut dyn Instance,
        facts: &Self::TableFacts,
        call: Self::Call,
        nvr: usize,
        n_values: usize,
        arrays: bool,
    ) -> Result<(), Status>;
    /// The name and this version's type name of the variable `vr`, for messages.
    fn describe(inner: &dyn Instance, facts: &Self::TableFacts, vr: u32) -> Option<(String, &'static str)>;

    /// The rule both versions share: no more value references than the
    /// model has variables (its table's, plus `extra` the version adds, such
    /// as FMI 3.0's `time`), so that a huge count is refused before memory
    /// is touched.
    fn check_reference_count(
        inner: &mut dyn Instance,
        call: Self::Call,
        nvr: usize,
        extra: usize,
    ) -> Result<(), Status> {
        let count = inner.value_count() + extra;
        if nvr > count {
            return Err(inner.fail(&format!(
                "{}: {} = {nvr} is more than the {count} variables of {}",
                call.name(),
                Self::NVR,
                inner.identifier()
            )));
        }
        Ok(())
    }
}
