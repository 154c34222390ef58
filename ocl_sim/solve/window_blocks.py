"""A window's effective matrix and row product cut from the whole line's (the window's moves).

Why
---
Each move of the window (:mod:`ocl_sim.solve.window`) needs the band of its effective matrix
``c0 M + w d0 C + w K`` (to factorise) and the rows of ``[M C]`` (the product formed in the
forward sweep, :class:`~ocl_sim.solve.kernel_layout.RowProduct`), ``C`` with the absorbing
zones on its diagonal. Assembled from the window's sparse sub-matrices they took about 6 of a
move's 15 ms on annexA_id2 (docs/benchmarks.md): sparse sums, a conversion to band storage,
``[M C]`` stacked and sorted.

What
----
:class:`LineBlocks` holds the whole line's band and row product, built once per run; a
window's are cut from them: the columns ``[lo, hi)`` of the band with the terms that couple to
DOFs beyond ``hi`` set to zero, the rows ``[lo, hi)`` of the product with the terms outside
the window as exact zeros, and on the absorbing zones' DOFs the diagonal computed again from
``C_ii + σ_i m_ii`` in the same operations as the sparse sums. The factor, and each step's
numbers, are the same to the bit as from the window's own sub-matrices
(``tests/unit/solve/test_window.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ocl_sim.solve.banded import lower_band_and_pattern
from ocl_sim.solve.kernel_layout import RowProduct
from ocl_sim.solve.line_system import LineSystem
from ocl_sim.solve.settings import HHTCoefficients

__all__ = ["LineBlocks"]

FloatArray = NDArray[np.float64]


@dataclass(eq=False)
class LineBlocks:
    """The whole line's effective matrix in band storage and its row product.

    Attributes
    ----------
    band
        ``c0 M + w d0 C + w K`` in LAPACK's lower band storage, shape ``(kd + 1, n)``.
    stored
        Where that matrix has a stored entry (the band of a window is that of its entries).
    product
        ``[M C]`` row by row (no absorbing zone).
    diagonals
        The diagonals of ``M``, ``C`` and ``K``.
    coef
        ``c0``, ``w d0``, ``w``: the effective matrix's weights.
    """

    band: FloatArray
    stored: NDArray[np.bool_]
    product: RowProduct
    diagonals: tuple[FloatArray, FloatArray, FloatArray]
    coef: tuple[float, float, float]

    @classmethod
    def build(cls, coef: HHTCoefficients, line: LineSystem) -> LineBlocks | None:
        """The blocks of ``line``, or ``None`` where the fast scheme's product does not apply
        (HHT-α: its right-hand side has ``K``; rows too long for the kernels)."""
        if coef.alpha != 0.0:
            return None
        S = sp.hstack([line.M, line.C]).tocsr()
        S.sum_duplicates()
        product = RowProduct(S.indptr, S.indices, S.data, line.n)
        if not product.usable:
            return None
        A = coef.effective(line.M, line.C, line.K)
        band, stored = lower_band_and_pattern(A)
        diagonals = (line.M.diagonal(), line.C.diagonal(), line.K.diagonal())
        return cls(band, stored, product, diagonals, (coef.c0, coef.w * coef.d0, coef.w))

    def window_band(self, lo: int, hi: int, zone_C: FloatArray) -> FloatArray:
        """The band of the window ``[lo, hi)``'s effective matrix, ``zone_C`` (the absorbing
        zones' ``σ m``, on the window's DOFs) added to ``C``'s diagonal: what
        :func:`~ocl_sim.solve.banded.lower_band` gives for the window's own matrix."""
        n = hi - lo
        stored = self.stored[:, lo:hi]
        kd = 0
        for d in range(stored.shape[0] - 1, 0, -1):  # the farthest entry inside the window
            if stored[d, : n - d].any():
                kd = d
                break
        ab = np.array(self.band[: kd + 1, lo:hi], order="F")
        for d in range(1, kd + 1):
            ab[d, n - d :] = 0.0
        zone = np.flatnonzero(zone_C)
        if zone.size:
            c0, cd, w = self.coef
            M, C, K = (x[lo:hi][zone] for x in self.diagonals)
            ab[0, zone] = (c0 * M + cd * (C + zone_C[zone])) + w * K
        return ab

    def window_product(self, lo: int, hi: int, zone_C: FloatArray) -> RowProduct:
        """The window's ``[M C]`` row product, ``zone_C`` added to ``C``'s diagonal."""
        return self.product.rows(lo, hi, zone_C if np.any(zone_C) else None)
