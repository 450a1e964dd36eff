//! `InitialUnknowns` dependencies are sound: perturbing any known (a Real
//! parameter or input) before initialization changes only outputs that declare
//! it (or that declare no list, i.e. depend on all knowns).

use hexa_airship::fmi::abi::Fmi2Status;
use hexa_airship::fmi::instance::{Component, Instance};
use hexa_airship::fmi::logging::Logger;
use hexa_airship::fmi::model_description::ModelMeta;
use hexa_airship::fmi::table::{Causality, Kind};
use hexa_airship::fmi::{ClosedLoopFmu, ControllerFmu, FmuModel, PlantFmu};

fn initial_outputs<M: FmuModel>(perturb: Option<(u32, f64)>) -> Vec<f64> {
    let mut instance = Instance::<M>::new(
        Logger::new(None, std::ptr::null_mut(), "probe", false),
        ModelMeta::<M>::new(),
    )
    .unwrap_or_else(|(_, message)| panic!("{message}"));
    if let Some((vr, x)) = perturb {
        assert_eq!(
            instance.set_real(&[vr], &[x]),
            Fmi2Status::Ok,
            "setting value reference {vr} to {x}"
        );
    }
    assert_eq!(instance.enter_initialization_mode(), Fmi2Status::Ok);
    let outputs = output_refs::<M>();
    let mut values = vec![0.0; outputs.len()];
    assert_eq!(instance.get_real(&outputs, &mut values), Fmi2Status::Ok);
    values
}

fn output_refs<M: FmuModel>() -> Vec<u32> {
    let meta = ModelMeta::<M>::new();
    meta.table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.value_reference)
        .collect()
}

fn check_soundness<M: FmuModel>() -> (usize, usize) {
    let meta = ModelMeta::<M>::new();
    let baseline = initial_outputs::<M>(None);
    let outputs = output_refs::<M>();
    let (mut observed, mut declared) = (0, 0);
    for known in meta.table.variables() {
        let Kind::Real { start: Some(start), .. } = &known.kind else {
            continue;
        };
        let perturbed = initial_outputs::<M>(Some((known.value_reference, start * (1.0 + 1e-3) + 1e-3)));
        for ((vr, before), after) in outputs.iter().zip(&baseline).zip(&perturbed) {
            let output = meta.table.get(*vr).unwrap();
            let listed = output
                .initial_depends_on
                .as_ref()
                .is_none_or(|d| d.contains(&known.value_reference));
            if after.to_bits() != before.to_bits() {
                observed += 1;
                assert!(
                    listed,
                    "{}: {} changes {} at initialization but is not declared",
                    M::MODEL_IDENTIFIER,
                    known.name,
                    output.name
                );
            }
            if output
                .initial_depends_on
                .as_ref()
                .is_some_and(|d| d.contains(&known.value_reference))
            {
                declared += 1;
                if after.to_bits() == before.to_bits() {
                    println!(
                        "{}: declared but not observed: {} -> {}",
                        M::MODEL_IDENTIFIER,
                        known.name,
                        output.name
                    );
                }
            }
        }
    }
    (observed, declared)
}

#[test]
fn plant_initial_dependencies_are_sound_and_tight() {
    let (observed, declared) = check_soundness::<PlantFmu>();
    println!("plant: {observed} observed dependencies, {declared} declared");
    // Every declared dependency is real: the declarations are as tight as the probe sees.
    assert_eq!(observed, declared);
}

#[test]
fn closed_loop_initial_dependencies_are_sound() {
    let (observed, declared) = check_soundness::<ClosedLoopFmu>();
    println!("closed loop: {observed} observed dependencies, {declared} declared (commands: all knowns)");
    assert!(observed >= declared);
}

#[test]
fn controller_initial_dependencies_are_sound() {
    let (observed, _) = check_soundness::<ControllerFmu>();
    assert!(observed > 0);
}
