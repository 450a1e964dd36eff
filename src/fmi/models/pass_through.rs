//! `HexaPassThrough`: a benchmark baseline, not a product FMU. Its outputs
//! `y[i]` are its inputs `u[i]`, and it has as many outputs as `HexaAirship`,
//! so a master that flies both the same way (FMPy's `simulate_fmu` reading
//! every output at each communication point) pays the same FMI and importer
//! cost for both: the difference is the airship model alone.
//!
//! It is built from the same core traits and answers through the same entry
//! points as the three product models, but it is listed only among the bench
//! models of [`super::registry`]: it is not in `modelDescription/` and is
//! packaged only by `make bench-fmus`, into `target/fmu/bench/`.

use crate::fmi::core::{
    CoSimulation, DefaultExperiment, Model, Outcome, RealAttrs, StepError, TableBuilder, VariableTable,
};
use serde::{Deserialize, Serialize};

/// Number of outputs, and of inputs: `HexaAirship`'s count of Real outputs
/// (a test keeps the two equal; its one Boolean output, `thrust_saturated`,
/// is not mirrored).
pub const PASS_THROUGH_WIDTH: usize = 45;

/// Largest magnitude accepted on an input (a declared range, so that no
/// infinity or absurd value is ever passed on).
const INPUT_BOUND: f64 = 1e12;

/// The pass-through model's data: its inputs (the outputs are the same values).
#[derive(Clone, Serialize, Deserialize)]
pub struct PassThroughFmu {
    inputs: Vec<f64>,
}

impl Model for PassThroughFmu {
    const IDENTIFIER: &'static str = "HexaPassThrough";
    const DESCRIPTION: &'static str =
        "Benchmark baseline: outputs y = inputs u, as many as HexaAirship's outputs (no physics)";

    fn build_table() -> Result<VariableTable<Self>, String> {
        let mut b = TableBuilder::<Self>::default();
        let outputs = b.output(
            "y",
            PASS_THROUGH_WIDTH,
            RealAttrs::unit("1"),
            "Output y[i] = u[i]",
            |m, i| m.inputs[i],
        );
        let inputs = b.input(
            "u",
            &[0.0; PASS_THROUGH_WIDTH],
            RealAttrs::unit("1").min(-INPUT_BOUND).max(INPUT_BOUND),
            "Input u[i], passed to y[i]",
            |m, i| m.inputs[i],
            |m, i, x| m.inputs[i] = x,
        );
        for (&y, &u) in outputs.iter().zip(&inputs) {
            b.depends(&[y], &[u]);
        }
        b.build()
    }

    fn default_experiment() -> DefaultExperiment {
        super::blocks::whole_mission_experiment(0.01)
    }

    fn new() -> Result<Self, String> {
        Ok(Self {
            inputs: vec![0.0; PASS_THROUGH_WIDTH],
        })
    }

    fn initialize(&mut self, _start_time_s: f64) -> Result<(), String> {
        Ok(())
    }

    fn apply_tunables(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn revalidate(&mut self) -> Result<(), String> {
        if self.inputs.len() == PASS_THROUGH_WIDTH {
            Ok(())
        } else {
            Err(format!(
                "{} inputs saved, {PASS_THROUGH_WIDTH} expected",
                self.inputs.len()
            ))
        }
    }

    fn documentation_html() -> &'static str {
        "<p>A benchmark baseline built with the same FMI layer as the airship FMUs: each output y[i] is the input u[i], \
         and a step only advances the clock. Flying it as the airship is flown measures the cost of the FMI calls and of \
         the importer; the airship's time minus this one's is the airship model.</p>"
    }
}

impl CoSimulation for PassThroughFmu {
    fn substeps_for(&self, _dt_s: f64) -> f64 {
        1.0
    }

    fn do_step(&mut self, _t_s: f64, _dt_s: f64) -> Result<Outcome, StepError> {
        Ok(Outcome::Ok)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::fmi::core::{Causality, Logger, ModelState, Session, Status};
    use crate::fmi::models::ClosedLoopFmu;
    use std::sync::Arc;

    #[test]
    fn as_many_outputs_as_the_airship() {
        // The Real outputs: the Boolean thrust_saturated is one value of another type.
        let count = |causality| {
            let airship = ClosedLoopFmu::build_table().unwrap();
            airship
                .scalars()
                .iter()
                .map(|s| &airship.variables()[s.variable])
                .filter(|v| v.causality == causality && matches!(v.kind, crate::fmi::core::Kind::Real { .. }))
                .count()
        };
        assert_eq!(count(Causality::Output), PASS_THROUGH_WIDTH);
    }

    #[test]
    fn outputs_are_the_inputs_after_a_step() {
        let table = Arc::new(PassThroughFmu::build_table().unwrap());
        let u: Vec<u32> = (0..PASS_THROUGH_WIDTH)
            .map(|i| table.value_reference(&format!("u[{}]", i + 1)).unwrap())
            .collect();
        let y: Vec<u32> = (0..PASS_THROUGH_WIDTH)
            .map(|i| table.value_reference(&format!("y[{}]", i + 1)).unwrap())
            .collect();
        let mut session = Session::<PassThroughFmu>::new(table, Logger::silent())
            .map_err(|e| e.1)
            .unwrap();
        assert_eq!(session.enter_initialization_mode("enter"), Status::Ok);
        assert_eq!(
            session.exit_initialization_mode("exit", ModelState::StepMode),
            Status::Ok
        );
        let values: Vec<f64> = (0..PASS_THROUGH_WIDTH).map(|i| 0.5 * i as f64 - 3.0).collect();
        assert_eq!(session.set_real("set", &u, &values), Status::Ok);
        assert_eq!(session.do_step("step", 0.0, 0.01), Status::Ok);
        let mut read = vec![f64::NAN; PASS_THROUGH_WIDTH];
        assert_eq!(session.get_real("get", &y, &mut read), Status::Ok);
        assert_eq!(read, values);
        // Out of the declared range: refused, the old value kept.
        assert_eq!(session.set_real("set", &u[..1], &[2.0 * INPUT_BOUND]), Status::Error);
        assert_eq!(session.get_real("get", &y[..1], &mut read[..1]), Status::Ok);
        assert_eq!(read[0], values[0]);
    }
}
