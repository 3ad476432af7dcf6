//! The pendant's programs through the shipped FMUs' C API, pacing off (exact and repeatable:
//! hold-to-run counts simulation time): recorded positions saved as a `.LS` text and played
//! back (first a move to the program's start, then the program, its line shown, ending at the
//! last position), a release stops it under control and playing it again starts it over.

mod support;

use am100ib::robot::Vec6;
use live::jog::{Activity, Move, Stop};
use live::program::{text_of, Loaded, Save};
use live::protocol::{Command, Frame};
use support::Bench;

const D: f64 = std::f64::consts::PI / 180.0;

/// Runs with the page's heartbeat (every 40 ms) until the pendant is idle or `seconds` have
/// passed; the program lines shown on the way, each once.
fn play(b: &mut Bench, seconds: f64) -> Vec<Option<usize>> {
    let mut lines = vec![];
    for _ in 0..(seconds / 0.04) as usize {
        b.run(Some(Command::Heartbeat), 0.04);
        let line = b.runner.program_line();
        if lines.last() != Some(&line) {
            lines.push(line);
        }
        if b.runner.lp.jog.activity == Activity::Idle {
            break;
        }
    }
    lines
}

#[test]
#[ignore = "needs build/fmu: run by build/test"]
fn recorded_positions_saved_as_a_program_play_back_from_its_start() {
    let start = Vec6::new(0.0, 10.0 * D, -10.0 * D, 0.0, -60.0 * D, 0.0);
    let mut b = Bench::new("program_play", Some(start));
    b.run(Some(Command::Record(1)), 0.01);
    b.run(Some(Command::Override(50.0)), 0.01);
    b.hold(Command::Jog { frame: Frame::Joint, axis: 1, dir: 1.0 }, 0.5);
    b.run(Some(Command::Stop), 0.5);
    b.run(Some(Command::Record(3)), 0.01);
    let p3 = b.q();
    assert!((p3 - start).amax() > 20.0 * D, "J1 jogged");
    // The recorded positions as the server sees them, saved as L moves at 250 mm/s.
    let positions = b.shared.published.lock().unwrap().positions;
    let save = Save {
        name: "PENDANT1".into(),
        linear: true,
        speed: 250.0,
        termination: am100ib::control::Termination::Fine,
        overwrite: false,
    };
    let text = text_of(&positions, &save).unwrap();
    assert!(text.contains("   3:L P[1] 250mm/sec FINE ;\n   4:L P[3] 250mm/sec FINE ;\n"), "{text}");
    let program = Loaded::new(&text).unwrap();
    // The robot is at P[3]: the move to the program's start (P[1]) first, no line yet.
    b.run(Some(Command::PlayProgram(program.clone())), 0.01);
    assert!(matches!(b.runner.lp.jog.activity, Activity::Moving { what: Move::Program, next: 0, .. }));
    assert_eq!(b.runner.program_line(), None);
    let lines = play(&mut b, 20.0);
    assert_eq!(lines, [None, Some(4), None], "the move to the start, line 4 (L P[3]), the end");
    assert_eq!(b.runner.lp.jog.stopped, Some(Stop::Done));
    assert!((b.q() - p3).amax() < 0.01 * D, "at P[3]: {} deg off", (b.q() - p3).amax() / D);

    // A release stops it under control; playing again starts over with the move to its start.
    b.run(Some(Command::PlayProgram(program.clone())), 0.01);
    play(&mut b, 2.0);
    assert!(matches!(b.runner.lp.jog.activity, Activity::Moving { what: Move::Program, next: 1, .. }));
    b.run(Some(Command::Stop), 1.0);
    assert_eq!(b.runner.lp.jog.stopped, Some(Stop::Released));
    assert_eq!(b.runner.lp.jog.activity, Activity::Idle);
    assert!(b.qd().amax() < 0.01 * D, "at rest after the release: {}", b.qd());
    let stopped_at = b.q();
    assert!((stopped_at - start).amax() > 1.0 * D && (stopped_at - p3).amax() > 1.0 * D, "stopped on the way");
    b.run(Some(Command::PlayProgram(program)), 0.01);
    assert!(matches!(b.runner.lp.jog.activity, Activity::Moving { what: Move::Program, next: 0, .. }));
    let lines = play(&mut b, 20.0);
    assert_eq!(lines, [None, Some(4), None]);
    assert!((b.q() - p3).amax() < 0.01 * D);
}
