"""The identification tool (tools/identify, docs/identification.md).

- The numpy regressor equals the Rust one (crates/am100ib/src/robot/regressor.rs, through the reference
  file its tests write), its link part equals Pinocchio's computeJointTorqueRegressor on the
  URDF the FMU ships, and Y p equals the FMU's own dynamics: the driving torques given to the
  robot FMU equal Y(q, v, a) p at the accelerations it outputs.
- The proof on synthetic data, with short runs (15 s logs), on two generic hidden robots of
  tools/identify/synthetic.py (centres of mass off the arm's plane, products of inertia, a
  payload off the flange axis) at 0.03 and 0.05 A of current noise, and on the planar one at
  0.02 A: every target of tools/identify/proof.py met (the set loads in both FMUs, validation
  error within 1.2x the unconstrained fit's, the FMU's torques on waypoints neither log used
  within 2 %, tracking better than with the defaults); from the exact log both fits recover
  the hidden robot to 1e-6; for the planar robot also the previous checks of the noisy fit
  (friction within 5 %, base parameters within 1 % or 3 standard deviations).
- A set an FMU refuses is not written (exit code 3, the FMU's message); the load check names
  the parameter.
- Messy logs: jitter is resampled, gaps are refused naming the rows, J4 and J6 wraps are
  unwrapped, saturated rows and rows past a limit are left out and counted.
- The tool's errors name the column and what to do.
"""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from helpers import AXES, close, get, initialize, joint, new_slave

REPO_ROOT = __import__("pathlib").Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO_ROOT))
from tools.identify import __main__ as tool  # noqa: E402
from tools.identify import proof  # noqa: E402
from tools.identify import regressor as R  # noqa: E402
from tools.identify.log import LogError, read_log  # noqa: E402
from tools.identify.solve import consistency  # noqa: E402

pin = pytest.importorskip("pinocchio")
REFERENCE = REPO_ROOT / "tests" / "data" / "regressor_reference.json"
SEED = 20261219


@pytest.fixture(scope="module")
def reference():
    return json.loads(REFERENCE.read_text())


@pytest.fixture(scope="module")
def robot(start):
    return R.Robot.from_parameters(start)


def rel(got, want):
    return float(np.max(np.abs(np.asarray(got) - want)) / np.max(np.abs(want)))


def test_numpy_regressor_and_base_parameters_equal_the_rust_ones(reference, robot, start):
    worst = 0.0
    for s in reference["states"]:
        y = R.regressor(robot, s["q"], s["v"], s["a"])[0]
        worst = max(worst, rel(y, np.array(s["y"])))
    assert worst < 1e-12
    np.testing.assert_allclose(R.standard_parameters(start), reference["p"], rtol=1e-13, atol=1e-15)
    base = R.BaseParameters.of_robot(robot, tool.joint_limits(start))
    assert list(base.independent) == reference["independent"]
    assert rel(base.beta, np.array(reference["beta"])) < 1e-9
    print(f"\nnumpy vs Rust regressor: {worst:.1e}; {len(base)} base parameters")


def test_link_regressor_equals_pinocchios(reference, robot, urdf_text, start):
    model = pin.buildModelFromXML(urdf_text)
    model.gravity.linear = np.array([start[f"gravity.{a}"] for a in "xyz"])
    data = model.createData()
    rng = np.random.default_rng(SEED)
    states = [(np.array(s["q"]), np.array(s["v"]), np.array(s["a"]), np.array(s["y"])) for s in reference["states"]]
    states += [(rng.uniform(-3, 3, 6), rng.uniform(-3, 3, 6), rng.uniform(-20, 20, 6), None) for _ in range(20)]
    worst_rust = worst_numpy = 0.0
    for q, v, a, y_rust in states:
        want = pin.computeJointTorqueRegressor(model, data, q, v, a).copy()
        got = R.link_regressor(robot, q, v, a)[0]
        worst_numpy = max(worst_numpy, rel(got, want))
        if y_rust is not None:
            # The Rust motor-torque regressor's link columns times the gear ratios.
            worst_rust = max(worst_rust, rel(y_rust[:, :R.FIRST_DRIVE_PARAMETER] * robot.ratio[:, None], want))
        # Pinocchio's own parameters through its regressor give its RNEA (the columns' meaning).
        params = np.concatenate([model.inertias[j].toDynamicParameters() for j in range(1, 7)])
        assert rel(want @ params, pin.rnea(model, data, q, v, a)) < 1e-12
        # ... and they are ours: link frames = joint frames, payload-free default.
        np.testing.assert_allclose(params, R.standard_parameters(start)[:R.FIRST_DRIVE_PARAMETER], rtol=1e-12,
                                   atol=1e-14)
    print(f"\nagainst Pinocchio: numpy {worst_numpy:.1e}, Rust {worst_rust:.1e}")
    assert worst_numpy < 1e-9 and worst_rust < 1e-9


PAYLOAD = {"payload.mass": 4.0, "payload.com.x": 0.02, "payload.com.y": -0.01, "payload.com.z": 0.08,
           "payload.inertia.xx": 0.01, "payload.inertia.yy": 0.012, "payload.inertia.zz": 0.008,
           "payload.inertia.xy": 0.001, "payload.inertia.xz": -0.0005, "payload.inertia.yz": 0.0007}


@pytest.mark.parametrize("case", ["default", "payload"])
def test_y_times_p_is_the_fmus_driving_torque(case, robot, start, unzipped, model_description, vr):
    extra = PAYLOAD if case == "payload" else {}
    p = R.standard_parameters(start | extra)
    rng = np.random.default_rng(SEED + 1)
    lo = np.array([start[joint(i, "lowerLimit")] for i in AXES])
    hi = np.array([start[joint(i, "upperLimit")] for i in AXES])
    vmax = np.array([start[joint(i, "maxSpeed")] for i in AXES])
    worst = 0.0
    for _ in range(10):
        j, jd = rng.uniform(lo, hi), rng.uniform(-vmax, vmax)
        torque = rng.uniform(-1, 1, 6) * np.array([8.0, 8.0, 8.0, 1.5, 1.5, 1.5])
        slave = new_slave(unzipped, model_description, instance_name="identify")
        try:
            reals = {joint(i, "initialAngle"): j[i - 1] for i in AXES} | {joint(i, "initialSpeed"): jd[i - 1] for i in AXES}
            reals |= {f"drive[{i}].torque": torque[i - 1] for i in AXES} | extra
            initialize(slave, vr, reals=reals, booleans={"hardStops.enabled": False})
            acc = np.array(list(get(slave, vr, [joint(i, "acceleration") for i in AXES]).values()))
        finally:
            close(slave)
        y = R.regressor(robot, R.physical(j), R.physical(jd), R.physical(acc))[0]
        worst = max(worst, rel(y @ p, torque))
    print(f"\n{case}: Y p against the FMU's driving torques: {worst:.1e}")
    assert worst < 1e-9


@pytest.mark.parametrize("kind, seed, noise", [("generic", 1, 0.03), ("generic", 2, 0.05), ("planar", 1, 0.02)])
def test_a_hidden_robot_is_recovered_from_its_logs(kind, seed, noise, fmu_path, controller_fmu_path, tmp_path):
    p = proof.prove(fmu_path, controller_fmu_path, tmp_path, duration=15.0, seed=seed, current_noise=noise, kind=kind)
    print("\n" + proof.markdown([p]))
    exact, noisy = p["exact"], p["noisy"]
    assert exact["unconstrained"].max() < 1e-6 and exact["relative"].max() < 1e-6 and exact["friction"].max() < 1e-6
    if kind == "planar":
        assert len(exact["relative"]) == 31, "acting base parameters of the planar hidden robot"
        assert exact["torque"].max() < 1e-9
        assert noisy["friction"].max() < 0.05
        well = noisy["std"] < 1 / 300
        assert np.all(noisy["relative"][well] < 0.01), [n for n, w, r in zip(noisy["names"], well, noisy["relative"])
                                                         if w and r >= 0.01]
        assert np.all(noisy["relative"] < 3 * noisy["std"] + 0.01)
    else:
        assert len(exact["relative"]) == 52, "every base parameter acts in a generic robot"
    assert all(p["targets"].values()), p["targets"]
    # The targets' figures, checked here as well as there: each of these can fail.
    assert np.all(p["validation_ratio"] <= proof.VALIDATION_RATIO)
    assert p["fmu_identified"].max() < 0.02
    assert p["fmu_default"].max() > 0.05, "the defaults are not the hidden robot: this check can fail"
    assert np.all(p["tracking"]["identified"] < 0.5 * p["tracking"]["default"]), p["tracking"]
    result = p["noisy_result"]
    eig, rotors = consistency(result.fit.p)
    assert np.all(eig > 0) and np.all(rotors >= 0)
    if kind == "planar":
        return
    # The same log in degrees and N.m (current times Kt) gives the same parameters.
    values = tool.fmu_start_values(fmu_path)
    log = read_log(p["paths"]["fit"], [values[f"motor[{i}].torqueConstant"] for i in AXES])
    header = "time_s," + ",".join(f"J{i}_deg" for i in AXES) + "," + ",".join(f"tau{i}_Nm" for i in AXES)
    converted = tmp_path / "fit_deg.csv"
    np.savetxt(converted, np.column_stack([log.time, np.degrees(log.angle), log.torque]), delimiter=",",
               header=header, comments="", fmt="%.17g")
    again = tool.run(converted, fmu_path, tmp_path / "deg", figure=False, controller=controller_fmu_path)
    assert rel(again.ident.base_values, result.ident.base_values) < 1e-9
    assert rel(again.fit.base_values, result.fit.base_values) < 1e-6
    assert (result.out / "validation.png").stat().st_size > 10_000
    report = (result.out / "report.md").read_text()
    assert "## Validation" in report and "link[1].Izz + " in report and "Constraints active" in report


def test_a_set_an_fmu_refuses_is_not_written(fmu_path, controller_fmu_path, tmp_path, monkeypatch):
    from tools.identify.load import refusals

    values = tool.fmu_start_values(fmu_path)
    bad = {"link[3].inertia.xx": -0.5, "link[2].mass": 20.0}
    refused = refusals(bad, [fmu_path, controller_fmu_path])
    assert [r[1] for r in refused] == ["fmi2SetReal", "fmi2SetReal"], refused
    assert all("link[3].inertia.xx" in " ".join(r[2]) for r in refused), refused
    # A triangle inequality broken is refused at the end of initialization, not by fmi2SetReal.
    broken = {"link[4].inertia.zz": 10 * values["link[4].inertia.xx"] + 1.0}
    assert [r[1] for r in refusals(broken, [fmu_path])] == ["fmi2ExitInitializationMode"]
    assert refusals({"link[2].mass": 20.0}, [fmu_path, controller_fmu_path]) == []
    # The tool with a set that the robot FMU refuses (as the previous two-stage fit wrote one):
    # nothing written, exit code 3, the FMU's message.
    log = _sine_log(tmp_path, values)
    monkeypatch.setattr(tool.report, "fmu_parameters", lambda p: {"link[3].inertia.xx": -0.5})
    with pytest.raises(tool.Refused, match=r"NOT written.*fmi2SetReal.*link\[3\]\.inertia\.xx"):
        tool.run(log, fmu_path, tmp_path / "out", figure=False, controller=controller_fmu_path)
    assert not (tmp_path / "out").exists()
    code = tool.main([str(log), "--fmu", str(fmu_path), "--controller", str(controller_fmu_path), "--out",
                      str(tmp_path / "out")])
    assert code == 3 and not (tmp_path / "out").exists()


def _sine_log(tmp_path, values, n=4000, step=1e-3, name="sine.csv"):
    """A log of angles along slow sines with the prior model's torques (no noise)."""
    from tools.identify.log import write_log

    t = np.arange(n) * step
    f = np.array([0.3, 0.4, 0.5, 0.7, 0.6, 0.8])
    amp = np.array([0.8, 0.4, 0.4, 1.0, 0.8, 1.5])
    q = amp * np.sin(2 * np.pi * f * t[:, None])
    v = amp * 2 * np.pi * f * np.cos(2 * np.pi * f * t[:, None])
    a = -amp * (2 * np.pi * f) ** 2 * np.sin(2 * np.pi * f * t[:, None])
    robot = R.Robot.from_parameters(values)
    tau = R.regressor(robot, R.physical(q), R.physical(v), R.physical(a)) @ R.standard_parameters(values)
    path = tmp_path / name
    write_log(path, t, q, torque=tau, speed=v, acceleration=a)
    return path


def test_messy_logs_are_resampled_unwrapped_and_left_out_or_refused(tmp_path, start):
    from tools.identify.log import SATURATED, left_out, prepare

    header = "time_s," + ",".join(f"J{i}_rad" for i in AXES) + "," + ",".join(f"tau{i}_Nm" for i in AXES) + "\n"
    rng = np.random.default_rng(SEED)
    t = np.arange(2000) * 1e-3
    truth = lambda t: np.column_stack([np.sin(2 * np.pi * 0.5 * t + k) for k in range(6)])  # noqa: E731
    # Jitter of up to 0.2 ms: resampled onto the 1 ms grid, the angles as they were there.
    jittered = t + np.concatenate([[0.0], rng.uniform(-2e-4, 2e-4, len(t) - 2), [0.0]])
    angle = truth(jittered)
    torque = np.tile(np.arange(len(t))[:, None], (1, 6)) * 1e-3
    path = tmp_path / "jitter.csv"
    np.savetxt(path, np.column_stack([jittered, angle, torque]), delimiter=",", header=header.strip(), comments="")
    log = read_log(path)
    assert len(log.time) == len(t) and np.allclose(log.time, t, atol=1e-12)
    # Linear interpolation's error bound: (longest step)^2 / 8 times the largest second derivative.
    bound = np.max(np.diff(jittered)) ** 2 / 8 * (2 * np.pi * 0.5) ** 2
    assert np.max(np.abs(log.angle - truth(t))) <= bound, bound
    # Each torque is the row's whose interval holds the new time (zero-order hold).
    row = np.searchsorted(jittered, t, side="right") - 1
    np.testing.assert_array_equal(log.torque, torque[row])
    assert any("resampled" in n for n in log.notes), log.notes
    # A gap of missing rows is refused, naming the rows.
    gap = np.delete(np.column_stack([t, truth(t), torque]), [700, 701, 702, 1500], axis=0)
    np.savetxt(path, gap, delimiter=",", header=header.strip(), comments="")
    with pytest.raises(LogError, match=r"2 gap\(s\) .* rows 701-702 \(4 ms\), 1498-1499 \(2 ms\).*split the log"):
        read_log(path)
    # J4 and J6 wrapped to (-180, 180] deg: unwrapped; J1 is not touched.
    turning = np.column_stack([0.1 * np.ones_like(t), 0 * t, 0 * t, 2.0 + 3.0 * t, 0 * t, -1.0 - 4.0 * t])
    wrapped = np.angle(np.exp(1j * turning))
    np.savetxt(path, np.column_stack([t, np.degrees(wrapped), torque]), delimiter=",",
               header=header.strip().replace("_rad", "_deg"), comments="")
    log = read_log(path)
    np.testing.assert_allclose(log.angle, turning, atol=1e-12)
    assert sum("wraps" in n for n in log.notes) == 2, log.notes
    # Saturated rows and rows past a limit are left out, and so are the filtered samples near them.
    limits = tool.joint_limits(start)[:, :2]
    peak = np.array([start[f"drive[{i}].peakTorque"] for i in AXES])
    log.angle = truth(t) * 0.5
    log.torque = np.zeros((len(t), 6))
    log.torque[500, 2] = SATURATED * peak[2]  # at the threshold
    log.torque[501, 4] = -1.5 * peak[4]  # a command beyond the peak
    log.torque[900, 1] = 0.97 * peak[1]  # below it: kept
    log.angle[1200:1210, 1] = limits[1, 1] + 0.01
    mask, saturated, past = left_out(log, limits, peak)
    assert (saturated, past) == (2, 10) and mask.sum() == 12
    every = prepare(log, leave_out=None)
    kept = prepare(log, leave_out=mask)
    trim = int(np.ceil(2.0 / 40.0 / 1e-3))
    near = lambda s, r: np.min(np.abs(s.time[:, None] - t[r][None, :]), axis=1) <= trim * 1e-3 + 1e-9  # noqa: E731
    assert not np.any(near(kept, [500, 501] + list(range(1200, 1210))))
    assert len(kept.time) == len(every.time) - np.sum(near(every, [500, 501] + list(range(1200, 1210))))


def test_errors_name_the_column_and_the_way_on(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,J1_deg,J2_deg,J3_deg,J4_deg,J5_deg,J6_deg,tau1_Nm\n0,0,0,0,0,0,0,1\n")
    with pytest.raises(LogError, match="has tau1_Nm but not tau2_Nm, tau3_Nm"):
        read_log(bad)
    bad.write_text("t,J1_deg\n0,1\n1,2\n")
    with pytest.raises(LogError, match="no column time_s"):
        read_log(bad)
    header = "time_s," + ",".join(f"J{i}_rad" for i in AXES) + "," + ",".join(f"tau{i}_Nm" for i in AXES) + "\n"
    bad.write_text(header + "0" + ",0" * 12 + "\n0.001,0,0,x" + ",0" * 10 + "\n")
    with pytest.raises(LogError, match=r"row 3, column J3_rad: 'x' is not a number"):
        read_log(bad)
    rows = "".join(f"{t}" + ",0" * 12 + "\n" for t in (0.0, 0.001, 0.002, 0.004))
    bad.write_text(header + rows)
    with pytest.raises(LogError, match="1 gap.* rows 4-5 .*split the log"):
        read_log(bad)
    code = tool.main([str(bad), "--fmu", str(tmp_path / "missing.fmu")])
    assert code == 2
    r = subprocess.run([sys.executable, "-m", "tools.identify", str(tmp_path / "missing.csv")], cwd=REPO_ROOT,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "cannot read the log" in r.stderr and "Traceback" not in r.stderr, r.stderr
    for module in ("tools.identify.excitation", "tools.identify.proof", "tools.identify.synthetic"):
        args = [str(tmp_path / "missing.fmu")] * (1 if module.endswith("excitation") else 2)
        args += ["--out", str(tmp_path)] if module.endswith("synthetic") else []
        r = subprocess.run([sys.executable, "-m", module, *args], cwd=REPO_ROOT, capture_output=True, text=True,
                           timeout=120)
        assert r.returncode == 2 and "build/fmu builds" in r.stderr and "Traceback" not in r.stderr, (module, r.stderr)
    assert math.isfinite(read_log(_good_log(tmp_path, header)).step)


def _good_log(tmp_path, header):
    path = tmp_path / "good.csv"
    path.write_text(header + "".join(f"{k * 0.001}" + ",0" * 12 + "\n" for k in range(5)))
    return path


@pytest.mark.parametrize("criterion", ["condition", "precision"])
def test_the_excitation_improves_its_criterion_within_the_limits(criterion, start):
    from tools.identify.excitation import LIMIT_MARGIN, SPEED_FRACTION, TORQUE_FRACTION, Design

    design = Design(start, harmonics=2)
    x0 = design.start(3)
    x, before, after = design.optimise(seed=3, iterations=8, criterion=criterion)
    if criterion == "condition":
        assert after < 0.5 * before, (before, after)
    else:
        # The sum of squared relative standard deviations at least 10 times smaller.
        assert design.precision(x) < design.precision(x0) - math.log(10), (design.precision(x0), design.precision(x))
    check = design.dense_margins(x)
    print(f"\n{criterion}: condition number {before:.3g} -> {after:.3g}; {check}")
    # Met at the optimiser's points; between them (1 ms) within 2 % of the same bounds.
    assert check["speed / max speed"] < 1.02 * SPEED_FRACTION
    assert check["torque / peak torque"] < 1.02 * TORQUE_FRACTION
    assert check["distance to a limit / range"] > 0.98 * LIMIT_MARGIN
