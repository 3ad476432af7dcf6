//! What the robot's outputs are computed from, at one instant: the evaluation of the
//! equations of motion, and the groups of outputs that follow from it or from the link
//! poses. Each group is computed on its first read after a change and kept until the next
//! ([`Evaluated`]): a step costs the integration only, and `fmi2GetReal` computes what
//! the master reads, each group once however many of its outputs are read.

use std::cell::OnceCell;

use am100ib::robot::{
    electrics, hard_stops::Contacts, kinetic_energy, link_poses, physical_to_controller, potential_energy_of,
    tcp_pose_of, tcp_velocity_of, wpr_from_rotation, Evaluation, MotorInputs, RobotSystem, Vec3, Vec6, N_JOINTS,
};
use am100ib::sim::{Rate, State};

/// The outputs of one instant that follow from the evaluation of the equations of motion
/// (joint accelerations, loading torques) and from the drive train under the inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveOutputs {
    pub joint_acceleration: Vec6,
    pub joint_torque: Vec6,
    pub motor_torque: Vec6,
    pub motor_angle: Vec6,
    pub motor_speed: Vec6,
    pub motor_power: Vec6,
    pub motor_current: Vec6,
    pub motor_voltage: Vec6,
    pub motor_electrical_power: Vec6,
}

impl DriveOutputs {
    pub const NAN: DriveOutputs = {
        let n = Vec6::new(f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN);
        DriveOutputs {
            joint_acceleration: n,
            joint_torque: n,
            motor_torque: n,
            motor_angle: n,
            motor_speed: n,
            motor_power: n,
            motor_current: n,
            motor_voltage: n,
            motor_electrical_power: n,
        }
    };
}

/// The outputs of one instant that follow from the link poses: the TCP and the potential
/// energy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseOutputs {
    /// The TCP's position in WORLD (m).
    pub tcp_position: Vec3,
    /// Fanuc's W, P, R of the tool frame in WORLD (rad).
    pub tcp_wpr: Vec3,
    /// The TCP's linear velocity in WORLD (m/s).
    pub tcp_velocity: Vec3,
    pub potential_energy: f64,
}

impl PoseOutputs {
    pub const NAN: PoseOutputs = {
        let n = Vec3::new(f64::NAN, f64::NAN, f64::NAN);
        PoseOutputs { tcp_position: n, tcp_wpr: n, tcp_velocity: n, potential_energy: f64::NAN }
    };
}

am100ib::cpu::multiversion! {
    /// The dynamics at `state` under `inputs`, the hard stops on the branches `contacts`;
    /// `None` when the inertia matrix is singular.
    pub fn evaluate(system: &RobotSystem, contacts: &Contacts, state: &State, inputs: &MotorInputs) -> Option<Evaluation> {
        system.evaluate_on(contacts, &state.q, &state.v, inputs)
    }
}

am100ib::cpu::multiversion! {
    /// [`DriveOutputs`] at `state` under `inputs`, from the evaluation `e` of its dynamics.
    pub fn drive_outputs(system: &RobotSystem, e: &Evaluation, state: &State, inputs: &MotorInputs) -> DriveOutputs {
        let p = &system.params;
        let ratio = Vec6::from_fn(|i, _| p.drives[i].ratio);
        let el: [_; N_JOINTS] =
            std::array::from_fn(|i| electrics(&p.motors[i], inputs.drive_torque[i], e.drive.motor_speed[i]));
        DriveOutputs {
            joint_acceleration: physical_to_controller(&e.a),
            joint_torque: e.member_torque,
            motor_torque: e.member_torque.component_div(&ratio),
            motor_angle: state.q.component_mul(&ratio),
            motor_speed: e.drive.motor_speed,
            motor_power: inputs.drive_torque.component_mul(&e.drive.motor_speed),
            motor_current: Vec6::from_fn(|i, _| el[i].current),
            motor_voltage: Vec6::from_fn(|i, _| el[i].voltage),
            motor_electrical_power: Vec6::from_fn(|i, _| el[i].power),
        }
    }
}

am100ib::cpu::multiversion! {
    /// [`PoseOutputs`] at `state`.
    pub fn pose_outputs(system: &RobotSystem, state: &State) -> PoseOutputs {
        let p = &system.params;
        let links = link_poses(p, &state.q);
        let pose = tcp_pose_of(p, &links);
        let (v, _) = tcp_velocity_of(p, &links, &state.v);
        PoseOutputs {
            tcp_position: pose.position,
            tcp_wpr: wpr_from_rotation(&pose.rotation),
            tcp_velocity: v,
            potential_energy: potential_energy_of(&system.model, &links),
        }
    }
}

am100ib::cpu::multiversion! {
    /// The kinetic energy at `state` (a mass matrix of its own).
    pub fn kinetic_energy_at(system: &RobotSystem, state: &State) -> f64 {
        kinetic_energy(&system.model, &state.q, &state.v)
    }
}

/// The groups computed at the current parameters, state and inputs, each filled on its
/// first read; emptied by every change (a step, a set, a restored state). Each group is a
/// function of what it is computed from, so a value is the same bits whenever it is read.
///
/// Interior mutability (`OnceCell`) because reads take `&RobotFmu`: the variable table's
/// getters, [`fmi2_export::Direct::get`] and every other reader see a model that cannot be
/// stale, with no call to remember before reading.
#[derive(Debug, Clone, Default)]
pub struct Evaluated {
    /// The dynamics at the state and inputs, shared by the drive outputs and model
    /// exchange's derivatives. `None` when the inertia matrix is singular: then every
    /// output but the joint angles and speeds is NaN.
    pub evaluation: OnceCell<Option<Evaluation>>,
    pub drive_outputs: OnceCell<DriveOutputs>,
    pub pose_outputs: OnceCell<PoseOutputs>,
    pub kinetic_energy: OnceCell<f64>,
    /// Model exchange: the derivatives of the state (`None`: singular inertia matrix).
    pub rates: OnceCell<Option<Rate>>,
}

/// Derived data is no part of a model's value: two models with the same parameters, state
/// and inputs are equal whatever each has computed of it so far (`RobotFmu` derives
/// `PartialEq` for the tests that compare a restored model with its original).
impl PartialEq for Evaluated {
    fn eq(&self, _: &Evaluated) -> bool {
        true
    }
}
