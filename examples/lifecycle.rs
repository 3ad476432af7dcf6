//! The whole life of FMU instances, repeated, through the exported `fmi2*`
//! functions: for valgrind memcheck (`build/memcheck`), which must find no
//! invalid access and no leak.
//!
//! Each cycle: instantiate, set start values and parameters, initialize, step
//! with inputs set and every Real read, get / serialize / deserialize / set FMU
//! states (also into a second instance), refused calls (error paths, a
//! truncated state, a huge step that is discarded), reset, run again,
//! terminate, free.
//!
//! `cargo run --release --example lifecycle [cycles]` (default 20).

use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};

use fanuc_am100ib::fmi2::guid;
use fanuc_am100ib::fmi2::types::*;
use fanuc_am100ib::fmi2::FmuModel;
use fanuc_am100ib::fmu::RobotFmu;
use fmi2Status::*;

// The 34 exported `fmi2*` symbols of the robot, defined in this example exactly as the
// FMU's cdylib (fmus/robot/src/lib.rs) defines them (the library crate is an rlib without them).
fanuc_am100ib::export_fmi2!(fanuc_am100ib::fmu::RobotFmu);

static MESSAGES: AtomicUsize = AtomicUsize::new(0);

/// The FMU always logs with the format "%s" and one string argument; a
/// non-variadic function taking it as a sixth parameter is called the same way
/// on x86-64 System V and Linux AArch64 (see tests/c_api.rs).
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

fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2OK, "{what}");
}

unsafe fn instantiate(name: &CStr, functions: &fmi2CallbackFunctions, logging_on: bool) -> fmi2Component {
    let g = std::ffi::CString::new(guid::<RobotFmu>()).unwrap();
    let c = crate::fmi2Instantiate(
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
    ok(crate::fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "setup");
    ok(crate::fmi2EnterInitializationMode(c), "enter");
    ok(crate::fmi2ExitInitializationMode(c), "exit");
}

/// `n` steps of 0.01 s from `t` with inputs set before each; the last outputs.
unsafe fn run(c: fmi2Component, t: &mut f64, n: usize, reals: &[u32]) -> Vec<f64> {
    let inputs: Vec<u32> = (101..=106).collect();
    let mut out = vec![0.0; reals.len()];
    for k in 0..n {
        let u: Vec<f64> = (0..6).map(|i| ((k + i) as f64 * 0.1).sin()).collect();
        ok(crate::fmi2SetReal(c, inputs.as_ptr(), inputs.len(), u.as_ptr()), "set inputs");
        ok(crate::fmi2DoStep(c, *t, 0.01, fmi2True), "step");
        *t += 0.01;
        ok(crate::fmi2GetReal(c, reals.as_ptr(), reals.len(), out.as_mut_ptr()), "get reals");
    }
    out
}

unsafe fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Vec<c_char> {
    let mut n = 0;
    ok(crate::fmi2SerializedFMUstateSize(c, s, &mut n), "size");
    let mut buf = vec![0 as c_char; n];
    ok(crate::fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), n), "serialize");
    buf
}

unsafe fn cycle(functions: &fmi2CallbackFunctions, reals: &[u32], k: usize) {
    let a = instantiate(c"lifecycle a", functions, k % 2 == 0);
    ok(crate::fmi2SetDebugLogging(a, fmi2True, 1, [c"logStatusError".as_ptr()].as_ptr()), "debug logging");
    let start = [0.1, -0.2];
    ok(crate::fmi2SetReal(a, [202, 203].as_ptr(), 2, start.as_ptr()), "start angles");
    ok(crate::fmi2SetBoolean(a, &2001, 1, &fmi2True), "hard stops");
    initialize(a);
    let mut t = 0.0;
    run(a, &mut t, 20, reals);

    // FMU state: get, serialize, deserialize, set; into a second instance too.
    let mut s = null_mut();
    ok(crate::fmi2GetFMUstate(a, &mut s), "get state");
    let bytes = serialize(a, s);
    let t_saved = t;
    let after = run(a, &mut t, 10, reals);
    ok(crate::fmi2GetFMUstate(a, &mut s), "get state into the existing one");
    ok(crate::fmi2SetFMUstate(a, s), "set state");
    let b = instantiate(c"lifecycle b", functions, false);
    let mut sb = null_mut();
    ok(crate::fmi2DeSerializeFMUstate(b, bytes.as_ptr(), bytes.len(), &mut sb), "deserialize");
    ok(crate::fmi2DeSerializeFMUstate(b, bytes.as_ptr(), bytes.len(), &mut sb), "deserialize into the existing one");
    ok(crate::fmi2SetFMUstate(b, sb), "set deserialized state");
    let mut tb = t_saved;
    assert_eq!(run(b, &mut tb, 10, reals), after, "the restored instance continues identically");

    // Refusals: a truncated state, an unknown variable, a huge step (discarded).
    let mut bad = null_mut();
    assert_eq!(crate::fmi2DeSerializeFMUstate(b, bytes.as_ptr(), bytes.len() / 2, &mut bad), fmi2Error);
    assert!(bad.is_null());
    ok(crate::fmi2SetFMUstate(b, sb), "restore after the error");
    assert_eq!(crate::fmi2GetReal(b, &99_999, 1, &mut 0.0), fmi2Error);
    ok(crate::fmi2SetFMUstate(b, sb), "restore after the error");
    assert_eq!(crate::fmi2DoStep(b, t_saved, 1e300, fmi2True), fmi2Discard);
    ok(crate::fmi2FreeFMUstate(b, &mut sb), "free state b");
    ok(crate::fmi2Terminate(b), "terminate b");
    crate::fmi2FreeInstance(b);

    // Reset and a second run in the same instance.
    ok(crate::fmi2Reset(a), "reset");
    initialize(a);
    let mut t = 0.0;
    run(a, &mut t, 20, reals);
    ok(crate::fmi2FreeFMUstate(a, &mut s), "free state a");
    ok(crate::fmi2Terminate(a), "terminate a");
    crate::fmi2FreeInstance(a);
}

fn main() {
    let cycles: usize = std::env::args().nth(1).map_or(20, |a| a.parse().expect("cycles"));
    let reals: Vec<u32> =
        RobotFmu::variables().iter().filter(|v| v.var_type == fanuc_am100ib::variables::VarType::Real).map(|v| v.value_reference).collect();
    let functions = callbacks();
    unsafe {
        assert_eq!(CStr::from_ptr(crate::fmi2GetVersion()), c"2.0");
        assert!(crate::fmi2Instantiate(null(), fmi2CoSimulation, null(), null(), &functions, 0, 0).is_null());
        for k in 0..cycles {
            cycle(&functions, &reals, k);
        }
    }
    println!("lifecycle: {cycles} cycles, {} log messages", MESSAGES.load(Ordering::Relaxed));
}
