//! The drive train of each joint: servo motor, friction and gear.
//!
//! Everything is on the motor shaft, as in the paper: the driving torque and the
//! paper's friction input are added algebraically, the internal friction model
//! opposes the motor speed, and the gear multiplies the net torque by N:
//!
//! `tau_joint = N * (tau_drive + tau_friction_input - friction(N * v))`
//!
//! The rotor inertia is handled as the reflected armature `N^2 Jm` in the forward
//! dynamics. `v` is physical: the J3 motor turns the physical J3 axis (the J3 note,
//! `robot/joints.rs`).

use super::motor_inputs::MotorInputs;
use super::params::{DriveParams, RobotParams};
use super::{Vec6, N_JOINTS};

/// The internal friction torque on a motor shaft (N.m), opposing `motor_speed` (rad/s):
/// viscous plus Coulomb, the Coulomb part smoothed as `coulomb * tanh(speed / coulomb_speed)`
/// so that it is differentiable at zero speed and the integrator can step through it.
/// The smoothing lets a shaft creep under a load below the Coulomb level (no true
/// stiction); `coulomb_speed` sets how fast it reaches the full Coulomb torque.
#[inline]
pub fn internal_friction(d: &DriveParams, motor_speed: f64) -> f64 {
    internal_frictions(&[*d], &[motor_speed])[0]
}

/// [`internal_friction`] of several shafts at once (the `tanh` evaluated for all lanes
/// together, see [`crate::math`]).
#[inline(always)]
pub fn internal_frictions<const N: usize>(drives: &[DriveParams; N], motor_speeds: &[f64; N]) -> [f64; N] {
    let relative_speeds: [f64; N] = std::array::from_fn(|i| motor_speeds[i] / drives[i].coulomb_speed);
    let smoothing = crate::math::tanh(&relative_speeds);
    std::array::from_fn(|i| drives[i].viscous * motor_speeds[i] + drives[i].coulomb * smoothing[i])
}

/// Motor-side quantities of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveState {
    /// Motor shaft speeds `N v` (rad/s).
    pub motor_speed: Vec6,
    /// Internal friction torque on each motor shaft (N.m).
    pub friction: Vec6,
    /// Net torque through each gear on the physical joint axis, before the rotor's
    /// own inertia: `N (drive + friction input - friction)` (N.m).
    pub joint_torque: Vec6,
}

/// Evaluate the drive train at physical joint speeds `v`.
#[inline(always)]
pub fn drive_state(params: &RobotParams, v: &Vec6, inputs: &MotorInputs) -> DriveState {
    let motor_speed: [f64; N_JOINTS] = std::array::from_fn(|i| params.drives[i].ratio * v[i]);
    let friction = internal_frictions(&params.drives, &motor_speed);
    let joint_torque = Vec6::from_fn(|i, _| {
        params.drives[i].ratio * (inputs.drive_torque[i] + inputs.friction_torque[i] - friction[i])
    });
    DriveState { motor_speed: Vec6::from(motor_speed), friction: Vec6::from(friction), joint_torque }
}
