//! Parameter sets: the paper's Table 1 (vehicle) and Table 2 (controller),
//! plus the ambient conditions, with validation (docs/model.md section 2).
//!
//! The sets are plain serde data so that they can be read from files, swept
//! and set one field at a time (as an FMU does through its value references);
//! [`VehicleParams::validate`], [`Ambient::validate`] and
//! [`ControllerParams::validate`] reject non-physical values, and every
//! computational object ([`crate::physics::Plant`],
//! [`crate::control::Controller`]) validates what it is built from.

use crate::numerics::short;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A rejected parameter: its name, its value and what is wrong with it.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// Name of the parameter, as in the parameter sets (e.g. `ambient.temperature_k`).
    pub name: String,
    /// The rejected value.
    pub value: f64,
    /// Why it is rejected.
    pub reason: String,
}

impl ParamError {
    /// `name = value` is rejected because of `reason`.
    pub fn new(name: impl Into<String>, value: f64, reason: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value,
            reason: reason.into(),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} rejected: {}", self.name, short(self.value), self.reason)
    }
}

impl std::error::Error for ParamError {}

/// Checks that `value` is finite.
pub fn check_finite(name: &str, value: f64) -> Result<(), ParamError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ParamError::new(name, value, "must be finite"))
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn check_positive(name: &str, value: f64) -> Result<(), ParamError> {
    check_finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ParamError::new(name, value, "must be > 0"))
    }
}

/// Checks that `value` is finite and not negative.
pub fn check_non_negative(name: &str, value: f64) -> Result<(), ParamError> {
    check_finite(name, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(ParamError::new(name, value, "must be >= 0"))
    }
}

/// `check` of `value`, with the name `name()` written only if it fails (the
/// checks run at every instantiation and initialization).
pub fn check_named(
    check: fn(&str, f64) -> Result<(), ParamError>,
    value: f64,
    name: impl FnOnce() -> String,
) -> Result<(), ParamError> {
    check("", value).or_else(|_| check(&name(), value))
}

fn check_each(name: &str, values: &[f64], check: fn(&str, f64) -> Result<(), ParamError>) -> Result<(), ParamError> {
    values
        .iter()
        .enumerate()
        .try_for_each(|(i, &v)| check_named(check, v, || format!("{name}[{}]", i + 1)))
}

/// Ambient temperature and pressure (the uncertain parameters of Section 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ambient {
    /// Temperature `T`, K.
    pub temperature_k: f64,
    /// Pressure `p`, Pa.
    pub pressure_pa: f64,
}

/// Standard atmosphere, Pa.
pub const ATM_PA: f64 = 101_325.0;
/// 0 degC in K.
pub const ZERO_CELSIUS_K: f64 = 273.15;

impl Ambient {
    /// The paper's nominal point: 20 degC, 1 atm (Section 4).
    pub const NOMINAL: Ambient = Ambient {
        temperature_k: 293.15,
        pressure_pa: ATM_PA,
    };

    /// Rejects `T <= 0 K`, `p <= 0 Pa` and non-finite values.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_positive("ambient.temperature_k", self.temperature_k)?;
        check_positive("ambient.pressure_pa", self.pressure_pa)
    }
}

impl Default for Ambient {
    fn default() -> Self {
        Self::NOMINAL
    }
}

/// Physical parameters of the hexa-rotor airship: Table 1 plus the gravity and
/// gas constants of docs/model.md section 2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct VehicleParams {
    /// Thrust coefficient `k_f`, N/(rad/s)^2, (2).
    pub k_f: f64,
    /// Reaction-torque coefficient `k_tau`, N m/(rad/s)^2, (3).
    pub k_tau: f64,
    /// Maximum rotor-speed command `wbar_max`, rad/s, (4).
    pub omega_max_rad_s: f64,
    /// Rotor speed coefficient `k_omega`, dimensionless, (4).
    pub k_omega: f64,
    /// Rotor time constant `tau_omega`, s, (4).
    pub tau_omega_s: f64,
    /// Arm length `l`, m, (6).
    pub arm_length_m: f64,
    /// Balloon volume `V`, m^3, (7).
    pub volume_m3: f64,
    /// CB-CM displacement `d` along `z_B`, m, (9).
    pub cb_above_cm_m: f64,
    /// Equatorial semi-axis `a` of the oblate spheroid, m, (23)-(28).
    pub semi_axis_a_m: f64,
    /// Polar semi-axis `b` of the oblate spheroid, m (`b < a`), (23)-(28).
    pub semi_axis_b_m: f64,
    /// Principal inertia `J` about B in `S_B`, kg m^2 (diagonal of Table 1).
    pub inertia_kg_m2: [f64; 3],
    /// Rotor moment of inertia `J_r`, kg m^2, (17).
    pub rotor_inertia_kg_m2: f64,
    /// Total empty mass `m_t`, kg.
    pub empty_mass_kg: f64,
    /// Gravitational acceleration `g`, m/s^2 (0 allowed: free flight).
    pub gravity_m_s2: f64,
    /// Specific gas constant of air `R_air`, J/(kg K), (56).
    pub r_air_j_kg_k: f64,
    /// Specific gas constant of helium `R_helium`, J/(kg K), (56).
    pub r_helium_j_kg_k: f64,
}

impl Default for VehicleParams {
    /// Table 1 of the paper and docs/model.md section 2.
    fn default() -> Self {
        Self {
            k_f: 1.2838e-5,
            k_tau: 3.0811e-7,
            omega_max_rad_s: 906.66,
            k_omega: 1.0,
            tau_omega_s: 0.01,
            arm_length_m: 1.0,
            volume_m3: 5.3,
            cb_above_cm_m: 0.85,
            semi_axis_a_m: 1.25,
            semi_axis_b_m: 0.8,
            inertia_kg_m2: [2.0633, 2.0651, 1.9556],
            rotor_inertia_kg_m2: 0.001,
            empty_mass_kg: 9.392,
            gravity_m_s2: 9.81,
            r_air_j_kg_k: 286.9,
            r_helium_j_kg_k: 2077.0,
        }
    }
}

impl VehicleParams {
    /// Rejects non-finite values, non-positive coefficients, masses, volumes,
    /// inertias and time constants, a negative `d` or `g`, and `b >= a`
    /// (the added-mass formulas (26)-(28) are those of an oblate spheroid).
    pub fn validate(&self) -> Result<(), ParamError> {
        check_positive("vehicle.k_f", self.k_f)?;
        check_positive("vehicle.k_tau", self.k_tau)?;
        check_positive("vehicle.omega_max_rad_s", self.omega_max_rad_s)?;
        check_positive("vehicle.k_omega", self.k_omega)?;
        check_positive("vehicle.tau_omega_s", self.tau_omega_s)?;
        check_positive("vehicle.arm_length_m", self.arm_length_m)?;
        check_positive("vehicle.volume_m3", self.volume_m3)?;
        check_non_negative("vehicle.cb_above_cm_m", self.cb_above_cm_m)?;
        check_positive("vehicle.semi_axis_a_m", self.semi_axis_a_m)?;
        check_positive("vehicle.semi_axis_b_m", self.semi_axis_b_m)?;
        if self.semi_axis_b_m >= self.semi_axis_a_m {
            return Err(ParamError::new(
                "vehicle.semi_axis_b_m",
                self.semi_axis_b_m,
                "must be < semi_axis_a_m (oblate spheroid, a > b)",
            ));
        }
        check_each("vehicle.inertia_kg_m2", &self.inertia_kg_m2, check_positive)?;
        check_positive("vehicle.rotor_inertia_kg_m2", self.rotor_inertia_kg_m2)?;
        check_positive("vehicle.empty_mass_kg", self.empty_mass_kg)?;
        check_non_negative("vehicle.gravity_m_s2", self.gravity_m_s2)?;
        check_positive("vehicle.r_air_j_kg_k", self.r_air_j_kg_k)?;
        check_positive("vehicle.r_helium_j_kg_k", self.r_helium_j_kg_k)
    }
}

/// Gains and bounds of the flight control system: Table 2, plus the design
/// model the controller believes in (its own copy of Table 1 and its own
/// nominal ambient, never the plant's; Section 5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ControllerParams {
    /// Position proportional gain `K1` (diagonal), 1/s^2, (33).
    pub k1: [f64; 3],
    /// Position derivative gain `K2` (diagonal), 1/s, (33).
    pub k2: [f64; 3],
    /// Attitude proportional gain `K3` (diagonal), 1/s^2, (38).
    pub k3: [f64; 3],
    /// Attitude derivative gain `K4` (diagonal), 1/s, (38).
    pub k4: [f64; 3],
    /// Torque command bound `T_max`, N m, (37).
    pub torque_max_n_m: [f64; 3],
    /// Lower force command bound `F_min` in `S_G`, N, (32).
    pub force_min_n: [f64; 3],
    /// Upper force command bound `F_max` in `S_G`, N, (32).
    pub force_max_n: [f64; 3],
    /// Ambient conditions the controller assumes (nominal: 20 degC, 1 atm).
    pub nominal_ambient: Ambient,
    /// The vehicle parameters of the controller's design model.
    pub design_vehicle: VehicleParams,
}

impl Default for ControllerParams {
    /// Table 2 of the paper, with the design model at Table 1 and 20 degC, 1 atm.
    fn default() -> Self {
        Self {
            k1: [0.5, 0.2, 0.7],
            k2: [2.0, 1.0, 3.0],
            k3: [20.0, 50.0, 1.0],
            k4: [10.0, 20.0, 1.0],
            torque_max_n_m: [16.3, 14.1, 0.58],
            force_min_n: [-5.8, -5.8, 2.7],
            force_max_n: [5.8, 5.8, 54.6],
            nominal_ambient: Ambient::NOMINAL,
            design_vehicle: VehicleParams::default(),
        }
    }
}

impl ControllerParams {
    /// Rejects non-positive gains and torque bounds, `F_min >= F_max`,
    /// `F_min_3 <= 0` (the thrust must stay positive for (39)-(41)), and any
    /// invalid design-model parameter.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_each("controller.k1", &self.k1, check_positive)?;
        check_each("controller.k2", &self.k2, check_positive)?;
        check_each("controller.k3", &self.k3, check_positive)?;
        check_each("controller.k4", &self.k4, check_positive)?;
        check_each("controller.torque_max_n_m", &self.torque_max_n_m, check_positive)?;
        check_each("controller.force_min_n", &self.force_min_n, check_finite)?;
        check_each("controller.force_max_n", &self.force_max_n, check_finite)?;
        for i in 0..3 {
            if self.force_min_n[i] >= self.force_max_n[i] {
                return Err(ParamError::new(
                    format!("controller.force_min_n[{}]", i + 1),
                    self.force_min_n[i],
                    "must be < force_max_n",
                ));
            }
        }
        check_positive("controller.force_min_n[3]", self.force_min_n[2])?;
        self.nominal_ambient.validate()?;
        self.design_vehicle.validate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        VehicleParams::default().validate().unwrap();
        ControllerParams::default().validate().unwrap();
        Ambient::NOMINAL.validate().unwrap();
    }

    #[test]
    fn non_physical_values_are_rejected_by_name() {
        let bad_t = Ambient {
            temperature_k: 0.0,
            ..Ambient::NOMINAL
        }
        .validate()
        .unwrap_err();
        assert_eq!(bad_t.name, "ambient.temperature_k");
        assert_eq!(bad_t.value, 0.0);
        let bad_p = Ambient {
            pressure_pa: -1.0,
            ..Ambient::NOMINAL
        }
        .validate()
        .unwrap_err();
        assert_eq!(bad_p.name, "ambient.pressure_pa");
        let nan = Ambient {
            temperature_k: f64::NAN,
            ..Ambient::NOMINAL
        }
        .validate()
        .unwrap_err();
        assert_eq!(nan.reason, "must be finite");

        let v = VehicleParams {
            empty_mass_kg: -9.0,
            ..VehicleParams::default()
        };
        assert_eq!(v.validate().unwrap_err().name, "vehicle.empty_mass_kg");
        let mut v = VehicleParams::default();
        v.inertia_kg_m2[1] = 0.0;
        assert_eq!(v.validate().unwrap_err().name, "vehicle.inertia_kg_m2[2]");
        let v = VehicleParams {
            semi_axis_b_m: 1.3,
            ..VehicleParams::default()
        };
        let err = v.validate().unwrap_err();
        assert_eq!(err.name, "vehicle.semi_axis_b_m");
        assert!(err.to_string().contains("1.3"), "{err}");
        let v = VehicleParams {
            tau_omega_s: f64::INFINITY,
            ..VehicleParams::default()
        };
        assert_eq!(v.validate().unwrap_err().name, "vehicle.tau_omega_s");
        let v = VehicleParams {
            volume_m3: 0.0,
            ..VehicleParams::default()
        };
        assert_eq!(v.validate().unwrap_err().name, "vehicle.volume_m3");

        let mut c = ControllerParams::default();
        c.force_min_n[0] = 6.0;
        assert_eq!(c.validate().unwrap_err().name, "controller.force_min_n[1]");
        let mut c = ControllerParams::default();
        c.nominal_ambient.pressure_pa = 0.0;
        assert_eq!(c.validate().unwrap_err().name, "ambient.pressure_pa");
    }

    #[test]
    fn parameter_sets_round_trip_through_json() {
        let c = ControllerParams::default();
        let text = serde_json::to_string(&c).unwrap();
        let back: ControllerParams = serde_json::from_str(&text).unwrap();
        assert_eq!(back, c);
        // Missing fields take the paper's values.
        let partial: VehicleParams = serde_json::from_str(r#"{"volume_m3": 6.0}"#).unwrap();
        assert_eq!(partial.volume_m3, 6.0);
        assert_eq!(partial.empty_mass_kg, 9.392);
    }
}
