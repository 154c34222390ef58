"""Solver settings: one set of defaults for every case (docs/dynamic.md, docs/validation.md)."""

from typing import Annotated, Literal

from pydantic import Field

from ocl_sim.spec.base import NonNegativeFloat, PositiveFloat, StrictModel


class RayleighDampingSpec(StrictModel):
    """Structural damping C = αM + βK of the wires (A.2.1, eq. A.1)."""

    alpha_per_s: NonNegativeFloat
    beta_s: NonNegativeFloat


class WindowSpec(StrictModel):
    """The window of ``method: window``: the part of the line integrated around the train
    (``ocl_sim.solve.window``; docs/dynamic.md, "The window method")."""

    ahead_m: PositiveFloat = 400.0
    """Line kept beyond the leading pantograph before the front absorbing zone [m], at the
    least; the line beyond the window's ends is held at rest."""
    behind_m: PositiveFloat = 200.0
    """Line kept behind the trailing pantograph before the absorbing zone [m]."""
    sponge_m: NonNegativeFloat = 600.0
    """Length of the absorbing zone at each end of the window [m]."""
    sponge_damping_per_s: NonNegativeFloat = 3.3
    """Mass-proportional damping at the window's ends [1/s] (growing with the square of the
    depth into the absorbing zone)."""
    chunk_m: PositiveFloat = 100.0
    """Distance the window moves at a time [m]."""
    condense_every: Annotated[int, Field(ge=1)] = 4
    """Deep in the absorbing zones, keep every n-th bare wire node (no dropper, support or
    clamp on it) and condense the others statically onto them; 1: none. The default, 4, was
    measured as accurate on the seven validation cases, and a passage faster with it
    (docs/dynamic.md "The window method")."""
    condense_from: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.3
    """Depth into an absorbing zone (0 its inner edge, 1 the window's end) from which it is
    condensed."""


class SolverSpec(StrictModel):
    """Numerical settings of the finite-element model and the time integration."""

    element_length_m: PositiveFloat = 0.5
    """Largest wire element length [m]."""
    time_step_s: PositiveFloat = 1.0e-3
    method: Literal["direct", "window"] | None = None
    """``direct`` (absent: the default): the whole line every step, the reference method;
    ``window``: the line around the train only — a cost per step independent of the line's
    length, within the accuracy measured in docs/dynamic.md "The window method". Absent
    fields are left out of the resolved scenario, so that the input hashes stay as they were."""
    window: WindowSpec | None = None
    """The window of ``method: window`` (absent: its defaults)."""
    integrator: Literal["newmark", "hht"] = "newmark"
    """Newmark average acceleration, or HHT-α."""
    hht_alpha: Annotated[float, Field(ge=-1.0 / 3.0, le=0.0)] = 0.0
    """HHT-α parameter in [−1/3, 0] (only for ``integrator: hht``)."""
    contact_stiffness_N_m: PositiveFloat = 1.0e6
    """Penalty stiffness of the unilateral contact [N/m]. The default is in the converged
    (rigid-contact) regime of the lumped pantograph models of A.3, which have no contact
    compliance: doubling it changes σ by < 0.5 % (docs/validation.md). A strip stiffness of a
    real pantograph belongs in its model as a stage."""
    damping: RayleighDampingSpec
    """The line's damping; the Annex A values are stated in each scenario (A.2.1)."""
    rayleigh_on: Literal["wires", "wires_and_droppers", "line"] = "wires"
    """Matrices carrying the Rayleigh term: the wires' own (A.2.1, default), also the
    droppers' stiffness, or the whole line (docs/dynamic.md)."""
    # -- modelling options (defaults = the shipped model; docs/validation.md, sensitivity)
    steady_arm_inertia: Literal["hinged_bar", "half", "full"] = "hinged_bar"
    """Tip inertia of a steady arm of mass m: m/3 (bar hinged at the support, default), m/2,
    or m (plus its clamp)."""
    dropper_mass: Literal["ends", "consistent"] = "ends"
    """Dropper inertia: half of its mass lumped at each end (default), or the consistent mass
    of a bar translating with its two ends (m/6·[[2, 1], [1, 2]])."""
    clamp_inertia: bool = True
    """Whether the clamps' masses (dropper, stitch and steady-arm clamps) are in the inertia
    (their weight always is)."""
    dropper_slack: bool = True
    """Tension-only droppers (default), or always taut (linear in compression too)."""
    stitch_tension_from_messenger: bool = True
    """The messenger between a stitch wire's clamps carries its tension less the stitch
    wire's (docs/static.md), or the full tension."""
    steady_arm_registration: bool = True
    """Vertical geometric stiffness of each steady arm from its registration force (stagger;
    docs/static.md), or none."""
