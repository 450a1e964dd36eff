//! The FMI 3.0 `modelDescription.xml` of a model, written from the same
//! variable table as the FMI 2.0 one (serde + quick-xml), and its
//! `instantiationToken`: the hash of the rendered file.
//!
//! Vectors of fixed length stay structured scalars (`r[1]`, `r[2]`, `r[3]`,
//! each a `Float64` with the value reference it has in FMI 2.0), not FMI 3.0
//! arrays; see docs/user-guide.md ("FMI 3.0") for why. A variable whose
//! size is a structural parameter (the ensemble's `r[N,3]`) is an FMI 3.0
//! array: one value reference, `<Dimension valueReference="N's"/>` and, for
//! more than one column, `<Dimension start="3"/>`; its start value (one)
//! holds for every element. FMI 3.0 requires exactly one
//! independent variable: `time`, whose value reference follows the table's
//! last scalar ([`time_value_reference`]). A variable's unit and display unit
//! come from a `<Float64Type>` it names as its `declaredType` (the form the
//! FMI 3.0 Reference FMUs use, and the one the Rust `fmi` crate 0.8.0 reads).

use crate::fmi::core::description_xml::{DocumentEnd, ModelAttributes, VariableAttributes, render_document};
use crate::fmi::core::hash::{GUID_PLACEHOLDER, stamp_guid};
use crate::fmi::core::unit_xml::{UnitDefinitions, unit_definitions};
use crate::fmi::core::{Causality, Kind, Model, Variable, VariableTable};
use serde::Serialize;
use std::collections::BTreeSet;

/// A model's FMI 3.0 model description and its instantiation token.
pub struct Fmi3Description {
    /// The complete `modelDescription.xml`.
    pub xml: String,
    /// Its `instantiationToken` (the hash of the XML, see [`stamp_guid`]).
    pub token: String,
}

impl Fmi3Description {
    /// Renders the description of `M` from its table.
    pub fn of<M: Model>(table: &VariableTable<M>) -> Result<Self, String> {
        let (xml, token) = stamp_guid(&render::<M>(table)?)?;
        Ok(Self { xml, token })
    }
}

/// The value reference of the independent variable `time`: one past the
/// table's last scalar, so that every other value reference is the one the
/// scalar has in FMI 2.0.
pub fn time_value_reference<M>(table: &VariableTable<M>) -> u32 {
    table.scalars().len() as u32
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Root {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: String,
    #[serde(flatten)]
    attributes: ModelAttributes,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: TypeDefinitions,
    #[serde(flatten)]
    end: DocumentEnd<ModelVariables, ModelStructure>,
}

/// The attributes every interface type has (`fmi3InterfaceType`).
#[derive(Serialize)]
struct InterfaceCommon {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    provides_adjoint_derivatives: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    provides_per_element_dependencies: bool,
}

impl InterfaceCommon {
    fn of<M: Model>() -> Self {
        Self {
            model_identifier: M::IDENTIFIER,
            needs_execution_tool: false,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: false,
            provides_adjoint_derivatives: false,
            provides_per_element_dependencies: false,
        }
    }
}

#[derive(Serialize)]
struct ModelExchange {
    #[serde(flatten)]
    common: InterfaceCommon,
    #[serde(rename = "@needsCompletedIntegratorStep")]
    needs_completed_integrator_step: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    provides_evaluate_discrete_states: bool,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(flatten)]
    common: InterfaceCommon,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    might_return_early_from_do_step: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    has_event_mode: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    provides_evaluate_discrete_states: bool,
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "Float64Type")]
    types: Vec<Float64Type>,
}

/// A unit, with its display unit, as a type variables declare.
#[derive(Serialize)]
struct Float64Type {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@unit")]
    unit: &'static str,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
}

/// The name of the type of a unit and display unit.
fn type_name(unit: &str, display_unit: Option<&str>) -> String {
    match display_unit {
        Some(display) => format!("{unit} ({display})"),
        None => unit.to_owned(),
    }
}

/// The types of every (unit, display unit) the table uses, and `time`'s.
fn type_definitions<M>(table: &VariableTable<M>) -> TypeDefinitions {
    let mut used = BTreeSet::from([("s", None)]);
    for v in table.variables() {
        if let Kind::Real { attrs, .. } = &v.kind {
            used.insert((attrs.unit, attrs.display_unit));
        }
    }
    TypeDefinitions {
        types: used
            .into_iter()
            .map(|(unit, display_unit)| Float64Type {
                name: type_name(unit, display_unit),
                unit,
                display_unit,
            })
            .collect(),
    }
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    variables: Vec<VariableXml>,
}

#[derive(Serialize)]
struct StartXml {
    #[serde(rename = "@value")]
    value: &'static str,
}

/// One `<Dimension>` of an array: fixed (`start`) or the value of a
/// structural parameter (`valueReference`).
#[derive(Serialize)]
struct DimensionXml {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<usize>,
    #[serde(rename = "@valueReference", skip_serializing_if = "Option::is_none")]
    value_reference: Option<u32>,
}

/// The `<Dimension>` elements of a variable: none for a scalar; for an array
/// sized by a structural parameter its rows, then its columns if more than one.
fn dimensions<M>(v: &Variable<M>) -> Vec<DimensionXml> {
    let Some(d) = &v.dimension else {
        return Vec::new();
    };
    let mut list = vec![DimensionXml {
        start: None,
        value_reference: Some(d.rows_value_reference),
    }];
    if d.columns > 1 {
        list.push(DimensionXml {
            start: Some(d.columns),
            value_reference: None,
        });
    }
    list
}

#[derive(Serialize)]
enum VariableXml {
    Float64 {
        #[serde(flatten)]
        common: VariableAttributes,
        /// The unit and display unit, by type ([`type_name`]).
        #[serde(rename = "@declaredType")]
        declared_type: String,
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
        min: Option<f64>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
        max: Option<f64>,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<f64>,
        /// For a state derivative: the value reference of its state.
        #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
        derivative: Option<u32>,
        #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty")]
        dimensions: Vec<DimensionXml>,
    },
    Boolean {
        #[serde(flatten)]
        common: VariableAttributes,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<bool>,
        #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty")]
        dimensions: Vec<DimensionXml>,
    },
    UInt64 {
        #[serde(flatten)]
        common: VariableAttributes,
        #[serde(rename = "@min")]
        min: u64,
        #[serde(rename = "@max")]
        max: u64,
        #[serde(rename = "@start")]
        start: u64,
    },
    String {
        #[serde(flatten)]
        common: VariableAttributes,
        #[serde(rename = "Start", skip_serializing_if = "Option::is_none")]
        start: Option<StartXml>,
    },
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Output")]
    outputs: Vec<Unknown>,
    #[serde(rename = "ContinuousStateDerivative")]
    derivatives: Vec<Unknown>,
    #[serde(rename = "InitialUnknown")]
    initial_unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// A `dependencies` list of value references (FMI 3.0 names knowns by value
/// reference), sorted; `time` appended where the scalar depends on it.
fn dependencies<M>(table: &VariableTable<M>, refs: &[u32], on_time: bool) -> Result<String, String> {
    let mut list = Vec::with_capacity(refs.len() + 1);
    for &vr in refs {
        if table.scalar(vr).is_none() {
            return Err(format!("a dependency names value reference {vr}, which does not exist"));
        }
        list.push(vr);
    }
    if on_time {
        list.push(time_value_reference(table));
    }
    list.sort_unstable();
    list.dedup();
    Ok(list.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" "))
}

fn model_variables<M>(table: &VariableTable<M>) -> Vec<VariableXml> {
    let time = VariableXml::Float64 {
        common: VariableAttributes {
            name: "time".to_owned(),
            value_reference: time_value_reference(table),
            description: "Simulation time, the independent variable".to_owned(),
            causality: Causality::Independent.as_str(),
            variability: "continuous",
            initial: None,
        },
        declared_type: type_name("s", None),
        min: None,
        max: None,
        start: None,
        derivative: None,
        dimensions: Vec::new(),
    };
    let scalars = table.scalars().iter().enumerate().map(|(vr, s)| {
        let v = &table.variables()[s.variable];
        let name = if v.is_sized() {
            v.name.clone()
        } else {
            v.element_name(s.element)
        };
        let common = VariableAttributes::of(v, s.element, name, vr as u32);
        match &v.kind {
            Kind::Real { attrs, starts, .. } => VariableXml::Float64 {
                common,
                declared_type: type_name(attrs.unit, attrs.display_unit),
                min: attrs.min,
                max: attrs.max,
                start: starts.get(s.element).copied(),
                derivative: s.derivative_of,
                dimensions: dimensions(v),
            },
            Kind::Boolean { start, .. } => VariableXml::Boolean {
                common,
                start: *start,
                dimensions: dimensions(v),
            },
            Kind::UInt64 { start, range, .. } => VariableXml::UInt64 {
                common,
                min: range.0,
                max: range.1,
                start: *start,
            },
            Kind::String { start, .. } => VariableXml::String {
                common,
                start: start.map(|value| StartXml { value }),
            },
        }
    });
    std::iter::once(time).chain(scalars).collect()
}

fn render<M: Model>(table: &VariableTable<M>) -> Result<String, String> {
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for (vr, s) in table.scalars().iter().enumerate() {
        let vr = vr as u32;
        if table.variables()[s.variable].causality == Causality::Output {
            outputs.push(Unknown {
                value_reference: vr,
                dependencies: Some(dependencies(table, &s.depends_on, s.depends_on_time)?),
            });
        }
        if table.is_initial_unknown(vr) {
            initial_unknowns.push(Unknown {
                value_reference: vr,
                dependencies: s
                    .initial_depends_on
                    .as_deref()
                    .map(|d| dependencies(table, d, false))
                    .transpose()?,
            });
        }
    }
    let derivatives = table
        .continuous_states()
        .iter()
        .map(|p| {
            Ok(Unknown {
                value_reference: p.derivative,
                dependencies: Some(dependencies(
                    table,
                    &table.scalars()[p.derivative as usize].depends_on,
                    false,
                )?),
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let model_exchange = (!derivatives.is_empty()).then(|| ModelExchange {
        common: InterfaceCommon::of::<M>(),
        needs_completed_integrator_step: false,
        provides_evaluate_discrete_states: false,
    });
    let root = Root {
        fmi_version: "3.0",
        model_name: M::IDENTIFIER,
        instantiation_token: GUID_PLACEHOLDER.to_owned(),
        attributes: ModelAttributes::of::<M>(),
        model_exchange,
        co_simulation: CoSimulation {
            common: InterfaceCommon::of::<M>(),
            can_handle_variable_communication_step_size: true,
            max_output_derivative_order: 0,
            provides_intermediate_update: false,
            might_return_early_from_do_step: false,
            can_return_early_after_intermediate_update: false,
            has_event_mode: false,
            provides_evaluate_discrete_states: false,
        },
        unit_definitions: unit_definitions(table, &["s"])?,
        type_definitions: type_definitions(table),
        end: DocumentEnd::of::<M>(
            ModelVariables {
                variables: model_variables(table),
            },
            ModelStructure {
                outputs,
                derivatives,
                initial_unknowns,
            },
        ),
    };
    render_document::<M>("3.0", &root)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::fmi::fmi2::Fmi2Description;
    use crate::fmi::{ControllerFmu, PlantFmu};

    #[test]
    fn derivatives_name_their_states_and_controller_outputs_depend_on_time() {
        let table = PlantFmu::build_table().unwrap();
        let xml = Fmi3Description::of::<PlantFmu>(&table).unwrap().xml;
        for p in table.continuous_states() {
            let name = table.scalar_name(p.derivative).unwrap();
            let element = format!("name=\"{name}\" valueReference=\"{}\"", p.derivative);
            let line = xml.lines().find(|l| l.contains(&element)).unwrap();
            assert!(line.contains(&format!("derivative=\"{}\"", p.state)), "{line}");
        }
        assert!(xml.contains("<ModelExchange "));
        let table = ControllerFmu::build_table().unwrap();
        let xml = Fmi3Description::of::<ControllerFmu>(&table).unwrap().xml;
        let time = time_value_reference(&table).to_string();
        let omega_cmd = table.value_reference("omega_cmd[1]").unwrap();
        let line = xml
            .lines()
            .find(|l| l.contains(&format!("<Output valueReference=\"{omega_cmd}\"")))
            .unwrap();
        assert!(
            line.split('"').any(|field| field.split(' ').any(|vr| vr == time)),
            "{line}"
        );
        assert!(!xml.contains("<ModelExchange "), "no model exchange without states");
    }

    #[test]
    fn the_token_is_not_the_fmi2_guid() {
        let table = PlantFmu::build_table().unwrap();
        let fmi3 = Fmi3Description::of::<PlantFmu>(&table).unwrap();
        let fmi2 = Fmi2Description::of::<PlantFmu>(&table).unwrap();
        assert_ne!(
            fmi3.token, fmi2.guid,
            "a master must not load one version's XML with the other's binary entry"
        );
    }
}
