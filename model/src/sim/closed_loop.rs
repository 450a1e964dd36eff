//! Plant + controller + mission, stepped on a fixed controller grid.
//!
//! The controller samples at `t_k = k T_s` (default `T_s` = 1 ms): it reads the
//! plant state at `t_k` and its outputs hold over `[t_k, t_k+1)` (docs/model.md
//! section 7, Timing). Between samples the plant is integrated with RK4 in
//! substeps of at most `h` (default 1 ms). [`ClosedLoop::advance_to`] accepts
//! any end time, so a caller's communication grid does not change the
//! controller's sampling.

use super::history::{History, Sample};
use crate::control::{
    Controller, ControllerOutput, HeadingCmd, Measurement, Mission, Reference, SampledController, Timeline,
};
use crate::numerics::is_close;
use crate::numerics::isa::{InstructionSet, Kernel, Supported};
use crate::params::{Ambient, ControllerParams, ParamError, VehicleParams, check_positive};
use crate::physics::{Plant, PlantInput, PlantState};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Everything a closed-loop run needs besides the plant's ambient.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ClosedLoopConfig {
    /// The plant's parameters (Table 1).
    pub vehicle: VehicleParams,
    /// The controller's parameters (Table 2 and its design model).
    pub controller: ControllerParams,
    /// The mission flown.
    pub mission: Mission,
    /// Controller sample period `T_s`, s.
    pub controller_period_s: f64,
    /// Largest RK4 step `h`, s.
    pub integration_step_s: f64,
}

impl Default for ClosedLoopConfig {
    /// The paper's set-up: Tables 1-2, the nominal mission, 1 ms sampling and RK4 step.
    fn default() -> Self {
        Self {
            vehicle: VehicleParams::default(),
            controller: ControllerParams::default(),
            mission: Mission::default(),
            controller_period_s: 1e-3,
            integration_step_s: 1e-3,
        }
    }
}

/// Why a closed-loop run stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// A parameter was rejected.
    Param(ParamError),
    /// The state stopped being finite (divergence) at this time, s.
    NonFinite {
        /// Time of the last finite state, s.
        time_s: f64,
    },
    /// `advance_to` was asked to go backwards or to a non-finite time.
    BadTime {
        /// The requested end time, s.
        requested_s: f64,
        /// The current time, s.
        current_s: f64,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Param(e) => e.fmt(f),
            SimError::NonFinite { time_s } => write!(f, "the state became non-finite after t = {time_s} s"),
            SimError::BadTime { requested_s, current_s } => {
                write!(f, "cannot advance from t = {current_s} s to t = {requested_s} s")
            }
        }
    }
}

impl std::error::Error for SimError {}

impl From<ParamError> for SimError {
    fn from(e: ParamError) -> Self {
        SimError::Param(e)
    }
}

/// The part of a [`ClosedLoop`] that [`ClosedLoop::advance_to`] changes.
#[derive(Debug, Clone)]
pub struct Checkpoint {
    state: PlantState,
    time_s: f64,
    controller: SampledController,
}

/// The running closed loop.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ClosedLoop {
    plant: Plant,
    controller: SampledController,
    timeline: Timeline,
    h_s: f64,
    state: PlantState,
    start_time_s: f64,
    time_s: f64,
    disturbance_force_g_n: Vector3<f64>,
    disturbance_torque_b_n_m: Vector3<f64>,
    /// The heading command of the last sample with its sine and cosine,
    /// renewed when the heading changes (a cache: any consistent value will do).
    #[serde(skip)]
    heading: HeadingCmd,
}

impl ClosedLoop {
    /// Validates `config` and `ambient` and places the vehicle at the mission's
    /// start, at rest, level, with its rotors at the plant's hover speed.
    pub fn new(config: &ClosedLoopConfig, ambient: Ambient) -> Result<Self, ParamError> {
        Self::new_at(config, ambient, 0.0)
    }

    /// As [`ClosedLoop::new`], with the clock starting at `start_time_s`: the
    /// controller samples at `start + k T_s` and the mission starts then.
    pub fn new_at(config: &ClosedLoopConfig, ambient: Ambient, start_time_s: f64) -> Result<Self, ParamError> {
        crate::params::check_finite("start_time_s", start_time_s)?;
        check_positive("controller_period_s", config.controller_period_s)?;
        check_positive("integration_step_s", config.integration_step_s)?;
        config.mission.validate()?;
        let plant = Plant::new(config.vehicle.clone(), ambient)?;
        plant.balance().require_hover(config.vehicle.omega_max_rad_s)?;
        let controller = Controller::new(config.controller.clone())?;
        let mission = &config.mission;
        let state = PlantState::at_rest(
            Vector3::from(mission.start_m),
            mission.start_heading_rad,
            plant.hover_rotor_speed_rad_s(),
        );
        let controller = SampledController::new(
            controller,
            config.controller_period_s,
            start_time_s,
            mission.reference(0.0),
        );
        let mut cl = Self {
            plant,
            controller,
            timeline: Timeline::new(mission),
            h_s: config.integration_step_s,
            state,
            start_time_s,
            time_s: start_time_s,
            disturbance_force_g_n: Vector3::zeros(),
            disturbance_torque_b_n_m: Vector3::zeros(),
            heading: HeadingCmd::default(),
        };
        cl.sample_if_due();
        Ok(cl)
    }

    /// Current time, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    /// Current plant state.
    pub fn state(&self) -> &PlantState {
        &self.state
    }
    /// The plant model.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }
    /// The controller output applied now.
    pub fn held_output(&self) -> &ControllerOutput {
        self.controller.held_output()
    }
    /// The reference of the last controller sample.
    pub fn reference(&self) -> &Reference {
        self.controller.reference()
    }
    /// The sampled controller.
    pub fn controller(&self) -> &SampledController {
        &self.controller
    }

    /// Changes the plant's T and p from now on (the controller keeps its own).
    pub fn set_ambient(&mut self, ambient: Ambient) -> Result<(), ParamError> {
        self.plant.set_ambient(ambient)
    }

    /// Sets the external disturbance force (N, `S_G`) and torque (N m, `S_B`).
    pub fn set_disturbance(&mut self, force_g_n: Vector3<f64>, torque_b_n_m: Vector3<f64>) {
        self.disturbance_force_g_n = force_g_n;
        self.disturbance_torque_b_n_m = torque_b_n_m;
    }

    /// Runs the controller if the current time is a sample instant not yet
    /// taken; the sample's reference is that of its grid instant `t_k`.
    #[inline(always)]
    fn sample_if_due(&mut self) {
        if self.controller.is_due(self.time_s) {
            let t_k = self.controller.next_sample_time_s();
            let reference = self.timeline.reference(t_k - self.start_time_s);
            let y = Measurement {
                position_m: self.state.position(),
                velocity_m_s: self.state.velocity(),
                attitude: self.state.attitude_matrix(),
                body_rate_rad_s: self.state.body_rate(),
            };
            self.heading = self.heading.at(reference.heading_rad);
            let output = self.controller.evaluate_at_heading(&reference, &self.heading, &y);
            self.controller.commit(reference, output);
        }
    }

    /// Advances to `t_end_s` (>= now): the controller samples on its own grid,
    /// the plant integrates between samples with substeps of at most `h`.
    ///
    /// An end time that [`is_close`] to a sample instant *is* that instant:
    /// the loop ends on the grid, so that a caller's rounding of its
    /// communication points (`t + dt` an ulp off `k T_s`) never changes the
    /// trajectory. An end time that is close to now is a step of nothing.
    /// If the state stops being finite, the loop is left as it was at the
    /// call and the error says when that happened.
    pub fn advance_to(&mut self, t_end_s: f64) -> Result<(), SimError> {
        let t_end_s = self.controller.grid_instant_near(t_end_s).unwrap_or(t_end_s);
        if t_end_s < self.time_s && is_close(t_end_s, self.time_s) {
            return Ok(());
        }
        if !t_end_s.is_finite() || t_end_s < self.time_s {
            return Err(SimError::BadTime {
                requested_s: t_end_s,
                current_s: self.time_s,
            });
        }
        // A failure in the first segment changes nothing (`integrate_to` keeps
        // a new state only if it is finite, before it samples), so a call that
        // ends at the next sample instant needs no checkpoint to undo it.
        if self.ends_within_one_segment(t_end_s) {
            return self.integrate_to(t_end_s);
        }
        let checkpoint = self.checkpoint();
        let result = self.integrate_to(t_end_s);
        if result.is_err() {
            self.restore(checkpoint);
        }
        result
    }

    /// True if [`ClosedLoop::integrate_to`] reaches `t_end_s` in one segment:
    /// the next sample instant is not before it (up to rounding).
    fn ends_within_one_segment(&self, t_end_s: f64) -> bool {
        let next = self.controller.next_sample_time_s();
        if next < t_end_s { is_close(next, t_end_s) } else { true }
    }

    /// Takes over the dynamic state of `from` (plant state, clock, controller
    /// state, disturbances), keeping this loop's plant and controller as built
    /// from their parameters: for a loop rebuilt when a saved state is
    /// restored. Refuses a state that is not finite.
    pub fn adopt(&mut self, from: &ClosedLoop) -> Result<(), String> {
        let finite = from.state.is_finite()
            && from.time_s.is_finite()
            && from.disturbance_force_g_n.iter().all(|x| x.is_finite())
            && from.disturbance_torque_b_n_m.iter().all(|x| x.is_finite());
        if !finite {
            return Err("the saved closed-loop state is not finite".into());
        }
        if from.time_s < self.start_time_s {
            return Err(format!(
                "the saved time {} s is before the start {} s",
                from.time_s, self.start_time_s
            ));
        }
        let saved_samples = from.controller.grid().committed_samples();
        if !self
            .controller
            .grid()
            .with_committed_samples(saved_samples)
            .is_current_at(from.time_s)
        {
            return Err(format!(
                "the saved controller has {} samples, not those of the saved time {} s on its grid of {} s",
                saved_samples,
                crate::numerics::short(from.time_s),
                crate::numerics::short(self.controller.period_s())
            ));
        }
        self.controller.adopt(&from.controller)?;
        self.state = from.state;
        self.time_s = from.time_s;
        self.disturbance_force_g_n = from.disturbance_force_g_n;
        self.disturbance_torque_b_n_m = from.disturbance_torque_b_n_m;
        Ok(())
    }

    /// The start time of the run, s.
    pub fn start_time_s(&self) -> f64 {
        self.start_time_s
    }

    /// Everything that advancing changes (no heap: cheap to take every step).
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            state: self.state,
            time_s: self.time_s,
            controller: self.controller.clone(),
        }
    }

    /// Goes back to a checkpoint of this loop.
    pub fn restore(&mut self, checkpoint: Checkpoint) {
        self.state = checkpoint.state;
        self.time_s = checkpoint.time_s;
        self.controller = checkpoint.controller;
    }

    /// The segments and samples up to `t_end_s`: [`ClosedLoop::integrate_segments`]
    /// run through the instruction-set dispatch ([`crate::numerics::isa`]),
    /// this loop's one entry: the sampling, the bookkeeping, the plant's RK4
    /// and the controller's sample are all compiled into the copy for
    /// [`InstructionSet::preferred`] (the same bits on each).
    fn integrate_to(&mut self, t_end_s: f64) -> Result<(), SimError> {
        InstructionSet::run_preferred(Integrate {
            closed_loop: self,
            t_end_s,
        })
    }

    /// Integrates segment by segment to `t_end_s`, sampling where due; stops
    /// at the first segment whose end state is not finite, before taking it.
    /// Compiled for `isa`, the instruction set of its caller.
    #[inline(always)]
    fn integrate_segments(&mut self, isa: Supported, t_end_s: f64) -> Result<(), SimError> {
        while self.time_s < t_end_s {
            let next = self.controller.next_sample_time_s();
            let segment_end = if self.ends_within_one_segment(t_end_s) {
                t_end_s
            } else {
                next
            };
            let input = PlantInput {
                rotor_speed_cmd_rad_s: self.held_output().rotor_speed_cmd_rad_s,
                disturbance_force_g_n: self.disturbance_force_g_n,
                disturbance_torque_b_n_m: self.disturbance_torque_b_n_m,
            };
            let new_state = self
                .plant
                .advance_in(isa, &self.state, &input, segment_end - self.time_s, self.h_s);
            if !new_state.is_finite() {
                return Err(SimError::NonFinite { time_s: self.time_s });
            }
            self.state = new_state;
            self.time_s = segment_end;
            self.sample_if_due();
        }
        Ok(())
    }

    /// The current instant as a [`Sample`].
    pub fn sample(&self) -> Sample {
        let s = &self.state;
        Sample {
            time_s: self.time_s,
            position_m: s.position(),
            velocity_m_s: s.velocity(),
            euler: s.euler(),
            body_rate_rad_s: s.body_rate(),
            rotor_speed_rad_s: s.rotor_speeds(),
            rotor_speed_cmd_rad_s: self.held_output().rotor_speed_cmd_rad_s,
            force_cmd_g_n: self.held_output().force_cmd_g_n,
            force_magnitude_cmd_n: self.held_output().force_magnitude_cmd_n,
            torque_cmd_b_n_m: self.held_output().torque_cmd_b_n_m,
            reference_m: self.reference().position_m,
            lift_n: self.plant.lift_n(),
        }
    }

    /// Runs `config` at `ambient` from 0 to `duration_s`, recording every
    /// `output_interval_s` (the first sample at t = 0).
    pub fn simulate(
        config: &ClosedLoopConfig,
        ambient: Ambient,
        duration_s: f64,
        output_interval_s: f64,
    ) -> Result<History, SimError> {
        check_positive("output_interval_s", output_interval_s)?;
        check_positive("duration_s", duration_s)?;
        let mut cl = ClosedLoop::new(config, ambient)?;
        let n = (duration_s / output_interval_s * (1.0 - 1e-12)).ceil() as usize;
        let mut history = History {
            samples: Vec::with_capacity(n + 1),
        };
        history.samples.push(cl.sample());
        for i in 1..=n {
            cl.advance_to((i as f64 * output_interval_s).min(duration_s))?;
            history.samples.push(cl.sample());
        }
        Ok(history)
    }
}

/// The kernel of [`ClosedLoop::advance_to`]: its segments and samples.
struct Integrate<'a> {
    closed_loop: &'a mut ClosedLoop,
    t_end_s: f64,
}

impl Kernel for Integrate<'_> {
    type Output = Result<(), SimError>;
    #[inline(always)]
    fn run(self, isa: Supported) -> Result<(), SimError> {
        self.closed_loop.integrate_segments(isa, self.t_end_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What a failed `advance_to` must leave as it was.
    fn dynamic_state(cl: &ClosedLoop) -> (PlantState, f64, u64, ControllerOutput) {
        (
            cl.state,
            cl.time_s,
            cl.controller.grid().committed_samples(),
            *cl.held_output(),
        )
    }

    /// A loop that a huge disturbance torque (N m) makes diverge.
    fn diverging_loop() -> ClosedLoop {
        let mut cl = ClosedLoop::new(&ClosedLoopConfig::default(), Ambient::NOMINAL).unwrap();
        cl.set_disturbance(Vector3::zeros(), Vector3::new(1e6, 0.0, 0.0));
        cl
    }

    /// Advances `cl` by `step_s`; on failure asserts that the call left the
    /// loop as it was and returns the time of the last finite state.
    fn failed_advance(cl: &mut ClosedLoop, step_s: f64) -> Option<f64> {
        let before = dynamic_state(cl);
        match cl.advance_to(cl.time_s() + step_s) {
            Ok(()) => None,
            Err(SimError::NonFinite { time_s }) => {
                assert_eq!(dynamic_state(cl), before, "a failed call changed the loop");
                Some(time_s)
            }
            Err(e) => panic!("{e}"),
        }
    }

    #[test]
    fn a_failed_advance_leaves_the_loop_as_it_was() {
        // Calls of one segment each (no checkpoint is taken)...
        let mut cl = diverging_loop();
        let last_finite_s = (0..10_000)
            .find_map(|_| failed_advance(&mut cl, 1e-3))
            .expect("the loop diverges");
        assert!(last_finite_s >= 0.006, "diverged at once: {last_finite_s} s");
        // ...and one call of ten segments that fails in its sixth (the
        // checkpoint undoes the five before it).
        let mut cl = diverging_loop();
        cl.advance_to(last_finite_s - 0.005).unwrap();
        assert_eq!(failed_advance(&mut cl, 0.01), Some(last_finite_s));
    }
}
