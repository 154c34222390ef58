"""Quantities of a scenario that the plausibility rules and the limits of validation judge.

Plain functions of the scenario (no model is built): the speed, the contact wire's wave speed
(:func:`ocl_sim.model.characteristics.wave_speed_m_s`), the mean contact force of each
pantograph, the span lengths, the system heights and the shortest dropper bay. Used by
:mod:`ocl_sim.assess.plausibility`, :mod:`ocl_sim.assess.memory`,
:mod:`ocl_sim.assess.advisories` and :mod:`ocl_sim.assess.validity`. Units are in the names.
"""

from __future__ import annotations

import math

from ocl_sim.model.characteristics import KMH_TO_M_S, wave_speed_m_s
from ocl_sim.model.compile_rail import rail_sections
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "contact_wave_speed_m_s",
    "holding_points_spacing_m",
    "span_lengths_m",
    "speed_m_s",
    "system_heights_m",
    "target_mean_forces_N",
]


def speed_m_s(sc: Scenario) -> float:
    """The scenario's speed ``operation.speed_kmh`` [m/s]."""
    return float(sc.operation.speed_kmh) * KMH_TO_M_S


def contact_wave_speed_m_s(sc: Scenario) -> float:
    """Wave propagation velocity of one contact wire, ``c = √(T/m′)`` [m/s] (3.24, 10.3.4).

    :func:`ocl_sim.model.characteristics.wave_speed_m_s` of ``catenary.wires.contact``.
    """
    cw = sc.catenary.wires.contact
    return wave_speed_m_s(cw.tension_N, cw.mass_per_length_kg_m)


def target_mean_forces_N(sc: Scenario) -> list[float]:
    """Mean contact force of each pantograph at the scenario speed [N] (Table 3 or the law).

    The given ``mean_contact_force_N``, or ``static_force_N + coefficient_N_h2_km2 · v²`` (v in
    km/h). The one definition: the run's target (:mod:`ocl_sim.run.plan`,
    :mod:`ocl_sim.run.mean_force`) and the plausibility rules use it alike.
    """
    v = sc.operation.speed_kmh
    out = []
    for p in sc.operation.train:
        f = p.force
        if f.kind == "mean":
            out.append(float(f.mean_contact_force_N))
        else:
            out.append(float(f.static_force_N + f.coefficient_N_h2_km2 * v**2))
    return out


def mean_force_corrected(sc: Scenario) -> list[bool]:
    """Whether each pantograph's uplift is corrected until its mean contact force meets
    :func:`target_mean_forces_N` (False for an aerodynamic law with
    ``mean_force_correction: false``: the force is applied, source 004)."""
    return [getattr(p.force, "mean_force_correction", True) for p in sc.operation.train]


def span_lengths_m(sc: Scenario) -> list[float]:
    """Length of every span of the line [m] (one value on a uniform line)."""
    cat = sc.catenary
    if cat is None:  # a rigid rail: the spans between its supports, as the model places them
        return [
            float(b - a)
            for sec in rail_sections(sc.rigid_rail)
            for a, b in zip(sec.supports_x_m, sec.supports_x_m[1:], strict=False)
        ]
    if cat.uniform is not None:
        return [float(cat.uniform.span_length_m)]
    return [float(s.length_m) for tl in cat.tension_lengths or [] for s in tl.spans]


def system_heights_m(sc: Scenario) -> list[float]:
    """System height (encumbrance) at every intermediate support [m].

    Messenger minus contact-wire height: ``uniform.encumbrance_m`` on a uniform line (Table
    A.1), else ``mw_height_m − cw_height_m`` of each support between the anchors (Tables
    B.8–B.10; at an anchor both wires may end at one point, annexB2).
    """
    cat = sc.catenary
    if cat is None:
        return []  # a rigid rail has no system height
    if cat.uniform is not None:
        return [float(cat.uniform.encumbrance_m)]
    return [
        float(s.mw_height_m - s.cw_height_m)
        for tl in cat.tension_lengths or []
        for s in tl.supports[1:-1]
    ]


def _table_positions_m(table) -> list[float]:
    if table.positions_m is not None:
        return [float(x) for x in table.positions_m]
    out, x = [], 0.0
    for s in table.spacings_m[:-1]:
        x += float(s)
        out.append(x)
    return out


def holding_points_spacing_m(sc: Scenario) -> float:
    """Shortest distance between consecutive droppers or supports along the line [m].

    Per span: its supports and the droppers of its table (a span without droppers: its length).
    Stitch-wire clamps are not counted (they hold the messenger, not the contact wire).
    """
    cat = sc.catenary
    if cat is None:  # a rigid rail is held at its supports only
        return min(span_lengths_m(sc))
    if cat.uniform is not None:
        spans = [(float(cat.uniform.span_length_m), cat.uniform.droppers)]
    else:
        spans = [
            (float(s.length_m), cat.dropper_tables.get(s.droppers or ""))
            for tl in cat.tension_lengths or []
            for s in tl.spans
        ]
    best = math.inf
    for length, table in spans:
        xs = [0.0] + (_table_positions_m(table) if table is not None else []) + [length]
        best = min([best] + [b - a for a, b in zip(xs, xs[1:], strict=False) if b > a])
    return best
