//! A variable's binding: where its value comes from in the model data ([`Source`]: computed,
//! stored, or an output with a start value), with its extra rule for sets, by FMI base type
//! ([`Binding`]). Data only: reading and writing a binding is `access.rs`, saving it in an FMU
//! state `state.rs`; which variant a Rust type has is its [`Scalar`](crate::Scalar) impl.

use std::sync::Arc;

use super::place::{Place, Reader};

/// An extra rule a value must satisfy; `Err` says the rule ("must be > 0 Hz").
pub(crate) type Rule<T> = Arc<dyn Fn(T) -> Result<(), String> + Send + Sync>;

/// Where a variable's value comes from.
pub(crate) enum Source<D, T> {
    /// Computed by the model: read only (outputs, calculated parameters, the time).
    Computed(Reader<D, T>),
    /// Held as set (parameters, inputs): saved in FMU states.
    Stored(Place<D, T>),
    /// An output with `initial="exact"`: until initialization ends it reads and writes its
    /// start value; afterwards it reads the computed value.
    OutputWithStart { value: Reader<D, T>, start: Place<D, T> },
}

/// The binding of a variable of Rust type `T`: where the value lives, plus an extra rule for
/// sets. Opaque outside the layer.
pub struct Slot<D, T> {
    pub(crate) source: Source<D, T>,
    pub(crate) rule: Option<Rule<T>>,
}

/// A variable's binding, by FMI base type: one variant per [`Scalar`](crate::Scalar) impl.
pub enum Binding<D> {
    Real(Slot<D, f64>),
    Integer(Slot<D, i32>),
    Boolean(Slot<D, bool>),
    String(Slot<D, String>),
}

impl<D> Binding<D> {
    /// True when the value is held by the model as set (saved in FMU states).
    pub(crate) fn is_stored(&self) -> bool {
        fn stored<D, T>(s: &Slot<D, T>) -> bool {
            !matches!(s.source, Source::Computed(_))
        }
        match self {
            Binding::Real(s) => stored(s),
            Binding::Integer(s) => stored(s),
            Binding::Boolean(s) => stored(s),
            Binding::String(s) => stored(s),
        }
    }
}
