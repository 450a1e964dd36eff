//! docs/model.md section 9 on the nominal mission: ramp-end lag, hover thrust and
//! rotor speed, no overshoot, settling time, commands inside their bounds.

use hexa_airship_model::params::Ambient;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig, History};
use std::sync::OnceLock;

/// The nominal run recorded every 10 ms (shared by the tests of this file).
fn nominal() -> &'static History {
    static RUN: OnceLock<History> = OnceLock::new();
    RUN.get_or_init(|| ClosedLoop::simulate(&ClosedLoopConfig::default(), Ambient::NOMINAL, 150.0, 0.01).unwrap())
}

/// The ramps of the nominal mission: (end time s, axis, target m).
const RAMPS: [(f64, usize, f64); 5] = [
    (10.0, 2, 5.0),
    (40.0, 0, 5.0),
    (70.0, 1, 5.0),
    (100.0, 0, 0.0),
    (130.0, 1, 0.0),
];
const K1: [f64; 3] = [0.5, 0.2, 0.7];
const K2: [f64; 3] = [2.0, 1.0, 3.0];

/// Lag `e(t)` of the design model (31) under (33) without saturation on a
/// 0.5 m/s ramp from rest: `e'' + K2 e' + K1 e = 0.5 K2`, `e(0) = 0`,
/// `e'(0) = 0.5`, solved in closed form (both roots real for Table 2).
fn design_model_lag_m(k1: f64, k2: f64, t: f64) -> f64 {
    let v = 0.5;
    let steady = v * k2 / k1;
    let root = (k2 * k2 - 4.0 * k1).sqrt();
    let (s1, s2) = ((-k2 + root) / 2.0, (-k2 - root) / 2.0);
    let b = (v + s1 * steady) / (s2 - s1);
    let a = -steady - b;
    steady + a * (s1 * t).exp() + b * (s2 * t).exp()
}

#[test]
fn lag_at_each_ramp_end_is_close_to_the_design_model_and_below_steady_state() {
    let h = nominal();
    for (t_end, axis, target) in RAMPS {
        let s = h.at(t_end).unwrap();
        let lag = (target - s.position_m[axis]).abs();
        let predicted = design_model_lag_m(K1[axis], K2[axis], 10.0);
        let steady = 0.5 * K2[axis] / K1[axis];
        println!(
            "ramp ending at {t_end} s, axis {}: lag {lag:.4} m, design model {predicted:.4} m, steady {steady:.4} m",
            axis + 1
        );
        // The 10 s ramps end before steady state (docs/model.md section 9); the
        // full model (rotor lag, attitude loop, added mass, saturation of the
        // first horizontal second) adds a few percent to the linear lag.
        assert!(lag < steady, "lag {lag} is not below the steady-state {steady}");
        assert!(
            (lag / predicted - 1.0).abs() < 0.05,
            "lag {lag} vs design model {predicted}"
        );
    }
}

#[test]
fn hover_thrust_and_rotor_speed_at_the_holds() {
    let h = nominal();
    for t in [29.9, 59.9, 89.9, 119.9, 149.9] {
        let s = h.at(t).unwrap();
        // m g - V g rho_air = 38.15 N; hover speed sqrt(38.15 / (6 k_f)) = 703.8 rad/s.
        assert!(
            (s.force_magnitude_cmd_n - 38.15).abs() < 0.02,
            "t = {t}: F_cmd = {}",
            s.force_magnitude_cmd_n
        );
        for w in s.rotor_speed_rad_s.iter() {
            assert!((w - 704.0).abs() < 1.0, "t = {t}: rotor speed {w}");
        }
    }
}

#[test]
fn no_overshoot_and_settling_within_5_cm_in_10_to_14_s() {
    let h = nominal();
    for (t_end, axis, target) in RAMPS {
        let after: Vec<_> = h
            .samples
            .iter()
            .filter(|s| s.time_s >= t_end && s.time_s < t_end + 20.0)
            .collect();
        let direction = if target > 0.0 { 1.0 } else { -1.0 };
        let overshoot = after
            .iter()
            .map(|s| direction * (s.position_m[axis] - target))
            .fold(f64::MIN, f64::max);
        let last_outside = after
            .iter()
            .filter(|s| (s.position_m[axis] - target).abs() > 0.05)
            .map(|s| s.time_s)
            .fold(t_end, f64::max);
        let settling = last_outside - t_end;
        println!("ramp ending at {t_end} s: settling {settling:.2} s, overshoot {overshoot:.5} m");
        assert!(
            overshoot < 1e-3,
            "overshoot of {overshoot} m after the ramp ending at {t_end} s"
        );
        assert!(
            (10.0..=14.0).contains(&settling),
            "settling took {settling} s after {t_end} s"
        );
    }
}

#[test]
fn commands_never_leave_their_bounds_at_any_sample() {
    let config = ClosedLoopConfig::default();
    let c = &config.controller;
    let mut cl = ClosedLoop::new(&config, Ambient::NOMINAL).unwrap();
    let mut max_tilt_force = 0.0f64;
    for k in 1..=150_000 {
        let out = cl.held_output();
        for i in 0..3 {
            assert!(out.force_cmd_g_n[i] >= c.force_min_n[i] && out.force_cmd_g_n[i] <= c.force_max_n[i]);
            assert!(out.torque_cmd_b_n_m[i].abs() <= c.torque_max_n_m[i]);
        }
        assert!(out.rotor_speed_cmd_rad_s.iter().all(|&w| (0.0..=906.66).contains(&w)));
        max_tilt_force = max_tilt_force.max(out.force_cmd_g_n.x.abs());
        cl.advance_to(k as f64 * 1e-3).unwrap();
    }
    // The commands do move (peak horizontal force 1.74 N of the 5.8 N bound
    // on this mission), so the check is not vacuous.
    assert!(max_tilt_force > 1.0, "peak horizontal force {max_tilt_force}");
}
