//! Why a set ([`SetError`]) or a restored model state ([`RestoreError`]) was refused: each
//! message names the variable (or field) and the value.

use crate::variables::VarType;

/// Why [`Table::set`](super::Table::set) (and so `fmi2Set*`) refused a value. The message
/// ([`Display`](std::fmt::Display)) names the variable and the value.
#[derive(Debug, Clone, PartialEq)]
pub enum SetError {
    /// No variable has this value reference.
    UnknownReference(u32),
    /// The variable is not of the value's type.
    WrongType {
        /// The variable's name.
        name: String,
        /// The type of the value given.
        expected: VarType,
    },
    /// The variable is computed by the model: it holds no value of its own.
    Computed {
        /// The variable's name.
        name: String,
    },
    /// The value breaks the variable's range (`min`/`max`, finite) or its extra rule.
    Refused {
        /// The variable's name.
        name: String,
        /// The refused value, as text.
        value: String,
        /// The rule it breaks ("below its minimum 0").
        why: String,
    },
}

impl std::fmt::Display for SetError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SetError::UnknownReference(vr) => write!(f, "unknown value reference {vr}"),
            SetError::WrongType { name, expected } => write!(f, "{name} is not a {expected:?} variable"),
            SetError::Computed { name } => write!(f, "{name} is computed by the model and cannot be set"),
            SetError::Refused { name, value, why } => write!(f, "{name} = {value} refused: {why}; nothing was set"),
        }
    }
}

impl std::error::Error for SetError {}

/// Why [`Table::deserialize`](super::Table::deserialize) refused a model state.
#[derive(Debug, Clone, PartialEq)]
pub enum RestoreError {
    /// The state has the wrong length for this table.
    Length {
        /// The bytes given.
        got: usize,
        /// The bytes of a state of this table.
        expected: usize,
    },
    /// An internal Real that is not finite.
    NotFinite {
        /// The internal field's name.
        name: String,
        /// Its value in the state.
        value: f64,
    },
    /// A number that is not a value of the variable's (or field's) type.
    NotOfType {
        /// The variable's or field's name.
        name: String,
        /// The number in the state.
        value: f64,
        /// The type it should have.
        expected: VarType,
    },
    /// A String whose encoding is not one: its length beyond the end of the state, or
    /// bytes that are not UTF-8.
    BadString {
        /// The variable's or field's name.
        name: String,
        /// What is wrong ("its length is 4294967296 bytes, but only 12 are left").
        why: String,
    },
    /// A stored value refused as a set would refuse it.
    Refused(SetError),
}

impl std::fmt::Display for RestoreError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RestoreError::Length { got, expected } => write!(f, "the model state has {got} bytes, expected {expected}"),
            RestoreError::NotFinite { name, value } => write!(f, "{name} = {value} is not finite"),
            RestoreError::NotOfType { name, value, expected } => {
                let article = if *expected == VarType::Integer { "an" } else { "a" };
                // A corrupt state holds any bit pattern: a huge number in scientific notation,
                // not its 300 digits.
                if value.abs() >= 1e16 {
                    write!(f, "{name}: {value:e} is not {article} {expected:?}")
                } else {
                    write!(f, "{name}: {value} is not {article} {expected:?}")
                }
            }
            RestoreError::BadString { name, why } => write!(f, "{name}: not a String in the state: {why}"),
            RestoreError::Refused(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for RestoreError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RestoreError::Refused(e) => Some(e),
            _ => None,
        }
    }
}

impl From<SetError> for RestoreError {
    fn from(e: SetError) -> Self {
        RestoreError::Refused(e)
    }
}
