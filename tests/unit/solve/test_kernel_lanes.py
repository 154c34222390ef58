"""The two-lane row of the product (:mod:`ocl_sim.solve.kernel_lanes`) against the scalar sums
the kernels formed before it: the same numbers to the bit."""

from __future__ import annotations

import numba
import numpy as np
import pytest
from numba.core.errors import TypingError

from ocl_sim.solve.kernel_lanes import row_sum


def _compiled(k: int):
    """A compiled loop over the rows calling :func:`row_sum` with a literal tuple of ``k``."""
    cols = ", ".join(f"cols[i, {j}]" for j in range(k))
    src = (
        "def f(mc, pmc, cols, out):\n"
        "    for i in range(cols.shape[0]):\n"
        f"        out[i] = row_sum(mc, {2 * k} * i, pmc, ({cols},))\n"
    )
    ns: dict = {"row_sum": row_sum}
    exec(src, ns)  # noqa: S102 - a test's own generated source, as the kernels' is
    return numba.njit(ns["f"])


def _scalar(dM, dC, pM, pC, cols):
    """The kernels' scalar sums: M's and C's terms each in two halves, left to right, then
    ``(sm0 + sm1) + (sc0 + sc1)``, in Python floats (IEEE double, no fused operations)."""
    n, k = cols.shape
    half = (k + 1) // 2
    out = np.empty(n)
    for i in range(n):

        def part(d, p, a, b, i=i):
            s = None
            for j in range(a, b):
                t = float(d[i, j]) * float(p[cols[i, j]])
                s = t if s is None else s + t
            return 0.0 if s is None else s

        sm = part(dM, pM, 0, half) + part(dM, pM, half, k)
        sc = part(dC, pC, 0, half) + part(dC, pC, half, k)
        out[i] = sm + sc
    return out


@pytest.mark.parametrize("k", [1, 2, 3, 5, 6, 8])
@pytest.mark.parametrize("col_type", [np.uint32, np.int64])
def test_row_sum_is_the_scalar_sum_to_the_bit(k, col_type):
    rng = np.random.default_rng(k)
    n = 200
    # magnitudes over many decades, so that the order of the additions shows in the last bits
    dM = rng.standard_normal((n, k)) * 10.0 ** rng.integers(-8, 8, (n, k))
    dC = rng.standard_normal((n, k)) * 10.0 ** rng.integers(-8, 8, (n, k))
    pM, pC = rng.standard_normal(n) * 1e3, rng.standard_normal(n) * 1e-3
    cols = rng.integers(0, n, (n, k)).astype(col_type)
    mc = np.empty((n, 2 * k))
    mc[:, 0::2], mc[:, 1::2] = dM, dC
    pmc = np.empty(2 * n)
    pmc[0::2], pmc[1::2] = pM, pC
    out = np.empty(n)
    _compiled(k)(mc.reshape(-1), pmc, cols, out)
    assert np.array_equal(out, _scalar(dM, dC, pM, pC, cols))


def test_row_sum_refuses_a_strided_vector():
    @numba.njit
    def f(mc, pmc):
        return row_sum(mc, 0, pmc, (0,))

    with pytest.raises(TypingError, match="contiguous 1-D float64"):
        f(np.ones(2), np.ones(4)[::2])


@pytest.mark.parametrize("n", [1, 2, 7, 1000])
@pytest.mark.parametrize("with_velocity", [False, True])
def test_recurrence_in_pairs_is_the_recurrence_to_the_bit(n, with_velocity):
    from ocl_sim.solve.compiled_step import recur, recur_pairs

    rng = np.random.default_rng(n)
    u = rng.standard_normal(n + 1) * 1e-2  # the ground entry last, as the steps' vector
    pM, pC = rng.standard_normal(n) * 1e4, rng.standard_normal(n)
    pmc = np.empty(2 * n)
    pmc[0::2], pmc[1::2] = pM, pC
    v_ref, v = np.zeros(n), np.zeros(n)
    args = (1234.5, 4.5e6, 2000.0, 4000.0, with_velocity)  # c1, 4 c0, d0, 2 d0
    recur(u[:n], pM, pC, v_ref, *args)
    recur_pairs(u, pmc, v, *args)
    assert np.array_equal(pmc[0::2], pM)
    assert np.array_equal(pmc[1::2], pC)
    assert np.array_equal(v, v_ref)
