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


def finish(
    fig, ax, xlabel: str, ylabel: str, legend_loc: str = "upper right", below: bool = False
) -> str:
    """Label the axes, grid, legend, tight layout: the common end of the report's line plots.

    ``below``: the legend under the axes (outside them), where it would cover the data.
    """
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    if below:
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=1)
    else:
        ax.legend(fontsize=7, loc=legend_loc)
    fig.tight_layout()
    return figure_svg(fig)


def colour(i: int) -> str:
    return _COLOURS[i % len(_COLOURS)]


def shade_section(ax, section_m: tuple[float, float] | None) -> None:
    if section_m is not None:
        ax.axvspan(section_m[0], section_m[1], color=_SECTION_COLOUR, zorder=0, lw=0)


def axis_marks(ax, x_m, marker: str, *, y: float = 0.0, in_view: bool = True, **style) -> None:
    """Marks at chainages ``x_m`` along the x axis, ``y`` in axes fraction (▲ supports, | droppers).

    ``in_view``: only those inside the current x range, which is kept; else all, autoscaled.
    """
    lo, hi = ax.get_xlim()
    xs = [float(x) for x in x_m if not in_view or lo <= float(x) <= hi]
    if xs:
        ax.plot(xs, [y] * len(xs), marker, transform=ax.get_xaxis_transform(), **style)
    if in_view:
        ax.set_xlim(lo, hi)


def mark_supports(ax, support_x_m) -> None:
    """Supports inside the current x range: dotted lines and ▲ on the axis (call last)."""
    lo, hi = ax.get_xlim()
    xs = [float(x) for x in support_x_m if lo <= float(x) <= hi]
    for x in xs:
        ax.axvline(x, color="#808080", lw=0.6, ls=":", zorder=1)
    axis_marks(ax, xs, "^", in_view=False, color="#404040", ms=4, clip_on=False, zorder=3)
    ax.set_xlim(lo, hi)


def xlim_to_data(ax, traces: list[dict]) -> None:
    lo = [float(np.min(t["x_m"])) for t in traces if len(t["x_m"])]
    hi = [float(np.max(t["x_m"])) for t in traces if len(t["x_m"])]
    if lo and hi and max(hi) > min(lo):
        pad = 0.01 * (max(hi) - min(lo))
        ax.set_xlim(min(lo) - pad, max(hi) + pad)


def histogram_figure(histograms: list[dict]):
    """The figure of :func:`force_histogram_svg` (open; the tests read its axes).

    The vertical axis reaches 10 % above the tallest bar and the legend lies under the axes,
    so no bar runs off the top or hides under the legend.
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.4))
    top = 0.0
    for i, h in enumerate(histograms):
        edges = np.asarray(h["edges_N"], dtype=float)
        counts = np.asarray(h["counts"], dtype=float)
        if edges.size < 2 or counts.sum() <= 0:
            continue
        share = 100.0 * counts / counts.sum()
        top = max(top, float(share.max()))
        ax.stairs(
            share,
            edges,
            color=colour(i),
            lw=1.2,
            fill=False,
            label=(
                f"{h['label']}: skewness {h['skewness']:.3f}, "
                f"excess kurtosis {h['excess_kurtosis']:.3f}"
            ),
        )
        if np.isfinite(h["mean_N"]):
            ax.axvline(h["mean_N"], color=colour(i), lw=0.8, ls="--")
    ax.set_ylim(0.0, 1.1 * top if top > 0 else 1.0)
    ax.set_xlabel("contact force (low-pass) [N]   (dashed: mean)")
    ax.set_ylabel("share of samples [%]")
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22))
    fig.tight_layout()
    return fig


def force_histogram_svg(histograms: list[dict]) -> str:
    """Histogram of the contact force in the analysis section, per pantograph (9.2).

    Parameters
    ----------
    histograms
        One dict per pantograph: ``label``, ``edges_N``, ``counts``, ``mean_N``, ``std_N``,
        ``skewness``, ``excess_kurtosis``.
    """
    return figure_svg(histogram_figure(histograms))


def force_spectrum_svg(
    spectra: list[dict],
    split_Hz: float = 5.0,
    top_Hz: float = 20.0,
    passing: list[dict] | None = None,
) -> str:
    """One-sided amplitude spectrum of the contact force in the analysis section (9.2, 11.4).

    Parameters
    ----------
    spectra
        One dict per pantograph: ``label``, ``f_Hz``, ``amplitude_N``, ``std_0_5_N``,
        ``std_5_20_N``.
    split_Hz, top_Hz
        The bands 0–``split_Hz`` and ``split_Hz``–``top_Hz`` (shaded differently).
    passing
        Passing frequencies to mark: dicts ``f_Hz``, ``label`` and ``gid`` (the SVG id of the
        mark), e.g. the span-passing frequency v/L and the dropper-passing frequency v/d.
    """
    fig, ax = plt.subplots(figsize=(7.2, 3.4))
    ax.axvspan(0.0, split_Hz, color="#deebf7", zorder=0, lw=0)
    ax.axvspan(split_Hz, top_Hz, color="#fbe5d6", zorder=0, lw=0)
    ax.axvline(split_Hz, color="#555555", lw=0.8, ls="--")
    ax.axvline(top_Hz, color="#555555", lw=0.8, ls="--")
    for i, s in enumerate(spectra):
        ax.plot(
            s["f_Hz"],
            s["amplitude_N"],
            color=colour(i),
            lw=0.9,
            label=(
                f"{s['label']}: σ 0–{split_Hz:g} Hz {s['std_0_5_N']:.1f} N, "
                f"σ {split_Hz:g}–{top_Hz:g} Hz {s['std_5_20_N']:.1f} N"
            ),
        )
    x_max = 1.25 * top_Hz
    for k, mark in enumerate(passing or []):
        f = float(mark["f_Hz"])
        if not (np.isfinite(f) and 0.0 < f <= x_max):
            continue
        style = ("-.", ":")[k % 2]
        ax.axvline(f, color="#202020", lw=1.0, ls=style, label=mark["label"], gid=mark["gid"])
        for h in (2, 3):  # the harmonics inside the plot, thinner and unlabelled
            if h * f <= x_max:
                ax.axvline(h * f, color="#202020", lw=0.5, ls=style)
    ax.set_xlim(0.0, x_max)
    xlabel = (
        f"frequency [Hz]   (blue: 0–{split_Hz:g} Hz band, orange: {split_Hz:g}–{top_Hz:g} Hz band)"
    )
    return finish(fig, ax, xlabel, "amplitude [N]", below=bool(passing))
