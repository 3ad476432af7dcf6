"""Runs target/ssp/RobotWithController.ssp with FMPy's fmpy.ssp.simulate_ssp.

usage: python ssp/run.py [SSP] [--csv PATH]

FMPy 0.3.32's simulate_ssp(ssp, start_time, stop_time, step_size, parameter_set, input)
reads the SSD's ParameterBindings (inline, or a .ssv in the .ssp) but does not apply them: it
applies only the `parameter_set` argument (names "component.variable"), and a name the
component's FMU does not have stops the run (KeyError). This script therefore gathers every
binding of each component into one such set, with the names the component's FMU has (as
libcosim applies a binding: the system's one .ssv, bound to both FMUs, holds the robot's
parameters, which both have, and the robot's and the controller's own ones, which only one
has); takes the stop time from the SSD's DefaultExperiment and the communication step from
its annotation, and calls simulate_ssp (which reads neither). docs/masters.md says what
simulate_ssp does at the start and per step.

simulate_ssp's rows are stamped with the time at the START of each step but hold the values
at its END; `run` returns them stamped with the end time (time + step), like
closed_loop.simulate(ordering="ssp").

FMPy 0.3.32's simulate_ssp sets Real, Integer and Boolean variables only (a String stops the
run: "Unsupported type: String"), so for the run its set_value also sets Strings: the
program's text of an SSP written by ssp/generate.py --program (the controller's
trajectory.program). Such an SSP records the program's further connectors (the robot's tool
frame and TCP velocity, the controller's TCP reference and program.line), and this script
then prints the table of its moves (examples/python/program.py).
"""
import contextlib
import argparse
import io
import pathlib
import sys
import zipfile

import numpy as np
from lxml import etree
from fmpy.ssp import simulation
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import ParameterSet, read_ssd

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "examples" / "python"))
import program  # noqa: E402
from closed_loop import AXES, to_result, ROBOT_OUTPUTS, TORQUES, REFERENCES  # noqa: E402
from generate import NAME, OSP_NS, SSV  # noqa: E402

DEFAULT_SSP = HERE.parent / "target" / "ssp" / f"{NAME}.ssp"


def variable_names(path, component):
    """The names of the variables of the FMU of `component` in the .ssp at `path`."""
    with zipfile.ZipFile(path) as ssp:
        with zipfile.ZipFile(io.BytesIO(ssp.read(component.source))) as fmu:
            root = etree.fromstring(fmu.read("modelDescription.xml"))
    return {v.get("name") for v in root.iter("ScalarVariable")}


def parameter_set(ssd, path=None):
    """The components' parameter bindings as one ParameterSet for simulate_ssp; with `path`
    (the .ssp), only the names each component's FMU has."""
    merged = ParameterSet(name="bindings")
    for component in ssd.system.elements:
        names = variable_names(path, component) if path is not None else None
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    if names is not None and p.name not in names:
                        continue
                    p.name = f"{component.name}.{p.name}"
                    merged.parameters.append(p)
    return merged


def experiment_settings(path):
    """(stop time, communication step) from the SSD's DefaultExperiment (s)."""
    with zipfile.ZipFile(path) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription", "osp": OSP_NS}
    experiment = root.find("ssd:DefaultExperiment", ns)
    algorithm = experiment.find(".//osp:FixedStepAlgorithm", ns)
    return float(experiment.get("stopTime")), float(algorithm.get("baseStepSize"))


@contextlib.contextmanager
def strings_set():
    """simulate_ssp's set_value setting String variables too, while in the block."""
    numbers = simulation.set_value

    def set_value(component, name, value):
        variable = component.variables[name]
        if variable.type == "String":
            component.fmu.setString([variable.valueReference], [value])
        else:
            numbers(component, name, value)

    simulation.set_value = set_value
    try:
        yield
    finally:
        simulation.set_value = numbers


def recorded(path):
    """(robot outputs, controller outputs) the .ssp records: those of closed_loop.simulate for an
    experiment, with the program's further ones (program.py) for a program."""
    controller = TORQUES + REFERENCES
    if is_program(path):
        return program.ROBOT_OUTPUTS, controller + program.CONTROLLER_OUTPUTS
    return ROBOT_OUTPUTS, controller


def program_text(path):
    """The program's text of an SSP of ssp/generate.py --program, or None."""
    with zipfile.ZipFile(path) as z:
        root = etree.fromstring(z.read(SSV))
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    found = root.find(f"ssv:Parameters/ssv:Parameter[@name='{program.PROGRAM}']/ssv:String", ns)
    return None if found is None else found.get("value")


def is_program(path):
    return program_text(path) is not None


def run(path=DEFAULT_SSP):
    """simulate_ssp of the system; returns the result as closed_loop.simulate does."""
    path = str(path)
    ssd = read_ssd(path)
    stop, step = experiment_settings(path)
    with strings_set():
        raw = simulate_ssp(path, start_time=0.0, stop_time=stop, step_size=step,
                           parameter_set=parameter_set(ssd, path))
    robot, controller = recorded(path)
    columns = [f"robot.{n}" for n in robot] + [f"controller.{n}" for n in controller]
    rows = np.column_stack([raw["time"] + step] + [raw[c] for c in columns])
    return to_result(rows, ["time"] + robot + controller)


def main(argv=None, run=run, description=__doc__, master="FMPy's simulate_ssp"):
    """The command line of this runner and of run_libcosim.py: run, summarise, write the CSV."""
    p = argparse.ArgumentParser(description=description.split("\n\n")[0])
    p.add_argument("ssp", metavar="SSP", nargs="?", default=str(DEFAULT_SSP),
                   help="the system to run (default target/ssp/RobotWithController.ssp)")
    p.add_argument("--csv", help="also write every recorded variable to this CSV")
    a = p.parse_args(argv)
    if not pathlib.Path(a.ssp).is_file():
        p.error(f"{a.ssp} does not exist: write it first with python ssp/generate.py ROBOT_FMU CONTROLLER_FMU "
                "(build/fmu builds the FMUs into target/fmu/)")
    if not zipfile.is_zipfile(a.ssp):
        p.error(f"{a.ssp} is not an SSP file (a zip with SystemStructure.ssd): write one with ssp/generate.py")
    result = run(a.ssp)
    last = result[-1]
    print(f"{a.ssp}: {len(result)} steps to t = {last['time']:.6f} s; final joint angles (deg): "
          + ", ".join(f"J{i} {np.degrees(last[f'joint[{i}].angle']):.6f}" for i in AXES))
    text = program_text(a.ssp)
    if text is not None:
        _, step = experiment_settings(a.ssp)
        program.print_summary(program.summary(result, text, pathlib.Path(a.ssp).stem),
                              master=f"FMU controller under {master}, {step * 1e3:g} ms step")
    if a.csv:
        np.savetxt(a.csv, result.view((np.float64, len(result.dtype.names))), delimiter=",",
                   header=",".join(result.dtype.names), comments="", fmt="%.17g")


if __name__ == "__main__":
    main()
