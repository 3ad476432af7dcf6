//! The layer's own tests through its C API, on two small models of its own: `dummy.rs` (one
//! mass on a spring, co-simulation; `calls.rs` tests every call on it) and `springs.rs` (three
//! masses on springs, arrays of a variable per mass, co-simulation and model exchange), which
//! declare nothing a robot has: the layer is generic. One binary for all of it.
//!
//! The host is the one of every test binary of the project (`tests/support/fmi_host.rs`: a
//! logger collecting messages, an instance behind `fmi2_export::api`). Its test logger is a
//! non-variadic `extern "C"` function taking the one `char*` argument of the format `"%s"` as
//! a sixth parameter, transmuted to the variadic pointer type: Rust cannot define a C-variadic
//! function on stable, and on the System V x86-64 and Linux AArch64 ABIs a variadic call passes
//! these arguments exactly like a non-variadic one (not so on Apple arm64, where variadic
//! arguments go on the stack, hence the `cfg`).
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

// Shared with the robot's tests/fmi, which use the parts this binary does not (an initialized
// instance in one call, warnings, terminate, real status, a value reference by name).
#[allow(dead_code)]
#[path = "../../../../tests/support/fmi_host.rs"]
mod fmi_host;

mod calls;
mod dummy;
mod springs;
mod strings;
