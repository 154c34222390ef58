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
