//! Hard stops at the joint limits: a stiff spring-damper past each limit.
//!
//! Limits are in controller angles (the J3 note, `robot/joints.rs`), so the J3 stop acts
//! on `J3 = theta3 - theta2` and its torque reaches both physical axes
//! ([`controller_forces_to_physical`]). The damper acts only while a joint is past its
//! limit, and the stop only ever pushes back: it never pulls a joint that is leaving
//! the stop (the torque is clamped at zero), so it stores no energy once released.
//! The damping ramps in over the first [`DAMPING_RAMP`] of penetration, so that a joint
//! reaching a stop at speed meets a torque that grows from zero instead of a jump of
//! `damping * speed`.
//!
//! # Branches
//! With `d` the depth past a limit, `s` the speed into the stop and `w = d / DAMPING_RAMP`,
//! a stop pushes back with `k d + c min(w, 1) s` when that is positive, and not at all
//! otherwise. So its torque is one of three smooth functions of the state, a [`Contact`]:
//! none ([`Contact::Free`]), `k d + c w s` while the damping ramps in ([`Contact::Ramp`]),
//! `k d + c s` past the ramp ([`Contact::Full`]). The switches between them are kinks: the
//! torque is continuous, its rate of change is not, and a fixed-step RK4 step across one
//! is only second-order accurate. The integrator therefore holds every stop on one branch
//! over a step ([`stop_torques_on`], each branch's formula extended beyond its region), and
//! where [`contacts`] of the step's end differ from those of its start it locates the
//! switch with [`contact_margin`], a continuous function that is positive on the branches
//! and crosses zero where one is left (`sim::integrator`). [`stop_torques`] is the same
//! torque on the branch the state is on: the piecewise function itself.

use super::joints::{controller_forces_to_physical, physical_to_controller};
use super::params::{JointLimits, RobotParams};
use super::{Vec6, N_JOINTS};

/// Penetration (rad) over which the stop damping ramps in linearly: 0.5 mrad (0.03 deg),
/// a small fraction of the ~2 mrad a stop yields under the full static load of J2.
pub const DAMPING_RAMP: f64 = 5e-4;

/// Which limit of a joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The upper limit.
    Upper,
    /// The lower limit.
    Lower,
}

/// The branch of a joint's stop torque (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    /// No stop torque: within the limits, or past one but leaving it faster than the
    /// spring pushes (the damper would pull, and the torque is clamped at zero).
    Free,
    /// Pushed back by the stop of `Side`, the damping still ramping in.
    Ramp(Side),
    /// Pushed back by the stop of `Side` with the full damping.
    Full(Side),
}

/// One [`Contact`] per joint.
pub type Contacts = [Contact; N_JOINTS];

/// Every joint free.
pub const NO_CONTACT: Contacts = [Contact::Free; N_JOINTS];

/// Depth past the limit of `side` (> 0 when past it) and speed into that stop, from the
/// controller angle `j` and speed `jd`.
#[inline(always)]
fn penetration(lim: &JointLimits, side: Side, j: f64, jd: f64) -> (f64, f64) {
    match side {
        Side::Upper => (j - lim.upper, jd),
        Side::Lower => (lim.lower - j, -jd),
    }
}

/// `k d + c w s`: how hard the stop pushes back (when positive) with damping weight `w`.
#[inline(always)]
fn push(lim: &JointLimits, w: f64, d: f64, s: f64) -> f64 {
    lim.stop_stiffness * d + lim.stop_damping * w * s
}

/// The push as a torque on the controller coordinate: the upper stop pushes towards negative angles.
#[inline(always)]
fn on_coordinate(side: Side, push: f64) -> f64 {
    match side {
        Side::Upper => -push,
        Side::Lower => push,
    }
}

/// The branch one stop is on at controller angle `j` (rad) and speed `jd` (rad/s).
#[inline(always)]
pub fn contact(lim: &JointLimits, j: f64, jd: f64) -> Contact {
    for side in [Side::Upper, Side::Lower] {
        let (d, s) = penetration(lim, side, j, jd);
        if d > 0.0 {
            let w = (d / DAMPING_RAMP).min(1.0);
            return match (d < DAMPING_RAMP, push(lim, w, d, s) > 0.0) {
                (_, false) => Contact::Free,
                (true, true) => Contact::Ramp(side),
                (false, true) => Contact::Full(side),
            };
        }
    }
    Contact::Free
}

/// Torque of one stop on its controller coordinate (N.m) held on the branch `contact`,
/// whatever the state: each branch's formula holds beyond the region where it applies.
#[inline(always)]
pub fn branch_torque(lim: &JointLimits, contact: Contact, j: f64, jd: f64) -> f64 {
    match contact {
        Contact::Free => 0.0,
        Contact::Ramp(side) => {
            let (d, s) = penetration(lim, side, j, jd);
            on_coordinate(side, push(lim, d / DAMPING_RAMP, d, s))
        }
        Contact::Full(side) => {
            let (d, s) = penetration(lim, side, j, jd);
            on_coordinate(side, push(lim, 1.0, d, s))
        }
    }
}

/// Torque of one stop on its controller coordinate (N.m), from the controller angle
/// `j` (rad) and speed `jd` (rad/s).
#[inline(always)]
pub fn stop_torque(lim: &JointLimits, j: f64, jd: f64) -> f64 {
    branch_torque(lim, contact(lim, j, jd), j, jd)
}

/// Stiffness (N.m/rad) and damping (N.m.s/rad) of one stop on the branch `contact`
/// about the state `j`, `jd`: how steeply its torque changes with the depth and with the
/// speed (magnitudes). On the ramp the damping term `c (d / r) s` stiffens with the speed
/// into the stop: `k + c |s| / r`. Zero when free.
#[inline(always)]
pub fn branch_stiffness(lim: &JointLimits, contact: Contact, j: f64, jd: f64) -> (f64, f64) {
    match contact {
        Contact::Free => (0.0, 0.0),
        Contact::Ramp(side) => {
            let (d, s) = penetration(lim, side, j, jd);
            (
                lim.stop_stiffness + lim.stop_damping * s.abs() / DAMPING_RAMP,
                lim.stop_damping * (d / DAMPING_RAMP).abs(),
            )
        }
        Contact::Full(_) => (lim.stop_stiffness, lim.stop_damping),
    }
}

/// A continuous function of the state, in radians, that is >= 0 while the stop stays
/// on the branch `contact` and < 0 once it has left it (only its sign and zero crossing
/// matter: it guides the search for the switching instant).
#[inline(always)]
pub fn branch_margin(lim: &JointLimits, contact: Contact, j: f64, jd: f64) -> f64 {
    // The push as the depth at which the spring alone would push as hard.
    let reach = |w: f64, d: f64, s: f64| {
        let p = push(lim, w, d, s);
        if lim.stop_stiffness > 0.0 {
            p / lim.stop_stiffness
        } else {
            p
        }
    };
    match contact {
        Contact::Free => [Side::Upper, Side::Lower]
            .map(|side| {
                let (d, s) = penetration(lim, side, j, jd);
                // Within the limit: the depth still to go. Past it: released while the
                // push is negative; at the limit both are zero.
                if d <= 0.0 {
                    -d
                } else {
                    (-d).max(-reach((d / DAMPING_RAMP).min(1.0), d, s))
                }
            })
            .into_iter()
            .fold(f64::INFINITY, f64::min),
        Contact::Ramp(side) => {
            let (d, s) = penetration(lim, side, j, jd);
            d.min(reach(d / DAMPING_RAMP, d, s)).min(DAMPING_RAMP - d)
        }
        Contact::Full(side) => {
            let (d, s) = penetration(lim, side, j, jd);
            (d - DAMPING_RAMP).min(reach(1.0, d, s))
        }
    }
}

/// The branch of every joint's stop at physical angles `q` and speeds `v`;
/// all free when the hard stops are off.
#[inline(always)]
pub fn contacts(params: &RobotParams, q: &Vec6, v: &Vec6) -> Contacts {
    if !params.hard_stops {
        return NO_CONTACT;
    }
    let j = physical_to_controller(q);
    let jd = physical_to_controller(v);
    let mut c = NO_CONTACT;
    for i in 0..N_JOINTS {
        c[i] = contact(&params.limits[i], j[i], jd[i]);
    }
    c
}

/// Generalized stop torques on the physical joint axes (N.m) with every stop held on its
/// branch in `contacts`. Takes physical angles and speeds.
#[inline(always)]
pub fn stop_torques_on(params: &RobotParams, contacts: &Contacts, q: &Vec6, v: &Vec6) -> Vec6 {
    if *contacts == NO_CONTACT {
        return Vec6::zeros();
    }
    let j = physical_to_controller(q);
    let jd = physical_to_controller(v);
    // A plain loop: `Vec6::from_fn` with this closure stayed a call to a function compiled
    // for the baseline, outside the AVX2 compilation (seen in the disassembly).
    let mut on_controller = Vec6::zeros();
    for i in 0..N_JOINTS {
        on_controller[i] = branch_torque(&params.limits[i], contacts[i], j[i], jd[i]);
    }
    controller_forces_to_physical(&on_controller)
}

/// Generalized stop torques on the physical joint axes (N.m); zero when the hard stops
/// are off. Takes physical angles and speeds.
#[inline(always)]
pub fn stop_torques(params: &RobotParams, q: &Vec6, v: &Vec6) -> Vec6 {
    stop_torques_on(params, &contacts(params, q, v), q, v)
}

/// The smallest [`branch_margin`] of the six joints for the branches `contacts`: >= 0
/// while every stop stays on its branch.
pub fn contact_margin(params: &RobotParams, contacts: &Contacts, q: &Vec6, v: &Vec6) -> f64 {
    if !params.hard_stops {
        return f64::INFINITY;
    }
    let j = physical_to_controller(q);
    let jd = physical_to_controller(v);
    (0..N_JOINTS).map(|i| branch_margin(&params.limits[i], contacts[i], j[i], jd[i])).fold(f64::INFINITY, f64::min)
}

/// Elastic energy stored in the stop springs (J), physical angles.
pub fn stop_energy(params: &RobotParams, q: &Vec6) -> f64 {
    if !params.hard_stops {
        return 0.0;
    }
    let j = physical_to_controller(q);
    (0..N_JOINTS)
        .map(|i| {
            let lim = &params.limits[i];
            let past = (j[i] - lim.upper).max(0.0) + (lim.lower - j[i]).max(0.0);
            0.5 * lim.stop_stiffness * past * past
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::test_support::pseudo_random_vec6;

    /// The torque as it was written before the branches: the piecewise function itself.
    fn piecewise(lim: &JointLimits, j: f64, jd: f64) -> f64 {
        let damping = |depth: f64| lim.stop_damping * (depth / DAMPING_RAMP).min(1.0) * jd;
        if j > lim.upper {
            let depth = j - lim.upper;
            (-lim.stop_stiffness * depth - damping(depth)).min(0.0)
        } else if j < lim.lower {
            let depth = lim.lower - j;
            (lim.stop_stiffness * depth - damping(depth)).max(0.0)
        } else {
            0.0
        }
    }

    /// States around both stops of every joint: inside, in the ramp, past it, entering,
    /// leaving slowly (pushed) and fast (released).
    fn states_near_the_stops(params: &RobotParams) -> Vec<(usize, f64, f64)> {
        let mut seed = 7;
        let mut out = Vec::new();
        for _ in 0..400 {
            let depth = pseudo_random_vec6(&mut seed, 3.0 * DAMPING_RAMP);
            let speed = pseudo_random_vec6(&mut seed, 2.0);
            for i in 0..N_JOINTS {
                let lim = &params.limits[i];
                out.push((i, lim.upper + depth[i], speed[i]));
                out.push((i, lim.lower - depth[i], speed[i] * 0.01));
            }
        }
        out
    }

    #[test]
    fn the_branch_the_state_is_on_gives_the_piecewise_torque_to_the_bit() {
        let p = RobotParams::default();
        let mut seen = std::collections::HashSet::new();
        for (i, j, jd) in states_near_the_stops(&p) {
            let lim = &p.limits[i];
            let c = contact(lim, j, jd);
            seen.insert(format!("{c:?}"));
            let (ours, theirs) = (stop_torque(lim, j, jd), piecewise(lim, j, jd));
            assert!(ours == theirs, "joint {i}, j {j}, jd {jd}, {c:?}: {ours} vs {theirs}");
            assert!(branch_margin(lim, c, j, jd) >= 0.0, "joint {i}, j {j}, jd {jd}, {c:?}");
        }
        assert_eq!(seen.len(), 5, "every branch must be reached: {seen:?}");
    }

    #[test]
    fn the_margin_is_negative_exactly_off_the_branch_and_continuous_across_switches() {
        let p = RobotParams::default();
        let branches = [
            Contact::Free,
            Contact::Ramp(Side::Upper),
            Contact::Full(Side::Upper),
            Contact::Ramp(Side::Lower),
            Contact::Full(Side::Lower),
        ];
        for (i, j, jd) in states_near_the_stops(&p) {
            let lim = &p.limits[i];
            let on = contact(lim, j, jd);
            for b in branches {
                let m = branch_margin(lim, b, j, jd);
                assert_eq!(m >= 0.0, b == on, "joint {i}, j {j}, jd {jd}: on {on:?}, margin of {b:?} = {m}");
            }
        }
        // Continuity: along a path into the upper stop of J2 and out again, the margin of
        // the branch left goes through zero, not across a jump.
        let lim = &p.limits[1];
        for jd in [2.0, 0.3, -0.01, -1.0] {
            let mut previous: Option<(Contact, f64)> = None;
            for k in 0..=4000 {
                let j = lim.upper - DAMPING_RAMP + k as f64 * 1e-6;
                let now = contact(lim, j, jd);
                if let Some((before, _)) = previous.filter(|(b, _)| *b != now) {
                    let at = branch_margin(lim, before, j, jd);
                    // One path step (1e-6 rad) past the switch: a jump would show as ~1e-3.
                    assert!(
                        at < 0.0 && at > -1e-4,
                        "jd {jd}: {before:?} -> {now:?} at j - upper = {}: margin {at}",
                        j - lim.upper
                    );
                }
                previous = Some((now, branch_margin(lim, now, j, jd)));
            }
        }
    }

    #[test]
    fn switched_off_stops_have_no_contact_and_no_torque() {
        let p = RobotParams { hard_stops: false, ..Default::default() };
        let q = Vec6::repeat(10.0);
        let speed = Vec6::repeat(3.0);
        assert_eq!(contacts(&p, &q, &speed), NO_CONTACT);
        assert_eq!(stop_torques(&p, &q, &speed), Vec6::zeros());
        assert_eq!(contact_margin(&p, &NO_CONTACT, &q, &speed), f64::INFINITY);
    }
}
