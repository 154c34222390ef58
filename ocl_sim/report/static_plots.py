"""Plots of the design outputs on ``static.html``: the contact-wire height at rest and the
elasticity along the analysis section with its span boundaries (docs/static.md §10).

Inline SVG strings (matplotlib, Agg backend), as :mod:`ocl_sim.report.plots`.
"""

from __future__ import annotations

import matplotlib

from ocl_sim.report.plots import axis_marks, figure_svg

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = [
    "rest_height_figure",
    "rest_height_svg",
    "section_elasticity_figure",
    "section_elasticity_svg",
]

_WIRE_COLOURS = ("#1f4e79", "#c55a11")
_SECTION_COLOUR = "#fff2cc"


def rest_height_figure(rest_height: dict, droppers: list[dict], section_m=None):
    """The figure of :func:`rest_height_svg` (open; the tests read its axes)."""
    fig, ax = plt.subplots(figsize=(7.2, 3.2))
    if section_m is not None:
        ax.axvspan(section_m[0], section_m[1], color=_SECTION_COLOUR, zorder=0, lw=0)
    labelled: set[int] = set()
    for w in rest_height.get("wires", []):
        cw = int(w["cw"])
        ax.plot(
            w["x_m"],
            w["height_m"],
            color=_WIRE_COLOURS[(cw - 1) % 2],
            lw=1.1,
            label=None if cw in labelled else f"contact wire {cw}",
        )
        labelled.add(cw)
    axis_marks(
        ax,
        [d["x_m"] for d in droppers],
        "|",
        in_view=False,
        color="#404040",
        ms=6,
        clip_on=False,
        label="droppers",
    )
    ax.set_xlabel("chainage [m]")
    ax.set_ylabel("contact-wire height at rest [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=3)
    fig.tight_layout()
    return fig


def rest_height_svg(rest_height: dict, droppers: list[dict], section_m=None) -> str:
    """Contact-wire height at rest along the line, each contact wire on its own, the dropper
    positions marked on the axis and the analysis section shaded.

    Parameters
    ----------
    rest_height
        ``static.json``'s ``rest_height`` (its ``wires``: ``cw``, ``x_m``, ``height_m``).
    droppers
        ``static.json``'s ``droppers`` (their ``x_m``).
    section_m
        ``(start_m, end_m)`` of the analysis section, or ``None``.
    """
    return figure_svg(rest_height_figure(rest_height, droppers, section_m))


def section_elasticity_figure(elasticity: dict, spans: list[dict]):
    """The figure of :func:`section_elasticity_svg` (open; the tests read its axes)."""
    fig, ax = plt.subplots(figsize=(7.2, 3.2))
    ax.plot(elasticity["x_m"], elasticity["elasticity_mm_N"], color="#1f4e79", lw=1.3)
    bounds = sorted({s["x_start_m"] for s in spans} | {s["x_end_m"] for s in spans})
    for x in bounds:
        ax.axvline(x, color="#808080", lw=0.7, ls=":", zorder=1)
    for s in spans:
        ax.hlines(
            [s["elasticity_max_mm_N"], s["elasticity_min_mm_N"]],
            s["x_start_m"],
            s["x_end_m"],
            colors="#c55a11",
            lw=0.8,
            linestyles="--",
        )
    ax.plot([], [], color="#1f4e79", lw=1.3, label="elasticity")
    ax.plot([], [], color="#c55a11", lw=0.8, ls="--", label="maximum and minimum of the span")
    ax.plot([], [], color="#808080", lw=0.7, ls=":", label="supports (span boundaries)")
    ax.set_xlabel("chainage [m]")
    ax.set_ylabel("elasticity [mm/N]")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=3)
    fig.tight_layout()
    return fig


def section_elasticity_svg(elasticity: dict, spans: list[dict]) -> str:
    """Elasticity along the analysis section, the span boundaries dotted and each span's
    largest and smallest value dashed.

    Parameters
    ----------
    elasticity
        ``static.json``'s ``elasticity`` (``x_m``, ``elasticity_mm_N``).
    spans
        ``static.json``'s ``spans``.
    """
    return figure_svg(section_elasticity_figure(elasticity, spans))
