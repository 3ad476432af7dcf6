//! The reference from outside: `reference.source` chooses between the controller's built-in
//! trajectory (0, the default: every existing use unchanged) and a reference streamed by the
//! master (1: a jog or a pose stream, as `live/` sends), given as inputs per axis
//! `reference[i].external.angle`, `.speed` and `.acceleration` (controller angles).
//!
//! What the controller makes of an external reference, as of its trajectory:
//! - inputs set at a communication point `t_k` are the reference at `t_k`: the law on the
//!   measurement against it (a sequential master's torque);
//! - after a step `t -> t + h` the reference at `t + h` is the one set at `t` carried on by
//!   its speed and acceleration (`angle + speed h + acceleration h^2 / 2`,
//!   `speed + acceleration h`): the torque a Jacobi master holds next, which the next
//!   inputs replace in a sequential master;
//! - the start-up rule: the loop starts at rest on the external angles set when
//!   initialization ends (the master sets them to the robot's start pose), and inputs set at
//!   the start time do not count, as with the trajectory.
//!
//! The controller follows what it is given within the drives' peak torques; keeping the
//! reference within the joint limits and speeds is the master's job (the live runner's jog
//! does it). The outputs `reference[i].angle`, `.speed` and `tracking[i].error` then show the
//! external reference.
//!
//! Value references 4000..4999 (the built-in modes keep theirs):
//!
//! | vr | variables |
//! |---|---|
//! | 4000 | parameter `reference.source` (Integer): 0 trajectory, 1 external |
//! | 4011.., 4021.., 4031.. | inputs `reference[i].external.angle`, `.speed`, `.acceleration` |

use crate::shared_variables::{element, j3_note};
use crate::units as u;
use am100ib::control::Reference;
use am100ib::robot::{Vec6, N_JOINTS};
use fmi2_export::table::{ElementPlace, Place, Table};

pub const VR_SOURCE: u32 = 4000;
pub const VR_ANGLE: u32 = 4010;
pub const VR_SPEED: u32 = 4020;
pub const VR_ACCELERATION: u32 = 4030;

/// `reference.source = 0`: the built-in trajectory.
pub const SOURCE_TRAJECTORY: i32 = 0;
/// `reference.source = 1`: the inputs `reference[i].external.*`.
pub const SOURCE_EXTERNAL: i32 = 1;

/// The external reference as last set (controller angles, SI).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct External {
    pub angle: Vec6,
    pub speed: Vec6,
    pub acceleration: Vec6,
}

impl External {
    /// The reference `dt` after the time it was set at, carried on by its speed and
    /// acceleration (constant acceleration).
    pub fn ahead(&self, dt: f64) -> Reference {
        let angle = self.angle + self.speed * dt + self.acceleration * (0.5 * dt * dt);
        (angle, self.speed + self.acceleration * dt, self.acceleration)
    }
}

/// The external inputs of the axis of index `i` (from 0): angle, speed, acceleration.
/// Outputs computed from the reference depend on them (directly, when `reference.source = 1`).
pub fn inputs_of_axis(i: usize) -> [u32; 3] {
    [element(VR_ANGLE, i), element(VR_SPEED, i), element(VR_ACCELERATION, i)]
}

/// Every external input.
pub fn inputs() -> Vec<u32> {
    (0..N_JOINTS).flat_map(inputs_of_axis).collect()
}

/// Declares `reference.source`, held at `source` in the model data `D`.
pub fn declare_source<D: 'static>(t: &mut Table<D>, source: Place<D, i32>) {
    t.parameter("reference.source", VR_SOURCE)
        .description(
            "where the reference comes from: 0 = the built-in trajectory (trajectory.*), \
1 = the inputs reference[i].external.angle/speed/acceleration, set by the master at every communication point \
(a jog or a pose stream)",
        )
        .start(SOURCE_TRAJECTORY)
        .rule(|s: i32| {
            if s == SOURCE_TRAJECTORY || s == SOURCE_EXTERNAL {
                Ok(())
            } else {
                Err("0 is the built-in trajectory, 1 the external reference inputs".into())
            }
        })
        .stored(source);
}

/// Declares the external reference inputs, held in the [`External`] that `external` /
/// `external_mut` reach in the model data `D`.
pub fn declare_inputs<D: 'static>(
    t: &mut Table<D>,
    external: fn(&D) -> &External,
    external_mut: fn(&mut D) -> &mut External,
) {
    let note = "; used when reference.source = 1, the reference at the communication point it is set at";
    let field = |read: fn(&External) -> &Vec6, write: fn(&mut External) -> &mut Vec6| {
        ElementPlace::new(move |m: &D, i| read(external(m))[i], move |m: &mut D, i| &mut write(external_mut(m))[i])
    };
    for (vr, what, unit, place) in [
        (VR_ANGLE, "angle", u::ANGLE, field(|e| &e.angle, |e| &mut e.angle)),
        (VR_SPEED, "speed", u::ANGULAR_VELOCITY, field(|e| &e.speed, |e| &mut e.speed)),
        (VR_ACCELERATION, "acceleration", u::ANGULAR_ACCELERATION, field(|e| &e.acceleration, |e| &mut e.acceleration)),
    ] {
        t.input(&format!("reference[{{i}}].external.{what}"), vr)
            .elements(N_JOINTS)
            .unit(unit)
            .description_per_element(move |i| {
                let joint = i + 1;
                format!("external reference {what} of J{joint}{}{note}", j3_note(joint))
            })
            .start(0.0)
            .stored_per_element(place);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ahead_is_constant_acceleration() {
        let e = External { angle: Vec6::repeat(1.0), speed: Vec6::repeat(2.0), acceleration: Vec6::repeat(4.0) };
        let (a, v, acc) = e.ahead(0.5);
        assert_eq!((a[0], v[0], acc[0]), (1.0 + 1.0 + 0.5, 4.0, 4.0));
        assert_eq!(e.ahead(0.0), (e.angle, e.speed, e.acceleration));
    }
}
