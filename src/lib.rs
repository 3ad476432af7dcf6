//! Fanuc AM100iB (ARC Mate 100iB) as FMI 2.0 FMUs, the robot and its controller, each for
//! co-simulation and model exchange: the two models, written on the two library crates of
//! the workspace.
//!
//! - [`robot_fmu`]: the robot as an FMU model (`FanucAM100iB`): the physics of
//!   [`am100ib::robot`] integrated by [`am100ib::sim`].
//! - [`controller_fmu`]: the controller as an FMU model (`FanucAM100iBController`): the
//!   computed-torque controller of [`am100ib::control`].
//! - [`parameters`]: the robot's parameter variables, which both FMUs declare.
//! - [`shared_variables`]: the value references that join the two FMUs, and the J3 note of
//!   their joint variables.
//! - [`units`]: the units of both variable tables.
//!
//! The layers: `am100ib` (`crates/am100ib/`) is the dynamics library, free of FMI;
//! `fmi2_export` (`crates/fmi2_export/`) is the generic FMI 2.0 layer, joined to a model by
//! [`fmi2_export::FmuModel`] (and, for model exchange, [`fmi2_export::ModelExchange`]).
//!
//! This crate is an rlib without exported C symbols: each FMU's shared library is a
//! thin cdylib package in `fmus/` that invokes [`fmi2_export::export_fmi2_model_exchange!`]
//! (both interfaces) or [`fmi2_export::export_fmi2!`] (co-simulation only) once for its
//! model (`fmus/robot/`: `export_fmi2_model_exchange!(fanuc_am100ib::robot_fmu::RobotFmu)`,
//! `fmus/controller/`: `export_fmi2_model_exchange!(fanuc_am100ib::controller_fmu::ControllerFmu)`).
pub mod controller_fmu;
pub mod parameters;
pub mod robot_fmu;
pub mod shared_variables;
pub mod units;
