"""Pool workers end when the process that made the pool is killed (issue 13, item 7;
ocl_sim.batch.workers.die_with_parent): a real ProcessPoolExecutor in a child process, the child
killed with SIGKILL, its workers gone within seconds."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

SCRIPT = """\
import concurrent.futures as cf
import multiprocessing
import os
import sys
import time

from ocl_sim.batch.workers import die_with_parent


def pid_after_a_while():
    time.sleep(0.3)
    return os.getpid()


if __name__ == "__main__":
    ctx = multiprocessing.get_context(sys.argv[1])
    args = (os.getpid(), True) if sys.argv[2] == "watchdog" else (os.getpid(),)
    pool = cf.ProcessPoolExecutor(2, mp_context=ctx, initializer=die_with_parent, initargs=args)
    pids = set()
    while len(pids) < 2:  # both workers initialised (they ran a task)
        pids |= {f.result() for f in [pool.submit(pid_after_a_while) for _ in range(2)]}
    for _ in range(6):
        pool.submit(time.sleep, 600)  # queued work, as a sweep has
    print(" ".join(map(str, sorted(pids))), flush=True)
    time.sleep(600)
"""


def alive(pid: int) -> bool:
    """Whether ``pid`` runs (a zombie, waiting for its new parent to reap it, does not)."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
    except (OSError, IndexError):
        return False


def wait_gone(pids: list[int], limit_s: float) -> list[int]:
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline:
        left = [p for p in pids if alive(p)]
        if not left:
            return []
        time.sleep(0.05)
    return [p for p in pids if alive(p)]


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc (Linux)")
@pytest.mark.parametrize(
    ("start", "how"),
    [("fork", "pdeathsig"), ("spawn", "pdeathsig"), ("spawn", "watchdog")],
)
def test_workers_end_when_the_pool_process_is_killed(tmp_path, start, how):
    script = tmp_path / "pool.py"
    script.write_text(SCRIPT, encoding="utf-8")
    proc = subprocess.Popen(
        [sys.executable, str(script), start, how],
        stdout=subprocess.PIPE,
        text=True,
        start_new_session=True,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
    )
    pids: list[int] = []
    try:
        line = proc.stdout.readline()
        pids = [int(p) for p in line.split()]
        assert len(pids) == 2, line
        assert all(alive(p) for p in pids)
        os.kill(proc.pid, signal.SIGKILL)  # the pool's process only, not its group
        proc.wait(timeout=30)
        left = wait_gone(pids, 10.0)
        assert not left, f"workers {left} outlived their parent ({start}, {how})"
    finally:
        for pid in [proc.pid, *pids]:
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
        proc.stdout.close()
