//! Aerostatic lift (7) [docs/model.md section 4]. The restoring torque (9)
//! that the lift makes about B is a line of [`super::plant::derivative_with`]
//! (tested there: `the_restoring_torque_9_rights_a_tilted_vehicle`).

/// Lift magnitude `F_b = V g rho_air` (7), N. It acts along `+z_G` at CB.
pub fn lift_n(volume_m3: f64, gravity_m_s2: f64, rho_air_kg_m3: f64) -> f64 {
    volume_m3 * gravity_m_s2 * rho_air_kg_m3
}
