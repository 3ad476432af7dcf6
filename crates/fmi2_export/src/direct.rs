//! A model driven directly from Rust, without the C API: its variables by value reference
//! with the same checks and messages as `fmi2Get*`/`fmi2Set*`, its FMU state in the same
//! serialized form, but no FMI state machine (which call is allowed when) and no logger
//! (the model's warnings, [`FmuModel::report`], are dropped).
//! For Rust simulations that embed a model, and for tests of a model's equations.

use super::model::{FmuModel, ModelError, StepOutcome};
use super::scalar::Scalar;
use super::table::{Phase, Table};

/// A model and its variable table.
pub struct Direct<M: FmuModel> {
    model: M,
    table: Table<M>,
    phase: Phase,
}

impl<M: FmuModel> Default for Direct<M> {
    fn default() -> Self {
        Direct::new()
    }
}

impl<M: FmuModel> Direct<M> {
    /// A fresh model (every variable at its start value), before initialization.
    pub fn new() -> Self {
        Direct { model: M::new(), table: M::table(), phase: Phase::BeforeInitialization }
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn table(&self) -> &Table<M> {
        &self.table
    }

    /// The value of `vr`; `Err` if there is no variable of type `T` there.
    pub fn get<T: Scalar>(&self, vr: u32) -> Result<T, ModelError> {
        self.table.get(&self.model, vr, self.phase).ok_or_else(|| ModelError(format!("no {:?} variable {vr}", T::TYPE)))
    }

    pub fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        self.get(vr)
    }

    /// Set `values` (checked all before any is written, as `fmi2Set*`), then tell the model.
    pub fn set<T: Scalar>(&mut self, values: &[(u32, T)]) -> Result<(), ModelError> {
        for (vr, value) in values {
            let row = self.table.lookup(*vr).ok_or_else(|| ModelError(format!("unknown value reference {vr}")))?;
            row.check(value).map_err(|e| ModelError(e.to_string()))?;
        }
        for (vr, value) in values {
            let row = self.table.lookup(*vr).expect("checked above");
            row.write(&mut self.model, self.phase, value.clone()).map_err(|e| ModelError(e.to_string()))?;
        }
        self.model.values_changed();
        self.model.report(&mut |_| {}); // no logger here
        Ok(())
    }

    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        self.set(&[(vr, value)])
    }

    /// `fmi2SetupExperiment` + `fmi2EnterInitializationMode`: the start time.
    pub fn set_start_time(&mut self, start_time: f64) {
        self.model.set_start_time(start_time);
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.model.exit_initialization()?;
        self.model.report(&mut |_| {});
        self.phase = Phase::Initialized;
        Ok(())
    }

    /// `fmi2DoStep` from the model's current time.
    pub fn do_step(&mut self, step: f64) -> StepOutcome {
        let now = self.model.time();
        self.model.do_step(now, step)
    }

    /// The model part of a serialized FMU state.
    pub fn serialize(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(8 * self.table.state_len());
        self.table.serialize(&self.model, &mut out);
        out
    }

    /// A model from [`Direct::serialize`] output, checked as `fmi2DeSerializeFMUstate` does.
    pub fn deserialize(bytes: &[u8], initialized: bool) -> Result<Self, ModelError> {
        let mut d = Direct::<M>::new();
        d.table.deserialize(bytes, &mut d.model).map_err(|e| ModelError(e.to_string()))?;
        d.model.restored()?;
        d.phase = if initialized { Phase::Initialized } else { Phase::BeforeInitialization };
        Ok(d)
    }
}
