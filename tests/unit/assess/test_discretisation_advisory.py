"""Advisory for a time step too coarse for the mesh or for 0–20 Hz (issue 12, item 4).

The thresholds are those of the numerical analysis
(``ocl_sim.assess.discretisation.discretisation_advisories``): travel ``v·Δt`` at most half an
element, period error of the scheme at 20 Hz at most 1 %.
"""

import math

import numpy as np
import pytest

from ocl_sim.assess.discretisation import (
    ADVISORY_FREQUENCY_HZ,
    ADVISORY_PERIOD_ERROR,
    ADVISORY_TRAVEL_PER_STEP_ELEMENTS,
    discretisation_advisories,
    period_error_coefficient,
)
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model
from ocl_sim.paths import scenarios_dir
from ocl_sim.run.plan import dynamic_settings, plan_run

#: Just inside / just outside a threshold [-].
EPS = 1e-6


def _period_error_exact(omega_dt: float, alpha: float) -> float:
    """``T̄/T − 1`` of HHT-α for ``ü + ω²u = 0`` from the amplification matrix's eigenvalues."""
    beta, gamma = 0.25 * (1.0 - alpha) ** 2, 0.5 - alpha
    w2 = omega_dt**2  # Δt = 1
    A = np.zeros((3, 3))
    for j in range(3):
        u0, v0, a0 = np.eye(3)[j]
        # (1 + α) ω² u₁ − α ω² u₀ + a₁ = 0 with the Newmark updates of u₁ and v₁
        pred = u0 + v0 + (0.5 - beta) * a0
        a1 = -((1.0 + alpha) * w2 * pred - alpha * w2 * u0) / (1.0 + (1.0 + alpha) * w2 * beta)
        A[:, j] = (pred + beta * a1, v0 + (1.0 - gamma) * a0 + gamma * a1, a1)
    ev = np.linalg.eigvals(A)
    ev = ev[np.argmax(np.abs(ev.imag))]
    return omega_dt / abs(np.angle(ev)) - 1.0


@pytest.mark.parametrize("alpha", [0.0, -0.05, -0.1, -0.2, -0.3, -1.0 / 3.0])
def test_period_error_coefficient_is_the_schemes_leading_term(alpha):
    c = period_error_coefficient(alpha)
    omega_dt = 0.01  # the O(Ω⁴) rest is below 1e-4 of the leading term here
    assert _period_error_exact(omega_dt, alpha) / omega_dt**2 == pytest.approx(c, rel=1e-3)


def test_newmark_coefficient_is_one_twelfth():
    assert period_error_coefficient(0.0) == pytest.approx(1.0 / 12.0)
    assert period_error_coefficient(-1.0 / 3.0) == pytest.approx(1.0 / 8.0)


def _travel_boundary_dt(v, le):
    return ADVISORY_TRAVEL_PER_STEP_ELEMENTS * le / v


def _period_boundary_dt(alpha=0.0):
    c = period_error_coefficient(alpha)
    return math.sqrt(ADVISORY_PERIOD_ERROR / c) / (2.0 * math.pi * ADVISORY_FREQUENCY_HZ)


def test_period_threshold_is_18_steps_per_20_hz_period_for_newmark():
    dt = _period_boundary_dt()
    assert 1.0 / (20.0 * dt) == pytest.approx(2.0 * math.pi / math.sqrt(0.12))  # 18.14
    assert dt == pytest.approx(2.757e-3, rel=1e-3)
    assert _period_boundary_dt(-1.0 / 3.0) == pytest.approx(2.251e-3, rel=1e-3)


def test_travel_rule_at_its_boundary():
    # 180 km/h over 0.1 m elements: half an element per step at 1 ms, where the period rule holds
    v, le = 50.0, 0.1
    dt = _travel_boundary_dt(v, le)
    assert dt == pytest.approx(1e-3) and dt < _period_boundary_dt()
    assert discretisation_advisories(v, dt * (1 - EPS), le) == ()
    (note,) = discretisation_advisories(v, dt * (1 + EPS), le)
    assert note.startswith("coarse time step for the mesh: the contact point travels 0.05 m")
    assert "0.50 of the longest contact-wire element (0.1 m)" in note
    # at the boundary the element-passing frequency is the step's Nyquist frequency
    assert "v/l_e (500 Hz)" in note and "1/(2 dt) (500 Hz)" in note
    assert "solver.time_step_s <= 0.001 s" in note


@pytest.mark.parametrize("alpha", [0.0, -0.1, -1.0 / 3.0])
def test_period_rule_at_its_boundary(alpha):
    dt = _period_boundary_dt(alpha)
    v, le = 10.0, 1.0  # travel 0.03 m per step: the travel rule holds
    assert discretisation_advisories(v, dt * (1 - EPS), le, alpha) == ()
    (note,) = discretisation_advisories(v, dt * (1 + EPS), le, alpha)
    assert note.startswith("coarse time step for 20 Hz")
    assert "period error" in note and "1.0 %" in note
    steps = 2.0 * math.pi * math.sqrt(period_error_coefficient(alpha) / 0.01)
    assert f"{steps:.1f} steps or more" in note


def test_defaults_at_the_highest_shipped_speed_get_no_advisory():
    assert discretisation_advisories(320 / 3.6, 1e-3, 0.5) == ()


@pytest.fixture(scope="module")
def id1():
    sc = load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario
    return sc, compile_model(sc)


def _with_solver(sc, **changes):
    return sc.model_copy(update={"solver": sc.solver.model_copy(update=changes)})


def test_shipped_annex_a_id1_gets_no_discretisation_advisory(id1):
    sc, model = id1
    assert plan_run(model, sc).advisories == ()


def test_coarse_time_step_gets_both_advisories_in_the_plan(id1):
    """annexA_id1 at 10 ms: 0.76 m per step over ≤ 0.5 m elements, 5 steps per 20 Hz period."""
    sc, model = id1
    plan = plan_run(model, _with_solver(sc, time_step_s=0.01))
    mesh, period = plan.advisories
    assert mesh.startswith("coarse time step for the mesh: the contact point travels 0.764 m")
    assert period.startswith("coarse time step for 20 Hz: 5.0 steps per period at 20 Hz")
    # the plan takes the time step of the settings when given (prepare's overrides)
    fine = dynamic_settings(sc, time_step_s=0.01)
    assert len(plan_run(model, sc, fine).advisories) == 2


@pytest.mark.parametrize("name", sorted(p.stem for p in scenarios_dir().glob("*.yaml")))
def test_no_shipped_scenario_gets_a_discretisation_advisory(name):
    sc = load_scenario(scenarios_dir() / f"{name}.yaml").scenario
    plan = plan_run(compile_model(sc), sc)
    assert not [a for a in plan.advisories if a.startswith("coarse time step")]
