//! Computed-torque control: the motor torques (`drive[i].torque` of the robot FMU) that
//! make the robot follow a reference, from the inverse dynamics of the same model.
//!
//! On the physical axes (the J3 note, `robot/joints.rs`; references and measurements arrive
//! in controller angles and are converted with [`controller_to_physical`]):
//!
//! ```text
//! e        = theta_ref - theta,   e_dot = theta_dot_ref - theta_dot
//! v        = theta_ddot_ref + Kp e + Kd e_dot                          (rad/s2)
//! tau_j    = inverse_dynamics(theta_ref, theta_dot_ref, v)             (arm + N^2 Jm v)
//! tau_i    = tau_j,i / N_i + friction_i(N_i theta_dot_ref,i)           (motor shaft i)
//! ```
//!
//! The friction term is the model's internal friction (`viscous w + coulomb tanh(w / w_c)`)
//! at the reference motor speed, so the drive torque cancels it as a feedforward.
//! The inverse dynamics is evaluated on the reference state, not the measured one: the
//! feedforward then depends on the reference alone (no measurement noise through the
//! nonlinear terms, and it could be tabulated in advance); with tracking errors of
//! thousandths of a degree the difference from the textbook form, which linearises at
//! the measured state, is second order in the error.
//!
//! The command is then limited to the drives' peak torques ([`TorqueLimits`]): a real
//! controller cannot ask its amplifiers for more. The paper's motions stay far below
//! the limits; they act only on what no drive could deliver.
//!
//! # Gains
//! With the model exact, the error obeys `e'' + Kd e' + Kp e = 0` per axis (to first
//! order), so `Kp` and `Kd` are in acceleration units (1/s2, 1/s) and the same for every
//! axis whatever its inertia. The default places both poles at `w = 2 pi 10 Hz`
//! (critically damped, no overshoot): `Kp = w^2 = 3948 1/s2`, `Kd = 2 w = 125.7 1/s`.
//! Why 10 Hz: the controller runs at 1 kHz, 100 times the bandwidth, so a zero-order
//! hold (half a period of delay, 1.8 deg of phase at 10 Hz) or even a whole period of
//! delay from a co-simulation master costs little margin; the first structural modes of
//! a robot of this size lie around 10-20 Hz, and a real servo loop stays below them
//! (this model is rigid, so higher gains would track better here, but not on the robot).
//! The remaining tracking error comes from the hold: over a 1 ms step the torque lags
//! the reference acceleration by about `jerk * h / 2`, which the loop turns into an
//! error of about `jerk * h / (2 Kp)`.

use super::reference::Reference;
use super::ControlError;
use crate::robot::actuator::TorqueLimits;
use crate::robot::drive::internal_friction;
use crate::robot::forward_dynamics::inverse_dynamics;
use crate::robot::joints::controller_to_physical;
use crate::robot::params::{DriveParams, RobotParams};
use crate::robot::{DynamicModel, Vec6, N_JOINTS};

/// Natural frequency (Hz) of the default gains.
pub const DEFAULT_BANDWIDTH_HZ: f64 = 10.0;

/// PD gains on the physical axes in acceleration units: `kp` in 1/s2, `kd` in 1/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Proportional gain of each joint (1/s2).
    pub kp: Vec6,
    /// Derivative gain of each joint (1/s).
    pub kd: Vec6,
}

impl Gains {
    /// Both poles of every axis at `frequency_hz` (critically damped):
    /// `kp = w^2`, `kd = 2 w`, `w = 2 pi frequency_hz`.
    pub fn critically_damped(frequency_hz: f64) -> Gains {
        let w = 2.0 * std::f64::consts::PI * frequency_hz;
        Gains { kp: Vec6::repeat(w * w), kd: Vec6::repeat(2.0 * w) }
    }

    /// `Ok` when every gain is finite and >= 0.
    pub fn validate(&self) -> Result<(), ControlError> {
        for (name, g) in [("kp", &self.kp), ("kd", &self.kd)] {
            if let Some(i) = g.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
                return Err(ControlError::Gain { name, joint: i + 1, value: g[i] });
            }
        }
        Ok(())
    }
}

impl Default for Gains {
    /// [`Gains::critically_damped`] at [`DEFAULT_BANDWIDTH_HZ`].
    fn default() -> Self {
        Gains::critically_damped(DEFAULT_BANDWIDTH_HZ)
    }
}

/// The control law for one parameter set (the controller's model of the robot).
#[derive(Debug, Clone, PartialEq)]
pub struct ComputedTorque {
    model: DynamicModel,
    drives: [DriveParams; N_JOINTS],
    gains: Gains,
    limits: TorqueLimits,
}

impl ComputedTorque {
    /// Refuses a parameter set that fails [`RobotParams::validate`] and invalid gains.
    /// The command is limited to the default peak torques ([`TorqueLimits::default`]);
    /// [`ComputedTorque::with_limits`] sets others.
    pub fn new(params: &RobotParams, gains: Gains) -> Result<Self, ControlError> {
        params.validate()?;
        gains.validate()?;
        Ok(ComputedTorque {
            model: DynamicModel::new(params),
            drives: params.drives,
            gains,
            limits: TorqueLimits::default(),
        })
    }

    /// The same law with its command limited to `limits` (the drives' peak torques);
    /// refuses limits that fail [`TorqueLimits::validate`].
    pub fn with_limits(self, limits: TorqueLimits) -> Result<Self, ControlError> {
        limits.validate()?;
        Ok(ComputedTorque { limits, ..self })
    }

    /// The gains of the law.
    pub fn gains(&self) -> &Gains {
        &self.gains
    }

    /// The peak torques the command is limited to.
    pub fn limits(&self) -> &TorqueLimits {
        &self.limits
    }

    /// Driving torque of each motor (N.m) for the measured angles and speeds and the
    /// reference `(angle, speed, acceleration)`, all in controller angles (rad, rad/s,
    /// rad/s2), as the robot FMU outputs them and [`super::Trajectory::sample`] gives them:
    /// [`ComputedTorque::demand`] within the drives' peak torques.
    pub fn motor_torques(&self, measured_angle: &Vec6, measured_speed: &Vec6, reference: &Reference) -> Vec6 {
        self.limits.saturate(&self.demand(measured_angle, measured_speed, reference)).torque
    }

    /// The torque the control law asks for, before the drives' peak torques limit it.
    pub fn demand(&self, measured_angle: &Vec6, measured_speed: &Vec6, reference: &Reference) -> Vec6 {
        let theta_ref = controller_to_physical(&reference.0);
        let theta_dot_ref = controller_to_physical(&reference.1);
        let theta_ddot_ref = controller_to_physical(&reference.2);
        let e = theta_ref - controller_to_physical(measured_angle);
        let e_dot = theta_dot_ref - controller_to_physical(measured_speed);
        let v = theta_ddot_ref + self.gains.kp.component_mul(&e) + self.gains.kd.component_mul(&e_dot);
        let tau_joint = inverse_dynamics(&self.model, &theta_ref, &theta_dot_ref, &v);
        Vec6::from_fn(|i, _| {
            let d = &self.drives[i];
            tau_joint[i] / d.ratio + internal_friction(d, d.ratio * theta_dot_ref[i])
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::joints::physical_to_controller;
    use crate::robot::motor_inputs::MotorInputs;
    use crate::robot::system::RobotSystem;

    #[test]
    fn on_the_reference_the_robot_gets_the_reference_acceleration() {
        // Exact model, measured state = reference: the robot's forward dynamics under the
        // computed motor torques return the reference acceleration (friction included).
        let params = RobotParams::default();
        let law = ComputedTorque::new(&params, Gains::default()).unwrap();
        let system = RobotSystem::new(params);
        let q = Vec6::new(0.3, -0.4, 0.5, 0.2, -0.9, 1.1);
        let qd = Vec6::new(1.0, -0.8, 1.2, 3.0, -2.0, 4.0);
        let qdd = Vec6::new(2.0, 3.0, -4.0, 10.0, -5.0, 8.0);
        let tau = law.motor_torques(&q, &qd, &(q, qd, qdd));
        let inputs = MotorInputs { drive_torque: tau, friction_torque: Vec6::zeros() };
        let e = system.evaluate(&controller_to_physical(&q), &controller_to_physical(&qd), &inputs).unwrap();
        let got = physical_to_controller(&e.a);
        assert!((got - qdd).norm() < 1e-9 * qdd.norm(), "{got} vs {qdd}");
    }

    #[test]
    fn feedback_is_pd_in_acceleration_on_the_physical_axes() {
        // At rest, without gravity and friction, a small J2 error alone gives
        // M(q) [kp e] on the physical axes: J2's controller error is an error of theta2
        // and of theta3 = J2 + J3.
        let mut params = RobotParams { gravity: crate::robot::Vec3::zeros(), ..RobotParams::default() };
        for d in params.drives.iter_mut() {
            d.viscous = 0.0;
            d.coulomb = 0.0;
        }
        let gains = Gains::critically_damped(10.0);
        let law = ComputedTorque::new(&params, gains).unwrap();
        let system = RobotSystem::new(params);
        let q = Vec6::new(0.3, -0.4, 0.5, 0.2, -0.9, 1.1);
        let err = 1e-3;
        let mut measured = q;
        measured[1] -= err;
        let tau = law.motor_torques(&measured, &Vec6::zeros(), &(q, Vec6::zeros(), Vec6::zeros()));
        let inputs = MotorInputs { drive_torque: tau, friction_torque: Vec6::zeros() };
        // The forward dynamics at the reference pose give back kp e exactly.
        let acc = system.evaluate(&controller_to_physical(&q), &Vec6::zeros(), &inputs).unwrap().a;
        let expected = Vec6::new(0.0, 1.0, 1.0, 0.0, 0.0, 0.0) * gains.kp[1] * err;
        assert!((acc - expected).norm() < 1e-9 * expected.norm(), "{acc} vs {expected}");
    }

    #[test]
    fn default_gains_and_refusals() {
        let g = Gains::default();
        let w = 2.0 * std::f64::consts::PI * 10.0;
        assert!((g.kp[0] - w * w).abs() < 1e-9 && (g.kd[5] - 2.0 * w).abs() < 1e-12);
        let mut bad = g;
        bad.kd[3] = -1.0;
        assert!(ComputedTorque::new(&RobotParams::default(), bad)
            .unwrap_err()
            .to_string()
            .contains("gain kd of joint 4 is -1"));
        bad.kd[3] = 1.0;
        bad.kp[0] = f64::NAN;
        assert!(ComputedTorque::new(&RobotParams::default(), bad)
            .unwrap_err()
            .to_string()
            .contains("gain kp of joint 1 is NaN"));
        let mut p = RobotParams::default();
        p.limits[0].lower = p.limits[0].upper;
        assert!(ComputedTorque::new(&p, g).is_err());
    }
}
