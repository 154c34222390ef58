"""Running the cases of a sweep or a batch: in this process, a local process pool or dask.

:func:`execute` runs cases and calls ``done`` with each :class:`Outcome` as it ends, in the
order they end; a case that fails (bad model, solver failure, a crash, a lost worker) is an
outcome with status ``error`` and the others go on. Local workers write their results folders
themselves; dask workers, which may not share this file system, send the files back and this
process writes them (atomically, like a run). See docs/sweeps.md.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import multiprocessing
import os
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from ocl_sim import __version__
from ocl_sim.batch.cases import Case, cache_key
from ocl_sim.batch.workers import die_with_parent
from ocl_sim.errors import OclError, ScenarioError
from ocl_sim.results.atomic import atomic_folder
from ocl_sim.results.contract import Summary
from ocl_sim.run.folder import read_run_folder
from ocl_sim.run.run import run_scenario
from ocl_sim.spec.files import LoadedScenario

__all__ = [
    "EXECUTORS",
    "RESULT_FILES",
    "Outcome",
    "Progress",
    "clock",
    "complete_result",
    "default_jobs",
    "execute",
    "local_pool",
    "run_case",
]

EXECUTORS = ("local", "dask")
#: Files of a complete ``ocl run`` result (docs/results.md).
RESULT_FILES = ("scenario.resolved.yaml", "summary.json", "timeseries.h5", "report.txt")
#: Environment of local worker processes: one BLAS thread each and one thread for the compiled
#: substitution (:mod:`ocl_sim.solve.kernels`): the cores go to the processes.
_WORKER_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
}


def default_jobs(n_cases: int | None = None) -> int:
    """Worker processes: the cores this process may use, at most one per case (at least 1)."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        cpus = os.cpu_count() or 1
    return max(1, cpus if n_cases is None else min(n_cases, cpus))


# -- one case ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class _CaseScenario(LoadedScenario):
    """A scenario that exists only in memory (a sweep case): its input hashes are given."""

    hashes: dict[str, str] = field(default_factory=dict)

    def input_hashes(self) -> dict[str, str]:
        return dict(self.hashes)


@dataclass
class Outcome:
    """What became of one case."""

    id: str
    status: str
    """``ok``, ``cached`` or ``error``."""
    exit_code: int = 0
    """The status ``ocl run`` would give: 0 pass/none, 1 a check failed, 2 model, 3 solver."""
    verdict: str | None = None
    error: str | None = None
    elapsed_s: float = 0.0
    worker_version: str = __version__
    files: dict[str, bytes] | None = None
    """The results files, when a worker without access to the output folder sent them."""
    summary: Summary | None = None
    """The case's ``summary.json``: of a case run now, what the run computed (sent back by its
    worker, pickled like the rest of the outcome); of a cached case, read from its folder
    (``None`` for an error)."""


def run_case(case: Case, out_dir: str | None) -> Outcome:
    """Run a case in this process; into ``out_dir`` or, without one, into memory."""
    t0 = time.perf_counter()
    loaded = _CaseScenario(
        scenario=case.scenario, path=Path(case.id), files=(), hashes=case.input_files
    )
    try:
        if out_dir is not None:
            result = run_scenario(loaded, Path(out_dir), progress=False)
            files = None
        else:
            with tempfile.TemporaryDirectory(prefix="ocl-case-") as tmp:
                result = run_scenario(loaded, Path(tmp), progress=False)
                files = {p.name: p.read_bytes() for p in result.folder.iterdir() if p.is_file()}
    except OclError as exc:
        return Outcome(case.id, "error", exc.exit_code, None, str(exc), time.perf_counter() - t0)
    except Exception as exc:  # noqa: BLE001 - a case's crash is recorded, the sweep goes on
        msg = f"{type(exc).__name__}: {exc}"
        return Outcome(case.id, "error", 3, None, msg, time.perf_counter() - t0)
    return Outcome(
        case.id,
        "ok",
        result.exit_code,
        result.summary.verdict,
        None,
        time.perf_counter() - t0,
        files=files,
        summary=result.summary,
    )


def _write_files(folder: Path, files: dict[str, bytes]) -> None:
    with atomic_folder(folder) as work:
        for name, data in files.items():
            (work / Path(name).name).write_bytes(data)


def complete_result(folder: Path, key: str) -> bool:
    """Whether ``folder`` holds a complete ``ocl run`` result whose cache key is ``key``."""
    if not all((folder / name).is_file() for name in RESULT_FILES):
        return False
    try:
        run = read_run_folder(folder, series=False)
        resolved = (folder / "scenario.resolved.yaml").read_text(encoding="utf-8")
    except (OclError, OSError, ValueError):
        return False  # edited, of another run, or without manifest.json: run it again
    return cache_key(resolved, run.summary.ocl_sim_version) == key


# -- executors --------------------------------------------------------------------------------
@contextlib.contextmanager
def local_pool(max_workers: int) -> Iterator[cf.ProcessPoolExecutor]:
    """A pool of fresh worker processes with one BLAS (and numba) thread each (:data:`_WORKER_ENV`).

    Workers are spawned, not forked: a forked child inherits the parent's BLAS thread pool
    (measured: two threads per worker of ``ocl certify -j 2`` on two cores, each case 3–4× slower
    than alone), a spawned one reads the environment afresh. They end with this process, even
    when it is killed (docs/sweeps.md). On an exception the pending cases are cancelled.
    """
    saved = {k: os.environ.get(k) for k in _WORKER_ENV}
    for k, v in _WORKER_ENV.items():
        os.environ.setdefault(k, v)
    pool = cf.ProcessPoolExecutor(
        max_workers=max_workers,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=die_with_parent,
        initargs=(os.getpid(),),
    )
    try:
        yield pool
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    finally:
        pool.shutdown(wait=True)
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _local(cases: list[Case], out_dir: Path, jobs: int, done: Callable[[Outcome], None]) -> None:
    if jobs <= 1 or len(cases) <= 1:
        for case in cases:
            done(run_case(case, str(out_dir)))
        return
    with local_pool(min(jobs, len(cases))) as pool:
        futures = {pool.submit(run_case, c, str(out_dir)): c for c in cases}
        for fut in cf.as_completed(futures):
            try:
                outcome = fut.result()
            except Exception as exc:  # noqa: BLE001 - a dead worker fails its case only
                outcome = Outcome(futures[fut].id, "error", 3, None, f"worker died: {exc!r}")
            done(outcome)


def _dask(
    cases: list[Case],
    out_dir: Path,
    jobs: int,
    address: str | None,
    done: Callable[[Outcome], None],
    processes: bool = True,
) -> None:
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ScenarioError(
            "--executor dask needs dask.distributed: pip install 'ocl-sim[dask]'"
        ) from None
    cluster = None
    if address:
        client = Client(address, timeout="30s")
    else:
        cluster = LocalCluster(
            n_workers=max(1, min(jobs, len(cases))),
            threads_per_worker=1,
            processes=processes,
            dashboard_address=None,
            silence_logs=40,
        )
        client = Client(cluster)
    try:
        # workers may not share this file system: they send the results files back
        futures = [
            client.submit(run_case, c, None, key=f"ocl-case-{c.id}-{c.key[:16]}", pure=False)
            for c in cases
        ]
        ids = {f.key: c.id for f, c in zip(futures, cases, strict=True)}
        for fut in as_completed(futures):
            try:
                outcome = fut.result()
            except Exception as exc:  # noqa: BLE001 - a lost worker fails its case only
                outcome = Outcome(ids[fut.key], "error", 3, None, f"dask: {exc!r}")
            if outcome.worker_version != __version__:
                outcome = Outcome(
                    outcome.id,
                    "error",
                    3,
                    None,
                    f"the worker runs ocl-sim {outcome.worker_version}, this client "
                    f"{__version__}; install the same version on the cluster",
                )
            if outcome.files is not None:
                _write_files(out_dir / outcome.id, outcome.files)
                outcome.files = None
            done(outcome)
            fut.release()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def execute(
    cases: list[Case],
    out_dir: Path,
    jobs: int,
    executor: str,
    address: str | None,
    done: Callable[[Outcome], None],
    dask_processes: bool = True,
) -> None:
    """Run ``cases`` into ``out_dir/<case id>/`` on ``executor`` (:data:`EXECUTORS`); call
    ``done`` with each outcome as its case ends.

    Raises
    ------
    ScenarioError
        For an unknown executor, ``address`` without dask, or dask not installed (exit 2).
    """
    if executor == "local":
        if address:
            raise ScenarioError("--address is for --executor dask")
        _local(cases, out_dir, jobs, done)
    elif executor == "dask":
        _dask(cases, out_dir, jobs, address, done, processes=dask_processes)
    else:
        raise ScenarioError(f"--executor {executor!r}: expected one of {', '.join(EXECUTORS)}")


# -- progress ---------------------------------------------------------------------------------
class Progress:
    """``[done/total]`` lines with the elapsed time and an ETA on stderr."""

    def __init__(self, total: int, cached: int, stream=None, enabled: bool = True) -> None:
        self.total = total
        self.done = cached
        self.ran = 0
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.t0 = time.perf_counter()

    def __call__(self, outcome: Outcome) -> None:
        self.done += 1
        self.ran += 1
        elapsed = time.perf_counter() - self.t0
        left = self.total - self.done
        eta = elapsed / self.ran * left
        state = outcome.verdict if outcome.status == "ok" else "ERROR"
        if self.enabled:
            width = len(str(self.total))
            self.stream.write(
                f"[{self.done:>{width}}/{self.total}] {outcome.id}: {state} "
                f"({outcome.elapsed_s:.1f} s)  elapsed {clock(elapsed)}, "
                f"ETA {clock(eta) if left else '0:00:00'}\n"
            )
            self.stream.flush()


def clock(seconds: float) -> str:
    """``H:MM:SS``."""
    s = int(round(seconds))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"
