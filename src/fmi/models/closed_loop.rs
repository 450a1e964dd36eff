//! `HexaAirship`: plant + controller + mission in one FMU. The controller
//! samples at its own period `Ts`, independent of the communication step.

use super::attitude_outputs::AttitudeOutputs;
use super::blocks::{
    FliesClosedLoop, MissionLegs, ambient_parameters, check_integration_step, check_restored_state, check_state,
    closed_loop_parameters, command_outputs, disturbance_inputs, hover_beyond_force_bound, plant_outputs,
    reference_outputs, thrust_saturated_output,
};
use crate::fmi::core::{CoSimulation, DefaultExperiment, Model, Outcome, StepError, TableBuilder, VariableTable};
use hexa_airship_model::params::Ambient;
use hexa_airship_model::physics::PlantInput;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig, SimError, ThrustVerdict, ThrustWatch};
use serde::{Deserialize, Serialize};

/// The closed-loop FMU's data.
#[derive(Clone, Serialize, Deserialize)]
pub struct ClosedLoopFmu {
    config: ClosedLoopConfig,
    legs: MissionLegs,
    ambient: Ambient,
    /// Only the disturbance fields are used (the rotor commands come from the controller).
    disturbance: PlantInput,
    running: ClosedLoop,
    /// Whether the vertical force command has stayed at `F_max[3]` (the
    /// output `thrust_saturated`), observed at the communication points.
    #[serde(default)]
    thrust: ThrustWatch,
    /// The attitude outputs of the running state (a memo, not part of the FMU state).
    #[serde(skip)]
    attitude: AttitudeOutputs,
}

impl FliesClosedLoop for ClosedLoopFmu {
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

impl Model for ClosedLoopFmu {
    const IDENTIFIER: &'static str = "HexaAirship";
    const DESCRIPTION: &'static str =
        "Hexa-rotor airship with its flight controller and waypoint mission (dos Santos & Cunha Jr. 2019), closed loop";

    fn build_table() -> Result<VariableTable<Self>, String> {
        let mut b = TableBuilder::<Self>::default();
        let mut outputs = plant_outputs(&mut b, |m| (m.running.plant(), m.running.state(), &m.attitude));
        outputs.extend(command_outputs(&mut b, |m| m.running.held_output()));
        outputs.extend(reference_outputs(&mut b, |m| m.running.reference()));
        disturbance_inputs(&mut b, (|m| &m.disturbance, |m| &mut m.disturbance));
        b.depends(&outputs, &[]);
        ambient_parameters(&mut b, (|m| &m.ambient, |m| &mut m.ambient));
        closed_loop_parameters(&mut b);
        // The plant part starts as the plant FMU does; the commands depend on everything.
        super::plant::declare_initial_dependencies(&mut b);
        // Appended last: the value references before it stay as they were.
        let saturated = thrust_saturated_output(&mut b, |m| &m.thrust);
        b.depends(&[saturated], &[]);
        b.initial_depends(&["thrust_saturated"], &[]);
        b.build()
    }

    fn default_experiment() -> DefaultExperiment {
        super::blocks::whole_mission_experiment(0.01)
    }

    fn new() -> Result<Self, String> {
        let config = ClosedLoopConfig::default();
        let running = ClosedLoop::new(&config, Ambient::NOMINAL).map_err(|e| e.to_string())?;
        Ok(Self {
            config,
            legs: MissionLegs::default(),
            ambient: Ambient::NOMINAL,
            disturbance: PlantInput::uniform(0.0),
            running,
            thrust: ThrustWatch::default(),
            attitude: AttitudeOutputs::default(),
        })
    }

    /// The loop's clock counts from 0 at the start of the run (the session
    /// gives each step's time since the start), whatever `start_time_s` is.
    fn initialize(&mut self, _start_time_s: f64) -> Result<(), String> {
        check_integration_step(self.config.integration_step_s, &self.config.vehicle)?;
        // The controller's design model is the plant's Table 1; only its
        // densities differ (T_nom, p_nom).
        self.config.controller.design_vehicle = self.config.vehicle.clone();
        self.config.mission.legs = self.legs.legs.clone();
        self.running = ClosedLoop::new(&self.config, self.ambient).map_err(|e| e.to_string())?;
        self.thrust = ThrustWatch::default();
        Ok(())
    }

    fn initialization_warning(&self) -> Option<String> {
        hover_beyond_force_bound(self.running.plant().balance(), &self.config.controller)
    }

    fn revalidate(&mut self) -> Result<(), String> {
        check_integration_step(self.config.integration_step_s, &self.config.vehicle)?;
        self.legs = MissionLegs::parse(&self.legs.text)?;
        self.config.controller.design_vehicle = self.config.vehicle.clone();
        self.config.mission.legs = self.legs.legs.clone();
        let mut fresh = ClosedLoop::new(&self.config, self.ambient).map_err(|e| e.to_string())?;
        fresh.adopt(&self.running)?;
        check_restored_state(fresh.state(), &self.config.vehicle)?;
        self.thrust.check_restored(fresh.start_time_s(), fresh.time_s())?;
        self.running = fresh;
        Ok(())
    }

    fn elapsed_s(&self) -> Option<f64> {
        Some(self.running.time_s())
    }

    fn apply_tunables(&mut self) -> Result<(), String> {
        self.running.set_ambient(self.ambient).map_err(|e| e.to_string())?;
        self.running
            .plant()
            .balance()
            .require_hover(self.config.vehicle.omega_max_rad_s)
            .map_err(|e| e.to_string())
    }

    /// Works the attitude outputs out once for the current state.
    fn refresh_outputs(&mut self) -> Result<Outcome, String> {
        self.attitude.refresh(self.running.state());
        Ok(Outcome::Ok)
    }

    fn documentation_html() -> &'static str {
        "<p>The plant of HexaAirshipPlant and the controller of HexaAirshipController coupled inside one FMU, the controller sampled every Ts \
         (default 1 ms, as in the paper) on its own grid, whatever the communication step; the plant is integrated with RK4 (step at most h) between samples. \
         The controller's design model uses the same Table 1 parameters, at T_nom and p_nom.</p>"
    }
}

impl ClosedLoopFmu {
    /// Observes the held vertical force command now (at the end of a step,
    /// on the loop's own clock): a Warning from the step at which its
    /// saturation becomes sustained.
    fn watch_thrust(&mut self) -> Outcome {
        let time_s = self.running.time_s();
        let force_max_3_n = self.config.controller.force_max_n[2];
        let force_cmd_3_n = self.running.held_output().force_cmd_g_n[2];
        match self.thrust.observe(time_s, force_cmd_3_n, force_max_3_n) {
            ThrustVerdict::Quiet => Outcome::Ok,
            ThrustVerdict::NewlyLost { saturated_since_s } => {
                Outcome::Warning(ThrustWatch::message(saturated_since_s, time_s, force_max_3_n))
            }
        }
    }
}

impl CoSimulation for ClosedLoopFmu {
    fn substeps_for(&self, dt_s: f64) -> f64 {
        // Segments between samples, each split into substeps of at most h.
        let period = self.config.controller_period_s;
        let per_sample = (period / self.config.integration_step_s).ceil();
        ((dt_s / period).ceil() + 1.0) * per_sample
    }

    fn do_step(&mut self, t_s: f64, dt_s: f64) -> Result<Outcome, StepError> {
        self.running.set_disturbance(
            self.disturbance.disturbance_force_g_n,
            self.disturbance.disturbance_torque_b_n_m,
        );
        let before = self.running.checkpoint();
        match self.running.advance_to(t_s + dt_s) {
            Ok(()) => match check_state(self.running.state()) {
                Ok(()) => Ok(self.watch_thrust()),
                Err(message) => {
                    self.running.restore(before);
                    Err(StepError::Diverged(message))
                }
            },
            Err(SimError::NonFinite { time_s }) => Err(StepError::Diverged(format!(
                "the state stopped being finite after t = {time_s} s"
            ))),
            Err(e) => Err(StepError::Failed(e.to_string())),
        }
    }
}
