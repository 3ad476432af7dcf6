//! The narrow interface between the generic FMI 2.0 layer and a model.
//!
//! The FMI layer (state machine, argument checks, logging, FMU state handling,
//! the exported C functions) is written once and is generic over [`FmuModel`];
//! a model only knows its equations, its variable table and how to read and
//! write its own variables.

use std::fmt::Display;

use super::table::Table;
use crate::variables::Variable;

/// Why a model refused a call: the message names the variable and the value.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

/// Outcome of one communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The model reached the end of the step.
    Completed,
    /// The step could not be completed (state diverged or became non-finite);
    /// the model is back at its state from before the step, at `last_successful_time`.
    Discarded { last_successful_time: f64, reason: String },
}

/// What a model that also implements [`ModelExchange`] declares in its modelDescription
/// (`<ModelExchange>`); its continuous states come from its variable table (every
/// variable with [`derivative_of`](crate::variables::Variable::derivative_of) names one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelExchangeInfo {
    /// `numberOfEventIndicators`.
    pub event_indicators: usize,
    /// `completedIntegratorStepNotNeeded`: the model does nothing in
    /// `fmi2CompletedIntegratorStep` (it keeps the default
    /// [`ModelExchange::completed_integrator_step`]), so a master may skip the call.
    pub completed_integrator_step_not_needed: bool,
}

/// A model that the FMI 2.0 co-simulation layer can wrap.
///
/// Its variables are declared once, in [`FmuModel::table`]: metadata and where each value
/// lives. The layer does every `fmi2Get*`/`fmi2Set*` through the table (type and state
/// checks, range checks, refusal messages; a call with one refused value changes nothing)
/// and makes FMU states from it; the model only says what follows from a change.
pub trait FmuModel: Sized + Clone + Send + 'static {
    /// `modelIdentifier` of the FMU (also the shared library's file name).
    const MODEL_IDENTIFIER: &'static str;
    /// Human-readable name for `modelName`.
    const MODEL_NAME: &'static str;
    /// Description for the modelDescription.
    const DESCRIPTION: &'static str;
    /// The FMU's version: part of the GUID, and FMU states of another version are refused.
    const VERSION: &'static str;
    /// Bumped whenever the serialized state layout changes (see [`Table`]).
    const STATE_FORMAT_VERSION: u32;
    /// `Some` for a model that also implements [`ModelExchange`] (exported with
    /// [`export_fmi2_model_exchange!`](crate::export_fmi2_model_exchange)): the
    /// modelDescription then declares `<ModelExchange>`. `None`: co-simulation only.
    const MODEL_EXCHANGE: Option<ModelExchangeInfo> = None;
    /// `generationTool` of the modelDescription: the model's crate, its version, "(Rust)".
    const GENERATION_TOOL: &'static str = concat!("fmi2_export ", env!("CARGO_PKG_VERSION"), " (Rust)");

    /// Every variable of the model, and its internal state fields.
    fn table() -> Table<Self>;

    /// The variables' metadata, sorted by value reference.
    fn variables() -> Vec<Variable> {
        Self::table().variables()
    }

    /// `(startTime, stopTime, stepSize)` of the DefaultExperiment.
    fn default_experiment() -> (f64, f64, f64);

    /// A model with every variable at its start value.
    fn new() -> Self;

    /// Called once after every `fmi2Set*` call that changed values: before
    /// initialization ends these are start values and parameters, afterwards inputs.
    /// Outputs read next must reflect them.
    fn values_changed(&mut self) {}

    /// Warnings for the master that arose since the last call (a limit that became active,
    /// say), each passed once to `log`. The layer calls it after every `fmi2Set*` call that
    /// changed values and after `fmi2ExitInitializationMode`, and logs each warning under
    /// `logStatusWarning`, formatted only when that category is on. Default: none.
    fn report(&mut self, _log: &mut dyn FnMut(&dyn Display)) {}

    /// Called by `fmi2SetupExperiment`... `fmi2EnterInitializationMode`: the start time.
    fn set_start_time(&mut self, start_time: f64);

    /// Called by `fmi2ExitInitializationMode`: check the parameters as a whole,
    /// build what depends on them, and make the outputs valid at the start time.
    fn exit_initialization(&mut self) -> Result<(), ModelError>;

    /// Advance from `time` (== the model's current time) by `step > 0`.
    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome;

    /// The model's current time.
    fn time(&self) -> f64;

    /// Called after an FMU state was deserialized into a fresh model (every stored value
    /// and internal field written and checked one by one): check what needs several
    /// values at once and rebuild what is derived from them.
    fn restored(&mut self) -> Result<(), ModelError>;
}

/// What `fmi2NewDiscreteStates` reports (`fmi2EventInfo`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

/// What `fmi2CompletedIntegratorStep` reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StepEvent {
    /// The master must enter Event Mode now (a step event).
    pub enter_event_mode: bool,
    pub terminate_simulation: bool,
}

/// Model exchange (FMI 2.0 chapter 3), an extension of [`FmuModel`]: the master
/// integrates the model's continuous states with its own solver.
///
/// A co-simulation-only model implements [`FmuModel`] alone (and is exported with
/// [`export_fmi2!`](crate::export_fmi2)); a model that implements this trait too, sets
/// [`FmuModel::MODEL_EXCHANGE`] and is exported with
/// [`export_fmi2_model_exchange!`](crate::export_fmi2_model_exchange) is one FMU for
/// both interfaces. The layer does the state machine, the argument checks (array
/// lengths, NULL, non-finite states and times) and the nominals (the variables'
/// `nominal` attributes); the model only evaluates.
///
/// The continuous-state vector `x` is ordered as `<ModelStructure>/<Derivatives>`: the
/// derivative variables in value-reference order, each standing for the state it is the
/// derivative of ([`super::model_exchange::continuous_states`]). The model packs and
/// unpacks `x` in that order (`tests/fmi/model_exchange.rs` checks it against the table).
pub trait ModelExchange: FmuModel {
    /// `fmi2SetTime` (finite).
    fn set_time(&mut self, time: f64);

    /// `fmi2GetContinuousStates`: `x.len()` is the number of continuous states.
    fn continuous_states(&self, x: &mut [f64]);

    /// `fmi2SetContinuousStates` (every value finite). Outputs read next must reflect them.
    fn set_continuous_states(&mut self, x: &[f64]);

    /// `fmi2GetDerivatives` at the current time, states and inputs; `Err` when the model
    /// cannot be evaluated there. Must not allocate: solvers call it in their inner loop.
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError>;

    /// `fmi2GetEventIndicators`: `z.len()` is `MODEL_EXCHANGE.event_indicators`.
    fn event_indicators(&self, z: &mut [f64]);

    /// `fmi2EnterEventMode` (and the end of initialization, which enters Event Mode too
    /// and is the model's own `exit_initialization`).
    fn enter_event_mode(&mut self) {}

    /// `fmi2NewDiscreteStates`: update the discrete states at an event.
    fn new_discrete_states(&mut self) -> EventInfo;

    /// `fmi2EnterContinuousTimeMode`.
    fn enter_continuous_time_mode(&mut self) {}

    /// `fmi2CompletedIntegratorStep`: the master accepted a step to the current states.
    fn completed_integrator_step(&mut self) -> StepEvent {
        StepEvent::default()
    }
}
