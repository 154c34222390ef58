"""The mean-force correction: passages repeated until the mean contact force meets its target.

Table 3 prescribes each pantograph's *mean contact force*, not its uplift. A passage starts
from the uplift of :func:`~ocl_sim.model.pantograph.uplift_force_for_mean` for a head force
``F`` (roof spring neutral at the working position, :func:`~ocl_sim.run.plan.pantograph_inputs`);
the mean over the analysis section then misses the target by the roof spring's force at the
mean dynamic offset of the lowest stage (3–6 N at 320 km/h, docs/dynamic.md). Where the miss
exceeds the tolerance, the passage is repeated with ``F`` corrected by the miss.
:func:`simulate_to_mean_force` is that loop, for ``ocl run`` and the benchmarks alike.

The miss is a quasi-static quantity (the mean offset of the lowest stage, the roof damper's
share of the mean climb), so a passage at a coarser time step predicts it: before the first full
passage a **pre-pass** at :data:`PREPASS_STEP_FACTOR` times ``solver.time_step_s`` (a quarter of
the steps) gives the corrected forces, and the full passage usually meets the tolerance at once
(docs/dynamic.md "Mean contact force": the pre-pass's prediction missed the two-pass forces of
the shipped scenarios by at most 0.05 N at 4 ms, 0.24 N at 8 ms). The full passages' loop
checks the tolerance as before, so the pre-pass only saves time; it never decides a result.
It runs where a corrected pantograph has a roof spring (:func:`roof_springs`), the systematic
part of the miss.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from ocl_sim.assess.quantities import mean_force_corrected, target_mean_forces_N
from ocl_sim.errors import SolverError
from ocl_sim.model.pantograph import pantograph_chain
from ocl_sim.run.postprocess import postprocess
from ocl_sim.run.prepare import Prepared, simulate_scenario
from ocl_sim.solve.dynamic import Simulation

__all__ = [
    "MAX_MEAN_FORCE_PASSES",
    "MEAN_FORCE_TOLERANCE_N",
    "PREPASS_STEP_FACTOR",
    "MeanForceRun",
    "roof_springs",
    "simulate_to_mean_force",
]

#: Mean contact force accepted without re-running with a corrected uplift [N].
MEAN_FORCE_TOLERANCE_N = 0.2
#: Runs at most (the first plus corrections of the uplift).
MAX_MEAN_FORCE_PASSES = 3
#: Time step of the pre-pass over the run's [-]: at 4 the prediction of the corrected forces
#: missed the two-pass forces of the five shipped two-pass scenarios by 0.005–0.042 N, a fifth
#: of :data:`MEAN_FORCE_TOLERANCE_N`; at 8 by up to 0.24 N (annexA_id2), more than it
#: (docs/dynamic.md "Mean contact force").
PREPASS_STEP_FACTOR = 4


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
        Full passages run (1 = no correction after the pre-pass, if any).
    wall_s
        Wall time of each full passage, simulation and post-processing [s].
    prepass_time_step_s
        Time step of the pre-pass that predicted the first passage's forces [s]; None where
        none ran (no corrected pantograph, forces given, one pass asked, or the pre-pass
        failed).
    prepass_wall_s
        Its wall time [s] (0 where none ran).
    """

    simulation: Simulation
    results: list[dict[str, Any]]
    forces_N: list[float]
    passes: int
    wall_s: tuple[float, ...]
    prepass_time_step_s: float | None = None
    prepass_wall_s: float = 0.0


def simulate_to_mean_force(
    prep: Prepared,
    forces_N: Sequence[float] | None = None,
    *,
    tolerance_N: float = MEAN_FORCE_TOLERANCE_N,
    max_passes: int = MAX_MEAN_FORCE_PASSES,
    progress: Callable[[float], None] | None = None,
    on_pass: Callable[[int], None] | None = None,
    prepass: bool = True,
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
        Head forces of the first pass [N] (default: the targets, corrected by the pre-pass;
        e.g. the corrected forces of a base run, for a variant of it: no pre-pass then).
    tolerance_N
        Miss of the mean accepted [N].
    max_passes
        Passes at most (1: one passage, no correction).
    progress
        The solver's progress callback (fraction done of each pass).
    on_pass
        Called with the pass number (1, 2, …) before each pass, 0 before the pre-pass (e.g. to
        label a progress bar).
    prepass
        Predict the first passage's forces by a passage at :data:`PREPASS_STEP_FACTOR` times
        the time step (where the targets are the start, a corrected pantograph has a roof
        spring, :func:`roof_springs`, and more than one pass is allowed).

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
    coarse_dt, coarse_s = None, 0.0
    springs = roof_springs(scenario)
    if (
        prepass
        and forces_N is None
        and max_passes > 1
        and any(c and k for c, k in zip(corrected, springs, strict=True))
    ):
        if on_pass is not None:
            on_pass(0)
        t0 = time.perf_counter()
        predicted = _prepass_forces(prep, forces, targets, corrected, tolerance_N, progress)
        coarse_s = time.perf_counter() - t0
        if predicted is not None:
            forces, coarse_dt = predicted, PREPASS_STEP_FACTOR * prep.settings.time_step_s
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
    return MeanForceRun(sim, results, forces, passes, tuple(walls), coarse_dt, coarse_s)


def roof_springs(scenario: Any) -> list[bool]:
    """Whether each pantograph of the train has a roof spring (``k > 0`` on its lowest stage;
    a transfer function counts as one): the systematic part of the mean-force miss,
    ``k_roof ⟨u_low⟩``, that the pre-pass predicts. Without one the miss is only the mean of
    the inertia and roof-damper forces over the section (their end values over its duration),
    which met the tolerance in one passage in every shipped case without a roof spring
    (annexB2, the GWML lines), so these run no pre-pass (on the 8-km line it cost 4 min 44 s
    of 13 min 31 s for nothing, docs/benchmarks.md)."""
    out = []
    for p in scenario.operation.train:
        spec = scenario.pantographs[p.pantograph]
        out.append(
            spec.transfer_function is not None
            or float(pantograph_chain(spec).stiffness_N_m[-1]) > 0.0
        )
    return out


def _prepass_forces(
    prep: Prepared,
    forces: list[float],
    targets: list[float],
    corrected: list[bool],
    tolerance_N: float,
    progress: Callable[[float], None] | None = None,
) -> list[float] | None:
    """The forces corrected by a passage at :data:`PREPASS_STEP_FACTOR` times the time step,
    by the rule of the full passages: unchanged where every miss is within ``tolerance_N``
    (the passage that would have been accepted as it is); None where that passage fails (a
    time step too coarse for the filter or the solver: the full passages then start from
    ``forces``)."""
    coarse = replace(
        prep,
        settings=replace(
            prep.settings, time_step_s=PREPASS_STEP_FACTOR * prep.settings.time_step_s
        ),
    )
    try:
        sim = simulate_scenario(coarse, forces, progress=progress)
        results = postprocess(sim.series, prep.scenario, prep.equilibrium.model, prep.plan)
    except (SolverError, ValueError):
        return None
    miss = [
        (t - r["mean_N"]) if fixed else 0.0
        for t, r, fixed in zip(targets, results, corrected, strict=True)
    ]
    if max(abs(m) for m in miss) <= tolerance_N:
        return list(forces)
    return [f + m for f, m in zip(forces, miss, strict=True)]
