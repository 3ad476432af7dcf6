//! The robot as an FMU model: the variable table of the Fanuc AM100iB FMU and the
//! [`FmuModel`] implementation that joins it to the physics.
//!
//! Value references are grouped by kind, `base + i` for axis `i = 1..6`:
//!
//! | vr | variables |
//! |---|---|
//! | 0 | `time` |
//! | 101.., 111.. | inputs `drive[i].torque`, `drive[i].friction` |
//! | 121.. | `drive[i].saturated` (Boolean) |
//! | 201.., 211.., 221.., 231.. | `joint[i].angle`, `.speed`, `.acceleration`, `.torque` |
//! | 301.., 311.., 321.., 331.. | `motor[i].torque`, `.angle`, `.speed`, `.power` |
//! | 341.., 351.., 361.. | `motor[i].current`, `.voltage`, `.electricalPower` |
//! | 400..408 | `tcp.x/y/z`, `tcp.w/p/r`, `tcp.vx/vy/vz` |
//! | 500..506 | energies |
//! | 510, 511, 512, 515, 516 | model exchange: the derivatives of the energy integrals (500, 501, 502, 505, 506) |
//! | 1000 + k | row k of [`parameter_table`](am100ib::robot::parameter_table) (`drive[i].peakTorque` among them), declared by [`crate::parameters`] (the controller FMU declares them too) |
//! | 2000, 2001, 2002 | `solver.step`, `hardStops.enabled`, `hardStops.eventIndicators` |
//! | 2011.., 2021.. | `joint[i].initialAngle`, `.initialSpeed` |
//!
//! Model exchange (`model_exchange`): the continuous states are the joint angles and
//! speeds (controller convention) and the five energy integrals; their derivatives are
//! `joint[i].speed`, `joint[i].acceleration` and the `der(...)` locals.

use std::fmt;

use std::cell::OnceCell;

use crate::parameters;
pub use crate::parameters::DEFAULT_SOLVER_STEP;
use crate::shared_variables::{
    j3_note_with_physical as j3_note, physical_j3_note, VR_DRIVE_TORQUE, VR_JOINT_ANGLE, VR_JOINT_SPEED, VR_TIME,
};
use crate::units as u;
use am100ib::robot::{
    controller_to_physical, electrics, hard_stops::Contacts, kinetic_energy, link_poses, physical_to_controller,
    potential_energy_of, tcp_pose_of, tcp_velocity_of, wpr_from_rotation, Evaluation, MotorInputs, RobotParams,
    RobotSystem, SaturationEpisodes, Vec6, N_JOINTS,
};
use am100ib::sim::{advance, check_step, Rate, State};
use fmi2_export::table::{Place, Table};
use fmi2_export::variables::{Causality, Unit, Variability};
use fmi2_export::{axis_place, place};
use fmi2_export::{FmuModel, ModelError, ModelExchangeInfo, StepOutcome};

/// Bounds of `solver.step` (s): below 1e-7 s a communication step of 1 s would take
/// 10^7 substeps; 0.1 s is a hard cap. Within them, `exit_initialization` refuses a step
/// too large for the stiffest mode of the parameter set (`sim::stability`): with the
/// default hard stops that is about 26 ms (J6, the smallest inertia).
pub const MIN_SOLVER_STEP: f64 = 1.0e-7;
pub const MAX_SOLVER_STEP: f64 = 0.1;

const VR_DRIVE_FRICTION: u32 = 110;
const VR_DRIVE_SATURATED: u32 = 120;
const VR_JOINT_ACCELERATION: u32 = 220;
const VR_JOINT_TORQUE: u32 = 230;
const VR_MOTOR_TORQUE: u32 = 300;
const VR_MOTOR_ANGLE: u32 = 310;
const VR_MOTOR_SPEED: u32 = 320;
const VR_MOTOR_POWER: u32 = 330;
const VR_MOTOR_CURRENT: u32 = 340;
const VR_MOTOR_VOLTAGE: u32 = 350;
const VR_MOTOR_ELECTRICAL_POWER: u32 = 360;
const VR_TCP: u32 = 400;
const VR_ENERGY: u32 = 500;
/// `VR_ENERGY_RATE + k` is the derivative of energy `VR_ENERGY + k` (the integrals only).
const VR_ENERGY_RATE: u32 = 510;
const VR_SOLVER_STEP: u32 = 2000;
const VR_EVENT_INDICATORS: u32 = 2002;
const VR_INITIAL_ANGLE: u32 = 2010;
const VR_INITIAL_SPEED: u32 = 2020;

const TCP_NAMES: [(&str, &str); 9] = [
    ("tcp.x", "x of the TCP in WORLD"),
    ("tcp.y", "y of the TCP in WORLD"),
    ("tcp.z", "z of the TCP in WORLD (0 at the J2 axis height, 0.450 m above the base plate)"),
    ("tcp.w", "Fanuc W of the tool frame in WORLD (rotation about x; R = Rz(r) Ry(p) Rx(w))"),
    ("tcp.p", "Fanuc P of the tool frame in WORLD (rotation about y), in [-90, 90] deg"),
    ("tcp.r", "Fanuc R of the tool frame in WORLD (rotation about z); 0 at P = +-90 deg (gimbal lock)"),
    ("tcp.vx", "x of the TCP linear velocity in WORLD"),
    ("tcp.vy", "y of the TCP linear velocity in WORLD"),
    ("tcp.vz", "z of the TCP linear velocity in WORLD"),
];
/// An energy output.
struct Energy {
    name: &'static str,
    description: &'static str,
    /// Its value: an integral of the state, or computed from it.
    value: fn(&RobotFmu) -> f64,
}

const ENERGIES: [Energy; N_ENERGIES] = [
    Energy {
        name: "drives.energy",
        description: "work done by the six driving torques on the motor shafts since the start",
        value: |m| m.state.drive_work,
    },
    Energy {
        name: "friction.energy",
        description: "energy dissipated by friction since the start: internal friction model minus the work of the drive[i].friction inputs",
        value: |m| m.state.friction_loss,
    },
    Energy {
        name: "stops.work",
        description: "work done on the arm by the hard stops since the start (their spring energy included): drives.energy - friction.energy + stops.work = change of kinetic + potential energy",
        value: |m| m.state.stop_work,
    },
    Energy {
        name: "robot.kineticEnergy",
        description: "kinetic energy of links, payload and motor rotors",
        value: |m| m.kinetic_energy(),
    },
    Energy {
        name: "robot.potentialEnergy",
        description: "gravitational potential energy of links and payload, zero at the WORLD origin",
        value: |m| m.pose().potential_energy,
    },
    Energy {
        name: "drives.electricalEnergy",
        description: "electrical energy drawn by the six motors since the start (u i integrated): drives.energy + drives.copperLoss when backEmfConstant = torqueConstant",
        value: |m| m.state.electrical_energy,
    },
    Energy {
        name: "drives.copperLoss",
        description: "energy lost in the six motors' windings since the start (R i^2 integrated)",
        value: |m| m.state.copper_loss,
    },
];
const N_ENERGIES: usize = 7;
/// The energies that are integrals of the motion (continuous states in model exchange):
/// their index in [`ENERGIES`] and what their derivative is.
const INTEGRALS: [(usize, &str); 5] = [
    (0, "power of the six driving torques on the motor shafts"),
    (1, "power dissipated by friction: internal friction model minus the power of the drive[i].friction inputs"),
    (2, "power of the hard stops on the arm"),
    (5, "electrical power drawn by the six motors"),
    (6, "copper loss power of the six motors' windings"),
];
/// The nominal of the energy integrals (J), their error scale for a variable-step solver:
/// the order of the work of a second of motion.
const ENERGY_NOMINAL: f64 = 100.0;

/// The outputs of one instant that follow from the evaluation of the equations of motion
/// (joint accelerations, loading torques) and from the drive train under the inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DriveOutputs {
    joint_acceleration: Vec6,
    member_torque: Vec6,
    motor_torque: Vec6,
    motor_angle: Vec6,
    motor_speed: Vec6,
    motor_power: Vec6,
    motor_current: Vec6,
    motor_voltage: Vec6,
    motor_electrical_power: Vec6,
}

impl DriveOutputs {
    const NAN: DriveOutputs = {
        let n = Vec6::new(f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN);
        DriveOutputs {
            joint_acceleration: n,
            member_torque: n,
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
struct PoseOutputs {
    tcp: [f64; 9],
    potential_energy: f64,
}

impl PoseOutputs {
    const NAN: PoseOutputs = PoseOutputs { tcp: [f64::NAN; 9], potential_energy: f64::NAN };
}

am100ib::cpu::multiversion! {
    /// The dynamics at `state` under `inputs`, the hard stops on the branches `contacts`;
    /// `None` when the inertia matrix is singular.
    fn evaluate(system: &RobotSystem, contacts: &Contacts, state: &State, inputs: &MotorInputs) -> Option<Evaluation> {
        system.evaluate_on(contacts, &state.q, &state.v, inputs)
    }
}

am100ib::cpu::multiversion! {
    /// [`DriveOutputs`] at `state` under `inputs`, from the evaluation `e` of its dynamics.
    fn drive_outputs(system: &RobotSystem, e: &Evaluation, state: &State, inputs: &MotorInputs) -> DriveOutputs {
        let p = &system.params;
        let ratio = Vec6::from_fn(|i, _| p.drives[i].ratio);
        let el: [_; N_JOINTS] =
            std::array::from_fn(|i| electrics(&p.motors[i], inputs.drive_torque[i], e.drive.motor_speed[i]));
        DriveOutputs {
            joint_acceleration: physical_to_controller(&e.a),
            member_torque: e.member_torque,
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
    fn pose_outputs(system: &RobotSystem, state: &State) -> PoseOutputs {
        let p = &system.params;
        let links = link_poses(p, &state.q);
        let pose = tcp_pose_of(p, &links);
        let wpr = wpr_from_rotation(&pose.rotation);
        let (v, _) = tcp_velocity_of(p, &links, &state.v);
        PoseOutputs {
            tcp: [pose.position.x, pose.position.y, pose.position.z, wpr.x, wpr.y, wpr.z, v.x, v.y, v.z],
            potential_energy: potential_energy_of(&system.model, &links),
        }
    }
}

am100ib::cpu::multiversion! {
    /// The kinetic energy at `state` (a mass matrix of its own).
    fn kinetic_energy_at(system: &RobotSystem, state: &State) -> f64 {
        kinetic_energy(&system.model, &state.q, &state.v)
    }
}

/// The outputs of the current parameters, state and inputs, in groups by what they are
/// computed from; each group is computed on its first read after a change (a step, a set,
/// a restored state) and kept until the next. A step therefore costs the integration only,
/// and `fmi2GetReal` computes what the master reads: the joint angles and speeds are the
/// state itself, a read of every output computes each group once. Each group is a function
/// of what it is computed from, so a value is the same bits whenever it is read.
///
/// Interior mutability (`OnceCell`) because reads take `&RobotFmu`: the variable table's
/// getters, [`fmi2_export::Direct::get`] and every other reader see a model that
/// cannot be stale, with no call to remember before reading.
#[derive(Debug, Clone, Default)]
struct Outputs {
    /// The dynamics at the state and inputs, shared by the drive outputs and model
    /// exchange's derivatives. `None` when the inertia matrix is singular: then every
    /// output but the joint angles and speeds is NaN.
    evaluation: OnceCell<Option<Evaluation>>,
    drives: OnceCell<DriveOutputs>,
    pose: OnceCell<PoseOutputs>,
    kinetic_energy: OnceCell<f64>,
    /// Model exchange: the derivatives of the state (`None`: singular inertia matrix).
    rates: OnceCell<Option<Rate>>,
}

/// Derived data: two models with the same parameters, state and inputs are equal whatever
/// each has computed of its outputs so far.
impl PartialEq for Outputs {
    fn eq(&self, _: &Outputs) -> bool {
        true
    }
}

/// The Fanuc AM100iB FMU model.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotFmu {
    /// Parameters as set; copied into `system` at the end of initialization.
    params: RobotParams,
    system: RobotSystem,
    solver_step: f64,
    /// The start state as set (`joint[i].initialAngle`, `.initialSpeed`; controller angles).
    start_angle: Vec6,
    start_speed: Vec6,
    /// The driving torques as set (`drive[i].torque`). `inputs` holds what the drives deliver:
    /// these within the peak torques ([`RobotFmu::apply_drive_limits`]).
    drive_command: Vec6,
    inputs: MotorInputs,
    /// The side of its peak torque each drive is on: +1 limited at `+peak`, -1 at `-peak`,
    /// 0 within (`drive[i].saturated` is its being non-zero). Held in model exchange's
    /// Continuous-Time Mode ([`RobotFmu::apply_drive_limits`]); FMU state `drives.side[i]`.
    drive_side: [i32; N_JOINTS],
    /// The limiting episodes, for their reports, and those begun since the last report.
    saturation: SaturationEpisodes,
    saturation_begun: [bool; N_JOINTS],
    state: State,
    time: f64,
    initialized: bool,
    outputs: Outputs,
    /// `hardStops.eventIndicators` (model exchange).
    event_indicators: bool,
    /// Model exchange: in Continuous-Time Mode, where discrete variables are held (saved
    /// in FMU states with the instance's mode).
    continuous_time: bool,
    /// Model exchange: the branch each stop is held on between events
    /// ([`model_exchange::contact_code`]).
    held: [i32; N_JOINTS],
}

impl RobotFmu {
    /// After any change of parameters, start values, inputs or state: the outputs are
    /// computed again when read.
    fn changed(&mut self) {
        if !self.initialized {
            // Before initialization ends the outputs show the start values with the
            // parameters as currently set (when they are valid).
            self.system = RobotSystem::new(self.params.clone());
            self.state =
                State::at_rest(controller_to_physical(&self.start_angle), controller_to_physical(&self.start_speed));
        }
        self.outputs = Outputs::default();
    }

    /// The dynamics at the state and inputs, the stops on the state's branches; `None` when
    /// the inertia matrix is singular.
    pub(super) fn evaluation(&self) -> Option<&Evaluation> {
        self.outputs
            .evaluation
            .get_or_init(|| evaluate(&self.system, &self.state_contacts(), &self.state, &self.inputs))
            .as_ref()
    }

    fn drives(&self) -> &DriveOutputs {
        self.outputs.drives.get_or_init(|| match self.evaluation() {
            Some(e) => drive_outputs(&self.system, e, &self.state, &self.inputs),
            None => DriveOutputs::NAN,
        })
    }

    fn pose(&self) -> &PoseOutputs {
        self.outputs.pose.get_or_init(|| match self.evaluation() {
            Some(_) => pose_outputs(&self.system, &self.state),
            None => PoseOutputs::NAN,
        })
    }

    fn kinetic_energy(&self) -> f64 {
        *self.outputs.kinetic_energy.get_or_init(|| kinetic_energy_at(&self.system, &self.state))
    }

    /// Energy output `k` of [`ENERGIES`].
    fn energy(&self, k: usize) -> f64 {
        match self.evaluation() {
            Some(_) => (ENERGIES[k].value)(self),
            None => f64::NAN,
        }
    }
}

impl RobotFmu {
    /// The drives deliver the commanded torques within their peak torques, as a servo
    /// amplifier limits its current. Records which are limited, and which begin to be.
    ///
    /// In model exchange's Continuous-Time Mode the limiting is a frozen relation: each
    /// drive stays on the side of its peak torque it was on at the last event, delivering
    /// the command within the peak or the peak of that side (`drive[i].saturated` is a
    /// discrete variable, which changes at events only), and event indicators locate the
    /// command leaving that side ([`model_exchange`]).
    fn apply_drive_limits(&mut self) {
        if self.continuous_time {
            let (peak, command) = (&self.params.drive_limits.peak, &self.drive_command);
            let side = &self.drive_side;
            self.inputs.drive_torque =
                Vec6::from_fn(|i, _| if side[i] == 0 { command[i] } else { side[i] as f64 * peak[i] });
            return;
        }
        let s = self.params.drive_limits.saturate(&self.drive_command);
        self.inputs.drive_torque = s.torque;
        self.drive_side = self.sides_of_command();
        let begun = self.saturation.update(&s.active);
        for (pending, now) in self.saturation_begun.iter_mut().zip(begun) {
            *pending |= now;
        }
    }
}

impl RobotFmu {
    /// The side of its peak torque each drive's command is on (see `drive_side`).
    fn sides_of_command(&self) -> [i32; N_JOINTS] {
        let active = self.params.drive_limits.saturate(&self.drive_command).active;
        std::array::from_fn(|i| match (active[i], self.drive_command[i] > 0.0) {
            (false, _) => 0,
            (true, true) => 1,
            (true, false) => -1,
        })
    }
}

/// The warning of a drive whose limiting begins, formatted only when it is logged.
struct SaturationBegins {
    axis: usize,
    command: f64,
    peak: f64,
}

impl fmt::Display for SaturationBegins {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.axis + 1;
        write!(
            f,
            "drive[{n}].torque = {} N.m is beyond drive[{n}].peakTorque = {} N.m: drive {n} delivers {} N.m \
             (drive[{n}].saturated = true) until the command is back within its peak torque (logged once per episode)",
            self.command,
            self.peak,
            self.peak.copysign(self.command)
        )
    }
}

/// `Err` naming the first start angle beyond its joint's limits while the hard stops are on:
/// the stop would throw the arm back at once (its spring alone, `stopStiffness` times the
/// depth, is tens of thousands of N.m a few degrees past a main-axis limit). With the hard
/// stops off the limits are only informative, and any start angle is allowed.
fn check_start_within_limits(params: &RobotParams, start: &Vec6) -> Result<(), String> {
    if !params.hard_stops {
        return Ok(());
    }
    for (i, lim) in params.limits.iter().enumerate() {
        let (side, limit) = match start[i] {
            a if a > lim.upper => ("upperLimit", lim.upper),
            a if a < lim.lower => ("lowerLimit", lim.lower),
            _ => continue,
        };
        let n = i + 1;
        let spring = lim.stop_stiffness * (start[i] - limit).abs();
        return Err(format!(
            "joint[{n}].initialAngle = {} rad ({:.4} deg) is beyond joint[{n}].{side} = {:.4} deg: the hard stop \
             would push J{n} back with {spring:.0} N.m at the start (joint[{n}].stopStiffness times the depth). Give \
             a start angle within [{:.4}, {:.4}] deg, or set hardStops.enabled = false to start there without \
             hard stops",
            start[i],
            start[i].to_degrees(),
            limit.to_degrees(),
            lim.lower.to_degrees(),
            lim.upper.to_degrees(),
        ));
    }
    Ok(())
}

/// A block of six computed outputs of [`DriveOutputs`].
struct OutputBlock {
    vr: u32,
    name: &'static str,
    unit: Unit,
    /// `{i}` is the axis, `{c}` the controller J3 note, `{p}` the physical J3 note.
    description: &'static str,
    value: fn(&DriveOutputs) -> &Vec6,
    feedthrough: Feedthrough,
    states: StateDependence,
}

/// Which continuous states (model exchange) an output of axis `i` depends on.
#[derive(Clone, Copy, PartialEq)]
enum StateDependence {
    /// The angles and speeds of every joint (through the dynamics).
    Motion,
    /// Its physical axis angle (J3: the J2 and J3 controller angles).
    PhysicalAngle,
    /// Its physical axis speed (J3: the J2 and J3 controller speeds).
    PhysicalSpeed,
    /// None (the input alone).
    Nothing,
}

impl StateDependence {
    /// The value references of the states output `i` (1-based) depends on.
    fn states(self, i: u32) -> Vec<u32> {
        let physical = |base: u32| if i == 3 { vec![base + 2, base + 3] } else { vec![base + i] };
        match self {
            StateDependence::Motion => motion_states(),
            StateDependence::PhysicalAngle => physical(VR_JOINT_ANGLE),
            StateDependence::PhysicalSpeed => physical(VR_JOINT_SPEED),
            StateDependence::Nothing => Vec::new(),
        }
    }
}

/// The value references of the twelve mechanical states: every joint angle and speed.
fn motion_states() -> Vec<u32> {
    (1..=N_JOINTS as u32).flat_map(|i| [VR_JOINT_ANGLE + i, VR_JOINT_SPEED + i]).collect()
}

/// The value references of the six joint angles, or of the six speeds (`base`).
fn axis_states(base: u32, from: u32) -> Vec<u32> {
    (from..=N_JOINTS as u32).map(|i| base + i).collect()
}

/// Which inputs an output depends on directly.
#[derive(Clone, Copy, PartialEq)]
enum Feedthrough {
    /// State only.
    None,
    /// Its own axis's driving torque (motor power and electrics: the speed is state).
    OwnTorque,
    /// Every input (through the accelerations).
    AllInputs,
}

const OUTPUT_BLOCKS: [OutputBlock; 9] = [
    OutputBlock {
        vr: VR_JOINT_ACCELERATION,
        name: "joint[{i}].acceleration",
        unit: u::ANGULAR_ACCELERATION,
        description: "acceleration of J{i}{c}",
        value: |o| &o.joint_acceleration,
        feedthrough: Feedthrough::AllInputs,
        states: StateDependence::Motion,
    },
    OutputBlock {
        vr: VR_JOINT_TORQUE,
        name: "joint[{i}].torque",
        unit: u::TORQUE,
        description: "loading torque of member {i}: torque the drive transmits to the arm through physical axis {i}{p}, i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque",
        value: |o| &o.member_torque,
        feedthrough: Feedthrough::AllInputs,
        states: StateDependence::Motion,
    },
    OutputBlock {
        vr: VR_MOTOR_TORQUE,
        name: "motor[{i}].torque",
        unit: u::TORQUE,
        description: "loading torque of motor shaft {i}: joint[{i}].torque / drive[{i}].ratio",
        value: |o| &o.motor_torque,
        feedthrough: Feedthrough::AllInputs,
        states: StateDependence::Motion,
    },
    OutputBlock {
        vr: VR_MOTOR_ANGLE,
        name: "motor[{i}].angle",
        unit: u::ANGLE,
        description: "angle of motor shaft {i}: drive[{i}].ratio times physical joint angle {i}{p}",
        value: |o| &o.motor_angle,
        feedthrough: Feedthrough::None,
        states: StateDependence::PhysicalAngle,
    },
    OutputBlock {
        vr: VR_MOTOR_SPEED,
        name: "motor[{i}].speed",
        unit: u::ANGULAR_VELOCITY,
        description: "speed of motor shaft {i}: drive[{i}].ratio times physical joint speed {i}{p}",
        value: |o| &o.motor_speed,
        feedthrough: Feedthrough::None,
        states: StateDependence::PhysicalSpeed,
    },
    OutputBlock {
        vr: VR_MOTOR_POWER,
        name: "motor[{i}].power",
        unit: u::POWER,
        description: "mechanical power of motor {i}: the driving torque delivered (drive[{i}].torque within drive[{i}].peakTorque) times motor[{i}].speed",
        value: |o| &o.motor_power,
        feedthrough: Feedthrough::OwnTorque,
        states: StateDependence::PhysicalSpeed,
    },
    OutputBlock {
        vr: VR_MOTOR_CURRENT,
        name: "motor[{i}].current",
        unit: u::CURRENT,
        description: "current of motor {i} (equivalent DC motor): the driving torque delivered (drive[{i}].torque within drive[{i}].peakTorque) / motor[{i}].torqueConstant",
        value: |o| &o.motor_current,
        feedthrough: Feedthrough::OwnTorque,
        states: StateDependence::Nothing,
    },
    OutputBlock {
        vr: VR_MOTOR_VOLTAGE,
        name: "motor[{i}].voltage",
        unit: u::VOLTAGE,
        description: "terminal voltage of motor {i} (equivalent DC motor, no inductance): motor[{i}].resistance * motor[{i}].current + motor[{i}].backEmfConstant * motor[{i}].speed",
        value: |o| &o.motor_voltage,
        feedthrough: Feedthrough::OwnTorque,
        states: StateDependence::PhysicalSpeed,
    },
    OutputBlock {
        vr: VR_MOTOR_ELECTRICAL_POWER,
        name: "motor[{i}].electricalPower",
        unit: u::POWER,
        description: "electrical power drawn by motor {i}: motor[{i}].voltage * motor[{i}].current (copper loss plus mechanical power when Ke = Kt)",
        value: |o| &o.motor_electrical_power,
        feedthrough: Feedthrough::OwnTorque,
        states: StateDependence::PhysicalSpeed,
    },
];

/// The units of the nine TCP outputs of [`PoseOutputs::tcp`], by three.
const TCP_UNITS: [Unit; 3] = [u::LENGTH, u::ANGLE, u::VELOCITY];

impl FmuModel for RobotFmu {
    const MODEL_IDENTIFIER: &'static str = "FanucAM100iB";
    const MODEL_NAME: &'static str = "Fanuc AM100iB";
    const DESCRIPTION: &'static str = "Fanuc AM100iB (ARC Mate 100iB) six-axis arc-welding robot: rigid-body dynamics \
with gear, rotor inertia and friction per axis; driving and friction torques on the motor shafts in; joint and motor \
kinematics, member and motor loading torques, motor currents, voltages and electrical power (equivalent DC \
motors), TCP pose and energies out.";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const GENERATION_TOOL: &'static str = concat!("fanuc_am100ib ", env!("CARGO_PKG_VERSION"), " (Rust)");
    const STATE_FORMAT_VERSION: u32 = 4;
    /// Event indicators: the six hard stops' branch margins, then the six drives' margins
    /// to their peak torques.
    // fmi2CompletedIntegratorStep catches up on a stop switch or a drive limit that the
    // master stepped over (`model_exchange`).
    const MODEL_EXCHANGE: Option<ModelExchangeInfo> =
        Some(ModelExchangeInfo { event_indicators: 2 * N_JOINTS, completed_integrator_step_not_needed: false });

    fn table() -> Table<Self> {
        let mut t = Table::new();
        t.independent("time", VR_TIME).unit(u::TIME).description("simulation time").computed(|m: &Self| m.time);

        // Parameters first: the FMU state holds them in this order. The robot's parameter
        // table is declared by `parameters`, which declares it in the controller FMU too.
        parameters::declare(&mut t, |m: &Self| &m.params, |m: &mut Self| &mut m.params);
        t.parameter("hardStops.eventIndicators", VR_EVENT_INDICATORS)
            .description("model exchange: each joint's hard-stop switches (entering a stop, end of the damping ramp, release) are an event indicator, and between events the stops are held on their branches, so that a variable-step solver steps exactly to each switch; false: no event, the stop torque is the piecewise function of the state and the solver's step-size control meets its kinks. No effect in co-simulation, whose integrator locates the switches itself")
            .start(true)
            .stored(place!(|m: Self| m.event_indicators));
        t.parameter("solver.step", VR_SOLVER_STEP)
            .unit(u::TIME)
            .description(
                "internal RK4 step; each communication step ends exactly on its end time with a shorter last substep",
            )
            .start(DEFAULT_SOLVER_STEP)
            .min(MIN_SOLVER_STEP)
            .max(MAX_SOLVER_STEP)
            .stored(place!(|m: Self| m.solver_step));
        // The start state: parameters, so that every master and SSP tool can set it.
        t.parameter("joint[{i}].initialAngle", VR_INITIAL_ANGLE)
            .axes(6)
            .unit(u::ANGLE)
            .description_per_axis(|i| {
                format!(
                    "angle of J{i}{} at the start time; within [joint[{i}].lowerLimit, joint[{i}].upperLimit] \
                     unless hardStops.enabled = false [default: the zero pose]",
                    j3_note(i)
                )
            })
            .start(0.0)
            .stored_axis(axis_place!(|m: Self, i| m.start_angle[i]));
        t.parameter("joint[{i}].initialSpeed", VR_INITIAL_SPEED)
            .axes(6)
            .unit(u::ANGULAR_VELOCITY)
            .description_per_axis(|i| format!("speed of J{i}{} at the start time [default: at rest]", j3_note(i)))
            .start(0.0)
            .stored_axis(axis_place!(|m: Self, i| m.start_speed[i]));

        // The joint state: from the start state (initial="calculated") on.
        t.output("joint[{i}].angle", VR_JOINT_ANGLE)
            .axes(6)
            .unit(u::ANGLE)
            .description_per_axis(|i| format!("angle of J{i}{}; joint[{i}].initialAngle at the start", j3_note(i)))
            .nominal(1.0)
            .initial_depends_on_per_axis(|i| vec![VR_INITIAL_ANGLE + i])
            .not_settable_hint("the start angle is the parameter joint[{i}].initialAngle")
            .depends_on_states_per_axis(|i| vec![VR_JOINT_ANGLE + i])
            .computed_axis(|m: &Self, i| physical_to_controller(&m.state.q)[i]);
        t.output("joint[{i}].speed", VR_JOINT_SPEED)
            .axes(6)
            .unit(u::ANGULAR_VELOCITY)
            .description_per_axis(|i| format!("speed of J{i}{}; joint[{i}].initialSpeed at the start", j3_note(i)))
            .nominal(1.0)
            .derivative_of(VR_JOINT_ANGLE)
            .initial_depends_on_per_axis(|i| vec![VR_INITIAL_SPEED + i])
            .not_settable_hint("the start speed is the parameter joint[{i}].initialSpeed")
            .depends_on_states_per_axis(|i| vec![VR_JOINT_SPEED + i])
            .computed_axis(|m: &Self, i| physical_to_controller(&m.state.v)[i]);

        // Inputs.
        t.input("drive[{i}].torque", VR_DRIVE_TORQUE)
            .axes(6)
            .unit(u::TORQUE)
            .description(
                "driving torque on motor shaft {i} as commanded; the drive delivers it within drive[{i}].peakTorque",
            )
            .start(0.0)
            .stored_axis(axis_place!(|m: Self, i| m.drive_command[i]));
        t.input("drive[{i}].friction", VR_DRIVE_FRICTION)
            .axes(6)
            .unit(u::TORQUE)
            .description("friction torque on motor shaft {i}, added algebraically to the driving torque (give it the sign that opposes the motion)")
            .start(0.0)
            .stored_axis(axis_place!(|m: Self, i| m.inputs.friction_torque[i]));

        // Computed outputs.
        let all_inputs: Vec<u32> =
            (1..=N_JOINTS as u32).flat_map(|i| [VR_DRIVE_TORQUE + i, VR_DRIVE_FRICTION + i]).collect();
        for block in OUTPUT_BLOCKS {
            let description = block.description;
            let b = t.output(block.name, block.vr).axes(6).unit(block.unit).description_per_axis(move |i| {
                description
                    .replace("{i}", &i.to_string())
                    .replace("{c}", &j3_note(i))
                    .replace("{p}", &physical_j3_note(i))
            });
            let b = match block.feedthrough {
                Feedthrough::None => b,
                Feedthrough::OwnTorque => b.depends_on_per_axis(|i| vec![VR_DRIVE_TORQUE + i]),
                Feedthrough::AllInputs => b.depends_on(all_inputs.clone()),
            };
            let states = block.states;
            let b = b.depends_on_states_per_axis(move |i| states.states(i));
            let b = if block.vr == VR_JOINT_ACCELERATION { b.derivative_of(VR_JOINT_SPEED) } else { b };
            let value = block.value;
            b.computed_axis(move |m: &Self, i| value(m.drives())[i]);
        }
        for (k, (name, description)) in TCP_NAMES.iter().enumerate() {
            // The pose depends on the angles, the velocity on the speeds too.
            let states = if k < 6 { axis_states(VR_JOINT_ANGLE, 1) } else { motion_states() };
            t.output(name, VR_TCP + k as u32)
                .unit(TCP_UNITS[k / 3])
                .description(*description)
                .depends_on_states(states)
                .computed(move |m: &Self| m.pose().tcp[k]);
        }
        for (k, energy) in ENERGIES.iter().enumerate() {
            let vr = VR_ENERGY + k as u32;
            let b = t.output(energy.name, vr).unit(u::ENERGY).description(energy.description);
            let b = match k {
                // Kinetic energy: the inertia does not change with J1, the first axis.
                3 => b.depends_on_states([axis_states(VR_JOINT_ANGLE, 2), axis_states(VR_JOINT_SPEED, 1)].concat()),
                4 => b.depends_on_states(axis_states(VR_JOINT_ANGLE, 1)),
                _ => b.nominal(ENERGY_NOMINAL).depends_on_states(vec![vr]),
            };
            b.computed(move |m: &Self| m.energy(k));
        }
        // Model exchange: the derivatives of the energy integrals.
        let torques: Vec<u32> = axis_states(VR_DRIVE_TORQUE, 1);
        let frictions: Vec<u32> = axis_states(VR_DRIVE_FRICTION, 1);
        for (n, (k, what)) in INTEGRALS.into_iter().enumerate() {
            let (inputs, states) = match k {
                0 | 5 => (torques.clone(), axis_states(VR_JOINT_SPEED, 1)),
                1 => (frictions.clone(), axis_states(VR_JOINT_SPEED, 1)),
                2 => (Vec::new(), motion_states()),
                _ => (torques.clone(), Vec::new()),
            };
            t.declare(
                &format!("der({})", ENERGIES[k].name),
                VR_ENERGY_RATE + k as u32,
                Causality::Local,
                Variability::Continuous,
            )
            .unit(u::POWER)
            .description(format!("derivative of {}: {what}", ENERGIES[k].name))
            .derivative_of(VR_ENERGY + k as u32)
            .depends_on(inputs)
            .depends_on_states(states)
            .computed(move |m: &Self| m.energy_rates()[n]);
        }
        t.output("drive[{i}].saturated", VR_DRIVE_SATURATED)
            .axes(6)
            .variability(Variability::Discrete)
            .description(
                "true while drive[{i}].torque is beyond drive[{i}].peakTorque and drive {i} delivers its peak torque \
                 instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at \
                 events only, located by the drive's event indicator (indicators 7-12: the margin of \
                 drive[{i}].torque to the side of drive[{i}].peakTorque it was on at the last event)",
            )
            .depends_on_per_axis(|i| vec![VR_DRIVE_TORQUE + i])
            .computed_axis(|m: &Self, i| m.drive_side[i] != 0);

        // The integrated state, in FMU-state order after the variables.
        t.internal_axes("theta", axis_place!(|m: Self, i| m.state.q[i]));
        t.internal_axes("thetaDot", axis_place!(|m: Self, i| m.state.v[i]));
        t.internal("driveWork", place!(|m: Self| m.state.drive_work));
        t.internal("frictionLoss", place!(|m: Self| m.state.friction_loss));
        t.internal("stopWork", place!(|m: Self| m.state.stop_work));
        t.internal("electricalEnergy", place!(|m: Self| m.state.electrical_energy));
        t.internal("copperLoss", place!(|m: Self| m.state.copper_loss));
        t.internal("time", place!(|m: Self| m.time));
        t.internal_flag("initialized", place!(|m: Self| m.initialized));
        t.internal_flag("continuousTime", place!(|m: Self| m.continuous_time));
        // Model exchange: the branches the stops are held on between events, the drives' sides.
        for i in 0..N_JOINTS {
            t.internal_integer(
                &format!("stops.held[{}]", i + 1),
                Place::new(move |m: &Self| m.held[i], move |m: &mut Self| &mut m.held[i]),
            );
        }
        for i in 0..N_JOINTS {
            t.internal_integer(
                &format!("drives.side[{}]", i + 1),
                Place::new(move |m: &Self| m.drive_side[i], move |m: &mut Self| &mut m.drive_side[i]),
            );
        }
        t
    }

    fn default_experiment() -> (f64, f64, f64) {
        (0.0, 2.0, 0.01)
    }

    fn new() -> Self {
        let params = RobotParams::default();
        let mut m = RobotFmu {
            system: RobotSystem::new(params.clone()),
            params,
            solver_step: DEFAULT_SOLVER_STEP,
            start_angle: Vec6::zeros(),
            start_speed: Vec6::zeros(),
            drive_command: Vec6::zeros(),
            inputs: MotorInputs::ZERO,
            drive_side: [0; N_JOINTS],
            saturation: SaturationEpisodes::default(),
            saturation_begun: [false; N_JOINTS],
            state: State::at_rest(Vec6::zeros(), Vec6::zeros()),
            time: 0.0,
            initialized: false,
            outputs: Outputs::default(),
            event_indicators: true,
            continuous_time: false,
            held: [model_exchange::NOT_HELD; N_JOINTS],
        };
        m.changed();
        m
    }

    fn values_changed(&mut self) {
        self.apply_drive_limits();
        self.changed();
    }

    fn report(&mut self, log: &mut dyn FnMut(&dyn fmt::Display)) {
        for axis in 0..N_JOINTS {
            if std::mem::take(&mut self.saturation_begun[axis]) {
                let peak = self.params.drive_limits.peak[axis];
                log(&SaturationBegins { axis, command: self.drive_command[axis], peak });
            }
        }
    }

    fn set_start_time(&mut self, start_time: f64) {
        self.time = start_time;
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.params.validate().map_err(|e| ModelError(e.to_string()))?;
        check_start_within_limits(&self.params, &self.start_angle).map_err(ModelError)?;
        // Model exchange holds the stops on their branches from its first event on.
        self.held = [model_exchange::NOT_HELD; N_JOINTS];
        self.initialized = false;
        self.changed();
        if self.drives().joint_acceleration.iter().any(|a| !a.is_finite()) {
            return Err(ModelError(parameters::SINGULAR_INERTIA_MATRIX.into()));
        }
        check_step(&self.system, &self.start_angle, self.solver_step).map_err(|e| ModelError(e.to_string()))?;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome {
        let before = self.state;
        let t_end = time + step;
        match advance(&self.system, &mut self.state, time, t_end, self.solver_step, &self.inputs) {
            Ok(()) => {
                self.time = t_end;
                self.changed();
                StepOutcome::Completed
            }
            Err(d) => {
                self.state = before;
                StepOutcome::Discarded { last_successful_time: time, reason: d.reason }
            }
        }
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn restored(&mut self) -> Result<(), ModelError> {
        if self.initialized {
            self.params.validate().map_err(|e| ModelError(e.to_string()))?;
        }
        self.system = RobotSystem::new(self.params.clone());
        self.check_held()?;
        if let Some(i) = self.drive_side.iter().position(|s| !(-1..=1).contains(s)) {
            return Err(ModelError(format!(
                "drives.side[{}] = {} is not a side (-1, 0, 1)",
                i + 1,
                self.drive_side[i]
            )));
        }
        // The restored episodes were reported when they began.
        self.saturation.update(&self.drive_side.map(|s| s != 0));
        self.apply_drive_limits();
        self.saturation_begun = [false; N_JOINTS];
        self.changed();
        Ok(())
    }
}

mod model_exchange;
