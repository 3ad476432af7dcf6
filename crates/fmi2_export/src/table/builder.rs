//! Declaring a variable: [`Table::declare`] and its shorthands start a [`Builder`], whose
//! methods set the metadata and whose binding method (`stored`, `computed`, ...) adds the
//! row, or the rows of an array, to the table.
//!
//! An array (`.elements(n)`) is `n` variables of one declaration: its name, description and
//! hint have `{i}`, the element's number in the FMI name (1..=n, as Modelica numbers an array),
//! and its value references are `vr + 1 ..= vr + n`; every closure of a `_per_element` method
//! gets the element's index `i`, 0-based (0..n), as Rust indexes the array it reads.

use std::any::Any;
use std::sync::Arc;

use super::binding::{Rule, Slot, Source};
use super::place::{ElementPlace, Place, Reader};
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
            elements: None,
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
    /// `{i}` is replaced by the element's number (from 1).
    Text(String),
    /// Per element (its index, from 0).
    PerElement(Arc<dyn Fn(usize) -> String>),
}

/// Dependencies of an output or derivative: on inputs (feed-through) or on states.
enum Dependencies {
    None,
    All(Vec<u32>),
    /// Per element (its index, from 0).
    PerElement(Arc<dyn Fn(usize) -> Vec<u32>>),
}

impl Dependencies {
    /// The dependencies of element `i` (its index; 0 for a scalar).
    fn of(&self, i: usize) -> Vec<u32> {
        match self {
            Dependencies::None => Vec::new(),
            Dependencies::All(v) => v.clone(),
            Dependencies::PerElement(f) => f(i),
        }
    }
}

/// A declaration being written; finished by one of its binding methods.
#[must_use = "a declaration is added to the table by its binding method (stored, computed, ...)"]
pub struct Builder<'t, D> {
    table: &'t mut Table<D>,
    name: String,
    vr: u32,
    /// `Some(n)`: an array of `n` variables, `name` and description with `{i}` = 1..=n,
    /// value references `vr + 1 ..= vr + n`.
    elements: Option<usize>,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    unit: Option<Unit>,
    description: Description,
    start: Option<Start>,
    /// Per element (its index, from 0).
    starts: Option<Box<dyn Fn(usize) -> Start>>,
    dependencies: Dependencies,
    /// Per element (its index, from 0): the Knowns of Initialization Mode an initial unknown
    /// depends on.
    initial_dependencies: Option<Arc<dyn Fn(usize) -> Vec<u32>>>,
    state_dependencies: Dependencies,
    /// The state's value reference (an array: the base of the state array, whose element
    /// number `i` is at `base + i`).
    derivative_of: Option<u32>,
    nominal: Option<f64>,
    min: Option<f64>,
    max: Option<f64>,
    /// The extra rule for sets, a [`Rule`] of the binding's type (known only at the binding).
    rule: Option<Box<dyn Any>>,
    not_settable_hint: Option<String>,
}

impl<'t, D: 'static> Builder<'t, D> {
    /// An array of `n` variables (see the module docs): `{i}` in the name, description and
    /// hint is the element's number 1..=n, the value references are `vr + 1 ..= vr + n`, and
    /// the closures of the `_per_element` methods get the element's index 0..n.
    pub fn elements(mut self, n: usize) -> Self {
        self.elements = Some(n);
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
    /// The description; `{i}` is the element's number (from 1) in an array.
    pub fn description(mut self, text: impl Into<String>) -> Self {
        self.description = Description::Text(text.into());
        self
    }
    /// The description of element `i` (its index, from 0) of an array.
    pub fn description_per_element(mut self, text: impl Fn(usize) -> String + 'static) -> Self {
        self.description = Description::PerElement(Arc::new(text));
        self
    }
    /// The start value (also `initial="exact"` for an output).
    pub fn start<T: Scalar>(mut self, value: T) -> Self {
        self.start = Some(value.start());
        self
    }
    /// The start value of element `i` (its index, from 0) of an array.
    pub fn start_per_element<T: Scalar>(mut self, values: impl Fn(usize) -> T + 'static) -> Self {
        self.starts = Some(Box::new(move |i| values(i).start()));
        self
    }
    /// An extra rule for sets, of the binding's type, e.g.
    /// `.rule(|hz: f64| if hz > 0.0 { Ok(()) } else { Err("must be > 0 Hz".into()) })`; a rule of
    /// another type than the binding's is refused when the declaration is finished.
    pub fn rule<T: Scalar>(mut self, rule: impl Fn(T) -> Result<(), String> + Send + Sync + 'static) -> Self {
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
    /// The inputs element `i` (its index, from 0) of an array of outputs depends on directly.
    pub fn depends_on_per_element(mut self, inputs: impl Fn(usize) -> Vec<u32> + 'static) -> Self {
        self.dependencies = Dependencies::PerElement(Arc::new(inputs));
        self
    }
    /// The Knowns of Initialization Mode (parameters, inputs) that element `i` (its index,
    /// from 0) of an array of outputs depends on at the start: its InitialUnknowns
    /// dependencies. Without it the output is taken to depend on all of them.
    pub fn initial_depends_on_per_element(mut self, knowns: impl Fn(usize) -> Vec<u32> + 'static) -> Self {
        self.initial_dependencies = Some(Arc::new(knowns));
        self
    }

    /// Model exchange: the continuous states this output or derivative depends on directly.
    pub fn depends_on_states(mut self, states: Vec<u32>) -> Self {
        self.state_dependencies = Dependencies::All(states);
        self
    }
    /// The continuous states element `i` (its index, from 0) of an array depends on directly.
    pub fn depends_on_states_per_element(mut self, states: impl Fn(usize) -> Vec<u32> + 'static) -> Self {
        self.state_dependencies = Dependencies::PerElement(Arc::new(states));
        self
    }
    /// Model exchange: this variable is the time derivative of the continuous state `state`
    /// (value reference). In an array, element number `i` is the derivative of state
    /// `state + i`: pass the state array's base.
    pub fn derivative_of(mut self, state: u32) -> Self {
        self.derivative_of = Some(state);
        self
    }
    /// What a master should set instead, appended to the refusal of a set that this
    /// variable does not allow (`{i}` is the element's number): for a variable that users are likely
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
    /// An array held as set: element `i` (its index, from 0) at `place`'s element `i`.
    pub fn stored_per_element<T: Scalar>(self, place: ElementPlace<D, T>) {
        self.finish(move |i| Source::Stored(place.at(i)));
    }
    /// Computed by the model.
    pub fn computed<T: Scalar>(self, read: impl Fn(&D) -> T + Send + Sync + 'static) {
        let read: Reader<D, T> = Arc::new(read);
        self.finish(move |_| Source::Computed(Arc::clone(&read)));
    }
    /// A computed array: element `i` is `read(data, i)`, `i = 0..n`.
    pub fn computed_per_element<T: Scalar>(self, read: impl Fn(&D, usize) -> T + Send + Sync + 'static) {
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
    /// A computed array of outputs with `initial="exact"` whose start values are held at
    /// `start` until initialization ends (reads before then return them as set).
    pub fn computed_per_element_with_start<T: Scalar>(
        self,
        value: impl Fn(&D, usize) -> T + Send + Sync + 'static,
        start: ElementPlace<D, T>,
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
            elements,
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
        let check_start = |s: Start| {
            assert_eq!(start_type(&s), T::TYPE, "{name}: start value of another type than the binding");
            s
        };
        let rule = rule.map(|r| match r.downcast::<Rule<T>>() {
            Ok(r) => *r,
            Err(_) => panic!("{name}: a rule of another type than the binding"),
        });
        let array = elements.is_some();
        for i in 0..elements.unwrap_or(1) {
            // The element's number in its FMI name, and its value reference's offset.
            let number = u32::try_from(i + 1).expect("fewer than 2^32 elements");
            let expand = |s: &str| if array { s.replace("{i}", &number.to_string()) } else { s.to_owned() };
            let variable = Variable {
                name: expand(&name),
                value_reference: if array { vr + number } else { vr },
                var_type: T::TYPE,
                causality,
                variability,
                initial,
                unit,
                description: match &description {
                    Description::Text(t) => expand(t),
                    Description::PerElement(f) => f(i),
                },
                start: starts.as_ref().map(|f| f(i)).or_else(|| start.clone()).map(check_start),
                input_dependencies: dependencies.of(i),
                initial_dependencies: initial_dependencies.as_ref().map(|f| f(i)),
                state_dependencies: state_dependencies.of(i),
                derivative_of: derivative_of.map(|state| if array { state + number } else { state }),
                nominal,
                min,
                max,
            };
            let slot = Slot { source: source(i), rule: rule.clone() };
            table.push(variable, T::bind(slot), not_settable_hint.as_deref().map(expand));
        }
    }
}

fn start_type(s: &Start) -> VarType {
    match s {
        Start::Real(_) => VarType::Real,
        Start::Integer(_) => VarType::Integer,
        Start::Boolean(_) => VarType::Boolean,
        Start::String(_) => VarType::String,
    }
}
