//! The version-neutral instance session: validation that does not depend on
//! the order of set calls, rules checked at initialization, tunable batches
//! that are applied whole or not at all, and one clock.

use hexa_airship::fmi::core::{Model, ModelState, Session, Status};
use hexa_airship::fmi::{ClosedLoopFmu, PlantFmu};

mod support;
use support::{session, vr};

fn get<M: Model>(s: &mut Session<M>, name: &str) -> f64 {
    let mut x = [0.0];
    let v = vr(s, name);
    assert_eq!(s.get_real("get", &[v], &mut x), Status::Ok);
    x[0]
}

#[test]
fn regression_parameter_validation_does_not_depend_on_the_order_of_set_calls() {
    // a = 0.7 while b is still 0.8 breaks b < a; only the final pair counts.
    let (mut s, _) = session::<PlantFmu>();
    let (a, b) = (vr(&s, "a"), vr(&s, "b"));
    assert_eq!(s.set_real("set", &[a], &[0.7]), Status::Ok);
    assert_eq!(s.set_real("set", &[b], &[0.5]), Status::Ok);
    assert_eq!(s.enter_initialization_mode("enter"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
}

#[test]
fn a_rule_between_parameters_is_checked_when_initialization_is_entered() {
    let (mut s, messages) = session::<PlantFmu>();
    let b = vr(&s, "b");
    assert_eq!(
        s.set_real("set", &[b], &[1.3]),
        Status::Ok,
        "1.3 m is a possible semi-axis"
    );
    assert_eq!(s.enter_initialization_mode("enter"), Status::Error);
    assert_eq!(s.state(), ModelState::Error);
    let messages = messages.lock().unwrap();
    assert!(
        messages
            .iter()
            .any(|m| m.contains("semi_axis_b_m") && m.contains("< semi_axis_a_m")),
        "{messages:?}"
    );
}

#[test]
fn a_value_set_in_initialization_mode_is_checked_before_it_is_read() {
    let (mut s, _) = session::<PlantFmu>();
    assert_eq!(s.enter_initialization_mode("enter"), Status::Ok);
    let rho = get(&mut s, "rho_air");
    let t = vr(&s, "T_amb");
    assert_eq!(s.set_real("set", &[t], &[273.15]), Status::Ok);
    let colder = get(&mut s, "rho_air");
    assert!((colder / rho - 293.15 / 273.15).abs() < 1e-12, "{colder} vs {rho}");
}

#[test]
fn a_tunable_batch_the_model_rejects_is_undone_whole() {
    // With V = 8 m^3 the vehicle hovers at 20 degC, 1 atm, but in cold dense
    // air it becomes lighter than air: the batch (T, p) is refused and neither
    // value stays.
    let (mut s, messages) = session::<PlantFmu>();
    let v = vr(&s, "V");
    assert_eq!(s.set_real("set", &[v], &[8.0]), Status::Ok);
    assert_eq!(s.enter_initialization_mode("enter"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
    let (t, p) = (vr(&s, "T_amb"), vr(&s, "p_amb"));
    assert_eq!(s.set_real("set", &[t, p], &[223.15, 110_000.0]), Status::Error);
    assert!(messages.lock().unwrap().iter().any(|m| m.contains("cannot hover")));
    let mut values = [0.0; 2];
    assert_eq!(s.get_real("get", &[t, p], &mut values), Status::Ok);
    assert_eq!(values, [293.15, 101_325.0]);
}

#[test]
fn a_batch_with_one_bad_value_writes_nothing() {
    let (mut s, _) = session::<ClosedLoopFmu>();
    assert_eq!(s.enter_initialization_mode("enter"), Status::Ok);
    let (f1, f2) = (vr(&s, "F_dist[1]"), vr(&s, "F_dist[2]"));
    assert_eq!(s.set_real("set", &[f1, f2], &[3.0, f64::NAN]), Status::Error);
    // Values stay readable in the error state: the good first value was not written.
    assert_eq!(s.state(), ModelState::Error);
    assert_eq!(get(&mut s, "F_dist[1]"), 0.0);
}

#[test]
fn regression_time_resynchronisation_one_clock() {
    let (mut s, _) = session::<ClosedLoopFmu>();
    assert_eq!(s.enter_initialization_mode("enter"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
    assert_eq!(s.do_step("step", 0.0, 0.1), Status::Ok);
    let off = 0.1 * (1.0 + 1e-12);
    assert_eq!(s.do_step("step", off, 0.1), Status::Ok);
    assert_eq!(
        s.last_successful_time_s(),
        off + 0.1,
        "one clock: the accepted point plus the step"
    );
    assert_eq!(
        s.do_step("step", off + 0.1, 0.1),
        Status::Ok,
        "the next exact call is accepted"
    );
    assert_eq!(s.do_step("step", 0.5, 0.1), Status::Error, "a real mismatch is not");
}

#[test]
fn regression_the_controller_fmu_commits_its_sample_at_each_step() {
    // The rotor-gyroscopic term of (38), J_r (Omega x e3) sum (-1)^i wbar_i,
    // uses the commands of the previous sample. Before the first step they are
    // the equal hover commands (signed sum 0); after it, the committed ones.
    use hexa_airship::fmi::ControllerFmu;
    use hexa_airship_model::physics::rotors::SPIN_SIGN;
    let (mut s, _) = session::<ControllerFmu>();
    let external = s.table().value_reference("use_external_reference").unwrap();
    assert_eq!(s.set_boolean("set", &[external], &[true]), Status::Ok);
    assert_eq!(s.enter_initialization_mode("enter"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
    let names = ["r_ext[3]", "psi_ext", "Omega[1]", "Omega[2]"];
    let inputs: Vec<u32> = names.iter().map(|n| vr(&s, n)).collect();
    // A heading error asks for a yaw torque, so the rotor commands differ.
    let (omega_x, omega_y) = (0.2, -0.1);
    assert_eq!(s.set_real("set", &inputs, &[1.0, 0.1, omega_x, omega_y]), Status::Ok);
    let outputs: Vec<u32> = ["T_cmd[1]", "T_cmd[2]", "T_cmd[3]"]
        .iter()
        .chain(
            [
                "omega_cmd[1]",
                "omega_cmd[2]",
                "omega_cmd[3]",
                "omega_cmd[4]",
                "omega_cmd[5]",
                "omega_cmd[6]",
            ]
            .iter(),
        )
        .map(|n| vr(&s, n))
        .collect();
    let mut first = [0.0; 9];
    assert_eq!(s.get_real("get", &outputs, &mut first), Status::Ok);
    assert_eq!(s.do_step("step", 0.0, 0.001), Status::Ok);
    let mut second = [0.0; 9];
    assert_eq!(s.get_real("get", &outputs, &mut second), Status::Ok);
    let signed: f64 = first[3..].iter().zip(SPIN_SIGN).map(|(w, sign)| w * sign).sum();
    assert!(signed.abs() > 1.0, "the test needs unequal commands: {signed}");
    let rotor_inertia = 0.001;
    let expected = [omega_y * rotor_inertia * signed, -omega_x * rotor_inertia * signed, 0.0];
    for i in 0..3 {
        assert!(
            (second[i] - first[i] - expected[i]).abs() < 1e-12,
            "T_cmd[{}]: {} vs {}",
            i + 1,
            second[i] - first[i],
            expected[i]
        );
    }
}

#[test]
fn a_value_outside_its_declared_range_is_refused_when_set() {
    let (mut s, messages) = session::<PlantFmu>();
    let t = vr(&s, "T_amb");
    assert_eq!(
        s.set_real("set", &[t], &[400.0]),
        Status::Error,
        "400 K is outside [223.15, 333.15] K"
    );
    let messages = messages.lock().unwrap();
    assert!(
        messages
            .iter()
            .any(|m| m == "set: T_amb = 400 rejected: outside its declared range [223.15, 333.15] K"),
        "{messages:?}"
    );
}
