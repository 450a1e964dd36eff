//! Runs a sequence of calls through the exported C entry points and checks,
//! after every call, what the reference model says: the status (a call the
//! table forbids is `fmi2Error` with "illegal call sequence", an allowed call
//! with valid arguments is not `fmi2Error`), the new state, and invariants
//! that hold whatever the arguments: no call takes longer than the limit, an
//! error is always logged, no caught panic, no NaN or infinity read after
//! `fmi2OK`, values read back as set, `fmi2LastSuccessfulTime` equal to the
//! clock the master keeps, outputs untouched after an error.

use super::blob;
use super::models::{ModelInfo, ModelKind, Models, VarType};
use super::ops::*;
use super::reference::{self, Expect, Function, State};
use hexa_airship::fmi::fmi2::entry as fmi;
use hexa_airship::fmi::fmi2::types::{
    Fmi2Boolean, Fmi2CallbackFunctions, Fmi2CallbackLogger, Fmi2Component, Fmi2ComponentEnvironment, Fmi2FmuState,
    Fmi2Status, Fmi2String,
};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::time::{Duration, Instant};

/// The log categories the model descriptions declare.
pub const CATEGORY_NAMES: [&str; 6] = [
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logCalls",
    "logAll",
];

/// One message the FMU logged.
#[derive(Debug, Clone)]
pub struct Logged {
    /// The status passed with it (0 OK .. 4 Fatal).
    pub status: c_int,
    /// Its category.
    pub category: String,
    /// The message, `%%` read as `%`.
    pub message: String,
}

/// Where an instance's logger writes: owned by the harness, passed to the FMU
/// as the component environment.
pub type LogBuffer = RefCell<Vec<Logged>>;

/// Callbacks whose logger appends to `log` (which must outlive the instance).
pub fn callbacks_for(log: &LogBuffer) -> Box<Fmi2CallbackFunctions> {
    Box::new(Fmi2CallbackFunctions {
        logger: Some(capturing_logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const LogBuffer as *mut c_void,
    })
}

/// The text of a C string (empty for null).
pub fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid for the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger. FMI declares it variadic (the message is a printf format);
/// these FMUs pass a format with `%` escaped and no arguments, and on the
/// x86-64 System V ABI a variadic call of a function with only fixed
/// parameters reads them where a fixed call puts them (FMPy's ctypes logger
/// relies on the same).
unsafe extern "C" fn capture(
    environment: Fmi2ComponentEnvironment,
    _instance_name: Fmi2String,
    status: c_int,
    category: Fmi2String,
    message: Fmi2String,
) {
    if environment.is_null() {
        return;
    }
    // SAFETY: the environment is the harness's LogBuffer, alive while the instance is.
    let buffer = unsafe { &*(environment as *const LogBuffer) };
    buffer.borrow_mut().push(Logged {
        status,
        category: text(category),
        message: text(message).replace("%%", "%"),
    });
}

fn capturing_logger() -> Fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, c_int, Fmi2String, Fmi2String);
    // SAFETY: see `capture`: same fixed parameters, no variadic ones read.
    #[allow(unsafe_code)]
    unsafe {
        std::mem::transmute::<Fixed, Fmi2CallbackLogger>(capture)
    }
}

/// What the master knows of an instance: the reference state, the clock and
/// the values it set.
#[derive(Debug, Clone)]
struct Core {
    state: State,
    /// The FMU's time, s (after a discarded step: the step's start).
    time_s: f64,
    /// After a discarded step the last successful time may lie up to this far ahead.
    time_slack_s: f64,
    start_s: f64,
    stop_s: Option<f64>,
    /// Values were set (or a state restored) outside the benign set: calls
    /// that evaluate the model may fail with any status.
    tainted: bool,
    reals: BTreeMap<u32, f64>,
    booleans: BTreeMap<u32, bool>,
    strings: BTreeMap<u32, String>,
}

impl Core {
    fn fresh() -> Self {
        Self {
            state: State::Instantiated,
            time_s: 0.0,
            time_slack_s: 0.0,
            start_s: 0.0,
            stop_s: None,
            tainted: false,
            reals: BTreeMap::new(),
            booleans: BTreeMap::new(),
            strings: BTreeMap::new(),
        }
    }

    /// The core a deserialized, altered state brings: read from its payload.
    fn from_payload(json: &serde_json::Value) -> Result<Self, String> {
        let state = match json.get("state").and_then(|s| s.as_str()) {
            Some("Instantiated") => State::Instantiated,
            Some("InitializationMode") => State::InitializationMode,
            Some("StepMode") => State::StepComplete,
            Some("StepFailed") => State::StepFailed,
            Some("Terminated") => State::Terminated,
            Some("Error") => State::Error,
            other => {
                return Err(format!(
                    "a restored FMU state puts the instance in machine state {other:?}, not one of co-simulation"
                ));
            }
        };
        let number = |key: &str| json.get(key).and_then(|v| v.as_f64());
        Ok(Self {
            state,
            time_s: number("time_s").unwrap_or(f64::NAN),
            time_slack_s: 0.0,
            start_s: number("start_time_s").unwrap_or(f64::NAN),
            stop_s: number("stop_time_s"),
            tainted: true,
            reals: BTreeMap::new(),
            booleans: BTreeMap::new(),
            strings: BTreeMap::new(),
        })
    }
}

/// A live instance and what the master keeps for it.
struct Live {
    model: ModelKind,
    c: Fmi2Component,
    /// Boxed: its address is the component environment.
    log: Box<LogBuffer>,
    /// Kept for the life of the instance, as the calling contract asks.
    _functions: Box<Fmi2CallbackFunctions>,
    /// False if the instance was made without a logger (nothing to check).
    logs: bool,
    core: Core,
    states: [Option<(Fmi2FmuState, Core)>; STATE_SLOTS],
}

/// A serialized state kept for later deserialization, with the core it restores.
struct Blob {
    model: ModelKind,
    bytes: Vec<u8>,
    core: Core,
}

/// A violation found by the harness.
pub type Finding = String;

/// Counts of a run.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    /// FMI calls made.
    pub calls: usize,
    /// (function, state) pairs an instance was called in, with the status.
    pub visited: BTreeMap<(String, String), [usize; 5]>,
}

/// The harness: two instance slots, the blobs, the reference of each.
pub struct Harness<'m> {
    models: &'m Models,
    per_call: Duration,
    slots: [Option<Live>; INSTANCES],
    blobs: Vec<Blob>,
    /// Simulated time left for the run's steps, s: a step longer than this
    /// (that the FMU would integrate) is skipped, so that fuzzer inputs stay
    /// fast; the API's edge cases, not long flights, are what it is after.
    budget_s: f64,
    /// Counts.
    pub stats: Stats,
}

/// What a pointer to an FMU state handle is when the master passes garbage.
const GARBAGE_HANDLE: usize = 0x10;

impl Drop for Harness<'_> {
    fn drop(&mut self) {
        for slot in self.slots.iter_mut() {
            if let Some(live) = slot.take() {
                // SAFETY: a live instance of ours, freed once.
                unsafe { fmi::fmi2FreeInstance(live.c) };
            }
        }
    }
}

/// A status as a number (0 OK .. 5 Pending).
fn code(status: Fmi2Status) -> i32 {
    status as i32
}

/// Arrays made too long are built for Reals only (where there are enough
/// variables to fill them); for the other types they are passed as given.
fn only_short(array: Array) -> Array {
    if array == Array::TooLong { Array::Given } else { array }
}

impl<'m> Harness<'m> {
    /// A harness with no instance; every call must end within `per_call`.
    pub fn new(models: &'m Models, per_call: Duration) -> Self {
        Self {
            models,
            per_call,
            slots: [None, None],
            blobs: Vec::new(),
            budget_s: f64::INFINITY,
            stats: Stats::default(),
        }
    }

    /// Runs `ops`, then frees every instance; the first violation found.
    pub fn run(models: &'m Models, per_call: Duration, ops: &[Op]) -> Result<Stats, Finding> {
        Self::run_budgeted(models, per_call, f64::INFINITY, ops)
    }

    /// [`Harness::run`] with at most `budget_s` of simulated time stepped.
    pub fn run_budgeted(models: &'m Models, per_call: Duration, budget_s: f64, ops: &[Op]) -> Result<Stats, Finding> {
        let mut harness = Harness::new(models, per_call);
        harness.budget_s = budget_s;
        for (i, op) in ops.iter().enumerate() {
            harness.apply(op).map_err(|e| format!("call {i} ({op:?}): {e}"))?;
        }
        for s in 0..INSTANCES {
            harness.free_instance(s)?;
        }
        Ok(std::mem::take(&mut harness.stats))
    }

    /// The state of the instance in slot `s`, if one is live.
    pub fn state(&self, s: Slot) -> Option<State> {
        self.slots[s].as_ref().map(|l| l.core.state)
    }

    /// The FMU time the master believes instance `s` is at.
    pub fn time_s(&self, s: Slot) -> Option<f64> {
        self.slots[s].as_ref().map(|l| l.core.time_s)
    }

    /// The value reference of `name` in the model of instance `s`.
    pub fn vr_of(&self, s: Slot, name: &str) -> Option<u32> {
        self.model(s)?.vars.iter().find(|v| v.name == name).map(|v| v.vr)
    }

    fn timed<T>(&mut self, name: &str, call: impl FnOnce() -> T) -> Result<T, Finding> {
        let started = Instant::now();
        let result = call();
        let elapsed = started.elapsed();
        self.stats.calls += 1;
        if elapsed > self.per_call {
            return Err(format!("{name} took {elapsed:?}, more than {:?}", self.per_call));
        }
        Ok(result)
    }

    /// Calls `body` on instance `s` for `function` and checks the status
    /// against the reference: `expect` is what the arguments call for when
    /// the table allows the call. Returns the status.
    fn call(
        &mut self,
        s: Slot,
        function: Function,
        expect: Expect,
        body: impl FnOnce(Fmi2Component) -> Fmi2Status,
    ) -> Result<i32, Finding> {
        let Some(live) = self.slots[s].as_ref() else {
            // No instance: the call gets a null component.
            let status = code(self.timed(&function.name(), || body(std::ptr::null_mut()))?);
            return if status == 3 {
                Ok(status)
            } else {
                Err(format!("{} on a null instance returned {status}", function.name()))
            };
        };
        let c = live.c;
        let state = live.core.state;
        let expect = if !reference::allowed(function, state) {
            Expect::NotAllowed
        } else if !reference::provided(function) {
            Expect::NotProvided
        } else {
            expect
        };
        live.log.borrow_mut().clear();
        let status = code(self.timed(&function.name(), || body(c))?);
        let Some(live) = self.slots[s].as_mut() else {
            return Ok(status);
        };
        let counts = self
            .stats
            .visited
            .entry((function.name(), format!("{state:?}")))
            .or_default();
        counts[status.clamp(0, 4) as usize] += 1;
        let log = live.log.borrow().clone();
        let context = || {
            format!(
                "{} in {state:?} ({}) returned {status}, expected {expect:?}; log: {:?}",
                function.name(),
                live.model as usize,
                log.iter().map(|l| l.message.as_str()).collect::<Vec<_>>()
            )
        };
        if let Some(panic) = log.iter().find(|l| l.message.contains("panic was caught")) {
            return Err(format!("a panic inside the FMU: {} ({})", panic.message, context()));
        }
        if status >= 4 {
            return Err(format!("fmi2Fatal or fmi2Pending: {}", context()));
        }
        let has = |words: &str| log.iter().any(|l| l.status == 3 && l.message.contains(words));
        let ok = match expect {
            Expect::NotAllowed => status == 3 && (!live.logs || has("illegal call sequence")),
            Expect::NotProvided => status == 3 && (!live.logs || has("not provided")),
            Expect::Invalid => status == 3,
            Expect::Valid => status != 3 && (status != 2 || reference::may_discard(function)),
            Expect::Unknown => status != 2 || reference::may_discard(function),
        };
        if !ok {
            return Err(context());
        }
        if status == 3 && live.logs && !log.iter().any(|l| l.status == 3) {
            return Err(format!("an error without a logged message: {}", context()));
        }
        if expect == Expect::NotAllowed {
            live.core.state = State::Error;
        }
        Ok(status)
    }

    /// Moves instance `s` to the state after `function` returned `status`.
    fn advance(&mut self, s: Slot, function: Function, status: i32, restored: Option<State>) {
        if let Some(live) = self.slots[s].as_mut()
            && reference::allowed(function, live.core.state)
        {
            live.core.state = reference::next_state(function, live.core.state, status, restored);
        }
    }

    fn model(&self, s: Slot) -> Option<&'m ModelInfo> {
        let models = self.models;
        self.slots[s].as_ref().map(|l| models.of(l.model))
    }

    fn core(&self, s: Slot) -> Option<&Core> {
        self.slots[s].as_ref().map(|l| &l.core)
    }

    /// Resolves a symbolic value reference for variables of `kind` (`None`: Integer).
    fn resolve(&self, s: Slot, vr: Vr, kind: Option<VarType>) -> u32 {
        let Some(model) = self.model(s) else {
            return match vr {
                Vr::Raw(x) => x,
                Vr::OfType(k) | Vr::Any(k) => u32::from(k),
                Vr::PastEnd => 0,
            };
        };
        let count = model.vars.len() as u32;
        match vr {
            Vr::OfType(k) => {
                let of_type = kind.map(|t| model.of_type(t)).unwrap_or_default();
                if of_type.is_empty() {
                    count
                } else {
                    of_type[k as usize % of_type.len()].vr
                }
            }
            Vr::Any(k) => u32::from(k) % count,
            Vr::PastEnd => count,
            Vr::Raw(x) => x,
        }
    }

    fn resolve_value(&self, s: Slot, vr: u32, value: Value) -> f64 {
        let var = self.model(s).and_then(|m| m.var(vr));
        let start = var.and_then(|v| v.start).unwrap_or(0.0);
        match value {
            Value::Start => start,
            Value::Min => var.and_then(|v| v.min).unwrap_or(-1.0),
            Value::Max => var.and_then(|v| v.max).unwrap_or(1.0),
            Value::Near(k) => start * (1.0 + f64::from(k) / 256.0),
            Value::Special(k) => SPECIALS[k as usize % SPECIALS.len()],
            Value::Bits(b) => f64::from_bits(b),
        }
    }

    /// The length passed for an array argument of `given` elements.
    fn length(&self, s: Slot, given: usize, array: Array) -> usize {
        let count = self.model(s).map(|m| m.vars.len()).unwrap_or(100);
        match array {
            Array::Given => given,
            Array::Null => given.max(1),
            Array::TooLong => count + 1,
            Array::Huge => 1 << 31,
        }
    }

    /// Whether the argument arrays decide the call alone.
    fn array_expect(array: Array, n: usize) -> Expect {
        match array {
            Array::Given => Expect::Valid,
            Array::Null if n > 0 => Expect::Invalid,
            Array::Null => Expect::Valid,
            Array::TooLong | Array::Huge => Expect::Invalid,
        }
    }

    /// Applies one operation.
    pub fn apply(&mut self, op: &Op) -> Result<(), Finding> {
        match op {
            Op::Instantiate(s, args) => self.instantiate(*s, args),
            Op::FreeInstance(s) => self.free_instance(*s),
            Op::SetupExperiment(s, times) => self.setup_experiment(*s, *times),
            Op::EnterInitializationMode(s) => self.simple(*s, Function::EnterInitializationMode),
            Op::ExitInitializationMode(s) => self.simple(*s, Function::ExitInitializationMode),
            Op::Terminate(s) => self.simple(*s, Function::Terminate),
            Op::Reset(s) => self.simple(*s, Function::Reset),
            Op::GetReal(s, vrs, array) => self.get_real(*s, vrs, *array),
            Op::SetReal(s, pairs, array) => self.set_real(*s, pairs, *array),
            Op::GetInteger(s, vrs, array) => self.get_integer(*s, vrs, *array),
            Op::SetInteger(s, pairs, array) => self.set_integer(*s, pairs, *array),
            Op::GetBoolean(s, vrs, array) => self.get_boolean(*s, vrs, *array),
            Op::SetBoolean(s, pairs, array) => self.set_boolean(*s, pairs, *array),
            Op::GetString(s, vrs, array) => self.get_string(*s, vrs, *array),
            Op::SetString(s, pairs, array) => self.set_string(*s, pairs, *array),
            Op::DoStep(s, current, step) => self.do_step(*s, *current, *step),
            Op::GetFmuState(s, handle) => self.get_fmu_state(*s, *handle),
            Op::SetFmuState(s, handle) => self.set_fmu_state(*s, *handle),
            Op::FreeFmuState(s, handle) => self.free_fmu_state(*s, *handle),
            Op::SerializeFmuState(s, handle, offset) => self.serialize(*s, *handle, *offset),
            Op::DeSerializeFmuState(s, k, mutation, handle) => self.deserialize(*s, *k, *mutation, *handle),
            Op::SetDebugLogging(s, on, names, array) => self.set_debug_logging(*s, *on, names, *array),
            Op::Status(s, which, kind, null) => self.status(*s, *which, *kind, *null),
            Op::CancelStep(s) => {
                // SAFETY: null or a live instance.
                self.call(*s, Function::CancelStep, Expect::Unknown, |c| unsafe {
                    fmi::fmi2CancelStep(c)
                })
                .map(|_| ())
            }
            Op::NotProvided(s, which) => self.not_provided(*s, *which),
        }
    }

    fn instantiate(&mut self, s: Slot, args: &InstantiateArgs) -> Result<(), Finding> {
        self.free_instance(s)?;
        let log: Box<LogBuffer> = Box::default();
        let functions = Box::new(Fmi2CallbackFunctions {
            logger: (args.callbacks == 0).then(capturing_logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const LogBuffer as *mut c_void,
        });
        let guid = match args.guid {
            0 => Some(self.models.of(args.model).guid.clone()),
            1 => Some("{00000000-0000-0000-0000-000000000001}".to_owned()),
            2 => Some(String::new()),
            _ => None,
        };
        let name = match args.name {
            0 => Some("fuzzed instance %s %d".to_owned()),
            1 => Some(String::new()),
            _ => None,
        };
        let guid_c = guid.map(|g| CString::new(g).unwrap_or_default());
        let name_c = name.map(|n| CString::new(n).unwrap_or_default());
        let resources = c"file:///nonexistent/resources";
        let functions_ptr: *const Fmi2CallbackFunctions = if args.callbacks == 2 {
            std::ptr::null()
        } else {
            &*functions
        };
        let c = self.timed("fmi2Instantiate", || {
            // SAFETY: strings are NUL-terminated or null; the callbacks outlive the instance.
            unsafe {
                fmi::fmi2Instantiate(
                    name_c.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
                    args.fmu_type,
                    guid_c.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
                    resources.as_ptr(),
                    functions_ptr,
                    0,
                    Fmi2Boolean::from(args.logging_on),
                )
            }
        })?;
        let good = args.guid == 0 && args.name == 0 && args.callbacks != 2;
        let logged_error = log.borrow().iter().any(|l| l.status == 3);
        match (c.is_null(), good, args.fmu_type) {
            (false, true, 1) => {
                self.slots[s] = Some(Live {
                    model: args.model,
                    c,
                    log,
                    _functions: functions,
                    logs: args.callbacks == 0,
                    core: Core::fresh(),
                    states: [None, None, None],
                });
                Ok(())
            }
            // Model exchange: not this harness's state machine.
            (false, true, 0) => {
                // SAFETY: just made.
                self.timed("fmi2FreeInstance", || unsafe { fmi::fmi2FreeInstance(c) })
            }
            (false, _, _) => {
                // SAFETY: just made.
                unsafe { fmi::fmi2FreeInstance(c) };
                Err(format!("fmi2Instantiate accepted bad arguments {args:?}"))
            }
            (true, true, 1) => Err(format!("fmi2Instantiate refused {args:?}: {:?}", log.borrow())),
            (true, _, _) if args.callbacks == 0 && !logged_error => {
                Err(format!("fmi2Instantiate refused {args:?} without a logged error"))
            }
            (true, _, _) => Ok(()),
        }
    }

    fn free_instance(&mut self, s: Slot) -> Result<(), Finding> {
        let c = self.slots[s].as_ref().map_or(std::ptr::null_mut(), |l| l.c);
        // SAFETY: null or a live instance, freed once (its FMU states with it).
        self.timed("fmi2FreeInstance", || unsafe { fmi::fmi2FreeInstance(c) })?;
        self.slots[s] = None;
        Ok(())
    }

    fn setup_experiment(&mut self, s: Slot, times: StartStop) -> Result<(), Finding> {
        let StartStop { start, stop } = times;
        let expect = match stop {
            _ if !start.is_finite() => Expect::Invalid,
            None => Expect::Valid,
            Some(t) if !t.is_finite() || t < start => Expect::Invalid,
            Some(t) if t == start => Expect::Unknown,
            Some(_) => Expect::Valid,
        };
        let status = self.call(s, Function::SetupExperiment, expect, |c| {
            // SAFETY: null or a live instance.
            unsafe {
                fmi::fmi2SetupExperiment(c, 0, 0.0, start, Fmi2Boolean::from(stop.is_some()), stop.unwrap_or(0.0))
            }
        })?;
        if status < 3
            && let Some(live) = self.slots[s].as_mut()
        {
            live.core.start_s = start;
            live.core.time_s = start;
            live.core.stop_s = stop;
        }
        self.advance(s, Function::SetupExperiment, status, None);
        Ok(())
    }

    fn simple(&mut self, s: Slot, function: Function) -> Result<(), Finding> {
        let tainted = self.core(s).is_some_and(|c| c.tainted);
        let expect = match function {
            Function::EnterInitializationMode | Function::ExitInitializationMode if tainted => Expect::Unknown,
            _ => Expect::Valid,
        };
        let status = self.call(s, function, expect, |c| {
            // SAFETY: null or a live instance.
            unsafe {
                match function {
                    Function::EnterInitializationMode => fmi::fmi2EnterInitializationMode(c),
                    Function::ExitInitializationMode => fmi::fmi2ExitInitializationMode(c),
                    Function::Terminate => fmi::fmi2Terminate(c),
                    _ => fmi::fmi2Reset(c),
                }
            }
        })?;
        let allowed = self.state(s).is_some_and(|state| reference::allowed(function, state));
        if status < 3
            && allowed
            && let Some(live) = self.slots[s].as_mut()
        {
            match function {
                Function::Reset => live.core = Core::fresh(),
                Function::EnterInitializationMode => live.core.time_s = live.core.start_s,
                _ => {}
            }
        }
        if function != Function::Reset || status == 3 {
            self.advance(s, function, status, None);
        }
        Ok(())
    }

    /// Expectation for reading values: evaluating the model of a tainted
    /// instance may fail.
    fn read_expect(&self, s: Slot, vrs: &[u32], kind: VarType) -> Expect {
        let Some(model) = self.model(s) else {
            return Expect::Invalid;
        };
        if vrs.iter().any(|&vr| model.var(vr).is_none_or(|v| v.kind != kind)) {
            return Expect::Invalid;
        }
        let core = self.core(s).map(|c| (c.tainted, c.state));
        match core {
            Some((true, State::InitializationMode | State::StepComplete)) if kind == VarType::Real => Expect::Unknown,
            _ => Expect::Valid,
        }
    }

    fn get_real(&mut self, s: Slot, vrs: &[Vr], array: Array) -> Result<(), Finding> {
        let mut refs: Vec<u32> = vrs.iter().map(|&v| self.resolve(s, v, Some(VarType::Real))).collect();
        let n = self.length(s, refs.len(), array);
        if array == Array::TooLong {
            let first = self.resolve(s, Vr::OfType(0), Some(VarType::Real));
            refs.resize(n, first);
        }
        let expect = Self::array_expect(array, n).and(self.read_expect(s, &refs, VarType::Real));
        let mut out = vec![f64::NAN; refs.len().max(1)];
        let (vr_ptr, out_ptr) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null_mut()),
            _ => (refs.as_ptr(), out.as_mut_ptr()),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::GetReal, expect, |c| unsafe {
            fmi::fmi2GetReal(c, vr_ptr, n, out_ptr)
        })?;
        self.advance(s, Function::GetReal, status, None);
        if status <= 1
            && array == Array::Given
            && let Some(core) = self.core(s)
        {
            for (&vr, &x) in refs.iter().zip(&out) {
                if !x.is_finite() {
                    return Err(format!(
                        "fmi2GetReal returned {x} for value reference {vr} with status {status}"
                    ));
                }
                if let Some(&set) = core.reals.get(&vr)
                    && set != x
                {
                    return Err(format!("value reference {vr} was set to {set} but reads {x}"));
                }
            }
        }
        Ok(())
    }

    fn set_real(&mut self, s: Slot, pairs: &[(Vr, Value)], array: Array) -> Result<(), Finding> {
        let mut refs: Vec<u32> = pairs
            .iter()
            .map(|&(v, _)| self.resolve(s, v, Some(VarType::Real)))
            .collect();
        let mut values: Vec<f64> = refs
            .iter()
            .zip(pairs)
            .map(|(&vr, &(_, x))| self.resolve_value(s, vr, x))
            .collect();
        let n = self.length(s, refs.len(), array);
        if array == Array::TooLong {
            refs.resize(n, refs.first().copied().unwrap_or(0));
            values.resize(n, values.first().copied().unwrap_or(0.0));
        }
        let mut tainting = false;
        let expect = match (self.model(s), self.state(s)) {
            (Some(model), Some(state)) => Self::array_expect(array, n).and(reference::expect_set_real(
                model,
                state,
                &refs,
                &values,
                &mut tainting,
            )),
            _ => Expect::Invalid,
        };
        let (vr_ptr, value_ptr) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null()),
            _ => (refs.as_ptr(), values.as_ptr()),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::SetReal, expect, |c| unsafe {
            fmi::fmi2SetReal(c, vr_ptr, n, value_ptr)
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::SetReal, st));
        if status < 3
            && allowed
            && let Some(live) = self.slots[s].as_mut()
        {
            live.core.tainted |= tainting;
            for (&vr, &x) in refs.iter().zip(&values) {
                live.core.reals.insert(vr, x);
            }
        }
        self.advance(s, Function::SetReal, status, None);
        Ok(())
    }

    fn get_integer(&mut self, s: Slot, vrs: &[Vr], array: Array) -> Result<(), Finding> {
        let refs: Vec<u32> = vrs.iter().map(|&v| self.resolve(s, v, None)).collect();
        let n = match array {
            Array::Huge => 1 << 31,
            Array::Null => refs.len().max(1),
            Array::Given | Array::TooLong => refs.len(),
        };
        // No Integer variables: any value reference is bad, an empty call is fine.
        let expect = if n == 0 { Expect::Valid } else { Expect::Invalid };
        let mut out = vec![0 as c_int; refs.len().max(1)];
        let (vr_ptr, out_ptr) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null_mut()),
            _ => (refs.as_ptr(), out.as_mut_ptr()),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::GetInteger, expect, |c| unsafe {
            fmi::fmi2GetInteger(c, vr_ptr, n, out_ptr)
        })?;
        self.advance(s, Function::GetInteger, status, None);
        Ok(())
    }

    fn set_integer(&mut self, s: Slot, pairs: &[(Vr, i32)], array: Array) -> Result<(), Finding> {
        let refs: Vec<u32> = pairs.iter().map(|&(v, _)| self.resolve(s, v, None)).collect();
        let values: Vec<c_int> = pairs.iter().map(|&(_, x)| x).collect();
        let n = match array {
            Array::Huge => 1 << 31,
            _ => refs.len(),
        };
        let expect = if n == 0 && array != Array::Null {
            Expect::Valid
        } else {
            Expect::Invalid
        };
        let (vr_ptr, value_ptr, n) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null(), n.max(1)),
            _ => (refs.as_ptr(), values.as_ptr(), n),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::SetInteger, expect, |c| unsafe {
            fmi::fmi2SetInteger(c, vr_ptr, n, value_ptr)
        })?;
        self.advance(s, Function::SetInteger, status, None);
        Ok(())
    }

    fn get_boolean(&mut self, s: Slot, vrs: &[Vr], array: Array) -> Result<(), Finding> {
        let array = only_short(array);
        let refs: Vec<u32> = vrs
            .iter()
            .map(|&v| self.resolve(s, v, Some(VarType::Boolean)))
            .collect();
        let n = match array {
            Array::Huge => 1 << 31,
            Array::Null => refs.len().max(1),
            _ => refs.len(),
        };
        let expect = Self::array_expect(array, n).and(self.read_expect(s, &refs, VarType::Boolean));
        const UNTOUCHED: Fmi2Boolean = 7;
        let mut out = vec![UNTOUCHED; refs.len().max(1)];
        let (vr_ptr, out_ptr) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null_mut()),
            _ => (refs.as_ptr(), out.as_mut_ptr()),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::GetBoolean, expect, |c| unsafe {
            fmi::fmi2GetBoolean(c, vr_ptr, n, out_ptr)
        })?;
        self.advance(s, Function::GetBoolean, status, None);
        if status == 3 && out.iter().any(|&b| b != UNTOUCHED) {
            return Err(format!("fmi2GetBoolean wrote outputs {out:?} although it failed"));
        }
        if status <= 1
            && array == Array::Given
            && let Some(core) = self.core(s)
        {
            for (&vr, &b) in refs.iter().zip(&out) {
                if b != 0 && b != 1 {
                    return Err(format!("fmi2GetBoolean returned {b} for value reference {vr}"));
                }
                if let Some(&set) = core.booleans.get(&vr)
                    && set != (b == 1)
                {
                    return Err(format!("value reference {vr} was set to {set} but reads {b}"));
                }
            }
        }
        Ok(())
    }

    fn set_boolean(&mut self, s: Slot, pairs: &[(Vr, i32)], array: Array) -> Result<(), Finding> {
        let array = only_short(array);
        let refs: Vec<u32> = pairs
            .iter()
            .map(|&(v, _)| self.resolve(s, v, Some(VarType::Boolean)))
            .collect();
        let values: Vec<Fmi2Boolean> = pairs.iter().map(|&(_, x)| x).collect();
        let n = match array {
            Array::Huge => 1 << 31,
            Array::Null => refs.len().max(1),
            _ => refs.len(),
        };
        let mut expect = Self::array_expect(array, n);
        let mut tainting = false;
        if let (Some(model), Some(state)) = (self.model(s), self.state(s)) {
            for (&vr, &b) in refs.iter().zip(&values) {
                match model.var(vr).filter(|v| v.kind == VarType::Boolean) {
                    None => expect = Expect::Invalid,
                    Some(var) => match reference::settable(var, state) {
                        Some(false) => expect = Expect::Invalid,
                        None => expect = expect.and(Expect::Unknown),
                        Some(true) => {
                            // fmi2True and fmi2False are 1 and 0.
                            if b != 0 && b != 1 {
                                expect = expect.and(Expect::Unknown);
                            }
                            tainting |= b != 0;
                        }
                    },
                }
            }
        }
        let (vr_ptr, value_ptr) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null()),
            _ => (refs.as_ptr(), values.as_ptr()),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::SetBoolean, expect, |c| unsafe {
            fmi::fmi2SetBoolean(c, vr_ptr, n, value_ptr)
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::SetBoolean, st));
        if status < 3
            && allowed
            && let Some(live) = self.slots[s].as_mut()
        {
            live.core.tainted |= tainting;
            for (&vr, &b) in refs.iter().zip(&values) {
                live.core.booleans.insert(vr, b != 0);
            }
        }
        self.advance(s, Function::SetBoolean, status, None);
        Ok(())
    }

    fn get_string(&mut self, s: Slot, vrs: &[Vr], array: Array) -> Result<(), Finding> {
        let array = only_short(array);
        let refs: Vec<u32> = vrs.iter().map(|&v| self.resolve(s, v, Some(VarType::String))).collect();
        let n = match array {
            Array::Huge => 1 << 31,
            Array::Null => refs.len().max(1),
            _ => refs.len(),
        };
        let expect = Self::array_expect(array, n).and(self.read_expect(s, &refs, VarType::String));
        let untouched = 0x1 as Fmi2String;
        let mut out = vec![untouched; refs.len().max(1)];
        let (vr_ptr, out_ptr) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null_mut()),
            _ => (refs.as_ptr(), out.as_mut_ptr()),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::GetString, expect, |c| unsafe {
            fmi::fmi2GetString(c, vr_ptr, n, out_ptr)
        })?;
        self.advance(s, Function::GetString, status, None);
        if status == 3 && out.iter().any(|&p| p != untouched) {
            return Err("fmi2GetString wrote outputs although it failed".into());
        }
        if status <= 1
            && array == Array::Given
            && let Some(core) = self.core(s)
        {
            for (&vr, &p) in refs.iter().zip(&out) {
                if p.is_null() || p == untouched {
                    return Err(format!("fmi2GetString returned no string for value reference {vr}"));
                }
                let read = text(p);
                if let Some(set) = core.strings.get(&vr)
                    && *set != read
                {
                    return Err(format!("value reference {vr} was set to {set:?} but reads {read:?}"));
                }
            }
        }
        Ok(())
    }

    fn set_string(&mut self, s: Slot, pairs: &[(Vr, u8)], array: Array) -> Result<(), Finding> {
        let array = only_short(array);
        let refs: Vec<u32> = pairs
            .iter()
            .map(|&(v, _)| self.resolve(s, v, Some(VarType::String)))
            .collect();
        let texts: Vec<&str> = pairs
            .iter()
            .map(|&(_, k)| STRINGS[k as usize % STRINGS.len()])
            .collect();
        let owned: Vec<CString> = texts.iter().map(|t| CString::new(*t).unwrap_or_default()).collect();
        let pointers: Vec<Fmi2String> = owned.iter().map(|t| t.as_ptr()).collect();
        let n = match array {
            Array::Huge => 1 << 31,
            Array::Null => refs.len().max(1),
            _ => refs.len(),
        };
        let mut expect = Self::array_expect(array, n);
        let mut tainting = false;
        if let (Some(model), Some(state)) = (self.model(s), self.state(s)) {
            for (&vr, t) in refs.iter().zip(&texts) {
                match model.var(vr).filter(|v| v.kind == VarType::String) {
                    None => expect = Expect::Invalid,
                    Some(var) => match reference::settable(var, state) {
                        Some(false) => expect = Expect::Invalid,
                        None => expect = expect.and(Expect::Unknown),
                        Some(true) => {
                            let index = STRINGS.iter().position(|x| x == t).unwrap_or(0);
                            match index {
                                0 | 1 => {}
                                2 | 7 => expect = Expect::Invalid,
                                _ => {
                                    expect = expect.and(Expect::Unknown);
                                    tainting = true;
                                }
                            }
                        }
                    },
                }
            }
        }
        let (vr_ptr, value_ptr) = match array {
            Array::Null => (std::ptr::null(), std::ptr::null()),
            _ => (refs.as_ptr(), pointers.as_ptr()),
        };
        // SAFETY: arrays of n elements, except Huge, which must be refused unread.
        let status = self.call(s, Function::SetString, expect, |c| unsafe {
            fmi::fmi2SetString(c, vr_ptr, n, value_ptr)
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::SetString, st));
        if status < 3
            && allowed
            && let Some(live) = self.slots[s].as_mut()
        {
            live.core.tainted |= tainting;
            for (&vr, t) in refs.iter().zip(&texts) {
                live.core.strings.insert(vr, (*t).to_owned());
            }
        }
        self.advance(s, Function::SetString, status, None);
        Ok(())
    }

    fn do_step(&mut self, s: Slot, current: Current, step: StepSize) -> Result<(), Finding> {
        let (time, stop, tainted) = self
            .core(s)
            .map_or((0.0, None, false), |c| (c.time_s, c.stop_s, c.tainted));
        let current = match current {
            Current::Exact => time,
            Current::UlpAbove => time.next_up(),
            Current::UlpBelow => time.next_down(),
            Current::Ahead => time + 1e-3,
            Current::Bits(b) => f64::from_bits(b),
        };
        let step = match step {
            StepSize::Table(k) => STEPS[k as usize % STEPS.len()],
            StepSize::Bits(b) => f64::from_bits(b),
        };
        let end = current + step;
        let off = (current - time).abs();
        // Steps the FMU may integrate count against the budget; longer ones
        // are refused by it at once (more than 10^6 substeps).
        if step.is_finite() && step > 0.0 && step < 1e3 && self.slots[s].is_some() {
            if step > self.budget_s {
                return Ok(());
            }
            self.budget_s -= step;
        }
        // A bad step, a communication point off the FMU's time, or a step
        // past the stop time (beyond rounding) must be refused.
        let expect = if !step.is_finite()
            || step <= 0.0
            || !current.is_finite()
            || off > 1e-6 * time.abs().max(1.0)
            || stop.is_some_and(|t| end > t + 1e-6 * t.abs().max(1.0))
        {
            Expect::Invalid
        } else if off != 0.0
            || stop.is_some_and(|t| end > t)
            || tainted
            || !(1e-4..=1.0).contains(&step)
            || time.abs() > 1e5
        {
            Expect::Unknown
        } else {
            Expect::Valid
        };
        // SAFETY: null or a live instance.
        let status = self.call(s, Function::DoStep, expect, |c| unsafe {
            fmi::fmi2DoStep(c, current, step, 1)
        })?;
        let allowed = self.state(s).is_some_and(|st| reference::allowed(Function::DoStep, st));
        if allowed && let Some(live) = self.slots[s].as_mut() {
            match status {
                0 | 1 => {
                    live.core.time_s = end;
                    live.core.time_slack_s = 0.0;
                }
                2 => {
                    live.core.time_s = current;
                    live.core.time_slack_s = step;
                }
                _ => {}
            }
        }
        self.advance(s, Function::DoStep, status, None);
        Ok(())
    }

    /// The handle value an argument names: `(pointer, expectation)`.
    fn handle_value(&self, s: Slot, handle: Handle) -> (Fmi2FmuState, Expect) {
        let own = |k: u8| {
            self.slots[s]
                .as_ref()
                .and_then(|l| l.states[k as usize % STATE_SLOTS].as_ref())
                .map(|(h, _)| *h)
        };
        match handle {
            Handle::Slot(k) => match own(k) {
                Some(h) => (h, Expect::Valid),
                None => (std::ptr::null_mut(), Expect::Invalid),
            },
            Handle::Foreign(k) => match self.foreign(s, k) {
                Some(h) => (h, Expect::Invalid),
                None => (GARBAGE_HANDLE as Fmi2FmuState, Expect::Invalid),
            },
            Handle::Garbage => (GARBAGE_HANDLE as Fmi2FmuState, Expect::Invalid),
            Handle::NullPointer => (std::ptr::null_mut(), Expect::Invalid),
        }
    }

    /// A live FMU state of the other live instance, if it has one.
    fn foreign(&self, s: Slot, k: u8) -> Option<Fmi2FmuState> {
        let other = self.slots[(s + 1) % INSTANCES].as_ref()?;
        let live: Vec<Fmi2FmuState> = other.states.iter().flatten().map(|(h, _)| *h).collect();
        (!live.is_empty()).then(|| live[k as usize % live.len()])
    }

    fn saved_core(&self, s: Slot, k: u8) -> Option<Core> {
        self.slots[s]
            .as_ref()
            .and_then(|l| l.states[k as usize % STATE_SLOTS].as_ref())
            .map(|(_, core)| core.clone())
    }

    /// Where a call that writes a handle (`fmi2GetFMUstate`,
    /// `fmi2DeSerializeFMUstate`) writes it, and what passing it calls for.
    fn out_handle(&self, s: Slot, handle: Handle) -> (Option<Fmi2FmuState>, Expect) {
        match handle {
            // Null (a new state) or a live one of this slot (reused).
            Handle::Slot(k) => (
                Some(
                    self.slots[s]
                        .as_ref()
                        .and_then(|l| l.states[k as usize % STATE_SLOTS].as_ref())
                        .map_or(std::ptr::null_mut(), |(h, _)| *h),
                ),
                Expect::Valid,
            ),
            Handle::Foreign(k) => (
                Some(self.foreign(s, k).unwrap_or(GARBAGE_HANDLE as Fmi2FmuState)),
                Expect::Invalid,
            ),
            Handle::Garbage => (Some(GARBAGE_HANDLE as Fmi2FmuState), Expect::Invalid),
            Handle::NullPointer => (None, Expect::Invalid),
        }
    }

    fn store(&mut self, s: Slot, handle: Handle, written: Fmi2FmuState, core: Core) -> Result<(), Finding> {
        if let (Handle::Slot(k), Some(live)) = (handle, self.slots[s].as_mut()) {
            if written.is_null() {
                return Err("the FMU returned a null FMU state with status OK".into());
            }
            live.states[k as usize % STATE_SLOTS] = Some((written, core));
        }
        Ok(())
    }

    fn get_fmu_state(&mut self, s: Slot, handle: Handle) -> Result<(), Finding> {
        let (initial, expect) = self.out_handle(s, handle);
        let mut cell = initial.unwrap_or(std::ptr::null_mut());
        let ptr: *mut Fmi2FmuState = if initial.is_some() {
            &mut cell
        } else {
            std::ptr::null_mut()
        };
        // SAFETY: null or a writable handle cell.
        let status = self.call(s, Function::GetFMUstate, expect, |c| unsafe {
            fmi::fmi2GetFMUstate(c, ptr)
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::GetFMUstate, st));
        if status < 3 && allowed {
            let core = self.core(s).cloned().unwrap_or_else(Core::fresh);
            self.store(s, handle, cell, core)?;
        }
        self.advance(s, Function::GetFMUstate, status, None);
        Ok(())
    }

    fn set_fmu_state(&mut self, s: Slot, handle: Handle) -> Result<(), Finding> {
        let (value, expect) = self.handle_value(s, handle);
        let saved = match handle {
            Handle::Slot(k) => self.saved_core(s, k),
            _ => None,
        };
        // SAFETY: a handle value (only ours are used).
        let status = self.call(s, Function::SetFMUstate, expect, |c| unsafe {
            fmi::fmi2SetFMUstate(c, value)
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::SetFMUstate, st));
        let restored = saved.as_ref().map(|c| c.state);
        if status < 3
            && allowed
            && let (Some(core), Some(live)) = (saved, self.slots[s].as_mut())
        {
            live.core = core;
        }
        self.advance(s, Function::SetFMUstate, status, restored);
        Ok(())
    }

    fn free_fmu_state(&mut self, s: Slot, handle: Handle) -> Result<(), Finding> {
        let (initial, expect) = self.out_handle(s, handle);
        // Freeing nothing (a null handle, or a null pointer to one) is ignored by the standard.
        let expect = match handle {
            Handle::NullPointer => Expect::Unknown,
            _ => expect,
        };
        let mut cell = initial.unwrap_or(std::ptr::null_mut());
        let ptr: *mut Fmi2FmuState = if initial.is_some() {
            &mut cell
        } else {
            std::ptr::null_mut()
        };
        // SAFETY: null or a writable handle cell.
        let status = self.call(s, Function::FreeFMUstate, expect, |c| unsafe {
            fmi::fmi2FreeFMUstate(c, ptr)
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::FreeFMUstate, st));
        if status < 3
            && allowed
            && let (Handle::Slot(k), Some(live)) = (handle, self.slots[s].as_mut())
        {
            if !cell.is_null() {
                return Err("fmi2FreeFMUstate left the handle non-null".into());
            }
            live.states[k as usize % STATE_SLOTS] = None;
        }
        self.advance(s, Function::FreeFMUstate, status, None);
        Ok(())
    }

    fn serialize(&mut self, s: Slot, handle: Handle, offset: i8) -> Result<(), Finding> {
        let (value, expect) = self.handle_value(s, handle);
        let saved = match handle {
            Handle::Slot(k) => self.saved_core(s, k),
            _ => None,
        };
        let mut size = 0usize;
        let size_ptr: *mut usize = &mut size;
        let status = self.call(s, Function::SerializedFMUstateSize, expect, |c| {
            // SAFETY: a handle value (only ours are used) and a writable size.
            unsafe { fmi::fmi2SerializedFMUstateSize(c, value, size_ptr) }
        })?;
        self.advance(s, Function::SerializedFMUstateSize, status, None);
        if status >= 3 || self.slots[s].is_none() {
            return Ok(());
        }
        let length = if offset == 127 {
            size
        } else {
            size.saturating_add_signed(isize::from(offset))
        };
        let mut buffer = vec![0u8; length.max(1)];
        let bytes: *mut c_char = if offset == 127 {
            std::ptr::null_mut()
        } else {
            buffer.as_mut_ptr().cast()
        };
        let expect = if offset == 0 { expect } else { Expect::Invalid };
        let status = self.call(s, Function::SerializeFMUstate, expect, |c| {
            // SAFETY: a buffer of `length` bytes (or null).
            unsafe { fmi::fmi2SerializeFMUstate(c, value, bytes, length) }
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::SerializeFMUstate, st));
        if status < 3
            && allowed
            && offset == 0
            && let (Some(core), Some(live)) = (saved, self.slots[s].as_ref())
        {
            buffer.truncate(length);
            let blob = Blob {
                model: live.model,
                bytes: buffer,
                core,
            };
            if self.blobs.len() < BLOBS {
                self.blobs.push(blob);
            } else {
                let at = self.stats.calls % BLOBS;
                self.blobs[at] = blob;
            }
        }
        self.advance(s, Function::SerializeFMUstate, status, None);
        Ok(())
    }

    fn deserialize(&mut self, s: Slot, k: u8, mutation: Mutation, handle: Handle) -> Result<(), Finding> {
        let model = self.slots[s].as_ref().map(|l| l.model);
        let (bytes, expect, core) = match self.blobs.get(k as usize % self.blobs.len().max(1)) {
            Some(b) => {
                let bytes = blob::mutate(&b.bytes, mutation);
                let same_model = Some(b.model) == model;
                let expect = match mutation {
                    Mutation::None if same_model => Expect::Valid,
                    _ if !blob::keeps_checksum(mutation) => Expect::Invalid,
                    Mutation::None => Expect::Invalid,
                    _ => Expect::Unknown,
                };
                let core = match mutation {
                    Mutation::None => Some(b.core.clone()),
                    _ => None,
                };
                (bytes, expect, core)
            }
            None => (blob::mutate(b"HXAS\x01\0\0\0", mutation), Expect::Invalid, None),
        };
        let (initial, out_expect) = self.out_handle(s, handle);
        let expect = expect.and(out_expect);
        let mut cell = initial.unwrap_or(std::ptr::null_mut());
        let ptr: *mut Fmi2FmuState = if initial.is_some() {
            &mut cell
        } else {
            std::ptr::null_mut()
        };
        let data: *const c_char = bytes.as_ptr().cast();
        let len = bytes.len();
        let status = self.call(s, Function::DeSerializeFMUstate, expect, |c| {
            // SAFETY: `len` readable bytes and a writable handle cell (or null).
            unsafe { fmi::fmi2DeSerializeFMUstate(c, data, len, ptr) }
        })?;
        let allowed = self
            .state(s)
            .is_some_and(|st| reference::allowed(Function::DeSerializeFMUstate, st));
        if status < 3 && allowed {
            let core = match core {
                Some(core) => core,
                None => Core::from_payload(&blob::payload(&bytes).unwrap_or_default())?,
            };
            self.store(s, handle, cell, core)?;
        }
        self.advance(s, Function::DeSerializeFMUstate, status, None);
        Ok(())
    }

    fn set_debug_logging(&mut self, s: Slot, on: bool, names: &[CategoryName], array: Array) -> Result<(), Finding> {
        let owned: Vec<Option<CString>> = names
            .iter()
            .map(|name| match name {
                CategoryName::Known(k) => CString::new(CATEGORY_NAMES[*k as usize % CATEGORY_NAMES.len()]).ok(),
                CategoryName::Unknown => CString::new("logNoSuchThing").ok(),
                CategoryName::Empty => CString::new("").ok(),
                CategoryName::Null => None,
            })
            .collect();
        let mut pointers: Vec<Fmi2String> = owned
            .iter()
            .map(|o| o.as_ref().map_or(std::ptr::null(), |t| t.as_ptr()))
            .collect();
        let mut expect = if names.iter().all(|n| matches!(n, CategoryName::Known(_))) {
            Expect::Valid
        } else {
            Expect::Invalid
        };
        let n = match array {
            // More names than declared (repeats) is not forbidden by the
            // standard; this FMU may refuse it (it bounds what it reads).
            Array::Given if pointers.len() > CATEGORY_NAMES.len() => {
                expect = expect.and(Expect::Unknown);
                pointers.len()
            }
            Array::Given => pointers.len(),
            Array::Null => {
                expect = Expect::Invalid;
                pointers.len().max(1)
            }
            Array::TooLong => {
                // Every declared category and one again: a list the standard
                // does not forbid; this FMU may refuse it.
                pointers = CATEGORY_NAMES
                    .iter()
                    .chain(&["logAll"])
                    .map(|_| c"logAll".as_ptr())
                    .collect();
                expect = Expect::Unknown;
                pointers.len()
            }
            Array::Huge => {
                expect = Expect::Invalid;
                1 << 31
            }
        };
        let ptr: *const Fmi2String = if array == Array::Null {
            std::ptr::null()
        } else {
            pointers.as_ptr()
        };
        let status = self.call(s, Function::SetDebugLogging, expect, |c| {
            // SAFETY: n category pointers (Huge must be refused unread).
            unsafe { fmi::fmi2SetDebugLogging(c, Fmi2Boolean::from(on), n, ptr) }
        })?;
        self.advance(s, Function::SetDebugLogging, status, None);
        Ok(())
    }

    fn status(&mut self, s: Slot, which: u8, kind: i32, null: bool) -> Result<(), Finding> {
        let expect = if null {
            Expect::Invalid
        } else if (0..=3).contains(&kind) {
            Expect::Valid
        } else {
            Expect::Unknown
        };
        let function = [
            Function::GetStatus,
            Function::GetRealStatus,
            Function::GetIntegerStatus,
            Function::GetBooleanStatus,
            Function::GetStringStatus,
        ][which as usize % 5];
        let mut real = f64::NAN;
        let mut integer: c_int = -7;
        let mut string: Fmi2String = std::ptr::null();
        let (real_ptr, int_ptr, string_ptr): (*mut f64, *mut c_int, *mut Fmi2String) = if null {
            (std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut())
        } else {
            (&mut real, &mut integer, &mut string)
        };
        let status = self.call(s, function, expect, |c| {
            // SAFETY: writable out values (or null); fmi2Status is written as a C int.
            unsafe {
                match function {
                    Function::GetStatus => fmi::fmi2GetStatus(c, kind, int_ptr.cast()),
                    Function::GetRealStatus => fmi::fmi2GetRealStatus(c, kind, real_ptr),
                    Function::GetIntegerStatus => fmi::fmi2GetIntegerStatus(c, kind, int_ptr),
                    Function::GetBooleanStatus => fmi::fmi2GetBooleanStatus(c, kind, int_ptr),
                    _ => fmi::fmi2GetStringStatus(c, kind, string_ptr),
                }
            }
        })?;
        let allowed = self.state(s).is_some_and(|st| reference::allowed(function, st));
        self.advance(s, function, status, None);
        if status == 0
            && allowed
            && let Some(core) = self.core(s)
        {
            // fmi2LastSuccessfulTime = 2, fmi2Terminated = 3.
            if function == Function::GetRealStatus && kind == 2 {
                let (lo, hi) = (core.time_s, core.time_s + core.time_slack_s);
                if !(lo..=hi).contains(&real) {
                    return Err(format!(
                        "fmi2LastSuccessfulTime is {real} s, the master's clock says [{lo}, {hi}] s"
                    ));
                }
            }
            if function == Function::GetBooleanStatus && kind == 3 && integer != 0 && integer != 1 {
                return Err(format!("fmi2Terminated is {integer}, not a Boolean"));
            }
        }
        Ok(())
    }

    fn not_provided(&mut self, s: Slot, which: u8) -> Result<(), Finding> {
        let vr: [u32; 1] = [0];
        let order: [c_int; 1] = [1];
        let known = [1.0f64];
        let mut unknown = [0.0f64];
        let (vr, order, known, unknown) = (vr.as_ptr(), order.as_ptr(), known.as_ptr(), unknown.as_mut_ptr());
        let function = [
            Function::GetDirectionalDerivative,
            Function::SetRealInputDerivatives,
            Function::GetRealOutputDerivatives,
        ][which as usize % 3];
        let status = self.call(s, function, Expect::Unknown, |c| {
            // SAFETY: arrays of one element.
            unsafe {
                match function {
                    Function::GetDirectionalDerivative => {
                        fmi::fmi2GetDirectionalDerivative(c, vr, 1, vr, 1, known, unknown)
                    }
                    Function::SetRealInputDerivatives => fmi::fmi2SetRealInputDerivatives(c, vr, 1, order, known),
                    _ => fmi::fmi2GetRealOutputDerivatives(c, vr, 1, order, unknown),
                }
            }
        })?;
        self.advance(s, function, status, None);
        Ok(())
    }
}
