//! docs/model.md section 9 on long scenarios: steady ramp-following error, the
//! altitude offset of a hold under non-nominal T and p, disturbance offsets.

use hexa_airship_model::control::{Leg, Mission};
use hexa_airship_model::params::{ATM_PA, Ambient, ZERO_CELSIUS_K};
use hexa_airship_model::physics::Plant;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig};
use nalgebra::Vector3;

#[test]
fn steady_ramp_error_is_k2_over_k1_times_half_a_metre_per_second() {
    // One 100 s ramp at 0.5 m/s along each axis; the lag after 80 s of ramp.
    // The slowest closed-loop pole of s^2 + K2 s + K1 is -0.255 1/s (z), so the
    // transient has decayed by exp(-0.255 * 80) ~ 1e-9: 1e-4 m is ample.
    for (axis, expected) in [(0, 2.0), (1, 2.5), (2, 3.0 / 1.4)] {
        let mut target = [0.0; 3];
        target[axis] = 50.0;
        let mission = Mission {
            start_m: [0.0; 3],
            start_heading_rad: 0.0,
            legs: vec![Leg {
                target_m: target,
                speed_m_s: 0.5,
                hold_s: 0.0,
                heading_rad: 0.0,
            }],
        };
        let config = ClosedLoopConfig {
            mission,
            ..ClosedLoopConfig::default()
        };
        let mut cl = ClosedLoop::new(&config, Ambient::NOMINAL).unwrap();
        cl.advance_to(80.0).unwrap();
        let lag = cl.reference().position_m[axis] - cl.state().position()[axis];
        println!(
            "axis {}: steady lag {lag:.6} m (K2/K1 x 0.5 = {expected:.6} m)",
            axis + 1
        );
        assert!(
            (lag - expected).abs() < 1e-4,
            "axis {}: lag {lag}, expected {expected}",
            axis + 1
        );
    }
}

#[test]
fn hold_altitude_offset_follows_the_net_lift_mismatch() {
    // docs/model.md section 9: offset = dF / (m_nominal K1_33), dF the plant's net
    // lift-minus-weight minus the controller's. Checked at the corners of the
    // uncertainty box and one inside; after a 100 s hold the transient is gone.
    let config = ClosedLoopConfig {
        mission: Mission::hold([0.0, 0.0, 5.0], 0.0, 100.0),
        ..ClosedLoopConfig::default()
    };
    let nominal_plant = Plant::new(config.vehicle.clone(), Ambient::NOMINAL).unwrap();
    let g = config.vehicle.gravity_m_s2;
    let net_lift = |p: &Plant| p.lift_n() - p.mass_kg() * g;
    let mut offsets = Vec::new();
    for (t_c, p_atm) in [(0.0, 1.0), (40.0, 1.0), (0.0, 0.7739), (40.0, 0.7739), (10.0, 0.9)] {
        let ambient = Ambient {
            temperature_k: ZERO_CELSIUS_K + t_c,
            pressure_pa: p_atm * ATM_PA,
        };
        let mut cl = ClosedLoop::new(&config, ambient).unwrap();
        cl.advance_to(100.0).unwrap();
        let expected = (net_lift(cl.plant()) - net_lift(&nominal_plant)) / (nominal_plant.mass_kg() * 0.7);
        let offset = cl.state().position().z - 5.0;
        println!("T = {t_c} degC, p = {p_atm} atm: offset {offset:+.5} m, predicted {expected:+.5} m");
        assert!(
            (offset - expected).abs() < 1e-3,
            "offset {offset}, predicted {expected}"
        );
        assert!(cl.state().position().xy().norm() < 1e-6);
        offsets.push(offset);
    }
    // The band docs/model.md quotes: about -2.1 m to +0.55 m over the corners.
    let (lo, hi) = offsets
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!((lo + 2.1).abs() < 0.1 && (hi - 0.55).abs() < 0.05, "band [{lo}, {hi}]");
}

#[test]
fn constant_disturbance_force_shifts_the_hold_by_f_over_m_k1() {
    let config = ClosedLoopConfig {
        mission: Mission::hold([0.0; 3], 0.0, 80.0),
        ..ClosedLoopConfig::default()
    };
    let mut cl = ClosedLoop::new(&config, Ambient::NOMINAL).unwrap();
    let force = Vector3::new(0.5, -0.3, 0.0);
    cl.set_disturbance(force, Vector3::zeros());
    cl.advance_to(80.0).unwrap();
    let m = cl.plant().mass_kg();
    let expected = Vector3::new(force.x / (m * 0.5), force.y / (m * 0.2), 0.0);
    let r = cl.state().position();
    assert!((r - expected).norm() < 1e-3, "{r} vs {expected}");
}

#[test]
fn changing_ambient_mid_flight_moves_the_hold_altitude() {
    let config = ClosedLoopConfig {
        mission: Mission::hold([0.0, 0.0, 5.0], 0.0, 200.0),
        ..ClosedLoopConfig::default()
    };
    let mut cl = ClosedLoop::new(&config, Ambient::NOMINAL).unwrap();
    cl.advance_to(50.0).unwrap();
    assert!((cl.state().position().z - 5.0).abs() < 1e-6);
    let hot_thin = Ambient {
        temperature_k: 313.15,
        pressure_pa: 0.7739 * ATM_PA,
    };
    cl.set_ambient(hot_thin).unwrap();
    cl.advance_to(150.0).unwrap();
    assert!(cl.state().position().z < 5.0 - 2.0, "z = {}", cl.state().position().z);
}
