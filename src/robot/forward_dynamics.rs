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
    cholesky_solve(inertia, tau - bias)
}

/// Solves `a x = b` for a symmetric positive definite 6x6 `a` by an in-place Cholesky
/// factorization `a = L L^T` (lower triangle only). `None` if `a` is not positive
/// definite. Written out for the fixed size: nalgebra's generic decomposition costs
/// about three times as much here (see the benchmark).
#[inline]
pub fn cholesky_solve(a: Mat6, b: Vec6) -> Option<Vec6> {
    const N: usize = 6;
    // Plain arrays with constant bounds: the loops unroll and lose their bounds checks.
    let mut l = [[0.0f64; N]; N];
    for (i, row) in l.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate().take(i + 1) {
            *v = a[(i, j)];
        }
    }
    for j in 0..N {
        let mut d = l[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        let d = d.sqrt();
        l[j][j] = d;
        let inv = 1.0 / d;
        for i in (j + 1)..N {
            let mut v = l[i][j];
            for k in 0..j {
                v -= l[i][k] * l[j][k];
            }
            l[i][j] = v * inv;
        }
    }
    // L y = b, then L^T x = y.
    let mut x = [0.0f64; N];
    for i in 0..N {
        let mut v = b[i];
        for k in 0..i {
            v -= l[i][k] * x[k];
        }
        x[i] = v / l[i][i];
    }
    for i in (0..N).rev() {
        let mut v = x[i];
        for k in (i + 1)..N {
            v -= l[k][i] * x[k];
        }
        x[i] = v / l[i][i];
    }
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
