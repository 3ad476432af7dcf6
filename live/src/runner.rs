//! The real-time loop on its own thread: drains the commands (a bounded channel, never
//! waited on), steps the closed loop, paces, and publishes what the server shows (a snapshot
//! behind a mutex the loop only ever `try_lock`s: a server thread reading it costs the loop a
//! skipped publication, never a wait). Each command comes stamped with the time the server
//! read it; the loop measures from it to the first drive torque it changed (latency.rs).
//! Nothing here allocates per step; a payload change re-instantiates both FMUs (between
//! motions only: a long step, counted).

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Receiver;
use std::sync::{Arc, Mutex};
use std::time::Instant;

use crate::closed_loop::{external_reference, ClosedLoop, Payload, Sample, STEP};
use crate::fmi::Unpacked;
use crate::jog::{Activity, Move, Stop};
use crate::latency::{CommandLatency, Queued};
use crate::pacing::{Figures, Pacer, Speed};
use crate::program::Loaded;
use crate::protocol::{Command, Frame, MAX_POSITIONS};
use crate::recording::{Entry, Recorder, Source};
use am100ib::robot::Vec6;

/// Something the last command could not do, shown on the pendant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Notice {
    NotRecorded(usize),
    Recorded(usize),
    Unreachable {
        index: usize,
        joint: usize,
    },
    /// A payload change waits for the robot to be at rest.
    PayloadWhileMoving,
    PayloadSet(Payload),
    /// A program's start is outside the limits (joint 1..6).
    ProgramUnreachable {
        joint: usize,
    },
}

/// The runner's figures as shown (us, counts).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Summary {
    pub rtf: f64,
    pub compute_p50: f64,
    pub compute_p99: f64,
    pub compute_max: f64,
    pub late_p50: f64,
    pub late_p99: f64,
    pub late_p999: f64,
    pub late_max: f64,
    pub overruns: u64,
    pub resyncs: u64,
    pub steps: u64,
    /// The loop thread's CPU time over wall time since it started.
    pub cpu_share: f64,
    /// Command to drive torque (us, latency.rs): the commands that changed the motion, and
    /// those whose reference did not change ([`crate::latency::GIVE_UP`]) or were not kept.
    pub command_p50: f64,
    pub command_p95: f64,
    pub command_max: f64,
    pub commands: u64,
    pub commands_unchanged: u64,
    pub commands_dropped: u64,
}

impl Summary {
    pub fn of(f: &Figures, c: &CommandLatency, rtf: f64, cpu_share: f64) -> Summary {
        Summary {
            rtf,
            compute_p50: f.compute.quantile_us(0.5),
            compute_p99: f.compute.quantile_us(0.99),
            compute_max: f.compute.max_us(),
            late_p50: f.lateness.quantile_us(0.5),
            late_p99: f.lateness.quantile_us(0.99),
            late_p999: f.lateness.quantile_us(0.999),
            late_max: f.lateness.max_us(),
            overruns: f.overruns,
            resyncs: f.resyncs,
            steps: f.steps,
            cpu_share,
            command_p50: c.histogram.quantile_us(0.5),
            command_p95: c.histogram.quantile_us(0.95),
            command_max: c.histogram.max_us(),
            commands: c.histogram.count(),
            commands_unchanged: c.unchanged,
            commands_dropped: c.dropped,
        }
    }
}

/// What the loop publishes for the server.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Published {
    pub sample: Sample,
    pub activity: Activity,
    pub stopped: Option<Stop>,
    pub override_fraction: f64,
    pub speed: Speed,
    /// The recorded positions (controller angles, rad).
    pub positions: [Option<[f64; 6]>; MAX_POSITIONS],
    /// The program line running (the controller FMU's `program.line`), while a program plays.
    pub program_line: Option<usize>,
    pub notice: Option<Notice>,
    pub summary: Summary,
    pub peak_torque: [f64; 6],
    pub payload: Payload,
    pub axes: crate::jog::Axes,
    /// The wall-clock time (s since the loop started) of the last command applied, and of
    /// the sample.
    pub wall: f64,
    pub failed: bool,
    /// The loop thread runs under SCHED_FIFO.
    pub fifo: bool,
    /// Wall-clock times (s, the loop's clock) of the last command and of the last stop's start.
    pub last_command: f64,
    pub stop_began: f64,
    /// The session is being recorded (`live --record`).
    pub recording: bool,
}

/// Shared between the loop and the server.
pub struct Shared {
    pub published: Mutex<Published>,
    pub quit: AtomicBool,
}

/// The loop's own data besides the closed loop.
pub struct Runner {
    pub lp: ClosedLoop,
    robot: Unpacked,
    controller: Unpacked,
    pub pacer: Pacer,
    positions: [Option<Vec6>; MAX_POSITIONS],
    notice: Option<Notice>,
    /// The loop thread runs under SCHED_FIFO ([`realtime_priority`]).
    pub fifo: bool,
    recorder: Option<Recorder>,
    /// Command to drive torque.
    pub latency: CommandLatency,
    /// The program played last (its lines for [`Published::program_line`]).
    program: Option<Arc<Loaded>>,
}

/// Raises the calling thread to `SCHED_FIFO` (priority 50) when allowed (root, or
/// `CAP_SYS_NICE`, or an rtprio limit): the loop then preempts the machine's other work
/// (a build) instead of queueing behind it. Returns whether it did; without it the loop runs
/// at normal priority and its figures say so.
pub fn realtime_priority() -> bool {
    let param = libc::sched_param { sched_priority: 50 };
    unsafe { libc::pthread_setschedparam(libc::pthread_self(), libc::SCHED_FIFO, &param) == 0 }
}

/// The loop's thread: joined, the runner and how its run ended.
pub type Looping = std::thread::JoinHandle<(Runner, Result<Summary, String>)>;

/// Runs `runner` on its own thread (named "real-time loop", raised to SCHED_FIFO when `fifo`
/// and allowed) until `shared.quit`, which it sets when it ends, for whatever reason, so that
/// the server ends too; joined, it gives the runner back with the run's figures.
pub fn spawn_loop(
    mut runner: Runner,
    rx: Receiver<Queued>,
    shared: Arc<Shared>,
    fifo: bool,
) -> Result<Looping, String> {
    std::thread::Builder::new()
        .name("real-time loop".into())
        .spawn(move || {
            runner.fifo = fifo && realtime_priority();
            let r = runner.run(&rx, &shared, None);
            shared.quit.store(true, Ordering::Relaxed);
            (runner, r)
        })
        .map_err(|e| format!("the real-time loop's thread: {e}"))
}

fn cpu_seconds() -> f64 {
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_THREAD, &mut u) };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

impl Runner {
    pub fn new(
        robot: Unpacked,
        controller: Unpacked,
        q: Option<Vec6>,
        speed: Speed,
        spin: bool,
    ) -> Result<Self, String> {
        let lp = ClosedLoop::new(&robot, &controller, q, Payload::default(), 0.0)?;
        Ok(Runner {
            lp,
            robot,
            controller,
            pacer: Pacer::new(STEP, speed, spin),
            positions: [None; MAX_POSITIONS],
            notice: None,
            fifo: false,
            recorder: None,
            latency: CommandLatency::default(),
            program: None,
        })
    }

    pub fn shared(&self) -> Arc<Shared> {
        Arc::new(Shared { published: Mutex::new(self.published(Summary::default())), quit: AtomicBool::new(false) })
    }

    fn published(&self, summary: Summary) -> Published {
        Published {
            sample: self.lp.sample,
            activity: self.lp.jog.activity,
            stopped: self.lp.jog.stopped,
            override_fraction: self.lp.jog.override_fraction,
            speed: self.pacer.speed(),
            positions: self.positions.map(|p| p.map(Into::into)),
            program_line: self.program_line(),
            notice: self.notice,
            summary,
            peak_torque: self.lp.peak_torque,
            payload: self.lp.payload,
            axes: *self.lp.jog.axes(),
            wall: self.pacer.wall(),
            failed: false,
            fifo: self.fifo,
            last_command: self.lp.jog.last_command(),
            stop_began: self.lp.jog.stop_began,
            recording: self.recorder.is_some(),
        }
    }

    /// Records the session from now on into `path` (recording.rs): call it before the first
    /// step, so that the recording starts with the instances as made.
    pub fn record_to(&mut self, path: &std::path::Path) -> Result<(), String> {
        let source = Source {
            robot: (&self.robot.fmu, &self.robot.guid),
            controller: (&self.controller.fmu, &self.controller.guid),
        };
        let mut r = Recorder::create(path, source)?;
        r.record(Entry::Instantiated(self.lp.start_values()));
        self.recorder = Some(r);
        Ok(())
    }

    /// The program line running now, while a program plays (its move to the start excluded).
    pub fn program_line(&self) -> Option<usize> {
        match (self.lp.jog.activity, &self.program) {
            (Activity::Moving { what: Move::Program, next: 1, t0, .. }, Some(p)) => p.line_at(self.lp.sample.t - t0),
            _ => None,
        }
    }

    /// Ends the recording (if any): the rows written and the steps the loop waited for the
    /// writer.
    pub fn finish_recording(&mut self) -> Result<Option<(u64, u64)>, String> {
        match self.recorder.take() {
            None => Ok(None),
            Some(mut r) => Ok(Some((r.finish()?, r.stalls))),
        }
    }

    /// The wall clock as the pendant's hold-to-run counts it: the simulation time when not
    /// paced (a run without pacing is exact and repeatable).
    pub fn wall(&self) -> f64 {
        match self.pacer.speed() {
            Speed::AsFastAsPossible => self.lp.sample.t,
            Speed::RealTime(_) => self.pacer.wall(),
        }
    }

    /// Records (when recording) and applies one command at the loop's current step; one
    /// that changes the pendant's activity waits for its first changed torque (latency.rs).
    pub fn command(&mut self, queued: Queued) -> Result<(), String> {
        let Queued { command: c, received } = queued;
        let wall = self.wall();
        if let Some(r) = &mut self.recorder {
            r.record(Entry::Command { wall, command: c.clone() });
        }
        let activity = self.lp.jog.activity;
        let before = external_reference(&self.lp.jog);
        self.apply(c)?;
        if self.lp.jog.activity != activity {
            self.latency.changed(received, &before);
        }
        Ok(())
    }

    /// One step of the closed loop at the pendant's clock, recorded when recording.
    pub fn step(&mut self) -> Result<(), String> {
        let wall = self.wall();
        let before = self.lp.jog.activity;
        self.lp.step(wall)?;
        if self.latency.waiting() {
            self.latency.stepped(Instant::now(), &self.lp.row.external);
        }
        if let Some(r) = &mut self.recorder {
            r.record(Entry::Step(self.lp.row));
            // The move to a program's start ended with this step: the program's time 0 is the
            // next row's time.
            if let (
                Activity::Moving { what: Move::Program, next: 0, .. },
                Activity::Moving { what: Move::Program, next: 1, t0, .. },
            ) = (before, self.lp.jog.activity)
            {
                r.record(Entry::ProgramStart { time: t0 });
            }
        }
        Ok(())
    }

    /// Applies one command at the loop's current step.
    fn apply(&mut self, c: Command) -> Result<(), String> {
        let wall = self.wall();
        let t = self.lp.sample.t;
        let jog = &mut self.lp.jog;
        if !matches!(c, Command::Disconnected) {
            jog.heartbeat(wall);
        }
        match c {
            Command::Jog { frame: Frame::Joint, axis, dir } => jog.jog_joint(wall, axis - 1, dir),
            Command::Jog { frame, axis, dir } => jog.jog_cartesian(wall, frame == Frame::Tool, axis - 1, dir),
            Command::Stop | Command::Disconnected => jog.release(wall),
            Command::Heartbeat => {}
            Command::Override(p) => jog.set_override(p / 100.0),
            Command::Record(n) => {
                self.positions[n - 1] = Some(jog.q);
                self.notice = Some(Notice::Recorded(n));
            }
            Command::MoveTo(n) => match self.positions[n - 1] {
                None => self.notice = Some(Notice::NotRecorded(n)),
                Some(p) => {
                    if let Err(Stop::Unreachable { joint }) = jog.move_to(t, p) {
                        self.notice = Some(Notice::Unreachable { index: n, joint });
                    }
                }
            },
            Command::Experiment(no) => jog.run_experiment(t, no)?,
            Command::Payload(p) => {
                if jog.activity != Activity::Idle || jog.v != Vec6::zeros() {
                    self.notice = Some(Notice::PayloadWhileMoving);
                } else {
                    self.set_payload(p)?;
                }
            }
            Command::Speed(s) => self.pacer.set_speed(s),
            Command::PlayProgram(p) => {
                if jog.activity == Activity::Idle {
                    match jog.play_program(t, &p.trajectory) {
                        Err(Stop::Unreachable { joint }) => self.notice = Some(Notice::ProgramUnreachable { joint }),
                        _ => self.program = Some(p),
                    }
                }
            }
        }
        Ok(())
    }

    /// Both FMUs anew with the payload, the robot at rest where it is, the pendant's settings
    /// kept (one parameter set for the robot and the controller's model).
    fn set_payload(&mut self, p: Payload) -> Result<(), String> {
        let t = self.lp.sample.t;
        let q = self.lp.jog.q;
        let axes = *self.lp.jog.axes();
        let old = std::mem::replace(&mut self.lp.jog, crate::jog::Jog::new(axes, q));
        // The new instances start at the loop's time.
        let mut lp = ClosedLoop::new(&self.robot, &self.controller, Some(q), p, t)?;
        lp.jog = old;
        self.lp = lp;
        if let Some(r) = &mut self.recorder {
            r.record(Entry::Instantiated(self.lp.start_values()));
        }
        self.notice = Some(Notice::PayloadSet(p));
        Ok(())
    }

    /// Runs until `shared.quit`, or for `seconds` of simulation time; the figures at the end.
    pub fn run(&mut self, rx: &Receiver<Queued>, shared: &Shared, seconds: Option<f64>) -> Result<Summary, String> {
        self.pacer.restart();
        let cpu0 = cpu_seconds();
        let t0 = self.lp.sample.t;
        // The real-time factor: simulated time over wall time between the starts of the first
        // and the latest step (the same events on both clocks).
        let mut first: Option<Instant> = None;
        let mut k: u64 = 0;
        let summary = |r: &Runner, first: Option<Instant>, latest: Instant, steps: u64| {
            let wall = first.map_or(0.0, |f| (latest - f).as_secs_f64());
            let rtf = if wall > 0.0 { (steps.saturating_sub(1)) as f64 * STEP / wall } else { 0.0 };
            let cpu = r.pacer.wall();
            Summary::of(&r.pacer.figures, &r.latency, rtf, if cpu > 0.0 { (cpu_seconds() - cpu0) / cpu } else { 0.0 })
        };
        let mut last = Summary::default();
        let mut latest = Instant::now();
        while !shared.quit.load(Ordering::Relaxed) {
            if let Some(s) = seconds {
                if self.lp.sample.t - t0 >= s - 1e-9 {
                    break;
                }
            }
            let start = self.pacer.wait();
            first.get_or_insert(start);
            latest = start;
            while let Ok(c) = rx.try_recv() {
                self.command(c)?;
            }
            if let Err(e) = self.step() {
                if let Ok(mut p) = shared.published.lock() {
                    p.failed = true;
                }
                return Err(e);
            }
            self.pacer.done(start);
            k += 1;
            // The figures' quantiles every 50 steps; the sample every step.
            if k.is_multiple_of(50) {
                last = summary(self, first, latest, k);
            }
            if let Ok(mut p) = shared.published.try_lock() {
                *p = self.published(last);
            }
        }
        Ok(summary(self, first, latest, k))
    }
}
