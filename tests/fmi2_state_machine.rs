//! The FMI 2.0 co-simulation state machine, through the exported C
//! functions of the three models, against the reference model of the
//! standard's table in `fuzz/harness/reference.rs` (written from FMI 2.0.4
//! section 4.2.4, independently of `src/fmi/fmi2/state_table.rs`):
//!
//! - a model-based test: random call sequences, drawn with fixed seeds and
//!   biased the way masters call (set up, initialize, step at the FMU's time,
//!   save and restore states) with a share of wrong calls and wrong
//!   arguments, checked after every call (see `fuzz/harness/driver.rs` for
//!   what is checked). Fixed seeds, so a failure replays exactly; a failing
//!   sequence is shrunk (calls dropped one by one while it still fails)
//!   before it is shown;
//! - an exhaustive test: every (state, function) pair each model can reach,
//!   on a fresh instance brought to the state, called with valid arguments.
//!
//! `rand` with seeds rather than proptest: the generator depends on the
//! state the calls reached (a step at the FMU's own time), which a strategy
//! drawn up front cannot see, and a replay by seed needs no extra dependency.

#[path = "../fuzz/harness/mod.rs"]
mod harness;

use harness::driver::{LogBuffer, callbacks_for};
use harness::models::{ModelInfo, ModelKind, Models, VarType};
use harness::ops::*;
use harness::reference::{self, Function, State};
use harness::{Harness, Stats};
use hexa_airship::fmi::fmi2::entry::*;
use hexa_airship::fmi::fmi2::types::{Fmi2CallbackFunctions, Fmi2Component, Fmi2FmuState, Fmi2Status, Fmi2String};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::collections::{BTreeMap, BTreeSet};
use std::ffi::{CString, c_int};
use std::time::Duration;

const PER_CALL: Duration = Duration::from_secs(2);
const SEQUENCES: u64 = 500;
const LENGTH: usize = 60;

/// The generator of one sequence: how often it makes a wrong call, and
/// whether it disturbed an instance so that long steps make it diverge.
struct Generator {
    rng: StdRng,
    chaos: f64,
    disturbed: [bool; INSTANCES],
    /// A state saved in stepFailed is in FMU-state slot 2 of the instance.
    failed_saved: [bool; INSTANCES],
}

impl Generator {
    fn new(seed: u64) -> Self {
        let mut rng = StdRng::seed_from_u64(seed);
        let chaos = rng.gen_range(0.0..0.15);
        Self {
            rng,
            chaos,
            disturbed: [false; INSTANCES],
            failed_saved: [false; INSTANCES],
        }
    }

    fn value(&mut self) -> Value {
        match self.rng.gen_range(0..6) {
            0 | 1 => Value::Start,
            2 => Value::Near(self.rng.r#gen()),
            3 => Value::Min,
            4 => Value::Max,
            _ => Value::Special(self.rng.r#gen()),
        }
    }

    /// A call that moves the instance along the master's usual path.
    fn progress(&mut self, h: &Harness, s: Slot, state: State) -> Op {
        let rng = &mut self.rng;
        match state {
            State::Instantiated => match rng.gen_range(0..3) {
                0 => Op::SetupExperiment(
                    s,
                    StartStop {
                        start: 0.0,
                        stop: rng.gen_bool(0.3).then(|| rng.gen_range(0.005..0.5)),
                    },
                ),
                _ => Op::EnterInitializationMode(s),
            },
            State::InitializationMode => Op::ExitInitializationMode(s),
            State::StepComplete if self.disturbed[s] => Op::DoStep(s, Current::Exact, StepSize::Table(19)),
            State::StepComplete => match rng.gen_range(0..12) {
                0..=6 => Op::DoStep(s, Current::Exact, StepSize::Table(rng.gen_range(0..8))),
                7 | 8 => Op::Terminate(s),
                // The largest declared torque: the next 1 s steps diverge (stepFailed).
                _ => match h.vr_of(s, "T_dist[1]") {
                    Some(vr) => {
                        self.disturbed[s] = true;
                        Op::SetReal(s, vec![(Vr::Raw(vr), Value::Max)], Array::Given)
                    }
                    None => Op::Terminate(s),
                },
            },
            // Saved there, a failed step is quickly back after an error.
            State::StepFailed if !self.failed_saved[s] => {
                self.failed_saved[s] = true;
                Op::GetFmuState(s, Handle::Slot(2))
            }
            State::Error if self.failed_saved[s] && rng.gen_bool(0.5) => Op::SetFmuState(s, Handle::Slot(2)),
            State::StepFailed if rng.gen_bool(0.3) => Op::Terminate(s),
            State::StepFailed if rng.gen_bool(0.2) => match rng.gen_range(0..3) {
                0 => Op::EnterInitializationMode(s),
                1 => Op::SetupExperiment(s, StartStop { start: 0.0, stop: None }),
                _ => Op::DoStep(s, Current::Exact, StepSize::Table(0)),
            },
            State::Error if rng.gen_bool(0.7) => {
                self.disturbed[s] = false;
                Op::Reset(s)
            }
            _ if rng.gen_bool(0.1) => {
                self.disturbed[s] = false;
                Op::Reset(s)
            }
            _ => self.other(s),
        }
    }

    /// Any function, with valid arguments as a rule.
    fn other(&mut self, s: Slot) -> Op {
        let k: u8 = self.rng.r#gen();
        // FMU-state slots 0 and 1 (2 keeps a failed step).
        let slot = Handle::Slot(self.rng.gen_range(0..2));
        match self.rng.gen_range(0..24) {
            0 | 1 => {
                let n = self.rng.gen_range(0..4);
                Op::GetReal(s, (0..n).map(|_| Vr::OfType(self.rng.r#gen())).collect(), Array::Given)
            }
            2 | 3 => {
                let n = self.rng.gen_range(1..3);
                let pairs = (0..n).map(|_| (Vr::OfType(self.rng.r#gen()), self.value())).collect();
                Op::SetReal(s, pairs, Array::Given)
            }
            4 => Op::GetFmuState(s, slot),
            5 => Op::SetFmuState(s, Handle::Slot(k % 3)),
            6 => Op::SerializeFmuState(s, Handle::Slot(k % 3), 0),
            7 => {
                let mutation = match self.rng.gen_range(0..4) {
                    0 => Mutation::Number(self.rng.r#gen(), self.rng.r#gen()),
                    1 => Mutation::FlipRehash(self.rng.r#gen()),
                    _ => Mutation::None,
                };
                Op::DeSerializeFmuState(s, k, mutation, slot)
            }
            8 => Op::FreeFmuState(s, slot),
            9..=11 => Op::Status(s, self.rng.gen_range(0..5), self.rng.gen_range(0..4), false),
            12 => Op::GetString(s, vec![Vr::OfType(0)], Array::Given),
            13 => Op::SetString(s, vec![(Vr::OfType(0), k % 2)], Array::Given),
            14 => Op::GetBoolean(s, vec![Vr::OfType(0)], Array::Given),
            15 => Op::SetBoolean(s, vec![(Vr::OfType(0), i32::from(k % 2))], Array::Given),
            16 => Op::GetInteger(s, Vec::new(), Array::Given),
            17 => Op::SetInteger(s, Vec::new(), Array::Given),
            18 => Op::SetDebugLogging(s, self.rng.r#gen(), vec![CategoryName::Known(k)], Array::Given),
            19 => Op::CancelStep(s),
            20 => Op::NotProvided(s, k % 3),
            21 => Op::DoStep(s, Current::Exact, StepSize::Table(0)),
            22 => match self.rng.gen_range(0..5) {
                0 => Op::EnterInitializationMode(s),
                1 => Op::ExitInitializationMode(s),
                2 => Op::Terminate(s),
                3 => Op::SetupExperiment(s, StartStop { start: 0.0, stop: None }),
                _ => Op::Reset(s),
            },
            _ => Op::FreeInstance(s),
        }
    }

    /// The next call for the harness's current states.
    fn next(&mut self, h: &Harness) -> Op {
        let s: Slot = if self.rng.gen_bool(0.85) { 0 } else { 1 };
        if self.rng.gen_bool(self.chaos) {
            // Anything at all, from random bytes.
            let bytes: Vec<u8> = (0..24).map(|_| self.rng.r#gen()).collect();
            if let Some(op) = Reader::new(&bytes).op() {
                return op;
            }
        }
        let Some(state) = h.state(s) else {
            self.disturbed[s] = false;
            self.failed_saved[s] = false;
            let model = ModelKind::ALL[self.rng.gen_range(0..3)];
            let mut args = InstantiateArgs {
                model,
                guid: 0,
                name: 0,
                callbacks: 0,
                fmu_type: 1,
                logging_on: self.rng.r#gen(),
            };
            match self.rng.gen_range(0..16) {
                0 => args.guid = self.rng.gen_range(1..4),
                1 => args.name = self.rng.gen_range(1..3),
                2 => args.callbacks = self.rng.gen_range(1..3),
                _ => {}
            }
            return Op::Instantiate(s, args);
        };
        // A disturbed instance heads for stepFailed.
        let push = match state {
            State::StepComplete if self.disturbed[s] => 0.8,
            State::Error | State::Instantiated => 0.6,
            State::StepFailed if !self.failed_saved[s] => 1.0,
            _ => 0.4,
        };
        let op = if self.rng.gen_bool(push) {
            self.progress(h, s, state)
        } else {
            self.other(s)
        };
        if matches!(op, Op::Reset(_) | Op::FreeInstance(_)) {
            self.disturbed[s] = false;
        }
        op
    }
}

/// Draws and runs one sequence; returns its calls and the first finding.
fn draw(models: &Models, seed: u64) -> (Vec<Op>, Result<Stats, String>) {
    let mut generator = Generator::new(seed);
    let mut harness = Harness::new(models, PER_CALL);
    let mut ops = Vec::with_capacity(LENGTH);
    for _ in 0..LENGTH {
        let op = generator.next(&harness);
        let result = harness.apply(&op);
        ops.push(op);
        if let Err(finding) = result {
            return (ops, Err(finding));
        }
    }
    drop(harness);
    // Replayed from scratch, as the shrinker and the corpus do.
    let result = Harness::run(models, PER_CALL, &ops);
    (ops, result)
}

/// Drops calls while the sequence still fails.
fn shrink(models: &Models, mut ops: Vec<Op>) -> (Vec<Op>, String) {
    let mut finding = Harness::run(models, PER_CALL, &ops).err().unwrap_or_default();
    let mut i = 0;
    while i < ops.len() {
        let mut fewer = ops.clone();
        fewer.remove(i);
        match Harness::run(models, PER_CALL, &fewer) {
            Err(f) => {
                ops = fewer;
                finding = f;
            }
            Ok(_) => i += 1,
        }
    }
    (ops, finding)
}

#[test]
fn random_call_sequences_follow_the_fmi_2_0_state_machine() {
    let models = Models::load();
    let mut visited: BTreeMap<(String, String), usize> = BTreeMap::new();
    let mut calls = 0;
    let mut per_state = BTreeMap::new();
    for seed in 0..SEQUENCES {
        let (ops, result) = draw(&models, seed);
        match result {
            Ok(stats) => {
                calls += stats.calls;
                for ((_, state), counts) in &stats.visited {
                    *per_state.entry(state.clone()).or_insert(0usize) += counts.iter().sum::<usize>();
                }
                for (pair, counts) in stats.visited {
                    *visited.entry(pair).or_default() += counts.iter().sum::<usize>();
                }
            }
            Err(_) => {
                let (ops, finding) = shrink(&models, ops);
                panic!(
                    "seed {seed}: {finding}\nshrunk sequence ({} calls): {ops:#?}",
                    ops.len()
                );
            }
        }
    }
    // The sequences reached every state with every function (fmi2FreeInstance
    // apart, which returns no status): 30 x 6 pairs.
    let all: BTreeSet<(String, String)> = Function::all()
        .filter(|f| *f != Function::FreeInstance)
        .flat_map(|f| State::ALL.map(|s| (f.name(), format!("{s:?}"))))
        .collect();
    let missing: Vec<_> = all.iter().filter(|p| !visited.contains_key(p)).collect();
    let rarest = visited.iter().min_by_key(|(_, n)| **n);
    println!("rarest pair: {rarest:?}");
    println!("calls per state: {per_state:?}");
    println!(
        "{SEQUENCES} sequences, {calls} calls, {} of {} (function, state) pairs visited",
        all.len() - missing.len(),
        all.len()
    );
    assert!(missing.is_empty(), "never called: {missing:?}");
}

/// Writes the generator's sequences as fuzzer seeds into `$FUZZ_SEEDS`
/// (`make fuzz-seeds`): structured starting points the fuzzer mutates.
#[test]
#[ignore = "a tool: writes seeds for the fuzzer's corpus"]
fn write_fuzz_seeds() {
    let Ok(dir) = std::env::var("FUZZ_SEEDS") else {
        return;
    };
    let models = Models::load();
    std::fs::create_dir_all(&dir).unwrap();
    for seed in 0..64 {
        let (ops, result) = draw(&models, seed);
        assert!(result.is_ok(), "seed {seed}: {result:?}");
        let encodable: Vec<Op> = ops
            .into_iter()
            .filter(|op| Writer::default().op(op))
            .take(MAX_OPS)
            .collect();
        let bytes = encode(&encodable);
        assert_eq!(format!("{:?}", decode(&bytes)), format!("{encodable:?}"), "seed {seed}");
        std::fs::write(format!("{dir}/seed-{seed:03}"), bytes).unwrap();
    }
}

/// An instance with its logger, the FMU state and blob it made right after
/// instantiation, and the master's clock.
struct Fmu<'m> {
    model: &'m ModelInfo,
    c: Fmi2Component,
    log: Box<LogBuffer>,
    _functions: Box<Fmi2CallbackFunctions>,
    saved: Fmi2FmuState,
    blob: Vec<u8>,
    time_s: f64,
}

impl Drop for Fmu<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: a live instance, freed once; it frees the states it made.
            unsafe { fmi2FreeInstance(self.c) };
        }
    }
}

fn ok(status: Fmi2Status, what: &str) {
    assert_eq!(status, Fmi2Status::Ok, "{what}");
}

impl<'m> Fmu<'m> {
    fn new(model: &'m ModelInfo) -> Self {
        let log: Box<LogBuffer> = Box::default();
        let functions = callbacks_for(&log);
        let name = c"state-table";
        let guid = CString::new(model.guid.clone()).unwrap();
        // SAFETY: valid strings; the callbacks outlive the instance.
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &*functions, 0, 0) };
        assert!(!c.is_null(), "{}", model.identifier);
        let mut fmu = Self {
            model,
            c,
            log,
            _functions: functions,
            saved: std::ptr::null_mut(),
            blob: Vec::new(),
            time_s: 0.0,
        };
        // SAFETY: a live instance and writable out-arguments.
        unsafe {
            ok(fmi2GetFMUstate(c, &mut fmu.saved), "get state");
            let mut size = 0;
            ok(fmi2SerializedFMUstateSize(c, fmu.saved, &mut size), "size");
            fmu.blob = vec![0; size];
            ok(
                fmi2SerializeFMUstate(c, fmu.saved, fmu.blob.as_mut_ptr().cast(), size),
                "serialize",
            );
        }
        fmu
    }

    /// Brings the instance to `state` the way a master does.
    fn drive(&mut self, state: State) {
        let c = self.c;
        // SAFETY: a live instance.
        unsafe {
            if state == State::Instantiated {
                return;
            }
            ok(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "setup");
            ok(fmi2EnterInitializationMode(c), "enter");
            if state == State::InitializationMode {
                return;
            }
            ok(fmi2ExitInitializationMode(c), "exit");
            match state {
                State::Terminated => ok(fmi2Terminate(c), "terminate"),
                State::Error => assert_eq!(fmi2DoStep(c, 0.0, -1.0, 1), Fmi2Status::Error),
                State::StepFailed => {
                    // The largest declared torque spins the vehicle past the
                    // divergence bound within seconds: the step is discarded.
                    let vr = self.model.vars.iter().find(|v| v.name == "T_dist[1]").unwrap().vr;
                    ok(fmi2SetReal(c, &vr, 1, &1e4), "disturbance");
                    let mut status = Fmi2Status::Ok;
                    for _ in 0..30 {
                        status = fmi2DoStep(c, self.time_s, 1.0, 1);
                        if status != Fmi2Status::Ok {
                            break;
                        }
                        self.time_s += 1.0;
                    }
                    assert_eq!(status, Fmi2Status::Discard, "{}", self.model.identifier);
                }
                _ => {}
            }
        }
    }

    /// A variable that may be set in `state` (or any Real if none may).
    fn settable_real(&self, state: State) -> (u32, f64) {
        let reals = self.model.of_type(VarType::Real);
        let var = reals
            .iter()
            .find(|v| v.start.is_some() && reference::settable(v, state) == Some(true))
            .or_else(|| reals.iter().find(|v| v.start.is_some()))
            .unwrap();
        (var.vr, var.start.unwrap())
    }

    /// The value references of `kind` that may be set in `state` (at most one).
    fn settable_of(&self, kind: VarType, state: State) -> Vec<u32> {
        self.model
            .of_type(kind)
            .iter()
            .filter(|v| reference::settable(v, state) == Some(true))
            .map(|v| v.vr)
            .take(1)
            .collect()
    }

    fn first_of(&self, kind: VarType) -> Vec<u32> {
        self.model.of_type(kind).iter().map(|v| v.vr).take(1).collect()
    }

    /// Calls `function` with valid arguments.
    fn call(&mut self, function: Function, state: State) -> Fmi2Status {
        let c = self.c;
        let mut real = [0.0f64; 1];
        let mut int = [0 as c_int; 1];
        let mut string: [Fmi2String; 1] = [std::ptr::null()];
        let empty = c"";
        let category = [c"logStatusError".as_ptr()];
        let order = [1 as c_int];
        // SAFETY: a live instance, arrays as long as the counts passed.
        unsafe {
            match function {
                Function::SetDebugLogging => fmi2SetDebugLogging(c, 1, 1, category.as_ptr()),
                // No status: the answer is in the log (an error would be logged).
                Function::FreeInstance => {
                    fmi2FreeInstance(c);
                    self.c = std::ptr::null_mut();
                    Fmi2Status::Ok
                }
                Function::SetupExperiment => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                Function::EnterInitializationMode => fmi2EnterInitializationMode(c),
                Function::ExitInitializationMode => fmi2ExitInitializationMode(c),
                Function::Terminate => fmi2Terminate(c),
                Function::Reset => fmi2Reset(c),
                Function::GetReal => fmi2GetReal(c, &0, 1, real.as_mut_ptr()),
                Function::GetInteger => fmi2GetInteger(c, std::ptr::null(), 0, int.as_mut_ptr()),
                Function::GetBoolean => {
                    let vrs = self.first_of(VarType::Boolean);
                    fmi2GetBoolean(c, vrs.as_ptr(), vrs.len(), int.as_mut_ptr())
                }
                Function::GetString => {
                    let vrs = self.first_of(VarType::String);
                    fmi2GetString(c, vrs.as_ptr(), vrs.len(), string.as_mut_ptr())
                }
                Function::SetReal => {
                    let (vr, x) = self.settable_real(state);
                    fmi2SetReal(c, &vr, 1, &x)
                }
                Function::SetInteger => fmi2SetInteger(c, std::ptr::null(), 0, int.as_ptr()),
                Function::SetBoolean => {
                    let vrs = self.settable_of(VarType::Boolean, state);
                    fmi2SetBoolean(c, vrs.as_ptr(), vrs.len(), int.as_ptr())
                }
                Function::SetString => {
                    let vrs = self.settable_of(VarType::String, state);
                    let texts = [empty.as_ptr()];
                    fmi2SetString(c, vrs.as_ptr(), vrs.len(), texts.as_ptr())
                }
                Function::GetFMUstate => {
                    let mut state = std::ptr::null_mut();
                    fmi2GetFMUstate(c, &mut state)
                }
                Function::SetFMUstate => fmi2SetFMUstate(c, self.saved),
                Function::FreeFMUstate => fmi2FreeFMUstate(c, &mut self.saved),
                Function::SerializedFMUstateSize => {
                    let mut size = 0;
                    fmi2SerializedFMUstateSize(c, self.saved, &mut size)
                }
                Function::SerializeFMUstate => {
                    let mut bytes = vec![0u8; self.blob.len()];
                    fmi2SerializeFMUstate(c, self.saved, bytes.as_mut_ptr().cast(), bytes.len())
                }
                Function::DeSerializeFMUstate => {
                    let mut state = std::ptr::null_mut();
                    fmi2DeSerializeFMUstate(c, self.blob.as_ptr().cast(), self.blob.len(), &mut state)
                }
                Function::GetDirectionalDerivative => {
                    let (known, mut unknown) = ([1.0], [0.0]);
                    fmi2GetDirectionalDerivative(c, &0, 1, &0, 1, known.as_ptr(), unknown.as_mut_ptr())
                }
                Function::SetRealInputDerivatives => fmi2SetRealInputDerivatives(c, &0, 1, order.as_ptr(), &1.0),
                Function::GetRealOutputDerivatives => {
                    fmi2GetRealOutputDerivatives(c, &0, 1, order.as_ptr(), real.as_mut_ptr())
                }
                Function::DoStep => fmi2DoStep(c, self.time_s, 1e-3, 1),
                Function::CancelStep => fmi2CancelStep(c),
                // fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2Terminated, fmi2PendingStatus.
                Function::GetStatus => fmi2GetStatus(c, 0, int.as_mut_ptr().cast()),
                Function::GetRealStatus => fmi2GetRealStatus(c, 2, real.as_mut_ptr()),
                Function::GetIntegerStatus => fmi2GetIntegerStatus(c, 0, int.as_mut_ptr()),
                Function::GetBooleanStatus => fmi2GetBooleanStatus(c, 3, int.as_mut_ptr()),
                Function::GetStringStatus => fmi2GetStringStatus(c, 1, string.as_mut_ptr()),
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

fn states_of(kind: ModelKind) -> Vec<State> {
    // The controller's step never diverges (it holds its last good command):
    // it cannot reach stepFailed.
    State::ALL
        .into_iter()
        .filter(|s| !(kind == ModelKind::Controller && *s == State::StepFailed))
        .collect()
}

/// Every (state, function) pair of the FMI 2.0 co-simulation state table
/// that an instance can reach: for each model, each state an instance of it
/// can be in and each function, a fresh instance is brought to the state the
/// way a master does and the function is called with valid arguments. Its
/// answer is "not allowed" (`fmi2Error`, "illegal call sequence"), "allowed
/// but not provided" (`fmi2Error`, "not provided") or "allowed" (anything but
/// `fmi2Error`, no error logged); it must be what the reference's table and
/// the model description's capability flags say.
#[test]
fn every_state_and_function_pair_answers_as_the_fmi_2_0_table_says() {
    let models = Models::load();
    let mut pairs = 0;
    let mut disagreements = Vec::new();
    let mut answers = [0usize; 3];
    for kind in ModelKind::ALL {
        let model = models.of(kind);
        for state in states_of(kind) {
            for function in Function::all() {
                let mut fmu = Fmu::new(model);
                fmu.drive(state);
                fmu.log.borrow_mut().clear();
                let status = fmu.call(function, state);
                let log = fmu.log.borrow().clone();
                let said = |words: &str| log.iter().any(|l| l.status == 3 && l.message.contains(words));
                let answer = match status {
                    Fmi2Status::Error if said("illegal call sequence") => Answer::NotAllowed,
                    Fmi2Status::Error if said("not provided") => Answer::NotProvided,
                    Fmi2Status::Error => Answer::Refused,
                    // An error logged behind another status (fmi2FreeInstance
                    // has no status: its log is the answer).
                    _ if log.iter().any(|l| l.status >= 3) => Answer::Refused,
                    _ => Answer::Allowed,
                };
                let expected = if !reference::allowed(function, state) {
                    Answer::NotAllowed
                } else if !reference::provided(function) {
                    Answer::NotProvided
                } else {
                    Answer::Allowed
                };
                pairs += 1;
                if answer == expected {
                    answers[expected as usize] += 1;
                } else {
                    let messages: Vec<String> = log.iter().map(|l| l.message.clone()).collect();
                    disagreements.push(format!(
                        "{} {state:?} {}: {answer:?} ({status:?}), the table says {expected:?}; {messages:?}",
                        model.identifier,
                        function.name()
                    ));
                }
            }
        }
    }
    println!(
        "state table: {} of {pairs} (state, function) pairs agree ({} not allowed, {} not provided, {} allowed)",
        pairs - disagreements.len(),
        answers[0],
        answers[1],
        answers[2]
    );
    assert!(disagreements.is_empty(), "{}", disagreements.join("\n"));
    // The standard's 31 functions that take an instance, in the 6 states of a
    // synchronous FMU for the plant and the closed loop, 5 for the controller
    // (it never enters stepFailed): 31 x 17 of the table's 31 x 6 x 3 = 558.
    assert_eq!(pairs, 31 * 17);
    assert_eq!(pairs, 527);
}
