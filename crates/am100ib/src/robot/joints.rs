//! Joint axes and the controller/physical angle conventions.
//!
//! # Controller and physical angles (the J3 note)
//! The teach pendant, the paper's tables, the controller and the FMUs' `joint[i].*`
//! variables give **controller angles** `J1..J6`, in which J3 is the forearm's angle to the
//! horizontal (Fanuc's J2/J3 interaction, `docs/robot.md`): moving J2 alone keeps the
//! forearm's attitude. The **physical angles** `q` are the rotations of the six joint axes,
//! each relative to its parent link. The two are the same but for J3, whose physical angle
//! is the forearm's relative to link 2 (the upper arm):
//!
//! `theta3 = q3 = J2 + J3`, and back `J3 = theta3 - theta2`.
//!
//! The dynamics, the motors and the gears live on physical angles (the J3 motor turns the
//! physical J3 axis); limits, references and the FMUs' joint variables are controller
//! angles. The map is linear, so speeds and accelerations convert the same way
//! ([`controller_to_physical`], [`physical_to_controller`]); generalized forces go back by
//! its transpose ([`controller_forces_to_physical`]). The rest of the crate refers here.
//!
//! # Joint axes
//! The chain of `docs/robot.md`: every link frame is parallel to WORLD in the zero pose
//! (upper arm vertical, forearm horizontal, wrist straight, flange along +X), and each
//! joint rotates about one signed coordinate axis of its own frame:
//!
//! | joint | axis |
//! |---|---|
//! | J1 | +z |
//! | J2 | +y |
//! | J3 | -y (turning the physical angle `theta3`, above) |
//! | J4 | -x |
//! | J5 | -y |
//! | J6 | -x |

use super::{Mat3, Vec3, Vec6};

/// A coordinate axis of a link frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

/// A joint axis: one coordinate axis of the joint's frame, with a sign.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointAxis {
    /// The axis of the parent frame the joint turns about.
    pub axis: Axis,
    /// +1 or -1.
    pub sign: f64,
}

/// The six joint axes of the AM100iB.
pub const JOINT_AXES: [JointAxis; 6] = [
    JointAxis { axis: Axis::Z, sign: 1.0 },
    JointAxis { axis: Axis::Y, sign: 1.0 },
    JointAxis { axis: Axis::Y, sign: -1.0 },
    JointAxis { axis: Axis::X, sign: -1.0 },
    JointAxis { axis: Axis::Y, sign: -1.0 },
    JointAxis { axis: Axis::X, sign: -1.0 },
];

impl JointAxis {
    /// The axis as a unit vector in the joint's frame.
    pub fn unit_vector(&self) -> Vec3 {
        let mut v = Vec3::zeros();
        v[self.index()] = self.sign;
        v
    }

    /// 0, 1, 2 for x, y, z.
    pub fn index(&self) -> usize {
        match self.axis {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// Rotation of the child frame relative to the parent frame for a physical joint
    /// angle `q` (rad): a rotation by `sign * q` about the axis.
    #[inline]
    pub fn rotation(&self, q: f64) -> Mat3 {
        let (s, c) = (self.sign * q).sin_cos();
        match self.axis {
            Axis::X => Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
            Axis::Y => Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c),
            Axis::Z => Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
        }
    }
}

/// A rotation about one coordinate axis, kept as its sine and cosine: applying it to a
/// vector mixes two components (4 multiplications instead of a 3x3 product's 9). The
/// dynamics algorithms use it for the joint rotations, whose axes are coordinate axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisRotation {
    /// The axis turned about.
    pub axis: Axis,
    /// Sine of the signed angle.
    pub sin: f64,
    /// Cosine of the signed angle.
    pub cos: f64,
}

impl AxisRotation {
    /// `R v`.
    #[inline(always)]
    pub fn apply(&self, v: &Vec3) -> Vec3 {
        self.turn(v, self.sin)
    }

    /// `R^T v`.
    #[inline(always)]
    pub fn apply_inverse(&self, v: &Vec3) -> Vec3 {
        self.turn(v, -self.sin)
    }

    /// Rotation by the angle whose sine is `s` (the cosine is `self.cos`) about the axis:
    /// in the plane (i, j) that follows the axis cyclically, `v_i' = c v_i - s v_j`,
    /// `v_j' = s v_i + c v_j`.
    #[inline(always)]
    fn turn(&self, v: &Vec3, s: f64) -> Vec3 {
        let c = self.cos;
        match self.axis {
            Axis::X => Vec3::new(v.x, c * v.y - s * v.z, s * v.y + c * v.z),
            Axis::Y => Vec3::new(s * v.z + c * v.x, v.y, c * v.z - s * v.x),
            Axis::Z => Vec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z),
        }
    }
}

/// Controller angles to physical joint angles: `theta3 = J2 + J3`, the others unchanged
/// (the J3 note of `robot/joints.rs`). The same for speeds and accelerations.
#[inline]
pub fn controller_to_physical(j: &Vec6) -> Vec6 {
    let mut q = *j;
    q[2] = j[1] + j[2];
    q
}

/// Physical joint angles to controller angles: `J3 = theta3 - theta2`, the others
/// unchanged. The same for speeds and accelerations.
#[inline]
pub fn physical_to_controller(q: &Vec6) -> Vec6 {
    let mut j = *q;
    j[2] = q[2] - q[1];
    j
}

/// Generalized forces on the controller coordinates to generalized forces on the
/// physical coordinates: `Q_theta = (dJ/dtheta)^T Q_J`, so a torque on the J3 coordinate
/// acts on theta3 and, with the opposite sign, on theta2.
#[inline]
pub fn controller_forces_to_physical(q_j: &Vec6) -> Vec6 {
    let mut q = *q_j;
    q[1] -= q_j[2];
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_round_trips_and_couples_j2_j3_only() {
        let j = Vec6::new(0.1, 0.2, 0.3, 0.4, 0.5, 0.6);
        let q = controller_to_physical(&j);
        assert_eq!(q[2], 0.5);
        assert_eq!(q[1], 0.2);
        assert!((physical_to_controller(&q) - j).norm() < 1e-15);
    }

    #[test]
    fn rotation_turns_about_the_signed_axis() {
        let a = JOINT_AXES[2]; // -y
        let r = a.rotation(0.3);
        // A rotation about -y by 0.3 is a rotation about +y by -0.3.
        let r_ref = JOINT_AXES[1].rotation(-0.3);
        assert!((r - r_ref).norm() < 1e-15);
        assert!((r * a.unit_vector() - a.unit_vector()).norm() < 1e-15);
    }

    #[test]
    fn axis_rotation_equals_the_matrix() {
        let v = Vec3::new(0.3, -1.2, 0.7);
        for a in JOINT_AXES {
            let r = a.rotation(0.8);
            let (sin, cos) = (a.sign * 0.8f64).sin_cos();
            let fast = AxisRotation { axis: a.axis, sin, cos };
            assert!((fast.apply(&v) - r * v).norm() < 1e-15);
            assert!((fast.apply_inverse(&v) - r.transpose() * v).norm() < 1e-15);
        }
    }

    #[test]
    fn controller_forces_are_the_transpose_of_the_angle_map() {
        // Virtual work: Q_J . dJ == Q_theta . dtheta for any dJ.
        let q_j = Vec6::new(1.0, -2.0, 3.0, 0.5, -0.7, 0.2);
        let dj = Vec6::new(0.3, 0.1, -0.4, 0.2, 0.9, -0.1);
        let dtheta = controller_to_physical(&dj);
        let q_theta = controller_forces_to_physical(&q_j);
        assert!((q_j.dot(&dj) - q_theta.dot(&dtheta)).abs() < 1e-14);
    }
}
