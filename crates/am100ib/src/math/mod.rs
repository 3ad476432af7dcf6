//! Elementary functions of the dynamics' hot path, evaluated for several lanes at once.
//!
//! Each evaluation of the equations of motion needs the sine and cosine of six joint
//! angles and the hyperbolic tangent of six motor speeds (the Coulomb friction
//! smoothing), and one libm call per value (Rust's `sin_cos` is a `sin` and a `cos` call)
//! was a large part of an evaluation. The functions here are straight-line code over an
//! array of lanes (a branch-free range reduction, polynomials by Estrin's scheme, the
//! quadrant and sign chosen by bit masks), which LLVM turns into packed SSE2 or AVX
//! instructions: about half the time (`PERFORMANCE.md`).
//!
//! RK4's stages 2-4 take their sines and cosines from stage 1's by the addition theorem
//! (`angle_sum`: the stages' angles differ from the step's by a few milliradians), a third
//! of a full `sin_cos`.
//!
//! Being our own code rather than the platform's libm, they also give the same bits on
//! every platform, for finite arguments (and for angles below 1e5 rad: larger ones take
//! the platform's `sin_cos`). Accuracy (tests in each file): `sin_cos` within 1 ulp of
//! glibc's, `tanh` within about 2.5 ulp of the exact value (worst found: 2.52).

mod angle_sum;
mod sin_cos;
mod tanh;

pub use angle_sum::{sin_cos_of_sum, INCREMENT_LIMIT};
pub use sin_cos::sin_cos;
pub use tanh::tanh;

/// Adding then subtracting `1.5 * 2^52` rounds a double of magnitude below `2^51` to the
/// nearest integer (ties to even), with no branch and no SSE4.1 `round` instruction;
/// the low bits of the sum's representation are that integer in two's complement.
const ROUNDING_SHIFTER: f64 = 6_755_399_441_055_744.0;

/// `x` rounded to the nearest integer as a double, and the same integer's low bits.
/// Exact for `|x| < 2^51`.
#[inline(always)]
fn round_to_integer(x: f64) -> (f64, u64) {
    let shifted = x + ROUNDING_SHIFTER;
    (shifted - ROUNDING_SHIFTER, shifted.to_bits())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Distance in units in the last place between two doubles (0 for +0 and -0).
    pub(crate) fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        // Map the doubles to integers in the same order, so that neighbours differ by one.
        let key = |v: f64| {
            let bits = v.to_bits() as i64;
            if bits < 0 {
                i64::MIN - bits
            } else {
                bits
            }
        };
        key(a).abs_diff(key(b))
    }

    #[test]
    fn ulps_count_the_doubles_in_between() {
        assert_eq!(ulps(1.0, 1.0 + f64::EPSILON), 1);
        assert_eq!(ulps(-1.0, -1.0 - f64::EPSILON), 1);
        assert_eq!(ulps(f64::from_bits(1), -f64::from_bits(1)), 2);
        assert_eq!(ulps(0.0, -0.0), 0);
    }

    #[test]
    fn rounding_is_to_the_nearest_integer_with_ties_to_even() {
        for (x, k) in [(0.4, 0i64), (0.5, 0), (1.5, 2), (2.5, 2), (-0.6, -1), (-2.5, -2), (1e6 + 0.7, 1_000_001)] {
            let (rounded, bits) = round_to_integer(x);
            assert_eq!(rounded, k as f64, "{x}");
            assert_eq!(bits & 3, (k as u64) & 3, "{x}");
        }
    }
}
