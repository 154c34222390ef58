"""``index.html`` of a sweep: the summary table, the combined plot of the contact force with
its limits, plots of the chosen metrics against the varied fields, and the cases' advisories
(docs/sweeps.md).

Plain data in (the rows and columns of ``summary.csv`` as :mod:`ocl_sim.batch.table` makes
them), HTML out; rendered with the template ``sweep_index.html``.
"""

from __future__ import annotations

import datetime as dt
import json
import math
import re
from collections.abc import Sequence
from typing import Any

from ocl_sim import __version__
from ocl_sim.report.plots import figure_svg
from ocl_sim.report.sweep_distributions import distributions, worst_samples
from ocl_sim.report.sweep_plots import axis_label, combined_plots, metric_figure
from ocl_sim.report.templating import environment
from ocl_sim.results.contract import Summary

__all__ = ["case_advisories", "metric_plots", "render_index", "x_field_of"]


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _shown(value: Any) -> str:
    """A table cell: a number to 4 significant digits, lists and mappings as compact JSON."""
    if _number(value):
        return f"{value:.4g}" if isinstance(value, float) else str(value)
    if value is None:
        return ""
    if isinstance(value, (dict, list)):
        return json.dumps(value, separators=(",", ":"))
    return str(value)


def x_field_of(rows: list[dict[str, Any]], varied: Sequence[str]) -> str | None:
    """The first varied field whose values are numbers in every row, or None."""
    return next((p for p in varied if all(_number(r[p]) for r in rows)), None)


def grouping_fields(
    rows: list[dict[str, Any]], x_field: str | None, varied: Sequence[str]
) -> list[str]:
    """The varied fields besides ``x_field`` that make separate lines on a plot against it.

    A field that takes one value for each value of ``x_field`` (one ``zip``-ped with it, e.g.
    the mean force set for each speed) moves along the line with x and makes no line of its own;
    so does a field set by the line fields before it (``zip``-ped with one of them: the GWML
    study's line and track, named by its ``description``).
    """
    out: list[str] = []
    for f in varied:
        if f == x_field:
            continue
        seen: dict[str, set[str]] = {}
        for r in rows:
            key = json.dumps([r.get(x_field), *(r.get(g) for g in out)])
            seen.setdefault(key, set()).add(json.dumps(r.get(f)))
        if (x_field is None and not out) or any(len(v) > 1 for v in seen.values()):
            out.append(f)
    return out


def case_advisories(summaries: dict[str, Summary]) -> list[dict[str, Any]]:
    """Each distinct advisory of the cases (``run.advisories``), once, with the cases it
    concerns, in the order the advisories first appear: dicts ``text`` and ``cases``."""
    out: dict[str, list[str]] = {}
    for case, s in summaries.items():
        for text in s.run.advisories:
            out.setdefault(text, []).append(case)
    return [{"text": t, "cases": cases} for t, cases in out.items()]


def _short(path: str) -> str:
    return path.split(".")[-1]


def metric_plots(
    rows: list[dict[str, Any]],
    columns: Sequence[str],
    varied: Sequence[str],
    metrics: Sequence[str],
    x_field: str | None = None,
    panels: Sequence[str] = (),
) -> list[dict]:
    """SVG plots of each metric in ``metrics`` against ``x_field``
    (:func:`~ocl_sim.report.sweep_plots.metric_figure`).

    Parameters
    ----------
    rows, columns, varied, metrics
        As for :func:`render_index`.
    x_field
        The field on the horizontal axis (``sweep.plot_x``); default the first numeric varied
        field not in ``panels``; without one, the case number.
    panels
        Varied fields (``sweep.plot_panels``): one panel per combination of their values.

    The lines of a panel: one per pantograph (where the cases have several) and combination of
    the other varied fields (:func:`grouping_fields`).
    """
    ok = [r for r in rows if r["status"] == "ok" and r["verdict"] != ""]
    if not ok:
        return []
    free = [f for f in varied if f not in panels]
    x_field = x_field or x_field_of(rows, free)
    line_fields = grouping_fields(rows, x_field, free)
    pants = sorted({int(c.split(".")[0][1:]) for c in columns if re.match(r"p\d+\.", c)})
    several = len(pants) > 1
    dims = ["pantograph"] * several + [_short(f) for f in line_fields]
    in_panel: dict[tuple, list[dict]] = {}
    for r in ok:
        in_panel.setdefault(tuple(_shown(r[p]) for p in panels), []).append(r)
    plots = []
    for metric in metrics:
        data = []
        for pk, members in in_panel.items():
            lines: dict[tuple, list[tuple]] = {}
            for r in members:
                x = r[x_field] if x_field else rows.index(r) + 1
                for i in pants:
                    y = r.get(f"p{i}.{metric}")
                    if not (_number(y) and math.isfinite(y)):
                        continue
                    key = (str(i),) * several + tuple(_shown(r[f]) for f in line_fields)
                    lines.setdefault(key, []).append((x, y))
            title = ", ".join(f"{_short(p)}={v}" for p, v in zip(panels, pk, strict=True))
            data.append((title, [(k, *zip(*sorted(pts), strict=True)) for k, pts in lines.items()]))
        x_label = axis_label(x_field or "case")
        fig = metric_figure(data, dims, x_label, axis_label(metric))
        plots.append(
            {
                "metric": axis_label(metric),
                "x": x_label,
                "panels": [t for t, _ in data],
                "svg": figure_svg(fig),
            }
        )
    return plots


def render_index(
    name: str,
    description: str | None,
    base: str,
    rows: list[dict[str, Any]],
    columns: Sequence[str],
    varied: Sequence[str],
    metrics: Sequence[str],
    summaries: dict[str, Summary] | None = None,
    x_field: str | None = None,
    panels: Sequence[str] = (),
    samples: str | None = None,
) -> str:
    """``index.html``: the summary table (every column but ``error``; a row's ``_report`` links
    its case), the combined plot (:func:`ocl_sim.report.sweep_plots.combined_plots`),
    :func:`metric_plots` and the advisories of the cases (:func:`case_advisories`); for random
    samples, instead of the plots against the varied fields, the distributions of the metrics
    and each check's worst sample (:mod:`ocl_sim.report.sweep_distributions`).

    Parameters
    ----------
    name, description
        The sweep's (``sweep.name``, ``sweep.description``).
    base
        The base scenario file, as shown.
    rows, columns
        The rows and columns of ``summary.csv``.
    varied, metrics
        The fields that take more than one value, the metrics to plot (``sweep.plots``).
    summaries
        The summary of each case that has one, by case id (limits and advisories).
    x_field, panels
        ``sweep.plot_x`` and ``sweep.plot_panels`` (:func:`metric_plots`); the combined plot
        is drawn against the same field.
    samples
        The field of the random samples (``SweepSpec.sample_field``), or None.
    """
    shown = [c for c in columns if c != "error"]
    summaries = summaries or {}
    x_field = x_field or x_field_of(rows, [f for f in varied if f not in panels])
    others = grouping_fields(rows, x_field, varied)
    mc = samples is not None and samples in varied
    return (
        environment()
        .get_template("sweep_index.html")
        .render(
            sweep={"name": name, "description": description},
            base=base,
            n_cases=len(rows),
            n_errors=sum(1 for r in rows if r["status"] == "error"),
            columns=shown,
            rows=[
                {
                    "case": r["case"],
                    "report": r["_report"],
                    "status": r["status"],
                    "verdict": r["verdict"],
                    "cells": [_shown(r.get(c)) for c in shown],
                    "error": r["error"],
                }
                for r in rows
            ],
            plots=[] if mc else metric_plots(rows, columns, varied, metrics, x_field, panels),
            combined=[] if mc else combined_plots(rows, x_field, summaries, others),
            samples=samples if mc else None,
            distributions=distributions(rows, columns, varied, metrics, samples) if mc else [],
            worst=worst_samples(rows, varied, samples, summaries) if mc else [],
            advisories=case_advisories(summaries),
            tool=f"ocl-sim {__version__}",
            date=dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        )
    )
