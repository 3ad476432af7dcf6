"""A Fanuc TP program played by the controller FMU in closed loop: build/demo --program (the
shipped weld, examples/programs/weld.ls), the SSP of ssp/generate.py --program in FMPy's
simulate_ssp and in libcosim, and the refusals.

Bounds, the issue's (docs/programs.md has the figures measured): along each 10 mm/s seam the
TCP speed within 1 % of the commanded one outside the ramps, the TCP within 0.1 mm of the
programmed line or arc, the tool frame within 0.1 deg of the reference's. The runs reach them
with a margin of about 30 (speed) and hundreds (path, orientation); a sign slip, a frame off
by a convention, a reference a step late or a robot not started at the program's start shows
as millimetres and degrees.

SSP vs the program loop: bit-identical, as tests/python/test_system.py argues for the
experiments (closed_loop.simulate(ordering="ssp") makes simulate_ssp's calls), here with the
program's text through the .ssv's String (line breaks as character references). libcosim, the
other Jacobi master, against the sequential run of build/demo: the same figures to 1e-3 of the
bounds (the controller's prediction makes both masters run the sequential loop: docs/masters.md).
"""
import math
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples" / "python"))
sys.path.insert(0, str(REPO / "ssp"))
import closed_loop  # noqa: E402
import program  # noqa: E402
import replay  # noqa: E402

WELD = REPO / "examples" / "programs" / "weld.ls"
SPEED_REL, PATH_MM, ORIENTATION_DEG = 0.01, 0.1, 0.1
SEAMS = [(9, "L"), (10, "L"), (11, "C")]
# Line 4 (J P[1]) places the robot: the program starts there, at rest (docs/programs.md).
MOVES = [(5, "J"), (6, "L"), (9, "L"), (10, "L"), (11, "C"), (14, "WAIT"), (15, "L"), (16, "J")]
SSV_NS = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"


def demo(fmu_path, controller_fmu_path, *args):
    """build/demo's Python side with the built FMUs (build/demo builds them first)."""
    return subprocess.run([sys.executable, str(REPO / "build" / "demo.py"), fmu_path, controller_fmu_path, "--",
                           *args], cwd=REPO, capture_output=True, text=True, timeout=1200)


@pytest.fixture(scope="module")
def weld_demo(fmu_path, controller_fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("weld")
    run = demo(fmu_path, controller_fmu_path, "--program", str(WELD), "--out", str(out))
    assert run.returncode == 0, run.stdout + run.stderr
    return out, run.stdout, replay.read_csv(out / "weld.csv")


def check_seams(moves):
    seams = [m for m in moves if m["line"] in dict(SEAMS)]
    assert [(m["line"], m["kind"]) for m in seams] == SEAMS
    for m in seams:
        # The reference's speed: the Jacobian on the joint speeds of the plan, central differences
        # exact to 1e-8 of the speed (crates/am100ib/src/control/motion_plan.rs).
        assert m["commanded_speed_mm_s"] == pytest.approx(10.0, rel=1e-8), m
        assert m["speed_deviation_rel"] < SPEED_REL, m
        assert m["path_deviation_mm"] < PATH_MM, m
        assert m["orientation_deg"] < ORIENTATION_DEG, m
    return seams


def test_the_weld_runs_each_seam_at_its_speed_on_its_path(weld_demo):
    out, _, result = weld_demo
    moves = program.moves(result, WELD.read_text())
    assert [(m["line"], m["kind"]) for m in moves] == MOVES
    check_seams(moves)
    # Every move holds the tool's orientation, the fast J moves too (there the tracking error).
    assert max(m["orientation_deg"] for m in moves) < ORIENTATION_DEG
    # The robot started at the program's start at rest, and ends on its end.
    for i in closed_loop.AXES:
        assert abs(result[f"tracking[{i}].error"][0]) < 1e-12
        assert abs(math.degrees(result[f"tracking[{i}].error"][-1])) < 1e-6
    assert result["time"][-1] == pytest.approx(37.0, abs=1.0)
    assert (out / "weld.png").stat().st_size > 50_000 and (out / "weld.html").stat().st_size > 300_000


def test_the_summary_prints_the_experiments_figures_and_every_move(weld_demo):
    _, stdout, result = weld_demo
    lines = stdout.splitlines()
    heading = next(k for k, line in enumerate(lines) if line.startswith("program weld "))
    assert lines[heading + 1].startswith("  max tracking error ")
    assert lines[heading + 2].startswith("  peak motor torque (N.m): J1 ")
    rows = [line.split() for line in lines[heading:] if line.startswith("    ") and line.split()[0].isdigit()]
    assert [(int(r[0]), r[1]) for r in rows] == MOVES
    moves = {m["line"]: m for m in program.moves(result, WELD.read_text())}
    for r in rows:
        m = moves[int(r[0])]
        assert float(r[2]) == pytest.approx(m["start_s"], abs=1e-3) and float(r[3]) == pytest.approx(m["end_s"], abs=1e-3)
        if r[1] in ("J", "WAIT"):
            assert r[4:8] == ["-", "-", "-", "-"]
        else:
            assert float(r[4]) == pytest.approx(m["commanded_speed_mm_s"], abs=0.05)
            assert float(r[5]) == pytest.approx(100 * m["speed_deviation_rel"], abs=1e-4)
            assert float(r[6]) == pytest.approx(100 * m["ramp_end_speed_deviation_rel"], abs=1e-4)
            assert float(r[7]) == pytest.approx(m["path_deviation_mm"], abs=1e-5)
        assert float(r[8]) == pytest.approx(m["orientation_deg"], abs=1e-5)
    assert lines[-1] == (f"  results in {weld_demo[0] / 'weld.csv'}, {weld_demo[0] / 'weld.png'}, "
                         f"{weld_demo[0] / 'weld.html'}")


def refused(run, *expected):
    text = run.stdout + run.stderr
    assert run.returncode == 1, text
    for e in expected:
        assert e in text, text
    return text


def test_refusals_name_the_file_the_line_and_what_to_do(fmu_path, controller_fmu_path, tmp_path):
    refused(demo(fmu_path, controller_fmu_path, "--program", str(tmp_path / "none.ls")),
            "build/demo: error: --program", "none.ls: no such file")
    for extra in (["--experiment", "2"], ["--all"]):
        refused(demo(fmu_path, controller_fmu_path, "--program", str(WELD), *extra),
                f"give --program FILE.ls without {extra[0]}")
    text = WELD.read_text()
    # An instruction the reader does not take (a register) on line 3, and a position out of
    # reach: the first at the set, the second when the controller plans the program.
    unsupported = tmp_path / "register.ls"
    unsupported.write_text(text.replace("   3:  PAYLOAD[1] ;", "   3:  R[1]=5 ;"))
    out = refused(demo(fmu_path, controller_fmu_path, "--program", str(unsupported), "--out", str(tmp_path)),
                  "register.ls: the controller FMU refused the program", "line 3")
    assert not (tmp_path / "register.csv").exists(), out
    far = tmp_path / "far.ls"
    far.write_text(text.replace("X =   780.000  mm,\tY =   130.000  mm,\tZ =   120.000  mm",
                                "X =  3780.000  mm,\tY =   130.000  mm,\tZ =   120.000  mm"))
    refused(demo(fmu_path, controller_fmu_path, "--program", str(far), "--out", str(tmp_path)),
            "far.ls: the controller FMU refused the program", "line 15")


@pytest.fixture(scope="module")
def weld_ssp(fmu_path, controller_fmu_path, tmp_path_factory):
    import generate
    return generate.generate(fmu_path, controller_fmu_path, tmp_path_factory.mktemp("ssp") / "weld.ssp",
                             program_path=WELD)


def test_the_ssp_carries_the_program_text_exactly(weld_ssp, weld_demo):
    import run as ssp_run
    with zipfile.ZipFile(weld_ssp) as z:
        ssv_text = z.read("resources/RobotWithController.ssv").decode()
        ssd_text = z.read("SystemStructure.ssd").decode()
    values = {p.get("name"): p[0] for p in ET.fromstring(ssv_text).iter(f"{SSV_NS}Parameter")}
    assert values[program.PROGRAM].tag == f"{SSV_NS}String"
    # Line breaks and tabs as character references: written as such, an XML parser would give
    # them back as spaces.
    assert values[program.PROGRAM].get("value") == WELD.read_text()
    assert "\t" in WELD.read_text() and "&#10;" in ssv_text and "&#9;" in ssv_text
    _, _, result = weld_demo
    for i in closed_loop.AXES:
        assert float(values[f"joint[{i}].initialAngle"].get("value")) == result[f"reference[{i}].angle"][0]
    stop, step = ssp_run.experiment_settings(weld_ssp)
    # The demo's run ends on the first step at or after the controller's trajectory.duration.
    assert step == 1e-3 and result["time"][-1] - step < stop <= result["time"][-1]
    assert '<ssd:Connector name="program.line" kind="output"><ssc:Integer/></ssd:Connector>' in ssd_text


def test_the_ssp_in_simulate_ssp_is_the_program_loop_and_holds_the_bounds(fmu_path, controller_fmu_path, weld_ssp):
    import run as ssp_run
    ssp = ssp_run.run(weld_ssp)
    loop = program.run_program(fmu_path, controller_fmu_path, WELD.read_text(), ordering="ssp")
    assert ssp.dtype.names == loop.dtype.names and len(ssp) == len(loop)
    for name in ssp.dtype.names:
        np.testing.assert_array_equal(ssp[name], loop[name], err_msg=name)
    check_seams(program.moves(ssp, WELD.read_text()))


def test_libcosim_runs_the_program_ssp_as_build_demo(weld_ssp, weld_demo):
    import run_libcosim
    _, _, sequential = weld_demo
    result = run_libcosim.run(weld_ssp)
    assert result.dtype.names == sequential.dtype.names
    got = check_seams(program.moves(result, WELD.read_text()))
    want = check_seams(program.moves(sequential, WELD.read_text()))
    for g, w in zip(got, want):
        assert abs(g["speed_deviation_rel"] - w["speed_deviation_rel"]) < 1e-3 * SPEED_REL, (g, w)
        assert abs(g["path_deviation_mm"] - w["path_deviation_mm"]) < 1e-3 * PATH_MM, (g, w)
        assert abs(g["orientation_deg"] - w["orientation_deg"]) < 1e-3 * ORIENTATION_DEG, (g, w)
