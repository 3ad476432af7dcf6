//! Calls the dynamics in a loop, for profilers: `AM100IB_CODE_PATH=baseline valgrind
//! --tool=callgrind target/release/examples/profile_dynamics` counts instructions per
//! function, repeatably on a busy machine. `STEPS=n` (10 000) and `STEP=h` (1e-4 s) set the
//! number and length of the steps (`STEP=1e-3` matches `examples/profile_do_step`).
//! Valgrind runs only the baseline compilation (see `crates/am100ib/src/cpu.rs`); the AVX2
//! one is measured with criterion (`benches/dynamics.rs`).
use am100ib::robot::{MotorInputs, RobotParams, RobotSystem, Vec6};
use am100ib::sim::{rk4_step, State};

fn main() {
    let system = RobotSystem::new(RobotParams::default());
    let inputs = MotorInputs { drive_torque: Vec6::repeat(0.5), friction_torque: Vec6::zeros() };
    let start = State::at_rest(Vec6::new(0.3, -0.4, 0.5, 1.0, -0.7, 0.9), Vec6::new(0.5, -0.2, 0.3, 1.0, 0.4, -0.8));
    // Back to the start every 20 steps, as in the benchmarks: 2 ms of motion stay far from
    // every hard stop, so each step is one plain RK4 step (left alone, the arm falls into
    // a stop within the second and the profile is of the contact pieces).
    let setting = |name: &str, default: f64| std::env::var(name).ok().and_then(|s| s.parse().ok()).unwrap_or(default);
    let (steps, h) = (setting("STEPS", 10_000.0) as usize, setting("STEP", 1e-4));
    let mut state = start;
    for k in 0..steps {
        if k % 20 == 0 {
            state = start;
        }
        state = rk4_step(&system, std::hint::black_box(&state), &inputs, h).unwrap();
    }
    println!("{:?}", state.q);
}
