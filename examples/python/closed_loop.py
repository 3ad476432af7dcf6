"""The robot FMU in closed loop with a controller, in a plain FMPy loop (no SSP).

Two controllers with the same interface, `output(t, angle, speed) -> (torque, reference)`
(direct feed-through: the torque for the measurement at t) and `advance(t, h)`:

- `FmuController`: the controller FMU (`FanucAM100iBController.fmu`), computed torque in Rust;
- `PdController`: a user-written one in a few lines of Python: the same quintic
  point-to-point reference, PD feedback plus gravity/inertia feedforward from Pinocchio
  on the URDF that the robot FMU ships (`resources/FanucAM100iB.urdf`), plus friction
  feedforward from the robot's friction parameters.

`simulate(...)` is the master: communication step `step` (default 1 ms), zero-order hold.
Orderings:
- "sequential" (Gauss-Seidel, the default): at t_k the controller's output for the
  measurement at t_k, then the robot steps t_k -> t_k+1 under it (as tests/physics/experiments.rs);
- "ssp": exactly what FMPy 0.3.32's `fmpy.ssp.simulate_ssp` does (Jacobi): every connector
  starts at 0.0, every FMU steps on the connector values of the previous step, the
  connections are applied after all steps, and the time is accumulated (`t += step`). The
  torques then lag the measurement by one step, and in the very first step the controller
  sees zero angles and the robot zero torque (a start transient, see docs/masters.md).

All angles are controller angles (J3 to the horizontal) in SI units, as the FMUs exchange them.

usage: python examples/python/closed_loop.py ROBOT_FMU [CONTROLLER_FMU] [--experiment N]
           [--ordering sequential|ssp] [--csv PATH]
runs one experiment with this master and prints its tracking and final errors (build/demo and
examples/python/experiment.py add the figure, the 3D replay and the energy summary).
"""
import argparse
import csv
import math
import pathlib
import shutil
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = pathlib.Path(__file__).resolve().parents[2]
EXPERIMENTS_CSV = REPO / "crates" / "am100ib" / "data" / "experiments.csv"
AXES = range(1, 7)
STEP = 1e-3
DWELL_BEFORE = 0.1
DWELL_AFTER = 0.5


def names(pattern):
    return [pattern.format(i) for i in AXES]


ANGLES, SPEEDS, TORQUES = names("joint[{}].angle"), names("joint[{}].speed"), names("drive[{}].torque")
# The robot's start pose: parameters (its outputs joint[i].angle start from them).
INITIAL_ANGLES = names("joint[{}].initialAngle")
# The robot outputs recorded by every run (besides the angles and speeds).
ROBOT_OUTPUTS = (ANGLES + SPEEDS + names("motor[{}].speed") + names("motor[{}].torque")
                 + names("motor[{}].current") + names("motor[{}].voltage") + names("motor[{}].electricalPower")
                 + ["tcp.x", "tcp.y", "tcp.z"]
                 + ["drives.energy", "drives.electricalEnergy", "drives.copperLoss", "friction.energy",
                    "stops.work", "robot.kineticEnergy", "robot.potentialEnergy"])
REFERENCES = names("reference[{}].angle")


ROBOT_ID, CONTROLLER_ID = "FanucAM100iB", "FanucAM100iBController"


def experiment_numbers():
    """The experiments of crates/am100ib/data/experiments.csv (1..11)."""
    return [int(r["no"]) for r in _experiment_rows()]


def _experiment_rows():
    with open(EXPERIMENTS_CSV, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def experiment_poses(no):
    """(start, stop) of the paper's experiment `no` (1..11), controller angles in rad."""
    row = next((r for r in _experiment_rows() if int(r["no"]) == no), None)
    if row is None:
        nos = experiment_numbers()
        raise ValueError(f"experiment {no}: the paper has experiments {nos[0]} to {nos[-1]}")
    return (np.radians([float(row[f"J{i}_start"]) for i in AXES]),
            np.radians([float(row[f"J{i}_stop"]) for i in AXES]))


def check_fmus(robot_fmu, controller_fmu=None):
    """Raises ValueError, saying what to do, unless robot_fmu is the robot FMU and
    controller_fmu (if given) the controller FMU."""
    for path, want, role in ((robot_fmu, ROBOT_ID, "ROBOT_FMU"), (controller_fmu, CONTROLLER_ID, "CONTROLLER_FMU")):
        if path is None:
            continue
        if not pathlib.Path(path).is_file():
            raise ValueError(f"{role} {path} does not exist: build/fmu builds target/fmu/{ROBOT_ID}.fmu "
                             f"and target/fmu/{CONTROLLER_ID}.fmu")
        try:
            got = read_model_description(path).coSimulation.modelIdentifier
        except Exception as e:  # not a zip, no modelDescription.xml, ...
            raise ValueError(f"{role} {path} is not an FMU that FMPy can read: {e}") from e
        if got != want:
            order = "robot FMU first, then the controller FMU"
            raise ValueError(f"{role} {path} is the {got} FMU, not {want}: give the {order} "
                             f"(target/fmu/{ROBOT_ID}.fmu target/fmu/{CONTROLLER_ID}.fmu)")


class Slave:
    """An FMU2Slave by variable name (Real, Integer and String)."""

    def __init__(self, path, instance_name, logging_on=False):
        self.md = read_model_description(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(path)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
        self.fmu.instantiate(loggingOn=logging_on)

    def vrs(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, values):
        reals = {n: v for n, v in values.items() if self.vars[n].type == "Real"}
        ints = {n: v for n, v in values.items() if self.vars[n].type in ("Integer", "Enumeration")}
        strings = {n: v for n, v in values.items() if self.vars[n].type == "String"}
        if reals:
            self.fmu.setReal(self.vrs(reals), [float(v) for v in reals.values()])
        if ints:
            self.fmu.setInteger(self.vrs(ints), [int(v) for v in ints.values()])
        if strings:
            self.fmu.setString(self.vrs(strings), [str(v) for v in strings.values()])

    def get(self, names):
        """The values of `names` (Reals, or Integers as floats) as one float array."""
        ints = [k for k, n in enumerate(names) if self.vars[n].type in ("Integer", "Enumeration")]
        if not ints:
            return np.array(self.fmu.getReal(self.vrs(names)))
        values = np.empty(len(names))
        reals = sorted(set(range(len(names))) - set(ints))
        if reals:
            values[reals] = self.fmu.getReal(self.vrs([names[k] for k in reals]))
        values[ints] = self.fmu.getInteger(self.vrs([names[k] for k in ints]))
        return values

    def initialize(self, start_values):
        """setupExperiment(0), start values, enter/exit initialization (simulate_ssp's order)."""
        self.fmu.setupExperiment(startTime=0.0)
        self.set(start_values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.free()

    def free(self):
        """Frees the instance without fmi2Terminate (which an instance in the state Error refuses)."""
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


class FmuController:
    """The controller FMU. `parameters`: its start values (trajectory.experiment, ...);
    `logging_on`: its warnings logged too (errors always are). After initialization,
    `duration` is its trajectory.duration and `start` its reference at time 0 (the start pose)."""

    def __init__(self, path, parameters, logging_on=False):
        self.slave = Slave(path, "controller", logging_on)
        try:
            self.slave.initialize(parameters)
            self.duration = float(self.slave.get(["trajectory.duration"])[0])
            self.start = self.slave.get(REFERENCES)
        except BaseException:
            self.slave.free()
            raise

    def output(self, t, angle, speed):
        self.slave.set(dict(zip(ANGLES + SPEEDS, np.concatenate([angle, speed]))))
        out = self.slave.get(TORQUES + REFERENCES)
        return out[:6], out[6:]

    def advance(self, t, h):
        self.slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self):
        self.slave.close()


class PdController:
    """A user-written controller: PD + gravity/inertia feedforward, in a few lines.

    Reference: all joints together from `start` to `stop` along the quintic
    s(u) = 10u^3 - 15u^4 + 6u^5 (zero speed and acceleration at both ends), as fast as the
    joint speed limits times `override` allow, with dwells before and after.
    Torque on motor i (physical axes, theta3 = J2 + J3, where the motors act):
        tau = rnea(q_ref, qd_ref, qdd_ref + Kp e + Kd e_dot) / N + friction(N qd_ref)
    rnea is Pinocchio's inverse dynamics of the robot's URDF with the reflected rotor inertia
    N^2 Jm as armature: gravity, Coriolis and inertia feedforward in one call.
    Kp = w^2, Kd = 2w with w = 2 pi bandwidth (critically damped, per axis).
    """

    def __init__(self, robot_fmu, start, stop, override=1.0, dwell_before=DWELL_BEFORE,
                 dwell_after=DWELL_AFTER, bandwidth=10.0):
        import pinocchio as pin
        self.pin = pin
        p = {v.name: float(v.start) for v in read_model_description(robot_fmu).modelVariables
             if v.causality == "parameter" and v.type == "Real"}
        with zipfile.ZipFile(robot_fmu) as z:
            self.model = pin.buildModelFromXML(z.read("resources/FanucAM100iB.urdf").decode())
        self.ratio = np.array([p[f"drive[{i}].ratio"] for i in AXES])
        self.model.armature = self.ratio ** 2 * np.array([p[f"drive[{i}].rotorInertia"] for i in AXES])
        self.model.gravity.linear = np.array([p[f"gravity.{a}"] for a in "xyz"])
        self.data = self.model.createData()
        self.friction = [(p[f"drive[{i}].viscous"], p[f"drive[{i}].coulomb"], p[f"drive[{i}].coulombSpeed"]) for i in AXES]
        self.start, self.stop = np.asarray(start, float), np.asarray(stop, float)
        vmax = np.array([p[f"joint[{i}].maxSpeed"] for i in AXES])
        self.motion = max(1.875 * abs(b - a) / (override * v) for a, b, v in zip(self.start, self.stop, vmax))
        self.dwell_before = dwell_before
        self.duration = dwell_before + self.motion + dwell_after
        w = 2 * math.pi * bandwidth
        self.kp, self.kd = w * w, 2 * w

    def reference(self, t):
        """(angle, speed, acceleration), controller angles."""
        T = self.motion
        u = min(max((t - self.dwell_before) / T, 0.0), 1.0) if T > 0 else 1.0
        s, sd, sdd = 10*u**3 - 15*u**4 + 6*u**5, (30*u**2 - 60*u**3 + 30*u**4) / T, (60*u - 180*u**2 + 120*u**3) / T**2
        d = self.stop - self.start
        return self.start + d * s, d * sd, d * sdd

    @staticmethod
    def physical(j):
        th = np.array(j, dtype=float)
        th[2] = j[1] + j[2]
        return th

    def output(self, t, angle, speed):
        q, qd, qdd = (self.physical(x) for x in self.reference(t))
        v = qdd + self.kp * (q - self.physical(angle)) + self.kd * (qd - self.physical(speed))
        tau_joint = self.pin.rnea(self.model, self.data, q, qd, v)
        w = self.ratio * qd
        friction = [c_v * wi + c_c * math.tanh(wi / c_s) for (c_v, c_c, c_s), wi in zip(self.friction, w)]
        return tau_joint / self.ratio + np.array(friction), self.reference(t)[0]

    def advance(self, t, h):
        pass

    def close(self):
        pass


def simulate(robot_fmu, controller, robot_start, stop_time, step=STEP, ordering="sequential",
             robot_outputs=ROBOT_OUTPUTS, controller_outputs=()):
    """Runs the robot FMU with `controller` from 0 to stop_time. `robot_start`: the robot's
    start values (its parameters joint[i].initialAngle are the start pose).
    Returns a structured array: time, the `robot_outputs`, drive[i].torque (held over the
    step that starts at that row; for the last row, the controller's output there),
    reference[i].angle, the `controller_outputs` (further outputs of a controller FMU, read
    with its torques) and tracking[i].error = reference - measured angle (rad)."""
    robot = Slave(robot_fmu, "robot")
    robot_outputs, controller_outputs = list(robot_outputs), list(controller_outputs)
    try:
        robot.initialize(robot_start)
        rows = []
        if ordering == "sequential":
            n = math.ceil(stop_time / step - 1e-9)
            for k in range(n + 1):
                t = k * step
                measured = robot.get(ANGLES + SPEEDS)
                torque, ref = controller.output(t, measured[:6], measured[6:])
                further = controller.slave.get(controller_outputs) if controller_outputs else []
                robot.set(dict(zip(TORQUES, torque)))
                # Outputs after the torques are set: motor torques, currents and voltages
                # are those of the step that starts here.
                rows.append(np.concatenate([[t], robot.get(robot_outputs), torque, ref, further]))
                if k == n:
                    break
                robot.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                controller.advance(t, step)
        elif ordering == "ssp":
            # simulate_ssp: connectors start at 0.0; robot and controller step on the values of
            # the previous step; a row holds the values after the step (time t + step).
            angle, speed, torque = np.zeros(6), np.zeros(6), np.zeros(6)
            t = 0.0
            while t < stop_time:
                robot.set(dict(zip(TORQUES, torque)))
                robot.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                y = robot.get(robot_outputs)
                controller.slave.set(dict(zip(ANGLES + SPEEDS, np.concatenate([angle, speed]))))
                controller.advance(t, step)
                out = controller.slave.get(TORQUES + REFERENCES + controller_outputs)
                angle, speed, torque = y[:6], y[6:12], out[:6]
                rows.append(np.concatenate([[t + step], y, out]))
                t += step
        else:
            raise ValueError(f"ordering {ordering!r}: 'sequential' or 'ssp'")
    finally:
        robot.close()
    return to_result(np.array(rows), ["time"] + robot_outputs + TORQUES + REFERENCES + controller_outputs)


def to_result(rows, columns=None):
    """Structured array from rows [time, ROBOT_OUTPUTS, torques, references] (or of the given
    `columns`, which hold those), with the tracking errors."""
    columns = columns or ["time"] + ROBOT_OUTPUTS + TORQUES + REFERENCES
    result = np.zeros(len(rows), dtype=[(c, np.float64) for c in columns + names("tracking[{}].error")])
    for j, c in enumerate(columns):
        result[c] = rows[:, j]
    for i in AXES:
        result[f"tracking[{i}].error"] = result[f"reference[{i}].angle"] - result[f"joint[{i}].angle"]
    return result


def run_experiment(robot_fmu, no, controller_fmu=None, step=STEP, ordering="sequential",
                   override=1.0, dwell_before=DWELL_BEFORE, dwell_after=DWELL_AFTER):
    """Experiment `no` from its start pose at rest, with the controller FMU, or with the
    user-written PdController when controller_fmu is None. Returns (result, stop pose)."""
    start, stop = experiment_poses(no)
    if controller_fmu is None:
        controller = PdController(robot_fmu, start, stop, override, dwell_before, dwell_after)
    else:
        controller = FmuController(controller_fmu, {
            "trajectory.experiment": no, "trajectory.override": override,
            "trajectory.dwellBefore": dwell_before, "trajectory.dwellAfter": dwell_after})
    try:
        result = simulate(robot_fmu, controller, dict(zip(INITIAL_ANGLES, start)), controller.duration, step,
                          ordering)
    finally:
        controller.close()
    return result, stop


def experiment_number(text):
    """argparse type: an experiment number 1..11, with a message naming the range."""
    try:
        no = int(text)
        experiment_poses(no)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e) if text.lstrip("-").isdigit() else f"{text!r} is not a number") from None
    return no


def fmu_arguments(parser):
    """The ROBOT_FMU [CONTROLLER_FMU] arguments of the example scripts."""
    parser.add_argument("robot_fmu", metavar="ROBOT_FMU", help=f"the robot FMU (target/fmu/{ROBOT_ID}.fmu)")
    parser.add_argument("controller_fmu", metavar="CONTROLLER_FMU", nargs="?",
                        help=f"the controller FMU (target/fmu/{CONTROLLER_ID}.fmu); without it the "
                             "user-written Python PdController drives the robot")


def main(argv=None):
    p = argparse.ArgumentParser(description="One of the paper's experiments in closed loop with the plain FMPy "
                                            "master of this module; prints the tracking and final errors.")
    fmu_arguments(p)
    p.add_argument("--experiment", type=experiment_number, default=1, help="the paper's experiment, 1..11 (default 1)")
    p.add_argument("--ordering", choices=["sequential", "ssp"], default="sequential",
                   help="sequential (Gauss-Seidel, default) or ssp (what fmpy.ssp.simulate_ssp does)")
    p.add_argument("--csv", help="also write every recorded variable to this CSV")
    a = p.parse_args(argv)
    try:
        check_fmus(a.robot_fmu, a.controller_fmu)
    except ValueError as e:
        p.error(str(e))
    if a.ordering == "ssp" and a.controller_fmu is None:
        p.error("--ordering ssp needs the CONTROLLER_FMU (it reproduces simulate_ssp with both FMUs)")
    result, stop = run_experiment(a.robot_fmu, a.experiment, a.controller_fmu, ordering=a.ordering)
    track = max(np.max(np.abs(result[f"tracking[{i}].error"])) for i in AXES)
    final = max(abs(result[-1][f"joint[{i}].angle"] - stop[i - 1]) for i in AXES)
    kind = "controller FMU" if a.controller_fmu else "Python PdController"
    print(f"experiment {a.experiment} ({kind}, {a.ordering}, {len(result)} rows to t = {result[-1]['time']:.3f} s): "
          f"max tracking error {math.degrees(track):.2e} deg, final error {math.degrees(final):.2e} deg")
    if a.csv:
        np.savetxt(a.csv, result.view((np.float64, len(result.dtype.names))), delimiter=",",
                   header=",".join(result.dtype.names), comments="", fmt="%.17g")
        print(f"written {a.csv}")


if __name__ == "__main__":
    main()
