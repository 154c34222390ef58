"""One time step of the HHT-α integration of line and pantographs (:mod:`ocl_sim.solve.dynamic`).

:func:`advance` takes a :class:`~ocl_sim.solve.step_state.StepState` over one step, with the
:class:`~ocl_sim.solve.step_state.StepConstants` of the run:

1. predictor of the line (one back-substitution) and of the pantographs;
2. the contact forces and slack droppers at the end of the step
   (:class:`~ocl_sim.solve.active_set.ActiveSet`), with the chains' bump stops and friction
   iterated around it where there are any (:func:`_chain_step`);
3. Newmark update (for average acceleration, α = 0, the predictor vectors recur directly).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.linalg.blas import daxpy, dscal

try:  # scipy's compiled kernel, y += A x without allocating: private, stable for years
    from scipy.sparse._sparsetools import csr_matvec
except ImportError:  # pragma: no cover - a scipy that renamed its private kernels

    def csr_matvec(n_row, n_col, indptr, indices, data, x, y) -> None:
        """``y += A x`` for a CSR matrix (the same product through the public API)."""
        y += sp.csr_matrix((data, indices, indptr), shape=(n_row, n_col)) @ x


from ocl_sim.errors import SolverError
from ocl_sim.solve.active_set import NOT_CONVERGED_MESSAGE, SINGULAR_MESSAGE
from ocl_sim.solve.banded import ColumnCacheFullError
from ocl_sim.solve.compiled_active_set import CACHE_FULL, CONVERGED, NEED_COLUMNS, SINGULAR
from ocl_sim.solve.compiled_rest import rest_of_step
from ocl_sim.solve.compiled_step import newmark_recurrence
from ocl_sim.solve.step_state import StepConstants, StepState

__all__ = ["MAX_CHAIN_ITERATIONS", "advance"]

#: Iterations allowed for the state of the chains' bump stops and friction elements per step.
MAX_CHAIN_ITERATIONS = 40

FloatArray = NDArray[np.float64]
_NO_EXTRA = np.zeros(0)


def _predictor(c: StepConstants, s: StepState) -> None:
    """``pM = c0 u + c1 v + c2 a``, ``pC = w d0 u − (w d1 − α) v − w d2 a``, ``pK = α u``."""
    u, v, a, pM, pC, pK, tmp = s.u, s.v, s.a, s.pM, s.pC, s.pK, s.tmp
    c0, c1, c2, alpha = c.c0, c.c1, c.c2, c.alpha
    e0, e1, e2 = c.w * c.d0, c.pC_v, c.w * c.d2
    np.multiply(u, c0, out=pM)
    np.multiply(v, c1, out=tmp)
    pM += tmp
    np.multiply(u, e0, out=pC)
    np.multiply(v, e1, out=tmp)
    pC -= tmp
    if c2 != 0.0:
        np.multiply(a, c2, out=tmp)
        pM += tmp
    if e2 != 0.0:
        np.multiply(a, e2, out=tmp)
        pC -= tmp
    if alpha != 0.0:
        np.multiply(u, alpha, out=pK)


def _line_predictor(c: StepConstants, s: StepState, ue: FloatArray) -> None:
    """``ue = A⁻¹ (S pbuf − α·(last step's nonlinear force))`` (+ ``u_rest``), in place."""
    n, alpha = c.n, c.alpha
    ue_n = ue[:n]
    if c.product is not None:  # fast scheme, compiled: product and substitution in one call
        ue[c.ground] = 0.0
        c.compiled.solve_product(c.product, s.pM, s.pC, ue_n)
    else:
        if not c.fast:
            _predictor(c, s)
        ue_n[:] = 0.0
        csr_matvec(n, c.S_ncol, c.S_indptr, c.S_indices, c.S_data, s.pbuf, ue_n)
        if alpha != 0.0 and s.prev_dofs.size:
            ue[s.prev_dofs] -= alpha * s.prev_coef
        ue[c.ground] = 0.0
        c.factor.solve_inplace(ue_n)
    if c.u_rest is not None:
        ue_n += c.u_rest


def _pantograph_rhs(c: StepConstants, s: StepState, i: int) -> FloatArray:
    """Right-hand side of the pantographs' effective system of step ``i``, without this step's
    contact forces: the constant head force, and the extra head force of the instants ``i`` and
    ``i − 1`` weighted ``(1 + α) e_i − α e_{i−1}`` like every force of HHT-α (only where
    there is one: the constant-force path is the same arithmetic as without)."""
    pant, w, alpha, d0, d2 = c.pant, c.w, c.alpha, c.d0, c.d2
    z, zv, za = s.z, s.zv, s.za
    rp = pant.M @ (c.c0 * z + c.c1 * zv + c.c2 * za) + pant.C @ (
        (w * d0) * z - c.pC_v * zv - (w * d2) * za
    )
    rp += pant.head_force
    if c.head_extra is not None:
        e = c.head_extra
        rp[pant.heads] += e[i] if alpha == 0.0 else w * e[i] - alpha * e[i - 1]
    if alpha != 0.0:
        rp += alpha * (pant.K @ z)
        rp[pant.heads] += alpha * s.prev_Fp
    return rp


def _chain_step(c: StepConstants, s: StepState, i: int, ue: FloatArray, rhs: FloatArray):
    """One step with bump stops / friction in the chains: the chain state is iterated around
    the line's active set until both are consistent (see :mod:`ocl_sim.solve.chain`)."""
    chain, aset, coef, heads = c.chain, c.aset, c.coef, c.pant.heads
    z, zv, za = s.z, s.zv, s.za
    dofs, shape, valid = c.dofs_all[i], c.shape_all[i], c.valid_all[i]
    base = c.H_pairs - c.height_all[i]
    active, slack = s.active, s.slack
    w, alpha, d0 = coef.w, coef.alpha, coef.d0
    pCp = (w * d0) * z - (w * coef.d1 - alpha) * zv - (w * coef.d2) * za
    v_shift = (pCp - alpha * zv) / w
    target = v_shift / d0
    cu_lin = np.einsum("qk,qk->q", shape, ue[dofs])
    ue_saved = ue.copy()
    for _ in range(MAX_CHAIN_ITERATIONS):
        z0, G, f0, fG = chain.affine(c.Ap, rhs, target, c.head_loads, w)
        offset = base + z0[c.head_of_pair] - cu_lin
        u_new, F, act, slk, _, prev_dofs, prev_coef = aset.solve(
            ue, valid, dofs, shape, offset, c.pair_pant, active, slack, -G[heads, :] / w, None
        )
        Fp = np.bincount(c.pair_pant, weights=F, minlength=c.n_p)
        z_new = z0 + G @ Fp
        f_stuck = f0 + fG @ Fp
        if chain.update(z_new, d0 * z_new - v_shift, f_stuck):
            return u_new, F, act, slk, prev_dofs, prev_coef, Fp, z_new, chain.forces(z_new, f_stuck)
        ue[:] = ue_saved
        active, slack = act, slk
    raise SolverError(
        "the state of the pantographs' bump stops / friction elements did not settle within a "
        "time step; reduce solver.time_step_s"
    )


def _newmark_update(c: StepConstants, s: StepState, un: FloatArray, z_new: FloatArray) -> None:
    """``a₁ = c0 u₁ − pM`` and ``v₁ = d0 u₁ − (pC − α v₀)/w`` with the predictor's pM, pC."""
    c0, c1, c2, d0 = c.c0, c.c1, c.c2, c.d0
    pM, pC = s.pM, s.pC
    if c.fast and c.compiled is not None:
        newmark_recurrence(un, pM, pC, s.v, c0, c1, d0, c.with_velocity)
    elif c.fast:
        if c.with_velocity:
            np.multiply(un, d0, out=s.v)
            s.v -= pC
        dscal(-1.0, pM)
        daxpy(pC, pM, a=-c1)
        daxpy(un, pM, a=4.0 * c0)
        dscal(-1.0, pC)
        daxpy(un, pC, a=2.0 * d0)
    else:
        an, vn, tmp = s.an, s.vn, s.tmp
        np.multiply(un, c0, out=an)
        an -= pM
        np.multiply(un, d0, out=vn)
        np.multiply(s.v, c.alpha, out=tmp)
        np.subtract(pC, tmp, out=tmp)
        tmp /= c.w
        vn -= tmp
        s.a, s.an = an, s.a
        s.v, s.vn = vn, s.v
    s.u = un
    z, zv, za = s.z, s.zv, s.za
    za_new = c0 * (z_new - z) - c1 * zv - c2 * za
    zv += c.dt * ((1.0 - c.gam) * za + c.gam * za_new)
    s.za = za_new
    s.z = z_new


def _compiled_rest(c: StepConstants, s: StepState, i: int, ue: FloatArray) -> bool:
    """The rest of a fast step by :func:`~ocl_sim.solve.compiled_rest.rest_of_step`; False
    (nothing changed) where its small system needs a column wider than the cache's slots."""
    aset, cache = c.aset, c.cache
    act = s.active.copy()
    slk = np.zeros(aset.R.size, dtype=np.bool_)
    slk[s.slack] = True
    extra = c.head_extra[i] if c.head_extra is not None else _NO_EXTRA
    F, dz = np.zeros(act.size), np.zeros(c.n_p)
    cap = act.size * c.dofs_all.shape[2] + 2 * aset.R.size
    out_dofs, out_coef = np.zeros(cap, dtype=np.intp), np.zeros(cap)
    status, it, n_out, Fp, z_new, za_new = rest_of_step(
        i, ue, s.z, s.zv, s.za, s.pM, s.pC, s.v, act, slk, extra, *c.rest, cache.store,
        cache.clock, F, dz, out_dofs, out_coef,
    )  # fmt: skip
    aset.iterations += it
    if status == NEED_COLUMNS:
        return False
    if status != CONVERGED:
        raise (
            ColumnCacheFullError()
            if status == CACHE_FULL
            else SolverError(SINGULAR_MESSAGE if status == SINGULAR else NOT_CONVERGED_MESSAGE)
        )
    s.F, s.active, s.slack = F, act, np.flatnonzero(slk)
    s.prev_dofs, s.prev_coef, s.prev_Fp = out_dofs[:n_out].copy(), out_coef[:n_out].copy(), Fp
    s.u_full = ue
    s.u = ue[: c.n]
    s.z, s.za = z_new, za_new
    return True


def advance(c: StepConstants, s: StepState, i: int) -> None:
    """Take ``s`` from the end of step ``i − 1`` to the end of step ``i`` (in place)."""
    c.cache.tick()
    ue = s.buffers[i % 2]  # s.u is a view of the other buffer
    _line_predictor(c, s, ue)
    if c.rest is not None and _compiled_rest(c, s, i, ue):
        return
    rp = _pantograph_rhs(c, s, i)
    w = c.w
    if c.chain is None:
        dofs, shape = c.dofs_all[i], c.shape_all[i]
        z_lin = c.Ap_inv @ rp
        offset = c.H_pairs + z_lin[c.head_of_pair] - c.height_all[i]
        offset -= np.einsum("qk,qk->q", shape, ue[dofs])
        u_new, F, active, slack, _, prev_dofs, prev_coef = c.aset.solve(
            ue, c.valid_all[i], dofs, shape, offset, c.pair_pant, s.active, s.slack, c.Hc, None
        )
        Fp = np.bincount(c.pair_pant, weights=F, minlength=c.n_p)
        z_new = z_lin - w * (c.Ap_inv_heads @ Fp)
    else:
        u_new, F, active, slack, prev_dofs, prev_coef, Fp, z_new, s.f_int = _chain_step(
            c, s, i, ue, rp - c.alpha * s.f_int
        )
    s.F, s.active, s.slack = F, active, slack
    s.prev_dofs, s.prev_coef, s.prev_Fp = prev_dofs, prev_coef, Fp
    s.u_full = u_new
    _newmark_update(c, s, u_new[: c.n], z_new)
