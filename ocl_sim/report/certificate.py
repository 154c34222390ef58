"""The validation certificate's content and files (``ocl certify``): plain data in, text out.

From the results of one case — a static check's result
(:func:`ocl_sim.assess.static_check.run_static_check`) or a run's ``summary.json`` — the fields
of its certificate entry (:func:`static_entry_fields`, :func:`run_entry_fields`); from the
entries the sections "process" (the steps of Figure 1, :func:`process_section`) and "inputs"
(:func:`inputs_section`); and the two files, ``certificate.html``
(:func:`render_certificate_html`) and ``certificate.json`` (:func:`certificate_json_text`).
What the certificate says and why: ``docs/report.md``.

The cases are run and the certificate is put together by :mod:`ocl_sim.batch.certify`; this
module takes a static result (plain dict) or a :class:`~ocl_sim.results.contract.Summary` and
returns plain data (``certificate.json``); it knows nothing of the batch stage above it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from ocl_sim.assess.checks import shown_decimals
from ocl_sim.report.pantograph import apparent_mass_svg
from ocl_sim.report.templating import environment
from ocl_sim.report.text import number_text
from ocl_sim.results.contract import Summary
from ocl_sim.results.summary import json_text

__all__ = [
    "certificate_json_text",
    "inputs_section",
    "pantograph_plots",
    "pantograph_process_step",
    "process_section",
    "render_certificate_html",
    "run_entry_fields",
    "static_entry_fields",
]

#: The kinds of case in the order of the certificate's process section (Figure 1).
_PROCESS_ORDER = ("reference_model", "line_test", "static", "other")


def static_entry_fields(result: Mapping[str, Any], table: str) -> dict[str, Any]:
    """The certificate fields of a static check (7.3) against ``table`` (e.g. ``"A.2"``).

    ``table``, ``verdict``, ``checks_total``, ``checks_passed``, ``checks_passed_strict`` (the
    same: static checks are not rounded), ``failed`` (one line per failed check) and
    ``key_figures`` (the force, the span, the largest deviation per quantity).
    """
    checks = result["checks"]
    passed = sum(1 for c in checks if c["passed"])
    return {
        "table": f"Table {table}, Table 1",
        "verdict": result["verdict"],
        "checks_total": len(checks),
        "checks_passed": passed,
        "checks_passed_strict": passed,  # no rounding
        "failed": [
            f"{c['quantity']} at {c['x_m']:.2f} m: {c['value']:.4g} vs "
            f"{c['reference']:.4g} ({c['tolerance']})"
            for c in checks
            if not c["passed"]
        ],
        "key_figures": {
            "force_N": result["force_N"],
            "span": result["span"],
            "max_abs_deviation": _max_deviation(checks),
        },
    }


def run_entry_fields(summary: Summary) -> dict[str, Any]:
    """The certificate fields of a run from its ``summary.json``.

    ``table`` (the clauses of its checks, ``None`` without checks), ``verdict``,
    ``verdict_strict``, the counts ``checks_total``, ``checks_passed``, ``checks_passed_strict``,
    ``passed_only_at_printed_precision`` and ``failed`` (one line per such check),
    ``key_figures`` (per pantograph), ``input_sha256`` and ``filter``.
    """
    checks = summary.checks
    return {
        "table": ", ".join(sorted({c.clause for c in checks})) or None,
        "verdict": summary.verdict,
        "verdict_strict": summary.verdict_strict,
        "checks_total": summary.checks_total,
        "checks_passed": summary.checks_passed,
        "checks_passed_strict": summary.checks_passed_strict,
        "passed_only_at_printed_precision": [
            f"{c.quantity} pantograph {c.pantograph}: {number_text(c.value, '.2f')} shows as "
            f"{number_text(c.shown, f'.{shown_decimals(c)}f')}, in [{number_text(c.lower, 'g')}, "
            f"{number_text(c.upper, 'g')}] only at the printed precision"
            for c in checks
            if c.passed and not c.passed_strict
        ],
        "failed": [
            f"{c.quantity} pantograph {c.pantograph}: {number_text(c.value, '.2f')} not in "
            f"[{number_text(c.lower, 'g')}, {number_text(c.upper, 'g')}]"
            for c in checks
            if not c.passed
        ],
        "key_figures": [
            {"pantograph": p.index} | {k: getattr(p, k) for k in KEY_FIGURES}
            for p in summary.pantographs
        ],
        "input_sha256": summary.input_sha256,
        "filter": summary.filter.model_dump(mode="json"),
    }


#: The results of each pantograph in a run's ``key_figures`` (fields of ``PantographResult``).
KEY_FIGURES = (
    "mean_N",
    "std_N",
    "std_0_5_N",
    "std_5_20_N",
    "max_N",
    "min_N",
    "contact_loss_pct",
    "contact_loss_unfiltered_pct",
    "max_uplift_support_mm",
    "contact_point_range_mm",
)


def _max_deviation(checks: Sequence[Mapping[str, Any]]) -> dict[str, float]:
    out: dict[str, float] = {}
    for c in checks:
        d = abs(c["value"] - c["reference"])
        out[c["quantity"]] = max(out.get(c["quantity"], 0.0), d)
    return out


def process_section(
    cases: Sequence[Mapping[str, Any]], stages: Mapping[str, tuple[str, str]]
) -> list[dict[str, Any]]:
    """The steps of Figure 1 with their cases and verdict (``certificate.json`` ``process``).

    ``stages``: title and clause of each kind of case (``static``, ``reference_model``,
    ``line_test``, ``other``); a step without cases is ``"not run"``, "other" is left out then.
    """
    out = []
    for kind in _PROCESS_ORDER:
        members = [c for c in cases if c["kind"] == kind]
        if not members and kind == "other":
            continue
        title, clause = stages[kind]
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


def inputs_section(cases: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """SHA-256 of every input file of every case and of each case's resolved scenario."""
    files: dict[str, str] = {}
    for c in cases:
        files.update(c.get("input_files", {}))
    return {
        "files": dict(sorted(files.items())),
        "resolved_scenarios": {
            c["id"]: c["input_sha256"] for c in cases if c.get("input_sha256") is not None
        },
    }


def pantograph_process_step(block: Mapping[str, Any]) -> dict[str, Any]:
    """The first step of Figure 1, the pantograph models (6.3), as a ``process`` row: its
    ``cases`` are the names of the models; ``verdict`` pass, fail or not assessed.

    ``block``: ``certificate.json`` ``pantographs``
    (:func:`ocl_sim.batch.certify_pantograph.pantograph_step`).
    """
    return {
        "kind": "pantograph",
        "title": block["title"],
        "clause": block["clause"],
        "cases": [m["name"] for m in block["models"]],
        "verdict": block["verdict"],
    }


def pantograph_plots(block: Mapping[str, Any] | None) -> dict[str, str]:
    """SVG of model and measured apparent mass (log–log, 6.3) per assessed model, by
    ``model_key``; measured points below the NOTE 2 limit dashed off, band edges dotted."""
    out: dict[str, str] = {}
    for m in (block or {}).get("models", []):
        if not m.get("assessed"):
            continue
        check = m["check"]
        f = [p["frequency_Hz"] for p in check["points"]]
        curves = [
            {
                "label": "model",
                "frequency_Hz": f,
                "mass_kg": [p["model_kg"] for p in check["points"]],
            },
            {
                "label": "measured (rig)",
                "frequency_Hz": f,
                "mass_kg": [p["measured_kg"] for p in check["points"]],
            },
        ]
        bands = [(b["low_Hz"], b["high_Hz"]) for b in check["bands"]]
        out[m["model_key"]] = apparent_mass_svg(curves, check["excluded_below_kg"], bands)
    return out


def render_certificate_html(cert: Mapping[str, Any]) -> str:
    """Render ``certificate.html`` from the certificate data (``templates/certificate.html``);
    a certificate without a ``pantographs`` block (older ones) renders without that section."""
    plots = pantograph_plots(cert.get("pantographs"))
    return environment().get_template("certificate.html").render(cert=cert, plots=plots)


def certificate_json_text(cert: Mapping[str, Any]) -> str:
    """``certificate.json``: indented JSON, non-finite numbers written as ``null``."""
    text = json_text(dict(cert))
    return text + "\n"
