//! The [`Subject`] adapters of the two real models, shared by their reliability tests
//! (`tests/fmi/robot_reliability.rs`, `tests/fmi/controller_reliability.rs`) and the walk through
//! the shipped binaries (`tests/c_host.rs`). They look their variables up by name; those
//! tests' `the_subject_value_references_are_the_named_variables` check the look-ups.

use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::robot_fmu::RobotFmu;

use super::Subject;
use crate::fmi_host::vr_of;

impl Subject for RobotFmu {
    // drive[2].friction (also fmus/faulty/'s fault input): not limited like the driving torque
    // (drive[i].peakTorque), so a huge one makes the motion run away and the step is discarded.
    fn real_input() -> u32 {
        vr_of::<Self>("drive[2].friction")
    }
    const DISCARDING_INPUT: Option<f64> = Some(1e12);
    fn real() -> u32 {
        vr_of::<Self>("joint[1].angle")
    }
    fn integer() -> Option<u32> {
        None
    }
    fn boolean() -> Option<u32> {
        Some(vr_of::<Self>("hardStops.enabled"))
    }
}

impl Subject for ControllerFmu {
    // The measured joint[2].angle.
    fn real_input() -> u32 {
        vr_of::<Self>("joint[2].angle")
    }
    const DISCARDING_INPUT: Option<f64> = None; // static: every step completes
    fn real() -> u32 {
        vr_of::<Self>("drive[1].torque")
    }
    fn integer() -> Option<u32> {
        Some(vr_of::<Self>("trajectory.experiment"))
    }
    fn boolean() -> Option<u32> {
        None
    }
}
