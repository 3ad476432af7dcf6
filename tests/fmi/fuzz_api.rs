//! Seeded random-sequence fuzzing of the C API of both FMUs, the robot
//! ([`RobotFmu`]) and the controller ([`ControllerFmu`]), through the one
//! generic harness `tests/support/fuzz_harness.rs` (its invariants are there); both also
//! with model exchange (instances of both types, the 10 model-exchange functions among
//! the calls).
//!
//! - In the test command: [`SHORT_RUN`] sequences of seed [`SEED`] for each of the four
//!   cases (robot, controller, each again with model exchange; seconds, the four tests in
//!   parallel).
//! - Long run (not in the test command): `build/fuzz` (the Reliability table of docs/reliability.md), i.e.
//!   `FUZZ_CALLS=10000000 cargo test --release --test fmi fuzz_api::long_fuzz_run -- --ignored --nocapture`:
//!   four cases one after the other (robot, controller, each again with model exchange),
//!   each up to `FUZZ_CALLS` calls, `FUZZ_ITERATIONS` sequences or `FUZZ_SECONDS` seconds,
//!   whichever comes first; `FUZZ_CASE` (robot, controller, robot-me, controller-me) runs
//!   one, `FUZZ_SEED` picks another seed (default: not the short run's).
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

use crate::fuzz_harness;

use std::time::{Duration, Instant};

use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::robot_fmu::RobotFmu;
use fuzz_harness::{run_sequence, run_sequence_model_exchange, sequence_bytes, Fuzzed, Stats};

const SEED: u64 = 0x00F4_4C00_A100_1B00;
const SHORT_RUN: u64 = 3000;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok().map(|v| v.parse().unwrap_or_else(|_| panic!("{name}={v} is not a number")))
}

/// How far a run goes: whichever limit comes first.
struct Limits {
    sequences: u64,
    calls: Option<u64>,
    time: Option<Duration>,
}

/// Run `run` on the sequences of `seed` up to `limits`; the counters and the elapsed time.
fn fuzz_with<M: Fuzzed>(seed: u64, limits: &Limits, run: fn(&[u8]) -> Stats) -> (Stats, Duration) {
    let start = Instant::now();
    let mut total = Stats::default();
    for i in 0..limits.sequences {
        let bytes = sequence_bytes(seed, i);
        let stats = std::panic::catch_unwind(|| run(&bytes)).unwrap_or_else(|e| {
            let msg = e.downcast_ref::<String>().cloned().unwrap_or_default();
            panic!(
                "{}: sequence {i} of seed {seed:#x} failed (rerun: FUZZ_SEED={seed} and index {i}):\n{msg}",
                M::MODEL_IDENTIFIER
            )
        });
        total.add(&stats);
        if limits.time.is_some_and(|l| start.elapsed() >= l) || limits.calls.is_some_and(|c| total.calls >= c) {
            break;
        }
    }
    (total, start.elapsed())
}

/// The short seeded run for `M`, with its checks.
fn short_run<M: Fuzzed>() {
    short_run_with::<M>(run_sequence::<M>, true);
}

/// `discards`: whether the run must meet `fmi2Discard` (the controller discards only a
/// status query of a co-simulation instance, rare among the calls of a model-exchange run).
fn short_run_with<M: Fuzzed>(run: fn(&[u8]) -> Stats, discards: bool) {
    let limits = Limits { sequences: SHORT_RUN, calls: None, time: None };
    let (stats, took) = fuzz_with::<M>(env_u64("FUZZ_SEED").unwrap_or(SEED), &limits, run);
    println!("{}: {stats:?} in {took:?}", M::MODEL_IDENTIFIER);
    assert_eq!(stats.sequences, SHORT_RUN);
    // The run reached every kind of outcome.
    assert!(stats.ok > 0 && stats.error > 0 && (stats.discard > 0 || !discards), "{stats:?}");
    assert!(stats.instantiated > 0 && stats.instantiate_refused > 0 && stats.resets_checked > 0, "{stats:?}");
    // A model with String variables (the controller's trajectory.program) had them set.
    let has_strings = M::variables().iter().any(|v| v.var_type == fmi2_export::variables::VarType::String);
    assert!(stats.strings_set > 0 || !has_strings, "{stats:?}");
}

#[test]
fn seeded_random_call_sequences_never_crash_and_leave_instances_usable() {
    short_run::<RobotFmu>();
}

#[test]
fn seeded_random_call_sequences_never_crash_the_controller_and_leave_it_usable() {
    short_run::<ControllerFmu>();
}

#[test]
fn seeded_random_call_sequences_with_model_exchange_never_crash_the_robot_and_leave_it_usable() {
    short_run_with::<RobotFmu>(run_sequence_model_exchange::<RobotFmu>, true);
}

#[test]
fn seeded_random_call_sequences_with_model_exchange_never_crash_the_controller_and_leave_it_usable() {
    short_run_with::<ControllerFmu>(run_sequence_model_exchange::<ControllerFmu>, false);
}

/// Seed of the long run unless `FUZZ_SEED` says: not the short run's.
const LONG_SEED: u64 = SEED ^ 0xFFFF;

fn long_run_with<M: Fuzzed>(run: fn(&[u8]) -> Stats, what: &str) {
    let limits = Limits {
        sequences: env_u64("FUZZ_ITERATIONS").unwrap_or(u64::MAX),
        calls: Some(env_u64("FUZZ_CALLS").unwrap_or(10_000_000)),
        time: env_u64("FUZZ_SECONDS").map(Duration::from_secs),
    };
    let seed = env_u64("FUZZ_SEED").unwrap_or(LONG_SEED);
    let (stats, took) = fuzz_with::<M>(seed, &limits, run);
    println!(
        "long fuzz run of {}{what}: seed {seed:#x}, {} sequences, {} calls in {:.1} s, no failure: {stats:?}",
        M::MODEL_IDENTIFIER,
        stats.sequences,
        stats.calls,
        took.as_secs_f64()
    );
    assert!(stats.ok > 0 && stats.error > 0 && stats.resets_checked > 0, "{stats:?}");
}

/// The long run's cases, by their `FUZZ_CASE` names.
const LONG_CASES: [(&str, fn()); 4] = [
    ("robot", || long_run_with::<RobotFmu>(run_sequence::<RobotFmu>, "")),
    ("controller", || long_run_with::<ControllerFmu>(run_sequence::<ControllerFmu>, "")),
    ("robot-me", || long_run_with::<RobotFmu>(run_sequence_model_exchange::<RobotFmu>, " (with model exchange)")),
    ("controller-me", || {
        long_run_with::<ControllerFmu>(run_sequence_model_exchange::<ControllerFmu>, " (with model exchange)")
    }),
];

#[test]
#[ignore = "long run (build/fuzz): FUZZ_CALLS / FUZZ_ITERATIONS / FUZZ_SECONDS, FUZZ_CASE"]
fn long_fuzz_run() {
    let only = std::env::var("FUZZ_CASE").ok();
    if let Some(name) = &only {
        assert!(LONG_CASES.iter().any(|c| c.0 == name), "FUZZ_CASE={name} is none of {:?}", LONG_CASES.map(|c| c.0));
    }
    for (name, run) in LONG_CASES {
        if only.as_deref().is_none_or(|o| o == name) {
            run();
        }
    }
}
