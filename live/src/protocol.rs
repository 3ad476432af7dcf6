//! The messages of the WebSocket protocol (docs/live.md): the client's commands parsed and
//! checked into [`Command`]s (every refusal names the field and the value), the server's
//! messages written as JSON.

use std::sync::Arc;

use crate::closed_loop::Payload;
use crate::pacing::Speed;
use crate::program::{Loaded, Save};
use am100ib::control::Termination;
use serde_json::{json, Map, Value};

/// Positions `P[1]`..`P[MAX_POSITIONS]` can be recorded.
pub const MAX_POSITIONS: usize = 10;
/// The largest payload accepted (kg): the AM100iB's rated 6 kg with a margin for tooling.
pub const MAX_PAYLOAD: f64 = 10.0;
/// The farthest centre of mass accepted from the flange (m).
pub const MAX_COM: f64 = 0.5;

/// A jog frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame {
    Joint,
    World,
    Tool,
}

/// A command for the loop (it crosses a bounded channel without allocating: plain data, a
/// loaded program behind an [`Arc`]).
#[derive(Debug, Clone)]
pub enum Command {
    /// Jog `axis` (1..6: J1..J6, or X Y Z W P R) in `dir` (+1 / -1); also a heartbeat.
    Jog {
        frame: Frame,
        axis: usize,
        dir: f64,
    },
    /// Release: controlled stop.
    Stop,
    /// The operator's connection closed: a controlled stop at once (not a heartbeat).
    Disconnected,
    /// Keeps a running move alive (hold to run).
    Heartbeat,
    /// Override in percent, 1..100.
    Override(f64),
    Record(usize),
    MoveTo(usize),
    Experiment(usize),
    Payload(Payload),
    Speed(Speed),
    /// Play a program read and planned by the server (hold to run, as a move): a move to its
    /// start, then the program.
    PlayProgram(Arc<Loaded>),
}

impl PartialEq for Command {
    /// Field by field (no allocation: the loop compares commands); programs are equal when
    /// they are the same loaded program or have the same text.
    fn eq(&self, other: &Command) -> bool {
        use Command as C;
        match (self, other) {
            (C::Jog { frame: a, axis: b, dir: c }, C::Jog { frame: d, axis: e, dir: f }) => (a, b, c) == (d, e, f),
            (C::Stop, C::Stop) | (C::Disconnected, C::Disconnected) | (C::Heartbeat, C::Heartbeat) => true,
            (C::Override(a), C::Override(b)) => a == b,
            (C::Record(a), C::Record(b)) | (C::MoveTo(a), C::MoveTo(b)) | (C::Experiment(a), C::Experiment(b)) => {
                a == b
            }
            (C::Payload(a), C::Payload(b)) => a == b,
            (C::Speed(a), C::Speed(b)) => a == b,
            (C::PlayProgram(a), C::PlayProgram(b)) => Arc::ptr_eq(a, b) || a.text == b.text,
            _ => false,
        }
    }
}

/// What a message asks: a command for the loop, or something the server does itself.
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    Command(Command),
    /// The recorded positions as a `.LS` program: its text to the page, and to a file when
    /// `file` (the programs folder, `live --programs DIR`).
    SaveProgram {
        save: Save,
        file: bool,
    },
}

impl Command {
    /// The message type that carries this command.
    pub fn kind(&self) -> &'static str {
        match self {
            Command::Jog { .. } => "jog",
            Command::Stop => "stop",
            Command::Disconnected => "disconnected",
            Command::Heartbeat => "heartbeat",
            Command::Override(_) => "override",
            Command::Record(_) => "record",
            Command::MoveTo(_) => "move_to",
            Command::Experiment(_) => "experiment",
            Command::Payload(_) => "payload",
            Command::Speed(_) => "speed",
            Command::PlayProgram(_) => "play_program",
        }
    }
}

/// A refused message: its type when it had one, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    pub of: Option<String>,
    pub message: String,
}

fn refuse(of: &str, message: String) -> Refusal {
    Refusal { of: Some(of.to_string()), message }
}

fn number(m: &Map<String, Value>, of: &str, field: &str, lo: f64, hi: f64) -> Result<f64, Refusal> {
    let v = m.get(field).ok_or_else(|| refuse(of, format!("{of}: the field {field:?} is missing")))?;
    let x = v.as_f64().ok_or_else(|| refuse(of, format!("{of}: {field} = {v} is not a number")))?;
    if !(x >= lo && x <= hi) {
        return Err(refuse(of, format!("{of}: {field} = {x} is outside {lo}..{hi}")));
    }
    Ok(x)
}

fn integer(m: &Map<String, Value>, of: &str, field: &str, lo: i64, hi: i64) -> Result<usize, Refusal> {
    let v = m.get(field).ok_or_else(|| refuse(of, format!("{of}: the field {field:?} is missing")))?;
    let x = v.as_i64().ok_or_else(|| refuse(of, format!("{of}: {field} = {v} is not an integer")))?;
    if !(lo..=hi).contains(&x) {
        return Err(refuse(of, format!("{of}: {field} = {x} is outside {lo}..{hi}")));
    }
    Ok(x as usize)
}

fn string<'a>(m: &'a Map<String, Value>, of: &str, field: &str) -> Result<&'a str, Refusal> {
    let v = m.get(field).ok_or_else(|| refuse(of, format!("{of}: the field {field:?} is missing")))?;
    v.as_str().ok_or_else(|| refuse(of, format!("{of}: {field} = {} is not a string", shown(v))))
}

/// A value as a refusal quotes it: cut after 60 characters (a program text would flood it).
fn shown(v: &Value) -> String {
    let s = v.to_string();
    match s.char_indices().nth(60) {
        Some((cut, _)) => format!("{}...", &s[..cut]),
        None => s,
    }
}

/// The `save_program` message's fields.
fn save_program(m: &Map<String, Value>, of: &str) -> Result<Request, Refusal> {
    let name = string(m, of, "name")?;
    am100ib::control::check_name(name).map_err(|e| refuse(of, format!("{of}: name: {e}")))?;
    let linear = match string(m, of, "motion")? {
        "J" => false,
        "L" => true,
        other => {
            return Err(refuse(
                of,
                format!("{of}: motion = {other:?}: it is \"J\" (joint, speed in %) or \"L\" (linear, speed in mm/sec)"),
            ))
        }
    };
    let speed = if linear { number(m, of, "speed", 1.0, 2000.0)? } else { number(m, of, "speed", 1.0, 100.0)? };
    let termination = match string(m, of, "termination")? {
        "FINE" => Termination::Fine,
        t => match t.strip_prefix("CNT").and_then(|n| n.parse::<u32>().ok()).filter(|n| *n <= 100) {
            Some(n) => Termination::Cnt(n),
            None => {
                return Err(refuse(of, format!("{of}: termination = {t:?}: it is \"FINE\" or \"CNT0\"..\"CNT100\"")))
            }
        },
    };
    let flag = |field: &str| match m.get(field) {
        None => Ok(false),
        Some(Value::Bool(b)) => Ok(*b),
        Some(v) => Err(refuse(of, format!("{of}: {field} = {}: it is true or false", shown(v)))),
    };
    let save = Save { name: name.to_string(), linear, speed, termination, overwrite: flag("overwrite")? };
    Ok(Request::SaveProgram { save, file: flag("file")? })
}

/// Parses one text message: the command and the client's `id` to echo (if any).
pub fn parse(text: &str) -> Result<(Command, Option<Value>), Refusal> {
    match request(text)? {
        (Request::Command(c), id) => Ok((c, id)),
        (Request::SaveProgram { .. }, _) => {
            Err(refuse("save_program", "save_program: not a command for the loop".into()))
        }
    }
}

/// Parses one text message: what it asks and the client's `id` to echo (if any). A
/// `play_program`'s text is read and planned here (the refusal names its line).
pub fn request(text: &str) -> Result<(Request, Option<Value>), Refusal> {
    let value: Value = serde_json::from_str(text)
        .map_err(|e| Refusal { of: None, message: format!("not JSON ({e}): every message is a JSON object") })?;
    let m = value
        .as_object()
        .ok_or_else(|| Refusal { of: None, message: format!("{value} is not a JSON object with a \"type\"") })?;
    let kind = m
        .get("type")
        .and_then(Value::as_str)
        .ok_or_else(|| Refusal { of: None, message: "the message has no string field \"type\"".into() })?;
    let id = m.get("id").cloned();
    let command = match kind {
        "jog" => {
            let frame = match m.get("frame").and_then(Value::as_str) {
                Some("joint") => Frame::Joint,
                Some("world") => Frame::World,
                Some("tool") => Frame::Tool,
                other => {
                    return Err(refuse(kind, format!("jog: frame = {other:?}: it is \"joint\", \"world\" or \"tool\"")))
                }
            };
            let axis = integer(m, kind, "axis", 1, 6)?;
            let dir = match m.get("dir").and_then(Value::as_i64) {
                Some(1) => 1.0,
                Some(-1) => -1.0,
                _ => return Err(refuse(kind, format!("jog: dir = {}: it is 1 or -1", m.get("dir").unwrap_or(&Value::Null)))),
            };
            Command::Jog { frame, axis, dir }
        }
        "stop" => Command::Stop,
        "heartbeat" => Command::Heartbeat,
        "override" => Command::Override(number(m, kind, "percent", 1.0, 100.0)?),
        "record" => Command::Record(integer(m, kind, "index", 1, MAX_POSITIONS as i64)?),
        "move_to" => Command::MoveTo(integer(m, kind, "index", 1, MAX_POSITIONS as i64)?),
        "experiment" => Command::Experiment(integer(m, kind, "number", 1, 11)?),
        "payload" => {
            let mass = number(m, kind, "mass", 0.0, MAX_PAYLOAD)?;
            let com = m.get("com").and_then(Value::as_array).filter(|a| a.len() == 3);
            let com = com.ok_or_else(|| refuse(kind, "payload: com is [x, y, z] in m (flange frame)".into()))?;
            let mut c = [0.0; 3];
            for (k, v) in com.iter().enumerate() {
                match v.as_f64() {
                    Some(x) if x.abs() <= MAX_COM => c[k] = x,
                    _ => return Err(refuse(kind, format!("payload: com[{k}] = {v}: a number within +-{MAX_COM} m"))),
                }
            }
            Command::Payload(Payload { mass, com: c })
        }
        "speed" => match m.get("factor") {
            Some(Value::String(s)) if s == "max" => Command::Speed(Speed::AsFastAsPossible),
            _ => Command::Speed(Speed::RealTime(number(m, kind, "factor", 0.1, 1.0)?)),
        },
        "play_program" => {
            let text = string(m, kind, "text")?;
            Command::PlayProgram(Loaded::new(text).map_err(|e| refuse(kind, format!("play_program: text: {e}")))?)
        }
        "save_program" => return Ok((save_program(m, kind)?, id)),
        other => {
            return Err(refuse(
                other,
                format!(
                    "unknown message type {other:?}: jog, stop, heartbeat, override, record, move_to, experiment, payload, speed, play_program, save_program"
                ),
            ))
        }
    };
    Ok((Request::Command(command), id))
}

/// The message that carries `c` (what [`parse`] reads back as `c`); `disconnected`, which no
/// client sends, is the operator's connection closing.
pub fn message(c: &Command) -> Value {
    let kind = c.kind();
    match *c {
        Command::Jog { frame, axis, dir } => {
            let frame = match frame {
                Frame::Joint => "joint",
                Frame::World => "world",
                Frame::Tool => "tool",
            };
            json!({"type": kind, "frame": frame, "axis": axis, "dir": dir as i64})
        }
        Command::Stop | Command::Disconnected | Command::Heartbeat => json!({"type": kind}),
        Command::Override(percent) => json!({"type": kind, "percent": percent}),
        Command::Record(index) | Command::MoveTo(index) => json!({"type": kind, "index": index}),
        Command::Experiment(number) => json!({"type": kind, "number": number}),
        Command::Payload(p) => json!({"type": kind, "mass": p.mass, "com": p.com}),
        Command::Speed(Speed::AsFastAsPossible) => json!({"type": kind, "factor": "max"}),
        Command::Speed(Speed::RealTime(factor)) => json!({"type": kind, "factor": factor}),
        Command::PlayProgram(ref p) => json!({"type": kind, "text": p.text}),
    }
}

pub fn ack(of: &str, id: Option<Value>) -> String {
    json!({"type": "ack", "of": of, "id": id}).to_string()
}

pub fn error(r: &Refusal) -> String {
    json!({"type": "error", "of": r.of, "message": r.message}).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_parse() {
        let (c, id) = parse(r#"{"type":"jog","frame":"joint","axis":1,"dir":1,"id":7}"#).unwrap();
        assert_eq!(c, Command::Jog { frame: Frame::Joint, axis: 1, dir: 1.0 });
        assert_eq!(id, Some(json!(7)));
        assert_eq!(parse(r#"{"type":"override","percent":10}"#).unwrap().0, Command::Override(10.0));
        assert_eq!(parse(r#"{"type":"speed","factor":"max"}"#).unwrap().0, Command::Speed(Speed::AsFastAsPossible));
        let p = parse(r#"{"type":"payload","mass":6,"com":[0,0,0.1]}"#).unwrap().0;
        assert_eq!(p, Command::Payload(Payload { mass: 6.0, com: [0.0, 0.0, 0.1] }));
    }

    #[test]
    fn every_command_is_read_back_from_its_message() {
        let commands = [
            Command::Jog { frame: Frame::Tool, axis: 3, dir: -1.0 },
            Command::Jog { frame: Frame::World, axis: 6, dir: 1.0 },
            Command::Stop,
            Command::Heartbeat,
            Command::Override(12.5),
            Command::Record(10),
            Command::MoveTo(1),
            Command::Experiment(11),
            Command::Payload(Payload { mass: 6.0, com: [0.0, -0.1, 0.125] }),
            Command::Speed(Speed::RealTime(0.5)),
            Command::Speed(Speed::AsFastAsPossible),
        ];
        for c in commands {
            assert_eq!(parse(&message(&c).to_string()).unwrap().0, c);
        }
        let weld = include_str!("../../examples/programs/weld.ls");
        let c = Command::PlayProgram(Loaded::new(weld).unwrap());
        assert_eq!(parse(&message(&c).to_string()).unwrap().0, c);
        assert_eq!(message(&Command::Disconnected), json!({"type": "disconnected"}));
    }

    #[test]
    fn refusals_name_the_field_and_the_value() {
        let e = |t: &str| parse(t).unwrap_err().message;
        assert!(e("jog J1").contains("not JSON"));
        assert!(e("[1]").contains("not a JSON object"));
        assert!(e(r#"{"type":"fly"}"#).contains("unknown message type \"fly\""));
        assert!(e(r#"{"type":"override","percent":150}"#).contains("percent = 150 is outside 1..100"));
        assert!(e(r#"{"type":"jog","frame":"joint","axis":7,"dir":1}"#).contains("axis = 7"));
        assert!(e(r#"{"type":"jog","frame":"joint","axis":1,"dir":2}"#).contains("dir = 2"));
        assert!(e(r#"{"type":"jog","frame":"base","axis":1,"dir":1}"#).contains("frame"));
        assert!(e(r#"{"type":"experiment","number":12}"#).contains("number = 12"));
        assert!(e(r#"{"type":"payload","mass":60,"com":[0,0,0]}"#).contains("mass = 60"));
        assert!(e(r#"{"type":"override","percent":"x"}"#).contains("not a number"));
        // Programs: the text's line and reason.
        assert!(e(r#"{"type":"play_program"}"#).contains("play_program: the field \"text\" is missing"));
        assert!(e(r#"{"type":"play_program","text":5}"#).contains("play_program: text = 5 is not a string"));
        let bad =
            r#"{"type":"play_program","text":"/PROG X\n/MN\n   1:J P[1] 10% FINE ;\n   2:  R[1]=5 ;\n/POS\n/END\n"}"#;
        assert!(
            e(bad).starts_with("play_program: text: file line 4: program line 2: `R[1]=5` is not supported"),
            "{}",
            e(bad)
        );
        let save = |fields: &str| {
            request(&format!(r#"{{"type":"save_program",{fields}}}"#)).map(|r| r.0).map_err(|r| r.message)
        };
        let ok = r#""name":"p1","motion":"L","speed":250,"termination":"CNT50""#;
        assert_eq!(
            save(ok).unwrap(),
            Request::SaveProgram {
                save: Save {
                    name: "p1".into(),
                    linear: true,
                    speed: 250.0,
                    termination: Termination::Cnt(50),
                    overwrite: false
                },
                file: false
            }
        );
        let refused = |fields: &str| save(fields).unwrap_err();
        assert!(refused(&ok.replace("p1", "1 p")).contains("save_program: name: program name \"1 p\""));
        assert!(refused(&ok.replace("\"L\"", "\"C\"")).contains("motion = \"C\""));
        assert!(refused(&ok.replace("250", "2500")).contains("speed = 2500 is outside 1..2000"));
        assert!(refused(&ok.replace("\"L\"", "\"J\"")).contains("speed = 250 is outside 1..100"));
        assert!(refused(&ok.replace("CNT50", "CNT101")).contains("termination = \"CNT101\""));
        assert!(refused(&format!("{ok},\"file\":1")).contains("file = 1: it is true or false"));
        assert!(e(r#"{"type":"save_program","name":"A","motion":"J","speed":10,"termination":"FINE"}"#)
            .contains("not a command for the loop"));
        assert!(shown(&json!("x".repeat(100))).ends_with("xxx..."));
    }
}
