//! Frames and attitude representations (docs/model.md section 1).
//!
//! `D = D^{B/G}` maps ground-frame components to body-frame components,
//! `a_B = D a_G`. Euler angles are the 1-2-3 sequence (phi, theta, psi) with
//! `D = R3(psi) R2(theta) R1(phi)`, passive elementary rotations, which gives
//! the paper's matrix (42). The plant integrates a unit quaternion `q` whose
//! rotation matrix is `D^T` (body to ground), so `D = R(q)^T`.

use crate::numerics::lanes::Real;
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

/// Unit vector `e3` (along `z_G` or `z_B`, up).
pub fn e3() -> Vector3<f64> {
    Vector3::z()
}

/// Skew matrix `[a x]` of (1): `[a x] b = a x b`.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    a.cross_matrix()
}

/// 1-2-3 Euler angles (phi, theta, psi) in rad.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Euler123 {
    /// Roll `phi`, rad.
    pub phi: f64,
    /// Pitch `theta`, rad.
    pub theta: f64,
    /// Yaw (heading) `psi`, rad.
    pub psi: f64,
}

impl Euler123 {
    /// The angles as `[phi, theta, psi]`, rad.
    pub fn to_array(self) -> [f64; 3] {
        [self.phi, self.theta, self.psi]
    }

    /// Attitude matrix `D = R3(psi) R2(theta) R1(phi)`, matrix (42).
    pub fn to_matrix(self) -> Matrix3<f64> {
        let (s1, c1) = self.phi.sin_cos();
        let (s2, c2) = self.theta.sin_cos();
        let (s3, c3) = self.psi.sin_cos();
        Matrix3::new(
            c2 * c3,
            c1 * s3 + s1 * s2 * c3,
            s1 * s3 - c1 * s2 * c3,
            -c2 * s3,
            c1 * c3 - s1 * s2 * s3,
            s1 * c3 + c1 * s2 * s3,
            s2,
            -s1 * c2,
            c1 * c2,
        )
    }

    /// Euler angles of an attitude matrix (docs/model.md section 1):
    /// `theta = asin(D31)`, `phi = atan2(-D32, D33)`, `psi = atan2(-D21, D11)`.
    /// `D31` is clamped to `[-1, 1]` against rounding.
    pub fn from_matrix(d: &Matrix3<f64>) -> Self {
        Self {
            phi: (-d[(2, 1)]).atan2(d[(2, 2)]),
            theta: d[(2, 0)].clamp(-1.0, 1.0).asin(),
            psi: (-d[(1, 0)]).atan2(d[(0, 0)]),
        }
    }
}

/// Attitude matrix `D^{B/G}` of the body-to-ground quaternion `q`, which need
/// not be exactly unit (see [`attitude_rows`]).
pub fn attitude_matrix_from_quaternion(q: &Quaternion<f64>) -> Matrix3<f64> {
    let [r1, r2, r3] = attitude_rows(&[q.i, q.j, q.k, q.w]);
    Matrix3::new(r1[0], r1[1], r1[2], r2[0], r2[1], r2[2], r3[0], r3[1], r3[2])
}

/// The rows of `D^{B/G}` for the body-to-ground quaternion
/// `q = (q_x, q_y, q_z, q_w)` of any non-zero length. `D` is the transpose of
/// the rotation matrix of `q / |q|`; each entry of that matrix is quadratic
/// in `q`, so with `s = 2 / |q|^2` it is formed from `q` itself, without the
/// square root and the four divisions of a normalisation:
///
/// ```text
/// D = [[1 - s(y^2 + z^2),  s(xy + zw),         s(xz - yw)       ],
///      [s(xy - zw),        1 - s(x^2 + z^2),   s(yz + xw)       ],
///      [s(xz + yw),        s(yz - xw),         1 - s(x^2 + y^2) ]]
/// ```
///
/// Generic over the number type ([`Real`]): one vehicle or one per lane.
#[inline(always)]
pub fn attitude_rows<R: Real>(q: &[R; 4]) -> [[R; 3]; 3] {
    let [x, y, z, w] = *q;
    let one = R::splat(1.0);
    let s = R::splat(2.0) / (x * x + y * y + z * z + w * w);
    let (xs, ys, zs) = (x * s, y * s, z * s);
    let (xx, yy, zz) = (x * xs, y * ys, z * zs);
    let (xy, xz, yz) = (x * ys, x * zs, y * zs);
    let (wx, wy, wz) = (w * xs, w * ys, w * zs);
    [
        [one - (yy + zz), xy + wz, xz - wy],
        [xy - wz, one - (xx + zz), yz + wx],
        [xz + wy, yz - wx, one - (xx + yy)],
    ]
}

/// Body-to-ground unit quaternion of an attitude matrix `D^{B/G}`.
pub fn quaternion_from_attitude_matrix(d: &Matrix3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(d.transpose()))
}

/// Quaternion kinematics: `dq/dt = 1/2 q (0, Omega)` for the body-to-ground
/// quaternion and the body rate `Omega` (rad/s) in `S_B`; equivalent to
/// `dD/dt = -[Omega x] D` of (10). On components `q = (q_x, q_y, q_z, q_w)`,
/// returning `dq/dt` in the same order: the Hamilton product `q (Omega / 2, 0)`
/// written out.
#[inline(always)]
pub fn quaternion_rate_components<R: Real>(q: &[R; 4], body_rate: &[R; 3]) -> [R; 4] {
    // Halving the rate first is exact (a power of two), one product instead of four.
    let [x, y, z, w] = *q;
    let half = R::splat(0.5);
    let [p, r, t] = [half * body_rate[0], half * body_rate[1], half * body_rate[2]];
    [
        w * p + y * t - z * r,
        w * r - x * t + z * p,
        w * t + x * r - y * p,
        -(x * p) - y * r - z * t,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn elementary(axis: usize, angle: f64) -> Matrix3<f64> {
        let (s, c) = angle.sin_cos();
        match axis {
            1 => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c),
            2 => Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c),
            _ => Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0),
        }
    }

    #[test]
    fn matrix_42_is_the_product_of_passive_elementary_rotations() {
        let e = Euler123 {
            phi: 0.3,
            theta: -0.7,
            psi: 2.1,
        };
        let product = elementary(3, e.psi) * elementary(2, e.theta) * elementary(1, e.phi);
        assert!((e.to_matrix() - product).norm() < 1e-15);
    }

    #[test]
    fn euler_matrix_quaternion_round_trips() {
        for &(phi, theta, psi) in &[(0.0, 0.0, 0.0), (0.2, -0.1, 0.3), (-1.2, 1.1, -3.0), (3.0, -1.5, 1.0)] {
            let e = Euler123 { phi, theta, psi };
            let d = e.to_matrix();
            assert!((d * d.transpose() - Matrix3::identity()).norm() < 1e-14);
            assert!((d.determinant() - 1.0).abs() < 1e-14);
            let back = Euler123::from_matrix(&d);
            assert!((back.phi - phi).abs() < 1e-12, "{back:?}");
            assert!((back.theta - theta).abs() < 1e-12, "{back:?}");
            assert!((back.psi - psi).abs() < 1e-12, "{back:?}");
            let q = quaternion_from_attitude_matrix(&d);
            assert!((attitude_matrix_from_quaternion(q.quaternion()) - d).norm() < 1e-14);
        }
    }

    /// [`quaternion_rate_components`] of a nalgebra quaternion.
    fn rate(q: &Quaternion<f64>, body_rate: &Vector3<f64>) -> Quaternion<f64> {
        let [x, y, z, w] = quaternion_rate_components(&[q.i, q.j, q.k, q.w], &[body_rate.x, body_rate.y, body_rate.z]);
        Quaternion::new(w, x, y, z)
    }

    #[test]
    fn quaternion_rate_matches_attitude_kinematics() {
        // dD/dt = -[Omega x] D, checked by a central difference of D(q(t)).
        let d0 = Euler123 {
            phi: 0.4,
            theta: 0.2,
            psi: -0.9,
        }
        .to_matrix();
        let q = *quaternion_from_attitude_matrix(&d0).quaternion();
        let omega = Vector3::new(0.3, -0.5, 0.8);
        let qdot = rate(&q, &omega);
        let h = 1e-6;
        let dp = attitude_matrix_from_quaternion(&(q + qdot * h));
        let dm = attitude_matrix_from_quaternion(&(q - qdot * h));
        let ddot = (dp - dm) / (2.0 * h);
        assert!((ddot + skew(&omega) * d0).norm() < 1e-8);
        // The flow keeps |q| = 1: q . dq/dt = 0.
        assert!(q.coords.dot(&qdot.coords).abs() < 1e-15);
    }

    #[test]
    fn attitude_from_a_quaternion_of_any_length_needs_no_normalisation() {
        // D(c q) = D(q) for every c > 0 with s = 2/|q|^2, and it is the
        // transpose of nalgebra's rotation of the normalised quaternion.
        let d0 = Euler123 {
            phi: 0.7,
            theta: -0.4,
            psi: 2.5,
        }
        .to_matrix();
        let unit = *quaternion_from_attitude_matrix(&d0).quaternion();
        for scale in [1.0, 1.0 + 3e-13, 0.999_999, 3.7, 0.2] {
            let q = unit * scale;
            let d = attitude_matrix_from_quaternion(&q);
            let reference = UnitQuaternion::from_quaternion(q)
                .to_rotation_matrix()
                .into_inner()
                .transpose();
            assert!((d - reference).norm() < 2e-15, "scale {scale}: {}", d - reference);
            assert!((d - d0).norm() < 2e-15, "scale {scale}");
            assert!((d * d.transpose() - Matrix3::identity()).norm() < 2e-15);
        }
    }

    #[test]
    fn quaternion_rate_components_are_the_hamilton_product_bit_for_bit() {
        let q = Quaternion::new(0.8, -0.3, 0.4, 0.33);
        let omega = Vector3::new(0.25, -1.5, 0.7);
        let product = q * Quaternion::from_imag(omega) * 0.5;
        assert_eq!(rate(&q, &omega), product);
    }

    #[test]
    fn skew_is_the_cross_product() {
        let a = Vector3::new(1.0, -2.0, 3.0);
        let b = Vector3::new(0.5, 4.0, -1.0);
        assert!((skew(&a) * b - a.cross(&b)).norm() < 1e-15);
        assert_eq!(skew(&a), -skew(&a).transpose());
    }
}
