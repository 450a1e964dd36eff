//! The flight control system (section 7): position law (32)-(35), attitude
//! command (39)-(42), attitude law (37)-(38) and allocation (43)-(44), run once
//! per controller sample.

use super::allocation::Allocation;
use super::attitude::{AttitudeCommandOf, AttitudeLaw, HeadingCmd, rows_of};
use super::mission::Reference;
use super::position::PositionLaw;
use crate::frames::Euler123;
use crate::numerics::isa::{InstructionSet, Kernel, Supported};
use crate::numerics::lanes::Real;
use crate::params::{ControllerParams, ParamError};
use crate::physics::StaticBalance;
use crate::physics::rotors::signed_sum_of;
use nalgebra::{Matrix3, Vector3, Vector6};

/// What the controller measures of the plant at a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// Position `r_G`, m.
    pub position_m: Vector3<f64>,
    /// Velocity `v_G`, m/s.
    pub velocity_m_s: Vector3<f64>,
    /// Attitude matrix `D = D^{B/G}`.
    pub attitude: Matrix3<f64>,
    /// Body rate `Omega`, rad/s.
    pub body_rate_rad_s: Vector3<f64>,
}

/// The controller's outputs, held over a sample period (`Default`: all zero).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ControllerOutput {
    /// Rotor speed commands `wbar_1..6`, rad/s (44).
    pub rotor_speed_cmd_rad_s: Vector6<f64>,
    /// Force command `Fbar_G` in `S_G`, N (32).
    pub force_cmd_g_n: Vector3<f64>,
    /// Force magnitude command `Fbar_c = |Fbar_G|`, N.
    pub force_magnitude_cmd_n: f64,
    /// Torque command `Tbar_c` in `S_B`, N m (37).
    pub torque_cmd_b_n_m: Vector3<f64>,
    /// Attitude command `Dbar` as 1-2-3 Euler angles (39)-(42).
    pub attitude_cmd: Euler123,
}

/// The controller with its design model precomputed.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Controller {
    params: ControllerParams,
    position: PositionLaw,
    attitude: AttitudeLaw,
    allocation: Allocation,
    hover_rotor_speed_rad_s: f64,
    previous_cmd_rad_s: Vector6<f64>,
}

impl Controller {
    /// Validates the parameters and precomputes the design model at the
    /// controller's nominal ambient.
    pub fn new(params: ControllerParams) -> Result<Self, ParamError> {
        params.validate()?;
        let v = &params.design_vehicle;
        let design = StaticBalance::of(v, &params.nominal_ambient)?;
        design.require_hover(v.omega_max_rad_s)?;
        let position = PositionLaw {
            mass_kg: design.mass_kg,
            lift_n: design.lift_n,
            gravity_m_s2: v.gravity_m_s2,
            k1: params.k1,
            k2: params.k2,
            force_min_n: params.force_min_n,
            force_max_n: params.force_max_n,
        };
        let attitude = AttitudeLaw {
            inertia_kg_m2: v.inertia_kg_m2,
            rotor_inertia_kg_m2: v.rotor_inertia_kg_m2,
            lift_n: design.lift_n,
            cb_above_cm_m: v.cb_above_cm_m,
            k3: params.k3,
            k4: params.k4,
            torque_max_n_m: params.torque_max_n_m,
        };
        let allocation = Allocation::new(v.arm_length_m, v.k_f, v.k_tau, v.omega_max_rad_s)?;
        let hover = design.hover_rotor_speed_rad_s;
        Ok(Self {
            params,
            position,
            attitude,
            allocation,
            hover_rotor_speed_rad_s: hover,
            previous_cmd_rad_s: Vector6::repeat(hover),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ControllerParams {
        &self.params
    }
    /// The position law with its design mass and lift.
    pub fn position_law(&self) -> &PositionLaw {
        &self.position
    }
    /// The design-model hover rotor speed, rad/s.
    pub fn hover_rotor_speed_rad_s(&self) -> f64 {
        self.hover_rotor_speed_rad_s
    }
    /// The rotor commands of the last sample (the hover speed before the first).
    pub fn previous_rotor_cmd_rad_s(&self) -> Vector6<f64> {
        self.previous_cmd_rad_s
    }
    /// Sets the remembered previous commands (used to restore a saved state).
    pub fn set_previous_rotor_cmd_rad_s(&mut self, cmd: Vector6<f64>) {
        self.previous_cmd_rad_s = cmd;
    }

    /// The command that holds the vehicle level at rest in the design model's
    /// air with heading `heading_rad`: the design hover thrust straight up,
    /// no torque, the rotor speeds the allocation gives for it (the design
    /// hover speed on all six), as a sample on its reference would command.
    pub fn hover_output(&self, heading_rad: f64) -> ControllerOutput {
        let thrust_n = self.position.mass_kg * self.position.gravity_m_s2 - self.position.lift_n;
        ControllerOutput {
            rotor_speed_cmd_rad_s: self.allocation.rotor_speeds_rad_s(thrust_n, &Vector3::zeros()),
            force_cmd_g_n: Vector3::new(0.0, 0.0, thrust_n),
            force_magnitude_cmd_n: thrust_n,
            torque_cmd_b_n_m: Vector3::zeros(),
            attitude_cmd: Euler123 {
                phi: 0.0,
                theta: 0.0,
                psi: heading_rad,
            },
        }
    }

    /// Forgets the previous commands: before the first sample they are the
    /// hover speed on all six rotors (docs/model.md section 7, Timing).
    pub fn reset(&mut self) {
        self.previous_cmd_rad_s = Vector6::repeat(self.hover_rotor_speed_rad_s);
    }

    /// One controller sample and its commit: [`Controller::evaluate`] then
    /// [`Controller::commit`].
    pub fn update(&mut self, reference: &Reference, y: &Measurement) -> ControllerOutput {
        let output = self.evaluate(reference, y);
        self.commit(&output);
        output
    }

    /// Remembers the rotor commands of a sample that is applied: the next
    /// sample's gyroscopic term of (38) uses them.
    pub fn commit(&mut self, output: &ControllerOutput) {
        self.previous_cmd_rad_s = output.rotor_speed_cmd_rad_s;
    }

    /// One controller sample, without changing the controller:
    /// (32)-(35), (39)-(42), (37)-(38), (43)-(44).
    ///
    /// An entry of the instruction-set dispatch ([`crate::numerics::isa`]),
    /// since users of the crate call it on its own: the sample runs in the
    /// copy compiled for [`InstructionSet::preferred`], the same bits on each.
    pub fn evaluate(&self, reference: &Reference, y: &Measurement) -> ControllerOutput {
        InstructionSet::run_preferred(Evaluate {
            controller: self,
            reference,
            heading: &HeadingCmd::new(reference.heading_rad),
            y,
        })
    }

    /// [`Controller::evaluate`] with the sine and cosine of the heading command
    /// kept by the caller (`heading` is [`HeadingCmd::new`] of
    /// `reference.heading_rad`), compiled for the instruction set of its
    /// caller: no dispatch (the closed loop's kernel calls it).
    #[inline(always)]
    pub fn evaluate_at_heading(
        &self,
        reference: &Reference,
        heading: &HeadingCmd,
        y: &Measurement,
    ) -> ControllerOutput {
        let lanes = MeasurementOf {
            position_m: y.position_m.data.0[0],
            velocity_m_s: y.velocity_m_s.data.0[0],
            attitude_rows: rows_of(&y.attitude),
            body_rate_rad_s: y.body_rate_rad_s.data.0[0],
        };
        let out = self.evaluate_with_heading(reference, heading, &lanes, &self.previous_cmd_rad_s.data.0[0]);
        let [phi, theta, psi] = out.attitude_cmd_rad;
        ControllerOutput {
            rotor_speed_cmd_rad_s: Vector6::from(out.rotor_speed_cmd_rad_s),
            force_cmd_g_n: Vector3::from(out.force_cmd_g_n),
            force_magnitude_cmd_n: out.force_magnitude_cmd_n,
            torque_cmd_b_n_m: Vector3::from(out.torque_cmd_b_n_m),
            attitude_cmd: Euler123 { phi, theta, psi },
        }
    }

    /// [`Controller::evaluate`] for one vehicle or one per lane ([`Real`]),
    /// with the previous sample's rotor commands `previous_cmd_rad_s` (rad/s)
    /// given: the one implementation of the sample. The reference is shared.
    #[inline(always)]
    pub fn evaluate_with<R: Real>(
        &self,
        reference: &Reference,
        y: &MeasurementOf<R>,
        previous_cmd_rad_s: &[R; 6],
    ) -> ControllerOutputOf<R> {
        let heading = HeadingCmd::new(reference.heading_rad);
        self.evaluate_with_heading(reference, &heading, y, previous_cmd_rad_s)
    }

    /// [`Controller::evaluate_with`] with `heading` = [`HeadingCmd::new`] of
    /// `reference.heading_rad` kept by the caller.
    #[inline(always)]
    pub fn evaluate_with_heading<R: Real>(
        &self,
        reference: &Reference,
        heading: &HeadingCmd,
        y: &MeasurementOf<R>,
        previous_cmd_rad_s: &[R; 6],
    ) -> ControllerOutputOf<R> {
        debug_assert_eq!(heading.rad.to_bits(), reference.heading_rad.to_bits());
        let force_cmd_g_n =
            self.position
                .force_command_of(&reference.position_m.data.0[0], &y.position_m, &y.velocity_m_s);
        let attitude_cmd = AttitudeCommandOf::with_heading(&force_cmd_g_n, heading);
        let torque_cmd_b_n_m = self.attitude.torque_command_of(
            &y.attitude_rows,
            &attitude_cmd.rows,
            &y.body_rate_rad_s,
            signed_sum_of(previous_cmd_rad_s),
        );
        let rotor_speed_cmd_rad_s = self
            .allocation
            .rotor_speeds_of(attitude_cmd.force_magnitude_n, &torque_cmd_b_n_m);
        ControllerOutputOf {
            rotor_speed_cmd_rad_s,
            force_cmd_g_n,
            force_magnitude_cmd_n: attitude_cmd.force_magnitude_n,
            torque_cmd_b_n_m,
            attitude_cmd_rad: attitude_cmd.angles,
        }
    }
}

/// [`Measurement`] on arrays, for one vehicle or one per lane ([`Real`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeasurementOf<R> {
    /// Position `r_G`, m.
    pub position_m: [R; 3],
    /// Velocity `v_G`, m/s.
    pub velocity_m_s: [R; 3],
    /// Attitude matrix `D = D^{B/G}`, row by row.
    pub attitude_rows: [[R; 3]; 3],
    /// Body rate `Omega`, rad/s.
    pub body_rate_rad_s: [R; 3],
}

/// [`ControllerOutput`] on arrays, for one vehicle or one per lane ([`Real`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerOutputOf<R> {
    /// Rotor speed commands `wbar_1..6`, rad/s (44).
    pub rotor_speed_cmd_rad_s: [R; 6],
    /// Force command `Fbar_G` in `S_G`, N (32).
    pub force_cmd_g_n: [R; 3],
    /// Force magnitude command `Fbar_c = |Fbar_G|`, N.
    pub force_magnitude_cmd_n: R,
    /// Torque command `Tbar_c` in `S_B`, N m (37).
    pub torque_cmd_b_n_m: [R; 3],
    /// Attitude command `Dbar` as 1-2-3 Euler angles `[phibar, thetabar, psibar]`, rad.
    pub attitude_cmd_rad: [R; 3],
}

/// The kernel of [`Controller::evaluate`].
struct Evaluate<'a> {
    controller: &'a Controller,
    reference: &'a Reference,
    heading: &'a HeadingCmd,
    y: &'a Measurement,
}

impl Kernel for Evaluate<'_> {
    type Output = ControllerOutput;
    #[inline(always)]
    fn run(self, _isa: Supported) -> ControllerOutput {
        self.controller
            .evaluate_at_heading(self.reference, self.heading, self.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Ambient;

    fn level_at(position: Vector3<f64>) -> Measurement {
        Measurement {
            position_m: position,
            velocity_m_s: Vector3::zeros(),
            attitude: Matrix3::identity(),
            body_rate_rad_s: Vector3::zeros(),
        }
    }

    #[test]
    fn on_target_it_commands_the_design_hover() {
        let mut c = Controller::new(ControllerParams::default()).unwrap();
        let r = Vector3::new(1.0, 2.0, 5.0);
        let out = c.update(
            &Reference {
                position_m: r,
                heading_rad: 0.0,
            },
            &level_at(r),
        );
        assert!(
            (out.force_magnitude_cmd_n - 38.15).abs() < 0.01,
            "{}",
            out.force_magnitude_cmd_n
        );
        assert!(out.torque_cmd_b_n_m.norm() < 1e-12);
        let w = out.rotor_speed_cmd_rad_s;
        assert!(w.iter().all(|&wi| (wi - c.hover_rotor_speed_rad_s()).abs() < 1e-9));
    }

    #[test]
    fn every_copy_of_evaluate_gives_the_baseline_bits() {
        // Controller::evaluate runs the copy of the preferred instruction
        // set; the code compiled for every other must give the same bits.
        let mut c = Controller::new(ControllerParams::default()).unwrap();
        c.set_previous_rotor_cmd_rad_s(Vector6::new(690.0, 720.0, 700.0, 705.0, 698.0, 712.0));
        let reference = Reference {
            position_m: Vector3::new(1.5, -0.7, 5.0),
            heading_rad: 0.4,
        };
        let y = Measurement {
            position_m: Vector3::new(1.0, -0.2, 4.6),
            velocity_m_s: Vector3::new(0.2, -0.1, 0.05),
            attitude: Euler123 {
                phi: 0.03,
                theta: -0.02,
                psi: 0.35,
            }
            .to_matrix(),
            body_rate_rad_s: Vector3::new(0.01, -0.02, 0.03),
        };
        let bits = |o: &ControllerOutput| {
            let mut v: Vec<u64> = o.rotor_speed_cmd_rad_s.iter().map(|x| x.to_bits()).collect();
            v.extend(o.force_cmd_g_n.iter().map(|x| x.to_bits()));
            v.extend(o.torque_cmd_b_n_m.iter().map(|x| x.to_bits()));
            v.extend(o.attitude_cmd.to_array().map(f64::to_bits));
            v.push(o.force_magnitude_cmd_n.to_bits());
            v
        };
        let heading = HeadingCmd::new(reference.heading_rad);
        let copy = |isa: InstructionSet| {
            isa.run(Evaluate {
                controller: &c,
                reference: &reference,
                heading: &heading,
                y: &y,
            })
        };
        let baseline = copy(InstructionSet::Baseline);
        assert!(baseline.torque_cmd_b_n_m.norm() > 0.01, "{}", baseline.torque_cmd_b_n_m);
        assert_eq!(bits(&c.evaluate(&reference, &y)), bits(&baseline));
        for isa in InstructionSet::supported() {
            assert_eq!(bits(&copy(isa)), bits(&baseline), "{isa:?}");
        }
    }

    #[test]
    fn uses_its_own_nominal_densities() {
        // The controller ignores the plant's air: only its nominal ambient counts.
        let thin = ControllerParams {
            nominal_ambient: Ambient {
                temperature_k: 313.15,
                pressure_pa: 78_000.0,
            },
            ..ControllerParams::default()
        };
        let c0 = Controller::new(ControllerParams::default()).unwrap();
        let c1 = Controller::new(thin).unwrap();
        assert!(c1.position_law().lift_n < c0.position_law().lift_n);
    }

    #[test]
    fn horizontal_error_tilts_towards_the_target_within_bounds() {
        let mut c = Controller::new(ControllerParams::default()).unwrap();
        let out = c.update(
            &Reference {
                position_m: Vector3::new(100.0, -100.0, 0.0),
                heading_rad: 0.0,
            },
            &level_at(Vector3::zeros()),
        );
        assert_eq!(out.force_cmd_g_n.x, 5.8);
        assert_eq!(out.force_cmd_g_n.y, -5.8);
        assert!(
            out.attitude_cmd.theta > 0.0 && out.attitude_cmd.phi > 0.0,
            "{:?}",
            out.attitude_cmd
        );
        let t_max = Vector3::from(c.params().torque_max_n_m);
        assert!(
            out.torque_cmd_b_n_m
                .iter()
                .zip(t_max.iter())
                .all(|(t, m)| t.abs() <= *m)
        );
    }
}
