//! A second compilation of the hot path for CPUs with AVX2, chosen at run time.
//!
//! The FMU's binary must run on any x86-64, so it is built for the baseline (SSE2). On a
//! CPU with AVX2 the same Rust code, compiled again with AVX2 enabled, runs about 20 %
//! faster (criterion, `benches/dynamics.rs`): three-operand instructions drop the register
//! copies that two-operand SSE2 needs, and packed operations go four doubles wide.
//!
//! The two compilations give the same results to the bit: Rust never contracts `a * b + c`
//! into a fused multiply-add (and FMA is not enabled), and LLVM does not reorder
//! floating-point operations, so every operation rounds the same way in both
//! (the `both_code_paths_give_the_same_bits` tests of `robot::forward_dynamics` and
//! `sim::integrator` compare them). The CPU check is one cached load per call.
//!
//! # Entry points and kernels
//! [`multiversion!`] wraps an entry point (`forward_dynamics`, `inverse_dynamics`,
//! `rk4_step`, `advance`). What the entry point calls must be inlined into it to be part
//! of the AVX2 compilation, so the algorithms it is built from are `#[inline(always)]`
//! kernels, and entry points never call each other (a nested entry point would be
//! compiled apart, for the baseline). Calling a kernel directly, as the tests do, gives
//! the baseline compilation.

/// Defines a function whose body is compiled twice, for the baseline and for AVX2, and
/// runs the AVX2 compilation when the CPU has it (on x86-64; elsewhere the body alone).
/// Takes a plain function: no generics, no `self`.
macro_rules! multiversion {
    ($(#[$attr:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty $body:block) => {
        $(#[$attr])*
        $vis fn $name($($arg: $ty),*) -> $ret {
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            fn with_avx2($($arg: $ty),*) -> $ret $body
            #[inline(always)]
            fn with_baseline($($arg: $ty),*) -> $ret $body
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, checked just above.
                return unsafe { with_avx2($($arg),*) };
            }
            with_baseline($($arg),*)
        }
    };
}
pub(crate) use multiversion;

/// Whether the entry points run their AVX2 compilation on this CPU.
pub fn runs_avx2_code_path() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
