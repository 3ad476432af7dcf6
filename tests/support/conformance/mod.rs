//! The FMI 2.0 co-simulation conformance matrix: every one of the 34 functions
//! called in every state of the state machine, plus with a NULL instance, and
//! the expected status, message and state afterwards of each call.
//!
//! [`TABLE`] is the one table of expectations; [`walk`] checks all of it for
//! a model: `tests/fmi/c_api.rs` walks it for the dummy model,
//! `tests/fmi/robot_reliability.rs` for the real `RobotFmu`,
//! `tests/fmi/controller_reliability.rs` for `ControllerFmu`. What differs between
//! models is only in their [`Subject`] adapter (a few value references, and
//! which input makes a step discard, if any). The allowed/refused
//! pattern is the standard's co-simulation table (FMI 2.0.x section 4.2.4),
//! written out independently of the layer's masks (`Call::allowed_in`).
//!
//! States: `StepInProgress` and `StepCanceled` cannot be reached (the FMU is
//! synchronous). `StepFailed` is reached only through a discarded step; for a
//! model that never discards (`Subject::DISCARDING_INPUT` is `None`, the
//! controller) that column is unreachable: it is not walked, and instead the
//! walker checks that the step the robot would discard completes. `Fatal` is reached only through a panic inside the model,
//! which a correct model never raises; the `Fatal` column is therefore walked
//! on [`Faulty<M>`] (`faulty.rs`), the model wrapped with an injectable panic
//! (everything else delegated), the only way to get there.
//!
//! The same table is walked through the shipped binaries by the C host of
//! `tests/c_host.rs` (linux64 natively, win64 under Wine): it makes the calls,
//! [`judge`] gives the verdicts.
//!
//! Dead code: `tests/fmi` uses every item, and there the compiler reports one that no
//! test uses any more; `tests/c_host.rs` uses the table and [`judge`] and includes the
//! module with a narrow `#[allow(dead_code)]` on its `mod` line.

use std::ffi::{c_char, CStr, CString};
use std::ptr::{null, null_mut};

use fmi2Status::*;
use fmi2_export::api;
use fmi2_export::state_machine::State;
use fmi2_export::types::*;
use fmi2_export::{guid, FmuModel};

use crate::fmi_host::{callbacks, Fmu, Log, Msg};

mod faulty;
mod subjects;
pub use faulty::{FaultInput, Faulty, FAULT_VALUE};
pub mod model_exchange;

/// What a call must do in one cell of the matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum E {
    /// `fmi2OK`, state unchanged, no error logged.
    Pass,
    /// `fmi2OK`, and the instance is then in this state.
    To(State),
    /// Allowed, but the value is not available: `fmi2Discard` with this
    /// message fragment; state unchanged.
    Discard(&'static str),
    /// Allowed in this state but refused: `fmi2Error` with this message
    /// fragment; the instance goes to `Error` (`Fatal` stays `Fatal`).
    Fails(&'static str),
    /// Refused by the state machine: `fmi2Error`, message
    /// `"<fmi2Name>: not allowed in state <State>"`; to `Error` (`Fatal` stays).
    No,
    /// NULL `fmi2Component`: `fmi2Error` (no instance to log to).
    Null,
    /// `void` function (`fmi2FreeInstance`): returns; the instance is gone.
    Void,
}
use E::*;

/// Columns of [`TABLE`]: `None` is a NULL `fmi2Component`.
pub const COLUMNS: [Option<State>; 8] = [
    None,
    Some(State::Instantiated),
    Some(State::InitializationMode),
    Some(State::StepComplete),
    Some(State::StepFailed),
    Some(State::Terminated),
    Some(State::Error),
    Some(State::Fatal),
];

const DD: &str = "not supported (providesDirectionalDerivative=false)";
const RID: &str = "not supported (canInterpolateInputs=false)";
const ROD: &str = "not supported (MaxOutputDerivativeOrder=0)";
const CANCEL: &str = "not supported: fmi2DoStep is synchronous";
const KIND0: &str = "status kind 0 not available";
const KIND1: &str = "status kind 1 not available";
const INST: E = To(State::Instantiated);
const STEP: E = To(State::StepComplete);
const TERM: E = To(State::Terminated);

/// The matrix. Columns: NULL, Instantiated, InitializationMode, StepComplete,
/// StepFailed, Terminated, Error, Fatal. Arguments are valid (see [`call`]);
/// the functions without an instance are called beside an instance in that
/// state, which they must leave alone.
#[rustfmt::skip]
pub const TABLE: [(&str, [E; 8]); 34] = [
    ("fmi2GetTypesPlatform",         [Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   Pass  ]),
    ("fmi2GetVersion",               [Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   Pass  ]),
    ("fmi2Instantiate",              [Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   Pass  ]),
    ("fmi2FreeInstance",             [Void, Void, Void, Void, Void, Void, Void, Void]),
    ("fmi2SetDebugLogging",          [Null, Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2SetupExperiment",          [Null, Pass,   No,   No,   No,   No,   No,   No  ]),
    ("fmi2EnterInitializationMode",  [Null, To(State::InitializationMode), No, No, No, No, No, No]),
    ("fmi2ExitInitializationMode",   [Null, No,   STEP, No,   No,   No,   No,   No  ]),
    ("fmi2Terminate",                [Null, No,   No,   TERM, TERM, No,   No,   No  ]),
    ("fmi2Reset",                    [Null, INST, INST, INST, INST, INST, INST, No  ]),
    ("fmi2GetReal",                  [Null, No,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2GetInteger",               [Null, No,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2GetBoolean",               [Null, No,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2GetString",                [Null, No,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2SetReal",                  [Null, Pass,   Pass,   Pass,   No,   No,   No,   No  ]),
    ("fmi2SetInteger",               [Null, Pass,   Pass,   Pass,   No,   No,   No,   No  ]),
    ("fmi2SetBoolean",               [Null, Pass,   Pass,   Pass,   No,   No,   No,   No  ]),
    ("fmi2SetString",                [Null, Pass,   Pass,   Pass,   No,   No,   No,   No  ]),
    ("fmi2GetFMUstate",              [Null, Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    // The restored snapshot was taken in StepComplete.
    ("fmi2SetFMUstate",              [Null, STEP, STEP, STEP, STEP, STEP, STEP, No  ]),
    ("fmi2FreeFMUstate",             [Null, Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2SerializedFMUstateSize",   [Null, Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2SerializeFMUstate",        [Null, Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2DeSerializeFMUstate",      [Null, Pass,   Pass,   Pass,   Pass,   Pass,   Pass,   No  ]),
    ("fmi2GetDirectionalDerivative", [Null, No,   Fails(DD), Fails(DD), Fails(DD), Fails(DD), Fails(DD), No]),
    ("fmi2SetRealInputDerivatives",  [Null, Fails(RID), Fails(RID), Fails(RID), No, No, No, No]),
    ("fmi2GetRealOutputDerivatives", [Null, No,   No,   Fails(ROD), Fails(ROD), Fails(ROD), Fails(ROD), No]),
    ("fmi2DoStep",                   [Null, No,   No,   Pass,   No,   No,   No,   No  ]),
    ("fmi2CancelStep",               [Null, Fails(CANCEL), Fails(CANCEL), Fails(CANCEL), Fails(CANCEL), Fails(CANCEL), Fails(CANCEL), Fails(CANCEL)]),
    ("fmi2GetStatus",                [Null, No,   No,   Discard(KIND0), Discard(KIND0), Discard(KIND0), No, No]),
    ("fmi2GetRealStatus",            [Null, No,   No,   Pass,   Pass,   Pass,   No,   No  ]),
    ("fmi2GetIntegerStatus",         [Null, No,   No,   Discard(KIND0), Discard(KIND0), Discard(KIND0), No, No]),
    ("fmi2GetBooleanStatus",         [Null, No,   No,   Pass,   Pass,   Pass,   No,   No  ]),
    ("fmi2GetStringStatus",          [Null, No,   No,   Discard(KIND1), Discard(KIND1), Discard(KIND1), No, No]),
];

/// What the walker needs to know about a model.
/// The variables are functions, so that an adapter looks them up by name.
pub trait Subject: FmuModel {
    /// A Real input (settable in Instantiated, InitializationMode, StepComplete).
    fn real_input() -> u32;
    /// A value of [`Subject::real_input`] that makes the next step end in
    /// `fmi2Discard`; `None` if the model never discards a step (then
    /// `StepFailed` cannot be reached and its column is not walked).
    const DISCARDING_INPUT: Option<f64>;
    /// A readable Real variable.
    fn real() -> u32;
    /// A readable Integer and Boolean variable, if the model has one.
    fn integer() -> Option<u32>;
    fn boolean() -> Option<u32>;
}

// `Faulty<M>` arms its panic on `M`'s `real_input()`.
impl<M: Subject> FaultInput for M {
    fn fault_input() -> u32 {
        M::real_input()
    }
}

// The variable constants of `M` serve `Faulty<M>` too.
impl<M: Subject> Subject for Faulty<M> {
    fn real_input() -> u32 {
        M::real_input()
    }
    const DISCARDING_INPUT: Option<f64> = M::DISCARDING_INPUT;
    fn real() -> u32 {
        M::real()
    }
    fn integer() -> Option<u32> {
        M::integer()
    }
    fn boolean() -> Option<u32> {
        M::boolean()
    }
}

/// A fresh instance driven to `state` (`Fatal` only for a `Faulty` model).
pub fn in_state<M: Subject>(state: State) -> Fmu<M> {
    let f = Fmu::<M>::new("conformance");
    let to_step_complete = |f: &Fmu<M>| {
        f.init();
        assert_eq!(f.advance(0.01), fmi2OK, "{}", f.last());
    };
    match state {
        State::Instantiated => {}
        State::InitializationMode => unsafe {
            api::setup_experiment::<M>(f.c, 0, 0.0, 0.0, 0, 0.0);
            api::enter_initialization_mode::<M>(f.c);
        },
        State::StepComplete => to_step_complete(&f),
        State::StepFailed => {
            let discarding =
                M::DISCARDING_INPUT.expect("StepFailed: the model never discards a step, the state cannot be reached");
            to_step_complete(&f);
            assert_eq!(f.set_real(&[M::real_input()], &[discarding]), fmi2OK, "{}", f.last());
            assert_eq!(f.advance(0.01), fmi2Discard, "{}", f.last());
        }
        State::Terminated => {
            to_step_complete(&f);
            assert_eq!(unsafe { api::terminate::<M>(f.c) }, fmi2OK);
        }
        State::Error => {
            to_step_complete(&f);
            // A step from a time that is not the FMU's.
            assert_eq!(unsafe { api::do_step::<M>(f.c, f.time() + 5.0, 0.01, 0) }, fmi2Error);
        }
        State::Fatal => {
            to_step_complete(&f);
            assert_eq!(f.set_real(&[M::real_input()], &[FAULT_VALUE]), fmi2OK);
            assert_eq!(f.advance(0.01), fmi2Fatal);
        }
        State::EventMode | State::ContinuousTimeMode => {
            unreachable!("{state} is a model-exchange state: see model_exchange.rs")
        }
    }
    assert_eq!(f.state(), state, "{}", f.last());
    f.log.clear();
    f
}

/// Fixtures from a second instance of the same model in StepComplete: a
/// snapshot (owned by `help`, which must outlive the calls) and its bytes.
pub struct Fixtures<M: FmuModel> {
    pub help: Fmu<M>,
    pub bytes: Vec<u8>,
}

impl<M: Subject> Fixtures<M> {
    pub fn new() -> Self {
        let help = in_state::<M>(State::StepComplete);
        let bytes = help.serialized_state();
        Fixtures { help, bytes }
    }
}

/// Call `name` with valid arguments on `c` (possibly NULL); `None` for the
/// `void` function. States created by the call are freed again.
pub fn call<M: Subject>(c: fmi2Component, name: &str, fx: &Fixtures<M>) -> Option<fmi2Status> {
    let h = &fx.help;
    let time = if c.is_null() { 0.0 } else { unsafe { api::model_of::<M>(c).unwrap().time() } };
    let mut r = [0.0];
    let mut i = [0];
    let mut s: fmi2String = null();
    let mut st = fmi2OK;
    // Locals that outlive the call (the pointers below point into them).
    let (integer, boolean) = (M::integer(), M::boolean());
    let (ni, pi) = match integer.as_ref() {
        Some(vr) => (1, vr as *const u32),
        None => (0, null()),
    };
    let (nb, pb) = match boolean.as_ref() {
        Some(vr) => (1, vr as *const u32),
        None => (0, null()),
    };
    let status = unsafe {
        match name {
            "fmi2GetTypesPlatform" => {
                assert_eq!(CStr::from_ptr(api::get_types_platform()), c"default");
                fmi2OK
            }
            "fmi2GetVersion" => {
                assert_eq!(CStr::from_ptr(api::get_version()), c"2.0");
                fmi2OK
            }
            "fmi2Instantiate" => {
                let log = Log::default();
                let f = callbacks(&log);
                let g = CString::new(guid::<M>()).unwrap();
                let other = api::instantiate::<M>(c"other".as_ptr(), fmi2CoSimulation, g.as_ptr(), null(), &f, 0, 0);
                assert!(!other.is_null());
                api::free_instance::<M>(other);
                fmi2OK
            }
            "fmi2FreeInstance" => {
                api::free_instance::<M>(c);
                return None;
            }
            "fmi2SetDebugLogging" => api::set_debug_logging::<M>(c, 1, 1, [c"logCalls".as_ptr()].as_ptr()),
            "fmi2SetupExperiment" => api::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => api::enter_initialization_mode::<M>(c),
            "fmi2ExitInitializationMode" => api::exit_initialization_mode::<M>(c),
            "fmi2Terminate" => api::terminate::<M>(c),
            "fmi2Reset" => api::reset::<M>(c),
            "fmi2GetReal" => api::get_real::<M>(c, &M::real(), 1, r.as_mut_ptr()),
            "fmi2GetInteger" => api::get_integer::<M>(c, pi, ni, i.as_mut_ptr()),
            "fmi2GetBoolean" => api::get_boolean::<M>(c, pb, nb, i.as_mut_ptr()),
            "fmi2GetString" => api::get_string::<M>(c, null(), 0, &mut s),
            "fmi2SetReal" => api::set_real::<M>(c, &M::real_input(), 1, &0.5),
            "fmi2SetInteger" => api::set_integer::<M>(c, null(), 0, null()),
            "fmi2SetBoolean" => api::set_boolean::<M>(c, null(), 0, null()),
            "fmi2SetString" => api::set_string::<M>(c, null(), 0, null()),
            "fmi2GetFMUstate" => {
                let mut p = null_mut();
                let st = api::get_fmu_state::<M>(c, &mut p);
                h.free_state(&mut p);
                st
            }
            "fmi2SetFMUstate" => {
                let mut p = h.snapshot();
                let st = api::set_fmu_state::<M>(c, p);
                h.free_state(&mut p);
                st
            }
            "fmi2FreeFMUstate" => {
                let mut p = h.snapshot();
                let st = api::free_fmu_state::<M>(c, &mut p);
                h.free_state(&mut p);
                st
            }
            "fmi2SerializedFMUstateSize" => {
                let mut p = h.snapshot();
                let mut n = 0;
                let st = api::serialized_fmu_state_size::<M>(c, p, &mut n);
                assert!(st != fmi2OK || n == fx.bytes.len());
                h.free_state(&mut p);
                st
            }
            "fmi2SerializeFMUstate" => {
                let mut p = h.snapshot();
                let mut buf = vec![0u8; fx.bytes.len()];
                let st = api::serialize_fmu_state::<M>(c, p, buf.as_mut_ptr() as *mut c_char, buf.len());
                assert!(st != fmi2OK || buf == fx.bytes);
                h.free_state(&mut p);
                st
            }
            "fmi2DeSerializeFMUstate" => {
                let mut p = null_mut();
                let st =
                    api::de_serialize_fmu_state::<M>(c, fx.bytes.as_ptr() as *const c_char, fx.bytes.len(), &mut p);
                assert_eq!(st == fmi2OK, !p.is_null());
                h.free_state(&mut p);
                st
            }
            "fmi2GetDirectionalDerivative" => {
                api::get_directional_derivative::<M>(c, &M::real(), 1, &M::real_input(), 1, &1.0, r.as_mut_ptr())
            }
            "fmi2SetRealInputDerivatives" => api::set_real_input_derivatives::<M>(c, &M::real_input(), 1, &1, &1.0),
            "fmi2GetRealOutputDerivatives" => {
                api::get_real_output_derivatives::<M>(c, &M::real(), 1, &1, r.as_mut_ptr())
            }
            "fmi2DoStep" => api::do_step::<M>(c, time, 0.01, 0),
            "fmi2CancelStep" => api::cancel_step::<M>(c),
            "fmi2GetStatus" => api::get_status::<M>(c, fmi2DoStepStatus, &mut st),
            "fmi2GetRealStatus" => api::get_real_status::<M>(c, fmi2LastSuccessfulTime, r.as_mut_ptr()),
            "fmi2GetIntegerStatus" => api::get_integer_status::<M>(c, fmi2DoStepStatus, i.as_mut_ptr()),
            "fmi2GetBooleanStatus" => api::get_boolean_status::<M>(c, fmi2Terminated, i.as_mut_ptr()),
            "fmi2GetStringStatus" => api::get_string_status::<M>(c, fmi2PendingStatus, &mut s),
            _ => unreachable!("{name}"),
        }
    };
    Some(status)
}

/// What one cell's call did, as [`judge`] sees it: its status (`None` for the `void`
/// function), the messages it logged, and the state afterwards (`None` without an
/// instance: the NULL column, or after `fmi2FreeInstance`).
#[derive(Debug, Clone)]
pub struct Outcome {
    pub status: Option<fmi2Status>,
    pub messages: Vec<Msg>,
    pub after: Option<State>,
}

/// Check one cell: `name` called in `column` must do `expect`.
fn check_cell<M: Subject>(name: &str, column: Option<State>, expect: E, fx: &Fixtures<M>) {
    let outcome = match column {
        None => Outcome { status: call::<M>(null_mut(), name, fx), messages: Vec::new(), after: None },
        Some(state) => {
            let mut f = in_state::<M>(state);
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

/// The verdict on one cell (panics naming the cell when `outcome` breaks `expect`), for
/// calls made in this process and for those a host made through a shipped binary
/// (`tests/c_host.rs`).
pub fn judge(name: &str, column: Option<State>, expect: E, outcome: &Outcome) {
    let Some(state) = column else {
        let status = outcome.status;
        match expect {
            Null => assert_eq!(status, Some(fmi2Error), "{name} with a NULL instance"),
            Pass => assert_eq!(status, Some(fmi2OK), "{name} without an instance"),
            Void => assert_eq!(status, None),
            _ => panic!("{name}: no such expectation for a NULL instance: {expect:?}"),
        }
        return;
    };
    let cell = format!("{name} in {state}");
    if expect == Void {
        assert_eq!(outcome.status, None, "{cell}");
        return;
    }
    let status = outcome.status.unwrap_or_else(|| panic!("{cell}: a status was expected"));
    let after = outcome.after.unwrap_or_else(|| panic!("{cell}: the instance must still exist"));
    let msgs = &outcome.messages;
    let last = msgs.last().cloned();
    let errors: Vec<_> = msgs.iter().filter(|m| m.status == fmi2Error || m.status == fmi2Fatal).collect();
    let error_state = if state == State::Fatal { State::Fatal } else { State::Error };
    match expect {
        Pass | To(_) => {
            assert_eq!(status, fmi2OK, "{cell}: {msgs:?}");
            assert!(errors.is_empty(), "{cell}: {errors:?}");
            let wanted = if let To(s) = expect { s } else { state };
            assert_eq!(after, wanted, "{cell}");
        }
        Discard(fragment) => {
            assert_eq!(status, fmi2Discard, "{cell}: {msgs:?}");
            let m = last.unwrap_or_else(|| panic!("{cell}: the reason must be logged"));
            assert_eq!((m.status, m.category.as_str()), (fmi2Discard, "logStatusDiscard"), "{cell}");
            assert!(m.text.starts_with(name) && m.text.contains(fragment), "{cell}: {:?} lacks {fragment:?}", m.text);
            assert_eq!(after, state, "{cell}: an unavailable status is no error");
        }
        Fails(_) | No => {
            assert_eq!(status, fmi2Error, "{cell}: {msgs:?}");
            let m = last.unwrap_or_else(|| panic!("{cell}: the refusal must be logged"));
            assert_eq!((m.status, m.category.as_str()), (fmi2Error, "logStatusError"), "{cell}");
            let wanted = match expect {
                Fails(fragment) => format!("{name}: {fragment}"),
                _ => format!("{name}: not allowed in state {state}"),
            };
            assert!(m.text.starts_with(&wanted), "{cell}: message {:?}, expected {wanted:?}", m.text);
            assert_eq!(after, error_state, "{cell}");
        }
        Null | Void => panic!("{cell}: {expect:?} is only for the NULL column"),
    }
}

/// What [`walk`] did: cells checked, and cells of unreachable columns (the
/// `StepFailed` column of a model that never discards).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Walked {
    pub checked: usize,
    pub unreachable: usize,
}

/// Inputs and steps that a discarding model might discard; a model without
/// [`Subject::DISCARDING_INPUT`] must complete every one of them.
pub const NEVER_DISCARD_PROBES: [(f64, f64); 4] = [(1e12, 0.01), (-1e12, 0.01), (0.5, 1e300), (1e12, 1e9)];

/// Walk all of [`TABLE`] for `M` (the `Fatal` column on `Faulty<M>`; the
/// `StepFailed` column only if `M` can discard, otherwise
/// [`NEVER_DISCARD_PROBES`] are checked to complete).
pub fn walk<M: Subject>() -> Walked {
    quiet_injected_panics();
    let fx = Fixtures::<M>::new();
    let faulty_fx = Fixtures::<Faulty<M>>::new();
    let mut walked = Walked { checked: 0, unreachable: 0 };
    for (name, row) in TABLE {
        for (column, expect) in COLUMNS.into_iter().zip(row) {
            if column == Some(State::StepFailed) && M::DISCARDING_INPUT.is_none() {
                walked.unreachable += 1;
                continue;
            }
            if column == Some(State::Fatal) {
                check_cell::<Faulty<M>>(name, column, expect, &faulty_fx);
            } else {
                check_cell::<M>(name, column, expect, &fx);
            }
            walked.checked += 1;
        }
    }
    if M::DISCARDING_INPUT.is_none() {
        for (input, h) in NEVER_DISCARD_PROBES {
            let f = in_state::<M>(State::StepComplete);
            assert_eq!(f.set_real(&[M::real_input()], &[input]), fmi2OK, "{}", f.last());
            assert_eq!(
                f.advance(h),
                fmi2OK,
                "input {input}, step {h}: a model without DISCARDING_INPUT must not discard: {}",
                f.last()
            );
            assert_eq!(f.state(), State::StepComplete);
        }
    }
    walked
}

/// The injected panics are expected: keep them off stderr (other panics print).
fn quiet_injected_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let injected = info.payload().downcast_ref::<&str>().is_some_and(|s| s.starts_with("injected fault"));
            if !injected {
                previous(info);
            }
        }));
    });
}
