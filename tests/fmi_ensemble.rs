//! `HexaAirshipEnsemble` through the version-neutral session, as the FMI 3.0
//! binding drives it: `N` set in Configuration Mode only and within its
//! range, arrays of `N` rows read and set whole (a bad element refuses the
//! whole call), each vehicle equal to a `HexaAirship` session at its ambient
//! bit for bit, and a saved state that survives its byte form.

use hexa_airship::fmi::core::{Model, ModelState, Session, Status};
use hexa_airship::fmi::{ClosedLoopFmu, EnsembleFmu};

mod support;
use support::{Messages, session, vr};

fn said(messages: &Messages, words: &str) -> bool {
    messages.lock().unwrap().iter().any(|m| m.contains(words))
}

/// Three (T, p) pairs inside the declared ranges: cold dense, nominal, hot thin.
const AMBIENTS: [(f64, f64); 3] = [(263.15, 105_000.0), (293.15, 101_325.0), (313.15, 78_418.0)];

/// An ensemble session with `N = AMBIENTS.len()` at those ambients, initialized.
fn ensemble() -> (Session<EnsembleFmu>, Messages) {
    let (mut s, messages) = session::<EnsembleFmu>();
    let n = vr(&s, "N");
    assert_eq!(s.enter_configuration_mode("enter"), Status::Ok);
    assert_eq!(s.set_uint64("set", &[n], &[AMBIENTS.len() as u64]), Status::Ok);
    assert_eq!(s.exit_configuration_mode("exit"), Status::Ok);
    let (t, p) = (vr(&s, "T_amb"), vr(&s, "p_amb"));
    let values: Vec<f64> = AMBIENTS
        .iter()
        .map(|a| a.0)
        .chain(AMBIENTS.iter().map(|a| a.1))
        .collect();
    assert_eq!(s.values_named(&[t, p]), Ok(2 * AMBIENTS.len()));
    assert_eq!(s.set_real_values("set", &[t, p], &values), Status::Ok);
    assert_eq!(s.setup_experiment("setup", 0.0, Some(1.0)), Status::Ok);
    assert_eq!(s.enter_initialization_mode("init"), Status::Ok);
    assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
    (s, messages)
}

#[test]
fn n_is_set_in_configuration_mode_only_and_within_its_range() {
    let (mut s, messages) = session::<EnsembleFmu>();
    let n = vr(&s, "N");
    assert_eq!(s.set_uint64("set", &[n], &[3]), Status::Error);
    assert!(said(&messages, "set in configuration mode"));

    let (mut s, messages) = session::<EnsembleFmu>();
    assert_eq!(s.enter_configuration_mode("enter"), Status::Ok);
    assert_eq!(s.set_uint64("set", &[n], &[0]), Status::Error);
    assert!(said(
        &messages,
        "N = 0 rejected: outside its declared range [1, 100000]"
    ));
    let (mut s, _) = session::<EnsembleFmu>();
    assert_eq!(s.enter_configuration_mode("enter"), Status::Ok);
    assert_eq!(s.set_uint64("set", &[n], &[100_001]), Status::Error);

    let (mut s, _) = session::<EnsembleFmu>();
    let (t, r) = (vr(&s, "T_amb"), vr(&s, "r"));
    assert_eq!(s.values_named(&[t]), Ok(8), "the start value of N");
    assert_eq!(s.enter_configuration_mode("enter"), Status::Ok);
    assert_eq!(s.set_uint64("set", &[n], &[5]), Status::Ok);
    let mut got = [0];
    assert_eq!(s.get_uint64("get", &[n], &mut got), Status::Ok);
    assert_eq!(got, [5]);
    assert_eq!(s.exit_configuration_mode("exit"), Status::Ok);
    assert_eq!(s.values_named(&[t, n]), Ok(5 + 1));
    assert_eq!(s.enter_initialization_mode("init"), Status::Ok);
    assert_eq!(s.values_named(&[r]), Ok(5 * 3), "r[N,3] once initialized");
    // Initialized: N is fixed, and Configuration Mode is not entered again.
    assert_eq!(s.set_uint64("set", &[n], &[6]), Status::Error);
}

#[test]
fn configuration_mode_is_entered_from_instantiated_only_and_sets_nothing_else() {
    let (mut s, messages) = ensemble();
    assert_eq!(s.enter_configuration_mode("enter"), Status::Error);
    assert!(said(&messages, "from the instantiated state only"));
    let (mut s, messages) = session::<EnsembleFmu>();
    assert_eq!(s.enter_configuration_mode("enter"), Status::Ok);
    let t = vr(&s, "T_amb");
    assert_eq!(s.set_real_values("set", &[t], &[300.0; 8]), Status::Error);
    assert!(said(&messages, "cannot be set in configuration mode"));
    let (mut s, messages) = session::<ClosedLoopFmu>();
    assert_eq!(s.enter_configuration_mode("enter"), Status::Error);
    assert!(said(&messages, "no structural parameters"));
}

#[test]
fn one_bad_element_refuses_the_whole_array() {
    let (mut s, messages) = session::<EnsembleFmu>();
    let t = vr(&s, "T_amb");
    let mut values = [300.0; 8];
    values[5] = 400.0;
    assert_eq!(s.set_real_values("set", &[t], &values), Status::Error);
    assert!(
        said(&messages, "T_amb[6] = 400 rejected"),
        "{:?}",
        messages.lock().unwrap()
    );
    let mut read = [0.0; 8];
    assert_eq!(s.get_real_values("get", &[t], &mut read), Status::Ok);
    assert_eq!(read, [293.15; 8], "nothing was written");
    let (mut s, _) = session::<EnsembleFmu>();
    values[5] = f64::NAN;
    assert_eq!(s.set_real_values("set", &[t], &values), Status::Error);
    // Seven values for T_amb[8]: refused before any is read or written.
    let (mut s, messages) = session::<EnsembleFmu>();
    assert_eq!(s.set_real_values("set", &[t], &[300.0; 7]), Status::Error);
    assert!(said(&messages, "7 values given for value references that stand for 8"));
    let (mut s, _) = session::<EnsembleFmu>();
    assert_eq!(s.get_real_values("get", &[t], &mut [0.0; 9]), Status::Error);
}

/// Reads a variable's every value.
fn all<M: Model>(s: &mut Session<M>, name: &str) -> Vec<f64> {
    let v = vr(s, name);
    let mut values = vec![0.0; s.values_named(&[v]).unwrap()];
    assert_eq!(s.get_real_values("get", &[v], &mut values), Status::Ok, "{name}");
    values
}

/// The outputs the ensemble has per vehicle, by HexaAirship's scalar names.
const PER_VEHICLE: [(&str, &[&str]); 8] = [
    ("r", &["r[1]", "r[2]", "r[3]"]),
    ("v", &["v[1]", "v[2]", "v[3]"]),
    ("phi", &["phi"]),
    ("theta", &["theta"]),
    ("psi", &["psi"]),
    ("F_cmd", &["F_cmd"]),
    ("T_cmd", &["T_cmd[1]", "T_cmd[2]", "T_cmd[3]"]),
    ("F_b", &["F_b"]),
];

#[test]
fn every_vehicle_equals_a_hexa_airship_at_its_ambient_bit_for_bit() {
    let (mut e, _) = ensemble();
    let mut singles: Vec<Session<ClosedLoopFmu>> = AMBIENTS
        .iter()
        .map(|&(t, p)| {
            let (mut s, _) = session::<ClosedLoopFmu>();
            let (tv, pv) = (vr(&s, "T_amb"), vr(&s, "p_amb"));
            assert_eq!(s.set_real("set", &[tv, pv], &[t, p]), Status::Ok);
            assert_eq!(s.setup_experiment("setup", 0.0, Some(1.0)), Status::Ok);
            assert_eq!(s.enter_initialization_mode("init"), Status::Ok);
            assert_eq!(s.exit_initialization_mode("exit", ModelState::StepMode), Status::Ok);
            s
        })
        .collect();
    let dt = 0.02;
    let mut compared = 0;
    for k in 0..=15 {
        if k > 0 {
            let t = f64::from(k - 1) * dt;
            assert_eq!(e.do_step("step", t, dt), Status::Ok);
            for s in &mut singles {
                assert_eq!(s.do_step("step", t, dt), Status::Ok);
            }
        }
        for (array, names) in PER_VEHICLE {
            let values = all(&mut e, array);
            assert_eq!(values.len(), names.len() * AMBIENTS.len());
            for (i, single) in singles.iter_mut().enumerate() {
                let refs: Vec<u32> = names.iter().map(|n| vr(single, n)).collect();
                let mut expected = vec![0.0; refs.len()];
                assert_eq!(single.get_real("get", &refs, &mut expected), Status::Ok);
                let row = &values[i * names.len()..(i + 1) * names.len()];
                let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(row), bits(&expected), "{array} of vehicle {i} after step {k}");
                compared += 1;
            }
        }
    }
    assert_eq!(compared, 16 * 8 * 3);
    // The vehicles did fly apart: the ambients matter.
    let z = all(&mut e, "r");
    assert!(z[2] != z[5] && z[5] != z[8], "{z:?}");
    let mut diverged = vec![true; 3];
    let d = vr(&e, "diverged");
    assert_eq!(e.get_boolean_values("get", &[d], &mut diverged), Status::Ok);
    assert_eq!(diverged, [false; 3]);
}

#[test]
fn a_saved_state_survives_its_byte_form_and_a_corrupt_one_is_refused() {
    let (mut e, _) = ensemble();
    for k in 0..3 {
        assert_eq!(e.do_step("step", f64::from(k) * 0.01, 0.01), Status::Ok);
    }
    let bytes = e.serialize(&e.snapshot()).unwrap();
    assert_eq!(e.do_step("step", 0.03, 0.01), Status::Ok);
    let expected = all(&mut e, "r");

    let (mut restored, _) = session::<EnsembleFmu>();
    let snapshot = restored.deserialize(&bytes).unwrap();
    restored.restore(&snapshot);
    assert_eq!(restored.state(), ModelState::StepMode);
    assert_eq!(all(&mut restored, "T_amb"), AMBIENTS.map(|a| a.0));
    assert_eq!(restored.do_step("step", 0.03, 0.01), Status::Ok);
    let r = all(&mut restored, "r");
    assert_eq!(
        r.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        expected.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    // An ambient outside its range in the bytes is refused by name.
    let text = String::from_utf8_lossy(&bytes).into_owned();
    assert!(text.contains("78418"), "the saved ambient is in the JSON body");
    let mut corrupt = bytes.clone();
    let at = text.find("78418").unwrap();
    corrupt[at] = b'9'; // 98418 Pa: in range; the checksum must catch it
    assert!(restored.deserialize(&corrupt).is_err());
}

#[test]
fn a_state_saved_in_configuration_mode_keeps_n_and_the_arrays() {
    let (mut s, _) = session::<EnsembleFmu>();
    let (n, t) = (vr(&s, "N"), vr(&s, "T_amb"));
    assert_eq!(s.enter_configuration_mode("enter"), Status::Ok);
    assert_eq!(s.set_uint64("set", &[n], &[3]), Status::Ok);
    let bytes = s.serialize(&s.snapshot()).unwrap();
    assert_eq!(s.exit_configuration_mode("exit"), Status::Ok);
    assert_eq!(s.set_real_values("set", &[t], &[300.0, 301.0, 302.0]), Status::Ok);
    let saved = s.serialize(&s.snapshot()).unwrap();

    let (mut fresh, _) = session::<EnsembleFmu>();
    let configuring = fresh.deserialize(&bytes).unwrap();
    fresh.restore(&configuring);
    assert_eq!(fresh.state(), ModelState::ConfigurationMode);
    assert_eq!(fresh.values_named(&[t]), Ok(3));
    let instantiated = fresh.deserialize(&saved).unwrap();
    fresh.restore(&instantiated);
    assert_eq!(all(&mut fresh, "T_amb"), [300.0, 301.0, 302.0]);
    assert_eq!(fresh.enter_initialization_mode("init"), Status::Ok);
    assert_eq!(fresh.values_named(&[vr(&fresh, "r")]), Ok(9));
}

/// Every Float64 output of every vehicle, as bits, in the order of `PER_VEHICLE`.
fn output_bits(s: &mut Session<EnsembleFmu>) -> Vec<Vec<u64>> {
    PER_VEHICLE
        .iter()
        .map(|(array, _)| all(s, array).iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn outputs_read_after_a_restored_state_are_the_restored_vehicles() {
    let (mut e, _) = ensemble();
    for k in 0..3 {
        assert_eq!(e.do_step("step", f64::from(k) * 0.01, 0.01), Status::Ok);
    }
    let at_3 = output_bits(&mut e);
    let snapshot = e.snapshot();
    for k in 3..9 {
        assert_eq!(e.do_step("step", f64::from(k) * 0.01, 0.01), Status::Ok);
    }
    let at_9 = output_bits(&mut e);
    // The positions moved (the attitude stays level this early: the
    // attitude memo is tested in the ensemble's unit tests)...
    assert_ne!(at_3[0], at_9[0]);
    // ... and a read after the restore shows the restored state, not the one last read.
    e.restore(&snapshot);
    assert_eq!(output_bits(&mut e), at_3);
    for k in 3..9 {
        assert_eq!(e.do_step("step", f64::from(k) * 0.01, 0.01), Status::Ok);
    }
    assert_eq!(output_bits(&mut e), at_9);
}

#[test]
fn a_changed_ambient_changes_its_vehicle_alone_from_the_next_read_on() {
    let (mut changed, _) = ensemble();
    let (mut unchanged, _) = ensemble();
    for k in 0..3 {
        let t = f64::from(k) * 0.01;
        assert_eq!(changed.do_step("step", t, 0.01), Status::Ok);
        assert_eq!(unchanged.do_step("step", t, 0.01), Status::Ok);
    }
    let before = output_bits(&mut changed);
    // Vehicle 2 (the third) from 313.15 K to 263.15 K, its pressure kept.
    let t_amb = vr(&changed, "T_amb");
    let mut temperatures = AMBIENTS.map(|a| a.0);
    temperatures[2] = 263.15;
    assert_eq!(changed.set_real_values("set", &[t_amb], &temperatures), Status::Ok);
    assert_eq!(all(&mut changed, "T_amb"), temperatures);

    // Its lift at once: HexaAirship's at the new ambient.
    let (mut single, _) = session::<ClosedLoopFmu>();
    let (tv, pv) = (vr(&single, "T_amb"), vr(&single, "p_amb"));
    assert_eq!(single.set_real("set", &[tv, pv], &[263.15, AMBIENTS[2].1]), Status::Ok);
    assert_eq!(single.setup_experiment("setup", 0.0, Some(1.0)), Status::Ok);
    assert_eq!(single.enter_initialization_mode("init"), Status::Ok);
    let mut lift = [0.0];
    assert_eq!(single.get_real("get", &[vr(&single, "F_b")], &mut lift), Status::Ok);
    let f_b = all(&mut changed, "F_b");
    assert_eq!(f_b[2].to_bits(), lift[0].to_bits());
    assert_ne!(f_b[2].to_bits(), before[7][2], "the lift read before the change");

    for k in 3..30 {
        let (now, then) = (output_bits(&mut changed), output_bits(&mut unchanged));
        for (i, (array, names)) in PER_VEHICLE.iter().enumerate() {
            let width = names.len();
            for vehicle in [0, 1] {
                let row = vehicle * width..(vehicle + 1) * width;
                assert_eq!(
                    now[i][row.clone()],
                    then[i][row],
                    "{array} of vehicle {vehicle} before step {k}"
                );
            }
        }
        let t = f64::from(k) * 0.01;
        assert_eq!(changed.do_step("step", t, 0.01), Status::Ok);
        assert_eq!(unchanged.do_step("step", t, 0.01), Status::Ok);
    }
    let (now, then) = (all(&mut changed, "r"), all(&mut unchanged, "r"));
    assert_ne!(
        now[8].to_bits(),
        then[8].to_bits(),
        "vehicle 2 flies at its new ambient"
    );
}
