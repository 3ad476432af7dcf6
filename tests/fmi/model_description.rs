//! The committed `modelDescription/modelDescription.xml` is the one the code renders.

use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2_export::model_description::{problems, render};

#[test]
fn committed_model_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/modelDescription.xml");
    let committed = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {path} ({e}): run build/fmu and commit it"));
    assert!(
        committed == render::<RobotFmu>(),
        "modelDescription/modelDescription.xml is stale: the variable table changed; run build/fmu and commit the file"
    );
}

#[test]
fn robot_variable_table_follows_fmi2() {
    assert_eq!(problems::<RobotFmu>(), Vec::<String>::new());
}

/// The controller's `fmi2CompletedIntegratorStep` has nothing to do (no states, no events);
/// the robot's catches up on a stop switch or a drive limit the master stepped over. Only
/// the controller lets masters skip the call.
#[test]
fn only_the_controller_lets_masters_skip_completed_integrator_step() {
    assert!(render::<ControllerFmu>().contains(r#"completedIntegratorStepNotNeeded="true""#));
    assert!(render::<RobotFmu>().contains(r#"completedIntegratorStepNotNeeded="false""#));
}
