//! The torques a model is given on the six motor shafts: the drive's and the paper's
//! friction input. A file of its own because both the drive train ([`super::drive`]) and the
//! actuator limits ([`super::actuator`]) take them.

use super::Vec6;

/// Torques applied on the six motor shafts (N.m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorInputs {
    /// Driving torque of each servo.
    pub drive_torque: Vec6,
    /// The paper's friction input, added algebraically to the driving torque (so a
    /// friction that opposes the motion is given with the sign opposite to the speed).
    pub friction_torque: Vec6,
}

impl MotorInputs {
    /// No torque on any motor.
    pub const ZERO: MotorInputs = MotorInputs {
        drive_torque: Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        friction_torque: Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };
}
