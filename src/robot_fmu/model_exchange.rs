//! The robot in model exchange: its continuous states, their derivatives, and the hard
//! stops' switches and the drives' limits as event indicators.
//!
//! The state vector (the order of `<ModelStructure>/<Derivatives>`, derivatives by value
//! reference): the six joint angles and the six speeds in the controller convention (the
//! variables `joint[i].angle` and `joint[i].speed`, whose derivatives are
//! `joint[i].speed` and `joint[i].acceleration`), then the integrals of
//! [`super::outputs::OUTPUTS`] in value-reference order (`drives.energy`, `friction.energy`,
//! `stops.work`, `drives.electricalEnergy`, `drives.copperLoss`, derivatives `der(...)`). The
//! derivatives are [`Rate::from_evaluation`], the rates the co-simulation integrator
//! integrates ([`Rate::of`]), so both interfaces integrate the same equations; every energy
//! book of co-simulation is a state here, none is co-simulation only.
//!
//! # Hard stops
//! A stop's torque is one of three smooth branches of the state (`robot::hard_stops`)
//! with a kink at each switch: the torque, hence the right-hand side, is continuous there,
//! its derivative is not. The derivatives are always that piecewise function of the state,
//! the branches of the state itself, in either setting of `hardStops.eventIndicators`.
//! With event indicators (the default) each switch is also a state event, so that a
//! variable-step solver stops at the kink instead of stepping over it: between events each
//! stop is held on a branch (`stops_held`), indicator `i` is joint `i`'s margin to the end of
//! that branch (`hard_stops::branch_margin`: positive on the branch, zero at the switch),
//! and `fmi2NewDiscreteStates` moves the stops onto the branches of the state reached. A
//! step event (`fmi2CompletedIntegratorStep`) catches a switch that a master without
//! root finding stepped over. Without event indicators (`false`) the indicators are
//! constant: the solver's step-size control alone meets the kinks.
//!
//! Only the indicators follow the held branches, not the derivatives (FMI's "frozen
//! relations"), because a master may keep its integrator's history across an event: FMI
//! 2.0 lets `fmi2NewDiscreteStates` say only that the states or their nominals changed
//! (`valuesOfContinuousStatesChanged` must be `fmi2False` when no state changed), and some
//! masters re-initialize their solver on nothing else (Reference-FMUs' fmusim with CVODE).
//! Such a solver has stepped past the switch before locating it; with held branches its
//! history beyond the switch would be the old branch's formula extended (a joint passing
//! into its stop with no stop torque), which it then carried on from after the event,
//! failing its error test a few steps later. With the derivatives on the state's own
//! branches, an event changes nothing a solver holds, and a master that restarts after
//! every event (FMPy, OMSimulator) starts afresh at the kink.
//!
//! # Drive limits
//! `drive[i].saturated` is a discrete variable: in Continuous-Time Mode each drive stays
//! on the side of its peak torque it was on at the last event (within: delivering the
//! command; at `+peak` or `-peak`: delivering that), and event indicators 7..12, the
//! command's margin to the end of that side, locate the command leaving it; at the event
//! the sides follow the commands (and a beginning limitation is logged). A command exactly
//! at the peak is within (as in co-simulation), where the indicator is zero.
//!
//! The stops are held from the first event of model exchange on (`fmi2NewDiscreteStates`
//! after initialization, or `fmi2EnterContinuousTimeMode`); co-simulation never holds
//! them, its integrator locates the switches itself. The outputs are those of
//! co-simulation at the current states: `joint[i].acceleration` is what
//! `fmi2GetDerivatives` returns.

use super::drive_limits::sides_of;
use super::held_stops::{codes_of, contact_code, held_contacts};
use super::model::RobotFmu;
use super::outputs::integrals;
use am100ib::robot::{
    controller_to_physical,
    hard_stops::{branch_margin, contacts},
    physical_to_controller, Vec6, N_JOINTS,
};
use fmi2_export::{EventInfo, ModelError, ModelExchange, StepEvent};

/// How far ahead (s) an event looks for the branch a stop enters when the solver located
/// its switch to the bit, the state exactly on the boundary (where [`contacts`] still
/// gives the old branch): far below the time a stop takes to cross its damping ramp
/// (about 0.2 ms at 3 rad/s), far above the time resolution of a located root.
const SWITCH_LOOKAHEAD: f64 = 1e-9;

impl RobotFmu {
    /// At an event: move every stop that reached the end of its held branch onto the
    /// branch the motion enters. A stop whose margin is zero (the switch located to the
    /// bit) is still on the old branch by [`contacts`]; it takes the branch of the state
    /// [`SWITCH_LOOKAHEAD`] later.
    fn switch_held_contacts(&mut self) {
        let now = self.state_contacts();
        let held = held_contacts(&self.stops_held).unwrap_or(now);
        let ahead = self.rates().map(|r| {
            let s = self.state.advanced(SWITCH_LOOKAHEAD, &r);
            contacts(&self.system.params, &s.q, &s.v)
        });
        let j = physical_to_controller(&self.state.q);
        let jd = physical_to_controller(&self.state.v);
        for i in 0..N_JOINTS {
            let at_switch = branch_margin(&self.system.params.limits[i], held[i], j[i], jd[i]) <= 0.0;
            let next = match ahead {
                Some(ahead) if now[i] == held[i] && at_switch => ahead[i],
                _ => now[i],
            };
            self.stops_held[i] = contact_code(next);
        }
    }

    /// Whether the stop switches are events (model exchange with event indicators): the
    /// indicators follow the branches the stops are held on between events.
    fn switches_are_events(&self) -> bool {
        self.event_indicators && self.system.params.hard_stops
    }

    /// Hold the stops on the branches of the current state, unless they are held already.
    fn hold_contacts(&mut self) {
        if self.switches_are_events() && held_contacts(&self.stops_held).is_none() {
            self.stops_held = codes_of(&self.state_contacts());
            self.changed();
        }
    }
}

impl ModelExchange for RobotFmu {
    fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    fn continuous_states(&self, x: &mut [f64]) {
        let (angle, rest) = x.split_at_mut(N_JOINTS);
        let (speed, integral) = rest.split_at_mut(N_JOINTS);
        angle.copy_from_slice(physical_to_controller(&self.state.q).as_slice());
        speed.copy_from_slice(physical_to_controller(&self.state.v).as_slice());
        for (x, integral) in integral.iter_mut().zip(integrals()) {
            *x = (integral.state.get)(&self.state);
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        let s = &mut self.state;
        s.q = controller_to_physical(&Vec6::from_column_slice(&x[..N_JOINTS]));
        s.v = controller_to_physical(&Vec6::from_column_slice(&x[N_JOINTS..2 * N_JOINTS]));
        for (&x, integral) in x[2 * N_JOINTS..].iter().zip(integrals()) {
            *(integral.state.get_mut)(s) = x;
        }
        self.changed();
    }

    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        let r = self.rates().ok_or_else(|| ModelError("the inertia matrix is not positive definite".into()))?;
        let (angle, rest) = dx.split_at_mut(N_JOINTS);
        let (speed, integral) = rest.split_at_mut(N_JOINTS);
        angle.copy_from_slice(physical_to_controller(&r.q).as_slice());
        speed.copy_from_slice(physical_to_controller(&r.v).as_slice());
        for (dx, integral) in integral.iter_mut().zip(integrals()) {
            *dx = (integral.rate)(&r);
        }
        Ok(())
    }

    fn event_indicators(&self, z: &mut [f64]) {
        let (stops, drives) = z.split_at_mut(N_JOINTS);
        if self.switches_are_events() {
            // Before the first event: the margins of the state's branches.
            let held = held_contacts(&self.stops_held).unwrap_or_else(|| self.state_contacts());
            let j = physical_to_controller(&self.state.q);
            let jd = physical_to_controller(&self.state.v);
            for i in 0..N_JOINTS {
                stops[i] = branch_margin(&self.system.params.limits[i], held[i], j[i], jd[i]);
            }
        } else {
            stops.fill(1.0);
        }
        drives.copy_from_slice(&self.drives.margins(&self.params.drive_limits, &self.drive_torque));
    }

    fn enter_event_mode(&mut self) {
        // Discrete variables may change again: drive[i].saturated follows the commands.
        self.continuous_time = false;
        self.apply_drive_limits();
        self.changed();
    }

    fn new_discrete_states(&mut self) -> EventInfo {
        if self.switches_are_events() {
            self.switch_held_contacts();
            self.changed();
        }
        EventInfo::default()
    }

    fn enter_continuous_time_mode(&mut self) {
        // A master that skipped the event iteration after initialization.
        self.hold_contacts();
        self.continuous_time = true;
    }

    fn completed_integrator_step(&mut self) -> StepEvent {
        // A switch the master stepped over without locating it: catch up at an event now.
        let stop_switched =
            self.switches_are_events() && held_contacts(&self.stops_held).is_some_and(|h| h != self.state_contacts());
        let limiting_changed = sides_of(&self.params.drive_limits, &self.drive_torque) != self.drives.side;
        StepEvent { enter_event_mode: stop_switched || limiting_changed, terminate_simulation: false }
    }
}
