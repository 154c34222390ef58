"""The arrays the compiled kernels read (:mod:`ocl_sim.solve.kernels`).

:class:`RowProduct` holds ``S = [M C]`` row by row for the product formed in the forward sweep;
:class:`Part` a factor's coefficients cut into segments of a narrow and the full width
(:func:`lower_level`, :mod:`ocl_sim.solve.kernel_source`). Only the time depends on how the rows
are cut: every cut gives the same numbers.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
from numpy.typing import NDArray

__all__ = ["LATENCY_WIDTH", "MIN_SEGMENT_ROWS", "RowProduct", "lower_level"]

FloatArray = NDArray[np.float64]


class Part:
    """One independent substitution: the factor of a diagonal block in the kernels' layout.

    The rows are cut into segments (:mod:`ocl_sim.solve.kernel_source`): runs of at least
    :data:`MIN_SEGMENT_ROWS` rows whose band in the factor is at most ``lo`` wide (level 0),
    the others at ``kd`` (level 1); separately for the forward sweep (the row's band) and the
    backward one (the column's). Each level's coefficients are stored row after row, each over
    the diagonal of its row of ``L``: ``Rlo/Rhi[q, k] = L[i, i − 1 − k] / L_ii``,
    ``Clo/Chi[q, k] = L[r + 1 + k, r] / L_{r+1+k, r+1+k}``; with one level (``lo = kd``) the
    backward sweep reads the forward's rows instead (``Chi`` is ``Rhi``, padded with ``kd`` zero
    rows: ``Chi[r, k] = Rhi[r + 1 + k, k]``), one copy of the factor.

    So scaled, a row of ``L y = b`` is ``y_i = b_i / L_ii − Σ_k Rhi[i, k] y_{i−1−k}`` and one of
    ``Lᵀ x = y``, in ``x̃_r = L_rr x_r``, ``x̃_r = y_r − Σ_k Chi[r, k] x̃_{r+1+k}``: the chain
    from one row to the next is one multiply and one subtraction (:mod:`kernel_source`), and
    ``x = x̃ / L_rr`` is taken on the way out.
    """

    def __init__(self, cb: FloatArray, kd: int, lo: int) -> None:
        if cb.shape[0] < kd + 1:  # a block of smaller half-bandwidth: pad with zeros
            cb = np.vstack([cb, np.zeros((kd + 1 - cb.shape[0], cb.shape[1]))])
        m = cb.shape[1]
        self.invd = 1.0 / cb[0]
        # R[i, k] = L[i, i − 1 − k] / L_ii; with one level, kd rows of zeros after (below)
        R = np.zeros((m + kd if lo == kd else m, kd))
        for k in range(kd):
            R[k + 1 : m, k] = cb[k + 1, : m - k - 1]
        R[:m] *= self.invd[:, None]  # each row over its diagonal (see the class)
        if lo == kd:  # one level: the backward sweep reads the forward's rows (kernel_source)
            # L[r + 1 + j, r] / L[r + 1 + j, r + 1 + j] = R[r + 1 + j, j]
            self.Rlo, self.Rhi, self.fseg = _levels(R, lo)
            self.fseg[:, 1] = m  # the padding rows are not substituted
            self.Clo, self.Chi, self.bseg = self.Rlo, self.Rhi, self.fseg
        else:
            # C[r, k] = L[r + 1 + k, r] / L[r + 1 + k, r + 1 + k]
            C = np.ascontiguousarray(cb[1:].T)
            for k in range(kd):
                C[: m - k - 1, k] *= self.invd[k + 1 :]
            self.Rlo, self.Rhi, self.fseg = _levels(R, lo)
            self.Clo, self.Chi, self.bseg = _levels(C, lo)
        self.y = np.zeros(m + 2 * kd)  # kd zeros before and after the unknowns

    @property
    def args(self) -> tuple:
        return self.Rlo, self.Rhi, self.fseg, self.Clo, self.Chi, self.bseg, self.invd, self.y


#: Shortest run of narrow rows substituted by the narrow kernel (a switch costs a few rows).
MIN_SEGMENT_ROWS = 16
#: Width below which a row costs no less (the kernels wait on the chain from row to row: rows of
#: 4 to 9 terms took 191–221 µs per 18 000, of 17 terms 423 µs, docs/benchmarks.md).
LATENCY_WIDTH = 8


def _band_width(T: FloatArray) -> NDArray[np.intp]:
    """Terms of each row of ``T`` up to its last nonzero (``T[q, k]``, ``k`` the distance)."""
    nz = T != 0.0
    last = T.shape[1] - np.argmax(nz[:, ::-1], axis=1)
    return np.where(nz.any(axis=1), last, 0)


def lower_level(cb: FloatArray) -> int:
    """The narrower kernel's width for a factor (``cb`` in band storage): the ``lo`` whose
    segments (:func:`_levels`) cost least, a row counting ``max(width, LATENCY_WIDTH)`` and a
    segment :data:`MIN_SEGMENT_ROWS` rows (``kd`` itself where no narrower one pays). Only the
    time depends on it: every level gives the same numbers."""
    kd, m = cb.shape[0] - 1, cb.shape[1]
    if kd <= LATENCY_WIDTH:  # every row costs the same: one level
        return kd
    width = np.zeros(m, dtype=np.intp)  # the band of row i: the farthest d with L[i, i − d] ≠ 0
    for d in range(1, kd + 1):
        width[np.flatnonzero(cb[d, : m - d] != 0.0) + d] = d
    best, best_cost = kd, None
    for lo in range(kd, 0, -1):  # the widest first: a tie keeps one level
        narrow = _narrow(width, lo, kd)
        segments = 1 + int(np.count_nonzero(np.diff(narrow.astype(np.int8))))
        rows = np.where(narrow, max(lo, LATENCY_WIDTH), max(kd, LATENCY_WIDTH)).sum()
        cost = int(rows) + MIN_SEGMENT_ROWS * segments
        if best_cost is None or cost < best_cost:
            best, best_cost = lo, cost
    return best


def _narrow(width: NDArray[np.intp], lo: int, kd: int) -> NDArray[np.bool_]:
    """Rows run by the narrow kernel: runs of at least :data:`MIN_SEGMENT_ROWS` rows of at
    most ``lo`` terms."""
    narrow = width <= lo if lo < kd else np.zeros(width.size, dtype=bool)
    edges = np.flatnonzero(np.diff(narrow.astype(np.int8))) + 1
    starts, ends = np.r_[0, edges], np.r_[edges, width.size]
    short = narrow[starts] & (ends - starts < MIN_SEGMENT_ROWS)
    if short.any():
        mark = np.zeros(width.size + 1, dtype=np.int64)
        mark[starts[short]] += 1
        mark[ends[short]] -= 1
        narrow &= np.cumsum(mark[:-1]) == 0
    return narrow


def _levels(T: FloatArray, lo: int):
    """``T``'s rows cut into segments of the narrow (level 0) and the full width (level 1):
    the narrow level's and the full level's coefficients and the table ``[start, end, level,
    offset]`` of the segments."""
    m, kd = T.shape
    if lo >= kd:  # one level: every row at the full width, in one segment
        return np.zeros((0, lo)), T, np.array([[0, m, 1, 0]], dtype=np.int64)
    narrow = _narrow(_band_width(T), lo, kd)
    edges = np.flatnonzero(np.diff(narrow.astype(np.int8))) + 1
    starts, ends = np.r_[0, edges], np.r_[edges, m]
    level = np.where(narrow[starts], 0, 1)
    offset = np.zeros(starts.size, dtype=np.int64)
    for lv in (0, 1):
        sel = level == lv
        sizes = (ends - starts)[sel]
        offset[sel] = np.cumsum(sizes) - sizes
    seg = np.stack([starts, ends, level, offset], axis=1).astype(np.int64)
    Tlo = np.ascontiguousarray(T[narrow, :lo]) if lo < kd else np.zeros((0, lo))
    Thi = np.ascontiguousarray(T[~narrow])
    return Tlo, Thi, seg


class RowProduct:
    """``M p_M + C p_C`` row by row, for :meth:`CompiledSubstitution.solve_product`.

    Each row keeps the columns where ``M`` or ``C`` has an entry (ascending, padded with the
    row's own index and zero coefficients to the longest row's ``k``) and the coefficients of
    both on them, stored ``(n, k)``. A row's sum runs over ``M``'s terms and then ``C``'s in
    ascending column, as scipy's CSR product of ``[M C]`` does; the terms of the union that one
    matrix lacks add an exact zero.

    Parameters
    ----------
    indptr, indices, data
        ``S = [M C]`` in CSR with sorted indices, shape ``(n, 2 n)``.
    n
        Rows (and columns of each block).
    """

    #: Longest row for which kernels are generated (the solver's lines have 5 or 6).
    MAX_ENTRIES = 24

    def __init__(self, indptr, indices, data, n: int) -> None:
        count = np.diff(indptr)
        rows = np.repeat(np.arange(n, dtype=np.int32), count)
        in_m = indices < n
        self.n = n
        self._reach: int | None = None
        m_rows, m_cols, c_cols = rows[in_m], indices[in_m], indices[~in_m] - n
        count_m = np.bincount(m_rows, minlength=n)
        if np.array_equal(2 * count_m, count) and np.array_equal(m_cols, c_cols):
            # M and C of the same pattern (the solver's lines): row after row, M's entries and
            # then C's on the same columns
            self._fill(count_m, m_rows, m_cols, data[in_m], data[~in_m])
            return
        col_line = np.where(in_m, indices, indices - n).astype(np.int64)
        key = np.unique(rows * np.int64(n + 1) + col_line)  # the union, by row and column
        u_row, u_col = key // (n + 1), key % (n + 1)
        at = np.searchsorted(key, rows * np.int64(n + 1) + col_line)
        dM, dC = np.zeros(key.size), np.zeros(key.size)
        dM[at[in_m]] = data[in_m]
        dC[at[~in_m]] = data[~in_m]
        self._fill(np.bincount(u_row, minlength=n), u_row, u_col, dM, dC)

    def _fill(self, count, rows, cols, dM, dC) -> None:
        """The ``(n, k)`` arrays from the union's entries, sorted by row and column (each
        row's ``k`` entries side by side: three streams for the forward sweep to read)."""
        n = self.n
        self.k = k = int(count.max(initial=1))
        flat = np.arange(rows.size) - np.repeat(np.cumsum(count) - count, count)
        flat += rows * k  # position (row, place in the row) in the (n, k) arrays
        diagonal = cols == rows
        self._diagonal_places = np.full(n, -1, dtype=np.intp)  # −1: no diagonal entry
        self._diagonal_places[rows[diagonal]] = flat[diagonal] - rows[diagonal] * k
        cols_flat = np.repeat(np.arange(n, dtype=np.uint32), k)
        cols_flat[flat] = cols
        self.cols = cols_flat.reshape(n, k)
        self.dM = np.zeros(n * k)
        self.dM[flat] = dM
        self.dM = self.dM.reshape(n, k)
        self.dC = np.zeros(n * k)
        self.dC[flat] = dC
        self.dC = self.dC.reshape(n, k)

    @cached_property
    def mc(self) -> FloatArray:
        """The coefficients in pairs ``(M_ij, C_ij)``, row after row, flat (``mc[2 k i + 2 j]``
        and the next entry: the row's ``j``-th place), as the kernels read them
        (:func:`~ocl_sim.solve.kernel_lanes.row_sum`); built on first use from :attr:`dM` and
        :attr:`dC`, which must not change after."""
        mc = np.empty((self.n, 2 * self.k))
        mc[:, 0::2] = self.dM
        mc[:, 1::2] = self.dC
        return mc.reshape(-1)

    @property
    def usable(self) -> bool:
        """Whether kernels are generated for rows this long."""
        return self.k <= self.MAX_ENTRIES

    def rows(
        self,
        lo: int,
        hi: int,
        diagonal_C: FloatArray | None = None,
        keep: NDArray[np.intp] | None = None,
    ) -> RowProduct:
        """The product of the diagonal block ``[lo, hi)`` of ``M`` and ``C`` (a window of the
        line, :mod:`ocl_sim.solve.window`), with ``diagonal_C`` added to ``C``'s diagonal there.

        The rows keep their ``k`` places: an entry whose column lies outside the block becomes
        an exact zero on the row's own column, so that each row's sum adds the block's terms in
        the same order, and exact zeros between them — the same numbers to the bit as the
        product of the block's own ``[M C]`` (its entries ``C_ii + diagonal_C_i`` included).
        ``keep``: only these rows of the block (local, ascending: the kept DOFs of a condensed
        window, :mod:`ocl_sim.solve.condensed_blocks`), their columns still the block's.
        """
        n, reach = hi - lo, self.reach()
        if keep is None:
            at = np.arange(lo, hi)
            cols = self.cols[lo:hi].copy()
            dM, dC = self.dM[lo:hi].copy(), self.dC[lo:hi].copy()
            # only rows within the band's width of the block's ends reach outside it
            edge = np.unique(np.r_[np.arange(min(reach, n)), np.arange(max(n - reach, 0), n)])
        else:
            at = lo + keep  # np.take: five times faster than fancy indexing here
            cols = np.take(self.cols, at, axis=0)
            dM, dC = np.take(self.dM, at, axis=0), np.take(self.dC, at, axis=0)
            edge = np.flatnonzero((keep < reach) | (keep >= n - reach))
        if edge.size:
            outside = (cols[edge] < lo) | (cols[edge] >= hi)
            own = np.broadcast_to(at[edge].astype(np.uint32)[:, None], outside.shape)
            cols[edge] = np.where(outside, own, cols[edge])
            dM[edge] = np.where(outside, 0.0, dM[edge])
            dC[edge] = np.where(outside, 0.0, dC[edge])
        places = self._diagonal_places[lo:hi] if keep is None else self._diagonal_places[at]
        if diagonal_C is not None:
            r = np.arange(at.size)
            if np.any(places < 0):
                raise ValueError("a row of the block has no diagonal entry")
            dC[r, places] = dC[r, places] + (diagonal_C if keep is None else diagonal_C[keep])
        cols -= np.uint32(lo)
        out = RowProduct.__new__(RowProduct)
        out.n, out.k, out.cols, out.dM, out.dC = at.size, self.k, cols, dM, dC
        out._diagonal_places, out._reach = places, None
        return out

    def reach(self) -> int:
        """The farthest any row's column lies from the row (computed once)."""
        if self._reach is None:
            rows = np.arange(self.n, dtype=np.int64)[:, None]
            self._reach = int(np.abs(self.cols.astype(np.int64) - rows).max(initial=0))
        return self._reach
