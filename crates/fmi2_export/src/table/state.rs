//! A table's part of an FMU state: which values it saves, in which order (see the
//! [module docs](super) for the layout), and their 8-byte encoding ([`Scalar::to_f64`]);
//! restoring checks every stored value as a set would.

use super::binding::{Binding, Slot, Source};
use super::errors::RestoreError;
use super::rows::{Declared, Table};
use crate::scalar::Scalar;
use crate::variables::{Causality, Variable};

impl<D: 'static> Table<D> {
    /// The rows with a stored value, in FMU-state order (see the module docs); the internal
    /// fields follow them in the state.
    fn state_rows(&self) -> impl Iterator<Item = &Declared<D>> {
        let group = |r: &&Declared<D>| match r.variable.causality {
            Causality::Parameter => 0,
            Causality::Output | Causality::Local => 1,
            _ => 2,
        };
        let mut stored: Vec<&Declared<D>> = self.rows.iter().filter(|r| r.binding.is_stored()).collect();
        stored.sort_by_key(group); // stable: declaration order within a group
        stored.into_iter()
    }

    /// Number of 8-byte values of an FMU state of this table.
    pub fn state_len(&self) -> usize {
        self.rows.iter().filter(|r| r.binding.is_stored()).count() + self.internal.len()
    }

    /// Append the FMU state of `data` (see the module docs for the layout).
    pub fn serialize(&self, data: &D, out: &mut Vec<u8>) {
        for row in self.state_rows() {
            out.extend_from_slice(&row.binding.stored_f64(data).to_le_bytes());
        }
        for field in &self.internal {
            out.extend_from_slice(&field.binding.stored_f64(data).to_le_bytes());
        }
    }

    /// Write an FMU state made by [`Table::serialize`] into `data`, checking every stored
    /// value as a set would and every internal Real for finiteness. On error `data` may be
    /// partly written: deserialize into a fresh model.
    pub fn deserialize(&self, bytes: &[u8], data: &mut D) -> Result<(), RestoreError> {
        let expected = 8 * self.state_len();
        if bytes.len() != expected {
            return Err(RestoreError::Length { got: bytes.len(), expected });
        }
        let mut values = bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8-byte chunks")));
        for row in self.state_rows() {
            let x = values.next().expect("length checked");
            row.binding.restore_f64(&row.variable, data, x)?;
        }
        for field in &self.internal {
            let x = values.next().expect("length checked");
            field.binding.restore_internal(&field.name, data, x)?;
        }
        Ok(())
    }
}

/// `x` as a value of `T`, or the error naming `name`.
fn from_f64<T: Scalar>(name: &str, x: f64) -> Result<T, RestoreError> {
    T::from_f64(x).ok_or_else(|| RestoreError::NotOfType { name: name.to_string(), value: x, expected: T::TYPE })
}

impl<D> Binding<D> {
    fn stored_f64(&self, data: &D) -> f64 {
        fn value<D, T: Scalar>(s: &Slot<D, T>, data: &D) -> f64 {
            match &s.source {
                Source::Stored(p) | Source::OutputWithStart { start: p, .. } => (p.read)(data).to_f64(),
                Source::Computed(_) => unreachable!("only stored values are serialized"),
            }
        }
        match self {
            Binding::Real(s) => value(s, data),
            Binding::Integer(s) => value(s, data),
            Binding::Boolean(s) => value(s, data),
        }
    }

    fn restore_f64(&self, variable: &Variable, data: &mut D, x: f64) -> Result<(), RestoreError> {
        fn restore<D, T: Scalar>(s: &Slot<D, T>, v: &Variable, data: &mut D, x: f64) -> Result<(), RestoreError> {
            let value = from_f64(&v.name, x)?;
            s.check(v, &value)?;
            match &s.source {
                Source::Stored(p) | Source::OutputWithStart { start: p, .. } => *(p.write)(data) = value,
                Source::Computed(_) => unreachable!("only stored values are serialized"),
            }
            Ok(())
        }
        match self {
            Binding::Real(s) => restore(s, variable, data, x),
            Binding::Integer(s) => restore(s, variable, data, x),
            Binding::Boolean(s) => restore(s, variable, data, x),
        }
    }

    /// An internal field's value: of its type and, for a Real, finite (no variable, no rule).
    fn restore_internal(&self, name: &str, data: &mut D, x: f64) -> Result<(), RestoreError> {
        fn restore<D, T: Scalar>(s: &Slot<D, T>, name: &str, data: &mut D, x: f64) -> Result<(), RestoreError> {
            let value: T = from_f64(name, x)?;
            if !value.is_finite() {
                return Err(RestoreError::NotFinite { name: name.to_owned(), value: x });
            }
            match &s.source {
                Source::Stored(p) => *(p.write)(data) = value,
                _ => unreachable!("an internal field is stored"),
            }
            Ok(())
        }
        match self {
            Binding::Real(s) => restore(s, name, data, x),
            Binding::Integer(s) => restore(s, name, data, x),
            Binding::Boolean(s) => restore(s, name, data, x),
        }
    }
}
