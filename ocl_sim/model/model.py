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

__all__ = [
    "GRAVITY_M_S2",
    "dropper_matrix",
    "dropper_stiffness",
    "Anchors",
    "Droppers",
    "MessengerSupports",
    "Model",
    "SteadyArms",
    "StitchClamps",
    "Supports",
    "TensionLength",
    "Wire",
]

#: Standard acceleration of gravity [m/s²].
GRAVITY_M_S2: float = constants.g

IntArray = NDArray[np.intp]
FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

FORM_FINDING_MODES = ("design_heights", "dropper_lengths")


@dataclass(frozen=True, eq=False)
class Wire:
    """One continuous wire (a tensioned Hermite beam).

    Attributes
    ----------
    name
        Unique name, e.g. ``"TL1/contact1"``.
    role
        ``"contact"``, ``"messenger"`` or ``"stitch"``.
    tension_length
        Name of the tension length it belongs to.
    x_m
        Increasing node chainages [m].
    dof_w, dof_theta
        Global DOF of each node's ``w`` and ``θ``.
    dof_offset
        First of the wire's own DOFs.
    tension_N, mass_per_length_kg_m, EI_Nm2
        Wire data (Table A.1); ``tension_N`` is the regulated (nominal) tension.
    element_tension_N
        Tension of each element [N]: ``tension_N`` except on a messenger between the two clamps
        of a stitch wire, where the stitch wire takes its own tension out of the messenger's
        (horizontal equilibrium of the clamps).
    contact_index
        0 or 1 for contact wires (twin contact wires, Table A.4); ``None`` otherwise.
    """

    name: str
    role: str
    tension_length: str
    x_m: FloatArray
    dof_w: IntArray
    dof_theta: IntArray
    dof_offset: int
    tension_N: float
    mass_per_length_kg_m: float
    EI_Nm2: float
    element_tension_N: FloatArray
    contact_index: int | None = None

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return int(self.x_m.size)

    @property
    def element_length_m(self) -> FloatArray:
        """Element lengths [m]."""
        return np.diff(self.x_m)

    @property
    def element_dofs(self) -> IntArray:
        """Global DOFs ``(w_1, θ_1, w_2, θ_2)`` of each element, shape ``(n_el, 4)``."""
        return np.stack(
            [self.dof_w[:-1], self.dof_theta[:-1], self.dof_w[1:], self.dof_theta[1:]], axis=1
        )


@dataclass(frozen=True, eq=False)
class Supports:
    """Every support of every tension length (A.2.1; Tables B.8–B.10).

    Attributes
    ----------
    tension_length
        Index of the tension length in :attr:`Model.tension_lengths`.
    index
        Number of the support within its tension length, from 0.
    x_m, cw_height_m, mw_height_m
        Chainage and design heights of contact and messenger wire [m].
    is_anchor
        True at the first and last support of a tension length (wires fixed there).
    """

    tension_length: IntArray
    index: IntArray
    x_m: FloatArray
    cw_height_m: FloatArray
    mw_height_m: FloatArray
    is_anchor: NDArray[np.bool_]


@dataclass(frozen=True, eq=False)
class Droppers:
    """All droppers, as arrays (one entry per dropper).

    Attributes
    ----------
    upper_dof, lower_dof
        Global ``w`` DOF of the upper (messenger or stitch) and lower (contact-wire) end.
    upper_wire, lower_wire, upper_node, lower_node
        Wire index (in :attr:`Model.wires`) and node index of each end.
    x_m
        Chainage [m].
    stiffness_tension_N_m, stiffness_compression_N_m
        Axial stiffness in tension and in compression [N/m] (Table A.1, Table A.2).
    axial_stiffness_N
        ``E·A`` [N] of droppers whose tension stiffness is ``E·A/L`` (Table B.1); ``nan`` where
        the stiffness is given directly.
    length_m
        Given dropper lengths [m] (``nan`` where not given).
    design_cw_height_m
        Design contact-wire height at the dropper [m] (``nan`` where not given).
    mass_per_length_kg_m
        Dropper-wire mass per length [kg/m].
    clamp_upper_kg, clamp_lower_kg
        Clamp masses at the upper and lower end [kg].
    tension_length, span, index, cw
        Tension-length index, span index within it (from 0), dropper number within the span
        (from 1) and contact wire carried (0 or 1).
    """

    upper_dof: IntArray
    lower_dof: IntArray
    upper_wire: IntArray
    lower_wire: IntArray
    upper_node: IntArray
    lower_node: IntArray
    x_m: FloatArray
    stiffness_tension_N_m: FloatArray
    stiffness_compression_N_m: FloatArray
    axial_stiffness_N: FloatArray
    length_m: FloatArray
    design_cw_height_m: FloatArray
    mass_per_length_kg_m: FloatArray
    clamp_upper_kg: FloatArray
    clamp_lower_kg: FloatArray
    tension_length: IntArray
    span: IntArray
    index: IntArray
    cw: IntArray

    @property
    def count(self) -> int:
        """Number of droppers."""
        return int(self.x_m.size)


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
class SteadyArms:
    """Steady arms at the intermediate supports: hinged bars, no elastic vertical stiffness.

    Attributes
    ----------
    support
        Index into :attr:`Model.supports`.
    wire, node, dof
        Contact wire, node and ``w`` DOF it holds.
    x_m
        Chainage [m].
    effective_mass_kg
        ``m_arm/3 + m_clamp`` [kg], lumped on ``dof`` in ``M``.
    static_mass_kg
        ``m_arm/2 + m_clamp`` [kg], the weight share in ``f_gravity_N``.
    registration_force_N
        Horizontal (pull-off) force of the zigzagged contact wire on the arm [N].
    length_m
        Arm length [m].
    lateral_stiffness_N_m
        Lateral stiffness of the contact wire at the arm's tip [N/m], ``T·(1/L₁ + 1/L₂)`` of
        the two adjacent spans (their steady arms hold the wire laterally).
    inclination_given_rad
        Inclination of the arm from the data (Table B.4) [rad]; NaN where not given.
    inclination_rad
        Inclination at which :attr:`stiffness_N_m` is evaluated [rad]: the given one, else
        (after the static equilibrium, :meth:`Model.with_steady_arm_inclination`)
        ``atan(V/H)`` of the arm's forces at rest; 0 before the equilibrium.
    registration
        Whether the arm gets its registration stiffness (solver setting
        ``steady_arm_registration``).
    stiffness_N_m
        Vertical geometric stiffness of the arm from that force [N/m] (in ``K_supports``;
        :func:`~ocl_sim.model.components.registration_stiffness_N_m`; 0 where no stagger is
        given or the option is off).
    """

    support: IntArray
    wire: IntArray
    node: IntArray
    dof: IntArray
    x_m: FloatArray
    effective_mass_kg: FloatArray
    static_mass_kg: FloatArray
    registration_force_N: FloatArray
    length_m: FloatArray
    lateral_stiffness_N_m: FloatArray
    inclination_given_rad: FloatArray
    inclination_rad: FloatArray
    registration: BoolArray
    stiffness_N_m: FloatArray


@dataclass(frozen=True, eq=False)
class MessengerSupports:
    """Messenger-wire supports at the intermediate supports (Table A.1).

    Attributes
    ----------
    support, wire, node, dof
        Support index, messenger wire, node and ``w`` DOF.
    x_m, height_m
        Chainage and design height [m].
    is_spring
        True for a spring–damper to ground, False for a fixed point.
    stiffness_N_m, damping_Ns_m
        Spring–damper data (0 for fixed supports).
    """

    support: IntArray
    wire: IntArray
    node: IntArray
    dof: IntArray
    x_m: FloatArray
    height_m: FloatArray
    is_spring: NDArray[np.bool_]
    stiffness_N_m: FloatArray
    damping_Ns_m: FloatArray


@dataclass(frozen=True, eq=False)
class StitchClamps:
    """Clamps tying each stitch-wire end to the messenger (shared ``w`` DOF, hinge).

    Attributes
    ----------
    stitch_wire, stitch_node, messenger_wire, messenger_node
        Wires and nodes joined.
    dof
        The shared ``w`` DOF.
    x_m
        Chainage [m].
    mass_kg
        Clamp mass [kg] (Table A.1), lumped on ``dof``.
    """

    stitch_wire: IntArray
    stitch_node: IntArray
    messenger_wire: IntArray
    messenger_node: IntArray
    dof: IntArray
    x_m: FloatArray
    mass_kg: FloatArray


@dataclass(frozen=True, eq=False)
class Anchors:
    """Wire ends at the first and last support of each tension length: ``w`` fixed.

    Attributes
    ----------
    dof
        Fixed ``w`` DOFs.
    height_m
        Their heights [m] (support heights of contact and messenger wire).
    wire
        Wire index of each.
    """

    dof: IntArray
    height_m: FloatArray
    wire: IntArray


@dataclass(frozen=True, eq=False)
class TensionLength:
    """Index record of one tension length.

    Attributes
    ----------
    name
        Name.
    contact_wires
        Indices of its contact wires (1 or 2).
    messenger
        Index of its messenger wire.
    stitch_wires
        Indices of its stitch wires.
    supports
        Indices into :attr:`Model.supports`, in chainage order.
    span_start_m, span_length_m
        Start chainage and length of each span [m].
    """

    name: str
    contact_wires: tuple[int, ...]
    messenger: int
    stitch_wires: tuple[int, ...]
    supports: IntArray
    span_start_m: FloatArray
    span_length_m: FloatArray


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
        from ocl_sim.model.components import registration_stiffness_N_m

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
