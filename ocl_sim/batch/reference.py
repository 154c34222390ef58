"""The pinned validation results: what the tool claims, as one file that CI checks.

``tests/reference/validation.json`` holds every reported value of the default ``ocl certify``
suite (EN 50318:2018, Figure 1): for each dynamic case every check of Tables A.6–A.8 or of
Table 2 with its value, range and verdicts (at the tables' printed precision and strictly),
the clause-9 outputs of each pantograph and the corrected uplift forces; for each static case
(7.3, Table 1) every check and every point of the checked span. The pass counts are kept
exactly. A test (``tests/integration/test_validation_reference.py``) runs the suite and
compares; the tables of ``docs/validation.md`` section 1 are rendered from the same file
(:mod:`ocl_sim.batch.reference_docs`).

Commands (one each)::

    python -m ocl_sim.batch.reference pin CERT_DIR     # write the reference from a certify run
    python -m ocl_sim.batch.reference docs             # regenerate docs/validation.md §1
    python -m ocl_sim.batch.reference check CERT_DIR   # compare a certify run, list changes

A change that moves a result updates the reference in the same commit, with a line in
``docs/validation.md`` (section "Changes of the pinned results") saying what moved and why.

Tolerances (:data:`RELATIVE_TOLERANCE`, :data:`ABSOLUTE_TOLERANCE`): the run is deterministic
— the same inputs on the same machine give bit-identical files. Between machines, what may
differ is the floating-point round-off of the linear-algebra kernels (OpenBLAS selects its
kernels by processor; summation order and fused multiply–add change the last bits, ~1e-16
relative per operation) and of other numpy/scipy versions. The integration is a stable,
damped linear system between contact events, and for the Annex A lines and annexB2 a
difference of 1e-6 relative is ten orders of magnitude above round-off and four below the
printed precision of Tables A.6–A.8 (0.1 N on ~30–300 N). annexB1 is the exception: its
contact and slack-dropper events amplify round-off to ≈ 1e-4 relative (a change of its contact
stiffness by 1e-13 relative moves its F_min by 0.006 N; docs/validation.md 1.1, the compiled
substitution), so its pinned values hold only for the same arithmetic — the same machine,
kernels and threads, which is what CI checks. A real change of the model or of a default (an
element length, the contact stiffness, a filter) moves results by far more.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ocl_sim.batch.reference_docs import docs_path, render_docs_section, replace_docs_section
from ocl_sim.paths import checkout_root
from ocl_sim.results.atomic import write_text_atomic
from ocl_sim.results.contract import Summary
from ocl_sim.spec.sweep import METRICS

__all__ = [
    "ABSOLUTE_TOLERANCE",
    "PANTOGRAPH_FIGURES",
    "RELATIVE_TOLERANCE",
    "compare",
    "counts",
    "extract",
    "main",
    "reference_path",
]

#: Relative tolerance of a pinned value (see the module docstring).
RELATIVE_TOLERANCE = 1e-6
#: Absolute tolerance of a pinned value, in its own unit (N, mm, mm/N, m, %): for values at 0.
ABSOLUTE_TOLERANCE = 1e-9

#: The clause-9 outputs of each pantograph that are pinned (keys of ``summary.json``): the
#: numbers of ``summary.csv`` but skewness and excess kurtosis (the shape of the force
#: histogram, reported, not assessed by the standard, and not pinned since the first pin).
PANTOGRAPH_FIGURES = tuple(m for m in METRICS if m not in ("skewness", "excess_kurtosis"))
#: Keys of a check that are pinned.
_CHECK_KEYS = ("quantity", "pantograph", "value", "lower", "upper", "passed", "passed_strict")
_STATIC_CHECK_KEYS = ("quantity", "x_m", "value", "reference", "passed")
_POINT_KEYS = ("kind", "index", "cw", "x_m", "presag_mm", "elasticity_mm_N", "dropper_length_m")


def reference_path() -> Path:
    """``tests/reference/validation.json`` of the checkout."""
    return checkout_root() / "tests" / "reference" / "validation.json"


# -- extraction ------------------------------------------------------------------------------
def _dynamic_case(entry: dict[str, Any], folder: Path) -> dict[str, Any]:
    # read through the contract (checked; derived keys filled), then plain data again: the
    # pinned file format is JSON values, and model_dump(mode="json") gives the file's own
    s = Summary.from_json_file(folder / "summary.json").model_dump(mode="json")
    checks = [{k: c[k] for k in _CHECK_KEYS} for c in s["checks"]]
    pantographs = []
    for p in s["pantographs"]:
        fig: dict[str, Any] = {"index": p["index"], "name": p["name"]}
        fig.update({k: p.get(k) for k in PANTOGRAPH_FIGURES})
        fig["uplift_at_supports_mm"] = [
            {"support": u["support"], "uplift_mm": u["uplift_mm"]}
            for u in p.get("uplift_at_supports", [])
        ]
        pantographs.append(fig)
    return {
        "kind": entry["kind"],
        "table": entry.get("table"),
        "verdict": s["verdict"],
        "checks_total": len(checks),
        "checks_passed": sum(c["passed"] for c in checks),
        "checks_passed_strict": sum(c["passed_strict"] for c in checks),
        "uplift_force_N": list(s["run"]["uplift_force_N"]),
        "passes": s["run"]["passes"],
        "pantographs": pantographs,
        "checks": checks,
    }


def _static_case(entry: dict[str, Any], folder: Path) -> dict[str, Any]:
    r = json.loads((folder / "static.json").read_text(encoding="utf-8"))
    checks = [{k: c.get(k) for k in _STATIC_CHECK_KEYS} for c in r["checks"]]
    return {
        "kind": "static",
        "table": entry.get("table"),
        "verdict": r["verdict"],
        "checks_total": len(checks),
        "checks_passed": sum(c["passed"] for c in checks),
        "force_N": r["force_N"],
        "points": [{k: p.get(k) for k in _POINT_KEYS} for p in r["points"]],
        "checks": checks,
    }


def extract(cert_dir: Path) -> dict[str, Any]:
    """The pinned results of an ``ocl certify`` output folder.

    Parameters
    ----------
    cert_dir
        Folder with ``certificate.json`` and the cases' results folders.

    Returns
    -------
    dict
        ``{"cases": {id: …}, "counts": …}`` (see :func:`counts`).
    """
    cert_dir = Path(cert_dir)
    cert = json.loads((cert_dir / "certificate.json").read_text(encoding="utf-8"))
    cases: dict[str, Any] = {}
    for entry in cert["cases"]:
        if entry["verdict"] == "error":
            cases[entry["id"]] = {
                "kind": entry["kind"],
                "verdict": "error",
                "error": entry["error"],
            }
            continue
        folder = cert_dir / Path(entry["report"]).parent
        if entry["kind"] == "static":
            cases[entry["id"]] = _static_case(entry, folder)
        else:
            cases[entry["id"]] = _dynamic_case(entry, folder)
    out = {"cases": cases}
    out["counts"] = counts(out)
    return out


def counts(results: dict[str, Any]) -> dict[str, dict[str, int]]:
    """Pass counts per group: ``annexA`` (the five reference combinations), each line test,
    ``static`` (all static cases), each at printed precision and strictly."""
    groups: dict[str, list[dict]] = {}
    for cid, c in results["cases"].items():
        if c.get("verdict") == "error":
            continue
        key = "annexA" if c["kind"] == "reference_model" else cid
        key = "static" if c["kind"] == "static" else key
        groups.setdefault(key, []).append(c)
    out = {}
    for key, members in sorted(groups.items()):
        out[key] = {
            "cases": len(members),
            "total": sum(c["checks_total"] for c in members),
            "passed": sum(c["checks_passed"] for c in members),
            "passed_strict": sum(
                c.get("checks_passed_strict", c["checks_passed"]) for c in members
            ),
        }
    return out


# -- comparison ------------------------------------------------------------------------------
def _close(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool) or a is None or b is None:
        return a == b
    if isinstance(a, int | float) and isinstance(b, int | float):
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return abs(a - b) <= ABSOLUTE_TOLERANCE + RELATIVE_TOLERANCE * abs(b)
    return a == b


def _walk(ref: Any, cur: Any, path: str, out: list[str]) -> None:
    if isinstance(ref, dict) and isinstance(cur, dict):
        for k in sorted(set(ref) | set(cur)):
            if k not in cur:
                out.append(f"{path}.{k}: missing (reference {ref[k]!r})")
            elif k not in ref:
                out.append(f"{path}.{k}: new (now {cur[k]!r})")
            else:
                _walk(ref[k], cur[k], f"{path}.{k}", out)
    elif isinstance(ref, list) and isinstance(cur, list):
        if len(ref) != len(cur):
            out.append(f"{path}: {len(cur)} entries, reference {len(ref)}")
            return
        for i, (a, b) in enumerate(zip(ref, cur, strict=True)):
            label = a.get("quantity", i) if isinstance(a, dict) else i
            if isinstance(a, dict) and "pantograph" in a:
                label = f"{label}/P{a['pantograph']}"
            elif isinstance(a, dict) and "x_m" in a:
                label = f"{label}@{a['x_m']:.3f}"
            _walk(a, b, f"{path}[{label}]", out)
    elif not _close(cur, ref):
        out.append(f"{path}: {cur!r}, reference {ref!r}")


def compare(reference: dict[str, Any], current: dict[str, Any]) -> list[str]:
    """Every difference between the pinned and the current results (empty: they agree).

    Numbers agree within :data:`ABSOLUTE_TOLERANCE` + :data:`RELATIVE_TOLERANCE`·|reference|;
    verdicts, counts, names and the structure exactly.
    """
    out: list[str] = []
    _walk(
        {"cases": reference["cases"], "counts": reference["counts"]},
        {"cases": current["cases"], "counts": current["counts"]},
        "",
        out,
    )
    return [line.lstrip(".") for line in out]


# -- command line ----------------------------------------------------------------------------
def _write_json(path: Path, data: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(path, json.dumps(data, indent=1, ensure_ascii=False, allow_nan=False) + "\n")


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m ocl_sim.batch.reference {pin,check,docs}`` (see the module docstring)."""
    ap = argparse.ArgumentParser(prog="python -m ocl_sim.batch.reference")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("pin", help="write the reference file from an `ocl certify` folder")
    p.add_argument("cert_dir", type=Path)
    p.add_argument("-o", "--output", type=Path, default=None)
    c = sub.add_parser("check", help="compare an `ocl certify` folder with the reference")
    c.add_argument("cert_dir", type=Path)
    d = sub.add_parser("docs", help="regenerate docs/validation.md section 1")
    d.add_argument("--check", action="store_true", help="only say whether the docs are current")
    args = ap.parse_args(argv)
    ref_file = reference_path()
    if args.cmd == "pin":
        data = extract(args.cert_dir)
        data = {
            "about": (
                "Pinned results of the default `ocl certify` suite (ocl_sim/batch/reference.py)."
                " Change only with a line in docs/validation.md saying what moved and why."
            ),
            "tolerance": {"relative": RELATIVE_TOLERANCE, "absolute": ABSOLUTE_TOLERANCE},
            **data,
        }
        _write_json(args.output or ref_file, data)
        print(f"wrote {args.output or ref_file}: {json.dumps(data['counts'])}")
        return 0
    reference = json.loads(ref_file.read_text(encoding="utf-8"))
    if args.cmd == "check":
        diffs = compare(reference, extract(args.cert_dir))
        for line in diffs:
            print(line)
        print(f"{len(diffs)} difference(s) from {ref_file}")
        return 1 if diffs else 0
    docs = docs_path()
    text = docs.read_text(encoding="utf-8")
    new = replace_docs_section(text, render_docs_section(reference))
    if args.check:
        print("docs/validation.md section 1 is current" if new == text else "out of date")
        return 0 if new == text else 1
    if new != text:
        write_text_atomic(docs, new)
    print(f"{docs}: section 1 {'regenerated' if new != text else 'already current'}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
