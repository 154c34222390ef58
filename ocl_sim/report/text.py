"""``report.txt``: the plain-text table of a run's results and checks.

Read from ``summary.json`` alone (docs/results.md), so it can be written again from a run folder.
:data:`TEXT_FIGURES` names the clause-9 outputs in order; ``--check-convergence``
(:mod:`ocl_sim.batch.convergence`) takes its labels from it.
"""

from __future__ import annotations

from typing import Any

from ocl_sim.assess.checks import (
    PRECISION_RULE,
    check_counts,
    shown_decimals,
    verdict,
    with_strict,
)

__all__ = ["TEXT_FIGURES", "report_text"]

#: The clause-9 outputs of ``report.txt``, in order (summary key, label); ``convergence.py``
#: takes its labels from here.
TEXT_FIGURES: tuple[tuple[str, str], ...] = (
    ("mean_N", "F_m [N]"),
    ("std_N", "sigma [N]"),
    ("std_0_5_N", "sigma 0-5 Hz [N]"),
    ("std_5_20_N", "sigma 5-20 Hz [N]"),
    ("std_0_20_N", "sigma 0-20 Hz [N]"),
    ("max_N", "max [N]"),
    ("min_N", "min [N]"),
    ("stat_max_N", "F_m+3sigma [N]"),
    ("stat_min_N", "F_m-3sigma [N]"),
    ("skewness", "skewness"),
    ("excess_kurtosis", "excess kurtosis"),
    ("contact_loss_pct", "contact loss [%]"),
    ("contact_point_range_mm", "contact point range [mm]"),
    ("max_uplift_support_mm", "max uplift support [mm]"),
)


def report_text(summary: dict[str, Any]) -> str:
    """A plain-text table of the results and checks (the HTML report has its own issue)."""
    lines = [
        f"scenario {summary['scenario']}  speed {summary['speed_kmh']:g} km/h  "
        f"section {summary['analysis_section_m'][0]:g}-{summary['analysis_section_m'][1]:g} m",
        f"filter: {summary['filter']['note']}",
        "",
        f"{'quantity':<24}"
        + "".join(f"{'pantograph ' + str(p['index']):>16}" for p in summary["pantographs"]),
    ]
    for k, label in TEXT_FIGURES:
        lines.append(f"{label:<24}" + "".join(f"{p[k]:>16.2f}" for p in summary["pantographs"]))
    if summary["checks"]:
        lines += [
            "",
            f"{'check':<24}{'pant':>5}{'value':>10}{'compared':>10}{'range':>20}  "
            f"{'printed':<9}strict",
        ]
        for c in map(with_strict, summary["checks"]):
            rng = f"{c['lower']:g} to {c['upper']:g}"
            value = "nan" if c["value"] is None else f"{c['value']:.2f}"
            shown = "nan" if c["shown"] is None else f"{c['shown']:.{shown_decimals(c)}f}"
            rounded_only = c["passed"] and not c["passed_strict"]
            mark = "  <- passes only at printed precision" if rounded_only else ""
            lines.append(
                f"{c['quantity']:<24}{c['pantograph']:>5}{value:>10}{shown:>10}{rng:>20}  "
                f"{'pass' if c['passed'] else 'FAIL':<9}{'pass' if c['passed_strict'] else 'FAIL'}"
                + mark
            )
        lines += ["", PRECISION_RULE]
    lines += ["", f"verdict: {summary['verdict']}"]
    reasons = summary.get("untrustworthy_reasons") or []
    if reasons:
        lines[-1] += " (the results cannot be trusted; the checks above do not count)"
        lines += [f"  untrustworthy: {r}" for r in reasons]
        return "\n".join(lines) + "\n"
    counts = check_counts(summary["checks"])
    if counts["checks_passed_strict"] != counts["checks_passed"]:
        lines[-1] += (
            f" ({counts['checks_passed']}/{counts['checks_total']} checks at printed precision); "
            f"strict: {verdict(summary['checks'], strict=True)} "
            f"({counts['checks_passed_strict']}/{counts['checks_total']})"
        )
    return "\n".join(lines) + "\n"
