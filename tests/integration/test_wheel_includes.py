"""``include: ocl:NAME`` from an installed wheel, in a fresh virtual environment outside the
checkout: the shipped library travels in the wheel (``ocl_sim/_data/scenarios``, setup.py)."""

import subprocess
import sys
import sysconfig
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

SCENARIO = """name: wheel_includes
catenary: {include: ocl:catenaries/annexA_ac_simple}
pantographs:
  AC: {include: ocl:pantographs/annexA_ac}
operation:
  speed_kmh: 250
  train:
    - {pantograph: AC, distance_m: 0, force: {kind: mean, mean_contact_force_N: 125}}
solver: {include: ocl:solver/default}
analysis:
  section: {kind: middle_spans, n_spans: 10}
"""


@pytest.mark.slow
def test_library_names_work_from_an_installed_wheel(tmp_path):
    wheels = tmp_path / "wheels"
    subprocess.run(
        # as test_packaging.py: an isolated build (this venv's setuptools is older than
        # pyproject.toml's build requirement and it has no `wheel`)
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(ROOT)],
        check=True,
        capture_output=True,
    )
    (wheel,) = wheels.glob("ocl_sim-*.whl")
    env_dir = tmp_path / "env"
    venv.EnvBuilder(with_pip=False).create(env_dir)
    python = env_dir / "bin" / "python"
    site = Path(
        subprocess.run(
            [str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
            check=True,
            capture_output=True,
            text=True,
        ).stdout.strip()
    )
    # The dependencies (pydantic, numpy, …) from this interpreter, after the fresh environment's
    # own site-packages: a path added by a .pth file comes later and its .pth files (the
    # checkout's editable install) are not read, so ``ocl_sim`` is the wheel's.
    (site / "deps.pth").write_text(sysconfig.get_path("purelib") + "\n")
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(site)]
        + [str(wheel)],
        check=True,
        capture_output=True,
    )
    work = tmp_path / "work"
    work.mkdir()
    (work / "mine.yaml").write_text(SCENARIO)
    where = subprocess.run(
        [str(python), "-c", "import ocl_sim.paths as p; print(p.scenarios_dir())"],
        cwd=work,
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    assert Path(where).is_relative_to(site) and not Path(where).is_relative_to(ROOT)
    result = subprocess.run(
        [str(python), "-m", "ocl_sim.cli", "validate", "mine.yaml"],
        cwd=work,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr
    assert "ok  mine.yaml  (scenario)" in result.stdout
    (work / "bad.yaml").write_text(SCENARIO.replace("annexA_ac}", "annexA_ax}"))
    result = subprocess.run(
        [str(python), "-m", "ocl_sim.cli", "validate", "bad.yaml"],
        cwd=work,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 2
    assert "pantographs.AC.include: no shipped component 'pantographs/annexA_ax'" in result.stderr
