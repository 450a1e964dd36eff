//! The Rust `fmi` crate (FMI 3.0 co-simulation: `fmi3InstantiateCoSimulation`,
//! `fmi3GetFloat64`, `fmi3DoStep`) flies the nominal mission with
//! the closed-loop FMU and with the plant + controller pair; both must equal the
//! core library's run (`airship_mission`). The pair is coupled in feedthrough
//! order, the closed-loop FMU's own, so the tolerance is tight.

use hexa_airship_rust_fmi_importer::nominal::Version;
use hexa_airship_rust_fmi_importer::{flights, fmi3, nominal};

/// Tight agreement: the same coupling order as the core's closed loop.
const TIGHT_M: f64 = 1e-12;

#[test]
fn closed_loop_fmu_equals_the_core_run() {
    let core = nominal::core_nominal_run().expect("core run");
    let fmu = flights::closed_loop(fmi3::start, Version::Fmi3).expect("closed-loop flight");
    assert_eq!(fmu.time_s.len(), 15_001);
    let difference = fmu.largest_difference_m(&core);
    println!("rust-fmi FMI 3.0 closed loop vs core: {difference:e} m");
    assert!(difference <= TIGHT_M, "{difference:e} m");
}

#[test]
fn plant_and_controller_pair_equals_the_core_run() {
    let core = nominal::core_nominal_run().expect("core run");
    let pair = flights::pair(fmi3::start, Version::Fmi3).expect("pair flight");
    let difference = pair.largest_difference_m(&core);
    println!("rust-fmi FMI 3.0 pair (feedthrough order) vs core: {difference:e} m");
    assert!(difference <= TIGHT_M, "{difference:e} m");
    // The mission was flown: it ends at P5 = (0, 0, 5) m within 5 cm.
    let end = pair.position_m.last().expect("samples");
    assert!(end[0].hypot(end[1]) < 0.05 && (end[2] - 5.0).abs() < 0.05, "{end:?}");
}
