"""The robot FMU on both FMI interfaces through FMPy: the model-exchange run with CVode
(rtol 1e-10) equals the co-simulation run at a fine solver.step to 1e-6 rad over 2 s with
friction and a J2 hard-stop impact, with the hard stops' event indicators on (the
default) and off; the energy books agree as well. The figures (CVode steps, evaluations,
events, time) are printed by model_exchange_runs.py."""
import numpy as np
import pytest

import model_exchange_runs as runs


@pytest.fixture(scope="module")
def co_simulation(fmu_path):
    return runs.co_simulation(fmu_path)


@pytest.mark.parametrize("event_indicators", [True, False], ids=["event indicators", "no event indicators"])
def test_model_exchange_with_cvode_equals_co_simulation_through_an_impact(fmu_path, co_simulation, event_indicators):
    assert co_simulation["stops.work"][-1] < -1000.0, "J2 must hit its stop"
    me, stats = runs.model_exchange(fmu_path, event_indicators)
    assert len(me) == len(co_simulation) == runs.IMPACT_STEPS + 1
    assert runs.largest_difference(me, co_simulation, runs.ANGLES) <= 1e-6
    # The energy books are states too: within 1e-6 of the largest energy term.
    scale = max(np.max(np.abs(co_simulation[n])) for n in runs.ENERGIES)
    assert runs.largest_difference(me, co_simulation, runs.ENERGIES) <= 1e-6 * scale
    assert stats["steps"] > 0
    if event_indicators:
        assert stats["events"] >= 2, "entering the stop and leaving the damping ramp are events"
    else:
        assert stats["events"] == 0


def test_the_closed_loop_in_model_exchange_tracks_and_reaches_the_stop_pose(fmu_path, controller_fmu_path):
    """Experiment 1 with both FMUs in model exchange, integrated as one system by CVode (the
    continuous-time loop: no sampling, no hold): the stop pose within 0.05 deg, and tracking
    far closer than the sequential co-simulation loop at 1 ms (8.7e-4 deg, docs/masters.md), whose
    error is the torque held over each step."""
    rows, stats = runs.closed_loop_model_exchange(fmu_path, controller_fmu_path)
    errors = np.degrees(np.abs(rows[:, 7:13]))
    assert rows[-1, 0] == pytest.approx(2.1)
    assert np.max(errors[-1]) < 0.05
    assert np.max(errors) < 1e-5
    assert stats["steps"] > 0
