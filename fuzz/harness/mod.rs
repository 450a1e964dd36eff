//! The harness of the FMI 2.0 C API shared by the fuzzer (`fuzz/`, libFuzzer
//! on nightly) and the stable tests (`tests/fmi2_fuzz_corpus.rs`,
//! `tests/fmi2_state_machine.rs`), included by each with `#[path]`:
//!
//! - [`models`]: the GUIDs and variables of the three models;
//! - [`reference`]: the FMI 2.0 co-simulation state machine, from the standard;
//! - [`ops`]: calls in symbolic form, and the decoder of fuzzer bytes into them;
//! - [`blob`]: serialized FMU states, altered on purpose;
//! - [`driver`]: runs calls through the exported `fmi2*` functions and checks
//!   each against the reference.
#![allow(dead_code, unused_imports)]

pub mod blob;
pub mod driver;
pub mod models;
pub mod ops;
pub mod reference;

pub use driver::{Finding, Harness, Stats};
pub use models::{ModelKind, Models};
pub use ops::{Op, decode};

use std::time::Duration;

/// Simulated time one fuzzer input may step, s (so that an input runs in
/// milliseconds under AddressSanitizer).
pub const FUZZ_BUDGET_S: f64 = 0.2;

/// Runs the calls that `bytes` decode to on fresh instances, as the fuzzer
/// does (at most [`FUZZ_BUDGET_S`] stepped).
pub fn run_bytes(models: &Models, bytes: &[u8], per_call: Duration) -> Result<Stats, Finding> {
    Harness::run_budgeted(models, per_call, FUZZ_BUDGET_S, &decode(bytes))
}
