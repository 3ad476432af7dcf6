"""One of the paper's eleven experiments in closed loop: results CSV, figure, summary.

usage: python examples/python/experiment.py ROBOT_FMU [CONTROLLER_FMU] [--experiment N] [--out DIR]

With CONTROLLER_FMU the controller FMU drives the robot, otherwise the user-written
PD + feedforward controller of closed_loop.py. Writes DIR/experimentNN.csv (every recorded
variable, SI units) and DIR/experimentNN.png (joint angles, motor speeds, motor loading
torques, motor currents and voltages over time, like the paper's Figures 7-12) and prints
the summary (tracking error, final error, peak motor torque per axis, energies).
build/demo runs experiment 1 with it.
"""
import argparse
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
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


def plot(result, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    panels = [("joint angle (deg)", "joint[{}].angle", 180 / math.pi),
              ("motor speed (rpm)", "motor[{}].speed", 60 / (2 * math.pi)),
              ("motor loading torque (N.m)", "motor[{}].torque", 1.0),
              ("motor current (A)", "motor[{}].current", 1.0),
              ("motor voltage (V)", "motor[{}].voltage", 1.0)]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(9, 12), constrained_layout=True)
    for ax, (label, pattern, scale) in zip(axes, panels):
        for i in AXES:
            ax.plot(t, scale * result[pattern.format(i)], label=f"J{i}", linewidth=1.2)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(ncol=6, fontsize="small", loc="best")
    axes[0].set_title(title)
    axes[-1].set_xlabel("time (s)")
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def experiment(robot_fmu, no, controller_fmu=None, out=pathlib.Path("results"), quiet=False):
    """Runs experiment `no`, writes out/experimentNN.csv and .png; returns the summary dict."""
    result, stop = run_experiment(robot_fmu, no, controller_fmu)
    kind = "FMU" if controller_fmu else "Python PD+feedforward"
    out = pathlib.Path(out)
    write_csv(result, out / f"experiment{no:02d}.csv")
    plot(result, out / f"experiment{no:02d}.png", f"Fanuc AM100iB, experiment {no} ({kind} controller)")
    s = summary(result, stop, no, kind)
    if not quiet:
        print_summary(s)
        print(f"  results in {out / f'experiment{no:02d}.csv'} and {out / f'experiment{no:02d}.png'}")
    return s


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("robot_fmu")
    p.add_argument("controller_fmu", nargs="?")
    p.add_argument("--experiment", type=int, default=1)
    p.add_argument("--out", default="results")
    a = p.parse_args(argv)
    experiment(a.robot_fmu, a.experiment, a.controller_fmu, pathlib.Path(a.out))


if __name__ == "__main__":
    main()
