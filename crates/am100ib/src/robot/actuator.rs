//! Actuator limits: the largest torque each servo drive can put on its motor shaft.
//!
//! A servo amplifier limits the motor current, and with it the torque, to the motor's
//! peak (maximum) torque: a command beyond it is delivered as the peak torque, with the
//! command's sign. [`TorqueLimits::saturate`] does that per axis and says which axes were
//! limited. The controller clips its command with it (a real controller's torque command
//! cannot ask for more than the amplifier gives), and the robot FMU clips the driving
//! torque it is given (its parameters `drive[i].peakTorque`, [`DEFAULT_PEAK_TORQUE`] by
//! default; output `drive[i].saturated`; each episode, [`SaturationEpisodes`], logged once),
//! so that an unrealistic input (a co-simulation start transient, a runaway controller)
//! moves the arm as the real drives would.
//!
//! The limit acts on the driving torque alone (the robot's `drive[i].torque`), on the
//! motor side. The paper's friction input is not produced by the drive and is not limited.
//!
//! # Default peak torques (estimates)
//! FANUC publishes no motor data for the AM100iB. The drive estimates of the parameter
//! table assume servos of the alpha-iS 8 class on J1-J3 (rated ~8 N.m) and of the
//! beta/alpha-iS 1-2 class on J4-J6 (rated ~1.5 N.m). AC servo amplifiers typically
//! allow about three times the rated torque for accelerating (an assumption for this
//! class, not a FANUC figure), so the defaults are 24 N.m (J1-J3) and 4.5 N.m (J4-J6).
//! Through the gears (160, 150, 140, 60, 60, 46) that is 3840, 3600, 3360, 270, 270 and
//! 207 N.m at the joints. The stretched arm with the rated 6 kg needs 395 N.m on J2 and
//! 89 N.m on J3 to hold still (2.6 and 0.64 N.m on the motors); the paper's motions at
//! 100 % override need at most a few N.m on J1-J3 and a fraction of a N.m on the wrist.
//! The limits are far from the normal motion and clip only what no drive could deliver
//! (a start transient of hundreds of N.m, a diverging loop).

use super::motor_inputs::MotorInputs;
use super::{Vec6, N_JOINTS};

/// Default peak motor torque of each drive (N.m, motor side); reasoning in the module doc.
pub const DEFAULT_PEAK_TORQUE: [f64; N_JOINTS] = [24.0, 24.0, 24.0, 4.5, 4.5, 4.5];

/// Where [`DEFAULT_PEAK_TORQUE`] comes from, for the parameter table.
pub const SRC_PEAK_TORQUE: &str = "estimate: about 3 times the rated torque of the servo class assumed for the \
     other drive estimates (alpha-iS 8 class ~8 N.m on J1-J3, beta/alpha-iS 1-2 class ~1.5 N.m on J4-J6), the short-time \
     overload AC servo amplifiers typically allow for accelerating; 24 N.m on J2 is 3600 N.m at the joint, about 9 times \
     the 395 N.m that the stretched arm with 6 kg needs to hold still";

/// Peak driving torque of each motor shaft (N.m, > 0; `f64::INFINITY` = no limit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorqueLimits {
    /// Peak torque of each drive on its motor shaft (N.m).
    pub peak: Vec6,
}

/// A torque after [`TorqueLimits::saturate`]: the torque delivered and which axes were limited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Saturated {
    /// The torque delivered (N.m).
    pub torque: Vec6,
    /// `active[i]`: the command of axis `i` was beyond its peak torque and was clipped.
    pub active: [bool; N_JOINTS],
}

impl Saturated {
    /// Whether any axis was limited.
    pub fn any(&self) -> bool {
        self.active.iter().any(|a| *a)
    }
}

/// A peak torque that is not > 0 ([`TorqueLimits::validate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakTorqueError {
    /// The drive, 1-based.
    pub drive: usize,
    /// Its peak torque (N.m).
    pub value: f64,
}

impl std::fmt::Display for PeakTorqueError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "drive[{}].peakTorque = {} N.m: a drive needs a peak torque > 0 (for no limit, a large value; +inf in the library)",
            self.drive, self.value
        )
    }
}

impl std::error::Error for PeakTorqueError {}

impl TorqueLimits {
    /// No limit on any axis.
    pub const NONE: TorqueLimits = TorqueLimits {
        peak: Vec6::new(f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY),
    };

    /// `Ok` when every peak torque is > 0 (`+inf` allowed, NaN not).
    pub fn validate(&self) -> Result<(), PeakTorqueError> {
        match self.peak.iter().position(|p| p.is_nan() || *p <= 0.0) {
            Some(i) => Err(PeakTorqueError { drive: i + 1, value: self.peak[i] }),
            None => Ok(()),
        }
    }

    /// Each component of `torque` clipped to `[-peak_i, peak_i]`. A NaN stays NaN (it
    /// is refused where it enters, and must not be hidden as a peak torque here).
    #[inline]
    pub fn saturate(&self, torque: &Vec6) -> Saturated {
        let mut active = [false; N_JOINTS];
        let torque = Vec6::from_fn(|i, _| {
            let (t, p) = (torque[i], self.peak[i]);
            if t > p {
                active[i] = true;
                p
            } else if t < -p {
                active[i] = true;
                -p
            } else {
                t
            }
        });
        Saturated { torque, active }
    }

    /// `inputs` with the driving torque saturated (the friction input is not the drive's
    /// and passes unchanged), and which axes were limited.
    pub fn apply(&self, inputs: &MotorInputs) -> (MotorInputs, [bool; N_JOINTS]) {
        let s = self.saturate(&inputs.drive_torque);
        (MotorInputs { drive_torque: s.torque, friction_torque: inputs.friction_torque }, s.active)
    }
}

impl Default for TorqueLimits {
    /// [`DEFAULT_PEAK_TORQUE`].
    fn default() -> Self {
        TorqueLimits { peak: Vec6::from(DEFAULT_PEAK_TORQUE) }
    }
}

/// Episodes of saturation per axis, so that a model can report each once: an episode
/// begins when an axis becomes limited and ends when it no longer is.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SaturationEpisodes {
    active: [bool; N_JOINTS],
}

impl SaturationEpisodes {
    /// Records the axes limited now; returns those whose episode begins with this call.
    pub fn update(&mut self, active: &[bool; N_JOINTS]) -> [bool; N_JOINTS] {
        let begun = std::array::from_fn(|i| active[i] && !self.active[i]);
        self.active = *active;
        begun
    }

    /// Axes limited at the last [`SaturationEpisodes::update`].
    pub fn active(&self) -> &[bool; N_JOINTS] {
        &self.active
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clips_each_axis_to_its_peak_with_the_commands_sign() {
        let limits = TorqueLimits::default();
        let s = limits.saturate(&Vec6::new(757.0, -30.0, 23.9, -4.5, 4.6, 0.0));
        assert_eq!(s.torque, Vec6::new(24.0, -24.0, 23.9, -4.5, 4.5, 0.0));
        assert_eq!(s.active, [true, true, false, false, true, false]);
        assert!(s.any());
        let none = TorqueLimits::NONE.saturate(&Vec6::repeat(1e12));
        assert_eq!(none.torque, Vec6::repeat(1e12));
        assert!(!none.any());
    }

    #[test]
    fn nan_is_not_hidden_and_only_the_drive_torque_is_limited() {
        let s = TorqueLimits::default().saturate(&Vec6::new(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0));
        assert!(s.torque[0].is_nan() && !s.active[0]);
        let inputs = MotorInputs { drive_torque: Vec6::repeat(100.0), friction_torque: Vec6::repeat(-100.0) };
        let (applied, active) = TorqueLimits::default().apply(&inputs);
        assert_eq!(applied.drive_torque, Vec6::from(DEFAULT_PEAK_TORQUE));
        assert_eq!(applied.friction_torque, inputs.friction_torque);
        assert_eq!(active, [true; N_JOINTS]);
    }

    #[test]
    fn refuses_limits_that_are_not_positive() {
        assert!(TorqueLimits::default().validate().is_ok());
        assert!(TorqueLimits::NONE.validate().is_ok());
        let mut l = TorqueLimits::default();
        l.peak[4] = 0.0;
        assert!(l
            .validate()
            .unwrap_err()
            .to_string()
            .contains("drive[5].peakTorque = 0 N.m: a drive needs a peak torque > 0"));
        l.peak[4] = f64::NAN;
        assert!(l.validate().unwrap_err().to_string().contains("drive[5].peakTorque = NaN N.m"));
    }

    #[test]
    fn an_episode_is_reported_once_when_it_begins() {
        let mut e = SaturationEpisodes::default();
        let on = [true, false, false, false, false, false];
        assert_eq!(e.update(&on), on);
        assert_eq!(e.update(&on), [false; N_JOINTS], "still the same episode");
        assert_eq!(e.update(&[false; N_JOINTS]), [false; N_JOINTS]);
        assert_eq!(e.update(&on), on, "a new episode");
        assert_eq!(e.active(), &on);
    }

    #[test]
    fn defaults_clear_the_static_need_of_the_stretched_arm_with_the_rated_payload() {
        // J2 = 90 deg, J3 = 0 (arm stretched forward), 6 kg at the flange: the holding
        // torques of the model on the motors, gravity and friction at rest only.
        use crate::robot::forward_dynamics::inverse_dynamics;
        use crate::robot::joints::controller_to_physical;
        let mut params = super::super::RobotParams::default();
        params.payload.mass = 6.0;
        let model = super::super::DynamicModel::new(&params);
        let q = controller_to_physical(&Vec6::new(0.0, 90f64.to_radians(), 0.0, 0.0, 0.0, 0.0));
        let at_joint = inverse_dynamics(&model, &q, &Vec6::zeros(), &Vec6::zeros());
        let motor = Vec6::from_fn(|i, _| (at_joint[i] / params.drives[i].ratio).abs() + params.drives[i].coulomb);
        // The module doc's figures: 2.6 N.m (J2) and 0.64 N.m (J3) on the motors.
        assert!((2.5..2.8).contains(&(at_joint[1].abs() / params.drives[1].ratio)), "J2 {}", at_joint[1]);
        assert!((0.6..0.7).contains(&(at_joint[2].abs() / params.drives[2].ratio)), "J3 {}", at_joint[2]);
        let limits = TorqueLimits::default();
        for i in 0..N_JOINTS {
            assert!(
                motor[i] < limits.peak[i] / 5.0,
                "J{}: {} N.m against a peak of {}",
                i + 1,
                motor[i],
                limits.peak[i]
            );
        }
    }
}
