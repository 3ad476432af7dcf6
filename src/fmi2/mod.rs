//! The generic FMI 2.0 co-simulation layer.
pub mod model;
pub use model::{FmuModel, ModelError, StepOutcome};
