//! The docs/importers.md example for the Rust `fmi` crate:
//! `HexaAirship.fmu` flown over the 150 s mission at 1 ms, final position printed.
//! `cargo run --profile importer -p hexa_airship_rust_fmi_importer --example closed_loop`

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let import: Fmi2Import = fmi::import::from_path("target/fmu/HexaAirship.fmu")?;
    let vr = |name: &str| {
        import
            .model_description()
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
            .ok_or(format!("no variable {name}"))
    };
    let position = [vr("r[1]")?, vr("r[2]")?, vr("r[3]")?];
    let mut airship = import.instantiate_cs("airship", false, false)?;
    airship.setup_experiment(None, 0.0, None)?;
    airship.enter_initialization_mode()?;
    airship.exit_initialization_mode()?;
    for k in 0..150_000 {
        let (t, t_next) = (k as f64 / 1000.0, (k + 1) as f64 / 1000.0);
        airship.do_step(t, t_next - t, true)?;
    }
    let mut r = [0.0; 3];
    airship.get_real(&position, &mut r)?;
    println!("r(150 s) = {r:?} m");
    airship.terminate()?;
    Ok(())
}
