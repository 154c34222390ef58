"""The small system of a dynamic time step in one compiled call (numba).

:class:`~ocl_sim.solve.active_set.ActiveSet` solves, in every time step, a dense system of a
few contact forces and slack-dropper corrections (typically 2–6 unknowns on 10–14 columns of
``A⁻¹``) and updates the trial sets until they are consistent. In Python that is some forty
numpy calls on arrays of a few dozen entries per iteration, ≈ 0.3 ms per step — more than the
step's whole banded substitution. :func:`solve_dynamic` runs the same iteration compiled:

* ``X = (A⁻¹)[D, D]`` on the set's DOFs ``D`` from the cached columns, symmetrised as
  ``½(X + Xᵀ)``, and ``G = P X Pᵀ`` (the ground's entries dropped); the system ``S``, ``b``
  assembled as in :meth:`ActiveSet.solve`; Gaussian elimination with partial pivoting
  (``dgesv``'s method);
* the correction ``u += w Σ_d coef_d · (A⁻¹ e_d)`` over each column's window; a new trial's
  in place of a rejected one's in one pass (``u += w Σ_d (new − old)_d · (A⁻¹ e_d)``), the
  droppers' elongations at the predictor kept for the right-hand side;
* the consistency of the sets (penetrations, dropper tensions) and, after half the allowed
  iterations, the same cycling guard (only the most violated item changes).

Where a trial set needs a column of ``A⁻¹`` that the
:class:`~ocl_sim.solve.banded.ColumnCache` does not hold, it computes it into the cache
(:func:`~ocl_sim.solve.compiled_column.fill_slot`); only a column wider than the cache's slots
(a static stiffness) returns :data:`NEED_COLUMNS` with the set's DOFs and its trial sets, for
the caller to fill the cache and call again.

The arithmetic is the Python path's in another order (loops instead of BLAS and LAPACK
calls): the two agree to round-off (``tests/unit/solve/test_compiled_active_set.py``), and the
compiled one is what the pinned validation reference is computed with (docs/validation.md 1.1).
"""

from __future__ import annotations

import numba
import numpy as np

from ocl_sim.solve.compiled_column import FULL, TOO_WIDE, fill_slot

__all__ = [
    "CACHE_FULL",
    "CONVERGED",
    "NEED_COLUMNS",
    "NOT_CONVERGED",
    "SINGULAR",
    "solve_dynamic",
]

#: Return codes of :func:`solve_dynamic`.
CONVERGED, NEED_COLUMNS, SINGULAR, NOT_CONVERGED, CACHE_FULL = 0, 1, 2, 3, 4


@numba.njit(cache=True, nogil=True)
def _gauss(S, b):  # pragma: no cover - compiled
    """``S x = b`` by elimination with partial pivoting, in place; False where a pivot is 0."""
    m = b.size
    for j in range(m):
        p = j
        big = abs(S[j, j])
        for i in range(j + 1, m):
            if abs(S[i, j]) > big:
                big = abs(S[i, j])
                p = i
        if big == 0.0:
            return False
        if p != j:
            for c in range(m):
                S[j, c], S[p, c] = S[p, c], S[j, c]
            b[j], b[p] = b[p], b[j]
        inv = 1.0 / S[j, j]
        for i in range(j + 1, m):
            f = S[i, j] * inv
            if f != 0.0:
                for c in range(j + 1, m):
                    S[i, c] -= f * S[j, c]
                b[i] -= f * b[j]
    for j in range(m - 1, -1, -1):
        x = b[j]
        for c in range(j + 1, m):
            x -= S[j, c] * b[c]
        b[j] = x / S[j, j]
    return True


@numba.njit(cache=True, nogil=True)
def _add_column(u, store, lo, hi, slot_of, d, c):  # pragma: no cover - compiled
    """``u[lo:hi] += c · column(d)`` over the column's window."""
    s = slot_of[d]
    a = lo[s]
    col = store[s]
    for i in range(hi[s] - a):
        u[a + i] += c * col[i]


@numba.njit(cache=True, nogil=True)
def _change(  # pragma: no cover - compiled
    u, store, lo, hi, slot_of, new_d, new_c, n_new, old_d, old_c, n_old, w
):
    """``u += w Σ (new − old)_d · column(d)`` over the union of two sorted DOF lists: the
    correction of a new trial in place of the one applied (one pass per column, where undoing
    the old and adding the new would make two)."""
    i = j = 0
    while i < n_new or j < n_old:
        if j >= n_old or (i < n_new and new_d[i] < old_d[j]):
            d, c = new_d[i], new_c[i]
            i += 1
        elif i >= n_new or old_d[j] < new_d[i]:
            d, c = old_d[j], -old_c[j]
            j += 1
        else:
            d, c = new_d[i], new_c[i] - old_c[j]
            i += 1
            j += 1
        c *= w
        if c != 0.0:
            _add_column(u, store, lo, hi, slot_of, d, c)


@numba.njit(cache=True, nogil=True)
def solve_dynamic(  # noqa: PLR0913, PLR0912, PLR0915 - one compiled iteration, its data flat
    u, u0, valid, dofs, shape, offset, pair_pant, n_p, active, slack, Hc, store, clock, line,
    done, F, dz, out_dofs, out_coef,
):  # fmt: skip  # pragma: no cover - compiled
    """One step's consistent contact / slack-dropper set (see the module docstring).

    Parameters
    ----------
    u, u0
        Predictor (length ``n + 1``, the ground last), corrected in place; ``u0 = u[dofs]``
        at the predictor (the same array over the calls of one step).
    valid, dofs, shape, offset, pair_pant, n_p
        The pairs of the step, their penetrations at the predictor, their pantographs.
    active, slack
        Trial sets on entry (bool per pair, bool per dropper); the final sets on return (the
        trial sets on :data:`NEED_COLUMNS`).
    Hc
        ``(A_p⁻¹)[heads, heads]``.
    store, clock
        The column cache's store and clock (they change between steps).
    line
        :meth:`~ocl_sim.solve.active_set.ActiveSet.compiled_constants`:
        ``(factor, half_width, tol, lo, hi, owner, used, slot_of, free, counts, ground, up, low,
        R, kt, rho, can_slack, kc, w, max_iterations)`` — the factor of ``A`` and the first
        half-width and tolerance of a column's window
        (:func:`~ocl_sim.solve.compiled_column.fill_slot`), the cache's arrays (``used`` marked
        for the columns used, missing ones computed into their slots), the droppers, the
        penalty, the weight and the iterations allowed in all.
    done
        Iterations already taken (by earlier calls of this step).
    F, dz, out_dofs, out_coef
        Outputs: pair forces, head displacements, the DOFs and coefficients of the line force
        of the nonlinear terms (the set's DOFs on :data:`NEED_COLUMNS`).

    Returns
    -------
    status, iterations, n_out
        A return code, the iterations taken by this call, the number of ``out_dofs``.
    """
    (factor, half_width, tol, lo, hi, owner, used, slot_of, free, counts, ground, up, low, R, kt,
     rho, can_slack, kc, w, max_iterations) = line  # fmt: skip
    n_q, k = dofs.shape
    n_d = R.size
    kk = max(k, 2)
    qa = np.empty(n_q, np.intp)
    sl = np.empty(n_d, np.intp)
    pen = np.empty(n_q)
    T = np.empty(n_d)
    new_active = np.empty(n_q, np.bool_)
    new_slack = np.empty(n_d, np.bool_)
    Fp = np.zeros(n_p)
    el0 = np.empty(n_d)  # the droppers' elongations at the predictor
    for d in range(n_d):
        el0[d] = u[up[d]] - u[low[d]]
    prev_dofs = np.empty(out_dofs.size, np.intp)  # the correction applied: DOFs, coefficients
    prev_coef = np.empty(out_dofs.size)
    n_applied = 0
    for q in range(n_q):
        active[q] = active[q] and valid[q]
    it = 0
    while done + it < max_iterations:
        it += 1
        m_c = 0
        for q in range(n_q):
            if active[q]:
                qa[m_c] = q
                m_c += 1
        m_s = 0
        for d in range(n_d):
            if slack[d]:
                sl[m_s] = d
                m_s += 1
        m = m_c + m_s
        for q in range(n_q):
            F[q] = 0.0
        for p in range(n_p):
            dz[p] = 0.0
        n_out = 0
        if m:
            rd = np.full((m, kk), ground, np.intp)
            rc = np.zeros((m, kk))
            for a in range(m_c):
                for j in range(k):
                    rd[a, j] = dofs[qa[a], j]
                    rc[a, j] = shape[qa[a], j]
            for a in range(m_s):
                rd[m_c + a, 0] = up[sl[a]]
                rd[m_c + a, 1] = low[sl[a]]
                rc[m_c + a, 0] = 1.0
                rc[m_c + a, 1] = -1.0
            # the set's DOFs, sorted, without the ground
            flat = np.sort(rd.ravel())
            for t in range(flat.size):
                d = flat[t]
                if d != ground and (n_out == 0 or out_dofs[n_out - 1] != d):
                    out_dofs[n_out] = d
                    n_out += 1
            for t in range(n_out):  # the set's columns, computed where missing
                d = out_dofs[t]
                sd = slot_of[d]
                if sd < 0:
                    sd = fill_slot(
                        factor, half_width, tol, store, lo, hi, owner, used, slot_of, free,
                        counts, clock, d,
                    )  # fmt: skip
                    if sd == FULL:
                        return CACHE_FULL, it, n_out
                    if sd == TOO_WIDE:  # the caller fills the store: undo the trial applied
                        _change(u, store, lo, hi, slot_of, out_dofs, out_coef, 0,
                                prev_dofs, prev_coef, n_applied, w)  # fmt: skip
                        return NEED_COLUMNS, it - 1, n_out
                used[sd] = clock
            # X = ½(A⁻¹ + A⁻ᵀ) on the set's DOFs, then G = P X Pᵀ with each row's entries
            # as local indices into X (−1: the ground, or a zero coefficient)
            X = np.zeros((n_out, n_out))
            for t in range(n_out):
                sd = slot_of[out_dofs[t]]
                a0, n0 = lo[sd], hi[sd] - lo[sd]
                col = store[sd]
                for r in range(n_out):
                    i = out_dofs[r] - a0
                    if 0 <= i < n0:
                        X[r, t] = col[i]
            for t in range(n_out):
                for r in range(t + 1, n_out):
                    x = 0.5 * (X[r, t] + X[t, r])
                    X[r, t] = x
                    X[t, r] = x
            ri = np.full((m, kk), -1, np.intp)
            for a in range(m):
                for i in range(kk):
                    if rd[a, i] != ground and rc[a, i] != 0.0:
                        ri[a, i] = np.searchsorted(out_dofs[:n_out], rd[a, i])
            S = np.zeros((m, m))
            for a in range(m):
                for b in range(a, m):
                    g = 0.0
                    for i in range(kk):
                        ti = ri[a, i]
                        if ti < 0:
                            continue
                        h = 0.0
                        for j in range(kk):
                            tj = ri[b, j]
                            if tj >= 0:
                                h += X[ti, tj] * rc[b, j]
                        g += rc[a, i] * h
                    S[a, b] = w * g
                    S[b, a] = w * g
            rhs = np.empty(m)
            for a in range(m_c):
                pa = pair_pant[qa[a]]
                for b in range(m_c):
                    S[a, b] += w * Hc[pa, pair_pant[qa[b]]]
                S[a, a] += 1.0 / kc
                rhs[a] = offset[qa[a]]
            for a in range(m_s):
                r = m_c + a
                d = sl[a]
                for b in range(m):
                    S[r, b] = -S[r, b]
                S[r, r] += 1.0 / ((1.0 - rho[d]) * kt[d])
                rhs[r] = R[d] / kt[d] + el0[d]
            if not _gauss(S, rhs):
                return SINGULAR, it, 0
            for a in range(m_c):
                F[qa[a]] = rhs[a]
            for t in range(n_out):
                out_coef[t] = 0.0
            for a in range(m):
                for i in range(kk):
                    if ri[a, i] >= 0:
                        out_coef[ri[a, i]] += rc[a, i] * rhs[a]
            for p in range(n_p):
                Fp[p] = 0.0
            for a in range(m_c):
                Fp[pair_pant[qa[a]]] += rhs[a]
            for p in range(n_p):
                x = 0.0
                for r in range(n_p):
                    x += Hc[p, r] * Fp[r]
                dz[p] = -w * x
        # this trial's correction in place of the last one's (none where m = 0)
        _change(u, store, lo, hi, slot_of, out_dofs, out_coef, n_out,
                prev_dofs, prev_coef, n_applied, w)  # fmt: skip
        prev_dofs[:n_out] = out_dofs[:n_out]
        prev_coef[:n_out] = out_coef[:n_out]
        n_applied = n_out
        # consistency of the sets
        u[ground] = 0.0
        same = True
        for q in range(n_q):
            x = 0.0
            for j in range(k):
                x += shape[q, j] * (u[dofs[q, j]] - u0[q, j])
            pen[q] = offset[q] + dz[pair_pant[q]] - x
            new_active[q] = valid[q] and pen[q] > 0.0
            same = same and new_active[q] == active[q]
        for d in range(n_d):
            T[d] = R[d] + kt[d] * (u[up[d]] - u[low[d]])
            new_slack[d] = can_slack[d] and T[d] < 0.0
            same = same and new_slack[d] == slack[d]
        if same:
            return CONVERGED, it, n_out
        if done + it - 1 > max_iterations // 2:  # cycling guard: only the most violated item
            best, big = -1, -1.0
            for q in range(n_q):
                if new_active[q] != active[q] and abs(pen[q]) > big:
                    best, big = q, abs(pen[q])
            big_c = big
            big = -1.0
            best_s = -1
            for d in range(n_d):
                if new_slack[d] != slack[d] and abs(T[d]) * 1e-6 > big:
                    best_s, big = d, abs(T[d]) * 1e-6
            if best >= 0 and (best_s < 0 or big_c >= big):
                active[best] = not active[best]
            elif best_s >= 0:
                slack[best_s] = not slack[best_s]
        else:
            for q in range(n_q):
                active[q] = new_active[q]
            for d in range(n_d):
                slack[d] = new_slack[d]
    return NOT_CONVERGED, it, 0
