//! The variable tables are the single source of truth: the committed
//! `modelDescription/` files must equal what the code generates, and every
//! table must be consistent with the FMI rules and with the model itself.

use hexa_airship::fmi::core::{Causality, Kind, Model, Variability, units};
use hexa_airship::fmi::fmi2::Fmi2Description;
use hexa_airship::fmi::fmi3::{Fmi3Description, time_value_reference};
use hexa_airship::fmi::{ClosedLoopFmu, ControllerFmu, PlantFmu, fmi3_only_model_documents, model_documents, ssp};
use std::collections::HashSet;
use std::path::Path;

fn assert_committed(relative: &str, generated: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("modelDescription")
        .join(relative);
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is out of date: run `make descriptions` and commit the result",
        path.display()
    );
}

#[test]
fn committed_model_descriptions_are_up_to_date() {
    for doc in model_documents().unwrap() {
        assert_committed(&format!("{}.xml", doc.identifier), doc.fmi2_xml.as_deref().unwrap());
        assert_committed(&format!("fmi3/{}.xml", doc.identifier), &doc.fmi3_xml);
    }
    for doc in fmi3_only_model_documents().unwrap() {
        assert!(doc.fmi2_xml.is_none(), "{}", doc.identifier);
        assert_committed(&format!("fmi3/{}.xml", doc.identifier), &doc.fmi3_xml);
    }
}

#[test]
fn committed_system_structure_is_up_to_date() {
    let documents = ssp::documents().unwrap();
    assert_committed(&format!("{}.ssd", ssp::SYSTEM_NAME), &documents.ssd);
    assert_committed("ambient.ssv", &documents.ssv);
}

#[test]
fn committed_connections_are_up_to_date() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/connections.json");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == hexa_airship::fmi::models::connections::document_json().unwrap(),
        "{} is out of date: run `make descriptions` and commit the result",
        path.display()
    );
}

fn check_table<M: Model>() {
    let table = M::build_table().unwrap();
    let model = M::new().unwrap();
    let mut names = HashSet::new();
    for (vr, scalar) in table.scalars().iter().enumerate() {
        let v = &table.variables()[scalar.variable];
        let name = v.element_name(scalar.element);
        assert_eq!(table.value_reference(&name), Some(vr as u32), "{name}: found by name");
        assert!(names.insert(name.clone()), "{name}: duplicate name");
        assert!(!v.description.is_empty(), "{name}: no description");
        let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
        match &v.kind {
            Kind::Real {
                attrs,
                starts,
                get,
                set,
            } => {
                let def =
                    units::find(attrs.unit).unwrap_or_else(|| panic!("{name}: unit {} is not defined", attrs.unit));
                if let Some(d) = attrs.display_unit {
                    assert!(def.display.iter().any(|x| x.name == d), "{name}: display unit {d}");
                }
                assert_eq!(!starts.is_empty(), needs_start, "{name}: start value presence");
                assert_eq!(set.is_some(), needs_start, "{name}: setter presence");
                if let Some(&s) = starts.get(scalar.element) {
                    // The XML's start value is what the model holds before any set.
                    let held = get(&model, scalar.element);
                    assert_eq!(
                        held.to_bits(),
                        s.to_bits(),
                        "{name}: start {s} but the model has {held}"
                    );
                    assert!(attrs.contains(s), "{name}: start {s} outside its declared range");
                }
            }
            // A Boolean parameter starts at its start value; a Boolean output (calculated) has none.
            Kind::Boolean { start, get, .. } if v.causality == Causality::Output => {
                assert_eq!(*start, None, "{name}: a calculated output declares no start");
                assert!(!get(&model, scalar.element), "{name}: false before any step");
            }
            Kind::Boolean { start, get, .. } => assert_eq!(Some(get(&model, scalar.element)), *start, "{name}"),
            Kind::String { start, get, .. } => assert_eq!(Some(get(&model)), *start, "{name}"),
            Kind::UInt64 { start, get, .. } => assert_eq!(get(&model), *start, "{name}"),
        }
        if v.causality == Causality::Output {
            let expected = match v.kind {
                Kind::Boolean { .. } => Variability::Discrete,
                _ => Variability::Continuous,
            };
            assert_eq!(v.variability, expected, "{name}");
        } else if scalar.derivative_of.is_none() {
            assert!(
                scalar.depends_on.is_empty(),
                "{name}: only outputs and state derivatives have dependencies"
            );
        }
        let states: HashSet<u32> = table.continuous_states().iter().map(|p| p.state).collect();
        for &d in &scalar.depends_on {
            let (_, known) = table.scalar(d).unwrap();
            assert!(
                known.causality == Causality::Input || states.contains(&d),
                "{name}: depends on {}, neither an input nor a continuous state",
                table.scalar_name(d).unwrap()
            );
        }
    }
    for required in ["r[1]", "r[3]", "omega_cmd[6]"] {
        assert!(names.contains(required), "{required} missing in {}", M::IDENTIFIER);
    }
    // The XML is well-formed, lists every scalar and names its own GUID.
    let description = Fmi2Description::of::<M>(&table).unwrap();
    let mut reader = quick_xml::Reader::from_str(&description.xml);
    let mut scalar_variables = 0;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(quick_xml::events::Event::Start(e)) if e.name().as_ref() == b"ScalarVariable" => scalar_variables += 1,
            Ok(_) => {}
            Err(e) => panic!("{}: malformed XML: {e}", M::IDENTIFIER),
        }
    }
    assert_eq!(scalar_variables, table.scalars().len());
    assert!(description.xml.contains(&format!("guid=\"{}\"", description.guid)));
    // The FMI 3.0 description lists the same scalars under the same value
    // references, and time, the independent variable, after them.
    let fmi3 = Fmi3Description::of::<M>(&table).unwrap();
    let mut reader = quick_xml::Reader::from_str(&fmi3.xml);
    let mut value_references = Vec::new();
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e))
                if matches!(e.name().as_ref(), b"Float64" | b"Boolean" | b"String") =>
            {
                let attribute = |key: &[u8]| {
                    e.try_get_attribute(key)
                        .unwrap()
                        .map(|a| String::from_utf8(a.value.into_owned()).unwrap())
                };
                let vr: u32 = attribute(b"valueReference").unwrap().parse().unwrap();
                let name = attribute(b"name").unwrap();
                let expected = table.scalar_name(vr).unwrap_or_else(|| "time".into());
                assert_eq!(name, expected, "{}: FMI 3.0 value reference {vr}", M::IDENTIFIER);
                value_references.push(vr);
            }
            Ok(_) => {}
            Err(e) => panic!("{}: malformed FMI 3.0 XML: {e}", M::IDENTIFIER),
        }
    }
    let time = time_value_reference(&table);
    assert_eq!(value_references.len(), table.scalars().len() + 1);
    assert!(value_references.contains(&time));
    assert!(fmi3.xml.contains(&format!("instantiationToken=\"{}\"", fmi3.token)));
    assert!(fmi3.xml.contains("causality=\"independent\""));
    assert_ne!(fmi3.token, description.guid);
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

fn guid<M: Model>() -> String {
    Fmi2Description::of::<M>(&M::build_table().unwrap()).unwrap().guid
}

#[test]
fn guids_are_stable_and_distinct() {
    let a = guid::<PlantFmu>();
    assert_eq!(a, guid::<PlantFmu>());
    assert_ne!(a, guid::<ControllerFmu>());
    assert_ne!(a, guid::<ClosedLoopFmu>());
}

#[test]
fn the_guid_is_the_hash_of_the_rendered_description() {
    // Regression (the GUID used to hash a hand-written text that had drifted
    // from the XML): putting the placeholder back must give the same hash.
    use hexa_airship::fmi::core::hash::{GUID_PLACEHOLDER, guid_of};
    for doc in model_documents().unwrap() {
        let fmi2_xml = doc.fmi2_xml.clone().unwrap();
        let start = fmi2_xml.find("guid=\"").unwrap() + 6;
        let end = start + fmi2_xml[start..].find('"').unwrap();
        let stamped = &fmi2_xml[start..end];
        let unstamped = fmi2_xml.replace(stamped, GUID_PLACEHOLDER);
        assert_eq!(guid_of(&unstamped), stamped, "{}", doc.identifier);
        // Any change of the text, e.g. one unit, gives another GUID.
        assert_ne!(guid_of(&unstamped.replacen("unit=\"m\"", "unit=\"s\"", 1)), stamped);
        // The same for the FMI 3.0 instantiation token.
        let start = doc.fmi3_xml.find("instantiationToken=\"").unwrap() + 20;
        let end = start + doc.fmi3_xml[start..].find('"').unwrap();
        let stamped = &doc.fmi3_xml[start..end];
        assert_eq!(
            guid_of(&doc.fmi3_xml.replace(stamped, GUID_PLACEHOLDER)),
            stamped,
            "{}",
            doc.identifier
        );
    }
}
