"""Who computed a result and where: the tool (version, git commit, libraries) and the machine.

Printed in the header of the run report and the certificate (docs/report.md).
"""

from __future__ import annotations

import datetime as dt
import functools
import importlib.metadata
import os
import platform
import subprocess
import sys
from typing import Any

from ocl_sim import __version__
from ocl_sim.paths import checkout_root

__all__ = ["LIBRARIES", "TOOL_NAME", "machine_identity", "now_utc", "tool_identity"]

TOOL_NAME = "ocl-sim"
#: Libraries whose versions identify the tool (certificate and report header).
LIBRARIES = ("numpy", "scipy", "matplotlib", "h5py", "pydantic", "PyYAML", "Jinja2", "typer")


@functools.cache
def _git_commit() -> str | None:
    root = checkout_root()
    if not (root / ".git").exists():
        return None
    try:
        out = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return f"{out} (with uncommitted changes)" if dirty else out


def tool_identity() -> dict[str, Any]:
    """Name, version, git commit (when run from a checkout), Python and library versions."""
    libs = {}
    for name in LIBRARIES:
        try:
            libs[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            libs[name] = "not installed"
    return {
        "name": TOOL_NAME,
        "version": __version__,
        "git_commit": _git_commit(),
        "python": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "libraries": libs,
    }


def machine_identity() -> dict[str, Any]:
    """The machine the tool ran on (host name, operating system, processor, CPU count)."""
    return {
        "hostname": platform.node(),
        "platform": platform.platform(),
        "machine": platform.machine(),
        "processor": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "python_executable": sys.executable,
    }


def now_utc() -> str:
    """The current date and time, UTC, as printed in reports."""
    return dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")
