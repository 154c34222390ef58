"""The kinds of YAML file the tool reads, each with its root model and its JSON Schema file.

A component file names its kind with the editor schema comment on its first line
(``# yaml-language-server: $schema=…/catenary.schema.json``); a file without one is a scenario.
"""

import os
import re
import stat
from pathlib import Path

from pydantic import BaseModel

from ocl_sim.spec.catenary import CatenarySpec
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.spec.scenario import Scenario
from ocl_sim.spec.solver import SolverSpec
from ocl_sim.spec.sweep import SweepFile
from ocl_sim.spec.track import TrackSpec

#: Root model of each kind of file, keyed by the stem of its schema file.
KINDS: dict[str, type[BaseModel]] = {
    "scenario": Scenario,
    "catenary": CatenarySpec,
    "pantograph": PantographSpec,
    "solver": SolverSpec,
    "sweep": SweepFile,
    "track": TrackSpec,
}

_SCHEMA_RE = re.compile(r"\$schema=\S*?([A-Za-z_]+)\.schema\.json")


def schema_filename(kind: str) -> str:
    """File name of the JSON Schema of ``kind``."""
    return f"{kind}.schema.json"


def kind_of_file(path: Path) -> str:
    """The kind a YAML file declares in its schema comment (default ``scenario``).

    Reads at most the first 4 KiB of a regular file (never blocks on a FIFO nor reads a device
    for ever); anything else is left to the loader, which reports it.
    """
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return "scenario"
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        try:
            if not stat.S_ISREG(os.fstat(fd).st_mode):
                return "scenario"
            head = os.read(fd, 4096)
        finally:
            os.close(fd)
    except (OSError, RuntimeError, ValueError):
        return "scenario"
    for line in head.decode("utf-8", errors="replace").splitlines()[:3]:
        match = _SCHEMA_RE.search(line)
        if match and match.group(1) in KINDS:
            return match.group(1)
    return "scenario"
