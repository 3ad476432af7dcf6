"""The per-move figures of a program run (examples/python/program.py) on synthetic runs whose
errors are known: each figure must find the error put in, and only it (the ramps left out of
the speed, J moves without a path or speed, a dwell in no move), and the geometry under them
(Fanuc W P R, the angle between two frames, the distance from a line and from a circle)
exact to rounding. The closed-loop run of a real program is in test_program.py."""
import math
import pathlib
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples" / "python"))
import program  # noqa: E402

STEP = 1e-3
CRUISE = 0.01  # m/s, the weld's seams
RAMP = 0.05  # s


def rx(a):
    return np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])


def ry(a):
    return np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])


def rz(a):
    return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])


def test_rotations_are_fanuc_w_p_r():
    rng = np.random.default_rng(3)
    w, p, r = rng.uniform(-math.pi, math.pi, (3, 20))
    got = program.rotations(w, p, r)
    for k in range(20):
        np.testing.assert_allclose(got[k], rz(r[k]) @ ry(p[k]) @ rx(w[k]), rtol=0, atol=1e-15)


def test_rotation_angles_exact_from_small_to_half_a_turn():
    rng = np.random.default_rng(4)
    frames = program.rotations(*rng.uniform(-3, 3, (3, 6)))
    angles = np.array([1e-10, 1e-6, 1e-3, 0.5, 2.0, math.pi - 1e-3])
    axes = rng.normal(size=(6, 3))
    turned = []
    for frame, angle, axis in zip(frames, angles, axes):
        k = axis / np.linalg.norm(axis)
        skew = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        turned.append(frame @ (np.eye(3) + math.sin(angle) * skew + (1 - math.cos(angle)) * skew @ skew))
    got = program.rotation_angles(frames, np.array(turned))
    np.testing.assert_allclose(got, angles, rtol=1e-6, atol=0)


def test_distances_from_a_line_and_a_circle():
    a, b = np.array([0.7, -0.05, 0.0]), np.array([0.7, 0.05, 0.0])
    points = np.array([[0.7, 0.3, 0.0], [0.701, 0.0, 0.0], [0.7, 0.2, -0.002]])
    np.testing.assert_allclose(program.line_distances(points, a, b), [0.0, 0.001, 0.002], rtol=0, atol=1e-15)
    # The circle through three points of a circle of radius 0.04 about c, tilted.
    c, radius = np.array([0.78, 0.09, 0.1]), 0.04
    tilt = rx(0.3) @ rz(0.2)
    on = [c + radius * tilt @ np.array([math.cos(u), math.sin(u), 0.0]) for u in (-1.5, 0.1, 1.4)]
    normal = tilt @ np.array([0.0, 0.0, 1.0])
    inside = c + (radius - 0.003) * tilt @ np.array([1.0, 0.0, 0.0])
    above = c + radius * tilt @ np.array([0.0, 1.0, 0.0]) + 0.0025 * normal
    got = program.circle_distances(np.array([inside, above, c]), *on)
    np.testing.assert_allclose(got, [0.003, 0.0025, radius], rtol=0, atol=1e-15)
    with pytest.raises(ValueError, match="on one line"):
        program.circle_distances(points, a, (a + b) / 2, b)


def test_move_kinds_are_read_from_the_main_section():
    text = (REPO / "examples" / "programs" / "weld.ls").read_text()
    assert program.move_kinds(text) == {4: "J", 5: "J", 6: "L", 9: "L", 10: "L", 11: "C", 14: "WAIT", 15: "L", 16: "J"}


def profile(length):
    """Distance and speed of a move of `length` at CRUISE with linear ramps of RAMP, every STEP."""
    cruise_time = length / CRUISE - RAMP
    n = round((2 * RAMP + cruise_time) / STEP) + 1
    t = np.arange(n) * STEP
    speed = np.minimum.reduce([np.full(n, CRUISE), CRUISE * t / RAMP, CRUISE * (t[-1] - t) / RAMP])
    distance = np.concatenate([[0.0], np.cumsum((speed[1:] + speed[:-1]) / 2 * STEP)])
    return distance * length / distance[-1], speed


def synthetic_run():
    """A run of a J move (line 5), a dwell, an L seam (line 9) and a C arc (line 11), the
    simulated TCP off the reference by known errors; returns (result, the errors put in)."""
    pieces = []

    def add(line, position, speed, frame_w):
        pieces.append((np.full(len(speed), line), position, speed, frame_w))

    # J: the TCP's reference curves; the orientation is off by 0.002 deg, and its position and
    # speed by much more (a J move has neither path nor commanded speed).
    n = 300
    u = np.linspace(0, 1, n)
    add(5, np.column_stack([0.6 + 0.1 * u, -0.05 * u ** 2, 0.05 * np.sin(3 * u)]), 0.3 * np.sin(math.pi * u), 0.0)
    add(0, np.tile([0.7, -0.05, 0.0], (100, 1)), np.zeros(100), 0.0)  # a dwell
    distance, speed = profile(0.1)
    add(9, np.column_stack([np.full(len(speed), 0.7), -0.05 + distance, np.zeros(len(speed))]), speed, 0.0)
    arc, arc_speed = profile(0.04 * math.pi / 2)
    angle = arc / 0.04
    add(11, np.column_stack([0.74 + 0.04 * np.sin(angle), 0.05 + 0.04 * (1 - np.cos(angle)), np.zeros(len(angle))]),
        arc_speed, 0.0)
    lines = np.concatenate([p[0] for p in pieces])
    reference = np.concatenate([p[1] for p in pieces])
    ref_speed = np.concatenate([p[2] for p in pieces])
    names = (["time", program.LINE, program.REFERENCE_SPEED] + [f"tcp.{c}" for c in "xyzwpr"]
             + [f"tcp.v{c}" for c in "xyz"] + program.REFERENCE_POSE)
    result = np.zeros(len(lines), dtype=[(c, np.float64) for c in names])
    result["time"] = np.arange(len(lines)) * STEP
    result[program.LINE] = lines
    result[program.REFERENCE_SPEED] = ref_speed
    for k, c in enumerate("xyz"):
        result[f"reference.tcp.{c}"] = reference[:, k]
        result[f"tcp.{c}"] = reference[:, k]
    result["reference.tcp.w"], result["reference.tcp.p"] = math.pi, -math.pi / 4
    result["tcp.w"], result["tcp.p"] = math.pi, -math.pi / 4
    measured_speed = ref_speed.copy()
    seam = np.flatnonzero(lines == 9)
    arc_rows = np.flatnonzero(lines == 11)
    j_rows = np.flatnonzero(lines == 5)
    # The seam: 0.3 % too fast at one cruise sample, 2 % 10 ms into the cruise (only at the ramp's
    # end: the loop settles), 5 % at one ramp sample (not counted), 0.04 mm off the line in z in a
    # ramp (counted: the path is checked over the whole move).
    measured_speed[seam[len(seam) // 2]] *= 1.003
    measured_speed[seam[round(RAMP / STEP) + 10]] *= 1.02
    measured_speed[seam[10]] *= 1.05
    result["tcp.z"][seam[5]] += 4e-5
    # The arc: 0.5 % too slow at a cruise sample, 0.02 mm outside the circle, 0.01 mm above it.
    measured_speed[arc_rows[len(arc_rows) // 3]] *= 0.995
    k = arc_rows[len(arc_rows) // 2]
    outward = np.array([result["tcp.x"][k] - 0.74, result["tcp.y"][k] - 0.09, 0.0])
    for c, d in zip("xy", 2e-5 * outward[:2] / np.linalg.norm(outward)):
        result[f"tcp.{c}"][k] += d
    result["tcp.z"][arc_rows[-20]] += 1e-5
    # Orientation: 0.002 deg in the J move, 0.01 deg in the seam, none in the arc.
    result["tcp.w"][j_rows[100]] += math.radians(0.002)
    result["tcp.r"][seam[200]] += math.radians(0.01)
    # The J move's TCP far off its reference, in position and speed: no figure may show it.
    result["tcp.x"][j_rows] += 0.01
    measured_speed[j_rows] *= 2
    result["tcp.vy"] = measured_speed
    return result, {5: (math.nan, math.nan, math.nan, math.nan, 0.002), 9: (10.0, 0.003, 0.02, 0.04, 0.01),
                    11: (10.0, 0.005, 0.005, 0.02, 0.0)}


def test_moves_find_the_errors_put_in_and_only_them():
    result, expected = synthetic_run()
    moves = program.moves(result, (REPO / "examples" / "programs" / "weld.ls").read_text())
    assert [(m["line"], m["kind"]) for m in moves] == [(5, "J"), (9, "L"), (11, "C")]
    for m in moves:
        got = tuple(m[c] for c in ("commanded_speed_mm_s", "speed_deviation_rel", "ramp_end_speed_deviation_rel",
                                   "path_deviation_mm", "orientation_deg"))
        np.testing.assert_allclose(got, expected[m["line"]], rtol=1e-6, atol=1e-9, err_msg=f"line {m['line']}")
    assert moves[1]["start_s"] == result["time"][400] and moves[0]["end_s"] == result["time"][299]


def test_the_moves_table_prints_every_move(capsys):
    result, _ = synthetic_run()
    s = {"experiment": "weld", "duration_s": 1.0, "max_tracking_error_deg": 0.0, "final_error_deg": 0.0,
         "drive_energy_J": 1.0, "electrical_energy_J": 1.0, "friction_loss_J": 0.0, "copper_loss_J": 0.0,
         "potential_change_J": 0.0, "energy_balance_rel": 0.0, "electrical_balance_rel": 0.0,
         **{f"peak_motor_torque_J{i}_Nm": 0.0 for i in range(1, 7)},
         "moves": program.moves(result, (REPO / "examples" / "programs" / "weld.ls").read_text())}
    program.print_summary(s)
    rows = [line.split() for line in capsys.readouterr().out.splitlines() if line.startswith("    ") and
            line.split()[0].isdigit()]
    assert [r[:2] for r in rows] == [["5", "J"], ["9", "L"], ["11", "C"]]
    assert rows[0][4:8] == ["-", "-", "-", "-"] and float(rows[0][8]) == pytest.approx(0.002, abs=1e-5)
    assert [float(x) for x in rows[1][4:9]] == pytest.approx([10.0, 0.3, 2.0, 0.04, 0.01], abs=1e-4)
