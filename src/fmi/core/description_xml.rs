//! The parts of `modelDescription.xml` that the FMI 2.0 and FMI 3.0 writers
//! write alike: the model's attributes on the root element, the log
//! categories, the default experiment, the attributes every variable has,
//! and the rendering of the document (serde + quick-xml, indented by two).

use super::GENERATION_DATE;
use super::logging::CATEGORIES;
use super::model::Model;
use super::table::Variable;
use serde::Serialize;

/// The attributes of `<fmiModelDescription>` after its identity (GUID,
/// instantiation token), the same in both versions.
#[derive(Serialize)]
pub struct ModelAttributes {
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
}

impl ModelAttributes {
    /// The attributes of `M`'s description.
    pub fn of<M: Model>() -> Self {
        Self {
            description: M::DESCRIPTION,
            author: "hexa-airship developers",
            version: env!("CARGO_PKG_VERSION"),
            license: "MIT OR Apache-2.0",
            generation_tool: format!("hexa_airship {}", env!("CARGO_PKG_VERSION")),
            generation_date_and_time: GENERATION_DATE,
            variable_naming_convention: "structured",
        }
    }
}

/// `<LogCategories>`: every category of [`CATEGORIES`].
#[derive(Serialize)]
pub struct LogCategories {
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

impl LogCategories {
    /// Every category this FMU logs in.
    pub fn all() -> Self {
        Self {
            categories: CATEGORIES
                .iter()
                .map(|c| CategoryXml {
                    name: c.name,
                    description: c.description,
                })
                .collect(),
        }
    }
}

/// `<DefaultExperiment>`, times in s.
#[derive(Serialize)]
pub struct DefaultExperimentXml {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "@stepSize")]
    step_size: f64,
}

impl DefaultExperimentXml {
    /// `M`'s default experiment.
    pub fn of<M: Model>() -> Self {
        let experiment = M::default_experiment();
        Self {
            start_time: experiment.start_time_s,
            stop_time: experiment.stop_time_s,
            step_size: experiment.step_size_s,
        }
    }
}

/// The attributes every variable has (FMI 2.0 `ScalarVariable`, FMI 3.0
/// `fmi3AbstractVariable`), in the standard's order.
#[derive(Serialize)]
pub struct VariableAttributes {
    #[serde(rename = "@name")]
    pub(crate) name: String,
    #[serde(rename = "@valueReference")]
    pub(crate) value_reference: u32,
    #[serde(rename = "@description")]
    pub(crate) description: String,
    #[serde(rename = "@causality")]
    pub(crate) causality: &'static str,
    #[serde(rename = "@variability")]
    pub(crate) variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub(crate) initial: Option<&'static str>,
}

impl VariableAttributes {
    /// The attributes of element `element` of `v`, named `name`, as value
    /// reference `value_reference`: an element of a fixed-size vector says
    /// which component it is.
    pub fn of<M>(v: &Variable<M>, element: usize, name: String, value_reference: u32) -> Self {
        Self {
            name,
            value_reference,
            description: if v.is_array() {
                format!("{}, component {}", v.description, element + 1)
            } else {
                v.description.clone()
            },
            causality: v.causality.as_str(),
            variability: v.variability.as_str(),
            initial: v.initial.map(|i| i.as_str()),
        }
    }
}

/// The elements that end `<fmiModelDescription>` in both versions: the log
/// categories, the default experiment, then the version's variables (`V`)
/// and model structure (`S`).
#[derive(Serialize)]
pub struct DocumentEnd<V, S> {
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperimentXml,
    #[serde(rename = "ModelVariables")]
    model_variables: V,
    #[serde(rename = "ModelStructure")]
    model_structure: S,
}

impl<V, S> DocumentEnd<V, S> {
    /// The end of `M`'s description.
    pub fn of<M: Model>(model_variables: V, model_structure: S) -> Self {
        Self {
            log_categories: LogCategories::all(),
            default_experiment: DefaultExperimentXml::of::<M>(),
            model_variables,
            model_structure,
        }
    }
}

/// The XML document of `root`, the FMI `fmi_version` description of `M`.
pub fn render_document<M: Model>(fmi_version: &str, root: &impl Serialize) -> Result<String, String> {
    let failed = |e: quick_xml::SeError| {
        format!(
            "cannot write the FMI {fmi_version} model description of {}: {e}",
            M::IDENTIFIER
        )
    };
    let mut body = String::new();
    // The root element is named here: a root with flattened attributes
    // ([`ModelAttributes`]) serializes as a map, which names no element.
    let mut serializer =
        quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription")).map_err(failed)?;
    serializer.indent(' ', 2);
    root.serialize(serializer).map_err(failed)?;
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}
