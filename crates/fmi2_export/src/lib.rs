//! A generic FMI 2.0 export layer: co-simulation, and model exchange for models that
//! implement it too. It knows nothing of any particular model: a model implements
//! [`FmuModel`] (and [`ModelExchange`]) and a cdylib invokes [`export_fmi2!`] (or
//! [`export_fmi2_model_exchange!`]) once for it.
//!
//! - [`FmuModel`]: the interface a model implements, and its model-exchange extension
//!   [`ModelExchange`].
//! - [`api`]: one generic function per FMI function (`api::do_step::<M>` ...), each in the
//!   common frame of `entry.rs` (NULL instance, panics, logCalls, the state machine).
//! - [`export_fmi2!`]: defines the 34 exported `fmi2...` C symbols for a model;
//!   [`export_fmi2_model_exchange!`] the 44 of both interfaces.
//! - [`model_exchange`]: the 10 model-exchange functions, and (re-exported from
//!   `continuous_states.rs`) the continuous-state layout of a table.
//! - [`Instance`]: the checked implementation behind `fmi2Component`; its FMI-layer fields
//!   ([`LayerState`]) are what an FMU state saves beside the model.
//! - [`state_machine`]: the states of both interfaces and which call is allowed where.
//! - [`LOG_CATEGORIES`]: the log categories, and the [`Logger`].
//! - [`Snapshot`]: FMU-state snapshots and their serialized format.
//! - [`guid`](mod@guid): the GUID ([`guid()`]), shared with the modelDescription generator,
//!   and the snapshot tag derived from it.
//! - [`path_from_file_uri`]: `fmuResourceLocation` URI decoding.
//! - [`types`]: the FMI 2.0 C types.
//! - [`variables`]: the metadata of a variable ([`Variable`]), [`table`]: a model's variable
//!   table (metadata and bindings, from which Get/Set and FMU states come), [`Scalar`]: the
//!   Rust types of variables (`f64`, `i32`, `bool`, `String`), one impl per FMI type
//!   ([`ByValue`]: the three that C passes by value).
//! - [`model_description`]: `modelDescription.xml` rendered from the variable table, and the
//!   FMI 2.0 rules a table must satisfy.
//!
//! Capability flags the modelDescription must declare for this layer
//! (`<CoSimulation>`): `canHandleVariableCommunicationStepSize="true"`,
//! `canGetAndSetFMUstate="true"`, `canSerializeFMUstate="true"`,
//! `canRunAsynchronuously="false"`, `canInterpolateInputs="false"`,
//! `providesDirectionalDerivative="false"`, `needsExecutionTool="false"`,
//! `canBeInstantiatedOnlyOncePerProcess="false"`,
//! `canNotUseMemoryManagementFunctions="true"`, `maxOutputDerivativeOrder="0"`.
// The modules a model's author and a test harness reach by path (the C API, the types,
// the state machine, the variable table ...) are public; the implementation behind them is
// in private files whose items are re-exported below.
pub mod api;
mod continuous_states;
mod direct;
mod entry;
mod export;
mod fmu_state;
pub mod guid;
mod instance;
mod layer_state;
mod logging;
mod model;
pub mod model_description;
pub mod model_exchange;
mod resource;
mod scalar;
pub mod state_machine;
pub mod table;
pub mod types;
pub mod variables;

pub use direct::Direct;
pub use fmu_state::{Snapshot, StateError, LAYER_FORMAT_VERSION};
pub use guid::guid;
pub use instance::{Instance, RECOVERY};
pub use layer_state::LayerState;
pub use logging::{Category, Logger, UnknownCategory, LOG_CATEGORIES};
pub use model::{EventInfo, FmuModel, ModelError, ModelExchange, ModelExchangeInfo, StepEvent, StepOutcome};
pub use resource::{decode_file_uri, path_from_file_uri, UriError};
pub use scalar::{ByValue, Scalar};
pub use table::{RestoreError, SetError};
pub use variables::Variable;
