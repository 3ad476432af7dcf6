//! The variable table: the one description of every FMI variable of an FMU.
//!
//! A [`Variable`] is what the C API (which value references exist, which may be set in
//! which state), the generated `modelDescription.xml` and the GUID know of a variable.
//! A model declares each once, in its [`Table`](crate::table::Table), which yields them
//! ([`crate::FmuModel::variables`]) beside the bindings to the model's fields. Nothing
//! about a variable is written down twice.

/// FMI 2.0 base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    /// Text (UTF-8; a parameter such as a program's text): never continuous.
    String,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute; `None` in [`Variable::initial`] means "not written"
/// (the default of the standard for that causality/variability pair applies).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A physical unit with its optional display unit (FMI `Unit` / `DisplayUnit`).
/// `display_factor` and `display_offset` follow FMI: display = factor * value + offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    /// SI base-unit exponents (kg, m, s, A, K, mol, cd, rad) for `<BaseUnit>`.
    pub base: BaseUnit,
    pub display: Option<DisplayUnit>,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub rad: i32,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// The start value of a variable, of its type.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One scalar variable of the FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured name (`drive[1].torque`), unique.
    pub name: String,
    /// Value reference, unique across all types.
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// `None` for dimensionless variables, Integers and Booleans.
    pub unit: Option<Unit>,
    pub description: String,
    /// Written to the modelDescription; required for inputs, parameters and `initial="exact"`.
    pub start: Option<Start>,
    /// For outputs: the value references of the inputs this output depends on
    /// directly (feed-through). Empty: depends on no input (only on the state).
    pub input_dependencies: Vec<u32>,
    /// For InitialUnknowns (outputs with `initial` approx or calculated, calculated
    /// parameters): the value references of the Knowns of Initialization Mode (inputs,
    /// variables with `initial="exact"` such as parameters, the independent variable) that
    /// this variable depends on at the start. `None`: not written, i.e. it depends on all
    /// of them (FMI 2.0, section 2.2.8).
    pub initial_dependencies: Option<Vec<u32>>,
    /// Model exchange: the continuous states (value references) this output or state
    /// derivative depends on directly. With [`Variable::input_dependencies`] the
    /// `dependencies` of its `<ModelStructure>` entry; only written when the FMU has
    /// continuous states (a co-simulation-only model leaves it empty).
    pub state_dependencies: Vec<u32>,
    /// Model exchange: the value reference of the continuous state this variable is the
    /// time derivative of (the `derivative` attribute, written as that state's index).
    pub derivative_of: Option<u32>,
    /// The `nominal` attribute (Real only): the scale of the variable, which solvers use
    /// for the error control of a continuous state (`fmi2GetNominalsOfContinuousStates`).
    pub nominal: Option<f64>,
    /// Lower and upper bound written as `min` / `max` (Real only); the model
    /// refuses values outside them.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Variable {
    /// True when the FMI 2.0 rules let a master call `fmi2Set*` on this variable
    /// before `fmi2ExitInitializationMode` (Instantiated and InitializationMode).
    pub fn settable_before_init(&self) -> bool {
        match self.causality {
            Causality::Input | Causality::Parameter => self.variability != Variability::Constant,
            _ => {
                matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx))
                    && self.variability != Variability::Constant
            }
        }
    }

    /// Model exchange, in ContinuousTimeMode: continuous inputs only.
    pub fn settable_in_continuous_time(&self) -> bool {
        self.causality == Causality::Input && self.variability == Variability::Continuous
    }

    /// True when `fmi2Set*` is allowed on this variable in StepComplete (between steps)
    /// and, for model exchange, in EventMode: inputs and tunable parameters only.
    pub fn settable_during_step(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}
