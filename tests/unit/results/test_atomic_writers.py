"""Concurrent writers of one results folder, what killed writers leave, and file modes
(issue 13, items 6 and 8; ocl_sim.results.atomic)."""

import multiprocessing
import os
import signal
import time
from pathlib import Path

import pytest

from ocl_sim.results import atomic, locks
from ocl_sim.results.atomic import atomic_folder, write_text_atomic
from ocl_sim.results.locks import clean_stale, stale_temporaries

FILES = ("scenario.resolved.yaml", "summary.json", "timeseries.h5", "report.txt")
WRITERS, ROUNDS = 8, 25
ctx = multiprocessing.get_context("fork")


def _writer(final: str, me: int, exchange: bool, start, errors) -> None:
    atomic.USE_EXCHANGE = exchange
    start.wait()
    try:
        for n in range(ROUNDS):
            token = f"{me}.{n}"
            with atomic_folder(Path(final)) as work:
                for name in FILES:
                    (work / name).write_text(token)
    except BaseException as exc:  # noqa: BLE001 - reported to the test
        errors.put(f"writer {me}: {type(exc).__name__}: {exc}")
        raise


def _reader(final: str, stop, seen_missing) -> None:
    path = Path(final)
    while not path.exists():
        if stop.is_set():
            return
        time.sleep(0)
    while not stop.is_set():
        if not path.is_dir():
            seen_missing.value += 1
        time.sleep(0)


def _complete(final: Path) -> str:
    """The one writer's token every file of a result holds."""
    assert sorted(p.name for p in final.iterdir()) == sorted(FILES)
    (token,) = {(final / name).read_text() for name in FILES}
    return token


@pytest.mark.parametrize("exchange", [True, False], ids=["renameat2-exchange", "rename-aside"])
def test_many_concurrent_writers_never_crash_and_leave_a_complete_result(tmp_path, exchange):
    if exchange and atomic.renameat2 is None:
        pytest.fail("renameat2 is missing: the exchange path cannot be tested here")
    final = tmp_path / "case"
    start, stop = ctx.Barrier(WRITERS), ctx.Event()
    errors, seen_missing = ctx.Queue(), ctx.Value("i", 0)
    reader = ctx.Process(target=_reader, args=(str(final), stop, seen_missing))
    reader.start()
    procs = [
        ctx.Process(target=_writer, args=(str(final), i, exchange, start, errors))
        for i in range(WRITERS)
    ]
    t0 = time.monotonic()
    for p in procs:
        p.start()
    for p in procs:
        p.join(timeout=max(1.0, 120 - (time.monotonic() - t0)))
    stop.set()
    reader.join(timeout=10)
    hung = [p for p in procs if p.is_alive()]
    for p in [*hung, reader]:
        if p.is_alive():
            p.kill()
    assert not hung, "writers did not finish in 120 s"
    problems = []
    while not errors.empty():
        problems.append(errors.get())
    assert not problems, problems
    assert [p.exitcode for p in procs] == [0] * WRITERS
    token = _complete(final)
    assert token.split(".")[1] == str(ROUNDS - 1)  # the last round of some writer
    assert [p.name for p in tmp_path.iterdir()] == ["case"]  # nothing left beside it
    if exchange:  # one system call swaps the folders: never absent once written
        assert seen_missing.value == 0


def test_the_old_check_then_rename_swap_was_the_race(tmp_path, monkeypatch):
    """The swap of before (exists? rename aside; rename in), interleaved as two writers can:
    the second writer's rename aside finds nothing and crashed; now it retries."""
    with atomic_folder(tmp_path / "case") as work:
        (work / "x").write_text("first")
    monkeypatch.setattr(atomic, "USE_EXCHANGE", False)
    real_rename = os.rename
    calls = []

    def rename(a, b):
        # before this writer moves the old result aside, another writer moves it away
        if str(a).endswith("/case") and not calls:
            calls.append(b)
            real_rename(a, tmp_path / "elsewhere")
        return real_rename(a, b)

    monkeypatch.setattr(os, "rename", rename)
    with atomic_folder(tmp_path / "case") as work:
        (work / "x").write_text("second")
    assert (tmp_path / "case" / "x").read_text() == "second"


def _die_inside(final: str) -> None:
    with atomic_folder(Path(final)) as work:
        (work / "summary.json").write_text("{}")
        os.kill(os.getpid(), signal.SIGKILL)


def _write_when_told(final: str, ready, go) -> None:
    with atomic_folder(Path(final)) as work:
        (work / "summary.json").write_text("{}")
        ready.set()
        go.wait(30)


def test_a_killed_writers_folder_is_stale_a_live_writers_is_not(tmp_path):
    dead = ctx.Process(target=_die_inside, args=(str(tmp_path / "a"),))
    dead.start()
    dead.join(30)
    assert dead.exitcode == -signal.SIGKILL
    (left,) = tmp_path.iterdir()
    assert left.name.startswith(".tmp-a-")
    ready, go = ctx.Event(), ctx.Event()
    live = ctx.Process(target=_write_when_told, args=(str(tmp_path / "b"), ready, go))
    live.start()
    try:
        assert ready.wait(30)
        assert stale_temporaries(tmp_path) == [left]
        assert clean_stale(tmp_path) == [left]
        (busy,) = tmp_path.iterdir()
        assert busy.name.startswith(".tmp-b-")  # the live writer's folder stays
    finally:
        go.set()
        live.join(30)
    assert live.exitcode == 0
    assert [p.name for p in tmp_path.iterdir()] == ["b"]
    assert (tmp_path / "b" / "summary.json").is_file()


def test_only_folders_of_this_host_with_a_dead_pid_and_no_lock_are_stale(tmp_path):
    gone = ctx.Process(target=os.getpid)
    gone.start()
    gone.join(30)
    tag = locks.host_tag()
    names = {
        "dead": f".tmp-case-{tag}.{gone.pid}.0123abcd",
        "other_host": f".tmp-case-{'0' * 8 if tag != '0' * 8 else '1' * 8}.{gone.pid}.0123abcd",
        "live_pid": f".tmp-case-{tag}.{os.getpid()}.0123abcd",
        "locked": f".tmp-case-{tag}.{gone.pid}.4567abcd",
        "not_ours": ".tmp-case-abcdefgh",
        "result": "case",
    }
    for name in names.values():
        (tmp_path / name).mkdir()
    fd = locks.lock_folder(tmp_path / names["locked"])  # as a writer in another pid namespace
    try:
        if fd is None:
            pytest.fail("flock on a folder is not available here")
        assert stale_temporaries(tmp_path) == [tmp_path / names["dead"]]
    finally:
        os.close(fd)
    assert sorted(p.name for p in stale_temporaries(tmp_path)) == sorted(
        [names["dead"], names["locked"]]
    )


@pytest.mark.parametrize("umask", [0o022, 0o027, 0o002])
def test_results_get_the_umasks_mode(tmp_path, umask):
    old = os.umask(umask)
    try:
        with atomic_folder(tmp_path / "case") as work:
            assert (work.stat().st_mode & 0o777) == 0o777 & ~umask
            (work / "x").write_text("x")
        write_text_atomic(tmp_path / "note.txt", "x")
    finally:
        os.umask(old)
    assert ((tmp_path / "case").stat().st_mode & 0o777) == 0o777 & ~umask
    assert ((tmp_path / "note.txt").stat().st_mode & 0o777) == 0o666 & ~umask
    (tmp_path / "note.txt").chmod(0o600)
    write_text_atomic(tmp_path / "note.txt", "y")  # a replaced file keeps its mode
    assert ((tmp_path / "note.txt").stat().st_mode & 0o777) == 0o600
    assert sorted(p.name for p in tmp_path.iterdir()) == ["case", "note.txt"]
