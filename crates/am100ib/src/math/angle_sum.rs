//! Sine and cosine of `x + d` from those of `x`, for small increments `d`.
//!
//! The RK4 stages 2-4 evaluate the dynamics at the step's angles plus `h/2 v` or `h v`:
//! a few milliradians. Their sines and cosines follow from the stage-1 ones by the
//! addition theorem, with `sin d` and `cos d - 1` by short Taylor series, in about a third
//! of the instructions of a full [`super::sin_cos`] (range reduction and two polynomials of
//! degree 13 and 14). Written as `s + (s (cos d - 1) + c sin d)`, the large term is added
//! last, so each result is within about 1.1e-16 of the exact value for the angle `x + d` (a
//! sum that is not rounded to a double: the stage's angle itself is), 2 ulp of libm where the
//! value exceeds 0.25 (test below). That is an absolute bound: unlike [`super::sin_cos`], the
//! relative accuracy of a result near a zero of sin or cos is not kept, and the rotations
//! need none (their entries enter the dynamics in sums with terms of order one).

// The series' coefficients are written as the fractions they are.
#![allow(clippy::excessive_precision)]

/// Largest `|d|` (rad) taken here; larger increments (very long steps, runaway speeds)
/// return `None`, and the caller computes the full `sin_cos`. At this bound the first
/// terms dropped, `d^9 / 9!` and `d^10 / 10!`, are below 1e-19 and 1e-21.
pub const INCREMENT_LIMIT: f64 = 1.0 / 32.0;

/// `(sin(x + d), cos(x + d))` of every lane, from `sin x`, `cos x` and `d`; `None` when some
/// `|d|` exceeds [`INCREMENT_LIMIT`] or is not a number.
#[inline(always)]
pub fn sin_cos_of_sum<const N: usize>(
    sin_x: &[f64; N],
    cos_x: &[f64; N],
    d: &[f64; N],
) -> Option<([f64; N], [f64; N])> {
    // A comparison that a NaN fails, and no early exit: the lanes stay one packed pass.
    if !d.iter().fold(true, |ok, v| ok & (v.abs() <= INCREMENT_LIMIT)) {
        return None;
    }
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    for i in 0..N {
        let z = d[i] * d[i];
        // sin d = d (1 - z/3! + z^2/5! - z^3/7!), cos d - 1 = z (-1/2! + z/4! - z^2/6! + z^3/8!)
        let sin_d = d[i] + d[i] * z * ((-1.0 / 6.0 + z * (1.0 / 120.0)) + (z * z) * (-1.0 / 5040.0));
        let cos_d_minus_1 = z * ((-0.5 + z * (1.0 / 24.0)) + (z * z) * (-1.0 / 720.0 + z * (1.0 / 40320.0)));
        sin[i] = sin_x[i] + (sin_x[i] * cos_d_minus_1 + cos_x[i] * sin_d);
        cos[i] = cos_x[i] + (cos_x[i] * cos_d_minus_1 - sin_x[i] * sin_d);
    }
    Some((sin, cos))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::tests::ulps;

    #[test]
    fn within_two_ulp_of_libm_away_from_zeros_and_close_in_absolute_terms_near_them() {
        let mut worst_ulps = 0;
        let mut worst_absolute: f64 = 0.0;
        for i in 0..20_000 {
            let x = -7.0 + i as f64 * 14.0 / 20_000.0;
            for k in 0..=12 {
                let d = INCREMENT_LIMIT * (k as f64 / 6.0 - 1.0) * (1.0 + 1e-3 * i as f64).sin();
                let (sx, cx) = x.sin_cos();
                let (s, c) = sin_cos_of_sum(&[sx], &[cx], &[d]).unwrap();
                // The reference: the exact sum x + d in double-double, through libm.
                let (hi, lo) = (x + d, (x - (x + d)) + d);
                let (s_ref, c_ref) = (hi.sin() + lo * hi.cos(), hi.cos() - lo * hi.sin());
                for (got, want) in [(s[0], s_ref), (c[0], c_ref)] {
                    worst_absolute = worst_absolute.max((got - want).abs());
                    if want.abs() > 0.25 {
                        worst_ulps = worst_ulps.max(ulps(got, want));
                    }
                }
            }
        }
        // libm itself is within an ulp; the sum adds about one.
        assert!(worst_ulps <= 2, "{worst_ulps} ulp");
        assert!(worst_absolute < 3e-16, "{worst_absolute}");
    }

    #[test]
    fn a_zero_increment_gives_the_same_numbers_and_a_large_or_nan_one_none() {
        let (sx, cx) = ([0.3f64.sin(), -0.2f64.sin()], [0.3f64.cos(), -0.2f64.cos()]);
        assert_eq!(sin_cos_of_sum(&sx, &cx, &[0.0, -0.0]), Some((sx, cx)));
        assert_eq!(sin_cos_of_sum(&sx, &cx, &[0.0, 0.04]), None);
        assert_eq!(sin_cos_of_sum(&sx, &cx, &[f64::NAN, 0.0]), None);
        assert!(sin_cos_of_sum(&sx, &cx, &[INCREMENT_LIMIT, -INCREMENT_LIMIT]).is_some());
    }
}
