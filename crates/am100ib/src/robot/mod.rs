//! Physics of the Fanuc AM100iB, free of FMI: parameters, kinematics, rigid-body
//! dynamics (one algorithm per file) and the drive train.
//!
//! # Angle conventions (read this first)
//! **Controller angles** `J1..J6` (the teach pendant's, the FMUs' `joint[i].*`) and
//! **physical angles** `q` (the joint axes', where dynamics, motors and gears live) differ
//! in J3 alone: the J3 note, with the formula, is in `robot/joints.rs`.
//!
//! The two are kept apart by name: every `q`, `v`, `a` (angles, speeds, accelerations)
//! and `tau` (torques) of this module is physical, and controller angles enter only
//! through the functions that say so in their name: [`controller_to_physical`],
//! [`physical_to_controller`], [`controller_forces_to_physical`] and
//! [`tcp_pose_from_controller`].
// One file per part; the items a user needs are re-exported below, so that paths do not
// depend on which file an item lives in. `hard_stops`, `regressor` and `urdf` are topics of
// their own, public as modules.
pub(crate) mod aba;
pub(crate) mod actuator;
pub(crate) mod body;
pub(crate) mod configuration;
pub(crate) mod crba;
pub(crate) mod drive;
pub(crate) mod dynamics;
pub(crate) mod energy;
pub(crate) mod forward_dynamics;
pub mod hard_stops;
pub(crate) mod inverse_kinematics;
pub(crate) mod jacobian;
pub(crate) mod joints;
pub(crate) mod kinematics;
pub(crate) mod ldlt;
pub(crate) mod motor;
pub(crate) mod motor_inputs;
pub(crate) mod params;
pub mod regressor;
pub(crate) mod rnea;
pub(crate) mod structure;
pub(crate) mod system;
mod unroll;
pub mod urdf;

pub use actuator::{PeakTorqueError, Saturated, SaturationEpisodes, TorqueLimits, DEFAULT_PEAK_TORQUE};
pub use body::Body;
pub use configuration::{turn_number, Branch, Configuration};
pub use drive::{drive_state, internal_friction, DriveState};
pub use dynamics::{DynamicModel, JointRotations};
pub use energy::{kinetic_energy, potential_energy, potential_energy_of};
pub use forward_dynamics::{forward_dynamics, forward_dynamics_crba, inverse_dynamics};
pub use inverse_kinematics::{
    all_solutions, check_limits, configuration_of, inverse_kinematics, nearest_solution, solve_branch, ArmGeometry,
    IkError, Solution, Solutions, MAX_SOLUTIONS,
};
pub use jacobian::{
    controller_columns, singularity_distances, singularity_distances_of, tcp_jacobian, tcp_jacobian_from_controller,
    tcp_jacobian_of, Singularities,
};
pub use joints::{
    controller_forces_to_physical, controller_to_physical, physical_to_controller, Axis, AxisRotation, JointAxis,
    JOINT_AXES,
};
pub use kinematics::{
    dh_flange_pose, flange_pose, link_poses, rotation_from_wpr, tcp_pose, tcp_pose_from_controller, tcp_pose_of,
    tcp_velocity, tcp_velocity_of, wpr_from_rotation, DhRow, Pose, DH_TABLE, FLANGE_ROTATION,
};
pub use motor::{electrics, CurrentLoad, Electrics};
pub use motor_inputs::MotorInputs;
pub use params::{
    parameter_table, DriveParams, Inertia, Inertial, JointLimits, MotorParams, ParamError, ParamId, ParamSpec,
    Quantity, RobotParams, ToolFrame, INERTIA_COMPONENTS, LINK_ENVELOPES, STANDARD_GRAVITY,
};
pub use structure::StructureKind;
pub use system::{Evaluation, RobotSystem};

/// The rigid-body algorithms the entry points ([`forward_dynamics`], [`inverse_dynamics`])
/// are built from, one per file: `#[inline(always)]` kernels, so that calling one directly
/// gives the baseline compilation ([`crate::cpu`]).
pub mod algorithms {
    pub use super::aba::aba;
    pub use super::crba::{joint_inertia, mass_matrix};
    pub use super::ldlt::ldlt_solve;
    pub use super::rnea::rnea;
}

/// Number of joints.
pub const N_JOINTS: usize = 6;

/// A 3-vector (positions, forces, angular velocities).
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3x3 matrix (rotations, inertia tensors).
pub type Mat3 = nalgebra::Matrix3<f64>;
/// One number per joint (angles, speeds, torques).
pub type Vec6 = nalgebra::Vector6<f64>;
/// A 6x6 matrix (the joint-space mass matrix).
pub type Mat6 = nalgebra::Matrix6<f64>;

/// Deterministic pseudo-random test inputs, shared by the unit tests of the algorithms.
#[cfg(test)]
pub(crate) mod test_support {
    use super::Vec6;

    /// Six numbers in `[-scale, scale)` from a 64-bit LCG advanced in place.
    pub(crate) fn pseudo_random_vec6(seed: &mut u64, scale: f64) -> Vec6 {
        Vec6::from_fn(|_, _| {
            *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((*seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * scale
        })
    }
}
