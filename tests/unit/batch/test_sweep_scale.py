"""Large sweeps (issue 13, item 8): ``ocl sweep --dry-run`` of 90,000 cases prints at once and
lists the cases as it validates them; expanding and naming cases takes linear time."""

import os
import subprocess
import sys
import time
from pathlib import Path

from typer.testing import CliRunner

from ocl_sim.batch.cases import case_ids
from ocl_sim.cli import app
from ocl_sim.spec.sweep import SweepSpec

ROOT = Path(__file__).resolve().parents[3]
BASE = ROOT / "scenarios" / "annexA_id1.yaml"
HEADER = "# yaml-language-server: $schema=../../schemas/sweep.schema.json\n"
runner = CliRunner()


def _big_sweep(folder: Path, n: int = 300) -> Path:
    speeds = ", ".join(f"{200 + 0.5 * i:g}" for i in range(n))
    forces = ", ".join(f"{100 + 0.25 * i:g}" for i in range(n))
    path = folder / "big.yaml"
    path.write_text(
        f"{HEADER}sweep:\n  name: big\n  base: {os.path.relpath(BASE, folder)}\n  grid:\n"
        f"    operation.speed_kmh: [{speeds}]\n"
        f"    operation.train[0].force.mean_contact_force_N: [{forces}]\n",
        encoding="utf-8",
    )
    return path


def test_a_90000_case_dry_run_prints_within_seconds_and_stops_with_its_reader(tmp_path):
    path = _big_sweep(tmp_path)
    t0 = time.monotonic()
    proc = subprocess.Popen(
        [sys.executable, "-m", "ocl_sim.cli", "sweep", str(path), "--dry-run"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
    )
    try:
        header = proc.stdout.readline().decode()
        t_header = time.monotonic() - t0
        first = proc.stdout.readline().decode()
        t_first = time.monotonic() - t0
        proc.stdout.close()  # as `| head -2` does
        rc = proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    err = proc.stderr.read().decode()
    proc.stderr.close()
    print(f"header after {t_header:.1f} s, first case after {t_first:.1f} s")
    assert header.startswith("big: 90000 cases"), header
    assert first.startswith("  speed_kmh-200_mean_contact_force_N-100  "), first
    assert " key " in first
    # before: case ids alone took minutes (ids.count per case); now ~2 s on a loaded 2-core VM
    assert t_first < 30, t_first
    assert rc == 141 and "Traceback" not in err, (rc, err)


def _old_case_ids(texts: list[str]) -> list[str]:
    """The renaming of repeated ids as it was (ids.count per case), for comparison."""
    ids = list(texts)
    seen: dict[str, int] = {}
    for n, text in enumerate(ids):
        if ids.count(text) > 1:
            seen[text] = seen.get(text, 0) + 1
            ids[n] = f"{text[:90]}-{seen[text]}"
    return ids


def test_case_ids_are_named_as_before_and_in_linear_time():
    # values whose labels collide ("a b" and "a_b" both give a_b) and an id that the renaming
    # of another produces ("a_b-1")
    values = ["a b", "a_b", "a-b", "a_b-1", "x", "a b ", "x "]
    combos = [[("f", v, i)] for i, v in enumerate(values)]
    ids = case_ids(combos, ("f",))
    assert ids == ["f-" + t for t in _old_case_ids(["a_b", "a_b", "a-b", "a_b-1", "x", "a_b", "x"])]
    assert ids == _old_case_ids(["f-a_b", "f-a_b", "f-a-b", "f-a_b-1", "f-x", "f-a_b", "f-x"])
    big = [[("a", i, i), ("b", j, j)] for i in range(300) for j in range(300)]
    t0 = time.perf_counter()
    ids = case_ids(big, ("a", "b"))
    assert time.perf_counter() - t0 < 5  # was quadratic: about 200 s for these 90,000
    assert len(set(ids)) == 90000


def test_distinct_values_are_checked_in_linear_time():
    t0 = time.perf_counter()
    SweepSpec(name="s", base="b.yaml", grid={"operation.speed_kmh": list(range(90000))})
    assert time.perf_counter() - t0 < 5


def test_a_dry_run_lists_valid_cases_and_reports_invalid_ones_at_the_end(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(
        f"{HEADER}sweep:\n  name: s\n  base: {os.path.relpath(BASE, tmp_path)}\n  grid:\n"
        "    operation.speed_kmh: [250, -10, 300]\n",
        encoding="utf-8",
    )
    result = runner.invoke(app, ["sweep", str(path), "--dry-run"])
    assert result.exit_code == 2, result.output
    lines = result.output.splitlines()
    assert lines[0].startswith("s: 3 cases")
    listed = [line.split()[0] for line in lines[1:] if line.startswith("  ")]
    assert listed == ["speed_kmh-250", "speed_kmh-300"]
    (error,) = [line for line in lines if "study.yaml:" in line]
    assert "operation.speed_kmh" in error and "(case speed_kmh--10" in error
