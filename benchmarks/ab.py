"""A commit against the working tree, in interleaved pairs of ``bench_solver.py`` runs.

    python benchmarks/ab.py afd704e scenarios/annexA_id2.yaml --method window --pairs 6

This VM's speed drifts by up to 30 % within the hour (docs/benchmarks.md), so a change of a
few per cent shows only in runs made one right after the other. The script checks ``COMMIT``
out into a temporary ``git worktree``, gives each version its own kernel cache
(``OCL_SIM_CACHE_DIR``) and warms it with a short passage, then runs each version's own
``benchmarks/bench_solver.py SCENARIO --json`` (the extra arguments passed on) alternately,
old–new then new–old (so that a drift within a pair favours neither), and prints each pair's
realtime factors and their ratio, then the ratios' median and range. The worktree is removed
at the end.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _bench(tree: Path, cache: Path, scenario: Path, extra: list[str]) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree), OCL_SIM_CACHE_DIR=str(cache))
    cmd = [sys.executable, str(tree / "benchmarks" / "bench_solver.py"), str(scenario), "--json"]
    out = subprocess.run(
        cmd + extra, cwd=tree, env=env, check=True, capture_output=True, text=True
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("commit", help="the old version (any git revision)")
    parser.add_argument("scenario", type=Path)
    parser.add_argument("--pairs", type=int, default=6)
    args, extra = parser.parse_known_args(argv)
    scenario = args.scenario.resolve()
    with tempfile.TemporaryDirectory(prefix="ocl-ab-") as tmp:
        old = Path(tmp) / "old"
        subprocess.run(
            ["git", "worktree", "add", "--detach", str(old), args.commit],
            cwd=ROOT, check=True, capture_output=True,
        )  # fmt: skip
        try:
            trees = {"old": old, "new": ROOT}
            caches = {k: Path(tmp) / f"cache-{k}" for k in trees}
            for k in trees:  # compile each version's kernels into its own cache first
                _bench(trees[k], caches[k], scenario, [*extra, "--duration-s", "0.3"])
            ratios = []
            for p in range(args.pairs):
                order = ("old", "new") if p % 2 == 0 else ("new", "old")
                rt = {k: _bench(trees[k], caches[k], scenario, extra) for k in order}
                ratio = rt["new"]["realtime_factor"] / rt["old"]["realtime_factor"]
                ratios.append(ratio)
                print(
                    f"pair {p + 1}: realtime old {rt['old']['realtime_factor']:.3f}, "
                    f"new {rt['new']['realtime_factor']:.3f}, new/old {ratio:.3f} "
                    f"(per step {rt['old']['per_step_ms']} / {rt['new']['per_step_ms']} ms; "
                    f"peak RSS {rt['old']['peak_rss_MB']} / {rt['new']['peak_rss_MB']} MB)",
                    flush=True,
                )
            print(
                f"new/old realtime over {len(ratios)} pairs: median "
                f"{statistics.median(ratios):.3f}, range {min(ratios):.3f}–{max(ratios):.3f}"
            )
        finally:
            subprocess.run(
                ["git", "worktree", "remove", "--force", str(old)], cwd=ROOT, check=False
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
