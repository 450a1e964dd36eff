//! The plant's attitude outputs (the 1-2-3 Euler angles `phi`, `theta`,
//! `psi` and the renormalised quaternion `q`, docs/model.md section 1),
//! worked out once per state instead of once per value read: a master
//! reading the seven values after a step would otherwise convert the
//! quaternion to the attitude matrix and the Euler angles three times and
//! renormalise it four times.
//!
//! The memo is keyed by the bits of the state's quaternion, the only input
//! of these outputs, so a value read from it is bit-identical to the value
//! worked out afresh, whatever changed the state in between (a step, an FMU
//! state restored, a model-exchange state set): a stale memo is never used,
//! only bypassed.

use hexa_airship_model::frames::Euler123;
use hexa_airship_model::physics::PlantState;
use std::cell::Cell;

/// The attitude outputs of one state, and the quaternion they belong to.
#[derive(Debug, Clone, Copy, Default)]
pub struct AttitudeOutputs(Option<Memo>);

#[derive(Debug, Clone, Copy)]
struct Memo {
    /// Bits of the state's quaternion coordinates (x, y, z, w).
    key: [u64; 4],
    euler: Euler123,
    /// The unit quaternion's coordinates (x, y, z, w).
    unit_quaternion: [f64; 4],
}

fn key_of(state: &PlantState) -> [u64; 4] {
    let q = state.quaternion().coords;
    [q[0].to_bits(), q[1].to_bits(), q[2].to_bits(), q[3].to_bits()]
}

fn unit_quaternion_of(state: &PlantState) -> [f64; 4] {
    let q = state.quaternion().normalize().coords;
    [q[0], q[1], q[2], q[3]]
}

impl AttitudeOutputs {
    /// Works the outputs out for `state` unless they are already its own.
    pub fn refresh(&mut self, state: &PlantState) {
        let key = key_of(state);
        if self.0.is_none_or(|memo| memo.key != key) {
            self.0 = Some(Memo {
                key,
                euler: state.euler(),
                unit_quaternion: unit_quaternion_of(state),
            });
        }
    }

    /// The Euler angles of `state` through the memo in `cell`, refreshed
    /// first if it was another state's: for a model whose output getters see
    /// it by shared reference (the ensemble, one memo per vehicle), so that
    /// reading `phi`, `theta` and `psi` works the angles out once.
    pub fn euler_through(cell: &Cell<Self>, state: &PlantState) -> Euler123 {
        let mut memo = cell.get();
        memo.refresh(state);
        cell.set(memo);
        memo.euler(state)
    }

    /// The memo, if it belongs to `state`.
    fn of(&self, state: &PlantState) -> Option<&Memo> {
        self.0.as_ref().filter(|memo| memo.key == key_of(state))
    }

    /// The Euler angles of `state`, rad.
    pub fn euler(&self, state: &PlantState) -> Euler123 {
        self.of(state).map_or_else(|| state.euler(), |memo| memo.euler)
    }

    /// Coordinate `i` (x, y, z, w) of the unit quaternion of `state`.
    pub fn unit_quaternion(&self, state: &PlantState, i: usize) -> f64 {
        self.of(state)
            .map_or_else(|| unit_quaternion_of(state), |memo| memo.unit_quaternion)[i]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{UnitQuaternion, Vector3};

    fn state_at(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> PlantState {
        let mut state = PlantState::at_rest(Vector3::new(1.0, 2.0, 3.0), 0.0, 700.0);
        state.set_attitude(&UnitQuaternion::from_euler_angles(roll_rad, pitch_rad, yaw_rad));
        state
    }

    #[test]
    fn the_memo_serves_its_own_state_and_is_bypassed_for_another() {
        let first = state_at(0.1, -0.2, 0.3);
        let second = state_at(-0.4, 0.5, 2.0);
        let mut memo = AttitudeOutputs::default();
        assert_eq!(memo.euler(&first), first.euler(), "empty: worked out afresh");
        memo.refresh(&first);
        assert_eq!(memo.euler(&first), first.euler());
        assert_eq!(memo.euler(&second), second.euler(), "another state bypasses the memo");
        assert_ne!(memo.euler(&second), first.euler());
        let unit = second.quaternion().normalize().coords;
        for i in 0..4 {
            assert_eq!(memo.unit_quaternion(&second, i).to_bits(), unit[i].to_bits());
        }
        memo.refresh(&second);
        assert_eq!(memo.euler(&second), second.euler());
        assert_eq!(memo.euler(&first), first.euler());
    }

    #[test]
    fn a_memo_in_a_cell_is_refreshed_by_the_state_read_and_never_serves_another() {
        let first = state_at(0.1, -0.2, 0.3);
        let second = state_at(-0.4, 0.5, 2.0);
        let cell = Cell::new(AttitudeOutputs::default());
        assert_eq!(AttitudeOutputs::euler_through(&cell, &first), first.euler());
        assert!(cell.get().of(&first).is_some(), "the read kept its angles");
        assert_eq!(AttitudeOutputs::euler_through(&cell, &second), second.euler());
        assert!(cell.get().of(&first).is_none() && cell.get().of(&second).is_some());
        assert_eq!(AttitudeOutputs::euler_through(&cell, &second), second.euler());
    }
}
