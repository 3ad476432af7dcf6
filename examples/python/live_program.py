"""Checks that a program played on the live pendant is the controller FMU's program, to the bit.

Play a program on the pendant with the session recorded (`build/live --record session.csv`,
"Play" in the Program box), or run one as fast as possible (`live --batch FILE.ls --record
session.csv`), then:

    .venv/bin/python examples/python/live_program.py session.csv [--robot FMU] [--controller FMU]

For each program played in the recording (its `# command` play_program line has the text, its
`# program_start` line the time t0 its move to the start ended) it runs the controller FMU
alone through FMPy with that text as `trajectory.program` and `trajectory.dwellBefore = t0`
(start time 0: the FMU's program time is then the row's time less t0, computed as the runner
computes it), stepped on the recording's own times, and compares after each step its
reference[i].angle and reference[i].speed with the external reference the runner streamed in
the next row: every row of the program's run, from the row after t0 until the program's end or
the first command that ends it (stop, disconnected, a jog, a move, another program), must be
the same to the bit. (A heartbeat lost mid-program ends it without a command: that shows as a
difference.)

When the program was played from the first step with the robot at rest at its start (`live
--batch FILE.ls`), it also replays the whole closed loop (examples/python/live_replay.py's
master) with the controller playing the program itself (reference.source = 0) instead of being
given the streamed reference: every robot output and drive torque of every row the same to
the bit.
"""
import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import live_replay  # noqa: E402
from live_replay import Fmu, RecordingError, bits, names  # noqa: E402

REFERENCE = names("reference[{}].angle", "reference[{}].speed")
STREAMED = names("reference[{}].external.angle", "reference[{}].external.speed")
# Commands after which the pendant's reference is no longer the program's.
ENDS = ("stop", "disconnected", "play_program", "move_to", "experiment", "jog")


def programs(events):
    """Each program played: {"text", "command_step", "start_step", "t0", "end_step"} (end_step:
    the last row that can still be the program's, the one a command ending it was applied
    before, or None)."""
    found, pending = [], None
    for kind, e in events:
        if kind == "command" and e["command"]["type"] == "play_program":
            pending = {"text": e["command"]["text"], "command_step": e["step"]}
        elif kind == "program_start" and pending is not None:
            pending.update(start_step=e["step"], t0=e["time"], end_step=None)
            found.append(pending)
            pending = None
        elif kind == "command" and found and found[-1]["end_step"] is None and e["command"]["type"] in ENDS \
                and e["step"] > found[-1]["start_step"]:
            found[-1]["end_step"] = e["step"]
    return found


def controller_values(program):
    return {"reference.source": 0, "trajectory.program": program["text"], "trajectory.dwellBefore": program["t0"]}


def check_reference(path, controller_fmu=None):
    """The first check (module doc), for every program in the recording at `path`; returns
    [{"t0", "rows", "duration", "lines"}] (the rows compared, the program's duration, and the
    FMU's program.line at each row's time), raises RecordingError at the first difference."""
    head, events = live_replay.read(path)
    step = float(head["step"])
    played = programs(events)
    if not played:
        raise RecordingError(f"{path}: no program was played (no '# program_start' line)")
    rows = [e for kind, e in events if kind == "row"]
    first = next(e for kind, e in events if kind == "instantiate")
    fmu = pathlib.Path(controller_fmu or head["controller"]["fmu"])
    controller = Fmu(fmu, "controller", head["controller"]["guid"])
    results = []
    payload = {k: v for k, v in first["controller"].items() if k.startswith("payload.")}
    fixed = {**payload, "control.prediction": False, "trajectory.dwellAfter": 0.0}
    try:
        ref_vrs, line_vr = controller.vrs(REFERENCE), controller.vrs(["program.line"])
        duration_vr = controller.vrs(["trajectory.duration"])
        for program in played:
            # The program's own duration, exactly: without dwells.
            controller.instantiate({**fixed, **controller_values(program), "trajectory.dwellBefore": 0.0}, 0.0)
            controller.slave.exitInitializationMode()
            duration = controller.slave.getReal(duration_vr)[0]
            controller.instantiate({**fixed, **controller_values(program)}, first["time"])
            controller.slave.exitInitializationMode()
            t0, start = program["t0"], program["start_step"]
            if rows[start]["time"] != t0:
                raise RecordingError(f"{path}: row {start} is at {rows[start]['time']!r}, the program start at {t0!r}")
            end = program["end_step"] if program["end_step"] is not None else len(rows) - 1
            compared, lines = 0, {}
            for k in range(len(rows) - 1):
                row = rows[k + 1]
                if k + 1 > end or row["time"] - t0 >= duration:
                    break
                controller.slave.doStep(currentCommunicationPoint=rows[k]["time"], communicationStepSize=step)
                if k + 1 <= start:
                    continue
                played_ref = controller.slave.getReal(ref_vrs)
                streamed = [row[n] for n in STREAMED]
                differ = np.flatnonzero(bits(played_ref) != bits(streamed))
                if differ.size:
                    j = differ[0]
                    raise RecordingError(
                        f"{path}: row {k + 1} (t = {row['time']!r} s, {row['time'] - t0!r} s into the program): "
                        f"the controller FMU playing it gives {REFERENCE[j]} = {played_ref[j]!r}, the runner "
                        f"streamed {STREAMED[j]} = {streamed[j]!r}")
                lines[row["time"]] = controller.slave.getInteger(line_vr)[0]
                compared += 1
            results.append({"t0": t0, "rows": compared, "duration": duration, "lines": lines})
    finally:
        controller.close()
    return results


def check_closed_loop(path, robot_fmu=None, controller_fmu=None):
    """The second check (module doc): the recording at `path` replayed with the controller
    playing its one program itself; live_replay.replay's counts, RecordingError at the first
    difference or when the recording is not of a program played from its first step."""
    _, events = live_replay.read(path)
    played = programs(events)
    if len(played) != 1 or played[0]["command_step"] != 0 or played[0]["start_step"] != 1:
        raise RecordingError(f"{path}: the closed loop is compared for one program played from the first step "
                             "with the robot at its start (live --batch FILE.ls --record PATH)")
    return live_replay.replay(path, robot_fmu, controller_fmu, controller_values=controller_values(played[0]))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("recording", help="a recording of live --record in which a program was played")
    p.add_argument("--robot", help="the robot FMU (default: the recording's)")
    p.add_argument("--controller", help="the controller FMU (default: the recording's)")
    a = p.parse_args(argv)
    if not pathlib.Path(a.recording).is_file():
        p.error(f"{a.recording} does not exist (build/live --record PATH records a session)")
    try:
        for r in check_reference(a.recording, a.controller):
            print(f"{a.recording}: the program from t0 = {r['t0']} s: {r['rows']} rows of its {r['duration']:.3f} s, "
                  "the streamed reference the controller FMU's (reference[i].angle, .speed) to the bit")
        _, events = live_replay.read(a.recording)
        played = programs(events)
        if len(played) == 1 and played[0]["command_step"] == 0 and played[0]["start_step"] == 1:
            n = check_closed_loop(a.recording, a.robot, a.controller)
            print(f"{a.recording}: the closed loop with the controller FMU playing the program itself: "
                  f"{n['steps']} steps, every robot output and drive torque the same to the bit")
    except RecordingError as e:
        sys.exit(f"live_program: {e}")


if __name__ == "__main__":
    main()
