"""The small nonlinear system of each time step: contact forces and slack droppers together.

At the end of a step the line's displacement is ``u = u_lin + w·A⁻¹ P [F; λ]``: the predictor
plus the response to the pair forces ``F`` of the unilateral contacts
(:mod:`ocl_sim.solve.contact`) and the corrections ``λ`` of the slack droppers, ``P`` their
contact vectors and dropper columns and ``A⁻¹ e_k`` the columns of
:class:`~ocl_sim.solve.banded.ColumnCache`. :class:`ActiveSet` solves that dense system for a
trial set of pairs in contact and slack droppers and updates the sets from the result until
they are consistent (docs/dynamic.md; :mod:`ocl_sim.solve.dynamic`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.linalg.lapack import dgesv

from ocl_sim.errors import SolverError
from ocl_sim.solve import kernels
from ocl_sim.solve.banded import WINDOW_TOLERANCE, ColumnCache, ColumnCacheFullError
from ocl_sim.solve.compiled_active_set import (
    CACHE_FULL,
    CONVERGED,
    NEED_COLUMNS,
    SINGULAR,
    solve_dynamic,
)

__all__ = [
    "MAX_ACTIVE_SET_ITERATIONS",
    "NOT_CONVERGED_MESSAGE",
    "SINGULAR_MESSAGE",
    "ActiveSet",
]

#: Active-set iterations allowed per step before giving up.
MAX_ACTIVE_SET_ITERATIONS = 60

SINGULAR_MESSAGE = (
    "singular contact/dropper system in a time step; check the contact "
    "stiffness (solver.contact_stiffness_N_m) and the dropper stiffnesses"
)
NOT_CONVERGED_MESSAGE = (
    "the contact / slack-dropper active set did not converge within a time step; "
    "reduce solver.time_step_s"
)


def _use_compiled() -> bool:
    """Whether the dynamic steps take :func:`~ocl_sim.solve.compiled_active_set.solve_dynamic`
    (with the other compiled kernels, :func:`ocl_sim.solve.kernels.available`)."""
    return kernels.available()


class ActiveSet:
    """Contact forces and slack droppers at the end of a step: the small consistent system.

    Parameters: the column cache of the factorised matrix ``A``; the index standing for fixed
    DOFs; the solver indices of each dropper's upper and lower end; static tensions ``R``,
    tension and compression stiffnesses; the penalty stiffness; the weight ``1 + α`` of the
    new step's forces (1 for the static start).

    Works for the dynamic steps (``A`` the effective matrix, heads compliant through the
    pantographs' effective matrix) and for the static start (``A = K``, head heights unknown
    and the head forces given).
    """

    def __init__(
        self,
        cache: ColumnCache,
        ground: int,
        dropper_upper: NDArray[np.intp],
        dropper_lower: NDArray[np.intp],
        R: NDArray[np.float64],
        kt: NDArray[np.float64],
        kc_d: NDArray[np.float64],
        kc: float,
        weight: float,
    ) -> None:
        self.cache = cache
        self.ground = int(ground)
        self.up = dropper_upper
        self.low = dropper_lower
        self.R = R
        self.kt = kt
        self.rho = kc_d / kt
        self.can_slack = self.rho < 1.0
        self.all_can_slack = bool(np.all(self.can_slack))
        self.kc = kc
        self.w = weight
        nd = R.size
        self.drop_dofs = np.full((nd, 4), self.ground, dtype=np.intp)
        self.drop_dofs[:, 0] = self.up
        self.drop_dofs[:, 1] = self.low
        self.drop_coef = np.zeros((nd, 4))
        self.drop_coef[:, 0] = 1.0
        self.drop_coef[:, 1] = -1.0
        self.iterations = 0
        self._struct: dict[bytes, tuple] = {}
        self._pairs: tuple[NDArray[np.intp] | None, int] = (None, 0)
        self._row_cache: dict[int, NDArray[np.intp]] = {}
        self._diag_cache: dict[int, tuple] = {}

    def solve(
        self,
        u_lin: NDArray[np.float64],
        valid: NDArray[np.bool_],
        dofs: NDArray[np.intp],
        shape: NDArray[np.float64],
        offset: NDArray[np.float64],
        pair_pant: NDArray[np.intp],
        active: NDArray[np.bool_],
        slack: NDArray[np.intp],
        head_compliance: NDArray[np.float64] | None,
        head_force: NDArray[np.float64] | None,
    ):
        """Solve one step's nonlinear set.

        Parameters
        ----------
        u_lin
            Predictor, length ``n + 1`` (last entry the ground, 0); overwritten with the
            end-of-step displacement, which is also returned.
        valid, dofs, shape
            The pairs at this step (see :class:`~ocl_sim.solve.contact.ContactTrack`).
        offset
            Penetration of each pair for ``u = u_lin`` and the predicted heads [m].
        pair_pant
            Pantograph of each pair.
        active, slack
            Trial sets (from the previous step).
        head_compliance
            Dynamic: ``(A_p⁻¹)[heads, heads]``; the head of ``p`` moves by
            ``−w·Σ_r H[p, p_r] F_r``. ``None`` for the static start.
        head_force
            Static start: total force of each head [N]; the head heights are unknowns.

        Returns
        -------
        u, F, active, slack, heads_dz, coef_dofs, coef
            End-of-step line displacement (length ``n + 1``), pair forces, final sets, the head
            displacement from the predictor (dynamic) or head height offsets (static), and the
            line force ``Σ coef·e_dofs`` of the nonlinear terms.
        """
        if head_compliance is not None and _use_compiled():
            return self._solve_compiled(
                u_lin, valid, dofs, shape, offset, pair_pant, active, slack, head_compliance
            )
        kc, w, ground = self.kc, self.w, self.ground
        n_q = valid.size
        if self._pairs[0] is not pair_pant:  # the same array every step of a run
            self._pairs = (pair_pant, int(pair_pant.max(initial=-1)) + 1)
        n_p = self._pairs[1]
        active = active & valid
        static = head_compliance is None
        cache = self.cache
        u = u_lin  # corrected in place; a rejected trial's correction is subtracted again
        u0_dofs = u_lin[dofs]
        applied = None
        for it in range(MAX_ACTIVE_SET_ITERATIONS):
            self.iterations += 1
            qa = np.flatnonzero(active)
            m_c, m_s = qa.size, slack.size
            m = m_c + m_s
            F = np.zeros(n_q)
            if applied is not None:  # undo the rejected trial (to round-off)
                cache.add_to(u, applied[0], -applied[1])
                applied = None
            dz = np.zeros(n_p)
            if m == 0 and not static:
                coef_dofs = np.zeros(0, dtype=np.intp)
                coef = np.zeros(0)
            else:
                if m_s:
                    rdofs = np.concatenate([dofs[qa], self.drop_dofs[slack]])
                    rcoef = np.concatenate([shape[qa], self.drop_coef[slack]])
                else:
                    rdofs, rcoef = dofs[qa], shape[qa]
                D, cols, slots, X = self._structure(rdofs)
                P = np.zeros((m, D.size + 1))
                P[self._rows(m), cols] = rcoef
                P = P[:, :-1]
                G = P @ X @ P.T
                if static:
                    S, b = self._static_system(
                        G, qa, slack, offset, pair_pant, head_force, n_p, u_lin
                    )
                else:
                    S = w * G
                    pq = pair_pant[qa]
                    S[:m_c, :m_c] += w * head_compliance[pq[:, None], pq[None, :]]
                    S[self._diag(m_c)] += 1.0 / kc
                    if m_s:
                        S[m_c:, :] *= -1.0
                        ds = self._diag(m)[0][m_c:]
                        S[ds, ds] += 1.0 / ((1.0 - self.rho[slack]) * self.kt[slack])
                        b = np.concatenate(
                            [offset[qa], self.R[slack] / self.kt[slack] + self._elong(u_lin, slack)]
                        )
                    else:
                        b = offset[qa]
                _, _, sol, info = dgesv(S, b)
                if info != 0:
                    raise SolverError(SINGULAR_MESSAGE)
                F[qa] = sol[:m_c]
                coef = P.T @ sol[:m]
                coef_dofs = D
                applied = (slots, w * coef)
                cache.add_to(u, slots, applied[1])
                if static:
                    dz = sol[m:]
                else:
                    Fp = np.bincount(pair_pant[qa], weights=F[qa], minlength=n_p)
                    dz = -w * (head_compliance @ Fp)
            # consistency of the sets
            u[ground] = 0.0
            pen = offset + dz[pair_pant] - np.einsum("qk,qk->q", shape, u[dofs] - u0_dofs)
            new_active = valid & (pen > 0.0)
            T = self.R + self.kt * (u[self.up] - u[self.low])
            if not self.all_can_slack:  # a dropper as stiff in compression is linear
                T = np.where(self.can_slack, T, np.inf)
            new_slack = np.flatnonzero(T < 0.0)
            if (
                new_slack.size == slack.size
                and (new_active == active).all()
                and (new_slack == slack).all()
            ):
                return u, F, active, slack, dz, coef_dofs, coef
            if it > MAX_ACTIVE_SET_ITERATIONS // 2:
                # Cycling guard: change only the most violated item.
                new_active, new_slack = self._one_change(active, slack, new_active, pen, T)
            active, slack = new_active, new_slack
        raise SolverError(NOT_CONVERGED_MESSAGE)

    def _solve_compiled(self, u, valid, dofs, shape, offset, pair_pant, active, slack, Hc):
        """The dynamic step's set by :func:`~ocl_sim.solve.compiled_active_set.solve_dynamic`
        (the same results as the Python iteration to round-off), the cache filled between its
        calls where a trial set needs new columns."""
        if self._pairs[0] is not pair_pant:
            self._pairs = (pair_pant, int(pair_pant.max(initial=-1)) + 1)
        n_p = self._pairs[1]
        cache = self.cache
        n_q, n_d = valid.size, self.R.size
        act = active & valid
        slk = np.zeros(n_d, dtype=np.bool_)
        slk[slack] = True
        u0 = u[dofs]
        F, dz = np.zeros(n_q), np.zeros(n_p)
        cap = dofs.size + 2 * n_d
        out_dofs, out_coef = np.zeros(cap, dtype=np.intp), np.zeros(cap)
        line = self.compiled_constants(MAX_ACTIVE_SET_ITERATIONS)
        done = 0
        while True:
            status, it, n_out = solve_dynamic(
                u, u0, valid, dofs, shape, offset, pair_pant, n_p, act, slk, Hc, cache.store,
                cache.clock, line, done, F, dz, out_dofs, out_coef,
            )  # fmt: skip
            done += it
            self.iterations += it
            if status == CONVERGED:
                coef_dofs = out_dofs[:n_out].copy()
                return u, F, act, np.flatnonzero(slk), dz, coef_dofs, out_coef[:n_out].copy()
            if status == CACHE_FULL:
                raise ColumnCacheFullError()
            if status != NEED_COLUMNS:
                raise SolverError(SINGULAR_MESSAGE if status == SINGULAR else NOT_CONVERGED_MESSAGE)
            cache.slots(out_dofs[:n_out])  # the trial set's columns, computed where missing

    def compiled_constants(self, max_iterations: int) -> tuple:
        """What :func:`~ocl_sim.solve.compiled_active_set.solve_dynamic` reads of this set and
        its column cache besides the cache's store and clock (which change): ``(factor,
        half_width, tol, lo, hi, owner, used, slot_of, free, counts, ground, up, low, R, kt, rho,
        can_slack, kc, w, max_iterations)``."""
        cache = self.cache
        return (
            cache.factor.factor, int(cache.half_width), WINDOW_TOLERANCE, cache.lo, cache.hi,
            cache.owner, cache.used, cache.slot_of, cache.free, cache.counts, int(self.ground),
            self.up, self.low, self.R, self.kt, self.rho, self.can_slack, float(self.kc),
            float(self.w), int(max_iterations),
        )  # fmt: skip

    def _rows(self, m: int) -> NDArray[np.intp]:
        r = self._row_cache.get(m)
        if r is None:
            r = self._row_cache[m] = np.arange(m)[:, None]
        return r

    def _diag(self, m: int):
        d = self._diag_cache.get(m)
        if d is None:
            i = np.arange(m)
            d = self._diag_cache[m] = (i, i)
        return d

    def _structure(self, rdofs: NDArray[np.intp]):
        """DOFs involved, column of each entry, cache slots and ``(A⁻¹)[D, D]`` (memoised with
        the cache's eviction count at which it was last found valid)."""
        key = rdofs.tobytes()
        hit = self._struct.get(key)
        cache = self.cache
        if hit is not None:
            D, cols, slots, X, evictions = hit
            if evictions == cache.evictions or np.array_equal(
                cache.owner[slots], D
            ):  # no column evicted since, or not these
                if evictions != cache.evictions:
                    self._struct[key] = (D, cols, slots, X, cache.evictions)
                cache.used[slots] = cache.clock
                return D, cols, slots, X
        flat = rdofs.ravel().tolist()
        uniq = sorted(set(flat) - {self.ground})
        where = {d: j for j, d in enumerate(uniq)}
        # entries on the ground go to the extra last column (dropped)
        cols = np.array([where.get(d, len(uniq)) for d in flat], dtype=np.intp).reshape(rdofs.shape)
        D = np.array(uniq, dtype=np.intp)
        slots = cache.slots(D)
        X = cache.entries(slots, D)
        X = 0.5 * (X + X.T)
        if len(self._struct) > 4096:
            self._struct.clear()
        self._struct[key] = (D, cols, slots, X, cache.evictions)
        return D, cols, slots, X

    def _elong(self, u: NDArray[np.float64], idx: NDArray[np.intp]) -> NDArray[np.float64]:
        return u[self.up[idx]] - u[self.low[idx]]

    def _static_system(self, G, qa, slack, offset, pair_pant, head_force, n_p, u_lin):
        """Static start: unknowns ``[F_active, λ_slack, H_p]`` (head heights free, forces given).

        ``u_lin`` is the displacement without contact forces and slack corrections (zero, or
        the response to the rest load of droppers slack at rest).
        """
        m_c, m = qa.size, qa.size + slack.size
        S = np.zeros((m + n_p, m + n_p))
        S[:m, :m] = G
        S[:m_c, :m_c] += np.diag(np.full(m_c, 1.0 / self.kc))
        S[m_c:m, :m] *= -1.0
        S[m_c:m, m_c:m] += np.diag(1.0 / ((1.0 - self.rho[slack]) * self.kt[slack]))
        pq = pair_pant[qa]
        S[np.arange(m_c), m + pq] = -1.0  # − H_p: the head height is an unknown
        S[m + pq, np.arange(m_c)] = 1.0  # Σ F = F0 of each head
        b = np.concatenate(
            [
                offset[qa],
                self.R[slack] / self.kt[slack] + self._elong(u_lin, slack),
                np.asarray(head_force, dtype=float),
            ]
        )
        return S, b

    @staticmethod
    def _one_change(active, slack, new_active, pen, T):
        flip_c = np.flatnonzero(new_active != active)
        slack_set = np.zeros(T.size, dtype=bool)
        slack_set[slack] = True
        flip_s = np.flatnonzero((T < 0.0) != slack_set)
        vc = np.abs(pen[flip_c]) if flip_c.size else np.zeros(0)
        vs = np.abs(T[flip_s]) * 1e-6 if flip_s.size else np.zeros(0)
        a, s = active.copy(), slack_set.copy()
        if vc.size and (not vs.size or vc.max() >= vs.max()):
            i = flip_c[np.argmax(vc)]
            a[i] = ~a[i]
        elif vs.size:
            i = flip_s[np.argmax(vs)]
            s[i] = ~s[i]
        return a, np.flatnonzero(s)
