"""Study: the window's absorbing zones statically condensed — fewer unknowns per step?

    python benchmarks/condensed_zones.py scenarios/annexA_id5.yaml --every 4 --xi 0.3
    python benchmarks/condensed_zones.py scenarios/annexA_id2.yaml --every 8 --xi 0.3 --time

A prototype of a possible window variant (issue 19, docs/benchmarks.md "Condensed absorbing
zones"), not the solver: it replaces :meth:`ocl_sim.solve.window.WindowRun.open` (and the
state's carry and the window loop) in this process only, and runs the steps from Python (the
compiled predictor and rest of the step, no compiled chunks).

In the part of each absorbing zone deeper than ``xi`` (the zone's damping ``σ_max ξ²`` above
``σ_max xi²``), the wire nodes that carry nothing but the wire (no dropper, support, clamp
mass or damper: rows of ``K``, ``M``, ``C`` equal to the wire's own) are condensed out,
except every ``every``-th node of each wire: each run of such nodes between two kept nodes
is replaced by its static response to them (Guyan), ``u_s = X u_m`` with
``X = −K_ss⁻¹ K_sm``, and the window's ``M``, ``C`` (its zone's damping included) and ``K``
become ``Tᵀ A T`` on the kept DOFs. The recorder sees the condensed DOFs at ``X u_m``; at a
move, a DOF that was condensed in the old window and is kept in the new one starts from
``X u_m`` of the old window (as do ``v``, ``a`` and the predictor vectors).

Prints one passage at the target forces against the direct method (the departures over issue
19's tolerances, as ``benchmarks/window_study.py``) and the windows' sizes; with ``--time``,
the median of 300 substitutions with the factor of the ninth window, condensed and not.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from ocl_sim.solve import dynamic, time_loop
from ocl_sim.solve import window as win_mod
from ocl_sim.solve.banded import BandedCholesky, ColumnCache
from ocl_sim.solve.line_system import (
    LineSystem,
    _wire_mass_matrix,
    line_active_set,
    slack_at_rest_load,
)
from ocl_sim.solve.step_state import StepConstants, StepState

sys.path.insert(0, str(Path(__file__).parent))
import window_study  # noqa: E402  (its passage and report)

OPTIONS = {"every": 4, "xi": 0.3, "time": False, "fine_ahead": float("inf")}
SIZES: list[tuple[int, int]] = []
OPEN_S: list[float] = []


@dataclass(eq=False)
class CondensedWindow(win_mod.Window):
    """A window whose local DOFs are ``keep`` (positions in ``[lo, hi)``); ``slaves`` at
    ``X`` times the kept values; ``lmap`` the local index of each line index."""

    keep: np.ndarray | None = None
    slaves: np.ndarray | None = None
    X: sp.csr_matrix | None = None
    lmap: np.ndarray | None = None

    @property
    def n(self) -> int:
        return int(self.keep.size)

    def expand(self, x: np.ndarray) -> np.ndarray:
        y = np.zeros(self.hi - self.lo)
        y[self.keep] = x[: self.keep.size]
        if self.slaves.size:
            y[self.slaves] = self.X @ x[: self.keep.size]
        return y

    def to_local(self, idx, ground):  # noqa: ARG002 - the line's ground maps to the window's
        return self.lmap[np.asarray(idx)]


_init = win_mod.WindowRun.__init__


def _run_init(self, *args, **kwargs) -> None:
    _init(self, *args, **kwargs)
    self.blocks = None
    line, model = self.line, self.line.model

    def sub(A):
        return sp.csr_matrix(A.tocsr()[line.perm][:, line.perm])

    rows = np.asarray(abs(line.K - sub(model.K_wires)).sum(axis=1)).ravel()
    attach = rows > 1e-12 * abs(line.K.diagonal()).max()
    rows = np.asarray(abs(line.M - sub(_wire_mass_matrix(model))).sum(axis=1)).ravel()
    attach |= rows > 1e-12 * abs(line.M.diagonal()).max()
    attach |= np.asarray(abs(sub(model.C_supports)).sum(axis=1)).ravel() > 0.0
    self._attach = attach
    from ocl_sim.solve.kernel_layout import RowProduct

    S = sp.hstack([line.M, line.C]).tocsr()
    S.sum_duplicates()
    self.line_k = RowProduct(S.indptr, S.indices, S.data, line.n).k
    self._nodes = [(line.index[w.dof_w], line.index[w.dof_theta]) for w in model.wires]


def _runs(
    self, lo: int, hi: int, sigma: np.ndarray, lead_m: float
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Runs of condensed nodes: (their local DOFs, the local DOFs of the two kept nodes)."""
    out, ground = [], self.line.ground
    deep = OPTIONS["xi"] ** 2 * self.ws.sponge_damping_per_s
    for iw, it in self._nodes:
        inside = (iw >= lo) & (iw < hi) & (it >= lo) & (it < hi) & (iw != ground) & (it != ground)
        js = np.flatnonzero(inside)
        if js.size < 3:
            continue
        lw, lt = iw[js] - lo, it[js] - lo
        far = self.x_dof_m[iw[js]] > lead_m + OPTIONS["fine_ahead"]
        cand = ((sigma[lw] > deep) | far) & ~self._attach[iw[js]] & ~self._attach[it[js]]
        cand &= (js % OPTIONS["every"]) != 0
        cand[0] = cand[-1] = False
        gap = np.r_[False, np.diff(js) != 1]  # a fixed node between: keep both neighbours
        cand[gap] = False
        cand[np.r_[gap[1:], False]] = False
        k, m = 0, js.size
        while k < m:
            if not cand[k]:
                k += 1
                continue
            a = k
            while k < m and cand[k]:
                k += 1
            slaves = np.ravel(np.column_stack([lw[a:k], lt[a:k]]))
            out.append((slaves, np.array([lw[a - 1], lt[a - 1], lw[k], lt[k]])))
    return out


def _open(self, rear_m: float, front_m: float) -> CondensedWindow:
    t0 = time.perf_counter()
    win = _condensed(self, rear_m, front_m)
    OPEN_S.append(time.perf_counter() - t0)
    return win


def _condensed(self, rear_m: float, front_m: float) -> CondensedWindow:
    line, ws = self.line, self.ws
    lo, hi, ends = win_mod.window_range(self.x_dof_m, rear_m, front_m, ws)
    n_full = hi - lo
    sigma = win_mod.sponge_damping_per_s(
        self.x_dof_m[lo:hi], ends, ws.sponge_m, ws.sponge_damping_per_s
    )
    M = sp.csr_matrix(line.M[lo:hi, lo:hi])
    C = sp.csr_matrix(sp.csr_matrix(line.C[lo:hi, lo:hi]) + sp.diags(sigma * self.mass_diag[lo:hi]))
    K = sp.csr_matrix(line.K[lo:hi, lo:hi])
    runs = _runs(self, lo, hi, sigma, front_m)
    slave = np.zeros(n_full, dtype=bool)
    for s, _ in runs:
        slave[s] = True
    keep, slaves = np.flatnonzero(~slave), np.flatnonzero(slave)
    n = keep.size
    red = np.full(n_full, -1)
    red[keep] = np.arange(n)
    rows, cols, vals = [keep], [np.arange(n)], [np.ones(n)]
    for s, m in runs:
        X = -np.linalg.solve(K[s][:, s].toarray(), K[s][:, m].toarray())
        rows.append(np.repeat(s, m.size))
        cols.append(np.tile(red[m], s.size))
        vals.append(X.ravel())
    T = sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n_full, n)
    )
    mck = tuple(sp.csr_matrix(T.T @ A @ T) for A in (M, C, K))
    lmap = np.full(line.n + 1, n, dtype=np.intp)
    lmap[lo + keep] = np.arange(n)
    perm = line.perm[lo:hi][keep]
    index = np.full(line.model.n_dof, n, dtype=np.intp)
    index[perm] = np.arange(n)
    d = line.model.droppers
    wline = LineSystem(
        model=line.model,
        perm=perm,
        index=index,
        dropper_upper=index[d.upper_dof],
        dropper_lower=index[d.lower_dof],
        matrices=lambda: mck,
    )
    factor = BandedCholesky(self.coef.effective(*mck))
    g = wline.ground
    drops = np.flatnonzero((wline.dropper_upper != g) | (wline.dropper_lower != g))
    aset = line_active_set(
        ColumnCache(factor, capacity=4096), wline, self.R, self.kc, self.coef.w, drops
    )
    f_rest = slack_at_rest_load(wline, self.R)
    u_rest = None if f_rest is None else factor.solve(f_rest[:n])
    track = replace(self.track, dofs=lmap[self.track.dofs], ground=n)
    const = StepConstants.build(
        self.coef, wline, self.pant, track, factor, aset, u_rest, self.H0,
        with_velocity=self.with_velocity, head_extra=self.head_extra,
    )  # fmt: skip
    SIZES.append((n_full, n))
    if OPTIONS["time"] and len(SIZES) == 9:
        full = BandedCholesky(self.coef.effective(M, C, K))
        k = None if const.product is None else const.product.k
        print(
            f"  substitution (median of 300): {n_full} DOFs {_median_us(full):.1f} us, "
            f"condensed {n} DOFs {_median_us(factor):.1f} us; product rows k "
            f"{self.line_k} -> {k}",
            flush=True,
        )
    Xs = sp.csr_matrix(T[slaves])
    return CondensedWindow(lo, hi, front_m + ws.chunk_m, drops, const, keep, slaves, Xs, lmap)


def _median_us(factor: BandedCholesky) -> float:
    solver = factor.compiled()
    b = np.random.default_rng(1).standard_normal(factor.n)
    times = []
    for _ in range(300):
        x = b.copy()
        t = time.perf_counter()
        solver.solve_inplace(x) if solver is not None else factor.solve_inplace(x)
        times.append(time.perf_counter() - t)
    return 1e6 * float(np.median(times))


def _start(self, u_full, F, active, slack, Fp_start, rear_m, front_m) -> StepState:
    win = self.open(rear_m, front_m)
    self.window = win
    u = np.zeros(win.n + 1)
    u[: win.n] = u_full[win.lo + win.keep]
    return StepState.start(win.const, u, F, active, win.slack_from(slack), Fp_start)


def _carry(self, s: StepState, old: CondensedWindow, win: CondensedWindow) -> StepState:
    pos = win.lo + win.keep - old.lo
    inside = (pos >= 0) & (pos < old.hi - old.lo)

    def moved(x):
        y = np.zeros(win.n)
        y[inside] = old.expand(x)[pos[inside]]
        return y

    u_full = np.zeros(win.n + 1)
    u_full[: win.n] = moved(s.u)
    new = StepState.start(
        win.const, u_full, s.F, s.active, win.slack_from(old.droppers[s.slack]), s.prev_Fp
    )
    new.v[:], new.a[:], new.pM[:], new.pC[:] = moved(s.v), moved(s.a), moved(s.pM), moved(s.pC)
    new.z, new.zv, new.za, new.f_int = s.z, s.zv, s.za, s.f_int
    at = old.lo + old.keep[np.minimum(s.prev_dofs, old.n - 1)]
    new.prev_dofs = win.lmap[np.where(s.prev_dofs < old.n, at, self.line.ground)]
    new.prev_coef = s.prev_coef
    return new


def _window_loop(run, s, u_rec, rec, t, xs, progress):
    n_steps = t.size - 1
    lead, rear = xs.max(axis=1).tolist(), xs.min(axis=1).tolist()
    lo = run.window.lo
    rec.section.moving_part(lo, run.window.hi)
    for i in range(1, n_steps + 1):
        win = run.window
        if lead[i] > win.front_m:
            s = run.move(s, rear[i - 1], lead[i - 1])
            win = run.window
            u_rec[lo : win.lo] = 0.0
            lo = win.lo
            rec.section.moving_part(win.lo, win.hi)
        time_loop.advance(win.const, s, i)
        u_rec[win.lo : win.hi] = win.expand(s.u)
        rec.record(i, u_rec, s.F, s.z, s.slack.size)
    run.finish()
    return s


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", type=Path)
    parser.add_argument("--every", type=int, default=4, help="keep every n-th wire node")
    parser.add_argument("--xi", type=float, default=0.3, help="condense deeper than this")
    parser.add_argument("--window", default="{}", help="solver.window fields (JSON)")
    parser.add_argument("--time", action="store_true", help="time the substitutions")
    parser.add_argument("--plain", action="store_true", help="the window uncondensed too")
    parser.add_argument(
        "--fine-ahead", type=float, default=float("inf"), help="condense beyond this ahead [m]"
    )
    args = parser.parse_args(argv)
    OPTIONS.update(every=args.every, xi=args.xi, time=args.time, fine_ahead=args.fine_ahead)
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.solve.settings import WindowSettings

    sc = load_scenario(args.scenario).scenario
    ref, wall = window_study._passage(sc, method="direct")
    print(f"{'direct':60s} wall {wall:6.1f} s", flush=True)
    ws = WindowSettings(**json.loads(args.window))
    if args.plain:
        cur, wall = window_study._passage(sc, method="window", window=ws)
        window_study._report(f"window {args.window}", ref, cur, wall)
    win_mod.WindowRun.__init__, win_mod.WindowRun.open = _run_init, _open
    win_mod.WindowRun.start, win_mod.WindowRun._carry = _start, _carry
    dynamic.window_loop = _window_loop
    cur, wall = window_study._passage(sc, method="window", window=ws)
    label = f"condensed every {args.every}, xi {args.xi}, ahead {args.fine_ahead}, {args.window}"
    window_study._report(label, ref, cur, wall)
    sizes = np.array(SIZES)
    move_ms = 1e3 * np.median(OPEN_S)
    print(
        f"  windows: {len(SIZES)}; DOFs (median) {np.median(sizes[:, 0]):.0f} -> "
        f"{np.median(sizes[:, 1]):.0f} condensed; a move (median) {move_ms:.0f} ms",
        flush=True,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
