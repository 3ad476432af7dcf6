//! The conformance matrix (`tests/support/conformance/`, the one table of expectations, shared
//! with the robot's `tests/fmi/robot_reliability.rs`) walked on the FMI layer's dummy model. The
//! model and every other test of it are the layer's own (`crates/fmi2_export/tests/c_api/`, run
//! by `cargo test -p fmi2_export`); the matrix's harness walks the robot and the controller too,
//! so this one walk is here.
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

use crate::conformance;

// The dummy's other items serve the layer's own tests.
#[allow(dead_code)]
#[path = "../../crates/fmi2_export/tests/c_api/dummy.rs"]
mod dummy;
use dummy::*;

/// The conformance matrix of `tests/support/conformance/` (the one table of
/// expectations, shared with the robot's `tests/fmi/robot_reliability.rs`).
impl conformance::Subject for Dummy {
    fn real_input() -> u32 {
        F
    }
    const DISCARDING_INPUT: Option<f64> = Some(2.0 * HUGE_FORCE);
    fn real() -> u32 {
        X
    }
    fn integer() -> Option<u32> {
        Some(STEPS)
    }
    fn boolean() -> Option<u32> {
        Some(DAMPED)
    }
}

#[test]
fn every_function_in_every_state_follows_the_standard_table() {
    assert_eq!(conformance::walk::<D>(), conformance::Walked { checked: 34 * 8, unreachable: 0 });
}
