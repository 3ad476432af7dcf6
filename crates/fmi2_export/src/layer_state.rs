//! The FMI layer's own fields of an instance (state-machine state, experiment, last
//! successful time): held by an [`Instance`](crate::Instance) and saved in each FMU state
//! ([`Snapshot`](crate::Snapshot)), so below both.

use super::state_machine::State;

/// The FMI-layer part of an instance that an FMU state snapshot also holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerState {
    pub state: State,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// `fmi2SetupExperiment` was called since instantiation / reset.
    pub experiment_set: bool,
    /// Time of the last completed step (`fmi2LastSuccessfulTime`).
    pub last_successful_time: f64,
}

impl LayerState {
    pub fn fresh() -> LayerState {
        LayerState {
            state: State::Instantiated,
            start_time: 0.0,
            stop_time: None,
            experiment_set: false,
            last_successful_time: 0.0,
        }
    }
}
