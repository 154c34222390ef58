"""The mean-force correction loop (``ocl_sim.run.mean_force``), the passages replaced by a
model of them: the mean contact force misses the head force by a fixed offset (the pre-pass at
a coarser time step by its own offset)."""

from dataclasses import dataclass, field
from types import SimpleNamespace

import pytest

from ocl_sim.errors import SolverError
from ocl_sim.run import mean_force


@pytest.fixture
def offset(monkeypatch):
    """Passages whose mean contact force is the head force minus ``state["offset"]``."""
    state = {"offset": 3.0, "coarse_offset": 3.0, "forces": [], "coarse": []}

    def simulate(prep, forces, progress=None):
        coarse = prep.settings.time_step_s > DT_S
        state["coarse" if coarse else "forces"].append(list(forces))
        miss = state["coarse_offset" if coarse else "offset"]
        return SimpleNamespace(series=[f - miss for f in forces])

    def post(series, scenario, model, plan):
        return [{"mean_N": m} for m in series]

    monkeypatch.setattr(mean_force, "target_mean_forces_N", lambda sc: [143.0, 169.0])
    monkeypatch.setattr(mean_force, "mean_force_corrected", lambda sc: [True, True])
    monkeypatch.setattr(mean_force, "roof_springs", lambda sc: [True, True])
    monkeypatch.setattr(mean_force, "simulate_scenario", simulate)
    monkeypatch.setattr(mean_force, "postprocess", post)
    return state


DT_S = 1e-3


@dataclass(frozen=True)
class _Settings:
    time_step_s: float = DT_S


@dataclass(frozen=True)
class _Prep:
    scenario: object = None
    equilibrium: object = field(default_factory=lambda: SimpleNamespace(model=None))
    plan: object = None
    settings: _Settings = field(default_factory=_Settings)


PREP = _Prep()


def test_a_constant_miss_is_corrected_in_one_further_pass(offset):
    passes = []
    run = mean_force.simulate_to_mean_force(PREP, on_pass=passes.append, prepass=False)
    assert run.passes == 2 and passes == [1, 2] and len(run.wall_s) == 2
    assert offset["forces"] == [[143.0, 169.0], [146.0, 172.0]]
    assert run.forces_N == [146.0, 172.0]  # the forces of the last pass
    assert [r["mean_N"] for r in run.results] == [143.0, 169.0]


def test_within_the_tolerance_no_second_pass(offset):
    offset["offset"] = 0.5 * mean_force.MEAN_FORCE_TOLERANCE_N
    run = mean_force.simulate_to_mean_force(PREP, prepass=False)
    assert run.passes == 1 and run.forces_N == [143.0, 169.0]


def test_one_pass_and_given_start_forces(offset):
    run = mean_force.simulate_to_mean_force(PREP, [150.0, 170.0], max_passes=1)
    assert run.passes == 1 and offset["forces"] == [[150.0, 170.0]]


def test_stops_after_max_passes(offset, monkeypatch):
    # a miss that grows with each correction never meets the tolerance
    calls = iter(range(1, 10))

    def growing(series, scenario, model, plan):
        k = next(calls)
        return [{"mean_N": m - 3.0 * (k - 1)} for m in series]

    monkeypatch.setattr(mean_force, "postprocess", growing)
    run = mean_force.simulate_to_mean_force(PREP, prepass=False)
    assert run.passes == mean_force.MAX_MEAN_FORCE_PASSES == len(offset["forces"])
    with pytest.raises(ValueError):
        mean_force.simulate_to_mean_force(PREP, max_passes=0)


def test_a_pantograph_without_correction_keeps_its_force(offset, monkeypatch):
    monkeypatch.setattr(mean_force, "mean_force_corrected", lambda sc: [False, True])
    run = mean_force.simulate_to_mean_force(PREP, prepass=False)
    assert run.passes == 2
    assert run.forces_N == [143.0, 172.0]  # the first is applied as given, its mean a result
    assert [r["mean_N"] for r in run.results] == [140.0, 169.0]


def test_the_prepass_predicts_the_correction_and_one_passage_suffices(offset):
    passes = []
    run = mean_force.simulate_to_mean_force(PREP, on_pass=passes.append)
    step = mean_force.PREPASS_STEP_FACTOR * DT_S
    assert offset["coarse"] == [[143.0, 169.0]]  # the pre-pass ran from the targets
    assert offset["forces"] == [[146.0, 172.0]]  # the one full passage with its prediction
    assert run.passes == 1 and passes == [0, 1] and run.prepass_time_step_s == step
    assert [r["mean_N"] for r in run.results] == [143.0, 169.0]


def test_a_prediction_that_misses_is_corrected_by_the_full_passages(offset):
    offset["coarse_offset"] = 2.0  # the coarse pass sees a third less of the miss
    run = mean_force.simulate_to_mean_force(PREP)
    assert offset["forces"] == [[145.0, 171.0], [146.0, 172.0]]
    assert run.passes == 2 and [r["mean_N"] for r in run.results] == [143.0, 169.0]


def test_no_prepass_for_given_forces_one_pass_or_no_corrected_pantograph(offset, monkeypatch):
    mean_force.simulate_to_mean_force(PREP, [150.0, 170.0])
    mean_force.simulate_to_mean_force(PREP, max_passes=1)
    monkeypatch.setattr(mean_force, "mean_force_corrected", lambda sc: [False, False])
    run = mean_force.simulate_to_mean_force(PREP)
    assert offset["coarse"] == [] and run.prepass_time_step_s is None


def test_a_failed_prepass_leaves_the_loop_as_without_it(offset, monkeypatch):
    full = mean_force.simulate_scenario

    def fails_coarse(prep, forces, progress=None):
        if prep.settings.time_step_s > DT_S:
            raise SolverError("the solution contains NaN")
        return full(prep, forces, progress)

    monkeypatch.setattr(mean_force, "simulate_scenario", fails_coarse)
    run = mean_force.simulate_to_mean_force(PREP)
    assert run.prepass_time_step_s is None and run.passes == 2
    assert offset["forces"] == [[143.0, 169.0], [146.0, 172.0]]


def test_a_predicted_miss_within_the_tolerance_changes_no_force(offset):
    offset["offset"] = offset["coarse_offset"] = 0.5 * mean_force.MEAN_FORCE_TOLERANCE_N
    run = mean_force.simulate_to_mean_force(PREP)
    assert offset["coarse"] == [[143.0, 169.0]] and offset["forces"] == [[143.0, 169.0]]
    assert run.passes == 1 and run.forces_N == [143.0, 169.0]


def test_no_prepass_where_no_corrected_pantograph_has_a_roof_spring(offset, monkeypatch):
    monkeypatch.setattr(mean_force, "roof_springs", lambda sc: [False, False])
    run = mean_force.simulate_to_mean_force(PREP)
    assert offset["coarse"] == [] and run.prepass_time_step_s is None and run.passes == 2
    monkeypatch.setattr(mean_force, "roof_springs", lambda sc: [False, True])
    monkeypatch.setattr(mean_force, "mean_force_corrected", lambda sc: [True, False])
    mean_force.simulate_to_mean_force(PREP)
    assert offset["coarse"] == []  # the pantograph with a spring is not corrected


@pytest.mark.parametrize(
    ("name", "springs"),
    [("annexA_id1", [True, True]), ("annexA_id5", [True, True]), ("annexB2", [False, False])],
)
def test_roof_springs_of_the_shipped_pantographs(name, springs):
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.paths import scenarios_dir

    # AC 160 N/m and DC 1 N/m (Table A.5), B.2 0 N/m (Table B.45)
    sc = load_scenario(scenarios_dir() / f"{name}.yaml").scenario
    assert mean_force.roof_springs(sc) == springs
