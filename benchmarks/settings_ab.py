"""Window settings against each other in one process: passages alternated, moves timed apart.

    python benchmarks/settings_ab.py scenarios/annexA_id2.yaml --rounds 6 \
        --window '{}' --window '{"chunk_m": 50}'

Each ``--window`` is a JSON object of :class:`~ocl_sim.solve.settings.WindowSettings` fields
over the defaults. Every setting first runs a 0.3-s passage (numba's kernels loaded, compiled
where new), then the full passages run in rounds, the settings' order reversed every other
round so that a drift of the VM's speed within a round favours none (docs/benchmarks.md: it
drifts by up to 30 % within the hour). One process: no numba load in the figures, the same
kernels for all settings. Prints, per setting, each passage's wall time, the time its window
moves took, the rest per step [µs] and the median real-time factor. ``benchmarks/ab.py``
compares commits, each passage in a fresh process as ``bench_solver.py`` measures it.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", type=Path)
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--window", action="append", default=[], help="JSON of WindowSettings")
    args = parser.parse_args(argv)
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.prepare import prepare, simulate_scenario
    from ocl_sim.solve import window
    from ocl_sim.solve.settings import WindowSettings

    settings = [WindowSettings(**json.loads(w)) for w in args.window or ["{}"]]
    sc = load_scenario(args.scenario).scenario
    moves: list[float] = []
    opened = window.WindowRun.open

    def timed(self, *a):
        t = time.perf_counter()
        try:
            return opened(self, *a)
        finally:
            moves.append(time.perf_counter() - t)

    window.WindowRun.open = timed
    for ws in settings:
        prep = prepare(sc, method="window", window=ws)
        prep.plan = replace(prep.plan, duration_s=0.3)
        simulate_scenario(prep)
    runs: list[list[tuple[float, float, int]]] = [[] for _ in settings]
    for r in range(args.rounds):
        order = list(enumerate(settings))
        for i, ws in order if r % 2 == 0 else order[::-1]:
            prep = prepare(sc, method="window", window=ws)
            moves.clear()
            t = time.perf_counter()
            sim = simulate_scenario(prep)
            runs[i].append((time.perf_counter() - t, sum(moves), sim.n_steps))
    for text, got in zip(args.window or ["{}"], runs, strict=True):
        a = np.array(got)
        n, dt = a[0, 2], prep.settings.time_step_s
        print(
            f"{text}: wall {np.round(a[:, 0], 2).tolist()} s, moves {np.round(a[:, 1], 3).tolist()}"
            f" s, rest {np.round(1e6 * (a[:, 0] - a[:, 1]) / n, 1).tolist()} µs/step,"
            f" median realtime {n * dt / np.median(a[:, 0]):.2f}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
