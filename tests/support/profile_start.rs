//! The motion every profile and speed comparison starts from, in one place so that their
//! figures are of the same steps: `examples/profile_dynamics`, `examples/profile_do_step`,
//! `examples/time_rk4_step` and `benches/dynamics.rs` (whose `fmi2_do_step_1ms` minus
//! `rk4_step` is the fixed cost of a communication step only because both integrate this
//! motion).

use am100ib::robot::{MotorInputs, Vec6};

/// Physical joint angles at the start (rad).
pub const ANGLES: Vec6 = Vec6::new(0.3, -0.4, 0.5, 1.0, -0.7, 0.9);

/// Physical joint speeds at the start (rad/s).
pub const SPEEDS: Vec6 = Vec6::new(0.5, -0.2, 0.3, 1.0, 0.4, -0.8);

/// 0.5 N.m of driving torque on every motor shaft, no friction input.
pub const INPUTS: MotorInputs = MotorInputs {
    drive_torque: Vec6::new(0.5, 0.5, 0.5, 0.5, 0.5, 0.5),
    friction_torque: Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
};

/// Steps between two returns to the start: 20 ms of motion at 1 ms stay far from every hard
/// stop, so that each step is one plain RK4 step (left alone, the arm falls into a stop
/// within the second, and the profile would be of the contact pieces).
pub const STEPS_PER_RESTORE: usize = 20;
