"""The pantograph step of ``ocl certify``: the pantograph models of the certified cases against
their rig measurements (IEC 63453 / EN 50318:2018, 6.3; the first step of Figure 1, clause 5.1).

``ocl certify --pantograph PANTO.yaml=RIG.csv[@MEAN_FORCE_N]`` (repeatable) gives a rig curve
for a pantograph model; each is compared as ``ocl pantograph check`` compares it
(:func:`ocl_sim.run.pantograph.check_pantograph`: apparent mass, Q of eq. (5) over 0.5–20 Hz and
0.5–5 Hz, the 90 % criterion). A rig curve belongs to the pantograph of a case when the two
models are the same: the same stages, head first, with the same masses, stiffnesses, dampings,
friction and bump stops (labels, name, description and source are left out; see
:func:`model_key`). Every pantograph model of the cases is listed; one without rig data is *not
assessed*. What the step means for the certificate's verdict: ``docs/pantograph.md``.

Every ``--pantograph`` is parsed, its files read and matched before any case runs
(:func:`load_rig_inputs`, :func:`match_rig_inputs`); a problem is a
:class:`~ocl_sim.errors.ScenarioError` (exit status 2).
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ScenarioError
from ocl_sim.run.pantograph import check_pantograph, is_linear, load_pantograph
from ocl_sim.spec.locations import display_path
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.spec.rig_csv import RigCurve, read_rig_csv

__all__ = [
    "NOT_ASSESSED",
    "RigInput",
    "UsedPantograph",
    "load_rig_inputs",
    "match_rig_inputs",
    "model_key",
    "parse_pantograph_option",
    "pantograph_step",
    "used_pantographs",
]

NOT_ASSESSED = "not assessed (no rig data given)"
"""What the certificate says of a pantograph model without a rig curve."""

_FORM = "expected PANTO.yaml=RIG.csv or PANTO.yaml=RIG.csv@MEAN_FORCE_N"


@dataclass(frozen=True)
class RigInput:
    """One ``--pantograph`` option, read and checked."""

    argument: str
    """The option's text as given."""
    spec: PantographSpec
    files: tuple[Path, ...]
    """The pantograph file and its includes."""
    curve: RigCurve
    mean_force_N: float | None
    """Mean contact force of the rig test [N] (6.3); None for a linear model without one."""


@dataclass(frozen=True)
class UsedPantograph:
    """A pantograph of a certified case."""

    case: str
    """The scenario's name (its case id)."""
    key: str
    """The pantograph's key in the scenario's ``pantographs``."""
    spec: PantographSpec


def model_key(spec: PantographSpec) -> str:
    """Identity of a pantograph model: SHA-256 (16 hex digits) of its stages, head first,
    without their labels — what the apparent mass depends on (mass, stiffness, damping,
    friction, bump stop of each stage), or of its transfer function (6.2.4)."""
    if spec.transfer_function is not None:
        data: object = {"transfer_function": spec.transfer_function.model_dump(mode="json")}
    else:
        data = [s.model_dump(mode="json", exclude={"label"}) for s in spec.stages]
    text = json.dumps(data, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def parse_pantograph_option(text: str) -> tuple[str, str, float | None]:
    """Split ``PANTO=RIG[@MEAN_FORCE_N]`` at the first ``=`` and a last ``@NUMBER``.

    Returns
    -------
    pantograph, rig, mean_force_N
        The pantograph file (or ``ocl:pantographs/NAME``), the rig CSV and the mean force
        (None where none is given; an ``@`` not followed by a number belongs to the path).

    Raises
    ------
    ScenarioError
        No ``=``, an empty side, or a mean force that is not a positive number.
    """
    where = f"--pantograph {text!r}"
    panto, eq, rig = text.partition("=")
    if not eq:
        raise ScenarioError(f"{where}: no '=', {_FORM}")
    force: float | None = None
    head, at, tail = rig.rpartition("@")
    if at:
        try:
            force = float(tail)
        except ValueError:
            force = None
        else:
            rig = head
            if not (math.isfinite(force) and force > 0):
                raise ScenarioError(f"{where}: mean force {tail!r} N, expected a positive force")
    if not panto.strip() or not rig.strip():
        raise ScenarioError(f"{where}: empty pantograph or rig file, {_FORM}")
    return panto.strip(), rig.strip(), force


def load_rig_inputs(options: Sequence[str]) -> list[RigInput]:
    """Parse every ``--pantograph`` and read its pantograph file and rig curve.

    Raises
    ------
    ScenarioError
        A malformed option, a file that does not load (located ``file:line`` lines), or a
        nonlinear model without a mean force; the problems of all options together.
    """
    out: list[RigInput] = []
    problems: list[str] = []
    for text in options:
        try:
            panto, rig, force = parse_pantograph_option(text)
            spec, files = load_pantograph(panto)
            curve = read_rig_csv(rig)
            if force is None and not is_linear(spec):
                raise ScenarioError(
                    f"--pantograph {text!r}: {spec.name!r} has friction or bump stops, so its "
                    "apparent mass depends on the operating point: give the mean contact force "
                    f"at the maximum design speed (6.3), e.g. {text}@120"
                )
            out.append(RigInput(text, spec, files, curve, force))
        except ScenarioError as exc:
            problems.append(str(exc))
    if problems:
        raise ScenarioError("\n".join(problems))
    return out


def used_pantographs(paths: Sequence[Path]) -> list[UsedPantograph]:
    """The pantographs of the scenarios, in the order of the files and of each scenario."""
    out = []
    for path in paths:
        sc = load_scenario(path).scenario
        out += [UsedPantograph(sc.name, k, spec) for k, spec in sc.pantographs.items()]
    return out


def match_rig_inputs(rigs: Sequence[RigInput], used: Sequence[UsedPantograph]) -> None:
    """Check that every rig curve belongs to a pantograph model of the cases, one curve each.

    Raises
    ------
    ScenarioError
        A curve for a model no case uses, or two curves for one model.
    """
    keys = {model_key(u.spec) for u in used}
    seen: dict[str, str] = {}
    problems = []
    for r in rigs:
        k = model_key(r.spec)
        if k not in keys:
            names = sorted({f"{u.spec.name!r}" for u in used})
            problems.append(
                f"--pantograph {r.argument!r}: {display_path(r.files[0])}: the model "
                f"{r.spec.name!r} is not the pantograph of any certified case (the same stages "
                f"with the same parameters); the cases use {', '.join(names)}"
            )
        elif k in seen:
            problems.append(
                f"--pantograph {r.argument!r}: a second rig curve for the model of "
                f"--pantograph {seen[k]!r}: give one per pantograph model"
            )
        else:
            seen[k] = r.argument
    if problems:
        raise ScenarioError("\n".join(problems))


def pantograph_step(
    rigs: Sequence[RigInput],
    used: Sequence[UsedPantograph],
    echo: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """The pantograph step of the certificate (``certificate.json`` ``pantographs``).

    One entry per distinct pantograph model of the cases (:func:`model_key`), in the order the
    cases use them: ``name``, ``model_key``, ``used_by`` (``case/key``), and with a rig curve
    ``assessed: true``, ``verdict`` (pass/fail), ``q_full_pct``, ``q_low_pct`` and ``check``
    (the content of ``pantograph.json``); without one ``assessed: false`` and ``verdict: "not
    assessed"``. The step's verdict: ``fail`` if a model fails, else ``not assessed`` if a
    model has no rig curve, else ``pass``.

    Raises
    ------
    ScenarioError
        As :func:`match_rig_inputs`, or a curve with fewer than two points of 2 kg or more in a
        band (:func:`ocl_sim.run.pantograph.check_pantograph`).
    """
    match_rig_inputs(rigs, used)
    by_key = {model_key(r.spec): r for r in rigs}
    models: dict[str, dict[str, Any]] = {}
    for u in used:
        k = model_key(u.spec)
        if k not in models:
            models[k] = {"name": u.spec.name, "model_key": k, "used_by": [], "assessed": False}
        models[k]["used_by"].append(f"{u.case}/{u.key}")
    for k, m in models.items():
        r = by_key.get(k)
        if r is None:
            m.update(verdict="not assessed", reason=NOT_ASSESSED)
        else:
            check = check_pantograph(r.spec, r.files, r.curve, r.mean_force_N)
            full, low = check["bands"]
            m.update(
                assessed=True,
                verdict=check["verdict"],
                argument=r.argument,
                q_full_pct=full["q_pct"],
                q_low_pct=low["q_pct"],
                check=check,
            )
        if echo is not None:
            echo(_line(m))
    verdicts = {m["verdict"] for m in models.values()}
    verdict = (
        "fail" if "fail" in verdicts else ("not assessed" if "not assessed" in verdicts else "pass")
    )
    return {
        "title": "Pantograph models",
        "clause": "6.3",
        "verdict": verdict,
        "matching": "a rig curve belongs to a case's pantograph when both models have the same "
        "stages with the same parameters (labels and names aside)",
        "models": list(models.values()),
    }


def _line(m: dict[str, Any]) -> str:
    name = f"pantograph {m['name']}"
    if not m["assessed"]:
        return f"{name:<40}  {NOT_ASSESSED.upper()}"
    q = ", ".join(
        f"{b['low_Hz']:g}-{b['high_Hz']:g} Hz {b['q_pct']:.2f} %" for b in m["check"]["bands"]
    )
    return f"{name:<40}  {m['verdict'].upper():<13} Q {q}"
