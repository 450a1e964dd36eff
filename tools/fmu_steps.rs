//! The instruction-count driver of `tools/instruction_count.sh`: flies one
//! scene for a given number of communication steps, so that the script can
//! run it twice (N and 2N steps) under callgrind and divide the difference
//! by N, which cancels process start-up, instantiation and initialization.
//!
//! ```text
//! fmu_steps SCENE STEPS STEP_S
//!   airship       HexaAirship through its FMI 2.0 C entry points: per step
//!                 fmi2SetReal of its 6 inputs, fmi2DoStep, fmi2GetReal of its 45 outputs
//!   pass-through  HexaPassThrough the same way (6 inputs set, 45 outputs got): the FMI layer alone
//!   core          the same closed loop without FMI (ClosedLoop::advance_to per step)
//!   derivative    STEPS plant derivatives at the state of the criterion scene (STEP_S unused)
//!   instantiate   STEPS times fmi2Instantiate + fmi2FreeInstance of HexaAirship (STEP_S unused)
//! ```

#[path = "../benches/common/fmu_driver.rs"]
mod fmu_driver;

use fmu_driver::FmuRun;
use hexa_airship::fmi::{ClosedLoopFmu, PassThroughFmu};
use hexa_airship_model::params::{Ambient, VehicleParams};
use hexa_airship_model::physics::{Plant, PlantInput, PlantState};
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig};
use nalgebra::Vector3;
use std::hint::black_box;
use std::process::ExitCode;

/// Inputs set per step: HexaAirship's six disturbance inputs.
const INPUTS_SET: usize = 6;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let parsed = match args.as_slice() {
        [scene, steps, step] => steps
            .parse::<usize>()
            .ok()
            .zip(step.parse::<f64>().ok())
            .map(|p| (scene.as_str(), p)),
        _ => None,
    };
    let Some((scene, (steps, step_s))) = parsed else {
        eprintln!("usage: fmu_steps airship|pass-through|core|derivative|instantiate STEPS STEP_S");
        return ExitCode::FAILURE;
    };
    let checksum = match scene {
        "airship" => FmuRun::start::<ClosedLoopFmu>(INPUTS_SET).fly(steps, step_s),
        "pass-through" => FmuRun::start::<PassThroughFmu>(INPUTS_SET).fly(steps, step_s),
        "core" => {
            let mut cl = ClosedLoop::new(&ClosedLoopConfig::default(), Ambient::NOMINAL).expect("closed loop");
            for k in 1..=steps {
                cl.advance_to(black_box(k as f64 * step_s)).expect("step");
            }
            cl.state().position().sum()
        }
        "instantiate" => {
            let guid = FmuRun::guid_of::<ClosedLoopFmu>();
            (0..steps)
                .map(|_| f64::from(u8::from(FmuRun::instantiate_and_free(black_box(&guid)))))
                .sum()
        }
        "derivative" => {
            // The state and input of the criterion scene `a_plant_derivative`.
            let plant = Plant::new(VehicleParams::default(), Ambient::NOMINAL).expect("plant");
            let mut state = PlantState::at_rest(Vector3::new(1.0, 2.0, 3.0), 0.3, 700.0);
            state.vector[3] = 0.4;
            state.vector[10] = 0.1;
            let input = PlantInput::uniform(710.0);
            (0..steps)
                .map(|_| plant.derivative(black_box(&state), black_box(&input)).vector[3])
                .sum()
        }
        _ => {
            eprintln!("fmu_steps: unknown scene {scene} (airship, pass-through, core, derivative or instantiate)");
            return ExitCode::FAILURE;
        }
    };
    println!("{checksum}");
    ExitCode::SUCCESS
}
