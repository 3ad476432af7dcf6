//! The robot's parameter variables, declared once for every FMU whose model uses them:
//! the robot FMU ([`crate::robot_fmu::RobotFmu`], whose physics they are) and the controller FMU
//! ([`crate::controller_fmu::ControllerFmu`], whose internal robot model they are). Below
//! both, so that neither model imports the other.
//!
//! Row `k` of [`parameter_table`] is the parameter variable at value reference
//! [`VR_PARAMETER`]` + k`, with the row's name, unit, description (its default's source
//! appended), start ([`RobotParams::default`]) and minimum: in both FMUs the same
//! variable, so that one set of values (an SSP `.ssv`, a master's start values) names the
//! same thing in each and parameterizes both alike.

use crate::units::unit_of;
use am100ib::robot::{controller_to_physical, parameter_table, MotorInputs, RobotParams, RobotSystem, Vec6};
use fmi2_export::table::{Place, Table};

/// Default of the robot FMU's `solver.step` (s), its internal RK4 step, which the
/// controller FMU's one-step prediction integrates at too; see the accuracy tests in
/// `tests/physics/dynamics_laws.rs`.
pub const DEFAULT_SOLVER_STEP: f64 = 1.0e-3;

/// Value reference of row 0 of [`parameter_table`]; row `k` is at `VR_PARAMETER + k`.
pub const VR_PARAMETER: u32 = 1000;
/// Value reference of `hardStops.enabled`, declared after the rows.
pub const VR_HARD_STOPS: u32 = 2001;

/// Declares a parameter variable for every row of [`parameter_table`] in `t`, and then
/// `hardStops.enabled`, stored in the [`RobotParams`] that `params` / `params_mut` reach in
/// the model data `D`, in that order (the order an FMU state holds them in).
pub fn declare<D: 'static>(
    t: &mut Table<D>,
    params: fn(&D) -> &RobotParams,
    params_mut: fn(&mut D) -> &mut RobotParams,
) {
    let defaults = RobotParams::default();
    for (k, spec) in parameter_table().into_iter().enumerate() {
        let id = spec.id;
        t.parameter(&spec.name, VR_PARAMETER + k as u32)
            .unit_opt(unit_of(spec.quantity))
            .description(format!("{} [default: {}]", spec.description, spec.source))
            .start(defaults.get(id))
            .min_opt(spec.min)
            .stored(Place::new(move |m: &D| params(m).get(id), move |m: &mut D| params_mut(m).value_mut(id)));
    }
    t.parameter("hardStops.enabled", VR_HARD_STOPS)
        .description("hard stops (stiff spring-dampers) past the joint limits on or off")
        .start(true)
        .stored(Place::new(move |m: &D| params(m).hard_stops, move |m: &mut D| &mut params_mut(m).hard_stops));
}

/// The value references of the rows, in table order: `VR_PARAMETER..VR_PARAMETER + n`.
pub fn value_references() -> std::ops::Range<u32> {
    VR_PARAMETER..VR_PARAMETER + parameter_table().len() as u32
}

/// The refusal of a parameter set whose inertia matrix is singular (the robot FMU's at its
/// start state, the controller FMU's at the trajectory's start pose), when initialization ends.
pub const SINGULAR_INERTIA_MATRIX: &str =
    "the inertia matrix is not positive definite with these parameters: every joint needs link or rotor inertia";

/// `Err(`[`SINGULAR_INERTIA_MATRIX`]`)` when the inertia matrix of `system` at `angle`
/// (controller angles) is singular.
pub fn check_inertia_matrix(system: &RobotSystem, angle: &Vec6) -> Result<(), String> {
    match system.evaluate(&controller_to_physical(angle), &Vec6::zeros(), &MotorInputs::ZERO) {
        Some(e) if e.a.iter().all(|a| a.is_finite()) => Ok(()),
        _ => Err(SINGULAR_INERTIA_MATRIX.into()),
    }
}
