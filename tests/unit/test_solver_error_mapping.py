"""A full column cache (too many droppers slack at once) is a solver error with advice, exit 3."""

import pytest

from ocl_sim.errors import SolverError
from ocl_sim.run import pipeline
from ocl_sim.solve.banded import ColumnCacheFullError


def test_a_full_column_cache_is_a_solver_error_with_advice(monkeypatch):
    def full(*args, **kwargs):
        raise ColumnCacheFullError("column cache too small for the columns of one time step")

    monkeypatch.setattr(pipeline, "_simulate", full)
    prep = type("Prep", (), {"equilibrium": None})()
    with pytest.raises(SolverError, match="operation.train"):
        pipeline.simulate_scenario(prep)
