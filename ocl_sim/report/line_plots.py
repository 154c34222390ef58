"""The run report's plots along the line (docs/report.md): contact force with its limits,
contact-point height over the wire at rest, uplift per support, statistics per span.

Plain data in (dicts of lists and arrays, the limits of :mod:`ocl_sim.report.limits`), inline
SVG out (:func:`ocl_sim.report.plots.figure_svg`). Each limit line has an SVG id (matplotlib's
``gid``), so the report's tests can find it.
"""

from __future__ import annotations

import numpy as np

from ocl_sim.report.limits import ForceLimits
from ocl_sim.report.plots import (
    axis_marks,
    colour,
    figure_svg,
    finish,
    mark_supports,
    plt,
    shade_section,
    xlim_to_data,
)

__all__ = [
    "contact_force_svg",
    "contact_point_height_svg",
    "draw_force_limits",
    "span_statistics_svg",
    "support_uplift_svg",
]

_LIMIT = "#c00000"
_STAT = "#7f7f7f"


def draw_force_limits(
    ax, limits: ForceLimits, mean_N: float, std_N: float, tag: str, x_span: tuple[float, float]
) -> None:
    """Horizontal lines of one pantograph's force limits on ``ax``.

    The acceptance band of F_m (shaded between ``mean_lower_N`` and ``mean_upper_N``), the F_max
    limit (solid red; a reference range of F_max: both ends dotted) and F_m ± 3σ of the result
    (dashed grey). What is missing is not drawn. ``tag`` makes the SVG ids unique (``p1``).
    """
    lo, hi = limits.mean_lower_N, limits.mean_upper_N
    if lo is not None and hi is not None:
        ax.axhspan(lo, hi, color="#c6e0b4", alpha=0.6, lw=0, zorder=0.5, gid=f"fm-band-{tag}")
        ax.plot([], [], color="#c6e0b4", lw=6, label=f"F_m limits {lo:.4g}–{hi:.4g} N")
    elif lo is not None or hi is not None:
        v = lo if lo is not None else hi
        word = "≥" if lo is not None else "≤"
        ax.axhline(v, color="#548235", lw=1.0, ls="-.", gid=f"fm-band-{tag}")
        ax.plot([], [], color="#548235", ls="-.", label=f"F_m {word} {v:.4g} N")
    if limits.max_upper_N is not None and limits.max_lower_N is None:
        v = limits.max_upper_N
        ax.axhline(v, color=_LIMIT, lw=1.2, gid=f"fmax-limit-{tag}", label=f"F_max limit {v:.4g} N")
    elif limits.max_upper_N is not None:
        a, b = limits.max_lower_N, limits.max_upper_N
        for k, v in enumerate((a, b)):
            ax.axhline(
                v,
                color=_LIMIT,
                lw=1.0,
                ls=":",
                gid=f"fmax-limit-{tag}" if k else f"fmax-range-{tag}",
                label=f"F_max range {a:.4g}–{b:.4g} N" if k else None,
            )
    if np.isfinite(mean_N) and np.isfinite(std_N):
        for k, sign in enumerate((1.0, -1.0)):
            ax.axhline(
                mean_N + sign * 3.0 * std_N,
                color=_STAT,
                lw=0.9,
                ls="--",
                gid=f"fm-3sigma-{'upper' if k == 0 else 'lower'}-{tag}",
                label="F_m ± 3σ of the result" if k == 0 else None,
            )
    ax.set_xlim(*x_span)


def contact_force_svg(
    traces: list[dict],
    support_x_m,
    section_m: tuple[float, float],
    cutoff_Hz: float,
    overlaps_m: list[tuple[float, float]] = (),
) -> str:
    """Contact force against chainage, one panel per pantograph, with its limits.

    Parameters
    ----------
    traces
        One dict per pantograph: ``label``, ``x_m``, ``raw_N`` (unfiltered) and
        ``filtered_N`` (low-pass, at ``filtered_x_m`` if given, else at ``x_m``); optionally
        ``limits`` (:class:`~ocl_sim.report.limits.ForceLimits`), ``mean_N`` and ``std_N``
        (the result's F_m and σ: the lines F_m ± 3σ).
    support_x_m
        Chainages of the supports (dotted vertical lines).
    section_m
        The analysis section (shaded).
    cutoff_Hz
        Cut-off of the low-pass filter (legend).
    overlaps_m
        Overlaps of tension lengths, expansion joints of a rigid rail (hatched;
        :func:`~ocl_sim.model.model.contact_overlaps_m`).
    """
    n = max(len(traces), 1)
    fig, axes = plt.subplots(n, 1, figsize=(7.2, 2.6 * n + 0.6), squeeze=False, sharex=True)
    for i, (ax, tr) in enumerate(zip(axes[:, 0], traces, strict=False)):
        shade_section(ax, section_m)
        for k, (a, b) in enumerate(overlaps_m):
            ax.axvspan(
                a,
                b,
                facecolor="none",
                edgecolor="#c07000",
                hatch="////",
                lw=0,
                zorder=0,
                label="overlap / joint" if k == 0 else None,
            )
        ax.plot(tr["x_m"], tr["raw_N"], color="#b0b0b0", lw=0.4, label="unfiltered")
        ax.plot(
            tr.get("filtered_x_m", tr["x_m"]),
            tr["filtered_N"],
            color=colour(i),
            lw=0.8,
            label=f"low-pass {cutoff_Hz:g} Hz",
        )
        xlim_to_data(ax, traces)
        draw_force_limits(
            ax,
            tr.get("limits") or ForceLimits(),
            float(tr.get("mean_N", np.nan)),
            float(tr.get("std_N", np.nan)),
            f"p{i + 1}",
            ax.get_xlim(),
        )
        mark_supports(ax, support_x_m)
        ax.set_ylabel("contact force [N]")
        ax.set_title(tr["label"], fontsize=9, loc="left")
        ax.grid(alpha=0.3)
        lo, hi = ax.get_ylim()  # room above the data (and the limits) for the legend
        ax.set_ylim(lo, hi + 0.45 * (hi - lo))
        ax.legend(fontsize=6.5, loc="upper right", ncol=3)
    axes[-1, 0].set_xlabel(
        "chainage of the contact point [m] (shaded: analysis section, "
        + ("hatched: overlaps and joints, " if overlaps_m else "")
        + "▲ and dotted: supports)"
    )
    fig.tight_layout()
    return figure_svg(fig)


def contact_point_height_svg(
    traces: list[dict],
    support_x_m,
    section_m: tuple[float, float],
    dropper_x_m=(),
    rest: tuple | None = None,
) -> str:
    """Height of the contact point (low-pass) against chainage, per pantograph (9.4, 10.2),
    over the contact wire's height at rest, droppers marked.

    Parameters
    ----------
    traces
        One dict per pantograph: ``label``, ``x_m``, ``height_mm``.
    support_x_m
        Chainages of the supports (dotted vertical lines, ▲).
    section_m
        The analysis section (shaded).
    dropper_x_m
        Chainages of the droppers (| on the lower axis).
    rest
        ``(x_m, height_mm)`` of the contact wire at rest (static equilibrium), or None.
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.4))
    shade_section(ax, section_m)
    if rest is not None and len(rest[0]):
        ax.plot(
            rest[0],
            rest[1],
            color="#000000",
            lw=0.9,
            ls="--",
            label="contact wire at rest",
            gid="rest-height",
        )
    for i, tr in enumerate(traces):
        ax.plot(tr["x_m"], tr["height_mm"], color=colour(i), lw=0.8, label=tr["label"])
    xlim_to_data(ax, traces)
    axis_marks(
        ax,
        dropper_x_m,
        "|",
        y=0.02,
        color="#548235",
        ms=7,
        mew=1.0,
        label="droppers",
        gid="droppers",
        zorder=3,
    )
    mark_supports(ax, support_x_m)
    return finish(
        fig,
        ax,
        "chainage of the contact point [m] (shaded: analysis section, ▲: supports, |: droppers)",
        "height [mm]",
        below=True,
    )


def support_uplift_svg(uplifts: list[dict], clearance: tuple[float, str] | None = None) -> str:
    """Maximum uplift of the contact wire at each support of the section, per pantograph (9.3):
    grouped bars, one group per support in chainage order, the allowed uplift as a line.

    Parameters
    ----------
    uplifts
        One dict per pantograph: ``label`` and ``points``, a list of ``(name, x_m, uplift_mm)``
        (the same supports for every pantograph).
    clearance
        ``(allowed uplift [mm], clause)`` of the steady-arm check, or None.
    """
    supports = sorted({(x, name) for u in uplifts for name, x, _ in u["points"]})
    width = max(7.2, min(11.0, 0.45 * len(supports) + 2.0))
    fig, ax = plt.subplots(figsize=(width, 3.4))
    n = max(len(uplifts), 1)
    w = min(0.8 / n, 0.3)
    where = {key: k for k, key in enumerate(supports)}
    for i, u in enumerate(uplifts):
        pos = [where[(x, name)] + (i - (n - 1) / 2) * w for name, x, _ in u["points"]]
        ax.bar(pos, [v for *_, v in u["points"]], width=w, color=colour(i), label=u["label"])
    by_name = len(supports) <= 12
    ax.set_xticks(range(len(supports)))
    ax.set_xticklabels(
        [name if by_name else f"{x:.0f}" for x, name in supports],
        rotation=45 if by_name else 90,
        ha="right" if by_name else "center",
        fontsize=7,
    )
    if clearance is not None:
        v, clause = clearance
        ax.axhline(v, color=_LIMIT, lw=1.2, gid="uplift-clearance", label=f"allowed {v:.4g} mm")
    values = [v for u in uplifts for *_, v in u["points"]] + ([clearance[0]] if clearance else [])
    top = max(values, default=0.0)
    ax.set_ylim(0.0, 1.3 * top if top > 0 else 1.0)  # room for the legend above the bars
    xlabel = "support" if by_name else "chainage of the support [m]"
    return finish(fig, ax, xlabel, "max. uplift at support [mm]", "upper right")


def span_statistics_svg(spans: list[dict]) -> str:
    """F_m, F_m ± σ, F_max and F_min per span of the section, per pantograph (steps).

    Parameters
    ----------
    spans
        One dict per pantograph: ``label`` and ``rows``, a list of dicts ``x_start_m``,
        ``x_end_m``, ``mean_N``, ``std_N``, ``max_N``, ``min_N`` (None where not finite).
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.4))

    def steps(rows: list[dict], key) -> tuple[list[float], list[float]]:
        xs, ys = [], []
        for r in rows:
            v = key(r)
            v = np.nan if v is None else float(v)
            xs += [r["x_start_m"], r["x_end_m"]]
            ys += [v, v]
        return xs, ys

    for i, p in enumerate(spans):
        rows, c = p["rows"], colour(i)
        if not rows:
            continue
        x, y = steps(rows, lambda r: r["mean_N"])
        ax.plot(x, y, color=c, lw=1.6, label=f"{p['label']}: F_m")

        def band(r, s):
            if r["mean_N"] is None or r["std_N"] is None:
                return None
            return r["mean_N"] + s * r["std_N"]

        x, up = steps(rows, lambda r: band(r, 1.0))
        _, down = steps(rows, lambda r: band(r, -1.0))
        ax.fill_between(x, down, up, color=c, alpha=0.15, lw=0, label="F_m ± σ")
        x, y = steps(rows, lambda r: r["max_N"])
        ax.plot(x, y, color=c, lw=0.9, ls="--", label="F_max")
        x, y = steps(rows, lambda r: r["min_N"])
        ax.plot(x, y, color=c, lw=0.9, ls=":", label="F_min")
    for p in spans[:1]:
        for r in p["rows"]:
            ax.axvline(r["x_start_m"], color="#808080", lw=0.6, ls=":")
    xlabel = "chainage of the span [m] (dotted: supports)"
    return finish(fig, ax, xlabel, "contact force [N]", below=True)
