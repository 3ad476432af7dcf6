//! The FMI 2.0 model-exchange conformance matrix: all 44 functions (the 34 of the
//! co-simulation matrix and the 10 of model exchange) called in every state of the
//! model-exchange state machine (FMI 2.0.x section 3.2.3: Instantiated,
//! InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error, Fatal) and with a
//! NULL instance, judged as the co-simulation cells are ([`super::judge`]).
//!
//! The co-simulation functions are refused on a model-exchange instance in every state,
//! and the model-exchange functions on a co-simulation instance
//! ([`walk_refusals_on_co_simulation`]). `Fatal` is reached through a panic injected into
//! `fmi2GetDerivatives` of [`Faulty<M>`].

use std::ptr::null_mut;

use fmi2_export::api;
use fmi2_export::model_exchange as me;
use fmi2_export::state_machine::State;
use fmi2_export::types::fmi2Status::*;
use fmi2_export::types::*;
use fmi2_export::{EventInfo, FmuModel, ModelError, ModelExchange, StepEvent};

use super::*;

/// Columns of [`TABLE`]: `None` is a NULL `fmi2Component`.
pub const COLUMNS: [Option<State>; 8] = [
    None,
    Some(State::Instantiated),
    Some(State::InitializationMode),
    Some(State::EventMode),
    Some(State::ContinuousTimeMode),
    Some(State::Terminated),
    Some(State::Error),
    Some(State::Fatal),
];

const DD: &str = "not supported (providesDirectionalDerivative=false)";
/// A co-simulation function on a model-exchange instance.
const CS_ONLY: &str =
    "not allowed: a function of fmi2CoSimulation and this instance was instantiated as fmi2ModelExchange";
/// A model-exchange function on a co-simulation instance.
pub const ME_ONLY: &str =
    "not allowed: a function of fmi2ModelExchange and this instance was instantiated as fmi2CoSimulation";
const INST: E = To(State::Instantiated);
const INIT: E = To(State::InitializationMode);
const EVENT: E = To(State::EventMode);
const CONT: E = To(State::ContinuousTimeMode);
const TERM: E = To(State::Terminated);
const CS: E = Fails(CS_ONLY);

/// The matrix. Columns: NULL, Instantiated, InitializationMode, EventMode,
/// ContinuousTimeMode, Terminated, Error, Fatal. Arguments are valid (see [`call`]).
#[rustfmt::skip]
pub const TABLE: [(&str, [E; 8]); 44] = [
    ("fmi2GetTypesPlatform",         [Pass, Pass, Pass, Pass, Pass, Pass, Pass, Pass]),
    ("fmi2GetVersion",               [Pass, Pass, Pass, Pass, Pass, Pass, Pass, Pass]),
    ("fmi2Instantiate",              [Pass, Pass, Pass, Pass, Pass, Pass, Pass, Pass]),
    ("fmi2FreeInstance",             [Void, Void, Void, Void, Void, Void, Void, Void]),
    ("fmi2SetDebugLogging",          [Null, Pass, Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2SetupExperiment",          [Null, Pass, No,   No,   No,   No,   No,   No  ]),
    ("fmi2EnterInitializationMode",  [Null, INIT, No,   No,   No,   No,   No,   No  ]),
    ("fmi2ExitInitializationMode",   [Null, No,   EVENT, No,  No,   No,   No,   No  ]),
    ("fmi2Terminate",                [Null, No,   No,   TERM, TERM, No,   No,   No  ]),
    ("fmi2Reset",                    [Null, INST, INST, INST, INST, INST, INST, No  ]),
    ("fmi2GetReal",                  [Null, No,   Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2GetInteger",               [Null, No,   Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2GetBoolean",               [Null, No,   Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2GetString",                [Null, No,   Pass, Pass, Pass, Pass, Pass, No  ]),
    // In ContinuousTimeMode continuous inputs only (real_input() is one).
    ("fmi2SetReal",                  [Null, Pass, Pass, Pass, Pass, No,   No,   No  ]),
    ("fmi2SetInteger",               [Null, Pass, Pass, Pass, No,   No,   No,   No  ]),
    ("fmi2SetBoolean",               [Null, Pass, Pass, Pass, No,   No,   No,   No  ]),
    ("fmi2SetString",                [Null, Pass, Pass, Pass, No,   No,   No,   No  ]),
    ("fmi2GetFMUstate",              [Null, Pass, Pass, Pass, Pass, Pass, Pass, No  ]),
    // The restored snapshot was taken in EventMode.
    ("fmi2SetFMUstate",              [Null, EVENT, EVENT, EVENT, EVENT, EVENT, EVENT, No]),
    ("fmi2FreeFMUstate",             [Null, Pass, Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2SerializedFMUstateSize",   [Null, Pass, Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2SerializeFMUstate",        [Null, Pass, Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2DeSerializeFMUstate",      [Null, Pass, Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2GetDirectionalDerivative", [Null, No, Fails(DD), Fails(DD), Fails(DD), Fails(DD), Fails(DD), No]),
    ("fmi2SetRealInputDerivatives",  [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2GetRealOutputDerivatives", [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2DoStep",                   [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2CancelStep",               [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2GetStatus",                [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2GetRealStatus",            [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2GetIntegerStatus",         [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2GetBooleanStatus",         [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2GetStringStatus",          [Null, CS,   CS,   CS,   CS,   CS,   CS,   CS  ]),
    ("fmi2EnterEventMode",           [Null, No,   No,   Pass, EVENT, No,  No,   No  ]),
    ("fmi2NewDiscreteStates",        [Null, No,   No,   Pass, No,   No,   No,   No  ]),
    ("fmi2EnterContinuousTimeMode",  [Null, No,   No,   CONT, No,   No,   No,   No  ]),
    ("fmi2CompletedIntegratorStep",  [Null, No,   No,   No,   Pass, No,   No,   No  ]),
    ("fmi2SetTime",                  [Null, No,   No,   Pass, Pass, No,   No,   No  ]),
    ("fmi2SetContinuousStates",      [Null, No,   No,   No,   Pass, No,   No,   No  ]),
    ("fmi2GetDerivatives",           [Null, No,   No,   Pass, Pass, Pass, Pass, No  ]),
    ("fmi2GetEventIndicators",       [Null, No,   Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2GetContinuousStates",      [Null, No,   Pass, Pass, Pass, Pass, Pass, No  ]),
    ("fmi2GetNominalsOfContinuousStates", [Null, Pass, No, Pass, Pass, Pass, Pass, No]),
];

/// The names of the 10 model-exchange functions (the last rows of [`TABLE`]).
pub fn model_exchange_functions() -> impl Iterator<Item = &'static str> {
    TABLE[34..].iter().map(|(name, _)| *name)
}

// `Faulty<M>` in model exchange: the injected panic is in `fmi2GetDerivatives`.
impl<M: Subject + ModelExchange> ModelExchange for Faulty<M> {
    fn set_time(&mut self, time: f64) {
        self.inner_mut().set_time(time)
    }
    fn continuous_states(&self, x: &mut [f64]) {
        self.inner().continuous_states(x)
    }
    fn set_continuous_states(&mut self, x: &[f64]) {
        self.inner_mut().set_continuous_states(x)
    }
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        if self.armed() {
            panic!("injected fault (conformance test)");
        }
        self.inner().derivatives(dx)
    }
    fn event_indicators(&self, z: &mut [f64]) {
        self.inner().event_indicators(z)
    }
    fn enter_event_mode(&mut self) {
        self.inner_mut().enter_event_mode()
    }
    fn new_discrete_states(&mut self) -> EventInfo {
        self.inner_mut().new_discrete_states()
    }
    fn enter_continuous_time_mode(&mut self) {
        self.inner_mut().enter_continuous_time_mode()
    }
    fn completed_integrator_step(&mut self) -> StepEvent {
        self.inner_mut().completed_integrator_step()
    }
}

fn counts<M: FmuModel>() -> (usize, usize) {
    let nx = me::continuous_states(&M::variables()).len();
    (nx, M::MODEL_EXCHANGE.map_or(0, |i| i.event_indicators))
}

/// A fresh model-exchange instance driven to `state` (`Fatal` only for a `Faulty` model).
pub fn in_state<M: Subject + ModelExchange>(state: State) -> Fmu<M> {
    let f = Fmu::<M>::new_model_exchange("conformance (model exchange)");
    let to_event_mode = |f: &Fmu<M>| {
        f.init();
        assert_eq!(f.state(), State::EventMode, "{}", f.last());
    };
    let to_continuous_time = |f: &Fmu<M>| {
        to_event_mode(f);
        assert_eq!(unsafe { me::enter_continuous_time_mode::<M>(f.c) }, fmi2OK, "{}", f.last());
    };
    match state {
        State::Instantiated => {}
        State::InitializationMode => unsafe {
            api::setup_experiment::<M>(f.c, 0, 0.0, 0.0, 0, 0.0);
            api::enter_initialization_mode::<M>(f.c);
        },
        State::EventMode => to_event_mode(&f),
        State::ContinuousTimeMode => to_continuous_time(&f),
        State::Terminated => {
            to_continuous_time(&f);
            assert_eq!(unsafe { api::terminate::<M>(f.c) }, fmi2OK);
        }
        State::Error => {
            to_event_mode(&f);
            assert_eq!(unsafe { me::set_time::<M>(f.c, f64::NAN) }, fmi2Error);
        }
        State::Fatal => {
            to_continuous_time(&f);
            assert_eq!(f.set_real(&[M::real_input()], &[FAULT_VALUE]), fmi2OK);
            let mut dx = vec![0.0; counts::<M>().0];
            assert_eq!(unsafe { me::get_derivatives::<M>(f.c, dx.as_mut_ptr(), dx.len()) }, fmi2Fatal);
        }
        State::StepComplete | State::StepFailed => unreachable!("{state} is a co-simulation state"),
    }
    assert_eq!(f.state(), state, "{}", f.last());
    f.log.clear();
    f
}

/// Call `name` with valid arguments on `c` (possibly NULL); the 34 common and
/// co-simulation functions as [`super::call`] calls them.
pub fn call<M: Subject + ModelExchange>(c: fmi2Component, name: &str, fx: &Fixtures<M>) -> Option<fmi2Status> {
    let (nx, nz) = counts::<M>();
    // The zero state (the zero pose at rest) is valid for the robot.
    let mut x = vec![0.0; nx];
    let mut z = vec![0.0; nz];
    let status = unsafe {
        match name {
            "fmi2EnterEventMode" => me::enter_event_mode::<M>(c),
            "fmi2NewDiscreteStates" => {
                let mut info = fmi2EventInfo::default();
                me::new_discrete_states::<M>(c, &mut info)
            }
            "fmi2EnterContinuousTimeMode" => me::enter_continuous_time_mode::<M>(c),
            "fmi2CompletedIntegratorStep" => {
                let (mut event, mut terminate) = (0, 0);
                me::completed_integrator_step::<M>(c, fmi2True, &mut event, &mut terminate)
            }
            "fmi2SetTime" => me::set_time::<M>(c, 0.0),
            "fmi2SetContinuousStates" => me::set_continuous_states::<M>(c, x.as_ptr(), nx),
            "fmi2GetDerivatives" => me::get_derivatives::<M>(c, x.as_mut_ptr(), nx),
            "fmi2GetEventIndicators" => me::get_event_indicators::<M>(c, z.as_mut_ptr(), nz),
            "fmi2GetContinuousStates" => me::get_continuous_states::<M>(c, x.as_mut_ptr(), nx),
            "fmi2GetNominalsOfContinuousStates" => me::get_nominals_of_continuous_states::<M>(c, x.as_mut_ptr(), nx),
            _ => return super::call::<M>(c, name, fx),
        }
    };
    Some(status)
}

/// Check one cell on an instance made by `make` (a model-exchange or a co-simulation one).
fn check_cell<M: Subject + ModelExchange>(
    name: &str,
    column: Option<State>,
    expect: E,
    fx: &Fixtures<M>,
    make: fn(State) -> Fmu<M>,
) {
    let outcome = match column {
        None => Outcome { status: call::<M>(null_mut(), name, fx), messages: Vec::new(), after: None },
        Some(state) => {
            let mut f = make(state);
            let status = call::<M>(f.c, name, fx);
            let messages = f.log.messages();
            if status.is_none() {
                f.c = null_mut(); // freed by the call
            }
            let after = (!f.c.is_null()).then(|| f.state());
            Outcome { status, messages, after }
        }
    };
    judge(name, column, expect, &outcome);
}

/// Fixtures from a second model-exchange instance in EventMode.
fn fixtures<M: Subject + ModelExchange>() -> Fixtures<M> {
    let help = in_state::<M>(State::EventMode);
    let bytes = help.serialized_state();
    Fixtures { help, bytes }
}

/// Walk all of [`TABLE`] for `M` (the `Fatal` column on `Faulty<M>`).
pub fn walk<M: Subject + ModelExchange>() -> Walked {
    quiet_injected_panics();
    let (fx, faulty_fx) = (fixtures::<M>(), fixtures::<Faulty<M>>());
    let mut walked = Walked { checked: 0, unreachable: 0 };
    for (name, row) in TABLE {
        for (column, expect) in COLUMNS.into_iter().zip(row) {
            if column == Some(State::Fatal) {
                check_cell::<Faulty<M>>(name, column, expect, &faulty_fx, in_state::<Faulty<M>>);
            } else {
                check_cell::<M>(name, column, expect, &fx, in_state::<M>);
            }
            walked.checked += 1;
        }
    }
    walked
}

/// The 10 model-exchange functions on a co-simulation instance of `M`, in each of the
/// co-simulation columns (NULL, Instantiated ... Fatal): refused with [`ME_ONLY`].
pub fn walk_refusals_on_co_simulation<M: Subject + ModelExchange>() -> Walked {
    quiet_injected_panics();
    let fx = Fixtures::<M>::new();
    let faulty_fx = Fixtures::<Faulty<M>>::new();
    let mut walked = Walked { checked: 0, unreachable: 0 };
    for name in model_exchange_functions() {
        for column in super::COLUMNS {
            let expect = if column.is_none() { Null } else { Fails(ME_ONLY) };
            match column {
                Some(State::Fatal) => {
                    check_cell::<Faulty<M>>(name, column, expect, &faulty_fx, super::in_state::<Faulty<M>>)
                }
                _ => check_cell::<M>(name, column, expect, &fx, super::in_state::<M>),
            }
            walked.checked += 1;
        }
    }
    walked
}
