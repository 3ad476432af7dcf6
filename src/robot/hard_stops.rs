//! Hard stops at the joint limits: a stiff spring-damper past each limit.
//!
//! Limits are in controller angles (J3 relative to the horizontal), so the J3 stop
//! acts on `J3 = theta3 - theta2` and its torque reaches both physical axes (see
//! [`controller_forces_to_physical`]). The damper acts only while a joint is past its
//! limit, and the stop only ever pushes back: it never pulls a joint that is leaving
//! the stop (the torque is clamped at zero), so it stores no energy once released.
//! The damping ramps in over the first [`DAMPING_RAMP`] of penetration: a joint that
//! reaches a stop at speed would otherwise meet a jump in torque (`damping * speed`),
//! which costs RK4 its order at every contact.

use super::joints::{controller_forces_to_physical, physical_to_controller};
use super::params::{JointLimits, RobotParams};
use super::{Vec6, N_JOINTS};

/// Penetration (rad) over which the stop damping ramps in linearly: 0.5 mrad (0.03 deg),
/// a small fraction of the ~2 mrad a stop yields under the full static load of J2.
pub const DAMPING_RAMP: f64 = 5e-4;

/// Torque of one stop on its controller coordinate (N.m), from the controller angle
/// `j` (rad) and speed `jd` (rad/s).
#[inline(always)]
pub fn stop_torque(lim: &JointLimits, j: f64, jd: f64) -> f64 {
    let damping = |depth: f64| lim.stop_damping * (depth / DAMPING_RAMP).min(1.0) * jd;
    if j > lim.upper {
        let depth = j - lim.upper;
        (-lim.stop_stiffness * depth - damping(depth)).min(0.0)
    } else if j < lim.lower {
        let depth = lim.lower - j;
        (lim.stop_stiffness * depth - damping(depth)).max(0.0)
    } else {
        0.0
    }
}

/// Generalized stop torques on the physical joint axes (N.m); zero when the hard stops
/// are off. Takes physical angles and speeds.
#[inline(always)]
pub fn stop_torques(params: &RobotParams, theta: &Vec6, theta_dot: &Vec6) -> Vec6 {
    if !params.hard_stops {
        return Vec6::zeros();
    }
    let j = physical_to_controller(theta);
    let jd = physical_to_controller(theta_dot);
    // A plain loop: `Vec6::from_fn` with this closure stayed a call to a function compiled
    // for the baseline, outside the AVX2 compilation (seen in the disassembly).
    let mut on_controller = Vec6::zeros();
    for i in 0..N_JOINTS {
        on_controller[i] = stop_torque(&params.limits[i], j[i], jd[i]);
    }
    controller_forces_to_physical(&on_controller)
}

/// Elastic energy stored in the stop springs (J), physical angles.
pub fn stop_energy(params: &RobotParams, theta: &Vec6) -> f64 {
    if !params.hard_stops {
        return 0.0;
    }
    let j = physical_to_controller(theta);
    (0..N_JOINTS)
        .map(|i| {
            let lim = &params.limits[i];
            let past = (j[i] - lim.upper).max(0.0) + (lim.lower - j[i]).max(0.0);
            0.5 * lim.stop_stiffness * past * past
        })
        .sum()
}
