"""Replays a recorded live session through FMPy and checks that every output is the same to the bit.

Record a session with the live runner (`build/live --record session.csv`, or
`live --batch N --record session.csv`), then:

    .venv/bin/python examples/python/live_replay.py session.csv [--robot FMU] [--controller FMU]

The recording (docs/live.md, "Recording and replay") holds, per communication step, what the
runner set on the FMUs and what it read from them, and every instantiation with the values set
before initialization. This script is the same master as the runner (live/src/closed_loop.rs),
in Python through FMPy on the shipped FMUs: at each row's time it sets the controller's inputs
(the recorded external reference, and the robot's outputs as this replay computed them, in one
fmi2SetReal), reads the torque, sets it on the robot, steps the robot, then the controller. It
compares the robot's outputs and the controller's torque with the recorded ones at every row
and stops at the first difference, naming the step, the variable and both values.

The FMUs default to the ones named in the recording, else target/fmu/; their GUIDs must be the
recording's. The 3D replay page of a recording: examples/python/replay.py ROBOT_FMU session.csv.
"""
import argparse
import csv
import json
import pathlib
import shutil
import sys
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = pathlib.Path(__file__).resolve().parents[2]
FORMAT = 1
AXES = range(1, 7)


def names(*patterns):
    return [p.format(i) for p in patterns for i in AXES]


# The runner's order (live/src/closed_loop.rs): the controller's inputs in one call, the
# robot's outputs read back each step, the torque between them.
CONTROLLER_INPUTS = names("reference[{}].external.angle", "reference[{}].external.speed",
                          "reference[{}].external.acceleration", "joint[{}].angle", "joint[{}].speed")
MEASUREMENT = names("joint[{}].angle", "joint[{}].speed")
ROBOT_OUTPUTS = MEASUREMENT + names("motor[{}].torque", "motor[{}].current", "motor[{}].speed") + [
    "tcp.x", "tcp.y", "tcp.z", "tcp.w", "tcp.p", "tcp.r"]
TORQUES = names("drive[{}].torque")
EXTERNAL = CONTROLLER_INPUTS[:18]


class RecordingError(ValueError):
    pass


def read(path):
    """The recording as (head, events): head the `# recording` line's JSON; events in file
    order, ("instantiate", {...}), ("command", {...}), ("program_start", {...}) or
    ("row", {column: float})."""
    head, events = None, []
    with open(path, newline="") as f:
        lines = iter(enumerate(f, start=1))
        try:
            _, header = next(lines)
        except StopIteration:
            raise RecordingError(f"{path} is empty: a recording starts with its header line") from None
        columns = header.strip().split(",")
        missing = [c for c in ["step", "time"] + ROBOT_OUTPUTS + EXTERNAL + TORQUES if c not in columns]
        if missing:
            raise RecordingError(f"{path}: no column {missing[0]!r} in the header: not a live recording "
                                 "(live --record writes one)")
        for number, line in lines:
            if line.startswith("#"):
                kind, _, text = line[1:].strip().partition(" ")
                try:
                    value = json.loads(text)
                except json.JSONDecodeError as e:
                    raise RecordingError(f"{path} line {number}: # {kind}: not JSON ({e})") from None
                if kind == "recording":
                    head = value
                elif kind in ("instantiate", "command", "program_start"):
                    events.append((kind, value))
                continue
            fields = next(csv.reader([line]))
            if len(fields) != len(columns):
                raise RecordingError(f"{path} line {number}: {len(fields)} values for {len(columns)} columns")
            try:
                events.append(("row", dict(zip(columns, map(float, fields)))))
            except ValueError as e:
                raise RecordingError(f"{path} line {number}: {e}") from None
    if head is None or head.get("format") != FORMAT:
        raise RecordingError(f"{path}: no '# recording' line of format {FORMAT} (found {head and head.get('format')})")
    if not events or events[0][0] != "instantiate":
        raise RecordingError(f"{path}: the first entry is not an '# instantiate' line")
    return head, events


class Fmu:
    """A shipped FMU extracted once, instantiated anew per `# instantiate` line."""

    def __init__(self, path, role, guid):
        self.md = read_model_description(str(path))
        if self.md.guid != guid:
            raise RecordingError(f"{path}: GUID {self.md.guid}, the recording's {role} was {guid}: "
                                 f"give the {role} FMU the session ran with (--{role})")
        self.role = role
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(str(path))
        self.slave = None

    def vrs(self, names):
        return [self.vars[n].valueReference for n in names]

    def instantiate(self, values, start_time):
        """A new instance, `values` set by type (the runner sets them before initialization),
        fmi2SetupExperiment(start_time) and fmi2EnterInitializationMode."""
        self.free()
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.role)
        self.slave.instantiate()
        for name, value in values.items():
            if name not in self.vars:
                raise RecordingError(f"the {self.role} FMU has no variable {name!r} (set in the recording)")
            kind, vr = self.vars[name].type, [self.vars[name].valueReference]
            if kind == "Real":
                self.slave.setReal(vr, [float(value)])
            elif kind == "Integer":
                self.slave.setInteger(vr, [int(value)])
            elif kind == "Boolean":
                self.slave.setBoolean(vr, [bool(value)])
            elif kind == "String":
                self.slave.setString(vr, [str(value)])
            else:
                raise RecordingError(f"{self.role} {name}: type {kind} is not one a recording sets")
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()

    def free(self):
        if self.slave is not None:
            self.slave.terminate()
            self.slave.freeInstance()
            self.slave = None

    def close(self):
        self.free()
        shutil.rmtree(self.dir, ignore_errors=True)


def bits(values):
    return np.asarray(values, dtype=np.float64).view(np.uint64)


def first_difference(row, names_, replayed):
    """(name, recorded, replayed) of the first value of `names_` not the same to the bit."""
    recorded = [row[n] for n in names_]
    differ = np.flatnonzero(bits(recorded) != bits(replayed))
    if differ.size:
        k = differ[0]
        return names_[k], recorded[k], replayed[k]
    return None


def replay(path, robot_fmu=None, controller_fmu=None, check=True, controller_values=None):
    """Replays the recording at `path`; returns {"steps", "instantiations", "commands",
    "seconds"} (its wall time, the instantiations in it) when every recorded output was reproduced to the
    bit, raises RecordingError at the first difference (or a file that is not a recording).
    `check=False` only replays (examples/python/live_bench.py times FMPy's loop so).
    `controller_values` are set on the controller after the recorded ones at every
    instantiation (examples/python/live_program.py has it play the program itself)."""
    head, events = read(path)
    step = float(head["step"])
    robot_fmu = pathlib.Path(robot_fmu or head["robot"]["fmu"])
    controller_fmu = pathlib.Path(controller_fmu or head["controller"]["fmu"])
    for role, p in (("robot", robot_fmu), ("controller", controller_fmu)):
        if not p.is_file():
            raise RecordingError(f"the {role} FMU {p} does not exist: give it with --{role} (build/fmu builds it)")
    robot = Fmu(robot_fmu, "robot", head["robot"]["guid"])
    controller = Fmu(controller_fmu, "controller", head["controller"]["guid"])
    counts = {"steps": 0, "instantiations": 0, "commands": 0, "seconds": 0.0}
    started = time.perf_counter()
    try:
        out_vrs, in_vrs, torque_vrs = robot.vrs(ROBOT_OUTPUTS), controller.vrs(CONTROLLER_INPUTS), controller.vrs(TORQUES)
        robot_torque_vrs = robot.vrs(TORQUES)
        outputs = None
        for kind, e in events:
            if kind == "command":
                counts["commands"] += 1
                continue
            if kind == "program_start":
                continue
            if kind == "instantiate":
                counts["instantiations"] += 1
                robot.instantiate(e["robot"], e["time"])
                controller.instantiate({**e["controller"], **(controller_values or {})}, e["time"])
                robot.slave.exitInitializationMode()
                controller.slave.exitInitializationMode()
                outputs = robot.slave.getReal(out_vrs)
                continue
            t = e["time"]
            where = f"{path}: step {int(e['step'])} (t = {t!r} s)"
            diff = check and first_difference(e, ROBOT_OUTPUTS, outputs)
            if diff:
                raise RecordingError(f"{where}: {diff[0]} recorded {diff[1]!r}, replayed {diff[2]!r}")
            controller.slave.setReal(in_vrs, [e[n] for n in EXTERNAL] + outputs[:12])
            torque = controller.slave.getReal(torque_vrs)
            diff = check and first_difference(e, TORQUES, torque)
            if diff:
                raise RecordingError(f"{where}: {diff[0]} recorded {diff[1]!r}, replayed {diff[2]!r}")
            robot.slave.setReal(robot_torque_vrs, torque)
            robot.slave.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            controller.slave.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            outputs = robot.slave.getReal(out_vrs)
            counts["steps"] += 1
        counts["seconds"] = time.perf_counter() - started
    finally:
        robot.close()
        controller.close()
    return counts


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("recording", help="a recording of live --record")
    p.add_argument("--robot", help="the robot FMU (default: the recording's, e.g. target/fmu/FanucAM100iB.fmu)")
    p.add_argument("--controller", help="the controller FMU (default: the recording's)")
    a = p.parse_args(argv)
    if not pathlib.Path(a.recording).is_file():
        p.error(f"{a.recording} does not exist (build/live --record PATH records a session)")
    try:
        read(a.recording)
    except RecordingError as e:
        p.error(str(e))
    try:
        n = replay(a.recording, a.robot, a.controller)
    except RecordingError as e:
        sys.exit(f"live_replay: {e}")
    print(f"{a.recording}: {n['steps']} steps, {n['instantiations']} instantiations, {n['commands']} commands "
          "replayed through FMPy: every output the same to the bit")


if __name__ == "__main__":
    main()
