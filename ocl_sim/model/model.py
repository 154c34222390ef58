"""The compiled overhead contact line model: arrays and sparse matrices, no scenario objects.

Conventions
-----------
* 2-D vertical plane; chainage ``x`` [m] along the track; ``w`` [m] vertical, positive upwards.
* Every node of a wire has a vertical DOF ``w`` and a rotation DOF ``θ = dw/dx``. Degrees of
  freedom are numbered wire by wire; a wire's own DOFs are contiguous from ``dof_offset`` in the
  order ``w_0, θ_0, w_1, θ_1, ...``, except that the two end nodes of a stitch wire have no
  ``w`` of their own: the clamp ties them to the messenger node there, so ``dof_w`` of those
  nodes *is* the messenger's ``w`` DOF (the clamp is a hinge; ``θ`` stays the stitch wire's).
* Matrices are about the static equilibrium (small displacements, constant tensions, A.2.1):
  ``K = K_wires + K_droppers + K_supports`` with every dropper taut; slack droppers are handled
  by the solvers. The vector ``f_gravity_N`` is the weight of everything, as nodal loads.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy import constants

from ocl_sim.model.arrays import (
    Anchors,
    Droppers,
    MessengerSupports,
    SteadyArms,
    StitchClamps,
    Supports,
    TensionLength,
    Wire,
)
from ocl_sim.model.components import registration_stiffness_N_m
from ocl_sim.model.defects import Defects

__all__ = ["FORM_FINDING_MODES", "GRAVITY_M_S2", "Model", "dropper_matrix", "dropper_stiffness"]

#: Standard acceleration of gravity [m/s²].
GRAVITY_M_S2: float = constants.g

IntArray = NDArray[np.intp]
FloatArray = NDArray[np.float64]

FORM_FINDING_MODES = ("design_heights", "dropper_lengths", "elastic_supports")


def dropper_matrix(n_dof: int, droppers: Droppers) -> sp.csc_matrix:
    """``B`` of shape ``(n_dof, n_droppers)`` with column ``i`` = ``e_upper − e_lower``.

    Parameters
    ----------
    n_dof
        Number of DOFs of the model.
    droppers
        The droppers.

    Returns
    -------
    scipy.sparse.csc_matrix
    """
    n = droppers.count
    rows = np.concatenate([droppers.upper_dof, droppers.lower_dof])
    cols = np.tile(np.arange(n), 2)
    vals = np.concatenate([np.ones(n), -np.ones(n)])
    return sp.csc_matrix((vals, (rows, cols)), shape=(n_dof, n))


def dropper_stiffness(n_dof: int, droppers: Droppers) -> sp.csr_matrix:
    """Stiffness of all droppers taut, ``B·diag(k_t)·Bᵀ`` [N/m].

    Parameters
    ----------
    n_dof
        Number of DOFs of the model.
    droppers
        The droppers.

    Returns
    -------
    scipy.sparse.csr_matrix
    """
    B = dropper_matrix(n_dof, droppers)
    return (B @ sp.diags(droppers.stiffness_tension_N_m) @ B.T).tocsr()


@dataclass(frozen=True, eq=False)
class Model:
    """A compiled overhead contact line model.

    Attributes
    ----------
    wires, tension_lengths
        Wires and tension-length records.
    supports, droppers, steady_arms, messenger_supports, stitch_clamps, anchors
        Component arrays.
    n_dof
        Number of degrees of freedom.
    M
        Mass matrix [kg, kg·m, kg·m²]: wires (consistent or lumped), clamps, half of every
        dropper at each end (at ``dropper_mass_length_m``), steady arms' ``m/3 + clamp``.
    K_wires
        Bending + geometric stiffness of the wires.
    K_droppers
        Stiffness of all droppers taut, ``B·diag(k_t)·Bᵀ``.
    K_supports
        Messenger-support springs and the steady arms' registration stiffness (diagonal).
    C_supports
        Messenger-support dampers (diagonal) [N·s/m].
    f_gravity_N
        Weight of all masses as nodal loads [N] (upwards positive, so negative).
    dropper_mass_length_m
        Dropper lengths used for the dropper masses in ``M`` and ``f_gravity_N`` [m].
    form_finding
        ``"design_heights"`` or ``"dropper_lengths"`` (how the equilibrium is found).
    max_element_length_m
        Mesh setting used [m].
    mass_lumping
        ``"consistent"`` or ``"lumped"``.
    stress_free_w_m
        Stress-free shape of the wires (heights on ``w``, slopes on ``θ`` DOFs) for form
        finding ``"elastic_supports"`` (a rigid rail, :mod:`ocl_sim.model.rail`: the heights
        follow from the weights on the support springs); ``None`` otherwise.
    defects
        The geometric defects drawn and applied to the design geometry
        (``catenary.defects``, :func:`~ocl_sim.model.defects.apply_defects`); ``None``: the
        line as designed.
    """

    wires: tuple[Wire, ...]
    tension_lengths: tuple[TensionLength, ...]
    supports: Supports
    droppers: Droppers
    steady_arms: SteadyArms
    messenger_supports: MessengerSupports
    stitch_clamps: StitchClamps
    anchors: Anchors
    n_dof: int
    M: sp.csr_matrix
    K_wires: sp.csr_matrix
    K_droppers: sp.csr_matrix
    K_supports: sp.csr_matrix
    C_supports: sp.csr_matrix
    f_gravity_N: FloatArray
    dropper_mass_length_m: FloatArray
    form_finding: str
    max_element_length_m: float
    mass_lumping: str = "consistent"
    stress_free_w_m: FloatArray | None = None
    defects: Defects | None = None

    def __post_init__(self) -> None:
        if self.form_finding not in FORM_FINDING_MODES:
            raise ValueError(f"form_finding must be one of {FORM_FINDING_MODES}")

    @property
    def K(self) -> sp.csr_matrix:
        """Stiffness about the equilibrium with every dropper taut."""
        return (self.K_wires + self.K_droppers + self.K_supports).tocsr()

    @property
    def fixed_dofs(self) -> IntArray:
        """DOFs held fixed in perturbations: anchors and fixed messenger supports."""
        ms = self.messenger_supports
        return np.unique(np.concatenate([self.anchors.dof, ms.dof[~ms.is_spring]]))

    @property
    def free_dofs(self) -> IntArray:
        """All DOFs not in :attr:`fixed_dofs`."""
        mask = np.ones(self.n_dof, dtype=bool)
        mask[self.fixed_dofs] = False
        return np.flatnonzero(mask)

    @property
    def dropper_matrix(self) -> sp.csc_matrix:
        """``B`` of shape ``(n_dof, n_droppers)``: column ``i`` is ``e_upper − e_lower``.

        The elongation of dropper ``i`` is ``Bᵀw``; a tension ``N`` in it acts on the wires as
        the nodal force ``−B·N``.
        """
        return dropper_matrix(self.n_dof, self.droppers)

    def dropper_point_masses(self, length_m: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Masses lumped at the upper and lower end of each dropper [kg].

        Parameters
        ----------
        length_m
            Dropper lengths [m].

        Returns
        -------
        upper_kg, lower_kg
            ``clamp + ½·m'·L`` at each end.
        """
        d = self.droppers
        half = 0.5 * d.mass_per_length_kg_m * np.asarray(length_m, dtype=float)
        return d.clamp_upper_kg + half, d.clamp_lower_kg + half

    def with_dropper_lengths(self, length_m: FloatArray) -> Model:
        """The same model with droppers of the given lengths.

        The dropper masses in ``M`` and ``f_gravity_N`` and the ``E·A/L`` stiffnesses (where
        :attr:`Droppers.axial_stiffness_N` is given) follow the lengths.

        Parameters
        ----------
        length_m
            Dropper lengths [m], e.g. from the initial equilibrium.

        Returns
        -------
        Model
        """
        length_m = np.asarray(length_m, dtype=float)
        old_u, old_l = self.dropper_point_masses(self.dropper_mass_length_m)
        new_u, new_l = self.dropper_point_masses(length_m)
        d = self.droppers
        dm = np.zeros(self.n_dof)
        np.add.at(dm, d.upper_dof, new_u - old_u)
        np.add.at(dm, d.lower_dof, new_l - old_l)
        by_ea = np.isfinite(d.axial_stiffness_N)
        droppers, K_droppers = d, self.K_droppers
        if by_ea.any():
            k = np.where(by_ea, d.axial_stiffness_N / length_m, d.stiffness_tension_N_m)
            droppers = replace(d, stiffness_tension_N_m=k)
            K_droppers = dropper_stiffness(self.n_dof, droppers)
        return replace(
            self,
            droppers=droppers,
            K_droppers=K_droppers,
            M=(self.M + sp.diags(dm)).tocsr(),
            f_gravity_N=self.f_gravity_N - GRAVITY_M_S2 * dm,
            dropper_mass_length_m=length_m.copy(),
        )

    def with_steady_arm_inclination(self, inclination_rad: FloatArray) -> Model:
        """The same model with the steady arms' registration stiffness at these inclinations.

        Parameters
        ----------
        inclination_rad
            Inclination of each steady arm at rest [rad] (:attr:`SteadyArms.inclination_rad`),
            e.g. from the static equilibrium (``atan(V/H)``).

        Returns
        -------
        Model
            ``steady_arms.stiffness_N_m`` and ``K_supports`` replaced
            (:func:`~ocl_sim.model.components.registration_stiffness_N_m`).
        """
        sa = self.steady_arms
        alpha = np.asarray(inclination_rad, dtype=float)
        k = np.where(
            sa.registration,
            registration_stiffness_N_m(
                sa.registration_force_N, sa.length_m, alpha, sa.lateral_stiffness_N_m
            ),
            0.0,
        )
        dk = np.zeros(self.n_dof)
        np.add.at(dk, sa.dof, k - sa.stiffness_N_m)
        return replace(
            self,
            steady_arms=replace(sa, inclination_rad=alpha.copy(), stiffness_N_m=k),
            K_supports=(self.K_supports + sp.diags(dk)).tocsr(),
        )

    def wire_index(self, name: str) -> int:
        """Index of the wire called ``name``."""
        for i, w in enumerate(self.wires):
            if w.name == name:
                return i
        raise KeyError(name)

    def tension_length_index(self, name: str) -> int:
        """Index of the tension length called ``name``."""
        for i, t in enumerate(self.tension_lengths):
            if t.name == name:
                return i
        raise KeyError(name)


def contact_overlaps_m(model: Model) -> list[tuple[float, float]]:
    """Stretches where contact wires of two tension lengths (or two rails) run side by side:
    the overlaps of a wire line, the expansion joints of a rigid rail ``(start_m, end_m)``.

    Consecutive tension lengths by their contact wires' first chainage; an overlap is the
    intersection of their contact wires' extents where it is not empty.
    """
    extents = []
    for tl in model.tension_lengths:
        xs = [model.wires[i].x_m for i in tl.contact_wires]
        extents.append((min(float(x[0]) for x in xs), max(float(x[-1]) for x in xs)))
    extents.sort()
    out = []
    for (_, a1), (b0, b1) in zip(extents, extents[1:], strict=False):
        lo, hi = b0, min(a1, b1)
        if hi > lo:
            out.append((lo, hi))
    return out
