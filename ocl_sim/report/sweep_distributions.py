"""The Monte Carlo part of a sweep's ``index.html`` (docs/sweeps.md, "Monte Carlo"): the
distribution of each metric over the random samples, and the sample that is worst for each check.

The samples are the values of the sweep's sample field (``sweep.monte_carlo`` or
``sweep.samples``: e.g. the seed of the line's geometric defects); the other varied fields make
groups, each with its own distribution. Statistics per group, pantograph and metric: the number
of samples, mean, standard deviation (``n − 1``), the 5th and 95th percentiles (linear
interpolation between order statistics, numpy's default: with ``n`` samples sorted
``x₍₀₎ … x₍ₙ₋₁₎``, ``P(q) = x at rank q(n − 1)/100``), minimum and maximum. A check's worst
sample is the one with the least margin to the check's range, ``min(value − lower, upper −
value)`` over the given limits.

Plain data in (the rows of ``summary.csv``, the cases' summaries), plain data and inline SVG
out.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Sequence
from typing import Any

import numpy as np

from ocl_sim.report.plots import colour, figure_svg, plt
from ocl_sim.report.sweep_plots import axis_label
from ocl_sim.results.contract import Summary

__all__ = ["check_margin", "distributions", "sample_statistics", "worst_samples"]

#: Percentiles of the distribution tables [%].
PERCENTILES = (5.0, 95.0)


def _finite(value: Any) -> bool:
    return (
        isinstance(value, (int, float))
        and not isinstance(value, bool)
        and math.isfinite(float(value))
    )


def sample_statistics(values: Sequence[float]) -> dict[str, float | int]:
    """``n``, ``mean``, ``std`` (``n − 1``), ``p5``, ``p95``, ``min``, ``max`` of the samples."""
    x = np.asarray(values, dtype=float)
    lo, hi = np.percentile(x, PERCENTILES)
    return {
        "n": int(x.size),
        "mean": float(x.mean()),
        "std": float(x.std(ddof=1)) if x.size > 1 else float("nan"),
        "p5": float(lo),
        "p95": float(hi),
        "min": float(x.min()),
        "max": float(x.max()),
    }


def _groups(
    rows: list[dict[str, Any]], varied: Sequence[str], sample_field: str
) -> dict[str, list[dict[str, Any]]]:
    """The completed rows by combination of the varied fields other than the samples'."""
    others = [f for f in varied if f != sample_field]
    out: dict[str, list[dict[str, Any]]] = {}
    for r in rows:
        if r["status"] != "ok" or r["verdict"] == "":
            continue
        label = ", ".join(f"{f.split('.')[-1]}={json.dumps(r[f])}" for f in others)
        out.setdefault(label, []).append(r)
    return out


def _histogram_svg(metric: str, series: list[tuple[str, np.ndarray]]) -> str:
    """Step histograms of one metric, one per group and pantograph, on common bins."""
    every = np.concatenate([v for _, v in series])
    edges = np.histogram_bin_edges(every, bins=min(30, max(5, int(np.sqrt(every.size)) + 1)))
    fig, ax = plt.subplots(figsize=(6.0, 3.2))
    for k, (label, v) in enumerate(series):
        ax.hist(v, bins=edges, histtype="step", linewidth=1.4, color=colour(k), label=label)
        ax.axvline(float(v.mean()), color=colour(k), linestyle="--", linewidth=0.9)
    ax.ticklabel_format(axis="x", useOffset=False)
    ax.set_xlabel(axis_label(metric))
    ax.set_ylabel("samples")
    ax.grid(alpha=0.3)
    if len(series) > 1 or series[0][0]:
        ax.legend(fontsize="small")
    fig.tight_layout()
    return figure_svg(fig)


def distributions(
    rows: list[dict[str, Any]],
    columns: Sequence[str],
    varied: Sequence[str],
    metrics: Sequence[str],
    sample_field: str,
) -> list[dict[str, Any]]:
    """Per metric: a histogram over the samples (each group and pantograph one step line, its
    mean dashed) and the statistics of :func:`sample_statistics` per group and pantograph.

    Returns
    -------
    list of dict
        ``metric`` (label), ``svg``, ``rows`` (dicts ``group``, ``pantograph`` and the
        statistics); metrics without any finite value are left out.
    """
    pants = sorted({int(c.split(".")[0][1:]) for c in columns if re.match(r"p\d+\.", c)})
    groups = _groups(rows, varied, sample_field)
    out = []
    for metric in metrics:
        series, table = [], []
        for label, members in groups.items():
            for i in pants:
                v = [
                    float(r[f"p{i}.{metric}"]) for r in members if _finite(r.get(f"p{i}.{metric}"))
                ]
                if not v:
                    continue
                name = ", ".join(x for x in (f"p{i}" if len(pants) > 1 else "", label) if x)
                series.append((name, np.array(v)))
                table.append({"group": label, "pantograph": i} | sample_statistics(v))
        if series:
            out.append(
                {"metric": axis_label(metric), "svg": _histogram_svg(metric, series), "rows": table}
            )
    return out


def check_margin(check: Any) -> float:
    """``min(value − lower, upper − value)`` over the check's finite limits; NaN without."""
    margins = []
    if _finite(check.value) and _finite(check.lower):
        margins.append(float(check.value) - float(check.lower))
    if _finite(check.value) and _finite(check.upper):
        margins.append(float(check.upper) - float(check.value))
    return min(margins) if margins else float("nan")


def worst_samples(
    rows: list[dict[str, Any]],
    varied: Sequence[str],
    sample_field: str,
    summaries: dict[str, Summary],
) -> list[dict[str, Any]]:
    """For each group and check (quantity, pantograph): the sample with the least margin.

    Returns
    -------
    list of dict
        ``group``, ``quantity``, ``pantograph``, ``clause``, ``case`` (its id), ``sample``
        (the sample field's value), ``value``, ``lower``, ``upper``, ``margin``, ``passed``,
        ``failed`` (samples failing the check) and ``n`` (samples with the check).
    """
    out = []
    for label, members in _groups(rows, varied, sample_field).items():
        worst: dict[tuple[str, int], dict[str, Any]] = {}
        for r in members:
            s = summaries.get(r["case"])
            if s is None:
                continue
            for c in s.checks:
                key = (c.quantity, int(c.pantograph))
                m = check_margin(c)
                if not math.isfinite(m):
                    continue
                w = worst.setdefault(key, {"failed": 0, "n": 0, "margin": math.inf})
                w["n"] += 1
                w["failed"] += 0 if c.passed else 1
                if m < w["margin"]:
                    w.update(
                        margin=m,
                        case=r["case"],
                        sample=r[sample_field],
                        value=c.value,
                        lower=c.lower,
                        upper=c.upper,
                        passed=c.passed,
                        clause=c.clause,
                    )
        for (quantity, pantograph), w in worst.items():
            out.append({"group": label, "quantity": quantity, "pantograph": pantograph} | w)
    return out
