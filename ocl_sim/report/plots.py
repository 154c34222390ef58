"""Plots rendered as inline SVG strings (matplotlib, Agg backend, no external resources)."""

import io

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def figure_svg(fig) -> str:
    """Render a matplotlib figure as an inline ``<svg>`` element and close it."""
    buffer = io.StringIO()
    fig.savefig(buffer, format="svg", bbox_inches="tight")
    plt.close(fig)
    text = buffer.getvalue()
    return text[text.index("<svg") :]


def elasticity_svg(
    curve: list[list[float]],
    points: list[dict],
    references: list[tuple[float, float]] | None = None,
) -> str:
    """Elasticity along the checked span: the curve, the computed points and the references.

    Parameters
    ----------
    curve
        ``[[x_m, elasticity_mm_N], ...]`` from the span's left support.
    points
        The static check's points (``x_m``, ``elasticity_mm_N``, ``kind``).
    references
        ``(x_m, elasticity_mm_N)`` of the reference table, if any.
    """
    fig, ax = plt.subplots(figsize=(7.0, 3.2))
    if curve:
        xs, es = zip(*curve, strict=True)
        ax.plot(xs, es, color="#1f4e79", lw=1.4, label="computed")
    ax.plot(
        [p["x_m"] for p in points],
        [p["elasticity_mm_N"] for p in points],
        "o",
        color="#1f4e79",
        ms=4,
        label="computed at supports and droppers",
    )
    if references:
        rx, re_ = zip(*references, strict=True)
        ax.plot(rx, re_, "x", color="#c00000", ms=7, label="reference")
    ax.set_xlabel("position in span [m]")
    ax.set_ylabel("elasticity [mm/N]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower center")
    return figure_svg(fig)


# -- run report (docs/report.md) ---------------------------------------------------------------
_COLOURS = ("#1f4e79", "#c55a11", "#548235", "#7030a0", "#bf9000", "#2f5597")
_SECTION_COLOUR = "#fff2cc"


def _finish(fig, ax, xlabel: str, ylabel: str, legend_loc: str = "upper right") -> str:
    """Label the axes, grid, legend, tight layout: the common end of the report's line plots."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc=legend_loc)
    fig.tight_layout()
    return figure_svg(fig)


def _colour(i: int) -> str:
    return _COLOURS[i % len(_COLOURS)]


def _shade_section(ax, section_m: tuple[float, float] | None) -> None:
    if section_m is not None:
        ax.axvspan(section_m[0], section_m[1], color=_SECTION_COLOUR, zorder=0, lw=0)


def _mark_supports(ax, support_x_m) -> None:
    """Supports inside the current x range: dotted lines and ▲ on the axis (call last)."""
    lo, hi = ax.get_xlim()
    xs = [float(x) for x in support_x_m if lo <= float(x) <= hi]
    for x in xs:
        ax.axvline(x, color="#808080", lw=0.6, ls=":", zorder=1)
    if xs:
        ax.plot(
            xs,
            [0.0] * len(xs),
            "^",
            color="#404040",
            ms=4,
            clip_on=False,
            transform=ax.get_xaxis_transform(),
            zorder=3,
        )
    ax.set_xlim(lo, hi)


def _xlim_to_data(ax, traces: list[dict]) -> None:
    lo = [float(np.min(t["x_m"])) for t in traces if len(t["x_m"])]
    hi = [float(np.max(t["x_m"])) for t in traces if len(t["x_m"])]
    if lo and hi and max(hi) > min(lo):
        pad = 0.01 * (max(hi) - min(lo))
        ax.set_xlim(min(lo) - pad, max(hi) + pad)


def contact_force_svg(
    traces: list[dict],
    support_x_m,
    section_m: tuple[float, float],
    cutoff_Hz: float,
) -> str:
    """Contact force against chainage, one panel per pantograph.

    Parameters
    ----------
    traces
        One dict per pantograph: ``label``, ``x_m``, ``raw_N`` (unfiltered) and
        ``filtered_N`` (low-pass, at ``filtered_x_m`` if given, else at ``x_m``).
    support_x_m
        Chainages of the supports (dotted vertical lines).
    section_m
        The analysis section (shaded).
    cutoff_Hz
        Cut-off of the low-pass filter (legend).
    """
    n = max(len(traces), 1)
    fig, axes = plt.subplots(n, 1, figsize=(7.2, 2.3 * n + 0.4), squeeze=False, sharex=True)
    for i, (ax, tr) in enumerate(zip(axes[:, 0], traces, strict=False)):
        _shade_section(ax, section_m)
        ax.plot(tr["x_m"], tr["raw_N"], color="#b0b0b0", lw=0.4, label="unfiltered")
        ax.plot(
            tr.get("filtered_x_m", tr["x_m"]),
            tr["filtered_N"],
            color=_colour(i),
            lw=0.8,
            label=f"low-pass {cutoff_Hz:g} Hz",
        )
        _xlim_to_data(ax, traces)
        _mark_supports(ax, support_x_m)
        ax.set_ylabel("contact force [N]")
        ax.set_title(tr["label"], fontsize=9, loc="left")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right", ncol=2)
    axes[-1, 0].set_xlabel(
        "chainage of the contact point [m] (shaded: analysis section, ▲ and dotted: supports)"
    )
    fig.tight_layout()
    return figure_svg(fig)


def force_histogram_svg(histograms: list[dict]) -> str:
    """Histogram of the contact force in the analysis section, per pantograph (9.2).

    Parameters
    ----------
    histograms
        One dict per pantograph: ``label``, ``edges_N``, ``counts``, ``mean_N``, ``std_N``,
        ``skewness``, ``excess_kurtosis``.
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.2))

    for i, h in enumerate(histograms):
        edges = np.asarray(h["edges_N"], dtype=float)
        counts = np.asarray(h["counts"], dtype=float)
        if edges.size < 2 or counts.sum() <= 0:
            continue
        share = 100.0 * counts / counts.sum()
        ax.stairs(
            share,
            edges,
            color=_colour(i),
            lw=1.2,
            fill=False,
            label=(
                f"{h['label']}: skewness {h['skewness']:.3f}, "
                f"excess kurtosis {h['excess_kurtosis']:.3f}"
            ),
        )
        if np.isfinite(h["mean_N"]):
            ax.axvline(h["mean_N"], color=_colour(i), lw=0.8, ls="--")
    return _finish(fig, ax, "contact force (low-pass) [N]   (dashed: mean)", "share of samples [%]")


def force_spectrum_svg(spectra: list[dict], split_Hz: float = 5.0, top_Hz: float = 20.0) -> str:
    """One-sided amplitude spectrum of the contact force in the analysis section (9.2, 11.4).

    Parameters
    ----------
    spectra
        One dict per pantograph: ``label``, ``f_Hz``, ``amplitude_N``, ``std_0_5_N``,
        ``std_5_20_N``.
    split_Hz, top_Hz
        The bands 0–``split_Hz`` and ``split_Hz``–``top_Hz`` (shaded differently).
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.2))
    ax.axvspan(0.0, split_Hz, color="#deebf7", zorder=0, lw=0)
    ax.axvspan(split_Hz, top_Hz, color="#fbe5d6", zorder=0, lw=0)
    ax.axvline(split_Hz, color="#555555", lw=0.8, ls="--")
    ax.axvline(top_Hz, color="#555555", lw=0.8, ls="--")
    for i, s in enumerate(spectra):
        ax.plot(
            s["f_Hz"],
            s["amplitude_N"],
            color=_colour(i),
            lw=0.9,
            label=(
                f"{s['label']}: σ 0–{split_Hz:g} Hz {s['std_0_5_N']:.1f} N, "
                f"σ {split_Hz:g}–{top_Hz:g} Hz {s['std_5_20_N']:.1f} N"
            ),
        )
    ax.set_xlim(0.0, 1.25 * top_Hz)
    xlabel = (
        f"frequency [Hz]   (blue: 0–{split_Hz:g} Hz band, orange: {split_Hz:g}–{top_Hz:g} Hz band)"
    )
    return _finish(fig, ax, xlabel, "amplitude [N]")


def support_uplift_svg(uplifts: list[dict], section_m: tuple[float, float] | None = None) -> str:
    """Maximum uplift of the contact wire at each support of the section, per pantograph (9.3).

    Parameters
    ----------
    uplifts
        One dict per pantograph: ``label`` and ``points``, a list of ``(x_m, uplift_mm)``.
    section_m
        The analysis section (shaded).
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.0))
    _shade_section(ax, section_m)
    n = max(len(uplifts), 1)
    for i, u in enumerate(uplifts):
        if not u["points"]:
            continue
        xs, ys = zip(*u["points"], strict=True)
        offset = (i - (n - 1) / 2) * 1.2
        ax.vlines([x + offset for x in xs], 0.0, ys, color=_colour(i), lw=2.0)
        ax.plot([x + offset for x in xs], ys, "o", color=_colour(i), ms=4, label=u["label"])
    ax.set_ylim(bottom=0.0)
    return _finish(
        fig, ax, "chainage of the support [m]", "max. uplift at support [mm]", "lower right"
    )


def contact_point_height_svg(
    traces: list[dict], support_x_m, section_m: tuple[float, float]
) -> str:
    """Height of the contact point (low-pass) against chainage, per pantograph (9.4, 10.2).

    Parameters
    ----------
    traces
        One dict per pantograph: ``label``, ``x_m``, ``height_mm``.
    support_x_m
        Chainages of the supports (dotted vertical lines).
    section_m
        The analysis section (shaded).
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.0))
    _shade_section(ax, section_m)
    for i, tr in enumerate(traces):
        ax.plot(tr["x_m"], tr["height_mm"], color=_colour(i), lw=0.8, label=tr["label"])
    _xlim_to_data(ax, traces)
    _mark_supports(ax, support_x_m)
    return _finish(
        fig,
        ax,
        "chainage of the contact point [m] (shaded: analysis section, ▲: supports)",
        "contact point height [mm]",
    )
