//! The exported `fmi3*` functions common to the interface types and those
//! of co-simulation, by concern: `super::lifecycle`, `super::values`,
//! `super::fmu_state`, `super::co_simulation`, `super::event_mode`
//! and `super::not_provided` (model exchange: the sibling module
//! [`super::model_exchange`]) (features this FMU does not have: refused with
//! the reason). Each turns its C arguments over to the shared export layer
//! ([`crate::fmi::export`]), which refuses null pointers, asks the state
//! table whether the call is allowed now, and catches any panic so that
//! none unwinds into the host. Structural parameters and Configuration Mode
//! serve the models that have them (the ensemble), arrays sized by them
//! included (`nValues` counted per value reference).
//!
//! Safety contract of every function (the `# Safety` sections): the
//! instance is null (refused) or a live one from an `fmi3Instantiate*`
//! function, not yet freed and used by one thread at a time; arrays are null
//! (refused when their length is not 0) or hold the given number of
//! elements; strings are null (refused) or NUL-terminated; output pointers
//! are null (refused) or writable; FMU-state arguments are null (refused)
//! or any pointer: only a live state this instance handed out is used,
//! anything else is refused. Within that contract no argument makes a
//! function crash, hang or write out of bounds.

pub use super::co_simulation::*;
pub use super::event_mode::*;
pub use super::fmu_state::*;
pub use super::lifecycle::*;
pub use super::not_provided::*;
pub use super::values::*;
pub use super::version::Fmi3Instance;

#[cfg(test)]
#[allow(clippy::panic, clippy::unwrap_used, unsafe_code)] // the tests call the C functions
mod tests {
    use super::*;
    use crate::fmi::PlantFmu;
    use crate::fmi::core::Model;
    use crate::fmi::export::serve::serve;
    use crate::fmi::fmi3::model_description::{Fmi3Description, time_value_reference};
    use crate::fmi::fmi3::state_table::Call;
    use crate::fmi::fmi3::types::*;
    use crate::fmi::fmi3::version::Fmi3;
    use std::ffi::{CStr, CString};
    use std::sync::Mutex;

    type Seen = Mutex<Vec<String>>;

    unsafe extern "C" fn record(env: Fmi3InstanceEnvironment, _: Fmi3Status, _: Fmi3String, message: Fmi3String) {
        // SAFETY: the tests pass a live `Seen` as the environment and a C string.
        let (seen, text) = unsafe { (&*(env as *const Seen), CStr::from_ptr(message)) };
        seen.lock().unwrap().push(text.to_string_lossy().into_owned());
    }

    fn plant_token() -> String {
        Fmi3Description::of::<PlantFmu>(&PlantFmu::build_table().unwrap())
            .unwrap()
            .token
    }

    fn instantiate(name: &str, token: &str, logging_on: bool, event_mode: bool, seen: &Seen) -> Fmi3InstanceHandle {
        let (name, token) = (CString::new(name).unwrap(), CString::new(token).unwrap());
        // SAFETY: valid strings; the callback and its environment outlive the instance.
        unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                logging_on,
                event_mode,
                false,
                std::ptr::null(),
                0,
                seen as *const Seen as Fmi3InstanceEnvironment,
                Some(record),
                None,
            )
        }
    }

    #[test]
    fn a_panic_inside_a_call_is_caught_and_leaves_the_instance_in_error() {
        let seen = Seen::default();
        let c = instantiate("test", &plant_token(), true, false, &seen);
        assert!(!c.is_null());
        // A call the state table allows now, so that its body runs.
        // SAFETY: `c` is a live instance.
        let status = unsafe { serve::<Fmi3>(c, Call::SetDebugLogging, String::new, |_| panic!("provoked")) };
        assert_eq!(status, Fmi3Status::Error);
        assert!(seen.lock().unwrap().iter().any(|m| m.contains("provoked")));
        // SAFETY: `c` is a live instance.
        unsafe {
            assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Error, "in the error state");
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                Fmi3Status::Ok
            );
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn bad_instantiations_are_refused_and_logging_off_means_silent() {
        let seen = Seen::default();
        assert!(instantiate("test", "{not-a-token}", true, false, &seen).is_null());
        assert!(seen.lock().unwrap().iter().any(|m| m.contains("matches none")));
        assert!(instantiate(" ", &plant_token(), true, false, &seen).is_null());
        assert!(instantiate("test", &plant_token(), true, true, &seen).is_null());
        assert!(seen.lock().unwrap().iter().any(|m| m.contains("hasEventMode")));
        let quiet = Seen::default();
        assert!(instantiate("test", "{not-a-token}", false, false, &quiet).is_null());
        assert!(quiet.lock().unwrap().is_empty(), "loggingOn = false: no callback");
        // SAFETY: null is allowed and must be refused.
        unsafe {
            let mut flags = [false; 3];
            let mut t = 0.0;
            let [a, b, c] = &mut flags;
            assert_eq!(
                fmi3DoStep(std::ptr::null_mut(), 0.0, 0.01, false, a, b, c, &mut t),
                Fmi3Status::Error
            );
            fmi3FreeInstance(std::ptr::null_mut());
        }
    }

    #[test]
    fn time_is_read_but_never_set_and_counts_must_match() {
        let seen = Seen::default();
        let c = instantiate("test", &plant_token(), true, false, &seen);
        let table = PlantFmu::build_table().unwrap();
        let time = time_value_reference(&table);
        let r3 = table.value_reference("r[3]").unwrap();
        // SAFETY: `c` is live; arrays hold the counts given.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 2.0, false, 0.0),
                Fmi3Status::Ok
            );
            assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Ok);
            let (mut event, mut terminate, mut early, mut last) = (true, true, true, 0.0);
            let status = fmi3DoStep(c, 2.0, 0.25, true, &mut event, &mut terminate, &mut early, &mut last);
            assert_eq!(status, Fmi3Status::Ok);
            assert_eq!((event, terminate, early, last), (false, false, false, 2.25));
            let mut values = [0.0; 2];
            assert_eq!(
                fmi3GetFloat64(c, [time, r3].as_ptr(), 2, values.as_mut_ptr(), 2),
                Fmi3Status::Ok
            );
            assert_eq!(values[0], 2.25);
            assert_eq!(
                fmi3GetFloat64(c, [r3].as_ptr(), 1, values.as_mut_ptr(), 2),
                Fmi3Status::Error
            );
            assert!(seen.lock().unwrap().iter().any(|m| m.contains("nValues = 2")));
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(
                fmi3SetFloat64(c, [time].as_ptr(), 1, [1.0].as_ptr(), 1),
                Fmi3Status::Error
            );
            assert!(seen.lock().unwrap().iter().any(|m| m.contains("independent variable")));
            fmi3FreeInstance(c);
        }
    }

    /// The ensemble through its C entry points: Configuration Mode sets `N`,
    /// then `nValues` must count every array element (rows x columns) and
    /// `time` once; a wrong count is an error before any value is touched.
    #[test]
    fn the_ensemble_counts_array_values_and_sets_n_in_configuration_mode() {
        use crate::fmi::EnsembleFmu;
        let table = EnsembleFmu::build_table().unwrap();
        let token = Fmi3Description::of::<EnsembleFmu>(&table).unwrap().token;
        let vr = |name| table.value_reference(name).unwrap();
        let (n, r, phi, t_amb, diverged) = (vr("N"), vr("r"), vr("phi"), vr("T_amb"), vr("diverged"));
        let time = time_value_reference(&table);
        let seen = Seen::default();
        let c = instantiate("test", &token, true, false, &seen);
        assert!(!c.is_null());
        // SAFETY: `c` is live; every array holds the count given.
        unsafe {
            assert_eq!(
                fmi3SetUInt64(c, &n, 1, &2, 1),
                Fmi3Status::Error,
                "not in configuration mode"
            );
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(fmi3ExitConfigurationMode(c), Fmi3Status::Error, "not entered");
            assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
            assert_eq!(fmi3EnterConfigurationMode(c), Fmi3Status::Ok);
            assert_eq!(fmi3SetUInt64(c, &n, 1, &2, 1), Fmi3Status::Ok);
            assert_eq!(fmi3ExitConfigurationMode(c), Fmi3Status::Ok);
            let mut count = 0u64;
            assert_eq!(fmi3GetUInt64(c, &n, 1, &mut count, 1), Fmi3Status::Ok);
            assert_eq!(count, 2);
            assert_eq!(fmi3SetFloat64(c, &t_amb, 1, [270.0, 310.0].as_ptr(), 2), Fmi3Status::Ok);
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                Fmi3Status::Ok
            );
            assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Ok);
            let mut values = [f64::NAN; 10];
            // r[2,3], phi[2], time: 6 + 2 + 1 values.
            let vrs = [r, phi, time];
            assert_eq!(
                fmi3GetFloat64(c, vrs.as_ptr(), 3, values.as_mut_ptr(), 9),
                Fmi3Status::Ok
            );
            assert_eq!(values[..9].iter().filter(|x| x.is_finite()).count(), 9);
            assert!(values[9].is_nan(), "nothing written past nValues");
            let mut flags = [true; 2];
            assert_eq!(fmi3GetBoolean(c, &diverged, 1, flags.as_mut_ptr(), 2), Fmi3Status::Ok);
            assert_eq!(flags, [false; 2]);
            for wrong in [8, 10] {
                let mut values = [f64::NAN; 10];
                assert_eq!(
                    fmi3GetFloat64(c, vrs.as_ptr(), 3, values.as_mut_ptr(), wrong),
                    Fmi3Status::Error
                );
                assert!(values.iter().all(|x| x.is_nan()), "nothing written");
                assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
                assert_eq!(fmi3EnterConfigurationMode(c), Fmi3Status::Ok);
                assert_eq!(fmi3SetUInt64(c, &n, 1, &2, 1), Fmi3Status::Ok);
                assert_eq!(fmi3ExitConfigurationMode(c), Fmi3Status::Ok);
                assert_eq!(
                    fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                    Fmi3Status::Ok
                );
            }
            assert!(
                seen.lock()
                    .unwrap()
                    .iter()
                    .any(|m| m.contains("nValues = 8, but the 3 value references stand for 9 values"))
            );
            assert_eq!(
                fmi3SetFloat64(c, &t_amb, 1, [270.0, 310.0, 300.0].as_ptr(), 3),
                Fmi3Status::Error,
                "3 values for T_amb[2]"
            );
            fmi3FreeInstance(c);
        }
    }

    /// FMI asks for a non-empty instance name; a blank one names nothing in
    /// a log: both versions refuse it, with a message.
    #[test]
    fn a_name_of_spaces_is_refused_with_a_message() {
        let seen = Seen::default();
        assert!(instantiate("   ", &plant_token(), true, false, &seen).is_null());
        let messages = seen.lock().unwrap();
        assert!(
            messages
                .iter()
                .any(|m| m.contains("fmi3InstantiateCoSimulation: instanceName is blank")),
            "{messages:?}"
        );
    }

    /// One rule for both versions: the instance name is checked before the
    /// version's own refusals (the order of the arguments).
    #[test]
    fn the_instance_name_is_checked_before_the_event_mode() {
        let seen = Seen::default();
        assert!(instantiate("", &plant_token(), true, true, &seen).is_null());
        let messages = seen.lock().unwrap();
        assert!(
            messages.iter().any(|m| m.contains("instanceName is empty")),
            "{messages:?}"
        );
        assert!(!messages.iter().any(|m| m.contains("hasEventMode")), "{messages:?}");
    }

    /// One rule for both versions: a set call's trace shows its values only
    /// for a short call (at most 16 values), else only its counts.
    #[test]
    fn the_set_trace_shows_the_values_of_short_calls_only() {
        let seen = Seen::default();
        let c = instantiate("test", &plant_token(), true, false, &seen);
        let table = PlantFmu::build_table().unwrap();
        let r3 = table.value_reference("r[3]").unwrap();
        let calls = CString::new("logCalls").unwrap();
        // SAFETY: `c` is live; every array holds the count given.
        unsafe {
            assert_eq!(fmi3SetDebugLogging(c, true, 1, &calls.as_ptr()), Fmi3Status::Ok);
            let _ = fmi3SetFloat64(c, &r3, 1, &1.5, 1);
            let (vrs, values) = ([r3; 17], [1.5; 17]);
            let _ = fmi3SetFloat64(c, vrs.as_ptr(), 17, values.as_ptr(), 17);
            fmi3FreeInstance(c);
        }
        let messages = seen.lock().unwrap();
        let traces: Vec<_> = messages.iter().filter(|m| m.starts_with("fmi3SetFloat64(")).collect();
        assert_eq!(traces.len(), 2, "{messages:?}");
        assert!(
            traces[0].contains(&format!("valueReferences = [{r3}]")) && traces[0].contains("values = [1.5]"),
            "{traces:?}"
        );
        assert!(
            traces[1].contains("nValueReferences=17") && traces[1].contains("values: not shown"),
            "{traces:?}"
        );
    }

    /// One rule for both versions: every get and set call checks its counts
    /// before it touches memory, the types without variables included
    /// (`fmi2GetInteger` did, `fmi3GetInt32` did not).
    #[test]
    fn the_types_without_variables_check_their_counts() {
        let seen = Seen::default();
        let c = instantiate("test", &plant_token(), true, false, &seen);
        let mut value = 0i32;
        // SAFETY: `c` is live; `value` holds one element.
        unsafe {
            assert_eq!(fmi3GetInt32(c, std::ptr::null(), 0, &mut value, 0), Fmi3Status::Ok);
            assert_eq!(fmi3GetInt32(c, std::ptr::null(), 0, &mut value, 1), Fmi3Status::Error);
            fmi3FreeInstance(c);
            let c = instantiate("test", &plant_token(), true, false, &seen);
            let (sizes, values) = (std::ptr::null_mut(), std::ptr::null_mut());
            assert_eq!(fmi3GetBinary(c, std::ptr::null(), 0, sizes, values, 0), Fmi3Status::Ok);
            assert_eq!(
                fmi3GetBinary(c, std::ptr::null(), 0, sizes, values, 1),
                Fmi3Status::Error
            );
            fmi3FreeInstance(c);
        }
        let messages = seen.lock().unwrap();
        assert!(messages.iter().any(|m| m.contains("fmi3GetInt32: nValues = 1")));
        assert!(
            messages.iter().any(|m| m.contains("fmi3GetBinary: nValues = 1")),
            "{messages:?}"
        );
    }
}
