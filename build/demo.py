"""build/demo's Python side (build/demo builds the FMUs and passes their paths before `--`).

usage: build/demo [--experiment N] [--out DIR]
       build/demo --all [--experiments LIST] [--workers N] [--scheduler ADDRESS] [--out DIR]
       build/demo --program FILE.ls [--out DIR]

Experiment N (default 1) of the paper -> results/experimentNN.csv, .png, .html (the 3D replay)
and a printed summary (examples/python/experiment.py); --all -> all eleven in parallel through
Dask into results/experiments/ (examples/python/experiments.py: a LocalCluster of 2 worker
processes, or --scheduler ADDRESS); --program FILE.ls -> the Fanuc TP program played by the
controller FMU, results/NAME.csv, .png, .html and the summary with a table of the moves
(examples/python/program.py). With no controller FMU the user-written Python controller
drives the robot (not a program: that needs the controller FMU). Bad input is refused with
exit status 1 (--program) or 2 (argparse's usage errors).
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "examples" / "python"))
import closed_loop  # noqa: E402
import experiment  # noqa: E402
import experiments  # noqa: E402
import program  # noqa: E402


def parser():
    p = argparse.ArgumentParser(
        prog="build/demo", description="Builds the FMUs and runs the paper's experiments in closed loop with FMPy.",
        epilog="Results: results/experimentNN.csv (every variable, SI), .png (figure), .html (3D replay: open it "
               "in a browser); with --all in results/experiments/ with summary.csv and summary.md; with --program "
               "FILE.ls results/NAME.csv, .png, .html (NAME: the file's name without .ls). A program that cannot "
               "run (no such file, refused by the controller FMU: its message names the line) and --program with "
               "--experiment or --all exit with status 1.")
    p.add_argument("--all", action="store_true", help="all eleven experiments in parallel through Dask")
    p.add_argument("--experiment", type=closed_loop.experiment_number,
                   help="the experiment to run without --all, 1..11 (default 1)")
    p.add_argument("--program", metavar="FILE.ls",
                   help="a Fanuc TP program (.ls) played by the controller FMU in closed loop instead of an "
                        "experiment (docs/programs.md says what is read)")
    p.add_argument("--experiments", type=experiments.experiment_list, help="with --all: e.g. 1-11 (default) or 1,3,5")
    p.add_argument("--workers", type=int, help="with --all: worker processes of the local cluster (default 2)")
    p.add_argument("--scheduler", help="with --all: address of an existing Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--out", help="folder of the results (default results, with --all results/experiments)")
    return p


def main(argv):
    if "--" not in argv or not 1 <= argv.index("--") <= 2:
        sys.exit("build/demo.py is run by build/demo: build/demo.py ROBOT_FMU [CONTROLLER_FMU] -- [options]")
    cut = argv.index("--")
    fmus, a = argv[:cut], parser().parse_args(argv[cut + 1:])
    if a.program is not None:
        given = [f"--{n}" for n in ("experiment", "experiments", "workers", "scheduler") if getattr(a, n) is not None]
        if a.all or given:
            program.fail("build/demo", f"--program runs a program, not the experiments: "
                         f"give --program FILE.ls without {', '.join((['--all'] if a.all else []) + given)}")
        if len(fmus) == 1:
            program.fail("build/demo", "--program needs the controller FMU, which build/fmu did not build")
        program.main(fmus + [a.program, "--out", a.out or "results"], prog="build/demo")
        return
    if not a.all:
        given = [f"--{n}" for n in ("experiments", "workers", "scheduler") if getattr(a, n) is not None]
        if given:
            parser().error(f"{', '.join(given)} only go with --all")
    if len(fmus) == 1:
        print("build/demo: no controller FMU from build/fmu: the user-written Python controller drives the robot",
              file=sys.stderr)
    if a.all:
        options = ["--out", a.out or "results/experiments"]
        if a.experiments:
            options += ["--experiments", ",".join(map(str, a.experiments))]
        if a.workers is not None:
            options += ["--workers", str(a.workers)]
        if a.scheduler:
            options += ["--scheduler", a.scheduler]
        experiments.main(fmus + options, prog="build/demo --all")
    else:
        experiment.main(fmus + ["--experiment", str(a.experiment or 1), "--out", a.out or "results"], prog="build/demo")


if __name__ == "__main__":
    main(sys.argv[1:])
