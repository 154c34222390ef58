"""Small ``summary.json`` contents that the contract (:class:`ocl_sim.results.contract.Summary`)
accepts, for tests of what reads a summary (report, run folder, batch) without a run.

Importable from any test as ``summary_data`` (``pythonpath = ["tests"]`` in pyproject.toml)::

    from summary_data import summary_dict, pantograph_dict, check_dict

Every value is plain JSON data; :func:`summary_dict` derives the counts and verdicts from the
checks (as a run writes them), so that ``Summary.model_validate(summary_dict(...))`` holds.
"""

from __future__ import annotations

from typing import Any

from ocl_sim.results.contract import PantographResult, Summary

__all__ = ["check_dict", "pantograph_dict", "summary_dict", "summary_model"]


def pantograph_dict(index: int = 1, **values: Any) -> dict[str, Any]:
    """The ``pantographs`` entry of pantograph ``index``: every number 1.5 unless given."""
    p: dict[str, Any] = {k: 1.5 for k in PantographResult.model_fields}
    p.update(
        index=index,
        name="AC",
        contact_point_range_per_span_mm=[1.5, 2.0],
        uplift_at_supports=[{"support": "uniform/5", "x_m": 220.0, "uplift_mm": 51.0}],
        bands=[],
        histogram={"edges_N": [0.0, 100.0, 200.0], "counts": [3, 4]},
        n_samples=7,
    )
    p.update(values)
    return p


def check_dict(passed: bool = True, pantograph: int = 1, **values: Any) -> dict[str, Any]:
    """A check of F_m against 141 to 145 N (Table A.6): ``passed`` at both precisions."""
    c: dict[str, Any] = {
        "quantity": "mean_force_N",
        "pantograph": pantograph,
        "value": 143.1,
        "shown": 143.0,
        "lower": 141.0,
        "upper": 145.0,
        "passed": passed,
        "passed_strict": passed,
        "clause": "A.4, Table A.6",
    }
    c.update(values)
    return c


def _verdict(passed: list[bool], reasons: list[str]) -> str:
    if reasons:
        return "untrustworthy"
    return "none" if not passed else "pass" if all(passed) else "fail"


def summary_dict(
    pantographs: list[dict[str, Any]] | None = None,
    checks: list[dict[str, Any]] | None = None,
    reasons: list[str] | None = None,
    **values: Any,
) -> dict[str, Any]:
    """A whole ``summary.json`` of scenario ``s``: two pantographs and two checks (one fails)
    unless given; counts and verdicts follow from the checks and ``reasons``."""
    pantographs = [pantograph_dict(1), pantograph_dict(2)] if pantographs is None else pantographs
    checks = [check_dict(True), check_dict(False, 2)] if checks is None else checks
    reasons = [] if reasons is None else reasons
    n = len(pantographs)
    s: dict[str, Any] = {
        "scenario": "s",
        "ocl_sim_version": "0.1.0",
        "input_sha256": "ab" * 32,
        "input_files": {"/x/s.yaml": "cd" * 32},
        "speed_kmh": 275.0,
        "filter": {
            "kind": "butterworth",
            "order": 6,
            "cutoff_Hz": 20.0,
            "design_cutoff_Hz": 21.5,
            "zero_phase": True,
            "effective_order": 12,
            "note": "low-pass",
        },
        "analysis_section_m": [110.0, 220.0],
        "solver": {
            "element_length_m": 0.5,
            "time_step_s": 0.001,
            "integrator": "newmark",
            "contact_stiffness_N_m": 1e6,
            "hht_alpha": 0.0,
            "rayleigh_on": "wires",
        },
        "run": {
            "leading_x0_m": -80.0,
            "start_x_m": [-80.0 - 200.0 * i for i in range(n)],
            "run_in_m": [190.0 + 200.0 * i for i in range(n)],
            "duration_s": 2.0,
            "end_clearance_m": 30.0,
            "uplift_force_N": [143.0] * n,
            "passes": 1,
            "advisories": [],
        },
        "equilibrium": {"droppers": 90, "slack_at_rest": []},
        "pantographs": pantographs,
        "checks": checks,
        "checks_total": len(checks),
        "checks_passed": sum(c["passed"] for c in checks),
        "checks_passed_strict": sum(c["passed_strict"] for c in checks),
        "trustworthy": not reasons,
        "untrustworthy_reasons": reasons,
        "verdict": _verdict([c["passed"] for c in checks], reasons),
        "verdict_strict": _verdict([c["passed_strict"] for c in checks], reasons),
    }
    s.update(values)
    return s


def summary_model(**kwargs: Any) -> Summary:
    """:func:`summary_dict` as a :class:`Summary`."""
    return Summary.model_validate(summary_dict(**kwargs))
