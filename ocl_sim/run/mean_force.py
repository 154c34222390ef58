"""The mean-force correction: passages repeated until the mean contact force meets its target.

Table 3 prescribes each pantograph's *mean contact force*, not its uplift. A passage starts
from the uplift of :func:`~ocl_sim.model.pantograph.uplift_force_for_mean` for a head force
``F`` (roof spring neutral at the working position, :func:`~ocl_sim.run.plan.pantograph_inputs`);
the mean over the analysis section then misses the target by the roof spring's force at the
mean dynamic offset of the lowest stage (3–6 N at 320 km/h, docs/dynamic.md). Where the miss
exceeds the tolerance, the passage is repeated with ``F`` corrected by the miss.
:func:`simulate_to_mean_force` is that loop, for ``ocl run`` and the benchmarks alike.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from ocl_sim.assess.quantities import mean_force_corrected, target_mean_forces_N
from ocl_sim.run.postprocess import postprocess
from ocl_sim.run.prepare import Prepared, simulate_scenario
from ocl_sim.solve.dynamic import Simulation

__all__ = [
    "MAX_MEAN_FORCE_PASSES",
    "MEAN_FORCE_TOLERANCE_N",
    "MeanForceRun",
    "simulate_to_mean_force",
]

#: Mean contact force accepted without re-running with a corrected uplift [N].
MEAN_FORCE_TOLERANCE_N = 0.2
#: Runs at most (the first plus corrections of the uplift).
MAX_MEAN_FORCE_PASSES = 3


@dataclass(frozen=True)
class MeanForceRun:
    """The last passage of :func:`simulate_to_mean_force`.

    Attributes
    ----------
    simulation
        The solver's output of the last passage.
    results
        Its clause-9 results per pantograph (:func:`~ocl_sim.run.postprocess.postprocess`).
    forces_N
        Head forces the last passage ran with (``summary.json`` ``run.uplift_force_N``) [N].
    passes
        Passages run (1 = no correction).
    wall_s
        Wall time of each passage, simulation and post-processing [s].
    """

    simulation: Simulation
    results: list[dict[str, Any]]
    forces_N: list[float]
    passes: int
    wall_s: tuple[float, ...]


def simulate_to_mean_force(
    prep: Prepared,
    forces_N: Sequence[float] | None = None,
    *,
    tolerance_N: float = MEAN_FORCE_TOLERANCE_N,
    max_passes: int = MAX_MEAN_FORCE_PASSES,
    progress: Callable[[float], None] | None = None,
    on_pass: Callable[[int], None] | None = None,
) -> MeanForceRun:
    """Passages of the train until every mean contact force is within ``tolerance_N`` of its
    target (:func:`~ocl_sim.assess.quantities.target_mean_forces_N`), at most ``max_passes``.

    Each pass after the first runs with ``F + (target − mean)`` of the one before (a
    pantograph whose force says ``mean_force_correction: false`` keeps its force); the loop
    stops when every pantograph's miss is at most ``tolerance_N`` or after ``max_passes``
    passes, whichever comes first (the last pass's results are kept either way).

    Parameters
    ----------
    prep
        The prepared run (:func:`~ocl_sim.run.prepare.prepare`).
    forces_N
        Head forces of the first pass [N] (default: the targets; e.g. the corrected forces of
        a base run, for a variant of it).
    tolerance_N
        Miss of the mean accepted [N].
    max_passes
        Passes at most (1: one passage, no correction).
    progress
        The solver's progress callback (fraction done of each pass).
    on_pass
        Called with the pass number (1, 2, …) before each pass (e.g. to label a progress bar).

    Raises
    ------
    ModelError, SolverError
        As :func:`~ocl_sim.run.prepare.simulate_scenario` and
        :func:`~ocl_sim.run.postprocess.postprocess`.
    """
    if max_passes < 1:
        raise ValueError(f"max_passes must be at least 1, got {max_passes}")
    scenario = prep.scenario
    targets = target_mean_forces_N(scenario)
    corrected = mean_force_corrected(scenario)
    forces = list(targets if forces_N is None else forces_N)
    walls: list[float] = []
    passes = 0
    while True:
        passes += 1
        if on_pass is not None:
            on_pass(passes)
        t0 = time.perf_counter()
        sim = simulate_scenario(prep, forces, progress=progress)
        results = postprocess(sim.series, scenario, prep.equilibrium.model, prep.plan)
        walls.append(time.perf_counter() - t0)
        miss = [
            (t - r["mean_N"]) if fixed else 0.0
            for t, r, fixed in zip(targets, results, corrected, strict=True)
        ]
        if max(abs(m) for m in miss) <= tolerance_N or passes >= max_passes:
            break
        forces = [f + m for f, m in zip(forces, miss, strict=True)]
    return MeanForceRun(sim, results, forces, passes, tuple(walls))
