"""One run: compile → static equilibrium → dynamic passage → clause-9 post-processing → assess →
write ``DIR/<name>/`` (docs/architecture.md).

:func:`run_scenario` only calls the stages in order, each a plain function of its own module:
:mod:`~ocl_sim.run.prepare` (model, equilibrium, plan), :mod:`~ocl_sim.run.mean_force` (the
passages), :mod:`~ocl_sim.assess.checks` (pass/fail), :mod:`~ocl_sim.run.summary`
(``summary.json``), :mod:`ocl_sim.report` (``report.txt``, ``report.html``). What each stage
decides and why is documented in ``docs/dynamic.md`` (start positions, run-in, mean force) and
``docs/results.md`` (what is written).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ocl_sim import __version__
from ocl_sim.assess.checks import UNTRUSTWORTHY, assess
from ocl_sim.report.run import render_run_report
from ocl_sim.report.text import report_text
from ocl_sim.results.atomic import atomic_folder
from ocl_sim.results.contract import Summary
from ocl_sim.results.defects import DEFECTS_NAME, write_defects_csv
from ocl_sim.results.manifest import write_manifest
from ocl_sim.results.summary import write_summary
from ocl_sim.results.timeseries import TimeSeries, write_timeseries
from ocl_sim.run.mean_force import simulate_to_mean_force
from ocl_sim.run.postprocess import contact_wire_movement
from ocl_sim.run.prepare import prepare
from ocl_sim.run.progress import Progress
from ocl_sim.run.summary import build_summary
from ocl_sim.solve.dynamic import Simulation
from ocl_sim.spec.files import LoadedScenario, resolved_yaml

__all__ = ["RunResult", "run_scenario"]


@dataclass
class RunResult:
    """What :func:`run_scenario` produced."""

    folder: Path
    summary: Summary
    series: TimeSeries
    simulation: Simulation
    passes: int
    forces_N: list[float] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        """0 when every check passed (or none), 1 when one failed, 3 when untrustworthy.

        Untrustworthy results (``verdict: "untrustworthy"``) are a failure of the computation
        to represent the case, not a result of the checks, so they share the solver failure's
        status 3: a script reading 1 as "the model fails validation" must not read them so.
        """
        v = self.summary.verdict
        return 3 if v == UNTRUSTWORTHY else 1 if v == "fail" else 0


def run_scenario(loaded: LoadedScenario, output_dir: Path, progress: bool = True) -> RunResult:
    """Run a scenario and write ``output_dir/<name>/`` atomically.

    The uplift of each pantograph is the target mean force (roof spring neutral at the working
    position). Where a pantograph's mean contact force over the analysis section then misses
    the target by more than :data:`~ocl_sim.run.mean_force.MEAN_FORCE_TOLERANCE_N`, the run
    is repeated with the uplift corrected by the miss (at most
    :data:`~ocl_sim.run.mean_force.MAX_MEAN_FORCE_PASSES` runs;
    :func:`~ocl_sim.run.mean_force.simulate_to_mean_force`, whose coarse pre-pass predicts
    the correction before the first): Table 3 prescribes the mean force, not the uplift.

    Raises
    ------
    ModelError, SolverError
        Bad model (exit 2) or solver failure (exit 3); nothing is written then.
    """
    scenario = loaded.scenario
    prep = prepare(scenario)
    bar = Progress(scenario.name, progress)
    try:
        passage = simulate_to_mean_force(prep, progress=bar, on_pass=bar.start_pass)
    finally:
        bar.close()
    results, forces = passage.results, passage.forces_N
    checks = assess(results, scenario)
    series = passage.simulation.series
    summary = build_summary(
        loaded,
        prep,
        results,
        checks,
        forces,
        passage.passes,
        contact_wire_movement(series),
        prepass_time_step_s=passage.prepass_time_step_s,
    )
    series.attributes.update(
        scenario=scenario.name,
        ocl_sim_version=__version__,
        speed_kmh=scenario.operation.speed_kmh,
        leading_x0_m=prep.plan.leading_x0_m,
        analysis_section_m=list(prep.plan.section_m),
        uplift_force_N=forces,
    )
    folder = Path(output_dir) / scenario.name
    with atomic_folder(folder) as work:
        (work / "scenario.resolved.yaml").write_text(resolved_yaml(scenario), encoding="utf-8")
        write_summary(summary, work / "summary.json")
        write_timeseries(series, work / "timeseries.h5")
        defects = prep.equilibrium.model.defects
        if defects is not None:  # the drawn geometric defects (catenary.defects)
            write_defects_csv(work / DEFECTS_NAME, defects.rows)
        (work / "report.txt").write_text(report_text(summary), encoding="utf-8")
        (work / "report.html").write_text(
            render_run_report(loaded, prep, summary, series), encoding="utf-8"
        )
        # last: the SHA-256 of the files above, which ocl report checks (docs/results.md)
        write_manifest(work)
    return RunResult(folder, summary, series, passage.simulation, passage.passes, forces)
