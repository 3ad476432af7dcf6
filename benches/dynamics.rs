//! Speed of the dynamics algorithms, of one integration step and of the FMU's step through
//! its C API.
//! Run: `cargo bench --bench dynamics` (figures in PERFORMANCE.md and docs/speed.md).
//! `forward_dynamics`, `inverse_dynamics`, `rk4_step` and `advance` are entry points and run the
//! AVX2 compilation on a CPU that has it (crates/am100ib/src/cpu.rs); the others are kernels called
//! directly, i.e. the baseline compilation.
//!
//! `controller_round_*` time the controller's side of a 1 ms communication round (set the
//! measurement, step: the law, the prediction one step ahead with its model, the law again)
//! on experiment 1 and on the shipped weld program mid-seam, beside the robot's `rk4_step`;
//! `program_sample` and `inverse_kinematics` are the program's share of it.
//! `controller_fmu_round_*` are the same rounds through the controller FMU's C API (the
//! FMI layer and the FMU's outputs on top).
//!
//! `fmi2_do_step_1ms` minus `rk4_step` is the fixed cost of a communication step: the FMI
//! layer and whatever the model does besides integrating. Both start from the same state
//! under the same inputs, so the 1 ms `fmi2DoStep` (at the default `solver.step` of 1 ms)
//! integrates the RK4 step that `rk4_step` times.

use std::time::{Duration, Instant};

use am100ib::robot::{
    algorithms::{aba, joint_inertia, ldlt_solve, mass_matrix, rnea},
    drive_state, forward_dynamics, forward_dynamics_crba, inverse_dynamics, physical_to_controller, MotorInputs,
    RobotParams, RobotSystem, Vec6,
};
use am100ib::sim::{advance, rk4_step, State};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi2_export::types::{fmi2FMUstate, fmi2Status::fmi2OK, fmi2True};
use fmi2_export::variables::{Causality, VarType};

// The FMI host, of which this binary uses a part; tests/fmi uses all of it (and reports what is dead).
#[path = "../tests/support/fmi_host.rs"]
#[allow(dead_code)]
mod fmi_host;
use fmi_host::{variables, vr_of};
type R = fanuc_am100ib::robot_fmu::RobotFmu;
type Fmu = fmi_host::Fmu<R>;

// The 34 exported `fmi2*` symbols of the robot, as the FMU's cdylib (fmus/robot/) defines them.
fmi2_export::export_fmi2!(fanuc_am100ib::robot_fmu::RobotFmu);

#[path = "../tests/support/profile_start.rs"]
mod profile_start;
use profile_start::{ANGLES, INPUTS, SPEEDS, STEPS_PER_RESTORE};

fn bench(c: &mut Criterion) {
    let system = RobotSystem::new(RobotParams::default());
    let model = &system.model;
    let (q, qd) = (ANGLES, SPEEDS);
    let qdd = Vec6::new(1.0, 2.0, -1.0, 3.0, 0.5, -2.0);
    let tau = Vec6::new(100.0, -200.0, 50.0, 5.0, 3.0, 1.0);
    c.bench_function("forward_dynamics", |b| {
        b.iter(|| forward_dynamics(model, black_box(&q), black_box(&qd), black_box(&tau)))
    });
    c.bench_function("forward_dynamics_crba", |b| {
        b.iter(|| forward_dynamics_crba(model, black_box(&q), black_box(&qd), black_box(&tau)))
    });
    c.bench_function("aba", |b| b.iter(|| aba(model, black_box(&q), black_box(&qd), black_box(&tau))));
    c.bench_function("inverse_dynamics", |b| {
        b.iter(|| inverse_dynamics(model, black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    c.bench_function("rnea_with_rotations", |b| {
        b.iter(|| {
            let rot = model.rotations(black_box(&q));
            rnea(model, &rot, black_box(&qd), black_box(&qdd), &model.gravity)
        })
    });
    c.bench_function("mass_matrix_with_rotations", |b| b.iter(|| mass_matrix(model, &model.rotations(black_box(&q)))));
    c.bench_function("joint_rotations", |b| b.iter(|| model.rotations(black_box(&q))));
    let m = joint_inertia(model, &model.rotations(&q));
    c.bench_function("ldlt_solve", |b| b.iter(|| ldlt_solve(black_box(&m), black_box(&tau))));
    let state = State::at_rest(q, qd);
    let inputs = INPUTS;
    c.bench_function("drive_state", |b| b.iter(|| drive_state(&system.params, black_box(&qd), black_box(&inputs))));
    c.bench_function("system_evaluate", |b| b.iter(|| system.evaluate(black_box(&q), black_box(&qd), &inputs)));
    c.bench_function("rk4_step", |b| b.iter(|| rk4_step(&system, black_box(&state), &inputs, 1e-3)));
    // What one fmi2DoStep of 10 ms integrates at the default solver.step of 1 ms.
    c.bench_function("advance_10ms_at_1ms", |b| {
        b.iter(|| {
            let mut s = black_box(state);
            advance(&system, &mut s, 0.0, 0.01, 1e-3, &inputs).unwrap();
            s
        })
    });
    fmi2_steps(c, &state, &inputs);
    // The same robot on the dense compilation, as for a parameter set that breaks the
    // AM100iB's known zeros (crates/am100ib/src/robot/structure.rs).
    let mut dense = RobotSystem::new(RobotParams::default());
    dense.model = dense.model.clone().with_dense_structure();
    c.bench_function("forward_dynamics_dense", |b| {
        b.iter(|| forward_dynamics(&dense.model, black_box(&q), black_box(&qd), black_box(&tau)))
    });
    c.bench_function("inverse_dynamics_dense", |b| {
        b.iter(|| inverse_dynamics(&dense.model, black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    c.bench_function("rk4_step_dense", |b| b.iter(|| rk4_step(&dense, black_box(&state), &inputs, 1e-3)));
}

/// An initialized robot instance at `state` (physical angles and speeds) under `inputs`,
/// with an FMU state of that point to restore.
fn instance_at(state: &State, inputs: &MotorInputs) -> (Fmu, fmi2FMUstate) {
    let fmu = Fmu::new("bench");
    let axes = |name: &str| (1..=6).map(|i| vr_of::<R>(&name.replace("{i}", &i.to_string()))).collect::<Vec<_>>();
    let start = |v: Vec6| v.iter().copied().collect::<Vec<f64>>();
    assert_eq!(fmu.set_real(&axes("joint[{i}].initialAngle"), &start(physical_to_controller(&state.q))), fmi2OK);
    assert_eq!(fmu.set_real(&axes("joint[{i}].initialSpeed"), &start(physical_to_controller(&state.v))), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set_real(&axes("drive[{i}].torque"), &start(inputs.drive_torque)), fmi2OK);
    assert_eq!(fmu.set_real(&axes("drive[{i}].friction"), &start(inputs.friction_torque)), fmi2OK);
    let mut saved = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut saved), fmi2OK);
    (fmu, saved)
}

/// Time `iters` rounds of `round` (given the instance's time), restoring the start state
/// every [`STEPS_PER_RESTORE`] rounds outside the timed part.
fn timed_rounds<M: fmi2_export::FmuModel>(
    fmu: &fmi_host::Fmu<M>,
    saved: fmi2FMUstate,
    iters: u64,
    mut round: impl FnMut(f64),
) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        let n = left.min(STEPS_PER_RESTORE as u64);
        assert_eq!(fmu.set_state(saved), fmi2OK);
        let mut t = fmu.time();
        let t0 = Instant::now();
        for _ in 0..n {
            round(t);
            t += 1e-3;
        }
        total += t0.elapsed();
        left -= n;
    }
    total
}

/// The 1 ms communication step through the exported C API, from the state and inputs of
/// `rk4_step`: alone, as a master's round (the 12 inputs set, the step, the 12 joint
/// angles and speeds read), and followed by a read of every Real output.
fn fmi2_steps(c: &mut Criterion, state: &State, inputs: &MotorInputs) {
    let (fmu, saved) = instance_at(state, inputs);
    let step = |t: f64| assert_eq!(unsafe { fmi2DoStep(fmu.c, t, 1e-3, fmi2True) }, fmi2OK);
    c.bench_function("fmi2_do_step_1ms", |b| b.iter_custom(|iters| timed_rounds(&fmu, saved, iters, step)));

    let inputs_vrs: Vec<u32> = (1..=6)
        .flat_map(|i| [vr_of::<R>(&format!("drive[{i}].torque")), vr_of::<R>(&format!("drive[{i}].friction"))])
        .collect();
    let joint_vrs: Vec<u32> = (1..=6)
        .flat_map(|i| [vr_of::<R>(&format!("joint[{i}].angle")), vr_of::<R>(&format!("joint[{i}].speed"))])
        .collect();
    let input_values: Vec<f64> = (0..6).flat_map(|i| [inputs.drive_torque[i], inputs.friction_torque[i]]).collect();
    let mut joints = vec![0.0; joint_vrs.len()];
    c.bench_function("fmi2_master_round_1ms", |b| {
        b.iter_custom(|iters| {
            timed_rounds(&fmu, saved, iters, |t| unsafe {
                assert_eq!(fmi2SetReal(fmu.c, inputs_vrs.as_ptr(), inputs_vrs.len(), input_values.as_ptr()), fmi2OK);
                step(t);
                assert_eq!(fmi2GetReal(fmu.c, joint_vrs.as_ptr(), joint_vrs.len(), joints.as_mut_ptr()), fmi2OK);
            })
        })
    });

    let output_vrs: Vec<u32> = variables::<R>()
        .iter()
        .filter(|v| v.var_type == VarType::Real && v.causality == Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let mut outputs = vec![0.0; output_vrs.len()];
    c.bench_function("fmi2_do_step_1ms_read_all_outputs", |b| {
        b.iter_custom(|iters| {
            timed_rounds(&fmu, saved, iters, |t| unsafe {
                step(t);
                assert_eq!(fmi2GetReal(fmu.c, output_vrs.as_ptr(), output_vrs.len(), outputs.as_mut_ptr()), fmi2OK);
            })
        })
    });
}

fn controller_rounds(c: &mut Criterion) {
    use am100ib::control::{
        parse_tp, ComputedTorque, Controller, Gains, MotionPlan, PlanLimits, Predictor, SampledController, Trajectory,
    };
    use am100ib::robot::{configuration_of, inverse_kinematics, tcp_pose_from_controller};
    let params = RobotParams::default();
    let law = || ComputedTorque::new(&params, Gains::default()).unwrap();
    let predictor = || Some(Predictor::new(&params, fanuc_am100ib::robot_fmu::DEFAULT_SOLVER_STEP).unwrap());
    let experiment = Trajectory::experiment(1, am100ib::control::max_speeds(&params), 1.0, 0.1, 0.5).unwrap();
    let program = parse_tp(include_str!("../examples/programs/weld.ls")).unwrap();
    let plan = MotionPlan::new(&params, &program.steps, &PlanLimits::default()).unwrap();
    // Mid-way along the first seam (line 9).
    let seam = plan.moves().find(|m| m.line == 9).unwrap();
    let t_seam = 0.5 * (seam.start_time + seam.end_time);
    let weld = Trajectory::program(plan.clone(), 0.0, 0.0).unwrap();
    for (name, trajectory, t) in
        [("controller_round_experiment_1", experiment, 0.85), ("controller_round_program", weld, t_seam)]
    {
        let controller = SampledController::new(Controller { trajectory, law: law() }, predictor());
        let (angle, speed, _) = controller.controller().trajectory.sample(t);
        let mut state = controller.start(0.0);
        c.bench_function(name, |b| {
            b.iter(|| {
                state.time = t;
                controller.measure(&mut state, black_box(&angle), black_box(&speed));
                controller.step(&mut state, t, 1e-3);
            })
        });
    }
    c.bench_function("program_sample", |b| b.iter(|| plan.sample(black_box(t_seam))));
    let j = plan.angles(t_seam);
    let (pose, configuration) = (tcp_pose_from_controller(&params, &j), configuration_of(&params, &j));
    c.bench_function("inverse_kinematics", |b| {
        b.iter(|| inverse_kinematics(&params, black_box(&pose), &configuration))
    });
}

/// The controller FMU's side of a sequential master's 1 ms round through the generic C API
/// (`api::*::<ControllerFmu>`, what its exported symbols forward to): the 12 measured inputs
/// set, the 6 torques read, the step; what `controller_round_*` times plus the FMI layer and
/// the FMU's outputs (`refresh_outputs`: the reference, its TCP, the program line). On
/// experiment 1 at 0.85 s and on weld.ls mid-way along the first seam.
fn controller_fmu_rounds(c: &mut Criterion) {
    type C = fanuc_am100ib::controller_fmu::ControllerFmu;
    let names =
        |pattern: &str| (1..=6).map(|i| vr_of::<C>(&pattern.replace("{i}", &i.to_string()))).collect::<Vec<_>>();
    let inputs: Vec<u32> = [names("joint[{i}].angle"), names("joint[{i}].speed")].concat();
    let references: Vec<u32> = [names("reference[{i}].angle"), names("reference[{i}].speed")].concat();
    let torques = names("drive[{i}].torque");
    let weld = include_str!("../examples/programs/weld.ls");
    // 0.1 s of dwell, then the J and the approach: the first seam runs from 2.86 s to 12.87 s.
    for (name, program, at) in
        [("controller_fmu_round_experiment_1", "", 0.85), ("controller_fmu_round_program", weld, 7.8)]
    {
        let fmu = fmi_host::Fmu::<C>::new("bench");
        assert_eq!(fmu.set_string(&[vr_of::<C>("trajectory.program")], &[program]), fmi2OK, "{}", fmu.last());
        fmu.init();
        let h: f64 = 1e-3;
        for _ in 0..(at / h).round() as usize {
            assert_eq!(fmu.advance(h), fmi2OK);
        }
        // The measurement on the reference, as the closed loop nearly has it.
        let (_, measured) = fmu.get_real(&references);
        assert_eq!(fmu.set_real(&inputs, &measured), fmi2OK);
        let mut saved = std::ptr::null_mut();
        assert_eq!(fmu.get_state(&mut saved), fmi2OK);
        let mut torque = vec![0.0; 6];
        c.bench_function(name, |b| {
            b.iter_custom(|iters| {
                timed_rounds(&fmu, saved, iters, |t| {
                    assert_eq!(fmu.set_real(&inputs, black_box(&measured)), fmi2OK);
                    assert_eq!(fmu.get_real_into(&torques, &mut torque), fmi2OK);
                    assert_eq!(fmu.step(t, h), fmi2OK);
                })
            })
        });
    }
}

criterion_group!(benches, bench, controller_rounds, controller_fmu_rounds);
criterion_main!(benches);
