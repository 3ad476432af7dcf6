//! The smallest model of the layer's C-API tests: one mass on a spring, x'' = (F - k x - c v) / m
//! (c = 0.5 if damped), explicit Euler in `nsub` substeps; co-simulation only. A variable of
//! every causality and of the four types, a set rule of each type, a step that discards (a
//! huge force) and one that panics. Also walked by the root package's conformance
//! matrix (tests/fmi/c_api.rs).

use fmi2_export::place;
use fmi2_export::table::Table;
use fmi2_export::variables::*;
use fmi2_export::{FmuModel, ModelError, StepOutcome};

// ---------------------------------------------------------------------------
// The dummy model: x'' = (F - k x - c v) / m, c = 0.5 if damped.

pub const X: u32 = 0; // output, initial exact
pub const V: u32 = 1; // local, calculated
pub const F: u32 = 2; // input
pub const K: u32 = 3; // fixed parameter, >= 0
pub const M: u32 = 4; // tunable parameter, > 0
pub const DAMPED: u32 = 5; // fixed Boolean parameter
pub const NSUB: u32 = 6; // fixed Integer parameter, >= 1
pub const A: u32 = 7; // output, depends on F
pub const STEPS: u32 = 8; // Integer output
pub const PROGRAM: u32 = 9; // tunable String parameter, not blank

/// The start of `program`: a text with what a TP program has that XML and C must carry
/// (line breaks, quotes, `<`, `&`, a tab) and non-ASCII characters.
pub const PROGRAM_START: &str =
    "/PROG  HOME\n1: J P[1] 100% FINE ; ! \"<home>\" & back\n2:\tWAIT 0.5(sec) ; ! Grüße, 溶接 ✓\n/END\n";

/// `F` at which `do_step` discards, and the one at which it panics.
pub const HUGE_FORCE: f64 = 1e6;
pub const PANIC_FORCE: f64 = 666.0;

#[derive(Clone, Debug, PartialEq)]
pub struct Dummy {
    pub t: f64,
    pub x: f64,
    pub v: f64,
    pub f: f64,
    pub k: f64,
    pub m: f64,
    pub damped: bool,
    pub nsub: i32,
    pub a: f64,
    pub steps: i32,
    pub program: String,
}

impl Dummy {
    fn accel(&self, x: f64, v: f64) -> f64 {
        let c = if self.damped { 0.5 } else { 0.0 };
        (self.f - self.k * x - c * v) / self.m
    }
}

impl FmuModel for Dummy {
    const MODEL_IDENTIFIER: &'static str = "dummy";
    const MODEL_NAME: &'static str = "Dummy mass-spring";
    const DESCRIPTION: &'static str = "test model";
    const VERSION: &'static str = "0.1.0";
    const STATE_FORMAT_VERSION: u32 = 4; // 4: program (a String) after the parameters

    fn table() -> Table<Self> {
        let mut t = Table::new();
        t.parameter("k", K)
            .initial(Initial::Exact)
            .description("k of the dummy")
            .start(10.0)
            .min(0.0)
            .stored(place!(|d: Self| d.k));
        t.parameter("m", M)
            .variability(Variability::Tunable)
            .initial(Initial::Exact)
            .description("m of the dummy")
            .start(1.0)
            .rule(|m: f64| if m > 0.0 { Ok(()) } else { Err("must be > 0".into()) })
            .stored(place!(|d: Self| d.m));
        t.parameter("damped", DAMPED)
            .initial(Initial::Exact)
            .description("damped of the dummy")
            .start(false)
            .stored(place!(|d: Self| d.damped));
        t.parameter("nsub", NSUB)
            .initial(Initial::Exact)
            .description("nsub of the dummy")
            .start(10)
            .rule(|n: i32| if n >= 1 { Ok(()) } else { Err("must be >= 1".into()) })
            .stored(place!(|d: Self| d.nsub));
        t.output("x", X)
            .initial(Initial::Exact)
            .description("x of the dummy")
            .start(0.1)
            .computed_with_start(|d: &Self| d.x, place!(|d: Self| d.x));
        t.input("F", F).description("F of the dummy").start(0.0).stored(place!(|d: Self| d.f));
        t.declare("v", V, Causality::Local, Variability::Continuous)
            .initial(Initial::Calculated)
            .description("v of the dummy")
            .computed(|d: &Self| d.v);
        t.output("a", A).description("a of the dummy").depends_on(vec![F]).computed(|d: &Self| d.a);
        t.output("steps", STEPS)
            .variability(Variability::Discrete)
            .description("steps of the dummy")
            .computed(|d: &Self| d.steps);
        t.parameter("program", PROGRAM)
            .variability(Variability::Tunable)
            .description("a program text of the dummy (no effect on its motion)")
            .start(PROGRAM_START.to_owned())
            .rule(|text: String| if text.trim().is_empty() { Err("must not be blank".into()) } else { Ok(()) })
            .stored(place!(|d: Self| d.program));
        t.internal("t", place!(|d: Self| d.t));
        t.internal("v", place!(|d: Self| d.v));
        t.internal("steps", place!(|d: Self| d.steps));
        t
    }

    fn default_experiment() -> (f64, f64, f64) {
        (0.5, 10.0, 0.01)
    }

    fn new() -> Self {
        let mut d = Dummy {
            t: 0.0,
            x: 0.1,
            v: 0.0,
            f: 0.0,
            k: 10.0,
            m: 1.0,
            damped: false,
            nsub: 10,
            a: 0.0,
            steps: 0,
            program: PROGRAM_START.to_owned(),
        };
        d.a = d.accel(d.x, d.v);
        d
    }

    fn values_changed(&mut self) {
        self.a = self.accel(self.x, self.v);
    }

    fn set_start_time(&mut self, start_time: f64) {
        self.t = start_time;
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if self.damped && self.k == 0.0 {
            return Err(ModelError("a damped oscillator needs k > 0".into()));
        }
        self.a = self.accel(self.x, self.v);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome {
        if self.f == PANIC_FORCE {
            panic!("boom at t = {time}");
        }
        if self.f.abs() >= HUGE_FORCE {
            return StepOutcome::Discarded {
                last_successful_time: self.t,
                reason: format!("force {} too large", self.f),
            };
        }
        let h = step / self.nsub as f64;
        for _ in 0..self.nsub {
            self.v += h * self.accel(self.x, self.v);
            self.x += h * self.v;
        }
        self.t = time + step;
        self.a = self.accel(self.x, self.v);
        self.steps += 1;
        StepOutcome::Completed
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn restored(&mut self) -> Result<(), ModelError> {
        self.a = self.accel(self.x, self.v);
        Ok(())
    }
}

pub type D = Dummy;
