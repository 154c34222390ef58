"""``include:`` in scenario files: which path a mapping includes, where it may lie, and how the
included mapping merges with the including one.

A mapping with an ``include: PATH`` key is replaced by the mapping in PATH (relative to the
including file), deep-merged with the mapping's other keys, which override (:func:`merge`).
An included file must lie inside the including scenario's own folder tree (the folder of the
file named on the command line), inside the shipped scenario and component library
(:func:`ocl_sim.paths.scenarios_dir`), or inside a folder listed in the environment variable
:data:`INCLUDE_PATH_ENV` (``OCL_SIM_INCLUDE_PATH``, folders separated by ``os.pathsep``); paths
are compared after symbolic links are resolved (:func:`include_roots`, :func:`include_path`).

``include: ocl:NAME`` names a component of the shipped library instead of a path (``NAME`` as
``ocl list --components`` prints it, ``.yaml`` optional): it works from a scenario in any folder
and from an installed wheel (:func:`library_path`, :mod:`ocl_sim.spec.library`).
"""

import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from ocl_sim.errors import ScenarioError
from ocl_sim.paths import scenarios_dir
from ocl_sim.spec.budget import MAX_INCLUDES, Budget
from ocl_sim.spec.library import LIBRARY_PREFIX, components_dir, nearest_component_names
from ocl_sim.spec.locations import Loc, Mark, display_path, format_loc
from ocl_sim.spec.reading import os_reason
from ocl_sim.spec.text import has_control, short_repr

INCLUDE_KEY = "include"

INCLUDE_PATH_ENV = "OCL_SIM_INCLUDE_PATH"
"""Environment variable: extra folders (``os.pathsep``-separated) that ``include:`` may read
from, besides the scenario's own folder tree and the shipped library."""


def include_roots(root_file: Path, extra: Iterable[str | Path] = ()) -> tuple[Path, ...]:
    """The folders ``include:`` may read from for the document ``root_file``.

    The root file's own folder (and everything below it), the shipped library, the folders in
    ``extra`` and those of the environment variable ``OCL_SIM_INCLUDE_PATH``.
    """
    roots = [root_file.parent, scenarios_dir()]
    env = os.environ.get(INCLUDE_PATH_ENV, "")
    roots += [Path(p) for p in (*extra, *env.split(os.pathsep)) if str(p).strip()]
    out = []
    for root in roots:
        try:
            out.append(Path(root).expanduser().resolve())
        except (OSError, RuntimeError, ValueError):
            continue
    return tuple(out)


def include_prefix(where: Mark, loc: Loc) -> str:
    """Start of a message about the ``include:`` of the mapping at ``loc``, written at ``where``."""
    return f"{where}: {format_loc((*loc, INCLUDE_KEY))}: "


def include_target(value: Any, where: Mark, loc: Loc, budget: Budget) -> str:
    """Check the value of an ``include:`` key and count it against :data:`MAX_INCLUDES`.

    Parameters
    ----------
    value
        The value as written (a scalar already constructed, or None for a mapping or a list).
    where, loc
        Where the value was written and the field path of the including mapping.
    budget
        What the document has cost so far (one include is added).

    Returns
    -------
    str
        The path as written.
    """
    here = include_prefix(where, loc)
    if not isinstance(value, str) or not value.strip():
        raise ScenarioError(f"{here}include must be a file path, relative to the including file")
    if "\0" in value or has_control(value):
        raise ScenarioError(
            f"{here}include {short_repr(value)} holds a control character, expected a file path"
        )
    budget.includes += 1
    if budget.includes > MAX_INCLUDES:
        raise ScenarioError(
            f"{here}more than {MAX_INCLUDES} includes for one document, expected at most "
            f"{MAX_INCLUDES} (ocl_sim.spec.budget.MAX_INCLUDES)"
        )
    return value


def include_path(file: Path, target: str, roots: tuple[Path, ...], where: Mark, loc: Loc) -> Path:
    """The resolved path ``target`` names from ``file``; an error if it lies outside ``roots``."""
    here = include_prefix(where, loc)
    if target.startswith(LIBRARY_PREFIX):
        return library_path(target[len(LIBRARY_PREFIX) :], where, loc)
    try:
        path = (file.parent / Path(target).expanduser()).resolve()
    except RuntimeError:  # Python < 3.13: a symbolic link loop
        raise ScenarioError(
            f"{here}include {short_repr(target)} is a loop of symbolic links, expected a "
            "path to a file"
        ) from None
    except (OSError, ValueError) as exc:
        raise ScenarioError(
            f"{here}include {short_repr(target)} cannot be resolved ({os_reason(exc)}), "
            "expected a path to a file"
        ) from None
    if not any(path.is_relative_to(root) for root in roots):
        raise ScenarioError(
            f"{here}include {short_repr(target)} is outside the scenario's folder "
            f"({display_path(roots[0])}) and the shipped library, expected a file "
            f"inside them or in a folder listed in {INCLUDE_PATH_ENV}"
        )
    return path


def library_path(name: str, where: Mark, loc: Loc) -> Path:
    """The file of the shipped component ``name`` (``include: ocl:NAME``).

    Parameters
    ----------
    name
        The name after ``ocl:``, e.g. ``pantographs/annexA_ac`` (``.yaml`` optional).
    where, loc
        Where the value was written and the field path of the including mapping.

    Returns
    -------
    Path
        The resolved file inside :func:`ocl_sim.spec.library.components_dir`.

    Raises
    ------
    ScenarioError
        If the name leads out of the library or names no shipped component (the message lists
        the nearest names).
    """
    here = include_prefix(where, loc)
    shown = short_repr(LIBRARY_PREFIX + name)
    stem = name.strip().removesuffix(".yaml")
    root = components_dir().resolve()
    try:
        path = (root / f"{stem}.yaml").resolve()
    except (OSError, RuntimeError, ValueError):
        path = None
    if path is not None and not path.is_relative_to(root):
        raise ScenarioError(
            f"{here}include {shown} is outside the shipped component library "
            f"({display_path(root)}), expected the name of a shipped component "
            "(ocl list --components)"
        )
    if path is None or not stem or not path.is_file():
        nearest = ", ".join(nearest_component_names(stem))
        raise ScenarioError(
            f"{here}no shipped component {short_repr(stem)}, expected one of: {nearest}, … "
            "(ocl list --components)"
        )
    return path


def merge(base: Any, override: Any) -> Any:
    """Deep-merge ``override`` into ``base`` (mappings merge, anything else replaces)."""
    if isinstance(base, dict) and isinstance(override, dict):
        merged = dict(base)
        for key, value in override.items():
            merged[key] = merge(merged.get(key), value)
        return merged
    return override
