"""Design rules for the contact-wire stagger: sweep and lateral force at the supports.

The numbers are read from ``stagger_rules.yaml`` (:mod:`ocl_sim.standards.source`): source 003
§4.2, citing Kiessling et al. 2018: sweep above 1.5 mm/m except over at most 30 % of a span,
radial force at the supports between 80 N and 2000 N. docs/realistic_lines.md "Track geometry
and the lateral contact point".
"""

from __future__ import annotations

from dataclasses import dataclass

from ocl_sim.standards.source import load

__all__ = ["STAGGER_FILE", "StaggerRules", "stagger_rules"]

STAGGER_FILE = "stagger_rules.yaml"


@dataclass(frozen=True)
class StaggerRules:
    """The sourced stagger design rules.

    Attributes
    ----------
    min_sweep_mm_m
        Smallest sweep of the contact wire across the strip, ``|d e_CW/dx|`` [mm/m].
    max_low_sweep_span_pct
        Largest share of a span's length where the sweep may be below ``min_sweep_mm_m`` [%].
    min_lateral_force_N, max_lateral_force_N
        Range of the magnitude of the radial force at a support (eq. (4.2)) [N].
    citation
        Source and location, for the advisory text.
    """

    min_sweep_mm_m: float
    max_low_sweep_span_pct: float
    min_lateral_force_N: float
    max_lateral_force_N: float
    citation: str


def stagger_rules() -> StaggerRules:
    """The rules of ``stagger_rules.yaml``."""
    data = load(STAGGER_FILE)
    entry = data["stagger_rules"]
    source = data["meta"]["sources"][entry["source"]]
    citation = (
        f"source {entry['source']} ({source['file']}) {entry['location']}, citing "
        + ", ".join(source["cites"])
    )
    return StaggerRules(
        min_sweep_mm_m=float(entry["min_sweep_mm_m"]),
        max_low_sweep_span_pct=float(entry["max_low_sweep_span_pct"]),
        min_lateral_force_N=float(entry["min_lateral_force_N"]),
        max_lateral_force_N=float(entry["max_lateral_force_N"]),
        citation=citation,
    )
