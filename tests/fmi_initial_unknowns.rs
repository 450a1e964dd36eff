//! `InitialUnknowns` dependencies are sound: perturbing any known (a Real
//! parameter or input) before initialization changes only outputs that
//! declare it (or that declare no list, i.e. depend on all knowns); and
//! where a list is declared, every entry in it is real.

use hexa_airship::fmi::core::{Causality, Kind, Logger, Model, Session, Status};
use hexa_airship::fmi::{ClosedLoopFmu, ControllerFmu, PlantFmu};
use std::collections::HashSet;
use std::sync::Arc;

fn initial_outputs<M: Model>(perturb: Option<(u32, f64)>) -> Vec<f64> {
    let table = Arc::new(M::build_table().unwrap());
    let outputs = output_refs::<M>();
    let mut session = Session::<M>::new(table, Logger::silent()).unwrap_or_else(|(_, message)| panic!("{message}"));
    if let Some((vr, x)) = perturb {
        assert_eq!(
            session.set_real("probe", &[vr], &[x]),
            Status::Ok,
            "setting {vr} to {x}"
        );
    }
    assert_eq!(session.enter_initialization_mode("probe"), Status::Ok);
    let mut values = vec![0.0; outputs.len()];
    assert_eq!(session.get_real("probe", &outputs, &mut values), Status::Ok);
    values
}

/// The Real outputs (the Boolean `thrust_saturated` is false at initialization, whatever the knowns).
fn output_refs<M: Model>() -> Vec<u32> {
    let table = M::build_table().unwrap();
    (0..table.scalars().len() as u32)
        .filter(|&vr| {
            let variable = table.scalar(vr).unwrap().1;
            variable.causality == Causality::Output && matches!(variable.kind, Kind::Real { .. })
        })
        .collect()
}

/// What the probe found.
struct Probe {
    /// (known, output) pairs where the output moved.
    observed: HashSet<(String, String)>,
    /// Declared pairs that did not move.
    declared_not_observed: Vec<(String, String)>,
    declared: usize,
}

fn probe<M: Model>() -> Probe {
    let table = M::build_table().unwrap();
    let baseline = initial_outputs::<M>(None);
    let outputs = output_refs::<M>();
    let mut result = Probe {
        observed: HashSet::new(),
        declared_not_observed: Vec::new(),
        declared: 0,
    };
    for (known_vr, scalar) in table.scalars().iter().enumerate() {
        let variable = &table.variables()[scalar.variable];
        let Kind::Real { starts, .. } = &variable.kind else {
            continue;
        };
        let Some(&start) = starts.get(scalar.element) else {
            continue;
        };
        let known = variable.element_name(scalar.element);
        // A small change inside the declared range.
        let nudged = if start == 0.0 { 1e-3 } else { start * (1.0 + 1e-3) };
        let perturbed = initial_outputs::<M>(Some((known_vr as u32, nudged)));
        for ((&vr, before), after) in outputs.iter().zip(&baseline).zip(&perturbed) {
            let (output_scalar, _) = table.scalar(vr).unwrap();
            let output = table.scalar_name(vr).unwrap();
            let list = output_scalar.initial_depends_on.as_ref();
            let listed = list.is_none_or(|d| d.contains(&(known_vr as u32)));
            if after.to_bits() != before.to_bits() {
                assert!(
                    listed,
                    "{}: {known} changes {output} at initialization but is not declared",
                    M::IDENTIFIER
                );
                result.observed.insert((known.clone(), output.clone()));
            }
            if list.is_some_and(|d| d.contains(&(known_vr as u32))) {
                result.declared += 1;
                if after.to_bits() == before.to_bits() {
                    result.declared_not_observed.push((known.clone(), output));
                }
            }
        }
    }
    result
}

#[test]
fn plant_initial_dependencies_are_sound_and_tight() {
    let p = probe::<PlantFmu>();
    println!(
        "plant: {} observed dependencies, {} declared",
        p.observed.len(),
        p.declared
    );
    assert!(p.declared > 50, "{}", p.declared);
    assert_eq!(p.declared_not_observed, Vec::<(String, String)>::new());
    assert_eq!(p.observed.len(), p.declared);
}

#[test]
fn closed_loop_initial_dependencies_are_sound_and_tight_where_declared() {
    let p = probe::<ClosedLoopFmu>();
    println!(
        "closed loop: {} observed, {} declared (commands: all knowns)",
        p.observed.len(),
        p.declared
    );
    assert_eq!(p.declared_not_observed, Vec::<(String, String)>::new());
    // The undeclared (all-knowns) commands do move with the design model.
    for (known, output) in [
        ("m_t", "F_cmd"),
        ("T_nom", "F_cmd"),
        ("k_f", "omega_cmd[1]"),
        ("V", "omega_cmd[1]"),
    ] {
        assert!(
            p.observed.contains(&(known.into(), output.into())),
            "{known} -> {output}"
        );
    }
}

#[test]
fn controller_initial_outputs_depend_on_its_design_model() {
    let p = probe::<ControllerFmu>();
    // Level, at rest on its reference: the commands are the design hover,
    // which moves with the design mass, volume, gas constants and ambient.
    for (known, output) in [
        ("m_t", "F_cmd"),
        ("V", "F_cmd"),
        ("T_nom", "F_cmd"),
        ("p_nom", "omega_cmd[3]"),
        ("k_f", "omega_cmd[1]"),
        ("r[3]", "F_cmd"),
    ] {
        assert!(
            p.observed.contains(&(known.into(), output.into())),
            "{known} -> {output}"
        );
    }
    // ...and not with a gain that multiplies a zero error.
    assert!(!p.observed.contains(&("K2[1]".into(), "F_cmd".into())));
}
