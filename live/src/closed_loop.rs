//! The closed loop through the two FMUs' C API, one communication step at a time, as a
//! sequential master (`examples/python/closed_loop.py`'s order): at `t_k` the controller gets
//! the robot's outputs `y_k` and the pendant's reference `r_k`, its torque goes to the robot,
//! both step to `t_k + h`, the robot's outputs are read, the pendant moves its reference on.
//!
//! The controller runs with `reference.source = 1` (the external reference) and
//! `control.prediction = false`: a sequential master sets the next measurement before it reads
//! the torque, so the prediction after each step (for Jacobi masters) would be computed and
//! thrown away; without it the torques are the same to the bit. Its inputs (reference and
//! measurement) go in one `fmi2SetReal`, which computes the torque once. Both FMUs get
//! the same payload (one parameter set for the robot and the controller's model of it) and
//! the robot starts at rest at the pendant's reference (`joint[i].initialAngle`).
//! [`ClosedLoop::step`] allocates nothing: the value references and buffers are fixed arrays.

use crate::fmi::{Instance, Unpacked};
use crate::jog::{Axes, Jog};
use am100ib::robot::Vec6;

/// The communication step (s): the controller's 1 ms.
pub const STEP: f64 = 1e-3;

/// The payload (as the SSP variant's `payload.*`): mass (kg), centre of mass in the flange
/// frame (m). The inertia about the centre of mass is left at the FMUs' default (none).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Payload {
    pub mass: f64,
    pub com: [f64; 3],
}

impl Default for Payload {
    fn default() -> Self {
        Payload { mass: 0.0, com: [0.0; 3] }
    }
}

/// What the loop reads each step (SI, controller angles).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    pub t: f64,
    pub q: [f64; 6],
    pub qd: [f64; 6],
    /// The controller's driving torque on each motor shaft (N.m).
    pub drive_torque: [f64; 6],
    /// The loading torque of each motor shaft (`motor[i].torque`, N.m).
    pub load_torque: [f64; 6],
    pub current: [f64; 6],
    pub motor_speed: [f64; 6],
    /// TCP x, y, z (m), W, P, R (rad) in WORLD.
    pub tcp: [f64; 6],
    pub reference: [f64; 6],
}

/// One communication step as the master did it (a row of a recording,
/// [`crate::recording`]): at `sample.t` the robot's outputs `sample` (read after the previous
/// step or after initialization), the inputs set on the controller then (`external`: the
/// reference angles, speeds and accelerations; the measurement is `sample.q`, `sample.qd`)
/// and its torque `sample.drive_torque`, set on the robot for the step from `sample.t`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Row {
    pub sample: Sample,
    pub external: [f64; 18],
}

struct RobotVrs {
    angle: [u32; 6],
    speed: [u32; 6],
    drive_torque: [u32; 6],
    load_torque: [u32; 6],
    current: [u32; 6],
    motor_speed: [u32; 6],
    tcp: [u32; 6],
}

struct ControllerVrs {
    /// Every input in one call: `reference[i].external.angle`, `.speed`, `.acceleration`,
    /// then `joint[i].angle`, `joint[i].speed`.
    inputs: [u32; 30],
    torque: [u32; 6],
}

/// The robot and the controller FMUs in closed loop, and the pendant.
pub struct ClosedLoop {
    robot: Instance,
    controller: Instance,
    rv: RobotVrs,
    cv: ControllerVrs,
    pub jog: Jog,
    pub sample: Sample,
    pub payload: Payload,
    /// The peak torque of each drive (N.m), as the robot FMU declares it.
    pub peak_torque: [f64; 6],
    /// The controller's inputs as set, in the order of `ControllerVrs::inputs`.
    inputs: [f64; 30],
    /// The last step as done (its start).
    pub row: Row,
    /// The robot's start pose (`joint[i].initialAngle`, controller angles) and the start time
    /// these instances were initialized at.
    pub start_angle: [f64; 6],
    pub start_time: f64,
}

/// The payload's parameters, by name (both FMUs have them: one parameter set).
fn payload_values(p: &Payload) -> [(&'static str, f64); 4] {
    [("payload.mass", p.mass), ("payload.com.x", p.com[0]), ("payload.com.y", p.com[1]), ("payload.com.z", p.com[2])]
}

/// The controller's settings for this master: the external reference, no prediction.
const REFERENCE_SOURCE: (&str, i32) = ("reference.source", 1);
const PREDICTION: (&str, bool) = ("control.prediction", false);

/// The controller's external reference at the start: at rest at `q0`.
fn external_start(q0: &[f64; 6]) -> Vec<(String, f64)> {
    let mut values = Vec::with_capacity(18);
    for (what, v) in [("angle", Some(q0)), ("speed", None), ("acceleration", None)] {
        for i in 0..6 {
            values.push((format!("reference[{}].external.{what}", i + 1), v.map_or(0.0, |q| q[i])));
        }
    }
    values
}

/// The robot's start pose parameters, by name.
fn initial_angles(q0: &[f64; 6]) -> Vec<(String, f64)> {
    (0..6).map(|i| (format!("joint[{}].initialAngle", i + 1), q0[i])).collect()
}

/// Sets `values` (Real variables by name) on `inst` of `fmu`.
fn set_reals<S: AsRef<str>>(fmu: &Unpacked, inst: &Instance, values: &[(S, f64)]) -> Result<(), String> {
    let vrs = values.iter().map(|(n, _)| fmu.vr(n.as_ref())).collect::<Result<Vec<_>, _>>()?;
    inst.set_real(&vrs, &values.iter().map(|(_, v)| *v).collect::<Vec<_>>())
}

/// The pendant's reference as the controller's external reference inputs: angles, speeds,
/// accelerations (the first 18 of `ControllerVrs::inputs`, as in [`Row::external`]).
pub fn external_reference(jog: &Jog) -> [f64; 18] {
    let (q, v, a) = jog.reference();
    let mut r = [0.0; 18];
    for (k, part) in [q, v, a].iter().enumerate() {
        r[6 * k..6 * k + 6].copy_from_slice(part.as_slice());
    }
    r
}

fn cat<const N: usize>(parts: &[[u32; 6]]) -> [u32; N] {
    let mut out = [0; N];
    for (k, p) in parts.iter().enumerate() {
        out[6 * k..6 * k + 6].copy_from_slice(p);
    }
    out
}

impl ClosedLoop {
    /// Both FMUs instantiated and initialized at `start` (s), the robot at rest at `q` (or at
    /// its default start pose when `None`), with `payload`.
    pub fn new(
        robot: &Unpacked,
        controller: &Unpacked,
        q: Option<Vec6>,
        payload: Payload,
        start: f64,
    ) -> Result<Self, String> {
        let rv = RobotVrs {
            angle: robot.axes("joint[{i}].angle")?,
            speed: robot.axes("joint[{i}].speed")?,
            drive_torque: robot.axes("drive[{i}].torque")?,
            load_torque: robot.axes("motor[{i}].torque")?,
            current: robot.axes("motor[{i}].current")?,
            motor_speed: robot.axes("motor[{i}].speed")?,
            tcp: ["tcp.x", "tcp.y", "tcp.z", "tcp.w", "tcp.p", "tcp.r"]
                .iter()
                .map(|n| robot.vr(n))
                .collect::<Result<Vec<_>, _>>()?
                .try_into()
                .unwrap(),
        };
        let cv = ControllerVrs {
            inputs: cat(&[
                controller.axes("reference[{i}].external.angle")?,
                controller.axes("reference[{i}].external.speed")?,
                controller.axes("reference[{i}].external.acceleration")?,
                controller.axes("joint[{i}].angle")?,
                controller.axes("joint[{i}].speed")?,
            ]),
            torque: controller.axes("drive[{i}].torque")?,
        };
        let mut r = Instance::new(robot, "robot")?;
        let mut c = Instance::new(controller, "controller")?;
        // Set before initialization (start_values lists the same): the payload on both (one
        // parameter set), the controller's settings; the start pose once known (below).
        for (fmu, inst) in [(robot, &r), (controller, &c)] {
            set_reals(fmu, inst, &payload_values(&payload))?;
        }
        c.set_integer(&[controller.vr(REFERENCE_SOURCE.0)?], &[REFERENCE_SOURCE.1])?;
        c.set_boolean(&[controller.vr(PREDICTION.0)?], &[PREDICTION.1])?;
        let initial = robot.axes("joint[{i}].initialAngle")?;
        if let Some(q) = q {
            set_reals(robot, &r, &initial_angles(&q.into()))?;
        }
        r.enter_initialization(start)?;
        // The parameters are readable in initialization mode: the axes and drives as the
        // robot declares them, its start pose.
        let mut axes = [[0.0; 6]; 3];
        for (k, name) in ["joint[{i}].lowerLimit", "joint[{i}].upperLimit", "joint[{i}].maxSpeed"].iter().enumerate() {
            r.get_real(&robot.axes(name)?, &mut axes[k])?;
        }
        let axes = Axes { lower: Vec6::from(axes[0]), upper: Vec6::from(axes[1]), max_speed: Vec6::from(axes[2]) };
        let mut peak_torque = [0.0; 6];
        r.get_real(&robot.axes("drive[{i}].peakTorque")?, &mut peak_torque)?;
        let mut q0 = [0.0; 6];
        r.get_real(&initial, &mut q0)?;
        let q = Vec6::from(q0);
        set_reals(controller, &c, &external_start(&q0))?;
        c.enter_initialization(start)?;
        r.exit_initialization()?;
        c.exit_initialization()?;
        let mut lp = ClosedLoop {
            robot: r,
            controller: c,
            rv,
            cv,
            jog: Jog::new(axes, q),
            sample: Sample::default(),
            payload,
            peak_torque,
            inputs: [0.0; 30],
            row: Row::default(),
            start_angle: q0,
            start_time: start,
        };
        lp.sample.t = start;
        lp.read_robot()?;
        Ok(lp)
    }

    /// Every value [`ClosedLoop::new`] set on the two FMUs before initializing them, by FMU
    /// and variable name, and the start time (for a recording: enough to make the same
    /// instances again). The robot's start pose is given even when it was its default.
    pub fn start_values(&self) -> serde_json::Value {
        use serde_json::{Map, Value};
        let reals = |values: &mut Map<String, Value>, named: Vec<(String, f64)>| {
            values.extend(named.into_iter().map(|(n, v)| (n, v.into())));
        };
        let payload: Vec<(String, f64)> = payload_values(&self.payload).map(|(n, v)| (n.to_string(), v)).into();
        let (mut robot, mut controller) = (Map::new(), Map::new());
        reals(&mut robot, payload.clone());
        reals(&mut robot, initial_angles(&self.start_angle));
        reals(&mut controller, payload);
        controller.insert(REFERENCE_SOURCE.0.into(), REFERENCE_SOURCE.1.into());
        controller.insert(PREDICTION.0.into(), PREDICTION.1.into());
        reals(&mut controller, external_start(&self.start_angle));
        serde_json::json!({"time": self.start_time, "robot": robot, "controller": controller})
    }

    fn read_robot(&mut self) -> Result<(), String> {
        let s = &mut self.sample;
        let r = &self.robot;
        r.get_real(&self.rv.angle, &mut s.q)?;
        r.get_real(&self.rv.speed, &mut s.qd)?;
        r.get_real(&self.rv.load_torque, &mut s.load_torque)?;
        r.get_real(&self.rv.current, &mut s.current)?;
        r.get_real(&self.rv.motor_speed, &mut s.motor_speed)?;
        r.get_real(&self.rv.tcp, &mut s.tcp)?;
        s.reference.copy_from_slice(self.jog.q.as_slice());
        Ok(())
    }

    /// One communication step from `sample.t`; `wall` is the wall clock (s) for the
    /// pendant's hold-to-run (in a run without pacing, the simulation time).
    pub fn step(&mut self, wall: f64) -> Result<(), String> {
        let t = self.sample.t;
        self.jog.watchdog(wall);
        // The controller: measurement y_k and reference r_k at t_k, its torque u_k.
        self.inputs[..18].copy_from_slice(&external_reference(&self.jog));
        self.inputs[18..24].copy_from_slice(&self.sample.q);
        self.inputs[24..].copy_from_slice(&self.sample.qd);
        self.controller.set_real(&self.cv.inputs, &self.inputs)?;
        self.controller.get_real(&self.cv.torque, &mut self.sample.drive_torque)?;
        self.row.sample = self.sample;
        self.row.external.copy_from_slice(&self.inputs[..18]);
        // The robot under u_k over the step; both step.
        self.robot.set_real(&self.rv.drive_torque, &self.sample.drive_torque)?;
        self.robot.do_step(t, STEP)?;
        self.controller.do_step(t, STEP)?;
        self.jog.step(t, STEP);
        self.sample.t = t + STEP;
        self.read_robot()
    }
}
