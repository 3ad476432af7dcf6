//! Renders `modelDescription.xml` from a model's constants and variable table, through the
//! structures of [`super::schema`].

use std::collections::{BTreeMap, HashMap};

use serde::Serialize;

use super::schema::*;
use super::{index_of, initial_unknowns, sorted_variables};
use crate::variables::{Causality, Initial, Start, Unit, VarType, Variability, Variable};
use crate::FmuModel;

/// The `modelDescription.xml` of `M`, as UTF-8 text with an XML declaration, without a
/// `generationDateAndTime`: the form of the committed copy, which must not change with
/// every commit.
pub fn render<M: FmuModel>() -> String {
    render_generated::<M>(None)
}

/// [`render`] with `generationDateAndTime = generated` (ISO 8601, e.g.
/// `2026-12-16T18:55:14Z`): the form packaged in the FMU.
pub fn render_generated<M: FmuModel>(generated: Option<&str>) -> String {
    let variables = sorted_variables::<M>();
    let (start_time, stop_time, step_size) = M::default_experiment();
    let doc = FmiModelDescription {
        fmi_version: "2.0",
        model_name: M::MODEL_NAME,
        guid: crate::guid::<M>(),
        description: M::DESCRIPTION,
        version: M::VERSION,
        license: env!("CARGO_PKG_LICENSE"),
        generation_tool: M::GENERATION_TOOL,
        generation_date_and_time: generated,
        variable_naming_convention: "structured",
        number_of_event_indicators: M::MODEL_EXCHANGE.map(|me| me.event_indicators),
        model_exchange: M::MODEL_EXCHANGE.map(|me| ModelExchange {
            model_identifier: M::MODEL_IDENTIFIER,
            needs_execution_tool: false,
            completed_integrator_step_not_needed: me.completed_integrator_step_not_needed,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        }),
        co_simulation: CoSimulation {
            model_identifier: M::MODEL_IDENTIFIER,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        },
        unit_definitions: unit_definitions(&variables),
        log_categories: log_categories(),
        default_experiment: DefaultExperiment {
            start_time: xml_double(start_time),
            stop_time: xml_double(stop_time),
            step_size: xml_double(step_size),
        },
        model_variables: ModelVariables {
            variables: variables.iter().map(|v| scalar_variable(v, &index_of(&variables))).collect(),
        },
        model_structure: model_structure(&variables),
    };
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut ser = quick_xml::se::Serializer::new(&mut out);
    ser.indent(' ', 2);
    doc.serialize(ser).expect("the modelDescription structures always serialize");
    out.push('\n');
    escape_attribute_whitespace(&out)
}

/// `xml` with every line feed, carriage return and tab inside an attribute value written as
/// a character reference (`&#10;` ...): XML parsers replace these characters by spaces in an
/// attribute (attribute-value normalization), so a String start value with line breaks (a
/// program text) would not read back as written. quick-xml escapes only `< > & ' "`. Since
/// it escapes the quote, an attribute value is everything between `="` and the next `"`.
fn escape_attribute_whitespace(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    let (mut in_tag, mut in_value) = (false, false);
    for c in xml.chars() {
        match c {
            '<' if !in_value => in_tag = true,
            '>' if !in_value => in_tag = false,
            '"' if in_tag => in_value = !in_value,
            '\n' if in_value => {
                out.push_str("&#10;");
                continue;
            }
            '\r' if in_value => {
                out.push_str("&#13;");
                continue;
            }
            '\t' if in_value => {
                out.push_str("&#9;");
                continue;
            }
            _ => {}
        }
        out.push(c);
    }
    out
}

/// An f64 as a valid, round-tripping `xs:double`: Rust's `Display` of f64 is the
/// shortest text that parses back to the same value (`1`, `0.001`, `57.29577951308232`);
/// infinities and NaN get the XML Schema spellings.
pub fn xml_double(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.to_string()
    } else {
        format!("{x}")
    }
}

pub fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// The log categories the FMI layer declares.
fn log_categories() -> Option<LogCategories> {
    let categories: Vec<Category> =
        crate::LOG_CATEGORIES.iter().map(|(name, description)| Category { name, description }).collect();
    (!categories.is_empty()).then_some(LogCategories { categories })
}

/// One `<Unit>` per distinct unit name, sorted by name.
fn unit_definitions(variables: &[Variable]) -> Option<UnitDefinitions> {
    let distinct: BTreeMap<&str, &Unit> =
        variables.iter().filter_map(|v| v.unit.as_ref()).map(|u| (u.name, u)).collect();
    let units: Vec<UnitXml> = distinct
        .values()
        .map(|u| {
            let exp = |e: i32| (e != 0).then_some(e);
            UnitXml {
                name: u.name,
                base_unit: BaseUnitXml {
                    kg: exp(u.base.kg),
                    m: exp(u.base.m),
                    s: exp(u.base.s),
                    a: exp(u.base.a),
                    rad: exp(u.base.rad),
                },
                display_unit: u.display.map(|d| DisplayUnitXml {
                    name: d.name,
                    factor: (d.factor != 1.0).then(|| xml_double(d.factor)),
                    offset: (d.offset != 0.0).then(|| xml_double(d.offset)),
                }),
            }
        })
        .collect();
    (!units.is_empty()).then_some(UnitDefinitions { units })
}

fn scalar_variable<'a>(v: &'a Variable, index_of: &HashMap<u32, usize>) -> ScalarVariable<'a> {
    let start_real = match &v.start {
        Some(Start::Real(x)) => Some(xml_double(*x)),
        _ => None,
    };
    let value = match v.var_type {
        VarType::Real => TypeElement::Real(RealXml {
            unit: v.unit.map(|u| u.name),
            display_unit: v.unit.and_then(|u| u.display).map(|d| d.name),
            start: start_real,
            derivative: v.derivative_of.and_then(|state| index_of.get(&state).copied()),
            min: v.min.map(xml_double),
            max: v.max.map(xml_double),
            nominal: v.nominal.map(xml_double),
        }),
        VarType::Integer => TypeElement::Integer(IntegerXml {
            start: match v.start {
                Some(Start::Integer(i)) => Some(i),
                _ => None,
            },
        }),
        VarType::Boolean => TypeElement::Boolean(BooleanXml {
            start: match v.start {
                Some(Start::Boolean(b)) => Some(b),
                _ => None,
            },
        }),
        VarType::String => TypeElement::String(StringXml {
            start: match &v.start {
                Some(Start::String(text)) => Some(text.clone()),
                _ => None,
            },
        }),
    };
    ScalarVariable {
        name: &v.name,
        value_reference: v.value_reference,
        description: (!v.description.is_empty()).then_some(v.description.as_str()),
        causality: causality_str(v.causality),
        variability: variability_str(v.variability),
        initial: v.initial.map(initial_str),
        value,
    }
}

fn model_structure(sorted: &[Variable]) -> ModelStructure {
    let index_of = index_of(sorted);
    // The knowns of an output or derivative: inputs and (model exchange) states.
    let unknown = |i: usize, v: &Variable| {
        let knowns = v.input_dependencies.iter().chain(&v.state_dependencies);
        let mut deps: Vec<usize> = knowns.filter_map(|vr| index_of.get(vr).copied()).collect();
        deps.sort_unstable();
        deps.dedup();
        UnknownXml {
            index: i + 1,
            dependencies: Some(join(deps.iter())),
            dependencies_kind: Some(join(deps.iter().map(|_| "dependent"))),
        }
    };
    let outputs: Vec<UnknownXml> = sorted
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| unknown(i, v))
        .collect();
    let derivatives: Vec<UnknownXml> = crate::model_exchange::continuous_states(sorted)
        .iter()
        .map(|s| {
            let i = index_of[&s.derivative] - 1;
            unknown(i, &sorted[i])
        })
        .collect();
    let initial: Vec<UnknownXml> = initial_unknowns(sorted)
        .into_iter()
        .map(|index| {
            let deps = sorted[index - 1].initial_dependencies.as_ref().map(|vrs| {
                let mut deps: Vec<usize> = vrs.iter().filter_map(|vr| index_of.get(vr).copied()).collect();
                deps.sort_unstable();
                deps.dedup();
                deps
            });
            UnknownXml {
                index,
                dependencies: deps.as_ref().map(|d| join(d.iter())),
                dependencies_kind: deps.as_ref().map(|d| join(d.iter().map(|_| "dependent"))),
            }
        })
        .collect();
    ModelStructure {
        outputs: (!outputs.is_empty()).then_some(Unknowns { unknowns: outputs }),
        derivatives: (!derivatives.is_empty()).then_some(Unknowns { unknowns: derivatives }),
        initial_unknowns: (!initial.is_empty()).then_some(Unknowns { unknowns: initial }),
    }
}

fn join<T: std::fmt::Display>(items: impl Iterator<Item = T>) -> String {
    items.map(|x| x.to_string()).collect::<Vec<_>>().join(" ")
}
