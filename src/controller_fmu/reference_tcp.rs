//! The tool pose and speed the reference asks for, as outputs `reference.tcp.*` (vr
//! 5011..5017): forward kinematics of the reference angles with the tool frame of the
//! robot's parameters as set (`tool.*`), named and united as the robot FMU's own `tcp.*`
//! outputs (`src/robot_fmu/outputs.rs`), for whatever the reference comes from (the
//! trajectory, a program, the external inputs). A master compares them with the robot's
//! `tcp.*` for the path deviation, and `reference.tcp.speed` with the program's speeds.

use super::external;
use crate::units as u;
use am100ib::control::Reference;
use am100ib::robot::{
    controller_to_physical, link_poses, tcp_pose_of, tcp_velocity_of, wpr_from_rotation, RobotParams, Vec3,
};
use fmi2_export::table::Table;
use fmi2_export::variables::Unit;

pub const VR_REFERENCE_TCP: u32 = 5011;

/// The reference's tool pose and speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceTcp {
    /// TCP position in WORLD (m).
    pub position: Vec3,
    /// Fanuc W, P, R of the tool frame in WORLD (rad).
    pub wpr: Vec3,
    /// |TCP linear velocity| (m/s).
    pub speed: f64,
}

impl ReferenceTcp {
    pub const NAN: ReferenceTcp = ReferenceTcp {
        position: Vec3::new(f64::NAN, f64::NAN, f64::NAN),
        wpr: Vec3::new(f64::NAN, f64::NAN, f64::NAN),
        speed: f64::NAN,
    };

    /// Of the reference angles and speeds (controller angles) for the robot `params`: the
    /// pose as [`tcp_pose_from_controller`](am100ib::robot::tcp_pose_from_controller) gives
    /// it (the same bits), the speed the norm of the Jacobian's linear velocity.
    pub fn of(params: &RobotParams, reference: &Reference) -> ReferenceTcp {
        let links = link_poses(params, &controller_to_physical(&reference.0));
        let pose = tcp_pose_of(params, &links);
        let (velocity, _) = tcp_velocity_of(params, &links, &controller_to_physical(&reference.1));
        ReferenceTcp { position: pose.position, wpr: wpr_from_rotation(&pose.rotation), speed: velocity.norm() }
    }
}

/// The outputs, in value-reference order from [`VR_REFERENCE_TCP`].
type Read = fn(&ReferenceTcp) -> f64;
const OUTPUTS: [(&str, Unit, &str, Read); 7] = [
    ("x", u::LENGTH, "x of the TCP in WORLD", |r| r.position.x),
    ("y", u::LENGTH, "y of the TCP in WORLD", |r| r.position.y),
    ("z", u::LENGTH, "z of the TCP in WORLD (0 at the J2 axis height)", |r| r.position.z),
    ("w", u::ANGLE, "Fanuc W of the tool frame in WORLD (rotation about x; R = Rz(r) Ry(p) Rx(w))", |r| r.wpr.x),
    ("p", u::ANGLE, "Fanuc P of the tool frame in WORLD (rotation about y), in [-90, 90] deg", |r| r.wpr.y),
    ("r", u::ANGLE, "Fanuc R of the tool frame in WORLD (rotation about z); 0 at P = +-90 deg (gimbal lock)", |r| {
        r.wpr.z
    }),
    ("speed", u::VELOCITY, "|linear velocity of the TCP| in WORLD, from the Jacobian and the reference speeds", |r| {
        r.speed
    }),
];

/// Declares `reference.tcp.*`, read from the [`ReferenceTcp`] that `tcp` reaches in the
/// model data `D`.
pub fn declare<D: 'static>(t: &mut Table<D>, tcp: fn(&D) -> &ReferenceTcp) {
    for (k, (what, unit, description, read)) in OUTPUTS.into_iter().enumerate() {
        t.output(&format!("reference.tcp.{what}"), VR_REFERENCE_TCP + k as u32)
            .unit(unit)
            .description(format!(
                "reference: {description}, of the reference angles with the tool frame tool.* (the robot's tcp.{what})"
            ))
            .depends_on(external::inputs())
            .computed(move |m: &D| read(tcp(m)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use am100ib::robot::{tcp_pose_from_controller, tcp_velocity, Vec6};

    #[test]
    fn the_pose_is_the_kinematics_one_to_the_bit_and_the_speed_the_jacobian_s() {
        let p = RobotParams::default();
        let q = Vec6::new(0.1, 0.3, -0.2, 0.4, -0.9, 0.5);
        let v = Vec6::new(0.2, -0.1, 0.3, 0.0, 0.5, -1.0);
        let r = ReferenceTcp::of(&p, &(q, v, Vec6::zeros()));
        let pose = tcp_pose_from_controller(&p, &q);
        assert_eq!(r.position, pose.position);
        assert_eq!(r.wpr, wpr_from_rotation(&pose.rotation));
        let (linear, _) = tcp_velocity(&p, &controller_to_physical(&q), &controller_to_physical(&v));
        assert_eq!(r.speed, linear.norm());
        // A finite difference of the position agrees with the speed.
        let h = 1e-6;
        let ahead = tcp_pose_from_controller(&p, &(q + v * h)).position;
        assert!(((ahead - pose.position).norm() / h - r.speed).abs() < 1e-5 * r.speed, "{}", r.speed);
        assert_eq!(ReferenceTcp::of(&p, &(q, Vec6::zeros(), Vec6::zeros())).speed, 0.0);
    }
}
