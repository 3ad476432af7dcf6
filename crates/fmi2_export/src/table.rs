//! The variable table of a model: every FMI variable declared once, with its metadata
//! ([`Variable`]: what the modelDescription, the GUID and the documentation say) and its
//! binding (where its value lives in the model data `D`).
//!
//! From the table alone come `fmi2Get*`/`fmi2Set*` for every type (with the range checks and
//! refusal messages), the modelDescription, and the FMU state: a state is the value of every
//! stored variable plus the model's internal fields declared here with [`Table::internal`].
//!
//! A declaration is a builder, finished by its binding:
//!
//! ```
//! use fmi2_export::table::{Phase, Table};
//! use fmi2_export::{axis_place, place};
//!
//! #[derive(Clone, Default)]
//! struct Spring {
//!     force: f64,
//!     stiffness: [f64; 6],
//!     position: [f64; 6],
//! }
//!
//! let mut t = Table::<Spring>::new();
//! t.input("force", 1).start(0.0).description("applied force").stored(place!(|m: Spring| m.force));
//! t.parameter("spring[{i}].stiffness", 10)
//!     .axes(6)
//!     .min(0.0)
//!     .start(100.0)
//!     .description("stiffness of spring {i}")
//!     .stored_axis(axis_place!(|m: Spring, i| m.stiffness[i]));
//! t.output("spring[{i}].position", 20)
//!     .axes(6)
//!     .description("position of spring {i}")
//!     .computed_axis(|m: &Spring, i| m.position[i]);
//! assert_eq!(t.variables().len(), 13);
//!
//! let mut m = Spring::default();
//! t.set(&mut m, 13, 250.0, Phase::BeforeInitialization).unwrap(); // spring[3].stiffness
//! assert_eq!(m.stiffness[2], 250.0);
//! let e = t.set(&mut m, 13, -1.0, Phase::BeforeInitialization).unwrap_err().to_string();
//! assert_eq!(e, "spring[3].stiffness = -1 refused: below its minimum 0; nothing was set");
//! ```
//!
//! Serialization order (the FMU-state layout): the stored values of the parameters, then the
//! start values of outputs, then the inputs, each group in declaration order; then the internal
//! fields in declaration order. Every value is 8 bytes (Reals as they are, Integers and Booleans
//! as an exactly representable f64). Reordering declarations within a group changes the layout:
//! bump the model's `STATE_FORMAT_VERSION` then.

use std::sync::Arc;

use crate::variables::{Causality, Initial, Start, Unit, VarType, Variability, Variable};

/// Reads a value from the model data.
type Reader<D, T> = Arc<dyn Fn(&D) -> T + Send + Sync>;
/// The place of a value in the model data.
type Writer<D, T> = Arc<dyn Fn(&mut D) -> &mut T + Send + Sync>;
/// An extra rule a value must satisfy; `Err` says the rule ("must be > 0 Hz").
type Rule<T> = Arc<dyn Fn(T) -> Result<(), String> + Send + Sync>;

/// A value the model holds as set: read and written in place. Made with [`place!`](crate::place!) (or
/// [`crate::axis_place!`] for blocks), which writes the path once for both closures.
pub struct Place<D, T> {
    read: Reader<D, T>,
    write: Writer<D, T>,
}

impl<D, T> Clone for Place<D, T> {
    fn clone(&self) -> Self {
        Place { read: Arc::clone(&self.read), write: Arc::clone(&self.write) }
    }
}

impl<D, T> Place<D, T> {
    /// `read` and `write` must reach the same value (use [`place!`](crate::place!)).
    pub fn new(
        read: impl Fn(&D) -> T + Send + Sync + 'static,
        write: impl Fn(&mut D) -> &mut T + Send + Sync + 'static,
    ) -> Self {
        Place { read: Arc::new(read), write: Arc::new(write) }
    }
}

/// A block's places: `read(data, i)` and `write(data, i)` for `i = 0..n`.
pub struct AxisPlace<D, T> {
    read: AxisReader<D, T>,
    write: AxisWriter<D, T>,
}

type AxisReader<D, T> = Arc<dyn Fn(&D, usize) -> T + Send + Sync>;
type AxisWriter<D, T> = Arc<dyn Fn(&mut D, usize) -> &mut T + Send + Sync>;

impl<D: 'static, T: 'static> AxisPlace<D, T> {
    /// `read` and `write` must reach the same value (use [`crate::axis_place!`]).
    pub fn new(
        read: impl Fn(&D, usize) -> T + Send + Sync + 'static,
        write: impl Fn(&mut D, usize) -> &mut T + Send + Sync + 'static,
    ) -> Self {
        AxisPlace { read: Arc::new(read), write: Arc::new(write) }
    }

    fn at(&self, i: usize) -> Place<D, T> {
        let (read, write) = (Arc::clone(&self.read), Arc::clone(&self.write));
        Place { read: Arc::new(move |d: &D| read(d, i)), write: Arc::new(move |d: &mut D| write(d, i)) }
    }
}

/// A [`Place`] from one path: `place!(|m: Model| m.inputs.torque)` reads `m.inputs.torque`
/// and writes `&mut m.inputs.torque`.
#[macro_export]
macro_rules! place {
    (|$m:ident : $model:ty| $($path:tt)+) => {
        $crate::table::Place::new(move |$m: &$model| $($path)+, move |$m: &mut $model| &mut $($path)+)
    };
}

/// An [`AxisPlace`] from one path: `axis_place!(|m: Model, i| m.inputs.torque[i])`.
#[macro_export]
macro_rules! axis_place {
    (|$m:ident : $model:ty, $i:ident| $($path:tt)+) => {
        $crate::table::AxisPlace::new(
            move |$m: &$model, $i: usize| $($path)+,
            move |$m: &mut $model, $i: usize| &mut $($path)+,
        )
    };
}
/// Where a variable's value comes from.
enum Source<D, T> {
    /// Computed by the model: read only (outputs, calculated parameters, the time).
    Computed(Reader<D, T>),
    /// Held as set (parameters, inputs): saved in FMU states.
    Stored(Place<D, T>),
    /// An output with `initial="exact"`: until initialization ends it reads and writes its
    /// start value; afterwards it reads the computed value.
    OutputWithStart { value: Reader<D, T>, start: Place<D, T> },
}

/// A binding of one FMI base type: where the value lives, plus an extra rule for sets.
struct Slot<D, T> {
    source: Source<D, T>,
    rule: Option<Rule<T>>,
}

/// A variable's binding, by FMI base type.
enum Binding<D> {
    Real(Slot<D, f64>),
    Integer(Slot<D, i32>),
    Boolean(Slot<D, bool>),
}

/// One row of the table.
pub struct Declared<D> {
    pub variable: Variable,
    binding: Binding<D>,
    /// Appended to the refusal of a set this variable does not allow: what to set instead.
    pub not_settable_hint: Option<String>,
}

/// A field of the model's own state that no variable stores (integrated state, time, flags):
/// saved in FMU states after the variables.
pub struct Internal<D> {
    name: String,
    kind: InternalKind<D>,
}

enum InternalKind<D> {
    Real(Place<D, f64>),
    Integer(Place<D, i32>),
    Flag(Place<D, bool>),
}

/// Every variable of a model, and its internal state fields.
pub struct Table<D> {
    /// In declaration order (the FMU-state order within each group).
    rows: Vec<Declared<D>>,
    /// The row of each value reference.
    by_vr: VrIndex,
    internal: Vec<Internal<D>>,
}

/// Where the row of each value reference is. Every value of every `fmi2Get*`/`fmi2Set*`
/// is looked up, so a lookup is one load for the value references below
/// [`VrIndex::DENSE`]: a binary search over the robot's 250 rows was a dependent chain of
/// eight loads, about as long as reading the value it found. Value references from
/// `DENSE` on (allowed, but no model here uses them) are found by binary search.
#[derive(Default)]
struct VrIndex {
    /// `dense[vr]`: the row of `vr`, or [`VrIndex::NONE`].
    dense: Vec<u32>,
    /// `(vr, row)` of the value references from `DENSE` on, sorted by value reference.
    sparse: Vec<(u32, usize)>,
}

impl VrIndex {
    const DENSE: u32 = 1 << 16;
    const NONE: u32 = u32::MAX;

    fn get(&self, vr: u32) -> Option<usize> {
        if vr < Self::DENSE {
            self.dense.get(vr as usize).filter(|&&k| k != Self::NONE).map(|&k| k as usize)
        } else {
            self.sparse.binary_search_by_key(&vr, |&(v, _)| v).ok().map(|i| self.sparse[i].1)
        }
    }

    /// `vr` is at `row`; `Err` with the row that has it already.
    fn insert(&mut self, vr: u32, row: usize) -> Result<(), usize> {
        if let Some(k) = self.get(vr) {
            return Err(k);
        }
        if vr < Self::DENSE {
            let at = vr as usize;
            if self.dense.len() <= at {
                self.dense.resize(at + 1, Self::NONE);
            }
            self.dense[at] = u32::try_from(row).expect("fewer than 2^32 rows");
        } else {
            let at = self.sparse.partition_point(|&(v, _)| v < vr);
            self.sparse.insert(at, (vr, row));
        }
        Ok(())
    }

    /// The rows by value reference.
    fn rows(&self) -> impl Iterator<Item = usize> + '_ {
        let dense = self.dense.iter().filter(|&&k| k != Self::NONE).map(|&k| k as usize);
        dense.chain(self.sparse.iter().map(|&(_, k)| k))
    }
}

impl<D: 'static> Default for Table<D> {
    fn default() -> Self {
        Table::new()
    }
}

/// Why [`Table::set`] (and so `fmi2Set*`) refused a value. The message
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

/// Why [`Table::deserialize`] refused a model state.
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

/// The Rust types of the three FMI base types.
pub trait Kind: Copy + PartialEq + std::fmt::Display + Send + Sync + 'static {
    const TYPE: VarType;
    fn start(self) -> Start;
    /// This value as an exactly representable f64 (FMU-state encoding).
    fn to_f64(self) -> f64;
    /// The inverse of [`Kind::to_f64`]; `None` when `x` is not a value of this type.
    fn from_f64(x: f64) -> Option<Self>;
}

impl Kind for f64 {
    const TYPE: VarType = VarType::Real;
    fn start(self) -> Start {
        Start::Real(self)
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn from_f64(x: f64) -> Option<f64> {
        Some(x)
    }
}

impl Kind for i32 {
    const TYPE: VarType = VarType::Integer;
    fn start(self) -> Start {
        Start::Integer(self)
    }
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    fn from_f64(x: f64) -> Option<i32> {
        let n = x as i32;
        (f64::from(n) == x).then_some(n)
    }
}

impl Kind for bool {
    const TYPE: VarType = VarType::Boolean;
    fn start(self) -> Start {
        Start::Boolean(self)
    }
    fn to_f64(self) -> f64 {
        if self {
            1.0
        } else {
            0.0
        }
    }
    fn from_f64(x: f64) -> Option<bool> {
        Some(x != 0.0)
    }
}

/// The typed slot of a binding, for generic get/set.
trait SlotOf<D>: Kind {
    fn slot(b: &Binding<D>) -> Option<&Slot<D, Self>>;
    fn binding(s: Slot<D, Self>) -> Binding<D>;
    fn rule(r: AnyRule) -> Option<Rule<Self>>;
}

macro_rules! slot_of {
    ($t:ty, $variant:ident, $rule:pat => $r:expr) => {
        impl<D> SlotOf<D> for $t {
            fn slot(b: &Binding<D>) -> Option<&Slot<D, $t>> {
                match b {
                    Binding::$variant(s) => Some(s),
                    _ => None,
                }
            }
            fn binding(s: Slot<D, $t>) -> Binding<D> {
                Binding::$variant(s)
            }
            #[allow(unreachable_patterns)]
            fn rule(r: AnyRule) -> Option<Rule<$t>> {
                match r {
                    $rule => $r,
                    _ => None,
                }
            }
        }
    };
}
slot_of!(f64, Real, AnyRule::Real(r) => Some(r));
slot_of!(i32, Integer, AnyRule::Integer(r) => Some(r));
slot_of!(bool, Boolean, _ => None);

/// What a get or set refers to besides the value reference: whether initialization has
/// ended (outputs with a start value read their start value until then).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated or InitializationMode.
    BeforeInitialization,
    /// After `fmi2ExitInitializationMode`.
    Initialized,
}

impl<D: 'static> Table<D> {
    pub fn new() -> Self {
        Table { rows: Vec::new(), by_vr: VrIndex::default(), internal: Vec::new() }
    }

    /// A variable of any causality (the shorthands below name the common ones).
    pub fn declare(&mut self, name: &str, vr: u32, causality: Causality, variability: Variability) -> Builder<'_, D> {
        Builder {
            table: self,
            name: name.to_owned(),
            vr,
            axes: None,
            causality,
            variability,
            initial: None,
            unit: None,
            description: Description::Text(String::new()),
            start: None,
            starts: None,
            dependencies: Dependencies::None,
            initial_dependencies: None,
            state_dependencies: Dependencies::None,
            derivative_of: None,
            nominal: None,
            min: None,
            max: None,
            rule: None,
            not_settable_hint: None,
        }
    }

    /// `causality="input"`, continuous.
    pub fn input(&mut self, name: &str, vr: u32) -> Builder<'_, D> {
        self.declare(name, vr, Causality::Input, Variability::Continuous)
    }

    /// `causality="output"`, continuous, `initial="calculated"`.
    pub fn output(&mut self, name: &str, vr: u32) -> Builder<'_, D> {
        self.declare(name, vr, Causality::Output, Variability::Continuous).initial(Initial::Calculated)
    }

    /// `causality="parameter"`, fixed.
    pub fn parameter(&mut self, name: &str, vr: u32) -> Builder<'_, D> {
        self.declare(name, vr, Causality::Parameter, Variability::Fixed)
    }

    /// `causality="calculatedParameter"`, fixed, `initial="calculated"`.
    pub fn calculated_parameter(&mut self, name: &str, vr: u32) -> Builder<'_, D> {
        self.declare(name, vr, Causality::CalculatedParameter, Variability::Fixed).initial(Initial::Calculated)
    }

    /// `causality="independent"`: the time.
    pub fn independent(&mut self, name: &str, vr: u32) -> Builder<'_, D> {
        self.declare(name, vr, Causality::Independent, Variability::Continuous)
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

    fn push(&mut self, variable: Variable, binding: Binding<D>, not_settable_hint: Option<String>) {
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

    /// The value of `vr` as type `T` (`None`: no such variable of that type). For Rust
    /// callers and tests; the FMI layer goes through [`GetSet`] with its own checks.
    pub fn get<T: GetSet<D>>(&self, data: &D, vr: u32, phase: Phase) -> Option<T> {
        self.lookup(vr).and_then(|row| T::get(row, data, phase))
    }

    /// Check and write `value` to `vr` as `fmi2Set*` would, without the FMI state rules
    /// (which causality may be set when) and without [`crate::FmuModel::values_changed`].
    pub fn set<T: GetSet<D>>(&self, data: &mut D, vr: u32, value: T, phase: Phase) -> Result<(), SetError> {
        let row = self.lookup(vr).ok_or(SetError::UnknownReference(vr))?;
        T::check(row, value)?;
        T::write(row, data, phase, value)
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
            let x = match &field.kind {
                InternalKind::Real(p) => (p.read)(data),
                InternalKind::Integer(p) => (p.read)(data).to_f64(),
                InternalKind::Flag(p) => (p.read)(data).to_f64(),
            };
            out.extend_from_slice(&x.to_le_bytes());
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
            match &field.kind {
                InternalKind::Real(_) if !x.is_finite() => {
                    return Err(RestoreError::NotFinite { name: field.name.clone(), value: x });
                }
                InternalKind::Real(p) => *(p.write)(data) = x,
                InternalKind::Integer(p) => *(p.write)(data) = from_f64(&field.name, x)?,
                InternalKind::Flag(p) => *(p.write)(data) = from_f64(&field.name, x)?,
            }
        }
        Ok(())
    }
}

/// `x` as a value of `T`, or the error naming `name`.
fn from_f64<T: Kind>(name: &str, x: f64) -> Result<T, RestoreError> {
    T::from_f64(x).ok_or_else(|| RestoreError::NotOfType { name: name.to_string(), value: x, expected: T::TYPE })
}

const AXES: usize = 6;

impl<D> Binding<D> {
    fn is_stored(&self) -> bool {
        fn stored<D, T>(s: &Slot<D, T>) -> bool {
            !matches!(s.source, Source::Computed(_))
        }
        match self {
            Binding::Real(s) => stored(s),
            Binding::Integer(s) => stored(s),
            Binding::Boolean(s) => stored(s),
        }
    }

    fn stored_f64(&self, data: &D) -> f64 {
        fn value<D, T: Kind>(s: &Slot<D, T>, data: &D) -> f64 {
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
        fn restore<D, T: Kind>(s: &Slot<D, T>, v: &Variable, data: &mut D, x: f64) -> Result<(), RestoreError> {
            let value = from_f64(&v.name, x)?;
            s.check(v, value)?;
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
}

impl<D, T: Kind> Slot<D, T> {
    /// The checks of a set: finite and within `min`/`max` (Reals), then the extra rule.
    /// The message names the variable and the value and says that nothing changed.
    fn check(&self, v: &Variable, value: T) -> Result<(), SetError> {
        // Nothing is formatted unless the value is refused: sets are in the step loop.
        let refused = |why: String| Err(SetError::Refused { name: v.name.clone(), value: value.to_string(), why });
        let unit = || v.unit.map(|u| format!(" {}", u.name)).unwrap_or_default();
        if let Some(x) = real_value(value) {
            if !x.is_finite() {
                return refused("not finite".into());
            }
            if let Some(min) = v.min.filter(|&min| x < min) {
                return refused(format!("below its minimum {min}{}", unit()));
            }
            if let Some(max) = v.max.filter(|&max| x > max) {
                return refused(format!("above its maximum {max}{}", unit()));
            }
        }
        match &self.rule {
            Some(rule) => rule(value).or_else(refused),
            None => Ok(()),
        }
    }
}

/// `Some(x)` for a Real value.
fn real_value<T: Kind>(value: T) -> Option<f64> {
    (T::TYPE == VarType::Real).then(|| value.to_f64())
}

/// Generic get and set over the three base types (implemented for f64, i32, bool).
pub trait GetSet<D>: Kind {
    /// The value (`None` if the row is not of this type).
    fn get(row: &Declared<D>, data: &D, phase: Phase) -> Option<Self>;
    /// Check `value` for the row as a set would, without writing it.
    fn check(row: &Declared<D>, value: Self) -> Result<(), SetError>;
    /// Write a checked value; `Err` if the variable holds no value of its own.
    fn write(row: &Declared<D>, data: &mut D, phase: Phase, value: Self) -> Result<(), SetError>;
}

impl<D, T: SlotOf<D>> GetSet<D> for T {
    fn get(row: &Declared<D>, data: &D, phase: Phase) -> Option<T> {
        let slot = T::slot(&row.binding)?;
        Some(match &slot.source {
            Source::Computed(read) => read(data),
            Source::Stored(p) => (p.read)(data),
            Source::OutputWithStart { start, .. } if phase == Phase::BeforeInitialization => (start.read)(data),
            Source::OutputWithStart { value, .. } => value(data),
        })
    }

    fn check(row: &Declared<D>, value: T) -> Result<(), SetError> {
        let slot = slot_of_type::<D, T>(row)?;
        slot.check(&row.variable, value)
    }

    fn write(row: &Declared<D>, data: &mut D, phase: Phase, value: T) -> Result<(), SetError> {
        let slot = slot_of_type::<D, T>(row)?;
        match &slot.source {
            Source::Stored(p) => *(p.write)(data) = value,
            Source::OutputWithStart { start, .. } if phase == Phase::BeforeInitialization => {
                *(start.write)(data) = value
            }
            _ => return Err(SetError::Computed { name: row.variable.name.clone() }),
        }
        Ok(())
    }
}

/// The row's slot of type `T`, or the error naming the variable.
fn slot_of_type<D, T: SlotOf<D>>(row: &Declared<D>) -> Result<&Slot<D, T>, SetError> {
    T::slot(&row.binding).ok_or_else(|| SetError::WrongType { name: row.variable.name.clone(), expected: T::TYPE })
}

/// How the description of a declaration is made.
enum Description {
    /// `{i}` is replaced by the axis number.
    Text(String),
    /// Per axis (1-based).
    PerAxis(Arc<dyn Fn(u32) -> String>),
}

/// Dependencies of an output or derivative: on inputs (feed-through) or on states.
enum Dependencies {
    None,
    All(Vec<u32>),
    /// Per axis (1-based).
    PerAxis(Arc<dyn Fn(u32) -> Vec<u32>>),
}

/// A declaration being written; finished by one of its binding methods.
#[must_use = "a declaration is added to the table by its binding method (stored, computed, ...)"]
pub struct Builder<'t, D> {
    table: &'t mut Table<D>,
    name: String,
    vr: u32,
    /// `Some(n)`: a block of `n` variables, `name` and description with `{i}` = 1..n,
    /// value references `vr + 1 ..= vr + n`.
    axes: Option<u32>,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    unit: Option<Unit>,
    description: Description,
    start: Option<Start>,
    starts: Option<Box<dyn Fn(usize) -> f64>>,
    dependencies: Dependencies,
    /// Per axis (1-based): the Knowns of Initialization Mode an initial unknown depends on.
    initial_dependencies: Option<Arc<dyn Fn(u32) -> Vec<u32>>>,
    state_dependencies: Dependencies,
    /// The state's value reference (a block: of its first axis, `vr + i` for axis `i`).
    derivative_of: Option<u32>,
    nominal: Option<f64>,
    min: Option<f64>,
    max: Option<f64>,
    rule: Option<AnyRule>,
    not_settable_hint: Option<String>,
}

// `SlotOf` is private on purpose (a sealed trait): the binding methods take f64, i32 or
// bool, and no other type can implement it.
#[allow(private_bounds)]
impl<'t, D: 'static> Builder<'t, D> {
    /// A block of `n` variables: `{i}` in the name and description is 1..n, the value
    /// references are `vr + i`, and the binding methods with `_axis` get `i - 1`.
    pub fn axes(mut self, n: u32) -> Self {
        self.axes = Some(n);
        self
    }
    pub fn variability(mut self, variability: Variability) -> Self {
        self.variability = variability;
        self
    }
    pub fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }
    pub fn unit(mut self, unit: Unit) -> Self {
        self.unit = Some(unit);
        self
    }
    /// An optional unit (`None`: dimensionless).
    pub fn unit_opt(mut self, unit: Option<Unit>) -> Self {
        self.unit = unit;
        self
    }
    /// The description; `{i}` is the axis number in a block.
    pub fn description(mut self, text: impl Into<String>) -> Self {
        self.description = Description::Text(text.into());
        self
    }
    /// The description of axis `i` (1-based) of a block.
    pub fn description_per_axis(mut self, text: impl Fn(u32) -> String + 'static) -> Self {
        self.description = Description::PerAxis(Arc::new(text));
        self
    }
    /// The start value (also `initial="exact"` for an output).
    pub fn start<T: Kind>(mut self, value: T) -> Self {
        self.start = Some(value.start());
        self
    }
    /// Real start values per axis (`values(i)`, `i = 0..n`).
    pub fn start_per_axis(mut self, values: impl Fn(usize) -> f64 + 'static) -> Self {
        self.starts = Some(Box::new(values));
        self
    }
    /// An extra rule for sets of a Real, e.g. `|hz| if hz > 0.0 { Ok(()) } else { Err("must be > 0 Hz".into()) }`.
    pub fn rule(mut self, rule: impl Fn(f64) -> Result<(), String> + Send + Sync + 'static) -> Self {
        self.rule = Some(AnyRule::Real(Arc::new(rule)));
        self
    }
    /// An extra rule for sets of an Integer.
    pub fn integer_rule(mut self, rule: impl Fn(i32) -> Result<(), String> + Send + Sync + 'static) -> Self {
        self.rule = Some(AnyRule::Integer(Arc::new(rule)));
        self
    }
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub fn min_opt(mut self, min: Option<f64>) -> Self {
        self.min = min;
        self
    }
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// The inputs this output depends on directly (feed-through).
    pub fn depends_on(mut self, inputs: Vec<u32>) -> Self {
        self.dependencies = Dependencies::All(inputs);
        self
    }
    /// The inputs output `i` (1-based) of a block depends on directly.
    pub fn depends_on_per_axis(mut self, inputs: impl Fn(u32) -> Vec<u32> + 'static) -> Self {
        self.dependencies = Dependencies::PerAxis(Arc::new(inputs));
        self
    }
    /// The Knowns of Initialization Mode (parameters, inputs) that output `i` (1-based) of a
    /// block depends on at the start: its InitialUnknowns dependencies. Without it the
    /// output is taken to depend on all of them.
    pub fn initial_depends_on_per_axis(mut self, knowns: impl Fn(u32) -> Vec<u32> + 'static) -> Self {
        self.initial_dependencies = Some(Arc::new(knowns));
        self
    }

    /// Model exchange: the continuous states this output or derivative depends on directly.
    pub fn depends_on_states(mut self, states: Vec<u32>) -> Self {
        self.state_dependencies = Dependencies::All(states);
        self
    }
    /// The continuous states output `i` (1-based) of a block depends on directly.
    pub fn depends_on_states_per_axis(mut self, states: impl Fn(u32) -> Vec<u32> + 'static) -> Self {
        self.state_dependencies = Dependencies::PerAxis(Arc::new(states));
        self
    }
    /// Model exchange: this variable is the time derivative of the continuous state `state`
    /// (value reference). In a block, axis `i` is the derivative of state `state + i`: pass
    /// the state block's base.
    pub fn derivative_of(mut self, state: u32) -> Self {
        self.derivative_of = Some(state);
        self
    }
    /// What a master should set instead, appended to the refusal of a set that this
    /// variable does not allow (`{i}` is the axis): for a variable that users are likely
    /// to mistake for a settable one.
    pub fn not_settable_hint(mut self, hint: &str) -> Self {
        self.not_settable_hint = Some(hint.to_owned());
        self
    }
    /// The `nominal` attribute (a Real's scale; a continuous state's error weight).
    pub fn nominal(mut self, nominal: f64) -> Self {
        self.nominal = Some(nominal);
        self
    }

    /// Held as set (parameters, inputs).
    pub fn stored<T: SlotOf<D>>(self, place: Place<D, T>) {
        self.finish(move |_| Source::Stored(place.clone()));
    }
    /// A block held as set.
    pub fn stored_axis<T: SlotOf<D>>(self, place: AxisPlace<D, T>) {
        self.finish(move |i| Source::Stored(place.at(i)));
    }
    /// Computed by the model.
    pub fn computed<T: SlotOf<D>>(self, read: impl Fn(&D) -> T + Send + Sync + 'static) {
        let read: Reader<D, T> = Arc::new(read);
        self.finish(move |_| Source::Computed(Arc::clone(&read)));
    }
    /// A computed block: `read(data, i)` for `i = 0..n`.
    pub fn computed_axis<T: SlotOf<D>>(self, read: impl Fn(&D, usize) -> T + Send + Sync + 'static) {
        let read = Arc::new(read);
        self.finish(move |i| {
            let read = Arc::clone(&read);
            Source::Computed(Arc::new(move |d: &D| read(d, i)))
        });
    }
    /// A computed output with `initial="exact"` whose start value is held at `start` until
    /// initialization ends (reads before then return it as set).
    pub fn computed_with_start<T: SlotOf<D>>(
        self,
        value: impl Fn(&D) -> T + Send + Sync + 'static,
        start: Place<D, T>,
    ) {
        let value: Reader<D, T> = Arc::new(value);
        self.finish(move |_| Source::OutputWithStart { value: Arc::clone(&value), start: start.clone() });
    }
    /// A computed block of outputs with `initial="exact"` whose start values are held at
    /// `start` until initialization ends (reads before then return them as set).
    pub fn computed_axis_with_start<T: SlotOf<D>>(
        self,
        value: impl Fn(&D, usize) -> T + Send + Sync + 'static,
        start: AxisPlace<D, T>,
    ) {
        let value = Arc::new(value);
        self.finish(move |i| {
            let value = Arc::clone(&value);
            Source::OutputWithStart { value: Arc::new(move |d: &D| value(d, i)), start: start.at(i) }
        });
    }

    fn finish<T: SlotOf<D>>(self, source: impl Fn(usize) -> Source<D, T>) {
        let Builder {
            table,
            name,
            vr,
            axes,
            causality,
            variability,
            initial,
            unit,
            description,
            start,
            starts,
            dependencies,
            initial_dependencies,
            state_dependencies,
            derivative_of,
            nominal,
            min,
            max,
            rule,
            not_settable_hint,
        } = self;
        if let Some(s) = start {
            assert_eq!(start_type(s), T::TYPE, "{name}: start value of another type than the binding");
        }
        let rule =
            rule.map(|r| T::rule(r).unwrap_or_else(|| panic!("{name}: a rule of another type than the binding")));
        let block = axes.is_some();
        for k in 0..axes.unwrap_or(1) {
            let i = k + 1;
            let expand = |s: &str| if block { s.replace("{i}", &i.to_string()) } else { s.to_owned() };
            let variable = Variable {
                name: expand(&name),
                value_reference: if block { vr + i } else { vr },
                var_type: T::TYPE,
                causality,
                variability,
                initial,
                unit,
                description: match &description {
                    Description::Text(t) => expand(t),
                    Description::PerAxis(f) => f(i),
                },
                start: starts.as_ref().map(|f| Start::Real(f(k as usize))).or(start),
                input_dependencies: match &dependencies {
                    Dependencies::None => Vec::new(),
                    Dependencies::All(v) => v.clone(),
                    Dependencies::PerAxis(f) => f(i),
                },
                initial_dependencies: initial_dependencies.as_ref().map(|f| f(i)),
                state_dependencies: match &state_dependencies {
                    Dependencies::None => Vec::new(),
                    Dependencies::All(v) => v.clone(),
                    Dependencies::PerAxis(f) => f(i),
                },
                derivative_of: derivative_of.map(|state| if block { state + i } else { state }),
                nominal,
                min,
                max,
            };
            let slot = Slot { source: source(k as usize), rule: rule.clone() };
            table.push(variable, T::binding(slot), not_settable_hint.as_deref().map(expand));
        }
    }
}

fn start_type(s: Start) -> VarType {
    match s {
        Start::Real(_) => VarType::Real,
        Start::Integer(_) => VarType::Integer,
        Start::Boolean(_) => VarType::Boolean,
    }
}

/// A rule of either type, until the binding says which.
enum AnyRule {
    Real(Rule<f64>),
    Integer(Rule<i32>),
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model as a user would grow it: `with_gain` adds one declaration, nothing else.
    #[derive(Clone, Debug, PartialEq, Default)]
    struct Model {
        torque: [f64; 6],
        mode: i32,
        enabled: bool,
        gain: f64,
        angle: f64,
        ticks: i32,
    }

    fn table(with_gain: bool) -> Table<Model> {
        let mut t = Table::new();
        t.parameter("mode", 1)
            .start(0)
            .integer_rule(|m| if m >= 0 { Ok(()) } else { Err("must be >= 0".into()) })
            .stored(place!(|m: Model| m.mode));
        t.parameter("enabled", 2).start(false).stored(place!(|m: Model| m.enabled));
        if with_gain {
            t.parameter("gain", 3).start(0.0).min(0.0).stored(place!(|m: Model| m.gain));
        }
        t.input("torque[{i}]", 10).axes(6).start(0.0).stored_axis(axis_place!(|m: Model, i| m.torque[i]));
        t.output("angle", 20).computed(|m: &Model| m.angle);
        t.internal("angle", place!(|m: Model| m.angle));
        t.internal_integer("ticks", place!(|m: Model| m.ticks));
        t
    }

    fn sample(t: &Table<Model>) -> Model {
        let mut m = Model::default();
        for (vr, x) in (11..=16).zip([1.0, -2.0, 3.5, 1e-300, -0.0, 7.0]) {
            t.set(&mut m, vr, x, Phase::Initialized).unwrap();
        }
        t.set(&mut m, 1, 3, Phase::BeforeInitialization).unwrap();
        t.set(&mut m, 2, true, Phase::BeforeInitialization).unwrap();
        if t.lookup(3).is_some() {
            t.set(&mut m, 3, 0.25, Phase::BeforeInitialization).unwrap();
        }
        m.angle = 0.125;
        m.ticks = 42;
        m
    }

    fn round_trip(t: &Table<Model>, m: &Model) -> Model {
        let mut bytes = Vec::new();
        t.serialize(m, &mut bytes);
        assert_eq!(bytes.len(), 8 * t.state_len());
        let mut back = Model::default();
        t.deserialize(&bytes, &mut back).unwrap();
        back
    }

    #[test]
    fn a_new_variable_is_serialized_and_restored_with_no_other_edit() {
        let (before, after) = (table(false), table(true));
        assert_eq!(after.state_len(), before.state_len() + 1);
        for t in [&before, &after] {
            let m = sample(t);
            assert_eq!(round_trip(t, &m), m);
        }
        assert_eq!(round_trip(&after, &sample(&after)).gain, 0.25);
    }

    #[test]
    fn a_state_is_checked_like_a_set() {
        let t = table(true);
        let mut bytes = Vec::new();
        t.serialize(&sample(&t), &mut bytes);
        bytes[0..8].copy_from_slice(&(-1.0f64).to_le_bytes()); // mode (Integer, >= 0), the first parameter
        let e = t.deserialize(&bytes, &mut Model::default()).unwrap_err().to_string();
        assert!(e.contains("mode = -1 refused: must be >= 0"), "{e}");
        bytes[0..8].copy_from_slice(&0.5f64.to_le_bytes());
        assert!(t
            .deserialize(&bytes, &mut Model::default())
            .unwrap_err()
            .to_string()
            .contains("mode: 0.5 is not an Integer"));
        // A corrupt state's huge number is shown in scientific notation, not in 301 digits.
        bytes[0..8].copy_from_slice(&(-5.486e300f64).to_le_bytes());
        let e = t.deserialize(&bytes, &mut Model::default()).unwrap_err().to_string();
        assert!(e.contains("mode: -5.486e300 is not an Integer"), "{e}");
        let e = t.deserialize(&bytes[..bytes.len() - 1], &mut Model::default()).unwrap_err().to_string();
        assert!(e.contains("expected"), "{e}");
    }

    #[test]
    fn sets_are_checked_and_computed_values_refused() {
        let t = table(true);
        let mut m = Model::default();
        let e = t.set(&mut m, 3, -1.0, Phase::BeforeInitialization).unwrap_err().to_string();
        assert_eq!(e, "gain = -1 refused: below its minimum 0; nothing was set");
        assert!(t
            .set(&mut m, 11, f64::NAN, Phase::Initialized)
            .unwrap_err()
            .to_string()
            .contains("torque[1] = NaN refused: not finite"));
        assert!(t.set(&mut m, 20, 1.0, Phase::Initialized).unwrap_err().to_string().contains("angle is computed"));
        assert!(t.set(&mut m, 2, 1.0, Phase::Initialized).unwrap_err().to_string().contains("enabled is not a Real"));
        assert_eq!(m, Model::default());
        assert_eq!(t.get::<f64>(&m, 20, Phase::Initialized), Some(0.0));
        assert_eq!(t.get::<i32>(&m, 20, Phase::Initialized), None);
    }

    #[test]
    fn value_references_of_any_size_are_found_and_listed_in_order() {
        let mut t = table(true);
        let before = t.variables().len();
        for vr in [u32::MAX, VrIndex::DENSE, VrIndex::DENSE - 1, 70_000] {
            t.output(&format!("out{vr}"), vr).computed(move |_: &Model| f64::from(vr));
        }
        let m = Model::default();
        for vr in [VrIndex::DENSE - 1, VrIndex::DENSE, 70_000, u32::MAX] {
            assert_eq!(t.get::<f64>(&m, vr, Phase::Initialized), Some(f64::from(vr)));
        }
        for vr in [0, 4, 17, 21, VrIndex::DENSE + 1, u32::MAX - 1] {
            assert!(t.lookup(vr).is_none(), "{vr}");
        }
        let vrs: Vec<u32> = t.variables().iter().map(|v| v.value_reference).collect();
        let mut sorted = vrs.clone();
        sorted.sort();
        assert_eq!(vrs, sorted);
        assert_eq!(vrs.len(), before + 4);
    }

    #[test]
    #[should_panic(expected = "value reference 70000 declared twice (out70000 and again)")]
    fn a_large_value_reference_is_declared_once() {
        let mut t = table(true);
        t.output("out70000", 70_000).computed(|_: &Model| 0.0);
        t.output("again", 70_000).computed(|_: &Model| 0.0);
    }

    #[test]
    #[should_panic(expected = "value reference 3 declared twice")]
    fn a_value_reference_is_declared_once() {
        let mut t = table(true);
        t.parameter("again", 3).start(0.0).stored(place!(|m: Model| m.gain));
    }
}
