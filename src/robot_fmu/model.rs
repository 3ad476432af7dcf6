//! The robot FMU's data, [`RobotFmu`], and what it computes from it on a read: the
//! evaluation at the current state and inputs and the groups of outputs of
//! [`super::evaluation`], each once per change.

use super::drive_limits::Drives;
use super::evaluation::{
    drive_outputs, evaluate, kinetic_energy_at, pose_outputs, DriveOutputs, Evaluated, PoseOutputs,
};
use am100ib::robot::{
    controller_to_physical, hard_stops::contacts, hard_stops::Contacts, Evaluation, MotorInputs, RobotParams,
    RobotSystem, Vec6, N_JOINTS,
};
use am100ib::sim::{HeldInputs, Rate, State};

/// The Fanuc AM100iB FMU model. A field that a variable holds is named as the variable
/// (`drive[i].torque` is `drive_torque`, `joint[i].initialAngle` is `initial_angle`); the
/// integrated state is `sim::State` (`q`, `v` physical, the energy integrals).
#[derive(Debug, Clone, PartialEq)]
pub struct RobotFmu {
    /// Parameters as set; copied into `system` at the end of initialization.
    pub(super) params: RobotParams,
    pub(super) system: RobotSystem,
    /// `solver.step`.
    pub(super) solver_step: f64,
    /// The start state as set (`joint[i].initialAngle`, `.initialSpeed`; controller angles).
    pub(super) initial_angle: Vec6,
    pub(super) initial_speed: Vec6,
    /// The driving torques as set (`drive[i].torque`): the commands. `inputs.drive_torque`
    /// is what the drives deliver, these within the peak torques
    /// ([`RobotFmu::apply_drive_limits`]); `inputs.friction_torque` is `drive[i].friction`.
    pub(super) drive_torque: Vec6,
    pub(super) inputs: MotorInputs,
    /// Which drives are limited (`drive[i].saturated`; FMU state `drives.side[i]`).
    pub(super) drives: Drives,
    pub(super) state: State,
    pub(super) time: f64,
    pub(super) initialized: bool,
    pub(super) evaluated: Evaluated,
    /// `hardStops.eventIndicators` (model exchange).
    pub(super) event_indicators: bool,
    /// Model exchange: in Continuous-Time Mode, where discrete variables are held (saved
    /// in FMU states with the instance's mode).
    pub(super) continuous_time: bool,
    /// Model exchange: the branch each stop is held on between events (FMU state
    /// `stops.held[i]`, [`super::held_stops`]).
    pub(super) stops_held: [i32; N_JOINTS],
}

impl RobotFmu {
    /// After any change of parameters, start values, inputs or state: the outputs are
    /// computed again when read.
    pub(super) fn changed(&mut self) {
        if !self.initialized {
            // Before initialization ends the outputs show the start values with the
            // parameters as currently set (when they are valid).
            self.system = RobotSystem::new(self.params.clone());
            self.state = State::at_rest(
                controller_to_physical(&self.initial_angle),
                controller_to_physical(&self.initial_speed),
            );
        }
        self.evaluated = Evaluated::default();
    }

    /// The drives deliver `drive_torque` within their peak torques; in model exchange's
    /// Continuous-Time Mode on the sides of the last event ([`Drives::deliver`]).
    pub(super) fn apply_drive_limits(&mut self) {
        self.inputs.drive_torque =
            self.drives.deliver(&self.params.drive_limits, &self.drive_torque, self.continuous_time);
    }

    /// The branches of the current state: those the dynamics are evaluated on.
    pub(super) fn state_contacts(&self) -> Contacts {
        contacts(&self.system.params, &self.state.q, &self.state.v)
    }

    /// The dynamics at the state and inputs, the stops on the state's branches; `None` when
    /// the inertia matrix is singular.
    pub(super) fn evaluation(&self) -> Option<&Evaluation> {
        self.evaluated
            .evaluation
            .get_or_init(|| evaluate(&self.system, &self.state_contacts(), &self.state, &self.inputs))
            .as_ref()
    }

    pub(super) fn drive_outputs(&self) -> &DriveOutputs {
        self.evaluated.drive_outputs.get_or_init(|| match self.evaluation() {
            Some(e) => drive_outputs(&self.system, e, &self.state, &self.inputs),
            None => DriveOutputs::NAN,
        })
    }

    pub(super) fn pose_outputs(&self) -> &PoseOutputs {
        self.evaluated.pose_outputs.get_or_init(|| match self.evaluation() {
            Some(_) => pose_outputs(&self.system, &self.state),
            None => PoseOutputs::NAN,
        })
    }

    pub(super) fn kinetic_energy(&self) -> f64 {
        *self.evaluated.kinetic_energy.get_or_init(|| kinetic_energy_at(&self.system, &self.state))
    }

    /// Model exchange: the rates of the state at the current states and inputs; `None` for
    /// a singular inertia matrix.
    pub(super) fn rates(&self) -> Option<Rate> {
        *self.evaluated.rates.get_or_init(|| {
            let held = HeldInputs::new(&self.system, &self.inputs);
            self.evaluation().map(|e| Rate::from_evaluation(e, &self.state, &held))
        })
    }
}
