//! N vehicles flown in lockstep, one per SIMD lane, the lane groups spread over
//! threads: the closed loop of [`super::ClosedLoop`] for a batch of ambient
//! conditions (docs/model.md section 7, Timing; section 2 for `T`, `p`).
//!
//! # The same trajectory as the scalar loop, bit for bit
//! The vehicles share everything but `(T, p)`: the parameters, the
//! controller (whose design model is its own nominal ambient), the mission and
//! so the reference, the sample grid and the RK4 substeps. What differs per
//! vehicle is in [`crate::physics::coefficients::DerivativeCoefficients`], the
//! state and the held command.
//! Each group of [`Ensemble::lanes_per_group`] vehicles runs the very code of
//! the scalar loop, instantiated with a lane type instead of `f64`:
//! [`crate::physics::plant::derivative_with`],
//! [`crate::physics::plant::advance_with`], [`crate::physics::HeldInput::new`],
//! [`Controller::evaluate_with`] (see [`crate::numerics::lanes`] for why
//! every lane then gets the scalar bits). The clock logic is [`SampleGrid`],
//! as in [`crate::control::SampledController`], and the segment logic below
//! is that of `ClosedLoop::advance_to`.
//!
//! # A vehicle that diverges
//! After every segment between samples each lane's new state is checked: a
//! lane whose state is no longer finite keeps its last finite state and its
//! last held command, is marked [`VehicleStatus::Diverged`] and stays so
//! (its lane is still computed, from the kept state, and thrown away). No
//! operation mixes lanes, so the others fly on with unchanged bits.
//!
//! # Instruction sets and the layout of the groups
//! The lane kernel is one entry of the crate's instruction-set dispatch
//! ([`crate::numerics::isa`]), compiled for the baseline, AVX2 with FMA and
//! AVX-512 F/DQ/VL. An ensemble starts with [`InstructionSet::preferred`];
//! any supported set can be chosen ([`Ensemble::set_instruction_set`]), and
//! every one gives the same bits. The groups are stored in the lane type the
//! kernel of their instruction set computes in, so the kernel flies them in
//! place: four vehicles per group in one AVX register each (`AvxLanes`) for
//! AVX2, eight in [`Lanes<8>`] (one AVX-512 register's width) for AVX-512,
//! and [`BASELINE_LANES`] in [`Lanes`] for the baseline. Choosing another
//! instruction set lays the groups out again once, every value carried over
//! bit for bit.
//!
//! # Files
//! - `mod.rs`: the [`Ensemble`], its layouts and its per-vehicle accessors.
//! - `lane_group.rs`: one group of vehicles in the lanes of one number type.
//! - `kernel.rs`: a chunk of lane groups flown to an end time (the dispatch entry).
//! - `threads.rs`: the chunks spread over threads.

mod kernel;
mod lane_group;
mod threads;

use crate::control::{Controller, ControllerOutput, Reference, SampleGrid, Timeline};
use crate::frames::Euler123;
use crate::numerics::is_close;
use crate::numerics::isa::{InstructionSet, Supported};
use crate::numerics::lanes::Lanes;
#[cfg(target_arch = "x86_64")]
use crate::numerics::lanes::avx::AvxLanes;
use crate::params::{Ambient, ParamError, VehicleParams, check_positive};
use crate::physics::{Plant, PlantState};
use crate::sim::{ClosedLoopConfig, History, Sample, SimError};
use kernel::{Clock, Shared, run_chunk, sample_if_due};
use lane_group::{KernelLanes, LaneGroup, Vehicle, output_arrays};
use nalgebra::{Vector3, Vector6};
use threads::{fly_on_threads, steps_in, threads_worth_starting};

/// Vehicles per lane group of the baseline kernel: four, as for AVX2 (two
/// SSE2 registers per value), where four lanes per group spilled fewer
/// registers than eight. `examples/ensemble_rate N baseline` measures it
/// (docs/performance.md, "The ensemble library").
pub const BASELINE_LANES: usize = 4;

/// The lane groups, each variant in the lane type the kernel of its
/// instruction set computes in.
#[derive(Debug, Clone)]
enum Layout {
    /// [`BASELINE_LANES`] vehicles per group, in plain arrays.
    Baseline(Vec<LaneGroup<Lanes<BASELINE_LANES>>>),
    /// Eight vehicles per group (one AVX-512 register of `f64`), in plain
    /// arrays that LLVM packs where it can.
    Avx512(Vec<LaneGroup<Lanes<8>>>),
    /// Four vehicles per group, one AVX register per value.
    #[cfg(target_arch = "x86_64")]
    Avx2(Vec<LaneGroup<AvxLanes>>),
}

/// `$body` with `$groups` bound to the groups of `$layout` (a `&Layout` or a
/// `&mut Layout`), whatever their lane type: compiled once per variant.
macro_rules! each_layout {
    ($layout:expr, $groups:ident => $body:expr) => {
        match $layout {
            Layout::Baseline($groups) => $body,
            Layout::Avx512($groups) => $body,
            #[cfg(target_arch = "x86_64")]
            Layout::Avx2($groups) => $body,
        }
    };
}

impl Layout {
    /// `vehicles` in groups of the lane type of `isa`'s kernel.
    fn new(isa: Supported, vehicles: &[Vehicle]) -> Self {
        match isa.get() {
            InstructionSet::Baseline => Self::Baseline(groups_of(vehicles, ())),
            InstructionSet::Avx512 => Self::Avx512(groups_of(vehicles, ())),
            #[cfg(target_arch = "x86_64")]
            InstructionSet::Avx2 => match isa.avx2() {
                Some(proof) => Self::Avx2(groups_of(vehicles, proof)),
                None => Self::Baseline(groups_of(vehicles, ())),
            },
            #[cfg(not(target_arch = "x86_64"))]
            InstructionSet::Avx2 => Self::Baseline(groups_of(vehicles, ())),
        }
    }

    /// The first `n` vehicles of the groups (the rest is padding).
    fn vehicles(&self, n: usize) -> Vec<Vehicle> {
        each_layout!(self, groups => (0..n).map(|i| {
            let (group, lane) = lane_of(groups, i);
            group.vehicle(lane)
        }).collect())
    }
}

/// `vehicles` in groups of `T::WIDTH`, the last one padded.
fn groups_of<T: KernelLanes>(vehicles: &[Vehicle], proof: T::Proof) -> Vec<LaneGroup<T>> {
    vehicles
        .chunks(T::WIDTH)
        .map(|chunk| LaneGroup::of(chunk, proof))
        .collect()
}

/// The group and the lane of `vehicle`.
fn lane_of<T: KernelLanes>(groups: &[LaneGroup<T>], vehicle: usize) -> (&LaneGroup<T>, usize) {
    (&groups[vehicle / T::WIDTH], vehicle % T::WIDTH)
}

/// The group and the lane of `vehicle`, to change.
fn lane_of_mut<T: KernelLanes>(groups: &mut [LaneGroup<T>], vehicle: usize) -> (&mut LaneGroup<T>, usize) {
    (&mut groups[vehicle / T::WIDTH], vehicle % T::WIDTH)
}

/// Vehicles per group of `groups`.
fn width_of<T: KernelLanes>(_groups: &[LaneGroup<T>]) -> usize {
    T::WIDTH
}

/// Vehicle `i`'s plant at `ambient`, refused (the error naming
/// `vehicle[i].`) if `Plant::new` refuses it or it cannot hover within its
/// rotor speed bound, as `ClosedLoop::new` refuses one vehicle.
fn plant_of(vehicle: &VehicleParams, i: usize, ambient: Ambient) -> Result<Plant, ParamError> {
    Plant::new(vehicle.clone(), ambient)
        .and_then(|p| p.balance().require_hover(vehicle.omega_max_rad_s).map(|_| p))
        .map_err(|e| ParamError::new(format!("vehicle[{i}].{}", e.name), e.value, e.reason))
}

/// Flies `groups` to `t_end_s` on at most `threads` threads.
fn advance_groups<T: KernelLanes>(
    isa: InstructionSet,
    groups: &mut [LaneGroup<T>],
    shared: &Shared,
    start: Clock,
    t_end_s: f64,
    threads: usize,
) -> Clock {
    let steps = steps_in(t_end_s - start.time_s, shared.h_s);
    let threads = threads_worth_starting(groups.len() * T::WIDTH, steps, threads);
    let per_thread = groups.len().div_ceil(threads);
    if per_thread >= groups.len() {
        // One chunk: flown on the caller's thread, no thread involved.
        run_chunk(isa, groups, shared, start, t_end_s)
    } else {
        fly_on_threads(isa, groups, per_thread, shared, start, t_end_s)
    }
}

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
    layout: Layout,
    /// The vehicle's parameters (Table 1), shared: what a new ambient is
    /// applied to ([`Ensemble::set_ambient`]).
    vehicle: VehicleParams,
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
            .map(|(i, ambient)| plant_of(&config.vehicle, i, *ambient))
            .collect::<Result<Vec<_>, _>>()?;
        let controller = Controller::new(config.controller.clone())?;
        let mission = &config.mission;
        let reference = mission.reference(0.0);
        let hover = output_arrays(&controller.hover_output(reference.heading_rad));
        let previous_cmd_rad_s = controller.previous_rotor_cmd_rad_s().data.0[0];
        let vehicles: Vec<Vehicle> = plants
            .iter()
            .map(|plant| Vehicle {
                coefficients: *plant.coefficients(),
                state: PlantState::at_rest(
                    Vector3::from(mission.start_m),
                    mission.start_heading_rad,
                    plant.hover_rotor_speed_rad_s(),
                )
                .vector
                .data
                .0[0],
                held: hover,
                previous_cmd_rad_s,
                diverged_at_s: f64::NAN,
            })
            .collect();
        let instruction_set = InstructionSet::preferred();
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
            layout: Layout::new(
                Supported::check(instruction_set).unwrap_or(Supported::BASELINE),
                &vehicles,
            ),
            vehicle: config.vehicle.clone(),
            ambients: ambients.to_vec(),
            lift_n: plants.iter().map(Plant::lift_n).collect(),
            instruction_set,
            threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        };
        // The first sample, at t = 0, as ClosedLoop::new takes it.
        let (start, shared) = (ensemble.clock, &ensemble.shared);
        let mut end = start;
        each_layout!(&mut ensemble.layout, groups => {
            for group in groups.iter_mut() {
                end = start;
                sample_if_due(group, shared, &mut end);
            }
        });
        ensemble.clock = end;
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
    /// Vehicles per lane group: 4 for the AVX2 kernel, 8 for AVX-512,
    /// [`BASELINE_LANES`] for the baseline (see the module documentation).
    pub fn lanes_per_group(&self) -> usize {
        each_layout!(&self.layout, groups => width_of(groups))
    }
    /// Number of lane groups, `ceil(N / lanes_per_group)`: the units of work
    /// of the kernel (a group costs what a full one costs, padding included).
    pub fn lane_groups(&self) -> usize {
        each_layout!(&self.layout, groups => groups.len())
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
    /// Runs the lane kernel compiled for `isa`; refuses one the processor
    /// lacks. The groups are laid out again in the lane type of `isa`'s
    /// kernel, here and once (every vehicle's values carried over bit for
    /// bit), not per step.
    pub fn set_instruction_set(&mut self, isa: InstructionSet) -> Result<(), String> {
        let Some(supported) = Supported::check(isa) else {
            return Err(format!("this processor cannot run the {} kernel", isa.name()));
        };
        if isa != self.instruction_set {
            self.layout = Layout::new(supported, &self.layout.vehicles(self.len()));
            self.instruction_set = isa;
        }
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

    /// Panics unless `vehicle < N`: what every per-vehicle accessor promises
    /// (the lanes after the last vehicle are padding, not vehicles).
    fn check_vehicle(&self, vehicle: usize) {
        assert!(
            vehicle < self.len(),
            "vehicle {vehicle} of an ensemble of {} vehicles",
            self.len()
        );
    }

    /// Vehicle `i`'s plant state. Panics if `i >= N`.
    pub fn state(&self, vehicle: usize) -> PlantState {
        self.check_vehicle(vehicle);
        each_layout!(&self.layout, groups => {
            let (group, lane) = lane_of(groups, vehicle);
            group.state_of(lane)
        })
    }

    /// Vehicle `i`'s held controller output. Panics if `i >= N`.
    pub fn held_output(&self, vehicle: usize) -> ControllerOutput {
        self.check_vehicle(vehicle);
        let h = each_layout!(&self.layout, groups => {
            let (group, lane) = lane_of(groups, vehicle);
            group.held_of(lane)
        });
        let [phi, theta, psi] = h.attitude_cmd_rad;
        ControllerOutput {
            rotor_speed_cmd_rad_s: Vector6::from(h.rotor_speed_cmd_rad_s),
            force_cmd_g_n: Vector3::from(h.force_cmd_g_n),
            force_magnitude_cmd_n: h.force_magnitude_cmd_n,
            torque_cmd_b_n_m: Vector3::from(h.torque_cmd_b_n_m),
            attitude_cmd: Euler123 { phi, theta, psi },
        }
    }

    /// Vehicle `i`'s status. Panics if `i >= N`.
    pub fn status(&self, vehicle: usize) -> VehicleStatus {
        self.check_vehicle(vehicle);
        let t = each_layout!(&self.layout, groups => {
            let (group, lane) = lane_of(groups, vehicle);
            group.diverged_at_s.lane(lane)
        });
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
        self.check_vehicle(vehicle);
        let values = state.vector.data.0[0];
        each_layout!(&mut self.layout, groups => {
            let (group, lane) = lane_of_mut(groups, vehicle);
            group.set_state(lane, &values);
        });
    }

    /// Sets vehicle `i`'s ambient: its plant constants recomputed at
    /// `ambient` as [`Ensemble::new`] computes them (densities, mass, lift,
    /// added mass, the inverse generalized mass: docs/model.md sections 2-6),
    /// and its lift. Its state, held output, remembered commands and status
    /// are kept, and no other vehicle changes. Refuses (changing nothing) an
    /// ambient that [`Ensemble::new`] refuses, the error named
    /// `vehicle[i].<name>`, and `i >= N` (named `vehicle`).
    pub fn set_ambient(&mut self, vehicle: usize, ambient: Ambient) -> Result<(), ParamError> {
        if vehicle >= self.len() {
            return Err(ParamError::new(
                "vehicle",
                vehicle as f64,
                format!("an ensemble of {} vehicles has no such vehicle", self.len()),
            ));
        }
        let plant = plant_of(&self.vehicle, vehicle, ambient)?;
        each_layout!(&mut self.layout, groups => {
            let (group, lane) = lane_of_mut(groups, vehicle);
            group.set_coefficients(lane, plant.coefficients());
        });
        self.lift_n[vehicle] = plant.lift_n();
        self.ambients[vehicle] = ambient;
        Ok(())
    }

    /// The shared sample grid, with the samples committed so far.
    pub fn grid(&self) -> SampleGrid {
        self.clock.grid
    }

    /// Vehicle `i`'s rotor commands of its last sample, which its next sample
    /// remembers (38), rad/s. Panics if `i >= N`.
    pub fn previous_rotor_cmd_rad_s(&self, vehicle: usize) -> [f64; 6] {
        self.check_vehicle(vehicle);
        each_layout!(&self.layout, groups => {
            let (group, lane) = lane_of(groups, vehicle);
            group.previous_cmd_rad_s.each_ref().map(|x| x.lane(lane))
        })
    }

    /// Replaces vehicle `i`'s held controller output. Panics if `i >= N`.
    pub fn set_held_output(&mut self, vehicle: usize, output: &ControllerOutput) {
        self.check_vehicle(vehicle);
        let output = output_arrays(output);
        each_layout!(&mut self.layout, groups => {
            let (group, lane) = lane_of_mut(groups, vehicle);
            group.set_held(lane, &output);
        });
    }

    /// Replaces vehicle `i`'s remembered rotor commands (38), rad/s. Panics if `i >= N`.
    pub fn set_previous_rotor_cmd_rad_s(&mut self, vehicle: usize, cmd_rad_s: [f64; 6]) {
        self.check_vehicle(vehicle);
        each_layout!(&mut self.layout, groups => {
            let (group, lane) = lane_of_mut(groups, vehicle);
            group.set_previous_cmd(lane, &cmd_rad_s);
        });
    }

    /// Sets vehicle `i`'s status: a diverged vehicle keeps its state from
    /// then on, a flying one advances. Panics if `i >= N`.
    pub fn set_status(&mut self, vehicle: usize, status: VehicleStatus) {
        self.check_vehicle(vehicle);
        let t = status.diverged_at_s().unwrap_or(f64::NAN);
        each_layout!(&mut self.layout, groups => {
            let (group, lane) = lane_of_mut(groups, vehicle);
            group.diverged_at_s.set_lane(lane, t);
        });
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
        let (shared, start, isa, threads) = (&self.shared, self.clock, self.instruction_set, self.threads);
        self.clock = each_layout!(&mut self.layout, groups => {
            advance_groups(isa, groups, shared, start, t_end_s, threads)
        });
        Ok(())
    }
}
