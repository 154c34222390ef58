"""A column of ``A⁻¹`` on the window where it is not negligible, compiled (numba).

:meth:`~ocl_sim.solve.banded.BandedCholesky.column` solves ``L y = e_k`` on rows ``k … hi`` and
``Lᵀ x = y`` on rows ``lo … hi`` and doubles the window until the edges of ``x`` (and the
lower edge of ``y``) fall below the tolerance. As LAPACK calls from Python with the checks in
numpy that is ≈ 40–70 µs a column, and the moving contact needs about one new column per time
step. :func:`column` is the same algorithm in one compiled call: the same substitutions row by
row (LAPACK's band storage ``factor[d, j] = L[j + d, j]``), the same window and stopping rule,
so it returns the same window and the same values to round-off.

:func:`fill_slot` puts a column into a :class:`~ocl_sim.solve.banded.ColumnCache`'s store the
way :meth:`ColumnCache._fill` does (a free slot, else the least recently used one, never one
used in this step), so that the compiled small system (:mod:`ocl_sim.solve.compiled_active_set`)
fills the cache without returning to Python.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

__all__ = ["FULL", "TOO_WIDE", "column", "fill_slot"]

#: Returns of :func:`fill_slot` other than a slot: every slot used in this step; a column wider
#: than the slots (a static stiffness: the store must grow, in Python).
FULL, TOO_WIDE = -1, -2


@numba.njit(cache=True, nogil=True)
def _column(factor, k, w, tol):  # pragma: no cover - compiled
    kd = factor.shape[0] - 1
    n = factor.shape[1]
    while True:
        lo, hi = max(0, k - w), min(n, k + w)
        x = np.zeros(hi - lo)
        ymax = 0.0
        yedge_max = 0.0
        for i in range(k, hi):  # L y = e_k on rows k … hi (y stored in x[o:])
            s = 1.0 if i == k else 0.0
            for j in range(max(k, i - kd), i):
                s -= factor[i - j, j] * x[j - lo]
            yi = s / factor[0, i]
            x[i - lo] = yi
            ymax = max(ymax, abs(yi))
            if i >= hi - (kd + 1):
                yedge_max = max(yedge_max, abs(yi))
        for i in range(hi - 1, lo - 1, -1):  # Lᵀ x = y on rows lo … hi
            s = x[i - lo]
            for j in range(i + 1, min(hi, i + kd + 1)):
                s -= factor[j - i, i] * x[j - lo]
            x[i - lo] = s / factor[0, i]
        if lo == 0 and hi == n:
            return lo, hi, x
        edge = tol * np.abs(x).max()
        ok_hi = hi == n or (
            np.abs(x[x.size - (kd + 1) :]).max() <= edge and yedge_max <= tol * ymax
        )
        ok_lo = lo == 0 or np.abs(x[: kd + 1]).max() <= edge
        if ok_hi and ok_lo:
            return lo, hi, x
        w *= 2


def column(
    factor: NDArray[np.float64], k: int, half_width: int, tol: float
) -> tuple[int, int, NDArray[np.float64]]:
    """``(lo, hi, x)`` with ``(A⁻¹)[lo:hi, k] = x`` for the Cholesky factor ``factor`` of ``A``
    in LAPACK's lower band storage (see :meth:`~ocl_sim.solve.banded.BandedCholesky.column`:
    first half-width ``half_width``, doubled until the edges are below ``tol`` of the peak)."""
    kd = factor.shape[0] - 1
    lo, hi, x = _column(factor, int(k), max(int(half_width), 2 * (kd + 1)), float(tol))
    return int(lo), int(hi), x


@numba.njit(cache=True, nogil=True)
def fill_slot(  # pragma: no cover - compiled
    factor, half_width, tol, store, lo, hi, owner, used, slot_of, free, counts, clock, d
):
    """Column ``d`` of ``A⁻¹`` into a slot of the cache's arrays; its slot, or :data:`FULL` /
    :data:`TOO_WIDE` (nothing changed). ``free[:counts[0]]`` is the stack of free slots,
    ``counts[1]`` the evictions, ``counts[2]`` the columns computed."""
    kd = factor.shape[0] - 1
    a, b, x = _column(factor, d, max(half_width, 2 * (kd + 1)), tol)
    if b - a > store.shape[1]:
        return TOO_WIDE
    if counts[0] > 0:
        counts[0] -= 1
        s = free[counts[0]]
    else:
        s = np.argmin(used)
        if used[s] == clock:
            return FULL
        slot_of[owner[s]] = -1
        counts[1] += 1
    store[s, : b - a] = x
    lo[s], hi[s], owner[s] = a, b, d
    slot_of[d] = s
    counts[2] += 1
    return s
