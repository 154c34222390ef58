"""Time integration of the pantographs passing the line (EN 50318:2018, 5.1, 8, 9; design §4).

Formulation
-----------
* Line: small displacements ``u`` about the static equilibrium without pantographs (constant
  tensions, A.2.1). Linear part ``M ü + C u̇ + K u`` with ``K`` the stiffness with every dropper
  taut (:attr:`Model.K`) and ``C = α M_w + β K_w + C_supports`` — Rayleigh damping of the *wires*
  (A.2.1, eq. A.1: "the mass and stiffness matrices of the overhead contact line (contact wire
  and messenger wire terms)"; stitch wires are wires too) plus the messenger-support dampers
  (Table A.1). The dropper springs, the clamp, dropper and steady-arm masses and the support
  springs are not in the Rayleigh term (``rayleigh_on="wires"``, the default);
  ``rayleigh_on="wires_and_droppers"`` adds ``β K_droppers`` and ``"line"`` uses the line's whole
  ``M`` and ``K``, for the sensitivity study of ``docs/dynamic.md``.
* Droppers are tension-only: dropper ``i`` of static tension ``R_i`` carries
  ``T_i = R_i + k_t·δ_i`` while that is positive, else ``ρ_i·T_i`` (``ρ = k_comp/k_t``, 0 in
  Annex A). Relative to the all-taut ``K`` a slack dropper adds the force ``B_i λ_i`` with
  ``λ_i = (1 − ρ_i) T_i`` — a rank-one correction. A dropper slack in the equilibrium
  (``dropper_lengths`` form finding) has ``R_i = −k_t·gap_i``: it stays slack until stretched
  by its gap, and a constant load cancels its correction at rest (``_slack_at_rest_load``).
* Pantographs: lumped chains (``ocl_sim.model.pantograph``) about their static working position
  at standstill, where the head carries the static force ``F0`` (uplift at working height:
  the roof spring is neutral there). They are kept out of the line's matrix: each chain is
  integrated with its own small effective matrix and coupled to the line only through the
  contact forces, which are unknowns of the same small system as the slack droppers. The line's
  matrix stays banded and is factorised once, whatever the number and position of pantographs.
  Bump stops and Coulomb friction inside a chain: :mod:`ocl_sim.solve.chain`.
* Contact: unilateral penalty spring per (pantograph, contact wire) pair, see
  :mod:`ocl_sim.solve.contact`.

Time stepping
-------------
HHT-α (``α ∈ [−1/3, 0]``; ``α = 0`` is Newmark's average acceleration, ``β = 1/4``, ``γ = 1/2``)
with a fixed step. The effective matrix ``A = M/(β Δt²) + (1+α) γ/(β Δt) C + (1+α) K`` of the
line is factorised once (banded Cholesky, :mod:`ocl_sim.solve.banded`). Each step:

1. predictor ``u_lin = A⁻¹ r`` with everything known (one back-substitution) and ``z_lin`` of
   the pantographs;
2. the contact forces ``F`` and the slack-dropper corrections ``λ`` at the *end* of the step
   solve a small dense system (Woodbury: ``u = u_lin + (1+α) A⁻¹ P [F; λ]``, ``P`` the contact
   vectors and dropper columns), for a trial active set (pairs in contact, slack droppers);
   the set is updated from the resulting state until it is consistent — no one-step lag and no
   large dense solve. The columns ``A⁻¹ e_k`` come from :class:`~ocl_sim.solve.banded.ColumnCache`;
3. Newmark update (for average acceleration the predictor vectors ``M``- and ``C``-parts recur
   directly, without velocity and acceleration vectors).

Initial state: the static equilibrium of line and pantographs raised at standstill (the same
active-set solution with the static stiffness ``K`` and the head forces ``F0``), with zero
velocities and accelerations; then the train runs at constant speed.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.linalg.blas import daxpy, dscal

from ocl_sim.errors import SolverError
from ocl_sim.model import elements
from ocl_sim.model.elements import hermite_shape
from ocl_sim.model.mesh import locate
from ocl_sim.model.model import Model
from ocl_sim.results.files import TimeSeries
from ocl_sim.solve.banded import BandedCholesky, ColumnCache
from ocl_sim.solve.chain import ChainElements
from ocl_sim.solve.contact import ActiveSet, ContactTrack, contact_track, contact_wires
from ocl_sim.solve.equilibrium import slack_at_rest_force_N

__all__ = [
    "RAYLEIGH_ON",
    "DynamicSettings",
    "LineSystem",
    "PantographInput",
    "Simulation",
    "simulate",
]

#: Which stiffness the β-term of the Rayleigh damping multiplies.
RAYLEIGH_ON = ("wires", "wires_and_droppers", "line")
#: Head or wire displacement [m] taken as divergence.
DIVERGENCE_M = 5.0


@dataclass(frozen=True)
class DynamicSettings:
    """Numerical settings of the dynamic solve (``solver`` of the scenario).

    Attributes
    ----------
    time_step_s
        Fixed time step [s].
    contact_stiffness_N_m
        Penalty stiffness of the contact [N/m].
    rayleigh_alpha_per_s, rayleigh_beta_s
        ``α`` [1/s] and ``β`` [s] of ``C = αM + βK`` (A.2.1).
    hht_alpha
        HHT-α parameter in ``[−1/3, 0]``; 0 is Newmark average acceleration.
    rayleigh_on
        ``"wires"`` (A.2.1, default) or ``"wires_and_droppers"``.
    """

    time_step_s: float
    contact_stiffness_N_m: float
    rayleigh_alpha_per_s: float
    rayleigh_beta_s: float
    hht_alpha: float = 0.0
    rayleigh_on: str = "wires"

    def __post_init__(self) -> None:
        if not -1.0 / 3.0 <= self.hht_alpha <= 0.0:
            raise ValueError("hht_alpha must lie in [-1/3, 0]")
        if self.rayleigh_on not in RAYLEIGH_ON:
            raise ValueError(f"rayleigh_on must be one of {RAYLEIGH_ON}")
        if not self.time_step_s > 0.0:
            raise ValueError("time_step_s must be positive")


@dataclass(frozen=True, eq=False)
class PantographInput:
    """One pantograph of the train, as the solver sees it.

    Attributes
    ----------
    name
        Label (e.g. the pantograph model's name).
    M, C, K
        Chain matrices, DOF 0 the head (:func:`ocl_sim.model.pantograph.pantograph_matrices`).
    static_force_N
        Contact force at standstill = uplift at the working height [N].
    x0_m
        Chainage of the contact point at ``t = 0`` [m].
    bump_stops
        One-sided stops of the chain's connections (:class:`ocl_sim.model.pantograph.BumpStop`).
    friction_N
        Friction saturation force of each connection [N] (0: none), or ``None``.
    """

    name: str
    M: NDArray[np.float64]
    C: NDArray[np.float64]
    K: NDArray[np.float64]
    static_force_N: float
    x0_m: float
    bump_stops: tuple = ()
    friction_N: NDArray[np.float64] | None = None

    @property
    def n_dof(self) -> int:
        """Number of stages."""
        return int(np.asarray(self.M).shape[0])


def _predictor(u, v, a, pM, pC, pK, tmp, c0, c1, c2, e0, e1, e2, alpha) -> None:
    """``pM = c0 u + c1 v + c2 a``, ``pC = e0 u − e1 v − e2 a``, ``pK = α u`` (in place)."""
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


def _csr_matvec_py(n_row, n_col, indptr, indices, data, x, y) -> None:
    """``y += A x`` for a CSR matrix (fallback of scipy's internal kernel)."""
    y += sp.csr_matrix((data, indices, indptr), shape=(n_row, n_col)) @ x


try:  # scipy's compiled kernel: y += A x without allocating (private, stable for years)
    from scipy.sparse._sparsetools import csr_matvec as matvec
except ImportError:  # pragma: no cover
    matvec = _csr_matvec_py


def _wire_mass_matrix(model: Model) -> sp.csr_matrix:
    """Mass matrix of the wires alone (the ``M`` of A.2.1), same scheme as the model's."""
    mass_fn = {"consistent": elements.consistent_mass, "lumped": elements.lumped_mass}[
        model.mass_lumping
    ]
    rows, cols, vals = [], [], []
    for w in model.wires:
        dofs = w.element_dofs
        me = mass_fn(w.mass_per_length_kg_m, w.element_length_m)
        rows.append(np.repeat(dofs, 4, axis=1).ravel())
        cols.append(np.tile(dofs, (1, 4)).ravel())
        vals.append(me.ravel())
    n = model.n_dof
    return sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
    )


def _chainage_of_dofs(model: Model) -> NDArray[np.float64]:
    x = np.zeros(model.n_dof)
    for w in model.wires:
        x[w.dof_w] = w.x_m
        x[w.dof_theta] = w.x_m
    return x


@dataclass(eq=False)
class LineSystem:
    """The line's matrices on the free DOFs, numbered by chainage (banded).

    Attributes
    ----------
    model
        The model (with the dropper masses of the equilibrium).
    perm
        Global DOF of each solver index.
    index
        Solver index of each global DOF; :attr:`ground` for fixed DOFs.
    M, C, K
        Mass, damping and taut stiffness in solver numbering.
    dropper_upper, dropper_lower
        Solver indices of each dropper's ends (``ground`` if fixed).
    """

    model: Model
    perm: NDArray[np.intp]
    index: NDArray[np.intp]
    M: sp.csr_matrix
    C: sp.csr_matrix
    K: sp.csr_matrix
    dropper_upper: NDArray[np.intp]
    dropper_lower: NDArray[np.intp]
    ground: int = field(init=False)

    def __post_init__(self) -> None:
        self.ground = int(self.perm.size)

    @property
    def n(self) -> int:
        """Number of unknowns."""
        return int(self.perm.size)

    @classmethod
    def build(cls, model: Model, settings: DynamicSettings) -> LineSystem:
        """Assemble ``M``, ``C``, ``K`` on the free DOFs, numbered by chainage."""
        free = model.free_dofs
        x = _chainage_of_dofs(model)
        perm = free[np.argsort(x[free], kind="stable")]
        index = np.full(model.n_dof, perm.size, dtype=np.intp)
        index[perm] = np.arange(perm.size)
        if settings.rayleigh_on == "line":
            Mb, Kb = model.M, model.K
        else:
            Mb, Kb = _wire_mass_matrix(model), model.K_wires
            if settings.rayleigh_on == "wires_and_droppers":
                Kb = Kb + model.K_droppers
        C = settings.rayleigh_alpha_per_s * Mb + settings.rayleigh_beta_s * Kb + model.C_supports

        def sub(A: sp.spmatrix) -> sp.csr_matrix:
            return sp.csr_matrix(A.tocsr()[perm][:, perm])

        d = model.droppers
        return cls(
            model=model,
            perm=perm,
            index=index,
            M=sub(model.M),
            C=sub(C),
            K=sub(model.K),
            dropper_upper=index[d.upper_dof],
            dropper_lower=index[d.lower_dof],
        )

    def point_rows(
        self, wire: int, x_m: Sequence[float]
    ) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
        """Solver indices and Hermite weights of the displacement of ``wire`` at points."""
        w = self.model.wires[wire]
        dofs = np.empty((len(x_m), 4), dtype=np.intp)
        N = np.empty((len(x_m), 4))
        for i, x in enumerate(x_m):
            e, xi = locate(w.x_m, x)
            N[i] = hermite_shape(xi, w.x_m[e + 1] - w.x_m[e])
            dofs[i] = self.index[w.element_dofs[e]]
        return dofs, N


@dataclass(frozen=True)
class _Coefficients:
    dt: float
    alpha: float
    beta: float
    gamma: float

    @classmethod
    def hht(cls, dt: float, alpha: float) -> _Coefficients:
        return cls(dt=dt, alpha=alpha, beta=0.25 * (1.0 - alpha) ** 2, gamma=0.5 - alpha)

    @property
    def w(self) -> float:
        return 1.0 + self.alpha

    @property
    def c0(self) -> float:
        return 1.0 / (self.beta * self.dt**2)

    @property
    def c1(self) -> float:
        return 1.0 / (self.beta * self.dt)

    @property
    def c2(self) -> float:
        return 0.5 / self.beta - 1.0

    @property
    def d0(self) -> float:
        return self.gamma / (self.beta * self.dt)

    @property
    def d1(self) -> float:
        return 1.0 - self.gamma / self.beta

    @property
    def d2(self) -> float:
        return self.dt * (1.0 - 0.5 * self.gamma / self.beta)

    def effective(self, M, C, K):
        return self.c0 * M + self.w * self.d0 * C + self.w * K


@dataclass
class Simulation:
    """Result of :func:`simulate`: the time histories and what the run cost.

    Attributes
    ----------
    series
        Time histories (:class:`ocl_sim.results.files.TimeSeries`).
    n_dof
        Unknowns of the line (free DOFs) plus pantograph DOFs.
    n_steps
        Time steps.
    wall_s, loop_s, factorise_s
        Wall time of the whole call, of the time loop and of the factorisation [s].
    columns_computed
        Columns of ``A⁻¹`` computed for the low-rank corrections.
    active_set_iterations
        Total active-set iterations (= ``n_steps`` when the set never changed within a step).
    slack_droppers
        Number of slack droppers at each step.
    line, factor
        The line system and its factorised effective matrix (``keep_system=True`` only).
    """

    series: TimeSeries
    n_dof: int
    n_steps: int
    wall_s: float
    loop_s: float
    factorise_s: float
    columns_computed: int
    active_set_iterations: int
    slack_droppers: NDArray[np.intp] | None = None
    line: LineSystem | None = None
    factor: BandedCholesky | None = None


class _Pantographs:
    """All pantograph chains stacked block-diagonally (small dense matrices)."""

    def __init__(self, pantographs: Sequence[PantographInput]) -> None:
        sizes = [p.n_dof for p in pantographs]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.intp)
        n = int(self.offsets[-1])
        self.n = n
        self.M = np.zeros((n, n))
        self.C = np.zeros((n, n))
        self.K = np.zeros((n, n))
        for p, o in zip(pantographs, self.offsets[:-1], strict=True):
            s = slice(o, o + p.n_dof)
            self.M[s, s] = p.M
            self.C[s, s] = p.C
            self.K[s, s] = p.K
        self.heads = self.offsets[:-1].copy()
        self.F0 = np.array([p.static_force_N for p in pantographs], dtype=float)
        self.head_force = np.zeros(n)
        self.head_force[self.heads] = self.F0
        bumps, frictions = [], []
        for p, o in zip(pantographs, self.offsets[:-1], strict=True):

            def ends(i: int, o: int = o, n_p: int = p.n_dof) -> tuple[int, int]:
                return o + i, (o + i + 1 if i + 1 < n_p else -1)

            for b in p.bump_stops:
                bumps.append((*ends(b.connection), b.gap_m, b.stiffness_N_m, b.direction))
            if p.friction_N is not None:
                for i, f in enumerate(np.asarray(p.friction_N, dtype=float)):
                    if f > 0.0:
                        frictions.append((*ends(i), float(f)))
        self.elements = ChainElements(n, bumps, frictions)


#: Iterations allowed for the state of the chains' bump stops and friction elements per step.
MAX_CHAIN_ITERATIONS = 40


def _chain_step(
    chain,
    aset,
    Ap,
    rhs,
    z,
    zv,
    za,
    ue,
    dofs,
    shape,
    valid,
    base,
    head_of_pair,
    pair_pant,
    active,
    slack,
    head_loads,
    heads,
    n_p,
    coef,
):
    """One step with bump stops / friction in the chains: the chain state is iterated around
    the line's active set until both are consistent (see :mod:`ocl_sim.solve.chain`)."""
    w, alpha, d0 = coef.w, coef.alpha, coef.d0
    pCp = (w * d0) * z - (w * coef.d1 - alpha) * zv - (w * coef.d2) * za
    v_shift = (pCp - alpha * zv) / w
    target = v_shift / d0
    cu_lin = np.einsum("qk,qk->q", shape, ue[dofs])
    ue_saved = ue.copy()
    for _ in range(MAX_CHAIN_ITERATIONS):
        z0, G, f0, fG = chain.affine(Ap, rhs, target, head_loads, w)
        offset = base + z0[head_of_pair] - cu_lin
        u_new, F, act, slk, _, prev_dofs, prev_coef = aset.solve(
            ue, valid, dofs, shape, offset, pair_pant, active, slack, -G[heads, :] / w, None
        )
        Fp = np.bincount(pair_pant, weights=F, minlength=n_p)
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


def _slack_at_rest_load(line: LineSystem, R: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """Constant load that keeps droppers slack at rest (``R < 0``) force-free at rest.

    :func:`~ocl_sim.solve.equilibrium.slack_at_rest_force_N` on each dropper's ends, in solver
    numbering: the rest state stays the equilibrium and a dropper slack at rest carries
    ``k_t·(δ − gap)`` only once it is stretched by more than its gap. ``None`` when no dropper
    is slack at rest (the usual case: nothing to add in the time loop).
    """
    d = line.model.droppers
    c = slack_at_rest_force_N(R, d.stiffness_tension_N_m, d.stiffness_compression_N_m)
    if not np.any(c):
        return None
    f = np.zeros(line.n + 1)
    np.add.at(f, line.dropper_upper, c)
    np.add.at(f, line.dropper_lower, -c)
    f[line.ground] = 0.0
    return f


def _active_set(cache: ColumnCache, line: LineSystem, R, kc: float, weight: float) -> ActiveSet:
    d = line.model.droppers
    return ActiveSet(
        cache,
        line.ground,
        line.dropper_upper,
        line.dropper_lower,
        R,
        d.stiffness_tension_N_m,
        d.stiffness_compression_N_m,
        kc,
        weight,
    )


def _static_start(
    line: LineSystem,
    eq_R: NDArray[np.float64],
    track: ContactTrack,
    pant: _Pantographs,
    kc: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray, NDArray]:
    """Static state with the pantographs raised at standstill under their static forces."""
    factor = BandedCholesky(line.K)
    cache = ColumnCache(factor, capacity=64, half_width=factor.n)
    aset = _active_set(cache, line, eq_R, kc, 1.0)
    u0 = np.zeros(line.n + 1)
    offset = -np.nan_to_num(track.static_height_m[0])
    f_rest = _slack_at_rest_load(line, eq_R)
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
        pant.F0,
    )
    return u, F, H, active, slack


def simulate(
    model: Model,
    dropper_tension_N: NDArray[np.float64],
    static_w_m: NDArray[np.float64],
    pantographs: Sequence[PantographInput],
    speed_m_s: float,
    duration_s: float,
    settings: DynamicSettings,
    *,
    support_points: Sequence[tuple[str, int, float]] = (),
    probes: Sequence[tuple[str, int, float]] = (),
    progress: Callable[[float], None] | None = None,
    keep_system: bool = False,
    monitor: Callable[..., None] | None = None,
) -> Simulation:
    """Run the pantographs along the line at constant speed.

    Parameters
    ----------
    model
        Line model with the dropper masses of the equilibrium (``Equilibrium.model``).
    dropper_tension_N
        Static dropper tensions ``R`` [N]; ``−k_t·gap`` for a dropper slack at rest
        (:attr:`~ocl_sim.solve.equilibrium.Equilibrium.dropper_reference_tension_N`).
    static_w_m
        Global equilibrium vector (heights [m] / slopes) without pantographs.
    pantographs
        The train, leading first, with their start chainages.
    speed_m_s
        Train speed [m/s] (towards increasing chainage); 0 keeps them at standstill.
    duration_s
        Simulated time [s].
    settings
        Numerical settings.
    support_points, probes
        ``(name, wire index, x_m)`` of contact-wire points whose displacement is recorded.
    progress
        Called with the fraction done, about a hundred times.
    keep_system
        Keep the line system and factor in the result (benchmarks).
    monitor
        Called after every step as ``monitor(i, u, v, z, zv, F, force_dofs, force)`` with the
        line state (solver numbering), the pantograph state, the pair forces and the line's
        nonlinear force ``Σ force·e_force_dofs`` (contact and slack-dropper corrections); for
        tests of the discrete energy balance. The arrays are reused: copy what you keep.

    Returns
    -------
    Simulation

    Raises
    ------
    SolverError
        On a non-positive-definite matrix, divergence or a NaN, with what to change.
    """
    t_wall = _time.perf_counter()
    dt = settings.time_step_s
    n_steps = int(np.ceil(duration_s / dt - 1e-9))
    coef = _Coefficients.hht(dt, settings.hht_alpha)
    w, alpha = coef.w, coef.alpha
    line = LineSystem.build(model, settings)
    n, ground = line.n, line.ground
    pant = _Pantographs(pantographs)
    t = np.arange(n_steps + 1) * dt
    x0 = np.array([p.x0_m for p in pantographs], dtype=float)
    xs = x0[None, :] + speed_m_s * t[:, None]
    track = contact_track(model, static_w_m, xs, line.index, ground)
    kc = settings.contact_stiffness_N_m
    R = np.asarray(dropper_tension_N, dtype=float)

    # -- initial static state --------------------------------------------------------------
    n_p = len(pantographs)
    pair_pant = track.pair_pantograph
    touching = np.bincount(pair_pant, weights=track.valid[0], minlength=n_p)
    if np.any(touching == 0):
        bad = (np.flatnonzero(touching == 0) + 1).tolist()
        raise SolverError(
            f"pantograph(s) {bad} touch no contact wire at the start; "
            "move operation.start_chainage_m onto the line"
        )
    try:
        u, F, H0, active, slack = _static_start(line, R, track, pant, kc)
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

    # -- effective matrix, factorised once -------------------------------------------------
    t_fac = _time.perf_counter()
    A = coef.effective(line.M, line.C, line.K)
    try:
        factor = BandedCholesky(A)
    except np.linalg.LinAlgError as exc:
        raise SolverError(
            "the effective matrix is not positive definite; check the damping and the time step"
        ) from exc
    factorise_s = _time.perf_counter() - t_fac
    cache = ColumnCache(factor, capacity=4096)
    aset = _active_set(cache, line, R, kc, w)
    f_rest = _slack_at_rest_load(line, R)
    u_rest = None if f_rest is None else factor.solve(f_rest[:n])
    Ap = coef.effective(pant.M, pant.C, pant.K)
    Ap_inv = np.linalg.inv(Ap)
    Hc = Ap_inv[np.ix_(pant.heads, pant.heads)]
    Ap_inv_heads = Ap_inv[:, pant.heads]

    # -- recorded points -------------------------------------------------------------------
    def rows(points):
        if not points:
            return np.zeros((0, 4), dtype=np.intp), np.zeros((0, 4))
        ds, Ns = zip(*(line.point_rows(wi, [x]) for _, wi, x in points), strict=True)
        return np.concatenate(ds), np.concatenate(Ns)

    sup_dofs, sup_N = rows(list(support_points))
    prb_dofs, prb_N = rows(list(probes))
    # points on nodes (every support is one) are read directly: weight 1 on one w DOF
    k_max = np.argmax(np.abs(sup_N), axis=1) if sup_N.size else np.zeros(0, dtype=np.intp)
    unit = np.zeros_like(sup_N)
    unit[np.arange(k_max.size), k_max] = 1.0
    sup_nodal = bool(sup_N.size) and bool(np.abs(sup_N - unit).max() < 1e-12)
    sup_idx = sup_dofs[np.arange(k_max.size), k_max]

    # -- state -----------------------------------------------------------------------------
    v = np.zeros(n)
    a = np.zeros(n)
    z = np.zeros(pant.n)
    zv = np.zeros(pant.n)
    za = np.zeros(pant.n)
    u_full = u  # length n + 1
    u = u_full[:n]
    H_ref = H0  # absolute head heights at the static start
    n_q = track.n_pairs
    out_F = np.zeros((n_steps + 1, n_q))
    out_z = np.zeros((n_steps + 1, pant.n))
    out_wire = np.full((n_steps + 1, n_q), np.nan)
    out_sup = np.zeros((n_steps + 1, sup_dofs.shape[0]))
    out_prb = np.zeros((n_steps + 1, prb_dofs.shape[0]))

    def record(i, ue, F_pairs, z_now):
        out_F[i] = F_pairs
        out_z[i] = z_now
        out_wire[i] = track.static_height_m[i] + np.einsum(
            "qk,qk->q", track.shape[i], ue[track.dofs[i]]
        )
        if sup_nodal:
            out_sup[i] = ue[sup_idx]
        elif sup_dofs.size:
            out_sup[i] = np.einsum("sk,sk->s", sup_N, ue[sup_dofs])
        if prb_dofs.size:
            out_prb[i] = np.einsum("sk,sk->s", prb_N, ue[prb_dofs])

    record(0, u_full, F, z)
    n_slack = np.zeros(n_steps + 1, dtype=np.intp)
    n_slack[0] = slack.size

    S = sp.hstack([line.M, line.C] + ([line.K] if alpha != 0.0 else [])).tocsr()
    S.sum_duplicates()
    S_ncol, S_indptr, S_indices, S_data = S.shape[1], S.indptr, S.indices, S.data
    pbuf = np.zeros(S.shape[1])
    pM, pC = pbuf[:n], pbuf[n : 2 * n]
    pK = pbuf[2 * n :]
    c0, c1, c2, d0, d1, d2 = coef.c0, coef.c1, coef.c2, coef.d0, coef.d1, coef.d2
    gam = coef.gamma
    buffers = (np.zeros(n + 1), np.zeros(n + 1))
    vn = np.zeros(n)
    prev_dofs = np.zeros(0, dtype=np.intp)
    prev_coef = np.zeros(0)
    prev_Fp = Fp_start.copy()
    heads = pant.heads
    valid_all, dofs_all, shape_all = track.valid, track.dofs, track.shape
    height_all = np.nan_to_num(track.static_height_m)
    H_pairs = H_ref[pair_pant]
    head_of_pair = heads[pair_pant]
    an = np.empty(n)
    tmp = np.empty(n)
    pC_v = w * d1 - alpha
    # Average acceleration (α = 0): the state (u, v, a) enters a step only through
    # pM = c0 u + c1 v + a and pC = d0 u + v, which recur as pM₁ = 4 c0 u₁ − c1 pC₀ − pM₀ and
    # pC₁ = 2 d0 u₁ − pC₀ (from a₁ = c0 u₁ − pM₀, v₁ = d0 u₁ − pC₀): 5 in-place BLAS passes
    # per step instead of a dozen numpy passes. HHT keeps the general update.
    fast = alpha == 0.0
    if fast:
        np.multiply(u, c0, out=pM)
        pM += c1 * v + c2 * a
        np.multiply(u, d0, out=pC)
        pC += v
    report_every = max(1, n_steps // 100)
    chain = None if pant.elements.empty else pant.elements
    f_int = np.zeros(pant.n)
    head_loads = np.zeros((pant.n, n_p))
    head_loads[heads, np.arange(n_p)] = -w
    t_loop = _time.perf_counter()
    for i in range(1, n_steps + 1):
        cache.tick()
        ue = buffers[i % 2]  # u is a view of the other buffer
        ue_n = ue[:n]
        # predictor of the line: rhs = M (c0 u + c1 v + c2 a) + C (w d0 u − (w d1 − α) v − w d2 a)
        if not fast:
            _predictor(u, v, a, pM, pC, pK, tmp, c0, c1, c2, w * d0, pC_v, w * d2, alpha)
        ue_n[:] = 0.0
        matvec(n, S_ncol, S_indptr, S_indices, S_data, pbuf, ue_n)
        if alpha != 0.0 and prev_dofs.size:
            ue[prev_dofs] -= alpha * prev_coef
        ue[ground] = 0.0
        factor.solve_inplace(ue_n)
        if u_rest is not None:
            ue_n += u_rest
        # predictor of the pantographs
        rp = pant.M @ (c0 * z + c1 * zv + c2 * za) + pant.C @ (
            (w * d0) * z - pC_v * zv - (w * d2) * za
        )
        rp += pant.head_force
        if alpha != 0.0:
            rp += alpha * (pant.K @ z)
            rp[heads] += alpha * prev_Fp
        dofs = dofs_all[i]
        shape = shape_all[i]
        if chain is None:
            z_lin = Ap_inv @ rp
            offset = H_pairs + z_lin[head_of_pair] - height_all[i]
            offset -= np.einsum("qk,qk->q", shape, ue[dofs])
            u_new, F, active, slack, dz, prev_dofs, prev_coef = aset.solve(
                ue, valid_all[i], dofs, shape, offset, pair_pant, active, slack, Hc, None
            )
            Fp = np.bincount(pair_pant, weights=F, minlength=n_p)
            z_new = z_lin - w * (Ap_inv_heads @ Fp)
        else:
            u_new, F, active, slack, prev_dofs, prev_coef, Fp, z_new, f_int = _chain_step(
                chain,
                aset,
                Ap,
                rp - alpha * f_int,
                z,
                zv,
                za,
                ue,
                dofs,
                shape,
                valid_all[i],
                H_pairs - height_all[i],
                head_of_pair,
                pair_pant,
                active,
                slack,
                head_loads,
                heads,
                n_p,
                coef,
            )
        prev_Fp = Fp
        # Newmark update: a₁ = c0 (u₁ − u₀) − c1 v₀ − c2 a₀ = c0 u₁ − pM and
        # v₁ = d0 (u₁ − u₀) + d1 v₀ + d2 a₀ = d0 u₁ − (pC − α v₀)/w, with the predictor's pM, pC.
        un = u_new[:n]
        if fast:
            if monitor is not None:
                np.multiply(un, d0, out=v)
                v -= pC
            dscal(-1.0, pM)
            daxpy(pC, pM, a=-c1)
            daxpy(un, pM, a=4.0 * c0)
            dscal(-1.0, pC)
            daxpy(un, pC, a=2.0 * d0)
        else:
            np.multiply(un, c0, out=an)
            an -= pM
            np.multiply(un, d0, out=vn)
            np.multiply(v, alpha, out=tmp)
            np.subtract(pC, tmp, out=tmp)
            tmp /= w
            vn -= tmp
            a, an = an, a
            v, vn = vn, v
        u = un
        za_new = c0 * (z_new - z) - c1 * zv - c2 * za
        zv += dt * ((1.0 - gam) * za + gam * za_new)
        za = za_new
        z = z_new
        record(i, u_new, F, z)
        n_slack[i] = slack.size
        if monitor is not None:
            monitor(i, u, v, z, zv, F, prev_dofs, w * prev_coef)
        if i % report_every == 0:
            if not (np.isfinite(u[::97]).all() and np.all(np.abs(z) < DIVERGENCE_M)):
                raise SolverError(
                    f"the solution diverged at t = {t[i]:.3f} s (a NaN or a displacement over "
                    f"{DIVERGENCE_M} m); reduce solver.time_step_s or the contact stiffness, "
                    "or check the pantograph data"
                )
            if progress is not None:
                progress(i / n_steps)
    loop_s = _time.perf_counter() - t_loop
    if not (np.isfinite(out_F).all() and np.isfinite(out_z).all()):
        raise SolverError(
            "the solution contains NaN; reduce solver.time_step_s or the contact stiffness"
        )

    n_w = len(track.wires)
    Fq = out_F.reshape(n_steps + 1, n_p, n_w)
    wire_h = out_wire.reshape(n_steps + 1, n_p, n_w)
    head_h = H_ref[None, :] + out_z[:, heads]
    Fsum = Fq.sum(axis=2)
    with np.errstate(invalid="ignore", divide="ignore"):
        weighted = np.nansum(Fq * np.nan_to_num(wire_h), axis=2) / Fsum
    contact_h = np.where(Fsum > 0.0, weighted, head_h)
    series = TimeSeries(
        time_s=t,
        pantograph_names=tuple(p.name for p in pantographs),
        contact_x_m=xs.T.copy(),
        contact_force_N=Fsum.T.copy(),
        contact_force_wire_N=np.transpose(Fq, (1, 2, 0)).copy(),
        contact_wire_names=tuple(model.wires[j].name for j in contact_wires(model)),
        contact_point_height_m=contact_h.T.copy(),
        head_height_m=head_h.T.copy(),
        pantograph_displacement_m=tuple(
            out_z[:, o : o + p.n_dof].T.copy()
            for p, o in zip(pantographs, pant.offsets[:-1], strict=True)
        ),
        support_names=tuple(s[0] for s in support_points),
        support_x_m=np.array([s[2] for s in support_points], dtype=float),
        support_displacement_m=out_sup.T.copy(),
        probe_names=tuple(s[0] for s in probes),
        probe_x_m=np.array([s[2] for s in probes], dtype=float),
        probe_displacement_m=out_prb.T.copy(),
    )
    return Simulation(
        series=series,
        n_dof=n + pant.n,
        n_steps=n_steps,
        wall_s=_time.perf_counter() - t_wall,
        loop_s=loop_s,
        factorise_s=factorise_s,
        columns_computed=cache.computed,
        active_set_iterations=aset.iterations,
        slack_droppers=n_slack,
        line=line if keep_system else None,
        factor=factor if keep_system else None,
    )
