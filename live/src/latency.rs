//! Command to drive torque: how long a command that changes the motion takes from its
//! WebSocket read to the end of the first closed-loop step whose drive torque it changed.
//!
//! The server stamps each command as it reads it ([`Queued`]); the stamp crosses the loop's
//! bounded channel with it. A command that changes the pendant's activity (a jog from rest, a
//! release, a move, an experiment, a redirected jog) is applied before step `k`, but step `k`
//! still sets the controller's reference as it was (the pendant moves its reference on at the
//! end of a step, before the command): the first torque computed from the changed reference is
//! that of the first step whose reference differs from the one step `k` sets (`k + 1`, unless
//! the change takes longer to show).
//! [`CommandLatency`] keeps the commands waiting for that step (a fixed array) and records
//! their latencies into a fixed histogram when it ends, so nothing allocates per step.
//! Commands that change nothing (the repeats of a held jog, a heartbeat, an override) are not
//! counted; a changing command whose reference does not change within [`GIVE_UP`] steps (a
//! jog against a limit it already stands at) is counted as `unchanged`, not as a latency.

use std::time::Instant;

use crate::pacing::Histogram;
use crate::protocol::Command;

/// A command and when the server read it (the moment the runner received it).
#[derive(Debug, Clone, PartialEq)]
pub struct Queued {
    pub command: Command,
    pub received: Instant,
}

impl Queued {
    /// `command` received now.
    pub fn now(command: Command) -> Queued {
        Queued { command, received: Instant::now() }
    }
}

/// Commands waiting for their first changed torque at most (more at once: `dropped`).
pub const PENDING: usize = 8;
/// Steps after which a waiting command whose reference has not changed is given up.
pub const GIVE_UP: u32 = 100;

/// The pendant's external reference as set on the controller (angles, speeds, accelerations:
/// `closed_loop::external_reference`).
pub type Reference = [f64; 18];

/// A command waiting for its step: when it was read, the reference the controller was to
/// get next without it, and the steps since.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Waiting {
    received: Instant,
    before: Reference,
    steps: u32,
}

/// The command to drive torque figures and the commands waiting for their step.
#[derive(Debug, Clone, Default)]
pub struct CommandLatency {
    pub histogram: Histogram,
    pending: [Option<Waiting>; PENDING],
    /// Commands given up (no changed reference within [`GIVE_UP`] steps).
    pub unchanged: u64,
    /// Commands not kept (more than [`PENDING`] waiting at once).
    pub dropped: u64,
}

impl CommandLatency {
    /// Some command waits for its step (the loop reads the clock at a step's end only then).
    pub fn waiting(&self) -> bool {
        self.pending.iter().any(Option::is_some)
    }

    /// A command read at `received` changed the pendant's activity; `before` is the reference
    /// the next step sets (the pendant moved it on at the end of the last step, before the
    /// command).
    pub fn changed(&mut self, received: Instant, before: &Reference) {
        match self.pending.iter_mut().find(|p| p.is_none()) {
            Some(slot) => *slot = Some(Waiting { received, before: *before, steps: 0 }),
            None => self.dropped += 1,
        }
    }

    /// A step ended at `end` having set `reference` on the controller (and the torque computed
    /// from it on the robot): the latency of each waiting command whose reference it changed.
    pub fn stepped(&mut self, end: Instant, reference: &Reference) {
        for slot in self.pending.iter_mut() {
            if let Some(w) = slot {
                w.steps += 1;
                if reference != &w.before {
                    self.histogram.record(end.saturating_duration_since(w.received).as_nanos() as u64);
                    *slot = None;
                } else if w.steps >= GIVE_UP {
                    self.unchanged += 1;
                    *slot = None;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_latency_when_the_reference_changes_and_none_before() {
        let mut l = CommandLatency::default();
        let t0 = Instant::now();
        let rest = [0.0; 18];
        let mut moving = rest;
        moving[6] = 1e-4;
        l.changed(t0, &rest);
        l.changed(t0 + Duration::from_micros(100), &rest);
        // The step of the command still sets the old reference: no sample yet.
        l.stepped(t0 + Duration::from_micros(900), &rest);
        assert_eq!(l.histogram.count(), 0);
        l.stepped(t0 + Duration::from_micros(1900), &moving);
        assert_eq!(l.histogram.count(), 2);
        assert_eq!(l.histogram.max_us(), 1900.0);
        assert_eq!(l.histogram.quantile_us(0.5), 1801.0, "1800 us, to its bin's upper edge");
        // Nothing waits: later steps record nothing.
        l.stepped(t0 + Duration::from_micros(2900), &rest);
        assert_eq!((l.histogram.count(), l.unchanged, l.dropped), (2, 0, 0));
    }

    #[test]
    fn a_command_that_changes_no_reference_is_given_up_and_extra_ones_dropped() {
        let mut l = CommandLatency::default();
        let t0 = Instant::now();
        let rest = [0.0; 18];
        for _ in 0..PENDING + 1 {
            l.changed(t0, &rest);
        }
        for k in 0..GIVE_UP {
            l.stepped(t0 + Duration::from_millis(k as u64 + 1), &rest);
        }
        assert_eq!((l.histogram.count(), l.unchanged, l.dropped), (0, PENDING as u64, 1));
    }
}
