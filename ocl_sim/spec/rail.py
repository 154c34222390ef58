"""Rigid overhead conductor rail (ROCL): profile, supports, flanges, sections, expansion joints.

A rigid rail is an aluminium profile holding the contact wire, carried without tension by
supports hung from the tunnel roof (IEC 63453 7.1; the study of source 004, its section 2 and
Table 1). The line is one or more *sections* (rails) on the common chainage; two sections whose
extents overlap form an **expansion joint**: both rails side by side, the pantograph on both at
once, the rail ends inside the overlap bent upwards (``joint``) so that the pantograph runs off
one rail and onto the other (docs/ocr.md).
"""

from typing import Annotated

from pydantic import Field, model_validator

from ocl_sim.spec.base import FiniteFloat, NonNegativeFloat, PositiveFloat, StrictModel


class RailProfileSpec(StrictModel):
    """The profile and its contact wire as one beam of equivalent properties (004 Table 1)."""

    cross_section_mm2: PositiveFloat
    """Equivalent section area [mm²] (the mass per length is this times the density)."""
    second_moment_of_area_mm4: PositiveFloat
    """Equivalent flexural second moment of area I [mm⁴]."""
    density_kg_m3: PositiveFloat
    """Equivalent density [kg/m³]."""
    youngs_modulus_kN_mm2: PositiveFloat
    """Young's modulus E [kN/mm²]."""


class RailSupportSpec(StrictModel):
    """The vertical support of the rail at each support position (004 Table 1, Figure 2)."""

    stiffness_N_m: PositiveFloat
    """Vertical stiffness (tension and compression) [N/m]."""
    damping_Ns_m: NonNegativeFloat = 0.0
    """Viscous damping [N·s/m] (none in source 004)."""


class FlangeSpec(StrictModel):
    """The flanges that join the profile bars: point masses with rotary inertia (004 Table 1)."""

    mass_kg: NonNegativeFloat
    rotary_inertia_kg_m2: NonNegativeFloat
    distance_m: NonNegativeFloat
    """Distance from a support to the flange in the span after it (d_f of 004 Figure 2) [m];
    one flange per span, where the span is longer than this distance."""


class JointSpec(StrictModel):
    """The rail ends inside an expansion joint (an overlap of two sections), bent upwards.

    Over its last ``ramp_length_m`` each rail end that lies inside another section's extent
    rises by ``ramp_rise_mm`` in the stress-free shape (a parabola, tangent to the rail where
    it starts): the pantograph leaves the ending rail and meets the beginning one gradually.
    """

    ramp_length_m: PositiveFloat
    ramp_rise_mm: NonNegativeFloat


class RailSectionSpec(StrictModel):
    """One rail (section) of the line: its extent and its supports."""

    name: Annotated[str, Field(min_length=1)]
    start_m: FiniteFloat
    """Chainage of the rail's first end [m]."""
    end_m: FiniteFloat
    """Chainage of the rail's last end [m]."""
    supports_x_m: Annotated[list[FiniteFloat], Field(min_length=2)] | None = None
    """Support chainages [m], increasing, within the rail; default: generated from
    ``rigid_rail.span_length_m`` (see :class:`RigidRailSpec`)."""
    span_length_m: PositiveFloat | None = None
    """Nominal span of this section where it differs from ``rigid_rail.span_length_m`` [m]."""

    @model_validator(mode="after")
    def _ordered(self) -> "RailSectionSpec":
        if self.end_m <= self.start_m:
            raise ValueError(f"end_m {self.end_m} is not after start_m {self.start_m}")
        x = self.supports_x_m
        if x is not None:
            if any(b <= a for a, b in zip(x, x[1:], strict=False)):
                raise ValueError("supports_x_m must increase strictly")
            if x[0] < self.start_m or x[-1] > self.end_m:
                raise ValueError(
                    f"supports_x_m runs from {x[0]} to {x[-1]} m, expected within the rail "
                    f"({self.start_m} to {self.end_m} m)"
                )
        return self


class RigidRailSpec(StrictModel):
    """A rigid overhead conductor rail line (source 004; docs/ocr.md).

    Supports generated where a section gives no ``supports_x_m``: one at
    ``end_support_distance_m`` inside each end of the rail, and from the end that lies in an
    expansion joint (else from the rail's start) every ``span_length_m`` towards the other end;
    the last span before the far end support is what remains (shorter than the nominal span).
    """

    name: str
    description: str | None = None
    profile: RailProfileSpec
    support: RailSupportSpec
    flanges: FlangeSpec | None = None
    contact_height_m: FiniteFloat = 0.0
    """Height of the support points, the rail's stress-free height [m]."""
    span_length_m: PositiveFloat | None = None
    """Nominal span between supports [m] (sections without ``supports_x_m``)."""
    end_support_distance_m: NonNegativeFloat = 0.5
    """Distance of the end supports from the rail ends [m] (generated supports)."""
    joint: JointSpec | None = None
    """Shape of the rail ends inside expansion joints; required where sections overlap."""
    sections: Annotated[list[RailSectionSpec], Field(min_length=1)]

    @model_validator(mode="after")
    def _layout(self) -> "RigidRailSpec":
        names = [s.name for s in self.sections]
        if len(set(names)) != len(names):
            raise ValueError("section names must be unique")
        for a, b in zip(self.sections, self.sections[1:], strict=False):
            if b.start_m <= a.start_m or b.end_m <= a.end_m:
                raise ValueError(
                    f"section {b.name!r} must begin and end after section {a.name!r} "
                    "(sections in chainage order)"
                )
        pairs = list(zip(self.sections, self.sections[1:], strict=False))
        for a, b in pairs:
            if b.start_m > a.end_m:
                raise ValueError(
                    f"section {b.name!r} begins at {b.start_m} m after section {a.name!r} ends "
                    f"({a.end_m} m): no rail in between, expected consecutive sections to "
                    "overlap (an expansion joint)"
                )
        if any(b.start_m < a.end_m for a, b in pairs) and self.joint is None:
            raise ValueError("sections overlap (an expansion joint): give joint")
        for a, b in pairs:
            overlap = a.end_m - b.start_m
            if 0.0 < overlap < (self.joint.ramp_length_m if self.joint else 0.0):
                raise ValueError(
                    f"the joint of {a.name!r} and {b.name!r} is {overlap:g} m long, shorter "
                    f"than joint.ramp_length_m ({self.joint.ramp_length_m:g} m); expected the "
                    "rail ends' ramps inside the overlap"
                )
        for s in self.sections:
            if s.supports_x_m is None and s.end_m - s.start_m <= 2 * self.end_support_distance_m:
                raise ValueError(
                    f"section {s.name!r} is {s.end_m - s.start_m:g} m long, expected more than "
                    f"twice end_support_distance_m ({self.end_support_distance_m:g} m) for its "
                    "two end supports"
                )
            if s.supports_x_m is None and s.span_length_m is None and self.span_length_m is None:
                raise ValueError(
                    f"section {s.name!r} has no supports_x_m: give span_length_m "
                    "(here or in the section)"
                )
        return self
