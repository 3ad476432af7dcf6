//! Every computed output of the robot, declared once ([`OUTPUTS`]): its name, unit,
//! description, dependencies, how it is computed, and whether it is an integral of the
//! motion (a continuous state in model exchange, with its derivative `der(name)`). The
//! table ([`declare`]), model exchange's state vector and the FMU state's integrated fields
//! are all made from this list, so that adding an output is one entry here plus its
//! computation (a field of [`DriveOutputs`] or [`PoseOutputs`], or of `sim::State` and its
//! `Rate` for an integral).
//!
//! The joint angles and speeds (the mechanical state) and `drive[i].saturated` are
//! declared in `table.rs`: the first are continuous states with start parameters, the
//! second a discrete Boolean.

use super::evaluation::{DriveOutputs, PoseOutputs};
use super::model::RobotFmu;
use super::value_references::*;
use crate::shared_variables::{element, elements, j3_note_with_physical, physical_j3_note};
use crate::units as u;
use am100ib::robot::{Vec6, N_JOINTS};
use am100ib::sim::{Rate, State};
use fmi2_export::table::{Builder, Place, Table};
use fmi2_export::variables::{Causality, Unit, Variability};

/// One computed output, or a block of six (`{i}` in its name).
pub struct Output {
    pub vr: u32,
    pub name: &'static str,
    pub unit: Unit,
    /// In a block `{i}` is the axis, `{c}` the controller J3 note, `{p}` the physical J3 note.
    pub description: &'static str,
    /// The inputs it depends on directly (feed-through).
    pub inputs: Inputs,
    /// The continuous states it depends on directly (model exchange).
    pub states: States,
    /// Model exchange: the continuous state (value reference; a block: of its first axis
    /// minus one, as `vr`) that it is the derivative of.
    pub derivative_of: Option<u32>,
    pub value: Value,
}

/// How an output is computed. Every value is NaN when the dynamics cannot be evaluated
/// (a singular inertia matrix).
pub enum Value {
    /// A block of six: axis `i` of a field of [`DriveOutputs`].
    Drive(fn(&DriveOutputs) -> &Vec6),
    /// A value of [`PoseOutputs`].
    Pose(fn(&PoseOutputs) -> f64),
    /// Computed from the model on its own.
    Model(fn(&RobotFmu) -> f64),
    /// An integral of the motion, a field of the integrated state.
    Integral(Integral),
}

/// An output that is an integral of the motion. Co-simulation integrates it with the
/// joint state; model exchange makes it a continuous state (after the joint angles and
/// speeds, in value-reference order) whose derivative is the local `der(name)` at
/// `vr + DERIVATIVE_OFFSET`. The FMU state keeps it under its output's name.
pub struct Integral {
    /// The field of [`State`] it is.
    pub state: StateField,
    /// Its derivative, a field of the state's [`Rate`].
    pub rate: fn(&Rate) -> f64,
    pub rate_unit: Unit,
    /// What the derivative is (the description of `der(name)`).
    pub rate_is: &'static str,
    pub rate_inputs: Inputs,
    pub rate_states: States,
    /// The state's nominal: its error scale for a variable-step solver.
    pub nominal: f64,
}

/// A field of [`State`], read and written (`state_field!(drive_work)`).
pub struct StateField {
    pub get: fn(&State) -> f64,
    pub get_mut: fn(&mut State) -> &mut f64,
}

macro_rules! state_field {
    ($field:ident) => {
        StateField { get: |s| s.$field, get_mut: |s| &mut s.$field }
    };
}

/// Which inputs an output depends on directly.
#[derive(Clone, Copy)]
pub enum Inputs {
    /// None: the state alone.
    None,
    /// Its own axis's driving torque (a block's only: a single output has no axis).
    OwnTorque,
    /// The six driving torques.
    Torques,
    /// The six friction inputs.
    Frictions,
    /// Every input (through the accelerations).
    All,
}

impl Inputs {
    /// The value references, for the element of index `i` (from 0) of a block; a single
    /// output passes 0, as the layer does, and has no axis of its own.
    fn of(self, i: usize) -> Vec<u32> {
        match self {
            Inputs::None => Vec::new(),
            Inputs::OwnTorque => vec![element(VR_DRIVE_TORQUE, i)],
            Inputs::Torques => elements(VR_DRIVE_TORQUE).collect(),
            Inputs::Frictions => elements(VR_DRIVE_FRICTION).collect(),
            Inputs::All => {
                elements(VR_DRIVE_TORQUE).zip(elements(VR_DRIVE_FRICTION)).flat_map(|(t, f)| [t, f]).collect()
            }
        }
    }
}

/// Which continuous states (model exchange) an output depends on directly.
#[derive(Clone, Copy)]
pub enum States {
    /// None (the inputs alone).
    None,
    /// Its own: an integral.
    Own,
    /// The angles and speeds of every joint (through the dynamics).
    Motion,
    /// The six joint angles (the pose).
    Angles,
    /// The six joint speeds.
    Speeds,
    /// The angles of J2 to J6 and every speed: the inertia does not change with J1, the
    /// first axis.
    InertiaAndSpeeds,
    /// Its physical axis angle (J3: the J2 and J3 controller angles; a block's only).
    PhysicalAngle,
    /// Its physical axis speed (J3: the J2 and J3 controller speeds; a block's only).
    PhysicalSpeed,
}

impl States {
    /// The value references of the states output `vr` (the element of index `i`, from 0,
    /// of a block; a single output passes 0) depends on.
    fn of(self, vr: u32, i: usize) -> Vec<u32> {
        // Physical J3 (index 2) is the controller's J2 + J3 (indices 1 and 2).
        let physical =
            |base: u32| if i == 2 { vec![element(base, 1), element(base, 2)] } else { vec![element(base, i)] };
        match self {
            States::None => Vec::new(),
            States::Own => vec![vr],
            States::Motion => {
                elements(VR_JOINT_ANGLE).zip(elements(VR_JOINT_SPEED)).flat_map(|(q, v)| [q, v]).collect()
            }
            States::Angles => elements(VR_JOINT_ANGLE).collect(),
            States::Speeds => elements(VR_JOINT_SPEED).collect(),
            // J2 to J6: every angle but the first's.
            States::InertiaAndSpeeds => elements(VR_JOINT_ANGLE).skip(1).chain(elements(VR_JOINT_SPEED)).collect(),
            States::PhysicalAngle => physical(VR_JOINT_ANGLE),
            States::PhysicalSpeed => physical(VR_JOINT_SPEED),
        }
    }
}

/// The nominal of the energy integrals (J): the order of the work of a second of motion.
const ENERGY_NOMINAL: f64 = 100.0;

/// Every computed output, in value-reference order.
pub static OUTPUTS: [Output; 25] = [
    Output {
        vr: VR_JOINT_ACCELERATION,
        name: "joint[{i}].acceleration",
        unit: u::ANGULAR_ACCELERATION,
        description: "acceleration of J{i}{c}",
        inputs: Inputs::All,
        states: States::Motion,
        derivative_of: Some(VR_JOINT_SPEED),
        value: Value::Drive(|o| &o.joint_acceleration),
    },
    Output {
        vr: VR_JOINT_TORQUE,
        name: "joint[{i}].torque",
        unit: u::TORQUE,
        description: "loading torque of member {i}: torque the drive transmits to the arm through physical axis {i}{p}, i.e. the arm's inverse dynamics for the actual motion minus any hard-stop torque",
        inputs: Inputs::All,
        states: States::Motion,
        derivative_of: None,
        value: Value::Drive(|o| &o.joint_torque),
    },
    Output {
        vr: VR_MOTOR_TORQUE,
        name: "motor[{i}].torque",
        unit: u::TORQUE,
        description: "loading torque of motor shaft {i}: joint[{i}].torque / drive[{i}].ratio",
        inputs: Inputs::All,
        states: States::Motion,
        derivative_of: None,
        value: Value::Drive(|o| &o.motor_torque),
    },
    Output {
        vr: VR_MOTOR_ANGLE,
        name: "motor[{i}].angle",
        unit: u::ANGLE,
        description: "angle of motor shaft {i}: drive[{i}].ratio times physical joint angle {i}{p}",
        inputs: Inputs::None,
        states: States::PhysicalAngle,
        derivative_of: None,
        value: Value::Drive(|o| &o.motor_angle),
    },
    Output {
        vr: VR_MOTOR_SPEED,
        name: "motor[{i}].speed",
        unit: u::ANGULAR_VELOCITY,
        description: "speed of motor shaft {i}: drive[{i}].ratio times physical joint speed {i}{p}",
        inputs: Inputs::None,
        states: States::PhysicalSpeed,
        derivative_of: None,
        value: Value::Drive(|o| &o.motor_speed),
    },
    Output {
        vr: VR_MOTOR_POWER,
        name: "motor[{i}].power",
        unit: u::POWER,
        description: "mechanical power of motor {i}: the driving torque delivered (drive[{i}].torque within drive[{i}].peakTorque) times motor[{i}].speed",
        inputs: Inputs::OwnTorque,
        states: States::PhysicalSpeed,
        derivative_of: None,
        value: Value::Drive(|o| &o.motor_power),
    },
    Output {
        vr: VR_MOTOR_CURRENT,
        name: "motor[{i}].current",
        unit: u::CURRENT,
        description: "current of motor {i} (equivalent DC motor): the driving torque delivered (drive[{i}].torque within drive[{i}].peakTorque) / motor[{i}].torqueConstant",
        inputs: Inputs::OwnTorque,
        states: States::None,
        derivative_of: None,
        value: Value::Drive(|o| &o.motor_current),
    },
    Output {
        vr: VR_MOTOR_VOLTAGE,
        name: "motor[{i}].voltage",
        unit: u::VOLTAGE,
        description: "terminal voltage of motor {i} (equivalent DC motor, no inductance): motor[{i}].resistance * motor[{i}].current + motor[{i}].backEmfConstant * motor[{i}].speed",
        inputs: Inputs::OwnTorque,
        states: States::PhysicalSpeed,
        derivative_of: None,
        value: Value::Drive(|o| &o.motor_voltage),
    },
    Output {
        vr: VR_MOTOR_ELECTRICAL_POWER,
        name: "motor[{i}].electricalPower",
        unit: u::POWER,
        description: "electrical power drawn by motor {i}: motor[{i}].voltage * motor[{i}].current (copper loss plus mechanical power when Ke = Kt)",
        inputs: Inputs::OwnTorque,
        states: States::PhysicalSpeed,
        derivative_of: None,
        value: Value::Drive(|o| &o.motor_electrical_power),
    },
    Output {
        vr: VR_TCP,
        name: "tcp.x",
        unit: u::LENGTH,
        description: "x of the TCP in WORLD",
        inputs: Inputs::None,
        states: States::Angles,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_position.x),
    },
    Output {
        vr: VR_TCP + 1,
        name: "tcp.y",
        unit: u::LENGTH,
        description: "y of the TCP in WORLD",
        inputs: Inputs::None,
        states: States::Angles,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_position.y),
    },
    Output {
        vr: VR_TCP + 2,
        name: "tcp.z",
        unit: u::LENGTH,
        description: "z of the TCP in WORLD (0 at the J2 axis height, 0.450 m above the base plate)",
        inputs: Inputs::None,
        states: States::Angles,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_position.z),
    },
    Output {
        vr: VR_TCP + 3,
        name: "tcp.w",
        unit: u::ANGLE,
        description: "Fanuc W of the tool frame in WORLD (rotation about x; R = Rz(r) Ry(p) Rx(w))",
        inputs: Inputs::None,
        states: States::Angles,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_wpr.x),
    },
    Output {
        vr: VR_TCP + 4,
        name: "tcp.p",
        unit: u::ANGLE,
        description: "Fanuc P of the tool frame in WORLD (rotation about y), in [-90, 90] deg",
        inputs: Inputs::None,
        states: States::Angles,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_wpr.y),
    },
    Output {
        vr: VR_TCP + 5,
        name: "tcp.r",
        unit: u::ANGLE,
        description: "Fanuc R of the tool frame in WORLD (rotation about z); 0 at P = +-90 deg (gimbal lock)",
        inputs: Inputs::None,
        states: States::Angles,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_wpr.z),
    },
    Output {
        vr: VR_TCP + 6,
        name: "tcp.vx",
        unit: u::VELOCITY,
        description: "x of the TCP linear velocity in WORLD",
        inputs: Inputs::None,
        states: States::Motion,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_velocity.x),
    },
    Output {
        vr: VR_TCP + 7,
        name: "tcp.vy",
        unit: u::VELOCITY,
        description: "y of the TCP linear velocity in WORLD",
        inputs: Inputs::None,
        states: States::Motion,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_velocity.y),
    },
    Output {
        vr: VR_TCP + 8,
        name: "tcp.vz",
        unit: u::VELOCITY,
        description: "z of the TCP linear velocity in WORLD",
        inputs: Inputs::None,
        states: States::Motion,
        derivative_of: None,
        value: Value::Pose(|p| p.tcp_velocity.z),
    },
    Output {
        vr: VR_ENERGY,
        name: "drives.energy",
        unit: u::ENERGY,
        description: "work done by the six driving torques on the motor shafts since the start",
        inputs: Inputs::None,
        states: States::Own,
        derivative_of: None,
        value: Value::Integral(Integral {
            state: state_field!(drive_work),
            rate: |r| r.drive_power,
            rate_unit: u::POWER,
            rate_is: "power of the six driving torques on the motor shafts",
            rate_inputs: Inputs::Torques,
            rate_states: States::Speeds,
            nominal: ENERGY_NOMINAL,
        }),
    },
    Output {
        vr: VR_ENERGY + 1,
        name: "friction.energy",
        unit: u::ENERGY,
        description: "energy dissipated by friction since the start: internal friction model minus the work of the drive[i].friction inputs",
        inputs: Inputs::None,
        states: States::Own,
        derivative_of: None,
        value: Value::Integral(Integral {
            state: state_field!(friction_loss),
            rate: |r| r.friction_power,
            rate_unit: u::POWER,
            rate_is: "power dissipated by friction: internal friction model minus the power of the drive[i].friction inputs",
            rate_inputs: Inputs::Frictions,
            rate_states: States::Speeds,
            nominal: ENERGY_NOMINAL,
        }),
    },
    Output {
        vr: VR_ENERGY + 2,
        name: "stops.work",
        unit: u::ENERGY,
        description: "work done on the arm by the hard stops since the start (their spring energy included): drives.energy - friction.energy + stops.work = change of kinetic + potential energy",
        inputs: Inputs::None,
        states: States::Own,
        derivative_of: None,
        value: Value::Integral(Integral {
            state: state_field!(stop_work),
            rate: |r| r.stop_power,
            rate_unit: u::POWER,
            rate_is: "power of the hard stops on the arm",
            rate_inputs: Inputs::None,
            rate_states: States::Motion,
            nominal: ENERGY_NOMINAL,
        }),
    },
    Output {
        vr: VR_ENERGY + 3,
        name: "robot.kineticEnergy",
        unit: u::ENERGY,
        description: "kinetic energy of links, payload and motor rotors",
        inputs: Inputs::None,
        states: States::InertiaAndSpeeds,
        derivative_of: None,
        value: Value::Model(|m| m.kinetic_energy()),
    },
    Output {
        vr: VR_ENERGY + 4,
        name: "robot.potentialEnergy",
        unit: u::ENERGY,
        description: "gravitational potential energy of links and payload, zero at the WORLD origin",
        inputs: Inputs::None,
        states: States::Angles,
        derivative_of: None,
        value: Value::Pose(|p| p.potential_energy),
    },
    Output {
        vr: VR_ENERGY + 5,
        name: "drives.electricalEnergy",
        unit: u::ENERGY,
        description: "electrical energy drawn by the six motors since the start (u i integrated): drives.energy + drives.copperLoss when backEmfConstant = torqueConstant",
        inputs: Inputs::None,
        states: States::Own,
        derivative_of: None,
        value: Value::Integral(Integral {
            state: state_field!(electrical_energy),
            rate: |r| r.electrical_power,
            rate_unit: u::POWER,
            rate_is: "electrical power drawn by the six motors",
            rate_inputs: Inputs::Torques,
            rate_states: States::Speeds,
            nominal: ENERGY_NOMINAL,
        }),
    },
    Output {
        vr: VR_ENERGY + 6,
        name: "drives.copperLoss",
        unit: u::ENERGY,
        description: "energy lost in the six motors' windings since the start (R i^2 integrated)",
        inputs: Inputs::None,
        states: States::Own,
        derivative_of: None,
        value: Value::Integral(Integral {
            state: state_field!(copper_loss),
            rate: |r| r.copper_power,
            rate_unit: u::POWER,
            rate_is: "copper loss power of the six motors' windings",
            rate_inputs: Inputs::Torques,
            rate_states: States::None,
            nominal: ENERGY_NOMINAL,
        }),
    },
];

/// The integrals among [`OUTPUTS`], in value-reference order: model exchange's continuous
/// states after the joint angles and speeds.
pub fn integrals() -> impl Iterator<Item = &'static Integral> {
    OUTPUTS.iter().filter_map(|o| match &o.value {
        Value::Integral(integral) => Some(integral),
        _ => None,
    })
}

/// Declares every output of [`OUTPUTS`] in `t`, and the derivative of each integral.
pub fn declare(t: &mut Table<RobotFmu>) {
    for output in &OUTPUTS {
        output.declare(t);
    }
}

/// Declares the integrals' fields of the integrated state for the FMU state, under their
/// outputs' names, in value-reference order.
pub fn declare_integrated(t: &mut Table<RobotFmu>) {
    for output in &OUTPUTS {
        if let Value::Integral(integral) = &output.value {
            let field = &integral.state;
            let (get, get_mut) = (field.get, field.get_mut);
            t.internal(
                output.name,
                Place::new(move |m: &RobotFmu| get(&m.state), move |m: &mut RobotFmu| get_mut(&mut m.state)),
            );
        }
    }
}

impl Output {
    fn declare(&self, t: &mut Table<RobotFmu>) {
        let (vr, inputs, states) = (self.vr, self.inputs, self.states);
        match &self.value {
            Value::Drive(field) => {
                let (description, field) = (self.description, *field);
                self.builder(t)
                    .elements(N_JOINTS)
                    .description_per_element(move |i| {
                        let joint = i + 1;
                        description
                            .replace("{i}", &joint.to_string())
                            .replace("{c}", &j3_note_with_physical(joint))
                            .replace("{p}", &physical_j3_note(joint))
                    })
                    .depends_on_per_element(move |i| inputs.of(i))
                    .depends_on_states_per_element(move |i| states.of(vr, i))
                    .computed_per_element(move |m: &RobotFmu, i| field(m.drive_outputs())[i]);
            }
            Value::Pose(f) => {
                let f = *f;
                self.scalar(t).computed(move |m: &RobotFmu| f(m.pose_outputs()));
            }
            Value::Model(f) => {
                let f = *f;
                self.scalar(t).computed(move |m: &RobotFmu| if m.evaluation().is_some() { f(m) } else { f64::NAN });
            }
            Value::Integral(integral) => {
                let get = integral.state.get;
                self.scalar(t).nominal(integral.nominal).computed(move |m: &RobotFmu| {
                    if m.evaluation().is_some() {
                        get(&m.state)
                    } else {
                        f64::NAN
                    }
                });
                integral.declare_derivative(t, self.name, vr);
            }
        }
    }

    /// The declaration's start: what blocks and single outputs declare alike.
    fn builder<'t>(&self, t: &'t mut Table<RobotFmu>) -> Builder<'t, RobotFmu> {
        let b = t.output(self.name, self.vr).unit(self.unit);
        match self.derivative_of {
            Some(state) => b.derivative_of(state),
            None => b,
        }
    }

    /// A single output's declaration, up to its binding.
    fn scalar<'t>(&self, t: &'t mut Table<RobotFmu>) -> Builder<'t, RobotFmu> {
        self.builder(t)
            .description(self.description)
            .depends_on(self.inputs.of(0))
            .depends_on_states(self.states.of(self.vr, 0))
    }
}

impl Integral {
    /// `der(name)`, the derivative of the integral output `name` at `vr`.
    fn declare_derivative(&self, t: &mut Table<RobotFmu>, name: &str, vr: u32) {
        let rate = self.rate;
        t.declare(&format!("der({name})"), vr + DERIVATIVE_OFFSET, Causality::Local, Variability::Continuous)
            .unit(self.rate_unit)
            .description(format!("derivative of {name}: {}", self.rate_is))
            .derivative_of(vr)
            .depends_on(self.rate_inputs.of(0))
            .depends_on_states(self.rate_states.of(vr, 0))
            .computed(move |m: &RobotFmu| m.rates().map_or(f64::NAN, |r| rate(&r)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_are_in_value_reference_order() {
        // Model exchange packs the integrals in this order, which must be the table's.
        assert!(OUTPUTS.windows(2).all(|w| w[0].vr < w[1].vr));
    }
}
