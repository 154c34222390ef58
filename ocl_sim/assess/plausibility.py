"""Physical plausibility of a scenario before it runs: the errors.

The plausibility rules come in three kinds, each derived from the physics of the model or from
the standard (IEC 63453 / EN 50318:2018, cited by clause), none from a measured result:

* **Errors** (this module, :func:`plausibility_problems`; run by
  :func:`ocl_sim.assess.inputs.validate_document`, so by ``ocl validate`` and before every run;
  exit status 2 with ``file:line:col: field:``): cases that cannot give a meaningful result — a
  speed at or above the contact wire's wave speed (:func:`speed_problems`), a time step that
  cannot carry the 0–20 Hz range, the filter or the speed (:func:`time_step_problems`), a
  contact force beyond the small-slope model of the wires or not positive
  (:func:`contact_force_problems`), a model whose memory estimate exceeds the machine's
  (:func:`ocl_sim.assess.memory.memory_problems`).
* **Advisories** (:func:`ocl_sim.assess.advisories.plan_advisories`): cases that run but are
  doubtful — v/c above 0.7, an estimated uplift above the system height, droppers much softer
  than the wires they join.
* **Result sanity** (:func:`ocl_sim.assess.result_sanity.result_sanity_reasons`): results
  outside what the model can represent; such a run's verdict is ``"untrustworthy"``.

Every function is plain: scenario in, ``(location, message)`` pairs out. Units are in the names.
"""

from __future__ import annotations

import math

from ocl_sim.assess.advisories import plan_advisories  # noqa: F401 (transition, see below)
from ocl_sim.assess.discretisation import ADVISORY_FREQUENCY_HZ
from ocl_sim.assess.memory import memory_problems
from ocl_sim.assess.quantities import (
    contact_wave_speed_m_s,
    holding_points_spacing_m,
    speed_m_s,
    target_mean_forces_N,
)
from ocl_sim.assess.result_sanity import result_sanity_reasons  # noqa: F401 (transition)
from ocl_sim.model.characteristics import KMH_TO_M_S, RECOMMENDED_SPEED_FRACTION
from ocl_sim.spec.locations import Loc
from ocl_sim.spec.rules import Problem
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "ERROR_TRAVEL_PER_STEP_BAYS",
    "FORCE_LINEARISATION_TOLERANCE",
    "FREQUENCY_OF_INTEREST_HZ",
    "MAX_WIRE_SLOPE",
    "contact_force_problems",
    "plausibility_problems",
    "speed_problems",
    "time_step_problems",
]

# Transition: plan_advisories and result_sanity_reasons live in ocl_sim.assess.advisories and
# ocl_sim.assess.result_sanity; the run stage imports them from here until it imports them there.

#: Top of the frequency range of interest [Hz] (9.2, 11.3): the bands 0–5, 5–20 and 0–20 Hz are
#: always in ``summary.json`` (``ocl_sim.run.postprocess.STANDARD_BANDS_HZ``). The one number the
#: numerical advisories use too (:data:`ocl_sim.assess.discretisation.ADVISORY_FREQUENCY_HZ`).
FREQUENCY_OF_INTEREST_HZ = ADVISORY_FREQUENCY_HZ
#: Travel of the contact point per time step above which a run is refused [shortest dropper
#: bays]: beyond one bay the pantograph can pass a dropper between steps. Every element is at
#: most a bay long, so it lies above the advisory of
#: :func:`ocl_sim.assess.discretisation.discretisation_advisories` (half an element).
ERROR_TRAVEL_PER_STEP_BAYS = 1.0
#: Relative error of the small-slope vertical force of a wire above which a contact force is
#: refused [-]: Table 2's tolerance on σ (±20 %), the loosest on a force.
FORCE_LINEARISATION_TOLERANCE = 0.20
#: Largest slope of the contact wire beside the contact point, ``√((1 + tol)² − 1)`` [-] (0.663).
MAX_WIRE_SLOPE = math.sqrt((1.0 + FORCE_LINEARISATION_TOLERANCE) ** 2 - 1.0)


def speed_problems(sc: Scenario) -> list[Problem]:
    """A speed at or above the wave speed of the contact wire (3.24, 10.3.4).

    Derivation: a force moving at ``v`` along a string of tension ``T`` and mass ``m′`` lifts it
    by ``y ∝ F/(m′(c² − v²))`` with ``c = √(T/m′)`` (Kiessling et al., quoted in ``002_…``
    eq. 3.8): the steady response grows without bound as ``v → c`` and above ``c`` the load
    outruns every wave it sends, so the wire ahead of the pantograph is at rest when it
    arrives (a "supersonic" passage): there is no interaction left to validate. The standard
    measures speeds against this wave speed (3.24; 10.3.4: validation speed + 5 % of it).

    Returns
    -------
    list of (location, message)
        At ``operation.speed_kmh`` where ``v ≥ c``.
    """
    if sc.catenary is None:
        return []  # a rigid rail carries no tension: no string wave speed (docs/ocr.md)
    v = speed_m_s(sc)
    c = contact_wave_speed_m_s(sc)
    if v < c:
        return []
    cw = sc.catenary.wires.contact
    return [
        (
            ("operation", "speed_kmh"),
            f"{sc.operation.speed_kmh:g} km/h is at or above the contact wire's wave speed "
            f"c = sqrt(T/m') = sqrt({cw.tension_N:g} N / {cw.mass_per_length_kg_m:g} kg/m) = "
            f"{c / KMH_TO_M_S:.1f} km/h (v/c = {v / c:.3f}; clauses 3.24, 10.3.4): the wire "
            f"cannot carry the passage, expected a speed below {c / KMH_TO_M_S:.1f} km/h "
            f"(advised at most {RECOMMENDED_SPEED_FRACTION:g} c = "
            f"{RECOMMENDED_SPEED_FRACTION * c / KMH_TO_M_S:.0f} km/h) or a higher contact-wire "
            "tension",
        )
    ]


def time_step_problems(sc: Scenario) -> list[Problem]:
    """A time step that cannot carry the frequency range, the filter or the speed (5.1, 9.1, 9.2).

    Derivation: the results are sampled at the time step ``Δt``; nothing above the Nyquist
    frequency ``f_N = 1/(2Δt)`` exists in them.

    a. The frequency range of interest is 0–20 Hz (9.2, 11.3) and ``summary.json`` always holds
       the σ of 0–5, 5–20 and 0–20 Hz: ``f_N`` must exceed 20 Hz (``Δt < 25 ms``).
    b. The low-pass filter of 9.1 needs its cut-off below ``f_N``
       (:func:`ocl_sim.post.filters.butterworth_sos` refuses it otherwise, after the run).
    c. Each band of ``analysis.bands`` must end at or below ``f_N`` (its σ by FFT would
       silently miss the part above).
    d. The contact point travels ``v·Δt`` per step. Beyond the shortest distance ``s_min``
       between two consecutive points that hold the contact wire (droppers and supports,
       :func:`holding_points_spacing_m`) the pantograph can pass a whole dropper bay between
       two steps: the line's structure, whose passing is what excites the interaction (the
       dropper- and span-passing frequencies ``v/s``), is not sampled in the moving frame and
       the speed cannot be carried. Every element of the mesh is at most that long (droppers
       and supports are nodes), so the load then also skips whole elements: the rule lies above
       the advisory of :func:`ocl_sim.assess.discretisation.discretisation_advisories` (half an
       element per step), whatever the mesh. (A rule in elements, ``v·Δt > l_e``, would refuse a
       fine mesh at the default step — 0.05 m at 1 ms and 320 km/h travels 1.8 elements — where
       the time step, not the mesh, limits the resolution; the advisory covers that.)

    Returns
    -------
    list of (location, message)
        At ``solver.time_step_s``, ``analysis.filter.cutoff_Hz`` or ``analysis.bands[i].high_Hz``.
    """
    dt = float(sc.solver.time_step_s)
    f_n = 0.5 / dt
    out: list[Problem] = []
    if f_n <= FREQUENCY_OF_INTEREST_HZ:
        out.append(
            (
                ("solver", "time_step_s"),
                f"time step {dt:g} s samples up to its Nyquist frequency 1/(2 dt) = {f_n:.3g} Hz, "
                f"not the frequency range of interest 0-{FREQUENCY_OF_INTEREST_HZ:g} Hz "
                "(clauses 9.2, 11.3), expected solver.time_step_s below "
                f"{0.5 / FREQUENCY_OF_INTEREST_HZ:g} s (the default is 0.001 s)",
            )
        )
    fc = float(sc.analysis.filter.cutoff_Hz)
    if fc >= f_n:
        out.append(
            (
                ("analysis", "filter", "cutoff_Hz"),
                f"cut-off {fc:g} Hz is not below the Nyquist frequency 1/(2 dt) = {f_n:.3g} Hz of "
                f"solver.time_step_s {dt:g} s: the filter of clause 9.1 cannot be applied, "
                f"expected a cut-off below {f_n:.3g} Hz or a time step below {0.5 / fc:.3g} s",
            )
        )
    for i, band in enumerate(sc.analysis.bands):
        if band.high_Hz > f_n:
            out.append(
                (
                    ("analysis", "bands", i, "high_Hz"),
                    f"band {band.low_Hz:g}-{band.high_Hz:g} Hz reaches above the Nyquist frequency "
                    f"1/(2 dt) = {f_n:.3g} Hz of solver.time_step_s {dt:g} s, expected it to end "
                    f"at or below {f_n:.3g} Hz",
                )
            )
    v = speed_m_s(sc)
    s_min = holding_points_spacing_m(sc)
    travel = v * dt
    if travel > ERROR_TRAVEL_PER_STEP_BAYS * s_min:
        out.append(
            (
                ("solver", "time_step_s"),
                f"at {sc.operation.speed_kmh:g} km/h the contact point travels {travel:.3g} m per "
                f"time step of {dt:g} s, more than the shortest dropper bay of the line "
                f"({s_min:.3g} m between droppers or supports): the pantograph passes whole bays "
                "between two steps and the speed is not resolved (clause 5.1), expected "
                f"solver.time_step_s <= {ERROR_TRAVEL_PER_STEP_BAYS * s_min / v:.3g} s (advised: "
                "at most half an element per step, ocl run notes it)",
            )
        )
    return out


def contact_force_problems(sc: Scenario) -> list[Problem]:
    """Contact forces that are not positive or beyond the small-slope model of the wires (A.2.1).

    Derivation: the model's wires are strings (with bending) about their equilibrium with
    constant tension and small slopes (A.2.1; :mod:`ocl_sim.model.model`): the vertical force
    a wire of tension ``T`` exerts through a kink of slope ``s`` on each side is taken as
    ``2T·s`` where the true force is ``2T·s/√(1 + s²)``. A contact force ``F`` lifts the
    contact wire(s) against at least their own tension, so the slope beside the contact point is
    at least ``s = F/(2 n T_cw)`` (``n`` contact wires, droppers slack: the messenger no longer
    helps). The model's force is then too large by ``√(1 + s²) − 1``; above
    :data:`FORCE_LINEARISATION_TOLERANCE` (20 %, Table 2's tolerance on σ) no result can meet
    the standard's accuracy: ``F > 2 n T_cw · √(1.2² − 1)`` = ``1.33 n T_cw`` is refused (29 kN
    on the Annex A AC lines, where Table 3 asks for 143–169 N).

    A mean force of zero or below (an aerodynamic law whose coefficient is negative enough at the
    scenario's speed) leaves the pantograph without contact: refused too.

    Returns
    -------
    list of (location, message)
        At ``operation.train[i].force`` (its ``mean_contact_force_N`` where given).
    """
    cw = sc.catenary.wires.contact if sc.catenary is not None else None
    # a rigid rail carries the force by bending, not by a kink of a tensioned wire
    limit = math.inf if cw is None else 2.0 * cw.count * cw.tension_N * MAX_WIRE_SLOPE
    out: list[Problem] = []
    for i, (p, f) in enumerate(zip(sc.operation.train, target_mean_forces_N(sc), strict=True)):
        loc: Loc = ("operation", "train", i, "force")
        if p.force.kind == "mean":
            loc = (*loc, "mean_contact_force_N")
        if f <= 0.0:
            out.append(
                (
                    loc,
                    f"pantograph {i + 1}: mean contact force {f:.4g} N at "
                    f"{sc.operation.speed_kmh:g} km/h (static force + coefficient * v^2), "
                    "expected a positive force",
                )
            )
        elif f > limit:
            slope = f / (2.0 * cw.count * cw.tension_N)
            out.append(
                (
                    loc,
                    f"pantograph {i + 1}: mean contact force {f:.4g} N kinks the contact wire "
                    f"({cw.count} x {cw.tension_N:g} N) to a slope of at least {slope:.2f} beside "
                    f"the contact point, where the model's small-slope wires (A.2.1) overstate its "
                    f"force by {100 * (math.hypot(1.0, slope) - 1):.0f} % (more than Table 2's "
                    f"20 %), expected at most {limit:.0f} N",
                )
            )
    return out


def plausibility_problems(sc: Scenario) -> list[Problem]:
    """Every plausibility error of a scenario (speed, time step, forces, memory), in that order.

    Run by :func:`ocl_sim.assess.inputs.validate_document` once the cross-field rules hold.
    """
    out = speed_problems(sc) + time_step_problems(sc) + contact_force_problems(sc)
    if not out:  # the estimate assumes a runnable time step and speed
        out += memory_problems(sc)
    return out
