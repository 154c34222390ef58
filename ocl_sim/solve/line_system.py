"""The two linear systems the time loop couples: the line and the stacked pantograph chains.

:class:`LineSystem` holds the line's ``M``, ``C`` (Rayleigh damping of the wires plus the
messenger-support dampers, A.2.1) and taut ``K`` on the free DOFs, numbered by chainage so that
they are banded; :class:`PantographStack` the chains' small dense matrices, block-diagonal, with
their bump stops and friction elements. :func:`slack_at_rest_load` and :func:`line_active_set`
are the parts of the slack-dropper and contact system that depend on the line only.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from ocl_sim.model import elements
from ocl_sim.model.elements import hermite_shape
from ocl_sim.model.mesh import locate
from ocl_sim.model.model import Model
from ocl_sim.solve.active_set import ActiveSet
from ocl_sim.solve.banded import ColumnCache
from ocl_sim.solve.chain import ChainElements
from ocl_sim.solve.equilibrium import slack_at_rest_force_N
from ocl_sim.solve.settings import DynamicSettings, PantographInput

__all__ = [
    "LineSystem",
    "PantographStack",
    "chainage_of_dofs",
    "line_active_set",
    "slack_at_rest_load",
]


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


def chainage_of_dofs(model: Model) -> NDArray[np.float64]:
    """Chainage [m] of every global DOF of the model's wires (0 for the others)."""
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
    dropper_upper, dropper_lower
        Solver indices of each dropper's ends (``ground`` if fixed).
    matrices
        ``(M, C, K)``: mass, damping and taut stiffness in solver numbering, from a function
        called on first use (:attr:`M`, :attr:`C`, :attr:`K`): a window of the line
        (:mod:`ocl_sim.solve.window`) cuts them from the line's only where a path of the step
        reads them, its fast path reading the band and rows cut for it instead.
    """

    model: Model
    perm: NDArray[np.intp]
    index: NDArray[np.intp]
    dropper_upper: NDArray[np.intp]
    dropper_lower: NDArray[np.intp]
    matrices: Callable[[], tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix]] = field(repr=False)
    ground: int = field(init=False)
    _mck: tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix] | None = field(
        init=False, default=None, repr=False
    )

    def __post_init__(self) -> None:
        self.ground = int(self.perm.size)

    def _built(self) -> tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix]:
        if self._mck is None:
            self._mck = self.matrices()
        return self._mck

    @property
    def M(self) -> sp.csr_matrix:
        """Mass matrix in solver numbering."""
        return self._built()[0]

    @property
    def C(self) -> sp.csr_matrix:
        """Damping matrix in solver numbering."""
        return self._built()[1]

    @property
    def K(self) -> sp.csr_matrix:
        """Taut stiffness matrix in solver numbering."""
        return self._built()[2]

    @property
    def n(self) -> int:
        """Number of unknowns."""
        return int(self.perm.size)

    @classmethod
    def build(cls, model: Model, settings: DynamicSettings) -> LineSystem:
        """Assemble ``M``, ``C``, ``K`` on the free DOFs, numbered by chainage."""
        free = model.free_dofs
        x = chainage_of_dofs(model)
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
        mck = (sub(model.M), sub(C), sub(model.K))
        return cls(
            model=model,
            perm=perm,
            index=index,
            dropper_upper=index[d.upper_dof],
            dropper_lower=index[d.lower_dof],
            matrices=lambda: mck,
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


def slack_at_rest_load(line: LineSystem, R: NDArray[np.float64]) -> NDArray[np.float64] | None:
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


def line_active_set(
    cache: ColumnCache,
    line: LineSystem,
    R,
    kc: float,
    weight: float,
    droppers: NDArray[np.intp] | None = None,
) -> ActiveSet:
    """The contact / slack-dropper system of ``line`` on the factor behind ``cache``;
    ``droppers``: the line's droppers it holds (None: all; slack sets are positions in it)."""
    d = line.model.droppers
    i = slice(None) if droppers is None else droppers
    return ActiveSet(
        cache,
        line.ground,
        line.dropper_upper[i],
        line.dropper_lower[i],
        np.asarray(R, dtype=float)[i],
        d.stiffness_tension_N_m[i],
        d.stiffness_compression_N_m[i],
        kc,
        weight,
    )


class PantographStack:
    """All pantograph chains stacked block-diagonally (small dense matrices).

    Attributes: ``offsets`` (first DOF of each chain, and the total), ``n``, ``M``, ``C``,
    ``K``, ``heads`` (DOF of each head), ``F0`` (static head forces [N]), ``head_force``
    (``F0`` on the head DOFs) and ``elements`` (the chains' bump stops and friction elements).
    """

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
