//! The writer of Fanuc teach-pendant programs in their ASCII form (`.LS`): positions in joint
//! form (controller angles) and one `J` or `L` move to each, as the form Fanuc writes it
//! (`/PROG`, `/ATTR`, `/MN`, `/POS`, `/END`), which [`parse_tp`](super::parse_tp) reads back
//! to the same program.
//!
//! # What is written
//! - `/PROG NAME` and an `/ATTR` block (owner, comment, line count, protection, the default
//!   group; no dates: the same program is the same text);
//! - `/MN`: `UTOOL_NUM=1` and `UFRAME_NUM=0` (the tool is the parameter set's `tool.*`, the
//!   positions are joint angles), then one line per move, `J P[n] p% FINE|CNTn` or
//!   `L P[n] v mm/sec FINE|CNTn`;
//! - `/POS`: each position once, `P[n]{ GP1: UF : 0, UT : 1, J1 = .. deg, ... J6 = .. deg };`
//!   (controller angles: J3 to the horizontal, as the robot FMU outputs them).
//!
//! # The digits of an angle
//! The reader turns a written angle `d` (deg) into `d.to_radians()`. For each angle `q` (rad)
//! the writer looks, among the degrees nearest `q.to_degrees()` (within [`ULP_SEARCH`] steps
//! of one unit in the last place), for those that read back as `q` to the bit, and writes the
//! one with the shortest decimal form (Rust's `Display` of an f64: the shortest that parses
//! back to it), padded to three decimals as Fanuc writes them; a degree value typed as 30 is
//! written 30.000. Then the program read back plans the same bits as the
//! positions themselves. Not every `q` has such a degree value: `d * (pi / 180)` rounds onto a
//! grid that, where `q`'s mantissa is above about 1.117, is coarser than `q`'s own, so some
//! angles cannot be reached from any decimal (8.3 % of 12 000 random angles within the joint
//! limits, the unit test's count); for those the nearest is written (one
//! unit in the last place off: 2e-16 rad at 1 rad). [`joint_degrees`] says which it was.
//! Fanuc's own controllers write three decimals (1e-3 deg); the more digits here are still
//! ordinary `.LS` numbers.

use super::program::Termination;
use crate::robot::{Vec6, N_JOINTS};

/// How many steps of one unit in the last place, each side of `q.to_degrees()`, are tried for
/// a degree value that reads back as `q` exactly.
pub const ULP_SEARCH: usize = 8;

/// The longest program name written (Fanuc's R-30iB allows 36 characters; older controllers 8).
pub const MAX_NAME: usize = 36;

/// One move of a written program: to position `P[point]` at `position` (controller angles,
/// rad), a `J` move (`linear` false, `speed` in %) or an `L` move (`linear` true, `speed` in
/// mm/sec), ending `termination`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrittenMove {
    /// The position's number n of `P[n]` (1-based).
    pub point: usize,
    /// The joint angles of the position (controller angles, rad).
    pub position: Vec6,
    /// `L` (straight line of the TCP) rather than `J` (joint interpolated).
    pub linear: bool,
    /// % of the joints' maximum speeds (J, 0 < p <= 100) or the TCP's speed in mm/sec (L, > 0).
    pub speed: f64,
    /// `FINE` or `CNTn` (n <= 100).
    pub termination: Termination,
}

/// Checks a program name: 1..=[`MAX_NAME`] characters, letters, digits and `_`, starting with
/// a letter (Fanuc's rule; the controller shows names in capitals and so does the writer).
pub fn check_name(name: &str) -> Result<(), String> {
    let ok_chars = name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    let starts = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic());
    if name.is_empty() || name.len() > MAX_NAME || !ok_chars || !starts {
        return Err(format!(
            "program name {name:?}: 1 to {MAX_NAME} letters, digits or _, starting with a letter (e.g. PENDANT1)"
        ));
    }
    Ok(())
}

/// The degree value written for `q` (rad) and whether it reads back as `q` exactly (see the
/// module's "The digits of an angle"): of those that do, the shortest in decimal.
pub fn joint_degrees(q: f64) -> (f64, bool) {
    let d = q.to_degrees();
    // Every candidate that reads back exactly, the one with the shortest decimal kept (a degree
    // value typed as 30 is written 30, not 29.999999999999996, which reads back the same).
    let miss = |c: f64| (c.to_radians() - q).abs();
    let length = |c: f64| format!("{c}").len();
    let (mut exact, mut nearest): (Option<f64>, f64) = (None, d);
    let (mut up, mut down) = (d, d);
    for k in 0..=ULP_SEARCH {
        let candidates = if k == 0 { [d, d] } else { [up, down] };
        for c in candidates {
            if c.to_radians() == q {
                if exact.is_none_or(|e| length(c) < length(e)) {
                    exact = Some(c);
                }
            } else if miss(c) < miss(nearest) {
                nearest = c;
            }
        }
        up = up.next_up();
        down = down.next_down();
    }
    match exact {
        Some(c) => (c, true),
        None => (nearest, false),
    }
}

/// `d` in the shortest form that parses back to it, with at least three decimals.
fn decimal(d: f64) -> String {
    let mut s = format!("{d}");
    let decimals = s.find('.').map_or(0, |p| s.len() - p - 1);
    if decimals == 0 {
        s.push('.');
    }
    for _ in decimals..3 {
        s.push('0');
    }
    s
}

fn termination(t: Termination) -> String {
    match t {
        Termination::Fine => "FINE".into(),
        Termination::Cnt(n) => format!("CNT{n}"),
    }
}

/// The `.LS` text of program `name` (capitalised) with `comment` (no `"`) and `moves`; a bad
/// name, comment, speed, termination or angle, or a point number given two positions, is
/// refused naming it and the value.
pub fn write_tp(name: &str, comment: &str, moves: &[WrittenMove]) -> Result<String, String> {
    check_name(name)?;
    if comment.contains(['"', '\n', '\r']) || comment.len() > 64 {
        return Err(format!("comment {comment:?}: at most 64 characters, one line, without \""));
    }
    if moves.is_empty() {
        return Err("no move: a program needs at least one position".into());
    }
    let mut positions: Vec<(usize, Vec6)> = Vec::new();
    for (k, m) in moves.iter().enumerate() {
        let which = format!("move {} (P[{}])", k + 1, m.point);
        if m.point == 0 {
            return Err(format!("{which}: position numbers start at 1"));
        }
        let speed_ok = if m.linear { m.speed > 0.0 && m.speed.is_finite() } else { m.speed > 0.0 && m.speed <= 100.0 };
        if !speed_ok {
            return Err(if m.linear {
                format!("{which}: speed {} mm/sec: an L move's speed is > 0 mm/sec", m.speed)
            } else {
                format!("{which}: speed {} %: a J move's speed is in (0, 100] %", m.speed)
            });
        }
        if let Termination::Cnt(n) = m.termination {
            if n > 100 {
                return Err(format!("{which}: CNT{n}: CNT0..CNT100"));
            }
        }
        if let Some(i) = m.position.iter().position(|q| !q.is_finite()) {
            return Err(format!("{which}: J{} = {}: not a finite angle", i + 1, m.position[i]));
        }
        match positions.iter().find(|(n, _)| *n == m.point) {
            Some((_, p)) if *p != m.position => {
                return Err(format!("{which}: P[{}] is given two different positions", m.point))
            }
            Some(_) => {}
            None => positions.push((m.point, m.position)),
        }
    }
    let name = name.to_ascii_uppercase();
    let mut mn = vec!["UTOOL_NUM=1".to_string(), "UFRAME_NUM=0".to_string()];
    for m in moves {
        mn.push(if m.linear {
            format!("L P[{}] {}mm/sec {}", m.point, m.speed, termination(m.termination))
        } else {
            format!("J P[{}] {}% {}", m.point, m.speed, termination(m.termination))
        });
    }
    let mut text = format!(
        "/PROG  {name}\n/ATTR\nOWNER\t\t= MNEDITOR;\nCOMMENT\t\t= \"{comment}\";\nPROG_SIZE\t= 0;\nFILE_NAME\t= ;\n\
         VERSION\t\t= 0;\nLINE_COUNT\t= {};\nMEMORY_SIZE\t= 0;\nPROTECT\t\t= READ_WRITE;\n\
         TCD:  STACK_SIZE\t= 0,\n      TASK_PRIORITY\t= 50,\n      TIME_SLICE\t= 0,\n      BUSY_LAMP_OFF\t= 0,\n\
         \x20     ABORT_REQUEST\t= 0,\n      PAUSE_REQUEST\t= 0;\nDEFAULT_GROUP\t= 1,*,*,*,*;\n\
         CONTROL_CODE\t= 00000000 00000000;\n/MN\n",
        mn.len()
    );
    for (k, line) in mn.iter().enumerate() {
        text += &format!("{:>4}:{}{line} ;\n", k + 1, if line.starts_with(['J', 'L']) { "" } else { "  " });
    }
    text += "/POS\n";
    for (n, p) in &positions {
        let j: Vec<String> =
            (0..N_JOINTS).map(|i| format!("J{}= {} deg", i + 1, decimal(joint_degrees(p[i]).0))).collect();
        text += &format!(
            "P[{n}]{{\n   GP1:\n\tUF : 0, UT : 1,\n\t{},\n\t{}\n}};\n",
            j[..3].join(",\t"),
            j[3..].join(",\t")
        );
    }
    text += "/END\n";
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{parse_tp, Motion, MotionPlan, PlanLimits, ProgramStep, Speed, Target};
    use crate::robot::RobotParams;

    /// A small deterministic generator (xorshift), angles within the joint limits.
    fn angles(n: usize) -> Vec<Vec6> {
        let params = RobotParams::default();
        let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| {
                Vec6::from_fn(|i, _| {
                    let l = &params.limits[i];
                    l.lower + (l.upper - l.lower) * next()
                })
            })
            .collect()
    }

    fn deg(v: [f64; 6]) -> Vec6 {
        Vec6::from(v.map(f64::to_radians))
    }

    #[test]
    fn angles_read_back_to_the_bit_where_a_decimal_can_say_them() {
        let mut exact = 0;
        let qs: Vec<f64> = angles(2000).iter().flat_map(|p| p.iter().copied().collect::<Vec<_>>()).collect();
        for &q in &qs {
            let (d, is_exact) = joint_degrees(q);
            let back: f64 = decimal(d).parse::<f64>().unwrap().to_radians();
            if is_exact {
                exact += 1;
                assert_eq!(back.to_bits(), q.to_bits(), "{q}");
            } else {
                // The nearest: one unit in the last place.
                assert!((back - q).abs() <= q.abs() * f64::EPSILON, "{q} -> {back}");
            }
        }
        // 91.7 % of these 12 000 (the module doc's figure); fewer would mean a worse search.
        let share = exact as f64 / qs.len() as f64;
        eprintln!("{exact} of {} angles exact ({:.1} %)", qs.len(), share * 100.0);
        assert!(share > 0.85 && share < 1.0, "{share}");
        // Degrees as a user types them read back as they are written.
        for d in [0.0, 30.0, -90.0, 12.5, -0.001] {
            assert_eq!(joint_degrees(f64::to_radians(d)).0, d);
        }
        assert_eq!(decimal(30.0), "30.000");
        assert_eq!(decimal(-0.25), "-0.250");
        assert_eq!(decimal(1.23456), "1.23456");
    }

    #[test]
    fn a_written_program_reads_back_to_the_same_program_and_plan() {
        let points = [
            deg([0.0, 10.0, -10.0, 0.0, -60.0, 0.0]),
            deg([20.0, 15.0, -5.0, 10.0, -70.0, 5.0]),
            deg([-15.0, 25.0, -20.0, -5.0, -50.0, -10.0]),
        ];
        // Keep the random angles only where every joint reads back exactly, so that the plan
        // can be compared to the bit; the pendant's positions are angles like these.
        let random: Vec<Vec6> = angles(200).into_iter().filter(|p| p.iter().all(|q| joint_degrees(*q).1)).collect();
        assert!(random.len() > 20);
        for (linear, speed, term) in
            [(false, 20.0, Termination::Fine), (false, 100.0, Termination::Cnt(50)), (true, 250.0, Termination::Fine)]
        {
            let moves: Vec<WrittenMove> = points
                .iter()
                .enumerate()
                .map(|(k, p)| WrittenMove { point: k + 1, position: *p, linear, speed, termination: term })
                .collect();
            let text = write_tp("pendant1", "from the pendant", &moves).unwrap();
            let p = parse_tp(&text).unwrap();
            assert_eq!(p.name, "PENDANT1");
            assert!(p.warnings.is_empty(), "{:?}", p.warnings);
            let speed_read = if linear { Speed::Linear(speed / 1000.0) } else { Speed::Percent(speed) };
            let expected: Vec<ProgramStep> = moves
                .iter()
                .enumerate()
                .map(|(k, m)| ProgramStep {
                    line: k + 3,
                    motion: if linear {
                        Motion::Linear(Target::Joints(m.position))
                    } else {
                        Motion::Joint(Target::Joints(m.position))
                    },
                    speed: speed_read,
                    termination: term,
                })
                .collect();
            assert_eq!(p.steps, expected, "{text}");
            // The same plan, to the bit.
            let params = RobotParams::default();
            let limits = PlanLimits::default();
            assert_eq!(MotionPlan::new(&params, &p.steps, &limits), MotionPlan::new(&params, &expected, &limits));
        }
        // Random positions: every angle back to the bit.
        let moves: Vec<WrittenMove> = random
            .iter()
            .enumerate()
            .map(|(k, p)| WrittenMove {
                point: k + 1,
                position: *p,
                linear: false,
                speed: 37.5,
                termination: Termination::Cnt(100),
            })
            .collect();
        let back = parse_tp(&write_tp("R", "", &moves).unwrap()).unwrap();
        for (m, s) in moves.iter().zip(&back.steps) {
            let Motion::Joint(Target::Joints(q)) = s.motion else { panic!("{s:?}") };
            assert_eq!(q.map(f64::to_bits), m.position.map(f64::to_bits), "P[{}]", m.point);
            assert_eq!(s.speed, Speed::Percent(37.5));
        }
    }

    #[test]
    fn the_text_is_in_fanucs_form() {
        let m = |point, linear, speed, termination| WrittenMove {
            point,
            position: deg([0.0, 0.0, 0.0, 0.0, -90.0, 0.0]),
            linear,
            speed,
            termination,
        };
        let text = write_tp(
            "P1",
            "",
            &[
                m(1, false, 20.0, Termination::Fine),
                m(1, true, 10.0, Termination::Cnt(5)),
                m(1, false, 20.0, Termination::Fine),
            ],
        )
        .unwrap();
        assert!(text.starts_with("/PROG  P1\n/ATTR\nOWNER\t\t= MNEDITOR;\n"), "{text}");
        assert!(text.contains("LINE_COUNT\t= 5;"), "{text}");
        assert!(text.contains("/MN\n   1:  UTOOL_NUM=1 ;\n   2:  UFRAME_NUM=0 ;\n   3:J P[1] 20% FINE ;\n   4:L P[1] 10mm/sec CNT5 ;\n"), "{text}");
        // One position however often it is used.
        assert_eq!(text.matches("P[1]{").count(), 1);
        assert!(text.contains("\tJ4= 0.000 deg,\tJ5= -90.000 deg,\tJ6= 0.000 deg\n};\n/END\n"), "{text}");
    }

    #[test]
    fn bad_input_is_refused_naming_it() {
        let ok = WrittenMove {
            point: 1,
            position: Vec6::zeros(),
            linear: false,
            speed: 10.0,
            termination: Termination::Fine,
        };
        let e = |name: &str, m: WrittenMove| write_tp(name, "", &[m]).unwrap_err();
        for bad in ["", "1ABC", "A B", "A-B", "ÄB", &"A".repeat(37)] {
            assert!(e(bad, ok).contains(&format!("program name {bad:?}")), "{bad}");
        }
        assert!(e("A", WrittenMove { speed: 150.0, ..ok }).contains("move 1 (P[1]): speed 150 %"));
        assert!(e("A", WrittenMove { speed: 0.0, linear: true, ..ok }).contains("speed 0 mm/sec"));
        assert!(e("A", WrittenMove { termination: Termination::Cnt(101), ..ok }).contains("CNT101"));
        assert!(e("A", WrittenMove { point: 0, ..ok }).contains("start at 1"));
        let mut nan = ok;
        nan.position[3] = f64::NAN;
        assert!(e("A", nan).contains("J4 = NaN"));
        let other = WrittenMove { position: Vec6::repeat(0.1), ..ok };
        assert!(write_tp("A", "", &[ok, other]).unwrap_err().contains("P[1] is given two different positions"));
        assert!(write_tp("A", "say \"hi\"", &[ok]).unwrap_err().contains("comment"));
        assert!(write_tp("A", "", &[]).unwrap_err().contains("no move"));
    }
}
