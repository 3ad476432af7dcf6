//! The shared library of `FanucAM100iBController.fmu`
//! (`target/release/libfanuc_am100ib_controller_fmu.so`, packaged as
//! `binaries/linux64/FanucAM100iBController.so`): the 34 FMI 2.0 co-simulation
//! functions of the generic FMI layer for the controller model. Everything else is
//! in the `fanuc_am100ib` crate (`src/controller_fmu.rs`, `src/control/`).
fanuc_am100ib::export_fmi2!(fanuc_am100ib::controller_fmu::ControllerFmu);
