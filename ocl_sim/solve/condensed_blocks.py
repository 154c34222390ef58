"""The band and rows of a window with condensed zones (:mod:`ocl_sim.solve.zone_condensation`).

The window's own band and ``[M C]`` rows are cut from the line's
(:mod:`ocl_sim.solve.window_blocks`); condensing a run removes its DOFs and adds, on its two
kept nodes, the 4×4 update ``U = A_ms X + Xᵀ A_sm + Xᵀ A_ss X`` of each matrix (the zones'
damping ``Xᵀ diag(σ m) X`` with it). :func:`reduced_band` and :func:`reduced_product` build
the reduced ones from those, without sparse products: the same ``Tᵀ A T`` to round-off
(``tests/unit/solve/test_zone_condensation.py``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ocl_sim.solve.kernel_layout import RowProduct
from ocl_sim.solve.zone_condensation import Condensed

__all__ = ["diagonal_update_local", "effective_updates", "reduced_band", "reduced_product"]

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
    out[: kd + 1, red[plain]] = ab[:, plain]
    out[d_f, c_f] = v_f
    if runs_:
        np.add.at(out, (d_r, c_r), v_r)
    return out


def _free_place(
    cols: IntArray, dM: FloatArray, dC: FloatArray, rows: IntArray, col: IntArray, keep: IntArray
):
    """Give each of ``rows`` (reduced; ``keep`` their local DOFs) the column ``col`` in a
    padding place (the row's own column with zero coefficients, after its diagonal's)."""
    own = cols[rows] == keep[rows][:, None]
    pad = own & (dM[rows] == 0.0) & (dC[rows] == 0.0)
    pad[np.arange(rows.size), own.argmax(axis=1)] = False  # the diagonal itself
    if not pad.any(axis=1).all():
        raise ValueError("a master's row has no place left for its condensed coupling")
    cols[rows, pad.argmax(axis=1)] = col


def reduced_product(prod: RowProduct, cond: Condensed, updates) -> RowProduct:
    """The condensed window's ``[Tᵀ M T  Tᵀ C T]`` row by row, from the window's own rows
    ``prod`` (its zones' damping in ``C``) and the runs' :func:`effective_updates`.

    A run's masters keep their rows' ``k`` places: the two places of each master row that held
    the run's nearest node (its ``w`` and ``θ``) take the run's other master instead, and the
    master's own places add the run's update (a padding place taking the master's other DOF
    where the line's row had no entry for it: the ``w``–``θ`` term of a node between two
    equal elements is an exact zero).
    """
    red, keep = cond.reduced, cond.keep
    cols = prod.cols[keep].astype(np.intp)  # (kept rows, k): local columns until the end
    dM, dC = prod.dM[keep], prod.dC[keep]
    for S, Mst, (UM, UC, _) in zip(cond.slaves, cond.masters, updates, strict=True):
        r = np.repeat(np.arange(S.shape[0]), 2)  # the run of each master row
        a = np.tile(np.arange(2), S.shape[0])  # the row's DOF of its node: w, θ
        for side, near, other in ((0, S[:, 0:2], Mst[:, 2:4]), (2, S[:, -2:], Mst[:, 0:2])):
            own = Mst[:, side : side + 2]
            rows = red[own.ravel()]  # a joint of two wires may bound two runs on one side
            for b in range(2):  # the run's nearest node's w, θ → the other master's
                hit = cols[rows] == near[r, b][:, None]
                if not (hit.sum(axis=1) == 1).all():
                    raise ValueError("a master's row does not hold its run's nearest node")
                place = hit.argmax(axis=1)
                cols[rows, place] = other[r, b]
                dM[rows, place] = UM[r, side + a, 2 - side + b]
                dC[rows, place] = UC[r, side + a, 2 - side + b]
            for b in range(2):  # the master's own w, θ
                hit = cols[rows] == own[r, b][:, None]  # its own column may pad the row too
                missing = ~hit.any(axis=1)
                if missing.any():  # an exact zero of the line (w–θ of one node) not stored
                    # (a row twice in ``rows`` misses the same column: give it one place)
                    need, first = np.unique(rows[missing], return_index=True)
                    _free_place(cols, dM, dC, need, own[r[missing], b][first], keep)
                    hit = cols[rows] == own[r, b][:, None]
                place = hit.argmax(axis=1)
                np.add.at(dM, (rows, place), UM[r, side + a, side + b])
                np.add.at(dC, (rows, place), UC[r, side + a, side + b])
    cols = red[cols]
    if (cols < 0).any():
        raise ValueError("a kept row still refers to a condensed DOF")
    out = RowProduct.__new__(RowProduct)
    out.n, out.k = keep.size, prod.k
    out.cols, out.dM, out.dC = cols.astype(np.uint32), dM, dC
    diagonal = cols == np.arange(keep.size)[:, None]
    out._diagonal_places = np.where(diagonal.any(axis=1), diagonal.argmax(axis=1), -1)
    out._reach = None
    return out
