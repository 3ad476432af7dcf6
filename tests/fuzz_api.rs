//! Seeded random-sequence fuzzing of the C API of both FMUs, the robot
//! ([`RobotFmu`]) and the controller ([`ControllerFmu`]), through the one
//! generic harness `tests/fuzz_harness/` (its invariants are there).
//!
//! - In the test command: [`SHORT_RUN`] sequences of seed [`SEED`] per model
//!   (seconds; the two tests run in parallel).
//! - Long run (not in the test command):
//!   `FUZZ_ITERATIONS=1000000 FUZZ_SECONDS=600 cargo test --release --test fuzz_api -- --ignored --nocapture`
//!   (both models, one after the other, each with those limits)
//!   (stops at whichever limit comes first; `FUZZ_SEED` picks another seed).
//!   The coverage-guided equivalent is the cargo-fuzz target in `fuzz/`.
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

mod fmi_host;
mod fuzz_harness;

use std::time::{Duration, Instant};

use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::fmu::RobotFmu;
use fuzz_harness::{run_sequence, sequence_bytes, Fuzzed, Stats};

const SEED: u64 = 0x00F4_4C00_A100_1B00;
const SHORT_RUN: u64 = 3000;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok().map(|v| v.parse().unwrap_or_else(|_| panic!("{name}={v} is not a number")))
}

/// Run up to `n` sequences (or until `limit`); the counters and the elapsed time.
fn fuzz<M: Fuzzed>(seed: u64, n: u64, limit: Option<Duration>) -> (Stats, Duration) {
    let start = Instant::now();
    let mut total = Stats::default();
    for i in 0..n {
        let bytes = sequence_bytes(seed, i);
        let stats = std::panic::catch_unwind(|| run_sequence::<M>(&bytes)).unwrap_or_else(|e| {
            let msg = e.downcast_ref::<String>().cloned().unwrap_or_default();
            panic!(
                "{}: sequence {i} of seed {seed:#x} failed (rerun: FUZZ_SEED={seed} and index {i}):\n{msg}",
                M::MODEL_IDENTIFIER
            )
        });
        total.add(&stats);
        if limit.is_some_and(|l| start.elapsed() >= l) {
            break;
        }
    }
    (total, start.elapsed())
}

/// The short seeded run for `M`, with its checks.
fn short_run<M: Fuzzed>() {
    let (stats, took) = fuzz::<M>(env_u64("FUZZ_SEED").unwrap_or(SEED), SHORT_RUN, None);
    println!("{}: {stats:?} in {took:?}", M::MODEL_IDENTIFIER);
    assert_eq!(stats.sequences, SHORT_RUN);
    // The run reached every kind of outcome.
    assert!(stats.ok > 0 && stats.error > 0 && stats.discard > 0, "{stats:?}");
    assert!(stats.instantiated > 0 && stats.instantiate_refused > 0 && stats.resets_checked > 0, "{stats:?}");
}

#[test]
fn seeded_random_call_sequences_never_crash_and_leave_instances_usable() {
    short_run::<RobotFmu>();
}

#[test]
fn seeded_random_call_sequences_never_crash_the_controller_and_leave_it_usable() {
    short_run::<ControllerFmu>();
}

fn long_run<M: Fuzzed>() {
    let n = env_u64("FUZZ_ITERATIONS").unwrap_or(1_000_000);
    let limit = env_u64("FUZZ_SECONDS").map(Duration::from_secs);
    let seed = env_u64("FUZZ_SEED").unwrap_or(SEED ^ 0xFFFF);
    let (stats, took) = fuzz::<M>(seed, n, limit);
    println!(
        "long fuzz run of {}: seed {seed:#x}, {} sequences, {} calls in {:.1} s: {stats:?}",
        M::MODEL_IDENTIFIER,
        stats.sequences,
        stats.calls,
        took.as_secs_f64()
    );
}

#[test]
#[ignore = "long run: FUZZ_ITERATIONS / FUZZ_SECONDS"]
fn long_fuzz_run() {
    long_run::<RobotFmu>();
    long_run::<ControllerFmu>();
}
