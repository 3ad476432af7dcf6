//! Reading and writing a variable through its row: the value of a binding, the checks of a
//! set (the variable's range by its [`Scalar`] type, then its extra rule) and the write, for
//! every type alike. `fmi2Get*`/`fmi2Set*` ([`crate::Instance`]), [`crate::Direct`] and FMU
//! states come through here.

use super::binding::{Slot, Source};
use super::errors::SetError;
use super::rows::{Declared, Table};
use crate::scalar::Scalar;
use crate::variables::Variable;

/// What a get or set refers to besides the value reference: whether initialization has
/// ended (outputs with a start value read their start value until then).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated or InitializationMode.
    BeforeInitialization,
    /// After `fmi2ExitInitializationMode`.
    Initialized,
}

impl<D> Declared<D> {
    /// The value (`None` if the row is not of type `T`).
    pub fn get<T: Scalar>(&self, data: &D, phase: Phase) -> Option<T> {
        let slot = T::slot(&self.binding)?;
        Some(match &slot.source {
            Source::Computed(read) => read(data),
            Source::Stored(p) => (p.read)(data),
            Source::OutputWithStart { start, .. } if phase == Phase::BeforeInitialization => (start.read)(data),
            Source::OutputWithStart { value, .. } => value(data),
        })
    }

    /// Check `value` for the row as a set would, without writing it.
    pub fn check<T: Scalar>(&self, value: &T) -> Result<(), SetError> {
        self.slot::<T>()?.check(&self.variable, value)
    }

    /// Write a checked value; `Err` if the variable holds no value of its own.
    pub fn write<T: Scalar>(&self, data: &mut D, phase: Phase, value: T) -> Result<(), SetError> {
        match &self.slot::<T>()?.source {
            Source::Stored(p) => *(p.write)(data) = value,
            Source::OutputWithStart { start, .. } if phase == Phase::BeforeInitialization => {
                *(start.write)(data) = value
            }
            _ => return Err(SetError::Computed { name: self.variable.name.clone() }),
        }
        Ok(())
    }

    /// The row's slot of type `T`, or the error naming the variable.
    fn slot<T: Scalar>(&self) -> Result<&Slot<D, T>, SetError> {
        T::slot(&self.binding)
            .ok_or_else(|| SetError::WrongType { name: self.variable.name.clone(), expected: T::TYPE })
    }
}

impl<D, T: Scalar> Slot<D, T> {
    /// The checks of a set: the variable's range ([`Scalar::check_range`]), then the extra
    /// rule. The message names the variable and the value and says that nothing changed.
    pub(crate) fn check(&self, v: &Variable, value: &T) -> Result<(), SetError> {
        let refused = |why: String| SetError::Refused { name: v.name.clone(), value: value.shown(), why };
        value.check_range(v).map_err(refused)?;
        match &self.rule {
            Some(rule) => rule(value.clone()).map_err(refused),
            None => Ok(()),
        }
    }
}

impl<D: 'static> Table<D> {
    /// The value of `vr` as type `T` (`None`: no such variable of that type). For Rust
    /// callers and tests; the FMI layer checks the type first, to say what was wrong.
    pub fn get<T: Scalar>(&self, data: &D, vr: u32, phase: Phase) -> Option<T> {
        self.lookup(vr).and_then(|row| row.get(data, phase))
    }

    /// Check and write `value` to `vr` as `fmi2Set*` would, without the FMI state rules
    /// (which causality may be set when) and without [`crate::FmuModel::values_changed`].
    pub fn set<T: Scalar>(&self, data: &mut D, vr: u32, value: T, phase: Phase) -> Result<(), SetError> {
        let row = self.lookup(vr).ok_or(SetError::UnknownReference(vr))?;
        row.check(&value)?;
        row.write(data, phase, value)
    }
}
