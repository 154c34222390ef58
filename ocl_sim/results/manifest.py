"""The manifest of a run folder: ``manifest.json``, the SHA-256 of every file it binds
(docs/results.md, "Integrity of a run folder").

The run writes it last, into its temporary folder (:func:`write_manifest`); ``ocl report``
checks the folder's files against it (:func:`ocl_sim.run.folder.read_run_folder`, with
:func:`manifest_problem` for the manifest itself).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from ocl_sim import __version__
from ocl_sim.results.summary import is_sha256, json_type_name

__all__ = [
    "BOUND_FILES",
    "MANIFEST_FILES",
    "MANIFEST_FORMAT",
    "MANIFEST_FORMAT_VERSION",
    "MANIFEST_NAME",
    "file_sha256",
    "manifest_problem",
    "sha256_bytes",
    "write_manifest",
]

#: The manifest of a run folder: the SHA-256 of every file it binds, written last.
MANIFEST_NAME = "manifest.json"
#: ``format`` of ``manifest.json``.
MANIFEST_FORMAT = "ocl-sim run manifest"
#: Version of the ``manifest.json`` layout.
MANIFEST_FORMAT_VERSION = 1
#: The files a report is made of: every one must be present and match the manifest.
BOUND_FILES = ("scenario.resolved.yaml", "summary.json", "timeseries.h5")
#: Every file the manifest lists: the bound files, ``report.txt`` and ``defects.csv`` (checked
#: where present; the latter only a line with ``catenary.defects`` has). ``report.html`` is not
#: listed: ``ocl report`` replaces it; ``convergence.json`` is added later.
MANIFEST_FILES = (*BOUND_FILES, "report.txt", "defects.csv")


def sha256_bytes(data: bytes) -> str:
    """SHA-256 of some bytes (hex)."""
    return hashlib.sha256(data).hexdigest()


def file_sha256(path: Path) -> str:
    """SHA-256 of a file's bytes (hex)."""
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


def manifest_problem(manifest: Any) -> str | None:
    """What keeps a parsed ``manifest.json`` from being a run's manifest (one phrase), or None."""
    if not isinstance(manifest, dict):
        return f"is {json_type_name(manifest)}, expected an object"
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
        return f"files is {json_type_name(files)}, expected an object of file name: SHA-256"
    for name, digest in files.items():
        if name not in MANIFEST_FILES:
            return f"files lists {json.dumps(name)}, expected only {', '.join(MANIFEST_FILES)}"
        if not is_sha256(digest):
            return f"files[{json.dumps(name)}] is not a SHA-256, expected 64 hex digits"
    missing = [n for n in BOUND_FILES if n not in files]
    if missing:
        return f"files lacks {', '.join(missing)}, expected the SHA-256 of {', '.join(BOUND_FILES)}"
    return None
