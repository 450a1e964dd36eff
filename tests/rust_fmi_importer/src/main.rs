//! `fly_with_rust_fmi pair|closed-loop OUT.csv [fmi2|fmi3]`: flies the nominal
//! mission with the Rust `fmi` crate (FMI 2.0 unless `fmi3` is given), writes
//! the position CSV and prints the flight's wall time, s (for the
//! cross-importer table).

use hexa_airship_rust_fmi_importer::flights::{self, Start};
use hexa_airship_rust_fmi_importer::nominal::Version;
use hexa_airship_rust_fmi_importer::{fmi2, fmi3};
use std::process::ExitCode;
use std::time::Instant;

fn run(what: &str, out: &str, version: &str) -> Result<f64, String> {
    let (unit, version): (Start, Version) = match version {
        "fmi2" => (fmi2::start, Version::Fmi2),
        "fmi3" => (fmi3::start, Version::Fmi3),
        _ => return Err(format!("unknown FMI version {version}: fmi2 | fmi3")),
    };
    let start = Instant::now();
    let trajectory = match what {
        "pair" => flights::pair(unit, version)?,
        "closed-loop" => flights::closed_loop(unit, version)?,
        _ => return Err(format!("unknown flight {what}: pair | closed-loop")),
    };
    let seconds = start.elapsed().as_secs_f64();
    std::fs::write(out, trajectory.to_csv()).map_err(|e| format!("{out}: {e}"))?;
    Ok(seconds)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (what, out, version) = match args.as_slice() {
        [what, out] => (what, out, "fmi2"),
        [what, out, version] => (what, out, version.as_str()),
        _ => {
            eprintln!("usage: fly_with_rust_fmi pair|closed-loop OUT.csv [fmi2|fmi3]");
            return ExitCode::FAILURE;
        }
    };
    match run(what, out, version) {
        Ok(seconds) => {
            println!("{seconds}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
