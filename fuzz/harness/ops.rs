//! The calls a sequence is made of, in symbolic form (a value reference is
//! "the k-th Real of the model" or "one past the last", a communication point
//! is "the FMU's time" or "one ulp off"), resolved against the reference model
//! when the call is made; and the decoder that turns fuzzer bytes into them.

use super::models::ModelKind;

/// Which of the two instance slots a call goes to.
pub type Slot = usize;
/// Number of instance slots.
pub const INSTANCES: usize = 2;
/// FMU-state slots per instance.
pub const STATE_SLOTS: usize = 3;
/// Serialized blobs kept by a run.
pub const BLOBS: usize = 4;
/// Calls a fuzzer input is cut to (each input runs in well under a second).
pub const MAX_OPS: usize = 48;

/// A value reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Vr {
    /// The k-th (mod count) variable of this FMI type.
    OfType(u8),
    /// The k-th (mod count) variable of any type.
    Any(u8),
    /// One past the last variable.
    PastEnd,
    /// A raw number.
    Raw(u32),
}

/// A Real value to pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// The variable's start value.
    Start,
    /// Its declared minimum (or -1 without one).
    Min,
    /// Its declared maximum (or 1 without one).
    Max,
    /// Its start times `1 + k/256` (a small, usually benign change).
    Near(u8),
    /// A fixed special value (see [`SPECIALS`]).
    Special(u8),
    /// Any bit pattern.
    Bits(u64),
}

/// NaN, infinities, signed zeros, denormals, huge and everyday values.
pub const SPECIALS: [f64; 24] = [
    0.0,
    -0.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    f64::MAX,
    -f64::MAX,
    1e308,
    1e-300,
    1.0,
    -1.0,
    1e-12,
    1e-9,
    1e-5,
    1e-3,
    0.01,
    0.5,
    10.0,
    1e4,
    1e6,
    -1e6,
];

/// How an array argument is passed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Array {
    /// The `n` elements given.
    Given,
    /// A null pointer with `n > 0`.
    Null,
    /// `n` is the model's variable count plus one (a backed, too long array).
    TooLong,
    /// `n` is 2^31 (not backed: must be refused before it is touched).
    Huge,
}

/// A communication point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Current {
    /// The FMU's time.
    Exact,
    /// One ulp above it.
    UlpAbove,
    /// One ulp below it.
    UlpBelow,
    /// 1 ms ahead.
    Ahead,
    /// Any value.
    Bits(u64),
}

/// A communication step size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepSize {
    /// A fixed size (see [`STEPS`]).
    Table(u8),
    /// Any value.
    Bits(u64),
}

/// Step sizes: usual, tiny, denormal, huge, zero, negative, non-finite.
pub const STEPS: [f64; 20] = [
    1e-3,
    1e-3,
    2e-3,
    0.01,
    0.01,
    0.05,
    0.1,
    0.5,
    1e-4,
    1e-9,
    1e-12,
    5e-324,
    0.0,
    -0.01,
    2e3,
    1e9,
    1e300,
    f64::NAN,
    f64::INFINITY,
    1.0,
];

/// How a serialized state is altered before it is deserialized.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mutation {
    /// As serialized.
    None,
    /// Cut to `len * k / 256` bytes.
    Truncate(u8),
    /// One bit flipped at `(position mod bits)`, checksum left stale.
    Flip(u16),
    /// One bit flipped, checksum recomputed (content validation must catch it).
    FlipRehash(u16),
    /// The k-th number of the JSON payload replaced by a special value,
    /// checksum recomputed.
    Number(u16, u8),
    /// The machine state in the payload replaced (checksum recomputed).
    MachineState(u8),
    /// Arbitrary bytes.
    Garbage(u8),
}

/// An FMU-state handle argument.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Handle {
    /// The handle in this slot (null if empty).
    Slot(u8),
    /// A live handle of the other instance.
    Foreign(u8),
    /// A pointer this library never handed out.
    Garbage,
    /// A null pointer where a pointer to a handle is expected.
    NullPointer,
}

/// A log category argument.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CategoryName {
    /// One of the declared ones.
    Known(u8),
    /// A name this FMU does not declare.
    Unknown,
    /// An empty string.
    Empty,
    /// A null pointer.
    Null,
}

/// How `fmi2Instantiate` is called.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InstantiateArgs {
    /// Which model's GUID (the right one for that model).
    pub model: ModelKind,
    /// 0 right GUID, 1 a GUID of no model, 2 empty, 3 null.
    pub guid: u8,
    /// 0 a name, 1 empty, 2 null.
    pub name: u8,
    /// 0 a capturing logger, 1 no logger, 2 null callbacks.
    pub callbacks: u8,
    /// The `fmuType` passed (1 co-simulation, 0 model exchange, other bad).
    pub fmu_type: i32,
    /// `loggingOn`.
    pub logging_on: bool,
}

/// One call (or a short fixed sequence: size then serialize).
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq)]
pub enum Op {
    Instantiate(Slot, InstantiateArgs),
    FreeInstance(Slot),
    SetupExperiment(Slot, StartStop),
    EnterInitializationMode(Slot),
    ExitInitializationMode(Slot),
    Terminate(Slot),
    Reset(Slot),
    GetReal(Slot, Vec<Vr>, Array),
    SetReal(Slot, Vec<(Vr, Value)>, Array),
    GetInteger(Slot, Vec<Vr>, Array),
    SetInteger(Slot, Vec<(Vr, i32)>, Array),
    GetBoolean(Slot, Vec<Vr>, Array),
    SetBoolean(Slot, Vec<(Vr, i32)>, Array),
    GetString(Slot, Vec<Vr>, Array),
    SetString(Slot, Vec<(Vr, u8)>, Array),
    DoStep(Slot, Current, StepSize),
    GetFmuState(Slot, Handle),
    SetFmuState(Slot, Handle),
    FreeFmuState(Slot, Handle),
    /// Size then serialize into the blob list; the size offset makes the
    /// buffer wrong by that many bytes (0: right), 127 passes a null buffer.
    SerializeFmuState(Slot, Handle, i8),
    /// Deserialize blob k (mod the blobs kept) into a state slot.
    DeSerializeFmuState(Slot, u8, Mutation, Handle),
    SetDebugLogging(Slot, bool, Vec<CategoryName>, Array),
    /// Status query: which function (0 Status .. 4 String), kind, null value pointer.
    Status(Slot, u8, i32, bool),
    CancelStep(Slot),
    /// 0 GetDirectionalDerivative, 1 SetRealInputDerivatives, 2 GetRealOutputDerivatives.
    NotProvided(Slot, u8),
}

/// `fmi2SetupExperiment`'s times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartStop {
    /// startTime.
    pub start: f64,
    /// stopTime, if defined.
    pub stop: Option<f64>,
}

/// Strings a master may set: the nominal mission, a short valid one, and
/// texts that are not a mission.
pub const STRINGS: [&str; 8] = [
    "",
    r#"[{"target_m":[0,0,1],"speed_m_s":0.5,"hold_s":1,"heading_rad":0}]"#,
    "{",
    r#"[{"target_m":[1e308,0,0],"speed_m_s":0.5,"hold_s":1,"heading_rad":0}]"#,
    r#"[{"target_m":[0,0,1],"speed_m_s":1e-999,"hold_s":1e999,"heading_rad":0}]"#,
    "[]",
    r#"[{"target_m":[0,0,1],"speed_m_s":0.5,"hold_s":1,"heading_rad":0,"extra":[1,2]}]"#,
    "\u{00e9}\u{1F680} not json",
];

/// Reads fuzzer bytes; past the end every read is 0.
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    /// A reader over `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes }
    }

    /// True when every byte was read.
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    /// The next byte.
    pub fn u8(&mut self) -> u8 {
        match self.bytes.split_first() {
            Some((&b, rest)) => {
                self.bytes = rest;
                b
            }
            None => 0,
        }
    }

    fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    fn u64(&mut self) -> u64 {
        (u64::from(self.u32()) << 32) | u64::from(self.u32())
    }

    fn f64(&mut self) -> f64 {
        match self.u8() % 4 {
            0 | 1 => SPECIALS[self.u8() as usize % SPECIALS.len()],
            2 => f64::from(self.u8()) * 0.5,
            _ => f64::from_bits(self.u64()),
        }
    }

    fn slot(&mut self) -> Slot {
        // Mostly the first instance: sequences that go deep on one matter most.
        if self.u8() % 8 == 7 { 1 } else { 0 }
    }

    fn vr(&mut self) -> Vr {
        match self.u8() % 16 {
            0..=11 => Vr::OfType(self.u8()),
            12 => Vr::Any(self.u8()),
            13 => Vr::PastEnd,
            14 => Vr::Raw(self.u32()),
            _ => Vr::Raw(u32::MAX),
        }
    }

    fn value(&mut self) -> Value {
        match self.u8() % 12 {
            0..=3 => Value::Start,
            4 => Value::Min,
            5 => Value::Max,
            6 | 7 => Value::Near(self.u8()),
            8..=10 => Value::Special(self.u8()),
            _ => Value::Bits(self.u64()),
        }
    }

    fn array(&mut self) -> Array {
        match self.u8() % 32 {
            0 => Array::Null,
            1 => Array::TooLong,
            2 => Array::Huge,
            _ => Array::Given,
        }
    }

    fn count(&mut self) -> usize {
        match self.u8() % 8 {
            0 => 0,
            1..=5 => 1,
            6 => 2,
            _ => 1 + self.u8() as usize % 12,
        }
    }

    fn handle(&mut self) -> Handle {
        match self.u8() % 16 {
            0..=12 => Handle::Slot(self.u8()),
            13 => Handle::Foreign(self.u8()),
            14 => Handle::Garbage,
            _ => Handle::NullPointer,
        }
    }

    fn mutation(&mut self) -> Mutation {
        match self.u8() % 12 {
            0..=3 => Mutation::None,
            4 => Mutation::Truncate(self.u8()),
            5 => Mutation::Flip(self.u16()),
            6 | 7 => Mutation::FlipRehash(self.u16()),
            8 | 9 => Mutation::Number(self.u16(), self.u8()),
            10 => Mutation::MachineState(self.u8()),
            _ => Mutation::Garbage(self.u8()),
        }
    }

    fn model(&mut self) -> ModelKind {
        ModelKind::ALL[self.u8() as usize % 3]
    }

    fn current(&mut self) -> Current {
        match self.u8() % 16 {
            0..=10 => Current::Exact,
            11 => Current::UlpAbove,
            12 => Current::UlpBelow,
            13 => Current::Ahead,
            _ => Current::Bits(self.u64()),
        }
    }

    fn step(&mut self) -> StepSize {
        match self.u8() % 16 {
            0..=14 => StepSize::Table(self.u8()),
            _ => StepSize::Bits(self.u64()),
        }
    }

    fn instantiate(&mut self) -> InstantiateArgs {
        let model = self.model();
        let flags = self.u8();
        let pick = |bits: u8, n: u8| if bits % 16 < 13 { 0 } else { 1 + bits % n };
        InstantiateArgs {
            model,
            guid: pick(flags, 3),
            name: pick(flags >> 2, 2),
            callbacks: if flags >> 4 < 13 { 0 } else { 1 + (flags >> 4) % 2 },
            fmu_type: match self.u8() % 16 {
                0..=13 => 1,
                14 => 0,
                _ => 2,
            },
            logging_on: flags & 1 == 1,
        }
    }

    fn start_stop(&mut self) -> StartStop {
        let start = if self.u8().is_multiple_of(4) { self.f64() } else { 0.0 };
        let stop = match self.u8() % 4 {
            0 => Some(self.f64()),
            1 => Some(start + f64::from(self.u8()) * 0.01),
            _ => None,
        };
        StartStop { start, stop }
    }

    /// The next call; `None` when the bytes are used up.
    pub fn op(&mut self) -> Option<Op> {
        if self.is_empty() {
            return None;
        }
        let code = self.u8();
        let s = self.slot();
        Some(match code % 32 {
            // Rare: one instantiation costs as much as hundreds of other calls.
            0 => Op::Instantiate(s, self.instantiate()),
            1 => Op::GetReal(s, vec![self.vr()], Array::Given),
            2 => Op::FreeInstance(s),
            3 => Op::SetupExperiment(s, self.start_stop()),
            4 => Op::EnterInitializationMode(s),
            5 => Op::ExitInitializationMode(s),
            6 => Op::Terminate(s),
            7 => Op::Reset(s),
            8 | 9 => {
                let n = self.count();
                Op::GetReal(s, (0..n).map(|_| self.vr()).collect(), self.array())
            }
            10 | 11 => {
                let n = self.count();
                Op::SetReal(s, (0..n).map(|_| (self.vr(), self.value())).collect(), self.array())
            }
            12 => {
                let n = self.count();
                Op::GetInteger(s, (0..n).map(|_| self.vr()).collect(), self.array())
            }
            13 => {
                let n = self.count();
                Op::SetInteger(
                    s,
                    (0..n).map(|_| (self.vr(), self.u32() as i32)).collect(),
                    self.array(),
                )
            }
            14 => {
                let n = self.count();
                Op::GetBoolean(s, (0..n).map(|_| self.vr()).collect(), self.array())
            }
            15 => {
                let n = self.count();
                let pairs = (0..n).map(|_| (self.vr(), i32::from(self.u8() as i8))).collect();
                Op::SetBoolean(s, pairs, self.array())
            }
            16 => {
                let n = self.count();
                Op::GetString(s, (0..n).map(|_| self.vr()).collect(), self.array())
            }
            17 => {
                let n = self.count();
                Op::SetString(s, (0..n).map(|_| (self.vr(), self.u8())).collect(), self.array())
            }
            18..=21 => Op::DoStep(s, self.current(), self.step()),
            22 => Op::GetFmuState(s, self.handle()),
            23 => Op::SetFmuState(s, self.handle()),
            24 => Op::FreeFmuState(s, self.handle()),
            25 => {
                let handle = self.handle();
                let offset = match self.u8() % 8 {
                    0..=5 => 0,
                    6 => {
                        if self.u8().is_multiple_of(2) {
                            -1
                        } else {
                            1
                        }
                    }
                    _ => 127,
                };
                Op::SerializeFmuState(s, handle, offset)
            }
            26 => Op::DeSerializeFmuState(s, self.u8(), self.mutation(), self.handle()),
            27 => {
                let on = self.u8().is_multiple_of(2);
                let n = self.u8() as usize % 8;
                let names = (0..n)
                    .map(|_| match self.u8() % 10 {
                        0..=6 => CategoryName::Known(self.u8()),
                        7 => CategoryName::Unknown,
                        8 => CategoryName::Empty,
                        _ => CategoryName::Null,
                    })
                    .collect();
                Op::SetDebugLogging(s, on, names, self.array())
            }
            28 | 29 => {
                let which = self.u8() % 5;
                let kind = i32::from(self.u8() % 6);
                let null = self.u8().is_multiple_of(16);
                Op::Status(s, which, kind, null)
            }
            30 => Op::CancelStep(s),
            _ => Op::NotProvided(s, self.u8() % 3),
        })
    }
}

/// Decodes fuzzer bytes into at most [`MAX_OPS`] calls.
pub fn decode(bytes: &[u8]) -> Vec<Op> {
    let mut reader = Reader::new(bytes);
    let mut ops = Vec::new();
    while ops.len() < MAX_OPS {
        match reader.op() {
            Some(op) => ops.push(op),
            None => break,
        }
    }
    ops
}

/// Writes the bytes [`Reader`] reads back as the same calls (for seeds of
/// the fuzzer's corpus made from structured sequences).
#[derive(Default)]
pub struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    fn u8(&mut self, b: u8) {
        self.bytes.push(b);
    }

    fn u16(&mut self, x: u16) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }

    fn u32(&mut self, x: u32) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }

    fn u64(&mut self, x: u64) {
        self.u32((x >> 32) as u32);
        self.u32(x as u32);
    }

    fn f64(&mut self, x: f64) {
        match SPECIALS.iter().position(|s| s.to_bits() == x.to_bits()) {
            Some(k) => {
                self.u8(0);
                self.u8(k as u8);
            }
            None => {
                self.u8(3);
                self.u64(x.to_bits());
            }
        }
    }

    fn slot(&mut self, s: Slot) {
        self.u8(if s == 1 { 7 } else { 0 });
    }

    fn vr(&mut self, vr: Vr) {
        match vr {
            Vr::OfType(k) => {
                self.u8(0);
                self.u8(k);
            }
            Vr::Any(k) => {
                self.u8(12);
                self.u8(k);
            }
            Vr::PastEnd => self.u8(13),
            Vr::Raw(x) => {
                self.u8(14);
                self.u32(x);
            }
        }
    }

    fn value(&mut self, value: Value) {
        match value {
            Value::Start => self.u8(0),
            Value::Min => self.u8(4),
            Value::Max => self.u8(5),
            Value::Near(k) => {
                self.u8(6);
                self.u8(k);
            }
            Value::Special(k) => {
                self.u8(8);
                self.u8(k);
            }
            Value::Bits(b) => {
                self.u8(11);
                self.u64(b);
            }
        }
    }

    fn array(&mut self, array: Array) {
        self.u8(match array {
            Array::Null => 0,
            Array::TooLong => 1,
            Array::Huge => 2,
            Array::Given => 3,
        });
    }

    fn count(&mut self, n: usize) {
        match n {
            0 => self.u8(0),
            1 => self.u8(1),
            2 => self.u8(6),
            _ => {
                self.u8(7);
                self.u8((n - 1) as u8);
            }
        }
    }

    fn handle(&mut self, handle: Handle) {
        match handle {
            Handle::Slot(k) => {
                self.u8(0);
                self.u8(k);
            }
            Handle::Foreign(k) => {
                self.u8(13);
                self.u8(k);
            }
            Handle::Garbage => self.u8(14),
            Handle::NullPointer => self.u8(15),
        }
    }

    fn mutation(&mut self, mutation: Mutation) {
        match mutation {
            Mutation::None => self.u8(0),
            Mutation::Truncate(k) => {
                self.u8(4);
                self.u8(k);
            }
            Mutation::Flip(at) => {
                self.u8(5);
                self.u16(at);
            }
            Mutation::FlipRehash(at) => {
                self.u8(6);
                self.u16(at);
            }
            Mutation::Number(k, which) => {
                self.u8(8);
                self.u16(k);
                self.u8(which);
            }
            Mutation::MachineState(k) => {
                self.u8(10);
                self.u8(k);
            }
            Mutation::Garbage(k) => {
                self.u8(11);
                self.u8(k);
            }
        }
    }

    fn current(&mut self, current: Current) {
        match current {
            Current::Exact => self.u8(0),
            Current::UlpAbove => self.u8(11),
            Current::UlpBelow => self.u8(12),
            Current::Ahead => self.u8(13),
            Current::Bits(b) => {
                self.u8(14);
                self.u64(b);
            }
        }
    }

    fn step(&mut self, step: StepSize) {
        match step {
            StepSize::Table(k) => {
                self.u8(0);
                self.u8(k);
            }
            StepSize::Bits(b) => {
                self.u8(15);
                self.u64(b);
            }
        }
    }

    /// Writes one call; `false` if the decoder has no byte form for it.
    pub fn op(&mut self, op: &Op) -> bool {
        match op {
            Op::Instantiate(s, a) => {
                // Only the byte forms the decoder makes: right GUID, name and logger.
                if (a.guid, a.name, a.callbacks) != (0, 0, 0) || a.fmu_type != 1 {
                    return false;
                }
                self.u8(0);
                self.slot(*s);
                self.u8(ModelKind::ALL.iter().position(|m| *m == a.model).unwrap_or(0) as u8);
                self.u8(u8::from(a.logging_on));
                self.u8(0);
            }
            Op::FreeInstance(s) => {
                self.u8(2);
                self.slot(*s);
            }
            Op::SetupExperiment(s, t) => {
                self.u8(3);
                self.slot(*s);
                if t.start == 0.0 && t.start.is_sign_positive() {
                    self.u8(1);
                } else {
                    self.u8(0);
                    self.f64(t.start);
                }
                match t.stop {
                    Some(stop) => {
                        self.u8(0);
                        self.f64(stop);
                    }
                    None => self.u8(2),
                }
            }
            Op::EnterInitializationMode(s) | Op::ExitInitializationMode(s) | Op::Terminate(s) | Op::Reset(s) => {
                self.u8(match op {
                    Op::EnterInitializationMode(_) => 4,
                    Op::ExitInitializationMode(_) => 5,
                    Op::Terminate(_) => 6,
                    _ => 7,
                });
                self.slot(*s);
            }
            Op::GetReal(s, vrs, a)
            | Op::GetInteger(s, vrs, a)
            | Op::GetBoolean(s, vrs, a)
            | Op::GetString(s, vrs, a) => {
                self.u8(match op {
                    Op::GetReal(..) => 8,
                    Op::GetInteger(..) => 12,
                    Op::GetBoolean(..) => 14,
                    _ => 16,
                });
                self.slot(*s);
                self.count(vrs.len());
                vrs.iter().for_each(|v| self.vr(*v));
                self.array(*a);
            }
            Op::SetReal(s, pairs, a) => {
                self.u8(10);
                self.slot(*s);
                self.count(pairs.len());
                for (vr, value) in pairs {
                    self.vr(*vr);
                    self.value(*value);
                }
                self.array(*a);
            }
            Op::SetInteger(s, pairs, a) => {
                self.u8(13);
                self.slot(*s);
                self.count(pairs.len());
                for (vr, x) in pairs {
                    self.vr(*vr);
                    self.u32(*x as u32);
                }
                self.array(*a);
            }
            Op::SetBoolean(s, pairs, a) => {
                self.u8(15);
                self.slot(*s);
                self.count(pairs.len());
                for (vr, x) in pairs {
                    self.vr(*vr);
                    self.u8(*x as i8 as u8);
                }
                self.array(*a);
            }
            Op::SetString(s, pairs, a) => {
                self.u8(17);
                self.slot(*s);
                self.count(pairs.len());
                for (vr, k) in pairs {
                    self.vr(*vr);
                    self.u8(*k);
                }
                self.array(*a);
            }
            Op::DoStep(s, current, step) => {
                self.u8(18);
                self.slot(*s);
                self.current(*current);
                self.step(*step);
            }
            Op::GetFmuState(s, h) | Op::SetFmuState(s, h) | Op::FreeFmuState(s, h) => {
                self.u8(match op {
                    Op::GetFmuState(..) => 22,
                    Op::SetFmuState(..) => 23,
                    _ => 24,
                });
                self.slot(*s);
                self.handle(*h);
            }
            Op::SerializeFmuState(s, h, offset) => {
                self.u8(25);
                self.slot(*s);
                self.handle(*h);
                match offset {
                    0 => self.u8(0),
                    127 => self.u8(7),
                    -1 => {
                        self.u8(6);
                        self.u8(0);
                    }
                    _ => {
                        self.u8(6);
                        self.u8(1);
                    }
                }
            }
            Op::DeSerializeFmuState(s, k, m, h) => {
                self.u8(26);
                self.slot(*s);
                self.u8(*k);
                self.mutation(*m);
                self.handle(*h);
            }
            Op::SetDebugLogging(s, on, names, a) => {
                self.u8(27);
                self.slot(*s);
                self.u8(if *on { 0 } else { 1 });
                self.u8(names.len() as u8);
                for name in names {
                    match name {
                        CategoryName::Known(k) => {
                            self.u8(0);
                            self.u8(*k);
                        }
                        CategoryName::Unknown => self.u8(7),
                        CategoryName::Empty => self.u8(8),
                        CategoryName::Null => self.u8(9),
                    }
                }
                self.array(*a);
            }
            Op::Status(s, which, kind, null) => {
                self.u8(28);
                self.slot(*s);
                self.u8(*which);
                self.u8(*kind as u8);
                self.u8(if *null { 0 } else { 1 });
            }
            Op::CancelStep(s) => {
                self.u8(30);
                self.slot(*s);
            }
            Op::NotProvided(s, which) => {
                self.u8(31);
                self.slot(*s);
                self.u8(*which);
            }
        }
        true
    }

    /// The bytes written so far.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

/// The bytes that decode to `ops` (calls without a byte form are left out).
pub fn encode(ops: &[Op]) -> Vec<u8> {
    let mut writer = Writer::default();
    for op in ops.iter().take(MAX_OPS) {
        writer.op(op);
    }
    writer.into_bytes()
}
