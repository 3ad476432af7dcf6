//! The paper's eleven motion experiments in closed loop, the way a co-simulation master
//! runs the controller and the robot: the controller is sampled every 1 ms on the robot's
//! outputs (controller angles and speeds), its motor torques are held constant over the
//! next 1 ms (zero-order hold) while the robot is advanced with `sim::advance`.
//!
//! Each experiment at 100 % override, from its start pose at rest, 0.1 s dwell before the
//! motion and 0.5 s after. Checked: the stop pose is reached (< 0.05 deg on every joint),
//! the tracking error stays small (bound below), the motion stays within the joint limits
//! without touching a hard stop, the mechanical energy balance closes, and so do the
//! motors' electrical books (electrical energy = drive work + copper loss). Figures go to stderr
//! (`cargo test --release --test experiments -- --nocapture`).

use fanuc_am100ib::control::trajectory::max_speeds;
use fanuc_am100ib::control::{ComputedTorque, Controller, Gains, Trajectory, EXPERIMENT_COUNT};
use fanuc_am100ib::robot::drive::MotorInputs;
use fanuc_am100ib::robot::energy::{kinetic_energy, potential_energy};
use fanuc_am100ib::robot::joints::{controller_to_physical, physical_to_controller};
use fanuc_am100ib::robot::params::RobotParams;
use fanuc_am100ib::robot::system::RobotSystem;
use fanuc_am100ib::robot::Vec6;
use fanuc_am100ib::sim::{advance, State};

/// Controller sample period = communication step (s).
const PERIOD: f64 = 1e-3;
const DWELL_BEFORE: f64 = 0.1;
const DWELL_AFTER: f64 = 0.5;
/// Final angle error allowed on every joint (deg), from the issue.
const FINAL_ERROR_DEG: f64 = 0.05;
/// Bound on the tracking error along the way (deg). The zero-order hold makes the torque
/// lag the reference acceleration by about `jerk * h / 2`; the loop turns that into an
/// error of about `jerk * h / (2 Kp)`. The largest jerk of the experiments is J5's in
/// experiments 10 and 11 (160 deg in 1.114 s, set by J2): `60 * 160 / 1.114^3 = 6960 deg/s3`,
/// giving 9e-4 deg with the default gains (Kp = 3948 1/s2); measured 1.2e-3 deg. A master
/// that delays the torques by one more period (Jacobi) triples the lag: 2.6e-3 deg,
/// measured 3.6e-3 deg. 0.01 deg leaves a margin of about three over the delayed case and
/// is five times below the final error allowed, while a wrong sign, a missing term or a
/// convention slip (J3) shows as degrees.
const TRACKING_ERROR_DEG: f64 = 0.01;
/// Energy balance tolerance, relative to the largest energy flow of the run.
const ENERGY_TOLERANCE: f64 = 0.01;

/// How the master orders the two FMUs in a communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Master {
    /// Controller first, on the robot's outputs at the start of the step (Gauss-Seidel).
    Sequential,
    /// Both on the outputs of the previous step (Jacobi): the torques lag by one period.
    Parallel,
}

#[derive(Debug)]
struct Run {
    /// Motion alone, and the whole run with the dwells (s).
    motion: f64,
    duration: f64,
    max_tracking_error_deg: f64,
    /// Per joint, controller angles, after the dwell.
    final_error_deg: Vec6,
    peak_motor_torque: Vec6,
    drive_work: f64,
    friction_loss: f64,
    stop_work: f64,
    /// Electrical energy drawn by the six motors and their copper losses (J).
    electrical_energy: f64,
    copper_loss: f64,
    kinetic_change: f64,
    potential_change: f64,
    /// Largest |drive work - friction + stop work - (dKE + dPE)| over the run, relative
    /// to the largest energy flow of the run: |drive work|, friction loss, |dKE| + |dPE|.
    worst_balance: f64,
    /// Largest excursion past a joint limit (deg, <= 0 when within).
    limit_excursion_deg: f64,
}

fn run(no: usize, master: Master) -> Run {
    let params = RobotParams::default();
    let system = RobotSystem::new(params.clone());
    let trajectory = Trajectory::experiment(no, max_speeds(&params), 1.0, DWELL_BEFORE, DWELL_AFTER).unwrap();
    trajectory.check_limits(&params).unwrap();
    let controller = Controller { trajectory, law: ComputedTorque::new(&params, Gains::default()).unwrap() };
    let start = *controller.trajectory.start();
    let mut state = State::at_rest(controller_to_physical(&start), Vec6::zeros());
    let energy = |s: &State| {
        (kinetic_energy(&system.model, &s.theta, &s.theta_dot), potential_energy(&params, &system.model, &s.theta))
    };
    let (ke0, pe0) = energy(&state);
    let steps = (controller.trajectory.duration() / PERIOD).ceil() as usize;
    let mut r = Run {
        motion: controller.trajectory.motion_duration(),
        duration: steps as f64 * PERIOD,
        max_tracking_error_deg: 0.0,
        final_error_deg: Vec6::zeros(),
        peak_motor_torque: Vec6::zeros(),
        drive_work: 0.0,
        friction_loss: 0.0,
        stop_work: 0.0,
        electrical_energy: 0.0,
        copper_loss: 0.0,
        kinetic_change: 0.0,
        potential_change: 0.0,
        worst_balance: 0.0,
        limit_excursion_deg: f64::NEG_INFINITY,
    };
    let (mut worst_residual, mut scale) = (0.0f64, 0.0f64);
    let mut held = controller.motor_torques(0.0, &start, &Vec6::zeros());
    for k in 0..=steps {
        let t = k as f64 * PERIOD;
        // The robot's outputs at t, in controller angles.
        let angle = physical_to_controller(&state.theta);
        let speed = physical_to_controller(&state.theta_dot);
        let error = angle - controller.trajectory.sample(t).0;
        r.max_tracking_error_deg = r.max_tracking_error_deg.max(error.abs().max().to_degrees());
        for i in 0..6 {
            let lim = &params.limits[i];
            r.limit_excursion_deg =
                r.limit_excursion_deg.max((angle[i] - lim.upper).max(lim.lower - angle[i]).to_degrees());
        }
        let (ke, pe) = energy(&state);
        let change = (ke - ke0) + (pe - pe0);
        let residual = state.drive_work - state.friction_loss + state.stop_work - change;
        worst_residual = worst_residual.max(residual.abs());
        scale = scale.max(state.drive_work.abs()).max(state.friction_loss).max((ke - ke0).abs() + (pe - pe0).abs());
        if k == steps {
            r.final_error_deg = (angle - controller.trajectory.stop()).map(|e| e.abs().to_degrees());
            (r.drive_work, r.friction_loss, r.stop_work) = (state.drive_work, state.friction_loss, state.stop_work);
            (r.electrical_energy, r.copper_loss) = (state.electrical_energy, state.copper_loss);
            (r.kinetic_change, r.potential_change) = (ke - ke0, pe - pe0);
            r.worst_balance = worst_residual / scale;
            break;
        }
        let fresh = controller.motor_torques(t, &angle, &speed);
        let torque = match master {
            Master::Sequential => fresh,
            Master::Parallel => std::mem::replace(&mut held, fresh),
        };
        r.peak_motor_torque = r.peak_motor_torque.zip_map(&torque, |p, m| p.max(m.abs()));
        let inputs = MotorInputs { drive_torque: torque, friction_torque: Vec6::zeros() };
        advance(&system, &mut state, t, t + PERIOD, PERIOD, &inputs).unwrap();
    }
    r
}

fn check_and_report(master: Master) {
    eprintln!("{master:?} master, 1 ms zero-order hold, 100 % override, default gains");
    eprintln!(
        "{:>3} {:>7} {:>7} {:>10} {:>10} | {:>49} | {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}",
        "no",
        "move s",
        "total s",
        "track deg",
        "final deg",
        "peak motor torque J1..J6 (N.m)",
        "drive J",
        "friction",
        "dPE J",
        "balance",
        "limit deg",
        "elec J",
        "copper J"
    );
    for no in 1..=EXPERIMENT_COUNT {
        let r = run(no, master);
        let torques: Vec<String> = r.peak_motor_torque.iter().map(|t| format!("{t:7.2}")).collect();
        eprintln!(
            "{no:>3} {:>7.3} {:>7.3} {:>10.5} {:>10.1e} | {} | {:>9.2} {:>9.2} {:>9.2} {:>9.1e} {:>9.2} {:>9.2} {:>9.2}",
            r.motion,
            r.duration,
            r.max_tracking_error_deg,
            r.final_error_deg.max(),
            torques.join(" "),
            r.drive_work,
            r.friction_loss,
            r.potential_change,
            r.worst_balance,
            r.limit_excursion_deg,
            r.electrical_energy,
            r.copper_loss
        );
        assert!(r.final_error_deg.max() < FINAL_ERROR_DEG, "experiment {no}: final error {} deg", r.final_error_deg);
        assert!(
            r.max_tracking_error_deg < TRACKING_ERROR_DEG,
            "experiment {no}: tracking error {} deg",
            r.max_tracking_error_deg
        );
        assert!(r.limit_excursion_deg <= 0.0, "experiment {no}: {} deg past a joint limit", r.limit_excursion_deg);
        assert_eq!(r.stop_work, 0.0, "experiment {no} touched a hard stop");
        assert!(r.worst_balance < ENERGY_TOLERANCE, "experiment {no}: energy balance off by {}", r.worst_balance);
        // At rest at the end: the net work went into potential energy and friction.
        assert!(r.kinetic_change.abs() < 1e-6, "experiment {no} still moving: {} J", r.kinetic_change);
        assert!(r.friction_loss > 0.0);
        // The motors' electrical side: electrical energy = drive work + copper losses.
        let books = r.electrical_energy - (r.drive_work + r.copper_loss);
        assert!(
            books.abs() < ENERGY_TOLERANCE * r.electrical_energy.abs().max(r.copper_loss),
            "experiment {no}: electrical books off by {books} J"
        );
    }
}

#[test]
fn every_experiment_reaches_its_stop_pose_sequential_master() {
    check_and_report(Master::Sequential);
}

#[test]
fn every_experiment_reaches_its_stop_pose_with_a_one_step_delay() {
    check_and_report(Master::Parallel);
}
