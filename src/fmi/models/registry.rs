//! The one list of this binary's models. A binding or a tool that needs to
//! do something for every model (find the one a GUID names, write every
//! model description) gives a [`Visitor`] to [`for_each_model`].
//!
//! The product models are [`for_each_model`]'s: they have a committed model
//! description and an `.fmu` in `target/fmu/`. A bench model
//! ([`for_each_bench_model`], the pass-through baseline) lives in the same
//! binary so that it is served by the same entry points, and a master can
//! instantiate it by its GUID ([`for_each_instantiable_model`]), but it is
//! packaged only by `make bench-fmus`, into `target/fmu/bench/`. The
//! FMI 3.0-only models ([`for_each_fmi3_only_model`], the ensemble) are
//! found by `fmi3Instantiate*` only.

use super::{ClosedLoopFmu, ControllerFmu, EnsembleFmu, PassThroughFmu, PlantFmu};
use crate::fmi::core::{ExchangeInstance, ExportedModel, Session};

/// Something done for each model type.
pub trait Visitor {
    /// Called once per model, in [`for_each_model`]'s order.
    fn visit<M: ExportedModel>(&mut self);
}

/// The plant is the one model with continuous states: its sessions serve
/// model exchange too.
impl ExportedModel for PlantFmu {
    fn exchange_view(session: &mut Session<Self>) -> Option<&mut dyn ExchangeInstance> {
        Some(session)
    }
}
impl ExportedModel for ControllerFmu {}
impl ExportedModel for ClosedLoopFmu {}
impl ExportedModel for EnsembleFmu {}
impl ExportedModel for PassThroughFmu {}

/// Visits the plant, the controller and the closed loop, in that order.
pub fn for_each_model(visitor: &mut impl Visitor) {
    visitor.visit::<PlantFmu>();
    visitor.visit::<ControllerFmu>();
    visitor.visit::<ClosedLoopFmu>();
}

/// Visits the product models that exist in FMI 3.0 only (arrays sized by a
/// structural parameter, which FMI 2.0 cannot describe): the ensemble. They
/// have a committed FMI 3.0 description and a `.fmu` in `target/fmu/fmi3/`.
pub fn for_each_fmi3_only_model(visitor: &mut impl Visitor) {
    visitor.visit::<EnsembleFmu>();
}

/// Visits every model `fmi3Instantiate*` can find by instantiation token:
/// those of [`for_each_instantiable_model`] and the FMI 3.0-only ones.
pub fn for_each_fmi3_instantiable_model(visitor: &mut impl Visitor) {
    for_each_instantiable_model(visitor);
    for_each_fmi3_only_model(visitor);
}

/// Visits the models built for benchmarks only: the pass-through baseline.
pub fn for_each_bench_model(visitor: &mut impl Visitor) {
    visitor.visit::<PassThroughFmu>();
}

/// How many models [`for_each_instantiable_model`] visits: the size of the
/// bindings' GUID caches (see `core::identity_cache`; a model beyond it is
/// still found, only without the cache).
pub const INSTANTIABLE_MODELS: usize = 4;

/// How many models [`for_each_fmi3_instantiable_model`] visits: the size of
/// the FMI 3.0 binding's token cache.
pub const FMI3_INSTANTIABLE_MODELS: usize = INSTANTIABLE_MODELS + 1;

/// Visits every model `fmiInstantiate` can find by GUID: the product models,
/// then the bench models.
pub fn for_each_instantiable_model(visitor: &mut impl Visitor) {
    for_each_model(visitor);
    for_each_bench_model(visitor);
}

/// The model identifiers, in [`for_each_model`]'s order.
pub fn identifiers() -> Vec<&'static str> {
    struct Names(Vec<&'static str>);
    impl Visitor for Names {
        fn visit<M: ExportedModel>(&mut self) {
            self.0.push(M::IDENTIFIER);
        }
    }
    let mut names = Names(Vec::new());
    for_each_model(&mut names);
    names.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_guid_caches_have_a_cell_per_instantiable_model() {
        struct Count(usize);
        impl Visitor for Count {
            fn visit<M: ExportedModel>(&mut self) {
                self.0 += 1;
            }
        }
        let mut count = Count(0);
        for_each_instantiable_model(&mut count);
        assert_eq!(count.0, INSTANTIABLE_MODELS);
        let mut count = Count(0);
        for_each_fmi3_instantiable_model(&mut count);
        assert_eq!(count.0, FMI3_INSTANTIABLE_MODELS);
    }

    #[test]
    fn three_models_with_distinct_identifiers() {
        assert_eq!(
            super::identifiers(),
            ["HexaAirshipPlant", "HexaAirshipController", "HexaAirship"]
        );
    }
}
