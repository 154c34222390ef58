"""The mean-force correction loop (``ocl_sim.run.mean_force``), the passages replaced by a
model of them: the mean contact force misses the head force by a fixed offset."""

from types import SimpleNamespace

import pytest

from ocl_sim.run import mean_force


@pytest.fixture
def offset(monkeypatch):
    """Passages whose mean contact force is the head force minus ``state["offset"]``."""
    state = {"offset": 3.0, "forces": []}

    def simulate(prep, forces, progress=None):
        state["forces"].append(list(forces))
        return SimpleNamespace(series=list(forces))

    def post(series, scenario, model, plan):
        return [{"mean_N": f - state["offset"]} for f in series]

    monkeypatch.setattr(mean_force, "target_mean_forces_N", lambda sc: [143.0, 169.0])
    monkeypatch.setattr(mean_force, "mean_force_corrected", lambda sc: [True, True])
    monkeypatch.setattr(mean_force, "simulate_scenario", simulate)
    monkeypatch.setattr(mean_force, "postprocess", post)
    return state


PREP = SimpleNamespace(scenario=None, equilibrium=SimpleNamespace(model=None), plan=None)


def test_a_constant_miss_is_corrected_in_one_further_pass(offset):
    passes = []
    run = mean_force.simulate_to_mean_force(PREP, on_pass=passes.append)
    assert run.passes == 2 and passes == [1, 2] and len(run.wall_s) == 2
    assert offset["forces"] == [[143.0, 169.0], [146.0, 172.0]]
    assert run.forces_N == [146.0, 172.0]  # the forces of the last pass
    assert [r["mean_N"] for r in run.results] == [143.0, 169.0]


def test_within_the_tolerance_no_second_pass(offset):
    offset["offset"] = 0.5 * mean_force.MEAN_FORCE_TOLERANCE_N
    run = mean_force.simulate_to_mean_force(PREP)
    assert run.passes == 1 and run.forces_N == [143.0, 169.0]


def test_one_pass_and_given_start_forces(offset):
    run = mean_force.simulate_to_mean_force(PREP, [150.0, 170.0], max_passes=1)
    assert run.passes == 1 and offset["forces"] == [[150.0, 170.0]]


def test_stops_after_max_passes(offset, monkeypatch):
    # a miss that grows with each correction never meets the tolerance
    calls = iter(range(1, 10))

    def growing(series, scenario, model, plan):
        k = next(calls)
        return [{"mean_N": f - 3.0 * k} for f in series]

    monkeypatch.setattr(mean_force, "postprocess", growing)
    run = mean_force.simulate_to_mean_force(PREP)
    assert run.passes == mean_force.MAX_MEAN_FORCE_PASSES == len(offset["forces"])
    with pytest.raises(ValueError):
        mean_force.simulate_to_mean_force(PREP, max_passes=0)


def test_a_pantograph_without_correction_keeps_its_force(offset, monkeypatch):
    monkeypatch.setattr(mean_force, "mean_force_corrected", lambda sc: [False, True])
    run = mean_force.simulate_to_mean_force(PREP)
    assert run.passes == 2
    assert run.forces_N == [143.0, 172.0]  # the first is applied as given, its mean a result
    assert [r["mean_N"] for r in run.results] == [140.0, 169.0]
