"""Values and paths quoted in a message: one terminal line each, cut to a readable length.

Every message of the scenario language is one ``file:line:col: field.path: message`` line, even
when the input holds line breaks or control characters (files are read as a hostile user could
write them), so whatever is quoted from the input goes through :func:`one_line`.
"""

import re
from typing import Any

# C0 and C1 controls, DEL, the Unicode line and paragraph separators and lone surrogates.
_CONTROL = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\ud800-\udfff]")


def one_line(text: str) -> str:
    """``text`` with line breaks and other control characters escaped (one terminal line)."""
    return _CONTROL.sub(lambda m: m.group().encode("unicode_escape").decode("ascii"), str(text))


def has_control(text: str) -> bool:
    """True if ``text`` holds a line break or another control character."""
    return _CONTROL.search(text) is not None


def short_repr(value: Any, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters (a value quoted in a message)."""
    if isinstance(value, (dict, list)):  # never expand a shared (aliased) structure
        return "a mapping" if isinstance(value, dict) else "a list"
    text = repr(value) if not isinstance(value, int) or abs(value) < 10**60 else "a huge integer"
    return one_line(text if len(text) <= limit else text[: limit - 3] + "...")
