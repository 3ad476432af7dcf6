//! The FMI host of the in-process tests, the one harness of every test binary: a logger
//! collecting messages, and [`Fmu`], one instance of any [`FmuModel`] behind the generic
//! C API `fmi2_export::api::*::<M>` (what a shared library's `fmi2*` symbols
//! forward to), with its own message log.
//!
//! Dead code: `tests/fmi` uses every item, and there the compiler reports one that no
//! test uses any more; the other binaries use a part and include the file with a narrow
//! `#[allow(dead_code)]` on their `mod` line.
//!
//! Test logger: as in `tests/fmi/c_api.rs`, a non-variadic `extern "C"` function
//! taking the one `char*` argument of the format `"%s"` as a sixth parameter,
//! transmuted to the variadic pointer type (same passing on the System V
//! x86-64 and Linux AArch64 ABIs; the test files are `cfg`-ed off on Apple arm64).

use std::ffi::{c_char, CStr, CString};
use std::marker::PhantomData;
use std::ptr::null_mut;
use std::sync::Mutex;

use fmi2_export::api;
use fmi2_export::state_machine::State;
use fmi2_export::types::*;
use fmi2_export::variables::{VarType, Variable};
use fmi2_export::{guid, FmuModel, ModelExchange};

#[derive(Debug, Clone)]
pub struct Msg {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

#[derive(Default)]
pub struct Log(pub Mutex<Vec<Msg>>);

impl Log {
    pub fn messages(&self) -> Vec<Msg> {
        self.0.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.0.lock().unwrap().clear();
    }
    pub fn last(&self) -> Option<Msg> {
        self.0.lock().unwrap().last().cloned()
    }
}

unsafe extern "C" fn test_logger(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let s = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
    assert_eq!(s(format), "%s");
    let log = &*(env as *const Log);
    let mut msgs = log.0.lock().unwrap();
    // Bounded: a long fuzz sequence must not grow the log without end.
    if msgs.len() > 256 {
        msgs.remove(0);
    }
    msgs.push(Msg { instance: s(instance), status, category: s(category), text: s(arg) });
}

pub fn logger() -> fmi2CallbackLogger {
    type Fixed =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);
    // SAFETY: see the module docs (one `char*` argument after the format).
    Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
        >(test_logger)
    })
}

/// Callbacks that log into `log` (which must outlive every instance using them).
pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: logger(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut _,
    }
}

/// One instance of `M` and its log; freed on drop unless already freed.
pub struct Fmu<M: FmuModel> {
    pub c: fmi2Component,
    pub log: Box<Log>,
    _m: PhantomData<M>,
}

// The instance is used by one thread at a time (the FMI rule); the log is a Mutex.
unsafe impl<M: FmuModel> Send for Fmu<M> {}

impl<M: FmuModel> Drop for Fmu<M> {
    fn drop(&mut self) {
        unsafe { api::free_instance::<M>(self.c) }
    }
}

impl<M: ModelExchange> Fmu<M> {
    /// An instance for model exchange (`fmuType = fmi2ModelExchange`).
    pub fn new_model_exchange(name: &str) -> Self {
        Self::instantiate(name, fmi2ModelExchange, api::instantiate_model_exchange::<M>)
    }
}

/// The signature of `fmi2Instantiate` (`api::instantiate` and `api::instantiate_model_exchange`).
pub type Instantiate = unsafe fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;

/// `instantiate` (`fmi2Instantiate` of `M`) with `M`'s GUID, the resource location
/// `resources` (`None`: NULL) and `logging_on`: the component (NULL if refused) and the log its
/// callbacks write to. The strings and callbacks passed are dropped on return: the instance
/// must have copied them.
pub fn instantiate_raw<M: FmuModel>(
    instantiate: Instantiate,
    name: &str,
    fmu_type: fmi2Type,
    resources: Option<&str>,
    logging_on: bool,
) -> (fmi2Component, Box<Log>) {
    let log = Box::<Log>::default();
    let name = CString::new(name).unwrap();
    let g = CString::new(guid::<M>()).unwrap();
    let resources = resources.map(|r| CString::new(r).unwrap());
    let location = resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr());
    let f = callbacks(&log);
    let c =
        unsafe { instantiate(name.as_ptr(), fmu_type, g.as_ptr(), location, &f, fmi2False, logging_on as fmi2Boolean) };
    (c, log)
}

/// `M`'s variable table sorted by value reference.
pub fn variables<M: FmuModel>() -> Vec<Variable> {
    let mut v = M::variables();
    v.sort_by_key(|v| v.value_reference);
    v
}

/// Value references of every Real variable of `M`.
pub fn real_vrs<M: FmuModel>() -> Vec<u32> {
    variables::<M>().iter().filter(|v| v.var_type == VarType::Real).map(|v| v.value_reference).collect()
}

/// The value reference of `M`'s variable `name`.
pub fn vr_of<M: FmuModel>(name: &str) -> u32 {
    variables::<M>().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

impl<M: FmuModel> Fmu<M> {
    /// A co-simulation instance (`fmuType = fmi2CoSimulation`, loggingOn false).
    pub fn new(name: &str) -> Self {
        Self::instantiate(name, fmi2CoSimulation, api::instantiate::<M>)
    }

    fn instantiate(name: &str, fmu_type: fmi2Type, instantiate: Instantiate) -> Self {
        let (c, log) = instantiate_raw::<M>(instantiate, name, fmu_type, Some("file:///tmp/resources"), false);
        Self::adopt(c, log)
    }

    /// Adopts an instance made by a raw `fmi2Instantiate` call, with the log its callbacks
    /// write to.
    pub fn adopt(c: fmi2Component, log: Box<Log>) -> Self {
        assert!(!c.is_null(), "{:?}", log.last());
        Fmu { c, log, _m: PhantomData }
    }

    /// A new co-simulation instance in StepComplete at t = 0 with the default start values.
    pub fn initialized(name: &str) -> Self {
        let f = Self::new(name);
        f.init();
        f
    }

    pub fn model(&self) -> &M {
        unsafe { api::model_of::<M>(self.c).unwrap() }
    }
    pub fn state(&self) -> State {
        unsafe { api::state_of::<M>(self.c).unwrap() }
    }
    pub fn time(&self) -> f64 {
        self.model().time()
    }

    pub fn messages(&self) -> Vec<Msg> {
        self.log.messages()
    }
    pub fn clear(&self) {
        self.log.clear();
    }
    pub fn last(&self) -> String {
        self.log.last().map(|m| m.text).unwrap_or_default()
    }
    /// The messages logged with status `fmi2Warning` under `logStatusWarning`.
    pub fn warnings(&self) -> Vec<String> {
        let warning = |m: &Msg| m.status == fmi2Status::fmi2Warning && m.category == "logStatusWarning";
        self.messages().into_iter().filter(warning).map(|m| m.text).collect()
    }
    /// The call was refused with `fmi2Error`, logged under logStatusError with a message
    /// containing every needle.
    pub fn refused(&self, status: fmi2Status, needles: &[&str]) {
        assert_eq!(status, fmi2Status::fmi2Error);
        let last = self.log.last().expect("an error must be logged");
        assert_eq!(last.status, fmi2Status::fmi2Error);
        assert_eq!(last.category, "logStatusError");
        for n in needles {
            assert!(last.text.contains(n), "message {:?} lacks {n:?}", last.text);
        }
    }

    /// `fmi2SetupExperiment` without tolerance, from t = 0 without a stop time.
    pub fn setup(&self) -> fmi2Status {
        self.setup_at(0.0, None)
    }
    /// `fmi2SetupExperiment` without tolerance, from `start`, to `stop` if given.
    pub fn setup_at(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe { api::setup_experiment::<M>(self.c, 0, 0.0, start, stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0)) }
    }
    pub fn enter(&self) -> fmi2Status {
        unsafe { api::enter_initialization_mode::<M>(self.c) }
    }
    pub fn exit(&self) -> fmi2Status {
        unsafe { api::exit_initialization_mode::<M>(self.c) }
    }
    /// Instantiated -> StepComplete (EventMode in model exchange) at t = 0.
    pub fn init(&self) {
        assert_eq!(self.setup(), fmi2Status::fmi2OK, "{}", self.last());
        assert_eq!(self.enter(), fmi2Status::fmi2OK, "{}", self.last());
        assert_eq!(self.exit(), fmi2Status::fmi2OK, "{}", self.last());
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { api::reset::<M>(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { api::terminate::<M>(self.c) }
    }
    /// `fmi2DoStep(t, h)`.
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { api::do_step::<M>(self.c, t, h, fmi2True) }
    }
    /// `fmi2DoStep` of length `h` from the model's time.
    pub fn advance(&self, h: f64) -> fmi2Status {
        self.step(self.time(), h)
    }
    /// `n` steps of `h` from the current time with the inputs as they are; every Real
    /// variable after each step, as bits (NaN-safe comparisons).
    pub fn run(&self, n: usize, h: f64) -> Vec<Vec<u64>> {
        (0..n)
            .map(|_| {
                assert_eq!(self.advance(h), fmi2Status::fmi2OK, "{}", self.last());
                self.all_real_bits()
            })
            .collect()
    }
    /// `fmi2SetDebugLogging(on, categories)`.
    pub fn debug_logging(&self, on: bool, categories: &[&str]) -> fmi2Status {
        let owned: Vec<CString> = categories.iter().map(|c| CString::new(*c).unwrap()).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe { api::set_debug_logging::<M>(self.c, on as fmi2Boolean, ptrs.len(), ptrs.as_ptr()) }
    }
    pub fn real_status(&self, kind: fmi2StatusKind) -> (fmi2Status, f64) {
        let mut v = f64::NAN;
        let s = unsafe { api::get_real_status::<M>(self.c, kind, &mut v) };
        (s, v)
    }

    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        unsafe { api::set_real::<M>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_real_into(&self, vr: &[u32], out: &mut [f64]) -> fmi2Status {
        assert_eq!(vr.len(), out.len());
        unsafe { api::get_real::<M>(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) }
    }
    pub fn get_real(&self, vr: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vr.len()];
        let s = self.get_real_into(vr, &mut v);
        (s, v)
    }
    /// `fmi2SetString` of `texts` (each passed as a NUL-terminated copy).
    pub fn set_string(&self, vr: &[u32], texts: &[&str]) -> fmi2Status {
        assert_eq!(vr.len(), texts.len());
        let owned: Vec<CString> = texts.iter().map(|t| CString::new(*t).expect("no NUL")).collect();
        let pointers: Vec<fmi2String> = owned.iter().map(|t| t.as_ptr()).collect();
        unsafe { api::set_string::<M>(self.c, vr.as_ptr(), vr.len(), pointers.as_ptr()) }
    }
    /// The value of one String variable, which must be readable.
    pub fn string(&self, vr: u32) -> String {
        let mut value: fmi2String = std::ptr::null();
        assert_eq!(unsafe { api::get_string::<M>(self.c, &vr, 1, &mut value) }, fmi2Status::fmi2OK, "{}", self.last());
        unsafe { CStr::from_ptr(value) }.to_str().expect("UTF-8").to_owned()
    }
    /// The value of one Real variable, which must be readable.
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, fmi2Status::fmi2OK, "{}", self.last());
        v[0]
    }
    /// Every Real variable, as bits (NaN-safe comparisons).
    pub fn all_real_bits(&self) -> Vec<u64> {
        let (s, v) = self.get_real(&real_vrs::<M>());
        assert_eq!(s, fmi2Status::fmi2OK, "{}", self.last());
        v.iter().map(|x| x.to_bits()).collect()
    }
    pub fn set_integer(&self, vr: &[u32], v: &[fmi2Integer]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        unsafe { api::set_integer::<M>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_integer(&self, vr: &[u32]) -> (fmi2Status, Vec<fmi2Integer>) {
        let mut v = vec![-1; vr.len()];
        let s = unsafe { api::get_integer::<M>(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_boolean(&self, vr: &[u32], v: &[fmi2Boolean]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        unsafe { api::set_boolean::<M>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    /// Boolean values; an entry left unwritten reads 7 (neither fmi2False nor fmi2True).
    pub fn get_boolean(&self, vr: &[u32]) -> (fmi2Status, Vec<fmi2Boolean>) {
        let mut v = vec![7; vr.len()];
        let s = unsafe { api::get_boolean::<M>(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }

    /// `fmi2GetFMUstate` into `s` (NULL: a new snapshot; else overwritten).
    pub fn get_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { api::get_fmu_state::<M>(self.c, s) }
    }
    /// A new snapshot of the current state.
    pub fn snapshot(&self) -> fmi2FMUstate {
        let mut s = null_mut();
        assert_eq!(self.get_state(&mut s), fmi2Status::fmi2OK, "{}", self.last());
        s
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { api::set_fmu_state::<M>(self.c, s) }
    }
    pub fn free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { api::free_fmu_state::<M>(self.c, s) }
    }
    /// The serialized form of the snapshot `s`.
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(unsafe { api::serialized_fmu_state_size::<M>(self.c, s, &mut n) }, fmi2Status::fmi2OK);
        let mut buf = vec![0u8; n];
        let st = unsafe { api::serialize_fmu_state::<M>(self.c, s, buf.as_mut_ptr() as *mut c_char, n) };
        assert_eq!(st, fmi2Status::fmi2OK, "{}", self.last());
        buf
    }
    pub fn deserialize(&self, bytes: &[u8], s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { api::de_serialize_fmu_state::<M>(self.c, bytes.as_ptr() as *const c_char, bytes.len(), s) }
    }
    /// The serialized current state.
    pub fn serialized_state(&self) -> Vec<u8> {
        let mut s = self.snapshot();
        let bytes = self.serialize(s);
        assert_eq!(self.free_state(&mut s), fmi2Status::fmi2OK);
        bytes
    }
    /// Deserialize `bytes` and set the instance to that state.
    pub fn restore_serialized(&self, bytes: &[u8]) {
        let mut s = null_mut();
        assert_eq!(self.deserialize(bytes, &mut s), fmi2Status::fmi2OK, "{}", self.last());
        assert_eq!(self.set_state(s), fmi2Status::fmi2OK, "{}", self.last());
        assert_eq!(self.free_state(&mut s), fmi2Status::fmi2OK);
    }
}
