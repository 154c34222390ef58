"""Acceptance of a line (``validation.dynamic: {kind: acceptance}``): the EN 50367 values our
sources quote, per pantograph, as checks in the form of the validation checks.

The limits are in ``ocl_sim/standards/en50367.yaml`` with their source and location; all are
informative (quoted second-hand, docs/acceptance.md). Per pantograph, over the analysis section:

* ``mean_force_N``: F_m ≤ the maximum mean force of the speed (AC law of source 003,
  eq. 3.1; no DC law in our sources: no check for DC, an advisory says so);
* ``sigma_N``: σ ≤ 0.3·F_m;
* ``max_force_N``: F_max ≤ 350 N;
* ``stat_min_force_N``: F_m − 3σ > 0 (strict);
* ``contact_loss_pct``: ≤ 0.1 % up to 250 km/h, 0.2 % above;
* ``max_uplift_support_mm``: 2 × the largest uplift at the section's supports ≤ the steady
  arm's ``uplift_clearance_mm`` (the smallest of the section's arms), where the scenario gives one.
"""

from __future__ import annotations

import math
from typing import Any

from ocl_sim.spec.scenario import Scenario
from ocl_sim.standards.en50367 import (
    contact_loss_limit_pct,
    en50367_criteria,
    max_mean_force_N,
)

__all__ = ["ACCEPTANCE_NOTE", "acceptance_advisories", "assess_acceptance", "support_clearances_mm"]

#: What the report says of the acceptance checks (report.html, report.txt).
ACCEPTANCE_NOTE = (
    "Acceptance values of EN 50367 as quoted by our sources (informative: the EN 50367 text "
    "is not held; ocl_sim/standards/en50367.yaml gives each value's source and location)."
)


def support_clearances_mm(scenario: Scenario) -> dict[str, float]:
    """The steady arm's ``uplift_clearance_mm`` of each support, by support name.

    Names ``<tension length>/<support number>`` as the uplift results
    (:func:`ocl_sim.run.geometry.support_points`; a ``/cw2`` arm shares its support's value).
    A support with its own ``steady_arm`` takes that arm's clearance; the others the catenary's.
    Supports without a clearance are not in the mapping.
    """
    cat = scenario.catenary
    if cat is None:
        return {}  # a rigid rail has no steady arms whose clearance limits the uplift
    default = cat.steady_arm.uplift_clearance_mm
    out: dict[str, float] = {}
    for tl in cat.tension_lengths or ():
        for i, s in enumerate(getattr(tl, "supports", None) or ()):
            arm = s.steady_arm or cat.steady_arm
            if arm.uplift_clearance_mm is not None:
                out[f"{tl.name}/{i + 1}"] = float(arm.uplift_clearance_mm)
    return {"*": float(default)} | out if default is not None else out


def _clearance_of(name: str, clearances: dict[str, float]) -> float | None:
    base = name.rsplit("/cw", 1)[0] if "/cw" in name else name
    return clearances.get(base, clearances.get("*"))


def _check(quantity: str, p: int, value: float, lo, hi, passed: bool, where: str) -> dict:
    return {
        "quantity": quantity,
        "pantograph": p,
        "value": value,
        "shown": value,
        "lower": lo,
        "upper": hi,
        "passed": bool(passed),
        "passed_strict": bool(passed),
        "clause": f"EN 50367 (informative), {where}",
        "informative": True,
    }


def assess_acceptance(results: list[dict[str, Any]], scenario: Scenario) -> list[dict[str, Any]]:
    """The acceptance checks of every pantograph (see the module's list).

    Parameters
    ----------
    results
        The ``pantographs`` entries of :func:`ocl_sim.run.postprocess.postprocess`.
    scenario
        The scenario: its speed, the target's ``system`` and the steady arms' clearances.

    Returns
    -------
    list of dict
        Checks ``{"quantity", "pantograph", "value", "shown", "lower", "upper", "passed",
        "passed_strict", "clause", "informative"}``; not rounded (``shown`` = ``value``). A
        non-finite value fails. ``max_uplift_support_mm``: ``value`` is the largest uplift,
        ``upper`` the clearance divided by the factor 2 (the uplift allowed).
    """
    crit = en50367_criteria()
    loc = crit.locations or {}
    v = float(scenario.operation.speed_kmh)
    system = getattr(scenario.validation.dynamic, "system", "AC")
    clearances = support_clearances_mm(scenario)
    checks = []
    for res in results:
        p = int(res["index"])
        mean, std = float(res["mean_N"]), float(res["std_N"])
        fin = math.isfinite
        if system == crit.mean_force_system:
            hi = max_mean_force_N(v)
            checks.append(
                _check(
                    "mean_force_N",
                    p,
                    mean,
                    None,
                    hi,
                    fin(mean) and mean <= hi,
                    f"max. mean force at {v:g} km/h, {loc.get('mean_force_max', '')}",
                )
            )
        hi = crit.sigma_max_factor * mean
        checks.append(
            _check(
                "sigma_N",
                p,
                std,
                None,
                hi,
                fin(std) and fin(hi) and std <= hi,
                f"sigma <= {crit.sigma_max_factor:g} F_m, {loc.get('sigma_max', '')}",
            )
        )
        fmax = float(res["max_N"])
        checks.append(
            _check(
                "max_force_N",
                p,
                fmax,
                None,
                crit.max_force_N,
                fin(fmax) and fmax <= crit.max_force_N,
                loc.get("max_force", ""),
            )
        )
        smin = float(res["stat_min_N"])
        checks.append(
            _check(
                "stat_min_force_N",
                p,
                smin,
                crit.statistical_min_N,
                None,
                fin(smin) and smin > crit.statistical_min_N,
                f"F_m - 3 sigma > 0, {loc.get('statistical_minimum', '')}",
            )
        )
        loss, lim = float(res["contact_loss_pct"]), contact_loss_limit_pct(v)
        checks.append(
            _check(
                "contact_loss_pct",
                p,
                loss,
                None,
                lim,
                fin(loss) and loss <= lim,
                f"contact loss at {v:g} km/h, {loc.get('contact_loss', '')}",
            )
        )
        arms = [
            (u["uplift_mm"], c)
            for u in res.get("uplift_at_supports", [])
            if (c := _clearance_of(u["support"], clearances)) is not None
        ]
        if arms:
            allowed = min(c for _, c in arms) / crit.steady_arm_uplift_factor
            up = max((float(u) for u, _ in arms), default=float("nan"))
            checks.append(
                _check(
                    "max_uplift_support_mm",
                    p,
                    up,
                    None,
                    allowed,
                    fin(up) and up <= allowed,
                    f"steady arm: {crit.steady_arm_uplift_factor:g} x uplift <= clearance, "
                    f"{loc.get('steady_arm_uplift', '')}",
                )
            )
    return checks


def acceptance_advisories(scenario: Scenario) -> list[str]:
    """What the acceptance target cannot check for this scenario, one sentence each."""
    out = []
    crit = en50367_criteria()
    target = scenario.validation.dynamic
    if getattr(target, "system", None) not in (None, crit.mean_force_system):
        out.append(
            f"acceptance: no mean-force limit for {target.system} in our sources "
            "(ocl_sim/standards/en50367.yaml); F_m is not checked"
        )
    if scenario.catenary is None:
        out.append(
            "acceptance: the uplift at the supports of a rigid rail is not checked (the 2x "
            "uplift rule is about a steady arm's free movement; a rail has none)"
        )
    elif not support_clearances_mm(scenario):
        out.append(
            "acceptance: the uplift at the supports is not checked: give "
            "catenary.steady_arm.uplift_clearance_mm (the steady arm's free movement)"
        )
    return out
