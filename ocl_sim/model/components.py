"""Physical properties of the catenary's components, as the model builder needs them.

Plain frozen dataclasses with SI units in every name; :mod:`ocl_sim.model.compile` fills them
from the scenario (EN 50318:2018, 7.2 lists the data an overhead contact line model needs;
Table A.1 gives them for the reference models).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "CatenaryProperties",
    "DropperProperties",
    "MessengerSupportProperties",
    "SteadyArmProperties",
    "WireProperties",
    "registration_stiffness_N_m",
    "rest_inclination_rad",
    "round_wire_EI_Nm2",
]


def registration_stiffness_N_m(
    registration_force_N: float | np.ndarray,
    length_m: float | np.ndarray,
    inclination_rad: float | np.ndarray,
    lateral_stiffness_N_m: float | np.ndarray,
) -> float | np.ndarray:
    """Vertical stiffness of a steady arm from the registration force it carries.

    The arm is a rigid bar hinged at a fixed point (A.2.2, A.2.3: "the connection of the
    steady arm with the registration arm … is a fixed point") with no elastic stiffness (7.2),
    inclined by ``α`` to the horizontal, its tip holding the contact wire. The wire pulls the
    tip sideways with the registration force ``H`` (tension × zigzag angle), and the arm, a
    two-force member, carries the vertical force ``V = H·tan α`` (moment equilibrium about the
    hinge; the arm's own weight adds a constant). Lifting the tip by ``w`` turns the arm by
    ``dα = w/(L·cos α)`` and moves the tip sideways by ``tan α·w``, against which the contact
    wire's lateral stiffness ``k_y`` changes ``H``:

    ``dV/dw = H/(L·cos³α) + k_y·tan²α``.

    For a horizontal arm this is the pendulum's ``H/L``.

    Parameters
    ----------
    registration_force_N
        Horizontal force of the contact wire on the arm ``H`` [N] (its sign is ignored: a
        steady arm works in tension).
    length_m
        Arm length ``L`` [m].
    inclination_rad
        Inclination ``α`` of the arm at rest [rad].
    lateral_stiffness_N_m
        Lateral stiffness of the contact wire at the arm's tip ``k_y`` [N/m] (for a string
        between laterally held neighbours, ``T·(1/L₁ + 1/L₂)``).

    Returns
    -------
    float or ndarray
        ``dV/dw`` [N/m].
    """
    c = np.cos(inclination_rad)
    t = np.tan(inclination_rad)
    return np.abs(registration_force_N) / (length_m * c**3) + lateral_stiffness_N_m * t**2


def rest_inclination_rad(
    vertical_force_N: float | np.ndarray, registration_force_N: float | np.ndarray
) -> float | np.ndarray:
    """Inclination of a steady arm at rest from the forces it carries, ``tan α = V/H``.

    Moment equilibrium of the hinged arm (see :func:`registration_stiffness_N_m`): the vertical
    force ``V`` it holds the contact wire with (the static equilibrium's steady-arm force, the
    arm's own tip share of weight included) and the registration force ``H``. Where ``H = 0``
    the arm has no registration stiffness and the angle is returned as 0.

    Parameters
    ----------
    vertical_force_N
        Vertical force of the arm on the contact wire at rest [N].
    registration_force_N
        Horizontal force of the contact wire on the arm [N].

    Returns
    -------
    float or ndarray
        ``α`` [rad], in (−π/2, π/2).
    """
    H = np.abs(np.asarray(registration_force_N, dtype=float))
    V = np.asarray(vertical_force_N, dtype=float)
    return np.where(H > 0.0, np.arctan2(V, np.where(H > 0.0, H, 1.0)), 0.0)


def round_wire_EI_Nm2(youngs_modulus_kN_mm2: float, cross_section_mm2: float) -> float:
    """Bending stiffness of a solid round wire of the given cross-section.

    ``EI = E·π d⁴/64`` with ``d = √(4A/π)``, i.e. ``EI = E·A²/(4π)``. This is the default of the
    model: contact wires are solid (grooved, nearly round); for stranded messenger and stitch
    wires it is an upper bound (the strands slide), which matters little because the tension
    stiffness dominates (see docs/static.md for the measured effect).

    Parameters
    ----------
    youngs_modulus_kN_mm2
        Young's modulus [kN/mm²] (Table A.1).
    cross_section_mm2
        Cross-section [mm²] (Table A.1).

    Returns
    -------
    float
        ``EI`` [N·m²].
    """
    E_Pa = youngs_modulus_kN_mm2 * 1e9
    A_m2 = cross_section_mm2 * 1e-6
    return E_Pa * A_m2**2 / (4.0 * math.pi)


@dataclass(frozen=True)
class WireProperties:
    """A wire type: tension, mass and bending stiffness (Table A.1).

    Attributes
    ----------
    tension_N
        Constant tension [N] (A.2.1).
    mass_per_length_kg_m
        Mass per unit length [kg/m].
    EI_Nm2
        Bending stiffness [N·m²].
    """

    tension_N: float
    mass_per_length_kg_m: float
    EI_Nm2: float = 0.0

    def __post_init__(self) -> None:
        if self.tension_N <= 0.0:
            raise ValueError("wire tension_N must be positive")
        if self.mass_per_length_kg_m < 0.0 or self.EI_Nm2 < 0.0:
            raise ValueError("wire mass and EI must not be negative")


@dataclass(frozen=True)
class DropperProperties:
    """Default dropper data (Table A.1, "Droppers").

    Attributes
    ----------
    stiffness_tension_N_m
        Stiffness in tension [N/m] (a dropper row may override it, Table A.2); ``None`` to use
        ``axial_stiffness_N / length`` (Table B.1 gives E and A of the dropper wire).
    stiffness_compression_N_m
        Stiffness in compression [N/m] (0 in Annex A: a slack dropper carries nothing).
    mass_per_length_kg_m
        Dropper wire mass per unit length [kg/m]; half of a dropper's mass is lumped at each end.
    clamp_messenger_kg, clamp_contact_kg, clamp_stitch_kg
        Clamp masses at the upper end on a messenger, at the lower end on a contact wire, and at
        the upper end on a stitch wire [kg].
    axial_stiffness_N
        ``E·A`` of the dropper wire [N]; the stiffness in tension is then ``E·A/L``.
    """

    stiffness_tension_N_m: float | None
    stiffness_compression_N_m: float = 0.0
    mass_per_length_kg_m: float = 0.0
    clamp_messenger_kg: float = 0.0
    clamp_contact_kg: float = 0.0
    clamp_stitch_kg: float = 0.0
    axial_stiffness_N: float | None = None


@dataclass(frozen=True)
class SteadyArmProperties:
    """Steady arm: a rigid bar hinged at the registration arm, no elastic stiffness (7.2).

    Attributes
    ----------
    length_m
        Arm length [m] (Table A.1).
    mass_per_length_kg_m
        Arm mass per unit length [kg/m].
    clamp_mass_kg
        Mass of the contact-wire clamp at the arm's tip [kg].
    inclination_deg
        Inclination of the arm to the horizontal [°] (Table B.4); ``None`` if not given (it
        then follows from the static equilibrium, :func:`rest_inclination_rad`).
    """

    length_m: float
    mass_per_length_kg_m: float
    clamp_mass_kg: float = 0.0
    inclination_deg: float | None = None

    @property
    def effective_mass_kg(self) -> float:
        """Inertia seen at the contact wire: ``m_arm/3 + m_clamp`` [kg].

        A bar of mass ``m`` hinged at one end has moment of inertia ``m·L²/3``; a vertical
        motion ``w`` of its tip rotates it by ``w/L``, hence an equivalent tip mass ``m/3``.
        """
        return self.length_m * self.mass_per_length_kg_m / 3.0 + self.clamp_mass_kg

    @property
    def static_mass_kg(self) -> float:
        """Weight share carried by the contact wire: ``m_arm/2 + m_clamp`` [kg].

        A uniform bar supported at its two ends carries half its weight at each end.
        """
        return self.length_m * self.mass_per_length_kg_m / 2.0 + self.clamp_mass_kg


@dataclass(frozen=True)
class MessengerSupportProperties:
    """Messenger-wire support: fixed, or a vertical spring–damper to ground (Table A.1).

    Attributes
    ----------
    kind
        ``"fixed"`` or ``"spring_damper"``.
    stiffness_N_m
        Spring stiffness [N/m] (``spring_damper`` only).
    damping_Ns_m
        Viscous damping [N·s/m] (``spring_damper`` only).
    """

    kind: str = "fixed"
    stiffness_N_m: float = 0.0
    damping_Ns_m: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in ("fixed", "spring_damper"):
            raise ValueError(f"messenger support kind {self.kind!r} is not fixed|spring_damper")
        if self.kind == "spring_damper" and self.stiffness_N_m <= 0.0:
            raise ValueError("a spring_damper messenger support needs a positive stiffness_N_m")


@dataclass(frozen=True)
class CatenaryProperties:
    """Everything of a catenary type except its geometry.

    Attributes
    ----------
    contact
        Properties of one contact wire.
    n_contact_wires
        1, or 2 for twin contact wires (Table A.4), each with its own steady arm.
    messenger
        Messenger-wire properties.
    dropper
        Dropper defaults.
    steady_arm
        Steady-arm data (one arm per contact wire at every support).
    messenger_support
        Messenger-wire support.
    stitch
        Stitch-wire properties, or ``None``.
    stitch_clamp_mass_kg
        Mass of each clamp joining a stitch-wire end to the messenger [kg] (Table A.1).
    """

    contact: WireProperties
    messenger: WireProperties
    dropper: DropperProperties
    steady_arm: SteadyArmProperties
    messenger_support: MessengerSupportProperties
    n_contact_wires: int = 1
    stitch: WireProperties | None = None
    stitch_clamp_mass_kg: float = 0.0

    def __post_init__(self) -> None:
        if self.n_contact_wires not in (1, 2):
            raise ValueError("n_contact_wires must be 1 or 2")
