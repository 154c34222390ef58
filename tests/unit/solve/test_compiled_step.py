"""The step's compiled vector passes (ocl_sim.solve.compiled_step) against the numpy / BLAS
operations they replace: the Newmark recurrence to round-off, the envelope and the windowed
histories exactly (a minimum, a maximum and a difference do not round otherwise)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg.blas import daxpy, dscal

from ocl_sim.solve.compiled_step import envelope, newmark_recurrence, put_differences
from ocl_sim.solve.history import WindowedRows


@pytest.mark.parametrize("with_velocity", [False, True])
def test_the_newmark_recurrence_is_the_five_blas_calls_to_round_off(with_velocity):
    rng = np.random.default_rng(5)
    n, c0, c1, d0 = 5001, 4e6, 4e3, 2e3
    u, pM, pC, v = (rng.standard_normal(n) for _ in range(4))
    ref_pM, ref_pC = pM.copy(), pC.copy()
    ref_v = d0 * u - pC
    dscal(-1.0, ref_pM)
    daxpy(ref_pC, ref_pM, a=-c1)
    daxpy(u, ref_pM, a=4.0 * c0)
    dscal(-1.0, ref_pC)
    daxpy(u, ref_pC, a=2.0 * d0)
    v0 = v.copy()
    newmark_recurrence(u, pM, pC, v, c0, c1, d0, with_velocity)
    # a few ulps of the largest term of each sum
    np.testing.assert_allclose(pM, ref_pM, rtol=0, atol=1e-15 * 4.0 * c0 * np.abs(u).max() * 4)
    np.testing.assert_allclose(pC, ref_pC, rtol=0, atol=1e-15 * 2.0 * d0 * np.abs(u).max() * 4)
    if with_velocity:
        np.testing.assert_allclose(v, ref_v, rtol=0, atol=1e-15 * d0 * np.abs(u).max() * 4)
    else:
        assert np.array_equal(v, v0)


def test_the_envelope_is_numpys_on_the_live_nodes():
    rng = np.random.default_rng(6)
    node_idx = rng.permutation(300)[:120].astype(np.intp)
    live = np.sort(rng.choice(120, 70, replace=False)).astype(np.intp)
    w_min, w_max = rng.standard_normal(120), rng.standard_normal(120) + 1.0
    step_min = np.zeros(120, dtype=np.intp)
    ref = w_min.copy(), w_max.copy(), step_min.copy()
    for i in range(1, 6):
        ue = rng.standard_normal(301)
        envelope(ue, node_idx, live, w_min, w_max, step_min, i)
        w = ue[node_idx[live]]
        lower = w < ref[0][live]
        ref[0][live[lower]] = w[lower]
        ref[2][live[lower]] = i
        ref[1][live] = np.maximum(ref[1][live], w)
    assert np.array_equal(w_min, ref[0]) and np.array_equal(w_max, ref[1])
    assert np.array_equal(step_min, ref[2]) and step_min.any()


def test_the_windowed_differences_are_rows_at_and_put():
    rng = np.random.default_rng(7)
    n_rows, n_steps, n_cols = 40, 500, 60
    first = rng.integers(0, n_steps - n_cols, n_rows)
    ia, ib = rng.integers(0, 100, n_rows), rng.integers(0, 100, n_rows)
    fast, ref = WindowedRows(first, n_cols, n_steps), WindowedRows(first, n_cols, n_steps)
    for i in range(n_steps + 1):
        ue = rng.standard_normal(101)
        put_differences(fast, i, ue, ia, ib)
        rows = ref.rows_at(i)
        ref.put(i, rows, ue[ia[rows]] - ue[ib[rows]])
    assert np.array_equal(fast.data, ref.data) and np.abs(ref.data).min() > 0.0
