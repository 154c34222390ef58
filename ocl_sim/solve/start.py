"""The static start of a passage: line and pantographs at rest, raised at standstill.

The same active-set solution as a time step (:mod:`ocl_sim.solve.active_set`) with the static
stiffness ``K`` and the head forces given (:mod:`ocl_sim.solve.dynamic`, "Initial state").
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ocl_sim.errors import SolverError
from ocl_sim.solve.banded import BandedCholesky, ColumnCache
from ocl_sim.solve.contact import ContactTrack
from ocl_sim.solve.line_system import (
    LineSystem,
    PantographStack,
    line_active_set,
    slack_at_rest_load,
)

__all__ = ["checked_start", "static_start"]


def static_start(
    line: LineSystem,
    eq_R: NDArray[np.float64],
    track: ContactTrack,
    pant: PantographStack,
    kc: float,
    F_head: NDArray[np.float64],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray, NDArray]:
    """Static state with the pantographs raised at standstill under the head forces ``F_head``."""
    factor = BandedCholesky(line.K)
    cache = ColumnCache(factor, capacity=64, half_width=factor.n)
    aset = line_active_set(cache, line, eq_R, kc, 1.0)
    u0 = np.zeros(line.n + 1)
    offset = -np.nan_to_num(track.static_height_m[0])
    f_rest = slack_at_rest_load(line, eq_R)
    if f_rest is not None:
        u0[: line.n] = factor.solve(f_rest[: line.n])
        offset -= np.einsum("qk,qk->q", track.shape[0], u0[track.dofs[0]])
    u, F, active, slack, H, _, _ = aset.solve(
        u0,
        track.valid[0],
        track.dofs[0],
        track.shape[0],
        offset,
        track.pair_pantograph,
        track.valid[0].copy(),
        np.flatnonzero(aset.can_slack & (eq_R < 0.0)),  # slack at rest
        None,
        F_head,
    )
    return u, F, H, active, slack


def checked_start(
    line: LineSystem, R, track: ContactTrack, pant: PantographStack, kc: float, F_head
):
    """:func:`static_start` with the head forces ``F_head``; every pantograph must touch."""
    n_p = int(pant.heads.size)
    pair_pant = track.pair_pantograph
    touching = np.bincount(pair_pant, weights=track.valid[0], minlength=n_p)
    if np.any(touching == 0):
        bad = (np.flatnonzero(touching == 0) + 1).tolist()
        raise SolverError(
            f"pantograph(s) {bad} touch no contact wire at the start; "
            "move operation.start_chainage_m onto the line"
        )
    try:
        u, F, H0, active, slack = static_start(line, R, track, pant, kc, F_head)
    except np.linalg.LinAlgError as exc:
        raise SolverError(
            "the line's stiffness is singular: some part of a wire is not held by a dropper, "
            "support or anchor"
        ) from exc
    if not np.all(np.isfinite(u)) or np.any(F.sum() <= 0.0):
        raise SolverError("no static contact at the start positions; check the pantograph start")
    Fp_start = np.bincount(pair_pant, weights=F, minlength=n_p)
    if np.any(Fp_start <= 0.0):
        bad = np.flatnonzero(Fp_start <= 0.0) + 1
        raise SolverError(f"pantograph(s) {bad.tolist()} touch no contact wire at the start")
    return u, F, H0, active, slack, Fp_start
