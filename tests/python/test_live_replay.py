"""A recorded live session replayed offline (docs/live.md, "Recording and replay").

The runner runs in real time with `--record`; a client drives a session over the protocol (a
joint jog, P[1] recorded, another jog, the move back to P[1], a payload change, a WORLD jog);
the runner stops on SIGTERM and its recording is complete. examples/python/live_replay.py
replays it through FMPy (the same master as the runner, on the shipped FMUs) and every output
of every step is the same to the bit; a recording changed by one ulp is caught, naming the step
and the variable; the recording opens in the 3D replay page (examples/python/replay.py).

Every loop is bounded in count and time; everything talks to 127.0.0.1 only.
"""
import math
import pathlib
import signal
import sys
import time

import pytest

from test_live import Client, start_runner

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples" / "python"))
import live_replay  # noqa: E402
import replay  # noqa: E402

JOG_PERIOD = 0.04


def hold(c, message, seconds):
    """Sends `message` every 40 ms for `seconds` (hold to run), then the release."""
    for _ in range(int(seconds / JOG_PERIOD)):
        c.send(message)
        c.pump(JOG_PERIOD)
    c.send({"type": "stop"})


def at_rest(c, seconds=5):
    c.states.clear()
    c.wait(lambda: len(c.states) > 3 and not c.states[-1]["moving"] and max(map(abs, c.states[-1]["jointSpeeds"])) < 1e-3,
           seconds)


@pytest.fixture(scope="module")
def recording(fmu_path, controller_fmu_path, tmp_path_factory):
    """A session recorded by the runner, and the commands the client sent."""
    path = tmp_path_factory.mktemp("live") / "session.csv"
    p, port = start_runner(fmu_path, controller_fmu_path, "--record", path)
    try:
        c = Client(port)
        try:
            assert c.hello["role"] == "operator"
            c.send({"type": "override", "percent": 50})
            hold(c, {"type": "jog", "frame": "joint", "axis": 1, "dir": 1}, 0.4)
            at_rest(c)
            c.send({"type": "record", "index": 1})
            hold(c, {"type": "jog", "frame": "joint", "axis": 2, "dir": -1}, 0.3)
            at_rest(c)
            c.send({"type": "move_to", "index": 1})
            c.wait(lambda: c.states and c.states[-1]["moving"], 2)
            for _ in range(100):  # the heartbeat of hold-to-run, while the move runs
                c.send({"type": "heartbeat"})
                c.pump(JOG_PERIOD)
                if not c.states[-1]["moving"]:
                    break
            assert c.states[-1]["stopped"] == "done", c.states[-1]["status"]
            c.send({"type": "payload", "mass": 6.0, "com": [0.0, 0.0, 0.1]})
            c.wait(lambda: c.states and c.states[-1]["payload"]["mass"] == 6.0, 2)
            hold(c, {"type": "jog", "frame": "world", "axis": 1, "dir": 1}, 0.3)
            at_rest(c)
            assert c.states[-1]["recording"]
        finally:
            c.close()
    finally:
        p.send_signal(signal.SIGTERM)
        out, _ = p.communicate(timeout=10)
    assert p.returncode == 0, out
    assert "recorded" in out, out
    return path


def test_the_recording_holds_every_command_and_instantiation(recording):
    head, events = live_replay.read(recording)
    assert head["format"] == live_replay.FORMAT and head["step"] == 1e-3
    kinds = [k for k, _ in events]
    commands = [e["command"]["type"] for k, e in events if k == "command"]
    for kind in ("override", "jog", "stop", "record", "move_to", "heartbeat", "payload"):
        assert kind in commands, (kind, sorted(set(commands)))
    instantiations = [e for k, e in events if k == "instantiate"]
    assert len(instantiations) == 2, "the start and the payload change"
    assert instantiations[1]["robot"]["payload.mass"] == 6.0 == instantiations[1]["controller"]["payload.mass"]
    assert instantiations[1]["controller"]["control.prediction"] is False
    rows = [e for k, e in events if k == "row"]
    assert [r["step"] for r in rows] == list(range(len(rows)))
    assert kinds.count("row") > 2000, "more than 2 s of steps"
    # The payload change took effect at the step its instantiation names, at that row's time.
    at = instantiations[1]["step"]
    assert rows[at]["time"] == instantiations[1]["time"]


def test_the_recording_replays_through_fmpy_to_the_bit(recording, fmu_path, controller_fmu_path):
    n = live_replay.replay(recording, fmu_path, controller_fmu_path)
    assert n["instantiations"] == 2 and n["steps"] > 2000 and n["commands"] > 10, n


def one_ulp_more(recording, step, column, path):
    """A copy of `recording` at `path` with `column` of row `step` one ulp larger."""
    lines = recording.read_text().split("\n")
    columns = lines[0].split(",")
    k = next(i for i, line in enumerate(lines) if line.startswith(f"{step},"))
    fields = lines[k].split(",")
    j = columns.index(column)
    fields[j] = repr(math.nextafter(float(fields[j]), math.inf))
    lines[k] = ",".join(fields)
    path.write_text("\n".join(lines))
    return path


def test_a_value_changed_by_one_ulp_is_caught(recording, fmu_path, controller_fmu_path, tmp_path):
    changed = one_ulp_more(recording, 1500, "motor[2].torque", tmp_path / "changed.csv")
    with pytest.raises(live_replay.RecordingError, match=r"step 1500 .*motor\[2\]\.torque recorded"):
        live_replay.replay(changed, fmu_path, controller_fmu_path)


def test_the_recording_opens_in_the_replay_page(recording, fmu_path):
    result = replay.read_csv(recording)
    _, events = live_replay.read(recording)
    rows = [e for k, e in events if k == "row"]
    assert result.size == len(rows)
    assert list(result["joint[1].angle"]) == [r["joint[1].angle"] for r in rows]
    text = replay.page(result, replay.urdf_of(fmu_path), "a live session")
    assert '"drive[6].torque"' in text and "a live session" in text
