//! Times `rk4_step` for comparing two builds of the hot path: 20 steps of 1 ms from the
//! profile's start (`examples/profile_dynamics`), the best of `ROUNDS` (20 000) rounds, in
//! ns per step. Run the two builds' binaries alternately, several times each, and compare the
//! best times; on a shared machine one run of each ranks nothing. The code's layout alone
//! moves this figure by 7-12 % (`PERFORMANCE.md`), so a change is worth keeping only if it
//! also wins in builds laid out differently (e.g. `RUSTFLAGS="-C
//! llvm-args=-align-all-functions=6"`) or cuts instructions under callgrind.
use am100ib::robot::{MotorInputs, RobotParams, RobotSystem, Vec6};
use am100ib::sim::{rk4_step, State};
use std::time::Instant;

fn main() {
    let rounds = std::env::var("ROUNDS").ok().and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let system = RobotSystem::new(RobotParams::default());
    let inputs = MotorInputs { drive_torque: Vec6::repeat(0.5), friction_torque: Vec6::zeros() };
    let start = State::at_rest(Vec6::new(0.3, -0.4, 0.5, 1.0, -0.7, 0.9), Vec6::new(0.5, -0.2, 0.3, 1.0, 0.4, -0.8));
    let mut best = f64::INFINITY;
    let mut end = start;
    for _ in 0..rounds {
        let mut state = start;
        let t0 = Instant::now();
        for _ in 0..20 {
            state = rk4_step(&system, std::hint::black_box(&state), &inputs, 1e-3)
                .expect("the inertia is positive definite");
        }
        best = best.min(t0.elapsed().as_secs_f64() / 20.0);
        end = state;
    }
    // The end state, so that two builds can be checked to compute the same motion.
    println!("{:.1} ns per rk4_step (q1 after 20 ms: {:e} rad)", best * 1e9, end.q[0]);
}
