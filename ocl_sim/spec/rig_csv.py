"""A measured apparent-mass curve from a pantograph test rig (IEC 63453 / EN 50318:2018, 6.3).

The file is comma-separated text, UTF-8 (a byte-order mark is allowed), one header row and one
row per excitation frequency:

.. code-block:: text

    # optional comment lines start with '#'; blank lines are skipped
    frequency_Hz, apparent_mass_kg, phase_deg
    0.5, 41.2, -2.1
    1.0, 35.9, -5.3

``frequency_Hz`` [Hz] and ``apparent_mass_kg`` [kg] (the magnitude ``|F/a|`` of eq. (3)) are
required, ``phase_deg`` [°] (the phase of ``F/a``, force and acceleration counted the same
way: a free mass 0°, a spring to ground 180°) is optional and informative: Q (eq. (5)) uses the
magnitudes only. The header names the columns, in any order, with any whitespace around
the names and values; other columns are refused. Frequencies must be positive and strictly
increasing, masses positive, every value finite, and there must be at least two rows.

The file is read as a hostile user could write it: a regular file only, at most
:data:`MAX_CSV_BYTES` and :data:`MAX_ROWS` rows. Every problem is one
``file:line: column: message`` line of a :class:`~ocl_sim.errors.ScenarioError` (exit status 2).
"""

import csv
import math
import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ocl_sim.errors import ScenarioError
from ocl_sim.spec.budget import MAX_FILE_BYTES
from ocl_sim.spec.locations import display_path
from ocl_sim.spec.reading import os_reason, read_at_most
from ocl_sim.spec.text import short_repr

__all__ = ["COLUMNS", "MAX_CSV_BYTES", "MAX_ROWS", "RigCurve", "read_rig_csv"]

FREQUENCY = "frequency_Hz"
MASS = "apparent_mass_kg"
PHASE = "phase_deg"
COLUMNS = (FREQUENCY, MASS, PHASE)
"""The columns a rig file may have; the first two are required."""

MAX_CSV_BYTES = MAX_FILE_BYTES
"""Largest rig file read [bytes]: the YAML loader's limit (4 MiB, :mod:`ocl_sim.spec.budget`);
a 6.3 test (0.5–20 Hz in 0.5 Hz steps) is about 1 KB."""

MAX_ROWS = 10_000
"""Most data rows: 10,000. A 6.3 test has 40 (more where the steps are reduced at
resonances); this allows 2 mHz steps over 0.5–20 Hz."""

MAX_MESSAGES = 20
"""Row problems listed before the rest are counted in one line."""

_LINE_BREAK = re.compile("\r\n|\n|\r")


@dataclass(frozen=True)
class RigCurve:
    """A measured apparent-mass curve (6.3, eq. (3)), rows in the file's order."""

    frequency_Hz: NDArray[np.float64]
    """Excitation frequencies, strictly increasing [Hz]."""
    apparent_mass_kg: NDArray[np.float64]
    """Magnitude of the apparent mass ``|F_applied / a_head|`` [kg]."""
    phase_deg: NDArray[np.float64] | None
    """Phase of ``F_applied / a_head`` [°], or None where the file has no phase column."""
    path: Path


def read_rig_csv(path: str | Path) -> RigCurve:
    """Read a rig file (format in the module docstring and docs/pantograph.md).

    Parameters
    ----------
    path
        The CSV file.

    Returns
    -------
    RigCurve

    Raises
    ------
    ScenarioError
        With one ``file:line: column: message`` line per problem.
    """
    shown = display_path(path)
    text = _read_text(Path(path), shown)
    rows = [
        (n, line)
        for n, line in enumerate(_LINE_BREAK.split(text), start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not rows:
        raise ScenarioError(
            f"{shown}:1: (file): no header row, expected the header "
            f"{FREQUENCY},{MASS}[,{PHASE}] and at least two rows"
        )
    header_line, header = rows[0]
    columns = _header(shown, header_line, header)
    data = rows[1:]
    if len(data) > MAX_ROWS:
        raise ScenarioError(
            f"{shown}:{data[MAX_ROWS][0]}: (file): more than {MAX_ROWS:,} rows, expected fewer "
            "(ocl_sim.spec.rig_csv.MAX_ROWS)"
        )
    values: dict[str, list[float]] = {name: [] for name in columns}
    problems: list[str] = []
    previous: tuple[int, float] | None = None
    for n, line in data:
        fields = _fields(line)
        if len(fields) != len(columns):
            problems.append(
                f"{shown}:{n}: (row): {len(fields)} values, expected {len(columns)} "
                f"({','.join(columns)}; a decimal point, not a comma)"
            )
            continue
        row = {}
        for name, raw in zip(columns, fields, strict=True):
            value, why = _number(name, raw)
            if why is not None:
                problems.append(f"{shown}:{n}: {name}: {why}")
            row[name] = value
        f = row[FREQUENCY]
        if f is not None and math.isfinite(f) and f > 0:
            if previous is not None and f <= previous[1]:
                problems.append(
                    f"{shown}:{n}: {FREQUENCY}: {f:g} Hz is not above {previous[1]:g} Hz of "
                    f"line {previous[0]}, expected strictly increasing frequencies"
                )
            previous = (n, f)
        for name in columns:
            values[name].append(row[name] if row[name] is not None else math.nan)
    if len(problems) > MAX_MESSAGES:
        rest = len(problems) - MAX_MESSAGES
        problems = [*problems[:MAX_MESSAGES], f"{shown}: (file): {rest} more problems"]
    if problems:
        raise ScenarioError(problems)
    if len(data) < 2:
        last = data[-1][0] if data else header_line
        raise ScenarioError(
            f"{shown}:{last}: (file): {len(data)} data row{'s' * (len(data) != 1)}, "
            "expected at least two frequencies"
        )
    arrays = {name: np.array(v, dtype=float) for name, v in values.items()}
    for a in arrays.values():
        a.setflags(write=False)
    return RigCurve(
        frequency_Hz=arrays[FREQUENCY],
        apparent_mass_kg=arrays[MASS],
        phase_deg=arrays.get(PHASE),
        path=Path(path),
    )


def _fields(line: str) -> list[str]:
    return [f.strip() for f in next(csv.reader([line], skipinitialspace=True))]


def _header(shown: str, n: int, line: str) -> tuple[str, ...]:
    names = _fields(line)
    expected = f"expected the header {FREQUENCY},{MASS}[,{PHASE}]"
    if all(_is_number(name) for name in names):
        raise ScenarioError(f"{shown}:{n}: (header): no header row, {expected} first")
    for name in names:
        if name not in COLUMNS:
            hint = " (columns are separated by commas)" if ";" in name or "\t" in name else ""
            raise ScenarioError(
                f"{shown}:{n}: {short_repr(name)}: unknown column{hint}, {expected}"
            )
        if names.count(name) > 1:
            raise ScenarioError(f"{shown}:{n}: {name}: column named twice, {expected}")
    for name in (FREQUENCY, MASS):
        if name not in names:
            raise ScenarioError(f"{shown}:{n}: {name}: required column is missing, {expected}")
    return tuple(names)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _number(name: str, raw: str) -> tuple[float | None, str | None]:
    """The value of one field, or why it is not acceptable."""
    try:
        value = float(raw)
    except ValueError:
        return None, f"{short_repr(raw)} is not a number, expected a decimal number such as 12.5"
    if not math.isfinite(value):
        return None, f"{short_repr(raw)} is not finite, expected a finite number"
    if name in (FREQUENCY, MASS) and value <= 0:
        unit = "Hz" if name == FREQUENCY else "kg"
        return None, f"{value:g} {unit} is not positive, expected a value above 0"
    return value, None


def _read_text(path: Path, shown: str) -> str:
    """A regular file of at most :data:`MAX_CSV_BYTES`, as UTF-8 text (never blocks)."""
    prefix = f"{shown}:1: (file): "
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise ScenarioError(f"{prefix}file not found, expected an existing CSV file") from None
    except OSError as exc:
        raise ScenarioError(
            f"{prefix}cannot read it ({os_reason(exc)}), expected a readable CSV file"
        ) from None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise ScenarioError(f"{prefix}not a regular file, expected a CSV file")
        chunks, size = read_at_most(fd, MAX_CSV_BYTES)
    except OSError as exc:
        raise ScenarioError(
            f"{prefix}cannot read it ({os_reason(exc)}), expected a readable CSV file"
        ) from None
    finally:
        os.close(fd)
    if size > MAX_CSV_BYTES:
        raise ScenarioError(
            f"{prefix}larger than {MAX_CSV_BYTES:,} bytes, expected a smaller CSV file "
            "(ocl_sim.spec.rig_csv.MAX_CSV_BYTES)"
        )
    data = b"".join(chunks)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ScenarioError(
            f"{shown}:{line}: (file): byte 0x{data[exc.start]:02x} is not UTF-8, "
            "expected a UTF-8 text file"
        ) from None
