//! The body-frame generalized mass `M = M_RB + M_a` of (13), (17), (20)-(21)
//! [docs/model.md section 6] and its inverse, which is block-sparse.
//!
//! With the state ordered `nu = (u, v, w, p, q, r)` (body velocity, then body
//! rate), `M_RB = diag(m, m, m, J_1, J_2, J_3)` and the added mass of the
//! spheroid moved down to B couples only
//!
//! - surge `u` with pitch rate `q` (through `M12[0,1] = d m_`),
//! - sway `v` with roll rate `p` (through `M12[1,0] = -d m_`),
//!
//! while heave `w` and yaw rate `r` stand alone. The inverse of a matrix with
//! this pattern has the same pattern, so `M^-1 [f; t]` needs 4 products and 2
//! sums instead of 36 and 30. [`BlockInverse::from_dense`] reads the blocks out
//! of the dense inverse and refuses one whose other entries are not exactly
//! zero, so the fast product is the dense product with its zero terms left out.

use crate::numerics::lanes::{Lanes, Real};
use nalgebra::Matrix6;

/// Index pairs `(row, column)` of the entries the block-sparse inverse keeps,
/// in the order of the state `(u, v, w, p, q, r)`.
pub const NONZERO_PATTERN: [(usize, usize); 10] = [
    (0, 0),
    (0, 4),
    (4, 0),
    (4, 4),
    (1, 1),
    (1, 3),
    (3, 1),
    (3, 3),
    (2, 2),
    (5, 5),
];

/// `M^-1` as two coupled 2x2 blocks and two scalars (SI units: 1/kg, 1/(kg m),
/// 1/(kg m^2)).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BlockInverse<R = f64> {
    /// `[[(u,u), (u,q)], [(q,u), (q,q)]]`: surge velocity and pitch rate.
    pub surge_pitch: [[R; 2]; 2],
    /// `[[(v,v), (v,p)], [(p,v), (p,p)]]`: sway velocity and roll rate.
    pub sway_roll: [[R; 2]; 2],
    /// `(w,w)`: heave.
    pub heave: R,
    /// `(r,r)`: yaw rate.
    pub yaw: R,
}

impl BlockInverse {
    /// The blocks of a dense inverse, or `None` if any entry outside
    /// [`NONZERO_PATTERN`] is not exactly zero.
    pub fn from_dense(inverse: &Matrix6<f64>) -> Option<Self> {
        let outside_is_zero = (0..6)
            .flat_map(|r| (0..6).map(move |c| (r, c)))
            .filter(|rc| !NONZERO_PATTERN.contains(rc))
            .all(|rc| inverse[rc] == 0.0);
        outside_is_zero.then(|| Self {
            surge_pitch: [[inverse[(0, 0)], inverse[(0, 4)]], [inverse[(4, 0)], inverse[(4, 4)]]],
            sway_roll: [[inverse[(1, 1)], inverse[(1, 3)]], [inverse[(3, 1)], inverse[(3, 3)]]],
            heave: inverse[(2, 2)],
            yaw: inverse[(5, 5)],
        })
    }
}

impl<const W: usize> BlockInverse<Lanes<W>> {
    /// One vehicle's inverse per lane.
    pub fn gather(per_lane: &[BlockInverse; W]) -> Self {
        let entry = |get: fn(&BlockInverse) -> f64| Lanes::from_fn(|i| get(&per_lane[i]));
        Self {
            surge_pitch: [
                [entry(|b| b.surge_pitch[0][0]), entry(|b| b.surge_pitch[0][1])],
                [entry(|b| b.surge_pitch[1][0]), entry(|b| b.surge_pitch[1][1])],
            ],
            sway_roll: [
                [entry(|b| b.sway_roll[0][0]), entry(|b| b.sway_roll[0][1])],
                [entry(|b| b.sway_roll[1][0]), entry(|b| b.sway_roll[1][1])],
            ],
            heave: entry(|b| b.heave),
            yaw: entry(|b| b.yaw),
        }
    }
}

impl<R: Real> BlockInverse<R> {
    /// `[a; alpha] = M^-1 [f; t]` for a body-frame force `f` (N) and torque `t`
    /// (N m): the acceleration (m/s^2) and the angular acceleration (rad/s^2).
    /// Each row adds its two terms in column order, as the dense product does.
    #[inline(always)]
    pub fn apply(&self, f: &[R; 3], t: &[R; 3]) -> ([R; 3], [R; 3]) {
        let [[uu, uq], [qu, qq]] = self.surge_pitch;
        let [[vv, vp], [pv, pp]] = self.sway_roll;
        (
            [uu * f[0] + uq * t[1], vv * f[1] + vp * t[0], self.heave * f[2]],
            [pv * f[1] + pp * t[0], qu * f[0] + qq * t[1], self.yaw * t[2]],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Ambient, VehicleParams};
    use crate::physics::Plant;
    use nalgebra::Vector6;

    /// The default vehicle and variations of every parameter that enters M.
    fn vehicles() -> Vec<(VehicleParams, Ambient)> {
        let v = VehicleParams::default;
        vec![
            (v(), Ambient::NOMINAL),
            (
                v(),
                Ambient {
                    temperature_k: 313.15,
                    pressure_pa: 0.7739 * 101_325.0,
                },
            ),
            (
                VehicleParams {
                    cb_above_cm_m: 0.31,
                    semi_axis_a_m: 1.7,
                    semi_axis_b_m: 0.55,
                    ..v()
                },
                Ambient::NOMINAL,
            ),
            (
                VehicleParams {
                    inertia_kg_m2: [3.1, 1.4, 2.7],
                    empty_mass_kg: 12.5,
                    volume_m3: 4.1,
                    ..v()
                },
                Ambient {
                    temperature_k: 273.15,
                    pressure_pa: 101_325.0,
                },
            ),
        ]
    }

    #[test]
    fn the_inverse_is_exactly_zero_outside_the_two_blocks_and_two_scalars() {
        for (params, ambient) in vehicles() {
            let plant = Plant::new(params.clone(), ambient).unwrap();
            let m = *plant.generalized_mass();
            let inverse = m.cholesky().unwrap().inverse();
            for r in 0..6 {
                for c in 0..6 {
                    let kept = NONZERO_PATTERN.contains(&(r, c));
                    // The pattern is exactly that of M and of its inverse.
                    assert_eq!(m[(r, c)] != 0.0, kept, "M[{r},{c}] = {} for {params:?}", m[(r, c)]);
                    assert_eq!(inverse[(r, c)] != 0.0, kept, "M^-1[{r},{c}] = {}", inverse[(r, c)]);
                }
            }
            assert!(BlockInverse::from_dense(&inverse).is_some());
        }
    }

    #[test]
    fn the_block_product_equals_the_dense_product_bit_for_bit() {
        for (params, ambient) in vehicles() {
            let plant = Plant::new(params, ambient).unwrap();
            let inverse = plant.generalized_mass().cholesky().unwrap().inverse();
            let blocks = BlockInverse::from_dense(&inverse).unwrap();
            for rhs in [
                Vector6::new(1.0, -2.0, 3.0, 0.4, -0.5, 0.6),
                Vector6::new(-7.1, 0.03, 38.2, -1e-3, 2.5, -0.07),
            ] {
                let dense = inverse * rhs;
                let (a, alpha) = blocks.apply(&[rhs[0], rhs[1], rhs[2]], &[rhs[3], rhs[4], rhs[5]]);
                assert_eq!(
                    [a[0], a[1], a[2], alpha[0], alpha[1], alpha[2]],
                    <[f64; 6]>::from(dense)
                );
            }
            // And it inverts M: M (M^-1 e_j) = e_j for every unit vector.
            let m = plant.generalized_mass();
            for j in 0..6 {
                let e = Vector6::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
                let (a, alpha) = blocks.apply(&[e[0], e[1], e[2]], &[e[3], e[4], e[5]]);
                let back = m * Vector6::new(a[0], a[1], a[2], alpha[0], alpha[1], alpha[2]);
                assert!((back - e).norm() < 1e-14, "{back}");
            }
        }
    }

    #[test]
    fn a_dense_inverse_is_refused() {
        let mut inverse = Matrix6::<f64>::identity();
        assert!(BlockInverse::from_dense(&inverse).is_some());
        inverse[(0, 3)] = 1e-300;
        assert!(BlockInverse::from_dense(&inverse).is_none());
    }
}
