//! The pendant's server: one TCP port for the page (plain HTTP GET of its files and of the
//! robot FMU's URDF) and the WebSocket (`/ws`, [tungstenite]: a small, well-kept, synchronous
//! WebSocket library; a thread per connection suits a handful of local clients and keeps an
//! async runtime out of a process whose point is one real-time thread).
//!
//! The first connection is the operator; the others are view-only (told so in their `hello`,
//! their commands refused) until the operator leaves, when the next connection to arrive
//! takes over. Every connection gets the state at [`STATE_PERIOD`] (>= 60 Hz), TCP_NODELAY
//! on. A message is answered by an `ack` (the command was queued for the loop's next step) or
//! an `error` (nothing changed). More than [`FLOOD_LIMIT`] messages in a second: the rest of
//! that second is refused, once said. The operator's connection closing (or failing) stops
//! the robot at once; the loop's heartbeat watchdog would within 100 ms anyway.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use tungstenite::{Message, WebSocket};

use crate::jog::{Activity, Move, Stop};
use crate::latency::Queued;
use crate::pacing::Speed;
use crate::program;
use crate::protocol::{self, Command, Refusal, Request};
use crate::runner::{Notice, Published, Shared};

/// The state is sent every 15 ms (66.7 Hz).
pub const STATE_PERIOD: Duration = Duration::from_millis(15);
/// Messages per second a connection may send (the page sends ~30: a jog heartbeat every
/// 40 ms and the odd command).
pub const FLOOD_LIMIT: u32 = 200;

/// What the server serves.
pub struct Site {
    /// The folder with `live.html` and `live.js` (built by build/replay).
    pub assets: PathBuf,
    /// The robot FMU's URDF text.
    pub urdf: String,
    /// Where `save_program` writes its files (`live --programs DIR`).
    pub programs: PathBuf,
}

struct Server {
    shared: Arc<Shared>,
    commands: SyncSender<Queued>,
    site: Site,
    operator: Mutex<Option<u64>>,
    next_id: AtomicU64,
}

/// Serves on `listener` until the loop quits (blocks).
pub fn serve(listener: TcpListener, shared: Arc<Shared>, commands: SyncSender<Queued>, site: Site) {
    let server = Arc::new(Server { shared, commands, site, operator: Mutex::new(None), next_id: AtomicU64::new(1) });
    listener.set_nonblocking(true).expect("a listening socket can be made non-blocking");
    while !server.shared.quit.load(Ordering::Relaxed) {
        match listener.accept() {
            Ok((stream, peer)) => {
                let s = server.clone();
                std::thread::spawn(move || s.connection(stream, peer));
            }
            Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => eprintln!("live: accept: {e}"),
        }
    }
}

fn http(stream: &mut TcpStream, status: &str, kind: &str, body: &[u8]) {
    let head = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n",
        body.len()
    );
    let _ = stream.write_all(head.as_bytes()).and_then(|_| stream.write_all(body));
}

impl Server {
    fn connection(&self, mut stream: TcpStream, peer: SocketAddr) {
        let _ = stream.set_nodelay(true);
        // Peek at the request head (left in the socket for the WebSocket handshake).
        let mut head = [0u8; 4096];
        let _ = stream.set_read_timeout(Some(Duration::from_secs(5)));
        let mut n = 0;
        for _ in 0..50 {
            n = match stream.peek(&mut head) {
                Ok(n) => n,
                Err(_) => return,
            };
            if n == 0 || head[..n].windows(4).any(|w| w == b"\r\n\r\n") || n == head.len() {
                break;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        let text = String::from_utf8_lossy(&head[..n]).to_string();
        let path = text.split_whitespace().nth(1).unwrap_or("").to_string();
        let upgrade = text.to_ascii_lowercase().contains("upgrade: websocket");
        if path == "/ws" && upgrade {
            match tungstenite::accept(stream) {
                Ok(ws) => self.session(ws, peer),
                Err(e) => eprintln!("live: {peer}: WebSocket handshake failed: {e}"),
            }
            return;
        }
        // A plain GET: drain the request, answer.
        let _ = stream.read(&mut head);
        let file = |name: &str, kind: &str, stream: &mut TcpStream| match std::fs::read(self.site.assets.join(name)) {
            Ok(bytes) => http(stream, "200 OK", kind, &bytes),
            Err(e) => http(
                stream,
                "500 Internal Server Error",
                "text/plain",
                format!("{name}: {e}: build/replay bundles the page").as_bytes(),
            ),
        };
        match path.as_str() {
            "/" | "/index.html" => file("live.html", "text/html; charset=utf-8", &mut stream),
            "/live.js" => file("live.js", "text/javascript; charset=utf-8", &mut stream),
            "/robot.urdf" => http(&mut stream, "200 OK", "application/xml", self.site.urdf.as_bytes()),
            _ => http(&mut stream, "404 Not Found", "text/plain", b"not here: / is the pendant, /ws its WebSocket"),
        }
    }

    /// Takes the operator's role if free.
    fn claim(&self, id: u64) -> bool {
        let mut op = self.operator.lock().unwrap();
        if op.is_none() {
            *op = Some(id);
        }
        *op == Some(id)
    }

    fn session(&self, mut ws: WebSocket<TcpStream>, peer: SocketAddr) {
        let id = self.next_id.fetch_add(1, Ordering::Relaxed);
        let _ = ws.get_mut().set_read_timeout(Some(Duration::from_millis(2)));
        let mut operator = self.claim(id);
        let hello = |operator: bool| {
            let p = *self.shared.published.lock().unwrap();
            json!({
                "type": "hello",
                "role": if operator { "operator" } else { "viewer" },
                "message": if operator { "you are the operator: jog, move, run" } else {
                    "view only: another page is the operator; this one shows the robot and takes over when it leaves"
                },
                "step": crate::closed_loop::STEP,
                "statePeriod": STATE_PERIOD.as_secs_f64(),
                "axes": axes_json(&p),
                "peakTorque": p.peak_torque,
                "positions": protocol::MAX_POSITIONS,
            })
            .to_string()
        };
        if ws.send(Message::text(hello(operator))).is_err() {
            return self.leave(id);
        }
        let mut next_state = Instant::now();
        let (mut second, mut count, mut told) = (Instant::now(), 0u32, false);
        loop {
            if self.shared.quit.load(Ordering::Relaxed) {
                let _ = ws.close(None);
                break;
            }
            if !operator && self.claim(id) {
                operator = true;
                if ws.send(Message::text(hello(true))).is_err() {
                    break;
                }
            }
            if Instant::now() >= next_state {
                next_state += STATE_PERIOD;
                if Instant::now() > next_state {
                    next_state = Instant::now() + STATE_PERIOD;
                }
                let p = *self.shared.published.lock().unwrap();
                if ws.send(Message::text(state_json(&p))).is_err() {
                    break;
                }
            }
            match ws.read() {
                Ok(Message::Text(text)) => {
                    // The moment the runner received the command (latency.rs measures from it).
                    let received = Instant::now();
                    if second.elapsed() >= Duration::from_secs(1) {
                        (second, count, told) = (Instant::now(), 0, false);
                    }
                    count += 1;
                    let reply = if count > FLOOD_LIMIT {
                        if told {
                            None
                        } else {
                            told = true;
                            Some(protocol::error(&Refusal {
                                of: None,
                                message: format!(
                                    "flood: more than {FLOOD_LIMIT} messages in a second; the rest of this second is ignored"
                                ),
                            }))
                        }
                    } else {
                        Some(self.handle(text.as_str(), operator, received))
                    };
                    if let Some(r) = reply {
                        if ws.send(Message::text(r)).is_err() {
                            break;
                        }
                    }
                }
                Ok(Message::Binary(_)) => {
                    let r = Refusal {
                        of: None,
                        message: "binary messages are not part of the protocol: send JSON text".into(),
                    };
                    if ws.send(Message::text(protocol::error(&r))).is_err() {
                        break;
                    }
                }
                Ok(Message::Close(_)) => break,
                Ok(_) => {}
                Err(tungstenite::Error::Io(e))
                    if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) => {}
                Err(tungstenite::Error::ConnectionClosed | tungstenite::Error::AlreadyClosed) => break,
                Err(e) => {
                    eprintln!("live: {peer}: {e}");
                    break;
                }
            }
        }
        self.leave(id);
    }

    fn leave(&self, id: u64) {
        let mut op = self.operator.lock().unwrap();
        if *op == Some(id) {
            *op = None;
            // The operator is gone: stop now (the watchdog would within 100 ms).
            let _ = self.commands.try_send(Queued::now(Command::Disconnected));
        }
    }

    fn handle(&self, text: &str, operator: bool, received: Instant) -> String {
        let (request, id) = match protocol::request(text) {
            Err(r) => return protocol::error(&r),
            Ok(x) => x,
        };
        let kind = match &request {
            Request::Command(c) => c.kind(),
            Request::SaveProgram { .. } => "save_program",
        };
        if !operator {
            return protocol::error(&Refusal {
                of: Some(kind.into()),
                message: "view only: another page is the operator".into(),
            });
        }
        let c = match request {
            Request::SaveProgram { save, file } => return self.save_program(&save, file, id),
            Request::Command(c) => c,
        };
        // What the page is told of a program it plays: its name, duration, start and warnings.
        let played = match &c {
            Command::PlayProgram(p) => Some(json!({"name": p.name, "duration": p.trajectory.duration(),
                "start": deg(p.start().as_slice()), "warnings": p.warnings})),
            _ => None,
        };
        match self.commands.try_send(Queued { command: c, received }) {
            Ok(()) => match played {
                None => protocol::ack(kind, id),
                Some(program) => json!({"type": "ack", "of": kind, "id": id, "program": program}).to_string(),
            },
            Err(TrySendError::Full(_)) => protocol::error(&Refusal {
                of: Some(kind.into()),
                message: "the loop's command queue is full: send again".into(),
            }),
            Err(TrySendError::Disconnected(_)) => {
                protocol::error(&Refusal { of: Some(kind.into()), message: "the loop has stopped".into() })
            }
        }
    }

    /// The recorded positions as a program: its text, saved into the programs folder when
    /// `file` (a refusal names what is wrong and changes nothing).
    fn save_program(&self, save: &program::Save, file: bool, id: Option<Value>) -> String {
        let of = "save_program";
        let positions = self.shared.published.lock().unwrap().positions;
        let refused =
            |message: String| protocol::error(&Refusal { of: Some(of.into()), message: format!("{of}: {message}") });
        let text = match program::text_of(&positions, save) {
            Ok(t) => t,
            Err(e) => return refused(e),
        };
        let path = if file {
            match program::save_file(&self.site.programs, &save.name, &text, save.overwrite) {
                Ok(p) => Some(p.display().to_string()),
                Err(e) => return refused(e),
            }
        } else {
            None
        };
        json!({"type": "program", "of": of, "id": id, "name": save.name.to_ascii_uppercase(), "text": text, "file": path})
            .to_string()
    }
}

fn axes_json(p: &Published) -> Value {
    json!({"lower": deg(p.axes.lower.as_slice()), "upper": deg(p.axes.upper.as_slice()),
           "maxSpeed": deg(p.axes.max_speed.as_slice())})
}

/// JSON has no infinities: `null` before the first command or stop.
fn finite(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn deg(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| x.to_degrees()).collect()
}

/// The pendant's status line: what it is doing, what stopped it and why.
pub fn status_text(p: &Published) -> String {
    let doing = match p.activity {
        Activity::Idle => "ready".to_string(),
        Activity::JointJog { axis, dir } => format!("jogging J{}{}", axis + 1, if dir > 0.0 { "+" } else { "-" }),
        Activity::Moving { what: Move::Position, .. } => "moving to the position".to_string(),
        Activity::Moving { what: Move::Experiment(no), next, .. } => {
            format!("experiment {no}: {}", if next == 0 { "to its start pose" } else { "running" })
        }
        Activity::Moving { what: Move::Program, .. } => match p.program_line {
            None => "program: to its start pose".to_string(),
            Some(line) => format!("program: line {line}"),
        },
        Activity::CartesianJog { tool, axis, dir, releasing } => format!(
            "jogging {} {}{}{}",
            if tool { "TOOL" } else { "WORLD" },
            ["X", "Y", "Z", "W", "P", "R"][axis],
            if dir > 0.0 { "+" } else { "-" },
            if releasing { " (stopping)" } else { "" }
        ),
        Activity::Stopping => "stopping".to_string(),
    };
    let why = match p.stopped {
        None => String::new(),
        Some(Stop::Released) => "; stopped: released".into(),
        Some(Stop::HeartbeatLost) => "; stopped: no command for 100 ms (page closed or connection lost)".into(),
        Some(Stop::JointLimit { joint, upper }) => {
            format!(
                "; stopped: J{joint} at its joint-limit margin ({} limit less 1 deg)",
                if upper { "upper" } else { "lower" }
            )
        }
        Some(Stop::Done) => "; done".into(),
        Some(Stop::Unreachable { joint }) => format!("; refused: J{joint} of the target is outside its limits"),
        Some(Stop::Singular(s)) => format!("; stopped: near {}: jog another way", s.name()),
    };
    let notice = match p.notice {
        None => String::new(),
        Some(Notice::NotRecorded(n)) => format!("; P[{n}] is not recorded yet"),
        Some(Notice::Recorded(n)) => format!("; P[{n}] recorded"),
        Some(Notice::Unreachable { index, joint }) => format!("; P[{index}]: J{joint} outside its limits"),
        Some(Notice::ProgramUnreachable { joint }) => {
            format!("; the program's start is outside the limits (J{joint}): jog nearer, or change its first position")
        }
        Some(Notice::PayloadWhileMoving) => "; the payload is set at rest only: stop first".into(),
        Some(Notice::PayloadSet(pl)) => format!(
            "; payload {} kg at ({}, {}, {}) mm, robot and controller",
            pl.mass,
            pl.com[0] * 1e3,
            pl.com[1] * 1e3,
            pl.com[2] * 1e3
        ),
    };
    format!("{doing}{why}{notice}")
}

/// The state message (display units: deg, mm; torques N.m, currents A, motor speeds rad/s).
pub fn state_json(p: &Published) -> String {
    let s = &p.sample;
    let f = &p.summary;
    json!({
        "type": "state",
        "t": s.t,
        "wall": p.wall,
        "joints": deg(&s.q),
        "jointSpeeds": deg(&s.qd),
        "reference": deg(&s.reference),
        "tcp": {"x": s.tcp[0] * 1e3, "y": s.tcp[1] * 1e3, "z": s.tcp[2] * 1e3,
                "w": s.tcp[3].to_degrees(), "p": s.tcp[4].to_degrees(), "r": s.tcp[5].to_degrees()},
        "driveTorque": s.drive_torque,
        "loadTorque": s.load_torque,
        "peakTorque": p.peak_torque,
        "current": s.current,
        "motorSpeed": s.motor_speed,
        "override": p.override_fraction * 100.0,
        "speed": match p.speed { Speed::RealTime(x) => json!(x), Speed::AsFastAsPossible => json!("max") },
        "moving": !matches!(p.activity, Activity::Idle),
        "status": status_text(p),
        "stopped": p.stopped.map(|s| match s {
            Stop::Released => "released", Stop::HeartbeatLost => "heartbeat", Stop::JointLimit { .. } => "limit",
            Stop::Done => "done", Stop::Unreachable { .. } => "unreachable", Stop::Singular(_) => "singularity" }),
        "recorded": p.positions.map(|q| q.is_some()),
        "positions": p.positions.map(|q| q.map(|q| deg(&q))),
        "programLine": p.program_line,
        "payload": {"mass": p.payload.mass, "com": p.payload.com},
        "runner": {"rtf": f.rtf, "computeP50": f.compute_p50, "computeP99": f.compute_p99, "computeMax": f.compute_max,
                   "lateP50": f.late_p50, "lateP99": f.late_p99, "lateP999": f.late_p999, "lateMax": f.late_max,
                   "overruns": f.overruns, "resyncs": f.resyncs, "steps": f.steps, "cpuShare": f.cpu_share,
                   "fifo": p.fifo, "commandP50": f.command_p50, "commandP95": f.command_p95,
                   "commandMax": f.command_max, "commands": f.commands,
                   "commandsUnchanged": f.commands_unchanged, "commandsDropped": f.commands_dropped},
        "failed": p.failed,
        "recording": p.recording,
        "lastCommand": finite(p.last_command),
        "stopBegan": finite(p.stop_began),
    })
    .to_string()
}
