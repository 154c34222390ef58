"""Contact-wire gradients of the running wire against the sourced limits for the speed.

Source 003 §4.3 (citing Furrer+Frey 2014) limits, at 225 km/h, the contact-wire gradient of a
span to 1 ‰ and the change of the gradient between consecutive spans to 0.5 ‰
(``ocl_sim/standards/contact_wire_gradients.yaml``, :mod:`ocl_sim.standards.gradients`). These
are design guidelines that a designer may deliberately exceed (a tight bridge, a study of their
effect), so exceeding them is an advisory of the run, not an input error; a gradient that no
design would have (steeper than 1:100) is already refused by the spec as a slip of units
(:data:`ocl_sim.spec.layout.GRADIENT_MAX_PERMILLE`). docs/realistic_lines.md "Gradient zones".

The gradient of a span is ``(h_{i+1} − h_i)/L`` of the contact-wire heights at its supports
(the design heights between them are this chord less the pre-sag, which the gradient limit
does not concern: source 003 gives "CW height" at the supports, Table 4.3). Only spans of the
wire in running count: a span whose chord in mid-span lies above another tension length's
contact wire there (the end of an overlap, rising to its anchor) is out of running and not
checked; and only spans that reach into the analysis section, where the line is assessed (the
end spans of a model line rise to anchors whose overlap partners are not modelled, e.g. the
17 ‰ of Annex B.1's first span). The gradient change is between consecutive spans of one
tension length, both in running.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ocl_sim.spec.scenario import Scenario
from ocl_sim.standards.gradients import gradient_limits

__all__ = [
    "ROUNDOFF_PERMILLE",
    "SAME_HEIGHT_M",
    "RunningSpan",
    "gradient_advisories",
    "running_spans",
    "section_m",
]

#: Two contact wires closer than this in mid-span are at the same height [m] (heights are given
#: to the mm; an overlap span holds both wires in running at one height).
SAME_HEIGHT_M = 1e-3

#: A gradient or change within this of a limit is at the limit [‰]: far above the round-off of
#: a gradient from two heights of a few metres in doubles (1e-15 m over a span of ≥ 1 m, 1e-12 ‰),
#: far below the 0.1 ‰ to which the limits are stated (Table 4.3's 0.5 ‰ changes are at it).
ROUNDOFF_PERMILLE = 1e-6


@dataclass(frozen=True)
class RunningSpan:
    """A span of a contact wire in running.

    Attributes
    ----------
    tension_length
        Name of its tension length.
    span
        Number of the span in its tension length, from 1.
    gradient_permille
        ``1000 (h_{i+1} − h_i)/L`` of its supports' contact-wire heights [‰].
    change_permille
        Gradient minus that of the span before it, where that span is in running too; else None.
    """

    tension_length: str
    span: int
    gradient_permille: float
    change_permille: float | None


def _chords(sc: Scenario) -> list[tuple[str, list[tuple[float, float, float, float]]]]:
    """Per tension length, each span's ``(x0, x1, h0, h1)`` of its contact-wire supports."""
    out = []
    for tl in sc.catenary.tension_lengths or ():
        sup = tl.supports
        spans = [
            (a.x_m, b.x_m, a.cw_height_m, b.cw_height_m) for a, b in zip(sup, sup[1:], strict=False)
        ]
        out.append((tl.name, spans))
    return out


def _lowest_other_m(chords, own: int, x_m: float) -> float:
    """Lowest contact-wire chord at ``x_m`` of the tension lengths other than ``own`` [m]."""
    low = float("inf")
    for k, (_, spans) in enumerate(chords):
        if k == own:
            continue
        for x0, x1, h0, h1 in spans:
            if x0 <= x_m <= x1:
                low = min(low, h0 + (h1 - h0) * (x_m - x0) / (x1 - x0))
    return low


def section_m(sc: Scenario) -> tuple[float, float]:
    """Chainage of the analysis section from the written-out supports [m].

    As :func:`ocl_sim.run.geometry.analysis_section_m` (a stage above this one) computes it from
    the model: ``chainage`` as given, ``supports`` the named supports, ``middle_spans`` the
    middle spans of the distinct support chainages; the whole line where a reference does not
    resolve (the run then refuses it).
    """
    sec = sc.analysis.section
    tls = sc.catenary.tension_lengths
    xs = np.unique(np.round([s.x_m for tl in tls for s in tl.supports], 6))
    whole = (float(xs[0]), float(xs[-1]))
    if sec.kind == "chainage":
        return float(sec.start_m), float(sec.end_m)
    if sec.kind == "supports":
        by_name = {tl.name: tl.supports for tl in tls}
        ends = []
        for ref in (sec.start, sec.end):
            sup = by_name.get(ref.tension_length)
            if sup is None or not 1 <= ref.support <= len(sup):
                return whole
            ends.append(float(sup[ref.support - 1].x_m))
        return ends[0], ends[1]
    n = xs.size - 1
    if sec.n_spans > n:
        return whole
    first = (n - sec.n_spans) // 2
    return float(xs[first]), float(xs[first + sec.n_spans])


def running_spans(sc: Scenario) -> list[RunningSpan]:
    """The spans of the contact wires in running, with their gradients and gradient changes.

    Parameters
    ----------
    sc
        A scenario with its tension lengths written out (:func:`ocl_sim.model.layout.
        expand_layouts`; a uniform line has no gradient, a rigid rail none to check).

    Returns
    -------
    list of RunningSpan
        The spans in running that reach into the analysis section (:func:`section_m`), in the
        order of the tension lengths and their spans.
    """
    if sc.catenary is None or not sc.catenary.tension_lengths:
        return []
    chords = _chords(sc)
    lo, hi = section_m(sc)
    out = []
    for k, (name, spans) in enumerate(chords):
        before = None
        for number, (x0, x1, h0, h1) in enumerate(spans, start=1):
            mid = 0.5 * (x0 + x1)
            outside = x1 <= lo or x0 >= hi
            if outside or 0.5 * (h0 + h1) > _lowest_other_m(chords, k, mid) + SAME_HEIGHT_M:
                before = None
                continue
            g = 1000.0 * (h1 - h0) / (x1 - x0)
            change = None if before is None else g - before
            out.append(RunningSpan(name, number, g, change))
            before = g
    return out


def gradient_advisories(sc: Scenario) -> tuple[str, ...]:
    """Gradients or gradient changes of the running contact wire above the limits for the speed.

    Derivation: none; the limits are source 003's design guidelines at the sourced speeds
    (:func:`ocl_sim.standards.gradients.gradient_limits`). At a speed outside the sourced range
    a line with a gradient gets one line saying it is not checked.

    Parameters
    ----------
    sc
        The scenario, tension lengths written out.

    Returns
    -------
    tuple of str
        At most one line: the steepest span and the largest change against their limits, or
        the note that the gradients are not checked; empty for a line within the limits or
        without a gradient.
    """
    spans = running_spans(sc)
    steep = max(spans, key=lambda s: abs(s.gradient_permille), default=None)
    if steep is None or abs(steep.gradient_permille) <= ROUNDOFF_PERMILLE:
        return ()  # no gradient in running (a flat line, round-off of equal heights)
    changes = [s for s in spans if s.change_permille is not None]
    jump = max(changes, key=lambda s: abs(s.change_permille), default=None)
    limits = gradient_limits()
    speed = float(sc.operation.speed_kmh)
    limit = limits.at(speed)
    g_text = (
        f"{steep.gradient_permille:+.3g} permille in tension length {steep.tension_length} "
        f"span {steep.span}"
    )
    c_text = (
        "no change"
        if jump is None
        else f"{jump.change_permille:+.3g} permille into tension length {jump.tension_length} "
        f"span {jump.span}"
    )
    if limit is None:
        lo, hi = limits.speed_range_kmh
        sourced = f"{lo:g} km/h" if lo == hi else f"{lo:g}-{hi:g} km/h"
        return (
            f"contact-wire gradients not checked at {speed:g} km/h: the sourced limits cover "
            f"only {sourced} ({limits.citation}); steepest gradient {g_text}, largest gradient "
            f"change {c_text}",
        )
    over = []
    if abs(steep.gradient_permille) > limit.max_gradient_permille + ROUNDOFF_PERMILLE:
        over.append(f"gradient {g_text} exceeds {limit.max_gradient_permille:g} permille")
    if jump is not None and abs(jump.change_permille) > (
        limit.max_gradient_change_permille + ROUNDOFF_PERMILLE
    ):
        over.append(
            f"gradient change {c_text} exceeds {limit.max_gradient_change_permille:g} permille"
        )
    if not over:
        return ()
    return (
        f"contact wire steeper than the design guideline for {speed:g} km/h: "
        + "; ".join(over)
        + f" ({limits.citation}); the pantograph may lose contact where the gradient changes. "
        "Check the gradient zones (docs/realistic_lines.md)",
    )
