"""The rest of a fast step in one compiled call (ocl_sim.solve.compiled_rest) against the Python
steps it replaces: the same passage to round-off."""

from __future__ import annotations

import numpy as np
import pytest
from builders import simple_line, two_mass_passage

from ocl_sim.solve import compiled_loop, stepper
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.settings import DynamicSettings

SETTINGS = DynamicSettings(1e-3, 1e6, 0.0125, 1e-4)


@pytest.fixture(scope="module")
def equilibrium():
    return solve_equilibrium(simple_line(n_spans=7, h=0.25))


def _passage(equilibrium, monkeypatch, compiled: bool):
    calls = []
    original = stepper._compiled_rest

    def rest(c, s, i, ue):
        calls.append(i)
        return original(c, s, i, ue) if compiled else False

    monkeypatch.setattr(stepper, "_compiled_rest", rest)
    # the steps one by one from Python (the compiled loop makes the same calls, without them:
    # tests/unit/solve/test_compiled_loop.py)
    monkeypatch.setattr(compiled_loop.CompiledLoop, "build", classmethod(lambda *a: None))
    sim = two_mass_passage(equilibrium, SETTINGS)
    return sim.series, calls


def test_the_compiled_rest_of_the_step_is_the_python_one_to_round_off(equilibrium, monkeypatch):
    fast, calls = _passage(equilibrium, monkeypatch, True)
    plain, _ = _passage(equilibrium, monkeypatch, False)
    assert len(calls) > 300  # every step took the compiled path
    F, F_ref = fast.contact_force_N[0], plain.contact_force_N[0]
    assert np.isfinite(F).all() and (F_ref > 0).mean() > 0.9
    # round-off grown over 400 steps of a contact problem: still ten digits of the force
    np.testing.assert_allclose(F, F_ref, rtol=0, atol=1e-9 * np.abs(F_ref).max())
    z, z_ref = fast.pantograph_displacement_m[0], plain.pantograph_displacement_m[0]
    np.testing.assert_allclose(z, z_ref, rtol=0, atol=1e-9 * np.abs(z_ref).max())
