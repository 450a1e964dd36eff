//! The controller as a sampled-data system (docs/model.md section 7, Timing):
//! it samples at `t_k = t_0 + k T_s`, its outputs hold over `[t_k, t_k+1)`, and
//! a sample becomes the controller's memory only when it is committed.
//!
//! The three steps are separate because the callers need them separately:
//! [`crate::sim::ClosedLoop`] evaluates and commits at each due instant; the
//! controller FMU evaluates whenever a master reads its outputs (direct
//! feedthrough, possibly several times for the same inputs) and commits when
//! the master steps past the instant; a Model Exchange master would schedule
//! [`SampledController::next_sample_time_s`] as a time event.

use super::attitude::HeadingCmd;
use super::controller::{Controller, ControllerOutput, Measurement};
use super::mission::Reference;
use crate::numerics::is_close;

/// The sample grid `t_k = t_0 + k T_s` and how many samples were committed:
/// the timing of a [`SampledController`], and of the ensemble, whose vehicles
/// share it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SampleGrid {
    period_s: f64,
    first_sample_s: f64,
    committed_samples: u64,
}

impl SampleGrid {
    /// Samples every `period_s` (> 0) from `first_sample_s`, none committed.
    pub fn new(period_s: f64, first_sample_s: f64) -> Self {
        Self {
            period_s,
            first_sample_s,
            committed_samples: 0,
        }
    }

    /// This grid with `committed_samples` committed.
    pub fn with_committed_samples(&self, committed_samples: u64) -> Self {
        Self {
            committed_samples,
            ..*self
        }
    }

    /// Sample period `T_s`, s.
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// The instant of the next sample not yet committed, s.
    pub fn next_sample_time_s(&self) -> f64 {
        self.first_sample_s + self.committed_samples as f64 * self.period_s
    }

    /// True if a loop at `time_s` that samples where due holds exactly the
    /// samples up to `time_s` (up to rounding): the next sample instant is
    /// after it, the last one committed not.
    pub fn is_current_at(&self, time_s: f64) -> bool {
        let next = self.next_sample_time_s();
        let last = next - self.period_s;
        let next_after = next > time_s && !is_close(next, time_s);
        let last_not_after = last <= time_s || is_close(last, time_s);
        self.committed_samples > 0 && next_after && last_not_after
    }

    /// The sample instant `t_0 + k T_s` that [`is_close`] to `time_s`, if any.
    pub fn grid_instant_near(&self, time_s: f64) -> Option<f64> {
        let k = ((time_s - self.first_sample_s) / self.period_s).round();
        let instant = self.first_sample_s + k * self.period_s;
        (k >= 0.0 && is_close(instant, time_s)).then_some(instant)
    }

    /// True if a sample is due at `time_s`: it is (up to rounding) or is past
    /// the next sample instant.
    pub fn is_due(&self, time_s: f64) -> bool {
        let next = self.next_sample_time_s();
        time_s >= next || is_close(time_s, next)
    }

    /// Counts the sample at [`SampleGrid::next_sample_time_s`] as committed.
    pub fn commit(&mut self) {
        self.committed_samples += 1;
    }

    /// How many samples were committed.
    pub fn committed_samples(&self) -> u64 {
        self.committed_samples
    }
}

/// A [`Controller`] on a sample grid, with the output it holds.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct SampledController {
    controller: Controller,
    #[serde(flatten)]
    grid: SampleGrid,
    held: ControllerOutput,
    reference: Reference,
}

impl SampledController {
    /// A controller sampling every `period_s` (> 0) from `first_sample_s`,
    /// holding its hover command ([`Controller::hover_output`]) for
    /// `initial_reference` until its first sample.
    pub fn new(controller: Controller, period_s: f64, first_sample_s: f64, initial_reference: Reference) -> Self {
        let held = controller.hover_output(initial_reference.heading_rad);
        Self {
            controller,
            grid: SampleGrid::new(period_s, first_sample_s),
            held,
            reference: initial_reference,
        }
    }

    /// The controller (its design model and its memory of the last commands).
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    /// Sample period `T_s`, s.
    pub fn period_s(&self) -> f64 {
        self.grid.period_s()
    }

    /// The instant of the next sample not yet committed, s.
    pub fn next_sample_time_s(&self) -> f64 {
        self.grid.next_sample_time_s()
    }

    /// The sample instant `t_0 + k T_s` that [`is_close`] to `time_s`, if any.
    pub fn grid_instant_near(&self, time_s: f64) -> Option<f64> {
        self.grid.grid_instant_near(time_s)
    }

    /// True if a sample is due at `time_s`: it is (up to rounding) or is past
    /// the next sample instant.
    pub fn is_due(&self, time_s: f64) -> bool {
        self.grid.is_due(time_s)
    }

    /// The sample grid and the count of committed samples.
    pub fn grid(&self) -> &SampleGrid {
        &self.grid
    }

    /// The output a sample with `reference` and measurement `y` would give,
    /// without changing anything.
    pub fn evaluate(&self, reference: &Reference, y: &Measurement) -> ControllerOutput {
        self.controller.evaluate(reference, y)
    }

    /// [`SampledController::evaluate`] with the heading's sine and cosine kept
    /// by the caller ([`Controller::evaluate_at_heading`]).
    #[inline(always)]
    pub fn evaluate_at_heading(
        &self,
        reference: &Reference,
        heading: &HeadingCmd,
        y: &Measurement,
    ) -> ControllerOutput {
        self.controller.evaluate_at_heading(reference, heading, y)
    }

    /// Applies a sample: holds `output` and `reference` from now on, and the
    /// controller remembers the rotor commands for its next sample (38).
    pub fn commit(&mut self, reference: Reference, output: ControllerOutput) {
        self.controller.commit(&output);
        self.held = output;
        self.reference = reference;
        self.grid.commit();
    }

    /// Takes over the dynamic state of `from` (samples committed, held output
    /// and reference, the rotor commands remembered for (38)), keeping this
    /// controller's design model: for a controller rebuilt from its parameters
    /// when a saved state is restored. Refuses a state that is not finite or
    /// whose commands lie outside `[0, wbar_max]`.
    pub fn adopt(&mut self, from: &SampledController) -> Result<(), String> {
        let held = &from.held;
        let finite = held.rotor_speed_cmd_rad_s.iter().all(|x| x.is_finite())
            && held.force_cmd_g_n.iter().all(|x| x.is_finite())
            && held.force_magnitude_cmd_n.is_finite()
            && held.torque_cmd_b_n_m.iter().all(|x| x.is_finite())
            && held.attitude_cmd.to_array().iter().all(|x| x.is_finite())
            && from.reference.position_m.iter().all(|x| x.is_finite())
            && from.reference.heading_rad.is_finite();
        if !finite {
            return Err("the saved controller output or reference is not finite".into());
        }
        let omega_max = self.controller.params().design_vehicle.omega_max_rad_s;
        let commands_ok = |w: &nalgebra::Vector6<f64>| w.iter().all(|&x| (0.0..=omega_max).contains(&x));
        let previous = from.controller.previous_rotor_cmd_rad_s();
        if !commands_ok(&held.rotor_speed_cmd_rad_s) || !commands_ok(&previous) {
            return Err(format!("the saved rotor commands are outside [0, {omega_max}] rad/s"));
        }
        self.grid.committed_samples = from.grid.committed_samples;
        self.held = from.held;
        self.reference = from.reference;
        self.controller.set_previous_rotor_cmd_rad_s(previous);
        Ok(())
    }

    /// The output held now.
    pub fn held_output(&self) -> &ControllerOutput {
        &self.held
    }

    /// The reference of the sample held now.
    pub fn reference(&self) -> &Reference {
        &self.reference
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::ControllerParams;
    use nalgebra::{Matrix3, Vector3};

    fn measurement(body_rate: Vector3<f64>) -> Measurement {
        Measurement {
            position_m: Vector3::new(0.0, 0.0, 1.0),
            velocity_m_s: Vector3::zeros(),
            attitude: Matrix3::identity(),
            body_rate_rad_s: body_rate,
        }
    }

    #[test]
    fn evaluate_changes_nothing_and_commit_feeds_the_next_sample() {
        let reference = Reference {
            position_m: Vector3::new(1.0, -2.0, 3.0),
            heading_rad: 0.3,
        };
        let controller = Controller::new(ControllerParams::default()).unwrap();
        let mut sampled = SampledController::new(controller, 1e-3, 0.0, reference);
        let y = measurement(Vector3::new(0.2, -0.1, 0.05));
        let first = sampled.evaluate(&reference, &y);
        assert_eq!(sampled.evaluate(&reference, &y), first, "evaluation is pure");
        assert_eq!(sampled.next_sample_time_s(), 0.0);
        // Before its first sample it holds the design hover.
        let hover = sampled.controller().hover_rotor_speed_rad_s();
        assert!(
            sampled
                .held_output()
                .rotor_speed_cmd_rad_s
                .iter()
                .all(|&w| (w - hover).abs() < 1e-9 * hover)
        );
        sampled.commit(reference, first);
        assert_eq!(sampled.held_output(), &first);
        assert_eq!(sampled.next_sample_time_s(), 1e-3);
        // The committed commands enter the gyroscopic term of (38): the same
        // inputs now give J_r (Omega x e3) sum (-1)^i wbar_i more torque.
        let second = sampled.evaluate(&reference, &y);
        let signed: f64 = first
            .rotor_speed_cmd_rad_s
            .iter()
            .zip(crate::physics::rotors::SPIN_SIGN)
            .map(|(w, s)| w * s)
            .sum();
        assert!(signed.abs() > 1.0, "the test needs a yaw command: {signed}");
        let omega = y.body_rate_rad_s;
        let expected = Vector3::new(omega.y, -omega.x, 0.0) * (0.001 * signed);
        let diff = second.torque_cmd_b_n_m - first.torque_cmd_b_n_m;
        assert!((diff - expected).norm() < 1e-12, "{diff} vs {expected}");
    }

    #[test]
    fn an_instant_an_ulp_off_the_grid_is_the_grid_instant() {
        let controller = Controller::new(ControllerParams::default()).unwrap();
        let reference = Reference {
            position_m: Vector3::zeros(),
            heading_rad: 0.0,
        };
        let sampled = SampledController::new(controller, 1e-3, 0.0, reference);
        let master = 0.30000000000000004; // 0.1 + 0.2
        assert_eq!(sampled.grid_instant_near(master), Some(300.0 * 1e-3));
        assert_eq!(sampled.grid_instant_near(0.3005), None);
        assert_eq!(sampled.grid_instant_near(-1.0), None);
    }

    #[test]
    fn a_sample_is_due_at_its_instant_up_to_rounding() {
        let controller = Controller::new(ControllerParams::default()).unwrap();
        let reference = Reference {
            position_m: Vector3::zeros(),
            heading_rad: 0.0,
        };
        let mut sampled = SampledController::new(controller, 0.1, 2.0, reference);
        assert!(!sampled.is_due(1.9));
        assert!(sampled.is_due(2.0) && sampled.is_due(2.05));
        sampled.commit(reference, ControllerOutput::default());
        let rounded_below = 2.1 * (1.0 - 1e-12);
        assert!(rounded_below < 2.1 && sampled.is_due(rounded_below));
        assert!(!sampled.is_due(2.1 - 1e-6));
    }
}
