//! The `<UnitDefinitions>` element, the same in FMI 2.0 and 3.0 (and its
//! `<BaseUnit>` in SSP): the units a table uses, with their SI base-unit
//! exponents and display units, in [`units::UNITS`] order.

use super::{Kind, VariableTable, units};
use serde::Serialize;
use std::collections::BTreeSet;

/// `<UnitDefinitions>`.
#[derive(Serialize)]
pub struct UnitDefinitions {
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

/// `<BaseUnit>`: the nonzero exponents of kg, m, s, K, rad.
#[derive(Serialize)]
pub struct BaseUnit {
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

impl BaseUnit {
    /// The base-unit exponents of `unit`.
    pub fn of(unit: &units::UnitDef) -> Self {
        let nonzero = |x: i32| (x != 0).then_some(x);
        Self {
            kg: nonzero(unit.base[0]),
            m: nonzero(unit.base[1]),
            s: nonzero(unit.base[2]),
            k: nonzero(unit.base[3]),
            rad: nonzero(unit.base[4]),
        }
    }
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

/// The units of the table's real variables and the `extra` ones (e.g. FMI
/// 3.0's `time`, in s); an undefined unit or display unit is an error.
pub fn unit_definitions<M>(table: &VariableTable<M>, extra: &[&'static str]) -> Result<UnitDefinitions, String> {
    let mut used: BTreeSet<&str> = extra.iter().copied().collect();
    for v in table.variables() {
        if let Kind::Real { attrs, .. } = &v.kind {
            let def =
                units::find(attrs.unit).ok_or_else(|| format!("{}: unit {} is not defined", v.name, attrs.unit))?;
            if let Some(d) = attrs.display_unit
                && !def.display.iter().any(|x| x.name == d)
            {
                return Err(format!(
                    "{}: display unit {d} is not defined for {}",
                    v.name, attrs.unit
                ));
            }
            used.insert(attrs.unit);
        }
    }
    Ok(UnitDefinitions {
        units: units::UNITS
            .iter()
            .filter(|u| used.contains(u.name))
            .map(|u| UnitXml {
                name: u.name,
                base_unit: BaseUnit::of(u),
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
            .collect(),
    })
}
