"""``ocl certify``: the validation certificate of the tool (EN 50318:2018, Figure 1, 10.3).

Runs a set of cases — by default the validation suite: the static check of clause 7.3 of every
line of the suite that names a reference table, the desktop assessment of clause 11 (Annex A
combinations 1–5) and the line-test validation of clause 10 (``annexB1``, ``annexB2``) — in
parallel where the machine allows, and writes ``certificate.html`` and ``certificate.json``
into the output folder, beside one results folder per case (each run with its
``report.html``). What the certificate says and why is described in ``docs/report.md``.

A case passes when it has checks and all of them pass; a case without checks (a dynamic target
the tool cannot compare yet) is *not assessed* and does not pass. The certificate passes when
every case passes and no pantograph model fails its rig comparison (6.3, the first step of
Figure 1: :mod:`ocl_sim.batch.certify_pantograph`; a model without rig data is *not assessed*
and does not fail the certificate, docs/pantograph.md).

This module plans and runs the cases and puts the certificate together; the fields of each
entry, the process and inputs sections and the two files come from
:mod:`ocl_sim.report.certificate`, the coverage of clause 10.3 from
:func:`ocl_sim.assess.validity.coverage` (the rules ``ocl envelope`` applies too).
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Callable, Sequence
from concurrent.futures import as_completed
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.memory import memory_estimate
from ocl_sim.assess.static_check import run_static_check
from ocl_sim.assess.validity import coverage, scenario_facts
from ocl_sim.batch.certify_pantograph import (
    load_rig_inputs,
    match_rig_inputs,
    pantograph_step,
    used_pantographs,
)
from ocl_sim.batch.executors import default_jobs, local_pool
from ocl_sim.errors import OclError, ScenarioError
from ocl_sim.paths import scenarios_dir
from ocl_sim.report.certificate import (
    certificate_json_text,
    inputs_section,
    pantograph_process_step,
    process_section,
    render_certificate_html,
    run_entry_fields,
    static_entry_fields,
)
from ocl_sim.report.identity import machine_identity, now_utc, tool_identity
from ocl_sim.report.static import write_static_results
from ocl_sim.results.atomic import check_output_folder, write_text_atomic
from ocl_sim.results.locks import clean_stale
from ocl_sim.run.run import run_scenario
from ocl_sim.spec.files import input_sha256

__all__ = [
    "CERTIFICATE_KEYS",
    "STAGES",
    "SUITE",
    "Case",
    "certificate_verdict",
    "default_scenarios",
    "plan_cases",
    "run_case",
    "write_certificate",
]

#: The validation suite (scenario file names in the shipped library).
SUITE = (
    "annexA_id1",
    "annexA_id2",
    "annexA_id3",
    "annexA_id4",
    "annexA_id5",
    "annexB1",
    "annexB2",
)
#: Keys always present in ``certificate.json``.
CERTIFICATE_KEYS = (
    "verdict",
    "tool",
    "cases",
    "process",
    "coverage",
    "inputs",
    "date",
    "machine",
)

#: The steps of Figure 1 (clause 5.1), in order.
STAGES = {
    "static": ("Static check of the overhead contact line model", "7.3"),
    "reference_model": ("Desktop assessment with reference models", "11"),
    "line_test": ("Line-test data validation", "10"),
    "other": ("Other runs (no validation target)", "9"),
}


@dataclass(frozen=True)
class Case:
    """One case of the certificate.

    Attributes
    ----------
    id
        Unique name (results folder), e.g. ``annexA_id1`` or ``static-annexA_id1``.
    kind
        ``static`` (7.3), ``reference_model`` (11), ``line_test`` (10) or ``other``.
    path
        The scenario file.
    cost
        Estimated work of a dynamic run, DOFs × time steps
        (:func:`~ocl_sim.assess.memory.memory_estimate`; 0 for a static case): the pool takes
        the heaviest first.
    method
        ``solver.method`` for the dynamic run (``ocl certify --method``), or ``None``: the
        scenario's own.
    """

    id: str
    kind: str
    path: str
    cost: float = 0.0
    method: str | None = None


def default_scenarios() -> list[Path]:
    """The scenario files of the validation suite :data:`SUITE`."""
    root = scenarios_dir()
    return [root / f"{name}.yaml" for name in SUITE]


def plan_cases(paths: Sequence[Path], method: str | None = None) -> list[Case]:
    """The cases of some scenario files: a static check where the scenario names a table
    (one per distinct table and line), and a dynamic run of each (with ``solver.method``
    ``method`` where given).

    Raises
    ------
    ScenarioError
        If a file does not load (nothing is run then).
    """
    cases: list[Case] = []
    statics: set[tuple[str, str]] = set()
    for path in paths:
        loaded = load_scenario(path)
        sc = loaded.scenario
        st = sc.validation.static
        if st is not None:
            line = hashlib.sha256(
                json.dumps(sc.catenary.model_dump(mode="json"), sort_keys=True).encode()
            ).hexdigest()
            key = (st.table, line)
            if key not in statics:
                statics.add(key)
                cases.append(Case(f"static-{sc.name}", "static", str(Path(path))))
        kind = sc.validation.dynamic.kind
        kind = kind if kind in ("reference_model", "line_test") else "other"
        est = memory_estimate(sc)
        cost = float(est.n_dof) * est.n_steps
        cases.append(Case(sc.name, kind, str(Path(path)), cost, method))
    ids = [c.id for c in cases]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise ScenarioError(f"two scenarios share the name {dupes[0]!r}: rename one")
    return cases


def run_case(case: Case, output_dir: str) -> dict[str, Any]:
    """Run one case (in a worker process) and return its certificate entry.

    Never raises for a model or solver problem: the entry then has ``verdict: "error"`` and
    the message.
    """
    t0 = time.perf_counter()
    out = Path(output_dir)
    stage, clause = STAGES[case.kind]
    entry: dict[str, Any] = {
        "id": case.id,
        "kind": case.kind,
        "stage": stage,
        "clause": clause,
        "scenario_file": case.path,
        "table": None,
        "failed": [],
        "passed_only_at_printed_precision": [],
        "key_figures": None,
        "report": None,
    }
    try:
        loaded = load_scenario(case.path)
        if case.method is not None and case.kind != "static":
            solver = loaded.scenario.solver.model_copy(update={"method": case.method})
            sc = loaded.scenario.model_copy(update={"solver": solver})
            loaded = replace(loaded, scenario=sc)
        sc = loaded.scenario
        entry["scenario"] = sc.name
        entry["description"] = sc.description or ""
        entry["input_files"] = loaded.input_hashes()
        entry["facts"] = scenario_facts(sc)
        if case.kind == "static":
            result = run_static_check(sc)
            table = sc.validation.static.table
            folder = write_static_results(result, table, out / "static")
            entry.update(static_entry_fields(result, table))
            entry["report"] = str((folder / "static.html").relative_to(out))
            entry["input_sha256"] = input_sha256(sc)
        else:
            res = run_scenario(loaded, out, progress=False)
            entry.update(run_entry_fields(res.summary))
            entry["report"] = str((res.folder / "report.html").relative_to(out))
            if sc.validation.dynamic.kind == "line_test":
                entry["table"] = entry["table"] or f"Table {sc.validation.dynamic.table}"
    except OclError as exc:
        entry.update(
            verdict="error",
            error=str(exc),
            checks_total=0,
            checks_passed=0,
            checks_passed_strict=0,
        )
    entry["passed"] = entry.get("verdict") == "pass"
    entry["duration_s"] = time.perf_counter() - t0
    return entry


def certificate_verdict(cases: list[dict], pantographs: dict | None = None) -> str:
    """``"pass"`` when there are cases, every one passed and the pantograph step (6.3) did not
    fail (``pantographs``: the block of :func:`ocl_sim.batch.certify_pantograph.pantograph_step`;
    *not assessed* does not fail), else ``"fail"``."""
    if pantographs is not None and pantographs["verdict"] == "fail":
        return "fail"
    return "pass" if cases and all(c["passed"] for c in cases) else "fail"


def write_certificate(
    paths: Sequence[Path] | None,
    output_dir: Path,
    jobs: int | None = None,
    echo: Callable[[str], None] | None = None,
    pantographs: Sequence[str] = (),
    method: str | None = None,
) -> dict[str, Any]:
    """Run the cases of ``paths`` (default: :data:`SUITE`) and write the certificate.

    Parameters
    ----------
    paths
        Scenario files; ``None`` or empty for the validation suite.
    output_dir
        Folder for ``certificate.html``, ``certificate.json`` and one results folder per case
        (``<scenario>/`` for runs, ``static/<scenario>/`` for static checks).
    jobs
        Worker processes (default :func:`ocl_sim.batch.executors.default_jobs`); 1 runs in
        this process.
    echo
        Called with one line per pantograph model and per finished case.
    pantographs
        ``PANTO.yaml=RIG.csv[@MEAN_FORCE_N]`` texts (``--pantograph``): rig curves of the
        cases' pantograph models, compared first (6.3); read and matched before any case runs.
    method
        ``solver.method`` of every dynamic case (``direct``, ``window``), or ``None``: each
        scenario's own (``certificate.json`` ``solver_method``).

    Returns
    -------
    dict
        The certificate (``certificate.json``).
    """
    files = list(paths) if paths else default_scenarios()
    cases = plan_cases(files, method)
    rigs = load_rig_inputs(pantographs)  # bad input: exit 2 before anything runs
    used = used_pantographs(files)
    match_rig_inputs(rigs, used)
    output_dir = Path(output_dir)
    # before anything runs: the folder, the case folders and the certificate files
    check_output_folder(output_dir, ["static", *(c.id for c in cases if c.kind != "static")])
    statics = [c.id.removeprefix("static-") for c in cases if c.kind == "static"]
    check_output_folder(output_dir / "static", statics)
    for name in ("certificate.json", "certificate.html"):
        if (output_dir / name).is_dir():
            raise ScenarioError(f"{output_dir / name}: is a folder, expected a file you can write")
    t0 = time.perf_counter()
    panto = pantograph_step(rigs, used, echo)  # Figure 1's first step; raises before mkdir
    output_dir.mkdir(parents=True, exist_ok=True)
    clean_stale(output_dir)  # what killed runs left (never a live writer's)
    clean_stale(output_dir / "static")
    n = jobs if jobs is not None else default_jobs(len(cases))
    results: dict[str, dict] = {}

    def done(entry: dict) -> None:
        results[entry["id"]] = entry
        if echo is not None:
            word = entry["verdict"].upper() if entry["verdict"] != "none" else "NOT ASSESSED"
            strict = entry.get("checks_passed_strict", entry["checks_passed"])
            both = (
                f" at printed precision, {strict}/{entry['checks_total']} strictly"
                if strict != entry["checks_passed"]
                else ""
            )
            echo(
                f"{entry['id']:<22} {word:<13} {entry['checks_passed']}/{entry['checks_total']}"
                f" checks{both}  ({entry['duration_s']:.0f} s)"
            )

    if n <= 1 or len(cases) <= 1:
        for c in cases:
            done(run_case(c, str(output_dir)))
    else:
        # heaviest first (longest processing time first) so that the pool ends together
        order = sorted(cases, key=lambda c: (c.kind == "static", -c.cost))
        # spawned workers with one BLAS thread each, ending with this process (local_pool)
        with local_pool(n) as pool:
            futures = [pool.submit(run_case, c, str(output_dir)) for c in order]
            for fut in as_completed(futures):
                done(fut.result())
    entries = [results[c.id] for c in cases]
    cert = {
        "verdict": certificate_verdict(entries, panto),
        "standard": "IEC 63453 / EN 50318:2018",
        "tool": tool_identity(),
        "date": now_utc(),
        "machine": machine_identity(),
        "jobs": n,
        "solver_method": method,
        "wall_time_s": time.perf_counter() - t0,
        "process": [pantograph_process_step(panto), *process_section(entries, STAGES)],
        "pantographs": panto,
        "coverage": coverage(entries),
        "cases": entries,
        "inputs": inputs_section(entries),
    }
    html = render_certificate_html(cert)
    text = certificate_json_text(cert)
    # each certificate file appears whole, in one rename (the case folders are written
    # atomically too); concurrent certifiers of one folder cannot trip over each other
    write_text_atomic(output_dir / "certificate.json", text)
    write_text_atomic(output_dir / "certificate.html", html)
    return cert
