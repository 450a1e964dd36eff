//! A lane group: [`LANES`] vehicles of the ensemble in the lanes of one
//! number type, their constants, states and controller memory; the
//! conversion of a group between the stored [`Lanes`] and the packed AVX
//! lanes of the AVX2 kernel; and the per-lane keep of a diverged vehicle.

use crate::control::{ControllerOutput, ControllerOutputOf};
#[cfg(target_arch = "x86_64")]
use crate::numerics::lanes::avx::AvxLanes;
use crate::numerics::lanes::{Lanes, Real, array};
use crate::physics::coefficients::DerivativeCoefficients;
#[cfg(target_arch = "x86_64")]
use crate::physics::generalized_mass::BlockInverse;
#[cfg(target_arch = "x86_64")]
use crate::physics::rotors::HexagonEfforts;
use crate::physics::{PlantState, STATE_DIM};
use nalgebra::SVector;

/// Vehicles per lane group: one AVX-512 register of `f64` (two AVX2 ones).
pub const LANES: usize = 8;

/// The lane type of the ensemble as stored.
pub(super) type L = Lanes<LANES>;

/// A number type a lane kernel runs on: [`Lanes`] (stored, and the kernels
/// for the baseline and AVX-512) or, in the AVX2 kernel, the packed
/// [`crate::numerics::lanes::avx::AvxLanes`]; both hold the same [`LANES`]
/// lanes, converted bit for bit.
pub(super) trait KernelLanes: Real + std::fmt::Debug {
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
pub(super) struct LaneGroup<T = L> {
    pub(super) coefficients: DerivativeCoefficients<T>,
    pub(super) state: [T; STATE_DIM],
    pub(super) held: ControllerOutputOf<T>,
    pub(super) previous_cmd_rad_s: [T; 6],
    /// NaN while flying, else the time of the last finite state, s.
    pub(super) diverged_at_s: [f64; LANES],
}

impl<T: KernelLanes> LaneGroup<T> {
    /// The same group in the lane type `S`, every value bit for bit (for the
    /// packed AVX2 kernel, so only on x86-64).
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(super) fn convert<S: KernelLanes>(&self) -> LaneGroup<S> {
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
    pub(super) fn state_of(&self, lane: usize) -> PlantState {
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
    pub(super) fn accept(&mut self, new_state: &[T; STATE_DIM], time_s: f64) {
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
    pub(super) fn commit(&mut self, output: &ControllerOutputOf<T>) {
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

/// The controller output that every lane holds.
pub(super) fn splat_output(out: &ControllerOutput) -> ControllerOutputOf<L> {
    ControllerOutputOf {
        rotor_speed_cmd_rad_s: out.rotor_speed_cmd_rad_s.data.0[0].map(L::splat),
        force_cmd_g_n: out.force_cmd_g_n.data.0[0].map(L::splat),
        force_magnitude_cmd_n: L::splat(out.force_magnitude_cmd_n),
        torque_cmd_b_n_m: out.torque_cmd_b_n_m.data.0[0].map(L::splat),
        attitude_cmd_rad: out.attitude_cmd.to_array().map(L::splat),
    }
}
