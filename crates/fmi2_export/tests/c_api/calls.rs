//! The layer's C API on the dummy model (`dummy.rs`), through the generic functions of
//! `fmi2_export::api` and, in one test, the `fmi2*` functions the export macro defines (in a
//! module, mangled): the GUID, instantiation, a run against the model stepped directly, the
//! state machine, argument checks, logging, steps, FMU states, reset and two instances.

use std::ffi::{c_char, CStr, CString};
use std::ptr::{null, null_mut};

use fmi2Status::*;
use fmi2_export::api;
use fmi2_export::guid::guid_from_parts;
use fmi2_export::state_machine::State;
use fmi2_export::types::*;
use fmi2_export::{guid, FmuModel, StepOutcome, LOG_CATEGORIES};

use crate::dummy::*;
use crate::fmi_host;

// ---------------------------------------------------------------------------
// Test harness: one instance with its own message log.

use fmi_host::{callbacks, real_vrs, Log};

/// The dummy behind the generic host.
type Fmu = fmi_host::Fmu<D>;

fn guid_c() -> CString {
    CString::new(guid::<D>()).unwrap()
}

/// Instantiate with an explicit name and resource location.
fn try_new(name: &str, resources: Option<&str>, logging_on: bool) -> (fmi2Component, Box<Log>) {
    fmi_host::instantiate_raw::<D>(api::instantiate::<D>, name, fmi2CoSimulation, resources, logging_on)
}

// ---------------------------------------------------------------------------
// GUID, version, instantiation

#[test]
fn guid_is_deterministic_formatted_and_sensitive() {
    let g = guid::<D>();
    assert_eq!(g, guid::<D>());
    let parts: Vec<&str> = g.trim_start_matches('{').trim_end_matches('}').split('-').collect();
    assert_eq!(parts.iter().map(|p| p.len()).collect::<Vec<_>>(), [8, 4, 4, 4, 12], "{g}");
    assert!(g.starts_with('{') && g.ends_with('}'));
    let vars = D::variables();
    let base = guid_from_parts("dummy", env!("CARGO_PKG_VERSION"), &vars);
    assert_eq!(base, g);
    assert_ne!(guid_from_parts("dummy2", env!("CARGO_PKG_VERSION"), &vars), g);
    assert_ne!(guid_from_parts("dummy", "9.9.9", &vars), g);
    let mut changed = vars.clone();
    changed[3].max = Some(100.0);
    assert_ne!(guid_from_parts("dummy", env!("CARGO_PKG_VERSION"), &changed), g);
    let mut changed = vars.clone();
    changed[7].input_dependencies.clear();
    assert_ne!(guid_from_parts("dummy", env!("CARGO_PKG_VERSION"), &changed), g);
}

#[test]
fn version_and_platform() {
    unsafe {
        assert_eq!(CStr::from_ptr(api::get_version()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr(api::get_types_platform()).to_str().unwrap(), "default");
    }
}

#[test]
fn log_categories_are_published() {
    let names: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
    for n in ["logStatusError", "logStatusWarning", "logCalls", "logAll"] {
        assert!(names.contains(&n));
    }
    assert!(LOG_CATEGORIES.iter().all(|c| !c.1.is_empty()));
}

fn instantiate_raw(name: fmi2String, ty: fmi2Type, guid: fmi2String, f: *const fmi2CallbackFunctions) -> fmi2Component {
    unsafe { api::instantiate::<D>(name, ty, guid, null(), f, 0, 0) }
}

#[test]
fn instantiate_refusals_are_logged() {
    let log = Log::default();
    let f = callbacks(&log);
    let g = guid_c();
    let n = c"x".as_ptr();
    let last = || log.0.lock().unwrap().last().cloned().unwrap();

    assert!(instantiate_raw(n, fmi2ModelExchange, g.as_ptr(), &f).is_null());
    assert!(last().text.contains("fmi2ModelExchange is not supported"), "{:?}", last());
    assert_eq!(last().status, fmi2Error);
    assert!(instantiate_raw(n, 7, g.as_ptr(), &f).is_null());
    assert!(last().text.contains("unknown fmuType 7"));

    let wrong = c"{00000000-0000-0000-0000-000000000000}";
    assert!(instantiate_raw(n, fmi2CoSimulation, wrong.as_ptr(), &f).is_null());
    let text = last().text;
    assert!(text.contains("{00000000-0000-0000-0000-000000000000}") && text.contains(&guid::<D>()), "{text}");

    assert!(instantiate_raw(n, fmi2CoSimulation, null(), &f).is_null());
    assert!(last().text.contains("fmuGUID is NULL"));
    assert!(instantiate_raw(null(), fmi2CoSimulation, g.as_ptr(), &f).is_null());
    assert!(last().text.contains("instanceName is NULL"));

    // Without callbacks or logger nothing can be reported; still no crash.
    assert!(instantiate_raw(n, fmi2CoSimulation, g.as_ptr(), null()).is_null());
    let no_logger = fmi2CallbackFunctions { logger: None, ..f };
    assert!(instantiate_raw(n, fmi2CoSimulation, g.as_ptr(), &no_logger).is_null());

    let c = instantiate_raw(n, fmi2CoSimulation, g.as_ptr(), &f);
    assert!(!c.is_null());
    unsafe { api::free_instance::<D>(c) };
    unsafe { api::free_instance::<D>(null_mut()) };
}

#[test]
fn resource_location_is_decoded_or_warned_about() {
    let (c, _log) = try_new("r", Some("file:///tmp/my%20fmu/resources/"), false);
    assert_eq!(unsafe { api::resource_dir_of::<D>(c) }.unwrap(), std::path::Path::new("/tmp/my fmu/resources/"));
    unsafe { api::free_instance::<D>(c) };

    let (c, _log) = try_new("r", Some("file:/tmp/x"), false);
    assert_eq!(unsafe { api::resource_dir_of::<D>(c) }.unwrap(), std::path::Path::new("/tmp/x"));
    unsafe { api::free_instance::<D>(c) };

    for bad in [None, Some("http://example.com/r"), Some("file:///a%zz")] {
        let (c, log) = try_new("r", bad, true);
        assert!(!c.is_null(), "a bad resource location is only a warning");
        assert!(unsafe { api::resource_dir_of::<D>(c) }.is_none());
        let msgs = log.0.lock().unwrap().clone();
        assert!(msgs.iter().any(|m| m.status == fmi2Warning && m.category == "logStatusWarning"), "{msgs:?}");
        unsafe { api::free_instance::<D>(c) };
    }
    // With logging off the warning is debug output and is not sent.
    let (c, log) = try_new("r", None, false);
    assert!(log.0.lock().unwrap().is_empty());
    unsafe { api::free_instance::<D>(c) };
}

// ---------------------------------------------------------------------------
// A normal run

#[test]
fn a_run_matches_the_model_stepped_directly() {
    let fmu = Fmu::new("dummy1");
    assert_eq!(fmu.setup_at(0.0, Some(1.0)), fmi2OK);
    assert_eq!(fmu.set_real(&[K, X], &[20.0, 0.2]), fmi2OK);
    assert_eq!(fmu.set_integer(&[NSUB], &[4]), fmi2OK);
    assert_eq!(fmu.set_boolean(&[DAMPED], &[fmi2True]), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.state(), State::InitializationMode);
    assert_eq!(fmu.real(X), 0.2);
    assert_eq!(fmu.exit(), fmi2OK);
    assert_eq!(fmu.state(), State::StepComplete);
    let column = |vr: u32| real_vrs::<D>().iter().position(|&v| v == vr).unwrap();
    let traj: Vec<(u64, u64)> = fmu.run(100, 0.01).iter().map(|bits| (bits[column(X)], bits[column(A)])).collect();

    let mut m = Dummy::new();
    m.k = 20.0;
    m.x = 0.2;
    m.nsub = 4;
    m.damped = true;
    m.set_start_time(0.0);
    m.exit_initialization().unwrap();
    let mut t = 0.0;
    for &(x, a) in &traj {
        assert_eq!(m.do_step(t, 0.01), StepOutcome::Completed);
        t += 0.01;
        assert_eq!((m.x.to_bits(), m.a.to_bits()), (x, a));
    }
    assert_eq!(fmu.get_integer(&[STEPS]), (fmi2OK, vec![100]));
    assert_eq!(fmu.get_boolean(&[DAMPED]), (fmi2OK, vec![fmi2True]));
    assert_eq!(unsafe { api::terminate::<D>(fmu.c) }, fmi2OK);
    assert_eq!(fmu.state(), State::Terminated);
    assert_eq!(fmu.real(X), f64::from_bits(traj[99].0), "values stay readable after terminate");
}

#[test]
fn nvr_zero_is_a_no_op_even_with_null_arrays() {
    let fmu = Fmu::new("dummy1");
    fmu.init();
    unsafe {
        assert_eq!(api::get_real::<D>(fmu.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(api::set_real::<D>(fmu.c, null(), 0, null()), fmi2OK);
        assert_eq!(api::get_integer::<D>(fmu.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(api::set_boolean::<D>(fmu.c, null(), 0, null()), fmi2OK);
        assert_eq!(api::get_string::<D>(fmu.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(api::set_string::<D>(fmu.c, null(), 0, null()), fmi2OK);
    }
    assert_eq!(fmu.state(), State::StepComplete);
}

// ---------------------------------------------------------------------------
// State machine

/// A fresh instance driven to `state`.
fn in_state(state: State) -> Fmu {
    let fmu = Fmu::new("dummy1");
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            fmu.setup_at(0.0, None);
            fmu.enter();
        }
        State::StepComplete => fmu.init(),
        State::StepFailed => {
            fmu.init();
            fmu.set_real(&[F], &[2.0 * HUGE_FORCE]);
            assert_eq!(fmu.step(0.0, 0.1), fmi2Discard);
        }
        State::Terminated => {
            fmu.init();
            unsafe { api::terminate::<D>(fmu.c) };
        }
        State::Error => {
            fmu.init();
            fmu.step(5.0, 0.1);
        }
        State::Fatal => {
            fmu.init();
            fmu.set_real(&[F], &[PANIC_FORCE]);
            assert_eq!(fmu.step(0.0, 0.1), fmi2Fatal);
        }
        State::EventMode | State::ContinuousTimeMode => unreachable!("{state}: the dummy is co-simulation only"),
    }
    assert_eq!(fmu.state(), state);
    fmu.clear();
    fmu
}

#[test]
fn illegal_call_message_and_error_state() {
    let fmu = Fmu::new("dummy1");
    // The refusal that puts the instance in Error says so and how to go on.
    fmu.refused(
        fmu.step(0.0, 0.1),
        &["fmi2DoStep: not allowed in state Instantiated. The instance is now in state Error: to go on, call \
         fmi2Reset (back to Instantiated, every variable at its start value) or fmi2SetFMUstate with a state \
         saved earlier by fmi2GetFMUstate"],
    );
    assert_eq!(fmu.state(), State::Error);
    // Error: getters, FMU state, reset, free remain; a refusal there says how to go on too.
    assert!(fmu.real(X).is_finite());
    fmu.refused(
        fmu.set_real(&[F], &[1.0]),
        &["fmi2SetReal: not allowed in state Error. The instance is in state Error since an earlier call failed: to \
         go on, call fmi2Reset"],
    );
    assert_eq!(fmu.state(), State::Error);
    assert_eq!(unsafe { api::reset::<D>(fmu.c) }, fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
    fmu.init();
}

#[test]
fn null_component_is_an_error_not_a_crash() {
    let c = null_mut();
    unsafe {
        assert_eq!(api::do_step::<D>(c, 0.0, 0.1, 0), fmi2Error);
        assert_eq!(api::get_real::<D>(c, null(), 0, null_mut()), fmi2Error);
        assert_eq!(api::reset::<D>(c), fmi2Error);
        assert_eq!(api::set_fmu_state::<D>(c, null_mut()), fmi2Error);
        assert_eq!(api::state_of::<D>(c), None);
    }
}

#[test]
fn exit_initialization_reports_the_models_refusal() {
    let fmu = Fmu::new("dummy1");
    fmu.setup_at(0.0, None);
    assert_eq!(fmu.set_real(&[K], &[0.0]), fmi2OK);
    assert_eq!(fmu.set_boolean(&[DAMPED], &[1]), fmi2OK);
    fmu.enter();
    fmu.refused(fmu.exit(), &["fmi2ExitInitializationMode: a damped oscillator needs k > 0"]);
    assert_eq!(fmu.state(), State::Error);
}

#[test]
fn setup_experiment_checks_and_start_time() {
    let fmu = Fmu::new("dummy1");
    fmu.refused(fmu.setup_at(1.0, Some(0.5)), &["stopTime 0.5 must be finite and >= startTime 1"]);
    let fmu = Fmu::new("dummy1");
    fmu.refused(fmu.setup_at(f64::NAN, None), &["startTime must be finite"]);

    let fmu = Fmu::new("dummy1");
    assert_eq!(fmu.setup_at(2.0, None), fmi2OK);
    fmu.enter();
    fmu.exit();
    assert_eq!(unsafe { api::model_of::<D>(fmu.c).unwrap().time() }, 2.0);
    assert_eq!(fmu.step(2.0, 0.5), fmi2OK);

    // Without fmi2SetupExperiment the default experiment's start is used.
    let (c, log) = try_new("nosetup", None, true);
    let fmu = Fmu::adopt(c, log);
    fmu.clear();
    assert_eq!(fmu.enter(), fmi2OK);
    assert!(fmu.messages().iter().any(|m| m.status == fmi2Warning && m.text.contains("startTime 0.5")));
    fmu.exit();
    assert_eq!(unsafe { api::model_of::<D>(fmu.c).unwrap().time() }, 0.5);
}

// ---------------------------------------------------------------------------
// Arguments

#[test]
fn null_arguments_are_refused_with_their_name() {
    type Case = (&'static str, Box<dyn Fn(&Fmu) -> fmi2Status>);
    let cases: Vec<Case> = vec![
        (
            "fmi2GetReal: vr is NULL (nvr = 2)",
            Box::new(|f| unsafe { api::get_real::<D>(f.c, null(), 2, [0.0; 2].as_mut_ptr()) }),
        ),
        ("fmi2GetReal: value is NULL (nvr = 1)", Box::new(|f| unsafe { api::get_real::<D>(f.c, &X, 1, null_mut()) })),
        ("fmi2SetReal: vr is NULL", Box::new(|f| unsafe { api::set_real::<D>(f.c, null(), 1, &1.0) })),
        ("fmi2SetReal: value is NULL", Box::new(|f| unsafe { api::set_real::<D>(f.c, &F, 1, null()) })),
        ("fmi2GetInteger: value is NULL", Box::new(|f| unsafe { api::get_integer::<D>(f.c, &STEPS, 1, null_mut()) })),
        ("fmi2GetBoolean: vr is NULL", Box::new(|f| unsafe { api::get_boolean::<D>(f.c, null(), 1, null_mut()) })),
        ("fmi2GetString: value is NULL", Box::new(|f| unsafe { api::get_string::<D>(f.c, &X, 1, null_mut()) })),
        ("fmi2GetFMUstate: FMUstate is NULL", Box::new(|f| unsafe { api::get_fmu_state::<D>(f.c, null_mut()) })),
        ("fmi2SetFMUstate: FMU state is NULL", Box::new(|f| f.set_state(null_mut()))),
        ("fmi2FreeFMUstate: FMUstate is NULL", Box::new(|f| unsafe { api::free_fmu_state::<D>(f.c, null_mut()) })),
        (
            "fmi2SerializedFMUstateSize: size is NULL",
            Box::new(|f| {
                let mut s = null_mut();
                f.get_state(&mut s);
                unsafe { api::serialized_fmu_state_size::<D>(f.c, s, null_mut()) }
            }),
        ),
        (
            "fmi2SerializedFMUstateSize: FMU state is NULL",
            Box::new(|f| {
                let mut n = 0;
                unsafe { api::serialized_fmu_state_size::<D>(f.c, null_mut(), &mut n) }
            }),
        ),
        (
            "fmi2SerializeFMUstate: serializedState is NULL",
            Box::new(|f| {
                let mut s = null_mut();
                f.get_state(&mut s);
                let mut n = 0;
                unsafe { api::serialized_fmu_state_size::<D>(f.c, s, &mut n) };
                unsafe { api::serialize_fmu_state::<D>(f.c, s, null_mut(), n) }
            }),
        ),
        (
            "fmi2DeSerializeFMUstate: serializedState is NULL",
            Box::new(|f| {
                let mut s = null_mut();
                unsafe { api::de_serialize_fmu_state::<D>(f.c, null(), 10, &mut s) }
            }),
        ),
        (
            "fmi2DeSerializeFMUstate: FMUstate is NULL",
            Box::new(|f| unsafe { api::de_serialize_fmu_state::<D>(f.c, [0 as c_char; 4].as_ptr(), 4, null_mut()) }),
        ),
        (
            "fmi2GetRealStatus: value is NULL",
            Box::new(|f| unsafe { api::get_real_status::<D>(f.c, fmi2LastSuccessfulTime, null_mut()) }),
        ),
        (
            "fmi2GetStatus: value is NULL",
            Box::new(|f| unsafe { api::get_status::<D>(f.c, fmi2DoStepStatus, null_mut()) }),
        ),
        (
            "fmi2SetDebugLogging: categories is NULL (nCategories = 2)",
            Box::new(|f| unsafe { api::set_debug_logging::<D>(f.c, 1, 2, null()) }),
        ),
        (
            "fmi2SetDebugLogging: categories[1] is NULL",
            Box::new(|f| unsafe { api::set_debug_logging::<D>(f.c, 1, 2, [c"logAll".as_ptr(), null()].as_ptr()) }),
        ),
    ];
    for (needle, f) in cases {
        let fmu = in_state(State::StepComplete);
        fmu.refused(f(&fmu), &[needle]);
    }
}

#[test]
fn unknown_value_references_and_wrong_types() {
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.get_real(&[X, 9999]).0, &["fmi2GetReal: unknown value reference 9999"]);
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        fmu.get_real(&[DAMPED]).0,
        &["fmi2GetReal: value reference 5 ('damped') is a Boolean variable, not Real"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.get_integer(&[X]).0, &["value reference 0 ('x') is a Real variable, not Integer"]);
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        fmu.set_boolean(&[F], &[1]),
        &["fmi2SetBoolean: value reference 2 ('F') is a Real variable, not Boolean"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.set_real(&[4242], &[1.0]), &["fmi2SetReal: unknown value reference 4242"]);
    let fmu = in_state(State::StepComplete);
    let mut s: fmi2String = null();
    fmu.refused(
        unsafe { api::get_string::<D>(fmu.c, &X, 1, &mut s) },
        &["fmi2GetString: value reference 0 ('x') is a Real variable, not String"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        unsafe { api::set_string::<D>(fmu.c, &F, 1, &c"a".as_ptr()) },
        &["fmi2SetString: value reference 2 ('F') is a Real variable, not String"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        unsafe { api::set_string::<D>(fmu.c, &4242, 1, &c"a".as_ptr()) },
        &["fmi2SetString: unknown value reference 4242"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.set_real(&[PROGRAM], &[1.0]), &["value reference 9 ('program') is a String variable, not Real"]);
}

#[test]
fn causality_and_variability_rules_for_set() {
    // Before initialization: inputs, parameters and exact-initial outputs.
    let fmu = Fmu::new("dummy1");
    assert_eq!(fmu.set_real(&[X, F, K, M], &[0.3, 1.0, 5.0, 2.0]), fmi2OK);
    fmu.refused(fmu.set_real(&[V], &[1.0]), &["fmi2SetReal: variable 'v' (value reference 1, causality Local"]);
    let fmu = Fmu::new("dummy1");
    fmu.refused(fmu.set_real(&[A], &[1.0]), &["variable 'a' (value reference 7, causality Output, variability Continuous) cannot be set in state Instantiated"]);
    let fmu = Fmu::new("dummy1");
    fmu.refused(fmu.set_integer(&[STEPS], &[1]), &["variable 'steps'"]);

    // Between steps: inputs and tunable parameters only.
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.set_real(&[F, M], &[3.0, 2.0]), fmi2OK);
    fmu.refused(fmu.set_real(&[X], &[1.0]), &["variable 'x' (value reference 0, causality Output, variability Continuous) cannot be set in state StepComplete"]);
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        fmu.set_real(&[K], &[1.0]),
        &["variable 'k' (value reference 3, causality Parameter, variability Fixed) cannot be set in state StepComplete"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.set_boolean(&[DAMPED], &[1]), &["variable 'damped'"]);
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.set_integer(&[NSUB], &[3]), &["variable 'nsub'"]);
}

#[test]
fn inputs_set_between_steps_update_feed_through_outputs() {
    let fmu = in_state(State::StepComplete);
    let before = fmu.real(A);
    assert_eq!(fmu.set_real(&[F], &[5.0]), fmi2OK);
    assert_eq!(fmu.real(A), before + 5.0, "inputs_changed must have been called");
    assert_eq!(fmu.set_real(&[M], &[2.0]), fmi2OK);
    assert_eq!(fmu.real(A), (before + 5.0) / 2.0);
}

#[test]
fn a_refused_multi_value_set_changes_nothing() {
    let fmu = in_state(State::InitializationMode);
    let before = fmu.get_real(&[X, F, K, M]).1;
    // Rejected by the model at the 3rd value (k < 0) after two were set.
    fmu.refused(
        fmu.set_real(&[F, K, X, K, M], &[1.0, 7.0, 0.5, -1.0, 3.0]),
        &["fmi2SetReal: k = -1 refused: below its minimum 0; nothing was set"],
    );
    assert_eq!(fmu.state(), State::Error);
    let after = fmu.get_real(&[X, F, K, M]).1;
    assert_eq!(
        before.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );

    // Rejected by the layer (a forbidden vr at the end): nothing applied either.
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.set_real(&[F, X], &[9.0, 1.0]), &["variable 'x'"]);
    assert_eq!(fmu.real(F), 0.0);

    let fmu = in_state(State::InitializationMode);
    fmu.refused(fmu.set_integer(&[NSUB, NSUB], &[3, 0]), &["nsub = 0 refused: must be >= 1"]);
    assert_eq!(fmu.get_integer(&[NSUB]).1, vec![10]);
}

#[test]
fn non_finite_reals_reach_the_model_which_refuses() {
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.set_real(&[F], &[f64::NAN]), &["fmi2SetReal: F = NaN refused: not finite"]);
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.set_real(&[F], &[f64::INFINITY]), &["F = inf refused: not finite"]);
    assert_eq!(fmu.real(F), 0.0);
}

// ---------------------------------------------------------------------------
// Logging

#[test]
fn messages_carry_the_instance_name_even_with_percent_signs() {
    let name = "robot %s %n %d 100%";
    let fmu = Fmu::new(name);
    assert_eq!(fmu.debug_logging(true, &["log%sBogus%n"]), fmi2Status::fmi2Warning);
    let m = fmu.messages().pop().unwrap();
    assert!(m.text.contains("unknown log category \"log%sBogus%n\""), "{}", m.text);
    assert_eq!(m.instance, name);
    assert!(m.text.starts_with("fmi2SetDebugLogging: "));
}

#[test]
fn errors_are_always_sent_debug_messages_only_when_enabled() {
    let fmu = in_state(State::StepComplete);
    fmu.run(2, 0.1);
    assert!(fmu.messages().is_empty(), "logging is off: no call messages");
    assert_eq!(fmu.debug_logging(true, &["logCalls"]), fmi2OK);
    fmu.clear();
    fmu.run(1, 0.1);
    fmu.real(X);
    let msgs = fmu.messages();
    assert!(
        msgs.iter().any(|m| m.category == "logCalls" && m.text.starts_with("fmi2DoStep(currentCommunicationPoint=0.2")),
        "{msgs:?}"
    );
    assert!(msgs.iter().any(|m| m.category == "logCalls" && m.text == "fmi2GetReal(vr=[0], nvr=1)"), "{msgs:?}");
    assert_eq!(fmu.debug_logging(false, &[]), fmi2OK);
    fmu.clear();
    fmu.run(1, 0.1);
    assert!(fmu.messages().is_empty());

    // loggingOn at instantiation switches the status categories on, not the calls (as a
    // master on the FMI Library instantiates): the NULL resource location is warned about,
    // no call is logged until logCalls is named.
    let (c, log) = try_new("on", None, true);
    let fmu = Fmu::adopt(c, log);
    fmu.init();
    let msgs = fmu.messages();
    assert!(
        msgs.iter().any(|m| m.category == "logStatusWarning" && m.text.contains("fmuResourceLocation")),
        "{msgs:?}"
    );
    assert!(msgs.iter().all(|m| m.category != "logCalls"), "{msgs:?}");
    assert_eq!(fmu.debug_logging(true, &["logCalls"]), fmi2OK);
    fmu.run(1, 0.1);
    assert!(fmu.messages().iter().any(|m| m.category == "logCalls" && m.text.starts_with("fmi2DoStep(")));
    // fmi2SetDebugLogging(fmi2True) with no category: "all debug messages" (FMI 2.0).
    let (c, log) = try_new("all", None, false);
    let fmu = Fmu::adopt(c, log);
    assert_eq!(fmu.debug_logging(true, &[]), fmi2OK);
    fmu.init();
    assert!(fmu.messages().iter().any(|m| m.text == "fmi2ExitInitializationMode()"));
}

#[test]
fn a_misspelt_log_category_is_a_warning_naming_it_that_changes_nothing() {
    // Instantiated with loggingOn = false: the warning is sent all the same.
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.debug_logging(true, &["logCalls", "logEverything"]), fmi2Status::fmi2Warning);
    let last = fmu.messages().last().cloned().expect("a warning must be logged");
    assert_eq!((last.status, last.category.as_str()), (fmi2Status::fmi2Warning, "logStatusWarning"));
    for needle in [
        "fmi2SetDebugLogging: unknown log category \"logEverything\" (known: logStatusWarning",
        "no category was changed",
    ] {
        assert!(last.text.contains(needle), "message {:?} lacks {needle:?}", last.text);
    }
    // The instance goes on, and logCalls, named beside the typo, stayed off.
    fmu.clear();
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
    assert!(fmu.messages().iter().all(|m| m.category != "logCalls"), "{:?}", fmu.messages());
}

// ---------------------------------------------------------------------------
// Stepping

#[test]
fn do_step_argument_checks() {
    for (h, needle) in
        [(0.0, "must be > 0 and finite, got 0"), (-0.1, "got -0.1"), (f64::NAN, "got NaN"), (f64::INFINITY, "got inf")]
    {
        let fmu = in_state(State::StepComplete);
        fmu.refused(fmu.step(0.0, h), &[needle]);
    }
    let fmu = in_state(State::StepComplete);
    fmu.refused(fmu.step(0.5, 0.1), &["fmi2DoStep: currentCommunicationPoint 0.5 is not the FMU's current time 0"]);

    // Within tolerance of the model's time is accepted.
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.step(1e-12, 0.1), fmi2OK);

    let fmu = Fmu::new("dummy1");
    fmu.setup_at(0.0, Some(0.25));
    fmu.enter();
    fmu.exit();
    assert_eq!(fmu.step(0.0, 0.125), fmi2OK);
    assert_eq!(fmu.step(0.125, 0.125 + 1e-12), fmi2OK, "rounding beyond stopTime is tolerated");
    let fmu2 = Fmu::new("dummy1");
    fmu2.setup_at(0.0, Some(0.25));
    fmu2.enter();
    fmu2.exit();
    fmu2.refused(fmu2.step(0.0, 0.3), &["fmi2DoStep: step from 0 to 0.3 goes beyond stopTime 0.25"]);
}

#[test]
fn discarded_step_and_what_may_follow() {
    let fmu = in_state(State::StepComplete);
    fmu.run(3, 0.1);
    let mut saved = null_mut();
    assert_eq!(fmu.get_state(&mut saved), fmi2OK);
    let x_before = fmu.real(X);
    assert_eq!(fmu.set_real(&[F], &[2.0 * HUGE_FORCE]), fmi2OK);
    fmu.clear();
    assert_eq!(fmu.step(0.30000000000000004, 0.1), fmi2Discard);
    let m = fmu.messages().pop().unwrap();
    assert_eq!((m.status, m.category.as_str()), (fmi2Discard, "logStatusDiscard"));
    assert!(m.text.contains("force 2000000 too large"), "{}", m.text);
    assert_eq!(fmu.state(), State::StepFailed);

    let mut t = 0.0;
    assert_eq!(unsafe { api::get_real_status::<D>(fmu.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
    assert_eq!(t, 0.30000000000000004);
    let mut term = 7;
    assert_eq!(unsafe { api::get_boolean_status::<D>(fmu.c, fmi2Terminated, &mut term) }, fmi2OK);
    assert_eq!(term, fmi2False);
    assert_eq!(fmu.real(X), x_before, "values stay readable and unchanged");

    // Back to the saved state and on.
    assert_eq!(fmu.set_state(saved), fmi2OK);
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fmu.real(F), 0.0);
    fmu.run(1, 0.1);
    assert_eq!(fmu.free_state(&mut saved), fmi2OK);
    assert!(saved.is_null());

    let fmu = in_state(State::StepFailed);
    assert_eq!(unsafe { api::terminate::<D>(fmu.c) }, fmi2OK);
    let fmu = in_state(State::StepFailed);
    assert_eq!(unsafe { api::reset::<D>(fmu.c) }, fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
}

#[test]
fn status_queries() {
    let fmu = in_state(State::StepComplete);
    fmu.run(2, 0.25);
    let mut t = 0.0;
    assert_eq!(unsafe { api::get_real_status::<D>(fmu.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
    assert_eq!(t, 0.5);
    let mut st = fmi2OK;
    assert_eq!(unsafe { api::get_status::<D>(fmu.c, fmi2DoStepStatus, &mut st) }, fmi2Discard);
    assert!(fmu.last().contains("fmi2GetStatus: status kind 0 not available"), "{}", fmu.last());
    assert_eq!(unsafe { api::get_status::<D>(fmu.c, fmi2PendingStatus, &mut st) }, fmi2Discard);
    let mut i = 0;
    assert_eq!(unsafe { api::get_integer_status::<D>(fmu.c, fmi2DoStepStatus, &mut i) }, fmi2Discard);
    let mut s: fmi2String = null();
    assert_eq!(unsafe { api::get_string_status::<D>(fmu.c, fmi2PendingStatus, &mut s) }, fmi2Discard);
    assert_eq!(unsafe { api::get_real_status::<D>(fmu.c, 99, &mut t) }, fmi2Discard);
    assert!(fmu.last().contains("unknown fmi2StatusKind"));
    assert_eq!(fmu.state(), State::StepComplete, "an unavailable status is no error");
}

#[test]
fn cancel_step_and_unsupported_features() {
    let fmu = in_state(State::StepComplete);
    fmu.refused(unsafe { api::cancel_step::<D>(fmu.c) }, &["fmi2CancelStep: not supported: fmi2DoStep is synchronous"]);
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        unsafe { api::get_directional_derivative::<D>(fmu.c, &X, 1, &F, 1, &1.0, &mut 0.0) },
        &["fmi2GetDirectionalDerivative: not supported (providesDirectionalDerivative=false)"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        unsafe { api::set_real_input_derivatives::<D>(fmu.c, &F, 1, &1, &1.0) },
        &["fmi2SetRealInputDerivatives: not supported (canInterpolateInputs=false)"],
    );
    let fmu = in_state(State::StepComplete);
    fmu.refused(
        unsafe { api::get_real_output_derivatives::<D>(fmu.c, &X, 1, &1, &mut 0.0) },
        &["fmi2GetRealOutputDerivatives: not supported (MaxOutputDerivativeOrder=0)"],
    );
}

#[test]
fn a_panic_in_the_model_becomes_fatal_and_never_unwinds() {
    let fmu = in_state(State::StepComplete);
    fmu.set_real(&[F], &[PANIC_FORCE]);
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let status = fmu.step(0.0, 0.1);
    std::panic::set_hook(prev);
    assert_eq!(status, fmi2Fatal);
    let m = fmu.messages().pop().unwrap();
    assert_eq!((m.status, m.category.as_str()), (fmi2Fatal, "logStatusFatal"));
    assert!(m.text.contains("fmi2DoStep: internal error (panic): boom at t = 0"), "{}", m.text);
    assert_eq!(fmu.state(), State::Fatal);
    fmu.refused(fmu.get_real(&[X]).0, &["fmi2GetReal: not allowed in state Fatal"]);
    fmu.refused(unsafe { api::reset::<D>(fmu.c) }, &["fmi2Reset: not allowed in state Fatal"]);
    assert_eq!(fmu.state(), State::Fatal);
    // Dropping `fmu` frees it: allowed in Fatal.
}

// ---------------------------------------------------------------------------
// FMU state

#[test]
fn get_set_fmu_state_reruns_bit_identically() {
    let fmu = in_state(State::StepComplete);
    fmu.set_real(&[F], &[1.5]);
    fmu.run(10, 0.05);
    let mut s = null_mut();
    assert_eq!(fmu.get_state(&mut s), fmi2OK);
    assert!(!s.is_null());
    let first = fmu.run(20, 0.05);
    assert_eq!(fmu.set_state(s), fmi2OK);
    assert_eq!(fmu.run(20, 0.05), first);

    // Reusing a non-NULL *FMUstate overwrites it in place.
    let again = s;
    assert_eq!(fmu.get_state(&mut s), fmi2OK);
    assert_eq!(s, again);
    let second = fmu.run(5, 0.05);
    assert_eq!(fmu.set_state(s), fmi2OK);
    assert_eq!(fmu.run(5, 0.05), second);

    assert_eq!(fmu.free_state(&mut s), fmi2OK);
    assert!(s.is_null());
    assert_eq!(fmu.free_state(&mut s), fmi2OK, "freeing NULL is a no-op");
}

#[test]
fn fmu_state_restores_the_fmi_state_too() {
    let fmu = Fmu::new("dummy1");
    let mut s = null_mut();
    assert_eq!(fmu.get_state(&mut s), fmi2OK);
    fmu.init();
    fmu.run(3, 0.1);
    unsafe { api::terminate::<D>(fmu.c) };
    assert_eq!(fmu.set_state(s), fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
    fmu.init();
    fmu.free_state(&mut s);

    // Restoring an earlier state leaves the Error state.
    let fmu = in_state(State::StepComplete);
    fmu.get_state(&mut s);
    fmu.step(9.0, 1.0);
    assert_eq!(fmu.state(), State::Error);
    assert_eq!(fmu.set_state(s), fmi2OK);
    assert_eq!(fmu.state(), State::StepComplete);
    fmu.free_state(&mut s);
}

#[test]
fn a_state_of_another_fmu_or_garbage_is_refused() {
    let fmu = in_state(State::StepComplete);
    let mut garbage = [0u128; 8];
    fmu.refused(
        fmu.set_state(garbage.as_mut_ptr() as fmi2FMUstate),
        &["fmi2SetFMUstate: FMU state was not created by this FMU"],
    );
}

#[test]
fn serialized_state_restores_in_a_new_instance() {
    let a = in_state(State::StepComplete);
    a.set_real(&[F], &[0.7]);
    a.run(7, 0.1);
    let mut s = null_mut();
    a.get_state(&mut s);
    let bytes = a.serialize(s);
    let continued = a.run(10, 0.1);

    // A new instance right after instantiation (as FMPy restores).
    let b = Fmu::new("restored");
    let mut sb = null_mut();
    assert_eq!(b.deserialize(&bytes, &mut sb), fmi2OK, "{}", b.last());
    assert_eq!(b.serialize(sb), bytes, "re-serializing gives the same bytes");
    assert_eq!(b.set_state(sb), fmi2OK);
    assert_eq!(b.state(), State::StepComplete);
    assert_eq!(b.run(10, 0.1), continued);

    // Deserializing into an existing state overwrites it.
    let mut sc = null_mut();
    b.get_state(&mut sc);
    let before = sc;
    assert_eq!(b.deserialize(&bytes, &mut sc), fmi2OK);
    assert_eq!(sc, before);
    assert_eq!(b.set_state(sc), fmi2OK);
    assert_eq!(b.run(10, 0.1), continued);

    // Size mismatch on serialize.
    let mut n = 0;
    unsafe { api::serialized_fmu_state_size::<D>(a.c, s, &mut n) };
    let mut small = vec![0 as c_char; n - 1];
    a.refused(
        unsafe { api::serialize_fmu_state::<D>(a.c, s, small.as_mut_ptr(), n - 1) },
        &[&format!("size {} is not the size fmi2SerializedFMUstateSize returns ({n})", n - 1)],
    );
    for p in [&mut s, &mut sb, &mut sc] {
        b.free_state(p);
    }
}

#[test]
fn bad_serialized_states_are_refused_with_reasons() {
    let a = in_state(State::StepComplete);
    a.run(2, 0.1);
    let mut s = null_mut();
    a.get_state(&mut s);
    let good = a.serialize(s);
    a.free_state(&mut s);
    let n = good.len();

    let check = |bytes: &[u8], needle: &str| {
        let f = in_state(State::StepComplete);
        let mut out = null_mut();
        f.refused(f.deserialize(bytes, &mut out), &[needle]);
        assert!(out.is_null(), "nothing is allocated for a refused state");
    };
    check(&good[..n - 1], &format!("fmi2DeSerializeFMUstate: truncated: {} bytes of {n}", n - 1));
    check(&good[..10], "truncated: 10 bytes of at least 12");
    check(&[], "truncated: 0 bytes of at least 8");
    let mut long = good.clone();
    long.push(0);
    check(&long, &format!("{} bytes given, but the state has {n}", n + 1));

    let mut bad = good.clone();
    bad[0] ^= 0xff;
    check(&bad, "bad magic bytes");

    let mut bad = good.clone();
    bad[8] = 99; // FMI-layer format version
    check(&bad, "state has FMI-layer format version 99, this FMU reads version 1");

    // The crate version string starts at 12 (u32 length, then bytes).
    let mut bad = good.clone();
    let vlen = u32::from_le_bytes(bad[12..16].try_into().unwrap()) as usize;
    bad[16] = b'7';
    let mut theirs = env!("CARGO_PKG_VERSION").to_owned();
    theirs.replace_range(0..1, "7");
    check(&bad, &format!("fmi2DeSerializeFMUstate: state is from FMU version {theirs}"));
    let mut bad = good.clone();
    let guid_at = 16 + vlen + 4;
    bad[guid_at + 1] = if bad[guid_at + 1] == b'0' { b'1' } else { b'0' };
    check(&bad, &format!("this is {} (GUID {})", env!("CARGO_PKG_VERSION"), guid::<D>()));

    let model_version_at = guid_at + guid::<D>().len();
    let mut bad = good.clone();
    bad[model_version_at] = 5;
    check(&bad, "state has model state format version 5, this FMU reads version 4");

    // Bad state code in the layer fields.
    let layer_at = model_version_at + 4 + 8;
    let mut bad = good.clone();
    bad[layer_at] = 200;
    check(&bad, "invalid FMI state code 200");
}

// ---------------------------------------------------------------------------
// Reset, several instances

#[test]
fn reset_then_rerun_is_bit_identical() {
    let fmu = Fmu::new("dummy1");
    let script = |fmu: &Fmu| {
        fmu.setup_at(0.0, None);
        fmu.set_real(&[K, X], &[15.0, 0.3]);
        fmu.enter();
        fmu.exit();
        fmu.set_real(&[F], &[0.25]);
        let mut out = fmu.run(50, 0.02);
        fmu.set_real(&[M], &[3.0]);
        out.extend(fmu.run(50, 0.02));
        out
    };
    assert_eq!(fmu.debug_logging(true, &["logCalls"]), fmi2OK);
    let first = script(&fmu);
    assert_eq!(unsafe { api::terminate::<D>(fmu.c) }, fmi2OK);
    assert_eq!(unsafe { api::reset::<D>(fmu.c) }, fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
    assert_eq!(unsafe { api::model_of::<D>(fmu.c) }.unwrap(), &Dummy::new());
    fmu.clear();
    assert_eq!(script(&fmu), first);
    assert!(fmu.messages().iter().any(|m| m.category == "logCalls"), "logging settings survive reset");
    assert!(fmu.messages().iter().all(|m| m.instance == "dummy1"));
}

#[test]
fn two_instances_are_independent() {
    let a = Fmu::new("a");
    let b = Fmu::new("b");
    a.init();
    b.init();
    a.set_real(&[F], &[1.0]);
    b.set_real(&[F], &[-2.0]);
    let mut ta = vec![];
    let mut tb = vec![];
    for _ in 0..20 {
        ta.extend(a.run(1, 0.1));
        tb.extend(b.run(2, 0.05));
    }
    let solo_a = Fmu::new("a");
    solo_a.init();
    solo_a.set_real(&[F], &[1.0]);
    assert_eq!(solo_a.run(20, 0.1), ta);
    let solo_b = Fmu::new("b");
    solo_b.init();
    solo_b.set_real(&[F], &[-2.0]);
    assert_eq!(solo_b.run(40, 0.05), tb);

    // An error in one leaves the other alone; each logs under its own name.
    a.step(99.0, 1.0);
    assert_eq!(a.state(), State::Error);
    assert_eq!(b.state(), State::StepComplete);
    assert!(a.messages().iter().all(|m| m.instance == "a"));
    assert!(b.messages().is_empty());
}

// ---------------------------------------------------------------------------
// The exported-function macro

mod exported {
    fmi2_export::__fmi2_functions!([] super::Dummy);
}

#[test]
fn the_export_macro_forwards_with_the_standard_signatures() {
    use exported::*;
    // The FMI 2.0 function pointer types, spelled out.
    let _: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component = fmi2Instantiate;
    let _: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status = fmi2DoStep;
    let _: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status =
        fmi2GetReal;
    let _: unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status =
        fmi2DeSerializeFMUstate;
    let _: unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status = fmi2GetBooleanStatus;
    let _: unsafe extern "C" fn(fmi2Component) = fmi2FreeInstance;

    let log = Log::default();
    let f = callbacks(&log);
    let g = guid_c();
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        let c = fmi2Instantiate(c"m".as_ptr(), fmi2CoSimulation, g.as_ptr(), null(), &f, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetDebugLogging(c, 0, 0, null()), fmi2OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), fmi2OK);
        assert_eq!(fmi2SetReal(c, &F, 1, &2.0), fmi2OK);
        assert_eq!(fmi2SetInteger(c, &NSUB, 1, &5), fmi2OK);
        assert_eq!(fmi2SetBoolean(c, &DAMPED, 1, &1), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 0), fmi2OK);
        let mut st = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut st), fmi2OK);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut n), fmi2OK);
        let mut buf = vec![0 as c_char; n];
        assert_eq!(fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), n), fmi2OK);
        let mut st2 = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(c, buf.as_ptr(), n, &mut st2), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.5, 0.5, 0), fmi2OK);
        assert_eq!(fmi2SetFMUstate(c, st2), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut st), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut st2), fmi2OK);
        let mut x = [0.0];
        assert_eq!(fmi2GetReal(c, &X, 1, x.as_mut_ptr()), fmi2OK);
        let mut i = [0];
        assert_eq!(fmi2GetInteger(c, &STEPS, 1, i.as_mut_ptr()), fmi2OK);
        assert_eq!(i[0], 1);
        assert_eq!(fmi2GetBoolean(c, &DAMPED, 1, i.as_mut_ptr()), fmi2OK);
        assert_eq!(fmi2GetString(c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(fmi2SetString(c, null(), 0, null()), fmi2OK);
        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert_eq!(t, 0.5);
        let mut b = 1;
        assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut b), fmi2OK);
        let mut s = fmi2OK;
        assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut s), fmi2Discard);
        assert_eq!(fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i[0]), fmi2Discard);
        let mut str_: fmi2String = null();
        assert_eq!(fmi2GetStringStatus(c, fmi2PendingStatus, &mut str_), fmi2Discard);
        assert_eq!(fmi2Terminate(c), fmi2OK);
        assert_eq!(fmi2Reset(c), fmi2OK);
        assert_eq!(fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2OK);
        assert_eq!(fmi2SetRealInputDerivatives(c, null(), 0, null(), null()), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2OK);
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        assert_eq!(fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()), fmi2Error);
        assert_eq!(fmi2CancelStep(c), fmi2Error);
        fmi2FreeInstance(c);
    }
}
