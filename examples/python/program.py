"""A Fanuc TP program (.LS) in closed loop: the controller FMU plays it, the robot FMU follows.

usage: python examples/python/program.py ROBOT_FMU CONTROLLER_FMU FILE.ls [--out DIR] [--motor-loads PNG]

The program's text goes to the controller FMU's String parameter trajectory.program, which
plans it at initialization (or refuses it, naming the line: docs/programs.md); the robot starts
at rest at the program's start (the controller's reference at time 0) and the sequential master
of the experiments (closed_loop.simulate, 1 ms) runs the two FMUs for trajectory.duration
(dwells included). Writes DIR/NAME.csv (every recorded variable, SI units; NAME is the file's
name without .ls), DIR/NAME.png (the experiment figure's panels, then the TCP path in XY and XZ
with the reference, the TCP speed against the reference's, and the motor loads: drive and
loading torque of each motor in % of its drive's peak torque) and DIR/NAME.html (the 3D replay)
and prints the experiment's summary and a table of the moves (MOVE_COLUMNS): build/demo
--program FILE.ls runs it.

The figures of a move are taken over the samples where the controller's program.line is the
move's line:
- commanded TCP speed: the reference's cruise (largest reference.tcp.speed of the move);
- speed: the largest |measured - cruise| / cruise over the samples where the reference speed
  has been within CRUISE_TOLERANCE of the cruise for SETTLE (outside the ramps and the loop's
  settling after the first), the measured speed being |(tcp.vx, tcp.vy, tcp.vz)| of the robot;
  and the same over the whole cruise, settling included ("at ramp end": the 1 ms loop follows
  a ramp's end a few ms late, weld.ls's 9.4 ms ramps to 10 mm/s by 3.7 % of the speed, gone
  after 30 ms);
- path: the largest distance of the robot's tcp.x/y/z from the programmed path, the line
  through the move's first and last reference points (L) or the circle through its first,
  middle and last (C), over every sample of the move (for a move that ends in CNT, whose
  reference leaves the path in the blend, the blended part counts too);
- orientation: the largest angle of the rotation between the robot's tool frame (tcp.w/p/r)
  and the reference's (reference.tcp.w/p/r), over every sample of the move.
J moves get the orientation only: they command joint speeds, not a TCP path or speed; so do
WAITs (program.line is the WAIT's line while it runs, 0 in the dwells before and after).
"""
import argparse
import math
import pathlib
import re
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import closed_loop  # noqa: E402
import experiment  # noqa: E402
from closed_loop import AXES, INITIAL_ANGLES, REFERENCES, STEP, FmuController, simulate  # noqa: E402

PROGRAM = "trajectory.program"
LINE = "program.line"
REFERENCE_POSE = [f"reference.tcp.{c}" for c in "xyzwpr"]
REFERENCE_SPEED = "reference.tcp.speed"
# What a program run records besides the experiments' variables: the robot's tool frame and
# TCP velocity, the controller's TCP reference and the program line it runs.
ROBOT_OUTPUTS = closed_loop.ROBOT_OUTPUTS + ["tcp.w", "tcp.p", "tcp.r", "tcp.vx", "tcp.vy", "tcp.vz"]
CONTROLLER_OUTPUTS = REFERENCE_POSE + [REFERENCE_SPEED, LINE]
# The cruise of a move: the samples whose reference speed is within this of the move's
# largest (m/s). The controller holds exactly the commanded speed between the ramps, so this
# only absorbs the rounding of the speed's evaluation.
CRUISE_TOLERANCE = 1e-9
# After the ramp up, the time the loop takes to settle on the cruise (s): three time constants
# of the controller's 10 Hz PD feedback (1 / (2 pi 10 Hz) = 16 ms), as tests/physics/weld_program.rs.
SETTLE = 0.05
MOVE_COLUMNS = ["line", "kind", "start_s", "end_s", "commanded_speed_mm_s", "speed_deviation_rel",
                "ramp_end_speed_deviation_rel", "path_deviation_mm", "orientation_deg"]


class ProgramError(ValueError):
    """A program that cannot be run: unreadable, or refused by the controller FMU."""


def read_program(path):
    """The text of the program at `path`; ProgramError saying what is wrong."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise ProgramError(f"{path}: no such file (a Fanuc TP program in its ASCII form, .ls; "
                           "examples/programs/weld.ls is one)")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ProgramError(f"{path}: not a text file in UTF-8 (byte {e.start}); give the ASCII "
                           ".ls form of the program") from None
    if not text.strip():
        raise ProgramError(f"{path}: the file is empty")
    return text


def start_controller(controller_fmu, text, dwell_before=closed_loop.DWELL_BEFORE, dwell_after=closed_loop.DWELL_AFTER,
                     others=None):
    """The controller FMU initialized with the program and the `others` of its parameters (its
    warnings logged); ProgramError when it refuses the program (its own message, logged above,
    gives the line and the reason)."""
    from fmpy.fmi1 import FMICallException
    try:
        return FmuController(controller_fmu, {**(others or {}), PROGRAM: text, "trajectory.dwellBefore": dwell_before,
                                              "trajectory.dwellAfter": dwell_after}, logging_on=True)
    except FMICallException as e:
        raise ProgramError(f"the controller FMU refused the program ({str(e).rstrip('.')}): its message "
                           "above gives the line and the reason; docs/programs.md lists what is read") from None


def run_program(robot_fmu, controller_fmu, text, step=STEP, ordering="sequential"):
    """The program in closed loop from its start at rest; returns the result (closed_loop.simulate's
    columns with ROBOT_OUTPUTS and CONTROLLER_OUTPUTS)."""
    controller = start_controller(controller_fmu, text)
    try:
        return simulate(robot_fmu, controller, dict(zip(INITIAL_ANGLES, controller.start)), controller.duration,
                        step, ordering, robot_outputs=ROBOT_OUTPUTS, controller_outputs=CONTROLLER_OUTPUTS)
    finally:
        controller.close()


def move_kinds(text):
    """{line number: 'J', 'L', 'C' or 'WAIT'} of the lines of the program's /MN section that
    program.line names (its moves and waits)."""
    kinds, section = {}, None
    for raw in text.splitlines():
        line = raw.strip()
        if line.startswith("/"):
            section = line.split()[0]
            continue
        m = re.match(r"(\d+)\s*:\s*([JLC]|WAIT)\s", line + " ")
        if section == "/MN" and m:
            kinds[int(m.group(1))] = m.group(2)
    return kinds


def rotations(w, p, r):
    """Rotation matrices (n, 3, 3) of Fanuc W, P, R angles (rad): R = Rz(r) Ry(p) Rx(w)."""
    cw, sw, cp, sp, cr, sr = np.cos(w), np.sin(w), np.cos(p), np.sin(p), np.cos(r), np.sin(r)
    return np.stack([np.stack([cr * cp, cr * sp * sw - sr * cw, cr * sp * cw + sr * sw], -1),
                     np.stack([sr * cp, sr * sp * sw + cr * cw, sr * sp * cw - cr * sw], -1),
                     np.stack([-sp, cp * sw, cp * cw], -1)], -2)


def rotation_angles(a, b):
    """The angles (rad) of the rotations between the frames a and b (n, 3, 3): 2 asin(|a - b| /
    (2 sqrt 2)), |.| the Frobenius norm, exact to rounding at small angles (acos of the trace
    is not)."""
    return 2 * np.arcsin(np.minimum(1.0, np.linalg.norm(a - b, axis=(1, 2)) / (2 * math.sqrt(2))))


def line_distances(points, a, b):
    """Distances of `points` (n, 3) from the line through a and b."""
    u = (b - a) / np.linalg.norm(b - a)
    return np.linalg.norm(np.cross(points - a, u), axis=1)


def circle_distances(points, a, b, c):
    """Distances of `points` (n, 3) from the circle through a, b and c."""
    u, v = b - a, c - a
    w = np.cross(u, v)
    ww = w @ w
    if ww <= (1e-12 * (u @ u) * (v @ v)):
        raise ValueError("the three points of the arc are on one line")
    centre = a + (np.cross(w, u) * (v @ v) + np.cross(v, w) * (u @ u)) / (2 * ww)
    radius, normal = np.linalg.norm(a - centre), w / math.sqrt(ww)
    d = points - centre
    height = d @ normal
    across = np.linalg.norm(d - np.outer(height, normal), axis=1)
    return np.hypot(height, across - radius)


def runs(lines):
    """(line, first index, end index) of each run of equal nonzero program lines."""
    edges = np.flatnonzero(np.diff(lines)) + 1
    bounds = np.concatenate([[0], edges, [len(lines)]])
    return [(int(lines[i]), i, j) for i, j in zip(bounds[:-1], bounds[1:]) if lines[i] != 0]


def moves(result, text):
    """The figures of each move of the run (dicts of MOVE_COLUMNS), in the order they ran."""
    kinds = move_kinds(text)
    measured = np.column_stack([result[f"tcp.{c}"] for c in "xyz"])
    reference = np.column_stack([result[f"reference.tcp.{c}"] for c in "xyz"])
    frame = rotations(result["tcp.w"], result["tcp.p"], result["tcp.r"])
    planned = rotations(result["reference.tcp.w"], result["reference.tcp.p"], result["reference.tcp.r"])
    speed = np.linalg.norm(np.column_stack([result[f"tcp.v{c}"] for c in "xyz"]), axis=1)
    figures = []
    for line, i, j in runs(np.rint(result[LINE]).astype(int)):
        kind = kinds.get(line, "?")
        m = {"line": line, "kind": kind, "start_s": float(result["time"][i]), "end_s": float(result["time"][j - 1]),
             "commanded_speed_mm_s": math.nan, "speed_deviation_rel": math.nan,
             "ramp_end_speed_deviation_rel": math.nan, "path_deviation_mm": math.nan,
             "orientation_deg": math.degrees(float(np.max(rotation_angles(frame[i:j], planned[i:j]))))}
        if kind in "LC" and j - i >= 3:
            ref_speed = result[REFERENCE_SPEED][i:j]
            cruise = float(np.max(ref_speed))
            at_cruise = np.abs(ref_speed - cruise) <= CRUISE_TOLERANCE
            t = result["time"][i:j]
            settled = at_cruise & (t >= t[at_cruise][0] + SETTLE)
            off = np.abs(speed[i:j] - cruise) / cruise
            m["commanded_speed_mm_s"] = 1e3 * cruise
            m["speed_deviation_rel"] = float(np.max(off[settled])) if settled.any() else math.nan
            m["ramp_end_speed_deviation_rel"] = float(np.max(off[at_cruise]))
            ends = reference[i], reference[j - 1]
            distance = (line_distances(measured[i:j], *ends) if kind == "L"
                        else circle_distances(measured[i:j], ends[0], reference[(i + j) // 2], ends[1]))
            m["path_deviation_mm"] = 1e3 * float(np.max(distance))
        figures.append(m)
    return figures


def summary(result, text, name):
    """The experiment's summary of the run (experiment.summary, the program's name for the
    experiment's number, its end as the stop pose) and its moves."""
    stop = np.array([result[-1][r] for r in REFERENCES])
    s = experiment.summary(result, stop, name, "FMU")
    s["moves"] = moves(result, text)
    return s


def _cell(value, fmt):
    """`value` formatted, or "-" as wide for NaN (a figure the move does not have)."""
    return format("-", f">{fmt.split('.')[0]}") if value != value else format(value, fmt)


def print_summary(s, out=None, master="FMU controller, 1 ms step"):
    out = out or sys.stdout
    print(f"program {s['experiment']} ({master}), {s['duration_s']:.3f} s:", file=out)
    experiment.print_figures(s, out)
    print(f"  moves (speed: the reference's cruise; speed off: largest deviation from it outside the ramps, "
          f"{SETTLE * 1e3:.0f} ms after the first, and from its start; path: largest distance from the "
          "programmed line or arc; orientation: largest angle from the reference):", file=out)
    print("    line kind   from (s)     to (s)  speed (mm/s)  speed off (%)  at ramp end (%)  path off (mm)"
          "  orientation off (deg)", file=out)
    for m in s["moves"]:
        print(f"    {m['line']:>4} {m['kind']:>4} {m['start_s']:10.3f} {m['end_s']:10.3f}"
              f" {_cell(m['commanded_speed_mm_s'], '13.1f')} {_cell(100 * m['speed_deviation_rel'], '14.4f')}"
              f" {_cell(100 * m['ramp_end_speed_deviation_rel'], '16.4f')}"
              f" {_cell(m['path_deviation_mm'], '14.5f')} {_cell(m['orientation_deg'], '22.5f')}", file=out)


def peak_torques(robot_fmu):
    """The drives' peak torques (drive[i].peakTorque, N.m) of the robot FMU's defaults."""
    from fmpy import read_model_description
    start = {v.name: v.start for v in read_model_description(str(robot_fmu)).modelVariables}
    return np.array([float(start[f"drive[{i}].peakTorque"]) for i in AXES])


def draw_motor_loads(axes, result, peaks):
    """Drive (solid) and loading (dashed) torque of each motor in % of its drive's peak torque,
    main axes in axes[0] and the wrist in axes[1]."""
    t = result["time"]
    for ax, (group, joints) in zip(axes, experiment.GROUPS):
        for i in joints:
            colour = experiment.COLORS[i - 1]
            ax.plot(t, 100 * result[f"drive[{i}].torque"] / peaks[i - 1], color=colour, linewidth=1.2,
                    label=f"J{i} (peak {peaks[i - 1]:.1f} N.m)")
            ax.plot(t, 100 * result[f"motor[{i}].torque"] / peaks[i - 1], color=colour, linestyle="--", linewidth=1.0)
        ax.grid(True, alpha=0.3)
        ax.set_title(f"motor load, {group}")
        ax.set_xlabel("time (s)")
        ax.legend(fontsize="small", loc="best")
    axes[0].set_ylabel("% of the drive's peak torque\nsolid: drive, dashed: loading")


def _draw_path(ax, result, a, b):
    for prefix, style, label in (("reference.tcp.", "--", "reference"), ("tcp.", "-", "simulated")):
        ax.plot(1e3 * result[prefix + a], 1e3 * result[prefix + b], style, linewidth=1.0, label=label)
    ax.set_xlabel(f"{a} (mm)")
    ax.set_ylabel(f"{b} (mm)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.set_title(f"TCP path, {a.upper()}{b.upper()} (WORLD)")
    ax.legend(fontsize="small", loc="best")


def plot(result, path, title, peaks):
    """The figure of a program run: the experiment's PANELS, then the TCP path in XY and XZ, the
    TCP speed and its deviation from the reference, and the motor loads."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = len(experiment.PANELS)
    fig, axes = plt.subplots(rows + 3, len(experiment.GROUPS), figsize=(13, 24), constrained_layout=True)
    for row in axes[1:rows]:
        for ax, top in zip(row, axes[0]):
            ax.sharex(top)
    experiment.draw_panels(axes, result)
    _draw_path(axes[rows][0], result, "x", "y")
    _draw_path(axes[rows][1], result, "x", "z")
    t = result["time"]
    speed = np.linalg.norm(np.column_stack([result[f"tcp.v{c}"] for c in "xyz"]), axis=1)
    axes[rows + 1][0].plot(t, 1e3 * result[REFERENCE_SPEED], "--", linewidth=1.0, label="reference")
    axes[rows + 1][0].plot(t, 1e3 * speed, linewidth=1.0, label="simulated")
    axes[rows + 1][0].set_ylabel("TCP speed (mm/s)")
    axes[rows + 1][0].legend(fontsize="small", loc="best")
    axes[rows + 1][1].plot(t, 1e3 * (speed - result[REFERENCE_SPEED]), linewidth=1.0)
    axes[rows + 1][1].set_ylabel("TCP speed - reference (mm/s)")
    for ax in axes[rows + 1]:
        ax.grid(True, alpha=0.3)
        ax.set_xlabel("time (s)")
    draw_motor_loads(axes[rows + 2], result, peaks)
    fig.suptitle(title)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def plot_motor_loads(result, path, title, peaks, size=(10, 3.4), dpi=80):
    """The motor loads alone (draw_motor_loads), a small figure (docs/programs.md shows the weld's)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(experiment.GROUPS), figsize=size, constrained_layout=True)
    draw_motor_loads(axes, result, peaks)
    fig.suptitle(title)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def program(robot_fmu, controller_fmu, program_path, out=pathlib.Path("results"), quiet=False, replay_page=True,
            motor_loads=None):
    """Runs the program at `program_path`, writes out/NAME.csv, .png, (replay_page) .html and
    (motor_loads: a path) the motor loads' small figure; returns the summary dict (with its
    moves). ProgramError for a program that cannot run."""
    text = read_program(program_path)
    name = pathlib.Path(program_path).stem
    try:
        result = run_program(robot_fmu, controller_fmu, text)
    except ProgramError as e:
        raise ProgramError(f"{program_path}: {e}") from None
    out = pathlib.Path(out)
    files = [out / f"{name}.{ext}" for ext in ("csv", "png", "html")]
    title = f"Fanuc AM100iB, program {pathlib.Path(program_path).name} (FMU controller)"
    experiment.write_csv(result, files[0])
    plot(result, files[1], title, peak_torques(robot_fmu))
    page = experiment.write_replay(result, robot_fmu, files[2], title) if replay_page else None
    if motor_loads:
        plot_motor_loads(result, pathlib.Path(motor_loads), f"Motor loads along {pathlib.Path(program_path).name}",
                         peak_torques(robot_fmu))
        files.insert(2, pathlib.Path(motor_loads))
    s = summary(result, text, name)
    if not quiet:
        print_summary(s)
        print("  results in " + ", ".join(str(f) for f in files[:-1] + ([page] if page else [])))
    return s


def fail(prog, message):
    """A clear error and exit status 1 (build/demo's for bad input)."""
    print(f"{prog}: error: {message}", file=sys.stderr)
    sys.exit(1)


def main(argv=None, prog=None):
    p = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    p.add_argument("robot_fmu", metavar="ROBOT_FMU", help="the robot FMU (target/fmu/FanucAM100iB.fmu)")
    p.add_argument("controller_fmu", metavar="CONTROLLER_FMU",
                   help="the controller FMU (target/fmu/FanucAM100iBController.fmu)")
    p.add_argument("program", metavar="FILE.ls", help="the program, a Fanuc TP .ls file")
    p.add_argument("--out", default="results", help="folder of the results (default results)")
    p.add_argument("--motor-loads", metavar="PNG", help="also the motor loads alone in a small figure "
                   "(docs/programs.md shows the weld's)")
    a = p.parse_args(argv)
    prog = p.prog
    try:
        closed_loop.check_fmus(a.robot_fmu, a.controller_fmu)
    except ValueError as e:
        fail(prog, str(e))
    out = pathlib.Path(a.out)
    if out.exists() and not out.is_dir():
        fail(prog, f"--out {out} is a file; give a folder (it is made if missing)")
    try:
        program(a.robot_fmu, a.controller_fmu, a.program, out, motor_loads=a.motor_loads)
    except ProgramError as e:
        fail(prog, f"--program {e}")


if __name__ == "__main__":
    main()
