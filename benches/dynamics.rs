//! Speed of the dynamics algorithms and of one integration step.
//! Run: `cargo bench --bench dynamics` (figures in the issue notes and the README).
//! `forward_dynamics`, `inverse_dynamics`, `rk4_step` and `advance` are entry points and run the
//! AVX2 compilation on a CPU that has it (src/cpu.rs); the others are kernels called
//! directly, i.e. the baseline compilation.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fanuc_am100ib::robot::aba::aba;
use fanuc_am100ib::robot::crba::{joint_inertia, mass_matrix};
use fanuc_am100ib::robot::drive::{drive_state, MotorInputs};
use fanuc_am100ib::robot::forward_dynamics::{forward_dynamics, forward_dynamics_crba, inverse_dynamics};
use fanuc_am100ib::robot::ldlt::ldlt_solve;
use fanuc_am100ib::robot::rnea::rnea;
use fanuc_am100ib::robot::system::RobotSystem;
use fanuc_am100ib::robot::{RobotParams, Vec6};
use fanuc_am100ib::sim::{advance, rk4_step, State};

fn bench(c: &mut Criterion) {
    let system = RobotSystem::new(RobotParams::default());
    let model = &system.model;
    let q = Vec6::new(0.3, -0.4, 0.5, 1.0, -0.7, 0.9);
    let qd = Vec6::new(0.5, -0.2, 0.3, 1.0, 0.4, -0.8);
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
    let inputs = MotorInputs { drive_torque: Vec6::repeat(0.5), friction_torque: Vec6::zeros() };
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
    // The same robot on the dense compilation, as for a parameter set that breaks the
    // AM100iB's known zeros (src/robot/structure.rs).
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

criterion_group!(benches, bench);
criterion_main!(benches);
