//! N vehicles flown in lockstep, one per SIMD lane, the lane groups spread over
//! threads: the closed loop of [`super::ClosedLoop`] for a batch of ambient
//! conditions (docs/model.md section 7, Timing; section 2 for `T`, `p`).
//!
//! # The same trajectory as the scalar loop, bit for bit
//! The vehicles share everything but `(T, p)`: the parameters, the
//! controller (whose design model is its own nominal ambient), the mission and
//! so the reference, the sample grid and the RK4 substeps. What differs per
//! vehicle is in [`DerivativeCoefficients`], the state and the held command.
//! Each group of [`LANES`] vehicles runs the very code of the scalar loop,
//! instantiated with [`Lanes`] instead of `f64`: [`crate::physics::plant::derivative_with`],
//! [`crate::physics::plant::advance_with`], [`crate::physics::HeldInput::new`],
//! [`Controller::evaluate_with`] (see
//! [`crate::numerics::lanes`] for why every lane then gets the scalar bits).
//! The clock logic is [`SampleGrid`], as in [`crate::control::SampledController`],
//! and the segment logic below is that of `ClosedLoop::advance_to`.
//!
//! # A vehicle that diverges
//! After every segment between samples each lane's new state is checked: a
//! lane whose state is no longer finite keeps its last finite state and its
//! last held command, is marked [`VehicleStatus::Diverged`] and stays so
//! (its lane is still computed, from the kept state, and thrown away). No
//! operation mixes lanes, so the others fly on with unchanged bits.
//!
//! # Instruction sets
//! The lane kernel is one entry of the crate's instruction-set dispatch
//! ([`crate::numerics::isa`]), compiled for the baseline, AVX2 with FMA and
//! AVX-512 F/DQ/VL. An ensemble starts with [`InstructionSet::preferred`];
//! any supported set can be chosen ([`Ensemble::set_instruction_set`]), and
//! every one gives the same bits. The AVX2 copy flies each group in the
//! packed `AvxLanes` of [`crate::numerics::lanes`], the others in the
//! stored [`Lanes`].
//!
//! # Files
//! - `mod.rs`: the [`Ensemble`] and its per-vehicle accessors.
//! - `lane_group.rs`: [`LANES`] vehicles in the lanes of one number type.
//! - `kernel.rs`: a chunk of lane groups flown to an end time (the dispatch entry).
//! - `threads.rs`: the chunks spread over threads.

mod kernel;
mod lane_group;
mod threads;

pub use lane_group::LANES;

use crate::control::{Controller, ControllerOutput, Reference, SampleGrid, Timeline};
use crate::frames::Euler123;
use crate::numerics::is_close;
use crate::numerics::isa::InstructionSet;
use crate::numerics::lanes::{Lanes, Real};
use crate::params::{Ambient, ParamError, check_positive};
use crate::physics::coefficients::DerivativeCoefficients;
use crate::physics::{Plant, PlantState};
use crate::sim::{ClosedLoopConfig, History, Sample, SimError};
use kernel::{Clock, Shared, run_chunk, sample_if_due};
use lane_group::{L, LaneGroup, splat_output};
use nalgebra::{Vector3, Vector6};
use threads::{fly_on_threads, steps_in, threads_worth_starting};

/// Whether a vehicle still flies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VehicleStatus {
    /// The state is finite and advancing.
    Flying,
    /// The state stopped being finite after this time (s); the vehicle keeps
    /// the state it had then.
    Diverged {
        /// Time of the last finite state, s.
        time_s: f64,
    },
}

impl VehicleStatus {
    /// The time of the last finite state of a diverged vehicle, s.
    pub fn diverged_at_s(self) -> Option<f64> {
        match self {
            VehicleStatus::Flying => None,
            VehicleStatus::Diverged { time_s } => Some(time_s),
        }
    }
}

/// N closed loops at N ambient conditions, advanced together.
#[derive(Debug, Clone)]
pub struct Ensemble {
    shared: Shared,
    clock: Clock,
    groups: Vec<LaneGroup>,
    ambients: Vec<Ambient>,
    lift_n: Vec<f64>,
    instruction_set: InstructionSet,
    threads: usize,
}

impl Ensemble {
    /// One vehicle per ambient, each placed as [`super::ClosedLoop::new`]
    /// places it (at the mission's start, at rest, level, rotors at its own
    /// hover speed), the clock at 0. Refuses an empty list and any ambient or
    /// configuration that `ClosedLoop::new` refuses (the error names the
    /// vehicle).
    pub fn new(config: &ClosedLoopConfig, ambients: &[Ambient]) -> Result<Self, ParamError> {
        Self::new_at(config, ambients, 0.0)
    }

    /// As [`Ensemble::new`], with the clock starting at `start_time_s`, as
    /// [`super::ClosedLoop::new_at`] starts one vehicle.
    pub fn new_at(config: &ClosedLoopConfig, ambients: &[Ambient], start_time_s: f64) -> Result<Self, ParamError> {
        crate::params::check_finite("start_time_s", start_time_s)?;
        if ambients.is_empty() {
            return Err(ParamError::new("N", 0.0, "an ensemble needs at least one vehicle"));
        }
        check_positive("controller_period_s", config.controller_period_s)?;
        check_positive("integration_step_s", config.integration_step_s)?;
        config.mission.validate()?;
        let plants = ambients
            .iter()
            .enumerate()
            .map(|(i, ambient)| {
                let plant = Plant::new(config.vehicle.clone(), *ambient)
                    .and_then(|p| p.balance().require_hover(config.vehicle.omega_max_rad_s).map(|_| p));
                plant.map_err(|e| ParamError::new(format!("vehicle[{i}].{}", e.name), e.value, e.reason))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let controller = Controller::new(config.controller.clone())?;
        let mission = &config.mission;
        let reference = mission.reference(0.0);
        let hover = controller.hover_output(reference.heading_rad);
        let groups = plants
            .chunks(LANES)
            .map(|chunk| {
                // Padding lanes fly a copy of the chunk's last vehicle.
                let plant = |lane: usize| &chunk[lane.min(chunk.len() - 1)];
                let coefficients = DerivativeCoefficients::gather(&std::array::from_fn(|l| *plant(l).coefficients()));
                let at_rest: [PlantState; LANES] = std::array::from_fn(|l| {
                    PlantState::at_rest(
                        Vector3::from(mission.start_m),
                        mission.start_heading_rad,
                        plant(l).hover_rotor_speed_rad_s(),
                    )
                });
                LaneGroup {
                    coefficients,
                    state: std::array::from_fn(|i| Lanes::from_fn(|l| at_rest[l].vector[i])),
                    held: splat_output(&hover),
                    previous_cmd_rad_s: controller.previous_rotor_cmd_rad_s().data.0[0].map(L::splat),
                    diverged_at_s: [f64::NAN; LANES],
                }
            })
            .collect();
        let mut ensemble = Self {
            shared: Shared {
                controller,
                timeline: Timeline::new(mission),
                h_s: config.integration_step_s,
                start_time_s,
            },
            clock: Clock {
                time_s: start_time_s,
                grid: SampleGrid::new(config.controller_period_s, start_time_s),
                reference,
            },
            groups,
            ambients: ambients.to_vec(),
            lift_n: plants.iter().map(Plant::lift_n).collect(),
            instruction_set: InstructionSet::preferred(),
            threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        };
        // The first sample, at t = 0, as ClosedLoop::new takes it.
        let start = ensemble.clock;
        for group in &mut ensemble.groups {
            let mut clock = start;
            sample_if_due(group, &ensemble.shared, &mut clock);
            ensemble.clock = clock;
        }
        Ok(ensemble)
    }

    /// Number of vehicles N.
    pub fn len(&self) -> usize {
        self.ambients.len()
    }
    /// Never true: an ensemble has at least one vehicle.
    pub fn is_empty(&self) -> bool {
        self.ambients.is_empty()
    }
    /// The start time of the run, s.
    pub fn start_time_s(&self) -> f64 {
        self.shared.start_time_s
    }
    /// Current time, s (shared by all vehicles).
    pub fn time_s(&self) -> f64 {
        self.clock.time_s
    }
    /// The ambient of each vehicle.
    pub fn ambients(&self) -> &[Ambient] {
        &self.ambients
    }
    /// The reference of the last controller sample (shared).
    pub fn reference(&self) -> &Reference {
        &self.clock.reference
    }
    /// The instruction set the lane kernel runs with.
    pub fn instruction_set(&self) -> InstructionSet {
        self.instruction_set
    }
    /// Runs the lane kernel compiled for `isa`; refuses one the processor lacks.
    pub fn set_instruction_set(&mut self, isa: InstructionSet) -> Result<(), String> {
        if !isa.is_supported() {
            return Err(format!("this processor cannot run the {} kernel", isa.name()));
        }
        self.instruction_set = isa;
        Ok(())
    }
    /// The most threads the lane groups are spread over (at most one per
    /// group, and a call of [`Self::advance_to`] too short to pay for a
    /// thread uses fewer: see `threads_worth_starting`).
    pub fn threads(&self) -> usize {
        self.threads
    }
    /// Spreads the lane groups over at most `threads` (>= 1) threads.
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.max(1);
    }

    fn lane(&self, vehicle: usize) -> (&LaneGroup, usize) {
        (&self.groups[vehicle / LANES], vehicle % LANES)
    }

    fn lane_mut(&mut self, vehicle: usize) -> (&mut LaneGroup, usize) {
        (&mut self.groups[vehicle / LANES], vehicle % LANES)
    }

    /// Vehicle `i`'s plant state. Panics if `i >= N`.
    pub fn state(&self, vehicle: usize) -> PlantState {
        let (group, lane) = self.lane(vehicle);
        group.state_of(lane)
    }

    /// Vehicle `i`'s held controller output. Panics if `i >= N`.
    pub fn held_output(&self, vehicle: usize) -> ControllerOutput {
        let (group, lane) = self.lane(vehicle);
        let h = &group.held;
        let at = |x: &L| x.lane(lane);
        let [phi, theta, psi] = h.attitude_cmd_rad.each_ref().map(at);
        ControllerOutput {
            rotor_speed_cmd_rad_s: Vector6::from(h.rotor_speed_cmd_rad_s.each_ref().map(at)),
            force_cmd_g_n: Vector3::from(h.force_cmd_g_n.each_ref().map(at)),
            force_magnitude_cmd_n: at(&h.force_magnitude_cmd_n),
            torque_cmd_b_n_m: Vector3::from(h.torque_cmd_b_n_m.each_ref().map(at)),
            attitude_cmd: Euler123 { phi, theta, psi },
        }
    }

    /// Vehicle `i`'s status. Panics if `i >= N`.
    pub fn status(&self, vehicle: usize) -> VehicleStatus {
        let (group, lane) = self.lane(vehicle);
        let t = group.diverged_at_s[lane];
        if t.is_nan() {
            VehicleStatus::Flying
        } else {
            VehicleStatus::Diverged { time_s: t }
        }
    }

    /// Vehicle `i`'s lift `F_b` (7), N. Panics if `i >= N`.
    pub fn lift_n(&self, vehicle: usize) -> f64 {
        self.lift_n[vehicle]
    }

    /// Replaces vehicle `i`'s plant state (a saved state restored, or a test
    /// forcing a divergence). Panics if `i >= N`.
    pub fn set_state(&mut self, vehicle: usize, state: &PlantState) {
        let (group, lane) = self.lane_mut(vehicle);
        for (x, value) in group.state.iter_mut().zip(state.vector.iter()) {
            x.0[lane] = *value;
        }
    }

    /// The shared sample grid, with the samples committed so far.
    pub fn grid(&self) -> SampleGrid {
        self.clock.grid
    }

    /// Vehicle `i`'s rotor commands of its last sample, which its next sample
    /// remembers (38), rad/s. Panics if `i >= N`.
    pub fn previous_rotor_cmd_rad_s(&self, vehicle: usize) -> [f64; 6] {
        let (group, lane) = self.lane(vehicle);
        group.previous_cmd_rad_s.map(|x| x.lane(lane))
    }

    /// Replaces vehicle `i`'s held controller output. Panics if `i >= N`.
    pub fn set_held_output(&mut self, vehicle: usize, output: &ControllerOutput) {
        let (group, lane) = self.lane_mut(vehicle);
        let h = &mut group.held;
        for (x, value) in h
            .rotor_speed_cmd_rad_s
            .iter_mut()
            .zip(output.rotor_speed_cmd_rad_s.iter())
        {
            x.0[lane] = *value;
        }
        for (x, value) in h.force_cmd_g_n.iter_mut().zip(output.force_cmd_g_n.iter()) {
            x.0[lane] = *value;
        }
        h.force_magnitude_cmd_n.0[lane] = output.force_magnitude_cmd_n;
        for (x, value) in h.torque_cmd_b_n_m.iter_mut().zip(output.torque_cmd_b_n_m.iter()) {
            x.0[lane] = *value;
        }
        for (x, value) in h.attitude_cmd_rad.iter_mut().zip(output.attitude_cmd.to_array()) {
            x.0[lane] = value;
        }
    }

    /// Replaces vehicle `i`'s remembered rotor commands (38), rad/s. Panics if `i >= N`.
    pub fn set_previous_rotor_cmd_rad_s(&mut self, vehicle: usize, cmd_rad_s: [f64; 6]) {
        let (group, lane) = self.lane_mut(vehicle);
        for (x, value) in group.previous_cmd_rad_s.iter_mut().zip(cmd_rad_s) {
            x.0[lane] = value;
        }
    }

    /// Sets vehicle `i`'s status: a diverged vehicle keeps its state from
    /// then on, a flying one advances. Panics if `i >= N`.
    pub fn set_status(&mut self, vehicle: usize, status: VehicleStatus) {
        let (group, lane) = self.lane_mut(vehicle);
        group.diverged_at_s[lane] = status.diverged_at_s().unwrap_or(f64::NAN);
    }

    /// Replaces the shared clock: the time (s), the sample grid with its
    /// committed samples, and the reference of the last sample. The caller
    /// keeps them consistent (the time on or after the grid's last sample,
    /// the grid of this ensemble's period and start): restoring a saved
    /// state checks that first.
    pub fn set_clock(&mut self, time_s: f64, grid: SampleGrid, reference: Reference) {
        self.clock = Clock {
            time_s,
            grid,
            reference,
        };
    }

    /// Vehicle `i` now, as [`super::ClosedLoop::sample`] records it.
    pub fn sample(&self, vehicle: usize) -> Sample {
        let s = self.state(vehicle);
        let held = self.held_output(vehicle);
        Sample {
            time_s: self.clock.time_s,
            position_m: s.position(),
            velocity_m_s: s.velocity(),
            euler: s.euler(),
            body_rate_rad_s: s.body_rate(),
            rotor_speed_rad_s: s.rotor_speeds(),
            rotor_speed_cmd_rad_s: held.rotor_speed_cmd_rad_s,
            force_cmd_g_n: held.force_cmd_g_n,
            force_magnitude_cmd_n: held.force_magnitude_cmd_n,
            torque_cmd_b_n_m: held.torque_cmd_b_n_m,
            reference_m: self.clock.reference.position_m,
            lift_n: self.lift_n[vehicle],
        }
    }

    /// Runs `config` at each ambient from 0 to `duration_s`, recording every
    /// vehicle every `output_interval_s` (the first sample at t = 0), as
    /// [`super::ClosedLoop::simulate`] records one. A vehicle that diverges is
    /// no error: its record holds its last finite state from then on (see
    /// [`Ensemble::status`] for when).
    pub fn simulate(
        config: &ClosedLoopConfig,
        ambients: &[Ambient],
        duration_s: f64,
        output_interval_s: f64,
    ) -> Result<Vec<History>, SimError> {
        check_positive("output_interval_s", output_interval_s)?;
        check_positive("duration_s", duration_s)?;
        let mut ensemble = Ensemble::new(config, ambients)?;
        let n = (duration_s / output_interval_s * (1.0 - 1e-12)).ceil() as usize;
        let mut histories = vec![
            History {
                samples: Vec::with_capacity(n + 1)
            };
            ensemble.len()
        ];
        let record = |e: &Ensemble, histories: &mut [History]| {
            for (i, h) in histories.iter_mut().enumerate() {
                h.samples.push(e.sample(i));
            }
        };
        record(&ensemble, &mut histories);
        for i in 1..=n {
            ensemble.advance_to((i as f64 * output_interval_s).min(duration_s))?;
            record(&ensemble, &mut histories);
        }
        Ok(histories)
    }

    /// Advances every vehicle to `t_end_s` (>= now), with the rules of
    /// [`super::ClosedLoop::advance_to`] for the end time. A vehicle that
    /// diverges stops (see the module documentation); that is no error.
    pub fn advance_to(&mut self, t_end_s: f64) -> Result<(), SimError> {
        let t_end_s = self.clock.grid.grid_instant_near(t_end_s).unwrap_or(t_end_s);
        if t_end_s < self.clock.time_s && is_close(t_end_s, self.clock.time_s) {
            return Ok(());
        }
        if !t_end_s.is_finite() || t_end_s < self.clock.time_s {
            return Err(SimError::BadTime {
                requested_s: t_end_s,
                current_s: self.clock.time_s,
            });
        }
        let (shared, start, isa) = (&self.shared, self.clock, self.instruction_set);
        let steps = steps_in(t_end_s - start.time_s, shared.h_s);
        let threads = threads_worth_starting(self.groups.len(), steps, self.threads);
        let per_thread = self.groups.len().div_ceil(threads);
        self.clock = if per_thread >= self.groups.len() {
            // One chunk: flown on the caller's thread, no thread involved.
            run_chunk(isa, &mut self.groups, shared, start, t_end_s)
        } else {
            fly_on_threads(isa, &mut self.groups, per_thread, shared, start, t_end_s)
        };
        Ok(())
    }
}
