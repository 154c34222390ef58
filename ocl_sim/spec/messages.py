"""Pydantic's validation errors as located messages: one ``file:line:col: path: message`` line
per error, the path and position those of the value in the YAML the user wrote.
"""

from typing import Any

from pydantic import ValidationError

from ocl_sim.spec.locations import LoadedDocument, Loc, format_loc
from ocl_sim.spec.text import one_line, short_repr


def validation_messages(exc: ValidationError, doc: LoadedDocument) -> list[str]:
    """Turn a pydantic ValidationError into one ``file:line:col: path: message`` line per error."""
    lines = []
    seen = set()
    for error in exc.errors(include_url=False):
        loc = _data_loc(doc.data, tuple(error.get("loc", ())))
        line = f"{doc.mark(loc)}: {format_loc(loc)}: {_describe(error)}"
        if line not in seen:
            seen.add(line)
            lines.append(line)
    return lines


def _data_loc(data: Any, loc: Loc) -> Loc:
    """Keep the parts of a pydantic error location that exist in the data (drop union tags)."""
    out: list[str | int] = []
    current = data
    for part in loc:
        if isinstance(current, dict) and isinstance(part, str) and part in current:
            current = current[part]
            out.append(part)
        elif isinstance(current, list) and isinstance(part, int) and 0 <= part < len(current):
            current = current[part]
            out.append(part)
        elif isinstance(current, dict) and isinstance(part, str) and not out[-1:] == [part]:
            # A missing field or a union/discriminator tag: keep a missing field name only when
            # it is the last part (the field that is required).
            if part is loc[-1]:
                out.append(part)
            continue
    return tuple(out)


def _describe(error: dict[str, Any]) -> str:
    kind = error.get("type", "")
    message = error.get("msg", "invalid value")
    if message.startswith("Value error, "):
        message = message[len("Value error, ") :]
    if kind == "extra_forbidden":
        return "unknown key, expected only the fields of the schema (see `ocl schema`)"
    if kind == "missing":
        return "required field is missing"
    value = error.get("input")
    if isinstance(value, (str, int, float, bool)) or value is None:
        return one_line(f"{message} (got {short_repr(value)})")
    return one_line(message)
