"""The lateral contact point of a run in ``report.html`` (``scenario.track``, the staggers).

A plot of the contact point's position across the pantograph head along the line, one line a
tension length, with the head's working half-width, and a short table of its range and of the
stagger design rules (sweep, radial force at the supports; :mod:`ocl_sim.assess.lateral`,
docs/realistic_lines.md "Track geometry and the lateral contact point").
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ocl_sim.assess.lateral import LateralProfile, lateral_profile
from ocl_sim.report.plots import figure_svg, plt
from ocl_sim.spec.scenario import Scenario
from ocl_sim.standards.stagger import stagger_rules

__all__ = ["lateral_section", "lateral_svg"]


def lateral_svg(p: LateralProfile) -> str:
    """Contact point across the head along the line [m] as an inline SVG."""
    fig, ax = plt.subplots(figsize=(7.0, 2.8))
    for t in p.tension_lengths:
        ax.plot(t.x_m, t.contact_offset_m, lw=1.0, label=f"{t.name}: on the head")
    shift = np.concatenate([t.head_shift_m for t in p.tension_lengths])
    if np.any(shift != 0.0):
        x = np.concatenate([t.x_m for t in p.tension_lengths])
        order = np.argsort(x, kind="stable")
        ax.plot(x[order], shift[order], "--", color="0.4", lw=0.8, label="head shift (cant)")
    if p.working_half_width_m is not None:
        for sign in (1.0, -1.0):
            ax.axhline(sign * p.working_half_width_m, color="#c00000", lw=1.0)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel("chainage [m]")
    ax.set_ylabel("lateral position [m]\n(+ left)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    return figure_svg(fig)


def lateral_section(scenario: Scenario) -> dict[str, Any] | None:
    """What the report shows of the lateral contact point, or None where not computed.

    Returns
    -------
    dict or None
        ``range_m`` (min, max), ``half_width_m`` (or None), ``max_force_N``, ``min_force_N``
        (magnitudes over the supports), ``worst_low_sweep_pct``, the sourced ``rules`` and
        ``plot`` (inline SVG).
    """
    p = lateral_profile(scenario)
    if p is None:
        return None
    f = np.abs(np.concatenate([t.lateral_force_N for t in p.tension_lengths]))
    low = np.concatenate([t.low_sweep_pct for t in p.tension_lengths])
    return {
        "range_m": p.range_m,
        "half_width_m": p.working_half_width_m,
        "min_force_N": float(np.nanmin(f)) if np.isfinite(f).any() else None,
        "max_force_N": float(np.nanmax(f)) if np.isfinite(f).any() else None,
        "worst_low_sweep_pct": float(np.nanmax(low)) if np.isfinite(low).any() else None,
        "rules": stagger_rules(),
        "plot": lateral_svg(p),
    }
