//! Attitude-command generation (39)-(42) and the feedback-linearised,
//! saturated attitude law (37)-(38).
//!
//! # The command matrix without sines and cosines
//! `Dbar = R3(psibar) R2(thetabar) R1(phibar)` (42) with `thetabar = asin(n_1)`
//! and `phibar = atan2(-n_2, n_3)` for the force direction `n = Fbar_G / |Fbar_G|`.
//! With `rho = sqrt(n_2^2 + n_3^2) = cos(thetabar)` these give exactly
//! `sin(thetabar) = n_1`, `cos(phibar) = n_3 / rho`, `sin(phibar) = -n_2 / rho`,
//! so the third row of `Dbar` is `n` itself and the other two need only
//! `sin(psibar)`, `cos(psibar)` ([`AttitudeCommand::new`]). The angles are
//! still computed, once, because they are outputs.

use crate::frames::Euler123;
use crate::numerics::lanes::{Real, array, splat_array};
use crate::numerics::trig::{asin, atan2};
use nalgebra::{Matrix3, Vector3};

/// The attitude command of one sample: magnitude, angles and matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeCommand {
    /// Force magnitude command `Fbar_c = |Fbar_G|`, N.
    pub force_magnitude_n: f64,
    /// `(phibar, thetabar, psibar)`, rad.
    pub angles: Euler123,
    /// `Dbar` of (42), row by row.
    pub rows: [[f64; 3]; 3],
}

impl AttitudeCommand {
    /// From the force command `Fbar_G` (N, `S_G`, with `Fbar_G_3 > 0`) and the
    /// heading command `psibar` (rad), (39)-(42).
    pub fn new(force_cmd_g_n: &Vector3<f64>, heading_cmd_rad: f64) -> Self {
        let cmd = AttitudeCommandOf::new(&force_cmd_g_n.data.0[0], heading_cmd_rad);
        let [phi, theta, psi] = cmd.angles;
        Self {
            force_magnitude_n: cmd.force_magnitude_n,
            angles: Euler123 { phi, theta, psi },
            rows: cmd.rows,
        }
    }
}

/// A heading command `psibar` (rad) with the sine and cosine that (42) takes
/// of it. A mission's heading is constant over a leg, so a caller that samples
/// it keeps one and renews it only when the heading changes
/// ([`HeadingCmd::at`]), instead of calling `sin_cos` at every sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadingCmd {
    /// `psibar`, rad.
    pub rad: f64,
    /// `sin(psibar)`.
    pub sin: f64,
    /// `cos(psibar)`.
    pub cos: f64,
}

impl HeadingCmd {
    /// The heading `rad` and its `sin_cos`.
    pub fn new(rad: f64) -> Self {
        let (sin, cos) = rad.sin_cos();
        Self { rad, sin, cos }
    }

    /// `self` if it is the heading `rad` bit for bit, else [`HeadingCmd::new`]`(rad)`.
    #[inline(always)]
    pub fn at(self, rad: f64) -> Self {
        if self.rad.to_bits() == rad.to_bits() {
            self
        } else {
            Self::new(rad)
        }
    }
}

impl Default for HeadingCmd {
    /// Heading 0: `sin = 0`, `cos = 1`.
    fn default() -> Self {
        Self::new(0.0)
    }
}

/// [`AttitudeCommand`] for one vehicle or one per lane ([`Real`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeCommandOf<R> {
    /// Force magnitude command `Fbar_c = |Fbar_G|`, N.
    pub force_magnitude_n: R,
    /// `[phibar, thetabar, psibar]`, rad.
    pub angles: [R; 3],
    /// `Dbar` of (42), row by row.
    pub rows: [[R; 3]; 3],
}

impl<R: Real> AttitudeCommandOf<R> {
    /// [`AttitudeCommand::new`], the heading command (rad) shared by the lanes,
    /// so that its sine and cosine are taken once.
    #[inline(always)]
    pub fn new(force_cmd_g_n: &[R; 3], heading_cmd_rad: f64) -> Self {
        Self::with_heading(force_cmd_g_n, &HeadingCmd::new(heading_cmd_rad))
    }

    /// [`AttitudeCommandOf::new`] with the heading's sine and cosine given.
    #[inline(always)]
    pub fn with_heading(force_cmd_g_n: &[R; 3], heading: &HeadingCmd) -> Self {
        let f = force_cmd_g_n;
        let magnitude = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        let [n1, n2, n3] = [f[0] / magnitude, f[1] / magnitude, f[2] / magnitude];
        let angles = [
            atan2(-n2, n3),
            asin(n1.clamp_to(R::splat(-1.0), R::splat(1.0))),
            R::splat(heading.rad),
        ];
        // cos and sin of thetabar and phibar, from n (module documentation).
        let rho = (n2 * n2 + n3 * n3).sqrt();
        let (s2, c2) = (n1, rho);
        let (s1, c1) = (-n2 / rho, n3 / rho);
        let (s3, c3) = (R::splat(heading.sin), R::splat(heading.cos));
        let rows = [
            [c2 * c3, c1 * s3 + s1 * s2 * c3, s1 * s3 - c1 * s2 * c3],
            [-c2 * s3, c1 * c3 - s1 * s2 * s3, s1 * c3 + c1 * s2 * s3],
            [n1, n2, n3],
        ];
        Self {
            force_magnitude_n: magnitude,
            angles,
            rows,
        }
    }
}

/// The attitude controller's data: design inertia, lift, CB offset, gains, bound.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct AttitudeLaw {
    /// Design inertia `J` (diagonal), kg m^2.
    pub inertia_kg_m2: [f64; 3],
    /// Rotor inertia `J_r`, kg m^2.
    pub rotor_inertia_kg_m2: f64,
    /// Design lift `F_b` (nominal air), N.
    pub lift_n: f64,
    /// CB-CM displacement `d`, m.
    pub cb_above_cm_m: f64,
    /// Diagonal of `K3`, 1/s^2.
    pub k3: [f64; 3],
    /// Diagonal of `K4`, 1/s.
    pub k4: [f64; 3],
    /// `T_max`, N m.
    pub torque_max_n_m: [f64; 3],
}

/// The 1-2-3 angles (rad) of `A B^T` for row-major `A`, `B`, from the five
/// entries that [`Euler123::from_matrix`] reads: `(A B^T)_ij = a_i . b_j`
/// (with the branch-free `atan2` and `asin` of [`crate::numerics::trig`]).
#[inline(always)]
fn euler_of_a_bt<R: Real>(a: &[[R; 3]; 3], b: &[[R; 3]; 3]) -> [R; 3] {
    let dot = |i: usize, j: usize| a[i][0] * b[j][0] + a[i][1] * b[j][1] + a[i][2] * b[j][2];
    [
        atan2(-dot(2, 1), dot(2, 2)),
        asin(dot(2, 0).clamp_to(R::splat(-1.0), R::splat(1.0))),
        atan2(-dot(1, 0), dot(0, 0)),
    ]
}

/// A `Matrix3` as rows.
pub fn rows_of(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
}

impl AttitudeLaw {
    /// `gamma_a` of (38), N m:
    /// `-d F_b [e3 x] D e3 + Omega x J Omega + J_r (Omega x e3) sum (-1)^i wbar_i
    ///  - J K3 eps - J K4 Omega`, with `eps` the 1-2-3 angles of `D Dbar^T`
    /// and `signed_rotor_cmd_rad_s = sum (-1)^i wbar_i` of the previous commands.
    /// `D` and `Dbar` as rows, for one vehicle or one per lane ([`Real`]);
    /// the cross products with `e3` and the diagonal `J`, `K3`, `K4` written out.
    #[inline(always)]
    pub fn unsaturated_torque_of<R: Real>(
        &self,
        d: &[[R; 3]; 3],
        d_cmd: &[[R; 3]; 3],
        om: &[R; 3],
        signed_rotor_cmd_rad_s: R,
    ) -> [R; 3] {
        let eps = euler_of_a_bt(d, d_cmd);
        let (j, k3, k4): ([R; 3], [R; 3], [R; 3]) = (
            splat_array(&self.inertia_kg_m2),
            splat_array(&self.k3),
            splat_array(&self.k4),
        );
        let restoring = R::splat(self.cb_above_cm_m * self.lift_n);
        let gyro = R::splat(self.rotor_inertia_kg_m2) * signed_rotor_cmd_rad_s;
        // -(e3 x D e3) d F_b = (D23, -D13, 0) d F_b; Omega x e3 = (Omega_2, -Omega_1, 0).
        let j_om = [j[0] * om[0], j[1] * om[1], j[2] * om[2]];
        let om_x_j_om = [
            om[1] * j_om[2] - om[2] * j_om[1],
            om[2] * j_om[0] - om[0] * j_om[2],
            om[0] * j_om[1] - om[1] * j_om[0],
        ];
        [
            d[1][2] * restoring + om_x_j_om[0] + om[1] * gyro - j[0] * (k3[0] * eps[0] + k4[0] * om[0]),
            -d[0][2] * restoring + om_x_j_om[1] + -om[0] * gyro - j[1] * (k3[1] * eps[1] + k4[1] * om[1]),
            om_x_j_om[2] - j[2] * (k3[2] * eps[2] + k4[2] * om[2]),
        ]
    }

    /// Torque command `Tbar_c = sigma_[-T_max, T_max](gamma_a)` (37), N m in
    /// `S_B`, on rows and arrays, for one vehicle or one per lane ([`Real`]).
    #[inline(always)]
    pub fn torque_command_of<R: Real>(
        &self,
        d: &[[R; 3]; 3],
        d_cmd: &[[R; 3]; 3],
        om: &[R; 3],
        signed_rotor_cmd_rad_s: R,
    ) -> [R; 3] {
        let gamma = self.unsaturated_torque_of(d, d_cmd, om, signed_rotor_cmd_rad_s);
        let t_max = &self.torque_max_n_m;
        array(|i| gamma[i].saturate(R::splat(-t_max[i]), R::splat(t_max[i])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::e3;

    #[test]
    fn a_kept_heading_is_renewed_only_when_the_heading_changes() {
        let kept = HeadingCmd::new(0.7);
        assert_eq!((kept.sin, kept.cos), 0.7f64.sin_cos());
        assert_eq!(kept.at(0.7), kept);
        let renewed = kept.at(-1.3);
        assert_eq!(
            (renewed.rad, renewed.sin, renewed.cos),
            (-1.3, (-1.3f64).sin(), (-1.3f64).cos())
        );
        // -0 and +0 are different bits: renewed, to the same sine and cosine.
        assert_eq!(HeadingCmd::default().at(-0.0).rad.to_bits(), (-0.0f64).to_bits());
        assert_eq!((HeadingCmd::default().sin, HeadingCmd::default().cos), (0.0, 1.0));
    }

    #[test]
    fn attitude_command_tilts_the_thrust_onto_the_force_command() {
        let f = Vector3::new(3.0, -2.0, 38.0);
        let AttitudeCommand {
            force_magnitude_n: mag,
            angles: cmd,
            ..
        } = AttitudeCommand::new(&f, 0.6);
        assert!((mag - f.norm()).abs() < 1e-12);
        // Third row of (39): Dbar^T e3 = nbar.
        let thrust_dir = cmd.to_matrix().transpose() * e3();
        assert!((thrust_dir - f / mag).norm() < 1e-14, "{thrust_dir}");
        assert_eq!(cmd.psi, 0.6);
    }

    #[test]
    fn the_command_matrix_formed_from_the_force_direction_is_matrix_42() {
        // Against R3(psi) R2(theta) R1(phi) from sines and cosines of the
        // angles, for tilts up to the force box's corners and beyond.
        // Near 90 degrees of tilt cos(asin(n_1)) loses digits that the
        // algebraic form keeps, hence the looser bound of the last case.
        for (f, psi, bound) in [
            (Vector3::new(3.0, -2.0, 38.0), 0.6, 2e-15),
            (Vector3::new(-5.8, 5.8, 2.7), -2.9, 2e-15),
            (Vector3::new(5.8, -5.8, 54.6), 3.1, 2e-15),
            (Vector3::new(0.0, 0.0, 38.15), 0.0, 0.0),
            (Vector3::new(-40.0, 1e-3, 0.5), 1.0, 2e-14),
        ] {
            let cmd = AttitudeCommand::new(&f, psi);
            let by_angles = cmd.angles.to_matrix();
            let rows = Matrix3::from_fn(|i, j| cmd.rows[i][j]);
            assert!((rows - by_angles).norm() <= bound, "{f}: {}", rows - by_angles);
            let back = Euler123::from_matrix(&rows);
            assert!((back.phi - cmd.angles.phi).abs() < 1e-14 && (back.psi - psi).abs() < 1e-14);
            // The third row is the force direction itself.
            assert_eq!(cmd.rows[2], [f.x / f.norm(), f.y / f.norm(), f.z / f.norm()]);
            assert!((rows * rows.transpose() - Matrix3::identity()).norm() < 2e-15);
        }
    }

    #[test]
    fn the_row_form_of_the_law_equals_the_matrix_form() {
        let law = law();
        let d = Euler123 {
            phi: 0.1,
            theta: -0.05,
            psi: 0.3,
        }
        .to_matrix();
        let d_cmd = AttitudeCommand::new(&Vector3::new(1.0, -0.7, 38.0), 0.25);
        let omega = Vector3::new(0.02, -0.03, 0.1);
        let by_rows = law.unsaturated_torque_of(&rows_of(&d), &d_cmd.rows, &[omega.x, omega.y, omega.z], 12.0);
        let dbar = d_cmd.angles.to_matrix();
        let eps = Vector3::from(Euler123::from_matrix(&(d * dbar.transpose())).to_array());
        let j = Matrix3::from_diagonal(&Vector3::from(law.inertia_kg_m2));
        let expected = -e3().cross(&d.column(2).into_owned()) * (0.85 * 62.6)
            + omega.cross(&(j * omega))
            + omega.cross(&e3()) * (0.001 * 12.0)
            - j * (Matrix3::from_diagonal(&Vector3::from(law.k3)) * eps
                + Matrix3::from_diagonal(&Vector3::from(law.k4)) * omega);
        assert!(
            (Vector3::from(by_rows) - expected).norm() < 1e-13,
            "{by_rows:?} vs {expected}"
        );
    }

    /// `gamma_a` of (38) for matrices and vectors: [`AttitudeLaw::unsaturated_torque_of`].
    fn gamma_a(
        law: &AttitudeLaw,
        d: &Matrix3<f64>,
        d_cmd: &Matrix3<f64>,
        om: &Vector3<f64>,
        signed_rotor_cmd_rad_s: f64,
    ) -> Vector3<f64> {
        Vector3::from(law.unsaturated_torque_of(
            &rows_of(d),
            &rows_of(d_cmd),
            &[om.x, om.y, om.z],
            signed_rotor_cmd_rad_s,
        ))
    }

    fn law() -> AttitudeLaw {
        AttitudeLaw {
            inertia_kg_m2: [2.0633, 2.0651, 1.9556],
            rotor_inertia_kg_m2: 0.001,
            lift_n: 62.6,
            cb_above_cm_m: 0.85,
            k3: [20.0, 50.0, 1.0],
            k4: [10.0, 20.0, 1.0],
            torque_max_n_m: [16.3, 14.1, 0.58],
        }
    }

    #[test]
    fn the_torque_command_37_is_gamma_a_saturated_per_axis() {
        let law = law();
        let level = rows_of(&Matrix3::identity());
        // Small errors: the command is gamma_a itself.
        let rolled = rows_of(
            &Euler123 {
                phi: 0.01,
                theta: -0.005,
                psi: 0.02,
            }
            .to_matrix(),
        );
        let om = [0.01, -0.02, 0.005];
        let gamma = law.unsaturated_torque_of(&rolled, &level, &om, 3.0);
        assert!(
            gamma.iter().zip(law.torque_max_n_m).all(|(g, t)| g.abs() < t),
            "{gamma:?}"
        );
        assert_eq!(law.torque_command_of(&rolled, &level, &om, 3.0), gamma);
        // Large errors and rates: each axis at its own bound, with gamma_a's sign.
        let tumbled = rows_of(
            &Euler123 {
                phi: 1.0,
                theta: -0.8,
                psi: 1.5,
            }
            .to_matrix(),
        );
        let om = [3.0, -3.0, 5.0];
        let gamma = law.unsaturated_torque_of(&tumbled, &level, &om, 0.0);
        let t = law.torque_command_of(&tumbled, &level, &om, 0.0);
        for i in 0..3 {
            assert!(gamma[i].abs() > law.torque_max_n_m[i], "axis {i}: {gamma:?}");
            assert_eq!(t[i], law.torque_max_n_m[i].copysign(gamma[i]), "axis {i}");
        }
    }

    #[test]
    fn rotor_gyroscopic_term_of_38_has_the_papers_sign() {
        // gamma_a(s) - gamma_a(0) = J_r (Omega x e3) s, and Omega x e3 = (Omega_y, -Omega_x, 0).
        let omega = Vector3::new(0.3, -0.2, 0.1);
        let d = Euler123 {
            phi: 0.05,
            theta: -0.02,
            psi: 0.1,
        }
        .to_matrix();
        let signed_sum = 37.0;
        let law = law();
        let diff = gamma_a(&law, &d, &d, &omega, signed_sum) - gamma_a(&law, &d, &d, &omega, 0.0);
        let expected = Vector3::new(omega.y, -omega.x, 0.0) * (0.001 * signed_sum);
        assert!((diff - expected).norm() < 1e-15, "{diff} vs {expected}");
    }

    #[test]
    fn attitude_law_terms_of_38_each_have_their_sign() {
        let law = law();
        let level = Matrix3::identity();
        // At the commanded attitude, at rest: no torque.
        assert!(gamma_a(&law, &level, &level, &Vector3::zeros(), 0.0).norm() < 1e-15);
        // Rolled by phi with the command level: -d F_b [e3 x] D e3 cancels the
        // restoring torque (9), -J K3 eps drives phi back.
        let phi = 0.01;
        let rolled = Euler123 {
            phi,
            theta: 0.0,
            psi: 0.0,
        }
        .to_matrix();
        let t = gamma_a(&law, &rolled, &level, &Vector3::zeros(), 0.0);
        let expected_x = 0.85 * 62.6 * phi.sin() - 2.0633 * 20.0 * phi;
        assert!((t.x - expected_x).abs() < 1e-12, "{t}");
        // A body rate: Omega x J Omega - J K4 Omega.
        let omega = Vector3::new(0.0, 0.0, 0.2);
        let t = gamma_a(&law, &level, &level, &omega, 0.0);
        assert!((t.z + 1.9556 * 1.0 * 0.2).abs() < 1e-12, "{t}");
        let omega = Vector3::new(0.1, 0.2, 0.0);
        let t = gamma_a(&law, &level, &level, &omega, 0.0);
        let j = Vector3::new(2.0633, 2.0651, 1.9556);
        let gyro = omega.cross(&j.component_mul(&omega));
        let damping = j.component_mul(&Vector3::new(10.0, 20.0, 1.0)).component_mul(&omega);
        assert!((t - (gyro - damping)).norm() < 1e-12, "{t}");
    }
}
