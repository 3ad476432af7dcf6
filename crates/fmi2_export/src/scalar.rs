//! The one trait of the Rust types of FMI variables ([`Scalar`]: `f64` Real, `i32` Integer,
//! `bool` Boolean): everything the layer does by type, in one impl per type. Its C type for
//! `fmi2Get*`/`fmi2Set*`, its start value, its checks on a set, its encoding in an FMU state
//! and its variant of a table row's [`Binding`].
//!
//! A further type (String, for string parameters) is one more impl here plus its variant in
//! [`Binding`]; its FMU-state encoding would be its own (a length and the bytes), which the
//! 8-byte value of the three numeric types (`to_f64`) leaves room for in `table/state.rs`.

use std::fmt::Display;

use crate::table::{Binding, Slot};
use crate::types::{fmi2Boolean, fmi2Integer, fmi2Real};
use crate::variables::{Start, VarType, Variable};

/// A Rust type of FMI variables.
pub trait Scalar: Clone + PartialEq + Display + Send + Sync + 'static {
    /// Its FMI base type.
    const TYPE: VarType;
    /// The C type of its `fmi2Get*`/`fmi2Set*` value arrays.
    type C: Copy;
    fn from_c(c: Self::C) -> Self;
    fn to_c(self) -> Self::C;
    /// As the `start` attribute of the modelDescription.
    fn start(self) -> Start;
    /// The checks of a set that the variable's metadata implies (for a Real: finite, within
    /// `min`/`max`); `Err` says the rule broken ("below its minimum 0 N").
    fn check_range(&self, _variable: &Variable) -> Result<(), String> {
        Ok(())
    }
    /// False for a value no state may hold (a Real that is not finite), checked when an
    /// internal field is restored.
    fn is_finite(&self) -> bool {
        true
    }
    /// This value as an exactly representable f64 (its FMU-state encoding).
    fn to_f64(&self) -> f64;
    /// The inverse of [`Scalar::to_f64`]; `None` when `x` is not a value of this type.
    fn from_f64(x: f64) -> Option<Self>;
    /// A binding's slot of this type (`None`: the variable has another type).
    fn slot<D>(binding: &Binding<D>) -> Option<&Slot<D, Self>>;
    /// The binding of a slot of this type.
    fn bind<D>(slot: Slot<D, Self>) -> Binding<D>;
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Real;
    type C = fmi2Real;
    fn from_c(c: f64) -> f64 {
        c
    }
    fn to_c(self) -> f64 {
        self
    }
    fn start(self) -> Start {
        Start::Real(self)
    }
    fn check_range(&self, v: &Variable) -> Result<(), String> {
        // Nothing is formatted unless the value is refused: sets are in the step loop.
        let x = *self;
        let unit = || v.unit.map(|u| format!(" {}", u.name)).unwrap_or_default();
        if !x.is_finite() {
            return Err("not finite".into());
        }
        if let Some(min) = v.min.filter(|&min| x < min) {
            return Err(format!("below its minimum {min}{}", unit()));
        }
        if let Some(max) = v.max.filter(|&max| x > max) {
            return Err(format!("above its maximum {max}{}", unit()));
        }
        Ok(())
    }
    fn is_finite(&self) -> bool {
        f64::is_finite(*self)
    }
    fn to_f64(&self) -> f64 {
        *self
    }
    fn from_f64(x: f64) -> Option<f64> {
        Some(x)
    }
    fn slot<D>(binding: &Binding<D>) -> Option<&Slot<D, f64>> {
        match binding {
            Binding::Real(s) => Some(s),
            _ => None,
        }
    }
    fn bind<D>(slot: Slot<D, f64>) -> Binding<D> {
        Binding::Real(slot)
    }
}

impl Scalar for i32 {
    const TYPE: VarType = VarType::Integer;
    type C = fmi2Integer;
    fn from_c(c: i32) -> i32 {
        c
    }
    fn to_c(self) -> i32 {
        self
    }
    fn start(self) -> Start {
        Start::Integer(self)
    }
    fn to_f64(&self) -> f64 {
        f64::from(*self)
    }
    fn from_f64(x: f64) -> Option<i32> {
        let n = x as i32;
        (f64::from(n) == x).then_some(n)
    }
    fn slot<D>(binding: &Binding<D>) -> Option<&Slot<D, i32>> {
        match binding {
            Binding::Integer(s) => Some(s),
            _ => None,
        }
    }
    fn bind<D>(slot: Slot<D, i32>) -> Binding<D> {
        Binding::Integer(slot)
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    type C = fmi2Boolean;
    fn from_c(c: fmi2Boolean) -> bool {
        c != 0
    }
    fn to_c(self) -> fmi2Boolean {
        self as fmi2Boolean
    }
    fn start(self) -> Start {
        Start::Boolean(self)
    }
    fn to_f64(&self) -> f64 {
        if *self {
            1.0
        } else {
            0.0
        }
    }
    fn from_f64(x: f64) -> Option<bool> {
        Some(x != 0.0)
    }
    fn slot<D>(binding: &Binding<D>) -> Option<&Slot<D, bool>> {
        match binding {
            Binding::Boolean(s) => Some(s),
            _ => None,
        }
    }
    fn bind<D>(slot: Slot<D, bool>) -> Binding<D> {
        Binding::Boolean(slot)
    }
}
