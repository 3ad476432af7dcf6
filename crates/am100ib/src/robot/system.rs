//! The equations of motion of the whole robot: arm, drive train and hard stops.
//!
//! `(M + diag(N^2 Jm)) a = N (tau_drive + tau_friction_input - friction) + tau_stop - (C v + g)`
//!
//! [`RobotSystem::evaluate`] gives the accelerations and every quantity the FMU
//! outputs for one state and one set of motor inputs; the integrator calls
//! [`RobotSystem::evaluate_with`] (through `Rate::of`), which takes the joint rotations it
//! already has.

use super::crba::joint_inertia;
use super::drive::{drive_state, DriveState};
use super::dynamics::{DynamicModel, JointRotations};
use super::hard_stops::{contacts, stop_torques_on, Contacts};
use super::ldlt::ldlt_solve;
use super::motor_inputs::MotorInputs;
use super::params::RobotParams;
use super::rnea::rnea;
use super::Vec6;

/// A parameter set with the dynamic model built from it.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSystem {
    /// The parameters.
    pub params: RobotParams,
    /// The dynamic model built from them.
    pub model: DynamicModel,
}

/// Everything about one instant (physical angles unless said otherwise).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Physical joint accelerations (rad/s2).
    pub a: Vec6,
    /// The drive train at this instant.
    pub drive: DriveState,
    /// Hard stop torques on the physical axes (N.m).
    pub stop_torque: Vec6,
    /// Loading torque of each member (N.m): the torque the drive transmits to the arm
    /// through its physical axis, `N (net motor torque) - N^2 Jm a`. Equal to
    /// the arm's inverse dynamics for the actual motion minus any stop torque.
    pub member_torque: Vec6,
}

impl RobotSystem {
    /// Builds the dynamic model; `params` must have passed [`RobotParams::validate`].
    pub fn new(params: RobotParams) -> Self {
        let model = DynamicModel::new(&params);
        RobotSystem { params, model }
    }

    /// The dynamics at physical angles `q` and speeds `v` under `inputs`.
    /// `None` when the inertia matrix is singular (no inertia on some joint).
    ///
    /// A kernel (see [`crate::cpu`]): inlined into the integrator's entry points; called
    /// directly it runs the baseline compilation.
    #[inline(always)]
    pub fn evaluate(&self, q: &Vec6, v: &Vec6, inputs: &MotorInputs) -> Option<Evaluation> {
        self.evaluate_on(&contacts(&self.params, q, v), q, v, inputs)
    }

    /// [`evaluate`](Self::evaluate) with every hard stop held on its branch in `contacts`
    /// (the integrator's view within a step, see [`super::hard_stops`]); the same as
    /// `evaluate` when `contacts` are the state's own.
    #[inline(always)]
    pub fn evaluate_on(&self, contacts: &Contacts, q: &Vec6, v: &Vec6, inputs: &MotorInputs) -> Option<Evaluation> {
        self.evaluate_with(&self.model.rotations(q), contacts, q, v, inputs)
    }

    /// [`evaluate_on`](Self::evaluate_on) with the joint rotations of `q` given (the
    /// integrator's stages 2-4 turn those of stage 1, see [`JointRotations::turned_by`]).
    #[inline(always)]
    pub fn evaluate_with(
        &self,
        rot: &JointRotations,
        contacts: &Contacts,
        q: &Vec6,
        v: &Vec6,
        inputs: &MotorInputs,
    ) -> Option<Evaluation> {
        // forward_dynamics_crba, written out so that the drive train (the friction's tanh)
        // comes between the mass matrix and the inverse dynamics: every number is computed as
        // there, but in this order a 1 ms fmi2DoStep took 4 % less time than with the drive
        // train first (PERFORMANCE.md). Written through a closure, the gain was gone.
        let inertia = joint_inertia(&self.model, rot);
        let drive = drive_state(&self.params, v, inputs);
        let stop_torque = stop_torques_on(&self.params, contacts, q, v);
        let bias = rnea(&self.model, rot, v, &Vec6::zeros(), &self.model.gravity);
        let a = ldlt_solve(&inertia, &(drive.joint_torque + stop_torque - bias))?;
        let member_torque = drive.joint_torque - self.model.armature.component_mul(&a);
        Some(Evaluation { a, drive, stop_torque, member_torque })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::forward_dynamics::forward_dynamics_crba;
    use crate::robot::test_support::pseudo_random_vec6;

    /// `evaluate_on` writes out `forward_dynamics_crba` in another order (for speed): the
    /// same accelerations to the bit, in and out of the hard stops.
    #[test]
    fn the_evaluation_s_accelerations_are_forward_dynamics_crba_to_the_bit() {
        let system = RobotSystem::new(RobotParams::default());
        let mut seed = 11u64;
        let mut in_a_stop = 0;
        for _ in 0..1000 {
            let (q, v) = (pseudo_random_vec6(&mut seed, 3.0), pseudo_random_vec6(&mut seed, 3.0));
            let inputs = MotorInputs {
                drive_torque: pseudo_random_vec6(&mut seed, 5.0),
                friction_torque: pseudo_random_vec6(&mut seed, 0.5),
            };
            let e = system.evaluate(&q, &v, &inputs).unwrap();
            in_a_stop += (e.stop_torque != Vec6::zeros()) as usize;
            let tau = e.drive.joint_torque + e.stop_torque;
            let reference = forward_dynamics_crba(&system.model, &q, &v, &tau).unwrap();
            assert_eq!(e.a.map(f64::to_bits), reference.map(f64::to_bits), "q = {q}, v = {v}");
        }
        assert!(in_a_stop > 100, "only {in_a_stop} of the states are in a stop");
    }
}
