"""Worker processes that do not outlive the process that started them.

A process pool's workers wait on a queue whose other end the parent holds; when the parent is
killed (SIGKILL, the OOM killer) nothing tells them, and they run what is queued and then wait
for ever. :func:`die_with_parent`, the pools' initializer (``ocl sweep``, ``ocl run DIR/
--jobs N``, ``ocl certify``), ends a worker as soon as its parent dies:

* on Linux the kernel's parent-death signal, ``prctl(PR_SET_PDEATHSIG, SIGKILL)``: immediate,
  whatever the worker is doing (a long solve in C included). The signal follows the *thread*
  that started the worker; the pools start theirs from the thread that submits the work, which
  waits for the pool to end;
* elsewhere (or where ``prctl`` fails) a daemon thread that checks ``os.getppid()`` every
  :data:`WATCH_INTERVAL_S` seconds and ends the process when it changes (it needs the GIL: a
  long call into C that holds it delays the exit until the call returns).

Either way the parent's pid is compared once more after arming, for a parent that died before.
A worker killed this way leaves at most a hidden ``.tmp-*`` folder, which the next run into the
same output folder removes (:func:`ocl_sim.results.locks.clean_stale`).
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
import time

__all__ = ["WATCH_INTERVAL_S", "die_with_parent"]

#: Seconds between two looks at the parent's pid (the watchdog where prctl is missing).
WATCH_INTERVAL_S = 1.0
_PR_SET_PDEATHSIG = 1


def _parent_death_signal(sig: int) -> bool:
    """Ask the kernel to send ``sig`` to this process when its parent dies (Linux)."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(_PR_SET_PDEATHSIG, int(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):  # pragma: no cover - no prctl
        return False


def _watch(parent_pid: int, interval_s: float) -> None:
    while True:
        time.sleep(interval_s)
        if os.getppid() != parent_pid:
            os._exit(1)


def die_with_parent(parent_pid: int, watchdog: bool | None = None) -> None:
    """Pool initializer: end this worker when ``parent_pid`` (the pool's process) dies.

    Parameters
    ----------
    parent_pid
        ``os.getpid()`` of the process that makes the pool (pass it in ``initargs``).
    watchdog
        Use the polling thread; default: only where the parent-death signal is unavailable.
    """
    armed = False if watchdog else _parent_death_signal(signal.SIGKILL)
    if not armed:
        threading.Thread(
            target=_watch, args=(parent_pid, WATCH_INTERVAL_S), name="ocl-parent-watch", daemon=True
        ).start()
    if os.getppid() != parent_pid:  # the parent died before the signal was armed
        os._exit(1)
