//! The FMI 2.0 `modelDescription.xml` of a model, written from its variable
//! table with serde + quick-xml, and its GUID: the hash of the rendered file.

use crate::fmi::core::description_xml::{DocumentEnd, ModelAttributes, VariableAttributes, render_document};
use crate::fmi::core::hash::{GUID_PLACEHOLDER, stamp_guid};
use crate::fmi::core::unit_xml::{UnitDefinitions, unit_definitions};
use crate::fmi::core::{Causality, Kind, Model, VariableTable};
use serde::Serialize;

/// A model's FMI 2.0 model description and its GUID.
pub struct Fmi2Description {
    /// The complete `modelDescription.xml`.
    pub xml: String,
    /// Its GUID (the hash of the XML, see [`stamp_guid`]).
    pub guid: String,
}

impl Fmi2Description {
    /// Renders the description of `M` from its table.
    pub fn of<M: Model>(table: &VariableTable<M>) -> Result<Self, String> {
        let (xml, guid) = stamp_guid(&render::<M>(table)?)?;
        Ok(Self { xml, guid })
    }
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Root {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(flatten)]
    attributes: ModelAttributes,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(flatten)]
    end: DocumentEnd<ModelVariables, ModelStructure>,
}

/// `<ModelExchange>`: written for a model with continuous states.
#[derive(Serialize)]
struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(flatten)]
    attributes: VariableAttributes,
    #[serde(rename = "$value")]
    kind: KindXml,
}

#[derive(Serialize)]
enum KindXml {
    Real {
        #[serde(rename = "@unit")]
        unit: &'static str,
        #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
        display_unit: Option<&'static str>,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<f64>,
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
        min: Option<f64>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
        max: Option<f64>,
        /// For a state derivative: the index of its state.
        #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
        derivative: Option<usize>,
    },
    Boolean {
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<bool>,
    },
    String {
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<&'static str>,
    },
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    derivatives: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// `index` attributes of ModelStructure: the 1-based position of a scalar in
/// ModelVariables, which is its value reference + 1.
fn indices<M>(table: &VariableTable<M>, refs: &[u32]) -> Result<String, String> {
    let mut indices = Vec::with_capacity(refs.len());
    for &vr in refs {
        if table.scalar(vr).is_none() {
            return Err(format!("a dependency names value reference {vr}, which does not exist"));
        }
        indices.push(vr as usize + 1);
    }
    indices.sort_unstable();
    indices.dedup();
    Ok(indices.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" "))
}

/// The scalar variables; a table with FMI 3.0-only variables (UInt64,
/// arrays sized by a structural parameter) has no FMI 2.0 description.
fn scalar_variables<M>(table: &VariableTable<M>) -> Result<Vec<ScalarVariable>, String> {
    table
        .scalars()
        .iter()
        .enumerate()
        .map(|(vr, s)| {
            let v = &table.variables()[s.variable];
            if v.is_sized() {
                return Err(format!("{} is an FMI 3.0 array, which FMI 2.0 cannot describe", v.name));
            }
            let kind = match &v.kind {
                Kind::Real { attrs, starts, .. } => KindXml::Real {
                    unit: attrs.unit,
                    display_unit: attrs.display_unit,
                    start: starts.get(s.element).copied(),
                    min: attrs.min,
                    max: attrs.max,
                    derivative: s.derivative_of.map(|state| state as usize + 1),
                },
                Kind::Boolean { start, .. } => KindXml::Boolean { start: *start },
                Kind::String { start, .. } => KindXml::String { start: *start },
                Kind::UInt64 { .. } => return Err(format!("{} is a UInt64, which FMI 2.0 does not have", v.name)),
            };
            Ok(ScalarVariable {
                attributes: VariableAttributes::of(v, s.element, v.element_name(s.element), vr as u32),
                kind,
            })
        })
        .collect()
}

fn render<M: Model>(table: &VariableTable<M>) -> Result<String, String> {
    let causality = |s: &crate::fmi::core::Scalar| table.variables()[s.variable].causality;
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for (vr, s) in table.scalars().iter().enumerate() {
        if causality(s) == Causality::Output {
            outputs.push(Unknown {
                index: vr + 1,
                dependencies: Some(indices(table, &s.depends_on)?),
            });
        }
        if table.is_initial_unknown(vr as u32) {
            initial_unknowns.push(Unknown {
                index: vr + 1,
                dependencies: s.initial_depends_on.as_deref().map(|d| indices(table, d)).transpose()?,
            });
        }
    }
    // In the order of the state vector, as fmi2GetDerivatives returns them.
    let derivatives: Vec<Unknown> = table
        .continuous_states()
        .iter()
        .map(|p| {
            Ok(Unknown {
                index: p.derivative as usize + 1,
                dependencies: Some(indices(table, &table.scalars()[p.derivative as usize].depends_on)?),
            })
        })
        .collect::<Result<_, String>>()?;
    let model_exchange = (!derivatives.is_empty()).then_some(ModelExchange {
        model_identifier: M::IDENTIFIER,
        needs_execution_tool: false,
        completed_integrator_step_not_needed: true,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
    });
    let root = Root {
        fmi_version: "2.0",
        model_name: M::IDENTIFIER,
        guid: GUID_PLACEHOLDER.to_owned(),
        attributes: ModelAttributes::of::<M>(),
        number_of_event_indicators: 0,
        model_exchange,
        co_simulation: CoSimulation {
            model_identifier: M::IDENTIFIER,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        },
        unit_definitions: unit_definitions(table, &[])?,
        end: DocumentEnd::of::<M>(
            ModelVariables {
                variables: scalar_variables(table)?,
            },
            ModelStructure {
                outputs: Unknowns { unknowns: outputs },
                derivatives: (!derivatives.is_empty()).then_some(Unknowns { unknowns: derivatives }),
                initial_unknowns: Unknowns {
                    unknowns: initial_unknowns,
                },
            },
        ),
    };
    render_document::<M>("2.0", &root)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::fmi::core::{DefaultExperiment, RealAttrs, TableBuilder};

    #[derive(Clone, serde::Serialize, serde::Deserialize)]
    struct Toy;

    impl Model for Toy {
        const IDENTIFIER: &'static str = "Toy";
        const DESCRIPTION: &'static str = "a model with a unit nobody defined";
        fn build_table() -> Result<VariableTable<Self>, String> {
            let mut b = TableBuilder::default();
            b.output("x", 1, RealAttrs::unit("furlong/fortnight"), "speed", |_, _| 0.0);
            b.build()
        }
        fn default_experiment() -> DefaultExperiment {
            DefaultExperiment {
                start_time_s: 0.0,
                stop_time_s: 1.0,
                step_size_s: 0.1,
            }
        }
        fn new() -> Result<Self, String> {
            Ok(Toy)
        }
        fn initialize(&mut self, _: f64) -> Result<(), String> {
            Ok(())
        }
        fn apply_tunables(&mut self) -> Result<(), String> {
            Ok(())
        }
        fn revalidate(&mut self) -> Result<(), String> {
            Ok(())
        }
        fn documentation_html() -> &'static str {
            ""
        }
    }

    #[test]
    fn regression_a_description_that_cannot_be_written_is_an_error_not_a_comment() {
        let err = Fmi2Description::of::<Toy>(&Toy::build_table().unwrap()).err().unwrap();
        assert!(err.contains("furlong/fortnight is not defined"), "{err}");
    }
}
