//! Misuse of the controller FMU ([`ControllerFmu`]) through its C API: the
//! conformance matrix of `tests/support/conformance/` (every function in every state,
//! with status, message and the state afterwards), the same table and walker as
//! for the robot (`tests/fmi/robot_reliability.rs`); only the adapter below is the
//! controller's. The controller is static and never discards a step, so its
//! `StepFailed` column cannot be reached: the walker counts it as unreachable
//! and checks instead that the inputs and steps a discarding model would
//! discard complete.
//!
//! The seeded API fuzz run of the controller is in `tests/fmi/fuzz_api.rs`, its
//! memory check in `examples/lifecycle.rs` (`build/memcheck`).
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

use crate::conformance;

use conformance::Subject;
use fanuc_am100ib::controller_fmu::ControllerFmu;
use fmi2_export::FmuModel;

// The Subject adapter of ControllerFmu is in tests/support/conformance/subjects.rs.

#[test]
fn the_subject_value_references_are_the_named_variables() {
    let name = |vr: u32| ControllerFmu::variables().into_iter().find(|v| v.value_reference == vr).unwrap().name;
    assert_eq!(name(ControllerFmu::real_input()), "joint[2].angle");
    assert_eq!(name(ControllerFmu::real()), "drive[1].torque");
    assert_eq!(name(ControllerFmu::integer().unwrap()), "trajectory.experiment");
}

#[test]
fn every_function_in_every_model_exchange_state_for_the_controller() {
    let walked = conformance::model_exchange::walk::<ControllerFmu>();
    assert_eq!(walked, conformance::Walked { checked: 44 * 8, unreachable: 0 });
}

#[test]
fn every_function_in_every_reachable_state_for_the_controller() {
    let walked = conformance::walk::<ControllerFmu>();
    // 34 x 8 cells; the StepFailed column (34 cells) cannot be reached.
    assert_eq!(walked, conformance::Walked { checked: 34 * 7, unreachable: 34 });
}
