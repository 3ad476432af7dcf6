//! Forward dynamics of the arm with its drive train: mass matrix plus Cholesky.
//!
//! `(M(q) + diag(N^2 Jm)) qdd = tau - (C(q, qd) qd + g(q))`, where the bias
//! `C qd + g` is the inverse dynamics at zero acceleration and `M` comes from the
//! composite rigid body algorithm. For six joints the dense 6x6 Cholesky is cheap
//! (about a tenth of the call) and exact to rounding. Pinocchio 4.1's `aba` takes 3.5 us
//! on the same URDF under load on the CI machine (`benches/pinocchio/`).
//!
//! # CRBA + Cholesky against our own articulated-body algorithm (chosen by measurement)
//! [`super::aba`] is Featherstone's ABA written for this chain (coordinate-axis motion
//! subspaces, closed-form axis rotations, 3x3 blocks of the articulated inertias,
//! velocity products moved into the bias forces); it agrees with
//! [`forward_dynamics_crba`] to 1e-12 relative (`tests/dynamics_laws.rs`) but is slower
//! here, so [`forward_dynamics`] stays on the CRBA path. Measured on an idle machine, same build settings:
//! - callgrind (`examples/profile_dynamics.rs`, 40 000 evaluations): 209.97 M
//!   instructions in all (5249 per evaluation) with the CRBA path, 248.01 M (6200 per
//!   evaluation, +951) with the ABA in its place;
//! - criterion (`benches/dynamics.rs`): `forward_dynamics_crba` 0.67-0.69 us, `aba`
//!   0.77-0.82 us; with the ABA in the hot path `system_evaluate` went 0.88 -> 0.94 us
//!   and `rk4_step` 3.72 -> 3.80 us.
//!
//! The likely reason: five 6x6 congruences `X^T I^a X` of the articulated inertias (21 numbers each, the
//! armature keeps `I^a S != 0`) cost more than the CRBA's composite rigid bodies
//! (10 numbers each) plus the 6x6 factorization.

use super::crba::mass_matrix;
use super::dynamics::DynamicModel;
use super::rnea::rnea;
use super::unroll::unroll;
use super::{Mat6, Vec6};

/// Physical joint accelerations (rad/s2) under generalized joint torques `tau`
/// (N.m on the physical axes: drive torque through the gear plus any stop torque),
/// with the reflected rotor inertia on the diagonal. `None` when the inertia matrix
/// is not positive definite (a parameter set without inertia on some joint).
pub fn forward_dynamics(model: &DynamicModel, theta: &Vec6, theta_dot: &Vec6, tau: &Vec6) -> Option<Vec6> {
    forward_dynamics_crba(model, theta, theta_dot, tau)
}

/// [`forward_dynamics`] by the mass matrix (CRBA), the RNEA bias and a Cholesky solve.
pub fn forward_dynamics_crba(model: &DynamicModel, theta: &Vec6, theta_dot: &Vec6, tau: &Vec6) -> Option<Vec6> {
    let rot = model.rotations(theta);
    let bias = rnea(model, &rot, theta_dot, &Vec6::zeros(), &model.gravity);
    let inertia = mass_matrix(model, &rot) + Mat6::from_diagonal(&model.armature);
    cholesky_solve(inertia, tau - bias)
}

/// Solves `a x = b` for a symmetric positive definite 6x6 `a` by an in-place Cholesky
/// factorization `a = L L^T` (lower triangle only). `None` if `a` is not positive
/// definite. Written out for the fixed size: nalgebra's generic decomposition costs
/// about three times as much here (see the benchmark).
#[inline]
pub fn cholesky_solve(a: Mat6, b: Vec6) -> Option<Vec6> {
    const N: usize = 6;
    // Plain arrays, every loop written out by `unroll!` (LLVM kept the triangular loops
    // as loops): 4788 -> 4559 instructions per forward dynamics with callgrind.
    let mut l = [[0.0f64; N]; N];
    unroll!(i in [0, 1, 2, 3, 4, 5] {
        unroll!(j in [0, 1, 2, 3, 4, 5] {
            if j <= i {
                l[i][j] = a[(i, j)];
            }
        });
    });
    unroll!(j in [0, 1, 2, 3, 4, 5] {
        let mut d = l[j][j];
        unroll!(k in [0, 1, 2, 3, 4] {
            if k < j {
                d -= l[j][k] * l[j][k];
            }
        });
        if d.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        let d = d.sqrt();
        l[j][j] = d;
        let inv = 1.0 / d;
        unroll!(i in [1, 2, 3, 4, 5] {
            if i > j {
                let mut v = l[i][j];
                unroll!(k in [0, 1, 2, 3, 4] {
                    if k < j {
                        v -= l[i][k] * l[j][k];
                    }
                });
                l[i][j] = v * inv;
            }
        });
    });
    // L y = b, then L^T x = y.
    let mut x = [0.0f64; N];
    unroll!(i in [0, 1, 2, 3, 4, 5] {
        let mut v = b[i];
        unroll!(k in [0, 1, 2, 3, 4] {
            if k < i {
                v -= l[i][k] * x[k];
            }
        });
        x[i] = v / l[i][i];
    });
    unroll!(i in [5, 4, 3, 2, 1, 0] {
        let mut v = x[i];
        unroll!(k in [1, 2, 3, 4, 5] {
            if k > i {
                v -= l[k][i] * x[k];
            }
        });
        x[i] = v / l[i][i];
    });
    Some(Vec6::from(x))
}

/// Generalized joint torques (N.m) that give accelerations `qdd`: the arm's inverse
/// dynamics plus the reflected rotor inertia. The inverse of [`forward_dynamics`].
pub fn inverse_dynamics(model: &DynamicModel, theta: &Vec6, theta_dot: &Vec6, qdd: &Vec6) -> Vec6 {
    let rot = model.rotations(theta);
    rnea(model, &rot, theta_dot, qdd, &model.gravity) + model.armature.component_mul(qdd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solve_matches_nalgebra_and_refuses_indefinite_matrices() {
        let b = Mat6::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 - 2.0);
        let a = b * b.transpose() + Mat6::identity();
        let rhs = Vec6::new(1.0, -2.0, 3.0, 0.5, -1.5, 2.5);
        let x = cholesky_solve(a, rhs).unwrap();
        let reference = a.cholesky().unwrap().solve(&rhs);
        assert!((x - reference).norm() < 1e-12 * reference.norm());
        let mut singular = a;
        singular[(3, 3)] = -1.0;
        assert!(cholesky_solve(singular, rhs).is_none());
        assert!(cholesky_solve(Mat6::from_element(f64::NAN), rhs).is_none());
    }
}
