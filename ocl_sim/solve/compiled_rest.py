"""The rest of a fast time step after the line's predictor, in one compiled call (numba).

In the average-acceleration scheme without bump stops or friction in the chains, a step is the
line's predictor (:meth:`~ocl_sim.solve.kernels.CompiledSubstitution.solve_product`) and then
a dozen small operations (:func:`ocl_sim.solve.stepper.advance`): the pantographs' right-hand
side and predictor, the penetrations at the predictor, the small contact / slack-dropper
system (:func:`~ocl_sim.solve.compiled_active_set.solve_dynamic`), the heads' response to the
contact forces, the Newmark recurrence of the line's vectors and the pantographs' update. From
Python each of them is a call of a few microseconds; :func:`rest_of_step` makes them one. The
same formulas in the same order as the Python path, the small dense products as loops: the two
agree to round-off (``tests/unit/solve/test_compiled_rest.py``).
"""

from __future__ import annotations

import numba
import numpy as np

from ocl_sim.solve.compiled_active_set import CONVERGED, solve_dynamic
from ocl_sim.solve.compiled_step import recur

__all__ = ["constants", "recurrence_constants", "rest_before_recurrence", "rest_of_step"]


@numba.njit(cache=True, nogil=True)
def _matvec(A, x):  # pragma: no cover - compiled
    out = np.zeros(A.shape[0])
    for r in range(A.shape[0]):
        s = 0.0
        for j in range(A.shape[1]):
            s += A[r, j] * x[j]
        out[r] = s
    return out


@numba.njit(cache=True, nogil=True)
def rest_of_step(  # pragma: no cover - compiled
    i, ue, z, zv, za, pM, pC, v, active, slack, extra, consts, line_consts, store, clock,
    F, dz, out_dofs, out_coef,
):  # fmt: skip
    """Step ``i`` after the line's predictor ``ue`` (see the module docstring): what
    :func:`rest_before_recurrence` does, and then the line's Newmark recurrence of ``pM``,
    ``pC`` (and ``v``) where the small system converged.

    Parameters
    ----------
    pM, pC, v
        The line's predictor vectors (recurred in place for the next step; ``v`` written
        where the velocity is kept).
    i, ue, z, zv, za, active, slack, extra, consts, line_consts, store, clock, F, dz,
    out_dofs, out_coef
        As :func:`rest_before_recurrence`.

    Returns
    -------
    status, iterations, n_out, Fp, z_new, za_new
        As :func:`rest_before_recurrence`.
    """
    status, it, n_out, Fp, z_new, za_new = rest_before_recurrence(
        i, ue, z, zv, za, active, slack, extra, consts, line_consts, store, clock, F, dz,
        out_dofs, out_coef,
    )  # fmt: skip
    if status == CONVERGED:
        c1, c4, d0, d2, with_velocity = recurrence_constants(consts)
        recur(ue[: pM.size], pM, pC, v, c1, c4, d0, d2, with_velocity)
    return status, it, n_out, Fp, z_new, za_new


@numba.njit(cache=True, nogil=True)
def recurrence_constants(consts):  # pragma: no cover - compiled
    """``(c1, 4 c0, d0, 2 d0, with_velocity)`` of the line's recurrence
    (:func:`~ocl_sim.solve.compiled_step.recur`) from :func:`rest_of_step`'s ``consts``."""
    sc = consts[14]
    return sc[1], 4.0 * sc[0], sc[4], 2.0 * sc[4], consts[15]


@numba.njit(cache=True, nogil=True)
def rest_before_recurrence(  # pragma: no cover - compiled
    i, ue, z, zv, za, active, slack, extra, consts, line_consts, store, clock,
    F, dz, out_dofs, out_coef,
):  # fmt: skip
    """Step ``i`` after the line's predictor ``ue``, all but the line's recurrence (see the
    module docstring; :func:`rest_of_step` adds it, the compiled loop recurs the vectors in
    pairs, :func:`~ocl_sim.solve.compiled_step.recur_pairs`).

    Parameters
    ----------
    i, ue
        The step and the line's predictor (length ``n + 1``; corrected in place).
    z, zv, za
        The pantographs' state (``zv`` updated in place).
    active, slack
        Trial sets: bool per pair (copied from the last step) and bool per dropper; the final
        sets on return.
    extra
        The extra head force of step ``i`` (empty: none).
    consts
        ``(M_p, C_p, head_force, heads, Ap_inv, Ap_inv_heads, Hc, H_pairs, head_of_pair,
        height_all, valid_all, dofs_all, shape_all, pair_pant, scalars, with_velocity)``,
        ``scalars = [c0, c1, c2, w, d0, d2, pC_v, dt, gam]``.
    line_consts
        The small system's and the column cache's arrays
        (:meth:`~ocl_sim.solve.active_set.ActiveSet.compiled_constants`), passed on to
        :func:`~ocl_sim.solve.compiled_active_set.solve_dynamic` (``store`` and ``clock``
        apart: they change).
    F, dz, out_dofs, out_coef
        Outputs of the small system.

    Returns
    -------
    status, iterations, n_out, Fp, z_new, za_new
        The small system's return code, its iterations and line-force DOFs, the pantographs'
        contact forces, new displacements and accelerations.
    """
    (Mp, Cp, head_force, heads, Ap_inv, Ap_inv_heads, Hc, H_pairs, head_of_pair, height_all,
     valid_all, dofs_all, shape_all, pair_pant, sc, with_velocity) = consts  # fmt: skip
    c0, c1, c2, w, d0, d2, pC_v, dt, gam = (sc[0], sc[1], sc[2], sc[3], sc[4], sc[5], sc[6],
                                            sc[7], sc[8])  # fmt: skip
    n_z = z.size
    n_p = heads.size
    t1 = np.empty(n_z)
    t2 = np.empty(n_z)
    for j in range(n_z):
        t1[j] = c0 * z[j] + c1 * zv[j] + c2 * za[j]
        t2[j] = (w * d0) * z[j] - pC_v * zv[j] - (w * d2) * za[j]
    rp = _matvec(Mp, t1)
    rC = _matvec(Cp, t2)
    for j in range(n_z):
        rp[j] = rp[j] + rC[j] + head_force[j]
    if extra.size:
        for p in range(n_p):
            rp[heads[p]] += extra[p]
    z_lin = _matvec(Ap_inv, rp)
    valid, dofs, shape = valid_all[i], dofs_all[i], shape_all[i]
    n_q, k = dofs.shape
    offset = np.empty(n_q)
    u0 = np.empty((n_q, k))
    for q in range(n_q):
        x = 0.0
        for j in range(k):
            u0[q, j] = ue[dofs[q, j]]
            x += shape[q, j] * u0[q, j]
        offset[q] = H_pairs[q] + z_lin[head_of_pair[q]] - height_all[i, q] - x
    status, it, n_out = solve_dynamic(
        ue, u0, valid, dofs, shape, offset, pair_pant, n_p, active, slack, Hc, store, clock,
        line_consts, 0, F, dz, out_dofs, out_coef,
    )  # fmt: skip
    Fp = np.zeros(n_p)
    z_new = np.empty(0)
    za_new = np.empty(0)
    if status != CONVERGED:
        return status, it, n_out, Fp, z_new, za_new
    for q in range(n_q):
        Fp[pair_pant[q]] += F[q]
    head = _matvec(Ap_inv_heads, Fp)
    z_new = np.empty(n_z)
    za_new = np.empty(n_z)
    for j in range(n_z):
        z_new[j] = z_lin[j] - w * head[j]
    for j in range(n_z):
        za_new[j] = c0 * (z_new[j] - z[j]) - c1 * zv[j] - c2 * za[j]
        zv[j] += dt * ((1.0 - gam) * za[j] + gam * za_new[j])
    return status, it, n_out, Fp, z_new, za_new


def constants(  # noqa: PLR0913 - the run's arrays, packed once
    pant, Ap_inv, Hc, Ap_inv_heads, H_pairs, head_of_pair, height_all, track_arrays,
    pair_pant, scalars, with_velocity, aset, max_iterations,
) -> tuple[tuple, tuple]:  # fmt: skip
    """The two constant tuples of :func:`rest_of_step` for a run: the pantographs' and pairs'
    (``track_arrays = (valid_all, dofs_all, shape_all)``) and the small system's and its column
    cache's (``aset`` an :class:`~ocl_sim.solve.active_set.ActiveSet`; the cache's store and
    clock are passed per step)."""
    valid_all, dofs_all, shape_all = track_arrays
    consts = (
        np.ascontiguousarray(pant.M), np.ascontiguousarray(pant.C), pant.head_force,
        pant.heads, Ap_inv, np.ascontiguousarray(Ap_inv_heads), np.ascontiguousarray(Hc),
        H_pairs, head_of_pair, height_all, valid_all, dofs_all, shape_all, pair_pant,
        np.asarray(scalars, dtype=float), bool(with_velocity),
    )  # fmt: skip
    return consts, aset.compiled_constants(max_iterations)
