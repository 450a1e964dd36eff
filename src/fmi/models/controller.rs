//! `HexaAirshipController`: the flight control system and the mission
//! reference (docs/model.md sections 7-8). Its outputs depend directly on its
//! inputs: a master reads them after setting the plant state of the same
//! instant; `DoStep` then commits the sample (the controller remembers its
//! rotor commands for the gyroscopic term of (38)) and holds it.
//!
//! An attitude input that is not a rotation (`|q|` near 0, e.g. a master that
//! starts every connection at 0) does not end the run: the controller keeps
//! its last good output (the hover command before the first good sample) and
//! answers with a warning until the input is a rotation again.

use super::blocks::{
    HEADING_RANGE_RAD, MissionLegs, POSITION_RANGE_M, command_outputs, controller_parameters, mission_legs_parameter,
    mission_parameters, reference_outputs, thrust_saturated_output, vehicle_parameters,
};
use crate::fmi::core::{
    CoSimulation, DefaultExperiment, Model, Outcome, RealAttrs, StepError, TableBuilder, VariableTable,
};
use hexa_airship_model::control::{Controller, ControllerOutput, Measurement, Mission, Reference, SampledController};
use hexa_airship_model::frames::attitude_matrix_from_quaternion;
use hexa_airship_model::params::ControllerParams;
use hexa_airship_model::sim::{ThrustVerdict, ThrustWatch};
use nalgebra::{Quaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Smallest `|q|` accepted as an attitude.
const MIN_QUATERNION_NORM: f64 = 1e-6;

/// The nominal exchange period, s (the default experiment's step). The FMU
/// samples at every communication point, whatever its spacing; this only
/// names the grid its sampled controller would keep on its own.
const NOMINAL_PERIOD_S: f64 = 1e-3;

/// The controller FMU's data.
#[derive(Clone, Serialize, Deserialize)]
pub struct ControllerFmu {
    params: ControllerParams,
    mission: Mission,
    legs: MissionLegs,
    use_external_reference: bool,
    controller: SampledController,
    start_time_s: f64,
    time_s: f64,
    position_m: Vector3<f64>,
    velocity_m_s: Vector3<f64>,
    quaternion: Vector4<f64>,
    body_rate_rad_s: Vector3<f64>,
    external_reference: Reference,
    /// The sample the outputs show: evaluated from the current inputs, or the
    /// held one if the inputs are not an attitude.
    reference: Reference,
    output: ControllerOutput,
    /// True while `reference` and `output` belong to the current inputs and
    /// time: a master's get-then-step evaluates the sample once, not twice.
    outputs_current: bool,
    /// True if the current inputs are an attitude.
    input_is_attitude: bool,
    /// Whether the committed vertical force command has stayed at
    /// `F_max[3]` (the output `thrust_saturated`), one observation per step.
    #[serde(default)]
    thrust: ThrustWatch,
}

impl ControllerFmu {
    fn reference_now(&self) -> Reference {
        if self.use_external_reference {
            self.external_reference
        } else {
            self.mission.reference(self.time_s - self.start_time_s)
        }
    }
}

/// An input of the controller: setting it makes the outputs stale.
fn vector_input(
    b: &mut TableBuilder<ControllerFmu>,
    name: &str,
    start: &[f64],
    attrs: RealAttrs,
    description: &str,
    get: fn(&ControllerFmu, usize) -> f64,
    set: fn(&mut ControllerFmu, usize, f64),
) -> Vec<u32> {
    b.input(name, start, attrs, description, get, move |m, i, x| {
        set(m, i, x);
        m.outputs_current = false;
    })
}

impl Model for ControllerFmu {
    const IDENTIFIER: &'static str = "HexaAirshipController";
    const DESCRIPTION: &'static str = "Flight controller of the hexa-rotor airship (dos Santos & Cunha Jr. 2019): saturated position and attitude laws, allocation, waypoint mission";

    fn build_table() -> Result<VariableTable<Self>, String> {
        let mut b = TableBuilder::<Self>::default();
        let mut outputs = command_outputs(&mut b, |m| &m.output);
        outputs.extend(reference_outputs(&mut b, |m| &m.reference));
        let mut inputs = vector_input(
            &mut b,
            "r",
            &[0.0; 3],
            RealAttrs::unit("m").min(-1e6).max(1e6),
            "Measured position of B in S_G",
            |m, i| m.position_m[i],
            |m, i, x| m.position_m[i] = x,
        );
        inputs.extend(vector_input(
            &mut b,
            "v",
            &[0.0; 3],
            RealAttrs::unit("m/s").min(-1e4).max(1e4),
            "Measured velocity in S_G",
            |m, i| m.velocity_m_s[i],
            |m, i, x| m.velocity_m_s[i] = x,
        ));
        inputs.extend(vector_input(
            &mut b,
            "q",
            &[0.0, 0.0, 0.0, 1.0],
            RealAttrs::unit("1").min(-2.0).max(2.0),
            "Measured attitude: body-to-ground quaternion (q_x, q_y, q_z, q_w), as the plant's output q; |q| ~ 0 is not an attitude (the last good command is kept, with a warning)",
            |m, i| m.quaternion[i],
            |m, i, x| m.quaternion[i] = x,
        ));
        inputs.extend(vector_input(
            &mut b,
            "Omega",
            &[0.0; 3],
            RealAttrs::unit("rad/s").min(-1e4).max(1e4),
            "Measured body rate in S_B",
            |m, i| m.body_rate_rad_s[i],
            |m, i, x| m.body_rate_rad_s[i] = x,
        ));
        inputs.extend(vector_input(
            &mut b,
            "r_ext",
            &[0.0; 3],
            RealAttrs::unit("m").min(POSITION_RANGE_M.0).max(POSITION_RANGE_M.1),
            "External position reference (used if use_external_reference)",
            |m, i| m.external_reference.position_m[i],
            |m, i, x| m.external_reference.position_m[i] = x,
        ));
        inputs.extend(vector_input(
            &mut b,
            "psi_ext",
            &[0.0],
            RealAttrs::unit("rad").min(HEADING_RANGE_RAD.0).max(HEADING_RANGE_RAD.1),
            "External heading reference (used if use_external_reference)",
            |m, _| m.external_reference.heading_rad,
            |m, _, x| m.external_reference.heading_rad = x,
        ));
        b.depends(&outputs, &inputs);
        // The mission reference is a function of time.
        b.depends_on_time(&outputs);
        controller_parameters(&mut b, (|m| &m.params, |m| &mut m.params));
        vehicle_parameters(&mut b, (|m| &m.params.design_vehicle, |m| &mut m.params.design_vehicle));
        mission_parameters(&mut b, (|m| &m.mission, |m| &mut m.mission));
        mission_legs_parameter(&mut b, (|m| &m.legs, |m| &mut m.legs));
        b.boolean_parameter(
            "use_external_reference",
            false,
            "Follow r_ext, psi_ext instead of the mission",
            |m| m.use_external_reference,
            |m, x| m.use_external_reference = x,
        );
        // Appended last: the value references before it stay as they were.
        let saturated = thrust_saturated_output(&mut b, |m| &m.thrust);
        b.depends(&[saturated], &[]);
        b.initial_depends(&["thrust_saturated"], &[]);
        b.build()
    }

    fn default_experiment() -> DefaultExperiment {
        super::blocks::whole_mission_experiment(NOMINAL_PERIOD_S)
    }

    fn new() -> Result<Self, String> {
        let params = ControllerParams::default();
        let mission = Mission::default();
        let reference = mission.reference(0.0);
        let controller = SampledController::new(
            Controller::new(params.clone()).map_err(|e| e.to_string())?,
            NOMINAL_PERIOD_S,
            0.0,
            reference,
        );
        let output = *controller.held_output();
        Ok(Self {
            params,
            mission,
            legs: MissionLegs::default(),
            use_external_reference: false,
            controller,
            start_time_s: 0.0,
            time_s: 0.0,
            position_m: Vector3::zeros(),
            velocity_m_s: Vector3::zeros(),
            quaternion: Vector4::new(0.0, 0.0, 0.0, 1.0),
            body_rate_rad_s: Vector3::zeros(),
            external_reference: reference,
            reference,
            output,
            outputs_current: false,
            input_is_attitude: true,
            thrust: ThrustWatch::default(),
        })
    }

    /// The controller's clock counts from 0 at the start of the run (the
    /// session gives each step's time since the start), whatever `start_time_s` is.
    fn initialize(&mut self, _start_time_s: f64) -> Result<(), String> {
        self.mission.legs = self.legs.legs.clone();
        self.mission.validate().map_err(|e| e.to_string())?;
        let controller = Controller::new(self.params.clone()).map_err(|e| e.to_string())?;
        self.start_time_s = 0.0;
        self.time_s = 0.0;
        self.controller = SampledController::new(controller, NOMINAL_PERIOD_S, 0.0, self.reference_now());
        self.outputs_current = false;
        self.thrust = ThrustWatch::default();
        Ok(())
    }

    fn revalidate(&mut self) -> Result<(), String> {
        if !(self.start_time_s.is_finite() && self.time_s.is_finite() && self.time_s >= self.start_time_s) {
            return Err(format!(
                "the saved times (start {} s, now {} s) are not a run",
                self.start_time_s, self.time_s
            ));
        }
        self.legs = MissionLegs::parse(&self.legs.text)?;
        self.mission.legs = self.legs.legs.clone();
        self.mission.validate().map_err(|e| e.to_string())?;
        let controller = Controller::new(self.params.clone()).map_err(|e| e.to_string())?;
        let mut fresh = SampledController::new(controller, NOMINAL_PERIOD_S, self.start_time_s, self.reference_now());
        fresh.adopt(&self.controller)?;
        self.thrust.check_restored(self.start_time_s, self.time_s)?;
        self.controller = fresh;
        self.outputs_current = false;
        Ok(())
    }

    fn elapsed_s(&self) -> Option<f64> {
        Some(self.time_s - self.start_time_s)
    }

    fn apply_tunables(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// Evaluates the sample for new inputs; a warning is given once per set
    /// of inputs that is not an attitude.
    fn refresh_outputs(&mut self) -> Result<Outcome, String> {
        if self.outputs_current {
            return Ok(Outcome::Ok);
        }
        let q = Quaternion::from(self.quaternion);
        self.input_is_attitude = q.norm() >= MIN_QUATERNION_NORM;
        if self.input_is_attitude {
            let y = Measurement {
                position_m: self.position_m,
                velocity_m_s: self.velocity_m_s,
                attitude: attitude_matrix_from_quaternion(&q),
                body_rate_rad_s: self.body_rate_rad_s,
            };
            self.reference = self.reference_now();
            self.output = self.controller.evaluate(&self.reference, &y);
        } else {
            self.reference = *self.controller.reference();
            self.output = *self.controller.held_output();
        }
        self.outputs_current = true;
        if self.input_is_attitude {
            Ok(Outcome::Ok)
        } else {
            Ok(Outcome::Warning(format!(
                "the attitude input q = {:?} is not a rotation (|q| < {MIN_QUATERNION_NORM}): the last good command is kept",
                self.quaternion.as_slice()
            )))
        }
    }

    fn documentation_html() -> &'static str {
        "<p>One controller sample per communication step, evaluated from the inputs of the current instant (direct feedthrough); \
         the outputs hold over the step (zero-order hold).</p>\
         <ul><li>Position law (32)-(35): gamma_p = (m g - V g rho_air) e3 + m K1 (rbar - r) - m K2 v, saturated component-wise to [F_min, F_max], with m and rho_air at T_nom, p_nom.</li>\
         <li>Attitude command (39)-(42): thetabar = asin(n_1), phibar = atan2(-n_2, n_3), n = Fbar_G/|Fbar_G|, heading psibar.</li>\
         <li>Attitude law (37)-(38): gamma_a = -d F_b [e3 x] D e3 + Omega x J Omega + J_r (Omega x e3) sum (-1)^i wbar_i - J K3 eps - J K4 Omega, eps the 1-2-3 angles of D Dbar^T, saturated to +-T_max.</li>\
         <li>Allocation (43)-(44): fbar = F^T (F F^T)^-1 [Fbar_c; Tbar_c], wbar_i = sqrt(max(fbar_i, 0)/k_f) clamped to [0, omega_max].</li></ul>\
         <p>An attitude input q with |q| near 0 (a master that starts its connections at 0) is not a rotation: the controller keeps its last good command \
         (the hover command before the first good sample) and returns a warning.</p>\
         <p>Sample-period limit: the sampled loop is stable only below about 9 ms (above, the rotor-acceleration reaction torque acting through the hold drives a growing yaw oscillation); that holds for a master that passes the commands on at once (Gauss-Seidel); a master that delays them by one step (libcosim, ecos, a parallel fmucontainer) fails from 6 ms. Exchange at 5 ms or less. The full model is in documentation/model.md.</p>"
    }
}

impl CoSimulation for ControllerFmu {
    fn substeps_for(&self, _dt_s: f64) -> f64 {
        1.0
    }

    fn do_step(&mut self, t_s: f64, dt_s: f64) -> Result<Outcome, StepError> {
        // The outputs were refreshed from the inputs at t_s: commit that sample.
        self.controller.commit(self.reference, self.output);
        self.time_s = t_s + dt_s;
        self.outputs_current = false;
        // The sample committed is that of t_s: its command holds from then on.
        let force_max_3_n = self.params.force_max_n[2];
        match self.thrust.observe(t_s, self.output.force_cmd_g_n[2], force_max_3_n) {
            ThrustVerdict::Quiet => Ok(Outcome::Ok),
            ThrustVerdict::NewlyLost { saturated_since_s } => Ok(Outcome::Warning(ThrustWatch::message(
                saturated_since_s,
                t_s,
                force_max_3_n,
            ))),
        }
    }
}
