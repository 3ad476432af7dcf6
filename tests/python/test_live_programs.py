"""Programs on the live pendant (docs/programs.md "From the pendant", docs/live.md): recorded
positions saved as a .LS program and played, the same bits as the controller FMU playing it.

- protocol, a real-time session recorded: positions recorded after jogs, save_program gives the
  .LS text (and its file in the --programs folder; an existing one kept unless overwrite, a bad
  name refused naming it), a bad program refused with its line; play_program plays the saved
  text after a move to its start, hold to run, the line running in the state, done at the end;
- the same bits: the recording's streamed reference, from the program's start to its end, is
  the controller FMU's own reference (reference[i].angle/speed) when it plays the same text
  (trajectory.program, through FMPy, examples/python/live_program.py), and the program line the
  pendant showed is the FMU's program.line at the same time; a reference changed by one ulp is
  caught; `live --batch FILE.ls` of the saved file replays as a closed loop with the controller
  playing the program itself, every robot output and torque the same to the bit;
- the page: Save program fills the text box and offers the download; Play plays it and shows
  the line running.

Every loop is bounded in count and time; everything talks to 127.0.0.1 only.
"""
import pathlib
import signal
import subprocess
import sys
import time

import pytest

from test_live import LIVE, Client, runner, start_runner  # noqa: F401 (the page's runner)
from test_live_replay import JOG_PERIOD, at_rest, hold, one_ulp_more
from test_replay import browser, headless_chromium  # noqa: F401 (the same headless chromium)

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples" / "python"))
import live_program  # noqa: E402
import live_replay  # noqa: E402


def heartbeat_until_done(c, seconds):
    """The page's heartbeat while the motion runs (hold to run), for at most `seconds`."""
    c.wait(lambda: c.states and c.states[-1]["moving"], 2)
    for _ in range(int(seconds / JOG_PERIOD)):
        c.send({"type": "heartbeat"})
        c.pump(JOG_PERIOD)
        if not c.states[-1]["moving"]:
            break


@pytest.fixture(scope="module")
def session(fmu_path, controller_fmu_path, tmp_path_factory):
    """A real-time session that records three positions, saves and plays them: the recording,
    the programs folder, the states seen and the replies."""
    tmp = tmp_path_factory.mktemp("live_programs")
    path, folder = tmp / "session.csv", tmp / "programs"
    p, port = start_runner(fmu_path, controller_fmu_path, "--record", path, "--programs", folder)
    out = {"recording": path, "folder": folder}
    try:
        c = Client(port)
        try:
            assert c.hello["role"] == "operator"
            c.send({"type": "override", "percent": 50})
            for index, (axis, dir) in enumerate([(1, 1), (2, -1), (3, 1)], start=1):
                hold(c, {"type": "jog", "frame": "joint", "axis": axis, "dir": dir}, 0.3)
                at_rest(c)
                c.send({"type": "record", "index": index})
            c.wait(lambda: c.states and c.states[-1]["recorded"][:3] == [True] * 3, 2)
            out["positions"] = c.states[-1]["positions"]
            save = {"type": "save_program", "name": "pendant1", "motion": "J", "speed": 40, "termination": "FINE",
                    "file": True, "id": 1}
            c.send(save)
            c.wait(lambda: c.programs, 3)
            out["saved"] = c.programs[-1]
            # Saved again: the file is kept unless overwrite; a bad name and a bad program refused.
            for bad in [save, {**save, "name": "1 bad"},
                        {"type": "play_program", "text": "/PROG X\n/MN\n   1:J P[1] 10% FINE ;\n   2:  R[1]=5 ;\n/POS\n/END\n"}]:
                c.errors.clear()
                c.send(bad)
                c.wait(lambda: c.errors, 3)
                out.setdefault("refusals", []).append(c.errors[0])
            c.send({**save, "overwrite": True})
            c.wait(lambda: len(c.programs) == 2, 3)
            # Played from where the robot stands (P[3]): the move to P[1], then the program.
            c.acks.clear()
            c.send({"type": "play_program", "text": out["saved"]["text"], "id": 2})
            c.wait(lambda: any(a["of"] == "play_program" for a in c.acks), 3)
            out["ack"] = next(a for a in c.acks if a["of"] == "play_program")
            c.states.clear()
            heartbeat_until_done(c, 30)
            out["states"] = list(c.states)
            at_rest(c)
        finally:
            c.close()
    finally:
        p.send_signal(signal.SIGTERM)
        text, _ = p.communicate(timeout=10)
    assert p.returncode == 0, text
    return out


def test_recorded_positions_are_saved_as_a_program_and_its_file(session):
    saved = session["saved"]
    assert saved["type"] == "program" and saved["of"] == "save_program" and saved["id"] == 1
    assert saved["name"] == "PENDANT1"
    text = saved["text"]
    assert text.startswith("/PROG  PENDANT1\n/ATTR\n") and text.endswith("/END\n")
    for n in (1, 2, 3):
        assert f"{n + 2:>4}:J P[{n}] 40% FINE ;\n" in text, text
    # The angles as recorded (deg, the state's display units), to the digits the text keeps.
    for n, q in enumerate(session["positions"][:3], start=1):
        block = text.split(f"P[{n}]{{")[1].split("};")[0]
        written = [float(block.split(f"J{i}=")[1].split("deg")[0]) for i in range(1, 7)]
        assert written == pytest.approx(q, abs=1e-9), (n, written, q)
    file = pathlib.Path(saved["file"])
    assert file == session["folder"] / "PENDANT1.ls" and file.read_text() == text


def test_a_kept_file_a_bad_name_and_a_bad_program_are_refused_naming_them(session):
    exists, name, program = session["refusals"]
    assert exists["of"] == "save_program" and "PENDANT1.ls exists" in exists["message"], exists
    assert 'save_program: name: program name "1 bad"' in name["message"], name
    assert program["of"] == "play_program", program
    assert program["message"].startswith("play_program: text: file line 4: program line 2: `R[1]=5` is not supported")


def test_the_saved_program_plays_after_a_move_to_its_start_showing_its_lines(session):
    ack = session["ack"]
    assert ack["id"] == 2 and ack["program"]["name"] == "PENDANT1" and ack["program"]["warnings"] == []
    assert ack["program"]["start"] == pytest.approx(session["positions"][0], abs=1e-9)
    states = session["states"]
    statuses = [s["status"] for s in states]
    assert any(s.startswith("program: to its start pose") for s in statuses), statuses[:5]
    lines = [s["programLine"] for s in states if s["programLine"] is not None]
    assert sorted(set(lines)) == [4, 5] and lines == sorted(lines), "line 3 places the robot, 4 and 5 move"
    assert any(s.startswith("program: line 5") for s in statuses)
    assert states[-1]["stopped"] == "done" and not states[-1]["moving"]
    assert states[-1]["joints"] == pytest.approx(session["positions"][2], abs=0.01)


def test_the_streamed_reference_is_the_controller_fmus_playing_the_text(session, controller_fmu_path):
    [r] = live_program.check_reference(session["recording"], controller_fmu_path)
    assert r["rows"] == pytest.approx(r["duration"] / 1e-3, abs=2), r
    # The line the pendant showed is the FMU's program.line at the same time.
    shown = [(s["t"], s["programLine"]) for s in session["states"] if s["t"] in r["lines"]]
    assert len(shown) > 20
    assert all(r["lines"][t] == line for t, line in shown), [(t, line, r["lines"][t]) for t, line in shown][:5]


def test_a_streamed_reference_changed_by_one_ulp_is_caught(session, controller_fmu_path, tmp_path):
    _, events = live_replay.read(session["recording"])
    start = live_program.programs(events)[0]["start_step"]
    changed = one_ulp_more(session["recording"], start + 500, "reference[2].external.speed", tmp_path / "changed.csv")
    with pytest.raises(live_replay.RecordingError, match=rf"row {start + 500} .*reference\[2\]\.speed"):
        live_program.check_reference(changed, controller_fmu_path)


def test_the_saved_file_run_as_a_batch_is_the_controller_fmu_playing_it_in_closed_loop(
        session, fmu_path, controller_fmu_path, tmp_path):
    recording = tmp_path / "batch.csv"
    run = subprocess.run([str(LIVE), "--batch", session["saved"]["file"], "--record", str(recording), "--robot",
                          str(fmu_path), "--controller", str(controller_fmu_path)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    n = live_program.check_closed_loop(recording, fmu_path, controller_fmu_path)
    [r] = live_program.check_reference(recording, controller_fmu_path)
    assert n["steps"] > r["rows"] > 1000, (n, r)


def test_the_page_saves_and_plays_a_program(runner, browser):  # noqa: F811
    browser.get(f"http://127.0.0.1:{runner}/")
    deadline = time.time() + 60
    while not browser.execute_script("return !!(window.live && window.live.last && window.live.role)"):
        assert time.time() < deadline, "the pendant did not start within 60 s"
        time.sleep(0.2)
    # No frames and no plots: on this machine they starve the page's heartbeat (test_live.no_frames).
    browser.execute_script("window.live.view && (window.live.view.renderer.render = () => {}); "
                           "window.live.redrawPlots = () => {}")
    js = browser.execute_script
    # A position where the robot stands, another after a jog.
    js("document.getElementById('pIndex').value = '1'; document.getElementById('record').click()")
    js("window.live.press(1, 1)")
    time.sleep(0.5)
    js("window.live.release()")
    time.sleep(1.0)
    js("document.getElementById('pIndex').value = '2'; document.getElementById('record').click()")
    time.sleep(0.3)
    js("document.getElementById('progFile').checked = false; document.getElementById('saveProgram').click()")
    deadline = time.time() + 5
    while not js("return !!window.live.program"):
        assert time.time() < deadline, js("return window.live.errors")
        time.sleep(0.1)
    text = js("return document.getElementById('programText').value")
    assert text.startswith("/PROG  PENDANT1") and "J P[2] 20% FINE" in text, text
    assert js("return document.getElementById('download').download") == "PENDANT1.ls"
    # Played while the page sends its heartbeat, not polled meanwhile (a script run in the page
    # holds up its heartbeat): the lines it showed are kept in window.live.linesShown. On this
    # loaded machine the page's heartbeat (every 40 ms) is now and then more than 100 ms late
    # (measured: gaps of 105 ms to 1.4 s between the heartbeats the runner got; a page's move
    # stops then too: the hold-to-run stop, as it should): Play again, at most 5 times.
    for attempt in range(5):
        js("document.getElementById('playProgram').click()")
        time.sleep(6.0)
        if js("return window.live.last.stopped") == "done":
            break
    shown = js("return window.live.linesShown")
    assert js("return window.live.last.stopped") == "done", js("return window.live.last.status")
    assert "line 4: J P[2] 20% FINE ;" in (shown or []), (shown, attempt, js("return [window.live.errors, window.live.acks, window.live.last.status]"))
    assert js("return document.getElementById('programInfo').textContent").startswith("PENDANT1: ")
