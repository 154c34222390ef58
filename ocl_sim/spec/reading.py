"""Read one YAML file for the loader: a regular file only, of bounded size, as UTF-8 text.

Folders, FIFOs, devices and sockets are refused before they are opened (and again after, on the
open descriptor, so that a file swapped for a FIFO cannot block); no more than
:data:`~ocl_sim.spec.budget.MAX_FILE_BYTES` are read from a file, nor more than
:data:`~ocl_sim.spec.budget.MAX_TOTAL_BYTES` for a document.
"""

import os
import stat
from pathlib import Path

from ocl_sim.errors import ScenarioError
from ocl_sim.spec.budget import MAX_FILE_BYTES, MAX_TOTAL_BYTES, Budget
from ocl_sim.spec.locations import Loc, format_loc, line_col
from ocl_sim.spec.safe_yaml import path_at
from ocl_sim.spec.text import one_line


def read_text(path: Path, shown: str, prefix: str, loc: Loc, budget: Budget) -> str:
    """Read a regular file of bounded size as UTF-8 text.

    Parameters
    ----------
    path
        The file (resolved).
    shown
        Its name as messages show it.
    prefix
        Start of each error message (where the file was named: ``file:line:col: path: ``).
    loc
        Field path of the file's root in the document (for a byte that is not UTF-8).
    budget
        What the document has cost so far (the bytes read are added).

    Raises
    ------
    ScenarioError
        A missing or unreadable file, one that is not a regular file, too large a file or
        document, text that is not UTF-8.
    """
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise ScenarioError(
            f"{prefix}file {shown} not found, expected an existing YAML file"
        ) from None
    except OSError as exc:
        raise ScenarioError(
            f"{prefix}cannot read {shown} ({os_reason(exc)}), expected a readable YAML file"
        ) from None
    if not stat.S_ISREG(info.st_mode):
        raise ScenarioError(
            f"{prefix}{shown} is {_file_type(info.st_mode)}, expected a regular YAML file"
        )
    _check_size(info.st_size, shown, prefix, budget)
    try:
        # O_NONBLOCK: a file swapped for a FIFO after the stat above cannot block the open
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as exc:
        raise ScenarioError(
            f"{prefix}cannot read {shown} ({os_reason(exc)}), expected a readable YAML file"
        ) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise ScenarioError(
                f"{prefix}{shown} is {_file_type(info.st_mode)}, expected a regular YAML file"
            )
        chunks, size = read_at_most(fd, MAX_FILE_BYTES)
    except OSError as exc:
        raise ScenarioError(
            f"{prefix}cannot read {shown} ({os_reason(exc)}), expected a readable YAML file"
        ) from None
    finally:
        os.close(fd)
    _check_size(size, shown, prefix, budget)
    budget.bytes += size
    data = b"".join(chunks)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        good = data[: exc.start].decode("utf-8")
        line, col = line_col(good, len(good))
        where = format_loc((*loc, *path_at(good, len(good))))
        raise ScenarioError(
            f"{shown}:{line}:{col}: {where}: byte 0x{data[exc.start]:02x} is not "
            "UTF-8, expected a UTF-8 text file"
        ) from None


def read_at_most(fd: int, limit: int) -> tuple[list[bytes], int]:
    """The chunks of an open file up to ``limit + 1`` bytes (one more shows it is too large),
    and their size; reads by 1 MiB, never more."""
    chunks, size = [], 0
    while size <= limit:
        chunk = os.read(fd, min(1 << 20, limit + 1 - size))
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
    return chunks, size


def os_reason(exc: BaseException) -> str:
    """Why an operating-system call failed, for a message (``Permission denied``)."""
    if isinstance(exc, OSError) and exc.strerror:
        return one_line(exc.strerror)
    return one_line(exc.__class__.__name__)


def _check_size(size: int, shown: str, prefix: str, budget: Budget) -> None:
    if size > MAX_FILE_BYTES:
        raise ScenarioError(
            f"{prefix}{shown} is larger than {MAX_FILE_BYTES:,} bytes, expected a smaller "
            "YAML file (ocl_sim.spec.budget.MAX_FILE_BYTES)"
        )
    if budget.bytes + size > MAX_TOTAL_BYTES:
        raise ScenarioError(
            f"{prefix}more than {MAX_TOTAL_BYTES:,} bytes read for one document, expected "
            "fewer or smaller includes (ocl_sim.spec.budget.MAX_TOTAL_BYTES)"
        )


def _file_type(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"
