//! Flies an FMU the way a co-simulation master does, through its FMI 2.0 C
//! entry points (the exported functions of the library, called in-process):
//! instantiate, initialize, then per communication step `fmi2SetReal` of the
//! inputs, `fmi2DoStep` and `fmi2GetReal` of every output; free. Shared by the
//! criterion scene (`benches/airship.rs`) and the instruction-count driver
//! (`tools/fmu_steps.rs`).

use hexa_airship::fmi::core::{Causality, Kind, Model};
use hexa_airship::fmi::fmi2::Fmi2Description;
use hexa_airship::fmi::fmi2::entry::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance, fmi2GetReal,
    fmi2Instantiate, fmi2SetReal, fmi2SetupExperiment,
};
use hexa_airship::fmi::fmi2::types::{FMI2_CO_SIMULATION, Fmi2CallbackFunctions, Fmi2Component, Fmi2Status};
use std::ffi::CString;

/// A running FMU instance and the value references it exchanges.
pub struct FmuRun {
    component: Fmi2Component,
    inputs: Vec<u32>,
    input_values: Vec<f64>,
    outputs: Vec<u32>,
    output_values: Vec<f64>,
    time_s: f64,
}

fn ok(status: Fmi2Status, call: &str) {
    assert_eq!(status, Fmi2Status::Ok, "{call}");
}

impl FmuRun {
    /// Instantiates `M` (co-simulation, by its GUID, no logger) and takes it
    /// through initialization at t = 0 with its start values. It will set its
    /// first `max_inputs` Real inputs (to 0) and read every Real output.
    pub fn start<M: Model>(max_inputs: usize) -> Self {
        let table = M::build_table().expect("table");
        let guid = Self::guid_of::<M>();
        let real_scalars = |causality| {
            table
                .scalars()
                .iter()
                .enumerate()
                .filter(|(_, s)| {
                    let v = &table.variables()[s.variable];
                    v.causality == causality && matches!(v.kind, Kind::Real { .. })
                })
                .map(|(vr, _)| vr as u32)
                .collect::<Vec<u32>>()
        };
        let mut inputs = real_scalars(Causality::Input);
        inputs.truncate(max_inputs);
        let outputs = real_scalars(Causality::Output);
        let component = instantiate(&guid);
        assert!(!component.is_null(), "fmi2Instantiate of {}", M::IDENTIFIER);
        // SAFETY: a live instance.
        unsafe {
            ok(
                fmi2SetupExperiment(component, 0, 0.0, 0.0, 0, 0.0),
                "fmi2SetupExperiment",
            );
            ok(fmi2EnterInitializationMode(component), "fmi2EnterInitializationMode");
            ok(fmi2ExitInitializationMode(component), "fmi2ExitInitializationMode");
        }
        Self {
            component,
            input_values: vec![0.0; inputs.len()],
            inputs,
            output_values: vec![0.0; outputs.len()],
            outputs,
            time_s: 0.0,
        }
    }

    /// The FMI 2.0 GUID of `M`, as a master reads it from the model description.
    #[allow(dead_code)] // not every includer of this file uses every function
    pub fn guid_of<M: Model>() -> CString {
        let table = M::build_table().expect("table");
        CString::new(Fmi2Description::of::<M>(&table).expect("description").guid).expect("guid")
    }

    /// One `fmi2Instantiate` (co-simulation, no logger) of the model `guid`
    /// names and its `fmi2FreeInstance`; true if the instance was created.
    #[allow(dead_code)] // not every includer of this file uses every function
    pub fn instantiate_and_free(guid: &CString) -> bool {
        let component = instantiate(guid);
        // SAFETY: null or a live instance, freed once.
        unsafe { fmi2FreeInstance(component) };
        !component.is_null()
    }

    /// `steps` communication steps of `step_s`: set the inputs, step, get
    /// the outputs. Returns the sum of the last outputs (so that nothing is
    /// optimised away).
    pub fn fly(&mut self, steps: usize, step_s: f64) -> f64 {
        let first = (self.time_s / step_s).round() as usize;
        for k in first..first + steps {
            // SAFETY: a live instance; arrays of the lengths given.
            unsafe {
                ok(
                    fmi2SetReal(
                        self.component,
                        self.inputs.as_ptr(),
                        self.inputs.len(),
                        self.input_values.as_ptr(),
                    ),
                    "fmi2SetReal",
                );
                ok(fmi2DoStep(self.component, self.time_s, step_s, 1), "fmi2DoStep");
                ok(
                    fmi2GetReal(
                        self.component,
                        self.outputs.as_ptr(),
                        self.outputs.len(),
                        self.output_values.as_mut_ptr(),
                    ),
                    "fmi2GetReal",
                );
            }
            self.time_s = (k + 1) as f64 * step_s;
        }
        self.output_values.iter().sum()
    }
}

/// `fmi2Instantiate` in co-simulation with no callbacks: the instance or null.
fn instantiate(guid: &CString) -> Fmi2Component {
    let functions = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new("bench").expect("name");
    // SAFETY: NUL-terminated strings and valid callbacks that outlive the call.
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        )
    }
}

impl Drop for FmuRun {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(self.component) };
    }
}
