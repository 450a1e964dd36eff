//! Everything in the state derivative that depends only on the parameters and
//! the ambient, as plain numbers, computed when a [`crate::physics::Plant`] is
//! built or its ambient set and never per evaluation.
//!
//! The derivative reads the added mass (29)-(30) through the entries that its
//! structure leaves non-zero: `M11 = diag(m_, m_, m3_)`, `M12` with only
//! `(0,1) = d m_` and `(1,0) = -d m_`, `M21 = M12^T`, and
//! `M22 = diag(j_ + d^2 m_, j_ + d^2 m_, 0)` [docs/model.md section 6]. The test
//! `the_added_mass_has_the_sparsity_the_derivative_uses` checks that every other
//! entry is exactly zero, so that leaving it out changes no result.

use super::added_mass::AddedMass;
use super::balance::StaticBalance;
use super::generalized_mass::BlockInverse;
use super::rotors::HexagonEfforts;
use crate::numerics::lanes::Lanes;
use crate::params::VehicleParams;

/// The derivative's constants (SI units), for one vehicle (`R = f64`) or
/// one vehicle per lane ([`Lanes`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DerivativeCoefficients<R = f64> {
    /// Rotor speed coefficient `k_omega` (4).
    pub k_omega: R,
    /// Command bound `wbar_max` (4), rad/s.
    pub omega_max_rad_s: R,
    /// Inverse rotor time constant `1 / tau_omega` (4), 1/s.
    pub inverse_tau_omega_per_s: R,
    /// Thrust and torques (2)-(3), (6) of the rotor speeds.
    pub efforts: HexagonEfforts<R>,
    /// Rotor inertia `J_r`, kg m^2.
    pub rotor_inertia_kg_m2: R,
    /// Principal inertia `J` (diagonal), kg m^2.
    pub inertia_kg_m2: [R; 3],
    /// `F_b - m g`, N: lift minus weight, along `z_G`.
    pub net_lift_n: R,
    /// `d F_b`, N m: the restoring torque (9) per unit of `e3 x D e3`.
    pub restoring_n_m: R,
    /// Diagonal of `M11`, kg.
    pub m11: [R; 3],
    /// `M12[0,1]` and `M12[1,0]`, kg m.
    pub m12_01: R,
    /// See `m12_01`.
    pub m12_10: R,
    /// `M21[0,1]` and `M21[1,0]`, kg m.
    pub m21_01: R,
    /// See `m21_01`.
    pub m21_10: R,
    /// `M22[0,0]` and `M22[1,1]`, kg m^2 (`M22[2,2]` is 0).
    pub m22: [R; 2],
    /// The block-sparse inverse of the generalized mass.
    pub inverse: BlockInverse<R>,
}

impl DerivativeCoefficients {
    /// Gathers the constants of a plant.
    pub fn new(
        params: &VehicleParams,
        balance: &StaticBalance,
        efforts: HexagonEfforts,
        added_mass: &AddedMass,
        inverse: BlockInverse,
    ) -> Self {
        Self {
            k_omega: params.k_omega,
            omega_max_rad_s: params.omega_max_rad_s,
            inverse_tau_omega_per_s: 1.0 / params.tau_omega_s,
            efforts,
            rotor_inertia_kg_m2: params.rotor_inertia_kg_m2,
            inertia_kg_m2: params.inertia_kg_m2,
            net_lift_n: balance.lift_n - balance.mass_kg * params.gravity_m_s2,
            restoring_n_m: params.cb_above_cm_m * balance.lift_n,
            m11: [added_mass.m11[(0, 0)], added_mass.m11[(1, 1)], added_mass.m11[(2, 2)]],
            m12_01: added_mass.m12[(0, 1)],
            m12_10: added_mass.m12[(1, 0)],
            m21_01: added_mass.m21[(0, 1)],
            m21_10: added_mass.m21[(1, 0)],
            m22: [added_mass.m22[(0, 0)], added_mass.m22[(1, 1)]],
            inverse,
        }
    }
}

impl<const W: usize> DerivativeCoefficients<Lanes<W>> {
    /// One vehicle's constants per lane.
    pub fn gather(per_lane: &[DerivativeCoefficients; W]) -> Self {
        let lanes = |get: fn(&DerivativeCoefficients) -> f64| Lanes::from_fn(|i| get(&per_lane[i]));
        let efforts = |get: fn(&HexagonEfforts) -> f64| Lanes::from_fn(|i| get(&per_lane[i].efforts));
        Self {
            k_omega: lanes(|k| k.k_omega),
            omega_max_rad_s: lanes(|k| k.omega_max_rad_s),
            inverse_tau_omega_per_s: lanes(|k| k.inverse_tau_omega_per_s),
            efforts: HexagonEfforts {
                thrust: efforts(|e| e.thrust),
                half_arm: efforts(|e| e.half_arm),
                arm: efforts(|e| e.arm),
                pitch_arm: efforts(|e| e.pitch_arm),
                yaw: efforts(|e| e.yaw),
            },
            rotor_inertia_kg_m2: lanes(|k| k.rotor_inertia_kg_m2),
            inertia_kg_m2: [
                lanes(|k| k.inertia_kg_m2[0]),
                lanes(|k| k.inertia_kg_m2[1]),
                lanes(|k| k.inertia_kg_m2[2]),
            ],
            net_lift_n: lanes(|k| k.net_lift_n),
            restoring_n_m: lanes(|k| k.restoring_n_m),
            m11: [lanes(|k| k.m11[0]), lanes(|k| k.m11[1]), lanes(|k| k.m11[2])],
            m12_01: lanes(|k| k.m12_01),
            m12_10: lanes(|k| k.m12_10),
            m21_01: lanes(|k| k.m21_01),
            m21_10: lanes(|k| k.m21_10),
            m22: [lanes(|k| k.m22[0]), lanes(|k| k.m22[1])],
            inverse: BlockInverse::gather(&per_lane.each_ref().map(|k| k.inverse)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Ambient;
    use nalgebra::Matrix3;

    /// Entries `(row, column)` of each 3x3 block that the derivative reads.
    fn pattern(block: &str) -> &'static [(usize, usize)] {
        match block {
            "M11" => &[(0, 0), (1, 1), (2, 2)],
            "M12" | "M21" => &[(0, 1), (1, 0)],
            _ => &[(0, 0), (1, 1)],
        }
    }

    #[test]
    fn the_added_mass_has_the_sparsity_the_derivative_uses() {
        for (a, b, d, rho) in [(1.25, 0.8, 0.85, 1.2047), (1.7, 0.55, 0.31, 0.9), (1.1, 1.05, 2.0, 1.4)] {
            let am = AddedMass::new(a, b, d, rho);
            let blocks: [(&str, Matrix3<f64>); 4] =
                [("M11", am.m11), ("M12", am.m12), ("M21", am.m21), ("M22", am.m22)];
            for (name, m) in blocks {
                for r in 0..3 {
                    for c in 0..3 {
                        let used = pattern(name).contains(&(r, c));
                        assert_eq!(m[(r, c)] != 0.0, used, "{name}[{r},{c}] = {} for a = {a}", m[(r, c)]);
                    }
                }
            }
            // The structure of (29)-(30): M11 isotropic about z_B, M21 = M12^T,
            // the couplings +-d m_.
            assert_eq!(am.m11[(0, 0)], am.m11[(1, 1)]);
            assert_eq!(am.m21, am.m12.transpose());
            assert_eq!(am.m12[(0, 1)], -am.m12[(1, 0)]);
            assert!((am.m12[(0, 1)] - d * am.m11[(0, 0)]).abs() < 1e-14);
        }
    }

    #[test]
    fn the_constants_are_those_of_the_parameters_and_the_ambient() {
        let params = VehicleParams::default();
        let plant = crate::physics::Plant::new(params.clone(), Ambient::NOMINAL).unwrap();
        let k = plant.coefficients();
        // docs/model.md section 9: m g - F_b = 38.15 N.
        assert!((k.net_lift_n + 38.15).abs() < 0.01, "{}", k.net_lift_n);
        assert_eq!(k.restoring_n_m, 0.85 * plant.lift_n());
        // The lever arms of (6) times k_f: l/2, l, l sqrt(3)/2 and k = k_tau/k_f.
        let e = &k.efforts;
        let kf = params.k_f;
        assert_eq!((e.thrust, e.half_arm, e.arm), (kf, kf * 0.5, kf));
        assert!((e.pitch_arm / kf - 3f64.sqrt() / 2.0).abs() < 1e-15);
        assert!((e.yaw - params.k_tau).abs() < 1e-20);
    }
}
