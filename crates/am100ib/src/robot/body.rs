//! The mass properties of one rigid link as the dynamics algorithms take them: about its
//! frame origin rather than its centre of mass. Below both the dynamic model
//! ([`super::dynamics`], which builds the bodies) and the sparsity structure
//! ([`super::structure`], which checks their zeros).

use super::params::Inertial;
use super::{Mat3, Vec3};

/// Mass properties of one link about its frame origin, in its frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Mass (kg).
    pub mass: f64,
    /// First moment of mass `m c` (kg.m).
    pub first_moment: Vec3,
    /// Rotational inertia about the frame origin (kg.m2).
    pub inertia: Mat3,
}

impl Body {
    /// A body from its mass, centre of mass and inertia about the centre of mass,
    /// expressed in a frame rotated by `rotation` relative to the link frame.
    pub fn from_inertial(inertial: &Inertial, rotation: &Mat3) -> Body {
        let c = rotation * inertial.com;
        let i_com = rotation * inertial.inertia.matrix() * rotation.transpose();
        let m = inertial.mass;
        // Parallel axis theorem: I_o = I_c + m (|c|^2 1 - c c^T).
        let inertia = i_com + (Mat3::identity() * c.norm_squared() - c * c.transpose()) * m;
        Body { mass: m, first_moment: c * m, inertia }
    }

    /// The two bodies as one rigid body (both in the same frame).
    pub fn merged(&self, other: &Body) -> Body {
        Body {
            mass: self.mass + other.mass,
            first_moment: self.first_moment + other.first_moment,
            inertia: self.inertia + other.inertia,
        }
    }
}
