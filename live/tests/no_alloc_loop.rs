//! The real-time loop allocates nothing per step: [`Runner::run`] through the shipped FMUs'
//! C API (commands drained, the closed loop stepped, the pendant's reference moved, the
//! figures and the snapshot published, and each step handed to a recording's writer) while
//! jogging and while playing a program, counted by a global allocator of this test binary on
//! the loop's thread. The FMUs' own libraries allocate with their own allocator, which this
//! does not see: their steps are checked in-process by the root package's
//! tests/no_alloc_step.rs.

mod support;

#[path = "../../tests/support/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocations_in;
use live::protocol::{Command, Frame};
use support::Bench;

/// Jogs 2000 steps, recording them when `record`: no allocation on the loop's thread.
fn jog_counting_allocations(record: bool) {
    let name = if record { "no_alloc_recording" } else { "no_alloc" };
    let mut b = Bench::new(name, None);
    if record {
        b.runner
            .record_to(&std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name).join("session.csv"))
            .unwrap();
    }
    // Warm up (first publication, first quantiles), then count 2000 steps of jogging.
    b.run(Some(Command::Override(20.0)), 0.1);
    let jog = Command::Jog { frame: Frame::Joint, axis: 2, dir: 1.0 };
    for _ in 0..10 {
        b.tx.try_send(live::latency::Queued::now(jog.clone())).unwrap();
    }
    let mut summary = None;
    let n = allocations_in(|| summary = Some(b.runner.run(&b.rx, &b.shared, Some(2.0))));
    let summary = summary.unwrap().unwrap();
    assert!(summary.steps >= 2000, "{} steps", summary.steps);
    assert!(b.runner.lp.jog.q[1] > 0.0, "it jogged");
    assert_eq!(n, 0, "allocations in {} steps of the real-time loop", summary.steps);
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn the_loop_allocates_nothing_per_step() {
    jog_counting_allocations(false);
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn recording_allocates_nothing_per_step() {
    jog_counting_allocations(true);
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn playing_a_program_allocates_nothing_per_step() {
    // The shipped weld (J, L and C moves, CNT, a WAIT), read and planned before counting, as
    // the server does; played whole from a pose off its start (the move there first), the
    // page's heartbeat every 40 ms.
    let program = live::program::Loaded::new(include_str!("../../examples/programs/weld.ls")).unwrap();
    let mut b = Bench::new("no_alloc_program", None);
    b.run(Some(Command::Override(100.0)), 0.1);
    b.tx.try_send(live::latency::Queued::now(Command::PlayProgram(program.clone()))).unwrap();
    let duration = program.trajectory.duration();
    let mut steps = 0;
    let n = allocations_in(|| {
        for _ in 0..((duration + 10.0) / 0.04) as usize {
            b.tx.try_send(live::latency::Queued::now(Command::Heartbeat)).unwrap();
            steps += b.runner.run(&b.rx, &b.shared, Some(0.04)).unwrap().steps;
            if b.runner.lp.jog.activity == live::jog::Activity::Idle {
                break;
            }
        }
    });
    assert_eq!(b.runner.lp.jog.stopped, Some(live::jog::Stop::Done), "the program ran to its end");
    assert!(steps as f64 > duration / 1e-3, "{steps} steps");
    assert_eq!(n, 0, "allocations in {steps} steps of the real-time loop playing a program");
}
