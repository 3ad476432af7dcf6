//! Test only, never packaged: the robot model with the injected panic of
//! `tests/support/conformance/faulty.rs`, exported as an FMU library. `build/linux64` and
//! `build/win64` build it with the shipped toolchains (zig's linker and glibc 2.17, MinGW),
//! and `tests/c_host.rs` walks the conformance matrix's `Fatal` column on it: a panic in
//! the model must end in `fmi2Fatal`, unwound and caught at the C boundary, not in an abort.

#[path = "../../../tests/support/conformance/faulty.rs"]
#[allow(dead_code)] // the accessors serve the tests' model-exchange wrapper
mod faulty;

use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2_export::FmuModel;

impl faulty::FaultInput for RobotFmu {
    /// drive[2].friction: the robot's conformance `Subject::real_input()`
    /// (`tests/support/conformance/subjects.rs`), on which the walker arms the fault.
    fn fault_input() -> u32 {
        RobotFmu::variables()
            .into_iter()
            .find(|v| v.name == "drive[2].friction")
            .expect("the robot has drive[2].friction")
            .value_reference
    }
}

fmi2_export::export_fmi2!(faulty::Faulty<RobotFmu>);
