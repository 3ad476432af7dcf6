//! The narrow interface between the generic FMI 2.0 layer and a model.
//!
//! The FMI layer (state machine, argument checks, logging, FMU state handling,
//! the exported C functions) is written once and is generic over [`FmuModel`];
//! a model only knows its equations, its variable table and how to read and
//! write its own variables.

use crate::variables::Variable;

/// Why a model refused a call: the message names the variable and the value.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Outcome of one communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The model reached the end of the step.
    Completed,
    /// The step could not be completed (state diverged or became non-finite);
    /// the model is back at its state from before the step, at `last_successful_time`.
    Discarded { last_successful_time: f64, reason: String },
}

/// A model that the FMI 2.0 co-simulation layer can wrap.
///
/// Contract: every method leaves the model consistent when it returns an error
/// (a rejected `set_*` changes nothing). Value references passed in have already
/// been checked against [`FmuModel::variables`] for existence, type, and whether
/// the current FMI state allows setting them.
pub trait FmuModel: Sized + Clone + Send + 'static {
    /// `modelIdentifier` of the FMU (also the shared library's file name).
    const MODEL_IDENTIFIER: &'static str;
    /// Human-readable name for `modelName`.
    const MODEL_NAME: &'static str;
    /// Description for the modelDescription.
    const DESCRIPTION: &'static str;
    /// Bumped whenever the serialized state layout changes.
    const STATE_FORMAT_VERSION: u32;

    /// The variable table, sorted by value reference.
    fn variables() -> Vec<Variable>;

    /// The name of value reference `vr` for a message (`"vr N"` if the table has none).
    /// It builds the whole table, so it is meant for refusals, not for hot paths.
    fn variable_name(vr: u32) -> String {
        Self::variables()
            .into_iter()
            .find(|v| v.value_reference == vr)
            .map(|v| v.name)
            .unwrap_or_else(|| format!("vr {vr}"))
    }

    /// `(startTime, stopTime, stepSize)` of the DefaultExperiment.
    fn default_experiment() -> (f64, f64, f64);

    /// A model with every variable at its start value.
    fn new() -> Self;

    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError>;
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError>;

    /// Called by `fmi2SetupExperiment`... `fmi2EnterInitializationMode`: the start time.
    fn set_start_time(&mut self, start_time: f64);

    /// Called by `fmi2ExitInitializationMode`: check the parameters as a whole,
    /// build what depends on them, and make the outputs valid at the start time.
    fn exit_initialization(&mut self) -> Result<(), ModelError>;

    /// Called after `fmi2Set*` of inputs in StepComplete, so that outputs read
    /// before the next step reflect the new inputs (feed-through outputs).
    fn inputs_changed(&mut self) {}

    /// Advance from `time` (== the model's current time) by `step > 0`.
    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome;

    /// The model's current time.
    fn time(&self) -> f64;

    /// Append the complete state (everything needed to continue bit-identically,
    /// parameters included) in a pointer-free, little-endian layout.
    fn serialize_state(&self, out: &mut Vec<u8>);

    /// Rebuild a model from [`FmuModel::serialize_state`] output (without the
    /// FMI layer's header). Refuses truncated or inconsistent data.
    fn deserialize_state(bytes: &[u8]) -> Result<Self, ModelError>;
}
