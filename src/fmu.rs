//! The robot as an FMU model: the variable table of the Fanuc AM100iB FMU and the
//! [`FmuModel`] implementation that joins it to the physics.
//!
//! Value references are grouped by kind, `base + i` for axis `i = 1..6`:
//!
//! | vr | variables |
//! |---|---|
//! | 0 | `time` |
//! | 101.., 111.. | inputs `drive[i].torque`, `drive[i].friction` |
//! | 201.., 211.., 221.., 231.. | `joint[i].angle`, `.speed`, `.acceleration`, `.torque` |
//! | 301.., 311.., 321.., 331.. | `motor[i].torque`, `.angle`, `.speed`, `.power` |
//! | 341.., 351.., 361.. | `motor[i].current`, `.voltage`, `.electricalPower` |
//! | 400..408 | `tcp.x/y/z`, `tcp.w/p/r`, `tcp.vx/vy/vz` |
//! | 500..506 | energies |
//! | 1000 + k | row k of [`parameter_table`] |
//! | 2000, 2001 | `solver.step`, `hardStops.enabled` |

use std::sync::Arc;

use crate::fmi2::{FmuModel, ModelError, StepOutcome};
use crate::robot::drive::MotorInputs;
use crate::robot::energy::{kinetic_energy, potential_energy_of};
use crate::robot::joints::{controller_to_physical, physical_to_controller};
use crate::robot::kinematics::{link_poses, tcp_pose_of, tcp_velocity_of, wpr_from_rotation};
use crate::robot::motor::electrics;
use crate::robot::params::{parameter_table, ParamSpec, RobotParams};
use crate::robot::system::RobotSystem;
use crate::robot::{Vec6, N_JOINTS};
use crate::sim::stability::check_step;
use crate::sim::{advance, State};
use crate::units::{self as u, unit_of};
use crate::variables::{axis_of, real, Causality, Initial, Start, Unit, VarType, Variability, Variable};

/// Default internal integration step (s); see the accuracy tests in `tests/dynamics_laws.rs`.
pub const DEFAULT_SOLVER_STEP: f64 = 1.0e-3;
/// Bounds of `solver.step` (s): below 1e-7 s a communication step of 1 s would take
/// 10^7 substeps; 0.1 s is a hard cap. Within them, `exit_initialization` refuses a step
/// too large for the stiffest mode of the parameter set (`sim::stability`): with the
/// default hard stops that is about 26 ms (J6, the smallest inertia).
pub const MIN_SOLVER_STEP: f64 = 1.0e-7;
pub const MAX_SOLVER_STEP: f64 = 0.1;

const VR_TIME: u32 = 0;
const VR_DRIVE_TORQUE: u32 = 100;
const VR_DRIVE_FRICTION: u32 = 110;
const VR_JOINT_ANGLE: u32 = 200;
const VR_JOINT_SPEED: u32 = 210;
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
const VR_PARAMETER: u32 = 1000;
const VR_SOLVER_STEP: u32 = 2000;
const VR_HARD_STOPS: u32 = 2001;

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
const ENERGY_NAMES: [(&str, &str); N_ENERGIES] = [
    ("drives.energy", "work done by the six driving torques on the motor shafts since the start"),
    ("friction.energy", "energy dissipated by friction since the start: internal friction model minus the work of the drive[i].friction inputs"),
    ("stops.work", "work done on the arm by the hard stops since the start (their spring energy included): drives.energy - friction.energy + stops.work = change of kinetic + potential energy"),
    ("robot.kineticEnergy", "kinetic energy of links, payload and motor rotors"),
    ("robot.potentialEnergy", "gravitational potential energy of links and payload, zero at the WORLD origin"),
    ("drives.electricalEnergy", "electrical energy drawn by the six motors since the start (u i integrated): drives.energy + drives.copperLoss when backEmfConstant = torqueConstant"),
    ("drives.copperLoss", "energy lost in the six motors' windings since the start (R i^2 integrated)"),
];
const N_ENERGIES: usize = 7;

/// Every output, computed together once per change so that `fmi2GetReal` only reads.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Outputs {
    joint_angle: Vec6,
    joint_speed: Vec6,
    joint_acceleration: Vec6,
    member_torque: Vec6,
    motor_torque: Vec6,
    motor_angle: Vec6,
    motor_speed: Vec6,
    motor_power: Vec6,
    motor_current: Vec6,
    motor_voltage: Vec6,
    motor_electrical_power: Vec6,
    tcp: [f64; 9],
    energy: [f64; N_ENERGIES],
}

impl Outputs {
    const NAN: Outputs = {
        let n = Vec6::new(f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN);
        Outputs {
            joint_angle: n,
            joint_speed: n,
            joint_acceleration: n,
            member_torque: n,
            motor_torque: n,
            motor_angle: n,
            motor_speed: n,
            motor_power: n,
            motor_current: n,
            motor_voltage: n,
            motor_electrical_power: n,
            tcp: [f64::NAN; 9],
            energy: [f64::NAN; N_ENERGIES],
        }
    };

    fn compute(system: &RobotSystem, state: &State, inputs: &MotorInputs) -> Outputs {
        let p = &system.params;
        let Some(e) = system.evaluate(&state.theta, &state.theta_dot, inputs) else {
            // Singular inertia: no accelerations; the kinematic outputs still hold.
            let mut o = Outputs::NAN;
            o.joint_angle = physical_to_controller(&state.theta);
            o.joint_speed = physical_to_controller(&state.theta_dot);
            return o;
        };
        let ratio = Vec6::from_fn(|i, _| p.drives[i].ratio);
        let links = link_poses(p, &state.theta);
        let pose = tcp_pose_of(p, &links);
        let wpr = wpr_from_rotation(&pose.rotation);
        let (v, _) = tcp_velocity_of(p, &links, &state.theta_dot);
        let potential = potential_energy_of(&system.model, &links);
        let el: [_; N_JOINTS] =
            std::array::from_fn(|i| electrics(&p.motors[i], inputs.drive_torque[i], e.drive.motor_speed[i]));
        Outputs {
            joint_angle: physical_to_controller(&state.theta),
            joint_speed: physical_to_controller(&state.theta_dot),
            joint_acceleration: physical_to_controller(&e.theta_ddot),
            member_torque: e.member_torque,
            motor_torque: e.member_torque.component_div(&ratio),
            motor_angle: state.theta.component_mul(&ratio),
            motor_speed: e.drive.motor_speed,
            motor_power: inputs.drive_torque.component_mul(&e.drive.motor_speed),
            motor_current: Vec6::from_fn(|i, _| el[i].current),
            motor_voltage: Vec6::from_fn(|i, _| el[i].voltage),
            motor_electrical_power: Vec6::from_fn(|i, _| el[i].power),
            tcp: [pose.position.x, pose.position.y, pose.position.z, wpr.x, wpr.y, wpr.z, v.x, v.y, v.z],
            energy: [
                state.drive_work,
                state.friction_loss,
                state.stop_work,
                kinetic_energy(&system.model, &state.theta, &state.theta_dot),
                potential,
                state.electrical_energy,
                state.copper_loss,
            ],
        }
    }
}

/// The Fanuc AM100iB FMU model.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotFmu {
    /// The parameter table, shared between copies (it never changes): value
    /// reference `1000 + k` is row `k`.
    table: Arc<[ParamSpec]>,
    /// Parameters as set; copied into `system` at the end of initialization.
    params: RobotParams,
    system: RobotSystem,
    solver_step: f64,
    /// Start values of the controller angles and speeds (before initialization ends).
    start_angle: Vec6,
    start_speed: Vec6,
    inputs: MotorInputs,
    state: State,
    time: f64,
    initialized: bool,
    outputs: Outputs,
}

/// Which model quantity a value reference is.
enum Var<'a> {
    Time,
    DriveTorque(usize),
    DriveFriction(usize),
    Output(u32),
    Parameter(&'a ParamSpec),
    SolverStep,
}

impl RobotFmu {
    fn refresh_outputs(&mut self) {
        if !self.initialized {
            // Before initialization ends the outputs show the start values with the
            // parameters as currently set (when they are valid).
            self.system = RobotSystem::new(self.params.clone());
            self.state =
                State::at_rest(controller_to_physical(&self.start_angle), controller_to_physical(&self.start_speed));
        }
        self.outputs = Outputs::compute(&self.system, &self.state, &self.inputs);
    }

    fn classify<'a>(vr: u32, table: &'a [ParamSpec]) -> Option<Var<'a>> {
        if vr == VR_TIME {
            return Some(Var::Time);
        }
        if let Some(i) = axis_of(vr, VR_DRIVE_TORQUE) {
            return Some(Var::DriveTorque(i));
        }
        if let Some(i) = axis_of(vr, VR_DRIVE_FRICTION) {
            return Some(Var::DriveFriction(i));
        }
        if vr == VR_SOLVER_STEP {
            return Some(Var::SolverStep);
        }
        if vr >= VR_PARAMETER {
            return table.get((vr - VR_PARAMETER) as usize).map(Var::Parameter);
        }
        Some(Var::Output(vr))
    }

    fn output(&self, vr: u32) -> Option<f64> {
        if !self.initialized {
            // Start values read back exactly as set (the J3 conversion would round).
            if let Some(i) = axis_of(vr, VR_JOINT_ANGLE) {
                return Some(self.start_angle[i]);
            }
            if let Some(i) = axis_of(vr, VR_JOINT_SPEED) {
                return Some(self.start_speed[i]);
            }
        }
        let o = &self.outputs;
        let blocks: [(u32, &Vec6); 11] = [
            (VR_JOINT_ANGLE, &o.joint_angle),
            (VR_JOINT_SPEED, &o.joint_speed),
            (VR_JOINT_ACCELERATION, &o.joint_acceleration),
            (VR_JOINT_TORQUE, &o.member_torque),
            (VR_MOTOR_TORQUE, &o.motor_torque),
            (VR_MOTOR_ANGLE, &o.motor_angle),
            (VR_MOTOR_SPEED, &o.motor_speed),
            (VR_MOTOR_POWER, &o.motor_power),
            (VR_MOTOR_CURRENT, &o.motor_current),
            (VR_MOTOR_VOLTAGE, &o.motor_voltage),
            (VR_MOTOR_ELECTRICAL_POWER, &o.motor_electrical_power),
        ];
        for (base, values) in blocks {
            if let Some(i) = axis_of(vr, base) {
                return Some(values[i]);
            }
        }
        if (VR_TCP..VR_TCP + 9).contains(&vr) {
            return Some(o.tcp[(vr - VR_TCP) as usize]);
        }
        if (VR_ENERGY..VR_ENERGY + N_ENERGIES as u32).contains(&vr) {
            return Some(o.energy[(vr - VR_ENERGY) as usize]);
        }
        None
    }

    fn unknown(vr: u32) -> ModelError {
        ModelError(format!("unknown value reference {vr}"))
    }
}

impl FmuModel for RobotFmu {
    const MODEL_IDENTIFIER: &'static str = "FanucAM100iB";
    const MODEL_NAME: &'static str = "Fanuc AM100iB";
    const DESCRIPTION: &'static str = "Fanuc AM100iB (ARC Mate 100iB) six-axis arc-welding robot: rigid-body dynamics \
with gear, rotor inertia and friction per axis; driving and friction torques on the motor shafts in; joint and motor \
kinematics, member and motor loading torques, motor currents, voltages and electrical power (equivalent DC \
motors), TCP pose and energies out.";
    const STATE_FORMAT_VERSION: u32 = 2;

    fn variables() -> Vec<Variable> {
        use Causality::*;
        use Variability::*;
        let defaults = RobotParams::default();
        let mut v = vec![real(
            "time".into(),
            VR_TIME,
            Independent,
            Continuous,
            None,
            Some(u::TIME),
            "simulation time".into(),
            None,
        )];
        let inputs: Vec<u32> =
            (1..=N_JOINTS as u32).flat_map(|i| [VR_DRIVE_TORQUE + i, VR_DRIVE_FRICTION + i]).collect();
        for i in 1..=N_JOINTS as u32 {
            v.push(real(
                format!("drive[{i}].torque"),
                VR_DRIVE_TORQUE + i,
                Input,
                Continuous,
                None,
                Some(u::TORQUE),
                format!("driving torque on motor shaft {i}"),
                Some(0.0),
            ));
        }
        for i in 1..=N_JOINTS as u32 {
            v.push(real(format!("drive[{i}].friction"), VR_DRIVE_FRICTION + i, Input, Continuous, None, Some(u::TORQUE), format!("friction torque on motor shaft {i}, added algebraically to the driving torque (give it the sign that opposes the motion)"), Some(0.0)));
        }
        let j3 = |i: u32| {
            if i == 3 {
                " (controller convention: forearm relative to the horizontal; physical J3 axis = J2 + J3)"
            } else {
                ""
            }
        };
        type Block = (u32, &'static str, Unit, &'static str, bool);
        let blocks: [Block; 11] = [
            (VR_JOINT_ANGLE, "joint[{i}].angle", u::ANGLE, "angle of J{i}{c}; its start value is the initial angle", false),
            (VR_JOINT_SPEED, "joint[{i}].speed", u::ANGULAR_VELOCITY, "speed of J{i}{c}; its start value is the initial speed", false),
            (VR_JOINT_ACCELERATION, "joint[{i}].acceleration", u::ANGULAR_ACCELERATION, "acceleration of J{i}{c}", true),
            (VR_JOINT_TORQUE, "joint[{i}].torque", u::TORQUE, "loading torque of member {i}: torque the drive transmits to the arm through physical axis {i} (J3: forearm relative to upper arm), i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque", true),
            (VR_MOTOR_TORQUE, "motor[{i}].torque", u::TORQUE, "loading torque of motor shaft {i}: joint[{i}].torque / drive[{i}].ratio", true),
            (VR_MOTOR_ANGLE, "motor[{i}].angle", u::ANGLE, "angle of motor shaft {i}: drive[{i}].ratio times physical joint angle {i}", false),
            (VR_MOTOR_SPEED, "motor[{i}].speed", u::ANGULAR_VELOCITY, "speed of motor shaft {i}: drive[{i}].ratio times physical joint speed {i} (motor 3: J2 + J3 speed)", false),
            (VR_MOTOR_POWER, "motor[{i}].power", u::POWER, "mechanical power of motor {i}: drive[{i}].torque times motor[{i}].speed", true),
            (VR_MOTOR_CURRENT, "motor[{i}].current", u::CURRENT, "current of motor {i} (equivalent DC motor): drive[{i}].torque / motor[{i}].torqueConstant", true),
            (VR_MOTOR_VOLTAGE, "motor[{i}].voltage", u::VOLTAGE, "terminal voltage of motor {i} (equivalent DC motor, no inductance): motor[{i}].resistance * motor[{i}].current + motor[{i}].backEmfConstant * motor[{i}].speed", true),
            (VR_MOTOR_ELECTRICAL_POWER, "motor[{i}].electricalPower", u::POWER, "electrical power drawn by motor {i}: motor[{i}].voltage * motor[{i}].current (copper loss plus mechanical power when Ke = Kt)", true),
        ];
        for (base, name, unit, desc, feedthrough) in blocks {
            for i in 1..=N_JOINTS as u32 {
                let exact_start = base == VR_JOINT_ANGLE || base == VR_JOINT_SPEED;
                let mut var = real(
                    name.replace("{i}", &i.to_string()),
                    base + i,
                    Output,
                    Continuous,
                    Some(if exact_start { Initial::Exact } else { Initial::Calculated }),
                    Some(unit),
                    desc.replace("{i}", &i.to_string()).replace("{c}", j3(i)),
                    exact_start.then_some(0.0),
                );
                if feedthrough {
                    // Motor power and electrics depend on their own driving torque only (the speed is state).
                    let own_torque = matches!(
                        base,
                        VR_MOTOR_POWER | VR_MOTOR_CURRENT | VR_MOTOR_VOLTAGE | VR_MOTOR_ELECTRICAL_POWER
                    );
                    var.input_dependencies = if own_torque { vec![VR_DRIVE_TORQUE + i] } else { inputs.clone() };
                }
                v.push(var);
            }
        }
        for (k, (name, desc)) in TCP_NAMES.iter().enumerate() {
            let unit = [u::LENGTH, u::ANGLE, u::VELOCITY][k / 3];
            v.push(real(
                name.to_string(),
                VR_TCP + k as u32,
                Output,
                Continuous,
                Some(Initial::Calculated),
                Some(unit),
                desc.to_string(),
                None,
            ));
        }
        for (k, (name, desc)) in ENERGY_NAMES.iter().enumerate() {
            v.push(real(
                name.to_string(),
                VR_ENERGY + k as u32,
                Output,
                Continuous,
                Some(Initial::Calculated),
                Some(u::ENERGY),
                desc.to_string(),
                None,
            ));
        }
        for (k, spec) in parameter_table().iter().enumerate() {
            let mut var = real(
                spec.name.clone(),
                VR_PARAMETER + k as u32,
                Parameter,
                Fixed,
                None,
                unit_of(spec.quantity),
                format!("{} [default: {}]", spec.description, spec.source),
                Some(defaults.get(spec.id)),
            );
            var.min = spec.min;
            v.push(var);
        }
        let mut step = real(
            "solver.step".into(),
            VR_SOLVER_STEP,
            Parameter,
            Fixed,
            None,
            Some(u::TIME),
            "internal RK4 step; each communication step ends exactly on its end time with a shorter last substep"
                .into(),
            Some(DEFAULT_SOLVER_STEP),
        );
        step.min = Some(MIN_SOLVER_STEP);
        step.max = Some(MAX_SOLVER_STEP);
        v.push(step);
        v.push(Variable {
            name: "hardStops.enabled".into(),
            value_reference: VR_HARD_STOPS,
            var_type: VarType::Boolean,
            causality: Parameter,
            variability: Fixed,
            initial: None,
            unit: None,
            description: "hard stops (stiff spring-dampers) past the joint limits on or off".into(),
            start: Some(Start::Boolean(true)),
            input_dependencies: Vec::new(),
            min: None,
            max: None,
        });
        v
    }

    fn default_experiment() -> (f64, f64, f64) {
        (0.0, 2.0, 0.01)
    }

    fn new() -> Self {
        let params = RobotParams::default();
        let mut m = RobotFmu {
            table: parameter_table().into(),
            system: RobotSystem::new(params.clone()),
            params,
            solver_step: DEFAULT_SOLVER_STEP,
            start_angle: Vec6::zeros(),
            start_speed: Vec6::zeros(),
            inputs: MotorInputs::ZERO,
            state: State::at_rest(Vec6::zeros(), Vec6::zeros()),
            time: 0.0,
            initialized: false,
            outputs: Outputs::NAN,
        };
        m.refresh_outputs();
        m
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match vr {
            VR_TIME => Ok(self.time),
            VR_SOLVER_STEP => Ok(self.solver_step),
            _ if (VR_PARAMETER..VR_SOLVER_STEP).contains(&vr) => {
                let spec = self.table.get((vr - VR_PARAMETER) as usize).ok_or_else(|| Self::unknown(vr))?;
                Ok(self.params.get(spec.id))
            }
            _ => {
                if let Some(i) = axis_of(vr, VR_DRIVE_TORQUE) {
                    return Ok(self.inputs.drive_torque[i]);
                }
                if let Some(i) = axis_of(vr, VR_DRIVE_FRICTION) {
                    return Ok(self.inputs.friction_torque[i]);
                }
                self.output(vr).ok_or_else(|| Self::unknown(vr))
            }
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        let table = Arc::clone(&self.table);
        let var = Self::classify(vr, &table).ok_or_else(|| Self::unknown(vr))?;
        if !value.is_finite() {
            return Err(ModelError(format!(
                "{} = {value} refused: not finite; the previous value is kept",
                Self::variable_name(vr)
            )));
        }
        match var {
            Var::Time => return Err(ModelError("time cannot be set".into())),
            Var::DriveTorque(i) => self.inputs.drive_torque[i] = value,
            Var::DriveFriction(i) => self.inputs.friction_torque[i] = value,
            Var::SolverStep => {
                if !(MIN_SOLVER_STEP..=MAX_SOLVER_STEP).contains(&value) {
                    return Err(ModelError(format!(
                        "solver.step = {value} s refused: must be in [{MIN_SOLVER_STEP}, {MAX_SOLVER_STEP}] s; the previous value is kept"
                    )));
                }
                self.solver_step = value;
            }
            Var::Parameter(spec) => {
                self.params.set(spec, value).map_err(|e| ModelError(format!("{e}; the previous value is kept")))?
            }
            Var::Output(vr) => {
                if let Some(i) = axis_of(vr, VR_JOINT_ANGLE) {
                    self.start_angle[i] = value;
                } else if let Some(i) = axis_of(vr, VR_JOINT_SPEED) {
                    self.start_speed[i] = value;
                } else {
                    return Err(ModelError(format!("{} is an output and cannot be set", Self::variable_name(vr))));
                }
            }
        }
        // After initialization only inputs can be set, and the FMI layer calls
        // `inputs_changed` once after the whole set; before, every start value counts.
        if !self.initialized {
            self.refresh_outputs();
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        Err(Self::unknown(vr))
    }

    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), ModelError> {
        Err(Self::unknown(vr))
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        match vr {
            VR_HARD_STOPS => Ok(self.params.hard_stops),
            _ => Err(Self::unknown(vr)),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        match vr {
            VR_HARD_STOPS => {
                self.params.hard_stops = value;
                self.refresh_outputs();
                Ok(())
            }
            _ => Err(Self::unknown(vr)),
        }
    }

    fn set_start_time(&mut self, start_time: f64) {
        self.time = start_time;
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.params.validate().map_err(ModelError)?;
        self.initialized = false;
        self.refresh_outputs();
        if self.outputs.joint_acceleration.iter().any(|a| !a.is_finite()) {
            return Err(ModelError(
                "the inertia matrix is not positive definite with these parameters: every joint needs link or rotor inertia".into(),
            ));
        }
        check_step(&self.system, &self.start_angle, self.solver_step).map_err(ModelError)?;
        self.initialized = true;
        Ok(())
    }

    fn inputs_changed(&mut self) {
        self.refresh_outputs();
    }

    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome {
        let before = self.state;
        let t_end = time + step;
        match advance(&self.system, &mut self.state, time, t_end, self.solver_step, &self.inputs) {
            Ok(()) => {
                self.time = t_end;
                self.refresh_outputs();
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

    fn serialize_state(&self, out: &mut Vec<u8>) {
        let mut put = |v: f64| out.extend_from_slice(&v.to_le_bytes());
        for spec in self.table.iter() {
            put(self.params.get(spec.id));
        }
        put(if self.params.hard_stops { 1.0 } else { 0.0 });
        put(self.solver_step);
        for v in [
            &self.start_angle,
            &self.start_speed,
            &self.inputs.drive_torque,
            &self.inputs.friction_torque,
            &self.state.theta,
            &self.state.theta_dot,
        ] {
            v.iter().for_each(|x| put(*x));
        }
        put(self.state.drive_work);
        put(self.state.friction_loss);
        put(self.state.stop_work);
        put(self.state.electrical_energy);
        put(self.state.copper_loss);
        put(self.time);
        put(if self.initialized { 1.0 } else { 0.0 });
    }

    fn deserialize_state(bytes: &[u8]) -> Result<Self, ModelError> {
        let table: Arc<[ParamSpec]> = parameter_table().into();
        let expected = 8 * (table.len() + 2 + 6 * N_JOINTS + 7);
        if bytes.len() != expected {
            return Err(ModelError(format!("robot state has {} bytes, expected {expected}", bytes.len())));
        }
        let mut values = bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8-byte chunk")));
        let mut next = || values.next().expect("length checked");
        let mut params = RobotParams::default();
        for spec in table.iter() {
            params.set(spec, next()).map_err(|e| ModelError(format!("robot state: {e}")))?;
        }
        params.hard_stops = next() != 0.0;
        let solver_step = next();
        if !(MIN_SOLVER_STEP..=MAX_SOLVER_STEP).contains(&solver_step) {
            return Err(ModelError(format!(
                "robot state: solver.step = {solver_step} s is outside [{MIN_SOLVER_STEP}, {MAX_SOLVER_STEP}] s"
            )));
        }
        let mut six = || Vec6::from_fn(|_, _| next());
        let (start_angle, start_speed, drive_torque, friction_torque, theta, theta_dot) =
            (six(), six(), six(), six(), six(), six());
        let state = State {
            theta,
            theta_dot,
            drive_work: next(),
            friction_loss: next(),
            stop_work: next(),
            electrical_energy: next(),
            copper_loss: next(),
        };
        let time = next();
        let initialized = next() != 0.0;
        if !state.is_finite() || !time.is_finite() {
            return Err(ModelError("robot state: the joint state, an energy or the time is not finite".into()));
        }
        if initialized {
            params.validate().map_err(|e| ModelError(format!("robot state: {e}")))?;
        }
        let mut m = RobotFmu {
            table,
            system: RobotSystem::new(params.clone()),
            params,
            solver_step,
            start_angle,
            start_speed,
            inputs: MotorInputs { drive_torque, friction_torque },
            state,
            time,
            initialized,
            outputs: Outputs::NAN,
        };
        m.refresh_outputs();
        Ok(m)
    }
}
