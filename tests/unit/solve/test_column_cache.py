"""The least-recently-used store of columns of ``A⁻¹`` (ocl_sim.solve.banded.ColumnCache)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from ocl_sim.solve.banded import BandedCholesky, ColumnCache, ColumnCacheFullError


@pytest.fixture(scope="module")
def matrix() -> sp.csr_matrix:
    # an effective-matrix-like band: the diagonal dominates, so the columns decay fast
    n = 400
    rng = np.random.default_rng(0)
    off = 0.3 * rng.random(n - 1)
    return sp.csr_matrix(sp.diags([off, 2.0 + rng.random(n), off], [-1, 0, 1]))


@pytest.fixture(params=["compiled", "python"], autouse=True)
def path(request, monkeypatch) -> str:
    """Every test on both paths: the compiled column and slot filling, and Python's."""
    if request.param == "python":
        monkeypatch.setenv("OCL_SIM_COMPILED", "0")
    return request.param


def _column(cache: ColumnCache, slot: int) -> np.ndarray:
    out = np.zeros(cache.factor.n)
    a, z = cache.lo[slot], cache.hi[slot]
    out[a:z] = cache.store[slot, : z - a]
    return out


def test_slots_hold_the_columns_and_repeat_without_recomputing(matrix):
    inv = np.linalg.inv(matrix.toarray())
    cache = ColumnCache(BandedCholesky(matrix), capacity=8)
    dofs = np.array([5, 200, 399, 0])
    slots = cache.slots(dofs)
    for d, s in zip(dofs, slots, strict=True):
        np.testing.assert_allclose(_column(cache, s), inv[:, d], atol=1e-15)
        assert cache.slot_of[d] == s and cache.owner[s] == d
    cache.tick()
    again = cache.slots(np.array([200, 5, 200]))  # hits, a repeated DOF included
    assert list(again) == [slots[1], slots[0], slots[1]]
    assert cache.computed == 4 and cache.evictions == 0


def test_the_least_recently_used_column_is_evicted(matrix):
    cache = ColumnCache(BandedCholesky(matrix), capacity=3)
    cache.slots(np.array([10, 20, 30]))
    cache.tick()
    cache.slots(np.array([10, 30]))  # 20 is now the least recently used
    cache.tick()
    s = cache.slots(np.array([40]))
    assert cache.owner[s[0]] == 40 and cache.slot_of[20] == -1 and cache.evictions == 1
    assert {int(cache.owner[k]) for k in range(3)} == {10, 30, 40}


def test_more_columns_in_one_step_than_slots_is_an_error(matrix):
    cache = ColumnCache(BandedCholesky(matrix), capacity=2)
    with pytest.raises(ColumnCacheFullError):
        cache.slots(np.array([1, 2, 3]))


def test_the_compiled_sum_of_columns_is_the_python_loop_to_the_bit(monkeypatch):
    # columns of many lengths (BLAS may fuse multiply and add or not, by the length), a zero
    # coefficient (skipped) and a repeated slot: both paths call the same daxpy in order
    rng = np.random.default_rng(3)
    n = 3000
    diag = 4.0 + rng.random(n)
    cache = ColumnCache(BandedCholesky(sp.csr_matrix(sp.diags(diag))), capacity=40)
    cache.store = rng.standard_normal((40, 700))
    cache.lo = rng.integers(0, n - 700, 40)
    cache.hi = cache.lo + rng.integers(1, 700, 40)
    slots = np.r_[rng.integers(0, 40, 30), 7, 7]
    coef = rng.standard_normal(slots.size)
    coef[3] = 0.0
    u0 = rng.standard_normal(n)
    compiled = u0.copy()
    cache.add_to(compiled, slots, coef)
    monkeypatch.setenv("OCL_SIM_COMPILED", "0")
    plain = u0.copy()
    cache.add_to(plain, slots, coef)
    expected = u0.copy()
    for s, c in zip(slots, coef, strict=True):
        expected[cache.lo[s] : cache.hi[s]] += c * cache.store[s, : cache.hi[s] - cache.lo[s]]
    np.testing.assert_allclose(plain, expected, rtol=0, atol=1e-13)
    assert np.array_equal(compiled, plain)


@pytest.mark.parametrize("k", [0, 3, 150, 398, 399])
def test_the_compiled_column_is_lapacks_on_the_same_window(matrix, k, monkeypatch):
    # the same substitutions row by row and the same stopping rule: the same window, and the
    # values to the round-off of a substitution of a few hundred rows
    factor = BandedCholesky(matrix)
    lo, hi, x = factor.column(k, 4)
    monkeypatch.setenv("OCL_SIM_COMPILED", "0")
    lo_ref, hi_ref, x_ref = factor.column(k, 4)
    assert (lo, hi) == (lo_ref, hi_ref) and hi - lo < matrix.shape[0]
    np.testing.assert_allclose(x, x_ref, rtol=0, atol=1e-14 * np.abs(x_ref).max())
