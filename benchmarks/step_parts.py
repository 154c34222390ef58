"""Where a time step goes: the solver's functions timed inside one passage (issue 19).

    python benchmarks/step_parts.py scenarios/annexA_id2.yaml --method window --duration-s 8

Runs :mod:`bench_solver` (its arguments; its JSON line first) with the step's functions wrapped
in ``time.perf_counter`` accumulators, then prints each one's time per step [ms] (``advance``
holds the others of the step; ``record`` is outside it) and the window moves' parts [s in all].
Wrapping adds ≈ 1 µs per call, so the parts are upper bounds; compare within one run. A first
call in a process includes loading compiled kernels from numba's cache (≈ 0.3 s each): use
several seconds of simulated time. The steps run one by one from Python here (the compiled
loop of :mod:`ocl_sim.solve.compiled_loop` is turned off: it makes the same calls without the
Python between them, and cannot be timed from outside): ``bench_solver`` gives the loop's time.
"""

from __future__ import annotations

import collections
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_solver  # noqa: E402

from ocl_sim.solve import (  # noqa: E402
    active_set,
    banded,
    compiled_loop,
    kernels,
    recording,
    step_state,
    stepper,
    time_loop,
    window,
)

SECONDS: collections.Counter[str] = collections.Counter()
CALLS: collections.Counter[str] = collections.Counter()


def _wrap(owner, name: str, key: str) -> None:
    f = getattr(owner, name)

    def timed(*args, **kwargs):
        t = time.perf_counter()
        try:
            return f(*args, **kwargs)
        finally:
            SECONDS[key] += time.perf_counter() - t
            CALLS[key] += 1

    setattr(owner, name, timed)


#: (owner, attribute, label) of the parts of a step.
STEP = [
    (stepper, "_line_predictor", "predictor (product + substitution)"),
    (stepper, "_compiled_rest", "the rest of the step, compiled (fast scheme)"),
    (stepper, "_pantograph_rhs", "pantographs' right-hand side"),
    (stepper, "_newmark_update", "Newmark update"),
    (active_set.ActiveSet, "solve", "small system (contacts, slack droppers)"),
    (active_set.ActiveSet, "_solve_compiled", "  compiled (the dynamic steps)"),
    (active_set.ActiveSet, "_structure", "  Python: its structure (columns of A^-1)"),
    (banded.ColumnCache, "add_to", "  Python: its sums of columns"),
    (banded.BandedCholesky, "column", "  columns computed from Python"),
    (recording.Recorder, "record", "record"),
]
#: The same for a window's move.
MOVES = [
    (window.WindowRun, "move", "moves"),
    (step_state.StepConstants, "build", "  step constants"),
    (kernels.CompiledSubstitution, "__init__", "  compiled substitution"),
    (kernels.RowProduct, "__init__", "  row product"),
    (banded.BandedCholesky, "__init__", "  factorisation"),
]


def main(argv: list[str]) -> int:
    # the steps one by one from Python, so that their parts can be timed: the compiled loop
    # (ocl_sim.solve.compiled_loop) makes the same calls without the Python around them
    compiled_loop.CompiledLoop.build = classmethod(lambda *a: None)
    for owner, name, key in STEP + MOVES:
        _wrap(owner, name, key)
    advance = time_loop.advance

    def timed_advance(*args):
        t = time.perf_counter()
        advance(*args)
        SECONDS["advance (the step without record)"] += time.perf_counter() - t

    time_loop.advance = timed_advance
    rc = bench_solver.main(argv)
    steps = max(CALLS["record"] - 1, 1)
    print(f"per step over {steps} steps [ms]:")
    for key in ["advance (the step without record)"] + [k for _, _, k in STEP]:
        print(f"  {key:<40} {1e3 * SECONDS[key] / steps:8.3f}")
    print("window moves [s in all]:")
    for _, _, key in MOVES:
        print(f"  {key:<40} {SECONDS[key]:8.3f}  ({CALLS[key]} calls)")
    return rc


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
