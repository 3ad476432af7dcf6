"""Reading a servo log and turning it into (q, v, a, tau) samples for the regressor.

The CSV (one header line; lines starting with `#` are comments; comma-separated):

| column | unit | required |
|---|---|---|
| `time_s` | s, strictly increasing, uniformly sampled (1 ms to 10 ms) | yes |
| `J1_deg` .. `J6_deg`, or `J1_rad` .. `J6_rad` | controller angles as the teach pendant shows them (J3 is the forearm to the horizontal) | yes |
| `tau1_Nm` .. `tau6_Nm` | driving torque on each motor shaft (what the amplifier delivers) | one of the two |
| `current1_A` .. `current6_A` | motor current (q-axis, equivalent DC motor); torque = `motor[i].torqueConstant` times it | one of the two |
| `J1_speed_rad_s` .. (or `_deg_s`), `J1_acc_rad_s2` .. (or `_deg_s2`) | measured joint speeds and accelerations, controller convention | no |

Row k's torque is the one held from `time_s[k]` to `time_s[k+1]` (a sampled controller's
zero-order hold, as the FMU's co-simulation steps): the motion at `time_s[k]` is driven by
the mean of rows k-1 and k, which `prepare` takes (option `hold="sample"` takes row k as it is).
Logged speeds and accelerations are taken as those of the row's instant under the row's torque
(the FMU's `joint[i].acceleration` after the torques are set), and used unfiltered.

Without the speed and acceleration columns the angles are low-pass filtered without phase
shift (4th-order Butterworth run forwards and backwards, scipy `filtfilt`) and differentiated
by central differences; the torques go through the same filter ("parallel filtering", Gautier),
so that filter and model see the same signal band. The first and last `2 / cutoff` seconds
are dropped (the filter's start-up), and the samples are thinned to about `fit_rate` per
second for the fit (the filtered signals hold nothing above the cutoff).
"""
import csv
from dataclasses import dataclass

import numpy as np

from .regressor import AXES, physical


# A step longer than GAP sample periods is a gap (missing rows): refused. A step off the median
# by more than JITTER of it (but no gap) is jitter: the log is resampled to the median step.
GAP = 1.5
JITTER = 0.01
# Controller axes whose angle a log may give wrapped to (-180, 180] deg: J4 (+-190 deg) and J6 (+-360 deg).
WRAPPING = (3, 5)
# A drive is saturated at 98 % of its peak torque: the margin, 0.09 N.m on the wrist's 4.5 N.m, is
# three times the torque of 0.05 A of current noise (0.6 N.m/A).
SATURATED = 0.98


class LogError(ValueError):
    """A log the tool cannot read; the message names the column or value and what to do."""


@dataclass
class Log:
    path: str
    time: np.ndarray  # (N,), s
    angle: np.ndarray  # (N, 6) controller angles, rad
    torque: np.ndarray  # (N, 6) motor-shaft driving torques, N.m
    speed: np.ndarray = None  # (N, 6) controller speeds, rad/s, if logged
    acceleration: np.ndarray = None  # (N, 6), rad/s2, if logged
    notes: list = None  # what read_log did to the rows (resampling, unwrapping), for the report

    @property
    def step(self):
        return float(np.median(np.diff(self.time)))


def _columns(header, stems, path, what, required=True):
    """The six columns named stem.format(i) for the first stem that has them all; the stem
    and the unit scale. None if not required and none is there."""
    for stem, scale in stems:
        names = [stem.format(i) for i in AXES]
        present = [n in header for n in names]
        if all(present):
            return names, scale
        if any(present):
            missing = [n for n, p in zip(names, present) if not p]
            have = [n for n, p in zip(names, present) if p]
            raise LogError(f"{path}: has {', '.join(have)} but not {', '.join(missing)}: give all six axes")
    if required:
        options = " or ".join(", ".join(s.format(i) for i in (1, 2)) + " .. " + s.format(6) for s, _ in stems)
        raise LogError(f"{path}: no {what} columns: the header needs {options} (see docs/identification.md, The log)")
    return None, None


def read_log(path, torque_constants=None):
    """A Log from the CSV at `path` (module docstring). `torque_constants` (6,) converts
    current columns to torques (N.m/A; the robot FMU's motor[i].torqueConstant)."""
    try:
        with open(path, newline="") as f:
            lines = [line for line in f if not line.startswith("#") and line.strip()]
    except OSError as e:
        raise LogError(f"cannot read the log {path}: {e.strerror}") from None
    if len(lines) < 2:
        raise LogError(f"{path}: no data rows (a header line and one row per sample are needed)")
    reader = csv.reader(lines)
    header = [h.strip() for h in next(reader)]
    rows = list(reader)
    index = {h: k for k, h in enumerate(header)}
    if "time_s" not in index:
        raise LogError(f"{path}: no column time_s (time in seconds); the header has {', '.join(header[:8])}")

    try:
        table = np.array(rows, dtype=float)
    except ValueError:
        table = None  # a bad value or a short row: column() below names it

    def column(name):
        k = index[name]
        if table is not None and table.ndim == 2 and np.all(np.isfinite(table[:, k])):
            return table[:, k]
        values = np.empty(len(rows))
        for r, row in enumerate(rows):
            try:
                values[r] = float(row[k])
            except (ValueError, IndexError):
                text = row[k] if k < len(row) else "(missing)"
                raise LogError(f"{path}: row {r + 2}, column {name}: {text!r} is not a number") from None
            if not np.isfinite(values[r]):
                raise LogError(f"{path}: row {r + 2}, column {name}: {row[k]!r} is not finite")
        return values

    deg, rad = np.pi / 180.0, 1.0
    angles, angle_scale = _columns(index, [("J{}_deg", deg), ("J{}_rad", rad)], path, "joint angle")
    torques, torque_scale = _columns(index, [("tau{}_Nm", 1.0)], path, "torque", required=False)
    currents = None
    if torques is None:
        currents, _ = _columns(index, [("current{}_A", 1.0)], path, "motor torque (tau1_Nm ..) or current")
    speeds, speed_scale = _columns(index, [("J{}_speed_rad_s", rad), ("J{}_speed_deg_s", deg)], path, "speed",
                                   required=False)
    accels, accel_scale = _columns(index, [("J{}_acc_rad_s2", rad), ("J{}_acc_deg_s2", deg)], path, "acceleration",
                                   required=False)
    if (speeds is None) != (accels is None):
        raise LogError(f"{path}: has joint speeds or accelerations but not both: give both, or neither "
                       "(the tool then differentiates the angles)")
    time = column("time_s")
    dt = np.diff(time)
    if np.any(dt <= 0):
        r = int(np.argmax(dt <= 0)) + 3
        raise LogError(f"{path}: time_s does not increase at row {r} ({time[r - 3]} then {time[r - 2]})")
    step = float(np.median(dt))
    if not 0.5e-3 <= step <= 10e-3:
        raise LogError(f"{path}: sample period {step * 1e3:.4g} ms: the tool needs 0.5 to 10 ms (time_s in seconds?)")
    gaps = np.flatnonzero(dt > GAP * step)
    if len(gaps):
        rows = ", ".join(f"{g + 2}-{g + 3} ({dt[g] * 1e3:.4g} ms)" for g in gaps[:5]) + (" ..." if len(gaps) > 5 else "")
        raise LogError(f"{path}: time_s has {len(gaps)} gap(s) of more than {GAP:g} sample periods ({step * 1e3:.4g} ms) "
                       f"between rows {rows}: samples are missing there; split the log at the gaps into logs "
                       "of their own (identify from the longest, validate with another)")
    angle = np.column_stack([column(n) for n in angles]) * angle_scale
    if torques is not None:
        torque = np.column_stack([column(n) for n in torques]) * torque_scale
    else:
        if torque_constants is None:
            raise LogError(f"{path}: currents need the torque constants (motor[i].torqueConstant of the robot FMU)")
        torque = np.column_stack([column(n) for n in currents]) * np.asarray(torque_constants)
    log = Log(path, time, angle, torque, notes=[])
    if speeds is not None:
        log.speed = np.column_stack([column(n) for n in speeds]) * speed_scale
        log.acceleration = np.column_stack([column(n) for n in accels]) * accel_scale
    _unwrap(log)
    jitter = np.abs(dt - step) > JITTER * step
    if np.any(jitter):
        rows = np.flatnonzero(jitter) + 3
        # Without gaps the mean step is the nominal one (the median of jittered steps need not be).
        mean = (time[-1] - time[0]) / (len(time) - 1)
        _resample(log, mean)
        log.notes.append(f"time_s jitters (a step off the median {step * 1e3:.4g} ms by more than {100 * JITTER:g} % "
                         f"before {len(rows)} rows, the first {', '.join(map(str, rows[:5]))}; at most "
                         f"{np.max(np.abs(dt - step)) * 1e3:.3g} ms): resampled to {len(log.time)} rows every "
                         f"{mean * 1e3:.6g} ms (angles, speeds, accelerations interpolated linearly, each torque held "
                         "over its row's interval)")
    return log


def _unwrap(log):
    """J4 and J6 turn further than +-180 deg: a log that gives their angle in (-180, 180] jumps
    by a turn where they pass it. A jump of more than half a turn between rows (10 times J6's
    maximum speed at 10 ms) is such a wrap, and is undone."""
    for i in WRAPPING:
        jumps = int(np.sum(np.abs(np.diff(log.angle[:, i])) > np.pi))
        if jumps:
            log.angle[:, i] = np.unwrap(log.angle[:, i])
            log.notes.append(f"J{i + 1}_* wraps at +-180 deg {jumps} time(s): unwrapped")


def _resample(log, step):
    """The log on the uniform times time[0] + k step, k = 0 .. len - 1 (module docstring)."""
    t = log.time[0] + np.arange(len(log.time)) * step
    t[-1] = min(t[-1], log.time[-1])
    row = np.clip(np.searchsorted(log.time, t, side="right") - 1, 0, len(log.time) - 1)

    def linear(x):
        return np.column_stack([np.interp(t, log.time, x[:, i]) for i in range(x.shape[1])])

    log.angle, log.torque = linear(log.angle), log.torque[row]
    if log.speed is not None:
        log.speed, log.acceleration = linear(log.speed), linear(log.acceleration)
    log.time = t


def left_out(log, limits, peak_torque):
    """(mask of the rows to leave out, rows saturated, rows past a limit): a row is left out where
    a drive was saturated (|torque| >= SATURATED of its peak torque: a delivered torque clipped
    at the peak, or a logged command above it that was not delivered) or a joint past its limit
    (pushed by the hard stop, whose torque is not in the model). `limits`: (6, 2) lower and
    upper limits of the controller angles, rad; `peak_torque`: (6,), N.m."""
    saturated = np.any(np.abs(log.torque) >= SATURATED * np.asarray(peak_torque), axis=1)
    past = np.any((log.angle < limits[:, 0]) | (log.angle > limits[:, 1]), axis=1)
    return saturated | past, int(np.sum(saturated)), int(np.sum(past))


def write_log(path, time, angle, torque=None, current=None, speed=None, acceleration=None, comments=()):
    """Writes a log in the format read_log reads (angles in rad, as `J{i}_rad`)."""
    header, data = ["time_s"] + [f"J{i}_rad" for i in AXES], [np.asarray(time)[:, None], angle]
    if torque is not None:
        header += [f"tau{i}_Nm" for i in AXES]
        data.append(torque)
    if current is not None:
        header += [f"current{i}_A" for i in AXES]
        data.append(current)
    if speed is not None:
        header += [f"J{i}_speed_rad_s" for i in AXES] + [f"J{i}_acc_rad_s2" for i in AXES]
        data += [speed, acceleration]
    with open(path, "w", newline="") as f:
        for c in comments:
            f.write(f"# {c}\n")
        f.write(",".join(header) + "\n")
        np.savetxt(f, np.hstack(data), delimiter=",", fmt="%.17g")


@dataclass
class Samples:
    """Physical q, v, a (rad, rad/s, rad/s2) and motor torques tau (N.m), (N, 6) each."""

    time: np.ndarray
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    tau: np.ndarray


# Default low-pass cutoff (Hz): the motion of the controller's moves and its 10 Hz loop is
# below ~10 Hz, but the filter does not commute with the model's nonlinear terms (the Coulomb
# tanh, products of speeds), so a cutoff near the motion biases them: on the synthetic proof's
# fast Fourier excitation the viscous friction of J3 came out 4.7 % off at 10 Hz, 0.9 % at
# 20 Hz, 0.36 % at 40 Hz; above 40 Hz the bias is gone and the noise grows (the standard
# deviations rise by ~20 % at 60 Hz). 40 Hz removes the encoder steps and the current noise above.
CUTOFF_HZ = 40.0
# Samples per second kept for the fit: 5 times the cutoff. The filtered noise is correlated
# over ~1 / (2 cutoff) = 12.5 ms, so denser samples add little but time and memory.
FIT_RATE_HZ = 200.0


def prepare(log, cutoff=CUTOFF_HZ, fit_rate=FIT_RATE_HZ, hold="zoh", leave_out=None):
    """Samples for the regressor from a Log (module docstring), without the rows of the mask
    `leave_out` (left_out) and, when filtering, the samples within the filter's start-up length
    of them (the filtered values there are mixed with theirs)."""
    from scipy.signal import butter, filtfilt

    h = log.step
    nyquist = 0.5 / h
    if not 0 < cutoff < 0.8 * nyquist:
        raise LogError(f"cutoff {cutoff} Hz: it must be in (0, {0.8 * nyquist:.4g}) Hz for the log's {h * 1e3:.4g} ms sampling")
    keep = np.ones(len(log.time), bool) if leave_out is None else ~np.asarray(leave_out)
    if log.speed is not None:
        # Logged speeds and accelerations are those of the row's instant under the row's torque.
        t, q, v, a, tau = log.time, log.angle, log.speed, log.acceleration, log.torque
    else:
        tau = np.array(log.torque)
        if hold == "zoh":
            # Row k's torque acts from t_k on: the motion at t_k sees the mean of rows k-1 and k.
            tau[1:] = 0.5 * (tau[1:] + tau[:-1])
        elif hold != "sample":
            raise LogError(f"hold {hold!r}: 'zoh' (row k's torque held until row k+1) or 'sample'")
        b, a_coef = butter(4, cutoff / nyquist)
        trim = int(np.ceil(2.0 / cutoff / h))
        if len(log.time) < 4 * trim + 10:
            raise LogError(f"{log.path}: {len(log.time)} samples: too short for a {cutoff} Hz filter "
                           f"(at least {4 * trim + 10}, i.e. {(4 * trim + 10) * h:.2g} s)")
        q = filtfilt(b, a_coef, log.angle, axis=0)
        v = np.gradient(q, h, axis=0)
        a = np.gradient(v, h, axis=0)
        tau = filtfilt(b, a_coef, tau, axis=0)
        if not np.all(keep):
            keep = np.convolve(~keep, np.ones(2 * trim + 1), mode="same") == 0
        sl = slice(trim, len(log.time) - trim)
        t, q, v, a, tau, keep = log.time[sl], q[sl], v[sl], a[sl], tau[sl], keep[sl]
    every = max(1, int(round(1.0 / (fit_rate * h))))
    sl = np.flatnonzero(keep[::every]) * every
    return Samples(t[sl], physical(q[sl]), physical(v[sl]), physical(a[sl]), tau[sl])
