//! Issue 18, defect 5: an ambient inside the declared ranges at which the
//! mission cannot be flown (223.15 K, 50 kPa: hovering needs 57.1 N, the
//! controller's bound F_max[3] is 54.6 N) is told to the user: a Warning at
//! ExitInitializationMode naming the numbers, a Warning from the DoStep at
//! which the vertical force command has been at its bound for
//! `SUSTAINED_SATURATION_S`, and the output `thrust_saturated` (per vehicle
//! in the ensemble). At the nominal ambient and at the hot, thin corner of
//! the paper's box (the tightest flyable one) none of it happens over the
//! whole 150 s mission.

use hexa_airship::fmi::core::{Model, ModelState, Session, Status};
use hexa_airship::fmi::{ClosedLoopFmu, ControllerFmu, EnsembleFmu};
use hexa_airship_model::sim::SUSTAINED_SATURATION_S;

mod support;
use support::{Messages, session, vr};

/// Inside the declared ranges, but the hover thrust exceeds F_max[3].
const UNFLYABLE: (f64, f64) = (223.15, 50_000.0);
/// The nominal ambient.
const NOMINAL: (f64, f64) = (293.15, 101_325.0);
/// The hot, thin corner of the paper's box: hovering needs 53 N of 54.6 N.
const HOT_THIN: (f64, f64) = (313.15, 78_418.0);

const STEP_S: f64 = 0.01;
const MISSION_STEPS: u32 = 15_000;

fn said(messages: &Messages, words: &[&str]) -> bool {
    messages
        .lock()
        .unwrap()
        .iter()
        .any(|m| words.iter().all(|w| m.contains(w)))
}

fn flag<M: Model>(s: &mut Session<M>) -> bool {
    let mut value = [true];
    assert_eq!(
        s.get_boolean("get", &[vr(s, "thrust_saturated")], &mut value),
        Status::Ok
    );
    value[0]
}

/// A closed-loop session at `ambient`, through ExitInitializationMode: its status.
fn closed_loop_at(ambient: (f64, f64)) -> (Session<ClosedLoopFmu>, Messages, Status) {
    let (mut s, messages) = session::<ClosedLoopFmu>();
    let (t, p) = (vr(&s, "T_amb"), vr(&s, "p_amb"));
    assert_eq!(s.set_real("set", &[t, p], &[ambient.0, ambient.1]), Status::Ok);
    assert_eq!(s.setup_experiment("setup", 0.0, Some(150.0)), Status::Ok);
    assert_eq!(s.enter_initialization_mode("init"), Status::Ok);
    let exit = s.exit_initialization_mode("exit", ModelState::StepMode);
    (s, messages, exit)
}

/// Flies the mission; returns the step numbers that returned Warning and
/// the first step after which `thrust_saturated` was true.
fn fly<M: Model + hexa_airship::fmi::core::CoSimulation>(s: &mut Session<M>) -> (Vec<u32>, Option<u32>) {
    let mut warnings = Vec::new();
    let mut first_true = None;
    for k in 0..MISSION_STEPS {
        match s.do_step("step", f64::from(k) * STEP_S, STEP_S) {
            Status::Ok => {}
            Status::Warning => warnings.push(k),
            other => panic!("step {k}: {other:?}"),
        }
        if first_true.is_none() && flag(s) {
            first_true = Some(k);
        }
        if first_true.is_some() {
            assert!(flag(s), "the flag latches (step {k})");
        }
    }
    (warnings, first_true)
}

#[test]
fn regression_unflyable_ambient_warns_at_initialization_and_sets_thrust_saturated_with_a_step_warning() {
    let (mut s, messages, exit) = closed_loop_at(UNFLYABLE);
    assert_eq!(
        exit,
        Status::Warning,
        "the static hover check warns, and the FMU stays usable"
    );
    assert!(
        said(
            &messages,
            &["exit", "hovering needs m g - F_b = 57.1", "F_max[3] = 54.6"]
        ),
        "{:?}",
        messages.lock().unwrap()
    );
    assert_eq!(s.state(), ModelState::StepMode);
    assert!(!flag(&mut s), "false before any step");
    let (warnings, first_true) = fly(&mut s);
    let first_true = first_true.expect("thrust_saturated becomes true");
    assert_eq!(warnings, [first_true], "one Warning, from the step that set the flag");
    assert!(
        f64::from(first_true + 1) * STEP_S >= SUSTAINED_SATURATION_S,
        "not before the sustained time: step {first_true}"
    );
    assert!(
        said(
            &messages,
            &[
                "step",
                "F_max[3] = 54.6 N",
                "the altitude cannot be held",
                "thrust_saturated"
            ]
        ),
        "{:?}",
        messages.lock().unwrap()
    );
    // It did fall: the flag is no false alarm.
    let mut z = [0.0];
    assert_eq!(s.get_real("get", &[vr(&s, "r[3]")], &mut z), Status::Ok);
    assert!(z[0] < -100.0, "r[3] = {} m", z[0]);
}

#[test]
fn regression_flyable_ambients_never_set_thrust_saturated_over_the_whole_mission() {
    for ambient in [NOMINAL, HOT_THIN] {
        let (mut s, messages, exit) = closed_loop_at(ambient);
        assert_eq!(exit, Status::Ok, "{ambient:?}");
        let (warnings, first_true) = fly(&mut s);
        assert_eq!(
            (warnings.as_slice(), first_true),
            (&[][..], None),
            "{ambient:?}: {:?}",
            messages.lock().unwrap()
        );
    }
}

#[test]
fn regression_ensemble_sets_thrust_saturated_of_the_unflyable_vehicle_alone() {
    let ambients = [NOMINAL, UNFLYABLE, HOT_THIN];
    let (mut e, messages) = session::<EnsembleFmu>();
    assert_eq!(e.enter_configuration_mode("enter"), Status::Ok);
    assert_eq!(
        e.set_uint64("set", &[vr(&e, "N")], &[ambients.len() as u64]),
        Status::Ok
    );
    assert_eq!(e.exit_configuration_mode("exit"), Status::Ok);
    let values: Vec<f64> = ambients
        .iter()
        .map(|a| a.0)
        .chain(ambients.iter().map(|a| a.1))
        .collect();
    let (t, p) = (vr(&e, "T_amb"), vr(&e, "p_amb"));
    assert_eq!(e.set_real_values("set", &[t, p], &values), Status::Ok);
    assert_eq!(e.setup_experiment("setup", 0.0, Some(150.0)), Status::Ok);
    assert_eq!(e.enter_initialization_mode("init"), Status::Ok);
    assert_eq!(
        e.exit_initialization_mode("exit", ModelState::StepMode),
        Status::Warning
    );
    assert!(said(&messages, &["vehicle 1 (T_amb = 223.15 K", "F_max[3] = 54.6"]));
    assert!(!said(&messages, &["vehicle 0"]) && !said(&messages, &["vehicle 2"]));
    let (flags, diverged) = (vr(&e, "thrust_saturated"), vr(&e, "diverged"));
    let mut warned = Vec::new();
    let mut value = [true; 3];
    for k in 0..MISSION_STEPS {
        match e.do_step("step", f64::from(k) * STEP_S, STEP_S) {
            Status::Ok => {}
            Status::Warning => warned.push(k),
            other => panic!("step {k}: {other:?}"),
        }
    }
    assert_eq!(warned.len(), 1, "one Warning: {warned:?}");
    assert!(said(
        &messages,
        &["vehicle 1:", "the altitude cannot be held", "thrust_saturated[i]"]
    ));
    assert_eq!(e.get_boolean_values("get", &[flags], &mut value), Status::Ok);
    assert_eq!(value, [false, true, false]);
    assert_eq!(e.get_boolean_values("get", &[diverged], &mut value), Status::Ok);
    assert_eq!(value, [false; 3], "it fell, it did not diverge");
}

#[test]
fn regression_controller_sets_thrust_saturated_when_its_force_command_stays_at_f_max() {
    let (mut s, messages) = session::<ControllerFmu>();
    assert_eq!(s.setup_experiment("setup", 0.0, Some(150.0)), Status::Ok);
    assert_eq!(s.enter_initialization_mode("init"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
    // A vehicle measured 50 m below the reference: the position law (32) asks
    // for more than F_max[3] at every sample.
    let r3 = vr(&s, "r[3]");
    let mut warnings = Vec::new();
    for k in 0..1_500 {
        assert_eq!(s.set_real("set", &[r3], &[-50.0]), Status::Ok);
        match s.do_step("step", f64::from(k) * STEP_S, STEP_S) {
            Status::Ok => {}
            Status::Warning => warnings.push(k),
            other => panic!("step {k}: {other:?}"),
        }
    }
    assert!(flag(&mut s));
    // Sampled at 0, 0.01, ...: the run reaches 10 s at the sample of step 1000.
    assert_eq!(warnings, [1000], "{:?}", messages.lock().unwrap());
    assert!(said(&messages, &["F_max[3] = 54.6 N", "thrust_saturated is now true"]));
}
