"""Banded Cholesky factor of a sparse SPD matrix, and a cache of columns of its inverse.

The line's matrices couple only DOFs at neighbouring chainages. Numbered by chainage (all wires
interleaved) they are banded with a half-bandwidth of a few DOFs, and LAPACK's banded Cholesky
(``dpbtrf``/``dpbtrs``) factorises and solves them in ``O(n·kd²)`` and ``O(n·kd)``.

Columns ``A⁻¹ e_k`` are what the low-rank (Sherman–Morrison–Woodbury) corrections of the
contact and of slack droppers need. For the effective matrix of an implicit time step
(``A = M/(β Δt²) + …``) such a column decays geometrically away from ``k`` (the mass term
dominates: the influence of a load within one step reaches about ``c·Δt``); it is computed by a
forward and a back substitution with the *global* factor restricted to a window around ``k``
(rows ``i ≥ k`` of ``L y = e_k`` only involve ``y_{≥k}``; rows ``i ≥ lo`` of ``Lᵀx = y`` only
involve ``x_{≥lo}``). The window doubles until the solution at its edges is below
:data:`WINDOW_TOLERANCE` of its peak, i.e. until the truncation is at round-off level; for a
matrix whose inverse does not decay (a static stiffness) it grows to the whole vector. So every
column is exact to solver precision, at a cost of ``O(window·kd)`` instead of ``O(n·kd)``.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.linalg import lapack
from scipy.linalg.blas import daxpy

from ocl_sim.solve import kernels
from ocl_sim.solve.compiled_blas import add_columns
from ocl_sim.solve.compiled_column import FULL, fill_slot
from ocl_sim.solve.compiled_column import column as compiled_column

__all__ = [
    "BandedCholesky",
    "ColumnCache",
    "ColumnCacheFullError",
    "WINDOW_TOLERANCE",
    "lower_band",
    "lower_band_and_pattern",
]

#: Relative size of the solution at the window edges below which a column is accepted.
WINDOW_TOLERANCE = 1e-17


class ColumnCacheFullError(RuntimeError):
    """More columns are needed in one step than the column cache has slots."""

    def __init__(self, message: str = "column cache too small for the columns of one time step"):
        super().__init__(message)


def lower_band(A: sp.spmatrix) -> NDArray[np.float64]:
    """A symmetric sparse matrix's lower triangle in LAPACK's band storage, ``ab[d, j] =
    A[j + d, j]``, shape ``(kd + 1, n)`` with ``kd`` the largest ``i − j`` of its stored
    lower entries (Fortran order)."""
    return lower_band_and_pattern(A)[0]


def lower_band_and_pattern(
    A: sp.spmatrix,
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """:func:`lower_band` and, of the same shape, where ``A`` has a stored entry."""
    coo = sp.coo_matrix(A)
    lower = coo.row >= coo.col
    d, j = coo.row[lower] - coo.col[lower], coo.col[lower]
    kd = int(np.max(d, initial=0))
    ab = np.zeros((kd + 1, coo.shape[0]), order="F")
    np.add.at(ab, (d, j), coo.data[lower])
    stored = np.zeros(ab.shape, dtype=bool)
    stored[d, j] = True
    return ab, stored


class BandedCholesky:
    """``A = L Lᵀ`` of a symmetric positive definite sparse matrix in banded storage.

    Parameters
    ----------
    A
        Sparse SPD matrix, already in a banded numbering (e.g. DOFs sorted by chainage).

    Raises
    ------
    numpy.linalg.LinAlgError
        If ``A`` is not positive definite.
    """

    def __init__(self, A: sp.spmatrix) -> None:
        self._factorise(lower_band(A))

    @classmethod
    def from_band(cls, ab: NDArray[np.float64]) -> BandedCholesky:
        """The factor of a matrix given in LAPACK's lower band storage (``ab[d, j] =
        A[j + d, j]``, shape ``(kd + 1, n)``, Fortran order; kept, not copied): the same
        factor as from the sparse matrix whose :func:`lower_band` ``ab`` is."""
        self = cls.__new__(cls)
        self._factorise(ab)
        return self

    def _factorise(self, ab: NDArray[np.float64]) -> None:
        kd, n = ab.shape[0] - 1, ab.shape[1]
        cb, info = lapack.dpbtrf(ab, lower=1)
        if info != 0:
            raise np.linalg.LinAlgError(f"matrix is not positive definite (dpbtrf info={info})")
        self.n = n
        self.kd = kd
        self.factor = np.asfortranarray(cb)
        self._band: NDArray[np.float64] | None = ab  # A, for the compiled substitution's blocks
        self._compiled: kernels.CompiledSubstitution | None = None
        self._compiled_tried = False
        #: The kernels' lower level where the caller chooses it (None: the cheapest for this
        #: factor, :func:`~ocl_sim.solve.kernel_layout.lower_level`)
        self.level: int | None = None

    def solve(self, b: NDArray[np.float64]) -> NDArray[np.float64]:
        """``A⁻¹ b`` (``b`` of shape ``(n,)`` or ``(n, k)``)."""
        x, info = lapack.dpbtrs(self.factor, b, lower=1)
        if info != 0:  # pragma: no cover - only for malformed input
            raise ValueError(f"dpbtrs info={info}")
        return x

    def solve_inplace(self, b: NDArray[np.float64]) -> NDArray[np.float64]:
        """``A⁻¹ b`` overwriting a contiguous 1-D ``b`` (the time step's substitution).

        By the compiled kernels of :mod:`ocl_sim.solve.kernels` where they are available and
        the matrix has at least :data:`~ocl_sim.solve.kernels.MIN_ROWS` rows and a band (on two
        threads where the columns of ``A⁻¹`` decay within a quarter of the rows), else LAPACK's
        ``dpbtrs``; the two agree to round-off.
        """
        compiled = self.compiled()
        if compiled is not None:
            return compiled.solve_inplace(b)
        x, _ = lapack.dpbtrs(self.factor, b, lower=1, overwrite_b=1)
        return x

    def compiled(self) -> kernels.CompiledSubstitution | None:
        """The compiled substitution of this matrix (built on first use), or None where the
        kernels are off, the matrix is small or diagonal (:mod:`ocl_sim.solve.kernels`)."""
        if not self._compiled_tried:
            self._compiled_tried = True
            if self.n >= kernels.MIN_ROWS and self.kd >= 1 and kernels.available():
                self._compiled = kernels.CompiledSubstitution(
                    self._band, self.factor, self.split_margin(), self.level
                )
            self._band = None  # the blocks are factorised: A itself is no longer needed
        return self._compiled

    def split_margin(self) -> int | None:
        """Rows beyond the middle row that its column of ``A⁻¹`` needs to fall below
        :data:`WINDOW_TOLERANCE` of its peak on both sides (:meth:`column`), plus the
        half-bandwidth; ``None`` where it needs a quarter of the rows or more (the inverse
        does not decay: a static stiffness)."""
        h = self.n // 2
        lo, hi, _ = self.column(h, 16 * (self.kd + 1))
        margin = max(h - lo, hi - h) + self.kd + 1
        return margin if 4 * margin < self.n else None

    def column(self, k: int, half_width: int) -> tuple[int, int, NDArray[np.float64]]:
        """Column ``k`` of ``A⁻¹`` on a window where it is not negligible.

        Parameters
        ----------
        k
            Column index.
        half_width
            First window half-width [DOFs]; doubled until the edges are negligible.

        Returns
        -------
        lo, hi, values
            ``(A⁻¹)[lo:hi, k] = values``; the entries outside are below
            ``WINDOW_TOLERANCE`` of the peak.
        """
        n, kd, L = self.n, self.kd, self.factor
        if kernels.available():  # the same substitutions and window, compiled
            return compiled_column(L, k, half_width, WINDOW_TOLERANCE)
        w = max(int(half_width), 2 * (kd + 1))
        while True:
            lo, hi = max(0, k - w), min(n, k + w)
            y = np.zeros(hi - k)
            y[0] = 1.0
            y, _ = lapack.dtbtrs(L[:, k:hi], y, uplo="L", trans="N")
            r = np.zeros(hi - lo)
            r[k - lo :] = y[:, 0] if y.ndim == 2 else y
            x, _ = lapack.dtbtrs(L[:, lo:hi], r, uplo="L", trans="T")
            x = x.ravel()
            if lo == 0 and hi == n:
                return lo, hi, x
            edge = WINDOW_TOLERANCE * np.abs(x).max()
            yedge = WINDOW_TOLERANCE * np.abs(y).max()
            ok_hi = hi == n or (
                np.abs(x[-(kd + 1) :]).max() <= edge and np.abs(y[-(kd + 1) :]).max() <= yedge
            )
            ok_lo = lo == 0 or np.abs(x[: kd + 1]).max() <= edge
            if ok_hi and ok_lo:
                return lo, hi, x
            w *= 2


class ColumnCache:
    """Least-recently-used store of columns of ``A⁻¹`` (see :meth:`BandedCholesky.column`).

    Each column is kept on its window only: slot ``s`` holds ``(A⁻¹)[lo_s:hi_s, k_s]`` in
    ``store[s, :hi_s − lo_s]``; ``slot_of[k]`` is the slot of column ``k`` (−1: none) and
    ``evictions`` counts the columns dropped for others (a slot's owner changed). Columns wider
    than the slots (a static stiffness, whose inverse does not decay) go to a dictionary of
    full vectors.

    Parameters
    ----------
    factor
        The factorised matrix.
    capacity
        Number of windowed columns kept.
    half_width
        First window half-width of a column [DOFs]; a slot holds twice that.
    """

    def __init__(self, factor: BandedCholesky, capacity: int = 2048, half_width: int = 0) -> None:
        self.factor = factor
        self.capacity = int(capacity)
        self.half_width = min(int(half_width) or 16 * (factor.kd + 1), factor.n)
        self.width = min(2 * self.half_width, factor.n)
        # a slot is read only where its column was written (``lo``, ``hi``): no zeros needed
        self.store = np.empty((self.capacity, self.width))
        self.lo = np.zeros(self.capacity, dtype=np.intp)
        self.hi = np.zeros(self.capacity, dtype=np.intp)
        self.owner = np.full(self.capacity, -1, dtype=np.intp)
        self.used = np.zeros(self.capacity, dtype=np.int64)
        self.slot_of = np.full(factor.n + 1, -1, dtype=np.intp)  # slot of each column, or −1
        self.clock = 0
        #: the stack of free slots ``free[:counts[0]]``; evictions; columns computed
        self.free = np.arange(self.capacity - 1, -1, -1, dtype=np.intp)
        self.counts = np.array([self.capacity, 0, 0], dtype=np.int64)

    @property
    def evictions(self) -> int:
        """Columns dropped for others so far (a slot's owner changed)."""
        return int(self.counts[1])

    @property
    def computed(self) -> int:
        """Columns computed so far."""
        return int(self.counts[2])

    def tick(self) -> None:
        """Advance the LRU clock (once per time step): columns used now are kept longest."""
        self.clock += 1

    def slots(self, dofs: NDArray[np.intp]) -> NDArray[np.intp]:
        """Slots holding the columns ``dofs`` (computed where missing)."""
        out = self.slot_of[dofs]
        missing = out < 0
        if not missing.any():
            self.used[out] = self.clock
            return out
        if self.counts[0] < int(missing.sum()):  # evictions: in order, as each is needed
            slot_of, used, clock = self.slot_of, self.used, self.clock
            for i, d in enumerate(dofs.tolist()):
                s = int(slot_of[d])
                if s < 0:
                    s = self._fill(d)
                used[s] = clock
                out[i] = s
            return out
        for i in np.flatnonzero(missing).tolist():  # free slots: no column is evicted
            d = int(dofs[i])
            s = int(self.slot_of[d])  # a repeated DOF, filled a moment ago
            out[i] = s if s >= 0 else self._fill(d)
        self.used[out] = self.clock
        return out

    def entries(self, slots: NDArray[np.intp], rows: NDArray[np.intp]) -> NDArray[np.float64]:
        """``X[i, j] = (A⁻¹)[rows[j], column of slots[i]]``."""
        idx = rows[None, :] - self.lo[slots][:, None]
        inside = (idx >= 0) & (idx < (self.hi - self.lo)[slots][:, None])
        vals = self.store[slots[:, None], np.where(inside, idx, 0)]
        return np.where(inside, vals, 0.0)

    def add_to(self, u: NDArray[np.float64], slots, coef) -> None:
        """``u += Σ coef_i · column(slots_i)`` in place (``u`` contiguous): by the compiled loop
        of :mod:`ocl_sim.solve.compiled_blas` where the kernels are on (the same ``daxpy``
        calls, so the same numbers), else from Python."""
        store, lo, hi = self.store, self.lo, self.hi
        if kernels.available():
            add_columns(u, store, lo, hi, np.asarray(slots, dtype=np.intp), np.asarray(coef))
            return
        for s, c in zip(slots.tolist(), coef.tolist(), strict=True):
            if c != 0.0:
                a, z = lo[s], hi[s]
                daxpy(store[s, : z - a], u[a:z], a=c)

    def _fill(self, d: int) -> int:
        if kernels.available():
            s = fill_slot(
                self.factor.factor, self.half_width, WINDOW_TOLERANCE, self.store, self.lo,
                self.hi, self.owner, self.used, self.slot_of, self.free, self.counts,
                self.clock, d,
            )  # fmt: skip
            if s >= 0:
                return int(s)
            if s == FULL:
                raise ColumnCacheFullError()
        counts = self.counts
        if counts[0] > 0:
            counts[0] -= 1
            s = int(self.free[counts[0]])
        else:
            s = int(np.argmin(self.used))
            if self.used[s] == self.clock:
                raise ColumnCacheFullError()
            self.slot_of[self.owner[s]] = -1
            counts[1] += 1
        lo, hi, x = self.factor.column(d, self.half_width)
        if hi - lo > self.width:
            # A wide column: re-allocate the store to the full width (static matrices).
            self.width = self.factor.n
            store = np.zeros((self.capacity, self.width))
            store[:, : self.store.shape[1]] = self.store
            self.store = store
        self.store[s, : hi - lo] = x
        self.lo[s], self.hi[s], self.owner[s] = lo, hi, d
        self.slot_of[d] = s
        counts[2] += 1
        return s
