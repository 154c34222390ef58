"""The lateral contact-point check of a scenario: stagger, track curves and cant.

Computed from the geometry alone (the supports' chainages and staggers, the track of
``scenario.track``), never from the dynamics: the contact point's position across the head along
the line (:mod:`ocl_sim.model.lateral`), its range against the head's working half-width, and
the stagger design rules of source 003 §4.2 (sweep, radial force at the supports;
:mod:`ocl_sim.standards.stagger`). The findings are run advisories (``summary.json``
``run.advisories``, the report). docs/realistic_lines.md "Track geometry and the lateral contact
point".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ocl_sim.model.compile import catenary_layouts
from ocl_sim.model.defects import apply_defects
from ocl_sim.model.lateral import (
    head_shift_m,
    lateral_forces_N,
    low_sweep_pct,
    track_alignment,
    wire_offset_m,
)
from ocl_sim.spec.scenario import Scenario
from ocl_sim.standards.stagger import stagger_rules

__all__ = ["LateralProfile", "TensionLengthLateral", "lateral_advisories", "lateral_profile"]

#: Sampling step of the contact point along a span [m]: the range's sampling error is at most
#: ``κ h²/8`` (0.03 mm at R = 1000 m), the share of low sweep's ``h/L`` per crossing.
SAMPLE_STEP_M = 0.25

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class TensionLengthLateral:
    """The lateral geometry of one tension length's contact wire.

    Attributes
    ----------
    name
        Tension length.
    x_m, wire_offset_m, head_shift_m, contact_offset_m
        Chainage samples; the wire's offset from the track centre line, the head's shift by the
        cant, and the contact point on the head (``wire − shift``; ``wire`` where the stagger is
        measured from the head's centre, ``track.stagger_reference: track_plane``) [m],
        positive to the left.
    support_x_m, lateral_force_N
        Supports and the radial force at each (``nan`` at the anchors) [N].
    low_sweep_pct
        Share of each span's length with a sweep below the sourced minimum [%].
    """

    name: str
    x_m: FloatArray
    wire_offset_m: FloatArray
    head_shift_m: FloatArray
    contact_offset_m: FloatArray
    support_x_m: FloatArray
    lateral_force_N: FloatArray
    low_sweep_pct: FloatArray


@dataclass(frozen=True)
class LateralProfile:
    """The lateral contact point along the line.

    Attributes
    ----------
    tension_lengths
        One record a tension length whose supports give a stagger.
    working_half_width_m
        The head's working half-width (``track.head``); None: not checked.
    """

    tension_lengths: tuple[TensionLengthLateral, ...]
    working_half_width_m: float | None

    @property
    def range_m(self) -> tuple[float, float]:
        """Smallest and largest contact-point offset on the head over the line [m]."""
        values = np.concatenate([t.contact_offset_m for t in self.tension_lengths])
        return float(np.nanmin(values)), float(np.nanmax(values))


def lateral_profile(sc: Scenario) -> LateralProfile | None:
    """The contact point's lateral position along the line, or None where not computable.

    None without a ``track`` block (the check is asked for by giving the track, a straight one
    included), for a rigid rail, or where no span has both its supports' staggers.
    """
    cat = sc.catenary
    if cat is None or sc.track is None:
        return None
    layouts = catenary_layouts(cat)
    if cat.defects is not None:  # the drawn stagger deviations are part of the geometry
        layouts, _ = apply_defects(layouts, cat.defects, cat.form_finding)
    al = track_alignment(sc.track)
    head = sc.track.head
    h = head.height_above_rail_m if head is not None else None
    from_head = sc.track.stagger_reference == "track_plane"
    rules = stagger_rules()
    out = []
    for tl in layouts:
        x = np.array([s.x_m for s in tl.supports])
        b = np.array([math.nan if s.cw_stagger_m is None else s.cw_stagger_m for s in tl.supports])
        if np.isnan(b).all():
            continue
        n = np.maximum(np.ceil(np.diff(x) / SAMPLE_STEP_M).astype(int), 1)
        s = np.concatenate(
            [np.linspace(a, c, k, endpoint=False) for a, c, k in zip(x[:-1], x[1:], n, strict=True)]
            + [x[-1:]]
        )
        e = wire_offset_m(al, x, b, s)
        if np.isnan(e).all():
            continue  # no span with both staggers given
        shift = head_shift_m(al, h, s) if h is not None else np.zeros_like(s)
        on_head = e if from_head else e - shift
        out.append(
            TensionLengthLateral(
                name=tl.name,
                x_m=s,
                wire_offset_m=e,
                head_shift_m=shift,
                contact_offset_m=on_head,
                support_x_m=x,
                lateral_force_N=lateral_forces_N(al, x, b, cat.wires.contact.tension_N),
                low_sweep_pct=low_sweep_pct(al, x, b, rules.min_sweep_mm_m, SAMPLE_STEP_M),
            )
        )
    if not out:
        return None
    return LateralProfile(
        tension_lengths=tuple(out),
        working_half_width_m=head.working_half_width_m if head is not None else None,
    )


def lateral_advisories(sc: Scenario) -> tuple[str, ...]:
    """Advisories of the lateral check: contact point beyond the working half-width, a span
    with too little sweep, a radial force at a support outside the sourced range (informative
    design rules, source 003 §4.2)."""
    p = lateral_profile(sc)
    if p is None:
        return ()
    rules = stagger_rules()
    notes: list[str] = []
    lo, hi = p.range_m
    w = p.working_half_width_m
    if w is not None and max(-lo, hi) > w:
        t, i = max(
            ((t, int(np.nanargmax(np.abs(t.contact_offset_m)))) for t in p.tension_lengths),
            key=lambda ti: abs(ti[0].contact_offset_m[ti[1]]),
        )
        notes.append(
            f"lateral contact point beyond the head's working half-width: {lo:+.3f} to "
            f"{hi:+.3f} m across the head (stagger, curve versine and cant shift), largest "
            f"{t.contact_offset_m[i]:+.3f} m at {t.x_m[i]:.1f} m on tension length {t.name!r}, "
            f"limit ±{w:g} m (track.head.working_half_width_m)"
        )
    for t in p.tension_lengths:
        bad = np.flatnonzero(t.low_sweep_pct > rules.max_low_sweep_span_pct)
        if bad.size:
            notes.append(
                f"tension length {t.name!r}: {bad.size} span(s) with a sweep below "
                f"{rules.min_sweep_mm_m:g} mm/m over more than {rules.max_low_sweep_span_pct:g} % "
                f"of the span (worst {np.nanmax(t.low_sweep_pct):.0f} % in the span from "
                f"{t.support_x_m[bad[0]]:.1f} m); design rule of {rules.citation}"
            )
        f = np.abs(t.lateral_force_N)
        out_of = np.flatnonzero(
            np.isfinite(f) & ((f < rules.min_lateral_force_N) | (f > rules.max_lateral_force_N))
        )
        if out_of.size:
            j = out_of[0]
            notes.append(
                f"tension length {t.name!r}: radial force at {out_of.size} support(s) outside "
                f"{rules.min_lateral_force_N:g} N < |F| < {rules.max_lateral_force_N:g} N "
                f"(first {t.lateral_force_N[j]:+.0f} N at {t.support_x_m[j]:.1f} m); design rule "
                f"of {rules.citation}"
            )
    return tuple(notes)
