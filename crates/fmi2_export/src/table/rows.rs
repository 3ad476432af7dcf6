//! The table itself: its rows (a [`Variable`] and its [`Binding`] each), the row of each value
//! reference, and the model's internal fields; adding a row, finding one, and carrying a table
//! over to a model that wraps this one ([`Table::project`]).

use std::sync::Arc;

use super::binding::{Binding, Slot, Source};
use super::place::{ElementPlace, Place};
use super::vr_index::VrIndex;
use crate::scalar::Scalar;
use crate::variables::Variable;

/// One row of the table.
pub struct Declared<D> {
    pub variable: Variable,
    pub(crate) binding: Binding<D>,
    /// Appended to the refusal of a set this variable does not allow: what to set instead.
    pub not_settable_hint: Option<String>,
}

/// A field of the model's own state that no variable stores (integrated state, time, flags):
/// saved in FMU states after the variables. Its binding is always stored, without a rule.
pub(crate) struct Internal<D> {
    pub(crate) name: String,
    pub(crate) binding: Binding<D>,
}

/// Every variable of a model, and its internal state fields.
pub struct Table<D> {
    /// In declaration order (the FMU-state order within each group).
    pub(crate) rows: Vec<Declared<D>>,
    /// The row of each value reference.
    by_vr: VrIndex,
    pub(crate) internal: Vec<Internal<D>>,
}

impl<D: 'static> Default for Table<D> {
    fn default() -> Self {
        Table::new()
    }
}

impl<D: 'static> Table<D> {
    pub fn new() -> Self {
        Table { rows: Vec::new(), by_vr: VrIndex::default(), internal: Vec::new() }
    }

    /// An internal field of any type (saved in FMU states; a Real is checked finite when
    /// restored).
    pub fn internal<T: Scalar>(&mut self, name: &str, place: Place<D, T>) {
        let binding = T::bind(Slot { source: Source::Stored(place), rule: None });
        self.internal.push(Internal { name: name.to_owned(), binding });
    }

    /// The internal fields of an array of `n` elements, `name[1]` .. `name[n]`.
    pub fn internal_elements<T: Scalar>(&mut self, name: &str, n: usize, place: ElementPlace<D, T>) {
        for i in 0..n {
            self.internal(&format!("{name}[{}]", i + 1), place.at(i));
        }
    }

    pub(crate) fn push(&mut self, variable: Variable, binding: Binding<D>, not_settable_hint: Option<String>) {
        let vr = variable.value_reference;
        if let Err(k) = self.by_vr.insert(vr, self.rows.len()) {
            panic!("value reference {vr} declared twice ({} and {})", self.rows[k].variable.name, variable.name);
        }
        self.rows.push(Declared { variable, binding, not_settable_hint });
    }

    /// The metadata of every variable, sorted by value reference.
    pub fn variables(&self) -> Vec<Variable> {
        self.by_vr.rows().map(|k| self.rows[k].variable.clone()).collect()
    }

    /// The row of value reference `vr`.
    pub fn lookup(&self, vr: u32) -> Option<&Declared<D>> {
        self.by_vr.get(vr).map(|k| &self.rows[k])
    }

    /// The same table for a model `W` that contains this one (`inner` and `inner_mut`
    /// reach it), e.g. a wrapper that adds behaviour around a model in tests.
    pub fn project<W: 'static>(self, inner: fn(&W) -> &D, inner_mut: fn(&mut W) -> &mut D) -> Table<W> {
        fn place<D: 'static, W: 'static, T: 'static>(
            p: Place<D, T>,
            inner: fn(&W) -> &D,
            inner_mut: fn(&mut W) -> &mut D,
        ) -> Place<W, T> {
            let (read, write) = (p.read, p.write);
            Place { read: Arc::new(move |w: &W| read(inner(w))), write: Arc::new(move |w: &mut W| write(inner_mut(w))) }
        }
        fn slot<D: 'static, W: 'static, T: 'static>(
            s: Slot<D, T>,
            inner: fn(&W) -> &D,
            inner_mut: fn(&mut W) -> &mut D,
        ) -> Slot<W, T> {
            let source = match s.source {
                Source::Computed(read) => Source::Computed(Arc::new(move |w: &W| read(inner(w)))),
                Source::Stored(p) => Source::Stored(place(p, inner, inner_mut)),
                Source::OutputWithStart { value, start } => Source::OutputWithStart {
                    value: Arc::new(move |w: &W| value(inner(w))),
                    start: place(start, inner, inner_mut),
                },
            };
            Slot { source, rule: s.rule }
        }
        let binding = |b: Binding<D>| match b {
            Binding::Real(s) => Binding::Real(slot(s, inner, inner_mut)),
            Binding::Integer(s) => Binding::Integer(slot(s, inner, inner_mut)),
            Binding::Boolean(s) => Binding::Boolean(slot(s, inner, inner_mut)),
            Binding::String(s) => Binding::String(slot(s, inner, inner_mut)),
        };
        let rows = self
            .rows
            .into_iter()
            .map(|r| Declared {
                variable: r.variable,
                not_settable_hint: r.not_settable_hint,
                binding: binding(r.binding),
            })
            .collect();
        let internal =
            self.internal.into_iter().map(|f| Internal { name: f.name, binding: binding(f.binding) }).collect();
        Table { rows, by_vr: self.by_vr, internal }
    }
}
