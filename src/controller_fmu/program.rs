//! The program parameter `trajectory.program` (String, vr 5000): a Fanuc TP program's text
//! (the `.LS` file's content, [`am100ib::control::parse_tp`]) that the controller plays
//! between `trajectory.dwellBefore` and `trajectory.dwellAfter` instead of the
//! point-to-point trajectory. Empty (or only white space, the start value ""): no program.
//!
//! Why the text and not a path: every master, and an SSP's `.ssv`, can set a String
//! parameter, and the text is in the FMU state with the other parameters; a path would be
//! read relative to the master's working directory, which the FMU does not know and a
//! saved state does not carry.
//!
//! When what is checked:
//! - at the set (`fmi2SetString`): the reader's refusal ([`TpError`]: the file line, the
//!   program line where there is one, and the reason), through the table's rule, so the
//!   variable keeps its value;
//! - when initialization ends: the plan ([`MotionPlan::new`]), which needs the robot's
//!   parameters as set: its refusal reads `trajectory.program line N: ...`. The reader's
//!   warnings (what it skipped) and the planner's notes (time scaling, a CNT run as FINE)
//!   go to the FMU's log then, under `logStatusWarning`.
//!
//! Planning takes milliseconds (weld.ls: about 14 ms) and a master sets the parameters one
//! by one before initialization, each set rebuilding the controller: [`Plans`] keeps the
//! last plan with the program text and robot parameters it was made of, and plans again
//! only when either changed.

use am100ib::control::{parse_tp, MotionPlan, PlanLimits, TpError};
use am100ib::robot::RobotParams;
use fmi2_export::table::{Place, Table};
use fmi2_export::variables::Variability;
use std::sync::Arc;

pub const VR_PROGRAM: u32 = 5000;
/// Integer output `program.line`.
pub const VR_LINE: u32 = 5020;

/// The program `text` is given (not empty or white space): the trajectory is its plan.
pub fn is_given(text: &str) -> bool {
    !text.trim().is_empty()
}

/// The reader's refusal of `text`, if any (none for no program).
fn check(text: &str) -> Result<(), TpError> {
    if is_given(text) {
        parse_tp(text).map(|_| ())
    } else {
        Ok(())
    }
}

/// Declares `trajectory.program`, held at `program` in the model data `D`.
pub fn declare<D: 'static>(t: &mut Table<D>, program: Place<D, String>) {
    t.parameter("trajectory.program", VR_PROGRAM)
        .description(
            "a Fanuc TP program to play, its text (the .LS file's content: a String every master and an SSP's \
.ssv can set, kept in the FMU state; a path would depend on the master's working directory): its moves between \
trajectory.dwellBefore and trajectory.dwellAfter (trajectory.duration their sum with the program's), \
trajectory.experiment/start/stop/override then unused; \
refused at the set with the line and the reason when it cannot be read, at the end of initialization when it \
cannot be planned for the robot's parameters (a position out of reach, a joint limit, a singularity); \
\"\" (the default): no program",
        )
        .start(String::new())
        .rule(|text: String| check(&text).map_err(|e| e.to_string()))
        .stored(program);
}

/// Declares `program.line`, read by `line` from the model data `D`.
pub fn declare_line<D: 'static>(t: &mut Table<D>, line: fn(&D) -> i32) {
    t.output("program.line", VR_LINE)
        .variability(Variability::Discrete)
        .description(
            "the program line of the move (or WAIT) running at this time, the later one where a CNT blends two; \
0 when no program runs, in the dwells and with reference.source = 1",
        )
        .depends_on(vec![])
        .computed(move |m: &D| line(m));
}

/// `program.line` at `t` (s from the plan's start): [`MotionPlan::line_at`], 0 before and
/// after the plan.
pub fn line_at(plan: &MotionPlan, t: f64) -> i32 {
    plan.line_at(t).map_or(0, |line| line as i32)
}

/// The last plan made, with what it was made of; derived from the parameters, so neither in
/// the FMU state nor compared.
#[derive(Clone, Default)]
pub struct Plans {
    last: Option<Arc<Planned>>,
    /// The last plan's notes are to be logged (set when initialization ends).
    unreported: bool,
}

/// A plan of a program text for a parameter set, or why there is none.
pub struct Planned {
    text: String,
    params: RobotParams,
    /// The plan, or the message of its refusal (naming `trajectory.program` and the line).
    pub plan: Result<Arc<MotionPlan>, String>,
    /// The reader's warnings and the planner's notes, one line each, for the log.
    pub notes: Vec<String>,
}

impl Plans {
    /// The plan of `text` (a given program, [`is_given`]) for `params`: the last one if
    /// they are those it was made of, else planned now.
    pub fn plan(&mut self, text: &str, params: &RobotParams) -> Arc<Planned> {
        match &self.last {
            Some(p) if p.text == text && p.params == *params => p.clone(),
            _ => {
                let planned = Arc::new(Planned::new(text, params));
                self.last = Some(planned.clone());
                planned
            }
        }
    }

    /// The notes of the last plan are logged next ([`Plans::report`]): when initialization
    /// ends, so that each run logs them once.
    pub fn to_report(&mut self) {
        self.unreported = true;
    }

    /// Logs the notes of the last plan, if they are to be.
    pub fn report(&mut self, log: &mut dyn FnMut(&dyn std::fmt::Display)) {
        if std::mem::take(&mut self.unreported) {
            for note in self.last.iter().flat_map(|p| &p.notes) {
                log(note);
            }
        }
    }
}

impl Planned {
    fn new(text: &str, params: &RobotParams) -> Planned {
        let (text, params) = (text.to_owned(), params.clone());
        let program = match parse_tp(&text) {
            Ok(p) => p,
            // The rule refuses such a text at the set; a restored state is checked by it too.
            Err(e) => return Planned { text, params, plan: Err(format!("trajectory.program: {e}")), notes: vec![] },
        };
        let plan = MotionPlan::new(&params, &program.steps, &PlanLimits::default());
        let mut notes: Vec<String> = program.warnings.iter().map(|w| format!("trajectory.program: {w}")).collect();
        if let Ok(p) = &plan {
            notes.extend(p.notes().iter().map(|n| format!("trajectory.program: {n}")));
        }
        Planned { text, params, plan: plan.map(Arc::new).map_err(|e| format!("trajectory.program {e}")), notes }
    }
}

impl PartialEq for Plans {
    /// Derived data: two models with the same parameters are alike whatever they planned.
    fn eq(&self, _: &Plans) -> bool {
        true
    }
}

impl std::fmt::Debug for Plans {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let planned = self.last.as_ref().map(|p| (p.text.len(), p.plan.as_ref().map(|p| p.duration())));
        f.debug_struct("Plans").field("last (text bytes, duration)", &planned).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const WELD: &str = include_str!("../../examples/programs/weld.ls");

    #[test]
    fn a_plan_is_kept_until_the_text_or_the_parameters_change() {
        let mut plans = Plans::default();
        let params = RobotParams::default();
        let first = plans.plan(WELD, &params);
        assert!(first.plan.is_ok());
        assert!(Arc::ptr_eq(&first, &plans.plan(WELD, &params)), "the same text and parameters: the same plan");
        let mut heavier = params.clone();
        heavier.payload.mass = 5.0;
        assert!(!Arc::ptr_eq(&first, &plans.plan(WELD, &heavier)), "other parameters: planned again");
        let other = WELD.replace("10mm/sec", "20mm/sec");
        let faster = plans.plan(&other, &heavier);
        assert!(faster.plan.as_ref().unwrap().duration() < first.plan.as_ref().unwrap().duration());
    }

    #[test]
    fn the_line_is_that_of_the_move_running_and_0_outside_the_plan() {
        let planned = Plans::default().plan(WELD, &RobotParams::default());
        let plan = planned.plan.as_ref().unwrap();
        assert_eq!((line_at(plan, -1e-9), line_at(plan, plan.duration() + 1e-9)), (0, 0));
        for m in plan.moves() {
            let mid = 0.5 * (m.start_time + m.end_time);
            assert_eq!(line_at(plan, mid), m.line as i32, "{m:?}");
        }
        // Every move of weld.ls, in order (the first line, J P[1], places the robot).
        let lines: Vec<i32> = plan.moves().map(|m| m.line as i32).collect();
        assert_eq!(lines, [5, 6, 9, 10, 11, 14, 15, 16]);
        // Blended by a CNT: the overlap reports the move it leads into.
        let blended = WELD.replace("L P[4] 10mm/sec FINE", "L P[4] 10mm/sec CNT100");
        let planned = Plans::default().plan(&blended, &RobotParams::default());
        let plan = planned.plan.as_ref().unwrap();
        let (a, b) = (plan.moves().find(|m| m.line == 9).unwrap(), plan.moves().find(|m| m.line == 10).unwrap());
        assert!(b.start_time < a.end_time, "no overlap: {a:?} {b:?}");
        assert_eq!(line_at(plan, 0.5 * (b.start_time + a.end_time)), 10);
        assert_eq!(line_at(plan, b.start_time - 1e-6), 9);
    }

    #[test]
    fn no_program_is_empty_or_white_space() {
        assert!(!is_given("") && !is_given(" \n\t") && is_given(WELD));
        assert_eq!(check(""), Ok(()));
        let e = check("/PROG X\n/MN\n   1:J P[1] 100% FINE ;\n  2:  R[1]=1 ;\n/POS\n/END\n").unwrap_err();
        assert!(e.to_string().contains("line"), "{e}");
    }

    #[test]
    fn the_reader_s_warnings_are_kept_for_the_log() {
        let planned = Plans::default().plan(WELD, &RobotParams::default());
        // weld.ls has PAYLOAD[1], Arc Start and Arc End: skipped with a warning each.
        assert!(planned.notes.len() >= 3, "{:?}", planned.notes);
        assert!(planned.notes.iter().all(|n| n.starts_with("trajectory.program: ")), "{:?}", planned.notes);
    }
}
