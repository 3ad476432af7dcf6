//! `live --bench-commands N`: the command to drive torque latency as a client sees the runner.
//! The runner serves on an ephemeral port of 127.0.0.1, its loop paced as `live` paces it;
//! a WebSocket client on this thread presses J1 (+ and - in turn, at 10 % override) `N`
//! times as the page does (the jog, its repeat 40 ms later, the release 60 ms after the press),
//! waiting for the robot to be at rest between presses. Every press and release changes the
//! motion, so the runner's figures (latency.rs) count `2 N` commands; the JSON gives them and
//! the client's own send-to-ack round trip. Bounded: every wait has a deadline.

use std::net::{TcpListener, TcpStream};
use std::sync::atomic::Ordering;
use std::sync::mpsc::sync_channel;
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use tungstenite::{Message, WebSocket};

use crate::latency::Queued;
use crate::runner::{spawn_loop, Runner};
use crate::server::{serve, Site};

/// How long a press is held (ms), and the period of the page's repeats (ms).
const HOLD: Duration = Duration::from_millis(60);
const REPEAT: Duration = Duration::from_millis(40);
/// The longest wait for an acknowledgement or for the robot to come to rest.
const DEADLINE: Duration = Duration::from_secs(5);

struct Client {
    ws: WebSocket<TcpStream>,
    moving: bool,
    acks: u64,
}

impl Client {
    fn connect(port: u16) -> Result<Client, String> {
        let stream =
            TcpStream::connect(("127.0.0.1", port)).map_err(|e| format!("connect to 127.0.0.1:{port}: {e}"))?;
        stream.set_nodelay(true).map_err(|e| e.to_string())?;
        let (ws, _) = tungstenite::client(format!("ws://127.0.0.1:{port}/ws"), stream)
            .map_err(|e| format!("the WebSocket handshake with the runner: {e}"))?;
        ws.get_ref().set_read_timeout(Some(Duration::from_millis(2))).map_err(|e| e.to_string())?;
        Ok(Client { ws, moving: false, acks: 0 })
    }

    fn send(&mut self, message: Value) -> Result<(), String> {
        self.ws.send(Message::text(message.to_string())).map_err(|e| format!("send: {e}"))
    }

    /// Reads what came until `until` is true or `deadline`; false at the deadline.
    fn pump(&mut self, deadline: Instant, until: impl Fn(&Client) -> bool) -> Result<bool, String> {
        while Instant::now() < deadline {
            if until(self) {
                return Ok(true);
            }
            match self.ws.read() {
                Ok(Message::Text(text)) => {
                    let m: Value = serde_json::from_str(text.as_str()).map_err(|e| e.to_string())?;
                    match m["type"].as_str() {
                        Some("ack") => self.acks += 1,
                        Some("state") => self.moving = m["moving"].as_bool().unwrap_or(true),
                        Some("error") => return Err(format!("the runner refused a command: {}", m["message"])),
                        _ => {}
                    }
                }
                Ok(_) => {}
                Err(tungstenite::Error::Io(e))
                    if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) => {}
                Err(e) => return Err(format!("the runner's WebSocket: {e}")),
            }
        }
        Ok(until(self))
    }

    /// Sends `message` and waits for its acknowledgement: the round trip (us).
    fn acknowledged(&mut self, message: Value) -> Result<f64, String> {
        let before = self.acks;
        let sent = Instant::now();
        self.send(message)?;
        if !self.pump(sent + DEADLINE, |c| c.acks > before)? {
            return Err("no acknowledgement within 5 s".into());
        }
        Ok(sent.elapsed().as_secs_f64() * 1e6)
    }
}

/// The `p` quantile of `v` (sorted).
fn quantile(v: &[f64], p: f64) -> f64 {
    v[((p * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1]
}

fn press(c: &mut Client, dir: i64, round_trips: &mut Vec<f64>) -> Result<(), String> {
    let jog = json!({"type": "jog", "frame": "joint", "axis": 1, "dir": dir});
    let pressed = Instant::now();
    round_trips.push(c.acknowledged(jog.clone())?);
    c.pump(pressed + REPEAT, |_| false)?;
    c.send(jog)?;
    c.pump(pressed + HOLD, |_| false)?;
    round_trips.push(c.acknowledged(json!({"type": "stop"}))?);
    // At rest (a state after the stop saying so) before the next press.
    if !c.pump(Instant::now() + DEADLINE, |c| !c.moving)? {
        return Err("the robot did not come to rest within 5 s of a release".into());
    }
    Ok(())
}

/// Runs the benchmark: `presses` presses, the loop under SCHED_FIFO when `fifo` and allowed.
pub fn run(runner: Runner, presses: usize, fifo: bool) -> Result<Value, String> {
    let listener = TcpListener::bind("127.0.0.1:0").map_err(|e| format!("cannot listen on 127.0.0.1: {e}"))?;
    let port = listener.local_addr().map_err(|e| e.to_string())?.port();
    let shared = runner.shared();
    let (tx, rx) = sync_channel::<Queued>(64);
    let looping = spawn_loop(runner, rx, shared.clone(), fifo)?;
    let server_shared = shared.clone();
    // The bench's client saves no program: no folder.
    let site = Site { assets: std::path::PathBuf::new(), urdf: String::new(), programs: std::path::PathBuf::new() };
    let serving = std::thread::spawn(move || serve(listener, server_shared, tx, site));
    let mut round_trips = Vec::with_capacity(2 * presses);
    let client = (|| {
        let mut c = Client::connect(port)?;
        c.acknowledged(json!({"type": "override", "percent": 10}))?;
        for k in 0..presses {
            press(&mut c, if k % 2 == 0 { 1 } else { -1 }, &mut round_trips)?;
        }
        let _ = c.ws.close(None);
        Ok::<(), String>(())
    })();
    shared.quit.store(true, Ordering::Relaxed);
    let _ = serving.join();
    let (runner, s) = looping.join().map_err(|_| "the real-time loop panicked".to_string())?;
    let (s, fifo) = (s?, runner.fifo);
    client?;
    round_trips.sort_by(f64::total_cmp);
    Ok(json!({"presses": presses, "fifo": fifo, "steps": s.steps,
        "commands": s.commands, "commandsUnchanged": s.commands_unchanged, "commandsDropped": s.commands_dropped,
        "commandP50": s.command_p50, "commandP95": s.command_p95, "commandMax": s.command_max,
        "roundTripP50": quantile(&round_trips, 0.5), "roundTripP95": quantile(&round_trips, 0.95),
        "roundTripMax": quantile(&round_trips, 1.0),
        "lateP50": s.late_p50, "lateP99": s.late_p99, "lateMax": s.late_max, "overruns": s.overruns}))
}
