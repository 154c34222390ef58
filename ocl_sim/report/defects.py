"""The geometric defects of a run in ``report.html`` (``catenary.defects``).

A table of the drawn values per quantity (count, tolerance, smallest and largest deviation)
with the seed and the distribution, and a plot of the contact-wire height deviations along the
line: the drawn deviation at each support and the resulting change of the design height at
each dropper (:class:`ocl_sim.model.defects.Defects`; docs/realistic_lines.md).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ocl_sim.model.defects import Defects
from ocl_sim.report.plots import figure_svg, plt

__all__ = ["defects_section", "defects_svg"]

_LABELS = {
    ("cw_height", "support"): "contact-wire height at the supports",
    ("cw_height", "dropper"): "design contact-wire height at the droppers (own deviation)",
    ("dropper_length", "dropper"): "dropper length",
    ("cw_stagger", "support"): "contact-wire stagger at the supports",
}


def defects_svg(defects: Defects) -> str:
    """Contact-wire height deviations along the line [mm] as an inline SVG."""
    fig, ax = plt.subplots(figsize=(7.0, 2.8))
    x = defects.dropper_x_m
    change = defects.dropper_cw_height_change_mm
    if np.isfinite(change).any():
        order = np.argsort(x, kind="stable")
        ax.plot(
            x[order], change[order], ".", color="#c55a11", ms=3, label="design height at droppers"
        )
    sup = [r for r in defects.rows if r.quantity == "cw_height" and r.element == "support"]
    if sup:
        ax.plot(
            [r.x_m for r in sup],
            [r.deviation_mm for r in sup],
            "o",
            color="#1f4e79",
            ms=4,
            label="height at supports",
        )
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("chainage [m]")
    ax.set_ylabel("height deviation [mm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    return figure_svg(fig)


def defects_section(model: Any) -> dict[str, Any] | None:
    """What the report shows of the model's defects, or None for a line without them.

    Returns
    -------
    dict or None
        ``form_finding``, ``seed``, ``distribution``, ``rows`` (label, count, tolerance
        range, min, max [mm], applied count) and ``plot`` (inline SVG, None where no height
        was drawn).
    """
    defects: Defects | None = getattr(model, "defects", None)
    if defects is None:
        return None
    rows = []
    for (quantity, element), label in _LABELS.items():
        sel = [r for r in defects.rows if r.quantity == quantity and r.element == element]
        if not sel:
            continue
        dev = [r.deviation_mm for r in sel]
        tol = [r.tolerance_mm for r in sel]
        rows.append(
            {
                "label": label,
                "count": len(sel),
                "applied": sum(r.applied for r in sel),
                "tolerance_mm": (min(tol), max(tol)),
                "min_mm": min(dev),
                "max_mm": max(dev),
            }
        )
    heights = any(r.quantity == "cw_height" for r in defects.rows)
    return {
        "form_finding": model.form_finding,
        "seed": defects.seed,
        "distribution": defects.distribution,
        "rows": rows,
        "plot": defects_svg(defects) if heights else None,
    }
