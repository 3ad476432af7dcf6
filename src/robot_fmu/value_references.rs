//! The robot FMU's value references, grouped by kind, `base + i` for the element named `[i]`,
//! `i = 1..6` (the code's [`element`](crate::shared_variables::element)`(base, i - 1)`):
//!
//! | vr | variables |
//! |---|---|
//! | 0 | `time` |
//! | 101.., 111.. | inputs `drive[i].torque`, `drive[i].friction` |
//! | 121.. | `drive[i].saturated` (Boolean) |
//! | 201.., 211.., 221.., 231.. | `joint[i].angle`, `.speed`, `.acceleration`, `.torque` |
//! | 301.., 311.., 321.., 331.. | `motor[i].torque`, `.angle`, `.speed`, `.power` |
//! | 341.., 351.., 361.. | `motor[i].current`, `.voltage`, `.electricalPower` |
//! | 400..408 | `tcp.x/y/z`, `tcp.w/p/r`, `tcp.vx/vy/vz` |
//! | 500..506 | energies |
//! | 510, 511, 512, 515, 516 | model exchange: `der(...)` of the energy integrals 500, 501, 502, 505, 506 ([`DERIVATIVE_OFFSET`]) |
//! | 1000 + k | row k of [`parameter_table`](am100ib::robot::parameter_table) (`drive[i].peakTorque` among them), declared by [`crate::parameters`] (the controller FMU declares them too) |
//! | 2000, 2001, 2002 | `solver.step`, `hardStops.enabled`, `hardStops.eventIndicators` |
//! | 2011.., 2021.. | `joint[i].initialAngle`, `.initialSpeed` |
//!
//! `time`, `drive[i].torque`, `joint[i].angle` and `joint[i].speed` are the controller
//! FMU's too ([`crate::shared_variables`]).

pub use crate::shared_variables::{VR_DRIVE_TORQUE, VR_JOINT_ANGLE, VR_JOINT_SPEED, VR_TIME};

pub const VR_DRIVE_FRICTION: u32 = 110;
pub const VR_DRIVE_SATURATED: u32 = 120;
pub const VR_JOINT_ACCELERATION: u32 = 220;
pub const VR_JOINT_TORQUE: u32 = 230;
pub const VR_MOTOR_TORQUE: u32 = 300;
pub const VR_MOTOR_ANGLE: u32 = 310;
pub const VR_MOTOR_SPEED: u32 = 320;
pub const VR_MOTOR_POWER: u32 = 330;
pub const VR_MOTOR_CURRENT: u32 = 340;
pub const VR_MOTOR_VOLTAGE: u32 = 350;
pub const VR_MOTOR_ELECTRICAL_POWER: u32 = 360;
pub const VR_TCP: u32 = 400;
pub const VR_ENERGY: u32 = 500;
/// The derivative `der(x)` of an integral output `x` (a continuous state in model exchange)
/// is at the value reference of `x` plus this.
pub const DERIVATIVE_OFFSET: u32 = 10;
pub const VR_SOLVER_STEP: u32 = 2000;
pub const VR_EVENT_INDICATORS: u32 = 2002;
pub const VR_INITIAL_ANGLE: u32 = 2010;
pub const VR_INITIAL_SPEED: u32 = 2020;
