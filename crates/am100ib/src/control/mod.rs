//! The robot controller, free of FMI: a point-to-point reference trajectory in
//! controller angles ([`Trajectory`]) and computed-torque control that turns it into
//! motor torques ([`ComputedTorque`]), limited to the drives' peak torques; between
//! communication points ([`SampledController`]) it predicts the robot's state one step ahead with
//! its own model ([`Predictor`]), so that the loop is right under sequential and Jacobi
//! masters alike. The controller FMU wraps [`Controller`].
//!
//! Conventions as in [`crate::robot`]: references, measured angles and speeds are in
//! controller angles (J3 relative to the horizontal, as the robot FMU outputs them); the
//! control law works on the physical axes, where the motors act.
pub(crate) mod cartesian_path;
pub(crate) mod computed_torque;
pub(crate) mod error;
pub(crate) mod motion_plan;
pub(crate) mod prediction;
pub(crate) mod program;
pub(crate) mod quintic;
pub(crate) mod reference;
pub(crate) mod sampled;
pub(crate) mod speed_profile;
pub(crate) mod tp_program;
pub(crate) mod tp_writer;
pub(crate) mod trajectory;

pub use cartesian_path::{CartesianPath, CollinearPoints};
pub use computed_torque::{ComputedTorque, Gains, DEFAULT_BANDWIDTH_HZ};
pub use error::ControlError;
pub use motion_plan::{MotionPlan, MoveSummary, PlanError, PlanLimits, DIFFERENCE_STEP, KNOT_STEP, SINGULARITY_MARGIN};
pub use prediction::{Predictor, MAX_PREDICTION_HORIZON};
pub use program::{Motion, ProgramStep, Speed, Target, Termination};
pub use reference::Reference;
pub use sampled::{max_stable_step, LoopState, SampledController};
pub use speed_profile::{SpeedProfile, RAMP_PEAK_ACCELERATION};
pub use tp_program::{parse_config, parse_tp, TpError, TpProgram, SUPPORTED};
pub use tp_writer::{check_name, joint_degrees, write_tp, WrittenMove, MAX_NAME, ULP_SEARCH};
pub use trajectory::{experiment, max_speeds, Trajectory, EXPERIMENT_COUNT};

use crate::robot::Vec6;

/// A trajectory and the control law that follows it: motor torques from time and
/// measurements.
#[derive(Debug, Clone, PartialEq)]
pub struct Controller {
    /// The reference motion (controller angles).
    pub trajectory: Trajectory,
    /// The computed-torque law that follows it.
    pub law: ComputedTorque,
}

impl Controller {
    /// Driving torque of each motor (N.m) at time `t` (s) for the measured angles (rad)
    /// and speeds (rad/s), controller angles.
    pub fn motor_torques(&self, t: f64, measured_angle: &Vec6, measured_speed: &Vec6) -> Vec6 {
        self.law.motor_torques(measured_angle, measured_speed, &self.trajectory.sample(t))
    }
}
