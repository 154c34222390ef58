"""Generated tension lengths: a compact ``layout`` expanded into its supports and spans.

A tension length may be described by a few numbers (``catenary.tension_lengths[].layout``,
:class:`~ocl_sim.spec.catenary.TensionLengthLayoutSpec`, docs/scenarios.md "Generated tension
lengths") instead of support by support (Tables B.5–B.10 style). The spec only describes it; this
module writes it out as the same supports and spans a user would type, so that every later stage
(the plausibility rules, the compilation of :mod:`ocl_sim.model.compile`, ``ocl show``) sees one
form only:

* supports at ``start_x_m`` and after each span (chainages the running sum of the span lengths);
* contact wire at ``contact_wire_height_m``; inside a gradient zone each span changes it by
  ``permille/1000 × span length`` (a linear gradient, no transition spans); messenger
  ``encumbrance_m`` above the contact wire at every support;
* contact-wire stagger alternating ``+s, −s, …`` from the first support, as on a uniform line
  (:func:`ocl_sim.model.geometry.uniform_tension_length`, Table A.1);
* the named dropper table in every span.
"""

from __future__ import annotations

from ocl_sim.spec.catenary import (
    CatenarySpec,
    SpanSpec,
    SupportSpec,
    TensionLengthLayoutSpec,
    TensionLengthSpec,
)
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "expand_catenary",
    "expand_layouts",
    "expand_tension_length",
    "layout_cw_heights_m",
]


def layout_cw_heights_m(layout: TensionLengthLayoutSpec) -> list[float]:
    """Contact-wire height at each support of a generated tension length [m].

    Parameters
    ----------
    layout
        The compact description.

    Returns
    -------
    list of float
        One height a support: ``contact_wire_height_m`` at the first, then each span of the
        gradient zone adds ``permille/1000 × length_m`` (spans outside the zone add nothing).
    """
    heights = [float(layout.contact_wire_height_m)]
    g = layout.gradient
    for number, length in enumerate(layout.span_list_m, start=1):
        rise = 0.0
        if g is not None and g.first_span <= number <= g.last_span:
            rise = g.permille / 1000.0 * length
        heights.append(heights[-1] + rise)
    return heights


def expand_tension_length(tl: TensionLengthSpec) -> TensionLengthSpec:
    """The tension length with its ``layout`` written out as supports and spans.

    Parameters
    ----------
    tl
        A tension length; one already written out is returned unchanged.

    Returns
    -------
    TensionLengthSpec
        The same tension length, ``supports`` and ``spans`` given, ``layout`` None.
    """
    layout = tl.layout
    if layout is None:
        return tl
    lengths = layout.span_list_m
    stagger = layout.cw_stagger_m
    x = [float(layout.start_x_m)]
    for length in lengths:
        x.append(x[-1] + length)
    supports = [
        SupportSpec(
            x_m=xi,
            cw_height_m=h,
            mw_height_m=h + layout.encumbrance_m,
            cw_stagger_m=None if stagger is None else stagger * (1 - 2 * (i % 2)),
        )
        for i, (xi, h) in enumerate(zip(x, layout_cw_heights_m(layout), strict=True))
    ]
    spans = [SpanSpec(length_m=length, droppers=layout.droppers) for length in lengths]
    return tl.model_copy(update={"supports": supports, "spans": spans, "layout": None})


def expand_catenary(cat: CatenarySpec) -> CatenarySpec:
    """The catenary with every generated tension length written out (others unchanged)."""
    if not cat.tension_lengths or all(tl.layout is None for tl in cat.tension_lengths):
        return cat
    tls = [expand_tension_length(tl) for tl in cat.tension_lengths]
    return cat.model_copy(update={"tension_lengths": tls})


def expand_layouts(scenario: Scenario) -> Scenario:
    """The scenario with its generated tension lengths written out (:func:`expand_catenary`).

    Parameters
    ----------
    scenario
        A scenario that has passed the schema and the cross-field rules.

    Returns
    -------
    Scenario
        The same object when no tension length has a ``layout``.
    """
    if scenario.catenary is None:
        return scenario  # a rigid rail: its supports are generated when it is compiled
    cat = expand_catenary(scenario.catenary)
    if cat is scenario.catenary:
        return scenario
    return scenario.model_copy(update={"catenary": cat})
