"""All eleven experiments of the paper in parallel through Dask: a figure per experiment and
one summary table.

usage: python examples/python/experiments.py ROBOT_FMU [CONTROLLER_FMU] [--out DIR]
           [--experiments 1,2,...] [--workers 2] [--threads] [--scheduler tcp://host:port]

By default a dask.distributed LocalCluster with 2 worker processes (one thread each: an FMU
instance is used by one thread at a time anyway); --scheduler ADDRESS runs them on an
existing distributed cluster instead. The FMUs travel to the workers as bytes and the CSV and
PNG come back as bytes, so the workers need the Python packages (tests/python/requirements.txt)
but not this repository or a shared file system. On a terminal a progress bar counts the
experiments finished (nothing is printed for it when stderr is a file or a pipe). Writes
DIR/experimentNN.csv, .png and .html (the 3D replay, made here from the CSV), DIR/summary.csv
and DIR/summary.md (default DIR: results/experiments). build/demo --all runs it.
"""
import argparse
import csv
import os
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import closed_loop  # noqa: E402
import experiment  # noqa: E402
import replay  # noqa: E402
from closed_loop import AXES  # noqa: E402


def run_one(robot_bytes, controller_bytes, no):
    """On a worker: experiment `no`; returns (summary, csv bytes, png bytes)."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        robot = tmp / "FanucAM100iB.fmu"
        robot.write_bytes(robot_bytes)
        controller = None
        if controller_bytes is not None:
            controller = tmp / "FanucAM100iBController.fmu"
            controller.write_bytes(controller_bytes)
        s = experiment.experiment(str(robot), no, controller and str(controller), tmp / "out", quiet=True,
                                  replay_page=False)
        return s, (tmp / "out" / f"experiment{no:02d}.csv").read_bytes(), (tmp / "out" / f"experiment{no:02d}.png").read_bytes()


def write_tables(summaries, out):
    """summary.csv (every column, full precision) and summary.md (rounded)."""
    cols = experiment.SUMMARY_COLUMNS
    with open(out / "summary.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(summaries)
    head = (["no", "motion + dwells (s)", "max tracking error (deg)", "final error (deg)"]
            + [f"peak J{i} (N.m)" for i in AXES]
            + ["drive energy (J)", "electrical energy (J)", "friction loss (J)", "copper loss (J)", "dPE (J)"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in summaries:
        cells = ([str(s["experiment"]), f"{s['duration_s']:.3f}", f"{s['max_tracking_error_deg']:.1e}", f"{s['final_error_deg']:.1e}"]
                 + [f"{s[f'peak_motor_torque_J{i}_Nm']:.2f}" for i in AXES]
                 + [f"{s[k]:.1f}" for k in ("drive_energy_J", "electrical_energy_J", "friction_loss_J", "copper_loss_J", "potential_change_J")])
        lines.append("| " + " | ".join(cells) + " |")
    kind = summaries[0]["controller"] if summaries else ""
    text = (f"# The paper's experiments in closed loop ({kind} controller, 1 ms communication step)\n\n"
            + "\n".join(lines) + "\n\nPeak motor torque: largest |drive[i].torque|. Energies over the whole run "
            "(dwells included): drive energy = drives.energy, electrical = drives.electricalEnergy, "
            "friction = friction.energy, copper = drives.copperLoss, dPE = change of robot.potentialEnergy.\n")
    (out / "summary.md").write_text(text)


class Progress:
    """`done/total experiments` with a bar, rewritten in place on a terminal; silent otherwise
    (a log file gets no carriage-return updates)."""

    WIDTH = 30

    def __init__(self, total, stream=sys.stderr, enabled=True):
        self.total, self.done, self.stream = total, 0, stream
        self.enabled = enabled and stream.isatty()
        self.show()

    def show(self, last=None):
        if not self.enabled:
            return
        filled = self.WIDTH * self.done // max(self.total, 1)
        note = f" (experiment {last} done)" if last is not None else ""
        self.stream.write(f"\r[{'#' * filled}{'.' * (self.WIDTH - filled)}] {self.done}/{self.total} experiments{note}")
        self.stream.flush()

    def advance(self, no):
        self.done += 1
        self.show(no)

    def close(self):
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def run_all(robot_fmu, controller_fmu=None, out="results/experiments", experiments=range(1, 12),
            scheduler=None, workers=2, processes=True, progress_bar=True):
    """Runs the experiments on Dask; writes the files; returns the summaries (by experiment)."""
    import cloudpickle
    import dask
    from dask.distributed import Client, LocalCluster, as_completed

    # Ship this code by value, so that remote workers need no copy of the repository.
    for module in (closed_loop, experiment, sys.modules[__name__]):
        cloudpickle.register_pickle_by_value(module)
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    experiments = list(experiments)
    if scheduler:
        client, cluster = Client(scheduler), None
    else:
        # forkserver rather than Dask's default spawn: a spawned worker ends with a full interpreter
        # shutdown (numpy, matplotlib, FMPy torn down module by module), which on a busy 2-core
        # machine outlasts the nanny's 4 s and ends in "Worker process still alive ..., killing";
        # a forked one exits at once.
        with dask.config.set({"distributed.worker.multiprocessing-method": "forkserver"}):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=processes,
                                   dashboard_address=None)
        client = Client(cluster)
    results = {}
    try:
        robot = client.scatter(pathlib.Path(robot_fmu).read_bytes(), broadcast=True)
        controller = client.scatter(pathlib.Path(controller_fmu).read_bytes(), broadcast=True) if controller_fmu else None
        futures = {client.submit(run_one, robot, controller, no, key=f"experiment-{no:02d}", pure=False): no
                   for no in experiments}
        progress = Progress(len(futures), enabled=progress_bar)
        for future in as_completed(futures):
            no = futures[future]
            results[no] = future.result()
            progress.advance(no)
        progress.close()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    summaries = []
    for no in experiments:
        s, csv_bytes, png_bytes = results[no]
        (out / f"experiment{no:02d}.csv").write_bytes(csv_bytes)
        (out / f"experiment{no:02d}.png").write_bytes(png_bytes)
        experiment.write_replay(replay.read_csv(out / f"experiment{no:02d}.csv"), robot_fmu,
                                out / f"experiment{no:02d}.html", experiment.title(no, s["controller"]))
        summaries.append(s)
    write_tables(summaries, out)
    return summaries


def experiment_list(text):
    """argparse type: "1-11" or "1,3,5", each an experiment of the paper."""
    try:
        if "-" in text:
            lo, hi = map(int, text.split("-"))
            nos = list(range(lo, hi + 1))
        else:
            nos = [int(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: give a range like 1-11 or a list like 1,3,5") from None
    for no in nos:
        closed_loop.experiment_number(str(no))
    if not nos:
        raise argparse.ArgumentTypeError(f"{text!r} names no experiment")
    return nos


def main(argv=None, prog=None):
    p = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    closed_loop.fmu_arguments(p)
    p.add_argument("--out", default="results/experiments", help="folder of the results (default results/experiments)")
    p.add_argument("--experiments", type=experiment_list, default="1-11", help="e.g. 1-11 (default) or 1,3,5")
    p.add_argument("--workers", type=int, default=int(os.environ.get("DASK_WORKERS", 2)),
                   help="worker processes of the local cluster (default 2, or DASK_WORKERS)")
    p.add_argument("--threads", action="store_true", help="LocalCluster of threads instead of processes")
    p.add_argument("--scheduler", help="address of an existing dask.distributed scheduler, e.g. tcp://host:8786")
    a = p.parse_args(argv)
    try:
        closed_loop.check_fmus(a.robot_fmu, a.controller_fmu)
    except ValueError as e:
        p.error(str(e))
    if a.workers < 1:
        p.error(f"--workers {a.workers}: at least 1")
    nos = a.experiments
    summaries = run_all(a.robot_fmu, a.controller_fmu, a.out, nos, a.scheduler, a.workers, not a.threads)
    print((pathlib.Path(a.out) / "summary.md").read_text())
    worst = max(s["final_error_deg"] for s in summaries)
    print(f"{len(summaries)} experiments, worst final error {worst:.1e} deg; results in {a.out}/")


if __name__ == "__main__":
    main()
