"""Reading a run folder back: its files verified to belong together and be unchanged.

A run folder (docs/results.md) holds the resolved scenario, ``summary.json``, ``timeseries.h5``
and the ``manifest.json`` of their SHA-256 (:mod:`ocl_sim.results.manifest`).
:func:`read_run_folder` checks them all and loads the scenario, so it lives with the run, above
the stages whose checks it uses (the scenario loader of :mod:`ocl_sim.assess.inputs`, the
``input_sha256`` of :mod:`ocl_sim.spec.files`).
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ScenarioError
from ocl_sim.results.contract import Summary
from ocl_sim.results.manifest import (
    BOUND_FILES,
    MANIFEST_NAME,
    file_sha256,
    manifest_problem,
    sha256_bytes,
)
from ocl_sim.results.timeseries import TimeSeries, read_timeseries
from ocl_sim.spec.files import LoadedScenario, input_sha256

__all__ = ["RunFolder", "read_run_folder"]


@dataclass(eq=False)
class RunFolder:
    """The verified files of a run folder (:func:`read_run_folder`)."""

    folder: Path
    loaded: LoadedScenario
    """The scenario of ``scenario.resolved.yaml``."""
    summary: Summary
    series: TimeSeries | None
    """``None`` when read with ``series=False``."""
    manifest: dict[str, Any]


def read_run_folder(folder: Path, series: bool = True) -> RunFolder:
    """Read a run folder and verify that its files belong together and are unchanged.

    In order: the bound files are present; ``manifest.json`` is there and sound; every file
    it lists has the SHA-256 it records (``report.txt`` where present); ``summary.json`` is a
    :class:`~ocl_sim.results.contract.Summary` (docs/results.md: no key unknown, missing or of
    the wrong type; counts and verdicts that follow from the checks); the resolved scenario
    loads and is the one ``summary.json`` was computed from (``input_sha256``); and the time
    series reads and has the summary's pantographs. ``summary.json`` and ``timeseries.h5``
    are parsed from the very bytes whose hash was checked.

    Parameters
    ----------
    folder
        A folder written by ``ocl run``.
    series
        Also read the time series (else ``RunFolder.series`` is ``None``; its hash is checked
        all the same).

    Raises
    ------
    ScenarioError
        One located line per problem, ``<file>: what is wrong, expected what`` (exit 2).
        Folders written before manifests existed are refused (re-run the scenario).
    """
    folder = Path(folder)
    rerun = f"run the scenario again (ocl run {folder / 'scenario.resolved.yaml'})"
    if not folder.is_dir():
        raise ScenarioError(f"{folder}: not a folder; expected a run folder written by ocl run")
    missing = [name for name in BOUND_FILES if not (folder / name).is_file()]
    if missing:
        raise ScenarioError(
            f"{folder}: not a run folder: {', '.join(missing)} missing; "
            "expected the folder that ocl run wrote (results/<scenario name>/)"
        )
    mpath = folder / MANIFEST_NAME
    if not mpath.is_file():
        raise ScenarioError(
            f"{mpath}: missing, expected the manifest that ocl run writes with the SHA-256 of "
            f"{', '.join(BOUND_FILES)}; without it the files cannot be verified (a folder of "
            f"an older version, or the manifest was removed): {rerun}"
        )
    try:
        manifest = json.loads(mpath.read_bytes().decode("utf-8"))
    except (OSError, ValueError, RecursionError) as exc:
        raise ScenarioError(f"{mpath}: not valid JSON ({exc}), expected the manifest") from None
    problem = manifest_problem(manifest)
    if problem:
        raise ScenarioError(f"{mpath}: {problem}")
    data: dict[str, bytes] = {}
    lines = []
    parsed = ("summary.json", "timeseries.h5") if series else ("summary.json",)
    for name, expected in manifest["files"].items():
        path = folder / name
        if name not in BOUND_FILES and not path.is_file():
            continue  # report.txt may be deleted; its content is all in summary.json
        try:
            if name in parsed:  # parsed below from these bytes, not read again
                data[name] = path.read_bytes()
                actual = sha256_bytes(data[name])
            else:
                actual = file_sha256(path)
        except OSError as exc:
            raise ScenarioError(f"{path}: cannot be read ({exc.strerror or exc})") from None
        if actual != expected:
            lines.append(
                f"{path}: SHA-256 {actual[:12]}… does not match manifest.json, expected "
                f"{expected[:12]}… (edited after the run, or the file of another run); {rerun}"
            )
    if lines:
        raise ScenarioError(lines)
    spath = folder / "summary.json"
    try:
        parsed_summary = json.loads(data["summary.json"].decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{spath}: not UTF-8 ({exc.reason} at byte {exc.start})") from None
    except (ValueError, RecursionError) as exc:
        raise ScenarioError(
            f"{spath}: not valid JSON ({exc}), expected the summary.json that ocl run writes"
        ) from None
    problems = Summary.problems(parsed_summary)
    if problems:
        shown = problems[:10] + (
            [f"... and {len(problems) - 10} more"] if len(problems) > 10 else []
        )
        raise ScenarioError([f"{spath}: {p}" for p in shown])
    summary = Summary.model_validate(parsed_summary)
    ypath = folder / "scenario.resolved.yaml"
    loaded = load_scenario(ypath)
    actual = input_sha256(loaded.scenario)
    if summary.input_sha256 != actual:
        raise ScenarioError(
            f"{ypath}: does not match summary.json (input_sha256 {summary.input_sha256[:12]}…, "
            f"the file gives {actual[:12]}…); expected the files of one run: {rerun}"
        )
    n_p = len(summary.pantographs)
    if len(loaded.scenario.operation.train) != n_p:
        raise ScenarioError(
            f"{spath}: pantographs: has {n_p} entries, expected "
            f"{len(loaded.scenario.operation.train)} (the train of scenario.resolved.yaml)"
        )
    ts = None
    if series:
        tpath = folder / "timeseries.h5"
        try:
            ts = read_timeseries(io.BytesIO(data["timeseries.h5"]))
        except (OSError, KeyError, ValueError, TypeError, IndexError) as exc:
            raise ScenarioError(
                f"{tpath}: cannot be read ({exc}), expected the HDF5 file"
            ) from None
        n_t = ts.time_s.size
        shapes = [ts.contact_x_m, ts.contact_force_N, ts.contact_point_height_m]
        if ts.n_pantographs != n_p:
            raise ScenarioError(
                f"{tpath}: holds {ts.n_pantographs} pantographs, expected {n_p} (summary.json)"
            )
        if n_t < 2 or any(a.shape != (n_p, n_t) for a in shapes):
            raise ScenarioError(
                f"{tpath}: the series of the pantographs are not of one length {n_t}, expected "
                "one sample per time step for each"
            )
        name = ts.attributes.get("scenario")
        if name is not None and name != summary.scenario:
            raise ScenarioError(
                f"{tpath}: is of scenario {name!r}, expected {summary.scenario!r} (summary.json)"
            )
    return RunFolder(folder, loaded, summary, ts, manifest)
