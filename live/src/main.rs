//! `live`: the real-time runner and teach pendant (run it with `build/live`; docs/live.md).
//!
//! ```text
//! live [--port N] [--listen ADDRESS] [--speed X|max] [--no-spin] [--record PATH] [--programs DIR] [--robot FMU] [--controller FMU]
//! live --bench SECONDS [--speed X] [--no-spin]      paced run, no server: the runner's figures (JSON)
//! live --bench-commands N [--speed X] [--no-spin] [--no-fifo]   N jog presses over a local WebSocket: command to drive torque (JSON)
//! live --batch N|FILE.ls [--repeat R] [--csv PATH] [--record PATH]   experiment N or a program as fast as possible (JSON figures)
//! ```

use std::net::TcpListener;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::sync_channel;
use std::sync::Arc;
use std::time::Instant;

use live::closed_loop::STEP;
use live::fmi::Unpacked;
use live::jog::Activity;
use live::latency::Queued;
use live::pacing::Speed;
use live::program::Loaded;
use live::protocol::Command;
use live::runner::{realtime_priority, spawn_loop, Runner};
use live::server::{serve, Site};

/// The default port: fixed, so that the URL is always the same.
const DEFAULT_PORT: u16 = 8765;

const USAGE: &str =
    "usage: live [--port N] [--listen ADDRESS] [--speed X|max] [--no-spin] [--no-fifo] [--record PATH] [--programs DIR] [--robot FMU] [--controller FMU]
       live --bench SECONDS [--speed X] [--no-spin]
       live --bench-commands N [--speed X] [--no-spin] [--no-fifo]
       live --batch EXPERIMENT|FILE.ls [--repeat R] [--csv PATH] [--record PATH]
  --port N          port (default 8765), on 127.0.0.1 unless --listen
  --listen ADDRESS  listen on ADDRESS instead of 127.0.0.1 (e.g. 0.0.0.0: anyone on the network can drive the robot)
  --speed X|max     0.1..1 of real time (default 1), or max: as fast as possible
  --no-spin         sleep to each deadline without spinning its last 80 us
  --no-fifo         keep the loop thread at normal priority (by default it asks for SCHED_FIFO, granted to root)
  --bench SECONDS   run the loop paced for SECONDS without a server, print the runner's figures as JSON
  --bench-commands N  serve on an ephemeral port of 127.0.0.1, press and release J1 N times from a WebSocket
                    client as the page does, print the command to drive torque latency (p50/p95/max, us) as JSON
  --batch N         run experiment N (1..11) as fast as possible, print its figures as JSON, --csv writes the outputs
  --batch FILE.ls   the same for a TP program, the robot starting at rest at its start (the pendant's play_program)
  --repeat R        with --batch: run it R times, print the fastest, the median and the slowest
  --record PATH     record the session (every step's inputs and outputs, every command) into PATH, a CSV that
                    examples/python/live_replay.py replays through FMPy and examples/python/replay.py shows in 3D
  --programs DIR    the folder the pendant's \"save program\" writes NAME.ls into (default target/programs)
  --robot, --controller  the FMUs (default target/fmu/FanucAM100iB.fmu, target/fmu/FanucAM100iBController.fmu)";

/// What `--batch` runs.
#[derive(Clone)]
enum Batch {
    Experiment(usize),
    /// A program's path and the program read and planned.
    Program(PathBuf, Arc<Loaded>),
}

struct Options {
    port: u16,
    listen: String,
    speed: Speed,
    spin: bool,
    fifo: bool,
    robot: PathBuf,
    controller: PathBuf,
    bench: Option<f64>,
    bench_commands: Option<usize>,
    batch: Option<Batch>,
    programs: PathBuf,
    csv: Option<PathBuf>,
    record: Option<PathBuf>,
    repeat: usize,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn options() -> Result<Options, String> {
    let mut o = Options {
        port: DEFAULT_PORT,
        listen: "127.0.0.1".into(),
        speed: Speed::RealTime(1.0),
        spin: true,
        fifo: true,
        robot: root().join("target/fmu/FanucAM100iB.fmu"),
        controller: root().join("target/fmu/FanucAM100iBController.fmu"),
        bench: None,
        bench_commands: None,
        batch: None,
        programs: root().join("target/programs"),
        csv: None,
        record: None,
        repeat: 1,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |name: &str| args.next().ok_or_else(|| format!("{name} needs a value\n{USAGE}"));
        match a.as_str() {
            "--port" => {
                let v = value("--port")?;
                o.port = v.parse().map_err(|_| format!("--port {v}: a port number 1..65535"))?;
            }
            "--listen" => o.listen = value("--listen")?,
            "--speed" => {
                let v = value("--speed")?;
                o.speed = match v.as_str() {
                    "max" => Speed::AsFastAsPossible,
                    _ => match v.parse::<f64>() {
                        Ok(x) if (0.1..=1.0).contains(&x) => Speed::RealTime(x),
                        _ => return Err(format!("--speed {v}: 0.1 to 1 (of real time), or max")),
                    },
                }
            }
            "--no-spin" => o.spin = false,
            "--no-fifo" => o.fifo = false,
            "--robot" => o.robot = value("--robot")?.into(),
            "--controller" => o.controller = value("--controller")?.into(),
            "--bench" => {
                let v = value("--bench")?;
                o.bench = Some(v.parse().ok().filter(|s: &f64| *s > 0.0).ok_or(format!("--bench {v}: seconds > 0"))?);
            }
            "--bench-commands" => {
                let v = value("--bench-commands")?;
                o.bench_commands = Some(
                    v.parse()
                        .ok()
                        .filter(|n| (1..=10_000).contains(n))
                        .ok_or(format!("--bench-commands {v}: 1..10000 presses"))?,
                );
            }
            "--batch" => {
                let v = value("--batch")?;
                o.batch = Some(if v.to_ascii_lowercase().ends_with(".ls") {
                    let text = std::fs::read_to_string(&v).map_err(|e| format!("--batch {v}: {e}"))?;
                    Batch::Program(v.clone().into(), Loaded::new(&text).map_err(|e| format!("--batch {v}: {e}"))?)
                } else {
                    Batch::Experiment(
                        v.parse()
                            .ok()
                            .filter(|n| (1..=11).contains(n))
                            .ok_or(format!("--batch {v}: an experiment 1..11, or a program FILE.ls"))?,
                    )
                });
            }
            "--programs" => o.programs = value("--programs")?.into(),
            "--repeat" => {
                let v = value("--repeat")?;
                o.repeat =
                    v.parse().ok().filter(|n| (1..=1000).contains(n)).ok_or(format!("--repeat {v}: 1..1000 runs"))?;
            }
            "--csv" => o.csv = Some(value("--csv")?.into()),
            "--record" => o.record = Some(value("--record")?.into()),
            "--help" | "-h" => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    Ok(o)
}

/// Set by SIGINT or SIGTERM: the runner ends as it would on a quit (the recording complete).
static SIGNALLED: AtomicBool = AtomicBool::new(false);

extern "C" fn on_signal(_: libc::c_int) {
    SIGNALLED.store(true, Ordering::Relaxed);
}

fn main() {
    if let Err(e) = run() {
        eprintln!("live: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let o = options()?;
    let unpacked = root().join("target/live");
    let robot = Unpacked::open(&o.robot, &unpacked.join("robot"))?;
    let controller = Unpacked::open(&o.controller, &unpacked.join("controller"))?;
    if let Some(what) = o.batch {
        return batch(robot, controller, what, o.repeat, o.csv, o.record);
    }
    let urdf = std::fs::read_to_string(robot.dir.join("resources/FanucAM100iB.urdf"))
        .map_err(|e| format!("the robot FMU's URDF: {e}"))?;
    let mut runner = Runner::new(robot, controller, None, o.speed, o.spin)?;
    if let Some(presses) = o.bench_commands {
        println!("{}", live::command_bench::run(runner, presses, o.fifo)?);
        return Ok(());
    }
    if let Some(path) = &o.record {
        runner.record_to(path)?;
    }
    let shared = runner.shared();
    // Ctrl-C or a SIGTERM ends the loop and the server as a quit does.
    for signal in [libc::SIGINT, libc::SIGTERM] {
        unsafe { libc::signal(signal, on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t) };
    }
    let watched = shared.clone();
    std::thread::spawn(move || loop {
        if SIGNALLED.load(Ordering::Relaxed) {
            watched.quit.store(true, Ordering::Relaxed);
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    });
    let (tx, rx) = sync_channel::<Queued>(64);
    if let Some(seconds) = o.bench {
        runner.fifo = o.fifo && realtime_priority();
        let s = runner.run(&rx, &shared, Some(seconds))?;
        report_recording(&mut runner)?;
        println!(
            "{}",
            serde_json::json!({"seconds": seconds, "spin": o.spin, "fifo": runner.fifo, "rtf": s.rtf, "steps": s.steps,
                "computeP50": s.compute_p50, "computeP99": s.compute_p99, "computeMax": s.compute_max,
                "lateP50": s.late_p50, "lateP99": s.late_p99, "lateP999": s.late_p999, "lateMax": s.late_max,
                "overruns": s.overruns, "resyncs": s.resyncs, "cpuShare": s.cpu_share})
        );
        return Ok(());
    }
    let address = format!("{}:{}", o.listen, o.port);
    let listener = TcpListener::bind(&address).map_err(|e| format!("cannot listen on {address}: {e} (--port N)"))?;
    println!("live: the pendant is at http://{address}/ (Ctrl-C stops)");
    let site = Site { assets: root().join("replay/dist"), urdf, programs: o.programs };
    let looping = spawn_loop(runner, rx, shared.clone(), o.fifo)?;
    serve(listener, shared, tx, site);
    let (mut runner, r) = looping.join().map_err(|_| "the real-time loop panicked".to_string())?;
    r.and_then(|_| report_recording(&mut runner))
}

/// Ends the recording, if any, saying where it is.
fn report_recording(runner: &mut Runner) -> Result<(), String> {
    if let Some((rows, stalls)) = runner.finish_recording()? {
        eprintln!("live: recorded {rows} steps ({stalls} waits for the writer)");
    }
    Ok(())
}

/// Experiment `no` (or a program) as fast as possible from its start pose, `repeat` times (the
/// figures: the fastest, the median and the slowest; the outputs, CSV and recording of the
/// first run).
fn batch(
    robot: Unpacked,
    controller: Unpacked,
    what: Batch,
    repeat: usize,
    csv: Option<PathBuf>,
    record: Option<PathBuf>,
) -> Result<(), String> {
    let (rows, first) = batch_run(robot.clone(), controller.clone(), &what, record)?;
    let mut walls = vec![first];
    for _ in 1..repeat {
        walls.push(batch_run(robot.clone(), controller.clone(), &what, None)?.1);
    }
    walls.sort_by(f64::total_cmp);
    let (wall, median, slowest) = (walls[0], walls[walls.len() / 2], walls[walls.len() - 1]);
    let simulated = rows.last().unwrap().t;
    if let Some(path) = csv {
        let mut text = String::from("time");
        for what in ["joint[{i}].angle", "drive[{i}].torque", "motor[{i}].torque"] {
            for i in 1..=6 {
                text += &format!(",{}", what.replace("{i}", &i.to_string()));
            }
        }
        text += "\n";
        for r in &rows {
            text += &format!("{}", r.t);
            for v in r.q.iter().chain(&r.drive_torque).chain(&r.load_torque) {
                text += &format!(",{v}");
            }
            text += "\n";
        }
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    println!(
        "{}",
        serde_json::json!({"experiment": match &what { Batch::Experiment(no) => Some(*no), Batch::Program(..) => None },
            "program": match &what { Batch::Program(path, _) => Some(path.display().to_string()), Batch::Experiment(_) => None },
            "steps": rows.len() - 1, "step": STEP, "simulated": simulated,
            "repeat": repeat, "wall": wall, "rtf": simulated / wall, "wallMedian": median,
            "rtfMedian": simulated / median, "wallMax": slowest, "usPerStep": wall / (rows.len() - 1) as f64 * 1e6})
    );
    Ok(())
}

/// One run of [`batch`]: the closed loop through the C API, every output kept in memory
/// (reserved before); the wall time of the run (the instantiation before it not counted).
fn batch_run(
    robot: Unpacked,
    controller: Unpacked,
    what: &Batch,
    record: Option<PathBuf>,
) -> Result<(Vec<live::closed_loop::Sample>, f64), String> {
    let (start, command) = match what {
        Batch::Experiment(no) => {
            (am100ib::control::experiment(*no).map_err(|e| e.to_string())?.0, Command::Experiment(*no))
        }
        Batch::Program(_, p) => (*p.start(), Command::PlayProgram(p.clone())),
    };
    let mut runner = Runner::new(robot, controller, Some(start), Speed::AsFastAsPossible, false)?;
    if let Some(path) = &record {
        runner.record_to(path)?;
    }
    runner.command(Queued::now(Command::Override(100.0)))?;
    let t0 = Instant::now();
    runner.command(Queued::now(command))?;
    let mut rows = Vec::with_capacity(20_000);
    rows.push(runner.lp.sample);
    while runner.lp.jog.activity != Activity::Idle {
        // Hold to run: the batch holds the key (the pendant's clock is the simulation time).
        let t = runner.lp.sample.t;
        runner.lp.jog.heartbeat(t);
        runner.step()?;
        rows.push(runner.lp.sample);
    }
    let wall = t0.elapsed().as_secs_f64();
    report_recording(&mut runner)?;
    Ok((rows, wall))
}
