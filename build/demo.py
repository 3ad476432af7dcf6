"""build/demo's Python side: experiment 1 of the paper, or all eleven (--all) through Dask.

usage: python build/demo.py ROBOT_FMU [CONTROLLER_FMU] -- [--all] [experiments.py options]

Experiment 1 -> results/experiment01.csv, results/experiment01.png and a printed summary
(examples/python/experiment.py); --all -> results/experiments/ (examples/python/experiments.py:
a Dask LocalCluster of 2 workers, or --scheduler ADDRESS). With no controller FMU the
user-written Python controller drives the robot.
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "examples" / "python"))
import experiment  # noqa: E402
import experiments  # noqa: E402


def main(argv):
    if "--" not in argv:
        sys.exit(__doc__.split("\n\n")[1])
    cut = argv.index("--")
    fmus, options = argv[:cut], argv[cut + 1:]
    if not 1 <= len(fmus) <= 2:
        sys.exit(__doc__.split("\n\n")[1])
    if len(fmus) == 1:
        print("build/demo: no controller FMU from build/fmu: the user-written Python controller drives the robot",
              file=sys.stderr)
    if "--all" in options:
        options.remove("--all")
        experiments.main(fmus + ["--out", "results/experiments"] + options)
    else:
        experiment.main(fmus + ["--experiment", "1", "--out", "results"] + options)


if __name__ == "__main__":
    main(sys.argv[1:])
