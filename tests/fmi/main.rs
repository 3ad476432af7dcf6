//! The FMI layer and both FMU models through the generic C API, in one test binary: the
//! conformance matrix on the layer's dummy model (`c_api`; its other tests are the layer's own,
//! crates/fmi2_export/tests/c_api/), the robot (`robot_fmu_api`, `robot_reliability`,
//! `model_exchange`), the controller (`controller_fmu`, `controller_reliability`), the
//! conformance matrix walked for each (`support/conformance/`), fuzzing (`fuzz_api`) and
//! the committed modelDescription (`model_description`). One binary, not one per file:
//! each is a fat-LTO link of the whole crate.
//!
//! The shared harness is `tests/support/` (`fmi_host`: the one in-process FMI host).
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

#[path = "../support/conformance/mod.rs"]
mod conformance;
// The host is shared with the layer's own C-API tests (crates/fmi2_export/tests/c_api), which
// use the parts this binary does not (Integer get/set, the message list's instance names).
#[allow(dead_code)]
#[path = "../support/fmi_host.rs"]
mod fmi_host;
#[path = "../support/fuzz_harness.rs"]
mod fuzz_harness;

mod c_api;
mod controller_fmu;
mod controller_program;
mod controller_reliability;
mod fuzz_api;
mod model_description;
mod model_exchange;
mod robot_fmu_api;
mod robot_reliability;

// The robot's 34 co-simulation `fmi2*` symbols, defined in this test binary (the FMU's
// cdylib, fmus/robot/, defines those and the 10 of model exchange; the library crate is an
// rlib without them):
// `robot_fmu_api` and `robot_reliability` call them as `crate::fmi2*`.
fmi2_export::export_fmi2!(fanuc_am100ib::robot_fmu::RobotFmu);
