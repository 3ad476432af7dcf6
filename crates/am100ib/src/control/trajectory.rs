//! Point-to-point reference trajectory in controller angles (J3 relative to the horizontal).
//!
//! Every moving joint follows the same time scaling `s(t)` from 0 to 1, so all of them
//! start and stop together and the pose moves along the straight line between start and
//! stop in joint space: `q(t) = start + (stop - start) s(t)`.
//!
//! # Time scaling: the quintic `s(u) = 10 u^3 - 15 u^4 + 6 u^5`, `u = t / T`
//! It is the lowest-degree polynomial with zero speed and zero acceleration at both ends
//! (six conditions, six coefficients), so the acceleration, and with it the computed
//! torque, is continuous everywhere, dwells included. A septic with zero jerk as well
//! would make the torque rate continuous too, but its peak speed is `2.1875 / T` against
//! the quintic's `1.875 / T`: at the same speed limit the motion takes 17 % longer, and the
//! model has no compliance that a jerk step could excite. A trapezoidal profile would
//! be shorter still but has acceleration steps (torque steps).
//!
//! Peaks of the quintic over a distance `d`: speed `1.875 d / T` (at `u = 1/2`),
//! acceleration `(10 / sqrt 3) d / T^2 = 5.7735 d / T^2` (at `u = 1/2 -+ sqrt(3)/6`),
//! jerk `60 d / T^3` (at the ends).
//!
//! # Duration
//! The shortest `T` that keeps every joint's peak speed within `override * maxSpeed`:
//! `T = max_i 1.875 |stop_i - start_i| / (override * maxSpeed_i)`. The joint that sets it
//! reaches exactly its (overridden) limit at mid-motion; the others stay below theirs.
//! The speed limits are the controller's (`joint[i].maxSpeed`, controller angles), as on
//! the controller, where the speed override scales every joint speed.

use super::motion_plan::MotionPlan;
use super::quintic::{quintic, QUINTIC_PEAK_SPEED};
use super::reference::Reference;
use super::ControlError;
use crate::robot::params::RobotParams;
use crate::robot::{Vec6, N_JOINTS};
use std::sync::{Arc, OnceLock};

/// A synchronised point-to-point motion with optional dwells, in controller angles; or a
/// planned program ([`MotionPlan`]) between the same dwells ([`Trajectory::program`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    start: Vec6,
    stop: Vec6,
    dwell_before: f64,
    /// Duration of the motion itself (s); zero when start equals stop.
    motion: f64,
    dwell_after: f64,
    /// The program the motion is, if it is one (shared: controllers are cloned).
    program: Option<Arc<MotionPlan>>,
}

/// The controller's maximum joint speeds of a parameter set (rad/s, controller angles).
pub fn max_speeds(params: &RobotParams) -> Vec6 {
    Vec6::from_fn(|i, _| params.limits[i].max_speed)
}

fn check_finite(what: &'static str, v: &Vec6) -> Result<(), ControlError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(ControlError::NotFinite { what, joint: i + 1, value: v[i] }),
        None => Ok(()),
    }
}

fn check_dwell(what: &'static str, d: f64) -> Result<(), ControlError> {
    if d.is_finite() && d >= 0.0 {
        Ok(())
    } else {
        Err(ControlError::Dwell { what, value: d })
    }
}

impl Trajectory {
    /// From `start` to `stop` (controller angles, rad), each joint within
    /// `override_fraction * max_speed` (rad/s), `override_fraction` in (0, 1]
    /// (1 = 100 % = the limits), resting `dwell_before` s at the start and `dwell_after` s
    /// at the stop.
    pub fn new(
        start: Vec6,
        stop: Vec6,
        max_speed: Vec6,
        override_fraction: f64,
        dwell_before: f64,
        dwell_after: f64,
    ) -> Result<Self, ControlError> {
        check_finite("the start angle", &start)?;
        check_finite("the stop angle", &stop)?;
        if !(override_fraction > 0.0 && override_fraction <= 1.0) {
            return Err(ControlError::SpeedOverride(override_fraction));
        }
        check_dwell("the dwell before the motion", dwell_before)?;
        check_dwell("the dwell after the motion", dwell_after)?;
        let mut motion: f64 = 0.0;
        for i in 0..N_JOINTS {
            let distance = (stop[i] - start[i]).abs();
            if distance == 0.0 {
                continue;
            }
            let v = max_speed[i];
            if !(v.is_finite() && v > 0.0) {
                return Err(ControlError::MaxSpeed { joint: i + 1, value: v });
            }
            motion = motion.max(QUINTIC_PEAK_SPEED * distance / (override_fraction * v));
        }
        Ok(Trajectory { start, stop, dwell_before, motion, dwell_after, program: None })
    }

    /// A planned program, resting `dwell_before` s at its start and `dwell_after` s at its end.
    /// Given as an `Arc`, a plan kept elsewhere is shared, not copied (its samples are a
    /// few hundred kB for a minute of Cartesian moves).
    pub fn program(
        plan: impl Into<Arc<MotionPlan>>,
        dwell_before: f64,
        dwell_after: f64,
    ) -> Result<Self, ControlError> {
        check_dwell("the dwell before the motion", dwell_before)?;
        check_dwell("the dwell after the motion", dwell_after)?;
        let plan = plan.into();
        let (start, stop, motion) = (*plan.start(), plan.stop(), plan.duration());
        Ok(Trajectory { start, stop, dwell_before, motion, dwell_after, program: Some(plan) })
    }

    /// The program, when the trajectory is one.
    pub fn plan(&self) -> Option<&MotionPlan> {
        self.program.as_deref()
    }

    /// The paper's experiment `no` (1..=11) from its start pose to its stop pose.
    pub fn experiment(
        no: usize,
        max_speed: Vec6,
        override_fraction: f64,
        dwell_before: f64,
        dwell_after: f64,
    ) -> Result<Self, ControlError> {
        let (start, stop) = experiment(no)?;
        Trajectory::new(start, stop, max_speed, override_fraction, dwell_before, dwell_after)
    }

    /// Whole duration: dwell before, motion, dwell after (s).
    pub fn duration(&self) -> f64 {
        self.dwell_before + self.motion + self.dwell_after
    }

    /// Duration of the motion alone (s).
    pub fn motion_duration(&self) -> f64 {
        self.motion
    }

    /// Time at which the motion starts (the dwell before it), s.
    pub fn motion_start(&self) -> f64 {
        self.dwell_before
    }

    /// The start pose (controller angles, rad).
    pub fn start(&self) -> &Vec6 {
        &self.start
    }

    /// The stop pose (controller angles, rad).
    pub fn stop(&self) -> &Vec6 {
        &self.stop
    }

    /// `Ok` when the start and stop poses are within the joint limits of `params`
    /// (controller angles). The motion stays between them (`s` is monotonic from 0 to 1),
    /// so the whole trajectory then is.
    pub fn check_limits(&self, params: &RobotParams) -> Result<(), ControlError> {
        for (what, pose) in [("start", &self.start), ("stop", &self.stop)] {
            for i in 0..N_JOINTS {
                let lim = &params.limits[i];
                if pose[i] < lim.lower || pose[i] > lim.upper {
                    return Err(ControlError::OutsideLimits {
                        what,
                        joint: i + 1,
                        angle: pose[i],
                        lower: lim.lower,
                        upper: lim.upper,
                    });
                }
            }
        }
        Ok(())
    }

    /// Reference angle, speed and acceleration at time `t` (s, from the start of the
    /// first dwell), controller angles. Before the motion: the start pose at rest; after
    /// it: the stop pose at rest.
    pub fn sample(&self, t: f64) -> Reference {
        if let Some(plan) = &self.program {
            return plan.sample(t - self.dwell_before);
        }
        let u = if self.motion > 0.0 { (t - self.dwell_before) / self.motion } else { 1.0 };
        if u <= 0.0 {
            return (self.start, Vec6::zeros(), Vec6::zeros());
        }
        if u >= 1.0 {
            return (self.stop, Vec6::zeros(), Vec6::zeros());
        }
        let (s, ds, dds) = quintic(u, self.motion);
        let d = self.stop - self.start;
        (self.start + d * s, d * ds, d * dds)
    }
}

/// Number of the paper's motion experiments.
pub const EXPERIMENT_COUNT: usize = 11;

/// The paper's recorded motions (its second "Table 5"), deg, controller convention.
const EXPERIMENTS_CSV: &str = include_str!("../../data/experiments.csv");

fn parse_experiments(text: &str) -> Result<Vec<(Vec6, Vec6)>, String> {
    let mut rows = Vec::new();
    for line in text.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') || line.starts_with("no,") {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != 1 + 2 * N_JOINTS {
            return Err(format!("experiments.csv: `{line}` has {} fields, not {}", fields.len(), 1 + 2 * N_JOINTS));
        }
        let number = |s: &str| s.parse::<f64>().map_err(|e| format!("experiments.csv: `{s}` in `{line}`: {e}"));
        if number(fields[0])? != (rows.len() + 1) as f64 {
            return Err(format!("experiments.csv: row `{line}` is not experiment {}", rows.len() + 1));
        }
        let mut start = Vec6::zeros();
        let mut stop = Vec6::zeros();
        for i in 0..N_JOINTS {
            start[i] = number(fields[1 + 2 * i])?.to_radians();
            stop[i] = number(fields[2 + 2 * i])?.to_radians();
        }
        rows.push((start, stop));
    }
    if rows.len() != EXPERIMENT_COUNT {
        return Err(format!("experiments.csv has {} experiments, not {EXPERIMENT_COUNT}", rows.len()));
    }
    Ok(rows)
}

/// Start and stop pose (controller angles, rad) of the paper's experiment `no`, 1..=11.
pub fn experiment(no: usize) -> Result<(Vec6, Vec6), ControlError> {
    static ROWS: OnceLock<Vec<(Vec6, Vec6)>> = OnceLock::new();
    let rows = ROWS.get_or_init(|| parse_experiments(EXPERIMENTS_CSV).expect("the embedded experiments.csv parses"));
    if (1..=EXPERIMENT_COUNT).contains(&no) {
        Ok(rows[no - 1])
    } else {
        Err(ControlError::NoSuchExperiment(no))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(v: [f64; 6]) -> Vec6 {
        Vec6::from(v.map(f64::to_radians))
    }

    fn default_speeds() -> Vec6 {
        max_speeds(&RobotParams::default())
    }

    #[test]
    fn limiting_joint_peaks_at_its_overridden_speed_and_the_others_stay_below() {
        for no in 1..=EXPERIMENT_COUNT {
            for ovr in [1.0, 0.5, 0.1] {
                let v = default_speeds();
                let tr = Trajectory::experiment(no, v, ovr, 0.2, 0.3).unwrap();
                let (_, peak, _) = tr.sample(tr.motion_start() + 0.5 * tr.motion_duration());
                let ratio = Vec6::from_fn(|i, _| peak[i].abs() / (ovr * v[i]));
                assert!((ratio.max() - 1.0).abs() < 1e-9, "experiment {no} at {ovr}: {ratio}");
                // The peak is the maximum: nowhere faster than the limit.
                let n = 2000;
                for k in 0..=n {
                    let (_, qd, _) = tr.sample(tr.duration() * k as f64 / n as f64);
                    for i in 0..N_JOINTS {
                        assert!(qd[i].abs() <= ovr * v[i] * (1.0 + 1e-12), "experiment {no}, joint {}", i + 1);
                    }
                }
            }
        }
    }

    #[test]
    fn experiment_1_is_set_by_j1() {
        let tr = Trajectory::experiment(1, default_speeds(), 1.0, 0.0, 0.0).unwrap();
        // J1: 120 deg at 150 deg/s -> 1.875 * 120 / 150 = 1.5 s.
        assert!((tr.motion_duration() - 1.5).abs() < 1e-12, "{}", tr.motion_duration());
        let tr = Trajectory::experiment(1, default_speeds(), 0.5, 0.0, 0.0).unwrap();
        assert!((tr.motion_duration() - 3.0).abs() < 1e-12);
    }

    #[test]
    fn acceleration_is_continuous_and_speed_and_acceleration_are_derivatives() {
        let tr = Trajectory::experiment(1, default_speeds(), 1.0, 0.25, 0.25).unwrap();
        let d = tr.stop() - tr.start();
        let t_m = tr.motion_duration();
        let jerk_max = 60.0 * d.abs().max() / t_m.powi(3);
        let h = 1e-5;
        let n = (tr.duration() / h).ceil() as usize + 10;
        let mut prev = tr.sample(-5.0 * h);
        for k in -4..n as i64 {
            let t = k as f64 * h;
            let cur = tr.sample(t);
            // No jump: the acceleration changes by at most the peak jerk times the step,
            // across the start and the end of the motion as well.
            assert!((cur.2 - prev.2).abs().max() <= jerk_max * h * (1.0 + 1e-6), "jump in acceleration at t = {t}");
            // Central differences of angle and speed match speed and acceleration (to
            // O(h^2), or O(jerk h) where the jerk steps: at the start and end of the motion).
            let (a, b) = (tr.sample(t - h), tr.sample(t + h));
            assert!(((b.0 - a.0) / (2.0 * h) - cur.1).abs().max() < 1e-6, "speed at t = {t}");
            assert!(((b.1 - a.1) / (2.0 * h) - cur.2).abs().max() < jerk_max * h, "acceleration at t = {t}");
            prev = cur;
        }
        // Exactly at rest at both poses.
        assert_eq!(tr.sample(0.0), (*tr.start(), Vec6::zeros(), Vec6::zeros()));
        assert_eq!(tr.sample(0.25 + t_m), (*tr.stop(), Vec6::zeros(), Vec6::zeros()));
        assert_eq!(tr.sample(1e9), (*tr.stop(), Vec6::zeros(), Vec6::zeros()));
    }

    #[test]
    fn no_motion_is_only_the_dwells() {
        let p = deg([10.0, 20.0, 30.0, 0.0, 0.0, 0.0]);
        let tr = Trajectory::new(p, p, Vec6::zeros(), 1.0, 0.5, 0.25).unwrap();
        assert_eq!(tr.motion_duration(), 0.0);
        assert_eq!(tr.duration(), 0.75);
        assert_eq!(tr.sample(0.6), (p, Vec6::zeros(), Vec6::zeros()));
    }

    #[test]
    fn bad_values_are_refused_by_name() {
        let (a, b) = experiment(1).unwrap();
        let v = default_speeds();
        let err = |r: Result<Trajectory, ControlError>| r.unwrap_err().to_string();
        assert!(err(Trajectory::new(a, b, v, 0.0, 0.0, 0.0)).contains("speed override is 0"));
        assert!(err(Trajectory::new(a, b, v, 1.5, 0.0, 0.0)).contains("speed override is 1.5"));
        assert!(err(Trajectory::new(a, b, v, f64::NAN, 0.0, 0.0)).contains("speed override is NaN"));
        assert!(err(Trajectory::new(a, b, v, 1.0, -1.0, 0.0)).contains("dwell before the motion is -1"));
        assert!(err(Trajectory::new(a, b, v, 1.0, 0.0, f64::INFINITY)).contains("dwell after the motion is inf"));
        let mut nan = a;
        nan[4] = f64::NAN;
        assert!(err(Trajectory::new(nan, b, v, 1.0, 0.0, 0.0)).contains("start angle of joint 5 is NaN"));
        assert!(err(Trajectory::new(a, nan, v, 1.0, 0.0, 0.0)).contains("stop angle of joint 5 is NaN"));
        let mut slow = v;
        slow[5] = 0.0;
        assert!(err(Trajectory::new(a, b, slow, 1.0, 0.0, 0.0)).contains("maximum speed of joint 6 is 0"));
        // Joint 6 does not move in experiment 2: its speed does not matter.
        let (a2, b2) = experiment(2).unwrap();
        assert!(Trajectory::new(a2, b2, slow, 1.0, 0.0, 0.0).is_ok());
        assert!(experiment(0).unwrap_err().to_string().contains("experiment 0 does not exist"));
        assert!(experiment(12).unwrap_err().to_string().contains("experiment 12 does not exist"));
    }

    #[test]
    fn experiments_are_the_papers_table_and_within_the_limits() {
        let (a, b) = experiment(1).unwrap();
        assert!((a - deg([60.0, -35.0, 40.0, 55.0, 80.0, -45.0])).norm() < 1e-15);
        assert!((b - deg([-60.0, 60.0, -40.0, -55.0, -80.0, 135.0])).norm() < 1e-15);
        let (a, b) = experiment(11).unwrap();
        assert!((a - deg([0.0, -35.0, 0.0, 0.0, 80.0, 0.0])).norm() < 1e-15);
        assert!((b - deg([0.0, 60.0, 0.0, 0.0, -80.0, 0.0])).norm() < 1e-15);
        let params = RobotParams::default();
        for no in 1..=EXPERIMENT_COUNT {
            Trajectory::experiment(no, max_speeds(&params), 1.0, 0.0, 0.0).unwrap().check_limits(&params).unwrap();
        }
        let beyond =
            Trajectory::new(Vec6::zeros(), deg([0.0, 0.0, 0.0, 0.0, 150.0, 0.0]), max_speeds(&params), 1.0, 0.0, 0.0)
                .unwrap();
        assert!(beyond
            .check_limits(&params)
            .unwrap_err()
            .to_string()
            .contains("stop angle of joint 5 is 150.0000 deg"));
        assert!(parse_experiments("no,a\n1,2\n").unwrap_err().to_string().contains("has 2 fields"));
    }
}
