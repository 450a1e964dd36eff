//! What the harness knows of the three models: the GUID a master reads from
//! each model description, and each scalar variable's value reference, type,
//! causality, variability, declared range and start value. Read once from the
//! library's own tables (the source of the committed model descriptions).

use hexa_airship::fmi::core::{Causality, CoSimulation, Kind, Variability};
use hexa_airship::fmi::fmi2::Fmi2Description;
use hexa_airship::fmi::{ClosedLoopFmu, ControllerFmu, PlantFmu};

/// The three FMUs of the binary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// `HexaAirshipPlant`.
    Plant,
    /// `HexaAirshipController`.
    Controller,
    /// `HexaAirship` (the closed loop).
    ClosedLoop,
}

impl ModelKind {
    /// All three, in a fixed order.
    pub const ALL: [ModelKind; 3] = [ModelKind::Plant, ModelKind::Controller, ModelKind::ClosedLoop];

    /// Index into [`Models::of`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// The FMI 2.0 type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// `Real`.
    Real,
    /// `Boolean`.
    Boolean,
    /// `String`.
    String,
}

/// One scalar variable as the model description declares it.
#[derive(Debug, Clone)]
pub struct VarInfo {
    /// Value reference.
    pub vr: u32,
    /// Scalar name, e.g. `r[3]`.
    pub name: String,
    /// Type.
    pub kind: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Declared minimum (Reals).
    pub min: Option<f64>,
    /// Declared maximum (Reals).
    pub max: Option<f64>,
    /// Start value (Real parameters and inputs).
    pub start: Option<f64>,
}

/// One model as a master sees it.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    /// Which model.
    pub kind: ModelKind,
    /// `modelIdentifier`.
    pub identifier: &'static str,
    /// The GUID of its model description.
    pub guid: String,
    /// Every scalar variable, in value-reference order.
    pub vars: Vec<VarInfo>,
}

impl ModelInfo {
    fn of<M: CoSimulation>(kind: ModelKind) -> Self {
        let table = M::build_table().unwrap_or_else(|e| panic!("{}: {e}", M::IDENTIFIER));
        let guid = Fmi2Description::of::<M>(&table)
            .unwrap_or_else(|e| panic!("{}: {e}", M::IDENTIFIER))
            .guid;
        let vars = table
            .scalars()
            .iter()
            .enumerate()
            .map(|(vr, scalar)| {
                let variable = &table.variables()[scalar.variable];
                let (kind, min, max, start) = match &variable.kind {
                    Kind::Real { attrs, starts, .. } => {
                        (VarType::Real, attrs.min, attrs.max, starts.get(scalar.element).copied())
                    }
                    Kind::Boolean { .. } => (VarType::Boolean, None, None, None),
                    Kind::String { .. } => (VarType::String, None, None, None),
                    // FMI 3.0 only (the ensemble's N): never in an FMI 2.0 model,
                    // whose description would have failed above.
                    Kind::UInt64 { .. } => panic!("{}: a UInt64 in an FMI 2.0 model", M::IDENTIFIER),
                };
                VarInfo {
                    vr: vr as u32,
                    name: variable.element_name(scalar.element),
                    kind,
                    causality: variable.causality,
                    variability: variable.variability,
                    min,
                    max,
                    start,
                }
            })
            .collect();
        Self {
            kind,
            identifier: M::IDENTIFIER,
            guid,
            vars,
        }
    }

    /// The variable behind `vr`, if there is one.
    pub fn var(&self, vr: u32) -> Option<&VarInfo> {
        self.vars.get(vr as usize).filter(|v| v.vr == vr)
    }

    /// The variables of one type.
    pub fn of_type(&self, kind: VarType) -> Vec<&VarInfo> {
        self.vars.iter().filter(|v| v.kind == kind).collect()
    }
}

/// The three models.
#[derive(Debug, Clone)]
pub struct Models {
    infos: [ModelInfo; 3],
}

impl Models {
    /// Reads the three tables (a few milliseconds: do it once).
    pub fn load() -> Self {
        Self {
            infos: [
                ModelInfo::of::<PlantFmu>(ModelKind::Plant),
                ModelInfo::of::<ControllerFmu>(ModelKind::Controller),
                ModelInfo::of::<ClosedLoopFmu>(ModelKind::ClosedLoop),
            ],
        }
    }

    /// One model.
    pub fn of(&self, kind: ModelKind) -> &ModelInfo {
        &self.infos[kind.index()]
    }
}
