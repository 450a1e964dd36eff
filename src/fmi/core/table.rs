//! The variable table: one per model, the single source of truth for value
//! references, the get/set dispatch and every model description (FMI 2.0 and
//! 3.0).
//!
//! A [`Variable`] is a named quantity, scalar or an array of fixed length
//! (`r` with 3 elements), with its FMI attributes (causality, variability,
//! initial, start, unit, bounds, description) and accessors into the model
//! struct. Each element is a [`Scalar`] with its own value reference (its
//! position in the table), which is how FMI 2.0 names it (`r[1]`, `r[2]`,
//! `r[3]`); an FMI 3.0 writer may show the variable as one array instead.
//! Dependencies (the ModelStructure) are declared between scalars.

use std::collections::HashMap;
use std::sync::Arc;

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
    /// Internal, visible for inspection (`local`), e.g. a state derivative.
    Local,
    /// The independent variable, time (`independent`).
    Independent,
    /// FMI 3.0 only: a parameter that sets the size of arrays
    /// (`structuralParameter`), set in Configuration Mode.
    StructuralParameter,
}

impl Causality {
    /// The attribute value in the XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
            Causality::StructuralParameter => "structuralParameter",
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
    /// The start value is used (`exact`).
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

/// Reads element `i` of a Real variable.
pub type GetReal<M> = Box<dyn Fn(&M, usize) -> f64 + Send + Sync>;
/// Writes element `i` of a Real variable. It cannot fail: the instance has
/// checked the value alone (finite, within the declared range) before, and
/// rules between values are checked when the model is (re)initialized.
pub type SetReal<M> = Box<dyn Fn(&mut M, usize, f64) + Send + Sync>;
/// Reads element `i` of a Boolean variable.
pub type GetBool<M> = Box<dyn Fn(&M, usize) -> bool + Send + Sync>;
/// Writes element `i` of a Boolean variable.
pub type SetBool<M> = Box<dyn Fn(&mut M, usize, bool) + Send + Sync>;
/// Reads a UInt64.
pub type GetU64<M> = Box<dyn Fn(&M) -> u64 + Send + Sync>;
/// Writes a UInt64 (checked against its range by the caller first).
pub type SetU64<M> = Box<dyn Fn(&mut M, u64) + Send + Sync>;
/// The number of rows of an array whose size is a structural parameter.
pub type Rows<M> = Box<dyn Fn(&M) -> usize + Send + Sync>;
/// Writes row `i` of a sized Real output (its `columns` values, in order)
/// into `row`, which holds exactly that many: a quantity the row's values
/// share (a vehicle's state, its attitude) is worked out once per row.
pub type ReadRow<M> = Box<dyn Fn(&M, usize, &mut [f64]) + Send + Sync>;
/// The most columns a sized output may have (its element getter reads one
/// row into a buffer of this size).
pub const MAX_SIZED_COLUMNS: usize = 4;
/// Reads a String.
pub type GetString<M> = Box<dyn Fn(&M) -> &str + Send + Sync>;
/// Writes a String; `Err` says why the text alone is not acceptable.
pub type SetString<M> = Box<dyn Fn(&mut M, &str) -> Result<(), String> + Send + Sync>;

/// Attributes of a Real variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RealAttrs {
    /// Unit name (one of [`super::units::UNITS`]).
    pub unit: &'static str,
    /// Display unit, if not the unit itself.
    pub display_unit: Option<&'static str>,
    /// Smallest physical value (inclusive).
    pub min: Option<f64>,
    /// Largest physical value (inclusive).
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
    /// True if `x` lies within the declared bounds.
    pub fn contains(&self, x: f64) -> bool {
        self.min.is_none_or(|m| x >= m) && self.max.is_none_or(|m| x <= m)
    }
}

/// The type of a variable, with its type-specific attributes and accessors.
pub enum Kind<M> {
    /// `Real` (FMI 3.0 `Float64`).
    Real {
        /// Unit, display unit, bounds.
        attrs: RealAttrs,
        /// Start value of each element (parameters and inputs), else empty.
        starts: Vec<f64>,
        /// Reads an element.
        get: GetReal<M>,
        /// Writes an element (parameters and inputs only).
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
    /// FMI 3.0 `UInt64` (a structural parameter: an array size).
    UInt64 {
        /// Start value.
        start: u64,
        /// Smallest and largest value (inclusive).
        range: (u64, u64),
        /// Reads the value.
        get: GetU64<M>,
        /// Writes the value.
        set: SetU64<M>,
    },
}

impl<M> Kind<M> {
    /// The FMI 2.0 type name.
    pub fn type_name(&self) -> &'static str {
        match self {
            Kind::Real { .. } => "Real",
            Kind::Boolean { .. } => "Boolean",
            Kind::String { .. } => "String",
            Kind::UInt64 { .. } => "UInt64",
        }
    }
}

/// One named variable, scalar or array.
pub struct Variable<M> {
    /// Name without element index, e.g. `r`.
    pub name: String,
    /// Number of elements (1 for a scalar).
    pub len: usize,
    /// What the variable means, with its symbol and equation.
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, where not the default of (causality, variability).
    pub initial: Option<Initial>,
    /// Type, attributes and accessors.
    pub kind: Kind<M>,
    /// Value reference of the first element; the others follow.
    pub first_value_reference: u32,
    /// For an FMI 3.0 array whose row count is a structural parameter: its
    /// shape. Such a variable is one scalar with one value reference that
    /// stands for all its elements (row-major); `len` is 1.
    pub dimension: Option<Dimension<M>>,
}

/// The shape of an array variable `x[rows, columns]` whose row count is the
/// value of a structural parameter (FMI 3.0 `<Dimension valueReference>`).
pub struct Dimension<M> {
    /// Value reference of the structural parameter that counts the rows.
    pub rows_value_reference: u32,
    /// Columns of each row (a second, fixed `<Dimension start>` if > 1).
    pub columns: usize,
    /// The number of rows now (the structural parameter's value).
    pub rows: Rows<M>,
    /// For an output: its rows read whole (a read of the array calls it once
    /// per row, never once per value); `None`: element by element through
    /// the variable's getter.
    pub read_row: Option<ReadRow<M>>,
}

impl<M> Variable<M> {
    /// True if it holds more than one element.
    pub fn is_array(&self) -> bool {
        self.len > 1
    }

    /// True if its size is a structural parameter (an FMI 3.0 array).
    pub fn is_sized(&self) -> bool {
        self.dimension.is_some()
    }

    /// The number of values the variable's value reference stands for now:
    /// 1 for an element of a fixed-size variable, rows x columns for a
    /// sized array.
    pub fn values_per_reference(&self, model: &M) -> usize {
        match &self.dimension {
            Some(d) => (d.rows)(model) * d.columns,
            None => 1,
        }
    }

    /// The structured name of element `i` (0-based): `r[1]`, or `name` for a scalar.
    pub fn element_name(&self, i: usize) -> String {
        if self.is_array() {
            format!("{}[{}]", self.name, i + 1)
        } else {
            self.name.clone()
        }
    }
}

/// One scalar: an element of a variable, with its dependencies.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scalar {
    /// Index of its variable in [`VariableTable::variables`].
    pub variable: usize,
    /// Element index in that variable (0-based).
    pub element: usize,
    /// For outputs: the inputs it depends on directly (value references).
    pub depends_on: Vec<u32>,
    /// For outputs: the knowns it depends on at initialization; `None`
    /// means all of them (FMI's default).
    pub initial_depends_on: Option<Vec<u32>>,
    /// For a state derivative: the value reference of its continuous state
    /// (FMI's `derivative` attribute). Its [`Scalar::depends_on`] lists the
    /// states and inputs it depends on (ModelStructure `Derivatives`).
    pub derivative_of: Option<u32>,
    /// True if the value also depends directly on time, the independent
    /// variable (e.g. a mission reference); FMI 3.0 lists `time` among its
    /// dependencies.
    pub depends_on_time: bool,
}

/// A continuous state (model exchange) and its derivative, by value reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StatePair {
    /// The state.
    pub state: u32,
    /// Its time derivative.
    pub derivative: u32,
}

/// The variables of one model and their scalars, indexed by value reference.
pub struct VariableTable<M> {
    variables: Vec<Variable<M>>,
    scalars: Vec<Scalar>,
    by_name: HashMap<String, u32>,
    continuous_states: Vec<StatePair>,
}

impl<M> VariableTable<M> {
    /// All variables, in value-reference order.
    pub fn variables(&self) -> &[Variable<M>] {
        &self.variables
    }
    /// All scalars; a scalar's value reference is its position.
    pub fn scalars(&self) -> &[Scalar] {
        &self.scalars
    }
    /// The scalar with this value reference and its variable.
    pub fn scalar(&self, value_reference: u32) -> Option<(&Scalar, &Variable<M>)> {
        let scalar = self.scalars.get(value_reference as usize)?;
        Some((scalar, &self.variables[scalar.variable]))
    }
    /// The value reference of a scalar by structured name (`r[1]`, `psi`).
    pub fn value_reference(&self, name: &str) -> Option<u32> {
        self.by_name.get(name).copied()
    }
    /// The structured name of a scalar.
    pub fn scalar_name(&self, value_reference: u32) -> Option<String> {
        self.scalar(value_reference).map(|(s, v)| v.element_name(s.element))
    }
    /// The variable with this name (without element index).
    pub fn variable(&self, name: &str) -> Option<&Variable<M>> {
        self.variables.iter().find(|v| v.name == name)
    }
    /// True if a variable's size is a structural parameter (FMI 3.0 arrays).
    pub fn has_sized_arrays(&self) -> bool {
        self.variables.iter().any(Variable::is_sized)
    }
    /// The continuous states and their derivatives, in the order of the
    /// model's state vector (empty for a co-simulation-only model).
    pub fn continuous_states(&self) -> &[StatePair] {
        &self.continuous_states
    }
    /// True if the scalar `vr` is an initial unknown (the same rule in FMI
    /// 2.0 section 2.2.8 and FMI 3.0 section 2.4.8): an output or calculated
    /// parameter, or a continuous state or state derivative that is
    /// calculated at initialization.
    pub fn is_initial_unknown(&self, vr: u32) -> bool {
        let Some((scalar, variable)) = self.scalar(vr) else {
            return false;
        };
        let calculated = variable.initial == Some(Initial::Calculated);
        let state = self.continuous_states.iter().any(|p| p.state == vr);
        matches!(variable.causality, Causality::Output | Causality::CalculatedParameter)
            || (calculated && (state || scalar.derivative_of.is_some()))
    }
}

/// Value references of the elements of one variable, as the builder returns them.
pub type Refs = Vec<u32>;

/// Builds a [`VariableTable`], numbering value references in order. A
/// declaration that names an unknown variable is recorded and makes
/// [`TableBuilder::build`] fail.
pub struct TableBuilder<M> {
    variables: Vec<Variable<M>>,
    scalars: Vec<Scalar>,
    errors: Vec<String>,
    continuous_states: Vec<StatePair>,
}

impl<M: 'static> Default for TableBuilder<M> {
    fn default() -> Self {
        Self {
            variables: Vec::new(),
            scalars: Vec::new(),
            errors: Vec::new(),
            continuous_states: Vec::new(),
        }
    }
}

/// How a variable is declared (everything but the type).
struct Declaration<'a> {
    name: &'a str,
    len: usize,
    description: &'a str,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
}

impl<M: 'static> TableBuilder<M> {
    fn push(&mut self, d: Declaration<'_>, kind: Kind<M>) -> Refs {
        let first = self.scalars.len() as u32;
        let variable = self.variables.len();
        if self.variables.iter().any(|v| v.name == d.name) {
            self.errors.push(format!("variable {} is declared twice", d.name));
        }
        self.variables.push(Variable {
            name: d.name.to_owned(),
            len: d.len,
            description: d.description.to_owned(),
            causality: d.causality,
            variability: d.variability,
            initial: d.initial,
            kind,
            first_value_reference: first,
            dimension: None,
        });
        (0..d.len)
            .map(|element| {
                self.scalars.push(Scalar {
                    variable,
                    element,
                    ..Scalar::default()
                });
                first + element as u32
            })
            .collect()
    }

    /// Real outputs `name[1..n]`, read by `get(model, element)`.
    pub fn output<G>(&mut self, name: &str, n: usize, attrs: RealAttrs, description: &str, get: G) -> Refs
    where
        G: Fn(&M, usize) -> f64 + Send + Sync + 'static,
    {
        self.push(
            Declaration {
                name,
                len: n,
                description,
                causality: Causality::Output,
                variability: Variability::Continuous,
                initial: Some(Initial::Calculated),
            },
            Kind::Real {
                attrs,
                starts: Vec::new(),
                get: Box::new(get),
                set: None,
            },
        )
    }

    /// Real inputs `name[1..n]` with start values.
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
        G: Fn(&M, usize) -> f64 + Send + Sync + 'static,
        S: Fn(&mut M, usize, f64) + Send + Sync + 'static,
    {
        self.push(
            Declaration {
                name,
                len: starts.len(),
                description,
                causality: Causality::Input,
                variability: Variability::Continuous,
                initial: None,
            },
            Kind::Real {
                attrs,
                starts: starts.to_vec(),
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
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
        G: Fn(&M, usize) -> f64 + Send + Sync + 'static,
        S: Fn(&mut M, usize, f64) + Send + Sync + 'static,
    {
        self.push(
            Declaration {
                name,
                len: starts.len(),
                description,
                causality: Causality::Parameter,
                variability,
                initial: None,
            },
            Kind::Real {
                attrs,
                starts: starts.to_vec(),
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
        )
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
        self.push(
            Declaration {
                name,
                len: 1,
                description,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: None,
            },
            Kind::Boolean {
                start: Some(start),
                get: Box::new(move |m, _| get(m)),
                set: Some(Box::new(move |m, _, x| set(m, x))),
            },
        )[0]
    }

    /// A fixed String parameter.
    pub fn string_parameter(
        &mut self,
        name: &str,
        start: &'static str,
        description: &str,
        get: impl Fn(&M) -> &str + Send + Sync + 'static,
        set: impl Fn(&mut M, &str) -> Result<(), String> + Send + Sync + 'static,
    ) -> u32 {
        self.push(
            Declaration {
                name,
                len: 1,
                description,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: None,
            },
            Kind::String {
                start: Some(start),
                get: Box::new(get),
                set: Some(Box::new(set)),
            },
        )[0]
    }

    /// A fixed `UInt64` structural parameter (FMI 3.0) in `range`, set in
    /// Configuration Mode: the row count of the sized arrays that name it.
    pub fn structural_parameter(
        &mut self,
        name: &str,
        start: u64,
        range: (u64, u64),
        description: &str,
        get: impl Fn(&M) -> u64 + Send + Sync + 'static,
        set: impl Fn(&mut M, u64) + Send + Sync + 'static,
    ) -> u32 {
        if !(range.0..=range.1).contains(&start) {
            self.errors.push(format!("{name}: start {start} outside {range:?}"));
        }
        self.push(
            Declaration {
                name,
                len: 1,
                description,
                causality: Causality::StructuralParameter,
                variability: Variability::Fixed,
                initial: None,
            },
            Kind::UInt64 {
                start,
                range,
                get: Box::new(get),
                set: Box::new(set),
            },
        )[0]
    }

    /// Makes the variable just declared at `vr` an array of `rows(model)`
    /// rows of `columns` (row-major), its row count the structural parameter
    /// `rows_vr`; its start values (if any) are one row's, repeated.
    fn size_by(
        &mut self,
        vr: u32,
        (rows_vr, columns): (u32, usize),
        rows: impl Fn(&M) -> usize + Send + Sync + 'static,
        read_row: Option<ReadRow<M>>,
    ) {
        if !(1..=MAX_SIZED_COLUMNS).contains(&columns) {
            self.errors.push(format!(
                "a sized array has 1 to {MAX_SIZED_COLUMNS} columns, not {columns}"
            ));
            return;
        }
        let structural = self
            .scalars
            .get(rows_vr as usize)
            .map(|s| &self.variables[s.variable])
            .is_some_and(|v| matches!(v.kind, Kind::UInt64 { .. }));
        if !structural {
            self.errors
                .push(format!("value reference {rows_vr} is not a structural parameter"));
            return;
        }
        let variable = self.scalars[vr as usize].variable;
        self.variables[variable].dimension = Some(Dimension {
            rows_value_reference: rows_vr,
            columns,
            rows: Box::new(rows),
            read_row,
        });
    }

    /// A Real output array `name[N, columns]` (FMI 3.0), `N` the structural
    /// parameter `rows_vr`; `read_row(model, i, row)` writes row `i` (its
    /// `columns` values). A read of the array reads it row by row; a single
    /// element, through one row.
    #[allow(clippy::too_many_arguments)]
    pub fn sized_output<G>(
        &mut self,
        name: &str,
        (rows_vr, columns): (u32, usize),
        rows: impl Fn(&M) -> usize + Send + Sync + 'static,
        attrs: RealAttrs,
        description: &str,
        read_row: G,
    ) -> u32
    where
        G: Fn(&M, usize, &mut [f64]) + Send + Sync + 'static,
    {
        let read_row = Arc::new(read_row);
        let of_element = Arc::clone(&read_row);
        let get = move |m: &M, k: usize| {
            let mut row = [f64::NAN; MAX_SIZED_COLUMNS];
            match (k.checked_div(columns), row.get_mut(..columns)) {
                (Some(i), Some(row)) => of_element(m, i, row),
                // Columns outside 1..=MAX_SIZED_COLUMNS: refused by `size_by`.
                _ => return f64::NAN,
            }
            row[k % columns]
        };
        let vr = self.output(name, 1, attrs, description, get)[0];
        self.size_by(
            vr,
            (rows_vr, columns),
            rows,
            Some(Box::new(move |m: &M, i: usize, row: &mut [f64]| read_row(m, i, row))),
        );
        vr
    }

    /// A Real parameter array `name[N]` (FMI 3.0), every element starting
    /// at `start`.
    #[allow(clippy::too_many_arguments)]
    pub fn sized_parameter<G, S>(
        &mut self,
        name: &str,
        rows_vr: u32,
        rows: impl Fn(&M) -> usize + Send + Sync + 'static,
        (start, variability): (f64, Variability),
        attrs: RealAttrs,
        description: &str,
        (get, set): (G, S),
    ) -> u32
    where
        G: Fn(&M, usize) -> f64 + Send + Sync + 'static,
        S: Fn(&mut M, usize, f64) + Send + Sync + 'static,
    {
        let vr = self.parameter(name, &[start], variability, attrs, description, get, set)[0];
        self.size_by(vr, (rows_vr, 1), rows, None);
        vr
    }

    /// A scalar Boolean output, discrete.
    pub fn boolean_output(
        &mut self,
        name: &str,
        description: &str,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
    ) -> u32 {
        self.discrete_boolean_output(name, description, move |m, _| get(m))
    }

    /// A Boolean output array `name[N]` (FMI 3.0), discrete.
    pub fn sized_boolean_output(
        &mut self,
        name: &str,
        rows_vr: u32,
        rows: impl Fn(&M) -> usize + Send + Sync + 'static,
        description: &str,
        get: impl Fn(&M, usize) -> bool + Send + Sync + 'static,
    ) -> u32 {
        let vr = self.discrete_boolean_output(name, description, get);
        self.size_by(vr, (rows_vr, 1), rows, None);
        vr
    }

    /// One discrete Boolean output, calculated, read through `get` (model,
    /// element index): what the scalar and the sized Boolean outputs share.
    fn discrete_boolean_output(
        &mut self,
        name: &str,
        description: &str,
        get: impl Fn(&M, usize) -> bool + Send + Sync + 'static,
    ) -> u32 {
        self.push(
            Declaration {
                name,
                len: 1,
                description,
                causality: Causality::Output,
                variability: Variability::Discrete,
                initial: Some(Initial::Calculated),
            },
            Kind::Boolean {
                start: None,
                get: Box::new(get),
                set: None,
            },
        )[0]
    }

    /// Real locals `name[1..n]` (continuous, computed by the model), read by
    /// `get(model, element)`: values a master may inspect, such as a
    /// continuous state that is not an output.
    pub fn local<G>(&mut self, name: &str, n: usize, attrs: RealAttrs, description: &str, get: G) -> Refs
    where
        G: Fn(&M, usize) -> f64 + Send + Sync + 'static,
    {
        self.push(
            Declaration {
                name,
                len: n,
                description,
                causality: Causality::Local,
                variability: Variability::Continuous,
                initial: Some(Initial::Calculated),
            },
            Kind::Real {
                attrs,
                starts: Vec::new(),
                get: Box::new(get),
                set: None,
            },
        )
    }

    /// Declares the scalar `state` a continuous state (the next one of the
    /// model's state vector) and adds its derivative, a local named
    /// `der(<state>)` in `unit` read by `get`. Returns the derivative's value
    /// reference.
    pub fn state_derivative<G>(&mut self, state: u32, unit: &'static str, description: &str, get: G) -> u32
    where
        G: Fn(&M) -> f64 + Send + Sync + 'static,
    {
        let Some(state_name) = self
            .scalars
            .get(state as usize)
            .map(|s| self.variables[s.variable].element_name(s.element))
        else {
            self.errors
                .push(format!("state_derivative: no scalar with value reference {state}"));
            return u32::MAX;
        };
        if self.continuous_states.iter().any(|p| p.state == state) {
            self.errors.push(format!("{state_name} is declared a state twice"));
        }
        let derivative = self.local(
            &format!("der({state_name})"),
            1,
            RealAttrs::unit(unit),
            description,
            move |m, _| get(m),
        )[0];
        self.scalars[derivative as usize].derivative_of = Some(state);
        self.continuous_states.push(StatePair { state, derivative });
        derivative
    }

    /// Declares that the scalars `refs` also depend directly on time.
    pub fn depends_on_time(&mut self, refs: &[u32]) {
        for &r in refs {
            match self.scalars.get_mut(r as usize) {
                Some(s) => s.depends_on_time = true,
                None => self
                    .errors
                    .push(format!("depends_on_time: no scalar with value reference {r}")),
            }
        }
    }

    /// Declares that the outputs `outputs` depend directly on the inputs
    /// `inputs` (for model exchange also: outputs and state derivatives on
    /// continuous states).
    pub fn depends(&mut self, outputs: &[u32], inputs: &[u32]) {
        for &o in outputs {
            match self.scalars.get_mut(o as usize) {
                Some(s) => s.depends_on.extend_from_slice(inputs),
                None => self.errors.push(format!("depends: no scalar with value reference {o}")),
            }
        }
    }

    /// Value references of the scalar named `name` or of every element of
    /// the variable `name`; records an error if there is neither.
    pub fn refs(&mut self, name: &str) -> Refs {
        let found = self.lookup(name);
        if found.is_empty() {
            self.errors.push(format!("no variable or scalar named {name}"));
        }
        found
    }

    fn lookup(&self, name: &str) -> Refs {
        if let Some(v) = self.variables.iter().find(|v| v.name == name) {
            return (0..v.len as u32).map(|i| v.first_value_reference + i).collect();
        }
        // An element `base[k]` (k from 1) of an array: found by its base
        // name and index, instead of formatting every element's name.
        let Some((base, k)) = name.strip_suffix(']').and_then(|s| s.rsplit_once('[')) else {
            return Refs::new();
        };
        let Ok(k) = k.parse::<usize>() else { return Refs::new() };
        self.variables
            .iter()
            .filter(|v| v.name == base && (1..=v.len).contains(&k) && v.element_name(k - 1) == name)
            .map(|v| v.first_value_reference + (k - 1) as u32)
            .collect()
    }

    /// Declares which knowns the outputs named `outputs` depend on at
    /// initialization (names as in [`TableBuilder::refs`]).
    pub fn initial_depends(&mut self, outputs: &[&str], knowns: &[&str]) {
        let known_refs: Vec<u32> = knowns.iter().flat_map(|k| self.refs(k)).collect();
        let output_refs: Vec<u32> = outputs.iter().flat_map(|o| self.refs(o)).collect();
        for o in output_refs {
            self.scalars[o as usize].initial_depends_on = Some(known_refs.clone());
        }
    }

    /// The finished table, or every declaration error found.
    pub fn build(self) -> Result<VariableTable<M>, String> {
        if !self.errors.is_empty() {
            return Err(format!("invalid variable table: {}", self.errors.join("; ")));
        }
        let by_name = self
            .scalars
            .iter()
            .enumerate()
            .map(|(vr, s)| (self.variables[s.variable].element_name(s.element), vr as u32))
            .collect();
        Ok(VariableTable {
            variables: self.variables,
            scalars: self.scalars,
            by_name,
            continuous_states: self.continuous_states,
        })
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Toy {
        x: [f64; 3],
        k: f64,
    }

    fn toy() -> TableBuilder<Toy> {
        let mut b = TableBuilder::<Toy>::default();
        b.output("y", 3, RealAttrs::unit("m"), "output", |m, i| m.x[i] * m.k);
        b.input(
            "x",
            &[0.0; 3],
            RealAttrs::unit("m"),
            "input",
            |m, i| m.x[i],
            |m, i, v| m.x[i] = v,
        );
        b.parameter(
            "k",
            &[2.0],
            Variability::Tunable,
            RealAttrs::unit("1").min(0.0),
            "gain",
            |m, _| m.k,
            |m, _, v| m.k = v,
        );
        b
    }

    #[test]
    fn scalars_are_numbered_in_order_and_found_by_name() {
        let table = toy().build().unwrap();
        assert_eq!(table.scalars().len(), 7);
        assert_eq!(table.value_reference("y[1]"), Some(0));
        assert_eq!(table.value_reference("x[3]"), Some(5));
        assert_eq!(table.value_reference("k"), Some(6));
        assert_eq!(table.scalar_name(4).as_deref(), Some("x[2]"));
        let (scalar, variable) = table.scalar(5).unwrap();
        assert_eq!((variable.name.as_str(), scalar.element), ("x", 2));
        assert!(table.scalar(7).is_none());
    }

    #[test]
    fn a_declaration_naming_an_unknown_variable_fails_the_build() {
        let mut b = toy();
        b.initial_depends(&["y"], &["no_such_thing"]);
        let err = b.build().err().unwrap();
        assert!(err.contains("no_such_thing"), "{err}");
        for not_an_element in ["x[0]", "x[4]", "x[+1]", "x[]", "k[1]", "x[1", "y[1]]"] {
            let mut b = toy();
            assert!(b.refs(not_an_element).is_empty(), "{not_an_element}");
        }
        let mut b = toy();
        b.depends(&[99], &[3]);
        assert!(b.build().err().unwrap().contains("99"));
        let mut b = toy();
        b.output("k", 1, RealAttrs::unit("1"), "again", |m, _| m.k);
        assert!(b.build().err().unwrap().contains("twice"));
    }

    #[test]
    fn dependencies_are_recorded_per_scalar() {
        let mut b = toy();
        let x = b.refs("x");
        b.depends(&[0, 1, 2], &x);
        b.initial_depends(&["y[2]"], &["k", "x[2]"]);
        let table = b.build().unwrap();
        assert_eq!(table.scalars()[0].depends_on, vec![3, 4, 5]);
        assert_eq!(table.scalars()[1].initial_depends_on, Some(vec![6, 4]));
        assert_eq!(table.scalars()[0].initial_depends_on, None);
    }

    #[test]
    fn a_state_derivative_is_a_named_local_that_knows_its_state() {
        let mut b = toy();
        let x = b.refs("x");
        let d = b.state_derivative(x[1], "m/s", "rate", |m| m.k);
        let table = b.build().unwrap();
        assert_eq!(table.scalar_name(d).as_deref(), Some("der(x[2])"));
        assert_eq!(table.scalars()[d as usize].derivative_of, Some(x[1]));
        assert_eq!(
            table.continuous_states(),
            [StatePair {
                state: x[1],
                derivative: d
            }]
        );
        let (_, v) = table.scalar(d).unwrap();
        assert_eq!(
            (v.causality, v.variability),
            (Causality::Local, Variability::Continuous)
        );
        let mut b = toy();
        b.state_derivative(99, "m/s", "no such state", |m| m.k);
        assert!(b.build().err().unwrap().contains("99"));
        let mut b = toy();
        b.state_derivative(0, "m/s", "once", |m| m.k);
        b.state_derivative(0, "m/s", "twice", |m| m.k);
        assert!(b.build().err().unwrap().contains("twice"));
    }

    #[test]
    fn declared_bounds_are_inclusive() {
        let a = RealAttrs::unit("K").min(200.0).max(400.0);
        assert!(a.contains(200.0) && a.contains(400.0) && a.contains(300.0));
        assert!(!a.contains(199.999) && !a.contains(400.001) && !a.contains(f64::NAN));
    }
}
