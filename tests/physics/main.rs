//! The robot's physics in one test binary: the laws of the dynamics (`dynamics_laws`), the
//! paper's validation tables (`paper_validation_tables`), the electrical side
//! (`electrical`), hard-stop impacts (`impacts`), the paper's 11 experiments in closed loop
//! (`experiments`) and the run-time choice of the compiled code path (`code_path`). One
//! binary, not one per file: each is a fat-LTO link of the whole crate.

// The FMI host, of which this binary uses a part; tests/fmi uses all of it (and reports what is dead).
#[path = "../support/fmi_host.rs"]
#[allow(dead_code)]
mod fmi_host;

mod code_path;
mod dynamics_laws;
mod electrical;
mod experiments;
mod impacts;
mod paper_validation_tables;
mod weld_program;
