//! The variable table of a model: every FMI variable declared once, with its metadata
//! ([`Variable`](crate::Variable): what the modelDescription, the GUID and the documentation say) and its
//! binding (where its value lives in the model data `D`).
//!
//! From the table alone come `fmi2Get*`/`fmi2Set*` for every type (with the range checks and
//! refusal messages), the modelDescription, and the FMU state: a state is the value of every
//! stored variable plus the model's internal fields declared here with [`Table::internal`].
//!
//! A declaration is a builder, finished by its binding. An array (`.elements(n)`) is `n`
//! variables of one declaration: `{i}` in its name, description and hint is the element's
//! number in the FMI name, 1..=n; its value references are `vr + 1 ..= vr + n`; and every
//! closure of the builder (`_per_element`, [`element_place!`](crate::element_place!)) gets the
//! element's index `i`, 0..n, as Rust indexes the model's array:
//!
//! ```
//! use fmi2_export::table::{Phase, Table};
//! use fmi2_export::{element_place, place};
//!
//! #[derive(Clone, Default)]
//! struct Springs {
//!     force: f64,
//!     stiffness: [f64; 3],
//!     position: [f64; 3],
//! }
//!
//! let mut t = Table::<Springs>::new();
//! t.input("force", 1).start(0.0).description("applied force").stored(place!(|m: Springs| m.force));
//! t.parameter("spring[{i}].stiffness", 10)
//!     .elements(3)
//!     .min(0.0)
//!     .start_per_element(|i| 100.0 * (i + 1) as f64)
//!     .description("stiffness of spring {i}")
//!     .stored_per_element(element_place!(|m: Springs, i| m.stiffness[i]));
//! t.output("spring[{i}].position", 20)
//!     .elements(3)
//!     .description_per_element(|i| format!("position of spring {}, at index {i}", i + 1))
//!     .computed_per_element(|m: &Springs, i| m.position[i]);
//! t.internal_elements("position", 3, element_place!(|m: Springs, i| m.position[i]));
//! let variables = t.variables();
//! assert_eq!(variables.len(), 7);
//! assert_eq!((variables[3].name.as_str(), variables[3].value_reference), ("spring[3].stiffness", 13));
//! assert_eq!(variables[6].description, "position of spring 3, at index 2");
//!
//! let mut m = Springs::default();
//! t.set(&mut m, 13, 250.0, Phase::BeforeInitialization).unwrap(); // spring[3].stiffness
//! assert_eq!(m.stiffness[2], 250.0);
//! let e = t.set(&mut m, 13, -1.0, Phase::BeforeInitialization).unwrap_err().to_string();
//! assert_eq!(e, "spring[3].stiffness = -1 refused: below its minimum 0; nothing was set");
//! ```
//!
//! Serialization order (the FMU-state layout): the stored values of the parameters, then the
//! start values of outputs, then the inputs, each group in declaration order; then the internal
//! fields in declaration order. A numeric value is 8 bytes (Reals as they are, Integers and
//! Booleans as an exactly representable f64), a String its length in bytes (u64) and its UTF-8
//! bytes ([`Scalar`](crate::Scalar)'s encoding). Adding, removing or reordering declarations
//! within a group changes the layout: bump the model's `STATE_FORMAT_VERSION` then.
//!
//! The files, each one idea: `place.rs` (where a stored value lives, [`place!`](crate::place!)),
//! `binding.rs` (a variable's binding by type), `rows.rs` (the [`Table`] and its rows, the
//! internal fields), `vr_index.rs` (the row of each value reference), `builder.rs` (declaring a
//! variable, [`Builder`]), `access.rs` (get, check and set through a row, [`Phase`]),
//! `state.rs` (the FMU-state layout), `errors.rs` ([`SetError`], [`RestoreError`]). The Rust
//! type of a variable is a [`Scalar`](crate::Scalar).

mod access;
pub(crate) mod binding;
mod builder;
mod errors;
mod place;
mod rows;
mod state;
mod vr_index;

pub use access::Phase;
pub use binding::{Binding, Slot};
pub use builder::Builder;
pub use errors::{RestoreError, SetError};
pub use place::{ElementPlace, Place};
pub use rows::{Declared, Table};

#[cfg(test)]
mod tests;
