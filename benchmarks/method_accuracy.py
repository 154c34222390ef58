"""How far a certify run's clause-9 values lie from the pinned reference (issue 19, item 2).

    ocl certify -o CERT_DIR -j 2 --method window
    python benchmarks/method_accuracy.py CERT_DIR [--json]
    python benchmarks/method_accuracy.py --runs RUN_A RUN_B      # two ocl run folders

With ``--runs``, RUN_B's ``summary.json`` is compared with RUN_A's (e.g. the window and the
direct method on a line of one's own), the statistics of each section of the line
(``pantographs[].sections``) as rows of their own.

Prints, per dynamic case and pantograph, the largest departure of each class of value over its
tolerance (:mod:`ocl_sim.batch.method_accuracy`; below 1 is within it), and the pass counts of
the run beside the reference's. ``tests/integration/test_window_accuracy.py`` asserts the same.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cert_dir", type=Path, nargs="?")
    parser.add_argument("--runs", type=Path, nargs=2, metavar=("RUN_A", "RUN_B"))
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    from ocl_sim.batch.method_accuracy import CLASSES, departures
    from ocl_sim.batch.reference import extract, reference_path

    if args.runs:
        ref, cur = (_as_cases(folder) for folder in args.runs)
    elif args.cert_dir is not None:
        ref = json.loads(reference_path().read_text(encoding="utf-8"))
        cur = extract(args.cert_dir)
    else:
        parser.error("give CERT_DIR or --runs RUN_A RUN_B")
    rows = departures(ref, cur)
    worst = max((r[n][0] for r in rows if not r.get("missing") for n in CLASSES), default=0.0)
    if args.json:
        print(json.dumps({"rows": rows, "worst": worst, "counts": cur["counts"]}))
        return 0
    print(f"{'case':14s} P  " + "  ".join(f"{n:>30s}" for n in CLASSES))
    for row in rows:
        if row.get("missing"):
            print(f"{row['case']:14s} -  missing from the run")
            continue
        cells = "  ".join(f"{row[n][0]:6.2f} {row[n][1][:23]:>23s}" for n in CLASSES)
        print(f"{row['case']:14s} {row['pantograph']}  {cells}")
    print(f"worst departure / tolerance: {worst:.2f}")
    if "counts" in cur:
        print("counts (this run):", json.dumps(cur["counts"]))
        print("counts (reference):", json.dumps(ref["counts"]))
    return 0


def _as_cases(folder: Path) -> dict:
    """A run folder's ``summary.json`` as :func:`departures` reads it: the whole analysis
    section of each pantograph as one case, each section of the line as another."""
    s = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
    cases: dict[str, dict] = {}
    for p in s["pantographs"]:
        whole = dict(p)
        whole["uplift_at_supports_mm"] = [
            {"support": u["support"], "uplift_mm": u["uplift_mm"]}
            for u in p.get("uplift_at_supports", [])
        ]
        cases.setdefault("analysis section", {"kind": "run", "pantographs": []})
        cases["analysis section"]["pantographs"].append(whole)
        for sec in p.get("sections", []):
            entry = cases.setdefault(sec["name"], {"kind": "run", "pantographs": []})
            entry["pantographs"].append({"index": p["index"], **sec})
    return {"cases": cases}


if __name__ == "__main__":
    sys.exit(main())
