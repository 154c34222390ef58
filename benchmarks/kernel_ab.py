"""The time step's predictor kernel of a commit against the working tree's, in one process.

    python benchmarks/kernel_ab.py 70ad158 scenarios/annexA_id2.yaml --rows 15000

This VM's speed changes by up to 30 % from one run to the next (docs/benchmarks.md), which hides
a kernel's change of a few per cent in whole passages. Here both kernels run on the same data
in the same process, one call of each after the other: the script takes
``ocl_sim/solve/kernel_source.py`` of ``COMMIT`` (``git show``), generates its kernels for a
block of ``--rows`` rows of the scenario's line (the effective matrix of the default time step,
``[M C]``) next to the working tree's, checks that both give the same numbers to the bit, and
times ``A⁻¹ (M pM + C pC)`` — on two threads (the halves, as a window's step runs it) and on
one chain — ``--calls`` times each, alternating, over ``--rounds`` rounds. Prints each
round's medians [µs] and the new/old ratio of the medians over all rounds.

The kernels' calling convention is read from the generated source (the product's arrays by
name: ``cols, dM, dC, pM, pC`` before 2026-12-18, ``cols, mc, pmc`` after).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
import types
from pathlib import Path

import numpy as np
import scipy.sparse as sp

ROOT = Path(__file__).resolve().parent.parent


def _module(name: str, src: str) -> types.ModuleType:
    """The generated kernels (without the steps' loop) compiled in memory."""
    src = src.split("\nfrom ocl_sim.solve.compiled_record")[0]
    mod = types.ModuleType(name)
    sys.modules[name] = mod
    exec(compile(src.replace("cache=True", "cache=False"), name, "exec"), mod.__dict__)  # noqa: S102
    return mod


def _source_of(commit: str) -> types.ModuleType:
    text = subprocess.run(
        ["git", "show", f"{commit}:ocl_sim/solve/kernel_source.py"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout  # fmt: skip
    mod = types.ModuleType("kernel_source_old")
    exec(compile(text, "kernel_source_old", "exec"), mod.__dict__)  # noqa: S102
    return mod


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("commit")
    parser.add_argument("scenario", type=Path)
    parser.add_argument("--rows", type=int, default=15000, help="rows of the block")
    parser.add_argument("--calls", type=int, default=300)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args(argv)

    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.prepare import prepare
    from ocl_sim.solve import kernel_source
    from ocl_sim.solve.banded import BandedCholesky
    from ocl_sim.solve.kernels import CompiledSubstitution, RowProduct
    from ocl_sim.solve.line_system import LineSystem
    from ocl_sim.solve.settings import HHTCoefficients

    prep = prepare(load_scenario(args.scenario).scenario)
    line = LineSystem.build(prep.equilibrium.model, prep.settings)
    lo = max(0, (line.n - args.rows) // 2)
    hi = min(line.n, lo + args.rows)
    M, C, K = (x[lo:hi, lo:hi] for x in (line.M, line.C, line.K))
    coef = HHTCoefficients.hht(prep.settings.time_step_s, prep.settings.hht_alpha)
    A = coef.effective(M, C, K).tocsc()
    factor = BandedCholesky(A)
    sub = CompiledSubstitution(factor._band, factor.factor, factor.split_margin())
    if sub.parts is None:
        parser.error("the block's factor is not split: no two-thread kernel to time")
    S = sp.hstack([M, C]).tocsr()
    S.sum_duplicates()
    S.sort_indices()
    prod = RowProduct(S.indptr, S.indices, S.data, factor.n)

    n, h, m = factor.n, sub.half, sub.margin
    rng = np.random.default_rng(1)
    pM, pC = rng.standard_normal(n), rng.standard_normal(n)
    pmc = np.empty(2 * n)
    pmc[0::2], pmc[1::2] = pM, pC
    p0, p1 = sub.parts
    runs = {}
    for tag, src_mod in (("old", _source_of(args.commit)), ("new", kernel_source)):
        src = src_mod.source(sub.kd, sub.lo, prod.k)
        mod = _module(f"kernels_{tag}", src)
        ell = (
            (prod.cols, prod.mc, pmc) if "mc, pmc" in src else (prod.cols, prod.dM, prod.dC, pM, pC)
        )
        out = np.empty(n)

        def two(mod=mod, ell=ell, out=out):
            mod.two(*p0.args, 0, 0, 0, h, *p1.args, h - m, m, h, n - h, *ell, out)
            return out

        def one(mod=mod, ell=ell, out=out):
            mod.one(*sub.whole.args, *ell, 0, out, 0, 0, n)
            return out

        runs[f"{tag} two"], runs[f"{tag} one"] = two, one
    for kind in ("two", "one"):
        if not np.array_equal(runs[f"old {kind}"]().copy(), runs[f"new {kind}"]()):
            raise SystemExit(f"kernel_ab: the two kernels ({kind}) give different numbers")
    medians: dict[str, list[float]] = {k: [] for k in runs}
    for r in range(args.rounds):
        times: dict[str, list[float]] = {k: [] for k in runs}
        for _ in range(args.calls):
            for k, fn in runs.items():
                t = time.perf_counter()
                fn()
                times[k].append(time.perf_counter() - t)
        for k in runs:
            medians[k].append(float(np.median(times[k])) * 1e6)
        print(f"round {r + 1}: " + "  ".join(f"{k} {medians[k][-1]:.1f} us" for k in runs))
    result = {"rows": n, "kd": sub.kd, "k": prod.k}
    for kind in ("two", "one"):
        old, new = np.median(medians[f"old {kind}"]), np.median(medians[f"new {kind}"])
        result[f"{kind}_old_us"], result[f"{kind}_new_us"] = round(old, 1), round(new, 1)
        result[f"{kind}_new_over_old"] = round(new / old, 3)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
