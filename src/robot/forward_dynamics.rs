//! Forward dynamics of the arm with its drive train: mass matrix plus Cholesky.
//!
//! `(M(q) + diag(N^2 Jm)) qdd = tau - (C(q, qd) qd + g(q))`, where the bias
//! `C qd + g` is the inverse dynamics at zero acceleration and `M` comes from the
//! composite rigid body algorithm. For six joints the dense 6x6 Cholesky is cheap
//! and exact to rounding; the articulated-body algorithm would avoid forming `M`
//! but saves nothing measurable at this size (see the benchmark `dynamics`).

use super::crba::mass_matrix;
use super::dynamics::DynamicModel;
use super::rnea::rnea;
use super::{Mat6, Vec6};

/// Physical joint accelerations (rad/s2) under generalized joint torques `tau`
/// (N.m on the physical axes: drive torque through the gear plus any stop torque),
/// with the reflected rotor inertia on the diagonal. `None` when the inertia matrix
/// is not positive definite (a parameter set without inertia on some joint).
pub fn forward_dynamics(model: &DynamicModel, theta: &Vec6, theta_dot: &Vec6, tau: &Vec6) -> Option<Vec6> {
    let rot = model.rotations(theta);
    let bias = rnea(model, &rot, theta_dot, &Vec6::zeros(), &model.gravity);
    let inertia = mass_matrix(model, &rot) + Mat6::from_diagonal(&model.armature);
    let chol = inertia.cholesky()?;
    Some(chol.solve(&(tau - bias)))
}

/// Generalized joint torques (N.m) that give accelerations `qdd`: the arm's inverse
/// dynamics plus the reflected rotor inertia. The inverse of [`forward_dynamics`].
pub fn inverse_dynamics(model: &DynamicModel, theta: &Vec6, theta_dot: &Vec6, qdd: &Vec6) -> Vec6 {
    let rot = model.rotations(theta);
    rnea(model, &rot, theta_dot, qdd, &model.gravity) + model.armature.component_mul(qdd)
}
