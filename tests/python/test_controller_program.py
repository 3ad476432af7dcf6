"""The controller FMU playing a Fanuc TP program (its String parameter trajectory.program) as FMPy
runs it: the program text (multi-line) as a start value through fmpy.simulate_fmu; examples/
programs/weld.ls in closed loop with the robot FMU (sequential master, 1 ms), the robot's TCP on
the programmed seams; a program the FMU refuses, its message in FMPy's logger."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from helpers import AXES, close, log_recorder, new_slave


@pytest.fixture(scope="module")
def weld(repo_root):
    return (repo_root / "examples" / "programs" / "weld.ls").read_text()


TCP = ["x", "y", "z", "w", "p", "r"]
# The seams of weld.ls (its /POS, m): lines 9 and 10 straight, 11 the arc through P[5], P[6], P[7].
Z_SEAM = -0.384e-3
ARC_CENTRE, ARC_RADIUS = (0.780, 0.090), 0.040


def seam_distance(line, x, y, z):
    """Distance (m) of the TCP from the programmed seam of `line`."""
    if line == 9:  # P[3] -> P[4]: x = 700 mm
        return math.hypot(x - 0.700, z - Z_SEAM)
    if line == 10:  # P[4] -> P[5]: y = 50 mm
        return math.hypot(y - 0.050, z - Z_SEAM)
    return math.hypot(math.hypot(x - ARC_CENTRE[0], y - ARC_CENTRE[1]) - ARC_RADIUS, z - Z_SEAM)


def angle_difference(a, b):
    return abs(math.remainder(a - b, 2 * math.pi))


def test_the_program_s_variables(controller_model_description):
    md = controller_model_description
    v = {x.name: x for x in md.modelVariables}
    program = v["trajectory.program"]
    assert (program.type, program.causality, program.variability, program.start) == ("String", "parameter", "fixed", "")
    line = v["program.line"]
    assert (line.type, line.causality, line.variability) == ("Integer", "output", "discrete")
    deps = {u.variable.name: sorted(d.name for d in u.dependencies) for u in md.outputs}
    external = sorted(f"reference[{i}].external.{q}" for i in AXES for q in ("angle", "speed", "acceleration"))
    assert all(deps[f"reference.tcp.{q}"] == external for q in TCP + ["speed"])
    assert deps["program.line"] == []
    assert [v[f"reference.tcp.{q}"].unit for q in TCP + ["speed"]] == ["m"] * 3 + ["rad"] * 3 + ["m/s"]


def test_the_program_text_is_a_start_value_for_simulate_fmu(controller_fmu_path, weld):
    result = simulate_fmu(controller_fmu_path, stop_time=36.841, step_size=0.01, output_interval=0.01,
                          start_values={"trajectory.program": weld},
                          output=["program.line", "reference.tcp.x", "reference.tcp.z", "reference.tcp.speed"])
    lines = [int(n) for n in result["program.line"]]
    ran = [n for k, n in enumerate(lines) if k == 0 or n != lines[k - 1]]
    assert ran == [0, 5, 6, 9, 10, 11, 14, 15, 16, 0], ran
    on_seam = result["program.line"] == 9
    assert np.abs(result["reference.tcp.x"][on_seam] - 0.700).max() < 1e-9
    assert np.abs(result["reference.tcp.z"][on_seam] - Z_SEAM).max() < 1e-9
    cruise = on_seam & (np.roll(on_seam, 2) & np.roll(on_seam, -2))  # outside the 9 ms ramps
    assert np.abs(result["reference.tcp.speed"][cruise] - 0.010).max() < 1e-8


def test_weld_ls_in_closed_loop_follows_the_seams(unzipped, model_description, controller_unzipped,
                                                 controller_model_description, weld):
    robot = new_slave(unzipped, model_description, "robot (weld)")
    ctrl = new_slave(controller_unzipped, controller_model_description, "controller (weld)")
    try:
        rv = {x.name: x.valueReference for x in model_description.modelVariables}
        cv = {x.name: x.valueReference for x in controller_model_description.modelVariables}
        ctrl.setupExperiment(startTime=0.0)
        ctrl.setString([cv["trajectory.program"]], [weld])
        ctrl.enterInitializationMode()
        ctrl.exitInitializationMode()
        duration = ctrl.getReal([cv["trajectory.duration"]])[0]
        start = ctrl.getReal([cv[f"reference[{i}].angle"] for i in AXES])
        robot.setupExperiment(startTime=0.0)
        robot.setReal([rv[f"joint[{i}].initialAngle"] for i in AXES], start)
        robot.enterInitializationMode()
        robot.exitInitializationMode()
        measured = [rv[f"joint[{i}].{q}"] for q in ("angle", "speed") for i in AXES]
        ctrl_in = [cv[f"joint[{i}].{q}"] for q in ("angle", "speed") for i in AXES]
        torques_out, torques_in = ([m[f"drive[{i}].torque"] for i in AXES] for m in (cv, rv))
        robot_tcp = [rv[f"tcp.{q}"] for q in TCP + ["vx", "vy", "vz"]]
        reference_tcp = [cv[f"reference.tcp.{q}"] for q in TCP]
        line_vr = [cv["program.line"]]
        rows = []
        h = 1e-3
        for k in range(round(duration / h) + 1):
            ctrl.setReal(ctrl_in, robot.getReal(measured))
            robot.setReal(torques_in, ctrl.getReal(torques_out))
            rows.append([ctrl.getInteger(line_vr)[0]] + robot.getReal(robot_tcp) + ctrl.getReal(reference_tcp))
            ctrl.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            robot.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        rows = np.array(rows)
    finally:
        close(ctrl)
        close(robot)
    line = rows[:, 0].astype(int)
    tcp, velocity, reference = rows[:, 1:7], rows[:, 7:10], rows[:, 10:16]
    # The robot's TCP on the reference's everywhere (the program's J moves included).
    assert np.linalg.norm(tcp[:, :3] - reference[:, :3], axis=1).max() < 0.5e-3
    for seam in (9, 10, 11):
        k = np.flatnonzero(line == seam)
        assert len(k) > 7000, f"line {seam} ran {len(k)} ms"
        k = k[50:-50]  # outside the ramps (9 ms) and the settling after them
        deviation = max(seam_distance(seam, *tcp[j, :3]) for j in k)
        speed = np.linalg.norm(velocity[k], axis=1)
        orientation = max(angle_difference(tcp[j, a], reference[j, a]) for j in k for a in (3, 4, 5))
        # The bounds: 0.1 mm from the programmed path, 1 % of the speed, 0.1 deg.
        assert deviation < 0.1e-3, f"line {seam}: {deviation * 1e3:.4f} mm from the seam"
        assert np.abs(speed / 0.010 - 1).max() < 0.01, f"line {seam}: TCP speed {speed.min()}..{speed.max()} m/s"
        assert math.degrees(orientation) < 0.1, f"line {seam}: orientation {math.degrees(orientation)} deg off"
        assert math.isclose(tcp[k, 4].mean(), math.radians(-45.0), abs_tol=math.radians(0.1)), "the torch at 45 deg"


def test_a_refused_program_s_message_reaches_fmpy_s_logger(controller_unzipped, controller_model_description, weld):
    recorder = log_recorder()
    cv = {x.name: x.valueReference for x in controller_model_description.modelVariables}
    name = "controller (bad program)"
    slave = new_slave(controller_unzipped, controller_model_description, name, callbacks=recorder.callbacks)
    try:
        bad = weld.replace("  14:  WAIT    .50(sec) ;", "  14:  R[1]=5 ;")
        with pytest.raises(FMICallException):
            slave.setString([cv["trajectory.program"]], [bad])
        message = recorder.of(name)[-1]
        assert "trajectory.program" in message and "program line 14" in message, message
        # Out of reach: refused when initialization ends, naming the line.
        slave.reset()
        slave.setString([cv["trajectory.program"]], [weld.replace("X =   700.000  mm,\tY =    50.000",
                                                                  "X =  3700.000  mm,\tY =    50.000", 1)])
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        with pytest.raises(FMICallException):
            slave.exitInitializationMode()
        message = recorder.of(name)[-1]
        assert "trajectory.program line 9: " in message, message
    finally:
        close(slave)
