//! The dynamic part of `HexaAirshipEnsemble`'s saved FMU state: what
//! advancing an [`Ensemble`] changes (the shared clock, and each vehicle's
//! state, held command and status), taken from and put back into the
//! ensemble through its per-vehicle accessors. Everything else derives from
//! the configuration and the ambients, which [`super::ensemble`] saves
//! beside it.
//!
//! The serialized form (field names and types) is that of the saved states
//! in `tests/fmi_ensemble.rs` and `tests/python`: do not change it.

use hexa_airship_model::control::{ControllerOutput, Reference, SampleGrid};
use hexa_airship_model::physics::{PlantState, STATE_DIM};
use hexa_airship_model::sim::{Ensemble, VehicleStatus};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// One vehicle's dynamic state in an [`EnsembleDynamics`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
    /// Vehicle `i` of `ensemble` now. Panics if `i >= N`.
    pub fn of(ensemble: &Ensemble, vehicle: usize) -> Self {
        Self {
            state: ensemble.state(vehicle).vector.iter().copied().collect(),
            held: ensemble.held_output(vehicle),
            previous_cmd_rad_s: ensemble.previous_rotor_cmd_rad_s(vehicle),
            diverged_at_s: ensemble.status(vehicle).diverged_at_s(),
        }
    }

    /// Puts vehicle `i` of `ensemble` back to `self` (its state, held
    /// command, status). Panics if `i >= N` or the state is not `STATE_DIM`
    /// values long (checked by [`EnsembleDynamics::restore_into`]).
    pub fn restore_into(&self, ensemble: &mut Ensemble, vehicle: usize) {
        let state = PlantState {
            vector: SVector::<f64, STATE_DIM>::from_iterator(self.state.iter().copied()),
        };
        ensemble.set_state(vehicle, &state);
        ensemble.set_held_output(vehicle, &self.held);
        ensemble.set_previous_rotor_cmd_rad_s(vehicle, self.previous_cmd_rad_s);
        let status = match self.diverged_at_s {
            None => VehicleStatus::Flying,
            Some(time_s) => VehicleStatus::Diverged { time_s },
        };
        ensemble.set_status(vehicle, status);
    }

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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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

impl EnsembleDynamics {
    /// The clock and every vehicle's state, held command and status of `ensemble` now.
    pub fn of(ensemble: &Ensemble) -> Self {
        Self {
            time_s: ensemble.time_s(),
            grid: ensemble.grid(),
            reference: *ensemble.reference(),
            vehicles: (0..ensemble.len()).map(|i| VehicleDynamics::of(ensemble, i)).collect(),
        }
    }

    /// Puts `self` into `ensemble`, an ensemble of the same configuration and
    /// ambients; checked first (as many vehicles, finite, the same sample
    /// grid), so that on an error `ensemble` is unchanged.
    pub fn restore_into(&self, ensemble: &mut Ensemble) -> Result<(), String> {
        if self.vehicles.len() != ensemble.len() {
            return Err(format!(
                "the saved ensemble has {} vehicles, not N = {}",
                self.vehicles.len(),
                ensemble.len()
            ));
        }
        let start_time_s = ensemble.start_time_s();
        if !self.time_s.is_finite() || self.time_s < start_time_s {
            return Err(format!(
                "the saved time {} s is not finite or before the start",
                self.time_s
            ));
        }
        // The grid: the same period and first sample, at most one sample past the time.
        let period = ensemble.grid().period_s();
        let elapsed_samples = (self.time_s - start_time_s) / period;
        if self.grid.committed_samples() as f64 > elapsed_samples + 2.0 {
            return Err("the saved sample count does not fit the saved time".into());
        }
        // Compared without counting the samples one by one (a forged count of
        // 1e18 would take centuries).
        let grid = SampleGrid::new(period, start_time_s).with_committed_samples(self.grid.committed_samples());
        if grid != self.grid {
            return Err("the saved sample grid is not this ensemble's".into());
        }
        let reference_finite =
            self.reference.position_m.iter().all(|x| x.is_finite()) && self.reference.heading_rad.is_finite();
        if !reference_finite {
            return Err("the saved reference is not finite".into());
        }
        for (i, v) in self.vehicles.iter().enumerate() {
            if v.state.len() != STATE_DIM || !v.is_finite() {
                return Err(format!("the saved state of vehicle {} is not a finite state", i + 1));
            }
        }
        for (i, v) in self.vehicles.iter().enumerate() {
            v.restore_into(ensemble, i);
        }
        ensemble.set_clock(self.time_s, grid, self.reference);
        Ok(())
    }
}
