"""A window whose absorbing zones are condensed deep inside (``solver.window.condense_every``).

Why
---
Two thirds of a window are its absorbing zones, and what they absorb is long waves: deep in a
zone the 0.5-m mesh is not needed. Condensing the bare wire nodes there onto every
``condense_every``-th node (:mod:`ocl_sim.solve.zone_condensation`) leaves a quarter fewer
unknowns per step at the same accuracy on the seven validation cases (docs/benchmarks.md
"Condensed absorbing zones", docs/dynamic.md "The window method"). On by default
(``condense_every`` 4): a step costs a fifth less; a move's condensation, a few ms, is built
from the line's runs and where they write (:class:`~ocl_sim.solve.condensed_blocks.RunPlaces`,
once per run), so that it costs less than the steps save.

What
----
:func:`condensed_system` gives a window's reduced band, row product and line system from the
line's blocks (:mod:`ocl_sim.solve.window_blocks`) and the line's runs: the runs whose DOFs lie
where the zone's damping exceeds ``σ_max ξ_c²`` (``ξ_c = condense_from``) are condensed.
:class:`Reduction` maps the reduced DOFs to the line's: the state carried from window to
window (a condensed DOF that the next window keeps starts from its static response ``X u_m``)
and the line's vector the recorder reads (the condensed DOFs it reads at ``X u_m``, each step).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ocl_sim.solve import zone_condensation as zc
from ocl_sim.solve.condensed_blocks import (
    RunPlaces,
    effective_updates,
    reduced_band,
    reduced_product,
)
from ocl_sim.solve.kernel_layout import RowProduct, lower_level
from ocl_sim.solve.line_system import LineSystem

__all__ = ["Reduction", "condensed_system"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


@dataclass(eq=False)
class Reduction:
    """The reduced DOFs of a condensed window ``[lo, hi)`` of the line.

    Attributes
    ----------
    lo, keep
        The window's first solver index, and its kept DOFs (local, ascending): reduced index
        ``r`` is solver index ``lo + keep[r]``.
    lmap
        Reduced index of each solver index of the line (``keep.size``, the window's ground,
        elsewhere); length ``n_line + 1``.
    slaves, X
        The condensed DOFs (local) and their response to the reduced ones (CSR,
        ``(slaves.size, keep.size)``).
    rec_rows, rec_X
        The condensed DOFs the recorder reads (solver indices) and their rows of ``X``.
    """

    lo: int
    keep: IntArray
    lmap: IntArray
    slaves: IntArray
    X: sp.csr_matrix
    rec_rows: IntArray
    rec_X: sp.csr_matrix

    @property
    def dofs(self) -> IntArray:
        """Solver index of each reduced DOF."""
        return self.lo + self.keep

    def expand(self, x: FloatArray, n_full: int) -> FloatArray:
        """A reduced vector (its first ``keep.size`` entries) on all the window's DOFs."""
        y = np.zeros(n_full)
        xr = x[: self.keep.size]
        y[self.keep] = xr
        y[self.slaves] = self.X @ xr
        return y

    def write(self, u_rec: FloatArray, u: FloatArray) -> None:
        """The line's vector the recorder reads from the reduced displacement ``u``."""
        ur = u[: self.keep.size]
        u_rec[self.lo + self.keep] = ur
        if self.rec_rows.size:
            u_rec[self.rec_rows] = self.rec_X @ ur

    def compiled_arrays(self) -> tuple[IntArray, IntArray, IntArray, FloatArray]:
        """``(rec_rows, rec_X.indptr, rec_X.indices, rec_X.data)`` for the compiled steps
        (:func:`~ocl_sim.solve.compiled_loop.record_map`)."""
        X = self.rec_X
        return (
            self.rec_rows.astype(np.intp),
            X.indptr.astype(np.intp),
            X.indices.astype(np.intp),
            X.data,
        )


def condensed_system(
    line: LineSystem,
    blocks,
    runs: zc.Runs,
    updates,
    places: RunPlaces,
    lo: int,
    hi: int,
    sigma: FloatArray,
    zone: FloatArray,
    deep_per_s: float,
    recorded: NDArray[np.bool_],
) -> tuple[FloatArray, RowProduct, LineSystem, Reduction, int] | None:
    """The reduced band, row product and line system of the window ``[lo, hi)``, its
    :class:`Reduction` and the kernels' lower level of the window uncondensed, or None where
    no run lies deep enough (``sigma > deep_per_s``).

    ``blocks`` is the line's :class:`~ocl_sim.solve.window_blocks.LineBlocks`, ``runs`` and
    ``updates`` the line's runs and their updates (:func:`zc.runs`, :func:`zc.line_updates`),
    ``places`` where they write in the line's rows
    (:func:`~ocl_sim.solve.condensed_blocks.run_places`),
    ``sigma`` and ``zone`` the zones' damping rate and ``σ m`` on the window's DOFs,
    ``recorded`` whether the recorder reads each solver index.
    """
    ab = blocks.window_band(lo, hi, zone)
    cond = _narrow(runs, updates, lo, hi, sigma > deep_per_s, ab.shape[0] - 1)
    if cond.keep.size == hi - lo:
        return None
    ups = effective_updates(cond, zone, blocks.coef)  # once for the band and the rows
    band = reduced_band(ab, cond, ups)
    if band.shape[0] < ab.shape[0]:  # the window's own half-bandwidth: the same kernels
        band = np.vstack([band, np.zeros((ab.shape[0] - band.shape[0], band.shape[1]))])
        band = np.asfortranarray(band)
    product = reduced_product(places, lo, hi, zone, cond, ups)
    X, slaves = _slave_rows(cond)
    rec = slaves[recorded[lo + slaves]]
    n = cond.keep.size
    lmap = np.full(line.n + 1, n, dtype=np.intp)
    lmap[lo + cond.keep] = np.arange(n)
    rec_X = X[np.searchsorted(slaves, rec)] if rec.size else sp.csr_matrix((0, n))
    reduction = Reduction(lo, cond.keep, lmap, slaves, X, rec + lo, sp.csr_matrix(rec_X))
    return band, product, _line(line, lo, hi, cond, zone), reduction, lower_level(ab)


def _narrow(runs, updates, lo: int, hi: int, where: NDArray[np.bool_], kd: int) -> zc.Condensed:
    """The window's condensation without the runs whose masters would lie more than ``kd``
    reduced rows apart (where another wire's DOFs between them stay: at a zone's condensed
    edge, on an overlap): the reduced band is no wider than the window's own, so that it runs
    the same kernels (compiled once per half-bandwidth)."""
    where = where.copy()
    while True:  # each pass keeps at least one more run: it ends
        cond = zc.condense(runs, updates, lo, hi, where)
        red, wide = cond.reduced, []
        for S, Mst in zip(cond.slaves, cond.masters, strict=True):
            r = red[Mst]
            wide.append(S[r.max(axis=1) - r.min(axis=1) > kd].ravel())
        wide_all = np.concatenate(wide) if wide else np.zeros(0, dtype=np.intp)
        if not wide_all.size:
            return cond
        where[wide_all] = False


def _slave_rows(cond: zc.Condensed) -> tuple[sp.csr_matrix, IntArray]:
    """``X`` on the condensed DOFs (ascending, local) and those DOFs: four entries a row."""
    red = cond.reduced
    rows = np.concatenate([S.ravel() for S in cond.slaves])
    cols = np.concatenate(
        [
            np.repeat(red[M], S.shape[1], axis=0)
            for S, M in zip(cond.slaves, cond.masters, strict=True)
        ]
    )
    vals = np.concatenate([X.reshape(-1, 4) for X in cond.X])
    order = np.argsort(rows, kind="stable")
    rows, cols, vals = rows[order], cols[order], vals[order]
    indptr = np.arange(0, 4 * rows.size + 1, 4)
    X = sp.csr_matrix((vals.ravel(), cols.ravel(), indptr), shape=(rows.size, cond.keep.size))
    return X, rows


def _T(cond: zc.Condensed) -> sp.csr_matrix:
    """``T`` (the window's local DOFs × the reduced ones): identity on the kept, ``X`` on the
    condensed."""
    red = cond.reduced
    rows, cols, vals = [cond.keep], [np.arange(cond.keep.size)], [np.ones(cond.keep.size)]
    for S, Mst, X in zip(cond.slaves, cond.masters, cond.X, strict=True):
        rows.append(np.repeat(S, 4, axis=1).ravel())
        cols.append(np.tile(red[Mst], (1, S.shape[1])).ravel())
        vals.append(X.ravel())
    return sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
        shape=(cond.n, cond.keep.size),
    )


def _line(line: LineSystem, lo: int, hi: int, cond: zc.Condensed, zone: FloatArray) -> LineSystem:
    """The reduced window's line system (its ``Tᵀ A T`` built on first use only: the fast
    path reads the band and rows)."""
    n = cond.keep.size
    perm = line.perm[lo:hi][cond.keep]
    index = np.full(line.model.n_dof, n, dtype=np.intp)
    index[perm] = np.arange(n)

    def matrices() -> tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix]:
        T = _T(cond)
        C = sp.csr_matrix(line.C[lo:hi, lo:hi]) + sp.diags(zone)
        blocks = (line.M[lo:hi, lo:hi], C, line.K[lo:hi, lo:hi])
        return tuple(sp.csr_matrix(T.T @ A @ T) for A in blocks)

    d = line.model.droppers
    return LineSystem(
        model=line.model,
        perm=perm,
        index=index,
        dropper_upper=index[d.upper_dof],
        dropper_lower=index[d.lower_dof],
        matrices=matrices,
    )
