"""The default experiment of the FMU with FMPy: build/demo runs it.

usage: python build/demo.py <fmu> <results.csv>

Input: zero torque on every motor (drive[i].torque = 0 and drive[i].friction = 0
for the whole run). Holding the arm against gravity needs motor torques that depend
on the pose and on the estimated masses, so none are guessed here: with zero input
the brakes are, in effect, released and the arm falls from its initial pose under
gravity alone, slowed only by the drives' friction and rotor inertia (and by the
hard stops, should a joint pass its limit). The run writes every output to the CSV
and prints where the joints and the TCP ended up.
"""
import math
import pathlib
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.util import write_csv


def main(fmu, csv):
    md = read_model_description(fmu)
    experiment = md.defaultExperiment
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]

    columns = [("time", np.float64)] + [(name, np.float64) for name in inputs]
    signals = np.zeros(2, dtype=columns)
    signals["time"] = [experiment.startTime, experiment.stopTime]

    result = simulate_fmu(fmu, input=signals, output=outputs)

    csv = pathlib.Path(csv)
    csv.parent.mkdir(parents=True, exist_ok=True)
    write_csv(str(csv), result)

    last = result[-1]
    print(f"{md.modelName}: {len(result)} rows from t = {result['time'][0]:g} s "
          f"to t = {last['time']:g} s, zero motor torque; results in {csv}")
    joints = [f"joint[{i}].angle" for i in range(1, 7) if f"joint[{i}].angle" in outputs]
    if joints:
        print("final joint angles (deg, controller convention): "
              + ", ".join(f"J{i + 1} {math.degrees(last[n]):.3f}" for i, n in enumerate(joints)))
    tcp = [n for n in ("tcp.x", "tcp.y", "tcp.z") if n in outputs]
    if tcp:
        print("final TCP in WORLD (mm): "
              + ", ".join(f"{n[-1]} {1000 * last[n]:.3f}" for n in tcp))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__.split("\n\n")[1])
    main(sys.argv[1], sys.argv[2])
