//! The controller FMU's parameters as set, [`Settings`], and the controller they describe
//! ([`Settings::controller`]): what is checked of them when initialization ends, with the
//! messages a master sees.

use super::external::SOURCE_TRAJECTORY;
use super::program::{self, Plans};
use crate::parameters::{check_inertia_matrix, DEFAULT_SOLVER_STEP};
use am100ib::control::{experiment, max_speeds, DEFAULT_BANDWIDTH_HZ};
use am100ib::control::{ComputedTorque, Controller, Gains, Predictor, SampledController, Trajectory};
use am100ib::robot::{RobotParams, Vec6};
use std::sync::Arc;

/// Defaults of the trajectory parameters: the dwells of `tests/physics/experiments.rs`.
pub const DEFAULT_EXPERIMENT: i32 = 1;
pub const DEFAULT_DWELL_BEFORE: f64 = 0.1;
pub const DEFAULT_DWELL_AFTER: f64 = 0.5;

/// The parameters as set.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// 1..=11: the paper's experiment; 0: `start` to `stop`.
    pub experiment: i32,
    pub start: Vec6,
    pub stop: Vec6,
    pub override_fraction: f64,
    pub dwell_before: f64,
    pub dwell_after: f64,
    pub bandwidth: f64,
    /// `control.prediction`: after a step, the law on the state predicted for its end (a
    /// Jacobi master's torque) or on the last measurement (all a sequential master needs).
    pub prediction: bool,
    /// `reference.source`: the built-in trajectory or the external reference inputs.
    pub reference_source: i32,
    /// The robot's parameters as set: the controller's model of the robot.
    pub robot: RobotParams,
    /// `trajectory.program`: a TP program's text, or "" (no program: `experiment` or
    /// `start`/`stop`).
    pub program: String,
}

impl Default for Settings {
    fn default() -> Self {
        let (start, stop) = experiment(DEFAULT_EXPERIMENT as usize).expect("experiment 1 exists");
        Settings {
            experiment: DEFAULT_EXPERIMENT,
            start,
            stop,
            override_fraction: 1.0,
            dwell_before: DEFAULT_DWELL_BEFORE,
            dwell_after: DEFAULT_DWELL_AFTER,
            bandwidth: DEFAULT_BANDWIDTH_HZ,
            prediction: true,
            reference_source: SOURCE_TRAJECTORY,
            robot: RobotParams::default(),
            program: String::new(),
        }
    }
}

impl Settings {
    /// The controller these settings describe, its robot model built from the robot's
    /// parameters as set: refuses what the robot FMU refuses of them (with its messages),
    /// poses outside the joint limits and a program that cannot be planned (the plan taken
    /// from `plans` when it was made of the same text and parameters).
    pub fn controller(&self, plans: &mut Plans) -> Result<SampledController, String> {
        let params = &self.robot;
        params.validate().map_err(|e| e.to_string())?;
        let trajectory = self.trajectory(plans)?;
        trajectory.check_limits(params).map_err(|e| e.to_string())?;
        check_bandwidth(self.bandwidth)?;
        let predictor = Predictor::new(params, DEFAULT_SOLVER_STEP).map_err(|e| e.to_string())?;
        check_inertia_matrix(predictor.system(), trajectory.start())?;
        let law = ComputedTorque::new(params, Gains::critically_damped(self.bandwidth))
            .and_then(|law| law.with_limits(params.drive_limits))
            .map_err(|e| e.to_string())?;
        // Between communication points it predicts with the same model, integrated at the
        // robot's default solver step (unless told not to: the model is still checked).
        Ok(SampledController::new(Controller { trajectory, law }, self.prediction.then_some(predictor)))
    }
}

impl Settings {
    /// The program's plan between the dwells, or the point-to-point motion.
    fn trajectory(&self, plans: &mut Plans) -> Result<Trajectory, String> {
        let (o, b, a) = (self.override_fraction, self.dwell_before, self.dwell_after);
        if program::is_given(&self.program) {
            let planned = plans.plan(&self.program, &self.robot);
            let plan = planned.plan.as_ref().map_err(Clone::clone)?;
            return Trajectory::program(Arc::clone(plan), b, a).map_err(|e| e.to_string());
        }
        let speeds = max_speeds(&self.robot);
        match self.experiment {
            0 => Trajectory::new(self.start, self.stop, speeds, o, b, a),
            no => Trajectory::experiment(no as usize, speeds, o, b, a),
        }
        .map_err(|e| e.to_string())
    }
}

fn check_bandwidth(hz: f64) -> Result<(), String> {
    if hz.is_finite() && hz > 0.0 {
        Ok(())
    } else {
        Err(format!("control.bandwidth is {hz} Hz: it must be finite and > 0"))
    }
}
