"""Sums of columns by scipy's own BLAS, called from a compiled loop (numba).

:meth:`~ocl_sim.solve.banded.ColumnCache.add_to` adds a few dozen scaled columns of ``A⁻¹`` to
the line's displacement in every iteration of a step's small system; one call of scipy's
``daxpy`` from Python costs more than the sum itself. :func:`add_columns` runs the same loop
compiled and calls the same routine — ``daxpy`` of the BLAS scipy is built with, through
``scipy.linalg.cython_blas`` — so every column is added with the same arithmetic (that BLAS
may fuse the multiply and the add or not, by the length; the numbers are the same to the bit).
The routine is passed to the loop as an argument, not held as a global, so that numba can keep
the machine code in its cache.
"""

from __future__ import annotations

import ctypes

import numba
import numpy as np
from numba.extending import get_cython_function_address
from numpy.typing import NDArray

__all__ = ["add_columns"]

_vp = ctypes.c_void_p
#: ``daxpy(n, a, x, incx, y, incy)`` of scipy's BLAS (every argument by reference).
_DAXPY = ctypes.CFUNCTYPE(None, _vp, _vp, _vp, _vp, _vp, _vp)(
    get_cython_function_address("scipy.linalg.cython_blas", "daxpy")
)


@numba.njit(nogil=True, cache=True)
def _add_columns(axpy, u, store, lo, hi, slots, coef):  # pragma: no cover - compiled
    n = np.zeros(1, np.int32)
    one = np.ones(1, np.int32)
    a = np.zeros(1)
    for t in range(slots.size):
        c = coef[t]
        if c != 0.0:
            s = slots[t]
            first, end = lo[s], hi[s]
            n[0] = end - first
            a[0] = c
            axpy(n.ctypes, a.ctypes, store[s].ctypes, one.ctypes, u[first:end].ctypes, one.ctypes)


def add_columns(
    u: NDArray[np.float64],
    store: NDArray[np.float64],
    lo: NDArray[np.intp],
    hi: NDArray[np.intp],
    slots: NDArray[np.intp],
    coef: NDArray[np.float64],
) -> None:
    """``u[lo_s:hi_s] += coef_i · store[s, :hi_s − lo_s]`` for ``s = slots_i``, in order, by
    ``daxpy`` (``u`` and ``store`` C-contiguous)."""
    _add_columns(_DAXPY, u, store, lo, hi, slots, coef)
