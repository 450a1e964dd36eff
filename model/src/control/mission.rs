//! The waypoint mission and its reference `rbar(t)`, `psibar(t)` (docs/model.md
//! section 8).

use crate::params::{ParamError, check_finite, check_named, check_non_negative, check_positive};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// One leg: a straight move to `target_m` at `speed_m_s`, then a hold.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Leg {
    /// Waypoint reached at the end of the move, m in `S_G`.
    pub target_m: [f64; 3],
    /// Speed of the reference along the segment, m/s (> 0).
    pub speed_m_s: f64,
    /// Hold at the waypoint after the move, s (>= 0).
    pub hold_s: f64,
    /// Heading command `psibar` during this leg, rad.
    pub heading_rad: f64,
}

/// Reference for the controller at one instant.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Reference {
    /// Position command `rbar`, m in `S_G`.
    pub position_m: Vector3<f64>,
    /// Heading command `psibar`, rad.
    pub heading_rad: f64,
}

/// A mission: the start point and heading, then the legs in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mission {
    /// Start position `P0`, m (the vehicle starts there, at rest).
    pub start_m: [f64; 3],
    /// Start heading, rad.
    pub start_heading_rad: f64,
    /// Legs flown in order; the last waypoint is held after the last leg.
    pub legs: Vec<Leg>,
}

impl Default for Mission {
    /// The nominal mission of docs/model.md section 8: P0 (0,0,0) -> (0,0,5) ->
    /// (5,0,5) -> (5,5,5) -> (0,5,5) -> (0,0,5), 5 m segments at 0.5 m/s, 20 s
    /// holds, heading 0; 150 s in all.
    fn default() -> Self {
        let leg = |x: f64, y: f64, z: f64| Leg {
            target_m: [x, y, z],
            speed_m_s: 0.5,
            hold_s: 20.0,
            heading_rad: 0.0,
        };
        Self {
            start_m: [0.0; 3],
            start_heading_rad: 0.0,
            legs: vec![
                leg(0.0, 0.0, 5.0),
                leg(5.0, 0.0, 5.0),
                leg(5.0, 5.0, 5.0),
                leg(0.0, 5.0, 5.0),
                leg(0.0, 0.0, 5.0),
            ],
        }
    }
}

impl Mission {
    /// A mission that holds `position_m` with heading `heading_rad` for `hold_s`.
    pub fn hold(position_m: [f64; 3], heading_rad: f64, hold_s: f64) -> Self {
        Self {
            start_m: position_m,
            start_heading_rad: heading_rad,
            legs: vec![Leg {
                target_m: position_m,
                speed_m_s: 1.0,
                hold_s,
                heading_rad,
            }],
        }
    }

    /// Rejects non-finite coordinates and headings, non-positive speeds and
    /// negative holds.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (i, &x) in self.start_m.iter().enumerate() {
            check_named(check_finite, x, || format!("mission.start_m[{}]", i + 1))?;
        }
        check_finite("mission.start_heading_rad", self.start_heading_rad)?;
        for (n, leg) in self.legs.iter().enumerate() {
            let name = |field: &str| format!("mission.legs[{}].{field}", n + 1);
            for (i, &x) in leg.target_m.iter().enumerate() {
                check_named(check_finite, x, || format!("{}[{}]", name("target_m"), i + 1))?;
            }
            check_named(check_positive, leg.speed_m_s, || name("speed_m_s"))?;
            check_named(check_non_negative, leg.hold_s, || name("hold_s"))?;
            check_named(check_finite, leg.heading_rad, || name("heading_rad"))?;
        }
        Ok(())
    }

    /// Start and end times (s) of each leg's move: `(move_start, move_end, hold_end)`.
    pub fn leg_times_s(&self) -> Vec<(f64, f64, f64)> {
        let mut t = 0.0;
        let mut from = Vector3::from(self.start_m);
        self.legs
            .iter()
            .map(|leg| {
                let to = Vector3::from(leg.target_m);
                let move_end = t + (to - from).norm() / leg.speed_m_s;
                let times = (t, move_end, move_end + leg.hold_s);
                t = times.2;
                from = to;
                times
            })
            .collect()
    }

    /// Total duration, s: the sum of every leg's move and hold.
    pub fn duration_s(&self) -> f64 {
        self.leg_times_s().last().map_or(0.0, |t| t.2)
    }

    /// The reference at time `t_s`: the start point before the first leg, a
    /// point moving at constant speed along a leg's segment, then the waypoint
    /// during its hold and after the end of the mission.
    pub fn reference(&self, t_s: f64) -> Reference {
        let mut from = Vector3::from(self.start_m);
        let mut heading = self.start_heading_rad;
        let mut leg_start = 0.0;
        if t_s <= 0.0 || self.legs.is_empty() {
            return Reference {
                position_m: from,
                heading_rad: heading,
            };
        }
        for leg in &self.legs {
            let to = Vector3::from(leg.target_m);
            let move_s = (to - from).norm() / leg.speed_m_s;
            heading = leg.heading_rad;
            if t_s < leg_start + move_s {
                let fraction = (t_s - leg_start) / move_s;
                return Reference {
                    position_m: from + (to - from) * fraction,
                    heading_rad: heading,
                };
            }
            if t_s < leg_start + move_s + leg.hold_s {
                return Reference {
                    position_m: to,
                    heading_rad: heading,
                };
            }
            leg_start += move_s + leg.hold_s;
            from = to;
        }
        Reference {
            position_m: from,
            heading_rad: heading,
        }
    }
}

/// One leg of a [`Timeline`]: the numbers [`Mission::reference`] derives from
/// the leg, computed once in the same order of operations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct TimedLeg {
    from_m: Vector3<f64>,
    to_m: Vector3<f64>,
    /// `to - from`, m.
    delta_m: Vector3<f64>,
    heading_rad: f64,
    /// Start of the move, s (the running sum `leg_start` of the loop).
    start_s: f64,
    /// Duration of the move `|to - from| / speed`, s.
    move_s: f64,
    /// `start + move`, s.
    move_end_s: f64,
    /// `start + move + hold`, s.
    hold_end_s: f64,
}

/// A [`Mission`] with each leg's length, duration and start time computed
/// once, so that the reference at a controller sample costs comparisons, one
/// division and three multiply-adds instead of a square root and a division
/// per leg. [`Timeline::reference`] equals [`Mission::reference`] bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Timeline {
    start: Reference,
    legs: Vec<TimedLeg>,
    end: Reference,
}

impl Timeline {
    /// The timeline of `mission`.
    pub fn new(mission: &Mission) -> Self {
        let mut from = Vector3::from(mission.start_m);
        let mut heading = mission.start_heading_rad;
        let start = Reference {
            position_m: from,
            heading_rad: heading,
        };
        let mut leg_start = 0.0;
        let mut legs = Vec::with_capacity(mission.legs.len());
        for leg in &mission.legs {
            let to = Vector3::from(leg.target_m);
            let move_s = (to - from).norm() / leg.speed_m_s;
            heading = leg.heading_rad;
            legs.push(TimedLeg {
                from_m: from,
                to_m: to,
                delta_m: to - from,
                heading_rad: heading,
                start_s: leg_start,
                move_s,
                move_end_s: leg_start + move_s,
                hold_end_s: leg_start + move_s + leg.hold_s,
            });
            leg_start += move_s + leg.hold_s;
            from = to;
        }
        Self {
            start,
            legs,
            end: Reference {
                position_m: from,
                heading_rad: heading,
            },
        }
    }

    /// [`Mission::reference`] at `t_s`.
    pub fn reference(&self, t_s: f64) -> Reference {
        if t_s <= 0.0 || self.legs.is_empty() {
            return self.start;
        }
        for leg in &self.legs {
            if t_s < leg.move_end_s {
                let fraction = (t_s - leg.start_s) / leg.move_s;
                return Reference {
                    position_m: leg.from_m + leg.delta_m * fraction,
                    heading_rad: leg.heading_rad,
                };
            }
            if t_s < leg.hold_end_s {
                return Reference {
                    position_m: leg.to_m,
                    heading_rad: leg.heading_rad,
                };
            }
        }
        self.end
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_mission_timeline() {
        let m = Mission::default();
        assert_eq!(m.duration_s(), 150.0);
        let at = |t: f64| m.reference(t).position_m;
        assert_eq!(at(0.0), Vector3::zeros());
        assert!((at(5.0) - Vector3::new(0.0, 0.0, 2.5)).norm() < 1e-12);
        assert_eq!(at(10.0), Vector3::new(0.0, 0.0, 5.0));
        assert_eq!(at(29.999), Vector3::new(0.0, 0.0, 5.0));
        assert!((at(35.0) - Vector3::new(2.5, 0.0, 5.0)).norm() < 1e-12);
        assert!((at(65.0) - Vector3::new(5.0, 2.5, 5.0)).norm() < 1e-12);
        assert!((at(95.0) - Vector3::new(2.5, 5.0, 5.0)).norm() < 1e-12);
        assert!((at(125.0) - Vector3::new(0.0, 2.5, 5.0)).norm() < 1e-12);
        assert_eq!(at(200.0), Vector3::new(0.0, 0.0, 5.0));
        let times = m.leg_times_s();
        assert_eq!(times[1], (30.0, 40.0, 60.0));
    }

    #[test]
    fn the_timeline_gives_the_missions_reference_bit_for_bit() {
        let mut zigzag = Mission {
            start_heading_rad: 0.3,
            ..Mission::default()
        };
        zigzag.legs[1].heading_rad = -1.2;
        zigzag.legs[2].speed_m_s = 0.37;
        zigzag.legs[3].hold_s = 0.0;
        zigzag.legs[4].target_m = [-1.3, 2.9, 7.7];
        for mission in [Mission::default(), zigzag, Mission::hold([1.0, 2.0, 3.0], 0.5, 4.0)] {
            let timeline = Timeline::new(&mission);
            let edges: Vec<f64> = mission
                .leg_times_s()
                .iter()
                .flat_map(|&(a, b, c)| [a, b, c])
                .flat_map(|t| [t, t * (1.0 - 1e-16), t * (1.0 + 1e-16), t - 1e-9, t + 1e-9])
                .collect();
            let grid = (0..=170_000).map(|k| k as f64 * 1e-3 - 5.0);
            for t in grid.chain(edges) {
                assert_eq!(timeline.reference(t), mission.reference(t), "t = {t}");
            }
        }
        let empty = Mission {
            legs: Vec::new(),
            ..Mission::default()
        };
        assert_eq!(Timeline::new(&empty).reference(3.0), empty.reference(3.0));
    }

    #[test]
    fn invalid_legs_are_rejected_by_name() {
        let mut m = Mission::default();
        m.legs[2].speed_m_s = 0.0;
        assert_eq!(m.validate().unwrap_err().name, "mission.legs[3].speed_m_s");
        let mut m = Mission::default();
        m.legs[0].target_m[1] = f64::NAN;
        assert_eq!(m.validate().unwrap_err().name, "mission.legs[1].target_m[2]");
    }
}
