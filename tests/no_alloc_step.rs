//! The step loop of a co-simulation master allocates nothing on the heap:
//! after initialization, `fmi2SetReal` (inputs), `fmi2DoStep` (h = 0.01, ten
//! RK4 substeps at the default solver.step) and `fmi2GetReal` (every Real)
//! with logging off; nor does a model-exchange solver's inner loop (`fmi2SetTime`,
//! `fmi2SetContinuousStates`, `fmi2GetDerivatives`, `fmi2GetEventIndicators`,
//! `fmi2CompletedIntegratorStep`), through an impact and its events. A counting global allocator (this test binary only)
//! counts the allocations made by the measuring thread.
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

// The FMI host, of which this binary uses a part; tests/fmi uses all of it (and reports what is dead).
#[path = "support/fmi_host.rs"]
#[allow(dead_code)]
mod fmi_host;

#[path = "support/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocations_in;
use fmi2_export::types::fmi2Status::fmi2OK;
use fmi_host::{real_vrs, vr_of};
type R = fanuc_am100ib::robot_fmu::RobotFmu;
type Fmu = fmi_host::Fmu<R>;

#[test]
fn the_counter_sees_allocations() {
    assert!(allocations_in(|| drop(std::hint::black_box(vec![1u8; 16]))) >= 1);
    assert_eq!(
        allocations_in(|| {
            std::hint::black_box([0u8; 16]);
        }),
        0
    );
}

#[test]
fn set_inputs_step_get_outputs_allocates_nothing() {
    let fmu = Fmu::initialized("no-alloc");
    let inputs: Vec<u32> = (1..=6)
        .flat_map(|i| [vr_of::<R>(&format!("drive[{i}].torque")), vr_of::<R>(&format!("drive[{i}].friction"))])
        .collect();
    let outputs = real_vrs::<R>();
    let mut values = vec![0.0; inputs.len()];
    let mut out = vec![0.0; outputs.len()];
    let single = [inputs[0]];
    let mut status = Vec::with_capacity(1000);
    const STEPS: usize = 200;

    let n = allocations_in(|| {
        for k in 0..STEPS {
            for (j, v) in values.iter_mut().enumerate() {
                *v = 0.5 * ((k + j) as f64 * 0.1).sin();
            }
            status.push(fmu.set_real(&inputs, &values));
            status.push(fmu.set_real(&single, &values[..1]));
            status.push(fmu.step(fmu.time(), 0.01));
            status.push(fmu.get_real_into(&outputs, &mut out));
        }
    });
    assert!(status.iter().all(|s| *s == fmi2OK), "{}", fmu.last());
    assert_eq!(status.len(), 4 * STEPS);
    assert!((fmu.time() - 0.01 * STEPS as f64).abs() < 1e-9);
    assert!(out.iter().all(|x| x.is_finite()));
    assert_eq!(n, 0, "{n} heap allocations in {STEPS} set/step/get rounds");
}

#[test]
fn saturation_episodes_with_logging_off_allocate_nothing() {
    // A torque beyond the peak every other step: an episode begins 50 times, unlogged.
    let fmu = Fmu::initialized("no-alloc-saturation");
    let torque = [vr_of::<R>("drive[4].torque")];
    let mut status = Vec::with_capacity(200);
    let n = allocations_in(|| {
        for k in 0..100 {
            status.push(fmu.set_real(&torque, &[if k % 2 == 0 { 10.0 } else { 0.0 }]));
            status.push(fmu.step(fmu.time(), 0.001));
        }
    });
    assert!(status.iter().all(|s| *s == fmi2OK), "{}", fmu.last());
    assert_eq!(n, 0, "{n} heap allocations in 100 set/step rounds, 50 of them saturating");
}

#[test]
fn steps_through_a_hard_stop_impact_allocate_nothing() {
    // J2 driven into its upper stop: switches located, contact steps cut into pieces.
    let fmu = Fmu::new("no-alloc-impact");
    let upper = am100ib::robot::RobotParams::default().limits[1].upper;
    assert_eq!(fmu.set_real(&[vr_of::<R>("joint[2].initialAngle")], &[upper - 0.05]), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set_real(&[vr_of::<R>("drive[2].torque")], &[2.0]), fmi2OK);
    let mut status = Vec::with_capacity(100);
    let n = allocations_in(|| {
        for _ in 0..50 {
            status.push(fmu.step(fmu.time(), 0.01));
        }
    });
    assert!(status.iter().all(|s| *s == fmi2OK), "{}", fmu.last());
    assert!(fmu.real(vr_of::<R>("stops.work")) < -1.0, "the run must hit the stop");
    assert_eq!(n, 0, "{n} heap allocations in 50 steps through an impact");
}

#[test]
fn saving_into_an_existing_fmu_state_and_restoring_allocates_nothing() {
    let fmu = Fmu::initialized("no-alloc-state");
    let torque = [vr_of::<R>("drive[2].torque")];
    let mut state = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut state), fmi2OK);
    let mut status = Vec::with_capacity(1000);
    let n = allocations_in(|| {
        for k in 0..100 {
            // A master that keeps one rollback point and retries every step once.
            status.push(fmu.get_state(&mut state));
            status.push(fmu.set_real(&torque, &[k as f64 * 0.01]));
            status.push(fmu.step(fmu.time(), 0.01));
            status.push(fmu.set_state(state));
            status.push(fmu.step(fmu.time(), 0.01));
        }
    });
    assert!(status.iter().all(|s| *s == fmi2OK), "{}", fmu.last());
    assert!((fmu.time() - 1.0).abs() < 1e-9);
    assert_eq!(fmu.free_state(&mut state), fmi2OK);
    assert_eq!(n, 0, "{n} heap allocations with fmi2GetFMUstate into an existing state and fmi2SetFMUstate");
}

#[test]
fn a_model_exchange_solver_loop_through_an_impact_allocates_nothing() {
    use fanuc_am100ib::robot_fmu::RobotFmu;
    use fmi2_export::model_exchange as me;
    use fmi2_export::types::*;
    let fmu = Fmu::new_model_exchange("no-alloc-me");
    let upper = am100ib::robot::RobotParams::default().limits[1].upper;
    // J2 at 2 rad/s, 10 mrad before its upper limit: in the stop after 5 ms.
    assert_eq!(
        fmu.set_real(&[vr_of::<R>("joint[2].initialAngle"), vr_of::<R>("joint[2].initialSpeed")], &[upper - 0.01, 2.0]),
        fmi2OK
    );
    fmu.init();
    assert_eq!(fmu.set_real(&[vr_of::<R>("drive[2].torque")], &[2.0]), fmi2OK);
    assert_eq!(unsafe { me::enter_continuous_time_mode::<RobotFmu>(fmu.c) }, fmi2OK);
    let (mut x, mut dx, mut z) = ([0.0; 17], [0.0; 17], [0.0; 12]);
    let mut info = fmi2EventInfo::default();
    let mut status = Vec::with_capacity(20_000);
    let mut events = 0;
    let h = 1e-5;
    let n = allocations_in(|| unsafe {
        status.push(me::get_continuous_states::<RobotFmu>(fmu.c, x.as_mut_ptr(), 17));
        for k in 0..2000 {
            status.push(me::set_time::<RobotFmu>(fmu.c, k as f64 * h));
            status.push(me::get_derivatives::<RobotFmu>(fmu.c, dx.as_mut_ptr(), 17));
            for i in 0..17 {
                x[i] += h * dx[i];
            }
            status.push(me::set_continuous_states::<RobotFmu>(fmu.c, x.as_ptr(), 17));
            status.push(me::get_event_indicators::<RobotFmu>(fmu.c, z.as_mut_ptr(), z.len()));
            let (mut event, mut terminate) = (0, 0);
            status.push(me::completed_integrator_step::<RobotFmu>(fmu.c, fmi2True, &mut event, &mut terminate));
            if event == fmi2True {
                events += 1;
                status.push(me::enter_event_mode::<RobotFmu>(fmu.c));
                status.push(me::new_discrete_states::<RobotFmu>(fmu.c, &mut info));
                status.push(me::enter_continuous_time_mode::<RobotFmu>(fmu.c));
            }
        }
    });
    assert!(status.iter().all(|s| *s == fmi2OK), "{}", fmu.last());
    assert!(events >= 1, "the run must switch a stop branch");
    assert!(fmu.real(vr_of::<R>("stops.work")) < 0.0, "the run must hit the stop");
    assert_eq!(n, 0, "{n} heap allocations in 2000 model-exchange solver steps with {events} events");
}

#[test]
fn the_jacobian_the_singularity_distances_and_the_inverse_kinematics_allocate_nothing() {
    use am100ib::robot::{
        all_solutions, configuration_of, inverse_kinematics, singularity_distances, tcp_jacobian,
        tcp_jacobian_from_controller, tcp_pose_from_controller, RobotParams, Vec6,
    };
    let params = RobotParams::default();
    let mut sum = 0.0;
    let n = allocations_in(|| {
        for k in 0..100 {
            let q = Vec6::from_fn(|i, _| 0.01 * (k + i) as f64);
            sum += tcp_jacobian(&params, &q)[(0, 0)] + tcp_jacobian_from_controller(&params, &q)[(2, 1)];
            let s = singularity_distances(&params, &q);
            sum += s.wrist + s.elbow + s.shoulder;
            let pose = tcp_pose_from_controller(&params, &q);
            sum += all_solutions(&params, &pose).as_slice().len() as f64;
            sum += inverse_kinematics(&params, &pose, &configuration_of(&params, &q)).map_or(0.0, |j| j[0]);
        }
    });
    assert!(sum.is_finite());
    assert_eq!(n, 0, "{n} heap allocations in 100 Jacobians, singularity distances and inverse kinematics");
}

#[test]
fn evaluating_a_planned_program_allocates_nothing() {
    use am100ib::control::{Motion, MotionPlan, PlanLimits, ProgramStep, Speed, Target, Termination};
    use am100ib::robot::{configuration_of, tcp_pose_from_controller, RobotParams, Vec3, Vec6};
    let params = RobotParams::default();
    let home = Vec6::new(0.0, 0.17, -0.17, 0.0, -1.05, 0.0);
    let target = |dx: f64, dy: f64| {
        let mut pose = tcp_pose_from_controller(&params, &home);
        pose.position += Vec3::new(dx, dy, 0.0);
        Target::Pose { pose, configuration: configuration_of(&params, &home) }
    };
    let step = |line, motion, speed, termination| ProgramStep { line, motion, speed, termination };
    let steps = [
        step(1, Motion::Joint(Target::Joints(home)), Speed::Percent(100.0), Termination::Fine),
        step(2, Motion::Linear(target(0.05, 0.0)), Speed::Linear(0.1), Termination::Cnt(50)),
        step(
            3,
            Motion::Circular { via: target(0.07, 0.02), to: target(0.05, 0.04) },
            Speed::Linear(0.1),
            Termination::Fine,
        ),
        step(4, Motion::Joint(Target::Joints(home)), Speed::Percent(20.0), Termination::Fine),
    ];
    let plan = MotionPlan::new(&params, &steps, &PlanLimits::default()).unwrap();
    let mut sum = 0.0;
    let n = allocations_in(|| {
        for k in 0..500 {
            let r = plan.sample(plan.duration() * k as f64 / 500.0);
            sum += r.0[0] + r.1[1] + r.2[2];
        }
    });
    assert!(sum.is_finite());
    assert_eq!(n, 0, "{n} heap allocations in 500 samples of a planned program");
}

/// The controller FMU playing weld.ls in a sequential master's rounds (the 12 measured
/// inputs set, every Real and `program.line` read, a 1 ms step), from the approach through
/// the first seam's start: the reference, its TCP and the program line cost no allocation.
#[test]
fn the_controller_fmu_playing_a_program_allocates_nothing() {
    type C = fanuc_am100ib::controller_fmu::ControllerFmu;
    let fmu = fmi_host::Fmu::<C>::new("no-alloc controller");
    let program = include_str!("../examples/programs/weld.ls");
    assert_eq!(fmu.set_string(&[vr_of::<C>("trajectory.program")], &[program]), fmi2OK, "{}", fmu.last());
    fmu.init();
    let names = |patterns: [&str; 2]| -> Vec<u32> {
        patterns.iter().flat_map(|p| (1..=6).map(move |i| vr_of::<C>(&p.replace("{i}", &i.to_string())))).collect()
    };
    let inputs = names(["joint[{i}].angle", "joint[{i}].speed"]);
    let references = names(["reference[{i}].angle", "reference[{i}].speed"]);
    let outputs = real_vrs::<C>();
    let line = [vr_of::<C>("program.line")];
    let (mut values, mut out, mut lines) = (vec![0.0; inputs.len()], vec![0.0; outputs.len()], vec![0]);
    let mut status = Vec::with_capacity(5000);
    let mut seen = Vec::with_capacity(1000);
    // From 2.0 s (the J move of line 5, to 2.26 s) to 3.0 s (the L moves of lines 6 and 9).
    for _ in 0..2000 {
        assert_eq!(fmu.advance(1e-3), fmi2OK);
    }
    let n = allocations_in(|| {
        for _ in 0..1000 {
            status.push(fmu.get_real_into(&references, &mut values));
            status.push(fmu.set_real(&inputs, &values));
            status.push(fmu.get_real_into(&outputs, &mut out));
            status.push(unsafe { fmi2_export::api::get_integer::<C>(fmu.c, line.as_ptr(), 1, lines.as_mut_ptr()) });
            seen.push(lines[0]);
            status.push(fmu.step(fmu.time(), 1e-3));
        }
    });
    assert!(status.iter().all(|s| *s == fmi2OK), "{}", fmu.last());
    assert!(out.iter().all(|x| x.is_finite()));
    seen.dedup();
    assert_eq!(seen, [5, 6, 9], "the lines run");
    assert_eq!(n, 0, "{n} heap allocations in 1000 rounds of the controller playing weld.ls");
}
