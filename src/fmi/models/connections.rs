//! The plant-controller coupling, declared once: which output of which model
//! feeds which input of the other. The SSP of the pair and the Python
//! co-simulation master are generated from this list.

use super::{ControllerFmu, PlantFmu};
use crate::fmi::core::Model;

/// One connection: `from_model.from_variable -> to_model.to_variable`
/// (structured scalar names, as in the FMI 2.0 model descriptions).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Connection {
    /// Model identifier of the source.
    pub from_model: &'static str,
    /// Output of the source.
    pub from_variable: String,
    /// Model identifier of the destination.
    pub to_model: &'static str,
    /// Input of the destination.
    pub to_variable: String,
}

fn vector(name: &str, n: usize) -> impl Iterator<Item = String> + '_ {
    (1..=n).map(move |i| format!("{name}[{i}]"))
}

/// The plant's measured state to the controller (`r`, `v`, `q`, `Omega`,
/// same names on both sides), then the controller's rotor commands to the
/// plant (`omega_cmd`). A master exchanges them in this order: read the
/// plant, set the controller, read the controller (its outputs depend
/// directly on these inputs), set the plant, then step both.
pub fn plant_controller() -> Vec<Connection> {
    let measured = vector("r", 3)
        .chain(vector("v", 3))
        .chain(vector("q", 4))
        .chain(vector("Omega", 3));
    let to_controller = measured.map(|name| Connection {
        from_model: PlantFmu::IDENTIFIER,
        from_variable: name.clone(),
        to_model: ControllerFmu::IDENTIFIER,
        to_variable: name,
    });
    let to_plant = vector("omega_cmd", 6).map(|name| Connection {
        from_model: ControllerFmu::IDENTIFIER,
        from_variable: name.clone(),
        to_model: PlantFmu::IDENTIFIER,
        to_variable: name,
    });
    to_controller.chain(to_plant).collect()
}

/// The model identifiers of the pair: the plant, then the controller.
pub fn models() -> [&'static str; 2] {
    [PlantFmu::IDENTIFIER, ControllerFmu::IDENTIFIER]
}

/// The connections as the JSON file packaging writes
/// (`modelDescription/connections.json`, and beside the FMUs), which the
/// Python masters, the importer tests and the Rust `fmi` crate test read:
/// `{"instances": {"plant": id, "controller": id}, "connections":
/// [{"from": [instance, variable], "to": [instance, variable]}, ...]}`.
pub fn document_json() -> Result<String, String> {
    let instance = |model: &str| {
        if model == PlantFmu::IDENTIFIER {
            "plant"
        } else {
            "controller"
        }
    };
    let connections: Vec<serde_json::Value> = plant_controller()
        .iter()
        .map(|c| {
            serde_json::json!({
                "from": [instance(c.from_model), c.from_variable],
                "to": [instance(c.to_model), c.to_variable],
            })
        })
        .collect();
    let document = serde_json::json!({
        "about": "The plant <-> controller connections of the coupled pair, generated from src/fmi/models/connections.rs: each entry connects an output (from) to an input (to), as [instance, variable]. Exchange them in this order at every communication point, then step both.",
        "instances": {"plant": PlantFmu::IDENTIFIER, "controller": ControllerFmu::IDENTIFIER},
        "connections": connections,
    });
    serde_json::to_string_pretty(&document)
        .map(|text| text + "\n")
        .map_err(|e| format!("cannot write the connections: {e}"))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;
    use crate::fmi::core::{Causality, Kind, VariableTable};

    fn attrs<M: Model>(table: &VariableTable<M>, name: &str) -> (Causality, &'static str) {
        let vr = table
            .value_reference(name)
            .unwrap_or_else(|| panic!("{} has no {name}", M::IDENTIFIER));
        let (_, v) = table.scalar(vr).unwrap();
        let Kind::Real { attrs, .. } = &v.kind else {
            panic!("{name} is not a Real")
        };
        (v.causality, attrs.unit)
    }

    #[test]
    fn every_connection_joins_an_output_to_an_input_of_the_same_unit() {
        let plant = PlantFmu::build_table().unwrap();
        let controller = ControllerFmu::build_table().unwrap();
        let connections = plant_controller();
        assert_eq!(connections.len(), 13 + 6);
        let mut inputs = std::collections::HashSet::new();
        for c in &connections {
            let (from, to) = if c.from_model == PlantFmu::IDENTIFIER {
                (attrs(&plant, &c.from_variable), attrs(&controller, &c.to_variable))
            } else {
                (attrs(&controller, &c.from_variable), attrs(&plant, &c.to_variable))
            };
            assert_eq!(from.0, Causality::Output, "{c:?}");
            assert_eq!(to.0, Causality::Input, "{c:?}");
            assert_eq!(from.1, to.1, "units of {c:?}");
            assert!(
                inputs.insert((c.to_model, c.to_variable.clone())),
                "{c:?} feeds an input twice"
            );
        }
        // Every rotor command input of the plant is fed.
        assert!((1..=6).all(|i| inputs.contains(&(PlantFmu::IDENTIFIER, format!("omega_cmd[{i}]")))));
    }
}
