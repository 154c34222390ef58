"""The window method (``solver.method: window``): integrate only the line around the train.

Why
---
One step's response to a load on the line is local, and so is what the pantographs feel over
a passage: the line ahead of the train is at rest until the waves the pantographs send forward
(at the wave speed ``c`` minus the train's speed ``v`` relative to them) reach it, and the waves
sent backwards leave the train at ``c + v``. The direct method nevertheless integrates the
whole line every step, so that its cost per step grows with the line's length.

What
----
The time loop of :mod:`ocl_sim.solve.dynamic` on the DOFs of a chainage window
``[x_rear − behind − sponge, x_front + ahead + chunk + sponge]`` (``x_rear``, ``x_front`` the
trailing and the leading contact point), the DOFs outside held at rest (the static
equilibrium):

* at each end an **absorbing zone** of length ``sponge_m``: a mass-proportional damping
  ``σ(ξ) m`` on each DOF (``m`` its mass-matrix diagonal), growing as ``σ_max ξ²`` with the
  depth ``ξ ∈ [0, 1]`` into the zone, so that the waves leaving the train die out before the
  window's end instead of being reflected towards it (a wave reflected at the rear would
  catch the trailing pantograph at ``c − v``, one reflected at the front meet the leading
  one at ``c + v``). Where the window reaches the line's own end it has no zone there: the
  end is integrated as it is, like the reference method does;
* the leading pantograph stays at least ``ahead_m`` behind the front zone, the trailing one
  ``behind_m`` ahead of the rear zone; what the pantographs send forward travels at
  ``c − v`` relative to the train and is small that far ahead. DOFs that enter the window
  enter at rest — where the previous window held them (no jump); DOFs that leave it leave
  from the rear zone, nearly at rest, and are held at rest from then on;
* every ``chunk_m`` of travel the window moves on: a new banded factor of its effective
  matrix (``O(n_window·kd²)``), a new column cache and small system (the droppers with an end
  in the window), and the state carried over on the DOFs both windows share.

Cost per step: ``O(n_window)``, independent of the line's length; the factorisations add
``O(line length·kd²)`` for the whole run. What it costs in accuracy is measured against the
reference method: ``tests/integration/test_window_method.py`` (exactness of the carry,
convergence in the window's size), ``tests/integration/test_window_accuracy.py`` (the seven
validation cases), docs/dynamic.md "The window method".
"""

from __future__ import annotations

import time as _time
from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ocl_sim.solve import zone_condensation
from ocl_sim.solve.banded import BandedCholesky, ColumnCache
from ocl_sim.solve.condensed_blocks import run_places
from ocl_sim.solve.contact import ContactTrack
from ocl_sim.solve.line_system import (
    LineSystem,
    PantographStack,
    chainage_of_dofs,
    line_active_set,
    slack_at_rest_load,
)
from ocl_sim.solve.settings import HHTCoefficients, WindowSettings
from ocl_sim.solve.step_state import StepConstants, StepState
from ocl_sim.solve.window_blocks import LineBlocks
from ocl_sim.solve.window_condensed import Reduction, condensed_system

__all__ = ["Window", "WindowRun", "sponge_damping_per_s", "window_range"]


FloatArray = NDArray[np.float64]


def sponge_damping_per_s(
    x_m: FloatArray, ends_m: tuple[float | None, float | None], sponge_m: float, peak_per_s: float
) -> FloatArray:
    """Mass-proportional damping of the absorbing zones at chainages ``x_m`` [1/s].

    ``σ_max ξ²`` with ``ξ ∈ [0, 1]`` the depth into a zone of length ``sponge_m`` inside each
    end of ``ends_m = (rear, front)`` (1 at the end); an end given as ``None`` has no zone
    (the line's own end lies in the window: it is integrated as it is).
    """
    x = np.asarray(x_m, dtype=float)
    sigma = np.zeros_like(x)
    if sponge_m <= 0.0 or peak_per_s <= 0.0:
        return sigma
    rear, front = ends_m
    if rear is not None:
        sigma += np.clip((rear + sponge_m - x) / sponge_m, 0.0, 1.0) ** 2
    if front is not None:
        sigma += np.clip((x - (front - sponge_m)) / sponge_m, 0.0, 1.0) ** 2
    return peak_per_s * sigma


def window_range(
    x_dof_m: FloatArray, rear_m: float, front_m: float, ws: WindowSettings
) -> tuple[int, int, tuple[float | None, float | None]]:
    """Solver indices ``[lo, hi)`` of the window around pantographs between ``rear_m`` and
    ``front_m`` (chainages of the trailing and leading contact points), and the chainages of
    its ends that carry an absorbing zone (``None`` where the window reaches the line's end).

    ``x_dof_m`` is the chainage of every solver index (ascending: the solver numbers by
    chainage).
    """
    rear_end = rear_m - ws.behind_m - ws.sponge_m
    front_end = front_m + ws.ahead_m + ws.chunk_m + ws.sponge_m
    lo = int(np.searchsorted(x_dof_m, rear_end, side="left"))
    hi = int(np.searchsorted(x_dof_m, front_end, side="right"))
    n = x_dof_m.size
    return lo, hi, (rear_end if lo > 0 else None, front_end if hi < n else None)


def _to_local(idx: NDArray[np.intp], lo: int, hi: int, ground: int) -> NDArray[np.intp]:
    """Solver indices → indices in the window ``[lo, hi)``; outside, or ``ground``: ``hi − lo``."""
    idx = np.asarray(idx, dtype=np.intp)
    inside = (idx >= lo) & (idx < hi) & (idx != ground)
    return np.where(inside, idx - lo, hi - lo)


def _submatrix(A: sp.csr_matrix, lo: int, hi: int) -> sp.csr_matrix:
    return sp.csr_matrix(A[lo:hi, lo:hi])


@dataclass(eq=False)
class Window:
    """One position of the window: its DOFs ``[lo, hi)`` of the line and what runs on them.

    ``front_m`` is the chainage the leading contact point may reach before the window moves
    on; ``const`` the step constants on the window's DOFs (local numbering: solver index −
    ``lo``, ``hi − lo`` the ground); ``droppers`` the line's droppers with an end in the
    window (ascending), those of its small system (slack sets are positions in it).
    """

    lo: int
    hi: int
    front_m: float
    droppers: NDArray[np.intp]
    const: StepConstants
    reduction: Reduction | None = None

    @property
    def n(self) -> int:
        return self.hi - self.lo if self.reduction is None else int(self.reduction.keep.size)

    @property
    def dofs(self) -> NDArray[np.intp]:
        """Solver index of each of the window's unknowns."""
        if self.reduction is None:
            return np.arange(self.lo, self.hi, dtype=np.intp)
        return self.reduction.dofs

    def to_local(self, idx: NDArray[np.intp], ground: int) -> NDArray[np.intp]:
        """Local indices of solver indices ``idx`` (``ground`` of the line → the window's)."""
        if self.reduction is not None:
            return self.reduction.lmap[np.asarray(idx, dtype=np.intp)]
        return _to_local(idx, self.lo, self.hi, ground)

    def expand(self, x: FloatArray) -> FloatArray:
        """A vector on the window's unknowns on every DOF of ``[lo, hi)`` (condensed DOFs at
        their static response)."""
        if self.reduction is None:
            return x[: self.n]
        return self.reduction.expand(x, self.hi - self.lo)

    def write(self, u_rec: FloatArray, u: FloatArray) -> None:
        """The window's part of the line's vector the recorder reads, from ``u``."""
        if self.reduction is None:
            u_rec[self.lo : self.hi] = u[: self.n]
        else:
            self.reduction.write(u_rec, u)

    def slack_from(self, droppers: NDArray[np.intp]) -> NDArray[np.intp]:
        """Positions in :attr:`droppers` of the line's droppers ``droppers`` (those not in the
        window dropped: they leave it at rest)."""
        pos = np.searchsorted(self.droppers, droppers)
        ok = pos < self.droppers.size
        ok[ok] = self.droppers[pos[ok]] == droppers[ok]
        return pos[ok].astype(np.intp)


class WindowRun:
    """The windows of one run and the state carried from one to the next.

    Parameters
    ----------
    coef, line, pant, track
        The scheme, the whole line's system, the pantographs and the contact track (solver
        numbering of the whole line).
    R, kc
        Static dropper tensions [N] and the contact's penalty stiffness [N/m].
    H0
        Absolute head heights at the static start [m].
    with_velocity, head_extra
        As for :meth:`StepConstants.build`.
    ws
        The window's settings.
    recorded
        The solver indices the recorder reads (where the zones are condensed, those of them
        condensed are computed for it each step, :mod:`ocl_sim.solve.window_condensed`).
    """

    def __init__(
        self,
        coef: HHTCoefficients,
        line: LineSystem,
        pant: PantographStack,
        track: ContactTrack,
        R: FloatArray,
        kc: float,
        H0: FloatArray,
        with_velocity: bool,
        head_extra: FloatArray | None,
        ws: WindowSettings,
        recorded: NDArray[np.intp] | None = None,
    ) -> None:
        self.coef, self.line, self.pant, self.track = coef, line, pant, track
        self.R, self.kc, self.H0 = np.asarray(R, dtype=float), kc, H0
        self.with_velocity, self.head_extra, self.ws = with_velocity, head_extra, ws
        self.x_dof_m = chainage_of_dofs(line.model)[line.perm]
        self.mass_diag = line.M.diagonal()
        self.blocks = LineBlocks.build(coef, line)  # the windows' bands and products cut from it
        self.recorded = np.zeros(line.n + 1, dtype=bool)  # what the recorder reads
        if recorded is not None:
            self.recorded[recorded] = True
        self.runs = self.updates = self.places = None
        if ws.condense_every > 1 and self.blocks is not None:  # zones condensed deep inside
            self.runs = zone_condensation.runs(line, ws.condense_every)
            self.updates = zone_condensation.line_updates(line, self.runs)
            self.places = run_places(self.blocks.product, self.runs)
        self.factorise_s = 0.0
        self.columns_computed = 0
        self.iterations = 0
        self.moves = 0
        self.window: Window | None = None

    def _line(
        self, lo: int, hi: int, ends_m: tuple[float | None, float | None]
    ) -> tuple[LineSystem, FloatArray, FloatArray]:
        """The window's line system (sub-matrices, the absorbing zone in ``C``, dropper ends),
        the absorbing zones' damping ``σ m`` and their rate ``σ`` on its DOFs. The
        sub-matrices are cut on first use: the fast path reads the band and rows cut by
        :class:`LineBlocks` instead (about a third of a move's cost on annexA_id2,
        docs/benchmarks.md)."""
        line, ws = self.line, self.ws
        n = hi - lo
        sigma = sponge_damping_per_s(
            self.x_dof_m[lo:hi], ends_m, ws.sponge_m, ws.sponge_damping_per_s
        )
        zone = sigma * self.mass_diag[lo:hi]

        def matrices() -> tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix]:
            C = _submatrix(line.C, lo, hi)
            if np.any(sigma):
                C = sp.csr_matrix(C + sp.diags(zone))
            return _submatrix(line.M, lo, hi), C, _submatrix(line.K, lo, hi)

        index = line.index
        local = np.where((index >= lo) & (index < hi), index - lo, n)
        wline = LineSystem(
            model=line.model,
            perm=line.perm[lo:hi],
            index=local,
            dropper_upper=local[line.model.droppers.upper_dof],
            dropper_lower=local[line.model.droppers.lower_dof],
            matrices=matrices,
        )
        return wline, zone, sigma

    def _track(self, lo: int, hi: int) -> ContactTrack:
        dofs = _to_local(self.track.dofs, lo, hi, self.line.ground)
        return replace(self.track, dofs=dofs, ground=hi - lo)

    def open(self, rear_m: float, front_m: float) -> Window:
        """The window for contact points between ``rear_m`` and ``front_m`` (and its step
        constants)."""
        lo, hi, ends = window_range(self.x_dof_m, rear_m, front_m, self.ws)
        wline, zone, sigma = self._line(lo, hi, ends)
        blocks, reduced = self.blocks, None
        t0 = _time.perf_counter()
        if self.runs is not None and np.any(zone):
            ws = self.ws
            deep = ws.condense_from**2 * ws.sponge_damping_per_s
            reduced = condensed_system(
                self.line, blocks, self.runs, self.updates, self.places, lo, hi, sigma, zone, deep,
                self.recorded,
            )  # fmt: skip
        if reduced is not None:
            band, product, wline, reduction, level = reduced
            factor = BandedCholesky.from_band(band)
            factor.level = level  # the kernels of the window uncondensed: compiled once
        elif blocks is not None:  # cut from the line's: the same factor to the bit
            factor = BandedCholesky.from_band(blocks.window_band(lo, hi, zone))
            product, reduction = blocks.window_product(lo, hi, zone), None
        else:
            factor = BandedCholesky(self.coef.effective(wline.M, wline.C, wline.K))
            product, reduction = None, None
        self.factorise_s += _time.perf_counter() - t0
        # the droppers with an end in the window: those wholly outside are at rest
        ground = wline.ground
        drops = np.flatnonzero((wline.dropper_upper != ground) | (wline.dropper_lower != ground))
        cache = ColumnCache(factor, capacity=4096)
        aset = line_active_set(cache, wline, self.R, self.kc, self.coef.w, drops)
        f_rest = slack_at_rest_load(wline, self.R)
        u_rest = None if f_rest is None else factor.solve(f_rest[: wline.n])
        if reduction is None:
            track = self._track(lo, hi)
        else:
            track = replace(self.track, dofs=reduction.lmap[self.track.dofs], ground=wline.n)
        const = StepConstants.build(
            self.coef,
            wline,
            self.pant,
            track,
            factor,
            aset,
            u_rest,
            self.H0,
            with_velocity=self.with_velocity,
            head_extra=self.head_extra,
            product=product,
        )
        return Window(lo, hi, front_m + self.ws.chunk_m, drops, const, reduction)

    def _retire(self, win: Window) -> None:
        self.columns_computed += win.const.cache.computed
        self.iterations += win.const.aset.iterations

    def start(
        self,
        u_full: FloatArray,
        F: FloatArray,
        active: NDArray[np.bool_],
        slack: NDArray[np.intp],
        Fp_start: FloatArray,
        rear_m: float,
        front_m: float,
    ) -> StepState:
        """The first window and the state at rest on it: the static start ``u_full`` of the
        whole line (length ``n + 1``) on the window's DOFs, and its contact forces and sets."""
        win = self.open(rear_m, front_m)
        self.window = win
        u = np.zeros(win.n + 1)
        u[: win.n] = u_full[win.dofs]
        return StepState.start(win.const, u, F, active, win.slack_from(slack), Fp_start)

    def move(self, s: StepState, rear_m: float, front_m: float) -> StepState:
        """Move the window on for contact points between ``rear_m`` and ``front_m``; the
        state on the DOFs both windows share is carried over, the others start at rest."""
        old = self.window
        assert old is not None
        new = self.open(rear_m, front_m)
        self._retire(old)
        self.window = new
        self.moves += 1
        return self._carry(s, old, new)

    def finish(self) -> None:
        """Count the last window's columns and iterations."""
        if self.window is not None:
            self._retire(self.window)

    def _carry(self, s: StepState, old: Window, win: Window) -> StepState:
        """``s`` on ``old`` → a state on ``win`` (at rest where ``s`` had none; a DOF ``old``
        condensed and ``win`` keeps starts from its static response there)."""
        c = win.const
        lo0, hi0 = old.lo, old.hi
        n_old = old.n
        if old.reduction is None and win.reduction is None:
            a, b = max(lo0, win.lo), min(hi0, win.hi)

            def moved(x: FloatArray) -> FloatArray:
                y = np.zeros(win.n)
                if b > a:
                    y[a - win.lo : b - win.lo] = x[a - lo0 : b - lo0]
                return y

        else:
            pos = win.dofs - lo0
            inside = (pos >= 0) & (pos < hi0 - lo0)

            def moved(x: FloatArray) -> FloatArray:
                y = np.zeros(win.n)
                y[inside] = old.expand(x)[pos[inside]]
                return y

        u_full = np.zeros(win.n + 1)
        u_full[: win.n] = moved(s.u)
        slack = win.slack_from(old.droppers[s.slack])
        new = StepState.start(c, u_full, s.F, s.active, slack, s.prev_Fp)
        new.v[:] = moved(s.v)
        new.a[:] = moved(s.a)
        new.pM[:] = moved(s.pM)
        new.pC[:] = moved(s.pC)
        new.z, new.zv, new.za, new.f_int = s.z, s.zv, s.za, s.f_int
        old_dofs = old.dofs
        at = old_dofs[np.minimum(s.prev_dofs, max(n_old - 1, 0))]
        g = np.where(s.prev_dofs < n_old, at, self.line.ground)
        new.prev_dofs = win.to_local(g, self.line.ground)
        new.prev_coef = s.prev_coef
        return new
