//! The pendant's programs (docs/programs.md, "From the pendant"): the recorded positions
//! saved as a Fanuc `.LS` text (the library's writer, [`am100ib::control::write_tp`]), and a
//! `.LS` text loaded to be played (read by [`parse_tp`], planned by [`MotionPlan`] with the
//! FMUs' default parameters, as the controller FMU plans its `trajectory.program`).
//!
//! Everything here runs on the server's threads (reading, planning and writing allocate); the
//! loop gets a loaded program as an [`Arc`] in its command and plays its [`Trajectory`],
//! which evaluates without allocating.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use am100ib::control::{check_name, parse_tp, write_tp, MotionPlan, PlanLimits, Termination, Trajectory, WrittenMove};
use am100ib::robot::{RobotParams, Vec6};

/// The largest program text accepted (bytes): a thousand positions are about 150 kB.
pub const MAX_TEXT: usize = 1 << 20;

/// A program read and planned, ready to play.
#[derive(Debug)]
pub struct Loaded {
    /// The name of its `/PROG` line.
    pub name: String,
    /// The text as given (kept for the recording's `# command` line).
    pub text: String,
    /// The plan between no dwells: played from its start, as the controller FMU plays it
    /// (its time 0 is the program's first step).
    pub trajectory: Trajectory,
    /// What the reader skipped and the planner changed, one line each.
    pub warnings: Vec<String>,
}

impl Loaded {
    /// Reads and plans `text`: a refusal names the file line or the program line and why.
    pub fn new(text: &str) -> Result<Arc<Loaded>, String> {
        if text.len() > MAX_TEXT {
            return Err(format!("{} bytes: a program is at most {MAX_TEXT} bytes", text.len()));
        }
        let program = parse_tp(text).map_err(|e| e.to_string())?;
        let plan = MotionPlan::new(&RobotParams::default(), &program.steps, &PlanLimits::default())
            .map_err(|e| format!("program line {}: {}", e.line, e.reason))?;
        let mut warnings = program.warnings;
        warnings.extend(plan.notes().iter().cloned());
        let trajectory = Trajectory::program(plan, 0.0, 0.0).map_err(|e| e.to_string())?;
        Ok(Arc::new(Loaded { name: program.name, text: text.to_string(), trajectory, warnings }))
    }

    /// The program's start (controller angles): the first step's target.
    pub fn start(&self) -> &Vec6 {
        self.trajectory.start()
    }

    /// The program line running at `t` (s from the program's start): that of the last move
    /// started by then (of two blended by a CNT, the later; a WAIT's while it waits), `None`
    /// before the start and after the end. The meaning of the controller FMU's
    /// `program.line` (0 for `None` there; the same at every step: tests/python/test_live_programs.py).
    /// Allocates nothing.
    pub fn line_at(&self, t: f64) -> Option<usize> {
        self.trajectory.plan().and_then(|plan| plan.line_at(t))
    }
}

/// How the recorded positions become moves (the pendant's "save program").
#[derive(Debug, Clone, PartialEq)]
pub struct Save {
    /// The program's name (Fanuc's rule: [`check_name`]).
    pub name: String,
    /// L moves at `speed` mm/sec, or J moves at `speed` %.
    pub linear: bool,
    pub speed: f64,
    pub termination: Termination,
    /// Replace a file of that name in the programs folder.
    pub overwrite: bool,
}

/// The `.LS` text of the recorded positions (`P[n]` in their order, each once, the unrecorded
/// skipped) as `save` says; refused without any position.
pub fn text_of(positions: &[Option<[f64; 6]>], save: &Save) -> Result<String, String> {
    let moves: Vec<WrittenMove> = positions
        .iter()
        .enumerate()
        .filter_map(|(k, p)| {
            p.map(|p| WrittenMove {
                point: k + 1,
                position: Vec6::from(p),
                linear: save.linear,
                speed: save.speed,
                termination: save.termination,
            })
        })
        .collect();
    if moves.is_empty() {
        return Err("no position is recorded: record P[n] first".into());
    }
    write_tp(&save.name, "recorded on the live pendant", &moves)
}

/// The file a program named `name` is saved to in `folder`: `NAME.ls` (the name checked).
pub fn file_of(folder: &Path, name: &str) -> Result<PathBuf, String> {
    check_name(name)?;
    Ok(folder.join(format!("{}.ls", name.to_ascii_uppercase())))
}

/// Writes `text` as program `name` into `folder` (made if missing); an existing file is kept
/// unless `overwrite`. The error names the file and says how to go on.
pub fn save_file(folder: &Path, name: &str, text: &str, overwrite: bool) -> Result<PathBuf, String> {
    let path = file_of(folder, name)?;
    if path.exists() && !overwrite {
        return Err(format!("{} exists: choose another name, or save again with overwrite", path.display()));
    }
    std::fs::create_dir_all(folder).map_err(|e| format!("the programs folder {}: {e}", folder.display()))?;
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(v: [f64; 6]) -> [f64; 6] {
        v.map(f64::to_radians)
    }

    fn save(linear: bool, speed: f64) -> Save {
        Save { name: "pendant1".into(), linear, speed, termination: Termination::Fine, overwrite: false }
    }

    #[test]
    fn recorded_positions_save_and_play_back() {
        let mut positions = [None; 10];
        positions[0] = Some(deg([0.0, 10.0, -10.0, 0.0, -60.0, 0.0]));
        positions[3] = Some(deg([20.0, 15.0, -5.0, 10.0, -70.0, 5.0]));
        let text = text_of(&positions, &save(false, 50.0)).unwrap();
        assert!(text.contains("   3:J P[1] 50% FINE ;\n   4:J P[4] 50% FINE ;\n"), "{text}");
        let p = Loaded::new(&text).unwrap();
        assert_eq!(p.name, "PENDANT1");
        assert_eq!(p.start().as_slice(), positions[0].unwrap());
        assert!(p.warnings.is_empty(), "{:?}", p.warnings);
        // Line 3 places the robot; line 4 runs from 0 to the end; none before and after.
        let d = p.trajectory.duration();
        assert!(d > 0.1, "{d}");
        let at = [-1e-9, 0.0, d / 2.0, d, d + 1e-9].map(|t| p.line_at(t));
        assert_eq!(at, [None, Some(4), Some(4), Some(4), None]);
        assert_eq!(*p.trajectory.stop(), Vec6::from(positions[3].unwrap()));
        assert!(text_of(&[None; 10], &save(false, 50.0)).unwrap_err().contains("no position is recorded"));
    }

    #[test]
    fn lines_follow_the_moves() {
        let mut positions = [None; 10];
        for (k, j1) in [0.0, 20.0, 40.0].iter().enumerate() {
            positions[k] = Some(deg([*j1, 10.0, -10.0, 0.0, -60.0, 0.0]));
        }
        let p = Loaded::new(&text_of(&positions, &save(true, 100.0)).unwrap()).unwrap();
        let moves: Vec<_> = p.trajectory.plan().unwrap().moves().collect();
        assert_eq!(moves.len(), 2);
        let mid = |m: &am100ib::control::MoveSummary| 0.5 * (m.start_time + m.end_time);
        assert_eq!((p.line_at(mid(&moves[0])), p.line_at(mid(&moves[1]))), (Some(4), Some(5)));
    }

    #[test]
    fn a_bad_program_is_refused_with_its_line() {
        let e = Loaded::new("/PROG X\n/MN\n   1:J P[1] 10% FINE ;\n   2:  R[1]=5 ;\n/POS\n/END\n").unwrap_err();
        assert!(e.starts_with("file line 4: program line 2: `R[1]=5` is not supported"), "{e}");
        let unreachable = "/PROG X\n/MN\n   1:J P[1] 10% FINE ;\n/POS\nP[1]{\n GP1:\n UF : 0, UT : 1,\n \
                           J1= 0 deg, J2= 0 deg, J3= 0 deg, J4= 0 deg, J5= 170 deg, J6= 0 deg\n};\n/END\n";
        let e = Loaded::new(unreachable).unwrap_err();
        assert!(e.starts_with("program line 1: ") && e.contains("J5"), "{e}");
        assert!(Loaded::new(&"x".repeat(MAX_TEXT + 1)).unwrap_err().contains("at most"));
    }

    #[test]
    fn files_are_named_after_the_program_and_never_overwritten_unasked() {
        let dir = std::env::temp_dir().join(format!("live-programs-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let path = save_file(&dir, "Weld2", "text 1", false).unwrap();
        assert_eq!(path, dir.join("WELD2.ls"));
        let e = save_file(&dir, "WELD2", "text 2", false).unwrap_err();
        assert!(e.contains("WELD2.ls exists"), "{e}");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "text 1");
        save_file(&dir, "WELD2", "text 2", true).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "text 2");
        for bad in ["../x", "a/b", "", "x.ls"] {
            assert!(save_file(&dir, bad, "t", false).unwrap_err().contains("program name"), "{bad}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
