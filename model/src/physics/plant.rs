//! The plant's state derivative: rigid-body translation (13) and rotation (17)
//! with rotor dynamics (4), rotor efforts (5)-(6), aerostatics (7), (9) and the
//! added-mass efforts (20)-(21) [docs/model.md sections 3-6].
//!
//! # The generalized-mass solve
//! docs/model.md section 6 writes the implicit equations as a 6x6 system in
//! `(dv_G/dt, dOmega/dt)` whose matrix contains `D`. Multiplying the
//! translational row by `D` turns it into the same system in the body-frame
//! acceleration `a_B = D dv_G/dt`:
//!
//! ```text
//! [ m I + M11   M12     ] [ a_B       ]   [ D (everything else in (13)) ]
//! [ M21         J + M22 ] [ dOmega/dt ] = [ everything else in (17)     ]
//! ```
//!
//! whose matrix `M_RB + M_a` is constant for given parameters and ambient, so
//! its inverse is computed once in [`Plant::new`] rather than per evaluation,
//! and kept as the two 2x2 blocks and two scalars it consists of
//! ([`super::generalized_mass`]). The test `implicit_equations_13_17_20_21_hold`
//! checks the result against the original ground-frame equations.
//!
//! # The hot path
//! [`derivative_with`] is written once, over the number type
//! [`crate::numerics::lanes::Real`]: `f64` for one vehicle
//! ([`Plant::derivative_of`]) and [`crate::numerics::lanes::Lanes`] for
//! one vehicle per SIMD lane ([`crate::sim::Ensemble`]). It is plain
//! arithmetic on arrays, every sum in a fixed left-to-right order, without any
//! transcendental function or square root and with one division
//! (`2/|q|^2`), so both instantiations give the same bits. What is constant
//! over a step is prepared once per [`Plant::advance`] ([`HeldInput`]), not
//! once per evaluation.

use super::added_mass::AddedMass;
use super::atmosphere::Densities;
use super::balance::StaticBalance;
use super::coefficients::DerivativeCoefficients;
use super::generalized_mass::BlockInverse;
use super::rotors::{HexagonEfforts, effort_matrix, signed_sum_of};
use crate::frames::{
    Euler123, attitude_matrix_from_quaternion, attitude_rows, quaternion_from_attitude_matrix,
    quaternion_rate_components,
};
use crate::numerics::isa::{InstructionSet, Kernel, Supported};
use crate::numerics::lanes::{Real, array};
use crate::numerics::rk4::{FnField, VectorField};
use crate::params::{Ambient, ParamError, VehicleParams};
use nalgebra::{Matrix3, Matrix4x6, Matrix6, Quaternion, SVector, UnitQuaternion, Vector3, Vector6};

/// Number of continuous states: r (3), v_G (3), q (4), Omega (3), w (6).
pub const STATE_DIM: usize = 19;

/// Offsets of the state blocks in [`PlantState::vector`].
mod layout {
    pub const POSITION: usize = 0;
    pub const VELOCITY: usize = 3;
    pub const ATTITUDE: usize = 6;
    pub const BODY_RATE: usize = 10;
    pub const ROTOR_SPEED: usize = 13;
}

/// Plant state (or its time derivative, same layout):
///
/// | index | quantity | unit |
/// |---|---|---|
/// | 0..3 | position `r_G` of B | m |
/// | 3..6 | velocity `v_G` | m/s |
/// | 6..10 | body-to-ground unit quaternion `(q_x, q_y, q_z, q_w)`, `D = R(q)^T` | - |
/// | 10..13 | body rate `Omega` in `S_B` | rad/s |
/// | 13..19 | rotor speeds `w_1..w_6` | rad/s |
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlantState {
    /// The state as one vector, laid out as in the table above.
    pub vector: SVector<f64, STATE_DIM>,
}

impl PlantState {
    /// At rest at `position_m`, level, with heading `psi` (rad), every rotor
    /// at `rotor_speed_rad_s`.
    pub fn at_rest(position_m: Vector3<f64>, heading_rad: f64, rotor_speed_rad_s: f64) -> Self {
        let attitude = Euler123 {
            phi: 0.0,
            theta: 0.0,
            psi: heading_rad,
        }
        .to_matrix();
        let mut s = Self {
            vector: SVector::zeros(),
        };
        s.vector.fixed_rows_mut::<3>(layout::POSITION).copy_from(&position_m);
        s.set_attitude(&quaternion_from_attitude_matrix(&attitude));
        s.vector
            .fixed_rows_mut::<6>(layout::ROTOR_SPEED)
            .fill(rotor_speed_rad_s);
        s
    }

    /// Position `r_G`, m.
    pub fn position(&self) -> Vector3<f64> {
        self.vector.fixed_rows::<3>(layout::POSITION).into_owned()
    }
    /// Velocity `v_G`, m/s.
    pub fn velocity(&self) -> Vector3<f64> {
        self.vector.fixed_rows::<3>(layout::VELOCITY).into_owned()
    }
    /// Body-to-ground attitude quaternion (components as stored, not renormalised).
    pub fn quaternion(&self) -> Quaternion<f64> {
        Quaternion::from(self.vector.fixed_rows::<4>(layout::ATTITUDE).into_owned())
    }
    /// Attitude matrix `D = D^{B/G}`.
    pub fn attitude_matrix(&self) -> Matrix3<f64> {
        attitude_matrix_from_quaternion(&self.quaternion())
    }
    /// 1-2-3 Euler angles of `D`.
    pub fn euler(&self) -> Euler123 {
        Euler123::from_matrix(&self.attitude_matrix())
    }
    /// Body rate `Omega = Omega_B^{B/G}`, rad/s.
    pub fn body_rate(&self) -> Vector3<f64> {
        self.vector.fixed_rows::<3>(layout::BODY_RATE).into_owned()
    }
    /// Rotor speeds `w_1..w_6`, rad/s.
    pub fn rotor_speeds(&self) -> Vector6<f64> {
        self.vector.fixed_rows::<6>(layout::ROTOR_SPEED).into_owned()
    }
    /// Sets the attitude quaternion.
    pub fn set_attitude(&mut self, q: &UnitQuaternion<f64>) {
        self.vector.fixed_rows_mut::<4>(layout::ATTITUDE).copy_from(&q.coords);
    }
    /// Scales the quaternion back to unit length (after an integration step).
    pub fn normalize_attitude(&mut self) {
        normalize_quaternion(&mut self.vector.data.0[0]);
    }
    /// True if every component is finite: `0 x` is 0 for a finite `x` and NaN
    /// for an infinite or NaN one, so the sum of the products is 0 exactly
    /// when all are finite (one branch instead of nineteen).
    pub fn is_finite(&self) -> bool {
        self.vector.iter().map(|x| 0.0 * x).sum::<f64>() == 0.0
    }
}

/// Plant inputs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlantInput {
    /// Rotor speed commands `wbar_1..wbar_6`, rad/s (clamped to `[0, wbar_max]`).
    pub rotor_speed_cmd_rad_s: Vector6<f64>,
    /// External disturbance force `F_d` in `S_G`, N.
    pub disturbance_force_g_n: Vector3<f64>,
    /// External disturbance torque `T_d` in `S_B`, N m.
    pub disturbance_torque_b_n_m: Vector3<f64>,
}

impl PlantInput {
    /// Every rotor commanded to `rad_s`, no disturbance.
    pub fn uniform(rad_s: f64) -> Self {
        Self {
            rotor_speed_cmd_rad_s: Vector6::repeat(rad_s),
            disturbance_force_g_n: Vector3::zeros(),
            disturbance_torque_b_n_m: Vector3::zeros(),
        }
    }
}

/// A [`PlantInput`] as the derivative uses it over a step in which it is
/// held, with what is constant over the step added up once: the rotor speed
/// each rotor settles to, `k_omega sigma(wbar)` of (4) (rad/s), the ground-frame
/// force that does not depend on the state, and the disturbance torque.
/// One vehicle (`R = f64`) or one per lane ([`Real`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldInput<R = f64> {
    /// `k_omega wbar_i` with `wbar_i` clamped to `[0, wbar_max]`, rad/s.
    pub rotor_target_rad_s: [R; 6],
    /// `F_d + (F_b - m g) e3` in `S_G`, N: disturbance, lift and weight.
    pub external_force_g_n: [R; 3],
    /// `T_d` in `S_B`, N m.
    pub disturbance_torque_b_n_m: [R; 3],
}

impl<R: Real> HeldInput<R> {
    /// The input as it is held over a step: the clamp of (4) applied once to
    /// the rotor speed commands `cmd` (rad/s), the lift and weight added to
    /// the disturbance force `force_g_n` (N, `S_G`); `torque_b_n_m` is `T_d`.
    #[inline(always)]
    pub fn new(k: &DerivativeCoefficients<R>, cmd: &[R; 6], force_g_n: &[R; 3], torque_b_n_m: &[R; 3]) -> Self {
        let zero = R::splat(0.0);
        Self {
            rotor_target_rad_s: array(|i| k.k_omega * cmd[i].clamp_to(zero, k.omega_max_rad_s)),
            external_force_g_n: [force_g_n[0], force_g_n[1], force_g_n[2] + k.net_lift_n],
            disturbance_torque_b_n_m: *torque_b_n_m,
        }
    }
}

/// The plant at given parameters and ambient, with everything that depends only
/// on them precomputed (densities, masses, lift, added mass, the inverse
/// generalized mass, the effort matrix: [`DerivativeCoefficients`]).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Plant {
    params: VehicleParams,
    ambient: Ambient,
    balance: StaticBalance,
    inertia: Matrix3<f64>,
    added_mass: AddedMass,
    effort: Matrix4x6<f64>,
    generalized_mass: Matrix6<f64>,
    coefficients: DerivativeCoefficients,
}

impl Plant {
    /// Validates the parameters and the ambient and precomputes the model.
    pub fn new(params: VehicleParams, ambient: Ambient) -> Result<Self, ParamError> {
        let balance = StaticBalance::of(&params, &ambient)?;
        let inertia = Matrix3::from_diagonal(&Vector3::from(params.inertia_kg_m2));
        let effort = effort_matrix(params.arm_length_m, params.k_tau / params.k_f);
        let added_mass = AddedMass::new(1.0, 0.5, 0.0, 0.0);
        let efforts = HexagonEfforts::new(&effort, params.k_f).ok_or_else(|| {
            ParamError::new(
                "vehicle.arm_length_m",
                params.arm_length_m,
                "gives no hexagon effort matrix (6)",
            )
        })?;
        let identity = BlockInverse {
            surge_pitch: [[1.0, 0.0], [0.0, 1.0]],
            sway_roll: [[1.0, 0.0], [0.0, 1.0]],
            heave: 1.0,
            yaw: 1.0,
        };
        let coefficients = DerivativeCoefficients::new(&params, &balance, efforts, &added_mass, identity);
        let mut plant = Self {
            params,
            ambient,
            balance,
            inertia,
            added_mass,
            effort,
            generalized_mass: Matrix6::identity(),
            coefficients,
        };
        plant.set_ambient(ambient)?;
        Ok(plant)
    }

    /// Changes T and p; densities, helium mass, lift and added mass follow (56).
    /// On error the plant is unchanged.
    pub fn set_ambient(&mut self, ambient: Ambient) -> Result<(), ParamError> {
        let balance = StaticBalance::of(&self.params, &ambient)?;
        let p = &self.params;
        let added_mass = AddedMass::new(
            p.semi_axis_a_m,
            p.semi_axis_b_m,
            p.cb_above_cm_m,
            balance.densities.air_kg_m3,
        );
        let mut rigid = Matrix6::zeros();
        rigid
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * balance.mass_kg));
        rigid.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        let generalized_mass = rigid + added_mass.matrix();
        // M_RB + M_a is symmetric positive definite for valid parameters, and
        // its inverse has the block pattern of `generalized_mass`.
        let inverse = generalized_mass
            .cholesky()
            .map(|c| c.inverse())
            .filter(|inverse| inverse.iter().all(|x| x.is_finite()))
            .ok_or_else(|| {
                ParamError::new(
                    "ambient.pressure_pa",
                    ambient.pressure_pa,
                    "gives a generalized mass matrix that is not positive definite",
                )
            })?;
        let inverse = BlockInverse::from_dense(&inverse).ok_or_else(|| {
            ParamError::new(
                "ambient.pressure_pa",
                ambient.pressure_pa,
                "gives a generalized mass whose inverse couples more than (surge, pitch) and (sway, roll)",
            )
        })?;
        self.coefficients =
            DerivativeCoefficients::new(&self.params, &balance, self.coefficients.efforts, &added_mass, inverse);
        self.ambient = ambient;
        self.balance = balance;
        self.added_mass = added_mass;
        self.generalized_mass = generalized_mass;
        Ok(())
    }

    /// The vehicle parameters.
    pub fn params(&self) -> &VehicleParams {
        &self.params
    }
    /// The ambient conditions.
    pub fn ambient(&self) -> Ambient {
        self.ambient
    }
    /// Air and helium densities (56), kg/m^3.
    pub fn densities(&self) -> Densities {
        self.balance.densities
    }
    /// Translating mass `m = m_t + rho_helium V`, kg.
    pub fn mass_kg(&self) -> f64 {
        self.balance.mass_kg
    }
    /// Aerostatic lift `F_b` (7), N.
    pub fn lift_n(&self) -> f64 {
        self.balance.lift_n
    }
    /// Densities, mass, lift and hover speed at the current ambient.
    pub fn balance(&self) -> &StaticBalance {
        &self.balance
    }
    /// Added mass about B in `S_B` (29)-(30).
    pub fn added_mass(&self) -> &AddedMass {
        &self.added_mass
    }
    /// Effort matrix `F` of (6).
    pub fn effort_matrix(&self) -> &Matrix4x6<f64> {
        &self.effort
    }
    /// Body-frame generalized mass `M_RB + M_a` (kg, kg m, kg m^2).
    pub fn generalized_mass(&self) -> &Matrix6<f64> {
        &self.generalized_mass
    }
    /// The constants of the derivative, inverse generalized mass included.
    pub fn coefficients(&self) -> &DerivativeCoefficients {
        &self.coefficients
    }

    /// Rotor speed (rad/s) at which six equal rotors balance `m g - F_b`.
    pub fn hover_rotor_speed_rad_s(&self) -> f64 {
        self.balance.hover_rotor_speed_rad_s
    }

    /// Kinetic energy `1/2 nu^T (M_RB + M_a) nu` with `nu = [v_B; Omega]`, J.
    pub fn kinetic_energy_j(&self, state: &PlantState) -> f64 {
        let nu = self.body_velocity(state);
        0.5 * nu.dot(&(self.generalized_mass * nu))
    }

    /// `nu = [v_B; Omega]` with `v_B = D v_G`.
    fn body_velocity(&self, state: &PlantState) -> Vector6<f64> {
        let v_b = state.attitude_matrix() * state.velocity();
        let omega = state.body_rate();
        Vector6::new(v_b.x, v_b.y, v_b.z, omega.x, omega.y, omega.z)
    }

    /// State derivative `dx/dt = f(params, ambient, x, u)` of (4), (10), (13),
    /// (17) with (20)-(21) solved as the generalized-mass system above.
    pub fn derivative(&self, state: &PlantState, input: &PlantInput) -> PlantState {
        let held = self.hold(input);
        PlantState {
            vector: SVector::from(self.derivative_of(&state.vector.data.0[0], &held)),
        }
    }

    /// The input as it is held over a step: the clamp of (4) applied once.
    #[inline(always)]
    pub fn hold(&self, input: &PlantInput) -> HeldInput {
        HeldInput::new(
            &self.coefficients,
            &input.rotor_speed_cmd_rad_s.data.0[0],
            &input.disturbance_force_g_n.into(),
            &input.disturbance_torque_b_n_m.into(),
        )
    }

    /// [`Plant::derivative`] on the state as an array (layout of [`PlantState`]):
    /// [`derivative_with`] of this plant's coefficients. Kept out of line: one
    /// call per RK4 stage is what the scalar loop runs fastest (callgrind).
    #[inline(never)]
    pub fn derivative_of(&self, x: &[f64; STATE_DIM], u: &HeldInput) -> [f64; STATE_DIM] {
        derivative_with(&self.coefficients, x, u)
    }

    /// Advances `state` by `dt_s` under constant `input` with classic RK4 in
    /// `n = ceil(dt / h_max)` equal substeps, renormalising the quaternion
    /// after each. `dt_s` may be any positive length.
    ///
    /// An entry of the instruction-set dispatch ([`crate::numerics::isa`]),
    /// since users of the crate call it on its own: the substeps run in the copy
    /// compiled for [`InstructionSet::preferred`], the same bits on each.
    pub fn advance(&self, state: &PlantState, input: &PlantInput, dt_s: f64, h_max_s: f64) -> PlantState {
        InstructionSet::run_preferred(Advance {
            plant: self,
            state,
            input,
            dt_s,
            h_max_s,
        })
    }

    /// [`Plant::advance`] compiled for the instruction set of its caller, a
    /// kernel of [`crate::numerics::isa`] (the closed loop's): no dispatch.
    #[inline(always)]
    pub(crate) fn advance_in(
        &self,
        isa: Supported,
        state: &PlantState,
        input: &PlantInput,
        dt_s: f64,
        h_max_s: f64,
    ) -> PlantState {
        let held = self.hold(input);
        let x = &state.vector.data.0[0];
        let next = if isa.get() == InstructionSet::Baseline {
            // One out-of-line derivative per RK4 stage, as `derivative_of`
            // says; the wider copies inline it into each stage instead.
            advance_with(
                x,
                dt_s,
                h_max_s,
                &FnField(|v: &[f64; STATE_DIM]| self.derivative_of(v, &held)),
            )
        } else {
            advance_with(
                x,
                dt_s,
                h_max_s,
                &HeldDerivative {
                    coefficients: &self.coefficients,
                    input: &held,
                },
            )
        };
        PlantState {
            vector: SVector::from(next),
        }
    }
}

/// The kernel of [`Plant::advance`].
struct Advance<'a> {
    plant: &'a Plant,
    state: &'a PlantState,
    input: &'a PlantInput,
    dt_s: f64,
    h_max_s: f64,
}

impl Kernel for Advance<'_> {
    type Output = PlantState;
    #[inline(always)]
    fn run(self, isa: Supported) -> PlantState {
        self.plant
            .advance_in(isa, self.state, self.input, self.dt_s, self.h_max_s)
    }
}

/// The state derivative of (4), (10), (13), (17) with (20)-(21) solved as the
/// generalized-mass system of the module documentation, for one vehicle
/// (`R = f64`, [`Plant::derivative_of`]) or one per lane (the ensemble): the
/// one implementation of both.
///
/// Each line is one equation of docs/model.md; sums run left to right as
/// written. The products with `M11`, `M12`, `M21`, `M22`, `J` and `M^-1`
/// keep only their structurally non-zero terms (see
/// [`super::coefficients`]), in the order a dense product adds them.
#[inline(always)]
pub fn derivative_with<R: Real>(k: &DerivativeCoefficients<R>, x: &[R; STATE_DIM], u: &HeldInput<R>) -> [R; STATE_DIM] {
    let d = attitude_rows(&[x[6], x[7], x[8], x[9]]);
    let v_g = [x[3], x[4], x[5]];
    let om = [x[10], x[11], x[12]];
    let w: [R; 6] = array(|i| x[13 + i]);

    // Rotors (4) and their efforts (2)-(3), (5)-(6).
    let w_dot: [R; 6] = array(|i| (u.rotor_target_rad_s[i] - w[i]) * k.inverse_tau_omega_per_s);
    let [thrust_n, t_c @ ..] = k.efforts.efforts(&w);
    let rotor_momentum_z = k.rotor_inertia_kg_m2 * signed_sum_of(&w);
    let rotor_reaction_z = -k.rotor_inertia_kg_m2 * signed_sum_of(&w_dot);

    // Added-mass momenta and the parts of (20)-(21) free of accelerations.
    let v_b = mat_vec(&d, &v_g);
    let up_b = [d[0][2], d[1][2], d[2][2]]; // D e3
    let p_lin = [
        k.m11[0] * v_b[0] + k.m12_01 * om[1],
        k.m11[1] * v_b[1] + k.m12_10 * om[0],
        k.m11[2] * v_b[2],
    ];
    let p_ang = [
        k.m21_01 * v_b[1] + k.m22[0] * om[0],
        k.m21_10 * v_b[0] + k.m22[1] * om[1],
        R::splat(0.0),
    ];
    let transport = cross(&om, &v_b); // from dv_B/dt = D dv_G/dt - Omega x v_B

    // Everything else in (13), rotated into S_B; lift, weight and F_d
    // together, D (F_d + (F_b - m g) e3), since D e3 = up_b.
    let external_b = mat_vec(&d, &u.external_force_g_n);
    let om_x_p_lin = cross(&om, &p_lin);
    let force_b = [
        external_b[0] + k.m11[0] * transport[0] - om_x_p_lin[0],
        external_b[1] + k.m11[1] * transport[1] - om_x_p_lin[1],
        thrust_n + external_b[2] + k.m11[2] * transport[2] - om_x_p_lin[2],
    ];
    // Everything else in (17); the restoring torque (9) is d F_b e3 x D e3.
    let j = &k.inertia_kg_m2;
    let gyro = cross(&om, &[j[0] * om[0], j[1] * om[1], j[2] * om[2] + rotor_momentum_z]);
    let v_x_p_lin = cross(&v_b, &p_lin);
    let om_x_p_ang = cross(&om, &p_ang);
    let t_d = &u.disturbance_torque_b_n_m;
    let torque_b = [
        -gyro[0] + t_c[0] + -up_b[1] * k.restoring_n_m + t_d[0] + k.m21_01 * transport[1]
            - v_x_p_lin[0]
            - om_x_p_ang[0],
        -gyro[1] + t_c[1] + up_b[0] * k.restoring_n_m + t_d[1] + k.m21_10 * transport[0] - v_x_p_lin[1] - om_x_p_ang[1],
        -gyro[2] + rotor_reaction_z + t_c[2] + t_d[2] - v_x_p_lin[2] - om_x_p_ang[2],
    ];

    let (a_b, om_dot) = k.inverse.apply(&force_b, &torque_b);
    let a_g = mat_t_vec(&d, &a_b);
    let q_dot = quaternion_rate_components(&[x[6], x[7], x[8], x[9]], &om);
    [
        v_g[0], v_g[1], v_g[2], a_g[0], a_g[1], a_g[2], q_dot[0], q_dot[1], q_dot[2], q_dot[3], om_dot[0], om_dot[1],
        om_dot[2], w_dot[0], w_dot[1], w_dot[2], w_dot[3], w_dot[4], w_dot[5],
    ]
}

/// The derivative under a held input, as RK4 evaluates it: [`derivative_with`]
/// always inlined (the path of the lane kernels and of the wider copies of
/// [`Plant::advance`]).
pub struct HeldDerivative<'a, R> {
    /// The vehicles' constants.
    pub coefficients: &'a DerivativeCoefficients<R>,
    /// The input held over the step.
    pub input: &'a HeldInput<R>,
}

impl<R: Real> VectorField<R, STATE_DIM> for HeldDerivative<'_, R> {
    #[inline(always)]
    fn at(&self, x: &[R; STATE_DIM]) -> [R; STATE_DIM] {
        derivative_with(self.coefficients, x, self.input)
    }
}

/// [`Plant::advance`] on arrays, for one vehicle or one per lane: `n =
/// ceil(dt / h_max)` RK4 substeps of `dt_s / n` of `dx/dt = derivative(x)`
/// (the held input inside it: [`HeldDerivative`] or, for the scalar loop,
/// [`Plant::derivative_of`]), the quaternion renormalised after each.
#[inline(always)]
pub fn advance_with<R: Real>(
    x: &[R; STATE_DIM],
    dt_s: f64,
    h_max_s: f64,
    derivative: &impl VectorField<R, STATE_DIM>,
) -> [R; STATE_DIM] {
    let (n, h) = crate::numerics::rk4::substeps(dt_s, h_max_s);
    let mut x = rk4_step(x, h, derivative);
    for _ in 1..n {
        x = rk4_step(&x, h, derivative);
    }
    x
}

/// One RK4 step of length `h_s` and the renormalisation of its quaternion.
#[inline(always)]
fn rk4_step<R: Real>(x: &[R; STATE_DIM], h_s: f64, derivative: &impl VectorField<R, STATE_DIM>) -> [R; STATE_DIM] {
    let mut next = crate::numerics::rk4::step_array(x, h_s, derivative);
    normalize_quaternion(&mut next);
    next
}

/// Scales the quaternion of a state array back to unit length:
/// `q / sqrt(q_x^2 + q_y^2 + q_z^2 + q_w^2)`, the sum left to right.
#[inline(always)]
fn normalize_quaternion<R: Real>(x: &mut [R; STATE_DIM]) {
    let q = &mut x[6..10];
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    for c in q {
        *c = *c / n;
    }
}

/// `M v` for a row-major 3x3 `M`.
#[inline(always)]
fn mat_vec<R: Real>(m: &[[R; 3]; 3], v: &[R; 3]) -> [R; 3] {
    array(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

/// `M^T v` for a row-major 3x3 `M`.
#[inline(always)]
fn mat_t_vec<R: Real>(m: &[[R; 3]; 3], v: &[R; 3]) -> [R; 3] {
    array(|i| m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2])
}

/// `a x b`.
#[inline(always)]
fn cross<R: Real>(a: &[R; 3], b: &[R; 3]) -> [R; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::skew;
    use nalgebra::DMatrix;

    fn plant() -> Plant {
        Plant::new(VehicleParams::default(), Ambient::NOMINAL).unwrap()
    }

    fn tumbling_state() -> PlantState {
        let mut s = PlantState::at_rest(Vector3::new(1.0, 2.0, 3.0), 0.0, 0.0);
        let d = Euler123 {
            phi: 0.3,
            theta: -0.2,
            psi: 1.1,
        }
        .to_matrix();
        s.set_attitude(&quaternion_from_attitude_matrix(&d));
        s.vector
            .fixed_rows_mut::<3>(layout::VELOCITY)
            .copy_from(&Vector3::new(0.4, -0.3, 0.2));
        s.vector
            .fixed_rows_mut::<3>(layout::BODY_RATE)
            .copy_from(&Vector3::new(0.2, 0.5, -0.3));
        s.vector
            .fixed_rows_mut::<6>(layout::ROTOR_SPEED)
            .copy_from(&Vector6::new(650.0, 720.0, 700.0, 690.0, 710.0, 705.0));
        s
    }

    #[test]
    fn is_finite_finds_any_infinite_or_nan_component() {
        let s = tumbling_state();
        assert!(s.is_finite());
        let mut huge = s;
        huge.vector.fill(f64::MAX);
        assert!(huge.is_finite());
        for i in 0..STATE_DIM {
            for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                let mut t = s;
                t.vector[i] = bad;
                assert!(!t.is_finite(), "component {i} = {bad}");
            }
        }
    }

    #[test]
    fn generalized_mass_is_symmetric_positive_definite() {
        let m = *plant().generalized_mass();
        assert!((m - m.transpose()).norm() < 1e-13);
        let eig = m.symmetric_eigenvalues();
        assert!(eig.iter().all(|&l| l > 0.0), "{eig}");
    }

    #[test]
    fn implicit_equations_13_17_20_21_hold() {
        // Solve docs/model.md's ground-frame 6x6 system by LU, with F_a and T_a
        // written out as in (20)-(21), and compare with the derivative.
        let plant = plant();
        let s = tumbling_state();
        let input = PlantInput {
            rotor_speed_cmd_rad_s: Vector6::new(700.0, 710.0, 690.0, 720.0, 705.0, 695.0),
            disturbance_force_g_n: Vector3::new(0.3, -0.2, 0.1),
            disturbance_torque_b_n_m: Vector3::new(0.05, 0.02, -0.04),
        };
        let dx = plant.derivative(&s, &input);
        let p = plant.params();
        let am = plant.added_mass();
        let d = s.attitude_matrix();
        let (v_g, om, w) = (s.velocity(), s.body_rate(), s.rotor_speeds());
        let w_dot = dx.rotor_speeds();
        let m = plant.mass_kg();
        let j = Matrix3::from_diagonal(&Vector3::from(p.inertia_kg_m2));
        let f: Vec<f64> = w.iter().map(|wi| p.k_f * wi * wi).collect();
        let k = p.k_tau / p.k_f;
        let s3 = 3f64.sqrt() / 2.0;
        let fc: f64 = f.iter().sum();
        let tc = Vector3::new(
            f[0] / 2.0 - f[1] / 2.0 - f[2] - f[3] / 2.0 + f[4] / 2.0 + f[5],
            s3 * (-f[0] - f[1] + f[3] + f[4]),
            k * (f[0] - f[1] + f[2] - f[3] + f[4] - f[5]),
        );
        let sgn = |x: &Vector6<f64>| -x[0] + x[1] - x[2] + x[3] - x[4] + x[5];
        let ez = Vector3::z();
        let v_b = d * v_g;
        let tb = skew(&ez) * d * ez * (p.cb_above_cm_m * plant.lift_n());
        let rhs_t = d.transpose() * ez * fc
            + (plant.lift_n() - m * p.gravity_m_s2) * ez
            + input.disturbance_force_g_n
            + d.transpose() * (am.m11 * skew(&om) * v_b - skew(&om) * (am.m11 * v_b + am.m12 * om));
        let rhs_r = -om.cross(&(j * om + ez * (p.rotor_inertia_kg_m2 * sgn(&w))))
            - ez * (p.rotor_inertia_kg_m2 * sgn(&w_dot))
            + tc
            + tb
            + input.disturbance_torque_b_n_m
            + am.m21 * skew(&om) * v_b
            - skew(&v_b) * (am.m11 * v_b + am.m12 * om)
            - skew(&om) * (am.m21 * v_b + am.m22 * om);
        let mut a = DMatrix::<f64>::zeros(6, 6);
        let top_left = Matrix3::identity() * m + d.transpose() * am.m11 * d;
        let top_right = d.transpose() * am.m12;
        let bottom_left = am.m21 * d;
        let bottom_right = j + am.m22;
        for r in 0..3 {
            for c in 0..3 {
                a[(r, c)] = top_left[(r, c)];
                a[(r, c + 3)] = top_right[(r, c)];
                a[(r + 3, c)] = bottom_left[(r, c)];
                a[(r + 3, c + 3)] = bottom_right[(r, c)];
            }
        }
        let b = nalgebra::DVector::from_vec(vec![rhs_t.x, rhs_t.y, rhs_t.z, rhs_r.x, rhs_r.y, rhs_r.z]);
        let sol = a.lu().solve(&b).unwrap();
        let a_g = dx.velocity();
        let om_dot = dx.body_rate();
        for i in 0..3 {
            assert!(
                (sol[i] - a_g[i]).abs() < 1e-11,
                "dv_G/dt[{i}]: {} vs {}",
                sol[i],
                a_g[i]
            );
            assert!(
                (sol[i + 3] - om_dot[i]).abs() < 1e-11,
                "dOmega/dt[{i}]: {} vs {}",
                sol[i + 3],
                om_dot[i]
            );
        }
        assert_eq!(dx.position(), v_g);
    }

    #[test]
    fn every_copy_of_advance_gives_the_baseline_bits() {
        // Plant::advance runs the copy of the preferred instruction set;
        // the baseline path (derivative_of out of line) and every other copy
        // must give the same bits: no fused multiply-add, no reordering.
        let plant = plant();
        let input = PlantInput {
            rotor_speed_cmd_rad_s: Vector6::new(700.0, 930.0, 690.0, -5.0, 705.0, 695.0),
            disturbance_force_g_n: Vector3::new(0.3, -0.2, 0.1),
            disturbance_torque_b_n_m: Vector3::new(0.05, 0.02, -0.04),
        };
        let held = plant.hold(&input);
        let x = tumbling_state().vector.data.0[0];
        let baseline = advance_with(
            &x,
            0.0105,
            1e-3,
            &FnField(|v: &[f64; STATE_DIM]| plant.derivative_of(v, &held)),
        );
        let dispatched = plant.advance(&tumbling_state(), &input, 0.0105, 1e-3).vector.data.0[0];
        assert_ne!(baseline, x, "the state moved");
        assert_eq!(dispatched.map(f64::to_bits), baseline.map(f64::to_bits));
        for isa in InstructionSet::supported() {
            let copy = isa.run(Advance {
                plant: &plant,
                state: &tumbling_state(),
                input: &input,
                dt_s: 0.0105,
                h_max_s: 1e-3,
            });
            assert_eq!(
                copy.vector.data.0[0].map(f64::to_bits),
                baseline.map(f64::to_bits),
                "{isa:?}"
            );
        }
    }

    #[test]
    fn rotor_commands_are_clamped_and_first_order() {
        // (4): dw/dt = (k_omega wbar - w) / tau_omega with the command wbar
        // clamped to [0, wbar_max] by the plant (HeldInput), here with
        // wbar_max = 906.66 rad/s, k_omega = 1, tau_omega = 0.01 s.
        let plant = plant();
        let p = plant.params();
        assert_eq!((p.omega_max_rad_s, p.k_omega, p.tau_omega_s), (906.66, 1.0, 0.01));
        let s = PlantState::at_rest(Vector3::zeros(), 0.0, 100.0);
        let input = PlantInput {
            rotor_speed_cmd_rad_s: Vector6::new(-50.0, 2000.0, 100.0, 300.0, 0.0, 906.66),
            disturbance_force_g_n: Vector3::zeros(),
            disturbance_torque_b_n_m: Vector3::zeros(),
        };
        let dw = plant.derivative(&s, &input).rotor_speeds();
        // The clamped targets, then (4) as the derivative evaluates it, to the bit.
        let targets = [0.0, 906.66, 100.0, 300.0, 0.0, 906.66];
        for (i, target) in targets.into_iter().enumerate() {
            assert_eq!(dw[i], (target - 100.0) * (1.0 / 0.01), "rotor {}", i + 1);
        }
        assert_eq!(dw[5], dw[1], "a command above wbar_max is wbar_max");
        // The held input is what the ensemble's lanes run too.
        let held = plant.hold(&input);
        assert_eq!(held.rotor_target_rad_s, [0.0, 906.66, 100.0, 300.0, 0.0, 906.66]);
    }

    #[test]
    fn the_restoring_torque_9_rights_a_tilted_vehicle() {
        // At rest, rotors stopped: the only torque about B is (9),
        // T_b = d e3 x (F_b D e3). Read it back from the derivative through
        // the generalized mass: [a_B; dOmega/dt] solves M [a_B; dOmega/dt] =
        // [D (forces in (13)); torques in (17)].
        let plant = plant();
        let (d_cb, f_b) = (plant.params().cb_above_cm_m, plant.lift_n());
        let torque_at = |euler: Euler123| {
            let mut s = PlantState::at_rest(Vector3::zeros(), 0.0, 0.0);
            let d = euler.to_matrix();
            s.set_attitude(&quaternion_from_attitude_matrix(&d));
            let dx = plant.derivative(&s, &PlantInput::uniform(0.0));
            let a_b = s.attitude_matrix() * dx.velocity();
            let om_dot = dx.body_rate();
            let acc = Vector6::new(a_b.x, a_b.y, a_b.z, om_dot.x, om_dot.y, om_dot.z);
            (plant.generalized_mass() * acc).fixed_rows::<3>(3).into_owned()
        };
        let scale = d_cb * f_b;
        // Rolled by +phi: the torque about x_B is -d F_b sin(phi), back to level.
        let phi = 0.2;
        let t = torque_at(Euler123 {
            phi,
            theta: 0.0,
            psi: 0.0,
        });
        assert!((t.x + scale * phi.sin()).abs() < 1e-12 * scale, "{t}");
        assert!(t.y.abs() < 1e-12 * scale && t.z.abs() < 1e-12 * scale, "{t}");
        // Pitched by +theta: the torque about y_B is -d F_b sin(theta).
        let theta = -0.1;
        let t = torque_at(Euler123 {
            phi: 0.0,
            theta,
            psi: 0.0,
        });
        assert!((t.y + scale * theta.sin()).abs() < 1e-12 * scale, "{t}");
        assert!(t.x.abs() < 1e-12 * scale && t.z.abs() < 1e-12 * scale, "{t}");
        // Level: no torque whatever the heading.
        let t = torque_at(Euler123 {
            phi: 0.0,
            theta: 0.0,
            psi: 2.0,
        });
        assert!(t.norm() < 1e-12 * scale, "{t}");
    }

    #[test]
    fn hovers_in_equilibrium_at_the_trim_speed() {
        let plant = plant();
        let w = plant.hover_rotor_speed_rad_s();
        // docs/model.md section 9: m g - V g rho_air = 38.15 N, hover speed ~704 rad/s.
        let net = plant.mass_kg() * 9.81 - plant.lift_n();
        assert!((net - 38.15).abs() < 0.01, "{net}");
        assert!((w - 704.0).abs() < 0.5, "{w}");
        let s = PlantState::at_rest(Vector3::new(0.0, 0.0, 5.0), 0.4, w);
        let dx = plant.derivative(&s, &PlantInput::uniform(w));
        assert!(dx.vector.norm() < 1e-12, "{}", dx.vector);
        let later = plant.advance(&s, &PlantInput::uniform(w), 10.0, 1e-3);
        assert!((later.position() - s.position()).norm() < 1e-9);
    }

    #[test]
    fn free_body_conserves_kinetic_energy_with_added_mass() {
        // No gravity (so no weight and no lift) and no rotors: only the
        // rigid-body and added-mass Coriolis terms act, which do no work.
        let params = VehicleParams {
            gravity_m_s2: 0.0,
            ..VehicleParams::default()
        };
        let plant = Plant::new(params, Ambient::NOMINAL).unwrap();
        let mut s = tumbling_state();
        s.vector.fixed_rows_mut::<6>(layout::ROTOR_SPEED).fill(0.0);
        let e0 = plant.kinetic_energy_j(&s);
        let input = PlantInput::uniform(0.0);
        let mut max_rel = 0.0f64;
        for _ in 0..20 {
            s = plant.advance(&s, &input, 1.0, 1e-3);
            max_rel = max_rel.max((plant.kinetic_energy_j(&s) / e0 - 1.0).abs());
        }
        // RK4 at 1 ms on motions of ~1 rad/s: relative drift ~1e-12 over 20 s.
        assert!(max_rel < 1e-9, "relative energy drift {max_rel:e}");
        // The motion is not trivial: the body rate changed direction.
        assert!((s.body_rate() - tumbling_state().body_rate()).norm() > 0.05);
    }

    #[test]
    fn quaternion_stays_unit() {
        let plant = plant();
        let s = tumbling_state();
        let dx = plant.derivative(&s, &PlantInput::uniform(700.0));
        // The flow is tangent to the unit sphere...
        assert!(s.quaternion().coords.dot(&dx.quaternion().coords).abs() < 1e-15);
        // ...and a step of RK4 before renormalisation leaves it unit to O(h^5).
        let h = 1e-3;
        let raw = crate::numerics::rk4::step(&s.vector, h, |v| {
            plant
                .derivative(&PlantState { vector: *v }, &PlantInput::uniform(700.0))
                .vector
        });
        let norm = PlantState { vector: raw }.quaternion().norm();
        assert!((norm - 1.0).abs() < 1e-12, "{norm}");
    }

    #[test]
    fn lighter_air_lowers_lift_and_added_mass() {
        let mut plant = plant();
        let (lift0, m11_0) = (plant.lift_n(), plant.added_mass().m11[(0, 0)]);
        let thin = Ambient {
            temperature_k: 313.15,
            pressure_pa: 0.7739 * 101_325.0,
        };
        plant.set_ambient(thin).unwrap();
        let ratio = 0.7739 * 293.15 / 313.15;
        assert!((plant.lift_n() / lift0 - ratio).abs() < 1e-12);
        assert!((plant.added_mass().m11[(0, 0)] / m11_0 - ratio).abs() < 1e-12);
        assert!(
            plant
                .set_ambient(Ambient {
                    temperature_k: -1.0,
                    pressure_pa: 1e5
                })
                .is_err()
        );
        assert_eq!(plant.ambient(), thin, "a rejected ambient leaves the plant unchanged");
    }
}
