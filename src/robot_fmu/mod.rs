//! The robot as an FMU model (`FanucAM100iB`): the [`FmuModel`] implementation that joins
//! the variable table to the physics of [`am100ib::robot`], integrated by [`am100ib::sim`].
//!
//! - `model.rs`: [`RobotFmu`], the model's data, and what a read computes from it;
//! - `table.rs`: the variable table (value references in `value_references.rs`), its
//!   computed outputs declared once each in `outputs.rs`, from the groups of
//!   `evaluation.rs`;
//! - `drive_limits.rs`: the drives' peak torques; `held_stops.rs`: the hard stops' branches
//!   model exchange holds between events;
//! - `model_exchange.rs`: the continuous states, their derivatives and the event indicators.
//!
//! Model exchange: the continuous states are the joint angles and speeds (controller
//! convention) and the integrals among the outputs (the five energy books); their
//! derivatives are `joint[i].speed`, `joint[i].acceleration` and the `der(...)` locals.

mod drive_limits;
mod evaluation;
mod held_stops;
mod model;
mod model_exchange;
mod outputs;
mod table;
pub mod value_references;

use std::fmt;

pub use crate::parameters::DEFAULT_SOLVER_STEP;
pub use model::RobotFmu;

use crate::parameters::SINGULAR_INERTIA_MATRIX;
use am100ib::robot::{MotorInputs, RobotParams, RobotSystem, Vec6, N_JOINTS};
use am100ib::sim::{advance, check_step, State};
use drive_limits::Drives;
use evaluation::Evaluated;
use fmi2_export::table::Table;
use fmi2_export::{FmuModel, ModelError, ModelExchangeInfo, StepOutcome};
use held_stops::NOT_HELD;

/// `Err` naming the first start angle beyond its joint's limits while the hard stops are on:
/// the stop would throw the arm back at once (its spring alone, `stopStiffness` times the
/// depth, is tens of thousands of N.m a few degrees past a main-axis limit). With the hard
/// stops off the limits are only informative, and any start angle is allowed.
fn check_start_within_limits(params: &RobotParams, start: &Vec6) -> Result<(), String> {
    if !params.hard_stops {
        return Ok(());
    }
    for (i, lim) in params.limits.iter().enumerate() {
        let (side, limit) = match start[i] {
            a if a > lim.upper => ("upperLimit", lim.upper),
            a if a < lim.lower => ("lowerLimit", lim.lower),
            _ => continue,
        };
        let n = i + 1;
        let spring = lim.stop_stiffness * (start[i] - limit).abs();
        return Err(format!(
            "joint[{n}].initialAngle = {} rad ({:.4} deg) is beyond joint[{n}].{side} = {:.4} deg: the hard stop \
             would push J{n} back with {spring:.0} N.m at the start (joint[{n}].stopStiffness times the depth). Give \
             a start angle within [{:.4}, {:.4}] deg, or set hardStops.enabled = false to start there without \
             hard stops",
            start[i],
            start[i].to_degrees(),
            limit.to_degrees(),
            lim.lower.to_degrees(),
            lim.upper.to_degrees(),
        ));
    }
    Ok(())
}

impl FmuModel for RobotFmu {
    const MODEL_IDENTIFIER: &'static str = "FanucAM100iB";
    const MODEL_NAME: &'static str = "Fanuc AM100iB";
    const DESCRIPTION: &'static str = "Fanuc AM100iB (ARC Mate 100iB) six-axis arc-welding robot: rigid-body dynamics \
with gear, rotor inertia and friction per axis; driving and friction torques on the motor shafts in; joint and motor \
kinematics, member and motor loading torques, motor currents, voltages and electrical power (equivalent DC \
motors), TCP pose and energies out.";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const GENERATION_TOOL: &'static str = concat!("fanuc_am100ib ", env!("CARGO_PKG_VERSION"), " (Rust)");
    const STATE_FORMAT_VERSION: u32 = 4;
    /// Event indicators: the six hard stops' branch margins, then the six drives' margins
    /// to their peak torques.
    // fmi2CompletedIntegratorStep catches up on a stop switch or a drive limit that the
    // master stepped over (`model_exchange`).
    const MODEL_EXCHANGE: Option<ModelExchangeInfo> =
        Some(ModelExchangeInfo { event_indicators: 2 * N_JOINTS, completed_integrator_step_not_needed: false });

    fn table() -> Table<Self> {
        table::table()
    }

    fn default_experiment() -> (f64, f64, f64) {
        (0.0, 2.0, 0.01)
    }

    fn new() -> Self {
        let params = RobotParams::default();
        let mut m = RobotFmu {
            system: RobotSystem::new(params.clone()),
            params,
            solver_step: DEFAULT_SOLVER_STEP,
            initial_angle: Vec6::zeros(),
            initial_speed: Vec6::zeros(),
            drive_torque: Vec6::zeros(),
            inputs: MotorInputs::ZERO,
            drives: Drives::default(),
            state: State::at_rest(Vec6::zeros(), Vec6::zeros()),
            time: 0.0,
            initialized: false,
            evaluated: Evaluated::default(),
            event_indicators: true,
            continuous_time: false,
            stops_held: [NOT_HELD; N_JOINTS],
        };
        m.changed();
        m
    }

    fn values_changed(&mut self) {
        self.apply_drive_limits();
        self.changed();
    }

    fn report(&mut self, log: &mut dyn FnMut(&dyn fmt::Display)) {
        self.drives.report(&self.params.drive_limits, &self.drive_torque, log);
    }

    fn set_start_time(&mut self, start_time: f64) {
        self.time = start_time;
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.params.validate().map_err(|e| ModelError(e.to_string()))?;
        check_start_within_limits(&self.params, &self.initial_angle).map_err(ModelError)?;
        // Model exchange holds the stops on their branches from its first event on.
        self.stops_held = [NOT_HELD; N_JOINTS];
        self.initialized = false;
        self.changed();
        if self.drive_outputs().joint_acceleration.iter().any(|a| !a.is_finite()) {
            return Err(ModelError(SINGULAR_INERTIA_MATRIX.into()));
        }
        check_step(&self.system, &self.initial_angle, self.solver_step).map_err(|e| ModelError(e.to_string()))?;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome {
        let before = self.state;
        let t_end = time + step;
        match advance(&self.system, &mut self.state, time, t_end, self.solver_step, &self.inputs) {
            Ok(()) => {
                self.time = t_end;
                self.changed();
                StepOutcome::Completed
            }
            Err(d) => {
                self.state = before;
                StepOutcome::Discarded { last_successful_time: time, reason: d.reason }
            }
        }
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn restored(&mut self) -> Result<(), ModelError> {
        if self.initialized {
            self.params.validate().map_err(|e| ModelError(e.to_string()))?;
        }
        self.system = RobotSystem::new(self.params.clone());
        held_stops::check(&self.stops_held).map_err(ModelError)?;
        // The restored episodes were reported when they began.
        self.drives.restored().map_err(ModelError)?;
        self.apply_drive_limits();
        self.drives.forget_begun();
        self.changed();
        Ok(())
    }
}
