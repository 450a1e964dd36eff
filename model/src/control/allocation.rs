//! Minimum-norm control allocation (43)-(44).

use crate::numerics::lanes::{Real, array};
use crate::params::ParamError;
use crate::physics::rotors::effort_matrix;
use nalgebra::{Matrix4, Matrix6x4, Vector6};

/// Rotor-speed allocation with the pseudo-inverse `F^T (F F^T)^-1` precomputed.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct Allocation {
    pseudo_inverse: Matrix6x4<f64>,
    k_f: f64,
    omega_max_rad_s: f64,
}

impl Allocation {
    /// For arm length `l` (m), `k_f`, `k_tau` and the command bound `wbar_max`
    /// (rad/s). `F F^T` is diagonal and positive for the hexa-rotor geometry of
    /// (6) with `l > 0` and `k_tau > 0`; a singular or non-finite one is an error.
    pub fn new(arm_length_m: f64, k_f: f64, k_tau: f64, omega_max_rad_s: f64) -> Result<Self, ParamError> {
        let f = effort_matrix(arm_length_m, k_tau / k_f);
        let fft: Matrix4<f64> = f * f.transpose();
        let pseudo_inverse = fft
            .try_inverse()
            .map(|inverse| f.transpose() * inverse)
            .filter(|p| p.iter().all(|x| x.is_finite()))
            .ok_or_else(|| {
                ParamError::new(
                    "vehicle.arm_length_m",
                    arm_length_m,
                    format!(
                        "with k_tau/k_f = {} m gives a singular allocation F F^T (6), (43)",
                        k_tau / k_f
                    ),
                )
            })?;
        Ok(Self {
            pseudo_inverse,
            k_f,
            omega_max_rad_s,
        })
    }

    /// Thrust commands `fbar = F^T (F F^T)^-1 [Fbar_c; Tbar_c]` (43), N.
    pub fn thrusts_n(&self, force_n: f64, torque_n_m: &nalgebra::Vector3<f64>) -> Vector6<f64> {
        Vector6::from(self.thrusts_of(force_n, &torque_n_m.data.0[0]))
    }

    /// [`Allocation::thrusts_n`] for one vehicle or one per lane ([`Real`]).
    #[inline(always)]
    pub fn thrusts_of<R: Real>(&self, force_n: R, torque_n_m: &[R; 3]) -> [R; 6] {
        let p = &self.pseudo_inverse;
        let u = [force_n, torque_n_m[0], torque_n_m[1], torque_n_m[2]];
        let c = |i: usize, j: usize| R::splat(p[(i, j)]);
        array(|i| c(i, 0) * u[0] + c(i, 1) * u[1] + c(i, 2) * u[2] + c(i, 3) * u[3])
    }

    /// Rotor speed commands (44): `wbar_i = sqrt(max(fbar_i, 0) / k_f)`,
    /// clamped to `[0, wbar_max]`, rad/s.
    pub fn rotor_speeds_rad_s(&self, force_n: f64, torque_n_m: &nalgebra::Vector3<f64>) -> Vector6<f64> {
        Vector6::from(self.rotor_speeds_of(force_n, &torque_n_m.data.0[0]))
    }

    /// [`Allocation::rotor_speeds_rad_s`] for one vehicle or one per lane.
    #[inline(always)]
    pub fn rotor_speeds_of<R: Real>(&self, force_n: R, torque_n_m: &[R; 3]) -> [R; 6] {
        let (zero, k_f, max) = (R::splat(0.0), R::splat(self.k_f), R::splat(self.omega_max_rad_s));
        let f = self.thrusts_of(force_n, torque_n_m);
        array(|i| (f[i].max_of(zero) / k_f).sqrt().min_of(max))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::rotors::thrusts_n;
    use nalgebra::Vector3;

    #[test]
    fn allocation_reproduces_feasible_efforts_exactly() {
        let (l, kf, kt) = (1.0, 1.2838e-5, 3.0811e-7);
        let alloc = Allocation::new(l, kf, kt, 906.66).unwrap();
        let f = effort_matrix(l, kt / kf);
        for (force, torque) in [
            (38.15, Vector3::new(0.0, 0.0, 0.0)),
            (40.0, Vector3::new(1.5, -2.0, 0.3)),
            (30.0, Vector3::new(-3.0, 1.0, -0.5)),
        ] {
            let w = alloc.rotor_speeds_rad_s(force, &torque);
            assert!(w.iter().all(|&wi| wi > 0.0 && wi < 906.66));
            let efforts = f * thrusts_n(&w, kf);
            assert!((efforts[0] - force).abs() < 1e-10);
            assert!((Vector3::new(efforts[1], efforts[2], efforts[3]) - torque).norm() < 1e-10);
        }
    }

    #[test]
    fn allocation_is_minimum_norm() {
        // Any other solution of F f = u differs by a null-space vector of F,
        // which is orthogonal to the pseudo-inverse solution.
        let (l, kf, kt) = (1.0, 1.2838e-5, 3.0811e-7);
        let alloc = Allocation::new(l, kf, kt, 906.66).unwrap();
        let f_min = alloc.thrusts_n(40.0, &Vector3::new(1.0, 2.0, 0.1));
        let f = effort_matrix(l, kt / kf);
        let null = Vector6::new(1.0, -1.0, 0.0, 1.0, -1.0, 0.0); // opposite rotors pairwise
        assert!((f * null).norm() < 1e-12, "{}", f * null);
        assert!(f_min.dot(&null).abs() < 1e-10);
        // The written-out product is the matrix product.
        let u = nalgebra::Vector4::new(40.0, 1.0, 2.0, 0.1);
        assert!((f_min - alloc.pseudo_inverse * u).norm() < 1e-14);
    }

    #[test]
    fn infeasible_thrusts_are_clamped() {
        let alloc = Allocation::new(1.0, 1.2838e-5, 3.0811e-7, 906.66).unwrap();
        let w = alloc.rotor_speeds_rad_s(5.0, &Vector3::new(16.0, 0.0, 0.0));
        assert!(w.iter().any(|&wi| wi == 0.0));
        let w = alloc.rotor_speeds_rad_s(200.0, &Vector3::zeros());
        assert!(w.iter().all(|&wi| wi == 906.66));
    }

    #[test]
    fn a_singular_geometry_is_an_error_not_zero_commands() {
        // l = 0 puts every rotor on the centre of mass: no roll or pitch authority.
        let err = Allocation::new(0.0, 1.2838e-5, 3.0811e-7, 906.66).unwrap_err();
        assert!(err.reason.contains("singular"), "{err}");
        assert!(Allocation::new(1.0, 1.2838e-5, 1e-300, 906.66).is_err());
    }
}
