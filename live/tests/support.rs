//! The shipped FMUs for the runner's tests: `FANUC_FMU` and `FANUC_CONTROLLER_FMU` (as
//! build/test sets them), else `target/fmu/` (build/fmu), unpacked into a folder per test.
#![allow(dead_code)]

use std::path::PathBuf;
use std::sync::mpsc::{sync_channel, Receiver, SyncSender};
use std::sync::Arc;

use am100ib::robot::Vec6;
use live::fmi::Unpacked;
use live::latency::Queued;
use live::pacing::Speed;
use live::protocol::Command;
use live::runner::{Runner, Shared};

pub const NEEDS: &str = "needs the FMUs built by build/fmu (build/test runs these tests with --ignored)";

fn fmu(var: &str, default: &str) -> PathBuf {
    // Relative to the workspace root (a test runs in live/).
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf();
    std::env::var(var).map(|p| root.join(p)).unwrap_or_else(|_| root.join("target/fmu").join(default))
}

/// A runner without pacing (exact: the pendant's clock is the simulation time), its robot at
/// rest at `q` (default: the robot's start pose), and the channel to command it.
pub struct Bench {
    pub runner: Runner,
    pub tx: SyncSender<Queued>,
    pub rx: Receiver<Queued>,
    pub shared: Arc<Shared>,
}

impl Bench {
    pub fn new(test: &str, q: Option<Vec6>) -> Bench {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(test);
        let robot = Unpacked::open(&fmu("FANUC_FMU", "FanucAM100iB.fmu"), &dir.join("robot")).expect(NEEDS);
        let controller =
            Unpacked::open(&fmu("FANUC_CONTROLLER_FMU", "FanucAM100iBController.fmu"), &dir.join("controller"))
                .expect(NEEDS);
        let runner = Runner::new(robot, controller, q, Speed::AsFastAsPossible, false).unwrap();
        let shared = runner.shared();
        let (tx, rx) = sync_channel(64);
        Bench { runner, tx, rx, shared }
    }

    /// Sends `c` and runs `seconds` of simulation.
    pub fn run(&mut self, c: Option<Command>, seconds: f64) {
        if let Some(c) = c {
            self.tx.try_send(Queued::now(c)).unwrap();
        }
        self.runner.run(&self.rx, &self.shared, Some(seconds)).unwrap();
    }

    /// Holds `c` (a jog) for `seconds`, sending it every 40 ms as the page does.
    pub fn hold(&mut self, c: Command, seconds: f64) {
        let n = (seconds / 0.04).round() as usize;
        for _ in 0..n {
            self.run(Some(c.clone()), 0.04);
        }
    }

    pub fn q(&self) -> Vec6 {
        Vec6::from(self.runner.lp.sample.q)
    }
    pub fn qd(&self) -> Vec6 {
        Vec6::from(self.runner.lp.sample.qd)
    }
}
