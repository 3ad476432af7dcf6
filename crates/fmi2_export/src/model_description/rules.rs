//! The FMI 2.0 rules a variable table must satisfy for its modelDescription (and the FMU
//! built on it) to be valid.

use std::collections::{HashMap, HashSet};

use super::effective_initial;
use crate::variables::{Causality, Initial, Start, Unit, VarType, Variability, Variable};
use crate::FmuModel;

/// Everything in `M`'s variable table that would make the modelDescription (or the
/// FMU built on it) break an FMI 2.0 rule. Empty when the table is sound.
pub fn problems<M: FmuModel>() -> Vec<String> {
    table_problems(&M::variables())
}

/// [`problems`] for a bare table.
pub fn table_problems(variables: &[Variable]) -> Vec<String> {
    use Causality as C;
    use Variability as V;
    let mut problems = Vec::new();
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    let mut units: HashMap<&str, &Unit> = HashMap::new();
    let by_vr: HashMap<u32, &Variable> = variables.iter().map(|v| (v.value_reference, v)).collect();
    let states: HashSet<u32> = variables.iter().filter_map(|v| v.derivative_of).collect();

    if variables.windows(2).any(|w| w[0].value_reference > w[1].value_reference) {
        problems.push("variables() is not sorted by value reference".to_string());
    }
    let independents = variables.iter().filter(|v| v.causality == C::Independent).count();
    if independents > 1 {
        problems.push(format!("{independents} independent variables; at most one is allowed"));
    }

    for v in variables {
        let n = &v.name;
        if !names.insert(n.as_str()) {
            problems.push(format!("{n}: name is not unique"));
        }
        if !vrs.insert(v.value_reference) {
            problems.push(format!("{n}: value reference {} is not unique", v.value_reference));
        }
        if !structured_name_ok(n) {
            problems.push(format!("{n}: not a legal structured name"));
        }

        let legal_pair = matches!(
            (v.causality, v.variability),
            (C::Parameter | C::CalculatedParameter, V::Fixed | V::Tunable)
                | (C::Input, V::Discrete | V::Continuous)
                | (C::Output, V::Constant | V::Discrete | V::Continuous)
                | (C::Local, _)
                | (C::Independent, V::Continuous)
        );
        if !legal_pair {
            problems
                .push(format!("{n}: causality {:?} with variability {:?} is not allowed", v.causality, v.variability));
        }
        if v.var_type != VarType::Real && v.variability == V::Continuous {
            problems.push(format!("{n}: only Real variables may be continuous"));
        }

        // initial: only where the standard has one, and only the allowed values.
        if let Some(initial) = v.initial {
            let allowed = match (v.causality, v.variability) {
                (C::Input | C::Independent, _) => &[][..],
                (C::Parameter, _) => &[Initial::Exact][..],
                (C::Output | C::Local, V::Constant) => &[Initial::Exact][..],
                (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => {
                    &[Initial::Approx, Initial::Calculated][..]
                }
                _ => &[Initial::Exact, Initial::Approx, Initial::Calculated][..],
            };
            if !allowed.contains(&initial) {
                problems.push(format!(
                    "{n}: initial {initial:?} is not allowed with causality {:?} and variability {:?}",
                    v.causality, v.variability
                ));
            }
        }

        // start: required for inputs, exact and approx; forbidden for calculated and independent.
        let initial = effective_initial(v);
        let needs_start = v.causality == C::Input || matches!(initial, Some(Initial::Exact) | Some(Initial::Approx));
        let forbids_start = v.causality == C::Independent || initial == Some(Initial::Calculated);
        match (&v.start, needs_start, forbids_start) {
            (None, true, _) => problems.push(format!("{n}: needs a start value")),
            (Some(_), _, true) => {
                problems.push(format!("{n}: must not have a start value (initial calculated or independent)"))
            }
            _ => {}
        }
        if let Some(start) = &v.start {
            let type_ok = matches!(
                (start, v.var_type),
                (Start::Real(_), VarType::Real)
                    | (Start::Integer(_), VarType::Integer)
                    | (Start::Boolean(_), VarType::Boolean)
                    | (Start::String(_), VarType::String)
            );
            if !type_ok {
                problems.push(format!("{n}: start value is not of type {:?}", v.var_type));
            }
            if let Start::String(text) = start {
                if text.contains('\0') {
                    problems.push(format!("{n}: start text contains a NUL character, which a C string cannot hold"));
                }
            }
            if let Start::Real(x) = start {
                if v.min.is_some_and(|lo| *x < lo) || v.max.is_some_and(|hi| *x > hi) {
                    problems.push(format!("{n}: start {x} is outside [min, max]"));
                }
            }
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                problems.push(format!("{n}: min {lo} > max {hi}"));
            }
        }
        if v.var_type != VarType::Real && (v.min.is_some() || v.max.is_some() || v.unit.is_some()) {
            problems.push(format!("{n}: min, max and unit are written for Real variables only"));
        }

        if let Some(unit) = &v.unit {
            match units.get(unit.name) {
                Some(known) if *known != unit => {
                    problems.push(format!("{n}: unit {} is defined differently by another variable", unit.name))
                }
                _ => {
                    units.insert(unit.name, unit);
                }
            }
        }

        if !v.input_dependencies.is_empty() && v.causality != C::Output && v.derivative_of.is_none() {
            problems.push(format!("{n}: only outputs and derivatives have input_dependencies"));
        }
        for vr in &v.input_dependencies {
            match by_vr.get(vr) {
                Some(dep) if dep.causality == C::Input => {}
                Some(dep) => problems
                    .push(format!("{n}: input_dependencies names {} (vr {vr}), which is not an input", dep.name)),
                None => problems.push(format!("{n}: input_dependencies names unknown vr {vr}")),
            }
        }

        // InitialUnknowns dependencies: only of initial unknowns, only on the Knowns of
        // Initialization Mode (inputs, variables with initial exact, the independent variable).
        if let Some(deps) = &v.initial_dependencies {
            let initial_unknown = match v.causality {
                C::Output => matches!(effective_initial(v), Some(Initial::Approx) | Some(Initial::Calculated)),
                C::CalculatedParameter => true,
                _ => false,
            };
            if !initial_unknown {
                problems.push(format!("{n}: only InitialUnknowns have initial_dependencies"));
            }
            for vr in deps {
                match by_vr.get(vr) {
                    Some(dep)
                        if matches!(dep.causality, C::Input | C::Independent)
                            || effective_initial(dep) == Some(Initial::Exact) => {}
                    Some(dep) => problems.push(format!(
                        "{n}: initial_dependencies names {} (vr {vr}), which is not known in Initialization Mode",
                        dep.name
                    )),
                    None => problems.push(format!("{n}: initial_dependencies names unknown vr {vr}")),
                }
            }
        }
        // Model exchange: a derivative names a continuous Real; dependencies name states.
        if let Some(state) = v.derivative_of {
            match by_vr.get(&state) {
                Some(s) if s.var_type == VarType::Real && s.variability == V::Continuous => {}
                Some(s) => problems.push(format!("{n}: derivative of {}, which is not a continuous Real", s.name)),
                None => problems.push(format!("{n}: derivative of unknown vr {state}")),
            }
            if v.var_type != VarType::Real || v.variability != V::Continuous {
                problems.push(format!("{n}: a derivative must be a continuous Real"));
            }
        }
        if !v.state_dependencies.is_empty() && v.causality != C::Output && v.derivative_of.is_none() {
            problems.push(format!("{n}: only outputs and derivatives have state_dependencies"));
        }
        for vr in &v.state_dependencies {
            if !states.contains(vr) {
                let what = by_vr.get(vr).map_or(format!("unknown vr {vr}"), |d| format!("{} (vr {vr})", d.name));
                problems.push(format!("{n}: state_dependencies names {what}, which is not a continuous state"));
            }
        }
        if v.nominal.is_some_and(|x| !(x.is_finite() && x > 0.0))
            || (v.nominal.is_some() && v.var_type != VarType::Real)
        {
            problems.push(format!("{n}: nominal must be a finite value > 0 of a Real"));
        }
    }
    let derivatives: Vec<u32> = variables.iter().filter_map(|v| v.derivative_of).collect();
    if derivatives.len() != states.len() {
        problems.push("a continuous state has more than one derivative".to_string());
    }
    problems
}

/// FMI 2.0 structured names as FMPy checks them: identifiers (or 'quoted' names)
/// with optional `[i,j]` indices, joined by dots; or `der(name)` / `der(name,n)`.
pub(super) fn structured_name_ok(name: &str) -> bool {
    let inner = name
        .strip_prefix("der(")
        .and_then(|s| s.strip_suffix(')'))
        .map(|s| match s.rsplit_once(',') {
            Some((n, order)) if !order.is_empty() && order.bytes().all(|b| b.is_ascii_digit()) => n,
            _ => s,
        })
        .unwrap_or(name);
    !inner.is_empty() && inner.split('.').all(part_ok)
}

fn part_ok(part: &str) -> bool {
    let (base, indices) = match part.find('[') {
        Some(i) => (&part[..i], Some(&part[i..])),
        None => (part, None),
    };
    let base_ok = if base.starts_with('\'') {
        base.len() >= 3 && base.ends_with('\'')
    } else {
        let mut chars = base.chars();
        chars.next().is_some_and(|c| c == '_' || c.is_ascii_alphabetic())
            && chars.all(|c| c == '_' || c.is_ascii_alphanumeric())
    };
    let indices_ok = indices.is_none_or(|s| {
        s.strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'))
            .is_some_and(|list| list.split(',').all(|i| !i.is_empty() && i.bytes().all(|b| b.is_ascii_digit())))
    });
    base_ok && indices_ok
}
