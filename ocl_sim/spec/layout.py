"""Compact description of a generated tension length: its spans and its contact-wire gradients.

:class:`TensionLengthLayoutSpec` is ``catenary.tension_lengths[].layout``;
:mod:`ocl_sim.model.layout` writes it out as supports and spans (docs/scenarios.md "Generated
tension lengths", docs/realistic_lines.md "Gradient zones"). The contact-wire height may change
over the spans in two forms:

* ``gradient`` (:class:`GradientZoneSpec`): one gradient over consecutive spans, the system
  height kept (no transition spans);
* ``gradient_zones`` (:class:`GradientSpansSpec`): a list of span gradients in ‰ from a given
  span, as Table 4.3 of source 003 (``shared/seeds/003_3637278f5abeeea4.txt`` §4.3) defines a
  gradient zone (GZ), with the system height reduced with the contact wire as its eq. (4.3)
  and Figure 4.4 (b) describe.

The spec only checks shapes and ranges; the limits of a gradient and of a gradient change for
the operation speed are checked on the expanded line (:mod:`ocl_sim.assess.gradients`).
"""

from typing import Annotated

from pydantic import Field, model_validator

from ocl_sim.spec.base import FiniteFloat, NonNegativeFloat, PositiveFloat, StrictModel

__all__ = [
    "GRADIENT_MAX_PERMILLE",
    "GradientSpansSpec",
    "GradientZoneSpec",
    "RepeatedSpanSpec",
    "TensionLengthLayoutSpec",
]

#: Steepest span gradient a layout accepts [‰] (1:100). Not a design limit (those are the
#: speed-dependent advisories of ``ocl_sim/standards/gradients.yaml``) but a guard against a slip
#: of units: ten times the 1 ‰ that source 003 §4.3 allows at 225 km/h, while a height change
#: per span typed in mm (55 mm for 1 ‰ over 55 m) or a gradient in m/km of a steep span gives
#: tens. A steeper contact wire is typed support by support (``supports``).
GRADIENT_MAX_PERMILLE = 10.0

GradientPermille = Annotated[
    float, Field(ge=-GRADIENT_MAX_PERMILLE, le=GRADIENT_MAX_PERMILLE, allow_inf_nan=False)
]


class RepeatedSpanSpec(StrictModel):
    """``count`` identical spans of ``length_m``."""

    length_m: PositiveFloat
    count: Annotated[int, Field(ge=1, le=10_000)]


class GradientZoneSpec(StrictModel):
    """A contact-wire gradient over consecutive spans of a generated tension length.

    Over spans ``first_span`` … ``last_span`` (counted from 1) the contact-wire height at the
    supports changes linearly, ``permille`` ‰ of each span's length (positive: rising with
    chainage); the system height stays ``encumbrance_m``. A simple form: no transition spans
    (the same as ``gradient_zones`` with ``permille`` for each span and
    ``system_height_change_ratio: 0``).
    """

    permille: GradientPermille
    first_span: Annotated[int, Field(ge=1)]
    last_span: Annotated[int, Field(ge=1)]

    @model_validator(mode="after")
    def _ordered(self) -> "GradientZoneSpec":
        if self.last_span < self.first_span:
            raise ValueError(
                f"last_span {self.last_span} is before first_span {self.first_span}, "
                "expected last_span >= first_span"
            )
        return self


class GradientSpansSpec(StrictModel):
    """A gradient zone: the contact-wire gradient of each of consecutive spans (source 003).

    Table 4.3 of source 003 (§4.3) defines half a gradient zone span by span: the span
    gradients −0.5, −1, −1, −1, −1, −1, −1, −0.5 ‰ and 0 ‰ in the bridge span. Here span
    ``first_span + k`` (spans counted from 1 in the tension length) has the gradient
    ``span_gradients_permille[k]`` (positive: the contact wire rises with chainage); spans outside
    every zone have none. The contact-wire height at each support is the first support's
    height plus ``g/1000 × length`` of every span before it; the gradient change between two
    consecutive spans is the difference of their gradients (a span outside a zone counts 0).

    The system height changes with the contact wire: in each span of the zone by
    ``system_height_change_ratio`` times the contact wire's height change. With 1, the default,
    the droppers of a span shorten by the contact wire's height reduction, the reduction of the
    span's own gradient at the dropper's position plus those of the spans before it: eq. (4.3)
    of source 003 (``l_i = FF55_i + h_r[Σ_{k<j} g_k + g_j p_i/L_j]``, Figure 4.4 (b), (c)), so
    the messenger comes down by twice the contact wire's reduction. With 0 the messenger keeps
    its height above the contact wire (the droppers keep the lengths of the regular span).
    """

    first_span: Annotated[int, Field(ge=1)]
    """The zone's first span, counted from 1 in the tension length."""
    span_gradients_permille: Annotated[list[GradientPermille], Field(min_length=1)]
    """Gradient of each span of the zone, in chainage order [‰] (Table 4.3 "Span gradient")."""
    system_height_change_ratio: NonNegativeFloat = 1.0
    """System-height change per contact-wire height change in the zone's spans [-]: 1 is
    eq. (4.3) of source 003 (the droppers shorten by the contact wire's reduction), 0 keeps
    the system height."""
    label: str | None = None
    """Name of the zone (e.g. "GZ west of the bridge")."""

    @property
    def last_span(self) -> int:
        """The zone's last span, counted from 1."""
        return self.first_span + len(self.span_gradients_permille) - 1


class TensionLengthLayoutSpec(StrictModel):
    """Compact description of one tension length; ``model/layout.py`` generates its supports.

    Supports at ``start_x_m`` and after each span, contact wire at ``contact_wire_height_m``
    (or following ``gradient`` or ``gradient_zones``), messenger ``encumbrance_m`` above it
    (less the system-height reduction of a gradient zone), stagger alternating
    ``+cw_stagger_m, −cw_stagger_m, …`` from the first support, and the dropper table
    ``droppers`` in every span (docs/scenarios.md "Generated tension lengths").
    """

    spans: RepeatedSpanSpec | None = None
    """Identical spans: ``{length_m, count}``."""
    span_lengths_m: Annotated[list[PositiveFloat], Field(min_length=1)] | None = None
    """Span lengths in chainage order [m] (instead of ``spans``)."""
    start_x_m: FiniteFloat = 0.0
    """Chainage of the first support [m]."""
    contact_wire_height_m: FiniteFloat = 0.0
    """Contact-wire height at the first support (and every support before a gradient) [m]."""
    gradient: GradientZoneSpec | None = None
    gradient_zones: list[GradientSpansSpec] | None = None
    """Gradient zones given span by span (Table 4.3 of source 003), in chainage order, not
    overlapping; instead of ``gradient``."""
    encumbrance_m: PositiveFloat
    """System height at the supports: messenger minus contact-wire height [m] (outside the
    gradient zones)."""
    cw_stagger_m: NonNegativeFloat | None = None
    """Contact-wire stagger, alternating ±value from support to support [m]."""
    droppers: str | None = None
    """Name of a table in ``catenary.dropper_tables`` used in every span; none: no droppers."""
    lift_start_m: Annotated[list[NonNegativeFloat], Field(max_length=20)] = []
    """Out of running at the start (an overlap): the contact wire and messenger raised by these
    heights at the first supports, the first entry at the first support (the anchor), e.g.
    ``[0.5, 0.2]`` [m] (docs/scenarios.md "Generated tension lengths")."""
    lift_end_m: Annotated[list[NonNegativeFloat], Field(max_length=20)] = []
    """Out of running at the end: raised by these heights at the last supports, the last entry
    at the last support (the anchor), e.g. ``[0.2, 0.5]`` [m]."""

    @model_validator(mode="after")
    def _one_span_form(self) -> "TensionLengthLayoutSpec":
        if (self.spans is None) == (self.span_lengths_m is None):
            raise ValueError("give exactly one of spans ({length_m, count}) and span_lengths_m")
        n = self.n_spans
        if len(self.lift_start_m) + len(self.lift_end_m) > n + 1:
            raise ValueError(
                f"lift_start_m and lift_end_m raise {len(self.lift_start_m)} + "
                f"{len(self.lift_end_m)} supports of {n + 1}, expected at most {n + 1} together"
            )
        if self.gradient is not None and self.gradient.last_span > n:
            raise ValueError(
                f"gradient.last_span is {self.gradient.last_span} for {n} spans, "
                f"expected at most {n}"
            )
        if self.gradient_zones is None:
            return self
        if self.gradient is not None:
            raise ValueError("give at most one of gradient and gradient_zones")
        before = 0
        for k, zone in enumerate(self.gradient_zones):
            if zone.last_span > n:
                raise ValueError(
                    f"gradient_zones[{k}] ends at span {zone.last_span} "
                    f"({len(zone.span_gradients_permille)} gradients from span "
                    f"{zone.first_span}) for {n} spans, expected at most {n}"
                )
            if zone.first_span <= before:
                raise ValueError(
                    f"gradient_zones[{k}] starts at span {zone.first_span}, expected after "
                    f"span {before} where the zone before it ends (zones in chainage order, "
                    "not overlapping)"
                )
            before = zone.last_span
        return self

    @property
    def n_spans(self) -> int:
        """Number of spans as written."""
        return self.spans.count if self.spans is not None else len(self.span_lengths_m)

    @property
    def span_list_m(self) -> list[float]:
        """The span lengths as written, one entry a span [m]."""
        if self.spans is not None:
            return [self.spans.length_m] * self.spans.count
        return list(self.span_lengths_m)
