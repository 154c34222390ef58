"""Results of a run: time histories (``timeseries.h5``) and the clause-9 summary (``summary.json``).

The formats are documented in ``docs/results.md``. Time histories are kept as HDF5 (one open,
self-describing binary format that numpy/h5py, MATLAB, Octave, Julia, R and HDFView read);
every dataset carries its unit in its name and in an ``unit`` attribute. ``summary.json`` is
plain JSON with the keys of :data:`SUMMARY_KEYS`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "BOUND_FILES",
    "MANIFEST_FILES",
    "MANIFEST_FORMAT_VERSION",
    "MANIFEST_NAME",
    "PANTOGRAPH_KEYS",
    "SUMMARY_KEYS",
    "TIMESERIES_FORMAT_VERSION",
    "RunFolder",
    "TimeSeries",
    "file_sha256",
    "read_run_folder",
    "read_summary",
    "read_timeseries",
    "summary_problems",
    "write_manifest",
    "write_summary",
    "write_timeseries",
]

#: Version of the ``timeseries.h5`` layout (attribute ``format_version`` of the root).
TIMESERIES_FORMAT_VERSION = 1

#: Top-level keys of ``summary.json`` (issue 4, item 5).
SUMMARY_KEYS = (
    "scenario",
    "ocl_sim_version",
    "input_sha256",
    "speed_kmh",
    "filter",
    "analysis_section_m",
    "solver",
    "pantographs",
    "checks",
    "verdict",
)
#: Keys of each entry of ``summary["pantographs"]``.
PANTOGRAPH_KEYS = (
    "index",
    "mean_N",
    "std_N",
    "std_0_5_N",
    "std_5_20_N",
    "std_0_20_N",
    "max_N",
    "min_N",
    "stat_max_N",
    "stat_min_N",
    "skewness",
    "excess_kurtosis",
    "contact_loss_pct",
    "contact_loss_unfiltered_pct",
    "contact_point_range_mm",
    "max_uplift_support_mm",
    "uplift_at_supports",
)

FloatArray = NDArray[np.float64]


@dataclass(eq=False)
class TimeSeries:
    """Time histories of a run (EN 50318:2018, 9.1–9.4), unfiltered, at every time step.

    Shapes: ``n_t`` samples, ``n_p`` pantographs (leading first), ``n_w`` contact wires,
    ``n_s`` support points, ``n_r`` probes. Heights are absolute (the model's vertical axis:
    0 at the nominal contact-wire height at the support for Annex A); displacements are relative
    to the static equilibrium without pantographs, upwards positive.

    Attributes
    ----------
    time_s
        Sample times [s], shape ``(n_t,)``.
    pantograph_names
        Label of each pantograph.
    contact_x_m
        Chainage of each pantograph's contact point [m], ``(n_p, n_t)``.
    contact_force_N
        Total contact force of each pantograph [N], ``(n_p, n_t)``.
    contact_force_wire_N
        Contact force on each contact wire [N], ``(n_p, n_w, n_t)`` (0 where a wire is absent).
    contact_wire_names
        Name of each contact wire.
    contact_point_height_m
        Height of the contact point [m], ``(n_p, n_t)``: the force-weighted height of the
        contact wires in contact (the head height while contact is lost).
    head_height_m
        Height of the pantograph head (contact strip) [m], ``(n_p, n_t)``.
    pantograph_displacement_m
        Per pantograph, displacement of every mass from its static working position [m],
        ``(n_stages, n_t)``, head first.
    support_names, support_x_m, support_displacement_m
        Contact-wire displacement at every support [m], ``(n_s, n_t)``.
    probe_names, probe_x_m, probe_displacement_m
        Contact-wire displacement at the probes of ``analysis.probes`` [m], ``(n_r, n_t)``.
    attributes
        Free-form metadata (scenario, solver, start positions, ...).
    """

    time_s: FloatArray
    pantograph_names: tuple[str, ...]
    contact_x_m: FloatArray
    contact_force_N: FloatArray
    contact_force_wire_N: FloatArray
    contact_wire_names: tuple[str, ...]
    contact_point_height_m: FloatArray
    head_height_m: FloatArray
    pantograph_displacement_m: tuple[FloatArray, ...]
    support_names: tuple[str, ...]
    support_x_m: FloatArray
    support_displacement_m: FloatArray
    probe_names: tuple[str, ...]
    probe_x_m: FloatArray
    probe_displacement_m: FloatArray
    attributes: dict[str, Any] = field(default_factory=dict)

    @property
    def dt_s(self) -> float:
        """Sampling interval [s]."""
        return float(self.time_s[1] - self.time_s[0]) if self.time_s.size > 1 else 0.0

    @property
    def n_pantographs(self) -> int:
        """Number of pantographs."""
        return len(self.pantograph_names)


def _strings(values) -> NDArray:
    return np.array([str(v).encode("utf-8") for v in values], dtype="S")


def _decode(values) -> tuple[str, ...]:
    return tuple(v.decode("utf-8") if isinstance(v, bytes) else str(v) for v in values)


def _attr_value(v: Any) -> Any:
    if isinstance(v, dict | list | tuple) or v is None:
        return json.dumps(v)
    return v


def write_timeseries(series: TimeSeries, path: Path) -> Path:
    """Write the time histories as HDF5 (layout in ``docs/results.md``).

    Parameters
    ----------
    series
        The time histories.
    path
        Target file (``timeseries.h5``).

    Returns
    -------
    Path
    """
    import h5py

    path = Path(path)
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "ocl-sim timeseries"
        f.attrs["format_version"] = TIMESERIES_FORMAT_VERSION
        for k, v in series.attributes.items():
            f.attrs[k] = _attr_value(v)

        def put(group, name, data, unit):
            ds = group.create_dataset(name, data=np.asarray(data), compression="gzip", shuffle=True)
            ds.attrs["unit"] = unit
            return ds

        put(f, "time_s", series.time_s, "s")
        f.create_dataset("contact_wire_names", data=_strings(series.contact_wire_names))
        g = f.create_group("pantographs")
        for i, name in enumerate(series.pantograph_names):
            p = g.create_group(str(i + 1))
            p.attrs["name"] = name
            p.attrs["index"] = i + 1
            put(p, "contact_x_m", series.contact_x_m[i], "m")
            put(p, "contact_force_N", series.contact_force_N[i], "N")
            put(p, "contact_force_wire_N", series.contact_force_wire_N[i], "N")
            put(p, "contact_point_height_m", series.contact_point_height_m[i], "m")
            put(p, "head_height_m", series.head_height_m[i], "m")
            put(p, "displacement_m", series.pantograph_displacement_m[i], "m")
        s = f.create_group("supports")
        s.create_dataset("names", data=_strings(series.support_names))
        put(s, "x_m", series.support_x_m, "m")
        put(s, "displacement_m", series.support_displacement_m.reshape(-1, series.time_s.size), "m")
        r = f.create_group("probes")
        r.create_dataset("names", data=_strings(series.probe_names))
        put(r, "x_m", series.probe_x_m, "m")
        put(r, "displacement_m", series.probe_displacement_m.reshape(-1, series.time_s.size), "m")
    return path


def read_timeseries(path: Path | BinaryIO) -> TimeSeries:
    """Read a ``timeseries.h5`` written by :func:`write_timeseries`.

    ``path``: the file, or an open binary file object holding its bytes (as
    :func:`read_run_folder` does, to parse exactly the bytes whose hash it checked).
    """
    import h5py

    with h5py.File(path if hasattr(path, "read") else Path(path), "r") as f:
        if int(f.attrs.get("format_version", 0)) != TIMESERIES_FORMAT_VERSION:
            where = "" if hasattr(path, "read") else f"{path}: "
            raise ValueError(f"{where}not an ocl-sim timeseries file of version 1")
        keys = sorted(f["pantographs"].keys(), key=int)
        ps = [f["pantographs"][k] for k in keys]
        attrs = {}
        for k, v in f.attrs.items():
            if k in ("format", "format_version"):
                continue
            if isinstance(v, str):
                try:
                    v = json.loads(v)
                except ValueError:
                    pass
            attrs[k] = v.item() if isinstance(v, np.generic) else v
        return TimeSeries(
            time_s=f["time_s"][()],
            pantograph_names=tuple(str(p.attrs["name"]) for p in ps),
            contact_x_m=np.array([p["contact_x_m"][()] for p in ps]),
            contact_force_N=np.array([p["contact_force_N"][()] for p in ps]),
            contact_force_wire_N=np.array([p["contact_force_wire_N"][()] for p in ps]),
            contact_wire_names=_decode(f["contact_wire_names"][()]),
            contact_point_height_m=np.array([p["contact_point_height_m"][()] for p in ps]),
            head_height_m=np.array([p["head_height_m"][()] for p in ps]),
            pantograph_displacement_m=tuple(p["displacement_m"][()] for p in ps),
            support_names=_decode(f["supports/names"][()]),
            support_x_m=f["supports/x_m"][()],
            support_displacement_m=f["supports/displacement_m"][()],
            probe_names=_decode(f["probes/names"][()]),
            probe_x_m=f["probes/x_m"][()],
            probe_displacement_m=f["probes/displacement_m"][()],
            attributes=attrs,
        )


def _json_default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"{type(o).__name__} is not JSON serialisable")


def _finite(o: Any) -> Any:
    """Replace non-finite floats by ``None`` (JSON has no NaN)."""
    if isinstance(o, float | np.floating):
        return float(o) if np.isfinite(o) else None
    if isinstance(o, dict):
        return {k: _finite(v) for k, v in o.items()}
    if isinstance(o, list | tuple):
        return [_finite(v) for v in o]
    return o


def write_summary(summary: dict[str, Any], path: Path) -> Path:
    """Write ``summary.json`` (keys :data:`SUMMARY_KEYS`; NaN written as ``null``).

    Raises
    ------
    ValueError
        If a required key is missing.
    """
    missing = [k for k in SUMMARY_KEYS if k not in summary]
    if missing:
        raise ValueError(f"summary lacks {missing}")
    for p in summary["pantographs"]:
        lacking = [k for k in PANTOGRAPH_KEYS if k not in p]
        if lacking:
            raise ValueError(f"summary pantograph {p.get('index')} lacks {lacking}")
    path = Path(path)
    text = json.dumps(_finite(summary), indent=2, default=_json_default, allow_nan=False)
    path.write_text(text + "\n", encoding="utf-8")
    return path


def read_summary(path: Path) -> dict[str, Any]:
    """Read a ``summary.json``."""
    return json.loads(Path(path).read_text(encoding="utf-8"))


# -- integrity of a run folder (issue 13, item 3; docs/results.md "manifest.json") -------------
#: The manifest of a run folder: the SHA-256 of every file it binds, written last.
MANIFEST_NAME = "manifest.json"
#: ``format`` of ``manifest.json``.
MANIFEST_FORMAT = "ocl-sim run manifest"
#: Version of the ``manifest.json`` layout.
MANIFEST_FORMAT_VERSION = 1
#: The files a report is made of: every one must be present and match the manifest.
BOUND_FILES = ("scenario.resolved.yaml", "summary.json", "timeseries.h5")
#: Every file the manifest lists: the bound files and ``report.txt`` (checked where present).
#: ``report.html`` is not listed: ``ocl report`` replaces it; ``convergence.json`` is added later.
MANIFEST_FILES = (*BOUND_FILES, "report.txt")

_HEX = frozenset("0123456789abcdef")


def _sha256_bytes(data: bytes) -> str:
    import hashlib

    return hashlib.sha256(data).hexdigest()


def file_sha256(path: Path) -> str:
    """SHA-256 of a file's bytes (hex)."""
    import hashlib

    h = hashlib.sha256()
    with Path(path).open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def write_manifest(folder: Path) -> Path:
    """Write ``folder/manifest.json``: the SHA-256 of each of :data:`MANIFEST_FILES` there.

    Called by the run as the last write into its temporary folder, so the manifest appears
    with the files it lists, in the folder's one rename.

    Raises
    ------
    ValueError
        If one of :data:`BOUND_FILES` is not in ``folder``.
    """
    from ocl_sim import __version__

    folder = Path(folder)
    missing = [n for n in BOUND_FILES if not (folder / n).is_file()]
    if missing:
        raise ValueError(f"{folder}: cannot write the manifest, {', '.join(missing)} missing")
    manifest = {
        "format": MANIFEST_FORMAT,
        "format_version": MANIFEST_FORMAT_VERSION,
        "ocl_sim_version": __version__,
        "algorithm": "sha256",
        "files": {n: file_sha256(folder / n) for n in MANIFEST_FILES if (folder / n).is_file()},
    }
    path = folder / MANIFEST_NAME
    path.write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    return path


# The structure of summary.json that ``ocl report`` needs. A spec is a type name, a dict of
# {key: spec} (a key ending in "?" is optional), ("list", spec), ("list2", spec) (exactly two),
# ("map", spec) (str keys) or ("enum", values).
_NUM = "number"  # int or float, never bool
_NUM_OR_NULL = "number|null"  # non-finite numbers are written as null
_CHECK_SPEC = {
    "quantity": "str",
    "pantograph": "int",
    "value": _NUM_OR_NULL,
    "shown?": _NUM_OR_NULL,
    "lower": _NUM_OR_NULL,
    "upper": _NUM_OR_NULL,
    "passed": "bool",
    "passed_strict?": "bool",
    "clause": "str",
}
_PANTOGRAPH_SPEC: dict[str, Any] = {
    "index": "int",
    "name?": "str",
    **{k: _NUM_OR_NULL for k in PANTOGRAPH_KEYS if k not in ("index", "uplift_at_supports")},
    "uplift_at_supports": (
        "list",
        {"support": "str", "x_m": _NUM, "uplift_mm": _NUM_OR_NULL},
    ),
    "histogram?": {"edges_N": ("list", _NUM), "counts": ("list", _NUM)},
}
_SUMMARY_SPEC: dict[str, Any] = {
    "scenario": "str",
    "ocl_sim_version": "str",
    "input_sha256": "sha256",
    "input_files": ("map", "str"),
    "speed_kmh": _NUM,
    "filter": {
        "kind": "str",
        "order": "int",
        "cutoff_Hz": _NUM,
        "design_cutoff_Hz": _NUM,
        "zero_phase": "bool",
        "effective_order": "int",
        "note": "str",
    },
    "analysis_section_m": ("list2", _NUM),
    "solver": {
        "element_length_m": _NUM,
        "time_step_s": _NUM,
        "integrator": "str",
        "contact_stiffness_N_m": _NUM,
        "hht_alpha": _NUM,
        "rayleigh_on": "str",
    },
    "run?": {
        "leading_x0_m": _NUM_OR_NULL,
        "run_in_m": ("list", _NUM_OR_NULL),
        "duration_s": _NUM_OR_NULL,
        "passes": "int",
        "uplift_force_N?": ("list", _NUM_OR_NULL),
        "advisories?": ("list", "str"),
    },
    "equilibrium?": {
        "droppers": "int",
        "slack_at_rest": (
            "list",
            {"tension_length": "str", "span": "int", "x_m": _NUM, "gap_mm": _NUM},
        ),
    },
    "pantographs": ("list", _PANTOGRAPH_SPEC),
    "checks": ("list", _CHECK_SPEC),
    "checks_total?": "int",
    "checks_passed?": "int",
    "checks_passed_strict?": "int",
    "verdict": "str",
    "verdict_strict?": "str",
    "trustworthy?": "bool",
    "untrustworthy_reasons?": ("list", "str"),
}


def _type_name(v: Any) -> str:
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, int | float):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, dict):
        return "an object"
    return type(v).__name__  # pragma: no cover - JSON has no other types


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


_SCALARS: dict[str, tuple[str, Any]] = {
    "str": ("a string", lambda v: isinstance(v, str)),
    "int": ("an integer", lambda v: isinstance(v, int) and not isinstance(v, bool)),
    "bool": ("true or false", lambda v: isinstance(v, bool)),
    _NUM: ("a number", _is_number),
    _NUM_OR_NULL: ("a number or null", lambda v: v is None or _is_number(v)),
    "sha256": (
        "64 lower-case hex digits (a SHA-256)",
        lambda v: isinstance(v, str) and len(v) == 64 and set(v) <= _HEX,
    ),
}


def _check(value: Any, spec: Any, where: str, out: list[str]) -> None:
    if isinstance(spec, str):
        expected, ok = _SCALARS[spec]
        if not ok(value):
            out.append(f"{where}: is {_type_name(value)}, expected {expected}")
        return
    if isinstance(spec, dict):
        if not isinstance(value, dict):
            out.append(f"{where}: is {_type_name(value)}, expected an object")
            return
        for key, sub in spec.items():
            name, optional = (key[:-1], True) if key.endswith("?") else (key, False)
            path = f"{where}.{name}" if where else name
            if name not in value:
                if not optional:
                    out.append(f"{path}: missing, expected it as in docs/results.md")
                continue
            _check(value[name], sub, path, out)
        return
    kind, sub = spec
    if kind in ("list", "list2"):
        if not isinstance(value, list):
            out.append(f"{where}: is {_type_name(value)}, expected a list")
            return
        if kind == "list2" and len(value) != 2:
            out.append(f"{where}: has {len(value)} entries, expected 2")
            return
        for i, v in enumerate(value):
            _check(v, sub, f"{where}[{i}]", out)
        return
    if kind == "map":
        if not isinstance(value, dict):
            out.append(f"{where}: is {_type_name(value)}, expected an object")
            return
        for k, v in value.items():
            _check(v, sub, f"{where}[{json.dumps(k)}]", out)
        return
    raise AssertionError(spec)  # pragma: no cover


def summary_problems(summary: Any) -> list[str]:
    """What keeps a parsed ``summary.json`` from being a run's summary: one line per problem.

    Checks the structure the report is made of (keys and types, docs/results.md) and that the
    counts and verdicts follow from the checks: a ``pass`` only where every check passed.
    Each line is ``field.path: what it is, expected what``; empty when the summary is sound.
    """
    out: list[str] = []
    if not isinstance(summary, dict):
        return [f"the top level: is {_type_name(summary)}, expected an object"]
    _check(summary, _SUMMARY_SPEC, "", out)
    if out:
        return out
    pantographs, checks = summary["pantographs"], summary["checks"]
    if not pantographs:
        out.append("pantographs: is empty, expected one entry per pantograph")
    for i, p in enumerate(pantographs):
        if p["index"] != i + 1:
            out.append(f"pantographs[{i}].index: is {p['index']}, expected {i + 1}")
        n, n0 = len(p["uplift_at_supports"]), len(pantographs[0]["uplift_at_supports"])
        if n != n0:
            out.append(
                f"pantographs[{i}].uplift_at_supports: has {n} entries, expected {n0} "
                "(those of pantograph 1)"
            )
        hist = p.get("histogram")
        if hist and hist["counts"] and len(hist["edges_N"]) != len(hist["counts"]) + 1:
            out.append(
                f"pantographs[{i}].histogram.edges_N: has {len(hist['edges_N'])} entries, "
                f"expected {len(hist['counts']) + 1} (one more than counts)"
            )
    for i, c in enumerate(checks):
        if not 1 <= c["pantograph"] <= len(pantographs):
            out.append(
                f"checks[{i}].pantograph: is {c['pantograph']}, expected 1 to {len(pantographs)}"
            )
    passed = sum(1 for c in checks if c["passed"])
    strict = sum(1 for c in checks if c.get("passed_strict", c["passed"]))
    for key, count in (
        ("checks_total", len(checks)),
        ("checks_passed", passed),
        ("checks_passed_strict", strict),
    ):
        if key in summary and summary[key] != count:
            out.append(f"{key}: is {summary[key]}, expected {count} (from checks)")
    for key, n in (("verdict", passed), ("verdict_strict", strict)):
        if summary.get(key) == "pass" and not (checks and n == len(checks)):
            out.append(
                f'{key}: is "pass", expected "pass" only where every check passed '
                f"({n} of {len(checks)} checks pass)"
            )
    return out


@dataclass(eq=False)
class RunFolder:
    """The verified files of a run folder (:func:`read_run_folder`)."""

    folder: Path
    loaded: Any
    """The :class:`~ocl_sim.spec.files.LoadedScenario` of ``scenario.resolved.yaml``."""
    summary: dict[str, Any]
    series: TimeSeries | None
    """``None`` when read with ``series=False``."""
    manifest: dict[str, Any]


def _manifest_problem(manifest: Any) -> str | None:
    if not isinstance(manifest, dict):
        return f"is {_type_name(manifest)}, expected an object"
    if manifest.get("format") != MANIFEST_FORMAT:
        return f"format is {json.dumps(manifest.get('format'))}, expected {MANIFEST_FORMAT!r}"
    if manifest.get("format_version") != MANIFEST_FORMAT_VERSION:
        return (
            f"format_version is {json.dumps(manifest.get('format_version'))}, expected "
            f"{MANIFEST_FORMAT_VERSION}"
        )
    if manifest.get("algorithm", "sha256") != "sha256":
        return f'algorithm is {json.dumps(manifest.get("algorithm"))}, expected "sha256"'
    files = manifest.get("files")
    if not isinstance(files, dict):
        return f"files is {_type_name(files)}, expected an object of file name: SHA-256"
    for name, digest in files.items():
        if name not in MANIFEST_FILES:
            return f"files lists {json.dumps(name)}, expected only {', '.join(MANIFEST_FILES)}"
        if not _SCALARS["sha256"][1](digest):
            return f"files[{json.dumps(name)}] is not a SHA-256, expected 64 hex digits"
    missing = [n for n in BOUND_FILES if n not in files]
    if missing:
        return f"files lacks {', '.join(missing)}, expected the SHA-256 of {', '.join(BOUND_FILES)}"
    return None


def read_run_folder(folder: Path, series: bool = True) -> RunFolder:
    """Read a run folder and verify that its files belong together and are unchanged.

    In order: the bound files are present; ``manifest.json`` is there and sound; every file
    it lists has the SHA-256 it records (``report.txt`` where present); ``summary.json`` is
    JSON of the structure of docs/results.md (:func:`summary_problems`); the resolved scenario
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
    import io

    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.errors import ScenarioError
    from ocl_sim.spec.files import input_sha256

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
    problem = _manifest_problem(manifest)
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
                actual = _sha256_bytes(data[name])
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
        summary = json.loads(data["summary.json"].decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{spath}: not UTF-8 ({exc.reason} at byte {exc.start})") from None
    except (ValueError, RecursionError) as exc:
        raise ScenarioError(
            f"{spath}: not valid JSON ({exc}), expected the summary.json that ocl run writes"
        ) from None
    problems = summary_problems(summary)
    if problems:
        shown = problems[:10] + (
            [f"... and {len(problems) - 10} more"] if len(problems) > 10 else []
        )
        raise ScenarioError([f"{spath}: {p}" for p in shown])
    ypath = folder / "scenario.resolved.yaml"
    loaded = load_scenario(ypath)
    actual = input_sha256(loaded.scenario)
    if summary["input_sha256"] != actual:
        raise ScenarioError(
            f"{ypath}: does not match summary.json (input_sha256 {summary['input_sha256'][:12]}…, "
            f"the file gives {actual[:12]}…); expected the files of one run: {rerun}"
        )
    n_p = len(summary["pantographs"])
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
        if name is not None and name != summary["scenario"]:
            raise ScenarioError(
                f"{tpath}: is of scenario {name!r}, expected {summary['scenario']!r} (summary.json)"
            )
    return RunFolder(folder, loaded, summary, ts, manifest)
