//! The ensemble's lanes against the scalar closed loop, bit for bit
//! (docs/model.md section 7, Timing: the same sampling and RK4 in both), for
//! every instruction set this processor has (each with its own lane-group
//! width), across a change of instruction set or of one vehicle's ambient
//! mid-run, and a diverging lane that leaves the others alone.

use hexa_airship_model::control::ControllerOutput;
use hexa_airship_model::params::Ambient;
use hexa_airship_model::physics::PlantState;
use hexa_airship_model::sim::{BASELINE_LANES, ClosedLoop, ClosedLoopConfig, Ensemble, InstructionSet, VehicleStatus};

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

/// The lanes per group the ensemble's kernel for `isa` flies.
fn width_of(isa: InstructionSet) -> usize {
    match isa {
        InstructionSet::Baseline => BASELINE_LANES,
        InstructionSet::Avx2 => 4,
        InstructionSet::Avx512 => 8,
    }
}

/// Everything a vehicle of an ensemble holds, as bits: [`bits`] and its
/// remembered rotor commands, status, lift and ambient.
fn vehicle_bits(e: &Ensemble, i: usize) -> Vec<u64> {
    let mut v = bits(e.time_s(), &e.state(i), &e.held_output(i));
    v.extend(e.previous_rotor_cmd_rad_s(i).map(f64::to_bits));
    v.push(e.status(i).diverged_at_s().unwrap_or(-1.0).to_bits());
    v.push(e.lift_n(i).to_bits());
    v.push(e.ambients()[i].temperature_k.to_bits());
    v.push(e.ambients()[i].pressure_pa.to_bits());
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
    // Groups of 4 (AVX2) and 8 (AVX-512): one lane, a partial group, full
    // groups, one vehicle more than a full group, several groups.
    for n in [1, 3, 4, 5, 8, 9, 17] {
        let ambients = ambients(n);
        let scalar: Vec<_> = ambients.iter().map(|a| scalar_run(&config, *a)).collect();
        // The vehicles really differ: their lift and their end positions.
        assert!(n == 1 || scalar[0][4] != scalar[n - 1][4]);
        for (k, isa) in isas.iter().enumerate() {
            let mut ensemble = Ensemble::new(&config, &ambients).unwrap();
            assert_eq!(ensemble.len(), n);
            ensemble.set_instruction_set(*isa).unwrap();
            assert_eq!(ensemble.lanes_per_group(), width_of(*isa), "{}", isa.name());
            assert_eq!(ensemble.lane_groups(), n.div_ceil(width_of(*isa)));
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
    let n = 2 * Ensemble::new(&config, &ambients(1)).unwrap().lanes_per_group() + 1;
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
    // The diverging vehicle shares its group with others on each side:
    // vehicles 4-7 in groups of 4, 0-7 in groups of 8.
    let n = 11;
    let ambients = ambients(n);
    let bad = 5;
    for isa in InstructionSet::supported() {
        let mut ensemble = Ensemble::new(&config, &ambients).unwrap();
        ensemble.set_instruction_set(isa).unwrap();
        let width = ensemble.lanes_per_group();
        assert!(bad % width > 0 && bad % width < width - 1 && bad < n - 1);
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

#[test]
fn switching_the_instruction_set_mid_run_keeps_every_bit() {
    // The groups are laid out again at each switch (4 lanes for AVX2, 8 for
    // AVX-512, BASELINE_LANES for the baseline): each vehicle flies on as
    // the scalar loop, a diverged one stays diverged with its kept state.
    let config = ClosedLoopConfig::default();
    let isas = InstructionSet::supported();
    for n in [1, 3, 4, 5, 9] {
        let ambients = ambients(n);
        let scalar: Vec<_> = ambients.iter().map(|a| scalar_run(&config, *a)).collect();
        for first in 0..isas.len() {
            let mut ensemble = Ensemble::new(&config, &ambients).unwrap();
            let mut out = vec![
                (0..n)
                    .map(|i| bits(ensemble.time_s(), &ensemble.state(i), &ensemble.held_output(i)))
                    .collect::<Vec<_>>(),
            ];
            for (k, t) in INSTANTS.iter().enumerate() {
                let isa = isas[(first + k) % isas.len()];
                let before: Vec<_> = (0..n).map(|i| vehicle_bits(&ensemble, i)).collect();
                ensemble.set_instruction_set(isa).unwrap();
                assert_eq!(ensemble.instruction_set(), isa);
                assert_eq!(ensemble.lanes_per_group(), width_of(isa));
                let after: Vec<_> = (0..n).map(|i| vehicle_bits(&ensemble, i)).collect();
                assert_eq!(before, after, "N = {n}, switched to {} before {t} s", isa.name());
                ensemble.advance_to(*t).unwrap();
                out.push(
                    (0..n)
                        .map(|i| bits(ensemble.time_s(), &ensemble.state(i), &ensemble.held_output(i)))
                        .collect(),
                );
            }
            for (i, expected) in scalar.iter().enumerate() {
                for (j, instant) in expected.iter().enumerate() {
                    assert_eq!(&out[j][i], instant, "N = {n}, vehicle {i}, instant {j}, from {first}");
                }
            }
        }
    }
    // A diverged vehicle carried over: its status, kept state and commands.
    let ambients = ambients(5);
    let mut ensemble = Ensemble::new(&config, &ambients).unwrap();
    ensemble.advance_to(1.0).unwrap();
    let mut s = ensemble.state(3);
    s.vector[10] = 1e200;
    ensemble.set_state(3, &s);
    ensemble.advance_to(2.0).unwrap();
    assert_eq!(ensemble.status(3), VehicleStatus::Diverged { time_s: 1.0 });
    for isa in isas.iter().rev().chain(&isas) {
        let before: Vec<_> = (0..5).map(|i| vehicle_bits(&ensemble, i)).collect();
        ensemble.set_instruction_set(*isa).unwrap();
        assert_eq!(before, (0..5).map(|i| vehicle_bits(&ensemble, i)).collect::<Vec<_>>());
        let t = ensemble.time_s() + 0.5;
        ensemble.advance_to(t).unwrap();
        assert_eq!(ensemble.status(3), VehicleStatus::Diverged { time_s: 1.0 });
        assert_eq!(ensemble.state(3).vector.map(f64::to_bits), s.vector.map(f64::to_bits));
    }
}

#[test]
fn a_changed_ambient_changes_its_vehicle_alone_as_a_new_ensemble_would_have_it() {
    let config = ClosedLoopConfig::default();
    let n = 9; // vehicle 5 shares its group with others in groups of 4 and of 8
    let (changed, t_change, t_end) = (5, 20.0, 60.0);
    let new_ambient = Ambient {
        temperature_k: 301.0,
        pressure_pa: 96_500.0,
    };
    let old = ambients(n);
    let mut moved = old.clone();
    moved[changed] = new_ambient;
    for isa in InstructionSet::supported() {
        let mut ensemble = Ensemble::new(&config, &old).unwrap();
        ensemble.set_instruction_set(isa).unwrap();
        ensemble.advance_to(t_change).unwrap();
        let before: Vec<_> = (0..n).map(|i| vehicle_bits(&ensemble, i)).collect();
        ensemble.set_ambient(changed, new_ambient).unwrap();
        let after: Vec<_> = (0..n).map(|i| vehicle_bits(&ensemble, i)).collect();
        for i in (0..n).filter(|i| *i != changed) {
            assert_eq!(
                before[i],
                after[i],
                "vehicle {i} beside the changed one, {}",
                isa.name()
            );
        }
        // The changed one keeps its state, commands and status; its lift and
        // ambient are those of a plant built at the new ambient.
        let lift_len = before[changed].len() - 3;
        assert_eq!(before[changed][..lift_len], after[changed][..lift_len]);
        let fresh = ClosedLoop::new(&config, new_ambient).unwrap();
        assert_eq!(ensemble.lift_n(changed).to_bits(), fresh.plant().lift_n().to_bits());
        assert_ne!(before[changed][lift_len], after[changed][lift_len], "the lift changed");
        assert_eq!(ensemble.ambients()[changed], new_ambient);

        // An ensemble built at the new ambients and given the same dynamics
        // flies the same bits, every vehicle.
        let mut built = Ensemble::new(&config, &moved).unwrap();
        built.set_instruction_set(isa).unwrap();
        built.set_clock(ensemble.time_s(), ensemble.grid(), *ensemble.reference());
        for i in 0..n {
            built.set_state(i, &ensemble.state(i));
            built.set_held_output(i, &ensemble.held_output(i));
            built.set_previous_rotor_cmd_rad_s(i, ensemble.previous_rotor_cmd_rad_s(i));
        }
        ensemble.advance_to(t_end).unwrap();
        built.advance_to(t_end).unwrap();
        for i in 0..n {
            assert_eq!(
                vehicle_bits(&ensemble, i),
                vehicle_bits(&built, i),
                "vehicle {i}, {}",
                isa.name()
            );
        }
        // And the scalar loop whose plant changed its ambient at the same
        // instant (Plant::set_ambient, an independent path) agrees.
        let mut scalar = ClosedLoop::new(&config, old[changed]).unwrap();
        scalar.advance_to(t_change).unwrap();
        scalar.set_ambient(new_ambient).unwrap();
        scalar.advance_to(t_end).unwrap();
        assert_eq!(
            bits(
                ensemble.time_s(),
                &ensemble.state(changed),
                &ensemble.held_output(changed)
            ),
            bits(scalar.time_s(), scalar.state(), scalar.held_output()),
            "{}",
            isa.name()
        );
    }
}

#[test]
fn a_refused_ambient_changes_nothing() {
    let config = ClosedLoopConfig::default();
    let mut ensemble = Ensemble::new(&config, &ambients(3)).unwrap();
    ensemble.advance_to(1.0).unwrap();
    let before: Vec<_> = (0..3).map(|i| vehicle_bits(&ensemble, i)).collect();
    let thin = Ambient {
        temperature_k: 300.0,
        pressure_pa: 1.0, // far too thin to lift the hull
    };
    let err = ensemble.set_ambient(1, thin).unwrap_err();
    assert!(err.name.starts_with("vehicle[1]."), "{err}");
    let nan = Ambient {
        temperature_k: f64::NAN,
        pressure_pa: 101_325.0,
    };
    assert!(
        ensemble
            .set_ambient(2, nan)
            .unwrap_err()
            .name
            .starts_with("vehicle[2].")
    );
    assert_eq!(ensemble.set_ambient(3, ambients(1)[0]).unwrap_err().name, "vehicle");
    assert_eq!(before, (0..3).map(|i| vehicle_bits(&ensemble, i)).collect::<Vec<_>>());
}

#[test]
#[should_panic(expected = "vehicle 3 of an ensemble of 3 vehicles")]
fn a_padding_lane_is_no_vehicle() {
    // Vehicle 3 would be a padding lane of the first group.
    let ensemble = Ensemble::new(&ClosedLoopConfig::default(), &ambients(3)).unwrap();
    let _ = ensemble.state(3);
}
