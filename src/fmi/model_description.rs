//! `modelDescription.xml` generated from a model's variable table (serde +
//! quick-xml), and the GUID derived from its content.

use super::logging::LOG_CATEGORIES;
use super::model::FmuModel;
use super::table::{Causality, Kind, VariableTable};
use super::units;
use serde::Serialize;
use std::collections::BTreeSet;

/// Date stamped into `generationDateAndTime`: the date of this version of the
/// model descriptions (a constant, so that the generated files are reproducible
/// and the committed copies can be compared byte for byte).
pub const GENERATION_DATE: &str = "2026-12-12T00:00:00Z";

/// The variable table and GUID of one model. Built per instance (and freed
/// with it): nothing is cached in a `static`, whose heap memory would leak
/// each time a master unloads the library.
pub struct ModelMeta<M> {
    /// The variable table.
    pub table: VariableTable<M>,
    /// The GUID derived from the table and the model's identity.
    pub guid: String,
}

impl<M: FmuModel> ModelMeta<M> {
    /// Builds the table and derives the GUID (some tens of microseconds).
    pub fn new() -> Self {
        let table = M::build_table();
        let guid = guid_from(&canonical_text::<M>(&table));
        Self { table, guid }
    }

    /// The complete `modelDescription.xml`.
    pub fn xml(&self) -> String {
        render::<M>(&self.table, &self.guid)
    }
}

impl<M: FmuModel> Default for ModelMeta<M> {
    fn default() -> Self {
        Self::new()
    }
}

/// Everything the model description states, as one line per item: the input
/// of the GUID, so that any change of a variable, unit or capability changes it.
fn canonical_text<M: FmuModel>(table: &VariableTable<M>) -> String {
    let e = M::default_experiment();
    let mut text = format!(
        "{} {} {} {} {} {}\n",
        M::MODEL_IDENTIFIER,
        M::DESCRIPTION,
        env!("CARGO_PKG_VERSION"),
        e.start_time_s,
        e.stop_time_s,
        e.step_size_s
    );
    for (name, description) in LOG_CATEGORIES {
        text.push_str(&format!("log {name} {description}\n"));
    }
    for v in table.variables() {
        let kind = match &v.kind {
            Kind::Real {
                unit,
                display_unit,
                start,
                min,
                max,
                ..
            } => format!("Real {unit} {display_unit:?} {start:?} {min:?} {max:?}"),
            Kind::Boolean { start, .. } => format!("Boolean {start:?}"),
            Kind::String { start, .. } => format!("String {start:?}"),
        };
        text.push_str(&format!(
            "{} {} {} {} {:?} {:?} {:?} {} {}\n",
            v.value_reference,
            v.name,
            v.causality.as_str(),
            v.variability.as_str(),
            v.initial.map(|i| i.as_str()),
            v.depends_on,
            v.initial_depends_on,
            kind,
            v.description
        ));
    }
    text
}

/// A stable UUID-shaped GUID: two FNV-1a 64 hashes of the canonical text.
fn guid_from(text: &str) -> String {
    let a = super::fmu_state::fnv1a64(text.as_bytes());
    let b = super::fmu_state::fnv1a64(format!("hexa-airship:{text}").as_bytes());
    let hex = format!("{a:016x}{b:016x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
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
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@author")]
    author: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@license")]
    license: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@generationDateAndTime")]
    generation_date_and_time: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperimentXml,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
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
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml>,
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnit,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnitXml>,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
}

#[derive(Serialize)]
struct DisplayUnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: f64,
    #[serde(rename = "@offset")]
    offset: f64,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<CategoryXml>,
}

#[derive(Serialize)]
struct CategoryXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperimentXml {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "@stepSize")]
    step_size: f64,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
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

fn nonzero(x: i32) -> Option<i32> {
    (x != 0).then_some(x)
}

fn render<M: FmuModel>(table: &VariableTable<M>, guid: &str) -> String {
    let vars = table.variables();
    let used: BTreeSet<&str> = vars
        .iter()
        .filter_map(|v| match &v.kind {
            Kind::Real { unit, .. } => Some(*unit),
            _ => None,
        })
        .collect();
    let units_xml = units::UNITS
        .iter()
        .filter(|u| used.contains(u.name))
        .map(|u| UnitXml {
            name: u.name,
            base_unit: BaseUnit {
                kg: nonzero(u.base[0]),
                m: nonzero(u.base[1]),
                s: nonzero(u.base[2]),
                k: nonzero(u.base[3]),
                rad: nonzero(u.base[4]),
            },
            display_units: u
                .display
                .iter()
                .map(|d| DisplayUnitXml {
                    name: d.name,
                    factor: d.factor,
                    offset: d.offset,
                })
                .collect(),
        })
        .collect();
    let index_of = |vr: u32| vars.iter().position(|v| v.value_reference == vr).map_or(0, |i| i + 1);
    let outputs = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: Some(
                v.depends_on
                    .iter()
                    .map(|&vr| index_of(vr).to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
        })
        .collect();
    let initial_unknowns = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: v.initial_depends_on.as_ref().map(|deps| {
                let mut indices: Vec<usize> = deps.iter().map(|&vr| index_of(vr)).collect();
                indices.sort_unstable();
                indices.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
            }),
        })
        .collect();
    let experiment = M::default_experiment();
    let root = Root {
        fmi_version: "2.0",
        model_name: M::MODEL_IDENTIFIER,
        guid: guid.to_owned(),
        description: M::DESCRIPTION,
        author: "hexa-airship developers",
        version: env!("CARGO_PKG_VERSION"),
        license: "MIT OR Apache-2.0",
        generation_tool: format!("hexa_airship {}", env!("CARGO_PKG_VERSION")),
        generation_date_and_time: GENERATION_DATE,
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: M::MODEL_IDENTIFIER,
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
        unit_definitions: UnitDefinitions { units: units_xml },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(n, d)| CategoryXml {
                    name: n,
                    description: d,
                })
                .collect(),
        },
        default_experiment: DefaultExperimentXml {
            start_time: experiment.start_time_s,
            stop_time: experiment.stop_time_s,
            step_size: experiment.step_size_s,
        },
        model_variables: ModelVariables {
            variables: vars
                .iter()
                .map(|v| ScalarVariable {
                    name: v.name.clone(),
                    value_reference: v.value_reference,
                    description: v.description.clone(),
                    causality: v.causality.as_str(),
                    variability: v.variability.as_str(),
                    initial: v.initial.map(|i| i.as_str()),
                    kind: match &v.kind {
                        Kind::Real {
                            unit,
                            display_unit,
                            start,
                            min,
                            max,
                            ..
                        } => KindXml::Real {
                            unit,
                            display_unit: *display_unit,
                            start: *start,
                            min: *min,
                            max: *max,
                        },
                        Kind::Boolean { start, .. } => KindXml::Boolean { start: *start },
                        Kind::String { start, .. } => KindXml::String { start: *start },
                    },
                })
                .collect(),
        },
        model_structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            initial_unknowns: Unknowns {
                unknowns: initial_unknowns,
            },
        },
    };
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    match root.serialize(serializer) {
        Ok(_) => format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"),
        Err(e) => format!("<!-- cannot serialize the model description: {e} -->\n"),
    }
}
