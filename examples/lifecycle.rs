//! The whole life of FMU instances, repeated, through the `fmi2*` functions of
//! each FMU: for valgrind memcheck (`build/memcheck`), which must find no
//! invalid access and no leak. One cycle, written once ([`lifecycle!`]), for
//! both models: the robot (`RobotFmu`, through its exported `#[no_mangle]`
//! symbols, as its cdylib defines them) and the controller (`ControllerFmu`,
//! through the same forwarding functions, mangled so that they do not collide
//! with the robot's). What differs between the models is in [`Lifecycle`].
//!
//! Each cycle: instantiate, set start values and parameters, initialize, step
//! with every Real input set and every Real read, get / serialize / deserialize
//! / set FMU states (also into a second instance), refused calls (error paths,
//! a truncated state, a huge step: discarded by the robot, completed by the
//! controller), reset, run again, terminate, free. Each cycle then does the same in model
//! exchange (`model_exchange_cycle`): explicit Euler steps over
//! `fmi2SetContinuousStates` / `fmi2GetDerivatives`, event indicators, an event, FMU
//! states, refused calls, reset, terminate, free.
//!
//! `cargo run --release --example lifecycle [cycles] [robot|controller|both]`
//! (default 20 cycles, both models).

use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};

use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2Status::*;
use fmi2_export::types::*;
use fmi2_export::variables::{Causality, VarType};
use fmi2_export::FmuModel;

/// What the cycle needs to know about a model (variables by name).
trait Lifecycle: FmuModel {
    /// Real start values and parameters set before initialization.
    const START_REALS: &'static [(&'static str, f64)];
    const START_INTEGERS: &'static [(&'static str, i32)];
    /// Booleans set to true before initialization.
    const START_BOOLEANS: &'static [&'static str];
    /// The status of a communication step of 1e300 s.
    const HUGE_STEP: fmi2Status;
}

impl Lifecycle for RobotFmu {
    const START_REALS: &'static [(&'static str, f64)] =
        &[("joint[2].initialAngle", 0.1), ("joint[3].initialAngle", -0.2)];
    const START_INTEGERS: &'static [(&'static str, i32)] = &[];
    const START_BOOLEANS: &'static [&'static str] = &["hardStops.enabled"];
    const HUGE_STEP: fmi2Status = fmi2Discard; // more than MAX_SUBSTEPS RK4 steps
}

impl Lifecycle for ControllerFmu {
    const START_REALS: &'static [(&'static str, f64)] =
        &[("trajectory.override", 0.8), ("trajectory.dwellBefore", 0.05)];
    const START_INTEGERS: &'static [(&'static str, i32)] = &[("trajectory.experiment", 2)];
    const START_BOOLEANS: &'static [&'static str] = &[];
    const HUGE_STEP: fmi2Status = fmi2OK; // static: every step completes
}

fn vr<M: FmuModel>(name: &str) -> u32 {
    M::variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{}: no {name}", M::MODEL_IDENTIFIER))
        .value_reference
}

/// Value references of the Real inputs (set before every step) and of all Reals (read after it).
struct Io {
    inputs: Vec<u32>,
    reals: Vec<u32>,
}

/// Value references of the Real variables of `M`, all or only the inputs.
fn reals<M: FmuModel>(inputs_only: bool) -> Vec<u32> {
    M::variables()
        .iter()
        .filter(|v| v.var_type == VarType::Real && (!inputs_only || v.causality == Causality::Input))
        .map(|v| v.value_reference)
        .collect()
}

static MESSAGES: AtomicUsize = AtomicUsize::new(0);

/// The FMU always logs with the format "%s" and one string argument; a
/// non-variadic function taking it as a sixth parameter is called the same way
/// on x86-64 System V and Linux AArch64 (see tests/fmi/c_api.rs).
unsafe extern "C" fn logger(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    message: *const c_char,
) {
    let _ = CStr::from_ptr(message).to_bytes().len();
    MESSAGES.fetch_add(1, Ordering::Relaxed);
}

fn callbacks() -> fmi2CallbackFunctions {
    type Fixed =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);
    let logger = unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
        >(logger)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

pub fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2OK, "{what}");
}

/// The cycle for one model, in module `$module` beside that model's `fmi2*`
/// functions (the item `$functions` defines them there).
macro_rules! lifecycle {
    ($module:ident, $model:ty, $functions:item) => {
        mod $module {
            use super::*;
            use fmi2_export::guid;

            type M = $model;
            $functions
            use exports::*;

            unsafe fn instantiate(name: &CStr, functions: &fmi2CallbackFunctions, logging_on: bool) -> fmi2Component {
                let g = std::ffi::CString::new(guid::<M>()).unwrap();
                let c = fmi2Instantiate(
                    name.as_ptr(),
                    fmi2CoSimulation,
                    g.as_ptr(),
                    c"file:///tmp/lifecycle%20test/resources".as_ptr(),
                    functions,
                    fmi2False,
                    logging_on as fmi2Boolean,
                );
                assert!(!c.is_null());
                c
            }

            unsafe fn initialize(c: fmi2Component) {
                ok(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "setup");
                ok(fmi2EnterInitializationMode(c), "enter");
                ok(fmi2ExitInitializationMode(c), "exit");
            }

            /// `n` steps of 0.01 s from `t` with inputs set before each; the last outputs.
            unsafe fn run(c: fmi2Component, t: &mut f64, n: usize, io: &Io) -> Vec<f64> {
                let (inputs, reals) = (&io.inputs, &io.reals);
                let mut out = vec![0.0; reals.len()];
                for k in 0..n {
                    let u: Vec<f64> = (0..inputs.len()).map(|i| ((k + i) as f64 * 0.1).sin()).collect();
                    ok(fmi2SetReal(c, inputs.as_ptr(), inputs.len(), u.as_ptr()), "set inputs");
                    ok(fmi2DoStep(c, *t, 0.01, fmi2True), "step");
                    *t += 0.01;
                    ok(fmi2GetReal(c, reals.as_ptr(), reals.len(), out.as_mut_ptr()), "get reals");
                }
                out
            }

            unsafe fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Vec<c_char> {
                let mut n = 0;
                ok(fmi2SerializedFMUstateSize(c, s, &mut n), "size");
                let mut buf = vec![0 as c_char; n];
                ok(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), n), "serialize");
                buf
            }

            pub unsafe fn cycle(functions: &fmi2CallbackFunctions, io: &Io, k: usize) {
                let a = instantiate(c"lifecycle a", functions, k % 2 == 0);
                ok(fmi2SetDebugLogging(a, fmi2True, 1, [c"logStatusError".as_ptr()].as_ptr()), "debug logging");
                for &(name, value) in M::START_REALS {
                    ok(fmi2SetReal(a, &super::vr::<M>(name), 1, &value), name);
                }
                for &(name, value) in M::START_INTEGERS {
                    ok(fmi2SetInteger(a, &super::vr::<M>(name), 1, &value), name);
                }
                for &name in M::START_BOOLEANS {
                    ok(fmi2SetBoolean(a, &super::vr::<M>(name), 1, &fmi2True), name);
                }
                initialize(a);
                let mut t = 0.0;
                run(a, &mut t, 20, io);

                // FMU state: get, serialize, deserialize, set; into a second instance too.
                let mut s = null_mut();
                ok(fmi2GetFMUstate(a, &mut s), "get state");
                let bytes = serialize(a, s);
                let t_saved = t;
                let after = run(a, &mut t, 10, io);
                ok(fmi2GetFMUstate(a, &mut s), "get state into the existing one");
                ok(fmi2SetFMUstate(a, s), "set state");
                let b = instantiate(c"lifecycle b", functions, false);
                let mut sb = null_mut();
                ok(fmi2DeSerializeFMUstate(b, bytes.as_ptr(), bytes.len(), &mut sb), "deserialize");
                ok(fmi2DeSerializeFMUstate(b, bytes.as_ptr(), bytes.len(), &mut sb), "deserialize into the existing one");
                ok(fmi2SetFMUstate(b, sb), "set deserialized state");
                let mut tb = t_saved;
                assert_eq!(run(b, &mut tb, 10, io), after, "the restored instance continues identically");

                // Refusals: a truncated state, an unknown variable, a huge step (discarded).
                let mut bad = null_mut();
                assert_eq!(fmi2DeSerializeFMUstate(b, bytes.as_ptr(), bytes.len() / 2, &mut bad), fmi2Error);
                assert!(bad.is_null());
                ok(fmi2SetFMUstate(b, sb), "restore after the error");
                assert_eq!(fmi2GetReal(b, &99_999, 1, &mut 0.0), fmi2Error);
                ok(fmi2SetFMUstate(b, sb), "restore after the error");
                assert_eq!(fmi2DoStep(b, t_saved, 1e300, fmi2True), M::HUGE_STEP);
                ok(fmi2FreeFMUstate(b, &mut sb), "free state b");
                ok(fmi2Terminate(b), "terminate b");
                fmi2FreeInstance(b);

                // Reset and a second run in the same instance.
                ok(fmi2Reset(a), "reset");
                initialize(a);
                let mut t = 0.0;
                run(a, &mut t, 20, io);
                ok(fmi2FreeFMUstate(a, &mut s), "free state a");
                ok(fmi2Terminate(a), "terminate a");
                fmi2FreeInstance(a);
            }
            /// The model in model exchange: one instance through its life, and a second
            /// one that an FMU state is restored into.
            pub unsafe fn model_exchange_cycle(functions: &fmi2CallbackFunctions, io: &Io, _k: usize) {
    let nx = fmi2_export::model_exchange::continuous_states(&M::variables()).len();
    let nz = M::MODEL_EXCHANGE.map_or(0, |i| i.event_indicators);
    let g = std::ffi::CString::new(guid::<M>()).unwrap();
    let instantiate = |name: &CStr| {
        let c = fmi2Instantiate(name.as_ptr(), fmi2ModelExchange, g.as_ptr(), null(), functions, fmi2False, fmi2False);
        assert!(!c.is_null());
        c
    };
    let a = instantiate(c"lifecycle me a");
    let (name, value) = M::START_REALS[0];
    ok(fmi2SetReal(a, &super::vr::<M>(name), 1, &value), "start value");
    ok(fmi2SetupExperiment(a, fmi2True, 1e-6, 0.0, fmi2False, 0.0), "setup");
    ok(fmi2EnterInitializationMode(a), "enter");
    ok(fmi2ExitInitializationMode(a), "exit");
    let mut info = fmi2EventInfo::default();
    ok(fmi2NewDiscreteStates(a, &mut info), "new discrete states");
    ok(fmi2EnterContinuousTimeMode(a), "continuous time");
    let (mut x, mut dx, mut z, mut nominal) = (vec![0.0; nx], vec![0.0; nx], vec![0.0; nz], vec![0.0; nx]);
    let mut out = vec![0.0; io.reals.len()];
    ok(fmi2GetNominalsOfContinuousStates(a, nominal.as_mut_ptr(), nx), "nominals");
    let euler = |c: fmi2Component, steps: usize, t: &mut f64, x: &mut Vec<f64>, dx: &mut Vec<f64>| {
        for k in 0..steps {
            let u: Vec<f64> = (0..io.inputs.len()).map(|i| ((k + i) as f64 * 0.1).sin()).collect();
            ok(fmi2SetReal(c, io.inputs.as_ptr(), io.inputs.len(), u.as_ptr()), "set inputs");
            ok(fmi2SetTime(c, *t), "set time");
            ok(fmi2GetContinuousStates(c, x.as_mut_ptr(), nx), "get states");
            ok(fmi2GetDerivatives(c, dx.as_mut_ptr(), nx), "derivatives");
            for i in 0..nx {
                x[i] += 1e-4 * dx[i];
            }
            *t += 1e-4;
            ok(fmi2SetContinuousStates(c, x.as_ptr(), nx), "set states");
            let (mut event, mut terminate) = (0, 0);
            ok(fmi2CompletedIntegratorStep(c, fmi2True, &mut event, &mut terminate), "completed step");
        }
    };
    let mut t = 0.0;
    euler(a, 50, &mut t, &mut x, &mut dx);
    ok(fmi2GetEventIndicators(a, z.as_mut_ptr(), nz), "event indicators");
    ok(fmi2GetReal(a, io.reals.as_ptr(), io.reals.len(), out.as_mut_ptr()), "get reals");
    ok(fmi2EnterEventMode(a), "event mode");
    ok(fmi2NewDiscreteStates(a, &mut info), "new discrete states");
    ok(fmi2EnterContinuousTimeMode(a), "continuous time");

    let mut s = null_mut();
    ok(fmi2GetFMUstate(a, &mut s), "get state");
    let mut n = 0;
    ok(fmi2SerializedFMUstateSize(a, s, &mut n), "size");
    let mut bytes = vec![0 as c_char; n];
    ok(fmi2SerializeFMUstate(a, s, bytes.as_mut_ptr(), n), "serialize");
    let b = instantiate(c"lifecycle me b");
    let mut sb = null_mut();
    ok(fmi2DeSerializeFMUstate(b, bytes.as_ptr(), n, &mut sb), "deserialize");
    ok(fmi2SetFMUstate(b, sb), "set deserialized state");
    let mut tb = t;
    euler(b, 10, &mut tb, &mut x, &mut dx);
    // Refusals: a state vector of the wrong length, a co-simulation call; a non-finite
    // state is discarded (the instance goes on).
    let mut bad = vec![f64::NAN; nx + 1];
    assert_eq!(fmi2SetContinuousStates(b, bad.as_ptr(), nx + 1), fmi2Error);
    ok(fmi2SetFMUstate(b, sb), "restore after the error");
    if nx > 0 {
        assert_eq!(fmi2SetContinuousStates(b, bad.as_ptr(), nx), fmi2Discard);
    }
    assert_eq!(fmi2GetDerivatives(b, bad.as_mut_ptr(), nx + 1), fmi2Error);
    ok(fmi2SetFMUstate(b, sb), "restore after the error");
    assert_eq!(fmi2DoStep(b, tb, 0.01, fmi2True), fmi2Error);
    ok(fmi2SetFMUstate(b, sb), "restore after the error");
    ok(fmi2FreeFMUstate(b, &mut sb), "free state b");
    ok(fmi2Terminate(b), "terminate b");
    fmi2FreeInstance(b);

    ok(fmi2Reset(a), "reset");
    ok(fmi2SetupExperiment(a, fmi2False, 0.0, 0.0, fmi2False, 0.0), "setup");
    ok(fmi2EnterInitializationMode(a), "enter");
    ok(fmi2ExitInitializationMode(a), "exit");
    ok(fmi2EnterContinuousTimeMode(a), "continuous time");
    let mut t = 0.0;
    euler(a, 20, &mut t, &mut x, &mut dx);
    ok(fmi2FreeFMUstate(a, &mut s), "free state a");
    ok(fmi2Terminate(a), "terminate a");
    fmi2FreeInstance(a);
}

        }
    };
}

// The 44 exported symbols of the robot, defined in this example exactly as the FMU's
// cdylib (fmus/robot/src/lib.rs) defines them (the library crate is an rlib without them).
lifecycle!(
    robot,
    RobotFmu,
    pub mod exports {
        fmi2_export::export_fmi2_model_exchange!(fanuc_am100ib::robot_fmu::RobotFmu);
    }
);
// The controller's 44, the same forwarding functions without #[no_mangle] (one binary
// can export only one FMU's symbols); its cdylib is fmus/controller/.
lifecycle!(
    controller,
    ControllerFmu,
    pub mod exports {
        fmi2_export::__fmi2_functions!(@all [] fanuc_am100ib::controller_fmu::ControllerFmu, instantiate_model_exchange);
        fmi2_export::__fmi2_model_exchange_functions!([] fanuc_am100ib::controller_fmu::ControllerFmu);
    }
);

type Cycle = unsafe fn(&fmi2CallbackFunctions, &Io, usize);

/// `cycles` cycles of `M`, each in co-simulation and in model exchange.
fn cycles<M: Lifecycle>(cycles: usize, functions: &fmi2CallbackFunctions, cycle: Cycle, model_exchange_cycle: Cycle) {
    let io = Io { inputs: reals::<M>(true), reals: reals::<M>(false) };
    for k in 0..cycles {
        unsafe { cycle(functions, &io, k) };
        unsafe { model_exchange_cycle(functions, &io, k) };
    }
    println!(
        "lifecycle: {} {cycles} cycles, {} log messages so far",
        M::MODEL_IDENTIFIER,
        MESSAGES.load(Ordering::Relaxed)
    );
}

fn main() {
    let n: usize = std::env::args().nth(1).map_or(20, |a| a.parse().expect("cycles"));
    let which = std::env::args().nth(2).unwrap_or_else(|| "both".into());
    let functions = callbacks();
    unsafe {
        assert_eq!(CStr::from_ptr(robot::exports::fmi2GetVersion()), c"2.0");
        assert!(robot::exports::fmi2Instantiate(null(), fmi2CoSimulation, null(), null(), &functions, 0, 0).is_null());
        assert!(
            controller::exports::fmi2Instantiate(null(), fmi2CoSimulation, null(), null(), &functions, 0, 0).is_null()
        );
    }
    match which.as_str() {
        "robot" => cycles::<RobotFmu>(n, &functions, robot::cycle, robot::model_exchange_cycle),
        "controller" => cycles::<ControllerFmu>(n, &functions, controller::cycle, controller::model_exchange_cycle),
        "both" => {
            cycles::<RobotFmu>(n, &functions, robot::cycle, robot::model_exchange_cycle);
            cycles::<ControllerFmu>(n, &functions, controller::cycle, controller::model_exchange_cycle);
        }
        other => panic!("model {other:?}: robot, controller or both"),
    }
}
