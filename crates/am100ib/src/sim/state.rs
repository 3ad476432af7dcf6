//! What the integrator carries from step to step.

use crate::robot::dynamics::JointRotations;
use crate::robot::hard_stops::Contacts;
use crate::robot::motor::CurrentLoad;
use crate::robot::motor_inputs::MotorInputs;
use crate::robot::system::{Evaluation, RobotSystem};
use crate::robot::{Vec6, N_JOINTS};

/// The continuous state: physical joint angles and speeds, plus five energy integrals
/// integrated with the same scheme so that they are consistent with the motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Physical joint angles (rad), not the controller's (the J3 note, `robot/joints.rs`).
    pub q: Vec6,
    /// Physical joint speeds (rad/s).
    pub v: Vec6,
    /// Work done by the six driving torques on the motor shafts since the start (J).
    pub drive_work: f64,
    /// Energy dissipated by friction since the start (J): the internal friction model
    /// minus the work of the friction inputs.
    pub friction_loss: f64,
    /// Work done on the arm by the hard stops since the start (J).
    pub stop_work: f64,
    /// Electrical energy drawn by the six motors since the start (J), `u i` integrated.
    pub electrical_energy: f64,
    /// Copper loss of the six motors since the start (J), `R i^2` integrated.
    pub copper_loss: f64,
}

/// Time derivative of a [`State`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rate {
    /// Rate of the joint angles: the speeds (rad/s).
    pub q: Vec6,
    /// Rate of the joint speeds: the accelerations (rad/s2).
    pub v: Vec6,
    /// Power of the driving torques (W).
    pub drive_power: f64,
    /// Power dissipated by friction (W).
    pub friction_power: f64,
    /// Power of the hard stops on the arm (W).
    pub stop_power: f64,
    /// Electrical power drawn by the motors (W).
    pub electrical_power: f64,
    /// Copper loss of the motors (W).
    pub copper_power: f64,
}

impl State {
    /// At angles `q` with speeds `v`, every energy integral zero.
    pub fn at_rest(q: Vec6, v: Vec6) -> Self {
        State { q, v, drive_work: 0.0, friction_loss: 0.0, stop_work: 0.0, electrical_energy: 0.0, copper_loss: 0.0 }
    }

    /// `self + h * rate`.
    #[inline(always)]
    pub fn advanced(&self, h: f64, rate: &Rate) -> State {
        State {
            q: self.q + rate.q * h,
            v: self.v + rate.v * h,
            drive_work: self.drive_work + rate.drive_power * h,
            friction_loss: self.friction_loss + rate.friction_power * h,
            stop_work: self.stop_work + rate.stop_power * h,
            electrical_energy: self.electrical_energy + rate.electrical_power * h,
            copper_loss: self.copper_loss + rate.copper_power * h,
        }
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(self.v.iter()).all(|v| v.is_finite())
            && self.drive_work.is_finite()
            && self.friction_loss.is_finite()
            && self.stop_work.is_finite()
            && self.electrical_energy.is_finite()
            && self.copper_loss.is_finite()
    }
}

/// The motor inputs, held constant over an integration call (zero-order hold), with
/// what they set whatever the motion: the motor currents and their copper loss.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldInputs {
    /// The motor inputs.
    pub motor: MotorInputs,
    /// The current and copper loss of each motor, set by its driving torque.
    pub loads: [CurrentLoad; N_JOINTS],
    /// Copper loss of the six motors (W).
    pub copper_power: f64,
}

impl HeldInputs {
    /// The held inputs `motor` of `system`.
    #[inline(always)]
    pub fn new(system: &RobotSystem, motor: &MotorInputs) -> Self {
        let loads: [CurrentLoad; N_JOINTS] =
            std::array::from_fn(|i| CurrentLoad::new(&system.params.motors[i], motor.drive_torque[i]));
        let copper_power = loads.iter().map(|l| l.copper_loss).sum();
        HeldInputs { motor: *motor, loads, copper_power }
    }
}

impl Rate {
    /// The rate of change of `state` under `held` inputs, the hard stops held on the
    /// branches `contacts`; `rotations` are the joint rotations of `state.q`.
    #[inline(always)]
    pub fn of(
        system: &RobotSystem,
        contacts: &Contacts,
        state: &State,
        rotations: &JointRotations,
        held: &HeldInputs,
    ) -> Option<Rate> {
        let e = system.evaluate_with(rotations, contacts, &state.q, &state.v, &held.motor)?;
        Some(Rate::from_evaluation(&e, state, held))
    }

    /// The rate of change of `state` from the evaluation `e` of its dynamics under `held`
    /// inputs ([`RobotSystem::evaluate_on`]): for a caller that keeps the evaluation for
    /// other uses too.
    #[inline(always)]
    pub fn from_evaluation(e: &Evaluation, state: &State, held: &HeldInputs) -> Rate {
        let inputs = &held.motor;
        let mut drive_power = 0.0;
        let mut friction_power = 0.0;
        let mut electrical_power = 0.0;
        for i in 0..N_JOINTS {
            let w = e.drive.motor_speed[i];
            drive_power += inputs.drive_torque[i] * w;
            friction_power += (e.drive.friction[i] - inputs.friction_torque[i]) * w;
            electrical_power += held.loads[i].power(w);
        }
        let copper_power = held.copper_power;
        Rate {
            q: state.v,
            v: e.a,
            drive_power,
            friction_power,
            stop_power: e.stop_torque.dot(&state.v),
            electrical_power,
            copper_power,
        }
    }

    /// Weighted sum `(a + 2b + 2c + d) / 6` of RK4.
    #[inline(always)]
    pub(crate) fn rk4_mean(a: &Rate, b: &Rate, c: &Rate, d: &Rate) -> Rate {
        let mix = |x: &Vec6, y: &Vec6, z: &Vec6, w: &Vec6| (x + (y + z) * 2.0 + w) / 6.0;
        let mix1 = |x: f64, y: f64, z: f64, w: f64| (x + 2.0 * (y + z) + w) / 6.0;
        Rate {
            q: mix(&a.q, &b.q, &c.q, &d.q),
            v: mix(&a.v, &b.v, &c.v, &d.v),
            drive_power: mix1(a.drive_power, b.drive_power, c.drive_power, d.drive_power),
            friction_power: mix1(a.friction_power, b.friction_power, c.friction_power, d.friction_power),
            stop_power: mix1(a.stop_power, b.stop_power, c.stop_power, d.stop_power),
            electrical_power: mix1(a.electrical_power, b.electrical_power, c.electrical_power, d.electrical_power),
            copper_power: mix1(a.copper_power, b.copper_power, c.copper_power, d.copper_power),
        }
    }
}
