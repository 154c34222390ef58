"""Design outputs of a line: the dropper schedule, the contact-wire height at rest and the
elasticity along a stretch with its uniformity per span.

What an installer and a designer read off the initial static equilibrium
(:func:`~ocl_sim.solve.equilibrium.solve_equilibrium`, EN 50318:2018, 7.3 and Annex B.1): each
dropper's length (as built from the design heights, or as given with ``dropper_lengths`` form
finding) and its static force, the height of the contact wire(s) at rest along the line, and the
static elasticity of 7.3 (:class:`~ocl_sim.solve.elasticity.PerturbationSolver`) sampled along a
stretch (docs/static.md §10).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ocl_sim.solve.elasticity import RESPONSE_CHUNK, PerturbationSolver
from ocl_sim.solve.equilibrium import Equilibrium
from ocl_sim.solve.static import DEFAULT_CURVE_STEP_M, wire_height_m

__all__ = [
    "contact_wire_rest_heights",
    "dropper_schedule",
    "elasticity_along",
    "rest_height",
    "sample_points_m",
    "span_uniformity",
    "uniformity_pct",
]

#: Two chainages closer than this are one point [m] (the scenario gives them to the mm).
SAME_POINT_M = 1e-6


def _contact_wires(eq: Equilibrium, contact_index: int | None) -> list[int]:
    out = []
    for i, w in enumerate(eq.model.wires):
        if w.role != "contact":
            continue
        index = 0 if w.contact_index is None else w.contact_index
        if contact_index is None or index == contact_index:
            out.append(i)
    return out


def rest_height(
    eq: Equilibrium, contact_index: int = 0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Height of the contact wire at rest at its nodes, along the whole line.

    Parameters
    ----------
    eq
        A solved initial equilibrium.
    contact_index
        Which contact wire of twin contact wires (Table A.4): 0 the first (the default), 1 the
        second. A line of one contact wire has only 0.

    Returns
    -------
    x_m, height_m
        Chainage [m] and absolute height [m] of every node of that contact wire of every
        tension length, sorted by chainage (where tension lengths overlap, the nodes of both
        wires appear; :func:`contact_wire_rest_heights` gives them wire by wire).
    """
    wires = _contact_wires(eq, contact_index)
    if not wires:
        empty = np.zeros(0)
        return empty, empty.copy()
    x = np.concatenate([eq.model.wires[i].x_m for i in wires])
    h = np.concatenate([eq.w_m[eq.model.wires[i].dof_w] for i in wires])
    order = np.argsort(x, kind="stable")
    return x[order], h[order]


def contact_wire_rest_heights(eq: Equilibrium) -> list[dict]:
    """Height at rest of every contact wire, wire by wire.

    Parameters
    ----------
    eq
        A solved initial equilibrium.

    Returns
    -------
    list of dict
        One entry per contact wire: ``wire`` (its name), ``tension_length`` (name), ``cw``
        (1 or 2, the contact wire of twin contact wires), ``x_m`` and ``height_m`` (lists, the
        wire's nodes in increasing chainage).
    """
    out = []
    for i in _contact_wires(eq, None):
        w = eq.model.wires[i]
        out.append(
            {
                "wire": w.name,
                "tension_length": w.tension_length,
                "cw": (0 if w.contact_index is None else w.contact_index) + 1,
                "x_m": [float(v) for v in w.x_m],
                "height_m": [float(v) for v in eq.w_m[w.dof_w]],
            }
        )
    return out


def dropper_schedule(eq: Equilibrium) -> list[dict]:
    """The dropper schedule of the line at rest, one entry per dropper.

    Parameters
    ----------
    eq
        A solved initial equilibrium.

    Returns
    -------
    list of dict
        Sorted by tension length (in the model's order) and chainage, each with
        ``tension_length`` (name), ``span`` (from 1 within the tension length), ``index``
        (from 1 within the span), ``x_m`` (chainage [m]), ``cw`` (contact wire carried, 1 or 2),
        ``length_m`` (``w_upper − w_lower`` at rest [m]: built from the design heights, or the
        given length with ``dropper_lengths`` form finding), ``force_N`` (static force at rest
        [N], tension positive; :attr:`Equilibrium.dropper_tension_N`) and ``slack`` (True for a
        dropper slack at rest, whose ends are closer than its length).
    """
    m = eq.model
    d = m.droppers
    gap = eq.dropper_gap_m
    order = np.lexsort((d.x_m, d.tension_length))
    return [
        {
            "tension_length": m.tension_lengths[int(d.tension_length[i])].name,
            "span": int(d.span[i]) + 1,
            "index": int(d.index[i]),
            "x_m": float(d.x_m[i]),
            "cw": int(d.cw[i]) + 1,
            "length_m": float(eq.dropper_length_m[i]),
            "force_N": float(eq.dropper_tension_N[i]),
            "slack": bool(gap is not None and gap[i] > 0.0),
        }
        for i in order
    ]


def sample_points_m(
    start_m: float,
    end_m: float,
    step_m: float = DEFAULT_CURVE_STEP_M,
    include_m: Sequence[float] = (),
) -> NDArray[np.float64]:
    """Chainages from ``start_m`` to ``end_m`` at most ``step_m`` apart.

    The stretch is split into equal steps of at most ``step_m`` (both ends included); the
    chainages of ``include_m`` that lie on it (e.g. supports and droppers, where the elasticity
    has its extremes) are added, so no two neighbours are further apart than ``step_m``.

    Returns
    -------
    ndarray
        Increasing chainages [m], none closer than :data:`SAME_POINT_M`.
    """
    if not end_m > start_m:
        raise ValueError("the stretch must end after it starts")
    n = max(1, math.ceil((end_m - start_m) / step_m - 1e-9))
    extra = [x for x in include_m if start_m <= x <= end_m]
    xs = np.sort(np.concatenate([np.linspace(start_m, end_m, n + 1), extra]))
    keep = np.concatenate([[True], np.diff(xs) > SAME_POINT_M])
    return xs[keep]


def _running_contacts(eq: Equilibrium, x_m: float) -> list[tuple[int, float]]:
    """Contact wires a pantograph touches at ``x_m``: those of the tension length whose first
    contact wire is the lowest there at rest (in an overlap, the wire in running)."""
    m = eq.model
    best: tuple[float, tuple[int, ...]] | None = None
    for tl in m.tension_lengths:
        first = m.wires[tl.contact_wires[0]]
        if not first.x_m[0] - SAME_POINT_M <= x_m <= first.x_m[-1] + SAME_POINT_M:
            continue
        x = min(max(x_m, first.x_m[0]), first.x_m[-1])
        height = wire_height_m(m, eq.w_m, tl.contact_wires[0], x)
        if best is None or height < best[0]:
            best = (height, tl.contact_wires)
    if best is None:
        raise ValueError(f"no contact wire at x = {x_m} m")
    return [(w, x_m) for w in best[1]]


def elasticity_along(
    eq: Equilibrium,
    x_m: NDArray[np.float64],
    *,
    force_N: float | None = None,
    uplift_m: float | None = None,
) -> NDArray[np.float64]:
    """Static elasticity (7.3) at each chainage, with tension-only droppers.

    Parameters
    ----------
    eq
        A solved initial equilibrium.
    x_m
        Chainages [m] (e.g. :func:`sample_points_m`).
    force_N, uplift_m
        Exactly one: the vertical force applied (Tables A.2–A.4: 200 N) or the uplift at which
        the elasticity is taken (Table B.46: 0.1 m).

    Returns
    -------
    ndarray
        Elasticity [mm/N] at each chainage: the uplift of the contact point divided by the
        force, every contact wire of the tension length in running there pushed by one rigid
        contact strip (twin contact wires, Table A.4; :mod:`ocl_sim.solve.elasticity`). In an
        overlap the tension length in running is the one whose contact wire is the lower at
        rest.
    """
    solver = PerturbationSolver(eq.model, eq.dropper_reference_tension_N)
    points = [_running_contacts(eq, float(x)) for x in x_m]
    out = np.empty(len(points))
    for a in range(0, len(points), RESPONSE_CHUNK):
        batch = points[a : a + RESPONSE_CHUNK]
        Y = solver.contact_responses([c for contacts in batch for c in contacts])
        k = 0
        for i, contacts in enumerate(batch, start=a):
            up = solver.uplift(
                contacts,
                force_N=force_N,
                uplift_m=uplift_m,
                responses=Y[:, k : k + len(contacts)],
            )
            k += len(contacts)
            out[i] = up.elasticity_mm_N
    return out


def uniformity_pct(e_max_mm_N: float, e_min_mm_N: float) -> float:
    """Uniformity factor of the elasticity ``(e_max − e_min)/(e_max + e_min)·100`` [%]
    (docs/static.md §10)."""
    return 100.0 * (e_max_mm_N - e_min_mm_N) / (e_max_mm_N + e_min_mm_N)


def span_uniformity(
    x_m: NDArray[np.float64],
    elasticity_mm_N: NDArray[np.float64],
    bounds_m: Sequence[tuple[float, float]],
) -> list[dict]:
    """Largest and smallest elasticity of each span, and their uniformity factor.

    Parameters
    ----------
    x_m, elasticity_mm_N
        Sampled elasticity (:func:`elasticity_along`).
    bounds_m
        ``(x_start_m, x_end_m)`` of each span; the samples from support to support, both
        included, count.

    Returns
    -------
    list of dict
        ``x_start_m``, ``x_end_m``, ``elasticity_max_mm_N``, ``elasticity_min_mm_N``,
        ``uniformity_pct`` (:func:`uniformity_pct`) per span.
    """
    x = np.asarray(x_m, dtype=float)
    e = np.asarray(elasticity_mm_N, dtype=float)
    out = []
    for a, b in bounds_m:
        on = (x >= a - SAME_POINT_M) & (x <= b + SAME_POINT_M)
        if not on.any():
            raise ValueError(f"no sample on the span {a} m to {b} m")
        e_max, e_min = float(e[on].max()), float(e[on].min())
        out.append(
            {
                "x_start_m": float(a),
                "x_end_m": float(b),
                "elasticity_max_mm_N": e_max,
                "elasticity_min_mm_N": e_min,
                "uniformity_pct": uniformity_pct(e_max, e_min),
            }
        )
    return out
