"""Writes the robot-and-controller system as an SSP 1.0 file (target/ssp/RobotWithController.ssp).

usage: python ssp/generate.py ROBOT_FMU CONTROLLER_FMU [--experiment N | --program FILE.ls]
           [--variant NAME|PATH] [--out PATH]

The .ssp is a zip of:
- SystemStructure.ssd: the system `RobotWithController` with two components,
  `robot` (resources/FanucAM100iB.fmu) and `controller` (resources/FanucAM100iBController.fmu);
  connections controller.drive[i].torque -> robot.drive[i].torque and
  robot.joint[i].angle / robot.joint[i].speed -> controller.joint[i].angle / speed;
  the robot's recorded outputs as further connectors (simulate_ssp records connectors only);
  each component's one ParameterBinding, to the same file resources/RobotWithController.ssv;
  a DefaultExperiment (0 to the trajectory's duration) whose annotation gives the
  communication step (1 ms; SSP 1.0 has no element for it) in the Open Simulation
  Platform's vocabulary (`com.opensimulationplatform`, `osp:FixedStepAlgorithm
  baseStepSize` in s), which libcosim reads as its fixed-step algorithm.
- resources/RobotWithController.ssv: the system's one parameter set (SSP ParameterValues),
  parameters only (which every master applies), bound to both FMUs:
  1. the variant's robot parameters (--variant: a name of ssp/variants/, floor by default,
     or the path of a .ssv of one's own): the robot FMU's physics and the controller FMU's
     model of it, under the same names in both FMUs (the controller declares the robot's
     parameter table as the robot does), so both get the same values from one place;
  2. the robot's start pose, its parameters joint[i].initialAngle = the experiment's start pose;
  3. the controller's trajectory.experiment, override and dwells.
  With --program FILE.ls, the program instead of an experiment: 2. is the program's start (the
  controller's reference at time 0 once it has planned the program), 3. the controller's String
  parameter trajectory.program (the file's text, its line breaks and tabs as character
  references, which every XML parser gives back) and the dwells; the stop time is the
  controller's trajectory.duration for it, the robot records its tool frame and TCP velocity
  too and the controller its TCP reference and program.line (examples/python/program.py), and
  a program the controller refuses writes no .ssp (its message names the line).
  Each FMU takes the names it has: libcosim applies a component's first binding only, so
  everything a component needs is in that one binding, and skips the names the FMU does not
  have with a warning (the robot has no trajectory.*, the controller no joint[i].initialAngle);
  ssp/run.py gives FMPy the same (docs/masters.md has both masters' rules).
- resources/: both FMUs, copied.

Run it with ssp/run.py (fmpy.ssp.simulate_ssp) or ssp/run_libcosim.py (libcosim); their
docstrings and docs/masters.md say what each master does with each part.
"""
import argparse
import pathlib
import shutil
import sys
import zipfile
from xml.sax.saxutils import quoteattr

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "examples" / "python"))
import closed_loop  # noqa: E402
import program  # noqa: E402
sys.path.insert(0, str(HERE.parent))
from tools.identify.ssv import check_dimensions, read_parameter_set, ssv_text  # noqa: E402
from closed_loop import (ANGLES, DWELL_AFTER, DWELL_BEFORE, INITIAL_ANGLES, ROBOT_OUTPUTS,  # noqa: E402
                         SPEEDS, STEP, TORQUES, FmuController, experiment_poses)

NAME = "RobotWithController"
# The one parameter set, bound to both components.
SSV = f"resources/{NAME}.ssv"
VARIANTS = HERE / "variants"
DEFAULT_VARIANT = "floor"
# The Open Simulation Platform's SSD annotations (libcosim): the communication step. libcosim
# reads the XML with fixed prefixes ("ssd:", "ssc:", "ssv:", "osp:"), so they are kept as
# written here, and "osp" is declared on the root (an attribute on osp:Algorithm would be
# read as an algorithm).
OSP_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"
OSP_ANNOTATION_TYPE = "com.opensimulationplatform"


def controller_parameters(no, override=1.0, dwell_before=DWELL_BEFORE, dwell_after=DWELL_AFTER):
    return {"trajectory.experiment": int(no), "trajectory.override": override,
            "trajectory.dwellBefore": dwell_before, "trajectory.dwellAfter": dwell_after}


def _connectors(inputs, outputs, integers=()):
    """The connectors, Reals but for the `integers`."""
    def kind(n):
        return "Integer" if n in integers else "Real"
    lines = ["      <ssd:Connectors>"]
    lines += [f'        <ssd:Connector name={quoteattr(n)} kind="input"><ssc:{kind(n)}/></ssd:Connector>' for n in inputs]
    lines += [f'        <ssd:Connector name={quoteattr(n)} kind="output"><ssc:{kind(n)}/></ssd:Connector>' for n in outputs]
    return lines + ["      </ssd:Connectors>"]


def _binding():
    """A component's one ParameterBinding: the system's parameter set."""
    return _binding_text().split("\n")


def _binding_text():
    return "\n".join(["      <ssd:ParameterBindings>", f"        <ssd:ParameterBinding source={quoteattr(SSV)}/>",
                      "      </ssd:ParameterBindings>"])


def variant_path(variant=DEFAULT_VARIANT):
    """The .ssv of `variant`: a name of ssp/variants/ (without .ssv) or a path."""
    path = pathlib.Path(variant)
    if path.suffix == ".ssv" or path.parent != pathlib.Path("."):
        return path
    return VARIANTS / f"{variant}.ssv"


def variant_names():
    """The variants shipped in ssp/variants/."""
    return sorted(p.stem for p in VARIANTS.glob("*.ssv"))


def read_variant(variant=DEFAULT_VARIANT):
    """(name, {parameter: value}, {parameter: base-unit exponents}) of a variant's .ssv (Reals and
    Integers, in file order; a Real given with a unit converted to SI and its unit's exponents in
    the third dict, tools/identify/ssv.py). Raises ValueError saying what to do when there is no
    such file or it is not a ParameterSet."""
    path = variant_path(variant)
    if not path.is_file():
        raise ValueError(f"variant {variant}: no {path}; the shipped variants are {', '.join(variant_names())} "
                         "(ssp/variants/), or give the path of a .ssv file")
    return read_parameter_set(path, integers=True)


def parameters(no, variant=DEFAULT_VARIANT, override=1.0, dwell_before=DWELL_BEFORE, dwell_after=DWELL_AFTER):
    """(set name, {name: value}) of the system's parameter set: the variant's robot parameters
    (for both FMUs), the robot's start pose, the controller's settings."""
    name, values, _ = read_variant(variant)
    start, _ = experiment_poses(no)
    own = {**dict(zip(INITIAL_ANGLES, map(float, start))),
           **controller_parameters(no, override, dwell_before, dwell_after)}
    clash = sorted(set(values) & set(own))
    if clash:
        raise ValueError(f"variant {variant} sets {', '.join(clash)}, which ssp/generate.py sets from the experiment")
    return f"{name}.experiment{no}", {**values, **own}


def check_variant(robot_fmu, controller_fmu, variant=DEFAULT_VARIANT):
    """Raises ValueError, naming it, for a name of the variant that is not a parameter of both
    FMUs (the robot's parameter table): each master would skip it on one FMU or on both without a
    word, or with a warning among twenty (docs/masters.md); and for a value given in a unit of
    another dimension than the parameter's (deg for a length, say)."""
    from fmpy import read_model_description
    _, values, dimensions = read_variant(variant)
    shared = None
    for path in (robot_fmu, controller_fmu):
        names = {v.name for v in read_model_description(str(path)).modelVariables if v.causality == "parameter"}
        shared = names if shared is None else shared & names
    unknown = [n for n in values if n not in shared]
    if unknown:
        raise ValueError(f"{variant_path(variant)}: {', '.join(unknown)} is not a parameter of both the robot FMU and "
                         "the controller FMU; a variant sets the robot's parameters (the FMUs' documentation lists "
                         "them, e.g. payload.mass, gravity.z, drive[2].viscous)")
    check_dimensions(read_model_description(str(robot_fmu)), dimensions, variant_path(variant))


def ssd(subject, stop_time, step=STEP, variant=DEFAULT_VARIANT, programmed=False):
    """The text of SystemStructure.ssd for `subject` (an experiment number, or a program's file
    name when `programmed`: then with the program's further connectors)."""
    robot_outputs, controller_outputs = ROBOT_OUTPUTS, TORQUES + [f"reference[{i}].angle" for i in range(1, 7)]
    if programmed:
        robot_outputs, controller_outputs = program.ROBOT_OUTPUTS, controller_outputs + program.CONTROLLER_OUTPUTS
    what = f"program {subject}" if programmed else f"experiment {subject} of the paper"
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"',
             '    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"',
             '    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"',
             f'    xmlns:osp="{OSP_NS}"',
             f'    version="1.0" name="{NAME}" generationTool="ssp/generate.py">',
             f'  <ssd:System name="{NAME}" description={quoteattr(f"Fanuc AM100iB robot FMU driven by its computed-torque controller FMU, {what}, variant {variant_path(variant).stem}")}>',
             "  <ssd:Elements>",
             '    <ssd:Component name="controller" type="application/x-fmu-sharedlibrary" source="resources/FanucAM100iBController.fmu">']
    lines += _connectors(ANGLES + SPEEDS, controller_outputs, integers=[program.LINE])
    lines += _binding()
    lines += ["    </ssd:Component>",
              '    <ssd:Component name="robot" type="application/x-fmu-sharedlibrary" source="resources/FanucAM100iB.fmu">']
    lines += _connectors(TORQUES, robot_outputs)
    lines += _binding()
    lines += ["    </ssd:Component>", "  </ssd:Elements>", "  <ssd:Connections>"]
    for n in TORQUES:
        lines.append(f'    <ssd:Connection startElement="controller" startConnector="{n}" endElement="robot" endConnector="{n}"/>')
    for n in ANGLES + SPEEDS:
        lines.append(f'    <ssd:Connection startElement="robot" startConnector="{n}" endElement="controller" endConnector="{n}"/>')
    lines += ["  </ssd:Connections>", "  </ssd:System>",
              f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop_time!r}">',
              "    <ssd:Annotations>",
              f'      <ssc:Annotation type="{OSP_ANNOTATION_TYPE}">',
              f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step!r}"/></osp:Algorithm>',
              "      </ssc:Annotation>", "    </ssd:Annotations>", "  </ssd:DefaultExperiment>",
              "</ssd:SystemStructureDescription>", ""]
    return "\n".join(lines)


def trajectory_duration(controller_fmu, parameters):
    """trajectory.duration of the controller FMU for these parameters (a calculated parameter)."""
    c = FmuController(str(controller_fmu), parameters)
    c.close()
    return c.duration


def program_parameters(controller_fmu, program_path, variant=DEFAULT_VARIANT, dwell_before=DWELL_BEFORE,
                       dwell_after=DWELL_AFTER):
    """(set name, {name: value}, stop time) of the system's parameter set for a program: the
    variant's robot parameters, the robot's start pose (the controller's reference at time 0
    for this program and variant), the program's text and the dwells; the stop time is the
    controller's trajectory.duration. ProgramError when the program cannot run."""
    name, values, _ = read_variant(variant)
    own = {program.PROGRAM: program.read_program(program_path), "trajectory.dwellBefore": dwell_before,
           "trajectory.dwellAfter": dwell_after}
    clash = sorted(set(values) & (set(own) | set(INITIAL_ANGLES)))
    if clash:
        raise ValueError(f"variant {variant} sets {', '.join(clash)}, which ssp/generate.py sets from the program")
    try:
        controller = program.start_controller(str(controller_fmu), own[program.PROGRAM], dwell_before, dwell_after,
                                              others=values)
    except program.ProgramError as e:
        raise program.ProgramError(f"{program_path}: {e}") from None
    controller.close()
    start = dict(zip(INITIAL_ANGLES, map(float, controller.start)))
    return f"{name}.{pathlib.Path(program_path).stem}", {**values, **start, **own}, controller.duration


def generate(robot_fmu, controller_fmu, out, no=1, step=STEP, override=1.0,
             dwell_before=DWELL_BEFORE, dwell_after=DWELL_AFTER, variant=DEFAULT_VARIANT, program_path=None):
    """Writes the .ssp of experiment `no`, or of the program at `program_path`; returns its path."""
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    check_variant(robot_fmu, controller_fmu, variant)
    if program_path is not None:
        set_name, values, stop = program_parameters(controller_fmu, program_path, variant, dwell_before, dwell_after)
        structure = ssd(pathlib.Path(program_path).name, stop, step, variant, programmed=True)
    else:
        set_name, values = parameters(no, variant, override, dwell_before, dwell_after)
        # The controller's view of the set: the variant's robot parameters (the joint speed limits
        # set the trajectory's duration) and its own.
        stop = trajectory_duration(controller_fmu, {n: v for n, v in values.items() if n not in INITIAL_ANGLES})
        structure = ssd(no, stop, step, variant)
    tmp = out.with_suffix(".ssp.tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", structure)
        z.writestr(SSV, ssv_text(values, set_name))
        z.write(robot_fmu, "resources/FanucAM100iB.fmu")
        z.write(controller_fmu, "resources/FanucAM100iBController.fmu")
    shutil.move(tmp, out)
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog="Then run it: python ssp/run.py [SSP]. build/fmu builds both FMUs.")
    p.add_argument("robot_fmu", metavar="ROBOT_FMU", help="the robot FMU (target/fmu/FanucAM100iB.fmu)")
    p.add_argument("controller_fmu", metavar="CONTROLLER_FMU",
                   help="the controller FMU (target/fmu/FanucAM100iBController.fmu)")
    p.add_argument("--experiment", type=closed_loop.experiment_number,
                   help="the paper's experiment, 1..11 (default 1)")
    p.add_argument("--program", metavar="FILE.ls",
                   help="a Fanuc TP program (.ls) for the controller FMU to play instead of an experiment")
    p.add_argument("--variant", default=DEFAULT_VARIANT,
                   help=f"the robot's parameter set for both FMUs: a name of ssp/variants/ "
                        f"({', '.join(variant_names())}; default {DEFAULT_VARIANT}) or the path of a .ssv")
    p.add_argument("--out", default=str(HERE.parent / "target" / "ssp" / f"{NAME}.ssp"),
                   help="the .ssp to write (default target/ssp/RobotWithController.ssp)")
    a = p.parse_args(argv)
    if a.program is not None and a.experiment is not None:
        program.fail(p.prog, "--program and --experiment: give one (a program or one of the paper's experiments)")
    try:
        closed_loop.check_fmus(a.robot_fmu, a.controller_fmu)
        check_variant(a.robot_fmu, a.controller_fmu, a.variant)
    except ValueError as e:
        p.error(str(e))
    from fmpy.fmi1 import FMICallException
    try:
        print(generate(a.robot_fmu, a.controller_fmu, a.out, a.experiment or 1, variant=a.variant,
                       program_path=a.program))
    except program.ProgramError as e:
        program.fail(p.prog, f"--program {e}")
    except FMICallException as e:
        # The FMU has logged why (above); the call that failed says where.
        p.error(f"the controller FMU refused the parameter set of variant {a.variant} ({str(e).rstrip('.')}); its message above says "
                "which value and why")


if __name__ == "__main__":
    main()
