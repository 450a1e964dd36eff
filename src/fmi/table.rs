//! The variable table: one per model, the single source of truth for the
//! value references, the get/set dispatch and `modelDescription.xml`.
//!
//! Every entry carries its FMI attributes (causality, variability, initial,
//! start, unit, bounds, description) and accessors into the model struct.
//! Vector quantities are expanded to FMI 2.0 structured names `x[1]..x[n]`.

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user or master before the run (`parameter`).
    Parameter,
    /// Computed from parameters (`calculatedParameter`).
    CalculatedParameter,
    /// Set by the master at each communication point (`input`).
    Input,
    /// Read by the master (`output`).
    Output,
}

impl Causality {
    /// The attribute value in the XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Changes only in initialization mode (`fixed`).
    Fixed,
    /// May change between steps (`tunable`).
    Tunable,
    /// Piecewise constant (`discrete`).
    Discrete,
    /// Changes continuously (`continuous`).
    Continuous,
}

impl Variability {
    /// The attribute value in the XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// Start value is used (`exact`).
    Exact,
    /// Computed by the FMU (`calculated`).
    Calculated,
}

impl Initial {
    /// The attribute value in the XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// Reads a Real from the model.
pub type GetReal<M> = Box<dyn Fn(&M) -> f64 + Send + Sync>;
/// Writes a Real into the model; `Err` names what is wrong.
pub type SetReal<M> = Box<dyn Fn(&mut M, f64) -> Result<(), String> + Send + Sync>;
/// Reads a Boolean from the model.
pub type GetBool<M> = Box<dyn Fn(&M) -> bool + Send + Sync>;
/// Writes a Boolean into the model.
pub type SetBool<M> = Box<dyn Fn(&mut M, bool) + Send + Sync>;
/// Reads a String from the model.
pub type GetString<M> = Box<dyn Fn(&M) -> String + Send + Sync>;
/// Writes a String into the model; `Err` names what is wrong.
pub type SetString<M> = Box<dyn Fn(&mut M, &str) -> Result<(), String> + Send + Sync>;

/// The type of a variable, with its type-specific attributes and accessors.
pub enum Kind<M> {
    /// `Real`.
    Real {
        /// Physical unit (a name from [`super::units`]).
        unit: &'static str,
        /// Display unit, if not the unit itself.
        display_unit: Option<&'static str>,
        /// Start value (parameters and inputs).
        start: Option<f64>,
        /// Smallest physical value.
        min: Option<f64>,
        /// Largest physical value.
        max: Option<f64>,
        /// Reads the value.
        get: GetReal<M>,
        /// Writes the value (parameters and inputs only).
        set: Option<SetReal<M>>,
    },
    /// `Boolean`.
    Boolean {
        /// Start value.
        start: Option<bool>,
        /// Reads the value.
        get: GetBool<M>,
        /// Writes the value.
        set: Option<SetBool<M>>,
    },
    /// `String`.
    String {
        /// Start value.
        start: Option<&'static str>,
        /// Reads the value.
        get: GetString<M>,
        /// Writes the value.
        set: Option<SetString<M>>,
    },
}

/// One scalar variable.
pub struct Variable<M> {
    /// Structured FMI name, e.g. `r[1]`.
    pub name: String,
    /// Value reference (unique per type; here unique over the whole table).
    pub value_reference: u32,
    /// What the variable means, with its symbol and equation.
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Initial, where not the default of (causality, variability).
    pub initial: Option<Initial>,
    /// Type, attributes and accessors.
    pub kind: Kind<M>,
    /// For outputs: value references of the inputs they depend on directly.
    pub depends_on: Vec<u32>,
    /// For outputs: the knowns (parameters, inputs) they depend on at
    /// initialization; `None` means all knowns (FMI 2.0's default).
    pub initial_depends_on: Option<Vec<u32>>,
}

impl<M> Variable<M> {
    /// True if the FMI 2.0 rules let the master set it in initialization
    /// (and instantiated) mode: parameters with `initial = exact`, and inputs.
    pub fn settable_before_step_mode(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }

    /// True if it may be set in step mode: inputs and tunable parameters.
    pub fn settable_in_step_mode(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// The ordered variables of one model, indexed by value reference.
pub struct VariableTable<M> {
    variables: Vec<Variable<M>>,
}

impl<M> VariableTable<M> {
    /// All variables, in value-reference order (value reference = position).
    pub fn variables(&self) -> &[Variable<M>] {
        &self.variables
    }
    /// The variable with this value reference.
    pub fn get(&self, value_reference: u32) -> Option<&Variable<M>> {
        self.variables.get(value_reference as usize)
    }
    /// The variable with this name.
    pub fn by_name(&self, name: &str) -> Option<&Variable<M>> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// Value references of the last pushed block (one entry per vector element).
pub type Refs = Vec<u32>;

/// Builds a [`VariableTable`], numbering value references in order.
pub struct TableBuilder<M> {
    variables: Vec<Variable<M>>,
}

impl<M: 'static> Default for TableBuilder<M> {
    fn default() -> Self {
        Self { variables: Vec::new() }
    }
}

fn element_name(name: &str, len: usize, i: usize) -> String {
    if len == 1 {
        name.to_owned()
    } else {
        format!("{name}[{}]", i + 1)
    }
}

/// Attributes shared by the elements of a Real block.
#[derive(Clone, Copy)]
pub struct RealAttrs {
    /// Unit name.
    pub unit: &'static str,
    /// Display unit.
    pub display_unit: Option<&'static str>,
    /// Lower bound.
    pub min: Option<f64>,
    /// Upper bound.
    pub max: Option<f64>,
}

impl RealAttrs {
    /// A unit with no display unit and no bounds.
    pub fn unit(unit: &'static str) -> Self {
        Self {
            unit,
            display_unit: None,
            min: None,
            max: None,
        }
    }
    /// With a display unit.
    pub fn display(mut self, display_unit: &'static str) -> Self {
        self.display_unit = Some(display_unit);
        self
    }
    /// With a lower bound.
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    /// With an upper bound.
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
}

impl<M: 'static> TableBuilder<M> {
    fn next_ref(&self) -> u32 {
        self.variables.len() as u32
    }

    /// Real outputs `name[1..n]` read by `get(model, element)`.
    pub fn output<G>(&mut self, name: &str, n: usize, attrs: RealAttrs, description: &str, get: G) -> Refs
    where
        G: Fn(&M, usize) -> f64 + Send + Sync + Clone + 'static,
    {
        self.real_block(
            name,
            n,
            attrs,
            description,
            Causality::Output,
            Variability::Continuous,
            None,
            get,
            None::<fn(&mut M, usize, f64) -> Result<(), String>>,
        )
    }

    /// Real inputs `name[1..n]` with start values. The setter cannot fail:
    /// the instance has checked the value (finite, in range) before, so a
    /// batch of inputs is written without a snapshot of the model.
    pub fn input<G, S>(
        &mut self,
        name: &str,
        starts: &[f64],
        attrs: RealAttrs,
        description: &str,
        get: G,
        set: S,
    ) -> Refs
    where
        G: Fn(&M, usize) -> f64 + Send + Sync + Clone + 'static,
        S: Fn(&mut M, usize, f64) + Send + Sync + Clone + 'static,
    {
        self.real_block(
            name,
            starts.len(),
            attrs,
            description,
            Causality::Input,
            Variability::Continuous,
            Some(starts),
            get,
            Some(move |m: &mut M, i: usize, x: f64| {
                set(m, i, x);
                Ok(())
            }),
        )
    }

    /// Real parameters `name[1..n]` (fixed or tunable) with start values.
    #[allow(clippy::too_many_arguments)]
    pub fn parameter<G, S>(
        &mut self,
        name: &str,
        starts: &[f64],
        variability: Variability,
        attrs: RealAttrs,
        description: &str,
        get: G,
        set: S,
    ) -> Refs
    where
        G: Fn(&M, usize) -> f64 + Send + Sync + Clone + 'static,
        S: Fn(&mut M, usize, f64) -> Result<(), String> + Send + Sync + Clone + 'static,
    {
        self.real_block(
            name,
            starts.len(),
            attrs,
            description,
            Causality::Parameter,
            variability,
            Some(starts),
            get,
            Some(set),
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn real_block<G, S>(
        &mut self,
        name: &str,
        n: usize,
        attrs: RealAttrs,
        description: &str,
        causality: Causality,
        variability: Variability,
        starts: Option<&[f64]>,
        get: G,
        set: Option<S>,
    ) -> Refs
    where
        G: Fn(&M, usize) -> f64 + Send + Sync + Clone + 'static,
        S: Fn(&mut M, usize, f64) -> Result<(), String> + Send + Sync + Clone + 'static,
    {
        (0..n)
            .map(|i| {
                let vr = self.next_ref();
                let g = get.clone();
                let setter: Option<SetReal<M>> = set
                    .clone()
                    .map(|s| Box::new(move |m: &mut M, x: f64| s(m, i, x)) as SetReal<M>);
                let initial = match causality {
                    Causality::Output => Some(Initial::Calculated),
                    Causality::CalculatedParameter => Some(Initial::Calculated),
                    _ => None,
                };
                self.variables.push(Variable {
                    name: element_name(name, n, i),
                    value_reference: vr,
                    description: if n == 1 {
                        description.to_owned()
                    } else {
                        format!("{description}, component {}", i + 1)
                    },
                    causality,
                    variability,
                    initial,
                    kind: Kind::Real {
                        unit: attrs.unit,
                        display_unit: attrs.display_unit,
                        start: starts.map(|s| s[i]),
                        min: attrs.min,
                        max: attrs.max,
                        get: Box::new(move |m| g(m, i)),
                        set: setter,
                    },
                    depends_on: Vec::new(),
                    initial_depends_on: None,
                });
                vr
            })
            .collect()
    }

    /// A fixed Boolean parameter.
    pub fn boolean_parameter(
        &mut self,
        name: &str,
        start: bool,
        description: &str,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
        set: impl Fn(&mut M, bool) + Send + Sync + 'static,
    ) -> u32 {
        let vr = self.next_ref();
        self.variables.push(Variable {
            name: name.to_owned(),
            value_reference: vr,
            description: description.to_owned(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            kind: Kind::Boolean {
                start: Some(start),
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
            depends_on: Vec::new(),
            initial_depends_on: None,
        });
        vr
    }

    /// A fixed String parameter.
    pub fn string_parameter(
        &mut self,
        name: &str,
        start: &'static str,
        description: &str,
        get: impl Fn(&M) -> String + Send + Sync + 'static,
        set: impl Fn(&mut M, &str) -> Result<(), String> + Send + Sync + 'static,
    ) -> u32 {
        let vr = self.next_ref();
        self.variables.push(Variable {
            name: name.to_owned(),
            value_reference: vr,
            description: description.to_owned(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            kind: Kind::String {
                start: Some(start),
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
            depends_on: Vec::new(),
            initial_depends_on: None,
        });
        vr
    }

    /// Declares that the outputs `outputs` depend directly on the inputs `inputs`.
    pub fn depends(&mut self, outputs: &[u32], inputs: &[u32]) {
        for &o in outputs {
            if let Some(v) = self.variables.get_mut(o as usize) {
                v.depends_on.extend_from_slice(inputs);
            }
        }
    }

    /// Value references of `name` (a scalar) or of all of `name[1..n]`.
    pub fn refs(&self, name: &str) -> Vec<u32> {
        let prefix = format!("{name}[");
        self.variables
            .iter()
            .filter(|v| v.name == name || v.name.starts_with(&prefix))
            .map(|v| v.value_reference)
            .collect()
    }

    /// Declares which knowns the outputs named `outputs` depend on at
    /// initialization (names as in [`TableBuilder::refs`]).
    pub fn initial_depends(&mut self, outputs: &[&str], knowns: &[&str]) {
        let known_refs: Vec<u32> = knowns.iter().flat_map(|k| self.refs(k)).collect();
        let output_refs: Vec<u32> = outputs.iter().flat_map(|o| self.refs(o)).collect();
        for o in output_refs {
            if let Some(v) = self.variables.get_mut(o as usize) {
                v.initial_depends_on = Some(known_refs.clone());
            }
        }
    }

    /// The finished table.
    pub fn build(self) -> VariableTable<M> {
        VariableTable {
            variables: self.variables,
        }
    }
}
