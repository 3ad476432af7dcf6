"""One of the paper's eleven experiments in closed loop: results CSV, figure, summary.

usage: python examples/python/experiment.py ROBOT_FMU [CONTROLLER_FMU] [--experiment N] [--out DIR]

With CONTROLLER_FMU the controller FMU drives the robot, otherwise the user-written
PD + feedforward controller of closed_loop.py. Writes DIR/experimentNN.csv (every recorded
variable, SI units), DIR/experimentNN.png (joint angles with the reference, tracking errors,
motor speeds, drive and loading torques, currents and voltages over time, like the paper's
Figures 7-12; main axes and wrist on separate scales) and DIR/experimentNN.html (the run
replayed in 3D, examples/python/replay.py, once build/replay has bundled the viewer; without
it the script says so and writes the rest) and prints the summary (tracking error, final
error, peak motor torque per axis, energies). build/demo runs experiment 1 with it.
"""
import argparse
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import closed_loop  # noqa: E402
from closed_loop import AXES, run_experiment  # noqa: E402

SUMMARY_COLUMNS = (["experiment", "controller", "duration_s", "max_tracking_error_deg", "final_error_deg"]
                   + [f"peak_motor_torque_J{i}_Nm" for i in AXES]
                   + ["drive_energy_J", "electrical_energy_J", "friction_loss_J", "copper_loss_J",
                      "potential_change_J", "energy_balance_rel", "electrical_balance_rel"])


def summary(result, stop, no, controller):
    """The experiment's figures as a dict (SUMMARY_COLUMNS)."""
    last, first = result[-1], result[0]
    track = max(np.max(np.abs(result[f"tracking[{i}].error"])) for i in AXES)
    final = max(abs(last[f"joint[{i}].angle"] - stop[i - 1]) for i in AXES)
    s = {"experiment": no, "controller": controller, "duration_s": float(last["time"]),
         "max_tracking_error_deg": math.degrees(track), "final_error_deg": math.degrees(final)}
    for i in AXES:
        s[f"peak_motor_torque_J{i}_Nm"] = float(np.max(np.abs(result[f"drive[{i}].torque"])))
    drive, elec = float(last["drives.energy"]), float(last["drives.electricalEnergy"])
    friction, copper = float(last["friction.energy"]), float(last["drives.copperLoss"])
    stops = float(last["stops.work"])
    dke = float(last["robot.kineticEnergy"] - first["robot.kineticEnergy"])
    dpe = float(last["robot.potentialEnergy"] - first["robot.potentialEnergy"])
    s.update(drive_energy_J=drive, electrical_energy_J=elec, friction_loss_J=friction, copper_loss_J=copper,
             potential_change_J=dpe,
             # drives.energy - friction.energy + stops.work = change of KE + PE, relative to the drive work
             energy_balance_rel=abs(drive - friction + stops - (dke + dpe)) / abs(drive),
             # electrical energy = drive work + copper loss
             electrical_balance_rel=abs(elec - (drive + copper)) / abs(elec))
    return s


def print_summary(s, out=sys.stdout):
    print(f"experiment {s['experiment']} ({s['controller']} controller, 1 ms step), {s['duration_s']:.3f} s:", file=out)
    print_figures(s, out)


def print_figures(s, out=sys.stdout):
    """The summary's lines after its heading (build/demo --program prints them too)."""
    print(f"  max tracking error {s['max_tracking_error_deg']:.2e} deg, final error {s['final_error_deg']:.2e} deg", file=out)
    print("  peak motor torque (N.m): " + ", ".join(f"J{i} {s[f'peak_motor_torque_J{i}_Nm']:.2f}" for i in AXES), file=out)
    print(f"  drive energy {s['drive_energy_J']:.1f} J, electrical energy {s['electrical_energy_J']:.1f} J, "
          f"friction loss {s['friction_loss_J']:.1f} J, copper loss {s['copper_loss_J']:.1f} J, "
          f"potential energy change {s['potential_change_J']:.1f} J", file=out)
    print(f"  energy balance off by {s['energy_balance_rel']:.1e}, electrical books by {s['electrical_balance_rel']:.1e} (relative)", file=out)


def write_csv(result, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, result.view((np.float64, len(result.dtype.names))), delimiter=",",
               header=",".join(result.dtype.names), comments="", fmt="%.17g")


# Rows of the figure: label, variable pattern, scale, and an optional second variable drawn
# dashed in the same colour (reference angle; motor loading torque next to the drive torque).
PANELS = [("joint angle (deg)\nsolid: measured, dashed: reference", "joint[{}].angle", 180 / math.pi, "reference[{}].angle"),
          ("tracking error (deg)\nreference - measured", "tracking[{}].error", 180 / math.pi, None),
          ("motor speed (rpm)", "motor[{}].speed", 60 / (2 * math.pi), None),
          ("motor torque (N.m)\nsolid: drive, dashed: loading", "drive[{}].torque", 1.0, "motor[{}].torque"),
          ("motor current (A)", "motor[{}].current", 1.0, None),
          ("motor voltage (V)", "motor[{}].voltage", 1.0, None)]
# Main axes and wrist axes in two columns, each with its own scale: the wrist's torques and
# errors are an order of magnitude below J1-J3's and would be flat lines on one axis.
GROUPS = [("J1-J3 (main axes)", (1, 2, 3)), ("J4-J6 (wrist)", (4, 5, 6))]
COLORS = ["C0", "C1", "C2", "C3", "C4", "C5"]


def plot(result, path, title):
    """The figure of a run: one row per PANELS entry, main axes left and wrist right."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(PANELS), len(GROUPS), sharex=True, figsize=(13, 15), constrained_layout=True)
    draw_panels(axes, result)
    fig.suptitle(title)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def draw_panels(axes, result):
    """The PANELS of a run into `axes` (one row per panel, one column per GROUPS entry), the
    time axis labelled under the last row."""
    t = result["time"]
    for row, (label, pattern, scale, second) in enumerate(PANELS):
        for col, (group, joints) in enumerate(GROUPS):
            ax = axes[row][col]
            for i in joints:
                ax.plot(t, scale * result[pattern.format(i)], color=COLORS[i - 1], label=f"J{i}", linewidth=1.2)
                if second and second.format(i) in result.dtype.names:
                    ax.plot(t, scale * result[second.format(i)], color=COLORS[i - 1], linestyle="--", linewidth=1.0)
            ax.grid(True, alpha=0.3)
            if col == 0:
                ax.set_ylabel(label)
            if row == 0:
                ax.set_title(group)
                ax.legend(ncol=3, fontsize="small", loc="best")
    for ax in axes[len(PANELS) - 1]:
        ax.set_xlabel("time (s)")


def title(no, kind):
    return f"Fanuc AM100iB, experiment {no} ({kind} controller)"


def write_replay(result, robot_fmu, path, page_title):
    """Writes the run's 3D replay page to `path` and returns it; without the viewer's bundle
    (build/replay) says so and returns None: the run's other results are still worth having."""
    import replay
    if not replay.BUNDLE.is_file():
        print(f"  no 3D replay page: {replay.BUNDLE} is not built (run build/replay, then "
              f"examples/python/replay.py {robot_fmu} {pathlib.Path(path).with_suffix('.csv')})")
        return None
    return replay.write(result, robot_fmu, path, page_title)


def experiment(robot_fmu, no, controller_fmu=None, out=pathlib.Path("results"), quiet=False, replay_page=True):
    """Runs experiment `no`, writes out/experimentNN.csv, .png and (replay_page) .html;
    returns the summary dict."""
    result, stop = run_experiment(robot_fmu, no, controller_fmu)
    kind = "FMU" if controller_fmu else "Python PD+feedforward"
    out = pathlib.Path(out)
    files = [out / f"experiment{no:02d}.{ext}" for ext in ("csv", "png", "html")]
    write_csv(result, files[0])
    plot(result, files[1], title(no, kind))
    page = write_replay(result, robot_fmu, files[2], title(no, kind)) if replay_page else None
    s = summary(result, stop, no, kind)
    if not quiet:
        print_summary(s)
        print("  results in " + ", ".join(str(f) for f in files[:2] + ([page] if page else [])))
    return s


def main(argv=None, prog=None):
    p = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    closed_loop.fmu_arguments(p)
    p.add_argument("--experiment", type=closed_loop.experiment_number, default=1,
                   help="the paper's experiment, 1..11 (default 1)")
    p.add_argument("--out", default="results", help="folder of the results (default results)")
    a = p.parse_args(argv)
    try:
        closed_loop.check_fmus(a.robot_fmu, a.controller_fmu)
    except ValueError as e:
        p.error(str(e))
    out = pathlib.Path(a.out)
    if out.exists() and not out.is_dir():
        p.error(f"--out {out} is a file; give a folder (it is made if missing)")
    experiment(a.robot_fmu, a.experiment, a.controller_fmu, out)


if __name__ == "__main__":
    main()
