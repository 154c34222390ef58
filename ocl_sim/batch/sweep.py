"""Sweeps and batches: many runs of :func:`ocl_sim.run.pipeline.run_scenario`, in parallel, cached.

``ocl sweep SWEEP.yaml -o OUT`` expands a sweep file (:mod:`ocl_sim.spec.sweep`) into cases and
writes ``OUT/<sweep name>/``:

* ``<case id>/``: the full ``ocl run`` results of each case (written atomically by the
  pipeline, or from the bytes a remote worker sent back);
* ``summary.csv``: one row per case (case id, each grid/zip field, status, verdict, the
  per-pantograph metrics ``p1.mean_N``, ``p1.std_N``, …, the error of a failed case);
* ``index.html``: that table and plots of chosen metrics against the varied fields;
* ``sweep.json``: the manifest (cases, cache keys, timings), written last: it marks the sweep
  complete.

A case is skipped when its folder holds a complete result whose cache key (SHA-256 of the
resolved scenario and the tool version) is the case's. Results folders appear in one rename, so
a sweep killed at any moment leaves no case that looks complete; the summary files are removed
when a sweep starts and written when it ends, so a killed sweep has none, and a rerun completes
it. See docs/sweeps.md.
"""

from __future__ import annotations

import collections
import copy
import csv
import hashlib
import io
import itertools
import json
import marshal
import math
import os
import re
import shutil
import sys
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from ocl_sim import __version__
from ocl_sim.assess.inputs import validate_document
from ocl_sim.errors import OclError, ScenarioError
from ocl_sim.spec.files import LoadedScenario, resolved_dict, resolved_yaml
from ocl_sim.spec.loader import (
    LoadedDocument,
    Loc,
    display_path,
    format_loc,
    load_document,
    validation_messages,
)
from ocl_sim.spec.scenario import Scenario
from ocl_sim.spec.sweep import METRICS, SweepFile, SweepSpec, parse_field_path

__all__ = [
    "EXECUTORS",
    "Case",
    "Outcome",
    "Sweep",
    "SweepPlan",
    "cache_key",
    "check_distinct_names",
    "complete_result",
    "load_sweep",
    "plan_sweep",
    "run_batch",
    "run_sweep",
    "summary_rows",
]

EXECUTORS = ("local", "dask")
#: Files of a complete ``ocl run`` result (docs/results.md).
RESULT_FILES = ("scenario.resolved.yaml", "summary.json", "timeseries.h5", "report.txt")
#: Files that describe a whole sweep; removed when it starts, written when it ends.
SWEEP_FILES = ("summary.csv", "index.html", "sweep.json")
#: At most this many problems are reported for the cases of an invalid sweep.
MAX_CASE_ERRORS = 20
#: Environment of local worker processes: one BLAS thread each (the cores go to the processes).
_WORKER_ENV = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


# -- cases ------------------------------------------------------------------------------------
def cache_key(resolved: str, version: str = __version__) -> str:
    """SHA-256 of a case's resolved scenario YAML and the tool version that runs it."""
    return hashlib.sha256(f"{resolved}\n--- ocl-sim {version}\n".encode()).hexdigest()


@dataclass(frozen=True)
class Case:
    """One run of a sweep or a batch."""

    id: str
    """Folder and scenario name."""
    scenario: Scenario
    values: dict[str, Any] = field(default_factory=dict)
    """Field path → value of every grid and zip field."""
    input_files: dict[str, str] = field(default_factory=dict)
    """SHA-256 of the files the case was made from (summary.json ``input_files``)."""

    @property
    def resolved(self) -> str:
        """The resolved scenario YAML (``scenario.resolved.yaml``)."""
        return resolved_yaml(self.scenario)

    @cached_property
    def key(self) -> str:
        """The cache key: :func:`cache_key` of the resolved scenario (computed once: dumping
        the YAML takes milliseconds)."""
        return cache_key(self.resolved)


@dataclass(frozen=True)
class Sweep:
    """A loaded, validated sweep file and its cases."""

    spec: SweepSpec
    path: Path
    base: Path
    fields: tuple[str, ...]
    """Every grid and zip field path, in file order."""
    varied: tuple[str, ...]
    """The fields that take more than one value (they name the cases)."""
    cases: tuple[Case, ...]


def _safe(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.\-]+", "_", text).strip("_.") or "x"


def _value_label(value: Any, index: int) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f"{value:g}".replace("+", "")
    if isinstance(value, str):
        return _safe(value)
    return f"v{index + 1}"


def case_ids(
    combos: Sequence[Sequence[tuple[str, Any, int]]], varied: tuple[str, ...]
) -> list[str]:
    """Readable, unique case ids from the varied fields (``speed_kmh-250_n_spans-9``).

    A field is named by its last name (the whole path where two varied fields share it); a
    value that is not a number or a name by its position in its list (``train-v2``).
    """
    short = {}
    for path in varied:
        names = [p for p in parse_field_path(path) if isinstance(p, str)]
        short[path] = _safe(names[-1])
    if len(set(short.values())) < len(short):
        short = {p: _safe(p) for p in varied}
    ids = []
    for n, combo in enumerate(combos):
        parts = [f"{short[p]}-{_value_label(v, i)}" for p, v, i in combo if p in short]
        text = "_".join(parts) if parts else "base"
        if len(text) > 100:
            text = f"case-{n + 1:04d}"
        ids.append(text)
    # an id given to several cases: each but the last gets a number (``current`` counts the
    # ids as they now are, renamed ones included; a linear pass, not ids.count per case)
    current = collections.Counter(ids)
    seen: dict[str, int] = {}
    for n, text in enumerate(ids):
        if current[text] > 1:
            seen[text] = seen.get(text, 0) + 1
            ids[n] = f"{text[:90]}-{seen[text]}"
            current[text] -= 1
            current[ids[n]] += 1
    return ids


def _field_problem(scenario: Scenario, data: Any, loc: Loc) -> str | None:
    """Why ``loc`` is not a field of the scenario (``None`` when it is one)."""
    model: Any = scenario
    current = data
    for n, part in enumerate(loc):
        here = format_loc(loc[:n]) if n else "the scenario"
        last = n == len(loc) - 1
        if isinstance(model, BaseModel):
            fields = type(model).model_fields
            if not isinstance(part, str) or part not in fields:
                return f"{here} has no field {part!r}, expected one of {', '.join(fields)}"
            model = getattr(model, part)
            if isinstance(current, dict) and part in current:
                current = current[part]
            elif not last:
                if model is None:
                    return f"{format_loc(loc[: n + 1])} is not set in the base scenario"
                current = None
        elif isinstance(model, dict):
            if part not in model:
                keys = ", ".join(repr(k) for k in model) or "none"
                return f"{here} has no key {part!r} (keys: {keys})"
            model = model[part]
            current = current[part] if isinstance(current, dict) else None
        elif isinstance(model, (list, tuple)):
            if not isinstance(part, int) or not 0 <= part < len(model):
                return f"{here} has {len(model)} items, expected an index 0 to {len(model) - 1}"
            model = model[part]
            current = current[part] if isinstance(current, list) else None
        else:
            return f"{here} is a value, not a group of fields"
    return None


def _set(data: dict, loc: Loc, value: Any) -> None:
    target: Any = data
    for part in loc[:-1]:
        target = target[part]
    target[loc[-1]] = copy.deepcopy(value)


def _load_base(path: Path) -> tuple[LoadedDocument, LoadedScenario]:
    doc = load_document(path)
    scenario = validate_document(doc)
    return doc, LoadedScenario(scenario=scenario, path=path.resolve(), files=tuple(doc.files))


def load_sweep(path: str | Path) -> Sweep:
    """Load a sweep file, check its field paths against the base scenario, expand the cases.

    Every case is validated as a scenario; a problem in a value that the sweep sets is reported
    at that value's line in the sweep file, any other with the grid entries that made the case.

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem (exit status 2).
    """
    plan = plan_sweep(path)
    cases, errors = [], []
    for case, problems in plan.iter_cases():
        if case is not None:
            cases.append(case)
        elif _add_problems(errors, problems):
            break
    if errors:
        raise ScenarioError(errors)
    return Sweep(
        spec=plan.spec,
        path=plan.path,
        base=plan.base,
        fields=plan.fields,
        varied=plan.varied,
        cases=tuple(cases),
    )


def _add_problems(errors: list[str], problems: list[str]) -> bool:
    """Add a case's problem lines not yet reported (one per place and message); True once
    :data:`MAX_CASE_ERRORS` are there."""
    for line in problems:
        if not any(e.split(" (case ")[0] == line.split(" (case ")[0] for e in errors):
            errors.append(line)
    return len(errors) >= MAX_CASE_ERRORS


@dataclass(frozen=True)
class SweepPlan:
    """A sweep file checked up to its cases (schema, field paths against the base, case ids);
    the cases are made and validated one at a time by :meth:`iter_cases`."""

    spec: SweepSpec
    path: Path
    base: Path
    fields: tuple[str, ...]
    varied: tuple[str, ...]
    ids: tuple[str, ...]
    """The case ids, in the order of the cases."""
    combos: tuple[tuple[tuple[str, Any, int], ...], ...]
    """Per case: (field path, value, index in its list) of every grid and zip field."""
    doc: LoadedDocument = field(repr=False)
    base_doc: LoadedDocument = field(repr=False)
    base_data: dict = field(repr=False)
    locs: dict[str, Loc] = field(repr=False)
    inputs: dict[str, str] = field(repr=False)

    @property
    def n_cases(self) -> int:
        return len(self.ids)

    def iter_cases(self) -> Iterator[tuple[Case | None, list[str]]]:
        """Each case in order: ``(case, [])``, or ``(None, problems)`` for an invalid one
        (``file:line:col: field.path: message (case …)`` lines)."""
        section_of = {p: ("grid" if p in self.spec.grid else "zip") for p in self.fields}
        for case_id, combo in zip(self.ids, self.combos, strict=True):
            # the resolved base holds JSON types only: marshal copies it exactly, and fast
            data = marshal.loads(marshal.dumps(self.base_data))
            for p, value, _ in combo:
                _set(data, self.locs[p], value)
            data["name"] = case_id
            try:
                # the base's marks serve a valid case; an invalid one is validated again below
                # with the marks of the values the sweep set, for located messages
                scenario = validate_document(
                    LoadedDocument(data=data, marks=self.base_doc.marks, files=self.base_doc.files)
                )
            except ScenarioError:
                yield None, self._problems(case_id, combo, data, section_of)
                continue
            values = {p: v for p, v, _ in combo}
            yield Case(case_id, scenario, values, self.inputs), []

    def _problems(
        self, case_id: str, combo: tuple, data: dict, section_of: dict[str, str]
    ) -> list[str]:
        marks = dict(self.base_doc.marks)
        where = []
        for p, value, i in combo:
            loc = self.locs[p]
            for k in [k for k in marks if k[: len(loc)] == loc]:
                del marks[k]
            src = ("sweep", section_of[p], p, i)
            for k, m in self.doc.marks.items():
                if k[: len(src)] == src:
                    marks[(*loc, *k[len(src) :])] = m
            where.append(f"{p}={json.dumps(value)} at {self.doc.mark(src)}")
        case_doc = LoadedDocument(data=data, marks=marks, files=list(self.base_doc.files))
        try:
            validate_document(case_doc)
        except ScenarioError as exc:
            messages = exc.messages
        else:  # pragma: no cover - the same data failed a moment ago
            messages = [f"{self.doc.mark(())}: (document): invalid case"]
        out = []
        for line in messages:
            if not line.startswith(str(Path(display_path(self.path)))):
                out.append(f"{line} (case {case_id}: {', '.join(where) or 'the base'})")
            else:
                out.append(f"{line} (case {case_id})")
        return out


def plan_sweep(path: str | Path) -> SweepPlan:
    """Load a sweep file and check everything but the cases themselves (see :func:`load_sweep`).

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem (exit status 2).
    """
    path = Path(path)
    doc = load_document(path)
    if not isinstance(doc.data, dict):
        raise ScenarioError(f"{doc.mark(())}: (document): expected a mapping with a sweep key")
    try:
        spec = SweepFile.model_validate(doc.data).sweep
    except ValidationError as exc:
        raise ScenarioError(validation_messages(exc, doc)) from None
    base_path = (path.resolve().parent / spec.base).resolve()
    base_mark = doc.mark(("sweep", "base"))
    if not base_path.is_file():
        raise ScenarioError(
            f"{base_mark}: sweep.base: file {display_path(base_path)} not found, expected a "
            "scenario file (relative to the sweep file)"
        )
    try:
        base_doc, base = _load_base(base_path)
    except ScenarioError as exc:
        raise ScenarioError(
            [f"{base_mark}: sweep.base: the base scenario is invalid:", *exc.messages]
        ) from None
    base_data = resolved_dict(base.scenario)

    sections = [("grid", spec.grid), ("zip", spec.zip_)]
    problems = []
    locs: dict[str, Loc] = {}
    for section, entries in sections:
        for text in entries:
            loc = parse_field_path(text)
            locs[text] = loc
            if loc == ("name",):
                why = "the case id names each case, expected another field"
            else:
                why = _field_problem(base.scenario, base_data, loc)
            if why:
                problems.append(f"{doc.mark(('sweep', section, text))}: sweep.{section}: {why}")
    paths = [*spec.grid, *spec.zip_]
    for a in paths:
        for b in paths:
            if a != b and locs[b][: len(locs[a])] == locs[a]:
                problems.append(
                    f"{doc.mark(('sweep', 'zip' if b in spec.zip_ else 'grid', b))}: sweep: "
                    f"{b} lies inside {a}, expected fields that do not overlap"
                )
    if problems:
        raise ScenarioError(problems)

    # axes of the product: one per grid field, one for all zip fields together
    axes: list[list[list[tuple[str, Any, int]]]] = [
        [[(p, v, i)] for i, v in enumerate(values)] for p, values in spec.grid.items()
    ]
    if spec.zip_:
        n = len(next(iter(spec.zip_.values())))
        axes.append([[(p, vs[i], i) for p, vs in spec.zip_.items()] for i in range(n)])
    combos = [tuple(itertools.chain.from_iterable(c)) for c in itertools.product(*axes)]
    varied = tuple(p for p in paths if len((spec.grid | spec.zip_)[p]) > 1)
    ids = case_ids(combos, varied)
    inputs = {display_path(path): hashlib.sha256(path.read_bytes()).hexdigest()}
    inputs.update(base.input_hashes())
    return SweepPlan(
        spec=spec,
        path=path.resolve(),
        base=base_path,
        fields=tuple(paths),
        varied=varied,
        ids=tuple(ids),
        combos=tuple(combos),
        doc=doc,
        base_doc=base_doc,
        base_data=base_data,
        locs=locs,
        inputs=inputs,
    )


# -- running one case -------------------------------------------------------------------------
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


def _run_case(case: Case, out_dir: str | None) -> Outcome:
    """Run a case in this process; into ``out_dir`` or, without one, into memory."""
    from ocl_sim.run.pipeline import run_scenario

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
        result.summary["verdict"],
        None,
        time.perf_counter() - t0,
        files=files,
    )


def _write_files(folder: Path, files: dict[str, bytes]) -> None:
    from ocl_sim.results.atomic import atomic_folder

    with atomic_folder(folder) as work:
        for name, data in files.items():
            (work / Path(name).name).write_bytes(data)


def complete_result(folder: Path, key: str) -> bool:
    """Whether ``folder`` holds a complete ``ocl run`` result whose cache key is ``key``."""
    from ocl_sim.errors import OclError
    from ocl_sim.results.files import read_run_folder

    if not all((folder / name).is_file() for name in RESULT_FILES):
        return False
    try:
        run = read_run_folder(folder, series=False)
        resolved = (folder / "scenario.resolved.yaml").read_text(encoding="utf-8")
    except (OclError, OSError, ValueError):
        return False  # edited, of another run, or without manifest.json: run it again
    return cache_key(resolved, str(run.summary.get("ocl_sim_version"))) == key


# -- executors --------------------------------------------------------------------------------
def _local(cases: list[Case], out_dir: Path, jobs: int, done: Callable[[Outcome], None]) -> None:
    if jobs <= 1 or len(cases) <= 1:
        for case in cases:
            done(_run_case(case, str(out_dir)))
        return
    import concurrent.futures as cf
    import multiprocessing

    saved = {k: os.environ.get(k) for k in _WORKER_ENV}
    for k, v in _WORKER_ENV.items():
        os.environ.setdefault(k, v)
    from ocl_sim.batch.workers import die_with_parent

    # workers end with this process, even when it is killed (docs/sweeps.md)
    pool = cf.ProcessPoolExecutor(
        max_workers=min(jobs, len(cases)),
        mp_context=multiprocessing.get_context("spawn"),
        initializer=die_with_parent,
        initargs=(os.getpid(),),
    )
    try:
        futures = {pool.submit(_run_case, c, str(out_dir)): c for c in cases}
        for fut in cf.as_completed(futures):
            try:
                outcome = fut.result()
            except Exception as exc:  # noqa: BLE001 - a dead worker fails its case only
                outcome = Outcome(futures[fut].id, "error", 3, None, f"worker died: {exc!r}")
            done(outcome)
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
            client.submit(_run_case, c, None, key=f"ocl-case-{c.id}-{c.key[:16]}", pure=False)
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


def _execute(
    cases: list[Case],
    out_dir: Path,
    jobs: int,
    executor: str,
    address: str | None,
    done: Callable[[Outcome], None],
    dask_processes: bool = True,
) -> None:
    if executor == "local":
        if address:
            raise ScenarioError("--address is for --executor dask")
        _local(cases, out_dir, jobs, done)
    elif executor == "dask":
        _dask(cases, out_dir, jobs, address, done, processes=dask_processes)
    else:
        raise ScenarioError(f"--executor {executor!r}: expected one of {', '.join(EXECUTORS)}")


def default_jobs() -> int:
    """The number of cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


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
                f"({outcome.elapsed_s:.1f} s)  elapsed {_clock(elapsed)}, "
                f"ETA {_clock(eta) if left else '0:00:00'}\n"
            )
            self.stream.flush()


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


# -- the sweep --------------------------------------------------------------------------------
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


_PART = re.compile(r"^\..+\.(?P<pid>\d+)\.part$")
#: Temporary folders of earlier versions (``mkdtemp`` names, no writer in them): a sweep
#: removes them as it always did.
_UNNAMED_TEMP = re.compile(r"^\.(tmp|old)-.+-[A-Za-z0-9_]{8}$")


def _clean(root: Path) -> None:
    """Remove what a killed sweep left: the summary files, the hidden temporary folders and
    files of writers that are gone
    (:func:`ocl_sim.results.atomic.clean_stale`; never a live one's)."""
    from ocl_sim.results.atomic import _TEMP, _pid_alive, clean_stale

    for name in SWEEP_FILES:
        (root / name).unlink(missing_ok=True)
    clean_stale(root)
    for p in root.iterdir():
        if p.is_dir() and not _TEMP.match(p.name) and _UNNAMED_TEMP.match(p.name):
            shutil.rmtree(p, ignore_errors=True)
        elif (m := _PART.match(p.name)) and not _pid_alive(int(m["pid"])):
            p.unlink(missing_ok=True)


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.parent / f".{path.name}.{os.getpid()}.part"
    with tmp.open("w", encoding="utf-8", newline="") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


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
    from ocl_sim.results.atomic import check_output_folder

    root = Path(output_dir) / sweep.spec.name
    check_output_folder(Path(output_dir), [sweep.spec.name])  # before anything runs or is written
    root.mkdir(parents=True, exist_ok=True)
    _clean(root)
    outcomes: dict[str, Outcome] = {}
    todo = []
    for case in sweep.cases:
        if complete_result(root / case.id, case.key):
            outcomes[case.id] = Outcome(case.id, "cached")
        else:
            todo.append(case)
    where = (
        f"dask at {address}"
        if executor == "dask" and address
        else f"a dask LocalCluster of {min(jobs, len(todo))} workers"
        if executor == "dask"
        else f"{min(jobs, len(todo))} local processes"
        if min(jobs, len(todo)) > 1
        else "this process"
    )
    if progress:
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
        _execute(todo, root, jobs, executor, address, done, dask_processes)
    ordered = [outcomes[c.id] for c in sweep.cases]
    for o in ordered:
        if o.status == "cached":
            s = _read_summary(root / o.id)
            o.verdict = s.get("verdict") if s else None
            o.exit_code = 3 if o.verdict == "untrustworthy" else 1 if o.verdict == "fail" else 0
    rows, columns = summary_rows(sweep, root, ordered)
    _atomic_write(root / "summary.csv", _csv_text(rows, columns))
    _atomic_write(root / "index.html", render_index(sweep, rows, columns))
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
    _atomic_write(root / "sweep.json", json.dumps(manifest, indent=2, default=str) + "\n")
    return result


def _read_summary(folder: Path) -> dict | None:
    try:
        return json.loads((folder / "summary.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    if isinstance(value, (dict, list)):
        return json.dumps(value, separators=(",", ":"))
    return value


def summary_rows(
    sweep: Sweep, root: Path, outcomes: list[Outcome]
) -> tuple[list[dict[str, Any]], list[str]]:
    """The rows of ``summary.csv`` (plain values) and its columns."""
    rows = []
    n_pant = 0
    for case, o in zip(sweep.cases, outcomes, strict=True):
        row: dict[str, Any] = {"case": case.id}
        row.update({p: case.values[p] for p in sweep.fields})
        row["status"] = "error" if o.status == "error" else "ok"
        s = _read_summary(root / case.id) if o.status != "error" else None
        row["verdict"] = s["verdict"] if s else ""
        if s:
            row["checks_passed"] = sum(1 for c in s["checks"] if c["passed"])
            row["checks_total"] = len(s["checks"])
            for p in s["pantographs"]:
                for m in METRICS:
                    row[f"p{p['index']}.{m}"] = p.get(m)
            n_pant = max(n_pant, len(s["pantographs"]))
        row["error"] = o.error or ""
        html = root / case.id / "report.html"
        row["_report"] = f"{case.id}/{'report.html' if html.is_file() else 'report.txt'}"
        rows.append(row)
    columns = ["case", *sweep.fields, "status", "verdict", "checks_passed", "checks_total"]
    columns += [f"p{i}.{m}" for i in range(1, n_pant + 1) for m in METRICS]
    columns.append("error")
    return rows, columns


def _csv_text(rows: list[dict[str, Any]], columns: list[str]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for row in rows:
        w.writerow([_cell(row.get(c)) for c in columns])
    return buf.getvalue()


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def metric_plots(sweep: Sweep, rows: list[dict[str, Any]], columns: list[str]) -> list[dict]:
    """SVG plots of each chosen metric against the first numeric varied field.

    One line per pantograph and combination of the other varied fields; without a numeric
    varied field, against the case number.
    """
    from ocl_sim.report.plots import figure_svg, plt

    ok = [r for r in rows if r["status"] == "ok" and r["verdict"] != ""]
    if not ok:
        return []
    x_field = next((p for p in sweep.varied if all(_number(r[p]) for r in rows)), None)
    others = [p for p in sweep.varied if p != x_field]
    pants = sorted({int(c.split(".")[0][1:]) for c in columns if re.match(r"p\d+\.", c)})
    plots = []
    for metric in sweep.spec.plots:
        fig, ax = plt.subplots(figsize=(7.0, 3.4))
        groups: dict[tuple, list[dict]] = {}
        for r in ok:
            groups.setdefault(tuple(json.dumps(r[p]) for p in others), []).append(r)
        for g, members in groups.items():
            for i in pants:
                pts = [
                    (r[x_field] if x_field else rows.index(r) + 1, r.get(f"p{i}.{metric}"))
                    for r in members
                ]
                pts = sorted((x, y) for x, y in pts if _number(y) and math.isfinite(y))
                if not pts:
                    continue
                label = f"pantograph {i}" + "".join(
                    f", {p.split('.')[-1]}={v}" for p, v in zip(others, g, strict=True)
                )
                xs, ys = zip(*pts, strict=True)
                ax.plot(xs, ys, "o-", ms=4, lw=1.3, label=label)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.set_xlabel(x_field or "case")
        ax.set_ylabel(metric)
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(fontsize=7)
        plots.append({"metric": metric, "x": x_field or "case", "svg": figure_svg(fig)})
    return plots


def render_index(sweep: Sweep, rows: list[dict[str, Any]], columns: list[str]) -> str:
    """``index.html``: the summary table and the metric plots."""
    import datetime as dt

    from ocl_sim.report.templating import environment

    env = environment()

    def fmt(value: Any) -> str:
        if _number(value):
            return f"{value:.4g}" if isinstance(value, float) else str(value)
        return str(_cell(value))

    shown = [c for c in columns if c != "error"]
    return env.get_template("sweep_index.html").render(
        sweep=sweep.spec,
        base=display_path(sweep.base),
        n_cases=len(rows),
        n_errors=sum(1 for r in rows if r["status"] == "error"),
        columns=shown,
        rows=[
            {
                "case": r["case"],
                "report": r["_report"],
                "status": r["status"],
                "verdict": r["verdict"],
                "cells": [fmt(r.get(c)) for c in shown],
                "error": r["error"],
            }
            for r in rows
        ],
        plots=metric_plots(sweep, rows, columns),
        tool=f"ocl-sim {__version__}",
        date=dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
    )


# -- batches ----------------------------------------------------------------------------------
def _name_mark(path: Path) -> str:
    """Where ``name`` is written in a scenario file (``file:line:col``)."""
    try:
        return str(load_document(path).mark(("name",)))
    except Exception:  # noqa: BLE001 - only for the message: the file loaded a moment ago
        return f"{display_path(path)}:1:1"


def check_distinct_names(loaded: Iterable[LoadedScenario]) -> None:
    """Every scenario of one ``ocl run`` needs a name of its own (its results folder).

    Raises
    ------
    ScenarioError
        One line per scenario whose name an earlier one has, at its ``name`` (exit 2).
    """
    first: dict[str, LoadedScenario] = {}
    problems = []
    for item in loaded:
        name = item.scenario.name
        other = first.setdefault(name, item)
        if other is item:
            continue
        if Path(other.path).resolve() == Path(item.path).resolve():
            why = f"{display_path(item.path)} is given twice"
        else:
            why = f"{name!r} is also the name of {display_path(other.path)}"
        problems.append(
            f"{_name_mark(item.path)}: name: {why}, expected distinct names (one results "
            "folder each)"
        )
    if problems:
        raise ScenarioError(problems)


def batch_cases(loaded: Iterable[LoadedScenario]) -> list[Case]:
    """One case per scenario, named by the scenario (``ocl run DIR/ --jobs N``).

    Raises
    ------
    ScenarioError
        If two scenarios share a name (they would share a results folder).
    """
    loaded = list(loaded)
    check_distinct_names(loaded)
    return [Case(i.scenario.name, i.scenario, {}, i.input_hashes()) for i in loaded]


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
    from ocl_sim.results.atomic import check_output_folder, clean_stale

    cases = batch_cases(loaded)
    check_output_folder(Path(output_dir), [c.id for c in cases])  # before anything runs
    clean_stale(Path(output_dir))
    outcomes: dict[str, Outcome] = {}

    def record(o: Outcome) -> None:
        outcomes[o.id] = o
        if done is not None:
            done(o)

    _execute(cases, Path(output_dir), jobs or default_jobs(), executor, address, record)
    return [outcomes[c.id] for c in cases]


def describe_case(case: Case, varied: Iterable[str]) -> str:
    """One line: id, the values of the varied fields, cache key (``--dry-run``)."""
    return (
        f"{case.id}  "
        + "  ".join(f"{p}={json.dumps(case.values[p])}" for p in varied)
        + f"  key {case.key[:12]}"
    )


def describe_cases(sweep: Sweep) -> list[str]:
    """:func:`describe_case` of every case."""
    return [describe_case(c, sweep.varied) for c in sweep.cases]


# -- command-line entry points (called by ocl_sim.cli) ----------------------------------------
def scenario_files(paths: Iterable[Path]) -> list[Path]:
    """The scenario files named, folders searched for ``*.yaml`` scenarios (components and
    sweep files, which declare their kind in their schema comment, are left out)."""
    from ocl_sim.spec.kinds import kind_of_file

    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            found = sorted(p for p in path.rglob("*.y*ml") if p.suffix in {".yaml", ".yml"})
            files.extend(p for p in found if kind_of_file(p) == "scenario")
        else:
            files.append(path)
    return files


def batch_command(
    paths: list[Path],
    output: Path,
    jobs: int | None,
    executor: str,
    address: str | None,
    quiet: bool,
    echo: Callable[..., Any],
) -> int:
    """``ocl run DIR/ --jobs N``: validate every scenario first, run them in parallel, print one
    line per scenario as it ends; return the highest exit status of a scenario.

    Raises
    ------
    OclError
        Bad input: no scenario found, an invalid scenario, two scenarios of one name.
    """
    from ocl_sim.assess.inputs import load_scenario

    files = scenario_files(paths)
    if not files:
        raise ScenarioError(f"{' '.join(map(str, paths))}: no scenario files found")
    from ocl_sim.results.atomic import check_output_folder

    loaded = [load_scenario(f) for f in files]
    check_distinct_names(loaded)
    check_output_folder(Path(output), [i.scenario.name for i in loaded])
    jobs = jobs or default_jobs()
    if not quiet:
        echo(f"{len(loaded)} scenarios on {executor} ({jobs} jobs)", err=True)
    start = time.perf_counter()
    count = [0]

    def done(o: Outcome) -> None:
        count[0] += 1
        folder = Path(output) / o.id
        if o.status == "error":
            echo(f"{o.id}: ERROR (exit {o.exit_code}) {o.error}")
        else:
            from ocl_sim.run.pipeline import check_counts

            s = _read_summary(folder) or {"checks": []}
            failed = [c for c in s["checks"] if not c["passed"]]
            n = check_counts(s["checks"])
            strict = n["checks_passed_strict"]
            both = (
                f" at printed precision, {strict}/{n['checks_total']} strictly"
                if strict != n["checks_passed"]
                else ""
            )
            echo(
                f"{o.id}: {o.verdict} ({n['checks_passed']}/{n['checks_total']} "
                f"checks passed{both})  -> {folder}"
            )
            for c in failed:
                echo(
                    f"  FAIL {c['quantity']} pantograph {c['pantograph']}: {c['value']:.2f} "
                    f"not in [{c['lower']:g}, {c['upper']:g}] ({c['clause']})"
                )
        if not quiet:
            el = time.perf_counter() - start
            left = len(loaded) - count[0]
            echo(
                f"[{count[0]}/{len(loaded)}] elapsed {_clock(el)}, "
                f"ETA {_clock(el / count[0] * left)}",
                err=True,
            )

    outcomes = run_batch(loaded, output, jobs, executor, address, done)
    return max((o.exit_code for o in outcomes), default=0)


def sweep_command(
    file: Path,
    output: Path,
    jobs: int | None,
    executor: str,
    address: str | None,
    quiet: bool,
    dry_run: bool,
    echo: Callable[..., Any],
) -> int:
    """``ocl sweep``: load and validate, run (or only list the cases), report; return the exit
    status (the highest of the cases: 0 pass/none, 1 a check failed, 2 model, 3 solver)."""
    if dry_run:
        return _dry_run(file, echo)
    sweep = load_sweep(file)
    result = run_sweep(sweep, output, jobs, executor, address, progress=not quiet)
    n_err = sum(1 for o in result.outcomes if o.status == "error")
    n_cached = sum(1 for o in result.outcomes if o.status == "cached")
    verdicts = [o.verdict for o in result.outcomes if o.status != "error"]
    echo(
        f"{sweep.spec.name}: {len(result.outcomes)} cases, {verdicts.count('pass')} pass, "
        f"{verdicts.count('fail')} fail, {verdicts.count('untrustworthy')} untrustworthy, "
        f"{verdicts.count('none')} without checks, "
        f"{n_err} failed to run, {n_cached} from cache ({result.elapsed_s:.1f} s)"
        f"  -> {result.folder}"
    )
    for o in result.outcomes:
        if o.status == "error":
            first = (o.error or "").splitlines()[0] if o.error else ""
            echo(f"  ERROR {o.id} (exit {o.exit_code}): {first}")
    echo(f"wrote {result.folder / 'summary.csv'} and index.html")
    return result.exit_code


def _dry_run(file: Path, echo: Callable[..., Any]) -> int:
    """``ocl sweep --dry-run``: the number of cases at once, then each case as it is validated
    (a case's cache key takes milliseconds: a large sweep lists for minutes, from the start);
    the problems of invalid cases at the end (exit status 2). A reader that stops reading
    (``| head``) ends the listing (exit status 141, as a shell reports SIGPIPE)."""
    plan = plan_sweep(file)
    errors: list[str] = []
    try:
        echo(f"{plan.spec.name}: {plan.n_cases} cases (base {display_path(plan.base)})")
        for case, problems in plan.iter_cases():
            if case is not None:
                echo(f"  {describe_case(case, plan.varied)}")
            elif _add_problems(errors, problems):
                break
        sys.stdout.flush()
    except BrokenPipeError:
        # nobody reads any more: point stdout at /dev/null so that the exit does not fail
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        return 141
    if errors:
        raise ScenarioError(errors)
    return 0
