//! The robot's parameters and the one parameter table.
//!
//! [`RobotParams`] holds every number the model uses; [`parameter_table`] lists each of
//! them once, with its name, physical quantity, description and the source of its
//! default (or the reasoning behind an estimate). The FMU's parameter variables, the
//! documentation and the URDF export are all generated from these two, so a value can
//! never disagree between them.
//!
//! Conventions: SI units; link frames are parallel to WORLD in the zero pose
//! (see [`super::joints`]); inertia tensors are about the centre of mass, in the link's
//! frame; joint limits are in controller angles (J3 relative to the horizontal).

use super::actuator::{PeakTorqueError, TorqueLimits, SRC_PEAK_TORQUE};
use super::{Mat3, Vec3, N_JOINTS};

/// Inertia tensor about the centre of mass, in the link frame (kg.m2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia {
    /// Moment about x (kg.m2).
    pub xx: f64,
    /// Moment about y (kg.m2).
    pub yy: f64,
    /// Moment about z (kg.m2).
    pub zz: f64,
    /// Product xy (kg.m2).
    pub xy: f64,
    /// Product xz (kg.m2).
    pub xz: f64,
    /// Product yz (kg.m2).
    pub yz: f64,
}

impl Inertia {
    /// Solid box of mass `m` and edge lengths `l` along the frame axes; used to
    /// estimate the default tensors from the links' rough envelopes.
    pub fn solid_box(m: f64, l: [f64; 3]) -> Self {
        let [x, y, z] = l.map(|v| v * v);
        Inertia { xx: m * (y + z) / 12.0, yy: m * (x + z) / 12.0, zz: m * (x + y) / 12.0, xy: 0.0, xz: 0.0, yz: 0.0 }
    }

    /// No inertia.
    pub const ZERO: Inertia = Inertia { xx: 0.0, yy: 0.0, zz: 0.0, xy: 0.0, xz: 0.0, yz: 0.0 };

    /// The symmetric 3x3 tensor.
    pub fn matrix(&self) -> Mat3 {
        Mat3::new(
            self.xx, self.xy, self.xz, //
            self.xy, self.yy, self.yz, //
            self.xz, self.yz, self.zz,
        )
    }

    /// The tensor of a symmetric 3x3 matrix (its upper triangle).
    pub fn from_matrix(m: &Mat3) -> Self {
        Inertia { xx: m[(0, 0)], yy: m[(1, 1)], zz: m[(2, 2)], xy: m[(0, 1)], xz: m[(0, 2)], yz: m[(1, 2)] }
    }
}

/// Component `k` in [`INERTIA_COMPONENTS`] order (xx, yy, zz, xy, xz, yz).
impl std::ops::Index<usize> for Inertia {
    type Output = f64;
    fn index(&self, k: usize) -> &f64 {
        match k {
            0 => &self.xx,
            1 => &self.yy,
            2 => &self.zz,
            3 => &self.xy,
            4 => &self.xz,
            5 => &self.yz,
            _ => panic!("inertia component {k} (0..6)"),
        }
    }
}

impl std::ops::IndexMut<usize> for Inertia {
    fn index_mut(&mut self, k: usize) -> &mut f64 {
        match k {
            0 => &mut self.xx,
            1 => &mut self.yy,
            2 => &mut self.zz,
            3 => &mut self.xy,
            4 => &mut self.xz,
            5 => &mut self.yz,
            _ => panic!("inertia component {k} (0..6)"),
        }
    }
}

/// Names of the six independent inertia components, in [`Inertia`] order.
pub const INERTIA_COMPONENTS: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];

/// Mass properties of a rigid body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// kg
    pub mass: f64,
    /// Centre of mass in the body's frame (m).
    pub com: Vec3,
    /// About the centre of mass, in the body's frame.
    pub inertia: Inertia,
}

/// The drive train of one joint: servo motor and gear, all on the motor side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveParams {
    /// Gear ratio N = motor speed / joint speed (the paper's "mechanical advantage").
    pub ratio: f64,
    /// Rotor inertia Jm on the motor shaft (kg.m2); the joint sees N^2 Jm.
    pub rotor_inertia: f64,
    /// Viscous friction on the motor shaft (N.m.s/rad).
    pub viscous: f64,
    /// Coulomb friction on the motor shaft (N.m).
    pub coulomb: f64,
    /// Motor speed (rad/s) of the Coulomb smoothing: friction = coulomb * tanh(speed / coulomb_speed).
    pub coulomb_speed: f64,
}

/// The electrical side of one servo motor, as an equivalent DC motor in SI units
/// (see [`super::electrics`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorParams {
    /// Torque constant Kt (N.m/A): electromagnetic torque per ampere.
    pub torque_constant: f64,
    /// Back-EMF constant Ke (V.s/rad); equal to Kt for an ideal machine.
    pub back_emf_constant: f64,
    /// Winding resistance R (ohm).
    pub resistance: f64,
}

/// Range and hard stop of one joint, in controller angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    /// rad
    pub lower: f64,
    /// rad
    pub upper: f64,
    /// Maximum joint speed (rad/s) of the controller; informative (URDF, controllers).
    pub max_speed: f64,
    /// Stiffness of the hard stop past a limit (N.m/rad).
    pub stop_stiffness: f64,
    /// Damping of the hard stop, acting only while past a limit (N.m.s/rad).
    pub stop_damping: f64,
}

/// The tool frame (TCP) relative to the flange frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToolFrame {
    /// Offset of the TCP in the flange frame (m).
    pub offset: Vec3,
    /// Orientation of the tool frame relative to the flange frame as Fanuc W, P, R (rad):
    /// R = Rz(r) Ry(p) Rx(w).
    pub wpr: Vec3,
}

/// Every parameter of the model. [`RobotParams::default`] holds the documented defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotParams {
    /// Origin of joint i's frame in the frame of link i-1 (link 0 = WORLD), in the zero pose (m).
    pub joint_origins: [Vec3; N_JOINTS],
    /// Mass properties of links 1 to 6, each in its own frame.
    pub links: [Inertial; N_JOINTS],
    /// Payload carried by link 6; centre of mass and inertia in the flange frame.
    pub payload: Inertial,
    /// Gear and friction of each drive (motor side).
    pub drives: [DriveParams; N_JOINTS],
    /// The electrical constants of each motor.
    pub motors: [MotorParams; N_JOINTS],
    /// Peak torque of each drive on its motor shaft: the driving torque is limited to it.
    pub drive_limits: TorqueLimits,
    /// Joint limits and maximum speeds (controller angles).
    pub limits: [JointLimits; N_JOINTS],
    /// Hard stops at the joint limits on or off.
    pub hard_stops: bool,
    /// Gravitational acceleration in WORLD (m/s2): (0, 0, -g) on the floor.
    pub gravity: Vec3,
    /// The tool frame (TCP) relative to the flange.
    pub tool: ToolFrame,
}

/// Standard gravity (m/s2).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Estimated envelopes (x, y, z edge lengths in m, link frame, centred on the link's default centre of
/// mass): the default inertias are solid boxes over them, and the URDF's shapes are these boxes.
pub const LINK_ENVELOPES: [[f64; 3]; N_JOINTS] = [
    [0.40, 0.35, 0.45], // J1 turret
    [0.14, 0.20, 0.75], // upper arm, along z
    [0.30, 0.22, 0.25], // J3 casing with the J4 motor
    [0.62, 0.12, 0.12], // forearm, along x
    [0.14, 0.10, 0.10], // wrist
    [0.02, 0.08, 0.08], // flange disc
];
const LINK_MASSES: [f64; N_JOINTS] = [35.0, 25.0, 20.0, 10.0, 3.0, 0.5];
const LINK_COMS: [[f64; 3]; N_JOINTS] =
    [[0.05, 0.0, -0.15], [0.0, 0.0, 0.30], [-0.05, 0.0, 0.08], [0.35, 0.0, 0.0], [0.03, 0.0, 0.0], [-0.01, 0.0, 0.0]];
const RATIOS: [f64; N_JOINTS] = [160.0, 150.0, 140.0, 60.0, 60.0, 46.0];
const ROTOR_INERTIAS: [f64; N_JOINTS] = [1.0e-3, 1.0e-3, 1.0e-3, 1.5e-4, 1.5e-4, 1.5e-4];
/// Torque (= back-EMF) constant (N.m/A = V.s/rad) and winding resistance (ohm) of the
/// equivalent DC motors; the reasoning is in SRC_TORQUE_CONSTANT and SRC_RESISTANCE.
const TORQUE_CONSTANTS: [f64; N_JOINTS] = [0.6; N_JOINTS];
const RESISTANCES: [f64; N_JOINTS] = [0.6, 0.6, 0.6, 5.0, 5.0, 5.0];
const LIMITS_DEG: [[f64; 3]; N_JOINTS] = [
    [-170.0, 170.0, 150.0],
    [-90.0, 160.0, 160.0],
    [-170.0, 170.0, 170.0],
    [-190.0, 190.0, 400.0],
    [-140.0, 140.0, 400.0],
    [-360.0, 360.0, 520.0],
];
/// Natural frequency (Hz) and damping ratio of the default hard stops against the
/// reflected rotor inertia N^2 Jm (the smallest inertia a joint can have).
const STOP_FREQUENCY_HZ: f64 = 15.0;
const STOP_DAMPING_RATIO: f64 = 0.7;

impl Default for RobotParams {
    fn default() -> Self {
        let links = std::array::from_fn(|i| Inertial {
            mass: LINK_MASSES[i],
            com: Vec3::from(LINK_COMS[i]),
            inertia: Inertia::solid_box(LINK_MASSES[i], LINK_ENVELOPES[i]),
        });
        let drives = std::array::from_fn(|i| {
            let main_axis = i < 3;
            DriveParams {
                ratio: RATIOS[i],
                rotor_inertia: ROTOR_INERTIAS[i],
                viscous: if main_axis { 1.0e-3 } else { 2.0e-4 },
                coulomb: if main_axis { 0.30 } else { 0.06 },
                coulomb_speed: 10.0,
            }
        });
        let motors = std::array::from_fn(|i| MotorParams {
            torque_constant: TORQUE_CONSTANTS[i],
            back_emf_constant: TORQUE_CONSTANTS[i],
            resistance: RESISTANCES[i],
        });
        let limits = std::array::from_fn(|i| {
            let [lo, hi, speed] = LIMITS_DEG[i];
            let reflected = RATIOS[i] * RATIOS[i] * ROTOR_INERTIAS[i];
            let omega = 2.0 * std::f64::consts::PI * STOP_FREQUENCY_HZ;
            let stiffness = reflected * omega * omega;
            JointLimits {
                lower: lo.to_radians(),
                upper: hi.to_radians(),
                max_speed: speed.to_radians(),
                stop_stiffness: stiffness,
                stop_damping: 2.0 * STOP_DAMPING_RATIO * (stiffness * reflected).sqrt(),
            }
        });
        RobotParams {
            joint_origins: [
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(0.150, 0.0, 0.0),
                Vec3::new(0.0, 0.0, 0.600),
                Vec3::new(0.0, 0.0, 0.100),
                Vec3::new(0.615, 0.0, 0.0),
                Vec3::new(0.100, 0.0, 0.0),
            ],
            links,
            payload: Inertial { mass: 0.0, com: Vec3::zeros(), inertia: Inertia::ZERO },
            drives,
            motors,
            drive_limits: TorqueLimits::default(),
            limits,
            hard_stops: true,
            gravity: Vec3::new(0.0, 0.0, -STANDARD_GRAVITY),
            tool: ToolFrame { offset: Vec3::zeros(), wpr: Vec3::zeros() },
        }
    }
}

/// The physical quantity of a parameter; the FMU maps it to a unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// m
    Length,
    /// rad
    Angle,
    /// rad/s
    AngularVelocity,
    /// kg
    Mass,
    /// kg.m2
    Inertia,
    /// N.m
    Torque,
    /// N.m.s/rad
    RotationalDamping,
    /// N.m/rad
    RotationalStiffness,
    /// m/s2
    Acceleration,
    /// N.m/A
    TorqueConstant,
    /// V.s/rad
    BackEmfConstant,
    /// ohm
    Resistance,
    /// Gear ratios.
    Ratio,
}

/// Which number of [`RobotParams`] a table row is. Indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ParamId {
    /// Component `axis` of the origin of joint `joint` ([`RobotParams::joint_origins`]).
    JointOrigin {
        /// The joint, 0-based.
        joint: usize,
        /// The component: x, y, z = 0, 1, 2.
        axis: usize,
    },
    /// Mass of a link.
    LinkMass(usize),
    /// Component `axis` of a link's centre of mass.
    LinkCom {
        /// The link, 0-based.
        link: usize,
        /// The component: x, y, z = 0, 1, 2.
        axis: usize,
    },
    /// Component of a link's inertia ([`INERTIA_COMPONENTS`] order).
    LinkInertia {
        /// The link, 0-based.
        link: usize,
        /// The component in [`INERTIA_COMPONENTS`] order.
        component: usize,
    },
    /// Mass of the payload.
    PayloadMass,
    /// Component of the payload's centre of mass.
    PayloadCom(usize),
    /// Component of the payload's inertia.
    PayloadInertia(usize),
    /// Gear ratio of a drive.
    Ratio(usize),
    /// Rotor inertia of a drive's motor.
    RotorInertia(usize),
    /// Viscous friction of a drive.
    Viscous(usize),
    /// Coulomb friction of a drive.
    Coulomb(usize),
    /// Speed over which a drive's Coulomb friction is smoothed.
    CoulombSpeed(usize),
    /// Torque constant of a motor.
    TorqueConstant(usize),
    /// Back-EMF constant of a motor.
    BackEmfConstant(usize),
    /// Winding resistance of a motor.
    Resistance(usize),
    /// Lower limit of a joint.
    LowerLimit(usize),
    /// Upper limit of a joint.
    UpperLimit(usize),
    /// Maximum speed of a joint.
    MaxSpeed(usize),
    /// Stiffness of a joint's hard stops.
    StopStiffness(usize),
    /// Damping of a joint's hard stops.
    StopDamping(usize),
    /// Component of gravity.
    Gravity(usize),
    /// Component of the tool offset.
    ToolOffset(usize),
    /// Component of the tool orientation (W, P, R).
    ToolOrientation(usize),
    /// Peak torque of a drive.
    PeakTorque(usize),
}

/// One row of the parameter table.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamSpec {
    /// Which number of [`RobotParams`] the row is.
    pub id: ParamId,
    /// Structured FMI name, e.g. `drive[1].ratio` (joints and links numbered from 1).
    pub name: String,
    /// Its physical quantity (the unit of its variable).
    pub quantity: Quantity,
    /// What it is.
    pub description: String,
    /// Where the default comes from, or how it was estimated.
    pub source: &'static str,
    /// Smallest allowed value (inclusive), declared as the FMI `min` too.
    pub min: Option<f64>,
}

const SRC_GEOMETRY: &str = "exact: ROS-Industrial fanuc_m6ib_support (m6ib_macro.xacro); reproduces the paper's four \
     forward-kinematics tests (Tables 2-5) to 0.0005 mm";
const SRC_LIMITS: &str =
    "FANUC ARC Mate 100iB / M-6iB maintenance manual B-81545EN/01, as in ROS-Industrial fanuc_m6ib_support";
const SRC_MASS: &str = "estimate (FANUC publishes no masses): the ~135 kg robot split into moving links (turret 35, \
     upper arm 25, J3 casing with J4 motor 20, forearm 10, wrist 3, flange 0.5 kg) and the fixed base; the stretched arm \
     with 6 kg at the flange then needs ~395 N.m on J2 and ~89 N.m on J3";
const SRC_COM: &str = "estimate: centre of the link's rough envelope (table Link envelopes of the FMU documentation); \
     the J3 casing's centre of mass behind the J3 axis, the J4 motor acting as counterweight";
const SRC_INERTIA: &str =
    "estimate: solid box of the link's mass over its rough envelope (table Link envelopes of the FMU \
     documentation)";
const SRC_RATIO: &str =
    "estimate: the ratio that lets a ~4000 rpm servo reach the joint's maximum speed (FANUC publishes no ratios)";
const SRC_ROTOR: &str = "estimate: rotor inertia of FANUC alpha-iS class servos of this size";
const SRC_VISCOUS: &str = "estimate: ~5 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m) lost at 4000 rpm";
const SRC_COULOMB: &str = "estimate: ~4 % of the servo's rated torque (J1-J3 ~8 N.m, J4-J6 ~1.5 N.m)";
const SRC_COULOMB_SPEED: &str =
    "choice: 10 rad/s (~95 rpm, 2 % of top speed) keeps the friction smooth enough for the default step";
const SRC_TORQUE_CONSTANT: &str = "estimate: the winding is chosen so that the back-EMF at top speed fits the amplifier's DC bus \
     (~300 V for FANUC's 200 V class): ~4000 rpm = 420 rad/s on every axis (the estimated ratios times the max speeds) with ~50 V left \
     for R i gives Ke ~ 250 V / 420 rad/s ~ 0.6 V.s/rad, the same for the alpha-iS 8 class (J1-J3) and beta/alpha-iS 1-2 class \
     (J4-J6) motors; Kt = Ke in SI for an ideal machine";
const SRC_RESISTANCE: &str = "estimate: copper loss at the rated torque of a few % of the rated output: J1-J3 (alpha-iS 8 class, \
     ~8 N.m, ~2.5 kW) ~100 W at 13 A gives ~0.6 ohm; J4-J6 (beta/alpha-iS 1-2 class, ~1.5 N.m, ~0.5 kW) ~30 W at 2.5 A gives ~5 ohm";
const SRC_STOP: &str =
    "choice: 15 Hz, damping ratio 0.7 against the reflected rotor inertia N^2 Jm; stable at the default step";
const SRC_GRAVITY: &str = "standard gravity, floor mounting";
const SRC_PAYLOAD: &str = "no payload (the paper's tests are at the bare flange)";
const SRC_TOOL: &str = "TCP at the flange centre, as in the paper's tests";

/// Gear ratios below 1 would be speed increasers, not the reducers of a robot axis.
pub const MIN_RATIO: f64 = 1.0;
/// A torque constant of 0 would need an infinite current for any torque.
pub const MIN_TORQUE_CONSTANT: f64 = 1e-6;
/// Below 1e-6 rad/s the smoothed Coulomb friction is a step for any practical solver step.
pub const MIN_COULOMB_SPEED: f64 = 1e-6;

const AXES: [&str; 3] = ["x", "y", "z"];
const LINK_NAMES: [&str; N_JOINTS] =
    ["J1 turret", "upper arm (J2)", "J3 casing with J4 motor", "forearm (J4)", "wrist (J5)", "flange (J6)"];

/// The parameter table: every number of [`RobotParams`] once, in a stable order.
pub fn parameter_table() -> Vec<ParamSpec> {
    let mut t = Vec::new();
    let mut row = |id, name: String, quantity, description: String, source, min| {
        t.push(ParamSpec { id, name, quantity, description, source, min });
    };
    for j in 0..N_JOINTS {
        for (a, an) in AXES.iter().enumerate() {
            row(
                ParamId::JointOrigin { joint: j, axis: a },
                format!("joint[{}].origin.{an}", j + 1),
                Quantity::Length,
                match j {
                    0 => format!("{an} of joint 1's origin in WORLD (on the J1 axis at the J2 axis height)"),
                    _ => format!("{an} of joint {}'s origin in link {}'s frame (zero pose)", j + 1, j),
                },
                SRC_GEOMETRY,
                None,
            );
        }
    }
    for l in 0..N_JOINTS {
        let n = l + 1;
        row(
            ParamId::LinkMass(l),
            format!("link[{n}].mass"),
            Quantity::Mass,
            format!("mass of link {n}, {}", LINK_NAMES[l]),
            SRC_MASS,
            Some(0.0),
        );
        for (a, an) in AXES.iter().enumerate() {
            row(
                ParamId::LinkCom { link: l, axis: a },
                format!("link[{n}].com.{an}"),
                Quantity::Length,
                format!("{an} of link {n}'s centre of mass in its frame"),
                SRC_COM,
                None,
            );
        }
        for (c, cn) in INERTIA_COMPONENTS.iter().enumerate() {
            row(
                ParamId::LinkInertia { link: l, component: c },
                format!("link[{n}].inertia.{cn}"),
                Quantity::Inertia,
                format!("I{cn} of link {n} about its centre of mass, link frame"),
                SRC_INERTIA,
                if c < 3 { Some(0.0) } else { None },
            );
        }
    }
    row(
        ParamId::PayloadMass,
        "payload.mass".into(),
        Quantity::Mass,
        "payload mass carried by the flange".into(),
        SRC_PAYLOAD,
        Some(0.0),
    );
    for (a, an) in AXES.iter().enumerate() {
        row(
            ParamId::PayloadCom(a),
            format!("payload.com.{an}"),
            Quantity::Length,
            format!("{an} of the payload's centre of mass in the flange frame"),
            SRC_PAYLOAD,
            None,
        );
    }
    for (c, cn) in INERTIA_COMPONENTS.iter().enumerate() {
        row(
            ParamId::PayloadInertia(c),
            format!("payload.inertia.{cn}"),
            Quantity::Inertia,
            format!("I{cn} of the payload about its centre of mass, flange frame"),
            SRC_PAYLOAD,
            if c < 3 { Some(0.0) } else { None },
        );
    }
    for d in 0..N_JOINTS {
        let n = d + 1;
        row(
            ParamId::Ratio(d),
            format!("drive[{n}].ratio"),
            Quantity::Ratio,
            format!("gear ratio of axis {n}: motor speed / joint speed (the paper's mechanical advantage)"),
            SRC_RATIO,
            Some(MIN_RATIO),
        );
        row(
            ParamId::RotorInertia(d),
            format!("drive[{n}].rotorInertia"),
            Quantity::Inertia,
            format!("rotor inertia of motor {n} on its shaft; the joint sees ratio^2 times it"),
            SRC_ROTOR,
            Some(0.0),
        );
        row(
            ParamId::Viscous(d),
            format!("drive[{n}].viscous"),
            Quantity::RotationalDamping,
            format!("viscous friction coefficient on motor shaft {n}"),
            SRC_VISCOUS,
            Some(0.0),
        );
        row(
            ParamId::Coulomb(d),
            format!("drive[{n}].coulomb"),
            Quantity::Torque,
            format!("Coulomb friction torque on motor shaft {n}, smoothed by tanh(speed / coulombSpeed)"),
            SRC_COULOMB,
            Some(0.0),
        );
        row(
            ParamId::CoulombSpeed(d),
            format!("drive[{n}].coulombSpeed"),
            Quantity::AngularVelocity,
            format!("motor speed at which motor {n}'s Coulomb friction reaches tanh(1) = 76 % of its value"),
            SRC_COULOMB_SPEED,
            Some(MIN_COULOMB_SPEED),
        );
    }
    for j in 0..N_JOINTS {
        let n = j + 1;
        let conv = if j == 2 { " (controller convention: relative to the horizontal)" } else { "" };
        row(
            ParamId::LowerLimit(j),
            format!("joint[{n}].lowerLimit"),
            Quantity::Angle,
            format!("lower limit of J{n}{conv}; the hard stop acts below it"),
            SRC_LIMITS,
            None,
        );
        row(
            ParamId::UpperLimit(j),
            format!("joint[{n}].upperLimit"),
            Quantity::Angle,
            format!("upper limit of J{n}{conv}; the hard stop acts above it"),
            SRC_LIMITS,
            None,
        );
        row(
            ParamId::MaxSpeed(j),
            format!("joint[{n}].maxSpeed"),
            Quantity::AngularVelocity,
            format!("maximum speed of J{n} (informative: URDF, trajectory generation)"),
            SRC_LIMITS,
            Some(0.0),
        );
        row(
            ParamId::StopStiffness(j),
            format!("joint[{n}].stopStiffness"),
            Quantity::RotationalStiffness,
            format!("stiffness of J{n}'s hard stops"),
            SRC_STOP,
            Some(0.0),
        );
        row(
            ParamId::StopDamping(j),
            format!("joint[{n}].stopDamping"),
            Quantity::RotationalDamping,
            format!("damping of J{n}'s hard stops, only while past a limit"),
            SRC_STOP,
            Some(0.0),
        );
    }
    for (a, an) in AXES.iter().enumerate() {
        row(
            ParamId::Gravity(a),
            format!("gravity.{an}"),
            Quantity::Acceleration,
            format!("{an} of the gravitational acceleration in WORLD (wall or ceiling mounting: rotate it)"),
            SRC_GRAVITY,
            None,
        );
    }
    for (a, an) in AXES.iter().enumerate() {
        row(
            ParamId::ToolOffset(a),
            format!("tool.{an}"),
            Quantity::Length,
            format!("{an} of the TCP in the flange frame"),
            SRC_TOOL,
            None,
        );
    }
    for (a, an) in ["w", "p", "r"].iter().enumerate() {
        row(
            ParamId::ToolOrientation(a),
            format!("tool.{an}"),
            Quantity::Angle,
            format!("Fanuc {} of the tool frame relative to the flange frame", an.to_uppercase()),
            SRC_TOOL,
            None,
        );
    }
    for m in 0..N_JOINTS {
        let n = m + 1;
        row(
            ParamId::TorqueConstant(m),
            format!("motor[{n}].torqueConstant"),
            Quantity::TorqueConstant,
            format!("torque constant Kt of motor {n}: motor[{n}].current = the driving torque delivered / Kt"),
            SRC_TORQUE_CONSTANT,
            Some(MIN_TORQUE_CONSTANT),
        );
        row(ParamId::BackEmfConstant(m), format!("motor[{n}].backEmfConstant"), Quantity::BackEmfConstant, format!("back-EMF constant Ke of motor {n}: motor[{n}].voltage = R i + Ke motor[{n}].speed; Ke = Kt in SI for an ideal machine (otherwise the electrical energy is not drive work + copper loss)"), SRC_TORQUE_CONSTANT, Some(0.0));
        row(ParamId::Resistance(m), format!("motor[{n}].resistance"), Quantity::Resistance, format!("winding resistance R of motor {n} (equivalent DC motor; no inductance: L/R of a few ms is below the communication step)"), SRC_RESISTANCE, Some(0.0));
    }
    // Appended last, so that the rows before keep their positions (and value references).
    for d in 0..N_JOINTS {
        let n = d + 1;
        row(
            ParamId::PeakTorque(d),
            format!("drive[{n}].peakTorque"),
            Quantity::Torque,
            format!(
                "peak torque of drive {n} on motor shaft {n}, > 0: a drive[{n}].torque beyond it is delivered as \
                 +-peakTorque (drive[{n}].saturated); the friction input is not limited"
            ),
            SRC_PEAK_TORQUE,
            Some(0.0),
        );
    }
    t
}

/// The field of [`RobotParams`] that row `$id` is, borrowed as `$($borrow)*` (`&` or
/// `&mut`): the one list behind [`RobotParams::get`] and [`RobotParams::value_mut`].
macro_rules! param_field {
    ($params:expr, $id:expr, $($borrow:tt)+) => {{
        let p = $params;
        match $id {
            ParamId::JointOrigin { joint, axis } => $($borrow)+ p.joint_origins[joint][axis],
            ParamId::LinkMass(l) => $($borrow)+ p.links[l].mass,
            ParamId::LinkCom { link, axis } => $($borrow)+ p.links[link].com[axis],
            ParamId::LinkInertia { link, component } => $($borrow)+ p.links[link].inertia[component],
            ParamId::PayloadMass => $($borrow)+ p.payload.mass,
            ParamId::PayloadCom(a) => $($borrow)+ p.payload.com[a],
            ParamId::PayloadInertia(c) => $($borrow)+ p.payload.inertia[c],
            ParamId::Ratio(d) => $($borrow)+ p.drives[d].ratio,
            ParamId::RotorInertia(d) => $($borrow)+ p.drives[d].rotor_inertia,
            ParamId::Viscous(d) => $($borrow)+ p.drives[d].viscous,
            ParamId::Coulomb(d) => $($borrow)+ p.drives[d].coulomb,
            ParamId::CoulombSpeed(d) => $($borrow)+ p.drives[d].coulomb_speed,
            ParamId::TorqueConstant(m) => $($borrow)+ p.motors[m].torque_constant,
            ParamId::BackEmfConstant(m) => $($borrow)+ p.motors[m].back_emf_constant,
            ParamId::Resistance(m) => $($borrow)+ p.motors[m].resistance,
            ParamId::LowerLimit(j) => $($borrow)+ p.limits[j].lower,
            ParamId::UpperLimit(j) => $($borrow)+ p.limits[j].upper,
            ParamId::MaxSpeed(j) => $($borrow)+ p.limits[j].max_speed,
            ParamId::StopStiffness(j) => $($borrow)+ p.limits[j].stop_stiffness,
            ParamId::StopDamping(j) => $($borrow)+ p.limits[j].stop_damping,
            ParamId::Gravity(a) => $($borrow)+ p.gravity[a],
            ParamId::ToolOffset(a) => $($borrow)+ p.tool.offset[a],
            ParamId::ToolOrientation(a) => $($borrow)+ p.tool.wpr[a],
            ParamId::PeakTorque(d) => $($borrow)+ p.drive_limits.peak[d],
        }
    }};
}

impl RobotParams {
    /// The value of one table row.
    pub fn get(&self, id: ParamId) -> f64 {
        *param_field!(self, id, &)
    }

    /// The value of one table row, to write. Unchecked: the FMU's variable table checks a
    /// value's own range (finite, the row's minimum) before it writes;
    /// [`RobotParams::set`] does the same for Rust callers.
    pub fn value_mut(&mut self, id: ParamId) -> &mut f64 {
        param_field!(self, id, &mut)
    }

    /// Set one table row. Only the value's own range is checked here (finite, above
    /// the row's minimum); relations between values are checked by [`RobotParams::validate`].
    pub fn set(&mut self, spec: &ParamSpec, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotFinite { name: spec.name.clone(), value });
        }
        if let Some(min) = spec.min {
            if value < min {
                return Err(ParamError::BelowMinimum { name: spec.name.clone(), value, min });
            }
        }
        *self.value_mut(spec.id) = value;
        Ok(())
    }

    /// Checks that need several values at once: physically valid inertia tensors
    /// (positive semi-definite, triangle inequality), peak torques > 0 and ordered limits. Whether the
    /// whole mass matrix is invertible is found by the forward dynamics (the FMU refuses
    /// such a set at the end of initialization).
    pub fn validate(&self) -> Result<(), ParamError> {
        for (l, link) in self.links.iter().enumerate() {
            check_inertia(&format!("link[{}]", l + 1), &link.inertia)?;
        }
        check_inertia("payload", &self.payload.inertia)?;
        self.drive_limits.validate().map_err(ParamError::PeakTorque)?;
        for (j, lim) in self.limits.iter().enumerate() {
            if lim.lower >= lim.upper {
                return Err(ParamError::LimitsNotOrdered { joint: j + 1, lower: lim.lower, upper: lim.upper });
            }
        }
        Ok(())
    }
}

/// Why a parameter value or a parameter set was refused. The message ([`Display`](std::fmt::Display))
/// names the parameter as the FMUs' variables do (`drive[2].ratio`) and the value.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// A value that is NaN or infinite.
    NotFinite {
        /// The parameter's name (a row of [`parameter_table`]).
        name: String,
        /// The refused value.
        value: f64,
    },
    /// A value below the row's minimum ([`ParamSpec::min`]).
    BelowMinimum {
        /// The parameter's name.
        name: String,
        /// The refused value.
        value: f64,
        /// The row's minimum.
        min: f64,
    },
    /// An inertia tensor that violates the triangle inequality of principal moments.
    InertiaTriangle {
        /// The body: `link[i]` or `payload`.
        body: String,
        /// The tensor's diagonal (kg.m2).
        xx: f64,
        /// See `xx`.
        yy: f64,
        /// See `xx`.
        zz: f64,
    },
    /// An inertia tensor with a negative principal moment.
    InertiaNotPositive {
        /// The body: `link[i]` or `payload`.
        body: String,
        /// The smallest principal moment (kg.m2).
        smallest: f64,
    },
    /// `drive[i].peakTorque` not > 0 (or NaN).
    PeakTorque(PeakTorqueError),
    /// `joint[i].lowerLimit` not below `joint[i].upperLimit`.
    LimitsNotOrdered {
        /// The joint, 1-based.
        joint: usize,
        /// Its lower limit (rad).
        lower: f64,
        /// Its upper limit (rad).
        upper: f64,
    },
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamError::NotFinite { name, value } => write!(f, "{name} = {value} is not finite"),
            ParamError::BelowMinimum { name, value, min } => write!(f, "{name} = {value} is below its minimum {min}"),
            ParamError::InertiaTriangle { body, xx, yy, zz } => write!(
                f,
                "{body}.inertia violates the triangle inequality (xx = {xx}, yy = {yy}, zz = {zz}): no rigid body has it"
            ),
            ParamError::InertiaNotPositive { body, smallest } => {
                write!(f, "{body}.inertia is not positive semi-definite (smallest principal moment {smallest})")
            }
            ParamError::PeakTorque(e) => e.fmt(f),
            ParamError::LimitsNotOrdered { joint, lower, upper } => {
                write!(f, "joint[{joint}].lowerLimit = {lower} must be below joint[{joint}].upperLimit = {upper}")
            }
        }
    }
}

impl std::error::Error for ParamError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ParamError::PeakTorque(e) => Some(e),
            _ => None,
        }
    }
}

fn check_inertia(name: &str, i: &Inertia) -> Result<(), ParamError> {
    let (a, b, c) = (i.xx, i.yy, i.zz);
    // Allow for rounding of user-entered tensors: 1e-12 kg.m2 or 1e-9 relative.
    let tol = 1e-12 + 1e-9 * (a + b + c).abs();
    if a + b < c - tol || a + c < b - tol || b + c < a - tol {
        return Err(ParamError::InertiaTriangle { body: name.to_string(), xx: a, yy: b, zz: c });
    }
    let eig = nalgebra::SymmetricEigen::new(i.matrix()).eigenvalues;
    if eig.min() < -tol {
        return Err(ParamError::InertiaNotPositive { body: name.to_string(), smallest: eig.min() });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_names_are_unique_and_round_trip_through_get_and_set() {
        let table = parameter_table();
        let mut names: Vec<_> = table.iter().map(|s| s.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), table.len());
        let mut p = RobotParams::default();
        for (k, spec) in table.iter().enumerate() {
            let v = 1.0 + k as f64;
            p.set(spec, v).unwrap();
            assert_eq!(p.get(spec.id), v, "{}", spec.name);
        }
    }

    #[test]
    fn defaults_validate_and_bad_values_are_refused_by_name() {
        let p = RobotParams::default();
        p.validate().unwrap();
        let table = parameter_table();
        let ratio = table.iter().find(|s| s.name == "drive[2].ratio").unwrap();
        let mut q = p.clone();
        let err = q.set(ratio, -3.0).unwrap_err().to_string();
        assert!(err.contains("drive[2].ratio") && err.contains("-3"), "{err}");
        assert_eq!(q, p, "a refused value changes nothing");
        let izz = table.iter().find(|s| s.name == "link[4].inertia.zz").unwrap();
        q.set(izz, 10.0).unwrap();
        let err = q.validate().unwrap_err().to_string();
        assert!(err.contains("link[4].inertia") && err.contains("triangle"), "{err}");
    }
}
