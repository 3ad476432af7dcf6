//! The dynamics as a linear function of the inertial and drive parameters: the regressor
//! `tau = Y(q, v, a) p` of the motor torques, and the base (identifiable) parameters.
//!
//! `q, v, a` are physical joint angles, speeds and accelerations (rad, rad/s, rad/s2; the
//! J3 note, `robot/joints.rs`), `tau` the driving torques on the six motor shafts (N.m), the FMU's
//! `drive[i].torque` as delivered (= `motor[i].current * Kt`). Solving the equation of
//! motion of [`RobotSystem`](super::RobotSystem) for the driving torque (no hard stop, no friction input):
//!
//! `tau_i = (RNEA(q, v, a)_i + N_i^2 Jm_i a_i) / N_i + Fv_i N_i v_i + Fc_i tanh(N_i v_i / vs_i)`
//!
//! which is linear in the [`N_PARAMETERS`] standard parameters `p` ([`standard_parameters`]):
//! - per link `j` (link 6 with the payload merged, as [`DynamicModel`] has it), the ten
//!   inertial parameters about the link frame's origin, in the link frame, in Pinocchio's
//!   order (`Inertia::toDynamicParameters`): `m, m cx, m cy, m cz, Ixx, Ixy, Iyy, Ixz, Iyz,
//!   Izz`, the inertia taken about the origin (`I_c + m (|c|^2 1 - c c^T)`);
//! - per drive `i`: rotor inertia `Jm`, viscous `Fv` and Coulomb friction `Fc` on the motor
//!   shaft ([`super::drive::internal_friction`]).
//!
//! The geometry (joint origins, axes), gravity, the gear ratios `N` and the Coulomb
//! smoothing speeds `vs` are known constants of `Y`, taken from the [`RobotParams`] given.
//!
//! # Algorithm
//! The forward pass of the RNEA ([`rnea`](super::algorithms::rnea)) gives each link's angular velocity `w`,
//! angular acceleration `wd` and origin acceleration `vd` (gravity as an upward
//! acceleration of the base) in its own frame. A link's force and moment about its origin
//! are linear in its own ten parameters: `f = m vd + (wd x + w x w x) h`,
//! `n = h x vd + I wd + w x I w` (`h = m c`); each of the ten columns is a wrench that the
//! backward pass carries down to every joint below, the joint's torque being the moment
//! about its axis. Dense 3x3 algebra throughout: the regressor is for identification, off
//! the FMU's hot path.
//!
//! # Base parameters
//! Not every standard parameter changes the torques (link 1's mass does not: its frame
//! never moves), and some change them only in fixed combinations (link 1's `Izz` and
//! `N1^2 Jm1` act on the same joint in the same way). [`BaseParameters::new`] finds, by a
//! QR decomposition (Householder, no pivoting) of the regressor stacked over
//! [`BASE_SAMPLES`] states spread over the joint ranges, which columns are independent of
//! the columns before them, in the order of `p`; every other column is a fixed linear
//! combination of those (`Y_d = Y_b beta`, geometric constants: lengths, gear ratios), so
//! the base parameters are `p_b + beta p_d`. A column is dependent when the part of it
//! outside the span of the columns before it, `|R_jj|`, is below [`BASE_TOLERANCE`] times
//! its norm: rounding leaves 1e-15, an independent column of this robot keeps more than
//! 1e-4 (a unit test measures both). The order of `p` makes the parent's parameters the
//! ones kept, so a dependent parameter regroups into its parent's, as in the symbolic
//! regrouping of Khalil and Dombre.

use super::joints::JOINT_AXES;
use super::params::RobotParams;
use super::{DynamicModel, Mat3, Vec3, Vec6, N_JOINTS};
use nalgebra::{DMatrix, DVector, SMatrix, SVector};

/// Inertial parameters per link.
pub const LINK_PARAMETERS: usize = 10;
/// Drive parameters per axis: rotor inertia, viscous and Coulomb friction.
pub const DRIVE_PARAMETERS: usize = 3;
/// All standard parameters: six links and six drives.
pub const N_PARAMETERS: usize = N_JOINTS * (LINK_PARAMETERS + DRIVE_PARAMETERS);
/// Index in `p` of the first drive parameter.
pub const FIRST_DRIVE_PARAMETER: usize = N_JOINTS * LINK_PARAMETERS;

/// The regressor of the motor torques: 6 rows, [`N_PARAMETERS`] columns.
pub type Regressor = SMatrix<f64, N_JOINTS, N_PARAMETERS>;
/// The regressor of the joint torques on the link parameters alone.
pub type LinkRegressor = SMatrix<f64, N_JOINTS, { N_JOINTS * LINK_PARAMETERS }>;
/// A standard parameter vector.
pub type Parameters = SVector<f64, N_PARAMETERS>;

/// Names of the ten inertial parameters of a link, in the order of `p`.
pub const LINK_PARAMETER_NAMES: [&str; LINK_PARAMETERS] =
    ["m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"];
/// Names of the drive parameters (the FMU's parameter names `drive[i].*`).
pub const DRIVE_PARAMETER_NAMES: [&str; DRIVE_PARAMETERS] = ["rotorInertia", "viscous", "coulomb"];

/// Relative size of `|R_jj|` below which a column is dependent (module documentation).
pub const BASE_TOLERANCE: f64 = 1e-8;
/// States stacked for the base parameters: 100 states give 600 rows for 78 columns.
pub const BASE_SAMPLES: usize = 100;

/// Name of standard parameter `k`: `link[j].m` .. `link[j].Izz` (about the link origin),
/// `drive[i].rotorInertia`, `drive[i].viscous`, `drive[i].coulomb` (numbered from 1).
pub fn parameter_name(k: usize) -> String {
    if k < FIRST_DRIVE_PARAMETER {
        format!("link[{}].{}", k / LINK_PARAMETERS + 1, LINK_PARAMETER_NAMES[k % LINK_PARAMETERS])
    } else {
        let d = k - FIRST_DRIVE_PARAMETER;
        format!("drive[{}].{}", d / DRIVE_PARAMETERS + 1, DRIVE_PARAMETER_NAMES[d % DRIVE_PARAMETERS])
    }
}

/// The standard parameters of `params` (payload merged into link 6).
pub fn standard_parameters(params: &RobotParams) -> Parameters {
    let model = DynamicModel::new(params);
    let mut p = Parameters::zeros();
    for (j, b) in model.bodies.iter().enumerate() {
        let i = &b.inertia;
        let h = &b.first_moment;
        let values = [b.mass, h.x, h.y, h.z, i[(0, 0)], i[(0, 1)], i[(1, 1)], i[(0, 2)], i[(1, 2)], i[(2, 2)]];
        p.fixed_rows_mut::<LINK_PARAMETERS>(j * LINK_PARAMETERS).copy_from_slice(&values);
    }
    for (i, d) in params.drives.iter().enumerate() {
        let values = [d.rotor_inertia, d.viscous, d.coulomb];
        p.fixed_rows_mut::<DRIVE_PARAMETERS>(FIRST_DRIVE_PARAMETER + i * DRIVE_PARAMETERS).copy_from_slice(&values);
    }
    p
}

/// `L(u)` with `I u = L(u) [Ixx, Ixy, Iyy, Ixz, Iyz, Izz]` for a symmetric `I`.
fn inertia_action(u: &Vec3) -> SMatrix<f64, 3, 6> {
    SMatrix::<f64, 3, 6>::from_row_slice(&[
        u.x, u.y, 0.0, u.z, 0.0, 0.0, //
        0.0, u.x, u.y, 0.0, u.z, 0.0, //
        0.0, 0.0, 0.0, u.x, u.y, u.z,
    ])
}

/// Torques on the six physical joint axes (N.m) as a linear function of the link
/// parameters: `rnea(q, v, a) = Y_link p_link` (the first 60 entries of `p`), rotors and
/// friction excluded; `gravity` in WORLD (m/s2).
pub fn link_regressor(params: &RobotParams, q: &Vec6, v: &Vec6, a: &Vec6, gravity: &Vec3) -> LinkRegressor {
    let rotation: [Mat3; N_JOINTS] = std::array::from_fn(|i| JOINT_AXES[i].rotation(q[i]));
    let offsets = &params.joint_origins;
    // Forward pass: velocities and accelerations of each link in its own frame.
    let (mut w, mut wd, mut vd) = (Vec3::zeros(), Vec3::zeros(), -gravity);
    let mut wrench_of_unit_parameters = [SMatrix::<f64, 6, LINK_PARAMETERS>::zeros(); N_JOINTS];
    for i in 0..N_JOINTS {
        let z = JOINT_AXES[i].unit_vector();
        let rt = rotation[i].transpose();
        if i > 0 {
            vd += wd.cross(&offsets[i]) + w.cross(&w.cross(&offsets[i]));
        }
        vd = rt * vd;
        let w_parent = rt * w;
        w = w_parent + z * v[i];
        wd = rt * wd + w_parent.cross(&(z * v[i])) + z * a[i];
        // Force (rows 0-2) and moment about the origin (rows 3-5) per unit parameter.
        let block = &mut wrench_of_unit_parameters[i];
        block.fixed_view_mut::<3, 1>(0, 0).copy_from(&vd);
        block.fixed_view_mut::<3, 3>(0, 1).copy_from(&(wd.cross_matrix() + w.cross_matrix() * w.cross_matrix()));
        block.fixed_view_mut::<3, 3>(3, 1).copy_from(&(-vd.cross_matrix()));
        block.fixed_view_mut::<3, 6>(3, 4).copy_from(&(inertia_action(&wd) + w.cross_matrix() * inertia_action(&w)));
    }
    // Backward pass: each link's columns carried down to every joint below it.
    let mut y = LinkRegressor::zeros();
    for (j, block) in wrench_of_unit_parameters.iter().enumerate() {
        let mut wrench = *block;
        for i in (0..=j).rev() {
            let (k, sign) = (JOINT_AXES[i].index(), JOINT_AXES[i].sign);
            for c in 0..LINK_PARAMETERS {
                y[(i, j * LINK_PARAMETERS + c)] = sign * wrench[(3 + k, c)];
            }
            if i > 0 {
                // To the parent's frame: f' = R f, n' = R n + p x (R f).
                let (r, p) = (&rotation[i], &offsets[i]);
                let force = r * wrench.fixed_view::<3, LINK_PARAMETERS>(0, 0);
                let moment = r * wrench.fixed_view::<3, LINK_PARAMETERS>(3, 0) + p.cross_matrix() * force;
                wrench.fixed_view_mut::<3, LINK_PARAMETERS>(0, 0).copy_from(&force);
                wrench.fixed_view_mut::<3, LINK_PARAMETERS>(3, 0).copy_from(&moment);
            }
        }
    }
    y
}

/// The regressor of the driving torques on the motor shafts (module documentation):
/// `tau = Y(q, v, a) p` with `p` the standard parameters; physical `q, v, a`.
pub fn regressor(params: &RobotParams, q: &Vec6, v: &Vec6, a: &Vec6) -> Regressor {
    let links = link_regressor(params, q, v, a, &params.gravity);
    let mut y = Regressor::zeros();
    for i in 0..N_JOINTS {
        let d = &params.drives[i];
        let motor_speed = d.ratio * v[i];
        for c in 0..FIRST_DRIVE_PARAMETER {
            y[(i, c)] = links[(i, c)] / d.ratio;
        }
        let first = FIRST_DRIVE_PARAMETER + i * DRIVE_PARAMETERS;
        y[(i, first)] = d.ratio * a[i];
        y[(i, first + 1)] = motor_speed;
        y[(i, first + 2)] = (motor_speed / d.coulomb_speed).tanh();
    }
    y
}

/// States spread over the joint ranges for [`BaseParameters::new`]: physical angles within
/// the limits, speeds within the maximum speeds, accelerations within +-10 rad/s2, from a
/// Weyl sequence (the fractional parts of `k sqrt(prime)`, one prime per coordinate), so
/// that they are deterministic and fill the ranges evenly.
pub fn spread_states(params: &RobotParams, n: usize) -> Vec<(Vec6, Vec6, Vec6)> {
    const PRIMES: [f64; 18] = [2., 3., 5., 7., 11., 13., 17., 19., 23., 29., 31., 37., 41., 43., 47., 53., 59., 61.];
    let fraction = |k: usize, d: usize| ((k + 1) as f64 * PRIMES[d].sqrt()).fract();
    (0..n)
        .map(|k| {
            let controller = Vec6::from_fn(|i, _| {
                let l = &params.limits[i];
                l.lower + (l.upper - l.lower) * fraction(k, i)
            });
            let q = super::joints::controller_to_physical(&controller);
            let v = Vec6::from_fn(|i, _| params.limits[i].max_speed * (2.0 * fraction(k, 6 + i) - 1.0));
            let a = Vec6::from_fn(|i, _| 10.0 * (2.0 * fraction(k, 12 + i) - 1.0));
            (q, v, a)
        })
        .collect()
}

/// The base parameters of a robot: which standard parameters are kept, and how the others
/// regroup into them (module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct BaseParameters {
    /// Indices in `p` of the kept (independent) parameters, ascending.
    pub independent: Vec<usize>,
    /// Indices in `p` of the others, ascending.
    pub dependent: Vec<usize>,
    /// `Y_dependent = Y_independent beta` (independent x dependent).
    pub beta: DMatrix<f64>,
    /// `|R_jj| / |Y_j|` of each column: the part of it the columns before it do not explain.
    pub relative_diagonal: Vec<f64>,
}

impl BaseParameters {
    /// The base parameters of the geometry, gravity, ratios and Coulomb speeds of `params`.
    pub fn new(params: &RobotParams) -> BaseParameters {
        let states = spread_states(params, BASE_SAMPLES);
        let mut w = DMatrix::<f64>::zeros(N_JOINTS * states.len(), N_PARAMETERS);
        for (s, (q, v, a)) in states.iter().enumerate() {
            w.view_mut((N_JOINTS * s, 0), (N_JOINTS, N_PARAMETERS)).copy_from(&regressor(params, q, v, a));
        }
        let largest = w.column_iter().map(|c| c.norm()).fold(0.0, f64::max);
        let r = w.clone().qr().unpack_r();
        let relative_diagonal: Vec<f64> = (0..N_PARAMETERS)
            .map(|j| {
                let norm = w.column(j).norm();
                // A column that is zero but for rounding (1e-12 of the largest) is zero.
                if norm <= 1e-12 * largest {
                    0.0
                } else {
                    r[(j, j)].abs() / norm
                }
            })
            .collect();
        let (independent, dependent): (Vec<usize>, Vec<usize>) =
            (0..N_PARAMETERS).partition(|&j| relative_diagonal[j] > BASE_TOLERANCE);
        let w_b = w.select_columns(&independent);
        let w_d = w.select_columns(&dependent);
        let beta = w_b.svd(true, true).solve(&w_d, 0.0).expect("the SVD was computed with both U and V");
        BaseParameters { independent, dependent, beta, relative_diagonal }
    }

    /// Number of base parameters.
    pub fn len(&self) -> usize {
        self.independent.len()
    }

    /// Whether there is no base parameter.
    pub fn is_empty(&self) -> bool {
        self.independent.is_empty()
    }

    /// The base parameters of standard parameters `p`: `p_b + beta p_d`.
    pub fn of(&self, p: &Parameters) -> DVector<f64> {
        let p_b = DVector::from_iterator(self.len(), self.independent.iter().map(|&k| p[k]));
        let p_d = DVector::from_iterator(self.dependent.len(), self.dependent.iter().map(|&k| p[k]));
        p_b + &self.beta * p_d
    }

    /// The columns of `y` that multiply the base parameters: `Y p = Y_b (p_b + beta p_d)`.
    pub fn columns(&self, y: &Regressor) -> DMatrix<f64> {
        DMatrix::from_fn(N_JOINTS, self.len(), |r, c| y[(r, self.independent[c])])
    }

    /// Each base parameter as the sum it stands for, e.g. `link[1].Izz + 25600 drive[1].rotorInertia`
    /// (coefficients below 1e-10 of the largest left out, the others to 6 significant digits).
    pub fn expressions(&self) -> Vec<String> {
        let scale = self.beta.iter().fold(1.0f64, |m, b| m.max(b.abs()));
        (0..self.len())
            .map(|b| {
                let mut text = parameter_name(self.independent[b]);
                for (d, &k) in self.dependent.iter().enumerate() {
                    let c = self.beta[(b, d)];
                    if c.abs() > 1e-10 * scale {
                        let sign = if c < 0.0 { "-" } else { "+" };
                        text += &format!(" {sign} {} {}", format_coefficient(c.abs()), parameter_name(k));
                    }
                }
                text
            })
            .collect()
    }
}

/// `c` to 6 significant digits, without trailing zeros.
fn format_coefficient(c: f64) -> String {
    let text = format!("{:.*}", (5 - c.log10().floor() as i32).max(0) as usize, c);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::drive::internal_friction;
    use crate::robot::forward_dynamics::inverse_dynamics;
    use crate::robot::test_support::pseudo_random_vec6;

    /// The driving torques that the model needs for `q, v, a`: its inverse dynamics
    /// through the gears plus the friction on the motor shafts.
    fn motor_torques(params: &RobotParams, q: &Vec6, v: &Vec6, a: &Vec6) -> Vec6 {
        let at_joint = inverse_dynamics(&DynamicModel::new(params), q, v, a);
        Vec6::from_fn(|i, _| {
            let d = &params.drives[i];
            at_joint[i] / d.ratio + internal_friction(d, d.ratio * v[i])
        })
    }

    /// Angles and speeds within +-3 (rad, rad/s), accelerations within +-20 rad/s2.
    fn random_state(seed: &mut u64) -> (Vec6, Vec6, Vec6) {
        (pseudo_random_vec6(seed, 3.0), pseudo_random_vec6(seed, 3.0), pseudo_random_vec6(seed, 20.0))
    }

    fn relative_error(got: &Vec6, want: &Vec6) -> f64 {
        (got - want).amax() / want.amax()
    }

    /// A parameter set unlike the defaults in every number: products of inertia, centres of
    /// mass off the xz-plane (the dense structure), a payload, other friction.
    fn unusual_params() -> RobotParams {
        let mut p = RobotParams::default();
        let mut seed = 99u64;
        for l in p.links.iter_mut() {
            let r = pseudo_random_vec6(&mut seed, 1.0);
            l.mass *= 1.0 + 0.3 * r[0];
            l.com += Vec3::new(r[1], r[2], r[3]) * 0.05;
            l.inertia.xy = 0.01 * r[4];
            l.inertia.yz = 0.01 * r[5];
            l.inertia.xx += 0.03;
            l.inertia.yy += 0.03;
            l.inertia.zz += 0.03;
        }
        p.payload.mass = 4.0;
        p.payload.com = Vec3::new(0.02, -0.01, 0.1);
        p.payload.inertia = crate::robot::params::Inertia::solid_box(4.0, [0.1, 0.12, 0.15]);
        for d in p.drives.iter_mut() {
            let r = pseudo_random_vec6(&mut seed, 1.0);
            d.viscous *= 1.5 + r[0];
            d.coulomb *= 1.5 + r[1];
            d.rotor_inertia *= 1.0 + 0.5 * r[2];
            d.coulomb_speed *= 1.0 + 0.5 * r[3];
        }
        p
    }

    #[test]
    fn y_times_p_is_the_inverse_dynamics_through_the_drive_train() {
        let mut seed = 12u64;
        for params in [RobotParams::default(), unusual_params()] {
            let p = standard_parameters(&params);
            let mut worst = 0.0f64;
            for _ in 0..200 {
                let (q, v, a) = random_state(&mut seed);
                let want = motor_torques(&params, &q, &v, &a);
                let got = regressor(&params, &q, &v, &a) * p;
                worst = worst.max(relative_error(&got, &want));
            }
            assert!(worst < 1e-12, "largest relative error {worst:e}");
        }
    }

    #[test]
    fn the_link_part_is_the_rnea_and_zero_gravity_removes_the_gravity_columns() {
        let params = unusual_params();
        let model = DynamicModel::new(&params);
        let p = standard_parameters(&params);
        let p_links = p.fixed_rows::<FIRST_DRIVE_PARAMETER>(0).into_owned();
        let mut seed = 5u64;
        for _ in 0..50 {
            let (q, v, a) = (pseudo_random_vec6(&mut seed, 3.0), pseudo_random_vec6(&mut seed, 3.0), Vec6::zeros());
            let rot = model.rotations(&q);
            for g in [params.gravity, Vec3::zeros()] {
                let want = crate::robot::rnea::rnea(&model, &rot, &v, &a, &g);
                let got = link_regressor(&params, &q, &v, &a, &g) * p_links;
                assert!((got - want).amax() < 1e-12 * want.amax().max(1.0), "{got} {want}");
            }
        }
        // At rest and without gravity nothing moves and nothing is needed.
        let at_rest = link_regressor(
            &params,
            &Vec6::new(0.3, 0.2, 0.1, 0.0, 0.5, 0.4),
            &Vec6::zeros(),
            &Vec6::zeros(),
            &Vec3::zeros(),
        );
        assert_eq!(at_rest.amax(), 0.0);
    }

    #[test]
    fn the_friction_columns_oppose_the_motor_speed() {
        let params = RobotParams::default();
        let y = regressor(&params, &Vec6::zeros(), &Vec6::repeat(0.5), &Vec6::zeros());
        for i in 0..N_JOINTS {
            let first = FIRST_DRIVE_PARAMETER + i * DRIVE_PARAMETERS;
            // A positive speed needs more driving torque: viscous and Coulomb columns > 0.
            assert!(y[(i, first + 1)] > 0.0 && y[(i, first + 2)] > 0.0);
            assert_eq!(y[(i, first)], 0.0, "no acceleration, no rotor torque");
        }
        assert_eq!(parameter_name(FIRST_DRIVE_PARAMETER + 4), "drive[2].viscous");
        assert_eq!(parameter_name(19), "link[2].Izz");
    }

    #[test]
    fn the_base_parameters_reproduce_every_torque_and_regroup_into_the_parents() {
        let params = RobotParams::default();
        let base = BaseParameters::new(&params);
        let expressions = base.expressions();
        for e in &expressions {
            eprintln!("{e}");
        }
        eprintln!("{} base parameters", base.len());
        // The tolerance sits in a wide gap: dependent columns are rounding, independent ones are not.
        let largest_dependent = base.dependent.iter().map(|&k| base.relative_diagonal[k]).fold(0.0, f64::max);
        let smallest_independent = base.independent.iter().map(|&k| base.relative_diagonal[k]).fold(1.0, f64::min);
        eprintln!("largest dependent {largest_dependent:e}, smallest independent {smallest_independent:e}");
        assert!(largest_dependent < 1e-13 && smallest_independent > 1e-4);
        // Link 1 turns about the fixed z axis only: Izz1 with the reflected rotor inertia of J1.
        let izz1 = expressions.iter().find(|e| e.starts_with("link[1].Izz")).unwrap();
        assert!(izz1.contains("+ 25600 drive[1].rotorInertia"), "{izz1}");
        assert!(!base.independent.contains(&0), "link 1's mass does not act");
        // J2's rotor inertia acts as link 2's Iyy does (only J2 sees either); J3's does not,
        // since link 3's Iyy acts on J2 too (parallel axes).
        let iyy2 = expressions.iter().find(|e| e.starts_with("link[2].Iyy")).unwrap();
        assert!(iyy2.contains("+ 22500 drive[2].rotorInertia"), "{iyy2}");
        assert!(base.independent.contains(&(FIRST_DRIVE_PARAMETER + 2 * DRIVE_PARAMETERS)));
        // 36 inertial (the textbook count for a 6R arm of this kind), Jm3..Jm6 and 12 friction.
        assert_eq!(base.len(), 52);
        // Every friction parameter is its own base parameter.
        for i in 0..N_JOINTS {
            for f in [1, 2] {
                assert!(base.independent.contains(&(FIRST_DRIVE_PARAMETER + i * DRIVE_PARAMETERS + f)));
            }
        }
        // At other states and with other parameters, the base set gives the same torques.
        let mut seed = 3u64;
        for p in [standard_parameters(&params), standard_parameters(&unusual_params())] {
            let p_base = base.of(&p);
            for _ in 0..100 {
                let (q, v, a) = random_state(&mut seed);
                let y = regressor(&params, &q, &v, &a);
                let full = y * p;
                let reduced = base.columns(&y) * &p_base;
                assert!((full - Vec6::from_iterator(reduced.iter().copied())).amax() < 1e-9 * full.amax());
            }
        }
    }

    /// `tests/data/regressor_reference.json`, with which the Python tests check the numpy
    /// re-implementation of `tools/identify` and Pinocchio's regressor against this one.
    const REFERENCE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data/regressor_reference.json");

    fn reference_json() -> String {
        let params = RobotParams::default();
        let list = |v: &mut dyn Iterator<Item = f64>| v.map(|x| format!("{x:?}")).collect::<Vec<_>>().join(", ");
        let mut seed = 2024u64;
        let mut states = Vec::new();
        for _ in 0..8 {
            let (q, v, a) = random_state(&mut seed);
            let y = regressor(&params, &q, &v, &a);
            let rows: Vec<String> =
                (0..N_JOINTS).map(|r| format!("[{}]", list(&mut y.row(r).iter().copied()))).collect();
            states.push(format!(
                "    {{\"q\": [{}], \"v\": [{}], \"a\": [{}],\n     \"y\": [{}]}}",
                list(&mut q.iter().copied()),
                list(&mut v.iter().copied()),
                list(&mut a.iter().copied()),
                rows.join(",\n           ")
            ));
        }
        let base = BaseParameters::new(&params);
        let beta: Vec<String> = base.beta.row_iter().map(|r| format!("[{}]", list(&mut r.iter().copied()))).collect();
        format!(
            "{{\"about\": \"written by crates/am100ib/src/robot/regressor.rs (UPDATE_REGRESSOR_REFERENCE=1 cargo test -p am100ib --lib robot::regressor) for the default parameters\",\n \
             \"p\": [{}],\n \"independent\": [{}],\n \"beta\": [{}],\n \"states\": [\n{}\n]}}\n",
            list(&mut standard_parameters(&params).iter().copied()),
            base.independent.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(", "),
            beta.join(",\n  "),
            states.join(",\n")
        )
    }

    /// The numbers of a JSON text, in order.
    fn numbers(text: &str) -> Vec<f64> {
        text.split(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))
            .filter(|t| t.chars().any(|c| c.is_ascii_digit()))
            .map(|t| t.parse().unwrap())
            .collect()
    }

    #[test]
    fn the_reference_file_for_the_python_side_is_current() {
        let want = reference_json();
        if std::env::var_os("UPDATE_REGRESSOR_REFERENCE").is_some() {
            std::fs::write(REFERENCE, &want).unwrap();
        }
        let got = std::fs::read_to_string(REFERENCE).unwrap_or_default();
        let (a, b) = (numbers(&got), numbers(&want));
        let same = a.len() == b.len() && a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1.0));
        assert!(
            same,
            "{REFERENCE} is missing or stale (the regressor or the default parameters changed): \
             UPDATE_REGRESSOR_REFERENCE=1 cargo test -p am100ib --lib robot::regressor writes it anew; commit it"
        );
    }
}
