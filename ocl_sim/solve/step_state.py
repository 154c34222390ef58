"""What one time step works on (:mod:`ocl_sim.solve.stepper`): its constants and the state.

:class:`StepConstants` holds what stays the same from step to step (the scheme's coefficients,
the factorised effective matrix of the line, the pantographs' effective matrix and its inverse,
the contact track), :class:`StepState` the state at the end of the last step (displacements,
velocities, accelerations of line and chains, contact and slack-dropper sets, the nonlinear
forces of the last step) and a step's work vectors.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ocl_sim.solve import compiled_rest
from ocl_sim.solve.active_set import MAX_ACTIVE_SET_ITERATIONS, ActiveSet
from ocl_sim.solve.banded import BandedCholesky, ColumnCache
from ocl_sim.solve.chain import ChainElements
from ocl_sim.solve.contact import ContactTrack
from ocl_sim.solve.kernels import CompiledSubstitution, RowProduct
from ocl_sim.solve.line_system import LineSystem, PantographStack
from ocl_sim.solve.settings import HHTCoefficients

__all__ = ["StepConstants", "StepState"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class StepConstants:
    """What does not change from step to step.

    Scheme: ``coef`` and its scalars ``dt, alpha, w, c0, c1, c2, d0, d1, d2, gam``;
    ``pC_v = w d1 − α``; ``fast`` (α = 0: the predictor vectors recur, see :func:`advance`);
    ``with_velocity`` (keep ``v`` current in the fast scheme, for a monitor).
    Line: ``n`` unknowns, ``ground``, the factor of the effective matrix, its ``cache``, the
    small system ``aset``, ``S = [M C (K)]`` in CSR arrays (its columns ``S_ncol``; the arrays
    ``None`` where ``product`` stands for it) and ``u_rest`` (response to the rest load of
    droppers slack at rest, or ``None``); in the fast scheme with the compiled kernels,
    ``compiled`` (the factor's compiled substitution) and ``product`` (``S`` row by row): the
    predictor's product and substitution in one call
    (:meth:`~ocl_sim.solve.kernels.CompiledSubstitution.solve_product`), else ``None``; with
    them and without chain elements, ``rest``: the constants of the rest of the step in one
    compiled call (:func:`~ocl_sim.solve.compiled_rest.rest_of_step`), else ``None``.
    Pantographs: the stack ``pant``, the effective matrix ``Ap``, its inverse and the inverse's
    head rows and columns, the chain elements (``None`` without any), the unit head loads, and
    ``head_extra``: the extra head force at every instant, ``(n_steps + 1, n_p)`` [N], or
    ``None`` (the constant head force alone).
    Pairs: pantograph and head DOF of each pair, static head heights of the pairs and the
    contact track's arrays (valid, dofs, shape, static heights with ``nan`` as 0).
    """

    coef: HHTCoefficients
    dt: float
    alpha: float
    w: float
    c0: float
    c1: float
    c2: float
    d0: float
    d1: float
    d2: float
    gam: float
    pC_v: float
    fast: bool
    with_velocity: bool
    n: int
    ground: int
    factor: BandedCholesky
    cache: ColumnCache
    aset: ActiveSet
    S_ncol: int
    S_indptr: NDArray[np.int32] | None
    S_indices: NDArray[np.int32] | None
    S_data: FloatArray | None
    u_rest: FloatArray | None
    pant: PantographStack
    Ap: FloatArray
    Ap_inv: FloatArray
    Hc: FloatArray
    Ap_inv_heads: FloatArray
    chain: ChainElements | None
    head_loads: FloatArray
    n_p: int
    pair_pant: NDArray[np.intp]
    head_of_pair: NDArray[np.intp]
    H_pairs: FloatArray
    valid_all: NDArray[np.bool_]
    dofs_all: NDArray[np.intp]
    shape_all: FloatArray
    height_all: FloatArray
    head_extra: FloatArray | None = None
    compiled: CompiledSubstitution | None = None
    product: RowProduct | None = None
    rest: tuple[tuple, tuple] | None = None

    @classmethod
    def build(
        cls,
        coef: HHTCoefficients,
        line: LineSystem,
        pant: PantographStack,
        track: ContactTrack,
        factor: BandedCholesky,
        aset: ActiveSet,
        u_rest: FloatArray | None,
        H_ref: FloatArray,
        with_velocity: bool,
        head_extra: FloatArray | None = None,
        product: RowProduct | None = None,
    ) -> StepConstants:
        """The constants of a run; ``H_ref`` the absolute head heights at the static start,
        ``head_extra`` the extra head forces per instant (or None); ``product``: ``[M C]``
        of ``line`` row by row where the caller has it (the window's moves,
        :mod:`ocl_sim.solve.window_blocks`), used where the compiled kernels take it."""
        w, alpha = coef.w, coef.alpha
        n = line.n
        compiled = factor.compiled() if alpha == 0.0 else None
        S = None
        if compiled is None or product is None or not product.usable:
            product = None
            S = sp.hstack([line.M, line.C] + ([line.K] if alpha != 0.0 else [])).tocsr()
            S.sum_duplicates()
        Ap = coef.effective(pant.M, pant.C, pant.K)
        Ap_inv = np.linalg.inv(Ap)
        n_p = int(pant.heads.size)
        head_loads = np.zeros((pant.n, n_p))
        head_loads[pant.heads, np.arange(n_p)] = -w
        pair_pant = track.pair_pantograph
        if compiled is not None and product is None:
            product = RowProduct(S.indptr, S.indices, S.data, n)
            if not product.usable:
                compiled = product = None
        height_all = np.nan_to_num(track.static_height_m)
        Hc = Ap_inv[np.ix_(pant.heads, pant.heads)]
        rest = None
        if product is not None and pant.elements.empty:
            rest = compiled_rest.constants(
                pant, Ap_inv, Hc, Ap_inv[:, pant.heads], H_ref[pair_pant],
                pant.heads[pair_pant], height_all, (track.valid, track.dofs, track.shape),
                pair_pant, [coef.c0, coef.c1, coef.c2, w, coef.d0, coef.d2, w * coef.d1 - alpha,
                            coef.dt, coef.gamma],
                with_velocity, aset, MAX_ACTIVE_SET_ITERATIONS,
            )  # fmt: skip
        return cls(
            coef=coef,
            dt=coef.dt,
            alpha=alpha,
            w=w,
            c0=coef.c0,
            c1=coef.c1,
            c2=coef.c2,
            d0=coef.d0,
            d1=coef.d1,
            d2=coef.d2,
            gam=coef.gamma,
            pC_v=w * coef.d1 - alpha,
            fast=alpha == 0.0,
            with_velocity=with_velocity,
            n=n,
            ground=line.ground,
            factor=factor,
            cache=aset.cache,
            aset=aset,
            S_ncol=(3 if alpha != 0.0 else 2) * n,
            S_indptr=None if S is None else S.indptr,
            S_indices=None if S is None else S.indices,
            S_data=None if S is None else S.data,
            u_rest=u_rest,
            pant=pant,
            Ap=Ap,
            Ap_inv=Ap_inv,
            Hc=Hc,
            Ap_inv_heads=Ap_inv[:, pant.heads],
            chain=None if pant.elements.empty else pant.elements,
            head_loads=head_loads,
            n_p=n_p,
            pair_pant=pair_pant,
            head_of_pair=pant.heads[pair_pant],
            H_pairs=H_ref[pair_pant],
            valid_all=track.valid,
            dofs_all=track.dofs,
            shape_all=track.shape,
            height_all=height_all,
            head_extra=head_extra,
            compiled=compiled,
            product=product,
            rest=rest,
        )


@dataclass(eq=False)
class StepState:
    """The state at the end of the last step, and the work vectors of a step.

    ``u_full`` is the line's displacement (length ``n + 1``, the last entry the ground) and
    ``u`` its first ``n`` entries, ``v`` and ``a`` velocity and acceleration (not kept in the
    fast scheme unless :attr:`StepConstants.with_velocity`); ``z, zv, za`` the pantographs'.
    ``F`` the pair forces, ``active`` and ``slack`` the contact and slack-dropper sets,
    ``prev_dofs, prev_coef`` the line force ``Σ coef·e_dofs`` of the nonlinear terms and
    ``prev_Fp`` the head forces of the last step, ``f_int`` the chain elements' forces.
    ``pbuf`` is ``[pM; pC; pK]``, the predictor's vectors (``S pbuf`` is the line's
    right-hand side); in the fast scheme they carry the line's state from step to step.
    ``buffers`` are the two end-of-step vectors the steps alternate between; ``an, vn, tmp``
    scratch.
    """

    u_full: FloatArray
    u: FloatArray
    v: FloatArray
    a: FloatArray
    z: FloatArray
    zv: FloatArray
    za: FloatArray
    F: FloatArray
    active: NDArray[np.bool_]
    slack: NDArray[np.intp]
    prev_dofs: NDArray[np.intp]
    prev_coef: FloatArray
    prev_Fp: FloatArray
    f_int: FloatArray
    pbuf: FloatArray
    pM: FloatArray
    pC: FloatArray
    pK: FloatArray
    buffers: tuple[FloatArray, FloatArray]
    an: FloatArray
    vn: FloatArray
    tmp: FloatArray

    @classmethod
    def start(
        cls,
        c: StepConstants,
        u_full: FloatArray,
        F: FloatArray,
        active: NDArray[np.bool_],
        slack: NDArray[np.intp],
        Fp_start: FloatArray,
    ) -> StepState:
        """At rest in the static state ``u_full`` (length ``n + 1``) with pair forces ``F``."""
        n, n_z = c.n, c.pant.n
        pbuf = np.zeros(c.S_ncol)
        s = cls(
            u_full=u_full,
            u=u_full[:n],
            v=np.zeros(n),
            a=np.zeros(n),
            z=np.zeros(n_z),
            zv=np.zeros(n_z),
            za=np.zeros(n_z),
            F=F,
            active=active,
            slack=slack,
            prev_dofs=np.zeros(0, dtype=np.intp),
            prev_coef=np.zeros(0),
            prev_Fp=Fp_start.copy(),
            f_int=np.zeros(n_z),
            pbuf=pbuf,
            pM=pbuf[:n],
            pC=pbuf[n : 2 * n],
            pK=pbuf[2 * n :],
            buffers=(np.zeros(n + 1), np.zeros(n + 1)),
            an=np.empty(n),
            vn=np.zeros(n),
            tmp=np.empty(n),
        )
        # Average acceleration (α = 0): the state (u, v, a) enters a step only through
        # pM = c0 u + c1 v + a and pC = d0 u + v, which recur as pM₁ = 4 c0 u₁ − c1 pC₀ − pM₀
        # and pC₁ = 2 d0 u₁ − pC₀ (from a₁ = c0 u₁ − pM₀, v₁ = d0 u₁ − pC₀): 5 in-place BLAS
        # passes per step instead of a dozen numpy passes. HHT keeps the general update.
        if c.fast:
            np.multiply(s.u, c.c0, out=s.pM)
            s.pM += c.c1 * s.v + c.c2 * s.a
            np.multiply(s.u, c.d0, out=s.pC)
            s.pC += s.v
        return s
