//! Model exchange of the plant through the exported C functions of both
//! versions (issue 18, defects 2 and 6):
//!
//! - the FMI 2.0.4 model-exchange table (section 3.2.3), transcribed here
//!   whole and independently of `src/fmi/fmi2/state_table.rs`, against what
//!   the plant's model-exchange instance answers for every (state, function)
//!   pair it can reach, the way `tests/fmi2_state_machine.rs` checks the
//!   co-simulation table;
//! - the rules of `fmi2SetTime` / `fmi3SetTime` the table does not show (no
//!   time before the start);
//! - state vectors the model cannot evaluate, discarded at the set call in
//!   both versions, the instance usable and every value finite afterwards.

use hexa_airship::fmi::PlantFmu;
use hexa_airship::fmi::core::{Kind, Model, ModelExchange};
use hexa_airship::fmi::fmi2::Fmi2Description;
use hexa_airship::fmi::fmi2::entry::*;
use hexa_airship::fmi::fmi2::model_exchange::*;
use hexa_airship::fmi::fmi2::types::{
    Fmi2Boolean, Fmi2CallbackFunctions, Fmi2CallbackLogger, Fmi2Component, Fmi2ComponentEnvironment, Fmi2EventInfo,
    Fmi2FmuState, Fmi2Status, Fmi2String,
};
use hexa_airship::fmi::fmi3::Fmi3Description;
use hexa_airship::fmi::fmi3::entry::{
    fmi3EnterInitializationMode, fmi3ExitInitializationMode, fmi3FreeInstance, fmi3GetFloat64,
    fmi3InstantiateModelExchange,
};
use hexa_airship::fmi::fmi3::model_exchange::{
    fmi3EnterContinuousTimeMode, fmi3GetContinuousStateDerivatives, fmi3GetContinuousStates, fmi3SetContinuousStates,
    fmi3SetTime,
};
use hexa_airship::fmi::fmi3::types::{Fmi3InstanceEnvironment, Fmi3InstanceHandle, Fmi3Status, Fmi3String};
use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_int, c_void};

const N: usize = PlantFmu::STATE_COUNT;

/// One logged message: its status (0 OK .. 4 Fatal) and text.
type Logged = (c_int, String);
type LogBuffer = RefCell<Vec<Logged>>;

fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid for the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The FMI 2.0 logger, declared variadic; the FMU passes no variadic
/// arguments (the same reading as `fuzz/harness/driver.rs`).
unsafe extern "C" fn capture2(
    environment: Fmi2ComponentEnvironment,
    _instance_name: Fmi2String,
    status: c_int,
    _category: Fmi2String,
    message: Fmi2String,
) {
    // SAFETY: the environment is the test's LogBuffer, alive while the instance is.
    let buffer = unsafe { &*(environment as *const LogBuffer) };
    buffer.borrow_mut().push((status, text(message)));
}

unsafe extern "C" fn capture3(
    environment: Fmi3InstanceEnvironment,
    status: Fmi3Status,
    _category: Fmi3String,
    message: Fmi3String,
) {
    // SAFETY: as for `capture2`.
    let buffer = unsafe { &*(environment as *const LogBuffer) };
    buffer.borrow_mut().push((status as c_int, text(message)));
}

fn logger2() -> Fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, c_int, Fmi2String, Fmi2String);
    // SAFETY: see `capture2`: same fixed parameters, no variadic ones read.
    unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(capture2) }
}

/// The states of the FMI 2.0 model-exchange machine an instance can be in,
/// in the columns of the standard's table (`start, end` has no instance,
/// `fatal` is never entered: no function returns `fmi2Fatal`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
}

const STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::EventMode,
    State::ContinuousTimeMode,
    State::Terminated,
    State::Error,
];

/// The FMI 2.0.4 model-exchange table (section 3.2.3) for the 32 functions
/// that take an instance, in the standard's order, in the columns of
/// [`STATES`] (x = allowed). Footnoted cells: `fmi2GetReal` and the other
/// getters in `error` (7: "always, but retrieved values are usable for
/// debugging only"); `fmi2SetReal` by causality and variability (1, 3, 4,
/// 5: an input may be set in all four columns); `fmi2SetTime` in Event Mode
/// only for a purely discrete-time FMU (the plant has 19 continuous states:
/// `.`); `fmi2GetNominalsOfContinuousStates` in Initialization Mode since
/// FMI 2.0.3.
const STANDARD: [(&str, &str); 32] = [
    ("fmi2SetDebugLogging", "xxxxxx"),
    ("fmi2FreeInstance", "xxxxxx"),
    ("fmi2SetupExperiment", "x....."),
    ("fmi2EnterInitializationMode", "x....."),
    ("fmi2ExitInitializationMode", ".x...."),
    ("fmi2Terminate", "..xx.."),
    ("fmi2Reset", "xxxxxx"),
    ("fmi2GetReal", ".xxxxx"),
    ("fmi2GetInteger", ".xxxxx"),
    ("fmi2GetBoolean", ".xxxxx"),
    ("fmi2GetString", ".xxxxx"),
    ("fmi2SetReal", "xxxx.."),
    ("fmi2SetInteger", "xxx..."),
    ("fmi2SetBoolean", "xxx..."),
    ("fmi2SetString", "xxx..."),
    ("fmi2GetFMUstate", "xxxxxx"),
    ("fmi2SetFMUstate", "xxxxxx"),
    ("fmi2FreeFMUstate", "xxxxxx"),
    ("fmi2SerializedFMUstateSize", "xxxxxx"),
    ("fmi2SerializeFMUstate", "xxxxxx"),
    ("fmi2DeSerializeFMUstate", "xxxxxx"),
    ("fmi2GetDirectionalDerivative", ".xxxxx"),
    ("fmi2EnterEventMode", "..xx.."),
    ("fmi2NewDiscreteStates", "..x..."),
    ("fmi2EnterContinuousTimeMode", "..x..."),
    ("fmi2CompletedIntegratorStep", "...x.."),
    ("fmi2SetTime", "...x.."),
    ("fmi2SetContinuousStates", "...x.."),
    ("fmi2GetEventIndicators", ".xxxxx"),
    ("fmi2GetContinuousStates", ".xxxxx"),
    ("fmi2GetDerivatives", ".xxxxx"),
    ("fmi2GetNominalsOfContinuousStates", "xxxxxx"),
];

/// Functions the plant does not provide (its model description says so):
/// allowed by the table, refused as "not provided".
const NOT_PROVIDED: [&str; 1] = ["fmi2GetDirectionalDerivative"];

/// A state the plant can evaluate: at rest, level, rotors near hover.
fn valid_state() -> [f64; N] {
    let mut x = [0.0; N];
    x[9] = 1.0;
    x[13..19].fill(700.0);
    x
}

fn value_reference(name: &str) -> u32 {
    PlantFmu::build_table().unwrap().value_reference(name).unwrap()
}

/// A plant instance of FMI 2.0 model exchange, its log and a saved state.
struct Me2 {
    c: Fmi2Component,
    log: Box<LogBuffer>,
    _functions: Box<Fmi2CallbackFunctions>,
    saved: Fmi2FmuState,
    blob: Vec<u8>,
}

impl Drop for Me2 {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: a live instance, freed once; it frees the states it made.
            unsafe { fmi2FreeInstance(self.c) };
        }
    }
}

fn ok2(status: Fmi2Status, what: &str) {
    assert_eq!(status, Fmi2Status::Ok, "{what}");
}

impl Me2 {
    fn new() -> Self {
        let log: Box<LogBuffer> = Box::default();
        let functions = Box::new(Fmi2CallbackFunctions {
            logger: Some(logger2()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const LogBuffer as *mut c_void,
        });
        let table = PlantFmu::build_table().unwrap();
        let guid = CString::new(Fmi2Description::of::<PlantFmu>(&table).unwrap().guid).unwrap();
        // SAFETY: valid strings; the callbacks outlive the instance. 0 = fmi2ModelExchange.
        let c = unsafe {
            fmi2Instantiate(
                c"me-table".as_ptr(),
                0,
                guid.as_ptr(),
                std::ptr::null(),
                &*functions,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        let mut me = Self {
            c,
            log,
            _functions: functions,
            saved: std::ptr::null_mut(),
            blob: Vec::new(),
        };
        // SAFETY: a live instance and writable out-arguments.
        unsafe {
            ok2(fmi2GetFMUstate(c, &mut me.saved), "get state");
            let mut size = 0;
            ok2(fmi2SerializedFMUstateSize(c, me.saved, &mut size), "size");
            me.blob = vec![0; size];
            ok2(
                fmi2SerializeFMUstate(c, me.saved, me.blob.as_mut_ptr().cast(), size),
                "serialize",
            );
        }
        me
    }

    /// Brings the instance to `state` the way a master does.
    fn drive(&mut self, state: State) {
        let c = self.c;
        // SAFETY: a live instance.
        unsafe {
            if state == State::Instantiated {
                return;
            }
            ok2(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "setup");
            ok2(fmi2EnterInitializationMode(c), "enter");
            if state == State::InitializationMode {
                return;
            }
            ok2(fmi2ExitInitializationMode(c), "exit");
            match state {
                State::Terminated => ok2(fmi2Terminate(c), "terminate"),
                State::ContinuousTimeMode => ok2(fmi2EnterContinuousTimeMode(c), "continuous-time mode"),
                State::Error => {
                    ok2(fmi2EnterContinuousTimeMode(c), "continuous-time mode");
                    assert_eq!(fmi2SetTime(c, f64::NAN), Fmi2Status::Error);
                }
                _ => {}
            }
        }
    }

    fn log(&self) -> Vec<Logged> {
        self.log.borrow().clone()
    }

    /// Calls the function named `name` with valid arguments.
    fn call(&mut self, name: &str) -> Fmi2Status {
        let c = self.c;
        let mut real = [0.0f64; 1];
        let mut int = [0 as c_int; 1];
        let mut string: [Fmi2String; 1] = [std::ptr::null()];
        let mut vector = [0.0f64; N];
        let category = [c"logStatusError".as_ptr()];
        let command = value_reference("omega_cmd[1]");
        let x = valid_state();
        let mut flags: [Fmi2Boolean; 2] = [0; 2];
        let mut info = Fmi2EventInfo {
            new_discrete_states_needed: 0,
            terminate_simulation: 0,
            nominals_of_continuous_states_changed: 0,
            values_of_continuous_states_changed: 0,
            next_event_time_defined: 0,
            next_event_time: 0.0,
        };
        // SAFETY: a live instance, arrays as long as the counts passed.
        unsafe {
            match name {
                "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 1, 1, category.as_ptr()),
                // No status: the answer is in the log (an error would be logged).
                "fmi2FreeInstance" => {
                    fmi2FreeInstance(c);
                    self.c = std::ptr::null_mut();
                    Fmi2Status::Ok
                }
                "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
                "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
                "fmi2Terminate" => fmi2Terminate(c),
                "fmi2Reset" => fmi2Reset(c),
                "fmi2GetReal" => fmi2GetReal(c, &command, 1, real.as_mut_ptr()),
                "fmi2GetInteger" => fmi2GetInteger(c, std::ptr::null(), 0, int.as_mut_ptr()),
                "fmi2GetBoolean" => fmi2GetBoolean(c, std::ptr::null(), 0, int.as_mut_ptr()),
                "fmi2GetString" => fmi2GetString(c, std::ptr::null(), 0, string.as_mut_ptr()),
                // An input: settable in every state whose cell allows fmi2SetReal.
                "fmi2SetReal" => fmi2SetReal(c, &command, 1, &700.0),
                "fmi2SetInteger" => fmi2SetInteger(c, std::ptr::null(), 0, int.as_ptr()),
                "fmi2SetBoolean" => fmi2SetBoolean(c, std::ptr::null(), 0, int.as_ptr()),
                "fmi2SetString" => fmi2SetString(c, std::ptr::null(), 0, string.as_ptr()),
                "fmi2GetFMUstate" => {
                    let mut state = std::ptr::null_mut();
                    fmi2GetFMUstate(c, &mut state)
                }
                "fmi2SetFMUstate" => fmi2SetFMUstate(c, self.saved),
                "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut self.saved),
                "fmi2SerializedFMUstateSize" => {
                    let mut size = 0;
                    fmi2SerializedFMUstateSize(c, self.saved, &mut size)
                }
                "fmi2SerializeFMUstate" => {
                    let mut bytes = vec![0u8; self.blob.len()];
                    fmi2SerializeFMUstate(c, self.saved, bytes.as_mut_ptr().cast(), bytes.len())
                }
                "fmi2DeSerializeFMUstate" => {
                    let mut state = std::ptr::null_mut();
                    fmi2DeSerializeFMUstate(c, self.blob.as_ptr().cast(), self.blob.len(), &mut state)
                }
                "fmi2GetDirectionalDerivative" => {
                    let (known, mut unknown) = ([1.0], [0.0]);
                    fmi2GetDirectionalDerivative(c, &0, 1, &0, 1, known.as_ptr(), unknown.as_mut_ptr())
                }
                "fmi2EnterEventMode" => fmi2EnterEventMode(c),
                "fmi2NewDiscreteStates" => fmi2NewDiscreteStates(c, &mut info),
                "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
                "fmi2CompletedIntegratorStep" => {
                    let (enter, terminate) = flags.split_at_mut(1);
                    fmi2CompletedIntegratorStep(c, 1, &mut enter[0], &mut terminate[0])
                }
                // The start time: the earliest a master may set.
                "fmi2SetTime" => fmi2SetTime(c, 0.0),
                "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, x.as_ptr(), N),
                "fmi2GetEventIndicators" => fmi2GetEventIndicators(c, real.as_mut_ptr(), 0),
                "fmi2GetContinuousStates" => fmi2GetContinuousStates(c, vector.as_mut_ptr(), N),
                "fmi2GetDerivatives" => fmi2GetDerivatives(c, vector.as_mut_ptr(), N),
                "fmi2GetNominalsOfContinuousStates" => fmi2GetNominalsOfContinuousStates(c, vector.as_mut_ptr(), N),
                other => panic!("no call for {other}"),
            }
        }
    }
}

/// How an instance answered a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Answer {
    NotAllowed,
    NotProvided,
    Allowed,
    /// `fmi2Error` for another reason (valid arguments refused).
    Refused,
}

fn answer_of(status: Fmi2Status, log: &[Logged]) -> Answer {
    let said = |words: &str| log.iter().any(|(s, m)| *s == 3 && m.contains(words));
    match status {
        Fmi2Status::Error if said("illegal call sequence") => Answer::NotAllowed,
        Fmi2Status::Error if said("not provided") => Answer::NotProvided,
        Fmi2Status::Error => Answer::Refused,
        // An error logged behind another status (fmi2FreeInstance has no status).
        _ if log.iter().any(|(s, _)| *s >= 3) => Answer::Refused,
        _ => Answer::Allowed,
    }
}

/// What `name` answers in `state` on a fresh plant instance brought there.
fn answer_in(state: State, name: &str) -> (Answer, Fmi2Status, Vec<Logged>) {
    let mut me = Me2::new();
    me.drive(state);
    me.log.borrow_mut().clear();
    let status = me.call(name);
    let log = me.log();
    (answer_of(status, &log), status, log)
}

/// Issue 18, defect 6: every (state, function) pair of the FMI 2.0.4
/// model-exchange table that the plant's model-exchange instance can reach
/// (32 functions in 6 states), through the C API, answers as the table says.
#[test]
fn every_reachable_state_and_function_pair_of_the_plants_model_exchange_answers_as_the_fmi_2_0_4_table_says() {
    let mut disagreements = Vec::new();
    let mut counts = [0usize; 3];
    for (name, row) in STANDARD {
        assert_eq!(row.len(), STATES.len(), "{name}");
        for (state, mark) in STATES.iter().zip(row.chars()) {
            let (answer, status, log) = answer_in(*state, name);
            let expected = if mark != 'x' {
                Answer::NotAllowed
            } else if NOT_PROVIDED.contains(&name) {
                Answer::NotProvided
            } else {
                Answer::Allowed
            };
            if answer == expected {
                counts[expected as usize] += 1;
            } else {
                disagreements.push(format!(
                    "{name} in {state:?}: {answer:?} ({status:?}), the table says {expected:?}; {log:?}"
                ));
            }
        }
    }
    println!(
        "model-exchange table: {} of 192 pairs agree ({} not allowed, {} not provided, {} allowed)",
        counts.iter().sum::<usize>(),
        counts[0],
        counts[1],
        counts[2]
    );
    assert!(disagreements.is_empty(), "{}", disagreements.join("\n"));
    assert_eq!(counts.iter().sum::<usize>(), 32 * 6);
}

/// Issue 18, defect 6: `fmi2SetTime` in Event Mode was accepted; the table
/// allows it there only for a purely discrete-time FMU, and the plant has
/// continuous states.
#[test]
fn regression_me_table_set_time_in_event_mode_is_refused() {
    let (answer, status, log) = answer_in(State::EventMode, "fmi2SetTime");
    assert_eq!(answer, Answer::NotAllowed, "{status:?} {log:?}");
}

/// Issue 18, defect 6: `fmi2GetNominalsOfContinuousStates` in Initialization
/// Mode and `fmi2EnterEventMode` in Event Mode were refused although the
/// table allows them.
#[test]
fn regression_me_table_nominals_in_initialization_and_enter_event_mode_in_event_mode_are_allowed() {
    let (answer, status, log) = answer_in(State::InitializationMode, "fmi2GetNominalsOfContinuousStates");
    assert_eq!(answer, Answer::Allowed, "{status:?} {log:?}");
    let (answer, status, log) = answer_in(State::EventMode, "fmi2EnterEventMode");
    assert_eq!(answer, Answer::Allowed, "{status:?} {log:?}");
}

/// Issue 18, defect 6: `fmi2SetTime` before the start time was accepted (and
/// `fmi3SetTime` the same): the independent variable starts at the start time.
#[test]
fn regression_me_set_time_before_the_start_time_is_refused_in_both_versions() {
    let mut me = Me2::new();
    me.drive(State::ContinuousTimeMode);
    // SAFETY: a live instance.
    unsafe {
        ok2(fmi2SetTime(me.c, 0.5), "forward");
        assert_eq!(fmi2SetTime(me.c, -1e-3), Fmi2Status::Error);
    }
    assert!(
        me.log()
            .iter()
            .any(|(s, m)| *s == 3 && m.contains("before the start time")),
        "{:?}",
        me.log()
    );
    let me3 = Me3::new();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi3SetTime(me3.c, 0.25), Fmi3Status::Ok);
        assert_eq!(fmi3SetTime(me3.c, -0.25), Fmi3Status::Error);
    }
    assert!(
        me3.log
            .borrow()
            .iter()
            .any(|(s, m)| *s == 3 && m.contains("before the start time")),
        "{:?}",
        me3.log.borrow()
    );
}

/// A plant instance of FMI 3.0 model exchange in Continuous-Time Mode.
struct Me3 {
    c: Fmi3InstanceHandle,
    log: Box<LogBuffer>,
}

impl Drop for Me3 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi3FreeInstance(self.c) };
    }
}

impl Me3 {
    fn new() -> Self {
        let log: Box<LogBuffer> = Box::default();
        let table = PlantFmu::build_table().unwrap();
        let token = CString::new(Fmi3Description::of::<PlantFmu>(&table).unwrap().token).unwrap();
        let environment = &*log as *const LogBuffer as *mut c_void;
        // SAFETY: valid strings; the log outlives the instance.
        let c = unsafe {
            fmi3InstantiateModelExchange(
                c"me3".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                true,
                environment,
                Some(capture3),
            )
        };
        assert!(!c.is_null(), "{:?}", log.borrow());
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                Fmi3Status::Ok
            );
            assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Ok);
            assert_eq!(fmi3EnterContinuousTimeMode(c), Fmi3Status::Ok);
        }
        Self { c, log }
    }
}

/// The state vectors of issue 18 (defect 2) that the model cannot evaluate.
fn unevaluable_states() -> Vec<(&'static str, [f64; N])> {
    let with = |range: std::ops::Range<usize>, value: f64| {
        let mut x = valid_state();
        x[range].fill(value);
        x
    };
    vec![
        ("q = 0", with(6..10, 0.0)),
        ("tiny q", with(6..10, 1e-160)),
        ("denormal q", with(6..10, 5e-324)),
        ("|v| = 1e300", with(3..4, 1e300)),
        ("|Omega| = 1e300", with(10..11, 1e300)),
        ("|omega| = 1e300", with(18..19, 1e300)),
    ]
}

/// Every Real value reference of the plant (outputs, states, derivatives,
/// inputs, parameters).
fn every_real() -> Vec<u32> {
    let table = PlantFmu::build_table().unwrap();
    (0..table.scalars().len() as u32)
        .filter(|&vr| matches!(table.scalar(vr).unwrap().1.kind, Kind::Real { .. }))
        .collect()
}

/// Issue 18, defect 2, through the C API of both versions: a state vector
/// the model cannot evaluate (zero, tiny or denormal quaternion; |v|,
/// |Omega| or |omega| of 1e300) was taken with OK, after which `phi` read
/// NaN under an error ("please report this as a bug") and the instance was
/// lost. Now the set call returns Discard with a message, the states stay
/// the previous ones, and every Real and the derivatives read finite under OK.
#[test]
fn regression_me_unevaluable_states_are_discarded_at_the_set_call_in_both_versions() {
    let reals = every_real();
    let good = valid_state();
    for (what, bad) in unevaluable_states() {
        let mut me = Me2::new();
        me.drive(State::ContinuousTimeMode);
        let me3 = Me3::new();
        let mut values = vec![f64::NAN; reals.len()];
        let mut held = [f64::NAN; N];
        let mut dx = [f64::NAN; N];
        // SAFETY: live instances, arrays as long as the counts passed.
        unsafe {
            ok2(fmi2SetContinuousStates(me.c, good.as_ptr(), N), what);
            me.log.borrow_mut().clear();
            assert_eq!(
                fmi2SetContinuousStates(me.c, bad.as_ptr(), N),
                Fmi2Status::Discard,
                "{what}"
            );
            ok2(fmi2GetContinuousStates(me.c, held.as_mut_ptr(), N), what);
            assert_eq!(held, good, "{what}: FMI 2.0 keeps the previous states");
            ok2(
                fmi2GetReal(me.c, reals.as_ptr(), reals.len(), values.as_mut_ptr()),
                what,
            );
            assert!(values.iter().all(|v| v.is_finite()), "{what}: {values:?}");
            ok2(fmi2GetDerivatives(me.c, dx.as_mut_ptr(), N), what);
            assert!(dx.iter().all(|v| v.is_finite()), "{what}");
            ok2(fmi2SetContinuousStates(me.c, good.as_ptr(), N), "usable afterwards");

            assert_eq!(
                fmi3SetContinuousStates(me3.c, good.as_ptr(), N),
                Fmi3Status::Ok,
                "{what}"
            );
            assert_eq!(
                fmi3SetContinuousStates(me3.c, bad.as_ptr(), N),
                Fmi3Status::Discard,
                "{what}"
            );
            held.fill(f64::NAN);
            assert_eq!(
                fmi3GetContinuousStates(me3.c, held.as_mut_ptr(), N),
                Fmi3Status::Ok,
                "{what}"
            );
            assert_eq!(held, good, "{what}: FMI 3.0 keeps the previous states");
            values.fill(f64::NAN);
            assert_eq!(
                fmi3GetFloat64(me3.c, reals.as_ptr(), reals.len(), values.as_mut_ptr(), reals.len()),
                Fmi3Status::Ok,
                "{what}"
            );
            assert!(values.iter().all(|v| v.is_finite()), "{what}: {values:?}");
            dx.fill(f64::NAN);
            assert_eq!(
                fmi3GetContinuousStateDerivatives(me3.c, dx.as_mut_ptr(), N),
                Fmi3Status::Ok,
                "{what}"
            );
            assert!(dx.iter().all(|v| v.is_finite()), "{what}");
        }
        let discarded = me.log().iter().any(|(s, m)| *s == 2 && m.contains("unchanged"));
        assert!(discarded, "{what}: {:?}", me.log());
        let discarded3 = me3.log.borrow().iter().any(|(s, m)| *s == 2 && m.contains("unchanged"));
        assert!(discarded3, "{what}: {:?}", me3.log.borrow());
    }
}

/// A state vector the model-exchange domain takes (a rotor speed 5 % above
/// `k_omega omega_max`, an integrator's overshoot inside the margin) also
/// restores from its serialized FMU state: the restore check of the plant is
/// the set call's, so a state the FMU accepted is never refused on its way
/// back (the review of issue 18 found the two bounds apart: 1.1 and 1 + 1e-9).
#[test]
fn regression_an_accepted_model_exchange_state_restores_from_its_bytes() {
    let mut me = Me2::new();
    me.drive(State::ContinuousTimeMode);
    let vr = [value_reference("k_omega"), value_reference("omega_max")];
    let mut p = [0.0; 2];
    let mut x = valid_state();
    let mut back = [f64::NAN; N];
    // SAFETY: a live instance; arrays as long as the counts passed; the
    // states are freed by their instance.
    unsafe {
        ok2(fmi2GetReal(me.c, vr.as_ptr(), 2, p.as_mut_ptr()), "k_omega, omega_max");
        x[13] = 1.05 * p[0] * p[1];
        ok2(fmi2SetContinuousStates(me.c, x.as_ptr(), N), "an overshooting rotor");
        let mut saved: Fmi2FmuState = std::ptr::null_mut();
        ok2(fmi2GetFMUstate(me.c, &mut saved), "get state");
        let mut size = 0;
        ok2(fmi2SerializedFMUstateSize(me.c, saved, &mut size), "size");
        let mut bytes = vec![0u8; size];
        ok2(
            fmi2SerializeFMUstate(me.c, saved, bytes.as_mut_ptr().cast(), size),
            "serialize",
        );
        ok2(fmi2SetContinuousStates(me.c, valid_state().as_ptr(), N), "other states");
        let mut restored: Fmi2FmuState = std::ptr::null_mut();
        ok2(
            fmi2DeSerializeFMUstate(me.c, bytes.as_ptr().cast(), size, &mut restored),
            "deserialize",
        );
        ok2(fmi2SetFMUstate(me.c, restored), "restore");
        ok2(fmi2GetContinuousStates(me.c, back.as_mut_ptr(), N), "states");
    }
    assert_eq!(back, x, "{:?}", me.log());
}
