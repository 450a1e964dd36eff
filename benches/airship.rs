//! Named benchmark scenes: (a) one plant-derivative evaluation, (b) one 1 ms
//! closed-loop step (controller sample + RK4 step), (c) the whole 150 s
//! nominal mission at h = 1 ms, (d) the same mission flown through the FMU's
//! FMI 2.0 C entry points in-process (instantiate, 150 000 steps of 1 ms each
//! with `fmi2SetReal` of the 6 inputs, `fmi2DoStep` and `fmi2GetReal` of the
//! 45 outputs, free), for `HexaAirship` and for the `HexaPassThrough`
//! baseline (the FMI layer alone). Run with `make bench`.

mod common;

use common::fmu_driver::FmuRun;
use criterion::{Criterion, black_box, criterion_group, criterion_main};
use hexa_airship::fmi::{ClosedLoopFmu, PassThroughFmu};
use hexa_airship_model::params::{Ambient, VehicleParams};
use hexa_airship_model::physics::{Plant, PlantInput, PlantState};
use hexa_airship_model::sim::{ClosedLoop, ClosedLoopConfig};
use nalgebra::Vector3;

fn plant_derivative(c: &mut Criterion) {
    let plant = Plant::new(VehicleParams::default(), Ambient::NOMINAL).unwrap();
    let mut state = PlantState::at_rest(Vector3::new(1.0, 2.0, 3.0), 0.3, 700.0);
    state.vector[3] = 0.4;
    state.vector[10] = 0.1;
    let input = PlantInput::uniform(710.0);
    c.bench_function("a_plant_derivative", |b| {
        b.iter(|| plant.derivative(black_box(&state), black_box(&input)))
    });
}

fn closed_loop_step(c: &mut Criterion) {
    let mut cl = ClosedLoop::new(&ClosedLoopConfig::default(), Ambient::NOMINAL).unwrap();
    let mut t = 0.0;
    c.bench_function("b_closed_loop_1ms_step", |b| {
        b.iter(|| {
            t += 1e-3;
            cl.advance_to(black_box(t)).unwrap();
        })
    });
}

fn nominal_mission(c: &mut Criterion) {
    let config = ClosedLoopConfig::default();
    let mut group = c.benchmark_group("c_nominal_mission");
    group.sample_size(20);
    group.bench_function("150s_h1ms", |b| {
        b.iter(|| {
            let mut cl = ClosedLoop::new(black_box(&config), Ambient::NOMINAL).unwrap();
            cl.advance_to(150.0).unwrap();
            cl.state().position()
        })
    });
    group.finish();
}

/// Inputs set per step: HexaAirship's six disturbance inputs (the
/// pass-through sets as many).
const INPUTS_SET: usize = 6;

fn fmu_through_c_abi(c: &mut Criterion) {
    let mut group = c.benchmark_group("d_fmu_c_abi_150000_steps_1ms");
    group.sample_size(10);
    group.bench_function("HexaAirship", |b| {
        b.iter(|| FmuRun::start::<ClosedLoopFmu>(INPUTS_SET).fly(black_box(150_000), 1e-3))
    });
    group.bench_function("HexaPassThrough", |b| {
        b.iter(|| FmuRun::start::<PassThroughFmu>(INPUTS_SET).fly(black_box(150_000), 1e-3))
    });
    group.finish();
}

criterion_group!(
    benches,
    plant_derivative,
    closed_loop_step,
    nominal_mission,
    fmu_through_c_abi
);
criterion_main!(benches);
