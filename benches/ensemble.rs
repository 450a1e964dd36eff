//! Missions per second of the ensemble (N vehicles in SIMD lanes, spread over
//! the cores) against N scalar closed loops spread over the same threads: the
//! nominal 150 s mission at h = 1 ms, each vehicle at its own (T, p). Run with
//! `make bench-ensemble`; criterion reports the rate as elements (missions)
//! per second.

use criterion::{BenchmarkId, Criterion, Throughput, black_box, criterion_group, criterion_main};
use hexa_airship_model::params::Ambient;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig, Ensemble, InstructionSet};
use std::time::Duration;

const MISSION_S: f64 = 150.0;

/// `n` ambients over 263-323 K and 70-105 kPa.
fn ambients(n: usize) -> Vec<Ambient> {
    (0..n)
        .map(|i| {
            let u = (i as f64 + 0.5) / n as f64;
            Ambient {
                temperature_k: 263.15 + 60.0 * u,
                pressure_pa: 70_000.0 + 35_000.0 * (1.0 - u),
            }
        })
        .collect()
}

fn threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The ensemble's whole mission, built and flown.
fn ensemble_mission(config: &ClosedLoopConfig, ambients: &[Ambient], isa: InstructionSet) -> f64 {
    let mut ensemble = Ensemble::new(config, ambients).unwrap();
    ensemble.set_instruction_set(isa).unwrap();
    ensemble.advance_to(MISSION_S).unwrap();
    ensemble.state(0).position().x
}

/// N scalar missions, split over the threads as the ensemble splits its groups.
fn scalar_missions(config: &ClosedLoopConfig, ambients: &[Ambient]) -> f64 {
    let per_thread = ambients.len().div_ceil(threads());
    std::thread::scope(|scope| {
        let runs: Vec<_> = ambients
            .chunks(per_thread)
            .map(|chunk| {
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|a| {
                            let mut cl = ClosedLoop::new(config, *a).unwrap();
                            cl.advance_to(MISSION_S).unwrap();
                            cl.state().position().x
                        })
                        .sum::<f64>()
                })
            })
            .collect();
        runs.into_iter().map(|r| r.join().unwrap()).sum()
    })
}

fn missions_per_second(c: &mut Criterion) {
    let config = ClosedLoopConfig::default();
    let detected = InstructionSet::preferred();
    let mut group = c.benchmark_group(format!("mission_150s_{}threads", threads()));
    group.sample_size(10).measurement_time(Duration::from_secs(5));
    for n in [8, 100, 1000] {
        let list = ambients(n);
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(
            BenchmarkId::new(format!("ensemble_{}", detected.name()), n),
            &list,
            |b, list| b.iter(|| ensemble_mission(black_box(&config), list, detected)),
        );
    }
    // The scalar rate does not depend on N (beyond filling the threads).
    for n in [8, 100] {
        let list = ambients(n);
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::new("scalar", n), &list, |b, list| {
            b.iter(|| scalar_missions(black_box(&config), list))
        });
    }
    // Every instruction set this processor has, at N = 100.
    let list = ambients(100);
    group.throughput(Throughput::Elements(100));
    for isa in InstructionSet::supported().into_iter().filter(|isa| *isa != detected) {
        group.bench_with_input(
            BenchmarkId::new(format!("ensemble_{}", isa.name()), 100),
            &list,
            |b, list| b.iter(|| ensemble_mission(black_box(&config), list, isa)),
        );
    }
    group.finish();
}

criterion_group!(benches, missions_per_second);
criterion_main!(benches);
