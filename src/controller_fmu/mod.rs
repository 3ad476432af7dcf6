//! The controller as an FMU model (`FanucAM100iBController`): the variable table and
//! the [`FmuModel`] implementation around [`am100ib::control`] (point-to-point reference
//! trajectory and computed-torque control).
//!
//! The torque output is that of [`SampledController`] (see `control::sampled`): the law
//! on the measurement when the inputs are set (a sequential master's torque), and after
//! every step the law on the state predicted for the step's end with the controller's
//! model (a Jacobi master's torque); inputs set at the start time do not count (the
//! controller starts from the trajectory's start pose at rest). `tests/physics/experiments.rs`
//! runs both kinds of master. The sampled controller's state ([`LoopState`]) lives here,
//! so that FMU states carry it.
//!
//! Model exchange (`model_exchange`): the same law in continuous time, no states.
//!
//! The trajectory time is the simulation time minus the start time of the experiment
//! (`fmi2SetupExperiment`): the dwell before the motion begins at the start time.
//!
//! The controller's internal robot model (inverse dynamics, gear ratios, rotor
//! inertias, friction, joint limits and maximum speeds, the drives' peak torques, and the
//! prediction) is built from the robot's parameters, which this FMU declares as the robot
//! FMU does ([`crate::parameters`]: the same names, units, descriptions, starts,
//! minimums and value references), when initialization ends; a set that
//! [`RobotParams::validate`] refuses is refused with the robot's message. One set of
//! parameter values (the SSP's `.ssv`) thus parameterizes the robot and the controller's
//! model of it alike.
//!
//! Value references, `base + i` for the element named `[i]`, `i = 1..6` (the code's
//! [`element`]`(base, i - 1)`; the measured inputs have the value references of the robot's
//! outputs, the torque output that of its input: both from [`crate::shared_variables`]):
//!
//! | vr | variables |
//! |---|---|
//! | 0 | `time` |
//! | 201.., 211.. | inputs `joint[i].angle`, `joint[i].speed` |
//! | 101.. | output `drive[i].torque` |
//! | 301.., 311.., 321.. | outputs `reference[i].angle`, `reference[i].speed`, `tracking[i].error` |
//! | 1000 + k | the robot's parameters, row k of [`parameter_table`](am100ib::robot::parameter_table), as in the robot FMU |
//! | 2001 | the robot's `hardStops.enabled` (Boolean), as in the robot FMU: the prediction's model has the stops or not |
//! | 3040 | `trajectory.experiment` (Integer) |
//! | 3001.., 3011.. | `trajectory.start[i]`, `trajectory.stop[i]` |
//! | 3020, 3021, 3022 | `trajectory.override`, `trajectory.dwellBefore`, `trajectory.dwellAfter` |
//! | 3030 | `control.bandwidth` |
//! | 3031 | `control.prediction` (Boolean): the one-step prediction after each step, for Jacobi masters |
//! | 3100 | calculated parameter `trajectory.duration` |
//! | 4000.. | `reference.source` and the external reference inputs (`external`) |
//! | 5000 | `trajectory.program` (String): a TP program's text (`program`) |
//! | 5011..5017 | outputs `reference.tcp.x/y/z/w/p/r/speed`: the reference's tool pose and speed (`reference_tcp`) |
//! | 5020 | output `program.line` (Integer): the program line running (`program`) |

pub mod external;
mod model_exchange;
pub mod program;
mod reference_tcp;
mod settings;

use crate::parameters;
use crate::shared_variables::{element, elements, j3_note, VR_DRIVE_TORQUE, VR_JOINT_ANGLE, VR_JOINT_SPEED, VR_TIME};
use crate::units as u;
use am100ib::control::{LoopState, Reference, SampledController, EXPERIMENT_COUNT};
use am100ib::robot::{Vec6, N_JOINTS};
use external::{External, SOURCE_EXTERNAL};
use fmi2_export::table::Table;
use fmi2_export::{element_place, place};
use fmi2_export::{FmuModel, ModelError, ModelExchangeInfo, StepOutcome};
use program::Plans;
use reference_tcp::ReferenceTcp;
use settings::Settings;
pub use settings::{DEFAULT_DWELL_AFTER, DEFAULT_DWELL_BEFORE, DEFAULT_EXPERIMENT};

const VR_REFERENCE_ANGLE: u32 = 300;
const VR_REFERENCE_SPEED: u32 = 310;
const VR_TRACKING_ERROR: u32 = 320;
// The controller's own parameters from 3000 on: 1000.. are the robot's parameters (as in the
// robot FMU), 2000.. the robot FMU's other parameters.
/// Integer parameter; kept apart from the Real value references (unique across types).
const VR_EXPERIMENT: u32 = 3040;
const VR_START: u32 = 3000;
const VR_STOP: u32 = 3010;
const VR_OVERRIDE: u32 = 3020;
const VR_DWELL_BEFORE: u32 = 3021;
const VR_DWELL_AFTER: u32 = 3022;
const VR_BANDWIDTH: u32 = 3030;
/// Boolean parameter.
const VR_PREDICTION: u32 = 3031;
const VR_DURATION: u32 = 3100;

/// A loop state for while there is no controller (invalid settings before initialization).
const NO_LOOP: LoopState = {
    let z = Vec6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    LoopState { start_time: 0.0, time: 0.0, angle: z, speed: z, held: z, torque: z }
};

/// Every output, computed together once per change so that `fmi2GetReal` only reads.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Outputs {
    drive_torque: Vec6,
    reference_angle: Vec6,
    reference_speed: Vec6,
    tracking_error: Vec6,
    reference_tcp: ReferenceTcp,
    program_line: i32,
}

impl Outputs {
    const NAN: Outputs = {
        let n = Vec6::new(f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN);
        Outputs {
            drive_torque: n,
            reference_angle: n,
            reference_speed: n,
            tracking_error: n,
            reference_tcp: ReferenceTcp::NAN,
            program_line: 0,
        }
    };
}

/// The controller FMU model.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerFmu {
    settings: Settings,
    /// Built from `settings`; `None` while they are invalid (before initialization ends).
    controller: Option<SampledController>,
    /// The controller's data: what it knows of the robot, and its torque.
    loop_state: LoopState,
    /// The measurement as set (`joint[i].angle`, `joint[i].speed`; controller angles).
    joint_angle: Vec6,
    joint_speed: Vec6,
    /// The external reference inputs, and the time they were set at.
    external: External,
    external_time: f64,
    start_time: f64,
    time: f64,
    initialized: bool,
    outputs: Outputs,
    /// The last program planned (derived from `settings`).
    plans: Plans,
}

impl ControllerFmu {
    fn rebuild(&mut self) {
        self.controller = self.settings.controller(&mut self.plans).ok();
        self.loop_state = self.controller.as_ref().map_or(NO_LOOP, |c| self.start_state(c));
        self.refresh_outputs();
    }

    /// The loop's state at the start time: the start-up rule's pose at rest.
    fn start_state(&self, c: &SampledController) -> LoopState {
        if self.settings.reference_source == SOURCE_EXTERNAL {
            c.start_against(self.start_time, &self.external.ahead(0.0))
        } else {
            c.start(self.start_time)
        }
    }

    /// The reference at time `t`: the trajectory's, or the external one carried on from the
    /// time it was set.
    fn reference(&self, c: &SampledController, t: f64) -> Reference {
        if self.settings.reference_source == SOURCE_EXTERNAL {
            self.external.ahead(t - self.external_time)
        } else {
            c.controller().trajectory.sample(t - self.start_time)
        }
    }

    fn refresh_outputs(&mut self) {
        let reference = self.controller.as_ref().map(|c| self.reference(c, self.time));
        self.refresh_outputs_with(reference);
    }

    /// The outputs at the model's time from `reference`, the reference at that time (what
    /// the law used: a program's reference costs three inverse kinematics, so it is
    /// computed once per change); `None` without a controller.
    fn refresh_outputs_with(&mut self, reference: Option<Reference>) {
        self.outputs = match (&self.controller, reference) {
            (Some(c), Some(reference)) => Outputs {
                drive_torque: self.loop_state.torque,
                reference_angle: reference.0,
                reference_speed: reference.1,
                tracking_error: reference.0 - self.joint_angle,
                reference_tcp: ReferenceTcp::of(&self.settings.robot, &reference),
                program_line: self.program_line(c, self.time),
            },
            _ => Outputs::NAN,
        };
    }

    /// The program line running at `t` (0 without a program, in the dwells, and when the
    /// reference is the external one).
    fn program_line(&self, c: &SampledController, t: f64) -> i32 {
        let trajectory = &c.controller().trajectory;
        match trajectory.plan() {
            Some(plan) if self.settings.reference_source != SOURCE_EXTERNAL => {
                program::line_at(plan, t - self.start_time - trajectory.motion_start())
            }
            _ => 0,
        }
    }

    fn duration(&self) -> f64 {
        self.controller.as_ref().map_or(f64::NAN, |c| c.controller().trajectory.duration())
    }
}

impl FmuModel for ControllerFmu {
    const MODEL_IDENTIFIER: &'static str = "FanucAM100iBController";
    const MODEL_NAME: &'static str = "Fanuc AM100iB controller";
    const DESCRIPTION: &'static str = "Controller of the Fanuc AM100iB: a synchronised point-to-point reference \
trajectory (quintic time scaling, all moving joints start and stop together, within the joint speed limits times the \
speed override, dwells before and after; one of the paper's 11 experiments or given start and stop angles) and \
computed-torque control (inverse dynamics of its robot model, the robot FMU's parameters declared here too, at the \
reference, through the gears and rotor inertias, friction feedforward, PD feedback critically damped at \
control.bandwidth; after each step on \
the state predicted one step ahead with the robot model, for Jacobi masters; within the drives' peak torques). Measured \
joint angles and speeds in, driving torque of each motor out. With reference.source = 1 it follows a reference streamed by the master instead (reference[i].external.angle/speed/acceleration: a jog or a pose stream).";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const GENERATION_TOOL: &'static str = concat!("fanuc_am100ib ", env!("CARGO_PKG_VERSION"), " (Rust)");
    // 5: reference.source, the external reference inputs and the time they were set at.
    // 6: control.prediction.
    // 7: trajectory.program (a String) after the outputs' declarations.
    const STATE_FORMAT_VERSION: u32 = 7;
    // No states and no events: `fmi2CompletedIntegratorStep` has nothing to do.
    const MODEL_EXCHANGE: Option<ModelExchangeInfo> =
        Some(ModelExchangeInfo { event_indicators: 0, completed_integrator_step_not_needed: true });

    fn table() -> Table<Self> {
        let mut t = Table::new();
        let d = Settings::default();
        t.independent("time", VR_TIME).unit(u::TIME).description("simulation time").computed(|m: &Self| m.time);

        // The FMU state holds the parameters, then the inputs, each in declaration order
        // here, then the internal fields: reordering needs STATE_FORMAT_VERSION bumped. The
        // robot's parameters, declared as in the robot FMU.
        parameters::declare(&mut t, |m: &Self| &m.settings.robot, |m: &mut Self| &mut m.settings.robot);
        t.parameter("trajectory.experiment", VR_EXPERIMENT)
            .description(format!(
                "the paper's motion experiment 1..{EXPERIMENT_COUNT} (its start and stop angles); 0: from trajectory.start[i] to trajectory.stop[i]"
            ))
            .start(DEFAULT_EXPERIMENT)
            .rule(|no: i32| {
                if (0..=EXPERIMENT_COUNT as i32).contains(&no) {
                    Ok(())
                } else {
                    Err(format!("the paper's experiments are 1 to {EXPERIMENT_COUNT}, 0 uses trajectory.start/stop"))
                }
            })
            .stored(place!(|m: Self| m.settings.experiment));
        for (vr, what, pose) in [(VR_START, "start", d.start), (VR_STOP, "stop", d.stop)] {
            let place = match what {
                "start" => element_place!(|m: Self, i| m.settings.start[i]),
                _ => element_place!(|m: Self, i| m.settings.stop[i]),
            };
            t.parameter(&format!("trajectory.{what}[{{i}}]"), vr)
                .elements(N_JOINTS)
                .unit(u::ANGLE)
                .description_per_element(move |i| {
                    let joint = i + 1;
                    format!(
                        "{what} angle of J{joint}{} when trajectory.experiment = 0 [default: experiment 1's]",
                        j3_note(joint)
                    )
                })
                .start_per_element(move |i| pose[i])
                .stored_per_element(place);
        }
        t.parameter("trajectory.override", VR_OVERRIDE)
            .description("speed override in (0, 1]: every joint stays within override * its maximum speed joint[i].maxSpeed (1 = 100 %)")
            .start(d.override_fraction)
            .max(1.0)
            .rule(|x: f64| if x > 0.0 { Ok(()) } else { Err("must be in (0, 1]".into()) })
            .stored(place!(|m: Self| m.settings.override_fraction));
        for (vr, name, what, start, place) in [
            (
                VR_DWELL_BEFORE,
                "trajectory.dwellBefore",
                "rest at the start pose before the motion",
                d.dwell_before,
                place!(|m: Self| m.settings.dwell_before),
            ),
            (
                VR_DWELL_AFTER,
                "trajectory.dwellAfter",
                "rest at the stop pose after the motion",
                d.dwell_after,
                place!(|m: Self| m.settings.dwell_after),
            ),
        ] {
            t.parameter(name, vr).unit(u::TIME).description(what).start(start).min(0.0).stored(place);
        }
        t.parameter("control.bandwidth", VR_BANDWIDTH)
            .unit(u::FREQUENCY)
            .description("natural frequency f > 0 of the PD feedback, both poles of every axis at w = 2 pi f (critically damped): Kp = w^2, Kd = 2 w in acceleration units")
            .start(d.bandwidth)
            .rule(|hz: f64| if hz > 0.0 { Ok(()) } else { Err("must be > 0 Hz".into()) })
            .stored(place!(|m: Self| m.settings.bandwidth));
        t.parameter("control.prediction", VR_PREDICTION)
            .description("after each step, the torque for the robot's state predicted one step ahead with the controller's model \
(true: what a Jacobi master, which steps both FMUs before exchanging, applies next) or for the last measurement (false: \
a sequential master sets the next measurement before it reads the torque, so its results are the same to the bit, \
without the prediction's cost; also right for a master that steps the robot first and gives the controller the robot's \
outputs at the step's end)")
            .start(d.prediction)
            .stored(place!(|m: Self| m.settings.prediction));
        external::declare_source(&mut t, place!(|m: Self| m.settings.reference_source));
        t.calculated_parameter("trajectory.duration", VR_DURATION)
            .unit(u::TIME)
            .description("whole duration of the trajectory: dwell before, motion, dwell after")
            .computed(|m: &Self| m.duration());

        // Inputs: the robot's measurements.
        t.input("joint[{i}].angle", VR_JOINT_ANGLE)
            .elements(N_JOINTS)
            .unit(u::ANGLE)
            .description_per_element(|i| {
                let joint = i + 1;
                format!("measured angle of J{joint}{} (the robot's joint[{joint}].angle)", j3_note(joint))
            })
            .start(0.0)
            .stored_per_element(element_place!(|m: Self, i| m.joint_angle[i]));
        t.input("joint[{i}].speed", VR_JOINT_SPEED)
            .elements(N_JOINTS)
            .unit(u::ANGULAR_VELOCITY)
            .description_per_element(|i| {
                let joint = i + 1;
                format!("measured speed of J{joint}{} (the robot's joint[{joint}].speed)", j3_note(joint))
            })
            .start(0.0)
            .stored_per_element(element_place!(|m: Self, i| m.joint_speed[i]));
        external::declare_inputs(&mut t, |m: &Self| &m.external, |m: &mut Self| &mut m.external);

        // Outputs.
        // The torque depends on every input: the measurement, and the external reference (the
        // PD acts at once on either).
        let mut inputs: Vec<u32> =
            elements(VR_JOINT_ANGLE).zip(elements(VR_JOINT_SPEED)).flat_map(|(q, v)| [q, v]).collect();
        inputs.extend(external::inputs());
        t.output("drive[{i}].torque", VR_DRIVE_TORQUE)
            .elements(N_JOINTS)
            .unit(u::TORQUE)
            .description("driving torque for motor shaft {i} (the robot's drive[{i}].torque): inverse dynamics at the reference (rotor inertia included) through the gear, plus the friction model at the reference speed, plus PD feedback on the measured angles and speeds when they are set, after a step on the state predicted for the step's end (for a Jacobi master; control.prediction); within the drive's peak torque drive[{i}].peakTorque")
            .depends_on(inputs)
            .computed_per_element(|m: &Self, i| m.outputs.drive_torque[i]);
        t.output("reference[{i}].angle", VR_REFERENCE_ANGLE)
            .elements(N_JOINTS)
            .unit(u::ANGLE)
            .description_per_element(|i| {
                let joint = i + 1;
                format!("reference angle of J{joint}{}", j3_note(joint))
            })
            .depends_on_per_element(|i| external::inputs_of_axis(i).to_vec())
            .computed_per_element(|m: &Self, i| m.outputs.reference_angle[i]);
        t.output("reference[{i}].speed", VR_REFERENCE_SPEED)
            .elements(N_JOINTS)
            .unit(u::ANGULAR_VELOCITY)
            .description_per_element(|i| {
                let joint = i + 1;
                format!("reference speed of J{joint}{}", j3_note(joint))
            })
            .depends_on_per_element(|i| external::inputs_of_axis(i).to_vec())
            .computed_per_element(|m: &Self, i| m.outputs.reference_speed[i]);
        t.output("tracking[{i}].error", VR_TRACKING_ERROR)
            .elements(N_JOINTS)
            .unit(u::ANGLE)
            .description("tracking error of J{i}: reference[{i}].angle - joint[{i}].angle")
            .depends_on_per_element(|i| [&[element(VR_JOINT_ANGLE, i)][..], &external::inputs_of_axis(i)].concat())
            .computed_per_element(|m: &Self, i| m.outputs.tracking_error[i]);

        // Declared after the others so that the existing variables keep their places in the
        // modelDescription (ModelStructure indices) and the FMU state.
        program::declare(&mut t, place!(|m: Self| m.settings.program));
        // What the reference asks for in Cartesian terms, and the program's line.
        reference_tcp::declare(&mut t, |m: &Self| &m.outputs.reference_tcp);
        program::declare_line(&mut t, |m: &Self| m.outputs.program_line);

        t.internal("startTime", place!(|m: Self| m.start_time));
        t.internal("time", place!(|m: Self| m.time));
        t.internal("external.time", place!(|m: Self| m.external_time));
        t.internal("initialized", place!(|m: Self| m.initialized));
        t.internal_elements("loop.angle", N_JOINTS, element_place!(|m: Self, i| m.loop_state.angle[i]));
        t.internal_elements("loop.speed", N_JOINTS, element_place!(|m: Self, i| m.loop_state.speed[i]));
        t.internal_elements("loop.held", N_JOINTS, element_place!(|m: Self, i| m.loop_state.held[i]));
        t.internal_elements("loop.torque", N_JOINTS, element_place!(|m: Self, i| m.loop_state.torque[i]));
        t
    }

    fn default_experiment() -> (f64, f64, f64) {
        let stop = Settings::default()
            .controller(&mut Plans::default())
            .expect("the default settings are valid")
            .controller()
            .trajectory
            .duration();
        // Rounded to the microsecond so that the modelDescription shows 2.1, not 2.0999999999999996.
        (0.0, (stop * 1e6).round() / 1e6, 1e-3)
    }

    fn new() -> Self {
        let mut m = ControllerFmu {
            settings: Settings::default(),
            controller: None,
            loop_state: NO_LOOP,
            joint_angle: Vec6::zeros(),
            joint_speed: Vec6::zeros(),
            external: External::default(),
            external_time: 0.0,
            start_time: 0.0,
            time: 0.0,
            initialized: false,
            outputs: Outputs::NAN,
            plans: Plans::default(),
        };
        m.rebuild();
        m
    }

    fn values_changed(&mut self) {
        // After initialization only inputs can be set; before, every value counts.
        self.external_time = self.time;
        if self.initialized {
            let mut reference = None;
            if let Some(c) = &self.controller {
                let r = reference.insert(self.reference(c, self.time));
                c.measure_against(&mut self.loop_state, &self.joint_angle, &self.joint_speed, r);
            }
            self.refresh_outputs_with(reference);
        } else {
            self.rebuild();
        }
    }

    fn set_start_time(&mut self, start_time: f64) {
        self.start_time = start_time;
        self.time = start_time;
        self.external_time = start_time;
        self.rebuild();
    }

    fn report(&mut self, log: &mut dyn FnMut(&dyn std::fmt::Display)) {
        self.plans.report(log);
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.settings.controller(&mut self.plans).map_err(ModelError)?;
        if program::is_given(&self.settings.program) {
            self.plans.to_report();
        }
        self.rebuild();
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome {
        let mut reference = None;
        if let Some(c) = &self.controller {
            let r = reference.insert(self.reference(c, time + step));
            c.step_against(&mut self.loop_state, time, step, r);
        }
        self.time = time + step;
        self.refresh_outputs_with(reference);
        StepOutcome::Completed
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn restored(&mut self) -> Result<(), ModelError> {
        self.controller = match self.settings.controller(&mut self.plans) {
            Ok(c) => Some(c),
            Err(e) if self.initialized => return Err(ModelError(e)),
            Err(_) => None,
        };
        if self.initialized {
            // The loop's clock is the model's.
            (self.loop_state.start_time, self.loop_state.time) = (self.start_time, self.time);
        } else {
            self.loop_state = self.controller.as_ref().map_or(NO_LOOP, |c| self.start_state(c));
        }
        self.refresh_outputs();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::table::Phase::BeforeInitialization as Before;

    #[test]
    fn default_experiment_is_experiment_1_with_its_dwells() {
        let (start, stop, step) = ControllerFmu::default_experiment();
        assert_eq!((start, step), (0.0, 1e-3));
        assert!((stop - (0.1 + 1.5 + 0.5)).abs() < 1e-12, "{stop}");
        // The DefaultExperiment's stop time is the duration rounded to the microsecond.
        let duration: f64 = ControllerFmu::table().get(&ControllerFmu::new(), VR_DURATION, Before).unwrap();
        assert!((duration - stop).abs() <= 5e-7, "{duration} vs {stop}");
        assert_eq!(stop, 2.1);
    }

    #[test]
    fn refusals_name_the_variable_and_keep_the_value() {
        let t = ControllerFmu::table();
        let mut m = ControllerFmu::new();
        let e = t.set(&mut m, VR_OVERRIDE, 1.5, Before).unwrap_err().to_string();
        assert!(e.contains("trajectory.override = 1.5 refused"), "{e}");
        assert!(t.set(&mut m, VR_OVERRIDE, 0.0, Before).unwrap_err().to_string().contains("must be in (0, 1]"));
        assert!(t.set(&mut m, VR_BANDWIDTH, 0.0, Before).unwrap_err().to_string().contains("control.bandwidth"));
        assert!(t.set(&mut m, VR_DWELL_AFTER, -1.0, Before).unwrap_err().to_string().contains("trajectory.dwellAfter"));
        assert!(t
            .set(&mut m, element(VR_JOINT_ANGLE, 0), f64::NAN, Before)
            .unwrap_err()
            .to_string()
            .contains("joint[1].angle = NaN"));
        assert!(t
            .set(&mut m, element(VR_DRIVE_TORQUE, 0), 1.0, Before)
            .unwrap_err()
            .to_string()
            .contains("drive[1].torque is computed"));
        assert!(t
            .set(&mut m, VR_EXPERIMENT, 12, Before)
            .unwrap_err()
            .to_string()
            .contains("trajectory.experiment = 12"));
        assert_eq!(m, ControllerFmu::new());
        // A stop pose beyond the limits is refused when initialization ends.
        t.set(&mut m, VR_EXPERIMENT, 0, Before).unwrap();
        t.set(&mut m, element(VR_STOP, 4), 150f64.to_radians(), Before).unwrap();
        m.values_changed();
        assert!(t.get::<f64>(&m, VR_DURATION, Before).unwrap().is_nan());
        assert!(m.exit_initialization().unwrap_err().0.contains("stop angle of joint 5"));
    }

    /// Without the prediction a sequential master's torques (the inputs set before the
    /// torque is read) are the same to the bit; only the torque after a step, before new
    /// inputs, differs (the law on the last measurement instead of the predicted state).
    #[test]
    fn without_the_prediction_a_sequential_master_gets_the_same_torques() {
        let t = ControllerFmu::table();
        let run = |prediction: bool| {
            let mut m = ControllerFmu::new();
            t.set(&mut m, VR_PREDICTION, prediction, Before).unwrap();
            m.values_changed();
            m.set_start_time(0.0);
            m.exit_initialization().unwrap();
            let (mut measured, mut after_step) = (Vec::new(), Vec::new());
            for k in 0..300 {
                let time = k as f64 * 1e-3;
                // A measurement a little off the reference, so that the feedback acts.
                let reference = m.controller.as_ref().unwrap().controller().trajectory.sample(time);
                for i in 0..6 {
                    t.set(&mut m, element(VR_JOINT_ANGLE, i), reference.0[i] + 1e-3, Before).unwrap();
                    t.set(&mut m, element(VR_JOINT_SPEED, i), reference.1[i], Before).unwrap();
                }
                m.values_changed();
                measured.push(m.outputs.drive_torque);
                m.do_step(time, 1e-3);
                after_step.push(m.outputs.drive_torque);
            }
            (measured, after_step)
        };
        let (with, with_after) = run(true);
        let (without, without_after) = run(false);
        assert_eq!(with, without);
        assert_ne!(with_after, without_after);
    }

    #[test]
    fn serialized_state_round_trips() {
        let t = ControllerFmu::table();
        let mut m = ControllerFmu::new();
        t.set(&mut m, VR_EXPERIMENT, 3, Before).unwrap();
        t.set(&mut m, VR_OVERRIDE, 0.5, Before).unwrap();
        m.values_changed();
        m.set_start_time(0.25);
        m.exit_initialization().unwrap();
        t.set(&mut m, element(VR_JOINT_ANGLE, 1), 0.1, Before).unwrap();
        m.values_changed();
        m.do_step(0.25, 0.5);
        let mut bytes = Vec::new();
        t.serialize(&m, &mut bytes);
        let mut restored = ControllerFmu::new();
        t.deserialize(&bytes, &mut restored).unwrap();
        restored.restored().unwrap();
        assert_eq!(restored, m);
        assert!(t.deserialize(&bytes[1..], &mut ControllerFmu::new()).is_err());
    }

    /// A sequential master streaming the built-in trajectory as the external reference
    /// gets the built-in mode's torques to the bit at every communication point (the
    /// measurement a little off the reference, so that the feedback acts); after a step (the
    /// Jacobi torque) the carried-on reference differs from the trajectory's by the jerk
    /// term only.
    #[test]
    fn streaming_the_trajectory_gives_the_built_in_torques() {
        use fmi2_export::table::Phase::Initialized as Running;
        let t = ControllerFmu::table();
        let h = 1e-3;
        let mut built_in = ControllerFmu::new();
        built_in.set_start_time(0.0);
        built_in.exit_initialization().unwrap();
        let trajectory = built_in.controller.as_ref().unwrap().controller().trajectory.clone();
        let mut streamed = ControllerFmu::new();
        t.set(&mut streamed, external::VR_SOURCE, external::SOURCE_EXTERNAL, Before).unwrap();
        let start = trajectory.sample(0.0);
        for i in 0..6 {
            t.set(&mut streamed, element(external::VR_ANGLE, i), start.0[i], Before).unwrap();
        }
        streamed.values_changed();
        streamed.set_start_time(0.0);
        streamed.exit_initialization().unwrap();
        assert_eq!(streamed.outputs.drive_torque, built_in.outputs.drive_torque, "the start-up torque");
        let mut worst_after_step: f64 = 0.0;
        for k in 0..2100 {
            // The controller's clock, as a master's: the sum of the steps.
            let time = built_in.time;
            let (angle, speed, acceleration) = trajectory.sample(time);
            let measured = angle + Vec6::repeat(1e-4 * (k as f64 * 0.01).sin());
            for (m, external) in [(&mut built_in, false), (&mut streamed, true)] {
                for i in 0..6 {
                    t.set(m, element(VR_JOINT_ANGLE, i), measured[i], Running).unwrap();
                    t.set(m, element(VR_JOINT_SPEED, i), speed[i], Running).unwrap();
                    if external {
                        t.set(m, element(external::VR_ANGLE, i), angle[i], Running).unwrap();
                        t.set(m, element(external::VR_SPEED, i), speed[i], Running).unwrap();
                        t.set(m, element(external::VR_ACCELERATION, i), acceleration[i], Running).unwrap();
                    }
                }
                m.values_changed();
            }
            assert_eq!(streamed.outputs.drive_torque, built_in.outputs.drive_torque, "after the inputs at t = {time}");
            assert_eq!(streamed.outputs.reference_angle, built_in.outputs.reference_angle);
            built_in.do_step(time, h);
            streamed.do_step(time, h);
            worst_after_step =
                worst_after_step.max((streamed.outputs.drive_torque - built_in.outputs.drive_torque).amax());
        }
        // The carried-on reference misses jerk * h^3 / 6 in angle and jerk * h^2 / 2 in
        // speed: a few mN.m through the gains at the peak jerk of experiment 1.
        assert!(worst_after_step > 0.0 && worst_after_step < 0.05, "{worst_after_step} N.m");
    }

    const WELD: &str = include_str!("../../examples/programs/weld.ls");

    #[test]
    fn a_program_is_the_trajectory_between_the_dwells_and_its_notes_are_logged_once() {
        let t = ControllerFmu::table();
        let mut m = ControllerFmu::new();
        t.set(&mut m, program::VR_PROGRAM, WELD.to_owned(), Before).unwrap();
        m.values_changed();
        m.set_start_time(0.0);
        m.exit_initialization().unwrap();
        let plan = m.controller.as_ref().unwrap().controller().trajectory.plan().expect("a program").clone();
        let duration: f64 = t.get(&m, VR_DURATION, Before).unwrap();
        assert_eq!(duration, DEFAULT_DWELL_BEFORE + plan.duration() + DEFAULT_DWELL_AFTER);
        let mut logged = Vec::new();
        m.report(&mut |w| logged.push(w.to_string()));
        assert!(logged.iter().any(|w| w.contains("PAYLOAD")), "{logged:?}");
        m.report(&mut |w| panic!("logged twice: {w}"));
    }

    #[test]
    fn a_program_that_cannot_be_planned_is_refused_when_initialization_ends() {
        let t = ControllerFmu::table();
        let mut m = ControllerFmu::new();
        // P[4] 3 m away: out of reach.
        let far = WELD.replacen("X =   700.000  mm,\tY =    50.000", "X =  3700.000  mm,\tY =    50.000", 1);
        assert_ne!(far, WELD);
        t.set(&mut m, program::VR_PROGRAM, far, Before).unwrap();
        m.values_changed();
        let e = m.exit_initialization().unwrap_err().0;
        assert!(e.starts_with("trajectory.program line 9: "), "{e}");
    }

    #[test]
    fn a_source_other_than_0_or_1_is_refused_by_name() {
        let t = ControllerFmu::table();
        let mut m = ControllerFmu::new();
        let e = t.set(&mut m, external::VR_SOURCE, 2, Before).unwrap_err().to_string();
        assert!(e.contains("reference.source = 2"), "{e}");
        let e = t.set(&mut m, element(external::VR_ANGLE, 0), f64::INFINITY, Before).unwrap_err().to_string();
        assert!(e.contains("reference[1].external.angle"), "{e}");
        assert_eq!(m, ControllerFmu::new());
    }
}
