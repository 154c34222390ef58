"""``ocl envelope``: the validated cases, read from results, whose limits (clause 10.3) a
scenario is compared with.

The rules of 10.3 — what is compared, the limits of a validated case, why a scenario lies
outside them — are :mod:`ocl_sim.assess.validity`, the one implementation that the
certificate's coverage uses too; this module says where the validated cases come from
(:func:`validated_domains`).

Only a line test whose results pass is a validated case (10.2, Figure 1); a scenario is never
validated by itself. The cases are read from an ``ocl certify`` folder (``certificate.json``)
or from ``ocl run`` folders. Without a folder the certificate in ``./certificate`` (the default
output of ``ocl certify``) is read where it exists; otherwise nothing is validated.

A run folder counts only when its files belong together and are unchanged
(:func:`ocl_sim.run.folder.read_run_folder`): reading results is why this module sits in
``batch/``, above the run stage, while the rules themselves are in ``assess/``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ocl_sim import __version__
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.validity import (
    assess_envelope,
    domain_from_facts,
    scenario_facts,
)
from ocl_sim.errors import OclError, ScenarioError
from ocl_sim.run.folder import read_run_folder
from ocl_sim.spec.files import input_sha256

__all__ = [
    "DEFAULT_CERTIFICATE_DIR",
    "HOW_TO_VALIDATE",
    "SHIPPED_LINE_TESTS",
    "envelope_command",
    "validated_domains",
]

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


def _not_validated(name: str, verdict: Any, total: int, passed: int, error: Any = None) -> str:
    """The line saying why a line-test case with results is not a validated case."""
    if verdict == "error":
        return f"{name}: not validated: the run failed ({error})"
    if verdict == "none" or not total:
        return f"{name}: not validated: no checks (not assessed)"
    return f"{name}: not validated: {total - passed} of {total} checks fail"


def validated_domains(
    validated: Path | None = None,
) -> tuple[list[dict[str, Any]], list[str]]:
    """Limits of the validated cases, and lines on where they come from and what was skipped.

    Only a line-test case (10.2) whose results pass is a validated case; a failed one gives a
    line ``"<id>: not validated: N of M checks fail"``.

    Parameters
    ----------
    validated
        A folder with ``certificate.json`` (``ocl certify``: its line-test cases that passed,
        with their ``facts``), one run folder or a folder of run folders (``ocl run``:
        ``summary.json`` whose verdict is ``pass`` and whose target is a line test; the facts
        from the run's ``scenario.resolved.yaml``, which must be the one ``summary.json`` was
        computed from). ``None``: :data:`DEFAULT_CERTIFICATE_DIR` (``./certificate``, where
        ``ocl certify`` writes by default) if it holds ``certificate.json``; otherwise there
        are no results and nothing is validated (no domains, and a line saying how to get them).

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
        raise ScenarioError(
            f"{validated}: not a folder; expected the output of ocl certify (certificate.json) "
            "or ocl run folders (summary.json)"
        )
    cert = validated / "certificate.json"
    if cert.is_file():
        return _certificate_domains(cert, notes), notes
    if (validated / "summary.json").is_file():
        summaries = [validated / "summary.json"]
    else:
        summaries = sorted(validated.glob("*/summary.json"))
    if not summaries:
        notes.append(f"{validated}: no certificate.json and no run folder (*/summary.json)")
        return [], notes
    notes.append(f"validated cases from the run folders in {validated}")
    out = []
    for summary in summaries:
        domain = _run_domain(summary.parent, notes)
        if domain is not None:
            out.append(domain)
    return out, notes


def _certificate_domains(cert: Path, notes: list[str]) -> list[dict[str, Any]]:
    """The passed line-test cases of an ``ocl certify`` ``certificate.json``."""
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
    return out


def _run_domain(folder: Path, notes: list[str]) -> dict[str, Any] | None:
    """The limits of one ``ocl run`` folder's line test where its results pass, else a note."""
    name = folder.name
    try:  # only a folder whose files belong together and are unchanged (manifest.json)
        summary = read_run_folder(folder, series=False).summary
    except OclError as exc:
        first = exc.messages[0] if getattr(exc, "messages", None) else str(exc)
        notes.append(f"{name}: not validated: {first}")
        return None
    resolved = folder / "scenario.resolved.yaml"
    if not resolved.is_file():
        notes.append(f"{name}: no scenario.resolved.yaml, skipped")
        return None
    sc = load_scenario(resolved).scenario
    if sc.validation.dynamic.kind != "line_test":
        notes.append(f"{name}: not a line test (10.2), not a validated case")
        return None
    if summary.input_sha256 != input_sha256(sc):
        notes.append(
            f"{name}: not validated: scenario.resolved.yaml is not the one summary.json "
            "was computed from"
        )
        return None
    if summary.verdict != "pass":
        notes.append(
            _not_validated(name, summary.verdict, summary.checks_total, summary.checks_passed)
        )
        return None
    return domain_from_facts(scenario_facts(sc), name)


def envelope_command(scenario: Path, validated: Path | None, echo) -> int:
    """``ocl envelope``: whether ``scenario`` lies within the limits of validation (10.3).

    Prints the notes on the validated results, one line per validated case (within/outside and
    why) and the conclusion with ``echo``; returns the exit status, 0 within, 1 outside (also
    when nothing is validated). Raises :class:`~ocl_sim.errors.OclError` for bad input.
    """
    facts = scenario_facts(load_scenario(scenario).scenario)
    domains, notes = validated_domains(validated)
    for note in notes:
        echo(note)
    res = assess_envelope(facts, domains)
    for case in res["cases"]:
        state = "within" if case["within"] else "outside"
        echo(f"{case['validated_by']}: {state} (speed up to {case['max_speed_kmh']:.1f} km/h)")
        for why in case["reasons"]:
            echo(f"  - {why}")
    if not domains:
        echo(
            "no validated case: only a line test (clause 10.2) whose results pass validates; "
            + HOW_TO_VALIDATE
        )
    covered = f" of {', '.join(res['covered_by'])}" if res["covered_by"] else ""
    within = "WITHIN" if res["within"] else "OUTSIDE"
    echo(f"{facts['name']}: {within} the limits of validation (10.3){covered}")
    return 0 if res["within"] else 1
