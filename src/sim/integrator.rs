//! Fixed-step classic Runge-Kutta (RK4) to an exact end time.
//!
//! The motor inputs are held constant over a call (zero-order hold, as a
//! co-simulation master provides them). A call from `t` to `t_end` takes
//! `n = ceil((t_end - t) / h)` steps: `n - 1` of length `h` and a last one that ends
//! exactly at `t_end` (never an overshoot, never a dropped remainder). A remainder
//! shorter than `1e-9 h` (rounding of `t_end - t`) is folded into the last full step.
//! The arithmetic is the same on every run, so results are deterministic to the bit.

use super::state::{HeldInputs, Rate, State};
use crate::robot::drive::MotorInputs;
use crate::robot::system::RobotSystem;

/// Joint speed (rad/s) beyond which the state counts as diverged: ~100 times the
/// robot's fastest axis (J6, 9 rad/s), reached only by a runaway input or parameter set.
pub const DIVERGENCE_SPEED: f64 = 1000.0;

/// Most RK4 steps one call may take (a 1 s step at the smallest `solver.step`,
/// 1e-7 s). A longer call is refused before it starts: without a bound, a
/// communication step of 1e300 s would loop for ever and hang the host.
pub const MAX_SUBSTEPS: u64 = 10_000_000;

/// Why a step was not completed.
#[derive(Debug, Clone, PartialEq)]
pub struct Diverged {
    /// Time of the last good state (the start of the failing RK4 step).
    pub time: f64,
    pub reason: String,
}

crate::cpu::multiversion! {
    /// The rates of `state` under `held`: one evaluation of the equations of motion.
    ///
    /// Not inlined: the four RK4 stages call this same code, which stays in the
    /// instruction cache. Written out four times inside one step (as when everything was
    /// inlined), a step was about 60 KB of straight-line code, more than the 32 KB L1
    /// instruction cache, fetched again at every step; its speed then changed by 20 %
    /// with where the linker put it.
    #[inline(never)]
    fn rate(system: &RobotSystem, state: &State, held: &HeldInputs) -> Option<Rate> {
        Rate::of(system, state, held)
    }
}

/// One RK4 step of length `h` with the rates of `rate`. `None` if an evaluation failed
/// (singular inertia).
#[inline(always)]
fn rk4(
    system: &RobotSystem,
    state: &State,
    held: &HeldInputs,
    h: f64,
    rate: impl Fn(&RobotSystem, &State, &HeldInputs) -> Option<Rate>,
) -> Option<State> {
    let k1 = rate(system, state, held)?;
    let k2 = rate(system, &state.advanced(0.5 * h, &k1), held)?;
    let k3 = rate(system, &state.advanced(0.5 * h, &k2), held)?;
    let k4 = rate(system, &state.advanced(h, &k3), held)?;
    Some(state.advanced(h, &Rate::rk4_mean(&k1, &k2, &k3, &k4)))
}

/// One RK4 step of length `h`. `None` if an evaluation failed (singular inertia).
pub fn rk4_step(system: &RobotSystem, state: &State, inputs: &MotorInputs, h: f64) -> Option<State> {
    rk4(system, state, &HeldInputs::new(system, inputs), h, rate)
}

/// Integrate `state` from `t` to `t_end` with steps of at most `h`. On failure the
/// state is left as it was at the returned [`Diverged::time`]; the caller decides
/// whether to keep it or restore the state from before the call.
pub fn advance(
    system: &RobotSystem,
    state: &mut State,
    t: f64,
    t_end: f64,
    h: f64,
    inputs: &MotorInputs,
) -> Result<(), Diverged> {
    let span = t_end - t;
    if span <= 0.0 {
        return Ok(());
    }
    let n = ((span / h) - 1e-9).ceil().max(1.0);
    if !(n <= MAX_SUBSTEPS as f64) {
        return Err(Diverged {
            time: t,
            reason: format!(
                "a step of {span} s would take {n:e} RK4 steps of solver.step = {h} s, more than {MAX_SUBSTEPS}: use a shorter communication step"
            ),
        });
    }
    let n = n as u64;
    let held = HeldInputs::new(system, inputs);
    for k in 0..n {
        let t_k = t + k as f64 * h;
        let step = if k + 1 == n { t_end - t_k } else { h };
        let next = rk4(system, state, &held, step, rate)
            .ok_or_else(|| Diverged { time: t_k, reason: "the inertia matrix is not positive definite".into() })?;
        if !next.is_finite() {
            return Err(Diverged {
                time: t_k,
                reason: format!("the state became non-finite in the step from t = {t_k} s"),
            });
        }
        if let Some(i) = next.theta_dot.iter().position(|w| w.abs() > DIVERGENCE_SPEED) {
            return Err(Diverged {
                time: t_k,
                reason: format!(
                    "joint {} speed {} rad/s exceeds {DIVERGENCE_SPEED} rad/s in the step from t = {t_k} s: the motion diverged",
                    i + 1,
                    next.theta_dot[i]
                ),
            });
        }
        *state = next;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{RobotParams, Vec6};

    /// `advance` runs the AVX2 compilation on a CPU that has it; `rk4` with `Rate::of`
    /// called from this (baseline) test function runs the baseline one. Two seconds with friction, a J2 hard-stop impact and every
    /// energy integral: equal to the bit at every step.
    #[test]
    fn both_code_paths_give_the_same_bits_over_a_trajectory() {
        if !crate::cpu::runs_avx2_code_path() {
            eprintln!("this CPU has no AVX2: both sides run the baseline compilation");
        }
        let system = RobotSystem::new(RobotParams::default());
        let inputs = MotorInputs {
            drive_torque: Vec6::new(1.5, 6.0, -2.0, 0.3, -0.2, 0.1),
            friction_torque: Vec6::new(0.0, 0.0, 0.1, 0.0, -0.05, 0.0),
        };
        let start = State::at_rest(Vec6::new(0.2, 0.5, 0.3, 0.1, -0.4, 0.8), Vec6::zeros());
        let (mut dispatched, mut baseline) = (start, start);
        let h = 1e-3;
        for k in 0..200 {
            let t = k as f64 * 0.01;
            let t_end = t + 0.01;
            advance(&system, &mut dispatched, t, t_end, h, &inputs).unwrap();
            // The same substeps as `advance`: nine of h and a last one that ends at t_end.
            for j in 0..10 {
                let t_j = t + j as f64 * h;
                let step = if j == 9 { t_end - t_j } else { h };
                baseline = rk4(&system, &baseline, &HeldInputs::new(&system, &inputs), step, Rate::of).unwrap();
            }
            assert_eq!(format!("{dispatched:?}"), format!("{baseline:?}"), "at t = {} s", t + 0.01);
        }
        assert!(dispatched.stop_work < -1.0, "the trajectory should hit a stop: {}", dispatched.stop_work);
    }
}
