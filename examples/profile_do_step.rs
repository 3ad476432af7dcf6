//! Calls the robot FMU's `fmi2DoStep` (1 ms, one RK4 step) in a loop through the generic C
//! API, for profilers: `AM100IB_CODE_PATH=baseline valgrind --tool=callgrind
//! target/release/examples/profile_do_step`; `STEPS=n` sets the number of steps (10 000).
//! Every 20 steps the start is restored with `fmi2SetFMUstate`, as in the benchmarks. The
//! difference between two runs (`STEPS=20000` and `STEPS=10000`) is the cost of 10 000
//! doSteps and 500 restores; against `rk4_step` at the same 1 ms step it is the cost of a
//! communication step beyond the integration (PERFORMANCE.md).
use am100ib::robot::{physical_to_controller, Vec6};
use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2_export::types::fmi2Status::fmi2OK;

// The FMI host, of which this binary uses a part; tests/fmi uses all of it (and reports what is dead).
#[path = "../tests/support/fmi_host.rs"]
#[allow(dead_code)]
mod fmi_host;
#[path = "../tests/support/profile_start.rs"]
mod profile_start;
use fmi_host::{vr_of, Fmu};
use profile_start::{ANGLES, INPUTS, SPEEDS, STEPS_PER_RESTORE};

fn main() {
    let fmu = Fmu::<RobotFmu>::new("profile");
    let axes =
        |name: &str| (1..=6).map(|i| vr_of::<RobotFmu>(&name.replace("{i}", &i.to_string()))).collect::<Vec<_>>();
    let values = |v: Vec6| v.iter().copied().collect::<Vec<f64>>();
    assert_eq!(fmu.set_real(&axes("joint[{i}].initialAngle"), &values(physical_to_controller(&ANGLES))), fmi2OK);
    assert_eq!(fmu.set_real(&axes("joint[{i}].initialSpeed"), &values(physical_to_controller(&SPEEDS))), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set_real(&axes("drive[{i}].torque"), &values(INPUTS.drive_torque)), fmi2OK);
    let saved = fmu.snapshot();
    let steps: usize = std::env::var("STEPS").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000);
    for k in 0..steps {
        if k % STEPS_PER_RESTORE == 0 {
            assert_eq!(fmu.set_state(saved), fmi2OK);
        }
        assert_eq!(fmu.advance(1e-3), fmi2OK);
    }
    println!("{}", fmu.time());
}
