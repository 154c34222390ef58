"""Sweeps and batches: many runs of :func:`ocl_sim.run.run.run_scenario`, in parallel, cached.

``ocl sweep SWEEP.yaml -o OUT`` expands a sweep file (:mod:`ocl_sim.spec.sweep`, planned into
cases by :mod:`ocl_sim.batch.plan`) and writes ``OUT/<sweep name>/``:

* ``<case id>/``: the full ``ocl run`` results of each case (written atomically by the
  pipeline, or from the bytes a remote worker sent back: :mod:`ocl_sim.batch.executors`);
* ``summary.csv``: one row per case (:mod:`ocl_sim.batch.table`);
* ``index.html``: that table, the combined plot of the contact force with its limits, plots of
  chosen metrics against the varied fields and the cases' advisories, which are also printed
  once each on stderr (:mod:`ocl_sim.report.sweep_index`);
* ``sweep.json``: the manifest (cases, cache keys, timings), written last: it marks the sweep
  complete.

A case is skipped when its folder holds a complete result whose cache key (SHA-256 of the
resolved scenario and the tool version) is the case's. Results folders appear in one rename, so
a sweep killed at any moment leaves no case that looks complete; the summary files are removed
when a sweep starts and written when it ends, so a killed sweep has none, and a rerun completes
it. See docs/sweeps.md.
"""

from __future__ import annotations

import json
import re
import shutil
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ocl_sim import __version__
from ocl_sim.batch.cases import batch_cases
from ocl_sim.batch.executors import Outcome, Progress, complete_result, default_jobs, execute
from ocl_sim.batch.plan import Sweep
from ocl_sim.batch.table import csv_text, summary_of, summary_rows
from ocl_sim.report.sweep_index import case_advisories, render_index
from ocl_sim.results.atomic import check_output_folder, write_text_atomic
from ocl_sim.results.locks import TEMP_NAME, clean_stale, pid_alive
from ocl_sim.spec.files import LoadedScenario
from ocl_sim.spec.locations import display_path

__all__ = ["SWEEP_FILES", "SweepResult", "run_batch", "run_sweep"]

#: Files that describe a whole sweep; removed when it starts, written when it ends.
SWEEP_FILES = ("summary.csv", "index.html", "sweep.json")


@dataclass
class SweepResult:
    """What :func:`run_sweep` did."""

    folder: Path
    outcomes: list[Outcome]
    elapsed_s: float

    @property
    def exit_code(self) -> int:
        """The highest status ``ocl run`` would give for a case (0, 1, 2 or 3)."""
        return max((o.exit_code for o in self.outcomes), default=0)


#: Temporary files of earlier versions (``.<name>.<pid>.part``).
_PART = re.compile(r"^\..+\.(?P<pid>\d+)\.part$")
#: Temporary folders of earlier versions (``mkdtemp`` names, no writer in them): a sweep
#: removes them as it always did.
_UNNAMED_TEMP = re.compile(r"^\.(tmp|old)-.+-[A-Za-z0-9_]{8}$")


def _clean(root: Path) -> None:
    """Remove what a killed sweep left: the summary files, the hidden temporary folders and
    files of writers that are gone
    (:func:`ocl_sim.results.locks.clean_stale`; never a live one's)."""
    for name in SWEEP_FILES:
        (root / name).unlink(missing_ok=True)
    clean_stale(root)
    for p in root.iterdir():
        if p.is_dir() and not TEMP_NAME.match(p.name) and _UNNAMED_TEMP.match(p.name):
            shutil.rmtree(p, ignore_errors=True)
        elif (m := _PART.match(p.name)) and not pid_alive(int(m["pid"])):
            p.unlink(missing_ok=True)


def _print_advisories(summaries: dict, stream) -> None:
    """Each distinct advisory of the cases on ``stream`` (stderr), once, with its cases — as
    ``ocl run`` prints a run's (``note: …``); index.html lists them too."""
    for a in case_advisories(summaries):
        stream.write(f"note: {a['text']} (cases: {', '.join(a['cases'])})\n")
    stream.flush()


def _where(executor: str, address: str | None, workers: int) -> str:
    if executor == "dask":
        return f"dask at {address}" if address else f"a dask LocalCluster of {workers} workers"
    return f"{workers} local processes" if workers > 1 else "this process"


def run_sweep(
    sweep: Sweep,
    output_dir: Path,
    jobs: int | None = None,
    executor: str = "local",
    address: str | None = None,
    progress: bool = True,
    stream=None,
    dask_processes: bool = True,
) -> SweepResult:
    """Run every case not already complete; write the summary, the index and the manifest.

    Parameters
    ----------
    jobs
        Local worker processes, or LocalCluster workers (default: the number of cores).
    executor
        ``local`` (a process pool) or ``dask`` (dask.distributed: the scheduler at ``address``,
        else a LocalCluster).
    """
    t0 = time.perf_counter()
    stream = stream or sys.stderr
    jobs = jobs or default_jobs()
    root = Path(output_dir) / sweep.spec.name
    check_output_folder(Path(output_dir), [sweep.spec.name])  # before anything runs or is written
    root.mkdir(parents=True, exist_ok=True)
    _clean(root)
    outcomes: dict[str, Outcome] = {}
    todo = []
    for case in sweep.cases:
        if complete_result(root / case.id, case.key):
            s = summary_of(root / case.id)
            verdict = s.verdict if s else None
            code = 3 if verdict == "untrustworthy" else 1 if verdict == "fail" else 0
            outcomes[case.id] = Outcome(case.id, "cached", code, verdict, summary=s)
        else:
            todo.append(case)
    if progress:
        where = _where(executor, address, min(jobs, len(todo)))
        stream.write(
            f"{sweep.spec.name}: {len(sweep.cases)} cases, {len(outcomes)} already complete, "
            f"{len(todo)} to run" + (f" on {where}" if todo else "") + "\n"
        )
        stream.flush()
    bar = Progress(len(sweep.cases), len(outcomes), stream, progress)

    def done(outcome: Outcome) -> None:
        outcomes[outcome.id] = outcome
        bar(outcome)

    if todo:
        execute(todo, root, jobs, executor, address, done, dask_processes)
    ordered = [outcomes[c.id] for c in sweep.cases]
    rows, columns = summary_rows(sweep, root, ordered)
    write_text_atomic(root / "summary.csv", csv_text(rows, columns))
    spec, base = sweep.spec, display_path(sweep.base)
    summaries = {o.id: o.summary for o in ordered if o.summary is not None}
    _print_advisories(summaries, stream)
    index = render_index(
        spec.name,
        spec.description,
        base,
        rows,
        columns,
        sweep.varied,
        spec.plots,
        summaries,
        x_field=spec.plot_x,
        panels=spec.plot_panels,
        samples=spec.sample_field,
    )
    write_text_atomic(root / "index.html", index)
    result = SweepResult(root, ordered, time.perf_counter() - t0)
    manifest = {
        "sweep": sweep.spec.name,
        "sweep_file": str(sweep.path),
        "base": str(sweep.base),
        "ocl_sim_version": __version__,
        "executor": executor,
        "fields": list(sweep.fields),
        "varied": list(sweep.varied),
        "elapsed_s": result.elapsed_s,
        "complete": True,
        "cases": [
            {
                "id": c.id,
                "values": c.values,
                "cache_key": c.key,
                "status": o.status,
                "verdict": o.verdict,
                "exit_code": o.exit_code,
                "error": o.error,
                "elapsed_s": o.elapsed_s,
            }
            for c, o in zip(sweep.cases, ordered, strict=True)
        ],
    }
    write_text_atomic(root / "sweep.json", json.dumps(manifest, indent=2, default=str) + "\n")
    return result


def run_batch(
    loaded: list[LoadedScenario],
    output_dir: Path,
    jobs: int | None = None,
    executor: str = "local",
    address: str | None = None,
    done: Callable[[Outcome], None] | None = None,
) -> list[Outcome]:
    """Run scenarios in parallel into ``output_dir/<name>/``; a failing one does not stop the
    others. Returns the outcomes in the order of ``loaded``."""
    cases = batch_cases(loaded)
    check_output_folder(Path(output_dir), [c.id for c in cases])  # before anything runs
    clean_stale(Path(output_dir))
    outcomes: dict[str, Outcome] = {}

    def record(o: Outcome) -> None:
        outcomes[o.id] = o
        if done is not None:
            done(o)

    execute(cases, Path(output_dir), jobs or default_jobs(), executor, address, record)
    return [outcomes[c.id] for c in cases]
