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
//! [`advance_with`], [`HeldInput::new`], [`Controller::evaluate_with`] (see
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
//! The lane kernel is compiled three times, for baseline x86-64 (SSE2), AVX2
//! with FMA and AVX-512 (F, DQ, VL); [`InstructionSet::detected`] finds the
//! widest the processor has at run time, [`InstructionSet::preferred`] (the
//! default) the one measured fastest, and any supported one can be forced
//! ([`Ensemble::set_instruction_set`]). Rust does not fuse `a b + c` on its
//! own, so enabling FMA changes no result. The AVX2 kernel flies each group
//! in `AvxLanes` (the same lanes in AVX registers, every operation one packed
//! instruction: [`crate::numerics::lanes`]), converted from and back to the
//! stored [`Lanes`] bit for bit around each advance; the other kernels fly
//! [`Lanes`] as stored. On other architectures there is only the portable
//! kernel.

use crate::control::{
    Controller, ControllerOutput, ControllerOutputOf, MeasurementOf, Reference, SampleGrid, Timeline,
};
use crate::frames::{Euler123, attitude_rows};
use crate::numerics::is_close;
#[cfg(target_arch = "x86_64")]
use crate::numerics::lanes::avx::AvxLanes;
use crate::numerics::lanes::{Lanes, Real, array};
use crate::numerics::rk4::substeps;
use crate::params::{Ambient, ParamError, check_positive};
use crate::physics::coefficients::DerivativeCoefficients;
#[cfg(target_arch = "x86_64")]
use crate::physics::generalized_mass::BlockInverse;
use crate::physics::plant::{HeldDerivative, advance_with};
#[cfg(target_arch = "x86_64")]
use crate::physics::rotors::HexagonEfforts;
use crate::physics::{HeldInput, Plant, PlantState, STATE_DIM};
use crate::sim::{ClosedLoopConfig, History, Sample, SimError};
use nalgebra::{SVector, Vector3, Vector6};

/// Vehicles per lane group: one AVX-512 register of `f64` (two AVX2 ones).
pub const LANES: usize = 8;

/// The lane type of the ensemble.
type L = Lanes<LANES>;

/// The instruction set a lane kernel is compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InstructionSet {
    /// Baseline of the target (x86-64: SSE2).
    Baseline,
    /// AVX2 and FMA (4 `f64` per register).
    Avx2,
    /// AVX-512 F, DQ and VL (8 `f64` per register).
    Avx512,
}

impl InstructionSet {
    /// Every instruction set, narrowest first.
    pub const ALL: [InstructionSet; 3] = [Self::Baseline, Self::Avx2, Self::Avx512];

    /// True if this processor can run the kernel compiled for `self`.
    pub fn is_supported(self) -> bool {
        match self {
            Self::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"),
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => {
                is_x86_feature_detected!("avx512f")
                    && is_x86_feature_detected!("avx512dq")
                    && is_x86_feature_detected!("avx512vl")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The widest supported instruction set.
    pub fn detected() -> Self {
        Self::ALL
            .into_iter()
            .rev()
            .find(|isa| isa.is_supported())
            .unwrap_or(Self::Baseline)
    }

    /// The kernel an ensemble starts with: AVX2 if the processor has it, else
    /// the baseline. On the development machine (an AVX-512 processor, 2
    /// shared cores) the AVX-512 kernel ran 25-40 % slower than the AVX2 one
    /// in every measurement, so the widest set is not the default; it can be
    /// chosen with [`Ensemble::set_instruction_set`].
    pub fn preferred() -> Self {
        if Self::Avx2.is_supported() {
            Self::Avx2
        } else {
            Self::Baseline
        }
    }

    /// Every supported instruction set, narrowest first.
    pub fn supported() -> Vec<Self> {
        Self::ALL.into_iter().filter(|isa| isa.is_supported()).collect()
    }

    /// A short name: `baseline`, `avx2`, `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Baseline => "baseline",
            Self::Avx2 => "avx2",
            Self::Avx512 => "avx512",
        }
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

/// One vehicle's dynamic state in an [`EnsembleDynamics`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VehicleDynamics {
    /// The plant state vector (`STATE_DIM` values, the layout of [`PlantState`]).
    pub state: Vec<f64>,
    /// The controller output held now.
    pub held: ControllerOutput,
    /// The rotor commands the next sample remembers (38), rad/s.
    pub previous_cmd_rad_s: [f64; 6],
    /// `Some(t)`: stopped after `t` s (its state is the one it had then).
    pub diverged_at_s: Option<f64>,
}

impl VehicleDynamics {
    fn is_finite(&self) -> bool {
        let h = &self.held;
        self.state.iter().all(|x| x.is_finite())
            && h.rotor_speed_cmd_rad_s.iter().all(|x| x.is_finite())
            && h.force_cmd_g_n.iter().all(|x| x.is_finite())
            && h.force_magnitude_cmd_n.is_finite()
            && h.torque_cmd_b_n_m.iter().all(|x| x.is_finite())
            && h.attitude_cmd.to_array().iter().all(|x| x.is_finite())
            && self.previous_cmd_rad_s.iter().all(|x| x.is_finite())
            && self.diverged_at_s.is_none_or(f64::is_finite)
    }
}

/// What advancing an [`Ensemble`] changes: the shared clock and each
/// vehicle's [`VehicleDynamics`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EnsembleDynamics {
    /// Time, s.
    pub time_s: f64,
    /// The sample grid with the samples committed.
    pub grid: SampleGrid,
    /// The reference of the last sample.
    pub reference: Reference,
    /// Per vehicle.
    pub vehicles: Vec<VehicleDynamics>,
}

/// What every vehicle shares and what does not change while advancing.
#[derive(Debug, Clone)]
struct Shared {
    controller: Controller,
    timeline: Timeline,
    h_s: f64,
    start_time_s: f64,
}

/// The shared clock: time, sample grid, the reference of the held sample.
#[derive(Debug, Clone, Copy)]
struct Clock {
    time_s: f64,
    grid: SampleGrid,
    reference: Reference,
}

/// A number type a lane kernel runs on: [`Lanes`] (stored, and the kernels
/// for the baseline and AVX-512) or, in the AVX2 kernel, the packed
/// [`crate::numerics::lanes::avx::AvxLanes`]; both hold the same [`LANES`]
/// lanes, converted bit for bit.
trait KernelLanes: Real + std::fmt::Debug {
    /// The same lanes as [`Lanes`].
    fn to_lanes(self) -> L;
    /// The same lanes from [`Lanes`].
    fn from_lanes(x: L) -> Self;
}

impl KernelLanes for L {
    #[inline(always)]
    fn to_lanes(self) -> L {
        self
    }
    #[inline(always)]
    fn from_lanes(x: L) -> Self {
        x
    }
}

#[cfg(target_arch = "x86_64")]
impl KernelLanes for AvxLanes {
    #[inline(always)]
    fn to_lanes(self) -> L {
        AvxLanes::to_lanes(self)
    }
    #[inline(always)]
    fn from_lanes(x: L) -> Self {
        AvxLanes::from_lanes(x)
    }
}

/// [`LANES`] vehicles: their constants, states and controller memory, in the
/// lane type `T` ([`Lanes`] as stored; see [`KernelLanes`]).
#[derive(Debug, Clone)]
struct LaneGroup<T = L> {
    coefficients: DerivativeCoefficients<T>,
    state: [T; STATE_DIM],
    held: ControllerOutputOf<T>,
    previous_cmd_rad_s: [T; 6],
    /// NaN while flying, else the time of the last finite state, s.
    diverged_at_s: [f64; LANES],
}

impl<T: KernelLanes> LaneGroup<T> {
    /// The same group in the lane type `S`, every value bit for bit (for the
    /// packed AVX2 kernel, so only on x86-64).
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn convert<S: KernelLanes>(&self) -> LaneGroup<S> {
        let c = |x: &T| S::from_lanes(x.to_lanes());
        let k = &self.coefficients;
        let (e, m) = (&k.efforts, &k.inverse);
        let held = &self.held;
        LaneGroup {
            coefficients: DerivativeCoefficients {
                k_omega: c(&k.k_omega),
                omega_max_rad_s: c(&k.omega_max_rad_s),
                inverse_tau_omega_per_s: c(&k.inverse_tau_omega_per_s),
                efforts: HexagonEfforts {
                    thrust: c(&e.thrust),
                    half_arm: c(&e.half_arm),
                    arm: c(&e.arm),
                    pitch_arm: c(&e.pitch_arm),
                    yaw: c(&e.yaw),
                },
                rotor_inertia_kg_m2: c(&k.rotor_inertia_kg_m2),
                inertia_kg_m2: array(|i| c(&k.inertia_kg_m2[i])),
                net_lift_n: c(&k.net_lift_n),
                restoring_n_m: c(&k.restoring_n_m),
                m11: array(|i| c(&k.m11[i])),
                m12_01: c(&k.m12_01),
                m12_10: c(&k.m12_10),
                m21_01: c(&k.m21_01),
                m21_10: c(&k.m21_10),
                m22: array(|i| c(&k.m22[i])),
                inverse: BlockInverse {
                    surge_pitch: [array(|j| c(&m.surge_pitch[0][j])), array(|j| c(&m.surge_pitch[1][j]))],
                    sway_roll: [array(|j| c(&m.sway_roll[0][j])), array(|j| c(&m.sway_roll[1][j]))],
                    heave: c(&m.heave),
                    yaw: c(&m.yaw),
                },
            },
            state: array(|i| c(&self.state[i])),
            held: ControllerOutputOf {
                rotor_speed_cmd_rad_s: array(|i| c(&held.rotor_speed_cmd_rad_s[i])),
                force_cmd_g_n: array(|i| c(&held.force_cmd_g_n[i])),
                force_magnitude_cmd_n: c(&held.force_magnitude_cmd_n),
                torque_cmd_b_n_m: array(|i| c(&held.torque_cmd_b_n_m[i])),
                attitude_cmd_rad: array(|i| c(&held.attitude_cmd_rad[i])),
            },
            previous_cmd_rad_s: array(|i| c(&self.previous_cmd_rad_s[i])),
            diverged_at_s: self.diverged_at_s,
        }
    }
}

impl LaneGroup {
    /// Lane `lane`'s state.
    fn state_of(&self, lane: usize) -> PlantState {
        PlantState {
            vector: SVector::from(self.state.map(|x| x.lane(lane))),
        }
    }
}

impl<T: KernelLanes> LaneGroup<T> {
    /// The finite-state check, the keep of a diverged lane's last state, and
    /// the new state of the others.
    ///
    /// The check is packed, as [`PlantState::is_finite`]: `0 x` is a zero for
    /// a finite `x` and NaN for an infinite or NaN one, so the sum of `0 x`
    /// over the state is zero in exactly the lanes whose state is finite (a
    /// check: no result of the model is computed this way). When every lane flies and stays finite,
    /// the whole state is taken as it is; otherwise lane by lane.
    #[inline(always)]
    fn accept(&mut self, new_state: &[T; STATE_DIM], time_s: f64) {
        let poison = new_state
            .iter()
            .fold(T::splat(0.0), |sum, x| sum + T::splat(0.0) * *x)
            .to_lanes();
        let flying = self.diverged_at_s.map(f64::is_nan);
        let mut finite = [false; LANES];
        for (lane, finite) in finite.iter_mut().enumerate() {
            *finite = poison.lane(lane) == 0.0;
        }
        if flying == [true; LANES] && finite == [true; LANES] {
            self.state = *new_state;
            return;
        }
        let mut take = [false; LANES];
        for (lane, take) in take.iter_mut().enumerate() {
            if flying[lane] {
                if finite[lane] {
                    *take = true;
                } else {
                    self.diverged_at_s[lane] = time_s;
                }
            }
        }
        for (old, new) in self.state.iter_mut().zip(new_state) {
            *old = select(&take, new, old);
        }
    }

    /// Holds `output` in the lanes that fly (all of it when every lane flies).
    #[inline(always)]
    fn commit(&mut self, output: &ControllerOutputOf<T>) {
        let flying = self.diverged_at_s.map(f64::is_nan);
        let held = &mut self.held;
        if flying == [true; LANES] {
            *held = *output;
        } else {
            let pick = |new: &T, old: &T| select(&flying, new, old);
            held.rotor_speed_cmd_rad_s =
                array(|i| pick(&output.rotor_speed_cmd_rad_s[i], &held.rotor_speed_cmd_rad_s[i]));
            held.force_cmd_g_n = array(|i| pick(&output.force_cmd_g_n[i], &held.force_cmd_g_n[i]));
            held.force_magnitude_cmd_n = pick(&output.force_magnitude_cmd_n, &held.force_magnitude_cmd_n);
            held.torque_cmd_b_n_m = array(|i| pick(&output.torque_cmd_b_n_m[i], &held.torque_cmd_b_n_m[i]));
            held.attitude_cmd_rad = array(|i| pick(&output.attitude_cmd_rad[i], &held.attitude_cmd_rad[i]));
        }
        self.previous_cmd_rad_s = held.rotor_speed_cmd_rad_s;
    }
}

/// `new` in the lanes where `take`, `old` elsewhere.
#[inline(always)]
fn select<T: KernelLanes>(take: &[bool; LANES], new: &T, old: &T) -> T {
    let (new, old) = (new.to_lanes(), old.to_lanes());
    T::from_lanes(Lanes::from_fn(|i| if take[i] { new.lane(i) } else { old.lane(i) }))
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
        let group = &mut self.groups[vehicle / LANES];
        let lane = vehicle % LANES;
        for (x, value) in group.state.iter_mut().zip(state.vector.iter()) {
            x.0[lane] = *value;
        }
    }

    /// What advancing changed: the clock and every vehicle's state, held
    /// command and status (for a saved FMU state; everything else derives
    /// from the configuration and the ambients).
    pub fn dynamics(&self) -> EnsembleDynamics {
        EnsembleDynamics {
            time_s: self.clock.time_s,
            grid: self.clock.grid,
            reference: self.clock.reference,
            vehicles: (0..self.len()).map(|i| self.vehicle_dynamics(i)).collect(),
        }
    }

    /// Vehicle `i`'s part of [`Ensemble::dynamics`]. Panics if `i >= N`.
    pub fn vehicle_dynamics(&self, vehicle: usize) -> VehicleDynamics {
        let (group, lane) = self.lane(vehicle);
        VehicleDynamics {
            state: group.state.map(|x| x.lane(lane)).to_vec(),
            held: self.held_output(vehicle),
            previous_cmd_rad_s: group.previous_cmd_rad_s.map(|x| x.lane(lane)),
            diverged_at_s: self.status(vehicle).diverged_at_s(),
        }
    }

    /// Puts vehicle `i` back to `saved` (its state, held command, status).
    /// Panics if `i >= N`.
    pub fn restore_vehicle(&mut self, vehicle: usize, saved: &VehicleDynamics) {
        let group = &mut self.groups[vehicle / LANES];
        let lane = vehicle % LANES;
        for (x, value) in group.state.iter_mut().zip(&saved.state) {
            x.0[lane] = *value;
        }
        let h = &mut group.held;
        let out = &saved.held;
        for (x, value) in h.rotor_speed_cmd_rad_s.iter_mut().zip(out.rotor_speed_cmd_rad_s.iter()) {
            x.0[lane] = *value;
        }
        for (x, value) in h.force_cmd_g_n.iter_mut().zip(out.force_cmd_g_n.iter()) {
            x.0[lane] = *value;
        }
        h.force_magnitude_cmd_n.0[lane] = out.force_magnitude_cmd_n;
        for (x, value) in h.torque_cmd_b_n_m.iter_mut().zip(out.torque_cmd_b_n_m.iter()) {
            x.0[lane] = *value;
        }
        for (x, value) in h.attitude_cmd_rad.iter_mut().zip(out.attitude_cmd.to_array()) {
            x.0[lane] = value;
        }
        for (x, value) in group.previous_cmd_rad_s.iter_mut().zip(saved.previous_cmd_rad_s) {
            x.0[lane] = value;
        }
        group.diverged_at_s[lane] = saved.diverged_at_s.unwrap_or(f64::NAN);
    }

    /// Stops vehicle `i` at `kept` (its last good state and command), as if
    /// it had stopped being finite after `time_s`: a model that finds a
    /// vehicle outside its physical range stops it this way. Panics if `i >= N`.
    pub fn stop_vehicle(&mut self, vehicle: usize, kept: &VehicleDynamics, time_s: f64) {
        self.restore_vehicle(
            vehicle,
            &VehicleDynamics {
                diverged_at_s: Some(time_s),
                ..kept.clone()
            },
        );
    }

    /// Takes over `saved` (from an ensemble of the same configuration and
    /// ambients; checked: as many vehicles, finite, the same sample grid).
    pub fn adopt(&mut self, saved: &EnsembleDynamics) -> Result<(), String> {
        if saved.vehicles.len() != self.len() {
            return Err(format!(
                "the saved ensemble has {} vehicles, not N = {}",
                saved.vehicles.len(),
                self.len()
            ));
        }
        if !saved.time_s.is_finite() || saved.time_s < self.shared.start_time_s {
            return Err(format!(
                "the saved time {} s is not finite or before the start",
                saved.time_s
            ));
        }
        // The grid: the same period and first sample, at most one sample past the time.
        let period = self.clock.grid.period_s();
        let elapsed_samples = (saved.time_s - self.shared.start_time_s) / period;
        if saved.grid.committed_samples() as f64 > elapsed_samples + 2.0 {
            return Err("the saved sample count does not fit the saved time".into());
        }
        // Compared without counting the samples one by one (a forged count of
        // 1e18 would take centuries).
        let grid =
            SampleGrid::new(period, self.shared.start_time_s).with_committed_samples(saved.grid.committed_samples());
        if grid != saved.grid {
            return Err("the saved sample grid is not this ensemble's".into());
        }
        let reference_finite =
            saved.reference.position_m.iter().all(|x| x.is_finite()) && saved.reference.heading_rad.is_finite();
        if !reference_finite {
            return Err("the saved reference is not finite".into());
        }
        for (i, v) in saved.vehicles.iter().enumerate() {
            if v.state.len() != STATE_DIM || !v.is_finite() {
                return Err(format!("the saved state of vehicle {} is not a finite state", i + 1));
            }
        }
        for (i, v) in saved.vehicles.iter().enumerate() {
            self.restore_vehicle(i, v);
        }
        self.clock = Clock {
            time_s: saved.time_s,
            grid,
            reference: saved.reference,
        };
        Ok(())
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

/// The least work, in lane-group steps (one RK4 step of `h` of eight
/// vehicles with their controller samples), worth a thread of its own.
/// Measured on the 2-core development machine with
/// `examples/ensemble_fmu_rate` at 0.01 s communication steps (10 steps of
/// 1 ms per call): a second thread lost below about 80 group steps per call
/// (4 groups: 20 against 29.5 missions/s on one thread), broke even at 80
/// and won from 100 (10 groups: 34 against 29.6); 48 keeps every call that
/// loses on one thread.
const MIN_GROUP_STEPS_PER_THREAD: usize = 48;

/// RK4 steps of at most `h_s` in `span_s` (s), counted as the integrator
/// counts them ([`substeps`]: a span that is a multiple of `h_s` up to
/// rounding, such as 0.04 - 0.03 s in 1 ms steps, is not one step more).
fn steps_in(span_s: f64, h_s: f64) -> usize {
    usize::try_from(substeps(span_s, h_s).0).unwrap_or(usize::MAX)
}

/// How many of `threads` a call of `steps` steps of `groups` lane groups
/// uses: the threads get at least [`MIN_GROUP_STEPS_PER_THREAD`] of the work
/// each on average (the last chunk of groups may be smaller), and one thread
/// is always used. The result does not depend on it: each lane is
/// the scalar run, bit for bit, however the groups are shared out.
fn threads_worth_starting(groups: usize, steps: usize, threads: usize) -> usize {
    let work = groups.saturating_mul(steps);
    threads.min(work / MIN_GROUP_STEPS_PER_THREAD).max(1)
}

/// Flies `groups` in chunks of `per_thread`: the first on this thread, each
/// other on a thread of its own (or, if the system refuses a thread, on this
/// one afterwards); returns the clock at the end, which every chunk shares.
///
/// Why not `std::thread::scope`: it registers a thread-exit destructor of
/// the standard library on the *calling* thread (the master's) through a
/// pthread key, which does not keep this library loaded. A master that
/// frees the FMU (unloading the library) and later ends that thread, as
/// FMPy's `freeInstance` does in a Dask worker, then crashes at the thread's
/// exit. Threads started by [`std::thread::Builder::spawn_unchecked`] and
/// joined here leave no such destructor (tested through FMPy in a
/// subprocess: `tests/python/test_uq_study.py`).
#[allow(unsafe_code)] // starting threads that borrow: every one is joined before the borrows end
fn fly_on_threads(
    isa: InstructionSet,
    groups: &mut [LaneGroup],
    per_thread: usize,
    shared: &Shared,
    start: Clock,
    t_end_s: f64,
) -> Clock {
    let mut chunks = groups.chunks_mut(per_thread.max(1));
    let Some(first) = chunks.next() else { return start };
    // Each started thread takes its chunk out of its slot; a slot still full
    // after the joins is a chunk whose thread could not be started.
    let mut slots: Vec<Option<&mut [LaneGroup]>> = chunks.map(Some).collect();
    // Declared after `slots`, so dropped (joining every thread) before it,
    // on the normal path and when a panic unwinds through here alike.
    let mut running = JoinOnDrop(Vec::with_capacity(slots.len()));
    for slot in &mut slots {
        let job = move || slot.take().map(|chunk| run_chunk(isa, chunk, shared, start, t_end_s));
        // SAFETY: the thread borrows `slot`, `shared` and through the slot a
        // chunk of `groups`, all of which outlive this function; `running`
        // joins the thread before the function returns or unwinds, and
        // `slots` is not read again until every thread is joined.
        if let Ok(handle) = unsafe { std::thread::Builder::new().spawn_unchecked(job) } {
            running.0.push(handle);
        }
    }
    let clock = run_chunk(isa, first, shared, start, t_end_s);
    // One at a time out of `running`: if a thread panicked, the others are
    // still in it and joined by its drop while the panic goes on.
    while let Some(handle) = running.0.pop() {
        if let Err(panic) = handle.join() {
            std::panic::resume_unwind(panic);
        }
    }
    for chunk in slots.into_iter().flatten() {
        run_chunk(isa, chunk, shared, start, t_end_s);
    }
    clock
}

/// Joins every thread it holds when dropped.
struct JoinOnDrop<T>(Vec<std::thread::JoinHandle<T>>);

impl<T> Drop for JoinOnDrop<T> {
    fn drop(&mut self) {
        for handle in self.0.drain(..) {
            let _finished_or_panicked = handle.join();
        }
    }
}

/// The controller output that every lane holds.
fn splat_output(out: &ControllerOutput) -> ControllerOutputOf<L> {
    ControllerOutputOf {
        rotor_speed_cmd_rad_s: out.rotor_speed_cmd_rad_s.data.0[0].map(L::splat),
        force_cmd_g_n: out.force_cmd_g_n.data.0[0].map(L::splat),
        force_magnitude_cmd_n: L::splat(out.force_magnitude_cmd_n),
        torque_cmd_b_n_m: out.torque_cmd_b_n_m.data.0[0].map(L::splat),
        attitude_cmd_rad: out.attitude_cmd.to_array().map(L::splat),
    }
}

/// Advances `groups` from `start` to `t_end_s` with the kernel compiled for
/// `isa` (which the caller checked is supported); returns the clock at the end.
#[allow(unsafe_code)] // calling a `target_feature` function: the one unsafe step of the dispatch
fn run_chunk(isa: InstructionSet, groups: &mut [LaneGroup], shared: &Shared, start: Clock, t_end_s: f64) -> Clock {
    match isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `Ensemble::set_instruction_set` and `InstructionSet::detected`
        // only select an instruction set that `is_supported` found.
        InstructionSet::Avx512 => unsafe { run_chunk_avx512(groups, shared, start, t_end_s) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above.
        InstructionSet::Avx2 => unsafe { run_chunk_avx2(groups, shared, start, t_end_s) },
        _ => run_chunk_portable(groups, shared, start, t_end_s),
    }
}

/// The kernel for AVX-512 F/DQ/VL.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,fma")]
fn run_chunk_avx512(groups: &mut [LaneGroup], shared: &Shared, start: Clock, t_end_s: f64) -> Clock {
    integrate_chunk(groups, shared, start, t_end_s)
}

/// The kernel for AVX2 with FMA: each group converted to the packed
/// [`AvxLanes`] (every operation one AVX instruction per four lanes, see
/// its documentation), flown, and converted back, bit for bit.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn run_chunk_avx2(groups: &mut [LaneGroup], shared: &Shared, start: Clock, t_end_s: f64) -> Clock {
    let mut clock = start;
    for group in groups {
        clock = start;
        let mut packed: LaneGroup<AvxLanes> = group.convert();
        integrate_group(&mut packed, shared, &mut clock, t_end_s);
        *group = packed.convert();
    }
    clock
}

/// The kernel for the target's baseline.
fn run_chunk_portable(groups: &mut [LaneGroup], shared: &Shared, start: Clock, t_end_s: f64) -> Clock {
    integrate_chunk(groups, shared, start, t_end_s)
}

/// Each group from `start` to `t_end_s`; all of them end on the same clock.
#[inline(always)]
fn integrate_chunk(groups: &mut [LaneGroup], shared: &Shared, start: Clock, t_end_s: f64) -> Clock {
    let mut clock = start;
    for group in groups {
        clock = start;
        integrate_group(group, shared, &mut clock, t_end_s);
    }
    clock
}

/// `ClosedLoop::integrate_to` for a lane group: segments between samples,
/// each advanced with RK4 under the held commands, then the sample if due.
#[inline(always)]
fn integrate_group<T: KernelLanes>(group: &mut LaneGroup<T>, shared: &Shared, clock: &mut Clock, t_end_s: f64) {
    let no_disturbance = [T::splat(0.0); 3];
    while clock.time_s < t_end_s {
        let next = clock.grid.next_sample_time_s();
        let segment_end = if next < t_end_s && !is_close(next, t_end_s) {
            next
        } else {
            t_end_s
        };
        let held = HeldInput::new(
            &group.coefficients,
            &group.held.rotor_speed_cmd_rad_s,
            &no_disturbance,
            &no_disturbance,
        );
        let derivative = HeldDerivative {
            coefficients: &group.coefficients,
            input: &held,
        };
        let new_state = advance_with(&group.state, segment_end - clock.time_s, shared.h_s, &derivative);
        group.accept(&new_state, clock.time_s);
        clock.time_s = segment_end;
        sample_if_due(group, shared, clock);
    }
}

/// `ClosedLoop::sample_if_due` for a lane group.
#[inline(always)]
fn sample_if_due<T: KernelLanes>(group: &mut LaneGroup<T>, shared: &Shared, clock: &mut Clock) {
    if clock.grid.is_due(clock.time_s) {
        let t_k = clock.grid.next_sample_time_s();
        let reference = shared.timeline.reference(t_k - shared.start_time_s);
        let x = &group.state;
        let y = MeasurementOf {
            position_m: [x[0], x[1], x[2]],
            velocity_m_s: [x[3], x[4], x[5]],
            attitude_rows: attitude_rows(&[x[6], x[7], x[8], x[9]]),
            body_rate_rad_s: [x[10], x[11], x[12]],
        };
        let output = shared
            .controller
            .evaluate_with(&reference, &y, &group.previous_cmd_rad_s);
        group.commit(&output);
        clock.grid.commit();
        clock.reference = reference;
    }
}

#[cfg(test)]
mod tests {
    use super::{MIN_GROUP_STEPS_PER_THREAD, steps_in, threads_worth_starting};

    #[test]
    fn a_call_spanning_ten_grid_steps_counts_ten_whatever_the_rounding() {
        // The grid instants k ms of a 150 s mission at 0.01 s calls: the raw
        // quotient is 10.000000000000002 for almost half of them.
        for k in 0..15_000 {
            let (from, to) = (f64::from(k) * 1e-3, f64::from(k + 10) * 1e-3);
            assert_eq!(steps_in(to - from, 1e-3), 10, "from {from} s");
        }
        assert_eq!(steps_in(0.0105, 1e-3), 11);
        assert_eq!(steps_in(f64::MAX, 1e-3), usize::MAX);
    }

    #[test]
    fn a_call_too_short_for_two_threads_stays_on_one() {
        // 0.01 s of 1 ms steps for 32 vehicles: 4 groups x 10 steps.
        assert_eq!(threads_worth_starting(4, 10, 2), 1);
        assert_eq!(threads_worth_starting(0, 0, 4), 1);
        assert_eq!(threads_worth_starting(100, 0, 4), 1);
    }

    #[test]
    fn a_long_call_uses_every_thread_and_saturates() {
        assert_eq!(threads_worth_starting(10, 10, 2), 2);
        assert_eq!(threads_worth_starting(3, 300, 5), 5);
        assert_eq!(threads_worth_starting(usize::MAX, usize::MAX, 7), 7);
    }

    #[test]
    fn the_threads_started_get_the_least_work_on_average_and_no_more_are_left_idle() {
        for groups in 0..24 {
            for steps in 0..120 {
                for threads in 1..9 {
                    let used = threads_worth_starting(groups, steps, threads);
                    let work = groups * steps;
                    assert!((1..=threads).contains(&used));
                    if used > 1 {
                        assert!(work / used >= MIN_GROUP_STEPS_PER_THREAD);
                    }
                    if used < threads {
                        assert!(work < (used + 1) * MIN_GROUP_STEPS_PER_THREAD);
                    }
                }
            }
        }
    }
}
