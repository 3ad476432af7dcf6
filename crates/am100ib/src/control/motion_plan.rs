//! A program's motion, planned at initialization and evaluated per step without
//! allocating: joint moves, straight lines and circular arcs of the TCP, waits, and the
//! blending of consecutive moves.
//!
//! # The moves
//! - **J**: every joint on the quintic time scaling of [`super::Trajectory`] (all joints
//!   start and stop together); `p %` is `p / 100` of the joint speed limits (the speed
//!   override of the point-to-point trajectory), `sec` a duration (never faster than 100 %).
//! - **L** and **C**: the TCP on the path ([`CartesianPath`]) at the commanded speed, with
//!   the ramps of [`SpeedProfile`] (`limits.acceleration`), the orientation slerped by the
//!   fraction of the path done; a reorientation in place (no length) runs at
//!   `limits.rotation_speed`, or at the given `deg/sec`. The joint angles are the inverse
//!   kinematics of the pose in the configuration (branch) of the move's start, each angle
//!   the whole turn nearest the path's previous angles: a path cannot change configuration
//!   (that needs a singularity), and an L target's turn numbers are those the path reaches.
//! - **WAIT**: at rest.
//!
//! The first step places the robot: it starts at the first step's target (no motion).
//!
//! # Blending: CNTn
//! A move ending in `CNTn` overlaps the next by `n / 100` of the shorter of its deceleration
//! and the next move's acceleration (for L/C, the ramps; for J, half of either move's
//! duration), and during the overlap the two motions add: `x(t) = x_a(t) + (x_b(t) -
//! x_b(start))` (for L/C on the TCP position, and the orientation's increments composed;
//! for J on the joint angles). The result is as smooth as the moves themselves; the corner
//! is cut inside the two moves' ramps, more as n grows: at CNT100 between two moves at the
//! same speed `v` the TCP passes a right-angled corner at `sqrt(2) Q(1/2) v T_r = 0.110 v T_r`
//! (`Q` of [`SpeedProfile`]; 1.04 mm at 100 mm/s with the default acceleration). `FINE` and
//! `CNT0` stop exactly at the target. A J move and an L/C move are never blended (the one
//! stops, then the other starts: a `CNT` between them runs as `FINE`, reported by
//! [`MotionPlan::notes`]), nor is anything across a `WAIT`.
//!
//! # Checks and time scaling (at planning)
//! Every Cartesian move is sampled every [`KNOT_STEP`]: a pose without a solution in the
//! move's branch, a joint out of its limits, or a pose within [`SINGULARITY_MARGIN`] of a
//! singularity refuses the program with the line and the reason. Where a joint would
//! exceed its maximum speed the move is slowed (its commanded speed scaled down until every
//! joint is within its limit, as the real controller does), reported by [`MotionPlan::notes`].
//! The drives' peak torques are not part of the time scaling: the computed-torque
//! controller limits the torque and the tracking error shows it.
//!
//! # Evaluation
//! [`MotionPlan::sample`] finds the moves active at `t` (at most two) by binary search and
//! evaluates them; for L/C the inverse kinematics solves the blended pose, continued from
//! the planned sample (knot) nearest `t`. Speeds and accelerations of L/C moves are central
//! differences of the angles over [`DIFFERENCE_STEP`] (exact to `h^2`: 1e-8 of the speed).

use super::cartesian_path::CartesianPath;
use super::program::{Motion, ProgramStep, Speed, Target, Termination};
use super::quintic::{quintic, QUINTIC_PEAK_SPEED};
use super::reference::Reference;
use super::speed_profile::SpeedProfile;
use crate::robot::{
    configuration_of, controller_to_physical, inverse_kinematics, nearest_solution, singularity_distances,
    tcp_pose_from_controller, ArmGeometry, Branch, Mat3, Pose, RobotParams, Vec6, N_JOINTS,
};

/// Time between the planned samples of a Cartesian move (s).
pub const KNOT_STEP: f64 = 2e-3;
/// Time step of the central differences for the speed and acceleration of L/C moves (s).
pub const DIFFERENCE_STEP: f64 = 1e-4;

/// How near a Cartesian path may come to each singularity (the measures of
/// [`singularity_distances`](crate::robot::singularity_distances)): wrist and elbow 1 deg,
/// shoulder 10 mm. Nearer, a few mm/s of the TCP need joint speeds beyond the limits.
pub const SINGULARITY_MARGIN: [f64; 3] =
    [1.0 * std::f64::consts::PI / 180.0, 1.0 * std::f64::consts::PI / 180.0, 0.010];

/// The Cartesian limits of the planner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanLimits {
    /// TCP acceleration of the ramps (m/s2).
    pub acceleration: f64,
    /// Tool rotation speed of a reorientation in place (rad/s).
    pub rotation_speed: f64,
    /// Tool rotation acceleration of its ramps (rad/s2).
    pub rotation_acceleration: f64,
}

impl Default for PlanLimits {
    /// 2 m/s2 (a 10 mm/s weld speed in 9 ms, 500 mm/s in 0.47 s: the order of magnitude of
    /// a 6 kg arc-welding arm's linear acceleration; Fanuc publishes none), 90 deg/s and
    /// 360 deg/s2 for reorientations (estimates of the same kind).
    fn default() -> Self {
        PlanLimits { acceleration: 2.0, rotation_speed: 90f64.to_radians(), rotation_acceleration: 360f64.to_radians() }
    }
}

/// Why a program cannot run: the line and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanError {
    /// The program line (1-based).
    pub line: usize,
    /// What is wrong and how to go on.
    pub reason: String,
}

impl std::fmt::Display for PlanError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}: {}", self.line, self.reason)
    }
}

impl std::error::Error for PlanError {}

/// What a move is.
#[derive(Debug, Clone, PartialEq)]
enum Kind {
    Joint { start: Vec6, stop: Vec6 },
    Cartesian { path: CartesianPath, profile: SpeedProfile, branch: Branch, knots: Vec<Vec6> },
    Wait,
}

/// One planned move.
#[derive(Debug, Clone, PartialEq)]
struct Segment {
    line: usize,
    kind: Kind,
    start_time: f64,
    duration: f64,
    /// Angles at the end (controller, rad).
    end: Vec6,
    /// Angles at the start.
    begin: Vec6,
    /// Blended into the next move by this overlap (s).
    overlap_next: f64,
    cnt: u32,
    /// The commanded TCP speed after time scaling (m/s), L/C.
    speed: f64,
}

/// A planned program.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionPlan {
    params: RobotParams,
    geometry: ArmGeometry,
    segments: Vec<Segment>,
    start: Vec6,
    duration: f64,
    notes: Vec<String>,
}

/// A move as the plan runs it, for the analysis of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MoveSummary {
    /// Its program line.
    pub line: usize,
    /// `'J'`, `'L'`, `'C'` or `'W'` (wait).
    pub kind: char,
    /// Start and end time (s from the start of the plan).
    pub start_time: f64,
    /// End time (s).
    pub end_time: f64,
    /// The TCP speed it cruises at (m/s; L/C), after any time scaling.
    pub speed: f64,
    /// Its ramp time (s; L/C).
    pub ramp: f64,
    /// Its path (L/C).
    pub path: Option<CartesianPath>,
}

fn fail(line: usize, reason: impl Into<String>) -> PlanError {
    PlanError { line, reason: reason.into() }
}

/// The controller angles of a target, given the angles it is reached from (for a Pose
/// target in a J move: the configuration's solution; the turn numbers are the target's).
fn target_joints(params: &RobotParams, line: usize, target: &Target) -> Result<Vec6, PlanError> {
    match target {
        Target::Joints(j) => {
            crate::robot::check_limits(params, j).map_err(|e| fail(line, e.to_string()))?;
            Ok(*j)
        }
        Target::Pose { pose, configuration } => inverse_kinematics(params, pose, configuration)
            .map_err(|e| fail(line, format!("the position has no solution in configuration '{configuration}': {e}"))),
    }
}

fn target_pose(params: &RobotParams, target: &Target) -> Pose {
    match target {
        Target::Joints(j) => tcp_pose_from_controller(params, j),
        Target::Pose { pose, .. } => *pose,
    }
}

/// The pose of a Cartesian segment at `t` (s from the plan's start).
fn segment_pose(path: &CartesianPath, profile: &SpeedProfile, t: f64) -> Pose {
    let (distance, _, _) = profile.sample(t);
    let f = if profile.length() > 0.0 { distance / profile.length() } else { 1.0 };
    path.pose(f)
}

impl MotionPlan {
    /// Plans `steps` for the robot `params`: refuses, with the line and the reason, what
    /// cannot run.
    pub fn new(params: &RobotParams, steps: &[ProgramStep], limits: &PlanLimits) -> Result<MotionPlan, PlanError> {
        let geometry = ArmGeometry::of(params).map_err(|e| fail(steps.first().map_or(0, |s| s.line), e.to_string()))?;
        let Some(first) = steps.first() else { return Err(fail(0, "the program has no motion instruction")) };
        let start = match &first.motion {
            Motion::Joint(t) | Motion::Linear(t) => target_joints(params, first.line, t)?,
            _ => {
                return Err(fail(
                    first.line,
                    "the first motion must be a J or L move to a position: the robot starts there",
                ))
            }
        };
        // Time scaling: a factor per step on the commanded Cartesian speed, lowered until
        // every joint is within its maximum speed.
        let mut scale = vec![1.0; steps.len()];
        let mut notes = Vec::new();
        for _ in 0..12 {
            let mut plan = MotionPlan {
                params: params.clone(),
                geometry,
                segments: Vec::new(),
                start,
                duration: 0.0,
                notes: Vec::new(),
            };
            plan.build(&steps[1..], &scale[1..], limits)?;
            let mut slowed = false;
            for (k, seg) in plan.segments.iter().enumerate() {
                let Kind::Cartesian { knots, .. } = &seg.kind else { continue };
                let mut ratio: f64 = 0.0;
                for w in knots.windows(2) {
                    for i in 0..N_JOINTS {
                        ratio = ratio.max((w[1][i] - w[0][i]).abs() / KNOT_STEP / params.limits[i].max_speed);
                    }
                }
                if ratio > 1.0 {
                    scale[k + 1] /= ratio * 1.02;
                    slowed = true;
                }
            }
            if !slowed {
                for (k, seg) in plan.segments.iter().enumerate() {
                    if scale[k + 1] < 1.0 {
                        notes.push(format!(
                            "line {}: slowed to {:.1} mm/s ({:.0} % of the commanded speed) to keep every joint within its maximum speed",
                            seg.line,
                            seg.speed * 1e3,
                            scale[k + 1] * 100.0
                        ));
                    }
                }
                plan.notes.extend(notes);
                return Ok(plan);
            }
        }
        Err(fail(
            first.line,
            "the time scaling did not converge: a joint cannot follow the paths within its maximum speed",
        ))
    }

    /// Builds the segments of `steps` (after the first, which placed the robot).
    fn build(&mut self, steps: &[ProgramStep], scale: &[f64], limits: &PlanLimits) -> Result<(), PlanError> {
        let params = self.params.clone();
        let mut current = self.start;
        let mut time = 0.0;
        for (k, step) in steps.iter().enumerate() {
            let line = step.line;
            let cnt = match step.termination {
                Termination::Fine => 0,
                Termination::Cnt(n) => n.min(100),
            };
            let segment = match &step.motion {
                Motion::Wait(seconds) => Segment {
                    line,
                    kind: Kind::Wait,
                    start_time: 0.0,
                    duration: *seconds,
                    end: current,
                    begin: current,
                    overlap_next: 0.0,
                    cnt: 0,
                    speed: 0.0,
                },
                Motion::Joint(target) => {
                    let stop = target_joints(&params, line, target)?;
                    let full = (0..N_JOINTS)
                        .map(|i| QUINTIC_PEAK_SPEED * (stop[i] - current[i]).abs() / params.limits[i].max_speed)
                        .fold(0.0, f64::max);
                    let duration = match step.speed {
                        Speed::Percent(p) => full / (p / 100.0),
                        Speed::Duration(s) => s.max(full),
                        _ => return Err(fail(line, "a J move takes its speed in % or sec")),
                    };
                    Segment {
                        line,
                        kind: Kind::Joint { start: current, stop },
                        start_time: 0.0,
                        duration,
                        end: stop,
                        begin: current,
                        overlap_next: 0.0,
                        cnt,
                        speed: 0.0,
                    }
                }
                Motion::Linear(_) | Motion::Circular { .. } => {
                    let from = tcp_pose_from_controller(&params, &current);
                    let (path, to) = match &step.motion {
                        Motion::Linear(to) => (CartesianPath::line(&from, &target_pose(&params, to)), to),
                        Motion::Circular { via, to } => {
                            let path = CartesianPath::arc(&from, &target_pose(&params, via).position, &target_pose(&params, to))
                                .map_err(|_| fail(line, "the start, via and end points of the circular move are on one line (or two are the same): no arc"))?;
                            (path, to)
                        }
                        _ => unreachable!(),
                    };
                    let branch = configuration_of(&params, &current).branch();
                    // A position in joint form carries its configuration too.
                    let wanted = match to {
                        Target::Pose { configuration, .. } => configuration.branch(),
                        Target::Joints(j) => configuration_of(&params, j).branch(),
                    };
                    if wanted != branch {
                        return Err(fail(line, format!(
                            "a Cartesian move cannot change the configuration: it starts in '{}' and the position is '{}' (use a J move to change it)",
                            branch.letters(),
                            wanted.letters()
                        )));
                    }
                    let (length, angle) = (path.length(), path.rotation_angle());
                    let profile = match step.speed {
                        Speed::Linear(v) if length > 0.0 => {
                            let v = v * scale[k];
                            let v = if angle > 0.0 { v.min(limits.rotation_speed * length / angle) } else { v };
                            SpeedProfile::new(length, v, limits.acceleration)
                        }
                        Speed::Linear(_) | Speed::Angular(_) if length == 0.0 => {
                            let w = match step.speed {
                                Speed::Angular(w) => w,
                                _ => limits.rotation_speed,
                            } * scale[k];
                            SpeedProfile::new(angle, w, limits.rotation_acceleration)
                        }
                        Speed::Angular(w) => {
                            if angle == 0.0 {
                                return Err(fail(line, "deg/sec is the speed of the tool's rotation, and this move does not turn the tool: give mm/sec"));
                            }
                            SpeedProfile::new(length, w * scale[k] * length / angle, limits.acceleration)
                        }
                        Speed::Duration(s) => {
                            let along = if length > 0.0 { length } else { angle };
                            let a = if length > 0.0 { limits.acceleration } else { limits.rotation_acceleration };
                            SpeedProfile::of_duration(along, s / scale[k], a)
                        }
                        Speed::Percent(_) => {
                            return Err(fail(
                                line,
                                "an L or C move takes its speed in mm/sec, cm/min, deg/sec or sec, not %",
                            ))
                        }
                        Speed::Linear(_) => unreachable!(),
                    };
                    let speed = if length > 0.0 { profile.speed() } else { 0.0 };
                    Segment {
                        line,
                        duration: profile.duration(),
                        kind: Kind::Cartesian { path, profile, branch, knots: Vec::new() },
                        start_time: 0.0,
                        end: current,
                        begin: current,
                        overlap_next: 0.0,
                        cnt,
                        speed,
                    }
                }
            };
            // Blending with the previous segment.
            let mut segment = segment;
            if let Some(prev) = self.segments.last_mut() {
                let overlap = match (&prev.kind, &segment.kind) {
                    (Kind::Joint { .. }, Kind::Joint { .. }) => 0.5 * prev.duration.min(segment.duration),
                    (Kind::Cartesian { profile: a, .. }, Kind::Cartesian { profile: b, .. }) => a.ramp().min(b.ramp()),
                    _ => {
                        if prev.cnt > 0 && !matches!(segment.kind, Kind::Wait) && !matches!(prev.kind, Kind::Wait) {
                            self.notes.push(format!(
                                "line {}: CNT{} between a joint and a Cartesian move runs as FINE",
                                prev.line, prev.cnt
                            ));
                        }
                        0.0
                    }
                };
                prev.overlap_next = overlap * prev.cnt as f64 / 100.0;
                time -= prev.overlap_next;
            }
            segment.start_time = time;
            time += segment.duration;
            self.segments.push(segment);
            // The Cartesian segment's knots (the blend with the previous one included) and its end.
            let index = self.segments.len() - 1;
            if let Kind::Cartesian { .. } = self.segments[index].kind {
                self.plan_knots(index)?;
            }
            current = self.segments[index].end;
        }
        self.duration = time;
        Ok(())
    }

    /// Samples Cartesian segment `index` every [`KNOT_STEP`]: the inverse kinematics of
    /// the (blended) pose, continued from the previous sample; checks the limits and the
    /// singularities.
    fn plan_knots(&mut self, index: usize) -> Result<(), PlanError> {
        let seg = &self.segments[index];
        let (start, duration, line) = (seg.start_time, seg.duration, seg.line);
        let Kind::Cartesian { branch, .. } = seg.kind else { return Ok(()) };
        let n = (duration / KNOT_STEP).ceil().max(1.0) as usize;
        // The angles at the segment's start (within the previous segment's blend, if any).
        let mut reference = if index > 0 { self.joints_before(index, start) } else { self.start };
        let mut knots = Vec::with_capacity(n + 1);
        for k in 0..=n {
            let t = (start + k as f64 * KNOT_STEP).min(start + duration);
            let pose = self.pose_at(index, t);
            let j = nearest_solution(&self.params, &self.geometry, &pose, branch, &reference).map_err(|e| {
                fail(line, format!("at {:.1} mm along the move: {e}", self.distance_along(index, t) * 1e3))
            })?;
            let s = singularity_distances(&self.params, &controller_to_physical(&j));
            for (name, value, margin, unit, scale) in [
                ("wrist (J5 = 0)", s.wrist, SINGULARITY_MARGIN[0], "deg", 180.0 / std::f64::consts::PI),
                ("elbow (arm stretched)", s.elbow, SINGULARITY_MARGIN[1], "deg", 180.0 / std::f64::consts::PI),
                ("shoulder (wrist centre on the J1 axis)", s.shoulder, SINGULARITY_MARGIN[2], "mm", 1e3),
            ] {
                if value < margin {
                    return Err(fail(
                        line,
                        format!(
                            "the path comes within {:.2} {unit} of the {name} singularity at {:.1} mm along the move \
                             (the margin is {:.2} {unit}): move the points or the tool orientation, or use a J move",
                            value * scale,
                            self.distance_along(index, t) * 1e3,
                            margin * scale
                        ),
                    ));
                }
            }
            reference = j;
            knots.push(j);
        }
        let seg = &mut self.segments[index];
        seg.begin = knots[0];
        seg.end = *knots.last().expect("at least one knot");
        if let Kind::Cartesian { knots: k, .. } = &mut seg.kind {
            *k = knots;
        }
        Ok(())
    }

    fn distance_along(&self, index: usize, t: f64) -> f64 {
        match &self.segments[index].kind {
            Kind::Cartesian { profile, .. } => profile.sample(t - self.segments[index].start_time).0,
            _ => 0.0,
        }
    }

    /// The joint angles at `t` from the segments before `index` (for the start of `index`).
    fn joints_before(&self, index: usize, t: f64) -> Vec6 {
        let prev = &self.segments[index - 1];
        if prev.overlap_next > 0.0 {
            self.angles_of(index - 1, t)
        } else {
            prev.end
        }
    }

    /// The blended tool pose at `t` of Cartesian segment `index` (with the previous one
    /// when they overlap at `t`).
    fn pose_at(&self, index: usize, t: f64) -> Pose {
        let seg = &self.segments[index];
        let Kind::Cartesian { path, profile, .. } = &seg.kind else {
            return tcp_pose_from_controller(&self.params, &seg.end);
        };
        let own = segment_pose(path, profile, t - seg.start_time);
        if index > 0 {
            let prev = &self.segments[index - 1];
            if prev.overlap_next > 0.0 && t < prev.start_time + prev.duration {
                if let Kind::Cartesian { path: pa, profile: fa, .. } = &prev.kind {
                    let a = segment_pose(pa, fa, t - prev.start_time);
                    let b0 = path.pose(0.0);
                    let increment: Mat3 = own.rotation * b0.rotation.transpose();
                    return Pose {
                        rotation: increment * a.rotation,
                        position: a.position + (own.position - b0.position),
                    };
                }
            }
        }
        own
    }

    /// Controller angles of segment `index` at `t` (blended with the previous one).
    fn angles_of(&self, index: usize, t: f64) -> Vec6 {
        let seg = &self.segments[index];
        match &seg.kind {
            Kind::Wait => seg.end,
            Kind::Joint { .. } => self.joint_reference(index, t).0,
            Kind::Cartesian { branch, knots, .. } => {
                let pose = self.pose_at(index, t);
                let k =
                    (((t - seg.start_time) / KNOT_STEP).round().max(0.0) as usize).min(knots.len().saturating_sub(1));
                let reference = knots.get(k).copied().unwrap_or(seg.begin);
                // The plan checked the knots; between them the solution exists as well. If
                // rounding ever denied it, the nearest knot is the answer.
                nearest_solution(&self.params, &self.geometry, &pose, *branch, &reference).unwrap_or(reference)
            }
        }
    }

    /// Angle, speed and acceleration of joint segment `index` at `t`, with the previous
    /// joint segment when they overlap.
    fn joint_reference(&self, index: usize, t: f64) -> Reference {
        let one = |seg: &Segment| -> Reference {
            let Kind::Joint { start, stop } = &seg.kind else { return (seg.end, Vec6::zeros(), Vec6::zeros()) };
            let u = if seg.duration > 0.0 { (t - seg.start_time) / seg.duration } else { 1.0 };
            if u <= 0.0 {
                return (*start, Vec6::zeros(), Vec6::zeros());
            }
            if u >= 1.0 {
                return (*stop, Vec6::zeros(), Vec6::zeros());
            }
            let (s, ds, dds) = quintic(u, seg.duration);
            let d = stop - start;
            (start + d * s, d * ds, d * dds)
        };
        let seg = &self.segments[index];
        let own = one(seg);
        if index > 0 {
            let prev = &self.segments[index - 1];
            if prev.overlap_next > 0.0 && t < prev.start_time + prev.duration {
                let a = one(prev);
                return (a.0 + (own.0 - seg.begin), a.1 + own.1, a.2 + own.2);
            }
        }
        own
    }

    /// The segment whose time `t` is in (the later of two overlapping ones), or `None`
    /// before the first and after the last.
    fn active(&self, t: f64) -> Option<usize> {
        if self.segments.is_empty() || t < self.segments[0].start_time || t > self.duration {
            return None;
        }
        // The last segment starting at or before t.
        let k = self.segments.partition_point(|s| s.start_time <= t);
        Some(k.saturating_sub(1))
    }

    /// Controller angles at `t` (s from the plan's start; at rest before and after).
    pub fn angles(&self, t: f64) -> Vec6 {
        match self.active(t) {
            None if t < 0.0 || self.segments.is_empty() => self.start,
            None => self.stop(),
            Some(k) => self.angles_of(k, t),
        }
    }

    /// Reference angle, speed and acceleration (controller angles) at `t`.
    pub fn sample(&self, t: f64) -> Reference {
        match self.active(t) {
            None => (self.angles(t), Vec6::zeros(), Vec6::zeros()),
            Some(k) if matches!(self.segments[k].kind, Kind::Joint { .. }) => self.joint_reference(k, t),
            Some(k) if matches!(self.segments[k].kind, Kind::Wait) => {
                (self.segments[k].end, Vec6::zeros(), Vec6::zeros())
            }
            Some(_) => {
                let h = DIFFERENCE_STEP;
                let (a, q, b) = (self.angles(t - h), self.angles(t), self.angles(t + h));
                (q, (b - a) / (2.0 * h), (b - 2.0 * q + a) / (h * h))
            }
        }
    }

    /// The program line running at `t` (s from the plan's start): that of the move
    /// [`MotionPlan::sample`] evaluates there (of two blended by a CNT, the later, which the
    /// overlap leads into; a WAIT's while it waits), `None` before the start and after the
    /// end. Without allocating.
    pub fn line_at(&self, t: f64) -> Option<usize> {
        self.active(t).map(|k| self.segments[k].line)
    }

    /// The tool pose the plan asks for at `t` (of the angles at `t`).
    pub fn tcp_pose(&self, t: f64) -> Pose {
        tcp_pose_from_controller(&self.params, &self.angles(t))
    }

    /// Whole duration (s).
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The start angles (controller, rad): the first step's target.
    pub fn start(&self) -> &Vec6 {
        &self.start
    }

    /// The angles at the end.
    pub fn stop(&self) -> Vec6 {
        self.segments.last().map_or(self.start, |s| s.end)
    }

    /// What the planner changed or ran differently from the program (time scaling, a CNT
    /// run as FINE): one line each, with the program line.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The moves as planned, in program order.
    pub fn moves(&self) -> impl Iterator<Item = MoveSummary> + '_ {
        self.segments.iter().map(|s| {
            let (kind, ramp, path) = match &s.kind {
                Kind::Joint { .. } => ('J', 0.0, None),
                Kind::Wait => ('W', 0.0, None),
                Kind::Cartesian { path, profile, .. } => {
                    (if path.is_arc() { 'C' } else { 'L' }, profile.ramp(), Some(*path))
                }
            };
            MoveSummary {
                line: s.line,
                kind,
                start_time: s.start_time,
                end_time: s.start_time + s.duration,
                speed: s.speed,
                ramp,
                path,
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{physical_to_controller, tcp_velocity, Vec3};

    fn deg(v: [f64; 6]) -> Vec6 {
        Vec6::from(v.map(f64::to_radians))
    }

    /// A torch-down working pose in front of the robot.
    fn home() -> Vec6 {
        deg([0.0, 10.0, -10.0, 0.0, -60.0, 0.0])
    }

    fn step(line: usize, motion: Motion, speed: Speed, termination: Termination) -> ProgramStep {
        ProgramStep { line, motion, speed, termination }
    }

    fn place(j: Vec6) -> ProgramStep {
        step(1, Motion::Joint(Target::Joints(j)), Speed::Percent(100.0), Termination::Fine)
    }

    /// The pose `offset` (m) from `j`'s TCP, same orientation, in `j`'s configuration.
    fn shifted(params: &RobotParams, j: &Vec6, offset: Vec3) -> Target {
        let mut pose = tcp_pose_from_controller(params, j);
        pose.position += offset;
        Target::Pose { pose, configuration: configuration_of(params, j) }
    }

    fn position_of(target: &Target) -> Vec3 {
        match target {
            Target::Pose { pose, .. } => pose.position,
            Target::Joints(_) => unreachable!(),
        }
    }

    /// TCP velocity (m/s) of a reference.
    fn tcp_speed(params: &RobotParams, r: &Reference) -> Vec3 {
        tcp_velocity(params, &controller_to_physical(&r.0), &controller_to_physical(&r.1)).0
    }

    #[test]
    fn a_line_runs_on_the_line_at_the_commanded_speed_with_the_orientation_held() {
        let p = RobotParams::default();
        let start = tcp_pose_from_controller(&p, &home());
        let to = shifted(&p, &home(), Vec3::new(0.1, 0.05, 0.0));
        let steps = [place(home()), step(2, Motion::Linear(to), Speed::Linear(0.01), Termination::Fine)];
        let plan = MotionPlan::new(&p, &steps, &PlanLimits::default()).unwrap();
        let length = 0.0125f64.sqrt();
        let ramp = 1.875 * 0.01 / 2.0;
        assert!((plan.duration() - (length / 0.01 + ramp)).abs() < 1e-12, "{}", plan.duration());
        let line = CartesianPath::line(&start, &target_pose(&p, &to));
        let n = 500;
        for k in 0..=n {
            let t = plan.duration() * k as f64 / n as f64;
            let r = plan.sample(t);
            let pose = tcp_pose_from_controller(&p, &r.0);
            assert!(line.distance(&pose.position) < 1e-9, "t {t}: {}", line.distance(&pose.position));
            assert!((pose.rotation - start.rotation).norm() < 1e-9, "t {t}");
            let v = tcp_speed(&p, &r).norm();
            if t > ramp + 0.01 && t < plan.duration() - ramp - 0.01 {
                assert!((v - 0.01).abs() < 1e-8, "t {t}: {v}");
            }
        }
        assert!((tcp_pose_from_controller(&p, &plan.stop()).position - position_of(&to)).norm() < 1e-12);
        assert_eq!(plan.sample(plan.duration() + 1.0).1, Vec6::zeros());
    }

    #[test]
    fn an_arc_passes_through_its_points_at_the_commanded_speed() {
        let p = RobotParams::default();
        let (via, to) =
            (shifted(&p, &home(), Vec3::new(0.05, 0.05, 0.0)), shifted(&p, &home(), Vec3::new(0.0, 0.1, 0.0)));
        let steps = [place(home()), step(2, Motion::Circular { via, to }, Speed::Linear(0.02), Termination::Fine)];
        let plan = MotionPlan::new(&p, &steps, &PlanLimits::default()).unwrap();
        let summary: Vec<MoveSummary> = plan.moves().collect();
        assert_eq!(summary[0].kind, 'C');
        let arc = summary[0].path.unwrap();
        assert!((arc.length() - std::f64::consts::PI * 0.05).abs() < 1e-12);
        let mut nearest_via = f64::INFINITY;
        for k in 0..=400 {
            let t = plan.duration() * k as f64 / 400.0;
            let r = plan.sample(t);
            let x = tcp_pose_from_controller(&p, &r.0).position;
            assert!(arc.distance(&x) < 1e-9);
            nearest_via = nearest_via.min((x - position_of(&via)).norm());
            if t > summary[0].ramp + 0.01 && t < plan.duration() - summary[0].ramp - 0.01 {
                assert!((tcp_speed(&p, &r).norm() - 0.02).abs() < 1e-7, "t {t}");
            }
        }
        assert!(nearest_via < 0.02 * plan.duration() / 400.0);
    }

    /// The smallest distance of the planned TCP from `corner`, and the lowest TCP speed
    /// between the two moves' cruises.
    fn corner_pass(n: Option<u32>) -> (f64, f64) {
        let p = RobotParams::default();
        let corner = shifted(&p, &home(), Vec3::new(0.05, 0.0, 0.0));
        let end = shifted(&p, &home(), Vec3::new(0.05, 0.05, 0.0));
        let termination = n.map_or(Termination::Fine, Termination::Cnt);
        let steps = [
            place(home()),
            step(2, Motion::Linear(corner), Speed::Linear(0.1), termination),
            step(3, Motion::Linear(end), Speed::Linear(0.1), Termination::Fine),
        ];
        let plan = MotionPlan::new(&p, &steps, &PlanLimits::default()).unwrap();
        let (mut nearest, mut slowest) = (f64::INFINITY, f64::INFINITY);
        for k in 0..=4000 {
            let t = plan.duration() * k as f64 / 4000.0;
            let r = plan.sample(t);
            nearest = nearest.min((tcp_pose_from_controller(&p, &r.0).position - position_of(&corner)).norm());
            // From the first move's cruise (50 mm at 0.1 m/s, ramps of 94 ms) to the second's.
            if t > 0.45 && t < 0.65 {
                slowest = slowest.min(tcp_speed(&p, &r).norm());
            }
        }
        (nearest, slowest)
    }

    #[test]
    fn fine_stops_at_the_corner_and_cnt_rounds_it_more_as_n_grows() {
        let (fine, fine_speed) = corner_pass(None);
        assert!(fine < 1e-9 && fine_speed < 1e-6, "{fine} {fine_speed}");
        let (cnt0, _) = corner_pass(Some(0));
        assert!(cnt0 < 1e-9);
        let (cnt50, speed50) = corner_pass(Some(50));
        let (cnt100, speed100) = corner_pass(Some(100));
        assert!(cnt50 > 1e-5 && cnt100 > cnt50, "{cnt50} {cnt100}");
        // At CNT100, half way through the overlap each move is v T_r Q(1/2) from the corner.
        let expected = 2f64.sqrt() * 0.078125 * 0.1 * 0.09375;
        assert!((cnt100 - expected).abs() < 1e-6, "{cnt100} vs {expected}");
        assert!(speed100 > speed50 && speed50 > 0.0, "{speed50} {speed100}");
    }

    #[test]
    fn speeds_and_accelerations_are_the_derivatives_through_a_blend() {
        let p = RobotParams::default();
        let corner = shifted(&p, &home(), Vec3::new(0.05, 0.0, 0.0));
        let end = shifted(&p, &home(), Vec3::new(0.05, 0.05, 0.02));
        let steps = [
            place(home()),
            step(2, Motion::Linear(corner), Speed::Linear(0.1), Termination::Cnt(80)),
            step(3, Motion::Linear(end), Speed::Linear(0.2), Termination::Cnt(50)),
            step(4, Motion::Joint(Target::Joints(home())), Speed::Percent(20.0), Termination::Cnt(100)),
            step(
                5,
                Motion::Joint(Target::Joints(deg([10.0, 0.0, 0.0, 0.0, -50.0, 0.0]))),
                Speed::Percent(20.0),
                Termination::Fine,
            ),
        ];
        let plan = MotionPlan::new(&p, &steps, &PlanLimits::default()).unwrap();
        assert!(plan.notes().iter().any(|n| n.contains("line 3: CNT50") && n.contains("FINE")), "{:?}", plan.notes());
        let h = 1e-3;
        let n = 3000;
        for k in 1..n {
            let t = plan.duration() * k as f64 / n as f64;
            let (r, a, b) = (plan.sample(t), plan.sample(t - h), plan.sample(t + h));
            let speed = (b.0 - a.0) / (2.0 * h);
            assert!((speed - r.1).abs().max() < 1e-3 * (1.0 + r.1.abs().max()), "t {t}: {speed} vs {}", r.1);
            let acceleration = (b.1 - a.1) / (2.0 * h);
            assert!((acceleration - r.2).abs().max() < 0.05 * (1.0 + r.2.abs().max()), "t {t}");
        }
    }

    #[test]
    fn a_move_too_fast_for_a_joint_is_slowed_to_its_maximum_speed() {
        let p = RobotParams::default();
        let to = shifted(&p, &home(), Vec3::new(0.0, 0.4, 0.0));
        let steps = [place(home()), step(2, Motion::Linear(to), Speed::Linear(4.0), Termination::Fine)];
        let limits = PlanLimits { acceleration: 50.0, ..PlanLimits::default() };
        let plan = MotionPlan::new(&p, &steps, &limits).unwrap();
        assert!(plan.notes().iter().any(|n| n.starts_with("line 2: slowed to")), "{:?}", plan.notes());
        let mut highest: f64 = 0.0;
        for k in 0..=4000 {
            let (_, qd, _) = plan.sample(plan.duration() * k as f64 / 4000.0);
            for i in 0..N_JOINTS {
                highest = highest.max(qd[i].abs() / p.limits[i].max_speed);
            }
        }
        assert!(highest <= 1.0 && highest > 0.9, "{highest}");
    }

    #[test]
    fn what_cannot_run_is_refused_with_its_line() {
        let p = RobotParams::default();
        let limits = PlanLimits::default();
        let refusal = |steps: &[ProgramStep]| MotionPlan::new(&p, steps, &limits).unwrap_err().to_string();
        // Through the wrist singularity: from J5 = +20 deg to the pose of J5 = -20 deg, in
        // the same (No-flip) configuration: (J4 + 180, +20, J6 + 180).
        let (a, b) = (deg([0.0, 0.0, 0.0, 0.0, 20.0, 0.0]), deg([0.0, 0.0, 0.0, 180.0, 20.0, 180.0]));
        let e =
            refusal(&[place(a), step(7, Motion::Linear(Target::Joints(b)), Speed::Linear(0.05), Termination::Fine)]);
        assert!(e.starts_with("line 7: ") && e.contains("wrist (J5 = 0) singularity"), "{e}");
        // The same pose in joint form with J5 = -20 deg is the Flip configuration: refused as a change.
        let flip = deg([0.0, 0.0, 0.0, 0.0, -20.0, 0.0]);
        let e =
            refusal(&[place(a), step(8, Motion::Linear(Target::Joints(flip)), Speed::Linear(0.05), Termination::Fine)]);
        assert!(
            e.starts_with("line 8: ") && e.contains("cannot change the configuration") && e.contains("'F U T'"),
            "{e}"
        );
        // Out of reach.
        let far = shifted(&p, &home(), Vec3::new(1.0, 0.0, 0.0));
        let e = refusal(&[place(home()), step(3, Motion::Linear(far), Speed::Linear(0.1), Termination::Fine)]);
        assert!(e.starts_with("line 3: at ") && e.contains("outside the arm's reach"), "{e}");
        // Units that do not fit the move.
        let near = shifted(&p, &home(), Vec3::new(0.01, 0.0, 0.0));
        let e = refusal(&[place(home()), step(4, Motion::Linear(near), Speed::Percent(50.0), Termination::Fine)]);
        assert!(e.starts_with("line 4: ") && e.contains("not %"), "{e}");
        let e = refusal(&[place(home()), step(5, Motion::Joint(near), Speed::Linear(0.1), Termination::Fine)]);
        assert!(e.starts_with("line 5: ") && e.contains("% or sec"), "{e}");
        // A configuration change on a line.
        let mut flipped = near;
        if let Target::Pose { configuration, .. } = &mut flipped {
            configuration.flip = !configuration.flip;
        }
        let e = refusal(&[place(home()), step(6, Motion::Linear(flipped), Speed::Linear(0.1), Termination::Fine)]);
        assert!(e.starts_with("line 6: ") && e.contains("cannot change the configuration"), "{e}");
        // A joint target beyond a limit.
        let e = refusal(&[
            place(home()),
            step(
                8,
                Motion::Joint(Target::Joints(deg([0.0, 0.0, 0.0, 0.0, 150.0, 0.0]))),
                Speed::Percent(10.0),
                Termination::Fine,
            ),
        ]);
        assert!(e.starts_with("line 8: J5 would be 150.000 deg"), "{e}");
        // A first step that is not a move to a position.
        let e = refusal(&[step(2, Motion::Wait(1.0), Speed::Percent(1.0), Termination::Fine)]);
        assert!(e.starts_with("line 2: the first motion"), "{e}");
        // An arc on a line.
        let e = refusal(&[
            place(home()),
            step(
                9,
                Motion::Circular { via: near, to: shifted(&p, &home(), Vec3::new(0.02, 0.0, 0.0)) },
                Speed::Linear(0.1),
                Termination::Fine,
            ),
        ]);
        assert!(e.starts_with("line 9: ") && e.contains("on one line"), "{e}");
    }

    #[test]
    fn a_wait_holds_the_pose_and_the_start_is_the_first_position() {
        let p = RobotParams::default();
        let steps = [
            place(home()),
            step(2, Motion::Wait(0.5), Speed::Percent(1.0), Termination::Fine),
            step(
                3,
                Motion::Joint(Target::Joints(deg([5.0, 10.0, -10.0, 0.0, -60.0, 0.0]))),
                Speed::Percent(50.0),
                Termination::Fine,
            ),
        ];
        let plan = MotionPlan::new(&p, &steps, &PlanLimits::default()).unwrap();
        assert_eq!(plan.start(), &home());
        assert_eq!(plan.sample(0.3), (home(), Vec6::zeros(), Vec6::zeros()));
        // J1 5 deg at 50 % of 150 deg/s: 1.875 * 5 / 75 s.
        assert!((plan.duration() - (0.5 + 1.875 * 5.0 / 75.0)).abs() < 1e-12);
        assert_eq!(physical_to_controller(&controller_to_physical(&plan.stop())), plan.stop());
    }
}
