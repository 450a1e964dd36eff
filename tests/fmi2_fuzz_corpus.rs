//! Replays the fuzzer's committed corpus (`fuzz/corpus/fmi2_calls/`, minimised
//! by `cargo fuzz cmin`) on stable Rust, through the same harness and with
//! the same budget as the libFuzzer target: every input must run without a
//! finding (see `fuzz/harness/driver.rs` for what is checked after each call),
//! with each call done within 2 s.

#[path = "../fuzz/harness/mod.rs"]
mod harness;

use std::path::Path;
use std::time::Duration;

#[test]
fn every_corpus_input_replays_without_a_finding() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/fmi2_calls");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .collect();
    files.sort();
    let models = harness::Models::load();
    let mut calls = 0;
    let mut findings = Vec::new();
    for file in &files {
        let bytes = std::fs::read(file).unwrap();
        match harness::run_bytes(&models, &bytes, Duration::from_secs(2)) {
            Ok(stats) => calls += stats.calls,
            Err(finding) => findings.push(format!("{}: {finding}", file.display())),
        }
    }
    println!("{} corpus inputs, {calls} FMI calls", files.len());
    assert!(findings.is_empty(), "{}", findings.join("\n"));
    // The corpus is there (a missing one would make this test pass on nothing).
    assert!(
        files.len() >= 50,
        "only {} corpus inputs in {}",
        files.len(),
        dir.display()
    );
}
