"""A self-contained HTML page that replays a run in 3D.

usage: python examples/python/replay.py ROBOT_FMU RESULT_CSV [--out PAGE.html] [--title TEXT]

The page shows the robot built from the box shapes of the URDF that the robot FMU ships
(resources/FanucAM100iB.urdf), moved through the run's joint angles, with the TCP path, play /
pause, playback speed, a time slider, and plots of the joint angles and drive torques whose time
cursor follows the replay (click or drag in a plot to seek). Everything is inside the one file:
the run's data, the URDF, and three.js with the viewer script (replay/dist/replay.js, bundled by
build/replay), so it opens offline in any current browser. build/demo writes one per run.
"""
import argparse
import html
import json
import pathlib
import sys
import zipfile

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
BUNDLE = REPO / "replay" / "dist" / "replay.js"
URDF_IN_FMU = "resources/FanucAM100iB.urdf"
AXES = range(1, 7)
# What the page needs of a result: time, the controller-convention joint angles and the drive
# torques; the reference is shown when present.
COLUMNS = ([f"joint[{i}].angle" for i in AXES] + [f"drive[{i}].torque" for i in AXES])

PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>
body {{ font-family: sans-serif; margin: 0; background: #fff; color: #222; }}
header {{ padding: 0.4em 1em; }}
h1 {{ font-size: 1.15em; margin: 0.2em 0; }}
main {{ display: flex; flex-wrap: wrap; gap: 0.5em; padding: 0 1em; }}
#view {{ flex: 3 1 560px; height: 560px; border: 1px solid #ccc; }}
#side {{ flex: 2 1 380px; display: flex; flex-direction: column; gap: 0.5em; }}
canvas.plot {{ width: 100%; height: 270px; border: 1px solid #ddd; cursor: crosshair; }}
#bar {{ display: flex; align-items: center; gap: 0.8em; padding: 0.5em 1em; }}
#slider {{ flex: 1; }}
#clock {{ font-family: monospace; white-space: pre; }}
p.note {{ font-size: 0.85em; color: #555; padding: 0 1em; }}
</style>
</head>
<body>
<header><h1>{title}</h1></header>
<div id="bar">
<button id="play" type="button">Play</button>
<label>speed <select id="speed"></select></label>
<input id="slider" type="range" min="0" max="0" step="1" value="0" aria-label="time">
<span id="clock"></span>
</div>
<main>
<div id="view"></div>
<div id="side">
<canvas class="plot" id="angles"></canvas>
<canvas class="plot" id="torques"></canvas>
</div>
</main>
<p class="note">Robot: the box shapes of the FMU's URDF (rough link envelopes, not the robot's
outline). Red: the TCP path. Drag to orbit, scroll to zoom; click or drag in a plot to seek.
Joint angles in the controller convention (J3 to the horizontal).</p>
<script id="replay-data" type="application/json">{data}</script>
<script>{bundle}</script>
</body>
</html>
"""


def bundle():
    """The viewer script, built by build/replay."""
    if not BUNDLE.is_file():
        sys.exit(f"replay: {BUNDLE} does not exist: run build/replay (build/demo runs it) first")
    return BUNDLE.read_text()


def urdf_of(robot_fmu):
    """The URDF the robot FMU ships; ValueError saying so for any other file."""
    try:
        with zipfile.ZipFile(robot_fmu) as z:
            return z.read(URDF_IN_FMU).decode()
    except (zipfile.BadZipFile, KeyError):
        raise ValueError(f"{robot_fmu} is not the robot FMU (no {URDF_IN_FMU} in it): give the robot FMU, "
                         "target/fmu/FanucAM100iB.fmu, then the result CSV") from None


def page(result, urdf, title):
    """The HTML text of the replay of `result` (a structured array with the COLUMNS and time)."""
    missing = [c for c in ["time"] + COLUMNS if c not in result.dtype.names]
    if missing:
        raise ValueError(f"the result has no column {missing[0]!r} (needs time, joint[i].angle, drive[i].torque)")
    for c in ["time"] + COLUMNS:
        bad = np.flatnonzero(~np.isfinite(result[c]))
        if bad.size:
            raise ValueError(f"column {c!r} has a value that is not a finite number in data row {bad[0] + 1}")
    data = {"title": title, "urdf": urdf, "time": result["time"].tolist(),
            # repr-exact floats: the page's TCP must match the run's to 1e-9 m
            "series": {c: result[c].tolist() for c in COLUMNS}}
    text = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    return PAGE.format(title=html.escape(title), data=text, bundle=bundle().replace("</script", "<\\/script"))


def write(result, robot_fmu, path, title):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(page(result, urdf_of(robot_fmu), title))
    return path


def read_csv(path):
    """A result CSV of build/demo (header line, then rows) as a structured array; ValueError
    for a file without a header and rows of numbers."""
    import warnings
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # numpy's "empty input file", said below instead
            result = np.genfromtxt(path, delimiter=",", names=True, deletechars="", dtype=np.float64)
    except (ValueError, IndexError, UnicodeDecodeError):
        result = None
    if result is None or result.dtype.names is None or result.size < 2:
        raise ValueError("not a result CSV: a header line, then at least two rows of numbers")
    return result


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog="build/demo writes results/experimentNN.html itself.")
    p.add_argument("robot_fmu", help="the robot FMU whose URDF is drawn (target/fmu/FanucAM100iB.fmu)")
    p.add_argument("result_csv", help="a result CSV of build/demo, e.g. results/experiment01.csv")
    p.add_argument("--out", help="the page to write (default: the CSV's name with .html)")
    p.add_argument("--title", help="the page's title")
    a = p.parse_args(argv)
    for f in (a.robot_fmu, a.result_csv):
        if not pathlib.Path(f).is_file():
            p.error(f"{f} does not exist (build/demo builds the FMU and writes results/experiment01.csv)")
    out = a.out or str(pathlib.Path(a.result_csv).with_suffix(".html"))
    try:
        urdf_of(a.robot_fmu)
    except ValueError as e:
        p.error(str(e))
    try:
        result = read_csv(a.result_csv)
    except ValueError as e:
        p.error(f"{a.result_csv}: {e}")
    try:
        written = write(result, a.robot_fmu, out, a.title or f"Fanuc AM100iB: {pathlib.Path(a.result_csv).stem}")
    except ValueError as e:
        p.error(f"{a.result_csv}: {e}")
    print(written)


if __name__ == "__main__":
    main()
