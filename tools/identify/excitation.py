"""An excitation trajectory for identification: a finite Fourier series per joint, optimised
for the condition number of the stacked base regressor (Swevers et al.) or, by default, for
the parameters' relative precision.

`q_i(t) = q0_i + sum_l a_il / (wf l) sin(wf l t) - b_il / (wf l) cos(wf l t)`, l = 1..H, in
controller angles (J3 to the horizontal, where the joint limits are given), periodic with
period `2 pi / wf`, so that a log can repeat it and average periods. The coefficients minimise
either `log cond` of the base regressor stacked over `SAMPLES` points of one period, its
columns scaled to unit norm (so that the parameters' units do not count; criterion
"condition"), or the sum of the squared relative standard deviations that the same points give
the base parameters, relative to the prior's values (criterion "precision": unlike the
condition number it sees that a parameter which moves little torque needs large motions of its
axis), subject at those points to:
each joint within its limits less `LIMIT_MARGIN` of its range, each speed within
`SPEED_FRACTION` of its maximum, each motor torque (the prior model's, through the regressor)
within `TORQUE_FRACTION` of the drive's peak torque (scipy SLSQP from a random start).

The series starts at t = 0 with nonzero speed: a robot is brought onto it by a move to q(0)
and a ramp in of the amplitudes, which `trajectory` does not include. The controller FMU plays
only point-to-point moves, so `tools.identify.synthetic` can run this trajectory with
`TrackingController`, a computed-torque law in a few lines on the same regressor.

usage: python -m tools.identify.excitation ROBOT_FMU [--out FILE.csv] [--period S] [--harmonics H] [--seed N]
           [--criterion precision|condition]
"""
import argparse
import os
import time as clock

import numpy as np

from .regressor import AXES, BaseParameters, Robot, physical, regressor, standard_parameters

PERIOD = 10.0  # s: five harmonics then reach 0.5 Hz, well inside the 10 Hz loop
HARMONICS = 5
SAMPLES = 100  # points per period (every 0.1 s) for the condition number and the constraints
LIMIT_MARGIN = 0.1  # of each joint's range, on each side
SPEED_FRACTION = 0.8
TORQUE_FRACTION = 0.5
# The default criterion, by the proof (docs/identification.md): optimised for the condition
# number the wrist moved slowly and link 6's inertia came out 17 % off; optimised for the
# parameters' relative precision every base parameter came out within 1 %.
CRITERION = "precision"


def evaluate(x, t, wf, q0=None):
    """(q, v, a), controller convention, (len(t), 6), of coefficients x = (q0 (6), a (6H), b (6H))."""
    x = np.asarray(x)
    q0 = x[:6] if q0 is None else q0
    h = (len(x) - 6) // 12
    a, b = x[6:6 + 6 * h].reshape(6, h), x[6 + 6 * h:].reshape(6, h)
    l = np.arange(1, h + 1)
    phase = wf * np.outer(t, l)  # (N, H)
    s, c = np.sin(phase), np.cos(phase)
    q = q0 + (s / (wf * l)) @ a.T - (c / (wf * l)) @ b.T
    v = c @ a.T + s @ b.T
    acc = -(s * wf * l) @ a.T + (c * wf * l) @ b.T
    return q, v, acc


class Design:
    """The optimisation problem for one robot (module docstring)."""

    def __init__(self, values, period=PERIOD, harmonics=HARMONICS):
        self.robot = Robot.from_parameters(values)
        limits = np.array([[values[f"joint[{i}].lowerLimit"], values[f"joint[{i}].upperLimit"],
                            values[f"joint[{i}].maxSpeed"]] for i in AXES])
        self.base = BaseParameters.of_robot(self.robot, limits)
        self.p = standard_parameters(values)
        span = limits[:, 1] - limits[:, 0]
        self.lower, self.upper = limits[:, 0] + LIMIT_MARGIN * span, limits[:, 1] - LIMIT_MARGIN * span
        self.vmax = SPEED_FRACTION * limits[:, 2]
        self.tmax = TORQUE_FRACTION * np.array([values[f"drive[{i}].peakTorque"] for i in AXES])
        self.wf, self.h = 2 * np.pi / period, harmonics
        self.t = np.arange(SAMPLES) * period / SAMPLES
        self.prior_base = self.base.of(self.p)
        self.acting = np.abs(self.prior_base) > 1e-9 * np.abs(self.prior_base).max()

    def stacked(self, x):
        """The regressor over the period's points (the last one kept: SLSQP asks for the
        objective and the constraints at the same x)."""
        key = np.asarray(x).tobytes()
        if getattr(self, "_key", None) != key:
            q, v, a = (physical(y) for y in evaluate(x, self.t, self.wf))
            self._key, self._stacked = key, regressor(self.robot, q, v, a)
        return self._stacked

    def condition(self, x):
        w = self.stacked(x)[:, :, self.base.independent].reshape(-1, len(self.base))
        w = w / np.maximum(np.linalg.norm(w, axis=0), 1e-300)
        s = np.linalg.svd(w, compute_uv=False)
        return float(s[0] / max(s[-1], 1e-300))

    def precision(self, x):
        """log of the sum over the base parameters that act in the prior (nonzero) of their
        squared relative standard deviations, for equal torque noise on every axis (the
        current noise in A is the same on every drive, and so are the torque constants)."""
        w = self.stacked(x)[:, :, self.base.independent].reshape(-1, len(self.base))
        try:
            cov = np.linalg.inv(w.T @ w)
        except np.linalg.LinAlgError:
            return 1e6
        rel = np.sqrt(np.maximum(np.diag(cov), 1e-300))[self.acting] / np.abs(self.prior_base[self.acting])
        return float(np.log(np.sum(rel ** 2)))

    def margins(self, x):
        """>= 0 where every constraint holds, in units of each limit."""
        q, v, _ = evaluate(x, self.t, self.wf)
        tau = self.stacked(x) @ self.p
        return np.concatenate([((q - self.lower) / (self.upper - self.lower)).ravel(),
                               ((self.upper - q) / (self.upper - self.lower)).ravel(),
                               (1 - np.abs(v) / self.vmax).ravel(), (1 - np.abs(tau) / self.tmax).ravel()])

    def dense_margins(self, x, step=1e-3):
        """The constraints on the 1 ms trajectory (the optimiser sees SAMPLES points):
        the largest |speed| / max speed, |motor torque| / peak torque and the smallest
        distance to a joint limit as a fraction of the range."""
        t, q, v, a = trajectory(x, self.wf, step)
        tau = regressor(self.robot, physical(q), physical(v), physical(a)) @ self.p
        span = (self.upper - self.lower) / (1 - 2 * LIMIT_MARGIN)
        limit_lower, limit_upper = self.lower - LIMIT_MARGIN * span, self.upper + LIMIT_MARGIN * span
        return {"speed / max speed": float(np.max(np.abs(v) / (self.vmax / SPEED_FRACTION))),
                "torque / peak torque": float(np.max(np.abs(tau) / (self.tmax / TORQUE_FRACTION))),
                "distance to a limit / range": float(np.min(np.minimum(q - limit_lower, limit_upper - q) / span))}

    def start(self, seed):
        """Small random coefficients about the middle of the ranges: feasible."""
        rng = np.random.default_rng(seed)
        mid = (self.lower + self.upper) / 2
        amplitude = 0.1 * self.vmax / self.h
        return np.concatenate([mid, rng.uniform(-1, 1, 12 * self.h) * np.tile(np.repeat(amplitude, self.h), 2)])

    def optimise(self, seed=1, iterations=40, criterion=CRITERION):
        """(x, condition number at the start, at x) minimising `criterion`: "condition" (log of
        the condition number) or "precision" (`precision`)."""
        from scipy.optimize import minimize

        objectives = {"condition": lambda x: np.log(self.condition(x)), "precision": self.precision}
        if criterion not in objectives:
            raise ValueError(f"criterion {criterion!r}: 'condition' or 'precision'")
        x0 = self.start(seed)
        result = minimize(objectives[criterion], x0, method="SLSQP",
                          constraints=[{"type": "ineq", "fun": self.margins}],
                          options={"maxiter": iterations, "ftol": 1e-6})
        # SLSQP meets its constraints to its own tolerance: a millionth of a limit counts as met.
        x = result.x if np.all(self.margins(result.x) >= -1e-6) else x0
        return x, self.condition(x0), self.condition(x)


def trajectory(x, wf, step=1e-3, periods=1):
    t = np.arange(int(round(periods * 2 * np.pi / wf / step))) * step
    return (t,) + evaluate(x, t, wf)


def main(argv=None):
    from .__main__ import fmu_start_values
    from .log import write_log

    p = argparse.ArgumentParser(description="An optimised Fourier excitation trajectory (tools/identify/excitation.py).")
    p.add_argument("robot_fmu", metavar="ROBOT_FMU")
    p.add_argument("--out", default="excitation.csv", help="the trajectory, 1 ms rows (default excitation.csv)")
    p.add_argument("--period", type=float, default=PERIOD, help=f"s (default {PERIOD:g})")
    p.add_argument("--harmonics", type=int, default=HARMONICS, help=f"(default {HARMONICS})")
    p.add_argument("--seed", type=int, default=1, help="the random start (default 1)")
    p.add_argument("--criterion", choices=["precision", "condition"], default=CRITERION,
                   help="precision (default): the base parameters' relative standard deviations; condition: the "
                        "condition number")
    a = p.parse_args(argv)
    if not os.path.isfile(a.robot_fmu):
        p.error(f"{a.robot_fmu} does not exist: build/fmu builds target/fmu/FanucAM100iB.fmu")
    started = clock.perf_counter()
    design = Design(fmu_start_values(a.robot_fmu), a.period, a.harmonics)
    x, before, after = design.optimise(a.seed, criterion=a.criterion)
    t, q, v, acc = trajectory(x, design.wf)
    write_log(a.out, t, q, speed=v, acceleration=acc,
              comments=[f"Fourier excitation ({a.criterion}), period {a.period:g} s, {a.harmonics} harmonics, condition number "
                        f"{after:.3g} (start {before:.3g}); reference for the robot, not a measurement"])
    check = design.dense_margins(x)
    print(f"condition number {before:.3g} -> {after:.3g} in {clock.perf_counter() - started:.1f} s; wrote {a.out}")
    print("on the 1 ms trajectory: " + ", ".join(f"{k} {v:.3g}" for k, v in check.items()))


if __name__ == "__main__":
    main()
