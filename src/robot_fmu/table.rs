//! The robot FMU's variable table: what a master sees (the modelDescription, the GUID, the
//! documentation) and where each value lives in [`RobotFmu`], with the FMU state's
//! internal fields after it. The computed outputs are [`outputs::OUTPUTS`], the value
//! references [`super::value_references`].

use super::model::RobotFmu;
use super::outputs;
use super::value_references::*;
use crate::parameters::{self, DEFAULT_SOLVER_STEP};
use crate::shared_variables::{element, j3_note_with_physical as j3_note};
use crate::units as u;
use am100ib::robot::{physical_to_controller, N_JOINTS};
use fmi2_export::table::{Place, Table};
use fmi2_export::variables::Variability;
use fmi2_export::{element_place, place};

/// Bounds of `solver.step` (s): below 1e-7 s a communication step of 1 s would take
/// 10^7 substeps; 0.1 s is a hard cap. Within them, `exit_initialization` refuses a step
/// too large for the stiffest mode of the parameter set (`sim::stability`): with the
/// default hard stops that is about 26 ms (J6, the smallest inertia).
const MIN_SOLVER_STEP: f64 = 1.0e-7;
const MAX_SOLVER_STEP: f64 = 0.1;

/// Every variable of the robot FMU, and the internal fields of its FMU state. The FMU state
/// holds the stored values by group (parameters, then inputs), each in declaration order
/// here, then the internal fields in theirs: reordering either needs
/// `STATE_FORMAT_VERSION` bumped.
pub fn table() -> Table<RobotFmu> {
    let mut t = Table::new();
    t.independent("time", VR_TIME).unit(u::TIME).description("simulation time").computed(|m: &RobotFmu| m.time);

    // The robot's parameter table, declared by `parameters`, which declares it in the
    // controller FMU too.
    parameters::declare(&mut t, |m: &RobotFmu| &m.params, |m: &mut RobotFmu| &mut m.params);
    t.parameter("hardStops.eventIndicators", VR_EVENT_INDICATORS)
        .description("model exchange: each joint's hard-stop switches (entering a stop, end of the damping ramp, release) are an event indicator, and between events the stops are held on their branches, so that a variable-step solver steps exactly to each switch; false: no event, the stop torque is the piecewise function of the state and the solver's step-size control meets its kinks. No effect in co-simulation, whose integrator locates the switches itself")
        .start(true)
        .stored(place!(|m: RobotFmu| m.event_indicators));
    t.parameter("solver.step", VR_SOLVER_STEP)
        .unit(u::TIME)
        .description(
            "internal RK4 step; each communication step ends exactly on its end time with a shorter last substep",
        )
        .start(DEFAULT_SOLVER_STEP)
        .min(MIN_SOLVER_STEP)
        .max(MAX_SOLVER_STEP)
        .stored(place!(|m: RobotFmu| m.solver_step));
    // The start state: parameters, so that every master and SSP tool can set it.
    t.parameter("joint[{i}].initialAngle", VR_INITIAL_ANGLE)
        .elements(N_JOINTS)
        .unit(u::ANGLE)
        .description_per_element(|i| {
            let joint = i + 1;
            format!(
                "angle of J{joint}{} at the start time; within [joint[{joint}].lowerLimit, joint[{joint}].upperLimit] \
                 unless hardStops.enabled = false [default: the zero pose]",
                j3_note(joint)
            )
        })
        .start(0.0)
        .stored_per_element(element_place!(|m: RobotFmu, i| m.initial_angle[i]));
    t.parameter("joint[{i}].initialSpeed", VR_INITIAL_SPEED)
        .elements(N_JOINTS)
        .unit(u::ANGULAR_VELOCITY)
        .description_per_element(|i| {
            let joint = i + 1;
            format!("speed of J{joint}{} at the start time [default: at rest]", j3_note(joint))
        })
        .start(0.0)
        .stored_per_element(element_place!(|m: RobotFmu, i| m.initial_speed[i]));

    // The joint state, the continuous states of model exchange: from the start state
    // (initial="calculated") on.
    t.output("joint[{i}].angle", VR_JOINT_ANGLE)
        .elements(N_JOINTS)
        .unit(u::ANGLE)
        .description_per_element(|i| {
            let joint = i + 1;
            format!("angle of J{joint}{}; joint[{joint}].initialAngle at the start", j3_note(joint))
        })
        .nominal(1.0)
        .initial_depends_on_per_element(|i| vec![element(VR_INITIAL_ANGLE, i)])
        .not_settable_hint("the start angle is the parameter joint[{i}].initialAngle")
        .depends_on_states_per_element(|i| vec![element(VR_JOINT_ANGLE, i)])
        .computed_per_element(|m: &RobotFmu, i| physical_to_controller(&m.state.q)[i]);
    t.output("joint[{i}].speed", VR_JOINT_SPEED)
        .elements(N_JOINTS)
        .unit(u::ANGULAR_VELOCITY)
        .description_per_element(|i| {
            let joint = i + 1;
            format!("speed of J{joint}{}; joint[{joint}].initialSpeed at the start", j3_note(joint))
        })
        .nominal(1.0)
        .derivative_of(VR_JOINT_ANGLE)
        .initial_depends_on_per_element(|i| vec![element(VR_INITIAL_SPEED, i)])
        .not_settable_hint("the start speed is the parameter joint[{i}].initialSpeed")
        .depends_on_states_per_element(|i| vec![element(VR_JOINT_SPEED, i)])
        .computed_per_element(|m: &RobotFmu, i| physical_to_controller(&m.state.v)[i]);

    // Inputs.
    t.input("drive[{i}].torque", VR_DRIVE_TORQUE)
        .elements(N_JOINTS)
        .unit(u::TORQUE)
        .description(
            "driving torque on motor shaft {i} as commanded; the drive delivers it within drive[{i}].peakTorque",
        )
        .start(0.0)
        .stored_per_element(element_place!(|m: RobotFmu, i| m.drive_torque[i]));
    t.input("drive[{i}].friction", VR_DRIVE_FRICTION)
        .elements(N_JOINTS)
        .unit(u::TORQUE)
        .description("friction torque on motor shaft {i}, added algebraically to the driving torque (give it the sign that opposes the motion)")
        .start(0.0)
        .stored_per_element(element_place!(|m: RobotFmu, i| m.inputs.friction_torque[i]));

    // Computed outputs.
    outputs::declare(&mut t);
    t.output("drive[{i}].saturated", VR_DRIVE_SATURATED)
        .elements(N_JOINTS)
        .variability(Variability::Discrete)
        .description(
            "true while drive[{i}].torque is beyond drive[{i}].peakTorque and drive {i} delivers its peak torque \
             instead; each such episode is logged once, at logStatusWarning. Model exchange: it changes at \
             events only, located by the drive's event indicator (indicators 7-12: the margin of \
             drive[{i}].torque to the side of drive[{i}].peakTorque it was on at the last event)",
        )
        .depends_on_per_element(|i| vec![element(VR_DRIVE_TORQUE, i)])
        .computed_per_element(|m: &RobotFmu, i| m.drives.side[i] != 0);

    // The integrated state (`sim::State`: physical angles q, speeds v, the integrals),
    // then the clock and the modes.
    t.internal_elements("q", N_JOINTS, element_place!(|m: RobotFmu, i| m.state.q[i]));
    t.internal_elements("v", N_JOINTS, element_place!(|m: RobotFmu, i| m.state.v[i]));
    outputs::declare_integrated(&mut t);
    t.internal("time", place!(|m: RobotFmu| m.time));
    t.internal("initialized", place!(|m: RobotFmu| m.initialized));
    t.internal("continuousTime", place!(|m: RobotFmu| m.continuous_time));
    // Model exchange: the branches the stops are held on between events, the drives' sides.
    for i in 0..N_JOINTS {
        t.internal(
            &format!("stops.held[{}]", i + 1),
            Place::new(move |m: &RobotFmu| m.stops_held[i], move |m: &mut RobotFmu| &mut m.stops_held[i]),
        );
    }
    for i in 0..N_JOINTS {
        t.internal(
            &format!("drives.side[{}]", i + 1),
            Place::new(move |m: &RobotFmu| m.drives.side[i], move |m: &mut RobotFmu| &mut m.drives.side[i]),
        );
    }
    t
}
