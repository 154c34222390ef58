"""Generated tension lengths: a compact ``layout`` expanded into its supports and spans.

A tension length may be described by a few numbers (``catenary.tension_lengths[].layout``,
:class:`~ocl_sim.spec.catenary.TensionLengthLayoutSpec`, docs/scenarios.md "Generated tension
lengths") instead of support by support (Tables B.5–B.10 style). The spec only describes it; this
module writes it out as the same supports and spans a user would type, so that every later stage
(the plausibility rules, the compilation of :mod:`ocl_sim.model.compile`, ``ocl show``) sees one
form only:

* supports at ``start_x_m`` and after each span (chainages the running sum of the span lengths);
* contact wire at ``contact_wire_height_m``; inside a gradient zone each span changes it by
  ``g/1000 × span length``, ``g`` its gradient in ‰ (the simple ``gradient``: one ``g`` for
  every span of the zone; ``gradient_zones``: one ``g`` a span, Table 4.3 of source 003);
  messenger ``encumbrance_m`` above the contact wire, the system height changed in a
  ``gradient_zones`` zone by ``system_height_change_ratio`` times the contact wire's change
  (eq. (4.3) of source 003: with 1, the droppers shorten by the contact wire's reduction);
  between the supports the design contact-wire height is the chord less the pre-sag
  (:func:`ocl_sim.model.geometry.expand_span`), so the gradient reaches the droppers linearly;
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
    "layout_heights_m",
    "layout_span_gradients",
]


def layout_span_gradients(layout: TensionLengthLayoutSpec) -> list[tuple[float, float]]:
    """Contact-wire gradient and system-height change ratio of each span of a layout.

    Parameters
    ----------
    layout
        The compact description.

    Returns
    -------
    list of (float, float)
        One ``(gradient_permille, system_height_change_ratio)`` a span: the span's entry of
        its ``gradient_zones`` zone and that zone's ratio (source 003 §4.3, Table 4.3,
        eq. (4.3)); for the simple ``gradient`` form its ``permille`` with ratio 0 (the system
        height kept); ``(0, 0)`` outside every zone.
    """
    out = [(0.0, 0.0)] * layout.n_spans
    g = layout.gradient
    if g is not None:
        for number in range(g.first_span, g.last_span + 1):
            out[number - 1] = (float(g.permille), 0.0)
    for zone in layout.gradient_zones or ():
        ratio = float(zone.system_height_change_ratio)
        for k, permille in enumerate(zone.span_gradients_permille):
            out[zone.first_span - 1 + k] = (float(permille), ratio)
    return out


def layout_heights_m(layout: TensionLengthLayoutSpec) -> list[tuple[float, float]]:
    """Contact-wire and messenger height at each support of a generated tension length [m].

    Parameters
    ----------
    layout
        The compact description.

    Returns
    -------
    list of (float, float)
        One ``(cw_height_m, mw_height_m)`` a support. The contact wire starts at
        ``contact_wire_height_m`` and each span changes it by ``Δ = g/1000 × length_m``
        (:func:`layout_span_gradients`; 0 outside the gradient zones); the system height starts
        at ``encumbrance_m`` and each span changes it by ``ratio × Δ`` (eq. (4.3) of source 003
        with ratio 1: a dropper shortens by the contact wire's reduction at its position). The
        ends out of running (``lift_start_m``, ``lift_end_m``: an overlap) raise both wires of
        their supports by the given heights, the system height kept.
    """
    cw = float(layout.contact_wire_height_m)
    sh = float(layout.encumbrance_m)
    out = [(cw, cw + sh)]
    grads = layout_span_gradients(layout)
    for length, (permille, ratio) in zip(layout.span_list_m, grads, strict=True):
        change = permille / 1000.0 * length
        cw += change
        sh += ratio * change
        out.append((cw, cw + sh))
    n = len(out)
    lift = [0.0] * n
    for k, h in enumerate(layout.lift_start_m):
        lift[k] += float(h)
    for k, h in enumerate(layout.lift_end_m):
        lift[n - len(layout.lift_end_m) + k] += float(h)
    return [(c + d, m + d) for (c, m), d in zip(out, lift, strict=True)]


def layout_cw_heights_m(layout: TensionLengthLayoutSpec) -> list[float]:
    """Contact-wire height at each support of a generated tension length [m].

    Parameters
    ----------
    layout
        The compact description.

    Returns
    -------
    list of float
        One height a support: ``contact_wire_height_m`` at the first, then each span of a
        gradient zone adds ``g/1000 × length_m`` (spans outside the zones add nothing;
        :func:`layout_heights_m`).
    """
    return [cw for cw, _ in layout_heights_m(layout)]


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
            cw_height_m=cw,
            mw_height_m=mw,
            cw_stagger_m=None if stagger is None else stagger * (1 - 2 * (i % 2)),
        )
        for i, (xi, (cw, mw)) in enumerate(zip(x, layout_heights_m(layout), strict=True))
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
