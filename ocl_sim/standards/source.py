"""Read the standards' YAML files shipped in this package and turn their entries into dataclasses.

Every number taken from a standard lives in a YAML file next to this module, with its clause or
table reference:

- ``en50318_2018.yaml``: EN 50318:2018 / IEC 63453 (static and dynamic accuracy, reference
  models, reference results, line-test results).
- ``en50367.yaml``: EN 50367 acceptance values as quoted by our (secondary) sources;
  informative only.

:func:`load` reads a file once (cached); :func:`record` builds one frozen dataclass from one
entry, converting each field by its type annotation, so that a table's reader names only what
is not a plain copy of a YAML key. Nothing here holds a value from a standard.
"""

from __future__ import annotations

import dataclasses
import functools
import types
import typing
from collections.abc import Collection, Mapping
from importlib import resources
from typing import Any, TypeVar

import yaml

__all__ = [
    "EN50318_FILE",
    "EN50367_FILE",
    "en50318_data",
    "en50367_data",
    "load",
    "lookup",
    "record",
]

EN50318_FILE = "en50318_2018.yaml"
EN50367_FILE = "en50367.yaml"

T = TypeVar("T")


@functools.cache
def load(name: str) -> Mapping[str, Any]:
    """Parse one shipped YAML file (cached; treat the result as read-only)."""
    text = resources.files(__package__).joinpath(name).read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    if not isinstance(data, dict):
        raise ValueError(f"{name}: expected a mapping at the top level")
    return data


def en50318_data() -> Mapping[str, Any]:
    """The parsed ``en50318_2018.yaml`` (cached; read-only)."""
    return load(EN50318_FILE)


def en50367_data() -> Mapping[str, Any]:
    """The parsed ``en50367.yaml`` (cached; read-only)."""
    return load(EN50367_FILE)


def lookup(mapping: Mapping[Any, Any], key: Any, what: str) -> Any:
    """``mapping[key]`` with a KeyError that names the known keys."""
    try:
        return mapping[key]
    except KeyError:
        known = ", ".join(repr(k) for k in mapping)
        raise KeyError(f"unknown {what} {key!r}; known: {known}") from None


def record(
    cls: type[T],
    data: Mapping[str, Any],
    *,
    keys: Mapping[str, str] | None = None,
    optional: Collection[str] = (),
    **given: Any,
) -> T:
    """Build the frozen dataclass ``cls`` from one YAML entry.

    Parameters
    ----------
    cls
        The dataclass.
    data
        The YAML mapping of the entry.
    keys
        YAML key of a field where it differs from the field's name.
    optional
        Fields whose key may be absent (the field is then None); any other field's key is
        required, even where its value may be null.
    **given
        Fields computed by the caller (nested or derived values); taken as they are.

    Returns
    -------
    The dataclass, each field not given read from ``data`` and converted by its annotation:
    ``float``, ``int``, ``str``, ``bool``, ``X | None`` (null stays None), ``tuple[X, Y]``
    (exactly that many items) and ``tuple[X, ...]``.

    Raises
    ------
    KeyError
        If a required key is missing.
    TypeError
        If a field that is not given has an annotation without a conversion.
    """
    keys = keys or {}
    values = dict(given)
    for name, hint in _field_types(cls).items():
        if name in values:
            continue
        key = keys.get(name, name)
        if key in data:
            values[name] = _convert(data[key], hint, f"{cls.__name__}.{name}")
        elif name in optional:
            values[name] = None
        else:
            raise KeyError(f"{cls.__name__}.{name}: no key {key!r} in the data")
    return cls(**values)


@functools.cache
def _field_types(cls: type) -> dict[str, Any]:
    hints = typing.get_type_hints(cls)
    return {f.name: hints[f.name] for f in dataclasses.fields(cls)}


def _convert(value: Any, hint: Any, where: str) -> Any:
    """``value`` as the type ``hint`` names (see :func:`record`)."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (types.UnionType, typing.Union) and type(None) in args:
        (inner,) = (a for a in args if a is not type(None))
        return None if value is None else _convert(value, inner, where)
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(v, args[0], where) for v in value)
        items = tuple(value)
        if len(items) != len(args):
            raise ValueError(f"{where}: expected {len(args)} values, got {len(items)}")
        return tuple(_convert(v, a, where) for v, a in zip(items, args, strict=True))
    if hint in (float, int, str, bool):
        return hint(value)
    raise TypeError(f"{where}: no conversion for {hint!r}; pass the value to record()")
