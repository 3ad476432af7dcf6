//! The controller FMU (`FanucAM100iBController`, [`ControllerFmu`]) in process, through
//! the generic C API `fmi2_export::api::*::<ControllerFmu>` (the same layer the exported
//! symbols of `fmus/controller/` forward to):
//! - the committed `modelDescription/FanucAM100iBController.xml` is the one the code
//!   renders, and the table follows FMI 2.0;
//! - experiment 1 in closed loop with the robot FMU (`api::*::<RobotFmu>`), 1 ms
//!   communication step, controller first and then the robot with its torques (the
//!   sequential master of `tests/physics/experiments.rs`): the torques are bit-identical to
//!   [`Controller::motor_torques`] on the same measurements, and the stop pose is
//!   reached within 0.05 deg on every joint;
//! - parameters by name (experiment, override, bandwidth), the calculated duration,
//!   refusals, and a serialized state that continues bit-identically;
//! - the robot's parameters, declared as in the robot FMU: each variant of `ssp/variants/`
//!   set on both FMUs reaches the stop pose within 0.001 deg and changes what it should
//!   (the payload the J2 and J3 motors' torques, the ceiling the sign of the holding
//!   torques); the payload on the robot only still works (0.178 deg off on J4); bad values
//!   are refused with the robot FMU's own messages.
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

use crate::fmi_host;

use am100ib::control::{max_speeds, ComputedTorque, Controller, Gains, Trajectory};
use am100ib::robot::{parameter_table, RobotParams, Vec6};
use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::parameters;
use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2_export::api;
use fmi2_export::model_description::{problems, render};
use fmi2_export::types::fmi2Status::*;
use fmi2_export::FmuModel;
use fmi_host::Fmu;

const H: f64 = 1e-3;

fn vr<M: FmuModel>(name: &str) -> u32 {
    M::variables().into_iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).value_reference
}

fn vrs<M: FmuModel>(pattern: &str) -> Vec<u32> {
    (1..=6).map(|i| vr::<M>(&pattern.replace("{}", &i.to_string()))).collect()
}

fn set_integer<M: FmuModel>(f: &Fmu<M>, vr: u32, value: i32) -> fmi2_export::types::fmi2Status {
    unsafe { api::set_integer::<M>(f.c, &vr, 1, &value) }
}

fn init<M: FmuModel>(f: &Fmu<M>) {
    unsafe {
        assert_eq!(api::setup_experiment::<M>(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK, "{}", f.last());
        assert_eq!(api::enter_initialization_mode::<M>(f.c), fmi2OK, "{}", f.last());
    }
}

fn exit<M: FmuModel>(f: &Fmu<M>) -> fmi2_export::types::fmi2Status {
    unsafe { api::exit_initialization_mode::<M>(f.c) }
}

#[test]
fn committed_model_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/FanucAM100iBController.xml");
    let committed = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {path} ({e}): run build/fmu and commit it"));
    assert!(
        committed == render::<ControllerFmu>(),
        "modelDescription/FanucAM100iBController.xml is stale: the variable table changed; run build/fmu and commit the file"
    );
}

#[test]
fn controller_variable_table_follows_fmi2() {
    assert_eq!(problems::<ControllerFmu>(), Vec::<String>::new());
    let names: Vec<String> = ControllerFmu::variables().into_iter().map(|v| v.name).collect();
    for n in [
        "drive[6].torque",
        "joint[1].angle",
        "joint[6].speed",
        "reference[3].angle",
        "reference[3].speed",
        "tracking[2].error",
        "trajectory.experiment",
        "trajectory.start[1]",
        "trajectory.stop[6]",
        "trajectory.override",
        "trajectory.dwellBefore",
        "trajectory.dwellAfter",
        "control.bandwidth",
        "trajectory.duration",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} missing");
    }
}

/// Experiment 1 in closed loop: the largest difference between the FMU's torques and the
/// library controller's on the same measurements.
#[test]
fn experiment_1_in_closed_loop_reaches_the_stop_pose() {
    let params = RobotParams::default();
    let trajectory = Trajectory::experiment(1, max_speeds(&params), 1.0, 0.1, 0.5).unwrap();
    let reference =
        Controller { trajectory: trajectory.clone(), law: ComputedTorque::new(&params, Gains::default()).unwrap() };
    let mut worst = 0.0f64;
    let run = closed_loop_with(&[], &[], |t, a, s, tau| {
        let expected = reference.motor_torques(t, &Vec6::from_column_slice(a), &Vec6::from_column_slice(s));
        worst = worst.max((Vec6::from_column_slice(tau) - expected).abs().max());
    });
    assert!((run.duration - trajectory.duration()).abs() < 1e-15, "{}", run.duration);
    // The DefaultExperiment's stop time is the duration rounded to the microsecond.
    assert!((run.duration - ControllerFmu::default_experiment().1).abs() <= 5e-7, "{}", run.duration);
    assert_eq!(worst, 0.0, "the FMU's torques are the library controller's");
    eprintln!("final error per joint (deg): {:?}", run.final_error_deg);
    assert!(run.final_error_deg.max() < 0.05, "{}", run.final_error_deg);
}

#[test]
fn parameters_duration_refusals_and_serialized_state() {
    let f = Fmu::<ControllerFmu>::new("c");
    init(&f);
    let duration = vr::<ControllerFmu>("trajectory.duration");
    let base = f.get_real(&[duration]).1[0];
    assert_eq!(f.set_real(&[vr::<ControllerFmu>("trajectory.override")], &[0.5]), fmi2OK);
    // Experiment 1 is set by J1: the motion (1.5 s at 100 %) takes twice as long at 50 %.
    assert!((f.get_real(&[duration]).1[0] - (base + 1.5)).abs() < 1e-12);
    // A refused set is an fmi2Error (the instance goes to Error): each on its own instance.
    let refused = Fmu::<ControllerFmu>::new("r1");
    assert_eq!(refused.set_real(&[vr::<ControllerFmu>("control.bandwidth")], &[-1.0]), fmi2Error);
    assert!(refused.last().contains("control.bandwidth = -1 refused"), "{}", refused.last());
    let refused = Fmu::<ControllerFmu>::new("r2");
    assert_eq!(set_integer(&refused, vr::<ControllerFmu>("trajectory.experiment"), 42), fmi2Error);
    assert!(refused.last().contains("trajectory.experiment = 42 refused"), "{}", refused.last());
    let refused = Fmu::<ControllerFmu>::new("r3");
    init(&refused);
    assert_eq!(set_integer(&refused, vr::<ControllerFmu>("trajectory.experiment"), 0), fmi2OK);
    assert_eq!(refused.set_real(&[vr::<ControllerFmu>("trajectory.stop[5]")], &[150f64.to_radians()]), fmi2OK);
    assert_eq!(exit(&refused), fmi2Error);
    assert!(refused.last().contains("stop angle of joint 5 is 150.0000 deg"), "{}", refused.last());
    assert_eq!(set_integer(&f, vr::<ControllerFmu>("trajectory.experiment"), 11), fmi2OK);
    assert_eq!(exit(&f), fmi2OK, "{}", f.last());

    let (angles, torques) = (vrs::<ControllerFmu>("joint[{}].angle"), vrs::<ControllerFmu>("drive[{}].torque"));
    let errors = vrs::<ControllerFmu>("tracking[{}].error");
    let refs = vrs::<ControllerFmu>("reference[{}].angle");
    assert_eq!(f.set_real(&angles, &[0.0, -0.6, 0.0, 0.0, 1.4, 0.0]), fmi2OK);
    for _ in 0..500 {
        assert_eq!(f.advance(H), fmi2OK);
    }
    let (_, r) = f.get_real(&refs);
    let (_, e) = f.get_real(&errors);
    assert_eq!(e[1], r[1] - -0.6);
    let saved = f.serialized_state();
    let g = Fmu::<ControllerFmu>::new("g");
    let mut s = std::ptr::null_mut();
    assert_eq!(g.deserialize(&saved, &mut s), fmi2OK, "{}", g.last());
    assert_eq!(unsafe { api::set_fmu_state::<ControllerFmu>(g.c, s) }, fmi2OK);
    assert_eq!(g.free_state(&mut s), fmi2OK);
    for inst in [&f, &g] {
        assert_eq!(inst.set_real(&angles, &[0.01, -0.5, 0.02, 0.0, 1.3, 0.1]), fmi2OK);
        assert_eq!(inst.advance(H), fmi2OK);
    }
    assert_eq!(
        f.get_real(&torques).1.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        g.get_real(&torques).1.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!(f.time(), g.time());
}

#[test]
fn the_robots_parameters_are_declared_as_in_the_robot_fmu() {
    // One declaration (fmu::parameters) for both FMUs: every row of the robot's parameter
    // table is the same variable in each, value reference, unit, description, start and
    // minimum included, and nothing else of the controller's is in their range.
    let robot = RobotFmu::variables();
    let controller = ControllerFmu::variables();
    let in_range = |v: &&fmi2_export::variables::Variable| parameters::value_references().contains(&v.value_reference);
    let shared: Vec<_> = robot.iter().filter(in_range).collect();
    assert_eq!(shared.len(), parameter_table().len());
    assert_eq!(controller.iter().filter(in_range).collect::<Vec<_>>(), shared);
    for (k, spec) in parameter_table().iter().enumerate() {
        assert_eq!(shared[k].name, spec.name);
        assert_eq!(shared[k].value_reference, parameters::VR_PARAMETER + k as u32);
    }
    // The hard stops are on or off in the controller's model as in the robot.
    let hard_stops = |vars: &[fmi2_export::variables::Variable]| {
        vars.iter().find(|v| v.value_reference == parameters::VR_HARD_STOPS).cloned().expect("hardStops.enabled")
    };
    assert_eq!(hard_stops(&controller), hard_stops(&robot));
    assert_eq!(hard_stops(&robot).name, "hardStops.enabled");
    // Their own variables have names of their own.
    for v in &controller {
        if !in_range(&v) {
            let same_name = robot.iter().find(|r| r.name == v.name);
            assert!(
                same_name.is_none_or(|r| r.value_reference == v.value_reference),
                "{} has the robot's name at another value reference",
                v.name
            );
        }
    }
}

/// The parameters of a variant shipped in ssp/variants/ (what the SSP binds to both FMUs).
fn variant(name: &str) -> Vec<(String, f64)> {
    let path = format!("{}/ssp/variants/{name}.ssv", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let rows: Vec<(String, f64)> = text
        .split("<ssv:Parameter name=\"")
        .skip(1)
        .map(|rest| {
            let (name, rest) = rest.split_once('"').unwrap();
            let value = rest.split("<ssv:Real value=\"").nth(1).unwrap().split('"').next().unwrap();
            (name.to_string(), value.parse().unwrap_or_else(|e| panic!("{path}: {name} = {value}: {e}")))
        })
        .collect();
    assert!(!rows.is_empty(), "{path} has no parameter");
    rows
}

fn set_by_name<M: FmuModel>(f: &Fmu<M>, values: &[(String, f64)]) {
    for (name, value) in values {
        assert_eq!(f.set_real(&[vr::<M>(name)], &[*value]), fmi2OK, "{name} = {value}: {}", f.last());
    }
}

/// A closed-loop run: the final error per joint (deg), the controller's torques at the
/// start (the law holding the start pose), the peak motor torques (N.m) and the
/// trajectory's duration (s).
struct Loop {
    final_error_deg: Vec6,
    start_torque: Vec6,
    peak_torque: Vec6,
    duration: f64,
}

/// The controller's trajectory in closed loop with the robot through both FMUs, 1 ms
/// communication step, controller first and then the robot with its torques (the
/// sequential master of `tests/physics/experiments.rs`), the robot started at the trajectory's start
/// pose; `robot_values` set on the robot and `controller_values` on the controller by name.
/// `each(t, angles, speeds, torques)` sees every communication point: the controller's
/// time, the robot's outputs it is given and the torques it answers.
fn closed_loop_with(
    robot_values: &[(String, f64)],
    controller_values: &[(String, f64)],
    mut each: impl FnMut(f64, &[f64], &[f64], &[f64]),
) -> Loop {
    let ctrl = Fmu::<ControllerFmu>::new("controller");
    let robot = Fmu::<RobotFmu>::new("robot");
    let (angles, speeds, torques) =
        (vrs::<RobotFmu>("joint[{}].angle"), vrs::<RobotFmu>("joint[{}].speed"), vrs::<RobotFmu>("drive[{}].torque"));
    let (c_angles, c_speeds, c_torques) = (
        vrs::<ControllerFmu>("joint[{}].angle"),
        vrs::<ControllerFmu>("joint[{}].speed"),
        vrs::<ControllerFmu>("drive[{}].torque"),
    );
    init(&ctrl);
    init(&robot);
    set_by_name(&ctrl, controller_values);
    set_by_name(&robot, robot_values);
    let (_, start) = ctrl.get_real(&vrs::<ControllerFmu>("trajectory.start[{}]"));
    let (_, stop) = ctrl.get_real(&vrs::<ControllerFmu>("trajectory.stop[{}]"));
    assert_eq!(robot.set_real(&vrs::<RobotFmu>("joint[{}].initialAngle"), &start), fmi2OK);
    assert_eq!(exit(&ctrl), fmi2OK, "{}", ctrl.last());
    assert_eq!(exit(&robot), fmi2OK, "{}", robot.last());
    let start_torque = Vec6::from_column_slice(&ctrl.get_real(&c_torques).1);
    let duration = ctrl.get_real(&[vr::<ControllerFmu>("trajectory.duration")]).1[0];
    let mut peak_torque = Vec6::zeros();
    for _ in 0..(duration / H).ceil() as usize {
        let (_, a) = robot.get_real(&angles);
        let (_, s) = robot.get_real(&speeds);
        assert_eq!(ctrl.set_real(&c_angles, &a), fmi2OK);
        assert_eq!(ctrl.set_real(&c_speeds, &s), fmi2OK);
        let (_, tau) = ctrl.get_real(&c_torques);
        each(ctrl.time(), &a, &s, &tau);
        peak_torque = peak_torque.zip_map(&Vec6::from_column_slice(&tau), |p, t| p.max(t.abs()));
        assert_eq!(robot.set_real(&torques, &tau), fmi2OK);
        assert_eq!(ctrl.advance(H), fmi2OK);
        assert_eq!(robot.advance(H), fmi2OK, "{}", robot.last());
    }
    let (_, a) = robot.get_real(&angles);
    let final_error_deg = (Vec6::from_column_slice(&a) - Vec6::from_column_slice(&stop)).abs().map(f64::to_degrees);
    Loop { final_error_deg, start_torque, peak_torque, duration }
}

#[test]
fn each_variant_known_to_both_reaches_the_stop_pose_and_changes_what_it_should() {
    let floor = closed_loop_with(&variant("floor"), &variant("floor"), |_, _, _, _| {});
    let payload = closed_loop_with(&variant("payload6kg"), &variant("payload6kg"), |_, _, _, _| {});
    let ceiling = closed_loop_with(&variant("ceiling"), &variant("ceiling"), |_, _, _, _| {});
    for (name, run) in [("floor", &floor), ("payload6kg", &payload), ("ceiling", &ceiling)] {
        eprintln!(
            "{name}: final error {:.2e} deg, holding torques at the start {:.4?} N.m, peaks {:.3?} N.m",
            run.final_error_deg.max(),
            run.start_torque.as_slice(),
            run.peak_torque.as_slice()
        );
        // The bound with the set known to both.
        assert!(run.final_error_deg.max() < 0.001, "{name}: {}", run.final_error_deg);
    }
    // The floor variant is the FMUs' defaults: the loop of the defaults, to the bit.
    let defaults = closed_loop_with(&[], &[], |_, _, _, _| {});
    assert_eq!(floor.start_torque, defaults.start_torque);
    assert_eq!(floor.final_error_deg, defaults.final_error_deg);
    // The payload loads the J2 and J3 motors: their peaks over the motion rise (6 kg at
    // up to ~1.4 m of the J2 axis is up to ~80 N.m at J2, ~0.5 N.m on its motor through
    // 150:1), and holding the start pose (experiment 1's, the forearm out over the wrist)
    // takes more of J3.
    for j in [1, 2] {
        assert!(
            payload.peak_torque[j] > 1.1 * floor.peak_torque[j],
            "J{}: {} vs {} N.m",
            j + 1,
            payload.peak_torque[j],
            floor.peak_torque[j]
        );
    }
    assert!(
        payload.start_torque[2] - floor.start_torque[2] > 0.1,
        "{} vs {}",
        payload.start_torque,
        floor.start_torque
    );
    // At rest on the start pose the torque is gravity's alone (the friction feedforward is
    // zero at rest): the ceiling reverses gravity, so every holding torque changes sign.
    assert!((ceiling.start_torque + floor.start_torque).norm() <= 1e-12 * floor.start_torque.norm());
    assert!(floor.start_torque.norm() > 0.1);
}

#[test]
fn a_controller_whose_robot_parameters_differ_from_the_robots_still_works() {
    // The 6 kg payload on the robot only (the controller keeps the defaults: no payload):
    // the PD holds the gravity error as a steady offset (no integral action), 0.178 deg on
    // J4 (the gains are accelerations, so an unmodelled torque tau leaves ~ M^-1 tau / Kp:
    // largest on the wrist, whose inertia is smallest against the payload's weight); the
    // loop stays stable and ends near the stop pose, not on it.
    let mismatch = closed_loop_with(&variant("payload6kg"), &[], |_, _, _, _| {});
    eprintln!(
        "payload on the robot only: final error {:.4} deg (J{}), per joint {:.4?}",
        mismatch.final_error_deg.max(),
        mismatch.final_error_deg.imax() + 1,
        mismatch.final_error_deg.as_slice()
    );
    assert!((0.05..0.5).contains(&mismatch.final_error_deg.max()), "{}", mismatch.final_error_deg);
    assert_eq!(mismatch.final_error_deg.imax(), 3, "J4: {}", mismatch.final_error_deg);
}

#[test]
fn the_controller_refuses_robot_parameters_with_the_robots_message() {
    for (name, value) in [("link[4].inertia.zz", 10.0), ("drive[3].peakTorque", 0.0), ("joint[2].lowerLimit", 3.0)] {
        let values = [(name.to_string(), value)];
        let robot = Fmu::<RobotFmu>::new("robot");
        let ctrl = Fmu::<ControllerFmu>::new("controller");
        init(&robot);
        init(&ctrl);
        set_by_name(&robot, &values);
        set_by_name(&ctrl, &values);
        assert_eq!(exit(&robot), fmi2Error);
        assert_eq!(exit(&ctrl), fmi2Error);
        let mut params = RobotParams::default();
        let spec = parameter_table().into_iter().find(|s| s.name == name).unwrap();
        params.set(&spec, value).unwrap();
        let message = params.validate().unwrap_err().to_string();
        assert!(robot.last().contains(&message), "{name}: {}", robot.last());
        assert!(ctrl.last().contains(&message), "{name}: {}", ctrl.last());
    }
    // No inertia on J6 at all (flange and rotor): a singular inertia matrix, refused by both.
    let massless: Vec<(String, f64)> =
        ["link[6].mass", "link[6].inertia.xx", "link[6].inertia.yy", "link[6].inertia.zz", "drive[6].rotorInertia"]
            .map(|n| (n.to_string(), 0.0))
            .to_vec();
    let robot = Fmu::<RobotFmu>::new("robot");
    let ctrl = Fmu::<ControllerFmu>::new("controller");
    init(&robot);
    init(&ctrl);
    set_by_name(&robot, &massless);
    set_by_name(&ctrl, &massless);
    assert_eq!(exit(&robot), fmi2Error);
    assert_eq!(exit(&ctrl), fmi2Error);
    assert!(robot.last().contains(parameters::SINGULAR_INERTIA_MATRIX), "{}", robot.last());
    assert!(ctrl.last().contains(parameters::SINGULAR_INERTIA_MATRIX), "{}", ctrl.last());
    // Out of a row's own range: refused at the set, by name and value, in both.
    let ctrl = Fmu::<ControllerFmu>::new("controller");
    assert_eq!(ctrl.set_real(&[vr::<ControllerFmu>("payload.mass")], &[-5.0]), fmi2Error);
    assert!(ctrl.last().contains("payload.mass = -5 refused"), "{}", ctrl.last());
}

#[test]
fn in_model_exchange_the_torque_at_the_start_time_is_the_start_up_rules_whatever_was_evaluated_before() {
    // The output is a function of the time and the inputs: a solver that evaluates at a
    // later time and comes back to the start time (a retried step, an event there) reads
    // the start torque again, not the law of the later evaluation.
    use fmi2_export::model_exchange as me;
    type C = ControllerFmu;
    let f = Fmu::<C>::new_model_exchange("controller me");
    f.init();
    assert_eq!(unsafe { me::enter_continuous_time_mode::<C>(f.c) }, fmi2OK);
    let torques = vrs::<C>("drive[{}].torque");
    let at_start = f.get_real(&torques).1;
    assert_eq!(unsafe { me::set_time::<C>(f.c, 0.3) }, fmi2OK);
    assert_eq!(f.set_real(&vrs::<C>("joint[{}].angle"), &[0.1; 6]), fmi2OK);
    assert_ne!(f.get_real(&torques).1, at_start, "the law on a measurement at 0.3 s");
    assert_eq!(unsafe { me::set_time::<C>(f.c, 0.0) }, fmi2OK);
    assert_eq!(f.get_real(&torques).1, at_start);
}

/// What `completedIntegratorStepNotNeeded="true"` promises: the call changes nothing and
/// asks for no event, whatever the time and the inputs.
#[test]
fn in_model_exchange_completed_integrator_step_does_nothing() {
    use fmi2_export::model_exchange as me;
    type C = ControllerFmu;
    assert!(C::MODEL_EXCHANGE.unwrap().completed_integrator_step_not_needed);
    let f = Fmu::<C>::new_model_exchange("controller me");
    f.init();
    assert_eq!(unsafe { me::enter_continuous_time_mode::<C>(f.c) }, fmi2OK);
    for (t, angle) in [(0.0, 0.0), (0.3, 0.1), (1.7, -0.4)] {
        assert_eq!(unsafe { me::set_time::<C>(f.c, t) }, fmi2OK);
        assert_eq!(f.set_real(&vrs::<C>("joint[{}].angle"), &[angle; 6]), fmi2OK);
        let before = f.serialized_state();
        let (mut enter, mut terminate) = (fmi2_export::types::fmi2True, fmi2_export::types::fmi2True);
        let status = unsafe {
            me::completed_integrator_step::<C>(f.c, fmi2_export::types::fmi2True, &mut enter, &mut terminate)
        };
        assert_eq!((status, enter, terminate), (fmi2OK, fmi2_export::types::fmi2False, fmi2_export::types::fmi2False));
        assert_eq!(f.serialized_state(), before, "at t = {t} s");
    }
}
