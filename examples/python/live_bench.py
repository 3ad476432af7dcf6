"""Experiment 1's closed loop as fast as possible: the live runner against FMPy's loops and libcosim.

    .venv/bin/python examples/python/live_bench.py [--repeat N]

needs the FMUs (build/fmu) and the runner (cargo build --release -p live). Each master runs
experiment 1 (2.1 s at the 1 ms communication step, 2102 steps) N times; the table gives the
fastest run's wall time, real-time factor and time per closed-loop step (the median in
brackets):
- live: `live --batch 1 --repeat N`, the runner through the FMUs' C API, every output kept;
- FMPy, the runner's master: the same calls as the runner (examples/python/live_replay.py
  replaying the batch's recording, unchecked), through FMPy's ctypes wrappers;
- FMPy, closed_loop.py: examples/python/closed_loop.py's sequential loop (the controller's
  built-in trajectory, values by name, every output recorded);
- libcosim: the SSP of experiment 1 (ssp/generate.py) with libcosim's fixed-step Jacobi
  algorithm, `simulate_until` (no Python per step, nothing recorded).
The instantiations are outside the times of live and libcosim and inside FMPy's.
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples" / "python"))
sys.path.insert(0, str(REPO / "ssp"))
LIVE = REPO / "target" / "release" / "live"
ROBOT = REPO / "target" / "fmu" / "FanucAM100iB.fmu"
CONTROLLER = REPO / "target" / "fmu" / "FanucAM100iBController.fmu"
SIMULATED = 2.102  # 2102 steps of 1 ms


def live(repeat, record):
    out = subprocess.run([str(LIVE), "--batch", "1", "--repeat", str(repeat), "--record", str(record),
                          "--robot", str(ROBOT), "--controller", str(CONTROLLER)],
                         capture_output=True, text=True, check=True).stdout
    r = json.loads(out)
    return r["wall"], r["wallMedian"]


def timed(run, repeat):
    walls = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        run()
        walls.append(time.perf_counter() - t0)
    return min(walls), statistics.median(walls)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=5, help="runs of each master (default %(default)s)")
    a = p.parse_args(argv)
    for f in (LIVE, ROBOT, CONTROLLER):
        if not f.is_file():
            sys.exit(f"live_bench: {f} is missing: build/fmu, then cargo build --release -p live")
    import closed_loop
    import live_replay
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        record = pathlib.Path(tmp) / "experiment1.csv"
        rows.append(("live --batch 1 (C API)", *live(max(a.repeat, 20), record)))
        rows.append(("FMPy, the runner's master", *timed(
            lambda: live_replay.replay(record, ROBOT, CONTROLLER, check=False), a.repeat)))
        rows.append(("FMPy, closed_loop.py sequential", *timed(
            lambda: closed_loop.run_experiment(ROBOT, 1, CONTROLLER), a.repeat)))
        try:
            import generate
            from libcosimpy.CosimExecution import CosimExecution
            from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        except ImportError as e:
            print(f"libcosim not measured: {e}")
        else:
            ssp = generate.generate(ROBOT, CONTROLLER, pathlib.Path(tmp) / "RobotWithController.ssp", no=1)
            log_output_level(CosimLogLevel.ERROR)
            walls = []
            for _ in range(a.repeat):
                execution = CosimExecution.from_ssp_file(str(ssp), step_size=10**6)
                t0 = time.perf_counter()
                assert execution.simulate_until(round(SIMULATED * 1e9)), "libcosim failed"
                walls.append(time.perf_counter() - t0)
            rows.append(("libcosim simulate_until (SSP, Jacobi)", min(walls), statistics.median(walls)))
    print(f"{'master':40} {'wall (ms)':>18} {'real-time factor':>20} {'us per step':>16}")
    for name, best, median in rows:
        print(f"{name:40} {best * 1e3:8.2f} ({median * 1e3:7.2f}) {SIMULATED / best:9.1f} ({SIMULATED / median:7.1f})"
              f" {best / 2102 * 1e6:7.2f} ({median / 2102 * 1e6:6.2f})")


if __name__ == "__main__":
    main()
