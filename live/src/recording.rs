//! Recording a live session (`live --record PATH`, docs/live.md "Recording and replay"): every
//! communication step as the master did it, every instantiation with every value it set, and
//! every command with the step it took effect at, in one CSV file that
//! `examples/python/live_replay.py` replays through FMPy to the same bits and
//! `examples/python/replay.py` turns into the 3D replay page.
//!
//! The file: a header line of column names; then lines `# <kind> <JSON>` (skipped by CSV
//! readers that take `#` as a comment, numpy's among them) and one row per step, in order:
//! - `# recording {...}`: the format version, the communication step, the master algorithm,
//!   the FMUs (file and GUID);
//! - `# instantiate {"step", "time", "robot": {...}, "controller": {...}}`: both FMUs made anew
//!   before row `step` (at the start, after a payload change), with every value set before
//!   initialization, by variable name, and the start time;
//! - `# command {"step", "wall", "command"}`: an operator's command (the protocol's message)
//!   applied before row `step`'s inputs were set, at `wall` (the loop's clock, s);
//! - `# program_start {"step", "time"}`: a played program's move to its start ends with row
//!   `step` (the next row, at `time`: its reference is the move's last, the start at rest), and
//!   the program's time 0 is `time`: the external reference of every row after it, while the
//!   program runs, is the program's at the row's time less `time` (examples/python/live_program.py checks it against the
//!   controller FMU playing the program's text);
//! - a row: `step`, `time` (s), the robot's outputs at `time` (the measurement the controller
//!   was given), the controller's other inputs then and its torque output, set on the robot for
//!   the step from `time` ([`COLUMNS`]). Numbers are written so that they read back exactly
//!   (shortest round-trip form).
//!
//! The loop hands each entry to a writer thread through a bounded channel (preallocated: no
//! allocation per step); should the writer fall behind by the whole channel (8 s of steps), the
//! loop waits for it rather than lose a row, and counts the wait (`stalls`).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{sync_channel, Receiver, SyncSender, TrySendError};
use std::thread::JoinHandle;

use crate::closed_loop::{Row, STEP};
use crate::protocol::{self, Command};
use serde_json::{json, Value};

/// The format's version, in the `# recording` line.
pub const FORMAT: u32 = 1;

/// Entries the channel holds (8 s of steps at 1 kHz).
const CAPACITY: usize = 8192;

/// What the loop records.
#[derive(Debug, Clone)]
#[allow(
    clippy::large_enum_variant,
    reason = "nearly every entry is a step; boxing it would allocate on the loop's thread each step"
)]
pub enum Entry {
    /// Both FMUs made anew ([`crate::closed_loop::ClosedLoop::start_values`]).
    Instantiated(Value),
    /// An operator's command applied at `wall` (the loop's clock, s).
    Command { wall: f64, command: Command },
    /// One step.
    Step(Row),
    /// The program played starts at `time` (s, the loop's simulation time), the time of the
    /// next row, the last of its move to its start.
    ProgramStart { time: f64 },
}

/// The per-axis columns of a row after `step` and `time`, in order, and their values: the
/// robot's outputs, then the controller's inputs besides them and its output.
fn axis_columns(r: &Row) -> [(&'static str, &[f64]); 9] {
    let s = &r.sample;
    [
        ("joint[{i}].angle", &s.q),
        ("joint[{i}].speed", &s.qd),
        ("motor[{i}].torque", &s.load_torque),
        ("motor[{i}].current", &s.current),
        ("motor[{i}].speed", &s.motor_speed),
        ("reference[{i}].external.angle", &r.external[..6]),
        ("reference[{i}].external.speed", &r.external[6..12]),
        ("reference[{i}].external.acceleration", &r.external[12..]),
        ("drive[{i}].torque", &s.drive_torque),
    ]
}

/// The TCP columns (robot outputs), after the per-axis ones.
const TCP: [&str; 6] = ["tcp.x", "tcp.y", "tcp.z", "tcp.w", "tcp.p", "tcp.r"];

/// Every column name of a row, in order.
pub fn columns() -> Vec<String> {
    let mut names = vec!["step".to_string(), "time".to_string()];
    for (pattern, _) in axis_columns(&Row::default()) {
        names.extend((1..=6).map(|i| pattern.replace("{i}", &i.to_string())));
    }
    names.extend(TCP.iter().map(|n| n.to_string()));
    names
}

/// Where the FMUs came from, for the `# recording` line.
pub struct Source<'a> {
    pub robot: (&'a Path, &'a str),
    pub controller: (&'a Path, &'a str),
}

/// The loop's end of a recording.
pub struct Recorder {
    tx: Option<SyncSender<Entry>>,
    writer: Option<JoinHandle<Result<u64, String>>>,
    path: PathBuf,
    /// Entries the loop waited for the writer to take.
    pub stalls: u64,
}

impl Recorder {
    /// Creates `path` (an error names it) and starts its writer.
    pub fn create(path: &Path, source: Source) -> Result<Recorder, String> {
        let file = File::create(path).map_err(|e| format!("--record {}: {e}", path.display()))?;
        let mut out = BufWriter::new(file);
        let head = json!({
            "format": FORMAT,
            "step": STEP,
            "master": "sequential, controller first: at each row's time the controller's inputs are set \
        (external reference, then the robot's joint[i].angle and joint[i].speed, in one fmi2SetReal), its drive[i].torque \
        is read and set on the robot, the robot steps, then the controller, both by the step from the row's time",
            "robot": {"fmu": source.robot.0, "guid": source.robot.1},
            "controller": {"fmu": source.controller.0, "guid": source.controller.1},
        });
        let written = writeln!(out, "{}", columns().join(",")).and_then(|_| writeln!(out, "# recording {head}"));
        written.map_err(|e| format!("--record {}: {e}", path.display()))?;
        let (tx, rx) = sync_channel(CAPACITY);
        let shown = path.display().to_string();
        let writer = std::thread::Builder::new()
            .name("recording".into())
            .spawn(move || write_entries(rx, out).map_err(|e| format!("--record {shown}: {e}")))
            .map_err(|e| e.to_string())?;
        Ok(Recorder { tx: Some(tx), writer: Some(writer), path: path.to_path_buf(), stalls: 0 })
    }

    /// Hands `e` to the writer (waits for it, counted, when it is a whole channel behind).
    pub fn record(&mut self, e: Entry) {
        let Some(tx) = &self.tx else { return };
        match tx.try_send(e) {
            Ok(()) => {}
            Err(TrySendError::Full(e)) => {
                self.stalls += 1;
                if tx.send(e).is_err() {
                    self.tx = None;
                }
            }
            // The writer failed: finish() says why.
            Err(TrySendError::Disconnected(_)) => self.tx = None,
        }
    }

    /// Ends the recording: everything written, the rows counted (or the writer's error).
    pub fn finish(&mut self) -> Result<u64, String> {
        self.tx = None;
        match self.writer.take() {
            Some(w) => w.join().map_err(|_| format!("--record {}: the writer panicked", self.path.display()))?,
            None => Ok(0),
        }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        if let Err(e) = self.finish() {
            eprintln!("live: {e}");
        }
    }
}

/// The writer thread: each entry as its line, until the loop's end closes the channel; the
/// file is flushed whenever the writer has caught up (a runner killed loses little).
fn write_entries(rx: Receiver<Entry>, mut out: BufWriter<File>) -> std::io::Result<u64> {
    let mut step: u64 = 0;
    loop {
        let e = match rx.try_recv() {
            Ok(e) => e,
            Err(_) => {
                out.flush()?;
                match rx.recv() {
                    Ok(e) => e,
                    Err(_) => break,
                }
            }
        };
        match e {
            Entry::Instantiated(values) => {
                let mut line = json!({"step": step});
                line.as_object_mut().unwrap().extend(values.as_object().cloned().unwrap_or_default());
                writeln!(out, "# instantiate {line}")?;
            }
            Entry::Command { wall, command } => writeln!(
                out,
                "# command {}",
                json!({"step": step, "wall": wall, "command": protocol::message(&command)})
            )?,
            Entry::ProgramStart { time } => writeln!(out, "# program_start {}", json!({"step": step, "time": time}))?,
            Entry::Step(row) => {
                // `{:?}`: the shortest form that reads back as the same f64.
                write!(out, "{step},{:?}", row.sample.t)?;
                for (_, values) in axis_columns(&row) {
                    for v in values {
                        write!(out, ",{v:?}")?;
                    }
                }
                for v in &row.sample.tcp {
                    write!(out, ",{v:?}")?;
                }
                writeln!(out)?;
                step += 1;
            }
        }
    }
    out.flush()?;
    Ok(step)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_has_a_value_for_every_column() {
        let names = columns();
        assert_eq!(names.len(), 2 + 9 * 6 + 6);
        assert_eq!(names[2], "joint[1].angle");
        assert_eq!(names.last().unwrap(), "tcp.r");
        let unique: std::collections::HashSet<_> = names.iter().collect();
        assert_eq!(unique.len(), names.len());
    }

    #[test]
    fn entries_are_written_in_order_and_read_back_exactly() {
        let path = std::env::temp_dir().join(format!("live-recording-test-{}.csv", std::process::id()));
        let mut r = Recorder::create(
            &path,
            Source { robot: (Path::new("robot.fmu"), "{r}"), controller: (Path::new("controller.fmu"), "{c}") },
        )
        .unwrap();
        let mut row = Row::default();
        row.sample.t = 0.1 + 0.2;
        row.sample.q[0] = 1e-300;
        row.external[17] = -2.0f64.sqrt();
        row.sample.tcp[5] = std::f64::consts::PI;
        r.record(Entry::Instantiated(json!({"time": 0.0, "robot": {}, "controller": {}})));
        r.record(Entry::Step(row));
        r.record(Entry::Command { wall: 0.5, command: Command::Override(10.0) });
        r.record(Entry::Step(row));
        assert_eq!(r.finish().unwrap(), 2);
        let text = std::fs::read_to_string(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], columns().join(","));
        assert!(lines[1].starts_with("# recording {") && lines[1].contains("\"guid\":\"{r}\""));
        assert!(lines[2].starts_with("# instantiate {") && lines[2].contains("\"step\":0"));
        let values: Vec<f64> = lines[3].split(',').map(|v| v.parse().unwrap()).collect();
        assert_eq!(values.len(), columns().len());
        assert_eq!((values[0], values[1], values[2]), (0.0, 0.1 + 0.2, 1e-300));
        assert_eq!(values[2 + 8 * 6 - 1], -2.0f64.sqrt());
        assert_eq!(*values.last().unwrap(), std::f64::consts::PI);
        assert_eq!(lines[4], r#"# command {"command":{"percent":10.0,"type":"override"},"step":1,"wall":0.5}"#);
        assert!(lines[5].starts_with("1,"));
    }
}
