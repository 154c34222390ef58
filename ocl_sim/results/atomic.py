"""Atomic results: folders (a run writes into a hidden temporary folder and moves it into place)
and single files (a temporary file beside the target and one rename).

An interrupted or failed run leaves at most a hidden ``.tmp-*`` folder, never something that
looks like a result; :func:`ocl_sim.results.locks.clean_stale` removes those whose writer is
gone (never a live writer's). :func:`check_output_folder` says, before anything runs, whether
results can be written where the user asked.

**Concurrent writers of one folder** (two ``ocl run`` of one scenario name into one output
folder, two sweeps that share a case). The new folder replaces the old one with
``renameat2(RENAME_EXCHANGE)`` where the kernel and the file system offer it (Linux ≥ 3.15 on
ext4, xfs, btrfs, tmpfs, …): one system call swaps the two folders, so the result is never
absent, not even for an instant or after a kill at any moment, and two writers cannot collide
(each swap is atomic; the last one wins and each writer removes what it swapped out). Where
the exchange is not available, the old folder is renamed aside under a name of this writer's
own and the new one renamed in, retried while another writer gets in between: also no crash
and a complete result at the end, but the folder is absent between the two renames. No lock is
taken for the swap, so nothing can go stale; the last writer wins.

Temporary folders and files are named and locked by :mod:`ocl_sim.results.locks`, which also
finds and removes the stale ones.
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import os
import stat
from collections.abc import Iterable, Iterator
from pathlib import Path

from ocl_sim.errors import ScenarioError
from ocl_sim.results.locks import lock_folder, make_temp_dir, remove_path, temp_name

__all__ = [
    "USE_EXCHANGE",
    "atomic_folder",
    "check_output_folder",
    "output_folder_problem",
    "renameat2",
    "write_text_atomic",
]

#: A renaming writer gives up after this many rounds of other writers getting in between.
MAX_INSTALL_ATTEMPTS = 1000
#: ``renameat2`` flag: swap the two names atomically.
_RENAME_EXCHANGE = 2
_AT_FDCWD = -100
#: Whether :func:`atomic_folder` tries ``renameat2(RENAME_EXCHANGE)`` first; switched off once
#: the kernel or file system is found not to offer it. False: the rename-aside way only.
USE_EXCHANGE = True


# -- installing the new folder --------------------------------------------------------------
def _libc_renameat2():
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return None
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    fn.restype = ctypes.c_int
    return fn


#: The C library's ``renameat2`` (Linux, glibc ≥ 2.28), or None where it has none (then
#: :func:`atomic_folder` renames the old folder aside).
renameat2 = _libc_renameat2()


def _exchange(a: Path, b: Path) -> bool:
    """Swap ``a`` and ``b`` in one system call; False where ``b`` does not exist or the
    exchange is not available (then :data:`USE_EXCHANGE` is switched off)."""
    global USE_EXCHANGE
    if not USE_EXCHANGE or renameat2 is None:
        return False
    rc = renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE)
    if rc == 0:
        return True
    err = ctypes.get_errno()
    if err == errno.ENOENT and os.path.lexists(a):
        return False  # nothing to swap with
    if err in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP, errno.EPERM):
        USE_EXCHANGE = False  # not on this kernel or file system
        return False
    raise OSError(err, os.strerror(err), str(a), None, str(b))


_TAKEN = {errno.EEXIST, errno.ENOTEMPTY, errno.ENOTDIR, errno.EISDIR}


def _install(work: Path, final: Path) -> None:
    """Put ``work`` in the place of ``final`` (see the module for concurrent writers)."""
    for _ in range(MAX_INSTALL_ATTEMPTS):
        if _exchange(work, final):
            remove_path(work)  # what was ``final`` is now at ``work``
            return
        try:
            os.rename(work, final)  # nothing there (or an empty folder)
            return
        except OSError as exc:
            if exc.errno not in _TAKEN:
                raise
        # an old result, or another writer's: move it aside under a name of ours, then retry
        aside = final.parent / temp_name(final.name)
        try:
            os.rename(final, aside)
        except FileNotFoundError:
            continue  # another writer moved it first
        try:
            os.rename(work, final)
        except OSError as exc:
            if exc.errno in _TAKEN:
                remove_path(aside)  # an older result: a newer writer's is in place; try again
                continue
            with contextlib.suppress(OSError):
                os.rename(aside, final)  # put the old result back
            raise
        remove_path(aside)
        return
    raise OSError(errno.EBUSY, f"{final}: other writers kept replacing it; gave up")


@contextlib.contextmanager
def atomic_folder(final: Path) -> Iterator[Path]:
    """Yield a temporary folder beside ``final``; on success it replaces ``final`` atomically.

    Parameters
    ----------
    final
        The results folder to create or replace.

    Yields
    ------
    Path
        The folder to write into (mode 0777 less the umask). It is removed if the block raises.
    """
    final = Path(final)
    final.parent.mkdir(parents=True, exist_ok=True)
    work = make_temp_dir(final)
    lock = lock_folder(work)
    try:
        try:
            yield work
            _install(work, final)
        except BaseException:
            remove_path(work)
            raise
    finally:
        if lock is not None:
            os.close(lock)


# -- where results go ---------------------------------------------------------------------------
_KINDS = {
    stat.S_IFREG: "a file",
    stat.S_IFCHR: "a device",
    stat.S_IFBLK: "a device",
    stat.S_IFIFO: "a FIFO",
    stat.S_IFSOCK: "a socket",
}


def _kind(mode: int) -> str:
    return _KINDS.get(stat.S_IFMT(mode), "not a folder")


def _why_not_writable(folder: Path) -> str | None:
    """Why this process cannot create entries in the existing folder ``folder``, or None."""
    try:
        if os.statvfs(folder).f_flag & os.ST_RDONLY:
            return "is on a read-only file system"
    except (OSError, AttributeError):
        pass
    kwargs = {"effective_ids": True} if os.access in os.supports_effective_ids else {}
    if not os.access(folder, os.W_OK | os.X_OK, **kwargs):
        return "is a folder without write permission"
    # the permission bits are not the whole story (root, ACLs, pseudo file systems): try it;
    # the probe is a temporary folder of ours, removed at once (or by locks.clean_stale)
    probe = folder / temp_name("probe")
    try:
        os.mkdir(probe, 0o700)
    except OSError as exc:
        return f"is a folder where nothing can be created ({exc.strerror})"
    with contextlib.suppress(OSError):
        os.rmdir(probe)
    return None


def output_folder_problem(path: Path) -> str | None:
    """Why ``path`` is not, and cannot be made, a folder this process can write; None if fine.

    Nothing is created: the nearest existing folder of ``path`` is examined (and probed with
    a temporary folder that is removed at once).
    """
    path = Path(path)
    here = path
    while True:
        try:
            st = os.stat(here)
            break
        except FileNotFoundError:
            if os.path.lexists(here):
                return (
                    "is a broken symbolic link"
                    if here == path
                    else f"lies under {here}, a broken symbolic link"
                )
            if here.parent == here:  # pragma: no cover - the root always exists
                return "cannot be created"
            here = here.parent
        except NotADirectoryError:
            here = here.parent  # a file further up: found as the nearest existing entry
        except PermissionError:
            return f"cannot be reached ({here.parent} is not searchable)"
        except (OSError, ValueError) as exc:
            return f"is not a usable path ({getattr(exc, 'strerror', None) or exc})"
    if not stat.S_ISDIR(st.st_mode):
        kind = _kind(st.st_mode)
        return f"is {kind}" if here == path else f"lies under {here}, which is {kind}"
    why = _why_not_writable(here)
    if why is None:
        return None
    return why if here == path else f"cannot be created: {here} {why}"


def check_output_folder(path: Path, children: Iterable[str] = ()) -> None:
    """Raise unless results can be written into ``path`` (checked before anything runs).

    ``path`` must be a folder this process can write, or one it can create; each of
    ``children`` (results folders inside it, by name) must not exist as anything else.

    Raises
    ------
    ScenarioError
        ``<path>: <why>, expected a folder you can write`` (exit status 2).
    """
    path = Path(path)
    why = output_folder_problem(path)
    if why is not None:
        raise ScenarioError(f"{path}: {why}, expected a folder you can write")
    for name in children:
        child = path / name
        try:
            st = os.stat(child)
        except FileNotFoundError:
            if os.path.lexists(child):
                raise ScenarioError(
                    f"{child}: is a broken symbolic link, expected a folder you can write"
                ) from None
            continue
        except OSError as exc:
            raise ScenarioError(
                f"{child}: cannot be examined ({exc.strerror}), expected a folder you can write"
            ) from None
        if not stat.S_ISDIR(st.st_mode):
            raise ScenarioError(f"{child}: is {_kind(st.st_mode)}, expected a folder you can write")


# -- single files -------------------------------------------------------------------------------
def write_text_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file beside it and one rename.

    Readers see the old file or the new one, never a part; on an error the old file stays
    and the temporary file is removed (after a kill,
    :func:`ocl_sim.results.locks.clean_stale` removes it). A new file gets the mode an
    ordinary write gives (0666 less the umask), a replaced one keeps its.
    """
    path = Path(path)
    while True:
        tmp = path.parent / temp_name(path.name)
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:  # pragma: no cover - 32 random bits
            continue
        break
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        with contextlib.suppress(FileNotFoundError):
            os.chmod(tmp, path.stat().st_mode & 0o777)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
