//! The docs/importers.md example for the Rust `fmi` crate, FMI 3.0:
//! `fmi3/HexaAirship.fmu` flown over the 150 s mission at 1 ms, final position printed.
//! `cargo run --profile importer -p hexa_airship_rust_fmi_importer --example closed_loop_fmi3`

use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // rust-fmi 0.8.0 spells the <BaseUnit> exponents K and A in lower case and
    // refuses the standard's attributes: unpack the archive and hand it the XML
    // with those two names respelled (tests/rust_fmi_importer/src/fmi3.rs).
    let import = hexa_airship_rust_fmi_importer::fmi3::import("target/fmu/fmi3/HexaAirship.fmu".as_ref())?;
    let mut airship = import.instantiate_cs("airship", false, false, false, false, &[])?;
    airship.enter_initialization_mode(None, 0.0, None)?;
    airship.exit_initialization_mode()?;
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..150_000 {
        let (t, t_next) = (k as f64 / 1000.0, (k + 1) as f64 / 1000.0);
        airship.do_step(t, t_next - t, true, &mut event, &mut terminate, &mut early, &mut last)?;
    }
    let mut r = [0.0; 3];
    airship.get_float64(&[0, 1, 2], &mut r)?; // r[1..3]: value references 0, 1, 2
    println!("r(150 s) = {r:?} m");
    airship.terminate()?;
    Ok(())
}
