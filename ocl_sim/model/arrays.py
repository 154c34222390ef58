"""The component arrays of the compiled model: one frozen dataclass per kind of component, with
one entry per component; conventions (DOF numbering, units, signs) in :mod:`ocl_sim.model.model`,
which also has the droppers' matrices (:func:`~ocl_sim.model.model.dropper_matrix`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "Anchors",
    "Droppers",
    "MessengerSupports",
    "SteadyArms",
    "StitchClamps",
    "Supports",
    "TensionLength",
    "Wire",
]

IntArray = NDArray[np.intp]
FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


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
        Index of the tension length in :attr:`~ocl_sim.model.model.Model.tension_lengths`.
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
        Wire index (in :attr:`~ocl_sim.model.model.Model.wires`) and node index of each end.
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


@dataclass(frozen=True, eq=False)
class SteadyArms:
    """Steady arms at the intermediate supports: hinged bars, no elastic vertical stiffness.

    Attributes
    ----------
    support
        Index into :attr:`~ocl_sim.model.model.Model.supports`.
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
        (after the static equilibrium,
        :meth:`~ocl_sim.model.model.Model.with_steady_arm_inclination`) ``atan(V/H)`` of the
        arm's forces at rest; 0 before the equilibrium.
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
        Indices into :attr:`~ocl_sim.model.model.Model.supports`, in chainage order.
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
