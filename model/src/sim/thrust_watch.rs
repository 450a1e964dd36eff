//! Whether a flight has lost its altitude authority: the vertical force
//! command held at its upper bound `F_max_3` (32) for so long that it is no
//! manoeuvre's transient but a vehicle that cannot be held up.
//!
//! Below the bound the vertical loop is the PD law (33) on `m dv_3/dt`:
//! `s^2 + K2_33 s + K1_33 = 0`, poles at -0.255 and -2.745 1/s with Table 2's
//! gains, so its slowest transient decays with a time constant of 3.9 s.
//! A saturation that a climb or a disturbance causes ends within a few of
//! those; one that lasts [`SUSTAINED_SATURATION_S`] (2.5 time constants, a
//! transient down to 8 %) means that the thrust the vehicle needs, `m g - F_b`
//! at the plant's ambient plus the controller's correction, is more than
//! `F_max_3` allows: the altitude cannot be held (docs/model.md sections 2
//! and 7, Bounds).

use crate::numerics::short;
use serde::{Deserialize, Serialize};

/// How long the vertical force command must stay at `F_max_3` without a
/// break for the altitude to count as lost, s.
pub const SUSTAINED_SATURATION_S: f64 = 10.0;

/// Watches the vertical force command `Fbar_G[3]` at the instants it is
/// observed (an FMU's communication points): the saturation counts as
/// sustained once the command was at its bound at every observation over at
/// least [`SUSTAINED_SATURATION_S`]. The verdict latches: a flight that lost
/// its altitude stays marked until the run is restarted.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ThrustWatch {
    /// The first observation, s, of the current unbroken run at the bound.
    saturated_since_s: Option<f64>,
    /// When the saturation became sustained, s.
    lost_at_s: Option<f64>,
}

/// What one observation found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThrustVerdict {
    /// Not (or not yet) sustained, or sustained and already reported.
    Quiet,
    /// The saturation became sustained at this observation: report it once.
    NewlyLost {
        /// Since when the command has been at its bound, s.
        saturated_since_s: f64,
    },
}

impl ThrustWatch {
    /// Records the command at `time_s`: `force_cmd_3_n` against its bound
    /// `force_max_3_n` (both N; the saturation (32) returns the bound itself).
    pub fn observe(&mut self, time_s: f64, force_cmd_3_n: f64, force_max_3_n: f64) -> ThrustVerdict {
        if force_cmd_3_n < force_max_3_n {
            self.saturated_since_s = None;
            return ThrustVerdict::Quiet;
        }
        let since = *self.saturated_since_s.get_or_insert(time_s);
        if self.lost_at_s.is_none() && time_s - since >= SUSTAINED_SATURATION_S {
            self.lost_at_s = Some(time_s);
            return ThrustVerdict::NewlyLost {
                saturated_since_s: since,
            };
        }
        ThrustVerdict::Quiet
    }

    /// True once the saturation was sustained (the `thrust_saturated` output).
    pub fn altitude_lost(&self) -> bool {
        self.lost_at_s.is_some()
    }

    /// Checks a restored watch: finite times, not after `now_s`, none before
    /// `start_s`, the verdict not before the run it ends.
    pub fn check_restored(&self, start_s: f64, now_s: f64) -> Result<(), String> {
        let within = |t: f64| t.is_finite() && t >= start_s && t <= now_s;
        let since_ok = self.saturated_since_s.is_none_or(within);
        let lost_ok = self.lost_at_s.is_none_or(within);
        if since_ok && lost_ok {
            Ok(())
        } else {
            let shown = |t: Option<f64>| t.map_or_else(|| "none".to_string(), short);
            Err(format!(
                "the saved thrust-saturation times ({}, {}) do not lie within the run [{}, {}] s",
                shown(self.saturated_since_s),
                shown(self.lost_at_s),
                short(start_s),
                short(now_s)
            ))
        }
    }

    /// The message of a [`ThrustVerdict::NewlyLost`] at `time_s`.
    pub fn message(saturated_since_s: f64, time_s: f64, force_max_3_n: f64) -> String {
        format!(
            "the vertical force command F_cmd_G[3] has been at its bound F_max[3] = {force_max_3_n} N since t = {saturated_since_s:.3} s \
             ({:.3} s, at least {SUSTAINED_SATURATION_S} s): the altitude cannot be held (the vehicle needs more thrust than F_max[3] at this ambient); \
             thrust_saturated is now true",
            time_s - saturated_since_s
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_saturation_latches_after_the_sustained_time_and_a_break_restarts_the_count() {
        let mut w = ThrustWatch::default();
        assert_eq!(w.observe(0.0, 54.6, 54.6), ThrustVerdict::Quiet);
        assert_eq!(w.observe(9.9, 54.6, 54.6), ThrustVerdict::Quiet);
        assert_eq!(w.observe(9.95, 54.0, 54.6), ThrustVerdict::Quiet, "a break");
        assert_eq!(w.observe(10.0, 54.6, 54.6), ThrustVerdict::Quiet);
        assert!(!w.altitude_lost());
        assert_eq!(
            w.observe(20.0, 54.6, 54.6),
            ThrustVerdict::NewlyLost {
                saturated_since_s: 10.0
            }
        );
        assert!(w.altitude_lost());
        assert_eq!(w.observe(21.0, 54.6, 54.6), ThrustVerdict::Quiet, "reported once");
        assert_eq!(w.observe(22.0, 40.0, 54.6), ThrustVerdict::Quiet);
        assert!(w.altitude_lost(), "latched");
        assert!(w.check_restored(0.0, 22.0).is_ok());
        assert!(w.check_restored(0.0, 15.0).is_err());
    }
}
