#![warn(missing_docs)]
//! Kinematics, rigid-body dynamics, drive train and computed-torque control of the Fanuc
//! AM100iB (ARC Mate 100iB) six-axis robot, free of FMI.
//!
//! - [`robot`]: the parameters ([`robot::RobotParams`], defaults with their sources),
//!   forward kinematics, the dynamics ([`robot::DynamicModel`]: inverse dynamics by the
//!   RNEA, forward dynamics by the CRBA and an `L D L^T` solve, the ABA as a reference), the
//!   drive train (gears, friction, motors, peak torques), the hard stops, the URDF export
//!   and the regressor of the identification.
//! - [`sim`]: the integrated state ([`sim::State`]: angles, speeds and five energy
//!   integrals) and the fixed-step RK4 integrator to exact end times ([`sim::advance`]),
//!   through the switches of the hard stops.
//! - [`control`]: a point-to-point trajectory and computed-torque control, sampled with a
//!   one-step prediction; the paper's eleven experiments ([`control::experiment`], the
//!   table embedded from `data/experiments.csv`).
//! - [`cpu`], [`math`]: the AVX2 compilation of the hot path chosen at run time, and the
//!   vectorized `sin_cos` and `tanh` it uses (the same bits on every platform).
//!
//! # Conventions
//! SI units throughout (rad, m, s, N.m). The dynamics use Pinocchio's names: `q`, `v`,
//! `a` for the physical joint angles, speeds and accelerations, `tau` for joint torques.
//! The **controller angles** J1..J6 of the teach pendant differ from the physical ones in
//! J3 (the J3 note, `robot/joints.rs`): functions that take or return them say so in their name
//! ([`robot::controller_to_physical`], [`robot::tcp_pose_from_controller`]); the
//! controller in [`control`] works on controller angles throughout (named `angle`,
//! `speed`), as the FMUs' variables do. See [`robot`].
//!
//! # Examples
//! The TCP for the joint angles of the paper's Table 2 (controller angles, as set on the
//! teach pendant; the pendant read X, Y, Z = 24.980, 204.608, 1017.843 mm):
//! ```
//! use am100ib::robot::{tcp_pose_from_controller, RobotParams, Vec6};
//!
//! let j = Vec6::new(60.0, -35.0, 40.0, 55.0, 80.0, -45.0).map(f64::to_radians);
//! let tcp = tcp_pose_from_controller(&RobotParams::default(), &j);
//! let mm = tcp.position * 1000.0;
//! assert!((mm - am100ib::robot::Vec3::new(24.980, 204.608, 1017.843)).norm() < 1e-3);
//! ```
//!
//! Inverse and forward dynamics (physical angles), each the inverse of the other:
//! ```
//! use am100ib::robot::{forward_dynamics, inverse_dynamics, DynamicModel, RobotParams, Vec6};
//!
//! let model = DynamicModel::new(&RobotParams::default());
//! let q = Vec6::new(0.1, -0.3, 0.2, 0.0, 0.5, 0.0);
//! let v = Vec6::new(0.2, 0.1, -0.1, 0.3, 0.0, 0.1);
//! let a = Vec6::new(1.0, -0.5, 0.3, 0.0, 0.2, 0.1);
//! let tau = inverse_dynamics(&model, &q, &v, &a); // N.m on the physical axes
//! let back = forward_dynamics(&model, &q, &v, &tau).expect("the mass matrix is positive definite");
//! assert!((back - a).norm() < 1e-9);
//! ```
//!
//! The URDF of a parameter set (links with their inertias, six revolute joints with their
//! limits, transmissions with the gear ratios), e.g. for Pinocchio or a viewer:
//! ```
//! use am100ib::robot::{urdf, RobotParams};
//!
//! let text = urdf::to_urdf(&RobotParams::default());
//! let robot = urdf::parse_urdf(&text)?;
//! assert_eq!(robot.joints.iter().filter(|j| j.kind == "revolute").count(), 6);
//! # Ok::<(), urdf::UrdfError>(())
//! ```
//!
//! Two seconds of the robot released at rest with no motor torque, integrated with RK4:
//! ```
//! use am100ib::robot::{MotorInputs, RobotParams, RobotSystem, Vec6};
//! use am100ib::sim::{advance, State};
//!
//! let system = RobotSystem::new(RobotParams::default());
//! let mut state = State::at_rest(Vec6::zeros(), Vec6::zeros());
//! advance(&system, &mut state, 0.0, 2.0, 1e-3, &MotorInputs::ZERO).expect("no divergence");
//! assert_ne!(state.q, Vec6::zeros(), "the arm sagged under gravity");
//! ```
pub mod control;
pub mod cpu;
pub mod math;
pub mod robot;
pub mod sim;

/// The linear algebra of the API (`Vector6`, `Matrix3` ...), re-exported so that a user's
/// nalgebra is the same version.
pub use nalgebra;
