//! A model with one injected fault, the only way into the `Fatal` state: a panic inside
//! the model, which a correct model never raises. The conformance walker
//! (`tests/support/conformance/mod.rs`) runs its `Fatal` column on it; `fmus/faulty/` exports it
//! for the robot, so that the same column is walked on binaries built by the shipped
//! toolchains (`tests/c_host.rs`: the linux64 library and the win64 DLL under Wine).

use fmi2_export::table::{Phase, Table};
use fmi2_export::{FmuModel, ModelError, StepOutcome};

/// Which Real input arms the fault (any input the model accepts).
pub trait FaultInput: FmuModel {
    /// Its value reference (looked up by name, once per instance).
    fn fault_input() -> u32;
}

/// The value of the fault input that arms the injected panic of [`Faulty`].
pub const FAULT_VALUE: f64 = -6.0221e23;

/// `M` with one injected fault: once `M::fault_input()` holds [`FAULT_VALUE`], `do_step`
/// panics. Everything else is `M`'s (its table, projected onto the wrapper).
#[derive(Clone)]
pub struct Faulty<M> {
    inner: M,
    /// `M::fault_input()`, looked up when the instance is made.
    fault_input: u32,
}

impl<M: FaultInput> Faulty<M> {
    /// Whether the fault input holds [`FAULT_VALUE`] (the next step, or in model exchange
    /// the next derivatives, panic).
    pub fn armed(&self) -> bool {
        M::table().get::<f64>(&self.inner, self.fault_input, Phase::Initialized) == Some(FAULT_VALUE)
    }
}

impl<M> Faulty<M> {
    /// The wrapped model (for wrappers of further interfaces: `model_exchange.rs`).
    pub fn inner(&self) -> &M {
        &self.inner
    }
    pub fn inner_mut(&mut self) -> &mut M {
        &mut self.inner
    }
}

impl<M: FaultInput> FmuModel for Faulty<M> {
    const MODEL_IDENTIFIER: &'static str = M::MODEL_IDENTIFIER;
    const MODEL_NAME: &'static str = M::MODEL_NAME;
    const DESCRIPTION: &'static str = M::DESCRIPTION;
    const VERSION: &'static str = M::VERSION;
    const STATE_FORMAT_VERSION: u32 = M::STATE_FORMAT_VERSION;
    const MODEL_EXCHANGE: Option<fmi2_export::ModelExchangeInfo> = M::MODEL_EXCHANGE;
    const GENERATION_TOOL: &'static str = M::GENERATION_TOOL;
    fn table() -> Table<Self> {
        M::table().project(|f: &Self| &f.inner, |f: &mut Self| &mut f.inner)
    }
    fn default_experiment() -> (f64, f64, f64) {
        M::default_experiment()
    }
    fn new() -> Self {
        Faulty { inner: M::new(), fault_input: M::fault_input() }
    }
    fn values_changed(&mut self) {
        self.inner.values_changed()
    }
    fn set_start_time(&mut self, start_time: f64) {
        self.inner.set_start_time(start_time)
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.inner.exit_initialization()
    }
    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome {
        if self.armed() {
            panic!("injected fault (conformance test)");
        }
        self.inner.do_step(time, step)
    }
    fn time(&self) -> f64 {
        self.inner.time()
    }
    fn restored(&mut self) -> Result<(), ModelError> {
        self.inner.restored()
    }
}
