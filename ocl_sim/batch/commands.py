"""The work of ``ocl run`` and ``ocl sweep`` (:mod:`ocl_sim.cli` parses, calls these, exits).

Each command takes an ``echo(text, err=False)`` to print with, returns the exit status (0 every
check passed or none, 1 a check failed, 2 bad input or a model error, 3 a solver failure or
untrustworthy results) and raises :class:`~ocl_sim.errors.OclError` for bad input, which the
command line prints and exits with.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ocl_sim.assess.checks import shown_decimals
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.batch.cases import check_distinct_names, describe_case, yaml_files
from ocl_sim.batch.convergence import (
    check_convergence,
    convergence_table_text,
    write_convergence,
)
from ocl_sim.batch.executors import Outcome, clock, default_jobs
from ocl_sim.batch.plan import add_problems, load_sweep, plan_sweep
from ocl_sim.batch.sweep import run_batch, run_sweep
from ocl_sim.errors import ScenarioError
from ocl_sim.report.run import limits_text
from ocl_sim.report.text import number_text
from ocl_sim.results.atomic import check_output_folder
from ocl_sim.results.contract import Check, Summary
from ocl_sim.results.locks import clean_stale
from ocl_sim.run.run import run_scenario
from ocl_sim.spec.locations import display_path

__all__ = ["batch_command", "run_command", "sweep_command"]

Echo = Callable[..., Any]


def _failed_lines(checks: list[Check]) -> list[str]:
    """A ``FAIL`` line for each check that failed, its limits as the report prints them."""
    return [
        f"  FAIL {c.quantity} pantograph {c.pantograph}: {number_text(c.value, '.2f')}, "
        f"expected {limits_text(c)} ({c.clause})"
        for c in checks
        if not c.passed
    ]


# -- ocl run ----------------------------------------------------------------------------------
def run_command(
    paths: list[Path],
    output: Path,
    quiet: bool,
    jobs: int | None,
    executor: str,
    address: str | None,
    convergence: bool,
    echo: Echo,
) -> int:
    """``ocl run``: the scenario files one after the other in this process or, with a folder,
    ``--jobs``, ``--executor`` or ``--address``, a batch (:func:`batch_command`). Every
    scenario is loaded and validated, the names checked to be distinct and ``output`` to be a
    folder this process can write, before the first one runs. Returns the highest exit status
    of the runs."""
    if jobs is not None or executor != "local" or address or any(p.is_dir() for p in paths):
        if convergence:
            raise ScenarioError(
                "--check-convergence runs scenario files one after the other: not with a "
                "folder, --jobs, --executor or --address"
            )
        return batch_command(paths, output, jobs, executor, address, quiet, echo)
    loaded = [load_scenario(path) for path in paths]
    check_distinct_names(loaded)  # before the first run: one results folder each,
    check_output_folder(output, [item.scenario.name for item in loaded])  # and one to go in
    clean_stale(output)  # the hidden folders that killed runs left (never a live writer's)
    codes = []
    for item in loaded:
        result = run_scenario(item, output, progress=not quiet)
        codes.append(result.exit_code)
        for line in _run_lines(result.summary, result.folder):
            echo(line)
        if convergence:
            conv = check_convergence(
                item.scenario, result.summary.pantographs, result.forces_N, progress=not quiet
            )
            echo(convergence_table_text(conv), nl=False)
            echo(f"  wrote {write_convergence(conv, result.folder)}")
    return max(codes, default=0)


def _run_lines(summary: Summary, folder: Path) -> list[str]:
    """What ``ocl run`` prints of a finished run: verdict and counts, then a line for each
    failed check, each check passed only at the printed precision, advisory and reason the
    results are untrustworthy."""
    s = summary
    n, n_pass, n_strict = s.checks_total, s.checks_passed, s.checks_passed_strict
    both = (
        f"{n_pass}/{n} checks passed at printed precision, {n_strict}/{n} strictly; "
        f"strict verdict: {s.verdict_strict}"
        if n_strict != n_pass
        else f"{n_pass}/{n} checks passed"
    )
    lines = [f"{s.scenario}: {s.verdict} ({both})  -> {folder}"]
    lines += _failed_lines(s.checks)
    for c in s.checks:
        if c.passed and not c.passed_strict:
            lines.append(
                f"  ROUNDED {c.quantity} pantograph {c.pantograph}: "
                f"{number_text(c.value, '.2f')} shows as "
                f"{number_text(c.shown, f'.{shown_decimals(c)}f')}, within "
                f"[{number_text(c.lower, 'g')}, {number_text(c.upper, 'g')}] only at the "
                f"precision the table prints ({c.clause})"
            )
    lines += [f"  note: {note}" for note in s.run.advisories]
    lines += [f"  UNTRUSTWORTHY {why}" for why in s.untrustworthy_reasons]
    return lines


def batch_command(
    paths: list[Path],
    output: Path,
    jobs: int | None,
    executor: str,
    address: str | None,
    quiet: bool,
    echo: Echo,
) -> int:
    """``ocl run DIR/ --jobs N``: validate every scenario first, run them in parallel, print one
    line per scenario as it ends; return the highest exit status of a scenario.

    Raises
    ------
    OclError
        Bad input: no scenario found, an invalid scenario, two scenarios of one name.
    """
    files = yaml_files(paths, kind="scenario")
    if not files:
        raise ScenarioError(f"{' '.join(map(str, paths))}: no scenario files found")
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
            s = o.summary
            total, passed, strict = (
                (s.checks_total, s.checks_passed, s.checks_passed_strict) if s else (0, 0, 0)
            )
            both = f" at printed precision, {strict}/{total} strictly" if strict != passed else ""
            echo(f"{o.id}: {o.verdict} ({passed}/{total} checks passed{both})  -> {folder}")
            for line in _failed_lines(s.checks if s else []):
                echo(line)
        if not quiet:
            el = time.perf_counter() - start
            eta = el / count[0] * (len(loaded) - count[0])
            echo(f"[{count[0]}/{len(loaded)}] elapsed {clock(el)}, ETA {clock(eta)}", err=True)

    outcomes = run_batch(loaded, output, jobs, executor, address, done)
    return max((o.exit_code for o in outcomes), default=0)


# -- ocl sweep --------------------------------------------------------------------------------
def sweep_command(
    file: Path,
    output: Path,
    jobs: int | None,
    executor: str,
    address: str | None,
    quiet: bool,
    dry_run: bool,
    echo: Echo,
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


def _dry_run(file: Path, echo: Echo) -> int:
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
            elif add_problems(errors, problems):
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
