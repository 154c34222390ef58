"""Where each value of a scenario was written, and how a place is shown in a message.

A loaded document (:class:`LoadedDocument`) keeps, beside its data, the :class:`Mark` (file,
line, column) of every value by its field path (:data:`Loc`), so that an error found later (by
the schema, the cross-field rules or the physical plausibility) names where to fix it. A field
path is shown as ``a.b[2].c`` (:func:`format_loc`), the form ``ocl show`` and sweeps use.
"""

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

from ocl_sim.spec.text import one_line

Loc = tuple[str | int, ...]
"""A field path: mapping keys and list indices from the document's root."""

_PLAIN_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_LINE_BREAK = re.compile("\r\n|[\n\r\x85\u2028\u2029]")


class Mark(NamedTuple):
    """A position in a source file (1-based line and column); one for every value loaded."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


@dataclass
class LoadedDocument:
    """A YAML document with includes resolved, and where each value was written."""

    data: Any
    marks: dict[Loc, Mark] = field(default_factory=dict)
    files: list[Path] = field(default_factory=list)
    """Every file read, the root file first (for input hashes)."""

    def mark(self, loc: Loc) -> Mark:
        """Return the mark of ``loc`` or of its nearest ancestor that has one."""
        for n in range(len(loc), -1, -1):
            found = self.marks.get(tuple(loc[:n]))
            if found is not None:
                return found
        return Mark(display_path(self.files[0]) if self.files else "<input>", 1, 1)


def format_loc(loc: Loc) -> str:
    """Render a field path as ``a.b[2].c`` (the form ``ocl show`` and sweeps use).

    Keys that are not plain names are quoted: ``dropper_tables["B.11"]``.
    """
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif _PLAIN_KEY.match(str(part)):
            out += ("." if out else "") + str(part)
        else:
            out += f"[{json.dumps(str(part)[:60], ensure_ascii=False)}]"
    return one_line(out) or "(document)"


def display_path(path: str | Path) -> str:
    """A path as the user would type it: relative to the working directory when inside it."""
    try:
        return one_line(str(Path(path).resolve().relative_to(Path.cwd().resolve())))
    except (ValueError, OSError, RuntimeError):
        return one_line(str(path))


def line_col(text: str, offset: int) -> tuple[int, int]:
    """1-based line and column of character ``offset`` of ``text`` (YAML's line breaks)."""
    lines = _LINE_BREAK.split(text[:offset])
    return len(lines), len(lines[-1]) + 1
