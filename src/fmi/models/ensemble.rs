//! `HexaAirshipEnsemble`: N `HexaAirship` closed loops at N ambients `(T, p)`
//! in one FMI 3.0 co-simulation FMU, flown in lockstep by
//! [`hexa_airship_model::sim::Ensemble`] (SIMD lanes, threads). The parameters other than
//! the ambient, the mission and the clock are shared; each vehicle's outputs
//! are those of a `HexaAirship` at its `(T, p)`, bit for bit (docs/model.md
//! sections 2 and 7).
//!
//! The arrays are FMI 3.0 arrays whose row count is the structural
//! parameter `N` (set in Configuration Mode): `T_amb[N]`, `p_amb[N]`
//! (tunable parameters), `r[N,3]`, `v[N,3]`, `phi[N]`, `theta[N]`, `psi[N]`,
//! `F_cmd[N]`, `T_cmd[N,3]`, `F_b[N]`, `diverged[N]` and `thrust_saturated[N]` (outputs). The
//! outputs have `N` rows from `fmi3EnterInitializationMode` on (before it,
//! as many as the ensemble last built).
//!
//! A vehicle whose state stops being finite, or leaves the physical range
//! of `HexaAirship` ([`check_state`]), stops: it keeps its last good state
//! and command, `diverged[i]` turns true, and the step returns a Warning
//! naming it; the others fly on, their bits unchanged.
//!
//! The outputs are worked out when read, for the rows read, from the
//! ensemble as it is then (a step does no work for them): a row's values
//! share one read of the vehicle's state or command, and the Euler angles
//! of a vehicle are worked out once for `phi`, `theta` and `psi` (a memo per
//! vehicle keyed by the bits of its quaternion, so never stale). A step
//! allocates nothing: what the physical-range stop needs is kept in a
//! buffer reused step after step. A changed `T_amb[i]` or `p_amb[i]`
//! rebuilds vehicle `i` alone.

use super::attitude_outputs::AttitudeOutputs;
use super::blocks::{
    FliesClosedLoop, MissionLegs, PRESSURE_RANGE_PA, TEMPERATURE_RANGE_K, check_integration_step, check_restored_state,
    check_state, closed_loop_parameters, hover_beyond_force_bound, thrust_saturated_description,
};
use super::ensemble_state::EnsembleDynamics;
use super::ensemble_step_start::StepStart;
use crate::fmi::core::{
    CoSimulation, DefaultExperiment, Model, Outcome, RealAttrs, StepError, TableBuilder, Variability, VariableTable,
};
use hexa_airship_model::control::ControllerOutput;
use hexa_airship_model::frames::Euler123;
use hexa_airship_model::params::Ambient;
use hexa_airship_model::physics::{PlantState, StaticBalance};
use hexa_airship_model::sim::{ClosedLoopConfig, Ensemble, ThrustVerdict, ThrustWatch, VehicleStatus};
use serde::{Deserialize, Serialize};
use std::cell::Cell;

/// Declared range of `N`, the number of vehicles.
pub const VEHICLE_COUNT_RANGE: (u64, u64) = (1, 100_000);
/// How many vehicles a warning names one by one (the rest are counted).
const MAX_VEHICLES_NAMED: usize = 8;
/// Start value of `N`: one lane group.
pub const VEHICLE_COUNT_START: u64 = 8;

/// The ensemble FMU's data. Its saved form (a private `Saved`) holds the parameters
/// and the ensemble's dynamics (`ensemble_state::EnsembleDynamics`); the ensemble is rebuilt from them.
#[derive(Clone, Serialize, Deserialize)]
#[serde(into = "Saved", try_from = "Saved")]
pub struct EnsembleFmu {
    config: ClosedLoopConfig,
    legs: MissionLegs,
    /// One per vehicle: `N` of them.
    ambients: Vec<Ambient>,
    running: Ensemble,
    /// One per vehicle of `running`: whether its vertical force command has
    /// stayed at `F_max[3]` (the output `thrust_saturated[i]`).
    thrust: Vec<ThrustWatch>,
    /// The configuration `running` was built from: a tunable batch that
    /// leaves it so changes ambients only (each changed vehicle rebuilt alone).
    flown: ClosedLoopConfig,
    /// Each vehicle at the start of the step being taken (the physical-range stop).
    step_start: StepStart,
    /// One per vehicle of `running`: its Euler angles as last read.
    attitude: Vec<Cell<AttitudeOutputs>>,
}

/// What a saved FMU state holds.
#[derive(Serialize, Deserialize)]
struct Saved {
    config: ClosedLoopConfig,
    legs: MissionLegs,
    ambients: Vec<Ambient>,
    start_time_s: f64,
    /// None while `N` was changed in Configuration Mode and the ensemble not
    /// yet rebuilt for it (before initialization, which rebuilds it anyway).
    dynamics: Option<EnsembleDynamics>,
    /// One per vehicle of the dynamics (none in a state saved before they
    /// existed; ignored without dynamics).
    #[serde(default)]
    thrust: Vec<ThrustWatch>,
}

impl From<EnsembleFmu> for Saved {
    fn from(m: EnsembleFmu) -> Self {
        Self {
            start_time_s: m.running.start_time_s(),
            dynamics: (m.running.len() == m.ambients.len()).then(|| EnsembleDynamics::of(&m.running)),
            config: m.config,
            legs: m.legs,
            ambients: m.ambients,
            thrust: m.thrust,
        }
    }
}

impl TryFrom<Saved> for EnsembleFmu {
    type Error = String;
    /// The ensemble of the saved parameters, with the saved dynamics; the
    /// session checks every value against its range and then calls
    /// [`Model::revalidate`], which rebuilds it again from checked values.
    fn try_from(saved: Saved) -> Result<Self, String> {
        let n = saved.ambients.len() as u64;
        if !(VEHICLE_COUNT_RANGE.0..=VEHICLE_COUNT_RANGE.1).contains(&n) {
            return Err(format!("the saved state has {n} vehicles"));
        }
        let mut running =
            Ensemble::new_at(&saved.config, &saved.ambients, saved.start_time_s).map_err(|e| e.to_string())?;
        if let Some(dynamics) = &saved.dynamics {
            dynamics.restore_into(&mut running)?;
        }
        let mut thrust = saved.thrust;
        // No dynamics (N changed in Configuration Mode): the watches of the old N go.
        if saved.dynamics.is_none() || thrust.is_empty() {
            thrust = vec![ThrustWatch::default(); running.len()];
        }
        if thrust.len() != running.len() {
            return Err(format!(
                "the saved state has {} thrust watches for {} vehicles",
                thrust.len(),
                running.len()
            ));
        }
        Ok(Self {
            attitude: vec![Cell::default(); running.len()],
            flown: saved.config.clone(),
            config: saved.config,
            legs: saved.legs,
            ambients: saved.ambients,
            running,
            thrust,
            step_start: StepStart::default(),
        })
    }
}

impl EnsembleFmu {
    /// The ensemble flying now (for tests and tools).
    pub fn ensemble(&self) -> &Ensemble {
        &self.running
    }
    /// Vehicle `i`'s state, if there is such a vehicle.
    fn state(&self, vehicle: usize) -> Option<PlantState> {
        (vehicle < self.running.len()).then(|| self.running.state(vehicle))
    }
    /// Vehicle `i`'s Euler angles (1-2-3), through its memo, if there is such a vehicle.
    fn euler(&self, vehicle: usize) -> Option<Euler123> {
        let state = self.state(vehicle)?;
        Some(match self.attitude.get(vehicle) {
            Some(memo) => AttitudeOutputs::euler_through(memo, &state),
            None => state.euler(),
        })
    }
    /// Vehicle `i`'s held controller output, if there is such a vehicle.
    fn held(&self, vehicle: usize) -> Option<ControllerOutput> {
        (vehicle < self.running.len()).then(|| self.running.held_output(vehicle))
    }
    /// The configuration the ensemble is built from: the parameters, with the
    /// controller's design model the plant's Table 1 (as in HexaAirship) and
    /// the mission's legs those set.
    fn config_to_fly(&self) -> ClosedLoopConfig {
        let mut config = self.config.clone();
        config.controller.design_vehicle = config.vehicle.clone();
        config.mission.legs = self.legs.legs.clone();
        config
    }
    /// The ensemble at the parameters, its clock at 0 (the session gives
    /// each step's time since the start of the run); [`Self::fly`] makes it the one flying.
    fn rebuild(&mut self) -> Result<Ensemble, String> {
        check_integration_step(self.config.integration_step_s, &self.config.vehicle)?;
        self.config = self.config_to_fly();
        let mut running = Ensemble::new(&self.config, &self.ambients).map_err(|e| e.to_string())?;
        running.set_threads(self.running.threads());
        Ok(running)
    }
    /// Flies `running`, built by [`Self::rebuild`] from the configuration now.
    fn fly(&mut self, running: Ensemble) {
        self.attitude.resize(running.len(), Cell::default());
        self.running = running;
        self.flown = self.config.clone();
    }
}

/// Writes one row of an output: the values of its vehicle, NaN for no such
/// vehicle (which the row count of the outputs never asks for).
fn write_row<V: IntoIterator<Item = f64>>(row: &mut [f64], values: Option<V>) {
    match values {
        Some(values) => {
            for (out, x) in row.iter_mut().zip(values) {
                *out = x;
            }
        }
        None => row.fill(f64::NAN),
    }
}

/// Declares the ensemble's variables (value references in this order).
fn declare(b: &mut TableBuilder<EnsembleFmu>) {
    let n = b.structural_parameter(
        "N",
        VEHICLE_COUNT_START,
        VEHICLE_COUNT_RANGE,
        "Number of vehicles N: the rows of every array (set in Configuration Mode)",
        |m| m.ambients.len() as u64,
        |m, n| m.ambients.resize(n as usize, Ambient::NOMINAL),
    );
    let rows = |m: &EnsembleFmu| m.running.len();
    let angle = |min: f64, max: f64| RealAttrs::unit("rad").display("deg").min(min).max(max);
    let pi = std::f64::consts::PI;
    b.sized_output(
        "r",
        (n, 3),
        rows,
        RealAttrs::unit("m"),
        "Position of B in S_G (z up) of each vehicle, row i = vehicle i",
        |m, i, row| write_row(row, m.state(i).map(|s| s.position().data.0[0])),
    );
    b.sized_output(
        "v",
        (n, 3),
        rows,
        RealAttrs::unit("m/s"),
        "Velocity of B in S_G of each vehicle",
        |m, i, row| write_row(row, m.state(i).map(|s| s.velocity().data.0[0])),
    );
    b.sized_output(
        "phi",
        (n, 1),
        rows,
        angle(-pi, pi),
        "Roll angle phi of each vehicle, 1-2-3 Euler sequence",
        |m, i, row| write_row(row, m.euler(i).map(|e| [e.phi])),
    );
    b.sized_output(
        "theta",
        (n, 1),
        rows,
        angle(-pi / 2.0, pi / 2.0),
        "Pitch angle theta of each vehicle, 1-2-3 Euler sequence",
        |m, i, row| write_row(row, m.euler(i).map(|e| [e.theta])),
    );
    b.sized_output(
        "psi",
        (n, 1),
        rows,
        angle(-pi, pi),
        "Yaw angle psi of each vehicle, 1-2-3 Euler sequence",
        |m, i, row| write_row(row, m.euler(i).map(|e| [e.psi])),
    );
    b.sized_output(
        "F_cmd",
        (n, 1),
        rows,
        RealAttrs::unit("N").min(0.0),
        "Force magnitude command |Fbar_G| (32) of each vehicle",
        |m, i, row| write_row(row, m.held(i).map(|h| [h.force_magnitude_cmd_n])),
    );
    b.sized_output(
        "T_cmd",
        (n, 3),
        rows,
        RealAttrs::unit("N.m"),
        "Torque command Tbar_c in S_B (37) of each vehicle",
        |m, i, row| write_row(row, m.held(i).map(|h| h.torque_cmd_b_n_m.data.0[0])),
    );
    b.sized_output(
        "F_b",
        (n, 1),
        rows,
        RealAttrs::unit("N").min(0.0),
        "Aerostatic lift V g rho_air (7) of each vehicle",
        |m, i, row| write_row(row, (i < m.running.len()).then(|| [m.running.lift_n(i)])),
    );
    b.sized_boolean_output(
        "diverged",
        n,
        rows,
        "True once the vehicle stopped: its state stopped being finite or left the physical range; it keeps its last good state",
        |m, i| i < m.running.len() && m.running.status(i) != VehicleStatus::Flying,
    );
    let watch_rows = |m: &EnsembleFmu| m.running.len();
    let ambient_rows = |m: &EnsembleFmu| m.ambients.len();
    b.sized_parameter(
        "T_amb",
        n,
        ambient_rows,
        (Ambient::NOMINAL.temperature_k, Variability::Tunable),
        RealAttrs::unit("K")
            .display("degC")
            .min(TEMPERATURE_RANGE_K.0)
            .max(TEMPERATURE_RANGE_K.1),
        "Ambient temperature T of each vehicle's air and helium (56); tunable, effective from the next step",
        (
            |m: &EnsembleFmu, i| m.ambients.get(i).map_or(f64::NAN, |a| a.temperature_k),
            |m: &mut EnsembleFmu, i, x| {
                if let Some(a) = m.ambients.get_mut(i) {
                    a.temperature_k = x;
                }
            },
        ),
    );
    b.sized_parameter(
        "p_amb",
        n,
        ambient_rows,
        (Ambient::NOMINAL.pressure_pa, Variability::Tunable),
        RealAttrs::unit("Pa")
            .display("atm")
            .min(PRESSURE_RANGE_PA.0)
            .max(PRESSURE_RANGE_PA.1),
        "Ambient pressure p of each vehicle's air and helium (56); tunable, effective from the next step",
        (
            |m: &EnsembleFmu, i| m.ambients.get(i).map_or(f64::NAN, |a| a.pressure_pa),
            |m: &mut EnsembleFmu, i, x| {
                if let Some(a) = m.ambients.get_mut(i) {
                    a.pressure_pa = x;
                }
            },
        ),
    );
    closed_loop_parameters(b);
    // Appended last: the value references before it stay as they were.
    b.sized_boolean_output(
        "thrust_saturated",
        n,
        watch_rows,
        &format!(
            "Per vehicle, as HexaAirship's thrust_saturated: {}",
            thrust_saturated_description()
        ),
        |m, i| m.thrust.get(i).is_some_and(ThrustWatch::altitude_lost),
    );
}

impl FliesClosedLoop for EnsembleFmu {
    fn config(&self) -> &ClosedLoopConfig {
        &self.config
    }
    fn config_mut(&mut self) -> &mut ClosedLoopConfig {
        &mut self.config
    }
    fn legs(&self) -> &MissionLegs {
        &self.legs
    }
    fn legs_mut(&mut self) -> &mut MissionLegs {
        &mut self.legs
    }
}

impl Model for EnsembleFmu {
    const IDENTIFIER: &'static str = "HexaAirshipEnsemble";
    const DESCRIPTION: &'static str = "N hexa-rotor airships with their flight controllers on one waypoint mission, each at its own ambient temperature and pressure (dos Santos & Cunha Jr. 2019), closed loop, flown in lockstep";

    fn build_table() -> Result<VariableTable<Self>, String> {
        let mut b = TableBuilder::<Self>::default();
        declare(&mut b);
        b.build()
    }

    fn default_experiment() -> DefaultExperiment {
        super::blocks::whole_mission_experiment(0.01)
    }

    fn new() -> Result<Self, String> {
        let config = ClosedLoopConfig::default();
        let ambients = vec![Ambient::NOMINAL; VEHICLE_COUNT_START as usize];
        let running = Ensemble::new(&config, &ambients).map_err(|e| e.to_string())?;
        Ok(Self {
            thrust: vec![ThrustWatch::default(); running.len()],
            attitude: vec![Cell::default(); running.len()],
            flown: config.clone(),
            config,
            legs: MissionLegs::default(),
            ambients,
            running,
            step_start: StepStart::default(),
        })
    }

    fn initialize(&mut self, _start_time_s: f64) -> Result<(), String> {
        let running = self.rebuild()?;
        self.fly(running);
        self.thrust = vec![ThrustWatch::default(); self.running.len()];
        Ok(())
    }

    fn initialization_warning(&self) -> Option<String> {
        let warnings: Vec<String> = self
            .ambients
            .iter()
            .enumerate()
            .filter_map(|(i, ambient)| {
                let balance = StaticBalance::of(&self.config.vehicle, ambient).ok()?;
                hover_beyond_force_bound(&balance, &self.config.controller).map(|why| {
                    format!(
                        "vehicle {i} (T_amb = {} K, p_amb = {} Pa): {why}",
                        ambient.temperature_k, ambient.pressure_pa
                    )
                })
            })
            .collect();
        let listed = warnings.len().min(MAX_VEHICLES_NAMED);
        let more = match warnings.len() - listed {
            0 => String::new(),
            rest => format!("; and {rest} more vehicles"),
        };
        (!warnings.is_empty()).then(|| format!("{}{more} (vehicles counted from 0)", warnings[..listed].join("; ")))
    }

    fn revalidate(&mut self) -> Result<(), String> {
        self.legs = MissionLegs::parse(&self.legs.text)?;
        let mut fresh = self.rebuild()?;
        EnsembleDynamics::of(&self.running).restore_into(&mut fresh)?;
        let omega_max = self.config.vehicle.omega_max_rad_s;
        for i in 0..fresh.len() {
            check_restored_state(&fresh.state(i), &self.config.vehicle).map_err(|e| format!("vehicle {i}: {e}"))?;
            let commands = fresh.held_output(i).rotor_speed_cmd_rad_s;
            if commands.iter().any(|w| !(0.0..=omega_max).contains(w)) {
                return Err(format!(
                    "vehicle {i}: a saved rotor command is outside [0, {omega_max}] rad/s"
                ));
            }
        }
        if self.thrust.len() != fresh.len() {
            return Err(format!(
                "the saved state has {} thrust watches for {} vehicles",
                self.thrust.len(),
                fresh.len()
            ));
        }
        for (i, watch) in self.thrust.iter().enumerate() {
            watch
                .check_restored(fresh.start_time_s(), fresh.time_s())
                .map_err(|e| format!("vehicle {i}: {e}"))?;
        }
        self.fly(fresh);
        Ok(())
    }

    fn elapsed_s(&self) -> Option<f64> {
        Some(self.running.time_s())
    }

    fn apply_tunables(&mut self) -> Result<(), String> {
        if self.config_to_fly() == self.flown && self.ambients.len() == self.running.len() {
            // New ambients only: each changed vehicle rebuilt alone, where it was.
            for (i, ambient) in self.ambients.iter().enumerate() {
                if *ambient != self.running.ambients()[i] {
                    self.running.set_ambient(i, *ambient).map_err(|e| e.to_string())?;
                }
            }
            return Ok(());
        }
        // Other parameters: the ensemble rebuilt at them, every vehicle where it was.
        let mut fresh = self.rebuild()?;
        EnsembleDynamics::of(&self.running).restore_into(&mut fresh)?;
        self.fly(fresh);
        Ok(())
    }

    fn documentation_html() -> &'static str {
        "<p>N copies of HexaAirship (plant, controller sampled every Ts, mission) flown in lockstep, one per SIMD lane (8 per lane group, the groups spread over threads), \
         each at its own ambient T_amb[i], p_amb[i]; every other parameter and the mission are shared. Set N in Configuration Mode \
         (fmi3EnterConfigurationMode, fmi3SetUInt64, fmi3ExitConfigurationMode), then the arrays with nValues = N (or 3 N for r, v, T_cmd, row-major). \
         Each vehicle's outputs equal those of HexaAirship at its ambient, bit for bit. A vehicle that diverges stops with its last good state, \
         diverged[i] turns true and the step returns a warning; the others fly on.</p>"
    }
}

impl EnsembleFmu {
    /// Observes vehicle `i`'s held vertical force command now (at the end of
    /// a step, on the ensemble's clock): the warning of the step at which its
    /// saturation becomes sustained.
    fn watch_thrust(&mut self, vehicle: usize) -> Option<String> {
        let time_s = self.running.time_s();
        let force_max_3_n = self.config.controller.force_max_n[2];
        let force_cmd_3_n = self.running.held_output(vehicle).force_cmd_g_n[2];
        let watch = self.thrust.get_mut(vehicle)?;
        match watch.observe(time_s, force_cmd_3_n, force_max_3_n) {
            ThrustVerdict::Quiet => None,
            ThrustVerdict::NewlyLost { saturated_since_s } => Some(
                ThrustWatch::message(saturated_since_s, time_s, force_max_3_n)
                    .replace("thrust_saturated is", "thrust_saturated[i] is"),
            ),
        }
    }
}

impl CoSimulation for EnsembleFmu {
    fn substeps_for(&self, dt_s: f64) -> f64 {
        // HexaAirship's count for one vehicle, times the lane groups.
        let period = self.config.controller_period_s;
        let per_sample = (period / self.config.integration_step_s).ceil();
        let groups = self.running.lane_groups() as f64;
        ((dt_s / period).ceil() + 1.0) * per_sample * groups
    }

    fn do_step(&mut self, t_s: f64, dt_s: f64) -> Result<Outcome, StepError> {
        self.step_start.take(&self.running);
        self.running
            .advance_to(t_s + dt_s)
            .map_err(|e| StepError::Failed(e.to_string()))?;
        // Allocates only when a vehicle stops or warns.
        let mut stopped = Vec::new();
        for i in 0..self.running.len() {
            if !self.step_start.was_flying(i) {
                continue;
            }
            match self.running.status(i) {
                VehicleStatus::Diverged { time_s } => {
                    stopped.push(format!(
                        "vehicle {i}: the state stopped being finite after t = {time_s} s"
                    ));
                }
                VehicleStatus::Flying => {
                    if let Err(why) = check_state(&self.running.state(i)) {
                        self.step_start.stop(&mut self.running, i, t_s);
                        stopped.push(format!("vehicle {i}: {why}; it keeps its state of t = {t_s} s"));
                    } else if let Some(why) = self.watch_thrust(i) {
                        stopped.push(format!("vehicle {i}: {why}"));
                    }
                }
            }
        }
        if stopped.is_empty() {
            Ok(Outcome::Ok)
        } else {
            Ok(Outcome::Warning(format!(
                "{} (vehicles counted from 0; diverged[i] or thrust_saturated[i] is now true as said; the others fly on)",
                stopped.join("; ")
            )))
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;
    use crate::fmi::core::Kind;

    #[test]
    fn the_table_declares_sized_arrays_with_one_value_reference_each() {
        let table = EnsembleFmu::build_table().unwrap();
        let n = table.value_reference("N").unwrap();
        for name in ["r", "v", "T_cmd"] {
            let v = table.variable(name).unwrap();
            let d = v.dimension.as_ref().unwrap();
            assert_eq!((d.rows_value_reference, d.columns, v.len), (n, 3, 1), "{name}");
        }
        for name in ["phi", "theta", "psi", "F_cmd", "F_b", "diverged", "T_amb", "p_amb"] {
            let d = table.variable(name).unwrap().dimension.as_ref().unwrap();
            assert_eq!((d.rows_value_reference, d.columns), (n, 1), "{name}");
        }
        let model = EnsembleFmu::new().unwrap();
        let r = table.variable("r").unwrap();
        assert_eq!(r.values_per_reference(&model), 3 * VEHICLE_COUNT_START as usize);
        // The shared parameters are HexaAirship's, as structured scalars.
        assert!(table.value_reference("J[3]").is_some() && table.value_reference("mission").is_some());
        assert!(table.variable("F_dist").is_none(), "no disturbance inputs");
    }

    /// Within the declared ranges no (T, p) makes one vehicle diverge while
    /// the others fly, so the divergence is forced: vehicle 1 is put 2000 km
    /// away (past the physical range |r| <= 1e6 m), vehicle 2's state to NaN.
    #[test]
    fn a_vehicle_forced_to_diverge_stops_alone_and_the_others_keep_their_bits() {
        let mut forced = EnsembleFmu::new().unwrap();
        forced.ambients = vec![
            Ambient::NOMINAL,
            Ambient {
                temperature_k: 313.15,
                pressure_pa: 78_418.0,
            },
            Ambient {
                temperature_k: 263.15,
                pressure_pa: 105_000.0,
            },
            Ambient::NOMINAL,
        ];
        forced.initialize(0.0).unwrap();
        assert_eq!(forced.do_step(0.0, 0.01).unwrap(), Outcome::Ok);
        let mut free = forced.clone();
        let mut far = forced.running.state(1);
        far.vector[0] = 2e6;
        forced.running.set_state(1, &far);
        let mut broken = forced.running.state(2);
        broken.vector[0] = f64::NAN;
        forced.running.set_state(2, &broken);

        let Outcome::Warning(message) = forced.do_step(0.01, 0.01).unwrap() else {
            panic!("no warning");
        };
        assert!(message.contains("vehicle 1: the state diverged"), "{message}");
        assert!(
            message.contains("vehicle 2: the state stopped being finite"),
            "{message}"
        );
        assert!(
            !message.contains("vehicle 0") && !message.contains("vehicle 3"),
            "{message}"
        );
        assert_eq!(forced.running.status(1), VehicleStatus::Diverged { time_s: 0.01 });
        assert_eq!(
            forced.running.state(1).vector,
            far.vector,
            "kept its state of the step's start"
        );
        assert!(matches!(forced.running.status(2), VehicleStatus::Diverged { .. }));
        assert_eq!(free.do_step(0.01, 0.01).unwrap(), Outcome::Ok);
        for step in 2..4 {
            for i in [0, 3] {
                let (a, b) = (forced.running.state(i).vector, free.running.state(i).vector);
                assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "vehicle {i}, step {step}");
                assert_eq!(forced.running.status(i), VehicleStatus::Flying);
            }
            let t = f64::from(step) * 0.01;
            assert_eq!(forced.do_step(t, 0.01).unwrap(), Outcome::Ok, "warned once only");
            assert_eq!(free.do_step(t, 0.01).unwrap(), Outcome::Ok);
            assert_eq!(forced.running.state(1).vector, far.vector, "stopped");
        }
    }

    /// Every value of the sized output `name`, read row by row as a master's
    /// read of the whole array reads it.
    fn read_whole(table: &VariableTable<EnsembleFmu>, m: &EnsembleFmu, name: &str) -> Vec<f64> {
        let d = table.variable(name).unwrap().dimension.as_ref().unwrap();
        let mut values = vec![f64::NAN; (d.rows)(m) * d.columns];
        for (i, row) in values.chunks_exact_mut(d.columns).enumerate() {
            (d.read_row.as_ref().unwrap())(m, i, row);
        }
        values
    }

    #[test]
    fn the_angles_read_follow_a_state_set_between_two_reads() {
        let table = EnsembleFmu::build_table().unwrap();
        let mut m = EnsembleFmu::new().unwrap();
        m.initialize(0.0).unwrap();
        let angles = |m: &EnsembleFmu| ["phi", "theta", "psi"].map(|name| read_whole(&table, m, name));
        let level = angles(&m);
        let mut tilted = m.running.state(2);
        tilted.set_attitude(&nalgebra::UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3));
        m.running.set_state(2, &tilted);
        let now = angles(&m);
        let e = tilted.euler();
        for (k, expected) in [e.phi, e.theta, e.psi].into_iter().enumerate() {
            assert_eq!(
                now[k][2].to_bits(),
                expected.to_bits(),
                "angle {k} of the tilted vehicle"
            );
            assert_ne!(
                now[k][2].to_bits(),
                level[k][2].to_bits(),
                "angle {k} is not the one read before"
            );
            for i in [0, 1, 3] {
                assert_eq!(now[k][i].to_bits(), level[k][i].to_bits(), "angle {k} of vehicle {i}");
            }
        }
        // A row read alone (one element) gives the same values.
        let theta = table.variable("theta").unwrap();
        let Kind::Real { get, .. } = &theta.kind else {
            panic!("theta is a Real")
        };
        assert_eq!(get(&m, 2).to_bits(), e.theta.to_bits());
        let position = read_whole(&table, &m, "r");
        let r = table.variable("r").unwrap();
        let Kind::Real { get, .. } = &r.kind else {
            panic!("r is a Real")
        };
        assert_eq!((0..position.len()).map(|k| get(&m, k)).collect::<Vec<_>>(), position);
    }

    /// Every bit of vehicle `i` that a step changes or an output shows.
    fn bits_of(e: &EnsembleFmu, i: usize) -> Vec<u64> {
        let held = e.running.held_output(i);
        let status = e.running.status(i).diverged_at_s().unwrap_or(-1.0);
        (e.running.state(i).vector.iter())
            .chain(held.rotor_speed_cmd_rad_s.iter())
            .chain(held.force_cmd_g_n.iter())
            .chain(held.torque_cmd_b_n_m.iter())
            .chain(&e.running.previous_rotor_cmd_rad_s(i))
            .chain(&[held.force_magnitude_cmd_n, e.running.lift_n(i), status])
            .map(|x| x.to_bits())
            .collect()
    }

    #[test]
    fn a_changed_ambient_rebuilds_its_vehicle_alone_as_an_ensemble_built_there_would_fly_it() {
        let mut changed = EnsembleFmu::new().unwrap();
        changed.ambients = (0..5)
            .map(|i| Ambient {
                temperature_k: 270.0 + 10.0 * f64::from(i),
                pressure_pa: 100_000.0 - 4_000.0 * f64::from(i),
            })
            .collect();
        changed.initialize(0.0).unwrap();
        for k in 0..3 {
            assert_eq!(changed.do_step(f64::from(k) * 0.01, 0.01).unwrap(), Outcome::Ok);
        }
        let mut unchanged = changed.clone();
        changed.ambients[3].temperature_k = 313.15;
        changed.apply_tunables().unwrap();
        assert_eq!(changed.running.ambients()[3].temperature_k, 313.15);
        // What the rebuild of every vehicle gave before: an ensemble built at
        // the new ambients, every vehicle restored where it was.
        let mut rebuilt = changed.clone();
        let mut fresh = rebuilt.rebuild().unwrap();
        EnsembleDynamics::of(&changed.running).restore_into(&mut fresh).unwrap();
        rebuilt.fly(fresh);
        assert_ne!(
            changed.running.lift_n(3).to_bits(),
            unchanged.running.lift_n(3).to_bits(),
            "the lift follows the ambient at once"
        );
        for k in 3..40 {
            for i in 0..5 {
                assert_eq!(
                    bits_of(&changed, i),
                    bits_of(&rebuilt, i),
                    "vehicle {i} before step {k}"
                );
                if i != 3 {
                    assert_eq!(
                        bits_of(&changed, i),
                        bits_of(&unchanged, i),
                        "vehicle {i} before step {k}"
                    );
                }
            }
            let t = f64::from(k) * 0.01;
            for e in [&mut changed, &mut unchanged, &mut rebuilt] {
                assert_eq!(e.do_step(t, 0.01).unwrap(), Outcome::Ok);
            }
        }
        assert_ne!(
            bits_of(&changed, 3),
            bits_of(&unchanged, 3),
            "vehicle 3 flies at its new ambient"
        );
    }
}
