//! The robot as the dynamics algorithms see it, precomputed from [`RobotParams`].
//!
//! Building a [`DynamicModel`] once per parameter set moves everything that does not
//! depend on the state out of the hot path: the payload is merged into link 6, each
//! link's inertia is shifted to its frame origin, and the rotor inertias are reflected
//! through the gears (`N^2 Jm`, the "armature" of Pinocchio and MuJoCo).

use super::body::Body;
use super::joints::{AxisRotation, JOINT_AXES};
use super::kinematics::FLANGE_ROTATION;
use super::params::RobotParams;
use super::structure::StructureKind;
use super::{Mat3, Vec3, Vec6, N_JOINTS};

/// Everything the rigid-body algorithms need, in link frames. The joint axes are the
/// constant [`JOINT_AXES`]: being known at compile time, they let the compiler resolve
/// each joint's rotation to its two-component form in the unrolled loops.
///
/// The joint origins and the bodies are private: [`DynamicModel::new`] compiles which of
/// their numbers are exactly zero into the algorithms' sparsity structure, so changing
/// them afterwards would silently give wrong results. Change the [`RobotParams`] and build
/// a new model instead.
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicModel {
    /// Origin of joint i in the frame of link i-1.
    pub(crate) offsets: [Vec3; N_JOINTS],
    /// Link 6 includes the payload.
    pub(crate) bodies: [Body; N_JOINTS],
    /// Reflected rotor inertia `N^2 Jm` on each physical joint (kg.m2).
    pub armature: Vec6,
    /// Gravitational acceleration in WORLD (m/s2).
    pub gravity: Vec3,
    /// Which known zeros `offsets` and `bodies` have, i.e. which compilation of the
    /// algorithms runs ([`super::structure`]). Not public: set by [`DynamicModel::new`] from
    /// the numbers it checked (changing `offsets` or `bodies` afterwards is not supported).
    pub(super) structure: StructureKind,
}

/// The rotation of each link frame relative to its parent for one set of joint angles;
/// computed once and shared by the algorithms of one evaluation.
///
/// Only the sine and cosine are stored: [`JointRotations::joint`] takes the axis from the
/// constant [`JOINT_AXES`], so that in the unrolled loops of the algorithms (see
/// `unroll!`) the axis is known at compile time and each rotation
/// compiles to its two-component form. Carrying the axis as data instead left a runtime
/// `match` at every rotation (a third of the CRBA's instructions: `PERFORMANCE.md`).
#[derive(Debug, Clone, Copy)]
pub struct JointRotations {
    sin: [f64; N_JOINTS],
    cos: [f64; N_JOINTS],
}

impl JointRotations {
    /// The rotation of link `i` relative to link `i - 1`.
    #[inline(always)]
    pub fn joint(&self, i: usize) -> AxisRotation {
        AxisRotation { axis: JOINT_AXES[i].axis, sin: self.sin[i], cos: self.cos[i] }
    }

    /// The rotations at the physical angles `q + d`, these being those at `q`: by the
    /// addition theorem ([`crate::math::sin_cos_of_sum`]), `None` when some `|d|` is beyond
    /// [`crate::math::INCREMENT_LIMIT`] (then [`DynamicModel::rotations`] of the new angles).
    #[inline(always)]
    pub fn turned_by(&self, d: &Vec6) -> Option<JointRotations> {
        let signed: [f64; N_JOINTS] = std::array::from_fn(|i| JOINT_AXES[i].sign * d[i]);
        let (sin, cos) = crate::math::sin_cos_of_sum(&self.sin, &self.cos, &signed)?;
        Some(JointRotations { sin, cos })
    }
}

impl DynamicModel {
    /// The model of the robot with parameters `params` (its payload merged into link 6).
    pub fn new(params: &RobotParams) -> Self {
        let mut bodies: [Body; N_JOINTS] =
            std::array::from_fn(|i| Body::from_inertial(&params.links[i], &Mat3::identity()));
        let payload = Body::from_inertial(&params.payload, &FLANGE_ROTATION);
        bodies[N_JOINTS - 1] = bodies[N_JOINTS - 1].merged(&payload);
        DynamicModel {
            offsets: params.joint_origins,
            structure: StructureKind::of(&params.joint_origins, &bodies),
            bodies,
            armature: Vec6::from_fn(|i, _| {
                let d = &params.drives[i];
                d.ratio * d.ratio * d.rotor_inertia
            }),
            gravity: params.gravity,
        }
    }

    /// Origin of joint `i` in the frame of link `i - 1` (m), for each joint.
    pub fn offsets(&self) -> &[Vec3; N_JOINTS] {
        &self.offsets
    }

    /// Mass properties of each link about its frame origin; link 6 includes the payload.
    pub fn bodies(&self) -> &[Body; N_JOINTS] {
        &self.bodies
    }

    /// Which compilation of the algorithms this model runs.
    pub fn structure(&self) -> StructureKind {
        self.structure
    }

    /// The same model on the [`StructureKind::Dense`] compilation, which is
    /// right for any numbers (for comparisons and benchmarks).
    pub fn with_dense_structure(mut self) -> Self {
        self.structure = StructureKind::Dense;
        self
    }

    /// Joint rotations for physical angles `q` (rad).
    #[inline(always)]
    pub fn rotations(&self, q: &Vec6) -> JointRotations {
        let signed_angles: [f64; N_JOINTS] = std::array::from_fn(|i| JOINT_AXES[i].sign * q[i]);
        let (sin, cos) = crate::math::sin_cos(&signed_angles);
        JointRotations { sin, cos }
    }
}
