//! The nominal 150 s mission against its trajectory recorded before the speed
//! work of issue 10 (`tests/data/nominal_mission_trajectory.bin.gz`): at every
//! 0.01 s output instant every state and every controller command must agree
//! within the tolerances of [`COLUMNS`] (1e-9 m for positions, 1e-10 rad for
//! angles). A faster derivative or controller may reorder floating-point
//! operations, never change what the model computes.
//!
//! # The file
//! gzip of: the magic `HXTRAJ01`, the row count (u32 LE), the difference order
//! `k` (u8), the column count (u8); per column its name (u8 length + ASCII) and
//! its storage quantum (f64 LE); then column after column, the values as
//! integers `round(x / quantum)`, differenced `k` times along time (the first
//! entries kept), zigzag-mapped and written as LEB128 varints. Each quantum is
//! 1/1000 of the column's tolerance, so storage costs 0.05 % of it (plus a few ulps).
//!
//! Re-record (only when the model is changed on purpose, and say so in the
//! commit): `cargo test --release --test trajectory_regression -- --ignored`
//! writes `target/nominal_mission_trajectory.bin.gz`; copy it over the file in
//! `tests/data/`.

use flate2::Compression;
use flate2::read::GzDecoder;
use flate2::write::GzEncoder;
use hexa_airship_model::params::Ambient;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig};
use std::io::{Read, Write};
use std::path::Path;

/// Output interval, s, and the number of intervals in the 150 s mission.
const OUTPUT_INTERVAL_S: f64 = 0.01;
const INTERVALS: usize = 15_000;
const DURATION_S: f64 = 150.0;
const MAGIC: &[u8; 8] = b"HXTRAJ01";
/// Finite-difference order of the stored integers (order 5 is the smallest
/// file for this mission's smooth signals sampled every 10 ms).
const DIFFERENCE_ORDER: u8 = 5;

/// One recorded signal: its name, how to read it, the agreement required.
struct Column {
    name: &'static str,
    tolerance: f64,
    read: fn(&ClosedLoop) -> f64,
}

macro_rules! column {
    ($name:expr, $tol:expr, $read:expr) => {
        Column {
            name: $name,
            tolerance: $tol,
            read: $read,
        }
    };
}

/// Positions to 1e-9 m and angles to 1e-10 rad (issue 10); the other bounds
/// are as tight relative to each signal's size: velocities 1e-10 m/s, body
/// rates 1e-9 rad/s, rotor speeds and their commands 1e-7 rad/s (1.4e-10 of
/// hover), forces and torques 1e-9 N and N m.
const COLUMNS: &[Column] = &[
    column!("r1_m", 1e-9, |c| c.state().position().x),
    column!("r2_m", 1e-9, |c| c.state().position().y),
    column!("r3_m", 1e-9, |c| c.state().position().z),
    column!("v1_m_s", 1e-10, |c| c.state().velocity().x),
    column!("v2_m_s", 1e-10, |c| c.state().velocity().y),
    column!("v3_m_s", 1e-10, |c| c.state().velocity().z),
    column!("phi_rad", 1e-10, |c| c.state().euler().phi),
    column!("theta_rad", 1e-10, |c| c.state().euler().theta),
    column!("psi_rad", 1e-10, |c| c.state().euler().psi),
    column!("Omega1_rad_s", 1e-9, |c| c.state().body_rate().x),
    column!("Omega2_rad_s", 1e-9, |c| c.state().body_rate().y),
    column!("Omega3_rad_s", 1e-9, |c| c.state().body_rate().z),
    column!("omega1_rad_s", 1e-7, |c| c.state().rotor_speeds()[0]),
    column!("omega2_rad_s", 1e-7, |c| c.state().rotor_speeds()[1]),
    column!("omega3_rad_s", 1e-7, |c| c.state().rotor_speeds()[2]),
    column!("omega4_rad_s", 1e-7, |c| c.state().rotor_speeds()[3]),
    column!("omega5_rad_s", 1e-7, |c| c.state().rotor_speeds()[4]),
    column!("omega6_rad_s", 1e-7, |c| c.state().rotor_speeds()[5]),
    column!("omega_cmd1_rad_s", 1e-7, |c| c.held_output().rotor_speed_cmd_rad_s[0]),
    column!("omega_cmd2_rad_s", 1e-7, |c| c.held_output().rotor_speed_cmd_rad_s[1]),
    column!("omega_cmd3_rad_s", 1e-7, |c| c.held_output().rotor_speed_cmd_rad_s[2]),
    column!("omega_cmd4_rad_s", 1e-7, |c| c.held_output().rotor_speed_cmd_rad_s[3]),
    column!("omega_cmd5_rad_s", 1e-7, |c| c.held_output().rotor_speed_cmd_rad_s[4]),
    column!("omega_cmd6_rad_s", 1e-7, |c| c.held_output().rotor_speed_cmd_rad_s[5]),
    column!("F_cmd1_N", 1e-9, |c| c.held_output().force_cmd_g_n.x),
    column!("F_cmd2_N", 1e-9, |c| c.held_output().force_cmd_g_n.y),
    column!("F_cmd3_N", 1e-9, |c| c.held_output().force_cmd_g_n.z),
    column!("F_cmd_N", 1e-9, |c| c.held_output().force_magnitude_cmd_n),
    column!("T_cmd1_N_m", 1e-9, |c| c.held_output().torque_cmd_b_n_m.x),
    column!("T_cmd2_N_m", 1e-9, |c| c.held_output().torque_cmd_b_n_m.y),
    column!("T_cmd3_N_m", 1e-9, |c| c.held_output().torque_cmd_b_n_m.z),
    column!("phi_cmd_rad", 1e-10, |c| c.held_output().attitude_cmd.phi),
    column!("theta_cmd_rad", 1e-10, |c| c.held_output().attitude_cmd.theta),
    column!("psi_cmd_rad", 1e-10, |c| c.held_output().attitude_cmd.psi),
];

/// Storage quantum of a column: 1/1000 of its tolerance.
fn quantum(column: &Column) -> f64 {
    column.tolerance * 1e-3
}

/// Flies the nominal mission and reads every column at every output instant,
/// on the same grid as `ClosedLoop::simulate`: `columns[c][i]` at `t_i`.
fn fly() -> Vec<Vec<f64>> {
    let mut cl = ClosedLoop::new(&ClosedLoopConfig::default(), Ambient::NOMINAL).unwrap();
    let mut columns = vec![Vec::with_capacity(INTERVALS + 1); COLUMNS.len()];
    for i in 0..=INTERVALS {
        if i > 0 {
            cl.advance_to((i as f64 * OUTPUT_INTERVAL_S).min(DURATION_S)).unwrap();
        }
        for (values, column) in columns.iter_mut().zip(COLUMNS) {
            values.push((column.read)(&cl));
        }
    }
    columns
}

/// A decoded recording: column names, quanta and values.
struct Recording {
    names: Vec<String>,
    quanta: Vec<f64>,
    values: Vec<Vec<f64>>,
}

fn zigzag(n: i64) -> u64 {
    ((n << 1) ^ (n >> 63)) as u64
}

fn unzigzag(z: u64) -> i64 {
    ((z >> 1) as i64) ^ -((z & 1) as i64)
}

fn encode(columns: &[Vec<f64>]) -> Vec<u8> {
    let mut raw = Vec::new();
    raw.extend_from_slice(MAGIC);
    raw.extend_from_slice(&(columns[0].len() as u32).to_le_bytes());
    raw.push(DIFFERENCE_ORDER);
    raw.push(COLUMNS.len() as u8);
    for column in COLUMNS {
        raw.push(column.name.len() as u8);
        raw.extend_from_slice(column.name.as_bytes());
        raw.extend_from_slice(&quantum(column).to_le_bytes());
    }
    for (values, column) in columns.iter().zip(COLUMNS) {
        let q = quantum(column);
        let mut ints: Vec<i64> = values.iter().map(|x| (x / q).round() as i64).collect();
        for _ in 0..DIFFERENCE_ORDER {
            for i in (1..ints.len()).rev() {
                ints[i] -= ints[i - 1];
            }
        }
        for n in ints {
            let mut z = zigzag(n);
            loop {
                let byte = (z & 0x7f) as u8;
                z >>= 7;
                if z == 0 {
                    raw.push(byte);
                    break;
                }
                raw.push(byte | 0x80);
            }
        }
    }
    let mut gz = GzEncoder::new(Vec::new(), Compression::best());
    gz.write_all(&raw).unwrap();
    gz.finish().unwrap()
}

fn decode(compressed: &[u8]) -> Recording {
    let mut raw = Vec::new();
    GzDecoder::new(compressed).read_to_end(&mut raw).unwrap();
    let mut at = 0usize;
    let mut take = |n: usize| {
        let bytes = &raw[at..at + n];
        at += n;
        bytes.to_vec()
    };
    assert_eq!(&take(8)[..], MAGIC, "not a trajectory file");
    let rows = u32::from_le_bytes(take(4).try_into().unwrap()) as usize;
    let order = take(1)[0];
    let column_count = take(1)[0] as usize;
    let mut names = Vec::new();
    let mut quanta = Vec::new();
    for _ in 0..column_count {
        let len = take(1)[0] as usize;
        names.push(String::from_utf8(take(len)).unwrap());
        quanta.push(f64::from_le_bytes(take(8).try_into().unwrap()));
    }
    let mut values = Vec::new();
    for q in &quanta {
        let mut ints = Vec::with_capacity(rows);
        for _ in 0..rows {
            let (mut z, mut shift) = (0u64, 0);
            loop {
                let byte = take(1)[0];
                z |= u64::from(byte & 0x7f) << shift;
                shift += 7;
                if byte & 0x80 == 0 {
                    break;
                }
            }
            ints.push(unzigzag(z));
        }
        for _ in 0..order {
            for i in 1..ints.len() {
                ints[i] += ints[i - 1];
            }
        }
        values.push(ints.iter().map(|&n| n as f64 * q).collect());
    }
    assert_eq!(at, raw.len(), "trailing bytes in the trajectory file");
    Recording { names, quanta, values }
}

fn recording_path() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/nominal_mission_trajectory.bin.gz")
}

#[test]
fn nominal_mission_matches_the_recorded_trajectory() {
    let recorded = decode(&std::fs::read(recording_path()).unwrap());
    let names: Vec<&str> = COLUMNS.iter().map(|c| c.name).collect();
    assert_eq!(recorded.names, names, "the recording holds other columns");
    assert!(recorded.values.iter().all(|v| v.len() == INTERVALS + 1));
    let flown = fly();
    let mut failures = Vec::new();
    for ((column, now), before) in COLUMNS.iter().zip(&flown).zip(&recorded.values) {
        let (worst_i, worst) = now
            .iter()
            .zip(before)
            // A NaN counts as an infinite difference.
            .map(|(a, b)| if a.is_nan() { f64::INFINITY } else { (a - b).abs() })
            .enumerate()
            .fold((0, 0.0f64), |acc, (i, e)| if e > acc.1 { (i, e) } else { acc });
        println!(
            "{:>16}: largest difference {worst:.3e} at t = {:.2} s (tolerance {:.0e})",
            column.name,
            worst_i as f64 * OUTPUT_INTERVAL_S,
            column.tolerance
        );
        if worst > column.tolerance {
            failures.push(format!("{} differs by {worst:e} at sample {worst_i}", column.name));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_recording_is_the_nominal_mission_flown() {
    // Guards the file itself (not the code): the vehicle starts at rest at the
    // origin, follows the five legs of docs/model.md section 8 and ends the
    // 150 s near (0, 0, 5) m, with the rotors near the 704 rad/s hover.
    let recorded = decode(&std::fs::read(recording_path()).unwrap());
    let at = |name: &str, t: f64| {
        let c = recorded.names.iter().position(|n| n == name).unwrap();
        recorded.values[c][(t / OUTPUT_INTERVAL_S).round() as usize]
    };
    assert_eq!((at("r1_m", 0.0), at("r2_m", 0.0), at("r3_m", 0.0)), (0.0, 0.0, 0.0));
    assert!((at("r3_m", 30.0) - 5.0).abs() < 0.05);
    assert!((at("r1_m", 60.0) - 5.0).abs() < 0.05);
    assert!((at("r2_m", 90.0) - 5.0).abs() < 0.05);
    assert!(at("r1_m", 120.0).abs() < 0.05);
    assert!(at("r2_m", 150.0).abs() < 0.05 && (at("r3_m", 150.0) - 5.0).abs() < 0.05);
    assert!((at("omega1_rad_s", 150.0) - 704.0).abs() < 1.0);
    for (q, column) in recorded.quanta.iter().zip(COLUMNS) {
        assert_eq!(*q, quantum(column), "{}", column.name);
    }
}

#[test]
fn the_codec_keeps_every_value_within_half_a_quantum() {
    // An offset of either sign, a jump, a ramp and a slow sine, scaled so that
    // a column of tolerance 1e-9 spans about +-10 (positions, forces) and one
    // of 1e-7 about +-1000 (rotor speeds): order-5 differences and zigzag must
    // undo exactly, whatever the signs.
    let rows = 200;
    let columns: Vec<Vec<f64>> = COLUMNS
        .iter()
        .enumerate()
        .map(|(c, column)| {
            let scale = column.tolerance * 1e10;
            (0..rows)
                .map(|i| {
                    let t = i as f64 * 0.01;
                    let jump = if i > 50 { -3.0 } else { 0.0 };
                    let offset = (c as f64 - 17.0) / 3.0;
                    scale * (offset + jump + 0.5 * t + (0.7 * t + c as f64).sin() * 1e-3)
                })
                .collect()
        })
        .collect();
    let decoded = decode(&encode(&columns));
    for ((column, before), after) in COLUMNS.iter().zip(&columns).zip(&decoded.values) {
        for (a, b) in before.iter().zip(after) {
            // Half a quantum of rounding, plus the few ulps of x / q and n q.
            let bound = 0.5 * quantum(column) + 4.0 * f64::EPSILON * a.abs();
            assert!((a - b).abs() <= bound, "{}: {a} vs {b}", column.name);
        }
    }
}

#[test]
#[ignore = "tool: records the trajectory to target/; see the module documentation"]
fn record_the_nominal_mission() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/nominal_mission_trajectory.bin.gz");
    std::fs::write(&path, encode(&fly())).unwrap();
    println!("wrote {}", path.display());
}
