"""Limits of validation (EN 50318:2018 / IEC 63453, clause 10.3): the one implementation that
``ocl envelope`` (:mod:`ocl_sim.batch.envelope`) and the certificate's coverage
(``ocl certify``, :func:`coverage`) both use.

A simulation validated against line tests (clause 10.2) may be applied to other conditions
only within the limits of 10.3. From each validated case (:func:`scenario_facts` of its
scenario, kept in ``certificate.json`` as the case's ``facts``) come its limits
(:func:`domain_from_facts`); a scenario lies within them when none of these changes
(:func:`within_domain`):

* **10.3.4 speed**: up to the validation speed plus 5 % (:data:`SPEED_ALLOWANCE_WAVE_FRACTION`,
  from the standards data) of the wave propagation velocity of the *validated* model's contact
  wire, ``c = √(T/m')`` (:func:`ocl_sim.assess.quantities.contact_wave_speed_m_s`);
* **10.3.3 wires**: the same numbers of contact, messenger and stitch wires;
* **10.3.2 pantograph configuration**: the same configuration (here: the number of stages of
  the lumped chain, the number of independent contact strips — one head per pantograph in this
  tool — and no active components);
* **10.3.4 pantographs per train**: one versus more than one is a change that is not accepted;
* **10.3.4 frequency range**: the same frequency range of interest (the analysis filter's).

Changes of parameter values (tensions, materials, dropper type, cross-sections, supports),
of the pantograph spacing, of the static and aerodynamic forces, of wire temperatures and
contact-wire height are accepted (10.3.3, 10.3.4) and not compared (:data:`ACCEPTED_CHANGES`).

Every function is pure: scenario or plain dicts in, plain dicts or lines out.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from ocl_sim.assess.quantities import contact_wave_speed_m_s
from ocl_sim.spec.scenario import Scenario
from ocl_sim.standards.analysis import speed_allowance_wave_fraction

__all__ = [
    "ACCEPTED_CHANGES",
    "NOT_ACCEPTED",
    "SPEED_ALLOWANCE_WAVE_FRACTION",
    "assess_envelope",
    "coverage",
    "domain_from_facts",
    "max_speed_kmh",
    "pantographs_per_train",
    "scenario_facts",
    "within_domain",
]

#: Clause 10.3.4: the speed may rise by this share of the contact wire's wave speed (0.05).
SPEED_ALLOWANCE_WAVE_FRACTION = speed_allowance_wave_fraction()
#: m/s → km/h.
_M_S_TO_KMH = 3.6
#: The changes 10.3 accepts (listed in words in the certificate).
ACCEPTED_CHANGES = (
    "pantographs assessed according to 6.3 with the same configuration (10.3.2)",
    "values of OCL parameters: tensions, materials, dropper type, cross-sections, "
    "support characteristics (10.3.3)",
    "distance between the pantographs of a train (10.3.4)",
    "static and aerodynamic pantograph forces (10.3.4)",
    "wire temperatures and contact wire height (10.3.4)",
)
#: The changes 10.3 does not accept (:func:`within_domain` compares them).
NOT_ACCEPTED = (
    "another number of independent contact strips, active components (10.3.2)",
    "another number of contact, messenger, auxiliary or stitch wires (10.3.3)",
    "another frequency range of interest (10.3.4)",
    "one instead of several pantographs per train or the reverse (10.3.4)",
)


def scenario_facts(scenario: Scenario) -> dict[str, Any]:
    """What 10.3 compares, from a scenario (a validated case's ``facts`` in the certificate).

    Returns
    -------
    dict
        ``name``, ``catenary`` (the line's name), ``contact_wires``, ``messenger_wires``,
        ``stitch_wires``, ``speed_kmh``, ``contact_wave_speed_m_s`` (``√(T/m')`` of one
        contact wire), ``n_pantographs``, ``pantographs`` (sorted names of the models),
        ``pantograph_stages`` (sorted set, of the lumped chains),
        ``transfer_function_pantographs`` (whether a pantograph is a transfer function, 6.2.4),
        ``contact_strips`` (independent strips per pantograph), ``active_pantographs``,
        ``frequency_range_Hz``.
    """
    wires = scenario.catenary.wires
    panto = [scenario.pantographs[t.pantograph] for t in scenario.operation.train]
    return {
        "name": scenario.name,
        "catenary": scenario.catenary.name,
        "contact_wires": int(wires.contact.count),
        "messenger_wires": 1,
        "stitch_wires": 0 if wires.stitch is None else 1,
        "speed_kmh": float(scenario.operation.speed_kmh),
        "contact_wave_speed_m_s": float(contact_wave_speed_m_s(scenario)),
        "n_pantographs": len(panto),
        "pantographs": sorted({p.name for p in panto}),
        "pantograph_stages": sorted({len(p.stages) for p in panto if p.stages is not None}),
        "transfer_function_pantographs": any(p.is_transfer_function for p in panto),
        "contact_strips": 1,
        "active_pantographs": False,
        "frequency_range_Hz": [0.0, float(scenario.analysis.filter.cutoff_Hz)],
    }


def max_speed_kmh(validation_speed_kmh: float, contact_wave_speed_m_s: float) -> float:
    """Highest speed a validated case covers (10.3.4) [km/h].

    The validation speed plus :data:`SPEED_ALLOWANCE_WAVE_FRACTION` of the validated model's
    contact-wire wave speed (m/s, converted to km/h).
    """
    allowance = _M_S_TO_KMH * SPEED_ALLOWANCE_WAVE_FRACTION * float(contact_wave_speed_m_s)
    return float(validation_speed_kmh) + allowance


def pantographs_per_train(n_pantographs: int) -> str:
    """``"one"`` or ``"more than one"``: the change 10.3.4 does not accept."""
    return "one" if int(n_pantographs) == 1 else "more than one"


def domain_from_facts(facts: dict[str, Any], validated_by: str) -> dict[str, Any]:
    """The limits of validity of one validated case (10.3) from its facts.

    ``facts`` as :func:`scenario_facts` gives them; ``catenary``, ``pantographs``,
    ``messenger_wires``, ``contact_strips`` and ``active_pantographs`` may be missing (facts of
    older certificates) and then read ``None``, ``[]``, 1, 1 and False.

    Returns
    -------
    dict
        ``validated_by``, ``catenary``, ``contact_wires``, ``messenger_wires``,
        ``stitch_wires``, ``pantographs``, ``pantograph_stages``, ``contact_strips``,
        ``active_pantographs``, ``pantographs_per_train``, ``validation_speed_kmh``,
        ``contact_wave_speed_m_s``, ``max_speed_kmh`` (:func:`max_speed_kmh`),
        ``frequency_range_Hz``.
    """
    c = float(facts["contact_wave_speed_m_s"])
    return {
        "validated_by": validated_by,
        "catenary": facts.get("catenary"),
        "contact_wires": int(facts["contact_wires"]),
        "messenger_wires": int(facts.get("messenger_wires", 1)),
        "stitch_wires": int(facts["stitch_wires"]),
        "pantographs": list(facts.get("pantographs", [])),
        "pantograph_stages": list(facts["pantograph_stages"]),
        "transfer_function_pantographs": bool(facts.get("transfer_function_pantographs", False)),
        "contact_strips": int(facts.get("contact_strips", 1)),
        "active_pantographs": bool(facts.get("active_pantographs", False)),
        "pantographs_per_train": pantographs_per_train(facts["n_pantographs"]),
        "validation_speed_kmh": float(facts["speed_kmh"]),
        "contact_wave_speed_m_s": c,
        "max_speed_kmh": max_speed_kmh(facts["speed_kmh"], c),
        "frequency_range_Hz": [float(v) for v in facts["frequency_range_Hz"]],
    }


def within_domain(facts: dict[str, Any], domain: dict[str, Any]) -> list[str]:
    """Why a scenario is outside one validated case's limits (empty: within them)."""
    why = []
    v, vmax = facts["speed_kmh"], domain["max_speed_kmh"]
    if v > vmax + 1e-9:
        why.append(
            f"speed {v:g} km/h above {vmax:.1f} km/h = validation speed "
            f"{domain['validation_speed_kmh']:g} km/h + {100 * SPEED_ALLOWANCE_WAVE_FRACTION:g} % "
            f"of the contact wire's wave speed {domain['contact_wave_speed_m_s']:.1f} m/s "
            "(10.3.4)"
        )
    for key, what in (
        ("contact_wires", "contact wires"),
        ("messenger_wires", "messenger wires"),
        ("stitch_wires", "stitch wires"),
    ):
        if int(facts[key]) != int(domain[key]):
            why.append(f"{facts[key]} {what}, validated with {domain[key]} (10.3.3)")
    if list(facts["pantograph_stages"]) != list(domain["pantograph_stages"]):
        why.append(
            f"pantograph configuration: {_stages(facts['pantograph_stages'])}, validated with "
            f"{_stages(domain['pantograph_stages'])} (10.3.2)"
        )
    tf, tf_domain = (bool(x.get("transfer_function_pantographs", False)) for x in (facts, domain))
    if tf != tf_domain:
        what = {True: "a transfer function (6.2.4)", False: "lumped chains only"}
        why.append(f"pantograph model: {what[tf]}, validated with {what[tf_domain]} (10.3.2)")
    if int(facts.get("contact_strips", 1)) != int(domain.get("contact_strips", 1)):
        why.append(
            f"{facts['contact_strips']} independent contact strips, validated with "
            f"{domain['contact_strips']} (10.3.2)"
        )
    if bool(facts.get("active_pantographs")) != bool(domain.get("active_pantographs")):
        why.append("pantograph with/without active components differs (10.3.2)")
    per_train = pantographs_per_train(facts["n_pantographs"])
    if per_train != domain["pantographs_per_train"]:
        why.append(
            f"{per_train} pantograph per train, validated with "
            f"{domain['pantographs_per_train']} (10.3.4)"
        )
    fr, fd = facts["frequency_range_Hz"], domain["frequency_range_Hz"]
    if any(abs(float(a) - float(b)) > 1e-9 for a, b in zip(fr, fd, strict=True)):
        why.append(
            f"frequency range {fr[0]:g}–{fr[1]:g} Hz, validated for {fd[0]:g}–{fd[1]:g} Hz (10.3.4)"
        )
    return why


def _stages(stages: Sequence[int]) -> str:
    if not stages:
        return "no lumped chain"
    return " / ".join(f"{n}-stage" for n in stages) + " lumped chain"


def assess_envelope(facts: dict[str, Any], domains: Iterable[dict[str, Any]]) -> dict[str, Any]:
    """Whether a scenario lies within the limits of at least one validated case.

    Returns
    -------
    dict
        ``{"scenario", "within", "clause": "10.3", "covered_by": [ids], "cases":
        [{"validated_by", "within", "reasons", "max_speed_kmh"}]}``; ``within`` is False when
        no case covers it (also when there is no validated case at all).
    """
    cases = []
    for d in domains:
        why = within_domain(facts, d)
        cases.append(
            {
                "validated_by": d["validated_by"],
                "within": not why,
                "reasons": why,
                "max_speed_kmh": d["max_speed_kmh"],
            }
        )
    return {
        "scenario": facts.get("name"),
        "clause": "10.3",
        "within": any(c["within"] for c in cases),
        "covered_by": [c["validated_by"] for c in cases if c["within"]],
        "cases": cases,
    }


def coverage(cases: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """What the validation covers (clause 10.3), derived from the *passed* line-test cases.

    For each passed line-test validation (a certificate entry with ``kind``, ``passed``, ``id``
    and ``facts``): its limits (:func:`domain_from_facts`) — the configuration that must not
    change (10.3.2, 10.3.3: pantograph configuration, number of contact, messenger and stitch
    wires; 10.3.4: one or several pantographs, frequency range of interest) and the highest
    speed covered (10.3.4). Where no line test passed, the tool is not validated for any
    application (Figure 1: the line-test validation is the final assessment).

    Returns
    -------
    dict
        ``clause``, ``validated``, ``desktop_assessment_passed``, ``domains``,
        ``accepted_changes``, ``not_accepted``.
    """
    passed = [c for c in cases if c["kind"] == "line_test" and c["passed"]]
    desktop = [c for c in cases if c["kind"] == "reference_model"]
    domains = [domain_from_facts(c["facts"], c["id"]) for c in passed]
    return {
        "clause": "10.3",
        "validated": bool(domains),
        "desktop_assessment_passed": bool(desktop) and all(c["passed"] for c in desktop),
        "domains": domains,
        "accepted_changes": list(ACCEPTED_CHANGES),
        "not_accepted": list(NOT_ACCEPTED),
    }
