//! What the variable tables of the two FMUs share: the value references of the variables
//! that join them in the closed loop (the robot's measured joint angles and speeds are the
//! controller's inputs, the controller's torque output is the robot's input, each at the same
//! value reference in both), how an array's element is numbered ([`element`]), and the J3
//! note that the descriptions of the joint variables of both carry. The robot's parameters,
//! which both declare too, are [`crate::parameters`].

use am100ib::robot::N_JOINTS;

/// `time`, the independent variable of both.
pub const VR_TIME: u32 = 0;
/// `drive[i].torque` at `VR_DRIVE_TORQUE + i`: the robot's input, the controller's output.
pub const VR_DRIVE_TORQUE: u32 = 100;
/// `joint[i].angle` at `VR_JOINT_ANGLE + i`: the robot's output, the controller's input.
pub const VR_JOINT_ANGLE: u32 = 200;
/// `joint[i].speed` at `VR_JOINT_SPEED + i`: the robot's output, the controller's input.
pub const VR_JOINT_SPEED: u32 = 210;

/// The value reference of element `i` (its index, from 0) of the array variable at `base`:
/// `base + 1 + i`, the layer's numbering (`fmi2_export::table`), where the element's name
/// has `i + 1` (`joint[1]` is index 0, at `base + 1`).
pub fn element(base: u32, i: usize) -> u32 {
    base + 1 + i as u32
}

/// The value references of the `N_JOINTS` elements of the array variable at `base`, in order.
pub fn elements(base: u32) -> impl Iterator<Item = u32> {
    (0..N_JOINTS).map(move |i| element(base, i))
}

/// What J3's angle is in the controller convention, the convention of every `joint[i].*`
/// variable of both FMUs.
const CONTROLLER_J3: &str = "controller convention: forearm relative to the horizontal";

/// `" (...)"` on J3 (`joint` is the joint's number, 1..=6, as in its name J3), whose
/// controller angle is not its physical axis angle; `""` on the others.
pub fn j3_note(joint: usize) -> String {
    if joint == 3 {
        format!(" ({CONTROLLER_J3})")
    } else {
        String::new()
    }
}

/// [`j3_note`] with the physical axis it is not (the robot's descriptions, beside its
/// physical motor and member quantities).
pub fn j3_note_with_physical(joint: usize) -> String {
    if joint == 3 {
        format!(" ({CONTROLLER_J3}; physical J3 axis = J2 + J3)")
    } else {
        String::new()
    }
}

/// `" (...)"` on physical J3 (`joint` = 3, the joint's number), which is not the controller's J3.
pub fn physical_j3_note(joint: usize) -> String {
    if joint == 3 {
        " (physical J3: forearm relative to the upper arm, joint[2] + joint[3] in the controller convention)".into()
    } else {
        String::new()
    }
}
