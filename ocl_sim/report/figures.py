"""The plots of the run report: data cut, filtered and decimated from the time series, drawn
by :mod:`ocl_sim.report.plots` as inline SVG.

Every curve is min/max decimated to about :data:`MAX_PLOT_POINTS` points (peaks kept); the
spectrum is :func:`ocl_sim.post.bands.amplitude_spectrum` of the unfiltered contact force in
the analysis section.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ocl_sim.model.model import contact_overlaps_m
from ocl_sim.post.bands import amplitude_spectrum
from ocl_sim.post.filters import butterworth_lowpass
from ocl_sim.report import line_plots, plots
from ocl_sim.report.limits import force_limits, uplift_clearance
from ocl_sim.report.passing import (
    mean_dropper_spacing_m,
    passing_frequencies,
    section_span_lengths_m,
)
from ocl_sim.results.contract import Summary

__all__ = ["MAX_PLOT_POINTS", "decimate", "report_figures"]

#: Largest number of points of one curve in a plot (longer series are min/max decimated).
MAX_PLOT_POINTS = 3000


def decimate(x: np.ndarray, *ys: np.ndarray, n_max: int = MAX_PLOT_POINTS):
    """Min/max decimation of curves sharing ``x`` to about ``n_max`` points (peaks kept)."""
    n = x.size
    if n <= n_max:
        return (x, *ys)
    buckets = n_max // 2
    edges = np.linspace(0, n, buckets + 1).astype(int)
    idx = []
    ref = ys[0]
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        if b <= a:
            continue
        seg = ref[a:b]
        i, j = a + int(np.argmin(seg)), a + int(np.argmax(seg))
        idx.extend(sorted({i, j}))
    ii = np.asarray(idx, dtype=int)
    return (x[ii], *(y[ii] for y in ys))


def _section_mask(x: np.ndarray, section: tuple[float, float]) -> np.ndarray:
    return (x >= section[0] - 1e-9) & (x <= section[1] + 1e-9)


def report_figures(
    summary: Summary,
    series,
    scenario,
    static: dict | None,
    model=None,
    rest: tuple | None = None,
) -> dict[str, Any]:
    """The inline SVG plots of ``report.html``, by name (``contact_force``, ``histogram``,
    ``spectrum``, ``uplift``, ``contact_point_height``; ``spans`` where the summary has
    statistics per span; ``elasticity`` with a static result), and ``passing``: the passing
    frequencies marked on the spectrum (:func:`ocl_sim.report.passing.passing_frequencies`).

    Parameters
    ----------
    summary
        The run's ``summary.json``.
    series
        The run's :class:`~ocl_sim.results.timeseries.TimeSeries`.
    scenario
        The scenario that was run (filter of the plots).
    static
        The static result shown in the report (:func:`ocl_sim.report.static.static_for_report`),
        or None.
    model
        The compiled model (droppers and spans: dropper marks, passing frequencies), or None.
    rest
        ``(x_m, height_m)`` of the contact wire at rest
        (:func:`ocl_sim.solve.design.rest_height`), or None.
    """
    flt = scenario.analysis.filter
    dt_s = series.dt_s
    section = tuple(summary.analysis_section_m)
    supports_x = np.unique(np.round(np.asarray(series.support_x_m, dtype=float), 3))

    def lowpass(x: np.ndarray) -> np.ndarray:
        return butterworth_lowpass(x, dt_s, flt.order, flt.cutoff_Hz, zero_phase=flt.zero_phase)

    labels = [f"pantograph {p.index} ({p.name})".replace(" ()", "") for p in summary.pantographs]
    force_traces, height_traces, spectra = [], [], []
    for i in range(series.n_pantographs):
        x = np.asarray(series.contact_x_m[i], dtype=float)
        F = np.asarray(series.contact_force_N[i], dtype=float)
        Ff = lowpass(F)
        xs, raw = decimate(x, F)
        xf, filt = decimate(x, Ff)
        p = summary.pantographs[i]
        force_traces.append(
            {
                "label": labels[i],
                "x_m": xs,
                "raw_N": raw,
                "filtered_x_m": xf,
                "filtered_N": filt,
                "limits": force_limits(summary.checks, p.index),
                "mean_N": _nan(p.mean_N),
                "std_N": _nan(p.std_N),
            }
        )
        h = 1e3 * lowpass(np.asarray(series.contact_point_height_m[i], dtype=float))
        xh, hh = decimate(x, h)
        height_traces.append({"label": labels[i], "x_m": xh, "height_mm": hh})
        sel = _section_mask(x, section)
        Fs = F[sel]
        if Fs.size > 16 and np.all(np.isfinite(Fs)):
            f_Hz, amp = amplitude_spectrum(Fs, dt_s)
        else:
            f_Hz, amp = np.zeros(0), np.zeros(0)
        keep = f_Hz <= 25.0
        spectra.append(
            {
                "label": labels[i],
                "f_Hz": f_Hz[keep],
                "amplitude_N": amp[keep],
                "std_0_5_N": _nan(p.std_0_5_N),
                "std_5_20_N": _nan(p.std_5_20_N),
            }
        )
    histograms = []
    for label, p in zip(labels, summary.pantographs, strict=True):
        histograms.append(
            {
                "label": label,
                "edges_N": p.histogram.edges_N,
                "counts": p.histogram.counts,
                "mean_N": _nan(p.mean_N),
                "std_N": _nan(p.std_N),
                "skewness": _nan(p.skewness),
                "excess_kurtosis": _nan(p.excess_kurtosis),
            }
        )
    uplifts = [
        {
            "label": label,
            "points": [
                (u.label or u.support, u.x_m, u.uplift_mm)
                for u in p.uplift_at_supports
                if u.uplift_mm is not None and np.isfinite(u.uplift_mm)
            ],
        }
        for label, p in zip(labels, summary.pantographs, strict=True)
    ]
    clearance = next(
        (c for p in summary.pantographs if (c := uplift_clearance(summary.checks, p.index))), None
    )
    dropper_x, passing = np.zeros(0), []
    if model is not None:
        d = model.droppers
        dropper_x = np.unique(np.round(np.asarray(d.x_m, dtype=float)[np.asarray(d.cw) == 0], 3))
        passing = passing_frequencies(
            summary.speed_kmh,
            section_span_lengths_m(model, section),
            mean_dropper_spacing_m(d, section),
        )
    rest_mm = None
    if rest is not None:
        xr, hr = decimate(np.asarray(rest[0], dtype=float), 1e3 * np.asarray(rest[1], dtype=float))
        rest_mm = (xr, hr)
    out: dict[str, Any] = {
        "contact_force": line_plots.contact_force_svg(
            force_traces,
            supports_x,
            section,
            float(flt.cutoff_Hz),
            contact_overlaps_m(model) if model is not None else [],
        ),
        "histogram": plots.force_histogram_svg(histograms),
        "spectrum": plots.force_spectrum_svg(spectra, passing=passing),
        "uplift": line_plots.support_uplift_svg(uplifts, clearance),
        "contact_point_height": line_plots.contact_point_height_svg(
            height_traces, supports_x, section, dropper_x, rest_mm
        ),
        "passing": passing,
        "clearance": clearance,
    }
    span_rows = [
        {"label": label, "rows": [r.model_dump() for r in p.spans]}
        for label, p in zip(labels, summary.pantographs, strict=True)
    ]
    if any(r["rows"] for r in span_rows):
        out["spans"] = line_plots.span_statistics_svg(span_rows)
    if static is not None and static.get("elasticity_curve"):
        references = [
            (c["x_m"], c["reference"])
            for c in static.get("checks", [])
            if c["quantity"] == "elasticity"
        ]
        out["elasticity"] = plots.elasticity_svg(
            static["elasticity_curve"], static["points"], references or None
        )
    return out


def _nan(v: Any) -> float:
    return float("nan") if v is None else float(v)
