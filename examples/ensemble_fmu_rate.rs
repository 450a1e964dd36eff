//! Missions per second of `HexaAirshipEnsemble` flown through its FMI 3.0 C
//! entry points (in-process, as a master calls them) against the library
//! ensemble and N scalar closed loops, for one N:
//!
//! ```sh
//! cargo run --release --example ensemble_fmu_rate -- N [duration_s] [step_s] [fmu|library|scalar]
//! ```
//!
//! The FMU path: instantiate, `N` in Configuration Mode, `T_amb[N]` and
//! `p_amb[N]` as arrays, then per communication step `fmi3DoStep` and one
//! `fmi3GetFloat64` of all eight output arrays (14 N values). The library
//! path: `Ensemble::advance_to` on the same communication grid, reading the
//! same outputs. The scalar path: N `ClosedLoop`s on the same grid, split
//! over the same threads. Prints the wall time of each and missions per
//! second scaled to the nominal 150 s mission; the instruction set is the
//! ensemble's default (`InstructionSet::preferred`). A fourth argument runs
//! one path only (for `valgrind --tool=callgrind`: instruction counts).

use hexa_airship::fmi::EnsembleFmu;
use hexa_airship::fmi::core::Model;
use hexa_airship::fmi::fmi3::Fmi3Description;
use hexa_airship::fmi::fmi3::entry::{
    fmi3DoStep, fmi3EnterConfigurationMode, fmi3EnterInitializationMode, fmi3ExitConfigurationMode,
    fmi3ExitInitializationMode, fmi3FreeInstance, fmi3GetFloat64, fmi3InstantiateCoSimulation, fmi3SetFloat64,
    fmi3SetUInt64,
};
use hexa_airship::fmi::fmi3::types::{Fmi3InstanceHandle, Fmi3Status};
use hexa_airship_model::params::Ambient;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig, Ensemble, InstructionSet};
use std::ffi::CString;
use std::time::Instant;

const MISSION_S: f64 = 150.0;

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

fn ok(status: Fmi3Status, call: &str) {
    assert!(matches!(status, Fmi3Status::Ok), "{call}: {status:?}");
}

/// A call that may warn and go on: at the hottest, thinnest ambients of the
/// range a vehicle cannot hover within `F_max[3]` (warned when initialization
/// ends) and its thrust saturates (warned by the step at which it becomes sustained).
fn ok_or_warning(status: Fmi3Status, call: &str) {
    assert!(
        matches!(status, Fmi3Status::Ok | Fmi3Status::Warning),
        "{call}: {status:?}"
    );
}

/// The value reference of `name` in the ensemble's table.
fn vr(name: &str) -> u32 {
    let table = EnsembleFmu::build_table().expect("table");
    table.value_reference(name).expect("a variable of the ensemble")
}

/// The FMU flown through its C entry points; returns a value of the last step.
#[allow(unsafe_code)]
fn through_fmu(ambients: &[Ambient], duration_s: f64, step_s: f64) -> f64 {
    let n = ambients.len();
    let table = EnsembleFmu::build_table().expect("table");
    let token = CString::new(Fmi3Description::of::<EnsembleFmu>(&table).expect("description").token).expect("token");
    let name = CString::new("rate").expect("name");
    // SAFETY: valid strings, no callbacks; the instance is used by this thread only and freed.
    unsafe {
        let c: Fmi3InstanceHandle = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null(), "instantiated");
        ok(fmi3EnterConfigurationMode(c), "enter configuration");
        ok(fmi3SetUInt64(c, &vr("N"), 1, &(n as u64), 1), "N");
        ok(fmi3ExitConfigurationMode(c), "exit configuration");
        let t: Vec<f64> = ambients.iter().map(|a| a.temperature_k).collect();
        let p: Vec<f64> = ambients.iter().map(|a| a.pressure_pa).collect();
        ok(fmi3SetFloat64(c, &vr("T_amb"), 1, t.as_ptr(), n), "T_amb");
        ok(fmi3SetFloat64(c, &vr("p_amb"), 1, p.as_ptr(), n), "p_amb");
        ok(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, duration_s),
            "init",
        );
        ok_or_warning(fmi3ExitInitializationMode(c), "exit init");
        let outputs: Vec<u32> = ["r", "v", "phi", "theta", "psi", "F_cmd", "T_cmd", "F_b"]
            .iter()
            .map(|name| vr(name))
            .collect();
        let mut values = vec![0.0; 14 * n];
        let steps = (duration_s / step_s).round() as usize;
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        for k in 0..steps {
            let status = fmi3DoStep(
                c,
                k as f64 * step_s,
                step_s,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            );
            ok_or_warning(status, "step");
            ok(
                fmi3GetFloat64(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr(), values.len()),
                "outputs",
            );
        }
        fmi3FreeInstance(c);
        values[2]
    }
}

/// The library ensemble on the same grid, reading the same outputs.
fn through_library(ambients: &[Ambient], duration_s: f64, step_s: f64) -> f64 {
    let mut ensemble = Ensemble::new(&ClosedLoopConfig::default(), ambients).expect("valid ambients");
    let steps = (duration_s / step_s).round() as usize;
    let mut sum = 0.0;
    for k in 1..=steps {
        ensemble.advance_to(k as f64 * step_s).expect("a valid end time");
        for i in 0..ambients.len() {
            let s = ensemble.state(i);
            sum += s.position().z + s.euler().psi + ensemble.held_output(i).force_magnitude_cmd_n;
        }
    }
    sum
}

/// N scalar closed loops on the same grid, split over `threads`.
fn scalar_loops(ambients: &[Ambient], duration_s: f64, step_s: f64, threads: usize) -> f64 {
    let per_thread = ambients.len().div_ceil(threads);
    let steps = (duration_s / step_s).round() as usize;
    std::thread::scope(|scope| {
        let runs: Vec<_> = ambients
            .chunks(per_thread)
            .map(|chunk| {
                scope.spawn(move || {
                    let config = ClosedLoopConfig::default();
                    let mut loops: Vec<ClosedLoop> = chunk
                        .iter()
                        .map(|a| ClosedLoop::new(&config, *a).expect("valid"))
                        .collect();
                    for k in 1..=steps {
                        for cl in &mut loops {
                            cl.advance_to(k as f64 * step_s).expect("a valid end time");
                        }
                    }
                    loops.iter().map(|cl| cl.state().position().z).sum::<f64>()
                })
            })
            .collect();
        runs.into_iter().map(|r| r.join().expect("a scalar thread")).sum()
    })
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().map_or(100, |a| a.parse().expect("N: a positive integer"));
    let duration_s: f64 = args.get(1).map_or(15.0, |a| a.parse().expect("duration in s"));
    let step_s: f64 = args
        .get(2)
        .map_or(0.01, |a| a.parse().expect("communication step in s"));
    let ambients = ambients(n);
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
    println!(
        "N = {n}, {duration_s} s of the mission, communication step {step_s} s, {} kernel, {threads} threads",
        InstructionSet::preferred().name()
    );
    let report = |what: &str, wall_s: f64| {
        let missions_per_s = n as f64 * duration_s / MISSION_S / wall_s;
        println!("{what:>28}: {wall_s:8.3} s wall, {missions_per_s:8.2} missions/s (150 s missions)");
    };
    let only = args.get(3).map(String::as_str);
    let runs = only.is_none_or(|p| p == "fmu");
    if runs {
        let start = Instant::now();
        std::hint::black_box(through_fmu(&ambients, duration_s, step_s));
        report("FMU (fmi3 C entry points)", start.elapsed().as_secs_f64());
    }
    if only.is_none_or(|p| p == "library") {
        let start = Instant::now();
        std::hint::black_box(through_library(&ambients, duration_s, step_s));
        report("library Ensemble", start.elapsed().as_secs_f64());
    }
    if only.is_none_or(|p| p == "scalar") {
        let start = Instant::now();
        std::hint::black_box(scalar_loops(&ambients, duration_s, step_s, threads));
        report("scalar ClosedLoop x N", start.elapsed().as_secs_f64());
    }
}
