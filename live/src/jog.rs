//! The teach pendant's motion logic: what the controller FMU is told to follow, one
//! communication step at a time (its external reference: angle, speed and acceleration per
//! axis, controller angles, SI).
//!
//! - **Hold to run.** A jog or a move runs only while commands keep coming: each one is a
//!   heartbeat, and none for [`HEARTBEAT_TIMEOUT`] (the key released without a word, the page
//!   closed, the connection lost) brings the robot to a controlled stop, as a release does.
//! - **Joint jog** (JOINT frame): one axis at `override * joint[i].maxSpeed`, reached and left
//!   at the axis' ramp acceleration `maxSpeed / RAMP_TIME`. Ramping up and down at the same
//!   rate, an axis held for `T` moves `override * maxSpeed * T` (the ramp's loss at the start
//!   is its gain at the end).
//! - **Joint limits.** No axis goes past `limit - LIMIT_MARGIN`: an axis moving towards its
//!   margin is slowed so that its ramp stops it there (`|v| <= sqrt(2 a d)`, `d` the distance
//!   left), and stops with the message [`Stop::JointLimit`].
//! - **Controlled stop.** Every axis ramps its speed to zero at its ramp acceleration, then
//!   holds.
//! - **Moves.** A move to a pose (a recorded `P[n]`, an experiment's start) is the controller
//!   library's synchronised point-to-point trajectory (quintic, every axis within the override
//!   of its maximum speed) from the reference at rest; an experiment is the move to its start
//!   pose, then its own trajectory (100 % override of the experiment's definition scaled by the
//!   override) with the paper runs' dwells; a program (program.rs) is the move to its start
//!   pose, then the program's own trajectory at its own speeds (the override is not applied:
//!   it plays as the controller FMU plays it).
//!
//! Everything here is plain data (no allocation per step): the loop calls [`Jog::step`] every
//! communication step.

use crate::cartesian::{self, Singularity};
use am100ib::control::{experiment, Reference, Trajectory};
use am100ib::robot::{Pose, RobotParams, Vec6, N_JOINTS};

/// No command for this long stops the robot (s).
pub const HEARTBEAT_TIMEOUT: f64 = 0.1;
/// Time to ramp an axis from rest to its maximum speed (s): the ramp acceleration is
/// `maxSpeed / RAMP_TIME`. A pendant's jog starts softly; 0.2 s keeps the drive torques of a
/// full-speed J2/J3 jog well within their peaks.
pub const RAMP_TIME: f64 = 0.2;
/// Distance kept from every joint limit by jogs (rad): 1 deg.
pub const LIMIT_MARGIN: f64 = std::f64::consts::PI / 180.0;
/// The dwells of an experiment run live: those of the paper's runs (`build/demo`).
pub const EXPERIMENT_DWELLS: (f64, f64) = (0.1, 0.5);

/// The robot's joint limits and maximum speeds (controller angles), as its FMU declares them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes {
    pub lower: Vec6,
    pub upper: Vec6,
    pub max_speed: Vec6,
}

impl Axes {
    fn ramp(&self, i: usize) -> f64 {
        self.max_speed[i] / RAMP_TIME
    }
}

/// Why the robot stopped (or is stopping): shown on the pendant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop {
    /// The operator released the key (a `stop` message).
    Released,
    /// No command for [`HEARTBEAT_TIMEOUT`].
    HeartbeatLost,
    /// Joint `joint` (1..6) reached its margin before the limit on the side `upper`.
    JointLimit { joint: usize, upper: bool },
    /// A move or an experiment reached its end.
    Done,
    /// A move asked for a pose outside the limits (joint 1..6).
    Unreachable { joint: usize },
    /// A Cartesian jog reached the stop distance of a singularity.
    Singular(Singularity),
}

/// What the pendant is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Activity {
    Idle,
    /// Joint jog of `axis` (0-based) in direction `dir` (+1 / -1).
    JointJog {
        axis: usize,
        dir: f64,
    },
    /// Cartesian jog in WORLD (`tool` false) or TOOL along X Y Z or about W P R (`axis`
    /// 0..6), `dir` +1 / -1; `releasing`: ramping its speed down to rest.
    CartesianJog {
        tool: bool,
        axis: usize,
        dir: f64,
        releasing: bool,
    },
    /// Following the pendant's segments `..count` from `next`: segment `next` started at `t0`
    /// (the simulation time, s).
    Moving {
        count: usize,
        next: usize,
        t0: f64,
        what: Move,
    },
    /// Ramping every axis to rest.
    Stopping,
}

/// What a move is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Move {
    /// To a recorded position.
    Position,
    /// The paper's experiment `n`: to its start pose, then the experiment.
    Experiment(usize),
    /// To a program's start, then the program.
    Program,
}

/// The pendant's state: the reference, the activity, the last stop and the heartbeat.
#[derive(Debug, Clone, PartialEq)]
pub struct Jog {
    axes: Axes,
    /// The robot's geometry for the Cartesian jog (the library's defaults: the FMUs' too).
    params: RobotParams,
    /// Cartesian jog: the speed ramp (0..1 of the override's speed) and the target pose.
    scale: f64,
    target: Pose,
    /// The reference now: angle, speed, acceleration.
    pub q: Vec6,
    pub v: Vec6,
    pub a: Vec6,
    pub activity: Activity,
    /// The trajectories of a move (plain data, kept here so that the activity is `Copy`).
    segments: [Option<Trajectory>; 2],
    /// The last stop and why (`None` since the last motion started).
    pub stopped: Option<Stop>,
    /// Override in (0, 1].
    pub override_fraction: f64,
    /// Wall-clock times (s) of the last command, and of the last jog command: a jog lives
    /// on jog commands only (a page's heartbeat must not keep a jog whose key-up was lost
    /// going), a move on any command.
    last_heartbeat: f64,
    last_jog: f64,
    /// Wall-clock time (s) the last stop began at.
    pub stop_began: f64,
}

impl Jog {
    /// At rest at `q`.
    pub fn new(axes: Axes, q: Vec6) -> Jog {
        let params = RobotParams::default();
        Jog {
            axes,
            target: cartesian::pose(&params, &q),
            params,
            scale: 0.0,
            q,
            v: Vec6::zeros(),
            a: Vec6::zeros(),
            activity: Activity::Idle,
            segments: [None, None],
            stopped: None,
            override_fraction: 0.1,
            last_heartbeat: f64::NEG_INFINITY,
            last_jog: f64::NEG_INFINITY,
            stop_began: f64::NEG_INFINITY,
        }
    }

    pub fn axes(&self) -> &Axes {
        &self.axes
    }

    /// The reference for the controller.
    pub fn reference(&self) -> Reference {
        (self.q, self.v, self.a)
    }

    /// Wall-clock time (s) of the last command.
    pub fn last_command(&self) -> f64 {
        self.last_heartbeat
    }

    /// A command arrived at `wall` (the wall clock, s): the heartbeat of hold-to-run.
    pub fn heartbeat(&mut self, wall: f64) {
        self.last_heartbeat = wall;
    }

    /// Hold-to-run: no command for [`HEARTBEAT_TIMEOUT`] before `wall` starts a controlled
    /// stop of a jog or a move.
    pub fn watchdog(&mut self, wall: f64) {
        let lost = match self.activity {
            Activity::JointJog { .. } => wall - self.last_jog > HEARTBEAT_TIMEOUT,
            Activity::Moving { .. } => wall - self.last_heartbeat > HEARTBEAT_TIMEOUT,
            // Its own stop, along the path (below).
            Activity::Idle | Activity::Stopping | Activity::CartesianJog { .. } => false,
        };
        let cartesian_lost = matches!(self.activity, Activity::CartesianJog { releasing: false, .. })
            && wall - self.last_jog > HEARTBEAT_TIMEOUT;
        if lost {
            self.activity = Activity::Stopping;
            self.stopped = Some(Stop::HeartbeatLost);
            self.stop_began = wall;
        } else if cartesian_lost {
            self.stop_cartesian(Stop::HeartbeatLost);
            self.stop_began = wall;
        }
    }

    /// A Cartesian jog ramps down along its path (its own controlled stop).
    fn stop_cartesian(&mut self, why: Stop) {
        if let Activity::CartesianJog { tool, axis, dir, .. } = self.activity {
            self.activity = Activity::CartesianJog { tool, axis, dir, releasing: true };
            if self.stopped.is_none() {
                self.stopped = Some(why);
            }
        }
    }

    /// Jog in WORLD (`tool` false) or TOOL along or about `axis` (0..6: X Y Z W P R) in
    /// direction `dir`, the command arriving at `wall`; as [`Jog::jog_joint`] otherwise.
    pub fn jog_cartesian(&mut self, wall: f64, tool: bool, axis: usize, dir: f64) {
        self.last_jog = wall;
        let dir = dir.signum();
        match self.activity {
            Activity::CartesianJog { tool: t, axis: a, dir: d, releasing: false } if (t, a, d) == (tool, axis, dir) => {
            }
            Activity::Idle => {
                self.activity = Activity::CartesianJog { tool, axis, dir, releasing: false };
                self.scale = 0.0;
                self.target = cartesian::pose(&self.params, &self.q);
                self.stopped = None;
            }
            Activity::CartesianJog { .. } => self.stop_cartesian(Stop::Released),
            Activity::JointJog { .. } | Activity::Moving { .. } => self.activity = Activity::Stopping,
            Activity::Stopping => {}
        }
    }

    /// Jog `axis` (0-based) in direction `dir` (sign), the command arriving at `wall`. A jog of
    /// another axis while one runs waits for that one to stop (a controlled stop first).
    pub fn jog_joint(&mut self, wall: f64, axis: usize, dir: f64) {
        self.last_jog = wall;
        let dir = dir.signum();
        match self.activity {
            Activity::JointJog { axis: a, dir: d } if a == axis && d == dir => {}
            Activity::Idle => {
                self.activity = Activity::JointJog { axis, dir };
                self.stopped = None;
            }
            // Another jog, a move, a stop under way: stop first; the held key resumes after.
            Activity::JointJog { .. } | Activity::Moving { .. } => self.activity = Activity::Stopping,
            Activity::CartesianJog { .. } => self.stop_cartesian(Stop::Released),
            Activity::Stopping => {}
        }
    }

    /// The operator released: controlled stop.
    pub fn release(&mut self, wall: f64) {
        if !matches!(self.activity, Activity::Idle | Activity::Stopping) {
            self.stop_began = wall;
        }
        if matches!(self.activity, Activity::CartesianJog { .. }) {
            self.stop_cartesian(Stop::Released);
        } else if self.activity != Activity::Idle {
            self.activity = Activity::Stopping;
            // A limit that stopped the jog stays the message.
            if self.stopped.is_none() {
                self.stopped = Some(Stop::Released);
            }
        }
    }

    /// A synchronised move to `target` from rest (refused, with the joint, outside the
    /// margins; ignored while moving).
    pub fn move_to(&mut self, now: f64, target: Vec6) -> Result<(), Stop> {
        if self.activity != Activity::Idle {
            return Ok(());
        }
        self.check_reachable(&target)?;
        self.segments[0] = Some(self.trajectory(self.q, target, 0.0, 0.0));
        self.activity = Activity::Moving { count: 1, next: 0, t0: now, what: Move::Position };
        self.stopped = None;
        Ok(())
    }

    /// Experiment `no` (1..=11) live: the move to its start pose, then the experiment.
    pub fn run_experiment(&mut self, now: f64, no: usize) -> Result<(), String> {
        if self.activity != Activity::Idle {
            return Ok(());
        }
        let (start, stop) = experiment(no).map_err(|e| e.to_string())?;
        let (before, after) = EXPERIMENT_DWELLS;
        self.segments =
            [Some(self.trajectory(self.q, start, 0.0, 0.0)), Some(self.trajectory(start, stop, before, after))];
        self.activity = Activity::Moving { count: 2, next: 0, t0: now, what: Move::Experiment(no) };
        self.stopped = None;
        Ok(())
    }

    /// A program (its trajectory from its start, [`crate::program::Loaded`]) live: the move to
    /// its start pose at the override, then the program at its own speeds (refused, with the
    /// joint, when the start is outside the limits; ignored while moving). Playing it again
    /// starts it over: the move to its start, then its first line.
    pub fn play_program(&mut self, now: f64, program: &Trajectory) -> Result<(), Stop> {
        if self.activity != Activity::Idle {
            return Ok(());
        }
        self.check_reachable(program.start())?;
        self.segments = [Some(self.trajectory(self.q, *program.start(), 0.0, 0.0)), Some(program.clone())];
        self.activity = Activity::Moving { count: 2, next: 0, t0: now, what: Move::Program };
        self.stopped = None;
        Ok(())
    }

    fn trajectory(&self, from: Vec6, to: Vec6, before: f64, after: f64) -> Trajectory {
        Trajectory::new(from, to, self.axes.max_speed, self.override_fraction, before, after)
            .expect("finite poses, an override in (0, 1] and positive maximum speeds")
    }

    fn check_reachable(&self, target: &Vec6) -> Result<(), Stop> {
        for i in 0..N_JOINTS {
            if !(target[i] >= self.axes.lower[i] && target[i] <= self.axes.upper[i]) {
                return Err(Stop::Unreachable { joint: i + 1 });
            }
        }
        Ok(())
    }

    /// Sets the override (a fraction in (0, 1]); a motion under way keeps its own.
    pub fn set_override(&mut self, fraction: f64) {
        self.override_fraction = fraction.clamp(0.01, 1.0);
    }

    /// The reference one step `h` on from the simulation time `now` (s): moves are timed
    /// by it, `now` and the time given to [`Jog::move_to`] on the same clock.
    pub fn step(&mut self, now: f64, h: f64) {
        match self.activity {
            Activity::Idle => self.hold(),
            Activity::Stopping => {
                let target = Vec6::zeros();
                self.ramp_to(&target, h);
                if self.v == Vec6::zeros() {
                    self.activity = Activity::Idle;
                }
            }
            Activity::JointJog { axis, dir } => {
                let mut target = Vec6::zeros();
                target[axis] = dir * self.override_fraction * self.axes.max_speed[axis];
                self.ramp_to(&target, h);
            }
            Activity::CartesianJog { tool, axis, dir, releasing } => self.cartesian_step(tool, axis, dir, releasing, h),
            Activity::Moving { count, next, t0, what } => {
                let s = self.segments[next].as_ref().expect("a move has its segments");
                let end = now + h;
                (self.q, self.v, self.a) = s.sample(end - t0);
                if end - t0 >= s.duration() {
                    self.activity = if next + 1 < count {
                        Activity::Moving { count, next: next + 1, t0: end, what }
                    } else {
                        self.stopped = Some(Stop::Done);
                        self.v = Vec6::zeros();
                        self.a = Vec6::zeros();
                        Activity::Idle
                    };
                }
            }
        }
    }

    /// One step of a Cartesian jog: the twist at the ramp's speed, scaled down for the
    /// singularities it approaches, the joints' maximum speeds, their limit margins and ramp
    /// accelerations; the target pose moved by the twist actually run.
    fn cartesian_step(&mut self, tool: bool, axis: usize, dir: f64, releasing: bool, h: f64) {
        let ramp = h / RAMP_TIME;
        self.scale = if releasing { (self.scale - ramp).max(0.0) } else { (self.scale + ramp).min(1.0) };
        let full = cartesian::twist(tool, &self.target.rotation, axis, dir, self.scale * self.override_fraction);
        let trial = cartesian::joint_speeds(&self.params, &self.q, &self.target, &full);
        let (near, singular) = cartesian::singularity_factor(&self.params, &self.q, &trial, h);
        let mut factor = near * cartesian::speed_factor(&(trial * near), &self.axes.max_speed);
        let mut limit = None;
        for i in 0..N_JOINTS {
            let (lower, upper) = (self.axes.lower[i] + LIMIT_MARGIN, self.axes.upper[i] - LIMIT_MARGIN);
            let v = trial[i] * factor;
            let room = if v > 0.0 { upper - self.q[i] } else { self.q[i] - lower };
            let brake = (2.0 * self.axes.ramp(i) * room.max(0.0)).sqrt();
            if v != 0.0 && v.abs() > brake {
                factor *= brake / v.abs();
                if room <= 1e-6 {
                    limit = Some(Stop::JointLimit { joint: i + 1, upper: v > 0.0 });
                }
            }
        }
        let run = (full.0 * factor, full.1 * factor);
        cartesian::advance(&mut self.target, &run, h);
        let want = cartesian::joint_speeds(&self.params, &self.q, &self.target, &run);
        // The correction towards the target adds to the twist: the maxima hold for the sum.
        let want = want * cartesian::speed_factor(&want, &self.axes.max_speed);
        // Within every joint's ramp acceleration, the change of speed scaled as a whole.
        let mut g: f64 = 1.0;
        for i in 0..N_JOINTS {
            let dv = (want[i] - self.v[i]).abs();
            if dv > self.axes.ramp(i) * h {
                g = g.min(self.axes.ramp(i) * h / dv);
            }
        }
        let v1 = self.v + (want - self.v) * g;
        self.a = (v1 - self.v) / h;
        self.q += (self.v + v1) * (0.5 * h);
        self.v = v1;
        if let Some(stop) = singular.map(Stop::Singular).or(limit) {
            self.stopped = Some(stop);
            self.stop_cartesian(stop);
            self.scale = 0.0;
        }
        if (releasing || self.stopped.is_some()) && self.scale == 0.0 {
            // The path's own ramp is done: any speed left ramps out joint by joint.
            self.activity = Activity::Stopping;
        }
    }

    fn hold(&mut self) {
        self.v = Vec6::zeros();
        self.a = Vec6::zeros();
    }

    /// Each axis' speed towards `target` at its ramp acceleration, slowed to stop at its
    /// limit margin; the angle integrated at constant acceleration over the step.
    fn ramp_to(&mut self, target: &Vec6, h: f64) {
        for i in 0..N_JOINTS {
            let ramp = self.axes.ramp(i);
            let (lower, upper) = (self.axes.lower[i] + LIMIT_MARGIN, self.axes.upper[i] - LIMIT_MARGIN);
            let mut want = target[i];
            // The speed from which the ramp stops the axis at its margin, in the direction
            // of motion (zero at or past it).
            let room = if want > 0.0 { upper - self.q[i] } else { self.q[i] - lower };
            if want != 0.0 {
                let brake = (2.0 * ramp * room.max(0.0)).sqrt();
                if want.abs() > brake {
                    want = want.signum() * brake;
                }
            }
            let v0 = self.v[i];
            let v1 = v0 + (want - v0).clamp(-ramp * h, ramp * h);
            let mut q1 = self.q[i] + 0.5 * (v0 + v1) * h;
            let mut v1 = v1;
            // The ramp's last step may land past the margin by a step's travel: hold there.
            if q1 > upper && v1 > 0.0 || q1 < lower && v1 < 0.0 {
                q1 = q1.clamp(lower, upper);
                v1 = 0.0;
            }
            if target[i] != 0.0 && v1 == 0.0 && room <= 1e-9 {
                self.stopped = Some(Stop::JointLimit { joint: i + 1, upper: target[i] > 0.0 });
            }
            self.a[i] = (v1 - v0) / h;
            self.q[i] = q1;
            self.v[i] = v1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axes() -> Axes {
        let d = std::f64::consts::PI / 180.0;
        Axes {
            lower: Vec6::repeat(-170.0 * d),
            upper: Vec6::repeat(170.0 * d),
            max_speed: Vec6::new(150.0, 160.0, 170.0, 400.0, 400.0, 520.0) * d,
        }
    }

    /// Steps at 1 ms from `from` to `to` (s), the heartbeat every 40 ms while `held`.
    fn run(j: &mut Jog, from: f64, to: f64, held: Option<usize>) {
        let h = 1e-3;
        let mut k = (from / h).round() as i64;
        while (k as f64) * h < to - 1e-12 {
            let now = k as f64 * h;
            if let Some(axis) = held {
                if k % 40 == 0 {
                    j.heartbeat(now);
                    j.jog_joint(now, axis, 1.0);
                }
            }
            j.watchdog(now);
            j.step(now, h);
            k += 1;
        }
    }

    #[test]
    fn a_held_joint_moves_override_times_max_speed_times_the_hold() {
        let mut j = Jog::new(axes(), Vec6::zeros());
        j.set_override(0.1);
        run(&mut j, 0.0, 1.0, Some(0));
        let v = 0.1 * axes().max_speed[0];
        assert!((j.v[0] - v).abs() < 1e-12, "at speed {} vs {v}", j.v[0]);
        j.release(1.0);
        run(&mut j, 1.0, 2.0, None);
        assert_eq!(j.activity, Activity::Idle);
        assert_eq!(j.stopped, Some(Stop::Released));
        assert_eq!(j.v, Vec6::zeros());
        // Symmetric ramps: the distance is the speed times the hold, to one step's travel.
        assert!((j.q[0] - v * 1.0).abs() < v * 2e-3, "{} vs {}", j.q[0], v);
        assert_eq!(j.q.rows(1, 5).amax(), 0.0, "the other axes held");
    }

    #[test]
    fn no_heartbeat_for_100_ms_stops() {
        let mut j = Jog::new(axes(), Vec6::zeros());
        j.heartbeat(0.0);
        j.jog_joint(0.0, 2, 1.0);
        run(&mut j, 0.0, 0.5, None);
        assert_eq!(j.stopped, Some(Stop::HeartbeatLost));
        assert_eq!(j.activity, Activity::Idle);
        // It moved for the 100 ms of grace, then ramped down.
        assert!(j.q[2] > 0.0);
    }

    #[test]
    fn heartbeats_keep_a_move_alive_but_not_a_jog() {
        let mut j = Jog::new(axes(), Vec6::zeros());
        j.jog_joint(0.0, 0, 1.0);
        for k in 0..300 {
            let now = k as f64 * 1e-3;
            j.heartbeat(now);
            j.watchdog(now);
            j.step(now, 1e-3);
        }
        assert_eq!(j.stopped, Some(Stop::HeartbeatLost));
    }

    #[test]
    fn a_jog_into_a_limit_stops_at_the_margin() {
        let a = axes();
        let start = Vec6::new(160.0f64.to_radians(), 0.0, 0.0, 0.0, 0.0, 0.0);
        let mut j = Jog::new(a, start);
        j.set_override(1.0);
        run(&mut j, 0.0, 3.0, Some(0));
        let margin = a.upper[0] - LIMIT_MARGIN;
        assert!(j.q[0] <= margin + 1e-12 && j.q[0] > margin - 1e-4, "{} vs {margin}", j.q[0]);
        assert_eq!(j.stopped, Some(Stop::JointLimit { joint: 1, upper: true }));
        assert_eq!(j.v[0], 0.0);
    }

    #[test]
    fn a_move_reaches_its_target_and_says_done() {
        let mut j = Jog::new(axes(), Vec6::zeros());
        j.set_override(1.0);
        let target = Vec6::new(0.1, -0.2, 0.3, 0.0, 0.5, -0.1);
        j.move_to(0.0, target).unwrap();
        let h = 1e-3;
        for k in 0..3000 {
            j.heartbeat(k as f64 * h);
            j.step(k as f64 * h, h);
        }
        assert_eq!(j.stopped, Some(Stop::Done));
        assert!((j.q - target).amax() < 1e-12);
        assert!(j.move_to(0.0, Vec6::repeat(10.0)).is_err());
    }
}
