//! State prediction with the controller's own robot model: where the robot will be one
//! communication step ahead under the torque it is known to hold over that step.
//!
//! A co-simulation master of the Jacobi kind (FMPy's `simulate_ssp`, libcosim's fixed-step
//! algorithm) steps the controller and the robot side by side on each other's values of
//! the previous communication point: the torque the controller outputs at the end of the
//! step `t_k -> t_k+1` was computed from the measurement at `t_k` but is held by the robot
//! over `t_k+1 -> t_k+2`. Computed from the measurement as it is, it would act one step
//! late, and a PD loop with a whole period of extra delay loses its phase margin (see
//! [`super::sampled`]). Integrating the model from the measurement at `t_k` over the step,
//! under the torque the robot holds meanwhile (the controller's previous output), gives
//! the state at `t_k+1` the torque is meant for: with an exact model the delay is gone.
//!
//! The integration is the robot's own (RK4 with substeps of at most `solver_step`, ending
//! exactly on the step's end), so with the robot's parameter set and solver step the
//! prediction is the robot's motion to round-off.

use super::ControlError;
use crate::robot::joints::{controller_to_physical, physical_to_controller};
use crate::robot::motor_inputs::MotorInputs;
use crate::robot::params::RobotParams;
use crate::robot::system::RobotSystem;
use crate::robot::Vec6;
use crate::sim::{advance, State};

/// Longest communication step (s) the controller predicts over. A Jacobi loop is
/// unstable long before (about 16 ms at the default 10 Hz bandwidth, see
/// [`super::SampledController`]); the bound keeps a step's cost to a few thousand RK4 steps
/// whatever step a master asks for (beyond it the measurement is used as it is).
pub const MAX_PREDICTION_HORIZON: f64 = 1.0;

/// The controller's model of the robot, integrated like the robot integrates itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Predictor {
    system: RobotSystem,
    solver_step: f64,
}

impl Predictor {
    /// `params` must pass [`RobotParams::validate`]; `solver_step` (s) > 0 is the
    /// integrator's largest substep (the robot's `solver.step` for an exact prediction).
    pub fn new(params: &RobotParams, solver_step: f64) -> Result<Self, ControlError> {
        params.validate()?;
        if !(solver_step.is_finite() && solver_step > 0.0) {
            return Err(ControlError::SolverStep(solver_step));
        }
        Ok(Predictor { system: RobotSystem::new(params.clone()), solver_step })
    }

    /// The robot model it integrates.
    pub fn system(&self) -> &RobotSystem {
        &self.system
    }

    /// The angles and speeds (controller angles, rad and rad/s) `h` seconds after the
    /// state `(angle, speed)`, with the motor torques `torque` (N.m) held meanwhile and no
    /// friction input. `None` when `h` is not in `(0, MAX_PREDICTION_HORIZON]` or the
    /// motion diverges (then there is nothing sensible to predict).
    pub fn predict(&self, angle: &Vec6, speed: &Vec6, torque: &Vec6, h: f64) -> Option<(Vec6, Vec6)> {
        if !(h > 0.0 && h <= MAX_PREDICTION_HORIZON) {
            return None;
        }
        let mut state = State::at_rest(controller_to_physical(angle), controller_to_physical(speed));
        let inputs = MotorInputs { drive_torque: *torque, friction_torque: Vec6::zeros() };
        advance(&self.system, &mut state, 0.0, h, self.solver_step, &inputs).ok()?;
        Some((physical_to_controller(&state.q), physical_to_controller(&state.v)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_the_robots_model_the_prediction_is_the_robots_motion() {
        let params = RobotParams::default();
        let predictor = Predictor::new(&params, 1e-3).unwrap();
        let system = RobotSystem::new(params);
        let (angle, speed) = (Vec6::new(0.3, -0.4, 0.5, 0.2, -0.9, 1.1), Vec6::new(0.5, -0.3, 0.2, 1.0, -1.0, 2.0));
        let torque = Vec6::new(1.5, -2.0, 0.7, 0.1, -0.05, 0.02);
        let h = 4e-3;
        let (a, s) = predictor.predict(&angle, &speed, &torque, h).unwrap();
        let mut robot = State::at_rest(controller_to_physical(&angle), controller_to_physical(&speed));
        let inputs = MotorInputs { drive_torque: torque, friction_torque: Vec6::zeros() };
        advance(&system, &mut robot, 10.0, 10.0 + h, 1e-3, &inputs).unwrap();
        assert!((a - physical_to_controller(&robot.q)).norm() < 1e-14, "{a} vs {}", robot.q);
        assert!((s - physical_to_controller(&robot.v)).norm() < 1e-12);
        assert!((a - angle).norm() > 1e-4, "the state moved");
    }

    #[test]
    fn no_prediction_outside_the_horizon_and_refusals() {
        let p = Predictor::new(&RobotParams::default(), 1e-3).unwrap();
        let z = Vec6::zeros();
        for h in [0.0, -1e-3, f64::NAN, MAX_PREDICTION_HORIZON * 1.5, 1e300] {
            assert!(p.predict(&z, &z, &z, h).is_none(), "h = {h}");
        }
        // A runaway torque diverges: nothing to predict.
        assert!(p.predict(&z, &z, &Vec6::repeat(1e12), 0.1).is_none());
        assert!(Predictor::new(&RobotParams::default(), 0.0).unwrap_err().to_string().contains("solver step is 0 s"));
    }
}
