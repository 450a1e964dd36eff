//! Regression tests, through the FMI 2.0 C entry points, for the defects an
//! adversarial review found: each test is named after the defect it pins.

use hexa_airship::fmi::ClosedLoopFmu;
use hexa_airship::fmi::core::Model;
use hexa_airship::fmi::core::hash::fnv1a64;
use hexa_airship::fmi::fmi2::Fmi2Description;
use hexa_airship::fmi::fmi2::entry::*;
use hexa_airship::fmi::fmi2::types::*;
use hexa_airship::fmi::{ControllerFmu, PlantFmu};
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;
use std::time::Instant;

/// Messages of every instance, tagged with the instance name.
static MESSAGES: Mutex<Vec<(String, Fmi2Status, String)>> = Mutex::new(Vec::new());

/// The FMU's logger callback. FMI declares it variadic; the FMU passes no
/// variadic arguments, so on x86-64 (System V) a callee with the five fixed
/// parameters reads the same registers (test code only).
extern "C" fn record(
    _env: *mut c_void,
    name: *const c_char,
    status: Fmi2Status,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings that live across the call.
    let (name, message) = unsafe { (CStr::from_ptr(name), CStr::from_ptr(message)) };
    MESSAGES.lock().unwrap().push((
        name.to_string_lossy().into_owned(),
        status,
        message.to_string_lossy().replace("%%", "%"),
    ));
}

fn messages_of(name: &str) -> Vec<String> {
    MESSAGES
        .lock()
        .unwrap()
        .iter()
        .filter(|(n, _, _)| n == name)
        .map(|(_, _, m)| m.clone())
        .collect()
}

/// One instance, addressed by variable names.
struct Instance {
    c: Fmi2Component,
    name: String,
    vrs: std::collections::HashMap<String, u32>,
}

/// The callbacks of every instance: [`record`] as the logger.
fn callbacks() -> Fmi2CallbackFunctions {
    // SAFETY: see `record`: same registers for the fixed arguments.
    let logger: Fmi2CallbackLogger = unsafe { std::mem::transmute(record as extern "C" fn(_, _, _, _, _)) };
    Fmi2CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

fn instantiate<M: Model>(name: &str) -> Instance {
    let table = M::build_table().unwrap();
    let guid = CString::new(Fmi2Description::of::<M>(&table).unwrap().guid).unwrap();
    let functions = callbacks();
    let c_name = CString::new(name).unwrap();
    // SAFETY: valid strings and callbacks; `functions` outlives the call (the FMU copies what it keeps).
    let c = unsafe {
        fmi2Instantiate(
            c_name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "{name}: {:?}", messages_of(name));
    let vrs = table
        .scalars()
        .iter()
        .enumerate()
        .map(|(vr, _)| (table.scalar_name(vr as u32).unwrap(), vr as u32))
        .collect();
    Instance {
        c,
        name: name.to_owned(),
        vrs,
    }
}

impl Instance {
    fn vr(&self, name: &str) -> u32 {
        self.vrs[name]
    }
    fn set(&self, names: &[&str], values: &[f64]) -> Fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        // SAFETY: a live instance, arrays of equal length.
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    fn get(&self, names: &[&str]) -> (Fmi2Status, Vec<f64>) {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: a live instance, arrays of equal length.
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        (status, values)
    }
    fn start(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
            assert_eq!(
                fmi2EnterInitializationMode(self.c),
                Fmi2Status::Ok,
                "{:?}",
                messages_of(&self.name)
            );
            assert_eq!(fmi2ExitInitializationMode(self.c), Fmi2Status::Ok);
        }
    }
    fn step(&self, t: f64, dt: f64) -> Fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2DoStep(self.c, t, dt, 1) }
    }
    fn errors(&self) -> Vec<String> {
        messages_of(&self.name)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn has(messages: &[String], words: &[&str]) -> bool {
    messages.iter().any(|m| words.iter().all(|w| m.contains(w)))
}

#[test]
fn regression_1_tiny_fixed_step_sizes_are_refused_not_attempted() {
    for (name, value) in [("h", 1e-9), ("h", 1e-12), ("h", 5e-324), ("Ts", 1e-12), ("Ts", 0.0)] {
        let fmu = instantiate::<ClosedLoopFmu>(&format!("tiny-{name}-{value:e}"));
        assert_eq!(fmu.set(&[name], &[value]), Fmi2Status::Error);
        assert!(
            has(&fmu.errors(), &[name, "outside its declared range"]),
            "{:?}",
            fmu.errors()
        );
    }
    // Within the ranges, a step that would need more than 1e6 substeps is
    // refused at once, with the reason, instead of running for minutes.
    let fmu = instantiate::<PlantFmu>("long-step");
    assert_eq!(fmu.set(&["h"], &[1e-5]), Fmi2Status::Ok);
    fmu.start();
    let started = Instant::now();
    assert_eq!(fmu.step(0.0, 100.0), Fmi2Status::Error);
    assert!(started.elapsed().as_secs_f64() < 0.5, "refused, not attempted");
    assert!(
        has(
            &fmu.errors(),
            &["1.000e7 integration substeps", "shorter communication steps"]
        ),
        "{:?}",
        fmu.errors()
    );
}

#[test]
fn regression_3_extreme_parameters_are_refused_when_set() {
    let cases: [(&str, f64); 8] = [
        ("T_nom", 5e-324),
        ("V", 1.79e308),
        ("m_t", 1.79e308),
        ("g", 1.79e308),
        ("k_f", 5e-324),
        ("R_air", 5e-324),
        ("R_helium", 1e-300),
        ("T_amb", 1e300),
    ];
    for (name, value) in cases {
        let fmu = instantiate::<ClosedLoopFmu>(&format!("extreme-{name}"));
        assert_eq!(fmu.set(&[name], &[value]), Fmi2Status::Error, "{name} = {value}");
        assert!(
            has(&fmu.errors(), &[name, "outside its declared range"]),
            "{:?}",
            fmu.errors()
        );
    }
}

#[test]
fn regression_4_extreme_inputs_are_refused() {
    let controller = instantiate::<ControllerFmu>("extreme-Omega");
    controller.start();
    assert_eq!(controller.set(&["Omega[1]"], &[1.79e308]), Fmi2Status::Error);
    assert!(has(&controller.errors(), &["Omega[1]", "outside its declared range"]));
    let closed = instantiate::<ClosedLoopFmu>("extreme-start");
    assert_eq!(closed.set(&["r_start[1]"], &[-1e308]), Fmi2Status::Error);
    let legs = instantiate::<ClosedLoopFmu>("extreme-leg");
    let mission = CString::new(r#"[{"target_m":[1e308,0,5],"speed_m_s":0.5,"hold_s":1,"heading_rad":0}]"#).unwrap();
    let pointer = mission.as_ptr();
    let vr = legs.vr("mission");
    // SAFETY: a live instance, one string.
    assert_eq!(unsafe { fmi2SetString(legs.c, &vr, 1, &pointer) }, Fmi2Status::Error);
    assert!(has(&legs.errors(), &["target_m[1]", "outside"]), "{:?}", legs.errors());
}

#[test]
fn regression_5_tiny_communication_steps_still_integrate() {
    // 1e5 steps of 1e-12 s in the climb: the vehicle moves by v_z * 1e-7 s.
    let fmu = instantiate::<ClosedLoopFmu>("tiny-steps");
    fmu.start();
    let mut t = 0.0;
    for _ in 0..500 {
        assert_eq!(fmu.step(t, 0.01), Fmi2Status::Ok);
        t += 0.01;
    }
    let (_, before) = fmu.get(&["r[3]", "v[3]"]);
    assert!(before[1] > 0.2, "climbing: {before:?}");
    for _ in 0..100_000 {
        assert_eq!(fmu.step(t, 1e-12), Fmi2Status::Ok);
        t += 1e-12;
    }
    let (_, after) = fmu.get(&["r[3]"]);
    let moved = after[0] - before[0];
    let expected = before[1] * 1e-7;
    assert!(
        (moved / expected - 1.0).abs() < 0.1,
        "moved {moved:e} m, expected {expected:e} m"
    );
    // And the clock is the master's.
    let mut last = 0.0;
    // SAFETY: a live instance, a writable double.
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut last) },
        Fmi2Status::Ok
    );
    assert_eq!(last, t);
}

/// The payload (JSON) of a serialized state, and a function that puts a new
/// payload back with its lengths and checksum recomputed (a forged blob).
fn forge(blob: &[u8], edit: impl Fn(&str) -> String) -> Vec<u8> {
    let key_len = u32::from_le_bytes(blob[8..12].try_into().unwrap()) as usize;
    let payload_at = 12 + key_len + 8;
    let payload_len = u64::from_le_bytes(blob[12 + key_len..payload_at].try_into().unwrap()) as usize;
    let payload = std::str::from_utf8(&blob[payload_at..payload_at + payload_len]).unwrap();
    let edited = edit(payload);
    assert_ne!(edited, payload, "the edit must change something");
    let mut out = blob[..12 + key_len].to_vec();
    out.extend_from_slice(&(edited.len() as u64).to_le_bytes());
    out.extend_from_slice(edited.as_bytes());
    let checksum = fnv1a64(&out);
    out.extend_from_slice(&checksum.to_le_bytes());
    out
}

fn serialized(fmu: &Instance) -> Vec<u8> {
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: a live instance; the state and the buffer are ours.
    unsafe {
        assert_eq!(fmi2GetFMUstate(fmu.c, &mut state), Fmi2Status::Ok);
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, state, &mut size), Fmi2Status::Ok);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(fmu.c, state, bytes.as_mut_ptr() as *mut c_char, size),
            Fmi2Status::Ok
        );
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), Fmi2Status::Ok);
        bytes
    }
}

fn deserialize(fmu: &Instance, bytes: &[u8]) -> Fmi2Status {
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    // SAFETY: a live instance; `bytes` is readable.
    let status = unsafe { fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut state) };
    if !state.is_null() {
        // SAFETY: ours.
        unsafe { fmi2FreeFMUstate(fmu.c, &mut state) };
    }
    status
}

#[test]
fn regression_7_a_forged_fmu_state_with_a_valid_checksum_is_refused() {
    let source = instantiate::<ClosedLoopFmu>("forge-source");
    source.start();
    assert_eq!(source.step(0.0, 0.5), Fmi2Status::Ok);
    let blob = serialized(&source);
    let target = instantiate::<ClosedLoopFmu>("forge-clean");
    assert_eq!(
        deserialize(&target, &blob),
        Fmi2Status::Ok,
        "the genuine state is accepted"
    );
    let forgeries: [(&str, &str, &str); 4] = [
        (
            "controller_period_s",
            "\"controller_period_s\":0.001",
            "\"controller_period_s\":0.0",
        ),
        (
            "integration_step_s",
            "\"integration_step_s\":0.001",
            "\"integration_step_s\":0.0",
        ),
        ("k_f", "\"k_f\":0.000012838", "\"k_f\":-0.000012838"),
        ("vector", "\"vector\":[", "\"vector\":[1e300,"),
    ];
    for (what, from, to) in forgeries {
        let forged = forge(&blob, |p| p.replacen(from, to, 1));
        let target = instantiate::<ClosedLoopFmu>(&format!("forge-{what}"));
        assert_eq!(deserialize(&target, &forged), Fmi2Status::Error, "{what}");
        assert!(
            has(&target.errors(), &["fmi2DeSerializeFMUstate"]),
            "{what}: {:?}",
            target.errors()
        );
    }
    // A zero quaternion in the plant's state.
    let plant = instantiate::<PlantFmu>("forge-plant");
    plant.start();
    let blob = serialized(&plant);
    let forged = forge(&blob, |p| {
        // The state vector: r (3), v (3), then q (4) = [0, 0, 0, 1] at rest.
        let at = p.find("\"vector\":[").unwrap() + "\"vector\":[".len();
        let end = at + p[at..].find(']').unwrap();
        let mut x: Vec<String> = p[at..end].split(',').map(str::to_owned).collect();
        x[9] = "0.0".into();
        format!("{}{}{}", &p[..at], x.join(","), &p[end..])
    });
    assert_eq!(deserialize(&plant, &forged), Fmi2Status::Error);
    assert!(has(&plant.errors(), &["quaternion"]), "{:?}", plant.errors());
}

#[test]
fn regression_8_status_and_integer_calls_are_checked_against_the_state_table() {
    let fmu = instantiate::<PlantFmu>("state-table");
    let mut value = 0i32;
    // SAFETY: a live instance, writable outputs.
    unsafe {
        assert_eq!(
            fmi2GetIntegerStatus(fmu.c, 0, &mut value),
            Fmi2Status::Error,
            "not in instantiated"
        );
    }
    let fmu = instantiate::<PlantFmu>("state-table-2");
    // SAFETY: as above; nvr = 0 is a valid empty call, but not in this state.
    unsafe {
        assert_eq!(
            fmi2GetInteger(fmu.c, std::ptr::null(), 0, std::ptr::null_mut()),
            Fmi2Status::Error
        );
    }
    assert!(has(&fmu.errors(), &["fmi2GetInteger", "illegal call sequence"]));
}

#[test]
fn regression_9_a_huge_nvr_is_refused_before_memory_is_touched() {
    let fmu = instantiate::<ClosedLoopFmu>("huge-nvr");
    fmu.start();
    let huge = 1usize << 31;
    let vr = [0u32];
    let value = [1.0f64];
    let text = CString::new("x").unwrap();
    let strings = [text.as_ptr()];
    // SAFETY: the pointers are valid for one element; the FMU must refuse the
    // count before it reads (or allocates for) more than that.
    unsafe {
        assert_eq!(fmi2SetReal(fmu.c, vr.as_ptr(), huge, value.as_ptr()), Fmi2Status::Error);
        let fmu = instantiate::<ClosedLoopFmu>("huge-nvr-2");
        let mut out = [std::ptr::null::<c_char>()];
        assert_eq!(
            fmi2GetString(fmu.c, vr.as_ptr(), huge, out.as_mut_ptr()),
            Fmi2Status::Error
        );
        let fmu = instantiate::<ClosedLoopFmu>("huge-nvr-3");
        assert_eq!(
            fmi2SetString(fmu.c, vr.as_ptr(), huge, strings.as_ptr()),
            Fmi2Status::Error
        );
        let fmu = instantiate::<ClosedLoopFmu>("huge-nvr-4");
        assert_eq!(fmi2SetDebugLogging(fmu.c, 1, huge, strings.as_ptr()), Fmi2Status::Error);
        assert!(has(&fmu.errors(), &["nCategories"]));
    }
    assert!(
        has(&fmu.errors(), &["nvr = 2147483648 is more than"]),
        "{:?}",
        fmu.errors()
    );
    // fmi2GetBoolean writes nothing after an error.
    let fmu = instantiate::<ControllerFmu>("boolean");
    fmu.start();
    let vrs = [fmu.vr("use_external_reference"), 99_999];
    let mut out = [7, 7];
    // SAFETY: arrays of two.
    assert_eq!(
        unsafe { fmi2GetBoolean(fmu.c, vrs.as_ptr(), 2, out.as_mut_ptr()) },
        Fmi2Status::Error
    );
    assert_eq!(out, [7, 7]);
}

#[test]
fn regression_10_fmu_states_are_owned_and_freed_by_their_instance() {
    // A handle of another instance, or one already freed, is refused, not used.
    let a = instantiate::<PlantFmu>("owner-a");
    let b = instantiate::<PlantFmu>("owner-b");
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    // SAFETY: live instances; the FMU checks which handles are its own.
    unsafe {
        assert_eq!(fmi2GetFMUstate(a.c, &mut state), Fmi2Status::Ok);
        assert_eq!(fmi2SetFMUstate(b.c, state), Fmi2Status::Error);
        assert!(has(&b.errors(), &["not a live state of this instance"]));
        let copy = state;
        assert_eq!(fmi2FreeFMUstate(a.c, &mut state), Fmi2Status::Ok);
        assert!(state.is_null());
        assert_eq!(
            fmi2SetFMUstate(a.c, copy),
            Fmi2Status::Error,
            "a freed state is refused"
        );
    }
    // States a master never frees go with their instance: memory stays flat.
    let resident = || {
        let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
        statm.split_whitespace().nth(1).unwrap().parse::<f64>().unwrap() * 4096.0 / 1e6
    };
    let mut first = 0.0;
    for round in 0..4 {
        let fmu = instantiate::<ClosedLoopFmu>("many-states");
        for _ in 0..3000 {
            let mut state: Fmi2FmuState = std::ptr::null_mut();
            // SAFETY: a live instance, a fresh handle each time.
            assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, Fmi2Status::Ok);
        }
        drop(fmu);
        if round == 0 {
            first = resident();
        }
    }
    let growth = resident() - first;
    assert!(
        growth < 10.0,
        "resident memory grew by {growth:.1} MB over three rounds of 3000 unfreed states"
    );
}

#[test]
fn regression_10_an_empty_instance_name_is_refused() {
    let table = PlantFmu::build_table().unwrap();
    let guid = CString::new(Fmi2Description::of::<PlantFmu>(&table).unwrap().guid).unwrap();
    let functions = callbacks();
    // SAFETY: valid strings and callbacks; FMI 2.0 requires a non-empty name.
    let c = unsafe {
        fmi2Instantiate(
            c"".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        )
    };
    assert!(c.is_null(), "an instance with an empty name");
    assert!(
        has(&messages_of(""), &["instanceName is empty"]),
        "{:?}",
        messages_of("")
    );
    // The same call with a name succeeds: the name alone was refused.
    drop(instantiate::<PlantFmu>("named"));
}

/// Deserializes `bytes` and sets the state on `fmu`; the status of the
/// deserialization (the state is set and freed when it is accepted).
fn restore(fmu: &Instance, bytes: &[u8]) -> Fmi2Status {
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    // SAFETY: a live instance; `bytes` is readable; the state is ours.
    unsafe {
        let status = fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut state);
        if status == Fmi2Status::Ok {
            assert_eq!(fmi2SetFMUstate(fmu.c, state), Fmi2Status::Ok);
            assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), Fmi2Status::Ok);
        }
        status
    }
}

/// Found by the model-based test of the state machine
/// (`tests/fmi2_state_machine.rs`): a master sets parameters after
/// instantiation, saves and serializes the FMU state, and cannot deserialize
/// it, because the decoder checked the rules between parameters (here: a
/// balloon that lifts more than the vehicle weighs cannot hover), which hold
/// only from initialization on. A state saved before initialization must
/// round-trip with each value checked alone; the rules apply when it is
/// initialized, as for values a master sets.
fn state_saved_before_initialization_round_trips<M: Model>() {
    let id = M::IDENTIFIER;
    // V = 20 m^3 is inside its declared range but lifts more than the
    // default vehicle weighs.
    let source = instantiate::<M>(&format!("{id}-before-init"));
    assert_eq!(source.set(&["V"], &[20.0]), Fmi2Status::Ok);
    let blob = serialized(&source);
    let target = instantiate::<M>(&format!("{id}-before-init-restored"));
    assert_eq!(restore(&target, &blob), Fmi2Status::Ok, "{:?}", target.errors());
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2EnterInitializationMode(target.c) }, Fmi2Status::Error);
    assert!(has(&target.errors(), &["hover"]), "{:?}", target.errors());
    // Pending parameters in a state that steps would skip initialization:
    // a forged blob that claims them is refused.
    let forged = forge(&blob, |p| {
        p.replacen("\"state\":\"Instantiated\"", "\"state\":\"StepMode\"", 1)
    });
    let target = instantiate::<M>(&format!("{id}-before-init-forged"));
    assert_eq!(restore(&target, &forged), Fmi2Status::Error);
    assert!(
        has(&target.errors(), &["pending initialization"]),
        "{:?}",
        target.errors()
    );
    // The same values saved in the error state (a call the table forbids).
    let source = instantiate::<M>(&format!("{id}-error-before-init"));
    assert_eq!(source.set(&["V"], &[20.0]), Fmi2Status::Ok);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2Terminate(source.c) }, Fmi2Status::Error);
    let blob = serialized(&source);
    let target = instantiate::<M>(&format!("{id}-error-before-init-restored"));
    assert_eq!(restore(&target, &blob), Fmi2Status::Ok, "{:?}", target.errors());
    // A consistent set round-trips and initializes with its values.
    let source = instantiate::<M>(&format!("{id}-consistent"));
    assert_eq!(source.set(&["V"], &[6.0]), Fmi2Status::Ok);
    let blob = serialized(&source);
    let target = instantiate::<M>(&format!("{id}-consistent-restored"));
    assert_eq!(restore(&target, &blob), Fmi2Status::Ok, "{:?}", target.errors());
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2EnterInitializationMode(target.c) }, Fmi2Status::Ok);
    assert_eq!(target.get(&["V"]), (Fmi2Status::Ok, vec![6.0]));
}

#[test]
fn regression_a_state_saved_before_initialization_deserializes_and_is_checked_when_initialized() {
    state_saved_before_initialization_round_trips::<PlantFmu>();
    state_saved_before_initialization_round_trips::<ControllerFmu>();
    state_saved_before_initialization_round_trips::<ClosedLoopFmu>();
}

/// Found by the fuzzer (`fuzz/`, `make fuzz`): a serialized co-simulation
/// state whose machine state was replaced by a model-exchange one
/// (`ContinuousTimeMode`), checksum recomputed, was accepted, and restoring
/// it put the instance in a state of the other interface. A saved state is
/// refused unless its machine state is one the instance's interface enters.
#[test]
fn regression_b_a_saved_state_in_a_machine_state_of_the_other_interface_is_refused() {
    let source = instantiate::<PlantFmu>("interface-source");
    source.start();
    let blob = serialized(&source);
    for other in ["EventMode", "ContinuousTimeMode"] {
        let forged = forge(&blob, |p| {
            p.replacen("\"state\":\"StepMode\"", &format!("\"state\":\"{other}\""), 1)
        });
        let target = instantiate::<PlantFmu>(&format!("interface-{other}"));
        assert_eq!(deserialize(&target, &forged), Fmi2Status::Error, "{other}");
        assert!(
            has(&target.errors(), &["machine state", "never enters"]),
            "{other}: {:?}",
            target.errors()
        );
    }
    // The genuine state of the same instance is accepted.
    let target = instantiate::<PlantFmu>("interface-genuine");
    assert_eq!(restore(&target, &blob), Fmi2Status::Ok, "{:?}", target.errors());
}

/// The two functions of the standard's state table that take no instance
/// and may be called in any state (FMI 2.0.4 section 4.2.4) answer the
/// standard's strings: the platform of the standard headers, the version.
#[test]
fn the_functions_without_an_instance_answer_the_standards_strings() {
    // SAFETY: both return pointers to static NUL-terminated strings.
    let (platform, version) = unsafe { (CStr::from_ptr(fmi2GetTypesPlatform()), CStr::from_ptr(fmi2GetVersion())) };
    assert_eq!(platform.to_str(), Ok("default"));
    assert_eq!(version.to_str(), Ok("2.0"));
}

/// Issue 18, defect 5, through the FMI 2.0 entry points: at 223.15 K and
/// 50 kPa (inside the declared ranges) HexaAirship cannot hover under its
/// force bound F_max[3]; ExitInitializationMode warns with the numbers, a
/// DoStep returns fmi2Warning with a message and `thrust_saturated` turns
/// true, where before every call returned fmi2OK while the vehicle fell.
#[test]
fn regression_issue18_5_an_unflyable_ambient_is_reported_by_warnings_and_thrust_saturated() {
    let fmu = instantiate::<ClosedLoopFmu>("unflyable");
    let saturated = fmu.vr("thrust_saturated");
    let read_flag = || {
        let mut value: Fmi2Boolean = 7;
        // SAFETY: a live instance, one value reference and one value.
        let status = unsafe { fmi2GetBoolean(fmu.c, &saturated, 1, &mut value) };
        assert_eq!(status, Fmi2Status::Ok);
        value != 0
    };
    assert_eq!(fmu.set(&["T_amb", "p_amb"], &[223.15, 50_000.0]), Fmi2Status::Ok);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), Fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), Fmi2Status::Warning);
    }
    assert!(
        has(
            &fmu.errors(),
            &["fmi2ExitInitializationMode", "57.1", "F_max[3] = 54.6"]
        ),
        "{:?}",
        fmu.errors()
    );
    assert!(!read_flag());
    let mut warned_at = None;
    for k in 0..6_000 {
        let status = fmu.step(f64::from(k) * 0.01, 0.01);
        if status == Fmi2Status::Warning {
            warned_at = Some(k);
            break;
        }
        assert_eq!(status, Fmi2Status::Ok, "step {k}");
        assert!(!read_flag(), "the flag turns with the Warning, step {k}");
    }
    let warned_at = warned_at.expect("a DoStep returns fmi2Warning within 60 s");
    assert!(read_flag(), "thrust_saturated after the Warning of step {warned_at}");
    assert!(
        has(&fmu.errors(), &["fmi2DoStep", "the altitude cannot be held"]),
        "{:?}",
        fmu.errors()
    );
}
