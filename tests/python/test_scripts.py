"""The example scripts as a user calls them: --help works, and a wrong call ends with exit code 2
and a message that names the problem and says what to do (no traceback). The progress bar of
build/demo --all counts experiments on a terminal and writes nothing to a file."""
import io
import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples" / "python"))
import experiments  # noqa: E402


def call(*args):
    return subprocess.run([sys.executable, *map(str, args)], cwd=REPO, capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("script", ["examples/python/closed_loop.py", "examples/python/experiment.py",
                                    "examples/python/experiments.py", "examples/python/replay.py",
                                    "examples/python/live_replay.py", "examples/python/live_bench.py",
                                    "ssp/generate.py", "ssp/run.py"])
def test_every_script_has_help(script):
    r = call(script, "--help")
    assert r.returncode == 0 and r.stdout.startswith("usage:"), (r.stdout, r.stderr)


def test_demo_help_shows_its_own_options():
    r = call("build/demo.py", "FMU", "--", "--help")
    assert r.returncode == 0
    assert r.stdout.startswith("usage: build/demo") and "--all" in r.stdout and "ROBOT_FMU" not in r.stdout


def refused(r, *words):
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    assert "Traceback" not in r.stderr, r.stderr
    for w in words:
        assert w in r.stderr, (w, r.stderr)


def test_closed_loop_without_arguments_says_what_it_needs():
    refused(call("examples/python/closed_loop.py"), "ROBOT_FMU")


def test_an_experiment_outside_the_paper_is_refused(fmu_path):
    refused(call("examples/python/experiment.py", fmu_path, "--experiment", "12"), "experiment 12", "1 to 11")
    refused(call("examples/python/experiments.py", fmu_path, "--experiments", "1-12"), "experiment 12")


def test_fmus_in_the_wrong_order_are_refused(fmu_path, controller_fmu_path):
    r = call("examples/python/experiment.py", controller_fmu_path, fmu_path)
    refused(r, "FanucAM100iBController FMU, not FanucAM100iB", "robot FMU first")


def test_a_replay_of_what_is_not_a_recording_says_how_to_make_one(tmp_path):
    refused(call("examples/python/live_replay.py", tmp_path / "missing.csv"), "does not exist", "--record")
    result = tmp_path / "result.csv"
    result.write_text("time,joint[1].angle\n0,0\n")
    refused(call("examples/python/live_replay.py", result), "not a live recording", "live --record")


def test_ssp_run_before_generate_says_to_generate(tmp_path):
    refused(call("ssp/run.py", tmp_path / "missing.ssp"), "does not exist", "ssp/generate.py")


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_progress_counts_experiments_on_a_terminal_and_is_silent_in_a_file():
    tty = Terminal()
    bar = experiments.Progress(3, stream=tty)
    for no in (4, 2, 9):
        bar.advance(no)
    bar.close()
    shown = tty.getvalue()
    assert "0/3 experiments" in shown and "3/3 experiments (experiment 9 done)" in shown and shown.endswith("\n")
    log = io.StringIO()
    bar = experiments.Progress(3, stream=log)
    bar.advance(1)
    bar.close()
    assert log.getvalue() == ""
