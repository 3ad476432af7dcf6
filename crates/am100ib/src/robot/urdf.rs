//! Export of the robot as a URDF, generated from [`RobotParams`] so that Pinocchio,
//! ROS or MuJoCo load the identical robot.
//!
//! - `base_link` is the WORLD frame (on the J1 axis at the J2 height; the base plate is
//!   0.450 m below it). `link_1..link_6` are the link frames of [`JOINT_AXES`]:
//!   parallel to WORLD in the zero pose, joint origins and signed axes as in the model.
//! - Joint angles are **physical** (URDF has no coupled joints): `joint_3` is `theta3`
//!   (the J3 note, `robot/joints.rs`). Its limits are the widest range that the controller
//!   limits of J2 and J3 allow (`J2min + J3min .. J2max + J3max`); the J3 limit itself applies to
//!   `joint_3 - joint_2`.
//! - Link 6 carries the flange; the payload is a separate link `payload` fixed to
//!   `flange` (skipped at zero mass), the tool centre point is `tool0`.
//! - `<dynamics>` gives the joint-side equivalent of the motor-side friction:
//!   `damping = N^2 viscous`, `friction = N coulomb`. The transmissions carry the gear
//!   ratio as `mechanicalReduction`; the rotor inertia `Jm`, which URDF cannot express,
//!   is given as `<motorInertia>` of each actuator (MuJoCo's `armature` is `N^2 Jm`).
//! - Shapes: each link's visual and collision shape is the box of its estimated envelope
//!   ([`LINK_ENVELOPES`], the boxes its default inertia is computed from), centred on the
//!   link's default centre of mass; `base_link` gets a pedestal from the base plate up to
//!   the turret. Rough boxes, not the robot's outline: enough to see a motion and to check
//!   gross collisions.
//! - `effort` is [`effort_limit`]: the drive's peak torque through the gear.

use serde::{Deserialize, Serialize};

use super::joints::JOINT_AXES;
use super::kinematics::{wpr_from_rotation, FLANGE_ROTATION};
use super::params::{Inertial, RobotParams, LINK_ENVELOPES};
use super::{Vec3, N_JOINTS};

/// Height of the WORLD origin (the J2 axis height) above the base plate (m).
pub const BASE_PLATE_DEPTH: f64 = 0.450;

/// The URDF `effort` limit of joint `i` (0-based), N.m at the joint: the most the drive
/// can deliver, its peak torque (`drive[i].peakTorque`) times the gear ratio.
pub fn effort_limit(params: &RobotParams, i: usize) -> f64 {
    params.drive_limits.peak[i] * params.drives[i].ratio
}

/// The box of link `i` (0-based): its centre in the link frame and its edge lengths (m).
pub fn link_box(i: usize) -> (Vec3, Vec3) {
    (RobotParams::default().links[i].com, Vec3::from(LINK_ENVELOPES[i]))
}

/// The pedestal of `base_link`: from the base plate up to the bottom of the turret's box,
/// with the turret's footprint, centred on the J1 axis.
pub fn base_box() -> (Vec3, Vec3) {
    let (turret_centre, turret) = link_box(0);
    // Rounded to the nanometre, so that the URDF shows 0.075 rather than 0.07500000000000001.
    let nm = |x: f64| (x * 1e9).round() / 1e9;
    let bottom = nm(turret_centre.z - turret.z / 2.0);
    let height = nm(bottom + BASE_PLATE_DEPTH);
    (Vec3::new(0.0, 0.0, nm(bottom - height / 2.0)), Vec3::new(turret.x, turret.y, height))
}

/// A URDF document: the `<robot>` element, as [`to_urdf`] writes it and [`parse_urdf`] reads it.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
#[serde(rename = "robot")]
pub struct Urdf {
    /// The `name` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// The `<link>` elements.
    #[serde(rename = "link", default)]
    pub links: Vec<Link>,
    /// The `<joint>` elements.
    #[serde(rename = "joint", default)]
    pub joints: Vec<Joint>,
    /// The `<transmission>` elements.
    #[serde(rename = "transmission", default)]
    pub transmissions: Vec<Transmission>,
}

/// The URDF `<link>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Link {
    /// The `name` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// The `<inertial>` element.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub inertial: Option<UrdfInertial>,
    /// The `<visual>` element.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub visual: Option<Visual>,
    /// The `<collision>` element.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub collision: Option<Collision>,
}

/// The URDF `<visual>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Visual {
    /// The `<origin>` element.
    pub origin: Origin,
    /// The `<geometry>` element.
    pub geometry: Geometry,
    /// The `<material>` element.
    pub material: Material,
}

/// The URDF `<collision>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Collision {
    /// The `<origin>` element.
    pub origin: Origin,
    /// The `<geometry>` element.
    pub geometry: Geometry,
}

/// The URDF `<geometry>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Geometry {
    /// The `<box>` element.
    #[serde(rename = "box")]
    pub cuboid: BoxShape,
}

/// The URDF `<box>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct BoxShape {
    /// Edge lengths x, y, z (m).
    #[serde(rename = "@size")]
    pub size: String,
}

/// The URDF `<material>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Material {
    /// The `name` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// The `<color>` element.
    pub color: Color,
}

/// The URDF `<color>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Color {
    /// The `rgba` attribute.
    #[serde(rename = "@rgba")]
    pub rgba: String,
}

/// The URDF `<inertial>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct UrdfInertial {
    /// The `<origin>` element.
    pub origin: Origin,
    /// The `<mass>` element.
    pub mass: Value,
    /// The `<inertia>` element.
    pub inertia: UrdfInertia,
}

/// The URDF `<origin>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Origin {
    /// The `xyz` attribute.
    #[serde(rename = "@xyz")]
    pub xyz: String,
    /// The `rpy` attribute.
    #[serde(rename = "@rpy")]
    pub rpy: String,
}

/// An element with a `value` attribute (`<mass value="...">`).
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Value {
    /// The `value` attribute.
    #[serde(rename = "@value")]
    pub value: f64,
}

/// The URDF `<inertia>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct UrdfInertia {
    /// The `ixx` attribute.
    #[serde(rename = "@ixx")]
    pub ixx: f64,
    /// The `ixy` attribute.
    #[serde(rename = "@ixy")]
    pub ixy: f64,
    /// The `ixz` attribute.
    #[serde(rename = "@ixz")]
    pub ixz: f64,
    /// The `iyy` attribute.
    #[serde(rename = "@iyy")]
    pub iyy: f64,
    /// The `iyz` attribute.
    #[serde(rename = "@iyz")]
    pub iyz: f64,
    /// The `izz` attribute.
    #[serde(rename = "@izz")]
    pub izz: f64,
}

/// The URDF `<joint>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Joint {
    /// The `name` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// The `type` attribute.
    #[serde(rename = "@type")]
    pub kind: String,
    /// The `<origin>` element.
    pub origin: Origin,
    /// The `<parent>` element.
    pub parent: LinkRef,
    /// The `<child>` element.
    pub child: LinkRef,
    /// The `<axis>` element.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub axis: Option<XyzAxis>,
    /// The `<limit>` element.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub limit: Option<Limit>,
    /// The `<dynamics>` element.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub dynamics: Option<Dynamics>,
}

/// The URDF `<parent> or <child>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct LinkRef {
    /// The `link` attribute.
    #[serde(rename = "@link")]
    pub link: String,
}

/// The URDF `<axis>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct XyzAxis {
    /// The `xyz` attribute.
    #[serde(rename = "@xyz")]
    pub xyz: String,
}

/// The URDF `<limit>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Limit {
    /// The `lower` attribute.
    #[serde(rename = "@lower")]
    pub lower: f64,
    /// The `upper` attribute.
    #[serde(rename = "@upper")]
    pub upper: f64,
    /// The `effort` attribute.
    #[serde(rename = "@effort")]
    pub effort: f64,
    /// The `velocity` attribute.
    #[serde(rename = "@velocity")]
    pub velocity: f64,
}

/// The URDF `<dynamics>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Dynamics {
    /// The `damping` attribute.
    #[serde(rename = "@damping")]
    pub damping: f64,
    /// The `friction` attribute.
    #[serde(rename = "@friction")]
    pub friction: f64,
}

/// The URDF `<transmission>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Transmission {
    /// The `name` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// The `<type>` element.
    #[serde(rename = "type")]
    pub kind: String,
    /// The `<joint>` element.
    pub joint: TransmissionJoint,
    /// The `<actuator>` element.
    pub actuator: Actuator,
}

/// The URDF `<joint>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct TransmissionJoint {
    /// The `name` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// The `<hardwareInterface>` element.
    #[serde(rename = "hardwareInterface")]
    pub hardware_interface: String,
}

/// The URDF `<actuator>` element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Actuator {
    /// The `name` attribute.
    #[serde(rename = "@name")]
    pub name: String,
    /// The `<mechanicalReduction>` element.
    #[serde(rename = "mechanicalReduction")]
    pub mechanical_reduction: f64,
    /// The `<motorInertia>` element.
    #[serde(rename = "motorInertia")]
    pub motor_inertia: f64,
}

fn xyz(v: &Vec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

fn origin(v: &Vec3, rpy: &Vec3) -> Origin {
    Origin { xyz: xyz(v), rpy: xyz(rpy) }
}

fn inertial(i: &Inertial) -> UrdfInertial {
    let t = &i.inertia;
    UrdfInertial {
        origin: origin(&i.com, &Vec3::zeros()),
        mass: Value { value: i.mass },
        inertia: UrdfInertia { ixx: t.xx, ixy: t.xy, ixz: t.xz, iyy: t.yy, iyz: t.yz, izz: t.zz },
    }
}

/// FANUC yellow for the arm, dark grey for the pedestal and the flange.
const YELLOW: (&str, &str) = ("fanuc_yellow", "0.96 0.78 0.0 1");
const GREY: (&str, &str) = ("dark_grey", "0.25 0.25 0.25 1");

/// A link's visual and collision shape: the box `(centre, size)`.
fn shapes((centre, size): (Vec3, Vec3), (material, rgba): (&str, &str)) -> (Option<Visual>, Option<Collision>) {
    let geometry = || Geometry { cuboid: BoxShape { size: xyz(&size) } };
    let at = || origin(&centre, &Vec3::zeros());
    (
        Some(Visual {
            origin: at(),
            geometry: geometry(),
            material: Material { name: material.into(), color: Color { rgba: rgba.into() } },
        }),
        Some(Collision { origin: at(), geometry: geometry() }),
    )
}

fn bare(name: &str, inertial: Option<UrdfInertial>) -> Link {
    Link { name: name.into(), inertial, visual: None, collision: None }
}

fn fixed(name: &str, parent: &str, child: &str, at: Origin) -> Joint {
    Joint {
        name: name.into(),
        kind: "fixed".into(),
        origin: at,
        parent: LinkRef { link: parent.into() },
        child: LinkRef { link: child.into() },
        axis: None,
        limit: None,
        dynamics: None,
    }
}

/// The URDF description of `params` as a data structure.
pub fn urdf_model(params: &RobotParams) -> Urdf {
    let link_name = |i: usize| if i == 0 { "base_link".to_string() } else { format!("link_{i}") };
    let (visual, collision) = shapes(base_box(), GREY);
    let mut links = vec![Link { name: link_name(0), inertial: None, visual, collision }];
    let mut joints = Vec::new();
    let mut transmissions = Vec::new();
    for i in 0..N_JOINTS {
        let (visual, collision) = shapes(link_box(i), if i == N_JOINTS - 1 { GREY } else { YELLOW });
        links.push(Link { name: link_name(i + 1), inertial: Some(inertial(&params.links[i])), visual, collision });
        let lim = &params.limits[i];
        let (lower, upper) = if i == 2 {
            (params.limits[1].lower + lim.lower, params.limits[1].upper + lim.upper)
        } else {
            (lim.lower, lim.upper)
        };
        let d = &params.drives[i];
        joints.push(Joint {
            name: format!("joint_{}", i + 1),
            kind: "revolute".into(),
            origin: origin(&params.joint_origins[i], &Vec3::zeros()),
            parent: LinkRef { link: link_name(i) },
            child: LinkRef { link: link_name(i + 1) },
            axis: Some(XyzAxis { xyz: xyz(&JOINT_AXES[i].unit_vector()) }),
            limit: Some(Limit { lower, upper, effort: effort_limit(params, i), velocity: lim.max_speed }),
            dynamics: Some(Dynamics { damping: d.ratio * d.ratio * d.viscous, friction: d.ratio * d.coulomb }),
        });
        transmissions.push(Transmission {
            name: format!("transmission_{}", i + 1),
            kind: "transmission_interface/SimpleTransmission".into(),
            joint: TransmissionJoint {
                name: format!("joint_{}", i + 1),
                hardware_interface: "hardware_interface/EffortJointInterface".into(),
            },
            actuator: Actuator {
                name: format!("motor_{}", i + 1),
                mechanical_reduction: d.ratio,
                motor_inertia: d.rotor_inertia,
            },
        });
    }
    // URDF rpy is R = Rz(yaw) Ry(pitch) Rx(roll) about fixed axes: the same as Fanuc W, P, R.
    let flange_rpy = wpr_from_rotation(&FLANGE_ROTATION);
    links.push(bare("flange", None));
    joints.push(fixed("link_6-flange", "link_6", "flange", origin(&Vec3::zeros(), &flange_rpy)));
    if params.payload.mass > 0.0 {
        links.push(bare("payload", Some(inertial(&params.payload))));
        joints.push(fixed("flange-payload", "flange", "payload", origin(&Vec3::zeros(), &Vec3::zeros())));
    }
    links.push(bare("tool0", None));
    joints.push(fixed("flange-tool0", "flange", "tool0", origin(&params.tool.offset, &params.tool.wpr)));
    Urdf { name: "fanuc_am100ib".into(), links, joints, transmissions }
}

/// The URDF text of `params`, indented by two spaces per level.
pub fn to_urdf(params: &RobotParams) -> String {
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    urdf_model(params).serialize(serializer).expect("URDF structures always serialize");
    format!("<?xml version=\"1.0\"?>\n{body}\n")
}

/// A text that [`parse_urdf`] could not read as a URDF.
#[derive(Debug)]
pub struct UrdfError(quick_xml::DeError);

impl std::fmt::Display for UrdfError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "URDF does not parse: {}", self.0)
    }
}

impl std::error::Error for UrdfError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.0)
    }
}

/// Parses a URDF written by [`to_urdf`] (or any URDF with the same elements).
pub fn parse_urdf(text: &str) -> Result<Urdf, UrdfError> {
    quick_xml::de::from_str(text).map_err(UrdfError)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::joints::controller_to_physical;
    use crate::robot::kinematics::{rotation_from_wpr, tcp_pose, Pose};
    use crate::robot::params::Inertia;
    use crate::robot::Vec6;

    fn parse_vec(s: &str) -> Vec3 {
        let v: Vec<f64> = s.split_whitespace().map(|x| x.parse().unwrap()).collect();
        Vec3::new(v[0], v[1], v[2])
    }

    #[test]
    fn urdf_parses_back_to_the_parameter_table() {
        let mut p = RobotParams {
            payload: Inertial {
                mass: 4.0,
                com: Vec3::new(0.0, 0.01, 0.1),
                inertia: Inertia::solid_box(4.0, [0.1, 0.1, 0.2]),
            },
            ..RobotParams::default()
        };
        p.tool.offset = Vec3::new(0.0, 0.0, 0.25);
        p.tool.wpr = Vec3::new(0.1, -0.2, 0.3);
        let back = parse_urdf(&to_urdf(&p)).unwrap();
        assert_eq!(back, urdf_model(&p));
        for i in 0..N_JOINTS {
            let link = back.links.iter().find(|l| l.name == format!("link_{}", i + 1)).unwrap();
            let inertial = link.inertial.as_ref().unwrap();
            assert_eq!(inertial.mass.value, p.links[i].mass);
            assert_eq!(parse_vec(&inertial.origin.xyz), p.links[i].com);
            assert_eq!(inertial.inertia.iyz, p.links[i].inertia.yz);
            let joint = &back.joints[i];
            assert_eq!(parse_vec(&joint.origin.xyz), p.joint_origins[i]);
            assert_eq!(parse_vec(&joint.axis.as_ref().unwrap().xyz), JOINT_AXES[i].unit_vector());
            assert_eq!(joint.limit.as_ref().unwrap().velocity, p.limits[i].max_speed);
            assert_eq!(back.transmissions[i].actuator.mechanical_reduction, p.drives[i].ratio);
        }
        let payload = back.links.iter().find(|l| l.name == "payload").unwrap();
        assert_eq!(payload.inertial.as_ref().unwrap().mass.value, 4.0);
    }

    #[test]
    fn shapes_are_the_boxes_of_the_default_inertias() {
        let p = RobotParams::default();
        let urdf = urdf_model(&p);
        for i in 0..N_JOINTS {
            let link = urdf.links.iter().find(|l| l.name == format!("link_{}", i + 1)).unwrap();
            let visual = link.visual.as_ref().unwrap();
            let size = parse_vec(&visual.geometry.cuboid.size);
            assert_eq!(Inertia::solid_box(p.links[i].mass, size.into()), p.links[i].inertia, "link {}", i + 1);
            assert_eq!(parse_vec(&visual.origin.xyz), p.links[i].com);
            let collision = link.collision.as_ref().unwrap();
            assert_eq!((&collision.origin, &collision.geometry), (&visual.origin, &visual.geometry));
        }
        // The pedestal stands on the base plate and reaches the turret's box.
        let (centre, size) = base_box();
        let (turret_centre, turret) = link_box(0);
        assert!((centre.z - size.z / 2.0 + BASE_PLATE_DEPTH).abs() < 1e-15);
        assert!((centre.z + size.z / 2.0 - (turret_centre.z - turret.z / 2.0)).abs() < 1e-15);
    }

    #[test]
    fn effort_limits_exceed_the_static_load_of_the_stretched_arm() {
        // ~395 N.m on J2 and ~89 N.m on J3 with 6 kg (tests/physics/dynamics_laws.rs): an effort limit
        // below that would make a tool that enforces it drop the arm.
        let p = RobotParams::default();
        let urdf = urdf_model(&p);
        let effort: Vec<f64> = urdf.joints.iter().filter_map(|j| j.limit.as_ref()).map(|l| l.effort).collect();
        assert_eq!(effort.len(), N_JOINTS);
        assert!(effort[1] > 2.0 * 395.0 && effort[2] > 2.0 * 89.0, "{effort:?}");
        assert!(effort.iter().all(|&e| e > 0.0));
        assert_eq!(effort[5], effort_limit(&p, 5));
        assert_eq!(effort[1], 24.0 * 150.0, "the J2 drive's peak torque through its gear");
    }

    #[test]
    fn urdf_text_has_one_element_per_line() {
        let text = to_urdf(&RobotParams::default());
        assert!(text.lines().count() > 100, "{} lines", text.lines().count());
        assert!(text.lines().all(|l| l.len() < 160), "a line is longer than 160 characters");
        assert!(text.contains("\n  <link name=\"base_link\">"));
    }

    #[test]
    fn urdf_chain_puts_tool0_where_the_model_puts_the_tcp() {
        // Walk the URDF's joints as a URDF loader would and compare with tcp_pose.
        let mut p = RobotParams::default();
        p.tool.offset = Vec3::new(0.02, 0.0, 0.3);
        p.tool.wpr = Vec3::new(0.0, 0.5, 0.2);
        let urdf = urdf_model(&p);
        let j = controller_to_physical(&Vec6::new(0.3, -0.4, 0.5, 1.0, -0.7, 0.9));
        let mut pose = Pose::IDENTITY;
        for (k, joint) in urdf.joints.iter().filter(|jt| jt.child.link != "payload").enumerate() {
            let r0 = rotation_from_wpr(&parse_vec(&joint.origin.rpy));
            pose = pose.compose(&r0, &parse_vec(&joint.origin.xyz));
            if let Some(axis) = &joint.axis {
                let a = parse_vec(&axis.xyz);
                let rot = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(a), j[k]);
                pose = pose.compose(rot.matrix(), &Vec3::zeros());
            }
        }
        let tcp = tcp_pose(&p, &j);
        assert!((pose.position - tcp.position).norm() < 1e-12);
        assert!((pose.rotation - tcp.rotation).norm() < 1e-12);
    }
}
