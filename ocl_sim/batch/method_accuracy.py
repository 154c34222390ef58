"""How far a certify run's clause-9 values lie from the pinned reference: the accuracy of a
solver method against the reference method (issue 19, item 2; docs/dynamic.md "The window
method").

For every dynamic case of the suite and every pantograph, the largest departure from
``tests/reference/validation.json`` (the direct method's pinned output) of each class of
clause-9 value, divided by the tolerance the project sets for a method other than the reference
(issue 19): σ and the band σ within 0.5 % (relative), F_m within 0.1 N, the extremes (max, min,
statistical max and min) within 1 N, the uplift (at every support of the section and its
maximum) within 0.5 mm. A ratio below 1 is within the tolerance.
"""

from __future__ import annotations

from typing import Any

__all__ = ["CLASSES", "departures"]

#: Class of value → (keys of a pantograph's results, relative?, tolerance) — issue 19, item 2.
CLASSES: dict[str, tuple[tuple[str, ...], bool, float]] = {
    "sigma": (("std_N", "std_0_5_N", "std_5_20_N", "std_0_20_N"), True, 0.005),
    "mean": (("mean_N",), False, 0.1),
    "extremes": (("max_N", "min_N", "stat_max_N", "stat_min_N"), False, 1.0),
    "uplift": (("max_uplift_support_mm",), False, 0.5),
}


def _ratios(ref: dict[str, Any], cur: dict[str, Any]) -> dict[str, tuple[float, str]]:
    out = {}
    for name, (keys, relative, tol) in CLASSES.items():
        worst, where = 0.0, ""
        for k in keys:
            a, b = ref.get(k), cur.get(k)
            if a is None or b is None:
                continue
            d = abs(b - a) / (abs(a) if relative else 1.0) / tol
            if d > worst:
                worst, where = d, k
        if name == "uplift":
            ups = {u["support"]: u["uplift_mm"] for u in cur.get("uplift_at_supports_mm", [])}
            for u in ref.get("uplift_at_supports_mm", []):
                if u["support"] in ups:
                    d = abs(ups[u["support"]] - u["uplift_mm"]) / tol
                    if d > worst:
                        worst, where = d, f"uplift at {u['support']}"
        out[name] = (worst, where)
    return out


def departures(reference: dict[str, Any], current: dict[str, Any]) -> list[dict[str, Any]]:
    """One row per dynamic case and pantograph of ``reference`` (the pinned file's content)
    found in ``current`` (:func:`ocl_sim.batch.reference.extract` of a certify run):
    ``{"case", "pantograph", <class>: (departure / tolerance, the value that departs most)}``.
    A case of the reference missing from ``current`` is a row with ``"missing": True``."""
    rows: list[dict[str, Any]] = []
    for case, r in reference["cases"].items():
        if r.get("kind") == "static":
            continue
        c = current["cases"].get(case)
        if c is None:
            rows.append({"case": case, "pantograph": None, "missing": True})
            continue
        for p_ref, p_cur in zip(r["pantographs"], c["pantographs"], strict=True):
            rows.append({"case": case, "pantograph": p_ref["index"], **_ratios(p_ref, p_cur)})
    return rows
