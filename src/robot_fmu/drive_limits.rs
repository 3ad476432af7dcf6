//! The drives deliver the commanded torques within their peak torques, as a servo
//! amplifier limits its current; which drives are limited, their FMU-state codes, the
//! warning of a limiting that begins, and model exchange's event indicators of the limits.
//!
//! In model exchange's Continuous-Time Mode the limiting is a frozen relation: each drive
//! stays on the side of its peak torque it was on at the last event, delivering the command
//! within the peak or the peak of that side (`drive[i].saturated` is a discrete variable,
//! which changes at events only), and event indicators locate the command leaving that side.

use std::fmt;

use am100ib::robot::{SaturationEpisodes, TorqueLimits, Vec6, N_JOINTS};

/// The drives' limiting: the FMU state `drives.side[i]` and the episodes of the warnings.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Drives {
    /// The side of its peak torque each drive is on: +1 limited at `+peak`, -1 at `-peak`,
    /// 0 within (`drive[i].saturated` is its being non-zero). Held in model exchange's
    /// Continuous-Time Mode.
    pub side: [i32; N_JOINTS],
    /// The limiting episodes, for their reports, and those begun since the last report.
    episodes: SaturationEpisodes,
    begun: [bool; N_JOINTS],
}

impl Drives {
    /// The torques the drives deliver for `command`, within `limits`. Out of
    /// Continuous-Time Mode the sides follow the command and the beginning episodes are
    /// recorded for [`Drives::report`]; in it (`held`) the sides are those of the last event.
    pub fn deliver(&mut self, limits: &TorqueLimits, command: &Vec6, held: bool) -> Vec6 {
        if held {
            let side = &self.side;
            return Vec6::from_fn(|i, _| if side[i] == 0 { command[i] } else { side[i] as f64 * limits.peak[i] });
        }
        let s = limits.saturate(command);
        self.side = sides_of(limits, command);
        let begun = self.episodes.update(&s.active);
        for (pending, now) in self.begun.iter_mut().zip(begun) {
            *pending |= now;
        }
        s.torque
    }

    /// Logs the warning of each limiting begun since the last report, once.
    pub fn report(&mut self, limits: &TorqueLimits, command: &Vec6, log: &mut dyn FnMut(&dyn fmt::Display)) {
        for axis in 0..N_JOINTS {
            if std::mem::take(&mut self.begun[axis]) {
                log(&SaturationBegins { axis, command: command[axis], peak: limits.peak[axis] });
            }
        }
    }

    /// After a restored FMU state: `Err` naming a side that is none; else the episodes
    /// are those of the restored sides, reported when they began.
    pub fn restored(&mut self) -> Result<(), String> {
        if let Some(i) = self.side.iter().position(|s| !(-1..=1).contains(s)) {
            return Err(format!("drives.side[{}] = {} is not a side (-1, 0, 1)", i + 1, self.side[i]));
        }
        self.episodes.update(&self.side.map(|s| s != 0));
        Ok(())
    }

    /// Forget the episodes begun before a restored state (call after [`Drives::deliver`]).
    pub fn forget_begun(&mut self) {
        self.begun = [false; N_JOINTS];
    }

    /// Event indicators 7..12: how far each drive's command is inside the side of its peak
    /// torque the drive is held on, positive while it stays there: `peak - |torque|`
    /// within, `torque - peak` at `+peak`, `-torque - peak` at `-peak` (1 for a drive
    /// without a limit).
    pub fn margins(&self, limits: &TorqueLimits, command: &Vec6) -> [f64; N_JOINTS] {
        let peak = &limits.peak;
        std::array::from_fn(|i| match self.side[i] {
            _ if !peak[i].is_finite() => 1.0,
            0 => peak[i] - command[i].abs(),
            side => side as f64 * command[i] - peak[i],
        })
    }
}

/// The side of its peak torque each drive's `command` is on (see [`Drives::side`]).
pub fn sides_of(limits: &TorqueLimits, command: &Vec6) -> [i32; N_JOINTS] {
    let active = limits.saturate(command).active;
    std::array::from_fn(|i| match (active[i], command[i] > 0.0) {
        (false, _) => 0,
        (true, true) => 1,
        (true, false) => -1,
    })
}

/// The warning of a drive whose limiting begins, formatted only when it is logged.
struct SaturationBegins {
    axis: usize,
    command: f64,
    peak: f64,
}

impl fmt::Display for SaturationBegins {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.axis + 1;
        write!(
            f,
            "drive[{n}].torque = {} N.m is beyond drive[{n}].peakTorque = {} N.m: drive {n} delivers {} N.m \
             (drive[{n}].saturated = true) until the command is back within its peak torque (logged once per episode)",
            self.command,
            self.peak,
            self.peak.copysign(self.command)
        )
    }
}
