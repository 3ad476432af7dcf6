//! Which numbers of the dynamic model are zero by the robot's construction, so that the
//! rigid-body algorithms can skip their products.
//!
//! In the AM100iB's link frames (all parallel to WORLD in the zero pose) every joint
//! origin lies on one coordinate axis of its parent's frame, every centre of mass lies
//! in the arm's xz-plane, and so each body's inertia about its frame origin has no xy or
//! yz product. Multiplying by those zeros is a third of the arithmetic of the RNEA and
//! the CRBA, and the compiler cannot drop it (`0 * x` is not 0 for an infinite or NaN
//! `x`). A [`Structure`] states the zeros as constants; the algorithms are generic over
//! it, and in their written-out loops each "may be nonzero" flag is a constant that
//! removes its product at compile time.
//!
//! Nothing is assumed of the parameters: [`DynamicModel::new`](super::DynamicModel::new)
//! checks which structure a parameter set has ([`StructureKind`]); one that breaks a
//! zero (a payload off the flange's xz-plane, a joint origin moved off its axis) runs
//! the [`Dense`] compilation, which multiplies everything. Both give the same numbers
//! for finite states (the skipped products are exact zeros, so at most the sign of an
//! exact zero differs; tests compare them).

use super::body::Body;
use super::{Mat3, Vec3, N_JOINTS};

/// For each joint, whether each component may be nonzero.
pub type Pattern = [[bool; 3]; N_JOINTS];

/// The zeros that a model is known to have.
pub trait Structure {
    /// Components (x, y, z) of each joint's origin in its parent's frame.
    const OFFSETS: Pattern;
    /// Components (x, y, z) of each body's first moment of mass.
    const FIRST_MOMENTS: Pattern;
    /// Products of inertia (xy, xz, yz) of each body about its frame origin.
    const PRODUCTS: Pattern;
}

/// No known zeros: every product is computed.
pub struct Dense;

impl Structure for Dense {
    const OFFSETS: Pattern = [[true; 3]; N_JOINTS];
    const FIRST_MOMENTS: Pattern = [[true; 3]; N_JOINTS];
    const PRODUCTS: Pattern = [[true; 3]; N_JOINTS];
}

/// The AM100iB's construction: joint origins on one axis each (J2 along x, J3 and J4
/// along z, J5 and J6 along x), centres of mass in the xz-plane. J1's origin may be
/// anywhere (a pedestal): the base does not move, so the algorithms never multiply by it.
pub struct Am100ib;

const X: [bool; 3] = [true, false, false];
const Z: [bool; 3] = [false, false, true];
const XZ: [bool; 3] = [true, false, true];
const ANY: [bool; 3] = [true, true, true];
/// Of the products (xy, xz, yz): xz only.
const XZ_PRODUCT: [bool; 3] = [false, true, false];

impl Structure for Am100ib {
    const OFFSETS: Pattern = [ANY, X, Z, Z, X, X];
    const FIRST_MOMENTS: Pattern = [XZ; N_JOINTS];
    const PRODUCTS: Pattern = [XZ_PRODUCT; N_JOINTS];
}

/// The structures that the algorithms are compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StructureKind {
    /// The AM100iB's known zeros ([`DynamicModel::new`](super::DynamicModel::new) chooses it when the numbers have them).
    Am100ib,
    /// No known zeros: right for any numbers.
    Dense,
}

impl StructureKind {
    /// The sparsest structure whose zeros `offsets` and `bodies` have (exactly).
    pub fn of(offsets: &[Vec3; N_JOINTS], bodies: &[Body; N_JOINTS]) -> StructureKind {
        if fits::<Am100ib>(offsets, bodies) {
            StructureKind::Am100ib
        } else {
            StructureKind::Dense
        }
    }
}

fn fits<S: Structure>(offsets: &[Vec3; N_JOINTS], bodies: &[Body; N_JOINTS]) -> bool {
    let zero_where_absent = |pattern: &[bool; 3], values: [f64; 3]| (0..3).all(|c| pattern[c] || values[c] == 0.0);
    (0..N_JOINTS).all(|i| {
        let b = &bodies[i];
        let products = [b.inertia[(0, 1)], b.inertia[(0, 2)], b.inertia[(1, 2)]];
        let symmetric = b.inertia == b.inertia.transpose();
        zero_where_absent(&S::OFFSETS[i], offsets[i].into())
            && zero_where_absent(&S::FIRST_MOMENTS[i], b.first_moment.into())
            && zero_where_absent(&S::PRODUCTS[i], products)
            && symmetric
    })
}

/// A 3-vector some of whose components are known to be zero (`None`), known at compile
/// time in the written-out loops: operations on it skip the products of those zeros.
/// With every component present it computes exactly what nalgebra's operations do, in
/// the same order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sparse3(pub [Option<f64>; 3]);

/// Arithmetic on terms that may be known zeros (`None`): a product with a known zero
/// is one; a sum or difference keeps whichever terms are there.
#[inline(always)]
pub(crate) fn product(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a * b),
        _ => None,
    }
}

#[inline(always)]
pub(crate) fn sum(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a + b),
        (a, None) => a,
        (None, b) => b,
    }
}

#[inline(always)]
pub(crate) fn difference(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a - b),
        (a, None) => a,
        (None, Some(b)) => Some(-b),
    }
}

impl Sparse3 {
    /// `v` with the components that `pattern` marks absent taken as zero.
    #[inline(always)]
    pub fn known(pattern: [bool; 3], v: &Vec3) -> Sparse3 {
        Sparse3([pattern[0].then_some(v.x), pattern[1].then_some(v.y), pattern[2].then_some(v.z)])
    }

    #[inline(always)]
    pub fn dense(v: &Vec3) -> Sparse3 {
        Sparse3([Some(v.x), Some(v.y), Some(v.z)])
    }

    /// `value` times the unit vector of component `k`.
    #[inline(always)]
    pub fn axis(k: usize, value: f64) -> Sparse3 {
        let mut c = [None; 3];
        c[k] = Some(value);
        Sparse3(c)
    }

    #[inline(always)]
    pub fn cross(&self, other: &Sparse3) -> Sparse3 {
        let ([ax, ay, az], [bx, by, bz]) = (self.0, other.0);
        Sparse3([
            difference(product(ay, bz), product(az, by)),
            difference(product(az, bx), product(ax, bz)),
            difference(product(ax, by), product(ay, bx)),
        ])
    }

    /// The dot product; `None` if every term is a known zero.
    #[inline(always)]
    pub fn dot(&self, other: &Sparse3) -> Option<f64> {
        let [x, y, z] = std::array::from_fn(|c| product(self.0[c], other.0[c]));
        sum(sum(x, y), z)
    }

    #[inline(always)]
    pub fn scaled(&self, factor: f64) -> Sparse3 {
        Sparse3(self.0.map(|c| c.map(|c| c * factor)))
    }

    /// `v + self`, component by component.
    #[inline(always)]
    pub fn added_to(&self, v: &Vec3) -> Vec3 {
        let add = |a: f64, b: Option<f64>| b.map_or(a, |b| a + b);
        Vec3::new(add(v.x, self.0[0]), add(v.y, self.0[1]), add(v.z, self.0[2]))
    }

    /// The vector, its absent components as zeros.
    #[inline(always)]
    pub fn to_vec3(self) -> Vec3 {
        Vec3::new(self.0[0].unwrap_or(0.0), self.0[1].unwrap_or(0.0), self.0[2].unwrap_or(0.0))
    }

    #[inline(always)]
    pub fn component(&self, k: usize) -> Option<f64> {
        self.0[k]
    }
}

/// `I v` for a symmetric `I` whose absent products (xy, xz, yz) are zero. Each row is
/// summed in column order, as nalgebra's product does.
#[inline(always)]
pub fn symmetric_mul_sparse(products: [bool; 3], i: &Mat3, v: &Vec3) -> Vec3 {
    // present(r, c): the diagonal always; off it, the flag of the product (r, c).
    let present = |r: usize, c: usize| {
        r == c
            || match (r.min(c), r.max(c)) {
                (0, 1) => products[0],
                (0, 2) => products[1],
                _ => products[2],
            }
    };
    let row = |r: usize| {
        let term = |c: usize| present(r, c).then(|| i[(r, c)] * v[c]);
        sum(sum(term(0), term(1)), term(2)).unwrap_or(0.0)
    };
    Vec3::new(row(0), row(1), row(2))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A named change of the payload's inertia and the structure it gives.
    type InertiaCase = (&'static str, fn(&mut crate::robot::params::Inertia), StructureKind);

    #[test]
    fn sparse_products_equal_the_dense_ones_where_the_zeros_hold() {
        let v = Vec3::new(0.7, -1.3, 2.1);
        for pattern in [[true, false, false], [false, false, true], [true, false, true], [false; 3], [true; 3]] {
            let p = Vec3::from_fn(|c, _| if pattern[c] { 0.3 + c as f64 } else { 0.0 });
            let sp = Sparse3::known(pattern, &p);
            assert_eq!(sp.cross(&Sparse3::dense(&v)).to_vec3(), p.cross(&v), "{pattern:?}");
            assert_eq!(Sparse3::dense(&v).cross(&sp).to_vec3(), v.cross(&p), "{pattern:?}");
            assert_eq!(sp.dot(&Sparse3::dense(&v)).unwrap_or(0.0), p.dot(&v), "{pattern:?}");
            assert_eq!(sp.added_to(&v), v + p);
            assert_eq!(sp.scaled(2.5).to_vec3(), p * 2.5);
        }
        assert_eq!(Sparse3::axis(1, 3.0).to_vec3(), Vec3::new(0.0, 3.0, 0.0));
        let i = Mat3::new(2.0, 0.0, -0.4, 0.0, 3.0, 0.0, -0.4, 0.0, 1.5);
        assert_eq!(symmetric_mul_sparse([false, true, false], &i, &v), i * v);
        let full = Mat3::new(2.0, 0.1, -0.4, 0.1, 3.0, 0.2, -0.4, 0.2, 1.5);
        assert_eq!(symmetric_mul_sparse([true; 3], &full, &v), full * v);
    }

    #[test]
    fn the_default_robot_has_the_am100ib_structure_and_a_payload_off_its_plane_does_not() {
        use crate::robot::{DynamicModel, RobotParams};
        let mut params = RobotParams::default();
        assert_eq!(DynamicModel::new(&params).structure, StructureKind::Am100ib);
        params.payload.mass = 6.0;
        params.payload.com = Vec3::new(0.02, 0.0, 0.08);
        assert_eq!(DynamicModel::new(&params).structure, StructureKind::Am100ib, "in the flange's xz-plane");
        params.payload.com.y = -0.03;
        assert_eq!(DynamicModel::new(&params).structure, StructureKind::Dense);
        let mut params = RobotParams::default();
        params.joint_origins[4].y = 0.01;
        assert_eq!(DynamicModel::new(&params).structure, StructureKind::Dense);
        // J1's origin is never multiplied (the base does not move): a pedestal keeps it.
        let mut params = RobotParams::default();
        params.joint_origins[0] = Vec3::new(0.1, -0.2, 0.5);
        assert_eq!(DynamicModel::new(&params).structure, StructureKind::Am100ib);
        // A payload product of inertia in the flange's xy or yz plane becomes a yz or xy
        // product of link 6 (FLANGE_ROTATION); xz stays xz.
        use crate::robot::params::Inertia;
        let cases: [InertiaCase; 3] = [
            ("xy", |i| i.xy = 0.001, StructureKind::Dense),
            ("xz", |i| i.xz = 0.001, StructureKind::Am100ib),
            ("yz", |i| i.yz = 0.001, StructureKind::Dense),
        ];
        for (name, set, expected) in cases {
            let mut params = RobotParams::default();
            params.payload.mass = 2.0;
            params.payload.inertia = Inertia::solid_box(2.0, [0.1, 0.1, 0.1]);
            set(&mut params.payload.inertia);
            assert_eq!(DynamicModel::new(&params).structure, expected, "payload product {name}");
        }
        // Signed zeros are zeros; a NaN is not.
        let mut params = RobotParams::default();
        params.links[2].com.y = -0.0;
        assert_eq!(DynamicModel::new(&params).structure, StructureKind::Am100ib);
        params.links[2].com.y = f64::NAN;
        assert_eq!(DynamicModel::new(&params).structure, StructureKind::Dense);
    }
}
