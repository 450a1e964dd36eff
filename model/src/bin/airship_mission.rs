//! Runs a closed-loop mission and writes its time history as CSV.
//!
//! ```text
//! airship_mission [--temperature-k T] [--pressure-pa P] [--config FILE.json]
//!                 [--duration-s S] [--output-interval-s DT] [--out FILE.csv]
//! ```
//! Defaults: the nominal mission at 20 degC, 1 atm, 150 s, every 0.01 s, to
//! standard output. `--config` reads a JSON `ClosedLoopConfig` (any field left
//! out takes the paper's value).

use hexa_airship_model::params::Ambient;
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig};
use std::process::ExitCode;

struct Args {
    ambient: Ambient,
    config: ClosedLoopConfig,
    duration_s: Option<f64>,
    output_interval_s: f64,
    out: Option<String>,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        ambient: Ambient::NOMINAL,
        config: ClosedLoopConfig::default(),
        duration_s: None,
        output_interval_s: 0.01,
        out: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value"));
        let number = |text: String| text.parse::<f64>().map_err(|e| format!("{flag}: {e}"));
        match flag.as_str() {
            "--temperature-k" => args.ambient.temperature_k = number(value()?)?,
            "--pressure-pa" => args.ambient.pressure_pa = number(value()?)?,
            "--duration-s" => args.duration_s = Some(number(value()?)?),
            "--output-interval-s" => args.output_interval_s = number(value()?)?,
            "--out" => args.out = Some(value()?),
            "--config" => {
                let path = value()?;
                let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
                args.config = serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
            }
            "--help" | "-h" => return Err(String::new()),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(args)
}

fn run() -> Result<(), String> {
    let args = parse_args()?;
    let duration = args.duration_s.unwrap_or_else(|| args.config.mission.duration_s());
    let history = ClosedLoop::simulate(&args.config, args.ambient, duration, args.output_interval_s)
        .map_err(|e| e.to_string())?;
    match &args.out {
        Some(path) => {
            if let Some(dir) = std::path::Path::new(path).parent() {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            }
            let file = std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?;
            history
                .write_csv(std::io::BufWriter::new(file))
                .map_err(|e| format!("{path}: {e}"))
        }
        None => history.write_csv(std::io::stdout().lock()).map_err(|e| e.to_string()),
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!(
                "{}usage: airship_mission [--temperature-k T] [--pressure-pa P] [--config FILE.json] [--duration-s S] [--output-interval-s DT] [--out FILE.csv]",
                if message.is_empty() {
                    String::new()
                } else {
                    format!("error: {message}\n")
                }
            );
            ExitCode::from(2)
        }
    }
}
