"""``summary.json`` reports the solver settings the run used, not the scenario's, where
``prepare(scenario, **setting_overrides)`` changed them (sensitivity studies)."""

from types import SimpleNamespace

import pytest

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.paths import scenarios_dir
from ocl_sim.run.prepare import prepare
from ocl_sim.run.summary import solver_summary
from ocl_sim.solve.settings import DynamicSettings


@pytest.fixture(scope="module")
def id1():
    return load_scenario(scenarios_dir() / "annexA_id1.yaml")


def test_summary_reports_the_overridden_settings(id1):
    sc = id1.scenario
    kc, dt = 4.0 * sc.solver.contact_stiffness_N_m, 0.5 * sc.solver.time_step_s
    prep = prepare(sc, contact_stiffness_N_m=kc, time_step_s=dt)
    assert prep.settings.contact_stiffness_N_m == kc and prep.settings.time_step_s == dt
    solver = solver_summary(prep)
    assert solver.contact_stiffness_N_m == kc != sc.solver.contact_stiffness_N_m
    assert solver.time_step_s == dt != sc.solver.time_step_s
    assert solver.element_length_m == sc.solver.element_length_m  # the mesh: no override


def test_summary_without_overrides_reports_the_scenario(id1):
    sc = id1.scenario
    solver = solver_summary(prepare(sc))
    assert solver.contact_stiffness_N_m == sc.solver.contact_stiffness_N_m
    assert solver.time_step_s == sc.solver.time_step_s
    assert solver.integrator == sc.solver.integrator


@pytest.mark.parametrize(
    ("integrator", "alpha", "expected"),
    [("newmark", 0.0, "newmark"), ("newmark", -0.1, "hht"), ("hht", -0.2, "hht")],
)
def test_integrator_follows_the_settings(integrator, alpha, expected):
    settings = DynamicSettings(
        time_step_s=1e-3,
        contact_stiffness_N_m=5e4,
        rayleigh_alpha_per_s=0.0,
        rayleigh_beta_s=0.0,
        hht_alpha=alpha,
    )
    solver = SimpleNamespace(integrator=integrator, element_length_m=0.5)
    prep = SimpleNamespace(settings=settings, scenario=SimpleNamespace(solver=solver))
    out = solver_summary(prep)
    assert out.integrator == expected and out.hht_alpha == alpha
