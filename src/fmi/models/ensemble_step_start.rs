//! What each vehicle of `HexaAirshipEnsemble` had at the start of a step:
//! its plant state, held command and remembered rotor commands, and whether
//! it flew. A vehicle found outside the physical range of `HexaAirship`
//! after the step ([`super::blocks::check_state`]) is stopped at these, as
//! if it had stopped being finite after the step's start (the ensemble
//! itself keeps the last finite state of a vehicle whose state stops being
//! finite).
//!
//! The buffer is taken anew at every step, in place: it allocates when it
//! first holds `N` vehicles, never again while `N` stays (the steps of a run
//! allocate nothing).

use hexa_airship_model::control::ControllerOutput;
use hexa_airship_model::physics::PlantState;
use hexa_airship_model::sim::{Ensemble, VehicleStatus};

/// One vehicle at the start of a step.
#[derive(Debug, Clone, Copy)]
struct VehicleAtStart {
    state: PlantState,
    held: ControllerOutput,
    /// The rotor commands its next sample remembers (38), rad/s.
    previous_cmd_rad_s: [f64; 6],
    flying: bool,
}

/// Every vehicle of an ensemble at the start of the step being taken.
#[derive(Debug, Clone, Default)]
pub struct StepStart {
    vehicles: Vec<VehicleAtStart>,
}

impl StepStart {
    /// Takes every vehicle of `ensemble` now, into the buffer of the last
    /// step (no allocation once it has held `N` vehicles).
    pub fn take(&mut self, ensemble: &Ensemble) {
        self.vehicles.clear();
        self.vehicles.extend((0..ensemble.len()).map(|i| VehicleAtStart {
            state: ensemble.state(i),
            held: ensemble.held_output(i),
            previous_cmd_rad_s: ensemble.previous_rotor_cmd_rad_s(i),
            flying: ensemble.status(i) == VehicleStatus::Flying,
        }));
    }

    /// True if vehicle `i` flew at the start of the step (false for a
    /// vehicle the buffer does not hold).
    pub fn was_flying(&self, vehicle: usize) -> bool {
        self.vehicles.get(vehicle).is_some_and(|v| v.flying)
    }

    /// Stops vehicle `i` of `ensemble` at its state, held command and
    /// remembered rotor commands of the step's start, as diverged after
    /// `time_s` (the step's start); false (and nothing changed) for a vehicle
    /// the buffer does not hold.
    pub fn stop(&self, ensemble: &mut Ensemble, vehicle: usize, time_s: f64) -> bool {
        let Some(kept) = self.vehicles.get(vehicle).filter(|_| vehicle < ensemble.len()) else {
            return false;
        };
        ensemble.set_state(vehicle, &kept.state);
        ensemble.set_held_output(vehicle, &kept.held);
        ensemble.set_previous_rotor_cmd_rad_s(vehicle, kept.previous_cmd_rad_s);
        ensemble.set_status(vehicle, VehicleStatus::Diverged { time_s });
        true
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use hexa_airship_model::params::Ambient;
    use hexa_airship_model::sim::ClosedLoopConfig;

    #[test]
    fn a_stopped_vehicle_gets_back_what_it_had_at_the_start_and_only_it() {
        let mut ensemble = Ensemble::new(&ClosedLoopConfig::default(), &[Ambient::NOMINAL; 3]).unwrap();
        ensemble.advance_to(0.02).unwrap();
        let mut start = StepStart::default();
        start.take(&ensemble);
        let (state, held, previous) = (
            ensemble.state(1),
            ensemble.held_output(1),
            ensemble.previous_rotor_cmd_rad_s(1),
        );
        ensemble.advance_to(0.05).unwrap();
        let others = [ensemble.state(0), ensemble.state(2)];
        assert_ne!(ensemble.state(1), state, "the step moved it");
        assert!(start.was_flying(1) && !start.was_flying(3));

        assert!(start.stop(&mut ensemble, 1, 0.02));
        assert_eq!(ensemble.state(1), state);
        assert_eq!(ensemble.held_output(1), held);
        assert_eq!(ensemble.previous_rotor_cmd_rad_s(1), previous);
        assert_eq!(ensemble.status(1), VehicleStatus::Diverged { time_s: 0.02 });
        assert_eq!([ensemble.state(0), ensemble.state(2)], others);
        assert_eq!(ensemble.status(0), VehicleStatus::Flying);
        assert!(!start.stop(&mut ensemble, 3, 0.02), "no vehicle 3");

        // Taken again: the stopped vehicle is no longer flying.
        start.take(&ensemble);
        assert!(!start.was_flying(1) && start.was_flying(2));
    }
}
