"""The limits the report's plots draw, read from a run's checks (docs/report.md).

A plot never holds a limit of its own: the lines it draws are the ``lower``/``upper`` of the
checks in ``summary.json`` (acceptance values of ``standards/en50367.yaml``, or the ranges of
Tables A.6–A.8 and Table 2), so a plot and the checks table cannot disagree. A check that is
absent draws nothing.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from ocl_sim.results.contract import Check

__all__ = ["ForceLimits", "force_limits", "uplift_clearance"]


@dataclass(frozen=True)
class ForceLimits:
    """The contact-force limits of one pantograph, each None where no check gives it.

    Attributes
    ----------
    max_lower_N, max_upper_N
        Range of the check of the actual maximum F_max (``max_force_N``): an acceptance check
        has only ``max_upper_N`` (the F_max limit), a reference range has both.
    mean_lower_N, mean_upper_N
        Range of the check of the mean force F_m (``mean_force_N``): the acceptance band.
    max_clause, mean_clause
        Clause of each check, for the legend.
    """

    max_lower_N: float | None = None
    max_upper_N: float | None = None
    mean_lower_N: float | None = None
    mean_upper_N: float | None = None
    max_clause: str = ""
    mean_clause: str = ""


def _finite(v: float | None) -> float | None:
    return None if v is None or not math.isfinite(v) else float(v)


def _first(checks: Iterable[Check], quantity: str, pantograph: int) -> Check | None:
    return next((c for c in checks if c.quantity == quantity and c.pantograph == pantograph), None)


def force_limits(checks: Iterable[Check], pantograph: int) -> ForceLimits:
    """The F_max and F_m limits of ``pantograph`` (1 = leading) among ``checks``.

    Parameters
    ----------
    checks
        The checks of ``summary.json``.
    pantograph
        Index of the pantograph, 1-based.
    """
    checks = list(checks)
    fmax = _first(checks, "max_force_N", pantograph)
    fm = _first(checks, "mean_force_N", pantograph)
    return ForceLimits(
        max_lower_N=_finite(fmax.lower) if fmax else None,
        max_upper_N=_finite(fmax.upper) if fmax else None,
        mean_lower_N=_finite(fm.lower) if fm else None,
        mean_upper_N=_finite(fm.upper) if fm else None,
        max_clause=fmax.clause if fmax else "",
        mean_clause=fm.clause if fm else "",
    )


def uplift_clearance(checks: Iterable[Check], pantograph: int) -> tuple[float, str] | None:
    """The allowed uplift at a support [mm] and its clause, or None.

    The check of ``max_uplift_support_mm`` against the steady arm's clearance (an acceptance
    check: informative, or its clause naming the steady arm) has the allowed uplift as its
    ``upper``; a reference range of Tables A.6–A.8 is no clearance and gives None.
    """
    for c in checks:
        if c.quantity != "max_uplift_support_mm" or c.pantograph != pantograph:
            continue
        if (c.informative or "steady arm" in c.clause.lower()) and _finite(c.upper) is not None:
            return float(c.upper), c.clause
    return None
