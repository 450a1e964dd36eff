//! Model exchange of the plant through the version-neutral session: the
//! state and derivative variables of the table are the model's state vector
//! and `Plant::derivative`; the declared dependencies (ModelStructure
//! `Derivatives` and `Outputs`) are sound and tight, found by perturbing
//! each state and input; bad vectors are refused, a drifted quaternion is
//! renormalised in the outputs, and a state vector outside the model's
//! domain is discarded when it is set.

use hexa_airship::fmi::PlantFmu;
use hexa_airship::fmi::core::{
    Causality, ExchangeInstance, LogSink, Logger, Model, ModelExchange, ModelState, Session, Status,
};
use hexa_airship_model::frames::{Euler123, quaternion_from_attitude_matrix};
use std::collections::BTreeSet;
use std::sync::{Arc, Mutex};

const N: usize = PlantFmu::STATE_COUNT;

type Messages = Arc<Mutex<Vec<String>>>;

/// A plant session in continuous-time mode.
fn continuous_time() -> (Session<PlantFmu>, Messages) {
    let messages = Messages::default();
    let seen = Arc::clone(&messages);
    let sink: LogSink = Box::new(move |_, _, m| seen.lock().unwrap().push(m.to_owned()));
    let table = Arc::new(PlantFmu::build_table().unwrap());
    let mut s = Session::<PlantFmu>::new(table, Logger::new(Some(sink))).unwrap_or_else(|(_, m)| panic!("{m}"));
    assert_eq!(s.setup_experiment("setup", 0.0, None), Status::Ok);
    assert_eq!(s.enter_initialization_mode("enter"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::EventMode), Status::Ok);
    assert_eq!(s.enter_continuous_time_mode("ct"), Status::Ok);
    assert_eq!(s.state(), ModelState::ContinuousTimeMode);
    (s, messages)
}

/// A state away from every special point: tilted, turning, moving, rotors apart.
fn generic_state() -> [f64; N] {
    let mut x = [0.0; N];
    x[0..3].copy_from_slice(&[1.0, -2.0, 3.0]);
    x[3..6].copy_from_slice(&[0.4, -0.3, 0.2]);
    let d = Euler123 {
        phi: 0.3,
        theta: -0.2,
        psi: 1.1,
    }
    .to_matrix();
    x[6..10].copy_from_slice(quaternion_from_attitude_matrix(&d).coords.as_slice());
    x[10..13].copy_from_slice(&[0.05, -0.08, 0.3]);
    for (i, w) in x[13..19].iter_mut().enumerate() {
        *w = 650.0 + 20.0 * i as f64;
    }
    x
}

/// The inputs set away from zero (commands apart, both disturbances on).
fn set_generic_inputs(s: &mut Session<PlantFmu>) {
    let inputs: Vec<(String, f64)> = (1..=6)
        .map(|i| (format!("omega_cmd[{i}]"), 640.0 + 25.0 * i as f64))
        .chain((1..=3).map(|i| (format!("F_dist[{i}]"), 0.1 * i as f64)))
        .chain((1..=3).map(|i| (format!("T_dist[{i}]"), -0.01 * i as f64)))
        .collect();
    for (name, x) in inputs {
        let vr = s.table().value_reference(&name).unwrap();
        assert_eq!(s.set_real("set", &[vr], &[x]), Status::Ok, "{name}");
    }
}

fn read(s: &mut Session<PlantFmu>, vrs: &[u32]) -> Vec<f64> {
    let mut values = vec![0.0; vrs.len()];
    assert_eq!(s.get_real("get", vrs, &mut values), Status::Ok);
    values
}

#[test]
fn the_state_and_derivative_variables_are_the_models_state_vector_and_derivative() {
    let (mut s, _) = continuous_time();
    set_generic_inputs(&mut s);
    let x = generic_state();
    assert_eq!(s.set_continuous_states("set", &x), Status::Ok);
    let pairs = s.table().continuous_states().to_vec();
    assert_eq!(pairs.len(), N);
    let states: Vec<u32> = pairs.iter().map(|p| p.state).collect();
    let derivatives: Vec<u32> = pairs.iter().map(|p| p.derivative).collect();
    assert_eq!(read(&mut s, &states), x.to_vec());
    let mut dx = [0.0; N];
    assert_eq!(s.get_derivatives("der", &mut dx), Status::Ok);
    assert_eq!(read(&mut s, &derivatives), dx.to_vec());
    // der(r) = v: the first three derivatives are the velocity.
    assert_eq!(dx[0..3], x[3..6]);
    // Each derivative is named after its state, in the state's unit per second.
    for p in &pairs {
        let state = s.table().scalar_name(p.state).unwrap();
        assert_eq!(s.table().scalar_name(p.derivative).unwrap(), format!("der({state})"));
    }
    let mut x_back = [0.0; N];
    assert_eq!(s.get_continuous_states("get", &mut x_back), Status::Ok);
    assert_eq!(x_back, x);
}

/// For every known (continuous state or input): the derivatives and outputs
/// it moves. The pairs found must be exactly the declared ones.
#[test]
fn declared_derivative_and_output_dependencies_are_sound_and_tight() {
    let (mut s, _) = continuous_time();
    set_generic_inputs(&mut s);
    let x = generic_state();
    assert_eq!(s.set_continuous_states("set", &x), Status::Ok);
    let table = PlantFmu::build_table().unwrap();
    let pairs = table.continuous_states().to_vec();
    let states: Vec<u32> = pairs.iter().map(|p| p.state).collect();
    let unknowns: Vec<u32> = (0..table.scalars().len() as u32)
        .filter(|&vr| {
            let (scalar, v) = table.scalar(vr).unwrap();
            v.causality == Causality::Output || scalar.derivative_of.is_some()
        })
        .collect();
    let inputs: Vec<u32> = (0..table.scalars().len() as u32)
        .filter(|&vr| table.scalar(vr).unwrap().1.causality == Causality::Input)
        .collect();
    let baseline = read(&mut s, &unknowns);
    let mut observed = BTreeSet::new();
    for (i, &state) in states.iter().enumerate() {
        let mut nudged = x;
        nudged[i] += 1e-6 * x[i].abs().max(1.0);
        assert_eq!(s.set_continuous_states("set", &nudged), Status::Ok);
        for (&u, (a, b)) in unknowns.iter().zip(read(&mut s, &unknowns).iter().zip(&baseline)) {
            if a.to_bits() != b.to_bits() {
                observed.insert((state, u));
            }
        }
        assert_eq!(s.set_continuous_states("set", &x), Status::Ok);
    }
    for &input in &inputs {
        let before = read(&mut s, &[input])[0];
        assert_eq!(s.set_real("set", &[input], &[before + 1e-3]), Status::Ok);
        for (&u, (a, b)) in unknowns.iter().zip(read(&mut s, &unknowns).iter().zip(&baseline)) {
            if a.to_bits() != b.to_bits() {
                observed.insert((input, u));
            }
        }
        assert_eq!(s.set_real("set", &[input], &[before]), Status::Ok);
    }
    let declared: BTreeSet<(u32, u32)> = unknowns
        .iter()
        .flat_map(|&u| table.scalars()[u as usize].depends_on.iter().map(move |&k| (k, u)))
        .collect();
    let name = |(k, u): &(u32, u32)| {
        format!(
            "{} -> {}",
            table.scalar_name(*k).unwrap(),
            table.scalar_name(*u).unwrap()
        )
    };
    let undeclared: Vec<String> = observed.difference(&declared).map(name).collect();
    let unobserved: Vec<String> = declared.difference(&observed).map(name).collect();
    println!("{} dependencies declared and observed", declared.len());
    assert!(undeclared.is_empty(), "moves but not declared: {undeclared:?}");
    assert!(unobserved.is_empty(), "declared but does not move: {unobserved:?}");
    // No output depends on an input (no feedthrough, the co-simulation view).
    for &(k, u) in &declared {
        let (_, v) = table.scalar(u).unwrap();
        assert!(
            v.causality != Causality::Output || !inputs.contains(&k),
            "{}",
            name(&(k, u))
        );
    }
}

#[test]
fn a_drifted_quaternion_is_renormalised_in_the_outputs_and_discarded_beyond_its_range() {
    let (mut s, messages) = continuous_time();
    let x = generic_state();
    assert_eq!(s.set_continuous_states("set", &x), Status::Ok);
    let names = ["q[1]", "q[2]", "q[3]", "q[4]", "phi", "theta", "psi"];
    let vrs: Vec<u32> = names.iter().map(|n| s.table().value_reference(n).unwrap()).collect();
    let unit = read(&mut s, &vrs);
    let mut dx_unit = [0.0; N];
    assert_eq!(s.get_derivatives("der", &mut dx_unit), Status::Ok);
    // 5 % too long: the same attitude, the same physics.
    let mut drifted = x;
    for q in &mut drifted[6..10] {
        *q *= 1.05;
    }
    assert_eq!(s.set_continuous_states("set", &drifted), Status::Ok);
    let outputs = read(&mut s, &vrs);
    let norm = outputs[..4].iter().map(|q| q * q).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-15, "|q| = {norm}");
    for (a, b) in outputs.iter().zip(&unit) {
        assert!((a - b).abs() < 1e-15, "{a} vs {b}");
    }
    let mut dx = [0.0; N];
    assert_eq!(s.get_derivatives("der", &mut dx), Status::Ok);
    for i in 0..N {
        // dq/dt = 1/2 q (0, Omega) scales with |q|; nothing else changes.
        let expected = if (6..10).contains(&i) {
            1.05 * dx_unit[i]
        } else {
            dx_unit[i]
        };
        assert!(
            (dx[i] - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "{i}: {} vs {expected}",
            dx[i]
        );
    }
    // 20 % too long: no correct integration gets there. The vector is
    // discarded when it is set, and the 5 % one stays.
    let accepted = drifted;
    for q in &mut drifted[6..10] {
        *q *= 1.2 / 1.05;
    }
    assert_eq!(s.set_continuous_states("set", &drifted), Status::Discard);
    assert_eq!(s.state(), ModelState::ContinuousTimeMode, "a discard keeps the state");
    let mut held = [0.0; N];
    assert_eq!(s.get_continuous_states("get", &mut held), Status::Ok);
    assert_eq!(held, accepted);
    assert!(
        messages
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.contains("norm 1.2") && m.contains("q_state")),
        "{:?}",
        messages.lock().unwrap()
    );
}

#[test]
fn bad_state_vectors_and_times_are_refused_by_name() {
    let (mut s, messages) = continuous_time();
    let mut x = generic_state();
    x[11] = f64::NAN;
    assert_eq!(s.set_continuous_states("fmiSetContinuousStates", &x), Status::Error);
    assert!(
        messages
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.contains("Omega[2]") && m.contains("finite"))
    );
    let (mut s, messages) = continuous_time();
    assert_eq!(
        s.set_continuous_states("fmiSetContinuousStates", &[0.0; 5]),
        Status::Error
    );
    assert!(
        messages
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.contains("5 elements") && m.contains("19"))
    );
    let (mut s, _) = continuous_time();
    let mut dx = [0.0; N + 1];
    assert_eq!(s.get_derivatives("fmiGetDerivatives", &mut dx), Status::Error);
    let (mut s, _) = continuous_time();
    assert_eq!(s.set_time("fmiSetTime", f64::INFINITY), Status::Error);
    let (mut s, _) = continuous_time();
    assert_eq!(
        s.get_event_indicators("fmiGetEventIndicators", &mut [0.0; 1]),
        Status::Error
    );
    assert_eq!(s.state(), ModelState::Error);
}

#[test]
fn the_session_clock_follows_set_time_and_nominals_are_positive() {
    let (mut s, _) = continuous_time();
    assert_eq!(s.set_time("fmiSetTime", 12.5), Status::Ok);
    assert_eq!(s.time_s(), 12.5);
    let mut nominal = [0.0; N];
    assert_eq!(
        s.get_nominals("fmiGetNominalsOfContinuousStates", &mut nominal),
        Status::Ok
    );
    assert!(nominal.iter().all(|&n| n > 0.0));
    assert_eq!(s.state_count(), 19);
    assert_eq!(s.event_indicator_count(), 0);
}

/// The state vectors of issue 18 (defect 2) that the model cannot evaluate,
/// each a finite change of [`generic_state`]: a zero, a tiny and a denormal
/// attitude quaternion, and a velocity, body rate or rotor speed of 1e300.
fn unevaluable_states() -> Vec<(&'static str, [f64; N])> {
    let with = |range: std::ops::Range<usize>, value: f64| {
        let mut x = generic_state();
        x[range].fill(value);
        x
    };
    vec![
        ("q = 0", with(6..10, 0.0)),
        ("tiny q", with(6..10, 1e-160)),
        ("denormal q", with(6..10, 5e-324)),
        ("|v| = 1e300", with(3..4, 1e300)),
        ("|Omega| = 1e300", with(11..12, 1e300)),
        ("|omega| = 1e300", with(13..14, 1e300)),
    ]
}

/// Issue 18, defect 2: `SetContinuousStates` took states it cannot evaluate
/// (OK), after which reading `phi` wrote NaN into the caller's array and put
/// the instance in the error state ("please report this as a bug"). Now the
/// set call is discarded with a message naming the offending states, the
/// states stay as they were, and every Real the instance has (outputs,
/// states, derivatives, parameters) still reads finite under OK, as do the
/// derivatives.
#[test]
fn regression_model_exchange_unevaluable_states_are_discarded_at_the_set_call() {
    let reals: Vec<u32> = {
        let table = PlantFmu::build_table().unwrap();
        (0..table.scalars().len() as u32)
            .filter(|&vr| {
                matches!(
                    table.scalar(vr).unwrap().1.kind,
                    hexa_airship::fmi::core::Kind::Real { .. }
                )
            })
            .collect()
    };
    for (what, bad) in unevaluable_states() {
        let (mut s, messages) = continuous_time();
        let good = generic_state();
        assert_eq!(s.set_continuous_states("set", &good), Status::Ok, "{what}");
        messages.lock().unwrap().clear();
        assert_eq!(
            s.set_continuous_states("fmiSetContinuousStates", &bad),
            Status::Discard,
            "{what}"
        );
        assert_eq!(
            s.state(),
            ModelState::ContinuousTimeMode,
            "{what}: a discard keeps the mode"
        );
        let logged = messages.lock().unwrap().join("\n");
        assert!(
            logged.contains("fmiSetContinuousStates") && logged.contains("unchanged"),
            "{what}: {logged}"
        );
        let mut held = [0.0; N];
        assert_eq!(s.get_continuous_states("get", &mut held), Status::Ok, "{what}");
        assert_eq!(held, good, "{what}: the states are the previous ones");
        let mut values = vec![f64::NAN; reals.len()];
        assert_eq!(s.get_real("get", &reals, &mut values), Status::Ok, "{what}");
        assert!(values.iter().all(|v| v.is_finite()), "{what}: {values:?}");
        let mut dx = [f64::NAN; N];
        assert_eq!(s.get_derivatives("der", &mut dx), Status::Ok, "{what}");
        assert!(dx.iter().all(|v| v.is_finite()), "{what}");
        // The instance is usable: the next good vector is taken.
        let mut next = good;
        next[0] += 1.0;
        assert_eq!(s.set_continuous_states("set", &next), Status::Ok, "{what}");
    }
}
