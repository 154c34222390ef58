"""Overhead contact line (catenary) description: wires, droppers, supports, layout.

Geometry is given on one chainage axis ``x_m`` shared by every tension length, so an overlap is
simply two tension lengths whose supports share a stretch of chainage (docs/scenarios.md).
Heights are absolute or relative to the nominal contact-wire height (A.2.1); either works as
long as a scenario is consistent.
"""

from typing import Annotated, Literal

from pydantic import Field, model_validator

from ocl_sim.spec.base import (
    FiniteFloat,
    NonNegativeFloat,
    OneOrTwo,
    PositiveFloat,
    StrictModel,
)
from ocl_sim.spec.defects import DefectsSpec
from ocl_sim.spec.layout import TensionLengthLayoutSpec


class WireSpec(StrictModel):
    """Mechanical data of one wire (Table A.1, B.1, B.41)."""

    tension_N: PositiveFloat
    """Mechanical tension of the wire, constant along the tension length [N]."""
    mass_per_length_kg_m: PositiveFloat
    """Mass per unit length [kg/m]."""
    youngs_modulus_kN_mm2: PositiveFloat
    """Young's modulus E [kN/mm²]."""
    cross_section_mm2: PositiveFloat
    """Cross-section [mm²]."""


class ContactWireSpec(WireSpec):
    """The contact wire(s) of every tension length."""

    count: OneOrTwo = 1
    """Number of parallel contact wires (2: twin contact wires, Table A.1 DC simple)."""


class WiresSpec(StrictModel):
    """The wires of the catenary; every tension length carries one set."""

    contact: ContactWireSpec
    messenger: WireSpec
    stitch: WireSpec | None = None
    """Stitch wire (Table A.1 AC stitched, Table B.41); required where supports have stitches."""


class DropperSpec(StrictModel):
    """Dropper defaults (Table A.1 "Droppers", B.1, B.41/B.42)."""

    stiffness_tension_N_m: PositiveFloat | None = None
    """Stiffness in tension [N/m]; if absent, E·A/L from ``youngs_modulus_kN_mm2`` and
    ``cross_section_mm2``. A dropper table may give per-dropper values."""
    youngs_modulus_kN_mm2: PositiveFloat | None = None
    """Young's modulus of the dropper wire [kN/mm²] (Table B.1)."""
    cross_section_mm2: PositiveFloat | None = None
    """Cross-section of the dropper wire [mm²] (Table B.1)."""
    stiffness_compression_N_m: NonNegativeFloat = 0.0
    """Stiffness in compression [N/m] (0: the dropper goes slack, Table A.1)."""
    mass_per_length_kg_m: NonNegativeFloat
    """Mass per unit length of the dropper wire [kg/m]."""
    clamp_messenger_kg: NonNegativeFloat
    """Mass of the upper clamp on the messenger wire [kg]."""
    clamp_contact_kg: NonNegativeFloat
    """Mass of the lower clamp on the contact wire [kg]."""
    clamp_stitch_kg: NonNegativeFloat | None = None
    """Mass of the upper clamp on a stitch wire [kg] (Table B.42); default: the messenger clamp."""
    length_reference: Literal["axes", "surfaces"] = "axes"
    """What a tabulated dropper length measures (``form_finding: dropper_lengths``): the
    distance between the wire axes, or between the wires' surfaces (the axis distance is then
    the length plus the radii of the two wires, round wires of their cross-sections)."""


class SteadyArmSpec(StrictModel):
    """Steady arm: a bar hinged at the registration arm, holding the contact wire (Table A.1)."""

    length_m: PositiveFloat
    mass_per_length_kg_m: NonNegativeFloat
    clamp_mass_kg: NonNegativeFloat = 0.0
    """Mass of the contact-wire clip at the steady arm [kg]."""
    count: OneOrTwo = 1
    """Steady arms per support (one per contact wire)."""
    inclination_deg: FiniteFloat | None = None
    """Inclination of the arm to the horizontal [°] (Table B.4); where not given it follows from
    the static equilibrium, ``tan α = V/H`` (the arm's registration stiffness is evaluated at
    it, docs/validation.md 2.6)."""
    uplift_clearance_mm: PositiveFloat | None = None
    """Free vertical movement of the steady arm before it meets the registration arm or a stop
    [mm]; the acceptance target checks the uplift at the supports against it (``2 × uplift ≤
    clearance``, docs/acceptance.md). None: that check is not made."""


class FixedSupport(StrictModel):
    """Messenger wire held at a fixed point."""

    kind: Literal["fixed"]


class SpringDamperSupport(StrictModel):
    """Messenger wire held by a vertical spring–damper to a fixed point (Table A.1 AC simple)."""

    kind: Literal["spring_damper"]
    stiffness_N_m: PositiveFloat
    damping_Ns_m: NonNegativeFloat


MessengerSupportSpec = Annotated[FixedSupport | SpringDamperSupport, Field(discriminator="kind")]


class DropperTableSpec(StrictModel):
    """Droppers of one span, as the standard tabulates them (parallel lists, one entry a dropper).

    Positions are measured from the span's left support. Give either ``positions_m`` (Tables
    A.2–A.4, B.43) or ``spacings_m`` (Tables B.11–B.38: support→1, 1→2, …, n→support, so it has
    one entry more than there are droppers and adds up to the span length).
    """

    positions_m: list[FiniteFloat] | None = None
    spacings_m: list[PositiveFloat] | None = None
    lengths_m: list[PositiveFloat] | None = None
    """Dropper lengths [m]: inputs for ``form_finding: dropper_lengths``."""
    presag_mm: list[FiniteFloat] | None = None
    """Contact-wire pre-sag at each dropper [mm]: support height minus design height."""
    cw_heights_m: list[FiniteFloat] | None = None
    """Design contact-wire height at each dropper [m] (Table B.43 "CWH")."""
    contact_wire: list[OneOrTwo] | None = None
    """Which contact wire each dropper holds (twin wires, Table A.4 "CW"); default 1."""
    upper_wire: list[Literal["messenger", "stitch"]] | None = None
    """The wire each dropper hangs from; default messenger."""
    stiffness_tension_N_m: list[PositiveFloat] | None = None
    """Per-dropper stiffness in tension [N/m] (Table A.2)."""
    source: str | None = None
    """Where the numbers come from (table, clause) and any judgement made."""

    @model_validator(mode="after")
    def _consistent(self) -> "DropperTableSpec":
        if (self.positions_m is None) == (self.spacings_m is None):
            raise ValueError("give exactly one of positions_m and spacings_m")
        n = len(self.positions_m) if self.positions_m is not None else len(self.spacings_m) - 1
        if n < 0:
            raise ValueError("spacings_m needs at least one entry")
        if self.positions_m is not None and any(
            b <= a for a, b in zip(self.positions_m, self.positions_m[1:], strict=False)
        ):
            raise ValueError("positions_m must increase strictly")
        for name in (
            "lengths_m",
            "presag_mm",
            "cw_heights_m",
            "contact_wire",
            "upper_wire",
            "stiffness_tension_N_m",
        ):
            values = getattr(self, name)
            if values is not None and len(values) != n:
                raise ValueError(f"{name} has {len(values)} entries, expected {n} (one a dropper)")
        if self.presag_mm is not None and self.cw_heights_m is not None:
            raise ValueError("give at most one of presag_mm and cw_heights_m")
        return self


class UniformLayoutSpec(StrictModel):
    """Compact form of a line of identical spans (Annex A reference models)."""

    span_length_m: PositiveFloat
    n_spans: Annotated[int, Field(ge=3, le=10_000)]
    """Number of spans of the single tension length."""
    contact_wire_height_m: FiniteFloat = 0.0
    """Contact-wire height at the supports (A.2.1: heights relative to the nominal height)."""
    encumbrance_m: PositiveFloat
    """System height at the supports: messenger minus contact-wire height [m]."""
    stitch_length_m: PositiveFloat | None = None
    """Total length of the stitch wire centred on each support (Table A.1 AC stitched)."""
    cw_stagger_m: NonNegativeFloat | None = None
    """Contact-wire stagger, alternating ±value from support to support (Table A.1) [m]."""
    droppers: DropperTableSpec
    """The dropper table of every span."""


class SupportSpec(StrictModel):
    """One support (mast) of a tension length, on the common chainage (Tables B.8–B.10)."""

    x_m: FiniteFloat
    """Chainage of the support [m]."""
    cw_height_m: FiniteFloat
    """Contact-wire height at the support [m]."""
    mw_height_m: FiniteFloat
    """Messenger-wire height at the support [m]."""
    cw_stagger_m: FiniteFloat | None = None
    mw_stagger_m: FiniteFloat | None = None
    stitch_before_m: PositiveFloat | None = None
    """Length of the stitch wire on the side of smaller chainage [m]."""
    stitch_after_m: PositiveFloat | None = None
    """Length of the stitch wire on the side of larger chainage [m]."""
    label: str | None = None
    """Name of the mast in the source (e.g. "M15")."""
    steady_arm: "SteadyArmSpec | None" = None
    """This support's steady arm where it differs from ``catenary.steady_arm``."""
    messenger_support: "MessengerSupportSpec | None" = None
    """This support's messenger support where it differs from ``catenary.messenger_support``."""


class SpanSpec(StrictModel):
    """One span between consecutive supports (Tables B.5–B.7)."""

    length_m: PositiveFloat
    droppers: str | None = None
    """Name of a table in ``catenary.dropper_tables``; none for a span without droppers."""
    label: str | None = None


class TensionLengthSpec(StrictModel):
    """A tension length: wires anchored at its first and last support.

    Give its ``supports`` and ``spans`` one by one, or a compact ``layout``.
    """

    name: Annotated[str, Field(min_length=1)]
    supports: Annotated[list[SupportSpec], Field(min_length=2)] | None = None
    spans: Annotated[list[SpanSpec], Field(min_length=1)] | None = None
    layout: TensionLengthLayoutSpec | None = None

    @model_validator(mode="after")
    def _spans_match_supports(self) -> "TensionLengthSpec":
        given = (self.supports is not None, self.spans is not None)
        if self.layout is not None:
            if any(given):
                raise ValueError("give either supports and spans or layout, not both")
            return self
        if not all(given):
            raise ValueError("give either supports and spans or layout")
        if len(self.spans) != len(self.supports) - 1:
            raise ValueError(
                f"{len(self.spans)} spans for {len(self.supports)} supports, "
                f"expected {len(self.supports) - 1}"
            )
        return self

    @property
    def n_spans(self) -> int:
        """Number of spans, written out or in the layout."""
        return self.layout.n_spans if self.layout is not None else len(self.spans)

    @property
    def n_supports(self) -> int:
        """Number of supports, written out or in the layout (one more than spans)."""
        return self.n_spans + 1

    def support_x_m(self, number: int) -> float:
        """Chainage of support ``number`` (from 1) as written: its ``x_m``, or in a layout
        ``start_x_m`` plus the lengths of the spans before it [m]."""
        if self.layout is None:
            return self.supports[number - 1].x_m
        return self.layout.start_x_m + sum(self.layout.span_list_m[: number - 1])


class CatenarySpec(StrictModel):
    """An overhead contact line: wires, components and either a uniform or a span-by-span layout."""

    name: str
    description: str | None = None
    wires: WiresSpec
    dropper: DropperSpec
    steady_arm: SteadyArmSpec
    messenger_support: MessengerSupportSpec
    stitch_clamp_kg: NonNegativeFloat = 0.0
    """Mass of the clamp between stitch and messenger wire [kg] (Table A.1, B.42)."""
    form_finding: Literal["design_heights", "dropper_lengths"] = "design_heights"
    """Which geometry the initial equilibrium takes as given: the contact-wire design heights at
    the droppers (pre-sag; dropper lengths follow) or the dropper lengths (heights follow)."""
    uniform: UniformLayoutSpec | None = None
    tension_lengths: list[TensionLengthSpec] | None = None
    dropper_tables: dict[str, DropperTableSpec] = {}
    """Named dropper tables referenced by ``tension_lengths[].spans[].droppers``."""
    defects: DefectsSpec | None = None
    """Seeded random deviations from the nominal geometry (``ocl_sim.spec.defects``); none by
    default: the line as designed."""

    @model_validator(mode="after")
    def _one_layout(self) -> "CatenarySpec":
        if (self.uniform is None) == (self.tension_lengths is None):
            raise ValueError("give exactly one of uniform and tension_lengths")
        return self
