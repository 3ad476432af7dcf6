//! Seeded random-sequence fuzzing of the robot FMU's C API (the harness and
//! its invariants: `tests/fuzz_harness/`).
//!
//! - In the test command: [`SHORT_RUN`] sequences of seed [`SEED`] (seconds).
//! - Long run (not in the test command):
//!   `FUZZ_ITERATIONS=1000000 FUZZ_SECONDS=600 cargo test --release --test fuzz_api -- --ignored --nocapture`
//!   (stops at whichever limit comes first; `FUZZ_SEED` picks another seed).
//!   The coverage-guided equivalent is the cargo-fuzz target in `fuzz/`.
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

mod fmi_host;
mod fuzz_harness;

use std::time::{Duration, Instant};

use fuzz_harness::{run_sequence, sequence_bytes, Stats};

const SEED: u64 = 0x00F4_4C00_A100_1B00;
const SHORT_RUN: u64 = 3000;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok().map(|v| v.parse().unwrap_or_else(|_| panic!("{name}={v} is not a number")))
}

/// Run up to `n` sequences (or until `limit`); the counters and the elapsed time.
fn fuzz(seed: u64, n: u64, limit: Option<Duration>) -> (Stats, Duration) {
    let start = Instant::now();
    let mut total = Stats::default();
    for i in 0..n {
        let bytes = sequence_bytes(seed, i);
        let stats = std::panic::catch_unwind(|| run_sequence(&bytes)).unwrap_or_else(|e| {
            let msg = e.downcast_ref::<String>().cloned().unwrap_or_default();
            panic!("sequence {i} of seed {seed:#x} failed (rerun: FUZZ_SEED={seed} and index {i}):\n{msg}")
        });
        total.add(&stats);
        if limit.is_some_and(|l| start.elapsed() >= l) {
            break;
        }
    }
    (total, start.elapsed())
}

#[test]
fn seeded_random_call_sequences_never_crash_and_leave_instances_usable() {
    let (stats, took) = fuzz(env_u64("FUZZ_SEED").unwrap_or(SEED), SHORT_RUN, None);
    println!("{stats:?} in {took:?}");
    assert_eq!(stats.sequences, SHORT_RUN);
    // The run reached every kind of outcome.
    assert!(stats.ok > 0 && stats.error > 0 && stats.discard > 0, "{stats:?}");
    assert!(stats.instantiated > 0 && stats.instantiate_refused > 0 && stats.resets_checked > 0, "{stats:?}");
}

#[test]
#[ignore = "long run: FUZZ_ITERATIONS / FUZZ_SECONDS"]
fn long_fuzz_run() {
    let n = env_u64("FUZZ_ITERATIONS").unwrap_or(1_000_000);
    let limit = env_u64("FUZZ_SECONDS").map(Duration::from_secs);
    let seed = env_u64("FUZZ_SEED").unwrap_or(SEED ^ 0xFFFF);
    let (stats, took) = fuzz(seed, n, limit);
    println!("long fuzz run: seed {seed:#x}, {} sequences, {} calls in {:.1} s: {stats:?}", stats.sequences, stats.calls, took.as_secs_f64());
}
