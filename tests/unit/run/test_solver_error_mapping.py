"""A full column cache (too many droppers slack at once) is a solver error with advice, exit 3."""

from types import SimpleNamespace

import pytest

from ocl_sim.errors import SolverError
from ocl_sim.run import prepare
from ocl_sim.solve.banded import ColumnCacheFullError


def test_a_full_column_cache_is_a_solver_error_with_advice(monkeypatch):
    def full(*args, **kwargs):
        raise ColumnCacheFullError("column cache too small for the columns of one time step")

    # the solver and the train it gets, replaced where simulate_scenario looks them up
    monkeypatch.setattr(prepare, "simulate", full)
    monkeypatch.setattr(prepare, "pantograph_inputs", lambda *a, **k: [])
    monkeypatch.setattr(prepare, "history_margin_steps", lambda *a, **k: 0)
    prep = SimpleNamespace(
        scenario=SimpleNamespace(
            analysis=SimpleNamespace(dropper_histories=True, history_window_m=None)
        ),
        equilibrium=SimpleNamespace(
            model=None, dropper_reference_tension_N=None, w_m=None, steady_arm_force_N=None
        ),
        plan=SimpleNamespace(
            speed_m_s=1.0, duration_s=1.0, section_m=(0.0, 1.0), ramp_distance_m=0.0
        ),
        settings=SimpleNamespace(time_step_s=1e-3),
        supports=[],
        probes=[],
    )
    with pytest.raises(SolverError, match="operation.train"):
        prepare.simulate_scenario(prep)
