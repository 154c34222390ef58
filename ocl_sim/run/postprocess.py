"""Clause-9 post-processing: the results of each pantograph over the analysis section.

:func:`postprocess` turns the solver's :class:`~ocl_sim.results.timeseries.TimeSeries` into the
``pantographs`` entries of ``summary.json`` (docs/results.md): filtered statistics, band σ,
contact loss, contact-point range and uplift at the supports. The numerics live in
:mod:`ocl_sim.post`; this module only cuts the records to the section and names the values.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ocl_sim.errors import SolverError
from ocl_sim.model.model import Model
from ocl_sim.post.bands import band_std
from ocl_sim.post.filters import butterworth_lowpass
from ocl_sim.post.movement import lowest_point, max_upward_movement
from ocl_sim.post.spans import span_force_statistics
from ocl_sim.post.statistics import contact_force_statistics
from ocl_sim.post.uplift import (
    contact_point_ranges_m,
    longest_plain_span,
    max_uplift_at_supports,
    passage_times_s,
)
from ocl_sim.results.timeseries import TimeSeries
from ocl_sim.run.geometry import label_of, line_spans, support_labels
from ocl_sim.run.plan import RunPlan
from ocl_sim.spec.scenario import Scenario

__all__ = ["STANDARD_BANDS_HZ", "contact_wire_movement", "postprocess"]

#: The standard bands of 9.2 written into summary.json.
STANDARD_BANDS_HZ = {"std_0_5_N": (0.0, 5.0), "std_5_20_N": (5.0, 20.0), "std_0_20_N": (0.0, 20.0)}


def _section_mask(x: np.ndarray, section: tuple[float, float]) -> np.ndarray:
    return (x >= section[0] - 1e-9) & (x <= section[1] + 1e-9)


def _span_table(model: Model, section: tuple[float, float]):
    spans = [
        s for s in line_spans(model) if s[0] >= section[0] - 1e-6 and s[1] <= section[1] + 1e-6
    ]
    a = np.array([s[0] for s in spans])
    b = np.array([s[1] for s in spans])
    overlap = np.zeros(a.size, dtype=bool)
    allspans = line_spans(model)
    for i, (sa, sb, itl) in enumerate(spans):
        overlap[i] = any(t != itl and min(sb, ob) - max(sa, oa) > 1e-6 for oa, ob, t in allspans)
    return a, b, overlap


def postprocess(
    series: TimeSeries, scenario: Scenario, model: Model, plan: RunPlan
) -> list[dict[str, Any]]:
    """Clause-9 results of each pantograph over the analysis section (9.2–9.4, 10.2, 11.4).

    * Time-domain values (mean, σ, max, min, statistics) from the contact force low-pass
      filtered by ``analysis.filter`` over the whole record, then cut to the section.
    * Band σ (0–5, 5–20, 0–20 Hz) by FFT of the unfiltered force over the section (11.4).
    * Contact loss from the 0–20 Hz force (9.1, the checked value); the share of the raw force
      beside it, informative (it depends on the contact stiffness, docs/validation.md 2.2a).
    * Contact-point height and support displacements filtered like the force (9.1); range of
      the contact point over the longest span of the section, overlaps excluded (10.2);
      maximum uplift at each support of the section attributed to each pantograph, within
      ``analysis.history_window_m`` of its passage
      (:func:`ocl_sim.post.uplift.max_uplift_at_supports`). Where several spans share the
      maximum length (a uniform line) the largest of their ranges is taken, so that the result
      does not depend on which of identical spans comes first.
    """
    flt = scenario.analysis.filter
    dt = series.dt_s

    def lowpass(x: np.ndarray) -> np.ndarray:
        return butterworth_lowpass(x, dt, flt.order, flt.cutoff_Hz, zero_phase=flt.zero_phase)

    section = plan.section_m
    a, b, overlap = _span_table(model, section)
    span_i = longest_plain_span(a, b, overlap) if a.size else None
    sup_in = _section_mask(series.support_x_m, section)
    names = [n for n, keep in zip(series.support_names, sup_in, strict=True) if keep]
    sup_x = series.support_x_m[sup_in]
    sup_w = _filtered_rows(series.support_displacement_m, sup_in, lowpass)
    uplift = None
    if sup_w is not None:
        passage = passage_times_s(
            sup_x,
            plan.distances_m,
            plan.speed_m_s,
            leading_x0_m=plan.leading_x0_m,
            ramp_distance_m=plan.ramp_distance_m,
        )
        window_m = scenario.analysis.history_window_m
        uplift = max_uplift_at_supports(
            series.time_s,
            sup_w,
            passage,
            limit_s=None if window_m is None else window_m / plan.speed_m_s,
            first_step=series.first_step("support")[sup_in],
        )
    labels = support_labels(scenario)
    bands = scenario.analysis.bands
    out = []
    for p in range(series.n_pantographs):
        F = series.contact_force_N[p]
        sel = _section_mask(series.contact_x_m[p], section)
        if sel.sum() < 16:
            raise SolverError(f"pantograph {p + 1} has almost no samples in the analysis section")
        Ff = lowpass(F)
        st = contact_force_statistics(Ff[sel], dt, raw_force_N=F[sel])
        std = band_std(F[sel], dt, list(STANDARD_BANDS_HZ.values()))
        extra = band_std(F[sel], dt, [(bd.low_Hz, bd.high_Hz) for bd in bands])
        h = lowpass(series.contact_point_height_m[p])
        cp_range, per_span = np.nan, np.zeros(0)
        if span_i is not None:
            per_span = contact_point_ranges_m(series.contact_x_m[p][sel], h[sel], a, b)
            longest = (~overlap) & (b - a >= (b[span_i] - a[span_i]) * (1.0 - 1e-9))
            cp_range = float(np.nanmax(per_span[longest]))
        ups = []
        if uplift is not None:
            ups = [
                {"support": n, "x_m": float(x), "uplift_mm": 1e3 * float(u)}
                | ({"label": lab} if (lab := label_of(n, labels)) else {})
                for n, x, u in zip(names, sup_x, uplift.max_uplift_m[p], strict=True)
            ]
        finite = [u["uplift_mm"] for u in ups if np.isfinite(u["uplift_mm"])]
        up = _upward(series, p, h, sel)
        spans = [
            {
                k: getattr(st, k)
                for k in ("x_start_m", "x_end_m", "mean_N", "std_N", "max_N", "min_N")
            }
            for st in span_force_statistics(series.contact_x_m[p][sel], Ff[sel], a, b)
        ]
        out.append(
            {
                "index": p + 1,
                "name": series.pantograph_names[p],
                "mean_N": st.mean_N,
                "median_N": st.median_N,
                "std_N": st.std_N,
                **{k: float(s) for k, s in zip(STANDARD_BANDS_HZ, std, strict=True)},
                "max_N": st.max_N,
                "min_N": st.min_N,
                "stat_max_N": st.statistical_max_N,
                "stat_min_N": st.statistical_min_N,
                "skewness": st.skewness,
                "excess_kurtosis": st.excess_kurtosis,
                "contact_loss_pct": st.contact_loss_percent,
                "contact_loss_unfiltered_pct": st.contact_loss_unfiltered_percent,
                "contact_point_range_mm": 1e3 * cp_range,
                "max_uplift_support_mm": max(finite) if finite else float("nan"),
                "contact_point_range_per_span_mm": (1e3 * per_span).tolist(),
                "uplift_at_supports": ups,
                "bands": [
                    {"low_Hz": bd.low_Hz, "high_Hz": bd.high_Hz, "std_N": float(s)}
                    for bd, s in zip(bands, extra, strict=True)
                ],
                "histogram": {
                    "edges_N": st.histogram_edges_N.tolist(),
                    "counts": st.histogram_counts.tolist(),
                },
                "n_samples": st.n_samples,
                "mean_lowest_stage_mm": _mean_lowest_stage_mm(series, scenario, p, sel),
                "max_contact_point_upward_mm": 1e3 * up.movement_m,
                "max_contact_point_upward_x_m": up.x_m,
                "spans": spans,
                "sections": _section_statistics(model, section, series.contact_x_m[p], Ff, sel, dt),
            }
        )
    return out


#: Fewest samples in a section's stretch for its statistics (σ, percentiles of the histogram).
MIN_SECTION_SAMPLES = 16


def _section_statistics(
    model: Model,
    section: tuple[float, float],
    x_m: np.ndarray,
    force_N: np.ndarray,
    sel: np.ndarray,
    dt_s: float,
) -> list[dict[str, Any]]:
    """Statistics of the filtered force on each section of the line (tension length, rail
    section) within the analysis section; sections with fewer than
    :data:`MIN_SECTION_SAMPLES` samples there are left out."""
    out = []
    for tl in model.tension_lengths:
        if tl.span_start_m.size == 0:
            continue
        a = max(float(tl.span_start_m[0]), section[0])
        b = min(float(tl.span_start_m[-1] + tl.span_length_m[-1]), section[1])
        inside = sel & (x_m >= a) & (x_m <= b)
        if b <= a or inside.sum() < MIN_SECTION_SAMPLES:
            continue
        st = contact_force_statistics(force_N[inside], dt_s)
        out.append(
            {
                "name": tl.name,
                "x_start_m": a,
                "x_end_m": b,
                "n_samples": st.n_samples,
                "mean_N": st.mean_N,
                "std_N": st.std_N,
                "max_N": st.max_N,
                "min_N": st.min_N,
                "stat_max_N": st.statistical_max_N,
                "stat_min_N": st.statistical_min_N,
                "contact_loss_pct": st.contact_loss_percent,
            }
        )
    return out


def _mean_lowest_stage_mm(series: TimeSeries, scenario: Scenario, p: int, sel: np.ndarray) -> float:
    """Mean offset of the chain's lowest mass in the section [mm]; NaN (absent) for a
    transfer-function pantograph (6.2.4), whose states beyond the head are not masses."""
    spec = scenario.pantographs[scenario.operation.train[p].pantograph]
    if spec.is_transfer_function:
        return float("nan")
    return 1e3 * float(series.pantograph_displacement_m[p][-1][sel].mean())


def _upward(series: TimeSeries, p: int, h: np.ndarray, sel: np.ndarray):
    """9.4: the filtered contact-point height ``h`` above the wire's rest height, in section."""
    rest = series.contact_point_rest_height_m
    if rest is None:
        return max_upward_movement(np.zeros(0), np.zeros(0), np.zeros(0))
    return max_upward_movement(series.contact_x_m[p][sel], h[sel], rest[p][sel])


def contact_wire_movement(series: TimeSeries) -> dict[str, Any] | None:
    """9.3: the maximum downward movement of the contact wire over the analysis section.

    From the envelope of the section's contact-wire nodes kept during the run
    (:class:`~ocl_sim.solve.recording.SectionRecord`; unfiltered: filtering as 9.1 would need
    every node's history). None where the series has no envelope.
    """
    if series.envelope_x_m.size == 0:
        return None
    low = lowest_point(series.envelope_x_m, series.envelope_min_m)
    return {
        "max_downward_mm": 1e3 * low.movement_m,
        "x_m": low.x_m,
        "time_s": float(series.envelope_min_time_s[low.index]),
        "wire": series.envelope_wire[low.index],
    }


#: Supports filtered at a time: the filter's work arrays stay a few rows of histories (a
#: whole-line section of 8 km has 168 supports of 120 000 steps each, 160 MB a copy).
_FILTER_ROWS = 16


def _filtered_rows(
    histories: np.ndarray, keep: np.ndarray, lowpass: Callable[[np.ndarray], np.ndarray]
) -> np.ndarray | None:
    """``lowpass(histories[keep])`` (``None`` when nothing is kept), filtered a few rows at a
    time into one output array: the filter treats each row alone, so the result is the same
    to the bit (``tests/unit/run/test_filtered_rows.py``) at a fraction of the memory."""
    rows = np.flatnonzero(keep)
    if rows.size == 0:
        return None
    out = np.empty((rows.size, histories.shape[1]))
    for j in range(0, rows.size, _FILTER_ROWS):
        out[j : j + _FILTER_ROWS] = lowpass(histories[rows[j : j + _FILTER_ROWS]])
    return out
