//! The API fuzz harness: one sequence of FMI calls on a real model (the robot
//! [`RobotFmu`] or the controller [`ControllerFmu`]), decoded from a byte
//! string, with random and corrupted arguments. Generic over the model; what
//! is the model's own is in its [`Fuzzed`] adapter (the inputs of the normal
//! run after a reset).
//!
//! [`run_sequence_model_exchange`] runs the same sequences on a model that implements
//! model exchange too: instances of either `fmuType`, and the 10 model-exchange functions
//! among the calls (states, derivatives, event indicators and nominals of any length,
//! NULL arrays, non-finite states and times); after it, a model-exchange instance resets
//! and must then run a normal model-exchange run (explicit Euler steps over the
//! derivatives) to the bits of a fresh one.
//!
//! Used by `tests/fmi/fuzz_api.rs` (seeded random byte strings: a short run in the
//! test command, a long one by `build/fuzz`). Taking its input as bytes, it is
//! ready to be driven by a coverage-guided cargo-fuzz target, which does not exist yet.
//!
//! Arguments stay within what is memory-safe to pass (the standard makes
//! anything else undefined behaviour): arrays are at least `nvr` long, so a
//! "wrong length" is an `nvr` smaller than the array or 0, duplicated or
//! unknown value references; NULL pointers; NaN, infinities, 1e300, tiny,
//! negative, zero and huge step sizes and times; instance names, GUIDs and
//! resource URIs that are NULL, not UTF-8, malformed or contain spaces;
//! FMU-state pointers to foreign memory; serialized states truncated,
//! extended, bit-flipped, of another version, or random.
//!
//! What must hold: no call panics across the boundary or crashes; no instance
//! ever becomes `Fatal` (that would be a panic inside); every `fmi2Error` and
//! `fmi2Discard` is logged; after the sequence `fmi2Reset` works on every
//! instance and a normal run then gives the same bits as a fresh instance;
//! `fmi2FreeInstance` and `fmi2FreeFMUstate` release everything.

use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};
use std::sync::OnceLock;

use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2Status::*;
use fmi2_export::api;
use fmi2_export::model_exchange as me;
use fmi2_export::state_machine::State;
use fmi2_export::types::*;
use fmi2_export::variables::VarType;
use fmi2_export::{guid, FmuModel, ModelExchange};

use crate::fmi_host::{callbacks, vr_of, Fmu, Instantiate, Log};

/// What the harness needs to know about a model.
pub trait Fuzzed: FmuModel + 'static {
    /// Real inputs (by name) and values of the normal run (after every sequence, each
    /// instance is reset and must then run like a fresh one).
    const RUN_INPUTS: &'static [(&'static str, f64)];
}

impl Fuzzed for RobotFmu {
    const RUN_INPUTS: &'static [(&'static str, f64)] = &[
        ("drive[1].torque", 1.0),
        ("drive[2].torque", -2.0),
        ("drive[3].torque", 3.0),
        ("drive[4].torque", -1.0),
        ("drive[5].torque", 0.5),
        ("drive[6].torque", -0.2),
    ];
}

impl Fuzzed for ControllerFmu {
    // The measurements.
    const RUN_INPUTS: &'static [(&'static str, f64)] = &[
        ("joint[1].angle", 0.1),
        ("joint[2].angle", -0.2),
        ("joint[3].angle", 0.3),
        ("joint[4].angle", -0.1),
        ("joint[5].angle", 0.05),
        ("joint[6].angle", -0.02),
        ("joint[1].speed", 0.5),
        ("joint[3].speed", -0.4),
    ];
}

/// [`Fuzzed::RUN_INPUTS`] as value references and values, looked up once per model.
fn run_inputs<M: Fuzzed>() -> &'static RunInputs {
    per_model::<M, RunInputs>(|| {
        let (names, values): (Vec<&str>, Vec<f64>) = M::RUN_INPUTS.iter().copied().unzip();
        RunInputs(names.into_iter().map(vr_of::<M>).collect(), values)
    })
}

/// A value computed once per model type `M` (a `static` in a generic function
/// would be one for all models).
fn per_model<M: 'static, T: Send + Sync + 'static>(init: impl FnOnce() -> T) -> &'static T {
    use std::any::{Any, TypeId};
    use std::collections::HashMap;
    use std::sync::Mutex;
    type Cache = Mutex<HashMap<(TypeId, TypeId), &'static (dyn Any + Send + Sync)>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let key = (TypeId::of::<M>(), TypeId::of::<T>());
    let cache = CACHE.get_or_init(Default::default);
    if let Some(v) = cache.lock().unwrap().get(&key) {
        return v.downcast_ref().unwrap();
    }
    let v: &'static (dyn Any + Send + Sync) = Box::leak(Box::new(init()));
    cache.lock().unwrap().entry(key).or_insert(v).downcast_ref().unwrap()
}

/// The input, read byte by byte (zeros once exhausted).
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data, pos: 0 }
    }
    fn done(&self) -> bool {
        self.pos >= self.data.len()
    }
    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    fn u64(&mut self) -> u64 {
        (self.u32() as u64) << 32 | self.u32() as u64
    }
    /// One in `n`.
    fn one_in(&mut self, n: u8) -> bool {
        self.u8().is_multiple_of(n)
    }
    fn below(&mut self, n: usize) -> usize {
        if n <= 256 {
            self.u8() as usize % n
        } else {
            self.u32() as usize % n
        }
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

const NASTY: [f64; 22] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    0.01,
    1e-3,
    1e-6,
    3.0,
    -3.0,
    1e12,
    -1e12,
    1e300,
    -1e300,
    1e-300,
    5e-324,
    f64::MAX,
    f64::MIN,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.1,
];
/// Communication step sizes: usual, zero, negative, non-finite, tiny, huge.
const STEPS: [f64; 16] = [
    0.01,
    0.01,
    0.001,
    0.1,
    0.0,
    -0.0,
    -0.01,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    1e-300,
    5e-324,
    1e9,
    1e-12,
    f64::MAX,
];

fn real(b: &mut Bytes) -> f64 {
    if b.one_in(4) {
        f64::from_bits(b.u64())
    } else {
        b.pick(&NASTY)
    }
}

/// Owned C strings (kept alive for the call) from a menu of good and bad ones.
fn c_string(b: &mut Bytes, menu: &[&[u8]]) -> Option<CString> {
    let i = b.below(menu.len() + 1);
    menu.get(i).map(|s| CString::new(*s).unwrap())
}

const NAMES: &[&[u8]] = &[b"fuzz", b"", b"\xff\xfe robot \xc3", b"with space %s %n %d", b"r\xe4\xf6"];
/// Texts for String sets: the names, and Fanuc TP programs for the controller's
/// `trajectory.program`: one that plans (two J moves), one its reader refuses (a register,
/// program line 2), one it reads but cannot plan (P[2] 3 m out, refused when initialization
/// ends).
const TEXTS: &[&[u8]] = &[
    b"fuzz",
    b"",
    b"\xff\xfe robot \xc3",
    b"with space %s %n %d",
    b"r\xe4\xf6",
    b"/PROG F\n/MN\n 1:J P[1] 100% FINE ;\n 2:J P[2] 50% CNT50 ;\n 3:J P[1] 10% FINE ;\n/POS\n\
P[1]{ GP1: UF : 0, UT : 1, J1= 0 deg, J2= 0 deg, J3= 0 deg, J4= 0 deg, J5= -60 deg, J6= 0 deg };\n\
P[2]{ GP1: UF : 0, UT : 1, J1= 10 deg, J2= 5 deg, J3= 0 deg, J4= 0 deg, J5= -50 deg, J6= 20 deg };\n/END\n",
    b"/PROG F\n/MN\n 1:J P[1] 100% FINE ;\n 2:R[1]=1 ;\n/POS\n\
P[1]{ GP1: UF : 0, UT : 1, J1= 0 deg, J2= 0 deg, J3= 0 deg, J4= 0 deg, J5= -60 deg, J6= 0 deg };\n/END\n",
    b"/PROG F\n/MN\n 1:J P[1] 100% FINE ;\n 2:J P[2] 100% FINE ;\n/POS\n\
P[1]{ GP1: UF : 0, UT : 1, J1= 0 deg, J2= 0 deg, J3= 0 deg, J4= 0 deg, J5= -60 deg, J6= 0 deg };\n\
P[2]{ GP1: UF : 0, UT : 1, CONFIG : 'N U T, 0, 0, 0', X = 3700 mm, Y = 0 mm, Z = 0 mm, W = 180 deg, P = -45 deg, R = 0 deg };\n/END\n",
];
const URIS: &[&[u8]] = &[
    b"file:///tmp/fuzz/resources",
    b"file:///tmp/with space/resources",
    b"file:///tmp/with%20space/resources/",
    b"file:/tmp/x",
    b"file://localhost/tmp/x",
    b"file://server/share",
    b"http://example.com/r",
    b"file:///a%zz",
    b"file:///a%",
    b"file:",
    b"file://",
    b"",
    b"relative/path",
    b"file:///\xff\xfe/\xc3",
    b"\xff\xfe",
];
const CATEGORIES: &[&[u8]] =
    &[b"logAll", b"logCalls", b"logStatusError", b"logStatusWarning", b"logBogus", b"", b"\xff\xfe"];

/// Every value reference of the model, as the fuzzer's "known" ones.
fn known_vrs<M: Fuzzed>() -> &'static [u32] {
    &per_model::<M, Known>(|| Known(M::variables().iter().map(|v| v.value_reference).collect())).0
}

/// The model's String variables (the controller's `trajectory.program`), which String
/// calls pick half of the time: among all value references they would seldom be hit.
fn string_vrs<M: Fuzzed>() -> &'static [u32] {
    &per_model::<M, Strings>(|| {
        Strings(M::variables().iter().filter(|v| v.var_type == VarType::String).map(|v| v.value_reference).collect())
    })
    .0
}

/// The cached per-model values, each its own type (the key of [`per_model`]).
struct Known(Vec<u32>);
struct Strings(Vec<u32>);
struct Reals(Vec<u32>);
struct Reference(Vec<u64>);
struct RunInputs(Vec<u32>, Vec<f64>);

/// `n` value references: known, unknown or duplicated.
fn vrs<M: Fuzzed>(b: &mut Bytes, n: usize) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::with_capacity(n);
    for _ in 0..n {
        let vr = match b.u8() % 8 {
            0 => b.u32(),
            1 if !out.is_empty() => out[b.below(out.len())],
            // Beside and past the tables' blocks: 99 and 107 border the drive torques
            // (101-106), 2002 is the robot's second Boolean and unknown to the controller.
            2 => b.pick(&[u32::MAX, 99, 107, 2002, 1000 + 9999]),
            _ => b.pick(known_vrs::<M>()),
        };
        out.push(vr);
    }
    out
}

/// One live instance and the log its logger writes to.
struct Slot {
    c: fmi2Component,
    log: Box<Log>,
    /// Instantiated as `fmi2ModelExchange`.
    model_exchange: bool,
}

/// What a run of a model-exchange model adds: its `fmi2Instantiate`, one random
/// model-exchange call, and its normal model-exchange run.
struct ModelExchangeOps {
    instantiate: Instantiate,
    call: unsafe fn(&mut Bytes, fmi2Component) -> (String, fmi2Status),
    normal_run: fn(fmi2Component) -> Vec<u64>,
}

/// Counters of a run.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    pub sequences: u64,
    pub calls: u64,
    pub ok: u64,
    pub warning: u64,
    pub discard: u64,
    pub error: u64,
    pub instantiated: u64,
    pub instantiate_refused: u64,
    pub resets_checked: u64,
    /// `fmi2SetString` calls that set a value (fmi2OK, nvr > 0): the controller's program.
    pub strings_set: u64,
}

impl Stats {
    pub fn add(&mut self, o: &Stats) {
        self.sequences += o.sequences;
        self.calls += o.calls;
        self.ok += o.ok;
        self.warning += o.warning;
        self.discard += o.discard;
        self.error += o.error;
        self.instantiated += o.instantiated;
        self.instantiate_refused += o.instantiate_refused;
        self.resets_checked += o.resets_checked;
        self.strings_set += o.strings_set;
    }
}

const INSTANCES: usize = 3;
const STATES_POOL: usize = 4;
const MAX_CALLS: usize = 200;

struct Run<M> {
    slots: [Option<Slot>; INSTANCES],
    states: [fmi2FMUstate; STATES_POOL],
    /// Foreign memory posing as an FMU state (readable, never freed by the FMU).
    garbage: Box<[u128; 4]>,
    serialized: Vec<u8>,
    stats: Stats,
    /// The calls so far, for the failure message.
    trace: Vec<String>,
    model: std::marker::PhantomData<M>,
    model_exchange: Option<ModelExchangeOps>,
}

/// Run one sequence decoded from `data`; panics (with the call trace) if an
/// invariant fails.
pub fn run_sequence<M: Fuzzed>(data: &[u8]) -> Stats {
    run_with::<M>(data, None)
}

/// [`run_sequence`] on a model that implements model exchange too.
pub fn run_sequence_model_exchange<M: Fuzzed + ModelExchange>(data: &[u8]) -> Stats {
    let ops = ModelExchangeOps {
        instantiate: api::instantiate_model_exchange::<M>,
        call: model_exchange_call::<M>,
        normal_run: |c| reference_or_run::<M>(c),
    };
    run_with::<M>(data, Some(ops))
}

fn run_with<M: Fuzzed>(data: &[u8], model_exchange: Option<ModelExchangeOps>) -> Stats {
    let mut b = Bytes::new(data);
    let mut run = Run::<M> {
        slots: Default::default(),
        states: [null_mut(); STATES_POOL],
        garbage: Box::new([0x5a5a_5a5a_5a5a_5a5a_5a5a_5a5a_5a5a_5a5a; 4]),
        serialized: Vec::new(),
        stats: Stats { sequences: 1, ..Stats::default() },
        trace: Vec::new(),
        model: std::marker::PhantomData,
        model_exchange,
    };
    while !b.done() && run.trace.len() < MAX_CALLS {
        run.one_call(&mut b);
    }
    run.finish();
    run.stats
}

impl<M: Fuzzed> Run<M> {
    fn fail(&self, what: &str) -> ! {
        panic!("fuzz invariant broken: {what}\ncalls:\n  {}", self.trace.join("\n  "));
    }

    /// Check the outcome of a call on slot `k` (or on NULL).
    fn check(&mut self, k: Option<usize>, name: &str, status: fmi2Status) {
        self.stats.calls += 1;
        match status {
            fmi2OK => self.stats.ok += 1,
            // Only fmi2SetDebugLogging warns (a category it does not know; nothing changed).
            fmi2Warning if name.starts_with("fmi2SetDebugLogging") => self.stats.warning += 1,
            fmi2Discard => self.stats.discard += 1,
            fmi2Error => self.stats.error += 1,
            other => self.fail(&format!("{name} returned {other:?}")),
        }
        let Some(slot) = k.and_then(|k| self.slots[k].as_ref()) else {
            if status != fmi2Error {
                self.fail(&format!("{name} with a NULL instance returned {status:?}"));
            }
            return;
        };
        let state = unsafe { api::state_of::<M>(slot.c) }.unwrap();
        if state == State::Fatal {
            self.fail(&format!("{name}: the instance became Fatal: {:?}", slot.log.last()));
        }
        if status != fmi2OK {
            let last = slot.log.last();
            if last.as_ref().map(|m| m.status) != Some(status) {
                self.fail(&format!("{name} returned {status:?} without logging why (last message {last:?})"));
            }
            if status == fmi2Error && state != State::Error {
                self.fail(&format!("{name} returned fmi2Error but the instance is in {state}"));
            }
        }
        slot.log.clear();
    }

    fn instance(&mut self, b: &mut Bytes) -> (Option<usize>, fmi2Component) {
        let k = b.below(INSTANCES);
        match &self.slots[k] {
            Some(s) => (Some(k), s.c),
            // A NULL instance now and then; otherwise the call is skipped.
            None => (None, null_mut()),
        }
    }

    fn state_ptr(&mut self, b: &mut Bytes) -> fmi2FMUstate {
        match b.u8() % 8 {
            0 => null_mut(),
            1 => self.garbage.as_mut_ptr() as fmi2FMUstate,
            _ => self.states[b.below(STATES_POOL)],
        }
    }

    fn one_call(&mut self, b: &mut Bytes) {
        // Two more kinds of call for a model-exchange model (the co-simulation runs decode as before).
        let op = b.u8() % if self.model_exchange.is_some() { 22 } else { 20 };
        if op == 0 {
            return self.instantiate(b);
        }
        let (k, c) = self.instance(b);
        if k.is_none() && !b.one_in(4) {
            return;
        }
        let t = if c.is_null() { 0.0 } else { unsafe { api::model_of::<M>(c).unwrap().time() } };
        let (name, status): (String, fmi2Status) = unsafe {
            match op {
                1 => {
                    if let Some(k) = k {
                        self.trace.push(format!("fmi2FreeInstance(#{k})"));
                        api::free_instance::<M>(c);
                        self.slots[k] = None;
                    }
                    return;
                }
                2 => {
                    let (start, stop, defined) = (real(b), real(b), b.u8() as i32 % 3);
                    (
                        format!("fmi2SetupExperiment(start={start}, stop={stop}, defined={defined})"),
                        api::setup_experiment::<M>(c, b.u8() as i32, real(b), start, defined, stop),
                    )
                }
                3 => ("fmi2EnterInitializationMode".into(), api::enter_initialization_mode::<M>(c)),
                4 => ("fmi2ExitInitializationMode".into(), api::exit_initialization_mode::<M>(c)),
                5 => ("fmi2Terminate".into(), api::terminate::<M>(c)),
                6 => ("fmi2Reset".into(), api::reset::<M>(c)),
                7..=9 => self.values(b, c),
                10 | 11 => {
                    let time = if b.one_in(4) { real(b) } else { t };
                    let h = b.pick(&STEPS);
                    (format!("fmi2DoStep(t={time}, h={h})"), api::do_step::<M>(c, time, h, b.u8() as i32))
                }
                12 => {
                    let i = b.below(STATES_POOL);
                    let st = if b.one_in(8) {
                        api::get_fmu_state::<M>(c, null_mut())
                    } else if b.one_in(8) {
                        let mut g = self.garbage.as_mut_ptr() as fmi2FMUstate;
                        api::get_fmu_state::<M>(c, &mut g)
                    } else {
                        api::get_fmu_state::<M>(c, &mut self.states[i])
                    };
                    (format!("fmi2GetFMUstate(slot {i})"), st)
                }
                13 => {
                    let s = self.state_ptr(b);
                    (format!("fmi2SetFMUstate({s:?})"), api::set_fmu_state::<M>(c, s))
                }
                14 => {
                    let i = b.below(STATES_POOL);
                    let st = match b.u8() % 8 {
                        0 => api::free_fmu_state::<M>(c, null_mut()),
                        1 => {
                            let mut g = self.garbage.as_mut_ptr() as fmi2FMUstate;
                            api::free_fmu_state::<M>(c, &mut g)
                        }
                        _ => api::free_fmu_state::<M>(c, &mut self.states[i]),
                    };
                    (format!("fmi2FreeFMUstate(slot {i})"), st)
                }
                15 => self.serialize(b, c),
                16 => self.deserialize(b, c),
                17 => self.status(b, c),
                18 => self.debug_logging(b, c),
                20 | 21 => (self.model_exchange.as_ref().expect("only drawn for model exchange").call)(b, c),
                _ => match b.u8() % 4 {
                    0 => ("fmi2CancelStep".into(), api::cancel_step::<M>(c)),
                    1 => (
                        "fmi2GetDirectionalDerivative".into(),
                        api::get_directional_derivative::<M>(c, null(), 3, null(), 2, null(), null_mut()),
                    ),
                    2 => (
                        "fmi2SetRealInputDerivatives".into(),
                        api::set_real_input_derivatives::<M>(c, null(), 5, null(), null()),
                    ),
                    _ => (
                        "fmi2GetRealOutputDerivatives".into(),
                        api::get_real_output_derivatives::<M>(c, null(), 5, null(), null_mut()),
                    ),
                },
            }
        };
        self.trace.push(format!("{name} on {} -> {status:?}", k.map_or("NULL".into(), |k| format!("#{k}"))));
        self.check(k, &name, status);
    }

    fn instantiate(&mut self, b: &mut Bytes) {
        let k = b.below(INSTANCES);
        if self.slots[k].is_some() {
            return;
        }
        let name = c_string(b, NAMES);
        let ours = guid::<M>();
        let mut corrupt = ours.clone().into_bytes();
        let at = b.below(corrupt.len());
        corrupt[at] = if corrupt[at] == b'0' { b'1' } else { b'0' };
        let guids: [&[u8]; 4] = [ours.as_bytes(), &corrupt, b"\xff\xfe{not a guid}", b""];
        let g = match b.u8() % 8 {
            0..=3 => Some(CString::new(guids[0]).unwrap()),
            4 => None,
            i => Some(CString::new(guids[i as usize - 4]).unwrap()),
        };
        let uri = c_string(b, URIS);
        let fmu_type = b.pick(&[fmi2CoSimulation, fmi2CoSimulation, fmi2CoSimulation, fmi2ModelExchange, 7, -1]);
        let instantiate = self.model_exchange.as_ref().map_or(api::instantiate::<M> as Instantiate, |o| o.instantiate);
        let log = Box::<Log>::default();
        let good = callbacks(&log);
        let no_logger = fmi2CallbackFunctions { logger: None, ..good };
        let functions: *const fmi2CallbackFunctions = match b.u8() % 8 {
            0 => null(),
            1 => &no_logger,
            _ => &good,
        };
        let logging_on = b.u8() as i32 % 3;
        let c = unsafe {
            instantiate(
                name.as_ref().map_or(null(), |s| s.as_ptr()),
                fmu_type,
                g.as_ref().map_or(null(), |s| s.as_ptr()),
                uri.as_ref().map_or(null(), |s| s.as_ptr()),
                functions,
                b.u8() as i32,
                logging_on,
            )
        };
        let valid = name.is_some()
            && g.as_ref().is_some_and(|g| g.as_bytes() == ours.as_bytes())
            && (fmu_type == fmi2CoSimulation || (fmu_type == fmi2ModelExchange && self.model_exchange.is_some()))
            && std::ptr::eq(functions, &good);
        self.trace
            .push(format!("fmi2Instantiate(#{k}, name={name:?}, guid={g:?}, uri={uri:?}, type={fmu_type}) -> {c:?}"));
        if c.is_null() == valid {
            self.fail(&format!("fmi2Instantiate: valid={valid} but got {c:?}"));
        }
        if c.is_null() {
            self.stats.instantiate_refused += 1;
            if std::ptr::eq(functions, &good) && log.last().map(|m| m.status) != Some(fmi2Error) {
                self.fail("a refused fmi2Instantiate must log why");
            }
        } else {
            self.stats.instantiated += 1;
            log.clear();
            self.slots[k] = Some(Slot { c, log, model_exchange: fmu_type == fmi2ModelExchange });
        }
    }

    unsafe fn values(&mut self, b: &mut Bytes, c: fmi2Component) -> (String, fmi2Status) {
        let len = b.below(9);
        let vr = vrs::<M>(b, len);
        let nvr = if b.one_in(3) { b.below(len + 1) } else { len };
        let vp = if b.one_in(10) { null() } else { vr.as_ptr() };
        let null_value = b.one_in(10);
        let set = b.u8().is_multiple_of(2);
        let kind = b.u8() % 4;
        let mut vr = vr;
        if kind == 3 && !string_vrs::<M>().is_empty() && b.one_in(2) {
            vr.iter_mut().for_each(|v| *v = b.pick(string_vrs::<M>()));
        }
        let vp = if vp.is_null() { null() } else { vr.as_ptr() };
        let name = format!(
            "fmi2{}{}(vr={:?}, nvr={nvr}, vr NULL={}, value NULL={null_value})",
            if set { "Set" } else { "Get" },
            ["Real", "Integer", "Boolean", "String"][kind as usize],
            vr,
            vp.is_null()
        );
        let status = match (set, kind) {
            (true, 0) => {
                let v: Vec<f64> = (0..len).map(|_| real(b)).collect();
                api::set_real::<M>(c, vp, nvr, if null_value { null() } else { v.as_ptr() })
            }
            (false, 0) => {
                let mut v = vec![0.0; len];
                api::get_real::<M>(c, vp, nvr, if null_value { null_mut() } else { v.as_mut_ptr() })
            }
            (true, 1) | (true, 2) => {
                let v: Vec<i32> = (0..len).map(|_| b.pick(&[0, 1, 2, -1, i32::MIN, i32::MAX])).collect();
                let p = if null_value { null() } else { v.as_ptr() };
                if kind == 1 {
                    api::set_integer::<M>(c, vp, nvr, p)
                } else {
                    api::set_boolean::<M>(c, vp, nvr, p)
                }
            }
            (false, 1) | (false, 2) => {
                let mut v = vec![0; len];
                let p = if null_value { null_mut() } else { v.as_mut_ptr() };
                if kind == 1 {
                    api::get_integer::<M>(c, vp, nvr, p)
                } else {
                    api::get_boolean::<M>(c, vp, nvr, p)
                }
            }
            (true, _) => {
                let owned: Vec<Option<CString>> = (0..len).map(|_| c_string(b, TEXTS)).collect();
                let v: Vec<fmi2String> = owned.iter().map(|s| s.as_ref().map_or(null(), |s| s.as_ptr())).collect();
                let status = api::set_string::<M>(c, vp, nvr, if null_value { null() } else { v.as_ptr() });
                self.stats.strings_set += (status == fmi2OK && nvr > 0) as u64;
                status
            }
            (false, _) => {
                let mut v: Vec<fmi2String> = vec![null(); len];
                api::get_string::<M>(c, vp, nvr, if null_value { null_mut() } else { v.as_mut_ptr() })
            }
        };
        (name, status)
    }

    unsafe fn serialize(&mut self, b: &mut Bytes, c: fmi2Component) -> (String, fmi2Status) {
        let s = self.state_ptr(b);
        let mut n = 0usize;
        let size_status = if b.one_in(8) {
            api::serialized_fmu_state_size::<M>(c, s, null_mut())
        } else {
            api::serialized_fmu_state_size::<M>(c, s, &mut n)
        };
        if size_status != fmi2OK || b.one_in(4) {
            return (format!("fmi2SerializedFMUstateSize({s:?})"), size_status);
        }
        self.check_size_then(b, c, s, n)
    }

    unsafe fn check_size_then(
        &mut self,
        b: &mut Bytes,
        c: fmi2Component,
        s: fmi2FMUstate,
        n: usize,
    ) -> (String, fmi2Status) {
        let size = match b.u8() % 8 {
            0 => n.saturating_sub(1),
            1 => n + 1,
            2 => 0,
            _ => n,
        };
        let mut buf = vec![0u8; size.max(n)];
        let p = if b.one_in(8) { null_mut() } else { buf.as_mut_ptr() as *mut c_char };
        let st = api::serialize_fmu_state::<M>(c, s, p, size);
        if st == fmi2OK {
            self.serialized = buf;
        }
        (format!("fmi2SerializeFMUstate({s:?}, size={size} of {n})"), st)
    }

    unsafe fn deserialize(&mut self, b: &mut Bytes, c: fmi2Component) -> (String, fmi2Status) {
        let mut bytes = self.serialized.clone();
        let how = b.u8() % 8;
        match how {
            0 => bytes.truncate(b.below(bytes.len() + 1)),
            1 if !bytes.is_empty() => {
                let at = b.below(bytes.len());
                bytes[at] ^= 1 << (b.u8() % 8);
            }
            2 if bytes.len() > 16 => bytes[16] = bytes[16].wrapping_add(1), // the FMU version
            3 => bytes.push(b.u8()),
            4 => bytes = (0..b.below(600)).map(|_| b.u8()).collect(),
            _ => {}
        }
        let size = if b.one_in(8) { b.below(bytes.len() + 1) } else { bytes.len() };
        let src = if b.one_in(10) { null() } else { bytes.as_ptr() as *const c_char };
        let i = b.below(STATES_POOL);
        let st = match b.u8() % 8 {
            0 => api::de_serialize_fmu_state::<M>(c, src, size, null_mut()),
            1 => {
                let mut g = self.garbage.as_mut_ptr() as fmi2FMUstate;
                api::de_serialize_fmu_state::<M>(c, src, size, &mut g)
            }
            _ => api::de_serialize_fmu_state::<M>(c, src, size, &mut self.states[i]),
        };
        (format!("fmi2DeSerializeFMUstate(corruption {how}, size={size} of {}, slot {i})", bytes.len()), st)
    }

    unsafe fn status(&mut self, b: &mut Bytes, c: fmi2Component) -> (String, fmi2Status) {
        let kind =
            b.pick(&[fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated, -1, 4, i32::MAX]);
        let null_value = b.one_in(8);
        let mut st = fmi2OK;
        let mut r = 0.0;
        let mut i = 0;
        let mut s: fmi2String = null();
        let which = b.u8() % 5;
        let status = match (which, null_value) {
            (0, false) => api::get_status::<M>(c, kind, &mut st),
            (0, true) => api::get_status::<M>(c, kind, null_mut()),
            (1, false) => api::get_real_status::<M>(c, kind, &mut r),
            (1, true) => api::get_real_status::<M>(c, kind, null_mut()),
            (2, false) => api::get_integer_status::<M>(c, kind, &mut i),
            (2, true) => api::get_integer_status::<M>(c, kind, null_mut()),
            (3, false) => api::get_boolean_status::<M>(c, kind, &mut i),
            (3, true) => api::get_boolean_status::<M>(c, kind, null_mut()),
            (_, false) => api::get_string_status::<M>(c, kind, &mut s),
            (_, true) => api::get_string_status::<M>(c, kind, null_mut()),
        };
        (
            format!(
                "fmi2Get{}Status(kind={kind}, value NULL={null_value})",
                ["", "Real", "Integer", "Boolean", "String"][which as usize]
            ),
            status,
        )
    }

    unsafe fn debug_logging(&mut self, b: &mut Bytes, c: fmi2Component) -> (String, fmi2Status) {
        let len = b.below(4);
        let owned: Vec<Option<CString>> =
            (0..len).map(|_| if b.one_in(6) { None } else { c_string(b, CATEGORIES) }).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ref().map_or(null(), |s| s.as_ptr())).collect();
        let n = if b.one_in(3) { b.below(len + 1) } else { len };
        let p = if b.one_in(8) { null() } else { ptrs.as_ptr() };
        let on = b.u8() as i32 % 3;
        (format!("fmi2SetDebugLogging(on={on}, n={n}, {owned:?})"), api::set_debug_logging::<M>(c, on, n, p))
    }

    /// Every instance resets and then runs like a fresh one; everything is freed.
    fn finish(&mut self) {
        for k in 0..INSTANCES {
            let Some(slot) = self.slots[k].take() else { continue };
            let status = unsafe { api::reset::<M>(slot.c) };
            if status != fmi2OK {
                self.fail(&format!("fmi2Reset of #{k} returned {status:?}: {:?}", slot.log.last()));
            }
            let (got, wanted) = match (&self.model_exchange, slot.model_exchange) {
                (Some(ops), true) => ((ops.normal_run)(slot.c), (ops.normal_run)(null_mut())),
                _ => (normal_run::<M>(slot.c), reference::<M>().clone()),
            };
            if got != wanted {
                self.fail(&format!("after fmi2Reset, #{k} does not run like a fresh instance"));
            }
            self.stats.resets_checked += 1;
            unsafe { api::free_instance::<M>(slot.c) };
        }
        // States outlive instances; any instance of the FMU frees them.
        if self.states.iter().any(|s| !s.is_null()) {
            let helper = Fmu::<M>::new("freer");
            for s in self.states.iter_mut() {
                if helper.free_state(s) != fmi2OK || !s.is_null() {
                    self.fail(&format!("fmi2FreeFMUstate of a pooled state failed: {}", helper.last()));
                }
            }
        }
    }
}

/// A normal run from Instantiated: setup, init, inputs, 10 steps; every Real as bits.
fn normal_run<M: Fuzzed>(c: fmi2Component) -> Vec<u64> {
    let vrs = &per_model::<M, Reals>(|| {
        Reals(
            M::variables()
                .iter()
                .filter(|v| v.var_type == fmi2_export::variables::VarType::Real)
                .map(|v| v.value_reference)
                .collect(),
        )
    })
    .0;
    let mut out = Vec::new();
    let mut values = vec![0.0; vrs.len()];
    unsafe {
        assert_eq!(api::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(api::enter_initialization_mode::<M>(c), fmi2OK);
        assert_eq!(api::exit_initialization_mode::<M>(c), fmi2OK);
        let RunInputs(vr, v) = run_inputs::<M>();
        assert_eq!(api::set_real::<M>(c, vr.as_ptr(), vr.len(), v.as_ptr()), fmi2OK);
        for k in 0..10 {
            assert_eq!(api::do_step::<M>(c, k as f64 * 0.01, 0.01, 1), fmi2OK);
            assert_eq!(api::get_real::<M>(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()), fmi2OK);
            out.extend(values.iter().map(|x| x.to_bits()));
        }
    }
    out
}

/// [`normal_run`] of a fresh instance.
fn reference<M: Fuzzed>() -> &'static Vec<u64> {
    &per_model::<M, Reference>(|| Reference(normal_run::<M>(Fmu::<M>::new("reference").c))).0
}

/// One random model-exchange call with random and corrupted arguments.
unsafe fn model_exchange_call<M: Fuzzed + ModelExchange>(b: &mut Bytes, c: fmi2Component) -> (String, fmi2Status) {
    let nx = per_model::<M, StateCount>(|| StateCount(me::continuous_states(&M::variables()).len())).0;
    let n = match b.u8() % 4 {
        0 => b.below(40),
        1 => 0,
        _ => nx,
    };
    let mut x: Vec<f64> =
        (0..n.max(nx)).map(|_| if b.one_in(6) { real(b) } else { 0.1 * b.u8() as f64 / 255.0 }).collect();
    let p = if b.one_in(10) { null_mut() } else { x.as_mut_ptr() };
    match b.u8() % 10 {
        0 => ("fmi2EnterEventMode".into(), me::enter_event_mode::<M>(c)),
        1 => {
            let mut info = fmi2EventInfo::default();
            let info: *mut fmi2EventInfo = if b.one_in(8) { null_mut() } else { &mut info };
            (format!("fmi2NewDiscreteStates(NULL={})", info.is_null()), me::new_discrete_states::<M>(c, info))
        }
        2 => ("fmi2EnterContinuousTimeMode".into(), me::enter_continuous_time_mode::<M>(c)),
        3 => {
            let (mut event, mut terminate) = (0, 0);
            let e: *mut fmi2Boolean = if b.one_in(8) { null_mut() } else { &mut event };
            (
                format!("fmi2CompletedIntegratorStep(NULL={})", e.is_null()),
                me::completed_integrator_step::<M>(c, fmi2True, e, &mut terminate),
            )
        }
        4 => {
            let t = real(b);
            (format!("fmi2SetTime({t})"), me::set_time::<M>(c, t))
        }
        5 => (format!("fmi2SetContinuousStates(n={n}, {:?})", &x[..n.min(6)]), me::set_continuous_states::<M>(c, p, n)),
        6 => (format!("fmi2GetDerivatives(n={n})"), me::get_derivatives::<M>(c, p, n)),
        7 => (format!("fmi2GetEventIndicators(n={n})"), me::get_event_indicators::<M>(c, p, n)),
        8 => (format!("fmi2GetContinuousStates(n={n})"), me::get_continuous_states::<M>(c, p, n)),
        _ => (format!("fmi2GetNominalsOfContinuousStates(n={n})"), me::get_nominals_of_continuous_states::<M>(c, p, n)),
    }
}

struct StateCount(usize);
struct ModelExchangeReference(Vec<u64>);

/// [`normal_run_model_exchange`] of `c`, or for NULL that of a fresh instance (computed once).
fn reference_or_run<M: Fuzzed + ModelExchange>(c: fmi2Component) -> Vec<u64> {
    if c.is_null() {
        per_model::<M, ModelExchangeReference>(|| {
            ModelExchangeReference(normal_run_model_exchange::<M>(Fmu::<M>::new_model_exchange("reference").c))
        })
        .0
        .clone()
    } else {
        normal_run_model_exchange::<M>(c)
    }
}

/// A normal model-exchange run from Instantiated: setup, init, event iteration, inputs,
/// 20 explicit Euler steps of 1 ms over the derivatives; every Real and state as bits.
fn normal_run_model_exchange<M: Fuzzed + ModelExchange>(c: fmi2Component) -> Vec<u64> {
    let nx = me::continuous_states(&M::variables()).len();
    let mut out = Vec::new();
    let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
    unsafe {
        assert_eq!(api::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(api::enter_initialization_mode::<M>(c), fmi2OK);
        assert_eq!(api::exit_initialization_mode::<M>(c), fmi2OK);
        let mut info = fmi2EventInfo::default();
        assert_eq!(me::new_discrete_states::<M>(c, &mut info), fmi2OK);
        let RunInputs(vr, v) = run_inputs::<M>();
        assert_eq!(api::set_real::<M>(c, vr.as_ptr(), vr.len(), v.as_ptr()), fmi2OK);
        assert_eq!(me::enter_continuous_time_mode::<M>(c), fmi2OK);
        assert_eq!(me::get_continuous_states::<M>(c, x.as_mut_ptr(), nx), fmi2OK);
        for k in 0..20 {
            assert_eq!(me::set_time::<M>(c, k as f64 * 1e-3), fmi2OK);
            assert_eq!(me::get_derivatives::<M>(c, dx.as_mut_ptr(), nx), fmi2OK);
            for i in 0..nx {
                x[i] += 1e-3 * dx[i];
            }
            assert_eq!(me::set_continuous_states::<M>(c, x.as_ptr(), nx), fmi2OK);
            out.extend(x.iter().map(|v| v.to_bits()));
        }
    }
    out
}

/// Deterministic pseudo-random bytes (splitmix64) for sequence `index` of `seed`.
pub fn sequence_bytes(seed: u64, index: u64) -> Vec<u8> {
    let mut x = seed ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let mut next = || {
        x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = x;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let len = 16 + (next() % 2048) as usize;
    (0..len).map(|_| next() as u8).collect()
}
