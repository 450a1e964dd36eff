//! The nominal mission: where the FMUs and the core's command-line program are,
//! the core library's run, and the position trajectory runs are compared by.

use std::path::PathBuf;
use std::process::Command;

pub const PLANT: &str = "HexaAirshipPlant";
pub const CLOSED_LOOP: &str = "HexaAirship";
pub const STOP_TIME_S: f64 = 150.0;
pub const STEP_S: f64 = 0.001;
/// Steps of the mission and steps between two records (10 ms).
pub const STEPS: usize = 150_000;
pub const RECORD_EVERY: usize = 10;
pub const POSITION: [&str; 3] = ["r[1]", "r[2]", "r[3]"];

/// The k-th communication point: the double nearest to k ms (as libcosim's
/// integer nanoseconds give it). `k * 0.001` is an ulp off it for some k; the
/// FMUs compare instants with a tolerance, so either clock flies the same mission.
pub fn grid_time_s(k: usize) -> f64 {
    k as f64 / 1000.0
}

fn repository() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The FMI version of an archive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    /// `target/fmu/<model>.fmu`.
    Fmi2,
    /// `target/fmu/fmi3/<model>.fmu`.
    Fmi3,
}

/// The archive of `model` for `version` (built by `make fmus`).
pub fn fmu_path(model: &str, version: Version) -> PathBuf {
    let directory = repository().join("target/fmu");
    match version {
        Version::Fmi2 => directory,
        Version::Fmi3 => directory.join("fmi3"),
    }
    .join(format!("{model}.fmu"))
}

/// Position of B in S_G (m) at the record instants, s.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory {
    pub time_s: Vec<f64>,
    pub position_m: Vec<[f64; 3]>,
}

impl Trajectory {
    /// The largest position difference over the mission, m; the record instants must agree.
    pub fn largest_difference_m(&self, other: &Trajectory) -> f64 {
        assert_eq!(self.time_s.len(), other.time_s.len(), "record instants differ");
        let mut worst = 0.0_f64;
        for (k, (a, b)) in self.position_m.iter().zip(&other.position_m).enumerate() {
            assert!(
                (self.time_s[k] - other.time_s[k]).abs() < 1e-9,
                "record instants differ at {k}"
            );
            for i in 0..3 {
                worst = worst.max((a[i] - b[i]).abs());
            }
        }
        worst
    }

    /// CSV with the header `time_s,r1_m,r2_m,r3_m`.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("time_s,r1_m,r2_m,r3_m\n");
        for (t, r) in self.time_s.iter().zip(&self.position_m) {
            out.push_str(&format!("{t:?},{:?},{:?},{:?}\n", r[0], r[1], r[2]));
        }
        out
    }
}

/// The core library's closed-loop run (10 ms records) by its command-line program,
/// built by `make fmus` beside the FMUs' binary (`make mission-bin`).
pub fn core_nominal_run() -> Result<Trajectory, String> {
    let program = repository().join("target/x86_64-unknown-linux-gnu/release/airship_mission");
    let output = Command::new(&program)
        .args(["--output-interval-s", "0.01"])
        .output()
        .map_err(|e| format!("{}: {e}", program.display()))?;
    if !output.status.success() {
        return Err(format!(
            "{} failed: {}",
            program.display(),
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    let text = String::from_utf8(output.stdout).map_err(|e| e.to_string())?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or("empty CSV")?.split(',').collect();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or(format!("no column {name}"))
    };
    let columns = [column("time_s")?, column("r1_m")?, column("r2_m")?, column("r3_m")?];
    let mut trajectory = Trajectory::default();
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        let value = |c: usize| fields[c].parse::<f64>().map_err(|e| format!("{line}: {e}"));
        trajectory.time_s.push(value(columns[0])?);
        trajectory
            .position_m
            .push([value(columns[1])?, value(columns[2])?, value(columns[3])?]);
    }
    Ok(trajectory)
}
