//! Whether the fixed RK4 step can integrate a parameter set stably.
//!
//! The stiffest parts of the model are the hard stops (a spring-damper against the
//! joint's inertia) and the friction slopes near zero speed (viscous plus the smoothed
//! Coulomb slope `coulomb / coulombSpeed`, both reflected through the gear). Classic
//! RK4 is stable for eigenvalues with `|lambda h|` below about 2.6 to 2.8 (depending on
//! their direction in the complex plane); [`RK4_STABILITY_LIMIT`] keeps a margin.
//!
//! A joint's inertia is estimated as its reflected rotor inertia plus the arm's own
//! inertia about the axis in the start pose (the diagonal of the mass matrix): the arm
//! part changes with the pose, the rotor part, which dominates every axis with the
//! default parameters, does not.

use crate::robot::crba::joint_inertia;
use crate::robot::joints::controller_to_physical;
use crate::robot::system::RobotSystem;
use crate::robot::{Vec6, N_JOINTS};

/// Largest `|lambda| h` accepted for the fixed RK4 step.
pub const RK4_STABILITY_LIMIT: f64 = 2.5;

/// The stiffest mode of the model: its rate `|lambda|` (1/s), the joint (0-based) and
/// what it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffestMode {
    pub rate: f64,
    pub joint: usize,
    pub what: &'static str,
}

/// The stiffest mode of `system` around the start pose (controller angles, rad).
pub fn stiffest_mode(system: &RobotSystem, start_angles: &Vec6) -> StiffestMode {
    let p = &system.params;
    let m = joint_inertia(&system.model, &system.model.rotations(&controller_to_physical(start_angles)));
    let mut stiffest = StiffestMode { rate: 0.0, joint: 0, what: "friction" };
    for i in 0..N_JOINTS {
        let inertia = m[(i, i)];
        let d = &p.drives[i];
        let n2 = d.ratio * d.ratio;
        let mut consider = |rate: f64, what: &'static str| {
            if rate > stiffest.rate {
                stiffest = StiffestMode { rate, joint: i, what };
            }
        };
        consider(n2 * (d.viscous + d.coulomb / d.coulomb_speed) / inertia, "friction slope");
        if p.hard_stops {
            let lim = &p.limits[i];
            // Eigenvalues of I x'' + d x' + k x = 0: |lambda| = omega when underdamped,
            // omega (zeta + sqrt(zeta^2 - 1)) for the faster root when overdamped.
            let omega = (lim.stop_stiffness / inertia).sqrt();
            let zeta = lim.stop_damping / (2.0 * (lim.stop_stiffness * inertia).sqrt());
            consider(if zeta > 1.0 { omega * (zeta + (zeta * zeta - 1.0).sqrt()) } else { omega }, "hard stop");
        }
    }
    stiffest
}

/// `Err` with a message naming `solver.step` when `step` is too large for `system`.
pub fn check_step(system: &RobotSystem, start_angles: &Vec6, step: f64) -> Result<(), String> {
    let mode = stiffest_mode(system, start_angles);
    if mode.rate * step > RK4_STABILITY_LIMIT {
        return Err(format!(
            "solver.step = {step} s is too large for the {} of joint {} (rate {:.1} 1/s): RK4 needs solver.step <= {:.3e} s with these parameters",
            mode.what,
            mode.joint + 1,
            mode.rate,
            RK4_STABILITY_LIMIT / mode.rate
        ));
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
        let err = check_step(&sys, &Vec6::zeros(), 0.05).unwrap_err();
        assert!(err.contains("solver.step = 0.05") && err.contains("hard stop"), "{err}");
    }

    #[test]
    fn the_bound_is_where_rk4_really_goes_unstable() {
        // The stiffest mode with the defaults is J6's stop (the smallest inertia). J6
        // pressed into its upper stop by its motor, integrated at 0.8x and 1.6x the
        // bound: the first rests in the stop, the second blows up.
        use crate::robot::drive::MotorInputs;
        use crate::sim::{advance, State};
        let p = RobotParams::default();
        let sys = RobotSystem::new(p.clone());
        let upper = p.limits[5].upper;
        let start = Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, upper + 1e-3);
        let mode = stiffest_mode(&sys, &start);
        assert_eq!((mode.joint, mode.what), (5, "hard stop"));
        let bound = RK4_STABILITY_LIMIT / mode.rate;
        let mut inputs = MotorInputs::ZERO;
        inputs.drive_torque[5] = 0.1;
        let rests_in_the_stop = |h: f64| {
            let mut s = State::at_rest(controller_to_physical(&start), Vec6::zeros());
            advance(&sys, &mut s, 0.0, 1.0, h, &inputs).is_ok() && (s.theta[5] - upper).abs() < 0.01
        };
        assert!(rests_in_the_stop(0.8 * bound), "bound {bound} s");
        assert!(!rests_in_the_stop(1.6 * bound), "bound {bound} s");
    }
}
