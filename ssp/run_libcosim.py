"""Runs target/ssp/RobotWithController.ssp with DNV's libcosim (libcosimpy).

usage: python ssp/run_libcosim.py [SSP] [--csv PATH]

libcosimpy 0.0.6 (libcosim 0.11) loads the .ssp itself: the components, the connections and,
of each component, its first ParameterBinding (inline or a .ssv file), applied to variables of
causality parameter or input only; a binding to any other variable is skipped with a warning
("Non-input causality for variable ..."), so ssp/generate.py binds parameters only (the robot's
start pose is its parameters joint[i].initialAngle). A name the component's FMU does not have
is skipped with a warning too ("No such variable: robot:trajectory.experiment"): the system's
one .ssv, bound to both FMUs, has the robot's parameters (both FMUs have them) and each FMU's
own, so libcosim warns, twice each, of the controller's four names on the robot and of the
robot's six start angles on the controller, and applies everything else. `CosimExecution.from_ssp_file(path, step_size)` takes
the communication step in integer nanoseconds (10**6 = 1 ms); without it libcosim uses the
SSD's `com.opensimulationplatform` FixedStepAlgorithm annotation (ssp/generate.py writes it),
and with neither libcosimpy 0.0.6 crashes. This script passes the SSD's step explicitly.
docs/masters.md says what libcosim does at the start and per step.

The result has the format of ssp/run.py: one row per step, stamped with the step's end time,
the robot's recorded outputs and the controller's torques and references after the step.
libcosim counts time in integer nanoseconds, so it takes ceil(stop / step) steps; FMPy's
simulate_ssp accumulates `time += step` and may take one more.
"""
import math
import pathlib
import sys

import numpy as np
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimObserver import CosimObserver

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "examples" / "python"))
sys.path.insert(0, str(HERE))
from closed_loop import to_result  # noqa: E402
from run import DEFAULT_SSP, experiment_settings, main, recorded  # noqa: E402

NANOSECONDS = 10**9


def run(path=DEFAULT_SSP):
    """libcosim's run of the system; returns the result as ssp/run.py's run does."""
    path = str(path)
    stop, step = experiment_settings(path)
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(path, step_size=round(step * NANOSECONDS))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    robot, controller = recorded(path)
    # (slave index, its Real references, its Integer references, where each value goes in a row)
    reads = []
    for component, names in (("robot", robot), ("controller", controller)):
        index = execution.slave_index_from_instance_name(component)
        by_name = {v.name.decode(): v for v in execution.slave_variables(index)}
        integers = [n for n in names if by_name[n].type == CosimVariableType.INTEGER.value]
        reals = [n for n in names if n not in integers]
        reads.append((index, [by_name[n].reference for n in reals], [by_name[n].reference for n in integers],
                      [names.index(n) for n in reals + integers]))
    rows = []
    for k in range(1, math.ceil(stop / step - 1e-9) + 1):
        if not execution.step():
            raise RuntimeError(f"libcosim failed in the step to t = {k * step} s (its log says why)")
        values = []
        for index, reals, integers, order in reads:
            got = list(observer.last_real_values(index, reals)) + (
                list(observer.last_integer_values(index, integers)) if integers else [])
            placed = np.empty(len(order))
            placed[order] = got
            values.append(placed)
        rows.append(np.concatenate([[execution.status().current_time / NANOSECONDS], *values]))
    return to_result(np.array(rows), ["time"] + robot + controller)


if __name__ == "__main__":
    main(run=run, description=__doc__, master="libcosim")
