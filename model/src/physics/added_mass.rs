//! Added mass of the oblate-spheroid balloon (22)-(30) [docs/model.md section 6].

use crate::frames::{e3, skew};
use nalgebra::{Matrix3, Matrix6};
use std::f64::consts::PI;

/// Lamb's coefficients of an oblate spheroid, (26)-(28).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpheroidCoefficients {
    /// Eccentricity `e = sqrt(a^2 - b^2)/a` (28).
    pub eccentricity: f64,
    /// `alpha0` (26), equatorial axes.
    pub alpha0: f64,
    /// `beta0` (27), polar axis.
    pub beta0: f64,
}

impl SpheroidCoefficients {
    /// Coefficients for semi-axes `a > b > 0` (m).
    pub fn new(a_m: f64, b_m: f64) -> Self {
        let e = (a_m * a_m - b_m * b_m).sqrt() / a_m;
        let s = (1.0 - e * e).sqrt();
        let e3 = e * e * e;
        Self {
            eccentricity: e,
            alpha0: s / e3 * (e.asin() - e * s),
            beta0: 2.0 * s / e3 * (e / s - e.asin()),
        }
    }
}

/// Added-mass blocks in `S_B` about B (29)-(30), SI units (kg, kg m, kg m^2).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AddedMass {
    /// `M11 = diag(m_, m_, m3_)` (22)-(24), kg.
    pub m11: Matrix3<f64>,
    /// `M12 = -d M11_ [e3 x]`, kg m.
    pub m12: Matrix3<f64>,
    /// `M21 = M12^T`, kg m.
    pub m21: Matrix3<f64>,
    /// `M22 = M22_ - d^2 [e3 x] M11_ [e3 x]`, kg m^2.
    pub m22: Matrix3<f64>,
}

impl AddedMass {
    /// Added mass of the spheroid with semi-axes `a > b` (m) whose centre CB lies
    /// `d` (m) above B, in air of density `rho_air` (kg/m^3). The spheroid's own
    /// volume `(4 pi/3) a^2 b` is used, as in (23)-(25).
    pub fn new(a_m: f64, b_m: f64, cb_above_cm_m: f64, rho_air_kg_m3: f64) -> Self {
        let c = SpheroidCoefficients::new(a_m, b_m);
        let displaced_mass = 4.0 * PI / 3.0 * a_m * a_m * b_m * rho_air_kg_m3;
        let m_xy = displaced_mass * c.alpha0 / (2.0 - c.alpha0); // (23)
        let m_z = displaced_mass * c.beta0 / (2.0 - c.beta0); // (24)
        let j_xy = displaced_mass / 5.0 * (a_m * a_m + b_m * b_m) * (c.beta0 - c.alpha0) / 2.0; // (25)
        let m11_cb = Matrix3::from_diagonal(&nalgebra::Vector3::new(m_xy, m_xy, m_z));
        let m22_cb = Matrix3::from_diagonal(&nalgebra::Vector3::new(j_xy, j_xy, 0.0));
        let e3x = skew(&e3());
        let m12 = -cb_above_cm_m * m11_cb * e3x;
        Self {
            m11: m11_cb,
            m12,
            m21: m12.transpose(),
            m22: m22_cb - cb_above_cm_m * cb_above_cm_m * e3x * m11_cb * e3x,
        }
    }

    /// The 6x6 added-mass matrix `M_a = [[M11, M12], [M21, M22]]`.
    pub fn matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.m11);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.m12);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&self.m21);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.m22);
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lamb_coefficients_sum_to_two() {
        for &(a, b) in &[(1.25, 0.8), (1.0, 0.999), (2.0, 0.1)] {
            let c = SpheroidCoefficients::new(a, b);
            assert!((2.0 * c.alpha0 + c.beta0 - 2.0).abs() < 1e-9, "{c:?}");
        }
    }

    #[test]
    fn near_sphere_limit_is_half_the_displaced_mass() {
        // A sphere's added mass is half the displaced mass on every axis and it
        // has no rotational added inertia.
        let (r, rho) = (1.0, 1.2);
        let am = AddedMass::new(r, r * (1.0 - 1e-4), 0.0, rho);
        let half = 0.5 * 4.0 * PI / 3.0 * r.powi(3) * rho;
        assert!((am.m11[(0, 0)] / half - 1.0).abs() < 1e-3);
        assert!((am.m11[(2, 2)] / half - 1.0).abs() < 1e-3);
        assert!(am.m22[(0, 0)] < 1e-3 * half);
    }

    #[test]
    fn table_1_added_mass_values() {
        // Independent evaluation of (23)-(28) for a = 1.25 m, b = 0.8 m at
        // rho_air = 1.2047 kg/m^3 (by hand, in Python): e = 0.768375,
        // alpha0 = 0.542500, beta0 = 0.915000; m_ = 2.34784 kg,
        // m3_ = 5.31947 kg, j_ = 0.517511 kg m^2.
        let am = AddedMass::new(1.25, 0.8, 0.85, 1.2047);
        let c = SpheroidCoefficients::new(1.25, 0.8);
        assert!((c.eccentricity - 0.768_375).abs() < 1e-5, "{c:?}");
        assert!((c.alpha0 - 0.542_500).abs() < 1e-6, "{c:?}");
        assert!((c.beta0 - 0.915_000).abs() < 1e-6, "{c:?}");
        assert!((am.m11[(0, 0)] - 2.347_84).abs() < 1e-5, "{}", am.m11);
        assert!((am.m11[(2, 2)] - 5.319_47).abs() < 1e-5, "{}", am.m11);
        let j_cb = am.m22[(0, 0)] - 0.85f64.powi(2) * am.m11[(1, 1)];
        assert!((j_cb - 0.517_511).abs() < 1e-6, "{}", am.m22);
        // Transfer to B (29)-(30): couplings +-d m_ and d^2 m_ on the tilt axes.
        assert!((am.m12[(0, 1)] - 0.85 * am.m11[(0, 0)]).abs() < 1e-12, "{}", am.m12);
        assert!((am.m12[(1, 0)] + 0.85 * am.m11[(0, 0)]).abs() < 1e-12, "{}", am.m12);
        assert_eq!(am.m22[(2, 2)], 0.0);
        let ma = am.matrix();
        assert!((ma - ma.transpose()).norm() < 1e-14);
    }
}
