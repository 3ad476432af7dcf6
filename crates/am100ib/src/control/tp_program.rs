//! The reader of Fanuc teach-pendant programs in their ASCII form (`.LS`): the subset that
//! describes the motion, turned into [`ProgramStep`]s.
//!
//! # What is read
//! - `/PROG name` (the header line), then any blocks up to `/MN` (`/ATTR`, `/APPL`, ...):
//!   skipped.
//! - `/MN`: numbered lines `  n:instruction ;` (a `C` move's second point on a continuation
//!   line `    :  P[m] ... ;`), up to `/POS`:
//!   - `J P[n] s% FINE|CNTn`, `L P[n] speed FINE|CNTn`, `C P[n]` + `: P[m] speed FINE|CNTn`:
//!     speeds `%` (J), `mm/sec`, `cm/min`, `deg/sec` (L, C; the tool's rotation speed),
//!     `sec` and `msec` (any move: its duration); `P[n]` and `P[n:comment]`;
//!   - `WAIT x(sec)`;
//!   - `UTOOL_NUM=n` (the tool frame is the parameter set's `tool.*`, whatever n),
//!     `UFRAME_NUM=0` (positions in WORLD; other user frames are refused);
//!   - `PAYLOAD[n]` (skipped with a warning: the payload is the parameter set's `payload.*`);
//!   - comments `! ...`, commented-out lines `//...`, blank `;` lines, `END`.
//!   - Skipped with a warning, since they do not change the motion: `Arc Start[...]`,
//!     `Arc End[...]`, `Weave ...`, `Weave End`, `DO[...]=`, `RO[...]=`, `GO[...]=`,
//!     `AO[...]=`, `MESSAGE[...]`, `TIMER[...]`.
//!   - Anything else (registers, position registers `PR[...]`, `Offset`, `Tool_Offset`,
//!     `INC` and other motion options, jumps, calls, conditions, `WAIT` on I/O) is refused
//!     with its line and what is supported: the motion would not be the program's.
//! - `/POS`: `P[n]{ GP1: UF : 0, UT : t, [CONFIG : 'N U T, 0, 0, 0',] X = .. mm, Y, Z,
//!   W = .. deg, P, R };` (Cartesian) or `J1 = .. deg, ..., J6` (joint form), other groups
//!   (`GP2:` ...) skipped with a warning, extended axes (`E1`) refused.
//! - `/END`.
//!
//! Tabs and spaces are alike; numbers may be written `-.384`.
//!
//! # Turn numbers of `CONFIG`
//! Writers differ on which joints the three numbers count (see
//! [`Configuration`](crate::robot::Configuration)): the third is J6's; J4's is whichever
//! of the first two is not zero (J1 and J5 cannot turn past 180 deg on this robot); both
//! non-zero is refused.

use super::program::{Motion, ProgramStep, Speed, Target, Termination};
use crate::robot::{rotation_from_wpr, Configuration, Pose, Vec3, Vec6, N_JOINTS};
// BTreeMap, not HashMap: a HashMap seeds its hasher from the OS (on Windows `ProcessPrng` in
// bcryptprimitives.dll, which Wine 8 does not have), and the controller DLL links this reader.
use std::collections::BTreeMap;

/// Why a program was refused: the file line and the reason (the reason names the program
/// line where there is one).
#[derive(Debug, Clone, PartialEq)]
pub struct TpError {
    /// The line of the file (1-based).
    pub file_line: usize,
    /// What is wrong and what is supported.
    pub reason: String,
}

impl std::fmt::Display for TpError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "file line {}: {}", self.file_line, self.reason)
    }
}

impl std::error::Error for TpError {}

/// A program read from `.LS` text.
#[derive(Debug, Clone, PartialEq)]
pub struct TpProgram {
    /// The name of `/PROG`.
    pub name: String,
    /// The motion, one step per move or wait, each with its program line number.
    pub steps: Vec<ProgramStep>,
    /// What was skipped, one line each.
    pub warnings: Vec<String>,
}

/// What the instructions of `/MN` support, for the refusals.
pub const SUPPORTED: &str =
    "supported are J/L/C moves to P[n] with %, mm/sec, cm/min, deg/sec, sec or msec and FINE or \
CNTn, WAIT x(sec), UTOOL_NUM=n, UFRAME_NUM=0, PAYLOAD[n] (skipped), comments; skipped with a warning: Arc Start/End, \
Weave, DO/RO/GO/AO outputs, MESSAGE, TIMER";

const SKIPPED: [&str; 10] =
    ["ARC START", "ARC END", "WEAVE", "DO[", "RO[", "GO[", "AO[", "MESSAGE[", "TIMER[", "TIME "];

fn err(file_line: usize, reason: impl Into<String>) -> TpError {
    TpError { file_line, reason: reason.into() }
}

/// A move as written in `/MN`, its positions still names.
struct Written {
    file_line: usize,
    line: usize,
    kind: char,
    points: Vec<usize>,
    speed: Speed,
    termination: Termination,
}

/// Reads a `.LS` program.
pub fn parse_tp(text: &str) -> Result<TpProgram, TpError> {
    let lines: Vec<&str> = text.lines().collect();
    let mut name = String::new();
    let mut section = "";
    let mut written: Vec<Written> = Vec::new();
    let mut waits: Vec<(usize, usize, f64)> = Vec::new(); // (file line, program line, s), kept in order below
    let mut order: Vec<(bool, usize)> = Vec::new(); // (is a wait, index)
    let mut warnings = Vec::new();
    let mut positions: BTreeMap<usize, (usize, Target)> = BTreeMap::new();
    let mut pending_c: Option<Written> = None;
    let mut k = 0;
    let mut ended = false;
    while k < lines.len() {
        let file_line = k + 1;
        let raw = lines[k].replace('\t', " ");
        let trimmed = raw.trim();
        k += 1;
        if trimmed.is_empty() {
            continue;
        }
        if let Some(rest) = trimmed.strip_prefix('/') {
            let head = rest.split_whitespace().next().unwrap_or("");
            match head {
                "PROG" => name = rest[4..].split_whitespace().next().unwrap_or("").to_string(),
                "ATTR" | "APPL" | "APPLICATION" => section = "skip",
                "MN" => section = "MN",
                "POS" => {
                    if let Some(c) = &pending_c {
                        return Err(err(
                            c.file_line,
                            format!("program line {}: the C move has no second point", c.line),
                        ));
                    }
                    section = "POS"
                }
                "END" => {
                    ended = true;
                    break;
                }
                _ => section = "skip",
            }
            continue;
        }
        match section {
            "MN" => {
                let (number, body) = split_number(trimmed)
                    .ok_or_else(|| err(file_line, format!("`{trimmed}` is not a program line (`n:instruction ;`)")))?;
                let body = body.trim().trim_end_matches(';').trim();
                if let Some(c) = pending_c.take() {
                    // The continuation of a C move: `: P[m] speed termination`.
                    if number.is_some() {
                        return Err(err(
                            file_line,
                            format!("program line {}: the C move's second point must follow on a `:` line", c.line),
                        ));
                    }
                    let tokens: Vec<&str> = body.split_whitespace().collect();
                    let (point, rest) = point_and_rest(&tokens, file_line, c.line)?;
                    let (speed, termination) = speed_and_termination(rest, file_line, c.line)?;
                    let mut c = c;
                    c.points.push(point);
                    c.speed = speed;
                    c.termination = termination;
                    order.push((false, written.len()));
                    written.push(c);
                    continue;
                }
                let Some(line) = number else {
                    return Err(err(file_line, "a continuation line `:` without a C move before it"));
                };
                if ended || body.eq_ignore_ascii_case("END") {
                    ended = true;
                    continue;
                }
                if body.is_empty() || body.starts_with('!') || body.starts_with("//") {
                    continue;
                }
                let upper = body.to_ascii_uppercase();
                let first = body.chars().next().unwrap_or(' ');
                let second = body.chars().nth(1).unwrap_or(' ');
                if matches!(first, 'J' | 'L' | 'C') && second == ' ' {
                    let tokens: Vec<&str> = body[1..].split_whitespace().collect();
                    let (point, rest) = point_and_rest(&tokens, file_line, line)?;
                    if first == 'C' {
                        if !rest.is_empty() {
                            return Err(err(
                                file_line,
                                format!("program line {line}: a C move gives its via point here and the end point, speed and termination on the next `:` line"),
                            ));
                        }
                        pending_c = Some(Written {
                            file_line,
                            line,
                            kind: 'C',
                            points: vec![point],
                            speed: Speed::Percent(0.0),
                            termination: Termination::Fine,
                        });
                        continue;
                    }
                    let (speed, termination) = speed_and_termination(rest, file_line, line)?;
                    order.push((false, written.len()));
                    written.push(Written { file_line, line, kind: first, points: vec![point], speed, termination });
                } else if let Some(rest) = upper.strip_prefix("WAIT") {
                    let rest = rest.trim();
                    let seconds = rest
                        .strip_suffix("(SEC)")
                        .and_then(|n| n.trim().parse::<f64>().ok())
                        .filter(|s| s.is_finite() && *s >= 0.0)
                        .ok_or_else(|| {
                            err(file_line, format!("program line {line}: `{body}`: only WAIT x(sec) with a time x >= 0 is supported (no I/O, no registers)"))
                        })?;
                    order.push((true, waits.len()));
                    waits.push((file_line, line, seconds));
                } else if let Some(n) = upper.strip_prefix("UFRAME_NUM") {
                    let n = n.trim().trim_start_matches('=').trim();
                    if n != "0" {
                        return Err(err(file_line, format!("program line {line}: UFRAME_NUM={n}: only the WORLD frame (UFRAME_NUM=0) is supported; give the positions in WORLD")));
                    }
                } else if upper.starts_with("UTOOL_NUM") {
                    // One tool: the parameter set's tool.*.
                } else if upper.starts_with("PAYLOAD[") {
                    warnings.push(format!(
                        "program line {line}: `{body}` skipped: the payload is the parameter set's payload.*"
                    ));
                } else if SKIPPED.iter().any(|s| upper.starts_with(s)) {
                    warnings.push(format!("program line {line}: `{body}` skipped: it does not change the motion"));
                } else {
                    return Err(err(file_line, format!("program line {line}: `{body}` is not supported; {SUPPORTED}")));
                }
            }
            "POS" => {
                if let Some(rest) = trimmed.strip_prefix("P[") {
                    let close = rest
                        .find(']')
                        .ok_or_else(|| err(file_line, format!("`{trimmed}`: a position starts `P[n]{{`")))?;
                    let number = point_number(&rest[..close], file_line)?;
                    // The block up to `};`.
                    let mut block = String::new();
                    let start = file_line;
                    let mut after = rest[close + 1..].trim_start().trim_start_matches('{').to_string();
                    loop {
                        if let Some(end) = after.find("};") {
                            block.push_str(&after[..end]);
                            break;
                        }
                        block.push_str(&after);
                        block.push('\n');
                        if k >= lines.len() {
                            return Err(err(start, format!("P[{number}] has no closing `}};`")));
                        }
                        after = lines[k].replace('\t', " ");
                        k += 1;
                    }
                    let target = position(&block, start, number, &mut warnings)?;
                    if positions.insert(number, (start, target)).is_some() {
                        return Err(err(start, format!("P[{number}] is defined twice")));
                    }
                } else {
                    return Err(err(file_line, format!("`{trimmed}` in /POS: positions are `P[n]{{ GP1: ... }};`")));
                }
            }
            _ => {}
        }
    }
    if !ended {
        return Err(err(lines.len(), "the program has no /END"));
    }
    if let Some(c) = pending_c {
        return Err(err(c.file_line, format!("program line {}: the C move has no second point", c.line)));
    }
    let resolve = |w: &Written, p: usize| -> Result<Target, TpError> {
        positions
            .get(&p)
            .map(|(_, t)| *t)
            .ok_or_else(|| err(w.file_line, format!("program line {}: P[{p}] is not defined in /POS", w.line)))
    };
    let mut steps = Vec::with_capacity(order.len());
    for (is_wait, i) in order {
        if is_wait {
            let (_, line, seconds) = waits[i];
            steps.push(ProgramStep {
                line,
                motion: Motion::Wait(seconds),
                speed: Speed::Duration(seconds),
                termination: Termination::Fine,
            });
            continue;
        }
        let w = &written[i];
        let motion = match w.kind {
            'J' => Motion::Joint(resolve(w, w.points[0])?),
            'L' => Motion::Linear(resolve(w, w.points[0])?),
            _ => Motion::Circular { via: resolve(w, w.points[0])?, to: resolve(w, w.points[1])? },
        };
        steps.push(ProgramStep { line: w.line, motion, speed: w.speed, termination: w.termination });
    }
    Ok(TpProgram { name, steps, warnings })
}

/// `  12:L P[1] ...` -> (Some(12), "L P[1] ..."); `   :  P[2] ...` -> (None, "P[2] ...").
fn split_number(line: &str) -> Option<(Option<usize>, &str)> {
    let colon = line.find(':')?;
    let head = line[..colon].trim();
    if head.is_empty() {
        return Some((None, &line[colon + 1..]));
    }
    head.parse::<usize>().ok().map(|n| (Some(n), &line[colon + 1..]))
}

fn point_number(inside: &str, file_line: usize) -> Result<usize, TpError> {
    let digits = inside.split(':').next().unwrap_or("").trim();
    digits.parse::<usize>().map_err(|_| err(file_line, format!("`P[{inside}]`: a position is P[n] with a number n")))
}

/// The `P[n]` (or `P[n:comment]`) that starts `tokens`, and the tokens after it.
fn point_and_rest<'a>(tokens: &'a [&'a str], file_line: usize, line: usize) -> Result<(usize, &'a [&'a str]), TpError> {
    // A comment in the brackets may contain spaces: join until the closing bracket.
    let mut text = String::new();
    for (i, t) in tokens.iter().enumerate() {
        text.push_str(t);
        if t.contains(']') {
            let Some(inside) = text.strip_prefix("P[").and_then(|r| r.split(']').next()) else { break };
            return Ok((point_number(inside, file_line)?, &tokens[i + 1..]));
        }
        text.push(' ');
    }
    Err(err(
        file_line,
        format!("program line {line}: a move goes to a position P[n] (position registers PR[n] are not supported)"),
    ))
}

fn speed_and_termination(tokens: &[&str], file_line: usize, line: usize) -> Result<(Speed, Termination), TpError> {
    let bad = |what: String| err(file_line, format!("program line {line}: {what}"));
    let (Some(speed), Some(term)) = (tokens.first(), tokens.get(1)) else {
        return Err(bad("a move needs a speed and a termination (FINE or CNTn)".into()));
    };
    let lower = speed.to_ascii_lowercase();
    let number = |suffix: &str| -> Option<f64> { lower.strip_suffix(suffix).and_then(|n| n.parse::<f64>().ok()) };
    let speed = if let Some(p) = number("%") {
        Speed::Percent(p)
    } else if let Some(v) = number("mm/sec") {
        Speed::Linear(v / 1000.0)
    } else if let Some(v) = number("cm/min") {
        Speed::Linear(v / 100.0 / 60.0)
    } else if let Some(v) = number("deg/sec") {
        Speed::Angular(v.to_radians())
    } else if let Some(v) = number("msec") {
        Speed::Duration(v / 1000.0)
    } else if let Some(v) = number("sec") {
        Speed::Duration(v)
    } else {
        return Err(bad(format!(
            "speed `{speed}`: supported are %, mm/sec, cm/min, deg/sec, sec, msec (no registers)"
        )));
    };
    let value = match speed {
        Speed::Percent(v) | Speed::Linear(v) | Speed::Angular(v) | Speed::Duration(v) => v,
    };
    let in_range = match speed {
        Speed::Percent(p) => p > 0.0 && p <= 100.0,
        _ => value > 0.0 && value.is_finite(),
    };
    if !in_range {
        return Err(bad(format!("speed `{speed:?}` out of range: % in (0, 100], the others > 0")));
    }
    let upper = term.to_ascii_uppercase();
    let termination = if upper == "FINE" {
        Termination::Fine
    } else if let Some(n) = upper.strip_prefix("CNT").and_then(|n| n.parse::<u32>().ok()).filter(|n| *n <= 100) {
        Termination::Cnt(n)
    } else {
        return Err(bad(format!("termination `{term}`: supported are FINE and CNT0..CNT100")));
    };
    if tokens.len() > 2 {
        return Err(bad(format!(
            "motion option `{}` is not supported (the motion would differ)",
            tokens[2..].join(" ")
        )));
    }
    Ok((speed, termination))
}

/// The target of a `P[n]{ ... }` block (its text between the braces).
fn position(block: &str, file_line: usize, number: usize, warnings: &mut Vec<String>) -> Result<Target, TpError> {
    let bad = |what: String| err(file_line, format!("P[{number}]: {what}"));
    // The groups: `GP1:` ... `GP2:` ...
    let mut groups: Vec<(String, String)> = Vec::new();
    for part in block.split("GP").skip(1) {
        let (id, body) = part.split_once(':').ok_or_else(|| bad("a group is `GPn:`".into()))?;
        groups.push((id.trim().to_string(), body.to_string()));
    }
    let gp1 = groups.iter().find(|(id, _)| id == "1").ok_or_else(|| bad("no GP1 group".into()))?;
    for (id, _) in groups.iter().filter(|(id, _)| id != "1") {
        warnings.push(format!("P[{number}]: group GP{id} skipped (one motion group: the robot)"));
    }
    // Key/value pairs; CONFIG's value is quoted and has commas.
    let mut values: BTreeMap<String, String> = BTreeMap::new();
    let mut rest = gp1.1.as_str();
    while !rest.trim().is_empty() {
        let (key, after) = match rest.split_once([':', '=']) {
            Some(x) => x,
            None => return Err(bad(format!("`{}`: expected `name = value`", rest.trim()))),
        };
        let after = after.trim_start();
        let (value, remaining) = if let Some(q) = after.strip_prefix('\'') {
            let end = q.find('\'').ok_or_else(|| bad("CONFIG's quote is not closed".into()))?;
            (q[..end].to_string(), q[end + 1..].trim_start().trim_start_matches(','))
        } else {
            match after.split_once(',') {
                Some((v, r)) => (v.to_string(), r),
                None => (after.to_string(), ""),
            }
        };
        values.insert(key.trim().to_ascii_uppercase(), value.trim().to_string());
        rest = remaining;
    }
    if let Some(uf) = values.get("UF") {
        if uf != "0" {
            return Err(bad(format!(
                "UF : {uf}: only the WORLD frame (UF : 0) is supported; give the position in WORLD"
            )));
        }
    }
    if values.keys().any(|k| k.starts_with('E') && k[1..].parse::<u32>().is_ok()) {
        return Err(bad("extended axes (E1, ...) are not supported".into()));
    }
    let read = |key: &str, unit: &str| -> Result<f64, TpError> {
        let v = values.get(key).ok_or_else(|| bad(format!("no {key}")))?;
        let number =
            v.strip_suffix(unit).map(str::trim).ok_or_else(|| bad(format!("{key} = {v}: the unit must be {unit}")))?;
        number.parse::<f64>().map_err(|_| bad(format!("{key} = {v}: not a number")))
    };
    if values.contains_key("J1") {
        let j = (0..N_JOINTS)
            .map(|i| read(&format!("J{}", i + 1), "deg").map(f64::to_radians))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(Target::Joints(Vec6::from_column_slice(&j)));
    }
    let xyz = Vec3::new(read("X", "mm")?, read("Y", "mm")?, read("Z", "mm")?) / 1000.0;
    let wpr = Vec3::new(read("W", "deg")?, read("P", "deg")?, read("R", "deg")?).map(f64::to_radians);
    let configuration = match values.get("CONFIG") {
        Some(c) => parse_config(c).map_err(|e| bad(format!("CONFIG : '{c}': {e}")))?,
        None => return Err(bad("a Cartesian position needs its CONFIG : 'N U T, 0, 0, 0'".into())),
    };
    Ok(Target::Pose { pose: Pose { rotation: rotation_from_wpr(&wpr), position: xyz }, configuration })
}

/// `N U T, 0, 0, 0` (letters in any of `N/F`, `U/D`, `T/B`; three turn numbers).
pub fn parse_config(text: &str) -> Result<Configuration, String> {
    let tokens: Vec<String> =
        text.split([',', ' ']).map(str::trim).filter(|t| !t.is_empty()).map(str::to_ascii_uppercase).collect();
    let letters: Vec<&String> = tokens.iter().filter(|t| t.chars().all(|c| c.is_ascii_alphabetic())).collect();
    let turns: Vec<i32> = tokens.iter().filter_map(|t| t.parse::<i32>().ok()).collect();
    let has = |a: &str, b: &str| letters.iter().find(|l| l.as_str() == a || l.as_str() == b).map(|l| l.as_str() == a);
    let (Some(flip), Some(up), Some(top)) = (has("F", "N"), has("U", "D"), has("T", "B")) else {
        return Err("the configuration is three letters N/F, U/D, T/B and three turn numbers".into());
    };
    if letters.len() != 3 || turns.len() != 3 || tokens.len() != 6 {
        return Err("the configuration is three letters N/F, U/D, T/B and three turn numbers".into());
    }
    let j4 = match (turns[0], turns[1]) {
        (0, t) | (t, 0) => t,
        _ => {
            return Err(
                "the first two turn numbers are both non-zero: only J4 (and J6, the third) can turn on this robot"
                    .into(),
            )
        }
    };
    let mut all = [0; N_JOINTS];
    all[3] = j4;
    all[5] = turns[2];
    Ok(Configuration { flip, up, top, turns: all })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{MotionPlan, PlanLimits};
    use crate::robot::{configuration_of, inverse_kinematics, RobotParams};

    /// The shipped example.
    const WELD: &str = include_str!("../../../../examples/programs/weld.ls");

    fn program(mn: &str, pos: &str) -> String {
        format!("/PROG  TEST\n/ATTR\nOWNER = MNEDITOR;\n/MN\n{mn}/POS\n{pos}/END\n")
    }

    const P1: &str = "P[1]{\n   GP1:\n\tUF : 0, UT : 1,\n\tJ1= 0.000 deg,\tJ2= 0 deg,\tJ3= 0 deg,\n\tJ4= 0 deg,\tJ5= -60 deg,\tJ6= 0 deg\n};\n";
    const P2: &str = "P[2]{\n   GP1:\n\tUF : 0, UT : 1,\t\tCONFIG : 'F U T, 0, 0, 0',\n\tX = 700 mm,\tY = -.384 mm,\tZ = 50 mm,\n\tW = 180 deg,\tP = -45 deg,\tR = 0 deg\n   GP2:\n\tUF : 0, UT : 1,\n\tJ1= 10 deg\n};\n";

    #[test]
    fn the_example_weld_parses_and_plans() {
        let p = parse_tp(WELD).unwrap();
        assert_eq!(p.name, "WELD_L_SEAM");
        let lines: Vec<usize> = p.steps.iter().map(|s| s.line).collect();
        assert_eq!(lines, [4, 5, 6, 9, 10, 11, 14, 15, 16]);
        assert_eq!(p.steps[3].speed, Speed::Linear(0.01));
        assert_eq!(p.steps[6].motion, Motion::Wait(0.5));
        assert!(matches!(p.steps[5].motion, Motion::Circular { .. }));
        assert_eq!(p.warnings.len(), 3, "{:?}", p.warnings);
        assert!(p.warnings[0].contains("program line 3: `PAYLOAD[1]` skipped"));
        assert!(p.warnings[1].contains("`Arc Start[1]` skipped"));
        let Motion::Linear(Target::Pose { pose, configuration }) = p.steps[3].motion else { panic!() };
        assert!((pose.position - Vec3::new(0.7, 0.05, -0.000384)).norm() < 1e-15);
        assert!(!configuration.flip && configuration.up && configuration.top);
        let params = RobotParams::default();
        let plan = MotionPlan::new(&params, &p.steps, &PlanLimits::default()).unwrap();
        assert!(plan.notes().is_empty(), "{:?}", plan.notes());
        assert!(plan.duration() > 30.0 && plan.duration() < 60.0, "{}", plan.duration());
        // Every Cartesian position is reached in its own configuration.
        for s in &p.steps {
            if let Motion::Linear(Target::Pose { pose, configuration }) = s.motion {
                let j = inverse_kinematics(&params, &pose, &configuration).unwrap();
                assert_eq!(configuration_of(&params, &j), configuration, "line {}", s.line);
            }
        }
    }

    #[test]
    fn what_real_tools_write_parses() {
        let mn = "   1:J P[1] 100% FINE    ;\n   2:  ;\n   3:  !a comment ;\n   4:  //L P[2] 5mm/sec FINE ;\n\
                  \t5:L P[2:\"above it\"] 600cm/min CNT50\t;\n   6:L P[2] 30deg/sec FINE ;\n   7:J P[1] 2.5sec FINE ;\n\
                  \x20  8:L P[1] 500msec CNT100 ;\n   9:  Weave Sine[1] ;\n  10:  END ;\n";
        let p = parse_tp(&program(mn, &format!("{P1}{P2}"))).unwrap();
        let speeds: Vec<Speed> = p.steps.iter().map(|s| s.speed).collect();
        assert_eq!(
            speeds,
            [
                Speed::Percent(100.0),
                Speed::Linear(0.1),
                Speed::Angular(30f64.to_radians()),
                Speed::Duration(2.5),
                Speed::Duration(0.5)
            ]
        );
        assert_eq!(p.steps[1].termination, Termination::Cnt(50));
        assert!(p.warnings.iter().any(|w| w.contains("P[2]: group GP2 skipped")), "{:?}", p.warnings);
        assert!(p.warnings.iter().any(|w| w.contains("program line 9: `Weave Sine[1]` skipped")));
        let Motion::Linear(Target::Pose { pose, .. }) = p.steps[1].motion else { panic!() };
        assert_eq!(pose.position.y, -0.000384);
    }

    #[test]
    fn what_is_not_supported_is_refused_by_line_saying_what_is() {
        let refusal = |mn: &str| parse_tp(&program(mn, &format!("{P1}{P2}"))).unwrap_err().to_string();
        let e = refusal("   1:J P[1] 100% FINE ;\n   2:  R[1]=5 ;\n");
        assert!(e.starts_with("file line 6: program line 2: `R[1]=5` is not supported; supported are J/L/C"), "{e}");
        let e = refusal("   1:J PR[1] 100% FINE ;\n");
        assert!(e.contains("program line 1") && e.contains("PR[n] are not supported"), "{e}");
        let e = refusal("   1:L P[2] 100mm/sec FINE Tool_Offset,PR[2] ;\n");
        assert!(e.contains("motion option `Tool_Offset,PR[2]` is not supported"), "{e}");
        let e = refusal("   1:L P[2] R[1]mm/sec FINE ;\n");
        assert!(e.contains("speed `R[1]mm/sec`"), "{e}");
        let e = refusal("   1:L P[2] 10mm/sec CNT101 ;\n");
        assert!(e.contains("termination `CNT101`"), "{e}");
        let e = refusal("   1:J P[1] 150% FINE ;\n");
        assert!(e.contains("out of range"), "{e}");
        let e = refusal("   1:  UFRAME_NUM=2 ;\n");
        assert!(e.contains("UFRAME_NUM=2: only the WORLD frame"), "{e}");
        let e = refusal("   1:J P[3] 10% FINE ;\n");
        assert!(e.contains("program line 1: P[3] is not defined"), "{e}");
        let e = refusal("   1:  WAIT DI[1]=ON ;\n");
        assert!(e.contains("only WAIT x(sec)"), "{e}");
        let e = refusal("   1:C P[1]\n   2:J P[1] 10% FINE ;\n");
        assert!(e.contains("second point must follow"), "{e}");
        let e = parse_tp("/PROG X\n/MN\n   1:J P[1] 10% FINE ;\n").unwrap_err().to_string();
        assert!(e.contains("no /END"), "{e}");
        let pos = |p: &str| parse_tp(&program("   1:J P[1] 10% FINE ;\n", p)).unwrap_err().to_string();
        let e = pos(&P2.replace("UF : 0", "UF : 1"));
        assert!(e.contains("P[2]: UF : 1: only the WORLD frame"), "{e}");
        let e = pos(&P2.replace("CONFIG : 'F U T, 0, 0, 0',", ""));
        assert!(e.contains("needs its CONFIG"), "{e}");
        let e = pos(&P2.replace("Z = 50 mm", "Z = 50 in"));
        assert!(e.contains("Z = 50 in: the unit must be mm"), "{e}");
        let e = pos(&P1.replace("J6= 0 deg", "J6= 0 deg,\n\tE1= 10 mm"));
        assert!(e.contains("extended axes"), "{e}");
    }

    #[test]
    fn config_strings_read_either_writers_turn_numbers() {
        let c = parse_config("N U T, 0, 0, 0").unwrap();
        assert!(!c.flip && c.up && c.top && c.turns == [0; 6]);
        // Fanuc's J4 J5 J6 order and RoboDK's J1 J4 J6 order give the same J4 turn.
        assert_eq!(parse_config("F D B, 1, 0, -1").unwrap().turns, [0, 0, 0, 1, 0, -1]);
        assert_eq!(parse_config("F D B, 0, 1, -1").unwrap().turns, [0, 0, 0, 1, 0, -1]);
        assert!(parse_config("N U T, 1, 1, 0").unwrap_err().contains("both non-zero"));
        assert!(parse_config("N U, 0, 0, 0").is_err());
        assert!(parse_config("N X T, 0, 0, 0").is_err());
    }
}
