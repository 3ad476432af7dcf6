//! The one trait of the Rust types of FMI variables ([`Scalar`]: `f64` Real, `i32` Integer,
//! `bool` Boolean, `String` String): everything the layer does by type, in one impl per type.
//! Its start value, its checks on a set, its encoding in an FMU state and its variant of a
//! table row's [`Binding`].
//!
//! How `fmi2Get*`/`fmi2Set*` pass a value differs by kind: the three numeric types by value
//! in C arrays ([`ByValue`]: their C type), a String as a pointer to its NUL-terminated
//! UTF-8 text, copied in on a set and kept by the instance for a get (`Instance::get_strings`).
//!
//! FMU-state encoding: 8 bytes for a numeric value (an exactly representable f64, as the
//! layout had before Strings, so the states of a model without Strings are the same bits);
//! a String is its length in bytes (u64, little-endian) and its UTF-8 bytes.

use std::fmt::Display;

use crate::table::{Binding, RestoreError, Slot};
use crate::types::{fmi2Boolean, fmi2Integer, fmi2Real};
use crate::variables::{Start, VarType, Variable};

/// A Rust type of FMI variables.
pub trait Scalar: Clone + PartialEq + Display + Send + Sync + 'static {
    /// Its FMI base type.
    const TYPE: VarType;
    /// As the `start` attribute of the modelDescription.
    fn start(self) -> Start;
    /// The checks of a set that the variable's metadata implies (for a Real: finite, within
    /// `min`/`max`; for a String: no NUL character, which C cannot pass); `Err` says the
    /// rule broken ("below its minimum 0 N").
    fn check_range(&self, _variable: &Variable) -> Result<(), String> {
        Ok(())
    }
    /// The value as a refusal shows it (`Display`; a String quoted, with its line breaks
    /// escaped, and cut after 60 characters: a program text is long).
    fn shown(&self) -> String {
        self.to_string()
    }
    /// `Some(x)` for a value no state may hold (a Real `x` that is not finite), checked
    /// when an internal field is restored.
    fn non_finite(&self) -> Option<f64> {
        None
    }
    /// Append this value's FMU-state encoding (see the module docs).
    fn encode(&self, out: &mut Vec<u8>);
    /// The length of the encoding that begins `bytes` (the rest of a state); `Err` says
    /// why no value of this type begins there (a String's length beyond the end).
    fn encoded_len(_bytes: &[u8]) -> Result<usize, String> {
        Ok(8)
    }
    /// The value of an encoding of exactly [`Scalar::encoded_len`] bytes; the error names
    /// `name` (the variable or internal field).
    fn decode(name: &str, bytes: &[u8]) -> Result<Self, RestoreError>;
    /// A binding's slot of this type (`None`: the variable has another type).
    fn slot<D>(binding: &Binding<D>) -> Option<&Slot<D, Self>>;
    /// The binding of a slot of this type.
    fn bind<D>(slot: Slot<D, Self>) -> Binding<D>;
}

/// The types `fmi2Get*`/`fmi2Set*` pass by value in C arrays: Real, Integer, Boolean.
pub trait ByValue: Scalar + Copy {
    /// The C type of its value arrays.
    type C: Copy;
    fn from_c(c: Self::C) -> Self;
    fn to_c(self) -> Self::C;
}

/// How many characters of a String a refusal shows.
const SHOWN_CHARS: usize = 60;

/// The 8 bytes of a numeric value as the f64 they encode.
fn number(bytes: &[u8]) -> f64 {
    f64::from_le_bytes(bytes.try_into().expect("a numeric value is 8 bytes"))
}

/// `x` is not a value of `T` (`name` is the variable or field).
fn not_of_type<T: Scalar>(name: &str, x: f64) -> RestoreError {
    RestoreError::NotOfType { name: name.to_string(), value: x, expected: T::TYPE }
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Real;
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
    fn non_finite(&self) -> Option<f64> {
        (!self.is_finite()).then_some(*self)
    }
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
    fn decode(_: &str, bytes: &[u8]) -> Result<f64, RestoreError> {
        Ok(number(bytes))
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

impl ByValue for f64 {
    type C = fmi2Real;
    fn from_c(c: f64) -> f64 {
        c
    }
    fn to_c(self) -> f64 {
        self
    }
}

impl Scalar for i32 {
    const TYPE: VarType = VarType::Integer;
    fn start(self) -> Start {
        Start::Integer(self)
    }
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&f64::from(*self).to_le_bytes());
    }
    fn decode(name: &str, bytes: &[u8]) -> Result<i32, RestoreError> {
        let x = number(bytes);
        let n = x as i32;
        if f64::from(n) == x {
            Ok(n)
        } else {
            Err(not_of_type::<i32>(name, x))
        }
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

impl ByValue for i32 {
    type C = fmi2Integer;
    fn from_c(c: i32) -> i32 {
        c
    }
    fn to_c(self) -> i32 {
        self
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    fn start(self) -> Start {
        Start::Boolean(self)
    }
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&if *self { 1.0f64 } else { 0.0 }.to_le_bytes());
    }
    fn decode(_: &str, bytes: &[u8]) -> Result<bool, RestoreError> {
        Ok(number(bytes) != 0.0)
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

impl ByValue for bool {
    type C = fmi2Boolean;
    fn from_c(c: fmi2Boolean) -> bool {
        c != 0
    }
    fn to_c(self) -> fmi2Boolean {
        self as fmi2Boolean
    }
}

impl Scalar for String {
    const TYPE: VarType = VarType::String;
    fn start(self) -> Start {
        Start::String(self)
    }
    fn check_range(&self, _: &Variable) -> Result<(), String> {
        match self.find('\0') {
            Some(at) => Err(format!("contains a NUL character (at byte {at}), which a C string cannot hold")),
            None => Ok(()),
        }
    }
    fn shown(&self) -> String {
        match self.char_indices().nth(SHOWN_CHARS) {
            None => format!("{self:?}"),
            Some((cut, _)) => format!("{:?}... ({} bytes)", &self[..cut], self.len()),
        }
    }
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&(self.len() as u64).to_le_bytes());
        out.extend_from_slice(self.as_bytes());
    }
    fn encoded_len(bytes: &[u8]) -> Result<usize, String> {
        let Some(prefix) = bytes.get(..8) else {
            return Err(format!("its length (8 bytes) is cut off: {} bytes are left", bytes.len()));
        };
        let n = u64::from_le_bytes(prefix.try_into().expect("8 bytes"));
        let left = bytes.len() - 8;
        match usize::try_from(n) {
            Ok(n) if n <= left => Ok(8 + n),
            _ => Err(format!("its length is {n} bytes, but only {left} are left in the state")),
        }
    }
    fn decode(name: &str, bytes: &[u8]) -> Result<String, RestoreError> {
        String::from_utf8(bytes[8..].to_vec()).map_err(|e| RestoreError::BadString {
            name: name.to_string(),
            why: format!("not UTF-8 ({})", e.utf8_error()),
        })
    }
    fn slot<D>(binding: &Binding<D>) -> Option<&Slot<D, String>> {
        match binding {
            Binding::String(s) => Some(s),
            _ => None,
        }
    }
    fn bind<D>(slot: Slot<D, String>) -> Binding<D> {
        Binding::String(slot)
    }
}
