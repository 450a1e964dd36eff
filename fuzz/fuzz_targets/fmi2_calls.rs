//! Fuzzes the FMI 2.0 C API of the three FMUs: the input bytes decode into a
//! sequence of calls (see `harness/ops.rs`), run on fresh instances and
//! checked after every call against the reference state machine
//! (`harness/driver.rs`). A finding panics, which libFuzzer reports as a crash.
#![no_main]

#[path = "../harness/mod.rs"]
mod harness;

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;
use std::time::Duration;

/// The models' GUIDs and variables, read once per process (immutable after).
static MODELS: OnceLock<harness::Models> = OnceLock::new();

/// Longest one call may take under AddressSanitizer and debug assertions
/// (a few times slower than the release build, whose limit is 2 s).
const PER_CALL: Duration = Duration::from_secs(10);

fuzz_target!(|data: &[u8]| {
    let models = MODELS.get_or_init(harness::Models::load);
    if let Err(finding) = harness::run_bytes(models, data, PER_CALL) {
        panic!("finding: {finding}");
    }
});
