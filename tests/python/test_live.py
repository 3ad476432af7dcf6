"""The live pendant (build/live, docs/live.md): the runner as a process on 127.0.0.1, its
WebSocket protocol from a plain client, and the page in headless chromium (Selenium, as the
replay test).

- protocol: the first client is the operator, a second one is view-only and told so (its
  commands refused); bad messages (not JSON, unknown type, out of range, a flood) get an error
  naming what was wrong and change nothing; the state comes at >= 60 Hz;
- J1+ held at 10 % for 1 s (the page's messages from a plain client) moves J1 by 10 % of its
  maximum speed times the hold; release stops it;
- every acknowledged press and release yields one command to drive torque latency in the
  runner's figures (a held jog's repeats none), each between 0 and 100 ms, and
  `live --bench-commands` counts and measures its presses and releases;
- the page: loads with no console error as the operator; its J1+ button moves J1 and its
  release stops it; closing the page while a jog is held stops the robot within
  100 ms of its last command (the heartbeat); the key-to-screen latency is printed; without
  WebGL the page says so in place of the 3D view and the rest works.

Every loop here is bounded in count and time; everything talks to 127.0.0.1 only.
"""
import json
import pathlib
import socket
import subprocess
import time

import pytest

from test_replay import browser, headless_chromium  # noqa: F401 (the same headless chromium)

REPO = pathlib.Path(__file__).resolve().parents[2]
LIVE = REPO / "target" / "release" / "live"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_runner(fmu_path, controller_fmu_path, *args):
    """The runner on a free port of 127.0.0.1 with `args`, started: (process, port)."""
    assert LIVE.is_file(), f"{LIVE} is missing: cargo build --release -p live (build/test builds it)"
    port = free_port()
    p = subprocess.Popen([str(LIVE), "--port", str(port), "--robot", str(fmu_path),
                          "--controller", str(controller_fmu_path), *map(str, args)],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = p.stdout.readline()
    assert "http://127.0.0.1:" in line, f"the runner did not start: {line!r}"
    return p, port


@pytest.fixture(scope="module")
def runner(fmu_path, controller_fmu_path):
    p, port = start_runner(fmu_path, controller_fmu_path)
    yield port
    p.terminate()
    p.wait(timeout=10)


class Client:
    def __init__(self, port):
        import websocket

        self.ws = websocket.create_connection(f"ws://127.0.0.1:{port}/ws", timeout=5)
        self.ws.settimeout(0.01)
        self.hello = None
        self.states, self.acks, self.errors, self.programs = [], [], [], []
        self.wait(lambda: self.hello is not None, 5)

    def pump(self, seconds):
        import websocket

        end = time.monotonic() + seconds
        for _ in range(100000):
            if time.monotonic() >= end:
                return
            try:
                m = json.loads(self.ws.recv())
            except websocket.WebSocketTimeoutException:
                continue
            {"hello": lambda m: setattr(self, "hello", m), "state": self.states.append,
             "ack": self.acks.append, "error": self.errors.append, "program": self.programs.append}[m["type"]](m)

    def wait(self, condition, seconds):
        end = time.monotonic() + seconds
        while not condition() and time.monotonic() < end:
            self.pump(0.02)
        assert condition(), "timed out"

    def send(self, message):
        self.ws.send(message if isinstance(message, str) else json.dumps(message))

    def close(self):
        self.ws.close()


def test_one_operator_a_second_client_views_and_the_state_rate(runner):
    a = Client(runner)
    b = Client(runner)
    try:
        assert a.hello["role"] == "operator"
        assert b.hello["role"] == "viewer" and "view only" in b.hello["message"]
        b.send({"type": "jog", "frame": "joint", "axis": 1, "dir": 1})
        b.wait(lambda: b.errors, 2)
        assert "view only" in b.errors[0]["message"]
        a.states.clear()
        a.pump(1.0)
        span = a.states[-1]["wall"] - a.states[0]["wall"]
        rate = (len(a.states) - 1) / span
        print(f"state messages: {rate:.1f} per second")
        assert rate >= 60, rate
        assert not a.states[-1]["moving"], "the viewer's jog moved the robot"
    finally:
        a.close()
        b.close()


def test_bad_messages_are_refused_and_change_nothing(runner):
    c = Client(runner)
    try:
        assert c.hello["role"] == "operator"
        c.send({"type": "override", "percent": 30})
        c.wait(lambda: c.acks, 2)
        for bad, needle in [("jog J1 please", "not JSON"), ('{"type": "fly"}', 'unknown message type "fly"'),
                            ('{"type": "override", "percent": 150}', "percent = 150 is outside 1..100"),
                            ('{"type": "jog", "frame": "joint", "axis": 7, "dir": 1}', "axis = 7"),
                            ('{"type": "experiment", "number": 0}', "number = 0")]:
            c.errors.clear()
            c.send(bad)
            c.wait(lambda: c.errors, 2)
            assert needle in c.errors[0]["message"], (bad, c.errors[0])
        # A flood: 400 messages at once; the runner says so once and keeps running.
        c.errors.clear()
        for _ in range(400):
            c.send({"type": "override", "percent": 30})
        c.wait(lambda: any("flood" in e["message"] for e in c.errors), 3)
        c.states.clear()
        c.wait(lambda: len(c.states) > 10, 3)
        assert c.states[-1]["override"] == 30 and not c.states[-1]["moving"]
    finally:
        c.close()


def test_j1_held_at_10_percent_for_1_s_over_the_protocol_moves_a_tenth_of_its_speed(runner):
    """The page's messages from a plain client, timed by Python's clock (the page's own timing
    in headless chromium is starved by its software WebGL: see no_frames)."""
    c = Client(runner)
    try:
        assert c.hello["role"] == "operator"
        c.send({"type": "override", "percent": 10})
        c.pump(0.3)
        j0 = c.states[-1]["joints"][0]
        v_max = c.hello["axes"]["maxSpeed"][0]
        t0 = time.monotonic()
        for _ in range(25):
            c.send({"type": "jog", "frame": "joint", "axis": 1, "dir": 1})
            c.pump(0.04)
        c.send({"type": "stop"})
        held = time.monotonic() - t0
        c.pump(0.8)
        last = c.states[-1]
        moved = last["joints"][0] - j0
        expected = 0.1 * v_max * held
        print(f"J1 held {held:.3f} s: moved {moved:.3f} deg, expected {expected:.3f} deg")
        # Python's clock and the loop's differ by the transit and a step at each end.
        assert abs(moved - expected) < 0.1 * v_max * 0.03, (moved, expected)
        assert not last["moving"] and last["stopped"] == "released", last["status"]
    finally:
        c.close()


def test_every_press_and_release_yields_a_command_to_drive_torque_latency(runner):
    """The runner's figures count one latency (its read to the end of the first step whose
    drive torque it changed) for each acknowledged press and release, none for a held jog's
    repeats; each is a real duration, within the heartbeat's 100 ms (not a speed assertion:
    docs/live.md gives the benchmark)."""
    c = Client(runner)
    try:
        assert c.hello["role"] == "operator"
        c.send({"type": "override", "percent": 10})
        c.wait(lambda: c.states and not c.states[-1]["moving"], 3)
        c.pump(0.1)
        before = c.states[-1]["runner"]
        presses = 6
        for k in range(presses):
            jog = {"type": "jog", "frame": "joint", "axis": 1, "dir": 1 if k % 2 == 0 else -1}
            c.acks.clear()
            c.send(jog)
            c.pump(0.04)
            c.send(jog)
            c.wait(lambda: c.states[-1]["moving"], 2)
            c.send({"type": "stop"})
            c.wait(lambda: [a["of"] for a in c.acks] == ["jog", "jog", "stop"] and not c.states[-1]["moving"], 3)
        c.pump(0.2)
        after = c.states[-1]["runner"]
        print(f"command to drive torque over {after['commands'] - before['commands']} commands: p50 "
              f"{after['commandP50']} us, p95 {after['commandP95']} us, max {after['commandMax']:.0f} us (the runner's "
              f"{after['commands']} so far)")
        assert after["commands"] - before["commands"] == 2 * presses, (before, after)
        assert (after["commandsUnchanged"], after["commandsDropped"]) == (before["commandsUnchanged"],
                                                                            before["commandsDropped"])
        assert 0 < after["commandP50"] <= after["commandP95"] <= after["commandMax"] + 1 < 100_000, after
    finally:
        c.close()


def test_the_command_bench_measures_every_press_and_release(fmu_path, controller_fmu_path):
    """`live --bench-commands N` (docs/live.md, Figures): its own runner and a WebSocket client
    pressing J1 N times; its JSON counts 2 N commands, each measured."""
    out = subprocess.run([str(LIVE), "--bench-commands", "3", "--robot", str(fmu_path),
                          "--controller", str(controller_fmu_path)], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    b = json.loads(out.stdout)
    print(b)
    assert (b["presses"], b["commands"], b["commandsUnchanged"], b["commandsDropped"]) == (3, 6, 0, 0), b
    assert 0 < b["commandP50"] <= b["commandP95"] <= b["commandMax"] + 1 < 100_000, b
    assert 0 < b["roundTripP50"] <= b["roundTripMax"], b


@pytest.fixture(scope="module")
def page(runner, browser):  # noqa: F811
    browser.get(f"http://127.0.0.1:{runner}/")
    deadline = time.time() + 60
    while not browser.execute_script("return !!(window.live && window.live.last && window.live.role)"):
        if time.time() > deadline:
            pytest.fail("the pendant did not start within 60 s; console: " + repr(browser.get_log("browser")))
        time.sleep(0.2)
    return browser


def no_frames(page):
    """Headless chromium draws WebGL in software, hundreds of ms a frame on this machine, on the
    thread that sends the heartbeat: a starved page loses its jog (safely). The timed tests
    draw no frames; the page loads and draws in test_page_loads...."""
    page.execute_script("window.live.view.renderer.render = () => {}")


def live(page, expression):
    return page.execute_script(f"return window.live.{expression}")


def test_page_loads_as_the_operator_without_console_errors(page):
    errors = [e for e in page.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert not errors, errors
    assert live(page, "role") == "operator"


def test_the_page_jogs_j1_and_its_release_stops_it(page):
    no_frames(page)
    j0 = live(page, "last.joints[0]")
    page.execute_script("window.live.press(1, 1)")
    time.sleep(1.0)
    page.execute_script("window.live.release()")
    time.sleep(0.8)
    assert live(page, "last.joints[0]") > j0 + 1.0
    assert not live(page, "last.moving")
    assert live(page, "last.stopped") in ("released", "heartbeat")


def test_key_to_screen_latency(page):
    """Key press to the jog handed to the WebSocket, to the first state message that shows a
    changed drive torque and to the first that shows motion (the benchmark figures of
    docs/live.md; printed, not asserted)."""
    torque, motion, sent = [], [], []
    for _ in range(15):
        page.execute_script("window.live.marks = []; window.live.press(1, 1)")
        time.sleep(0.12)
        page.execute_script("window.live.release()")
        time.sleep(0.3)
        m = live(page, "marks[0]")
        if "firstTorque" in m:
            torque.append(m["firstTorque"] - m["keyDown"])
        if "firstMotion" in m:
            motion.append(m["firstMotion"] - m["keyDown"])
        sent.append(m["sent"] - m["keyDown"])
    q = lambda v, p: sorted(v)[min(len(v) - 1, int(p * len(v)))]  # noqa: E731
    r = live(page, "last.runner")
    print(f"key to the jog handed to the WebSocket: p50 {q(sent, 0.5):.2f} ms, max {max(sent):.2f} ms; the runner's "
          f"command to drive torque: p50 {r['commandP50']} us, p95 {r['commandP95']} us ({r['commands']} commands)")
    print(f"key to the first state with a changed drive torque: p50 {q(torque, 0.5):.1f} ms, p95 {q(torque, 0.95):.1f} ms; "
          f"to the first state showing motion: p50 {q(motion, 0.5):.1f} ms, p95 {q(motion, 0.95):.1f} ms")
    assert len(motion) == 15


def test_closing_the_page_stops_the_robot_within_100_ms_of_its_last_command(page, runner):
    viewer = Client(runner)
    try:
        page.execute_script("const o = document.getElementById('override'); o.value = 30;"
                            "o.dispatchEvent(new Event('input')); window.live.press(2, 1)")
        viewer.wait(lambda: viewer.states and viewer.states[-1]["moving"], 3)
        viewer.pump(0.3)
        page.get("about:blank")
        viewer.wait(lambda: viewer.states and not viewer.states[-1]["moving"], 3)
        last = viewer.states[-1]
        assert last["stopped"] in ("released", "heartbeat"), last["status"]
        assert last["stopBegan"] - last["lastCommand"] <= 0.1 + 0.002, last
    finally:
        viewer.close()


def test_without_webgl_the_page_says_so_and_the_pendant_still_works(runner):
    """A browser or machine without WebGL: the 3D view's pane says why it is empty, and the
    rest of the pendant (connection, readouts) works; the page's constructor no longer dies
    with the renderer."""
    driver = headless_chromium("--disable-webgl", "--disable-3d-apis")
    try:
        driver.get(f"http://127.0.0.1:{runner}/")
        deadline = time.time() + 30
        while not driver.execute_script("return !!(window.live && window.live.last)"):
            assert time.time() < deadline, "no state within 30 s without WebGL"
            time.sleep(0.2)
        text = driver.execute_script("return document.getElementById('view').textContent")
        assert "No 3D view" in text and "WebGL" in text, text
        assert driver.execute_script("return window.live.view") is None
        readout = driver.execute_script("return document.getElementById('jointRow').textContent")
        assert "J1" in readout and "J6" in readout, readout
    finally:
        driver.quit()
