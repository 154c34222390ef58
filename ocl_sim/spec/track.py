"""The track under the line: its alignment in plan and its cant (source 003 §4.1, Table 4.1).

The vertical dynamics stay 2-D; the track only places the contact wire across the pantograph's
strip (:mod:`ocl_sim.model.lateral`, docs/realistic_lines.md "Track geometry and the lateral
contact point"). The alignment is a list of elements laid end to end along the chainage from
``start_x_m``: straight, circular (``radius_m``, ``direction``, ``cant_mm``) and transition
curves (clothoids: curvature and cant vary linearly in chainage from the element before to the
element after). Before the first and after the last element the track is straight without cant.

Table 4.1 of source 003 gives signed radii and cants; here the sign of the radius is the
``direction`` (left or right in the direction of increasing chainage) and the cant is its
magnitude, the outer rail raised.
"""

from typing import Annotated, Literal

from pydantic import Field, model_validator

from ocl_sim.spec.base import FiniteFloat, PositiveFloat, StrictModel

#: Largest cant the scenario language accepts [mm]: a bound on absurd input, not a design limit.
#: Source 003's largest cant is 150 mm (Table 4.1); the design limits of EN 13803 are not held.
MAX_CANT_MM = 200.0

#: Standard track gauge [m] (1435 mm): the default base of the cant angle, ``sin θ = D/g``.
STANDARD_GAUGE_M = 1.435

__all__ = [
    "MAX_CANT_MM",
    "STANDARD_GAUGE_M",
    "CircularElement",
    "PantographHeadSpec",
    "StraightElement",
    "TrackElement",
    "TrackSpec",
    "TransitionElement",
]


class StraightElement(StrictModel):
    """Straight track without cant (Table 4.1 "Straight Track")."""

    kind: Literal["straight"]
    length_m: PositiveFloat


class TransitionElement(StrictModel):
    """Transition curve (clothoid, Table 4.1 "Transition Curve").

    Curvature and cant vary linearly in chainage from those of the element before (straight:
    none) to those of the element after.
    """

    kind: Literal["transition"]
    length_m: PositiveFloat


class CircularElement(StrictModel):
    """Circular curve of constant radius and cant (Table 4.1 "Circular Curve")."""

    kind: Literal["circular"]
    length_m: PositiveFloat
    radius_m: PositiveFloat
    """Radius of the track's centre line [m] (Table 4.1 "R", its magnitude)."""
    direction: Literal["left", "right"]
    """Side of the centre of the curve, looking towards increasing chainage."""
    cant_mm: Annotated[float, Field(ge=0.0, le=MAX_CANT_MM, allow_inf_nan=False)] = 0.0
    """Cant: height of the outer rail above the inner one [mm] (Table 4.1 "Cant", magnitude;
    at most :data:`MAX_CANT_MM`)."""


TrackElement = Annotated[
    StraightElement | TransitionElement | CircularElement, Field(discriminator="kind")
]


class PantographHeadSpec(StrictModel):
    """What the lateral check needs of the pantograph head (given here, with the track)."""

    working_half_width_m: PositiveFloat
    """Half of the head's working width: the largest lateral distance of the contact point from
    the head's centre that the head is designed for [m] (from the pantograph's data sheet)."""
    height_above_rail_m: PositiveFloat | None = None
    """Height of the contact strip above the rail plane, perpendicular to it [m] (the contact
    wire's height above rail in service): the lever of the cant shift ``h·D/g``. Needed where
    the track has cant."""


class TrackSpec(StrictModel):
    """Track alignment and cant along the chainage, and the head the contact point is set on."""

    elements: Annotated[list[TrackElement], Field(min_length=1)]
    """The elements, end to end from ``start_x_m``."""
    start_x_m: FiniteFloat = 0.0
    """Chainage where the first element begins [m]."""
    gauge_m: PositiveFloat = STANDARD_GAUGE_M
    """Distance over which the cant is measured [m]: the standard gauge, 1.435 m, by default
    (some rules use the distance of the rail centres, about 1.5 m: 4.5 % less angle)."""
    stagger_reference: Literal["vertical", "track_plane"] = "vertical"
    """What the supports' ``cw_stagger_m`` is measured from: ``vertical``, horizontally from the
    vertical plane through the track centre line (the head, tilted with the cant, then meets the
    wire ``h·D/g`` further out); ``track_plane``, from the plane perpendicular to the rail plane
    through the track centre line, i.e. from the head's centre (the cant shift is then already in
    the stagger)."""
    head: PantographHeadSpec | None = None
    """The pantograph head; without it the contact wire's position across the track is
    computed but not checked against a working width, and no cant shift is applied."""

    @model_validator(mode="after")
    def _transitions_between(self) -> "TrackSpec":
        kinds = [e.kind for e in self.elements]
        for i in range(len(kinds) - 1):
            if kinds[i] == kinds[i + 1] == "transition":
                raise ValueError(
                    f"elements {i + 1} and {i + 2} are both transitions: a transition runs "
                    "between a straight or circular element and the next one"
                )
        has_cant = any(getattr(e, "cant_mm", 0.0) > 0.0 for e in self.elements)
        if self.head is not None and has_cant and self.head.height_above_rail_m is None:
            raise ValueError(
                "head.height_above_rail_m is needed: the track has cant, which shifts the head "
                "sideways by h·D/g"
            )
        if any(getattr(e, "cant_mm", 0.0) / 1000.0 >= self.gauge_m for e in self.elements):
            raise ValueError("a cant reaches the gauge_m: expected a cant well below the gauge")
        return self
