"""The plots of a sweep's ``index.html`` (docs/sweeps.md): axis labels with names and units,
and the combined plot of the contact force against the first varied field with its limits.

Plain data in (the rows of ``summary.csv``, the cases' summaries), inline SVG out. The limits
drawn are the cases' own checks (:func:`ocl_sim.report.limits.force_limits`): an acceptance
limit that depends on the speed is drawn case by case.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Sequence
from typing import Any

from matplotlib.lines import Line2D

from ocl_sim.report.limits import ForceLimits, force_limits
from ocl_sim.report.plots import colour, figure_svg, plt
from ocl_sim.results.contract import Summary

__all__ = [
    "AXIS_LABELS",
    "UNIT_SUFFIXES",
    "axis_label",
    "combined_figure",
    "combined_plots",
    "metric_figure",
]

#: Labels of the summary's metrics and the common sweep fields (name and unit).
AXIS_LABELS = {
    "mean_N": "Mean contact force F_m [N]",
    "median_N": "Median contact force [N]",
    "std_N": "Standard deviation σ [N]",
    "std_0_5_N": "Standard deviation σ, 0–5 Hz [N]",
    "std_5_20_N": "Standard deviation σ, 5–20 Hz [N]",
    "std_0_20_N": "Standard deviation σ, 0–20 Hz [N]",
    "max_N": "Maximum contact force F_max [N]",
    "min_N": "Minimum contact force F_min [N]",
    "stat_max_N": "Statistical maximum F_m + 3σ [N]",
    "stat_min_N": "Statistical minimum F_m − 3σ [N]",
    "skewness": "Skewness [–]",
    "excess_kurtosis": "Excess kurtosis [–]",
    "contact_loss_pct": "Contact loss [%]",
    "contact_loss_unfiltered_pct": "Contact loss, unfiltered force [%]",
    "contact_point_range_mm": "Range of the contact point [mm]",
    "max_uplift_support_mm": "Maximum uplift at a support [mm]",
    "max_contact_point_upward_mm": "Maximum upward movement of the contact point [mm]",
    "max_contact_point_upward_x_m": "Chainage of the maximum upward movement [m]",
    "operation.speed_kmh": "Speed [km/h]",
    "operation.start_chainage_m": "Start chainage [m]",
    "span_length_m": "Span length [m]",
    "static_force_N": "Static force (preload) [N]",
    "solver.time_step_s": "Time step [s]",
    "solver.element_length_m": "Element length [m]",
    "case": "Case",
}

#: Unit suffixes of the naming rule (docs/architecture.md §5), longest first, and their units.
UNIT_SUFFIXES = (
    ("_N_h2_km2", "N/(km/h)²"),
    ("_kN_mm2", "kN/mm²"),
    ("_kN_m", "kN/m"),
    ("_Ns_m", "N·s/m"),
    ("_mm_N", "mm/N"),
    ("_m_s2", "m/s²"),
    ("_m_s", "m/s"),
    ("_kg_m", "kg/m"),
    ("_N_m", "N/m"),
    ("_per_s", "1/s"),
    ("_mm2", "mm²"),
    ("_kmh", "km/h"),
    ("_pct", "%"),
    ("_deg", "°"),
    ("_rad", "rad"),
    ("_Hz", "Hz"),
    ("_mm", "mm"),
    ("_kg", "kg"),
    ("_m", "m"),
    ("_s", "s"),
    ("_N", "N"),
)


def axis_label(key: str) -> str:
    """A readable axis label of a metric or sweep field: ``mean_N`` → "Mean contact force F_m
    [N]", ``operation.speed_kmh`` → "Speed [km/h]".

    A key :data:`AXIS_LABELS` does not know is spelt out from its last part, with the unit its
    suffix names (:data:`UNIT_SUFFIXES`) and the part before it where that is a name:
    ``catenary.wires.contact.tension_N`` → "Contact tension [N]"; ``p2.mean_N`` is the
    metric's label.
    """
    key = re.sub(r"^p\d+\.", "", key)
    if key in AXIS_LABELS:
        return AXIS_LABELS[key]
    parts = [p for p in re.split(r"[.\[\]\"]+", key) if p]
    last = parts[-1] if parts else key
    if last in AXIS_LABELS:
        return AXIS_LABELS[last]
    unit = ""
    for suffix, name in UNIT_SUFFIXES:
        if last.endswith(suffix) and len(last) > len(suffix):
            last, unit = last[: -len(suffix)], name
            break
    words = last.replace("_", " ")
    parent = parts[-2] if len(parts) > 2 and not parts[-2].isdigit() else ""
    if parent:
        words = f"{parent.replace('_', ' ')} {words}"
    words = words[:1].upper() + words[1:]
    return f"{words} [{unit}]" if unit else words


def _value(v: Any) -> float | None:
    ok = isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
    return float(v) if ok else None


def combined_figure(points: list[dict], x_label: str, title: str):
    """The figure of one pantograph's combined plot (open; the tests read its lines).

    Parameters
    ----------
    points
        One dict per case: ``x``, ``mean_N``, ``std_N``, ``max_N``, ``min_N`` (None where not
        finite) and ``limits`` (:class:`~ocl_sim.report.limits.ForceLimits`).
    x_label, title
        Label of the horizontal axis, title of the plot.
    """
    pts = sorted(points, key=lambda p: p["x"])
    xs = [p["x"] for p in pts]
    fig, ax = plt.subplots(figsize=(7.2, 3.8))

    def series(fn) -> list[float]:
        return [math.nan if (v := fn(p)) is None else v for p in pts]

    def band(p: dict, sign: float) -> float | None:
        m, s = p["mean_N"], p["std_N"]
        return None if m is None or s is None else m + sign * 3.0 * s

    lower = series(lambda p: p["limits"].mean_lower_N)
    upper = series(lambda p: p["limits"].mean_upper_N)
    if any(not math.isnan(v) for v in lower + upper):
        ax.fill_between(xs, lower, upper, color="#c6e0b4", alpha=0.7, lw=0, gid="fm-limits")
        ax.plot(xs, upper, color="#548235", lw=1.3, ls="-.", label="F_m limits (checks)")
        ax.plot(xs, lower, color="#548235", lw=1.3, ls="-.")
    fmax = series(lambda p: p["limits"].max_upper_N if p["limits"].max_lower_N is None else None)
    if any(not math.isnan(v) for v in fmax):
        ax.plot(xs, fmax, color="#c00000", lw=1.4, label="F_max limit (checks)", gid="fmax-limit")
    c = colour(0)
    ax.plot(xs, series(lambda p: p["mean_N"]), "o-", color=c, lw=1.6, ms=4, label="F_m")
    ax.plot(xs, series(lambda p: band(p, 1.0)), "--", color=c, lw=1.0, label="F_m + 3σ")
    ax.plot(xs, series(lambda p: band(p, -1.0)), "-.", color=c, lw=1.0, label="F_m − 3σ")
    ax.plot(xs, series(lambda p: p["max_N"]), "^:", color="#c55a11", ms=5, label="F_max")
    ax.plot(xs, series(lambda p: p["min_N"]), "v:", color="#7030a0", ms=5, label="F_min")
    ax.axhline(0.0, color="#404040", lw=0.6)
    ax.set_xlabel(x_label)
    ax.set_ylabel("Contact force [N]")
    ax.set_title(title, fontsize=9, loc="left")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4)
    fig.tight_layout()
    return fig


def combined_plots(
    rows: list[dict[str, Any]],
    x_field: str | None,
    summaries: dict[str, Summary],
    others: Sequence[str] = (),
) -> list[dict]:
    """F_m, F_m ± 3σ, F_max and F_min against ``x_field``, one plot per pantograph (and per
    combination of the ``others`` varied fields), with the cases' F_m limits and F_max limit;
    none without a numeric varied field.

    Parameters
    ----------
    rows
        The rows of ``summary.csv`` (``case``, ``status``, the field values).
    x_field
        The first varied field whose values are all numbers, or None.
    summaries
        The summary of each case that has one, by case id.
    others
        The other varied fields.
    """
    if x_field is None:
        return []
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        s = summaries.get(r["case"])
        x = _value(r.get(x_field))
        if s is None or x is None or r["status"] != "ok":
            continue
        group = tuple(f"{f.split('.')[-1]}={brief(r.get(f))}" for f in others)
        for p in s.pantographs:
            groups.setdefault((p.index, group), []).append(
                {
                    "x": x,
                    "mean_N": p.mean_N,
                    "std_N": p.std_N,
                    "max_N": p.max_N,
                    "min_N": p.min_N,
                    "limits": force_limits(s.checks, p.index) if s.checks else ForceLimits(),
                }
            )
    out = []
    for (index, group), points in sorted(groups.items()):
        title = f"pantograph {index}" + "".join(f", {g}" for g in group)
        fig = combined_figure(points, axis_label(x_field), title)
        out.append(
            {
                "pantograph": index,
                "group": ", ".join(group),
                "x": axis_label(x_field),
                "svg": figure_svg(fig),
            }
        )
    return out


#: Markers and line styles of the lines of a metric plot after the first line field (colours).
_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")
_STYLES = ("-", "--", "-.", ":")

#: A line of a metric plot: its values of the line fields, x and y.
Line = tuple[tuple[str, ...], Sequence[float], Sequence[float]]


def _marker(j: int, n: int) -> dict[str, str]:
    """Marker and line style of the ``j``-th of ``n`` combinations of the later line fields
    (solid lines where there is one)."""
    ls = _STYLES[j % len(_STYLES)] if n > 1 else "-"
    return {"marker": _MARKERS[j % len(_MARKERS)], "ls": ls}


def brief(value: Any, width: int = 40) -> str:
    """A varied field's value for a title or legend: at most ``width`` characters (a whole
    line or track given as a mapping would not fit a plot; the table shows it in full)."""
    structured = isinstance(value, (dict, list))
    text = json.dumps(value, separators=(",", ":")) if structured else f"{value}"
    return text if len(text) <= width else text[: width - 1] + "…"


def _line_label(dims: Sequence[str], key: Sequence[str]) -> str:
    return ", ".join(f"{d}={brief(v)}" for d, v in zip(dims, key, strict=True))


def metric_figure(
    panels: Sequence[tuple[str, Sequence[Line]]], dims: Sequence[str], x_label: str, y_label: str
):
    """The figure of one metric of a sweep: one panel per entry of ``panels`` (up to three in a
    row, a common y axis), one line per combination of the line fields (open; the tests read it).

    The first line field's value sets a line's colour, the values of the others its marker and
    line style; the legend below the panels names each colour and each marker once
    (``static_force_N=90``, ``span_length_m=10``) instead of every line: twelve lines of four
    forces and three spans take seven entries.

    Parameters
    ----------
    panels
        ``(title, lines)`` per panel; a line is ``(values of the line fields, xs, ys)``.
    dims
        Short names of the line fields, in the order of a line's values.
    x_label, y_label
        Axis labels.
    """
    n = max(len(panels), 1)
    ncols = min(n, 3)
    nrows = -(-n // ncols)
    size = (7.0, 3.4) if n == 1 else (3.6 * ncols, 2.7 * nrows)
    fig, axes = plt.subplots(nrows, ncols, figsize=size, sharey=True, squeeze=False)
    keys = list(dict.fromkeys(k for _, lines in panels for k, _, _ in lines))
    firsts = list(dict.fromkeys(k[:1] for k in keys))
    rests = list(dict.fromkeys(k[1:] for k in keys))

    def style(key: tuple[str, ...]) -> dict[str, Any]:
        return {"color": colour(firsts.index(key[:1])), **_marker(rests.index(key[1:]), len(rests))}

    flat = list(axes.flat)
    for i, (ax, (title, lines)) in enumerate(zip(flat, panels, strict=False)):
        for key, xs, ys in lines:
            ax.plot(xs, ys, ms=4, lw=1.3, label=_line_label(dims, key), **style(key))
        if title:
            ax.set_title(title, fontsize=8, loc="left")
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(alpha=0.3)
        if i + ncols >= len(panels):  # the lowest panel of its column
            ax.set_xlabel(x_label)
        if i % ncols == 0:
            ax.set_ylabel(y_label)
    for ax in flat[len(panels) :]:
        ax.set_visible(False)
    handles = []
    if dims:
        plain = len(rests) > 1  # the colours alone, the markers in black after them
        for i, f in enumerate(firsts):
            handles.append(Line2D([], [], color=colour(i), lw=1.3, marker=None if plain else "o"))
            handles[-1].set_label(_line_label(dims[:1], f))
        if plain:
            for j, r in enumerate(rests):
                handles.append(Line2D([], [], color="#404040", **_marker(j, len(rests))))
                handles[-1].set_label(_line_label(dims[1:], r))
    fig.tight_layout()
    if handles:
        fig.legend(
            handles=handles,
            loc="upper center",
            bbox_to_anchor=(0.5, 0.0),
            ncol=min(len(handles), 4),
            fontsize=7,
            frameon=False,
        )
    return fig
