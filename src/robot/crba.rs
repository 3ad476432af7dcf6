//! The joint-space mass matrix of the arm: the composite rigid body algorithm.
//!
//! Composite bodies are accumulated from the flange in, each shifted to its parent's
//! frame origin; column j of the matrix is the force that the composite body of j needs
//! for a unit acceleration of joint j, carried down to every joint below j.

use super::dynamics::{Body, DynamicModel, JointRotations};
use super::joints::AxisRotation;
use super::{Mat3, Mat6, Vec3, N_JOINTS};

/// A body given in a child frame, expressed about the origin of the parent frame, where
/// the child frame sits at `offset` with orientation `rot`.
#[inline]
fn to_parent(body: &Body, rot: &AxisRotation, p: &Vec3) -> Body {
    let h = rot.apply(&body.first_moment);
    let m = body.mass;
    // Shift of the reference point by p: I' = I - [p][h] - [h][p] - m [p][p], with
    // [a][b] = b a^T - (a.b) 1.
    let shift = Mat3::identity() * (2.0 * p.dot(&h) + m * p.norm_squared()) - h * p.transpose() - p * h.transpose() - p * p.transpose() * m;
    Body { mass: m, first_moment: h + p * m, inertia: rot.conjugate_symmetric(&body.inertia) + shift }
}

/// The arm's mass matrix (kg.m2) in physical joint coordinates, rotor inertia excluded.
pub fn mass_matrix(model: &DynamicModel, rot: &JointRotations) -> Mat6 {
    let mut composite = model.bodies;
    for i in (1..N_JOINTS).rev() {
        let shifted = to_parent(&composite[i], &rot.0[i], &model.offsets[i]);
        composite[i - 1] = composite[i - 1].merged(&shifted);
    }
    let mut m = Mat6::zeros();
    for j in 0..N_JOINTS {
        let axis = model.axes[j].unit_vector();
        let c = &composite[j];
        let mut f = axis.cross(&c.first_moment);
        let mut n = c.inertia * axis;
        m[(j, j)] = axis.dot(&n);
        for i in (0..j).rev() {
            let r = &rot.0[i + 1];
            f = r.apply(&f);
            n = r.apply(&n) + model.offsets[i + 1].cross(&f);
            let value = model.axes[i].sign * n[model.axes[i].index()];
            m[(i, j)] = value;
            m[(j, i)] = value;
        }
    }
    m
}
