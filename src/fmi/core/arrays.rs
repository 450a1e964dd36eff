//! FMI 3.0 arrays whose size is a structural parameter, and Configuration
//! Mode, over a [`Session`]: one value reference stands for all the values
//! of such an array (row-major), so `nValues` is the sum over the value
//! references of the values each stands for (FMI 3.0 section 2.2.6.4); the
//! structural parameters (`UInt64`) are set in Configuration Mode only.
//!
//! A model without sized arrays is served by the scalar paths of
//! [`Session`] (one value per value reference); these methods give the same
//! answers for it.

use super::model::Model;
use super::session::{ModelState, Session};
use super::status::Status;
use super::table::{Causality, Dimension, Kind, Variable};
use hexa_airship_model::numerics::short;

impl<M: Model> Session<M> {
    /// How many values `vrs` name together now (`Err`: the first unknown
    /// value reference). Called before any value array is touched.
    pub fn values_named(&self, vrs: &[u32]) -> Result<usize, u32> {
        let (table, model) = (self.table(), self.model());
        vrs.iter().try_fold(0usize, |sum, &vr| match table.scalar(vr) {
            Some((_, variable)) => Ok(sum.saturating_add(variable.values_per_reference(model))),
            None => Err(vr),
        })
    }

    /// Enters Configuration Mode (from Instantiated only: this FMU has no
    /// tunable structural parameters, so Reconfiguration Mode is refused).
    pub fn enter_configuration_mode(&mut self, function: &str) -> Status {
        let structural = self
            .table()
            .variables()
            .iter()
            .any(|v| v.causality == Causality::StructuralParameter);
        if !structural {
            return self.fail(&format!("{function}: this FMU has no structural parameters"));
        }
        if self.state() != ModelState::Instantiated {
            return self.fail(&format!(
                "{function}: the structural parameters are fixed: Configuration Mode is entered from the instantiated state only, not from {}",
                self.state().name()
            ));
        }
        self.enter_state(ModelState::ConfigurationMode);
        Status::Ok
    }

    /// Leaves Configuration Mode for the instantiated state.
    pub fn exit_configuration_mode(&mut self, function: &str) -> Status {
        if self.state() != ModelState::ConfigurationMode {
            return self.fail(&format!("{function}: not in configuration mode"));
        }
        self.enter_state(ModelState::Instantiated);
        Status::Ok
    }

    /// Fails unless `vrs` stand for exactly `count` values now.
    fn check_count(&mut self, function: &str, vrs: &[u32], count: usize) -> Result<(), Status> {
        match self.values_named(vrs) {
            Ok(named) if named == count => Ok(()),
            Ok(named) => Err(self.fail(&format!(
                "{function}: {count} values given for value references that stand for {named}"
            ))),
            Err(vr) => Err(self.fail(&format!("{function}: unknown value reference {vr}"))),
        }
    }

    /// Reads Float64 values, a sized array's all at once; `values` must hold
    /// exactly [`Session::values_named`] values.
    pub fn get_real_values(&mut self, function: &str, vrs: &[u32], values: &mut [f64]) -> Status {
        if let Err(status) = self.check_count(function, vrs, values.len()) {
            return status;
        }
        let status = match self.bring_up_to_date(function) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let (table, model) = (self.table(), self.model());
        let mut at = 0;
        let mut refused = None;
        for &vr in vrs {
            match table.scalar(vr) {
                Some((
                    scalar,
                    variable @ Variable {
                        kind: Kind::Real { get, .. },
                        ..
                    },
                )) => {
                    let n = variable.values_per_reference(model);
                    let out = &mut values[at..at + n];
                    match &variable.dimension {
                        Some(Dimension {
                            columns,
                            read_row: Some(read_row),
                            ..
                        }) => {
                            for (i, row) in out.chunks_exact_mut((*columns).max(1)).enumerate() {
                                read_row(model, i, row);
                            }
                        }
                        _ => {
                            for (k, out) in out.iter_mut().enumerate() {
                                *out = get(model, scalar.element + k);
                            }
                        }
                    }
                    at += n;
                }
                Some((_, variable)) => {
                    refused = Some(format!(
                        "{} (value reference {vr}) is a {}, not a Float64",
                        variable.name,
                        variable.kind.type_name()
                    ));
                    break;
                }
                None => {
                    refused = Some(format!("unknown value reference {vr}"));
                    break;
                }
            }
        }
        if let Some(why) = refused {
            return self.fail(&format!("{function}: {why}"));
        }
        if let Some(i) = values.iter().position(|x| !x.is_finite()) {
            return self.fail(&format!(
                "{function}: value {i} = {} is not finite (please report this as a bug)",
                values[i]
            ));
        }
        status
    }

    /// Why the Float64 values for `vrs` cannot be set (each checked alone:
    /// settable now, finite, inside the declared range), or `None`.
    fn refuse_real_values(&self, vrs: &[u32], values: &[f64]) -> Option<String> {
        let (table, model) = (self.table(), self.model());
        let mut at = 0;
        for &vr in vrs {
            let Some((scalar, variable)) = table.scalar(vr) else {
                return Some(format!("unknown value reference {vr}"));
            };
            let Kind::Real { attrs, .. } = &variable.kind else {
                return Some(format!(
                    "{} (value reference {vr}) is a {}, not a Float64",
                    variable.name,
                    variable.kind.type_name()
                ));
            };
            if !self.settable(variable) {
                return Some(format!(
                    "{} is a {} {} and cannot be set in {}",
                    variable.element_name(scalar.element),
                    variable.variability.as_str(),
                    variable.causality.as_str(),
                    self.state().name()
                ));
            }
            let n = variable.values_per_reference(model);
            for (k, &x) in values[at..at + n].iter().enumerate() {
                if !(x.is_finite() && attrs.contains(x)) {
                    let name = if variable.is_sized() {
                        format!("{}[{}]", variable.name, k + 1)
                    } else {
                        variable.element_name(scalar.element)
                    };
                    return Some(format!(
                        "{name} = {} rejected: must be finite and inside its declared range [{}, {}] {}",
                        short(x),
                        short(attrs.min.unwrap_or(f64::NEG_INFINITY)),
                        short(attrs.max.unwrap_or(f64::INFINITY)),
                        attrs.unit
                    ));
                }
            }
            at += n;
        }
        None
    }

    /// Writes Float64 values, a sized array's all at once: every value is
    /// checked first, then all are written as one batch (tunable parameters
    /// between steps applied together, undone together if rejected).
    pub fn set_real_values(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> Status {
        if let Err(status) = self.check_count(function, vrs, values.len()) {
            return status;
        }
        if let Some(why) = self.refuse_real_values(vrs, values) {
            return self.fail(&format!("{function}: {why}"));
        }
        let table = self.shared_table();
        let parameters = vrs.iter().any(|&vr| {
            table
                .scalar(vr)
                .is_some_and(|(_, v)| v.causality == Causality::Parameter)
        });
        self.write_batch(function, parameters, |model| {
            let mut at = 0;
            for &vr in vrs {
                if let Some((scalar, variable)) = table.scalar(vr)
                    && let Kind::Real { set: Some(set), .. } = &variable.kind
                {
                    let n = variable.values_per_reference(model);
                    for (k, &x) in values[at..at + n].iter().enumerate() {
                        set(model, scalar.element + k, x);
                    }
                    at += n;
                }
            }
            Ok(())
        })
    }

    /// Reads Boolean values, a sized array's all at once (`values` must hold
    /// [`Session::values_named`] values). Every value reference is checked
    /// first: nothing is written unless all are Booleans.
    pub fn get_boolean_values(&mut self, function: &str, vrs: &[u32], values: &mut [bool]) -> Status {
        if let Err(status) = self.check_count(function, vrs, values.len()) {
            return status;
        }
        let table = self.table();
        let refused = vrs.iter().find_map(|&vr| match table.scalar(vr) {
            Some((
                _,
                Variable {
                    kind: Kind::Boolean { .. },
                    ..
                },
            )) => None,
            Some((_, variable)) => Some(format!(
                "{function}: {} (value reference {vr}) is a {}, not a Boolean",
                variable.name,
                variable.kind.type_name()
            )),
            None => Some(format!("{function}: unknown value reference {vr}")),
        });
        if let Some(why) = refused {
            return self.fail(&why);
        }
        let model = self.model();
        let mut at = 0;
        for &vr in vrs {
            if let Some((
                scalar,
                variable @ Variable {
                    kind: Kind::Boolean { get, .. },
                    ..
                },
            )) = table.scalar(vr)
            {
                let n = variable.values_per_reference(model);
                for (k, out) in values[at..at + n].iter_mut().enumerate() {
                    *out = get(model, scalar.element + k);
                }
                at += n;
            }
        }
        Status::Ok
    }

    /// Reads UInt64 values (structural parameters: one value each).
    pub fn get_uint64(&mut self, function: &str, vrs: &[u32], values: &mut [u64]) -> Status {
        if vrs.len() != values.len() {
            return self.fail(&format!(
                "{function}: {} values for {} value references",
                values.len(),
                vrs.len()
            ));
        }
        let (table, model) = (self.table(), self.model());
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            match table.scalar(vr) {
                Some((
                    _,
                    Variable {
                        kind: Kind::UInt64 { get, .. },
                        ..
                    },
                )) => *out = get(model),
                Some((_, variable)) => {
                    let why = format!(
                        "{function}: {} (value reference {vr}) is a {}, not a UInt64",
                        variable.name,
                        variable.kind.type_name()
                    );
                    return self.fail(&why);
                }
                None => return self.fail(&format!("{function}: unknown value reference {vr}")),
            }
        }
        Status::Ok
    }

    /// Writes UInt64 values (structural parameters, in Configuration Mode),
    /// each checked against its range first.
    pub fn set_uint64(&mut self, function: &str, vrs: &[u32], values: &[u64]) -> Status {
        if vrs.len() != values.len() {
            return self.fail(&format!(
                "{function}: {} values for {} value references",
                values.len(),
                vrs.len()
            ));
        }
        let table = self.shared_table();
        for (&vr, &x) in vrs.iter().zip(values) {
            let why = match table.scalar(vr) {
                None => format!("unknown value reference {vr}"),
                Some((_, variable)) => match &variable.kind {
                    Kind::UInt64 { .. } if !self.settable(variable) => format!(
                        "{} is a structural parameter: it is set in configuration mode (fmi3EnterConfigurationMode), not in {}",
                        variable.name,
                        self.state().name()
                    ),
                    Kind::UInt64 { range, .. } if !(range.0..=range.1).contains(&x) => format!(
                        "{} = {x} rejected: outside its declared range [{}, {}]",
                        variable.name, range.0, range.1
                    ),
                    Kind::UInt64 { .. } => continue,
                    other => format!(
                        "{} (value reference {vr}) is a {}, not a UInt64",
                        variable.name,
                        other.type_name()
                    ),
                },
            };
            return self.fail(&format!("{function}: {why}"));
        }
        self.write_batch(function, true, |model| {
            for (&vr, &x) in vrs.iter().zip(values) {
                if let Some((_, variable)) = table.scalar(vr)
                    && let Kind::UInt64 { set, .. } = &variable.kind
                {
                    set(model, x);
                }
            }
            Ok(())
        })
    }
}
