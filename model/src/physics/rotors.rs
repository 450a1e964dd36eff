//! Rotor dynamics (4) and the thrust/torque map (2)-(3), (5)-(6)
//! [docs/model.md section 3].

use crate::numerics::lanes::{Real, array};
use nalgebra::{Matrix4x6, Vector6};

/// Number of rotors.
pub const ROTOR_COUNT: usize = 6;

/// Spin signs `(-1)^i`, i = 1..6: rotor 1 spins about `-z_B`, its reaction
/// torque on the airframe is `+k w^2` about `z_B` (row 4 of (6)).
pub const SPIN_SIGN: [f64; ROTOR_COUNT] = [-1.0, 1.0, -1.0, 1.0, -1.0, 1.0];

/// Rotor x positions in `S_B` in units of the arm length (rows 2-3 of (6)).
const X_OVER_L: [f64; ROTOR_COUNT] = [
    0.866_025_403_784_438_6,
    0.866_025_403_784_438_6,
    0.0,
    -0.866_025_403_784_438_6,
    -0.866_025_403_784_438_6,
    0.0,
];
/// Rotor y positions in `S_B` in units of the arm length (rows 2-3 of (6)).
const Y_OVER_L: [f64; ROTOR_COUNT] = [0.5, -0.5, -1.0, -0.5, 0.5, 1.0];

/// Effort matrix `F` of (6): `[F_c; T_c_B] = F f`, with `f` the rotor thrusts
/// (N), `l` the arm length (m) and `k = k_tau / k_f` (m).
pub fn effort_matrix(arm_length_m: f64, k_m: f64) -> Matrix4x6<f64> {
    Matrix4x6::from_fn(|row, i| match row {
        0 => 1.0,
        1 => arm_length_m * Y_OVER_L[i],
        2 => -arm_length_m * X_OVER_L[i],
        _ => -k_m * SPIN_SIGN[i],
    })
}

/// The effort map (6) for the hexagon of rotors, per `(rad/s)^2` of rotor
/// speed: with `u_i = w_i^2`,
///
/// ```text
/// F_c = k_f (u1 + u2 + u3 + u4 + u5 + u6)
/// T_x = (k_f l/2) ((u1 + u5) - (u2 + u4)) + (k_f l) (u6 - u3)
/// T_y = (k_f l sqrt(3)/2) ((u4 + u5) - (u1 + u2))
/// T_z = (k_f k) ((u1 + u3 + u5) - (u2 + u4 + u6))
/// ```
///
/// 22 operations instead of the 6 products `k_f w^2` and the 24 products and
/// 20 sums of `F f`. [`HexagonEfforts::new`] reads the four lever arms out of
/// `F` and refuses a matrix that does not have this pattern.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HexagonEfforts<R = f64> {
    /// `k_f`, N s^2.
    pub thrust: R,
    /// `k_f l / 2`, N m s^2.
    pub half_arm: R,
    /// `k_f l`, N m s^2.
    pub arm: R,
    /// `k_f l sqrt(3) / 2`, N m s^2.
    pub pitch_arm: R,
    /// `k_f k = k_tau`, N m s^2.
    pub yaw: R,
}

impl HexagonEfforts {
    /// From the effort matrix `F` of (6) and `k_f`; `None` if `F` is not the
    /// hexagon's pattern `[1..]; [h, -h, -a, -h, h, a]; [-p, -p, 0, p, p, 0];
    /// [k, -k, k, -k, k, -k]`.
    pub fn new(effort: &Matrix4x6<f64>, k_f: f64) -> Option<Self> {
        let (h, a, p, k) = (effort[(1, 0)], effort[(1, 5)], effort[(2, 3)], effort[(3, 0)]);
        let pattern = Matrix4x6::from_row_slice(&[
            1.0, 1.0, 1.0, 1.0, 1.0, 1.0, //
            h, -h, -a, -h, h, a, //
            -p, -p, 0.0, p, p, 0.0, //
            k, -k, k, -k, k, -k,
        ]);
        (pattern == *effort).then_some(Self {
            thrust: k_f,
            half_arm: k_f * h,
            arm: k_f * a,
            pitch_arm: k_f * p,
            yaw: k_f * k,
        })
    }

    /// The same efforts in every lane.
    pub fn splat<R: Real>(&self) -> HexagonEfforts<R> {
        HexagonEfforts {
            thrust: R::splat(self.thrust),
            half_arm: R::splat(self.half_arm),
            arm: R::splat(self.arm),
            pitch_arm: R::splat(self.pitch_arm),
            yaw: R::splat(self.yaw),
        }
    }
}

impl<R: Real> HexagonEfforts<R> {
    /// `[F_c, T_x, T_y, T_z]` (N, N m) at rotor speeds `w` (rad/s).
    #[inline(always)]
    pub fn efforts(&self, w: &[R; ROTOR_COUNT]) -> [R; 4] {
        let u: [R; ROTOR_COUNT] = array(|i| w[i] * w[i]);
        let front = u[0] + u[1];
        let rear = u[3] + u[4];
        let odd = u[0] + u[2] + u[4];
        let even = u[1] + u[3] + u[5];
        [
            self.thrust * (odd + even),
            self.half_arm * ((u[0] + u[4]) - (u[1] + u[3])) + self.arm * (u[5] - u[2]),
            self.pitch_arm * (rear - front),
            self.yaw * (odd - even),
        ]
    }
}

/// Signed sum `sum_i (-1)^i x_i` that enters the rotor angular momentum
/// `h_r = J_r sum_i (-1)^i w_i e3` and its rate (17):
/// `-x_1 + x_2 - x_3 + x_4 - x_5 + x_6`, left to right (one vehicle or one per lane).
#[inline(always)]
pub fn signed_sum_of<R: Real>(x: &[R; ROTOR_COUNT]) -> R {
    -x[0] + x[1] - x[2] + x[3] - x[4] + x[5]
}

/// Rotor thrusts `f_i = k_f w_i^2` (2), N.
pub fn thrusts_n(speed_rad_s: &Vector6<f64>, k_f: f64) -> Vector6<f64> {
    speed_rad_s.map(|w| k_f * w * w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn effort_matrix_is_equation_6() {
        let l = 1.0;
        let k = 3.0811e-7 / 1.2838e-5;
        let f = effort_matrix(l, k);
        let s3 = 3f64.sqrt() / 2.0;
        let expected = Matrix4x6::from_row_slice(&[
            1.0,
            1.0,
            1.0,
            1.0,
            1.0,
            1.0, //
            l / 2.0,
            -l / 2.0,
            -l,
            -l / 2.0,
            l / 2.0,
            l, //
            -l * s3,
            -l * s3,
            0.0,
            l * s3,
            l * s3,
            0.0, //
            k,
            -k,
            k,
            -k,
            k,
            -k,
        ]);
        assert!((f - expected).norm() < 1e-15);
    }

    #[test]
    fn signed_sum_follows_the_spin_signs() {
        let x = Vector6::new(1.0, 10.0, 100.0, 1000.0, 10_000.0, 100_000.0);
        assert_eq!(
            signed_sum_of(&x.data.0[0]),
            -1.0 + 10.0 - 100.0 + 1000.0 - 10_000.0 + 100_000.0
        );
        let by_sign: f64 = x.iter().zip(SPIN_SIGN).map(|(xi, s)| s * xi).sum();
        assert_eq!(signed_sum_of(&x.data.0[0]), by_sign);
    }

    #[test]
    fn the_hexagon_form_is_the_effort_matrix_product() {
        let (l, kf, kt) = (1.0, 1.2838e-5, 3.0811e-7);
        for arm in [l, 0.37, 2.5] {
            let f = effort_matrix(arm, kt / kf);
            let hex = HexagonEfforts::new(&f, kf).unwrap();
            for w in [
                Vector6::new(650.0, 720.0, 700.0, 690.0, 710.0, 705.0),
                Vector6::new(0.0, 906.66, 12.0, 400.0, 800.0, 1.0),
                Vector6::repeat(704.0),
            ] {
                let by_matrix = f * thrusts_n(&w, kf);
                let by_hexagon = hex.efforts(&w.data.0[0]);
                for r in 0..4 {
                    let scale = by_matrix.iter().map(|x| x.abs()).fold(0.0, f64::max);
                    assert!(
                        (by_hexagon[r] - by_matrix[r]).abs() <= 1e-15 * scale,
                        "row {r}: {by_hexagon:?} vs {by_matrix}"
                    );
                }
            }
        }
        // Another geometry is refused rather than computed wrongly.
        let mut skewed = effort_matrix(l, kt / kf);
        skewed[(2, 2)] = 1e-3;
        assert!(HexagonEfforts::new(&skewed, kf).is_none());
        let mut skewed = effort_matrix(l, kt / kf);
        skewed[(1, 4)] *= 1.0 + 1e-15;
        assert!(HexagonEfforts::new(&skewed, kf).is_none());
    }

    #[test]
    fn equal_speeds_give_no_yaw_torque_and_no_net_momentum() {
        let w = Vector6::repeat(704.0);
        assert_eq!(signed_sum_of(&w.data.0[0]), 0.0);
        let efforts = effort_matrix(1.0, 0.024) * thrusts_n(&w, 1.2838e-5);
        assert!(efforts.fixed_rows::<3>(1).norm() < 1e-12);
    }
}
