//! `HexaAirshipPlant`: the plant alone (docs/model.md sections 2-6).

use super::attitude_outputs::AttitudeOutputs;
use super::blocks::{
    ROTOR_COMMAND_RANGE_RAD_S, ambient_parameters, check_integration_step, check_state, disturbance_inputs,
    integration_step_parameter, mission_parameters, plant_outputs, vehicle_parameters,
};
use crate::fmi::core::{
    CoSimulation, DefaultExperiment, Model, ModelExchange, Outcome, RealAttrs, StepError, TableBuilder, VariableTable,
};
use hexa_airship_model::control::Mission;
use hexa_airship_model::params::{Ambient, VehicleParams};
use hexa_airship_model::physics::{Plant, PlantInput, PlantState, STATE_DIM};
use nalgebra::{SVector, Vector3};
use serde::{Deserialize, Serialize};

/// The plant FMU's data: parameters, the built plant, state and inputs.
#[derive(Clone, Serialize, Deserialize)]
pub struct PlantFmu {
    vehicle: VehicleParams,
    ambient: Ambient,
    start: Mission,
    integration_step_s: f64,
    plant: Plant,
    state: PlantState,
    input: PlantInput,
    /// The attitude outputs of `state` (a memo, not part of the FMU state).
    #[serde(skip)]
    attitude: AttitudeOutputs,
}

impl PlantFmu {
    /// Checks the rules between the parameters and rebuilds the plant from them.
    fn rebuild(&mut self) -> Result<(), String> {
        check_integration_step(self.integration_step_s, &self.vehicle)?;
        self.start.validate().map_err(|e| e.to_string())?;
        let plant = Plant::new(self.vehicle.clone(), self.ambient).map_err(|e| e.to_string())?;
        plant
            .balance()
            .require_hover(self.vehicle.omega_max_rad_s)
            .map_err(|e| e.to_string())?;
        self.plant = plant;
        Ok(())
    }
}

/// The hover rotor speed at the default parameters and the nominal ambient:
/// the start value of the rotor commands and speeds, rad/s.
fn nominal_hover_rad_s() -> Result<f64, String> {
    Plant::new(VehicleParams::default(), Ambient::NOMINAL)
        .map(|p| p.hover_rotor_speed_rad_s())
        .map_err(|e| e.to_string())
}

/// What each plant output depends on at initialization: the start position
/// and heading, and, through the densities (56), lift (7) and hover speed,
/// the ambient and the mass, volume and gas parameters.
pub fn declare_initial_dependencies<M: 'static>(b: &mut TableBuilder<M>) {
    b.initial_depends(&["r[1]"], &["r_start[1]"]);
    b.initial_depends(&["r[2]"], &["r_start[2]"]);
    b.initial_depends(&["r[3]"], &["r_start[3]"]);
    // The start is level: roll and pitch (and the quaternion's x, y) are zero.
    b.initial_depends(&["v", "phi", "theta", "Omega", "q[1]", "q[2]"], &[]);
    b.initial_depends(&["psi", "q[3]", "q[4]"], &["psi_start"]);
    b.initial_depends(&["rho_air"], &["T_amb", "p_amb", "R_air"]);
    b.initial_depends(&["rho_helium"], &["T_amb", "p_amb", "R_helium"]);
    b.initial_depends(&["F_b"], &["T_amb", "p_amb", "R_air", "V", "g"]);
    let hover = ["T_amb", "p_amb", "R_air", "R_helium", "V", "g", "m_t", "k_f"];
    b.initial_depends(&["omega", "omega_hover"], &hover);
}

/// How far the norm of the attitude quaternion may drift from 1 while a
/// master's integrator carries it as a state: the declared range of each
/// component of `q_state` is `[-1 - tol, 1 + tol]`, and an evaluation at a
/// norm outside `[1 - tol, 1 + tol]` is discarded. The exact dynamics keep
/// the norm at 1 (the derivative of `q` is orthogonal to `q`), so an
/// integration within any usable tolerance never comes near either bound.
pub const QUATERNION_NORM_TOLERANCE: f64 = 0.1;

/// How far a rotor speed state may overshoot the speeds the rotor dynamics
/// (4) can reach, `[0, k_omega omega_max]`, while a master's integrator
/// carries it: a relative margin on the upper bound (none below 0, the
/// declared minimum of the output `omega`).
pub const ROTOR_SPEED_MARGIN: f64 = 0.1;

/// The domain of the model-exchange states, checked before a state vector
/// is taken: a quaternion of norm within `1 +- QUATERNION_NORM_TOLERANCE`
/// (so the Euler angles (1) and the renormalised `q` are defined: a zero,
/// tiny or denormal quaternion is refused), [`check_state`] (finite, `|r|`,
/// `|v|`, `|Omega|` within their divergence bounds) and rotor speeds within
/// `[0, k_omega omega_max (1 + ROTOR_SPEED_MARGIN)]`. Inside it every
/// output and derivative (docs/model.md (4)-(30)) is finite.
fn check_exchange_state(state: &PlantState, vehicle: &VehicleParams) -> Result<(), String> {
    let norm = state.quaternion().norm();
    if !((1.0 - QUATERNION_NORM_TOLERANCE)..=(1.0 + QUATERNION_NORM_TOLERANCE)).contains(&norm) {
        return Err(format!(
            "the attitude quaternion q_state has norm {norm:.6e}, outside 1 +- {QUATERNION_NORM_TOLERANCE}: the integration has drifted (tighten the tolerance or shorten the step)"
        ));
    }
    check_state(state)?;
    let top_rad_s = vehicle.k_omega * vehicle.omega_max_rad_s * (1.0 + ROTOR_SPEED_MARGIN);
    if let Some(w) = state.rotor_speeds().iter().find(|w| !(0.0..=top_rad_s).contains(*w)) {
        return Err(format!(
            "a rotor speed state of {w:.6e} rad/s is outside [0, k_omega omega_max (1 + {ROTOR_SPEED_MARGIN})] = [0, {top_rad_s:.6e}] rad/s"
        ));
    }
    Ok(())
}

/// The state vector [`PlantState::vector`] as model-exchange states: the
/// outputs `r`, `v`, `Omega`, `omega` are states themselves; the attitude is
/// the local `q_state` (the output `q` is it renormalised). Then one
/// derivative `der(...)` per state, from [`Plant::derivative`], with the
/// states and inputs it depends on, and the outputs' dependencies on the
/// states.
fn declare_continuous_states(b: &mut TableBuilder<PlantFmu>) {
    let bound = 1.0 + QUATERNION_NORM_TOLERANCE;
    let q_state = b.local(
        "q_state",
        4,
        RealAttrs::unit("1").min(-bound).max(bound),
        "Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration)",
        |m, i| m.state.quaternion().coords[i],
    );
    b.initial_depends(&["q_state[1]", "q_state[2]"], &[]);
    b.initial_depends(&["q_state[3]", "q_state[4]"], &["psi_start"]);
    let (r, v, omega_body, rotors) = (b.refs("r"), b.refs("v"), b.refs("Omega"), b.refs("omega"));
    // Units of the states' derivatives, block by block, in state-vector order.
    let blocks: [(&[u32], &'static str, &str); 5] = [
        (&r, "m/s", "Rate of the position r (13)"),
        (&v, "m/s2", "Acceleration dv/dt in S_G (13), (20)-(21)"),
        (&q_state, "1/s", "Quaternion rate 1/2 q (0, Omega) (10)"),
        (
            &omega_body,
            "rad/s2",
            "Angular acceleration dOmega/dt in S_B (17), (20)-(21)",
        ),
        (&rotors, "rad/s2", "Rotor acceleration (4)"),
    ];
    let states: Vec<u32> = blocks.iter().flat_map(|(refs, _, _)| refs.iter().copied()).collect();
    let mut derivatives = Vec::with_capacity(states.len());
    for (refs, unit, description) in blocks {
        for &state in refs {
            let i = derivatives.len();
            derivatives.push(b.state_derivative(state, unit, description, move |m| {
                m.plant.derivative(&m.state, &m.input).vector[i]
            }));
        }
    }
    let (commands, force, torque) = (b.refs("omega_cmd"), b.refs("F_dist"), b.refs("T_dist"));
    let blocks_of = |offset: usize, n: usize| &derivatives[offset..offset + n];
    let all = |groups: &[&[u32]]| -> Vec<u32> { groups.iter().flat_map(|g| g.iter().copied()).collect() };
    // (13): dr/dt = v.
    for (d, s) in blocks_of(0, 3).iter().zip(&v) {
        b.depends(&[*d], &[*s]);
    }
    // (13), (17) with (20)-(21), solved together through the generalized
    // mass. Its structure (diagonal J, an oblate spheroid symmetric about the
    // body z axis with its centre on it, rotors spinning about z) splits the
    // body-frame motion into surge-pitch (x, Omega_2), sway-roll (y, Omega_1),
    // heave and yaw: the yaw rate couples to no translation; the rotors'
    // reaction torque (which carries the commands) acts on yaw only.
    let (roll, pitch, yaw) = (derivatives[10], derivatives[11], derivatives[12]);
    let translation = all(&[&q_state, &v, &omega_body, &rotors, &force, &torque[..2]]);
    b.depends(blocks_of(3, 3), &translation);
    b.depends(
        &[roll],
        &all(&[&q_state, &v, &omega_body, &rotors, &force, &torque[..1]]),
    );
    b.depends(
        &[pitch],
        &all(&[&q_state, &v, &omega_body, &rotors, &force, &torque[1..2]]),
    );
    // Yaw: the gyroscopic terms of the other two rates, the rotors' speeds
    // and (through dw/dt) commands, and the yaw disturbance.
    b.depends(&[yaw], &all(&[&omega_body[..2], &rotors, &commands, &torque[2..]]));
    // (10): dq/dt = 1/2 q (0, Omega): each component depends on the other
    // three and on every rate.
    for (i, &d) in blocks_of(6, 4).iter().enumerate() {
        let others: Vec<u32> = q_state
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, &q)| q)
            .collect();
        b.depends(&[d], &all(&[&others, &omega_body]));
    }
    // (4): each rotor follows its own command.
    for ((d, w), c) in blocks_of(13, 6).iter().zip(&rotors).zip(&commands) {
        b.depends(&[*d], &[*w, *c]);
    }
    // The outputs read the states: each of r, v, Omega, omega is its own
    // state; the attitude outputs are functions of q_state.
    for refs in [&r, &v, &omega_body, &rotors] {
        for &s in refs.iter() {
            b.depends(&[s], &[s]);
        }
    }
    let attitude: Vec<u32> = ["phi", "theta", "psi", "q"].iter().flat_map(|n| b.refs(n)).collect();
    b.depends(&attitude, &q_state);
    debug_assert_eq!(states.len(), STATE_DIM);
}

impl Model for PlantFmu {
    const IDENTIFIER: &'static str = "HexaAirshipPlant";
    const DESCRIPTION: &'static str = "Hexa-rotor airship plant (dos Santos & Cunha Jr. 2019): rigid body with rotor dynamics, aerostatics and oblate-spheroid added mass";

    fn build_table() -> Result<VariableTable<Self>, String> {
        let mut b = TableBuilder::<Self>::default();
        let outputs = plant_outputs(&mut b, |m| (&m.plant, &m.state, &m.attitude));
        let hover = nominal_hover_rad_s()?;
        b.input(
            "omega_cmd",
            &[hover; 6],
            RealAttrs::unit("rad/s")
                .min(ROTOR_COMMAND_RANGE_RAD_S.0)
                .max(ROTOR_COMMAND_RANGE_RAD_S.1),
            "Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover",
            |m, i| m.input.rotor_speed_cmd_rad_s[i],
            |m, i, x| m.input.rotor_speed_cmd_rad_s[i] = x,
        );
        disturbance_inputs(&mut b, (|m| &m.input, |m| &mut m.input));
        // No output depends directly on an input (no feedthrough).
        b.depends(&outputs, &[]);
        ambient_parameters(&mut b, (|m| &m.ambient, |m| &mut m.ambient));
        vehicle_parameters(&mut b, (|m| &m.vehicle, |m| &mut m.vehicle));
        mission_parameters(&mut b, (|m| &m.start, |m| &mut m.start));
        integration_step_parameter(&mut b, (|m| &m.integration_step_s, |m| &mut m.integration_step_s));
        declare_initial_dependencies(&mut b);
        declare_continuous_states(&mut b);
        b.build()
    }

    fn default_experiment() -> DefaultExperiment {
        super::blocks::whole_mission_experiment(1e-3)
    }

    fn new() -> Result<Self, String> {
        let vehicle = VehicleParams::default();
        let plant = Plant::new(vehicle.clone(), Ambient::NOMINAL).map_err(|e| e.to_string())?;
        let hover = plant.hover_rotor_speed_rad_s();
        Ok(Self {
            vehicle,
            ambient: Ambient::NOMINAL,
            start: Mission::hold([0.0; 3], 0.0, 0.0),
            integration_step_s: 1e-3,
            state: PlantState::at_rest(Vector3::zeros(), 0.0, hover),
            plant,
            input: PlantInput::uniform(hover),
            attitude: AttitudeOutputs::default(),
        })
    }

    fn initialize(&mut self, _start_time_s: f64) -> Result<(), String> {
        self.rebuild()?;
        self.state = PlantState::at_rest(
            Vector3::from(self.start.start_m),
            self.start.start_heading_rad,
            self.plant.hover_rotor_speed_rad_s(),
        );
        Ok(())
    }

    /// A restored state must lie in the domain a master may set (the
    /// model-exchange states' `check_exchange_state`, which takes in the
    /// co-simulation's own `check_restored_state`), so that a state the FMU
    /// accepted always restores from its bytes.
    fn revalidate(&mut self) -> Result<(), String> {
        self.rebuild()?;
        check_exchange_state(&self.state, &self.vehicle)
    }

    fn apply_tunables(&mut self) -> Result<(), String> {
        let mut plant = self.plant.clone();
        plant.set_ambient(self.ambient).map_err(|e| e.to_string())?;
        plant
            .balance()
            .require_hover(self.vehicle.omega_max_rad_s)
            .map_err(|e| e.to_string())?;
        self.plant = plant;
        Ok(())
    }

    /// Works the attitude outputs out once for the current state.
    fn refresh_outputs(&mut self) -> Result<Outcome, String> {
        self.attitude.refresh(&self.state);
        Ok(Outcome::Ok)
    }

    fn documentation_html() -> &'static str {
        "<p>State: position r and velocity v of B in S_G, the body-to-ground quaternion q, the body rate Omega and the six rotor speeds omega. \
         Each communication step is integrated with classic RK4 in equal substeps of at most h.</p>\
         <ul><li>Rotors (4): d omega_i/dt = (k_omega clamp(omega_cmd_i, 0, omega_max) - omega_i)/tau_omega; thrust f_i = k_f omega_i^2 (2), torque k_tau omega_i^2 (3), resultant [F_c; T_c] = F f (5)-(6).</li>\
         <li>Densities (56): rho = p/(R T) for air and helium at T_amb, p_amb; helium mass rho_helium V; lift F_b = V g rho_air (7) at the centre of buoyancy d above B; restoring torque d F_b e3 x (D e3) (9).</li>\
         <li>Translation (13) in S_G and rotation (17) in S_B, with the rotor gyroscopic term -Omega x h_r and the rotor-acceleration reaction -J_r sum (-1)^i d omega_i/dt e3.</li>\
         <li>Added mass (20)-(30) of the oblate spheroid (a, b) in Kirchhoff form, solved with the rigid-body mass as one constant 6x6 system.</li></ul>"
    }
}

impl CoSimulation for PlantFmu {
    fn substeps_for(&self, dt_s: f64) -> f64 {
        (dt_s / self.integration_step_s).ceil()
    }

    fn do_step(&mut self, _t_s: f64, dt_s: f64) -> Result<Outcome, StepError> {
        let next = self
            .plant
            .advance(&self.state, &self.input, dt_s, self.integration_step_s);
        check_state(&next).map_err(StepError::Diverged)?;
        self.state = next;
        Ok(Outcome::Ok)
    }
}

impl ModelExchange for PlantFmu {
    const STATE_COUNT: usize = STATE_DIM;

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.state.vector.as_slice());
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.state.vector.copy_from_slice(x);
    }

    fn derivatives(&self, dx: &mut [f64]) {
        dx.copy_from_slice(self.plant.derivative(&self.state, &self.input).vector.as_slice());
    }

    fn nominals(&self, nominal: &mut [f64]) {
        // Positions and velocities of metres, unit quaternion, rates of 1 rad/s,
        // rotor speeds of the hover speed.
        let hover = self.plant.hover_rotor_speed_rad_s().max(1.0);
        for (i, n) in nominal.iter_mut().enumerate() {
            *n = if i >= STATE_DIM - 6 { hover } else { 1.0 };
        }
    }

    fn set_time(&mut self, _t_s: f64) {
        // The plant is autonomous: its derivative does not depend on time.
    }

    fn check_continuous_states(&self, x: &[f64]) -> Result<(), String> {
        let candidate = PlantState {
            vector: SVector::from_column_slice(x),
        };
        check_exchange_state(&candidate, &self.vehicle)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use hexa_airship_model::numerics::rk4;

    #[test]
    fn model_exchange_derivatives_are_the_plants_and_integrate_like_co_simulation() {
        let mut me = PlantFmu::new().unwrap();
        me.initialize(0.0).unwrap();
        me.input.rotor_speed_cmd_rad_s[0] += 50.0;
        me.input.disturbance_force_g_n.x = 0.3;
        let mut cs = me.clone();
        // One RK4 step of 1 ms driven through the model-exchange interface...
        let h = 1e-3;
        let mut x = [0.0; STATE_DIM];
        me.continuous_states(&mut x);
        let f = |x: &SVector<f64, STATE_DIM>| {
            let mut m = me.clone();
            m.set_continuous_states(x.as_slice());
            let mut dx = [0.0; STATE_DIM];
            m.derivatives(&mut dx);
            SVector::from(dx)
        };
        let mut next = rk4::step(&SVector::from(x), h, f);
        let mut state = PlantState { vector: next };
        state.normalize_attitude();
        next = state.vector;
        // ...equals the co-simulation step of the same length.
        cs.do_step(0.0, h).unwrap();
        assert_eq!(next, cs.state.vector);
        let mut nominal = [0.0; STATE_DIM];
        me.nominals(&mut nominal);
        assert!(nominal.iter().all(|&n| n >= 1.0) && nominal[STATE_DIM - 1] > 700.0);
    }
}
