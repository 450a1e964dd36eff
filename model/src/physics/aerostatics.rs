//! Aerostatic lift (7) and restoring torque (9) [docs/model.md section 4].

use crate::frames::e3;
use nalgebra::{Matrix3, Vector3};

/// Lift magnitude `F_b = V g rho_air` (7), N. It acts along `+z_G` at CB.
pub fn lift_n(volume_m3: f64, gravity_m_s2: f64, rho_air_kg_m3: f64) -> f64 {
    volume_m3 * gravity_m_s2 * rho_air_kg_m3
}

/// Restoring torque about B in `S_B`, (9): `T_b = d e3 x (F_b D e3)`, N m,
/// with CB a distance `d` (m) above B along `z_B` and `D = D^{B/G}`.
pub fn restoring_torque_b(cb_above_cm_m: f64, lift_n: f64, d: &Matrix3<f64>) -> Vector3<f64> {
    let up_in_body = d.column(2).into_owned(); // D e3
    e3().cross(&up_in_body) * (cb_above_cm_m * lift_n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::Euler123;

    #[test]
    fn restoring_torque_rights_a_tilted_vehicle() {
        // Rolled by +phi: the torque about x_B is -d F_b sin(phi), back to level.
        let phi = 0.2;
        let d = Euler123 {
            phi,
            theta: 0.0,
            psi: 0.0,
        }
        .to_matrix();
        let t = restoring_torque_b(0.85, 62.0, &d);
        assert!((t.x + 0.85 * 62.0 * phi.sin()).abs() < 1e-12, "{t}");
        assert!(t.y.abs() < 1e-12 && t.z.abs() < 1e-15);
        // Pitched by +theta: the torque about y_B is -d F_b sin(theta).
        let theta = -0.1;
        let d = Euler123 {
            phi: 0.0,
            theta,
            psi: 0.0,
        }
        .to_matrix();
        let t = restoring_torque_b(0.85, 62.0, &d);
        assert!((t.y + 0.85 * 62.0 * theta.sin()).abs() < 1e-12, "{t}");
        // Level: no torque whatever the heading.
        let d = Euler123 {
            phi: 0.0,
            theta: 0.0,
            psi: 2.0,
        }
        .to_matrix();
        assert!(restoring_torque_b(0.85, 62.0, &d).norm() < 1e-14);
    }
}
