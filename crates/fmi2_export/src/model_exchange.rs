//! Model exchange (FMI 2.0 chapter 3) in the generic layer: the continuous-state layout a
//! variable table declares, the checked implementation of the ten model-exchange
//! functions on an [`Instance`], and their C entry points (exported by
//! [`export_fmi2_model_exchange!`](crate::export_fmi2_model_exchange)).
//!
//! The common functions (get/set, FMU states, initialization, terminate, reset) are the
//! co-simulation layer's, with the model-exchange states in their masks
//! (`state_machine`); `fmi2ExitInitializationMode` enters Event Mode.
#![allow(clippy::missing_safety_doc)]

pub use super::continuous_states::{continuous_states, ContinuousState};
use super::entry::{enter, slice, slice_mut};
use super::instance::Instance;
use super::model::{ModelExchange, StepEvent};
use super::state_machine::{Call, State};
use super::types::*;

use fmi2Status::fmi2OK;

impl<M: ModelExchange> Instance<M> {
    fn state_count(&self) -> usize {
        self.nominals.len()
    }

    /// `Err` with the message when `n` is not the number of continuous states.
    fn check_count(&self, what: &str, n: usize, expected: usize) -> Result<(), String> {
        if n == expected {
            Ok(())
        } else {
            Err(format!("{what} = {n}, but this FMU has {expected}"))
        }
    }

    pub fn enter_event_mode(&mut self) -> fmi2Status {
        self.model.enter_event_mode();
        self.report(Call::EnterEventMode);
        self.layer.state = State::EventMode;
        fmi2OK
    }

    pub fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> fmi2Status {
        let i = self.model.new_discrete_states();
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: i.new_discrete_states_needed as fmi2Boolean,
            terminateSimulation: i.terminate_simulation as fmi2Boolean,
            nominalsOfContinuousStatesChanged: i.nominals_of_continuous_states_changed as fmi2Boolean,
            valuesOfContinuousStatesChanged: i.values_of_continuous_states_changed as fmi2Boolean,
            nextEventTimeDefined: i.next_event_time.is_some() as fmi2Boolean,
            nextEventTime: i.next_event_time.unwrap_or(0.0),
        };
        fmi2OK
    }

    pub fn enter_continuous_time_mode(&mut self) -> fmi2Status {
        self.model.enter_continuous_time_mode();
        self.layer.state = State::ContinuousTimeMode;
        fmi2OK
    }

    pub fn completed_integrator_step(&mut self) -> StepEvent {
        self.model.completed_integrator_step()
    }

    pub fn set_time(&mut self, time: f64) -> fmi2Status {
        if !time.is_finite() {
            return self.fail(Call::SetTime, format_args!("time must be finite, got {time}"));
        }
        self.model.set_time(time);
        fmi2OK
    }

    /// `fmi2SetContinuousStates`: every value checked finite before any is written.
    ///
    /// A state that is not finite comes from an integrator's step the dynamics could not
    /// follow, so it is discarded rather than an error: `fmi2Discard` asks a model-exchange
    /// master to retry with a smaller step (FMI 2.0, section 2.1.3). The instance keeps its
    /// earlier states and its mode, and refuses its derivatives and event indicators with
    /// `fmi2Discard` until finite states are set (`Instance::states_discarded`).
    pub fn set_continuous_states(&mut self, x: &[f64]) -> fmi2Status {
        let call = Call::SetContinuousStates;
        if let Err(e) = self.check_count("nx", x.len(), self.state_count()) {
            return self.fail(call, e);
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let name = self.state_name(k);
            self.states_discarded = true;
            return self.discard(
                call,
                format_args!(
                    "x[{k}] ({name}) = {} is not finite: the state vector is discarded and the earlier states \
                     are kept (retry with a smaller step)",
                    x[k]
                ),
            );
        }
        self.states_discarded = false;
        self.model.set_continuous_states(x);
        fmi2OK
    }

    /// Refuses `call` with `fmi2Discard` while the last state vector was discarded.
    fn refuse_after_discarded_states(&mut self, call: Call) -> Option<fmi2Status> {
        self.states_discarded.then(|| {
            self.discard(
                call,
                "the last fmi2SetContinuousStates was discarded (a state not finite), so the instance is still \
                 at its earlier states: set finite states first (retry with a smaller step)",
            )
        })
    }

    /// The name of state `k` of the vector, for messages.
    fn state_name(&self, k: usize) -> String {
        let vrs = continuous_states(&self.table.variables());
        vrs.get(k).and_then(|s| self.table.lookup(s.state)).map_or_else(String::new, |r| r.variable.name.clone())
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> fmi2Status {
        let call = Call::GetDerivatives;
        if let Err(e) = self.check_count("nx", dx.len(), self.state_count()) {
            return self.fail(call, e);
        }
        if let Some(status) = self.refuse_after_discarded_states(call) {
            return status;
        }
        if let Err(e) = self.model.derivatives(dx) {
            return self.fail(call, e);
        }
        // Finite states whose derivatives are not (an overflow far outside the model's
        // range): the model equations cannot be evaluated there, so a smaller step is asked.
        if let Some(k) = dx.iter().position(|d| !d.is_finite()) {
            let name = self.state_name(k);
            return self.discard(
                call,
                format_args!("the derivative of x[{k}] ({name}) is {} here: retry with a smaller step", dx[k]),
            );
        }
        fmi2OK
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> fmi2Status {
        let n = M::MODEL_EXCHANGE.map_or(0, |i| i.event_indicators);
        if let Err(e) = self.check_count("ni", z.len(), n) {
            return self.fail(Call::GetEventIndicators, e);
        }
        if let Some(status) = self.refuse_after_discarded_states(Call::GetEventIndicators) {
            return status;
        }
        self.model.event_indicators(z);
        fmi2OK
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> fmi2Status {
        if let Err(e) = self.check_count("nx", x.len(), self.state_count()) {
            return self.fail(Call::GetContinuousStates, e);
        }
        self.model.continuous_states(x);
        fmi2OK
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> fmi2Status {
        if let Err(e) = self.check_count("nx", out.len(), self.state_count()) {
            return self.fail(Call::GetNominalsOfContinuousStates, e);
        }
        out.copy_from_slice(&self.nominals);
        fmi2OK
    }
}

// ---------------------------------------------------------------------------
// The C entry points (see `api` for what every entry point does).

pub unsafe fn enter_event_mode<M: ModelExchange>(c: fmi2Component) -> fmi2Status {
    enter::<M>(c, Call::EnterEventMode, String::new, Instance::enter_event_mode)
}

pub unsafe fn new_discrete_states<M: ModelExchange>(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status {
    let call = Call::NewDiscreteStates;
    enter::<M>(
        c,
        call,
        || format!("eventInfo={info:?}"),
        |inst| unsafe {
            match info.as_mut() {
                Some(info) => inst.new_discrete_states(info),
                None => inst.fail(call, "eventInfo is NULL"),
            }
        },
    )
}

pub unsafe fn enter_continuous_time_mode<M: ModelExchange>(c: fmi2Component) -> fmi2Status {
    enter::<M>(c, Call::EnterContinuousTimeMode, String::new, Instance::enter_continuous_time_mode)
}

pub unsafe fn completed_integrator_step<M: ModelExchange>(
    c: fmi2Component,
    no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    let call = Call::CompletedIntegratorStep;
    enter::<M>(
        c,
        call,
        || format!("noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior_to_current_point}"),
        |inst| unsafe {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return inst.fail(call, "enterEventMode or terminateSimulation is NULL");
            }
            let event = inst.completed_integrator_step();
            *enter_event_mode = event.enter_event_mode as fmi2Boolean;
            *terminate_simulation = event.terminate_simulation as fmi2Boolean;
            fmi2OK
        },
    )
}

pub unsafe fn set_time<M: ModelExchange>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    enter::<M>(c, Call::SetTime, || format!("time={time}"), |inst| inst.set_time(time))
}

pub unsafe fn set_continuous_states<M: ModelExchange>(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
    let call = Call::SetContinuousStates;
    enter::<M>(
        c,
        call,
        || format!("nx={nx}"),
        |inst| unsafe {
            match slice(x, nx) {
                Some(x) => inst.set_continuous_states(x),
                None => inst.fail(call, format_args!("x is NULL (nx = {nx})")),
            }
        },
    )
}

/// The common frame of the four functions that fill an array of `n` Reals.
unsafe fn fill<M: ModelExchange>(
    c: fmi2Component,
    call: Call,
    out: *mut fmi2Real,
    n: usize,
    what: &'static str,
    body: impl FnOnce(&mut Instance<M>, &mut [f64]) -> fmi2Status,
) -> fmi2Status {
    enter::<M>(
        c,
        call,
        || format!("n={n}"),
        |inst| unsafe {
            match slice_mut(out, n) {
                Some(out) => body(inst, out),
                None => inst.fail(call, format_args!("{what} is NULL (n = {n})")),
            }
        },
    )
}

pub unsafe fn get_derivatives<M: ModelExchange>(c: fmi2Component, dx: *mut fmi2Real, nx: usize) -> fmi2Status {
    fill::<M>(c, Call::GetDerivatives, dx, nx, "derivatives", Instance::get_derivatives)
}

pub unsafe fn get_event_indicators<M: ModelExchange>(c: fmi2Component, z: *mut fmi2Real, ni: usize) -> fmi2Status {
    fill::<M>(c, Call::GetEventIndicators, z, ni, "eventIndicators", Instance::get_event_indicators)
}

pub unsafe fn get_continuous_states<M: ModelExchange>(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
    fill::<M>(c, Call::GetContinuousStates, x, nx, "x", Instance::get_continuous_states)
}

pub unsafe fn get_nominals_of_continuous_states<M: ModelExchange>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    fill::<M>(c, Call::GetNominalsOfContinuousStates, x_nominal, nx, "x_nominal", Instance::get_nominals)
}
