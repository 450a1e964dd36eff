//! The benchmarks' pass-through baseline: served by the same FMI 2.0 entry
//! points as the product FMUs (found by its GUID), outputs equal to inputs,
//! and kept out of the product's model list, model descriptions and FMUs.

use hexa_airship::fmi::core::Model;
use hexa_airship::fmi::fmi2::Fmi2Description;
use hexa_airship::fmi::fmi2::entry::*;
use hexa_airship::fmi::fmi2::types::*;
use hexa_airship::fmi::models::registry::identifiers;
use hexa_airship::fmi::{PASS_THROUGH_WIDTH, PassThroughFmu, bench_model_documents, model_documents};
use std::ffi::CString;

#[test]
fn the_pass_through_is_a_bench_model_not_a_product_one() {
    let product: Vec<&str> = model_documents().unwrap().iter().map(|d| d.identifier).collect();
    assert_eq!(product, identifiers());
    assert!(!product.contains(&PassThroughFmu::IDENTIFIER));
    let bench: Vec<&str> = bench_model_documents().unwrap().iter().map(|d| d.identifier).collect();
    assert_eq!(bench, [PassThroughFmu::IDENTIFIER]);
}

#[test]
fn fmi2_instantiate_finds_it_by_guid_and_its_outputs_are_its_inputs() {
    let table = PassThroughFmu::build_table().unwrap();
    let guid = CString::new(Fmi2Description::of::<PassThroughFmu>(&table).unwrap().guid).unwrap();
    let vr = |name: String| table.value_reference(&name).unwrap();
    let u: Vec<u32> = (1..=PASS_THROUGH_WIDTH).map(|i| vr(format!("u[{i}]"))).collect();
    let y: Vec<u32> = (1..=PASS_THROUGH_WIDTH).map(|i| vr(format!("y[{i}]"))).collect();
    let functions = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new("pass").unwrap();
    let inputs: Vec<f64> = (0..PASS_THROUGH_WIDTH).map(|i| 1.5 * i as f64 - 20.0).collect();
    let mut outputs = vec![f64::NAN; PASS_THROUGH_WIDTH];
    // SAFETY: valid strings, callbacks and arrays of the lengths given; the instance is freed once.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
        for k in 0..3 {
            assert_eq!(fmi2SetReal(c, u.as_ptr(), u.len(), inputs.as_ptr()), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, k as f64 * 0.01, 0.01, 1), Fmi2Status::Ok);
            assert_eq!(
                fmi2GetReal(c, y.as_ptr(), y.len(), outputs.as_mut_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(outputs, inputs);
        }
        // An output cannot be set.
        assert_eq!(fmi2SetReal(c, y.as_ptr(), 1, inputs.as_ptr()), Fmi2Status::Error);
        fmi2FreeInstance(c);
    }
}
