"""``analysis.dropper_histories: false`` (docs/realistic_lines.md "Overlaps and long lines"): no
dropper force is kept at every step, and every clause-9 result is the same as with them (the
histories are an output only), while the memory estimate drops by their share."""

import json

from builders import run_short_variants

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.memory import memory_estimate
from ocl_sim.results.timeseries import read_timeseries


def test_without_dropper_histories_the_results_are_the_same(tmp_path):
    out = run_short_variants(tmp_path, {"kept": "", "none": "dropper_histories: false"})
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
