"""``ocl certify``: the validation certificate of the tool (EN 50318:2018, Figure 1, 10.3).

Runs a set of cases — by default the validation suite: the static check of clause 7.3 of every
line of the suite that names a reference table, the desktop assessment of clause 11 (Annex A
combinations 1–5) and the line-test validation of clause 10 (``annexB1``, ``annexB2``) — in
parallel where the machine allows, and writes ``certificate.html`` and ``certificate.json``
into the output folder, beside one results folder per case (each run with its
``report.html``). What the certificate says and why is described in ``docs/report.md``.

A case passes when it has checks and all of them pass; a case without checks (a dynamic target
the tool cannot compare yet) is *not assessed* and does not pass. The certificate passes when
every case passes.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ocl_sim.assess.envelope import SPEED_ALLOWANCE_WAVE_FRACTION
from ocl_sim.batch.workers import die_with_parent
from ocl_sim.errors import ScenarioError
from ocl_sim.paths import scenarios_dir
from ocl_sim.results.atomic import check_output_folder, clean_stale, write_text_atomic

__all__ = [
    "CERTIFICATE_KEYS",
    "SUITE",
    "Case",
    "certificate_verdict",
    "coverage",
    "default_scenarios",
    "plan_cases",
    "render_certificate_html",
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
    """

    id: str
    kind: str
    path: str


def default_scenarios() -> list[Path]:
    """The scenario files of the validation suite :data:`SUITE`."""
    root = scenarios_dir()
    return [root / f"{name}.yaml" for name in SUITE]


def plan_cases(paths: Sequence[Path]) -> list[Case]:
    """The cases of some scenario files: a static check where the scenario names a table
    (one per distinct table and line), and a dynamic run of each.

    Raises
    ------
    ScenarioError
        If a file does not load (nothing is run then).
    """
    from ocl_sim.assess.inputs import load_scenario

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
        cases.append(Case(sc.name, kind, str(Path(path))))
    ids = [c.id for c in cases]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        from ocl_sim.errors import ScenarioError

        raise ScenarioError(f"two scenarios share the name {dupes[0]!r}: rename one")
    return cases


def _key_figures_dynamic(summary: dict) -> list[dict]:
    out = []
    for p in summary["pantographs"]:
        out.append(
            {
                "pantograph": p["index"],
                "mean_N": p["mean_N"],
                "std_N": p["std_N"],
                "std_0_5_N": p["std_0_5_N"],
                "std_5_20_N": p["std_5_20_N"],
                "max_N": p["max_N"],
                "min_N": p["min_N"],
                "contact_loss_pct": p["contact_loss_pct"],
                "contact_loss_unfiltered_pct": p.get("contact_loss_unfiltered_pct"),
                "max_uplift_support_mm": p["max_uplift_support_mm"],
                "contact_point_range_mm": p["contact_point_range_mm"],
            }
        )
    return out


def _line_facts(scenario) -> dict[str, Any]:
    """What 10.3 compares: configuration of line and train, speed, frequency range."""
    from ocl_sim.model.characteristics import scenario_wave_characteristics

    wires = scenario.catenary.wires
    waves = scenario_wave_characteristics(scenario)
    panto = [scenario.pantographs[t.pantograph] for t in scenario.operation.train]
    return {
        "catenary": scenario.catenary.name,
        "contact_wires": int(wires.contact.count),
        "messenger_wires": 1,
        "stitch_wires": 1 if wires.stitch is not None else 0,
        "speed_kmh": float(scenario.operation.speed_kmh),
        "contact_wave_speed_m_s": float(waves.contact_wave_speed_m_s),
        "n_pantographs": len(scenario.operation.train),
        "pantographs": sorted({p.name for p in panto}),
        "pantograph_stages": sorted({len(p.stages) for p in panto}),
        "frequency_range_Hz": [0.0, float(scenario.analysis.filter.cutoff_Hz)],
    }


def run_case(case: Case, output_dir: str) -> dict[str, Any]:
    """Run one case (in a worker process) and return its certificate entry.

    Never raises for a model or solver problem: the entry then has ``verdict: "error"`` and
    the message.
    """
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.errors import OclError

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
        sc = loaded.scenario
        entry["scenario"] = sc.name
        entry["description"] = sc.description or ""
        entry["input_files"] = loaded.input_hashes()
        entry["facts"] = _line_facts(sc)
        if case.kind == "static":
            from ocl_sim.assess.static_check import run_static_check
            from ocl_sim.report.static import write_static_results

            result = run_static_check(sc)
            table = sc.validation.static.table
            folder = write_static_results(result, table, out / "static")
            checks = result["checks"]
            entry.update(
                table=f"Table {table}, Table 1",
                verdict=result["verdict"],
                checks_total=len(checks),
                checks_passed=sum(1 for c in checks if c["passed"]),
                checks_passed_strict=sum(1 for c in checks if c["passed"]),  # no rounding
                failed=[
                    f"{c['quantity']} at {c['x_m']:.2f} m: {c['value']:.4g} vs "
                    f"{c['reference']:.4g} ({c['tolerance']})"
                    for c in checks
                    if not c["passed"]
                ],
                key_figures={
                    "force_N": result["force_N"],
                    "span": result["span"],
                    "max_abs_deviation": _max_deviation(checks),
                },
                report=str((folder / "static.html").relative_to(out)),
            )
            from ocl_sim.spec.files import input_sha256

            entry["input_sha256"] = input_sha256(sc)
        else:
            from ocl_sim.run.pipeline import check_counts, run_scenario, shown_decimals, with_strict

            res = run_scenario(loaded, out, progress=False)
            s = res.summary
            checks = [with_strict(c) for c in s["checks"]]
            entry.update(
                table=", ".join(sorted({c["clause"] for c in checks})) or None,
                verdict=s["verdict"],
                verdict_strict=s.get("verdict_strict"),
                **check_counts(checks),
                passed_only_at_printed_precision=[
                    f"{c['quantity']} pantograph {c['pantograph']}: {c['value']:.2f} shows as "
                    f"{c['shown']:.{shown_decimals(c)}f}, in [{c['lower']:g}, {c['upper']:g}] "
                    "only at the printed precision"
                    for c in checks
                    if c["passed"] and not c["passed_strict"]
                ],
                failed=[
                    f"{c['quantity']} pantograph {c['pantograph']}: {c['value']:.2f} not in "
                    f"[{c['lower']:g}, {c['upper']:g}]"
                    for c in checks
                    if not c["passed"]
                ],
                key_figures=_key_figures_dynamic(s),
                report=str((res.folder / "report.html").relative_to(out)),
                input_sha256=s["input_sha256"],
                filter=s["filter"],
            )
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


def _max_deviation(checks: list[dict]) -> dict[str, float]:
    out: dict[str, float] = {}
    for c in checks:
        d = abs(c["value"] - c["reference"])
        out[c["quantity"]] = max(out.get(c["quantity"], 0.0), d)
    return out


def coverage(cases: list[dict]) -> dict[str, Any]:
    """What the validation covers (clause 10.3), derived from the *passed* line-test cases.

    For each passed line-test validation: the configuration that must not change (10.3.2,
    10.3.3: pantograph configuration, number of contact, messenger and stitch wires; 10.3.4:
    one or several pantographs, frequency range of interest) and the highest speed covered
    (10.3.4: the validation speed plus 5 % of the contact wire's wave speed). Where no line
    test passed, the tool is not validated for any application (Figure 1: the line-test
    validation is the final assessment).
    """
    passed = [c for c in cases if c["kind"] == "line_test" and c["passed"]]
    desktop = [c for c in cases if c["kind"] == "reference_model"]
    desktop_ok = bool(desktop) and all(c["passed"] for c in desktop)
    domains = []
    for c in passed:
        f = c["facts"]
        v_max = f["speed_kmh"] + 3.6 * SPEED_ALLOWANCE_WAVE_FRACTION * f["contact_wave_speed_m_s"]
        domains.append(
            {
                "validated_by": c["id"],
                "catenary": f["catenary"],
                "contact_wires": f["contact_wires"],
                "messenger_wires": f["messenger_wires"],
                "stitch_wires": f["stitch_wires"],
                "pantographs": f["pantographs"],
                "pantograph_stages": f["pantograph_stages"],
                "pantographs_per_train": "one" if f["n_pantographs"] == 1 else "more than one",
                "validation_speed_kmh": f["speed_kmh"],
                "max_speed_kmh": v_max,
                "frequency_range_Hz": f["frequency_range_Hz"],
            }
        )
    return {
        "clause": "10.3",
        "validated": bool(domains),
        "desktop_assessment_passed": desktop_ok,
        "domains": domains,
        "accepted_changes": [
            "pantographs assessed according to 6.3 with the same configuration (10.3.2)",
            "values of OCL parameters: tensions, materials, dropper type, cross-sections, "
            "support characteristics (10.3.3)",
            "distance between the pantographs of a train (10.3.4)",
            "static and aerodynamic pantograph forces (10.3.4)",
            "wire temperatures and contact wire height (10.3.4)",
        ],
        "not_accepted": [
            "another number of independent contact strips, active components (10.3.2)",
            "another number of contact, messenger, auxiliary or stitch wires (10.3.3)",
            "another frequency range of interest (10.3.4)",
            "one instead of several pantographs per train or the reverse (10.3.4)",
        ],
    }


def certificate_verdict(cases: list[dict]) -> str:
    """``"pass"`` when there are cases and every one passed, else ``"fail"``."""
    return "pass" if cases and all(c["passed"] for c in cases) else "fail"


def _process(cases: list[dict]) -> list[dict]:
    out = []
    for kind in ("reference_model", "line_test", "static", "other"):
        members = [c for c in cases if c["kind"] == kind]
        if not members and kind == "other":
            continue
        title, clause = STAGES[kind]
        out.append(
            {
                "kind": kind,
                "title": title,
                "clause": clause,
                "cases": [c["id"] for c in members],
                "verdict": (
                    "not run"
                    if not members
                    else ("pass" if all(c["passed"] for c in members) else "fail")
                ),
            }
        )
    return out


def _inputs(cases: list[dict]) -> dict[str, Any]:
    files: dict[str, str] = {}
    for c in cases:
        files.update(c.get("input_files", {}))
    return {
        "files": dict(sorted(files.items())),
        "resolved_scenarios": {
            c["id"]: c["input_sha256"] for c in cases if c.get("input_sha256") is not None
        },
    }


def render_certificate_html(cert: dict[str, Any]) -> str:
    """Render ``certificate.html`` from the certificate data."""
    from ocl_sim.report.templating import environment

    return environment().get_template("certificate.html").render(cert=cert)


def default_jobs(n_cases: int) -> int:
    """Worker processes: one per case, at most the CPUs this process may use."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        cpus = os.cpu_count() or 1
    return max(1, min(n_cases, cpus))


def write_certificate(
    paths: Sequence[Path] | None,
    output_dir: Path,
    jobs: int | None = None,
    echo: Callable[[str], None] | None = None,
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
        Worker processes (default :func:`default_jobs`); 1 runs in this process.
    echo
        Called with one line per finished case.

    Returns
    -------
    dict
        The certificate (``certificate.json``).
    """
    from ocl_sim.report.run import machine_identity, now_utc, tool_identity

    files = list(paths) if paths else default_scenarios()
    cases = plan_cases(files)
    output_dir = Path(output_dir)
    # before anything runs: the folder, the case folders and the certificate files
    check_output_folder(output_dir, ["static", *(c.id for c in cases if c.kind != "static")])
    statics = [c.id.removeprefix("static-") for c in cases if c.kind == "static"]
    check_output_folder(output_dir / "static", statics)
    for name in ("certificate.json", "certificate.html"):
        if (output_dir / name).is_dir():
            raise ScenarioError(f"{output_dir / name}: is a folder, expected a file you can write")
    output_dir.mkdir(parents=True, exist_ok=True)
    clean_stale(output_dir)  # what killed runs left (never a live writer's)
    clean_stale(output_dir / "static")
    n = jobs if jobs is not None else default_jobs(len(cases))
    t0 = time.perf_counter()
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
        # heaviest first so that the pool ends together
        order = sorted(cases, key=lambda c: c.kind == "static")
        # the workers end with this process, even when it is killed (ocl_sim.batch.workers)
        with ProcessPoolExecutor(
            max_workers=n, initializer=die_with_parent, initargs=(os.getpid(),)
        ) as pool:
            futures = [pool.submit(run_case, c, str(output_dir)) for c in order]
            for fut in as_completed(futures):
                done(fut.result())
    entries = [results[c.id] for c in cases]
    cert = {
        "verdict": certificate_verdict(entries),
        "standard": "IEC 63453 / EN 50318:2018",
        "tool": tool_identity(),
        "date": now_utc(),
        "machine": machine_identity(),
        "jobs": n,
        "wall_time_s": time.perf_counter() - t0,
        "process": _process(entries),
        "coverage": coverage(entries),
        "cases": entries,
        "inputs": _inputs(entries),
    }
    html = render_certificate_html(cert)
    text = json.dumps(_finite(cert), indent=2, allow_nan=False) + "\n"
    # each certificate file appears whole, in one rename (the case folders are written
    # atomically too); concurrent certifiers of one folder cannot trip over each other
    write_text_atomic(output_dir / "certificate.json", text)
    write_text_atomic(output_dir / "certificate.html", html)
    return cert


def _finite(o: Any) -> Any:
    if isinstance(o, float):
        return o if o == o and abs(o) != float("inf") else None
    if isinstance(o, dict):
        return {k: _finite(v) for k, v in o.items()}
    if isinstance(o, list | tuple):
        return [_finite(v) for v in o]
    if hasattr(o, "item"):
        return _finite(o.item())
    return o
