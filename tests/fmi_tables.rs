//! The variable tables are the single source of truth: the committed
//! `modelDescription/` files must equal what the code generates, and every
//! table must be consistent with FMI 2.0's rules and with the model itself.

use hexa_airship::fmi::model_description::ModelMeta;
use hexa_airship::fmi::table::{Causality, Kind, Variability};
use hexa_airship::fmi::{ClosedLoopFmu, ControllerFmu, FmuModel, PlantFmu, model_descriptions, units};
use std::collections::HashSet;
use std::path::Path;

#[test]
fn committed_model_descriptions_are_up_to_date() {
    for (id, xml) in model_descriptions() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("modelDescription")
            .join(format!("{id}.xml"));
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == xml,
            "{} is out of date: run `make descriptions` and commit the result",
            path.display()
        );
    }
}

fn check_table<M: FmuModel>() {
    let meta = ModelMeta::<M>::new();
    let model = M::new().unwrap();
    let mut names = HashSet::new();
    for (i, v) in meta.table.variables().iter().enumerate() {
        assert_eq!(
            v.value_reference as usize, i,
            "{}: value references are positions",
            v.name
        );
        assert!(names.insert(v.name.clone()), "{}: duplicate name", v.name);
        assert!(!v.description.is_empty(), "{}: no description", v.name);
        let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
        match &v.kind {
            Kind::Real {
                unit,
                start,
                get,
                set,
                display_unit,
                ..
            } => {
                let def = units::find(unit).unwrap_or_else(|| panic!("{}: unit {unit} is not defined", v.name));
                if let Some(d) = display_unit {
                    assert!(
                        def.display.iter().any(|x| x.name == *d),
                        "{}: display unit {d} not defined for {unit}",
                        v.name
                    );
                }
                assert_eq!(start.is_some(), needs_start, "{}: start value presence", v.name);
                assert_eq!(set.is_some(), needs_start, "{}: setter presence", v.name);
                if let Some(s) = start {
                    // The XML's start value is what the model holds before any set.
                    assert_eq!(
                        get(&model).to_bits(),
                        s.to_bits(),
                        "{}: start {s} but the model has {}",
                        v.name,
                        get(&model)
                    );
                }
            }
            Kind::Boolean { start, get, .. } => assert_eq!(Some(get(&model)), *start, "{}", v.name),
            Kind::String { start, .. } => assert!(start.is_some(), "{}", v.name),
        }
        if v.causality == Causality::Output {
            assert_eq!(v.variability, Variability::Continuous, "{}", v.name);
        } else {
            assert!(v.depends_on.is_empty(), "{}: only outputs have dependencies", v.name);
        }
        for &d in &v.depends_on {
            assert_eq!(
                meta.table.get(d).map(|x| x.causality),
                Some(Causality::Input),
                "{}: depends on a non-input",
                v.name
            );
        }
    }
    for required in ["r[1]", "r[3]", "omega_cmd[6]"] {
        assert!(
            names.contains(required),
            "{required} missing in {}",
            M::MODEL_IDENTIFIER
        );
    }
    // The XML is well-formed and names the GUID.
    let xml = meta.xml();
    let mut reader = quick_xml::Reader::from_str(&xml);
    let mut scalar_variables = 0;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(quick_xml::events::Event::Start(e)) if e.name().as_ref() == b"ScalarVariable" => scalar_variables += 1,
            Ok(_) => {}
            Err(e) => panic!("{}: malformed XML: {e}", M::MODEL_IDENTIFIER),
        }
    }
    assert_eq!(scalar_variables, meta.table.variables().len());
    assert!(xml.contains(&format!("guid=\"{}\"", meta.guid)));
}

#[test]
fn plant_table_is_consistent() {
    check_table::<PlantFmu>();
}

#[test]
fn controller_table_is_consistent() {
    check_table::<ControllerFmu>();
}

#[test]
fn closed_loop_table_is_consistent() {
    check_table::<ClosedLoopFmu>();
}

#[test]
fn guids_are_stable_and_distinct() {
    let a = ModelMeta::<PlantFmu>::new().guid;
    assert_eq!(a, ModelMeta::<PlantFmu>::new().guid);
    assert_ne!(a, ModelMeta::<ControllerFmu>::new().guid);
    assert_ne!(a, ModelMeta::<ClosedLoopFmu>::new().guid);
}
