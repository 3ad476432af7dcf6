//! Fixed-step classic Runge-Kutta (RK4) to an exact end time, with the hard-stop
//! switches located.
//!
//! The motor inputs are held constant over a call (zero-order hold, as a
//! co-simulation master provides them). A call from `t` to `t_end` takes
//! `n = ceil((t_end - t) / h)` steps: `n - 1` of length `h` and a last one that ends
//! exactly at `t_end` (never an overshoot, never a dropped remainder). A remainder
//! shorter than `1e-9 h` (rounding of `t_end - t`) is folded into the last full step.
//! The arithmetic is the same on every run, so results are deterministic to the bit.
//!
//! # Hard stops
//! A stop's torque switches between smooth branches with a kink at each switch (entering
//! a stop, the end of the damping ramp, the release; see [`crate::robot::hard_stops`]).
//! An RK4 step across a kink is only second-order accurate, so each step holds every stop
//! on the branch of the step's start. If the step ends on other branches, the instant of
//! the first switch is located (regula falsi, Illinois variant, on the branch margin of
//! the state a trial step of that length reaches, to [`SWITCH_TIME_TOLERANCE`] of the
//! step), the step is cut there and goes on from the switch on the new branches. Each
//! piece integrates a smooth system, so RK4 keeps its fourth order through impacts.
//! While a stop is engaged, the step is further cut into pieces of at most
//! [`CONTACT_RESOLUTION`] of the stop's time scale (`sim::stability`): the stop is far
//! stiffer than the arm, and resolving it is what makes the energy books close through an
//! impact as tightly as away from one.
//!
//! The pieces stay inside the step: the steps keep their times, and the branches and
//! pieces follow from the state at each step's start, so nothing is carried between calls
//! beyond the [`State`]. A step with no stop engaged that switches no branch is the plain
//! RK4 step, to the bit.

use super::state::{HeldInputs, Rate, State};
use crate::robot::dynamics::JointRotations;
use crate::robot::hard_stops::{contact_margin, contacts, Contacts};
use crate::robot::motor_inputs::MotorInputs;
use crate::robot::system::RobotSystem;
use crate::sim::stability::{contact_rate, CONTACT_RESOLUTION};

/// Joint speed (rad/s) beyond which the state counts as diverged: ~100 times the
/// robot's fastest axis (J6, 9 rad/s), reached only by a runaway input or parameter set.
pub const DIVERGENCE_SPEED: f64 = 1000.0;

/// Most RK4 steps one call may take (a 1 s step at the smallest `solver.step`,
/// 1e-7 s). A longer call is refused before it starts: without a bound, a
/// communication step of 1e300 s would loop for ever and hang the host.
pub const MAX_SUBSTEPS: u64 = 10_000_000;

/// Precision of a located switch, relative to the step: 1e-13 s at 1 ms. Stepping past
/// the switch by `dt` on the old branch costs about `dt^2` times the jump in jerk, far
/// below RK4's own error (a J2 impact at 3 rad/s jumps the jerk by about 1e6 rad/s3).
pub const SWITCH_TIME_TOLERANCE: f64 = 1e-10;

/// Most switches located within one step. Past them the rest of the step stays on the
/// branches reached: only a stop chattering about a switch (a joint at rest exactly on a
/// limit) gets there, where the kinks are as small as the motion.
pub const MAX_SWITCHES_PER_STEP: usize = 8;

/// A step ends when the pieces it was cut into reach its end within this fraction of it
/// (their lengths add up with rounding).
const PIECE_END_TOLERANCE: f64 = 1e-12;

/// Most trial steps to locate one switch; regula falsi needs about ten, bisection alone
/// reaches [`SWITCH_TIME_TOLERANCE`] in 34.
const MAX_LOCATE_ITERATIONS: usize = 60;

/// Why a step was not completed.
#[derive(Debug, Clone, PartialEq)]
pub struct Diverged {
    /// Time of the last good state (the start of the failing RK4 step).
    pub time: f64,
    /// What went wrong, naming the joint and the value.
    pub reason: String,
}

crate::cpu::multiversion! {
    /// The rates of `state` under `held`, the stops on the branches `contacts`: one
    /// evaluation of the equations of motion.
    ///
    /// Not inlined: the four RK4 stages call this same code, which stays in the
    /// instruction cache. Written out four times inside one step (as when everything was
    /// inlined), a step was about 60 KB of straight-line code, more than the 32 KB L1
    /// instruction cache, fetched again at every step; its speed then changed by 20 %
    /// with where the linker put it.
    #[inline(never)]
    fn rate(
        system: &RobotSystem,
        contacts: &Contacts,
        state: &State,
        rotations: &JointRotations,
        held: &HeldInputs,
    ) -> Option<Rate> {
        Rate::of(system, contacts, state, rotations, held)
    }
}

/// The signature of [`rate`] (and of [`Rate::of`], the baseline compilation the tests
/// compare it with).
trait Rates: Fn(&RobotSystem, &Contacts, &State, &JointRotations, &HeldInputs) -> Option<Rate> {}
impl<F: Fn(&RobotSystem, &Contacts, &State, &JointRotations, &HeldInputs) -> Option<Rate>> Rates for F {}

/// The stage `from + h k` and its joint rotations, turned from `base`, those of `from`
/// (the angles move by `h k.q`, a few milliradians at most in a step), or computed anew
/// when the step moves them too far for that.
#[inline(always)]
fn stage(system: &RobotSystem, from: &State, base: &JointRotations, h: f64, k: &Rate) -> (State, JointRotations) {
    let at = from.advanced(h, k);
    let rotations = base.turned_by(&(k.q * h)).unwrap_or_else(|| system.model.rotations(&at.q));
    (at, rotations)
}

/// One RK4 step of length `h` with the rates of `rate`, the stops held on `contacts`.
/// `None` if an evaluation failed (singular inertia).
#[inline(always)]
fn rk4(
    system: &RobotSystem,
    contacts: &Contacts,
    state: &State,
    held: &HeldInputs,
    h: f64,
    rate: &impl Rates,
) -> Option<State> {
    let r1 = system.model.rotations(&state.q);
    let k1 = rate(system, contacts, state, &r1, held)?;
    let (s2, r2) = stage(system, state, &r1, 0.5 * h, &k1);
    let k2 = rate(system, contacts, &s2, &r2, held)?;
    let (s3, r3) = stage(system, state, &r1, 0.5 * h, &k2);
    let k3 = rate(system, contacts, &s3, &r3, held)?;
    let (s4, r4) = stage(system, state, &r1, h, &k3);
    let k4 = rate(system, contacts, &s4, &r4, held)?;
    Some(state.advanced(h, &Rate::rk4_mean(&k1, &k2, &k3, &k4)))
}

/// The branches the stops of `state` are on.
fn contacts_of(system: &RobotSystem, state: &State) -> Contacts {
    contacts(&system.params, &state.q, &state.v)
}

/// One step of length `h` from `state`, whose stops are on `contacts`: in pieces while a
/// stop is engaged, cut at every switch of branch; `contacts` becomes those of the returned
/// state. `None` if an evaluation failed.
#[inline(always)]
fn step(
    system: &RobotSystem,
    contacts: &mut Contacts,
    state: &State,
    held: &HeldInputs,
    h: f64,
    rates: &impl Rates,
) -> Option<State> {
    let mut from = *state;
    let mut done = 0.0;
    let mut switches = 0;
    loop {
        let rest = h - done;
        let stop_rate = contact_rate(system, contacts, &from.q, &from.v);
        let piece = if stop_rate > 0.0 { rest.min(CONTACT_RESOLUTION / stop_rate) } else { rest };
        let trial = rk4(system, contacts, &from, held, piece, rates)?;
        let reached = contacts_of(system, &trial);
        if reached == *contacts || switches == MAX_SWITCHES_PER_STEP {
            (from, *contacts) = (trial, reached);
            done += piece;
        } else if runs_away(&trial) {
            // No switch of a diverged motion is worth locating: the caller reports it.
            return Some(trial);
        } else {
            let (at, switched) = locate_switch(system, contacts, &from, held, piece, trial, rates)?;
            (from, *contacts) = (switched, contacts_of(system, &switched));
            done += at;
            switches += 1;
        }
        if done >= h - PIECE_END_TOLERANCE * h || runs_away(&from) {
            return Some(from);
        }
    }
}

/// Whether `state` is past what the robot can do: not finite, or a joint faster than
/// [`DIVERGENCE_SPEED`] (`advance` refuses such a step with the reason).
fn runs_away(state: &State) -> bool {
    !state.is_finite() || state.v.iter().any(|w| w.abs() > DIVERGENCE_SPEED)
}

/// The first switch of branch within a step of length `h` from `state` (on `contacts`),
/// which `trial` (the whole step) shows to have happened: the time from `state` and the
/// state there, just past the switch (on the new branches). `None` if an evaluation failed.
#[inline(always)]
fn locate_switch(
    system: &RobotSystem,
    contacts: &Contacts,
    state: &State,
    held: &HeldInputs,
    h: f64,
    trial: State,
    rate: &impl Rates,
) -> Option<(f64, State)> {
    let margin = |s: &State| contact_margin(&system.params, contacts, &s.q, &s.v);
    // Bracket [lo, hi]: on the branches at lo, off them at hi. The margin guides the
    // next guess; which side a guess lands on is decided by the branches themselves.
    let (mut lo, mut margin_lo) = (0.0, margin(state).max(0.0));
    let (mut hi, mut past, mut margin_hi) = (h, trial, margin(&trial).min(0.0));
    // Illinois: when the same end is kept twice, halve its margin so the guesses cross over.
    let mut kept_lo_last = None;
    for _ in 0..MAX_LOCATE_ITERATIONS {
        if hi - lo <= SWITCH_TIME_TOLERANCE * h {
            break;
        }
        let secant = lo + (hi - lo) * margin_lo / (margin_lo - margin_hi);
        let guess = if secant > lo && secant < hi { secant } else { 0.5 * (lo + hi) };
        let at_guess = rk4(system, contacts, state, held, guess, rate)?;
        let m = margin(&at_guess);
        if contacts_of(system, &at_guess) == *contacts {
            (lo, margin_lo) = (guess, m.max(0.0));
            if kept_lo_last == Some(false) {
                margin_hi *= 0.5;
            }
            kept_lo_last = Some(false);
        } else {
            (hi, past, margin_hi) = (guess, at_guess, m.min(0.0));
            if kept_lo_last == Some(true) {
                margin_lo *= 0.5;
            }
            kept_lo_last = Some(true);
        }
    }
    Some((hi, past))
}

crate::cpu::multiversion! {
    /// One RK4 step of length `h` from `state`, through any hard-stop switch on the way.
    /// `None` if an evaluation failed (singular inertia).
    pub fn rk4_step(system: &RobotSystem, state: &State, inputs: &MotorInputs, h: f64) -> Option<State> {
        step(system, &mut contacts_of(system, state), state, &HeldInputs::new(system, inputs), h, &rate)
    }
}

crate::cpu::multiversion! {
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
        let mut contacts = contacts_of(system, state);
        for k in 0..n {
            let t_k = t + k as f64 * h;
            let length = if k + 1 == n { t_end - t_k } else { h };
            let next = step(system, &mut contacts, state, &held, length, &rate)
                .ok_or_else(|| Diverged { time: t_k, reason: "the inertia matrix is not positive definite".into() })?;
            if !next.is_finite() {
                return Err(Diverged {
                    time: t_k,
                    reason: format!("the state became non-finite in the step from t = {t_k} s"),
                });
            }
            if let Some(i) = next.v.iter().position(|w| w.abs() > DIVERGENCE_SPEED) {
                return Err(Diverged {
                    time: t_k,
                    reason: format!(
                        "joint {} speed {} rad/s exceeds {DIVERGENCE_SPEED} rad/s in the step from t = {t_k} s: the motion diverged",
                        i + 1,
                        next.v[i]
                    ),
                });
            }
            *state = next;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{RobotParams, Vec6};

    /// Each stage's rotations are those of the stage's own angles: turned from stage 1's
    /// (within 2e-16, an ulp of 1) for the increments of a 1 ms step, and the full `sin_cos`
    /// of the stage's angles, to the bit, when an increment is beyond the addition's range.
    #[test]
    fn every_stage_gets_the_rotations_of_its_own_angles() {
        let system = RobotSystem::new(RobotParams::default());
        let held = HeldInputs::new(&system, &MotorInputs::ZERO);
        let state =
            State::at_rest(Vec6::new(0.3, -0.4, 0.5, 1.0, -0.7, 0.9), Vec6::new(2.0, -1.5, 1.0, 3.0, -2.5, 4.0));
        let contacts = contacts_of(&system, &state);
        for (h, turned) in [(1e-3, true), (0.05, false)] {
            let seen = std::cell::RefCell::new(Vec::new());
            let recording = |s: &RobotSystem, c: &Contacts, at: &State, r: &JointRotations, held: &HeldInputs| {
                seen.borrow_mut().push((at.q, *r));
                Rate::of(s, c, at, r, held)
            };
            rk4(&system, &contacts, &state, &held, h, &recording).unwrap();
            let seen = seen.into_inner();
            assert_eq!(seen.len(), 4);
            for (stage, (q, r)) in seen.iter().enumerate() {
                let full = system.model.rotations(q);
                for i in 0..6 {
                    let (got, want) = (r.joint(i), full.joint(i));
                    if turned || stage == 0 {
                        assert!((got.sin - want.sin).abs() <= 2.3e-16 && (got.cos - want.cos).abs() <= 2.3e-16);
                    } else {
                        // J6 moves 4 rad/s * 0.05 s = 0.2 rad in the step: the full sin_cos.
                        assert_eq!((got.sin.to_bits(), got.cos.to_bits()), (want.sin.to_bits(), want.cos.to_bits()));
                    }
                }
            }
        }
    }

    /// `advance` runs the AVX2 compilation on a CPU that has it; `step` with `Rate::of`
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
                let length = if j == 9 { t_end - t_j } else { h };
                let held = HeldInputs::new(&system, &inputs);
                baseline =
                    step(&system, &mut contacts_of(&system, &baseline), &baseline, &held, length, &Rate::of).unwrap();
            }
            assert_eq!(format!("{dispatched:?}"), format!("{baseline:?}"), "at t = {} s", t + 0.01);
        }
        assert!(dispatched.stop_work < -1.0, "the trajectory should hit a stop: {}", dispatched.stop_work);
    }
}
