//! What packaging writes for each model (product or bench): its model descriptions (FMI 2.0
//! and 3.0) and the rows of its variables table for `documentation/index.html`.

use super::core::{ExportedModel, Kind};
use super::fmi2::Fmi2Description;
use super::fmi3::Fmi3Description;
use super::models::registry::{Visitor, for_each_bench_model, for_each_fmi3_only_model, for_each_model};

/// One model's files.
pub struct ModelDocument {
    /// `modelIdentifier`.
    pub identifier: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The FMI 2.0 `modelDescription.xml` (`None` for an FMI 3.0-only model).
    pub fmi2_xml: Option<String>,
    /// The FMI 3.0 `modelDescription.xml`.
    pub fmi3_xml: String,
    /// True if the model also offers model exchange (it has continuous states).
    pub model_exchange: bool,
    /// Equations and notes (HTML fragment).
    pub equations_html: &'static str,
    /// Per scalar: name, causality, variability, unit, start, description.
    pub variables: Vec<[String; 6]>,
}

/// The documents of the models visited; FMI 2.0 ones unless `fmi3_only`.
struct Documents {
    fmi3_only: bool,
    found: Result<Vec<ModelDocument>, String>,
}

impl Visitor for Documents {
    fn visit<M: ExportedModel>(&mut self) {
        let Ok(documents) = &mut self.found else { return };
        let table = match M::build_table() {
            Ok(t) => t,
            Err(e) => return self.found = Err(format!("{}: {e}", M::IDENTIFIER)),
        };
        let fmi2 = match (!self.fmi3_only).then(|| Fmi2Description::of::<M>(&table)).transpose() {
            Ok(d) => d.map(|d| d.xml),
            Err(e) => return self.found = Err(format!("{}: {e}", M::IDENTIFIER)),
        };
        let fmi3 = match Fmi3Description::of::<M>(&table) {
            Ok(d) => d,
            Err(e) => return self.found = Err(format!("{}: {e}", M::IDENTIFIER)),
        };
        let variables = table
            .scalars()
            .iter()
            .map(|s| {
                let v = &table.variables()[s.variable];
                let (unit, start) = match &v.kind {
                    Kind::Real { attrs, starts, .. } => (
                        attrs.unit.to_owned(),
                        starts.get(s.element).map(|x| x.to_string()).unwrap_or_default(),
                    ),
                    Kind::Boolean { start, .. } => (String::new(), start.map(|b| b.to_string()).unwrap_or_default()),
                    Kind::String { start, .. } => (String::new(), start.map(|t| format!("{t:?}")).unwrap_or_default()),
                    Kind::UInt64 { start, .. } => (String::new(), start.to_string()),
                };
                let name = match &v.dimension {
                    Some(d) if d.columns > 1 => format!("{}[N,{}]", v.name, d.columns),
                    Some(_) => format!("{}[N]", v.name),
                    None => v.element_name(s.element),
                };
                [
                    name,
                    v.causality.as_str().to_owned(),
                    v.variability.as_str().to_owned(),
                    unit,
                    start,
                    v.description.clone(),
                ]
            })
            .collect();
        documents.push(ModelDocument {
            identifier: M::IDENTIFIER,
            description: M::DESCRIPTION,
            fmi2_xml: fmi2,
            fmi3_xml: fmi3.xml,
            model_exchange: !table.continuous_states().is_empty(),
            equations_html: M::documentation_html(),
            variables,
        });
    }
}

/// Every model's [`ModelDocument`], in the registry's order.
pub fn model_documents() -> Result<Vec<ModelDocument>, String> {
    let mut documents = Documents {
        fmi3_only: false,
        found: Ok(Vec::new()),
    };
    for_each_model(&mut documents);
    documents.found
}

/// The [`ModelDocument`] of each FMI 3.0-only product model (the ensemble):
/// no FMI 2.0 description.
pub fn fmi3_only_model_documents() -> Result<Vec<ModelDocument>, String> {
    let mut documents = Documents {
        fmi3_only: true,
        found: Ok(Vec::new()),
    };
    for_each_fmi3_only_model(&mut documents);
    documents.found
}

/// The [`ModelDocument`] of each bench model (the pass-through baseline),
/// packaged only for benchmarks (`make bench-fmus`).
pub fn bench_model_documents() -> Result<Vec<ModelDocument>, String> {
    let mut documents = Documents {
        fmi3_only: false,
        found: Ok(Vec::new()),
    };
    for_each_bench_model(&mut documents);
    documents.found
}
