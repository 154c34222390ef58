"""Passes over the line's vectors in a time step, one compiled loop each (numba).

In the average-acceleration scheme (α = 0) the predictor vectors of the next step recur from
this step's (:func:`ocl_sim.solve.stepper._newmark_update`): ``pM ← 4 c0 u − pM − c1 pC`` and
``pC ← 2 d0 u − pC`` (and ``v = d0 u − pC`` where a monitor needs the velocity). As five BLAS
calls that is five passes over the line's vectors; :func:`newmark_recurrence` makes one. The
same operations in the same order per entry, without the fused multiply-add that OpenBLAS's
``daxpy`` uses on some lengths: the two agree to round-off.

The recorder's envelope of the section's contact-wire nodes
(:class:`~ocl_sim.solve.recording.SectionRecord`) is four fancy-indexed numpy calls on the
nodes that move; :func:`envelope` is one loop with the same comparisons (the same values: a
minimum and a maximum do not round). :func:`put_differences` writes the step's column of
histories kept over windows (:class:`~ocl_sim.solve.history.WindowedRows`: the droppers'
elongations) without the two binary searches and fancy indexing from Python (the same
differences: the same values).
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from ocl_sim.solve.kernel_lanes import recur_two

__all__ = ["envelope", "newmark_recurrence", "put_differences", "recur", "recur_pairs"]


@numba.njit(cache=True, nogil=True)
def recur(u, pM, pC, v, c1, c4, d0, d2, with_velocity):  # pragma: no cover - compiled
    """The loop of :func:`newmark_recurrence` (``c4 = 4 c0``, ``d2 = 2 d0``), for compiled
    callers."""
    for i in range(u.size):
        x = u[i]
        pc = pC[i]
        if with_velocity:
            v[i] = x * d0 - pc
        pM[i] = (-pM[i] - c1 * pc) + c4 * x
        pC[i] = -pc + d2 * x


@numba.njit(cache=True, nogil=True)
def recur_pairs(u, pmc, v, c1, c4, d0, d2, with_velocity):  # pragma: no cover - compiled
    """:func:`recur` on the vectors stored in pairs, ``pmc[2 i] = pM_i``, ``pmc[2 i + 1] =
    pC_i`` (:mod:`ocl_sim.solve.kernel_lanes`), two entries at a time on four lanes
    (:func:`~ocl_sim.solve.kernel_lanes.recur_two`): the same operations per entry, so the
    same numbers; ``u`` holds at least ``pmc.size // 2`` entries."""
    n = pmc.size // 2
    if with_velocity:  # from pC before it recurs
        for i in range(n):
            v[i] = u[i] * d0 - pmc[2 * i + 1]
    for j in range(0, n - 1, 2):
        recur_two(pmc, j, u, c1, c4, d2)
    if n % 2:
        i = n - 1
        x = u[i]
        pc = pmc[2 * i + 1]
        pmc[2 * i] = (-pmc[2 * i] - c1 * pc) + c4 * x
        pmc[2 * i + 1] = -pc + d2 * x


def newmark_recurrence(
    u: NDArray[np.float64],
    pM: NDArray[np.float64],
    pC: NDArray[np.float64],
    v: NDArray[np.float64],
    c0: float,
    c1: float,
    d0: float,
    with_velocity: bool,
) -> None:
    """``v = d0 u − pC`` (if ``with_velocity``), ``pM ← 4 c0 u − pM − c1 pC``, ``pC ← 2 d0 u −
    pC``, in place, in one pass (``c0 = 1/(β Δt²)``, ``c1 = 1/(β Δt)``, ``d0 = γ/(β Δt)``)."""
    recur(u, pM, pC, v, c1, 4.0 * c0, d0, 2.0 * d0, with_velocity)


@numba.njit(cache=True, nogil=True)
def _envelope(ue, node_idx, live, w_min, w_max, step_min, i):  # pragma: no cover - compiled
    for t in range(live.size):
        j = live[t]
        w = ue[node_idx[j]]
        if w < w_min[j]:
            w_min[j] = w
            step_min[j] = i
        if w > w_max[j]:
            w_max[j] = w


def envelope(
    ue: NDArray[np.float64],
    node_idx: NDArray[np.intp],
    live: NDArray[np.intp],
    w_min: NDArray[np.float64],
    w_max: NDArray[np.float64],
    step_min: NDArray[np.intp],
    i: int,
) -> None:
    """For the nodes ``live``: ``w = ue[node_idx]``; where ``w < w_min`` it becomes the minimum
    and ``step_min`` the step ``i``; ``w_max = max(w_max, w)`` (in place)."""
    _envelope(ue, node_idx, live, w_min, w_max, step_min, i)


@numba.njit(cache=True, nogil=True)
def _put_differences(  # pragma: no cover - compiled
    data, first_step, order, first_sorted, end_sorted, i, ue, ia, ib
):
    a = np.searchsorted(end_sorted, i, side="right")
    b = np.searchsorted(first_sorted, i, side="right")
    for t in range(a, b):
        r = order[t]
        data[r, i - first_step[r]] = ue[ia[r]] - ue[ib[r]]


def put_differences(rows, i: int, ue: NDArray[np.float64], ia, ib) -> None:
    """Step ``i`` of the windowed histories ``rows`` (a
    :class:`~ocl_sim.solve.history.WindowedRows` that does not keep the whole record): the row
    ``r`` whose window holds the step gets ``ue[ia[r]] − ue[ib[r]]``."""
    _put_differences(
        rows.data, rows.first_step, rows.order, rows.first_sorted, rows.end_sorted, i, ue,
        ia, ib,
    )  # fmt: skip
