//! The table itself: its rows (a [`Variable`] and its [`Binding`] each), the row of each value
//! reference, and the model's internal fields; adding a row, finding one, and carrying a table
//! over to a model that wraps this one ([`Table::project`]).

use std::sync::Arc;

use super::binding::{Binding, Slot, Source};
use super::place::{AxisPlace, Place};
use super::vr_index::VrIndex;
use crate::variables::Variable;

/// One row of the table.
pub struct Declared<D> {
    pub variable: Variable,
    pub(crate) binding: Binding<D>,
    /// Appended to the refusal of a set this variable does not allow: what to set instead.
    pub not_settable_hint: Option<String>,
}

/// A field of the model's own state that no variable stores (integrated state, time, flags):
/// saved in FMU states after the variables.
pub(crate) struct Internal<D> {
    pub(crate) name: String,
    pub(crate) kind: InternalKind<D>,
}

pub(crate) enum InternalKind<D> {
    Real(Place<D, f64>),
    Integer(Place<D, i32>),
    Flag(Place<D, bool>),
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

const AXES: usize = 6;

impl<D: 'static> Table<D> {
    pub fn new() -> Self {
        Table { rows: Vec::new(), by_vr: VrIndex::default(), internal: Vec::new() }
    }

    /// An internal Real field (saved in FMU states, checked finite when restored).
    pub fn internal(&mut self, name: &str, place: Place<D, f64>) {
        self.internal.push(Internal { name: name.to_owned(), kind: InternalKind::Real(place) });
    }

    /// Six internal Real fields `name[1]` .. `name[6]`.
    pub fn internal_axes(&mut self, name: &str, place: AxisPlace<D, f64>) {
        for i in 0..AXES {
            self.internal(&format!("{name}[{}]", i + 1), place.at(i));
        }
    }

    /// An internal Integer field (a counter, a mode).
    pub fn internal_integer(&mut self, name: &str, place: Place<D, i32>) {
        self.internal.push(Internal { name: name.to_owned(), kind: InternalKind::Integer(place) });
    }

    /// An internal Boolean field.
    pub fn internal_flag(&mut self, name: &str, place: Place<D, bool>) {
        self.internal.push(Internal { name: name.to_owned(), kind: InternalKind::Flag(place) });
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
        let rows = self
            .rows
            .into_iter()
            .map(|r| Declared {
                variable: r.variable,
                not_settable_hint: r.not_settable_hint,
                binding: match r.binding {
                    Binding::Real(s) => Binding::Real(slot(s, inner, inner_mut)),
                    Binding::Integer(s) => Binding::Integer(slot(s, inner, inner_mut)),
                    Binding::Boolean(s) => Binding::Boolean(slot(s, inner, inner_mut)),
                },
            })
            .collect();
        let internal = self
            .internal
            .into_iter()
            .map(|f| Internal {
                name: f.name,
                kind: match f.kind {
                    InternalKind::Real(p) => InternalKind::Real(place(p, inner, inner_mut)),
                    InternalKind::Integer(p) => InternalKind::Integer(place(p, inner, inner_mut)),
                    InternalKind::Flag(p) => InternalKind::Flag(place(p, inner, inner_mut)),
                },
            })
            .collect();
        Table { rows, by_vr: self.by_vr, internal }
    }
}
