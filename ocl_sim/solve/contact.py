"""Moving contact points and the unilateral penalty contact (EN 50318:2018, 5.1, 6, 9.2).

Every pantograph touches every contact wire that exists at its chainage (twin contact wires of
DC lines, Table A.4; both contact wires in an overlap). Between the head of pantograph ``p`` and
contact wire ``j`` acts a penalty spring of stiffness ``k_c`` (``solver.contact_stiffness_N_m``)
that only pushes::

    g_pj = H_p − W_j(x_p)                (penetration [m]; H_p head height, W_j wire height)
    F_pj = k_c · max(0, g_pj)            (contact force [N], upwards on the wire)

The wire height at the contact point is interpolated with the cubic Hermite shape functions of
the element that contains ``x_p`` (:func:`ocl_sim.model.elements.hermite_shape`), so the force
``F_pj`` enters the wire as the consistent nodal load ``F_pj · N(ξ)``.

The contact points move at constant speed; where each one is at every time step is known before
the time loop starts. :func:`contact_track` looks up the element and shape functions of every
(pantograph, wire) pair at every step once, so the time loop only indexes arrays. Which pairs
touch, and with what force, is solved each step together with the slack droppers
(:class:`ocl_sim.solve.active_set.ActiveSet`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ocl_sim.model.elements import hermite_shape
from ocl_sim.model.model import Model

__all__ = ["ContactTrack", "contact_track", "contact_wires", "penalty_force_N"]


def penalty_force_N(penetration_m: NDArray[np.float64], stiffness_N_m: float) -> NDArray:
    """Unilateral penalty law ``F = k_c·max(0, g)`` [N] (upwards on the wire)."""
    return stiffness_N_m * np.maximum(penetration_m, 0.0)


def contact_wires(model: Model) -> list[int]:
    """Indices (in ``model.wires``) of every contact wire, in model order."""
    return [i for i, w in enumerate(model.wires) if w.role == "contact"]


@dataclass(frozen=True, eq=False)
class ContactTrack:
    """Element look-up of every (pantograph, contact wire) pair at every time step.

    Pairs are numbered ``q = p·n_wires + j`` (pantograph ``p``, ``j``-th contact wire of
    :attr:`wires`).

    Attributes
    ----------
    wires
        Model indices of the contact wires.
    n_pantographs
        Number of pantographs.
    x_m
        Chainage of each pantograph's contact point, shape ``(n_t, n_p)`` [m].
    valid
        Whether the wire exists at the contact point, shape ``(n_t, n_q)``.
    dofs
        Indices of the element's ``(w₁, θ₁, w₂, θ₂)`` in the solver's numbering, shape
        ``(n_t, n_q, 4)``; a fixed DOF (anchor) or an invalid pair has index ``ground``.
    shape
        Hermite shape functions at the contact point, shape ``(n_t, n_q, 4)`` (0 where invalid).
    static_height_m
        Height of the wire at the contact point in the static equilibrium without pantographs,
        shape ``(n_t, n_q)`` [m] (``nan`` where invalid).
    ground
        The index that stands for "fixed" (a zero entry appended to the displacement vector).
    """

    wires: tuple[int, ...]
    n_pantographs: int
    x_m: NDArray[np.float64]
    valid: NDArray[np.bool_]
    dofs: NDArray[np.intp]
    shape: NDArray[np.float64]
    static_height_m: NDArray[np.float64]
    ground: int

    @property
    def n_pairs(self) -> int:
        """Number of (pantograph, wire) pairs."""
        return self.n_pantographs * len(self.wires)

    @property
    def pair_pantograph(self) -> NDArray[np.intp]:
        """Pantograph of each pair."""
        return np.repeat(np.arange(self.n_pantographs), len(self.wires))

    @property
    def pair_wire(self) -> NDArray[np.intp]:
        """Position in :attr:`wires` of each pair's wire."""
        return np.tile(np.arange(len(self.wires)), self.n_pantographs)


def contact_track(
    model: Model,
    static_w_m: NDArray[np.float64],
    x_m: NDArray[np.float64],
    system_index: NDArray[np.intp],
    ground: int,
) -> ContactTrack:
    """Look up the contact elements of all pantographs on all contact wires at all steps.

    Parameters
    ----------
    model
        The line model.
    static_w_m
        Global equilibrium vector (heights on ``w``, slopes on ``θ`` DOFs) without pantographs.
    x_m
        Contact-point chainage of each pantograph at each step, shape ``(n_t, n_p)`` [m].
    system_index
        Map from global DOF to the solver's numbering, ``ground`` for fixed DOFs.
    ground
        Index standing for a fixed DOF.

    Returns
    -------
    ContactTrack
    """
    x_m = np.atleast_2d(np.asarray(x_m, dtype=float))
    n_t, n_p = x_m.shape
    wires = contact_wires(model)
    n_w = len(wires)
    n_q = n_p * n_w
    valid = np.zeros((n_t, n_q), dtype=bool)
    dofs = np.full((n_t, n_q, 4), ground, dtype=np.intp)
    shape = np.zeros((n_t, n_q, 4))
    height = np.full((n_t, n_q), np.nan)
    for p in range(n_p):
        x = x_m[:, p]
        for j, iw in enumerate(wires):
            q = p * n_w + j
            wire = model.wires[iw]
            xn = wire.x_m
            inside = (x >= xn[0]) & (x <= xn[-1])
            if not inside.any():
                continue
            xi_ = x[inside]
            e = np.clip(np.searchsorted(xn, xi_, side="right") - 1, 0, xn.size - 2)
            L = xn[e + 1] - xn[e]
            s = np.clip((xi_ - xn[e]) / L, 0.0, 1.0)
            N = hermite_shape(s, L)
            el = wire.element_dofs[e]
            valid[inside, q] = True
            dofs[inside, q] = system_index[el]
            shape[inside, q] = N
            height[inside, q] = np.einsum("ik,ik->i", N, static_w_m[el])
    return ContactTrack(
        wires=tuple(wires),
        n_pantographs=n_p,
        x_m=x_m,
        valid=valid,
        dofs=dofs,
        shape=shape,
        static_height_m=height,
        ground=ground,
    )
