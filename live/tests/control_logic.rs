//! The pendant's control logic through the shipped FMUs' C API, pacing off (exact and
//! repeatable: hold-to-run counts simulation time): a joint jog moves override x maximum
//! speed x hold time and stops on release, a jog into a joint limit stops at the margin with
//! its message, a lost heartbeat stops the robot, a recorded position is reached by a move,
//! a payload change keeps the robot where it is, and the command to drive torque latency is
//! taken at the first drive torque a command changed.

mod support;

use am100ib::robot::Vec6;
use live::jog::{Activity, Stop, HEARTBEAT_TIMEOUT, LIMIT_MARGIN};
use live::protocol::{Command, Frame};
use support::Bench;

const J1P: Command = Command::Jog { frame: Frame::Joint, axis: 1, dir: 1.0 };

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn j1_held_at_10_percent_for_1_s_moves_a_tenth_of_its_maximum_speed_and_stops_on_release() {
    let mut b = Bench::new("j1_held", None);
    let q0 = b.q();
    b.run(Some(Command::Override(10.0)), 0.01);
    b.hold(J1P, 1.0);
    b.run(Some(Command::Stop), 0.6);
    let v_max = b.runner.lp.jog.axes().max_speed[0];
    let moved = b.q()[0] - q0[0];
    // Ramping up and down at the same rate, the distance is speed x hold; the robot follows
    // the reference to its tracking error (thousandths of a degree).
    let expected = 0.1 * v_max * 1.0;
    assert!(
        (moved - expected).abs() < 0.02f64.to_radians(),
        "moved {} deg, expected {} deg",
        moved.to_degrees(),
        expected.to_degrees()
    );
    assert!(b.qd().amax() < 0.01f64.to_radians(), "at rest after the release: {}", b.qd());
    let others = (b.q() - q0).rows(1, 5).amax();
    assert!(others < 0.01f64.to_radians(), "the other axes held: {others} rad");
    assert_eq!(b.runner.lp.jog.stopped, Some(Stop::Released));
    assert_eq!(b.runner.lp.jog.activity, Activity::Idle);
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn a_jog_into_a_joint_limit_stops_at_the_margin_with_the_message() {
    let probe = Bench::new("limit_probe", None);
    let upper = probe.runner.lp.jog.axes().upper[0];
    drop(probe);
    let start = Vec6::new(upper - 10f64.to_radians(), 0.0, 0.0, 0.0, 0.0, 0.0);
    let mut b = Bench::new("limit", Some(start));
    b.run(Some(Command::Override(100.0)), 0.01);
    b.hold(J1P, 1.5);
    let margin = upper - LIMIT_MARGIN;
    let q = b.q()[0];
    assert!(
        q <= margin + 0.01f64.to_radians() && q > margin - 0.05f64.to_radians(),
        "J1 at {} deg, the margin at {} deg",
        q.to_degrees(),
        margin.to_degrees()
    );
    assert_eq!(b.runner.lp.jog.stopped, Some(Stop::JointLimit { joint: 1, upper: true }));
    let status = live::server::status_text(&b.shared.published.lock().unwrap());
    assert!(status.contains("J1 at its joint-limit margin"), "{status}");
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn no_command_for_100_ms_stops_the_robot() {
    let mut b = Bench::new("heartbeat", None);
    b.run(Some(Command::Override(50.0)), 0.01);
    let t_last = b.runner.lp.sample.t;
    b.tx.try_send(live::latency::Queued::now(J1P)).unwrap();
    // Step by step: when does the reference start to slow down?
    let mut slowed_at = None;
    let mut v_prev = 0.0;
    for _ in 0..1000 {
        b.runner.run(&b.rx, &b.shared, Some(1e-3)).unwrap();
        let v = b.runner.lp.jog.v[0];
        if slowed_at.is_none() && v < v_prev {
            slowed_at = Some(b.runner.lp.sample.t);
        }
        v_prev = v;
    }
    let slowed_at = slowed_at.expect("the jog stopped");
    assert!(
        slowed_at - t_last <= HEARTBEAT_TIMEOUT + 2e-3 + 1e-9,
        "the stop began {} s after the last command",
        slowed_at - t_last
    );
    assert_eq!(b.runner.lp.jog.stopped, Some(Stop::HeartbeatLost));
    assert!(b.qd().amax() < 0.01f64.to_radians(), "at rest: {}", b.qd());
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn a_recorded_position_is_reached_by_a_move_and_a_payload_keeps_the_robot_in_place() {
    let mut b = Bench::new("positions", None);
    b.run(Some(Command::Record(1)), 0.01);
    let p1 = b.q();
    b.run(Some(Command::Override(100.0)), 0.01);
    b.hold(Command::Jog { frame: Frame::Joint, axis: 2, dir: 1.0 }, 0.4);
    b.run(Some(Command::Stop), 0.5);
    assert!((b.q() - p1).amax() > 5f64.to_radians());
    let before_payload = b.q();
    b.run(Some(Command::Payload(live::closed_loop::Payload { mass: 6.0, com: [0.0, 0.0, 0.1] })), 0.3);
    // Both FMUs anew with the payload, the robot at rest where it was: the new model holds it.
    let drift = (b.q() - before_payload).amax();
    assert!(drift < 0.01f64.to_radians(), "the payload moved the robot by {} deg", drift.to_degrees());
    b.run(Some(Command::MoveTo(1)), 0.01);
    for _ in 0..100 {
        b.run(Some(Command::Heartbeat), 0.04);
    }
    assert_eq!(b.runner.lp.jog.stopped, Some(Stop::Done));
    assert!((b.q() - p1).amax() < 0.01f64.to_radians(), "at P[1]: {}", (b.q() - p1).amax().to_degrees());
    assert_eq!(b.runner.lp.payload.mass, 6.0);
}

const D: f64 = std::f64::consts::PI / 180.0;

/// A pose away from every singularity (the zero pose has J5 = 0).
fn clear_pose() -> Vec6 {
    Vec6::new(10.0 * D, 10.0 * D, -10.0 * D, 20.0 * D, -45.0 * D, 10.0 * D)
}

fn tcp(b: &Bench) -> (am100ib::robot::Vec3, am100ib::robot::Vec3) {
    let t = b.runner.lp.sample.tcp;
    (am100ib::robot::Vec3::new(t[0], t[1], t[2]), am100ib::robot::Vec3::new(t[3], t[4], t[5]))
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn world_x_moves_the_tcp_along_x_with_the_rest_held() {
    let mut b = Bench::new("world_x", Some(clear_pose()));
    b.run(Some(Command::Override(10.0)), 0.3);
    let (p0, wpr0) = tcp(&b);
    b.hold(Command::Jog { frame: Frame::World, axis: 1, dir: 1.0 }, 1.0);
    b.run(Some(Command::Stop), 0.6);
    let (p1, wpr1) = tcp(&b);
    let d = p1 - p0;
    // 10 % of 250 mm/s for 1 s, ramped up and down at the same rate.
    assert!((d.x - 0.025).abs() < 0.5e-3, "X moved {} mm", d.x * 1e3);
    assert!(d.y.abs() < 0.05e-3 && d.z.abs() < 0.05e-3, "Y, Z moved {} mm, {} mm", d.y * 1e3, d.z * 1e3);
    assert!((wpr1 - wpr0).amax() < 0.01 * D, "W P R moved {} deg", (wpr1 - wpr0).amax() / D);
    assert_eq!(b.runner.lp.jog.stopped, Some(Stop::Released));
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn tool_z_moves_the_tcp_along_the_tool_axis() {
    let q = clear_pose();
    let mut b = Bench::new("tool_z", Some(q));
    b.run(Some(Command::Override(10.0)), 0.3);
    let z = am100ib::robot::tcp_pose_from_controller(&am100ib::robot::RobotParams::default(), &q)
        .rotation
        .column(2)
        .into_owned();
    let (p0, wpr0) = tcp(&b);
    b.hold(Command::Jog { frame: Frame::Tool, axis: 3, dir: 1.0 }, 1.0);
    b.run(Some(Command::Stop), 0.6);
    let (p1, wpr1) = tcp(&b);
    let d = p1 - p0;
    let along = d.dot(&z);
    assert!((along - 0.025).abs() < 0.5e-3, "along the tool axis {} mm", along * 1e3);
    assert!((d - z * along).norm() < 0.05e-3, "off the tool axis {} mm", (d - z * along).norm() * 1e3);
    assert!((wpr1 - wpr0).amax() < 0.01 * D, "W P R moved {} deg", (wpr1 - wpr0).amax() / D);
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn jogging_the_wrist_through_j5_0_in_world_stops_before_any_joint_exceeds_its_maximum_speed() {
    // J5 at 5 deg, the wrist straight (J4 = 0: a WORLD P rotation turns J5 itself) and turned
    // (J4 = 40 deg: WORLD rotations that take J5 through 0 would spin J4 and J6).
    let mut stopped_at_the_wrist = 0;
    for j4 in [0.0, 40.0 * D] {
        let start = Vec6::new(0.0, 10.0 * D, -10.0 * D, j4, 5.0 * D, 0.0);
        for axis in 4..=6 {
            for dir in [1.0, -1.0] {
                let mut b = Bench::new(&format!("wrist_{j4}_{axis}_{dir}"), Some(start));
                b.run(Some(Command::Override(100.0)), 0.01);
                let max_speed = b.runner.lp.jog.axes().max_speed;
                let mut worst: f64 = 0.0;
                for _ in 0..100 {
                    b.run(Some(Command::Jog { frame: Frame::World, axis, dir }), 0.04);
                    for i in 0..6 {
                        worst = worst.max(b.runner.lp.jog.v[i].abs() / max_speed[i]);
                        worst = worst.max(b.runner.lp.sample.qd[i].abs() / max_speed[i]);
                    }
                }
                assert!(
                    worst <= 1.0 + 1e-9,
                    "WORLD axis {axis} dir {dir}: a joint at {:.3} of its maximum speed",
                    worst
                );
                if b.runner.lp.jog.stopped == Some(Stop::Singular(live::cartesian::Singularity::Wrist)) {
                    stopped_at_the_wrist += 1;
                    let j5 = b.q()[4].abs();
                    assert!(j5 > 1.0 * D, "stopped at J5 = {} deg", j5 / D);
                    let status = live::server::status_text(&b.shared.published.lock().unwrap());
                    assert!(status.contains("wrist singularity"), "{status}");
                }
            }
        }
    }
    assert!(stopped_at_the_wrist > 0, "no WORLD rotation reached the wrist singularity");
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn the_command_latency_is_measured_to_the_first_drive_torque_the_command_changed() {
    // Two runners from the same rest: one is sent J1+, the other nothing (the counterfactual).
    let mut b = Bench::new("latency", None);
    let mut rest = Bench::new("latency_rest", None);
    for x in [&mut b, &mut rest] {
        x.run(Some(Command::Override(10.0)), 0.01);
    }
    assert_eq!(b.runner.latency.histogram.count(), 0, "an override changes no motion");
    let torque = |x: &Bench| x.runner.lp.row.sample.drive_torque;
    // The step the jog is applied in still sets the reference at rest: the same torque.
    b.run(Some(J1P), 1e-3);
    rest.run(None, 1e-3);
    assert_eq!(torque(&b), torque(&rest), "the command's own step");
    assert_eq!(b.runner.latency.histogram.count(), 0);
    // The next one sets the jog's reference: the first changed torque, and its latency.
    b.run(None, 1e-3);
    rest.run(None, 1e-3);
    assert_ne!(torque(&b)[0], torque(&rest)[0], "the step after");
    assert_eq!(b.runner.latency.histogram.count(), 1);
    // Held (the page's repeats change nothing: no sample), released (a sample).
    b.hold(J1P, 0.2);
    assert_eq!(b.runner.latency.histogram.count(), 1, "the repeats of a held jog");
    b.run(Some(Command::Stop), 0.3);
    let l = &b.runner.latency;
    assert_eq!((l.histogram.count(), l.unchanged, l.dropped), (2, 0, 0));
    assert!(l.histogram.max_us() < 100_000.0, "{} us", l.histogram.max_us());
    let figures = b.runner.run(&b.rx, &b.shared, Some(1e-3)).unwrap();
    assert_eq!(figures.commands, 2);
    assert!(figures.command_p50 <= figures.command_p95 && figures.command_p95 <= figures.command_max + 1.0);
}
