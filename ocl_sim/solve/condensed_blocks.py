"""The band and rows of a window with condensed zones (:mod:`ocl_sim.solve.zone_condensation`).

The window's own band and ``[M C]`` rows are cut from the line's
(:mod:`ocl_sim.solve.window_blocks`); condensing a run removes its DOFs and adds, on its two
kept nodes, the 4×4 update ``U = A_ms X + Xᵀ A_sm + Xᵀ A_ss X`` of each matrix (the zones'
damping ``Xᵀ diag(σ m) X`` with it). :func:`reduced_band` and :func:`reduced_product` build
the reduced ones from those, without sparse products: the same ``Tᵀ A T`` to round-off
(``tests/unit/solve/test_zone_condensation.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ocl_sim.solve.kernel_layout import RowProduct
from ocl_sim.solve.zone_condensation import Condensed, Runs

__all__ = [
    "RunPlaces",
    "diagonal_update_local",
    "effective_updates",
    "reduced_band",
    "reduced_product",
    "run_places",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


def effective_updates(
    cond: Condensed, zone: FloatArray, coef: tuple[float, float, float]
) -> tuple[tuple[FloatArray, FloatArray, FloatArray], ...]:
    """Per group ``(U_M, U_C, U_A = c0 U_M + c_d U_C + w U_K)``, ``U_C`` with the zones'
    damping ``zone`` (``σ m``, local) and ``coef = (c0, c_d, w)`` the weights of the effective
    matrix ``A = c0 M + c_d C + w K``: once per window, for :func:`reduced_band` and
    :func:`reduced_product`."""
    c0, cd, w = coef
    out = []
    for (UM, UC, UK), Uz in zip(cond.updates, diagonal_update_local(zone, cond), strict=True):
        UCz = UC + Uz
        out.append((UM, UCz, (c0 * UM + cd * UCz) + w * UK))
    return tuple(out)


def diagonal_update_local(d: FloatArray, cond: Condensed) -> tuple[FloatArray, ...]:
    """Per group, ``Xᵀ diag(d_s) X`` on each run's masters for a diagonal term ``d`` on the
    window's local DOFs (an absorbing zone's damping ``σ m``)."""
    return tuple(
        np.einsum("rsi,rs,rsj->rij", X, d[S], X) for S, X in zip(cond.slaves, cond.X, strict=True)
    )


def reduced_band(ab: FloatArray, cond: Condensed, updates) -> FloatArray:
    """The condensed window's effective matrix ``Tᵀ A T`` in lower band storage, from the
    window's own band ``ab`` (``ab[d, j] = A[j + d, j]``, its zones' damping in ``C``) and the
    runs' :func:`effective_updates`."""
    red, kd = cond.reduced, ab.shape[0] - 1
    # a kept column whose band rows hold no condensed DOF is copied as it is; the others'
    # entries move to their reduced rows
    gone = np.cumsum(red < 0)
    last = gone[np.minimum(cond.keep + kd, cond.n - 1)]
    near = last - gone[cond.keep] > 0
    plain, j = cond.keep[~near], cond.keep[near][None, :]
    i = j + np.arange(kd + 1)[:, None]
    inside = i < cond.n
    both = inside & (red[np.where(inside, i, 0)] >= 0)
    d_f = (red[np.where(both, i, 0)] - red[j])[both]
    c_f = np.broadcast_to(red[j], i.shape)[both]
    v_f = ab[:, j[0]][both]
    runs_ = []  # the runs' updates on their masters (a master may bound two runs)
    for Mst, (_, _, UA) in zip(cond.masters, updates, strict=True):
        r = red[Mst]  # (runs, 4)
        ri = np.repeat(r, 4, axis=1).ravel()
        rj = np.tile(r, (1, 4)).ravel()
        lower = ri >= rj
        runs_.append((ri[lower] - rj[lower], rj[lower], UA.reshape(-1)[lower]))
    kd_r = max(int(d_f.max(initial=0)), kd if plain.size else 0)
    if runs_:
        d_r, c_r, v_r = (np.concatenate(x) for x in zip(*runs_, strict=True))
        kd_r = max(kd_r, int(d_r.max(initial=0)))
    out = np.zeros((kd_r + 1, cond.keep.size), order="F")
    out.T[red[plain], : kd + 1] = np.take(ab.T, plain, axis=0)  # rows of .T: contiguous
    out[d_f, c_f] = v_f
    if runs_:
        np.add.at(out, (d_r, c_r), v_r)
    return out


#: Per master ``m`` of a run (``w, θ`` before it, ``w, θ`` after it): its own node's two DOFs
#: and the other master node's.
_OWN = np.array([[0, 1], [0, 1], [2, 3], [2, 3]])
_OTHER = _OWN[::-1]


@dataclass(frozen=True)
class RunPlaces:
    """Where each run's condensation writes in its masters' rows of the line's row product.

    Attributes
    ----------
    product
        The line's ``[M C]`` rows (:class:`~ocl_sim.solve.kernel_layout.RowProduct`), with a
        place for each master's coupling to its own node's other DOF where the line's row had
        none (the ``w``–``θ`` term of a node between two equal elements is an exact zero, not
        stored): a padding place (the row's own column, zero coefficients) takes that column,
        zero coefficients still, so the product is the same.
    near, own
        Per group of :class:`~ocl_sim.solve.zone_condensation.Runs`, shape ``(r, 4, 2)``: in
        the row of the run's master ``m``, the places of the ``w``, ``θ`` of the run's node next
        to that master (the run's other master takes them) and of the master's own node.
    """

    product: RowProduct
    near: tuple[IntArray, ...]
    own: tuple[IntArray, ...]


def run_places(product: RowProduct, runs: Runs) -> RunPlaces:
    """The :class:`RunPlaces` of the line's ``runs`` in its row ``product`` (once per run:
    they do not depend on the window)."""
    cols = product.cols.astype(np.intp)
    zero = (product.dM == 0.0) & (product.dC == 0.0)
    diag = product._diagonal_places
    groups = list(zip(runs.slaves, runs.masters, strict=True))
    rows = np.concatenate([np.repeat(M, 2, axis=1).ravel() for _, M in groups] or [[]])
    own = np.concatenate([M[:, _OWN].ravel() for _, M in groups] or [[]]).astype(np.intp)
    rows = rows.astype(np.intp)
    while True:  # a padding place for each (row, column) not stored, one row at a time
        missing = ~(cols[rows] == own[:, None]).any(axis=1)
        if not missing.any():
            break
        need, first = np.unique(rows[missing], return_index=True)
        pad = (cols[need] == need[:, None]) & zero[need]
        pad[np.arange(need.size), diag[need]] = False
        if not pad.any(axis=1).all():
            raise ValueError("a master's row has no place left for its condensed coupling")
        cols[need, pad.argmax(axis=1)] = own[missing][first]
    near_all, own_all = [], []
    for S, M in groups:
        row = np.repeat(M[:, :, None], 2, axis=2)  # (r, 4, 2)
        nodes = np.concatenate(
            [np.repeat(S[:, None, :2], 2, 1), np.repeat(S[:, None, -2:], 2, 1)], 1
        )
        near_all.append(_place(cols, row, nodes, exactly_one=True))
        own_all.append(np.where(M[:, _OWN] == row, diag[row], _place(cols, row, M[:, _OWN])))
    padded = RowProduct.__new__(RowProduct)
    padded.n, padded.k, padded.dM, padded.dC = product.n, product.k, product.dM, product.dC
    padded.cols = cols.astype(np.uint32)
    padded._diagonal_places, padded._reach = diag, product._reach
    return RunPlaces(padded, tuple(near_all), tuple(own_all))


def _place(cols: IntArray, row: IntArray, col: IntArray, exactly_one: bool = False) -> IntArray:
    """The place of column ``col`` in each row ``row`` (same shapes) of ``cols``."""
    hit = cols[row.ravel()] == col.ravel()[:, None]
    count = hit.sum(axis=1)
    if (count == 0).any() or (exactly_one and (count != 1).any()):
        raise ValueError("a master's row does not hold its run's nearest node")
    return hit.argmax(axis=1).reshape(row.shape)


def reduced_product(
    places: RunPlaces, lo: int, hi: int, zone: FloatArray, cond: Condensed, updates
) -> RowProduct:
    """The condensed window ``[lo, hi)``'s ``[Tᵀ M T  Tᵀ C T]`` row by row, from the line's
    rows and :class:`RunPlaces` ``places``, the zones' damping ``zone`` (``σ m`` on the
    window's DOFs, added to ``C``) and the runs' :func:`effective_updates`.

    A run's masters keep their rows' ``k`` places: the two places of each master row that held
    the run's nearest node (its ``w`` and ``θ``) take the run's other master instead, with that
    coupling of the run's update, and the master's own places add the rest of the update.
    """
    red, keep = cond.reduced, cond.keep
    kept = places.product.rows(lo, hi, zone if np.any(zone) else None, keep)
    cols, dM, dC = kept.cols.astype(np.intp), kept.dM, kept.dC  # columns: the window's
    m = np.arange(4)[:, None]
    for (g, picked), Mst, (UM, UC, _) in zip(cond.picked, cond.masters, updates, strict=True):
        row = np.repeat(red[Mst][:, :, None], 2, axis=2)  # (r, 4, 2)
        near, own = places.near[g][picked], places.own[g][picked]
        cols[row, near] = Mst[:, _OTHER]
        dM[row, near] = UM[:, m, _OTHER]
        dC[row, near] = UC[:, m, _OTHER]
        np.add.at(dM, (row, own), UM[:, m, _OWN])  # a master may bound two runs
        np.add.at(dC, (row, own), UC[:, m, _OWN])
    cols = red[cols]
    if (cols < 0).any():
        raise ValueError("a kept row still refers to a condensed DOF")
    out = RowProduct.__new__(RowProduct)
    out.n, out.k = keep.size, places.product.k
    out.cols, out.dM, out.dC = cols.astype(np.uint32), dM, dC
    out._diagonal_places, out._reach = kept._diagonal_places, None  # it keeps its place
    return out
