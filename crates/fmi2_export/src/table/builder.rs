//! Declaring a variable: [`Table::declare`] and its shorthands start a [`Builder`], whose
//! methods set the metadata and whose binding method (`stored`, `computed`, ...) adds the
//! row, or the rows of a block, to the table.

use std::any::Any;
use std::sync::Arc;

use super::binding::{Rule, Slot, Source};
use super::place::{AxisPlace, Place, Reader};
use super::rows::Table;
use crate::scalar::Scalar;
use crate::variables::{Causality, Initial, Start, Unit, VarType, Variability, Variable};

impl<D: 'static> Table<D> {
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
    /// The extra rule for sets, a [`Rule`] of the binding's type (known only at the binding).
    rule: Option<Box<dyn Any>>,
    not_settable_hint: Option<String>,
}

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
    pub fn start<T: Scalar>(mut self, value: T) -> Self {
        self.start = Some(value.start());
        self
    }
    /// Real start values per axis (`values(i)`, `i = 0..n`).
    pub fn start_per_axis(mut self, values: impl Fn(usize) -> f64 + 'static) -> Self {
        self.starts = Some(Box::new(values));
        self
    }
    /// An extra rule for sets of a Real, e.g. `|hz| if hz > 0.0 { Ok(()) } else { Err("must be > 0 Hz".into()) }`.
    pub fn rule(self, rule: impl Fn(f64) -> Result<(), String> + Send + Sync + 'static) -> Self {
        self.typed_rule(rule)
    }
    /// An extra rule for sets of an Integer.
    pub fn integer_rule(self, rule: impl Fn(i32) -> Result<(), String> + Send + Sync + 'static) -> Self {
        self.typed_rule(rule)
    }
    fn typed_rule<T: Scalar>(mut self, rule: impl Fn(T) -> Result<(), String> + Send + Sync + 'static) -> Self {
        let rule: Rule<T> = Arc::new(rule);
        self.rule = Some(Box::new(rule));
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
    pub fn stored<T: Scalar>(self, place: Place<D, T>) {
        self.finish(move |_| Source::Stored(place.clone()));
    }
    /// A block held as set.
    pub fn stored_axis<T: Scalar>(self, place: AxisPlace<D, T>) {
        self.finish(move |i| Source::Stored(place.at(i)));
    }
    /// Computed by the model.
    pub fn computed<T: Scalar>(self, read: impl Fn(&D) -> T + Send + Sync + 'static) {
        let read: Reader<D, T> = Arc::new(read);
        self.finish(move |_| Source::Computed(Arc::clone(&read)));
    }
    /// A computed block: `read(data, i)` for `i = 0..n`.
    pub fn computed_axis<T: Scalar>(self, read: impl Fn(&D, usize) -> T + Send + Sync + 'static) {
        let read = Arc::new(read);
        self.finish(move |i| {
            let read = Arc::clone(&read);
            Source::Computed(Arc::new(move |d: &D| read(d, i)))
        });
    }
    /// A computed output with `initial="exact"` whose start value is held at `start` until
    /// initialization ends (reads before then return it as set).
    pub fn computed_with_start<T: Scalar>(self, value: impl Fn(&D) -> T + Send + Sync + 'static, start: Place<D, T>) {
        let value: Reader<D, T> = Arc::new(value);
        self.finish(move |_| Source::OutputWithStart { value: Arc::clone(&value), start: start.clone() });
    }
    /// A computed block of outputs with `initial="exact"` whose start values are held at
    /// `start` until initialization ends (reads before then return them as set).
    pub fn computed_axis_with_start<T: Scalar>(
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

    fn finish<T: Scalar>(self, source: impl Fn(usize) -> Source<D, T>) {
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
        let rule = rule.map(|r| match r.downcast::<Rule<T>>() {
            Ok(r) => *r,
            Err(_) => panic!("{name}: a rule of another type than the binding"),
        });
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
            table.push(variable, T::bind(slot), not_settable_hint.as_deref().map(expand));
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
