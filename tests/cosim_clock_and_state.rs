//! Issue 18, defects 1, 3, 4 and 7, through the version-neutral session that
//! both FMI bindings drive (`fmi2DoStep` and `fmi3DoStep` call
//! `Session::do_step`; `DeSerializeFMUstate` calls `Session::deserialize`):
//! a communication point of -inf, crafted saved states, flights that depend
//! on the absolute start time, and values printed in full decimal expansion.

use hexa_airship::fmi::core::hash::fnv1a64;
use hexa_airship::fmi::core::{CoSimulation, Model, ModelState, Session, Status};
use hexa_airship::fmi::{ClosedLoopFmu, ControllerFmu, EnsembleFmu, PlantFmu};
use serde_json::Value;

mod support;
use support::{Messages, session, vr};

/// A co-simulation session of `M` in step mode, started at `start_s`.
fn started<M: Model>(start_s: f64, stop_s: Option<f64>) -> (Session<M>, Messages) {
    let (mut s, messages) = session::<M>();
    assert_eq!(s.setup_experiment("setup", start_s, stop_s), Status::Ok);
    assert_eq!(s.enter_initialization_mode("init"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
    (s, messages)
}

/// `n` steps of `dt_s`, each from the time the FMU reports.
fn steps<M: CoSimulation>(s: &mut Session<M>, n: usize, dt_s: f64) {
    for k in 0..n {
        let t = s.last_successful_time_s();
        assert_eq!(s.do_step("step", t, dt_s), Status::Ok, "step {k} from t = {t} s");
    }
}

/// All values of the variable `name`: every row of an array, or the scalars
/// `name[1]`, `name[2]`, ... of a vector in an FMI 2.0 table.
fn all<M: Model>(s: &mut Session<M>, name: &str) -> Vec<f64> {
    let vrs: Vec<u32> = match s.table().value_reference(name) {
        Some(v) => vec![v],
        None => (1..)
            .map_while(|i| s.table().value_reference(&format!("{name}[{i}]")))
            .collect(),
    };
    assert!(!vrs.is_empty(), "{}: no variable {name}", M::IDENTIFIER);
    let mut values = vec![0.0; s.values_named(&vrs).unwrap()];
    assert_eq!(s.get_real_values("get", &vrs, &mut values), Status::Ok, "{name}");
    values
}

fn last_message(messages: &Messages) -> String {
    messages.lock().unwrap().last().cloned().unwrap_or_default()
}

// Defect 1 ------------------------------------------------------------------

fn minus_infinity_is_refused<M: CoSimulation>() {
    let (mut s, messages) = started::<M>(0.0, None);
    steps(&mut s, 13, 0.01);
    let before = s.last_successful_time_s();
    assert_eq!(
        s.do_step("step", f64::NEG_INFINITY, 0.01),
        Status::Error,
        "{}: DoStep(-inf, 0.01)",
        M::IDENTIFIER
    );
    let message = last_message(&messages);
    assert!(message.contains("-inf") && message.contains("finite"), "{message}");
    assert_eq!(
        s.last_successful_time_s(),
        before,
        "{}: the clock is kept",
        M::IDENTIFIER
    );
    assert!(s.time_s().is_finite());
}

#[test]
fn regression_cosim_minus_infinity_communication_point_is_refused() {
    minus_infinity_is_refused::<PlantFmu>();
    minus_infinity_is_refused::<ControllerFmu>();
    minus_infinity_is_refused::<ClosedLoopFmu>();
    minus_infinity_is_refused::<EnsembleFmu>();
}

// Defect 3 ------------------------------------------------------------------

/// `bytes` (a serialized state) with its JSON payload edited by `edit` and
/// its lengths and checksum recomputed as `fmu_state::encode` computes them.
fn forge(bytes: &[u8], edit: impl Fn(&mut Value)) -> Vec<u8> {
    let key_len = u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize;
    let payload_at = 12 + key_len + 8;
    let payload_len = u64::from_le_bytes(bytes[12 + key_len..payload_at].try_into().unwrap()) as usize;
    let mut payload: Value = serde_json::from_slice(&bytes[payload_at..payload_at + payload_len]).unwrap();
    let original = payload.clone();
    edit(&mut payload);
    assert_ne!(payload, original, "the edit must change something");
    let edited = serde_json::to_vec(&payload).unwrap();
    let mut out = bytes[..12 + key_len].to_vec();
    out.extend_from_slice(&(edited.len() as u64).to_le_bytes());
    out.extend_from_slice(&edited);
    let checksum = fnv1a64(&out);
    out.extend_from_slice(&checksum.to_le_bytes());
    out
}

/// Sets every field `key` anywhere in `v` with `f`.
fn edit_all(v: &mut Value, key: &str, f: &impl Fn(&mut Value)) {
    match v {
        Value::Object(map) => {
            for (k, x) in map.iter_mut() {
                if k == key {
                    f(x);
                } else {
                    edit_all(x, key, f);
                }
            }
        }
        Value::Array(items) => items.iter_mut().for_each(|x| edit_all(x, key, f)),
        _ => {}
    }
}

/// The state of a session of `M` after ten steps of 10 ms, as bytes.
fn saved_after_steps<M: CoSimulation>(stop_s: Option<f64>) -> Vec<u8> {
    let (mut s, _) = started::<M>(0.0, stop_s);
    steps(&mut s, 10, 0.01);
    s.serialize(&s.snapshot()).unwrap()
}

/// Asserts that the forged state is refused, with a message naming `words`.
fn refused<M: CoSimulation>(bytes: &[u8], what: &str, words: &str) {
    let (s, _) = session::<M>();
    match s.deserialize(bytes) {
        Ok(_) => panic!("{}: a state with {what} was accepted", M::IDENTIFIER),
        Err(message) => assert!(message.contains(words), "{}: {what}: {message}", M::IDENTIFIER),
    }
}

fn crafted_times_are_refused<M: CoSimulation>() {
    let genuine = saved_after_steps::<M>(None);
    let (s, _) = session::<M>();
    assert!(s.deserialize(&genuine).is_ok(), "{}: the genuine state", M::IDENTIFIER);
    let far = forge(&genuine, |p| p["time_s"] = Value::from(1e300));
    refused::<M>(&far, "time 1e300", "1e300");
    let both = forge(&genuine, |p| {
        p["time_s"] = Value::from(1e300);
        p["elapsed_s"] = Value::from(1e300);
    });
    refused::<M>(&both, "time and time since the start 1e300", "");
    let with_stop = saved_after_steps::<M>(Some(0.1));
    let past_stop = forge(&with_stop, |p| {
        p["time_s"] = Value::from(0.5);
        p["elapsed_s"] = Value::from(0.5);
    });
    refused::<M>(&past_stop, "a time past the stop time", "stop time");
}

#[test]
fn regression_cosim_crafted_saved_state_with_a_far_time_is_refused() {
    crafted_times_are_refused::<PlantFmu>();
    crafted_times_are_refused::<ControllerFmu>();
    crafted_times_are_refused::<ClosedLoopFmu>();
    crafted_times_are_refused::<EnsembleFmu>();
}

fn crafted_commands_are_refused<M: CoSimulation>() {
    let genuine = saved_after_steps::<M>(None);
    let negative_force = forge(&genuine, |p| {
        edit_all(p, "force_magnitude_cmd_n", &|x| *x = Value::from(-1.0));
    });
    refused::<M>(&negative_force, "F_cmd = -1", "F_cmd");
    let huge_roll = forge(&genuine, |p| {
        edit_all(p, "attitude_cmd", &|x| x["phi"] = Value::from(1e300));
    });
    refused::<M>(&huge_roll, "phi_cmd = 1e300", "phi_cmd");
}

#[test]
fn regression_cosim_crafted_saved_state_with_held_commands_out_of_range_is_refused() {
    crafted_commands_are_refused::<ControllerFmu>();
    crafted_commands_are_refused::<ClosedLoopFmu>();
}

#[test]
fn regression_cosim_crafted_saved_state_off_the_controller_grid_is_refused() {
    // The closed loop at 0.1 s has committed the samples at 0, 1, ..., 100 ms.
    let genuine = saved_after_steps::<ClosedLoopFmu>(None);
    let behind = forge(&genuine, |p| {
        edit_all(p, "committed_samples", &|x| *x = Value::from(3u64));
    });
    refused::<ClosedLoopFmu>(&behind, "3 samples at 0.1 s", "samples");
    let ahead = forge(&genuine, |p| {
        edit_all(p, "committed_samples", &|x| *x = Value::from(u64::MAX / 2));
    });
    refused::<ClosedLoopFmu>(&ahead, "2^63 samples at 0.1 s", "samples");
}

#[test]
fn regression_cosim_a_step_below_the_clock_resolution_is_refused() {
    // At 1e300 s, t + 10 ms rounds back to t: the step is refused with the
    // reason, not taken as a step of nothing (or integrated towards 1e300 s).
    let (mut s, messages) = started::<ClosedLoopFmu>(1e300, None);
    assert_eq!(s.do_step("step", 1e300, 0.01), Status::Error);
    let message = last_message(&messages);
    assert!(message.contains("1e300") && message.contains("resolution"), "{message}");
    // At 4e12 s one ulp is 0.5 ms: a step of 10 us rounds away too.
    let (mut s, messages) = started::<ClosedLoopFmu>(4e12, None);
    assert_eq!(s.do_step("step", 4e12, 1e-5), Status::Error);
    assert!(
        last_message(&messages).contains("resolution"),
        "{}",
        last_message(&messages)
    );
    assert_eq!(s.last_successful_time_s(), 4e12);
}

// Defect 4 ------------------------------------------------------------------

/// The outputs `names` of `M` after each of `n` steps of `dt_s` from `start_s`.
fn flight<M: CoSimulation>(start_s: f64, n: usize, dt_s: f64, names: &[&str]) -> Vec<Vec<u64>> {
    let (mut s, _) = started::<M>(start_s, None);
    let mut outputs = Vec::with_capacity(n);
    for k in 1..=n {
        let t = s.last_successful_time_s();
        assert_eq!(
            s.do_step("step", t, dt_s),
            Status::Ok,
            "{}: step {k} from t0 = {start_s} s",
            M::IDENTIFIER
        );
        let row = names
            .iter()
            .flat_map(|name| all(&mut s, name))
            .map(f64::to_bits)
            .collect();
        outputs.push(row);
    }
    outputs
}

/// Asserts that the flight from `start_s` equals the one from 0 bit for bit at every output.
fn same_flight<M: CoSimulation>(start_s: f64, n: usize, names: &[&str]) {
    let from_zero = flight::<M>(0.0, n, 0.01, names);
    let from_start = flight::<M>(start_s, n, 0.01, names);
    for (k, (a, b)) in from_zero.iter().zip(&from_start).enumerate() {
        assert_eq!(
            a,
            b,
            "{}: step {} from t0 = {start_s} s differs from the flight from 0",
            M::IDENTIFIER,
            k + 1
        );
    }
}

#[test]
fn regression_cosim_closed_loop_flight_does_not_depend_on_the_start_time() {
    let outputs = ["r", "v", "phi", "theta", "psi", "F_cmd", "T_cmd", "r_ref"];
    // 30 s of the nominal mission: from 1e9 s it jumped at step 111 and was
    // discarded at 112; from 1e12 s it ended 3.7 m away.
    same_flight::<ClosedLoopFmu>(1e9, 3000, &outputs);
    same_flight::<ClosedLoopFmu>(1e12, 3000, &outputs);
}

#[test]
fn regression_cosim_plant_controller_and_ensemble_do_not_depend_on_the_start_time() {
    same_flight::<PlantFmu>(1e9, 200, &["r", "v", "phi"]);
    same_flight::<ControllerFmu>(1e9, 200, &["F_cmd", "r_ref", "T_cmd"]);
    same_flight::<EnsembleFmu>(1e9, 300, &["r", "v", "F_cmd"]);
}

// Defect 7 ------------------------------------------------------------------

#[test]
fn regression_messages_print_extreme_values_in_their_shortest_form() {
    let (mut s, messages) = session::<ClosedLoopFmu>();
    for (name, x, short) in [("Ts", 1e-300, "1e-300"), ("V", f64::MAX, "1.7976931348623157e308")] {
        let v = vr(&s, name);
        assert_eq!(s.set_real("fmi2SetReal", &[v], &[x]), Status::Error, "{name} = {x:e}");
        let message = last_message(&messages);
        assert!(message.contains(short), "{message}");
        assert!(message.len() < 100, "{} characters: {message}", message.len());
        assert_eq!(s.reset("fmi2Reset"), Status::Ok);
    }
}
