//! The joint-space mass matrix of the arm: the composite rigid body algorithm.
//!
//! Composite bodies are accumulated from the flange in, each shifted to its parent's
//! frame origin; column j of the matrix is the force that the composite body of j needs
//! for a unit acceleration of joint j, carried down to every joint below j.

use super::dynamics::{Body, DynamicModel, JointRotations};
use super::{Mat3, Mat6, Vec3, N_JOINTS};

/// `[v]x`, the cross-product matrix.
#[inline]
fn skew(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}

/// A body given in a child frame, expressed about the origin of the parent frame, where
/// the child frame sits at `offset` with orientation `rot`.
#[inline]
fn to_parent(body: &Body, rot: &Mat3, offset: &Vec3) -> Body {
    let h = rot * body.first_moment;
    let i_rot = rot * body.inertia * rot.transpose();
    let px = skew(offset);
    let hx = skew(&h);
    // Shift of the reference point by p: I' = I - [p][h] - [h][p] - m [p][p].
    let inertia = i_rot - px * hx - hx * px - px * px * body.mass;
    Body { mass: body.mass, first_moment: h + offset * body.mass, inertia }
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
            f = r * f;
            n = r * n + model.offsets[i + 1].cross(&f);
            let value = model.axes[i].sign * n[model.axes[i].index()];
            m[(i, j)] = value;
            m[(j, i)] = value;
        }
    }
    m
}
