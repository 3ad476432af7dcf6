//! Whether the fixed RK4 step can integrate a parameter set stably, and the time scale
//! of an engaged hard stop.
//!
//! The stiffest parts of the model are the hard stops (a spring-damper against the
//! joint's inertia) and the friction slopes near zero speed (viscous plus the smoothed
//! Coulomb slope `coulomb / coulombSpeed`, both reflected through the gear). Classic
//! RK4 is stable for eigenvalues with `|lambda h|` below about 2.6 to 2.8 (depending on
//! their direction in the complex plane); [`RK4_STABILITY_LIMIT`] keeps a margin, and
//! [`check_step`] refuses a `solver.step` beyond it.
//!
//! While a stop is engaged the integrator cuts its steps further, to
//! [`CONTACT_RESOLUTION`] of the stop's time scale ([`contact_rate`]), so that it resolves
//! the impact and the energy books close through it (`sim::integrator`). A step past the
//! bound would then still integrate the stops stably; the bound is kept for them because
//! it caps a step in full contact at about `RK4_STABILITY_LIMIT / CONTACT_RESOLUTION` = 125 pieces (a
//! very stiff stop is refused at initialization rather than slowing every contact step),
//! and the friction slopes act everywhere.
//!
//! A joint's inertia is estimated as its reflected rotor inertia plus the arm's own
//! inertia about the axis in the pose (the diagonal of the mass matrix): the arm part
//! changes with the pose, the rotor part, which dominates every axis with the default
//! parameters, does not.

use crate::robot::crba::joint_inertia;
use crate::robot::hard_stops::{branch_stiffness, Contacts, NO_CONTACT};
use crate::robot::joints::{controller_to_physical, physical_to_controller};
use crate::robot::system::RobotSystem;
use crate::robot::{Vec6, N_JOINTS};

/// Largest `|lambda| h` accepted for the fixed RK4 step.
pub const RK4_STABILITY_LIMIT: f64 = 2.5;

/// Largest `|lambda| h` of a step while a hard stop is engaged, `lambda` its rate
/// ([`contact_rate`]): 50 steps per time constant. With it the energy books close through
/// a violent impact as tightly as without one (`tests/physics/impacts.rs`); with the default stops
/// (15 Hz against the rotor inertia) that is a step of about 0.2 ms in contact.
pub const CONTACT_RESOLUTION: f64 = 0.02;

/// The stiffest mode of the model: its rate `|lambda|` (1/s), the joint (0-based) and
/// what it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffestMode {
    /// Its rate `|lambda|` (1/s).
    pub rate: f64,
    /// The joint, 0-based.
    pub joint: usize,
    /// What it is ("hard stop", "friction slope", ...).
    pub what: &'static str,
}

/// `|lambda|` (1/s) of `inertia x'' + damping x' + stiffness x = 0`: the natural frequency
/// when underdamped, `omega (zeta + sqrt(zeta^2 - 1))` for the faster root when overdamped.
pub fn spring_damper_rate(stiffness: f64, damping: f64, inertia: f64) -> f64 {
    let discriminant = damping * damping - 4.0 * stiffness * inertia;
    if discriminant > 0.0 {
        (damping + discriminant.sqrt()) / (2.0 * inertia)
    } else {
        (stiffness / inertia).sqrt()
    }
}

/// The stiffest mode of `system` around the start pose (controller angles, rad).
pub fn stiffest_mode(system: &RobotSystem, start_angles: &Vec6) -> StiffestMode {
    let p = &system.params;
    let m = joint_inertia(&system.model, &system.model.rotations(&controller_to_physical(start_angles)));
    let mut stiffest = StiffestMode { rate: 0.0, joint: 0, what: "friction" };
    for i in 0..N_JOINTS {
        let inertia = m[(i, i)];
        let d = &p.drives[i];
        let mut consider = |rate: f64, what: &'static str| {
            if rate > stiffest.rate {
                stiffest = StiffestMode { rate, joint: i, what };
            }
        };
        consider(d.ratio * d.ratio * (d.viscous + d.coulomb / d.coulomb_speed) / inertia, "friction slope");
        if p.hard_stops {
            let lim = &p.limits[i];
            consider(spring_damper_rate(lim.stop_stiffness, lim.stop_damping, inertia), "hard stop");
        }
    }
    stiffest
}

/// The fastest rate `|lambda|` (1/s) of the stops engaged on `contacts` at physical angles
/// `q` and speeds `v`, from each stop's stiffness and damping on its branch
/// (`hard_stops::branch_stiffness`) against the joint's inertia in that pose; 0 when none is.
pub fn contact_rate(system: &RobotSystem, contacts: &Contacts, q: &Vec6, v: &Vec6) -> f64 {
    if *contacts == NO_CONTACT {
        return 0.0;
    }
    let m = joint_inertia(&system.model, &system.model.rotations(q));
    let j = physical_to_controller(q);
    let jd = physical_to_controller(v);
    let mut fastest = 0.0f64;
    for i in 0..N_JOINTS {
        let (stiffness, damping) = branch_stiffness(&system.params.limits[i], contacts[i], j[i], jd[i]);
        if stiffness > 0.0 || damping > 0.0 {
            fastest = fastest.max(spring_damper_rate(stiffness, damping, m[(i, i)]));
        }
    }
    fastest
}

/// An integration step too large for RK4's stability on the stiffest mode
/// ([`check_step`]); its message names `solver.step`.
#[derive(Debug, Clone, PartialEq)]
pub struct StepTooLarge {
    /// The refused step (s).
    pub step: f64,
    /// The stiffest mode of the system at the start angles.
    pub mode: StiffestMode,
}

impl StepTooLarge {
    /// The largest step RK4 is stable with on this mode (s).
    pub fn max_step(&self) -> f64 {
        RK4_STABILITY_LIMIT / self.mode.rate
    }
}

impl std::fmt::Display for StepTooLarge {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "solver.step = {} s is too large for the {} of joint {} (rate {:.1} 1/s): RK4 needs solver.step <= {:.3e} s with these parameters",
            self.step,
            self.mode.what,
            self.mode.joint + 1,
            self.mode.rate,
            self.max_step()
        )
    }
}

impl std::error::Error for StepTooLarge {}

/// `Err` with a message naming `solver.step` when `step` is too large for `system`.
pub fn check_step(system: &RobotSystem, start_angles: &Vec6, step: f64) -> Result<(), StepTooLarge> {
    let mode = stiffest_mode(system, start_angles);
    if mode.rate * step > RK4_STABILITY_LIMIT {
        return Err(StepTooLarge { step, mode });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::RobotParams;

    #[test]
    fn default_step_is_well_inside_and_a_coarse_one_is_refused_by_name() {
        let sys = RobotSystem::new(RobotParams::default());
        let mode = stiffest_mode(&sys, &Vec6::zeros());
        assert_eq!(mode.what, "hard stop");
        assert!(mode.rate * 1e-3 < 0.2, "{mode:?}");
        check_step(&sys, &Vec6::zeros(), 1e-3).unwrap();
        let err = check_step(&sys, &Vec6::zeros(), 0.05).unwrap_err().to_string();
        assert!(err.contains("solver.step = 0.05") && err.contains("hard stop"), "{err}");
    }

    #[test]
    fn the_bound_is_where_rk4_really_goes_unstable() {
        // Without the stops, the stiffest mode with the defaults is J6's friction slope (the
        // smallest inertia). J6 turning slowly, slowed by friction alone, integrated at 0.8x
        // and 1.6x the bound: the first comes to rest, the second swings up.
        use crate::robot::motor_inputs::MotorInputs;
        use crate::sim::{advance, State};
        let sys = RobotSystem::new(RobotParams { hard_stops: false, ..Default::default() });
        let mode = stiffest_mode(&sys, &Vec6::zeros());
        assert_eq!((mode.joint, mode.what), (5, "friction slope"));
        let bound = RK4_STABILITY_LIMIT / mode.rate;
        let comes_to_rest = |h: f64| {
            let mut s = State::at_rest(Vec6::zeros(), Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.01));
            advance(&sys, &mut s, 0.0, 1.0, h, &MotorInputs::ZERO).is_ok() && s.v[5].abs() < 1e-9
        };
        assert!(comes_to_rest(0.8 * bound), "bound {bound} s");
        assert!(!comes_to_rest(1.6 * bound), "bound {bound} s");
    }

    #[test]
    fn an_engaged_stop_is_integrated_in_pieces_stable_even_past_the_bound() {
        // J6 pressed 16 mrad deep into its upper stop by its motor, started 1 mrad off that
        // rest. At 1.6x the bound a plain RK4 step is unstable on the stop; the integrator
        // cuts the steps in contact to CONTACT_RESOLUTION of the stop's time scale, about
        // 1.6 * 125 = 200 pieces, and the joint settles.
        use crate::robot::motor_inputs::MotorInputs;
        use crate::sim::{advance, State};
        let p = RobotParams::default();
        let sys = RobotSystem::new(p.clone());
        let mut inputs = MotorInputs::ZERO;
        inputs.drive_torque[5] = 1.0;
        let upper = p.limits[5].upper;
        let rest = upper + p.drives[5].ratio * inputs.drive_torque[5] / p.limits[5].stop_stiffness;
        let start = Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, rest + 1e-3);
        let mode = stiffest_mode(&sys, &start);
        assert_eq!((mode.joint, mode.what), (5, "hard stop"));
        let q = controller_to_physical(&start);
        let contacts = crate::robot::hard_stops::contacts(&p, &q, &Vec6::zeros());
        let pieces =
            contact_rate(&sys, &contacts, &q, &Vec6::zeros()) * RK4_STABILITY_LIMIT / mode.rate / CONTACT_RESOLUTION;
        assert!((pieces - 125.0).abs() < 1.0, "{pieces} pieces per step at the bound");
        let h = 1.6 * RK4_STABILITY_LIMIT / mode.rate;
        let mut s = State::at_rest(q, Vec6::zeros());
        advance(&sys, &mut s, 0.0, 1.0, h, &inputs).unwrap();
        assert!((s.q[5] - rest).abs() < 1e-7 && s.v[5].abs() < 1e-6, "{s:?}");
    }
}
