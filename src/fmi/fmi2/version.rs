//! [`Fmi2`]: FMI 2.0 as the export layer serves it: its C status, its state
//! table, the spelling of its arguments, its value counts (one value per
//! value reference) and the GUID it finds a model by.

use super::model_description::Fmi2Description;
use super::state_table::Call;
use super::types::Fmi2Status;
use crate::fmi::core::identity_cache::IdentityCells;
use crate::fmi::core::{ExportedModel, Instance, Status, VariableTable};
use crate::fmi::export::Version;
use crate::fmi::export::handle::Handle;
use crate::fmi::models::registry::{INSTANTIABLE_MODELS, Visitor, for_each_instantiable_model};

/// FMI 2.0.
pub struct Fmi2;

/// What the master's `fmi2Component` points to.
pub type Fmi2Instance = Handle<Fmi2>;

/// The FMI 2.0 GUID of each instantiable model, filled on first use (why
/// this is not mutable state: see [`crate::fmi::core::identity_cache`]).
static FMI2_GUIDS: IdentityCells<INSTANTIABLE_MODELS> = IdentityCells::new();

impl Version for Fmi2 {
    type Call = Call;
    type CStatus = Fmi2Status;
    type TableFacts = ();
    type Extension = ();
    const FMU_STATE: &'static str = "FMUstate";
    const NVR: &'static str = "nvr";
    const VRS: &'static str = "vr";
    const VALUES: &'static str = "value";
    const IDENTITY_ARGUMENT: &'static str = "fmuGUID";
    const IDENTITY: &'static str = "GUID";
    const CO_SIMULATION_ONLY_HINT: &'static str = " (fmuType must be fmi2CoSimulation)";

    fn for_each_model(visitor: &mut impl Visitor) {
        for_each_instantiable_model(visitor);
    }

    fn identifies<M: ExportedModel>(index: usize, wanted: &str) -> Result<bool, String> {
        FMI2_GUIDS.matches(index, wanted, || Ok(Fmi2Description::of::<M>(&M::build_table()?)?.guid))
    }

    fn table_facts<M: ExportedModel>(_: &VariableTable<M>) {}

    /// Refuses a count of values larger than the model has variables
    /// (FMI 2.0 has no `nValues`: each value reference is one value).
    fn check_counts(
        inner: &mut dyn Instance,
        _: &(),
        call: Call,
        nvr: usize,
        _n_values: usize,
        _arrays: bool,
    ) -> Result<(), Status> {
        Self::check_reference_count(inner, call, nvr, 0)
    }

    fn describe(inner: &dyn Instance, _: &(), vr: u32) -> Option<(String, &'static str)> {
        inner.describe(vr)
    }
}
