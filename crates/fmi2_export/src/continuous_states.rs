//! The continuous-state layout a variable table declares: which variables are the states,
//! their derivatives and nominals, in vector order. Below `api` (instantiation takes the
//! nominals from it) and `model_exchange` (which re-exports it for masters and tests).

use crate::variables::Variable;

/// One continuous state: its variable, its derivative's, and its nominal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContinuousState {
    pub state: u32,
    pub derivative: u32,
    pub nominal: f64,
}

/// The continuous states a table declares, in vector order (the order of
/// `<ModelStructure>/<Derivatives>`): every variable with
/// [`Variable::derivative_of`], by value reference, standing for the state it is the
/// derivative of. The nominal is the state variable's (1 when it has none).
pub fn continuous_states(variables: &[Variable]) -> Vec<ContinuousState> {
    let mut derivatives: Vec<&Variable> = variables.iter().filter(|v| v.derivative_of.is_some()).collect();
    derivatives.sort_by_key(|v| v.value_reference);
    derivatives
        .into_iter()
        .map(|d| {
            let state = d.derivative_of.expect("filtered");
            let nominal = variables.iter().find(|v| v.value_reference == state).and_then(|v| v.nominal).unwrap_or(1.0);
            ContinuousState { state, derivative: d.value_reference, nominal }
        })
        .collect()
}
