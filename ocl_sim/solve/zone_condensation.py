"""Static condensation of runs of bare wire nodes: the building block of condensed absorbing zones.

Why
---
The window method's absorbing zones (:mod:`ocl_sim.solve.window`) are two thirds of a
window's length, and the waves they absorb are long (the zone works on the low frequencies):
deep in a zone the 0.5-m mesh is not needed. A prototype (``benchmarks/condensed_zones.py``
at 8df1590, docs/benchmarks.md "Condensed absorbing zones") kept the seven validation cases
within issue 19's tolerances with a quarter fewer unknowns per step by condensing, deep in the
zones, the wire nodes that carry nothing but the wire. This module holds that condensation as plain
functions of the line's matrices; :mod:`ocl_sim.solve.window_condensed` builds a window's
reduced system from them (``solver.window.condense_every``).

What
----
A *bare* node is a wire node whose rows of ``K``, ``M`` and ``C`` are the wire's own (no
dropper, support, registration, clamp mass or damper on it, no joint of two wires; a run whose
rows reach beyond its DOFs and its masters' stays). :func:`runs` groups the line's
bare nodes, except every ``keep_every``-th node of each wire, into *runs*: maximal sequences
of consecutive bare nodes of one wire between two kept nodes (its *masters*, the nodes just
before and after it). A run's displacement is replaced by its static response to its masters
(Guyan reduction)::

    u_s = X u_m,    X = −K_ss⁻¹ K_sm

(``s``: the run's ``w, θ`` DOFs, ``m``: its masters' four), and a matrix ``A`` of the line by
``Tᵀ A T`` with ``T`` the identity on the kept DOFs and ``X`` on the runs: on the kept DOFs
``A`` itself, plus for each run a 4×4 block on its masters (:func:`run_updates`)::

    U = A_ms X + Xᵀ A_sm + Xᵀ A_ss X

A run couples only to its masters (the wire's elements join neighbouring nodes only), so the
runs condense independently, and a run's ``X`` and its blocks of ``M``, ``K`` and the wires'
``C`` do not depend on where a window lies; only an absorbing zone's damping on the run's DOFs
does (:func:`~ocl_sim.solve.condensed_blocks.diagonal_update_local`). Statically exact: for
loads on the kept DOFs the reduced stiffness gives the full system's displacements there, and
``X u_m`` on the runs (``tests/unit/solve/test_zone_condensation.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ocl_sim.solve.banded import lower_band
from ocl_sim.solve.line_system import LineSystem, _wire_mass_matrix

__all__ = [
    "Condensed",
    "Runs",
    "bare_dofs",
    "condense",
    "line_updates",
    "run_updates",
    "runs",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


def bare_dofs(line: LineSystem) -> NDArray[np.bool_]:
    """Whether each solver index's rows of ``K``, ``M`` and ``C`` are the wires' own.

    A row of ``K`` beyond the wires' stiffness (droppers, supports, registration), of ``M``
    beyond the wires' mass (clamps, dropper ends) or with a support damper marks a DOF that
    is not bare; the Rayleigh damping of the wires alone leaves it bare.
    """
    model = line.model

    def solver(A: sp.spmatrix) -> sp.csr_matrix:
        return sp.csr_matrix(A.tocsr()[line.perm][:, line.perm])

    def extra(A: sp.spmatrix, B: sp.spmatrix) -> NDArray[np.bool_]:
        scale = float(abs(A.diagonal()).max()) or 1.0
        return np.asarray(abs(A - B).sum(axis=1)).ravel() > 1e-12 * scale

    not_bare = extra(line.K, solver(model.K_wires)) | extra(
        line.M, solver(_wire_mass_matrix(model))
    )
    not_bare |= np.asarray(abs(solver(model.C_supports)).sum(axis=1)).ravel() > 0.0
    return ~not_bare


@dataclass(frozen=True)
class Runs:
    """Runs of bare nodes condensed onto their masters, grouped by their number of nodes.

    Attributes
    ----------
    slaves
        Per group, shape ``(r, 2L)``: the solver indices of each run's ``w, θ`` DOFs (``L``
        nodes, in order along the wire).
    masters
        Per group, shape ``(r, 4)``: the ``w, θ`` of the node before the run and of the node
        after it.
    X
        Per group, shape ``(r, 2L, 4)``: ``u_s = X u_m``.
    """

    slaves: tuple[IntArray, ...]
    masters: tuple[IntArray, ...]
    X: tuple[FloatArray, ...]

    @property
    def count(self) -> int:
        """Number of runs."""
        return sum(int(m.shape[0]) for m in self.masters)


def _wire_runs(w_idx: IntArray, t_idx: IntArray, bare: NDArray[np.bool_], ground: int, every: int):
    """Per run length ``L``, ``(slave DOFs (r, 2L), master DOFs (r, 4))`` of one wire's runs
    (its nodes in order along it, solver indices)."""
    free = (w_idx != ground) & (t_idx != ground)
    cand = free & bare[np.where(free, w_idx, 0)] & bare[np.where(free, t_idx, 0)]
    cand &= (np.arange(w_idx.size) % every) != 0
    cand[0] = cand[-1] = False
    edge = np.diff(np.r_[0, cand.astype(np.int8), 0])
    a, k = np.flatnonzero(edge == 1), np.flatnonzero(edge == -1)
    ok = free[a - 1] & free[k]  # a run needs a free master on each side
    a, k = a[ok], k[ok]
    out = {}
    for length in np.unique(k - a):
        start = a[k - a == length]
        nodes = start[:, None] + np.arange(length)
        S = np.stack([w_idx[nodes], t_idx[nodes]], axis=2).reshape(start.size, 2 * length)
        before, after = start - 1, start + length
        out[int(length)] = (
            S,
            np.column_stack([w_idx[before], t_idx[before], w_idx[after], t_idx[after]]),
        )
    return out


def runs(line: LineSystem, keep_every: int) -> Runs:
    """The line's runs of bare nodes, keeping every ``keep_every``-th node of each wire (and
    every node that is not bare, and each wire's end nodes); their ``X`` from the taut ``K``.

    ``keep_every`` 1 condenses nothing.
    """
    if keep_every < 1:
        raise ValueError("keep_every must be at least 1")
    bare = bare_dofs(line)
    # a DOF two wires share (a joint) is not bare, although its rows are the wires' own
    owners = np.bincount(
        np.concatenate([line.index[w.dof_w] for w in line.model.wires]
                       + [line.index[w.dof_theta] for w in line.model.wires]),
        minlength=line.n + 1,
    )  # fmt: skip
    bare &= owners[: line.n] <= 1
    found: dict[int, list[tuple[IntArray, IntArray]]] = {}
    if keep_every > 1:
        for wire in line.model.wires:
            w_idx, t_idx = line.index[wire.dof_w], line.index[wire.dof_theta]
            for length, sm in _wire_runs(w_idx, t_idx, bare, line.ground, keep_every).items():
                found.setdefault(length, []).append(sm)
    pattern = (abs(line.M) + abs(line.C) + abs(line.K)).tocsr()
    groups: dict[int, tuple[IntArray, IntArray]] = {}
    for length in sorted(found):
        S = np.concatenate([s for s, _ in found[length]])
        Mst = np.concatenate([m for _, m in found[length]])
        keep = _closed(pattern, S, Mst)
        if keep.any():
            groups[2 * length] = (S[keep], Mst[keep])
    K = lower_band(line.K)
    slaves, masters, Xs = [], [], []
    for size in sorted(groups):
        S, Mst = groups[size]
        Kss = _blocks(K, S, S)
        Ksm = _blocks(K, S, Mst)
        slaves.append(S)
        masters.append(Mst)
        Xs.append(-np.linalg.solve(Kss, Ksm))
    return Runs(tuple(slaves), tuple(masters), tuple(Xs))


def _closed(pattern: sp.csr_matrix, S: IntArray, masters: IntArray) -> NDArray[np.bool_]:
    """Per run (rows of ``S``, ``masters``), whether its rows of ``M``, ``C``, ``K`` reach only
    its own DOFs and its masters' (what the condensation assumes; a run tied to anything else
    stays)."""
    if not S.size:
        return np.zeros(0, dtype=bool)
    slaves = S.ravel()
    run = np.repeat(np.arange(S.shape[0]), S.shape[1])
    owner = np.full(pattern.shape[0] + 1, -1, dtype=np.intp)
    owner[slaves] = run
    count = np.diff(pattern.indptr)[slaves]
    starts = pattern.indptr[slaves]
    at = np.repeat(starts - np.cumsum(count) + count, count) + np.arange(count.sum())
    j, r = pattern.indices[at], np.repeat(run, count)
    ok = (owner[j] == r) | (masters[r] == j[:, None]).any(axis=1)
    bad = np.zeros(S.shape[0], dtype=bool)
    bad[r[~ok]] = True
    return ~bad


def _blocks(ab: FloatArray, rows: IntArray, cols: IntArray) -> FloatArray:
    """``A[rows[r]][:, cols[r]]`` for every run ``r`` of a symmetric ``A`` in lower band
    storage ``ab`` (zero beyond its band), shape ``(r, len(rows[r]), len(cols[r]))``."""
    i, j = rows[:, :, None], cols[:, None, :]
    d, m = np.abs(i - j), np.minimum(i, j)
    kd = ab.shape[0] - 1
    return np.where(d <= kd, ab[np.minimum(d, kd), m], 0.0)


def run_updates(A: sp.spmatrix, runs_: Runs) -> tuple[FloatArray, ...]:
    """Per group, shape ``(r, 4, 4)``: ``U = A_ms X + Xᵀ A_sm + Xᵀ A_ss X`` on each run's
    masters — what condensing the run adds to ``A`` there."""
    ab = lower_band(A)
    out = []
    for S, Mst, X in zip(runs_.slaves, runs_.masters, runs_.X, strict=True):
        Ass, Asm = _blocks(ab, S, S), _blocks(ab, S, Mst)
        Xt = X.transpose(0, 2, 1)
        XtAsm = Xt @ Asm
        out.append(XtAsm + XtAsm.transpose(0, 2, 1) + Xt @ (Ass @ X))
    return tuple(out)


@dataclass(frozen=True)
class Condensed:
    """The runs condensed in one window ``[lo, hi)`` (local indices: solver index − ``lo``).

    Attributes
    ----------
    slaves, masters, X
        Per group, as in :class:`Runs`, for the runs wholly inside the window.
    updates
        Per group, ``(U_M, U_C, U_K)`` of :func:`run_updates` on the line's ``M``, ``C`` (no
        absorbing zone) and ``K``.
    keep
        The window's DOFs that stay (ascending, local): its reduced numbering.
    n
        The window's DOFs before condensation.
    picked
        Per group, ``(g, i)``: its runs are the runs ``i`` of the line's group ``g``
        (:class:`Runs`).
    """

    slaves: tuple[IntArray, ...]
    masters: tuple[IntArray, ...]
    X: tuple[FloatArray, ...]
    updates: tuple[tuple[FloatArray, FloatArray, FloatArray], ...]
    keep: IntArray
    n: int
    picked: tuple[tuple[int, IntArray], ...] = ()

    @cached_property
    def reduced(self) -> IntArray:
        """Reduced index of each local DOF (−1 where condensed; computed once)."""
        red = np.full(self.n, -1, dtype=np.intp)
        red[self.keep] = np.arange(self.keep.size)
        return red


def line_updates(line: LineSystem, runs_: Runs) -> tuple[tuple[FloatArray, ...], ...]:
    """Per group of ``runs_``, ``(U_M, U_C, U_K)`` on the line's matrices (computed once: they
    do not depend on the window)."""
    per = [run_updates(A, runs_) for A in (line.M, line.C, line.K)]
    return tuple(zip(*per, strict=True))


def condense(
    runs_: Runs,
    updates: tuple[tuple[FloatArray, ...], ...],
    lo: int,
    hi: int,
    where: NDArray[np.bool_],
) -> Condensed:
    """The runs wholly inside ``[lo, hi)`` (their masters too) whose DOFs are all ``where``
    (local; e.g. deep in an absorbing zone)."""
    n = hi - lo
    slaves, masters, Xs, ups, picked = [], [], [], [], []
    condensed = np.zeros(n, dtype=bool)
    groups = zip(runs_.slaves, runs_.masters, runs_.X, updates, strict=True)
    for g, (S, Mst, X, U) in enumerate(groups):
        inside = ((S >= lo) & (S < hi)).all(axis=1) & ((Mst >= lo) & (Mst < hi)).all(axis=1)
        ok = inside.copy()
        ok[inside] = where[S[inside] - lo].all(axis=1)
        if ok.any():
            slaves.append(S[ok] - lo)
            masters.append(Mst[ok] - lo)
            Xs.append(X[ok])
            ups.append(tuple(u[ok] for u in U))
            picked.append((g, np.flatnonzero(ok)))
            condensed[S[ok].ravel() - lo] = True
    keep = np.flatnonzero(~condensed)
    return Condensed(tuple(slaves), tuple(masters), tuple(Xs), tuple(ups), keep, n, tuple(picked))
