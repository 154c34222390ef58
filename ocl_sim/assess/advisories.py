"""Plausibility advisories of a run: cases that run but whose results are doubtful.

:func:`plan_advisories` is added by the run's plan (``RunPlan.advisories``), hence the ``note:``
lines of ``ocl run``, ``summary.json`` ``run.advisories`` and the report: v/c above 0.7
(:func:`speed_advisories`), an estimated uplift above the system height
(:func:`uplift_advisories`), droppers much softer than the wires they join
(:func:`dropper_stiffness_advisories`), a contact wire steeper than the sourced guideline for
the speed (:func:`ocl_sim.assess.gradients.gradient_advisories`). Each rule is derived below from
the physics of the model or from the standard, none from a measured result. Units are in the names.
"""

from __future__ import annotations

import math

import numpy as np

from ocl_sim.assess.gradients import gradient_advisories
from ocl_sim.assess.lateral import lateral_advisories
from ocl_sim.assess.quantities import (
    contact_wave_speed_m_s,
    span_lengths_m,
    speed_m_s,
    system_heights_m,
    target_mean_forces_N,
)
from ocl_sim.model.characteristics import (
    KMH_TO_M_S,
    RECOMMENDED_SPEED_FRACTION,
    scenario_wave_characteristics,
)
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "DROPPER_ELASTICITY_TOLERANCE",
    "dropper_stiffness_advisories",
    "dropper_stiffness_min_N_m",
    "estimated_uplift_m",
    "plan_advisories",
    "speed_advisories",
    "uplift_advisories",
]

#: Relative increase of the local elasticity by a dropper's own stretch above which the dropper
#: gets an advisory [-]: Table 1's accuracy of a simulated elasticity (± 10 %).
DROPPER_ELASTICITY_TOLERANCE = 0.10


def speed_advisories(sc: Scenario) -> tuple[str, ...]:
    """v/c above :data:`~ocl_sim.model.characteristics.RECOMMENDED_SPEED_FRACTION` (0.7).

    Derivation: the uplift of the moving-load string grows as ``1/(1 − (v/c)²)``
    (:func:`speed_problems`), twice the static one at 0.7 c, and the Doppler factor
    ``α = (c − v)/(c + v)`` falls to 0.18 there, so waves reflected at the droppers are amplified
    (``γ = r/α``, ``002_…`` §3.1.4); the TSI recommends at most 0.7 c (``002_…`` §3.1.3). The
    same warning as ``ocl compile`` and the report's model section, now also a run advisory.
    """
    if sc.catenary is None:
        return ()  # a rigid rail has no tension, so no wave speed of a string
    w = scenario_wave_characteristics(sc)
    if not w.above_recommended:
        return ()
    c_kmh = w.contact_wave_speed_m_s / KMH_TO_M_S
    return (
        f"speed close to the contact wire's wave speed: {w.speed_kmh:g} km/h is "
        f"{w.speed_ratio:.3f} of c = sqrt(T/m') = {c_kmh:.1f} km/h, above the recommended "
        f"{RECOMMENDED_SPEED_FRACTION:g} c ({RECOMMENDED_SPEED_FRACTION * c_kmh:.0f} km/h): the "
        f"uplift grows as 1/(1 - (v/c)^2) = {1.0 / (1.0 - w.speed_ratio**2):.2f} times the "
        f"static one and reflections are amplified (Doppler factor {w.doppler:.3f}, "
        f"amplification {w.amplification:.2f}); the contact quality deteriorates and the "
        "results are doubtful (clauses 3.24, 10.3.4)",
    )


def estimated_uplift_m(sc: Scenario, force_N: float) -> float:
    """Estimated uplift of the contact wire in mid-span under a moving force [m].

    Derivation: a point force ``F`` in the middle of a string of length ``L`` and tension ``T``
    fixed at both ends lifts it by ``F L/(4T)``. With its droppers taut the catenary lifts
    contact wire(s) and messenger together, ``T = n T_cw + T_mw``: the usual estimate of the
    mid-span elasticity ``L/(4(T_cw + T_mw))`` (0.36 mm/N on the Annex A AC simple line, where Table
    A.2 gives 0.400 mm/N in mid-span); slack droppers and sprung supports only make the line
    softer. Moving at ``v`` the uplift grows by ``1/(1 − (v/c)²)`` (:func:`speed_problems`;
    ``c`` the contact wire's wave speed). ``L`` is the longest span.

    Parameters
    ----------
    sc
        The scenario (wires, spans, speed).
    force_N
        Mean contact force [N].

    Returns
    -------
    float
        ``F L/(4(n T_cw + T_mw)) / (1 − (v/c)²)`` [m] (``inf`` at ``v ≥ c``).
    """
    w = sc.catenary.wires
    tension = w.contact.count * w.contact.tension_N + w.messenger.tension_N
    span = max(span_lengths_m(sc), default=0.0)
    ratio = speed_m_s(sc) / contact_wave_speed_m_s(sc)
    if ratio >= 1.0:
        return math.inf
    return force_N * span / (4.0 * tension) / (1.0 - ratio * ratio)


def uplift_advisories(sc: Scenario) -> tuple[str, ...]:
    """A mean force whose estimated uplift exceeds the system height (7.2, 9.3).

    Derivation: :func:`estimated_uplift_m` (the dynamic mid-span uplift of a catenary whose
    droppers stay taut) against the smallest system height at the supports
    (:func:`system_heights_m`): a contact wire lifted by more than the distance between the
    wires there would meet the messenger, its droppers all slack — geometry the model's
    wires, which pass through each other, cannot represent. The shipped cases estimate 5–10 %
    of it.
    """
    if sc.catenary is None:
        return ()  # no messenger above a rigid rail to reach
    heights = system_heights_m(sc)
    h = min(heights) if heights else math.inf
    out = []
    for i, f in enumerate(target_mean_forces_N(sc)):
        u = estimated_uplift_m(sc, f)
        if f > 0.0 and u > h:
            out.append(
                f"pantograph {i + 1}: mean contact force {f:.4g} N lifts the contact wire by "
                f"about {u:.2f} m in mid-span (F L/(4 sum T) / (1 - (v/c)^2), droppers taut), "
                f"more than the system height of {h:.2f} m at the supports: the contact wire "
                "would reach the messenger, which the model cannot represent; the results are "
                "doubtful. Check the force (Table 3: 143-169 N) and the wire tensions"
            )
    return tuple(out)


def dropper_stiffness_min_N_m(
    contact_tension_N: float, upper_tension_N: float, spacing_left_m: float, spacing_right_m: float
) -> float:
    """Dropper stiffness below which its own stretch raises the local elasticity by > 10 % [N/m].

    Derivation: at a dropper the contact wire is held by its tension towards the neighbouring
    droppers or supports (spacings ``s₁``, ``s₂``), a string stiffness
    ``a = T_cw (1/s₁ + 1/s₂)``, and by the dropper (``k_d``) in series with the upper wire,
    itself a string of stiffness ``b = T_u (1/s₁ + 1/s₂)``: ``k = a + k_d b/(k_d + b)``. A rigid
    dropper gives ``a + b``. The dropper's stretch raises the elasticity by
    ``(a + b)/k − 1``; it stays within :data:`DROPPER_ELASTICITY_TOLERANCE` (Table 1's
    accuracy of an elasticity, 10 %) while ``k_d b/(k_d + b) ≥ k* = (a + b)/1.1 − a``, i.e.
    ``k_d ≥ k* b/(b − k*)``. Where ``k* ≤ 0`` (an upper wire of less than 10 % of the contact
    wire's tension) no dropper stiffness matters: 0.

    On the Annex A AC simple line (22 and 16 kN) the bound is 20 kN/m at 5.75 m spacing, 23 kN/m
    next to the support (4.5 and 5.75 m); its droppers have 197–269 kN/m (Table A.2).

    Returns
    -------
    float
        The smallest stiffness [N/m] (0 where none is needed).
    """
    g = 1.0 / spacing_left_m + 1.0 / spacing_right_m
    a, b = contact_tension_N * g, upper_tension_N * g
    k_star = (a + b) / (1.0 + DROPPER_ELASTICITY_TOLERANCE) - a
    if k_star <= 0.0:
        return 0.0
    return k_star * b / (b - k_star)


def dropper_stiffness_advisories(model) -> tuple[str, ...]:
    """Droppers far softer than the wires they join (:func:`dropper_stiffness_min_N_m`).

    Parameters
    ----------
    model
        The compiled :class:`~ocl_sim.model.model.Model` (its droppers' stiffness in tension,
        ``E·A/L`` at the equilibrium's lengths where so given; NaN values are skipped).

    Returns
    -------
    tuple of str
        One line naming how many droppers and the softest one against its bound; empty when
        every dropper is stiff enough.
    """
    d = model.droppers
    if d.count == 0:
        return ()
    sup = model.supports
    names = [tl.name for tl in model.tension_lengths]
    weak = []
    for j, wire in enumerate(model.wires):
        if wire.role != "contact":
            continue
        on = np.flatnonzero(d.lower_wire == j)
        if on.size == 0:
            continue
        held = np.unique(
            np.concatenate(
                [d.x_m[on], sup.x_m[sup.tension_length == names.index(wire.tension_length)]]
            )
        )
        for i in on:
            x = float(d.x_m[i])
            k = int(np.searchsorted(held, x))
            left = x - held[k - 1] if k > 0 else math.inf
            right = held[k + 1] - x if k + 1 < held.size else math.inf
            if not (math.isfinite(left) or math.isfinite(right)):
                continue
            left = left if math.isfinite(left) else right
            right = right if math.isfinite(right) else left
            upper = model.wires[int(d.upper_wire[i])]
            kmin = dropper_stiffness_min_N_m(wire.tension_N, upper.tension_N, left, right)
            kd = float(d.stiffness_tension_N_m[i])
            if math.isfinite(kd) and kd < kmin:
                weak.append((kd / kmin, i, kd, kmin))
    if not weak:
        return ()
    _, i, kd, kmin = min(weak)
    return (
        f"{len(weak)} dropper(s) far softer than the wires they join, the softest in tension "
        f"length {names[int(d.tension_length[i])]} span {int(d.span[i]) + 1} at "
        f"{float(d.x_m[i]):.2f} m: {kd:.3g} N/m, below {kmin:.3g} N/m, where its own stretch "
        f"raises the local elasticity by more than {100 * DROPPER_ELASTICITY_TOLERANCE:g} % "
        "(Table 1's accuracy of an elasticity) over a rigid dropper; the results are doubtful. "
        "Check the dropper stiffness (N/m; Annex A: about 1e5 N/m)",
    )


def plan_advisories(model, sc: Scenario) -> tuple[str, ...]:
    """The plausibility advisories of a run: speed, uplift, droppers, contact-wire gradients
    (:func:`ocl_sim.assess.gradients.gradient_advisories`), in that order."""
    return (
        speed_advisories(sc)
        + uplift_advisories(sc)
        + dropper_stiffness_advisories(model)
        + gradient_advisories(sc)
        + lateral_advisories(sc)  # track curves, stagger (ocl_sim.assess.lateral)
    )
