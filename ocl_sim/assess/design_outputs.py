"""The design outputs of any line for ``static.json``: dropper schedule, rest height, elasticity.

What ``ocl static`` writes for every line, with or without a reference table (docs/static.md
§10): the dropper schedule (:func:`~ocl_sim.solve.design.dropper_schedule`), the contact-wire
height at rest (:func:`~ocl_sim.solve.design.rest_height`), and the static elasticity of 7.3
along the analysis section with the uniformity factor of each span
(:func:`~ocl_sim.solve.design.span_uniformity`). The force is the reference table's where the
scenario names one, else the force of Table A.2 (200 N; read from
:mod:`ocl_sim.standards.static_tables`).
"""

from __future__ import annotations

import numpy as np

from ocl_sim.errors import ModelError, SolverError
from ocl_sim.solve.design import (
    SAME_POINT_M,
    contact_wire_rest_heights,
    dropper_schedule,
    elasticity_along,
    rest_height,
    sample_points_m,
    span_uniformity,
)
from ocl_sim.solve.equilibrium import Equilibrium
from ocl_sim.solve.static import DEFAULT_CURVE_STEP_M
from ocl_sim.standards.static_tables import static_reference

__all__ = ["DESIGN_FORCE_TABLE", "design_force", "design_outputs", "section_spans_m"]

#: The table whose force the elasticity takes where the scenario names no reference table
#: (Tables A.2–A.4 all use 200 N).
DESIGN_FORCE_TABLE = "A.2"


def design_force(table: str | None) -> tuple[float | None, float | None]:
    """``(force_N, uplift_m)`` of the elasticity: the reference table's, or Table A.2's force.

    Exactly one of the two is set (Table B.46 prescribes the uplift, 100 mm).
    """
    ref = static_reference(table or DESIGN_FORCE_TABLE)
    if ref.uplift_mm is not None:
        return None, 1e-3 * ref.uplift_mm
    return ref.force_N, None


def section_spans_m(eq: Equilibrium, start_m: float, end_m: float) -> list[dict]:
    """The spans on a stretch: every span of every tension length that lies on it, cut at the
    stretch's ends; sorted by chainage (in an overlap the spans of both tension lengths).

    Returns
    -------
    list of dict
        ``tension_length`` (name), ``span`` (from 1 within it), ``x_start_m``, ``x_end_m``.
    """
    out = []
    for tl in eq.model.tension_lengths:
        for k, (a, n) in enumerate(zip(tl.span_start_m, tl.span_length_m, strict=True)):
            lo, hi = max(float(a), start_m), min(float(a + n), end_m)
            if hi - lo > SAME_POINT_M:
                out.append(
                    {"tension_length": tl.name, "span": k + 1, "x_start_m": lo, "x_end_m": hi}
                )
    return sorted(out, key=lambda r: (r["x_start_m"], r["x_end_m"]))


def design_outputs(
    eq: Equilibrium,
    section_m: tuple[float, float],
    *,
    table: str | None = None,
    step_m: float = DEFAULT_CURVE_STEP_M,
) -> dict:
    """The design outputs of the line, JSON-able.

    Parameters
    ----------
    eq
        The initial equilibrium of the scenario's model.
    section_m
        ``(start_m, end_m)`` of the analysis section (clause 11.3), where the elasticity is
        sampled.
    table
        The reference table named by ``validation.static`` (its force or uplift), or ``None``
        (200 N, Table A.2).
    step_m
        Largest spacing of the elasticity samples [m] (0.5 m: the spacing of the static check's
        curve).

    Returns
    -------
    dict
        ``droppers`` (:func:`~ocl_sim.solve.design.dropper_schedule`), ``rest_height``
        (``x_m``, ``height_m`` of the first contact wire of every tension length, sorted by
        chainage, and ``wires``: every contact wire on its own, with ``cw`` 1 or 2),
        ``elasticity`` (``force_N`` or ``uplift_m``, ``step_m``, ``section_m``, ``x_m``,
        ``elasticity_mm_N``) and ``spans`` (per span of the section, :func:`section_spans_m`:
        ``tension_length``, ``span``, ``x_start_m``, ``x_end_m``, ``elasticity_max_mm_N``,
        ``elasticity_min_mm_N``, ``uniformity_pct``).

    Raises
    ------
    ModelError
        If the section lies outside the line.
    SolverError
        If the static uplift cannot be solved.
    """
    start, end = section_m
    force_N, uplift_m = design_force(table)
    m = eq.model
    xs = sample_points_m(start, end, step_m, np.concatenate([m.supports.x_m, m.droppers.x_m]))
    try:
        e = elasticity_along(eq, xs, force_N=force_N, uplift_m=uplift_m)
    except ValueError as exc:
        raise ModelError(f"analysis.section: {exc}") from exc
    except (RuntimeError, np.linalg.LinAlgError) as exc:
        raise SolverError(f"static uplift along the analysis section: {exc}") from exc
    x_rest, h_rest = rest_height(eq)
    return {
        "droppers": dropper_schedule(eq),
        "rest_height": {
            "x_m": [float(v) for v in x_rest],
            "height_m": [float(v) for v in h_rest],
            "wires": contact_wire_rest_heights(eq),
        },
        "elasticity": {
            "force_N": force_N,
            "uplift_m": uplift_m,
            "step_m": step_m,
            "section_m": [float(start), float(end)],
            "x_m": [float(v) for v in xs],
            "elasticity_mm_N": [float(v) for v in e],
        },
        "spans": _spans(eq, xs, e, start, end),
    }


def _spans(eq: Equilibrium, xs, e, start_m: float, end_m: float) -> list[dict]:
    spans = section_spans_m(eq, start_m, end_m)
    bounds = [(r["x_start_m"], r["x_end_m"]) for r in spans]
    return [
        {"tension_length": r["tension_length"], "span": r["span"]} | u
        for r, u in zip(spans, span_uniformity(xs, e, bounds), strict=True)
    ]
