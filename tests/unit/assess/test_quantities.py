"""Quantities of a scenario (ocl_sim.assess.quantities): one definition for run and rules."""

import pytest

from ocl_sim.assess import memory, quantities
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.paths import scenarios_dir
from ocl_sim.post import filters
from ocl_sim.run import plan
from ocl_sim.spec.operation import AerodynamicForceSpec


def test_the_run_and_the_rules_share_the_target_force_and_the_tail():
    assert plan.target_mean_forces_N is quantities.target_mean_forces_N
    assert plan.TAIL_S is filters.TAIL_S and memory.TAIL_S is filters.TAIL_S


def test_target_force_is_the_given_mean_or_the_aerodynamic_law():
    sc = load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario
    assert quantities.target_mean_forces_N(sc) == [
        p.force.mean_contact_force_N for p in sc.operation.train
    ]
    law = AerodynamicForceSpec(kind="aerodynamic", static_force_N=70.0, coefficient_N_h2_km2=0.001)
    train = [p.model_copy(update={"force": law}) for p in sc.operation.train]
    op = sc.operation.model_copy(update={"train": train, "speed_kmh": 300.0})
    forces = quantities.target_mean_forces_N(sc.model_copy(update={"operation": op}))
    assert forces == [pytest.approx(70.0 + 0.001 * 300.0**2)] * len(train)
