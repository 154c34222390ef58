"""The pass/fail rules of a run: Tables A.6–A.8 (reference models), Table 2 with Annex B
(line tests) and the verdict.

* Reference models (clause 11.4): :func:`assess` compares each quantity with its range at the
  precision the table prints it (:func:`compare_reference`, :data:`PRECISION_RULE`).
* Line tests (clause 10.2): :func:`assess_line_test`, measured value ± the tolerance of
  Table 2; uplift at labelled masts by :func:`labelled_uplift_mm`.
* :func:`verdict` and :func:`check_counts` sum the checks up; :func:`with_strict` and
  :func:`shown_decimals` read checks of older ``summary.json`` files too (report, batch).

Checks are plain dicts (``summary.json`` ``checks``, docs/results.md); results in are the
``pantographs`` entries of :func:`ocl_sim.run.postprocess.postprocess`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ocl_sim.assess.acceptance import assess_acceptance
from ocl_sim.results.contract import Check
from ocl_sim.spec.scenario import Scenario
from ocl_sim.standards.dynamic_tables import (
    dynamic_accuracy,
    reference_ranges,
    reference_ranges_header,
)
from ocl_sim.standards.line_tests import line_test

__all__ = [
    "PRECISION_RULE",
    "REFERENCE_KEYS",
    "UNTRUSTWORTHY",
    "assess",
    "assess_line_test",
    "check_counts",
    "compare_reference",
    "labelled_uplift_mm",
    "shown_decimals",
    "verdict",
    "with_strict",
]

#: How a check's value is compared (report.txt, report.html, ``ocl run``).
PRECISION_RULE = (
    "Values are compared with the ranges of Tables A.6-A.8 at the precision the table prints "
    "them (a range printed \"71 to 86\" holds values that round to 71...86); 'strict' compares "
    "the unrounded value. The verdict is the comparison at printed precision; the contact loss "
    "and line-test checks (measured value +- Table 2 tolerance) are not rounded."
)
#: Summary key of each quantity of Tables A.6–A.8 (``ocl_sim.standards.dynamic_tables``).
REFERENCE_KEYS = {
    "mean_force_N": "mean_N",
    "sigma_N": "std_N",
    "sigma_0_5Hz_N": "std_0_5_N",
    "sigma_5_20Hz_N": "std_5_20_N",
    "max_force_N": "max_N",
    "min_force_N": "min_N",
    "contact_point_range_mm": "contact_point_range_mm",
    "max_uplift_support_mm": "max_uplift_support_mm",
    "contact_loss_pct": "contact_loss_pct",
}


def _printed_decimals(*values: float) -> int:
    for d in range(4):
        if all(abs(round(v, d) - v) < 1e-9 for v in values):
            return d
    return 4


def compare_reference(quantity: str, value: float, lower: float, upper: float) -> dict[str, Any]:
    """One value against its range of Tables A.6–A.8, at the printed precision and strictly.

    ``shown``: the value at the precision the table prints the range with (86.32 against
    "71 to 86" shows as 86); ``passed``: ``lower ≤ shown ≤ upper``, the verdict's basis (a range
    printed to whole newtons states the value to that precision); ``passed_strict``:
    ``lower ≤ value ≤ upper`` without rounding. The contact loss is not rounded: it must not
    exceed the printed value (``shown`` = value, both verdicts the same).
    """
    finite = bool(np.isfinite(value))
    if quantity == "contact_loss_pct":
        passed = bool(finite and value <= upper)
        return {"shown": value, "passed": passed, "passed_strict": passed}
    shown = round(value, _printed_decimals(lower, upper)) if finite else value
    return {
        "shown": shown,
        "passed": bool(finite and lower <= shown <= upper),
        "passed_strict": bool(finite and lower <= value <= upper),
    }


def with_strict(check: dict[str, Any]) -> dict[str, Any]:
    """A check with ``shown`` and ``passed_strict``, also one of an older ``summary.json``.

    Checks written before these keys existed get them from ``value``/``lower``/``upper``: a
    reference-model check (clause "…, Table A.6–A.8") is rounded as in :func:`assess`, a
    contact loss or line-test check is compared without rounding (``passed_strict`` =
    ``passed``). ``value`` ``None`` (NaN written as ``null``) fails strictly.
    """
    if "shown" in check and "passed_strict" in check:
        return check
    value, lo, hi = check.get("value"), check.get("lower"), check.get("upper")
    rounded = check.get("quantity") != "contact_loss_pct" and "Table A." in str(
        check.get("clause", "")
    )
    if value is None or lo is None or hi is None or not rounded:
        extra = {"shown": value, "passed_strict": bool(check.get("passed"))}
    else:
        cmp = compare_reference(str(check["quantity"]), float(value), float(lo), float(hi))
        extra = {"shown": cmp["shown"], "passed_strict": cmp["passed_strict"]}
    return {**check, **{k: check.get(k, v) for k, v in extra.items()}}


def shown_decimals(check: Check) -> int:
    """Decimals to print ``check.shown`` with: the range's (Tables A.6–A.8), else 2."""
    lo, hi = check.lower, check.upper
    if check.quantity != "contact_loss_pct" and "Table A." in check.clause:
        if lo is not None and hi is not None:
            return _printed_decimals(lo, hi)
    return 2


def check_counts(checks: list[dict[str, Any]]) -> dict[str, int]:
    """``checks_total``, ``checks_passed`` (at printed precision) and ``checks_passed_strict``."""
    full = [with_strict(c) for c in checks]
    return {
        "checks_total": len(full),
        "checks_passed": sum(1 for c in full if c["passed"]),
        "checks_passed_strict": sum(1 for c in full if c["passed_strict"]),
    }


def assess(results: list[dict[str, Any]], scenario: Scenario) -> list[dict[str, Any]]:
    """Checks of the results against the scenario's dynamic validation target.

    Reference models (Table 3 → Tables A.6–A.8, clause 11.4): each quantity of each pantograph
    must lie within the range; the value is compared at the precision the table prints (a
    range printed "169" holds 168.5 ≤ F_m < 169.5), except the contact loss, which must not
    exceed the printed value; the strict comparison without rounding is kept beside it
    (:func:`compare_reference`). Line tests (Tables B.40, B.47 with the tolerances of Table 2,
    clause 10.2): see :func:`assess_line_test`. Acceptance of a line (EN 50367 per our sources,
    informative): :func:`ocl_sim.assess.acceptance.assess_acceptance`. No target: ``[]``.

    Returns
    -------
    list of dict
        ``{"quantity", "pantograph", "value", "shown", "lower", "upper", "passed",
        "passed_strict", "clause"}``: ``shown`` is the value compared (at the printed
        precision), ``passed`` the verdict's basis, ``passed_strict`` the comparison of
        ``value`` itself.
    """
    target = scenario.validation.dynamic
    if target.kind == "acceptance":
        return assess_acceptance(results, scenario)
    if target.kind == "line_test":
        return assess_line_test(results, target.table)
    if target.kind != "reference_model":
        return []
    ranges = reference_ranges(target.combination_id)
    header = reference_ranges_header(target.combination_id)
    checks = []
    for res in results:
        rng = ranges.get(res["index"])
        if rng is None:
            continue
        for quantity, (lo, hi) in rng.items():
            key = REFERENCE_KEYS.get(quantity)
            if key is None:
                continue
            value = float(res[key])
            cmp = compare_reference(quantity, value, lo, hi)
            checks.append(
                {
                    "quantity": quantity,
                    "pantograph": res["index"],
                    "value": value,
                    "shown": cmp["shown"],
                    "lower": lo,
                    "upper": hi,
                    "passed": cmp["passed"],
                    "passed_strict": cmp["passed_strict"],
                    "clause": f"{header.clause}, Table {header.table}",
                }
            )
    return checks


#: Summary key of each line-test quantity that Table 2 gives a tolerance for.
_LINE_TEST_SIGMA_KEYS = {
    "sigma_N": "std_N",
    "sigma_0_5Hz_N": "std_0_5_N",
    "sigma_5_20Hz_N": "std_5_20_N",
    "sigma_0_20Hz_N": "std_0_20_N",
}


def assess_line_test(results: list[dict[str, Any]], table: str) -> list[dict[str, Any]]:
    """Checks against measured values (10.2): ``lower``/``upper`` = measured ± Table 2.

    F_m ± 2.5 N; σ (time domain and the three FFT bands) ± 20 %; maximum uplift at the
    support −10/+20 mm (B.40 ``max_uplift_mm``: the largest over the section's supports;
    B.47 ``uplift_M13_mm``, ``uplift_M14_mm``: at the supports labelled ``M13``, ``M14`` in
    the scenario, ``SupportSpec.label``). Rows the table marks "not used for validation"
    (extremes, contact loss) are not checked.
    """
    lt = line_test(table)
    tol = dynamic_accuracy()
    clause = f"{tol.clause}, Table {tol.table} (measured: Table {lt.table})"
    checks = []
    for res in results:
        p = res["index"]
        rows: list[tuple[str, str, float, float]] = []
        for quantity, q in lt.quantities.items():
            if not q.used_for_validation or p > len(q.values):
                continue
            measured = q.values[p - 1]
            if quantity == "mean_force_N":
                rows.append(
                    (quantity, "mean_N", measured - tol.mean_force_N, measured + tol.mean_force_N)
                )
            elif quantity in _LINE_TEST_SIGMA_KEYS:
                d = tol.sigma_relative * measured
                rows.append((quantity, _LINE_TEST_SIGMA_KEYS[quantity], measured - d, measured + d))
            elif quantity == "max_uplift_mm":
                lo, hi = tol.max_uplift_at_support_mm
                rows.append((quantity, "max_uplift_support_mm", measured + lo, measured + hi))
            elif quantity.startswith("uplift_") and quantity.endswith("_mm"):
                lo, hi = tol.max_uplift_at_support_mm
                rows.append((quantity, quantity, measured + lo, measured + hi))
        for quantity, key, lo, hi in rows:
            value = float(res[key]) if key in res else labelled_uplift_mm(res, key)
            passed = bool(np.isfinite(value) and lo <= value <= hi)
            checks.append(
                {
                    "quantity": quantity,
                    "pantograph": p,
                    "value": value,
                    "shown": value,  # not rounded: the limits are measured ± tolerance
                    "lower": lo,
                    "upper": hi,
                    "passed": passed,
                    "passed_strict": passed,
                    "clause": clause,
                }
            )
    return checks


def labelled_uplift_mm(res: dict[str, Any], quantity: str) -> float:
    """Largest uplift at the support(s) labelled as in ``uplift_<label>_mm`` (NaN if none).

    A label on no support of the analysis section gives NaN, so its check fails visibly.
    """
    label = quantity[len("uplift_") : -len("_mm")]
    vals = [u["uplift_mm"] for u in res.get("uplift_at_supports", []) if u.get("label") == label]
    return max(vals) if vals else float("nan")


#: Verdict of a run whose results fail the sanity check of
#: :func:`ocl_sim.assess.plausibility.result_sanity_reasons`
#: (exit status 3, :attr:`ocl_sim.run.run.RunResult.exit_code`).
UNTRUSTWORTHY = "untrustworthy"


def verdict(checks: list[dict[str, Any]], strict: bool = False, reasons: Sequence[str] = ()) -> str:
    """``"untrustworthy"`` with sanity reasons, ``"none"`` without checks, else pass or fail.

    ``strict``: by ``passed_strict`` (no rounding to the printed precision) instead of
    ``passed``, the basis of the run's verdict. ``reasons``: why the results cannot be trusted
    (:func:`ocl_sim.assess.plausibility.result_sanity_reasons`); any reason makes the verdict
    :data:`UNTRUSTWORTHY` whatever the checks say — such results neither pass nor fail.
    """
    if reasons:
        return UNTRUSTWORTHY
    if not checks:
        return "none"
    if strict:
        return "pass" if all(with_strict(c)["passed_strict"] for c in checks) else "fail"
    return "pass" if all(c["passed"] for c in checks) else "fail"
