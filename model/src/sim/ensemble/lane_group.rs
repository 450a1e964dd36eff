//! A lane group: [`KernelLanes::WIDTH`] vehicles of the ensemble in the lanes
//! of one number type, their constants, states and controller memory, stored
//! in the type the kernel computes in (no conversion per step or per call);
//! one lane read and written as plain numbers (the per-vehicle accessors, the
//! re-layout for another instruction set); and the per-lane keep of a
//! diverged vehicle.

use crate::control::{ControllerOutput, ControllerOutputOf};
use crate::numerics::isa::{InstructionSet, Kernel};
#[cfg(target_arch = "x86_64")]
use crate::numerics::lanes::avx::{self, AvxLanes};
use crate::numerics::lanes::{Lanes, Real, array};
use crate::physics::coefficients::DerivativeCoefficients;
use crate::physics::generalized_mass::BlockInverse;
use crate::physics::rotors::HexagonEfforts;
use crate::physics::{PlantState, STATE_DIM};
use nalgebra::SVector;

/// A number type the lane groups are stored and flown in: [`Lanes`] (the
/// baseline and AVX-512 kernels) or, for the AVX2 kernel, the packed
/// [`AvxLanes`]. Lane `i` of a value is vehicle `i` of its group.
pub(super) trait KernelLanes: Real + std::fmt::Debug + Send + Sync {
    /// Lanes per value: vehicles per group.
    const WIDTH: usize;
    /// What making a value from numbers needs: nothing for [`Lanes`], the
    /// proof that the processor has AVX2 for [`AvxLanes`].
    type Proof: Copy;
    /// The lanes `f(0), ..., f(WIDTH - 1)`.
    fn from_fn(proof: Self::Proof, f: impl FnMut(usize) -> f64) -> Self;
    /// Lane `i` (< `WIDTH`).
    fn lane(&self, i: usize) -> f64;
    /// Lane `i` (< `WIDTH`) replaced by `x`.
    fn set_lane(&mut self, i: usize, x: f64);
    /// Bit `i` set where lane `i` is `== 0.0` (NaN is not).
    fn zero_mask(self) -> u32;
    /// Bit `i` set where lane `i` is NaN.
    fn nan_mask(self) -> u32;
    /// Runs `kernel` (a computation on groups of this lane type) in the one
    /// copy of the dispatch this type is laid out for, so that no other copy
    /// of it is compiled: the AVX2 copy for [`AvxLanes`], the AVX-512 or the
    /// baseline copy (as `isa` says) for [`Lanes`].
    ///
    /// # Safety
    /// A group of this lane type exists, made by [`LaneGroup::of`] with the
    /// type's [`KernelLanes::Proof`] (for [`AvxLanes`]: the processor has AVX2).
    #[allow(unsafe_code)] // the contract of the AVX2 lane type's dispatch
    unsafe fn dispatch<K: Kernel>(isa: InstructionSet, kernel: K) -> K::Output;
    /// `new` in the lanes whose bit is set in `take`, `self` elsewhere.
    #[inline(always)]
    fn select(self, take: u32, new: Self) -> Self {
        let mut out = self;
        for i in 0..Self::WIDTH {
            if take & (1 << i) != 0 {
                out.set_lane(i, new.lane(i));
            }
        }
        out
    }
}

impl<const W: usize> KernelLanes for Lanes<W> {
    const WIDTH: usize = W;
    type Proof = ();
    #[allow(unsafe_code)] // the trait's contract; nothing here relies on it
    #[inline(always)]
    unsafe fn dispatch<K: Kernel>(isa: InstructionSet, kernel: K) -> K::Output {
        isa.run_without_avx2(kernel)
    }
    #[inline(always)]
    fn from_fn((): (), f: impl FnMut(usize) -> f64) -> Self {
        Lanes::from_fn(f)
    }
    #[inline(always)]
    fn lane(&self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn set_lane(&mut self, i: usize, x: f64) {
        self.0[i] = x;
    }
    #[inline(always)]
    fn zero_mask(self) -> u32 {
        (0..W).filter(|&i| self.0[i] == 0.0).fold(0, |mask, i| mask | 1 << i)
    }
    #[inline(always)]
    fn nan_mask(self) -> u32 {
        (0..W).filter(|&i| self.0[i].is_nan()).fold(0, |mask, i| mask | 1 << i)
    }
}

#[cfg(target_arch = "x86_64")]
impl KernelLanes for AvxLanes {
    const WIDTH: usize = avx::WIDTH;
    type Proof = avx::Avx2;
    #[allow(unsafe_code)] // the AVX2 copy, which the caller's groups prove may run
    #[inline(always)]
    unsafe fn dispatch<K: Kernel>(_isa: InstructionSet, kernel: K) -> K::Output {
        // SAFETY: a group of AvxLanes exists (the caller's guarantee), made
        // with an `Avx2`, which exists only where the processor has AVX2 and FMA.
        unsafe { InstructionSet::run_avx2(kernel) }
    }
    #[inline(always)]
    fn from_fn(proof: avx::Avx2, mut f: impl FnMut(usize) -> f64) -> Self {
        AvxLanes::from_array([f(0), f(1), f(2), f(3)], proof)
    }
    #[inline(always)]
    fn lane(&self, i: usize) -> f64 {
        AvxLanes::lane(*self, i)
    }
    #[inline(always)]
    fn set_lane(&mut self, i: usize, x: f64) {
        AvxLanes::set_lane(self, i, x);
    }
    #[inline(always)]
    fn zero_mask(self) -> u32 {
        AvxLanes::zero_mask(self)
    }
    #[inline(always)]
    fn nan_mask(self) -> u32 {
        AvxLanes::nan_mask(self)
    }
}

/// [`KernelLanes::WIDTH`] vehicles: their constants, states and controller
/// memory, in the lane type `T`.
#[derive(Debug, Clone)]
pub(super) struct LaneGroup<T> {
    pub(super) coefficients: DerivativeCoefficients<T>,
    pub(super) state: [T; STATE_DIM],
    pub(super) held: ControllerOutputOf<T>,
    pub(super) previous_cmd_rad_s: [T; 6],
    /// NaN in the lanes that fly, else the time of the last finite state, s.
    pub(super) diverged_at_s: T,
}

/// One vehicle of a group as plain numbers: what a lane holds.
#[derive(Debug, Clone, Copy)]
pub(super) struct Vehicle {
    pub(super) coefficients: DerivativeCoefficients,
    pub(super) state: [f64; STATE_DIM],
    pub(super) held: ControllerOutputOf<f64>,
    pub(super) previous_cmd_rad_s: [f64; 6],
    /// NaN while flying, else the time of the last finite state, s.
    pub(super) diverged_at_s: f64,
}

impl<T: KernelLanes> LaneGroup<T> {
    /// `vehicles` (1 to `WIDTH` of them) in the lanes of one group; the
    /// lanes after the last vehicle (padding) fly a copy of it.
    pub(super) fn of(vehicles: &[Vehicle], proof: T::Proof) -> Self {
        assert!(
            (1..=T::WIDTH).contains(&vehicles.len()),
            "a group of {} vehicles",
            vehicles.len()
        );
        let vehicle = |lane: usize| &vehicles[lane.min(vehicles.len() - 1)];
        let gather = |get: &dyn Fn(&Vehicle) -> f64| T::from_fn(proof, |lane| get(vehicle(lane)));
        let first = vehicle(0);
        LaneGroup {
            coefficients: zip_coefficients(&first.coefficients, &first.coefficients, |_, _, field| {
                gather(&|v| field(&v.coefficients))
            }),
            state: array(|i| gather(&|v| v.state[i])),
            held: zip_output(&first.held, &first.held, |_, _, field| gather(&|v| field(&v.held))),
            previous_cmd_rad_s: array(|i| gather(&|v| v.previous_cmd_rad_s[i])),
            diverged_at_s: gather(&|v| v.diverged_at_s),
        }
    }

    /// Lane `lane` as plain numbers.
    pub(super) fn vehicle(&self, lane: usize) -> Vehicle {
        let at = |x: &T| x.lane(lane);
        Vehicle {
            coefficients: zip_coefficients(&self.coefficients, &self.coefficients, |x, _, _| at(x)),
            state: self.state.each_ref().map(at),
            held: self.held_of(lane),
            previous_cmd_rad_s: self.previous_cmd_rad_s.each_ref().map(at),
            diverged_at_s: at(&self.diverged_at_s),
        }
    }

    /// Lane `lane`'s state.
    pub(super) fn state_of(&self, lane: usize) -> PlantState {
        PlantState {
            vector: SVector::from(self.state.each_ref().map(|x| x.lane(lane))),
        }
    }

    /// Lane `lane`'s held controller output, as the controller's arrays.
    pub(super) fn held_of(&self, lane: usize) -> ControllerOutputOf<f64> {
        zip_output(&self.held, &self.held, |x, _, _| x.lane(lane))
    }

    /// Replaces lane `lane`'s state.
    pub(super) fn set_state(&mut self, lane: usize, state: &[f64; STATE_DIM]) {
        for (x, value) in self.state.iter_mut().zip(state) {
            x.set_lane(lane, *value);
        }
    }

    /// Replaces lane `lane`'s held controller output.
    pub(super) fn set_held(&mut self, lane: usize, output: &ControllerOutputOf<f64>) {
        self.held = zip_output(&self.held, output, |x, value, _| with_lane(*x, lane, *value));
    }

    /// Replaces lane `lane`'s remembered rotor commands (38), rad/s.
    pub(super) fn set_previous_cmd(&mut self, lane: usize, cmd_rad_s: &[f64; 6]) {
        for (x, value) in self.previous_cmd_rad_s.iter_mut().zip(cmd_rad_s) {
            x.set_lane(lane, *value);
        }
    }

    /// Replaces lane `lane`'s derivative constants (a new ambient).
    pub(super) fn set_coefficients(&mut self, lane: usize, coefficients: &DerivativeCoefficients) {
        self.coefficients = zip_coefficients(&self.coefficients, coefficients, |x, value, _| {
            with_lane(*x, lane, *value)
        });
    }
}

/// `x` with lane `lane` replaced by `value`.
fn with_lane<T: KernelLanes>(mut x: T, lane: usize, value: f64) -> T {
    x.set_lane(lane, value);
    x
}

/// Reads one field of the plain-number form of a struct.
type Field<'a, S> = &'a dyn Fn(&S) -> f64;

/// The constants `f(a.k, b.k, k)` for every field `k` of the derivative's
/// constants (`k` reads that field of the plain-number form).
fn zip_coefficients<A, B, C>(
    a: &DerivativeCoefficients<A>,
    b: &DerivativeCoefficients<B>,
    mut f: impl FnMut(&A, &B, Field<DerivativeCoefficients>) -> C,
) -> DerivativeCoefficients<C> {
    let (ea, eb, ma, mb) = (&a.efforts, &b.efforts, &a.inverse, &b.inverse);
    DerivativeCoefficients {
        k_omega: f(&a.k_omega, &b.k_omega, &|k| k.k_omega),
        omega_max_rad_s: f(&a.omega_max_rad_s, &b.omega_max_rad_s, &|k| k.omega_max_rad_s),
        inverse_tau_omega_per_s: f(&a.inverse_tau_omega_per_s, &b.inverse_tau_omega_per_s, &|k| {
            k.inverse_tau_omega_per_s
        }),
        efforts: HexagonEfforts {
            thrust: f(&ea.thrust, &eb.thrust, &|k| k.efforts.thrust),
            half_arm: f(&ea.half_arm, &eb.half_arm, &|k| k.efforts.half_arm),
            arm: f(&ea.arm, &eb.arm, &|k| k.efforts.arm),
            pitch_arm: f(&ea.pitch_arm, &eb.pitch_arm, &|k| k.efforts.pitch_arm),
            yaw: f(&ea.yaw, &eb.yaw, &|k| k.efforts.yaw),
        },
        rotor_inertia_kg_m2: f(&a.rotor_inertia_kg_m2, &b.rotor_inertia_kg_m2, &|k| {
            k.rotor_inertia_kg_m2
        }),
        inertia_kg_m2: [
            f(&a.inertia_kg_m2[0], &b.inertia_kg_m2[0], &|k| k.inertia_kg_m2[0]),
            f(&a.inertia_kg_m2[1], &b.inertia_kg_m2[1], &|k| k.inertia_kg_m2[1]),
            f(&a.inertia_kg_m2[2], &b.inertia_kg_m2[2], &|k| k.inertia_kg_m2[2]),
        ],
        net_lift_n: f(&a.net_lift_n, &b.net_lift_n, &|k| k.net_lift_n),
        restoring_n_m: f(&a.restoring_n_m, &b.restoring_n_m, &|k| k.restoring_n_m),
        m11: [
            f(&a.m11[0], &b.m11[0], &|k| k.m11[0]),
            f(&a.m11[1], &b.m11[1], &|k| k.m11[1]),
            f(&a.m11[2], &b.m11[2], &|k| k.m11[2]),
        ],
        m12_01: f(&a.m12_01, &b.m12_01, &|k| k.m12_01),
        m12_10: f(&a.m12_10, &b.m12_10, &|k| k.m12_10),
        m21_01: f(&a.m21_01, &b.m21_01, &|k| k.m21_01),
        m21_10: f(&a.m21_10, &b.m21_10, &|k| k.m21_10),
        m22: [
            f(&a.m22[0], &b.m22[0], &|k| k.m22[0]),
            f(&a.m22[1], &b.m22[1], &|k| k.m22[1]),
        ],
        inverse: BlockInverse {
            surge_pitch: [
                [
                    f(&ma.surge_pitch[0][0], &mb.surge_pitch[0][0], &|k| {
                        k.inverse.surge_pitch[0][0]
                    }),
                    f(&ma.surge_pitch[0][1], &mb.surge_pitch[0][1], &|k| {
                        k.inverse.surge_pitch[0][1]
                    }),
                ],
                [
                    f(&ma.surge_pitch[1][0], &mb.surge_pitch[1][0], &|k| {
                        k.inverse.surge_pitch[1][0]
                    }),
                    f(&ma.surge_pitch[1][1], &mb.surge_pitch[1][1], &|k| {
                        k.inverse.surge_pitch[1][1]
                    }),
                ],
            ],
            sway_roll: [
                [
                    f(&ma.sway_roll[0][0], &mb.sway_roll[0][0], &|k| k.inverse.sway_roll[0][0]),
                    f(&ma.sway_roll[0][1], &mb.sway_roll[0][1], &|k| k.inverse.sway_roll[0][1]),
                ],
                [
                    f(&ma.sway_roll[1][0], &mb.sway_roll[1][0], &|k| k.inverse.sway_roll[1][0]),
                    f(&ma.sway_roll[1][1], &mb.sway_roll[1][1], &|k| k.inverse.sway_roll[1][1]),
                ],
            ],
            heave: f(&ma.heave, &mb.heave, &|k| k.inverse.heave),
            yaw: f(&ma.yaw, &mb.yaw, &|k| k.inverse.yaw),
        },
    }
}

/// The output `f(a.k, b.k, k)` for every field `k` of a controller output
/// (`k` reads that field of the plain-number form).
fn zip_output<A, B, C>(
    a: &ControllerOutputOf<A>,
    b: &ControllerOutputOf<B>,
    mut f: impl FnMut(&A, &B, Field<ControllerOutputOf<f64>>) -> C,
) -> ControllerOutputOf<C> {
    let mut each = |x: &[A; 3], y: &[B; 3], get: fn(&ControllerOutputOf<f64>) -> &[f64; 3]| -> [C; 3] {
        [
            f(&x[0], &y[0], &|o| get(o)[0]),
            f(&x[1], &y[1], &|o| get(o)[1]),
            f(&x[2], &y[2], &|o| get(o)[2]),
        ]
    };
    let force_cmd_g_n = each(&a.force_cmd_g_n, &b.force_cmd_g_n, |o| &o.force_cmd_g_n);
    let torque_cmd_b_n_m = each(&a.torque_cmd_b_n_m, &b.torque_cmd_b_n_m, |o| &o.torque_cmd_b_n_m);
    let attitude_cmd_rad = each(&a.attitude_cmd_rad, &b.attitude_cmd_rad, |o| &o.attitude_cmd_rad);
    let (ra, rb) = (&a.rotor_speed_cmd_rad_s, &b.rotor_speed_cmd_rad_s);
    ControllerOutputOf {
        rotor_speed_cmd_rad_s: [
            f(&ra[0], &rb[0], &|o| o.rotor_speed_cmd_rad_s[0]),
            f(&ra[1], &rb[1], &|o| o.rotor_speed_cmd_rad_s[1]),
            f(&ra[2], &rb[2], &|o| o.rotor_speed_cmd_rad_s[2]),
            f(&ra[3], &rb[3], &|o| o.rotor_speed_cmd_rad_s[3]),
            f(&ra[4], &rb[4], &|o| o.rotor_speed_cmd_rad_s[4]),
            f(&ra[5], &rb[5], &|o| o.rotor_speed_cmd_rad_s[5]),
        ],
        force_cmd_g_n,
        force_magnitude_cmd_n: f(&a.force_magnitude_cmd_n, &b.force_magnitude_cmd_n, &|o| {
            o.force_magnitude_cmd_n
        }),
        torque_cmd_b_n_m,
        attitude_cmd_rad,
    }
}

impl<T: KernelLanes> LaneGroup<T> {
    /// The finite-state check, the keep of a diverged lane's last state, and
    /// the new state of the others.
    ///
    /// The check is packed, as [`PlantState::is_finite`]: `0 x` is a zero for
    /// a finite `x` and NaN for an infinite or NaN one, so the sum of `0 x`
    /// over the state is zero in exactly the lanes whose state is finite (a
    /// check: no result of the model is computed this way). When every lane
    /// flies and stays finite, the whole state is taken as it is; otherwise
    /// lane by lane.
    #[inline(always)]
    pub(super) fn accept(&mut self, new_state: &[T; STATE_DIM], time_s: f64) {
        let poison = new_state.iter().fold(T::splat(0.0), |sum, x| sum + T::splat(0.0) * *x);
        let all = all_lanes::<T>();
        let flying = self.diverged_at_s.nan_mask();
        let finite = poison.zero_mask();
        if flying == all && finite == all {
            self.state = *new_state;
            return;
        }
        let take = flying & finite;
        let stopping = flying & !finite;
        for lane in 0..T::WIDTH {
            if stopping & (1 << lane) != 0 {
                self.diverged_at_s.set_lane(lane, time_s);
            }
        }
        for (old, new) in self.state.iter_mut().zip(new_state) {
            *old = old.select(take, *new);
        }
    }

    /// Holds `output` in the lanes that fly (all of it when every lane flies).
    #[inline(always)]
    pub(super) fn commit(&mut self, output: &ControllerOutputOf<T>) {
        let flying = self.diverged_at_s.nan_mask();
        let held = &mut self.held;
        if flying == all_lanes::<T>() {
            *held = *output;
        } else {
            let pick = |new: &T, old: &T| old.select(flying, *new);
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

/// The mask of every lane of `T`.
#[inline(always)]
fn all_lanes<T: KernelLanes>() -> u32 {
    (1 << T::WIDTH) - 1
}

/// A controller output as the controller's arrays.
pub(super) fn output_arrays(out: &ControllerOutput) -> ControllerOutputOf<f64> {
    ControllerOutputOf {
        rotor_speed_cmd_rad_s: out.rotor_speed_cmd_rad_s.data.0[0],
        force_cmd_g_n: out.force_cmd_g_n.data.0[0],
        force_magnitude_cmd_n: out.force_magnitude_cmd_n,
        torque_cmd_b_n_m: out.torque_cmd_b_n_m.data.0[0],
        attitude_cmd_rad: out.attitude_cmd.to_array(),
    }
}
