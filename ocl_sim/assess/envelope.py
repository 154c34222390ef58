"""Limits of validation (EN 50318:2018 / IEC 63453, clause 10.3): ``ocl envelope``.

A simulation validated against line tests (clause 10.2) may be applied to other conditions
only within the limits of 10.3. For a scenario this module says whether it lies within the
limits of at least one validated case, and where not, why:

* **10.3.4 speed**: up to the validation speed plus 5 % of the wave propagation velocity of
  the *validated* model's contact wire, ``c = √(T/m')``;
* **10.3.3 wires**: the same numbers of contact, messenger and stitch wires;
* **10.3.2 pantograph configuration**: the same configuration (here: the number of stages of
  the lumped chain, the number of independent contact strips — one head per pantograph in this
  tool — and no active components);
* **10.3.4 pantographs per train**: one versus more than one is a change that is not accepted;
* **10.3.4 frequency range**: the same frequency range of interest (the analysis filter's).

Changes of parameter values (tensions, materials, dropper type, cross-sections, supports),
of the pantograph spacing, of the static and aerodynamic forces, of wire temperatures and
contact-wire height are accepted (10.3.3, 10.3.4) and not compared.

The comparison is pure (:func:`scenario_facts`, :func:`within_domain`, :func:`assess_envelope`);
:func:`validated_domains` reads the validated cases from results: an ``ocl certify`` folder
(``certificate.json``) or ``ocl run`` folders. Only a line test whose results pass is a
validated case (10.2, Figure 1); a scenario is never validated by itself. Without a folder
the certificate in ``./certificate`` (the default output of ``ocl certify``) is read where it
exists; otherwise nothing is validated.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from ocl_sim.standards.tables import speed_allowance_wave_fraction

__all__ = [
    "DEFAULT_CERTIFICATE_DIR",
    "HOW_TO_VALIDATE",
    "SHIPPED_LINE_TESTS",
    "SPEED_ALLOWANCE_WAVE_FRACTION",
    "assess_envelope",
    "domain_from_facts",
    "scenario_facts",
    "validated_domains",
    "within_domain",
]

#: Clause 10.3.4: the speed may rise by this share of the contact wire's wave speed.
SPEED_ALLOWANCE_WAVE_FRACTION = speed_allowance_wave_fraction()
#: The shipped line tests (clause 10.2, Annex B) of the validation suite (``ocl certify``); they
#: validate only through results that pass.
SHIPPED_LINE_TESTS = ("annexB1", "annexB2")
#: Where ``validated_domains(None)`` looks for a certificate: ``ocl certify``'s default output.
DEFAULT_CERTIFICATE_DIR = Path("certificate")
#: How to obtain validated cases (printed when there are none).
HOW_TO_VALIDATE = (
    "run `ocl certify -o DIR` (its suite includes the line tests "
    f"{', '.join(SHIPPED_LINE_TESTS)}), then `ocl envelope SCENARIO --validated DIR`"
)


def scenario_facts(scenario) -> dict[str, Any]:
    """What 10.3 compares, from a scenario.

    Returns
    -------
    dict
        ``name``, ``contact_wires``, ``messenger_wires``, ``stitch_wires``, ``speed_kmh``,
        ``contact_wave_speed_m_s`` (``√(T/m')`` of one contact wire), ``n_pantographs``,
        ``pantograph_stages`` (sorted set), ``contact_strips`` (independent strips per
        pantograph), ``active_pantographs``, ``frequency_range_Hz``.
    """
    wires = scenario.catenary.wires
    cw = wires.contact
    panto = [scenario.pantographs[t.pantograph] for t in scenario.operation.train]
    return {
        "name": scenario.name,
        "contact_wires": int(cw.count),
        "messenger_wires": 1,
        "stitch_wires": 0 if wires.stitch is None else 1,
        "speed_kmh": float(scenario.operation.speed_kmh),
        "contact_wave_speed_m_s": math.sqrt(cw.tension_N / cw.mass_per_length_kg_m),
        "n_pantographs": len(panto),
        "pantograph_stages": sorted({len(p.stages) for p in panto}),
        "contact_strips": 1,
        "active_pantographs": False,
        "frequency_range_Hz": [0.0, float(scenario.analysis.filter.cutoff_Hz)],
    }


def domain_from_facts(facts: dict[str, Any], validated_by: str) -> dict[str, Any]:
    """The limits of validity of one validated case (10.3) from its facts."""
    c = float(facts["contact_wave_speed_m_s"])
    return {
        "validated_by": validated_by,
        "contact_wires": int(facts["contact_wires"]),
        "messenger_wires": int(facts.get("messenger_wires", 1)),
        "stitch_wires": int(facts["stitch_wires"]),
        "pantograph_stages": list(facts["pantograph_stages"]),
        "contact_strips": int(facts.get("contact_strips", 1)),
        "active_pantographs": bool(facts.get("active_pantographs", False)),
        "pantographs_per_train": "one" if int(facts["n_pantographs"]) == 1 else "more than one",
        "validation_speed_kmh": float(facts["speed_kmh"]),
        "contact_wave_speed_m_s": c,
        "max_speed_kmh": float(facts["speed_kmh"]) + 3.6 * SPEED_ALLOWANCE_WAVE_FRACTION * c,
        "frequency_range_Hz": [float(v) for v in facts["frequency_range_Hz"]],
    }


def within_domain(facts: dict[str, Any], domain: dict[str, Any]) -> list[str]:
    """Why a scenario is outside one validated case's limits (empty: within them)."""
    why = []
    v, vmax = facts["speed_kmh"], domain["max_speed_kmh"]
    if v > vmax + 1e-9:
        why.append(
            f"speed {v:g} km/h above {vmax:.1f} km/h = validation speed "
            f"{domain['validation_speed_kmh']:g} km/h + 5 % of the contact wire's wave speed "
            f"{domain['contact_wave_speed_m_s']:.1f} m/s (10.3.4)"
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
    if int(facts.get("contact_strips", 1)) != int(domain.get("contact_strips", 1)):
        why.append(
            f"{facts['contact_strips']} independent contact strips, validated with "
            f"{domain['contact_strips']} (10.3.2)"
        )
    if bool(facts.get("active_pantographs")) != bool(domain.get("active_pantographs")):
        why.append("pantograph with/without active components differs (10.3.2)")
    per_train = "one" if int(facts["n_pantographs"]) == 1 else "more than one"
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


def _load(path: Path):
    from ocl_sim.assess.inputs import load_scenario

    return load_scenario(path).scenario


def _not_validated(name: str, verdict: Any, total: int, passed: int, error: Any = None) -> str:
    """The line saying why a line-test case with results is not a validated case."""
    if verdict == "error":
        return f"{name}: not validated: the run failed ({error})"
    if verdict == "none" or not total:
        return f"{name}: not validated: no checks (not assessed)"
    return f"{name}: not validated: {total - passed} of {total} checks fail"


def validated_domains(validated: Path | None = None) -> tuple[list[dict[str, Any]], list[str]]:
    """Limits of the validated cases, and lines on where they come from and what was skipped.

    Only a line-test case (10.2) whose results pass is a validated case; a failed one gives a
    line ``"<id>: not validated: N of M checks fail"``.

    ``validated``: a folder with ``certificate.json`` (``ocl certify``: its line-test cases
    that passed, with their ``facts``), one run folder or a folder of run folders (``ocl run``:
    ``summary.json`` whose verdict is ``pass`` and whose target is a line test; the facts from
    the run's ``scenario.resolved.yaml``, which must be the one ``summary.json`` was computed
    from). ``None``: :data:`DEFAULT_CERTIFICATE_DIR` (``./certificate``, where ``ocl certify``
    writes by default) if it holds ``certificate.json``; otherwise there are no results and
    nothing is validated (no domains, and a line saying how to get them).

    Raises
    ------
    ScenarioError
        ``validated`` is not a folder (exit status 2).
    """
    notes: list[str] = []
    if validated is None:
        if not (DEFAULT_CERTIFICATE_DIR / "certificate.json").is_file():
            notes.append(
                "no results given (--validated DIR) and no "
                f"./{DEFAULT_CERTIFICATE_DIR}/certificate.json: nothing is validated without "
                "the results of passed line tests (clause 10.2)"
            )
            return [], notes
        validated = DEFAULT_CERTIFICATE_DIR
    validated = Path(validated)
    if not validated.is_dir():
        from ocl_sim.errors import ScenarioError

        raise ScenarioError(
            f"{validated}: not a folder; expected the output of ocl certify (certificate.json) "
            "or ocl run folders (summary.json)"
        )
    cert = validated / "certificate.json"
    if cert.is_file():
        from ocl_sim import __version__

        data = json.loads(cert.read_text(encoding="utf-8"))
        tool = data.get("tool") or {}
        notes.append(
            f"validated cases from {cert} (ocl certify of {data.get('date', '?')}, "
            f"{tool.get('name', 'ocl-sim')} {tool.get('version', '?')})"
        )
        if tool.get("version") not in (None, __version__):
            notes.append(
                f"the certificate was made by version {tool.get('version')}, this is "
                f"{__version__}: certify again to validate this version"
            )
        out = []
        for c in data.get("cases", []):
            if c.get("kind") != "line_test":
                continue
            name = str(c.get("id"))
            if not c.get("passed") or c.get("verdict", "pass") != "pass":
                notes.append(
                    _not_validated(
                        name,
                        c.get("verdict"),
                        int(c.get("checks_total") or 0),
                        int(c.get("checks_passed") or 0),
                        c.get("error"),
                    )
                )
                continue
            if "facts" not in c:
                notes.append(f"{name}: not validated: no facts of its line in the certificate")
                continue
            out.append(domain_from_facts(c["facts"], name))
        return out, notes
    if (validated / "summary.json").is_file():
        summaries = [validated / "summary.json"]
    else:
        summaries = sorted(validated.glob("*/summary.json"))
    if not summaries:
        notes.append(f"{validated}: no certificate.json and no run folder (*/summary.json)")
        return [], notes
    notes.append(f"validated cases from the run folders in {validated}")
    out = []
    from ocl_sim.errors import OclError
    from ocl_sim.results.files import read_run_folder

    for summary in summaries:
        name = summary.parent.name
        try:  # only a folder whose files belong together and are unchanged (manifest.json)
            data = read_run_folder(summary.parent, series=False).summary
        except OclError as exc:
            first = exc.messages[0] if getattr(exc, "messages", None) else str(exc)
            notes.append(f"{name}: not validated: {first}")
            continue
        resolved = summary.parent / "scenario.resolved.yaml"
        if not resolved.is_file():
            notes.append(f"{name}: no scenario.resolved.yaml, skipped")
            continue
        sc = _load(resolved)
        if sc.validation.dynamic.kind != "line_test":
            notes.append(f"{name}: not a line test (10.2), not a validated case")
            continue
        if "input_sha256" in data:
            from ocl_sim.spec.files import input_sha256

            if data["input_sha256"] != input_sha256(sc):
                notes.append(
                    f"{name}: not validated: scenario.resolved.yaml is not the one summary.json "
                    "was computed from"
                )
                continue
        checks = data.get("checks") or []
        if data.get("verdict") != "pass":
            notes.append(
                _not_validated(
                    name,
                    data.get("verdict"),
                    len(checks),
                    sum(1 for c in checks if c.get("passed")),
                )
            )
            continue
        out.append(domain_from_facts(scenario_facts(sc), name))
    return out, notes
