//! Inverse dynamics of the arm: the recursive Newton-Euler algorithm in link frames.
//!
//! Forward pass: velocities and accelerations from the base out (gravity enters as an
//! upward acceleration of the base). Backward pass: forces and moments from the flange
//! in, each joint's torque being the moment about its axis. Rotor inertia is not part
//! of the arm: see [`crate::robot::forward_dynamics`] for the drive side.
//!
//! Joint axes are coordinate axes of the link frames, so "axis times rate" is one
//! component and the joint rotations are [`AxisRotation`](super::joints::AxisRotation)s.

use super::joints::JOINT_AXES;
use super::dynamics::{DynamicModel, JointRotations};
use super::unroll::unroll;
use super::{Vec3, Vec6, N_JOINTS};

/// Torques on the six physical joint axes (N.m) that move the arm (links and payload)
/// with physical speeds `qd` and accelerations `qdd` at the angles whose rotations are
/// `rot`, under `gravity` (WORLD, m/s2; pass zero for the inertial part alone).
#[inline(always)]
pub fn rnea(model: &DynamicModel, rot: &JointRotations, qd: &Vec6, qdd: &Vec6, gravity: &Vec3) -> Vec6 {
    let mut force = [Vec3::zeros(); N_JOINTS];
    let mut moment = [Vec3::zeros(); N_JOINTS];
    let mut w = Vec3::zeros();
    let mut wd = Vec3::zeros();
    let mut vd = -gravity;
    unroll!(i in [0, 1, 2, 3, 4, 5] {
        let r = &rot.joint(i);
        let p = &model.offsets[i];
        let k = JOINT_AXES[i].index();
        let s = JOINT_AXES[i].sign;
        // Acceleration of this link's origin, in its own frame.
        vd = r.apply_inverse(&(vd + wd.cross(p) + w.cross(&w.cross(p))));
        let w_parent = r.apply_inverse(&w);
        let mut axis_rate = Vec3::zeros();
        axis_rate[k] = s * qd[i];
        // wd = R^T wd_parent + (R^T w_parent) x (axis qd) + axis qdd
        wd = r.apply_inverse(&wd) + w_parent.cross(&axis_rate);
        wd[k] += s * qdd[i];
        w = w_parent + axis_rate;
        let b = &model.bodies[i];
        let h = &b.first_moment;
        force[i] = vd * b.mass + wd.cross(h) + w.cross(&w.cross(h));
        moment[i] = b.inertia * wd + w.cross(&(b.inertia * w)) + h.cross(&vd);
    });
    let mut tau = Vec6::zeros();
    unroll!(i in [5, 4, 3, 2, 1, 0] {
        if i + 1 < N_JOINTS {
            let r = &rot.joint(i + 1);
            let f_child = r.apply(&force[i + 1]);
            let n_child = r.apply(&moment[i + 1]) + model.offsets[i + 1].cross(&f_child);
            force[i] += f_child;
            moment[i] += n_child;
        }
        tau[i] = JOINT_AXES[i].sign * moment[i][JOINT_AXES[i].index()];
    });
    tau
}
