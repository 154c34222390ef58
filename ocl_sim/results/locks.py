"""Temporary folders of the atomic writers and their owners: names, locks, stale ones.

**Temporary folders** are named ``.tmp-<name>-<host>.<pid>.<random>`` (``host``: a hash of the
host name and the pid namespace) and created with ``mkdir`` (mode 0777 less the umask, like
any folder; ``mkdtemp`` would give 0700), and the writer holds an ``flock`` on its folder while
it writes (:mod:`ocl_sim.results.atomic`). A temporary folder is stale when it was made on this
host and in this pid namespace, its pid is gone (or a zombie) and nobody holds its lock: the
lock covers pid namespaces and pid-less reuse on a local file system, the pid check file
systems without ``flock``; a reused pid keeps a stale folder, never the reverse.
:func:`clean_stale` removes the stale ones (never a live writer's).

``fcntl`` is imported at the top where it exists (POSIX); elsewhere there is no ``flock`` and
the pid in the name alone says whether the writer lives.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import re
import secrets
import shutil
import socket
from pathlib import Path

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: the pid in the name alone decides
    fcntl = None  # type: ignore[assignment]

__all__ = [
    "clean_stale",
    "host_tag",
    "lock_folder",
    "make_temp_dir",
    "remove_path",
    "stale_temporaries",
    "temp_name",
]

#: Name of a temporary folder or file of this module (groups ``name``, ``host``, ``pid``).
TEMP_NAME = re.compile(r"^\.tmp-(?P<name>.*)-(?P<host>[0-9a-f]{8})\.(?P<pid>\d+)\.[0-9a-f]{8}$")
_host_tag: str | None = None


def host_tag() -> str:
    """Eight hex digits naming this host and pid namespace (pids mean something only there)."""
    global _host_tag
    if _host_tag is None:
        try:
            ns = str(os.stat("/proc/self/ns/pid").st_ino)
        except OSError:
            ns = ""
        _host_tag = hashlib.sha256(f"{socket.gethostname()}\0{ns}".encode()).hexdigest()[:8]
    return _host_tag


def temp_name(final_name: str) -> str:
    """A hidden temporary name beside ``final_name``: ``.tmp-<name>-<host>.<pid>.<random>``."""
    return f".tmp-{final_name}-{host_tag()}.{os.getpid()}.{secrets.token_hex(4)}"


def make_temp_dir(final: Path) -> Path:
    """A new, empty, hidden folder beside ``final`` with the umask's mode (``mkdir``)."""
    while True:
        work = final.parent / temp_name(final.name)
        try:
            os.mkdir(work, 0o777)
        except FileExistsError:  # pragma: no cover - 32 random bits
            continue
        return work


def _folder_fd(folder: Path) -> int | None:
    """A read-only descriptor of ``folder`` to ``flock``, or None (no ``flock``, or gone)."""
    if fcntl is None:  # pragma: no cover
        return None
    try:
        return os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return None


def _try_lock(folder: Path) -> tuple[int | None, bool | None]:
    """Open ``folder`` and try an exclusive, non-blocking ``flock`` on it.

    Returns
    -------
    tuple
        ``(fd, True)``: the lock is ours, held through ``fd``; ``(None, False)``: another
        process holds it; ``(None, None)``: cannot tell (no descriptor or no ``flock``).
    """
    fd = _folder_fd(folder)
    if fd is None:
        return None, None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        return None, False
    except OSError:
        os.close(fd)
        return None, None
    return fd, True


def lock_folder(folder: Path) -> int | None:
    """Hold an exclusive ``flock`` on ``folder`` (a file descriptor), or None where the file
    system has no ``flock`` (then the pid in the name alone says whether the writer lives)."""
    return _try_lock(folder)[0]


def _locked_by_someone(folder: Path) -> bool | None:
    """Whether another process holds the ``flock`` of ``folder`` (None: cannot tell)."""
    fd, ours = _try_lock(folder)
    if fd is not None:
        os.close(fd)
    return None if ours is None else not ours


def pid_alive(pid: int) -> bool:
    if pid <= 0:
        return True  # not a pid we wrote: leave it
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # another user's process
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as fh:
            state = fh.read().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return True
    return state not in ("Z", "X")  # a zombie writes nothing


def stale_temporaries(folder: Path) -> list[Path]:
    """The hidden temporary folders in ``folder`` whose writers are gone (see the module).

    Folders of another host or pid namespace, of a live pid or with a held lock are not listed,
    nor anything not named by :func:`ocl_sim.results.atomic.atomic_folder`.
    """
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return []
    stale = []
    for entry in entries:
        m = TEMP_NAME.match(entry.name)
        if m is None or m["host"] != host_tag():
            continue
        path = Path(entry.path)
        if pid_alive(int(m["pid"])) or _locked_by_someone(path):
            continue
        stale.append(path)
    return stale


def clean_stale(folder: Path) -> list[Path]:
    """Remove the stale temporary folders of :func:`stale_temporaries`; return them."""
    removed = stale_temporaries(Path(folder))
    for path in removed:
        remove_path(path)
    return removed


def remove_path(path: Path) -> None:
    """Remove a folder tree or a file, whatever is left of it; errors are ignored."""
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path, ignore_errors=True)
    else:
        with contextlib.suppress(OSError):
            path.unlink()
