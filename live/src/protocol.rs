//! The messages of the WebSocket protocol (docs/live.md): the client's commands parsed and
//! checked into [`Command`]s (every refusal names the field and the value), the server's
//! messages written as JSON.

use crate::closed_loop::Payload;
use crate::pacing::Speed;
use serde_json::{json, Map, Value};

/// Positions P[1]..P[MAX_POSITIONS] can be recorded.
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

/// A command for the loop (plain data: it crosses a bounded channel without allocating).
#[derive(Debug, Clone, Copy, PartialEq)]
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

/// Parses one text message: the command and the client's `id` to echo (if any).
pub fn parse(text: &str) -> Result<(Command, Option<Value>), Refusal> {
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
        other => {
            return Err(refuse(
                other,
                format!(
                    "unknown message type {other:?}: jog, stop, heartbeat, override, record, move_to, experiment, payload, speed"
                ),
            ))
        }
    };
    Ok((command, id))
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
    }
}
