//! A table's part of an FMU state: which values it saves, in which order (see the
//! [module docs](super) for the layout), and their encoding ([`Scalar::encode`]: 8 bytes for a
//! numeric value, a length and the bytes for a String); restoring checks the layout first, then
//! every stored value as a set would.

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

    /// Every saved value's binding and name, in FMU-state order.
    fn state_bindings(&self) -> impl Iterator<Item = (&Binding<D>, &str)> {
        let rows = self.state_rows().map(|r| (&r.binding, r.variable.name.as_str()));
        rows.chain(self.internal.iter().map(|f| (&f.binding, f.name.as_str())))
    }

    /// Number of values of an FMU state of this table (8 bytes each when it has no String).
    pub fn state_len(&self) -> usize {
        self.rows.iter().filter(|r| r.binding.is_stored()).count() + self.internal.len()
    }

    /// Append the FMU state of `data` (see the module docs for the layout).
    pub fn serialize(&self, data: &D, out: &mut Vec<u8>) {
        for (binding, _) in self.state_bindings() {
            binding.encode(data, out);
        }
    }

    /// Write an FMU state made by [`Table::serialize`] into `data`, checking first that the
    /// bytes are exactly a state of this table (each String's length within them), then
    /// every stored value as a set would and every internal Real for finiteness. On error
    /// `data` may be partly written: deserialize into a fresh model.
    pub fn deserialize(&self, bytes: &[u8], data: &mut D) -> Result<(), RestoreError> {
        let mut ends = Vec::with_capacity(self.state_len());
        let mut end = 0;
        for (binding, name) in self.state_bindings() {
            end += binding
                .encoded_len(&bytes[end.min(bytes.len())..])
                .map_err(|why| RestoreError::BadString { name: name.to_owned(), why })?;
            ends.push(end);
        }
        if bytes.len() != end {
            return Err(RestoreError::Length { got: bytes.len(), expected: end });
        }
        let mut start = 0;
        for (row, &end) in self.state_rows().zip(&ends) {
            row.binding.restore(&row.variable, data, &bytes[start..end])?;
            start = end;
        }
        for (field, &end) in self.internal.iter().zip(&ends[ends.len() - self.internal.len()..]) {
            field.binding.restore_internal(&field.name, data, &bytes[start..end])?;
            start = end;
        }
        Ok(())
    }
}

impl<D> Binding<D> {
    fn encode(&self, data: &D, out: &mut Vec<u8>) {
        fn encode<D, T: Scalar>(s: &Slot<D, T>, data: &D, out: &mut Vec<u8>) {
            match &s.source {
                Source::Stored(p) | Source::OutputWithStart { start: p, .. } => (p.read)(data).encode(out),
                Source::Computed(_) => unreachable!("only stored values are serialized"),
            }
        }
        match self {
            Binding::Real(s) => encode(s, data, out),
            Binding::Integer(s) => encode(s, data, out),
            Binding::Boolean(s) => encode(s, data, out),
            Binding::String(s) => encode(s, data, out),
        }
    }

    /// The length of this binding's encoding at the start of `bytes` ([`Scalar::encoded_len`]).
    fn encoded_len(&self, bytes: &[u8]) -> Result<usize, String> {
        match self {
            Binding::Real(_) => f64::encoded_len(bytes),
            Binding::Integer(_) => i32::encoded_len(bytes),
            Binding::Boolean(_) => bool::encoded_len(bytes),
            Binding::String(_) => String::encoded_len(bytes),
        }
    }

    fn restore(&self, variable: &Variable, data: &mut D, bytes: &[u8]) -> Result<(), RestoreError> {
        fn restore<D, T: Scalar>(s: &Slot<D, T>, v: &Variable, data: &mut D, bytes: &[u8]) -> Result<(), RestoreError> {
            let value = T::decode(&v.name, bytes)?;
            s.check(v, &value)?;
            match &s.source {
                Source::Stored(p) | Source::OutputWithStart { start: p, .. } => *(p.write)(data) = value,
                Source::Computed(_) => unreachable!("only stored values are serialized"),
            }
            Ok(())
        }
        match self {
            Binding::Real(s) => restore(s, variable, data, bytes),
            Binding::Integer(s) => restore(s, variable, data, bytes),
            Binding::Boolean(s) => restore(s, variable, data, bytes),
            Binding::String(s) => restore(s, variable, data, bytes),
        }
    }

    /// An internal field's value: of its type and, for a Real, finite (no variable, no rule).
    fn restore_internal(&self, name: &str, data: &mut D, bytes: &[u8]) -> Result<(), RestoreError> {
        fn restore<D, T: Scalar>(s: &Slot<D, T>, name: &str, data: &mut D, bytes: &[u8]) -> Result<(), RestoreError> {
            let value = T::decode(name, bytes)?;
            if let Some(x) = value.non_finite() {
                return Err(RestoreError::NotFinite { name: name.to_owned(), value: x });
            }
            match &s.source {
                Source::Stored(p) => *(p.write)(data) = value,
                _ => unreachable!("an internal field is stored"),
            }
            Ok(())
        }
        match self {
            Binding::Real(s) => restore(s, name, data, bytes),
            Binding::Integer(s) => restore(s, name, data, bytes),
            Binding::Boolean(s) => restore(s, name, data, bytes),
            Binding::String(s) => restore(s, name, data, bytes),
        }
    }
}
