//! Saturated position law (32)-(35).

use crate::numerics::lanes::{Real, array, splat_array};

/// The position controller's data: design mass and lift, gains and force box.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct PositionLaw {
    /// Design translating mass `m = m_t + m_h` (nominal helium), kg.
    pub mass_kg: f64,
    /// Design lift `V g rho_air` (nominal air), N.
    pub lift_n: f64,
    /// Gravitational acceleration `g`, m/s^2.
    pub gravity_m_s2: f64,
    /// Diagonal of `K1`, 1/s^2.
    pub k1: [f64; 3],
    /// Diagonal of `K2`, 1/s.
    pub k2: [f64; 3],
    /// `F_min` in `S_G`, N.
    pub force_min_n: [f64; 3],
    /// `F_max` in `S_G`, N.
    pub force_max_n: [f64; 3],
}

impl PositionLaw {
    /// `gamma_p` of (33): `(m g - V g rho_air) e3 + m K1 (rbar - r) - m K2 v`, N,
    /// component by component (`K1`, `K2` are diagonal).
    /// On arrays, for one vehicle or one per lane ([`Real`]); the reference
    /// `rbar` (m) is shared.
    #[inline(always)]
    pub fn unsaturated_force_of<R: Real>(
        &self,
        reference_m: &[f64; 3],
        position_m: &[R; 3],
        velocity_m_s: &[R; 3],
    ) -> [R; 3] {
        let m = R::splat(self.mass_kg);
        let (k1, k2): ([R; 3], [R; 3]) = (splat_array(&self.k1), splat_array(&self.k2));
        // Written out, not as closures: a closure that LLVM leaves out of
        // line is compiled for the baseline instruction set, and in the AVX2
        // lane kernel its packed operations became calls (callgrind).
        let (r, v) = (reference_m, velocity_m_s);
        let error = [
            R::splat(r[0]) - position_m[0],
            R::splat(r[1]) - position_m[1],
            R::splat(r[2]) - position_m[2],
        ];
        [
            k1[0] * error[0] * m - k2[0] * v[0] * m,
            k1[1] * error[1] * m - k2[1] * v[1] * m,
            R::splat(self.mass_kg * self.gravity_m_s2 - self.lift_n) + k1[2] * error[2] * m - k2[2] * v[2] * m,
        ]
    }

    /// Force command `Fbar_G = sigma_[F_min, F_max](gamma_p)` (32), N in `S_G`,
    /// on arrays, for one vehicle or one per lane.
    #[inline(always)]
    pub fn force_command_of<R: Real>(
        &self,
        reference_m: &[f64; 3],
        position_m: &[R; 3],
        velocity_m_s: &[R; 3],
    ) -> [R; 3] {
        let gamma = self.unsaturated_force_of(reference_m, position_m, velocity_m_s);
        array(|i| gamma[i].saturate(R::splat(self.force_min_n[i]), R::splat(self.force_max_n[i])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn law() -> PositionLaw {
        PositionLaw {
            mass_kg: 10.0,
            lift_n: 60.0,
            gravity_m_s2: 9.81,
            k1: [0.5, 0.2, 0.7],
            k2: [2.0, 1.0, 3.0],
            force_min_n: [-5.8, -5.8, 2.7],
            force_max_n: [5.8, 5.8, 54.6],
        }
    }

    #[test]
    fn each_axis_of_33_has_its_own_gains_and_the_weight_acts_on_z_only() {
        let law = law();
        let r = Vector3::new(1.0, 2.0, 3.0);
        let p = Vector3::new(0.5, 2.5, 2.0);
        let v = Vector3::new(0.1, -0.2, 0.3);
        let g = Vector3::from(law.unsaturated_force_of(&r.data.0[0], &p.data.0[0], &v.data.0[0]));
        let expected = Vector3::new(
            10.0 * 0.5 * 0.5 - 10.0 * 2.0 * 0.1,
            10.0 * 0.2 * -0.5 - 10.0 * 1.0 * -0.2,
            (98.1 - 60.0) + 10.0 * 0.7 * 1.0 - 10.0 * 3.0 * 0.3,
        );
        assert!((g - expected).norm() < 1e-12, "{g} vs {expected}");
        // Far away: every component saturates at its own bound (32).
        let f = law.force_command_of(&[-100.0, 100.0, 100.0], &p.data.0[0], &v.data.0[0]);
        assert_eq!(f, [-5.8, 5.8, 54.6]);
    }

    #[test]
    fn the_force_command_is_the_box_34_of_gamma_p() {
        // Component-wise saturation onto [F_min, F_max]: below, inside, above.
        let law = law();
        let (p, v) = ([0.0; 3], [0.0; 3]);
        let f = law.force_command_of(&[-10.0, 0.3, 100.0], &p, &v);
        assert_eq!(f, [-5.8, 0.2 * (0.3 - 0.0) * 10.0 - 1.0 * 0.0 * 10.0, 54.6]);
        // Far below the reference in z: the lower bound F_min[3] = 2.7 N.
        let f = law.force_command_of(&[0.0, 0.0, -100.0], &p, &v);
        assert_eq!(f[2], 2.7);
    }
}
