//! The drive train of each joint: servo motor, friction and gear.
//!
//! Everything is on the motor shaft, as in the paper: the driving torque and the
//! paper's friction input are added algebraically, the internal friction model
//! opposes the motor speed, and the gear multiplies the net torque by N:
//!
//! `tau_joint = N * (tau_drive + tau_friction_input - friction(N * theta_dot))`
//!
//! The rotor inertia is handled as the reflected armature `N^2 Jm` in the forward
//! dynamics. The J3 motor drives the physical J3 axis (`theta3 = J2 + J3`).

use super::params::{DriveParams, RobotParams};
use super::{Vec6, N_JOINTS};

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
    pub const ZERO: MotorInputs = MotorInputs { drive_torque: Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), friction_torque: Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0) };
}

/// The internal friction torque on a motor shaft (N.m), opposing `motor_speed` (rad/s):
/// viscous plus Coulomb, the Coulomb part smoothed as `coulomb * tanh(speed / coulomb_speed)`
/// so that it is differentiable at zero speed and the integrator can step through it.
/// The smoothing lets a shaft creep under a load below the Coulomb level (no true
/// stiction); `coulomb_speed` sets how fast it reaches the full Coulomb torque.
#[inline]
pub fn internal_friction(d: &DriveParams, motor_speed: f64) -> f64 {
    d.viscous * motor_speed + d.coulomb * (motor_speed / d.coulomb_speed).tanh()
}

/// Motor-side quantities of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveState {
    /// Motor shaft speeds `N theta_dot` (rad/s).
    pub motor_speed: Vec6,
    /// Internal friction torque on each motor shaft (N.m).
    pub friction: Vec6,
    /// Net torque through each gear on the physical joint axis, before the rotor's
    /// own inertia: `N (drive + friction input - friction)` (N.m).
    pub joint_torque: Vec6,
}

/// Evaluate the drive train at physical joint speeds `theta_dot`.
#[inline]
pub fn drive_state(params: &RobotParams, theta_dot: &Vec6, inputs: &MotorInputs) -> DriveState {
    let mut s = DriveState { motor_speed: Vec6::zeros(), friction: Vec6::zeros(), joint_torque: Vec6::zeros() };
    for i in 0..N_JOINTS {
        let d = &params.drives[i];
        let speed = d.ratio * theta_dot[i];
        let friction = internal_friction(d, speed);
        s.motor_speed[i] = speed;
        s.friction[i] = friction;
        s.joint_torque[i] = d.ratio * (inputs.drive_torque[i] + inputs.friction_torque[i] - friction);
    }
    s
}
