//! The controller FMU playing a Fanuc TP program (`trajectory.program`, a String parameter)
//! through the generic C API, against the library's plan of the same text
//! (`parse_tp`, `MotionPlan::new` for the default robot):
//! - weld.ls set and initialized: `trajectory.duration` is the plan's duration plus the
//!   dwells, `reference[i].angle`/`.speed` and `reference.tcp.*` the plan's samples to the bit
//!   at every step, `program.line` runs through the program's lines in order; the reader's
//!   warnings reach the log at initialization;
//! - a text the reader refuses is refused at `fmi2SetString` with the line and the reason,
//!   the value unchanged, and the instance goes on after `fmi2Reset`; a plan the robot cannot
//!   run (a position out of reach) is refused at `fmi2ExitInitializationMode` naming the line;
//! - "" (the start) is the experiment's bits; FMU states with a program save, restore and
//!   serialize to the same run.

use crate::fmi_host;

use am100ib::control::{parse_tp, MotionPlan, PlanLimits};
use am100ib::robot::{controller_to_physical, tcp_pose_from_controller, tcp_velocity, wpr_from_rotation, RobotParams};
use fanuc_am100ib::controller_fmu::{ControllerFmu, DEFAULT_DWELL_AFTER, DEFAULT_DWELL_BEFORE};
use fmi2_export::api;
use fmi2_export::types::fmi2Status::*;
use fmi_host::{vr_of, Fmu};

type C = ControllerFmu;
const WELD: &str = include_str!("../../examples/programs/weld.ls");
const H: f64 = 1e-3;

fn vr(name: &str) -> u32 {
    vr_of::<C>(name)
}

fn axes(pattern: &str) -> Vec<u32> {
    (1..=6).map(|i| vr(&pattern.replace("{i}", &i.to_string()))).collect()
}

const TCP: [&str; 7] = ["x", "y", "z", "w", "p", "r", "speed"];

fn tcp_vrs() -> Vec<u32> {
    TCP.iter().map(|q| vr(&format!("reference.tcp.{q}"))).collect()
}

fn line(f: &Fmu<C>) -> i32 {
    let (vr, mut value) = (vr("program.line"), 0);
    assert_eq!(unsafe { api::get_integer::<C>(f.c, &vr, 1, &mut value) }, fmi2OK, "{}", f.last());
    value
}

/// A controller with `program` set, initialized at t = 0.
fn playing(program: &str) -> Fmu<C> {
    let f = Fmu::<C>::new("program");
    assert_eq!(f.set_string(&[vr("trajectory.program")], &[program]), fmi2OK, "{}", f.last());
    f.init();
    f
}

fn weld_plan() -> MotionPlan {
    let program = parse_tp(WELD).unwrap();
    MotionPlan::new(&RobotParams::default(), &program.steps, &PlanLimits::default()).unwrap()
}

#[test]
fn weld_ls_plays_its_plan_to_the_bit_line_by_line() {
    let plan = weld_plan();
    let f = Fmu::<C>::new("weld");
    assert_eq!(f.set_string(&[vr("trajectory.program")], &[WELD]), fmi2OK, "{}", f.last());
    assert_eq!(f.debug_logging(true, &["logStatusWarning"]), fmi2OK);
    f.init();
    assert_eq!(f.string(vr("trajectory.program")), WELD);
    let warnings = f.warnings();
    for skipped in ["PAYLOAD[1]", "Arc Start[1]", "Arc End[1]"] {
        assert!(warnings.iter().any(|w| w.contains("trajectory.program") && w.contains(skipped)), "{warnings:?}");
    }
    let duration = f.real(vr("trajectory.duration"));
    assert_eq!(duration, DEFAULT_DWELL_BEFORE + plan.duration() + DEFAULT_DWELL_AFTER);

    let (angles, speeds, tcp) = (axes("reference[{i}].angle"), axes("reference[{i}].speed"), tcp_vrs());
    let params = RobotParams::default();
    let mut lines = vec![line(&f)];
    let mut checked = 0;
    while f.time() < duration {
        assert_eq!(f.advance(H), fmi2OK, "{}", f.last());
        let t = f.time();
        let (q, v, _) = plan.sample(t - DEFAULT_DWELL_BEFORE);
        assert_eq!(f.get_real(&angles).1, q.as_slice(), "reference angles at t = {t}");
        assert_eq!(f.get_real(&speeds).1, v.as_slice(), "reference speeds at t = {t}");
        if lines.len() > 1 && checked % 50 == 0 {
            let pose = tcp_pose_from_controller(&params, &q);
            let (linear, _) = tcp_velocity(&params, &controller_to_physical(&q), &controller_to_physical(&v));
            let wpr = wpr_from_rotation(&pose.rotation);
            let expected = [pose.position.x, pose.position.y, pose.position.z, wpr.x, wpr.y, wpr.z, linear.norm()];
            assert_eq!(f.get_real(&tcp).1, expected, "reference.tcp.* at t = {t}");
            assert_eq!(pose.position, plan.tcp_pose(t - DEFAULT_DWELL_BEFORE).position);
        }
        checked += 1;
        let now = line(&f);
        if now != *lines.last().unwrap() {
            lines.push(now);
        }
    }
    // 0 in the dwells; the J P[1] of line 4 places the robot (no move).
    assert_eq!(lines, [0, 5, 6, 9, 10, 11, 14, 15, 16, 0]);
    // On the first seam (line 9) the reference's TCP runs at the programmed 10 mm/s.
    let seam = plan.moves().find(|m| m.line == 9).unwrap();
    let mid = DEFAULT_DWELL_BEFORE + 0.5 * (seam.start_time + seam.end_time);
    let f = playing(WELD);
    while f.time() < mid {
        assert_eq!(f.advance(H), fmi2OK);
    }
    assert_eq!(line(&f), 9);
    let speed = f.real(vr("reference.tcp.speed"));
    assert!((speed - 0.010).abs() < 1e-8, "{speed} m/s");
    assert!(
        (f.real(vr("reference.tcp.x")) - 0.700).abs() < 1e-9
            && (f.real(vr("reference.tcp.p")).to_degrees() + 45.0).abs() < 1e-9
    );
}

#[test]
fn a_text_the_reader_refuses_is_refused_at_the_set_and_the_instance_goes_on() {
    let f = Fmu::<C>::new("bad program");
    let bad = WELD.replace("  14:  WAIT    .50(sec) ;", "  14:  R[1]=5 ;");
    assert_ne!(bad, WELD);
    f.refused(
        f.set_string(&[vr("trajectory.program")], &[&bad]),
        &[
            "trajectory.program = \"/PROG  WELD_L_SEAM\\n/ATTR",
            "refused: file line",
            "program line 14",
            "nothing was set",
        ],
    );
    assert_eq!(f.string(vr("trajectory.program")), "", "the value is unchanged");
    assert_eq!(f.reset(), fmi2OK, "{}", f.last());
    assert_eq!(f.set_string(&[vr("trajectory.program")], &[WELD]), fmi2OK, "{}", f.last());
    f.init();
    assert_eq!(f.advance(H), fmi2OK);
}

#[test]
fn a_program_the_robot_cannot_run_is_refused_at_the_end_of_initialization_naming_the_line() {
    let f = Fmu::<C>::new("out of reach");
    // P[4], the corner of line 9, 3 m out.
    let far = WELD.replacen("X =   700.000  mm,\tY =    50.000", "X =  3700.000  mm,\tY =    50.000", 1);
    assert_ne!(far, WELD);
    assert_eq!(f.set_string(&[vr("trajectory.program")], &[&far]), fmi2OK, "the reader takes it: {}", f.last());
    assert_eq!(f.setup(), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert!(f.real(vr("trajectory.duration")).is_nan(), "no plan, no duration");
    f.refused(f.exit(), &["fmi2ExitInitializationMode: trajectory.program line 9: "]);
}

#[test]
fn no_program_is_the_experiment_to_the_bit() {
    let with_empty = playing("");
    let default = Fmu::<C>::initialized("default");
    let (a, b) = (axes("drive[{i}].torque"), axes("joint[{i}].angle"));
    for k in 0..300 {
        let measured: Vec<f64> = (0..6).map(|i| 0.01 * ((k + i) as f64 * 0.1).sin()).collect();
        for f in [&with_empty, &default] {
            assert_eq!(f.set_real(&b, &measured), fmi2OK);
        }
        assert_eq!(with_empty.all_real_bits(), default.all_real_bits(), "step {k}");
        assert_eq!(with_empty.get_real(&a), default.get_real(&a));
        assert_eq!((line(&with_empty), line(&default)), (0, 0));
        for f in [&with_empty, &default] {
            assert_eq!(f.advance(H), fmi2OK);
        }
    }
}

#[test]
fn fmu_states_with_a_program_save_restore_and_serialize() {
    let f = playing(WELD);
    let steps = |f: &Fmu<C>, n: usize| -> Vec<Vec<u64>> {
        (0..n)
            .map(|_| {
                assert_eq!(f.advance(0.01), fmi2OK);
                let mut bits = f.all_real_bits();
                bits.push(line(f) as u64);
                bits
            })
            .collect()
    };
    steps(&f, 290); // to 2.9 s: the first seam (line 9) has begun
    let mut saved = f.snapshot();
    let bytes = f.serialize(saved);
    let expected = steps(&f, 100);
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(steps(&f, 100), expected, "restored in the same instance");
    assert_eq!(f.free_state(&mut saved), fmi2OK);
    let other = Fmu::<C>::new("restored");
    other.restore_serialized(&bytes);
    assert_eq!(other.string(vr("trajectory.program")), WELD);
    assert_eq!(steps(&other, 100), expected, "deserialized in another instance");
    assert_eq!(other.serialized_state(), f.serialized_state(), "the same state after the same steps");
}
