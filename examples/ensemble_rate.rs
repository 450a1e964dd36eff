//! Missions per second of the ensemble for one N and instruction set:
//!
//! ```sh
//! cargo run --release --example ensemble_rate -- 100 avx512 [threads] [duration_s]
//! ```
//!
//! flies the nominal mission (150 s unless given) for N vehicles at ambients
//! over 263-323 K, 70-105 kPa, and prints N, the instruction set, the threads,
//! the wall time and N / wall time. Under callgrind (a short DURATION_S, so
//! that it finishes quickly) it gives the ensemble's instruction count.

use hexa_airship_model::params::Ambient;
use hexa_airship_model::sim::{ClosedLoopConfig, Ensemble, InstructionSet};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().map_or(100, |a| a.parse().expect("N: a positive integer"));
    let isa = match args.get(1).map(String::as_str) {
        None => InstructionSet::preferred(),
        Some(name) => *InstructionSet::ALL
            .iter()
            .find(|isa| isa.name() == name)
            .expect("instruction set: baseline, avx2 or avx512"),
    };
    let threads: Option<usize> = args.get(2).map(|a| a.parse().expect("threads: a positive integer"));
    let duration_s: f64 = args.get(3).map_or(150.0, |a| a.parse().expect("duration in s"));
    let ambients: Vec<Ambient> = (0..n)
        .map(|i| {
            let u = (i as f64 + 0.5) / n as f64;
            Ambient {
                temperature_k: 263.15 + 60.0 * u,
                pressure_pa: 70_000.0 + 35_000.0 * (1.0 - u),
            }
        })
        .collect();
    let start = Instant::now();
    let mut ensemble = Ensemble::new(&ClosedLoopConfig::default(), &ambients).expect("valid ambients");
    ensemble.set_instruction_set(isa).expect("a supported instruction set");
    if let Some(t) = threads {
        ensemble.set_threads(t);
    }
    ensemble.advance_to(duration_s).expect("a valid end time");
    let wall_s = start.elapsed().as_secs_f64();
    println!(
        "N = {n}, {}, {} threads, {duration_s} s mission: {wall_s:.3} s wall, {:.1} missions/s",
        isa.name(),
        ensemble.threads(),
        n as f64 / wall_s
    );
}
