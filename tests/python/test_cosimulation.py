"""Co-simulation through FMPy as a user drives it: inputs, communication grids, continuing
from saved states, reset, logging, the laws of mechanics seen through the outputs, and the
refusal of bad steps.

Conventions used below (docs/robot.md): joint[i].* are controller
quantities; the physical J3 axis angle is J2 + J3. J2 turns about +y of WORLD, J3 (physical)
about -y. Every value is SI.
"""
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2Error, fmi2LastSuccessfulTime, fmi2Warning

from helpers import (AXES, log_recorder, angles, close, frictionless, get, initialize, joint,
                     new_slave, run)

HERE = pathlib.Path(__file__).resolve().parent
G = 9.80665
ENERGY = ["drives.energy", "friction.energy", "stops.work", "robot.kineticEnergy", "robot.potentialEnergy"]
JOINT_OUTPUTS = [joint(i, q) for q in ("angle", "speed", "acceleration", "torque") for i in AXES]


@pytest.fixture
def slave(unzipped, model_description):
    """A factory of instantiated slaves, all freed at teardown."""
    made = []

    def make(name="instance", **kwargs):
        s = new_slave(unzipped, model_description, name, **kwargs)
        made.append(s)
        return s

    yield make
    for s in reversed(made):
        close(s)


def params(model_description):
    return {v.name: float(v.start) for v in model_description.modelVariables
            if v.causality == "parameter" and v.type == "Real"}


# ---------------------------------------------------------------- inputs through simulate_fmu

def test_positive_j1_torque_from_rest_turns_j1_positive(fmu_path, model_description):
    # J1 is vertical: gravity exerts no torque about it, so from rest the sign of the J1
    # motion is the sign of the driving torque (2 N.m on the motor, above the 0.3 N.m Coulomb).
    names = [n.name for n in model_description.modelVariables if n.causality == "input"]
    for sign in (+1.0, -1.0):
        signals = np.zeros(2, dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
        signals["time"] = [0.0, 0.5]
        signals["drive[1].torque"] = 2.0 * sign
        result = simulate_fmu(fmu_path, stop_time=0.5, output_interval=0.05, input=signals,
                              output=[joint(1, "speed"), joint(1, "angle"), joint(1, "acceleration")])
        assert result[joint(1, "acceleration")][0] * sign > 0
        assert np.all(result[joint(1, "speed")][1:] * sign > 0)
        assert result[joint(1, "angle")][-1] * sign > 0
    # With no torque J1 stays put: nothing else turns it from the zero pose.
    result = simulate_fmu(fmu_path, stop_time=0.5, output_interval=0.05, output=[joint(1, "speed")])
    assert np.all(np.abs(result[joint(1, "speed")]) < 1e-12)


def test_initial_acceleration_is_the_derivative_of_speed(slave, vr):
    # Richardson-extrapolated forward differences of joint[1].speed over steps of h and 2h:
    # 2 FD(h) - FD(2h) = a(0) + O(h^2). Each communication step below 1e-3 s is one RK4 step,
    # whose own error is O(h^5). With h = 1e-4 s the O(h^2) term is ~ a''(0) h^2 / 3; a(t)
    # changes by ~2 % per ms here (Coulomb friction builds up with speed), so
    # a'' ~ 1e4 rad/s^4 and the error is ~ 3e-5 rad/s^2 out of ~10: 1e-5 relative
    # is a bound with margin, while an acceleration output that were off by a
    # consistent factor, sign or a step late would fail by orders of magnitude.
    h = 1e-4
    s = slave()
    initialize(s, vr, reals={"drive[1].torque": 2.0})
    a0 = get(s, vr, [joint(1, "acceleration")])[joint(1, "acceleration")]
    _, v = run(s, vr, [joint(1, "speed")], 0.0, 2 * h, h)
    fd_h = (v[1, 0] - v[0, 0]) / h
    fd_2h = (v[2, 0] - v[0, 0]) / (2 * h)
    assert a0 > 0
    assert abs((2 * fd_h - fd_2h) - a0) < 1e-5 * abs(a0), (a0, fd_h, fd_2h)
    # The acceleration falls as Coulomb friction builds up with speed (which is why the plain
    # forward difference, off by a'(0) h / 2, is not good enough on its own).
    _, a = run(s, vr, [joint(1, "acceleration")], 2 * h, 3 * h, h)
    assert a[0, 0] < a0


# ---------------------------------------------------------------- communication grid

def _constant_input_signals(model_description, stop):
    names = [n.name for n in model_description.modelVariables if n.causality == "input"]
    signals = np.zeros(2, dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    signals["time"] = [0.0, stop]
    signals["drive[1].torque"] = 1.5
    signals["drive[5].torque"] = -0.2
    return signals


def test_output_interval_not_dividing_stop_time(fmu_path, model_description):
    outputs = JOINT_OUTPUTS + ["tcp.x", "tcp.y", "tcp.z"] + ENERGY
    signals = _constant_input_signals(model_description, 1.0)
    start = angles([10, 20, -15, 30, 40, 50])
    coarse = simulate_fmu(fmu_path, stop_time=1.0, output_interval=0.3, input=signals,
                          start_values=start, output=outputs)
    fine = simulate_fmu(fmu_path, stop_time=1.0, output_interval=0.05, input=signals,
                        start_values=start, output=outputs)
    assert coarse["time"][-1] == 1.0
    assert fine["time"][-1] == 1.0
    assert list(coarse["time"]) == pytest.approx([0.0, 0.3, 0.6, 0.9, 1.0], abs=1e-14)
    # The inputs are constant, so both runs integrate the same equations with RK4 substeps of
    # 1e-3 s; only the rounding of the substep start times differs (~1e-16 s), the
    # communication points all being multiples of 1e-3 s... except by rounding. Differences are
    # therefore rounding amplified over 1000 steps: 1e-9 relative to each signal's range is a
    # generous bound for that, and far below any real change of the substep grid (a grid
    # shifted by even 1e-6 s changes the 1 s result by ~1e-6 relative).
    for k, t in enumerate(coarse["time"]):
        j = int(np.argmin(np.abs(fine["time"] - t)))
        assert abs(fine["time"][j] - t) < 1e-12, t
        for name in outputs:
            scale = max(1.0, float(np.max(np.abs(fine[name]))))
            assert abs(coarse[name][k] - fine[name][j]) <= 1e-9 * scale, (name, t, coarse[name][k], fine[name][j])


# ---------------------------------------------------------------- continuing a run

GRID = [k * 0.01 for k in range(201)]  # 0 .. 2 s, the same floats in every run below
SPLIT = 100                            # GRID[100] == 1.0
START = {**angles([10, 20, -15, 30, 40, 50]), "drive[1].torque": 1.5, "drive[2].torque": 0.4}


def _steps(s, grid):
    for t, t_next in zip(grid[:-1], grid[1:]):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)


def _outputs(s, vr):
    return s.getReal([vr[n] for n in JOINT_OUTPUTS + ENERGY])


@pytest.fixture
def uninterrupted(slave, vr):
    s = slave("reference")
    initialize(s, vr, reals=START)
    _steps(s, GRID)
    return _outputs(s, vr)


def test_split_in_the_same_instance(slave, vr, uninterrupted):
    s = slave()
    initialize(s, vr, reals=START)
    _steps(s, GRID[:SPLIT + 1])
    # A user looks at the outputs and sets the inputs again to the values they have.
    get(s, vr, JOINT_OUTPUTS)
    s.setReal([vr["drive[1].torque"], vr["drive[2].torque"]], [1.5, 0.4])
    _steps(s, GRID[SPLIT:])
    assert _outputs(s, vr) == uninterrupted  # bit-identical: same steps, same arithmetic


def test_one_step_per_second_agrees_with_the_fine_grid(slave, vr, uninterrupted):
    # doStep(0, 1) + doStep(1, 1): the substeps are the same 1e-3 s ones up to the rounding of
    # their start times, so agreement to rounding level (1e-9 of each value's size) is expected.
    s = slave()
    initialize(s, vr, reals=START)
    _steps(s, [0.0, 1.0, 2.0])
    got = _outputs(s, vr)
    for name, a, b in zip(JOINT_OUTPUTS + ENERGY, got, uninterrupted):
        assert abs(a - b) <= 1e-9 * max(1.0, abs(b)), (name, a, b)


def test_get_and_set_fmu_state(slave, vr, uninterrupted):
    s = slave()
    initialize(s, vr, reals=START)
    _steps(s, GRID[:SPLIT + 1])
    saved = s.getFMUstate()
    # Wander off: another input, half a second further.
    s.setReal([vr["drive[1].torque"]], [-3.0])
    _steps(s, [1.0, 1.25, 1.5])
    assert _outputs(s, vr) != uninterrupted
    s.setFMUstate(saved)  # the inputs are part of the state too
    assert s.getReal([vr["time"]]) == [1.0]
    _steps(s, GRID[SPLIT:])
    s.freeFMUstate(saved)
    assert _outputs(s, vr) == uninterrupted


RESUME = """
import json, sys
from fmpy import read_model_description
from helpers import new_slave, close
fmu, unzipped, state_file = sys.argv[1:4]
md = read_model_description(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
s = new_slave(unzipped, md, "resumed")
s.setFMUstate(s.deSerializeFMUstate(open(state_file, "rb").read()))
grid = json.loads(sys.argv[4])
for t, t_next in zip(grid[:-1], grid[1:]):
    s.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
print(json.dumps([v.hex() for v in s.getReal([vr[n] for n in json.loads(sys.argv[5])])]))
close(s)
"""


def test_serialized_state_resumes_in_a_new_process(slave, vr, uninterrupted, fmu_path, unzipped, tmp_path):
    import json

    s = slave()
    initialize(s, vr, reals=START)
    _steps(s, GRID[:SPLIT + 1])
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(blob)
    # Also a fresh instance in this process.
    fresh = slave("fresh")
    fresh.setFMUstate(fresh.deSerializeFMUstate(blob))
    _steps(fresh, GRID[SPLIT:])
    assert _outputs(fresh, vr) == uninterrupted
    # And a new Python process that loads the FMU on its own.
    out = subprocess.run(
        [sys.executable, "-c", RESUME, str(pathlib.Path(fmu_path).resolve()),
         str(pathlib.Path(unzipped).resolve()), str(state_file),
         json.dumps(GRID[SPLIT:]), json.dumps(JOINT_OUTPUTS + ENERGY)],
        cwd=HERE, capture_output=True, text=True, timeout=60, check=True,
    )
    resumed = [float.fromhex(v) for v in json.loads(out.stdout.strip().splitlines()[-1])]
    assert resumed == uninterrupted


def test_reset_then_rerun_is_bit_identical(slave, vr):
    s = slave()
    results = []
    for _ in range(2):
        initialize(s, vr, reals=START, stop=0.5)
        _, values = run(s, vr, JOINT_OUTPUTS + ENERGY, 0.0, 0.5, 0.01)
        results.append(values)
        s.reset()
    assert np.array_equal(results[0], results[1])
    # After reset the start values are the defaults again, not those of the first run.
    initialize(s, vr)
    assert get(s, vr, [joint(2, "angle")])[joint(2, "angle")] == 0.0


# ---------------------------------------------------------------- logging and refusals

def _errors_naming(log, instance, text):
    return [m for m in log.of(instance, fmi2Error) if text in m]


def test_logger_names_the_variable_of_a_refused_nan_input(slave, vr):
    log = log_recorder()
    s = slave("nan-input", logging_on=True, callbacks=log.callbacks)
    initialize(s, vr)
    with pytest.raises(FMICallException) as e:
        s.setReal([vr["drive[1].torque"]], [math.nan])
    assert e.value.status == fmi2Error
    assert _errors_naming(log, "nan-input", "drive[1].torque"), log.of("nan-input")


def test_logger_names_the_output_that_cannot_be_set(slave, vr):
    log = log_recorder()
    s = slave("set-output", logging_on=True, callbacks=log.callbacks)
    with pytest.raises(FMICallException) as e:
        s.setReal([vr["tcp.x"]], [0.5])
    assert e.value.status == fmi2Error
    assert _errors_naming(log, "set-output", "tcp.x"), log.of("set-output")


RECOVERY = ("to go on, call fmi2Reset (back to Instantiated, every variable at its start value) or fmi2SetFMUstate "
            "with a state saved earlier by fmi2GetFMUstate")


def test_a_refused_set_says_how_to_go_on_and_a_saved_state_does(slave, vr):
    log = log_recorder()
    s = slave("refused-mass", logging_on=True, callbacks=log.callbacks)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    saved = s.getFMUstate()
    with pytest.raises(FMICallException):
        s.setReal([vr["link[2].mass"]], [-5.0])
    refusal = log.of("refused-mass", fmi2Error)[-1]
    assert "fmi2SetReal: link[2].mass = -5 refused: below its minimum 0 kg; nothing was set." in refusal, refusal
    assert "The instance is now in state Error: " + RECOVERY in refusal, refusal
    # Every later call says only that it is not allowed, and how to go on.
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    later = log.of("refused-mass", fmi2Error)[-1]
    assert later.startswith("fmi2ExitInitializationMode: not allowed in state Error. "), later
    assert later.endswith(RECOVERY), later
    # The saved state goes on from where it was saved.
    s.setFMUstate(saved)
    s.freeFMUstate(saved)
    s.exitInitializationMode()
    assert get(s, vr, ["link[2].mass"])["link[2].mass"] == 25.0


def test_a_start_beyond_a_joint_limit_is_refused_with_how_to_go_on(slave, vr):
    log = log_recorder()
    s = slave("start-beyond", logging_on=True, callbacks=log.callbacks)
    with pytest.raises(FMICallException):
        initialize(s, vr, reals={joint(2, "initialAngle"): 3.0})
    refusal = log.of("start-beyond", fmi2Error)[-1]
    for part in ["fmi2ExitInitializationMode: joint[2].initialAngle = 3 rad (171.8873 deg) is beyond "
                 "joint[2].upperLimit = 160.0000 deg", "within [-90.0000, 160.0000] deg",
                 "or set hardStops.enabled = false", "now in state Error: " + RECOVERY]:
        assert part in refusal, refusal
    # As the message says: reset, then the same start without the hard stops.
    s.reset()
    initialize(s, vr, reals={joint(2, "initialAngle"): 3.0}, booleans={"hardStops.enabled": False})
    assert get(s, vr, [joint(2, "angle")])[joint(2, "angle")] == 3.0


def test_a_torque_beyond_the_peak_is_delivered_as_the_peak_flagged_and_logged_once(slave, vr):
    log = log_recorder()
    s = slave("saturating", logging_on=True, callbacks=log.callbacks)
    initialize(s, vr)
    flags = [vr[f"drive[{i}].saturated"] for i in AXES]
    warnings = lambda: [m for m in log.of("saturating", fmi2Warning) if "peakTorque" in m]
    assert s.getBoolean(flags) == [False] * 6
    for k in range(5):  # 757 N.m on motor 1, set before every step: one episode
        s.setReal([vr["drive[1].torque"]], [757.0])
        s.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
    assert s.getBoolean(flags) == [True] + [False] * 5
    assert get(s, vr, ["motor[1].current"])["motor[1].current"] == 24.0 / 0.6, "the peak torque's current"
    assert len(warnings()) == 1, warnings()
    assert warnings()[0].startswith("fmi2SetReal: drive[1].torque = 757 N.m is beyond drive[1].peakTorque = 24 N.m"), \
        warnings()
    s.setReal([vr["drive[1].torque"]], [1.0])
    assert s.getBoolean(flags) == [False] * 6
    s.setReal([vr["drive[1].torque"]], [-757.0])
    assert len(warnings()) == 2 and "drive 1 delivers -24 N.m" in warnings()[1], warnings()


def test_step_beyond_stop_time_is_refused(slave, vr):
    log = log_recorder()
    s = slave("beyond-stop", logging_on=True, callbacks=log.callbacks)
    initialize(s, vr, stop=1.0)
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.75)
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.75, communicationStepSize=0.5)
    assert e.value.status == fmi2Error
    assert _errors_naming(log, "beyond-stop", "stopTime"), log.of("beyond-stop")
    assert s.getReal([vr["time"]]) == [0.75]


def test_huge_friction_input_is_discarded_and_the_saved_state_continues(slave, vr):
    # The friction input, unlike the driving torque, is not limited by a peak torque.
    reference = slave("reference")
    initialize(reference, vr, reals=START, stop=1.0)
    _steps(reference, [0.0, 0.5, 0.6, 1.0])

    s = slave()
    initialize(s, vr, reals=START, stop=1.0)
    _steps(s, [0.0, 0.5])
    before = s.getFMUstate()
    outputs_before = _outputs(s, vr)
    s.setReal([vr["drive[2].friction"]], [1e12])
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.1)
    assert e.value.status == fmi2Discard
    assert s.getRealStatus(fmi2LastSuccessfulTime) == 0.5
    s.setFMUstate(before)
    s.freeFMUstate(before)
    assert _outputs(s, vr) == outputs_before
    _steps(s, [0.5, 0.6, 1.0])
    assert _outputs(s, vr) == _outputs(reference, vr)


# ---------------------------------------------------------------- mechanics through the outputs

def test_gravity_turns_the_forward_arm_further_about_plus_y(slave, vr, model_description):
    # J2 = 90 deg, J3 = 0: upper arm and forearm point along +x. Turning about +y takes +x
    # towards -z (Ry(a) x = (cos a, 0, -sin a)), which is where gravity pulls: gravity's torque
    # about J2's +y axis is positive, so from rest with no torque J2 accelerates positively
    # (tests/physics/dynamics_laws.rs: the holding torque on J2 is negative).
    s = slave()
    initialize(s, vr, reals=angles([0, 90, 0, 0, 0, 0]))
    out = get(s, vr, [joint(2, "acceleration"), joint(2, "speed")])
    assert out[joint(2, "speed")] == 0.0
    assert out[joint(2, "acceleration")] > 0
    # At rest with no input and no friction torque (zero speed), the only torque the
    # drive passes to the arm is the reaction of its rotor: -N^2 Jm times the physical
    # acceleration (for axis 3 the physical acceleration is J2'' + J3'').
    p = params(model_description)
    out = get(s, vr, [joint(i, q) for q in ("acceleration", "torque") for i in AXES])
    physical = [out[joint(i, "acceleration")] for i in AXES]
    physical[2] += physical[1]
    for i in AXES:
        n, jm = p[f"drive[{i}].ratio"], p[f"drive[{i}].rotorInertia"]
        expected = -n * n * jm * physical[i - 1]
        assert out[joint(i, "torque")] == pytest.approx(expected, rel=1e-9, abs=1e-9), i


def _holding_torques(s, vr):
    """Drive torques that make every acceleration zero at rest: the accelerations are affine
    in the drive torques (zero speed: no friction), so seven evaluations solve for them."""
    drives = [vr[f"drive[{i}].torque"] for i in AXES]
    acc = [vr[joint(i, "acceleration")] for i in AXES]
    s.setReal(drives, [0.0] * 6)
    a0 = np.array(s.getReal(acc))
    columns = []
    for k in range(6):
        tau = [0.0] * 6
        tau[k] = 1.0
        s.setReal(drives, tau)
        columns.append(np.array(s.getReal(acc)) - a0)
    tau = np.linalg.solve(np.column_stack(columns), -a0)
    s.setReal(drives, list(tau))
    return tau


def test_holding_torques_of_the_stretched_arm_match_a_hand_calculation(slave, vr, model_description):
    # J2 = 90 deg, J3 = 0: the upper arm (link 2, its com.z along WORLD x) and everything
    # beyond the J3 axis lie along +x; the origins of joints 4..6 add their x offsets along
    # the forearm, their z offsets are vertical (no lever arm).
    p = params(model_description)
    s = slave()
    initialize(s, vr, reals=angles([0, 90, 0, 0, 0, 0]))
    tau = _holding_torques(s, vr)
    acc = get(s, vr, [joint(i, "acceleration") for i in AXES])
    assert max(abs(a) for a in acc.values()) < 1e-9

    upper = p["joint[3].origin.z"]
    forearm, arm = 0.0, {}
    for k in (3, 4, 5, 6):
        if k > 3:
            forearm += p[f"joint[{k}].origin.x"]
        arm[k] = forearm + p[f"link[{k}].com.x"]
    j3 = G * sum(p[f"link[{k}].mass"] * arm[k] for k in (3, 4, 5, 6))
    j2 = G * (p["link[2].mass"] * p["link[2].com.z"]
              + sum(p[f"link[{k}].mass"] * (upper + arm[k]) for k in (3, 4, 5, 6)))
    # The holding torque the drive passes to the arm: against gravity, so negative about +y
    # (J2) and positive about -y (physical J3).
    member = get(s, vr, [joint(2, "torque"), joint(3, "torque")])
    assert member[joint(2, "torque")] == pytest.approx(-j2, rel=1e-9)
    assert member[joint(3, "torque")] == pytest.approx(j3, rel=1e-9)
    assert tau[1] == pytest.approx(-j2 / p["drive[2].ratio"], rel=1e-9)
    assert tau[2] == pytest.approx(j3 / p["drive[3].ratio"], rel=1e-9)
    # J1 is vertical, J4 and J6 lie along the arm (-x) with every centre of mass on them:
    # gravity has no moment about those three axes.
    for k in (0, 3, 5):
        assert abs(tau[k]) < 1e-9, (k + 1, tau[k])


def test_energy_is_conserved_without_friction_stops_or_input(slave, vr):
    s = slave()
    initialize(s, vr, reals={**frictionless(), **angles([17, -34, 23, 52, 69, -29])},
               booleans={"hardStops.enabled": False})
    _, e = run(s, vr, ["robot.kineticEnergy", "robot.potentialEnergy", "drives.energy",
                       "friction.energy", "stops.work"], 0.0, 2.0, 0.01)
    total = e[:, 0] + e[:, 1]
    max_kinetic = e[:, 0].max()
    drift = np.abs(total - total[0]).max()
    print(f"energy: max kinetic {max_kinetic:.3f} J, drift {drift:.3e} J ({drift / max_kinetic:.2e})")
    assert max_kinetic > 10.0  # the arm really swings
    assert drift <= 1e-6 * max_kinetic
    assert np.all(e[:, 2:] == 0.0)


def _energy_balance(slave, vr, degrees, t_end):
    """Max |drives.energy - friction.energy + stops.work - change of kinetic + potential| over
    a run with friction on, a drive torque on J1 and J4 and a friction input on J5, relative to
    the largest energy term; and the stop work reached."""
    reals = {**angles(degrees), "drive[1].torque": 0.8, "drive[4].torque": 0.05, "drive[5].friction": -0.02}
    s = slave()
    initialize(s, vr, reals=reals)
    _, e = run(s, vr, ENERGY, 0.0, t_end, 0.01)
    drives, friction, stops, kinetic, potential = e.T
    mechanical = kinetic + potential - kinetic[0] - potential[0]
    balance = drives - friction + stops - mechanical
    turnover = max(np.abs(e[:, :3]).max(), np.abs(mechanical).max())
    assert friction[-1] > 0.01 * turnover  # friction really works
    return np.abs(balance).max() / turnover, np.abs(stops).max() / turnover


def test_energy_balance_with_friction_and_inputs(slave, vr):
    # Smooth motion (no stop reached in 0.6 s): the three integrals are integrated by the same
    # RK4 steps as the motion, so the balance holds to RK4's error, which conservation above
    # shows to be ~1e-13 for this step: 1e-9 is a bound with margin.
    residual, stops = _energy_balance(slave, vr, [20, 5, -10, 30, 20, 0], 0.6)
    print(f"energy balance without stops: residual {residual:.2e} of the turnover")
    assert stops == 0.0
    assert residual <= 1e-9


def test_energy_balance_through_hard_stop_impacts(slave, vr):
    # J2 falls forward from 30 deg into its 160 deg stop at ~3.7 rad/s (and bounces). The
    # integrator locates where the stop torque switches (entering, end of the damping ramp,
    # release) and resolves the contact on the stop's own time scale, so the balance holds
    # at the default solver.step as tightly as without stops (bound of the test above).
    residual, stops = _energy_balance(slave, vr, [40, 30, -20, 0, 20, 0], 2.0)
    print(f"energy balance through stops: residual {residual:.2e} of the turnover")
    assert stops > 0.1, "the stop must be hit hard"
    assert residual <= 1e-9


def test_motor_outputs_follow_from_the_joint_outputs(slave, vr, model_description):
    p = params(model_description)
    s = slave()
    torques = [1.0, -0.8, 0.5, 0.05, -0.04, 0.03]
    initialize(s, vr, reals={**angles([10, 20, -15, 30, 40, 50]),
                             **{f"drive[{i}].torque": t for i, t in zip(AXES, torques)}})
    names = [f"motor[{i}].{q}" for q in ("speed", "angle", "torque", "power") for i in AXES] + JOINT_OUTPUTS
    _, values = run(s, vr, names, 0.0, 0.3, 0.05)
    for row in values:
        v = dict(zip(names, row))
        speed = [v[joint(i, "speed")] for i in AXES]
        angle = [v[joint(i, "angle")] for i in AXES]
        speed[2] += speed[1]  # physical J3 = J2 + J3
        angle[2] += angle[1]
        for i in AXES:
            n = p[f"drive[{i}].ratio"]
            close_to = lambda x: pytest.approx(x, rel=1e-12, abs=1e-12)
            assert v[f"motor[{i}].speed"] == close_to(n * speed[i - 1]), i
            assert v[f"motor[{i}].angle"] == close_to(n * angle[i - 1]), i
            assert v[f"motor[{i}].torque"] == close_to(v[joint(i, "torque")] / n), i
            assert v[f"motor[{i}].power"] == close_to(torques[i - 1] * v[f"motor[{i}].speed"]), i
    assert np.abs(values[-1, :6]).min() > 0  # every motor really turns
