"""The one Jinja2 environment of every HTML page the tool writes (run report, static check,
sweep index, certificate): templates from ``templates/``, HTML escaped, undefined names errors.
"""

import math
from typing import Any

import jinja2

from ocl_sim.paths import templates_dir

__all__ = ["environment", "number"]


def number(value: Any, spec: str = "%.2f") -> str:
    """Format a number with ``spec``; a missing or non-finite value as an en dash.

    The ``num`` filter of the templates.
    """
    if value is None:
        return "–"
    try:
        v = float(value)
    except (TypeError, ValueError):
        return str(value)
    if not math.isfinite(v):
        return "–"
    return spec % v


def environment() -> jinja2.Environment:
    """The Jinja2 environment of all report templates."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(templates_dir()),
        autoescape=jinja2.select_autoescape(["html"]),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["num"] = number
    return env
