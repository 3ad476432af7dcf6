//! Fanuc's configuration of an arm pose: which of the inverse kinematics' solutions a set
//! of joint angles is (wrist Flip/No-flip, elbow Up/Down, arm Top/Bottom) and how many
//! whole turns each joint is past its first turn.
//!
//! A Cartesian pose of a 6R arm with a spherical wrist has up to eight solutions apart
//! from whole turns: two for J1 (the arm facing the wrist centre or turned away from it),
//! two for the elbow, two for the wrist. The flags name them, in controller angles and
//! with the joint signs of [`JOINT_AXES`](super::JOINT_AXES) (the ROS-Industrial URDF's,
//! which are Fanuc's):
//! - **F/N** (wrist): Flip when `J5 < 0`, No-flip when `J5 >= 0`. The two wrist
//!   solutions are `(J4, J5, J6)` and `(J4 + 180, -J5, J6 + 180)`: they differ by the
//!   sign of J5. J5 = 0 is the wrist singularity (reported as N).
//! - **U/D** (elbow): Up when the forearm line (J3 axis to wrist centre) turns forward
//!   from the upper arm (J2 axis to J3 axis), i.e. `cos(theta3 + beta) > 0` with the
//!   physical `theta3` (the J3 note, `robot/joints.rs`) and `beta = atan2(a3, d4)` (a3 = 0.100 m the J3 axis to
//!   J4 line, d4 = 0.615 m along it): the elbow above the line from the shoulder to the
//!   wrist in the usual front working poses. The boundary is the elbow singularity
//!   (stretched arm), reported as U.
//! - **T/B** (arm): Top (front) when the wrist centre is in front of the J1 axis along the
//!   direction from the J1 axis to the J2 axis, Bottom (back) when the arm reaches
//!   backwards over itself (J1 turned by 180 deg from the front solution). The boundary,
//!   the wrist centre on the J1 axis, is the shoulder singularity, reported as T.
//!
//! # Turn numbers
//! The turn number of an angle is the number of whole turns it is from the range
//! (-180, 180) deg: 0 there, 1 in [180, 540), -1 in (-540, -180], and so on (rounded half
//! away from zero, as RoboDK's Fanuc post-processor writes them). [`Configuration::turns`]
//! holds one per joint. A `CONFIG` string of a `.LS` program carries three of them; which
//! joints they count differs between writers (Fanuc's KAREL `CONFIG` type counts the wrist
//! axes, J4 J5 J6; RoboDK's Fanuc post-processor (`Fanuc_R30iA.py`) writes J1 J4 J6). For
//! this robot J1 (+-170 deg) and J5 (+-140 deg) can never be half a turn out, so the
//! program reader takes the J6 turn from the third number and the J4 turn from whichever
//! of the first two is not zero, which reads both writers' files alike (see the reader).

use super::N_JOINTS;
use std::f64::consts::PI;

/// Which solution of the inverse kinematics a set of joint angles is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Configuration {
    /// Wrist flipped (`J5 < 0`): Fanuc's F; N otherwise.
    pub flip: bool,
    /// Elbow up: Fanuc's U; D otherwise.
    pub up: bool,
    /// Arm at the front (top): Fanuc's T; B (back, bottom) otherwise.
    pub top: bool,
    /// The turn number of each joint's controller angle (see the module documentation).
    pub turns: [i32; N_JOINTS],
}

/// The three branch flags of a configuration, without turn numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Branch {
    /// See [`Configuration::flip`].
    pub flip: bool,
    /// See [`Configuration::up`].
    pub up: bool,
    /// See [`Configuration::top`].
    pub top: bool,
}

impl Branch {
    /// The eight branches, N U T first.
    pub const ALL: [Branch; 8] = {
        let mut all = [Branch { flip: false, up: true, top: true }; 8];
        let mut k = 0;
        while k < 8 {
            all[k] = Branch { flip: k & 1 != 0, up: k & 2 == 0, top: k & 4 == 0 };
            k += 1;
        }
        all
    };

    /// Fanuc's letters, e.g. `N U T`.
    pub fn letters(&self) -> String {
        format!(
            "{} {} {}",
            if self.flip { 'F' } else { 'N' },
            if self.up { 'U' } else { 'D' },
            if self.top { 'T' } else { 'B' }
        )
    }
}

impl Configuration {
    /// The branch flags.
    pub fn branch(&self) -> Branch {
        Branch { flip: self.flip, up: self.up, top: self.top }
    }

    /// With all turn numbers zero.
    pub fn of_branch(branch: Branch) -> Configuration {
        Configuration { flip: branch.flip, up: branch.up, top: branch.top, turns: [0; N_JOINTS] }
    }
}

/// The turn number of an angle (rad): the nearest whole number of turns, half away from zero.
pub fn turn_number(angle: f64) -> i32 {
    (angle / (2.0 * PI)).round() as i32
}

impl std::fmt::Display for Configuration {
    /// Fanuc's form with the J1, J4, J6 turns, e.g. `N U T, 0, 0, 0`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}, {}, {}, {}", self.branch().letters(), self.turns[0], self.turns[3], self.turns[5])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turn_numbers_are_zero_inside_half_a_turn_and_count_whole_turns() {
        let deg = f64::to_radians;
        for (angle, turn) in
            [(0.0, 0), (179.9, 0), (-179.9, 0), (180.0, 1), (-180.0, -1), (360.0, 1), (539.0, 1), (540.0, 2)]
        {
            assert_eq!(turn_number(deg(angle)), turn, "{angle} deg");
        }
    }

    #[test]
    fn the_eight_branches_are_distinct_and_print_as_fanuc_writes_them() {
        let mut seen = std::collections::HashSet::new();
        for b in Branch::ALL {
            assert!(seen.insert(b));
        }
        assert_eq!(Branch::ALL[0].letters(), "N U T");
        let c = Configuration { flip: true, up: false, top: true, turns: [0, 0, 0, 1, 0, -1] };
        assert_eq!(c.to_string(), "F D T, 0, 1, -1");
    }
}
