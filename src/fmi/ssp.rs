//! The SSP 1.0 system structure of the plant + controller pair,
//! `HexaAirship.ssp`: `SystemStructure.ssd` (the two FMI 2.0 FMUs as
//! components, the connections of [`super::models::connections`], every one
//! naming its start and end element, and the OSP fixed-step algorithm
//! libcosim reads) and a parameter set for the plant's ambient (`.ssv`),
//! written with serde + quick-xml like the model descriptions.
//!
//! Layout of the archive: `SystemStructure.ssd`, `resources/<model>.fmu`,
//! `resources/ambient.ssv`.

use super::core::unit_xml::BaseUnit;
use super::core::{Causality, Kind, Model, VariableTable, units};
use super::models::connections::{self, Connection};
use super::{ControllerFmu, PlantFmu};
use serde::Serialize;
use std::collections::BTreeSet;

/// Name of the system and of the archive (`HexaAirship.ssp`).
pub const SYSTEM_NAME: &str = "HexaAirship";
/// Path of the parameter set inside the archive.
pub const PARAMETER_SET_SOURCE: &str = "resources/ambient.ssv";
/// Name of the parameter set (libcosim applies the first one of a component;
/// ecos applies it when `init(parameter_set = "ambient")` names it).
pub const PARAMETER_SET_NAME: &str = "ambient";
/// The plant's parameters the set holds.
pub const AMBIENT_PARAMETERS: [&str; 2] = ["T_amb", "p_amb"];
/// The OSP base step, s: the controller's sample period and the plant's
/// RK4 step (an SSP master delays the commands by one step, and so coupled the
/// loop fails from 6 ms: docs/importers.md, "Coupling order and the largest step").
pub const BASE_STEP_S: f64 = 1e-3;

const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// The instance name of a model in the system (as in `connections.json`).
pub fn instance_name(model: &str) -> &'static str {
    if model == PlantFmu::IDENTIFIER {
        "plant"
    } else {
        "controller"
    }
}

/// The path of a model's FMU inside the archive.
pub fn fmu_source(model: &str) -> String {
    format!("resources/{model}.fmu")
}

/// The two files of the SSP that are text.
pub struct SspDocuments {
    /// `SystemStructure.ssd`.
    pub ssd: String,
    /// The parameter set, [`PARAMETER_SET_SOURCE`].
    pub ssv: String,
}

#[derive(Serialize)]
#[serde(rename = "ssd:SystemStructureDescription")]
struct Ssd {
    #[serde(rename = "@xmlns:ssd")]
    xmlns_ssd: &'static str,
    #[serde(rename = "@xmlns:ssc")]
    xmlns_ssc: &'static str,
    #[serde(rename = "@xmlns:osp")]
    xmlns_osp: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "ssd:System")]
    system: System,
    #[serde(rename = "ssd:Units")]
    units: Units,
    #[serde(rename = "ssd:DefaultExperiment")]
    default_experiment: DefaultExperiment,
}

#[derive(Serialize)]
struct System {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "ssd:Elements")]
    elements: Elements,
    #[serde(rename = "ssd:Connections")]
    connections: Connections,
}

#[derive(Serialize)]
struct Elements {
    #[serde(rename = "ssd:Component")]
    components: Vec<Component>,
}

#[derive(Serialize)]
struct Component {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: Connectors,
    #[serde(rename = "ssd:ParameterBindings", skip_serializing_if = "Option::is_none")]
    parameter_bindings: Option<ParameterBindings>,
}

#[derive(Serialize)]
struct Connectors {
    #[serde(rename = "ssd:Connector")]
    connectors: Vec<Connector>,
}

#[derive(Serialize)]
struct Connector {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: &'static str,
    #[serde(rename = "ssc:Real")]
    real: RealType,
}

#[derive(Serialize)]
struct RealType {
    #[serde(rename = "@unit")]
    unit: &'static str,
}

#[derive(Serialize)]
struct ParameterBindings {
    #[serde(rename = "ssd:ParameterBinding")]
    binding: ParameterBinding,
}

#[derive(Serialize)]
struct ParameterBinding {
    #[serde(rename = "@source")]
    source: &'static str,
}

#[derive(Serialize)]
struct Connections {
    #[serde(rename = "ssd:Connection")]
    connections: Vec<ConnectionXml>,
}

#[derive(Serialize)]
struct ConnectionXml {
    #[serde(rename = "@startElement")]
    start_element: &'static str,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: &'static str,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

#[derive(Serialize)]
struct Units {
    #[serde(rename = "ssc:Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "ssc:BaseUnit")]
    base_unit: BaseUnit,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "ssd:Annotations")]
    annotations: Annotations,
}

#[derive(Serialize)]
struct Annotations {
    #[serde(rename = "ssc:Annotation")]
    annotation: Annotation,
}

#[derive(Serialize)]
struct Annotation {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "osp:Algorithm")]
    algorithm: Algorithm,
}

#[derive(Serialize)]
struct Algorithm {
    #[serde(rename = "osp:FixedStepAlgorithm")]
    fixed_step: FixedStep,
}

#[derive(Serialize)]
struct FixedStep {
    #[serde(rename = "@baseStepSize")]
    base_step_size: f64,
}

#[derive(Serialize)]
#[serde(rename = "ssv:ParameterSet")]
struct Ssv {
    #[serde(rename = "@xmlns:ssv")]
    xmlns_ssv: &'static str,
    #[serde(rename = "@xmlns:ssc")]
    xmlns_ssc: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "ssv:Parameters")]
    parameters: Parameters,
    #[serde(rename = "ssv:Units")]
    units: Units,
}

#[derive(Serialize)]
struct Parameters {
    #[serde(rename = "ssv:Parameter")]
    parameters: Vec<Parameter>,
}

#[derive(Serialize)]
struct Parameter {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "ssv:Real")]
    real: RealValue,
}

#[derive(Serialize)]
struct RealValue {
    #[serde(rename = "@value")]
    value: f64,
    #[serde(rename = "@unit")]
    unit: &'static str,
}

/// Unit and, for a parameter, start value of the Real scalar `name`.
fn real<M: Model>(table: &VariableTable<M>, name: &str) -> Result<(&'static str, Option<f64>, Causality), String> {
    let vr = table
        .value_reference(name)
        .ok_or_else(|| format!("{} has no variable {name}", M::IDENTIFIER))?;
    match table.scalar(vr) {
        Some((
            s,
            variable @ crate::fmi::core::Variable {
                kind: Kind::Real { attrs, starts, .. },
                ..
            },
        )) => Ok((attrs.unit, starts.get(s.element).copied(), variable.causality)),
        _ => Err(format!("{}: {name} is not a Real", M::IDENTIFIER)),
    }
}

fn connector_kind(causality: Causality) -> Result<&'static str, String> {
    match causality {
        Causality::Input => Ok("input"),
        Causality::Output => Ok("output"),
        Causality::Parameter => Ok("parameter"),
        other => Err(format!("no SSP connector for a {} variable", other.as_str())),
    }
}

fn units_xml(used: &BTreeSet<&str>) -> Units {
    Units {
        units: units::UNITS
            .iter()
            .filter(|u| used.contains(u.name))
            .map(|u| Unit {
                name: u.name,
                base_unit: BaseUnit::of(u),
            })
            .collect(),
    }
}

fn xml(root: &impl Serialize, what: &str) -> Result<String, String> {
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    root.serialize(serializer)
        .map_err(|e| format!("cannot write {what}: {e}"))?;
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}

/// The connectors of one component: every variable a connection names on
/// it, in the connections' order, and the ambient parameters of the plant.
fn connectors<M: Model>(
    table: &VariableTable<M>,
    connections: &[Connection],
    used_units: &mut BTreeSet<&'static str>,
) -> Result<Vec<Connector>, String> {
    let mut names: Vec<&str> = Vec::new();
    for c in connections {
        for (model, variable) in [(c.from_model, &c.from_variable), (c.to_model, &c.to_variable)] {
            if model == M::IDENTIFIER && !names.contains(&variable.as_str()) {
                names.push(variable);
            }
        }
    }
    if M::IDENTIFIER == PlantFmu::IDENTIFIER {
        names.extend(AMBIENT_PARAMETERS);
    }
    names
        .into_iter()
        .map(|name| {
            let (unit, _, causality) = real(table, name)?;
            used_units.insert(unit);
            Ok(Connector {
                name: name.to_owned(),
                kind: connector_kind(causality)?,
                real: RealType { unit },
            })
        })
        .collect()
}

/// The SSD and the parameter set (at the plant's start values: the nominal
/// ambient; edit `ambient.ssv` to fly another).
pub fn documents() -> Result<SspDocuments, String> {
    let plant = PlantFmu::build_table()?;
    let controller = ControllerFmu::build_table()?;
    let connections = connections::plant_controller();
    let mut used_units = BTreeSet::new();
    let components = vec![
        Component {
            name: instance_name(PlantFmu::IDENTIFIER),
            kind: "application/x-fmu-sharedlibrary",
            source: fmu_source(PlantFmu::IDENTIFIER),
            connectors: Connectors {
                connectors: connectors(&plant, &connections, &mut used_units)?,
            },
            parameter_bindings: Some(ParameterBindings {
                binding: ParameterBinding {
                    source: PARAMETER_SET_SOURCE,
                },
            }),
        },
        Component {
            name: instance_name(ControllerFmu::IDENTIFIER),
            kind: "application/x-fmu-sharedlibrary",
            source: fmu_source(ControllerFmu::IDENTIFIER),
            connectors: Connectors {
                connectors: connectors(&controller, &connections, &mut used_units)?,
            },
            parameter_bindings: None,
        },
    ];
    let ssd = Ssd {
        xmlns_ssd: SSD_NS,
        xmlns_ssc: SSC_NS,
        xmlns_osp: OSP_NS,
        version: "1.0",
        name: SYSTEM_NAME,
        generation_tool: format!("hexa_airship {}", env!("CARGO_PKG_VERSION")),
        system: System {
            name: "HexaAirshipPair",
            description: "The plant and controller FMUs of the hexa-rotor airship, connected as modelDescription/connections.json declares; step at 1 ms",
            elements: Elements { components },
            connections: Connections {
                connections: connections
                    .iter()
                    .map(|c| ConnectionXml {
                        start_element: instance_name(c.from_model),
                        start_connector: c.from_variable.clone(),
                        end_element: instance_name(c.to_model),
                        end_connector: c.to_variable.clone(),
                    })
                    .collect(),
            },
        },
        units: units_xml(&used_units),
        default_experiment: DefaultExperiment {
            start_time: PlantFmu::default_experiment().start_time_s,
            stop_time: PlantFmu::default_experiment().stop_time_s,
            annotations: Annotations {
                annotation: Annotation {
                    kind: "com.opensimulationplatform",
                    algorithm: Algorithm {
                        fixed_step: FixedStep {
                            base_step_size: BASE_STEP_S,
                        },
                    },
                },
            },
        },
    };
    let mut parameter_units = BTreeSet::new();
    let parameters = AMBIENT_PARAMETERS
        .iter()
        .map(|&name| {
            let (unit, start, _) = real(&plant, name)?;
            parameter_units.insert(unit);
            let value = start.ok_or_else(|| format!("{name} has no start value"))?;
            Ok(Parameter {
                name,
                real: RealValue { value, unit },
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let ssv = Ssv {
        xmlns_ssv: SSV_NS,
        xmlns_ssc: SSC_NS,
        version: "1.0",
        name: PARAMETER_SET_NAME,
        parameters: Parameters { parameters },
        units: units_xml(&parameter_units),
    };
    Ok(SspDocuments {
        ssd: xml(&ssd, "SystemStructure.ssd")?,
        ssv: xml(&ssv, PARAMETER_SET_SOURCE)?,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn every_connection_names_both_elements_and_known_connectors() {
        let docs = documents().unwrap();
        let connections = connections::plant_controller();
        assert_eq!(docs.ssd.matches("<ssd:Connection ").count(), connections.len());
        assert_eq!(
            docs.ssd.matches("startElement=").count(),
            docs.ssd.matches("endElement=").count()
        );
        for c in &connections {
            let line = format!(
                "startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"",
                instance_name(c.from_model),
                c.from_variable,
                instance_name(c.to_model),
                c.to_variable
            );
            assert!(docs.ssd.contains(&line), "{line}");
        }
        assert!(docs.ssd.contains("<osp:FixedStepAlgorithm baseStepSize=\"0.001\"/>"));
        assert!(docs.ssv.contains("name=\"T_amb\"") && docs.ssv.contains("name=\"p_amb\""));
    }
}
