//! Times `rk4_step` for comparing two builds of the hot path: 20 steps of 1 ms from the
//! profiles' start (`tests/support/profile_start.rs`), the best of `ROUNDS` (20 000) rounds, in
//! ns per step. Run the two builds' binaries alternately, several times each, and compare the
//! best times; on a shared machine one run of each ranks nothing. The code's layout alone
//! moves this figure by 7-12 % (`PERFORMANCE.md`), so a change is worth keeping only if it
//! also wins in builds laid out differently (e.g. `RUSTFLAGS="-C
//! llvm-args=-align-all-functions=6"`) or cuts instructions under callgrind.
use am100ib::robot::{RobotParams, RobotSystem};
use am100ib::sim::{rk4_step, State};
use std::time::Instant;

#[path = "../tests/support/profile_start.rs"]
mod profile_start;
use profile_start::{ANGLES, INPUTS, SPEEDS, STEPS_PER_RESTORE};

fn main() {
    let rounds = std::env::var("ROUNDS").ok().and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let system = RobotSystem::new(RobotParams::default());
    let start = State::at_rest(ANGLES, SPEEDS);
    let mut best = f64::INFINITY;
    let mut end = start;
    for _ in 0..rounds {
        let mut state = start;
        let t0 = Instant::now();
        for _ in 0..STEPS_PER_RESTORE {
            state = rk4_step(&system, std::hint::black_box(&state), &INPUTS, 1e-3)
                .expect("the inertia is positive definite");
        }
        best = best.min(t0.elapsed().as_secs_f64() / STEPS_PER_RESTORE as f64);
        end = state;
    }
    // The end state, so that two builds can be checked to compute the same motion.
    println!("{:.1} ns per rk4_step (q1 after 20 ms: {:e} rad)", best * 1e9, end.q[0]);
}
