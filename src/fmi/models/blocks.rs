//! Variable blocks shared by the models: Table 1, Table 2, the ambient, the
//! mission, and the plant's outputs. Each block names its variables once.

use super::attitude_outputs::AttitudeOutputs;
use crate::fmi::core::{DefaultExperiment, RealAttrs, Refs, TableBuilder, Variability};
use hexa_airship_model::control::{ControllerOutput, Leg, Mission, Reference};
use hexa_airship_model::numerics::short;
use hexa_airship_model::params::{Ambient, ControllerParams, VehicleParams};
use hexa_airship_model::physics::{Plant, PlantInput, PlantState, StaticBalance};
use hexa_airship_model::sim::{ClosedLoopConfig, SUSTAINED_SATURATION_S, ThrustWatch};

/// Accessor pair into a model's sub-structure.
pub type Field<M, T> = (fn(&M) -> &T, fn(&mut M) -> &mut T);

/// One scalar vehicle parameter: name, unit, declared physical range, what
/// it is, and its field.
struct VehicleScalar {
    name: &'static str,
    unit: &'static str,
    range: (f64, f64),
    description: &'static str,
    get: fn(&VehicleParams) -> f64,
    set: fn(&mut VehicleParams, f64),
}

/// Table 1 (docs/model.md section 2) with the range a real airship of this
/// class could have: a metre-scale helium balloon on a multi-rotor frame, on
/// a planet with an atmosphere. Values outside are refused when set; rules
/// between values (`b < a`, a vehicle that can hover) are checked at
/// initialization.
const VEHICLE: [VehicleScalar; 15] = [
    VehicleScalar {
        name: "k_f",
        unit: "N.s2/rad2",
        range: (1e-7, 1e-3),
        description: "Thrust coefficient k_f, f_i = k_f w_i^2 (2)",
        get: |v| v.k_f,
        set: |v, x| v.k_f = x,
    },
    VehicleScalar {
        name: "k_tau",
        unit: "N.m.s2/rad2",
        range: (1e-9, 1e-4),
        description: "Reaction-torque coefficient k_tau, tau_i = k_tau w_i^2 (3)",
        get: |v| v.k_tau,
        set: |v, x| v.k_tau = x,
    },
    VehicleScalar {
        name: "omega_max",
        unit: "rad/s",
        range: (10.0, 5000.0),
        description: "Largest rotor speed command wbar_max (4)",
        get: |v| v.omega_max_rad_s,
        set: |v, x| v.omega_max_rad_s = x,
    },
    VehicleScalar {
        name: "k_omega",
        unit: "1",
        range: (0.5, 2.0),
        description: "Rotor speed coefficient k_omega (4)",
        get: |v| v.k_omega,
        set: |v, x| v.k_omega = x,
    },
    VehicleScalar {
        name: "tau_omega",
        unit: "s",
        range: (1e-3, 1.0),
        description: "Rotor time constant tau_omega (4)",
        get: |v| v.tau_omega_s,
        set: |v, x| v.tau_omega_s = x,
    },
    VehicleScalar {
        name: "l",
        unit: "m",
        range: (0.1, 5.0),
        description: "Arm length l (6)",
        get: |v| v.arm_length_m,
        set: |v, x| v.arm_length_m = x,
    },
    VehicleScalar {
        name: "V",
        unit: "m3",
        range: (0.1, 100.0),
        description: "Balloon volume V, for lift and helium mass (7)",
        get: |v| v.volume_m3,
        set: |v, x| v.volume_m3 = x,
    },
    VehicleScalar {
        name: "d",
        unit: "m",
        range: (0.0, 5.0),
        description: "Distance of the centre of buoyancy above the centre of mass (9)",
        get: |v| v.cb_above_cm_m,
        set: |v, x| v.cb_above_cm_m = x,
    },
    VehicleScalar {
        name: "a",
        unit: "m",
        range: (0.1, 10.0),
        description: "Equatorial semi-axis a of the oblate spheroid (23)-(28)",
        get: |v| v.semi_axis_a_m,
        set: |v, x| v.semi_axis_a_m = x,
    },
    VehicleScalar {
        name: "b",
        unit: "m",
        range: (0.05, 10.0),
        description: "Polar semi-axis b of the oblate spheroid, b < a (23)-(28)",
        get: |v| v.semi_axis_b_m,
        set: |v, x| v.semi_axis_b_m = x,
    },
    VehicleScalar {
        name: "J_r",
        unit: "kg.m2",
        range: (1e-6, 1.0),
        description: "Rotor moment of inertia J_r (17)",
        get: |v| v.rotor_inertia_kg_m2,
        set: |v, x| v.rotor_inertia_kg_m2 = x,
    },
    VehicleScalar {
        name: "m_t",
        unit: "kg",
        range: (0.1, 1000.0),
        description: "Total empty mass m_t (without helium)",
        get: |v| v.empty_mass_kg,
        set: |v, x| v.empty_mass_kg = x,
    },
    VehicleScalar {
        name: "g",
        unit: "m/s2",
        range: (1.0, 25.0),
        description: "Gravitational acceleration g",
        get: |v| v.gravity_m_s2,
        set: |v, x| v.gravity_m_s2 = x,
    },
    VehicleScalar {
        name: "R_air",
        unit: "J/(kg.K)",
        range: (150.0, 450.0),
        description: "Specific gas constant of air (56)",
        get: |v| v.r_air_j_kg_k,
        set: |v, x| v.r_air_j_kg_k = x,
    },
    VehicleScalar {
        name: "R_helium",
        unit: "J/(kg.K)",
        range: (1000.0, 4200.0),
        description: "Specific gas constant of the lifting gas, helium (56)",
        get: |v| v.r_helium_j_kg_k,
        set: |v, x| v.r_helium_j_kg_k = x,
    },
];

/// Declared range of the principal inertia `J`, kg m^2.
const INERTIA_RANGE: (f64, f64) = (0.01, 1000.0);

fn ranged(unit: &'static str, (min, max): (f64, f64)) -> RealAttrs {
    RealAttrs::unit(unit).min(min).max(max)
}

/// Table 1 and docs/model.md section 2 as fixed parameters, in Table 1's order.
pub fn vehicle_parameters<M: 'static>(b: &mut TableBuilder<M>, f: Field<M, VehicleParams>) {
    let (get, get_mut) = f;
    let defaults = VehicleParams::default();
    for p in &VEHICLE {
        if p.name == "J_r" {
            b.parameter(
                "J",
                &defaults.inertia_kg_m2,
                Variability::Fixed,
                ranged("kg.m2", INERTIA_RANGE),
                "Principal inertia J about B in S_B (Table 1)",
                move |m, i| get(m).inertia_kg_m2[i],
                move |m, i, x| get_mut(m).inertia_kg_m2[i] = x,
            );
        }
        let (read, write) = (p.get, p.set);
        b.parameter(
            p.name,
            &[read(&defaults)],
            Variability::Fixed,
            ranged(p.unit, p.range),
            p.description,
            move |m, _| read(get(m)),
            move |m, _, x| write(get_mut(m), x),
        );
    }
}

/// A 3-vector of Table 2: name, unit, declared range, description, field.
struct GainBlock {
    name: &'static str,
    unit: &'static str,
    range: (f64, f64),
    description: &'static str,
    field: fn(&ControllerParams) -> &[f64; 3],
    field_mut: fn(&mut ControllerParams) -> &mut [f64; 3],
}

/// Table 2 with declared ranges (gains and torque bounds positive, force
/// bounds signed; `F_min < F_max` and `F_min_3 > 0` are checked at initialization).
const GAINS: [GainBlock; 7] = [
    GainBlock {
        name: "K1",
        unit: "1/s2",
        range: (1e-3, 100.0),
        description: "Position proportional gain K1 (diagonal) (33)",
        field: |c| &c.k1,
        field_mut: |c| &mut c.k1,
    },
    GainBlock {
        name: "K2",
        unit: "1/s",
        range: (1e-3, 100.0),
        description: "Position derivative gain K2 (diagonal) (33)",
        field: |c| &c.k2,
        field_mut: |c| &mut c.k2,
    },
    GainBlock {
        name: "K3",
        unit: "1/s2",
        range: (1e-3, 1000.0),
        description: "Attitude proportional gain K3 (diagonal) (38)",
        field: |c| &c.k3,
        field_mut: |c| &mut c.k3,
    },
    GainBlock {
        name: "K4",
        unit: "1/s",
        range: (1e-3, 1000.0),
        description: "Attitude derivative gain K4 (diagonal) (38)",
        field: |c| &c.k4,
        field_mut: |c| &mut c.k4,
    },
    GainBlock {
        name: "T_max",
        unit: "N.m",
        range: (1e-3, 100.0),
        description: "Torque command bound T_max (37)",
        field: |c| &c.torque_max_n_m,
        field_mut: |c| &mut c.torque_max_n_m,
    },
    GainBlock {
        name: "F_min",
        unit: "N",
        range: (-500.0, 500.0),
        description: "Lower force command bound F_min in S_G (32)",
        field: |c| &c.force_min_n,
        field_mut: |c| &mut c.force_min_n,
    },
    GainBlock {
        name: "F_max",
        unit: "N",
        range: (-500.0, 500.0),
        description: "Upper force command bound F_max in S_G (32)",
        field: |c| &c.force_max_n,
        field_mut: |c| &mut c.force_max_n,
    },
];

/// Declared range of an ambient temperature, K: -50 to +60 degC.
pub const TEMPERATURE_RANGE_K: (f64, f64) = (223.15, 333.15);
/// Declared range of an ambient pressure, Pa: 0.49 to 1.09 atm (sea level to
/// about 5.5 km, and weather).
pub const PRESSURE_RANGE_PA: (f64, f64) = (50_000.0, 110_000.0);

/// The description of the `thrust_saturated` outputs.
pub fn thrust_saturated_description() -> String {
    format!(
        "True once the vertical force command F_cmd_G[3] (32) has been at its bound F_max[3] at every communication point \
         for at least {SUSTAINED_SATURATION_S} s (2.5 time constants of the vertical loop (33)): the altitude cannot be held; \
         the step that sets it returns a Warning. Stays true until the FMU is reset"
    )
}

/// The Boolean output `thrust_saturated` of a model with one [`ThrustWatch`].
pub fn thrust_saturated_output<M: 'static>(b: &mut TableBuilder<M>, watch: fn(&M) -> &ThrustWatch) -> u32 {
    b.boolean_output("thrust_saturated", &thrust_saturated_description(), move |m| {
        watch(m).altitude_lost()
    })
}

/// The static hover check of docs/model.md section 2: a warning if the
/// thrust that holds the vehicle, `m g - F_b` at the plant's ambient,
/// exceeds the controller's bound `F_max[3]` (32). The rotors could give it
/// (the FMUs refuse an ambient where they cannot), but the controller never
/// commands it: the vehicle will sink, and `thrust_saturated` will say so.
pub fn hover_beyond_force_bound(balance: &StaticBalance, controller: &ControllerParams) -> Option<String> {
    let force_max_3_n = controller.force_max_n[2];
    (balance.hover_thrust_n > force_max_3_n).then(|| {
        format!(
            "at this ambient hovering needs m g - F_b = {:.2} N (m = {:.3} kg, F_b = {:.2} N) but the force command is bounded by \
             F_max[3] = {force_max_3_n} N: the vehicle cannot hold its altitude and will sink",
            balance.hover_thrust_n, balance.mass_kg, balance.lift_n
        )
    })
}

/// Table 2 (gains, bounds) and the controller's nominal T, p as fixed parameters.
pub fn controller_parameters<M: 'static>(b: &mut TableBuilder<M>, f: Field<M, ControllerParams>) {
    let d = ControllerParams::default();
    let (get, get_mut) = f;
    for g in &GAINS {
        let (field, field_mut) = (g.field, g.field_mut);
        b.parameter(
            g.name,
            field(&d),
            Variability::Fixed,
            ranged(g.unit, g.range),
            g.description,
            move |m, i| field(get(m))[i],
            move |m, i, x| field_mut(get_mut(m))[i] = x,
        );
    }
    b.parameter(
        "T_nom",
        &[d.nominal_ambient.temperature_k],
        Variability::Fixed,
        ranged("K", TEMPERATURE_RANGE_K).display("degC"),
        "Temperature the controller assumes (its design densities, Section 5)",
        move |m, _| get(m).nominal_ambient.temperature_k,
        move |m, _, x| get_mut(m).nominal_ambient.temperature_k = x,
    );
    b.parameter(
        "p_nom",
        &[d.nominal_ambient.pressure_pa],
        Variability::Fixed,
        ranged("Pa", PRESSURE_RANGE_PA).display("atm"),
        "Pressure the controller assumes (its design densities, Section 5)",
        move |m, _| get(m).nominal_ambient.pressure_pa,
        move |m, _, x| get_mut(m).nominal_ambient.pressure_pa = x,
    );
}

/// `T_amb`, `p_amb`: the plant's ambient, tunable (takes effect from the next step).
pub fn ambient_parameters<M: 'static>(b: &mut TableBuilder<M>, f: Field<M, Ambient>) {
    let (get, get_mut) = f;
    b.parameter(
        "T_amb",
        &[Ambient::NOMINAL.temperature_k],
        Variability::Tunable,
        ranged("K", TEMPERATURE_RANGE_K).display("degC"),
        "Ambient temperature T of the plant's air and helium (56); tunable, effective from the next step",
        move |m, _| get(m).temperature_k,
        move |m, _, x| get_mut(m).temperature_k = x,
    );
    b.parameter(
        "p_amb",
        &[Ambient::NOMINAL.pressure_pa],
        Variability::Tunable,
        ranged("Pa", PRESSURE_RANGE_PA).display("atm"),
        "Ambient pressure p of the plant's air and helium (56); tunable, effective from the next step",
        move |m, _| get(m).pressure_pa,
        move |m, _, x| get_mut(m).pressure_pa = x,
    );
}

/// Declared range of a position coordinate, m (also for mission waypoints).
pub const POSITION_RANGE_M: (f64, f64) = (-1e4, 1e4);
/// Declared range of a heading, rad.
pub const HEADING_RANGE_RAD: (f64, f64) = (-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI);

/// The mission's start point and heading.
pub fn mission_parameters<M: 'static>(b: &mut TableBuilder<M>, f: Field<M, Mission>) {
    let (get, get_mut) = f;
    b.parameter(
        "r_start",
        &[0.0; 3],
        Variability::Fixed,
        ranged("m", POSITION_RANGE_M),
        "Initial position of B in S_G (the vehicle starts there at rest, level)",
        move |m, i| get(m).start_m[i],
        move |m, i, x| get_mut(m).start_m[i] = x,
    );
    b.parameter(
        "psi_start",
        &[0.0],
        Variability::Fixed,
        ranged("rad", HEADING_RANGE_RAD).display("deg"),
        "Initial heading psi",
        move |m, _| get(m).start_heading_rad,
        move |m, _, x| get_mut(m).start_heading_rad = x,
    );
}

/// Declared range of the RK4 step `h`, s. Its upper end keeps the step well
/// inside RK4's stability limit for the rotor time constant (2.8 tau_omega);
/// `h <= tau_omega` is checked at initialization.
pub const INTEGRATION_STEP_RANGE_S: (f64, f64) = (1e-5, 1e-2);

/// The largest RK4 step `h` inside a communication step (fixed).
pub fn integration_step_parameter<M: 'static>(b: &mut TableBuilder<M>, f: Field<M, f64>) {
    let (get, get_mut) = f;
    b.parameter(
        "h",
        &[1e-3],
        Variability::Fixed,
        ranged("s", INTEGRATION_STEP_RANGE_S).display("ms"),
        "Largest RK4 step inside a communication step (equal substeps of at most h)",
        move |m, _| *get(m),
        move |m, _, x| *get_mut(m) = x,
    );
}

/// Checks the rule between `h` and the rotor time constant: RK4 on (4) is
/// stable for `h < 2.8 tau_omega`; `h <= tau_omega` leaves a margin.
pub fn check_integration_step(h_s: f64, vehicle: &VehicleParams) -> Result<(), String> {
    if h_s <= vehicle.tau_omega_s {
        Ok(())
    } else {
        Err(format!(
            "h = {} s must not exceed the rotor time constant tau_omega = {} s (RK4 on (4) would lose accuracy and then stability)",
            short(h_s),
            short(vehicle.tau_omega_s)
        ))
    }
}

/// Declared range of a mission leg's speed, m/s.
pub const LEG_SPEED_RANGE_M_S: (f64, f64) = (1e-3, 20.0);
/// Declared range of a mission leg's hold, s.
pub const LEG_HOLD_RANGE_S: (f64, f64) = (0.0, 1e6);

/// The mission legs as the master set them: the JSON text (returned as it
/// was set) and the legs read from it (`""` = the nominal mission).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MissionLegs {
    /// The text last set.
    pub text: String,
    /// The legs it describes.
    pub legs: Vec<Leg>,
}

impl Default for MissionLegs {
    fn default() -> Self {
        Self {
            text: String::new(),
            legs: Mission::default().legs,
        }
    }
}

impl MissionLegs {
    /// Reads `text`: a JSON list of legs, or empty for the nominal mission.
    /// Every number must lie in its declared range (waypoints within
    /// +-10 km, speeds 1 mm/s to 20 m/s, holds up to 1e6 s, headings within
    /// +-2 pi).
    pub fn parse(text: &str) -> Result<Self, String> {
        let legs: Vec<Leg> = if text.trim().is_empty() {
            Mission::default().legs
        } else {
            serde_json::from_str(text).map_err(|e| format!("not a JSON list of mission legs: {e}"))?
        };
        for (n, leg) in legs.iter().enumerate() {
            let fields = [
                ("target_m[1]", leg.target_m[0], POSITION_RANGE_M),
                ("target_m[2]", leg.target_m[1], POSITION_RANGE_M),
                ("target_m[3]", leg.target_m[2], POSITION_RANGE_M),
                ("speed_m_s", leg.speed_m_s, LEG_SPEED_RANGE_M_S),
                ("hold_s", leg.hold_s, LEG_HOLD_RANGE_S),
                ("heading_rad", leg.heading_rad, HEADING_RANGE_RAD),
            ];
            for (field, x, (min, max)) in fields {
                if !(min..=max).contains(&x) {
                    return Err(format!(
                        "leg {}: {field} = {} is outside [{}, {}]",
                        n + 1,
                        short(x),
                        short(min),
                        short(max)
                    ));
                }
            }
        }
        Ok(Self {
            text: text.to_owned(),
            legs,
        })
    }
}

/// The mission legs as a JSON string parameter (`""` = the nominal mission).
pub fn mission_legs_parameter<M: 'static>(b: &mut TableBuilder<M>, f: Field<M, MissionLegs>) -> u32 {
    let (get, get_mut) = f;
    b.string_parameter(
        "mission",
        "",
        "Mission legs as JSON: [{\"target_m\":[x,y,z],\"speed_m_s\":v,\"hold_s\":t,\"heading_rad\":psi}, ...]; empty: the nominal mission (0,0,0) -> (0,0,5) -> (5,0,5) -> (5,5,5) -> (0,5,5) -> (0,0,5), 5 m legs at 0.5 m/s each followed by a 20 s hold, heading 0 (150 s)",
        move |m| get(m).text.as_str(),
        move |m, text| {
            *get_mut(m) = MissionLegs::parse(text)?;
            Ok(())
        },
    )
}

/// What the plant outputs are read from: the plant, its state, and the
/// memo of the state's attitude outputs (kept fresh by the model's
/// `refresh_outputs`, see [`AttitudeOutputs`]).
pub type PlantView<M> = fn(&M) -> (&Plant, &PlantState, &AttitudeOutputs);

/// The plant's outputs: state, attitude, rotor speeds, lift and densities.
pub fn plant_outputs<M: 'static>(b: &mut TableBuilder<M>, view: PlantView<M>) -> Refs {
    let mut refs = Vec::new();
    // The state by reference: a read copies one value, not the whole state.
    fn state<M>(view: PlantView<M>, m: &M) -> &PlantState {
        view(m).1
    }
    fn attitude<M>(view: PlantView<M>, m: &M) -> &AttitudeOutputs {
        view(m).2
    }
    refs.extend(b.output(
        "r",
        3,
        RealAttrs::unit("m"),
        "Position of B in S_G (z up)",
        move |m, i| state(view, m).position()[i],
    ));
    refs.extend(
        b.output("v", 3, RealAttrs::unit("m/s"), "Velocity of B in S_G", move |m, i| {
            state(view, m).velocity()[i]
        }),
    );
    refs.extend(
        b.output(
            "phi",
            1,
            RealAttrs::unit("rad")
                .display("deg")
                .min(-std::f64::consts::PI)
                .max(std::f64::consts::PI),
            "Roll angle phi, 1-2-3 Euler sequence",
            move |m, _| attitude(view, m).euler(state(view, m)).phi,
        ),
    );
    refs.extend(
        b.output(
            "theta",
            1,
            RealAttrs::unit("rad")
                .display("deg")
                .min(-std::f64::consts::PI / 2.0)
                .max(std::f64::consts::PI / 2.0),
            "Pitch angle theta, 1-2-3 Euler sequence",
            move |m, _| attitude(view, m).euler(state(view, m)).theta,
        ),
    );
    refs.extend(
        b.output(
            "psi",
            1,
            RealAttrs::unit("rad")
                .display("deg")
                .min(-std::f64::consts::PI)
                .max(std::f64::consts::PI),
            "Yaw angle psi, 1-2-3 Euler sequence",
            move |m, _| attitude(view, m).euler(state(view, m)).psi,
        ),
    );
    refs.extend(b.output(
        "q",
        4,
        RealAttrs::unit("1").min(-1.0).max(1.0),
        "Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length",
        move |m, i| attitude(view, m).unit_quaternion(state(view, m), i),
    ));
    refs.extend(b.output(
        "Omega",
        3,
        RealAttrs::unit("rad/s"),
        "Body rate Omega of S_B relative to S_G, in S_B",
        move |m, i| state(view, m).body_rate()[i],
    ));
    refs.extend(b.output(
        "omega",
        6,
        RealAttrs::unit("rad/s").min(0.0),
        "Rotor speed w_i (4)",
        move |m, i| state(view, m).rotor_speeds()[i],
    ));
    refs.extend(b.output(
        "F_b",
        1,
        RealAttrs::unit("N").min(0.0),
        "Aerostatic lift V g rho_air (7)",
        move |m, _| view(m).0.lift_n(),
    ));
    refs.extend(b.output(
        "rho_air",
        1,
        RealAttrs::unit("kg/m3").min(0.0),
        "Air density p/(R_air T) (56)",
        move |m, _| view(m).0.densities().air_kg_m3,
    ));
    refs.extend(b.output(
        "rho_helium",
        1,
        RealAttrs::unit("kg/m3").min(0.0),
        "Helium density p/(R_helium T) (56)",
        move |m, _| view(m).0.densities().helium_kg_m3,
    ));
    refs.extend(b.output(
        "omega_hover",
        1,
        RealAttrs::unit("rad/s").min(0.0),
        "Rotor speed that balances m g - F_b at the current ambient",
        move |m, _| view(m).0.hover_rotor_speed_rad_s(),
    ));
    refs
}

/// The controller's commands of the sample applied now: rotor speeds, force
/// and torque commands, and the attitude command.
pub fn command_outputs<M: 'static>(b: &mut TableBuilder<M>, view: fn(&M) -> &ControllerOutput) -> Refs {
    let mut refs = b.output(
        "omega_cmd",
        6,
        RealAttrs::unit("rad/s").min(0.0),
        "Rotor speed command wbar_i (43)-(44)",
        move |m, i| view(m).rotor_speed_cmd_rad_s[i],
    );
    refs.extend(b.output(
        "F_cmd",
        1,
        RealAttrs::unit("N").min(0.0),
        "Force magnitude command |Fbar_G| (32)",
        move |m, _| view(m).force_magnitude_cmd_n,
    ));
    refs.extend(b.output(
        "T_cmd",
        3,
        RealAttrs::unit("N.m"),
        "Torque command Tbar_c in S_B (37)",
        move |m, i| view(m).torque_cmd_b_n_m[i],
    ));
    refs.extend(b.output(
        "F_cmd_G",
        3,
        RealAttrs::unit("N"),
        "Force command Fbar_G in S_G (32)",
        move |m, i| view(m).force_cmd_g_n[i],
    ));
    refs.extend(
        b.output(
            "phi_cmd",
            1,
            RealAttrs::unit("rad")
                .display("deg")
                .min(-std::f64::consts::PI)
                .max(std::f64::consts::PI),
            "Roll command phibar (40)-(41)",
            move |m, _| view(m).attitude_cmd.phi,
        ),
    );
    refs.extend(
        b.output(
            "theta_cmd",
            1,
            RealAttrs::unit("rad")
                .display("deg")
                .min(-std::f64::consts::PI / 2.0)
                .max(std::f64::consts::PI / 2.0),
            "Pitch command thetabar (40)-(41)",
            move |m, _| view(m).attitude_cmd.theta,
        ),
    );
    refs
}

/// The reference of the sample applied now: position `rbar` and heading `psibar`.
pub fn reference_outputs<M: 'static>(b: &mut TableBuilder<M>, view: fn(&M) -> &Reference) -> Refs {
    let mut refs = b.output(
        "r_ref",
        3,
        RealAttrs::unit("m"),
        "Position reference rbar in use",
        move |m, i| view(m).position_m[i],
    );
    refs.extend(b.output(
        "psi_ref",
        1,
        RealAttrs::unit("rad").display("deg"),
        "Heading reference psibar in use",
        move |m, _| view(m).heading_rad,
    ));
    refs
}

/// Largest physically meaningful state before a run is declared diverged.
pub fn check_state(state: &PlantState) -> Result<(), String> {
    if !state.is_finite() {
        return Err("the state is no longer finite".into());
    }
    let (r, v, w) = (
        state.position().norm(),
        state.velocity().norm(),
        state.body_rate().norm(),
    );
    if r > 1e6 || v > 1e4 || w > 1e4 {
        return Err(format!(
            "the state diverged (|r| = {r:.3e} m, |v| = {v:.3e} m/s, |Omega| = {w:.3e} rad/s)"
        ));
    }
    Ok(())
}

/// Declared range of a rotor speed command, rad/s (the plant clamps it to
/// `[0, omega_max]`).
pub const ROTOR_COMMAND_RANGE_RAD_S: (f64, f64) = (0.0, 1e4);

/// Checks a plant state restored from a saved FMU state: [`check_state`],
/// a quaternion of about unit norm (the plant renormalises it every step), and
/// rotor speeds the rotor dynamics (4) can reach (`[0, k_omega wbar_max]`).
pub fn check_restored_state(state: &PlantState, vehicle: &VehicleParams) -> Result<(), String> {
    check_state(state)?;
    let norm = state.quaternion().norm();
    if !(0.9..=1.1).contains(&norm) {
        return Err(format!("the saved attitude quaternion has norm {norm}, not 1"));
    }
    let top = vehicle.k_omega * vehicle.omega_max_rad_s * (1.0 + 1e-9);
    if let Some(w) = state.rotor_speeds().iter().find(|w| !(0.0..=top).contains(*w)) {
        return Err(format!(
            "a saved rotor speed {w} rad/s is outside [0, k_omega omega_max] = [0, {top}]"
        ));
    }
    Ok(())
}

/// Declared range of each disturbance force (N) and torque (N m) component.
pub const DISTURBANCE_RANGE: (f64, f64) = (-1e4, 1e4);

/// The disturbance inputs `F_dist[1..3]` (N, `S_G`) and `T_dist[1..3]` (N m, `S_B`).
pub fn disturbance_inputs<M: 'static>(b: &mut TableBuilder<M>, f: Field<M, PlantInput>) {
    let (get, get_mut) = f;
    b.input(
        "F_dist",
        &[0.0; 3],
        ranged("N", DISTURBANCE_RANGE),
        "External disturbance force F_d in S_G (13)",
        move |m, i| get(m).disturbance_force_g_n[i],
        move |m, i, x| get_mut(m).disturbance_force_g_n[i] = x,
    );
    b.input(
        "T_dist",
        &[0.0; 3],
        ranged("N.m", DISTURBANCE_RANGE),
        "External disturbance torque T_d in S_B (17)",
        move |m, i| get(m).disturbance_torque_b_n_m[i],
        move |m, i, x| get_mut(m).disturbance_torque_b_n_m[i] = x,
    );
}

/// Declared range of the controller period `Ts`, s: from 10 us to 100 ms
/// (above about 9 ms the sampled loop goes unstable, which a user may want to see).
pub const CONTROLLER_PERIOD_RANGE_S: (f64, f64) = (1e-5, 0.1);

/// A model that flies closed loops of one [`ClosedLoopConfig`] and its
/// mission legs (`HexaAirship`, `HexaAirshipEnsemble`).
pub trait FliesClosedLoop: 'static {
    /// The loop's configuration.
    fn config(&self) -> &ClosedLoopConfig;
    /// The same, to change.
    fn config_mut(&mut self) -> &mut ClosedLoopConfig;
    /// The mission legs as set (`mission`).
    fn legs(&self) -> &MissionLegs;
    /// The same, to change.
    fn legs_mut(&mut self) -> &mut MissionLegs;
}

/// The parameters every closed loop declares, in this order: Table 1,
/// Table 2, the mission's start, `mission`, `h` and `Ts`.
pub fn closed_loop_parameters<M: FliesClosedLoop>(b: &mut TableBuilder<M>) {
    vehicle_parameters(b, (|m| &m.config().vehicle, |m| &mut m.config_mut().vehicle));
    controller_parameters(b, (|m| &m.config().controller, |m| &mut m.config_mut().controller));
    mission_parameters(b, (|m| &m.config().mission, |m| &mut m.config_mut().mission));
    mission_legs_parameter(b, (|m| m.legs(), |m| m.legs_mut()));
    integration_step_parameter(
        b,
        (
            |m| &m.config().integration_step_s,
            |m| &mut m.config_mut().integration_step_s,
        ),
    );
    b.parameter(
        "Ts",
        &[1e-3],
        Variability::Fixed,
        RealAttrs::unit("s")
            .display("ms")
            .min(CONTROLLER_PERIOD_RANGE_S.0)
            .max(CONTROLLER_PERIOD_RANGE_S.1),
        "Controller sample period Ts, on its own grid whatever the communication step; the sampled loop is stable only below about 9 ms (docs/model.md section 7)",
        |m, _| m.config().controller_period_s,
        |m, _, x| m.config_mut().controller_period_s = x,
    );
}

/// The default experiment of every model: the nominal mission from 0 s to
/// its end, at a communication step of `step_size_s`, so that a tool which
/// inherits it (a container of the pair, `fmpy simulate`) flies it all.
pub fn whole_mission_experiment(step_size_s: f64) -> DefaultExperiment {
    DefaultExperiment {
        start_time_s: 0.0,
        stop_time_s: Mission::default().duration_s(),
        step_size_s,
    }
}
