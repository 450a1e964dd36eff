//! [`Fmi3`]: FMI 3.0 as the export layer serves it: its C status, its state
//! table, the spelling of its arguments, the instantiation token it finds a
//! model by, and how it counts values: `nValues` beside `nValueReferences`,
//! `time` as a variable, and arrays sized by structural parameters.

use super::model_description::{Fmi3Description, time_value_reference};
use super::state_table::Call;
use super::types::Fmi3Status;
use crate::fmi::core::identity_cache::IdentityCells;
use crate::fmi::core::{ExportedModel, Instance, Status, VariableTable};
use crate::fmi::export::Version;
use crate::fmi::export::handle::Handle;
use crate::fmi::models::registry::{FMI3_INSTANTIABLE_MODELS, Visitor, for_each_fmi3_instantiable_model};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// FMI 3.0.
pub struct Fmi3;

/// What the master's `fmi3Instance` points to.
pub type Fmi3Instance = Handle<Fmi3>;

/// The FMI 3.0 instantiation token of each instantiable model, filled on
/// first use (why this is not mutable state: see
/// [`crate::fmi::core::identity_cache`]).
static FMI3_TOKENS: IdentityCells<FMI3_INSTANTIABLE_MODELS> = IdentityCells::new();

impl Version for Fmi3 {
    type Call = Call;
    type CStatus = Fmi3Status;
    /// The value reference of `time`, the independent variable.
    type TableFacts = u32;
    /// FMI 3.0's switch of all logging (`loggingOn`, `fmi3SetDebugLogging`).
    type Extension = Arc<AtomicBool>;
    const FMU_STATE: &'static str = "FMUState";
    const NVR: &'static str = "nValueReferences";
    const VRS: &'static str = "valueReferences";
    const VALUES: &'static str = "values";
    const IDENTITY_ARGUMENT: &'static str = "instantiationToken";
    const IDENTITY: &'static str = "instantiationToken";
    const CO_SIMULATION_ONLY_HINT: &'static str = "";

    fn for_each_model(visitor: &mut impl Visitor) {
        for_each_fmi3_instantiable_model(visitor);
    }

    fn identifies<M: ExportedModel>(index: usize, wanted: &str) -> Result<bool, String> {
        FMI3_TOKENS.matches(
            index,
            wanted,
            || Ok(Fmi3Description::of::<M>(&M::build_table()?)?.token),
        )
    }

    fn table_facts<M: ExportedModel>(table: &VariableTable<M>) -> u32 {
        time_value_reference(table)
    }

    /// `nvr` may not be more than the model has variables (and `time`); for
    /// a model whose value references each name one value (every model but
    /// the ensemble, and every type but Float64 and Boolean), `nValues` must
    /// equal `nvr`. The values of a model with sized arrays are counted by
    /// `check_array_counts`.
    fn check_counts(
        inner: &mut dyn Instance,
        _: &u32,
        call: Call,
        nvr: usize,
        n_values: usize,
        arrays: bool,
    ) -> Result<(), Status> {
        Self::check_reference_count(inner, call, nvr, 1)?; // and `time`
        if nvr == n_values || (arrays && inner.has_sized_arrays()) {
            Ok(())
        } else {
            Err(inner.fail(&format!(
                "{}: nValues = {n_values}, but the {nvr} value references name {nvr} values (each of them one value)",
                call.name()
            )))
        }
    }

    /// The FMI 3.0 type name: `Float64` for a Real, and `time` is one.
    fn describe(inner: &dyn Instance, &time: &u32, vr: u32) -> Option<(String, &'static str)> {
        if vr == time {
            return Some(("time".to_owned(), "Float64"));
        }
        inner.describe(vr).map(|(name, kind)| {
            let kind = match kind {
                "Real" => "Float64",
                other => other,
            };
            (name, kind)
        })
    }
}

/// For a model with sized arrays: `nValues` must be the number of values
/// the value references stand for now (an array's rows times columns,
/// FMI 3.0 section 2.2.6.4), checked before `values` is read or written.
pub(super) fn check_array_counts(
    inst: &mut Fmi3Instance,
    call: Call,
    vrs: &[u32],
    n_values: usize,
) -> Result<(), Status> {
    let time = inst.facts;
    let mut named = 0usize;
    for &vr in vrs {
        named = named.saturating_add(if vr == time {
            1
        } else {
            match inst.inner.values_named(&[vr]) {
                Ok(n) => n,
                Err(vr) => return Err(inst.fail(call, &format!("unknown value reference {vr}"))),
            }
        });
    }
    if named == n_values {
        Ok(())
    } else {
        Err(inst.fail(
            call,
            &format!(
                "nValues = {n_values}, but the {} value references stand for {named} values now (an array counts rows x columns; N is set in Configuration Mode)",
                vrs.len()
            ),
        ))
    }
}
