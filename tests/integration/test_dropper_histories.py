"""``analysis.dropper_histories: false`` (docs/realistic_lines.md "Overlaps and long lines"): no
dropper force is kept at every step, and every clause-9 result is the same as with them (the
histories are an output only), while the memory estimate drops by their share."""

import json

from builders import short_scenario_text
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.memory import memory_estimate
from ocl_sim.cli import app
from ocl_sim.results.timeseries import read_timeseries

runner = CliRunner()


def test_without_dropper_histories_the_results_are_the_same(tmp_path):
    on = short_scenario_text("kept", static=False)
    off = short_scenario_text("none", static=False).replace(
        "analysis:\n", "analysis:\n  dropper_histories: false\n"
    )
    (tmp_path / "kept.yaml").write_text(on, encoding="utf-8")
    (tmp_path / "none.yaml").write_text(off, encoding="utf-8")
    out = tmp_path / "out"
    result = runner.invoke(
        app, ["run", str(tmp_path / "kept.yaml"), str(tmp_path / "none.yaml"), "-o", str(out)]
    )
    assert result.exit_code in (0, 1), result.output
    a, b = (json.loads((out / n / "summary.json").read_text()) for n in ("kept", "none"))
    assert a["pantographs"] == b["pantographs"]
    assert a["checks"] == b["checks"]
    ta, tb = (read_timeseries(out / n / "timeseries.h5") for n in ("kept", "none"))
    assert ta.dropper_force_N.shape[0] > 0 and ta.dropper_force_N.shape[1] == ta.time_s.size
    assert tb.dropper_force_N.size == 0 and len(tb.dropper_names) == 0
    ea, eb = (
        memory_estimate(load_scenario(tmp_path / f"{n}.yaml").scenario) for n in ("kept", "none")
    )
    # 24 B per step for each of the section's droppers (recorded, force, previous pass's copy)
    n_d = ta.dropper_force_N.shape[0]
    assert 0.5 * 24 * n_d * ea.n_steps < ea.step_bytes - eb.step_bytes < 2 * 24 * n_d * ea.n_steps
