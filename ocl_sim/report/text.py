"""``report.txt``: the plain-text table of a run's results and checks.

Read from ``summary.json`` alone (docs/results.md), so it can be written again from a run folder.
:data:`TEXT_FIGURES` names the clause-9 outputs in order; ``--check-convergence``
(:mod:`ocl_sim.batch.convergence`) takes its labels from it.
"""

from __future__ import annotations

from ocl_sim.assess.acceptance import ACCEPTANCE_NOTE
from ocl_sim.assess.checks import PRECISION_RULE, shown_decimals
from ocl_sim.results.contract import Summary

__all__ = ["INFORMATIVE_NOTE", "TEXT_FIGURES", "number_text", "report_text", "report_title"]

#: What the limit of a check marked informative is (``Check.informative``), as both reports
#: say it after the word "informative".
INFORMATIVE_NOTE = (
    "the limit is an EN 50367 value quoted second-hand by our sources "
    "(ocl_sim/standards/en50367.yaml), not read from the standard itself."
)

#: The clause-9 outputs of ``report.txt``, in order (summary key, label); ``convergence.py``
#: takes its labels from here.
TEXT_FIGURES: tuple[tuple[str, str], ...] = (
    ("mean_N", "F_m [N]"),
    ("median_N", "median [N]"),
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


def number_text(v: float | None, spec: str) -> str:
    """``v`` formatted by ``spec``; ``None`` (a value that was not finite: ``null`` in
    ``summary.json``) as ``nan``, as the float would print."""
    return format(float("nan") if v is None else v, spec)


def report_title(target: str | None) -> str:
    """The report's title for the run's dynamic target (``Summary.target``): "Assessment
    report" for the acceptance of a line, "Validation report" for the standard's cases
    (``reference_model``, ``line_test``) and for ``none`` or an older summary without it."""
    return "Assessment report" if target == "acceptance" else "Validation report"


def report_text(summary: Summary) -> str:
    """A plain-text table of the results and checks (the HTML one: report/run.py)."""
    s = summary
    section = s.analysis_section_m
    lines = [
        f"{report_title(s.target)} — {s.scenario}",
        "",
        f"scenario {s.scenario}  speed {s.speed_kmh:g} km/h  "
        f"section {section[0]:g}-{section[1]:g} m",
        f"filter: {s.filter.note}",
        "",
        f"{'quantity':<24}" + "".join(f"{'pantograph ' + str(p.index):>16}" for p in s.pantographs),
    ]
    for k, label in TEXT_FIGURES:
        values = (number_text(getattr(p, k), ">16.2f") for p in s.pantographs)
        lines.append(f"{label:<24}" + "".join(values))
    if s.checks:
        lines += [
            "",
            f"{'check':<24}{'pant':>5}{'value':>10}{'compared':>10}{'range':>20}  "
            f"{'printed':<9}strict",
        ]
        for c in s.checks:
            rng = f"{number_text(c.lower, 'g')} to {number_text(c.upper, 'g')}"
            value = "nan" if c.value is None else f"{c.value:.2f}"
            shown = "nan" if c.shown is None else f"{c.shown:.{shown_decimals(c)}f}"
            rounded_only = c.passed and not c.passed_strict
            mark = "  <- passes only at printed precision" if rounded_only else ""
            mark += "  (informative)" if c.informative else ""
            lines.append(
                f"{c.quantity:<24}{c.pantograph:>5}{value:>10}{shown:>10}{rng:>20}  "
                f"{'pass' if c.passed else 'FAIL':<9}{'pass' if c.passed_strict else 'FAIL'}" + mark
            )
        acceptance = s.target == "acceptance"
        lines += ["", ACCEPTANCE_NOTE if acceptance else PRECISION_RULE]
        if any(c.informative for c in s.checks):
            lines.append(f"informative: {INFORMATIVE_NOTE}")
    lines += ["", f"verdict: {s.verdict}"]
    if s.untrustworthy_reasons:
        lines[-1] += " (the results cannot be trusted; the checks above do not count)"
        lines += [f"  untrustworthy: {r}" for r in s.untrustworthy_reasons]
        return "\n".join(lines) + "\n"
    if s.checks_passed_strict != s.checks_passed:
        lines[-1] += (
            f" ({s.checks_passed}/{s.checks_total} checks at printed precision); "
            f"strict: {s.verdict_strict} ({s.checks_passed_strict}/{s.checks_total})"
        )
    return "\n".join(lines) + "\n"
