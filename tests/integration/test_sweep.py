"""`ocl sweep` and `ocl run DIR/ --jobs N` end to end, on a short line so that a case runs in
seconds: the annexA_id1 base cut to six spans, one pantograph, one analysis span, 1 m elements
(single-valued grid entries override the base).

Done when (issue 7): two cases with --jobs 2 and with a real dask.distributed LocalCluster give
the same numbers; the cached rerun takes a fraction of the first; a sweep killed with SIGKILL
mid-way resumes to a complete summary.
"""

import contextlib
import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from ocl_sim.batch.executors import complete_result
from ocl_sim.batch.plan import load_sweep
from ocl_sim.cli import app

ROOT = Path(__file__).resolve().parents[2]
BASE = ROOT / "scenarios" / "annexA_id1.yaml"
runner = CliRunner()

SHORT = """\
    catenary.uniform.n_spans: [6]
    operation.start_chainage_m: [55]
    operation.train:
      - [{pantograph: AC, distance_m: 0, force: {kind: mean, mean_contact_force_N: 143}}]
    solver.element_length_m: [1.0]
    validation.dynamic: [{kind: none}]
"""


def write_sweep(folder: Path, grid: str, name: str = "tiny") -> Path:
    """A sweep file on the short line; ``grid`` adds grid entries (4-space indented)."""
    path = folder / f"{name}.yaml"
    base = os.path.relpath(BASE, folder)
    path.write_text(
        "# yaml-language-server: $schema=../../schemas/sweep.schema.json\n"
        f"sweep:\n  name: {name}\n  base: {base}\n  grid:\n{grid}{SHORT}",
        encoding="utf-8",
    )
    return path


def rows(path: Path) -> list[dict[str, str]]:
    with path.open(encoding="utf-8", newline="") as fh:
        return list(csv.DictReader(fh))


def metrics(table: list[dict[str, str]]) -> list[dict[str, str]]:
    return [{k: v for k, v in r.items() if k.startswith("p") or k == "case"} for r in table]


def test_a_failing_case_is_recorded_and_the_others_go_on(tmp_path):
    path = write_sweep(
        tmp_path, "    operation.speed_kmh: [250]\n    analysis.section.n_spans: [1, 4]\n"
    )
    out = tmp_path / "out"
    result = runner.invoke(app, ["sweep", str(path), "-o", str(out), "--jobs", "1"])
    assert result.exit_code == 2, result.output  # the highest status of a case: model error
    root = out / "tiny"
    table = {r["case"]: r for r in rows(root / "summary.csv")}
    assert table["n_spans-1"]["status"] == "ok" and table["n_spans-1"]["verdict"] == "none"
    assert float(table["n_spans-1"]["p1.std_N"]) > 0
    assert table["n_spans-4"]["status"] == "error"
    assert "inside the analysis section" in table["n_spans-4"]["error"]  # at run time
    assert not (root / "n_spans-4").exists()
    manifest = json.loads((root / "sweep.json").read_text(encoding="utf-8"))
    assert [c["status"] for c in manifest["cases"]] == ["ok", "error"]
    html = (root / "index.html").read_text(encoding="utf-8")
    # the six metrics of sweep.plots and the combined contact-force plot
    assert html.count("<svg") == 7 and "Failed cases" in html and "n_spans-4" in html
    assert "[2/2]" in result.output  # progress with done/total
    # the case's advisories (its run-in is short) reach stderr and index.html, once each
    notes = json.loads((root / "n_spans-1" / "summary.json").read_text())["run"]["advisories"]
    assert notes
    for note in notes:
        assert result.output.count(f"note: {note} (cases: n_spans-1)") == 1
        assert note in html
    # rerun: the complete case comes from the cache, the failed one is tried again
    again = runner.invoke(app, ["sweep", str(path), "-o", str(out), "--jobs", "1"])
    assert again.exit_code == 2
    assert "1 already complete, 1 to run" in again.output


@pytest.mark.slow
def test_local_pool_and_dask_give_the_same_numbers_and_the_rerun_is_cached(tmp_path):
    pytest.importorskip("dask.distributed")
    path = write_sweep(
        tmp_path, "    operation.speed_kmh: [250, 300]\n    analysis.section.n_spans: [1]\n"
    )
    local, dask = tmp_path / "local", tmp_path / "dask"
    first = runner.invoke(app, ["sweep", str(path), "-o", str(local), "--jobs", "2"])
    assert first.exit_code == 0, first.output
    written = {
        p: (p.stat().st_ino, p.stat().st_mtime_ns) for p in (local / "tiny").rglob("summary.json")
    }
    assert len(written) == 2
    cached = runner.invoke(app, ["sweep", str(path), "-o", str(local), "--jobs", "2"])
    assert cached.exit_code == 0, cached.output
    assert "2 already complete, 0 to run" in cached.output
    # cached: no case was run again (its results are the same files, not rewritten ones);
    # speed is measured in benchmarks, not asserted in tests
    for p, stamp in written.items():
        assert (p.stat().st_ino, p.stat().st_mtime_ns) == stamp, p
    result = runner.invoke(
        app, ["sweep", str(path), "-o", str(dask), "--jobs", "2", "--executor", "dask"]
    )
    assert result.exit_code == 0, result.output
    a, b = rows(local / "tiny" / "summary.csv"), rows(dask / "tiny" / "summary.csv")
    assert [r["case"] for r in a] == ["speed_kmh-250", "speed_kmh-300"]
    assert metrics(a) == metrics(b)  # every digit
    assert a[0]["p1.std_N"] != a[1]["p1.std_N"]
    sweep = load_sweep(path)
    for case in sweep.cases:  # the dask workers sent the whole results folder back
        assert complete_result(dask / "tiny" / case.id, case.key)
        names = {p.name for p in (dask / "tiny" / case.id).iterdir()}
        assert names == {p.name for p in (local / "tiny" / case.id).iterdir()}


@pytest.mark.slow
def test_a_sweep_killed_mid_way_resumes_to_a_complete_summary(tmp_path):
    path = write_sweep(
        tmp_path, "    operation.speed_kmh: [240, 270, 300]\n    analysis.section.n_spans: [1]\n"
    )
    out = tmp_path / "out"
    root = out / "tiny"
    cmd = [sys.executable, "-m", "ocl_sim.cli", "sweep", str(path), "-o", str(out), "-j", "1"]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and proc.poll() is None:
            if root.is_dir() and any(
                p.is_dir() and not p.name.startswith(".") for p in root.iterdir()
            ):
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the sweep ended before it could be killed"
        time.sleep(0.5)  # into the next case
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    sweep = load_sweep(path)
    keys = {c.id: c.key for c in sweep.cases}
    assert not any((root / n).exists() for n in ("summary.csv", "sweep.json", "index.html"))
    visible = [p for p in root.iterdir() if not p.name.startswith(".")]
    assert 1 <= len(visible) < 3
    for folder in visible:  # nothing that looks like a result is incomplete
        assert complete_result(folder, keys[folder.name]), folder
    result = runner.invoke(app, ["sweep", str(path), "-o", str(out), "-j", "1"])
    assert result.exit_code == 0, result.output
    assert f"{len(visible)} already complete" in result.output
    table = rows(root / "summary.csv")
    assert [r["case"] for r in table] == list(keys)
    assert all(r["status"] == "ok" and r["p1.mean_N"] for r in table)
    assert not any(p.name.startswith(".") for p in root.iterdir())


@pytest.mark.slow
def test_run_a_folder_with_jobs(tmp_path):
    folder = tmp_path / "batch"
    folder.mkdir()
    comp = os.path.relpath(ROOT / "scenarios" / "components", folder)
    for name, speed in (("a", 250), ("b", 300)):
        (folder / f"{name}.yaml").write_text(
            f"name: {name}\n"
            f"catenary: {{include: {comp}/catenaries/annexA_ac_simple.yaml, "
            "uniform: {n_spans: 6}}\n"
            f"pantographs:\n  AC: {{include: {comp}/pantographs/annexA_ac.yaml}}\n"
            f"operation:\n  speed_kmh: {speed}\n  start_chainage_m: 55\n  train:\n"
            "    - {pantograph: AC, force: {kind: mean, mean_contact_force_N: 143}}\n"
            f"solver: {{include: {comp}/solver/default.yaml, element_length_m: 1.0}}\n"
            "analysis:\n  section: {kind: middle_spans, n_spans: 1}\n"
            "validation: {dynamic: {kind: none}}\n",  # results only: this test is about batches
            encoding="utf-8",
        )
    write_sweep(folder, "    operation.speed_kmh: [250]\n")  # a sweep file is not a scenario
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(folder), "-o", str(out), "--jobs", "2", "-q"])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == ["a", "b"]
    for name in ("a", "b"):
        assert (out / name / "summary.json").is_file()
        assert f"{name}: none" in result.output


@pytest.mark.slow
def test_dask_scheduler_address(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    path = write_sweep(
        tmp_path, "    operation.speed_kmh: [250]\n    analysis.section.n_spans: [1]\n"
    )
    out = tmp_path / "out"
    with distributed.LocalCluster(
        n_workers=1,
        threads_per_worker=1,
        processes=False,
        protocol="tcp",
        host="127.0.0.1",
        dashboard_address=None,
    ) as cluster:
        address = cluster.scheduler_address
        assert address.startswith("tcp://127.0.0.1:")
        result = runner.invoke(
            app,
            ["sweep", str(path), "-o", str(out), "--executor", "dask", "--address", address],
        )
    assert result.exit_code == 0, result.output
    assert f"dask at {address}" in result.output
    (case,) = load_sweep(path).cases
    assert complete_result(out / "tiny" / case.id, case.key)


def _children(pid: int) -> set[int]:
    """Every living descendant of ``pid`` (from /proc: no psutil needed)."""
    parents: dict[int, int] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except (OSError, IndexError):
                continue
            if fields[0] not in ("Z", "X"):
                parents[int(entry.name)] = int(fields[1])
    found, todo = set(), [pid]
    while todo:
        here = todo.pop()
        for child, parent in parents.items():
            if parent == here and child not in found:
                found.add(child)
                todo.append(child)
    return found


def _running(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state not in ("Z", "X")  # a zombie waits to be reaped by its new parent


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc (Linux)")
def test_killing_the_main_process_of_a_sweep_leaves_no_worker(tmp_path):
    """Issue 13, item 7: SIGKILL of `ocl sweep --jobs 2` alone (not its process group)."""
    path = write_sweep(
        tmp_path,
        "    operation.speed_kmh: [230, 250, 270, 290, 310, 330]\n"
        "    analysis.section.n_spans: [1]\n",
    )
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "ocl_sim.cli", "sweep", str(path), "-o", str(out), "-j", "2", "-q"]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    try:
        deadline = time.monotonic() + 240
        workers: set[int] = set()
        while time.monotonic() < deadline and proc.poll() is None:
            family = _children(proc.pid)
            workers = {
                p for p in family if b"spawn_main" in Path(f"/proc/{p}/cmdline").read_bytes()
            }
            if len(workers) == 2:
                break
            time.sleep(0.1)
        assert len(workers) == 2 and proc.poll() is None, "no two pool workers to orphan"
        time.sleep(3.0)  # into their first cases
        family = _children(proc.pid)  # the workers and multiprocessing's resource tracker
        assert workers <= family
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
        t0 = time.monotonic()
        while time.monotonic() - t0 < 20 and any(map(_running, family)):
            time.sleep(0.05)
        left = sorted(p for p in family if _running(p))
        assert not left, f"processes {left} outlived the sweep's main process"
        print(f"all {len(family)} processes of the sweep ended {time.monotonic() - t0:.2f} s after")
        assert not any(p.name == "sweep.json" for p in (out / "tiny").iterdir())
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
