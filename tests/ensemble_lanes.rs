//! The ensemble's lanes against the scalar closed loop, bit for bit
//! (docs/model.md section 7, Timing: the same sampling and RK4 in both), for
//! every instruction set this processor has, and a diverging lane that leaves
//! the others alone.

use hexa_airship_model::control::ControllerOutput;
use hexa_airship_model::params::Ambient;
use hexa_airship_model::physics::PlantState;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig, Ensemble, InstructionSet, LANES, VehicleStatus};

/// Output instants, s: a master's rounded `0.1 + 0.2`, one between two
/// controller samples, one in the second leg, the end of the 150 s mission.
const INSTANTS: [f64; 4] = [0.1 + 0.2, 12.3455, 40.0, 150.0];

/// `n` ambients spread over 263-323 K and 70-105 kPa, no two alike.
fn ambients(n: usize) -> Vec<Ambient> {
    (0..n)
        .map(|i| {
            let u = (i as f64 + 0.5) / n as f64;
            let w = ((i * 7 + 3) % n) as f64 / n as f64;
            Ambient {
                temperature_k: 263.15 + 60.0 * u,
                pressure_pa: 70_000.0 + 35_000.0 * w,
            }
        })
        .collect()
}

/// Every bit of what a vehicle shows at an instant: time, the 19 states
/// (r, v, q, Omega, omega) and the held commands.
fn bits(time_s: f64, state: &PlantState, held: &ControllerOutput) -> Vec<u64> {
    let mut v = vec![time_s.to_bits()];
    v.extend(state.vector.iter().map(|x| x.to_bits()));
    v.extend(held.rotor_speed_cmd_rad_s.iter().map(|x| x.to_bits()));
    v.extend(held.force_cmd_g_n.iter().map(|x| x.to_bits()));
    v.push(held.force_magnitude_cmd_n.to_bits());
    v.extend(held.torque_cmd_b_n_m.iter().map(|x| x.to_bits()));
    v.extend(held.attitude_cmd.to_array().iter().map(|x| x.to_bits()));
    v
}

/// The scalar loop's bits at [`INSTANTS`] (the first entry: t = 0).
fn scalar_run(config: &ClosedLoopConfig, ambient: Ambient) -> Vec<Vec<u64>> {
    let mut cl = ClosedLoop::new(config, ambient).unwrap();
    let mut out = vec![bits(cl.time_s(), cl.state(), cl.held_output())];
    for t in INSTANTS {
        cl.advance_to(t).unwrap();
        out.push(bits(cl.time_s(), cl.state(), cl.held_output()));
    }
    out
}

/// The ensemble's bits, vehicle by vehicle, at the same instants.
fn ensemble_run(ensemble: &mut Ensemble) -> Vec<Vec<Vec<u64>>> {
    let n = ensemble.len();
    let snapshot = |e: &Ensemble| {
        (0..n)
            .map(|i| bits(e.time_s(), &e.state(i), &e.held_output(i)))
            .collect::<Vec<_>>()
    };
    let mut out = vec![snapshot(ensemble)];
    for t in INSTANTS {
        ensemble.advance_to(t).unwrap();
        out.push(snapshot(ensemble));
    }
    out
}

#[test]
fn every_lane_is_the_scalar_loop_bit_for_bit_on_every_instruction_set() {
    let config = ClosedLoopConfig::default();
    let isas = InstructionSet::supported();
    assert!(isas.contains(&InstructionSet::Baseline));
    assert!(InstructionSet::detected().is_supported() && InstructionSet::preferred().is_supported());
    assert!(InstructionSet::preferred() <= InstructionSet::detected());
    eprintln!(
        "instruction sets tested: {:?}",
        isas.iter().map(|i| i.name()).collect::<Vec<_>>()
    );
    for n in [1, 3, 8, 17] {
        let ambients = ambients(n);
        let scalar: Vec<_> = ambients.iter().map(|a| scalar_run(&config, *a)).collect();
        // The vehicles really differ: their lift and their end positions.
        assert!(n == 1 || scalar[0][4] != scalar[n - 1][4]);
        for (k, isa) in isas.iter().enumerate() {
            let mut ensemble = Ensemble::new(&config, &ambients).unwrap();
            assert_eq!(ensemble.len(), n);
            ensemble.set_instruction_set(*isa).unwrap();
            ensemble.set_threads(1 + k % 2); // one thread and two, in turn
            let lanes = ensemble_run(&mut ensemble);
            for (i, expected) in scalar.iter().enumerate() {
                for (j, instant) in expected.iter().enumerate() {
                    assert_eq!(
                        &lanes[j][i],
                        instant,
                        "N = {n}, vehicle {i}, instant {j}, {}",
                        isa.name()
                    );
                }
                assert_eq!(ensemble.status(i), VehicleStatus::Flying);
            }
        }
    }
}

#[test]
fn any_number_of_threads_flies_the_same_bits() {
    // 3 lane groups: one chunk on the caller's thread (1 thread), two chunks
    // (2 threads), one group per thread (3), more threads than groups (5).
    let config = ClosedLoopConfig::default();
    let n = 2 * LANES + 1;
    let ambients = ambients(n);
    let scalar: Vec<_> = ambients.iter().map(|a| scalar_run(&config, *a)).collect();
    for threads in [1, 2, 3, 5] {
        let mut ensemble = Ensemble::new(&config, &ambients).unwrap();
        ensemble.set_threads(threads);
        let lanes = ensemble_run(&mut ensemble);
        for (i, expected) in scalar.iter().enumerate() {
            for (j, instant) in expected.iter().enumerate() {
                assert_eq!(&lanes[j][i], instant, "{threads} threads, vehicle {i}, instant {j}");
            }
        }
    }
}

#[test]
fn a_diverging_lane_stops_and_leaves_the_others_bits_alone() {
    let config = ClosedLoopConfig::default();
    let n = LANES + 3; // the diverging vehicle shares its group with seven others
    let ambients = ambients(n);
    let bad = 5;
    for isa in InstructionSet::supported() {
        let mut ensemble = Ensemble::new(&config, &ambients).unwrap();
        ensemble.set_instruction_set(isa).unwrap();
        ensemble.advance_to(2.0).unwrap();
        let held_at_2s = ensemble.held_output(bad);
        // A body rate whose square overflows: the next step is not finite.
        let mut spinning = ensemble.state(bad);
        spinning.vector[10] = 1e200;
        ensemble.set_state(bad, &spinning);
        ensemble.advance_to(3.0).unwrap();
        ensemble.advance_to(60.0).unwrap();
        assert_eq!(
            ensemble.status(bad),
            VehicleStatus::Diverged { time_s: 2.0 },
            "{}",
            isa.name()
        );
        // It keeps its last finite state: the one it was given at 2 s.
        let kept = ensemble.state(bad);
        assert!(kept.is_finite());
        assert_eq!(kept.vector.map(f64::to_bits), spinning.vector.map(f64::to_bits));
        // And the commands of its last sample before (those of t = 2 s): the
        // samples taken after it diverged are not committed in its lane.
        let held = ensemble.held_output(bad);
        assert_eq!(format!("{held:?}"), format!("{held_at_2s:?}"));
        // Every other vehicle is the scalar loop, bit for bit.
        for (i, ambient) in ambients.iter().enumerate().filter(|(i, _)| *i != bad) {
            let mut cl = ClosedLoop::new(&config, *ambient).unwrap();
            cl.advance_to(60.0).unwrap();
            assert_eq!(ensemble.status(i), VehicleStatus::Flying);
            assert_eq!(
                bits(ensemble.time_s(), &ensemble.state(i), &ensemble.held_output(i)),
                bits(cl.time_s(), cl.state(), cl.held_output()),
                "vehicle {i} beside the diverged one, {}",
                isa.name()
            );
        }
    }
}

#[test]
fn a_diverged_vehicle_keeps_finite_commands_and_the_clock_goes_on() {
    // A lone vehicle (seven padding lanes beside it) that diverges: the
    // ensemble goes on, the vehicle holds the commands of its last sample.
    let config = ClosedLoopConfig::default();
    let ambient = ambients(3)[1];
    let mut ensemble = Ensemble::new(&config, &[ambient]).unwrap();
    ensemble.advance_to(1.0).unwrap();
    let mut s = ensemble.state(0);
    s.vector[10] = 1e200;
    ensemble.set_state(0, &s);
    ensemble.advance_to(1.5).unwrap();
    assert_eq!(ensemble.status(0), VehicleStatus::Diverged { time_s: 1.0 });
    assert_eq!(ensemble.time_s(), 1.5, "the clock goes on");
    assert!(
        ensemble
            .held_output(0)
            .rotor_speed_cmd_rad_s
            .iter()
            .all(|w| w.is_finite())
    );
}

#[test]
fn bad_ambients_and_times_are_refused() {
    let config = ClosedLoopConfig::default();
    let mut list = ambients(10);
    list[9].pressure_pa = f64::NAN;
    let err = Ensemble::new(&config, &list).unwrap_err();
    assert!(err.name.starts_with("vehicle[9]."), "{err}");
    list[9].pressure_pa = 101_325.0;
    list[4].temperature_k = -3.0;
    assert!(
        Ensemble::new(&config, &list)
            .unwrap_err()
            .name
            .starts_with("vehicle[4].")
    );
    assert!(Ensemble::new(&config, &[]).is_err());
    let mut ensemble = Ensemble::new(&config, &ambients(2)).unwrap();
    ensemble.advance_to(1.0).unwrap();
    assert!(ensemble.advance_to(0.5).is_err());
    assert!(ensemble.advance_to(f64::NAN).is_err());
    assert!(ensemble.advance_to(f64::INFINITY).is_err());
    assert_eq!(ensemble.time_s(), 1.0);
}

#[test]
fn simulate_records_what_the_scalar_simulate_records() {
    // Every recorded signal (Euler angles, commands, reference, lift too),
    // compared through their shortest round-trip text: bit for bit, -0 included.
    let config = ClosedLoopConfig::default();
    let ambients = ambients(3);
    let histories = Ensemble::simulate(&config, &ambients, 25.0, 0.25).unwrap();
    assert_eq!(histories.len(), 3);
    for (history, ambient) in histories.iter().zip(&ambients) {
        let scalar = ClosedLoop::simulate(&config, *ambient, 25.0, 0.25).unwrap();
        assert_eq!(history.samples.len(), 101);
        assert_eq!(format!("{:?}", history.samples), format!("{:?}", scalar.samples));
    }
    assert!(Ensemble::simulate(&config, &ambients, 25.0, 0.0).is_err());
}
