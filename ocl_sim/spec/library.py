"""The shipped component library: its names for ``include: ocl:NAME`` and ``ocl list --components``;
and the shipped scenarios for ``ocl list``.

Components are the YAML files under ``scenarios/components/`` of the checkout or the installed
wheel (:func:`ocl_sim.paths.scenarios_dir`), one folder per kind (``catenaries``,
``pantographs``, ``solver``). A component's name is its path below that folder without
``.yaml``, e.g. ``pantographs/annexA_ac``; ``include: ocl:pantographs/annexA_ac`` includes it from
any scenario, wherever the scenario lies (:mod:`ocl_sim.spec.includes`).
"""

import difflib
from dataclasses import dataclass
from pathlib import Path

import yaml

from ocl_sim.paths import scenarios_dir
from ocl_sim.spec.text import one_line

__all__ = [
    "LIBRARY_PREFIX",
    "ShippedComponent",
    "components_dir",
    "components_listing",
    "nearest_component_names",
    "scenarios_listing",
    "shipped_components",
]

LIBRARY_PREFIX = "ocl:"
"""Prefix of an ``include:`` value that names a shipped component instead of a path."""

_DESCRIPTION_CHARS = 100


@dataclass(frozen=True)
class ShippedComponent:
    """One file of the component library."""

    kind: str
    """Its folder: ``catenaries``, ``pantographs`` or ``solver``."""
    name: str
    """What ``include: ocl:NAME`` takes, e.g. ``pantographs/annexA_ac``."""
    description: str
    """The first sentence of the file's ``description`` (else its ``name``, else its first
    comment line), on one line."""
    path: Path


def components_dir() -> Path:
    """The folder of the shipped components (``scenarios/components``)."""
    return scenarios_dir() / "components"


def _first_comment(text: str) -> str:
    for line in text.splitlines():
        if line.startswith("#") and "yaml-language-server" not in line:
            return line.lstrip("#").strip()
    return ""


def _description(path: Path) -> str:
    """First sentence of ``description``, else ``name``, else the first comment line."""
    try:
        source = path.read_text(encoding="utf-8")
        data = yaml.safe_load(source)
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return ""
    data = data if isinstance(data, dict) else {}
    text = " ".join(str(data.get("description") or data.get("name") or "").split())
    if ". " in text:
        text = text.split(". ", 1)[0] + "."
    text = one_line(text or _first_comment(source))
    if len(text) > _DESCRIPTION_CHARS:
        text = text[: _DESCRIPTION_CHARS - 1].rstrip() + "…"
    return text


def component_names() -> list[str]:
    """The names of every shipped component, sorted."""
    root = components_dir()
    return sorted(p.relative_to(root).with_suffix("").as_posix() for p in root.rglob("*.yaml"))


def shipped_components() -> list[ShippedComponent]:
    """Every shipped component with its kind and one-line description, by kind then name."""
    root = components_dir()
    out = []
    for name in component_names():
        path = root / f"{name}.yaml"
        kind = name.split("/", 1)[0] if "/" in name else ""
        out.append(
            ShippedComponent(kind=kind, name=name, description=_description(path), path=path)
        )
    return out


def nearest_component_names(name: str, n: int = 5) -> list[str]:
    """The shipped names closest to ``name`` (difflib), at most ``n``; all of them if none is."""
    names = component_names()
    close = difflib.get_close_matches(name, names, n=n, cutoff=0.4)
    return close or names[:n]


def components_listing() -> str:
    """The text of ``ocl list --components``: per kind, the name to include and its description."""
    comps = shipped_components()
    width = max((len(LIBRARY_PREFIX + c.name) for c in comps), default=0)
    lines: list[str] = []
    for kind in sorted({c.kind for c in comps}):
        lines.append(f"{kind}:")
        for c in comps:
            if c.kind == kind:
                lines.append(f"  {LIBRARY_PREFIX + c.name:<{width}}  {c.description}".rstrip())
    lines.append(f"({components_dir()}; use as  include: {LIBRARY_PREFIX}NAME)")
    return "\n".join(lines) + "\n"


def scenarios_listing() -> str:
    """The text of ``ocl list``: each shipped scenario's name and description, then the folder."""
    root = scenarios_dir()
    lines = []
    for path in sorted(root.glob("*.yaml")):
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
        except yaml.YAMLError:
            data = {}
        description = data.get("description", "") if isinstance(data, dict) else ""
        lines.append(f"{path.stem:<14} {description}")
    lines.append(f"({root})")
    return "\n".join(lines) + "\n"
