"""Identifies the robot's base parameters from a servo log and writes a parameter set.

usage: python -m tools.identify LOG.csv [--validation LOG2.csv] [--fmu ROBOT_FMU] [--prior SET.ssv]
           [--out DIR] [--cutoff HZ] [--fit-rate HZ] [--hold zoh|sample] [--truth SET.ssv]

The log's columns, units and sampling are in tools/identify/log.py and the README
(Identification). The robot FMU (default target/fmu/FanucAM100iB.fmu) gives what the model
takes as known (geometry, gravity, gear ratios, Coulomb speeds, torque constants for current
columns) and, with --prior over it, the prior parameters. Writes into DIR (default
results/identification): identified.ssv (a parameter set for the robot FMU), report.md,
base_parameters.csv and, with --validation, validation.png.
"""
import argparse
import csv
import pathlib
import sys
import time as clock

import numpy as np

from . import report
from .log import CUTOFF_HZ, FIT_RATE_HZ, LogError, prepare, read_log
from .regressor import AXES, BaseParameters, Robot, regressor, standard_parameters
from .solve import consistency, full_set, identify
from .ssv import check_dimensions, read_parameter_set

REPO = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_FMU = REPO / "target" / "fmu" / "FanucAM100iB.fmu"
DEFAULT_OUT = REPO / "results" / "identification"


def fmu_start_values(fmu):
    from fmpy import read_model_description

    return {v.name: float(v.start) for v in read_model_description(str(fmu)).modelVariables
            if v.causality == "parameter" and v.type == "Real"}


def joint_limits(p):
    """(6, 3): lower, upper limit (controller angles, rad), max speed (rad/s)."""
    return np.array([[p[f"joint[{i}].lowerLimit"], p[f"joint[{i}].upperLimit"], p[f"joint[{i}].maxSpeed"]]
                     for i in AXES])


class Result:
    """Everything one identification found (attributes set by `run`)."""


def run(log_path, fmu=DEFAULT_FMU, out=DEFAULT_OUT, validation=None, prior=None, cutoff=CUTOFF_HZ,
        fit_rate=FIT_RATE_HZ, hold="zoh", truth=None, figure=True):
    """The identification (module docstring); returns a Result."""
    started = clock.perf_counter()
    fmu = pathlib.Path(fmu)
    if not fmu.is_file():
        raise LogError(f"the robot FMU {fmu} does not exist: build/fmu builds target/fmu/FanucAM100iB.fmu "
                       "(or give --fmu PATH)")
    values = fmu_start_values(fmu)
    if prior is not None:
        values |= _parameter_set(prior, values, "--prior", fmu)
    robot = Robot.from_parameters(values)
    base = BaseParameters.of_robot(robot, joint_limits(values))
    kt = [values[f"motor[{i}].torqueConstant"] for i in AXES]
    log = read_log(log_path, kt)
    samples, past_limits = _within_limits(prepare(log, cutoff, fit_rate, hold), values)
    ident = identify(robot, base, samples)
    p_prior = standard_parameters(values)
    p_full, how = full_set(base, ident.base_values, p_prior)
    r = Result()
    r.base, r.ident, r.robot, r.p_full, r.how, r.log, r.samples = base, ident, robot, p_full, how, log, samples
    r.names = base.names()
    r.prior_base = base.of(p_prior)
    r.truth_base = None
    if truth is not None:
        r.truth_base = base.of(standard_parameters(values | _parameter_set(truth, values, "--truth", fmu)))
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    r.ssv = out / "identified.ssv"
    report.write_parameter_set(r.ssv, p_full, log_path)
    r.validation = None
    if validation is not None:
        vlog = read_log(validation, kt)
        vs, _ = _within_limits(prepare(vlog, cutoff, fit_rate, hold), values)
        predicted = regressor(robot, vs.q, vs.v, vs.a)[:, :, base.independent] @ ident.base_values
        r.validation = {"path": str(validation), "time": vs.time, "measured": vs.tau, "predicted": predicted,
                        "torque_rms": np.sqrt(np.mean(vs.tau ** 2, axis=0)),
                        "error_rms": np.sqrt(np.mean((vs.tau - predicted) ** 2, axis=0))}
        if figure:
            r.validation["figure"] = "validation.png"
            report.figure(out / "validation.png", vs.time, vs.tau, predicted,
                          f"validation {pathlib.Path(validation).name}: motor torques, measured (filtered) and "
                          "predicted by the identified model")
    r.seconds = clock.perf_counter() - started
    summary = [f"log: {log_path}, {len(log.time)} samples at {log.step * 1e3:.4g} ms ({log.time[-1] - log.time[0]:.4g} s)",
               (f"speeds and accelerations as logged (no filter)" if log.speed is not None else
                f"zero-phase 4th-order Butterworth low-pass at {cutoff:g} Hz on angles and torques, central "
                f"differences, {fit_rate:g} samples/s kept for the fit"),
               f"torque of a row held until the next (hold = {hold})" if log.speed is None else "torques as logged",
               f"robot FMU: {fmu}" + (f", prior {prior}" if prior else ""),
               f"{past_limits} samples with a joint past its limit left out (the hard stop's torque is not in "
               "the model)" if past_limits else "no sample past a joint limit",
               f"parameter set written: {r.ssv.name}"]
    eig, _ = consistency(p_full)
    (out / "report.md").write_text(report.markdown(summary, r.names, ident, r.prior_base, r.truth_base, r.validation,
                                                   (p_full, how, eig)))
    with open(out / "base_parameters.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["base_parameter", "identified", "std", "prior"] + (["true"] if r.truth_base is not None else []))
        for k, name in enumerate(r.names):
            row = [name, repr(ident.base_values[k]), repr(ident.std[k]), repr(r.prior_base[k])]
            w.writerow(row + ([repr(r.truth_base[k])] if r.truth_base is not None else []))
    r.out = out
    return r


def _within_limits(samples, values):
    """The samples with every joint within its limits, and how many were not: past a limit the
    hard stop pushes, and its torque is not in the regressor."""
    from .log import Samples

    limits = joint_limits(values)
    controller = samples.q.copy()
    controller[:, 2] = samples.q[:, 2] - samples.q[:, 1]
    inside = np.all((controller >= limits[:, 0]) & (controller <= limits[:, 1]), axis=1)
    kept = Samples(*(x[inside] for x in (samples.time, samples.q, samples.v, samples.a, samples.tau)))
    return kept, int(np.sum(~inside))


def _parameter_set(path, values, option, fmu):
    from fmpy import read_model_description
    try:
        _, given, dimensions = read_parameter_set(path)
        check_dimensions(read_model_description(str(fmu)), dimensions, path)
    except ValueError as e:
        raise LogError(f"{option}: {e}") from None
    unknown = sorted(set(given) - set(values))
    if unknown:
        raise LogError(f"{option} {path}: {', '.join(unknown[:5])} are not parameters of the robot FMU")
    return given


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m tools.identify", description=__doc__.split("\n\n")[0])
    p.add_argument("log", metavar="LOG.csv", help="servo log: time_s, J1_deg.. or J1_rad.., tau1_Nm.. or current1_A..")
    p.add_argument("--validation", metavar="LOG2.csv", help="a second log, not fitted: prediction error and figure")
    p.add_argument("--fmu", default=str(DEFAULT_FMU), help="the robot FMU (default target/fmu/FanucAM100iB.fmu)")
    p.add_argument("--prior", metavar="SET.ssv", help="parameters over the FMU's defaults (geometry, ratios, prior)")
    p.add_argument("--out", default=str(DEFAULT_OUT), help="output folder (default results/identification)")
    p.add_argument("--cutoff", type=float, default=CUTOFF_HZ, help=f"low-pass cutoff, Hz (default {CUTOFF_HZ:g})")
    p.add_argument("--fit-rate", type=float, default=FIT_RATE_HZ,
                   help=f"samples per second kept for the fit (default {FIT_RATE_HZ:g})")
    p.add_argument("--hold", choices=["zoh", "sample"], default="zoh",
                   help="zoh (default): row k's torque is held until row k+1; sample: it is the torque at row k")
    p.add_argument("--truth", metavar="SET.ssv", help="known true parameters (synthetic logs): errors in the report")
    a = p.parse_args(argv)
    try:
        r = run(a.log, a.fmu, a.out, a.validation, a.prior, a.cutoff, a.fit_rate, a.hold, a.truth)
    except (LogError, ValueError) as e:
        print(f"identify: {e}", file=sys.stderr)
        return 2
    i = r.ident
    print(f"{len(r.names)} base parameters from {i.n_samples} samples, condition number {i.condition:.3g}")
    print("residual RMS / RMS torque per axis: " + ", ".join(f"J{k + 1} {100 * i.residual_rms[k] / i.torque_rms[k]:.3g} %"
                                                          for k in range(6)))
    if r.validation is not None:
        v = r.validation
        print("validation error RMS / RMS torque: " + ", ".join(
            f"J{k + 1} {100 * v['error_rms'][k] / v['torque_rms'][k]:.3g} %" for k in range(6)))
    print({"nearest": "full set: physically consistent (nearest to the prior)",
           "constrained": "full set: physically consistent (constrained)",
           "inconsistent": "full set: NOT physically consistent (see the report)"}[r.how])
    print(f"wrote {r.ssv}, {r.out / 'report.md'} in {r.seconds:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
