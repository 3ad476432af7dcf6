//! Calls the dynamics in a loop, for profilers: `AM100IB_CODE_PATH=baseline valgrind
//! --tool=callgrind target/release/examples/profile_dynamics` counts instructions per
//! function, repeatably on a busy machine. `STEPS=n` (10 000) and `STEP=h` (1e-4 s) set the
//! number and length of the steps (`STEP=1e-3` matches `examples/profile_do_step`).
//! Valgrind runs only the baseline compilation (see `crates/am100ib/src/cpu.rs`); the AVX2
//! one is measured with criterion (`benches/dynamics.rs`).
use am100ib::robot::{RobotParams, RobotSystem};
use am100ib::sim::{rk4_step, State};

#[path = "../tests/support/profile_start.rs"]
mod profile_start;
use profile_start::{ANGLES, INPUTS, SPEEDS, STEPS_PER_RESTORE};

fn main() {
    let system = RobotSystem::new(RobotParams::default());
    let start = State::at_rest(ANGLES, SPEEDS);
    let setting = |name: &str, default: f64| std::env::var(name).ok().and_then(|s| s.parse().ok()).unwrap_or(default);
    let (steps, h) = (setting("STEPS", 10_000.0) as usize, setting("STEP", 1e-4));
    let mut state = start;
    for k in 0..steps {
        if k % STEPS_PER_RESTORE == 0 {
            state = start;
        }
        state = rk4_step(&system, std::hint::black_box(&state), &INPUTS, h).unwrap();
    }
    println!("{:?}", state.q);
}
